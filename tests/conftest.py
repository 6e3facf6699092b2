"""Shared test fixtures: where the real data lives."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """tests/data: the real meshes, probes, scenes and published tables (origins in tests/data/SOURCES.md)."""
    if not DATA.is_dir():
        pytest.fail(f"the test data folder {DATA} is missing; it ships with the repository")
    return DATA
