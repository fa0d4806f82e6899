"""Fixtures of the FMU tests (the build itself is tests/conftest.py's `fmus_built`)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmuwrap import fmu_path  # noqa: E402  (target/fmu, or UAVTRACK_FMU_DIR)


@pytest.fixture(scope="session")
def built_fmus(fmus_built):
    """Every FMU built (`cargo xtask fmu --test-hooks`, once per session); returns the function fmu_path."""
    return fmu_path
