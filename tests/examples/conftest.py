"""Fixtures of the example tests: the FMUs are built once per session (as in tests/fmu)."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def built_fmus():
    """Builds every FMU (`cargo xtask fmu`) once; returns the folder of the FMI 3.0 FMUs."""
    subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return ROOT / "target" / "fmu" / "fmi3"
