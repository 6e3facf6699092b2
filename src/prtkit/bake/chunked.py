"""Chunked texel bakes: streamed to a Zarr store, deterministic whatever the chunking, resumable
(docs/baking.md, "Big bakes").

A `BakePlan` holds what every chunk shares and is computed once per bake, deterministically: the world (Embree
scene, surface cache), the texel samples, and the *bounce chain*: the exit radiance of the bounce sources
(vertices and surface-cache points) after the direct light and after each bounce but the last. A chunk of
output samples [a, b) then needs only its own rays: the direct pass, and per bounce k one gather from chain
entry k - 1. Its rays depend only on the seed and the sample ids (SampleSet.first_id), and chunk bounds are
whole multiples of the direct pass's ray batch (RAYS_PER_CHUNK / rays samples), so even the batched SH
projection (one GEMM per batch) sees the same rows: the bytes equal the in-memory `bake` whatever the chunk
size, thread count or number of processes.
"""

from __future__ import annotations

import hashlib
import time

import numpy as np

from .. import __version__
from .._util import n_threads
from ..errors import PrtkitError
from ..scene.offset import OFFSET_FRACTION
from ..sh import eval_sh
from .sampling import cosine_pattern
from .settings import BakeSettings
from .transport import RAYS_PER_CHUNK, HitStore, SampleSet, Tracer, bounce_pass, direct_pass

__all__ = ["BakePlan", "DEFAULT_CHUNK", "bake_to_store"]

#: Samples per chunk when not given (rounded to whole ray batches): about 64 MB of order-6 RGB transfer.
DEFAULT_CHUNK = 1 << 17


class _TraceWorld:
    """What `BakePlan.bake_range` reads of the world (geometry, surface cache), without the Embree scene: it
    pickles small and builds its Embree scene once where it lands (one per Dask worker, cached there)."""

    def __init__(self, world):
        self.positions, self.faces, self.face_normals = world.positions, world.faces, world.face_normals
        self.diag, self.cache = world.diag, world.cache
        self._caster = None

    @property
    def caster(self):
        if self._caster is None:
            from ..scene.raycast import RayCaster

            self._caster = RayCaster(self.positions, self.faces)  # as World builds it: same hits
        return self._caster

    def __getstate__(self):
        return {k: v for k, v in self.__dict__.items() if k != "_caster"} | {"_caster": None}


