"""The viewer payload of a matrix bake (.prtm, .prtmc): glossy, view-dependent shading in the page (docs/glossy.md).

The page shades a "glossy" set from the CPCA-compressed matrices (prtkit.compress.matrices; a .prtm is
compressed here): per cluster it computes M_k l and B_kj l at each light change, per vertex it sums them with the
vertex's weights into the incident radiance and evaluates the Lambert term about n and the BRDF's lobe about
the reflected view direction (three-prt's GlossyPRTMaterial, the page's copy of prtkit.render.glossy).

Besides the glossy set the payload keeps the bake's Lambert term as a diffuse set (prtkit.render.glossy
.diffuse_transfer: the same surfaces seen as diffuse) and the unshadowed diffuse set from the normals, so the
page compares glossy against diffuse. The glossy set in the manifest:

=================  ========================================================================================
key                value
=================  ========================================================================================
kind               "glossy"
orderOut           n_out (the manifest's `order` is n_in, the light's bands)
channels           1 or 3
clusters, vectors  K, N; weightAttributes A = ceil(N / 4)
clusterIds         (n,) uint8 or uint16
weights            (n, 4 A) float32, zero-padded
basis              (K, 1 + N, c, n_out^2, n_in^2) float32, each cluster's mean first
lobeIds            (n,) uint8: which of `lobes` shades the vertex (its scene object's BRDF)
diffuseZH          n_out numbers sqrt(4 pi / (2l + 1)) c_l / pi (c: the clamped cosine's ZH)
lobes              per BRDF: zh (n_out numbers sqrt(4 pi / (2l + 1)) g_l), fresnelF0 (rho_s or 0), brdf
=================  ========================================================================================
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import MAX_VIEW_ORDER, Payload, build_payload

__all__ = ["MAX_GLOSSY_ORDER", "MAX_GLOSSY_LOBES", "glossy_payload", "glossy_set_arrays"]

#: three-prt's limits (GlossyPRTMaterial.ts: MAX_GLOSSY_ORDER, MAX_GLOSSY_LOBES).
MAX_GLOSSY_ORDER = 10
MAX_GLOSSY_LOBES = 8


def glossy_set_arrays(c, name: str = "bake") -> dict:
    """What the page's glossy shader reads of the compressed matrices `c` (module docstring's table).

    Returns
    -------
    dict with basis (K, 1 + N, c, n_out^2, n_in^2) float32, weights (n, 4A) float32, clusterIds, lobeIds
    (n,) uint8, diffuseZH (n_out,), lobes (list of dict), K, N, A.

    Examples
    --------
    >>> from prtkit.compress.matrices import compress_matrices
    >>> from prtkit.io.matrixfile import MatrixData
    >>> m = MatrixData(order=2, order_out=2, sample_kind="points", positions=np.zeros((8, 3)),
    ...                normals=np.ones((8, 3)), albedo=np.ones((8, 3)),
    ...                transfer=np.random.default_rng(0).normal(size=(8, 1, 4, 4)).astype(np.float32))
    >>> a = glossy_set_arrays(compress_matrices(m, clusters=2, vectors=3))
    >>> a["basis"].shape, a["weights"].shape, a["A"]
    ((2, 4, 1, 4, 4), (8, 4), 1)
    """
    from ..render.glossy import shading_tables

    K, N = c.basis.shape[0], c.basis.shape[1]
    A = max(1, -(-N // 4))
    w = np.zeros((c.n_samples, 4 * A), np.float32)
    w[:, :N] = c.decoded_weights()
    tables = shading_tables(c, name)
    if len(tables["lobes"]) > MAX_GLOSSY_LOBES:
        raise PrtkitError(f"{name}: the viewer shades at most {MAX_GLOSSY_LOBES} BRDFs, the bake has "
                          f"{len(tables['lobes'])}")
    return {"basis": np.ascontiguousarray(np.concatenate([c.means[:, None], c.basis], axis=1), np.float32),
            "weights": w, "clusterIds": c.cluster_ids.astype(np.uint8 if K <= 256 else np.uint16),
            **tables, "K": int(K), "N": int(N), "A": int(A)}


def glossy_payload(data, name: str = "bake", probes: list[dict] | None = None, clusters: int = 32,
                   vectors: int = 8, server_api: str | None = None, show_progress: bool = True,
                   daylight: dict | None = None) -> Payload:
    """The viewer payload of a MatrixData (.prtm, compressed here) or CompressedMatrices (.prtmc).

    Parameters
    ----------
    data : MatrixData or CompressedMatrices
        A vertex bake of a mesh.
    name, probes, server_api, show_progress, daylight : as in `prtkit.viewer.build_payload`.
    clusters, vectors : int
        CPCA size for a .prtm (static mode), clamped to the bake's size.

    Returns
    -------
    Payload whose default set is "glossy" (module docstring), plus "total" (the Lambert term) and
    "unshadowed".
    """
    from ..compress.matrices import CompressedMatrices, compress_matrices
    from ..io.matrixfile import MatrixData
    from ..io.prtfile import PRTData
    from ..render.glossy import diffuse_transfer

    if not isinstance(data, (MatrixData, CompressedMatrices)):
        raise PrtkitError(f"{name}: not a matrix bake (got {type(data).__name__})")
    if data.sample_kind != "vertices":
        raise PrtkitError(f"{name}: the viewer shades matrix bakes of vertices; this one is a "
                          f"{data.sample_kind!r} bake")
    if data.order > MAX_VIEW_ORDER or data.order_out > MAX_GLOSSY_ORDER:
        raise PrtkitError(f"{name}: orders {data.order} -> {data.order_out} are above the viewer's limits "
                          f"({MAX_VIEW_ORDER} for the light, {MAX_GLOSSY_ORDER} for the incident radiance)")
    if isinstance(data, MatrixData):
        data.validate(name)
        K = max(1, min(int(clusters), data.n_samples))
        N = max(0, min(int(vectors), data.n_channels * data.order_out ** 2 * data.order ** 2))
        comp = compress_matrices(data, clusters=K, vectors=N)
        diffuse = diffuse_transfer(data)
    else:
        comp = data.validate(name)
        diffuse = diffuse_transfer(comp)
    geo = comp.geometry()
    lambert = PRTData(**{**geo, "albedo_applied": False, "metadata": dict(comp.metadata)}, transfer=diffuse)
    p = build_payload(lambert, name=name, probes=probes, compress=False, server_api=server_api,
                      show_progress=show_progress, daylight=daylight)
    for s in p.manifest["sets"]:
        if s["id"] == "total":
            s["label"] = "diffuse only (the bake's Lambert term)"
    g = glossy_set_arrays(comp, name)
    info = comp.metadata.get("compression", {})
    err = info.get("rel_rms")
    extra = f", rel. RMS {100 * err:.2f}%" if isinstance(err, (int, float)) else ""
    p.manifest["sets"].insert(0, {
        "id": "glossy", "label": f"glossy ({g['K']} clusters, {g['N']} matrices{extra})", "kind": "glossy",
        "orderOut": int(comp.order_out), "channels": int(comp.n_channels), "clusters": g["K"], "vectors": g["N"],
        "weightAttributes": g["A"],
        "clusterIds": p.add_array("sets/glossy_ids.bin", g["clusterIds"]),
        "weights": p.add_array("sets/glossy_weights.bin", g["weights"]),
        "basis": p.add_array("sets/glossy_basis.bin", g["basis"]),
        "lobeIds": p.add_array("sets/glossy_lobes.bin", g["lobeIds"]),
        "diffuseZH": g["diffuseZH"], "lobes": g["lobes"]})
    p.manifest["defaultSet"] = "glossy"
    p.manifest["orderOut"] = int(comp.order_out)
    return p
