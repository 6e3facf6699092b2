"""The talk's sun split in the viewer's payload (docs/viewer.md "Sun split", docs/sky.md).

With the page's sun on, a probe's light is split three ways so that the sun is counted once
(prtkit.render.sunsplit, the CPU form of the same terms):

    L_out = PRT_all(probe minus sun)                    the shown set lit by `sunSplit.sh`
          + PRT_{k>=1}(sun as an SH directional light)  the "sunIndirect" set lit by `sunSplit.sunSh`
          + (rho / pi) E_sun max(n . s, 0) V(x, s)      three.js's DirectionalLight and its shadow map

For every probe the page offers, `sun_split` finds the sun's disk (prtkit.lighting.sundisk), cuts it out and
projects the rest as the probe itself is projected; the sun's direction, RGB irradiance E_sun and solid angle
set the DirectionalLight. `sun_indirect_set` is the bake's bounce parts (T - T_0: every bounce after the
first arrival) as one more transfer set, compressed like the shown set when the payload compresses.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import PrtkitError

__all__ = ["sun_split", "sun_indirect_transfer", "sun_sh_scale", "SUN_INDIRECT_SET"]

#: The id of the payload's set of the sun's indirect light (not in the set menu: the sun's checkbox shows it).
SUN_INDIRECT_SET = "sunIndirect"


def sun_split(probe, order: int, window: str = "auto", transfer=None) -> dict | None:
    """The page's split of a prtkit.lighting.Probe, or None when it has no sun to cut out.

    `transfer` (rows of the bake, prtkit.render.window_transfer) makes the 'auto' window of the cut sky the
    exit-radiance one, as for the whole probe (prtkit.lighting.relighting).

    Returns
    -------
    dict with "sh" ((order**2, 3) radiance SH of the probe minus its sun, windowed by `window` as the probe),
    "direction" ((3,) towards the sun), "irradiance" ((3,) RGB, eq. (1) of prtkit.lighting.sundisk),
    "solidAngle" (steradians of the cut disk) and "sunSh" ((order**2, 3) the sun as a directional light of
    radiance E_sun / pi, prtkit.lighting.analytic.directional_light, as prtkit.render.sunsplit.sun_indirect).

    Examples
    --------
    >>> from prtkit.lighting.probe import Probe
    >>> img = np.ones((64, 128, 3), np.float32); img[10, 40] = 5e4
    >>> s = sun_split(Probe("equirect", img, "test"), 2, window="none")
    >>> round(float(s["sh"][0][0] / 0.28209479 / np.pi), 3), bool(s["irradiance"][0] > 0)   # the cut sky: 1
    (4.0, True)
    >>> sun_split(Probe("equirect", np.ones((64, 128, 3), np.float32), "overcast"), 2) is None
    True
    """
    from ..lighting.analytic import directional_light
    from ..lighting.relighting import relighting_coeffs
    from ..lighting.sundisk import remove_sun

    try:
        cut, sun = remove_sun(probe)
    except PrtkitError:            # an overcast or indoor probe: the page's sun stays an added light
        return None
    return {"sh": np.asarray(relighting_coeffs(cut, order, window, transfer=transfer), dtype=float).tolist(),
            "direction": np.asarray(sun.direction, dtype=float).tolist(),
            "irradiance": np.asarray(sun.irradiance, dtype=float).tolist(),
            "solidAngle": float(sun.solid_angle),
            "sunSh": directional_light(sun.direction, np.asarray(sun.irradiance) / np.pi, order).tolist()}


def cut_to_order(split: dict | None, order: int) -> dict | None:
    """The manifest's copy of a probe's split with its SH cut to `order` bands."""
    if not split:
        return None
    n2 = order * order
    return {**split, "sh": np.asarray(split["sh"], dtype=float)[:n2].tolist(),
            "sunSh": np.asarray(split["sunSh"], dtype=float)[:n2].tolist()}


def sun_indirect_transfer(prt):
    """A PRTData whose transfer is the bake's bounces >= 1 (T - T_0), or None without bounce parts.

    Examples
    --------
    >>> from prtkit.io.prtfile import PRTData
    >>> T0 = np.ones((2, 1, 4), np.float32); T1 = 0.25 * T0
    >>> prt = PRTData(transfer=T0 + T1, order=2, sample_kind="points", positions=np.zeros((2, 3)),
    ...               normals=np.tile([0.0, 0, 1], (2, 1)), albedo=np.ones((2, 3)), bounces=np.stack([T0, T1]))
    >>> float(sun_indirect_transfer(prt).transfer.max())
    0.25
    """
    if prt.bounces is None or prt.bounces.shape[0] < 2:
        return None
    indirect = np.asarray(prt.transfer, dtype=np.float32) - np.asarray(prt.bounces[0], dtype=np.float32)
    return replace(prt, transfer=np.ascontiguousarray(indirect), bounces=None,
                   metadata={**prt.metadata, "part": "bounces >= 1 (the sun's indirect light)"})


def sun_sh_scale(order: int) -> float:
    """1 / S_N: a sun of irradiance E along s is the SH light c_lm = Y_lm(s) E / S_N (directional_light of
    radiance E / pi, S_N = sum_{l<N} A_l (2l + 1) / (4 pi)); the page's daylight sun (a new direction each
    minute) is made from it.

    Examples
    --------
    >>> round(sun_sh_scale(3), 6)              # 1 / (1 + 2 + 5/4) * 4
    0.941176
    """
    from ..lighting.analytic import directional_light

    return float(directional_light([0.0, 0.0, 1.0], 1.0 / np.pi, order)[0, 0] / np.sqrt(1.0 / (4.0 * np.pi)))
