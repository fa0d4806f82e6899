//! The two implementations of the tracking scores on the same run:
//! `uavtrack_models::tracking::sim::score` (the pure-Rust closed loop's, used by the
//! models' tests and example) and the analyzer's (what `uavtrack analyze` reports).
//!
//! A closed loop is flown with `uavtrack_models::tracking::sim::run`, its samples are
//! written as a log with `testlog` (vehicle pose, camera mount and calibration, target
//! truth), and both scorers see the same samples, window and grace. They implement the
//! in-view test independently (normalized image coordinates against tan(fov/2) there,
//! pixels against the image bounds here), so a target within rounding (~1e-13) of an
//! image edge could flip: tolerance one sample per fraction (1/N). The altitudes are
//! means of the same numbers: relative tolerance 1e-9.

use tempfile::TempPath;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_flightlog::Quaternion;
use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::sim::{
    ClosedLoopResult, ClosedLoopSettings, ScoreOptions, run, score,
};
use uavtrack_models::tracking::targets::{SyntheticSettings, SyntheticTargets};
use uavtrack_testlog::{
    TestTarget, TrackingLogSpec, axis_angle, camera_down, quat_mul, square_calibration,
    write_tracking_log,
};

/// Samples every 0.1 s (every 10th plant step).
const RECORD_EVERY: usize = 10;
const DT_S: f64 = 0.01 * RECORD_EVERY as f64;

fn fly(mount: CameraMount) -> ClosedLoopResult {
    let mut settings = ClosedLoopSettings {
        duration_s: 30.0,
        record_every: RECORD_EVERY,
        ..ClosedLoopSettings::default()
    };
    settings.tracker.camera.mount = mount;
    // The paper's zero buffer: targets ride the image edges, so in view is decided
    // near the edge often (some samples out).
    settings.tracker.reference.buffer_m = 0.0;
    let walkers = SyntheticSettings {
        count: 5,
        spread_m: 40.0,
        roam_radius_m: Some(20.0),
        ..SyntheticSettings::default()
    };
    let mut targets = SyntheticTargets::new(walkers, 42).unwrap();
    run(&settings, &mut targets).unwrap()
}

/// R_y(θ) R_x(φ) as a quaternion.
fn attitude(roll_rad: f64, pitch_rad: f64) -> Quaternion {
    quat_mul(axis_angle([0.0, 1.0, 0.0], pitch_rad), axis_angle([1.0, 0.0, 0.0], roll_rad))
}

/// The run as a log. testlog writes one constant vehicle→camera mount, so a gimbaled
/// camera (which cancels roll and pitch) is written as a level vehicle: in view
/// depends only on the camera's pose, which is then exact.
fn write_log(r: &ClosedLoopResult, name: &str) -> TempPath {
    let gimbaled = r.camera.mount.is_gimbaled();
    let poses: Vec<([f64; 3], Quaternion)> = r
        .samples
        .iter()
        .map(|s| {
            let v = &s.vehicle;
            let q = if gimbaled { attitude(0.0, 0.0) } else { attitude(v.roll_rad, v.pitch_rad) };
            (v.pos_m, q)
        })
        .collect();
    let index = |t: f64, len: usize| ((t / DT_S).round().max(0.0) as usize).min(len - 1);
    let slots = r.samples[0].targets.len();
    let targets = (0..slots)
        .map(|slot| {
            let track: Vec<Option<[f64; 3]>> = r
                .samples
                .iter()
                .map(|s| {
                    let t = &s.targets[slot];
                    t.valid.then_some([t.pos_m[0], t.pos_m[1], 0.0])
                })
                .collect();
            TestTarget {
                id: i64::from(r.samples[0].targets[slot].id),
                kind: "walk".into(),
                pos: Box::new(move |t| track[index(t, track.len())]),
            }
        })
        .collect();
    assert!((r.camera.fov_x_rad - r.camera.fov_y_rad).abs() < 1e-15, "square field of view");
    let spec = TrackingLogSpec {
        steps: r.samples.len() as u64 - 1,
        dt_s: DT_S,
        vehicle: Box::new(move |t| poses[index(t, poses.len())]),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(1000, r.camera.fov_x_rad)),
        targets,
        rejected: None,
        compression: Some(mcap::Compression::Zstd),
    };
    // A file of its own (removed when dropped): suite runs in one target directory never
    // share it.
    let path = tempfile::Builder::new()
        .prefix("")
        .suffix(&format!("-{name}"))
        .tempfile_in(env!("CARGO_TARGET_TMPDIR"))
        .unwrap()
        .into_temp_path();
    let f = std::fs::File::create(&path).unwrap();
    write_tracking_log(std::io::BufWriter::new(f), &spec).unwrap();
    path
}

