"""The talk's outdoor recipe: the sun split off the sky and lit three ways so that nothing is counted twice.

    L_out = PRT_all(sky minus sun)                     PRT of the sky with the sun's disk removed, all bounces
          + PRT_{k>=1}(sun as an SH directional light)  the sun's indirect light: the bake's bounce parts >= 1
          + (rho / pi) E_sun max(n . s, 0) V(x, s)      the sun's direct light, with a ray-traced shadow V

The first term is the bake under a light without the sun; the second uses only the bounce parts of the
transfer (T - T_0), so the sun's first arrival, which the order-N SH of a delta light blurs and rings, is left
to the third term, the sharp ray-traced shadow: per primary ray in the CPU renderer's pictures
(`sun_direct_image`), per sample for exit radiance at the samples (`sun_direct`); the viewer uses a shadow map. Together they
are the sun's full transport once (direct + every bounce) plus the sky's (docs/sky.md).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..io.prtfile import PRTData
from ..lighting.analytic import directional_light
from ..scene.raycast import RayCaster
from .source import radiance_of

__all__ = ["sun_visibility", "sun_direct", "sun_indirect", "split_radiance", "split_light", "sun_direct_image"]


def sun_visibility(prt, direction, eps: float | None = None) -> np.ndarray:
    """(n,) float32: 1 where a sample sees the sun along `direction` past the bake's own mesh, else 0.

    Rays leave each sample offset by eps (default 1e-4 of the mesh's bounding-box diagonal) along its normal.
    """
    if prt.mesh_vertices is None or prt.mesh_faces is None:
        raise PrtkitError("the sun's ray-traced shadow needs the bake's mesh (a vertex or texel bake)")
    s = np.asarray(direction, dtype=np.float64)
    s = s / np.linalg.norm(s)
    v = np.asarray(prt.mesh_vertices, dtype=np.float64)
    if eps is None:
        eps = 1e-4 * float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    p = np.asarray(prt.positions, dtype=np.float64) + eps * np.asarray(prt.normals, dtype=np.float64)
    rc = RayCaster(prt.mesh_vertices, prt.mesh_faces)
    blocked = rc.occluded(p, np.broadcast_to(s, p.shape), tmin=eps)
    return (~blocked).astype(np.float32)


def sun_direct(prt, direction, irradiance) -> np.ndarray:
    """(n, 3) float32 direct exit radiance of diffuse samples under the sun: (rho / pi) E max(n . s, 0) V."""
    s = np.asarray(direction, dtype=np.float64)
    s = s / np.linalg.norm(s)
    E = np.asarray(irradiance, dtype=np.float64).reshape(3)
    cos = np.maximum(np.asarray(prt.normals, dtype=np.float64) @ s, 0.0)
    V = sun_visibility(prt, s)
    return (np.asarray(prt.albedo, dtype=np.float64) / np.pi * E * (cos * V)[:, None]).astype(np.float32)


def sun_indirect(prt, direction, irradiance) -> np.ndarray:
    """(n, 3) float32 exit radiance of the sun's light after one or more bounces (transfer minus bounce 0)."""
    if not isinstance(prt, PRTData) or prt.bounces is None or prt.bounces.shape[0] < 1:
        raise PrtkitError("the sun split needs a .prt bake that keeps its bounce parts (bake --mode "
                          "interreflected); a .prtc holds only the total")
    L = directional_light(direction, np.asarray(irradiance, dtype=np.float64) / np.pi, prt.order)
    return radiance_of(prt, L) - radiance_of(prt, L, bounce=0)


def split_radiance(prt, sky_coeffs, sun_direction, sun_irradiance) -> np.ndarray:
    """(n, 3) float32 exit radiance of the three terms of the module docstring.

    Parameters
    ----------
    prt : PRTData with bounce parts
    sky_coeffs : (m, 3) SH radiance of the sky without the sun
    sun_direction : (3,) towards the sun
    sun_irradiance : (3,) RGB irradiance of the sun on a surface facing it
    """
    return (radiance_of(prt, sky_coeffs) + sun_indirect(prt, sun_direction, sun_irradiance)
            + sun_direct(prt, sun_direction, sun_irradiance))


def split_light(spec: str, order: int, when=None, window: str | None = None, transfer=None):
    """(sky_coeffs (order**2, 3), sun_direction (3,), sun_irradiance (3,), environment) of a light spec that
    is one probe (its sun's disk found and cut out, prtkit.lighting.sundisk) or one daylight term (the
    Preetham sky has no disk; the sun is the attenuated direct beam).

    A probe's cut sky is projected as every relit probe is, windowed by `window` (default: the relighting
    default, prtkit.lighting.relighting.RELIGHT_WINDOW, "auto"; "none" for the plain projection), against the
    exit radiance of `transfer` rows when given (prtkit.render.window_transfer)."""
    from pathlib import Path

    from ..lighting import bundled_probe
    from ..lighting.probe import load_probe
    from ..lighting.relighting import RELIGHT_WINDOW, relighting_coeffs
    from ..lighting.sundisk import remove_sun
    from .background import probe_environment
    from .lights import BUNDLED, daylight, parse_daylight

    s = spec.strip()
    if "+" in s:
        raise PrtkitError(f"--sun-split {spec!r}: give one probe or one daylight:... term, not a sum")
    if s.lower().startswith("daylight"):
        params = parse_daylight(s[9:])
        params["sun"] = "0"
        coeffs, env, sky = daylight(params, order, when)
        from ..lighting.sun import sun_irradiance

        E = sun_irradiance(sky.sun_elevation, sky.turbidity)
        # the ground below the horizon is lit by the sun too (as in the unsplit daylight term)
        from ..lighting.sky import PreethamSky, sky_sh

        sky = PreethamSky(sky.sun_elevation, sky.sun_azimuth, sky.turbidity, sky.ground_albedo, sun_irradiance=E)
        return sky_sh(sky, order), sky.sun, E, (lambda d: np.asarray(sky.radiance(d), dtype=np.float32))
    path = Path(str(bundled_probe(s.lower())) if s.lower() in BUNDLED else s)
    if not path.exists():
        raise PrtkitError(f"--sun-split: no such probe {spec!r}")
    cut, sun = remove_sun(load_probe(path))
    coeffs = relighting_coeffs(cut, order, window=RELIGHT_WINDOW if window is None else window, transfer=transfer)
    return coeffs, sun.direction, sun.irradiance, probe_environment(cut)


def sun_direct_image(prt, camera, direction, irradiance, spp: int = 4, seed: int = 0) -> np.ndarray:
    """(H, W, 3) float32 direct sunlight per pixel with a ray-traced shadow per primary ray (vertex bakes).

    The same jittered primary rays as `View(prt, camera, spp, seed)` (same sub-pixel offsets), each hit shaded
    (rho / pi) E max(n . s, 0) V with rho and the smooth normal n interpolated from the hit triangle's vertices
    and V a shadow ray from the hit (offset along the geometric normal), then box-filtered: the shadow's edge
    is as sharp as the pixels, not the bake's sample spacing.
    """
    from .renderer import _stratified

    if prt.sample_kind != "vertices":
        raise PrtkitError("per-pixel sun shadows need a vertex bake (texel bakes: use the per-sample sun_direct)")
    s = np.asarray(direction, dtype=np.float64)
    s = s / np.linalg.norm(s)
    E = np.asarray(irradiance, dtype=np.float64).reshape(3)
    V = np.asarray(prt.mesh_vertices, dtype=np.float64)
    F = np.asarray(prt.mesh_faces, dtype=np.int64)
    eps = 1e-4 * float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
    rc = RayCaster(prt.mesh_vertices, prt.mesh_faces)
    rng = np.random.default_rng(seed)
    n_pix = camera.width * camera.height
    out = np.zeros((n_pix, 3))
    normals = np.asarray(prt.normals, dtype=np.float64)
    albedo = np.asarray(prt.albedo, dtype=np.float64)
    for j in range(int(spp)):
        o, d = camera.rays(None if spp == 1 else _stratified(j, spp, n_pix, rng))
        h = rc.intersect(o, d)
        hit = np.flatnonzero(h.tri >= 0)
        f = F[h.tri[hit]]
        u, v = h.u[hit].astype(np.float64), h.v[hit].astype(np.float64)
        w = np.stack([1.0 - u - v, u, v], axis=1)
        n = np.einsum("kj,kjc->kc", w, normals[f])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        rho = np.einsum("kj,kjc->kc", w, albedo[f])
        p = np.asarray(o[hit], np.float64) + np.asarray(d[hit], np.float64) * h.t[hit, None].astype(np.float64)
        ng = np.cross(V[f[:, 1]] - V[f[:, 0]], V[f[:, 2]] - V[f[:, 0]])
        ng /= np.maximum(np.linalg.norm(ng, axis=1, keepdims=True), 1e-30)
        ng *= np.where(np.einsum("kc,kc->k", ng, d[hit]) > 0, -1.0, 1.0)[:, None]   # the side the ray came from
        cos = np.maximum(n @ s, 0.0) * (ng @ s > 0)
        lit = cos > 0
        vis = np.zeros(len(hit))
        vis[lit] = ~rc.occluded(p[lit] + eps * ng[lit], np.broadcast_to(s, (int(lit.sum()), 3)), tmin=eps)
        out[hit] += rho / np.pi * E * (cos * vis)[:, None] / spp
    return out.reshape(camera.height, camera.width, 3).astype(np.float32)


def split_image(prt, view, sky_coeffs, sun_direction, sun_irradiance, environment=None, intensity: float = 1.0):
    """(H, W, 3) float32 picture of the split: the PRT terms through `view`, plus the direct sun per pixel
    (`sun_direct_image`, vertex bakes; texel bakes take it per sample)."""
    k = np.float32(intensity)
    if prt.sample_kind != "vertices":
        return view.shade(split_radiance(prt, sky_coeffs, sun_direction, sun_irradiance) * k, environment)
    prt_part = radiance_of(prt, sky_coeffs) + sun_indirect(prt, sun_direction, sun_irradiance)
    env = environment if environment is None or intensity == 1.0 else (lambda d: environment(d) * k)
    direct = sun_direct_image(prt, view.camera, sun_direction, sun_irradiance, spp=view.spp) * k
    return view.shade(prt_part * k, env) + direct
