"""Turning a fitted CPCA model into the stored form (.prtc): float32 or int16 weights, cluster ids.

int16 weights follow D3DX's NormalizeData: per cluster and vector the scale s_ki = max_p |w_pi| is folded into
the basis (b'_ki = s_ki b_ki) and the weight is stored as q = round(32767 w / s_ki), so q / 32767 lies in
[-1, 1]. The rounding error of each weight is at most half a step, s_ki / (2 * 32767); with orthonormal b_ki
the squared reconstruction error of sample p grows by at most sum_i (s_ki / 65534)^2.
"""

from __future__ import annotations

import numpy as np

from ..io.prtcfile import INT16_SCALE, PRTCData
from ..io.prtfile import PRTData
from .cpca import CPCAModel

__all__ = ["encode", "int16_error_bound", "flatten_transfer", "int16_weights"]


def flatten_transfer(prt: PRTData) -> np.ndarray:
    """(n, c * order**2) float32 view of the transfer: the vectors CPCA clusters (all channels together)."""
    t = prt.transfer
    return np.ascontiguousarray(t.reshape(t.shape[0], -1), dtype=np.float32)


def int16_error_bound(weight_scale: np.ndarray, cluster_ids: np.ndarray) -> np.ndarray:
    """Largest extra squared error per sample from int16 rounding: sum_i (s_{c_p,i} / 65534)^2, (n,) float64."""
    half = weight_scale.astype(np.float64) / (2.0 * INT16_SCALE)
    return np.einsum("ki,ki->k", half, half)[cluster_ids.astype(np.int64)]


def int16_weights(w: np.ndarray, labels: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(q (n, N) int16, scale (K, N) float64): D3DX NormalizeData of the weights w (n, N) of samples in clusters
    `labels` (module docstring): s_ki = max_p |w_pi| over cluster k (1 where all are zero), q = round(32767 w / s).
    The basis must be multiplied by the scale for q / 32767 to stand for w.

    Examples
    --------
    >>> q, s = int16_weights(np.array([[0.5, 0.0], [-0.25, 0.0]]), np.array([0, 0]), 1)
    >>> q.tolist(), s.tolist()
    ([[32767, 0], [-16384, 0]], [[0.5, 1.0]])
    """
    scale = np.zeros((k, w.shape[1]))
    np.maximum.at(scale, labels, np.abs(w))
    scale[scale <= 0.0] = 1.0                      # unused or all-zero weights: nothing to normalise
    q = np.rint(w / scale[labels] * INT16_SCALE)
    return np.clip(q, -INT16_SCALE, INT16_SCALE).astype(np.int16), scale


def encode(model: CPCAModel, x: np.ndarray | None, prt: PRTData, weights: str = "float32",
           metadata: dict | None = None, w: np.ndarray | None = None) -> PRTCData:
    """Store `model` (fitted on x = flatten_transfer(prt)) as a PRTCData with the geometry of `prt`.

    Parameters
    ----------
    model : CPCAModel
    x : (n, D) float32
    prt : PRTData
        Source of order, channels and the geometry fields.
    weights : {'float32', 'int16'}
    metadata : dict, optional
        Stored as metadata["compression"] beside prt.metadata.
    w : (n, Nmax) float64, optional
        The projections `model.weights(x)`, when computed elsewhere (out of core, chunk by chunk; x is then
        not needed).
    """
    k, nmax, d = model.basis.shape
    c, n2 = prt.n_channels, prt.order ** 2
    w = model.weights(x) if w is None else w
    basis = model.basis.copy()
    if weights == "int16":
        wq, scale = int16_weights(w, model.labels, k)
        basis *= scale[:, :, None]
    elif weights == "float32":
        scale = np.ones((k, nmax))
        wq = w.astype(np.float32)
    else:
        raise ValueError(f"weights must be 'float32' or 'int16', got {weights!r}")
    meta = dict(prt.metadata)
    if metadata is not None:
        meta["compression"] = metadata
    return PRTCData(
        means=model.means.reshape(k, c, n2).astype(np.float32),
        basis=basis.reshape(k, nmax, c, n2).astype(np.float32),
        n_vectors=model.n_vectors.astype(np.int32),
        cluster_ids=model.labels.astype(np.uint8 if k <= 256 else np.uint16),
        weights=wq, weight_scale=scale.astype(np.float32),
        **{**prt.geometry(), "order": int(prt.order), "albedo_applied": bool(prt.albedo_applied), "metadata": meta},
    )
