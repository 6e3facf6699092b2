"""Projection of synthetic probes in every layout: band-limited images built from known coefficients with the
hand-written band 0-2 formulas must be recovered, and a bright pixel must land where the convention says."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting import Probe, eval_sh_lighting, load_probe, project_probe, sh_to_equirect
from prtkit.lighting.cubemap import cross_to_faces, cube_texel_solid_angles, faces_to_cross
from prtkit.lighting.envmap import equirect_row_solid_angles

TRUE = np.random.default_rng(7).normal(size=(9, 3))


def equirect_dirs_by_hand(w, h):
    """docs/conventions.md: u = (c+0.5)/W, v = (r+0.5)/H, phi = 2pi(u-0.5), e = pi(0.5-v)."""
    c, r = np.meshgrid(np.arange(w), np.arange(h))
    phi = 2 * np.pi * ((c + 0.5) / w - 0.5)
    e = np.pi * (0.5 - (r + 0.5) / h)
    return np.stack([np.cos(e) * np.cos(phi), np.sin(e), np.cos(e) * np.sin(phi)], axis=-1)


# Direct3D's cube face table (left-handed), written out: (s right, t down) -> direction.
D3D_FACES = [lambda s, t: (1, -t, -s), lambda s, t: (-1, -t, s), lambda s, t: (s, 1, t),
             lambda s, t: (s, -1, -t), lambda s, t: (s, -t, 1), lambda s, t: (-s, -t, -1)]


def cube_dirs_by_hand(size):
    """Texel-centre world directions: the D3D direction with x mirrored (docs/lighting.md)."""
    k = 2 * (np.arange(size) + 0.5) / size - 1
    t, s = np.meshgrid(k, k, indexing="ij")
    out = []
    for f in D3D_FACES:
        x, y, z = (np.broadcast_to(np.asarray(v, float), s.shape) for v in f(s, t))
        out.append(np.stack([-x, y, z], axis=-1))
    return np.array(out)


def test_pixel_solid_angles_sum_to_4pi():
    assert equirect_row_solid_angles(37, 19).sum() * 37 == pytest.approx(4 * np.pi, rel=1e-13)
    assert 6 * cube_texel_solid_angles(13).sum() == pytest.approx(4 * np.pi, rel=1e-13)
    # a centre texel of a big face is nearly flat: dw ~ (2/S)^2
    s = 256
    assert cube_texel_solid_angles(s)[s // 2, s // 2] == pytest.approx((2 / s) ** 2, rel=1e-4)


def test_equirect_recovers_band_limited_coefficients(sh9_by_hand):
    w, h = 512, 256
    img = (sh9_by_hand(equirect_dirs_by_hand(w, h)) @ TRUE).astype(np.float32)
    got = project_probe(Probe("equirect", img), 3)
    assert np.abs(got - TRUE).max() < 1e-4
    # projecting at a higher order finds nothing above band 2
    assert np.abs(project_probe(Probe("equirect", img), 5)[9:]).max() < 1e-4


def test_cube_recovers_band_limited_coefficients(sh9_by_hand):
    faces = (sh9_by_hand(cube_dirs_by_hand(128)) @ TRUE).astype(np.float32)
    got = project_probe(Probe("cube", faces), 4)
    assert np.abs(got[:9] - TRUE).max() < 1e-4
    assert np.abs(got[9:]).max() < 1e-4


def test_cube_needs_exact_texel_solid_angles(sh9_by_hand):
    """Giving every texel the same weight 4 pi / (6 S^2) is badly off: the exact texel solid angle matters."""
    size = 64
    faces = (sh9_by_hand(cube_dirs_by_hand(size)) @ TRUE).astype(np.float32)
    flat = faces.reshape(-1, 3).astype(np.float64) * (4 * np.pi / (6 * size * size))
    naive = sh9_by_hand(cube_dirs_by_hand(size).reshape(-1, 3)).T @ flat
    exact = project_probe(Probe("cube", faces), 3)
    assert np.abs(exact - TRUE).max() < 5e-4
    assert np.abs(naive - TRUE).max() > 1e-2


def test_angular_recovers_band_limited_coefficients(sh9_by_hand):
    n = 512
    k = np.arange(n) + 0.5
    u, v = np.meshgrid((k - n / 2) / (n / 2), (n / 2 - k) / (n / 2))
    theta, phi = np.pi * np.hypot(u, v), np.arctan2(v, u)
    d_rh = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)
    d = d_rh * np.array([-1.0, 1.0, 1.0])  # the R&H frame read into the world: x mirrored
    img = (sh9_by_hand(d) @ TRUE).astype(np.float32)
    got = project_probe(Probe("angular", img), 3)
    # dw = (2 pi/N)^2 sin(theta)/theta vanishes at the rim, where square pixels cut the disc
    assert np.abs(got - TRUE).max() < 1e-5


def test_cross_layouts_cut_the_right_faces(sh9_by_hand):
    size = 64
    faces = (sh9_by_hand(cube_dirs_by_hand(size)) @ TRUE).astype(np.float32)
    for vertical in (False, True):
        cross = faces_to_cross(faces, vertical=vertical)
        assert cross.shape[:2] == ((4 * size, 3 * size) if vertical else (3 * size, 4 * size))
        assert np.array_equal(cross_to_faces(cross), faces)
    # the vertical cross' -Z square holds the face turned 180 degrees: its top-left texel is the face's
    # bottom-right one, which touches -Y (direction ~ (s, t) = (1, 1) -> D3D (-1, -1, -1) -> world (1, -1, -1))
    vc = faces_to_cross(faces, vertical=True)
    assert np.array_equal(vc[3 * size, size], faces[5, -1, -1])


def _spot_lobe(probe, lobe_direction):
    return lobe_direction(project_probe(probe, 2))


def test_equirect_bright_pixel_lands_on_convention_direction(lobe_direction):
    w, h = 64, 32
    for c, r in [(16, 16), (48, 5), (0, 20), (40, 31)]:
        img = np.zeros((h, w, 3), np.float32)
        img[r, c] = 1000.0
        u, v = (c + 0.5) / w, (r + 0.5) / h
        phi, e = 2 * np.pi * (u - 0.5), np.pi * (0.5 - v)
        want = np.array([np.cos(e) * np.cos(phi), np.sin(e), np.cos(e) * np.sin(phi)])
        got = _spot_lobe(Probe("equirect", img), lobe_direction)
        assert got @ want > 1 - 1e-9, (c, r, got, want)
    # named directions: centre column looks along +X, a quarter to the right along +Z, the top row is up
    img = np.zeros((h, w, 3), np.float32)
    img[h // 2 - 1:h // 2 + 1, 3 * w // 4 - 1:3 * w // 4 + 1] = 1.0
    assert _spot_lobe(Probe("equirect", img), lobe_direction) @ [0, 0, 1] > 0.999


@pytest.mark.parametrize("face", range(6))
def test_cube_bright_texel_lands_on_convention_direction(face, lobe_direction):
    size = 16
    for col, row in [(8, 8), (13, 2), (1, 12)]:
        faces = np.zeros((6, size, size, 3), np.float32)
        faces[face, row, col] = 1000.0
        s, t = 2 * (col + 0.5) / size - 1, 2 * (row + 0.5) / size - 1
        x, y, z = D3D_FACES[face](s, t)
        want = np.array([-x, y, z], float)
        want /= np.linalg.norm(want)
        got = _spot_lobe(Probe("cube", faces), lobe_direction)
        assert got @ want > 1 - 1e-9, (face, col, row, got, want)


def test_cube_face_centres_in_world():
    """D3D's +X face lies at world -X (x mirrored, as three.js reads cube textures); +Y up, +Z stays +Z."""
    world = {0: (-1, 0, 0), 1: (1, 0, 0), 2: (0, 1, 0), 3: (0, -1, 0), 4: (0, 0, 1), 5: (0, 0, -1)}
    for f, want in world.items():
        faces = np.zeros((6, 4, 4, 3), np.float32)
        faces[f, 1:3, 1:3] = 1.0
        c = project_probe(Probe("cube", faces), 2)[:, 0]
        got = np.array([-c[3], -c[1], c[2]])
        assert np.allclose(got / np.linalg.norm(got), want, atol=1e-12)


