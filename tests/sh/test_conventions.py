"""Converters, each checked against the target's own published formula written out here from its source."""

import json

import numpy as np
import pytest
import sphericart

from prtkit.errors import PrtkitError
from prtkit.sh import (
    eval_sh, from_filament_irradiance, from_gltf_irradiance_coefficients, from_no_condon_shortley,
    from_threejs_sh3, from_unity_sh_l2, irradiance_from_radiance, project_function, reflect_sh,
    to_filament_irradiance, to_gltf_irradiance_coefficients, to_no_condon_shortley, to_threejs_sh3,
    to_unity_sh_l2,
)

RNG = np.random.default_rng(11)
L = RNG.normal(size=(9, 3)) * [1.0, 0.7, 0.4]
L[0] += 3.0
N = RNG.normal(size=(25, 3))
N /= np.linalg.norm(N, axis=1, keepdims=True)
E = eval_sh(N, 3) @ irradiance_from_radiance(L)          # prtkit irradiance at the normals, (25, 3)


def test_no_condon_shortley_against_sphericart():
    f = RNG.normal(size=36)
    values = eval_sh(N, 6) @ f
    assert np.abs(sphericart.SphericalHarmonics(5).compute(N) @ to_no_condon_shortley(f) - values).max() < 1e-12
    assert np.array_equal(from_no_condon_shortley(to_no_condon_shortley(f)), f)


def test_ramamoorthi_hanrahan_table_and_irradiance_formula(data_dir):
    rh = json.loads((data_dir / "ramamoorthi2001_sh9.json").read_text())
    t = rh["table_high_precision"]["grace_cathedral"]
    names = rh["coefficient_order"]
    Lrh = np.array([t[k] for k in names])                 # (9, 3), no-CS basis (their eq. 3)
    c1, c2, c3, c4, c5 = (rh["irradiance"]["constants"][k] for k in ("c1", "c2", "c3", "c4", "c5"))
    x, y, z = N.T[..., None]
    L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22 = Lrh
    ref = (c1 * L22 * (x * x - y * y) + c3 * L20 * z * z + c4 * L00 - c5 * L20
           + 2 * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z) + 2 * c2 * (L11 * x + L1m1 * y + L10 * z))
    ours = eval_sh(N, 3) @ irradiance_from_radiance(from_no_condon_shortley(Lrh))
    assert np.abs(ours - ref).max() < 1e-5 * np.abs(ref).max()      # the c_i are given to 6 digits


def test_threejs_get_at_and_get_irradiance_at():
    a = np.array(to_threejs_sh3(L))
    assert a.shape == (27,)
    co = a.reshape(9, 3)                                  # fromArray: coefficient i at 3i .. 3i+2
    x, y, z = N.T[..., None]
    # SphericalHarmonics3.getAt (radiance)
    get_at = (co[0] * 0.282095 + co[1] * 0.488603 * y + co[2] * 0.488603 * z + co[3] * 0.488603 * x
              + co[4] * 1.092548 * x * y + co[5] * 1.092548 * y * z + co[6] * 0.315392 * (3 * z * z - 1)
              + co[7] * 1.092548 * x * z + co[8] * 0.546274 * (x * x - y * y))
    assert np.abs(get_at - eval_sh(N, 3) @ L).max() < 1e-5
    # SphericalHarmonics3.getIrradianceAt
    irr = (co[0] * 0.886227 + co[1] * 2 * 0.511664 * y + co[2] * 2 * 0.511664 * z + co[3] * 2 * 0.511664 * x
           + co[4] * 2 * 0.429043 * x * y + co[5] * 2 * 0.429043 * y * z + co[6] * (0.743125 * z * z - 0.247708)
           + co[7] * 2 * 0.429043 * x * z + co[8] * 0.429043 * (x * x - y * y))
    assert np.abs(irr - E).max() < 1e-5 * np.abs(E).max()
    assert np.allclose(from_threejs_sh3(a), L)


def test_filament_prescaled_shader_formula():
    sh = to_filament_irradiance(L)
    x, y, z = N.T[..., None]
    # Irradiance_SphericalHarmonics (light_indirect.fs) / CubemapSH::renderPreScaledSH3Bands
    c = (sh[0] + sh[1] * y + sh[2] * z + sh[3] * x + sh[4] * y * x + sh[5] * y * z
         + sh[6] * (3 * z * z - 1) + sh[7] * z * x + sh[8] * (x * x - y * y))
    assert np.abs(c - E / np.pi).max() < 1e-12
    # cmgen's own constants: SH * A_l (computeTruncatedCosSh) then * A[i] / pi (preprocessSHForShader)
    sp = np.sqrt(np.pi)
    A = np.array([1 / (2 * sp), -np.sqrt(3) / (2 * sp), np.sqrt(3) / (2 * sp), -np.sqrt(3) / (2 * sp),
                  np.sqrt(15) / (2 * sp), -np.sqrt(15) / (2 * sp), np.sqrt(5) / (4 * sp), -np.sqrt(15) / (2 * sp),
                  np.sqrt(15) / (4 * sp)])
    band = np.array([np.pi] + [2 * np.pi / 3] * 3 + [np.pi / 4] * 5)
    assert np.allclose(sh, L * band[:, None] * A[:, None] / np.pi)
    assert np.allclose(from_filament_irradiance(sh), L)


