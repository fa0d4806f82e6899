//! The servo FMU model against `uavtrack_models::servo::sim::run`: the same closed loop
//! with the controller called through the `FmuModel` interface (value references,
//! `do_step`) and the desired signals wired as a master wires the teach camera (pixels
//! and pixel rates). The camera FMU cannot be linked here (each FMU crate exports the
//! FMI symbols), so its documented semantics are restated with the models' pieces.

use super::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_fmu_export::{FmiVersion, InterfaceType};
use uavtrack_models::servo::body::{CameraBody, Pose};
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene, run};
use uavtrack_models::servo::teach::{TeachSettings, teach};

fn ctx() -> InstantiateContext {
    InstantiateContext {
        instance_name: "t".into(),
        resource_dir: None,
        interface: InterfaceType::CoSimulation,
        fmi_version: FmiVersion::V3,
    }
}

fn log() -> Logger {
    Logger::capture(STANDARD_LOG_CATEGORIES)
}

/// The value reference of the variable `name` (from the FMU's table).
fn vr(name: &str) -> u32 {
    ServoFmu::variables().iter().find(|v| v.name == name).unwrap().vr
}

/// A servo FMU with the parameters of `s`, initialized.
fn servo_fmu(s: &ServoSettings) -> ServoFmu {
    let mut f = ServoFmu::new(&ctx()).unwrap();
    let k = |a: Intrinsics| [a.fx_px, a.fy_px, a.skew_px, a.cx_px, a.cy_px];
    let mut p = vec![s.k_v_per_s, s.k_w_per_s, s.z1_star_hat_m];
    p.extend(k(s.a_hat));
    p.extend(k(s.a_d_hat));
    p.extend(s.normal_ref);
    let names = ["k_v", "k_w", "z1_star_hat_m"]
        .into_iter()
        .map(String::from)
        .chain(["a_hat", "a_d_hat"].into_iter().flat_map(|a| {
            ["fx_px", "fy_px", "skew_px", "cx_px", "cy_px"].map(|c| format!("{a}_{c}"))
        }))
        .chain(["normal_x", "normal_y", "normal_z"].map(String::from));
    for (name, v) in names.zip(&p) {
        f.set_f64(vr(&name), *v).unwrap();
    }
    f.exit_initialization(&mut log()).unwrap();
    f
}

/// Per tick (‖ê_v‖, ‖ẽ_ωn‖, ‖v_c‖, ‖ω_c‖, status) and the final pose.
type Trace = (Vec<[f64; 4]>, Vec<i32>, Pose);

/// The closed loop through the servo FMU model (noise-free cameras).
fn loop_via_fmu(s: &ClosedLoopSettings, scene: &Scene) -> Trace {
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let seq =
        teach(&s.teach, &scene.reference, &s.teach_camera, &scene.points_w_m, &mut rng).unwrap();
    let rates = seq.pixel_rates();
    let reference = seq.reference_px().to_vec();
    let mut fmu = servo_fmu(&s.servo);
    let start = s
        .teach
        .pose_at(0.0, &scene.reference)
        .compose_local(&Vector3::from(s.initial_rot_rad), &Vector3::from(s.initial_offset_m));
    let mut body = CameraBody::new(s.body, start).unwrap();
    let n = (s.duration_s / s.dt_s).round() as usize;
    let (mut rec, mut status) = (Vec::new(), Vec::new());
    for k in 0..=n {
        let t = k as f64 * s.dt_s;
        let feats = s.live_camera.project(&body.pose.points_in_camera(&scene.points_w_m), &mut rng);
        let (pd, dpd) = seq.sample_pixels(&rates, t);
        for i in 0..4 {
            let p = feats[i].pixel_px.unwrap();
            fmu.set_f64(vr(&format!("feature[{i}].u_px")), p[0]).unwrap();
            fmu.set_f64(vr(&format!("feature[{i}].v_px")), p[1]).unwrap();
            fmu.set_bool(vr(&format!("feature[{i}].in_front")), true).unwrap();
            fmu.set_bool(vr(&format!("feature[{i}].in_image")), feats[i].in_image).unwrap();
            let desired = [pd[i][0], pd[i][1], dpd[i][0], dpd[i][1]];
            for (c, v) in ["u_px", "v_px", "du_px_s", "dv_px_s"].iter().zip(desired) {
                fmu.set_f64(vr(&format!("desired[{i}].{c}")), v).unwrap();
            }
            fmu.set_f64(vr(&format!("reference[{i}].u_px")), reference[i][0]).unwrap();
            fmu.set_f64(vr(&format!("reference[{i}].v_px")), reference[i][1]).unwrap();
        }
        fmu.do_step(t, s.dt_s, &mut log()).unwrap();
        let g = |name: &str| fmu.get_f64(vr(name)).unwrap();
        let v = Vector3::new(g("v_c_x_m_s"), g("v_c_y_m_s"), g("v_c_z_m_s"));
        let w = Vector3::new(g("w_c_x_rad_s"), g("w_c_y_rad_s"), g("w_c_z_rad_s"));
        rec.push([g("e_v_norm"), g("e_wn_norm_rad"), v.norm(), w.norm()]);
        status.push(fmu.get_i32(vr("status")).unwrap());
        body.advance(&v, &w, s.dt_s);
    }
    (rec, status, body.pose)
}

