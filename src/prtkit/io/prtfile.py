"""The .prt transfer file (docs/formats.md, ".prt").

A .prt is a NumPy .npz archive (uncompressed zip of .npy arrays) with a JSON header array `header`.
It holds everything the run-time needs to relight and render a bake: transfer vectors, the geometry the samples
live on, albedo, and metadata. Format version: FORMAT_VERSION; loading checks version and shapes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from .container import SampleContainer
from .samples import SAMPLE_KINDS, SampleGeometry, check_real_array

__all__ = ["FORMAT_VERSION", "SAMPLE_KINDS", "PRTData", "PRT_FILE", "save_prt", "load_prt"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class PRTData(SampleGeometry):
    """A baked transfer and what it lives on (the shared fields: `prtkit.io.samples.SampleGeometry`).

    Attributes
    ----------
    transfer : (n, c, order**2) float32
        Total transfer per sample: exit radiance of channel k is sum_i light[i, k'] * transfer[p, k, i], where
        k' = k for c == 3 and the light's channel k for c == 1 (monochrome transfer, broadcast over RGB).
    bounces : (b, n, c, order**2) float32 or None
        Per-bounce parts (bounce 0 = direct, shadowed or not); their sum equals `transfer`.
    order, sample_kind, positions, normals, albedo, albedo_applied, mesh_vertices, mesh_faces, mesh_uvs,
    texel_resolution, texel_coords, object_ids, metadata :
        See SampleGeometry.

    Examples
    --------
    >>> prt = PRTData(transfer=np.zeros((1, 1, 4), np.float32), order=2, sample_kind="points",
    ...               positions=np.zeros((1, 3)), normals=np.ones((1, 3)), albedo=np.ones((1, 3)))
    >>> prt.validate().n_samples
    1
    """

    transfer: np.ndarray
    bounces: np.ndarray | None = None

    @property
    def n_samples(self) -> int:
        return int(self.transfer.shape[0])

    @property
    def n_channels(self) -> int:
        return int(self.transfer.shape[1])

    def validate(self, source: str = "PRTData") -> "PRTData":
        """Check shapes, dtypes and finiteness; raise PrtkitError naming `source` on any problem."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        t = self.transfer
        self.validate_order(bad)
        if not isinstance(t, np.ndarray) or t.ndim != 3 or t.shape[2] != self.order ** 2 or t.shape[1] not in (1, 3):
            bad(f"transfer must have shape (n, 1 or 3, {self.order ** 2}), got {getattr(t, 'shape', None)}")
        check_real_array(t, "transfer", bad)
        if t.dtype.kind != "f":
            bad(f"transfer must be floating point, got {t.dtype.name}")
        self.validate_geometry(t.shape[0], bad)
        if self.bounces is not None:
            if not isinstance(self.bounces, np.ndarray) or self.bounces.ndim != 4 or self.bounces.shape[1:] != t.shape:
                bad(f"bounces must have shape (b,) + {t.shape}, got {getattr(self.bounces, 'shape', None)}")
            check_real_array(self.bounces, "bounces", bad)
        return self


#: The .prt format in the shared container (prtkit.io.container).
PRT_FILE = SampleContainer(format="prtkit.prt", version=FORMAT_VERSION,
                           arrays={"transfer": np.float32, "bounces": np.float32}, required=("transfer",))


def save_prt(path, data: PRTData) -> Path:
    """Write `data` to `path` (.prt) atomically: a failure never leaves a half-written file.

    Examples
    --------
    >>> save_prt("bunny.prt", data)        # doctest: +SKIP
    """
    return PRT_FILE.save(path, data)


def load_prt(path) -> PRTData:
    """Read a .prt file; raise PrtkitError naming the file if it is missing, corrupt or of another version."""
    return PRT_FILE.load(path, PRTData)
