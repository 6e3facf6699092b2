"""glTF 2.0 skins and animations, read with NumPy (trimesh loads meshes but neither skins nor animations).

What is read (glTF 2.0 spec, sections 3.7 "Skins" and 3.11 "Animations"): the first skinned mesh primitive
(POSITION, NORMAL, TEXCOORD_0, JOINTS_0, WEIGHTS_0, indices), the node tree with its rest TRS (or matrix), the
skin's joints and inverse bind matrices, and every animation's channels (translation, rotation, scale;
LINEAR, STEP or CUBICSPLINE samplers). The joint matrix of joint j at time t is

    M_j(t) = G_node(j)(t) IBM_j,     G = global transform (parent chain of T R S local matrices)

and linear blend skinning moves a vertex by sum_j w_j M_j (prtkit.ldprt.skinning). As the spec says, the
transform of the node that holds the skinned mesh is ignored.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError

__all__ = ["Skin", "SkinnedMesh", "load_skinned_mesh", "load_skin", "quat_to_matrix", "trs_matrix"]

_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_PATHS = ("translation", "rotation", "scale")


def _accessor(doc: dict, binary: bytes, index: int) -> np.ndarray:
    """Accessor data as float64 or int arrays (strided views, normalised integers scaled to [0, 1] / [-1, 1])."""
    acc = doc["accessors"][index]
    dtype = np.dtype(_COMPONENTS[acc["componentType"]]).newbyteorder("<")
    width = _WIDTH[acc["type"]]
    count = acc["count"]
    if "bufferView" not in acc:
        a = np.zeros((count, width), dtype)
    else:
        view = doc["bufferViews"][acc["bufferView"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        stride = view.get("byteStride", dtype.itemsize * width)
        raw = np.frombuffer(binary, dtype=np.uint8, count=stride * (count - 1) + dtype.itemsize * width,
                            offset=start)
        a = np.lib.stride_tricks.as_strided(raw, (count, width * dtype.itemsize), (stride, 1)).copy()
        a = a.view(dtype).reshape(count, width)
    if acc.get("normalized") and dtype.kind in "iu":
        a = np.maximum(a / float(np.iinfo(dtype).max), -1.0)
    return a if width > 1 else a[:, 0]


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotation matrices of unit quaternions (..., 4) in glTF's (x, y, z, w) order."""
    q = np.asarray(q, dtype=np.float64)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)


def trs_matrix(t, r, s) -> np.ndarray:
    """(..., 4, 4) T * R * S (glTF node order)."""
    t, s = np.asarray(t, np.float64), np.asarray(s, np.float64)
    m = np.zeros(t.shape[:-1] + (4, 4))
    m[..., :3, :3] = quat_to_matrix(r) * s[..., None, :]
    m[..., :3, 3] = t
    m[..., 3, 3] = 1.0
    return m


def _slerp(q0, q1, u):
    d = (q0 * q1).sum(-1, keepdims=True)
    q1 = np.where(d < 0, -q1, q1)
    d = np.abs(d)
    th = np.arccos(np.clip(d, -1.0, 1.0))
    sn = np.sin(th)
    small = sn < 1e-6
    a = np.where(small, 1 - u, np.sin((1 - u) * th) / np.where(small, 1, sn))
    b = np.where(small, u, np.sin(u * th) / np.where(small, 1, sn))
    q = a * q0 + b * q1
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


@dataclass
class Channel:
    node: int
    path: str
    interpolation: str
    times: np.ndarray
    values: np.ndarray

    def sample(self, t: float) -> np.ndarray:
        """The channel's value at time t (clamped to the keyframe range)."""
        times, v = self.times, self.values
        cubic = self.interpolation == "CUBICSPLINE"
        if cubic:
            v = v.reshape(len(times), 3, -1)                     # in-tangent, value, out-tangent
        if t <= times[0] or len(times) == 1:
            out = v[0, 1] if cubic else v[0]
        elif t >= times[-1]:
            out = v[-1, 1] if cubic else v[-1]
        else:
            k = int(np.searchsorted(times, t, side="right")) - 1
            dt = times[k + 1] - times[k]
            u = (t - times[k]) / dt
            if self.interpolation == "STEP":
                out = v[k]
            elif cubic:                                           # glTF spec, appendix C (Hermite)
                p0, m0, p1, m1 = v[k, 1], dt * v[k, 2], v[k + 1, 1], dt * v[k + 1, 0]
                out = ((2 * u ** 3 - 3 * u ** 2 + 1) * p0 + (u ** 3 - 2 * u ** 2 + u) * m0
                       + (-2 * u ** 3 + 3 * u ** 2) * p1 + (u ** 3 - u ** 2) * m1)
            elif self.path == "rotation":
                out = _slerp(v[k], v[k + 1], u)
            else:
                out = (1 - u) * v[k] + u * v[k + 1]
        if self.path == "rotation":
            out = out / np.linalg.norm(out)
        return np.asarray(out, np.float64)


