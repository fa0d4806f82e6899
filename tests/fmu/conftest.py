"""Shared fixtures of the FMU tests: the FMUs are built once per session."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def fmu_path(name, version):
    """target/fmu/fmi3/<name>.fmu (version 3) or target/fmu/fmi2/<name>.fmu (version 2)."""
    return ROOT / "target" / "fmu" / f"fmi{version}" / f"{name}.fmu"


@pytest.fixture(scope="session")
def built_fmus():
    """Builds every FMU (`cargo xtask fmu`) once; returns the function fmu_path."""
    subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return fmu_path
