"""Plain scene data: `SceneObject` (one mesh in world space with albedo and role) and `Scene` (a list of them).

Roles follow D3DX's PRTCmdLine: a *receiver* is baked (its vertices or texels get transfer vectors); a *blocker*
casts shadows and reflects light onto receivers but gets no output. Both are bounce sources.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError

__all__ = ["ROLES", "SceneObject", "Scene"]

ROLES = ("receiver", "blocker")


@dataclass
class SceneObject:
    """One mesh of a scene, already in world space and repaired (see `prtkit.scene.repair`).

    Attributes
    ----------
    name : str
    vertices : (V, 3) float64
    faces : (F, 3) int32
        Counter-clockwise seen from the side the normals point to (outward for closed meshes).
    normals : (V, 3) float64
        Unit vertex normals (from the file, else angle-weighted face normals).
    uvs : (V, 2) float64 or None
    albedo : (V, 3) float64
        Linear diffuse albedo per vertex, in [0, 1] (a constant colour is broadcast).
    role : {"receiver", "blocker"}
    lightmap_uvs : (V, 2) float64 or None
        The light-map layout (glTF TEXCOORD_1, or made by `prtkit.scene.lightmap_uv`); texel bakes use it
        before `uvs`.
    texture : (H, W, 3) float32 or None
        Linear albedo texture (already multiplied by the material factor); texel bakes sample it.
    active : (V,) bool
        Vertices used by some face. Unreferenced vertices keep their place but get zero transfer.
    source : str
        Where the object came from (file path or built-in shape).
    repairs : list of str
        What `repair_mesh` changed, in words.
    subsurface : str, dict or None
        The scene file's translucent material (a name or a table; prtkit.bake.subsurface reads it).
    brdf : prtkit.scene.brdf.BRDF or None
        The scene file's glossy BRDF (None: Lambertian); glossy shading of matrix bakes reads it.
    emission : (3,) float64 or None
        Emitted radiance of the front faces (linear RGB; OBJ ``Ke``, glTF ``emissiveFactor``, or the scene
        file's ``emission``): the object is then also an area light (prtkit.scene.local_lights).
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    role: str = "receiver"
    uvs: np.ndarray | None = None
    texture: np.ndarray | None = None
    active: np.ndarray | None = None
    source: str = ""
    repairs: list = field(default_factory=list)
    subsurface: object = None
    lightmap_uvs: np.ndarray | None = None
    brdf: object = None
    emission: np.ndarray | None = None

    def __post_init__(self):
        v = self.vertices
        if self.role not in ROLES:
            raise PrtkitError(f"object {self.name!r}: role must be one of {ROLES}, got {self.role!r}")
        if v.ndim != 2 or v.shape[1] != 3 or self.normals.shape != v.shape:
            raise PrtkitError(f"object {self.name!r}: vertices and normals must both be (V, 3)")
        if self.albedo.shape != v.shape:
            raise PrtkitError(f"object {self.name!r}: albedo must be (V, 3), got {self.albedo.shape}")
        if self.uvs is not None and self.uvs.shape != (len(v), 2):
            raise PrtkitError(f"object {self.name!r}: uvs must be (V, 2), got {self.uvs.shape}")
        if self.lightmap_uvs is not None and self.lightmap_uvs.shape != (len(v), 2):
            raise PrtkitError(f"object {self.name!r}: lightmap_uvs must be (V, 2), got {self.lightmap_uvs.shape}")
        if self.active is None:
            self.active = np.zeros(len(v), dtype=bool)
            self.active[np.unique(self.faces)] = True

    @property
    def n_vertices(self) -> int:
        return int(len(self.vertices))

    @property
    def n_faces(self) -> int:
        return int(len(self.faces))

    def describe(self) -> dict:
        """JSON-serialisable summary (stored in .prt metadata)."""
        a = self.albedo[self.active] if self.active.any() else self.albedo
        return {"name": self.name, "role": self.role, "source": self.source, "vertices": self.n_vertices,
                "faces": self.n_faces, "has_uvs": self.uvs is not None,
                "has_lightmap_uvs": self.lightmap_uvs is not None, "textured": self.texture is not None,
                "mean_albedo": [round(float(x), 4) for x in a.mean(axis=0)], "repairs": list(self.repairs)}


@dataclass
class Scene:
    """A list of `SceneObject` in one world (+Y up).

    Examples
    --------
    >>> from prtkit.scene import demo_scene
    >>> s = demo_scene()
    >>> [o.role for o in s.objects]
    ['receiver', 'receiver']
    """

    objects: list
    name: str = "scene"
    source: str = ""
    #: Local lights of the scene file (prtkit.scene.local_lights.LocalLight); emissive objects add their own.
    lights: list = field(default_factory=list)

    def __post_init__(self):
        if not self.objects:
            raise PrtkitError(f"scene {self.name!r} has no objects")
        names = [o.name for o in self.objects]
        if len(set(names)) != len(names):
            raise PrtkitError(f"scene {self.name!r}: object names must be unique, got {names}")

    @property
    def receivers(self) -> list:
        return [o for o in self.objects if o.role == "receiver"]

    @property
    def blockers(self) -> list:
        return [o for o in self.objects if o.role == "blocker"]

    def bounds(self) -> np.ndarray:
        """(2, 3) float64: min and max corner over all vertices used by faces."""
        pts = np.concatenate([o.vertices[o.active] for o in self.objects])
        return np.stack([pts.min(axis=0), pts.max(axis=0)])

    def diagonal(self) -> float:
        """Length of the bounding-box diagonal (the scene's size, used to scale ray offsets)."""
        lo, hi = self.bounds()
        return float(np.linalg.norm(hi - lo))

    def describe(self) -> dict:
        return {"name": self.name, "source": self.source, "objects": [o.describe() for o in self.objects]}
