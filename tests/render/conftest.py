"""Fixtures for the render tests: PRT data built from closed-form transfer, independent of the baker.

An unshadowed diffuse surface of albedo rho with normal n has transfer T_i = (rho / pi) A_l Y_i(n)
(Ramamoorthi & Hanrahan 2001: irradiance E(n) = sum_lm A_l L_lm Y_lm(n), exit radiance = rho E / pi).
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.io.prtfile import PRTData
from prtkit.sh import band_of, eval_sh, lambertian_band_factors


def unshadowed_transfer(normals, albedo, order):
    """(n, 3, order**2) float32 closed-form unshadowed diffuse transfer, albedo applied."""
    a = lambertian_band_factors(order)[band_of(order)]
    y = eval_sh(np.asarray(normals, dtype=np.float64), order) * a / np.pi
    return (np.asarray(albedo, dtype=np.float64)[:, :, None] * y[:, None, :]).astype(np.float32)


def sphere_prt(order=3, subdivisions=4, radius=1.0, albedo=(0.8, 0.6, 0.4), center=(0.0, 0.0, 0.0)):
    """A vertex bake of an icosphere with closed-form unshadowed transfer."""
    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    v = np.asarray(m.vertices) + np.asarray(center)
    n = np.asarray(m.vertices) / radius
    alb = np.tile(np.asarray(albedo, dtype=np.float32), (len(v), 1))
    return PRTData(
        transfer=unshadowed_transfer(n, alb, order), order=order, sample_kind="vertices",
        positions=v.astype(np.float32), normals=n.astype(np.float32), albedo=alb, albedo_applied=True,
        mesh_vertices=v.astype(np.float32), mesh_faces=np.asarray(m.faces, dtype=np.int32),
        metadata={"mode": "unshadowed", "note": "closed-form test transfer"},
    )


@pytest.fixture
def sphere():
    return sphere_prt()


@pytest.fixture
def closed_form():
    """The closed-form builders above (test modules are not importable under --import-mode=importlib)."""
    import types

    return types.SimpleNamespace(unshadowed_transfer=unshadowed_transfer, sphere_prt=sphere_prt)
