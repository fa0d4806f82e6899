"""Closed loop of the visual servo FMUs wired in Python by fmpy (teach by showing):

    camera (mode teach, intrinsics A_d) ──p_d, dp_d/dt, p*──▶ servo desired/reference inputs
    servo ──v_c, ω_c──▶ camera (mode servo, intrinsics A) ──p, flags──▶ servo live inputs

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/test_servo_loop.py -s

Written with fmpy's low-level API only (fmuwrap.Slave). Communication step H = 0.01 s
for all three instances. Order within a macro step [t, t + H] (fmu/servo/src/lib.rs crate
doc): both cameras' outputs at t go to the servo's inputs, the servo steps (its command
for [t, t + H)), the command goes to the live camera, then both cameras step to t + H.
This is the order of `uavtrack_models::servo::sim::run`; the Rust test
`fmu/servo/src/tests.rs` shows the same wiring bit-identical to `sim::run` for
regulation (exact and uncalibrated) and within 3.1e-5 (per-tick norms) while tracking.

Everything asserted here is computed from FMU outputs: the decay rates from the
servo's ‖ê_v‖ and ‖ẽ_ωn‖, the Euclidean pose error from the two cameras' true poses
(position + quaternion outputs; the teach camera outputs the scripted pose at t).

Against `sim::run` itself (`fmu-reference servo-loop`, test_matches_sim_run): the
regulation cases (exact and uncalibrated) are bit-identical in ‖ê_v‖, ‖ẽ_ωn‖; while
tracking, the two desired-rate rules differ (pixel rates + directional difference in the
servo FMU, frame differences of ê_ωd, m̂_ed in sim::run): measured ≤ 4.4e-7 in the errors,
≤ 3.4e-5 in the command norms, ≤ 7.7e-7 in the pose errors; asserted < 1e-4.

Rates: least squares on ln‖e‖ over the samples with 1e-8 < ‖e‖ < 2‖e(0)‖ (the
numerical floor of the homography pipeline is ~1e-12; the window stops well above it).
"""

import csv
import io
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmuwrap import ROOT, Slave  # noqa: E402

H = 0.01
N = 4  # feature points (the default scene)
FLOOR = 1e-8

# Value references (fmu/camera/src/lib.rs and fmu/servo/src/lib.rs, module `vr`);
# checked against the modelDescriptions in check_value_references.
CAM_TWIST = list(range(100, 106))
CAM_FEAT = [200 + 4 * i + k for i in range(N) for k in range(4)]  # u v du dv
CAM_FRONT = [240 + i for i in range(N)]
CAM_IMAGE = [250 + i for i in range(N)]
CAM_REF = [260 + 2 * i + k for i in range(N) for k in range(2)]
CAM_POSE = list(range(280, 287))  # x y z qw qx qy qz
SV_LIVE = [100 + 4 * i + k for i in range(N) for k in range(2)]
SV_FLAGS = [100 + 4 * i + k for i in range(N) for k in (2, 3)]  # in_front, in_image
SV_DES = [140 + 4 * i + k for i in range(N) for k in range(4)]
SV_REF = [180 + 2 * i + k for i in range(N) for k in range(2)]
SV_OUT = list(range(300, 323))  # v_c(3) w_c(3) e_v(3) e_wn(3) |e_v| |e_wn| z1 de_wd(3) dm_ed(3) cond cond
SV_I32 = list(range(330, 337))  # status status_index homography_status live_sol live_valid des_sol des_valid

TRACKING_SCRIPT = dict(
    teach_duration_s=6.0,
    teach_frame_dt_s=0.01,
    teach_start_rot_x_rad=0.1,
    teach_start_rot_y_rad=-0.05,
    teach_start_rot_z_rad=0.3,
    teach_start_offset_x_m=0.1,
    teach_start_offset_y_m=-0.05,
    teach_start_offset_z_m=-0.3,
    teach_wiggle_rot_x_rad=0.0,
    teach_wiggle_rot_y_rad=0.1,
    teach_wiggle_rot_z_rad=-0.1,
    teach_wiggle_offset_x_m=-0.1,
    teach_wiggle_offset_y_m=0.1,
    teach_wiggle_offset_z_m=0.0,
)


