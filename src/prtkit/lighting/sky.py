"""The Preetham (1999) clear-sky model, its SH projection at any order, and a table of it over sun elevation.

A. J. Preetham, P. Shirley, B. Smits, "A Practical Analytic Model for Daylight", SIGGRAPH 1999. The sky's
luminance Y and chromaticity x, y in a view direction at zenith angle theta, at angle gamma from the sun, follow
the Perez et al. (1993) all-weather distribution scaled to the zenith value (the paper's eqs. 3 and 4):

    F(theta, gamma) = (1 + A exp(B / cos theta)) (1 + C exp(D gamma) + E cos^2 gamma)          (1)
    Y = Y_z F(theta, gamma) / F(0, theta_s)        (same for x and y with their own A..E)      (2)

with A..E linear in the turbidity T (the paper's appendix A.2, `_PEREZ` below), the zenith luminance in
kcd/m^2 (appendix A.2)

    Y_z = (4.0453 T - 4.9710) tan chi - 0.2155 T + 2.4192,  chi = (4/9 - T/120) (pi - 2 theta_s)  (3)

and the zenith chromaticities cubic in theta_s and quadratic in T (`_ZENITH_X`, `_ZENITH_Y`). xyY goes to CIE
XYZ and then to linear Rec. 709 / sRGB primaries (IEC 61966-2-1), so the radiance is RGB in kcd/m^2 (Y = 1
means 1000 cd/m^2). The model has no sun disk: the Perez fit excludes it, so this is the sky *minus* the sun of
the talk's outdoor recipe (docs/sky.md), and the sun is a separate directional term.

Outside the paper: below the horizon the ground is a Lambertian plane of albedo rho lit by the sky (and, if
given, the sun): L_ground = rho E_h / pi, E_h the horizontal irradiance. The model holds for the sun above the
horizon; for a sun below it (twilight) the sky of a sun on the horizon is faded linearly to black at -6 degrees
(civil twilight), a convenience for time-lapses rather than physics.

Directions are prtkit's world (+Y up, north -Z, east +X; prtkit.lighting.sun).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError
from ..sh import eval_sh
from ..sh.basis import check_order
from ..sh.rotation import rotate_sh
from .sun import sun_direction

__all__ = ["PreethamSky", "sky_sh", "SkyTable", "TURBIDITY_RANGE", "DEFAULT_ELEVATIONS", "DEFAULT_TURBIDITIES", "TWILIGHT_DEGREES", "XYZ_TO_RGB",
           "perez", "zenith_xyY"]

#: Turbidities the model was fitted for (the paper fits 2 to 6 and shows up to 10; below 1.7 it fails).
TURBIDITY_RANGE = (1.7, 10.0)
#: The sky fades to black as the sun sinks this many degrees below the horizon (civil twilight).
TWILIGHT_DEGREES = 6.0

#: The default table grid: the sky is smooth in elevation (6 degree steps interpolate to ~3e-4) and steep in
#: T near the model's low end, where the grid is denser (docs/sky.md has the measured errors).
DEFAULT_ELEVATIONS = np.arange(0.0, 90.0 + 1e-9, 6.0)
DEFAULT_TURBIDITIES = np.array([2.0, 2.25, 2.5, 2.75, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0])

# Perez coefficients A..E = slope * T + offset, for Y, x, y (Preetham et al. 1999, appendix A.2).
_PEREZ = np.array([
    [[0.1787, -1.4630], [-0.3554, 0.4275], [-0.0227, 5.3251], [0.1206, -2.5771], [-0.0670, 0.3703]],   # Y
    [[-0.0193, -0.2592], [-0.0665, 0.0008], [-0.0004, 0.2125], [-0.0641, -0.8989], [-0.0033, 0.0452]],  # x
    [[-0.0167, -0.2608], [-0.0950, 0.0092], [-0.0079, 0.2102], [-0.0441, -1.6537], [-0.0109, 0.0529]],  # y
])
# Zenith chromaticity: [T^2, T, 1] @ M @ [theta_s^3, theta_s^2, theta_s, 1] (appendix A.2).
_ZENITH_X = np.array([[0.00166, -0.00375, 0.00209, 0.0],
                      [-0.02903, 0.06377, -0.03202, 0.00394],
                      [0.11693, -0.21196, 0.06052, 0.25886]])
_ZENITH_Y = np.array([[0.00275, -0.00610, 0.00317, 0.0],
                      [-0.04214, 0.08970, -0.04153, 0.00516],
                      [0.15346, -0.26756, 0.06670, 0.26688]])
#: CIE XYZ to linear sRGB (Rec. 709 primaries, D65 white), IEC 61966-2-1.
XYZ_TO_RGB = np.array([[3.2404542, -1.5371385, -0.4985314],
                       [-0.9692660, 1.8760108, 0.0415560],
                       [0.0556434, -0.2040259, 1.0572252]])


def _check_turbidity(turbidity) -> float:
    t = float(turbidity)
    lo, hi = TURBIDITY_RANGE
    if not np.isfinite(t) or not lo <= t <= hi:
        raise PrtkitError(f"turbidity {turbidity!r} is out of range: the Preetham model holds for [{lo}, {hi}]")
    return t


def perez(theta, gamma, coeffs) -> np.ndarray:
    """The Perez distribution F(theta, gamma) of eq. (1).

    Parameters
    ----------
    theta, gamma : (n,) float64
        Zenith angle of the view direction and its angle to the sun, radians.
    coeffs : (5,) float64
        A, B, C, D, E.

    Examples
    --------
    >>> round(float(perez(np.array([0.0]), np.array([0.0]), [0, 0, 0, 0, 0])[0]), 6)
    1.0
    """
    A, B, C, D, E = coeffs
    cos_t = np.cos(theta)
    with np.errstate(divide="ignore", over="ignore"):
        # cos theta -> 0+ at the horizon: B < 0, so the exponential goes to 0, not to a division error.
        gradation = 1.0 + A * np.exp(B / np.maximum(cos_t, 1e-6))
    return gradation * (1.0 + C * np.exp(D * gamma) + E * np.cos(gamma) ** 2)


def zenith_xyY(turbidity: float, theta_s: float) -> np.ndarray:
    """(3,) float64 zenith chromaticity x, y and luminance Y (kcd/m^2) for a sun at zenith angle theta_s, eq. (3).

    Examples
    --------
    >>> np.round(zenith_xyY(2.0, 0.0), 4).tolist()       # a clear sky with the sun overhead: bluish white
    [0.2667, 0.2772, 15.5007]
    """
    T = _check_turbidity(turbidity)
    chi = (4.0 / 9.0 - T / 120.0) * (np.pi - 2.0 * theta_s)
    Yz = (4.0453 * T - 4.9710) * np.tan(chi) - 0.2155 * T + 2.4192
    t = np.array([T * T, T, 1.0])
    th = np.array([theta_s ** 3, theta_s ** 2, theta_s, 1.0])
    return np.array([t @ _ZENITH_X @ th, t @ _ZENITH_Y @ th, Yz])


@dataclass(frozen=True)
class PreethamSky:
    """A clear sky for one sun position and turbidity, with a Lambertian ground below the horizon.

    Parameters
    ----------
    sun_elevation : float
        Degrees above the horizon (below 0: twilight fade, module docstring).
    sun_azimuth : float
        Degrees clockwise from north.
    turbidity : float
        In TURBIDITY_RANGE; 2 is a very clear day, 3 clear, 6 hazy, 10 very hazy.
    ground_albedo : float or (3,)
        Reflectance of the ground plane below the horizon.
    sun_irradiance : float or (3,)
        Irradiance of the sun's disk on a surface facing it (same units), added to the ground's light only; 0
        leaves the sun out entirely (the sky minus the sun).

    Examples
    --------
    >>> sky = PreethamSky(30.0, 180.0, turbidity=3.0)
    >>> L = sky.radiance(np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]))
    >>> L.shape, bool(np.all(L[0] > 0))
    ((2, 3), True)
    """

    sun_elevation: float
    sun_azimuth: float = 180.0
    turbidity: float = 3.0
    ground_albedo: object = 0.2
    sun_irradiance: object = 0.0
    _ground: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        e = float(self.sun_elevation)
        if not np.isfinite(e) or not -90.0 <= e <= 90.0:
            raise PrtkitError(f"sun elevation {self.sun_elevation!r} is out of range [-90, 90] degrees")
        if not np.isfinite(float(self.sun_azimuth)):
            raise PrtkitError(f"sun azimuth {self.sun_azimuth!r} must be finite")
        _check_turbidity(self.turbidity)
        for name in ("ground_albedo", "sun_irradiance"):
            v = np.broadcast_to(np.asarray(getattr(self, name), dtype=np.float64), (3,))
            if not np.all(np.isfinite(v)) or np.any(v < 0):
                raise PrtkitError(f"{name.replace('_', ' ')} must be finite and >= 0, got {getattr(self, name)!r}")
        if np.any(np.broadcast_to(np.asarray(self.ground_albedo, dtype=np.float64), (3,)) > 1):
            raise PrtkitError(f"ground albedo must lie in [0, 1], got {self.ground_albedo!r}")
        object.__setattr__(self, "_ground", self._ground_radiance())

    @property
    def sun(self) -> np.ndarray:
        """(3,) float64 unit direction towards the sun."""
        return sun_direction(self.sun_elevation, self.sun_azimuth)

    def _fade(self) -> float:
        return float(np.clip(1.0 + float(self.sun_elevation) / TWILIGHT_DEGREES, 0.0, 1.0))

    @property
    def luminance_scale(self) -> float:
        """The direction-independent factor Y_z / F_Y(0, theta_s) of eq. (2) (kcd/m^2), twilight fade included.

        It carries the model's steep dependence on T near its failure at T ~ 1.6 (where F_Y(0, theta_s) -> 0),
        so `SkyTable` interpolates the sky divided by it and multiplies it back exactly.
        """
        e = max(float(self.sun_elevation), 0.0)
        theta_s = np.radians(90.0 - e)
        T = float(self.turbidity)
        abcde = _PEREZ[0, :, 0] * T + _PEREZ[0, :, 1]
        return self._fade() * zenith_xyY(T, theta_s)[2] / float(perez(np.zeros(1), np.array([theta_s]), abcde)[0])

    def sky_radiance(self, directions) -> np.ndarray:
        """(n, 3) float64 linear-sRGB radiance (kcd/m^2) of the sky, eqs. (1)-(3), for directions (n, 3) above
        the horizon (those below get the value at the horizon; use `radiance` for the ground)."""
        d = np.asarray(directions, dtype=np.float64).reshape(-1, 3)
        fade = self._fade()
        if fade == 0.0:
            return np.zeros((len(d), 3))
        e = max(float(self.sun_elevation), 0.0)    # twilight: the sky of a sun on the horizon, faded
        s = sun_direction(e, self.sun_azimuth)
        theta_s = np.radians(90.0 - e)
        theta = np.arccos(np.clip(d[:, 1], 0.0, 1.0))
        gamma = np.arccos(np.clip(d @ s, -1.0, 1.0))
        T = float(self.turbidity)
        xyY = np.empty((len(d), 3))
        zen = zenith_xyY(T, theta_s)
        for k, (coef, z) in enumerate(zip(_PEREZ, (zen[2], zen[0], zen[1]))):
            abcde = coef[:, 0] * T + coef[:, 1]
            xyY[:, (2, 0, 1)[k]] = z * perez(theta, gamma, abcde) / perez(np.zeros(1), np.array([theta_s]), abcde)
        x, y, Y = xyY.T
        XYZ = np.stack([x * Y / y, Y, (1.0 - x - y) * Y / y], axis=-1)
        return fade * (XYZ @ XYZ_TO_RGB.T)

    def _ground_radiance(self) -> np.ndarray:
        """L = rho (E_sky + E_sun sin e) / pi, E_sky the sky's irradiance on the horizontal ground."""
        z, w = np.polynomial.legendre.leggauss(48)
        cos_t = 0.5 * (z + 1.0)                   # Gauss-Legendre on cos theta in [0, 1]
        phi = (np.arange(96) + 0.5) * (2.0 * np.pi / 96)
        ct, ph = np.meshgrid(cos_t, phi, indexing="ij")
        st = np.sqrt(1.0 - ct * ct)
        d = np.stack([st * np.cos(ph), ct, st * np.sin(ph)], axis=-1).reshape(-1, 3)
        wt = np.repeat(0.5 * w * (2.0 * np.pi / 96), 96) * d[:, 1]
        E = wt @ self.sky_radiance(d)
        sun = np.broadcast_to(np.asarray(self.sun_irradiance, dtype=np.float64), (3,))
        E = E + sun * max(np.sin(np.radians(float(self.sun_elevation))), 0.0)
        return np.broadcast_to(np.asarray(self.ground_albedo, dtype=np.float64), (3,)) * E / np.pi

    def radiance(self, directions) -> np.ndarray:
        """(n, 3) float64 radiance from directions (n, 3): the sky above the horizon, the ground below."""
        d = np.asarray(directions, dtype=np.float64).reshape(-1, 3)
        out = np.empty((len(d), 3))
        up = d[:, 1] >= 0.0
        out[up] = self.sky_radiance(d[up])
        out[~up] = self._ground
        return out


