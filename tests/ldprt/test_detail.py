"""Detail textures: texel LDPRT of a baked height field, shaded on its flat base, against the bake itself and
against normal mapping (prtkit.ldprt.detail)."""

import numpy as np
import pytest

from prtkit.ldprt.detail import bake_detail, bumps, height_field_mesh, normal_map_radiance, on_flat_base
from prtkit.ldprt.evaluate import radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.sh import zh_to_sh

ORDER = 4


def directional(elevation_deg, order=ORDER):
    """(order**2, 3) a soft white light from azimuth +X at the given elevation (Gaussian-windowed delta)."""
    e = np.radians(elevation_deg)
    z = np.exp(-0.5 * (np.arange(order) / 3.0) ** 2)
    return np.repeat(zh_to_sh(z, np.array([np.cos(e), np.sin(e), 0.0]))[:, None], 3, axis=1)


def bake_radiance(prt, L):
    """(n, 3) the bake's own exit radiance (the reference)."""
    t = prt.transfer.astype(np.float64)
    r = np.einsum("pcn,nc->pc", t, L[:, :t.shape[1]])
    return np.repeat(r, 3, axis=1) if t.shape[1] == 1 else r


def rel(a, ref):
    return float(np.sqrt(((a - ref) ** 2).sum() / (ref ** 2).sum()))


@pytest.fixture(scope="module")
def height():
    return bumps(33, count=6, radius=0.14, height=0.12, seed=1)


def test_height_field_mesh_faces_up():
    v, f, _ = height_field_mesh(np.zeros((3, 4)))
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    assert np.all(n[:, 1] > 0) and np.allclose(n[:, [0, 2]], 0)


def test_unshadowed_one_lobe_detail_texture_is_normal_mapping(height):
    """Without shadows the transfer is the clamped cosine about the bumped normal, one lobe represents it, and
    on the flat base it shades as a normal map does (reference: irradiance about the normal, computed apart)."""
    prt = bake_detail(height, 24, order=ORDER, rays=1024, mode="unshadowed", progress=False)
    detail = on_flat_base(fit_ldprt(prt, FitSettings(lobes=1)))
    for elev in (70, 35, 15):
        L = directional(elev)
        nm = normal_map_radiance(prt, L)
        assert rel(radiance(detail, L), nm) < 0.02, elev


def test_shadowed_detail_texture_beats_normal_mapping(height):
    """With the bumps' self-shadowing baked, the detail texture on the flat base stays near the bumpy surface's
    own shading for a low light, where the normal map (no shadows) is far off; shading on the flat base equals
    shading the lobes on the bumpy surface (the lobes keep their world directions)."""
    prt = bake_detail(height, 24, order=ORDER, rays=512, mode="shadowed", progress=False)
    model = fit_ldprt(prt, FitSettings(lobes=2, regularise=True))
    detail = on_flat_base(model)
    F = detail.frames()
    assert np.allclose(F[:, :, 2], [0.0, 1.0, 0.0], atol=1e-6)          # the flat base's normal
    for elev in (60, 20):
        L = directional(elev)
        ref = bake_radiance(prt, L)
        e_ld, e_nm = rel(radiance(detail, L), ref), rel(normal_map_radiance(prt, L), ref)
        # the same lobes, their axes rounded to half floats once more: 2^-11 relative
        assert np.abs(radiance(detail, L) - radiance(model, L)).max() < 2e-3 * np.abs(ref).max()
        assert e_ld < 0.5 * e_nm, (elev, e_ld, e_nm)
    assert e_nm > 0.05                                                    # the low light: shadows matter
