"""BRDFs as zonal-harmonic lobes about the reflected direction (glossy PRT; docs/glossy.md, "BRDFs").

A glossy PRT sample shades its incident radiance L_in (SH, from a transfer matrix) with a lobe that is
circularly symmetric about the reflection R of the view v in the normal n, plus a Lambertian term about n:

    L_o(v) = rho_d / pi  Int L_in(w) max(n.w, 0) dw  +  Int L_in(w) h(R.w) dw

(Ramamoorthi and Hanrahan 2002, "Frequency space environment map rendering", sec. 3: the reflected
reparameterisation, in which the Phong lobe is exactly zonal). The lobes h(t), t = R.w:

- "phong": h(t) = rho_s (s + 1) / (2 pi) max(t, 0)^s, normalised so that Int h dw = rho_s. Its ZH coefficients
  (prtkit.sh.zonal convention: z_l = 2 pi Int h(t) Y_l0(t) dt) follow from
  Int_0^1 t^s P_l(t) dt = sqrt(pi) 2^-(s+1) Gamma(s+1) / (Gamma(1 + s/2 - l/2) Gamma(3/2 + s/2 + l/2))
  (Gradshteyn and Ryzhik 7.126.2), so  z_l = rho_s (s + 1) sqrt((2l+1)/(4 pi)) Int_0^1 t^s P_l(t) dt; for large
  s, sqrt(4 pi/(2l+1)) z_l / rho_s -> exp(-l^2 / (2 s)) (Ramamoorthi and Hanrahan 2002, eq. 9).
- "blinn-phong": the normalised Blinn-Phong BRDF rho_s (s + 8) / (8 pi) (n.h)^s times the cosine, taken at
  normal incidence (v = n, so R = n and n.h = sqrt((1 + t)/2)), where it is exactly zonal about R:
  h(t) = rho_s (s + 8)/(8 pi) ((1 + t)/2)^(s/2) max(t, 0); elsewhere it is that lobe about R (the
  reflected-direction approximation of Ramamoorthi and Hanrahan 2002, sec. 5.2; exact at normal incidence).
  Its coefficients are a Gauss-Legendre quadrature (prtkit.sh.zonal.project_zonal) exact for even s.
- "lambert": no lobe (rho_s = 0); the diffuse term uses the object's albedo.

A lobe sharper than the SH order can hold rings and loses its peak: `required_order` is the smallest order whose
truncation keeps all but MAX_LOBE_TAIL of the lobe's L2 norm, and `check_order` refuses a lower one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import PrtkitError

__all__ = ["BRDF", "BRDF_KINDS", "phong_zh", "blinn_phong_zh", "brdf_from_spec", "MAX_LOBE_TAIL", "MAX_ORDER_SEARCH"]

BRDF_KINDS = ("lambert", "phong", "blinn-phong")
#: Largest fraction of a lobe's L2 norm (over the sphere) that its SH truncation may drop.
MAX_LOBE_TAIL = 0.25
#: Orders searched by `required_order` (prtkit.sh's largest order is 64; beyond: "an order above 63").
MAX_ORDER_SEARCH = 63


def _phong_moment(s: float, l: int) -> float:
    """Int_0^1 t^s P_l(t) dt (Gradshteyn and Ryzhik 7.126.2), through log-gamma (no overflow at large s)."""
    x = 1.0 + s / 2.0 - l / 2.0
    if x <= 0 and float(x).is_integer():
        return 0.0  # 1 / Gamma at a pole
    sign = 1.0 if x > 0 else (-1.0 if math.ceil(-x) % 2 else 1.0)  # Gamma(x) < 0 on (-1, 0), (-3, -2), ...
    lg = (0.5 * math.log(math.pi) - (s + 1.0) * math.log(2.0) + math.lgamma(s + 1.0) - math.lgamma(x)
          - math.lgamma(1.5 + s / 2.0 + l / 2.0))
    return sign * math.exp(lg)


def phong_zh(exponent: float, order: int, specular: float = 1.0) -> np.ndarray:
    """(order,) float64 ZH coefficients of the normalised Phong lobe rho_s (s+1)/(2 pi) max(t, 0)^s.

    Examples
    --------
    >>> z = phong_zh(10.0, 4)
    >>> round(float(z[0] * 2 * np.sqrt(np.pi)), 12)              # integrates to rho_s = 1
    1.0
    >>> np.round(z / np.sqrt((2 * np.arange(4) + 1) / (4 * np.pi)) / z[0] * np.sqrt(1 / (4 * np.pi)), 3)
    array([1.   , 0.917, 0.769, 0.589])
    """
    s = float(exponent)
    l = np.arange(int(order))
    m = np.array([_phong_moment(s, int(k)) for k in l])
    return specular * (s + 1.0) * np.sqrt((2 * l + 1) / (4.0 * np.pi)) * m


def blinn_phong_zh(exponent: float, order: int, specular: float = 1.0) -> np.ndarray:
    """(order,) float64 ZH coefficients of the normalised Blinn-Phong lobe at normal incidence (module docstring).

    Examples
    --------
    >>> z = blinn_phong_zh(40.0, 3)
    >>> z.shape, bool(z[0] > 0)
    ((3,), True)
    """
    from ..sh.zonal import project_zonal

    s = float(exponent)

    def h(t):
        return specular * (s + 8.0) / (8.0 * np.pi) * ((1.0 + t) / 2.0) ** (s / 2.0) * np.maximum(t, 0.0)

    # two panels: the kink at t = 0 is a panel edge, and on (0, 1] h is a polynomial for even s (exact)
    return project_zonal(h, int(order), panels=2, nodes_per_panel=int(s / 4) + int(order) + 16)


@dataclass(frozen=True)
class BRDF:
    """An object's BRDF: a Lambertian term (the object's albedo) plus a specular lobe about R.

    Attributes
    ----------
    kind : {"lambert", "phong", "blinn-phong"}
    exponent : float
        The lobe's exponent s (> 0); unused for "lambert".
    specular : float
        rho_s in [0, 1]: the lobe's integral (its albedo at normal incidence).
    fresnel : bool
        Scale the lobe by Schlick's Fresnel term F(R.n) with F0 = `specular` (prtkit.render.glossy).

    Examples
    --------
    >>> BRDF("phong", 32, 0.5).required_order(), BRDF("blinn-phong", 32, 0.5).required_order()
    (10, 6)
    """

    kind: str = "lambert"
    exponent: float = 1.0
    specular: float = 0.0
    fresnel: bool = False

    def lobe_zh(self, order: int) -> np.ndarray:
        """(order,) float64 ZH coefficients of the specular lobe about R (zeros for "lambert")."""
        if self.kind == "phong":
            return phong_zh(self.exponent, order, self.specular)
        if self.kind == "blinn-phong":
            return blinn_phong_zh(self.exponent, order, self.specular)
        return np.zeros(int(order))

    def truncation_tail(self, order: int) -> float:
        """Fraction of the lobe's L2 norm that SH of `order` bands drop (0 for "lambert")."""
        if self.kind == "lambert" or self.specular == 0:
            return 0.0
        z = self.lobe_zh(MAX_ORDER_SEARCH + 1)
        full = self._norm2()
        return float(np.sqrt(max(0.0, 1.0 - (z[:min(order, len(z))] ** 2).sum() / full)))

    def _norm2(self) -> float:
        """Int h(t)^2 dw over the sphere, by quadrature of the lobe itself (not of its coefficients)."""
        x, w = np.polynomial.legendre.leggauss(int(self.exponent) + 64)
        t, wt = 0.5 * (x + 1.0), 0.5 * w
        s, r = float(self.exponent), self.specular
        if self.kind == "phong":
            h = r * (s + 1.0) / (2.0 * np.pi) * t ** s
        else:
            h = r * (s + 8.0) / (8.0 * np.pi) * ((1.0 + t) / 2.0) ** (s / 2.0) * t
        return float(2.0 * np.pi * (wt * h * h).sum())

    def required_order(self) -> int:
        """The smallest SH order that holds the lobe (drops at most MAX_LOBE_TAIL of its L2 norm)."""
        if self.kind == "lambert" or self.specular == 0:
            return 1
        z = self.lobe_zh(MAX_ORDER_SEARCH + 1)
        full = self._norm2()
        kept = np.cumsum(z ** 2) / full
        ok = np.flatnonzero(np.sqrt(np.maximum(0.0, 1.0 - kept)) <= MAX_LOBE_TAIL)
        return int(ok[0]) + 1 if len(ok) else MAX_ORDER_SEARCH + 1

    def check_order(self, order: int, where: str) -> None:
        """PrtkitError naming `where` unless SH of `order` bands can hold the lobe."""
        need = self.required_order()
        if need > order:
            got = f"needs order {need}" if need <= MAX_ORDER_SEARCH else f"needs an order above {MAX_ORDER_SEARCH}"
            raise PrtkitError(f"{where}: brdf {self.kind} exponent {self.exponent:g} is sharper than order {order} "
                              f"can represent ({got}; lower the exponent or raise the order)")

    def to_dict(self) -> dict:
        return {"kind": self.kind, "exponent": float(self.exponent), "specular": float(self.specular),
                "fresnel": bool(self.fresnel)}


