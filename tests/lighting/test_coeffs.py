"""The prtkit.sh coefficients JSON file: exact round trip, documented fields, clear errors."""

import json

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.io.coeffs import load_coeffs, save_coeffs


def test_round_trip_is_exact_and_documented(tmp_path):
    c = np.random.default_rng(0).normal(size=(16, 3))
    p = save_coeffs(tmp_path / "c.json", c, source="probe.hdr", window="none")
    doc = json.loads(p.read_text())
    assert doc["format"] == "prtkit.sh" and doc["version"] == 1 and doc["order"] == 4
    assert doc["convention"] == "real-orthonormal-condon-shortley, +Y up" and doc["quantity"] == "radiance"
    assert len(doc["coefficients"]) == 16 and doc["source"] == "probe.hdr"
    back, meta = load_coeffs(p)
    assert np.array_equal(back, c) and back.dtype == np.float64  # JSON floats keep every bit
    assert meta["window"] == "none" and meta["order"] == 4 and "coefficients" not in meta


def test_bad_files(tmp_path):
    good = json.loads(save_coeffs(tmp_path / "g.json", np.zeros((9, 3))).read_text())
    cases = {
        "broken.json": "{not json",
        "other.json": json.dumps({**good, "format": "something"}),
        "v2.json": json.dumps({**good, "version": 2}),
        "shape.json": json.dumps({**good, "coefficients": [[1, 2, 3]] * 8}),
        "rows.json": json.dumps({**good, "coefficients": [[1, 2]] * 9}),
        "nan.json": json.dumps({**good, "coefficients": [[float("nan"), 0, 0]] * 9}),
        "list.json": "[1, 2, 3]",
    }
    for name, text in cases.items():
        (tmp_path / name).write_text(text)
        with pytest.raises(PrtkitError) as e:
            load_coeffs(tmp_path / name)
        assert name in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(PrtkitError, match="no such file"):
        load_coeffs(tmp_path / "missing.json")
    with pytest.raises(PrtkitError, match="shape"):
        save_coeffs(tmp_path / "x.json", np.zeros((8, 3)))
    with pytest.raises(PrtkitError, match="reserved"):
        save_coeffs(tmp_path / "x.json", np.zeros((4, 3)), order=2)
    assert not (tmp_path / "x.json").exists()
