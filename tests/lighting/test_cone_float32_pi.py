"""`cone_light` accepts pi stored as float32 (3.1415927 > pi), as DirectXSH's XMSHEvalConeLight does."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting import cone_light


def test_float32_pi_is_the_whole_sphere():
    r32 = float(np.float32(np.pi))
    assert r32 > np.pi
    whole = cone_light([0, 1, 0], r32, 1.0, 3, normalization="none")
    expected = np.zeros((9, 3))
    expected[0] = 2.0 * np.sqrt(np.pi)      # radiance 1 everywhere: c00 = 4 pi * Y00 = 2 sqrt(pi)
    np.testing.assert_allclose(whole, expected, atol=1e-12)


def test_clearly_above_pi_is_refused():
    with pytest.raises(PrtkitError, match="between 0 and pi"):
        cone_light([0, 1, 0], np.pi + 1e-4, 1.0, 3)
