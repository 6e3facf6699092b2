"""LDPRT shading (full against the model's own transfer, tables against full) and the command line."""

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt
from prtkit.ldprt.evaluate import full_radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.model import load_ldprt, save_ldprt
from prtkit.lighting.bundled import bundled_probe

from .conftest import random_transfer, sphere_prt


def occluded_cosine(n):
    """A plausible diffuse transfer: the clamped cosine about the normal (over pi) plus visibility-like detail."""
    from prtkit.sh import clamped_cosine_zh, zh_to_sh

    t = zh_to_sh(clamped_cosine_zh(6), n)[:, None, :] / np.pi
    return np.repeat(t, 3, axis=1) + 0.05 * random_transfer(len(n), 3, 6, seed=1, decay=0.6)


@pytest.fixture(scope="module")
def model():
    prt = sphere_prt(occluded_cosine, order=6, subdivisions=3)
    return fit_ldprt(prt, FitSettings(lobes=2, explicit_linear=True))


def test_full_evaluation_is_the_dot_product_with_the_represented_transfer(model):
    L = random_transfer(1, 3, 6, seed=2)[0].T
    ref = np.einsum("pcn,nc->pc", model.transfer(), L)
    rad = full_radiance(model, L)
    assert np.abs(rad - ref).max() < 1e-5 * np.abs(ref).max()


@pytest.fixture(scope="module")
def model_regularised():
    return fit_ldprt(sphere_prt(occluded_cosine, order=6, subdivisions=3), FitSettings(lobes=3, regularise=True))


@pytest.mark.parametrize("method", ["latlong", "cube"])
def test_light_specialised_tables_converge_to_full_evaluation(model_regularised, method):
    """Bilinear lookup is second order: doubling the table resolution cuts the error 2.5-5x (4x in the limit), and with
    least-squares tables (eq. 10) the error is under the issue's 1e-3 at the talk's sizes (64x32 lat-long, 16x16 cube)
    for this high-detail model under Uffizi (benchmarks/ldprt_bench.py measures real bakes). The fit is regularised: an
    unregularised one cancels lobes (|z| ~ 50 here) and multiplies any table's error (docs/ldprt.md)."""
    from prtkit.ldprt.evaluate import cube_tables, latlong_tables, table_radiance
    from prtkit.lighting.probe import load_probe, project_probe

    L = project_probe(load_probe(bundled_probe("uffizi")), 6)
    model = model_regularised
    full = full_radiance(model, L)

    def err(scale):
        tab = latlong_tables(L, 6, 64 * scale, 32 * scale) if method == "latlong" else cube_tables(L, 6, 16 * scale)
        r = table_radiance(model, tab, L)
        return float(np.sqrt(((r - full) ** 2).sum() / (full ** 2).sum()))

    e1, e2 = err(1), err(2)
    assert e1 < 1e-3 and e2 < 3e-4
    assert 2.5 < e1 / e2 < 5.0, (e1, e2)


def test_file_round_trip(model, tmp_path):
    path = save_ldprt(tmp_path / "m.ldprt", model)
    back = load_ldprt(path)
    assert np.array_equal(back.axes, model.axes) and np.array_equal(back.zh, model.zh)
    assert np.array_equal(back.linear, model.linear)
    assert np.allclose(back.transfer(), model.transfer())