def brdf_from_spec(spec, where: str) -> BRDF:
    """A BRDF from a scene file's table (`brdf = { kind = "phong", exponent = 32, specular = 0.5 }`).

    Examples
    --------
    >>> brdf_from_spec({"kind": "phong", "exponent": 32, "specular": 0.5}, "scene.toml").exponent
    32.0
    >>> brdf_from_spec({"kind": "ward"}, "scene.toml")
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: scene.toml: brdf kind must be one of lambert, phong, blinn-phong, got 'ward'
    """
    if isinstance(spec, str):
        spec = {"kind": spec}
    if not isinstance(spec, dict):
        raise PrtkitError(f"{where}: brdf must be a table such as {{ kind = \"phong\", exponent = 32, "
                          f"specular = 0.5 }}, got {spec!r}")
    unknown = sorted(set(spec) - {"kind", "exponent", "specular", "fresnel"})
    if unknown:
        raise PrtkitError(f"{where}: unknown brdf key(s) {', '.join(unknown)} (known: kind, exponent, specular, "
                          f"fresnel)")
    kind = spec.get("kind", "lambert")
    if kind not in BRDF_KINDS:
        raise PrtkitError(f"{where}: brdf kind must be one of {', '.join(BRDF_KINDS)}, got {kind!r}")

    def number(name, default, lo, hi, lo_open=False):
        v = spec.get(name, default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or v < lo or v > hi or (lo_open and v == lo):
            raise PrtkitError(f"{where}: brdf {name} must be a number in {'(' if lo_open else '['}{lo:g}, {hi:g}], "
                              f"got {v!r}")
        return float(v)

    exponent = number("exponent", 1.0 if kind == "lambert" else None, 0.0, 1e4, lo_open=True) \
        if kind != "lambert" or "exponent" in spec else 1.0
    specular = number("specular", 0.0 if kind == "lambert" else 0.5, 0.0, 1.0)
    fresnel = spec.get("fresnel", False)
    if not isinstance(fresnel, bool):
        raise PrtkitError(f"{where}: brdf fresnel must be true or false, got {fresnel!r}")
    if kind == "lambert":
        specular = 0.0
    return BRDF(kind, exponent, specular, fresnel)
