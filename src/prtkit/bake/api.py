"""`bake` and `bake_points`: diffuse PRT transfer for a scene's vertices, texels, or given points.

The equations are in prtkit.bake.transport (direct and bounce passes) and docs/baking.md. This module checks
arguments, builds the sample sets and the Embree scene, runs the passes and packs a `PRTData`.

The other bakes of this package (exitance.py, matrix.py, chunked.py) build on the same pieces: `as_scene`,
`World` (the concatenated objects, the Embree scene and the surface cache), `Passes` (the direct and bounce
passes over a world), `texel_samples`, `receiver_geometry` and `is_grey`.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np

from .. import __version__
from .._util import n_threads, progress as progress_bar
from ..errors import PrtkitError
from ..io.prtfile import PRTData
from ..scene.objects import Scene
from ..scene.offset import OFFSET_FRACTION, inward_nudges, offset_directions, surface_point_offsets
from ..scene.raycast import RayCaster, parallel_chunks
from ..scene.repair import face_normals
from ..scene.texture import sample_texture
from ..sh import eval_sh
from .sampling import STREAM_SAMPLES, STREAM_SOURCES, cosine_pattern, generate_rays, sample_frames
from .subsurface import subsurface_for
from .settings import MAX_BAKE_ORDER, MAX_BOUNCES, MAX_RAYS, MAX_TEXELS, MODES, BakeSettings, default_bounce_rays
from .cache import DEFAULT_SPACING_FRACTION, build_surface_cache
from .folds import ENCLOSED_FRACTION, FOLD_RAYS, enclosed_vertices, fill_from_neighbours
from .layout import layout_uvs, texel_layout
from .seams import with_seams
from .texels import rasterize_uv
from .transport import RAYS_PER_CHUNK, HitStore, SampleSet, Tracer, bounce_pass, direct_pass

__all__ = ["bake", "bake_points", "BakeSettings", "default_bounce_rays", "MODES", "MAX_BAKE_ORDER", "MAX_RAYS",
           "MAX_BOUNCES", "MAX_TEXELS"]


def as_scene(scene) -> Scene:
    """A Scene from a Scene, a scene/mesh/glTF path, or "demo" (the built-in demo scene).

    Examples
    --------
    >>> len(as_scene("demo").receivers) >= 1
    True
    """
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        from ..scene import demo_scene, load_scene

        if str(scene) == "demo" and not Path(scene).exists():
            return demo_scene()
        return load_scene(Path(scene))
    raise PrtkitError(f"scene must be a Scene or a path, got {type(scene).__name__}")


#: A receiver triangle longer than this times the distance to the nearest other surface is "coarse".
COARSE_RATIO = 8.0
#: Only triangles longer than this fraction of the scene's diagonal are checked for coarseness.
COARSE_MIN_EDGE_FRACTION = 1.0 / 64
#: Rays per cache cell that measure how near other surfaces are (cache.py, second level).
PROXIMITY_RAYS = 16
#: Hash stream of the proximity rays' twists.
STREAM_PROXIMITY = 0x9B0C5E


class World:
    """All objects concatenated, receivers first: the bounce sources and the Embree scene (built once per bake).

    Attributes (among others): positions, normals (V, 3) float64, albedo (V, 3), faces (F, 3) int32 with the
    receivers' vertices and faces first (n_receiver_vertices, n_receiver_faces), caster (the Embree scene),
    cache (the surface cache, bake/cache.py), diag (the scene's diagonal).
    """

    def __init__(self, scene: Scene, settings: BakeSettings):
        self.scene = scene
        self.aux_rays = {"proximity": 0, "folds": 0}  # closest-hit rays cast outside the passes
        self.diag = scene.diagonal() or 1.0
        objs = scene.receivers + scene.blockers
        self.objects = objs
        self.receivers = scene.receivers
        offs = np.cumsum([0] + [o.n_vertices for o in objs])
        self.vertex_offsets = offs
        self.face_offsets = np.cumsum([0] + [o.n_faces for o in objs])
        self.n_receiver_vertices = int(offs[len(scene.receivers)])
        self.n_receiver_faces = int(self.face_offsets[len(scene.receivers)])
        self.positions = np.concatenate([o.vertices for o in objs])
        self.normals = np.concatenate([o.normals for o in objs])
        self.albedo = np.concatenate([o.albedo for o in objs])
        self.active = np.concatenate([o.active for o in objs])
        self.faces = np.concatenate([o.faces + offs[i] for i, o in enumerate(objs)]).astype(np.int32)
        # origins move along the mean normal and into the triangles (off surfaces an open edge rests on)
        self.offset_dirs = offset_directions(self.positions, self.normals, self.diag) + \
            inward_nudges(self.positions, self.faces, self.normals)
        fn, _ = face_normals(self.positions, self.faces)
        self.face_normals = fn.astype(np.float32)
        self.caster = RayCaster(self.positions, self.faces)
        spacing = settings.cache_spacing
        self.cache_spacing = DEFAULT_SPACING_FRACTION * self.diag if spacing is None else float(spacing)
        if not settings.interreflected:
            self.cache_spacing = np.inf  # no bounce reads the cache
        self.shading_normals = settings.shading_normals
        self.cache = build_surface_cache(self.positions, self.normals, self.albedo, self.offset_dirs, self.faces,
                                         self.face_normals, self.cache_spacing, settings.shading_normals,
                                         proximity=self._proximity(settings))

    def _proximity(self, settings: BakeSettings):
        """Distance from points to the nearest surface: the closest hit of PROXIMITY_RAYS cosine-distributed
        rays (what sets the cache's local spacing: a shadow or bounce feature cast by a surface at distance d
        is about d wide)."""
        offset = OFFSET_FRACTION * self.diag
        pattern = cosine_pattern(PROXIMITY_RAYS, settings.seed)
        threads = settings.threads or n_threads()

        def distance(p, n, o):
            out = np.empty(len(p))

            def work(a, b):
                frames = sample_frames(n[a:b], np.arange(a, b), settings.seed, STREAM_PROXIMITY)
                o1, d1, _, _ = generate_rays(p[a:b], o[a:b], frames, pattern, offset, len(pattern))
                hits = self.caster.intersect(o1, d1)
                t = np.where(hits.hit, hits.t, np.inf).reshape(b - a, len(pattern))
                out[a:b] = t.min(axis=1) + offset

            parallel_chunks(work, len(p), max(1, RAYS_PER_CHUNK // PROXIMITY_RAYS), threads)
            self.aux_rays["proximity"] += len(p) * PROXIMITY_RAYS
            return out

        return distance

    def coarse_receiver_notes(self, settings: BakeSettings) -> list:
        """Notes on receivers whose vertex sampling is far coarser than the shadows on them need: triangles
        longer than COARSE_RATIO times the distance from their centre to the nearest other surface (a shadow or
        bounce feature cast from distance d is about d wide, and vertices an edge apart cannot show it)."""
        notes = []
        f = self.faces[:self.n_receiver_faces].astype(np.int64)
        if not len(f):
            return notes
        p = self.positions[f]
        longest = np.max(np.linalg.norm(p - np.roll(p, 1, axis=1), axis=2), axis=1)
        probe = np.flatnonzero(longest > COARSE_MIN_EDGE_FRACTION * self.diag)
        if not len(probe):
            return notes
        n = self.face_normals[probe].astype(np.float64)
        d = self._proximity(settings)(p[probe].mean(axis=1), n, n)
        coarse = probe[longest[probe] > COARSE_RATIO * d]
        for i, o in enumerate(self.receivers):
            sel = coarse[(coarse >= self.face_offsets[i]) & (coarse < self.face_offsets[i + 1])]
            if len(sel):
                dd = d[np.searchsorted(probe, sel)]
                notes.append(f"receiver {o.name!r}: {len(sel)} of {o.n_faces} triangles are far coarser than the "
                             f"shadows on them need (edges up to {longest[sel].max():.3g}, other surfaces "
                             f"{np.median(dd):.3g} away): bake with max_edge (--max-edge) about "
                             f"{max(np.median(dd), 1e-3 * self.diag):.2g}, or as texels")
        return notes

    def sources(self) -> SampleSet:
        """The bounce sources: every vertex, then the surface cache's extra points."""
        c = self.cache
        return SampleSet(np.concatenate([self.positions, c.positions]), np.concatenate([self.normals, c.normals]),
                         np.concatenate([self.albedo, c.albedo]),
                         np.concatenate([self.active, np.ones(c.n_points, bool)]), STREAM_SOURCES,
                         np.concatenate([self.offset_dirs, c.offset_dirs]))

    def receiver_vertices(self) -> SampleSet:
        n = self.n_receiver_vertices
        return SampleSet(self.positions[:n], self.normals[:n], self.albedo[:n], self.active[:n], STREAM_SOURCES,
                         self.offset_dirs[:n])


def texel_samples(world: World, resolution) -> tuple[SampleSet, np.ndarray, int, list]:
    """Texel samples of the receivers' light-map layout at `resolution` (W, H).

    Returns the samples (positions, normals and albedo interpolated at the texel centres), their (n, 2) texel
    coordinates, how many are inner texels (the rest are gutter texels, baked at the nearest surface point)
    and notes for the metadata.
    """
    notes = []
    uvs = layout_uvs(world.receivers)  # checked by texel_layout
    faces = world.faces[:world.n_receiver_faces]
    coords, tri, bary, n_inner = rasterize_uv(uvs, faces, resolution)
    if len(coords) == 0:
        raise PrtkitError(f"texels: no texel centre of the {resolution[0]}x{resolution[1]} layout falls inside "
                          f"a triangle (UVs outside [0, 1], or a resolution too low)")
    corners = faces[tri]  # (n, 3)
    pos = np.einsum("nk,nkj->nj", bary, world.positions[corners])
    nrm = np.einsum("nk,nkj->nj", bary, world.normals[corners])
    length = np.linalg.norm(nrm, axis=1)
    bad = length < 1e-12  # normals cancelling across a crease: fall back to the face normal
    nrm[bad] = world.face_normals[tri[bad]]
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    albedo = np.einsum("nk,nkj->nj", bary, world.albedo[corners])
    # ray origins: off the surface and into the texel's triangle, so that gutter texels (on a chart's edge) and
    # texels near an edge resting on another surface do not start their rays on that surface (scene.offset)
    offsets = surface_point_offsets(pos, nrm, np.einsum("nk,nkj->nj", bary, world.offset_dirs[corners]),
                                    world.positions[corners].mean(axis=1))
    for i, o in enumerate(world.receivers):
        if o.texture is not None:  # the albedo texture is read through the texture UVs, not the layout's
            sel = (tri >= world.face_offsets[i]) & (tri < world.face_offsets[i + 1])
            uv = np.einsum("nk,nkj->nj", bary[sel], o.uvs[corners[sel] - world.vertex_offsets[i]])
            albedo[sel] = np.clip(sample_texture(o.texture, uv), 0.0, 1.0)
    notes.append(f"{n_inner} inner texels, {len(coords) - n_inner} gutter texels (baked at the nearest "
                 f"surface point)")
    return SampleSet(pos, nrm, albedo, np.ones(len(pos), bool), STREAM_SAMPLES, offsets), coords, n_inner, notes


def is_grey(albedo: np.ndarray, active: np.ndarray) -> bool:
    """True when every active sample's albedo (n, 3) has equal channels (within 1e-6): one channel suffices.

    Examples
    --------
    >>> is_grey(np.array([[0.5, 0.5, 0.5], [1.0, 0.0, 0.0]]), np.array([True, False]))
    True
    """
    a = albedo[active]
    return bool(np.all(np.abs(a - a[:, :1]) <= 1e-6)) if len(a) else True


class Passes:
    """One bake's passes over a world: `direct()`, then one `bounce(k)` call per bounce.

    Holds what the passes share: the tracer, the ray pattern, the hit stores, the ray count and the timings.
    Output samples are either the bounce sources themselves (a vertex bake) or a separate set (texels, points),
    which then gets its own direct pass and its own gather from the sources' previous bounce.
    """

    def __init__(self, world: "World", samples: SampleSet | None, settings: BakeSettings, progress: bool,
                 kind: str = "vertices"):
        s = settings
        self.s = s
        self.world = world
        self.t_start = time.perf_counter()
        self.tracer = Tracer(caster=world.caster, faces=world.faces, face_normals=world.face_normals,
                             offset=OFFSET_FRACTION * world.diag, tmin=0.0 if s.tmin is None else float(s.tmin),
                             tmax=s.tmax, threads=s.threads or n_threads(), seed=s.seed, cache=world.cache)
        self.samples_are_sources = samples is None
        self.samples = world.receiver_vertices() if samples is None else samples
        self.disable = None if progress else True  # None: _util.progress decides (PRTKIT_PROGRESS=0 hides bars)
        # translucent receivers (docs/subsurface.md): after the direct pass and each bounce. It sets their albedo
        # to 1 in place, so it comes before the sources copy the albedo (surface-cache points of translucent
        # objects keep the interpolated albedo and are not diffused)
        self.sss = None if kind == "points" else subsurface_for(
            s.subsurface, world.receivers, world.vertex_offsets, self.samples, self.samples_are_sources,
            world.albedo, self.disable)
        self.sources = world.sources()
        self.pattern = cosine_pattern(s.rays, s.seed)
        self.y_pattern = eval_sh(self.pattern, s.order).astype(np.float32)
        self.pattern_hits = self.pattern[:s.effective_bounce_rays]
        budget = s.hit_budget
        self.hit_budget = 0.25 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") if budget is None \
            else budget
        self.src_store = self.smp_store = None
        self.rays_cast = 0
        self.timings: dict = {}
        self._clock = self.t_start

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.timings[name] = round(self.timings.get(name, 0.0) + now - self._clock, 3)
        self._clock = now

    def _bar(self, s: SampleSet, r: int, label: str):
        return progress_bar(int(s.active.sum()) * r, label, "ray", disable=self.disable)

    def direct(self) -> tuple[np.ndarray, np.ndarray | None]:
        """Direct transfer (n, order**2) float64 of the output samples and, when bounces follow, of the bounce
        sources (else None); the bounce rays' front hits go into the hit stores."""
        s, tr = self.s, self.tracer
        rb = s.effective_bounce_rays
        if not s.interreflected:
            r = s.rays if s.shadowed else 0
            with self._bar(self.samples, r, "direct") as bar:
                d = direct_pass(tr, self.samples, s.order, self.pattern, self.y_pattern, s.shadowed, 0, None, bar)
            self.rays_cast += int(self.samples.active.sum()) * r
            return d, None
        r0 = s.rays if s.shadowed else rb
        self.src_store = HitStore(self.hit_budget)
        with self._bar(self.sources, r0, "direct" if self.samples_are_sources else "direct (sources)") as bar:
            d_src = direct_pass(tr, self.sources, s.order, self.pattern, self.y_pattern, s.shadowed, rb,
                                self.src_store, bar)
        self.rays_cast += int(self.sources.active.sum()) * r0
        if self.samples_are_sources:
            return d_src[:self.world.n_receiver_vertices], d_src
        self.smp_store = HitStore(max(0.0, self.hit_budget - self.src_store.used))
        with self._bar(self.samples, r0, "direct") as bar:
            d = direct_pass(tr, self.samples, s.order, self.pattern, self.y_pattern, s.shadowed, rb,
                            self.smp_store, bar)
        self.rays_cast += int(self.samples.active.sum()) * r0
        return d, d_src

    def bounce(self, k: int, prev: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Bounce k: light gathered (n, c, k2) float32 at the output samples from `prev` (V, c, k2), the exit
        radiance of the bounce sources after bounce k - 1; and the same at the sources when they are the output
        samples (else None: `source_bounce` computes it when another bounce follows)."""
        if self.samples_are_sources:
            g_src = self.source_bounce(k, prev, f"bounce {k}")
            return g_src[:self.world.n_receiver_vertices], g_src
        with self._bar(self.samples, len(self.pattern_hits), f"bounce {k}") as bar:
            g, cast = bounce_pass(self.tracer, self.samples, prev, self.pattern_hits, self.smp_store, bar)
        self.rays_cast += cast
        return g, None

    def source_bounce(self, k: int, prev: np.ndarray, label: str | None = None) -> np.ndarray:
        """Bounce k gathered at the bounce sources, (V, c, k2) float32 (no albedo)."""
        with self._bar(self.sources, len(self.pattern_hits), label or f"bounce {k} (sources)") as bar:
            g_src, cast = bounce_pass(self.tracer, self.sources, prev, self.pattern_hits, self.src_store, bar)
        self.rays_cast += cast
        return g_src

    @property
    def stored_hits(self) -> int:
        return sum(0 if st is None else st.stored_hits for st in (self.src_store, self.smp_store))


def _run(world: "World", samples: SampleSet | None, settings: BakeSettings, progress: bool, extra_notes,
         kind: str = "vertices"):
    """The bake: the direct pass, then one bounce pass per bounce; returns (samples, transfer, bounce parts,
    metadata)."""
    s = settings
    run = Passes(world, samples, s, progress, kind)
    samples, sss, samples_are_sources = run.samples, run.sss, run.samples_are_sources
    n2, nb2 = s.order ** 2, s.effective_bounce_order ** 2
    run.lap("setup")
    d, d_src = run.direct()
    run.lap("direct")
    # --- channels: RGB only where colour can appear ---------------------------------------------------------
    sources = run.sources
    src_rgb = s.interreflected and not is_grey(sources.albedo, sources.active)
    smp_rgb = not s.albedo_apart and not is_grey(samples.albedo, samples.active)
    c = 3 if (src_rgb or smp_rgb or sss) else 1
    c_src = 3 if (src_rgb or sss) else 1
    rho = samples.albedo[:, :c].astype(np.float32)[:, :, None]  # (n, c, 1)
    own = np.ones_like(rho) if s.albedo_apart else rho

    parts = [np.broadcast_to(own * d.astype(np.float32)[:, None, :], (samples.n, c, n2)).copy()]
    if sss:
        sss.samples(d, parts[0], own, samples.positions, samples_are_sources)
    energy = [float(np.abs(parts[0][:, :, 0]).mean())]
    notes = list(extra_notes)
    if s.interreflected:
        rho_src = sources.albedo[:, :c_src].astype(np.float32)[:, :, None]
        prev = rho_src * d_src[:, None, :nb2].astype(np.float32)  # (V, c_src, nb2), exit radiance at sources
        if sss:
            sss.sources(d_src[:, :nb2], prev, rho_src, world.positions)
        for k in range(1, s.max_bounces + 1):
            g, g_src = run.bounce(k, prev)
            part = np.zeros((samples.n, c, n2), np.float32)
            part[:, :, :nb2] = own * g  # g has c_src channels, broadcast to c
            if sss:
                sss.samples(g, part[:, :, :nb2], own, samples.positions, samples_are_sources)
            parts.append(part)
            energy.append(float(np.abs(part[:, :, 0]).mean()))
            run.lap("bounces")
            if s.tolerance is not None and energy[-1] <= s.tolerance * max(energy[0], 1e-30):
                break
            if k == s.max_bounces:
                break
            g_src = run.source_bounce(k, prev) if g_src is None else g_src
            prev = rho_src * g_src
            if sss:
                sss.sources(g_src, prev, rho_src, world.positions)
        if s.tolerance is not None and len(parts) - 1 == MAX_BOUNCES and energy[-1] > s.tolerance * energy[0]:
            notes.append(f"tolerance {s.tolerance} not reached after {MAX_BOUNCES} bounces")
    bounce_parts = np.stack(parts)
    transfer = bounce_parts.sum(axis=0)
    run.lap("pack")
    elapsed = time.perf_counter() - run.t_start
    if not np.all(np.isfinite(transfer)):
        raise PrtkitError("bake produced non-finite transfer (a scene with NaN geometry slipped through)")
    scene = world.scene
    metadata = {
        "mode": s.mode, "direct": "shadowed" if s.shadowed else "unshadowed", "order": s.order, "rays": s.rays,
        "bounce_rays": s.effective_bounce_rays if s.interreflected else None,
        "bounce_order": s.effective_bounce_order if s.interreflected else None,
        "bounces": len(parts) - 1, "tolerance": s.tolerance, "bounce_energy": energy, "seed": s.seed,
        "albedo_apart": bool(s.albedo_apart), "channels": c, "time_s": round(elapsed, 3),
        "rays_cast": run.rays_cast, "rays_per_s": round(run.rays_cast / elapsed, 1) if elapsed > 0 else None,
        "sampling": "scrambled Sobol, concentric disk + Malley (cosine), per-sample twist",
        "rotation": "rotate_sh_batch (ZYZ)", "ray_offset": run.tracer.offset, "tmin": run.tracer.tmin,
        "tmax": s.tmax, "stored_hits": run.stored_hits, "timings_s": run.timings, "threads": run.tracer.threads,
        "prtkit_version": __version__, "settings": s.metadata(),
        "scene": scene.describe(),
        "repairs": {o.name: list(o.repairs) for o in scene.objects},
        "auxiliary_rays": dict(world.aux_rays),
        "surface_cache": world.cache.summary(world.cache_spacing, world.shading_normals) if s.interreflected
        else None,
        "notes": notes,
        "objects": [o.name for o in world.receivers],
        "subsurface": sss.metadata() if sss else None,
    }
    return samples, transfer, bounce_parts, metadata


def _repair_folds(world: World, s: BakeSettings, transfer, parts, meta) -> None:
    """Count receiver vertices enclosed by the surface (folds) per object, note them in the repairs and, with
    `fix_folds`, fill their transfer from the nearest visible neighbours (prtkit.bake.folds), in place."""
    n = world.n_receiver_vertices
    rv = world.receiver_vertices()
    pattern = cosine_pattern(FOLD_RAYS, s.seed)
    offset = OFFSET_FRACTION * world.diag
    back = np.zeros(n)
    fnorm = world.face_normals.astype(np.float64)

    def work(a, b):
        frames = sample_frames(rv.normals[a:b], np.arange(a, b), s.seed, STREAM_PROXIMITY)
        o1, d1, _, _ = generate_rays(rv.positions[a:b], rv.offset_dirs[a:b], frames, pattern, offset, FOLD_RAYS)
        hits = world.caster.intersect(o1, d1)
        is_back = hits.hit & (np.einsum("ij,ij->i", fnorm[np.maximum(hits.tri, 0)], d1) > 0)
        back[a:b] = is_back.reshape(b - a, FOLD_RAYS).mean(axis=1)

    parallel_chunks(work, n, max(1, RAYS_PER_CHUNK // FOLD_RAYS), s.threads or n_threads())
    world.aux_rays["folds"] += n * FOLD_RAYS
    meta["auxiliary_rays"] = dict(world.aux_rays)
    bad = enclosed_vertices(back, rv.active)
    meta["enclosed_vertices"] = int(bad.sum())
    if not bad.any():
        return
    faces = world.faces[:world.n_receiver_faces]
    if s.fix_folds:
        flat = np.concatenate([transfer.reshape(n, -1), parts.transpose(1, 0, 2, 3).reshape(n, -1)], axis=1)
        fill_from_neighbours(flat, bad, faces)
        k = transfer[0].size
        transfer[:] = flat[:, :k].reshape(transfer.shape)
        parts[:] = flat[:, k:].reshape((n,) + (parts.shape[0],) + parts.shape[2:]).transpose(1, 0, 2, 3)
    for i, o in enumerate(world.receivers):
        cnt = int(bad[world.vertex_offsets[i]:world.vertex_offsets[i + 1]].sum())
        if cnt:
            what = "transfer taken from the nearest visible neighbours" if s.fix_folds else "left as baked " \
                "(fix_folds off)"
            meta["repairs"].setdefault(o.name, []).append(
                f"{cnt} vertices enclosed by the surface (folds: > {ENCLOSED_FRACTION:.0%} of rays hit back "
                f"faces): {what}")


def receiver_geometry(world: World):
    """The receivers' mesh as a .prt stores it: (vertices (V, 3) float32, faces (F, 3), layout UVs (V, 2)
    float32 or None, object ids (V,) int16)."""
    n = world.n_receiver_vertices
    verts = world.positions[:n].astype(np.float32)
    faces = world.faces[:world.n_receiver_faces]
    uvs = layout_uvs(world.receivers)
    uvs = None if uvs is None else uvs.astype(np.float32)
    ids = np.concatenate([np.full(o.n_vertices, i, np.int16) for i, o in enumerate(world.receivers)]) \
        if world.receivers else None
    return verts, faces, uvs, ids


def bake(scene, settings: BakeSettings | None = None, *, progress: bool = True, **kwargs) -> PRTData:
    """Bake diffuse transfer for every receiver vertex, or every texel of the receivers' UV layout.

    Parameters
    ----------
    scene : Scene or path
        A `Scene`, a scene/mesh file for `prtkit.scene.load_scene`, or "demo" (`demo_scene()`).
    settings : BakeSettings, optional
        What to compute (order, rays, mode, bounces, texels, ...); default `BakeSettings()`.
    progress : bool
        Show progress bars.
    **kwargs
        Fields of `BakeSettings` (e.g. ``order=3, rays=64``), replacing those of `settings`.

    Returns
    -------
    PRTData
        transfer (n, c, order**2) float32, c = 3 where albedos differ per channel, else 1. Its metadata holds
        the settings (``metadata["settings"]``), timings, ray counts and the scene's repairs.

    Examples
    --------
    >>> from prtkit.scene import demo_scene
    >>> prt = bake(demo_scene(16), order=3, rays=64, progress=False)      # doctest: +SKIP
    >>> prt.transfer.shape                                                # doctest: +SKIP
    (40172, 3, 9)
    """
    s = BakeSettings.from_kwargs(_settings_arg(settings), **kwargs)
    scene = as_scene(scene)
    if not scene.receivers:
        raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing to bake)")
    from threadpoolctl import threadpool_limits

    if s.max_edge is not None and not s.is_texel_bake:
        from ..scene.subdivide import subdivide_receivers

        scene = subdivide_receivers(scene, float(s.max_edge))
    with threadpool_limits(1):  # BLAS stays single-threaded inside the ray-casting threads
        scene, resolution, lightmap = texel_layout(scene, s)
        world = World(scene, s)
        coords = None
        if resolution is not None:
            samples, coords, n_inner, tnotes = texel_samples(world, resolution)
            samples, transfer, parts, meta = _run(world, samples, s, progress, tnotes, kind="texels")
            meta["lightmap"] = lightmap
            meta["n_inner_texels"] = n_inner
            meta["n_gutter_texels"] = int(len(coords) - n_inner)
        else:
            samples, transfer, parts, meta = _run(world, None, s, progress, world.coarse_receiver_notes(s))
            _repair_folds(world, s, transfer, parts, meta)
    verts, faces, uvs, ids = receiver_geometry(world)
    prt = PRTData(
        transfer=transfer, order=s.order, sample_kind="vertices" if coords is None else "texels",
        positions=samples.positions.astype(np.float32), normals=samples.normals.astype(np.float32),
        albedo=samples.albedo.astype(np.float32), albedo_applied=not s.albedo_apart, bounces=parts,
        mesh_vertices=verts, mesh_faces=faces, mesh_uvs=uvs, texel_resolution=resolution, texel_coords=coords,
        object_ids=ids, metadata=meta).validate("bake")
    return prt if coords is None else with_seams(prt, s.stitch_seams)


def bake_points(scene, points, normals, albedo=(1.0, 1.0, 1.0), settings: BakeSettings | None = None, *,
                progress: bool = True, **kwargs) -> PRTData:
    """Bake transfer at arbitrary points with given normals; the scene's objects shadow and bounce light.

    Parameters
    ----------
    points : (n, 3) float
    normals : (n, 3) float
        Need not be unit; zero or NaN is an error.
    albedo : (3,) or (n, 3) float in [0, 1]
    settings, progress, **kwargs : as `bake` (texels do not apply).

    Returns
    -------
    PRTData with sample_kind "points" (mesh_* hold the scene's receivers, if any).

    Examples
    --------
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> ball = object_from_arrays("ball", *sphere_mesh(1.0, 2)[:2], role="blocker")
    >>> prt = bake_points(Scene([ball]), [[0, 2, 0]], [[0, 1, 0]], mode="shadowed", order=2, rays=256,
    ...                   progress=False)
    >>> round(float(prt.transfer[0, 0, 0] * 2 * np.sqrt(np.pi)), 6)    # unoccluded: t_00 = Y_00 = 1/(2 sqrt(pi))
    1.0
    """
    s = BakeSettings.from_kwargs(_settings_arg(settings), **kwargs)
    if s.is_texel_bake:
        raise PrtkitError("texels do not apply to bake_points (the points are the samples)")
    scene = as_scene(scene)
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) == 0:
        raise PrtkitError(f"points must be a non-empty (n, 3) array, got shape {p.shape}")
    if n.shape != p.shape:
        raise PrtkitError(f"normals must have the shape of points {p.shape}, got {n.shape}")
    if not np.all(np.isfinite(p)):
        raise PrtkitError("points contain NaN or infinite values")
    length = np.linalg.norm(n, axis=1)
    if not np.all(np.isfinite(length)) or np.any(length == 0):
        raise PrtkitError("normals contain zero-length, NaN or infinite vectors")
    a = np.asarray(albedo, dtype=np.float64)
    if a.shape == (3,):
        a = np.broadcast_to(a, p.shape).copy()
    if a.shape != p.shape or not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 1:
        raise PrtkitError(f"albedo must be (3,) or (n, 3) values in [0, 1], got shape {a.shape}")
    samples = SampleSet(p, n / length[:, None], a, np.ones(len(p), bool), STREAM_SAMPLES)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        world = World(scene, s)
        samples, transfer, parts, meta = _run(world, samples, s, progress, [], kind="points")
    verts, faces, uvs, ids = receiver_geometry(world) if world.receivers else (None, None, None, None)
    return PRTData(
        transfer=transfer, order=s.order, sample_kind="points", positions=samples.positions.astype(np.float32),
        normals=samples.normals.astype(np.float32), albedo=samples.albedo.astype(np.float32),
        albedo_applied=not s.albedo_apart, bounces=parts, mesh_vertices=verts, mesh_faces=faces, mesh_uvs=uvs,
        object_ids=ids, metadata=meta).validate("bake_points")


def _settings_arg(settings):
    if settings is None or isinstance(settings, BakeSettings):
        return settings
    raise PrtkitError(f"settings must be a BakeSettings (pass other settings by name, e.g. order=3), "
                      f"got {type(settings).__name__}")
