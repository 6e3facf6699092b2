"""The adaptive layout: probes refined near geometry and where light varies, joined by a tetrahedral mesh with
barycentric lookup (as Unity's light probes; Oat's adaptive irradiance samples).

Refinement: a coarse grid of spacing h; every coarse cell whose centre lies within h of a surface, or whose eight
probes' irradiance (DC of T l for the test sky) differs by more than `threshold` relative to their mean, gets the
probes of its 2x2x2 subdivision (spacing h / 2), repeated for `levels` levels. The probes are joined by a
Delaunay tetrahedralisation (scipy.spatial.Delaunay, Qhull). A point is interpolated by the barycentric weights
of the tetrahedron holding it; a point outside the hull is first clamped onto the layout's box (which the
hull covers: the coarse grid's corners are probes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PrtkitError

__all__ = ["TetLayout", "refine_cells"]


@dataclass
class TetLayout:
    """Probes joined by a Delaunay tetrahedralisation.

    Attributes
    ----------
    points : (n, 3) float64
    tets : (t, 4) int32 probe indices of each tetrahedron
    box : (2, 3) float64, the box queries are clamped to
    """

    points: np.ndarray
    tets: np.ndarray
    box: np.ndarray

    @classmethod
    def from_points(cls, points, box=None) -> "TetLayout":
        """Tetrahedralise `points` (n >= 4, not coplanar).

        Examples
        --------
        >>> pts = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
        >>> lay = TetLayout.from_points(pts)
        >>> i, w = lay.corners([[0.2, 0.3, 0.4]])
        >>> bool(np.allclose(w[0] @ pts[i[0]], [0.2, 0.3, 0.4]))     # barycentric: linear precision
        True
        """
        from scipy.spatial import Delaunay, QhullError

        p = np.asarray(points, np.float64)
        try:
            tri = Delaunay(p)
        except QhullError as e:
            raise PrtkitError(f"adaptive layout: cannot tetrahedralise {len(p)} probes (flat or too few): "
                              f"{str(e).splitlines()[0]}") from None
        box = np.stack([p.min(axis=0), p.max(axis=0)]) if box is None else np.asarray(box, np.float64)
        lay = cls(p, tri.simplices.astype(np.int32), box)
        lay._tri = tri
        return lay

    @property
    def n(self) -> int:
        return len(self.points)

    def positions(self) -> np.ndarray:
        return self.points

    def _delaunay(self):
        """The tetrahedralisation queries use: of the probes as they are now (a loaded layout rebuilds it once;
        relocated probes can make it differ from the stored `tets`)."""
        tri = getattr(self, "_tri", None)
        if tri is None:
            from scipy.spatial import Delaunay

            tri = self._tri = Delaunay(self.points)
        return tri

    def query_tets(self) -> np.ndarray:
        """(t, 4) int32 probe indices of the tetrahedra `corners` looks points up in (what a runtime that must pick
        the same tetrahedron, such as the viewer's, needs)."""
        return self._delaunay().simplices.astype(np.int32)

    def corners(self, points) -> tuple[np.ndarray, np.ndarray]:
        """(q, 4) int64 probe indices and (q, 4) float64 barycentric weights of the tetrahedron holding each
        point (clamped onto the box first)."""
        tri = self._delaunay()
        q = np.clip(np.asarray(points, np.float64).reshape(-1, 3), self.box[0], self.box[1])
        s = tri.find_simplex(q, tol=1e-9)
        miss = s < 0
        if miss.any():  # on the hull within rounding: the nearest probe's tetrahedron
            from scipy.spatial import cKDTree

            near = cKDTree(self.points).query(q[miss])[1]
            s[miss] = np.array([tri.vertex_to_simplex[k] for k in near])
        T = tri.transform[s]  # (q, 4, 3): inverse affine map and the last vertex
        b = np.einsum("qij,qj->qi", T[:, :3], q - T[:, 3])
        w = np.concatenate([b, 1.0 - b.sum(axis=1, keepdims=True)], axis=1)
        w = np.clip(w, 0.0, None)
        w /= w.sum(axis=1, keepdims=True)
        return tri.simplices[s].astype(np.int64), w


def refine_cells(origin, spacing: float, shape, near_surface, varies) -> np.ndarray:
    """Probe positions of the 2x2x2 subdivision of the flagged cells of a grid.

    Parameters
    ----------
    origin : (3,) float, spacing : float, shape : (3,) int — the grid (probes per axis)
    near_surface, varies : (cx, cy, cz) bool per cell (shape - 1)

    Returns
    -------
    (m, 3) float64 new probe positions (cell centres, face and edge midpoints), without duplicates.
    """
    flag = np.asarray(near_surface) | np.asarray(varies)
    cells = np.argwhere(flag)
    if len(cells) == 0:
        return np.zeros((0, 3))
    half = np.array([[a, b, c] for a in range(3) for b in range(3) for c in range(3)
                     if (a % 2) or (b % 2) or (c % 2)])  # the 19 new points of a subdivided cell, in half steps
    pts2 = (2 * cells[:, None, :] + half[None]).reshape(-1, 3)
    pts2 = np.unique(pts2, axis=0)
    return np.asarray(origin, np.float64) + pts2 * (0.5 * spacing)
