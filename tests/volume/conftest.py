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


def _quad(name, corner, e1, e2, albedo=0.6):
    """A rectangle corner + a e1 + b e2 (a, b in [0, 1]) facing e1 x e2, split into a 4 x 4 grid."""
    a, b = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5), indexing="ij")
    v = np.asarray(corner) + a.reshape(-1, 1) * np.asarray(e1) + b.reshape(-1, 1) * np.asarray(e2)
    i = (np.arange(4)[:, None] * 5 + np.arange(4)[None, :]).ravel()
    f = np.concatenate([np.stack([i, i + 5, i + 6], -1), np.stack([i, i + 6, i + 1], -1)])
    return object_from_arrays(name, v, f, albedo=albedo, orient="keep")


#: Thickness of the wall between the rooms (thinner than every probe spacing the tests use).
WALL = 0.05


def two_rooms_scene():
    """A lit room (x < 0, open to the sky above) beside a closed dark room (x > 0); the rooms are 2 x 2 x 2 and
    share a solid wall of thickness WALL at x = 0. The planes overlap by 0.05 at the edges so the dark room is
    light-tight."""
    from prtkit.scene.shapes import box_mesh

    e = 0.05
    objs = []
    for side, x0 in (("lit", -2 - e), ("dark", 0.0)):  # floor and side walls split at the middle wall, so the
        # surface cache never interpolates across it (its cells are wider than the wall)
        objs += [_quad(f"floor_{side}", (x0, 0, 1 + e), (2 + e, 0, 0), (0, 0, -2 - 2 * e)),
                 _quad(f"north_{side}", (x0, -e, -1), (2 + e, 0, 0), (0, 2 + 2 * e, 0)),
                 _quad(f"south_{side}", (x0, -e, 1), (0, 2 + 2 * e, 0), (2 + e, 0, 0))]
    objs += [
        _quad("dark_ceiling", (-e, 2, -1 - e), (2 + 2 * e, 0, 0), (0, 0, 2 + 2 * e)),
        _quad("wall_west", (-2, -e, -1 - e), (0, 2 + 2 * e, 0), (0, 0, 2 + 2 * e)),
        _quad("wall_east", (2, -e, -1 - e), (0, 0, 2 + 2 * e), (0, 2 + 2 * e, 0)),
    ]
    # walls overlap the ceiling by e: a wall ending flush with it leaks sky light into its top-edge samples,
    # whose upward rays start on the ceiling's plane; the overlap costs a surface-cache cell that straddles the
    # ceiling (dark-room probes read up to 0.05% of the sky's DC, against 0 exactly)
    v, f, _ = box_mesh((WALL, 2 + 2 * e, 2 + 2 * e), 4)
    objs.append(object_from_arrays("middle_wall", v + [0, 1, 0], f, albedo=0.6, orient="keep"))
    return Scene(objs)


@pytest.fixture(scope="session")
def rooms_exitance():
    """The two rooms, interreflected (1 bounce), order 3."""
    return exit_transfer(two_rooms_scene(), mode="interreflected", bounces=1, order=3, rays=128, progress=False)
