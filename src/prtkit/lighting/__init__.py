"""Lighting: light probes (equirect, cube maps and crosses, Debevec angular maps) and analytic lights as SH.

All coefficients are radiance, shape (order**2, 3) float64, in prtkit's convention (real orthonormal SH with the
Condon-Shortley phase, +Y-up right-handed world; docs/conventions.md, docs/lighting.md).
"""

from .analytic import cone_light, directional_light, hemisphere_light, spherical_light
from .bundled import BUNDLED_PROBES, bundled_probe
from .conventions import from_rh2001, to_rh2001
from .probe import LAYOUTS, Probe, eval_sh_lighting, load_probe, project_probe, sh_minimum, sh_to_equirect

__all__ = [
    "cone_light", "directional_light", "hemisphere_light", "spherical_light",
    "BUNDLED_PROBES", "bundled_probe",
    "from_rh2001", "to_rh2001",
    "LAYOUTS", "Probe", "eval_sh_lighting", "load_probe", "project_probe", "sh_minimum", "sh_to_equirect",
]
