"""Chunked bakes on disk: a Zarr v3 store (`scene.prt.zarr/`) written chunk by chunk (docs/formats.md, "Chunked
bakes").

Layout (a Zarr v3 group; any Zarr v3 reader, e.g. `zarr.open_group` or `dask.array.from_zarr`, reads it):

    transfer        (n, c, order**2) float32, chunks of `chunk` samples (one chunk file per bake chunk)
    positions, normals, albedo (n, 3) float32; texel_coords (n, 2) int32; mesh_vertices, mesh_faces,
    mesh_uvs, object_ids: the small arrays of a `.prt` (written when the store is created)
    done/<k>        an empty file per finished chunk, created (atomically, by rename) after chunk k's data is
                    written: a chunk without its marker is baked again on resume
    attrs["prtkit"] the manifest: format, version, settings, scene hash, n, chunk, order, channels, texel
                    layout; attrs["prtkit_metadata"] the bake metadata once complete

A bake never holds more than a few chunks of transfer; readers (`load_zarr_bake`) open `transfer` lazily.
"""

from __future__ import annotations

import errno
import json
import os
from pathlib import Path

import numpy as np

from ..errors import PrtkitError

__all__ = ["FORMAT", "ZARR_SUFFIX", "is_zarr_bake", "read_manifest", "ZarrBakeStore", "load_zarr_bake",
           "manifest_differences"]

FORMAT = "prtkit.prt.zarr"
ZARR_SUFFIX = ".zarr"
VERSION = 1
#: Manifest keys that must agree for a resume (settings and scene decide the result; the rest its layout).
_RESUME_KEYS = ("settings", "scene_hash", "n", "chunk", "order", "channels", "texel_resolution")


def is_zarr_bake(path) -> bool:
    """Whether `path` is a directory holding a prtkit Zarr bake (or one being written)."""
    p = Path(path)
    return p.is_dir() and (p / "zarr.json").is_file()


def read_manifest(path) -> dict:
    """The manifest of a Zarr bake; PrtkitError naming the path if it is not one."""
    p = Path(path)
    try:
        meta = json.loads((p / "zarr.json").read_text())
        man = meta["attributes"]["prtkit"]
    except (OSError, ValueError, KeyError, TypeError):
        raise PrtkitError(f"{p}: not a prtkit Zarr bake (no zarr.json with a prtkit manifest)") from None
    if man.get("format") != FORMAT:
        raise PrtkitError(f"{p}: not a prtkit Zarr bake (format {man.get('format')!r})")
    return man


def manifest_differences(old: dict, new: dict) -> list[str]:
    """What differs between two manifests, in words (settings field by field)."""
    out = []
    for key in _RESUME_KEYS:
        a, b = old.get(key), new.get(key)
        if key == "settings" and isinstance(a, dict) and isinstance(b, dict):
            for k in sorted(set(a) | set(b)):
                if a.get(k) != b.get(k):
                    out.append(f"setting {k}: {a.get(k)!r} in the store, {b.get(k)!r} now")
        elif a != b:
            out.append(f"{key.replace('_', ' ')}: {a!r} in the store, {b!r} now" if key != "scene_hash"
                       else "the scene (its geometry, normals or albedo) differs from the one the store was "
                            "baked from")
    return out


