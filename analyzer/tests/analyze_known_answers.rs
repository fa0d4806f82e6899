//! Known-answer logs written in the test (not by the recorder) and scored by the analyzer.

use std::f64::consts::PI;
use tempfile::TempPath;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_flightlog::{Pose, Quaternion, Vector3};
use uavtrack_testlog::{
    ServoLogSpec, TestTarget, TrackingLogSpec, axis_angle, camera_down, quat_mul,
    square_calibration, write_servo_log, write_tracking_log,
};

/// A new file of its own under the target's temporary directory (`<random>-<name>`),
/// removed when the returned path is dropped: two suite runs in one target directory
/// never share a file.
fn tmp(name: &str) -> TempPath {
    tempfile::Builder::new()
        .prefix("")
        .suffix(&format!("-{name}"))
        .tempfile_in(env!("CARGO_TARGET_TMPDIR"))
        .unwrap()
        .into_temp_path()
}

fn level() -> Quaternion {
    Quaternion::default()
}

fn hover(p: [f64; 3]) -> Box<dyn Fn(f64) -> ([f64; 3], Quaternion)> {
    Box::new(move |_| (p, level()))
}

fn fixed(id: i64, p: [f64; 3]) -> TestTarget {
    TestTarget { id, kind: "walk".into(), pos: Box::new(move |_| Some(p)) }
}

fn write(name: &str, spec: &TrackingLogSpec) -> TempPath {
    let path = tmp(name);
    let f = std::fs::File::create(&path).unwrap();
    write_tracking_log(std::io::BufWriter::new(f), spec).unwrap();
    path
}

fn opts_no_grace() -> AnalyzeOptions {
    AnalyzeOptions { grace_s: 0.0, ..AnalyzeOptions::default() }
}

/// A target that leaves the view for exactly 3.0 s of 20 s (0.1 s sampling).
fn three_seconds_out(rejected: Option<Box<dyn Fn(f64) -> Vec<i64>>>) -> TrackingLogSpec {
    TrackingLogSpec {
        steps: 200,
        dt_s: 0.1,
        vehicle: hover([0.0, 0.0, 20.0]),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(640, PI / 3.0)),
        targets: vec![
            fixed(1, [2.0, -3.0, 0.0]),
            TestTarget {
                id: 2,
                kind: "bike".into(),
                pos: Box::new(|t| {
                    let k = (t * 10.0).round() as i64;
                    Some(if (50..80).contains(&k) { [100.0, 0.0, 0.0] } else { [-4.0, 5.0, 0.0] })
                }),
            },
        ],
        rejected,
        compression: Some(mcap::Compression::Zstd),
    }
}

#[test]
fn retention_of_a_target_out_of_view_for_3_of_20_seconds_is_0_85() {
    let path = write("three_out.mcap", &three_seconds_out(None));
    let a = analyze_file(&path, &opts_no_grace()).unwrap();
    let t = a.report.tracking.expect("tracking scores");
    assert_eq!(t.samples, 201);
    let t2 = t.targets.iter().find(|x| x.id == 2).unwrap();
    // 0.85 ± one sampling step (0.1 s of 20 s).
    assert!((t2.retention - 0.85).abs() <= 0.1 / 20.0, "retention {}", t2.retention);
    assert_eq!(t2.exits, 1);
    assert!((t2.longest_gap_s - 3.0).abs() < 1e-6, "gap {}", t2.longest_gap_s);
    assert_eq!(t2.kind, "bike");
    let t1 = t.targets.iter().find(|x| x.id == 1).unwrap();
    assert_eq!(t1.retention, 1.0);
    assert_eq!(t1.exits, 0);
    // All in view exactly when target 2 is.
    assert!((t.all_in_view_fraction.unwrap() - t2.retention).abs() < 1e-12);
    assert!((t.mean_retention.unwrap() - (1.0 + t2.retention) / 2.0).abs() < 1e-12);
    assert_eq!(t.min_retention, Some(t2.retention));
    assert!((t.altitude_m.mean.unwrap() - 20.0).abs() < 1e-9);
    // No status topic: nothing rejected, and the analyzer says so.
    assert_eq!(t2.rejected_fraction, 0.0);
    assert!(a.report.warnings.iter().any(|w| w.contains("/tracker/status")));
    assert!(a.report.missing.is_empty(), "{:?}", a.report.missing);
}

