"""Validation below the CLI: built-in shapes, .prt data types, image headers read without decoding."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.io.images import check_pixel_count, image_size, load_image, save_image
from prtkit.scene.shapes import box_mesh, disk_mesh, plane_mesh, sphere_mesh


@pytest.mark.parametrize("fn, kw, word", [
    (sphere_mesh, {"radius": -1}, "radius"), (sphere_mesh, {"radius": float("nan")}, "radius"),
    (sphere_mesh, {"subdivisions": 2.5}, "subdivisions"), (box_mesh, {"size": [1, -1, 1]}, "size"),
    (box_mesh, {"inward": "yes"}, "inward"), (box_mesh, {"divisions": 0}, "divisions"),
    (plane_mesh, {"divisions": 2.5}, "divisions"), (plane_mesh, {"divisions": True}, "divisions"),
    (plane_mesh, {"size": "big"}, "size"), (disk_mesh, {"segments": 2}, "segments"),
])
def test_shape_parameters_are_refused(fn, kw, word):
    with pytest.raises(PrtkitError, match=word):
        fn(**kw)


def test_plane_memory_is_checked_before_allocating(monkeypatch):
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "1M")
    with pytest.raises(PrtkitError, match="limit of 1.0 MiB"):
        plane_mesh(1.0, 1000)
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "1G")
    assert plane_mesh(1.0, 100)[0].shape == (101 * 101, 3)


def test_good_shapes_still_build():
    v, f, _ = box_mesh([1.0, 2.0, 3.0], 2, inward=True)
    assert np.allclose(np.ptp(v, axis=0), [1, 2, 3]) and f.shape == (6 * 8, 3)


@pytest.mark.parametrize("suffix", [".hdr", ".exr", ".pfm", ".png"])
def test_image_size_from_the_header_matches_the_decoded_image(tmp_path, suffix):
    img = np.random.default_rng(0).random((12, 20, 3)).astype(np.float32)
    path = save_image(tmp_path / f"a{suffix}", img)
    assert image_size(path)[:2] == (20, 12)
    assert load_image(path).shape == (12, 20, 3)
    with pytest.raises(PrtkitError, match="above the limit of 100 pixels"):
        load_image(path, max_pixels=100)


def test_dds_cube_counts_all_faces(data_dir):
    path = data_dir / "probes" / "rnl_cross.dds"
    w, h, faces = image_size(path)
    with pytest.raises(PrtkitError, match="faces"):
        check_pixel_count(path, limit=w * h * faces - 1)
    assert check_pixel_count(path, limit=w * h * faces) == (w, h, faces)


def test_prt_data_types_are_checked():
    from prtkit.io.prtfile import PRTData

    n = 4
    base = dict(order=2, sample_kind="points", positions=np.zeros((n, 3)), normals=np.ones((n, 3)),
                albedo=np.ones((n, 3)))
    PRTData(transfer=np.zeros((n, 1, 4), np.float32), **base).validate()
    for transfer, word in ((np.zeros((n, 1, 4), np.complex64), "real numbers"), (np.zeros((n, 1, 4), np.int8),
                                                                                 "floating point")):
        with pytest.raises(PrtkitError, match=word):
            PRTData(transfer=transfer, **base).validate("x.prt")
    with pytest.raises(PrtkitError, match="positions contains NaN"):
        PRTData(transfer=np.zeros((n, 1, 4), np.float32), **{**base, "positions": np.full((n, 3), np.nan)}).validate()
    with pytest.raises(PrtkitError, match="metadata must be a JSON object"):
        PRTData(transfer=np.zeros((n, 1, 4), np.float32), **base, metadata=None).validate()


@pytest.mark.parametrize("probe_file, layout", [("grace_latlong_256x128.hdr", "equirect"),
                                                 ("rnl_cross.dds", "cube"), ("grace_probe.float", "angular")])
def test_downsampled_probe_keeps_low_order_sh(data_dir, probe_file, layout):
    """Solid-angle-weighted box filtering keeps the light's integral (c00, to rounding) and order-3 SH within 1%
    of the full image at half resolution."""
    from prtkit.lighting import load_probe, project_probe

    p = load_probe(data_dir / "probes" / probe_file)
    assert p.layout == layout
    full = project_probe(p, 3)
    small = project_probe(p.downsampled(2), 3)
    np.testing.assert_allclose(small[0], full[0], rtol=1e-4)
    assert np.abs(small - full).max() <= 0.01 * np.abs(full).max()
    with pytest.raises(PrtkitError, match="does not divide"):
        p.downsampled(3)
