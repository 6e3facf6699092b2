"""The lighting-coefficients JSON file, "prtkit.sh" version 1 (docs/lighting.md, "Coefficient files").

    {"format": "prtkit.sh", "version": 1, "order": N,
     "convention": "real-orthonormal-condon-shortley, +Y up", "quantity": "radiance",
     "coefficients": [[r, g, b], ...],          # N*N rows, index l*l + l + m
     "source": "...", "window": "...", ...}      # free metadata

Every part of prtkit that takes lighting from a file reads it through `load_coeffs`.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError

__all__ = ["FORMAT", "VERSION", "CONVENTION", "save_coeffs", "load_coeffs"]

FORMAT = "prtkit.sh"
VERSION = 1
CONVENTION = "real-orthonormal-condon-shortley, +Y up"
_QUANTITIES = ("radiance", "irradiance")
_RESERVED = ("format", "version", "order", "convention", "quantity", "coefficients")
#: Largest coefficient magnitude read: relighting sums order**2 products in float32 (max 3.4e38), so larger
#: values overflow to infinity there; real radiance is many orders of magnitude below.
MAX_COEFFICIENT = 1e30


def save_coeffs(path: str | Path, coeffs, quantity: str = "radiance", **meta) -> Path:
    """Write lighting coefficients as a prtkit.sh JSON file (atomically).

    Parameters
    ----------
    path : str or Path
    coeffs : (order**2, 3) array
        RGB SH coefficients, SH axis first (a (order**2,) array is taken as grey).
    quantity : {"radiance", "irradiance"}
    **meta
        JSON-serialisable extras stored beside the coefficients, e.g. source="probe.hdr", window="none".

    Returns
    -------
    Path written.

    Examples
    --------
    >>> save_coeffs("sky.json", np.zeros((9, 3)), source="test")    # doctest: +SKIP
    """
    c = np.asarray(coeffs, dtype=np.float64)
    if c.ndim == 1:
        c = np.repeat(c[:, None], 3, axis=1)
    order = int(round(np.sqrt(c.shape[0]))) if c.ndim == 2 else 0
    if c.ndim != 2 or c.shape[1] != 3 or order < 1 or order * order != c.shape[0]:
        raise PrtkitError(f"coefficients to write to {path} must have shape (order**2, 3), got {np.shape(coeffs)}")
    if not np.all(np.isfinite(c)):
        raise PrtkitError(f"coefficients to write to {path} contain NaN or infinite values")
    if quantity not in _QUANTITIES:
        raise PrtkitError(f"quantity must be one of {_QUANTITIES}, got {quantity!r}")
    clash = [k for k in meta if k in _RESERVED]
    if clash:
        raise PrtkitError(f"metadata keys {clash} are reserved in a prtkit.sh file")
    doc = {"format": FORMAT, "version": VERSION, "order": order, "convention": CONVENTION,
           "quantity": quantity, "coefficients": c.tolist()}
    doc.update(meta)
    try:
        text = json.dumps({**doc, "coefficients": "@ROWS@"}, indent=1)
    except TypeError as e:
        raise PrtkitError(f"metadata for {path} is not JSON-serialisable: {e}") from e
    # one [r, g, b] row per line: readable, and json.dumps writes floats that read back bit for bit
    rows = ",\n  ".join(json.dumps(r) for r in doc["coefficients"])
    text = text.replace('"@ROWS@"', "[\n  " + rows + "\n ]", 1)
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(text + "\n")
    return path


def load_coeffs(path: str | Path) -> tuple[np.ndarray, dict]:
    """Read a prtkit.sh JSON file.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    coeffs : (order**2, 3) float64
        RGB SH coefficients in prtkit's convention (Condon-Shortley phase, +Y-up world).
    meta : dict
        Every other field of the file, including "order" and "quantity".

    Raises
    ------
    PrtkitError
        Missing file, invalid JSON, another format or version, or coefficients of the wrong shape.

    Examples
    --------
    >>> coeffs, meta = load_coeffs("sky.json")     # doctest: +SKIP
    >>> coeffs.shape, meta["quantity"]                # doctest: +SKIP
    ((9, 3), 'radiance')
    """
    path = Path(path)
    if not path.is_file():
        raise PrtkitError(f"{path}: no such file")
    try:
        doc = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise PrtkitError(f"{path}: not valid JSON ({e})") from None
    except RecursionError:
        raise PrtkitError(f"{path}: JSON nested too deeply to be a coefficients file") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise PrtkitError(f"{path}: not a prtkit.sh coefficients file (\"format\" is not \"{FORMAT}\")")
    if doc.get("version") != VERSION:
        raise PrtkitError(f"{path}: unsupported prtkit.sh version {doc.get('version')!r} (this prtkit reads {VERSION})")
    if doc.get("convention", CONVENTION) != CONVENTION:
        raise PrtkitError(f"{path}: coefficients use convention {doc.get('convention')!r}, expected {CONVENTION!r}")
    try:
        c = np.asarray(doc["coefficients"], dtype=np.float64)
    except (KeyError, TypeError, ValueError) as e:
        raise PrtkitError(f"{path}: \"coefficients\" missing or not a list of [r, g, b] numbers") from e
    order = doc.get("order")
    if not isinstance(order, int) or order < 1 or c.shape != (order * order, 3):
        raise PrtkitError(f"{path}: \"coefficients\" has shape {c.shape}, expected ({order}**2, 3) for order {order!r}")
    if not np.all(np.isfinite(c)):
        raise PrtkitError(f"{path}: coefficients contain NaN or infinite values")
    if np.abs(c).max() > MAX_COEFFICIENT:
        raise PrtkitError(f"{path}: coefficient {np.abs(c).max():.3g} is beyond {MAX_COEFFICIENT:.0e}; lighting "
                          "and images are computed in float32, where it overflows")
    if doc.get("quantity", "radiance") not in _QUANTITIES:
        raise PrtkitError(f"{path}: unknown quantity {doc.get('quantity')!r}")
    meta = {k: v for k, v in doc.items() if k != "coefficients"}
    return c, meta
