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

import numba as nb
import numpy as np

from ..errors import PrtkitError
from ..sh import eval_sh
from ..sh.jit import legendre_tables, sh_row as _eval_sh_row
from .zhfit import band_scale

__all__ = ["prepare", "full_radiance", "shade_full", "shade_tables", "latlong_tables", "cube_tables", "basis_tables", "table_radiance", "radiance"]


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


@nb.njit(cache=True, inline="always")
def _atan2(y, x):
    """atan2(y, x) to 1.7e-6 rad without libm: octant reduction and an odd degree-11 polynomial for atan on
    [0, 1] (max error 1.66e-6, measured on 2e5 points; 2e-5 of a 64x32 table's texel). libm's arccos and
    arctan2 cost more than the six bilinear lookups of a lobe, so they set the speed of the table path."""
    ax, ay = abs(x), abs(y)
    mx, mn = max(ax, ay), min(ax, ay)
    if mx == 0.0:
        return 0.0
    a = mn / mx
    a2 = a * a
    r = a * (0.99997726 + a2 * (-0.33262347 + a2 * (0.19354346 + a2 * (-0.11643287 + a2 * (0.05265332
                                                                                       - a2 * 0.01172120)))))
    if ay > ax:
        r = 0.5 * np.pi - r
    if x < 0.0:
        r = np.pi - r
    return -r if y < 0.0 else r


@nb.njit(cache=True, inline="always")
def _latlong_taps(H, W, x, y, z):
    """Flat texel indices (4,) and bilinear weights (4,) of direction (x, y, z) in a lat-long table."""
    th = _atan2(np.sqrt(x * x + z * z), y)              # = arccos(y / |d|), in [0, pi]
    ph = _atan2(z, x)
    if ph < 0.0:
        ph += 2.0 * np.pi
    fy = th / np.pi * (H - 1)
    fx = ph / (2.0 * np.pi) * W
    j0 = min(int(fy), H - 2)
    i0 = int(fx) % W
    ty = fy - j0
    tx = fx - np.floor(fx)
    i1 = (i0 + 1) % W
    return (j0 * W + i0, j0 * W + i1, (j0 + 1) * W + i0, (j0 + 1) * W + i1,
            (1 - ty) * (1 - tx), (1 - ty) * tx, ty * (1 - tx), ty * tx)


@nb.njit(cache=True, inline="always")
def _cube_taps(R, x, y, z):
    """Flat texel indices and bilinear weights of direction (x, y, z) in a bordered cube, faces (R+2)^2."""
    size = R - 2
    ax, ay, az = abs(x), abs(y), abs(z)
    if ax >= ay and ax >= az:
        if x > 0:
            f, u, v = 0, -z / ax, -y / ax
        else:
            f, u, v = 1, z / ax, -y / ax
    elif ay >= az:
        if y > 0:
            f, u, v = 2, x / ay, z / ay
        else:
            f, u, v = 3, x / ay, -z / ay
    else:
        if z > 0:
            f, u, v = 4, x / az, -y / az
        else:
            f, u, v = 5, -x / az, -y / az
    fx = (u + 1.0) * 0.5 * size + 0.5
    fy = (v + 1.0) * 0.5 * size + 0.5
    i0 = min(int(fx), size)
    j0 = min(int(fy), size)
    tx = fx - i0
    ty = fy - j0
    base = f * R * R
    return (base + j0 * R + i0, base + j0 * R + i0 + 1, base + (j0 + 1) * R + i0, base + (j0 + 1) * R + i0 + 1,
            (1 - ty) * (1 - tx), (1 - ty) * tx, ty * (1 - tx), ty * tx)


