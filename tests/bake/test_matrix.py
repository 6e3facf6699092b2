"""Transfer matrices per surface sample (glossy PRT, prtkit.bake.matrix), against independent references."""

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.bake.matrix import bake_matrices
from prtkit.errors import PrtkitError
from prtkit.io.matrixfile import load_prtm, save_prtm
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import plane_mesh, sphere_mesh
from prtkit.sh import eval_sh
from prtkit.sh.zonal import clamped_cosine_zh, zh_to_sh


def _hemisphere_operator(n, order_out, order_in, nodes=48):
    """int_{w.n > 0} Y_o(w) Y_i(w) dw by Gauss-Legendre in cos(theta) about n and the midpoint rule in phi
    (exact for these polynomials up to the quadrature's degree)."""
    x, w = np.polynomial.legendre.leggauss(nodes)
    ct, wt = 0.5 * (x + 1.0), 0.5 * w                      # cos(theta) in (0, 1)
    phi = (np.arange(2 * nodes) + 0.5) * (np.pi / nodes)
    n = np.asarray(n, float) / np.linalg.norm(n)
    a = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    a /= np.linalg.norm(a)
    b = np.cross(n, a)
    st = np.sqrt(1 - ct ** 2)
    d = (ct[:, None, None] * n + st[:, None, None] * (np.cos(phi)[None, :, None] * a
                                                       + np.sin(phi)[None, :, None] * b)).reshape(-1, 3)
    wq = np.repeat(wt * (np.pi / nodes), len(phi))
    return np.einsum("j,jo,ji->oi", wq, eval_sh(d, order_out), eval_sh(d, order_in))


@pytest.fixture(scope="module")
def sphere_scene():
    v, f = sphere_mesh(1.0, 2)[:2]
    return Scene([object_from_arrays("ball", v, f, albedo=0.7)])


def test_unshadowed_sphere_is_the_visible_hemisphere_projection(sphere_scene):
    m = bake_matrices(sphere_scene, mode="unshadowed", order=3, order_out=4, rays=8192, progress=False)
    assert m.transfer.shape == (len(m.positions), 1, 16, 9)
    for p in (0, 7, 40):
        ref = _hemisphere_operator(m.normals[p], 4, 3)
        assert np.abs(m.transfer[p, 0] - ref).max() < 0.01
    # convex: the shadowed bake casts rays and finds nothing to hit, so it must agree with the unshadowed one
    s = bake_matrices(sphere_scene, mode="shadowed", order=3, order_out=4, rays=8192, progress=False)
    assert np.abs(s.transfer - m.transfer).max() < 1e-5
    assert s.metadata["rays_cast"] > 0


@pytest.fixture(scope="module")
def ball_on_floor():
    fv, ff = plane_mesh(4.0, 8)[:2]
    sv, sf = sphere_mesh(0.6, 2)[:2]
    return Scene([object_from_arrays("floor", fv, ff, albedo=0.6),
                  object_from_arrays("ball", sv + [0.0, 0.7, 0.0], sf, albedo=(0.8, 0.8, 0.8))])


def test_diffuse_contraction_matches_the_vector_bake(ball_on_floor):
    """rho/pi times the clamped cosine about n applied to T gives the diffuse transfer vector, which the vector
    baker (tested against Mitsuba in tests/reference) computes with its own rays: the two must agree."""
    m = bake_matrices(ball_on_floor, mode="interreflected", bounces=1, order=3, order_out=5, rays=4096,
                      bounce_rays=512, progress=False)
    v = bake(ball_on_floor, mode="interreflected", bounces=1, order=3, rays=2048, progress=False)
    assert m.bounces.shape[0] == 2 and np.allclose(m.bounces.sum(axis=0), m.transfer, atol=1e-6)
    cos = zh_to_sh(clamped_cosine_zh(5), m.normals)                        # (n, 25)
    vec = np.einsum("no,ncoi->nci", cos, m.transfer) * (m.albedo[:, :1, None] / np.pi)
    ref = v.transfer[:, :1]
    err = np.abs(vec - ref)[:, 0, :4].mean() / np.abs(ref[:, 0, :4]).mean()
    assert err < 0.015           # without the bounce part it is 0.13
    # the bounce part is the light off the floor and the ball: present, a fraction of the sky's
    b0 = np.abs(m.bounces[0, :, 0, 0, 0]).mean()
    b1 = np.abs(m.bounces[1, :, 0, 0, 0]).mean()
    assert 0.02 * b0 < b1 < 0.5 * b0


def test_matrix_file_round_trip(tmp_path, sphere_scene):
    m = bake_matrices(sphere_scene, mode="unshadowed", order=2, rays=256, progress=False)
    back = load_prtm(save_prtm(tmp_path / "m.prtm", m))
    assert back.order_out == 2 and np.array_equal(back.transfer, m.transfer)
    assert back.bounces.shape == (1,) + m.transfer.shape


def test_matrix_bake_refuses_what_memory_cannot_hold(sphere_scene, monkeypatch):
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "1000000")
    with pytest.raises(PrtkitError, match="matrix bake of .* vertices at order 6 -> 6.*needs about"):
        bake_matrices(sphere_scene, mode="unshadowed", order=6, rays=64, progress=False)


def test_cli_matrix_bake(tmp_path, capsys, monkeypatch, data_dir):
    from prtkit.cli.main import main

    out = tmp_path / "bunny.prtm"     # the small bunny: the file's layout is checked, not the bake (test_matrix)
    assert main(["bake", str(data_dir / "meshes" / "bunny.ply"), "--transfer", "matrix", "--order", "3", "--order-out", "4", "--rays", "64",
                 "--bounces", "1", "--bounce-rays", "16", "-q", "-o", str(out)]) == 0
    m = load_prtm(out)
    assert m.transfer.shape[2:] == (16, 9) and m.bounces.shape[0] == 2
    capsys.readouterr()
    assert main(["bake", "demo", "--transfer", "matrix", "-q", "-o", str(tmp_path / "x.prt")]) == 2
    assert "writes a .prtm file" in capsys.readouterr().err and not (tmp_path / "x.prt").exists()
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "50M")
    assert main(["bake", "demo", "--transfer", "matrix", "--order", "6", "-q", "-o", str(tmp_path / "y.prtm")]) == 2
    err = capsys.readouterr().err
    assert "needs about" in err and "--order-out 6" in err and len(err.strip().splitlines()) == 1


def test_streamed_bake_equals_the_in_memory_one(tmp_path, ball_on_floor, capsys, monkeypatch):
    from prtkit.cli.main import main

    kw = dict(mode="interreflected", bounces=1, order=2, order_out=3, rays=256, bounce_rays=64, progress=False)
    ram = bake_matrices(ball_on_floor, **kw)
    disk = bake_matrices(ball_on_floor, stream_dir=tmp_path, **kw)
    assert isinstance(disk.transfer, np.memmap) and np.array_equal(disk.transfer, ram.transfer)
    assert np.array_equal(disk.bounces, ram.bounces)
    # the CLI: refused in memory with the size, baked through disk with --stream, nothing left behind
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "60M")
    out = tmp_path / "cli" / "d.prtm"
    out.parent.mkdir()
    args = ["bake", "demo", "--transfer", "matrix", "--order", "5", "--rays", "16", "--bounces", "0", "-o", str(out)]
    assert main(args + ["-q"]) == 2 and "--stream keeps them on disk" in capsys.readouterr().err
    assert main(args + ["--stream"]) == 0
    assert "streamed through disk" in capsys.readouterr().out
    assert sorted(p.name for p in out.parent.iterdir()) == ["d.prtm"]
