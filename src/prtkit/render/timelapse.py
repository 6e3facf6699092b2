"""A time-lapse: the scene relit by the daylight of a light specification as the sun moves through a day.

Each frame re-evaluates the daylight terms of the specification for its time (the sun's position by NOAA's
algorithm, the Preetham sky projected to SH, the sun as an SH directional light; prtkit.render.lights) and
relights: one dot product per sample and the pixels' sparse product (`View.shade`); primary rays are traced once.
The exposure is fixed over the frames, so dawn is dark and noon bright, as a camera on a tripod sees it.
"""

from __future__ import annotations

import datetime as _dt

import numpy as np

from .._util import progress
from ..errors import PrtkitError
from ..lighting.sun import parse_time
from .lights import parse_light
from .source import radiance_of
from .tonemap import auto_exposure, to_uint8, tonemap

__all__ = ["parse_time_lapse", "time_lapse_frames"]


def parse_time_lapse(text: str) -> list[_dt.datetime]:
    """The frame times of 'START/END/N' (ISO 8601 times, naive = UTC; N >= 2 frames, START and END included).

    Examples
    --------
    >>> [t.hour for t in parse_time_lapse("2026-06-21T06:00/2026-06-21T18:00/3")]
    [6, 12, 18]
    """
    parts = str(text).split("/")
    if len(parts) != 3:
        raise PrtkitError(f"--time-lapse {text!r}: expected START/END/FRAMES, e.g. "
                          "2026-06-21T05:00/2026-06-21T21:00/33")
    t0, t1 = parse_time(parts[0], "--time-lapse start"), parse_time(parts[1], "--time-lapse end")
    try:
        n = int(parts[2])
    except ValueError:
        n = 0
    if not 2 <= n <= 3600:
        raise PrtkitError(f"--time-lapse {text!r}: FRAMES must be an integer in 2..3600")
    if t1 <= t0:
        raise PrtkitError(f"--time-lapse {text!r}: END must come after START")
    return [t0 + (t1 - t0) * (k / (n - 1)) for k in range(n)]


def time_lapse_frames(prt, view, spec: str, times, intensity: float = 1.0, bounce=None, exposure=None,
                      curve: str = "filmic", background: bool = True, sun_split: bool = False,
                      show_progress: bool = False):
    """(frames, exposure): tone-mapped uint8 frames (H, W, 3) of the specification's daylight at each time.

    Parameters
    ----------
    prt : PRTData or PRTCData; view : View of the camera over it
    spec : str, a light specification with at least one daylight term
    times : sequence of datetime
    exposure : float or None; None takes the auto exposure of the brightest frame (the lowest stops)
    background : bool, show the sky behind the object (else black)
    sun_split : bool, light the sun apart (prtkit.render.sunsplit: sharp ray-traced shadows)
    """
    if "daylight" not in spec.lower():
        raise PrtkitError("--time-lapse needs a daylight:... term in --light (docs/sky.md)")
    images = []
    bar = progress(len(times), "time-lapse", "frame", disable=None if show_progress else True)
    for t in times:
        if sun_split:
            from .sunsplit import split_image, split_light

            sky, s, E, environment = split_light(spec, prt.order, when=t)
            images.append(split_image(prt, view, sky, s, E, environment if background else None, intensity))
        else:
            light = parse_light(spec, prt.order, when=t)
            rad = radiance_of(prt, light.coeffs, intensity=intensity, bounce=bounce)
            env = light.environment if background else None
            if env is not None and intensity != 1.0:
                env = (lambda e: (lambda d: e(d) * np.float32(intensity)))(env)
            images.append(view.shade(rad, env))
        bar.update(1)
    bar.close()
    if exposure is None:    # the brightest frame's exposure; night frames (black) do not count
        mask = view.alpha if view.alpha.any() else None
        stops = [auto_exposure(im, mask) for im in images if np.any(im > 0)]
        exposure = min(stops) if stops else 0.0
    return [to_uint8(tonemap(im, exposure, curve)) for im in images], float(exposure)