def test_cli_fit_info_and_bad_input(tmp_path, capsys):
    prt = sphere_prt(lambda n: random_transfer(len(n), 1, 4, seed=3), order=4)
    src = tmp_path / "in.prt"
    save_prt(src, prt)
    out = tmp_path / "out.ldprt"
    assert main(["ldprt", "fit", str(src), "-o", str(out), "--lobes", "2", "--regularise", "-q"]) == 0
    text = capsys.readouterr().out
    assert "relative RMS" in text and out.exists()
    assert main(["info", str(out)]) == 0
    info = capsys.readouterr().out
    assert any(line.split() == ["lobes", "2"] for line in info.splitlines()), info
    # --ridge sets the lambda (and implies --regularise): a stronger ridge keeps the coefficients smaller
    strong = tmp_path / "strong.ldprt"
    assert main(["ldprt", "fit", str(src), "-o", str(strong), "--lobes", "2", "--ridge", "1e-2", "-q"]) == 0
    assert "lambda 0.01" in capsys.readouterr().out
    from prtkit.ldprt.model import load_ldprt

    weak, stiff = load_ldprt(out), load_ldprt(strong)
    assert stiff.metadata["fit"]["lambda"] == 1e-2 and weak.metadata["fit"]["lambda"] == 1e-3
    # the CLI regularises by default (its file holds half floats); --no-regularise fits without a ridge
    for flag, lam in (([], 1e-3), (["--no-regularise"], 0.0)):
        dst = tmp_path / f"default{len(flag)}.ldprt"
        assert main(["ldprt", "fit", str(src), "-o", str(dst), "--lobes", "2", "-q"] + flag) == 0
        assert load_ldprt(dst).metadata["fit"]["lambda"] == lam
    assert np.array_equal(load_ldprt(tmp_path / "default0.ldprt").zh, weak.zh)
    assert np.abs(stiff.zh.astype(float)).sum() < np.abs(weak.zh.astype(float)).sum()
    for args, what in ((["--lobes", "5"], "--lobes"), (["--lobes", "0"], "--lobes"), (["--ridge", "-1"], "--ridge")):
        bad = tmp_path / "bad.ldprt"
        assert main(["ldprt", "fit", str(src), "-o", str(bad)] + args) == 2
        err = capsys.readouterr().err
        assert what in err and len(err.strip().splitlines()) == 1 and not bad.exists()
    notprt = tmp_path / "x.prt"
    notprt.write_bytes(b"not a zip")
    assert main(["ldprt", "fit", str(notprt), "-o", str(tmp_path / "y.ldprt")]) == 2
    assert "x.prt" in capsys.readouterr().err and not (tmp_path / "y.ldprt").exists()
    huge = sphere_prt(lambda n: 1e6 * random_transfer(len(n), 1, 4, seed=4), order=4)
    save_prt(tmp_path / "huge.prt", huge)
    assert main(["ldprt", "fit", str(tmp_path / "huge.prt"), "-o", str(tmp_path / "h.ldprt")]) == 2
    assert "half floats" in capsys.readouterr().err and not (tmp_path / "h.ldprt").exists()


def test_texel_bake_fits_and_renders(data_dir, tmp_path):
    """A texel bake (Spot's UV layout): frames from UV tangents at each texel's host point, fit and render."""
    from prtkit.bake import bake
    from prtkit.render.camera import orbit
    from prtkit.render.renderer import View

    prt = bake(data_dir / "meshes" / "spot_triangulated.obj", order=3, rays=32, mode="shadowed", texels=(24, 24),
               progress=False)
    model = fit_ldprt(prt, FitSettings(lobes=2))
    assert model.sample_kind == "texels" and model.n_samples == prt.n_samples
    F = model.frames()
    assert np.allclose(np.einsum("pji,pjk->pik", F, F), np.eye(3), atol=1e-6)
    assert model.metadata["fit"]["rel_rms_half"] < 0.1
    path = save_ldprt(tmp_path / "spot.ldprt", model)
    back = load_ldprt(path)
    L = random_transfer(1, 3, 3, seed=5)[0].T
    L[0] += 2.0
    rad = full_radiance(back, L)
    ref = np.einsum("pcn,nc->pc", prt.transfer.astype(np.float64), L) if prt.n_channels == 3 else \
        prt.transfer[:, 0].astype(np.float64) @ L
    assert np.sqrt(((rad - ref) ** 2).sum() / (ref ** 2).sum()) < 0.1
    v = back.mesh_vertices
    img = View(back, orbit(30, 20, bounds=np.stack([v.min(0), v.max(0)]), width=32, height=32), spp=1).shade(rad)
    assert np.isfinite(img).all() and img.max() > 0
