"""SH gradients of volume samples (Annen et al. 2004, "Spherical harmonic gradients for mid-range illumination").

The spatial derivative of the transfer along a unit direction s, by central differences of the estimator with the
same rays (common random numbers: the pattern is shared, so the difference is the derivative of one estimator,
not the difference of two independent noisy ones):

    d T / d s (x)  ~=  (T(x + h s) - T(x - h s)) / (2 h)        error O(h^2) (tests/volume/test_gradients.py)

What noise remains comes from whole rays that flip between hit and miss at silhouettes within the step, about
1 / (R^(3/4) h); the stencil may cast more rays than the probes (`VolumeSettings.gradient_rays`).

A stencil must not cross a surface: x - h s behind a floor the probe hovers over differences two different
spaces. `stencil_steps` shortens h per probe and direction to half the free distance along +-s (one-sided where
the probe sits on a surface).

The talk: "using N gradient directions requires N times more work" (here 2N extra sample sets). `GRADIENT_AXES`
gives the directions for 1, 2 or 3 gradients: 1 is vertical (light changes most with height under a sky: floor
bounce, shadows of ceilings), 2 the horizontal plane (where characters walk), 3 all axes.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["GRADIENT_AXES", "gradient_directions", "stencil_steps", "central_difference_points",
           "central_difference"]

#: A stencil point stays within this fraction of the free distance to the nearest surface along +-s.
STENCIL_CLEARANCE = 0.5

GRADIENT_AXES = {1: ((0.0, 1.0, 0.0),), 2: ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
                 3: ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))}


def gradient_directions(count: int) -> np.ndarray:
    """(count, 3) float64 unit directions of `count` in {1, 2, 3} gradients.

    Examples
    --------
    >>> gradient_directions(2).tolist()
    [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    if count not in GRADIENT_AXES:
        raise PrtkitError(f"gradients must be 0, 1, 2 or 3, got {count}")
    return np.array(GRADIENT_AXES[count], np.float64)


def stencil_steps(caster, points, directions, step: float) -> np.ndarray:
    """(2, n, g) float64 steps of the stencil x + h+ s, x - h- s: `step`, shortened so that both points stay on the
    probe's side of every surface.

    Symmetric while it can be (second order): h+ = h- = min(step, c f+, c f-), with f+-, the distance to the
    first surface along +-s and c = STENCIL_CLEARANCE. Where that would fall below step / 16 (a probe on a
    surface, or squeezed against one), each side takes its own min(step, c f+-): a one-sided difference into
    the free side, first order but no longer noise-dominated (and 0 where both sides are blocked). A probe
    exactly on a surface has no side (its rays start on the plane and miss it) and keeps `step`.

    Parameters
    ----------
    caster : prtkit.scene.raycast.RayCaster or None (nothing to cross: every step is `step`)
    points : (n, 3) float, directions : (g, 3) float unit vectors, step : float

    Examples
    --------
    >>> from prtkit.scene.raycast import RayCaster
    >>> floor = RayCaster([[-1, 0, -1], [1, 0, -1], [0, 0, 1]], [[0, 2, 1]])
    >>> stencil_steps(floor, [[0.0, 0.05, 0.0]], gradient_directions(3), 0.1).round(6).tolist()   # 0.05 above
    [[[0.1, 0.025, 0.1]], [[0.1, 0.025, 0.1]]]
    >>> stencil_steps(floor, [[0.0, 0.005, 0.0]], gradient_directions(1), 0.1).round(6).tolist()  # one-sided
    [[[0.1]], [[0.0025]]]
    """
    p = np.asarray(points, np.float64).reshape(-1, 3)
    d = np.asarray(directions, np.float64).reshape(-1, 3)
    h = np.full((2, len(p), len(d)), float(step))
    if caster is None or len(p) == 0:
        return h
    both = np.concatenate([d, -d])                                              # (2g, 3): +s then -s
    o = np.repeat(p, len(both), axis=0)
    t = caster.intersect(o, np.tile(both, (len(p), 1)), tmax=step / STENCIL_CLEARANCE)
    free = np.where(t.hit, t.t, np.inf).reshape(len(p), 2, len(d)).transpose(1, 0, 2)  # (2, n, g)
    side = np.minimum(h, STENCIL_CLEARANCE * free)
    sym = side.min(axis=0)
    return np.where(sym >= step / 16, sym, side)


def central_difference_points(points, directions, step) -> np.ndarray:
    """(2 g n, 3): x + h+ s_a then x - h- s_a for each direction a (in that order).

    `step` is a float, or (2, n, g) from `stencil_steps` (h+ then h-)."""
    p = np.asarray(points, np.float64)
    d = np.asarray(directions, np.float64)
    h = np.broadcast_to(np.asarray(step, np.float64), (2, len(p), len(d)))
    return np.concatenate([np.concatenate([p + h[0, :, a:a + 1] * s, p - h[1, :, a:a + 1] * s])
                           for a, s in enumerate(d)])


def central_difference(values: np.ndarray, n: int, g: int, step) -> np.ndarray:
    """(n, g, ...) derivatives (f(x + h+ s) - f(x - h- s)) / (h+ + h-) from the (2 g n, ...) values at
    `central_difference_points` (same `step`).

    Examples
    --------
    >>> x = np.array([[0.5, 0.0, 0.0]])
    >>> pts = central_difference_points(x, gradient_directions(1), 0.1)
    >>> central_difference(pts[:, 1] ** 2 + 3 * pts[:, 1], 1, 1, 0.1).round(12).tolist()   # d/dy (y^2 + 3y) at 0
    [[3.0]]
    """
    v = np.asarray(values).reshape((g, 2, n) + np.shape(values)[1:])
    h = np.broadcast_to(np.asarray(step, np.float64), (2, n, g)).sum(axis=0)             # h+ + h-, (n, g)
    h = np.where(h > 0, h, np.inf).T.reshape((g, n) + (1,) * (v.ndim - 3))    # both sides blocked: 0
    return np.moveaxis((v[:, 0] - v[:, 1]) / h, 0, 1)
