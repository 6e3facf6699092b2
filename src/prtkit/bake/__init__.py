"""The transport simulator: diffuse PRT transfer vectors (Sloan, "Diffuse PRT"; docs/baking.md).

    bake(scene, ...)                       per-vertex or per-texel transfer of a scene's receivers
    bake_points(scene, points, normals)    transfer at given points
    BakeSettings                           what a bake computes (one validated object)
"""

from .api import bake, bake_points
from .settings import MODES, BakeSettings

__all__ = ["MODES", "BakeSettings", "bake", "bake_points"]
