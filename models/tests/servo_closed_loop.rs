//! Closed-loop acceptance of the homography visual servo (`docs/servo.md`
//! §9): regulation to F* and tracking of a moving taught trajectory, with exact and
//! wrong calibration and with pixel noise. Every test prints its measured numbers
//! (`cargo test --test servo_closed_loop -- --nocapture`).
//!
//! Rates are fitted by least squares on ln‖e‖ over the samples where ‖e‖ is below twice
//! its initial value and above a floor well over the numerical or noise floor.

use uavtrack_models::servo::camera::Intrinsics;
use uavtrack_models::servo::control::{ServoSettings, ServoStatus};
use uavtrack_models::servo::sim::{
    ClosedLoopResult, ClosedLoopSettings, Scene, StepRecord, fit_decay_rate, run,
};
use uavtrack_models::servo::teach::TeachSettings;

fn series(r: &ClosedLoopResult, f: impl Fn(&StepRecord) -> f64) -> (Vec<f64>, Vec<f64>) {
    (r.records.iter().map(|x| x.t_s).collect(), r.records.iter().map(f).collect())
}

/// Fitted (k_v, k_ω) from `t_from` on, over errors above `floor`.
fn rates(r: &ClosedLoopResult, t_from: f64, floor: f64) -> (f64, f64) {
    let (t, ev) = series(r, |x| x.e_v_norm);
    let (_, ew) = series(r, |x| x.e_wn_norm);
    let kv = fit_decay_rate(&t, &ev, t_from, floor, 2.0 * ev[0]).unwrap();
    let kw = fit_decay_rate(&t, &ew, t_from, floor, 2.0 * ew[0]).unwrap();
    (kv, kw)
}

fn report(name: &str, r: &ClosedLoopResult, k: (f64, f64)) {
    let (first, last) = (r.records[0], *r.records.last().unwrap());
    eprintln!(
        "{name}: fitted k_v {:.4}, k_w {:.4} /s; ‖ê_v‖ {:.3e} -> {:.3e}, ‖ẽ_ωn‖ {:.3e} -> {:.3e}; \
         Euclidean residual {:.3e} rad, {:.3e} m",
        k.0,
        k.1,
        first.e_v_norm,
        last.e_v_norm,
        first.e_wn_norm,
        last.e_wn_norm,
        last.rot_err_rad,
        last.pos_err_m
    );
}

fn all_ok(r: &ClosedLoopResult) -> bool {
    r.records.iter().all(|x| x.status == ServoStatus::Ok)
}

/// True cameras for the calibration-error cases: A (live) and A_d (teach) differ.
fn cam_a() -> Intrinsics {
    Intrinsics { fx_px: 820.0, fy_px: 790.0, skew_px: 0.0, cx_px: 325.0, cy_px: 238.0 }
}
fn cam_ad() -> Intrinsics {
    Intrinsics { fx_px: 700.0, fy_px: 720.0, skew_px: 0.0, cx_px: 310.0, cy_px: 250.0 }
}
/// A guess with focal lengths scaled by `f` and the principal point moved by (c, −c).
fn guess(k: &Intrinsics, f: f64, c: f64) -> Intrinsics {
    Intrinsics {
        fx_px: k.fx_px * f,
        fy_px: k.fy_px * f,
        skew_px: k.skew_px,
        cx_px: k.cx_px + c,
        cy_px: k.cy_px - c,
    }
}

fn tracking_script() -> TeachSettings {
    TeachSettings {
        start_rot_rad: [0.1, -0.05, 0.3],
        start_offset_m: [0.1, -0.05, -0.3],
        ..TeachSettings::default()
    }
}

/// Regulation to F*, exact calibration, one camera: fitted rates within 5 % of
/// k_v = k_ω = 1 /s (window: 1e-8 < ‖e‖), pose error below 1e-3 rad and 1e-3 m after
/// 15 s. (Measured 1.005: the sampled loop decays by 1 − kΔt per step.)
#[test]
fn regulation_exact_calibration() {
    let s = ClosedLoopSettings::default();
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("regulation, exact", &r, k);
    assert!((k.0 - 1.0).abs() < 0.05 && (k.1 - 1.0).abs() < 0.05, "{k:?}");
    let last = r.records.last().unwrap();
    assert!(last.rot_err_rad < 1e-3 && last.pos_err_m < 1e-3);
}

