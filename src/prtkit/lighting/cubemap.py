"""Cube maps: texel directions, exact texel solid angles, cross layouts and lookups.

Faces are stored in Direct3D order +X, -X, +Y, -Y, +Z, -Z, each S x S with row 0 at the top. A texel centre
(col, row) has face coordinates s = 2 (col + 0.5) / S - 1 (right) and t = 2 (row + 0.5) / S - 1 (down), and
Direct3D's (left-handed) cube direction is

    +X: (1, -t, -s)   -X: (-1, -t, s)   +Y: (s, 1, t)   -Y: (s, -1, -t)   +Z: (s, -t, 1)   -Z: (-s, -t, -1)

prtkit's world is right-handed, so a cube direction is read into it by mirroring x, as three.js does for cube
textures (its `flipEnvMap`): world = (-x, y, z). The face D3D calls +X therefore lies at world -X; +Y stays up
and +Z stays +Z. (With this reading DirectX's sample probes match the Ramamoorthi-Hanrahan table through the
same `to_rh2001` as equirect and angular maps; docs/lighting.md, "Orientation".)

Exact solid angle of the face rectangle [x0, x1] x [y0, y1] at distance 1 (the integral of
(1 + x^2 + y^2)^(-3/2) dx dy):

    Omega = A(x0, y0) - A(x0, y1) - A(x1, y0) + A(x1, y1),   A(x, y) = atan2(x y, sqrt(x^2 + y^2 + 1)).

Crosses: a horizontal cross (4 x 3 faces) is  . +Y . . / -X +Z +X -Z / . -Y . .  with every face upright as
above; a vertical cross (3 x 4) is  . +Y . / -X +Z +X / . -Y . / . -Z .  with -Z turned 180 degrees (the layout of
Debevec's and AMD CubeMapGen's vertical crosses).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["FACE_NAMES", "cube_directions", "cube_texel_solid_angles", "direction_to_cube", "sample_cube",
           "cross_to_faces", "faces_to_cross"]

FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")


def _d3d_face_direction(face: int, s: np.ndarray, t: np.ndarray) -> np.ndarray:
    one = np.ones_like(s)
    comps = {0: (one, -t, -s), 1: (-one, -t, s), 2: (s, one, t), 3: (s, -one, -t), 4: (s, -t, one),
             5: (-s, -t, -one)}[face]
    return np.stack(comps, axis=-1)


def cube_directions(size: int, faces: range | None = None, rows: slice | None = None) -> np.ndarray:
    """Unit world directions of every texel centre of a cube map with S x S faces.

    Parameters
    ----------
    size : int
        Face edge S in texels.
    faces : range, optional
        Face indices (D3D order); default all six.
    rows : slice, optional
        Only these texel rows of each face (for chunked processing).

    Returns
    -------
    (f, s, S, 3) float64 unit vectors in prtkit's world frame (D3D direction with x mirrored); s = rows selected.

    Examples
    --------
    >>> d = cube_directions(1)
    >>> np.rint(d[:, 0, 0]).astype(int).tolist()     # face centres: D3D's +X face lies at world -X
    [[-1, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    """
    faces = range(6) if faces is None else faces
    c = 2.0 * (np.arange(size) + 0.5) / size - 1.0
    t, s = np.meshgrid(c if rows is None else c[rows], c, indexing="ij")  # rows are t, columns are s
    out = np.empty((len(faces),) + s.shape + (3,))
    for i, f in enumerate(faces):
        d = _d3d_face_direction(f, s, t)
        d[..., 0] = -d[..., 0]  # D3D (left-handed) -> prtkit world (right-handed)
        out[i] = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return out


def _area_element(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.arctan2(x * y, np.sqrt(x * x + y * y + 1.0))


def cube_texel_solid_angles(size: int) -> np.ndarray:
    """(S, S) float64 exact solid angle of each texel of one face (the same on all faces); six faces sum to 4 pi."""
    e = 2.0 * np.arange(size + 1) / size - 1.0
    a = _area_element(e[:, None], e[None, :])
    return a[:-1, :-1] - a[:-1, 1:] - a[1:, :-1] + a[1:, 1:]


def direction_to_cube(directions) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Face index and face coordinates (s, t) in [-1, 1] of world directions.

    Returns
    -------
    face : (...,) int64 in D3D order; s, t : (...,) float64 (s to the right, t down).
    """
    d = np.array(directions, dtype=np.float64)
    x, y, z = -d[..., 0], d[..., 1], d[..., 2]  # world -> D3D
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    face = np.where((ax >= ay) & (ax >= az), np.where(x > 0, 0, 1),
                    np.where(ay >= az, np.where(y > 0, 2, 3), np.where(z > 0, 4, 5)))
    s = np.empty_like(x)
    t = np.empty_like(x)
    # invert the face table: (s, t) = (right, down) components over the major axis
    for f, (sv, tv, m) in enumerate([(-z, -y, ax), (z, -y, ax), (x, z, ay), (x, -z, ay), (x, -y, az), (-x, -y, az)]):
        sel = face == f
        s[sel] = sv[sel] / m[sel]
        t[sel] = tv[sel] / m[sel]
    return face, s, t


def sample_cube(faces: np.ndarray, directions) -> np.ndarray:
    """Nearest-texel lookup of a (6, S, S, 3) cube map at world directions; returns (..., 3) float32."""
    size = faces.shape[1]
    face, s, t = direction_to_cube(directions)
    col = np.clip(((s + 1.0) * 0.5 * size).astype(np.int64), 0, size - 1)
    row = np.clip(((t + 1.0) * 0.5 * size).astype(np.int64), 0, size - 1)
    return faces[face, row, col].astype(np.float32)


# (face, row, column) of each face's square in the crosses; the vertical cross' -Z is stored turned 180 degrees
_HCROSS = {2: (0, 1), 1: (1, 0), 4: (1, 1), 0: (1, 2), 5: (1, 3), 3: (2, 1)}
_VCROSS = {2: (0, 1), 1: (1, 0), 4: (1, 1), 0: (1, 2), 3: (2, 1), 5: (3, 1)}


def cross_to_faces(image: np.ndarray, name: str = "image") -> np.ndarray:
    """Cut a horizontal (4:3) or vertical (3:4) cube cross into (6, S, S, 3) faces in D3D order."""
    h, w = image.shape[:2]
    if 3 * w == 4 * h and w % 4 == 0:
        size, table, vertical = w // 4, _HCROSS, False
    elif 4 * w == 3 * h and w % 3 == 0:
        size, table, vertical = w // 3, _VCROSS, True
    else:
        raise PrtkitError(f"{name}: a cube cross must be 4:3 (horizontal) or 3:4 (vertical) with whole faces, "
                          f"got {w} x {h}")
    faces = np.empty((6, size, size, image.shape[2]), dtype=image.dtype)
    for f, (r, c) in table.items():
        face = image[r * size:(r + 1) * size, c * size:(c + 1) * size]
        faces[f] = face[::-1, ::-1] if (vertical and f == 5) else face
    return faces


def faces_to_cross(faces: np.ndarray, vertical: bool = False) -> np.ndarray:
    """Assemble (6, S, S, c) faces into a horizontal (4S x 3S) or vertical (3S x 4S) cross; empty squares are 0."""
    size = faces.shape[1]
    table = _VCROSS if vertical else _HCROSS
    shape = (4 * size, 3 * size) if vertical else (3 * size, 4 * size)
    out = np.zeros(shape + faces.shape[3:], dtype=faces.dtype)
    for f, (r, c) in table.items():
        out[r * size:(r + 1) * size, c * size:(c + 1) * size] = faces[f][::-1, ::-1] if (vertical and f == 5) \
            else faces[f]
    return out
