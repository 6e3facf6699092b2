"""Find the sun's disk in a captured light probe, measure it, and cut it out (the talk's "sky minus sun").

The sun in an HDR capture is a few pixels thousands of times brighter than the sky. `find_sun` takes the
connected bright region around the brightest pixel (luminance above `threshold` times the peak, 8-connected on
the equirect grid, grown by one pixel for the glare fringe), fills it with the median colour of a ring of sky
around it, and keeps what was above the fill as the sun:

    E_sun = sum_{p in disk} (L_p - L_fill) dw_p,        s = normalise(sum_p lum(L_p - L_fill) dw_p d_p)   (1)

(E_sun: the disk's irradiance on a surface facing it, RGB; s: its direction). The cut probe plus a directional
light of irradiance E_sun along s carry the probe's light exactly (the energy moved is the energy taken), so
the split terms add up to the capture (docs/sky.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PrtkitError
from .envmap import equirect_directions, equirect_row_solid_angles
from .probe import Probe, _as_probe

__all__ = ["SunDisk", "find_sun", "remove_sun"]

_LUMA = np.array([0.2126, 0.7152, 0.0722])


@dataclass(frozen=True)
class SunDisk:
    """The sun found in a probe.

    Attributes
    ----------
    direction : (3,) float64 unit vector towards the sun (prtkit's world)
    irradiance : (3,) float64 RGB irradiance of the disk above the sky around it, eq. (1)
    solid_angle : float, steradians covered by the cut pixels
    mask : (H, W) bool, the cut pixels of the equirect probe
    fill : (3,) float64, the sky colour put in their place
    """

    direction: np.ndarray
    irradiance: np.ndarray
    solid_angle: float
    mask: np.ndarray
    fill: np.ndarray


def find_sun(probe, threshold: float = 0.02, ring: int = 4, min_contrast: float = 100.0) -> SunDisk:
    """Locate and measure the sun's disk of an equirect probe (module docstring).

    Parameters
    ----------
    probe : Probe or path (equirect; other layouts are resampled to 2:1 first)
    threshold : float
        Fraction of the peak luminance that bounds the disk.
    ring : int
        Width in pixels of the ring of sky whose median fills the disk.
    min_contrast : float
        The peak must be this many times the median luminance, else there is no sun to find (an overcast or
        indoor probe) and a PrtkitError says so.

    Examples
    --------
    >>> img = np.ones((64, 128, 3), np.float32); img[10, 40] = 5e4
    >>> sun = find_sun(Probe("equirect", img, "test"))
    >>> int(sun.mask.sum()) >= 1 and bool(sun.irradiance[0] > 0)
    True
    """
    from scipy import ndimage

    p = _as_probe(probe)
    img = p.pixels if p.layout == "equirect" else p.to_equirect(2 * p.pixels.shape[1], p.pixels.shape[1])
    img = np.asarray(img, dtype=np.float64)
    h, w = img.shape[:2]
    lum = img @ _LUMA
    peak = float(lum.max())
    if not np.isfinite(peak) or peak <= min_contrast * max(float(np.median(lum)), 1e-30):
        raise PrtkitError(f"{p.source}: no sun to cut out (the brightest pixel is not {min_contrast:g} times the "
                          "median: an overcast or indoor probe)")
    labels, _ = ndimage.label(lum > threshold * peak, structure=np.ones((3, 3)))
    mask = labels == labels[np.unravel_index(int(lum.argmax()), lum.shape)]
    mask = ndimage.binary_dilation(mask, iterations=1)
    around = ndimage.binary_dilation(mask, iterations=int(ring)) & ~mask
    fill = np.median(img[around], axis=0)
    dw = np.broadcast_to(equirect_row_solid_angles(w, h)[:, None], (h, w))
    excess = (img[mask] - fill) * dw[mask][:, None]
    d = equirect_directions(w, h)[mask]
    v = (excess @ _LUMA) @ d
    return SunDisk(v / np.linalg.norm(v), excess.sum(axis=0), float(dw[mask].sum()), mask, fill)


def remove_sun(probe, **kwargs) -> tuple[Probe, SunDisk]:
    """(the probe with its sun's disk filled by the sky around it, the SunDisk); kwargs as `find_sun`.

    Examples
    --------
    >>> img = np.ones((64, 128, 3), np.float32); img[10, 40] = 5e4
    >>> cut, sun = remove_sun(Probe("equirect", img, "test"))
    >>> float(cut.pixels.max())
    1.0
    """
    p = _as_probe(probe)
    sun = find_sun(p, **kwargs)
    img = p.pixels if p.layout == "equirect" else p.to_equirect(*sun.mask.shape[::-1])
    img = np.array(img, dtype=np.float32)
    img[sun.mask] = sun.fill
    return Probe("equirect", img, f"{p.source} (sun removed)"), sun