def test_angular_bright_pixel_lands_on_convention_direction(lobe_direction):
    n = 64
    # (column, row) -> world direction: centre +Z, right -X, top +Y, left +X, bottom -Y
    cases = {(32, 32): (0, 0, 1), (48, 32): (-1, 0, 0), (32, 16): (0, 1, 0), (16, 32): (1, 0, 0),
             (32, 48): (0, -1, 0)}
    for (c, r), want in cases.items():
        img = np.zeros((n, n, 3), np.float32)
        img[r - 1:r + 1, c - 1:c + 1] = 1000.0  # 2x2 block centred on the pixel corner at (c, r)
        got = _spot_lobe(Probe("angular", img), lobe_direction)
        assert got @ np.array(want, float) > 0.999, ((c, r), got, want)


def test_reconstruction_matches_coefficients(sh9_by_hand):
    img = sh_to_equirect(TRUE, 32, 16)
    want = sh9_by_hand(equirect_dirs_by_hand(32, 16)) @ TRUE
    assert np.abs(img - want).max() < 1e-5
    d = np.random.default_rng(1).normal(size=(50, 3))
    assert np.allclose(eval_sh_lighting(TRUE, d), sh9_by_hand(d) @ TRUE, atol=1e-12)


def test_layout_autodetection_and_errors(tmp_path):
    from prtkit.io.images import save_image

    for shape, layout in [((8, 16, 3), "equirect"), ((12, 12, 3), "angular"), ((12, 16, 3), "cube"),
                          ((16, 12, 3), "cube")]:
        p = tmp_path / f"p{shape[0]}x{shape[1]}.exr"
        save_image(p, np.ones(shape, np.float32))
        assert load_probe(p).layout == layout
    odd = tmp_path / "odd.exr"
    save_image(odd, np.ones((10, 13, 3), np.float32))
    with pytest.raises(PrtkitError, match="layout"):
        load_probe(odd)
    assert load_probe(odd, layout="equirect").pixels.shape == (10, 13, 3)
    with pytest.raises(PrtkitError, match="square"):
        load_probe(odd, layout="angular")
    with pytest.raises(PrtkitError, match="layout must be"):
        load_probe(odd, layout="sphere")
    with pytest.raises(PrtkitError, match="no such file"):
        load_probe(tmp_path / "missing.hdr")