@dataclass
class Skin:
    """A skeleton (node tree), its skin binding and animations.

    Attributes
    ----------
    parent : (M,) int64, -1 for roots
    rest_t (M, 3), rest_r (M, 4) xyzw, rest_s (M, 3) : rest local TRS of every node
    rest_matrix : (M, 4, 4), used for nodes given by a matrix (has_matrix True), which cannot be animated
    has_matrix : (M,) bool
    joints : (J,) int64 node of each joint; inverse_bind : (J, 4, 4)
    vertex_joints : (V, 4) int64, vertex_weights : (V, 4) float64 (rows sum to 1)
    bind_vertices : (V, 3) float64, the mesh as stored (bind space)
    animations : dict name -> list of Channel
    """

    parent: np.ndarray
    rest_t: np.ndarray
    rest_r: np.ndarray
    rest_s: np.ndarray
    rest_matrix: np.ndarray
    has_matrix: np.ndarray
    joints: np.ndarray
    inverse_bind: np.ndarray
    vertex_joints: np.ndarray
    vertex_weights: np.ndarray
    bind_vertices: np.ndarray
    animations: dict = field(default_factory=dict)

    @property
    def n_joints(self) -> int:
        return int(len(self.joints))

    @property
    def animation_names(self) -> list[str]:
        return list(self.animations)

    def duration(self, name: str) -> float:
        ch = self._animation(name)
        return float(max((c.times[-1] for c in ch), default=0.0))

    def _animation(self, name):
        if name not in self.animations:
            raise PrtkitError(f"no animation {name!r}; the skin has {', '.join(self.animations) or 'none'}")
        return self.animations[name]

    def globals(self, animation: str | None = None, time: float = 0.0) -> np.ndarray:
        """(M, 4, 4) global node matrices at `time` of `animation` (None: the rest pose)."""
        t, r, s = self.rest_t.copy(), self.rest_r.copy(), self.rest_s.copy()
        if animation is not None:
            for c in self._animation(animation):
                {"translation": t, "rotation": r, "scale": s}[c.path][c.node] = c.sample(time)
        local = trs_matrix(t, r, s)
        local[self.has_matrix] = self.rest_matrix[self.has_matrix]
        out = np.empty_like(local)
        done = np.zeros(len(local), bool)

        def resolve(i):
            if done[i]:
                return out[i]
            p = self.parent[i]
            out[i] = local[i] if p < 0 else resolve(p) @ local[i]
            done[i] = True
            return out[i]

        for i in range(len(local)):
            resolve(i)
        return out

    def joint_matrices(self, animation: str | None = None, time: float = 0.0) -> np.ndarray:
        """(J, 4, 4) M_j = G_joint(j) IBM_j."""
        return self.globals(animation, time)[self.joints] @ self.inverse_bind

    def vertex_matrices(self, animation: str | None = None, time: float = 0.0) -> np.ndarray:
        """(V, 4, 4) blended skinning matrices sum_j w_j M_j (linear blend skinning)."""
        M = self.joint_matrices(animation, time)
        return np.einsum("vk,vkij->vij", self.vertex_weights, M[self.vertex_joints])

    def check_mesh(self, vertices, source: str = "skin", rel_tol: float = 1e-3) -> None:
        """Raise PrtkitError unless `vertices` (V, 3) is this skin's mesh in its rest pose."""
        v = np.asarray(vertices, np.float64)
        if v.shape != self.bind_vertices.shape:
            raise PrtkitError(f"{source}: the skin has {len(self.bind_vertices)} vertices, the bake's mesh "
                              f"{len(v)}: the skin does not match the mesh")
        rest = skin_points(self.vertex_matrices(), self.bind_vertices)
        diag = float(np.linalg.norm(np.ptp(rest, axis=0))) or 1.0
        err = float(np.abs(rest - v).max())
        if err > rel_tol * diag:
            raise PrtkitError(f"{source}: the bake's mesh is not this skin's rest pose (vertices differ by up to "
                              f"{err:.3g}, {100 * err / diag:.2f}% of the size): the skin does not match the mesh")

    def to_arrays(self) -> tuple[dict, dict]:
        """(JSON header, arrays) for the .ldprt container."""
        arrays = {k: getattr(self, k) for k in ("parent", "rest_t", "rest_r", "rest_s", "rest_matrix", "has_matrix",
                                                 "joints", "inverse_bind", "vertex_joints", "vertex_weights",
                                                 "bind_vertices")}
        header = {"animations": []}
        for a, (name, chans) in enumerate(self.animations.items()):
            entry = {"name": name, "channels": []}
            for c, ch in enumerate(chans):
                arrays[f"a{a}c{c}_t"], arrays[f"a{a}c{c}_v"] = ch.times, ch.values
                entry["channels"].append({"node": ch.node, "path": ch.path, "interpolation": ch.interpolation})
            header["animations"].append(entry)
        return header, arrays

    @classmethod
    def from_arrays(cls, header: dict, arrays: dict, source: str = "skin") -> "Skin":
        try:
            anims = {}
            for a, entry in enumerate(header["animations"]):
                anims[entry["name"]] = [Channel(int(c["node"]), c["path"], c["interpolation"],
                                                np.asarray(arrays[f"a{a}c{i}_t"], np.float64),
                                                np.asarray(arrays[f"a{a}c{i}_v"], np.float64))
                                        for i, c in enumerate(entry["channels"])]
            kw = {k: np.asarray(arrays[k]) for k in ("parent", "rest_t", "rest_r", "rest_s", "rest_matrix",
                                                     "has_matrix", "joints", "inverse_bind", "vertex_joints",
                                                     "vertex_weights", "bind_vertices")}
        except KeyError as e:
            raise PrtkitError(f"{source}: the skin is incomplete (missing {e})") from None
        return cls(animations=anims, **kw)