fn max_abs_diff(a: &[[f64; 4]], b: &[[f64; 4]]) -> f64 {
    a.iter().zip(b).flat_map(|(x, y)| (0..4).map(move |i| (x[i] - y[i]).abs())).fold(0.0, f64::max)
}

fn sim_trace(s: &ClosedLoopSettings, scene: &Scene) -> (Vec<[f64; 4]>, Pose) {
    let r = run(s, scene).unwrap();
    let rec = r
        .records
        .iter()
        .map(|x| [x.e_v_norm, x.e_wn_norm, x.v_c_norm_mps, x.w_c_norm_radps])
        .collect();
    (rec, r.final_pose)
}

/// Regulation (the default scenario, 15 s): the FMU loop is bit-identical to
/// `sim::run` (errors, command norms every tick, final pose), every status 0.
#[test]
fn regulation_bit_identical_to_sim_run() {
    let s = ClosedLoopSettings::default();
    let (rec, status, pose) = loop_via_fmu(&s, &Scene::default());
    let (want, want_pose) = sim_trace(&s, &Scene::default());
    assert_eq!(rec.len(), want.len());
    assert!(status.iter().all(|&x| x == 0));
    assert_eq!(rec, want);
    assert_eq!(pose, want_pose);
}

/// Uncalibrated regulation (A ≠ A_d, Â, Â_d off by ±20 % focal length and 10 px):
/// bit-identical too (the rates are zero in both).
#[test]
fn uncalibrated_regulation_bit_identical_to_sim_run() {
    let mut s = ClosedLoopSettings::default();
    s.live_camera.intrinsics =
        Intrinsics { fx_px: 820.0, fy_px: 790.0, skew_px: 0.0, cx_px: 325.0, cy_px: 238.0 };
    s.teach_camera.intrinsics =
        Intrinsics { fx_px: 700.0, fy_px: 720.0, skew_px: 0.0, cx_px: 310.0, cy_px: 250.0 };
    s.servo.a_hat =
        Intrinsics { fx_px: 984.0, fy_px: 948.0, skew_px: 0.0, cx_px: 335.0, cy_px: 228.0 };
    s.servo.a_d_hat =
        Intrinsics { fx_px: 560.0, fy_px: 576.0, skew_px: 0.0, cx_px: 300.0, cy_px: 260.0 };
    let (rec, _, pose) = loop_via_fmu(&s, &Scene::default());
    let (want, want_pose) = sim_trace(&s, &Scene::default());
    assert_eq!(rec, want);
    assert_eq!(pose, want_pose);
}

/// Tracking a moving taught trajectory from off it (15 s, 6 s of motion): the FMU's
/// pixel-rate wiring differs from `sim::run`'s frame differences of ê_ωd, m̂_ed only by
/// the O(Δt²) of the two difference rules. Measured (printed): the per-tick norms agree
/// to ~1e-6 and the final poses to far below 1e-6; asserted 1e-4 and 1e-6.
#[test]
fn tracking_close_to_sim_run() {
    let s = ClosedLoopSettings {
        teach: TeachSettings {
            start_rot_rad: [0.1, -0.05, 0.3],
            start_offset_m: [0.1, -0.05, -0.3],
            ..TeachSettings::default()
        },
        initial_rot_rad: [0.05, -0.05, 0.1],
        initial_offset_m: [0.05, 0.03, -0.1],
        ..ClosedLoopSettings::default()
    };
    let (rec, status, pose) = loop_via_fmu(&s, &Scene::default());
    let (want, want_pose) = sim_trace(&s, &Scene::default());
    let d = max_abs_diff(&rec, &want);
    let (dr, dp) = pose.error_to(&want_pose);
    eprintln!(
        "tracking: FMU loop vs sim::run: max |Δ| of per-tick norms {d:.3e}; final pose {dr:.3e} rad, {dp:.3e} m"
    );
    assert!(status.iter().all(|&x| x == 0));
    assert!(d < 1e-4 && dr < 1e-6 && dp < 1e-6, "{d} {dr} {dp}");
    // The moving part really used non-zero rates.
    assert!(rec.iter().take(500).any(|x| x[2] > 1e-3));
}

