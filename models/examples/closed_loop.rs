//! The demo: closed-loop tracking of synthetic targets with the pure-Rust models,
//! gimbaled and fixed camera, walkers / bikers / cars, and the scores.
//!
//! `cargo run --release -p uavtrack-models --example closed_loop [duration_s]`

use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::sim::{ClosedLoopSettings, ScoreOptions, run, score};
use uavtrack_models::tracking::targets::{
    GroupSettings, GroupTargets, SyntheticKind, SyntheticSettings, SyntheticTargets, TargetSource,
};

fn main() {
    let duration_s: f64 = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(120.0);
    println!(
        "{:<10} {:<8} {:>4} {:>12} {:>13} {:>10} {:>10} {:>8} {:>8}",
        "camera",
        "targets",
        "n",
        "all-in-view",
        "min retention",
        "mean z m",
        "min z m",
        "ratio",
        "wall s"
    );
    for (mount, name) in [(CameraMount::Gimbaled, "gimbaled"), (CameraMount::FIXED_NADIR, "fixed")]
    {
        for kind in [SyntheticKind::Walk, SyntheticKind::Bike, SyntheticKind::Car] {
            let mut s = ClosedLoopSettings { duration_s, ..ClosedLoopSettings::default() };
            s.tracker.camera.mount = mount;
            // Walkers spread over ~40 m (roaming within 20 m of the start); bikers and
            // cars as groups 30 m across that maneuver together (independent fast
            // targets scatter over hundreds of metres within a minute).
            let mut src: Box<dyn TargetSource> = if kind == SyntheticKind::Walk {
                let s = SyntheticSettings {
                    count: 5,
                    kind,
                    roam_radius_m: Some(20.0),
                    ..SyntheticSettings::default()
                };
                Box::new(SyntheticTargets::new(s, 42).expect("valid target settings"))
            } else {
                Box::new(
                    GroupTargets::new(GroupSettings::of(kind, 5, 30.0), 42)
                        .expect("valid group settings"),
                )
            };
            let t0 = std::time::Instant::now();
            let result = match run(&s, src.as_mut()) {
                Ok(r) => r,
                Err(e) => {
                    eprintln!("{name} {kind:?}: {e}");
                    continue;
                }
            };
            let wall = t0.elapsed().as_secs_f64();
            let sc = score(
                &result,
                &ScoreOptions {
                    from_s: 10.0,
                    z_floor_m: s.tracker.reference.z_min_m,
                    ..ScoreOptions::default()
                },
            );
            println!(
                "{:<10} {:<8} {:>4} {:>11.1}% {:>12.1}% {:>10.1} {:>10.1} {:>8.2} {:>8.2}",
                name,
                format!("{kind:?}").to_lowercase(),
                5,
                100.0 * sc.all_in_view_frac,
                100.0 * sc.min_retention,
                sc.mean_altitude_m,
                sc.mean_min_altitude_m,
                sc.altitude_ratio,
                wall
            );
        }
    }
}
