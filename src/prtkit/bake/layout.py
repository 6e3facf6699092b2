"""The texel layout of a texel bake: which UV set the texels live in, and its resolution.

`--texels W H` bakes an existing layout: every receiver's light-map UVs (glTF TEXCOORD_1) where they all have
one, else their texture UVs. `--texel-density D` makes light-map UVs with xatlas first where a receiver has none
(prtkit.scene.lightmap_uv) and takes the layout's size from the density.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..scene.lightmap_uv import lightmap_uvs
from ..scene.objects import Scene
from .settings import BakeSettings

__all__ = ["texel_layout", "layout_uvs"]


def layout_uvs(receivers: list) -> np.ndarray | None:
    """(V, 2) float64 UVs of the texel layout over all receivers' vertices (concatenated), or None if some
    receiver has no UVs. Light-map UVs win where every receiver has them (mixing two UV sets would overlap)."""
    if receivers and all(o.lightmap_uvs is not None for o in receivers):
        return np.concatenate([o.lightmap_uvs for o in receivers])
    if receivers and all(o.uvs is not None for o in receivers):
        return np.concatenate([o.uvs for o in receivers])
    return None


def texel_layout(scene: Scene, settings: BakeSettings) -> tuple[Scene, tuple | None, dict | None]:
    """(scene, (W, H) or None, layout metadata or None) of a bake: the scene with light-map UVs made where the
    settings ask for a texel density, and the resolution of the layout (None for a vertex bake).

    Examples
    --------
    >>> from prtkit.scene import demo_scene
    >>> texel_layout(demo_scene(4), BakeSettings())[1:]
    (None, None)
    """
    s = settings
    if s.texel_density is None:
        if s.texels is not None and layout_uvs(scene.receivers) is None:
            missing = [o.name for o in scene.receivers if o.uvs is None and o.lightmap_uvs is None]
            raise PrtkitError(f"object {missing[0]!r} has no UVs: a texel bake (--texels) needs a UV layout on "
                              f"every receiver (or use --texel-density to make light-map UVs)")
        return scene, s.texels, None
    scene, layout = lightmap_uvs(scene, s.texel_density, s.atlas_padding, s.atlas)
    return scene, layout.resolution, layout.metadata()
