"""`prtkit.sh.jit`: the per-direction row kernels other layers compile into their own loops agree with the public
array functions, and no module outside `prtkit.sh` reaches into its private kernels."""

import ast
from pathlib import Path

import numba as nb
import numpy as np

from prtkit.sh import eval_sh, eval_sh_grad
from prtkit.sh.jit import legendre_tables, sh_grad_row, sh_row

SRC = Path(__file__).resolve().parents[2] / "src" / "prtkit"


@nb.njit
def _rows(d, order, pmm, sq, a, ab):
    n = order * order
    y = np.empty((d.shape[0], n))
    y2 = np.empty((d.shape[0], n))
    g = np.empty((d.shape[0], n, 3))
    bad = 0
    for i in range(d.shape[0]):
        bad += sh_row(d, i, order, pmm, sq, a, ab, y)
        sh_grad_row(d, i, order, pmm, sq, a, ab, y2, g)
    return y, y2, g, bad


def test_row_kernels_match_the_array_functions():
    d = np.random.default_rng(0).normal(size=(200, 3)) * 2.0          # not unit: the rows normalise
    for order in (1, 4, 9):
        y, y2, g, bad = _rows(d, order, *legendre_tables(order))
        yv, gv = eval_sh_grad(d, order)
        assert bad == 0
        assert np.array_equal(y, y2) and np.allclose(y, eval_sh(d, order), atol=1e-13, rtol=0)
        assert np.allclose(y2, yv, atol=1e-13, rtol=0) and np.allclose(g, gv, atol=1e-12, rtol=0)


def test_zero_direction_is_reported():
    y, _, _, bad = _rows(np.zeros((1, 3)), 3, *legendre_tables(3))
    assert bad == 1 and np.isnan(y).all()


def test_no_module_outside_sh_imports_its_private_kernels():
    offenders = []
    for path in SRC.rglob("*.py"):
        if path.parent.name == "sh" and path.parent.parent == SRC:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and "sh._kernels" in node.module:
                offenders.append(str(path.relative_to(SRC)))
            if isinstance(node, ast.ImportFrom) and node.module in ("sh", "prtkit.sh") and any(
                    a.name == "_kernels" for a in node.names):
                offenders.append(str(path.relative_to(SRC)))
    assert not offenders, offenders