#[test]
fn grace_and_from_remove_the_first_samples() {
    let path = write("three_out_grace.mcap", &three_seconds_out(None));
    let a =
        analyze_file(&path, &AnalyzeOptions { grace_s: 2.0, ..AnalyzeOptions::default() }).unwrap();
    let t = a.report.tracking.unwrap();
    assert_eq!(t.samples, 181);
    let t2 = t.targets.iter().find(|x| x.id == 2).unwrap();
    assert!((t2.retention - 151.0 / 181.0).abs() < 1e-12);
    let a = analyze_file(
        &path,
        &AnalyzeOptions { grace_s: 0.0, from_s: 10.0, ..AnalyzeOptions::default() },
    )
    .unwrap();
    let t = a.report.tracking.unwrap();
    assert_eq!(t.samples, 101);
    assert_eq!(t.targets[1].retention, 1.0);
}

#[test]
fn rejected_fraction_and_tracked_retention_follow_the_tracker_status() {
    // Target 2 rejected from t = 6 s on (while it is out of view until 8 s).
    let rej: Box<dyn Fn(f64) -> Vec<i64>> =
        Box::new(|t| if t >= 6.0 - 1e-9 { vec![2] } else { vec![] });
    let path = write("rejected.mcap", &three_seconds_out(Some(rej)));
    let a = analyze_file(&path, &opts_no_grace()).unwrap();
    let t = a.report.tracking.unwrap();
    let t2 = t.targets.iter().find(|x| x.id == 2).unwrap();
    assert!((t2.rejected_fraction - 141.0 / 201.0).abs() < 1e-12, "{}", t2.rejected_fraction);
    // Tracked samples: t = 0..5.9 (60), of which 10 (5.0..5.9) out.
    assert!((t2.retention_tracked.unwrap() - 50.0 / 60.0).abs() < 1e-12);
    // All tracked targets in view: only target 1 counts from 6 s on.
    assert!((t.all_in_view_fraction.unwrap() - 191.0 / 201.0).abs() < 1e-12);
    assert!((t.all_in_view_fraction_all_valid.unwrap() - 171.0 / 201.0).abs() < 1e-12);
    assert_eq!(t.controller.as_ref().unwrap().steps, 201);
}

#[test]
fn a_tilted_fixed_camera_sees_exactly_the_hand_computed_targets() {
    // Vehicle level at 10 m; camera fixed to the body, looking down and tilted 30° toward
    // east (+x); 90° square field of view. Along the x axis the view spans
    // x ∈ [10·tan(−15°), 10·tan(75°)] = [−2.679, 37.321] m; across it |y| ≤ 10·cos 30° = 8.660 m
    // at x = 0, and |y| ≤ x·sin 30° + 10·cos 30° at x (18.66 m at x = 20).
    let tilt = axis_angle([0.0, 1.0, 0.0], 30f64.to_radians());
    let spec = TrackingLogSpec {
        steps: 20,
        dt_s: 0.1,
        vehicle: hover([0.0, 0.0, 10.0]),
        mount: Some(([0.0; 3], quat_mul(camera_down(), tilt))),
        calibration: Some(square_calibration(800, PI / 2.0)),
        targets: vec![
            fixed(1, [-3.0, 0.0, 0.0]),
            fixed(2, [-2.0, 0.0, 0.0]),
            fixed(3, [37.0, 0.0, 0.0]),
            fixed(4, [38.0, 0.0, 0.0]),
            fixed(5, [0.0, 8.0, 0.0]),
            fixed(6, [0.0, 9.0, 0.0]),
            fixed(7, [20.0, 18.0, 0.0]),
            fixed(8, [20.0, 20.0, 0.0]),
            fixed(9, [0.0, -8.5, 0.0]),
        ],
        rejected: None,
        compression: None,
    };
    let path = write("tilted.mcap", &spec);
    let t = analyze_file(&path, &opts_no_grace()).unwrap().report.tracking.unwrap();
    let expect_in = [false, true, true, false, true, false, true, false, true];
    for (x, want) in t.targets.iter().zip(expect_in) {
        assert_eq!(x.retention, if want { 1.0 } else { 0.0 }, "target {}", x.id);
    }
    // The same camera mounted nadir by option sees a symmetric ±10 m square instead.
    let mut o = opts_no_grace();
    o.mapping.camera_mount = Some(uavtrack_analyzer::mapping::CameraMount::Nadir);
    o.mapping.force_camera = true;
    let t = analyze_file(&path, &o).unwrap().report.tracking.unwrap();
    let expect_in = [true, true, false, false, true, true, false, false, true];
    for (x, want) in t.targets.iter().zip(expect_in) {
        assert_eq!(x.retention, if want { 1.0 } else { 0.0 }, "nadir target {}", x.id);
    }
}

