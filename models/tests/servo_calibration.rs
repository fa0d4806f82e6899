//! What the servo's image-space errors really do under calibration error
//! (`docs/servo-calibration.md`): the time derivative of the *computed* errors
//! (ê_v, ẽ_ωn) under the command the controller issues, measured by central finite
//! differences of the pose, against the closed-loop prediction −k e the law is built
//! for; and the linearization of the closed loop at its equilibrium, whose eigenvalues
//! predict the asymptotic decay rate. Numbers are printed
//! (`cargo test --test servo_calibration -- --nocapture`).
//!
//! Regulation to F* (the taught sequence is the single frame F*, so the desired signals
//! are constant and their rates zero), ideal velocity tracking, no pixel noise.

use nalgebra::{DMatrix, Matrix3, SMatrix, Vector3, Vector6};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_models::servo::body::{BodySettings, CameraBody, Pose};
use uavtrack_models::servo::camera::Intrinsics;
use uavtrack_models::servo::control::{
    ServoController, ServoOutput, ServoSettings, ServoStatus, l_omega, l_v, l_v_omega,
};
use uavtrack_models::servo::rotation::log_so3;
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene, fit_decay_rate};
use uavtrack_models::servo::teach::{DesiredSample, DesiredTrack, teach};

/// The configuration of `regulation_large_calibration_error_different_cameras`
/// (servo_closed_loop.rs): A ≠ A_d, f̂ = 1.2 f and 0.8 f_d, principal points 10 px off.
fn uncalibrated() -> ClosedLoopSettings {
    let cam_a = Intrinsics { fx_px: 820.0, fy_px: 790.0, skew_px: 0.0, cx_px: 325.0, cy_px: 238.0 };
    let cam_ad =
        Intrinsics { fx_px: 700.0, fy_px: 720.0, skew_px: 0.0, cx_px: 310.0, cy_px: 250.0 };
    let guess = |k: &Intrinsics, f: f64, c: f64| Intrinsics {
        fx_px: k.fx_px * f,
        fy_px: k.fy_px * f,
        skew_px: k.skew_px,
        cx_px: k.cx_px + c,
        cy_px: k.cy_px - c,
    };
    let mut s = ClosedLoopSettings::default();
    s.live_camera.intrinsics = cam_a;
    s.teach_camera.intrinsics = cam_ad;
    s.servo = ServoSettings {
        a_hat: guess(&cam_a, 1.2, 10.0),
        a_d_hat: guess(&cam_ad, 0.8, -10.0),
        ..ServoSettings::default()
    };
    s
}

/// Only the live camera is miscalibrated (Â = Â_d = 1.2 f, A = A_d): isolates Ã.
fn one_camera_uncalibrated() -> ClosedLoopSettings {
    let mut s = ClosedLoopSettings::default();
    let a = s.live_camera.intrinsics;
    let a_hat = Intrinsics { fx_px: a.fx_px * 1.2, fy_px: a.fy_px * 1.2, ..a };
    s.servo.a_hat = a_hat;
    s.servo.a_d_hat = a_hat;
    s
}

/// A closed loop that exposes the pose and the controller at every tick.
struct Loop {
    settings: ClosedLoopSettings,
    scene: Scene,
    desired: DesiredSample,
    ctrl: ServoController,
    body: CameraBody,
}

impl Loop {
    fn new(settings: ClosedLoopSettings) -> Self {
        let scene = Scene::default();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let seq = teach(
            &settings.teach,
            &scene.reference,
            &settings.teach_camera,
            &scene.points_w_m,
            &mut rng,
        )
        .unwrap();
        let track = DesiredTrack::new(seq, &settings.servo).unwrap();
        let ctrl =
            ServoController::new(settings.servo, track.sequence().reference_px().to_vec()).unwrap();
        let start = settings.teach.pose_at(0.0, &scene.reference).compose_local(
            &Vector3::from(settings.initial_rot_rad),
            &Vector3::from(settings.initial_offset_m),
        );
        let body = CameraBody::new(BodySettings::default(), start).unwrap();
        // Regulation: the desired sample is the same at every time.
        let desired = track.sample(0.0);
        Self { settings, scene, desired, ctrl, body }
    }

