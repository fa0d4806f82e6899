"""Fixtures of the SSP tests (builds: tests/conftest.py, once per session)."""

import pytest


@pytest.fixture(scope="session")
def uavtrack(fmus_built, binaries):
    """Every FMU and `uavtrack` (debug) built; returns the binary's path."""
    return binaries["uavtrack"]
