"""Ray directions for the transport simulation (docs/baking.md, "Sampling").

One stratified, cosine-weighted pattern of R directions in a local frame (z = normal) is shared by every
sample: a scrambled Sobol (0, 2)-sequence in [0, 1)^2 (Owen scrambling, scipy.stats.qmc), mapped to the unit disk
by Shirley and Chiu's concentric map and lifted to the hemisphere by Malley's method, so the pdf is cos(theta)/pi
and the diffuse estimator needs no weights (talk, "Diffuse PRT"):

    t_i = (rho / pi) Int Y_i(s) V(s) max(n.s, 0) ds  ~=  rho / R sum_j Y_i(s_j) V(s_j).

Any prefix of 2^k directions is itself a stratified net, so bounces can use the first `bounce_rays`.
Each sample's frame is twisted about its normal by an angle hashed from (seed, sample index): neighbours see
rotated copies of the pattern, so their errors are decorrelated (no structured banding) while every sample
keeps the stratification. Everything is deterministic for a given seed, whatever the chunking or threads.
"""

from __future__ import annotations

import warnings

import numpy as np
from numba import njit

__all__ = ["cosine_pattern", "sample_frames", "generate_rays", "STREAM_SOURCES", "STREAM_SAMPLES"]

#: Hash streams: twist angles of bounce-source vertices and of output samples are independent.
STREAM_SOURCES = 0x5EED50
STREAM_SAMPLES = 0x5A3B1E


def cosine_pattern(n: int, seed: int = 0) -> np.ndarray:
    """(n, 3) float64 unit directions in the local frame (z up), pdf cos(theta)/pi, stratified.

    Examples
    --------
    >>> d = cosine_pattern(1024, seed=0)
    >>> bool(np.all(d[:, 2] > 0)), round(float(d[:, 2].mean()), 2)     # E[cos] = 2/3 under cos/pi
    (True, 0.67)
    """
    from scipy.stats import qmc

    with warnings.catch_warnings():  # non-power-of-two counts lose a little balance; that is fine here
        warnings.simplefilter("ignore")
        u = qmc.Sobol(d=2, scramble=True, seed=np.random.default_rng([seed, 0x50B01])).random(n)
    # Shirley-Chiu concentric map [0,1)^2 -> disk (area-preserving, low distortion)
    a = 2.0 * u[:, 0] - 1.0
    b = 2.0 * u[:, 1] - 1.0
    r = np.where(np.abs(a) > np.abs(b), a, b)
    phi = np.where(np.abs(a) > np.abs(b), (np.pi / 4) * b / np.where(a == 0, 1, a),
                   np.pi / 2 - (np.pi / 4) * a / np.where(b == 0, 1, b))
    phi = np.where((a == 0) & (b == 0), 0.0, phi)
    x = r * np.cos(phi)
    y = r * np.sin(phi)
    z = np.sqrt(np.maximum(0.0, 1.0 - x * x - y * y))  # Malley: project the disk up to the hemisphere
    d = np.stack([x, y, z], axis=-1)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


