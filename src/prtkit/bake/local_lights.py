"""Light maps of local lights: direct light by next-event estimation, then every bounce through the surface cache
(docs/baking.md, "Local lights"; the talk's "multiple light maps ... change intensities on the fly").

Direct irradiance at a sample p of normal n (one map per light group; x the light's position, I its intensity,
f its spot falloff; y_j S stratified points on an area light of radiance L, area A and normal n_l):

    point, spot:  E(p) = I f(w) max(n.w, 0) V(p, x) / |x - p|^2,                 w = (x - p) / |x - p|
    area:         E(p) = A / S sum_j L max(n.w_j, 0) max(-n_l.w_j, 0) V(p, y_j) / |y_j - p|^2

(the area form of the rendering equation's direct term, e.g. pbrt-v4 section 12.2, sampled uniformly by area).
The y_j are a scrambled Sobol net over the light, chosen triangle by area and mapped by the square-to-triangle
warp (sqrt(u0), pbrt-v4 SampleUniformTriangle), shifted per sample by a hashed Cranley-Patterson rotation.
Exit radiance B_0(p) = rho_p / pi E(p), plus the emitted radiance on an emissive receiver's own vertices.

Bounce k (the diffuse passes' bounce, prtkit.bake.transport.bounce_pass, with the surface cache carrying
B_(k-1) between surfaces): B_k(p) = rho_p / R_b sum_j B_(k-1)(q_j), over R_b cosine-distributed rays. The pass is
indifferent to what the last axis holds: here it is the N light groups instead of SH coefficients, so one pass
carries every light. The bounce rays' hits are cast once and kept (a HitStore) for all bounces.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, fields, replace

import numpy as np

from .. import __version__
from .._util import n_threads, progress as progress_bar
from ..errors import PrtkitError
from ..io.lightmapfile import LightMapData
from ..scene.local_lights import lights_outside, scene_lights
from ..scene.offset import OFFSET_FRACTION
from ..scene.raycast import parallel_chunks
from .api import World, as_scene, receiver_geometry, texel_samples
from .layout import texel_layout
from .sampling import STREAM_SAMPLES, cosine_pattern, sample_frames
from .settings import BakeSettings, MAX_BOUNCES
from .transport import RAYS_PER_CHUNK, HitStore, SampleSet, Tracer, bounce_pass, collect_hits

__all__ = ["LightMapSettings", "bake_light_maps", "direct_light", "MAX_AREA_SAMPLES"]

MAX_AREA_SAMPLES = 1 << 16
#: Hash stream of the per-sample shifts of the area-light pattern.
STREAM_LIGHTS = 0x11647


@dataclass(frozen=True)
class LightMapSettings:
    """Settings of a light-map bake.

    Attributes
    ----------
    bake : BakeSettings
        What the bounces use: mode (interreflected for bounces), bounces or tolerance, rays (the bounce rays
        are its `effective_bounce_rays`), seed, cache spacing, shading normals, texels; order does not apply.
    area_samples : int
        Stratified points per area light and sample (next-event estimation), 1..65536.
    lights : tuple of str or None
        Light (or group) names to bake; None: every light of the scene.

    Examples
    --------
    >>> LightMapSettings.from_kwargs(area_samples=16, bounces=4).bake.bounces
    4
    """

    bake: BakeSettings = field(default_factory=BakeSettings)
    area_samples: int = 64
    lights: tuple | None = None

    def __post_init__(self):
        a = self.area_samples
        if isinstance(a, bool) or not isinstance(a, (int, np.integer)) or not 1 <= a <= MAX_AREA_SAMPLES:
            raise PrtkitError(f"area_samples must be an integer in 1..{MAX_AREA_SAMPLES}, got {a!r}")
        if not isinstance(self.bake, BakeSettings):
            raise PrtkitError(f"bake must be a BakeSettings, got {type(self.bake).__name__}")

    @classmethod
    def from_kwargs(cls, settings: "LightMapSettings | None" = None, **kwargs) -> "LightMapSettings":
        """`settings` with fields replaced; names of BakeSettings fields go to `bake`."""
        s = settings or cls()
        own = {f.name for f in fields(cls)} - {"bake"}
        mine = {k: v for k, v in kwargs.items() if k in own}
        rest = {k: v for k, v in kwargs.items() if k not in own}
        if "lights" in mine and mine["lights"] is not None:
            mine["lights"] = tuple(mine["lights"])
        return replace(s, bake=BakeSettings.from_kwargs(s.bake, **rest), **mine)

    def metadata(self) -> dict:
        return {"area_samples": int(self.area_samples), "lights": None if self.lights is None else
                list(self.lights), "bake": self.bake.metadata()}


def _sobol(n: int, seed: int) -> np.ndarray:
    import warnings

    from scipy.stats import qmc

    with warnings.catch_warnings():  # non-power-of-two counts lose a little balance
        warnings.simplefilter("ignore")
        return qmc.Sobol(d=2, scramble=True, seed=np.random.default_rng([seed, STREAM_LIGHTS])).random(n)


def _shifts(ids: np.ndarray, seed: int, stream: int) -> np.ndarray:
    """(m, 2) Cranley-Patterson shifts in [0, 1)^2 hashed from (seed, stream, sample id): independent of chunking."""
    f = sample_frames(np.tile([0.0, 0.0, 1.0], (len(ids), 1)), ids, seed, stream ^ STREAM_LIGHTS)
    # the twist angle of a +z frame, atan2(F[1,0], F[0,0]), is a hash of the id; two of them make a 2D shift
    a = (np.arctan2(f[:, 1, 0], f[:, 0, 0]) / (2 * np.pi)) % 1.0
    g = sample_frames(np.tile([0.0, 0.0, 1.0], (len(ids), 1)), ids, seed ^ 0x5A5A5A5A, stream ^ STREAM_LIGHTS)
    b = (np.arctan2(g[:, 1, 0], g[:, 0, 0]) / (2 * np.pi)) % 1.0
    return np.stack([a, b], axis=1)


class _AreaSampler:
    """Points y on an area light's triangles from u in [0, 1)^2: triangle by area (u0), then the square-to-
    triangle warp b = (1 - sqrt(u0'), sqrt(u0') (1 - u1), sqrt(u0') u1) (pbrt-v4 SampleUniformTriangle)."""

    def __init__(self, light):
        t = light.triangles
        self.tri = t
        a = light.areas()
        self.area = float(a.sum())
        self.cdf = np.cumsum(a) / self.area
        self.frac = a / self.area
        n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        self.normals = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)

    def sample(self, u: np.ndarray):
        """u (k, 2) -> points (k, 3), their triangles' unit normals (k, 3)."""
        t = np.minimum(np.searchsorted(self.cdf, u[:, 0], side="right"), len(self.cdf) - 1)
        lo = self.cdf[t] - self.frac[t]
        u0 = np.clip((u[:, 0] - lo) / np.maximum(self.frac[t], 1e-300), 0.0, 1.0)
        su = np.sqrt(u0)
        b0, b1, b2 = 1.0 - su, su * (1.0 - u[:, 1]), su * u[:, 1]
        tri = self.tri[t]
        return b0[:, None] * tri[:, 0] + b1[:, None] * tri[:, 1] + b2[:, None] * tri[:, 2], self.normals[t]


def _occluded(tracer: Tracer, o: np.ndarray, d: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """(k,) bool: is the segment o + t d, 0 < t < dist, blocked (d unit)?"""
    if not len(o):
        return np.zeros(0, bool)
    res = tracer.caster._scene.run(np.ascontiguousarray(o, np.float32), np.ascontiguousarray(d, np.float32),
                                   query="OCCLUDED", dists=np.ascontiguousarray(dist, np.float32))
    return res >= 0


def direct_light(tracer: Tracer, samples: SampleSet, lights: list, group_of: np.ndarray, n_groups: int,
                 area_samples: int, shadowed: bool = True, bar=None) -> np.ndarray:
    """Direct irradiance E (n, 3, n_groups) float32 of every sample from every light (module docstring).

    Parameters
    ----------
    tracer : Tracer
        Casts the shadow rays (origins offset as in the diffuse passes).
    samples : SampleSet
    lights : list of LocalLight
    group_of : (L,) int
        The map each light adds to.
    area_samples : int
        S, points per area light and sample.
    shadowed : bool
        Test visibility (False: V = 1).
    """
    out = np.zeros((samples.n, 3, n_groups), np.float32)
    ids = np.flatnonzero(samples.active)
    pattern = _sobol(area_samples, tracer.seed)
    samplers = [_AreaSampler(light) if light.is_area else None for light in lights]
    per_sample = sum(area_samples if s is not None else 1 for s in samplers)
    m = max(1, RAYS_PER_CHUNK // max(per_sample, 1))

    def work(a, b):
        sel = ids[a:b]
        p = samples.positions[sel]
        n = samples.normals[sel]
        o = p + tracer.offset * samples.offset_dirs[sel]
        k = len(sel)
        shift = _shifts(sel + samples.first_id, tracer.seed, samples.stream)
        for light, sampler, g in zip(lights, samplers, group_of):
            if sampler is None:  # point, spot: one shadow ray
                w = light.position[None, :] - p
                dist = np.linalg.norm(w, axis=1)
                w = w / np.maximum(dist, 1e-300)[:, None]
                cos_p = np.einsum("ij,ij->i", n, w)
                f = light.falloff(-w @ light.direction) if light.kind == "spot" else np.ones(k)
                e = np.where(cos_p > 0, f * cos_p / np.maximum(dist * dist, 1e-300), 0.0)
                live = np.flatnonzero(e > 0)
                if shadowed and len(live):  # the shadow ray leaves from the offset origin
                    wo = light.position[None, :] - o[live]
                    seg = np.linalg.norm(wo, axis=1)
                    e[live[_occluded(tracer, o[live], wo / seg[:, None], seg)]] = 0.0
            else:
                u = (pattern[None, :, :] + shift[:, None, :]) % 1.0  # (k, S, 2)
                y, n_l = sampler.sample(u.reshape(-1, 2))
                w = y - np.repeat(p, area_samples, axis=0)
                dist = np.linalg.norm(w, axis=1)
                w = w / np.maximum(dist, 1e-300)[:, None]
                cos_p = np.einsum("ij,ij->i", np.repeat(n, area_samples, axis=0), w)
                cos_l = -np.einsum("ij,ij->i", n_l, w)
                c = np.where((cos_p > 0) & (cos_l > 0), cos_p * cos_l / np.maximum(dist * dist, 1e-300), 0.0)
                live = np.flatnonzero(c > 0)
                if shadowed and len(live):
                    oo = np.repeat(o, area_samples, axis=0)[live]
                    wo = y[live] - oo
                    seg = np.linalg.norm(wo, axis=1)
                    # stop short of the light: an emissive object is itself geometry
                    c[live[_occluded(tracer, oo, wo / seg[:, None], seg - 2 * tracer.offset)]] = 0.0
                e = c.reshape(k, area_samples).sum(axis=1) * (sampler.area / area_samples)
            out[sel, :, g] += (e[:, None] * light.color[None, :]).astype(np.float32)
        return None

    parallel_chunks(work, len(ids), m, tracer.threads,
                    on_done=None if bar is None else (lambda c: bar.update(c * per_sample)))
    return out


def _groups(lights: list, wanted) -> tuple[list, np.ndarray, list]:
    """(lights kept, their map index, the maps' names) in first-seen order; `wanted` names lights or groups."""
    if wanted is not None:
        known = {x.name for x in lights} | {x.group_name for x in lights}
        missing = [w for w in wanted if w not in known]
        if missing:
            raise PrtkitError(f"lights: no light or group named {', '.join(map(repr, missing))} (the scene has "
                              f"{', '.join(sorted(known)) or 'none'})")
        lights = [x for x in lights if x.name in wanted or x.group_name in wanted]
    names = list(dict.fromkeys(x.group_name for x in lights))
    return lights, np.array([names.index(x.group_name) for x in lights], dtype=np.int64), names


def bake_light_maps(scene, settings: LightMapSettings | None = None, *, points=None, normals=None,
                    albedo=(1.0, 1.0, 1.0), progress: bool = True, **kwargs) -> LightMapData:
    """Bake one light map per local light (or light group): direct light, shadows and bounces.

    Parameters
    ----------
    scene : Scene or path
        Its lights: the scene file's ``[[lights]]`` and every emissive object (prtkit.scene.local_lights).
    settings : LightMapSettings, optional
    points, normals : (n, 3) float, optional
        Bake these points (sample kind "points") instead of the receivers' vertices or texels.
    albedo : (3,) or (n, 3) float
        The points' albedo.
    progress : bool
    **kwargs
        Fields of LightMapSettings or BakeSettings (e.g. ``area_samples=16, bounces=4``).

    Returns
    -------
    LightMapData
        maps (n, N, 3): exit radiance of each sample under each light at its scene-file emission.

    Examples
    --------
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.local_lights import LocalLight
    >>> from prtkit.scene.shapes import plane_mesh
    >>> v, f, _ = plane_mesh((2.0, 2.0), 4)
    >>> lamp = LocalLight("lamp", "point", np.full(3, np.pi), position=np.array([0.0, 1.0, 0.0]))
    >>> scene = Scene([object_from_arrays("floor", v, f, albedo=1.0)], lights=[lamp])
    >>> lm = bake_light_maps(scene, bounces=0, progress=False)
    >>> round(float(lm.maps[12, 0, 0]), 6)        # centre vertex: rho / pi * I / d^2 = 1
    1.0
    """
    s = LightMapSettings.from_kwargs(settings, **kwargs) if kwargs or settings is None else settings
    if not isinstance(s, LightMapSettings):
        raise PrtkitError(f"settings must be a LightMapSettings, got {type(s).__name__}")
    b = s.bake
    scene = as_scene(scene)
    t0 = time.perf_counter()
    lights, group_of, names = _groups(scene_lights(scene), s.lights)
    if not lights:
        raise PrtkitError(f"scene {scene.name!r} has no local lights (add [[lights]] to the scene file, or an "
                          f"emissive material)")
    notes = lights_outside(scene, lights)
    if points is None and not scene.receivers:
        raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing to bake)")
    from threadpoolctl import threadpool_limits

    disable = None if progress else True
    with threadpool_limits(1):
        resolution = lightmap = coords = None
        if points is None:
            if b.max_edge is not None and not b.is_texel_bake:
                from ..scene.subdivide import subdivide_receivers

                scene = subdivide_receivers(scene, float(b.max_edge))
            scene, resolution, lightmap = texel_layout(scene, b)
        world = World(scene, b)
        sources = world.sources()
        if points is not None:
            samples = _point_samples(points, normals, albedo)
        elif resolution is not None:
            samples, coords, n_inner, tnotes = texel_samples(world, resolution)
            notes += tnotes
        else:
            samples = None
        tracer = Tracer(caster=world.caster, faces=world.faces, face_normals=world.face_normals,
                        offset=OFFSET_FRACTION * world.diag, tmin=0.0 if b.tmin is None else float(b.tmin),
                        tmax=b.tmax, threads=b.threads or n_threads(), seed=b.seed, cache=world.cache)
        G = len(names)
        per = sum(s.area_samples if x.is_area else 1 for x in lights)
        rays = 0
        with progress_bar(int(sources.active.sum()) * per, "direct light (sources)" if samples is not None
                          else "direct light", "ray", disable=disable) as bar:
            e_src = direct_light(tracer, sources, lights, group_of, G, s.area_samples, b.shadowed, bar)
        rays += int(sources.active.sum()) * per
        if samples is None:
            samples, e = world.receiver_vertices(), e_src[:world.n_receiver_vertices]
        else:
            with progress_bar(int(samples.active.sum()) * per, "direct light", "ray", disable=disable) as bar:
                e = direct_light(tracer, samples, lights, group_of, G, s.area_samples, b.shadowed, bar)
            rays += int(samples.active.sum()) * per
        same = points is None and resolution is None  # a vertex bake: the samples are the first sources
        rho = samples.albedo.astype(np.float32)[:, :, None]
        parts = [rho * e / np.float32(np.pi)]
        if same:  # an emissive receiver's own vertices show its emission
            for i, o in enumerate(world.receivers):
                for light, g in zip(lights, group_of):
                    if light.kind == "emissive" and light.source == o.name:
                        lo, hi = world.vertex_offsets[i], world.vertex_offsets[i + 1]
                        act = samples.active[lo:hi, None]
                        parts[0][lo:hi, :, g] += np.where(act, light.color[None, :], 0.0).astype(np.float32)
        energy = [float(np.abs(rho * e / np.float32(np.pi)).mean())]
        if b.interreflected:
            rho_src = sources.albedo.astype(np.float32)[:, :, None]
            prev = rho_src * e_src / np.float32(np.pi)
            hits = b.effective_bounce_rays
            pattern_hits = cosine_pattern(b.rays, b.seed)[:hits]
            src_store = HitStore(np.inf)
            with progress_bar(int(sources.active.sum()) * hits, "bounce rays", "ray", disable=disable) as bar:
                rays += collect_hits(tracer, sources, pattern_hits, src_store, bar)
            smp_store = None
            if not same:
                smp_store = HitStore(np.inf)
                rays += collect_hits(tracer, samples, pattern_hits, smp_store)
            for k in range(1, b.max_bounces + 1):
                g_src, _ = bounce_pass(tracer, sources, prev, pattern_hits, src_store)
                g = g_src[:world.n_receiver_vertices] if same else \
                    bounce_pass(tracer, samples, prev, pattern_hits, smp_store)[0]
                parts.append(rho * g)
                energy.append(float(np.abs(parts[-1]).mean()))
                prev = rho_src * g_src
                if b.tolerance is not None and energy[-1] <= b.tolerance * max(energy[0], 1e-30):
                    break
            if b.tolerance is not None and len(parts) - 1 == MAX_BOUNCES and energy[-1] > b.tolerance * energy[0]:
                notes.append(f"tolerance {b.tolerance} not reached after {MAX_BOUNCES} bounces")
    bounces = np.stack(parts).transpose(0, 1, 3, 2).copy()  # (b, n, N, 3)
    maps = bounces.sum(axis=0)
    if not np.all(np.isfinite(maps)):
        raise PrtkitError("light-map bake produced non-finite values")
    entries = [{"name": nm, "lights": [x.describe() for x, g in zip(lights, group_of) if g == i]}
               for i, nm in enumerate(names)]
    elapsed = time.perf_counter() - t0
    meta = {"kind": "light maps", "bounces": len(parts) - 1, "bounce_energy": energy, "rays_cast": rays,
            "time_s": round(elapsed, 3), "settings": s.metadata(), "scene": scene.describe(), "notes": notes,
            "prtkit_version": __version__, "objects": [o.name for o in world.receivers],
            "surface_cache": world.cache.summary(world.cache_spacing, world.shading_normals)
            if b.interreflected else None, "lightmap": lightmap}
    verts, faces, uvs, ids = receiver_geometry(world) if world.receivers else (None, None, None, None)
    kind = "points" if points is not None else ("texels" if resolution is not None else "vertices")
    return LightMapData(order=1, sample_kind=kind, positions=samples.positions.astype(np.float32),
                        normals=samples.normals.astype(np.float32), albedo=samples.albedo.astype(np.float32),
                        albedo_applied=True, maps=maps, bounces=bounces, lights=entries, mesh_vertices=verts,
                        mesh_faces=faces, mesh_uvs=uvs, texel_resolution=resolution, texel_coords=coords,
                        object_ids=ids, metadata=meta).validate("bake_light_maps")


def _point_samples(points, normals, albedo) -> SampleSet:
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or not len(p) or n.shape != p.shape:
        raise PrtkitError(f"points and normals must be non-empty (n, 3) arrays, got {p.shape} and {n.shape}")
    length = np.linalg.norm(n, axis=1)
    if not np.all(np.isfinite(p)) or not np.all(np.isfinite(length)) or np.any(length == 0):
        raise PrtkitError("points and normals must be finite, normals non-zero")
    a = np.broadcast_to(np.asarray(albedo, dtype=np.float64), p.shape).copy()
    if not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 1:
        raise PrtkitError("albedo must be values in [0, 1]")
    return SampleSet(p, n / length[:, None], a, np.ones(len(p), bool), STREAM_SAMPLES)
