"""Light-map UVs: a non-overlapping UV layout (TEXCOORD_1) for texel bakes, made with xatlas (docs/baking.md,
"Light-map UVs").

A texel bake needs every receiver point to own its texels. Authored texture UVs (TEXCOORD_0) repeat, mirror and
overlap, so light maps use a second UV set. Where a mesh has none, xatlas (Jonathan Young's chart
segmentation and packing library, the one Godot and Blender use) cuts it into charts, flattens them (LSCM) and
packs them at a given *texel density* (texels per scene unit; glTF units are metres) with `padding` texels
between charts. Cutting charts splits vertices along the seams, so an object gets new vertex arrays (positions,
normals, albedo and texture UVs copied through xatlas' vertex map).

Two layouts:

* ``atlas="scene"``: one atlas for all receivers (one texture). If every receiver already has TEXCOORD_1 the
  authored layout is kept; otherwise all receivers are packed anew.
* ``atlas="object"``: one atlas per receiver (its TEXCOORD_1 if it has one), each a rectangle of the combined
  layout, placed by a shelf packer; `LightmapLayout.rects` says where (engines that keep one light map per
  object read their own rectangle, with TEXCOORD_1 = rect offset + rect scale * local UV).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import PrtkitError
from ..io.meshes import uv_area
from .objects import Scene, SceneObject

__all__ = ["ATLAS_KINDS", "LightmapLayout", "lightmap_uvs", "uv_area", "surface_area"]

ATLAS_KINDS = ("scene", "object")
#: Largest layout edge a texel bake accepts (bake/settings.py MAX_TEXELS; WebGL's texture limit).
MAX_EDGE = 8192


@dataclass(frozen=True)
class LightmapLayout:
    """Where the receivers lie in the light map.

    Attributes
    ----------
    resolution : (W, H) ints
    rects : dict name -> [x, y, w, h] texels of each object's rectangle (atlas "object"), else {}
    charts : int
        Charts xatlas made (0 where the authored TEXCOORD_1 was kept).
    notes : list of str
    """

    resolution: tuple
    rects: dict
    charts: int
    notes: list

    def metadata(self) -> dict:
        return {"resolution": list(self.resolution), "rects": self.rects, "charts": self.charts,
                "notes": list(self.notes)}


def surface_area(o: SceneObject) -> float:
    """World-space area of an object's faces."""
    v = o.vertices
    f = o.faces
    return float(0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum())


def _split(o: SceneObject, vmap: np.ndarray, faces: np.ndarray, uv: np.ndarray, note: str) -> SceneObject:
    """The object with its vertices re-indexed through xatlas' vertex map (vertices duplicated on seams)."""
    return replace(o, vertices=o.vertices[vmap], faces=faces.astype(np.int32), normals=o.normals[vmap],
                   albedo=o.albedo[vmap], uvs=None if o.uvs is None else o.uvs[vmap], active=o.active[vmap],
                   lightmap_uvs=uv.astype(np.float64), repairs=list(o.repairs) + [note])


def _options(density: float, padding: int):
    import xatlas

    pack = xatlas.PackOptions()
    pack.texels_per_unit = float(density)
    pack.padding = int(padding)
    pack.bilinear = True  # room for the texels a bilinear lookup at a chart's edge reads (our gutter)
    pack.rotate_charts = True
    return xatlas.ChartOptions(), pack


def _xatlas(objs: list, density: float, padding: int):
    """One xatlas atlas over `objs`: (new objects, (W, H), chart count). UVs come back in [0, 1] of the atlas."""
    import xatlas

    atlas = xatlas.Atlas()
    for o in objs:
        atlas.add_mesh(o.vertices.astype(np.float32), o.faces.astype(np.uint32), o.normals.astype(np.float32))
    chart_opts, pack = _options(density, padding)
    atlas.generate(chart_options=chart_opts, pack_options=pack)
    if atlas.atlas_count != 1:
        raise PrtkitError(f"light-map UVs: xatlas made {atlas.atlas_count} atlases (expected one)")
    w, h = int(atlas.width), int(atlas.height)
    out = []
    for i, o in enumerate(objs):
        vmap, faces, uv = atlas[i]
        # xatlas' v runs down the atlas image; ours (trimesh, OpenGL) up: flip so row 0 is the top (v = 1)
        uv = np.asarray(uv, np.float64).copy()
        uv[:, 1] = 1.0 - uv[:, 1]
        out.append(_split(o, np.asarray(vmap, np.int64), np.asarray(faces), uv,
                          f"light-map UVs by xatlas ({o.n_vertices} -> {len(vmap)} vertices, split at chart "
                          f"seams)"))
    return out, (w, h), int(atlas.chart_count)


def _authored_size(objs: list, density: float, padding: int) -> tuple[int, int]:
    """Square layout size that gives authored TEXCOORD_1 layouts about `density` texels per unit."""
    area = sum(surface_area(o) for o in objs)
    uv = sum(uv_area(o.lightmap_uvs, o.faces) for o in objs)
    edge = int(np.ceil(density * np.sqrt(area / max(uv, 1e-12)))) + 2 * padding
    return edge, edge


