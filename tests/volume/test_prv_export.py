"""`prtkit export X.prv --json` (and X.vol): the JSON decoded back with an independent quadratic B-spline
evaluator (written here from docs/prv.md, not prtkit's) at random points, against `PRV` queries; bad input."""

import json

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.sh import from_gltf_irradiance_coefficients
from prtkit.viewer.probes import analytic_sky
from prtkit.volume.prv.store import load_prv
from prtkit.volume.store import load_volume

from .test_prv_cli import vol  # noqa: F401 (the module's .vol fixture: the ball on a floor)


def _axis(x, lo, h, n):
    """Control indices (q, 3) and weights (q, 3) of one axis (docs/prv.md, eq. 1); a flat axis: index 0, 1."""
    if n == 0:
        return np.zeros((len(x), 1), int), np.ones((len(x), 1))
    u = np.clip((x - lo) / h, 0, n)
    j = np.minimum(np.floor(u).astype(int), n - 1)
    t = u - j
    w = np.stack([(1 - t) ** 2 / 2, (-2 * t * t + 2 * t + 1) / 2, t * t / 2], 1)
    return j[:, None] + np.arange(3), w


def spline(doc, key, pts):
    """sum_levels sum_27 B_i(x) (c_i + (y - H) s_i) of the rows `key` ("coeffs", or "irradianceCoefficients"
    with "slopeIrradianceCoefficients"), x clamped onto the bounds and a slice's slab: (q, ...) float64."""
    b = np.asarray(doc["bounds"])
    p = np.clip(pts, b[0], b[1])
    H = doc["slice_y"]
    if H is not None:
        p[:, 1] = np.clip(p[:, 1], H - doc["slab"], H + doc["slab"])
    slope_key = "slope" if key == "coeffs" else "slopeIrradianceCoefficients"
    total = 0.0
    for lv in doc["levels"]:
        rows = np.asarray(lv[key], np.float64)
        slope = None if lv[slope_key] is None else np.asarray(lv[slope_key], np.float64)
        where = None if lv["active"] is None else {k: i for i, k in enumerate(lv["active"])}
        ax = [_axis(p[:, a], lv["lo"][a], lv["cell"][a], lv["cells"][a]) for a in range(3)]
        sy, sz = lv["shape"][1], lv["shape"][2]
        acc = np.zeros((len(p),) + np.asarray(lv[key][0]).shape)
        for a in range(ax[0][0].shape[1]):
            for bb in range(ax[1][0].shape[1]):
                for c in range(ax[2][0].shape[1]):
                    k = (ax[0][0][:, a] * sy + ax[1][0][:, bb]) * sz + ax[2][0][:, c]
                    w = ax[0][1][:, a] * ax[1][1][:, bb] * ax[2][1][:, c]
                    r = k if where is None else np.array([where.get(int(x), -1) for x in k])
                    ok = r >= 0
                    val = rows[r[ok]]
                    if slope is not None:
                        val = val + (p[ok, 1] - H).reshape((-1,) + (1,) * (val.ndim - 1)) * slope[r[ok]]
                    acc[ok] += w[ok].reshape((-1,) + (1,) * (val.ndim - 1)) * val
        total = total + acc
    return total


@pytest.fixture(scope="module")
def prvs(vol):  # noqa: F811
    d, out = vol
    paths = {}
    for name, args in (("sparse", ["--levels", "2", "--coarse", "2", "--threshold", "0.005"]),
                       ("slice", ["--levels", "2", "--coarse", "2", "--slice", "y=0.55", "--luma-fine", "--half"]),
                       ("pca", ["--levels", "1", "--coarse", "2", "--pca", "1,8", "--pca-basis", "samples"])):
        paths[name] = d / f"{name}.prv"
        assert main(["volume", "fit", str(out), "-o", str(paths[name]), "-q"] + args) == 0
    return d, paths


