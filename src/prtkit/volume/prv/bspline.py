"""Uniform quadratic B-splines on a 3D grid of cells: evaluation, analytic gradient and the sparse design matrix.

One level of a parameterised radiance volume (the talk's "PRV Representation"). Along each axis the box
[lo, lo + n h] is cut into n cells of size h; a point in cell j with local coordinate t = (x - lo) / h - j in
[0, 1) is weighted by the three quadratic B-splines that overlap that cell (de Boor 1978, uniform case):

    b_0(t) = (1 - t)^2 / 2,    b_1(t) = (-2 t^2 + 2 t + 1) / 2,    b_2(t) = t^2 / 2            (eq. 1)

on control points j, j + 1 and j + 2 (n + 2 control points per axis). In 3D the tensor product of eq. 1 gives
27 weights per point; they are non-negative, sum to 1, and the spline is C1 (the derivative of eq. 1 is
continuous at t = 0 and 1), so gradients come analytically:

    d b_0 / dx = -(1 - t) / h,     d b_1 / dx = (1 - 2 t) / h,     d b_2 / dx = t / h           (eq. 2)

Control point i has its support [lo + (i - 2) h, lo + (i + 1) h] and its centre (Greville abscissa)
g_i = lo + (i - 1/2) h. Polynomials up to degree 2 are reproduced exactly (Marsden's identity): 1 with
coefficients 1, x with g_i, x^2 with g_i^2 - h^2 / 4 (tested).

An axis with one control point is *flat*: its weight is 1 and its derivative 0 (a single slice of the
volume, prtkit.volume.prv.fit). Points outside the box are clamped onto it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse
from numba import njit, prange

from ...errors import PrtkitError

__all__ = ["BSplineGrid", "quadratic_weights", "evaluate", "evaluate_gradient", "design_matrix"]


def quadratic_weights(t):
    """The three uniform quadratic B-spline weights of eq. 1 and their t-derivatives.

    Parameters
    ----------
    t : (q,) float, the local coordinate in [0, 1]

    Returns
    -------
    w, dw : (q, 3) float64

    Examples
    --------
    >>> w, dw = quadratic_weights([0.0, 0.5])
    >>> w.tolist(), dw.sum(axis=1).tolist()        # a partition of unity, so derivatives sum to 0
    ([[0.5, 0.5, 0.0], [0.125, 0.75, 0.125]], [0.0, 0.0])
    """
    t = np.asarray(t, np.float64)
    w = np.stack([0.5 * (1 - t) ** 2, 0.5 * (-2 * t * t + 2 * t + 1), 0.5 * t * t], axis=-1)
    dw = np.stack([-(1 - t), 1 - 2 * t, t], axis=-1)
    return w, dw


@dataclass(frozen=True)
class BSplineGrid:
    """The cells of one B-spline level.

    Attributes
    ----------
    lo : (3,) float, the box's first corner
    cell : (3,) float, cell size per axis
    cells : (3,) int, cells per axis; 0 makes the axis flat (one control point, weight 1)
    """

    lo: tuple
    cell: tuple
    cells: tuple

    @property
    def shape(self) -> tuple:
        """Control points per axis: cells + 2, or 1 on a flat axis."""
        return tuple(int(c) + 2 if c > 0 else 1 for c in self.cells)

    @property
    def n(self) -> int:
        return int(np.prod(self.shape))

    @property
    def hi(self) -> np.ndarray:
        return np.asarray(self.lo) + np.asarray(self.cells) * np.asarray(self.cell)

    def greville(self) -> np.ndarray:
        """(n, 3) float64 control-point centres g_i = lo + (i - 1/2) h (the flat axis: lo), in index order."""
        ax = [np.asarray([self.lo[a]]) if self.cells[a] == 0 else self.lo[a] + (np.arange(self.shape[a]) - 0.5)
              * self.cell[a] for a in range(3)]
        return np.stack(np.meshgrid(*ax, indexing="ij"), axis=-1).reshape(-1, 3)

    def arrays(self):
        return (np.asarray(self.lo, np.float64), np.asarray(self.cell, np.float64),
                np.asarray(self.cells, np.int64), np.asarray(self.shape, np.int64))

    @staticmethod
    def covering(lo, hi, cell, flat_axis: int | None = None) -> "BSplineGrid":
        """The grid of cubic-ish cells of size about `cell` that exactly spans [lo, hi] (flat_axis: one slice).

        Examples
        --------
        >>> BSplineGrid.covering([0, 0, 0], [4, 2, 1], 1.0).shape
        (6, 4, 3)
        """
        lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
        ext = np.maximum(hi - lo, 0.0)
        if not np.isfinite(cell) or cell <= 0:
            raise PrtkitError(f"B-spline cell size must be > 0, got {cell}")
        cells = np.maximum(1, np.ceil(ext / cell - 1e-9)).astype(np.int64)
        size = np.where(ext > 0, ext / cells, cell)
        if flat_axis is not None:
            cells[flat_axis] = 0
            size[flat_axis] = 1.0
        return BSplineGrid(tuple(lo.tolist()), tuple(size.tolist()), tuple(int(c) for c in cells))


@njit(cache=True, nogil=True)
def _axis(x, lo, h, n):
    """Base control index, weights (3,) and x-derivatives (3,) of eq. 1-2 along one axis (clamped)."""
    w = np.zeros(3)
    d = np.zeros(3)
    if n == 0:
        w[0] = 1.0
        return 0, w, d
    u = (x - lo) / h
    u = min(max(u, 0.0), float(n))
    j = min(int(u), n - 1)
    t = u - j
    w[0] = 0.5 * (1.0 - t) * (1.0 - t)
    w[1] = 0.5 * (-2.0 * t * t + 2.0 * t + 1.0)
    w[2] = 0.5 * t * t
    d[0] = -(1.0 - t) / h
    d[1] = (1.0 - 2.0 * t) / h
    d[2] = t / h
    return j, w, d


@njit(cache=True, nogil=True)
def _find(active, key):
    """Row of `key` in the sorted index array `active`, or -1 (a sparse level stores only some points)."""
    i = np.searchsorted(active, key)
    if i < active.shape[0] and active[i] == key:
        return i
    return -1


@njit(cache=True, nogil=True, parallel=True)
def _eval(points, lo, h, cells, shape, coeffs, active, sparse, grad, out, gout):
    D = coeffs.shape[1]
    for q in prange(points.shape[0]):
        jx, wx, dx = _axis(points[q, 0], lo[0], h[0], cells[0])
        jy, wy, dy = _axis(points[q, 1], lo[1], h[1], cells[1])
        jz, wz, dz = _axis(points[q, 2], lo[2], h[2], cells[2])
        for a in range(3 if cells[0] > 0 else 1):
            for b in range(3 if cells[1] > 0 else 1):
                for c in range(3 if cells[2] > 0 else 1):
                    key = ((jx + a) * shape[1] + (jy + b)) * shape[2] + (jz + c)
                    row = _find(active, key) if sparse else key
                    if row < 0:
                        continue
                    w = wx[a] * wy[b] * wz[c]
                    for k in range(D):
                        out[q, k] += w * coeffs[row, k]
                    if grad:
                        gx = dx[a] * wy[b] * wz[c]
                        gy = wx[a] * dy[b] * wz[c]
                        gz = wx[a] * wy[b] * dz[c]
                        for k in range(D):
                            v = coeffs[row, k]
                            gout[q, 0, k] += gx * v
                            gout[q, 1, k] += gy * v
                            gout[q, 2, k] += gz * v


def _run(grid: BSplineGrid, coeffs, points, active, grad: bool):
    p = np.ascontiguousarray(np.asarray(points, np.float64).reshape(-1, 3))
    c = np.asarray(coeffs)
    c = np.ascontiguousarray(c, np.float32 if c.dtype == np.float16 else None)   # half floats are storage only
    if c.ndim != 2:
        raise PrtkitError(f"B-spline coefficients must be (m, D), got shape {c.shape}")
    sparse = active is not None
    act = np.ascontiguousarray(np.asarray(active if sparse else np.zeros(0), np.int64))
    if (act.shape[0] if sparse else grid.n) != c.shape[0]:
        raise PrtkitError(f"{c.shape[0]} coefficient rows for {act.shape[0] if sparse else grid.n} control points")
    out = np.zeros((len(p), c.shape[1]))
    gout = np.zeros((len(p), 3, c.shape[1]) if grad else (1, 3, 1))
    lo, h, cells, shape = grid.arrays()
    _eval(p, lo, h, cells, shape, c, act, sparse, grad, out, gout)
    return out, gout


def evaluate(grid: BSplineGrid, coeffs, points, active=None) -> np.ndarray:
    """The spline sum_i c_i B_i(x) at `points` (clamped onto the grid's box).

    Parameters
    ----------
    grid : BSplineGrid
    coeffs : (m, D) float, one row per control point (m = grid.n), or per entry of `active`
    points : (q, 3) float
    active : (m,) int, sorted, optional
        Control-point indices of the rows of a sparse level (the others are 0).

    Returns
    -------
    (q, D) float64

    Examples
    --------
    >>> g = BSplineGrid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    >>> x = g.greville()[:, :1]                               # coefficients g_i reproduce f(x) = x
    >>> evaluate(g, x, [[0.3, 1.2, 1.9]]).round(12).tolist()
    [[0.3]]
    """
    return _run(grid, coeffs, points, active, False)[0]


def evaluate_gradient(grid: BSplineGrid, coeffs, points, active=None) -> tuple[np.ndarray, np.ndarray]:
    """Values (q, D) and analytic gradients (q, 3, D) float64 of the spline at `points` (eq. 2).

    Examples
    --------
    >>> g = BSplineGrid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    >>> gi = g.greville()
    >>> f, df = evaluate_gradient(g, gi[:, 1:2] ** 2 - 0.25, [[0.3, 1.2, 1.9]])   # f = y^2
    >>> round(float(f[0, 0]), 12), df[0, :, 0].round(12).tolist()
    (1.44, [0.0, 2.4, 0.0])
    """
    return _run(grid, coeffs, points, active, True)


@njit(cache=True, nogil=True, parallel=True)
def _design(points, lo, h, cells, shape, rows, cols, vals):
    k = 27
    for q in prange(points.shape[0]):
        jx, wx, _ = _axis(points[q, 0], lo[0], h[0], cells[0])
        jy, wy, _ = _axis(points[q, 1], lo[1], h[1], cells[1])
        jz, wz, _ = _axis(points[q, 2], lo[2], h[2], cells[2])
        e = q * k
        for a in range(3):
            for b in range(3):
                for c in range(3):
                    rows[e] = q
                    ok = (a == 0 or cells[0] > 0) and (b == 0 or cells[1] > 0) and (c == 0 or cells[2] > 0)
                    if ok:
                        cols[e] = ((jx + a) * shape[1] + (jy + b)) * shape[2] + (jz + c)
                        vals[e] = wx[a] * wy[b] * wz[c]
                    else:
                        cols[e] = 0
                        vals[e] = 0.0
                    e += 1


def design_matrix(grid: BSplineGrid, points) -> scipy.sparse.csr_matrix:
    """The sparse (q, grid.n) matrix A with A[p, i] = B_i(x_p) (27 non-zeros per row), for least squares.

    Examples
    --------
    >>> g = BSplineGrid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    >>> A = design_matrix(g, [[0.5, 0.5, 0.5]])
    >>> A.shape, round(float(A.sum()), 12), A.nnz
    ((1, 64), 1.0, 27)
    """
    p = np.ascontiguousarray(np.asarray(points, np.float64).reshape(-1, 3))
    m = len(p) * 27
    rows, cols, vals = np.empty(m, np.int64), np.empty(m, np.int64), np.empty(m)
    lo, h, cells, shape = grid.arrays()
    _design(p, lo, h, cells, shape, rows, cols, vals)
    A = scipy.sparse.csr_matrix((vals, (rows, cols)), shape=(len(p), grid.n))
    A.eliminate_zeros()
    return A
