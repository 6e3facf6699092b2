"""How a moving object affects the scene: a precomputed object occlusion field (Zhou, Hu, Lin, Guo, Shum 2005,
"Precomputed Shadow Fields for Dynamic Scenes", the OOF of section 3).

Around the object, in its own frame, the SH projection of its visibility is sampled on concentric shells
(radii geometric from just outside its bounding sphere to `reach` times its radius) and an octahedral map of
directions on each shell:

    O_lm(x) = Int V(x, w) Y_lm(w) dw,   V = 0 where the ray x + t w hits the object, else 1       (Zhou eq. 2)

Beyond the outermost shell the object is taken to cast nothing (O = 1). A receiver at world point p with its
own PRT transfer t_p (the scene's bake without the object) is shadowed by the placed object (centre c,
rotation R, scale s) as

    x = R^T (p - c) / s,     O_world = rotate_sh(O(x), R),     B_p = t_p . (L * O_world)           (Zhou eq. 5)

with * the SH triple product projected back to the transfer's order (prtkit.sh.product). The object's own
bounce light onto the scene is left out (a shadow field, as in Zhou et al.); the comparison against re-bakes
with the object in place is tests/volume/test_shadowfield.py and docs/prv.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._util import n_threads
from ..bake.matrix import sphere_pattern
from ..errors import PrtkitError
from ..scene.raycast import RayCaster, parallel_chunks
from ..sh import eval_sh, rotate_sh
from ..sh.product import sh_product
from .octahedral import octahedral_directions, octahedral_encode

__all__ = ["ShadowField", "shadow_field", "shadowed_exit_radiance"]


@dataclass
class ShadowField:
    """An object occlusion field (module docstring).

    Attributes
    ----------
    order : int
    centre : (3,) float64, the object's bounding-sphere centre in its frame
    radii : (K,) float64, shell radii (geometric), in the object's frame
    coeffs : (K, r, r, order**2) float32, visibility SH on each shell's octahedral map (row v, column u)
    """

    order: int
    centre: np.ndarray
    radii: np.ndarray
    coeffs: np.ndarray

    @property
    def nbytes(self) -> int:
        return int(self.coeffs.nbytes)

    def lookup(self, points) -> np.ndarray:
        """(q, order**2) float64 visibility SH at `points` (q, 3) in the object's frame: bilinear over the
        octahedral map, linear in log radius between shells, 1 (unoccluded) beyond the last shell, the first
        shell's value inside it."""
        p = np.asarray(points, np.float64).reshape(-1, 3) - self.centre
        n2 = self.order ** 2
        out = np.zeros((len(p), n2))
        out[:, 0] = np.sqrt(4 * np.pi)
        r = np.linalg.norm(p, axis=1)
        inside = r < self.radii[-1]
        if not inside.any():
            return out
        q = p[inside] / np.maximum(r[inside, None], 1e-300)
        uv = np.array([octahedral_encode(*d) for d in q])
        res = self.coeffs.shape[1]
        f = (uv + 1.0) * 0.5 * res - 0.5                       # texel coordinates (centres at integers)
        f = np.clip(f, 0.0, res - 1.0)
        i0 = np.minimum(f.astype(np.int64), res - 2) if res > 1 else np.zeros_like(f, np.int64)
        t = f - i0
        lr = np.log(np.clip(r[inside], self.radii[0], self.radii[-1]))
        lrad = np.log(self.radii)
        k0 = np.clip(np.searchsorted(lrad, lr) - 1, 0, len(lrad) - 2)
        s = np.clip((lr - lrad[k0]) / (lrad[k0 + 1] - lrad[k0]), 0.0, 1.0)
        acc = np.zeros((len(q), n2))
        for dk, wk in ((0, 1 - s), (1, s)):
            for dv, wv in ((0, 1 - t[:, 1]), (1, t[:, 1])):
                for du, wu in ((0, 1 - t[:, 0]), (1, t[:, 0])):
                    acc += (wk * wv * wu)[:, None] * self.coeffs[k0 + dk, i0[:, 1] + dv, i0[:, 0] + du]
        out[inside] = acc
        return out


