"""Built-in shapes for scene files, tests and the demo: a tessellated plane, a box, a sphere, a disk.

Each returns (vertices (V, 3) float64, faces (F, 3) int32, uvs (V, 2) float64 or None), faces counter-clockwise
seen from the side the surface faces (outward for the closed box and sphere unless `inward`).
"""

from __future__ import annotations

import numbers

import numpy as np

from .._util import check_memory
from ..errors import PrtkitError

__all__ = ["plane_mesh", "box_mesh", "sphere_mesh", "disk_mesh", "SHAPES"]

#: Peak bytes per grid vertex while a plane or box is built and repaired into a scene object (coordinates, UVs,
#: index arithmetic, two triangles per quad; tracemalloc on a 1000 x 1000 plane: 628 B, rounded up).
_BYTES_PER_GRID_VERTEX = 700


def _sizes(shape: str, name: str, value, n: int) -> tuple[float, ...]:
    """`value` as n finite numbers > 0 (one number is repeated); refuse booleans, strings, NaN, <= 0."""
    items = [value] if isinstance(value, numbers.Number) or np.isscalar(value) else list(np.ravel(value))
    if len(items) == 1:
        items = items * n
    if len(items) != n or not all(isinstance(x, numbers.Real) and not isinstance(x, bool) for x in items) \
            or not all(np.isfinite(x) and x > 0 for x in items):
        what = "a finite number > 0" if n == 1 else f"one or {n} numbers, each finite and > 0"
        raise PrtkitError(f"{shape}: {name} must be {what}, got {value!r}")
    return tuple(float(x) for x in items)


def _counts(shape: str, name: str, value, n: int, lo: int, hi: int | None = None) -> tuple[int, ...]:
    """`value` as n integers in lo..hi (one is repeated); refuse 2.5, True, "8"."""
    items = [value] if not isinstance(value, (list, tuple, np.ndarray)) else list(value)
    if len(items) == 1:
        items = items * n
    ok = len(items) == n and all(isinstance(x, numbers.Integral) and not isinstance(x, bool) for x in items)
    if not ok or not all(lo <= x and (hi is None or x <= hi) for x in items):
        span = f"{lo}..{hi}" if hi is not None else f">= {lo}"
        raise PrtkitError(f"{shape}: {name} must be {'an integer' if n == 1 else f'one or {n} integers'} "
                          f"{span}, got {value!r}")
    return tuple(int(x) for x in items)


def _flag(shape: str, name: str, value) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise PrtkitError(f"{shape}: {name} must be true or false, got {value!r}")
    return bool(value)


def _check_grid(shape: str, vertices: int) -> None:
    check_memory(vertices * _BYTES_PER_GRID_VERTEX, f"{shape}: {vertices:,} vertices (divisions)")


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
    sx, sz = _sizes("plane", "size", size, 2)
    dx, dz = _counts("plane", "divisions", divisions, 2, 1)
    _check_grid("plane", (dx + 1) * (dz + 1))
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
    s = np.array(_sizes("box", "size", size, 3))
    (d,) = _counts("box", "divisions", divisions, 1, 1)
    inward = _flag("box", "inward", inward)
    _check_grid("box", 6 * (d + 1) ** 2)
    pv, pf, _ = plane_mesh((1.0, 1.0), d)  # facing +Y at y = 0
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

    (r,) = _sizes("sphere", "radius", radius, 1)
    (k,) = _counts("sphere", "subdivisions", subdivisions, 1, 0, 7)
    m = trimesh.creation.icosphere(subdivisions=k, radius=r)
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int32), None


def disk_mesh(radius=1.0, segments=256, facing=-1.0):
    """A flat disk in the XZ plane at y = 0 (a triangle fan), facing -Y by default (a ceiling above a point).

    Examples
    --------
    >>> v, f, _ = disk_mesh(1.0, 8)
    >>> v.shape, f.shape
    ((9, 3), (8, 3))
    """
    (radius,) = _sizes("disk", "radius", radius, 1)
    (segments,) = _counts("disk", "segments", segments, 1, 3, 1 << 20)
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