#[test]
fn margin_shrinks_the_image() {
    // Nadir, 90° square FOV, 800 px, 10 m: a target at x = 9 m projects at u = 400 + 400·0.9 = 760;
    // in view with margin 39 px, out with margin 41 px.
    let spec = TrackingLogSpec {
        steps: 5,
        dt_s: 0.1,
        vehicle: hover([0.0, 0.0, 10.0]),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(800, PI / 2.0)),
        targets: vec![fixed(1, [9.0, 0.0, 0.0])],
        rejected: None,
        compression: None,
    };
    let path = write("margin.mcap", &spec);
    for (m, want) in [(39.0, 1.0), (41.0, 0.0)] {
        let o = AnalyzeOptions { margin_px: m, ..opts_no_grace() };
        let t = analyze_file(&path, &o).unwrap().report.tracking.unwrap();
        assert_eq!(t.targets[0].retention, want, "margin {m}");
    }
}

#[test]
fn geometric_minimum_altitude_and_ratio() {
    // Two targets 40 m apart east-west under a nadir 90° camera: the box just fits at 20 m.
    let spec = TrackingLogSpec {
        steps: 10,
        dt_s: 0.1,
        vehicle: hover([0.0, 0.0, 30.0]),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(800, PI / 2.0)),
        targets: vec![fixed(1, [-20.0, 0.0, 0.0]), fixed(2, [20.0, 1.0, 0.0])],
        rejected: None,
        compression: None,
    };
    let path = write("geo.mcap", &spec);
    let t = analyze_file(&path, &opts_no_grace()).unwrap().report.tracking.unwrap();
    assert!((t.geometric_min_altitude_m.mean.unwrap() - 20.0).abs() < 1e-9);
    assert!((t.altitude_ratio_mean.unwrap() - 1.5).abs() < 1e-9);
    // Eccentricity: u = 400 ± 400·20/30 → 2/3 of the half-width.
    assert!((t.eccentricity.max.unwrap() - 2.0 / 3.0).abs() < 1e-9);
}

#[test]
fn the_vehicle_pose_is_interpolated_between_samples() {
    // The vehicle moves east at 10 m/s; truth and pose at the same times, so interpolation
    // must reproduce the exact pose. A target at x = 15.05 m is in a 90° nadir view at 10 m
    // altitude while the vehicle is within 10 m: x_v ∈ [5.05, 25.05], t ∈ [0.505, 2.505].
    let spec = TrackingLogSpec {
        steps: 30,
        dt_s: 0.1,
        vehicle: Box::new(|t| ([10.0 * t, 0.0, 10.0], Quaternion::default())),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(800, PI / 2.0)),
        targets: vec![fixed(1, [15.05, 0.0, 0.0])],
        rejected: None,
        compression: Some(mcap::Compression::Lz4),
    };
    let path = write("moving.mcap", &spec);
    let t = analyze_file(&path, &opts_no_grace()).unwrap().report.tracking.unwrap();
    // Samples 6..=25 in view (20 of 31); one entry, one exit.
    assert!((t.targets[0].retention - 20.0 / 31.0).abs() < 1e-12, "{}", t.targets[0].retention);
    assert_eq!(t.targets[0].exits, 1);
}

fn servo_spec(k_v: f64, k_w: f64, noise: f64) -> ServoLogSpec {
    ServoLogSpec {
        steps: 400,
        dt_s: 0.05,
        e_v: Box::new(move |t| 0.8 * (-k_v * t).exp() * (1.0 + noise * (7.3 * t).sin())),
        e_w: Box::new(move |t| 0.3 * (-k_w * t).exp() * (1.0 + noise * (5.1 * t).cos())),
        gains: (k_v, k_w),
        features: Some(Box::new(move |t| {
            let d = 40.0 * (-k_v * t).exp();
            vec![[100.0 + d, 100.0, 100.0, 100.0], [200.0, 300.0 - d, 200.0, 300.0]]
        })),
        poses: Some(Box::new(|_| {
            let live = Pose {
                position: Vector3 { x: 1.0, y: 2.0, z: 3.01 },
                orientation: Quaternion::default(),
            };
            let desired = Pose {
                position: Vector3 { x: 1.0, y: 2.0, z: 3.0 },
                orientation: axis_angle([0.0, 0.0, 1.0], 0.002),
            };
            (live, desired)
        })),
    }
}

