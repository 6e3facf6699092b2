"""Converters between prtkit's SH convention and other libraries' and engines' (docs/conventions.md, sec. 9).

prtkit: real orthonormal SH with the Condon-Shortley phase, index l*l + l + m, radiance coefficients, channels
last ((n, 3) for RGB), functions of the world direction (x, y, z) of a right-handed +Y-up frame (glTF's).

The engine formats below hold 3 bands (9 coefficients): longer inputs are truncated to 9, shorter ones
zero-padded. A single-channel input (n,) is treated as grey and copied to R, G and B.

| target | basis | holds | layout |
|---|---|---|---|
| no-CS real SH (R&H 2001, three.js, sphericart) | Y without (-1)^m | as given | as given |
| three.js `SphericalHarmonics3` (`LightProbe.sh`) | no-CS, world xyz | radiance L_lm | 27 floats [c0.rgb, c1.rgb, ..] |
| Filament `IndirectLight.Builder::irradiance(3, sh)` | polynomial | E_lm K_lm / pi | (9, 3) |
| Unity `SphericalHarmonicsL2` (indexer sh[rgb, i]) | polynomial | E_lm K_lm / pi | (3, 9) |
| glTF `EXT_lights_image_based.irradianceCoefficients` | CS (as prtkit) | E_lm = A_l L_lm | (9, 3) |

E_lm = A_l L_lm is irradiance (A_l = pi, 2pi/3, pi/4), K_lm the signed constant of Y_lm's polynomial
(0.2820948, -0.4886025, 0.4886025, -0.4886025, 1.0925484, -1.0925484, 0.3153916, -1.0925484, 0.5462742); the
"polynomial" formats are evaluated in their shaders as
    s0 + s1 y + s2 z + s3 x + s4 x y + s5 y z + s6 (3 z^2 - 1) + s7 x z + s8 (x^2 - y^2) = E(n) / pi,
the radiance leaving a white Lambertian surface with normal n.
"""

from __future__ import annotations

from math import isqrt

import numpy as np

from ..errors import PrtkitError
from .basis import band_of, check_order
from .zonal import lambertian_band_factors

__all__ = [
    "cs_phase", "to_no_condon_shortley", "from_no_condon_shortley", "reflect_sh", "POLY_CONSTANTS",
    "to_threejs_sh3", "from_threejs_sh3", "to_filament_irradiance", "from_filament_irradiance",
    "to_unity_sh_l2", "from_unity_sh_l2", "to_gltf_irradiance_coefficients", "from_gltf_irradiance_coefficients",
]

#: K_lm: Y_i(d) = K_i * poly_i(d) with poly = (1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2) (sec. 2).
POLY_CONSTANTS = np.array([
    0.5 / np.sqrt(np.pi),
    -np.sqrt(3.0) / (2.0 * np.sqrt(np.pi)), np.sqrt(3.0) / (2.0 * np.sqrt(np.pi)),
    -np.sqrt(3.0) / (2.0 * np.sqrt(np.pi)),
    np.sqrt(15.0) / (2.0 * np.sqrt(np.pi)), -np.sqrt(15.0) / (2.0 * np.sqrt(np.pi)),
    np.sqrt(5.0) / (4.0 * np.sqrt(np.pi)), -np.sqrt(15.0) / (2.0 * np.sqrt(np.pi)),
    np.sqrt(15.0) / (4.0 * np.sqrt(np.pi)),
])
POLY_CONSTANTS.flags.writeable = False


def _m_of(order: int) -> np.ndarray:
    """(order**2,) int64: the degree m of every coefficient index."""
    l = band_of(order)
    return np.arange(order * order) - l * l - l


def cs_phase(order: int) -> np.ndarray:
    """(order**2,) float64 (-1)^m: the Condon-Shortley sign of each coefficient.

    Examples
    --------
    >>> cs_phase(2).tolist()
    [1.0, -1.0, 1.0, -1.0]
    """
    return np.where(_m_of(check_order(order)) % 2 == 0, 1.0, -1.0)


