"""Ray casting on Embree 4 through embreex.

`RayCaster` wraps one Embree scene over a triangle soup. Queries are batched; a single `run` call is
single-threaded but releases the GIL, so `parallel_chunks` casts with one Python thread per core over the same
scene (about 2x on two threads, measured). Minimum hit distances are applied by moving the origin along the ray.
"""

from __future__ import annotations

import threading
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

import numpy as np
from embreex import rtcore_scene as rtcs
from embreex.mesh_construction import TriangleMesh

from .._util import n_threads
from ..errors import PrtkitError

__all__ = ["RayCaster", "Hits", "parallel_chunks"]

#: Seconds the main thread waits at a time for a chunk, so a Ctrl-C is handled promptly.
_WAIT_S = 0.1


class Hits:
    """Closest hits of a batch of rays: `hit` (n,) bool, `tri` (n,) int32 (-1 on a miss), `u`, `v`, `t` (n,) float32.

    Barycentrics follow Embree: the hit point is (1-u-v) * V0 + u * V1 + v * V2 of triangle `tri`.
    """

    __slots__ = ("tri", "u", "v", "t")

    def __init__(self, tri, u, v, t):
        self.tri, self.u, self.v, self.t = tri, u, v, t

    @property
    def hit(self) -> np.ndarray:
        return self.tri >= 0


class RayCaster:
    """Embree scene over triangles.

    Parameters
    ----------
    vertices : (V, 3) float array
    faces : (F, 3) int array
    robust : bool
        Embree's robust traversal (slower; watertight at edges).

    Examples
    --------
    >>> rc = RayCaster(mesh.vertices, mesh.faces)                     # doctest: +SKIP
    >>> blocked = rc.occluded(origins, directions, tmin=1e-4)        # doctest: +SKIP
    """

    def __init__(self, vertices, faces, robust: bool = False):
        v = np.ascontiguousarray(vertices, dtype=np.float32)
        f = np.ascontiguousarray(faces, dtype=np.int32)
        if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
            raise PrtkitError(f"ray casting needs (V, 3) vertices and a non-empty (F, 3) face array, "
                              f"got {v.shape} and {f.shape}")
        self._scene = rtcs.EmbreeScene(robust=robust)
        self._mesh = TriangleMesh(self._scene, v, f)
        self.n_faces = len(f)

    @staticmethod
    def _prepare(origins, directions, tmin, tmax):
        o = np.ascontiguousarray(origins, dtype=np.float32)
        d = np.ascontiguousarray(directions, dtype=np.float32)
        if tmin:
            o = o + np.float32(tmin) * d
        dists = None
        if tmax is not None and np.isfinite(tmax):
            dists = np.full(len(o), np.float32(tmax - (tmin or 0.0)), dtype=np.float32)
        return o, d, dists

    def occluded(self, origins, directions, tmin: float = 0.0, tmax: float | None = None) -> np.ndarray:
        """(n,) bool: does the ray o + t d, tmin < t < tmax, hit anything? Directions need not be unit
        (t is then in units of |d|)."""
        o, d, dists = self._prepare(origins, directions, tmin, tmax)
        if len(o) == 0:
            return np.zeros(0, dtype=bool)
        kw = {} if dists is None else {"dists": dists}
        return self._scene.run(o, d, query="OCCLUDED", **kw) >= 0

    def intersect(self, origins, directions, tmin: float = 0.0, tmax: float | None = None) -> Hits:
        """Closest hit of each ray (see `Hits`); t is measured from the original origin."""
        o, d, dists = self._prepare(origins, directions, tmin, tmax)
        if len(o) == 0:
            e = np.zeros(0, dtype=np.float32)
            return Hits(np.zeros(0, dtype=np.int32), e, e, e)
        kw = {} if dists is None else {"dists": dists}
        r = self._scene.run(o, d, output=1, **kw)
        tri = np.where(r["geomID"] >= 0, r["primID"], -1).astype(np.int32)
        return Hits(tri, r["u"], r["v"], r["tfar"] + np.float32(tmin or 0.0))


def parallel_chunks(fn, n_items: int, chunk: int, threads: int | None = None, on_done=None) -> list:
    """Call fn(start, stop) over [0, n_items) in chunks on a thread pool; results in order.

    `on_done(count)` is called after each chunk (for progress bars). Embree releases the GIL inside `run`,
    so threads give near-linear speed-up without copying the BVH.

    Interruption: the main thread waits in short slices (`_WAIT_S`), so Ctrl-C (KeyboardInterrupt) or any
    error of a chunk is seen at once; then a cancel flag stops chunks that have not started, the queued ones
    are dropped, and the exception propagates without waiting for the chunks already running (one per thread,
    finishing in the background; the `prtkit` command then exits without joining them).

    Examples
    --------
    >>> parallel_chunks(lambda a, b: b - a, 10, 4, threads=2)
    [4, 4, 2]
    """
    threads = threads or n_threads()
    bounds = [(s, min(s + chunk, n_items)) for s in range(0, n_items, chunk)]
    results = [None] * len(bounds)
    cancel = threading.Event()

    def run(a, b):
        if cancel.is_set():
            return None
        return fn(a, b)

    pool = ThreadPoolExecutor(max_workers=threads)
    try:
        futures = {pool.submit(run, a, b): i for i, (a, b) in enumerate(bounds)}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, timeout=_WAIT_S, return_when=FIRST_COMPLETED)
            for fut in done:
                i = futures[fut]
                results[i] = fut.result()
                if on_done is not None:
                    a, b = bounds[i]
                    on_done(b - a)
    except BaseException:
        # Do not wait for the chunks already running (an Embree call cannot be stopped; under load one takes
        # seconds): they finish in the background and their results are dropped.
        cancel.set()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return results
