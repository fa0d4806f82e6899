"""Closed loop of the three FMUs wired in Python by fmpy: targets → tracker ← multirotor.

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/test_closed_loop.py -s

The loop is the master here, written with fmpy's low-level API only (FMU3Slave /
FMU2Slave through fmuwrap.Slave), not with the project's own master:

- 60 s, communication step H = 0.01 s for all three FMUs; the tracker is called every
  step and runs its controller itself at its sample times k · 0.2 s.
- targets FMU with its defaults: source synthetic, kind walk, count 5, roam_radius_m 20,
  seed 42 (measurements at 5 Hz, no noise, no dropouts).
- tracker with its defaults: gimbaled camera, 60° square field of view.
- multirotor from its default initial state (hover at (0, 0, 20 m)), with a constant
  wind WIND = (2, 1, 0) m/s on its wind inputs.

Order within a macro step [t, t + H] (fmu/tracker/src/lib.rs, crate doc): the targets'
outputs are those at t (from the previous doStep, or initialization at t = 0), the
vehicle state is the multirotor's outputs at t; they go to the tracker's inputs, the
tracker steps (running the controller when t is a sample time), its commands go to the
multirotor's inputs, then the multirotor and the targets step to t + H. This is the
order of `uavtrack_models::tracking::sim::run`.

The score is computed here from FMU outputs only, with an independent camera check:
a target at (x_t, y_t) is in view of the gimbaled nadir camera at (x, y, z) when
|x_t − x| / z ≤ tan 30° and |y_t − y| / z ≤ tan 30°.
"""

import math
import sys
import time
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmuwrap import Slave  # noqa: E402

H = 0.01  # communication step, s
DURATION = 60.0  # s
N_STEPS = round(DURATION / H)
SCORE_AFTER = 10.0  # s: samples with t > this are scored
WIND = (2.0, 1.0, 0.0)  # m/s, constant, on the multirotor's wind inputs
HALF_FOV = math.radians(30.0)
N_SLOTS = 16

# Value references (documented in fmu/{multirotor,targets,tracker}/src/lib.rs); the
# wrapper checks them against the modelDescription below.
MR_CMD = [20, 21, 22]  # roll_cmd_rad, pitch_cmd_rad, thrust_cmd
MR_WIND = [23, 24, 25]
MR_STATE = list(range(30, 39))  # x y z vx vy vz roll pitch thrust
TG_SLOT = lambda s: 100 + 11 * s  # noqa: E731  id valid kind x y vx vy measured xm ym tm
TG_ID = [TG_SLOT(s) for s in range(N_SLOTS)]
TG_BOOL = [TG_SLOT(s) + k for s in range(N_SLOTS) for k in (1, 7)]  # valid, measured
TG_F64 = [TG_SLOT(s) + k for s in range(N_SLOTS) for k in (3, 4, 8, 9, 10)]  # x y xm ym tm
TR_VEHICLE = list(range(200, 209))
TR_SLOT = lambda s: 300 + 5 * s  # noqa: E731  id measured x y t
TR_ID = [TR_SLOT(s) for s in range(N_SLOTS)]
TR_MEAS = [TR_SLOT(s) + 1 for s in range(N_SLOTS)]
TR_XYT = [TR_SLOT(s) + k for s in range(N_SLOTS) for k in (2, 3, 4)]
TR_OUT_F64 = list(range(600, 609))  # roll_cmd pitch_cmd thrust_cmd ref_x ref_y ref_z z_req wind_est_x wind_est_y
TR_OUT_I32 = list(range(620, 626))  # mpc_status fallback_count active_constraints band tracked_count rejection_events


