"""`bake` and `bake_points`: diffuse PRT transfer for a scene's vertices, texels, or given points.

The equations are in prtkit.bake.transport (direct and bounce passes) and docs/baking.md. This module checks
arguments, builds the sample sets and the Embree scene, runs the passes and packs a `PRTData`.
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
from ..scene.raycast import RayCaster
from ..scene.repair import face_normals
from ..scene.texture import sample_texture
from ..sh import eval_sh
from .sampling import STREAM_SAMPLES, STREAM_SOURCES, cosine_pattern
from .subsurface import SubsurfaceSettings, subsurface_for
from .texels import rasterize_uv
from .transport import HitStore, SampleSet, Tracer, bounce_pass, direct_pass

__all__ = ["bake", "bake_points", "default_bounce_rays", "MODES", "MAX_BAKE_ORDER", "MAX_RAYS", "MAX_BOUNCES"]

MODES = ("unshadowed", "shadowed", "interreflected")
MAX_BAKE_ORDER = 16
MAX_RAYS = 1 << 20
MAX_TEXELS = 8192
#: Safety cap on bounces in tolerance mode.
MAX_BOUNCES = 64
#: Origin offset, as a fraction of the scene's bounding-box diagonal. Vertices move along the mean normal of
#: every vertex at the same position (see `_offset_directions`), other samples along their normal.
OFFSET_FRACTION = 1e-4


def default_bounce_rays(rays: int) -> int:
    """Rays per sample of the bounce passes when not given: rays // 4 (at least 1).

    Bounced light is low frequency and a few times dimmer than the direct light (talk, "Sampling Issues:
    Transport"); benchmarks/bake_bench.py measures what this costs in error."""
    return max(1, rays // 4)


def _int_arg(value, name, lo, hi):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise PrtkitError(f"{name} must be an integer, got {value!r}")
    if not lo <= value <= hi:
        raise PrtkitError(f"{name} must be between {lo} and {hi}, got {value}")
    return int(value)


def _check_args(order, rays, mode, bounces, tolerance, seed, bounce_rays, bounce_order, tmin, tmax, direct):
    order = _int_arg(order, "order", 1, MAX_BAKE_ORDER)
    rays = _int_arg(rays, "rays", 1, MAX_RAYS)
    if mode not in MODES:
        raise PrtkitError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    bounces = _int_arg(bounces, "bounces", 0, MAX_BOUNCES)
    if tolerance is not None and not (isinstance(tolerance, (int, float)) and 0 < tolerance < 1):
        raise PrtkitError(f"tolerance must be a number in (0, 1), got {tolerance!r}")
    seed = _int_arg(seed, "seed", 0, 2 ** 32 - 1)
    bounce_rays = default_bounce_rays(rays) if bounce_rays is None else _int_arg(bounce_rays, "bounce_rays", 1,
                                                                                 rays)
    bounce_order = order if bounce_order is None else _int_arg(bounce_order, "bounce_order", 1, order)
    for name, val in (("tmin", tmin), ("tmax", tmax)):
        if val is not None and not (isinstance(val, (int, float)) and np.isfinite(val) and val >= 0):
            raise PrtkitError(f"{name} must be a distance >= 0, got {val!r}")
    if tmin is not None and tmax is not None and tmax <= tmin:
        raise PrtkitError(f"tmax ({tmax}) must be larger than tmin ({tmin})")
    if tolerance is not None and mode != "interreflected":
        raise PrtkitError(f"tolerance applies to mode interreflected only (mode is {mode})")
    if direct not in ("shadowed", "unshadowed"):
        raise PrtkitError(f"direct must be shadowed or unshadowed, got {direct!r}")
    return order, rays, bounces, seed, bounce_rays, bounce_order


def _as_scene(scene) -> Scene:
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        from ..scene import demo_scene, load_scene

        if str(scene) == "demo" and not Path(scene).exists():
            return demo_scene()
        return load_scene(Path(scene))
    raise PrtkitError(f"scene must be a Scene or a path, got {type(scene).__name__}")


def _offset_directions(positions: np.ndarray, normals: np.ndarray, diag: float) -> np.ndarray:
    """(V, 3) float64 directions to move ray origins along: the normalised sum of the normals of all vertices
    at the same position, to 1e-7 of the scene's diagonal (a crease or a seam between objects has several
    copies with sharp normals, whose coordinates may differ in the last bits).

    A corner vertex of a box moved only along its own face normal stays on the two other walls' planes, and
    rays into those walls start on them and slip through; the mean normal moves it off all three. Where the
    mean is degenerate or leans more than ~78 degrees from the vertex's own normal, the own normal is used.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pairs = cKDTree(positions).query_pairs(1e-7 * diag, output_type="ndarray")
    if len(pairs) == 0:
        return normals
    n = len(positions)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    acc = np.zeros((label.max() + 1, 3))
    for c in range(3):
        acc[:, c] = np.bincount(label, weights=normals[:, c], minlength=len(acc))
    o = acc[label]
    length = np.linalg.norm(o, axis=1)
    o = o / np.where(length > 0, length, 1.0)[:, None]
    bad = (length < 1e-9) | (np.einsum("ij,ij->i", o, normals) < 0.2)
    o[bad] = normals[bad]
    return o


class _World:
    """All objects concatenated, receivers first: the bounce sources and the Embree scene."""

    def __init__(self, scene: Scene):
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
        self.offset_dirs = _offset_directions(self.positions, self.normals, scene.diagonal() or 1.0)
        self.faces = np.concatenate([o.faces + offs[i] for i, o in enumerate(objs)]).astype(np.int32)
        fn, _ = face_normals(self.positions, self.faces)
        self.face_normals = fn.astype(np.float32)

    def sources(self) -> SampleSet:
        return SampleSet(self.positions, self.normals, self.albedo, self.active, STREAM_SOURCES, self.offset_dirs)

    def receiver_vertices(self) -> SampleSet:
        n = self.n_receiver_vertices
        return SampleSet(self.positions[:n], self.normals[:n], self.albedo[:n], self.active[:n], STREAM_SOURCES,
                         self.offset_dirs[:n])


def _texel_samples(world: _World, resolution) -> tuple[SampleSet, np.ndarray, int, list]:
    notes = []
    for o in world.receivers:
        if o.uvs is None:
            raise PrtkitError(f"object {o.name!r} has no UVs: a texel bake (--texels) needs a UV layout on "
                              f"every receiver")
    uvs = np.concatenate([o.uvs for o in world.receivers])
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
    uv = np.einsum("nk,nkj->nj", bary, uvs[corners])
    for i, o in enumerate(world.receivers):
        if o.texture is not None:
            sel = (tri >= world.face_offsets[i]) & (tri < world.face_offsets[i + 1])
            albedo[sel] = np.clip(sample_texture(o.texture, uv[sel]), 0.0, 1.0)
    notes.append(f"{n_inner} inner texels, {len(coords) - n_inner} gutter texels (baked at the nearest "
                 f"surface point)")
    return SampleSet(pos, nrm, albedo, np.ones(len(pos), bool), STREAM_SAMPLES), coords, n_inner, notes


def _is_grey(albedo: np.ndarray, active: np.ndarray) -> bool:
    a = albedo[active]
    return bool(np.all(np.abs(a - a[:, :1]) <= 1e-6)) if len(a) else True


def _run(scene: Scene, samples: SampleSet | None, kind: str, order, rays, mode, bounces, tolerance, seed,
         albedo_apart, bounce_rays, bounce_order, tmin, tmax, direct, progress, threads, hit_budget, extra_notes,
         subsurface=None):
    t_start = time.perf_counter()
    world = _World(scene)
    diag = scene.diagonal() or 1.0
    tracer = Tracer(caster=RayCaster(world.positions, world.faces), faces=world.faces,
                    face_normals=world.face_normals, offset=OFFSET_FRACTION * diag,
                    tmin=0.0 if tmin is None else float(tmin), tmax=tmax,
                    threads=threads or n_threads(), seed=seed)
    need_bounces = mode == "interreflected" and (bounces > 0 or tolerance is not None)
    max_bounces = (MAX_BOUNCES if tolerance is not None else bounces) if need_bounces else 0
    shadowed = mode == "shadowed" or (mode == "interreflected" and direct == "shadowed")
    samples_are_sources = samples is None
    if samples is None:
        samples = world.receiver_vertices()
    n2, nb2 = order * order, bounce_order * bounce_order
    pattern = cosine_pattern(rays, seed)
    y_pattern = eval_sh(pattern, order).astype(np.float32)
    pattern_hits = pattern[:bounce_rays]
    disable = None if progress else True  # None: _util.progress decides (PRTKIT_PROGRESS=0 hides bars)
    sss = None if kind == "points" else subsurface_for(  # translucent receivers: after direct and each bounce
        subsurface, world.receivers, world.vertex_offsets, samples, samples_are_sources, world.albedo, disable)
    if hit_budget is None:
        hit_budget = 0.25 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    rays_cast = 0
    timings: dict = {}
    clock = [t_start]

    def lap(name: str) -> None:
        now = time.perf_counter()
        timings[name] = round(timings.get(name, 0.0) + now - clock[0], 3)
        clock[0] = now

    lap("setup")

    def n_rays(s: SampleSet, r: int) -> int:
        return int(s.active.sum()) * r

    # --- direct pass ---------------------------------------------------------------------------------------
    sources = world.sources()
    src_store = smp_store = None
    d_src = None
    if need_bounces:
        src_store = HitStore(hit_budget)
        r0 = rays if shadowed else bounce_rays
        with progress_bar(n_rays(sources, r0), "direct (sources)" if not samples_are_sources else "direct",
                          "ray", disable=disable) as bar:
            d_src = direct_pass(tracer, sources, order, pattern, y_pattern, shadowed, bounce_rays, src_store, bar)
        rays_cast += n_rays(sources, r0)
        if samples_are_sources:
            d = d_src[:world.n_receiver_vertices]
        else:
            smp_store = HitStore(max(0.0, hit_budget - src_store.used))
            with progress_bar(n_rays(samples, r0), "direct", "ray", disable=disable) as bar:
                d = direct_pass(tracer, samples, order, pattern, y_pattern, shadowed, bounce_rays, smp_store, bar)
            rays_cast += n_rays(samples, r0)
    else:
        with progress_bar(n_rays(samples, rays) if shadowed else 0, "direct", "ray", disable=disable) as bar:
            d = direct_pass(tracer, samples, order, pattern, y_pattern, shadowed, 0, None, bar)
        rays_cast += n_rays(samples, rays) if shadowed else 0

    lap("direct")
    # --- channels: RGB only where colour can appear ---------------------------------------------------------
    src_rgb = need_bounces and not _is_grey(world.albedo, world.active)
    smp_rgb = not albedo_apart and not _is_grey(samples.albedo, samples.active)
    c = 3 if (src_rgb or smp_rgb or sss) else 1
    c_src = 3 if (src_rgb or sss) else 1
    rho = samples.albedo[:, :c].astype(np.float32)[:, :, None]  # (n, c, 1)
    own = np.ones_like(rho) if albedo_apart else rho

    parts = [np.broadcast_to(own * d.astype(np.float32)[:, None, :], (samples.n, c, n2)).copy()]
    if sss:
        sss.samples(d, parts[0], own, samples.positions, samples_are_sources)
    energy = [float(np.abs(parts[0][:, :, 0]).mean())]
    notes = list(extra_notes)
    # --- bounces ------------------------------------------------------------------------------------------
    if need_bounces:
        rho_src = world.albedo[:, :c_src].astype(np.float32)[:, :, None]
        prev = rho_src * d_src[:, None, :nb2].astype(np.float32)  # (V, c_src, nb2), exit radiance at sources
        if sss:
            sss.sources(d_src[:, :nb2], prev, rho_src, world.positions)
        k = 0
        while k < max_bounces:
            k += 1
            if samples_are_sources:
                with progress_bar(n_rays(sources, bounce_rays), f"bounce {k}", "ray", disable=disable) as bar:
                    g_src, cast = bounce_pass(tracer, sources, prev, pattern_hits, src_store, bar)
                rays_cast += cast
                g = g_src[:world.n_receiver_vertices]
            else:
                with progress_bar(n_rays(samples, bounce_rays), f"bounce {k}", "ray", disable=disable) as bar:
                    g, cast = bounce_pass(tracer, samples, prev, pattern_hits, smp_store, bar)
                rays_cast += cast
            lap("bounces")
            part = np.zeros((samples.n, c, n2), np.float32)
            part[:, :, :nb2] = own * g  # g has c_src channels, broadcast to c
            if sss:
                sss.samples(g, part[:, :, :nb2], own, samples.positions, samples_are_sources)
            parts.append(part)
            energy.append(float(np.abs(part[:, :, 0]).mean()))
            if tolerance is not None and energy[-1] <= tolerance * max(energy[0], 1e-30):
                break
            if k == max_bounces:
                break
            if not samples_are_sources:
                with progress_bar(n_rays(sources, bounce_rays), f"bounce {k} (sources)", "ray",
                                  disable=disable) as bar:
                    g_src, cast = bounce_pass(tracer, sources, prev, pattern_hits, src_store, bar)
                rays_cast += cast
            prev = rho_src * g_src
            if sss:
                sss.sources(g_src, prev, rho_src, world.positions)
            lap("bounces")
        if tolerance is not None and k == MAX_BOUNCES and energy[-1] > tolerance * energy[0]:
            notes.append(f"tolerance {tolerance} not reached after {MAX_BOUNCES} bounces")
    bounce_parts = np.stack(parts)
    transfer = bounce_parts.sum(axis=0)
    lap("pack")
    elapsed = time.perf_counter() - t_start
    if not np.all(np.isfinite(transfer)):
        raise PrtkitError("bake produced non-finite transfer (a scene with NaN geometry slipped through)")
    stored = (0 if src_store is None else src_store.stored_hits) + (0 if smp_store is None else smp_store.stored_hits)
    metadata = {
        "mode": mode, "direct": "shadowed" if shadowed else "unshadowed", "order": order, "rays": rays,
        "bounce_rays": bounce_rays if need_bounces else None,
        "bounce_order": bounce_order if need_bounces else None,
        "bounces": len(parts) - 1, "tolerance": tolerance, "bounce_energy": energy, "seed": seed,
        "albedo_apart": bool(albedo_apart), "channels": c, "time_s": round(elapsed, 3), "rays_cast": rays_cast,
        "rays_per_s": round(rays_cast / elapsed, 1) if elapsed > 0 else None,
        "sampling": "scrambled Sobol, concentric disk + Malley (cosine), per-sample twist",
        "rotation": "rotate_sh_batch (ZYZ)", "ray_offset": tracer.offset, "tmin": tracer.tmin, "tmax": tmax,
        "stored_hits": stored, "timings_s": timings, "threads": tracer.threads, "prtkit_version": __version__,
        "scene": scene.describe(),
        "repairs": {o.name: list(o.repairs) for o in scene.objects},
        "notes": notes,
        "objects": [o.name for o in world.receivers],
        "subsurface": sss.metadata() if sss else None,
    }
    return samples, transfer, bounce_parts, metadata, world


def _receiver_geometry(world: _World):
    n = world.n_receiver_vertices
    verts = world.positions[:n].astype(np.float32)
    faces = world.faces[:world.n_receiver_faces]
    uvs = None
    if world.receivers and all(o.uvs is not None for o in world.receivers):
        uvs = np.concatenate([o.uvs for o in world.receivers]).astype(np.float32)
    ids = np.concatenate([np.full(o.n_vertices, i, np.int16) for i, o in enumerate(world.receivers)]) \
        if world.receivers else None
    return verts, faces, uvs, ids


def bake(scene, order: int = 6, rays: int = 1024, mode: str = "interreflected", bounces: int = 2,
         tolerance: float | None = None, texels=None, seed: int = 0, albedo_apart: bool = False,
         bounce_rays: int | None = None, bounce_order: int | None = None, tmin: float | None = None,
         tmax: float | None = None, direct: str = "shadowed", progress: bool = True, threads: int | None = None,
         hit_budget: float | None = None, subsurface: SubsurfaceSettings | None = None) -> PRTData:
    """Bake diffuse transfer for every receiver vertex, or every texel of the receivers' UV layout.

    Parameters
    ----------
    scene : Scene or path
        A `Scene`, a scene/mesh file for `prtkit.scene.load_scene`, or "demo" (`demo_scene()`).
    order : int
        SH order (bands), 1..16; transfer has order**2 coefficients.
    rays : int
        Directions per sample for the direct pass (stratified, cosine-weighted).
    mode : {"unshadowed", "shadowed", "interreflected"}
    bounces : int
        Interreflection bounces after the direct light (mode "interreflected").
    tolerance : float, optional
        Instead of a fixed count: bounce until a bounce adds less than `tolerance` times the direct light's
        mean DC term (at most MAX_BOUNCES).
    texels : (W, H), optional
        Bake texels of the receivers' UV layout instead of vertices (inner texels plus a gutter).
    seed : int
        Seed of the direction pattern and per-sample twists; same seed, same result.
    albedo_apart : bool
        Keep the sample's own albedo out of `transfer` (exit radiance = albedo * (light . transfer)); bounce
        light still includes the albedo of the surfaces it came from.
    bounce_rays, bounce_order : int, optional
        Rays (a prefix of the same pattern, at most `rays`) and SH order of the bounce passes; default:
        rays // 4 and order.
    tmin, tmax : float, optional
        Hit distance range (world units): only blockers between tmin and tmax cast shadows and bounce light.
        Rays start at p + eps o, eps = 1e-4 of the scene's diagonal, o the normal (for a vertex: the mean normal
        of all vertices at that position, so a vertex on a seam or in a corner moves off every wall it touches).
    direct : {"shadowed", "unshadowed"}
        Direct light of an interreflected bake; "unshadowed" starts the bounces from unshadowed light (D3DX).
    progress : bool
        Show progress bars.
    threads : int, optional
        Worker threads (default: every core).
    hit_budget : float, optional
        Bytes of ray hits kept for the bounces (default: a quarter of the RAM); beyond it rays are cast again.
    subsurface : SubsurfaceSettings, optional
        Translucent receivers (docs/subsurface.md); objects with a scene-file `subsurface` key are translucent anyway.

    Returns
    -------
    PRTData
        transfer (n, c, order**2) float32, c = 3 where albedos differ per channel, else 1.

    Examples
    --------
    >>> from prtkit.scene import demo_scene
    >>> prt = bake(demo_scene(16), order=3, rays=64, progress=False)      # doctest: +SKIP
    >>> prt.transfer.shape                                                # doctest: +SKIP
    (40172, 3, 9)
    """
    order, rays, bounces, seed, bounce_rays, bounce_order = _check_args(
        order, rays, mode, bounces, tolerance, seed, bounce_rays, bounce_order, tmin, tmax, direct)
    scene = _as_scene(scene)
    if not scene.receivers:
        raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing to bake)")
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):  # BLAS stays single-threaded inside the ray-casting threads
        if texels is not None:
            try:
                w, h = (int(texels[0]), int(texels[1]))
            except (TypeError, ValueError, IndexError):
                raise PrtkitError(f"texels must be (W, H), got {texels!r}") from None
            if not (1 <= w <= MAX_TEXELS and 1 <= h <= MAX_TEXELS):
                raise PrtkitError(f"texels: W and H must be in 1..{MAX_TEXELS}, got {w}x{h}")
            world = _World(scene)
            samples, coords, n_inner, tnotes = _texel_samples(world, (w, h))
            samples, transfer, parts, meta, world = _run(
                scene, samples, "texels", order, rays, mode, bounces, tolerance, seed, albedo_apart, bounce_rays,
                bounce_order, tmin, tmax, direct, progress, threads, hit_budget, tnotes, subsurface)
            meta["n_inner_texels"] = n_inner
            meta["n_gutter_texels"] = int(len(coords) - n_inner)
            kind = "texels"
        else:
            samples, transfer, parts, meta, world = _run(
                scene, None, "vertices", order, rays, mode, bounces, tolerance, seed, albedo_apart, bounce_rays,
                bounce_order, tmin, tmax, direct, progress, threads, hit_budget, [], subsurface)
            kind = "vertices"
            coords, w, h = None, None, None
    verts, faces, uvs, ids = _receiver_geometry(world)
    return PRTData(
        transfer=transfer, order=order, sample_kind=kind, positions=samples.positions.astype(np.float32),
        normals=samples.normals.astype(np.float32), albedo=samples.albedo.astype(np.float32),
        albedo_applied=not albedo_apart, bounces=parts, mesh_vertices=verts, mesh_faces=faces, mesh_uvs=uvs,
        texel_resolution=None if coords is None else (w, h), texel_coords=coords, object_ids=ids,
        metadata=meta).validate("bake")


def bake_points(scene, points, normals, albedo=(1.0, 1.0, 1.0), order: int = 6, rays: int = 1024,
                mode: str = "interreflected", bounces: int = 2, tolerance: float | None = None, seed: int = 0,
                albedo_apart: bool = False, bounce_rays: int | None = None, bounce_order: int | None = None,
                tmin: float | None = None, tmax: float | None = None, direct: str = "shadowed",
                progress: bool = True, threads: int | None = None, hit_budget: float | None = None) -> PRTData:
    """Bake transfer at arbitrary points with given normals; the scene's objects shadow and bounce light.

    Parameters
    ----------
    points : (n, 3) float
    normals : (n, 3) float
        Need not be unit; zero or NaN is an error.
    albedo : (3,) or (n, 3) float in [0, 1]
    other parameters : as `bake`.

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
    order, rays, bounces, seed, bounce_rays, bounce_order = _check_args(
        order, rays, mode, bounces, tolerance, seed, bounce_rays, bounce_order, tmin, tmax, direct)
    scene = _as_scene(scene)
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
        samples, transfer, parts, meta, world = _run(
            scene, samples, "points", order, rays, mode, bounces, tolerance, seed, albedo_apart, bounce_rays,
            bounce_order, tmin, tmax, direct, progress, threads, hit_budget, [])
    verts, faces, uvs, ids = _receiver_geometry(world) if world.receivers else (None, None, None, None)
    return PRTData(
        transfer=transfer, order=order, sample_kind="points", positions=samples.positions.astype(np.float32),
        normals=samples.normals.astype(np.float32), albedo=samples.albedo.astype(np.float32),
        albedo_applied=not albedo_apart, bounces=parts, mesh_vertices=verts, mesh_faces=faces, mesh_uvs=uvs,
        object_ids=ids, metadata=meta).validate("bake_points")
