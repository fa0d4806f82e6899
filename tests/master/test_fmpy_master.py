"""`fmu-master` (Rust, the fmi crate) against fmpy_master.py (Python, fmpy's low-level API):
the same resolved scenario gives bit-identical trajectories — every output of every
instance at every communication point, compared as IEEE-754 bit patterns (tolerance 0:
both masters call the same FMU binaries with the same inputs in the same order, and the
FMUs are deterministic).

    .venv/bin/python -m pytest tests/master/test_fmpy_master.py
"""

import csv
import struct
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fmpy_master  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]

CASES = {
    # Short runs (the full ones take minutes in Python); long enough for the loops to move:
    # the tracker climbs and follows, the servo converges visibly.
    "tracking-gimbaled": ["duration_s=5"],
    "tracking-fixed": ["duration_s=3", "targets.count=3", "seed=7"],
    "tracking-rogue": ["duration_s=3", "tracker.mpc_weight_scale=2"],
    "servo-calibrated": ["duration_s=3"],
    "servo-uncalibrated": ["duration_s=3"],
}


def cell(x):
    """A CSV cell as comparable bits: booleans as text, numbers as their float64 bits."""
    if x in ("true", "false"):
        return x
    return struct.pack("<d", float(x))


def read(path):
    rows = list(csv.reader(open(path)))
    return rows[0], rows[1:]


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("name", list(CASES))
def test_same_trajectories_as_fmpy(fmu_master, tmp_path, name, version):
    sets = [a for s in CASES[name] for a in ("--set", s)]
    resolved = tmp_path / "resolved.toml"
    r = subprocess.run(
        [fmu_master, "show", name, *sets, "--fmi", str(version)],
        check=True, capture_output=True, text=True,
    )
    resolved.write_text(r.stdout)
    rust_csv, py_csv = tmp_path / "rust.csv", tmp_path / "fmpy.csv"
    subprocess.run(
        [fmu_master, "run", resolved, "--csv", rust_csv, "--fmu-dir", ROOT / "target" / "fmu"],
        check=True, capture_output=True,
    )
    fmpy_master.run(resolved, rust_csv.with_name("fmpy.csv"), ROOT / "target" / "fmu")
    ha, ra = read(rust_csv)
    hb, rb = read(py_csv)
    assert ha == hb
    assert len(ra) == len(rb) == round(float(CASES[name][0].split("=")[1]) / 0.01) + 1
    diffs = [(i, ha[j], ra[i][j], rb[i][j]) for i in range(len(ra)) for j in range(len(ha))
             if cell(ra[i][j]) != cell(rb[i][j])]
    assert not diffs, diffs[:10]
    # Not trivially equal: the closed loop moved something.
    col = ha.index("vehicle.z_m" if name.startswith("tracking") else "live.x_m")
    assert len({ra[i][col] for i in range(len(ra))}) > 10
