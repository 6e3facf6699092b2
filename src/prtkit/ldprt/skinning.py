"""Linear blend skinning of an LDPRT model's mesh and frames, and bakes of a skinned glTF in any pose.

A vertex moves by its blended matrix B_v = sum_j w_vj M_j (`gltfskin.Skin.vertex_matrices`). The model was
fitted in the rest pose, so the posed frame follows D_v = B_v(pose) B_v(rest)^-1 (the identity at rest):
positions p' = D p, tangents t' = D_3x3 t, normals n' = cof(D_3x3) n (the cofactor matrix, det(A) A^-T, keeps
normals orthogonal to skinned tangents under non-uniform scale), then `frames.frames_from` re-orthonormalises.
The lobe axes, stored in the frames, turn with them.

LDPRT models transfer as local to each frame: shadows that distant parts cast on each other in the rest pose
are baked in and move with the receiver. `--tmax` (only occluders within that distance count) and `bake_parts`
(each part shadowed by itself only) keep such shadows out of the bake.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .gltfskin import SkinnedMesh, skin_points

__all__ = ["pose_mesh", "posed_frames", "skinned_scene", "part_labels", "bake_skinned", "procedural_bend"]


def _cofactor(A: np.ndarray) -> np.ndarray:
    """(..., 3, 3) cofactor matrices det(A) A^-T (rows are cross products of columns)."""
    c0, c1, c2 = A[..., :, 0], A[..., :, 1], A[..., :, 2]
    return np.stack([np.cross(c1, c2), np.cross(c2, c0), np.cross(c0, c1)], axis=-1)


def pose_mesh(model, animation: str | None, time: float = 0.0):
    """Posed (vertices (V, 3), vertex normals (V, 3), vertex tangents (V, 3)) float64 of a skinned model."""
    skin = model.skin
    if skin is None:
        raise PrtkitError("this .ldprt has no skin (fit it with --skin CHARACTER.glb to pose it)")
    B_pose = skin.vertex_matrices(animation, time)
    B_rest = skin.vertex_matrices(None)
    D = B_pose @ np.linalg.inv(B_rest)
    rest_v = np.asarray(model.mesh_vertices, np.float64)
    v = skin_points(D, rest_v)
    A = D[:, :3, :3]
    t = np.einsum("vij,vj->vi", A, np.asarray(model.vertex_tangents, np.float64))
    n = np.einsum("vij,vj->vi", _cofactor(A), np.asarray(model.vertex_normals, np.float64))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return v, n, t


def posed_frames(model, animation: str | None, time: float = 0.0):
    """(sample frames (n, 3, 3), posed vertices (V, 3)) of the model at `time` of `animation`."""
    v, n, t = pose_mesh(model, animation, time)
    return model.frames(n, t), v


def skinned_scene(mesh: SkinnedMesh, animation: str | None = None, time: float = 0.0, faces=None,
                  albedo=0.8):
    """A one-object Scene of the skinned mesh at `time` of `animation` (rest pose for None); `faces` restricts
    the triangles (per-part bakes). Normals are recomputed on the posed mesh (angle-weighted)."""
    from ..scene import Scene
    from ..scene.scenefile import object_from_arrays

    B = mesh.skin.vertex_matrices(animation, time)
    v = skin_points(B, mesh.vertices)
    f = mesh.faces if faces is None else faces
    obj = object_from_arrays("skinned", v, f, uvs=mesh.uvs, albedo=albedo, orient="keep", source="glTF skin")
    return Scene([obj], name="skinned")


def part_labels(mesh: SkinnedMesh, depth: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Per-part labels: (vertex labels (V,), face labels (F,)) int64.

    A vertex's part is the ancestor, `depth` joints below the skeleton's top joint, of its most weighted joint
    (the limbs of a typical rig at depth 2-3); a triangle takes its first vertex's part and every vertex the
    part of the first triangle that uses it, so each part is a closed set of triangles with its own vertices.
    """
    skin = mesh.skin
    joint_of_node = {int(n): j for j, n in enumerate(skin.joints)}
    chain_top = []
    for j, node in enumerate(skin.joints):
        chain = [int(node)]
        p = int(skin.parent[node])
        while p >= 0 and p in joint_of_node:
            chain.append(p)
            p = int(skin.parent[p])
        chain = chain[::-1]                                   # top joint first
        chain_top.append(joint_of_node[chain[min(depth, len(chain) - 1)]])
    chain_top = np.asarray(chain_top)
    dominant = skin.vertex_joints[np.arange(len(mesh.vertices)), np.argmax(skin.vertex_weights, axis=1)]
    face_label = chain_top[dominant[mesh.faces[:, 0]]]
    vert_label = np.full(len(mesh.vertices), -1, np.int64)
    for k in range(3)[::-1]:
        vert_label[mesh.faces[::-1, k]] = face_label[::-1]
    unused = vert_label < 0
    vert_label[unused] = chain_top[dominant[unused]]
    return vert_label, face_label