def test_lookups_return_the_pixel_at_its_centre():
    rng = np.random.default_rng(2)
    eq = rng.random((8, 16, 3)).astype(np.float32)
    assert np.allclose(Probe("equirect", eq).lookup(equirect_dirs_by_hand(16, 8)), eq, atol=1e-6)
    faces = rng.random((6, 5, 5, 3)).astype(np.float32)
    assert np.array_equal(Probe("cube", faces).lookup(cube_dirs_by_hand(5)), faces)
    from prtkit.lighting.angular import angular_directions

    ang = rng.random((9, 9, 3)).astype(np.float32)
    d, _, inside = angular_directions(9)
    assert np.array_equal(Probe("angular", ang).lookup(d[inside]), ang[inside])
    # resampling a cube to equirect: the pixel looking along world +Y (top row) shows D3D's +Y face
    up = np.zeros((6, 4, 4, 3), np.float32)
    up[2] = 1.0
    img = Probe("cube", up).to_equirect(16, 8)
    assert img[0].min() == 1.0 and img[-1].max() == 0.0


@pytest.mark.parametrize("shape,order", [((10, 13), 4), ((128, 256), 8), ((3, 1), 2)])
def test_separable_equirect_sum_equals_per_pixel_sum(shape, order):
    """The equirect fast path reorders the same quadrature sum: it must equal the pixel-by-pixel one."""
    from prtkit.lighting.probe import _project_pixels

    img = np.random.default_rng(4).random(shape + (3,)).astype(np.float32) * 10
    p = Probe("equirect", img)
    fast, slow = project_probe(p, order), _project_pixels(p, order)
    assert np.abs(fast - slow).max() < 1e-12 * np.abs(slow).max()
