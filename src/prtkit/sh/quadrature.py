"""Spherical quadrature exact for band-limited functions, and projection of callables onto SH.

A product grid of Gauss-Legendre nodes in z = cos(theta) and equally spaced azimuths integrates every
spherical polynomial of degree <= 2n-1 exactly with n nodes in z and 2n azimuths (docs/conventions.md, sec. 3).
Projecting an order-N function (degree N-1) against Y of degree N-1 needs degree 2N-2, so n = N suffices.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..errors import PrtkitError
from .basis import check_order, eval_sh

__all__ = ["sphere_quadrature", "project_function"]


def sphere_quadrature(degree: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights that integrate spherical polynomials of total degree <= `degree` exactly.

    Parameters
    ----------
    degree : int
        Highest polynomial degree integrated exactly (>= 0).

    Returns
    -------
    directions : (n, 3) float64 unit vectors
    weights : (n,) float64, summing to 4 pi

    Examples
    --------
    >>> d, w = sphere_quadrature(4)
    >>> round(float(w.sum()), 12) == round(4 * np.pi, 12)
    True
    """
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or degree < 0:
        raise PrtkitError(f"degree must be an integer >= 0, got {degree!r}")
    n = degree // 2 + 1
    z, wz = np.polynomial.legendre.leggauss(n)
    n_phi = max(2 * n, degree + 1)
    phi = (np.arange(n_phi) + 0.5) * (2.0 * np.pi / n_phi)
    zz, pp = np.meshgrid(z, phi, indexing="ij")
    s = np.sqrt(np.maximum(0.0, 1.0 - zz * zz))
    dirs = np.stack([s * np.cos(pp), s * np.sin(pp), zz], axis=-1).reshape(-1, 3)
    w = np.repeat(wz * (2.0 * np.pi / n_phi), n_phi)
    return dirs, w


def project_function(f: Callable[[np.ndarray], np.ndarray], order: int, degree: int | None = None) -> np.ndarray:
    """Project f(directions) onto SH of the given order by exact quadrature.

    Parameters
    ----------
    f : callable
        Takes (n, 3) float64 unit directions, returns (n,) or (n, c) values.
    order : int
        Number of bands of the result.
    degree : int, optional
        Polynomial degree the quadrature is exact for; default 2*(order-1), exact when f has order <= `order`.
        Raise it for functions that are not band-limited (their projection then converges with degree).

    Returns
    -------
    (order**2,) float64 for scalar f; (order**2, c) float64 for f with c channels (channels last).

    Examples
    --------
    >>> c = project_function(lambda d: d[:, 2], 2)   # z = Y10 / 0.4886
    >>> np.round(c, 6).tolist()
    [0.0, 0.0, 2.046653, 0.0]
    """
    order = check_order(order)
    if degree is None:
        degree = 2 * (order - 1)
    dirs, w = sphere_quadrature(degree)
    vals = np.asarray(f(dirs), dtype=np.float64)
    if vals.shape[0] != dirs.shape[0]:
        raise PrtkitError(f"f returned shape {vals.shape} for {dirs.shape[0]} directions")
    y = eval_sh(dirs, order)
    if vals.ndim == 1:
        return y.T @ (w * vals)
    return y.T @ (w[:, None] * vals.reshape(len(w), -1))
