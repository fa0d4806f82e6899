"""Fixtures of the FMU tests (the build itself is tests/conftest.py's `fmus_built`)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def fmu_path(name, version):
    """target/fmu/fmi3/<name>.fmu (version 3) or target/fmu/fmi2/<name>.fmu (version 2)."""
    return ROOT / "target" / "fmu" / f"fmi{version}" / f"{name}.fmu"


@pytest.fixture(scope="session")
def built_fmus(fmus_built):
    """Every FMU built (`cargo xtask fmu --test-hooks`, once per session); returns the function fmu_path."""
    return fmu_path
