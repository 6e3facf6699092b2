"""Fixtures for the lighting tests: band 0-2 real SH written out by hand (docs/conventions.md), independent of
prtkit.sh, and the direction an l = 1 lobe points to."""

import numpy as np
import pytest


def _sh9_by_hand(d):
    """(n, 9) real SH with the Condon-Shortley phase (DirectX XMSHEvalDirection), from the printed constants."""
    d = np.asarray(d, dtype=np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    return np.stack([
        np.full_like(x, 0.28209479177387814),
        -0.4886025119029199 * y,
        0.4886025119029199 * z,
        -0.4886025119029199 * x,
        1.0925484305920792 * x * y,
        -1.0925484305920792 * y * z,
        0.31539156525252005 * (3 * z * z - 1),
        -1.0925484305920792 * x * z,
        0.5462742152960396 * (x * x - y * y),
    ], axis=-1)


def _lobe_direction(c):
    """Direction the l = 1 part of coefficients (>= 4 rows, channel 0) points to: Y1 = 0.4886 (-y, z, -x)."""
    c = np.asarray(c)[:, 0] if np.ndim(c) == 2 else np.asarray(c)
    v = np.array([-c[3], -c[1], c[2]])
    return v / np.linalg.norm(v)


@pytest.fixture
def sh9_by_hand():
    return _sh9_by_hand


@pytest.fixture
def lobe_direction():
    return _lobe_direction
