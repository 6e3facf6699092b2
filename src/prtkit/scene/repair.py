"""Mesh checks and repairs before baking (docs/scenes.md, "Repairs").

Real scans are not clean: the Stanford bunny's triangles wind inward, the dragon decimations have non-manifold
edges and unreferenced vertices, some files hold zero-area faces. `repair_mesh` fixes what can be fixed without
moving or reordering vertices, and says what it did; what cannot be fixed (NaN coordinates, indices out of range,
nothing usable left) is a PrtkitError naming the mesh.

Choices:
- Zero-area (and repeated-index) faces are dropped with a note; a mesh left with no face is an error.
- Orientation: a closed or nearly closed mesh (boundary edges under 2% of its edges) is flipped when its signed
  volume, V = 1/6 sum v0 . (v1 x v2) (divergence theorem), is negative: its faces then wind inward. Open meshes
  (planes, a Cornell box) have no inside; their winding is kept as in the file.
- Normals: the file's if it has them (re-normalised; flipped with the faces if they disagree with the winding),
  else angle-weighted face normals (Thuermer & Wuethrich 1998): n_v = normalize(sum_f alpha_f n_f), alpha_f
  the corner angle of face f at v. Vertices no face uses keep their place and get +Y and zero transfer.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["repair_mesh", "face_normals", "angle_weighted_normals", "signed_volume", "boundary_edge_fraction"]

#: Relative area (of the bounding-box diagonal squared) under which a face counts as degenerate.
DEGENERATE_AREA = 1e-14
#: Boundary-edge fraction under which a mesh counts as closed for the volume-sign test.
CLOSED_FRACTION = 0.02


def face_normals(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit face normals (F, 3) float64 (zero for degenerate faces) and areas (F,) float64."""
    v = vertices[faces]
    cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    norm = np.linalg.norm(cross, axis=1)
    n = cross / np.where(norm > 0, norm, 1.0)[:, None]
    return n, 0.5 * norm


def angle_weighted_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(V, 3) float64 angle-weighted vertex normals; zero rows for vertices no face uses.

    n_v = normalize(sum over faces f at v of alpha_f(v) n_f) (Thuermer & Wuethrich 1998).
    """
    fn, _ = face_normals(vertices, faces)
    v = vertices[faces]
    out = np.zeros((len(vertices), 3))
    for k in range(3):
        a = v[:, (k + 1) % 3] - v[:, k]
        b = v[:, (k + 2) % 3] - v[:, k]
        cosang = np.einsum("ij,ij->i", a, b) / np.maximum(np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1),
                                                          1e-300)
        w = np.arccos(np.clip(cosang, -1.0, 1.0))
        for c in range(3):  # bincount is much faster than np.add.at for big meshes
            out[:, c] += np.bincount(faces[:, k], weights=w * fn[:, c], minlength=len(vertices))
    norm = np.linalg.norm(out, axis=1)
    return out / np.where(norm > 0, norm, 1.0)[:, None]


def signed_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Signed enclosed volume 1/6 sum v0 . (v1 x v2); positive when faces wind outward (CCW seen from outside)."""
    v = vertices[faces] - vertices[faces].reshape(-1, 3).mean(axis=0)  # centring keeps it exact-ish for far meshes
    return float(np.einsum("ij,ij->", v[:, 0], np.cross(v[:, 1], v[:, 2])) / 6.0)


def boundary_edge_fraction(faces: np.ndarray) -> float:
    """Fraction of distinct undirected edges used by exactly one face."""
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return float(np.mean(counts == 1)) if len(counts) else 1.0


