//! Running a sweep: every grid point of one shard simulated through the FMUs (the same
//! master and recorder as `uavtrack simulate`), its log scored by the analyzer (the same code
//! as `uavtrack analyze`), one row per run.
//!
//! Runs are independent: each has its own FMU instances, its own log file and its own
//! analysis, so they run on a pool of worker threads (`jobs`) in any order and the table is
//! still sorted by run index. A run that fails (bad value for a key, an FMU error) is a row
//! with the error in `status`; the other runs go on.
//!
//! Determinism: a row depends only on the base scenario, the grid point and the analysis
//! options — not on the shard layout, the number of workers or the machine — so the rows of
//! the shards of a grid, merged, are byte-identical to the table one machine writes. Wall
//! times are reported on the terminal, not in the table, for that reason.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use uavtrack_master::{Scenario, SimOptions};

use super::grid::{Grid, GridPoint, Shard};
use uavtrack_analyzer::analyze::report::Report;
use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::table::{Column, ColumnType, Table, TableError};
use uavtrack_recorder::{McapRecorder, RecorderOptions};

/// What a sweep runs.
#[derive(Debug, Clone)]
pub struct SweepSpec {
    /// The base scenario (after the sweep's own `--set`s).
    pub base: Scenario,
    /// The grid.
    pub grid: Grid,
    /// The slice of the grid to run.
    pub shard: Shard,
    /// Worker threads (≥ 1).
    pub jobs: usize,
    /// Where the FMUs are.
    pub sim: SimOptions,
    /// How each log is scored.
    pub analyze: AnalyzeOptions,
    /// Folder for the run logs (`run-<index>.mcap`).
    pub log_dir: PathBuf,
    /// Keep the logs (otherwise each is deleted once scored).
    pub keep_logs: bool,
}

/// The result of one run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The grid point.
    pub point: GridPoint,
    /// The analysis (`None` when the run failed).
    pub report: Option<Report>,
    /// `"ok"` or the error (one line).
    pub status: String,
    /// Wall time of simulation + analysis, s (not written to the table).
    pub wall_s: f64,
    /// Simulated time, s.
    pub simulated_s: f64,
}

/// Name of a run's log file.
#[must_use]
pub fn log_name(run: u64) -> String {
    format!("run-{run:06}.mcap")
}

