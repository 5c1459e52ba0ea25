"""Shared fixtures: the JSBSim root under test and the raw reference data."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

import pyjsb_highalpha as pkg

#: JSBSim root used by the model tests (override with $PYJSB_TEST_ROOT)
TEST_ROOT = Path(os.environ.get("PYJSB_TEST_ROOT", pkg.ROOT))
NASA_DIR = pkg.DATA_DIR / "nasa-tp1538"
ENGINE_DIR = pkg.DATA_DIR / "f16-engine"


@pytest.fixture(scope="session")
def root() -> Path:
    return TEST_ROOT


@pytest.fixture(scope="session")
def nasa_dir() -> Path:
    if not NASA_DIR.is_dir():
        pytest.skip(f"NASA TP-1538 data not found at {NASA_DIR} (set $PYJSB_HIGHALPHA_DATA)")
    return NASA_DIR
