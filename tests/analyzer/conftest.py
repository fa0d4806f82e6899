"""Fixtures of the analyzer tests: `uavtrack` (built once per session by tests/conftest.py)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
FIXTURES = ROOT / "fixtures"  # foreign logs committed with their licenses (fixtures/README.md)


@pytest.fixture(scope="session")
def uavtrack(binaries):
    """`uavtrack` (debug, built once per session by tests/conftest.py) as a function running
    it: (args) -> CompletedProcess."""
    exe = binaries["uavtrack"]

    def run(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)

    return run


def write_with(script, out):
    """Runs a writer script of this directory with the test's Python."""
    subprocess.run([sys.executable, str(HERE / script), str(out)], cwd=HERE, check=True)
