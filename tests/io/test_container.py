"""The shared container (prtkit.io.container) keeps every sample format's bytes as docs/formats.md lays them out:
header key order, array names in file order, their dtypes; and each format refuses a file missing an array.
Light-map files written before .prtl and .prtlc moved onto the container (tests/data/lightmaps/, made by
tests/io/make_lightmap_files.py at 12ce99b) still read, and the container writes them with the same layout."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest

from prtkit.errors import PrtkitError

SHARED = ["order", "sample_kind", "albedo_applied", "texel_resolution", "metadata"]
GEOMETRY = [("positions", "<f4"), ("normals", "<f4"), ("albedo", "<f4"), ("mesh_vertices", "<f4"),
            ("mesh_faces", "<i4")]


def _geometry(n=3):
    v = np.random.default_rng(0).normal(size=(n, 3))
    return dict(order=2, sample_kind="vertices", positions=v, normals=v, albedo=np.full((n, 3), 0.5),
                mesh_vertices=v, mesh_faces=np.array([[0, 1, 2]]))


def _layout(path):
    """(header keys in order, [(array, dtype str)] in file order) read with zipfile and numpy's .npy reader."""
    with zipfile.ZipFile(path) as z:
        names = [i.filename[:-4] for i in z.infolist()]
        arrays = {}
        for name in names:
            with z.open(name + ".npy") as fh:
                np.lib.format.read_magic(fh)
                _, _, dt = np.lib.format.read_array_header_1_0(fh)
                arrays[name] = dt.str
    with np.load(path) as z:
        header = json.loads(bytes(z["header"]).decode("utf-8"))
    return list(header), [(n, arrays[n]) for n in names]


def tiny_light_maps():
    """The data of tests/data/lightmaps/tiny.prtl (3 samples, 2 lights; deterministic)."""
    from prtkit.io.lightmapfile import LightMapData

    n = 3
    positions = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    albedo = np.array([[0.5, 0.5, 0.5], [0.8, 0.2, 0.1], [0.1, 0.6, 0.3]])
    direct = np.arange(n * 2 * 3, dtype=np.float32).reshape(n, 2, 3) / 8
    bounce = np.full((n, 2, 3), 0.125, np.float32)
    lights = [{"name": "lamp", "lights": [{"name": "lamp", "kind": "point"}]},
              {"name": "panel", "lights": [{"name": "panel", "kind": "quad"}]}]
    return LightMapData(order=1, sample_kind="vertices", positions=positions, normals=np.tile([0.0, 1.0, 0.0], (n, 1)),
                        albedo=albedo, mesh_vertices=positions, mesh_faces=np.array([[0, 1, 2]]),
                        maps=direct + bounce, bounces=np.stack([direct, bounce]), lights=lights,
                        metadata={"made_by": "tests/io/make_lightmap_files.py"})


def _cases():
    from prtkit.compress.lightmaps import CompressedLightMaps, load_prtlc, save_prtlc
    from prtkit.compress.matrices import CompressedMatrices, load_prtmc, save_prtmc
    from prtkit.io.lightmapfile import LightMapData, load_prtl, save_prtl
    from prtkit.io.matrixfile import MatrixData, load_prtm, save_prtm
    from prtkit.io.prtcfile import PRTCData, load_prtc, save_prtc
    from prtkit.io.prtfile import PRTData, load_prt, save_prt

    g = _geometry()
    t = np.ones((3, 1, 4), np.float32)
    yield ("prt", PRTData(**g, transfer=t, bounces=np.stack([t, 0 * t])), save_prt, load_prt,
           ["format", "version"] + SHARED, [("header", "|u1"), ("transfer", "<f4"), ("bounces", "<f4")] + GEOMETRY)
    yield ("prtc", PRTCData(**g, means=np.ones((1, 1, 4), np.float32), basis=np.ones((1, 1, 1, 4), np.float32) / 2,
                            n_vectors=np.array([1], np.int32), cluster_ids=np.zeros(3, np.uint8),
                            weights=np.zeros((3, 1), np.int16), weight_scale=np.ones((1, 1), np.float32)),
           save_prtc, load_prtc, ["format", "version"] + SHARED,
           [("header", "|u1"), ("means", "<f4"), ("basis", "<f4"), ("n_vectors", "<i4"), ("cluster_ids", "|u1"),
            ("weights", "<i2"), ("weight_scale", "<f4")] + GEOMETRY)
    m = np.ones((3, 1, 9, 4), np.float32)
    yield ("prtm", MatrixData(**g, order_out=3, transfer=m, albedo_applied=False), save_prtm, load_prtm,
           ["format", "version", "order_out"] + SHARED, [("header", "|u1"), ("transfer", "<f4")] + GEOMETRY)
    yield ("prtmc", CompressedMatrices(**g, order_out=3, means=m[:1], basis=m[:1, None], cluster_ids=np.zeros(3, np.uint16),
                                       weights=np.zeros((3, 1), np.float32)), save_prtmc, load_prtmc,
           ["format", "version", "order_out"] + SHARED,
           [("header", "|u1"), ("means", "<f4"), ("basis", "<f4"), ("weights", "<f4"), ("cluster_ids", "<u2")]
           + GEOMETRY)
    lights = [{"name": "lamp"}]
    yield ("prtl", LightMapData(**g, maps=t[:, :, :3], bounces=np.stack([t[:, :, :3], 0 * t[:, :, :3]]), lights=lights),
           save_prtl, load_prtl, ["format", "version", "lights"] + SHARED,
           [("header", "|u1"), ("maps", "<f4"), ("bounces", "<f4")] + GEOMETRY)
    yield ("prtlc", CompressedLightMaps(**g, means=t[:1, :, :3], basis=t[:1, None, :, :3], lights=lights,
                                        weights=np.zeros((3, 1)), cluster_ids=np.zeros(3, np.int64)),
           save_prtlc, load_prtlc, ["format", "version", "lights"] + SHARED,
           [("header", "|u1"), ("means", "<f4"), ("basis", "<f4"), ("weights", "<f4"), ("cluster_ids", "<u2")]
           + GEOMETRY)


