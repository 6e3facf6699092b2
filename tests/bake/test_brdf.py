"""BRDF lobes about the reflected direction (prtkit.scene.brdf) against quadrature, and their scene-file input."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.scene import load_scene
from prtkit.scene.brdf import BRDF, blinn_phong_zh, phong_zh
from prtkit.sh import eval_sh
from prtkit.sh.zonal import project_zonal


@pytest.mark.parametrize("s", [1.0, 4.0, 17.5, 64.0, 400.0])
def test_phong_zh_matches_quadrature(s):
    """The closed form (Gradshteyn-Ryzhik 7.126.2) against composite Gauss-Legendre projection of the lobe."""
    ref = project_zonal(lambda t: 0.3 * (s + 1) / (2 * np.pi) * np.maximum(t, 0.0) ** s, 10, panels=16,
                        nodes_per_panel=int(s) // 2 + 32)
    assert np.allclose(phong_zh(s, 10, 0.3), ref, rtol=1e-9, atol=1e-12)
    # large s: the band factors tend to exp(-l^2 / 2s) (Ramamoorthi-Hanrahan 2002, eq. 9)
    if s >= 64:
        l = np.arange(10)
        band = np.sqrt(4 * np.pi / (2 * l + 1)) * phong_zh(s, 10) / np.exp(-l ** 2 / (2 * s))
        assert np.all(np.abs(band - 1) < 0.1)


@pytest.mark.parametrize("s", [8.0, 40.0])
def test_blinn_phong_zh_matches_the_brdf_at_normal_incidence(s):
    """Project the normalised Blinn-Phong BRDF times the cosine, evaluated with 3D half vectors for v = n, on a
    dense sphere grid (midpoint in phi, Gauss-Legendre in z): it must match the ZH coefficients along n."""
    n = np.array([0.0, 0.0, 1.0])
    z, wz = np.polynomial.legendre.leggauss(400)
    phi = (np.arange(64) + 0.5) * (2 * np.pi / 64)
    zz, pp = np.meshgrid(z, phi, indexing="ij")
    r = np.sqrt(1 - zz ** 2)
    w = np.stack([r * np.cos(pp), r * np.sin(pp), zz], -1).reshape(-1, 3)
    wt = np.repeat(wz * 2 * np.pi / 64, 64)
    h = w + n
    h /= np.linalg.norm(h, axis=1, keepdims=True)
    f = 0.7 * (s + 8) / (8 * np.pi) * np.maximum(h @ n, 0) ** s * np.maximum(w @ n, 0)
    sh = eval_sh(w, 5).T @ (wt * f)
    zh = blinn_phong_zh(s, 5, 0.7)
    assert np.allclose(sh[[0, 2, 6, 12, 20]], zh, rtol=1e-3, atol=1e-5)
    assert np.abs(np.delete(sh, [0, 2, 6, 12, 20])).max() < 1e-8        # zonal about n


def test_required_order_and_refusal():
    b = BRDF("phong", 32.0, 0.5)
    need = b.required_order()
    assert b.truncation_tail(need) <= 0.25 < b.truncation_tail(need - 1)
    b.check_order(need, "x")
    with pytest.raises(PrtkitError, match=f"needs order {need}"):
        b.check_order(need - 1, "object 'bunny'")
    # sharper lobes need more bands
    assert BRDF("phong", 128.0, 0.5).required_order() > need > BRDF("phong", 8.0, 0.5).required_order()


def test_scene_file_brdf(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[[objects]]\nshape = "sphere"\nbrdf = { kind = "phong", exponent = 32, specular = 0.5 }\n'
                 '[[objects]]\nshape = "plane"\n')
    sc = load_scene(p)
    assert sc.objects[0].brdf == BRDF("phong", 32.0, 0.5) and sc.objects[1].brdf is None
    for text, msg in [('brdf = { kind = "ward" }', "brdf kind must be one of lambert, phong, blinn-phong"),
                      ('brdf = { kind = "phong", exponent = -1 }', "brdf exponent must be a number in"),
                      ('brdf = { kind = "phong", exponent = 8, specular = 2 }', "brdf specular"),
                      ('brdf = { kind = "phong", exponent = 8, gloss = 1 }', "unknown brdf key")]:
        p.write_text(f'[[objects]]\nshape = "sphere"\n{text}\n')
        with pytest.raises(PrtkitError, match=msg) as e:
            load_scene(p)
        assert str(p) in str(e.value)


def test_matrix_bake_refuses_a_lobe_sharper_than_its_order(tmp_path, capsys):
    from prtkit.cli.main import main

    p = tmp_path / "s.toml"
    p.write_text('[[objects]]\nshape = "sphere"\nsubdivisions = 1\nbrdf = { kind = "phong", exponent = 200 }\n')
    out = tmp_path / "s.prtm"
    assert main(["bake", str(p), "--transfer", "matrix", "--order", "3", "-q", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "exponent 200 is sharper than order 3" in err and "needs order" in err and not out.exists()