def check_value_references(mr, tg, tr):
    """The value references above are the ones the modelDescriptions declare."""
    names = {
        mr: ["roll_cmd_rad", "pitch_cmd_rad", "thrust_cmd", "wind_x_m_s", "wind_y_m_s", "wind_z_m_s",
             "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust"],
        tr: ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust",
             "roll_cmd_rad", "pitch_cmd_rad", "thrust_cmd", "ref_x_m", "ref_y_m", "ref_z_m",
             "z_required_m", "wind_est_x_m_s", "wind_est_y_m_s", "mpc_status", "fallback_count",
             "active_constraints", "band", "tracked_count", "rejection_events"],
    }
    vrs = {mr: MR_CMD + MR_WIND + MR_STATE, tr: TR_VEHICLE + TR_OUT_F64 + TR_OUT_I32}
    for fmu, ns in names.items():
        assert [fmu.vr(n) for n in ns] == vrs[fmu]
    for s in range(N_SLOTS):
        for k, n in enumerate(["id", "valid", "kind", "x_m", "y_m", "vx_m_s", "vy_m_s", "measured",
                               "x_meas_m", "y_meas_m", "t_meas_s"]):
            assert tg.vr(f"target[{s}].{n}") == TG_SLOT(s) + k
        for k, n in enumerate(["id", "measured", "x_meas_m", "y_meas_m", "t_meas_s"]):
            assert tr.vr(f"target[{s}].{n}") == TR_SLOT(s) + k


def run_loop(version, wind=WIND):
    """Runs the closed loop; returns a dict of arrays (one row per 0.01 s sample, t = 0 … 60 s)."""
    mr = Slave("multirotor", version, "plant")
    tg = Slave("targets", version, "targets")
    tr = Slave("tracker", version, "tracker")
    check_value_references(mr, tg, tr)
    # The scenario is the FMUs' defaults; state them so a changed default shows up here.
    assert tg.get_str([tg.vr("source"), tg.vr("kind")]) == ["synthetic", "walk"]
    assert tg.get_i32([tg.vr("count"), tg.vr("seed")]) == [5, 42]
    assert tg.get_f64([tg.vr("roam_radius_m")]) == [20.0]
    assert tr.get_str([tr.vr("camera")]) == ["gimbaled"]
    assert tr.get_f64([tr.vr("fov_x_rad"), tr.vr("fov_y_rad")]) == [math.radians(60.0)] * 2
    assert tr.get_f64([tr.vr("control_period_s")]) == [0.2]
    mr.set_f64(MR_WIND, list(wind))
    for f in (mr, tg, tr):
        f.init()

    n = N_STEPS + 1
    rec = {
        "t": np.arange(n) * H,
        "vehicle": np.empty((n, 9)),
        "command": np.empty((n, 3)),
        "tracker_f64": np.empty((n, 9)),
        "tracker_i32": np.empty((n, 6), dtype=np.int64),
        "valid": np.empty((n, N_SLOTS), dtype=bool),
        "target_xy": np.empty((n, N_SLOTS, 2)),
    }
    t0 = time.perf_counter()
    for k in range(n):
        # Outputs at t = k·H.
        vehicle = mr.get_f64(MR_STATE)
        ids = tg.get_i32(TG_ID)
        vb = tg.get_bool(TG_BOOL)
        tf = tg.get_f64(TG_F64)
        valid, measured = vb[0::2], vb[1::2]
        xyt = [tf[5 * s + j] for s in range(N_SLOTS) for j in (2, 3, 4)]
        # Targets and vehicle → tracker; step the tracker (controller at sample times).
        tr.set_f64(TR_VEHICLE + TR_XYT, vehicle + xyt)
        tr.set_i32(TR_ID, ids)
        tr.set_bool(TR_MEAS, measured)
        if k < N_STEPS:
            tr.step(H)
        out = tr.get_f64(TR_OUT_F64)
        rec["vehicle"][k] = vehicle
        rec["command"][k] = out[:3]
        rec["tracker_f64"][k] = out
        rec["tracker_i32"][k] = tr.get_i32(TR_OUT_I32)
        rec["valid"][k] = valid
        rec["target_xy"][k] = np.reshape(tf, (N_SLOTS, 5))[:, :2]
        if k == N_STEPS:
            break
        # Commands → multirotor; plant and targets advance to t + H.
        mr.set_f64(MR_CMD, out[:3])
        mr.step(H)
        tg.step(H)
    rec["seconds"] = time.perf_counter() - t0
    assert mr.t == tg.t == tr.t == N_STEPS * H
    for f in (mr, tg, tr):
        f.free()
    return rec