    /// The controller's output at `pose`, from a copy of the current controller (so the
    /// continuity state is the current one and is not advanced).
    fn output_at(&self, pose: &Pose) -> ServoOutput {
        let mut rng = ChaCha8Rng::seed_from_u64(0); // unused: no pixel noise
        let feats = self
            .settings
            .live_camera
            .project(&pose.points_in_camera(&self.scene.points_w_m), &mut rng);
        let out = self.ctrl.clone().step(0.0, &feats, &self.desired.pixels_px, &self.desired.rates);
        assert_eq!(out.status, ServoStatus::Ok);
        out
    }

    /// One control tick: command from the current pose, then advance by dt.
    fn tick(&mut self) -> ServoOutput {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let feats = self
            .settings
            .live_camera
            .project(&self.body.pose.points_in_camera(&self.scene.points_w_m), &mut rng);
        let out = self.ctrl.step(0.0, &feats, &self.desired.pixels_px, &self.desired.rates);
        assert_eq!(out.status, ServoStatus::Ok);
        self.body.advance(&out.v_c_mps, &out.w_c_radps, self.settings.dt_s);
        out
    }
}

/// e = (ê_v, ẽ_ωn) and u = (v_c, ω_c) of an output.
fn e_u(out: &ServoOutput) -> (Vector6<f64>, Vector6<f64>) {
    let d = &out.diagnostics;
    let e = Vector6::new(d.e_v.x, d.e_v.y, d.e_v.z, d.e_wn.x, d.e_wn.y, d.e_wn.z);
    let (v, w) = (out.v_c_mps, out.w_c_radps);
    (e, Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z))
}

/// `pose` moved by the body twist u held for time h (exactly, on SO(3)).
fn moved(pose: &Pose, u: &Vector6<f64>, h: f64) -> Pose {
    let mut b = CameraBody::new(BodySettings::default(), *pose).unwrap();
    let (v, w) = (Vector3::new(u[0], u[1], u[2]), Vector3::new(u[3], u[4], u[5]));
    b.advance(&v, &w, h);
    b.pose
}

/// The true Jacobian J = ∂e/∂u of the computed errors with respect to the body twist
/// at `pose` (central differences, step h), and the Jacobian ∂u/∂δ of the command with
/// respect to a pose displacement δ (same differences: δ = u h for a unit twist u).
fn jacobians(lp: &Loop, pose: &Pose, h: f64) -> (SMatrix<f64, 6, 6>, SMatrix<f64, 6, 6>) {
    let mut j_e = SMatrix::<f64, 6, 6>::zeros();
    let mut j_u = SMatrix::<f64, 6, 6>::zeros();
    for i in 0..6 {
        let mut unit = Vector6::zeros();
        unit[i] = 1.0;
        let (ep, up) = e_u(&lp.output_at(&moved(pose, &unit, h)));
        let (em, um) = e_u(&lp.output_at(&moved(pose, &unit, -h)));
        j_e.set_column(i, &((ep - em) / (2.0 * h)));
        j_u.set_column(i, &((up - um) / (2.0 * h)));
    }
    (j_e, j_u)
}

/// The Jacobian the law assumes: ė_v = L̂_v v + L̂_vω ω, dẽ_ωn/dt = −L̂_ω ω (regulation).
fn assumed_jacobian(out: &ServoOutput) -> SMatrix<f64, 6, 6> {
    let d = &out.diagnostics;
    let (lv, lvw, lw): (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) =
        (l_v(&d.m_e, d.z1_hat_m), l_v_omega(&d.m_e), l_omega(&d.e_w));
    let mut j = SMatrix::<f64, 6, 6>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&lv);
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&lvw);
    j.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-lw));
    j
}

