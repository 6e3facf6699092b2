"""Translucency, the talk's one-parameter model: how much light bleeds through along the negative normal, as a
function of the optical thickness behind each sample ("Parameterized Models", "Simple Translucency").

A sample with normal n on a sheet of thickness d (mm) gets the transfer vector

    t(d) = zh_to_sh(z_front(d), n) + zh_to_sh(z_back(d), -n)                                            (1)

two zonal lobes per channel: the front lobe about n (light reflected by the medium) and the back lobe about -n
(light that enters the far side and leaves through this one). Exit radiance is t . L, as for any transfer
vector (albedo applied).

*Ad-hoc model* (`adhoc_model`): a clamped cosine in front and one behind, the back one scaled by a transmission
curve,

    z_front = rho / pi h,   z_back = rho / pi h exp(-sigma_tr d),   sigma_tr = sqrt(3 sigma_a sigma_t')      (2)

h the clamped-cosine ZH (`prtkit.sh.clamped_cosine_zh`), rho = R_d + R_1 the semi-infinite medium's diffuse
albedo from the subsurface transport of `prtkit.bake.subsurface` (the dipole's R_d, JMLH 2001 eq. 6, plus its
single scattering R_1, both at eta = 1) and sigma_tr the dipole's effective transport coefficient.

*Fitted model* (`fit_translucency`): simulate slabs of known thickness (`prtkit.params.slab`, the reduced medium
of the material, index-matched faces) for incident cosines mu at Gauss-Legendre nodes, and project the
simulated transfer functions, with g(mu) = (fraction of the incident power leaving the face) mu / pi,

    z_l(d) = 2 pi int_0^1 g_d(mu) Y_l0(mu) dmu                                                          (3)

front (reflected) and back (transmitted), per channel; the model is the table of z over a log-spaced thickness
grid, interpolated linearly in log d and held constant beyond its ends.

*Both models' lobes are non-negative functions*: each lobe is replaced by the nearest order-N zonal lobe that is
non-negative over the whole sphere (`prtkit.params.nonnegative.nonnegative_zh`, an NNLS projection). The plain
projection of eq. (3), like the clamped cosine's at order 6, rings below zero past the horizon; relit by the
demo's small bright back light that ringing showed as negative (blue-green) radiance on a fifth of the bunny's
vertices. A non-negative band-limited lobe under any non-negative light shades non-negatively, at every light
rotation and every thickness (the table's interpolation is a convex combination), with no window on the light.
`compare_models` measures both models
against a fresh simulation at thicknesses between the grid's (relative L2 error of the transfer function over
the sphere).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._util import progress
from ..errors import PrtkitError
from ..sh import clamped_cosine_zh
from .nonnegative import nonnegative_zh, zonal_basis
from .slab import simulate_slab

__all__ = ["TranslucencySettings", "TranslucencyModel", "simulate_translucency", "fit_translucency",
           "adhoc_model", "transfer_function", "compare_models"]


@dataclass(frozen=True)
class TranslucencySettings:
    """What `fit_translucency` simulates.

    Attributes
    ----------
    material : str or dict
        A subsurface material (`prtkit.bake.subsurface.material_from_spec`: a name of Jensen's table or a table of
        sigma_a, sigma_s_prime per mm).
    order : int
        SH order of the lobes (2..8).
    thickness_range : (float, float)
        Thinnest and thickest slab, mm.
    thicknesses : int
        Slabs on the log-spaced grid (>= 2).
    cosines : int
        Gauss-Legendre incident cosines per slab.
    photons : int
        Photons per slab, cosine and channel.
    seed : int
    """

    material: object = "skin1"
    order: int = 6
    thickness_range: tuple = (0.05, 20.0)
    thicknesses: int = 24
    cosines: int = 16
    photons: int = 20000
    seed: int = 0

    def check(self) -> "TranslucencySettings":
        lo, hi = (float(x) for x in self.thickness_range)
        if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
            raise PrtkitError(f"thickness range must be 0 < min < max (mm), got {self.thickness_range}")
        if not 2 <= int(self.order) <= 8:
            raise PrtkitError(f"order must be 2..8, got {self.order}")
        if int(self.thicknesses) < 2 or int(self.cosines) < 2 or int(self.photons) < 1:
            raise PrtkitError("thicknesses and cosines must be >= 2, photons >= 1")
        return self


@dataclass
class TranslucencyModel:
    """A translucency model: ZH lobes (front about n, back about -n) tabulated over thickness.

    Attributes
    ----------
    thickness_mm : (k,) float64, increasing
    front, back : (k, c, order) float64
        ZH coefficients of eq. (1) at each thickness, c channels (3: RGB); non-negative lobes (module docstring)
        for the models made here.
    kind : {"fitted", "ad-hoc"}
    metadata : dict

    Examples
    --------
    >>> m = adhoc_model("skin1", order=3, thickness_mm=np.geomspace(0.1, 10, 5))
    >>> m.transfer(np.array([[0.0, 0.0, 1.0]]), np.array([1.0])).shape
    (1, 3, 9)
    """

    thickness_mm: np.ndarray
    front: np.ndarray
    back: np.ndarray
    kind: str = "fitted"
    metadata: dict = field(default_factory=dict)

    @property
    def order(self) -> int:
        return int(self.front.shape[2])

    def validate(self, source: str = "translucency model") -> "TranslucencyModel":
        d = np.asarray(self.thickness_mm, np.float64)
        if d.ndim != 1 or len(d) < 2 or not np.all(np.diff(d) > 0) or d[0] <= 0:
            raise PrtkitError(f"{source}: thickness grid must be >= 2 increasing positive values")
        for name in ("front", "back"):
            a = getattr(self, name)
            if a.ndim != 3 or a.shape[0] != len(d) or a.shape[1] not in (1, 3):
                raise PrtkitError(f"{source}: {name} must have shape ({len(d)}, 1 or 3, order), got {a.shape}")
            if not np.all(np.isfinite(a)):
                raise PrtkitError(f"{source}: {name} contains NaN or infinite values")
        return self

    def lobes(self, thickness_mm) -> tuple[np.ndarray, np.ndarray]:
        """(front, back), each (n, c, order) float64: the table interpolated linearly in log thickness,
        constant beyond its ends."""
        d = np.asarray(thickness_mm, np.float64).ravel()
        if not np.all(np.isfinite(d)) or np.any(d < 0):
            raise PrtkitError("thickness must be finite and >= 0 (mm)")
        x = np.log(np.asarray(self.thickness_mm, np.float64))
        q = np.clip(np.log(np.maximum(d, 1e-300)), x[0], x[-1])
        j = np.clip(np.searchsorted(x, q) - 1, 0, len(x) - 2)
        w = ((q - x[j]) / (x[j + 1] - x[j]))[:, None, None]
        return ((1 - w) * self.front[j] + w * self.front[j + 1], (1 - w) * self.back[j] + w * self.back[j + 1])

    def transfer(self, normals, thickness_mm) -> np.ndarray:
        """(n, c, order**2) float64 transfer vectors, eq. (1), for unit normals (n, 3) and thicknesses (n,) mm."""
        nrm = np.asarray(normals, np.float64)
        f, b = self.lobes(thickness_mm)
        if nrm.shape != (len(f), 3):
            raise PrtkitError(f"normals must have shape ({len(f)}, 3), got {nrm.shape}")
        from ..ldprt.lobes import lobes_to_sh

        return lobes_to_sh(np.stack([nrm, -nrm], axis=1), np.stack([f, b], axis=1))


def _material(spec):
    from ..bake.subsurface.materials import material_from_spec

    return material_from_spec(spec, where="translucency --material")


def _gauss01(k: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(int(k))
    return 0.5 * (x + 1.0), 0.5 * w


def _y_l0(mu: np.ndarray, order: int) -> np.ndarray:
    """(order, k) Y_l0(mu) = sqrt((2l+1)/(4 pi)) P_l(mu)."""
    return zonal_basis(mu, order).T


def simulate_translucency(material, thickness_mm, cosines: int = 16, photons: int = 20000, seed: int = 0,
                          show_progress: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Simulated transfer functions of slabs: (mu (q,), g_front (k, 3, q), g_back (k, 3, q)) float64.

    g(mu) = fraction of a collimated beam at incident cosine mu that leaves the slab (through the lit face:
    front; through the far face: back) after scattering, times mu / pi: the exit radiance per unit incident
    radiance and solid angle of a diffusely emitting face.
    """
    mat = _material(material)
    d = np.asarray(thickness_mm, np.float64).ravel()
    mu, _ = _gauss01(cosines)
    sig_t = mat.sigma_a + mat.sigma_s_prime
    alpha = np.where(sig_t > 0, mat.sigma_s_prime / np.where(sig_t > 0, sig_t, 1.0), 0.0)
    gf = np.zeros((len(d), 3, len(mu)))
    gb = np.zeros_like(gf)
    bar = progress(len(d) * 3, "slab simulations", "slab", disable=None if show_progress else True)
    for i, di in enumerate(d):
        for c in range(3):
            r = simulate_slab(mu, float(di * sig_t[c]), float(alpha[c]), photons, seed + 7919 * i + c)
            gf[i, c] = r.R * mu / np.pi
            gb[i, c] = r.T * mu / np.pi
            bar.update(1)
    bar.close()
    return mu, gf, gb