def view_ratio(rec):
    """Per sample and slot: max(|x_t − x|, |y_t − y|) / (z · tan 30°) of the gimbaled nadir
    camera; ≤ 1 is in view. Invalid slots are 0, a vehicle at or below ground is inf."""
    x, y, z = (rec["vehicle"][:, i : i + 1] for i in range(3))
    tx, ty = rec["target_xy"][:, :, 0], rec["target_xy"][:, :, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.maximum(np.abs(tx - x), np.abs(ty - y)) / (z * math.tan(HALF_FOV))
    r = np.where(z > 0, r, np.inf)
    return np.where(rec["valid"], r, 0.0)


def all_in_view(rec):
    """Per sample: every valid target is inside the gimbaled nadir camera's square FOV."""
    return np.all(view_ratio(rec) <= 1.0, axis=1)


def summary(rec):
    scored = rec["t"] > SCORE_AFTER + 1e-9
    z = rec["vehicle"][scored, 2]
    return {
        "fraction_all_in_view": float(all_in_view(rec)[scored].mean()),
        "worst_view_ratio": float(view_ratio(rec)[scored].max()),  # ≤ 1: in view
        "scored_samples": int(scored.sum()),
        "valid_targets_min": int(rec["valid"][scored].sum(axis=1).min()),
        "mean_altitude_m": float(z.mean()),
        "altitude_range_m": (float(z.min()), float(z.max())),
        "final_tracked_count": int(rec["tracker_i32"][-1, 4]),
        "fallback_count": int(rec["tracker_i32"][-1, 1]),
        "rejection_events": int(rec["tracker_i32"][-1, 5]),
        "final_wind_estimate_m_s": tuple(float(w) for w in rec["tracker_f64"][-1, 7:9]),
        "loop_seconds": round(rec["seconds"], 2),
    }


@pytest.fixture(scope="module")
def runs(built_fmus):
    return {v: run_loop(v) for v in (3, 2)}


@pytest.mark.parametrize("version", [3, 2])
def test_all_targets_in_view(runs, version):
    rec = runs[version]
    s = summary(rec)
    print(f"\nFMI {version}.0 closed loop, wind {WIND} m/s:", s)
    assert s["valid_targets_min"] == 5  # five walkers, always present
    assert s["final_tracked_count"] == 5  # nothing rejected for good in this scenario
    assert s["fraction_all_in_view"] >= 0.95, s
    # The altitude stays within the tracker's reference limits (z_min 10 m, ceiling 120 m).
    lo, hi = s["altitude_range_m"]
    assert 10.0 - 1.0 <= lo and hi <= 120.0, s


@pytest.mark.parametrize("version", [3, 2])
def test_wind_estimate(runs, version):
    """The tracker's wind observer sees the constant wind set on the plant."""
    wx, wy = runs[version]["tracker_f64"][-1, 7:9]
    assert abs(wx - WIND[0]) < 0.5 and abs(wy - WIND[1]) < 0.5, (wx, wy)


def test_fmi3_and_fmi2_identical(runs):
    """Both versions run the same model code: bit-identical trajectories."""
    a, b = runs[3], runs[2]
    for key in ("vehicle", "command", "tracker_f64", "tracker_i32", "valid", "target_xy"):
        assert a[key].shape == b[key].shape
        assert a[key].tobytes() == b[key].tobytes(), key
    # Not trivially identical: the loop moved.
    assert np.ptp(a["vehicle"][:, 0]) > 1.0 and np.ptp(a["command"][:, 0]) > 0.01


if __name__ == "__main__":
    for v in (3, 2):
        print(f"FMI {v}.0:", summary(run_loop(v)))