def _sh_axis_order(c: np.ndarray, axis: int) -> tuple[int, int]:
    if c.ndim == 0 or not -c.ndim <= axis < c.ndim:
        raise PrtkitError(f"axis {axis} is out of range for coefficients of shape {c.shape}")
    ax = axis % c.ndim
    order = isqrt(c.shape[ax])
    if order < 1 or order * order != c.shape[ax]:
        raise PrtkitError(f"coefficients have {c.shape[ax]} entries along the SH axis, not a square number")
    return ax, check_order(order, name="order of coeffs")


def _scale_along(c: np.ndarray, ax: int, s: np.ndarray) -> np.ndarray:
    shape = [1] * c.ndim
    shape[ax] = s.size
    return c * s.reshape(shape)


def to_no_condon_shortley(coeffs, axis: int = 0) -> np.ndarray:
    """Coefficients for the real SH basis without the Condon-Shortley phase: multiply by (-1)^m.

    That basis (all constants positive: Y11 = +0.4886 x) is used by Ramamoorthi & Hanrahan 2001 (and their
    published tables), three.js SphericalHarmonics3 and sphericart. The map is its own inverse.

    Examples
    --------
    >>> to_no_condon_shortley([1.0, 2.0, 3.0, 4.0]).tolist()
    [1.0, -2.0, 3.0, -4.0]
    """
    c = np.asarray(coeffs, dtype=np.float64)
    ax, order = _sh_axis_order(c, axis)
    return _scale_along(c, ax, cs_phase(order))


def from_no_condon_shortley(coeffs, axis: int = 0) -> np.ndarray:
    """Inverse of `to_no_condon_shortley` (the same sign flip)."""
    return to_no_condon_shortley(coeffs, axis)


def reflect_sh(coeffs, axis: str, sh_axis: int = 0) -> np.ndarray:
    """Coefficients of g(d) = f(M d) with M the mirror that negates world axis 'x', 'y' or 'z'.

    Mirrors are not rotations (det -1), so they cannot go through rotate_sh; they are needed when a target
    uses a left-handed frame (Unity; Babylon.js by default). With C_m + i S_m = (x + i y)^m and P~_lm(z) of
    parity l - m (sec. 2):  x -> -x multiplies m >= 0 terms by (-1)^m and m < 0 terms by (-1)^(m+1);
    y -> -y multiplies m < 0 terms by -1;  z -> -z multiplies by (-1)^(l+m).

    Examples
    --------
    >>> reflect_sh([1.0, 1.0, 1.0, 1.0], "x").tolist()   # Y11 ~ x flips, Y1-1 ~ y and Y10 ~ z do not
    [1.0, 1.0, 1.0, -1.0]
    """
    c = np.asarray(coeffs, dtype=np.float64)
    ax, order = _sh_axis_order(c, sh_axis)
    m = _m_of(order)
    l = band_of(order)
    if axis == "x":
        s = np.where(m >= 0, (-1.0) ** np.abs(m), (-1.0) ** (np.abs(m) + 1))
    elif axis == "y":
        s = np.where(m < 0, -1.0, 1.0)
    elif axis == "z":
        s = (-1.0) ** (l + np.abs(m))
    else:
        raise PrtkitError(f"mirror axis must be 'x', 'y' or 'z', got {axis!r}")
    return _scale_along(c, ax, s)


def _rgb9(coeffs, name: str = "coeffs") -> np.ndarray:
    """(9, 3) float64 from (n,) or (n, 3) radiance coefficients (truncated / zero-padded to 3 bands)."""
    c = np.asarray(coeffs, dtype=np.float64)
    if c.ndim == 1:
        c = np.repeat(c[:, None], 3, axis=1)
    if c.ndim != 2 or c.shape[1] != 3:
        raise PrtkitError(f"{name} must have shape (n,) or (n, 3) with the SH axis first, got {c.shape}")
    order = isqrt(c.shape[0])
    if order < 1 or order * order != c.shape[0]:
        raise PrtkitError(f"{name} has {c.shape[0]} coefficients, which is not a square number")
    if not np.all(np.isfinite(c)):
        raise PrtkitError(f"{name} contain NaN or infinite values")
    out = np.zeros((9, 3))
    k = min(9, c.shape[0])
    out[:k] = c[:k]
    return out


