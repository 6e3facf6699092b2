"""Mitsuba 3 (scalar_rgb) as an independent path tracer for prtkit's bakes.

Mitsuba's `envmap` emitter maps a direction d to u = atan2(d.x, -d.z) / 2 pi, v = acos(d.y) / pi (+Y up),
with texel columns at u = (i + 0.5) / W and rows at v = j / (H - 1) (measured; see docs/baking.md). `envmap_bitmap`
fills such a bitmap from SH lighting, so the emitter *is* the band-limited light (up to bilinear
interpolation between texels). Exit radiance of a Lambertian point of albedo rho is rho / pi times the
cosine-weighted integral of incident radiance, i.e. rho * E[L_in] over cosine-distributed directions;
a `path` integrator's `sample` gives L_in along each ray with max_depth = bounces + 1.
"""

from __future__ import annotations

import types

import numpy as np
import pytest

from prtkit.sh import eval_sh


def mitsuba_envmap_directions(width: int, height: int) -> np.ndarray:
    """(H, W, 3) directions of Mitsuba envmap texels: u = (i + 0.5) / W, v = j / (H - 1)."""
    u = (np.arange(width) + 0.5) / width
    v = np.arange(height) / (height - 1)
    phi, theta = 2 * np.pi * u[None, :], np.pi * v[:, None]
    # Inverse of u = atan2(d.x, -d.z) / 2 pi, v = acos(d.y) / pi.
    return np.stack(np.broadcast_arrays(np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)),
                    axis=-1)


def envmap_bitmap(coeffs, width=512, height=257) -> np.ndarray:
    """(H, W, 3) float32 radiance of SH lighting at Mitsuba's texel directions; must be non-negative."""
    c = np.asarray(coeffs, dtype=np.float64)
    order = int(round(np.sqrt(c.shape[0])))
    img = (eval_sh(mitsuba_envmap_directions(width, height).reshape(-1, 3), order) @ c).reshape(height, width, 3)
    assert img.min() >= 0, "a Mitsuba environment needs non-negative radiance"
    return img.astype(np.float32)


def diffuse(albedo) -> dict:
    """A Mitsuba diffuse BSDF of RGB reflectance `albedo` (one-sided, as prtkit's surfaces)."""
    return {"type": "diffuse", "reflectance": {"type": "rgb", "value": [float(a) for a in albedo]}}


def load_scene(meshes, coeffs, max_depth, tmp_path, rr_depth=None):
    """A Mitsuba scene of flat-shaded diffuse meshes [(vertices, faces, albedo rgb)] under an SH envmap."""
    import mitsuba as mi
    import trimesh

    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": int(max_depth), "rr_depth": int(rr_depth or max_depth + 1)},
         "env": {"type": "envmap", "bitmap": mi.Bitmap(envmap_bitmap(coeffs))}}
    for k, (v, f, albedo) in enumerate(meshes):
        path = tmp_path / f"mesh{k}.ply"
        trimesh.Trimesh(np.asarray(v, np.float64), np.asarray(f), process=False).export(path)
        d[f"mesh{k}"] = {"type": "ply", "filename": str(path), "face_normals": True,
                         "bsdf": diffuse(albedo)}
    return mi.load_dict(d)


def load_mesh_scene(meshes, coeffs):
    """A Mitsuba scene of smooth-shaded diffuse PLY meshes [(path, albedo rgb)] under an SH envmap.

    The integrator is chosen per call of `exit_radiance` (max_depth), so one scene serves every bounce count.
    """
    import mitsuba as mi
    d = {"type": "scene", "env": {"type": "envmap", "bitmap": mi.Bitmap(envmap_bitmap(coeffs))}}
    for k, (path, albedo) in enumerate(meshes):
        d[f"mesh{k}"] = {"type": "ply", "filename": str(path), "face_normals": False,
                         "bsdf": diffuse(albedo)}
    return mi.load_dict(d)


def stratified_cosine(n_side: int, rng) -> np.ndarray:
    """(n_side**2, 3) cosine-distributed directions about +z, one jittered sample per cell (Malley's method)."""
    i, j = np.meshgrid(np.arange(n_side), np.arange(n_side), indexing="ij")
    u1 = (i.ravel() + rng.random(i.size)) / n_side
    u2 = (j.ravel() + rng.random(i.size)) / n_side
    r, phi = np.sqrt(u1), 2 * np.pi * u2
    return np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - u1))], axis=1)


def frame(n):
    """Orthonormal (t, b, n) rows for a unit normal n."""
    n = np.asarray(n, dtype=np.float64)
    a = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    t = np.cross(a, n)
    t /= np.linalg.norm(t)
    return np.stack([t, np.cross(n, t), n])