def _project(g: np.ndarray, mu: np.ndarray, order: int) -> np.ndarray:
    """(k, c, order) ZH coefficients of eq. (3) from g (k, c, q) at Gauss nodes mu (q,)."""
    _, w = _gauss01(len(mu))
    return 2.0 * np.pi * np.einsum("kcq,lq->kcl", g * w, _y_l0(mu, order))


def fit_translucency(settings: TranslucencySettings = TranslucencySettings(),
                     show_progress: bool = False) -> TranslucencyModel:
    """The fitted model: slabs simulated on the log-spaced thickness grid, projected to ZH (eq. 3), each lobe then
    the nearest non-negative one (`nonnegative_zh`)."""
    s = settings.check()
    d = np.geomspace(*[float(x) for x in s.thickness_range], int(s.thicknesses))
    mu, gf, gb = simulate_translucency(s.material, d, s.cosines, s.photons, s.seed, show_progress)
    mat = _material(s.material)
    front, back = nonnegative_zh(_project(gf, mu, s.order)), nonnegative_zh(_project(gb, mu, s.order))
    return TranslucencyModel(d, front, back, "fitted",
                             {"material": mat.describe(), "cosines": int(s.cosines), "photons": int(s.photons),
                              "seed": int(s.seed), "simulation": "Monte Carlo slab, reduced medium, eta = 1",
                              "lobes": "nearest non-negative ZH (NNLS)"})


