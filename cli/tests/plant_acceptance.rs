//! Acceptance of the rigid-body plant with light Dryden turbulence (issue 13), measured
//! the way a user measures it: `uavtrack simulate` through the FMUs (`cargo xtask fmu`),
//! then `uavtrack analyze --json --from 10 --grace 2` on the log.
//!
//! - the built-in tracking scenarios (rigid body + light turbulence are their defaults):
//!   all in view ≥ 0.95 gimbaled, ≥ 0.85 fixed, ≥ 0.95 for the rogue scenario's tracked set;
//! - the DUT roundabout's 16 longest-present walkers (`../shared/data`, not
//!   redistributable: skipped with the reason when absent), gimbaled camera: mean
//!   retention ≥ 0.95; the fixed camera's is printed (no bound: see docs/tracking.md).

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Simulates `scenario` with `sets` and returns the analyzer's `tracking` object.
fn simulate_and_analyze(
    dir: &Path,
    name: &str,
    scenario: &str,
    sets: &[String],
) -> serde_json::Value {
    let out = dir.join(format!("{name}.mcap"));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_uavtrack"));
    cmd.arg("simulate").arg(scenario).arg("--out").arg(&out).current_dir(root());
    for s in sets {
        cmd.arg("--set").arg(s);
    }
    let run = cmd.output().unwrap();
    assert!(
        run.status.success(),
        "uavtrack simulate {scenario} failed (the FMUs come from `cargo xtask fmu`):\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let a = Command::new(env!("CARGO_BIN_EXE_uavtrack"))
        .args(["analyze", "--json", "--from", "10", "--grace", "2"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    v["tracking"].clone()
}

fn frac(t: &serde_json::Value, key: &str) -> f64 {
    t[key].as_f64().unwrap_or_else(|| panic!("no {key} in {t}"))
}

#[test]
fn builtins_on_the_rigid_body_in_light_turbulence() {
    let tmp = tempfile::tempdir().unwrap();
    for (scenario, bound) in
        [("tracking-gimbaled", 0.95), ("tracking-fixed", 0.85), ("tracking-rogue", 0.95)]
    {
        let t = simulate_and_analyze(tmp.path(), scenario, scenario, &[]);
        let all = frac(&t, "all_in_view_fraction");
        println!(
            "{scenario}: all in view {all:.3}, mean retention {:.3}",
            frac(&t, "mean_retention")
        );
        assert!(all >= bound, "{scenario}: all in view {all:.3} < {bound}");
    }
}

#[test]
fn dut_roundabout_walkers_both_cameras() {
    let Some(csv) = uavtrack_fixtures::shared("targets/dut_roundabout_07_peds_cars.csv") else {
        return;
    };
    // The 16 walkers present longest in the 26 s recording (cars left out).
    let ids = "12,13,14,15,16,24,25,26,29,30,31,32,33,34,35,36";
    let tmp = tempfile::tempdir().unwrap();
    for camera in ["gimbaled", "fixed"] {
        let sets = [
            format!("camera={camera}"),
            "targets.source=csv".to_string(),
            format!("targets.path={}", csv.display()),
            format!("targets.ids={ids}"),
            "targets.count=16".to_string(),
            "duration_s=25".to_string(),
        ];
        let t = simulate_and_analyze(tmp.path(), camera, "tracking-gimbaled", &sets);
        let mean = frac(&t, "mean_retention");
        println!(
            "DUT walkers, {camera}: mean retention {mean:.3}, min {:.3}, all in view {:.3}",
            frac(&t, "min_retention"),
            frac(&t, "all_in_view_fraction")
        );
        if camera == "gimbaled" {
            assert!(mean >= 0.95, "DUT walkers, gimbaled: mean retention {mean:.3} < 0.95");
        }
    }
}