class ZarrBakeStore:
    """Create or resume a chunked bake store.

    Parameters
    ----------
    path : path of the store directory (``*.prt.zarr``)
    manifest : dict with at least n, chunk, order, channels (see module docstring)
    small : dict name -> array, written once at creation (positions, normals, ...)

    A store that exists is resumed when its manifest agrees; otherwise PrtkitError names what differs.
    """

    def __init__(self, path, manifest: dict, small: dict):
        import zarr

        self.path = Path(path)
        man = dict(manifest, format=FORMAT, version=VERSION)
        self.n, self.chunk = int(man["n"]), int(man["chunk"])
        self.n_chunks = max(1, -(-self.n // self.chunk))
        if self.path.exists():
            if not is_zarr_bake(self.path):
                raise PrtkitError(f"{self.path}: exists and is not a prtkit Zarr bake; remove it or choose "
                                  f"another output")
            old = read_manifest(self.path)
            diff = manifest_differences(old, man)
            if diff:
                raise PrtkitError(f"{self.path}: cannot resume, the store was baked with other input: "
                                  + "; ".join(diff))
            self.group = zarr.open_group(str(self.path), mode="r+")
            self.resumed = True
        else:
            self.resumed = False
            try:
                self.group = zarr.open_group(str(self.path), mode="w-")
                self.group.create_array("transfer", shape=(self.n, man["channels"], man["order"] ** 2),
                                        chunks=(self.chunk, man["channels"], man["order"] ** 2), dtype="float32",
                                        fill_value=0.0)
                for name, a in small.items():
                    if a is not None:
                        a = np.asarray(a)
                        arr = self.group.create_array(name, shape=a.shape, dtype=a.dtype)
                        arr[...] = a
                (self.path / "done").mkdir()
                self.group.attrs["prtkit"] = man  # last: a store with a manifest has all its small arrays
            except OSError as e:
                raise _disk_error(self.path, e, 0, self.n_chunks) from None
        self.done_dir = self.path / "done"

    def done(self) -> set[int]:
        """Indices of the finished chunks."""
        return {int(p.name) for p in self.done_dir.iterdir() if p.name.isdigit()}

    def bounds(self, k: int) -> tuple[int, int]:
        return k * self.chunk, min(self.n, (k + 1) * self.chunk)

    def write(self, k: int, rows: np.ndarray) -> None:
        """Write chunk k's transfer, then its marker (data first: a marker always means complete data)."""
        a, b = self.bounds(k)
        try:
            self.group["transfer"][a:b] = rows
            tmp = self.done_dir / f".{k}.tmp"
            with open(tmp, "wb") as f:
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, self.done_dir / str(k))
        except OSError as e:
            raise _disk_error(self.path, e, len(self.done()), self.n_chunks) from None

    def finish(self, metadata: dict) -> None:
        """Record the bake metadata: the store is complete."""
        self.group.attrs["prtkit_metadata"] = json.loads(json.dumps(metadata, default=str))


def _disk_error(path: Path, e: OSError, done: int, total: int) -> PrtkitError:
    if e.errno in (errno.ENOSPC, errno.EDQUOT):
        return PrtkitError(f"{path}: the disk is full ({done} of {total} chunks finished and kept); free space "
                           f"and run the same command again to resume")
    return PrtkitError(f"{path}: cannot write the bake store ({e.strerror or e})")


def load_zarr_bake(path, lazy: bool = True):
    """A complete Zarr bake as PRTData; `transfer` is the lazy zarr array when `lazy` (slice it per chunk),
    else a NumPy array.

    Raises PrtkitError when the store is incomplete (some chunks missing: rerun the bake to resume).
    """
    import zarr

    from .prtfile import PRTData

    p = Path(path)
    man = read_manifest(p)
    g = zarr.open_group(str(p), mode="r")
    if "prtkit_metadata" not in g.attrs:
        n_done = len([x for x in (p / "done").iterdir() if x.name.isdigit()]) if (p / "done").is_dir() else 0
        total = max(1, -(-int(man["n"]) // int(man["chunk"])))
        raise PrtkitError(f"{p}: the bake is incomplete ({n_done} of {total} chunks); run the bake again to "
                          f"resume it")

    def get(name):
        return np.asarray(g[name][...]) if name in g else None

    transfer = g["transfer"] if lazy else np.asarray(g["transfer"][...])
    res = man.get("texel_resolution")
    data = PRTData(transfer=transfer, order=int(man["order"]), sample_kind=man["sample_kind"],
                   positions=get("positions"), normals=get("normals"), albedo=get("albedo"),
                   albedo_applied=bool(man["albedo_applied"]), bounces=None, mesh_vertices=get("mesh_vertices"),
                   mesh_faces=get("mesh_faces"), mesh_uvs=get("mesh_uvs"),
                   texel_resolution=None if res is None else tuple(res), texel_coords=get("texel_coords"),
                   object_ids=get("object_ids"), metadata=dict(g.attrs["prtkit_metadata"]))
    return data
