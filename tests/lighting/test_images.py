"""Image files: round trips against independent libraries (OpenEXR, Mitsuba's Bitmap, Pillow), DDS parsing of
synthetic and real files, and clear errors for bad files."""

import struct

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.io.dds import read_dds
from prtkit.io.images import load_image, save_image

RNG = np.random.default_rng(3)
IMG = (RNG.random((17, 23, 3)) * 50).astype(np.float32)


@pytest.fixture(scope="module")
def mi(mitsuba):
    """Mitsuba's Bitmap is the independent reader/writer of .hdr and .pfm (skips locally, fails under CI=true,
    without Mitsuba: see tests/conftest.py)."""
    return mitsuba


def test_exr_round_trip_through_openexr(tmp_path):
    import OpenEXR

    p = save_image(tmp_path / "a.exr", IMG)
    with OpenEXR.File(str(p), separate_channels=True) as f:
        ch = f.channels()
        theirs = np.stack([ch[k].pixels for k in "RGB"], axis=-1)
    assert np.array_equal(theirs, IMG)
    # written by the library, read by us
    q = tmp_path / "b.exr"
    with OpenEXR.File({"compression": OpenEXR.PIZ_COMPRESSION, "type": OpenEXR.scanlineimage},
                      {"R": IMG[..., 0].copy(), "G": IMG[..., 1].copy(), "B": IMG[..., 2].copy()}) as f:
        f.write(str(q))
    assert np.array_equal(load_image(q), IMG)


#: An HDR test image over nine decades: each pixel scaled by 10**u, u uniform in [-6, 3].
HDR_IMG = (IMG * 10.0 ** RNG.uniform(-6, 3, IMG.shape[:2] + (1,))).astype(np.float32)


def rgbe_bound(img):
    """Per-pixel bound of RGBE's error, (H, W, 1): the three channels share the exponent e of the largest,
    max in [2^(e-1), 2^e), and keep 8-bit mantissas, so truncation moves each channel by less than
    2^(e-8) <= max / 128 (Ward, Graphics Gems II, "Real pixels"). A tiny absolute floor for black pixels."""
    return img.max(axis=-1, keepdims=True) / 128 + 1e-30


def test_hdr_round_trip_through_mitsuba(tmp_path, mi):
    """Per pixel, relative to the pixel's own brightest channel, so the dim pixels (down to 1e-6 here) are checked
    as tightly as the bright ones."""
    img = HDR_IMG
    # written by Mitsuba, read by us: the same decoded values as Mitsuba's own reader (the same bytes decoded)
    p = tmp_path / "m.hdr"
    mi.Bitmap(img).write(str(p))
    ours = load_image(p)
    theirs = np.array(mi.Bitmap(str(p)), dtype=np.float32)
    assert ours.shape == img.shape
    assert np.all(np.abs(ours - theirs) <= 1e-6 * img.max(axis=-1, keepdims=True) + 1e-30)
    assert np.all(np.abs(ours - img) <= rgbe_bound(img))
    # written by us, read by Mitsuba
    q = save_image(tmp_path / "o.hdr", img)
    back = np.array(mi.Bitmap(str(q)), dtype=np.float32)
    assert np.all(np.abs(back - img) <= rgbe_bound(img))
    # The check can fail where an image-wide tolerance (max / 64) cannot: most pixels are so dim that halving
    # them stays inside that, but breaks the per-pixel bound everywhere.
    dim = img.max(axis=-1) < img.max() / 128
    wrong = np.abs(0.5 * img - img) > rgbe_bound(img)
    assert dim.mean() > 0.5 and np.all(np.abs(0.5 * img[dim] - img[dim]) <= img.max() / 64)
    assert np.all(wrong.any(axis=-1))


def test_pfm_round_trip_through_mitsuba(tmp_path, mi):
    p = tmp_path / "m.pfm"
    mi.Bitmap(IMG).write(str(p))
    assert np.array_equal(load_image(p), IMG)  # rows bottom to top in the file, top to bottom here
    q = save_image(tmp_path / "o.pfm", IMG)
    assert np.array_equal(np.array(mi.Bitmap(str(q)), dtype=np.float32), IMG)


