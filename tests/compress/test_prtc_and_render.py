"""The .prtc format, int16 weights, rendering from the compressed form, bad input, and the CLI."""

import json
import zipfile

import numpy as np
import pytest

from prtkit.cli.main import main as cli_main
from prtkit.compress import compress, compression_error, decompress, exit_radiance
from prtkit.errors import PrtkitError
from prtkit.io.prtcfile import load_prtc, save_prtc
from prtkit.io.prtfile import save_prt

from .conftest import make_prt, subspace_data


def reference_radiance(prt, light):
    """Exit radiance by the explicit dot product e_pk = sum_i T_p,k,i L_ik (float64), albedo when kept apart."""
    t = prt.transfer.astype(np.float64)
    if t.shape[1] == 1:
        e = np.einsum("pi,ik->pk", t[:, 0], light)
    else:
        e = np.einsum("pki,ik->pk", t, light)
    if not prt.albedo_applied:
        e = e * prt.albedo
    return e


@pytest.mark.parametrize("weights", ["float32", "int16"])
@pytest.mark.parametrize("uneven", [False, True])
def test_exit_radiance_equals_decompress_then_render(smooth_prt, weights, uneven):
    prtc = compress(smooth_prt, clusters=10, vectors=5, weights=weights, uneven=uneven, show_progress=False)
    light = np.random.default_rng(3).normal(size=(16, 3))
    e = exit_radiance(prtc, light)
    ref = reference_radiance(decompress(prtc), light)
    assert e.dtype == np.float32 and e.shape == (smooth_prt.n_samples, 3)
    scale = np.abs(ref).max()
    assert np.abs(e - ref).max() <= 2e-6 * scale


def test_exit_radiance_monochrome_and_albedo_applied():
    t, _ = subspace_data(4, 2, 1, 3, 400, seed=1)
    prt = make_prt(t, 3, albedo_applied=True)
    prtc = compress(prt, clusters=4, vectors=2, show_progress=False)
    light = np.random.default_rng(0).normal(size=(9, 3))
    e = exit_radiance(prtc, light)
    ref = reference_radiance(prt, light)          # the data is exact, so this is also the uncompressed answer
    assert np.abs(e - ref).max() <= 1e-4 * np.abs(ref).max()
    out = np.empty_like(e)
    assert exit_radiance(prtc, light, out=out) is out and np.array_equal(out, e)


def test_exit_radiance_rotation(smooth_prt):
    from prtkit.sh import rotation
    prtc = compress(smooth_prt, clusters=4, vectors=3, show_progress=False)
    light = np.random.default_rng(2).normal(size=(16, 3))
    assert np.allclose(exit_radiance(prtc, light, rotation=np.eye(3)), exit_radiance(prtc, light), atol=1e-5)
    R = rotation.euler_to_matrix(30.0, -20.0, 10.0)
    e = exit_radiance(prtc, light, rotation=R)
    ref = reference_radiance(decompress(prtc), rotation.rotate_sh(light, R))
    assert np.abs(e - ref).max() <= 2e-6 * np.abs(ref).max()
    assert np.abs(e - exit_radiance(prtc, light)).max() > 1e-3 * np.abs(ref).max()   # it did rotate