fn compare(mount: CameraMount, name: &str) {
    let (from_s, grace_s, floor_m) = (10.0, 2.0, 10.0);
    let r = fly(mount);
    let ours = score(&r, &ScoreOptions { from_s, grace_s, exclude: vec![], z_floor_m: floor_m });
    let path = write_log(&r, name);
    let opts = AnalyzeOptions {
        from_s,
        grace_s,
        margin_px: 0.0,
        altitude_floor_m: floor_m,
        ..AnalyzeOptions::default()
    };
    let theirs = analyze_file(&path, &opts).unwrap().report.tracking.expect("tracking scores");
    println!(
        "{name}: all in view {:.4} / {:.4}, mean retention {:.4} / {:.4}, mean z {:.3} / {:.3} m, geometric min {:.3} / {:.3} m",
        ours.all_in_view_frac,
        theirs.all_in_view_fraction.unwrap(),
        ours.mean_retention,
        theirs.mean_retention.unwrap(),
        ours.mean_altitude_m,
        theirs.altitude_m.mean.unwrap(),
        ours.mean_min_altitude_m,
        theirs.geometric_min_altitude_m.mean.unwrap(),
    );
    assert_eq!(ours.samples as u64, theirs.samples, "scored samples");
    let one_sample = 1.0 / ours.samples as f64 + 1e-12;
    let close =
        |a: f64, b: f64, what: &str| assert!((a - b).abs() <= one_sample, "{what}: {a} vs {b}");
    close(ours.all_in_view_frac, theirs.all_in_view_fraction.unwrap(), "all in view");
    close(ours.all_in_view_frac, theirs.all_in_view_fraction_all_valid.unwrap(), "all valid");
    close(ours.mean_retention, theirs.mean_retention.unwrap(), "mean retention");
    close(ours.min_retention, theirs.min_retention.unwrap(), "min retention");
    assert_eq!(ours.retention.len(), theirs.targets.len());
    for ((id, ret), t) in ours.retention.iter().zip(&theirs.targets) {
        assert_eq!(i64::from(*id), t.id);
        close(*ret, t.retention, &format!("retention of {id}"));
    }
    let rel = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() <= 1e-9 * b.abs(), "{what}: {a} vs {b}");
    };
    rel(ours.mean_altitude_m, theirs.altitude_m.mean.unwrap(), "mean altitude");
    rel(ours.max_altitude_m, theirs.altitude_m.max.unwrap(), "max altitude");
    rel(ours.mean_min_altitude_m, theirs.geometric_min_altitude_m.mean.unwrap(), "geometric min");
    rel(ours.altitude_ratio, theirs.altitude_ratio_of_means.unwrap(), "altitude ratio");
    // The run is a real test of the in-view rule: with the zero buffer targets ride the
    // image edges, so each is in view for part of the run only (both branches taken).
    assert_eq!(ours.samples, 201);
    assert!(ours.all_in_view_frac < 0.99, "{ours:?}");
    assert!(ours.min_retention < 0.99 && ours.mean_retention > 0.3, "{ours:?}");
}

#[test]
fn sim_score_equals_the_analyzer_gimbaled() {
    compare(CameraMount::Gimbaled, "gimbaled.mcap");
}

#[test]
fn sim_score_equals_the_analyzer_fixed_camera() {
    compare(CameraMount::FIXED_NADIR, "fixed.mcap");
}
