"""Shared fixtures: the JSBSim root under test, the raw reference data, a built wheel.

The raw data (``data/nasa-tp1538``, ``data/f16-engine``, see ``data/README.md``)
is part of the repository: a test that needs it *fails* when it is missing,
it never skips.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import pyjsb_highalpha as pkg

#: JSBSim root used by the model tests (override with $PYJSB_TEST_ROOT)
TEST_ROOT = Path(os.environ.get("PYJSB_TEST_ROOT", pkg.ROOT))
NASA_DIR = pkg.DATA_DIR / "nasa-tp1538"
ENGINE_DIR = pkg.DATA_DIR / "f16-engine"


def require_data(folder: Path) -> Path:
    """``folder`` if it exists; otherwise fail the calling test (never skip).

    Parameters
    ----------
    folder : pathlib.Path
        A raw-data folder.

    Returns
    -------
    pathlib.Path
    """
    if not folder.is_dir():
        pytest.fail(f"raw data folder {folder} is missing: it belongs to the repository (data/README.md); "
                    f"restore it or point $PYJSB_HIGHALPHA_DATA at a copy", pytrace=False)
    return folder


@pytest.fixture(scope="session")
def root() -> Path:
    return TEST_ROOT


@pytest.fixture(scope="session")
def nasa_dir() -> Path:
    return require_data(NASA_DIR)


@pytest.fixture(scope="session")
def engine_dir() -> Path:
    return require_data(ENGINE_DIR)


@pytest.fixture(scope="session")
def data_guard():
    """:func:`require_data` itself, for tests of the guard (``conftest`` is not importable as a module)."""
    return require_data


@pytest.fixture(scope="session")
def wheel(tmp_path_factory) -> Path:
    """A wheel of the checkout, built once per session (``pip wheel --no-deps --no-build-isolation``)."""
    out = tmp_path_factory.mktemp("wheel")
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                        "-w", str(out), str(pkg.ROOT)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    wheels = list(out.glob("*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]