def intrinsics(prefix, fx, fy, cx, cy):
    return {f"{prefix}fx_px": fx, f"{prefix}fy_px": fy, f"{prefix}cx_px": cx, f"{prefix}cy_px": cy}


# The uncalibrated case of models/tests/servo_closed_loop.rs: A ≠ A_d, and the guesses
# with ±20 % focal length and 10 px principal point error.
A = (820.0, 790.0, 325.0, 238.0)
A_D = (700.0, 720.0, 310.0, 250.0)
A_HAT = (820.0 * 1.2, 790.0 * 1.2, 325.0 + 10.0, 238.0 - 10.0)
A_D_HAT = (700.0 * 0.8, 720.0 * 0.8, 310.0 - 10.0, 250.0 + 10.0)


def check_value_references(cam, servo):
    names = [f"v_c_{a}_m_s" for a in "xyz"] + [f"w_c_{a}_rad_s" for a in "xyz"]
    names += [f"feature[{i}].{n}" for i in range(N) for n in ("u_px", "v_px", "du_px_s", "dv_px_s")]
    names += [f"feature[{i}].in_front" for i in range(N)] + [f"feature[{i}].in_image" for i in range(N)]
    names += [f"reference[{i}].{n}" for i in range(N) for n in ("u_px", "v_px")]
    names += ["x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"]
    assert [cam.vr(n) for n in names] == CAM_TWIST + CAM_FEAT + CAM_FRONT + CAM_IMAGE + CAM_REF + CAM_POSE
    names = [f"feature[{i}].{n}" for i in range(N) for n in ("u_px", "v_px")]
    names += [f"feature[{i}].{n}" for i in range(N) for n in ("in_front", "in_image")]
    names += [f"desired[{i}].{n}" for i in range(N) for n in ("u_px", "v_px", "du_px_s", "dv_px_s")]
    names += [f"reference[{i}].{n}" for i in range(N) for n in ("u_px", "v_px")]
    names += ["v_c_x_m_s", "e_v_x", "e_v_norm", "e_wn_norm_rad", "live_h_condition", "desired_h_condition"]
    names += ["status", "status_index", "homography_status", "live_solutions", "desired_valid_solutions"]
    want = SV_LIVE + SV_FLAGS + SV_DES + SV_REF
    want += [SV_OUT[0], SV_OUT[6], SV_OUT[12], SV_OUT[13], SV_OUT[21], SV_OUT[22]]
    want += [SV_I32[0], SV_I32[1], SV_I32[2], SV_I32[3], SV_I32[6]]
    assert [servo.vr(n) for n in names] == want


def quat_angle(q1, q2):
    """Rotation angle between two unit quaternions (w, x, y, z), robust near 0."""
    w1, v1 = q1[0], np.asarray(q1[1:])
    w2, v2 = q2[0], np.asarray(q2[1:])
    # q1⁻¹ q2
    w = w1 * w2 + v1 @ v2
    v = w1 * v2 - w2 * v1 - np.cross(v1, v2)
    return 2.0 * math.atan2(np.linalg.norm(v), abs(w))


