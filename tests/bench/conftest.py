"""Fixtures of the benchmark harness test (builds: tests/conftest.py, once per session)."""

import pytest


@pytest.fixture(scope="session")
def fmu_dir(fmus_built, binaries):
    """Every FMU and both binaries (debug) built; returns the FMU folder."""
    return fmus_built