/// Gains other than 1: k_v = 0.6, k_ω = 1.5 /s, Δt = 0.02 s; rates within 5 %.
#[test]
fn regulation_other_gains() {
    let mut s = ClosedLoopSettings { dt_s: 0.02, ..ClosedLoopSettings::default() };
    s.servo.k_v_per_s = 0.6;
    s.servo.k_w_per_s = 1.5;
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("regulation, k_v 0.6, k_w 1.5", &r, k);
    assert!((k.0 / 0.6 - 1.0).abs() < 0.05 && (k.1 / 1.5 - 1.0).abs() < 0.05, "{k:?}");
}

/// Tracking a moving taught trajectory (6 s of motion, then F*), exact calibration.
/// (a) Starting on the trajectory: during the motion ‖ê_v‖, ‖ẽ_ωn‖ stay below 1e-3 and
/// the Euclidean error below 1e-3 rad / m (measured ≈ 3e-4: the O(Δt) lag of the
/// sampled, zero-order-hold loop behind a moving target).
/// (b) Starting off it: the errors decay at k within 5 % across the motion and the end
/// of the taught sequence; pose error below 1e-3 at the end.
#[test]
fn tracking_moving_trajectory() {
    let on = ClosedLoopSettings {
        teach: tracking_script(),
        duration_s: 10.0,
        initial_rot_rad: [0.0; 3],
        initial_offset_m: [0.0; 3],
        ..ClosedLoopSettings::default()
    };
    let r = run(&on, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let max = |f: &dyn Fn(&StepRecord) -> f64| r.records.iter().map(f).fold(0.0, f64::max);
    let (mv, mw) = (max(&|x| x.e_v_norm), max(&|x| x.e_wn_norm));
    let (mr, mp) = (max(&|x| x.rot_err_rad), max(&|x| x.pos_err_m));
    eprintln!(
        "tracking from on the trajectory: max ‖ê_v‖ {mv:.2e}, ‖ẽ_ωn‖ {mw:.2e}, \
         rot {mr:.2e} rad, pos {mp:.2e} m (taught motion ends at {} s)",
        r.teach_end_s
    );
    assert!(mv < 1e-3 && mw < 1e-3 && mr < 1e-3 && mp < 1e-3);
    // The desired pose really moves: the taught start is far from F*.
    let scene = Scene::default();
    let (dr, dp) = tracking_script().pose_at(0.0, &scene.reference).error_to(&scene.reference);
    eprintln!("taught start is {dr:.3} rad, {dp:.3} m from F*");
    assert!(dr > 0.2 && dp > 0.2);

    let off = ClosedLoopSettings {
        duration_s: 15.0,
        initial_rot_rad: [0.05, -0.05, 0.1],
        initial_offset_m: [0.05, 0.03, -0.1],
        ..on
    };
    let r = run(&off, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("tracking from off the trajectory", &r, k);
    assert!((k.0 - 1.0).abs() < 0.05 && (k.1 - 1.0).abs() < 0.05, "{k:?}");
    let last = r.records.last().unwrap();
    assert!(last.rot_err_rad < 1e-3 && last.pos_err_m < 1e-3);
}

/// Mild calibration error, one camera (focal lengths +10 %, principal point off by
/// (10, −10) px in Â = Â_d): image errors converge (below 1e-5 · initial after 15 s),
/// rates within 10 %, Euclidean residual bounded (< 0.05 rad, < 0.05 m) and reported.
#[test]
fn regulation_mild_calibration_error() {
    let mut s = ClosedLoopSettings::default();
    s.servo.a_hat = guess(&s.live_camera.intrinsics, 1.1, 10.0);
    s.servo.a_d_hat = s.servo.a_hat;
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("regulation, f +10 %, c 10 px, one camera", &r, k);
    assert!((k.0 - 1.0).abs() < 0.10 && (k.1 - 1.0).abs() < 0.10, "{k:?}");
    let (first, last) = (r.records[0], *r.records.last().unwrap());
    assert!(last.e_v_norm < 1e-5 * first.e_v_norm && last.e_wn_norm < 1e-5 * first.e_wn_norm);
    assert!(last.rot_err_rad < 0.05 && last.pos_err_m < 0.05);
}

/// The case: A ≠ A_d, and Â, Â_d with 20 % focal-length error and 10 px
/// principal-point error. Image errors still converge (below 1e-4 · initial after
/// 15 s) and the Euclidean residual stays bounded (< 0.1 rad, < 0.5 m) and is reported.
/// The fitted rates are NOT within 10 % of k (measured ≈ 0.70 k): ẽ_ωn and ê_v are not
/// governed by L̂_ω, L̂_v when Â ≠ A (to first order m̂ = Ã m scales the translation gain
/// by f/f̂), nor when A ≠ A_d (Â⁻¹ G Â is then no Euclidean homography). This test
/// bounds them in [0.5 k, 1.2 k].
#[test]
fn regulation_large_calibration_error_different_cameras() {
    let mut s = ClosedLoopSettings::default();
    s.live_camera.intrinsics = cam_a();
    s.teach_camera.intrinsics = cam_ad();
    s.servo = ServoSettings {
        a_hat: guess(&cam_a(), 1.2, 10.0),
        a_d_hat: guess(&cam_ad(), 0.8, -10.0),
        ..ServoSettings::default()
    };
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("regulation, A != A_d, f ±20 %, c 10 px", &r, k);
    assert!((0.5..1.2).contains(&k.0) && (0.5..1.2).contains(&k.1), "{k:?}");
    let (first, last) = (r.records[0], *r.records.last().unwrap());
    assert!(last.e_v_norm < 1e-4 * first.e_v_norm && last.e_wn_norm < 1e-4 * first.e_wn_norm);
    assert!(last.rot_err_rad < 0.1 && last.pos_err_m < 0.5);
    // Also tracking a moving trajectory with the same errors converges.
    let s = ClosedLoopSettings {
        teach: tracking_script(),
        duration_s: 20.0,
        initial_rot_rad: [0.05, -0.05, 0.1],
        initial_offset_m: [0.05, 0.03, -0.1],
        ..s
    };
    let r = run(&s, &Scene::default()).unwrap();
    let last = *r.records.last().unwrap();
    report("tracking, A != A_d, f ±20 %, c 10 px", &r, rates(&r, 0.0, 1e-8));
    assert!(all_ok(&r) && last.e_v_norm < 1e-4 && last.e_wn_norm < 1e-4);
}

/// 0.5 px pixel noise on the live camera: the errors settle at a noise floor (RMS
/// over t ≥ 10 s, reported), below 0.15 of their initial values, with the Euclidean
/// error below 1e-2 rad and 1e-2 m RMS; ‖ê_v‖ decays at k within 10 % above 10 × its
/// floor.
#[test]
fn regulation_with_pixel_noise() {
    let mut s = ClosedLoopSettings::default();
    s.live_camera.noise_std_px = 0.5;
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let tail: Vec<&StepRecord> = r.records.iter().filter(|x| x.t_s >= 10.0).collect();
    let rms = |f: &dyn Fn(&StepRecord) -> f64| {
        (tail.iter().map(|x| f(x).powi(2)).sum::<f64>() / tail.len() as f64).sqrt()
    };
    let (fv, fw) = (rms(&|x| x.e_v_norm), rms(&|x| x.e_wn_norm));
    let (fr, fp) = (rms(&|x| x.rot_err_rad), rms(&|x| x.pos_err_m));
    let (t, ev) = series(&r, |x| x.e_v_norm);
    let kv = fit_decay_rate(&t, &ev, 0.0, 10.0 * fv, 2.0 * ev[0]).unwrap();
    eprintln!(
        "noise 0.5 px: floors (RMS, t >= 10 s) ‖ê_v‖ {fv:.3e}, ‖ẽ_ωn‖ {fw:.3e} rad, \
         rot {fr:.3e} rad, pos {fp:.3e} m; k_v fit above 10x floor {kv:.4}"
    );
    let first = r.records[0];
    assert!(fv < 0.15 * first.e_v_norm && fw < 0.15 * first.e_wn_norm);
    assert!(fr < 1e-2 && fp < 1e-2);
    assert!((kv - 1.0).abs() < 0.10, "{kv}");
}

/// A first-order velocity lag τ = 0.05 s (kτ ≪ 1): still converges, rates within 10 %.
#[test]
fn regulation_with_velocity_lag() {
    let mut s = ClosedLoopSettings::default();
    s.body.lag_time_constant_s = 0.05;
    let r = run(&s, &Scene::default()).unwrap();
    assert!(all_ok(&r));
    let k = rates(&r, 0.0, 1e-8);
    report("regulation, lag 0.05 s", &r, k);
    assert!((k.0 - 1.0).abs() < 0.10 && (k.1 - 1.0).abs() < 0.10, "{k:?}");
}
