"""A probe that becomes lighting: projected to SH and, by default, windowed against ringing (docs/lighting.md,
"Windowing for relighting").

A probe with a strong small source (the sun, a window) truncated at order 6 rings: its SH reconstruction goes
negative in places, and relighting shows it as saturated stains of the complementary colour. Every command that
turns a probe into lighting (render, view, export, demo) goes through `relighting_coeffs`, whose default window
is 'auto': the gentlest Hanning window (prtkit.sh.windowing) under which what is shown stays non-negative. A
probe that does not ring is left as it is; `--window none` opts out. Two criteria:

- the transfer being relit is known (render, view, export, demo): the *exit-radiance criterion*
  (`prtkit.sh.windowing.exit_window`), every relit sample and channel >= -1e-6 x the largest. Exit radiance is
  the integral of T(w) L(w) with T >= 0, so a light whose reconstruction dips below zero where the samples see
  little of it needs no window; real probes keep their bands >= 2.
- it is not (`prtkit sh project`, a probe dropped in the page): the reconstruction criterion
  (`prtkit.sh.windowing.auto_window`), the light itself non-negative in every direction. Much stronger: for
  Uffizi and Grace it keeps only band 0 and about half of band 1.
"""

from __future__ import annotations

import re

import numpy as np

from ..errors import PrtkitError
from .probe import project_probe

__all__ = ["RELIGHT_WINDOW", "parse_window", "relighting_coeffs"]

#: Window applied where a probe becomes lighting, unless the user says otherwise.
RELIGHT_WINDOW = "auto"


def parse_window(spec: str, option: str = "--window") -> tuple[str, float | None]:
    """(kind, width) of a window specification: auto | none | hanning[:W] | lanczos[:W] (W in bands, > 0).

    Examples
    --------
    >>> parse_window("auto"), parse_window("hanning:5.5")
    (('auto', None), ('hanning', 5.5))
    """
    m = re.fullmatch(r"\s*(auto|none|hanning|lanczos)\s*(?::\s*([^\s]+))?\s*", str(spec).lower())
    if not m or (m.group(2) is not None and m.group(1) in ("auto", "none")):
        raise PrtkitError(f"{option} {spec!r}: expected auto, none, hanning:W or lanczos:W")
    width = None
    if m.group(2) is not None:
        try:
            width = float(m.group(2))
        except ValueError:
            width = float("nan")
        if not np.isfinite(width) or width <= 0:
            raise PrtkitError(f"{option} {spec!r}: the width W must be a number of bands > 0")
    return m.group(1), width


def relighting_coeffs(probe, order: int, window: str = RELIGHT_WINDOW, transfer=None,
                      rotations=None) -> np.ndarray:
    """(order**2, 3) float64 radiance SH of a probe for relighting, windowed by `window` (`parse_window`).

    Parameters
    ----------
    probe : Probe, str or Path
    order : int
    window : str
        auto | none | hanning:W | lanczos:W.
    transfer : (n, order**2) or (n, c, order**2) array_like, optional
        Transfer rows of what will be relit (all samples or a random subset; prtkit.render.window_transfer makes
        them from a bake). With it 'auto' uses the exit-radiance criterion, without it the reconstruction
        criterion (module docstring).
    rotations : sequence of (3, 3), optional
        With `transfer`: every rotation the light will be shown turned by (default: as it is).

    Examples
    --------
    >>> from prtkit.lighting import bundled_probe
    >>> from prtkit.lighting.probe import sh_minimum
    >>> raw = relighting_coeffs(bundled_probe("grace"), 6, window="none")
    >>> bool(sh_minimum(raw).min() < 0), bool(sh_minimum(relighting_coeffs(bundled_probe("grace"), 6)).min() >= -1e-6)
    (True, True)
    """
    kind, width = parse_window(window)
    if kind == "auto" and transfer is not None:
        from ..sh.windowing import exit_window

        return exit_window(project_probe(probe, order), transfer, rotations)[0]
    return project_probe(probe, order, window=kind, window_width=width)
