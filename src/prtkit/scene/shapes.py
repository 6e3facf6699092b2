"""Built-in shapes for scene files, tests and the demo: a tessellated plane, a box, a sphere, a disk.

Each returns (vertices (V, 3) float64, faces (F, 3) int32, uvs (V, 2) float64 or None), faces counter-clockwise
seen from the side the surface faces (outward for the closed box and sphere unless `inward`).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["plane_mesh", "box_mesh", "sphere_mesh", "disk_mesh", "SHAPES"]


def plane_mesh(size=(1.0, 1.0), divisions=(64, 64)):
    """A square grid in the XZ plane at y = 0, facing +Y, centred on the origin.

    Parameters
    ----------
    size : (2,) float
        Extent along x and z.
    divisions : int or (2,) int
        Quads along x and z (each split into two triangles); (d_x + 1)(d_z + 1) vertices.

    Returns
    -------
    vertices (V, 3) float64, faces (2 d_x d_z, 3) int32, uvs (V, 2) float64 (u along +x, v along -z)

    Examples
    --------
    >>> v, f, uv = plane_mesh((2, 2), 4)
    >>> v.shape, f.shape
    ((25, 3), (32, 3))
    """
    sx, sz = (float(size), float(size)) if np.isscalar(size) else (float(size[0]), float(size[1]))
    dx, dz = (int(divisions), int(divisions)) if np.isscalar(divisions) else map(int, divisions)
    if dx < 1 or dz < 1 or sx <= 0 or sz <= 0:
        raise PrtkitError(f"plane: size must be > 0 and divisions >= 1, got {size}, {divisions}")
    u = np.linspace(0.0, 1.0, dx + 1)
    w = np.linspace(0.0, 1.0, dz + 1)
    uu, ww = np.meshgrid(u, w)  # rows along z
    verts = np.stack([(uu - 0.5) * sx, np.zeros_like(uu), (ww - 0.5) * sz], axis=-1).reshape(-1, 3)
    uvs = np.stack([uu, 1.0 - ww], axis=-1).reshape(-1, 2)
    i = np.arange(dz)[:, None] * (dx + 1) + np.arange(dx)[None, :]
    a, b, c, d = i, i + 1, i + dx + 1, i + dx + 2  # a b on row z, c d on row z + 1
    # CCW seen from +Y: x right, z toward the viewer -> (a, c, b) and (b, c, d)
    faces = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    return verts, faces.astype(np.int32), uvs


def box_mesh(size=(1.0, 1.0, 1.0), divisions=1, inward=False):
    """An axis-aligned box centred on the origin, six separate faces (sharp normals), each a divisions^2 grid.

    `inward=True` winds every face toward the inside (a closed room, as in the white-furnace test).

    Examples
    --------
    >>> v, f, _ = box_mesh(2.0, 2)
    >>> v.shape, f.shape
    ((54, 3), (48, 3))
    """
    s = np.broadcast_to(np.asarray(size, dtype=np.float64), (3,))
    pv, pf, _ = plane_mesh((1.0, 1.0), divisions)  # facing +Y at y = 0
    pv = pv + (0.0, 0.5, 0.0)
    # rotations taking +Y to each face normal
    rots = [np.eye(3), np.diag([1.0, -1.0, -1.0]),
            np.array([[0, 1, 0], [-1, 0, 0], [0, 0, 1.0]]), np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]]),
            np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]]), np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0.0]])]
    verts, faces = [], []
    for k, r in enumerate(rots):
        verts.append((pv @ r.T) * s)
        faces.append(pf + k * len(pv))
    f = np.concatenate(faces)
    if inward:
        f = f[:, ::-1]
    return np.concatenate(verts), np.ascontiguousarray(f, dtype=np.int32), None


def sphere_mesh(radius=1.0, subdivisions=3):
    """An icosphere (trimesh.creation.icosphere), outward.

    Examples
    --------
    >>> v, f, _ = sphere_mesh(1.0, 2)
    >>> v.shape
    (162, 3)
    """
    import trimesh

    if not 0 <= int(subdivisions) <= 7:
        raise PrtkitError(f"sphere: subdivisions must be in 0..7, got {subdivisions}")
    m = trimesh.creation.icosphere(subdivisions=int(subdivisions), radius=float(radius))
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int32), None


def disk_mesh(radius=1.0, segments=256, facing=-1.0):
    """A flat disk in the XZ plane at y = 0 (a triangle fan), facing -Y by default (a ceiling above a point).

    Examples
    --------
    >>> v, f, _ = disk_mesh(1.0, 8)
    >>> v.shape, f.shape
    ((9, 3), (8, 3))
    """
    t = 2.0 * np.pi * np.arange(int(segments)) / int(segments)
    rim = np.stack([radius * np.cos(t), np.zeros_like(t), radius * np.sin(t)], axis=-1)
    v = np.concatenate([np.zeros((1, 3)), rim])
    i = np.arange(int(segments))
    f = np.stack([np.zeros_like(i), 1 + i, 1 + (i + 1) % int(segments)], axis=-1)  # CCW seen from -Y
    if facing > 0:
        f = f[:, ::-1]
    return v, np.ascontiguousarray(f, dtype=np.int32), None


#: Shape names usable in scene files (`shape = "plane"`), with their parameter names.
SHAPES = {"plane": (plane_mesh, ("size", "divisions")), "box": (box_mesh, ("size", "divisions", "inward")),
          "sphere": (sphere_mesh, ("radius", "subdivisions")), "disk": (disk_mesh, ("radius", "segments"))}
