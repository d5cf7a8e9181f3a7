"""Shared fixtures: where the repository, the build and the URDF are."""
import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def build_dir():
    path = Path(os.environ.get("VH_BUILD_DIR", REPO / "build"))
    if not path.is_dir():
        pytest.fail(f"build directory {path} does not exist: run scripts/test.sh (or set VH_BUILD_DIR)")
    return path


@pytest.fixture(scope="session")
def urdf_path():
    return REPO / "model" / "urdf" / "virtual_human.urdf"