def adhoc_model(material, order: int = 6, thickness_mm=None) -> TranslucencyModel:
    """The ad-hoc model of eq. (2) on a thickness grid (default 0.05..20 mm, 24 steps); its clamped cosine is the
    nearest non-negative order-N lobe to it (`nonnegative_zh`: the plain projection rings from order 5 on)."""
    from ..bake.subsurface.dipole import single_scattering_albedo, total_diffuse_reflectance

    mat = _material(material)
    d = np.geomspace(0.05, 20.0, 24) if thickness_mm is None else np.asarray(thickness_mm, np.float64)
    sig_t = mat.sigma_a + mat.sigma_s_prime
    alpha = mat.sigma_s_prime / sig_t
    rho = total_diffuse_reflectance(alpha, 1.0) + single_scattering_albedo(alpha, 1.0)
    sigma_tr = np.sqrt(3.0 * mat.sigma_a * sig_t)
    h = nonnegative_zh(clamped_cosine_zh(order)) / np.pi
    front = np.broadcast_to(rho[None, :, None] * h, (len(d), 3, order)).copy()
    back = front * np.exp(-sigma_tr[None, :] * d[:, None])[:, :, None]
    return TranslucencyModel(d, front, back, "ad-hoc",
                             {"material": mat.describe(), "rho": [float(x) for x in rho],
                              "sigma_tr_per_mm": [float(x) for x in sigma_tr],
                              "lobes": "nearest non-negative ZH (NNLS)"})


def transfer_function(front: np.ndarray, back: np.ndarray, x: np.ndarray) -> np.ndarray:
    """(..., len(x)) values at cos(angle to n) = x of the zonal function of eq. (1): sum_l z_l Y_l0(x) for the
    front lobe plus the same at -x for the back lobe; front, back (..., order)."""
    order = front.shape[-1]
    return front @ _y_l0(x, order) + back @ _y_l0(-np.asarray(x), order)


def compare_models(models, material, thickness_mm, cosines: int = 16, photons: int = 20000, seed: int = 12345):
    """Relative L2 error over the sphere of each model's transfer function against a new simulation at
    `thickness_mm`, all channels together: {model.kind: (total error, (k,) error per thickness)}, with two
    floors beside them: the simulation's own projection to the models' order and its nearest non-negative lobes.

    The simulated function is known at the Gauss nodes +-mu; the error integral uses them as its quadrature.
    """
    mu, gf, gb = simulate_translucency(material, thickness_mm, cosines, photons, seed)
    _, w = _gauss01(cosines)
    out = {}
    order = models[0].order
    # The simulation's own projection to the models' order: the floor any order-n model has (SH truncation)
    pf, pb = _project(gf, mu, order), _project(gb, mu, order)
    # ... and its nearest non-negative lobes: the floor of any order-n model that cannot shade negatively
    floor = [("SH projection of the simulation", pf, pb),
             ("its nearest non-negative lobes", nonnegative_zh(pf), nonnegative_zh(pb))]
    for kind, f, b in floor + [(m.kind, *m.lobes(thickness_mm)) for m in models]:
        # x = +mu: the front hemisphere (simulated gf), x = -mu: the back one (simulated gb)
        ef = transfer_function(f, b, mu) - gf
        eb = transfer_function(f, b, -mu) - gb
        num = np.sum(w * (ef ** 2 + eb ** 2), axis=(1, 2))
        den = np.sum(w * (gf ** 2 + gb ** 2), axis=(1, 2))
        out[kind] = (float(np.sqrt(num.sum() / den.sum())), np.sqrt(num / den))
    return out
