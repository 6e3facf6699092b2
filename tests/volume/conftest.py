"""Small analytic scenes for the volume tests."""

import numpy as np
import pytest

from prtkit.bake.exitance import exit_transfer
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import disk_mesh

#: The red floor disk: albedo, radius.
DISK_ALBEDO = (0.8, 0.3, 0.2)
DISK_RADIUS = 1.0


@pytest.fixture(scope="session")
def disk_exitance():
    """A red disk of radius 1 at y = 0 facing +Y, shadowed bake of order 3 (its exit radiance is rho E(up) / pi)."""
    v, f, _ = disk_mesh(DISK_RADIUS, 128, facing=1.0)
    disk = object_from_arrays("disk", v, f, albedo=DISK_ALBEDO)
    return exit_transfer(Scene([disk]), mode="shadowed", order=3, rays=256, progress=False)


def sky_coeffs(order=3):
    """A non-constant sky (n_in = 3), RGB: (9, 3)."""
    rng = np.random.default_rng(3)
    l = rng.normal(0, 0.3, (order * order, 3))
    l[0] = 2.0
    return l