def skin_points(matrices: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(V, 3) points moved by (V, 4, 4) matrices."""
    return np.einsum("vij,vj->vi", matrices[:, :3, :3], points) + matrices[:, :3, 3]


@dataclass
class SkinnedMesh:
    """The first skinned primitive of a glTF: bind-space vertices (V, 3), faces (F, 3), normals (V, 3) or None,
    uvs (V, 2) or None, and its Skin."""

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None
    uvs: np.ndarray | None
    skin: Skin


def _glb_chunks(path: Path) -> tuple[dict, bytes]:
    """(JSON document, BIN chunk) of a binary glTF (glTF 2.0 sec. 4.4); this layer sits below prtkit.export."""
    import json
    import struct

    raw = path.read_bytes()
    if len(raw) < 20 or raw[:4] != b"glTF":
        raise PrtkitError(f"{path}: not a binary glTF (.glb) file")
    version, total = struct.unpack_from("<II", raw, 4)
    jlen = struct.unpack_from("<I", raw, 12)[0]
    if version != 2 or total > len(raw) or 20 + jlen > len(raw):
        raise PrtkitError(f"{path}: not a readable glTF 2.0 binary (version {version}, length {total})")
    try:
        doc = json.loads(raw[20:20 + jlen].decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise PrtkitError(f"{path}: the glTF JSON chunk is unreadable ({e})") from None
    at = 20 + jlen
    binary = raw[at + 8:at + 8 + struct.unpack_from("<I", raw, at)[0]] if at + 8 <= len(raw) else b""
    return doc, binary


def load_skinned_mesh(path) -> SkinnedMesh:
    """Read the first skinned mesh primitive of a .glb with its skin and animations."""
    path = Path(path)
    if not path.is_file():
        raise PrtkitError(f"{path}: no such file")
    doc, binary = _glb_chunks(path)
    nodes = doc.get("nodes", [])
    host = next((n for n in nodes if "mesh" in n and "skin" in n), None)
    if host is None:
        raise PrtkitError(f"{path}: no skinned mesh (no node with both a mesh and a skin)")
    prim = doc["meshes"][host["mesh"]]["primitives"][0]
    attr = prim["attributes"]
    if "JOINTS_0" not in attr or "WEIGHTS_0" not in attr:
        raise PrtkitError(f"{path}: the skinned mesh has no JOINTS_0/WEIGHTS_0")
    if prim.get("mode", 4) != 4:
        raise PrtkitError(f"{path}: only triangle primitives are supported (mode {prim.get('mode')})")
    try:
        v = _accessor(doc, binary, attr["POSITION"]).astype(np.float64)
        faces = (_accessor(doc, binary, prim["indices"]).astype(np.int64).reshape(-1, 3) if "indices" in prim
                 else np.arange(len(v)).reshape(-1, 3))
        normals = _accessor(doc, binary, attr["NORMAL"]).astype(np.float64) if "NORMAL" in attr else None
        uvs = _accessor(doc, binary, attr["TEXCOORD_0"]).astype(np.float64) if "TEXCOORD_0" in attr else None
        joints = _accessor(doc, binary, attr["JOINTS_0"]).astype(np.int64)
        weights = _accessor(doc, binary, attr["WEIGHTS_0"]).astype(np.float64)
        skin_doc = doc["skins"][host["skin"]]
        J = len(skin_doc["joints"])
        ibm = (_accessor(doc, binary, skin_doc["inverseBindMatrices"]).reshape(J, 4, 4).transpose(0, 2, 1)
               if "inverseBindMatrices" in skin_doc else np.broadcast_to(np.eye(4), (J, 4, 4)).copy())
        M = len(nodes)
        parent = np.full(M, -1, np.int64)
        for i, n in enumerate(nodes):
            for c in n.get("children", []):
                parent[c] = i
        rest_t = np.array([n.get("translation", [0, 0, 0]) for n in nodes], np.float64)
        rest_r = np.array([n.get("rotation", [0, 0, 0, 1]) for n in nodes], np.float64)
        rest_s = np.array([n.get("scale", [1, 1, 1]) for n in nodes], np.float64)
        has_m = np.array(["matrix" in n for n in nodes])
        rest_m = np.array([np.array(n.get("matrix", np.eye(4).ravel()), np.float64).reshape(4, 4).T
                           for n in nodes])
        anims = {}
        for k, a in enumerate(doc.get("animations", [])):
            chans = []
            for c in a["channels"]:
                tgt = c["target"]
                if tgt.get("path") not in _PATHS or "node" not in tgt:
                    continue                                     # morph weights are not skinning
                smp = a["samplers"][c["sampler"]]
                times = _accessor(doc, binary, smp["input"]).astype(np.float64).ravel()
                vals = _accessor(doc, binary, smp["output"]).astype(np.float64)
                chans.append(Channel(int(tgt["node"]), tgt["path"], smp.get("interpolation", "LINEAR"), times,
                                     vals.reshape(len(vals), -1)))
            anims[a.get("name", f"animation{k}")] = chans
    except (KeyError, IndexError, ValueError, TypeError) as e:
        raise PrtkitError(f"{path}: unreadable skinned glTF ({type(e).__name__}: {e})") from None
    if joints.shape != (len(v), 4) or weights.shape != (len(v), 4) or joints.max() >= J:
        raise PrtkitError(f"{path}: JOINTS_0/WEIGHTS_0 do not match the {len(v)} vertices and {J} joints")
    wsum = weights.sum(axis=1, keepdims=True)
    if np.any(wsum <= 0):
        raise PrtkitError(f"{path}: {int((wsum <= 0).sum())} vertices have no skin weight")
    skin = Skin(parent, rest_t, rest_r, rest_s, rest_m, has_m, np.asarray(skin_doc["joints"], np.int64), ibm,
                joints, weights / wsum, v, anims)
    return SkinnedMesh(v, faces, normals, uvs, skin)


def load_skin(path) -> Skin:
    """The Skin of `load_skinned_mesh(path)`."""
    return load_skinned_mesh(path).skin