def bake_skinned(mesh: SkinnedMesh, animation: str | None = None, time: float = 0.0, parts_depth=None,
                 progress: bool = False, **bake_args):
    """Bake the skinned mesh in a pose (rest pose by default), whole or part by part.

    Parameters
    ----------
    mesh : SkinnedMesh
    animation, time : the pose
    parts_depth : int, optional
        Bake each part of `part_labels(mesh, parts_depth)` with only its own triangles as occluders.
    bake_args : passed to `prtkit.bake.bake` (order, rays, mode, bounces, tmax, ...).

    Returns
    -------
    PRTData of the whole mesh (vertex samples in the mesh's vertex order).
    """
    from ..bake import bake

    scene = skinned_scene(mesh, animation, time)
    if parts_depth is None:
        return bake(scene, progress=progress, **bake_args)
    vl, fl = part_labels(mesh, int(parts_depth))
    whole = None
    for label in np.unique(fl):
        part = bake(skinned_scene(mesh, animation, time, faces=mesh.faces[fl == label]), progress=progress,
                    **bake_args)
        if whole is None:
            from dataclasses import replace

            whole = replace(part, transfer=np.zeros_like(part.transfer), metadata=dict(part.metadata))
            whole.bounces = None
            whole.metadata["parts"] = {"depth": int(parts_depth), "count": int(len(np.unique(fl)))}
        rows = vl == label
        whole.transfer[rows] = part.transfer[rows]
    whole.mesh_faces = np.asarray(mesh.faces, np.int32)
    whole.object_ids = None
    return whole.validate("per-part bake")


def procedural_bend(vertices, faces, angle_deg: float = 90.0, axis: int = 1, blend: float = 0.2,
                    duration: float = 1.0) -> SkinnedMesh:
    """A two-joint skin that bends a mesh about the x axis at its mid-height along `axis` (a procedural test
    rig, no glTF needed).

    Joint 0 holds the lower half, joint 1 (at the middle of the bounding box along `axis`) the upper half; the
    weights blend linearly over `blend` of the height around the middle. The animation "bend" turns joint 1
    from 0 to `angle_deg` degrees about +x over `duration` seconds (LINEAR quaternion keys).

    Returns
    -------
    SkinnedMesh (normals None: computed on the posed mesh)

    Examples
    --------
    >>> v = np.array([[0.0, 0, 0], [0, 1, 0], [0, 2, 0], [1, 2, 0]]); f = np.array([[0, 1, 3], [1, 2, 3]])
    >>> m = procedural_bend(v, f, 90.0)
    >>> m.skin.vertex_weights[:, 1].round(3).tolist()       # lower end on joint 0, upper end on joint 1
    [0.0, 0.5, 1.0, 1.0]
    """
    from .gltfskin import Channel, Skin

    v = np.asarray(vertices, np.float64)
    lo, hi = v[:, axis].min(), v[:, axis].max()
    mid = 0.5 * (lo + hi)
    w1 = np.clip((v[:, axis] - mid) / max(blend * (hi - lo), 1e-12) + 0.5, 0.0, 1.0)
    joints = np.zeros((len(v), 4), np.int64)
    joints[:, 1] = 1
    weights = np.zeros((len(v), 4))
    weights[:, 0], weights[:, 1] = 1.0 - w1, w1
    pivot = np.zeros(3)
    pivot[axis] = mid
    ibm = np.stack([np.eye(4), np.eye(4)])
    ibm[1, :3, 3] = -pivot
    half = np.radians(angle_deg) / 2
    keys = np.array([[0.0, 0.0, 0.0, 1.0], [np.sin(half), 0.0, 0.0, np.cos(half)]])
    skin = Skin(parent=np.array([-1, 0]), rest_t=np.stack([np.zeros(3), pivot]), rest_r=np.tile([0.0, 0, 0, 1], (2, 1)),
                rest_s=np.ones((2, 3)), rest_matrix=np.stack([np.eye(4)] * 2), has_matrix=np.zeros(2, bool),
                joints=np.array([0, 1]), inverse_bind=ibm, vertex_joints=joints, vertex_weights=weights,
                bind_vertices=v, animations={"bend": [Channel(1, "rotation", "LINEAR", np.array([0.0, duration]),
                                                              keys)]})
    return SkinnedMesh(v, np.asarray(faces, np.int64), None, None, skin)
