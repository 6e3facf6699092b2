"""The LDPRT model of a bake and its `.ldprt` file (docs/formats.md, ".ldprt").

Per sample p: N lobes with unit axes a_pk in the sample's tangent frame F_p = [t, b, n] and ZH coefficients
z_pkcl (channel c, band l), all stored as half floats; optionally the explicit linears (bands 0 and 1, in the
local frame). The world-frame transfer is (`zhfit` eq. 1)

    T_p = sum_k zh_to_sh(z_pk, F_p a_pk) + [band 0 and 1 of the explicit linear part, rotated by F_p]

Frames come from the mesh (`prtkit.ldprt.frames`): posing the mesh (skinning) turns them, and with them the
lobes. The file is the npz container of .prt / .prtc (`prtkit.io.npzfile`) with format "prtkit.ldprt".
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.container import SampleContainer
from .frames import frames_from

__all__ = ["LDPRT_VERSION", "LDPRTData", "LDPRT_FILE", "save_ldprt", "load_ldprt", "band1_to_vector", "vector_to_band1"]

LDPRT_VERSION = 1


def band1_to_vector(b1: np.ndarray) -> np.ndarray:
    """(..., 3) vector w of band-1 SH coefficients (..., 3) (t_1-1, t_10, t_11): the linear function w . d
    scaled by sqrt(3 / (4 pi)) has them, since (Y_1-1, Y_10, Y_11) = sqrt(3/(4 pi)) (-y, z, -x). A rotation R of
    the function (g(d) = f(R^T d)) maps w to R w."""
    return np.stack([-b1[..., 2], -b1[..., 0], b1[..., 1]], axis=-1)


def vector_to_band1(w: np.ndarray) -> np.ndarray:
    """Inverse of `band1_to_vector`."""
    return np.stack([-w[..., 1], w[..., 2], -w[..., 0]], axis=-1)


@dataclass
class LDPRTData:
    """An LDPRT fit of a vertex or texel bake.

    Attributes
    ----------
    order : int
    sample_kind : {"vertices", "texels"}
    axes : (n, N, 3) float16
        Unit lobe axes in each sample's tangent frame (x = tangent, y = bitangent, z = normal).
    zh : (n, N, c, order) float16
        ZH coefficients z_l (the m = 0 coefficients about each axis, as `prtkit.sh.zh_to_sh` takes them).
    linear : (n, c, 4) float16 or None
        Explicit bands 0 and 1 (t_00, t_1-1, t_10, t_11) in the tangent frame; the lobes then hold bands >= 2.
    positions, normals : (n, 3) float32
        Rest-pose sample positions and normals (as baked).
    albedo : (n, 3) float32; albedo_applied : bool
    mesh_vertices (V, 3), mesh_faces (F, 3) int32, mesh_uvs (V, 2) or None
        Rest-pose mesh.
    vertex_normals, vertex_tangents : (V, 3) float32
        The rest frames' sources: frames of vertex samples are frames_from(vertex_normals, vertex_tangents);
        texel samples interpolate them at (texel_tri, texel_bary).
    texel_resolution, texel_coords, texel_tri (n,) int32, texel_bary (n, 3) float32 : texel bakes only.
    skin : prtkit.ldprt.gltfskin.Skin or None
    metadata : dict
    """

    order: int
    sample_kind: str
    axes: np.ndarray
    zh: np.ndarray
    positions: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    mesh_vertices: np.ndarray
    mesh_faces: np.ndarray
    vertex_normals: np.ndarray
    vertex_tangents: np.ndarray
    albedo_applied: bool = True
    linear: np.ndarray | None = None
    mesh_uvs: np.ndarray | None = None
    texel_resolution: tuple[int, int] | None = None
    texel_coords: np.ndarray | None = None
    texel_tri: np.ndarray | None = None
    texel_bary: np.ndarray | None = None
    skin: object | None = None
    metadata: dict = field(default_factory=dict)

    @property
    def n_samples(self) -> int:
        return int(self.axes.shape[0])

    @property
    def n_lobes(self) -> int:
        return int(self.axes.shape[1])

    @property
    def n_channels(self) -> int:
        return int(self.zh.shape[2])

    def validate(self, source: str = "LDPRTData") -> "LDPRTData":
        """Check shapes and finiteness; raise PrtkitError naming `source`."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        n = self.axes.shape[0] if self.axes.ndim == 3 else -1
        if self.axes.ndim != 3 or self.axes.shape[2] != 3 or not 1 <= self.axes.shape[1] <= 8:
            bad(f"axes must have shape (n, 1..8, 3), got {self.axes.shape}")
        N = self.axes.shape[1]
        if self.zh.ndim != 4 or self.zh.shape[:2] != (n, N) or self.zh.shape[2] not in (1, 3) \
                or self.zh.shape[3] != self.order:
            bad(f"zh must have shape ({n}, {N}, 1 or 3, {self.order}), got {self.zh.shape}")
        if self.linear is not None and self.linear.shape != (n, self.zh.shape[2], 4):
            bad(f"linear must have shape ({n}, {self.zh.shape[2]}, 4), got {self.linear.shape}")
        if self.sample_kind not in ("vertices", "texels"):
            bad(f"sample_kind must be vertices or texels, got {self.sample_kind!r}")
        V = len(self.mesh_vertices)
        for name in ("vertex_normals", "vertex_tangents"):
            if getattr(self, name).shape != (V, 3):
                bad(f"{name} must have shape ({V}, 3)")
        if self.sample_kind == "vertices" and V != n:
            bad(f"a vertex fit needs one sample per mesh vertex ({V}), got {n}")
        if self.sample_kind == "texels" and (self.texel_tri is None or self.texel_bary is None
                                             or self.texel_bary.shape != (n, 3)):
            bad("a texel fit needs texel_tri (n,) and texel_bary (n, 3)")
        for name in ("axes", "zh", "linear"):
            a = getattr(self, name)
            if a is not None and not np.all(np.isfinite(a)):
                bad(f"{name} contains NaN or infinite values")
        return self

    def frames(self, vertex_normals=None, vertex_tangents=None) -> np.ndarray:
        """(n, 3, 3) float64 sample frames from (posed) vertex normals and tangents (default: the rest pose)."""
        vn = np.asarray(self.vertex_normals if vertex_normals is None else vertex_normals, dtype=np.float64)
        vt = np.asarray(self.vertex_tangents if vertex_tangents is None else vertex_tangents, dtype=np.float64)
        if self.sample_kind == "vertices":
            return frames_from(vn, vt)
        corners = np.asarray(self.mesh_faces, np.int64)[np.asarray(self.texel_tri, np.int64)]
        w = np.asarray(self.texel_bary, np.float64)
        return frames_from(np.einsum("nk,nkj->nj", w, vn[corners]), np.einsum("nk,nkj->nj", w, vt[corners]))

    def world_axes(self, frames: np.ndarray) -> np.ndarray:
        """(n, N, 3) float64 unit lobe axes in the world: F_p a_pk."""
        a = np.einsum("pij,pkj->pki", frames, self.axes.astype(np.float64))
        return a / np.linalg.norm(a, axis=-1, keepdims=True)

    def world_linear(self, frames: np.ndarray) -> np.ndarray | None:
        """(n, c, 4) float64 explicit bands 0 and 1 in the world (band 1 turned as a vector), or None."""
        if self.linear is None:
            return None
        lin = self.linear.astype(np.float64)
        w = np.einsum("pij,pcj->pci", frames, band1_to_vector(lin[..., 1:]))
        return np.concatenate([lin[..., :1], vector_to_band1(w)], axis=-1)

    def transfer(self, frames: np.ndarray | None = None) -> np.ndarray:
        """(n, c, order**2) float64 world-frame transfer the model represents (rest frames by default)."""
        from .lobes import lobes_to_sh

        F = self.frames() if frames is None else frames
        t = lobes_to_sh(self.world_axes(F), self.zh.astype(np.float64))
        lin = self.world_linear(F)
        if lin is not None:
            t[..., :4] += lin
        return t


