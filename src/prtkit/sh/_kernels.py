"""Numba kernels behind the SH API (docs/conventions.md, sec. 2 and 6).

Every kernel works on flat, C-contiguous arrays and is compiled once per dtype (`cache=True` keeps the machine
code between runs). The public wrappers in basis.py and rotation.py validate inputs, reshape and call these.

Evaluation follows the Cartesian recurrences of basis.py (Sloan, JCGT 2013): per direction, for each m the
polynomial P~_lm(z) runs up in l while C_m + i S_m = (x + i y)^m runs up in m. The sqrt(2) of the m > 0 terms is
folded into the starting value P~_mm, and a_lm * b_lm is tabulated, so the inner loop is one multiply-add chain.

Rotation: dense matrices by Ivanic-Ruedenberg (packed (2l+1)^2 blocks per band); applying a rotation goes
through ZYZ phasors and the fixed sparse D(Rx(-+90 deg)) (rotation.py), 16-32 vectors at a time in transposed
scratch so the loops over the fixed matrices run across vectors. Every parallel kernel has a serial twin used
below PARALLEL_MIN outputs, where a thread launch would cost more than the work.
"""

from __future__ import annotations

from functools import lru_cache

import numba as nb
import numpy as np

__all__ = [
    "legendre_tables", "eval_sh_into", "eval_sh_grad_into",
    "ir_band_blocks", "rotation_matrices_into", "rotate_zyz_into", "check_rotations", "triple_product_into",
]


