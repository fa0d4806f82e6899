"""Fixtures of the analyzer tests: the `uavtrack` binary is built once per session."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
DATA = ROOT.parent / "shared" / "data"


@pytest.fixture(scope="session")
def uavtrack():
    """Builds `uavtrack` (debug) and returns a function running it: (args) -> CompletedProcess."""
    out = subprocess.run(
        ["cargo", "build", "-p", "uavtrack-analyzer", "--bin", "uavtrack", "--message-format=json"],
        cwd=ROOT,
        check=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    ).stdout
    exe = None
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") and msg["target"]["name"] == "uavtrack":
            exe = msg["executable"]
    assert exe, "cargo did not report the uavtrack executable"

    def run(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)

    return run


def write_with(script, out):
    """Runs a writer script of this directory with the test's Python."""
    subprocess.run([sys.executable, str(HERE / script), str(out)], cwd=HERE, check=True)
