"""A lighting turntable: the lighting turns about the up axis (yaw 0..360) while camera and object stay put.

Each frame turns the light by R(yaw) (rotate_sh, docs/conventions.md) and relights: one (n, c, order**2) dot
product per sample and one sparse product for the pixels (`View.shade`); primary rays are traced once.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from .._util import atomic_path, progress
from ..errors import PrtkitError
from .background import rotated
from .relight import rotation_matrix
from .source import radiance_of
from .tonemap import to_uint8, tonemap

__all__ = ["ANIMATION_SUFFIXES", "turntable_frames", "save_animation"]

ANIMATION_SUFFIXES = (".gif", ".webp")


def turntable_frames(prt, view, light, n_frames: int = 36, environment=None, rotation=None, intensity=1.0,
                     bounce=None, exposure: float = 0.0, curve: str = "srgb", show_progress: bool = False):
    """Tone-mapped uint8 frames (H, W, 3) of the light turning once around +Y.

    Parameters
    ----------
    prt : PRTData or PRTCData; view : View of the camera over it
    light : (m, 3) SH radiance; environment : callable background (turned with the light) or None (black)
    n_frames : int, >= 1; frame k turns the light by yaw 360 k / n_frames degrees after `rotation`
    rotation, intensity, bounce : as in `exit_radiance`
    exposure, curve : tone mapping (fixed over the frames, so brightness changes are the light's)
    """
    n_frames = int(n_frames)
    if not 1 <= n_frames <= 3600:
        raise PrtkitError(f"turntable frames must be 1..3600, got {n_frames}")
    R0 = rotation_matrix(rotation)
    R0 = np.eye(3) if R0 is None else R0
    frames = []
    bar = progress(n_frames, "turntable", "frame", disable=None if show_progress else True)
    for k in range(n_frames):
        R = rotation_matrix((360.0 * k / n_frames, 0.0, 0.0)) @ R0
        rad = radiance_of(prt, light, rotation=R, intensity=intensity, bounce=bounce, eye=view.camera.eye)
        env = None if environment is None else rotated(environment, R)
        if env is not None and intensity != 1.0:
            env = (lambda e: (lambda d: e(d) * np.float32(intensity)))(env)
        frames.append(to_uint8(tonemap(view.shade(rad, env), exposure, curve)))
        bar.update(1)
    bar.close()
    return frames


def save_animation(path, frames, fps: float = 15.0) -> Path:
    """Write uint8 frames as an endlessly looping animated GIF (adaptive palette per frame) or WebP."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in ANIMATION_SUFFIXES:
        raise PrtkitError(f"{path}: an animation must end in .gif or .webp (got {suffix or 'no suffix'!r})")
    if not frames:
        raise PrtkitError("no frames to write")
    ims = [Image.fromarray(np.asarray(f, dtype=np.uint8)[..., :3]) for f in frames]
    duration = int(round(1000.0 / fps))
    with atomic_path(path) as tmp:
        if suffix == ".gif":
            pal = [im.quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.FLOYDSTEINBERG)
                   for im in ims]
            pal[0].save(tmp, format="GIF", save_all=True, append_images=pal[1:], duration=duration, loop=0,
                        optimize=False, disposal=1)
        else:
            ims[0].save(tmp, format="WEBP", save_all=True, append_images=ims[1:], duration=duration, loop=0,
                        quality=80, method=4)
    return path
