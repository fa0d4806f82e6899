//! `cargo xtask demo [--out DIR]`: the README's main job.
//!
//! 1. builds every FMU (`cargo xtask fmu`) and the `uavtrack` command line (`--timings`:
//!    with cargo's build-time reports in `target/cargo-timings/`),
//! 2. runs the built-in scenarios `tracking-gimbaled`, `tracking-fixed` and
//!    `servo-uncalibrated` through the FMUs with `uavtrack simulate` (FMI 3.0), one MCAP
//!    flight log each,
//! 3. scores them with `uavtrack analyze` (table printed, JSON/CSV and plots written).
//!
//! Everything goes to `target/demo/` unless `--out` says otherwise; the folder is named at
//! the start and at the end.
//!
//! Profile: the dev profile of this workspace (see `docs/build.md`), the same artifacts the
//! test suite builds, so a newcomer who runs both commands compiles once. A 120 s tracking run takes a few seconds in that profile.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};

/// The scenarios of the demo, in order.
pub const SCENARIOS: &[&str] = &["tracking-gimbaled", "tracking-fixed", "servo-uncalibrated"];

fn run(cmd: &mut Command, what: &str) -> Result<()> {
    let status = cmd.status().with_context(|| format!("starting {what}"))?;
    if !status.success() {
        bail!("{what} failed ({status})");
    }
    Ok(())
}

/// Runs the demo (see the module docs).
///
/// # Errors
/// A build or a run that fails.
pub fn demo(root: &Path, target_dir: &Path, out: Option<PathBuf>, timings: bool) -> Result<()> {
    let started = Instant::now();
    let out = out.unwrap_or_else(|| target_dir.join("demo"));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    // Printed paths are absolute and normalized (no `xtask/..`).
    let out = std::fs::canonicalize(&out).unwrap_or(out);
    println!("uavtrack demo: logs, reports and plots go to {}", out.display());

    crate::build_fmus(false, timings)?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(
        // Exactly the build of tests/conftest.py (no `-p`: the features are unified over the
        // workspace), so the demo after the tests, or the tests after the demo, rebuild nothing.
        Command::new(&cargo)
            .current_dir(root)
            .args(["build", "--locked", "--bin", "uavtrack", "--bin", "fmu-master"])
            .args(timings.then_some("--timings")),
        "cargo build of uavtrack",
    )?;
    let uavtrack = target_dir.join("debug").join("uavtrack");
    let fmu_dir = target_dir.join("fmu");
    let built = started.elapsed().as_secs_f64();

    let mut logs = Vec::new();
    for name in SCENARIOS {
        let log = out.join(format!("{name}.mcap"));
        println!("\n== {name}: simulating through the FMUs -> {}", log.display());
        run(
            Command::new(&uavtrack)
                .arg("simulate")
                .arg(name)
                .arg("--out")
                .arg(&log)
                .arg("--fmu-dir")
                .arg(&fmu_dir),
            &format!("uavtrack simulate {name}"),
        )?;
        logs.push(log);
    }

    // Tracking runs are scored from t = 10 s (the initial climb from 20 m is not the
    // controller's steady behaviour); the servo run from its start (its decay is the score).
    let plots = out.join("plots");
    let (tracking, servo): (Vec<&PathBuf>, Vec<&PathBuf>) =
        logs.iter().partition(|l| l.to_string_lossy().contains("tracking-"));
    let mut summary = String::new();
    for (what, group, from) in [("tracking", &tracking, "10"), ("servo", &servo, "0")] {
        // Each group asks for its own score only, so a servo log is never reported as
        // lacking tracking truth (and the command fails if the score cannot be computed).
        let require = if what == "tracking" { "--tracking" } else { "--servo" };
        println!("\n== {what} scores (uavtrack analyze --from {from} {require})");
        run(
            Command::new(&uavtrack)
                .arg("analyze")
                .args(group.iter())
                .args(["--from", from, require, "--plots"])
                .arg(&plots)
                .arg("--csv")
                .arg(out.join(format!("{what}-scores.csv"))),
            "uavtrack analyze",
        )?;
        let json = Command::new(&uavtrack)
            .arg("analyze")
            .args(group.iter())
            .args(["--from", from, "--json", require])
            .output()
            .context("starting uavtrack analyze --json")?;
        if !json.status.success() {
            bail!("uavtrack analyze --json failed: {}", String::from_utf8_lossy(&json.stderr));
        }
        std::fs::write(out.join(format!("{what}-scores.json")), &json.stdout)?;
        let reports: serde_json::Value = serde_json::from_slice(&json.stdout)
            .context("parsing the JSON report of uavtrack analyze")?;
        summary.push_str(&crate::summary::explain(what, &reports));
    }
    println!("\n== What the numbers mean\n{summary}");

    println!(
        "\nDone in {:.0} s ({:.0} s building, {:.0} s simulating and scoring).\n\
         Logs: {}/*.mcap (open them in Foxglove: File > Open local file)\n\
         Scores: {}/{{tracking,servo}}-scores.{{csv,json}}; plots: {}",
        started.elapsed().as_secs_f64(),
        built,
        started.elapsed().as_secs_f64() - built,
        out.display(),
        out.display(),
        plots.display()
    );
    Ok(())
}