/// Instantaneous decay of the computed errors along the closed loop: at the listed
/// times, ė (central difference of e under the issued command, h = 1e-5 s) against
/// −k e. Returns the largest ‖ė_v + k_v e_v‖ / (k_v ‖e_v‖) and the same for ω, and
/// prints the per-block rates −⟨ė, e⟩ / ‖e‖².
fn decay_along_loop(name: &str, settings: ClosedLoopSettings) -> (f64, f64) {
    let (kv, kw) = (settings.servo.k_v_per_s, settings.servo.k_w_per_s);
    let mut lp = Loop::new(settings);
    let h = 1e-5;
    let (mut worst_v, mut worst_w) = (0.0f64, 0.0f64);
    for n in 0..=1000 {
        if n % 250 == 0 {
            let pose = lp.body.pose;
            let (e, u) = e_u(&lp.output_at(&pose));
            let (ep, _) = e_u(&lp.output_at(&moved(&pose, &u, h)));
            let (em, _) = e_u(&lp.output_at(&moved(&pose, &u, -h)));
            let de = (ep - em) / (2.0 * h);
            let (ev, ew) = (e.fixed_rows::<3>(0), e.fixed_rows::<3>(3));
            let (dv, dw) = (de.fixed_rows::<3>(0), de.fixed_rows::<3>(3));
            let res_v = (dv + ev * kv).norm() / (kv * ev.norm());
            let res_w = (dw + ew * kw).norm() / (kw * ew.norm());
            worst_v = worst_v.max(res_v);
            worst_w = worst_w.max(res_w);
            eprintln!(
                "{name}, t = {:.2} s: ‖ê_v‖ {:.3e}, rate −⟨ė,e⟩/‖e‖² {:.4} (k_v {kv}), \
                 ‖ė+ke‖/‖ke‖ {res_v:.2e}; ‖ẽ_ωn‖ {:.3e}, rate {:.4} (k_ω {kw}), \
                 ‖ė+ke‖/‖ke‖ {res_w:.2e}",
                n as f64 * lp.settings.dt_s,
                ev.norm(),
                -dv.dot(&ev) / ev.norm_squared(),
                ew.norm(),
                -dw.dot(&ew) / ew.norm_squared(),
            );
        }
        lp.tick();
    }
    (worst_v, worst_w)
}

/// Exact calibration: the computed errors obey ė = −k e to the finite-difference
/// accuracy (1e-4 relative) — the measurement works and the law is consistent.
#[test]
fn calibrated_errors_decay_at_k() {
    let (v, w) = decay_along_loop("calibrated", ClosedLoopSettings::default());
    assert!(v < 1e-4 && w < 1e-4, "{v} {w}");
}

/// With calibration error ė ≠ −k e: the residual is tens of percent, far above the
/// finite-difference accuracy (the earlier "at rates k whatever the calibration",
/// `docs/servo.md` §11, does not hold instantaneously).
#[test]
fn uncalibrated_errors_do_not_decay_at_k() {
    for (name, s) in [
        ("A != A_d, f ±20 %, c 10 px", uncalibrated()),
        ("one camera, f +20 %", one_camera_uncalibrated()),
    ] {
        let (v, w) = decay_along_loop(name, s);
        eprintln!("{name}: worst ‖ė+ke‖/‖ke‖: ê_v {v:.3}, ẽ_ωn {w:.3}");
        assert!(v > 0.05 && w > 0.05, "{v} {w}");
    }
}

/// Exact calibration of both cameras, but A ≠ A_d (Â = A, Â_d = A_d).
fn exact_but_different_cameras() -> ClosedLoopSettings {
    let mut s = uncalibrated();
    s.servo.a_hat = s.live_camera.intrinsics;
    s.servo.a_d_hat = s.teach_camera.intrinsics;
    s
}

/// Pose displacement δ = (t, φ) of `pose` from `eq` in eq's frame (p = p_eq + R_eq t,
/// R = R_eq exp(φ)), the coordinates of [`moved`] to first order.
fn displacement(eq: &Pose, pose: &Pose) -> Vector6<f64> {
    let rt = eq.world_from_camera.transpose();
    let t = rt * (pose.position_w_m - eq.position_w_m);
    let phi = log_so3(&(rt * pose.world_from_camera));
    Vector6::new(t.x, t.y, t.z, phi.x, phi.y, phi.z)
}

