"""Windowing: factor formulas, the minimum finder, and automatic deringing of a ringing bright cap."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.sh import (
    apply_window, auto_window, eval_sh, hanning_window, lanczos_window, project_function,
    reconstruction_minimum, window_coefficients,
)


def _cap(order, radius=0.25):
    """A small bright cap around +z, projected with a fine quadrature: rings negative when truncated."""
    return project_function(lambda d: (d[:, 2] > np.cos(radius)).astype(float), order, degree=240)


def test_factors_against_their_formulas():
    for order, width in [(4, None), (7, 5.5), (3, 10.0)]:
        w = order if width is None else width
        l = np.arange(order)
        hann = np.where(l < w, 0.5 * (1 + np.cos(np.pi * l / w)), 0)
        lanc = np.array([1.0] + [np.sin(np.pi * k / w) / (np.pi * k / w) if k < w else 0 for k in l[1:]])
        assert np.allclose(hanning_window(order, width), hann)
        assert np.allclose(lanczos_window(order, width), lanc)
    assert hanning_window(5, 2)[2:].tolist() == [0, 0, 0]


def test_apply_window_scales_each_band():
    c = np.arange(9.0)
    w = apply_window(c, [1.0, 0.5, 0.25])
    assert w.tolist() == [0, 0.5, 1.0, 1.5, 1.0, 1.25, 1.5, 1.75, 2.0]
    assert apply_window(np.ones((9, 2)), [1.0, 0.5, 0.25]).shape == (9, 2)


def test_reconstruction_minimum_matches_a_dense_brute_force():
    c = _cap(5)
    v, d = reconstruction_minimum(c)
    # independent brute force: a fine latitude-longitude grid
    th, ph = np.meshgrid(np.linspace(0, np.pi, 721), np.linspace(0, 2 * np.pi, 1441), indexing="ij")
    dirs = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(-1, 3)
    brute = (eval_sh(dirs, 5) @ c).min()
    assert brute - 1e-6 <= v <= brute + 1e-12
    assert np.isclose(np.linalg.norm(d), 1) and np.isclose(eval_sh(d, 5) @ c, v)
    vs, ds = reconstruction_minimum(np.stack([c, 2 * c], axis=1))
    assert vs.shape == (2,) and ds.shape == (2, 3) and np.isclose(vs[1], 2 * v)


def test_auto_window_removes_the_ringing_of_a_bright_cap():
    c = np.stack([_cap(4), 0.5 * _cap(4)], axis=1)
    w, info = window_coefficients(c, "auto")
    assert info["kind"] == "auto" and info["min_before"] < -1e-3
    assert info["min_after"] >= -1e-6 and isinstance(info["width"], float)
    # the result really is a Hanning window of the reported width, and a gentler one still rings
    assert np.allclose(w, apply_window(c, hanning_window(4, info["width"])))
    assert reconstruction_minimum(apply_window(c, hanning_window(4, info["width"] * 1.05)))[0].min() < 0


def test_auto_window_per_channel_and_no_op():
    c = np.stack([_cap(3), _cap(3, radius=0.9)], axis=1)
    w, widths = auto_window(c, per_channel=True)
    assert widths.shape == (2,) and widths[0] != widths[1]
    assert np.all(reconstruction_minimum(w)[0] >= -1e-6)
    smooth = np.zeros(9)
    smooth[0] = 1.0
    out, info = window_coefficients(smooth, "auto")
    assert info["width"] is None and np.array_equal(out, smooth)


def test_fixed_windows_report_min_before_and_after():
    c = _cap(6)
    for kind in ("hanning", "lanczos"):
        out, info = window_coefficients(c, kind, width=4.0)
        assert info["kind"] == kind and info["width"] == 4.0
        assert np.isclose(info["min_after"], reconstruction_minimum(out)[0])
    out, info = window_coefficients(c, "none")
    assert np.array_equal(out, c) and info["min_after"] == info["min_before"]


@pytest.mark.parametrize("kwargs, match", [
    ({"kind": "gauss"}, "kind"), ({"kind": "hanning", "width": 0}, "width"),
    ({"kind": "lanczos", "width": "3"}, "width"),
])
def test_bad_arguments_raise(kwargs, match):
    with pytest.raises(PrtkitError, match=match):
        window_coefficients(np.ones(9), **kwargs)
    with pytest.raises(PrtkitError, match="square"):
        window_coefficients(np.ones(8))


def test_exit_window_against_the_closed_form_width():
    """Light 1 + z-lobe seen by one sample with transfer (a, 0, -b, 0): e(W) = a - b h_1(W) >= 0 exactly when
    (1 + cos(pi / W)) / 2 <= a / b, so the gentlest width is W = pi / arccos(2 a / b - 1)."""
    from prtkit.sh import exit_window

    light = np.array([1.0, 0.0, 1.0, 0.0])
    for a, b in [(0.886, 1.023), (0.3, 1.0), (0.9, 1.0)]:
        T = np.array([[a, 0.0, -b, 0.0]])
        w, width = exit_window(light, T)
        assert width == pytest.approx(np.pi / np.arccos(2 * a / b - 1), rel=1e-5)
        assert (T @ w)[0] >= -2e-6 * a      # the tolerance, 1e-6 x the constant band's exit, + float32 sums
    # a sample that sees only the bright side needs no window; no rows at all neither
    w, width = exit_window(light, np.array([[0.886, 0.0, 1.023, 0.0]]))
    assert width == np.inf and np.array_equal(w, light)


def test_exit_window_mono_rows_light_every_channel_and_shapes_are_checked():
    from prtkit.sh import exit_window

    rng = np.random.default_rng(1)
    light = np.abs(_cap(4))[:, None] * [1.0, 0.5, 0.25] + rng.normal(0, 0.02, (16, 3))
    rows = rng.normal(0, 1, (200, 1, 16))
    rows[:, 0, 0] = 3.0
    a = exit_window(light, rows)
    b = exit_window(light, np.repeat(rows, 3, axis=1))
    c = exit_window(light, rows[:, 0, :])
    assert a[1] == b[1] == c[1] and np.isfinite(a[1])
    np.testing.assert_array_equal(a[0], b[0])
    with pytest.raises(PrtkitError, match="transfer of shape"):
        exit_window(light, rows[:, :, :9])
    with pytest.raises(PrtkitError, match="transfer of shape"):
        exit_window(light, np.zeros((5, 2, 16)))


def test_auto_without_a_transfer_is_the_reconstruction_criterion():
    c = _cap(6)
    w, info = window_coefficients(c, "auto")
    ref, widths = auto_window(c)
    np.testing.assert_array_equal(w, ref)
    assert info["width"] == widths[0]
    # with a transfer that sees the cap only from its bright side, nothing is windowed
    up = np.zeros((1, 36))
    up[0, 0] = 1.0
    w, info = window_coefficients(c, "auto", transfer=up)
    assert info["width"] is None and np.array_equal(w, c)