/// Degenerate inputs: collinear live points give status 3 / homography 3, a point
/// behind gives status 1 with its index, both with a zero command; before any step the
/// status is −1.
#[test]
fn degenerate_inputs_report_status() {
    let mut f = servo_fmu(&ServoSettings::default());
    assert_eq!(f.get_i32(vr("status")), Some(-1));
    let refpx = [[200.0, 150.0], [450.0, 160.0], [430.0, 350.0], [210.0, 330.0]];
    for (i, p) in refpx.iter().enumerate() {
        f.inputs.reference[i] = *p;
        f.inputs.desired[i] = Desired { u_px: p[0], v_px: p[1], ..Desired::default() };
        f.inputs.live[i] = [100.0 * (i + 1) as f64, 100.0 * (i + 1) as f64];
    }
    f.do_step(0.0, 0.01, &mut log()).unwrap();
    let o = |f: &ServoFmu| [f.out.status, f.out.status_index, f.out.homography_status];
    assert_eq!(o(&f), [3, -1, 3]);
    assert!(f.out.v_c_m_s.iter().chain(&f.out.w_c_rad_s).all(|&x| x == 0.0));
    for (i, p) in refpx.iter().enumerate() {
        f.inputs.live[i] = *p;
    }
    f.inputs.in_front[2] = false;
    f.do_step(0.01, 0.01, &mut log()).unwrap();
    assert_eq!(o(&f), [1, 2, 0]);
    f.inputs.in_front[2] = true;
    f.do_step(0.02, 0.01, &mut log()).unwrap();
    assert_eq!(f.out.status, 0);
    // At the reference: pure rotation (identity), one solution, valid.
    assert_eq!([f.out.live_solutions, f.out.live_valid_solutions], [1, 1]);
}

/// Serialize → deserialize (replaying the journal) → the same next output, bit for bit.
#[test]
fn serialize_round_trip() {
    let s = ClosedLoopSettings::default();
    let scene = Scene::default();
    let mut a = servo_fmu(&s.servo);
    let cam = s.live_camera;
    let refpx: Vec<[f64; 2]> = cam
        .project_exact(&scene.reference.points_in_camera(&scene.points_w_m))
        .iter()
        .map(|f| f.pixel_px.unwrap())
        .collect();
    let mut pose = scene.reference.compose_local(&Vector3::new(0.1, 0.0, 0.2), &Vector3::zeros());
    let step = |f: &mut ServoFmu, pose: &Pose, k: usize| {
        let feats = cam.project_exact(&pose.points_in_camera(&scene.points_w_m));
        for i in 0..4 {
            f.inputs.reference[i] = refpx[i];
            f.inputs.desired[i] =
                Desired { u_px: refpx[i][0], v_px: refpx[i][1], ..Desired::default() };
            f.inputs.live[i] = feats[i].pixel_px.unwrap();
        }
        f.do_step(k as f64 * 0.01, 0.01, &mut log()).unwrap();
    };
    for k in 0..3 {
        step(&mut a, &pose, k);
        pose = pose.compose_local(&Vector3::new(0.0, 0.01, 0.0), &Vector3::zeros());
    }
    let bytes = a.serialize();
    let mut b = ServoFmu::new(&ctx()).unwrap();
    b.deserialize(&bytes).unwrap();
    assert_eq!(b.serialize(), bytes);
    step(&mut a, &pose, 3);
    step(&mut b, &pose, 3);
    assert_eq!(a.out, b.out);
    assert!(b.deserialize(&bytes[..bytes.len() - 3]).is_err());
}
