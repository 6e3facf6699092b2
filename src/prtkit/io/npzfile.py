"""The container both .prt and .prtc use: a NumPy .npz archive with a JSON header (docs/formats.md).

The header is stored as the uint8 array `header` holding UTF-8 JSON with at least `format` and `version`.
Writing is atomic; reading names the file in every error and never unpickles. Before anything is decoded, each
array's .npy header is read: its dtype must be a plain number type (no strings, objects, complex), the bytes
it claims must be stored in the archive, and their total must pass `prtkit._util.check_memory`.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np

from .._util import atomic_path, check_memory, format_bytes
from ..errors import PrtkitError

__all__ = ["write_npz", "read_npz"]


def write_npz(path, header: dict, arrays: dict[str, np.ndarray]) -> Path:
    """Write `arrays` and the JSON `header` to `path` atomically (no half-written file on failure)."""
    payload = {"header": np.frombuffer(json.dumps(header).encode("utf-8"), dtype=np.uint8)}
    payload.update({name: np.ascontiguousarray(a) for name, a in arrays.items()})
    path = Path(path)
    with atomic_path(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **payload)
    return path


def read_npz(path, fmt: str, version: int, names) -> tuple[dict, dict[str, np.ndarray]]:
    """Read the header and the arrays in `names` present in `path`.

    Parameters
    ----------
    path : path-like
    fmt : str
        Expected header `format`, e.g. "prtkit.prt"; the file's suffix for messages is taken from it.
    version : int
        The only header `version` accepted.
    names : iterable of str
        Arrays to load (missing ones are simply absent from the result).

    Returns
    -------
    header : dict
    arrays : dict of name -> ndarray

    Raises
    ------
    PrtkitError
        Missing file, not an npz archive, no or bad header, another format or version.
    """
    path = Path(path)
    kind = "." + fmt.split(".")[-1]
    if not path.is_file():
        raise PrtkitError(f"{path}: no such file")
    if not zipfile.is_zipfile(path):
        raise PrtkitError(f"{path}: not a readable {kind} file (not an .npz archive)")
    _check_array_headers(path, kind, ["header", *names])
    try:
        with np.load(path, allow_pickle=False) as z:
            if "header" not in z.files:
                raise PrtkitError(f"{path}: not a prtkit {kind} file (no header)")
            header = json.loads(bytes(z["header"]).decode("utf-8"))
            arrays = {name: z[name] for name in names if name in z.files}
    except PrtkitError:
        raise
    except (OSError, ValueError, zipfile.BadZipFile, json.JSONDecodeError, EOFError, KeyError,
            UnicodeDecodeError, RecursionError) as e:
        raise PrtkitError(f"{path}: not a readable {kind} file ({type(e).__name__}: {e})") from None
    if not isinstance(header, dict):
        raise PrtkitError(f"{path}: not a prtkit {kind} file (its header is a JSON {type(header).__name__}, "
                          "not an object)")
    if header.get("format") != fmt:
        got = header.get("format") if isinstance(header, dict) else None
        raise PrtkitError(f"{path}: not a prtkit {kind} file (format {got!r})")
    if header.get("version") != version:
        raise PrtkitError(f"{path}: {kind} version {header.get('version')} is not supported "
                          f"(this prtkit reads version {version})")
    return header, arrays


def _check_array_headers(path: Path, kind: str, names) -> None:
    """Read the .npy headers of `names` in the archive (not the data) and refuse bad dtypes, sizes the archive
    does not hold, and a total above the memory limit."""
    total = 0
    try:
        with zipfile.ZipFile(path) as zf:
            for name in names:
                try:
                    info = zf.getinfo(name + ".npy")
                except KeyError:
                    continue
                with zf.open(info) as fh:
                    version = np.lib.format.read_magic(fh)
                    shape, _, dtype = (np.lib.format.read_array_header_1_0(fh) if version == (1, 0)
                                       else np.lib.format.read_array_header_2_0(fh))
                    header_len = fh.tell()
                if dtype.hasobject or dtype.kind not in "biuf":
                    raise PrtkitError(f"{path}: array {name!r} holds {dtype.str} values, not numbers")
                nbytes = int(np.prod(shape, dtype=object)) * dtype.itemsize
                if nbytes > info.file_size - header_len:
                    raise PrtkitError(f"{path}: array {name!r} claims shape {tuple(shape)} ({format_bytes(nbytes)}) "
                                      f"but the file stores {format_bytes(info.file_size - header_len)} "
                                      f"(corrupt or truncated {kind} file)")
                total += nbytes
    except PrtkitError:
        raise
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as e:
        raise PrtkitError(f"{path}: not a readable {kind} file ({type(e).__name__}: {e})") from None
    check_memory(total, f"{path}: loading its arrays")
