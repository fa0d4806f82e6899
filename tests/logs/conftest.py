"""Fixtures of the log tests (builds: tests/conftest.py, once per session)."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def uavtrack(fmus_built, binaries):
    """The FMUs and `uavtrack` built; returns a function running `uavtrack simulate`:
    (scenario, out, *args) -> out."""
    exe = binaries["uavtrack"]

    def simulate(scenario, out, *args):
        subprocess.run(
            [str(exe), "simulate", scenario, "--out", str(out), *args],
            cwd=ROOT,
            check=True,
            stdout=subprocess.DEVNULL,
        )
        return out

    return simulate