/// Why one run of a sweep failed: the scenario, the recorder, the master or the analysis.
#[derive(Debug, thiserror::Error)]
enum RunError {
    #[error(transparent)]
    Scenario(#[from] uavtrack_master::ScenarioError),
    #[error(transparent)]
    Record(#[from] uavtrack_recorder::RecordError),
    #[error(transparent)]
    Master(#[from] uavtrack_master::MasterError),
    #[error(transparent)]
    Analyze(#[from] uavtrack_analyzer::analyze::AnalyzeError),
}

/// Why a sweep table could not be merged or read back.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct TableFileError(String);

/// `error: ` and the error with its causes, `: `-separated, on one line.
fn one_line(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = format!("error: {e}");
    let mut cause = e.source();
    while let Some(c) = cause {
        text.push_str(&format!(": {c}"));
        cause = c.source();
    }
    text.replace(['\n', '\r'], " | ")
}

fn run_one(spec: &SweepSpec, point: &GridPoint) -> RunResult {
    let started = Instant::now();
    let log = spec.log_dir.join(log_name(point.run));
    let outcome = (|| -> Result<(Report, f64), RunError> {
        let mut scenario = spec.base.clone();
        for (k, v) in &point.settings {
            scenario.set(k, v)?;
        }
        scenario.validate()?;
        let mut recorder = McapRecorder::create(&log, RecorderOptions::default())?;
        let summary = uavtrack_master::run(&scenario, &spec.sim, &mut recorder, &mut |_| {})?;
        drop(recorder);
        let analysis = analyze_file(&log, &spec.analyze)?;
        let mut report = analysis.report;
        // The table names the log relative to the sweep folder, so it does not depend on
        // where the sweep ran.
        report.file =
            if spec.keep_logs { format!("logs/{}", log_name(point.run)) } else { String::new() };
        Ok((report, summary.stop_time_s))
    })();
    if !spec.keep_logs {
        let _ = std::fs::remove_file(&log);
    }
    let wall_s = started.elapsed().as_secs_f64();
    match outcome {
        Ok((report, simulated_s)) => RunResult {
            point: point.clone(),
            report: Some(report),
            status: "ok".into(),
            wall_s,
            simulated_s,
        },
        Err(e) => RunResult {
            point: point.clone(),
            report: None,
            status: one_line(&e),
            wall_s,
            simulated_s: 0.0,
        },
    }
}

/// Runs every point of the spec's shard on `spec.jobs` threads; `on_done` is called (from
/// the worker threads) after each run. Returns the results sorted by run index.
///
/// # Errors
/// The log folder cannot be created.
pub fn run_sweep(
    spec: &SweepSpec,
    on_done: &(dyn Fn(&RunResult) + Sync),
) -> std::io::Result<Vec<RunResult>> {
    std::fs::create_dir_all(&spec.log_dir)?;
    let points: Vec<GridPoint> = spec.grid.shard(spec.shard).collect();
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::with_capacity(points.len()));
    std::thread::scope(|s| {
        for _ in 0..spec.jobs.max(1).min(points.len().max(1)) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(point) = points.get(i) else { break };
                    // A panic in one run (a bug) must not take the sweep down.
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        run_one(spec, point)
                    }))
                    .unwrap_or_else(|_| RunResult {
                        point: point.clone(),
                        report: None,
                        status: "error: internal error (panic) in this run".into(),
                        wall_s: 0.0,
                        simulated_s: 0.0,
                    });
                    on_done(&r);
                    results.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push(r);
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_else(std::sync::PoisonError::into_inner);
    results.sort_by_key(|r| r.point.run);
    Ok(results)
}

/// Name of the table column of a grid key (`tracker.fov_deg` → `tracker.fov_deg`; kept as
/// given so the table reads like the command line).
#[must_use]
pub fn key_column(key: &str) -> String {
    key.to_owned()
}

/// The sweep table: `run`, `grid_runs`, `scenario`, one column per grid key (the values as
/// given, strings), `status`, then the analyzer's per-run columns (`uavtrack analyze --csv`),
/// with `file` renamed `log`.
///
/// # Errors
/// A grid key named like one of the other columns.
pub fn sweep_table(
    base: &Scenario,
    grid: &Grid,
    results: &[RunResult],
) -> Result<Table, TableError> {
    let reports: Vec<Report> = results
        .iter()
        .map(|r| r.report.clone().unwrap_or_else(|| Report::empty(String::new(), None)))
        .collect();
    let mut metrics = uavtrack_analyzer::table::runs_table(&reports)?;
    metrics.rename("file", "log")?;
    let mut cols = vec![
        Column::required("run", results.iter().map(|r| r.point.run).collect::<Vec<u64>>()),
        Column::required("grid_runs", vec![grid.len(); results.len()]),
        Column::required("scenario", vec![base.name.clone(); results.len()]),
    ];
    for (a, axis) in grid.axes.iter().enumerate() {
        let v: Vec<String> = results.iter().map(|r| r.point.settings[a].1.clone()).collect();
        cols.push(Column::required(key_column(&axis.key), v));
    }
    cols.push(Column::required(
        "status",
        results.iter().map(|r| r.status.clone()).collect::<Vec<_>>(),
    ));
    cols.extend(metrics.into_columns());
    Table::new(cols)
}

/// Type and nullability of a column of a sweep table, by name: `run` and `grid_runs` are
/// required `u64`, the analyzer's columns as in [`uavtrack_analyzer::table::runs_table`] (`file` is
/// `log`), everything else (scenario, grid keys, status) a required string.
#[must_use]
pub fn sweep_column_type(name: &str) -> (ColumnType, bool) {
    if name == "run" || name == "grid_runs" {
        return (ColumnType::U64, false);
    }
    let metrics =
        uavtrack_analyzer::table::runs_table(&[]).expect("the empty table is well formed");
    let name = if name == "log" { "file" } else { name };
    metrics.column(name).map_or((ColumnType::Str, false), |c| (c.values.column_type(), c.nullable))
}

/// File name of a shard's table: `runs.csv` for the whole grid, `runs-shard-K-of-N.csv`
/// otherwise (extension per format).
#[must_use]
pub fn table_name(shard: Shard, ext: &str) -> String {
    if shard == Shard::ALL {
        format!("runs.{ext}")
    } else {
        format!("runs-shard-{}-of-{}.{ext}", shard.index, shard.count)
    }
}

/// Merges per-shard CSV tables (as written by `uavtrack sweep`) into one, sorted by run.
///
/// Lines are kept byte for byte, so the merge of the shards of a grid equals the table one
/// machine would write. Checks: identical headers, no run twice, and reports the runs that
/// are missing from `grid_runs` (a shard not run yet or lost).
///
/// # Errors
/// Unreadable files, different headers, a run in two files, or rows without a run index.
pub fn merge_csv(paths: &[PathBuf]) -> Result<(String, Vec<u64>), TableFileError> {
    macro_rules! bail {
        ($($t:tt)*) => { return Err(TableFileError(format!($($t)*))) };
    }
    let mut header: Option<String> = None;
    let mut rows: Vec<(u64, String, String)> = Vec::new();
    let mut grid_runs: Option<u64> = None;
    for p in paths {
        let text =
            uavtrack_io::read_to_string(p, "sweep table", uavtrack_io::limits::SWEEP_TABLE_BYTES)
                .map_err(|e| TableFileError(e.to_string()))?;
        let mut lines = text.lines();
        let Some(h) = lines.next() else { bail!("{} is empty", p.display()) };
        match &header {
            None => header = Some(h.to_owned()),
            Some(prev) if prev != h => {
                bail!("{} has different columns than {}", p.display(), paths[0].display())
            }
            Some(_) => {}
        }
        let cols: Vec<&str> = h.split(',').collect();
        if cols.first() != Some(&"run") || cols.get(1) != Some(&"grid_runs") {
            bail!("{} is not a sweep table (its first columns are not run,grid_runs)", p.display());
        }
        for (n, line) in lines.enumerate() {
            if line.is_empty() {
                continue;
            }
            let mut f = line.splitn(3, ',');
            let Some(run) = f.next().and_then(|v| v.parse::<u64>().ok()) else {
                bail!("{} line {}: no run index", p.display(), n + 2)
            };
            let Some(g) = f.next().and_then(|v| v.parse::<u64>().ok()) else {
                bail!("{} line {}: no grid_runs", p.display(), n + 2)
            };
            if grid_runs.is_some_and(|x| x != g) {
                bail!(
                    "{} line {}: tables of different grids ({g} runs vs {})",
                    p.display(),
                    n + 2,
                    grid_runs.unwrap_or(0)
                );
            }
            grid_runs = Some(g);
            rows.push((run, p.display().to_string(), line.to_owned()));
        }
    }
    let Some(header) = header else { bail!("no tables to merge") };
    rows.sort_by_key(|r| r.0);
    for w in rows.windows(2) {
        if w[0].0 == w[1].0 {
            bail!("run {} is in both {} and {}", w[0].0, w[0].1, w[1].1);
        }
    }
    let present: std::collections::BTreeSet<u64> = rows.iter().map(|r| r.0).collect();
    let missing: Vec<u64> = (0..grid_runs.unwrap_or(0)).filter(|r| !present.contains(r)).collect();
    let mut out = header;
    out.push('\n');
    for (_, _, line) in rows {
        out.push_str(&line);
        out.push('\n');
    }
    Ok((out, missing))
}

/// Reads a merged or single sweep CSV table back (for plots and Parquet output), with the
/// column types the sweep wrote ([`sweep_column_type`]), so the table equals the one
/// [`sweep_table`] built.
///
/// Read through `uavtrack-io`: a regular file of at most
/// [`uavtrack_io::limits::SWEEP_TABLE_BYTES`].
///
/// # Errors
/// Unreadable or oversized file, malformed CSV, a value that does not fit its column.
pub fn read_csv(path: &Path) -> Result<Table, TableFileError> {
    let reading = |e: &dyn std::fmt::Display| format!("reading {}: {e}", path.display());
    let text =
        uavtrack_io::read_to_string(path, "sweep table", uavtrack_io::limits::SWEEP_TABLE_BYTES)
            .map_err(|e| TableFileError(e.to_string()))?;
    uavtrack_analyzer::table::csv::from_csv(&text, &|name: &str| sweep_column_type(name))
        .map_err(|e| TableFileError(reading(&e)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Axis;
    use uavtrack_analyzer::table::csv::{from_csv, to_csv};

    #[test]
    fn the_sweep_table_reads_back_as_written() {
        let base = uavtrack_scenarios::builtin("tracking-gimbaled").unwrap();
        let grid = Grid::new(vec![
            Axis::parse("tracker.fov_deg=40,70").unwrap(),
            Axis::parse("camera=gimbaled,fixed").unwrap(),
        ])
        .unwrap();
        let results: Vec<RunResult> = (0..grid.len())
            .map(|i| {
                let point = grid.point(i).unwrap();
                let (report, status) = if i == 2 {
                    (None, "error: bad value, \"x\"".to_owned())
                } else {
                    (Some(Report::empty(String::new(), None)), "ok".to_owned())
                };
                RunResult { point, report, status, wall_s: 1.0, simulated_s: 2.0 }
            })
            .collect();
        let table = sweep_table(&base, &grid, &results).unwrap();
        for c in table.columns() {
            assert_eq!(
                (c.values.column_type(), c.nullable),
                sweep_column_type(&c.name),
                "{}",
                c.name
            );
        }
        let text = to_csv(&table);
        assert!(text.starts_with("run,grid_runs,scenario,tracker.fov_deg,camera,status,log,"));
        assert!(text.contains(",\"error: bad value, \"\"x\"\"\",\"\","), "{text}");
        let back = from_csv(&text, &sweep_column_type).unwrap();
        assert_eq!(back, table);
        assert_eq!(to_csv(&back), text);
    }

    /// The committed trade-study tables (written by the previous, polars-based writer) read
    /// back and write out byte for byte: same quoting, nulls and float text.
    #[test]
    fn committed_trade_study_tables_are_rewritten_byte_identically() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/trade-studies");
        let mut n = 0;
        for study in std::fs::read_dir(&dir).unwrap() {
            let path = study.unwrap().path().join("runs.csv");
            if !path.is_file() {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let table = read_csv(&path).unwrap();
            assert!(table.rows() > 0);
            assert_eq!(uavtrack_analyzer::table::csv::to_csv(&table), text, "{}", path.display());
            n += 1;
        }
        assert!(n >= 5, "{n} tables in {}", dir.display());
    }
}
