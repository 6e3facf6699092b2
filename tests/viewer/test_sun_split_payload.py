"""The sun split's payload (prtkit.viewer.payload_sun): each probe's sun cut out and measured, the sun's SH
light, and the bake's bounce parts as the extra transfer set. References: the probe's own projection (the sun
moved, not lost), Lambert's law for the directional light, and the bake's arrays."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.lighting.probe import load_probe
from prtkit.lighting.relighting import relighting_coeffs
from prtkit.sh import eval_sh, lambertian_band_factors
from prtkit.viewer import build_payload
from prtkit.viewer.payload_sun import sun_split


@pytest.fixture(scope="module")
def quarry(data_dir):
    return load_probe(data_dir / "probes" / "quarry_01_1k.hdr")


def test_the_sun_is_moved_not_lost(quarry):
    """Unwindowed, the whole probe's SH = the cut probe's SH + the sun as a delta of irradiance E along s
    (coefficients E Y_lm(s)), to the disk's few-pixel extent; the sun is in the quarry's bright sky."""
    split = sun_split(quarry, 3, window="none")
    whole = relighting_coeffs(quarry, 3, window="none")
    s, E = np.asarray(split["direction"]), np.asarray(split["irradiance"])
    moved = np.asarray(split["sh"]) + eval_sh(s[None], 3)[0][:, None] * E
    np.testing.assert_allclose(moved, whole, rtol=0, atol=2e-3 * np.abs(whole).max())
    assert s[1] > 0 and E.min() > 0 and 0 < split["solidAngle"] < 1e-2
    # the sun is nearly half of the probe's mean radiance (L00): the split matters
    assert (eval_sh(s[None], 3)[0][:, None] * E)[0].sum() > 0.4 * whole[0].sum()


def test_sun_sh_lights_a_surface_facing_it_by_lambert(quarry):
    """The sun's SH (directional_light of radiance E / pi): a unit-albedo surface facing it has exit radiance
    E / pi (Ramamoorthi & Hanrahan 2001, eq. 7: E(n) = sum A_l L_lm Y_lm(n))."""
    split = sun_split(quarry, 4, window="auto")
    s, E = np.asarray(split["direction"]), np.asarray(split["irradiance"])
    A = np.repeat(lambertian_band_factors(4), 2 * np.arange(4) + 1)
    exit_radiance = (eval_sh(s[None], 4)[0] * A) @ np.asarray(split["sunSh"]) / np.pi
    np.testing.assert_allclose(exit_radiance, E / np.pi, rtol=1e-6)


def test_probes_without_a_sun_have_no_split(data_dir):
    from prtkit.viewer.probes import analytic_sky, probe_from_file

    assert probe_from_file(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 3)["sunSplit"] is None
    sky = analytic_sky(3)["sunSplit"]            # the analytic sky's lobe 40 max(0, d.s)^64 about (1, 2, 1)
    assert np.asarray(sky["direction"]) @ (np.array([1.0, 2.0, 1.0]) / np.sqrt(6)) > 0.999


def _probes(quarry_path):
    from prtkit.viewer.probes import probe_from_file

    return [probe_from_file(quarry_path, 3, "quarry", "quarry")]


def test_indirect_set_is_the_bounce_parts(bunny, data_dir):
    _, prt, prtc = bunny
    probes = _probes(data_dir / "probes" / "quarry_01_1k.hdr")
    indirect = prt.transfer - prt.bounces[0]
    n, c, n2 = indirect.shape
    full = build_payload(prt, probes=probes, compress=False, show_progress=False)
    entry = full.manifest["sunIndirect"]
    assert entry["kind"] == "full" and entry["id"] not in [s["id"] for s in full.manifest["sets"]]
    got = np.frombuffer(full.blobs[entry["transfer"]["url"]], np.float32).reshape(n, -1)[:, : c * n2]
    np.testing.assert_array_equal(got, indirect.reshape(n, -1))
    assert full.manifest["probes"][0]["sunSplit"]["direction"] == probes[0]["sunSplit"]["direction"]

    comp = build_payload(prt, probes=probes, compressed_form=prtc, show_progress=False)
    e, blobs = comp.manifest["sunIndirect"], comp.blobs
    assert e["kind"] == "compressed" and (e["clusters"], e["vectors"]) == (prtc.basis.shape[0], prtc.basis.shape[1])
    basis = np.frombuffer(blobs[e["basis"]["url"]], np.float32).reshape(e["basis"]["shape"])
    w = np.frombuffer(blobs[e["weights"]["url"]], np.dtype(e["weights"]["dtype"])).reshape(n, -1)
    ids = np.frombuffer(blobs[e["clusterIds"]["url"]], np.dtype(e["clusterIds"]["dtype"])).astype(int)
    assert w.dtype == np.float32
    N = e["vectors"]
    rec = basis[ids, 0] + np.einsum("nj,njck->nck", w[:, :N], basis[ids, 1:])
    rel = np.sqrt(((rec - indirect) ** 2).mean() / (indirect ** 2).mean())
    main = prtc.metadata["compression"]["rel_rms"]          # the shown set's own error, same K and N
    print(f"sun indirect set: rel. RMS {100 * rel:.2f}% (the total's compression: {100 * main:.2f}%)")
    assert rel < max(0.08, 1.5 * main), (rel, main)

    from dataclasses import replace

    no_bounces = replace(prt, bounces=None)
    assert "sunIndirect" not in build_payload(no_bounces, probes=probes, compress=False,
                                              show_progress=False).manifest