def run_loop(version, duration, live=None, teach=None, servo=None):
    """The closed loop; returns per-sample arrays (t = 0, H, …, duration)."""
    tc = Slave("camera", version, "teach")
    lc = Slave("camera", version, "live")
    sv = Slave("servo", version, "servo")
    check_value_references(lc, sv)
    tc.init(mode="teach", **(teach or {}))
    lc.init(mode="servo", **(live or {}))
    sv.init(**(servo or {}))
    n = round(duration / H)
    rec = {
        "t": np.arange(n + 1) * H,
        "servo": np.empty((n + 1, len(SV_OUT))),
        "status": np.empty((n + 1, len(SV_I32)), dtype=np.int64),
        "live_pose": np.empty((n + 1, 7)),
        "teach_pose": np.empty((n + 1, 7)),
    }
    for k in range(n + 1):
        td = tc.get_f64(CAM_FEAT + CAM_REF + CAM_POSE)
        ld = lc.get_f64(CAM_FEAT + CAM_POSE)
        flags = lc.get_bool(CAM_FRONT + CAM_IMAGE)
        live_px = [ld[4 * i + j] for i in range(N) for j in range(2)]
        sv.set_f64(SV_LIVE + SV_DES + SV_REF, live_px + td[: 4 * N] + td[4 * N : 6 * N])
        sv.set_bool(SV_FLAGS, [flags[i + j * N] for i in range(N) for j in range(2)])
        sv.step(H)
        out = sv.get_f64(SV_OUT)
        rec["servo"][k] = out
        rec["status"][k] = sv.get_i32(SV_I32)
        rec["live_pose"][k] = ld[4 * N :]
        rec["teach_pose"][k] = td[6 * N :]
        if k == n:
            break
        lc.set_f64(CAM_TWIST, out[:6])
        lc.step(H)
        tc.step(H)
    for f in (tc, lc, sv):
        f.free()
    rp = rec["live_pose"]
    tp = rec["teach_pose"]
    rec["pos_err"] = np.linalg.norm(rp[:, :3] - tp[:, :3], axis=1)
    rec["rot_err"] = np.array([quat_angle(a[3:], b[3:]) for a, b in zip(rp, tp)])
    return rec


def fit_rate(t, e):
    """Least-squares k of ln e = a − k t over FLOOR < e < 2 e(0)."""
    m = (e > FLOOR) & (e < 2.0 * e[0])
    assert m.sum() >= 10, "too few samples in the fit window"
    slope, _ = np.polyfit(t[m], np.log(e[m]), 1)
    return -slope


def rates(rec):
    return fit_rate(rec["t"], rec["servo"][:, 12]), fit_rate(rec["t"], rec["servo"][:, 13])


def report(name, version, rec):
    kv, kw = rates(rec)
    s = rec["servo"]
    print(
        f"\nFMI {version}.0 {name}: fitted k_v {kv:.4f}, k_w {kw:.4f} /s; "
        f"|e_v| {s[0, 12]:.3e} -> {s[-1, 12]:.3e}, |e_wn| {s[0, 13]:.3e} -> {s[-1, 13]:.3e}; "
        f"final pose error {rec['rot_err'][-1]:.3e} rad, {rec['pos_err'][-1]:.3e} m"
    )
    return kv, kw


GAINS = {"k_v": 0.8, "k_w": 1.2}
CASES = {
    # Regulation to F*, exact calibration (A = A_d = Â = Â_d = the defaults), gains ≠ 1
    # so that a swapped k_v / k_ω shows.
    "exact": dict(duration=15.0, servo=GAINS),
    # Tracking a moving taught trajectory, starting on it (errors stay small) and off it
    # (converges during the motion and after the last frame at 6 s).
    "tracking_on": dict(
        duration=10.0,
        teach=TRACKING_SCRIPT,
        live=dict(TRACKING_SCRIPT, **{f"initial_{q}_{a}_{u}": 0.0 for q, u in (("rot", "rad"), ("offset", "m")) for a in "xyz"}),
    ),
    "tracking_off": dict(
        duration=15.0,
        teach=TRACKING_SCRIPT,
        live=dict(
            TRACKING_SCRIPT,
            initial_rot_x_rad=0.05, initial_rot_y_rad=-0.05, initial_rot_z_rad=0.1,
            initial_offset_x_m=0.05, initial_offset_y_m=0.03, initial_offset_z_m=-0.1,
        ),
    ),
    # Uncalibrated: A ≠ A_d, Â, Â_d with 20 % focal and 10 px principal-point errors.
    "uncalibrated": dict(
        duration=15.0,
        live=intrinsics("", *A),
        teach=intrinsics("", *A_D),
        servo={**intrinsics("a_hat_", *A_HAT), **intrinsics("a_d_hat_", *A_D_HAT)},
    ),
    # 0.5 px Gaussian pixel noise on the live camera, exact calibration: the errors
    # settle at a noise floor (not compared with sim::run, whose generator is shared
    # between teaching and the live camera).
    "noise": dict(duration=15.0, live=dict(noise_std_px=0.5)),
}


