"""Fixtures of the input-bound tests: `uavtrack` built once per session (tests/conftest.py),
the FMUs built, and the bad inputs of tests/bad_inputs.py created once per session."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

import bad_inputs  # noqa: E402


@pytest.fixture(scope="session")
def bad(tmp_path_factory):
    """The bad inputs by name (see tests/bad_inputs.py)."""
    return bad_inputs.make(tmp_path_factory.mktemp("bad-inputs"))


@pytest.fixture(scope="session")
def uavtrack(binaries, fmus_built):
    """The `uavtrack` executable (the FMUs built too, for `simulate`)."""
    return binaries["uavtrack"]