@pytest.mark.parametrize("case", list(_cases()), ids=lambda c: c[0])
def test_layout_round_trip_and_missing_array(case, tmp_path):
    kind, data, save, load, keys, arrays = case
    path = save(tmp_path / f"x.{kind}", data)
    assert _layout(path) == (keys, arrays)
    back = load(path)
    assert type(back) is type(data) and back.order == 2
    for name, _ in arrays[1:]:
        np.testing.assert_array_equal(getattr(back, name), np.asarray(getattr(data, name)).astype(dict(arrays)[name]))
    # drop the first own array: refused with the file's name and what is missing
    with zipfile.ZipFile(path) as z, zipfile.ZipFile(tmp_path / f"bad.{kind}", "w") as out:
        for info in z.infolist():
            if info.filename != arrays[1][0] + ".npy":
                out.writestr(info, z.read(info))
    with pytest.raises(PrtkitError, match=f"bad.{kind}: .{kind} file lacks the array"):
        load(tmp_path / f"bad.{kind}")


@pytest.mark.parametrize("kind", ["prtl", "prtlc"])
def test_light_map_files_written_before_the_container_still_read(kind, data_dir, tmp_path):
    """The committed files hold tiny_light_maps() (the .prtlc its exact 6-vector CPCA, one cluster); they load
    to it, and writing what was read gives the committed layout and header again."""
    from prtkit.compress.lightmaps import decompress_light_maps, load_prtlc, save_prtlc
    from prtkit.io.lightmapfile import load_prtl, save_prtl

    want = tiny_light_maps()
    old = data_dir / "lightmaps" / f"tiny.{kind}"
    load, save = (load_prtl, save_prtl) if kind == "prtl" else (load_prtlc, save_prtlc)
    back = load(old)
    assert back.lights == want.lights and back.names == ["lamp", "panel"]
    assert (back.order, back.sample_kind, back.albedo_applied, back.texel_resolution) == (1, "vertices", True, None)
    assert back.metadata["made_by"] == want.metadata["made_by"]
    for name in ("positions", "normals", "albedo", "mesh_vertices", "mesh_faces"):
        np.testing.assert_allclose(getattr(back, name), getattr(want, name), rtol=1e-7)
    if kind == "prtl":
        np.testing.assert_array_equal(back.maps, want.maps)
        np.testing.assert_array_equal(back.bounces, want.bounces)
    else:
        assert back.cluster_ids.dtype == np.uint16 and back.basis.shape == (1, 6, 2, 3)
        np.testing.assert_allclose(decompress_light_maps(back), want.maps, atol=1e-6)
    again = save(tmp_path / f"again.{kind}", back)
    assert _layout(again) == _layout(old)
    with np.load(old) as a, np.load(again) as b:
        assert json.loads(bytes(a["header"]).decode()) == json.loads(bytes(b["header"]).decode())
        for name in a.files:
            np.testing.assert_array_equal(a[name], b[name])
