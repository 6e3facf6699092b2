"""Converting lighting coefficients to and from Ramamoorthi & Hanrahan's (2001) published convention.

R&H's table ("An Efficient Representation for Irradiance Environment Maps", SIGGRAPH 2001; also in Rost's
OpenGL Shading Language) differs from prtkit in two ways:

1. Basis: the same real orthonormal SH without the Condon-Shortley phase, Y^RH_lm = (-1)^m Y_lm
   (Y^RH_1-1 = +0.488603 y where prtkit has -0.488603 y).
2. Frame: their (x, y, z) is the angular map's (right, up, forward) frame, left-handed; prtkit's world reads it
   with x mirrored, d_world = (-x, y, z) (angular.py, cubemap.py). Mirroring x maps azimuth phi to pi - phi, so
   f(-x, y, z) has coefficients (-1)^m c_lm for m >= 0 and -(-1)^m c_lm for m < 0.

The product of the two signs is +1 for m >= 0 and -1 for m < 0, for every band:

    c^RH_lm = sign(m) c_lm,   sign(m) = -1 if m < 0 else +1,

and the map is its own inverse. A user who wants the R&H irradiance formula (their eqs. 12-13, constants c1..c5)
on prtkit coefficients applies `to_rh2001` first.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["to_rh2001", "from_rh2001", "rh2001_signs"]


def rh2001_signs(order: int) -> np.ndarray:
    """(order**2,) float64: +1 where m >= 0, -1 where m < 0 (the prtkit <-> R&H coefficient map)."""
    return to_rh2001(np.ones(order * order))


def to_rh2001(coeffs) -> np.ndarray:
    """prtkit lighting coefficients (order**2, ...) to R&H 2001's convention (no CS phase, their frame).

    The mirror x -> -x (prtkit.sh.conventions.reflect_sh) followed by the removal of the Condon-Shortley phase
    (to_no_condon_shortley); together they negate the m < 0 coefficients.

    Parameters
    ----------
    coeffs : (order**2,) or (order**2, c) array

    Returns
    -------
    ndarray of the same shape, float64.

    Examples
    --------
    >>> to_rh2001(np.arange(4.0)).tolist()
    [0.0, -1.0, 2.0, 3.0]
    """
    from ..sh.conventions import reflect_sh, to_no_condon_shortley

    c = np.asarray(coeffs, dtype=np.float64)
    order = int(round(np.sqrt(c.shape[0]))) if c.ndim >= 1 else 0
    if c.ndim < 1 or order == 0 or order * order != c.shape[0]:
        raise PrtkitError(f"coefficients must have shape (order**2, ...), got {c.shape}")
    return to_no_condon_shortley(reflect_sh(c, "x"))


def from_rh2001(coeffs) -> np.ndarray:
    """R&H 2001 coefficients (their table's order L00, L1-1, L10, L11, L2-2, ...) to prtkit's convention."""
    from ..sh.conventions import from_no_condon_shortley, reflect_sh

    c = np.asarray(coeffs, dtype=np.float64)
    order = int(round(np.sqrt(c.shape[0]))) if c.ndim >= 1 else 0
    if c.ndim < 1 or order == 0 or order * order != c.shape[0]:
        raise PrtkitError(f"coefficients must have shape (order**2, ...), got {c.shape}")
    return reflect_sh(from_no_condon_shortley(c), "x")
