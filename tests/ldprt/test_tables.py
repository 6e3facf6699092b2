"""The light-specialised tables' CPU path: bands 0-1 in closed form, packed texel rows (prtkit.ldprt.evaluate)."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.ldprt.evaluate import (LANES, analytic_bands, cube_tables, latlong_tables, pack_tables, shade_full,
                                   shade_tables)
from prtkit.sh import eval_sh


BOUND = {"latlong": 1.2e-3, "cube": 1.5e-3}     # measured 6.2e-4 and 7.4e-4


def _random(n, N, order, seed=0):
    rng = np.random.default_rng(seed)
    ax = rng.normal(size=(n, N, 3))
    ax /= np.linalg.norm(ax, axis=-1, keepdims=True)
    light = rng.normal(size=(order * order, 3))
    return ax, rng.normal(size=(n, N, 3, order)), light


def test_analytic_bands_are_the_lit_band_sums():
    """f_0 = s_0 Y_00 L_00 and f_1(d) = s_1 sum_m Y_1m(d) L_1m (eq. 9) from the SH basis itself (eval_sh)."""
    _, _, L = _random(1, 1, 3, seed=1)
    d = np.random.default_rng(2).normal(size=(200, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    Y = eval_sh(d, 2)
    c0, V = analytic_bands(L)
    assert np.allclose(c0, np.sqrt(4 * np.pi) * Y[0, 0] * L[0], rtol=1e-13)
    assert np.allclose(d @ V.T, np.sqrt(4 * np.pi / 3) * Y[:, 1:4] @ L[1:4], atol=1e-13)


@pytest.mark.parametrize("kind", ["latlong", "cube"])
def test_tables_shade_bands_0_1_exactly_and_never_read_them(kind):
    """Lobes with z_l = 0 for l >= 2 shade exactly as full evaluation (no table error left), and the tables' own
    bands 0-1 are not read (overwritten, nothing changes); bands 2.. are (zeroed, the result moves)."""
    order = 6
    ax, zh, L = _random(3000, 3, order)
    tab = latlong_tables(L, order) if kind == "latlong" else cube_tables(L, order)
    low = zh.copy()
    low[..., 2:] = 0.0
    assert np.allclose(shade_tables(ax, low, tab, L), shade_full(ax, low, L), rtol=0, atol=1e-12 * np.abs(zh).max())
    ref = shade_tables(ax, zh, tab, L)
    poisoned = tab.copy()
    poisoned[..., :2, :] = 1e6
    assert np.array_equal(shade_tables(ax, zh, poisoned, L), ref)
    poisoned[..., 2:, :] = 0.0
    assert np.abs(shade_tables(ax, zh, poisoned, L) - ref).max() > 0.1 * np.abs(ref).max()
    # and the whole sum stays near full evaluation: the tables' error, for lobes of equal weight in every band (the
    # hardest case) under white noise light whose bands fall off as 2^-l (bound: twice the measured value)
    lit = L * 0.5 ** np.floor(np.sqrt(np.arange(order * order)))[:, None]
    tab = latlong_tables(lit, order) if kind == "latlong" else cube_tables(lit, order)
    full = shade_full(ax, zh, lit)
    err = np.sqrt(((shade_tables(ax, zh, tab, lit) - full) ** 2).sum() / (full ** 2).sum())
    print(f"{kind}: relative RMS {err:.2e}")
    assert err < BOUND[kind]


@pytest.mark.parametrize("order", [3, 6, 8])
def test_packed_rows_hold_bands_2_up_channel_major_on_cache_lines(order):
    tab = latlong_tables(_random(1, 1, order)[2], order, 16, 8)
    P = pack_tables(tab)
    nb = order - 2
    assert P.dtype == np.float32 and P.shape == (16 * 8, -(-3 * nb // LANES) * LANES)
    assert P.__array_interface__["data"][0] % 64 == 0
    rows = tab.reshape(-1, order, 3)
    for ch in range(3):
        assert np.array_equal(P[:, ch * nb:(ch + 1) * nb], rows[:, 2:, ch])
    assert not P[:, 3 * nb:].any()