@lru_cache(maxsize=None)
def legendre_tables(order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Recurrence constants for `order` bands (read-only, cached per order).

    Returns
    -------
    pmm : (order,) float64, P~_mm, times sqrt(2) for m > 0.
    sq : (order,) float64, sqrt(2m + 3): P~_(m+1)m = sq[m] z P~_mm.
    a : (order, order) float64, a_lm = sqrt((4l^2-1)/(l^2-m^2)) indexed [l, m].
    ab : (order, order) float64, a_lm * b_lm with b_lm = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1)).
    """
    pmm = np.empty(order)
    p = 1.0 / np.sqrt(4.0 * np.pi)
    for m in range(order):
        if m > 0:
            p = -np.sqrt((2.0 * m + 1.0) / (2.0 * m)) * p  # the minus sign is the Condon-Shortley phase
        pmm[m] = p if m == 0 else np.sqrt(2.0) * p
    sq = np.sqrt(2.0 * np.arange(order) + 3.0)
    a = np.zeros((order, order))
    ab = np.zeros((order, order))
    for m in range(order):
        for l in range(m + 2, order):
            a[l, m] = np.sqrt((4.0 * l * l - 1.0) / (l * l - m * m))
            ab[l, m] = a[l, m] * np.sqrt(((l - 1.0) ** 2 - m * m) / (4.0 * (l - 1.0) ** 2 - 1.0))
    for t in (pmm, sq, a, ab):
        t.flags.writeable = False
    return pmm, sq, a, ab


# ----------------------------------------------------------------------------------------------------------------
# Basis evaluation
# ----------------------------------------------------------------------------------------------------------------

@nb.njit(cache=True, inline="always", boundscheck=False)
def _eval_sh_row(d, i, order, pmm, sq, a, ab, out):
    """out[i] = Y(d[i] / |d[i]|); returns 1 for a zero-length or non-finite direction (row left as NaN)."""
    x = np.float64(d[i, 0])
    y = np.float64(d[i, 1])
    z = np.float64(d[i, 2])
    r2 = x * x + y * y + z * z
    if not (r2 > 0.0 and r2 < np.inf):
        for k in range(order * order):
            out[i, k] = np.nan
        return 1
    inv = 1.0 / np.sqrt(r2)
    x *= inv
    y *= inv
    z *= inv
    c = 1.0
    s = 0.0
    for m in range(order):
        if m > 0:
            c, s = x * c - y * s, x * s + y * c
        p2 = pmm[m]
        l = m
        base = l * l + l
        if m == 0:
            out[i, base] = p2
        else:
            out[i, base + m] = p2 * c
            out[i, base - m] = p2 * s
        if m + 1 < order:
            p1 = sq[m] * z * p2
            l = m + 1
            base = l * l + l
            if m == 0:
                out[i, base] = p1
            else:
                out[i, base + m] = p1 * c
                out[i, base - m] = p1 * s
            for l in range(m + 2, order):
                p = a[l, m] * z * p1 - ab[l, m] * p2
                p2 = p1
                p1 = p
                base = l * l + l
                if m == 0:
                    out[i, base] = p
                else:
                    out[i, base + m] = p * c
                    out[i, base - m] = p * s
    return 0


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _eval_sh_par(d, order, pmm, sq, a, ab, out):
    bad = 0
    for i in nb.prange(d.shape[0]):
        bad += _eval_sh_row(d, i, order, pmm, sq, a, ab, out)
    return bad


@nb.njit(cache=True, boundscheck=False)
def _eval_sh_ser(d, order, pmm, sq, a, ab, out):
    bad = 0
    for i in range(d.shape[0]):
        bad += _eval_sh_row(d, i, order, pmm, sq, a, ab, out)
    return bad


#: Below this many output values a kernel runs on the calling thread (a parallel launch costs more).
PARALLEL_MIN = 1 << 15


def eval_sh_into(d: np.ndarray, order: int, out: np.ndarray) -> int:
    """Fill out (n, order**2) with Y at the normalised rows of d (n, 3); return the count of bad rows."""
    pmm, sq, a, ab = legendre_tables(order)
    kernel = _eval_sh_par if d.shape[0] * order * order >= PARALLEL_MIN else _eval_sh_ser
    return kernel(d, order, pmm, sq, a, ab, out)


@nb.njit(cache=True, inline="always", boundscheck=False)
def _eval_sh_grad_row(d, i, order, pmm, sq, a, ab, out, grad):
    """Values and gradients of Y(d/|d|) (tangent to the sphere, scaled by 1/|d|); returns the bad-row count.

    F(x, y, z) = sqrt(2) P~_lm(z) C_m(x, y) is differentiated as a polynomial (dC_m/dx = m C_(m-1),
    dC_m/dy = -m S_(m-1), dS_m/dx = m S_(m-1), dS_m/dy = m C_(m-1)), then projected: grad = (I - u u^T) dF / |d|.
    """
    nc = order * order
    x = np.float64(d[i, 0])
    y = np.float64(d[i, 1])
    z = np.float64(d[i, 2])
    r2 = x * x + y * y + z * z
    if not (r2 > 0.0 and r2 < np.inf):
        for k in range(nc):
            out[i, k] = np.nan
            grad[i, k, 0] = np.nan
            grad[i, k, 1] = np.nan
            grad[i, k, 2] = np.nan
        return 1
    inv = 1.0 / np.sqrt(r2)
    x *= inv
    y *= inv
    z *= inv
    c = 1.0
    s = 0.0
    cp = 0.0   # C_(m-1), S_(m-1)
    sp = 0.0
    for m in range(order):
        if m > 0:
            cp, sp = c, s
            c, s = x * c - y * s, x * s + y * c
        p2 = pmm[m]
        dp2 = 0.0
        p1 = 0.0
        dp1 = 0.0
        for l in range(m, order):
            if l == m:
                p = p2
                dp = 0.0
            elif l == m + 1:
                p = sq[m] * z * p2
                dp = sq[m] * p2
                p1 = p
                dp1 = dp
            else:
                p = a[l, m] * z * p1 - ab[l, m] * p2
                dp = a[l, m] * (p1 + z * dp1) - ab[l, m] * dp2
                p2 = p1
                dp2 = dp1
                p1 = p
                dp1 = dp
            base = l * l + l
            if m == 0:
                out[i, base] = p
                gx = 0.0
                gy = 0.0
                gz = dp
                t = gz * z
                grad[i, base, 0] = (gx - t * x) * inv
                grad[i, base, 1] = (gy - t * y) * inv
                grad[i, base, 2] = (gz - t * z) * inv
            else:
                k = base + m
                out[i, k] = p * c
                gx = p * m * cp
                gy = -p * m * sp
                gz = dp * c
                t = gx * x + gy * y + gz * z
                grad[i, k, 0] = (gx - t * x) * inv
                grad[i, k, 1] = (gy - t * y) * inv
                grad[i, k, 2] = (gz - t * z) * inv
                k = base - m
                out[i, k] = p * s
                gx = p * m * sp
                gy = p * m * cp
                gz = dp * s
                t = gx * x + gy * y + gz * z
                grad[i, k, 0] = (gx - t * x) * inv
                grad[i, k, 1] = (gy - t * y) * inv
                grad[i, k, 2] = (gz - t * z) * inv
    return 0


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _eval_sh_grad_par(d, order, pmm, sq, a, ab, out, grad):
    bad = 0
    for i in nb.prange(d.shape[0]):
        bad += _eval_sh_grad_row(d, i, order, pmm, sq, a, ab, out, grad)
    return bad


@nb.njit(cache=True, boundscheck=False)
def _eval_sh_grad_ser(d, order, pmm, sq, a, ab, out, grad):
    bad = 0
    for i in range(d.shape[0]):
        bad += _eval_sh_grad_row(d, i, order, pmm, sq, a, ab, out, grad)
    return bad


def eval_sh_grad_into(d: np.ndarray, order: int, out: np.ndarray, grad: np.ndarray) -> int:
    """Fill out (n, order**2) and grad (n, order**2, 3); return the count of bad rows."""
    pmm, sq, a, ab = legendre_tables(order)
    kernel = _eval_sh_grad_par if 4 * d.shape[0] * order * order >= PARALLEL_MIN else _eval_sh_grad_ser
    return kernel(d, order, pmm, sq, a, ab, out, grad)


# ----------------------------------------------------------------------------------------------------------------
# Rotation (Ivanic & Ruedenberg 1996, with the 1998 erratum; real SH with the Condon-Shortley phase)
# ----------------------------------------------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _block_offsets(order: int) -> np.ndarray:
    """(order + 1,) int64: start of band l's (2l+1)^2 block in a packed block array."""
    off = np.zeros(order + 1, dtype=np.int64)
    off[1:] = np.cumsum((2 * np.arange(order) + 1) ** 2)
    off.flags.writeable = False
    return off


