"""Light probes shipped inside the package (src/prtkit/data/, credits in data/SOURCES.md)."""

from __future__ import annotations

from pathlib import Path

from ..errors import PrtkitError

__all__ = ["BUNDLED_PROBES", "bundled_probe"]

#: name -> file in prtkit/data: small (256 x 128) equirect Radiance files from the USC ICT probe gallery.
BUNDLED_PROBES = {
    "uffizi": "uffizi_latlong_256x128.hdr",   # the Uffizi Gallery, the capture in Ramamoorthi & Hanrahan's table
    "grace": "grace_latlong_256x128.hdr",     # a newer Grace Cathedral photograph (not R&H's)
}

_DATA = Path(__file__).resolve().parents[1] / "data"


def bundled_probe(name: str = "uffizi") -> Path:
    """Path of a probe shipped with prtkit.

    Examples
    --------
    >>> bundled_probe("uffizi").name
    'uffizi_latlong_256x128.hdr'
    """
    if name not in BUNDLED_PROBES:
        raise PrtkitError(f"unknown bundled probe {name!r}; available: {', '.join(BUNDLED_PROBES)}")
    path = _DATA / BUNDLED_PROBES[name]
    if not path.is_file():
        raise PrtkitError(f"bundled probe file {path} is missing from the installation")
    return path