@nb.njit(cache=True, parallel=True, boundscheck=False, fastmath=True)
def _table_kernel(axes, zh, tab, cube, H, W, out):
    """tab (texels, order, 3) float32, flattened lat-long (H x W) or bordered cube (6 x H x H, W = H)."""
    n_s, N = axes.shape[0], axes.shape[1]
    c = zh.shape[2]
    order = zh.shape[3]
    for p in nb.prange(n_s):
        r0 = 0.0
        r1 = 0.0
        r2 = 0.0
        for k in range(N):
            x, y, z = axes[p, k, 0], axes[p, k, 1], axes[p, k, 2]
            if cube:
                a, b, cc, d, wa, wb, wc, wd = _cube_taps(H, x, y, z)
            else:
                a, b, cc, d, wa, wb, wc, wd = _latlong_taps(H, W, x, y, z)
            for l in range(order):
                f0 = wa * tab[a, l, 0] + wb * tab[b, l, 0] + wc * tab[cc, l, 0] + wd * tab[d, l, 0]
                f1 = wa * tab[a, l, 1] + wb * tab[b, l, 1] + wc * tab[cc, l, 1] + wd * tab[d, l, 1]
                f2 = wa * tab[a, l, 2] + wb * tab[b, l, 2] + wc * tab[cc, l, 2] + wd * tab[d, l, 2]
                if c == 3:
                    r0 += zh[p, k, 0, l] * f0
                    r1 += zh[p, k, 1, l] * f1
                    r2 += zh[p, k, 2, l] * f2
                else:
                    z0 = zh[p, k, 0, l]
                    r0 += z0 * f0
                    r1 += z0 * f1
                    r2 += z0 * f2
        out[p, 0] = r0
        out[p, 1] = r1
        out[p, 2] = r2


@nb.njit(cache=True, boundscheck=False)
def _taps_kernel(q, cube, H, W, idx, wt):
    for p in range(q.shape[0]):
        if cube:
            r = _cube_taps(H, q[p, 0], q[p, 1], q[p, 2])
        else:
            r = _latlong_taps(H, W, q[p, 0], q[p, 1], q[p, 2])
        idx[p, 0], idx[p, 1], idx[p, 2], idx[p, 3] = r[0], r[1], r[2], r[3]
        wt[p, 0], wt[p, 1], wt[p, 2], wt[p, 3] = r[4], r[5], r[6], r[7]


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
    idx = np.empty((len(q), 4), np.int64)
    wt = np.empty((len(q), 4))
    _taps_kernel(q, kind == "cube", H, W, idx, wt)
    B = sp.csr_matrix((wt.ravel(), (np.repeat(np.arange(len(q)), 4), idx.ravel())), shape=(len(q), nt))
    eps = 1e-5 * 4.0 * np.pi / nt
    A = (B.T @ sp.diags(w) @ B + eps * sp.identity(nt)).tocsc()
    rhs = B.T @ (w[:, None] * eval_sh(q, order)) + eps * eval_sh(texel_dirs, order)
    T = splu(A).solve(np.ascontiguousarray(rhs))
    T.flags.writeable = False
    return T


def table_radiance(model, tables: np.ndarray, light, frames=None) -> np.ndarray:
    """(n, 3) float32 exit radiance from band tables (`latlong_tables` or `cube_tables`): O(n) per lobe.

    `light` is needed only for the explicit linears (four coefficients, dotted directly).
    """
    axes, zh, lin = prepare(model, frames)
    return _finish(model, shade_tables(axes, zh, tables), lin, _light(light, model.order))


def shade_tables(axes, zh, tables) -> np.ndarray:
    """(n, 3) float64 lobe sum (8) from band tables: one bilinear lookup per lobe and band."""
    tab = np.ascontiguousarray(tables, dtype=np.float32)
    cube = tab.ndim == 5
    order = zh.shape[3]
    if tab.shape[-2] != order:
        raise PrtkitError(f"tables hold {tab.shape[-2]} bands, the model {order}")
    out = np.empty((len(axes), 3))
    H, W = (tab.shape[1], tab.shape[2]) if cube else (tab.shape[0], tab.shape[1])
    _table_kernel(np.ascontiguousarray(axes, np.float64), np.ascontiguousarray(zh, np.float64),
                  tab.reshape(-1, order, 3), cube, H, W, out)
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
