"""Shared test fixtures: where the real data lives."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
DATA = SHARED / "data"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """../shared/data (the real meshes, probes and published tables)."""
    if not DATA.is_dir():
        pytest.fail(f"the shared data folder {DATA} is missing; tests need ../shared/data beside the checkout")
    return DATA
