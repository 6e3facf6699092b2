"""The .prtm file: transfer matrices per sample (glossy PRT; docs/formats.md, "Matrix bakes").

The same container and shared fields as .prt (prtkit.io.npzfile, prtkit.io.samples), with `transfer` a matrix
per sample and channel, mapping distant light of order `order` (n_in) to incident radiance of order `order_out`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from .container import SampleContainer
from .samples import SampleGeometry, check_real_array

__all__ = ["MatrixData", "PRTM_FILE", "save_prtm", "load_prtm", "FORMAT_VERSION"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class MatrixData(SampleGeometry):
    """Transfer matrices per sample: L_in(p)[:, ch] = transfer[p, ch] @ light[:, ch] (c = 1: broadcast).

    Attributes
    ----------
    transfer : (n, c, order_out**2, order**2) float32
        Incident-radiance transfer (shadowed, interreflected); the sample's own BRDF is not applied.
    bounces : (b, n, c, order_out**2, order**2) float32 or None
        Parts: 0 the sky, k the k-th bounce; their sum is `transfer`.
    order_out : int
    order, sample_kind, positions, normals, albedo, ... : see SampleGeometry (`order` is n_in).

    Examples
    --------
    >>> m = MatrixData(order=2, order_out=3, transfer=np.zeros((1, 1, 9, 4), np.float32), sample_kind="points",
    ...                positions=np.zeros((1, 3)), normals=np.ones((1, 3)), albedo=np.ones((1, 3)))
    >>> m.validate().n_samples
    1
    """

    transfer: np.ndarray
    order_out: int
    bounces: np.ndarray | None = None

    @property
    def n_samples(self) -> int:
        return int(self.transfer.shape[0])

    @property
    def n_channels(self) -> int:
        return int(self.transfer.shape[1])

    def validate(self, source: str = "MatrixData") -> "MatrixData":
        """Check shapes, dtypes and finiteness; raise PrtkitError naming `source` on any problem."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        self.validate_order(bad)
        if isinstance(self.order_out, bool) or not isinstance(self.order_out, (int, np.integer)) \
                or not 1 <= self.order_out <= 64:
            bad(f"order_out must be an integer in 1..64, got {self.order_out!r}")
        t = self.transfer
        want = (self.order_out ** 2, self.order ** 2)
        if not isinstance(t, np.ndarray) or t.ndim != 4 or t.shape[2:] != want or t.shape[1] not in (1, 3):
            bad(f"transfer must have shape (n, 1 or 3, {want[0]}, {want[1]}), got {getattr(t, 'shape', None)}")
        check_real_array(t, "transfer", bad)
        self.validate_geometry(t.shape[0], bad)
        if self.bounces is not None:
            if not isinstance(self.bounces, np.ndarray) or self.bounces.ndim != 5 or self.bounces.shape[1:] != t.shape:
                bad(f"bounces must have shape (b,) + {t.shape}, got {getattr(self.bounces, 'shape', None)}")
            check_real_array(self.bounces, "bounces", bad)
        return self


#: The .prtm format in the shared container (prtkit.io.container).
PRTM_FILE = SampleContainer(format="prtkit.prtm", version=FORMAT_VERSION,
                            arrays={"transfer": np.float32, "bounces": np.float32}, required=("transfer",),
                            header_ints=("order_out",))


def save_prtm(path, data: MatrixData) -> Path:
    """Write `data` to `path` (.prtm) atomically (arrays are streamed into the archive, not copied whole)."""
    return PRTM_FILE.save(path, data)


def load_prtm(path) -> MatrixData:
    """Read a .prtm file; PrtkitError naming the file if it is missing, corrupt or of another version."""
    return PRTM_FILE.load(path, MatrixData)