#: The .ldprt format in the shared container (prtkit.io.container): its own array list (lobes in half floats,
#: the rest frames' sources), no object ids.
LDPRT_FILE = SampleContainer(
    format="prtkit.ldprt", version=LDPRT_VERSION, geometry=False,
    arrays={"axes": np.float16, "zh": np.float16, "linear": np.float16, "positions": np.float32,
            "normals": np.float32, "albedo": np.float32, "mesh_vertices": np.float32, "mesh_faces": np.int32,
            "mesh_uvs": np.float32, "vertex_normals": np.float32, "vertex_tangents": np.float32,
            "texel_coords": np.int32, "texel_tri": np.int32, "texel_bary": np.float32},
    required=("axes", "zh", "positions", "normals", "albedo", "mesh_vertices", "mesh_faces", "vertex_normals",
              "vertex_tangents"))


def save_ldprt(path, data: LDPRTData) -> Path:
    """Write `data` to `path` (.ldprt) atomically."""
    if data.skin is None:
        return LDPRT_FILE.save(path, data)
    skin_header, skin_arrays = data.skin.to_arrays()
    return LDPRT_FILE.save(path, data, extra_header={"skin": skin_header},
                           extra_arrays={f"skin_{k}": v for k, v in skin_arrays.items()})


def load_ldprt(path) -> LDPRTData:
    """Read an .ldprt file; PrtkitError naming the file if it is missing, corrupt or of another version."""
    import zipfile

    header, fields = LDPRT_FILE.read(path)
    skin = None
    if header.get("skin") is not None:
        from .gltfskin import Skin

        with np.load(path, allow_pickle=False) as z:
            skin_arrays = {k[5:]: z[k] for k in z.files if k.startswith("skin_")}
        skin = Skin.from_arrays(header["skin"], skin_arrays, str(path))
    return LDPRTData(**fields, skin=skin).validate(str(path))