def test_png_is_srgb_decoded_and_encoded(tmp_path):
    from PIL import Image

    v = np.array([[[0, 10, 128], [255, 200, 64]]], dtype=np.uint8)
    p = tmp_path / "a.png"
    Image.fromarray(v, "RGB").save(p)
    got = load_image(p)
    # IEC 61966-2-1: c <= 0.04045 -> c / 12.92, else ((c + 0.055) / 1.055) ** 2.4
    want = [[[0.0, 10 / 255 / 12.92, 0.2158605], [1.0, 0.5775804, 0.0512695]]]
    assert np.allclose(got, want, atol=2e-6)
    q = save_image(tmp_path / "b.png", got)
    assert np.array_equal(np.asarray(Image.open(q)), v)
    # values outside [0, 1] are clipped, not wrapped
    save_image(tmp_path / "c.png", np.full((2, 2, 3), 7.0))
    assert np.asarray(Image.open(tmp_path / "c.png")).min() == 255


def test_raw_float_angular_file(tmp_path):
    a = RNG.random((9, 9, 3)).astype("<f4")
    p = tmp_path / "probe.float"
    a.tofile(p)
    assert np.array_equal(load_image(p), a)
    (tmp_path / "bad.float").write_bytes(b"\0" * (12 * 9 * 9 + 4))
    with pytest.raises(PrtkitError, match="bad.float.*N x N"):
        load_image(tmp_path / "bad.float")


def _dds(faces, fourcc=113, cube=True, mips=1, dx10=None):
    """A DDS file written from Microsoft's documented layout (independent of prtkit.io.dds)."""
    n, h, w, c = faces.shape
    dtype = "<f2" if (fourcc == 113 if dx10 is None else dx10 == 10) else "<f4"
    hdr = bytearray(128)
    hdr[:4] = b"DDS "
    struct.pack_into("<7I", hdr, 4, 124, 0x1 | 0x2 | 0x4 | 0x1000 | (0x20000 if mips > 1 else 0), h, w, 0, 0, mips)
    struct.pack_into("<3I", hdr, 76, 32, 0x4, fourcc if dx10 is None else struct.unpack("<I", b"DX10")[0])
    struct.pack_into("<I", hdr, 108, 0x1000 | (0x8 if cube else 0))
    struct.pack_into("<I", hdr, 112, (0x200 | 0xFC00) if cube and dx10 is None else 0)
    body = bytearray()
    if dx10 is not None:
        body += struct.pack("<5I", dx10, 3, 0x4 if cube else 0, 1, 0)
    for f in range(n):
        rgba = np.concatenate([faces[f], np.ones((h, w, 1), faces.dtype)], axis=-1).astype(dtype)
        body += rgba.tobytes()
        for m in range(1, mips):  # lower mips: junk that must be skipped
            body += np.full((max(1, h >> m), max(1, w >> m), 4), 9, dtype).tobytes()
    return bytes(hdr) + bytes(body)


def test_dds_half_float_cube_with_mips(tmp_path):
    faces = RNG.random((6, 8, 8, 3)).astype(np.float16).astype(np.float32) * 4
    p = tmp_path / "c.dds"
    p.write_bytes(_dds(faces, 113, mips=4))
    img = read_dds(p)
    assert img.is_cube and img.faces.dtype == np.float32
    assert np.array_equal(img.faces, faces)  # half floats widen exactly


def test_dds_float32_2d_and_dx10(tmp_path):
    img = RNG.random((1, 5, 7, 3)).astype(np.float32)
    p = tmp_path / "t.dds"
    p.write_bytes(_dds(img, 116, cube=False))
    assert np.array_equal(load_image(p), img[0])
    faces = RNG.random((6, 4, 4, 3)).astype(np.float32)
    q = tmp_path / "dx10.dds"
    q.write_bytes(_dds(faces, dx10=2))
    d = read_dds(q)
    assert d.is_cube and np.array_equal(d.faces, faces)
    with pytest.raises(PrtkitError, match="cube map"):
        load_image(q)


