"""What the renderer draws from: a .prt bake or a .prtc compressed bake, told apart by the file itself.

Both carry the same geometry fields (mesh, UVs, texel layout, albedo); they differ in how exit radiance is
computed: a dot product with the stored transfer (`relight.exit_radiance`) or the CPCA reconstruction
(`prtkit.compress.exit_radiance`, which the compression area owns).
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.prtfile import PRTData, load_prt
from .relight import exit_radiance, prepare_light

__all__ = ["load_transfer", "radiance_of", "file_format"]


def file_format(path) -> str:
    """'prt', 'prtc' (read from the archive's JSON header; the suffix is only a fallback) or 'zarr' (a chunked
    bake store, prtkit.io.zarrstore)."""
    from ..io.zarrstore import is_zarr_bake

    path = Path(path)
    if not path.exists():
        raise PrtkitError(f"{path}: no such file")
    if is_zarr_bake(path):
        return "zarr"
    if not path.is_file():
        raise PrtkitError(f"{path}: not a file")
    try:
        with np.load(path, allow_pickle=False) as z:
            if "header" in z.files:
                fmt = json.loads(bytes(z["header"]).decode("utf-8")).get("format", "")
                if fmt in ("prtkit.prt", "prtkit.prtc"):
                    return fmt.split(".")[1]
    except (OSError, ValueError, zipfile.BadZipFile, EOFError, KeyError, UnicodeDecodeError):
        pass
    if path.suffix.lower() in (".prt", ".prtc"):
        return path.suffix.lower()[1:]  # let the loader name the problem
    raise PrtkitError(f"{path}: not a prtkit .prt or .prtc file")


def load_transfer(path):
    """Load a .prt (PRTData), .prtc (PRTCData) or .prt.zarr store (PRTData, its transfer read into memory:
    rendering and viewing need all of it), dispatching on the file's header."""
    fmt = file_format(path)
    if fmt == "zarr":
        from ..io.zarrstore import load_zarr_bake

        return load_zarr_bake(path, lazy=False)
    if fmt == "prtc":
        from ..io.prtcfile import load_prtc

        return load_prtc(path)
    return load_prt(path)


def radiance_of(data, light, rotation=None, intensity: float = 1.0, bounce=None) -> np.ndarray:
    """(n_samples, 3) float32 exit radiance of a PRTData or PRTCData under SH `light` (see exit_radiance)."""
    if isinstance(data, PRTData):
        return exit_radiance(data, light, rotation=rotation, intensity=intensity, bounce=bounce)
    if bounce is not None and not (isinstance(bounce, str) and bounce.lower() == "all"):
        raise PrtkitError("a compressed .prtc holds only the total transfer; per-bounce images need the .prt")
    from ..compress import exit_radiance as cpca_exit_radiance

    L = prepare_light(light, data.order, rotation, intensity)
    return np.ascontiguousarray(cpca_exit_radiance(data, L), dtype=np.float32)
