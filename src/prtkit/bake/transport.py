"""The two passes of the transport simulation (docs/baking.md, "Passes").

Direct pass (talk, "Diffuse PRT"), per sample p with cosine-weighted directions s_j:

    D_p,i = 1/R sum_j Y_i(s_j) V_p(s_j)                       (shadowed; exit radiance = rho_p D_p . l)
    D_p,i = (1/pi) A_l Y_i(n_p)                                (unshadowed, exact: clamped cosine ZH rotated to n)

Bounce pass k (talk: L_i uses L_(i-1) at the hit point and (1 - V)):

    G_p = 1/R_b sum_j [ray j hits a front face at q_j] T_(k-1)(q_j),     T_k(p) = rho_p G_p

with T_(k-1)(q) interpolated barycentrically within the hit's sub-triangle of the surface cache (cache.py; a
triangle shorter than the cache spacing is its own sub-triangle, so T comes from its vertices). A ray that hits a back
face is blocked (it counts in V) but carries no light: the back of a one-sided surface is black.

Both passes cast rays in chunks of about 2^20 on a thread pool (Embree releases the GIL); the direct pass uses
closest-hit queries for the first R_b rays of each sample and keeps their front-face hits (tri, u, v) for the
bounces while they fit `hit_budget` bytes; chunks past the budget cast their rays again in each bounce (same
seed, same rays).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..scene.raycast import RayCaster, parallel_chunks
from ..sh import eval_sh, lambertian_band_factors
from ..sh.basis import band_of
from .cache import SurfaceCache, grid_index
from .frames import rotate_local_to_world
from .sampling import generate_rays, sample_frames

__all__ = ["SampleSet", "Tracer", "HitStore", "unshadowed_direct", "direct_pass", "bounce_pass", "collect_hits"]

#: Rays per Embree call (NOTES: batches of 1e6 or more).
RAYS_PER_CHUNK = 1 << 20


@dataclass
class SampleSet:
    """Points that get transfer: positions/normals (n, 3) float64, albedo (n, 3) float64, active (n,) bool,
    the hash stream of their twist angles, and the directions (n, 3) their ray origins move along (default:
    the normals). `first_id` is the id of sample 0 (a chunk of a larger set): a sample's rays depend only on the
    seed, the stream and its id."""

    positions: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    active: np.ndarray
    stream: int
    offset_dirs: np.ndarray | None = None
    first_id: int = 0

    def __post_init__(self):
        if self.offset_dirs is None:
            self.offset_dirs = self.normals

    @property
    def n(self) -> int:
        return len(self.positions)


@dataclass
class Tracer:
    """Everything a pass needs to cast rays: the Embree scene over all objects (receivers and blockers), the
    global faces (indices into the bounce-source vertices), unit face normals, the origin offset along the
    normal, the [tmin, tmax] range of hit distances and the surface cache that bounce hits read."""

    caster: RayCaster
    faces: np.ndarray
    face_normals: np.ndarray
    offset: float
    tmin: float
    tmax: float | None
    threads: int
    seed: int
    cache: SurfaceCache


class HitStore:
    """Front-face hits of the first R_b rays of every sample, per chunk: chunk k holds (counts (m,) int32,
    tri int32, u float32, v float32) or None when it did not fit the budget."""

    def __init__(self, budget_bytes: float):
        self.budget = float(budget_bytes)
        self.used = 0
        self.chunk = 0  # samples per chunk of the direct pass that filled the store
        self.chunks: dict = {}
        self._lock = threading.Lock()  # worker threads offer concurrently

    def offer(self, k: int, counts, tri, u, v) -> None:
        """Keep chunk k's hits if they fit the budget (which chunks fit may vary between runs; the result
        does not, since a chunk left out casts the same rays again)."""
        nbytes = tri.nbytes + u.nbytes + v.nbytes + counts.nbytes
        with self._lock:
            if self.used + nbytes <= self.budget:
                self.used += nbytes
                self.chunks[k] = (counts, tri, u, v)

    @property
    def stored_hits(self) -> int:
        return int(sum(len(c[1]) for c in self.chunks.values()))


def unshadowed_direct(normals: np.ndarray, order: int) -> np.ndarray:
    """(n, order**2) float64: (1/pi) A_l Y_lm(n) (exit radiance rho/pi E(n), Ramamoorthi-Hanrahan 2001)."""
    a = lambertian_band_factors(order)[band_of(order)]
    return eval_sh(normals, order) * (a / np.pi)


def _chunks(samples: SampleSet, rays: int) -> tuple[np.ndarray, int]:
    ids = np.flatnonzero(samples.active)
    return ids, max(1, RAYS_PER_CHUNK // max(rays, 1))


@njit(cache=True, nogil=True)
def _compact_hits(prim, geom, u, v, ng, d, m, r, vis, counts, tri_out, u_out, v_out):
    """Visibility (m, r) (1 = escapes) and the front-face hits packed sample by sample; returns their number.

    A hit is front-facing when the geometric normal faces the ray (Ng . d < 0; Embree's Ng follows the winding).
    """
    k = 0
    for p in range(m):
        cnt = 0
        for j in range(r):
            i = p * r + j
            if geom[i] < 0:
                vis[p, j] = 1.0
            else:
                vis[p, j] = 0.0
                if ng[i, 0] * d[i, 0] + ng[i, 1] * d[i, 1] + ng[i, 2] * d[i, 2] < 0.0:
                    tri_out[k] = prim[i]
                    u_out[k] = u[i]
                    v_out[k] = v[i]
                    k += 1
                    cnt += 1
        counts[p] = cnt
    return k


def _front_hits(tracer: Tracer, o, d, m: int, r: int):
    """Closest hits of m*r rays: visibility (m, r) float32 (1 = escapes), and per-sample front-face hits
    (counts (m,) int32, tri int32, u, v float32)."""
    o, d, dists = tracer.caster._prepare(o, d, tracer.tmin, tracer.tmax)
    kw = {} if dists is None else {"dists": dists}
    res = tracer.caster._scene.run(o, d, output=1, **kw)
    vis = np.empty((m, r), np.float32)
    counts = np.empty(m, np.int32)
    tri = np.empty(m * r, np.int32)
    u = np.empty(m * r, np.float32)
    v = np.empty(m * r, np.float32)
    k = _compact_hits(res["primID"], res["geomID"], res["u"], res["v"], res["Ng"], d, m, r, vis, counts, tri, u, v)
    return vis, counts, tri[:k].copy(), u[:k].copy(), v[:k].copy()


def direct_pass(tracer: Tracer, samples: SampleSet, order: int, pattern: np.ndarray, y_pattern: np.ndarray,
                shadowed: bool, n_hit_rays: int, store: HitStore | None, bar=None) -> np.ndarray:
    """Direct transfer D (n, order**2) float64 (no albedo), and front-face hits of the first `n_hit_rays`
    rays into `store`. Inactive samples get zeros.

    `pattern` (R, 3) local directions and `y_pattern` (R, n) float32 their SH values. Unshadowed: D is exact and
    only the hit rays are cast (if any).
    """
    n2 = order * order
    out = np.zeros((samples.n, n2))
    ids, m = _chunks(samples, len(pattern))
    if not shadowed:
        out[ids] = unshadowed_direct(samples.normals[ids], order)
        if n_hit_rays == 0:
            return out
        pattern = pattern[:n_hit_rays]
        m = max(1, RAYS_PER_CHUNK // n_hit_rays)
    r = len(pattern)
    n_first = n_hit_rays if store is not None else 0
    if not shadowed and n_first == 0:
        return out
    if store is not None:
        store.chunk = m

    def work(a, b):
        sel = ids[a:b]
        frames = sample_frames(samples.normals[sel], sel + samples.first_id, tracer.seed, samples.stream)
        o1, d1, o2, d2 = generate_rays(samples.positions[sel], samples.offset_dirs[sel], frames, pattern,
                                       tracer.offset, n_first)
        mm = len(sel)
        vis = np.empty((mm, r), np.float32)
        if n_first:
            vis[:, :n_first], counts, tri, u, v = _front_hits(tracer, o1, d1, mm, n_first)
            store.offer(a // m, counts, tri, u, v)
        if r > n_first:
            vis[:, n_first:] = ~tracer.caster.occluded(o2, d2, tmin=tracer.tmin, tmax=tracer.tmax).reshape(
                mm, r - n_first)
        if shadowed:
            local = (vis @ y_pattern) * np.float32(1.0 / r)  # one GEMM: T_local = V Y / R
            out[sel] = rotate_local_to_world(local, frames, order)

    parallel_chunks(work, len(ids), m, tracer.threads,
                    on_done=None if bar is None else (lambda k: bar.update(k * r)))
    return out


@njit(cache=True, nogil=True)
def _locate(u, v, n):
    """Grid sub-triangle of a level-n triangle grid holding (u, v): (i, j, upper, u', v') with (u', v') the
    point's coordinates in it (along its 2nd and 3rd corners, see cache._cells)."""
    a = max(u, 0.0) * n
    b = max(v, 0.0) * n
    if a + b > n:  # rounding past the far edge
        t = n / (a + b)
        a *= t
        b *= t
    i = min(int(a), n - 1)
    j = min(int(b), n - 1 - i)
    fa = a - i
    fb = b - j
    if fa + fb <= 1.0:
        return i, j, False, fa, fb
    return i, j, True, 1.0 - fa, 1.0 - fb


@njit(cache=True, nogil=True)
def cache_corners(f, u, v, tri_level, tri_cells, cell_level, cell_start, ids):
    """The three surface-cache points around hit (u, v) of triangle f and their barycentric weights (cache.py):
    the cell of f's top grid that holds the hit, then the sub-triangle of that cell's own grid.

    Parameters: f the triangle, (u, v) Embree's barycentrics (float64); the rest are the SurfaceCache's arrays
    of the same names. Returns (x0, x1, x2, w0, w1, w2): point indices into the bounce sources and weights
    summing to 1, so that a value at the hit is w0 T[x0] + w1 T[x1] + w2 T[x2] (what a bounce pass gathers).
    """
    n = tri_level[f]
    if n == 1:
        c = tri_cells[f]
        uu, vv = u, v
    else:
        i, j, upper, uu, vv = _locate(u, v, n)
        if upper:
            c = tri_cells[f] + (n * (n + 1)) // 2 + grid_index(i, j, n - 2)
        else:
            c = tri_cells[f] + grid_index(i, j, n - 1)
    m = cell_level[c]
    base = cell_start[c]
    if m == 1:
        return ids[base], ids[base + 1], ids[base + 2], 1.0 - uu - vv, uu, vv
    i, j, upper, fa, fb = _locate(uu, vv, m)
    if not upper:  # corners (i, j), (i + 1, j), (i, j + 1)
        return (ids[base + grid_index(i, j, m)], ids[base + grid_index(i + 1, j, m)],
                ids[base + grid_index(i, j + 1, m)], 1.0 - fa - fb, fa, fb)
    # corners (i + 1, j + 1), (i, j + 1), (i + 1, j): weights 1 - u' - v', u', v'
    return (ids[base + grid_index(i + 1, j + 1, m)], ids[base + grid_index(i, j + 1, m)],
            ids[base + grid_index(i + 1, j, m)], 1.0 - fa - fb, fa, fb)


@njit(cache=True, nogil=True)
def _gather(counts, tri, u, v, tri_level, tri_cells, cell_level, cell_start, ids, prev, out, rows, scale):
    """out[rows[p]] = scale * sum over p's hits of prev (P, c, k) interpolated at the hit from the surface cache.

    The hits' barycentric weights are first summed per cache point (rays of one sample hit the same triangles
    again and again), then each distinct point's transfer is added once: fewer (c * k)-wide updates.
    """
    nv = prev.shape[0]
    c = prev.shape[1]
    k = prev.shape[2]
    weight = np.zeros(nv, np.float32)
    mark = np.full(nv, -1, np.int64)  # mark[point] == p: point already listed for sample p
    touched = np.empty(nv, np.int64)
    pos = 0
    for p in range(counts.shape[0]):
        nt = 0
        for h in range(counts[p]):
            x0, x1, x2, w0, w1, w2 = cache_corners(tri[pos], np.float64(u[pos]), np.float64(v[pos]), tri_level,
                                              tri_cells, cell_level, cell_start, ids)
            pos += 1
            for corner in range(3):
                pt = x0 if corner == 0 else (x1 if corner == 1 else x2)
                w = w0 if corner == 0 else (w1 if corner == 1 else w2)
                if mark[pt] != p:
                    mark[pt] = p
                    touched[nt] = pt
                    nt += 1
                weight[pt] += w
        row = rows[p]
        for t in range(nt):
            pt = touched[t]
            w = weight[pt] * scale
            weight[pt] = 0.0
            for ch in range(c):
                for i in range(k):
                    out[row, ch, i] += w * prev[pt, ch, i]


def _bounce_hits(tracer: Tracer, samples: SampleSet, sel: np.ndarray, pattern_hits: np.ndarray):
    """Front-face hits (counts, tri, u, v as `_front_hits`) of the bounce rays of samples `sel`."""
    rb = len(pattern_hits)
    frames = sample_frames(samples.normals[sel], sel + samples.first_id, tracer.seed, samples.stream)
    o1, d1, _, _ = generate_rays(samples.positions[sel], samples.offset_dirs[sel], frames, pattern_hits,
                                 tracer.offset, rb)
    return _front_hits(tracer, o1, d1, len(sel), rb)[1:]


def collect_hits(tracer: Tracer, samples: SampleSet, pattern_hits: np.ndarray, store: HitStore, bar=None) -> int:
    """Cast the bounce rays of every active sample once and keep their front hits in `store`, chunked as
    `bounce_pass` reads them (for bakes whose direct pass casts no bounce rays, e.g. local lights); returns the
    rays cast.

    Parameters
    ----------
    tracer : Tracer
    samples : SampleSet
    pattern_hits : (R_b, 3) float64
        Local directions of the bounce rays (as bounce_pass).
    store : HitStore
        Receives every chunk's hits (give it an unlimited budget, HitStore(np.inf), to keep them all).
    bar : progress bar, optional
        Advanced by the rays cast.
    """
    rb = len(pattern_hits)
    ids, m = _chunks(samples, rb)
    store.chunk = m

    def work(a, b):
        sel = ids[a:b]
        store.offer(a // m, *_bounce_hits(tracer, samples, sel, pattern_hits))
        return len(sel) * rb

    return int(sum(parallel_chunks(work, len(ids), m, tracer.threads,
                                   on_done=None if bar is None else (lambda c: bar.update(c * rb)))))


def bounce_pass(tracer: Tracer, samples: SampleSet, prev: np.ndarray, pattern_hits: np.ndarray,
                store: HitStore | None, bar=None) -> tuple[np.ndarray, int]:
    """(G, rays cast): G (n, c, k) float32 = 1/R_b sum over front hits of prev interpolated at the hit (no albedo of p).

    prev : (P, c, k) float32 transfer of the bounce sources (vertices, then surface-cache points) at the previous
        bounce (albedo applied).
    pattern_hits : (R_b, 3) the local directions of the hit rays (used when a chunk's hits were not stored).
    """
    rb = len(pattern_hits)
    out = np.zeros((samples.n,) + prev.shape[1:], np.float32)
    ids, m = _chunks(samples, rb)
    if store is not None and store.chunks:
        m = store.chunk  # same chunks as the direct pass, so stored hits line up
    prev = np.ascontiguousarray(prev, np.float32)
    cache = tracer.cache
    scale = np.float32(1.0 / rb)

    def work(a, b):
        sel = ids[a:b]
        got = None if store is None else store.chunks.get(a // m)
        if got is None:
            counts, tri, u, v = _bounce_hits(tracer, samples, sel, pattern_hits)
            cast = len(sel) * rb
        else:
            counts, tri, u, v = got
            cast = 0
        _gather(counts, tri, u, v, cache.tri_level, cache.tri_cells, cache.cell_level, cache.cell_start, cache.ids,
                prev, out, sel, scale)
        return cast

    done = parallel_chunks(work, len(ids), m, tracer.threads,
                           on_done=None if bar is None else (lambda k: bar.update(k * rb)))
    return out, int(sum(done))
