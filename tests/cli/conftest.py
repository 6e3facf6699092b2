"""Fixtures for the CLI fault tests: a folder of bad inputs and a small valid bake to corrupt."""

from __future__ import annotations

import io
import json
import zipfile

import numpy as np
import pytest

from prtkit.io.prtfile import PRTData, save_prt
from prtkit.scene.shapes import plane_mesh


def small_prt(order: int = 2) -> PRTData:
    """A 5 x 5 vertex plane facing +Y with unshadowed-like transfer (values do not matter here)."""
    v, f, uv = plane_mesh((1.0, 1.0), 4)
    n = len(v)
    t = np.zeros((n, 1, order * order), np.float32)
    t[:, 0, 0] = 0.5
    return PRTData(transfer=t, order=order, sample_kind="vertices", positions=v.astype(np.float32),
                   normals=np.tile([0.0, 1.0, 0.0], (n, 1)).astype(np.float32),
                   albedo=np.full((n, 3), 0.5, np.float32), mesh_vertices=v.astype(np.float32),
                   mesh_faces=f, mesh_uvs=uv.astype(np.float32), metadata={"mode": "unshadowed"})


def _rewrite(src, dst, header=None, **arrays):
    """Copy the .npz `src` to `dst` with its JSON header and some arrays replaced (no validation)."""
    with np.load(src) as z:
        a = {k: z[k] for k in z.files}
    if header is not None:
        a["header"] = np.frombuffer(json.dumps(header).encode(), np.uint8)
    a.update(arrays)
    with open(dst, "wb") as fh:
        np.savez(fh, **a)


@pytest.fixture
def good_prt(tmp_path):
    """A small valid .prt in tmp_path."""
    path = tmp_path / "b.prt"
    save_prt(path, small_prt())
    return path


@pytest.fixture
def bad_inputs(tmp_path):
    """tmp_path filled with bad input files (one per case of test_bad_input.CASES) and a good `good.prt`."""
    d = tmp_path
    save_prt(d / "good.prt", small_prt())
    with np.load(d / "good.prt") as z:
        hdr = json.loads(bytes(z["header"]).decode())
        pos = z["positions"]
        tr = z["transfer"]
    scenes = {
        "neg_sphere.toml": "shape='sphere'\nradius=-1",
        "neg_box.toml": "shape='box'\nsize=[-1, 1, 1]",
        "inward.toml": "shape='box'\ninward='yes'",
        "frac_div.toml": "shape='plane'\ndivisions=2.5",
        "huge_div.toml": "shape='plane'\ndivisions=100000",
        "red.toml": "shape='plane'\nalbedo='red'",
        "nan_mesh.toml": "mesh='sub/nan.obj'",
        "plane.toml": "shape='plane'\ndivisions=2",
        "mesh_int.toml": "mesh=5",
        "matrix_str.toml": "shape='plane'\nmatrix='x'",
        "albedo_bool.toml": "shape='plane'\nalbedo=true",
    }
    for name, body in scenes.items():
        (d / name).write_text(f"[[objects]]\nname='thing'\n{body}\n")
    (d / "sub").mkdir()
    (d / "sub" / "nan.obj").write_text("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
    (d / "deep.json").write_text('{"objects": ' + "[" * 100_000 + "]" * 100_000 + "}")
    (d / "empty.gltf").write_bytes(b"")
    (d / "a_file").write_text("not a folder")
    _rewrite(d / "good.prt", d / "hdr_list.prt", header=[1, 2])
    _rewrite(d / "good.prt", d / "meta_null.prt", header={**hdr, "metadata": None})
    _rewrite(d / "good.prt", d / "meta_list.prt", header={**hdr, "metadata": [1]})
    _rewrite(d / "good.prt", d / "str_array.prt", positions=np.array(["x"] * len(pos)))
    _rewrite(d / "good.prt", d / "nan_pos.prt", positions=np.where(np.arange(len(pos))[:, None] == 3, np.nan, pos))
    _rewrite(d / "good.prt", d / "complex.prt", transfer=tr.astype(np.complex64))
    _rewrite(d / "good.prt", d / "int8.prt", transfer=tr.astype(np.int8))
    # a transfer whose .npy header claims 9e12 elements, stored in 64 bytes
    npy = io.BytesIO()
    np.lib.format.write_array_header_1_0(npy, {"descr": "<f4", "fortran_order": False,
                                               "shape": (10 ** 12, 1, 9)})
    npy.write(b"\0" * 64)
    with zipfile.ZipFile(d / "good.prt") as src, zipfile.ZipFile(d / "claims_9e12.prt", "w") as dst:
        for info in src.infolist():
            dst.writestr(info.filename, npy.getvalue() if info.filename == "transfer.npy" else src.read(info))
    c = np.zeros((4, 3))
    c[0] = 1e308
    (d / "huge_coeffs.json").write_text(json.dumps({
        "format": "prtkit.sh", "version": 1, "convention": "real-orthonormal-condon-shortley, +Y up", "order": 2,
        "quantity": "radiance", "coefficients": c.tolist()}))
    # an RLE Radiance file claiming 32000 x 16000 pixels (5.7 GiB decoded) in a few bytes
    (d / "huge.hdr").write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16000 +X 32000\n" + b"\2\2\x7d\0" * 64)
    return d
