"""What the renderer draws from: a .prt bake or a .prtc compressed bake, told apart by the file itself.

Both carry the same geometry fields (mesh, UVs, texel layout, albedo); they differ in how exit radiance is
computed, and `prtkit.render.exit_radiance` dispatches on the type: a dot product with the stored transfer, or
the CPCA reconstruction (`prtkit.compress.exit_radiance`, which the compression area owns).
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.prtfile import PRTData, load_prt
from .relight import exit_radiance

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
            if "header" in z.files and z["header"].dtype == np.uint8 and z["header"].size < 1 << 24:
                header = json.loads(bytes(z["header"]).decode("utf-8"))
                fmt = header.get("format", "") if isinstance(header, dict) else ""
                if fmt in ("prtkit.prt", "prtkit.prtc", "prtkit.prtm", "prtkit.prtmc", "prtkit.prtl",
                           "prtkit.prtlc"):
                    return fmt.split(".")[1]
    except (OSError, ValueError, zipfile.BadZipFile, EOFError, KeyError, UnicodeDecodeError, RecursionError):
        pass
    if path.suffix.lower() in (".prt", ".prtc", ".prtm", ".prtmc", ".prtl", ".prtlc"):
        return path.suffix.lower()[1:]  # let the loader name the problem
    raise PrtkitError(f"{path}: not a prtkit .prt, .prtc, .prtm, .prtmc, .prtl or .prtlc file")


def load_transfer(path):
    """Load a .prt (PRTData), .prtc (PRTCData), .prtm (MatrixData), .prtmc or a .prt.zarr store (PRTData, its
    transfer read into memory: rendering and viewing need all of it), dispatching on the file's header."""
    fmt = file_format(path)
    if fmt in ("prtl", "prtlc"):  # light maps of local lights (prtkit.render.local_lights)
        from .local_lights import load_light_maps

        return load_light_maps(path)
    if fmt == "zarr":
        from ..io.zarrstore import load_zarr_bake

        return load_zarr_bake(path, lazy=False)
    if fmt == "prtmc":
        from ..compress.matrices import load_prtmc

        return load_prtmc(path)
    if fmt == "prtm":
        from ..io.matrixfile import load_prtm

        return load_prtm(path)
    if fmt == "prtc":
        from ..io.prtcfile import load_prtc

        return load_prtc(path)
    return load_prt(path)


def radiance_of(data, light, rotation=None, intensity: float = 1.0, bounce=None, eye=None) -> np.ndarray:
    """(n_samples, 3) float32 exit radiance of a PRTData or PRTCData (`prtkit.render.exit_radiance`), or of a
    MatrixData toward the eye (`prtkit.render.glossy`)."""
    from ..compress.matrices import CompressedMatrices
    from ..io.matrixfile import MatrixData

    if isinstance(data, (MatrixData, CompressedMatrices)):
        from .glossy import glossy_exit_radiance

        if eye is None:
            raise PrtkitError("a matrix bake (.prtm) is view dependent: give the viewer's eye")
        return glossy_exit_radiance(data, light, eye, rotation=rotation, intensity=intensity, bounce=bounce)
    return exit_radiance(data, light, rotation=rotation, intensity=intensity, bounce=bounce)