@pytest.fixture(scope="module")
def runs(built_fmus):
    return {(c, v): run_loop(v, **CASES[c]) for c in CASES for v in (3, 2)}


@pytest.mark.parametrize("version", [3, 2])
def test_exact_calibration_regulation(runs, version):
    rec = runs["exact", version]
    assert (rec["status"][:, 0] == 0).all()
    kv, kw = report("regulation, exact calibration, k_v 0.8, k_w 1.2", version, rec)
    assert abs(kv / GAINS["k_v"] - 1) < 0.05 and abs(kw / GAINS["k_w"] - 1) < 0.05, (kv, kw)
    assert rec["rot_err"][-1] < 1e-3 and rec["pos_err"][-1] < 1e-3
    # It started far from F*: the test is not trivially satisfied.
    assert rec["rot_err"][0] > 0.2 and rec["pos_err"][0] > 0.1


@pytest.mark.parametrize("version", [3, 2])
def test_tracking_moving_trajectory(runs, version):
    on = runs["tracking_on", version]
    assert (on["status"][:, 0] == 0).all()
    s = on["servo"]
    mv, mw = s[:, 12].max(), s[:, 13].max()
    mr, mp = on["rot_err"].max(), on["pos_err"].max()
    moved = quat_angle(on["teach_pose"][0, 3:], on["teach_pose"][-1, 3:])
    print(
        f"\nFMI {version}.0 tracking from on the trajectory: max |e_v| {mv:.2e}, |e_wn| {mw:.2e}, "
        f"pose {mr:.2e} rad, {mp:.2e} m; the taught camera turned {moved:.3f} rad"
    )
    assert moved > 0.2  # the desired pose really moves
    assert mv < 1e-3 and mw < 1e-3 and mr < 1e-3 and mp < 1e-3
    # The servo used non-zero desired rates during the motion, zero after it.
    t = on["t"]
    assert np.abs(on["servo"][t < 5.9, 15:21]).max() > 1e-3
    assert np.abs(on["servo"][t > 6.05, 15:21]).max() == 0.0

    off = runs["tracking_off", version]
    assert (off["status"][:, 0] == 0).all()
    kv, kw = report("tracking from off the trajectory", version, off)
    assert abs(kv - 1) < 0.05 and abs(kw - 1) < 0.05, (kv, kw)
    assert off["rot_err"][-1] < 1e-3 and off["pos_err"][-1] < 1e-3
    # Converged during the motion already (t = 5.5 s, before the last frame).
    i = round(5.5 / H)
    assert off["servo"][i, 12] < 1e-2 * off["servo"][0, 12]


@pytest.mark.parametrize("version", [3, 2])
def test_uncalibrated_converges(runs, version):
    rec = runs["uncalibrated", version]
    assert (rec["status"][:, 0] == 0).all()
    kv, kw = report("regulation, A != A_d, f +-20 %, c 10 px", version, rec)
    s = rec["servo"]
    # Image errors converge (the rates are not k here: ≈ 0.7 k, see the Rust test).
    assert s[-1, 12] < 1e-4 * s[0, 12] and s[-1, 13] < 1e-4 * s[0, 13]
    assert 0.3 < kv < 1.5 and 0.3 < kw < 1.5
    # Bounded Euclidean residual (not zero: the calibration error).
    assert rec["rot_err"][-1] < 0.1 and rec["pos_err"][-1] < 0.5


