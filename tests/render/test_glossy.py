"""Glossy exit radiance toward the viewer (prtkit.render.glossy) against direct quadrature of the lobe."""

import numpy as np
import pytest

from prtkit.bake.matrix import bake_matrices
from prtkit.render.glossy import glossy_exit_radiance, reflect, schlick
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.brdf import BRDF
from prtkit.scene.shapes import sphere_mesh
from prtkit.sh import eval_sh


def _light(order=3):
    l = np.random.default_rng(5).normal(0, 0.4, (order * order, 3))
    l[0] = 3.0
    return l


@pytest.fixture(scope="module")
def ball():
    v, f = sphere_mesh(1.0, 2)[:2]
    o = object_from_arrays("ball", v, f, albedo=0.4)
    o.brdf = BRDF("phong", 6.0, 0.5)
    return bake_matrices(Scene([o]), mode="unshadowed", order=3, order_out=8, rays=16384, progress=False)


def test_exit_radiance_matches_quadrature_of_the_lobe(ball):
    """Convex, unshadowed: L_o(v) = Int_{w.n>0} L(w) [rho_d/pi (n.w) + rho_s (s+1)/(2pi) max(R.w,0)^s] dw, by a
    dense quadrature of the light function itself (no SH products, no transfer matrix)."""
    l = _light()
    eye = np.array([0.3, 1.2, 4.0])
    out = glossy_exit_radiance(ball, l, eye)
    z, wz = np.polynomial.legendre.leggauss(200)
    phi = (np.arange(400) + 0.5) * (2 * np.pi / 400)
    zz, pp = np.meshgrid(z, phi, indexing="ij")
    r = np.sqrt(1 - zz ** 2)
    w = np.stack([r * np.cos(pp), zz, r * np.sin(pp)], -1).reshape(-1, 3)
    wt = np.repeat(wz * 2 * np.pi / 400, 400)
    L = eval_sh(w, 3) @ l                                                           # (Q, 3)
    front = [p for p in range(ball.n_samples) if (eye - ball.positions[p]) @ ball.normals[p] > 0.3][:12]
    assert len(front) >= 6
    for p in front:
        n = ball.normals[p] / np.linalg.norm(ball.normals[p])
        v = (eye - ball.positions[p]) / np.linalg.norm(eye - ball.positions[p])
        R = reflect(v[None], n[None])[0]
        cos = w @ n
        vis = cos > 0
        f = 0.4 / np.pi * cos + 0.5 * 7 / (2 * np.pi) * np.maximum(w @ R, 0) ** 6
        ref = (wt[vis, None] * f[vis, None] * L[vis]).sum(axis=0)
        assert np.allclose(out[p], ref, rtol=0.02), (p, out[p], ref)


def test_view_dependence_and_fresnel(ball):
    l = _light()
    a = glossy_exit_radiance(ball, l, [0.0, 0.0, 5.0])
    b = glossy_exit_radiance(ball, l, [5.0, 0.0, 0.0])
    lam = glossy_exit_radiance(ball, l, [0.0, 0.0, 5.0], brdf=BRDF())
    assert np.abs(a - b).max() > 0.05 * np.abs(a).max()          # glossy: the view matters
    lam2 = glossy_exit_radiance(ball, l, [5.0, 0.0, 0.0], brdf=BRDF())
    assert np.allclose(lam, lam2)                                # Lambertian: it does not
    fr = glossy_exit_radiance(ball, l, [0.0, 0.0, 5.0], brdf=BRDF("phong", 6.0, 0.5, fresnel=True))
    nv = np.einsum("nj,nj->n", ball.normals, np.array([0.0, 0.0, 5.0]) - ball.positions)
    nv /= np.linalg.norm(np.array([0.0, 0.0, 5.0]) - ball.positions, axis=1)
    F = 0.5 + 0.5 * (1 - np.clip(nv, 0, 1)) ** 5                  # Schlick with F0 = rho_s scales the lobe
    assert np.allclose(fr - lam, (a - lam) * (F / 0.5)[:, None], atol=1e-5)
    assert schlick(0.5, 0.5) == pytest.approx(0.5 + 0.5 * 0.5 ** 5)


def test_render_cli_matrix_bake(tmp_path, capsys):
    from prtkit.cli.main import main

    scene = tmp_path / "s.toml"
    scene.write_text('[[objects]]\nshape = "sphere"\nsubdivisions = 2\nalbedo = 0.3\n'
                     'brdf = { kind = "phong", exponent = 8, specular = 0.6 }\n')
    out = tmp_path / "s.prtm"
    assert main(["bake", str(scene), "--transfer", "matrix", "--order", "3", "--order-out", "6", "--rays", "512",
                 "--mode", "shadowed", "-q", "-o", str(out)]) == 0
    png = tmp_path / "s.png"
    assert main(["render", str(out), "--light", "sun:1,1,1", "--width", "48", "--height", "48", "--spp", "1",
                 "-o", str(png)]) == 0
    from PIL import Image

    img = np.asarray(Image.open(png))
    assert img.shape[:2] == (48, 48) and img[..., :3].max() > 100
    assert main(["info", str(out)]) == 0
    assert "matrices" in capsys.readouterr().out
