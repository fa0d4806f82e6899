"""Session fixtures shared by every test folder: what the tests need is built once per run.

- `fmus_built`: `cargo xtask fmu` (debug) once; returns `target/fmu` (with `fmi3/` and
  `fmi2/`, one `<id>.fmu` each).
- `binaries`: `cargo build --locked --bin uavtrack --bin fmu-master` (debug) once; returns
  {"uavtrack": path, "fmu-master": path} as reported by cargo (so CARGO_TARGET_DIR is
  honoured).

The folders' own conftest.py files turn these into the fixtures their tests use
(`built_fmus`, `fmu_master`, `uavtrack`), so a full `pytest tests` run compiles each thing
once instead of once per folder.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def target_dir():
    """The cargo target directory (CARGO_TARGET_DIR, else ROOT/target)."""
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


@pytest.fixture(scope="session")
def fmus_built():
    """Builds every FMU (`cargo xtask fmu`) once; returns the folder `target/fmu`."""
    subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return target_dir() / "fmu"


@pytest.fixture(scope="session")
def binaries():
    """Builds `uavtrack` and `fmu-master` (debug) once; returns their paths by name."""
    names = ("uavtrack", "fmu-master")
    cmd = ["cargo", "build", "--quiet", "--locked", "--message-format=json"]
    for n in names:
        cmd += ["--bin", n]
    out = subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    exes = {}
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            if msg["target"]["name"] in names:
                exes[msg["target"]["name"]] = Path(msg["executable"])
    missing = [n for n in names if n not in exes]
    assert not missing, f"cargo did not report the executables {missing}"
    return exes