/// At the equilibrium the sampled closed loop is δ_{n+1} = (I + Δt ∂u/∂δ) δ_n and
/// e_n = J δ_n; the eigenvalues λ of ∂u/∂δ are the local decay rates. Calibrated: all
/// equal −k (1e-4) and J = L̂ (1e-4). Otherwise: the eigenvalues (printed) all have
/// negative real part, J ≠ L̂ (printed), and this linear model started from the real
/// run at t₀ = 12 s predicts its computed errors e(t₀ + τ), τ ≤ 10 s, within 2 %: the
/// image errors converge exponentially at the rates −Re λ, not at k.
#[test]
fn linearization_at_equilibrium_predicts_rates() {
    for (name, s, calibrated) in [
        ("calibrated", ClosedLoopSettings::default(), true),
        ("A != A_d, f ±20 %, c 10 px", uncalibrated(), false),
        ("one camera, f +20 %", one_camera_uncalibrated(), false),
        ("A != A_d, exact Â = A, Â_d = A_d", exact_but_different_cameras(), false),
    ] {
        let (k, dt) = (s.servo.k_v_per_s, s.dt_s);
        let mut lp = Loop::new(s);
        let (mut t, mut ev, mut ew, mut es, mut poses) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for n in 0..3000 {
            poses.push(lp.body.pose);
            let out = lp.tick();
            t.push(n as f64 * dt);
            ev.push(out.diagnostics.e_v.norm());
            ew.push(out.diagnostics.e_wn.norm());
            es.push(e_u(&out).0);
        }
        let eq = lp.body.pose;
        let (j_e, j_u) = jacobians(&lp, &eq, 1e-6);
        let eig = j_u.complex_eigenvalues();
        let mut rates: Vec<f64> = eig.iter().map(|z| -z.re).collect();
        rates.sort_by(f64::total_cmp);
        let fit = |e: &[f64]| fit_decay_rate(&t, e, 0.0, 1e-8, 2.0 * e[0]).unwrap();
        let assumed = assumed_jacobian(&lp.output_at(&eq));
        let mismatch = (j_e - assumed).norm() / assumed.norm();
        eprintln!(
            "{name}: rates −Re λ of ∂u/∂δ at equilibrium {:?}; whole-run fits k_v {:.4}, \
             k_ω {:.4}; ‖J − L̂‖/‖L̂‖ {mismatch:.3e}; residual {:.3e} rad, {:.3e} m",
            eig.iter().map(|z| format!("{:.4}{:+.4}i", -z.re, -z.im)).collect::<Vec<_>>(),
            fit(&ev),
            fit(&ew),
            lp.body.pose.error_to(&lp.scene.reference).0,
            lp.body.pose.error_to(&lp.scene.reference).1,
        );
        let show = |m: &SMatrix<f64, 6, 6>| {
            format!("{:.4}", DMatrix::from_column_slice(6, 6, m.as_slice()))
        };
        eprintln!("{name}: J = ∂e/∂u (rows ê_v, ẽ_ωn; columns v, ω) = {}", show(&j_e));
        eprintln!("{name}: assumed [[L̂_v, L̂_vω], [0, −L̂_ω]] = {}", show(&assumed));
        // The linear model from the real state at t0 = 12 s, compared while ‖e‖ > 1e-7.
        let n0 = 1200;
        let step = SMatrix::<f64, 6, 6>::identity() + j_u * dt;
        let mut delta = displacement(&eq, &poses[n0]);
        let mut worst = 0.0f64;
        for n in n0..=n0 + 1000 {
            let pred = j_e * delta;
            if es[n].norm() > 1e-7 {
                worst = worst.max((pred - es[n]).norm() / es[n].norm());
            }
            delta = step * delta;
        }
        eprintln!(
            "{name}: linear model vs run over t in [12, 22] s: worst relative error {worst:.2e}"
        );
        assert!(worst < 0.02, "{worst}");
        if calibrated {
            assert!(rates.iter().all(|r| (r - k).abs() < 1e-4), "{rates:?}");
            assert!(mismatch < 1e-4, "{mismatch}");
        } else {
            assert!(rates[0] > 0.0, "{rates:?}");
            assert!(mismatch > 0.05, "{mismatch}");
        }
    }
}
