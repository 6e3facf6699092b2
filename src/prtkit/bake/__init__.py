"""The transport simulator: diffuse PRT transfer vectors (Sloan, "Diffuse PRT"; docs/baking.md).

    bake(scene, ...)                       per-vertex or per-texel transfer of a scene's receivers
    bake_points(scene, points, normals)    transfer at given points
"""

from .api import MODES, bake, bake_points

__all__ = ["MODES", "bake", "bake_points"]