class BakePlan:
    """What all chunks of a texel bake share (module docstring); `bake_range(a, b)` bakes samples [a, b).

    Parameters
    ----------
    scene : Scene or path
    settings : BakeSettings (a texel bake: `texels` or `texel_density`; no `tolerance`)
    chunk : int or None
        Samples per chunk, rounded up to a whole number of ray batches.
    """

    def __init__(self, scene, settings: BakeSettings, chunk: int | None = None):
        from threadpoolctl import threadpool_limits

        from .api import as_scene, Passes, texel_samples, World, is_grey
        from .layout import texel_layout

        s = settings
        if not s.is_texel_bake:
            raise PrtkitError("chunked output (.prt.zarr) is for texel bakes (--texels or --texel-density); "
                              "write a vertex bake to a .prt")
        if s.tolerance is not None:
            raise PrtkitError("--tolerance decides the bounce count from the whole bake; give --bounces for "
                              "chunked output")
        if s.stitch_seams:
            raise PrtkitError("--stitch-seams reads texels across chunks; bake to a .prt to stitch seams")
        self.settings = s
        t0 = time.perf_counter()
        scene = as_scene(scene)
        if not scene.receivers:
            raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing to bake)")
        with threadpool_limits(1):
            scene, resolution, self.lightmap = texel_layout(scene, s)
            self.world = world = World(scene, s)
            self.samples, self.coords, self.n_inner, self.notes = texel_samples(world, resolution)
            self.resolution = resolution
            sources = world.sources()
            self.src_rgb = s.interreflected and not is_grey(sources.albedo, sources.active)
            smp_rgb = not s.albedo_apart and not is_grey(self.samples.albedo, self.samples.active)
            self.channels = 3 if (self.src_rgb or smp_rgb) else 1
            self.chain = self._bounce_chain(Passes(world, None, s, progress=False)) if s.interreflected else []
        self.batch = max(1, RAYS_PER_CHUNK // s.rays)  # samples per direct-pass ray batch (transport._chunks)
        want = DEFAULT_CHUNK if chunk is None else int(chunk)
        if want < 1:
            raise PrtkitError(f"chunk must be a number of samples >= 1, got {chunk!r}")
        self.chunk = -(-want // self.batch) * self.batch
        self.setup_s = time.perf_counter() - t0

    def __getstate__(self):
        """Pickled for Dask workers: the samples, the bounce chain and a `_TraceWorld` (no Embree scene, no
        scene objects)."""
        state = dict(self.__dict__)
        state["world"] = _TraceWorld(self.world) if not isinstance(self.world, _TraceWorld) else self.world
        return state

    def _bounce_chain(self, run) -> list:
        """[prev_0, ..., prev_(B-1)]: (P, c_src, nb2) float32 exit radiance of the bounce sources after the
        direct light and after bounces 1..B-1 (albedo applied), as `api._run` computes them."""
        s = self.settings
        c_src = 3 if self.src_rgb else 1
        nb2 = s.effective_bounce_order ** 2
        _, d_src = run.direct()
        rho_src = run.sources.albedo[:, :c_src].astype(np.float32)[:, :, None]
        chain = [rho_src * d_src[:, None, :nb2].astype(np.float32)]
        for k in range(1, s.max_bounces):
            chain.append(rho_src * run.source_bounce(k, chain[-1]))
        self.rays_setup = run.rays_cast
        return chain

    @property
    def n(self) -> int:
        return self.samples.n

    @property
    def n_chunks(self) -> int:
        return max(1, -(-self.n // self.chunk))

    def bounds(self, k: int) -> tuple[int, int]:
        return k * self.chunk, min(self.n, (k + 1) * self.chunk)

    def scene_hash(self) -> str:
        """SHA-256 of what the result depends on besides the settings: world geometry, normals, albedo, and the
        samples (positions, normals, albedo)."""
        h = hashlib.sha256()
        w, smp = self.world, self.samples
        for a in (w.positions, w.normals, w.albedo, w.faces, smp.positions, smp.normals, smp.albedo):
            h.update(np.ascontiguousarray(a).tobytes())
        return h.hexdigest()

    def bake_range(self, a: int, b: int, threads: int | None = None) -> np.ndarray:
        """(b - a, c, order**2) float32 transfer of samples [a, b), equal byte for byte to rows a..b of `bake`
        when a is a multiple of `batch`."""
        from threadpoolctl import threadpool_limits

        s, w = self.settings, self.world
        smp = self.samples
        sub = SampleSet(smp.positions[a:b], smp.normals[a:b], smp.albedo[a:b], smp.active[a:b], smp.stream,
                        smp.offset_dirs[a:b], first_id=a)
        tracer = Tracer(caster=w.caster, faces=w.faces, face_normals=w.face_normals,
                        offset=OFFSET_FRACTION * w.diag, tmin=0.0 if s.tmin is None else float(s.tmin),
                        tmax=s.tmax, threads=threads or s.threads or n_threads(), seed=s.seed, cache=w.cache)
        pattern = cosine_pattern(s.rays, s.seed)
        y_pattern = eval_sh(pattern, s.order).astype(np.float32)
        rb = s.effective_bounce_rays if s.interreflected else 0
        n2, nb2, c = s.order ** 2, s.effective_bounce_order ** 2, self.channels
        store = HitStore(np.inf) if s.interreflected else None
        with threadpool_limits(1):
            d = direct_pass(tracer, sub, s.order, pattern, y_pattern, s.shadowed, rb, store)
            rho = sub.albedo[:, :c].astype(np.float32)[:, :, None]
            own = np.ones_like(rho) if s.albedo_apart else rho
            parts = [np.broadcast_to(own * d.astype(np.float32)[:, None, :], (sub.n, c, n2)).copy()]
            for prev in self.chain:
                g, _ = bounce_pass(tracer, sub, prev, pattern[:rb], store)
                part = np.zeros((sub.n, c, n2), np.float32)
                part[:, :, :nb2] = own * g
                parts.append(part)
        out = np.stack(parts).sum(axis=0)
        if not np.all(np.isfinite(out)):
            raise PrtkitError("bake produced non-finite transfer (a scene with NaN geometry slipped through)")
        return out

    def manifest(self) -> dict:
        s = self.settings
        return {"settings": s.metadata(), "scene_hash": self.scene_hash(), "n": int(self.n),
                "chunk": int(self.chunk), "order": s.order, "channels": int(self.channels),
                "texel_resolution": [int(x) for x in self.resolution], "sample_kind": "texels",
                "albedo_applied": not s.albedo_apart, "prtkit_version": __version__}

    def small_arrays(self) -> dict:
        from .api import receiver_geometry

        verts, faces, uvs, ids = receiver_geometry(self.world)
        smp = self.samples
        return {"positions": smp.positions.astype(np.float32), "normals": smp.normals.astype(np.float32),
                "albedo": smp.albedo.astype(np.float32), "texel_coords": self.coords.astype(np.int32),
                "mesh_vertices": verts, "mesh_faces": faces, "mesh_uvs": uvs, "object_ids": ids}

    def metadata(self, elapsed: float, rays_cast: int) -> dict:
        s = self.settings
        scene = self.world.scene
        return {"mode": s.mode, "direct": "shadowed" if s.shadowed else "unshadowed", "order": s.order,
                "rays": s.rays, "bounces": len(self.chain), "seed": s.seed, "channels": self.channels,
                "albedo_apart": bool(s.albedo_apart), "time_s": round(elapsed, 3), "rays_cast": int(rays_cast),
                "settings": s.metadata(), "scene": scene.describe(), "objects": [o.name for o in self.world.receivers],
                "lightmap": self.lightmap, "n_inner_texels": int(self.n_inner),
                "n_gutter_texels": int(self.n - self.n_inner), "notes": list(self.notes),
                "chunk": int(self.chunk), "n_chunks": int(self.n_chunks), "prtkit_version": __version__,
                "output": "zarr"}

    def rays_of(self, a: int, b: int) -> int:
        s = self.settings
        r0 = s.rays if s.shadowed else (s.effective_bounce_rays if s.interreflected else 0)
        return (b - a) * (r0 + len(self.chain) * (s.effective_bounce_rays if s.interreflected else 0))


def bake_to_store(scene, path, settings: BakeSettings, chunk: int | None = None, progress: bool = True,
                  runner=None) -> dict:
    """Bake a texel layout into a Zarr store chunk by chunk; resume a store of the same bake.

    Parameters
    ----------
    scene : Scene or path
    path : the store directory (``out.prt.zarr``)
    settings : BakeSettings
    chunk : samples per chunk (rounded up to whole ray batches), default DEFAULT_CHUNK
    progress : show a progress bar over the whole job
    runner : callable(plan, todo, write) or None
        How the missing chunks are computed: None runs them here; `prtkit.bake.distributed` runs them on Dask.
        `write(k, rows)` stores chunk k.

    Returns
    -------
    dict: n, chunks, resumed (chunks found done), baked (chunks computed now), time_s

    Examples
    --------
    >>> bake_to_store("room.glb", "room.prt.zarr", BakeSettings(texel_density=8))   # doctest: +SKIP
    """
    from .._util import progress as progress_bar
    from ..io.zarrstore import ZarrBakeStore

    t0 = time.perf_counter()
    plan = BakePlan(scene, settings, chunk)
    store = ZarrBakeStore(path, plan.manifest(), plan.small_arrays())
    done = store.done()
    todo = [k for k in range(plan.n_chunks) if k not in done]
    with progress_bar(sum(plan.bounds(k)[1] - plan.bounds(k)[0] for k in todo), "bake (chunks)", "sample",
                      disable=None if progress else True) as bar:
        def write(k, rows):
            store.write(k, rows)
            a, b = plan.bounds(k)
            bar.update(b - a)

        if runner is None:
            for k in todo:
                write(k, plan.bake_range(*plan.bounds(k)))
        else:
            runner(plan, todo, write)
    elapsed = time.perf_counter() - t0
    rays = getattr(plan, "rays_setup", 0) + plan.rays_of(0, plan.n)
    store.finish(plan.metadata(elapsed, rays))
    return {"n": plan.n, "chunks": plan.n_chunks, "resumed": len(done), "baked": len(todo),
            "time_s": round(elapsed, 3)}
