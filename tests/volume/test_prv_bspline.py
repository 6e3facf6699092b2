"""Quadratic B-spline levels of the PRV (prtkit.volume.prv.bspline): exact reproduction of polynomials up to
degree 2 (Marsden's identity, independent of any fit), analytic gradients, C1 continuity across cell faces."""

import numpy as np
import pytest

from prtkit.volume import probe_grid
from prtkit.volume.prv import BSplineGrid, design_matrix, evaluate, evaluate_gradient

GRID = BSplineGrid((-1.0, 0.5, 2.0), (0.4, 0.25, 0.5), (5, 4, 3))


def _inside(n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(GRID.lo, GRID.hi, (n, 3))


def _marsden(grid, powers):
    """Coefficients that make the spline equal x^a y^b z^c (a, b, c <= 2): per axis 1 -> 1, x -> g,
    x^2 -> g^2 - h^2 / 4 (de Boor's blossoms of the uniform quadratic B-spline), multiplied over the axes."""
    g = grid.greville()
    c = np.ones(len(g))
    for ax, p in enumerate(powers):
        h = grid.cell[ax]
        c *= [np.ones(len(g)), g[:, ax], g[:, ax] ** 2 - h * h / 4][p]
    return c[:, None]


@pytest.mark.parametrize("powers", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (2, 0, 0), (0, 2, 0), (0, 0, 2),
                                    (1, 1, 0), (1, 0, 1), (0, 1, 1), (2, 1, 0), (1, 1, 1)])
def test_polynomials_up_to_degree_2_per_axis_are_reproduced_exactly(powers):
    p = _inside(500)
    f, df = evaluate_gradient(GRID, _marsden(GRID, powers), p)
    exact = np.prod(p ** np.array(powers), axis=1)
    assert np.max(np.abs(f[:, 0] - exact)) < 1e-12
    for ax in range(3):   # and the analytic gradient is the polynomial's derivative
        dp = np.array(powers)
        if dp[ax] == 0:
            d_exact = np.zeros(len(p))
        else:
            d_exact = dp[ax] * np.prod(p ** (dp - np.eye(3, dtype=int)[ax]), axis=1)
        assert np.max(np.abs(df[:, ax, 0] - d_exact)) < 1e-11


def test_a_cubic_is_not_reproduced():
    """The check can fail: x^3 is beyond the basis, whatever coefficients Marsden's recipe suggests."""
    p = _inside(200)
    g = GRID.greville()
    f = evaluate(GRID, (g[:, :1] ** 3), p)
    assert np.max(np.abs(f[:, 0] - p[:, 0] ** 3)) > 1e-3


def test_gradient_matches_central_differences():
    rng = np.random.default_rng(2)
    c = rng.normal(size=(GRID.n, 4))
    p = _inside(300, 3)
    _, g = evaluate_gradient(GRID, c, p)
    e = 1e-6
    for ax in range(3):
        d = np.zeros(3)
        d[ax] = e
        fd = (evaluate(GRID, c, p + d) - evaluate(GRID, c, p - d)) / (2 * e)
        assert np.max(np.abs(fd - g[:, ax])) < 1e-6 * max(1.0, np.abs(g).max())


def _face_points(grid, axis, n, seed):
    rng = np.random.default_rng(seed)
    p = rng.uniform(grid.lo, grid.hi, (n, 3))
    k = rng.integers(1, grid.cells[axis], n)                 # interior faces
    p[:, axis] = grid.lo[axis] + k * grid.cell[axis]
    return p


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_c1_continuity_across_cell_faces(axis):
    """Values and gradients agree on both sides of every interior face (jumps shrink with the offset e, so
    they are O(e), not O(1)); the second derivative does jump (C1, not C2)."""
    rng = np.random.default_rng(axis)
    c = rng.normal(size=(GRID.n, 3))
    p = _face_points(GRID, axis, 300, axis + 10)
    d = np.zeros(3)
    jumps = []
    for e in (1e-5, 1e-7):
        d[axis] = e
        fa, ga = evaluate_gradient(GRID, c, p + d)
        fb, gb = evaluate_gradient(GRID, c, p - d)
        jumps.append((np.abs(fa - fb).max(), np.abs(ga - gb).max()))
    scale = np.abs(c).max() / min(GRID.cell)
    assert jumps[1][0] < 1e-5 * scale and jumps[1][1] < 1e-4 * scale
    assert jumps[1][1] < 0.05 * jumps[0][1]                   # the gradient jump is O(e)
    d[axis] = 1e-7
    _, ga = evaluate_gradient(GRID, c, p + d)
    _, ga2 = evaluate_gradient(GRID, c, p + 2 * d)
    _, gb = evaluate_gradient(GRID, c, p - d)
    _, gb2 = evaluate_gradient(GRID, c, p - 2 * d)
    second = np.abs((ga2 - ga) - (gb - gb2)).max() / 1e-7     # one-sided second derivatives differ
    assert second > 1e-2 * scale / min(GRID.cell)


def test_trilinear_gradient_jumps_across_faces():
    """The measure that finds the spline C1 finds trilinear interpolation only C0 (a negative control)."""
    g = probe_grid([[0, 0, 0], [2, 2, 2]], spacing=0.5)
    vals = np.random.default_rng(1).normal(size=g.n)

    def f(q):
        i, w = g.corners(q)
        return (w * vals[i]).sum(axis=1)

    p = np.random.default_rng(2).uniform(0.1, 1.9, (200, 3))
    p[:, 0] = 1.0
    e = 1e-7
    d = np.array([e, 0, 0])
    right = (f(p + 2 * d) - f(p + d)) / e
    left = (f(p - d) - f(p - 2 * d)) / e
    assert np.abs(right - left).max() > 0.1


def test_flat_axis_ignores_that_coordinate():
    g = BSplineGrid((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (3, 0, 3))
    assert g.shape == (5, 1, 5)
    c = np.random.default_rng(0).normal(size=(g.n, 2))
    p = np.array([[1.3, -5.0, 0.7], [1.3, 9.0, 0.7]])
    f, df = evaluate_gradient(g, c, p)
    assert np.allclose(f[0], f[1]) and np.all(df[:, 1] == 0)


def test_sparse_rows_equal_the_dense_level_with_zeros():
    rng = np.random.default_rng(4)
    active = np.sort(rng.choice(GRID.n, 40, replace=False))
    rows = rng.normal(size=(40, 5))
    dense = np.zeros((GRID.n, 5))
    dense[active] = rows
    p = _inside(300, 5)
    assert np.allclose(evaluate(GRID, rows, p, active), evaluate(GRID, dense, p))
    A = design_matrix(GRID, p)                                # the fit's matrix is the same spline
    assert np.allclose(A @ dense, evaluate(GRID, dense, p))


def test_points_outside_are_clamped_onto_the_box():
    c = np.random.default_rng(6).normal(size=(GRID.n, 1))
    inside = np.array([GRID.lo]) + 1e-12
    assert np.allclose(evaluate(GRID, c, np.array([GRID.lo]) - 5.0), evaluate(GRID, c, inside))
