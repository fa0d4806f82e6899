//! The FMI call fuzzer (`uavtrack_fmu_check::fuzz`) on every FMU of the registry, FMI 3.0
//! and 2.0, each in a child process (`fmu-check --fuzz-child`): a crash, an abort or a
//! hang is a failure naming the FMU, the seed and the calls of the sequence it died in.
//!
//! `FMI_FUZZ_CALLS` (default 100000: about 8,300 per FMU and version) and `FMI_FUZZ_SEED`
//! (default 17) change the run, `FMI_FUZZ_TIMEOUT_S` (default 60) the time a child may
//! take before it counts as hung; the summary (calls, statuses seen) is printed.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use uavtrack_fmu_check::fuzz::Summary;

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

struct Job {
    label: String,
    fmu: PathBuf,
    seed: u64,
    log: PathBuf,
}

/// Runs one child; Ok(summary) or the failure text.
fn run(job: &Job, calls: u64) -> Result<Summary, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fmu-check"))
        .arg("--fuzz-child")
        .arg(&job.fmu)
        .arg(job.seed.to_string())
        .arg(calls.to_string())
        .arg(&job.log)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start fmu-check: {e}"))?;
    let t0 = Instant::now();
    let limit = Duration::from_secs(env_u64("FMI_FUZZ_TIMEOUT_S", 60));
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break Some(s);
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut out = String::new();
    let mut err = String::new();
    child.stdout.take().map(|mut o| o.read_to_string(&mut out));
    child.stderr.take().map(|mut e| e.read_to_string(&mut err));
    let calls_of = || {
        let s = std::fs::read_to_string(&job.log).unwrap_or_default();
        let lines: Vec<&str> = s.lines().collect();
        lines[lines.len().saturating_sub(60)..].join("\n")
    };
    let summary: Option<Summary> = out.lines().last().and_then(|l| serde_json::from_str(l).ok());
    match (status, summary) {
        (Some(s), Some(sum)) if s.success() => Ok(sum),
        (Some(s), Some(sum)) => Err(format!(
            "{}: seed {}: {s}: violations:\n  {}\ncalls of the sequence:\n{}",
            job.label,
            job.seed,
            sum.failures.join("\n  "),
            calls_of()
        )),
        (status, _) => Err(format!(
            "{}: seed {}: the child {} (crash or abort inside the FMU)\nstderr: {}\nthe sequence it died in:\n{}",
            job.label,
            job.seed,
            status.map_or_else(|| "hung and was killed".to_string(), |s| format!("ended with {s}")),
            err.trim(),
            calls_of()
        )),
    }
}

#[test]
fn fmi_call_fuzzer_on_every_fmu() {
    let total = env_u64("FMI_FUZZ_CALLS", 100_000);
    let seed = env_u64("FMI_FUZZ_SEED", 17);
    let dir = tempfile::tempdir().unwrap();
    let mut jobs = Vec::new();
    for (i, f) in uavtrack_fixtures::fmus().iter().enumerate() {
        for v in [3, 2] {
            let fmu = PathBuf::from(format!(
                "{}/../../target/fmu/fmi{v}/{}.fmu",
                env!("CARGO_MANIFEST_DIR"),
                f.identifier
            ));
            assert!(fmu.is_file(), "{} is missing: run `cargo xtask fmu` first", fmu.display());
            jobs.push(Job {
                label: format!("{} FMI {v}", f.identifier),
                fmu,
                seed: seed.wrapping_mul(1000).wrapping_add((i * 10 + v) as u64),
                log: dir.path().join(format!("{}-{v}.calls", f.identifier)),
            });
        }
    }
    let per = total.div_ceil(jobs.len() as u64);
    // Two children at a time.
    let results: Vec<(String, Result<Summary, String>)> = std::thread::scope(|s| {
        let chunks: Vec<&[Job]> = jobs.chunks(jobs.len().div_ceil(2)).collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|c| {
                s.spawn(move || {
                    c.iter().map(|j| (j.label.clone(), run(j, per))).collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let mut calls = 0;
    let mut statuses: BTreeMap<String, u64> = BTreeMap::new();
    let mut failures = Vec::new();
    for (label, r) in &results {
        match r {
            Ok(s) => {
                calls += s.calls;
                for (k, v) in &s.statuses {
                    *statuses.entry(k.clone()).or_default() += v;
                }
                println!(
                    "{label}: {} calls in {} sequences ({} replayed), statuses {:?}",
                    s.calls, s.sequences, s.replayed, s.statuses
                );
            }
            Err(e) => failures.push(e.clone()),
        }
    }
    println!(
        "fuzzer: seed {seed}, {calls} FMI calls, statuses {statuses:?}, {} failing",
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    assert!(calls >= total, "{calls} calls, fewer than {total}");
    // Both legal and refused calls were made.
    assert!(
        statuses.get("OK").is_some_and(|&n| n > 0) && statuses.get("Error").is_some_and(|&n| n > 0)
    );
}
