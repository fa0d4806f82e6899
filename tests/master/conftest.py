"""Fixtures of the master tests: the FMUs and the fmu-master binary, built once per session."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_master():
    """Builds every FMU (`cargo xtask fmu`) and `fmu-master` (debug); returns the binary's path."""
    subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(
        ["cargo", "build", "-q", "--locked", "-p", "uavtrack-master", "--bin", "fmu-master"],
        cwd=ROOT,
        check=True,
    )
    return ROOT / "target" / "debug" / "fmu-master"
