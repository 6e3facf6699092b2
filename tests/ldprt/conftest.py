"""Synthetic vertex bakes on a sphere for the LDPRT tests (real bakes are in the benchmarks)."""

import numpy as np

from prtkit.io.prtfile import PRTData
from prtkit.scene.shapes import sphere_mesh


def sphere_prt(transfer_of_normals, order, subdivisions=2, albedo_applied=True) -> PRTData:
    """A vertex PRTData on a unit sphere whose transfer is transfer_of_normals(normals (V, 3)) -> (V, c, n)."""
    v, f, _ = sphere_mesh(1.0, subdivisions)
    n = v / np.linalg.norm(v, axis=1, keepdims=True)
    t = np.asarray(transfer_of_normals(n), dtype=np.float32)
    return PRTData(transfer=t, order=order, sample_kind="vertices", positions=v.astype(np.float32),
                   normals=n.astype(np.float32), albedo=np.full((len(v), 3), 0.8, np.float32),
                   albedo_applied=albedo_applied, mesh_vertices=v.astype(np.float32),
                   mesh_faces=f.astype(np.int32), metadata={"mode": "synthetic"})


def random_transfer(k, c, order, seed=0, decay=0.35):
    """(k, c, order**2) random transfer vectors whose bands decay like a smooth visibility function's."""
    rng = np.random.default_rng(seed)
    band = np.repeat(np.arange(order), 2 * np.arange(order) + 1)
    return rng.standard_normal((k, c, order * order)) * np.exp(-decay * band)