def test_unity_shade_sh9():
    sh = to_unity_sh_l2(L)                               # sh[rgb, i]
    assert sh.shape == (3, 9)
    # GetShaderConstantsFromNormalizedSH (unity_SHAr..SHC), then ShadeSH9
    sha = np.stack([np.array([sh[c, 3], sh[c, 1], sh[c, 2], sh[c, 0] - sh[c, 6]]) for c in range(3)])
    shb = np.stack([np.array([sh[c, 4], sh[c, 5], sh[c, 6] * 3, sh[c, 7]]) for c in range(3)])
    shc = sh[:, 8]
    n4 = np.concatenate([N, np.ones((len(N), 1))], axis=1)
    vb = N[:, [0, 1, 2, 2]] * N[:, [1, 2, 2, 0]]          # normal.xyzz * normal.yzzx
    vc = N[:, 0] ** 2 - N[:, 1] ** 2
    shade = n4 @ sha.T + vb @ shb.T + vc[:, None] * shc[None, :]
    assert np.abs(shade - E / np.pi).max() < 1e-12
    # kNormalizationConstants fC0..fC4 (Stupid SH Tricks, SetSHEMapConstants) on unit-coefficient inputs
    sp = np.sqrt(np.pi)
    fC = [1 / (2 * sp), -np.sqrt(3) / (3 * sp), np.sqrt(3) / (3 * sp), -np.sqrt(3) / (3 * sp),
          np.sqrt(15) / (8 * sp), -np.sqrt(15) / (8 * sp), np.sqrt(5) / (16 * sp), -np.sqrt(15) / (8 * sp),
          np.sqrt(15) / (16 * sp)]
    assert np.allclose(to_unity_sh_l2(np.ones(9))[0], fC)
    assert np.allclose(from_unity_sh_l2(sh), L)
    assert np.allclose(from_unity_sh_l2(to_unity_sh_l2(L, mirror="x"), mirror="x"), L)


def test_gltf_irradiance_coefficients_with_babylon_basis():
    e = np.array(to_gltf_irradiance_coefficients(L))
    assert e.shape == (9, 3)
    # Babylon.js sphericalPolynomial.ts: SH3ylmBasisConstants * SH3ylmBasisTrigonometricTerms
    k = [np.sqrt(1 / (4 * np.pi)), -np.sqrt(3 / (4 * np.pi)), np.sqrt(3 / (4 * np.pi)), -np.sqrt(3 / (4 * np.pi)),
         np.sqrt(15 / (4 * np.pi)), -np.sqrt(15 / (4 * np.pi)), np.sqrt(5 / (16 * np.pi)),
         -np.sqrt(15 / (4 * np.pi)), np.sqrt(15 / (16 * np.pi))]
    x, y, z = N.T
    trig = np.stack([np.ones_like(x), y, z, x, x * y, y * z, 3 * z * z - 1, x * z, x * x - y * y], axis=1)
    assert np.abs((trig * k) @ e - E).max() < 1e-12
    assert np.allclose(from_gltf_irradiance_coefficients(e), L)


@pytest.mark.parametrize("axis, mirror", [("x", [-1, 1, 1]), ("y", [1, -1, 1]), ("z", [1, 1, -1])])
def test_reflect_sh_against_projection(axis, mirror):
    f = RNG.normal(size=25)
    ref = project_function(lambda d: eval_sh(d * mirror, 5) @ f, 5)
    assert np.abs(reflect_sh(f, axis) - ref).max() < 1e-12


def test_padding_grey_input_and_bad_input():
    a = to_filament_irradiance(np.array([1.0, 0.0, 0.0, 0.0]))   # order 2 grey: padded, copied to RGB
    assert a.shape == (9, 3) and np.allclose(a[:, 0], a[:, 2]) and np.all(a[4:] == 0)
    with pytest.raises(PrtkitError, match=r"\(n, 3\)"):
        to_unity_sh_l2(np.ones((9, 4)))
    with pytest.raises(PrtkitError, match="27"):
        from_threejs_sh3(np.ones(26))
    with pytest.raises(PrtkitError, match="mirror"):
        reflect_sh(np.ones(9), "w")
    with pytest.raises(PrtkitError, match="NaN"):
        to_gltf_irradiance_coefficients(np.full((9, 3), np.nan))
