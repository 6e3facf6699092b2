"""Rendering an LDPRT model (.ldprt): a pose of its skin (`--animation NAME --time T`) or a sequence.

Each frame poses the mesh by linear blend skinning (`prtkit.ldprt.skinning`), turns the lobes with the posed
frames, shades the samples by full evaluation or by light-specialised tables (`prtkit.ldprt.evaluate`), traces
the posed mesh's primary rays (`View`) and tone maps with one exposure for the whole sequence.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .._util import progress
from ..errors import PrtkitError
from .renderer import View
from .tonemap import auto_exposure, to_uint8, tonemap

__all__ = ["posed", "ldprt_frame", "ldprt_sequence"]


def posed(model, animation: str | None, time: float):
    """(model with the posed mesh, posed sample frames) at `time` of `animation` (None: rest pose)."""
    if animation is None and model.skin is None:
        return model, model.frames()
    from ..ldprt.skinning import posed_frames

    F, v = posed_frames(model, animation, time)
    return replace(model, mesh_vertices=v.astype(np.float32)), F


def ldprt_frame(model, light, camera, animation=None, time: float = 0.0, method: str = "full",
                background=None, spp: int = 4, intensity: float = 1.0):
    """(rgb (H, W, 3) float32 linear, alpha (H, W)) of one posed frame."""
    from ..ldprt.evaluate import radiance

    m, F = posed(model, animation, time)
    rad = radiance(m, np.asarray(light) * intensity, F, method)
    view = View(m, camera, spp=spp)
    return view.shade(rad, background), view.alpha


def ldprt_sequence(model, light, camera, animation: str, n_frames: int, method: str = "full", background=None,
                   spp: int = 2, exposure=None, curve: str = "filmic", intensity: float = 1.0,
                   show_progress: bool = False):
    """uint8 frames (H, W, 3) of `n_frames` evenly spaced over the animation's duration (one exposure)."""
    if model.skin is None:
        raise PrtkitError("this .ldprt has no skin, so it has no animation to play")
    dur = model.skin.duration(animation)
    times = np.linspace(0.0, dur, int(n_frames), endpoint=False) if dur > 0 else np.zeros(int(n_frames))
    imgs = []
    bar = progress(len(times), "ldprt frames", "frame", disable=None if show_progress else True)
    for t in times:
        img, alpha = ldprt_frame(model, light, camera, animation, float(t), method, background, spp, intensity)
        imgs.append((img, alpha))
        bar.update(1)
    bar.close()
    if exposure is None:
        exposure = min(auto_exposure(i, a) for i, a in imgs if a.any())
    return [to_uint8(tonemap(i, exposure, curve)) for i, _ in imgs], exposure