fn write_servo(name: &str, spec: &ServoLogSpec) -> TempPath {
    let path = tmp(name);
    let f = std::fs::File::create(&path).unwrap();
    write_servo_log(std::io::BufWriter::new(f), spec).unwrap();
    path
}

#[test]
fn servo_rates_of_a_known_exponential_are_within_one_percent() {
    let path = write_servo("servo_exact.mcap", &servo_spec(0.5, 1.2, 0.0));
    let a = analyze_file(&path, &AnalyzeOptions::default()).unwrap();
    assert!(a.report.tracking.is_none());
    assert!(a.report.missing.is_empty(), "{:?}", a.report.missing);
    let s = a.report.servo.unwrap();
    let v = &s.translation;
    assert!((v.rate_per_s.unwrap() / 0.5 - 1.0).abs() < 0.01, "{:?}", v.rate_per_s);
    assert!((s.rotation.rate_per_s.unwrap() / 1.2 - 1.0).abs() < 0.01);
    assert_eq!(v.gain_per_s, Some(0.5));
    assert_eq!(s.rotation.gain_per_s, Some(1.2));
    assert!(v.r_squared.unwrap() > 0.999_999);
    // Window: until ‖e‖ ≤ 1 % of 0.8, i.e. t = ln(100)/0.5 = 9.21 s → the 9.25 s sample.
    let [w0, w1] = v.fit_window_s.unwrap();
    assert!(w0 == 0.0 && (w1 - 9.25).abs() < 1e-9, "{w0} {w1}");
    // Settling to 5 %: ln(20)/k.
    assert!((v.settling_time_5pct_s.unwrap() - 20f64.ln() / 0.5).abs() <= 0.05);
    assert!((s.rotation.settling_time_1pct_s.unwrap() - 100f64.ln() / 1.2).abs() <= 0.05);
    // Pixel RMS: one feature off by d = 40 e^{−0.5 t} in u, the other in v → RMS = d.
    assert!((s.pixel_rms_initial_px.unwrap() - 40.0).abs() < 1e-9);
    assert!((s.pixel_rms_final_px.unwrap() - 40.0 * (-10.0f64).exp()).abs() < 1e-9);
    assert!((s.final_position_error_m.unwrap() - 0.01).abs() < 1e-9);
    assert!((s.final_rotation_error_rad.unwrap() - 0.002).abs() < 1e-9);
    assert!(s.converged);
}

#[test]
fn servo_rates_survive_bounded_noise() {
    let path = write_servo("servo_noisy.mcap", &servo_spec(0.7, 0.9, 0.02));
    let s = analyze_file(&path, &AnalyzeOptions::default()).unwrap().report.servo.unwrap();
    assert!((s.translation.rate_per_s.unwrap() / 0.7 - 1.0).abs() < 0.01);
    assert!((s.rotation.rate_per_s.unwrap() / 0.9 - 1.0).abs() < 0.01);
}

#[test]
fn a_servo_that_does_not_converge_is_said_so() {
    let mut spec = servo_spec(0.5, 1.2, 0.0);
    spec.e_v = Box::new(|_| 0.5);
    let path = write_servo("servo_stuck.mcap", &spec);
    let s = analyze_file(&path, &AnalyzeOptions::default()).unwrap().report.servo.unwrap();
    assert!(!s.converged);
    assert!(s.translation.rate_per_s.unwrap().abs() < 1e-9);
    assert_eq!(s.translation.settling_time_5pct_s, None);
}

#[test]
fn missing_channels_are_named() {
    let mut spec = three_seconds_out(None);
    spec.calibration = None;
    spec.mount = None;
    let path = write("no_calibration.mcap", &spec);
    let a = analyze_file(&path, &opts_no_grace()).unwrap();
    assert!(a.report.tracking.is_none());
    let text = a.report.missing.join("\n");
    assert!(text.contains("/camera/calibration"), "{text}");
    assert!(text.contains("--camera-fov-deg"), "{text}");
    assert!(text.contains("vehicle") && text.contains("camera"), "{text}");
    // With the camera given by options the scores come back, equal to the logged camera's.
    let mut o = opts_no_grace();
    o.mapping.camera_fov_rad = Some((PI / 3.0, PI / 3.0));
    o.mapping.camera_mount = Some(uavtrack_analyzer::mapping::CameraMount::Body);
    let t = analyze_file(&path, &o).unwrap().report.tracking.unwrap();
    assert!((t.targets[1].retention - 171.0 / 201.0).abs() < 1e-12);
}

