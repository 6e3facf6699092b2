"""Relighting and the CPU renderer.

    relight     exit radiance = transfer . (rotated, scaled) SH lighting, per channel and per bounce
    source      .prt / .prtc loading by the file's header, and exit radiance for either
    lights      light specifications (probe, coefficient file, analytic lights) -> SH + background
    camera      pinhole camera: look-at, orbit, auto-framing
    renderer    primary visibility by ray casting, barycentric / bilinear-texel interpolation
    background  environment lookups for rays that miss (equirect, SH)
    tonemap     exposure, sRGB, filmic (ACES fitted), 8-bit
    output      PNG / EXR writers and labelled panels
    turntable   the lighting turning around the object, as GIF / WebP
"""

from .camera import Camera, look_at, orbit
from .relight import exit_radiance, prepare_light, rotation_matrix
from .renderer import View, render
from .tonemap import aces_fitted, auto_exposure, srgb_encode, tonemap, to_uint8

__all__ = ["Camera", "look_at", "orbit", "exit_radiance", "prepare_light", "rotation_matrix", "View", "render",
           "aces_fitted", "auto_exposure", "srgb_encode", "tonemap", "to_uint8"]
