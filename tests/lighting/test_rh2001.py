"""The real probes against Ramamoorthi & Hanrahan's published table (ramamoorthi2001_sh9.json).

Metric: the table holds values up to an unknown exposure per probe, so one global scale s is fitted by least
squares over the 27 numbers, then err = ||s * ours - table||_2 / ||table||_2 (relative L2 over all 27), and also
max |s * ours - table| / max |table|. Both must be under 4%.
"""

import json

import numpy as np
import pytest

from prtkit.lighting import from_rh2001, load_probe, project_probe, to_rh2001
from prtkit.lighting.conventions import rh2001_signs

NAMES = ["L00", "L1m1", "L10", "L11", "L2m2", "L2m1", "L20", "L21", "L22"]
CASES = [("grace_probe.float", "grace_cathedral", "angular"),
         ("rnl_cross.dds", "eucalyptus_grove", "cube"),
         ("galileo_cross.dds", "galileos_tomb", "cube"),
         ("uffizi_latlong_256x128.hdr", "uffizi_gallery", "equirect")]


@pytest.fixture(scope="module")
def table(data_dir):
    return json.loads((data_dir / "ramamoorthi2001_sh9.json").read_text())["table_high_precision"]


@pytest.mark.parametrize("fname,key,layout", CASES)
def test_probe_matches_published_table(data_dir, table, fname, key, layout):
    p = load_probe(data_dir / "probes" / fname)
    assert p.layout == layout
    ours = to_rh2001(project_probe(p, 3))
    tab = np.array([table[key][n] for n in NAMES])
    s = float((ours * tab).sum() / (ours * ours).sum())
    rel_l2 = np.linalg.norm(s * ours - tab) / np.linalg.norm(tab)
    rel_max = np.abs(s * ours - tab).max() / np.abs(tab).max()
    assert s > 0
    assert rel_l2 < 0.04 and rel_max < 0.04, (fname, s, rel_l2, rel_max)
    # without the convention change the match is lost: the helper is what makes the numbers comparable
    raw = project_probe(p, 3)
    s0 = float((raw * tab).sum() / (raw * raw).sum())
    assert np.linalg.norm(s0 * raw - tab) / np.linalg.norm(tab) > 0.3


def basis_rh(d):
    """R&H's nine real SH (no Condon-Shortley phase; constants sqrt((2l+1)/4pi ...) written out) at d (..., 3)."""
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    k0, k1, k2 = np.sqrt(1 / (4 * np.pi)), np.sqrt(3 / (4 * np.pi)), np.sqrt(15 / (4 * np.pi))
    k20, k22 = np.sqrt(5 / (16 * np.pi)), np.sqrt(15 / (16 * np.pi))
    return np.stack([k0 + 0 * x, k1 * y, k1 * z, k1 * x, k2 * x * y, k2 * y * z, k20 * (3 * z * z - 1), k2 * x * z,
                     k22 * (x * x - y * y)], axis=-1)


def quadrature_angular(path, n=250):
    """Debevec angular map (raw float32 RGB, row 0 at the top): pixel centres u right, v up, r = |(u, v)| <= 1,
    theta = pi r, phi = atan2(v, u), d = (sin theta cos phi, sin theta sin phi, cos theta), and
    d omega = (2 pi / n)^2 sin(theta) / theta (R&H prefilter.c's weight; tests/data/SOURCES.md)."""
    img = np.fromfile(path, "<f4").reshape(n, n, 3).astype(np.float64)
    c = (np.arange(n) + 0.5 - n / 2) / (n / 2)
    u, v = np.meshgrid(c, -c)
    r = np.hypot(u, v)
    inside = r <= 1
    th, ph = np.pi * r[inside], np.arctan2(v, u)[inside]
    d = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], axis=-1)
    dw = (2 * np.pi / n) ** 2 * np.sinc(r[inside])                    # np.sinc(r) = sin(pi r) / (pi r)
    return basis_rh(d).T @ (img[inside] * dw[:, None])


