"""Translucent materials: absorption sigma_a, reduced scattering sigma_s' (per mm) and the relative index of
refraction eta, per RGB channel; Jensen's measured table built in by name.

`MEASURED` is Figure 5 of Jensen, Marschner, Levoy and Hanrahan 2001, "A Practical Model for Subsurface Light
Transport" (SIGGRAPH 2001): sigma_s' and sigma_a in mm^-1, measured with the paper's image-based method, and the
diffuse reflectance R_d the paper lists beside them (its eq. 6 at the stated eta). The table states eta = 1.3 for
every material but marble (1.5); `tests/bake/test_subsurface_dipole.py` checks eq. 6 against the R_d column.
The same coefficients appear in pbrt-v3/v4 (`GetMediumScatteringProperties`).

A material is given as a name of `MEASURED` (case, spaces and underscores ignored: "Skin 1" = "skin1"), or a
table ``{sigma_a = [r, g, b], sigma_s_prime = [r, g, b], eta = 1.3}`` (one number stands for all three), or a
table ``{material = "marble", ...}`` that starts from a named one and overrides some keys.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...errors import PrtkitError
from .dipole import DipoleProfile

__all__ = ["Material", "MEASURED", "MEASURED_RD", "material_from_spec", "material_names"]

#: name: (sigma_s' RGB, sigma_a RGB) in mm^-1, eta. JMLH 2001, Figure 5.
_TABLE = {
    "apple": ((2.29, 2.39, 1.97), (0.0030, 0.0034, 0.046), 1.3),
    "chicken1": ((0.15, 0.21, 0.38), (0.015, 0.077, 0.19), 1.3),
    "chicken2": ((0.19, 0.25, 0.32), (0.018, 0.088, 0.20), 1.3),
    "cream": ((7.38, 5.47, 3.15), (0.0002, 0.0028, 0.0163), 1.3),
    "ketchup": ((0.18, 0.07, 0.03), (0.061, 0.97, 1.45), 1.3),
    "marble": ((2.19, 2.62, 3.00), (0.0021, 0.0041, 0.0071), 1.5),
    "potato": ((0.68, 0.70, 0.55), (0.0024, 0.0090, 0.12), 1.3),
    "skimmilk": ((0.70, 1.22, 1.90), (0.0014, 0.0025, 0.0142), 1.3),
    "skin1": ((0.74, 0.88, 1.01), (0.032, 0.17, 0.48), 1.3),
    "skin2": ((1.09, 1.59, 1.79), (0.013, 0.070, 0.145), 1.3),
    "spectralon": ((11.6, 20.4, 14.9), (0.0, 0.0, 0.0), 1.3),
    "wholemilk": ((2.55, 3.21, 3.77), (0.0011, 0.0024, 0.014), 1.3),
}

#: The "diffuse reflectance R_d" column of the same table (RGB), the published check of eq. 6.
MEASURED_RD = {
    "apple": (0.85, 0.84, 0.53), "chicken1": (0.31, 0.15, 0.10), "chicken2": (0.32, 0.16, 0.10),
    "cream": (0.98, 0.90, 0.73), "ketchup": (0.16, 0.01, 0.00), "marble": (0.83, 0.79, 0.75),
    "potato": (0.77, 0.62, 0.21), "skimmilk": (0.81, 0.81, 0.69), "skin1": (0.44, 0.22, 0.13),
    "skin2": (0.63, 0.44, 0.34), "spectralon": (1.00, 1.00, 1.00), "wholemilk": (0.91, 0.88, 0.76),
}

_KEYS = {"material", "name", "sigma_a", "sigma_s_prime", "eta"}


@dataclass(frozen=True)
class Material:
    """A homogeneous translucent medium.

    Attributes
    ----------
    name : str
    sigma_a, sigma_s_prime : (3,) float64
        Absorption and reduced scattering coefficients per RGB channel, in mm^-1.
    eta : (3,) float64
        Index of refraction relative to the outside (>= 1).

    Examples
    --------
    >>> m = material_from_spec("Skin 1")
    >>> m.name, float(m.eta[0])
    ('skin1', 1.3)
    """

    name: str
    sigma_a: np.ndarray
    sigma_s_prime: np.ndarray
    eta: np.ndarray

    def profile(self, mm_per_unit: float) -> DipoleProfile:
        """The dipole in scene units: coefficients per mm times mm per unit."""
        return DipoleProfile.from_coefficients(self.sigma_a, self.sigma_s_prime, self.eta).scaled(mm_per_unit)

    def describe(self) -> dict:
        return {"name": self.name, "sigma_a_per_mm": [float(x) for x in self.sigma_a],
                "sigma_s_prime_per_mm": [float(x) for x in self.sigma_s_prime], "eta": [float(x) for x in self.eta]}


def _key(name: str) -> str:
    return re.sub(r"[\s_\-]+", "", str(name)).lower()


MEASURED = {k: Material(k, np.array(sa, float), np.array(ss, float), np.full(3, eta, float))
            for k, (ss, sa, eta) in _TABLE.items()}


def material_names() -> list[str]:
    return sorted(MEASURED)


def _rgb(value, what: str, where: str) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise PrtkitError(f"{where}: {what} must be one number or three numbers, got {value!r}") from None
    if a.size == 1:
        a = np.repeat(a, 3)
    if a.size != 3 or not np.all(np.isfinite(a)):
        raise PrtkitError(f"{where}: {what} must be one number or three finite numbers, got {value!r}")
    return a


def material_from_spec(spec, where: str = "subsurface") -> Material:
    """A `Material` from a name, a table (dict), a .toml file path or a `Material`; PrtkitError naming `where`.

    Examples
    --------
    >>> material_from_spec({"material": "marble", "eta": 1.3}).eta.tolist()
    [1.3, 1.3, 1.3]
    >>> material_from_spec("marbel")                       # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: subsurface: unknown material 'marbel' (known: apple, chicken1, ...)
    """
    if isinstance(spec, Material):
        return spec
    if isinstance(spec, (str, Path)) and str(spec).lower().endswith(".toml"):
        path = Path(spec)
        try:
            spec = tomllib.loads(path.read_text(encoding="utf-8"))
        except OSError as e:
            raise PrtkitError(f"{path}: cannot read material file ({e.strerror or e})") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
            raise PrtkitError(f"{path}: not a valid TOML material file ({e})") from None
        where = str(path)
    if isinstance(spec, str):
        k = _key(spec)
        if k not in MEASURED:
            raise PrtkitError(f"{where}: unknown material {spec!r} (known: {', '.join(material_names())}; or a "
                              f"table with sigma_a, sigma_s_prime, eta)")
        return MEASURED[k]
    if not isinstance(spec, dict):
        raise PrtkitError(f"{where}: a material is a name or a table, got {type(spec).__name__}")
    unknown = set(spec) - _KEYS
    if unknown:
        raise PrtkitError(f"{where}: unknown material key(s) {', '.join(sorted(unknown))} "
                          f"(known: {', '.join(sorted(_KEYS))})")
    base = material_from_spec(spec["material"], where) if "material" in spec else None
    if base is None and not {"sigma_a", "sigma_s_prime"} <= set(spec):
        raise PrtkitError(f"{where}: a material table needs sigma_a and sigma_s_prime (per mm), or `material`")
    sa = _rgb(spec["sigma_a"], "sigma_a", where) if "sigma_a" in spec else base.sigma_a
    ss = _rgb(spec["sigma_s_prime"], "sigma_s_prime", where) if "sigma_s_prime" in spec else base.sigma_s_prime
    eta = _rgb(spec["eta"], "eta", where) if "eta" in spec else (base.eta if base is not None else np.full(3, 1.3))
    if sa.min() < 0 or ss.min() < 0:
        raise PrtkitError(f"{where}: sigma_a and sigma_s_prime must not be negative, got sigma_a {sa.tolist()}, "
                          f"sigma_s_prime {ss.tolist()}")
    if np.any(sa + ss <= 0):
        raise PrtkitError(f"{where}: sigma_a + sigma_s_prime must be positive in every channel (an empty medium "
                          f"has no subsurface scattering)")
    if eta.min() < 1 or eta.max() > 4:
        raise PrtkitError(f"{where}: eta must be in [1, 4] (index of the medium relative to the outside), "
                          f"got {eta.tolist()}")
    name = str(spec.get("name", base.name if base is not None else "custom"))
    return Material(name, sa, ss, eta)