def exit_radiance(scene, points, normals, albedo, n_side=32, seed=0, eps=1e-4, max_depth=None):
    """(n, 3) Mitsuba exit radiance rho * mean(L_in) over n_side**2 stratified cosine rays per point.

    `max_depth` picks a path integrator (Russian roulette off); None uses the scene's own.
    """
    import mitsuba as mi
    integrator = (scene.integrator() if max_depth is None else
                  mi.load_dict({"type": "path", "max_depth": int(max_depth), "rr_depth": int(max_depth) + 1}))
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(seed)
    rng = np.random.default_rng(seed)
    out = np.zeros((len(points), 3))
    scale = float(np.abs(points).max()) if len(points) else 1.0
    for p, (x, n) in enumerate(zip(np.asarray(points, np.float64), np.asarray(normals, np.float64))):
        dirs = stratified_cosine(n_side, rng) @ frame(n)
        o = mi.Point3f(*(x + eps * scale * n))
        acc = np.zeros(3)
        for d in dirs:
            L, _, _ = integrator.sample(scene, sampler, mi.Ray3f(o, mi.Vector3f(*d)))
            acc += (L[0], L[1], L[2])
        out[p] = np.asarray(albedo[p] if np.ndim(albedo) == 2 else albedo) * acc / len(dirs)
    return out


def sun_split_reference(prt, cut_probe, sun, samples, n_side=32, max_depth=2, tmp_path=None):
    """(k, 3) Mitsuba exit radiance at bake samples under a sun-cut probe plus its sun (docs/sky.md).

    The scene is the bake's mesh (flat-shaded, albedo per face from its first vertex) under an `envmap` of the
    cut probe (resampled to Mitsuba's texel directions) and a `directional` emitter of the measured sun; a
    path tracer (max_depth = bounces + 1) gives the sky's light and the sun's bounces (next-event estimation),
    and the sun's direct light is (rho / pi) E max(n . s, 0) V with V from Mitsuba's own ray test.
    """
    import tempfile
    from pathlib import Path

    import mitsuba as mi
    import trimesh

    from prtkit.lighting.envmap import sample_equirect

    v, f = np.asarray(prt.mesh_vertices, np.float64), np.asarray(prt.mesh_faces)
    face_albedo = np.asarray(prt.albedo)[f[:, 0]]
    H, W = 513, 1024
    env = sample_equirect(cut_probe.pixels, mitsuba_envmap_directions(W, H).reshape(-1, 3)).reshape(H, W, 3)
    scene = {"type": "scene", "env": {"type": "envmap", "bitmap": mi.Bitmap(np.asarray(env, np.float32))},
             "sun": {"type": "directional", "direction": [float(x) for x in -sun.direction],
                     "irradiance": {"type": "rgb", "value": [float(x) for x in sun.irradiance]}}}
    with tempfile.TemporaryDirectory(dir=tmp_path) as tmp:
        for k, alb in enumerate(np.unique(face_albedo, axis=0)):
            path = Path(tmp) / f"m{k}.ply"
            trimesh.Trimesh(v, f[np.all(face_albedo == alb, axis=1)], process=False).export(path)
            scene[f"m{k}"] = {"type": "ply", "filename": str(path), "face_normals": True, "bsdf": diffuse(alb)}
        sc = mi.load_dict(scene)
    P = np.asarray(prt.positions, np.float64)[samples]
    N = np.asarray(prt.normals, np.float64)[samples]
    A = np.asarray(prt.albedo, np.float64)[samples]
    ref = exit_radiance(sc, P, N, A, n_side=n_side, max_depth=max_depth)
    scale = float(np.abs(v).max())
    vis = np.array([0.0 if sc.ray_test(mi.Ray3f(mi.Point3f(*(p + 1e-4 * scale * n)), mi.Vector3f(*sun.direction)))
                    else 1.0 for p, n in zip(P, N)])
    return ref + A / np.pi * sun.irradiance * (np.maximum(N @ sun.direction, 0) * vis)[:, None]


def positive_sky(d):
    """(n, 3) radiance of a lopsided positive order-3 light: bright towards (0.3, 0.9, 0.3), a blue band, a warm
    side. Order 3 exactly, so an order-3 bake sees the same light as Mitsuba's envmap of it."""
    l = np.array([0.3, 0.9, 0.3]) / np.linalg.norm([0.3, 0.9, 0.3])
    dl = d @ l
    return np.stack([1.2 + 1.0 * dl + 0.3 * d[:, 0] * d[:, 0],
                     1.0 + 0.9 * dl + 0.2 * d[:, 0] * d[:, 2],
                     0.9 + 0.7 * dl + 0.5 * d[:, 2] * d[:, 2]], axis=1)


@pytest.fixture(scope="session")
def sky():
    """`positive_sky`, the light the bake and glossy reference tests share."""
    return positive_sky


def rel_rms(a, b) -> float:
    """||a - b|| / ||b|| over all points and channels."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return float(np.sqrt(np.sum((a - b) ** 2) / np.sum(b ** 2)))


@pytest.fixture(scope="session")
def mitsuba_ref(mitsuba):
    """The helpers above, with Mitsuba imported and its scalar_rgb variant set (the `mitsuba` fixture of
    tests/conftest.py: without Mitsuba these tests skip with the reason locally and fail under CI=true)."""
    return types.SimpleNamespace(mi=mitsuba, envmap_bitmap=envmap_bitmap,
                                 mitsuba_envmap_directions=mitsuba_envmap_directions, load_scene=load_scene,
                                 load_mesh_scene=load_mesh_scene, exit_radiance=exit_radiance, rel_rms=rel_rms,
                                 stratified_cosine=stratified_cosine, frame=frame,
                                 sun_split_reference=sun_split_reference)
