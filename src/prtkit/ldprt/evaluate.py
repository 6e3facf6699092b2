"""Shading an LDPRT model under distant SH lighting: full evaluation and light-specialised band tables.

Exit radiance of channel ch at sample p, light L (order**2, 3) in the world frame (Sloan et al. 2005, sec. 5;
the talk, "LDPRT Rendering"):

    L_o[p, ch] = sum_k sum_l z_pkl s_l sum_m Y_lm(a_pk) L_lm,ch      s_l = sqrt(4 pi / (2l+1))          (8)

(+ the explicit linears dotted with bands 0 and 1, times the albedo when it is kept apart).

*Full evaluation* computes Y(a_pk) for every lobe: O(n^2) per lobe for order n. *Light-specialised* evaluation
fills, once per frame, a table per band of the lit band sum

    f_l(d) = s_l sum_m Y_lm(d) L_lm                                                                    (9)

over directions, after which (8) is sum_k sum_l z_pkl f_l(a_pk): one lookup per band, O(n) per lobe. The talk
suggests a 64x32 latitude-longitude table (no border needed: it wraps in longitude, and its first and last rows
sit on the poles, where every column holds the same value, so bilinear lookup is exact there) or small cube maps
with a one-texel border (each face of R x R texels stored as (R+2) x (R+2), the border holding the values just
beyond the face edge, so bilinear lookup never reads across faces).
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numba as nb
import numpy as np

from ..errors import PrtkitError
from ..sh import eval_sh
from ..sh.jit import legendre_tables, sh_row as _eval_sh_row
from .zhfit import band_scale

__all__ = ["prepare", "full_radiance", "shade_full", "shade_tables", "latlong_tables", "cube_tables", "basis_tables",
           "table_radiance", "radiance", "analytic_bands", "pack_tables", "pack_zh", "TableZH", "LANES"]


def _light(light, order: int) -> np.ndarray:
    L = np.asarray(light, dtype=np.float64)
    if L.ndim != 2 or L.shape[1] != 3 or int(round(np.sqrt(L.shape[0]))) ** 2 != L.shape[0]:
        raise PrtkitError(f"lighting must have shape (order**2, 3), got {L.shape}")
    out = np.zeros((order * order, 3))
    m = min(order * order, L.shape[0])
    out[:m] = L[:m]
    return out


def prepare(model, frames=None) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """World lobe axes (n, N, 3) float64, ZH (n, N, c, order) float64 and world linears (n, c, 4) or None."""
    F = model.frames() if frames is None else frames
    return model.world_axes(F), np.ascontiguousarray(model.zh, np.float64), model.world_linear(F)


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _full_kernel(axes, zh, L, order, pmm, sq, a, ab, scale, out):
    n_s, N = axes.shape[0], axes.shape[1]
    c = zh.shape[2]
    n = order * order
    chunk = 256
    for ci in nb.prange((n_s + chunk - 1) // chunk):
        y = np.empty((N, n))
        for p in range(ci * chunk, min(n_s, (ci + 1) * chunk)):
            for ch in range(3):
                out[p, ch] = 0.0
            for k in range(N):
                _eval_sh_row(axes[p], k, order, pmm, sq, a, ab, y)
                for l in range(order):
                    for ch in range(3):
                        cz = ch if c == 3 else 0
                        zs = zh[p, k, cz, l] * scale[l]
                        acc = 0.0
                        for i in range(l * l, (l + 1) * (l + 1)):
                            acc += y[k, i] * L[i, ch]
                        out[p, ch] += zs * acc


def _finish(model, rad, linear, L):
    if linear is not None:
        c = linear.shape[1]
        lin = np.einsum("pci,ik->pck", linear, L[:4])
        rad += lin[:, np.arange(3) if c == 3 else np.zeros(3, int), np.arange(3)]
    if not model.albedo_applied:
        rad *= model.albedo
    return rad.astype(np.float32)


def full_radiance(model, light, frames=None) -> np.ndarray:
    """(n, 3) float32 exit radiance by full evaluation of (8) (compiled, all cores).

    Parameters
    ----------
    model : LDPRTData
    light : (m, 3) radiance SH coefficients (bands beyond the model's order dropped, missing ones zero)
    frames : (n, 3, 3), optional
        Posed sample frames (default: rest).
    """
    axes, zh, lin = prepare(model, frames)
    L = _light(light, model.order)
    return _finish(model, shade_full(axes, zh, L), lin, L)


def shade_full(axes, zh, L) -> np.ndarray:
    """(n, 3) float64 lobe sum (8) by full evaluation, for world axes (n, N, 3) and zh (n, N, c, order)."""
    order = zh.shape[3]
    pmm, sq, a, ab = legendre_tables(order)
    out = np.empty((len(axes), 3))
    _full_kernel(np.ascontiguousarray(axes, np.float64), np.ascontiguousarray(zh, np.float64),
                 np.ascontiguousarray(L, np.float64), order, pmm, sq, a, ab, band_scale(order), out)
    return out


def _lit_bands(T: np.ndarray, L: np.ndarray, order: int) -> np.ndarray:
    """(texels, order, 3) f_l of eq. (9) from basis tables T (texels, order**2) (`basis_tables`)."""
    out = np.empty((len(T), order, 3))
    s = band_scale(order)
    for l in range(order):
        sl = slice(l * l, (l + 1) * (l + 1))
        out[:, l] = s[l] * (T[:, sl] @ L[sl])
    return out


def _latlong_dirs(height: int, width: int) -> np.ndarray:
    """(height, width, 3) texel directions of a lat-long table (see `latlong_tables`)."""
    th = np.pi * np.arange(height) / (height - 1)
    ph = 2 * np.pi * np.arange(width) / width
    st, ct = np.sin(th)[:, None], np.cos(th)[:, None]
    return np.stack([st * np.cos(ph)[None], np.broadcast_to(ct, (height, width)), st * np.sin(ph)[None]], axis=-1)


def latlong_tables(light, order: int, width: int = 64, height: int = 32) -> np.ndarray:
    """(height, width, order, 3) float32 band tables (9) on a lat-long grid, +Y up (docs/conventions.md).

    Row j is at polar angle theta = pi j / (height - 1) from +Y (rows 0 and height-1 on the poles), column i at
    azimuth phi = 2 pi i / width, d = (sin theta cos phi, cos theta, sin theta sin phi); longitude wraps. Band l
    holds the least-squares table of f_l for bilinear lookup (`basis_tables`, eq. 10), not point samples.
    """
    T = basis_tables(order, "latlong", (height, width))
    return _lit_bands(T, _light(light, order), order).reshape(height, width, order, 3).astype(np.float32)


#: Cube faces: (major axis, u axis, v axis) for +X, -X, +Y, -Y, +Z, -Z; d = major + u_coord u + v_coord v.
_FACES = np.array([
    [[1, 0, 0], [0, 0, -1], [0, -1, 0]], [[-1, 0, 0], [0, 0, 1], [0, -1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, 1]], [[0, -1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, 0, 1], [1, 0, 0], [0, -1, 0]], [[0, 0, -1], [-1, 0, 0], [0, -1, 0]]], dtype=np.float64)


def _cube_dirs(size: int) -> np.ndarray:
    """(6, size+2, size+2, 3) unit texel directions of a bordered cube (see `cube_tables`)."""
    c = -1.0 + (np.arange(size + 2) - 0.5) * 2.0 / size
    uu, vv = np.meshgrid(c, c, indexing="xy")                # [j, i]
    d = (_FACES[:, 0, None, None, :] + uu[None, :, :, None] * _FACES[:, 1, None, None, :]
         + vv[None, :, :, None] * _FACES[:, 2, None, None, :])
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def cube_tables(light, order: int, size: int = 16) -> np.ndarray:
    """(6, size+2, size+2, order, 3) float32 band tables (9) on a cube with a one-texel border.

    Texel (i, j) of a face, i, j = 0..size+1, is centred at face coordinates u = -1 + (i - 0.5) 2/size (row j
    likewise for v): i = 0 and size+1 lie just beyond the face edge and hold the function there (the border).
    Each band holds the least-squares table for bilinear lookup (`basis_tables`, eq. 10).
    """
    T = basis_tables(order, "cube", (size + 2, size + 2))
    return _lit_bands(T, _light(light, order), order).reshape(6, size + 2, size + 2, order, 3).astype(np.float32)


# The tap computations run in float32 (8 lanes a vector instead of 4): a texel coordinate below 64 keeps 2e-6
# of a texel, far under the tables' error; every constant is float32 so that nothing is promoted to float64.
_F = np.float32
_PI, _HALF_PI, _TWO_PI = _F(np.pi), _F(0.5 * np.pi), _F(2.0 * np.pi)
_ATAN = tuple(_F(c) for c in (0.99997726, -0.33262347, 0.19354346, -0.11643287, 0.05265332, -0.01172120))
_ONE, _HALF, _ZERO, _TINY = _F(1.0), _F(0.5), _F(0.0), _F(1e-30)


@nb.njit(cache=True, inline="always")
def _atan2(y, x):
    """atan2(y, x) (float32) to 1.7e-6 rad without libm: octant reduction and an odd degree-11 polynomial for
    atan on [0, 1] (max error 1.66e-6, measured on 2e5 points; 2e-5 of a 64x32 table's texel). libm's arccos
    and arctan2 cost more than the six bilinear lookups of a lobe, so they set the speed of the table path.
    Written without branches (each `if` is a select) so that a loop over many directions vectorises."""
    ax, ay = abs(x), abs(y)
    mx, mn = max(ax, ay), min(ax, ay)
    a = mn / max(mx, _TINY)
    a2 = a * a
    c0, c1, c2, c3, c4, c5 = _ATAN
    r = a * (c0 + a2 * (c1 + a2 * (c2 + a2 * (c3 + a2 * (c4 + a2 * c5)))))
    r = _HALF_PI - r if ay > ax else r
    r = _PI - r if x < _ZERO else r
    return -r if y < _ZERO else r


@nb.njit(cache=True, inline="always")
def _latlong_taps(H, W, x, y, z):
    """Flat texel indices (4,) and bilinear weights (4,) of float32 direction (x, y, z) in a lat-long table."""
    th = _atan2(np.sqrt(x * x + z * z), y)              # = arccos(y / |d|), in [0, pi]
    ph = _atan2(z, x)
    ph = ph + _TWO_PI if ph < _ZERO else ph
    fy = th * (_F(H - 1) / _PI)
    fx = ph * (_F(W) / _TWO_PI)
    j0 = min(np.int32(fy), np.int32(H - 2))
    i0 = np.int32(fx)                                   # fx >= 0: truncation is floor
    tx = fx - _F(i0)
    ty = fy - _F(j0)
    i0 = i0 - np.int32(W) if i0 >= W else i0
    i1 = i0 + np.int32(1)
    i1 = np.int32(0) if i1 >= W else i1
    return (j0 * W + i0, j0 * W + i1, (j0 + 1) * W + i0, (j0 + 1) * W + i1,
            (_ONE - ty) * (_ONE - tx), (_ONE - ty) * tx, ty * (_ONE - tx), ty * tx)


@nb.njit(cache=True, inline="always")
def _cube_taps(R, x, y, z):
    """Flat texel indices and bilinear weights of float32 direction (x, y, z) in a bordered cube, faces
    (R+2)^2 (faces and coordinates as `_FACES`; selects instead of branches, so a loop over directions
    vectorises)."""
    size = R - 2
    ax, ay, az = abs(x), abs(y), abs(z)
    xm = (ax >= ay) & (ax >= az)
    ym = (ay > ax) & (ay >= az)
    m = ax if xm else az
    m = ay if ym else m
    inv = _ONE / m
    # +X: (-z, -y), -X: (z, -y); +Y: (x, z), -Y: (x, -z); +Z: (x, -y), -Z: (-x, -y)
    u = -z if x > _ZERO else z
    u = u if xm else (x if z > _ZERO else -x)
    u = x if ym else u
    v = z if y > _ZERO else -z
    v = v if ym else -y
    u *= inv
    v *= inv
    f = np.int32(4) + np.int32(z <= _ZERO)
    f = np.int32(x <= _ZERO) if xm else f
    f = np.int32(2) + np.int32(y <= _ZERO) if ym else f
    fx = (u + _ONE) * _F(0.5 * size) + _HALF
    fy = (v + _ONE) * _F(0.5 * size) + _HALF
    i0 = min(np.int32(fx), np.int32(size))
    j0 = min(np.int32(fy), np.int32(size))
    tx = fx - _F(i0)
    ty = fy - _F(j0)
    base = f * np.int32(R * R)
    return (base + j0 * R + i0, base + j0 * R + i0 + 1, base + (j0 + 1) * R + i0, base + (j0 + 1) * R + i0 + 1,
            (_ONE - ty) * (_ONE - tx), (_ONE - ty) * tx, ty * (_ONE - tx), ty * tx)


@nb.njit(cache=True, inline="always", fastmath=True, error_model="numpy")
def _block_taps(d, cube, H, W, idx, wt):
    """Taps of the directions d (3, B) float32 into idx (4, B) int32 and wt (4, B) float32: one loop with no
    branches over rows of plain float32, which LLVM vectorises across directions (from interleaved float64
    input it did not: 13.5 against 1.8 ns a direction, measured on one loaded core). The angles or the cube face cost more than the lookups they
    feed, so they are computed many at a time. The caller's error_model must be "numpy": a checked division
    (ZeroDivisionError) stops the vectoriser."""
    for q in range(d.shape[1]):
        if cube:
            a, b, c, e, wa, wb, wc, we = _cube_taps(H, d[0, q], d[1, q], d[2, q])
        else:
            a, b, c, e, wa, wb, wc, we = _latlong_taps(H, W, d[0, q], d[1, q], d[2, q])
        idx[0, q], idx[1, q], idx[2, q], idx[3, q] = a, b, c, e
        wt[0, q], wt[1, q], wt[2, q], wt[3, q] = wa, wb, wc, we


#: float32 lanes of one packed texel row: a 64-byte cache line, one AVX-512 register (`pack_tables`).
LANES = 16


def analytic_bands(light) -> tuple[np.ndarray, np.ndarray]:
    """Bands 0 and 1 of (9) in closed form: f_0 = c0 (3,) and f_1(d) = V d with V (3, 3) float64 (rows RGB).

    s_0 Y_00 = 1, so f_0 = L_00; with the Condon-Shortley phase (Y_1-1, Y_10, Y_11) = sqrt(3 / (4 pi)) (-y, z, -x)
    and s_1 = sqrt(4 pi / 3), f_1(d) = -L_1-1 y + L_10 z - L_11 x, a dot product (docs/ldprt.md, eq. 11). No table
    is needed for them: a lobe's bands 0-1 cost 3 multiply-adds per channel, and they are exact.

    Examples
    --------
    >>> L = np.zeros((9, 3)); L[0] = 2.0; L[2, 0] = 1.0          # L_10 (the z term) in red
    >>> c0, V = analytic_bands(L)
    >>> c0.tolist(), (V[0] + 0.0).tolist()
    ([2.0, 2.0, 2.0], [0.0, 0.0, 1.0])
    """
    L = np.asarray(light, np.float64)
    return L[0].copy(), np.stack([-L[3], -L[1], L[2]], axis=1)


def pack_tables(tables) -> np.ndarray:
    """(texels, P) float32 texel rows of bands 2..order-1 x RGB, zero-padded to P = a multiple of LANES.

    Lane ch (order - 2) + l - 2 of a row holds band l of channel ch (order 6: R2..R5 G2..G5 B2..B5 in 12 of 16
    lanes), so the four bilinear taps of a lobe are four contiguous row loads, and each channel's dot with the
    lobe's z_l (contiguous in `zh`) is over contiguous lanes; rows start on 64-byte boundaries (one cache line
    each at P = 16). Bands 0 and 1 are left out (`analytic_bands`).

    Examples
    --------
    >>> tab = np.arange(2 * 4 * 6 * 3, dtype=np.float32).reshape(2, 4, 6, 3)      # (H, W, order 6, RGB)
    >>> P = pack_tables(tab)
    >>> P.shape, P[0, :4].tolist() == tab[0, 0, 2:, 0].tolist(), bool((P[:, 12:] == 0).all())
    ((8, 16), True, True)
    """
    tab = np.asarray(tables, np.float32)
    order = tab.shape[-2]
    rows = tab.reshape(-1, order, 3)
    P = max(LANES, -(-3 * (order - 2) // LANES) * LANES)
    buf = np.empty(len(rows) * P + LANES, np.float32)
    off = (-buf.__array_interface__["data"][0] // 4) % LANES    # first lane on a 64-byte boundary
    out = buf[off:off + len(rows) * P].reshape(len(rows), P)
    _pack_kernel(rows, out)
    return out


@nb.njit(cache=True, boundscheck=False)
def _pack_kernel(rows, out):
    nb_ = rows.shape[1] - 2
    for t in range(rows.shape[0]):
        for i in range(out.shape[1]):
            out[t, i] = 0.0
        for ch in range(3):
            for l in range(nb_):
                out[t, ch * nb_ + l] = rows[t, l + 2, ch]


class TableZH(NamedTuple):
    """ZH coefficients laid out as the table kernel reads them (`pack_zh`): light- and frame-independent, so
    made once per model, like the texel rows once per light.

    Attributes
    ----------
    z0 : (n, 3) float64
        sum_k z_pk0 per channel: band 0 is the constant f_0, so the lobes' band-0 terms add up before shading.
    z1 : (n, N, 3) float64
        z_pk1 per channel (band 1, dotted with the lobe axis in closed form, kept float64 so that bands 0-1 stay
        exact).
    zt : (n, N, P) float32
        Bands 2..order-1 per lobe in the lanes of `pack_tables` (lane ch (order - 2) + l - 2), zero-padded to P;
        one lane-wise multiply of a lobe's bilinear row by its zt row is then the whole dot with z_l. Rows start on
        64-byte boundaries. float32 holds the `.ldprt` file's half floats exactly.
    order : int
    """

    z0: np.ndarray
    z1: np.ndarray
    zt: np.ndarray
    order: int


def _aligned(shape, dtype=np.float32) -> np.ndarray:
    """An uninitialised C-contiguous array whose first element is on a 64-byte boundary."""
    size = int(np.prod(shape))
    itemsize = np.dtype(dtype).itemsize
    buf = np.empty(size + 64 // itemsize, dtype)
    off = (-buf.__array_interface__["data"][0] // itemsize) % (64 // itemsize)
    return buf[off:off + size].reshape(shape)


def pack_zh(zh) -> TableZH:
    """`TableZH` of zh (n, N, c, order), c = 1 (grey, used for every channel) or 3, any float dtype.

    Examples
    --------
    >>> zh = np.arange(2 * 3 * 6, dtype=np.float64).reshape(1, 2, 3, 6)      # 1 sample, 2 lobes, RGB, order 6
    >>> z = pack_zh(zh)
    >>> z.z0.tolist(), z.zt.shape, z.zt[0, 1, 4:8].tolist() == zh[0, 1, 1, 2:].tolist()
    ([[18.0, 30.0, 42.0]], (1, 2, 16), True)
    """
    zh = np.asarray(zh)
    if zh.ndim != 4 or zh.shape[2] not in (1, 3) or zh.shape[3] < 2:
        raise PrtkitError(f"zh must have shape (n, N, 1 or 3, order >= 2), got {zh.shape}")
    n, N, c, order = zh.shape
    P = max(LANES, -(-3 * (order - 2) // LANES) * LANES)
    z0, z1, zt = np.empty((n, 3)), np.empty((n, N, 3)), _aligned((n, N, P))
    # numba has no float16: the file's half floats widen to float32 exactly
    dtype = zh.dtype if zh.dtype in (np.float32, np.float64) else np.float32
    _pack_zh_kernel(np.ascontiguousarray(zh, dtype), z0, z1, zt)
    return TableZH(z0, z1, zt, order)


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _pack_zh_kernel(zh, z0, z1, zt):
    n, N, c, order = zh.shape
    nb_ = order - 2
    for p in nb.prange(n):
        for ch in range(3):
            cz = ch if c == 3 else 0
            s = 0.0
            for k in range(N):
                s += zh[p, k, cz, 0]
                z1[p, k, ch] = zh[p, k, cz, 1]
                for l in range(nb_):
                    zt[p, k, ch * nb_ + l] = zh[p, k, cz, l + 2]
            z0[p, ch] = s
        for k in range(N):
            for i in range(3 * nb_, zt.shape[2]):
                zt[p, k, i] = 0.0


@nb.njit(cache=True, parallel=True, boundscheck=False, fastmath=True, error_model="numpy")
def _table_kernel(axes, z0, z1, zt, nb_, tab, c0, V, cube, H, W, out):
    """Eq. (8) from packed rows `tab` (texels, P) float32 (`pack_tables`) of a flattened lat-long (H x W) or
    bordered cube (6 x H x H, W = H) and the packed coefficients z0, z1, zt (`TableZH`), bands 0-1 from c0 (3,),
    V (3, 3) (`analytic_bands`), nb_ = order - 2 bands per channel in the lanes. Per block of samples: the taps of
    all its lobes (vectorised, `_block_taps`), then per lobe one loop over the lanes: four row loads and FMAs, the
    product with the lobe's zt row, and three sums of it, each over one channel's lanes (weighted by 0/1 lane
    masks). The loop stores nothing, so LLVM vectorises it without the run-time overlap checks it puts in front of
    a loop that accumulates into an array (those checks, per lobe, cost more than the lookups: 3.8 against 2.9 ms
    for 3 lobes on 40,172 samples, one thread), and the texel indices are unsigned, which spares the
    negative-index wrap-around of every row lookup (2.6 against 3.1 ms). Lanes are float32, bands 0-1 float64."""
    n_s, N = axes.shape[0], axes.shape[1]
    P = tab.shape[1]
    chunk = 256
    for ci in nb.prange((n_s + chunk - 1) // chunk):
        p0, p1 = ci * chunk, min(n_s, (ci + 1) * chunk)
        msk = np.zeros((3, P), np.float32)                 # lane masks of the three channels
        for ch in range(3):
            for l in range(nb_):
                msk[ch, ch * nb_ + l] = 1.0
        dirs = np.empty((3, (p1 - p0) * N), np.float32)        # the block's axes as float32 rows
        for p in range(p0, p1):
            for k in range(N):
                for e in range(3):
                    dirs[e, (p - p0) * N + k] = axes[p, k, e]
        idx = np.empty((4, (p1 - p0) * N), np.uint32)     # unsigned: no negative-index wrap per lookup
        wt = np.empty((4, (p1 - p0) * N), np.float32)
        _block_taps(dirs, cube, H, W, idx, wt)
        for p in range(p0, p1):
            m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0     # sum_k z_pk1 a_pk per channel
            r0 = r1 = r2 = np.float32(0.0)
            for k in range(N):
                q = (p - p0) * N + k
                a, b, cc, d = idx[0, q], idx[1, q], idx[2, q], idx[3, q]
                fa, fb, fc, fd = wt[0, q], wt[1, q], wt[2, q], wt[3, q]
                zr, ta, tb, tc, td = zt[p, k], tab[a], tab[b], tab[cc], tab[d]
                for i in range(P):                     # vectorised over the lanes; reductions only, no stores
                    v = zr[i] * (fa * ta[i] + fb * tb[i] + fc * tc[i] + fd * td[i])
                    r0 += v * msk[0, i]
                    r1 += v * msk[1, i]
                    r2 += v * msk[2, i]
                x, y, z = axes[p, k, 0], axes[p, k, 1], axes[p, k, 2]
                w0, w1, w2 = z1[p, k, 0], z1[p, k, 1], z1[p, k, 2]
                m00 += w0 * x
                m01 += w0 * y
                m02 += w0 * z
                m10 += w1 * x
                m11 += w1 * y
                m12 += w1 * z
                m20 += w2 * x
                m21 += w2 * y
                m22 += w2 * z
            # bands 0-1 (closed form, float64) plus the table bands
            out[p, 0] = z0[p, 0] * c0[0] + V[0, 0] * m00 + V[0, 1] * m01 + V[0, 2] * m02 + r0
            out[p, 1] = z0[p, 1] * c0[1] + V[1, 0] * m10 + V[1, 1] * m11 + V[1, 2] * m12 + r1
            out[p, 2] = z0[p, 2] * c0[2] + V[2, 0] * m20 + V[2, 1] * m21 + V[2, 2] * m22 + r2


@nb.njit(cache=True, boundscheck=False, error_model="numpy")
def _taps_kernel(q, cube, H, W, idx, wt):
    _block_taps(np.ascontiguousarray(q.T).astype(np.float32), cube, H, W, idx, wt)


@lru_cache(maxsize=8)
def basis_tables(order: int, kind: str, shape: tuple[int, int]) -> np.ndarray:
    """(texels, order**2) float64 least-squares tables of the SH basis for bilinear lookup (read-only, cached).

    Sampling f at the texel centres and interpolating bilinearly misses a smooth f by (1/2) t (1 - t) h^2 f''
    per axis; for a band-l function (lap Y_lm = -l (l + 1) Y_lm) that is a bias of about -h^2 l (l + 1) / 12
    times f plus a zero-mean ripple. Instead of point samples, each basis function gets the texel values T_lm
    whose bilinear lookup B T_lm is closest to Y_lm over the sphere (a sparse linear least-squares problem,
    light-independent):

        T_lm = argmin_T  sum_q w_q ((B T)(d_q) - Y_lm(d_q))^2 + eps ||T - Y_lm(texels)||^2                (10)

    with a degree >= 300 quadrature (at least 4 nodes per texel along the equator) (Gauss-Legendre rings about +Y, the lat-long's own pole axis, so polar texels
    are sampled as densely as the rest) and a tiny ridge towards the point samples for texels that no lookup
    reaches. Because (9) is linear in Y, f_l = s_l sum_m L_lm T_lm is then the least-squares table of f_l for
    every light, and filling it costs what sampling costs. On the demo bake's 1-lobe fit under Uffizi this cuts
    the error of a 64x32 lat-long 2.6x and of a 16x16 cube 3.1x (benchmarks/ldprt_bench.py).

    Parameters
    ----------
    order : int
    kind : "latlong" or "cube"
    shape : (int, int)
        The table's (height, width) for a lat-long, (size + 2, size + 2) for a cube.

    Examples
    --------
    >>> T = basis_tables(3, "latlong", (8, 16))
    >>> T.shape, bool(np.allclose(T[:, 0], 0.5 / np.sqrt(np.pi)))   # the constant is represented exactly
    ((128, 9), True)
    """
    import scipy.sparse as sp
    from scipy.sparse.linalg import splu

    from ..sh import sphere_quadrature

    H, W = shape
    texel_dirs = (_latlong_dirs(H, W) if kind == "latlong" else _cube_dirs(H - 2)).reshape(-1, 3)
    nt = len(texel_dirs)
    q, w = sphere_quadrature(max(300, 4 * W if kind == "latlong" else 16 * (H - 2)))   # >= 4 nodes a texel
    q = np.ascontiguousarray(q[:, [1, 2, 0]])                       # quadrature rings about +Y
    idx = np.empty((4, len(q)), np.int32)
    wt = np.empty((4, len(q)), np.float32)
    _taps_kernel(q, kind == "cube", H, W, idx, wt)
    idx, wt = idx.T, wt.T
    B = sp.csr_matrix((wt.ravel(), (np.repeat(np.arange(len(q)), 4), idx.ravel())), shape=(len(q), nt))
    eps = 1e-5 * 4.0 * np.pi / nt
    A = (B.T @ sp.diags(w) @ B + eps * sp.identity(nt)).tocsc()
    rhs = B.T @ (w[:, None] * eval_sh(q, order)) + eps * eval_sh(texel_dirs, order)
    T = splu(A).solve(np.ascontiguousarray(rhs))
    T.flags.writeable = False
    return T


def table_radiance(model, tables: np.ndarray, light, frames=None) -> np.ndarray:
    """(n, 3) float32 exit radiance from band tables (`latlong_tables` or `cube_tables`): O(n) per lobe.

    `light` (the tables' light) gives bands 0 and 1, which are evaluated exactly (`analytic_bands`), and the
    explicit linears.
    """
    F = model.frames() if frames is None else frames
    L = _light(light, model.order)
    return _finish(model, shade_tables(model.world_axes(F), pack_zh(model.zh), tables, L), model.world_linear(F), L)


def shade_tables(axes, zh, tables, light) -> np.ndarray:
    """(n, 3) float64 lobe sum (8) from band tables: bands 0-1 in closed form from `light` (order**2, 3),
    bands >= 2 by one bilinear lookup per lobe (four packed texel rows, `pack_tables`).

    zh is (n, N, c, order) or, packed once ahead of many lights or poses, its `TableZH` (`pack_zh`); the packing
    is light- and pose-independent, like that of the tables (done here per call)."""
    tab = np.asarray(tables)
    cube = tab.ndim == 5
    z = zh if isinstance(zh, TableZH) else pack_zh(zh)
    order = z.order
    if tab.shape[-2] != order:
        raise PrtkitError(f"tables hold {tab.shape[-2]} bands, the model {order}")
    if z.zt.shape[:2] != np.shape(axes)[:2]:
        raise PrtkitError(f"zh holds {z.zt.shape[:2]} samples x lobes, the axes {np.shape(axes)[:2]}")
    c0, V = analytic_bands(_light(light, order))
    out = np.empty((len(axes), 3))
    H, W = (tab.shape[1], tab.shape[2]) if cube else (tab.shape[0], tab.shape[1])
    _table_kernel(np.ascontiguousarray(axes, np.float64), z.z0, z.z1, z.zt, order - 2, pack_tables(tab), c0, V,
                  cube, H, W, out)
    return out


def radiance(model, light, frames=None, method: str = "full") -> np.ndarray:
    """(n, 3) float32 exit radiance: method "full", "latlong" (64x32) or "cube" (16x16 with borders)."""
    if method == "full":
        return full_radiance(model, light, frames)
    if method == "latlong":
        return table_radiance(model, latlong_tables(light, model.order), light, frames)
    if method == "cube":
        return table_radiance(model, cube_tables(light, model.order), light, frames)
    raise PrtkitError(f"evaluation must be full, latlong or cube, got {method!r}")