def test_dds_errors_name_the_file(tmp_path):
    faces = np.ones((6, 4, 4, 3), np.float32)
    good = _dds(faces, 113)
    (tmp_path / "short.dds").write_bytes(good[:-10])
    with pytest.raises(PrtkitError, match="short.dds: truncated"):
        read_dds(tmp_path / "short.dds")
    dxt1 = bytearray(good)
    struct.pack_into("<I", dxt1, 84, struct.unpack("<I", b"DXT1")[0])
    (tmp_path / "dxt1.dds").write_bytes(bytes(dxt1))
    with pytest.raises(PrtkitError, match="dxt1.dds: unsupported DDS FourCC"):
        read_dds(tmp_path / "dxt1.dds")
    (tmp_path / "junk.dds").write_bytes(b"DDS " + b"\x07" * 200)
    with pytest.raises(PrtkitError, match="junk.dds"):
        read_dds(tmp_path / "junk.dds")


def test_real_dds_probe(data_dir):
    """rnl_cross.dds: 6 x 256^2 RGBA half floats after the 128-byte header, read here with numpy as well."""
    path = data_dir / "probes" / "rnl_cross.dds"
    d = read_dds(path)
    assert d.is_cube and d.faces.shape == (6, 256, 256, 3)
    raw = np.frombuffer(path.read_bytes()[128:], "<f2").reshape(6, 256, 256, 4)[..., :3]
    assert np.array_equal(d.faces, raw.astype(d.faces.dtype))
    assert d.faces.max() == 166.5 and d.faces.min() == 0.0220947265625


def test_real_hdr_probe(data_dir):
    """quarry_01_1k.hdr: the sun pixel is at row 227, column 614, value 86528 (SOURCES.md)."""
    img = load_image(data_dir / "probes" / "quarry_01_1k.hdr")
    assert img.shape == (512, 1024, 3)
    r, c = np.unravel_index(np.argmax(img.sum(-1)), img.shape[:2])
    assert (r, c) == (227, 614) and img.max() == 86528.0


def test_bad_files_give_one_line_errors(tmp_path):
    nan = IMG.copy()
    nan[3, 4, 1] = np.nan
    import OpenEXR

    with OpenEXR.File({"type": OpenEXR.scanlineimage}, {"RGB": nan}) as f:
        f.write(str(tmp_path / "nan.exr"))
    with pytest.raises(PrtkitError, match=r"nan.exr: 1 pixel\(s\) are NaN.*row 3, column 4"):
        load_image(tmp_path / "nan.exr")
    good = (tmp_path / "g.hdr")
    save_image(good, IMG)
    (tmp_path / "cut.hdr").write_bytes(good.read_bytes()[:200])
    for name, data in [("cut.hdr", None), ("x.xyz", b"hello world, not an image"), ("empty.png", b""),
                       ("fake.exr", b"\x76\x2f\x31\x01garbage")]:
        if data is not None:
            (tmp_path / name).write_bytes(data)
        with pytest.raises(PrtkitError) as e:
            load_image(tmp_path / name)
        assert name in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(PrtkitError, match="no such file"):
        load_image(tmp_path / "missing.exr")


def test_save_errors_leave_nothing(tmp_path):
    with pytest.raises(PrtkitError, match="cannot write"):
        save_image(tmp_path / "a.gif", IMG)
    with pytest.raises(PrtkitError, match="shape"):
        save_image(tmp_path / "a.exr", IMG[..., :2])
    with pytest.raises(PrtkitError, match="NaN"):
        save_image(tmp_path / "a.exr", np.full((2, 2, 3), np.nan))
    with pytest.raises(PrtkitError, match="negative"):
        save_image(tmp_path / "a.hdr", -IMG)
    assert list(tmp_path.iterdir()) == []
