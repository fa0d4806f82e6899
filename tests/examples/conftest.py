"""Fixtures of the example tests (the build itself is tests/conftest.py's `fmus_built`)."""

import pytest


@pytest.fixture(scope="session")
def built_fmus(fmus_built):
    """Every FMU built (`cargo xtask fmu`, once per session); returns the FMI 3.0 folder."""
    return fmus_built / "fmi3"
