"""Clustered PCA compression of transfer (Sloan, Hall, Hart, Snyder 2003; D3DX CompressPRTBuffer).

    compress(prt, clusters, vectors, mode='static'|'iterative', ...) -> PRTCData
    decompress(prtc) -> PRTData
    exit_radiance(prtc, light (order**2, 3), rotation=None) -> (n, 3) float32   (renders the compressed form)
    compression_error(prt, prtc) -> dict(sse, rel_rms, ...)

See docs/compression.md.
"""

from ..io.prtcfile import PRTCData, decompress, load_prtc, save_prtc
from .cpca import CPCAModel, allocate_vectors, fit_subspaces, iterative_cpca, static_cpca
from .kmeans import kmeans
from .metrics import compression_error
from .pipeline import MODES, WEIGHT_KINDS, compress
from .ratedistortion import sweep
from .relight import exit_radiance

__all__ = [
    "PRTCData", "decompress", "load_prtc", "save_prtc",
    "CPCAModel", "allocate_vectors", "fit_subspaces", "iterative_cpca", "static_cpca", "kmeans",
    "compression_error", "MODES", "WEIGHT_KINDS", "compress", "sweep", "exit_radiance",
]