@lru_cache(maxsize=None)
def ir_uvw(order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Packed u_mn, v_mn, w_mn recurrence coefficients of Ivanic-Ruedenberg (table 2, corrected), per band.

    Same layout as the packed blocks: band l, row m + l, column n + l at off[l] + (m+l)(2l+1) + (n+l).
    """
    off = _block_offsets(order)
    u = np.zeros(off[-1])
    v = np.zeros(off[-1])
    w = np.zeros(off[-1])
    for l in range(2, order):
        for m in range(-l, l + 1):
            for n in range(-l, l + 1):
                d = 1.0 if m == 0 else 0.0
                denom = 2.0 * l * (2 * l - 1) if abs(n) == l else float((l + n) * (l - n))
                k = off[l] + (m + l) * (2 * l + 1) + (n + l)
                u[k] = np.sqrt((l + m) * (l - m) / denom)
                v[k] = 0.5 * np.sqrt((1 + d) * (l + abs(m) - 1) * (l + abs(m)) / denom) * (1 - 2 * d)
                w[k] = -0.5 * np.sqrt((l - abs(m) - 1) * (l - abs(m)) / denom) * (1 - d)
    for t in (u, v, w):
        t.flags.writeable = False
    return u, v, w


@nb.njit(cache=True, inline="always")
def _ir_p(i, a, b, l, blk, o1, op):
    """Ivanic-Ruedenberg P^l_(i,a,b) from band 1 (at o1) and band l-1 (at op) of the packed blocks."""
    w1 = 3
    wp = 2 * l - 1
    c = l - 1  # centre of the band l-1 block
    if b == l:
        return (blk[o1 + (i + 1) * w1 + 2] * blk[op + (a + c) * wp + (l - 1 + c)]
                - blk[o1 + (i + 1) * w1 + 0] * blk[op + (a + c) * wp + (-l + 1 + c)])
    elif b == -l:
        return (blk[o1 + (i + 1) * w1 + 2] * blk[op + (a + c) * wp + (-l + 1 + c)]
                + blk[o1 + (i + 1) * w1 + 0] * blk[op + (a + c) * wp + (l - 1 + c)])
    return blk[o1 + (i + 1) * w1 + 1] * blk[op + (a + c) * wp + (b + c)]


@nb.njit(cache=True, boundscheck=False)
def _ir_blocks_one(R, order, off, u, v, w, blk):
    """Packed per-band rotation blocks of the 3x3 rotation R into blk (off[order],)."""
    blk[0] = 1.0
    if order < 2:
        return
    # Band 1 is R itself in the (y, z, x) order with the signs of Y_1m = (-y, z, -x) * const (sec. 6):
    # M1[i, j] = s_i s_j R[a_i, a_j], a = (1, 2, 0), s = (-1, 1, -1).
    o1 = off[1]
    ax0, ax1, ax2 = 1, 2, 0
    blk[o1 + 0] = R[ax0, ax0]
    blk[o1 + 1] = -R[ax0, ax1]
    blk[o1 + 2] = R[ax0, ax2]
    blk[o1 + 3] = -R[ax1, ax0]
    blk[o1 + 4] = R[ax1, ax1]
    blk[o1 + 5] = -R[ax1, ax2]
    blk[o1 + 6] = R[ax2, ax0]
    blk[o1 + 7] = -R[ax2, ax1]
    blk[o1 + 8] = R[ax2, ax2]
    for l in range(2, order):
        op = off[l - 1]
        ol = off[l]
        wl = 2 * l + 1
        for m in range(-l, l + 1):
            for n in range(-l, l + 1):
                k = ol + (m + l) * wl + (n + l)
                val = 0.0
                cu = u[k]
                if cu != 0.0:
                    val += cu * _ir_p(0, m, n, l, blk, o1, op)
                cv = v[k]
                if cv != 0.0:
                    if m == 0:
                        vv = _ir_p(1, 1, n, l, blk, o1, op) + _ir_p(-1, -1, n, l, blk, o1, op)
                    elif m > 0:
                        if m == 1:
                            vv = _ir_p(1, 0, n, l, blk, o1, op) * np.sqrt(2.0)
                        else:
                            vv = _ir_p(1, m - 1, n, l, blk, o1, op) - _ir_p(-1, -m + 1, n, l, blk, o1, op)
                    else:
                        if m == -1:
                            vv = _ir_p(-1, 0, n, l, blk, o1, op) * np.sqrt(2.0)
                        else:
                            vv = _ir_p(1, m + 1, n, l, blk, o1, op) + _ir_p(-1, -m - 1, n, l, blk, o1, op)
                    val += cv * vv
                cw = w[k]
                if cw != 0.0:
                    if m > 0:
                        ww = _ir_p(1, m + 1, n, l, blk, o1, op) + _ir_p(-1, -m - 1, n, l, blk, o1, op)
                    else:
                        ww = _ir_p(1, m - 1, n, l, blk, o1, op) - _ir_p(-1, -m + 1, n, l, blk, o1, op)
                    val += cw * ww
                blk[k] = val


def ir_band_blocks(R: np.ndarray, order: int) -> np.ndarray:
    """Packed per-band SH rotation blocks (off[order],) float64 of one 3x3 rotation R (validated by caller)."""
    off = _block_offsets(order)
    u, v, w = ir_uvw(order)
    blk = np.empty(off[-1])
    _ir_blocks_one(np.ascontiguousarray(R, dtype=np.float64), order, off, u, v, w, blk)
    return blk


@nb.njit(cache=True, inline="always", boundscheck=False)
def _dense_one(R, order, off, u, v, w, blk, out_k):
    """Dense block-diagonal (n, n) matrix of one rotation into out_k (zeroed), using blk as scratch."""
    _ir_blocks_one(R, order, off, u, v, w, blk)
    for l in range(order):
        wl = 2 * l + 1
        o = off[l]
        s = l * l
        for i in range(wl):
            for j in range(wl):
                out_k[s + i, s + j] = blk[o + i * wl + j]


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _rotation_matrices_par(Rs, order, off, u, v, w, out):
    for k in nb.prange(Rs.shape[0]):
        blk = np.empty(off[order])
        _dense_one(Rs[k], order, off, u, v, w, blk, out[k])


@nb.njit(cache=True, boundscheck=False)
def _rotation_matrices_ser(Rs, order, off, u, v, w, out):
    blk = np.empty(off[order])
    for k in range(Rs.shape[0]):
        _dense_one(Rs[k], order, off, u, v, w, blk, out[k])


def rotation_matrices_into(Rs: np.ndarray, order: int, out: np.ndarray) -> None:
    """Dense SH rotation matrices out (m, n, n) float64 (zeroed) for rotations Rs (m, 3, 3) float64."""
    off = _block_offsets(order)
    u, v, w = ir_uvw(order)
    kernel = _rotation_matrices_par if Rs.shape[0] * off[order] >= PARALLEL_MIN else _rotation_matrices_ser
    kernel(Rs, order, off, u, v, w, out)


@nb.njit(cache=True, inline="always")
def _rotate_z_row(v, order, cs, sn, out):
    """out = D(Rz(t)) v for one coefficient row, with cs[m] = cos(m t), sn[m] = sin(m t) (sec. 6)."""
    for l in range(order):
        base = l * l + l
        out[base] = v[base]
        for m in range(1, l + 1):
            a = v[base + m]
            b = v[base - m]
            out[base + m] = a * cs[m] - b * sn[m]
            out[base - m] = a * sn[m] + b * cs[m]


@nb.njit(cache=True, inline="always")
def _cos_sin_multiples(ca, sa, order, cs, sn):
    """cs[m] = cos(m t), sn[m] = sin(m t) from cos t, sin t by the angle-addition recurrence."""
    cs[0] = 1.0
    sn[0] = 0.0
    for m in range(1, order):
        cs[m] = cs[m - 1] * ca - sn[m - 1] * sa
        sn[m] = sn[m - 1] * ca + cs[m - 1] * sa


@nb.njit(cache=True, inline="always")
def _apply_strided_row(start, count, ptr, val, v, out):
    """out = A v for the sparse D(Rx(+-90 deg)): row i holds count[i] entries val[ptr[i]:] at columns
    start[i], start[i] + 2, ... (entries of a band couple only m of one parity and sign class to another)."""
    for i in range(start.shape[0]):
        acc = 0.0
        p = ptr[i]
        j = start[i]
        for t in range(count[i]):
            acc += val[p + t] * v[j + 2 * t]
        out[i] = acc


@nb.njit(cache=True, inline="always")
def _unit(a, b):
    """(a, b) / |(a, b)|, or (1, 0) for a zero vector."""
    r = np.sqrt(a * a + b * b)
    if r == 0.0:
        return 1.0, 0.0
    return a / r, b / r


@nb.njit(cache=True, inline="always")
def _zyz_phasors(R):
    """Unit complex numbers e^(i alpha), e^(i beta), e^(i gamma) with R = Rz(alpha) Ry(beta) Rz(gamma).

    No trigonometric calls. The third column of R is (cos a sin b, sin a sin b, cos b) and the third row is
    (-cos g sin b, sin g sin b, cos b); they fix e^(ia) and e^(ig) to an error ~eps / sin b, which only matters
    where it is multiplied by sin b. The top-left 2x2 block holds
        R00 + R11 = (1 + cos b) cos(a + g),  R10 - R01 = (1 + cos b) sin(a + g)
        R11 - R00 = (1 - cos b) cos(a - g),  -(R10 + R01) = (1 - cos b) sin(a - g),
    so the better-conditioned of e^(i(a+g)) (cos b >= 0) or e^(i(a-g)) (cos b < 0) is imposed exactly by
    splitting the mismatch between the two phasors (square root of a unit complex: normalise 1 + w).
    """
    ua_c, ua_s = _unit(R[0, 2], R[1, 2])
    ug_c, ug_s = _unit(-R[2, 0], R[2, 1])
    sb2 = R[0, 2] * R[0, 2] + R[1, 2] * R[1, 2]
    if R[2, 2] >= 0.0:
        t_c, t_s = _unit(R[0, 0] + R[1, 1], R[1, 0] - R[0, 1])      # target e^(i(a+g))
        p_c = ua_c * ug_c - ua_s * ug_s                              # current e^(ia) e^(ig)
        p_s = ua_c * ug_s + ua_s * ug_c
        sign = 1.0
    else:
        t_c, t_s = _unit(R[1, 1] - R[0, 0], -(R[1, 0] + R[0, 1]))  # target e^(i(a-g))
        p_c = ua_c * ug_c + ua_s * ug_s                              # current e^(ia) e^(-ig)
        p_s = ua_s * ug_c - ua_c * ug_s
        sign = -1.0
    if sb2 < 1e-28:
        # sin b ~ 0: R = Rz(a + g) (b = 0) or Rz(a - g) Ry(pi) (b = pi); the target alone is alpha
        return t_c, t_s, sign, 0.0, 1.0, 0.0
    # mismatch w = target / current, split in two halves h (w = h^2)
    w_c = t_c * p_c + t_s * p_s
    w_s = t_s * p_c - t_c * p_s
    h_c, h_s = _unit(1.0 + w_c, w_s)
    a_c = ua_c * h_c - ua_s * h_s            # e^(ia) h
    a_s = ua_c * h_s + ua_s * h_c
    g_c = ug_c * h_c - sign * ug_s * h_s     # e^(ig) h (cos b >= 0) or e^(ig) conj(h) (cos b < 0)
    g_s = ug_s * h_c + sign * ug_c * h_s
    b_c, b_s = _unit(R[2, 2], a_c * R[0, 2] + a_s * R[1, 2])
    return a_c, a_s, b_c, b_s, g_c, g_s


@nb.njit(cache=True, inline="always", boundscheck=False)
def _rotate_zyz_chunk(Rs, x, order, ps, pn, pp, pv, ms, mn, mp, mv, out, lo, hi):
    """out[k, r] = D(Rs[k]) x[k, r] for k in [lo, hi), via R = Rz(alpha) Ry(beta) Rz(gamma), Ry(b) = X Rz(b) X^T.

    X = Rx(-90 deg); (ps, pn, pp, pv) is D(X) and (ms, mn, mp, mv) is D(X^T) in strided-row form. Scratch
    buffers are allocated once per chunk of rotations, not per rotation.
    """
    rows = x.shape[1]
    n = order * order
    csa = np.empty(order)
    sna = np.empty(order)
    csb = np.empty(order)
    snb = np.empty(order)
    csg = np.empty(order)
    sng = np.empty(order)
    t1 = np.empty(n)
    t2 = np.empty(n)
    for k in range(lo, hi):
        a_c, a_s, b_c, b_s, g_c, g_s = _zyz_phasors(Rs[k])
        _cos_sin_multiples(a_c, a_s, order, csa, sna)
        _cos_sin_multiples(b_c, b_s, order, csb, snb)
        _cos_sin_multiples(g_c, g_s, order, csg, sng)
        for r in range(rows):
            _rotate_z_row(x[k, r], order, csg, sng, t1)
            _apply_strided_row(ms, mn, mp, mv, t1, t2)
            _rotate_z_row(t2, order, csb, snb, t1)
            _apply_strided_row(ps, pn, pp, pv, t1, t2)
            _rotate_z_row(t2, order, csa, sna, out[k, r])


@nb.njit(cache=True, boundscheck=False)
def _rotate_zyz_ser(Rs, x, order, ps, pn, pp, pv, ms, mn, mp, mv, out):
    _rotate_zyz_chunk(Rs, x, order, ps, pn, pp, pv, ms, mn, mp, mv, out, 0, Rs.shape[0])


def _lanes_for(order: int) -> int:
    """Rotations processed together: the fixed sparse products then vectorise across them. Two (n, lanes)
    scratch blocks should stay in L1/L2: 32 lanes up to order 8, then 16."""
    return 32 if order <= 8 else 16


@nb.njit(cache=True, inline="always", boundscheck=False, fastmath=True)
def _z_lanes(src, cs, sn, order, nl, dst):
    """dst = Dz(t) src for nl lanes (columns): per lane cs[m, b] = cos(m t_b), sn[m, b] = sin(m t_b)."""
    for l in range(order):
        base = l * l + l
        for b in range(nl):
            dst[base, b] = src[base, b]
        for m in range(1, l + 1):
            for b in range(nl):
                a = src[base + m, b]
                c = src[base - m, b]
                dst[base + m, b] = a * cs[m, b] - c * sn[m, b]
                dst[base - m, b] = a * sn[m, b] + c * cs[m, b]


@nb.njit(cache=True, inline="always", boundscheck=False, fastmath=True)
def _strided_lanes(start, count, ptr, val, src, nl, dst):
    """dst = A src for nl lanes, A in strided-row form (see _apply_strided_row)."""
    for i in range(start.shape[0]):
        for b in range(nl):
            dst[i, b] = 0.0
        p = ptr[i]
        j = start[i]
        for t in range(count[i]):
            v = val[p + t]
            jj = j + 2 * t
            for b in range(nl):
                dst[i, b] += v * src[jj, b]


@nb.njit(cache=True, inline="always", boundscheck=False, fastmath=True)
def _rotate_zyz_lanes(Rs, x, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out, lo, hi, lanes):
    """Rotate lanes [lo, hi) of x (m * rows, n): lane q is row q % rows of rotation q // rows.

    Lanes are processed `lanes` at a time in (n, lanes) scratch, so every loop over the fixed sparse matrices
    runs across lanes (contiguous, vectorisable).
    """
    n = order * order
    t1 = np.empty((n, lanes))
    t2 = np.empty((n, lanes))
    ca = np.empty((order, lanes))
    sa = np.empty((order, lanes))
    cb = np.empty((order, lanes))
    sb = np.empty((order, lanes))
    cg = np.empty((order, lanes))
    sg = np.empty((order, lanes))
    tmpc = np.empty(order)
    tmps = np.empty(order)
    for q0 in range(lo, hi, lanes):
        nl = min(lanes, hi - q0)
        for b in range(nl):
            q = q0 + b
            a_c, a_s, b_c, b_s, g_c, g_s = _zyz_phasors(Rs[q // rows])
            _cos_sin_multiples(a_c, a_s, order, tmpc, tmps)
            for mm in range(order):
                ca[mm, b] = tmpc[mm]
                sa[mm, b] = tmps[mm]
            _cos_sin_multiples(b_c, b_s, order, tmpc, tmps)
            for mm in range(order):
                cb[mm, b] = tmpc[mm]
                sb[mm, b] = tmps[mm]
            _cos_sin_multiples(g_c, g_s, order, tmpc, tmps)
            for mm in range(order):
                cg[mm, b] = tmpc[mm]
                sg[mm, b] = tmps[mm]
            for i in range(n):
                t1[i, b] = x[q, i]
        _z_lanes(t1, cg, sg, order, nl, t2)
        _strided_lanes(ms, mn, mp, mv, t2, nl, t1)
        _z_lanes(t1, cb, sb, order, nl, t2)
        _strided_lanes(ps, pn, pp, pv, t2, nl, t1)
        _z_lanes(t1, ca, sa, order, nl, t2)
        for b in range(nl):
            for i in range(n):
                out[q0 + b, i] = t2[i, b]


@nb.njit(cache=True, parallel=True, boundscheck=False, fastmath=True)
def _rotate_lanes_par(Rs, x, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out, nchunks, lanes):
    nq = x.shape[0]
    for ch in nb.prange(nchunks):
        lo = ch * nq // nchunks
        hi = (ch + 1) * nq // nchunks
        _rotate_zyz_lanes(Rs, x, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out, lo, hi, lanes)


@nb.njit(cache=True, boundscheck=False, fastmath=True)
def _rotate_lanes_ser(Rs, x, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out, lanes):
    _rotate_zyz_lanes(Rs, x, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out, 0, x.shape[0], lanes)


def _blocks_to_strided(blk: np.ndarray, order: int):
    """Strided-row form (start, count, ptr, val) of the block-diagonal matrix given by packed blocks.

    Entries below 1e-15 are the rounding noise of structural zeros (rows have unit norm) and are dropped; the
    kept entries of each row must sit at one stride-2 run of columns, which holds for D(Rx(+-90 deg)).
    """
    off = _block_offsets(order)
    start, count, ptr, val = [], [], [], []
    for l in range(order):
        wl = 2 * l + 1
        b = blk[off[l]:off[l + 1]].reshape(wl, wl)
        for i in range(wl):
            keep = np.flatnonzero(np.abs(b[i]) > 1e-15)
            j0, j1 = int(keep[0]), int(keep[-1])
            cols = np.arange(j0, j1 + 1, 2)
            assert set(keep.tolist()) <= set(cols.tolist()), "row entries are not a stride-2 run"
            start.append(l * l + j0)
            count.append(len(cols))
            ptr.append(len(val))
            val.extend(b[i, cols])
    out = (np.array(start, dtype=np.int64), np.array(count, dtype=np.int64), np.array(ptr, dtype=np.int64),
           np.array(val, dtype=np.float64))
    for t in out:
        t.flags.writeable = False
    return out


@lru_cache(maxsize=None)
def _x90_strided(order: int):
    """D(Rx(-90 deg)) and D(Rx(+90 deg)) for `order` bands in strided-row form (inverses of each other)."""
    xm90 = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # Rx(-90 deg)
    return (_blocks_to_strided(ir_band_blocks(xm90, order), order),
            _blocks_to_strided(ir_band_blocks(xm90.T, order), order))


def rotate_zyz_into(Rs: np.ndarray, x: np.ndarray, order: int, out: np.ndarray) -> None:
    """out[k] = rows of x[k] (m, rows, n) float64 rotated by Rs[k] (m, 3, 3) float64 (C-contiguous)."""
    (ps, pn, pp, pv), (ms, mn, mp, mv) = _x90_strided(order)
    m, rows, n = x.shape
    x2 = x.reshape(m * rows, n)
    out2 = out.reshape(m * rows, n)
    lanes = _lanes_for(order)
    if m * rows * n < PARALLEL_MIN:
        if m * rows < 4:       # one or a few vectors: the per-vector path has no transposes
            _rotate_zyz_ser(Rs, x, order, ps, pn, pp, pv, ms, mn, mp, mv, out)
        else:
            _rotate_lanes_ser(Rs, x2, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out2, lanes)
        return
    nchunks = max(1, min(m * rows // lanes, 8 * nb.get_num_threads()))
    _rotate_lanes_par(Rs, x2, rows, order, ps, pn, pp, pv, ms, mn, mp, mv, out2, nchunks, lanes)


@nb.njit(cache=True, inline="always")
def _check_one(Rs, k, tol, status):
    """status[k] = 0 (rotation), 1 (non-finite), 2 (not orthonormal within tol), 3 (det < 0: a reflection)."""
    R = Rs[k]
    st = 0
    for i in range(3):
        for j in range(3):
            if not np.isfinite(R[i, j]):
                st = 1
    if st == 0:
        for i in range(3):
            for j in range(3):
                g = R[0, i] * R[0, j] + R[1, i] * R[1, j] + R[2, i] * R[2, j]
                if abs(g - (1.0 if i == j else 0.0)) > tol:
                    st = 2
        if st == 0:
            det = (R[0, 0] * (R[1, 1] * R[2, 2] - R[1, 2] * R[2, 1])
                   - R[0, 1] * (R[1, 0] * R[2, 2] - R[1, 2] * R[2, 0])
                   + R[0, 2] * (R[1, 0] * R[2, 1] - R[1, 1] * R[2, 0]))
            if det < 0.0:
                st = 3
    status[k] = st


@nb.njit(cache=True, parallel=True)
def _check_rotations_par(Rs, tol, status):
    for k in nb.prange(Rs.shape[0]):
        _check_one(Rs, k, tol, status)


@nb.njit(cache=True)
def _check_rotations_ser(Rs, tol, status):
    for k in range(Rs.shape[0]):
        _check_one(Rs, k, tol, status)


def check_rotations(Rs: np.ndarray, tol: float) -> np.ndarray:
    """(m,) int8 status per rotation of Rs (m, 3, 3) float64; see _check_one."""
    status = np.empty(Rs.shape[0], dtype=np.int8)
    kernel = _check_rotations_par if Rs.shape[0] >= 4096 else _check_rotations_ser
    kernel(Rs, tol, status)
    return status


# ----------------------------------------------------------------------------------------------------------------
# Triple products (product.py)
# ----------------------------------------------------------------------------------------------------------------

@nb.njit(cache=True, boundscheck=False)
def triple_product_into(ti, tj, tk, tv, f, g, out):
    """out[k, c] += G_ijk f[i, c] g[j, c] over the table entries (sorted by k); f, g, out (n, c) float64.

    Each run of equal k is summed in registers; RGB (c = 3) is unrolled, the common case.
    """
    ne = tv.shape[0]
    nc = out.shape[1]
    if nc == 3:
        e = 0
        while e < ne:
            k = tk[e]
            a0 = 0.0
            a1 = 0.0
            a2 = 0.0
            while e < ne and tk[e] == k:
                i = ti[e]
                j = tj[e]
                v = tv[e]
                a0 += v * f[i, 0] * g[j, 0]
                a1 += v * f[i, 1] * g[j, 1]
                a2 += v * f[i, 2] * g[j, 2]
                e += 1
            out[k, 0] += a0
            out[k, 1] += a1
            out[k, 2] += a2
        return
    for c in range(nc):
        e = 0
        while e < ne:
            k = tk[e]
            acc = 0.0
            while e < ne and tk[e] == k:
                acc += tv[e] * f[ti[e], c] * g[tj[e], c]
                e += 1
            out[k, c] += acc
