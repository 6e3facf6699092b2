"""Spherical harmonics: basis, quadrature, rotation, zonal harmonics, products, windowing and converters.

Conventions (binding, docs/conventions.md): real orthonormal SH with the Condon-Shortley phase,
index l*l + l + m, order = number of bands, +Y up world frame, channels on the last axis,
rotation by R gives the coefficients of f(R^T d).
"""

from .basis import MAX_ORDER, band_of, eval_sh, eval_sh_grad, n_coeffs, normalize_directions, sh_index
from .conventions import (
    from_filament_irradiance, from_gltf_irradiance_coefficients, from_no_condon_shortley, from_threejs_sh3,
    from_unity_sh_l2, reflect_sh, to_filament_irradiance, to_gltf_irradiance_coefficients, to_no_condon_shortley,
    to_threejs_sh3, to_unity_sh_l2,
)
from .product import gaunt_table, product_matrix, sh_add, sh_dot, sh_product, sh_scale
from .quadrature import project_function, sphere_quadrature
from .rotation import euler_to_matrix, rotate_sh, rotate_sh_batch, rotate_sh_z, sh_rotation_matrix
from .windowing import (
    apply_window, auto_window, exit_window, hanning_window, lanczos_window, reconstruction_minimum,
    window_coefficients,
)
from .zonal import (
    clamped_cosine_zh, convolve, irradiance_from_radiance, lambertian_band_factors, project_zonal, zh_to_sh,
)

__all__ = [
    "MAX_ORDER", "band_of", "eval_sh", "eval_sh_grad", "n_coeffs", "normalize_directions", "sh_index",
    "project_function", "sphere_quadrature",
    "clamped_cosine_zh", "convolve", "irradiance_from_radiance", "lambertian_band_factors", "project_zonal",
    "zh_to_sh",
    "sh_rotation_matrix", "rotate_sh", "rotate_sh_batch", "rotate_sh_z", "euler_to_matrix",
    "gaunt_table", "sh_product", "product_matrix", "sh_dot", "sh_add", "sh_scale",
    "hanning_window", "lanczos_window", "apply_window", "reconstruction_minimum", "auto_window", "exit_window",
    "window_coefficients",
    "to_no_condon_shortley", "from_no_condon_shortley", "reflect_sh", "to_threejs_sh3", "from_threejs_sh3",
    "to_filament_irradiance", "from_filament_irradiance", "to_unity_sh_l2", "from_unity_sh_l2",
    "to_gltf_irradiance_coefficients", "from_gltf_irradiance_coefficients",
]