def test_int16_error_within_bound(smooth_prt):
    # |w| <= s per cluster and vector, q = round(32767 w / s): each weight moves by at most s / (2 * 32767), so
    # with an orthonormal basis the squared change of sample p is at most sum_i (s_{c_p,i} / 65534)^2
    f = compress(smooth_prt, clusters=8, vectors=6, weights="float32", seed=3, show_progress=False)
    q = compress(smooth_prt, clusters=8, vectors=6, weights="int16", seed=3, show_progress=False)
    assert np.array_equal(f.cluster_ids, q.cluster_ids)
    assert q.weights.dtype == np.int16 and np.abs(q.weights.astype(int)).max() == 32767
    tf = decompress(f).transfer.reshape(f.n_samples, -1).astype(np.float64)
    tq = decompress(q).transfer.reshape(q.n_samples, -1).astype(np.float64)
    s = q.weight_scale.astype(np.float64)[q.cluster_ids]               # (n, N)
    bound = np.sum((s / 65534.0) ** 2, axis=1)
    slack = (4e-7 * np.abs(tf).max()) ** 2 * tf.shape[1]                 # float32 storage rounding
    d2 = np.sum((tq - tf) ** 2, axis=1)
    assert np.all(d2 <= bound + slack)
    assert d2.max() > 0.01 * bound.max()                                 # the bound is not vacuous
    # the stored basis is the orthonormal one times the scale
    b = q.basis.reshape(8, 6, -1) / q.weight_scale[:, :, None]
    assert np.allclose(np.einsum("kid,kjd->kij", b, b), np.eye(6)[None], atol=1e-4)


def test_talk_layout_short4_plus_byte(smooth_prt):
    # "1 short4 + 1 byte per vertex": N = 4 int16 weights and an 8-bit cluster id
    prtc = compress(smooth_prt, clusters=64, vectors=4, weights="int16", show_progress=False)
    assert prtc.cluster_ids.dtype == np.uint8 and prtc.weights.dtype == np.int16 and prtc.weights.shape[1] == 4
    per_sample = prtc.cluster_ids.itemsize + prtc.weights.itemsize * 4
    assert per_sample == 9
    assert prtc.payload_bytes() == 9 * prtc.n_samples + 64 * 5 * 48 * 4


def test_many_clusters_use_uint16(smooth_prt):
    prtc = compress(smooth_prt, clusters=300, vectors=1, show_progress=False)
    assert prtc.cluster_ids.dtype == np.uint16 and prtc.cluster_ids.max() < 300


def test_prtc_round_trip(tmp_path, smooth_prt):
    prtc = compress(smooth_prt, clusters=5, vectors=3, weights="int16", uneven=True, show_progress=False)
    path = save_prtc(tmp_path / "a.prtc", prtc)
    back = load_prtc(path)
    for name in ("means", "basis", "n_vectors", "cluster_ids", "weights", "weight_scale", "positions",
                 "normals", "albedo"):
        a, b = getattr(prtc, name), getattr(back, name)
        assert a.dtype == b.dtype and np.array_equal(a, b), name
    assert back.order == prtc.order and back.albedo_applied is False and back.sample_kind == "points"
    assert back.metadata["compression"]["clusters"] == 5
    assert back.metadata["source"] == "synthetic test"
    assert [p.name for p in tmp_path.iterdir()] == ["a.prtc"]         # no temporary left behind


def test_prtc_geometry_copied_through(tmp_path):
    t, _ = subspace_data(2, 1, 3, 2, 8, seed=0)
    prt = make_prt(t, 2)
    prt.sample_kind = "vertices"
    prt.mesh_vertices = prt.positions.copy()
    prt.mesh_faces = np.array([[0, 1, 2], [2, 3, 4]], dtype=np.int32)
    prt.mesh_uvs = np.zeros((8, 2), np.float32)
    prt.object_ids = np.zeros(8, np.int16)
    back = load_prtc(save_prtc(tmp_path / "v.prtc", compress(prt, clusters=2, vectors=1, show_progress=False)))
    assert np.array_equal(back.mesh_faces, prt.mesh_faces) and back.mesh_uvs.shape == (8, 2)
    assert np.array_equal(back.mesh_vertices, prt.mesh_vertices) and back.object_ids.dtype == np.int16
    assert decompress(back).sample_kind == "vertices"


@pytest.mark.parametrize("kw,msg", [
    (dict(clusters=0, vectors=2), "clusters"),
    (dict(clusters=3001, vectors=2), "clusters"),
    (dict(clusters=4, vectors=49), "vectors"),
    (dict(clusters=4, vectors=-1), "vectors"),
    (dict(clusters=4, vectors=2, mode="fast"), "mode"),
    (dict(clusters=4, vectors=2, weights="int8"), "weights"),
    (dict(max_error=-1.0), "max_error"),
    (dict(max_bytes=10), "bytes"),
    (dict(max_error=0.1, max_bytes=10**6), "either"),
])
def test_bad_arguments(smooth_prt, kw, msg):
    with pytest.raises(PrtkitError, match=msg):
        compress(smooth_prt, show_progress=False, **kw)


