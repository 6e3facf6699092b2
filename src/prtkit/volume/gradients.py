"""SH gradients of volume samples (Annen et al. 2004, "Spherical harmonic gradients for mid-range illumination").

The spatial derivative of the transfer along a unit direction s, by central differences of the estimator with the
same rays (the pattern is shared, so the difference carries no independent noise):

    d T / d s (x)  ~=  (T(x + h s) - T(x - h s)) / (2 h)        error O(h^2) (tests/volume/test_gradients.py)

The talk: "using N gradient directions requires N times more work" (here 2N extra sample sets). `GRADIENT_AXES`
gives the directions for 1, 2 or 3 gradients: 1 is vertical (light changes most with height under a sky: floor
bounce, shadows of ceilings), 2 the horizontal plane (where characters walk), 3 all axes.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["GRADIENT_AXES", "gradient_directions", "central_difference_points", "central_difference"]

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


def central_difference_points(points, directions, step: float) -> np.ndarray:
    """(2 g n, 3): x + h s_a then x - h s_a for each direction a (in that order)."""
    p = np.asarray(points, np.float64)
    d = np.asarray(directions, np.float64)
    return np.concatenate([np.concatenate([p + step * s, p - step * s]) for s in d])


def central_difference(values: np.ndarray, n: int, g: int, step: float) -> np.ndarray:
    """(n, g, ...) derivatives from the (2 g n, ...) values at `central_difference_points`.

    Examples
    --------
    >>> x = np.array([[0.5, 0.0, 0.0]])
    >>> pts = central_difference_points(x, gradient_directions(1), 0.1)
    >>> central_difference(pts[:, 1] ** 2 + 3 * pts[:, 1], 1, 1, 0.1).round(12).tolist()   # d/dy (y^2 + 3y) at 0
    [[3.0]]
    """
    v = np.asarray(values).reshape((g, 2, n) + np.shape(values)[1:])
    return np.moveaxis((v[:, 0] - v[:, 1]) / (2.0 * step), 0, 1)