@njit(cache=True, nogil=True)
def _splitmix64(x):
    x = (x + np.uint64(0x9E3779B97F4A7C15)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = x
    z = ((z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = ((z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    return z ^ (z >> np.uint64(31))


@njit(cache=True, nogil=True)
def _frames_kernel(normals, index, seed, stream, out):
    for p in range(normals.shape[0]):
        nx, ny, nz = normals[p, 0], normals[p, 1], normals[p, 2]
        # branchless orthonormal basis (Duff et al. 2017, "Building an Orthonormal Basis, Revisited")
        sign = 1.0 if nz >= 0.0 else -1.0
        a = -1.0 / (sign + nz)
        b = nx * ny * a
        t1x, t1y, t1z = 1.0 + sign * nx * nx * a, sign * b, -sign * nx
        t2x, t2y, t2z = b, sign + ny * ny * a, -ny
        h = _splitmix64(np.uint64(seed) * np.uint64(0x100000001B3) ^ np.uint64(stream) ^
                        (np.uint64(index[p]) << np.uint64(20)))
        ang = 2.0 * np.pi * (float(h >> np.uint64(11)) * (1.0 / 9007199254740992.0))
        c, s = np.cos(ang), np.sin(ang)
        # columns: twisted tangent, twisted bitangent, normal (a proper rotation: t1 x t2 = n)
        out[p, 0, 0] = c * t1x + s * t2x
        out[p, 1, 0] = c * t1y + s * t2y
        out[p, 2, 0] = c * t1z + s * t2z
        out[p, 0, 1] = -s * t1x + c * t2x
        out[p, 1, 1] = -s * t1y + c * t2y
        out[p, 2, 1] = -s * t1z + c * t2z
        out[p, 0, 2] = nx
        out[p, 1, 2] = ny
        out[p, 2, 2] = nz


def sample_frames(normals: np.ndarray, index=None, seed: int = 0, stream: int = STREAM_SAMPLES) -> np.ndarray:
    """(n, 3, 3) float64 rotations F_p whose columns are (tangent, bitangent, normal), twisted about the normal
    by a hashed angle; a local direction s maps to the world direction F_p s.

    `index` (n,) int holds the samples' global indices (default 0..n-1): frames do not depend on chunking.

    Examples
    --------
    >>> F = sample_frames(np.array([[0.0, 1.0, 0.0]]), seed=1)
    >>> bool(np.allclose(F[0] @ F[0].T, np.eye(3))), bool(np.allclose(F[0][:, 2], [0, 1, 0]))
    (True, True)
    >>> round(float(np.linalg.det(F[0])), 6)
    1.0
    """
    n = np.ascontiguousarray(normals, dtype=np.float64)
    out = np.empty((len(n), 3, 3))
    idx = np.arange(len(n), dtype=np.int64) if index is None else np.ascontiguousarray(index, dtype=np.int64)
    _frames_kernel(n, idx, int(seed) & 0xFFFFFFFF, int(stream), out)
    return out


@njit(cache=True, nogil=True)
def _rays_block(pos, offset_dirs, frames, pattern, offset, j0, j1, o, d):
    """Rays of pattern directions j0..j1 for every sample, sample-major, into o, d (m * (j1 - j0), 3)."""
    w = j1 - j0
    for p in range(pos.shape[0]):
        ox = np.float32(pos[p, 0] + offset * offset_dirs[p, 0])
        oy = np.float32(pos[p, 1] + offset * offset_dirs[p, 1])
        oz = np.float32(pos[p, 2] + offset * offset_dirs[p, 2])
        f00, f01, f02 = frames[p, 0, 0], frames[p, 0, 1], frames[p, 0, 2]
        f10, f11, f12 = frames[p, 1, 0], frames[p, 1, 1], frames[p, 1, 2]
        f20, f21, f22 = frames[p, 2, 0], frames[p, 2, 1], frames[p, 2, 2]
        base = p * w
        for j in range(j0, j1):
            sx, sy, sz = pattern[j, 0], pattern[j, 1], pattern[j, 2]
            k = base + j - j0
            o[k, 0] = ox
            o[k, 1] = oy
            o[k, 2] = oz
            d[k, 0] = f00 * sx + f01 * sy + f02 * sz
            d[k, 1] = f10 * sx + f11 * sy + f12 * sz
            d[k, 2] = f20 * sx + f21 * sy + f22 * sz


def generate_rays(positions, offset_dirs, frames, pattern, offset: float, n_first: int):
    """World-space rays of a chunk of samples, sample-major (rays ordered by origin).

    Origins are p + offset * o, o the offset direction (normally the normal): the self-intersection guard.
    The first `n_first` pattern directions of each sample go to one pair of arrays (the rays whose hits the
    bounces reuse), the rest to another.

    Returns
    -------
    o_first, d_first : (m * n_first, 3) float32; o_rest, d_rest : (m * (R - n_first), 3) float32
    """
    m = len(positions)
    r = len(pattern)
    o1 = np.empty((m * n_first, 3), np.float32)
    d1 = np.empty((m * n_first, 3), np.float32)
    o2 = np.empty((m * (r - n_first), 3), np.float32)
    d2 = np.empty((m * (r - n_first), 3), np.float32)
    pos = np.ascontiguousarray(positions, np.float64)
    off = np.ascontiguousarray(offset_dirs, np.float64)
    pat = np.ascontiguousarray(pattern, np.float64)
    if n_first:
        _rays_block(pos, off, frames, pat, float(offset), 0, int(n_first), o1, d1)
    if r > n_first:
        _rays_block(pos, off, frames, pat, float(offset), int(n_first), r, o2, d2)
    return o1, d1, o2, d2
