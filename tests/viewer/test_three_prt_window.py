"""three-prt's automatic window (js/three-prt/src/window.ts, issue #9) against prtkit.sh.windowing, in headless
Chromium on the harness page.

The static export page projects a dropped .hdr in the browser (three-prt projectHDR); like every place where
prtkit turns a probe into lighting (prtkit.lighting.relighting_coeffs) it now windows by default with the
gentlest Hanning window whose reconstruction is non-negative. Checked on the bundled probes (Uffizi, Grace) and
the test data's quarry probe (which all need widths under 2 bands), and a 20-degree disk light over a dim sky
(a gentle window, about 6 bands at order 6):

- the Hanning and Lanczos factors equal prtkit's;
- windowSH ('auto') on prtkit's own projection gives prtkit's width and coefficients, and prtkit's minimum finder
  finds no negative light in what the page made (an independent check of the page's minimum search);
- projectHDR / PRTLighting.loadHDR window by default ('auto'), and 'none' keeps the raw projection.
"""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

PROBES = {"uffizi": "uffizi_latlong_256x128.hdr", "grace": "grace_latlong_256x128.hdr", "quarry": "quarry_01_1k.hdr"}
P = "window.harness.PRT"


def _cone_light(d):
    """(n, 3) radiance: a 20-degree disk light towards (0.3, 0.8, -0.5) over a dim bluish sky."""
    axis = np.array([0.3, 0.8, -0.5]) / np.linalg.norm([0.3, 0.8, -0.5])
    disk = (d @ axis > np.cos(np.radians(20))).astype(float)
    return np.stack([3.0 * disk + 0.05, 2.0 * disk + 0.1, 0.2 + 0 * disk], axis=1)


@pytest.fixture(scope="module")
def probe_folder(data_dir, tmp_path_factory):
    folder = tmp_path_factory.mktemp("window_probes")
    for name, file in PROBES.items():
        shutil.copyfile(data_dir / "probes" / file, folder / f"{name}.hdr")
    return folder


def test_auto_window_matches_prtkit(drive, serve_three_prt, probe_folder, data_dir, page_errors):
    from prtkit.lighting import project_probe
    from prtkit.lighting.relighting import relighting_coeffs
    from prtkit.sh.windowing import hanning_window, lanczos_window, reconstruction_minimum, window_coefficients

    from prtkit.sh import project_function

    cases = [("uffizi", 3), ("grace", 6), ("quarry", 6), ("cone", 6), ("cone", 4)]
    raw = {c: project_probe(data_dir / "probes" / PROBES[c[0]], c[1]) for c in cases if c[0] != "cone"}
    for c in cases:
        if c[0] == "cone":          # a 20-degree disk light over a dim sky: a gentle window (width ~6 bands)
            raw[c] = project_function(_cone_light, c[1])
    steps = [{"eval": f"return [[{P}.hanningWindow(6).map(Number), {P}.hanningWindow(5, 3.5)],"
                      f"[{P}.lanczosWindow(6), {P}.lanczosWindow(5, 2.25)]].map(p => p.map(a => Array.from(a)));"}]
    for c in cases:
        steps.append({"eval": f"const r = {P}.windowSH({json.dumps(raw[c].reshape(-1).tolist())});"
                              "return { c: Array.from(r.coefficients), info: r.info };"})
    steps.append({"eval": f"""
const L = new {P}.PRTLighting();
const auto = await L.loadHDR('/data/grace.hdr', 6);
const none = {P}.projectHDR(await (await fetch('/data/grace.hdr')).arrayBuffer(), 6, 'grace.hdr', 'none');
let bad = null;
try {{ {P}.windowSH(auto.raw, {{ kind: 'kaiser' }}); }} catch (e) {{ bad = e.message; }}
return {{ lit: Array.from(L.coefficients), sh: Array.from(auto.sh), raw: Array.from(auto.raw), info: auto.window,
          none: Array.from(none.sh), noneInfo: none.window, bad }};"""})
    out = drive({"url": serve_three_prt(probe_folder) + "harness/index.html", "ready": "window.harness",
                 "steps": steps, "timeoutMs": 120000})
    assert page_errors(out) == []
    (hann, lanc), *windowed, hdr = out["results"]
    np.testing.assert_allclose(hann[0], hanning_window(6), atol=1e-15)
    np.testing.assert_allclose(hann[1], hanning_window(5, 3.5), atol=1e-15)
    np.testing.assert_allclose(lanc[0], lanczos_window(6), atol=1e-15)
    np.testing.assert_allclose(lanc[1], lanczos_window(5, 2.25), atol=1e-15)
    for c, got in zip(cases, windowed):
        ref, info = window_coefficients(raw[c], "auto")
        order = c[1]
        assert info["min_before"] < 0, f"{c}: the probe should ring, or the check shows nothing"
        assert got["info"]["kind"] == "auto" and got["info"]["minBefore"] == pytest.approx(info["min_before"],
                                                                                            rel=1e-6)
        # the bisection's last steps (t to 6e-8) may break the other way where the two minimum searches
        # differ in their last digits: widths agree to 1e-5, coefficients to 1e-5 of L00
        assert got["info"]["width"] == pytest.approx(info["width"], rel=1e-5), c
        c_ts = np.array(got["c"]).reshape(order * order, 3)
        np.testing.assert_allclose(c_ts, ref, atol=1e-5 * np.abs(ref[0]).max(), err_msg=str(c))
        assert np.min(reconstruction_minimum(c_ts)[0]) >= -1e-6 * np.abs(ref[0]).max(), c
        assert got["info"]["minAfter"] >= -1e-6 * np.abs(ref[0]).max()
    # the page's own projection (midpoint solid angles) windowed by default, against relighting_coeffs
    ref = relighting_coeffs(data_dir / "probes" / PROBES["grace"], 6)
    raw_ref = project_probe(data_dir / "probes" / PROBES["grace"], 6)
    scale = np.abs(ref[0]).max()
    assert hdr["info"]["kind"] == "auto" and hdr["info"]["width"] is not None
    np.testing.assert_allclose(np.array(hdr["lit"]), np.array(hdr["sh"]))
    np.testing.assert_allclose(np.array(hdr["sh"]).reshape(36, 3), ref, atol=2e-3 * scale)
    np.testing.assert_allclose(np.array(hdr["raw"]).reshape(36, 3), raw_ref, atol=2e-3 * scale)
    np.testing.assert_allclose(np.array(hdr["none"]), np.array(hdr["raw"]))
    assert hdr["noneInfo"]["kind"] == "none" and hdr["noneInfo"]["width"] is None
    assert not np.allclose(hdr["sh"], hdr["raw"], atol=1e-3 * scale)      # the window did something
    assert "window must be 'auto', 'none'" in hdr["bad"]
