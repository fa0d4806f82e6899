//! Noise-robust target estimation, through the FMUs and the analyzer (needs the FMUs:
//! `cargo xtask fmu`): walkers measured with 0.3 m noise and 5 % dropouts, fixed camera
//! (`tracking-fixed`, 120 s, the built-ins' world: rigid-body plant, light turbulence),
//! scored from 10 s with 2 s grace — issue 13's acceptance.
//!
//! - With the tracker told the noise (`targets.noise_m=0.3`: its Kalman filter runs and the
//!   fixed camera's noise margin `fixed_noise_buffer_gain · meas_noise_m` = 1.8 m is added to
//!   the 4 m buffer) every seed of 1–3 keeps all walkers in view at least 90 % of the time
//!   (measured 0.994 / 0.990 / 0.942; 0.942–0.994 over seeds 1–5).
//! - The same measurements with the finite differences (`targets.noise_sigma_m=0.3`, the
//!   tracker's `meas_noise_m` left at 0) and the same 5.8 m buffer set by hand score at
//!   least 0.05 lower on the mean (measured 0.825 / 0.901 / 0.865): the filter, not only the
//!   margin, carries the result.

use std::path::Path;
use std::process::Command;

/// `tracking_all_in_view_fraction` of every run of a sweep over seeds 1–3 with `sets`.
fn all_in_view(sets: &[&str]) -> Vec<f64> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let tmp = tempfile::tempdir().unwrap();
    let mut args = vec![
        "sweep",
        "tracking-fixed",
        "--out",
        tmp.path().to_str().unwrap(),
        "--grid",
        "seed=1:3:1",
        "--from",
        "10",
        "--grace",
        "2",
        "--no-plots",
        "-j",
        "2",
    ];
    for s in sets {
        args.extend(["--set", s]);
    }
    let out = Command::new(env!("CARGO_BIN_EXE_uavtrack"))
        .args(&args)
        .current_dir(root)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "uavtrack sweep failed (FMUs come from `cargo xtask fmu`):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = std::fs::read_to_string(tmp.path().join("runs.csv")).unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "tracking_all_in_view_fraction").unwrap();
    let status = header.iter().position(|h| *h == "status").unwrap();
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f[status], "ok", "{l}");
            f[col].parse().unwrap()
        })
        .collect()
}

#[test]
fn the_filter_keeps_noisy_walkers_in_view_of_the_fixed_camera() {
    let filtered = all_in_view(&["targets.noise_m=0.3", "targets.dropout=0.05"]);
    let differences = all_in_view(&[
        "targets.noise_sigma_m=0.3",
        "targets.dropout_prob=0.05",
        "tracker.buffer_m=5.8",
    ]);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    eprintln!("all in view: filter {filtered:?}, finite differences {differences:?}");
    assert_eq!(filtered.len(), 3);
    assert!(filtered.iter().all(|f| *f >= 0.90), "{filtered:?}");
    assert!(mean(&filtered) >= mean(&differences) + 0.05, "{filtered:?} vs {differences:?}");
}