@pytest.mark.parametrize("version", [3, 2])
def test_pixel_noise_settles_at_a_floor(runs, version):
    rec = runs["noise", version]
    assert (rec["status"][:, 0] == 0).all()
    s, t = rec["servo"], rec["t"]
    late = t >= 10.0
    floor_v, floor_w = (np.sqrt(np.mean(s[late, c] ** 2)) for c in (12, 13))
    rot, pos = np.sqrt(np.mean(rec["rot_err"][late] ** 2)), np.sqrt(np.mean(rec["pos_err"][late] ** 2))
    print(
        f"\nFMI {version}.0 0.5 px noise: RMS over t >= 10 s |e_v| {floor_v:.2e}, |e_wn| {floor_w:.2e}, "
        f"pose {rot:.2e} rad, {pos:.2e} m (from |e_v| {s[0, 12]:.2e}, |e_wn| {s[0, 13]:.2e})"
    )
    # Converged from the initial error down to a floor set by the noise, not by time:
    # the first and second halves of the late window have the same level (within 2x).
    assert floor_v < 0.05 * s[0, 12] and floor_w < 0.2 * s[0, 13]
    half = t >= 12.5
    early_v = np.sqrt(np.mean(s[late & ~half, 12] ** 2))
    late_v = np.sqrt(np.mean(s[half, 12] ** 2))
    assert 0.5 < late_v / early_v < 2.0
    assert rot < 1e-2 and pos < 1e-2
    # The noise is there: the floor is far above the noise-free run's.
    assert floor_v > 100 * runs["exact", version]["servo"][-1, 12]


@pytest.mark.parametrize("case", list(CASES))
def test_fmi3_and_fmi2_identical(runs, case):
    a, b = runs[case, 3], runs[case, 2]
    for key in ("servo", "status", "live_pose", "teach_pose"):
        assert a[key].tobytes() == b[key].tobytes(), key


def reference(case):
    """`sim::run` for a case (fmu-reference servo-loop): dict of columns."""
    c = CASES[case]
    cmd = ["cargo", "run", "-q", "--locked", "-p", "uavtrack-fmu-reference", "--", "servo-loop",
           "--step", str(H), "--stop", str(c["duration"])]
    for who in ("live", "teach", "servo"):
        for k, v in (c.get(who) or {}).items():
            cmd += ["--set", f"{who}.{k}={v!r}"]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600, check=True)
    rows = list(csv.reader(io.StringIO(r.stdout)))
    return {name: np.array([float(x[j]) for x in rows[1:]]) for j, name in enumerate(rows[0])}


# Agreement of the FMU loop with sim::run, per case: regulation is bit-identical (the
# desired rates are exactly zero on both sides); tracking differs by the two
# desired-rate rules (pixel rates + directional difference in the FMU, frame differences
# of ê_ωd, m̂_ed in sim::run).
AGREEMENT = {"exact": 0.0, "uncalibrated": 0.0, "tracking_on": 1e-4, "tracking_off": 1e-4}


@pytest.mark.parametrize("case", list(AGREEMENT))
def test_matches_sim_run(runs, case):
    ref = reference(case)
    rec = runs[case, 3]
    assert len(ref["time"]) == len(rec["t"])
    assert (ref["ok"] == 1).all()
    ev, ew = rec["servo"][:, 12], rec["servo"][:, 13]
    d_err = max(np.abs(ev - ref["e_v_norm"]).max(), np.abs(ew - ref["e_wn_norm_rad"]).max())
    vn = np.linalg.norm(rec["servo"][:, 0:3], axis=1)
    wn = np.linalg.norm(rec["servo"][:, 3:6], axis=1)
    d_cmd = max(np.abs(vn - ref["v_c_norm"]).max(), np.abs(wn - ref["w_c_norm"]).max())
    d_pose = max(np.abs(rec["rot_err"] - ref["rot_err_rad"]).max(),
                 np.abs(rec["pos_err"] - ref["pos_err_m"]).max())
    print(f"\n{case}: FMU loop vs sim::run: max |Δ| errors {d_err:.3e}, command norms {d_cmd:.3e}, "
          f"pose errors {d_pose:.3e}")
    tol = AGREEMENT[case]
    if tol == 0.0:
        assert (ev == ref["e_v_norm"]).all() and (ew == ref["e_wn_norm_rad"]).all()
        # Norms recomputed here in numpy and the pose error from quaternions: round-off only.
        assert d_cmd < 1e-12 and d_pose < 1e-9
    else:
        assert d_err < tol and d_cmd < tol and d_pose < tol


if __name__ == "__main__":
    for c in CASES:
        for v in (3, 2):
            report(c, v, run_loop(v, **CASES[c]))
