"""Mid-range local lights (Annen et al. 2004): a small spherical light near an object, projected once at the
object's centre plus its SH gradient, extrapolated to the vertices.

For a sphere light of radius a at P, the incident radiance at x is the cap of half-angle asin(a / |P - x|)
about (P - x) / |P - x| (prtkit.lighting.spherical_light), an SH function L(x). Per vertex v:

    exact:     L(v)
    centre:    L(c)                                  error O(r / d)
    gradient:  L(c) + sum_a (dL/dx_a)(c) (v - c)_a   error O((r / d)^2)

with r the object's radius and d the light's distance; the gradient is the central difference of the analytic
projection (step `STEP_FRACTION` r).
"""

from __future__ import annotations

import numpy as np

from ..lighting import spherical_light

__all__ = ["local_light_sh", "local_light_gradient", "extrapolation_errors"]

#: Central-difference step of the light's gradient, as a fraction of the object's radius.
STEP_FRACTION = 1e-3


def local_light_sh(points, position, radius: float, order: int) -> np.ndarray:
    """(n, order**2) float64 SH of a sphere light of unit radiance seen from each point."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    return np.stack([spherical_light(np.asarray(position) - x, radius, 1.0, order)[:, 0] for x in p])


def local_light_gradient(centre, position, radius: float, order: int, step: float) -> np.ndarray:
    """(3, order**2) float64: d L / d x_a at `centre` by central differences of step `step`."""
    c = np.asarray(centre, np.float64)
    e = np.eye(3) * step
    plus = local_light_sh(c + e, position, radius, order)
    minus = local_light_sh(c - e, position, radius, order)
    return (plus - minus) / (2 * step)


def extrapolation_errors(vertices, position, radius: float, order: int) -> dict:
    """Relative RMS error (over vertices and coefficients) of the centre-only and centre-plus-gradient SH.

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v = sphere_mesh(0.5, 2)[0]
    >>> e = extrapolation_errors(v, [0, 0, 4.0], 0.2, 3)
    >>> e["gradient"] < e["centre"] / 4
    True
    """
    v = np.asarray(vertices, np.float64)
    c = 0.5 * (v.min(axis=0) + v.max(axis=0))
    r = float(np.linalg.norm(v - c, axis=1).max())
    exact = local_light_sh(v, position, radius, order)
    at_c = local_light_sh(c, position, radius, order)[0]
    grad = local_light_gradient(c, position, radius, order, STEP_FRACTION * r)
    taylor = at_c[None] + (v - c) @ grad
    norm = np.sqrt(np.mean(exact ** 2))
    return {"centre": float(np.sqrt(np.mean((exact - at_c) ** 2)) / norm),
            "gradient": float(np.sqrt(np.mean((exact - taylor) ** 2)) / norm)}