def _irradiance9(L: np.ndarray) -> np.ndarray:
    return L * lambertian_band_factors(3)[band_of(3)][:, None]


def _radiance9(E: np.ndarray) -> np.ndarray:
    return E / lambertian_band_factors(3)[band_of(3)][:, None]


def to_threejs_sh3(coeffs) -> list[float]:
    """three.js `SphericalHarmonics3.fromArray` / `LightProbe` input: 27 floats.

    three.js (src/math/SphericalHarmonics3.js, `getBasisAt`) uses the no-CS basis with positive constants on
    the world normal (x, y, z), +Y up, right-handed: the same frame as prtkit, so only the (-1)^m sign
    changes. It stores radiance (`getIrradianceAt` applies the R&H factors itself). `toArray` is
    coefficient-major: [c0.r, c0.g, c0.b, c1.r, ...]. Note: `LightProbeGenerator.fromCubeTexture` mirrors x
    to match how three.js displays CubeTextures; coefficients built from world directions need no mirror.

    Examples
    --------
    >>> a = to_threejs_sh3(np.eye(9, 3))
    >>> a[:6], a[9:12]
    ([1.0, 0.0, 0.0, -0.0, -1.0, -0.0], [-0.0, -0.0, -0.0])
    """
    L = _rgb9(coeffs)
    return (L * cs_phase(3)[:, None]).ravel().tolist()


def from_threejs_sh3(a) -> np.ndarray:
    """(9, 3) float64 prtkit radiance coefficients from three.js `SphericalHarmonics3.toArray()` (27 floats)."""
    v = np.asarray(a, dtype=np.float64)
    if v.size != 27:
        raise PrtkitError(f"a three.js SphericalHarmonics3 array has 27 floats, got shape {v.shape}")
    return v.reshape(9, 3) * cs_phase(3)[:, None]


def to_filament_irradiance(coeffs) -> np.ndarray:
    """(9, 3) float64 pre-scaled SH for Filament `IndirectLight::Builder::irradiance(3, sh)`.

    Filament's cmgen (libs/ibl/src/CubemapSH.cpp) projects with the Condon-Shortley basis, multiplies band l
    by A_l (`computeTruncatedCosSh`: pi, 2pi/3, pi/4) and, in `preprocessSHForShader`, by the signed
    polynomial constants K_i and the Lambertian 1/pi; the shader (`Irradiance_SphericalHarmonics`) then sums
    sh[0] + sh[1] y + sh[2] z + sh[3] x + sh[4] y x + sh[5] y z + sh[6] (3 z^2 - 1) + sh[7] z x
    + sh[8] (x^2 - y^2) = E(n) / pi. Filament's world is right-handed +Y up, as prtkit's.

    Examples
    --------
    >>> L = np.zeros((9, 3)); L[0] = np.sqrt(4 * np.pi)   # constant radiance 1
    >>> to_filament_irradiance(L)[0].round(12).tolist()   # E / pi = 1 everywhere
    [1.0, 1.0, 1.0]
    """
    return _irradiance9(_rgb9(coeffs)) * POLY_CONSTANTS[:, None] / np.pi


def from_filament_irradiance(sh) -> np.ndarray:
    """(9, 3) prtkit radiance coefficients from Filament pre-scaled irradiance SH (9, 3) (exact inverse)."""
    s = np.asarray(sh, dtype=np.float64)
    if s.shape != (9, 3):
        raise PrtkitError(f"Filament irradiance SH must have shape (9, 3), got {s.shape}")
    return _radiance9(s * np.pi / POLY_CONSTANTS[:, None])