@pytest.mark.parametrize("name", ["sparse", "slice", "pca"])
def test_lit_json_decodes_to_the_prv_queries(prvs, tmp_path, capsys, name):
    d, paths = prvs
    prv = load_prv(paths[name])
    if name == "sparse":
        assert prv.levels[1].active is not None         # the sparse path is exercised
    j = tmp_path / "prv.json"
    assert main(["export", str(paths[name]), "--json", str(j), "--lighting", "sky"]) == 0
    assert "lit by sky" in capsys.readouterr().out
    doc = json.loads(j.read_text())
    assert doc["format"] == "prtkit.prv.json" and doc["order_out"] == 3
    light = np.asarray(analytic_sky(prv.order_in)["sh"])
    q = np.random.default_rng(0).uniform(prv.bounds[0] - 0.2, prv.bounds[1] + 0.2, (150, 3))   # some clamped
    want = prv.radiance_at(q, light)                                       # (q, 9, 3)
    got = spline(doc, "coeffs", q).reshape(len(q), 3, 9).transpose(0, 2, 1)
    scale = np.abs(want).max()
    assert np.abs(got - want).max() < 1e-5 * scale + 2e-6 * 27 * len(prv.levels)   # JSON rounds to 1e-6
    irr = spline(doc, "irradianceCoefficients", q)                          # (q, 9, 3), glTF's form
    back = np.stack([from_gltf_irradiance_coefficients(e) for e in irr])
    assert np.abs(back - want).max() < 1e-4 * scale


def test_transfer_json_decodes_to_the_transfer(prvs, tmp_path):
    d, paths = prvs
    prv = load_prv(paths["slice"])                       # luminance finer level, slice: both paths
    j = tmp_path / "t.json"
    assert main(["export", str(paths["slice"]), "--json", str(j), "--transfer"]) == 0
    doc = json.loads(j.read_text())
    q = np.random.default_rng(1).uniform(prv.bounds[0], prv.bounds[1], (100, 3))
    S = prv.matrix_size
    got = 0.0
    for i, lv in enumerate(doc["levels"]):               # a luminance level's one matrix adds to every channel
        one = dict(doc, levels=[lv])
        v = spline(one, "coeffs", q).reshape(len(q), 1 if lv["luma"] else 3, S)
        got = got + v
    want = prv.transfer_at(q).reshape(len(q), 3, S)
    assert doc["levels"][1]["luma"] and np.abs(got - want).max() < 1e-4 * np.abs(want).max()


def test_vol_json_through_the_top_level_export(vol, tmp_path):  # noqa: F811
    d, out = vol
    j = tmp_path / "v.json"
    assert main(["export", str(out), "--json", str(j), "--lighting", "sky"]) == 0
    doc = json.loads(j.read_text())
    v = load_volume(out)
    assert doc["format"] == "prtkit.volume.json" and len(doc["probes"]) == v.samples.n


@pytest.mark.parametrize("args, message", [
    (["--web", "SITE"], "a volume exports as --json only"),
    ([], "nothing to export"),
    (["--json", "OUT", "--lighting", "nowhere"], "--lighting 'nowhere'"),
])
def test_bad_input_is_one_line_and_exit_2(prvs, tmp_path, capsys, args, message):
    d, paths = prvs
    args = [str(tmp_path / "site") if a == "SITE" else str(tmp_path / "o.json") if a == "OUT" else a for a in args]
    rc = main(["export", str(paths["sparse"])] + args)
    err = capsys.readouterr().err
    assert rc == 2 and message in err and err.count("\n") == 1, err
    assert not (tmp_path / "o.json").exists() and not (tmp_path / "site").exists()


def test_json_of_a_bake_is_refused(tmp_path, capsys):
    from prtkit.bake import bake
    from prtkit.io.prtfile import save_prt
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    prt = tmp_path / "f.prt"
    save_prt(prt, bake(Scene([object_from_arrays("floor", *plane_mesh(1.0, 2)[:2])]), order=2, rays=8,
                       mode="unshadowed", progress=False))
    assert main(["export", str(prt), "--json", str(tmp_path / "o.json")]) == 2
    err = capsys.readouterr().err
    assert "not a volume" in err and err.count("\n") == 1
