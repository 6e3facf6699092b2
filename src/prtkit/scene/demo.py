"""The built-in demo scene: the full Stanford bunny standing on a tessellated ground plane (docs/scenes.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .objects import Scene
from .scenefile import object_from_arrays
from .shapes import plane_mesh

__all__ = ["demo_scene", "load_bundled_bunny", "BUNNY_ALBEDO", "GROUND_ALBEDO"]

BUNNY_ALBEDO = (0.80, 0.78, 0.74)
GROUND_ALBEDO = (0.62, 0.42, 0.30)


def load_bundled_bunny() -> tuple[np.ndarray, np.ndarray]:
    """(vertices (35947, 3) float32, faces (69451, 3) int32) of bun_zipper.ply, as in the file (inward winding)."""
    with np.load(Path(__file__).resolve().parents[1] / "data" / "bunny_zipper.npz") as z:
        return z["vertices"], z["faces"]


def demo_scene(ground_divisions: int = 64) -> "Scene":
    """The bunny (receiver) on a ground plane (receiver, a warm clay colour).

    The bunny's triangles wind inward; `repair_mesh` sees the negative enclosed volume and flips them (its
    `repairs` say so). The plane is 4x the bunny's width on a side, tessellated `ground_divisions`^2 quads so
    vertex shading resolves the soft contact shadow; it sits at the bunny's lowest point.

    Examples
    --------
    >>> s = demo_scene()
    >>> [o.name for o in s.objects], s.objects[0].n_vertices
    (['bunny', 'ground'], 35947)
    """
    v, f = load_bundled_bunny()
    bunny = object_from_arrays("bunny", v.astype(np.float64), f, albedo=BUNNY_ALBEDO, source="builtin:bun_zipper")
    lo = bunny.vertices[bunny.active].min(axis=0)
    hi = bunny.vertices[bunny.active].max(axis=0)
    centre = 0.5 * (lo + hi)
    side = 4.0 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    pv, pf, puv = plane_mesh((side, side), ground_divisions)
    pv = pv + (centre[0], lo[1], centre[2])
    ground = object_from_arrays("ground", pv, pf, uvs=puv, albedo=GROUND_ALBEDO, orient="keep",
                                source=f"builtin:plane {ground_divisions}x{ground_divisions}")
    return Scene(objects=[bunny, ground], name="demo", source="builtin:demo")
