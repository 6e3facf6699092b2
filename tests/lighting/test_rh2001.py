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


@pytest.fixture(scope="module")
def check(data_dir):
    return json.loads((data_dir / "probes" / "sh9_projection_check.json").read_text())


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


@pytest.mark.parametrize("fname,entry", [("grace_probe.float", "grace_probe.float (angular map, R&H frame)"),
                                         ("rnl_cross.dds", "rnl_cross.dds (D3D cube frame)")])
def test_raw_coefficients_match_an_independent_projection(data_dir, check, fname, entry):
    """sh9_projection_check.json holds another implementation's R&H-basis coefficients in the file frame."""
    want = np.array(check[entry]["raw_coeffs_file_frame"])
    got = to_rh2001(project_probe(data_dir / "probes" / fname, 3))
    assert np.abs(got - want).max() < 1e-6 * np.abs(want).max()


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
