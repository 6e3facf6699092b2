"""Spherical harmonics: basis, quadrature, rotation, zonal harmonics, products and windowing.

Conventions (binding, docs/conventions.md): real orthonormal SH with the Condon-Shortley phase,
index l*l + l + m, order = number of bands, +Y up world frame, channels on the last axis.
"""

from .basis import MAX_ORDER, band_of, eval_sh, n_coeffs, normalize_directions, sh_index
from .quadrature import project_function, sphere_quadrature
from .zonal import clamped_cosine_zh, convolve, irradiance_from_radiance, lambertian_band_factors

__all__ = [
    "MAX_ORDER", "band_of", "eval_sh", "n_coeffs", "normalize_directions", "sh_index",
    "project_function", "sphere_quadrature",
    "clamped_cosine_zh", "convolve", "irradiance_from_radiance", "lambertian_band_factors",
]