def test_nan_transfer_rejected(smooth_prt):
    smooth_prt.transfer[5, 1, 2] = np.nan
    with pytest.raises(PrtkitError, match="NaN"):
        compress(smooth_prt, clusters=4, vectors=2, show_progress=False)


def _corrupt_files(tmp_path, good):
    (tmp_path / "empty.prtc").write_bytes(b"")
    (tmp_path / "junk.prtc").write_bytes(b"PK\x03\x04 not really a zip")
    raw = good.read_bytes()
    (tmp_path / "cut.prtc").write_bytes(raw[: len(raw) // 2])
    with zipfile.ZipFile(good) as z, zipfile.ZipFile(tmp_path / "ver.prtc", "w") as out:
        for item in z.namelist():
            data = z.read(item)
            if item == "header.npy":
                arr = np.load(z.open(item))
                hdr = json.loads(bytes(arr).decode())
                hdr["version"] = 99
                import io
                buf = io.BytesIO()
                np.save(buf, np.frombuffer(json.dumps(hdr).encode(), np.uint8))
                data = buf.getvalue()
            out.writestr(item, data)
    with zipfile.ZipFile(good) as z, zipfile.ZipFile(tmp_path / "noweights.prtc", "w") as out:
        for item in z.namelist():
            if item != "weights.npy":
                out.writestr(item, z.read(item))
    return {"empty.prtc": "readable", "junk.prtc": "readable", "cut.prtc": "readable", "ver.prtc": "version 99",
            "noweights.prtc": "weights", "missing.prtc": "no such file"}


def test_load_prtc_bad_files(tmp_path, smooth_prt):
    good = save_prtc(tmp_path / "good.prtc", compress(smooth_prt, clusters=3, vectors=2, show_progress=False))
    for name, msg in _corrupt_files(tmp_path, good).items():
        with pytest.raises(PrtkitError, match=msg) as e:
            load_prtc(tmp_path / name)
        assert name in str(e.value) and "\n" not in str(e.value)


def test_exit_radiance_bad_light(smooth_prt):
    prtc = compress(smooth_prt, clusters=3, vectors=2, show_progress=False)
    with pytest.raises(PrtkitError, match="light"):
        exit_radiance(prtc, np.zeros((9, 3)))
    with pytest.raises(PrtkitError, match="NaN"):
        exit_radiance(prtc, np.full((16, 3), np.nan))


# ---------------------------------------------------------------- CLI

def test_cli_compress(tmp_path, smooth_prt, capsys):
    src = save_prt(tmp_path / "in.prt", smooth_prt)
    out = tmp_path / "out.prtc"
    rc = cli_main(["compress", str(src), "-o", str(out), "-k", "8", "-n", "4", "--mode", "iterative",
                   "--weights", "int16"])
    text = capsys.readouterr().out
    assert rc == 0
    prtc = load_prtc(out)
    err = compression_error(smooth_prt, prtc)
    assert "total squared error" in text and "relative RMS error" in text and "ratio" in text
    assert f"{err['rel_rms']:.6g}" in text and str(prtc.payload_bytes()) in text


def test_cli_target_and_sweep(tmp_path, smooth_prt, capsys):
    src = save_prt(tmp_path / "in.prt", smooth_prt)
    rc = cli_main(["compress", str(src), "-o", str(tmp_path / "t.prtc"), "-k", "8", "--max-error", "0.02"])
    assert rc == 0
    assert compression_error(smooth_prt, load_prtc(tmp_path / "t.prtc"))["rel_rms"] <= 0.02
    capsys.readouterr()
    png = tmp_path / "sweep.png"
    rc = cli_main(["compress", str(src), "--sweep", "-o", str(png), "--sweep-clusters", "1,8",
                   "--sweep-vectors", "1,4"])
    text = capsys.readouterr().out
    assert rc == 0 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = [ln for ln in text.splitlines() if ln.startswith(("static", "iterative"))]
    assert len(lines) == 8
    # in the table, iterative is never worse than static at the same K and N
    rows = {}
    for ln in lines:
        mode, k, n, sse = ln.split()[:4]
        rows[(mode, k, n)] = float(sse)
    for (mode, k, n), sse in rows.items():
        if mode == "iterative":
            assert sse <= rows[("static", k, n)] * (1 + 1e-9)


def test_cli_sweep_plot_without_matplotlib_names_the_extra(tmp_path, smooth_prt, capsys, monkeypatch):
    """matplotlib is the optional `plot` extra: without it, --sweep -o PNG stops at once with one line, exit 2,
    naming the extra, and writes nothing; the table alone (no -o) still works."""
    import sys

    src = save_prt(tmp_path / "in.prt", smooth_prt)
    png = tmp_path / "sweep.png"
    monkeypatch.setitem(sys.modules, "matplotlib", None)          # `import matplotlib` now raises ImportError
    args = ["compress", str(src), "--sweep", "--sweep-clusters", "1", "--sweep-vectors", "1"]
    rc = cli_main(args + ["-o", str(png)])
    out = capsys.readouterr()
    lines = out.err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "prtkit[plot]" in lines[0] and str(png) in lines[0], out.err
    assert not out.out and sorted(p.name for p in tmp_path.iterdir()) == ["in.prt"]
    assert cli_main(args) == 0 and "static" in capsys.readouterr().out


@pytest.mark.parametrize("case", ["K", "N", "empty", "corrupt", "nan", "suffix", "no-output"])
def test_cli_bad_input(tmp_path, smooth_prt, capsys, case):
    src = tmp_path / "in.prt"
    out = tmp_path / "out.prtc"
    args = ["compress", str(src), "-o", str(out)]
    if case == "nan":
        smooth_prt.transfer[0, 0, 0] = np.nan
        header = {"format": "prtkit.prt", "version": 1, "order": 4, "sample_kind": "points"}
        with open(src, "wb") as fh:   # written by hand: save_prt itself refuses NaN
            np.savez(fh, header=np.frombuffer(json.dumps(header).encode(), np.uint8),
                     transfer=smooth_prt.transfer, positions=smooth_prt.positions, normals=smooth_prt.normals,
                     albedo=smooth_prt.albedo)
    elif case == "empty":
        src.write_bytes(b"")
    elif case == "corrupt":
        src.write_bytes(b"\x00" * 100)
    else:
        save_prt(src, smooth_prt)
    if case == "K":
        args += ["-k", "5000"]
    elif case == "N":
        args += ["-k", "4", "-n", "49"]
    elif case == "suffix":
        out = tmp_path / "out.prt"
        args[3] = str(out)
    elif case == "no-output":
        args = args[:2]
    rc = cli_main(args)
    err = capsys.readouterr().err
    assert rc == 2
    assert err.startswith("prtkit: error:") and err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.prt"]     # nothing half-written


def test_texel_bake_round_trip(tmp_path):
    # per-texel transfer, monochrome, order 5: the texel layout is copied through and the data recovered
    t, _ = subspace_data(3, 2, 1, 5, 60, seed=5)
    prt = make_prt(t, 5)
    prt.sample_kind = "texels"
    prt.texel_resolution = (16, 8)
    prt.texel_coords = np.stack([np.arange(60) % 16, np.arange(60) // 16], axis=1).astype(np.int32)
    back = load_prtc(save_prtc(tmp_path / "t.prtc", compress(prt, clusters=3, vectors=2, show_progress=False)))
    assert back.sample_kind == "texels" and back.texel_resolution == (16, 8)
    assert np.array_equal(back.texel_coords, prt.texel_coords)
    assert compression_error(prt, back)["rel_rms"] < 1e-6
