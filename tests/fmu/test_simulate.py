"""`fmpy simulate` of each FMU alone, inputs from a CSV and start values changed, against
the `uavtrack_models` crate called directly (`fmu-reference`, fmu/reference).

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/test_simulate.py -s     # -s prints the differences

For every case the same input CSV and the same start values go to
`fmpy.simulate_fmu(...)` and to `cargo run -q -p uavtrack-fmu-reference -- <model>
--input <csv> --set name=value ... --step S --stop T`; then every output of the FMU is
compared at every communication point.

Inputs: fmpy sets the inputs at the start of each communication step (linear
interpolation of continuous inputs, the value after the event where the time column
repeats, the last value for Integer/Boolean inputs) and the FMU holds them over the step;
the reference applies the same rule (fmu/reference/src/io.rs). The multirotor's commands
are piecewise constant, written as two rows with the same time at each change, every
change on a communication point, so Model Exchange (where fmpy's solver sees the inputs
between communication points too) gets exactly the same signals.

Tolerances: Co-Simulation, 1e-9 on every Float64 output (both sides run the same code on
the same numbers: the differences printed are 0 unless an FMU's glue is wrong); Integer
and Boolean outputs must be equal. Model Exchange (multirotor): fmpy's CVode at relative
tolerance 1e-10 against RK4 with 0.5 ms steps; 1e-6 absolute on the states (measured
2.1e-8 on x_m, CVode's global error over 10 s of flight).

Each case also runs the reference once with one start value left at its default and
checks that the comparison sees that difference (the test can fail).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CS_TOL = 1e-9
ME_TOL = 1e-6


def write_csv(path, names, rows):
    with open(path, "w") as f:
        f.write(",".join(["time"] + names) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")


def piecewise_constant(names, start, changes, stop):
    """Rows of a piecewise-constant signal: `changes` = [(t, {name: value})]; each change is
    written as two rows at the same time (before, after)."""
    cur = dict(start)
    rows = [[0.0] + [cur[n] for n in names]]
    for t, new in changes:
        rows.append([t] + [cur[n] for n in names])
        cur.update(new)
        rows.append([t] + [cur[n] for n in names])
    rows.append([stop] + [cur[n] for n in names])
    return rows


def reference(model, csv, start_values, step, stop, out):
    cmd = ["cargo", "run", "-q", "--locked", "-p", "uavtrack-fmu-reference", "--", model]
    if csv is not None:
        cmd += ["--input", str(csv)]
    for k, v in start_values.items():
        v = str(v).lower() if isinstance(v, bool) else v
        cmd += ["--set", f"{k}={v}"]
    cmd += ["--step", repr(step), "--stop", repr(stop), "--output", str(out)]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stderr}"
    with open(out) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)
    return names, data


def simulate(fmu, fmi_type, csv, start_values, step, stop, outputs, **kw):
    from fmpy import read_model_description, simulate_fmu
    from fmpy.util import read_csv

    md = read_model_description(str(fmu))
    declared = {v.name for v in md.modelVariables if v.causality == "output"}
    assert declared == set(outputs), (
        f"outputs of {fmu.name} and of the reference differ: "
        f"{sorted(declared ^ set(outputs))}"
    )
    return simulate_fmu(
        str(fmu),
        fmi_type=fmi_type,
        start_time=0.0,
        stop_time=stop,
        step_size=step,
        output_interval=step,
        input=read_csv(csv) if csv is not None else None,
        start_values=start_values,
        output=outputs,
        validate=True,
        **kw,
    )


def max_float_difference(result, names, ref):
    """Largest |difference| over the Float64 outputs (no assertion): the negative control."""
    worst = 0.0
    for j, name in enumerate(names[1:], start=1):
        got = np.asarray(result[name], dtype=float)
        d = np.abs(got - ref[:, j])
        worst = max(worst, float(np.nanmax(d)) if d.size else 0.0)
    return worst


def assert_sensitive(model, result, csv, start, dropped, step, stop, tmp_path, min_diff):
    """The reference without `dropped` in the start values must differ visibly from the FMU."""
    other = {k: v for k, v in start.items() if k != dropped}
    names, ref = reference(model, csv, other, step, stop, tmp_path / "control.csv")
    d = max_float_difference(result, names, ref)
    print(f"{model}: negative control without {dropped}: max |difference| = {d:.3e}")
    assert d > min_diff, f"the comparison does not see {dropped}: {d:.3e}"


def compare(result, names, ref, float_tol, label, states=None):
    """Max |difference| per output; asserts the Float64 ones within float_tol and the
    Integer/Boolean ones equal. Returns the largest Float64 difference."""
    assert len(result) == len(ref), f"{label}: {len(result)} rows from fmpy, {len(ref)} from the reference"
    np.testing.assert_allclose(result["time"], ref[:, 0], rtol=0, atol=1e-12)
    worst, worst_name, checked = 0.0, None, 0
    for j, name in enumerate(names[1:], start=1):
        if states is not None and name not in states:
            continue
        got = np.asarray(result[name])
        want = ref[:, j]
        if got.dtype.kind in "biu":
            bad = np.flatnonzero(got.astype(np.int64) != want.astype(np.int64))
            assert bad.size == 0, (
                f"{label}: {name} differs at t = {result['time'][bad[0]]}: "
                f"fmpy {got[bad[0]]}, reference {want[bad[0]]}"
            )
        else:
            both_nan = np.isnan(got) & np.isnan(want)
            d = np.where(both_nan, 0.0, np.abs(got - want))
            assert not np.isnan(d).any(), f"{label}: {name} NaN on one side only"
            if d.max() > worst:
                worst, worst_name = float(d.max()), name
        checked += 1
    assert checked > 0
    print(f"\n{label}: {checked} outputs x {len(ref)} points, max |difference| = {worst:.3e} ({worst_name})")
    assert worst <= float_tol, f"{label}: {worst_name} differs by {worst:.3e} > {float_tol:g}"
    return worst


@pytest.fixture(scope="session")
def fmus(built_fmus):
    subprocess.run(
        ["cargo", "build", "-q", "--locked", "-p", "uavtrack-fmu-reference"], cwd=ROOT, check=True
    )
    return built_fmus


# ------------------------------------------------------------------ multirotor

MR_INPUTS = ["roll_cmd_rad", "pitch_cmd_rad", "thrust_cmd", "wind_x_m_s", "wind_y_m_s", "wind_z_m_s"]
MR_STATES = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust",
             "yaw_rad", "p_rad_s", "q_rad_s", "r_rad_s", "torque_x_n_m", "torque_y_n_m", "torque_z_n_m"]
# Per plant: the start values (a parameter the comparison must see is `sensitive`), the
# parameter that refines the internal step for the Model Exchange reference.
MR_CASES = {
    "lag": ({"plant": "lag", "z_m": 35.0, "vx_m_s": 1.5, "tau_roll_s": 0.2, "c_dx_s_m": 0.05,
             "thrust_min": 0.4}, "tau_roll_s", "max_step_s"),
    "rigid-body": ({"plant": "rigid-body", "z_m": 35.0, "vx_m_s": 1.5, "yaw_rad": 0.1,
                    "k_rate_1_s": 25.0, "c_dx_s_m": 0.05, "thrust_min": 0.4}, "k_rate_1_s", "rb_max_step_s"),
}
MR_STOP = 10.0
MR_STEP = 0.02


@pytest.fixture(scope="module")
def multirotor_csv(tmp_path_factory):
    path = tmp_path_factory.mktemp("mr") / "multirotor_in.csv"
    start = {"roll_cmd_rad": 0.0, "pitch_cmd_rad": 0.0, "thrust_cmd": 1.0,
             "wind_x_m_s": 0.0, "wind_y_m_s": 0.0, "wind_z_m_s": 0.0}
    changes = [
        (1.0, {"roll_cmd_rad": 0.1}),
        (2.5, {"pitch_cmd_rad": -0.15, "thrust_cmd": 1.1}),
        (4.0, {"wind_x_m_s": 3.0, "wind_y_m_s": -1.0}),
        (6.0, {"roll_cmd_rad": -0.2, "pitch_cmd_rad": 0.7, "thrust_cmd": 0.2}),  # both saturate
        (8.0, {"roll_cmd_rad": 0.0, "pitch_cmd_rad": 0.0, "thrust_cmd": 1.0, "wind_z_m_s": 0.5}),
    ]
    write_csv(path, MR_INPUTS, piecewise_constant(MR_INPUTS, start, changes, MR_STOP))
    return path


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("plant", list(MR_CASES))
def test_multirotor_cs(fmus, multirotor_csv, tmp_path, version, plant):
    start, sensitive, _ = MR_CASES[plant]
    names, ref = reference("multirotor", multirotor_csv, start, MR_STEP, MR_STOP, tmp_path / "ref.csv")
    r = simulate(fmus("multirotor", version), "CoSimulation", multirotor_csv, start, MR_STEP, MR_STOP, names[1:])
    compare(r, names, ref, CS_TOL, f"multirotor[{plant}] FMI {version}.0 CS")
    assert_sensitive("multirotor", r, multirotor_csv, start, sensitive, MR_STEP, MR_STOP, tmp_path, 1e-3)
    # The case is not trivial: the vehicle left its start altitude and drifted.
    assert abs(ref[-1, names.index("z_m")] - 35.0) > 1.0
    assert abs(ref[-1, names.index("y_m")]) > 1.0


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("plant", list(MR_CASES))
def test_multirotor_me(fmus, multirotor_csv, tmp_path, version, plant):
    start, _, fine_step = MR_CASES[plant]
    # The rigid body's limits (rate, torque) are kinks: RK4 is first order across them, so
    # its reference takes a finer step than the lag plant's.
    fine = dict(start, **{fine_step: 0.0005 if plant == "lag" else 0.00005})
    names, ref = reference("multirotor", multirotor_csv, fine, MR_STEP, MR_STOP, tmp_path / "ref.csv")
    r = simulate(
        fmus("multirotor", version), "ModelExchange", multirotor_csv, start, MR_STEP, MR_STOP, names[1:],
        solver="CVode", relative_tolerance=1e-10, record_events=False,
    )
    compare(r, names, ref, ME_TOL, f"multirotor[{plant}] FMI {version}.0 ME (CVode rtol 1e-10)", states=MR_STATES)


# ------------------------------------------------------------------ targets

# (start values, communication step): the last case's step is off the 5 Hz sample grid.
TARGET_CASES = {
    "bike": ({"seed": 7, "count": 3, "kind": "bike", "noise_sigma_m": 0.5, "dropout_prob": 0.2,
              "measurement_seed": 11, "spread_m": 30.0, "center_x_m": 5.0}, 0.1),
    "group_rogue": ({"source": "group", "seed": 5, "count": 4, "kind": "walk", "rate_hz": 2.5,
                     "rogue_index": 1, "rogue_start_s": 4.0, "roam_radius_m": 0.0}, 0.1),
    "mixed_offgrid": ({"seed": 9, "count": 6, "kind": "mixed", "noise_sigma_m": 0.3}, 0.25),
}


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("case", list(TARGET_CASES))
def test_targets_cs(fmus, tmp_path, version, case):
    (start, step), stop = TARGET_CASES[case], 20.0
    names, ref = reference("targets", None, start, step, stop, tmp_path / "ref.csv")
    r = simulate(fmus("targets", version), "CoSimulation", None, start, step, stop, names[1:])
    compare(r, names, ref, CS_TOL, f"targets[{case}] FMI {version}.0 CS")
    assert_sensitive("targets", r, None, start, "seed", step, stop, tmp_path, 1e-3)
    assert ref[:, names.index("valid_count")].max() == start["count"]
    assert ref[:, names.index("target[0].measured")].any()


# ------------------------------------------------------------------ tracker

TR_START = {"buffer_m": 6.0, "n_particles": 150, "seed": 3, "wind_observer_gain": 0.2, "horizon_steps": 15}


def tracker_rows(step, stop):
    """Vehicle states and three targets' measurements on the grid, one row per point:
    target 3 walks throughout, target 8 is not measured from 6 s to 8 s (it times out),
    target 11 appears at 3 s in slot 2."""
    veh = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust"]
    slot = ["id", "measured", "x_meas_m", "y_meas_m", "t_meas_s"]
    names = veh + [f"target[{s}].{f}" for s in range(3) for f in slot]
    rows = []
    for k in range(int(round(stop / step)) + 1):
        t = k * step
        row = [t, 0.5 * t, 0.2 * t, 25.0 + 0.1 * t, 0.5, 0.2, 0.1, 0.01 * np.sin(t), -0.02, 1.0 + 0.01 * np.cos(t)]
        row += [3, 1, 5.0 + t, -2.0 + 0.3 * t, t]
        seen8 = not (6.0 <= t < 8.0)
        row += [8, int(seen8), -6.0 + 0.2 * t if seen8 else 0.0, 4.0 - 0.5 * t if seen8 else 0.0, t if seen8 else 0.0]
        there = t >= 3.0 - 1e-9
        row += [11 if there else -1, int(there), 10.0 - t if there else 0.0, 8.0 if there else 0.0, t if there else 0.0]
        rows.append(row)
    return names, rows


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("step", [0.2, 0.1])
def test_tracker_cs(fmus, tmp_path, version, step):
    stop = 12.0
    names_in, rows = tracker_rows(0.2, stop)  # measurements at 5 Hz
    csv = tmp_path / "tracker_in.csv"
    write_csv(csv, names_in, rows)
    names, ref = reference("tracker", csv, TR_START, step, stop, tmp_path / "ref.csv")
    r = simulate(fmus("tracker", version), "CoSimulation", csv, TR_START, step, stop, names[1:])
    compare(r, names, ref, CS_TOL, f"tracker FMI {version}.0 CS, step {step}")
    assert_sensitive("tracker", r, csv, TR_START, "buffer_m", step, stop, tmp_path, 1e-3)
    tracked = ref[:, names.index("tracked_count")]
    assert tracked.max() >= 3 and np.isfinite(ref[:, 1:]).all()


@pytest.mark.parametrize("version", [3, 2])
def test_tracker_cs_kalman_filter_and_majority_trigger(fmus, tmp_path, version):
    """The accumulator's Kalman filter (meas_noise_m > 0) and the rejection parameters
    reach the model: the FMU matches the reference with them, and differs visibly from
    the reference without meas_noise_m (the finite differences)."""
    stop, step = 12.0, 0.2
    start = {**TR_START, "meas_noise_m": 0.3, "jerk_psd_m2_s5": 0.05, "climb_rate_max_m_s": 3.0,
             "majority_trigger": True}
    names_in, rows = tracker_rows(0.2, stop)
    csv = tmp_path / "tracker_in.csv"
    write_csv(csv, names_in, rows)
    names, ref = reference("tracker", csv, start, step, stop, tmp_path / "ref.csv")
    r = simulate(fmus("tracker", version), "CoSimulation", csv, start, step, stop, names[1:])
    compare(r, names, ref, CS_TOL, f"tracker FMI {version}.0 CS, Kalman filter")
    assert_sensitive("tracker", r, csv, start, "meas_noise_m", step, stop, tmp_path, 1e-3)


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-s"]))