def shadow_field(vertices, faces, order: int = 4, shells: int = 8, resolution: int = 16, reach: float = 6.0,
                 rays: int = 512, seed: int = 0) -> ShadowField:
    """The object occlusion field of a mesh in its own frame (module docstring).

    Parameters
    ----------
    vertices : (V, 3) float, faces : (F, 3) int, the object in its own frame
    order : int, SH order of the visibility
    shells : int, resolution : int
        Concentric shells, and the side of each shell's octahedral map.
    reach : float
        Outermost shell radius in bounding radii (the innermost is 1.05).
    rays : int, directions per sample point

    Returns
    -------
    ShadowField

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v, f, _ = sphere_mesh(1.0, 3)
    >>> sf = shadow_field(v, f, order=2, shells=4, resolution=4, rays=4096)
    >>> o = sf.lookup([[0, 2.0, 0]])[0]                # a unit sphere seen from 2 away: cap of half-angle 30 deg
    >>> round(float(o[0] / np.sqrt(4 * np.pi)), 2)     # unoccluded fraction 1 - (1 - cos 30) / 2
    0.93
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces)
    if shells < 2 or resolution < 2:
        raise PrtkitError(f"a shadow field needs at least 2 shells and a 2 x 2 map, got {shells}, {resolution}")
    lo, hi = v.min(axis=0), v.max(axis=0)
    centre = 0.5 * (lo + hi)
    radius = float(np.linalg.norm(v - centre, axis=1).max())
    if not radius > 0:
        raise PrtkitError("a shadow field needs an object with extent")
    radii = radius * np.geomspace(1.05, reach, shells)
    dirs_map = octahedral_directions(resolution).reshape(-1, 3)
    pts = (centre + radii[:, None, None] * dirs_map[None]).reshape(-1, 3)
    w = sphere_pattern(rays, seed)
    Y = eval_sh(w, order)                                     # (R, n2)
    caster = RayCaster(v, f)
    out = np.empty((len(pts), order * order))

    def work(a, b):
        o = np.repeat(pts[a:b], len(w), axis=0)
        d = np.tile(w, (b - a, 1))
        vis = ~caster.occluded(o, d, tmin=1e-6 * radius)
        out[a:b] = (vis.reshape(b - a, len(w)).astype(np.float64) @ Y) * (4 * np.pi / len(w))

    parallel_chunks(work, len(pts), max(1, (1 << 16) // len(w)), n_threads())
    return ShadowField(order, centre, radii, out.reshape(shells, resolution, resolution, -1).astype(np.float32))


def shadowed_exit_radiance(transfer, positions, light, field: ShadowField, centre, rotation=None,
                           scale: float = 1.0, base=None) -> np.ndarray:
    """(V, 3) float64 exit radiance of receivers shadowed by the placed object (Zhou eq. 5).

    Parameters
    ----------
    transfer : (V, c, n**2) float, the receivers' transfer without the object (albedo applied), c in {1, 3}
    positions : (V, 3) float, world positions
    light : (n**2, 3) float, the distant light
    field : ShadowField of the same order n
    centre : (3,) world position of the object's frame origin; rotation : (3, 3) object -> world; scale : float
    base : (V, 3) float, optional, the unshadowed exit radiance (kept where the object is out of reach)
    """
    T = np.asarray(transfer, np.float64)
    n2 = T.shape[-1]
    if field.order ** 2 != n2 or np.asarray(light).shape[0] != n2:
        raise PrtkitError(f"the shadow field (order {field.order}), light and transfer ({n2} coefficients) "
                          "must have the same order")
    l = np.asarray(light, np.float64)
    R = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    x = (np.asarray(positions, np.float64) - np.asarray(centre, np.float64)) @ R / float(scale)
    out = np.einsum("vci,ic->vc", np.broadcast_to(T, (len(T), 3, n2)), l) if base is None else np.array(base)
    near = np.flatnonzero(np.linalg.norm(x - field.centre, axis=1) < field.radii[-1])
    if len(near):
        O = rotate_sh(field.lookup(x[near]).T, R)            # (n2, q), world frame: O_w(d) = O(R^T d)
        Tn = np.broadcast_to(T[near], (len(near), 3, n2))
        for ch in range(3):
            lo = sh_product(O, l[:, ch:ch + 1], field.order)  # (n2, q): the light times the visibility
            out[near, ch] = np.einsum("qi,iq->q", Tn[:, ch], lo)
    return out