def _hemispheres(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Product Gauss-Legendre grid with n nodes in y on each of [0, 1] and [-1, 0], 2n+1 azimuths.

    Splitting at the horizon, where the sky-ground radiance jumps, keeps the quadrature exact for each side's
    polynomial part: the ground (a constant) times any SH of degree <= 2n - 1 integrates exactly.
    """
    z, w = np.polynomial.legendre.leggauss(n)
    y = np.concatenate([0.5 * (z + 1.0), 0.5 * (z - 1.0)])
    wy = np.concatenate([0.5 * w, 0.5 * w])
    n_phi = 2 * n + 1
    phi = (np.arange(n_phi) + 0.5) * (2.0 * np.pi / n_phi)
    yy, pp = np.meshgrid(y, phi, indexing="ij")
    s = np.sqrt(np.maximum(0.0, 1.0 - yy * yy))
    d = np.stack([s * np.cos(pp), yy, s * np.sin(pp)], axis=-1).reshape(-1, 3)
    return d, np.repeat(wy * (2.0 * np.pi / n_phi), n_phi)


def sky_sh(sky: PreethamSky, order: int, nodes: int | None = None) -> np.ndarray:
    """(order**2, 3) float64 radiance SH coefficients of a sky (sky above, ground below), by quadrature.

    c_lm = int L(w) Y_lm(w) dw on a product Gauss-Legendre grid split at the horizon (`_hemispheres`). The
    ground part is exact; the sky part is smooth except at the sun (the circumsolar exp(D gamma) has a kink),
    so it converges with `nodes` (default max(64, 4 order): relative change below 1e-4 when doubled).

    Examples
    --------
    >>> c = sky_sh(PreethamSky(45.0, 180.0, 3.0), order=3)
    >>> c.shape
    (9, 3)
    """
    order = check_order(order)
    n = max(64, 4 * order) if nodes is None else int(nodes)
    if n < order:
        raise PrtkitError(f"nodes must be >= order ({order}), got {nodes!r}")
    d, w = _hemispheres(n)
    return eval_sh(d, order).T @ (w[:, None] * sky.radiance(d))


def _spline_weights(nodes: np.ndarray, x: float) -> np.ndarray:
    """(len(nodes),) weights w with f(x) ~ sum_i w_i f(nodes_i) for the not-a-knot cubic spline through them."""
    from scipy.interpolate import make_interp_spline

    return make_interp_spline(nodes, np.eye(len(nodes)), k=3)(x)


def _yaw(azimuth: float) -> np.ndarray:
    """Rotation about +Y taking azimuth 0 (north, -Z) to `azimuth` (clockwise from north): Ry(-azimuth)."""
    a = np.radians(-float(azimuth))
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass(frozen=True)
class SkyTable:
    """The sky's SH over a grid of sun elevations and turbidities, for a sun due north, turned at lookup.

    Rotating the sky about the vertical moves the sun's azimuth, so two parameters remain. The coefficients
    are smooth in both (the model is analytic in theta_s and T), so a cubic interpolation (scipy's
    make_interp_spline, not-a-knot, per axis) of a coarse grid reproduces the projection, once the steep
    scalar `PreethamSky.luminance_scale` is divided out (it is recomputed exactly at lookup: a few flops, so
    the page does the same). Suns below the horizon use the elevation-0 entry times the twilight fade. The
    interpolation error is measured in benchmarks/sky_bench.py and docs/sky.md.

    Attributes
    ----------
    elevations : (m,) float64, degrees, increasing
    turbidities : (k,) float64, increasing
    coeffs : (k, m, order**2, 3) float64
        The sky's SH divided by its luminance_scale.
    ground_albedo : float
    """

    elevations: np.ndarray
    turbidities: np.ndarray
    coeffs: np.ndarray
    ground_albedo: float = 0.2

    @classmethod
    def build(cls, order: int, elevations=None, turbidities=None, ground_albedo: float = 0.2) -> SkyTable:
        """Project the sky at every grid point. Default grid: `DEFAULT_ELEVATIONS` x `DEFAULT_TURBIDITIES`.

        Examples
        --------
        >>> t = SkyTable.build(3, elevations=[0, 30, 60, 90], turbidities=[2, 4, 6, 8])
        >>> t.coeffs.shape
        (4, 4, 9, 3)
        """
        order = check_order(order)
        el = DEFAULT_ELEVATIONS if elevations is None else elevations
        tu = DEFAULT_TURBIDITIES if turbidities is None else turbidities
        el, tu = np.asarray(el, dtype=np.float64), np.asarray(tu, dtype=np.float64)
        if len(el) < 4 or len(tu) < 4:
            raise PrtkitError("a sky table needs at least 4 elevations and 4 turbidities (cubic interpolation)")
        if el[0] != 0.0 or el[-1] != 90.0 or np.any(np.diff(el) <= 0):
            raise PrtkitError("a sky table's elevations must increase from 0 to 90 degrees")
        skies = [[PreethamSky(e, 0.0, t, ground_albedo) for e in el] for t in tu]
        c = np.array([[sky_sh(s, order) / s.luminance_scale for s in row] for row in skies])
        return cls(el, tu, c, float(ground_albedo))

    @property
    def order(self) -> int:
        return int(round(np.sqrt(self.coeffs.shape[2])))

    def __call__(self, sun_elevation: float, sun_azimuth: float = 180.0, turbidity: float = 3.0) -> np.ndarray:
        """(order**2, 3) float64 coefficients interpolated at (turbidity, elevation), turned to the azimuth."""
        scale = PreethamSky(sun_elevation, 0.0, turbidity, self.ground_albedo).luminance_scale  # checks ranges
        e, t = max(float(sun_elevation), 0.0), float(turbidity)
        if scale == 0.0:
            return np.zeros(self.coeffs.shape[2:])       # night: the twilight fade has reached black
        if not self.turbidities[0] <= t <= self.turbidities[-1]:
            raise PrtkitError(f"turbidity {t} is outside the table's [{self.turbidities[0]}, "
                              f"{self.turbidities[-1]}]")
        # A tensor-product cubic spline is linear in the data: its weights along each axis are the splines of
        # the identity's columns, so a lookup is two small weight vectors and one contraction.
        c = np.einsum("i,j,ijkc->kc", _spline_weights(self.turbidities, t), _spline_weights(self.elevations, e),
                      self.coeffs)
        return scale * rotate_sh(c, _yaw(sun_azimuth))

    def save(self, path) -> None:
        """Write the table as .npz (arrays elevations, turbidities, coeffs, ground_albedo)."""
        from .._util import atomic_path

        with atomic_path(path) as tmp:
            with open(tmp, "wb") as f:
                np.savez_compressed(f, elevations=self.elevations, turbidities=self.turbidities,
                                    coeffs=self.coeffs, ground_albedo=self.ground_albedo)
