"""Subsurface scattering transfer: the dipole diffusion model (Jensen, Marschner, Levoy, Hanrahan 2001) evaluated
hierarchically over irradiance samples (Jensen and Buhler 2002), as a pass of the baker (docs/subsurface.md).

    dipole.py      R_d(r), R_d(alpha', eta), Fresnel terms             (DipoleProfile)
    materials.py   sigma_a, sigma_s', eta per channel; Jensen's table  (Material, material_from_spec)
    octree.py      the octree of irradiance samples                    (build_octree)
    diffusion.py   brute-force and hierarchical exit sums              (diffuse_exit)
    surface.py     irradiance samples on a mesh; the pass              (SubsurfaceSettings, subsurface_pass)
    hook.py        how the baker calls it after each pass              (SubsurfaceTransport)
"""

from .dipole import DipoleProfile, total_diffuse_reflectance
from .hook import SubsurfaceTransport, subsurface_for
from .materials import MEASURED, MEASURED_RD, Material, material_from_spec, material_names
from .surface import SubsurfaceSettings, SubsurfaceSurface, subsurface_pass

__all__ = ["DipoleProfile", "total_diffuse_reflectance", "SubsurfaceTransport", "subsurface_for", "MEASURED",
           "MEASURED_RD", "Material", "material_from_spec", "material_names", "SubsurfaceSettings",
           "SubsurfaceSurface", "subsurface_pass"]