#[test]
fn a_truncated_log_gives_a_clear_error_and_the_scores_of_what_was_read() {
    let path = write("three_out_full.mcap", &three_seconds_out(None));
    let bytes = std::fs::read(&path).unwrap();
    let cut = tmp("three_out_cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let a = analyze_file(&cut, &opts_no_grace()).unwrap();
    let e = a.report.read_error.as_deref().expect("a read error");
    assert!(e.contains("corrupt or truncated"), "{e}");
    assert!(!a.report.indexed);
}

#[test]
fn truth_between_sparse_poses_uses_the_interpolated_pose() {
    // Poses at 1 Hz only (x = 10 t, exactly linear), truth at 10 Hz, a target at x = 15.05 m
    // under a 90° nadir camera at 10 m: in view for t ∈ [0.505, 2.505] s, as with dense poses.
    use uavtrack_flightlog::{
        CameraCalibration, FrameTransform, FrameTransforms, PoseInFrame, TargetTruth, Targets,
        Timestamp, schema_json,
    };
    let path = tmp("sparse_poses.mcap");
    let mut w =
        mcap::Writer::new(std::io::BufWriter::new(std::fs::File::create(&path).unwrap())).unwrap();
    let ch = |w: &mut mcap::Writer<_>, topic: &str, name: &str, schema: String| {
        let s = w.add_schema(name, "jsonschema", schema.as_bytes()).unwrap();
        w.add_channel(s, topic, "json", &Default::default()).unwrap()
    };
    let pose_ch = ch(&mut w, "/vehicle/pose", "foxglove.PoseInFrame", schema_json::<PoseInFrame>());
    let tf_ch = ch(&mut w, "/tf", "foxglove.FrameTransforms", schema_json::<FrameTransforms>());
    let cal_ch = ch(
        &mut w,
        "/camera/calibration",
        "foxglove.CameraCalibration",
        schema_json::<CameraCalibration>(),
    );
    let truth_ch = ch(&mut w, "/targets/truth", "uavtrack.Targets", schema_json::<Targets>());
    let put = |w: &mut mcap::Writer<_>, c: u16, t_ns: u64, data: Vec<u8>| {
        let h = mcap::records::MessageHeader {
            channel_id: c,
            sequence: 0,
            log_time: t_ns,
            publish_time: t_ns,
        };
        w.write_to_known_channel(&h, &data).unwrap();
    };
    for k in 0..=30u64 {
        let t_ns = k * 100_000_000;
        let t = k as f64 * 0.1;
        if k % 10 == 0 {
            let pose =
                Pose { position: Vector3 { x: 10.0 * t, y: 0.0, z: 10.0 }, orientation: level() };
            put(
                &mut w,
                pose_ch,
                t_ns,
                serde_json::to_vec(&PoseInFrame { pose, ..Default::default() }).unwrap(),
            );
        }
        if k == 0 {
            let tf = FrameTransforms {
                transforms: vec![FrameTransform {
                    parent_frame_id: "vehicle".into(),
                    child_frame_id: "camera".into(),
                    rotation: camera_down(),
                    ..Default::default()
                }],
            };
            put(&mut w, tf_ch, t_ns, serde_json::to_vec(&tf).unwrap());
            put(
                &mut w,
                cal_ch,
                t_ns,
                serde_json::to_vec(&square_calibration(800, PI / 2.0)).unwrap(),
            );
        }
        let truth = Targets {
            timestamp: Timestamp::from_nanos(t_ns),
            frame_id: "world".into(),
            targets: vec![TargetTruth {
                id: 1,
                kind: "car".into(),
                valid: true,
                x_m: 15.05,
                ..Default::default()
            }],
        };
        put(&mut w, truth_ch, t_ns, serde_json::to_vec(&truth).unwrap());
    }
    w.finish().unwrap();
    drop(w);
    let t = analyze_file(&path, &opts_no_grace()).unwrap().report.tracking.unwrap();
    assert_eq!(t.samples, 31);
    assert!((t.targets[0].retention - 20.0 / 31.0).abs() < 1e-12, "{}", t.targets[0].retention);
    assert_eq!(t.unscored_samples, 0);
}
