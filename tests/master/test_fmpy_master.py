"""`fmu-master` (Rust, its own importer) against fmpy_master.py (Python, fmpy's low-level API):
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


# `uavtrack simulate` (the master + the MCAP recorder) against the fmpy master: the log's
# trajectories are the fmpy trajectories, bit for bit (JSON carries float64 in shortest
# round-trip form, which Python parses back exactly). --full-rate logs every macro step.
LOG_CASES = {
    "tracking-gimbaled": ("/vehicle/state", "t_s", [("position_m.x", "vehicle.x_m"),
                                                    ("position_m.y", "vehicle.y_m"),
                                                    ("position_m.z", "vehicle.z_m"),
                                                    ("roll_rad", "vehicle.roll_rad"),
                                                    ("thrust_cmd", "tracker.thrust_cmd")]),
    "servo-uncalibrated": ("/servo/state", "t_s", [("e_v_norm", "servo.e_v_norm"),
                                                   ("e_wn_norm_rad", "servo.e_wn_norm_rad"),
                                                   ("v_c_m_s.x", "servo.v_c_x_m_s"),
                                                   ("w_c_rad_s.z", "servo.w_c_z_rad_s")]),
}


def _field(msg, path):
    for p in path.split("."):
        msg = msg[p]
    return msg


@pytest.mark.parametrize("name", list(LOG_CASES))
def test_uavtrack_simulate_log_carries_the_fmpy_trajectories(uavtrack, fmu_master, tmp_path, name):
    import json

    from mcap.reader import make_reader

    sets = ["--set", "duration_s=3"]
    resolved = tmp_path / "resolved.toml"
    r = subprocess.run([fmu_master, "show", name, *sets], check=True, capture_output=True,
                       text=True)
    resolved.write_text(r.stdout)
    log = tmp_path / "run.mcap"
    subprocess.run([uavtrack, "simulate", name, *sets, "--full-rate", "--out", log,
                    "--fmu-dir", ROOT / "target" / "fmu"], check=True, capture_output=True)
    py_csv = tmp_path / "fmpy.csv"
    fmpy_master.run(resolved, py_csv, ROOT / "target" / "fmu")
    header, rows = read(py_csv)
    by_time = {round(float(row[0]) * 1e9): row for row in rows}
    topic, _, fields = LOG_CASES[name]
    compared = 0
    with open(log, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(topics=[topic]):
            row = by_time[message.log_time]
            msg = json.loads(message.data)
            for log_field, column in fields:
                got = _field(msg, log_field)
                want = float(row[header.index(column)])
                assert struct.pack("<d", float(got)) == struct.pack("<d", want), (
                    name, message.log_time, log_field, got, want)
                compared += 1
    # Every macro step of 3 s at 0.01 s (301 samples) is in the log.
    assert compared == 301 * len(fields), compared