def to_unity_sh_l2(coeffs, mirror: str | None = None) -> np.ndarray:
    """(3, 9) float64 values for Unity `SphericalHarmonicsL2` (indexer sh[rgb, coefficient]).

    Unity stores the coefficients pre-multiplied by `SphericalHarmonicsL2::kNormalizationConstants`
    = {fC0, -fC1, fC1, -fC1, fC2, -fC2, fC3, -fC2, fC4} with fC0 = 1/(2 sqrt(pi)), fC1 = sqrt(3)/(3 sqrt(pi)),
    fC2 = sqrt(15)/(8 sqrt(pi)), fC3 = sqrt(5)/(16 sqrt(pi)), fC4 = fC2 / 2 (Sloan, "Stupid SH Tricks",
    SetSHEMapConstants), i.e. K_i A_l / pi: the same numbers as Filament's, laid out [rgb][9]. `ShadeSH9`
    (via unity_SHAr/SHBr/SHC) then returns E(n) / pi. Unity's world is left-handed (+Y up, +Z forward): pass
    mirror='x' for scenes brought in by UnityGLTF (which negates x), or 'z' for a z-flipping importer.

    Examples
    --------
    >>> L = np.zeros((9, 3)); L[0] = np.sqrt(4 * np.pi)
    >>> to_unity_sh_l2(L)[:, 0].round(12).tolist()      # AddAmbientLight(white) gives sh[c, 0] = 1
    [1.0, 1.0, 1.0]
    """
    L = _rgb9(coeffs)
    if mirror is not None:
        L = reflect_sh(L, mirror)
    return (_irradiance9(L) * POLY_CONSTANTS[:, None] / np.pi).T.copy()


def from_unity_sh_l2(sh, mirror: str | None = None) -> np.ndarray:
    """(9, 3) prtkit radiance coefficients from Unity `SphericalHarmonicsL2` values (3, 9) (exact inverse)."""
    s = np.asarray(sh, dtype=np.float64)
    if s.shape != (3, 9):
        raise PrtkitError(f"Unity SphericalHarmonicsL2 values must have shape (3, 9), got {s.shape}")
    L = _radiance9(s.T * np.pi / POLY_CONSTANTS[:, None])
    return L if mirror is None else reflect_sh(L, mirror)


def to_gltf_irradiance_coefficients(coeffs) -> list[list[float]]:
    """`EXT_lights_image_based` `irradianceCoefficients`: 9 x 3 irradiance SH coefficients E_lm = A_l L_lm.

    The extension (KhronosGroup/glTF, extensions/2.0/Vendor/EXT_lights_image_based) asks for "spherical
    harmonic coefficients for irradiance up to l=2, a 9x3 array", citing Ramamoorthi-Hanrahan. Its reference
    loader, Babylon.js (`EXT_lights_image_based.ts`), reads them with `SphericalHarmonics.FromArray`, whose
    basis (`SH3ylmBasisConstants`) includes the Condon-Shortley phase as prtkit does, then divides by pi
    (`convertIrradianceToLambertianRadiance`). The coefficients are in glTF's frame (+Y up, right-handed).

    Examples
    --------
    >>> L = np.zeros((9, 3)); L[0] = np.sqrt(4 * np.pi)
    >>> round(to_gltf_irradiance_coefficients(L)[0][0], 6)   # pi * sqrt(4 pi)
    11.136656
    """
    return _irradiance9(_rgb9(coeffs)).tolist()


def from_gltf_irradiance_coefficients(a) -> np.ndarray:
    """(9, 3) prtkit radiance coefficients from `irradianceCoefficients` (9 x 3): L_lm = E_lm / A_l."""
    e = np.asarray(a, dtype=np.float64)
    if e.shape != (9, 3):
        raise PrtkitError(f"irradianceCoefficients must be a 9 x 3 array, got shape {e.shape}")
    return _radiance9(e)