def _shelf_pack(sizes: list) -> tuple[list, tuple[int, int]]:
    """Rectangles (w, h) placed on shelves of a square-ish layout, tallest first: offsets and (W, H)."""
    total = sum(w * h for w, h in sizes)
    width = max(max(w for w, _ in sizes), int(np.ceil(np.sqrt(total * 1.2))))
    order = sorted(range(len(sizes)), key=lambda i: -sizes[i][1])
    offsets = [None] * len(sizes)
    x = y = shelf = 0
    for i in order:
        w, h = sizes[i]
        if x + w > width:
            x, y, shelf = 0, y + shelf, 0
        offsets[i] = (x, y)
        x += w
        shelf = max(shelf, h)
    return offsets, (width, y + shelf)


def lightmap_uvs(scene: Scene, density: float, padding: int = 2, atlas: str = "scene") -> tuple[Scene, LightmapLayout]:
    """Give every receiver of `scene` a light-map layout (TEXCOORD_1) at `density` texels per unit.

    Parameters
    ----------
    scene : Scene
    density : float
        Texels per scene unit (per metre for glTF) along a surface.
    padding : int
        Texels between charts (xatlas also leaves room for bilinear lookups).
    atlas : {"scene", "object"}
        One layout for all receivers, or one per receiver placed side by side.

    Returns
    -------
    scene : Scene
        The scene with receivers' `lightmap_uvs` set (in [0, 1] of the whole layout); objects that xatlas cut
        have more vertices. Blockers are unchanged.
    layout : LightmapLayout

    Examples
    --------
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.shapes import box_mesh
    >>> v, f, _ = box_mesh((1.0, 1.0, 1.0))
    >>> s, layout = lightmap_uvs(Scene([object_from_arrays("box", v, f, albedo=0.5)]), density=16)
    >>> bool(uv_area(s.objects[0].lightmap_uvs, s.objects[0].faces) > 0.3), layout.charts >= 1
    (True, True)
    """
    if not (isinstance(density, (int, float, np.integer, np.floating)) and np.isfinite(density) and density > 0):
        raise PrtkitError(f"texel density must be a number of texels per unit > 0, got {density!r}")
    if not isinstance(padding, (int, np.integer)) or isinstance(padding, bool) or not 0 <= padding <= 64:
        raise PrtkitError(f"light-map padding must be an integer number of texels in 0..64, got {padding!r}")
    if atlas not in ATLAS_KINDS:
        raise PrtkitError(f"atlas must be one of {', '.join(ATLAS_KINDS)}, got {atlas!r}")
    receivers = scene.receivers
    if not receivers:
        raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing gets a light map)")
    # refuse before packing: charts alone cover density^2 * area texels (xatlas would take minutes to fail)
    need = float(np.sqrt(density ** 2 * sum(surface_area(o) for o in receivers)))
    if need > MAX_EDGE:
        raise PrtkitError(f"a light map at {density} texels per unit needs at least {need:.0f}^2 texels, larger "
                          f"than {MAX_EDGE}^2; lower the texel density")
    notes: list = []
    rects: dict = {}
    charts = 0
    if atlas == "scene":
        if all(o.lightmap_uvs is not None for o in receivers):
            new = receivers
            res = _authored_size(receivers, density, padding)
            notes.append("kept the authored TEXCOORD_1 layout")
        else:
            kept = [o.name for o in receivers if o.lightmap_uvs is not None]
            if kept:
                notes.append(f"{len(kept)} receiver(s) had TEXCOORD_1 but others had none: all packed anew")
            new, res, charts = _xatlas(receivers, density, padding)
    else:
        parts, sizes = [], []
        for o in receivers:
            if o.lightmap_uvs is not None:
                parts.append(o)
                sizes.append(_authored_size([o], density, padding))
            else:
                (p,), size, c = _xatlas([o], density, padding)
                parts.append(p)
                sizes.append(size)
                charts += c
        offsets, res = _shelf_pack(sizes)
        new = []
        for o, (x, y), (w, h) in zip(parts, offsets, sizes):
            uv = o.lightmap_uvs
            # local u, v in [0, 1] of the rectangle -> the layout (row y from the top, v = 1 at the top)
            g = np.stack([(x + uv[:, 0] * w) / res[0], 1.0 - (y + (1.0 - uv[:, 1]) * h) / res[1]], axis=-1)
            new.append(replace(o, lightmap_uvs=g))
            rects[o.name] = [int(x), int(y), int(w), int(h)]
    if max(res) > MAX_EDGE:
        raise PrtkitError(f"light map of {res[0]}x{res[1]} texels is larger than {MAX_EDGE}; lower the texel "
                          f"density ({density} per unit)")
    by_name = {o.name: o for o in new}
    objects = [by_name.get(o.name, o) if o.role == "receiver" else o for o in scene.objects]
    return Scene(objects=objects, name=scene.name, source=scene.source), \
        LightmapLayout(resolution=(int(res[0]), int(res[1])), rects=rects, charts=charts, notes=notes)