def quadrature_cube(path, n=256):
    """D3D cube DDS (A16B16G16R16F after the 128-byte header, faces +X -X +Y -Y +Z -Z) read with numpy, texel
    centres (s right, t down) mapped as tests/data/SOURCES.md says, and each texel's exact solid angle
    A(x0, y0) - A(x0, y1) - A(x1, y0) + A(x1, y1), A(x, y) = atan2(x y, sqrt(x^2 + y^2 + 1))."""
    faces = np.frombuffer(path.read_bytes()[128:], "<f2").reshape(6, n, n, 4)[..., :3].astype(np.float64)
    e = np.linspace(-1.0, 1.0, n + 1)
    s, t = np.meshgrid(0.5 * (e[1:] + e[:-1]), 0.5 * (e[1:] + e[:-1]))
    one = np.ones_like(s)
    axes = [(one, -t, -s), (-one, -t, s), (s, one, t), (s, -one, -t), (s, -t, one), (-s, -t, -one)]

    def A(x, y):
        return np.arctan2(x * y, np.sqrt(x * x + y * y + 1))

    x0, y0 = np.meshgrid(e[:-1], e[:-1])
    x1, y1 = np.meshgrid(e[1:], e[1:])
    dw = (A(x0, y0) - A(x0, y1) - A(x1, y0) + A(x1, y1)).reshape(-1, 1)
    assert abs(6 * dw.sum() / (4 * np.pi) - 1) < 1e-12
    out = np.zeros((9, 3))
    for face, axis in zip(faces, axes):
        d = np.stack(axis, axis=-1)
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        out += basis_rh(d).reshape(-1, 9).T @ (face.reshape(-1, 3) * dw)
    return out


def quadrature_latlong(path, mitsuba):
    """Probulator latlong (.hdr read by Mitsuba's Bitmap): theta = pi (row + 0.5) / H, phi = 2 pi (col + 0.5) / W,
    d = (sin theta cos phi, cos theta, -sin theta sin phi), each pixel's exact solid angle
    (cos theta0 - cos theta1) 2 pi / W."""
    img = np.array(mitsuba.Bitmap(str(path)), dtype=np.float64)[..., :3]
    h, w = img.shape[:2]
    th, ph = np.meshgrid(np.pi * (np.arange(h) + 0.5) / h, 2 * np.pi * (np.arange(w) + 0.5) / w, indexing="ij")
    d = np.stack([np.sin(th) * np.cos(ph), np.cos(th), -np.sin(th) * np.sin(ph)], axis=-1)
    e = np.pi * np.arange(h + 1) / h
    dw = np.repeat((np.cos(e[:-1]) - np.cos(e[1:]))[:, None] * 2 * np.pi / w, w, axis=1)
    return basis_rh(d).reshape(-1, 9).T @ (img.reshape(-1, 3) * dw.reshape(-1, 1))


@pytest.mark.parametrize("fname", ["grace_probe.float", "rnl_cross.dds", "galileo_cross.dds",
                                   "uffizi_latlong_256x128.hdr"])
def test_raw_coefficients_match_an_independent_quadrature(data_dir, fname, request):
    """prtkit's projection, in R&H's basis, equals a direct numpy quadrature written here (its own file reading,
    direction mapping and solid angles; none of prtkit's code) in each file's own frame."""
    path = data_dir / "probes" / fname
    if fname.endswith(".float"):
        want = quadrature_angular(path)
    elif fname.endswith(".dds"):
        want = quadrature_cube(path)
    else:
        want = quadrature_latlong(path, request.getfixturevalue("mitsuba"))
    got = to_rh2001(project_probe(path, 3))
    assert np.abs(got - want).max() < 1e-9 * np.abs(want).max()
    # The check can fail: the same light seen in the mirrored frame (x -> -x flips the x-odd terms Y11, Y2-2,
    # Y21) is far off, so the frames (not only the magnitudes) agree.
    mirrored = want * np.array([1, 1, 1, -1, -1, 1, 1, -1, 1])[:, None]
    assert np.abs(got - mirrored).max() > 1e-2 * np.abs(want).max()


def test_rh2001_conversion_against_both_bases(sh9_by_hand):
    """Project f defined in R&H's frame with R&H's (no-phase) basis; the prtkit world sees f(-x, y, z)."""
    rng = np.random.default_rng(5)
    c_rh = rng.normal(size=9)
    from prtkit.sh import sphere_quadrature

    d, w = sphere_quadrature(8)

    def basis_rh(v):  # R&H's constants: all positive
        x, y, z = v[:, 0], v[:, 1], v[:, 2]
        return np.stack([0.282095 + 0 * x, 0.488603 * y, 0.488603 * z, 0.488603 * x, 1.092548 * x * y,
                         1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z,
                         0.546274 * (x * x - y * y)], axis=-1)

    world_value = basis_rh(d * np.array([-1.0, 1, 1])) @ c_rh  # radiance at world direction d
    c_world = sh9_by_hand(d).T @ (w * world_value)
    assert np.allclose(from_rh2001(c_rh), c_world, atol=2e-6)
    assert np.allclose(to_rh2001(c_world), c_rh, atol=2e-6)
    assert rh2001_signs(2).tolist() == [1, -1, 1, 1]