def repair_mesh(vertices, faces, normals=None, name: str = "mesh", orient: str = "auto"):
    """Check and repair one mesh.

    Parameters
    ----------
    vertices : (V, 3) float array
    faces : (F, 3) int array
    normals : (V, 3) float array or None
        Normals from the file.
    name : str
        Used in messages.
    orient : {"auto", "keep", "flip"}
        "auto": flip a closed mesh whose signed volume is negative; "keep": never flip; "flip": always flip.

    Returns
    -------
    vertices (V, 3) float64, faces (F', 3) int32, normals (V, 3) float64 unit, active (V,) bool, notes list[str]

    Examples
    --------
    >>> import numpy as np
    >>> v = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> outward = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])   # a tetrahedron
    >>> _, f, n, active, notes = repair_mesh(v, outward[:, ::-1], name="tet")
    >>> bool((f == outward).all()), notes[0][:24]
    (True, 'triangles wound inward (')
    """
    if orient not in ("auto", "keep", "flip"):
        raise PrtkitError(f"{name}: orient must be auto, keep or flip, got {orient!r}")
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    notes: list[str] = []
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise PrtkitError(f"{name}: the mesh has no vertices (need a (V, 3) array, got {v.shape})")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise PrtkitError(f"{name}: the mesh has no triangles")
    if not np.issubdtype(f.dtype, np.integer):
        raise PrtkitError(f"{name}: face indices must be integers")
    bad = ~np.all(np.isfinite(v), axis=1)
    if bad.any():
        raise PrtkitError(f"{name}: {int(bad.sum())} vertices have NaN or infinite coordinates "
                          f"(first: vertex {int(np.argmax(bad))})")
    if f.min() < 0 or f.max() >= len(v):
        raise PrtkitError(f"{name}: face indices out of range 0..{len(v) - 1} (found {int(f.min())}..{int(f.max())})")
    f = f.astype(np.int32)

    # Degenerate faces: repeated indices or (relative) zero area.
    span = np.ptp(v[np.unique(f)], axis=0)
    scale2 = float(np.dot(span, span)) or 1.0
    _, area = face_normals(v, f)
    degenerate = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 2] == f[:, 0]) | (area <= DEGENERATE_AREA * scale2)
    if degenerate.all():
        raise PrtkitError(f"{name}: all {len(f)} triangles have zero area; nothing to bake")
    if degenerate.any():
        notes.append(f"dropped {int(degenerate.sum())} zero-area triangles")
        f = f[~degenerate]

    active = np.zeros(len(v), dtype=bool)
    active[f.ravel()] = True
    if not active.all():
        notes.append(f"{int((~active).sum())} vertices are used by no triangle: kept in place, zero transfer")

    flipped = False
    if orient == "flip":
        flipped = True
    elif orient == "auto":
        open_frac = boundary_edge_fraction(f)
        if open_frac < CLOSED_FRACTION:
            vol = signed_volume(v, f)
            if vol < 0:
                flipped = True
                notes.append(f"triangles wound inward (signed volume {vol:.3g} < 0): winding flipped, "
                             f"normals now point outward")
    if flipped:
        f = f[:, ::-1].copy()
        if orient == "flip":
            notes.append("winding flipped (orient = flip)")

    computed = angle_weighted_normals(v, f)
    if normals is not None:
        n = np.asarray(normals, dtype=np.float64)
        norm = np.linalg.norm(n, axis=1)
        ok = np.isfinite(norm) & (norm > 0)
        n = np.where(ok[:, None], n / np.where(ok, norm, 1.0)[:, None], computed)
        if (~ok & active).any():
            notes.append(f"{int((~ok & active).sum())} file normals were zero or NaN: replaced by computed ones")
        agree = np.einsum("ij,ij->i", n[active], computed[active])
        if np.mean(agree < 0) > 0.5:
            n = -n
            notes.append("file normals pointed against the winding: flipped")
        normals_out = n
    else:
        normals_out = computed
        notes.append("normals computed (angle-weighted face normals)")
    zero = np.linalg.norm(normals_out, axis=1) == 0
    normals_out[zero] = (0.0, 1.0, 0.0)
    return v, f, normals_out, active, notes
