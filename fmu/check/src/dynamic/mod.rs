//! Dynamic checks: each FMU is run in a child process (the checker's own executable in its
//! hidden child mode), so an FMU that crashes or hangs is a reported failure of the check
//! it was in, and the checks after it run in a fresh child.
//!
//! Protocol: the child prints `\x1eFMUCHECK BEGIN <id>` before a check and
//! `\x1eFMUCHECK {json}` (a [`Check`]) after it, on stdout; other lines (an FMU printing to
//! stdout) are ignored.

use std::io::{BufRead as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use crate::ffi::{Inst, Kind, Lib, status_name};
use crate::model::{Model, Var};
use crate::statics::clause;
use crate::{Category, Check, Status};

mod ctx;
mod probes;
mod runs;

/// Every dynamic check, in the order they run.
pub const CHECKS: &[&str] = &[
    "run-cs",
    "run-me",
    "nan-inputs",
    "inf-inputs",
    "param-range",
    "call-order",
    "bad-vr",
    "wrong-type",
    "state",
    "reset",
    "two-instances",
];

const TAG: &str = "\u{1e}FMUCHECK ";

/// The most internal steps (`fixedInternalStepSize`) a default run may take.
const MAX_INTERNAL_STEPS: f64 = 1e4;

/// A state of the explicit Euler run beyond this magnitude: the integrator diverged.
const DIVERGED: f64 = 1e100;

/// Options of the dynamic checks.
#[derive(Clone, Debug)]
pub struct Options {
    /// Stop time (default: the DefaultExperiment's, else start + 1 s).
    pub stop: Option<f64>,
    /// Communication / Euler step (default: the DefaultExperiment's, else (stop − start)/500).
    pub step: Option<f64>,
    /// Where the result CSV files go.
    pub out_dir: PathBuf,
    /// Wall-clock limit of one child process, s.
    pub timeout_s: f64,
}

/// How to start a child: program and the arguments before the child-mode flag.
#[derive(Clone, Debug)]
pub struct ChildCommand {
    /// The executable.
    pub program: PathBuf,
    /// Arguments put before `--dynamic-child …`.
    pub prefix: Vec<std::ffi::OsString>,
}

fn clause_of(v3: bool, id: &str) -> String {
    let topic = match id {
        "run-cs" => "cs",
        "run-me" => "me",
        "nan-inputs" | "inf-inputs" | "bad-vr" | "wrong-type" => "getset",
        "param-range" => "start",
        "call-order" => "lifecycle",
        "state" => "state",
        "reset" => "reset",
        "two-instances" => "api",
        _ => "api",
    };
    clause(v3, topic)
}

fn mk(v3: bool, id: &str, status: Status, message: String) -> Check {
    Check {
        id: format!("dynamic.{id}"),
        category: Category::Dynamic,
        status,
        clause: clause_of(v3, id),
        message,
    }
}

// ------------------------------------------------------------------ parent

/// Runs the dynamic checks of one FMU in child processes.
#[must_use]
pub fn run(fmu: &Path, m: &Model, opts: &Options, child: &ChildCommand) -> Vec<Check> {
    if m.cs.is_none() && m.me.is_none() {
        return vec![Check {
            id: "dynamic".into(),
            category: Category::Dynamic,
            status: Status::Skip,
            clause: clause(m.v3, "clocks"),
            message: "unsupported: Scheduled Execution only (FMI 3.0 clocks); the dynamic checks need Co-Simulation or Model Exchange".into(),
        }];
    }
    let mut remaining: Vec<&str> = CHECKS.to_vec();
    let mut out = Vec::new();
    while !remaining.is_empty() {
        let (got, crashed) = run_child(fmu, &remaining, opts, child);
        for c in &got {
            remaining.retain(|r| format!("dynamic.{r}") != c.id);
        }
        out.extend(got);
        match crashed {
            Some((Some(id), why)) => {
                out.push(mk(m.v3, &id, Status::Fail, why));
                remaining.retain(|r| *r != id);
            }
            Some((None, why)) => {
                for r in remaining.drain(..) {
                    out.push(mk(m.v3, r, Status::Fail, format!("not run: {why}")));
                }
            }
            None => {
                for r in remaining.drain(..) {
                    out.push(mk(
                        m.v3,
                        r,
                        Status::Fail,
                        "the child process ended without reporting this check".into(),
                    ));
                }
            }
        }
    }
    if m.clocks {
        out.push(Check {
            id: "dynamic.clocks".into(),
            category: Category::Dynamic,
            status: Status::Skip,
            clause: clause(true, "clocks"),
            message: "unsupported: clocks are never activated (instantiated without event mode)"
                .into(),
        });
    }
    out
}

/// One child: the checks it reported, and (the check it was in, why) if it died.
fn run_child(
    fmu: &Path,
    ids: &[&str],
    opts: &Options,
    child: &ChildCommand,
) -> (Vec<Check>, Option<(Option<String>, String)>) {
    let mut cmd = Command::new(&child.program);
    cmd.args(&child.prefix).arg("--dynamic-child").arg(fmu).arg(ids.join(","));
    cmd.arg(opts.stop.map_or("-".into(), |x| x.to_string()));
    cmd.arg(opts.step.map_or("-".into(), |x| x.to_string()));
    cmd.arg(&opts.out_dir);
    cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut proc = match cmd.spawn() {
        Ok(p) => p,
        Err(e) => {
            return (
                Vec::new(),
                Some((
                    None,
                    format!("cannot start the child process {}: {e}", child.program.display()),
                )),
            );
        }
    };
    let stdout = proc.stdout.take().expect("piped");
    let stderr = proc.stderr.take().expect("piped");
    let (tx, rx) = std::sync::mpsc::channel::<String>();
    let reader = std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut std::io::Read::take(stderr, 1 << 16), &mut s);
        s
    });
    let deadline = Instant::now() + Duration::from_secs_f64(opts.timeout_s);
    let (mut got, mut current) = (Vec::new(), None::<String>);
    let mut timed_out = false;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match rx.recv_timeout(left) {
            Ok(line) => {
                let Some(rest) = line.strip_prefix(TAG) else { continue };
                if let Some(id) = rest.strip_prefix("BEGIN ") {
                    current = Some(id.to_owned());
                } else if let Ok(c) = serde_json::from_str::<Check>(rest) {
                    current = None;
                    got.push(c);
                }
            }
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                timed_out = true;
                let _ = proc.kill();
                break;
            }
        }
    }
    let status = proc.wait();
    let _ = reader.join();
    let err = err_reader.join().unwrap_or_default();
    let tail: String = err
        .lines()
        .rev()
        .take(3)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect::<Vec<_>>()
        .join(" | ");
    let tail = if tail.is_empty() { String::new() } else { format!("; stderr: {tail}") };
    if timed_out {
        return (
            got,
            Some((
                current,
                format!("the FMU did not finish within {} s (child killed){tail}", opts.timeout_s),
            )),
        );
    }
    match status {
        Ok(s) if s.success() => (got, None),
        Ok(s) => {
            let why = describe_exit(s);
            let what = current.as_deref().map_or(String::new(), |c| format!(" during dynamic.{c}"));
            (
                got,
                Some((current.clone(), format!("the FMU crashed the process{what}: {why}{tail}"))),
            )
        }
        Err(e) => (got, Some((current, format!("waiting for the child: {e}")))),
    }
}

fn describe_exit(s: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt as _;
        if let Some(sig) = s.signal() {
            let name = match sig {
                4 => " (SIGILL)",
                6 => " (SIGABRT)",
                7 => " (SIGBUS)",
                8 => " (SIGFPE)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV)",
                _ => "",
            };
            return format!("killed by signal {sig}{name}");
        }
    }
    format!("exit status {}", s.code().unwrap_or(-1))
}

// ------------------------------------------------------------------ child

/// The hidden child mode: `--dynamic-child FMU IDS STOP STEP OUT_DIR`.
#[must_use]
pub fn child_main(args: &[std::ffi::OsString]) -> ExitCode {
    let [fmu, ids, stop, step, out] = args else {
        eprintln!("--dynamic-child needs FMU IDS STOP STEP OUT_DIR");
        return ExitCode::from(2);
    };
    let num = |s: &std::ffi::OsString| s.to_str().and_then(|s| s.parse::<f64>().ok());
    let opts =
        Options { stop: num(stop), step: num(step), out_dir: PathBuf::from(out), timeout_s: 0.0 };
    let fmu = PathBuf::from(fmu);
    let ids: Vec<String> = ids.to_string_lossy().split(',').map(str::to_owned).collect();
    let ctx = match Ctx::load(&fmu, &opts) {
        Ok(c) => c,
        Err(e) => {
            for id in &ids {
                emit(&mk(true, id, Status::Fail, format!("cannot load the FMU: {e}")));
            }
            return ExitCode::SUCCESS;
        }
    };
    for id in &ids {
        let _ = writeln!(std::io::stdout(), "{TAG}BEGIN {id}");
        let _ = std::io::stdout().flush();
        let c = ctx.check(id);
        emit(&c);
    }
    ExitCode::SUCCESS
}

fn emit(c: &Check) {
    let mut o = std::io::stdout();
    let _ = writeln!(o, "{TAG}{}", serde_json::to_string(c).unwrap_or_default());
    let _ = o.flush();
}

struct Ctx {
    m: Model,
    fmu: PathBuf,
    dir: tempfile::TempDir,
    cs: Option<Lib>,
    me: Option<Lib>,
    start: f64,
    stop: f64,
    h: f64,
    n: usize,
    out_dir: PathBuf,
    /// Recorded scalar outputs: (name, type, vr).
    rec: Vec<Var>,
    /// Appended to the run messages (e.g. a shortened stop time).
    note: String,
}

type Rows = Vec<Vec<f64>>;

fn st(s: u32) -> bool {
    s <= 1
}

pub(super) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// The first difference of two runs (bit for bit; NaN equal to the same NaN bits).
pub(super) fn first_diff(a: &Rows, b: &Rows, rec: &[Var]) -> Option<String> {
    if a.len() != b.len() {
        let end = |r: &Rows| r.last().map_or("no row".to_owned(), |x| format!("t = {}", x[0]));
        return Some(format!(
            "{} rows (ending at {}) against {} (ending at {}): one of the runs was ended early by the FMU (terminateSimulation / Discard)",
            a.len(),
            end(a),
            b.len(),
            end(b)
        ));
    }
    for (ra, rb) in a.iter().zip(b) {
        for (j, (x, y)) in ra.iter().zip(rb).enumerate().skip(1) {
            if x.to_bits() != y.to_bits() {
                return Some(format!(
                    "{:?} at t = {}: {x:?} against {y:?}",
                    rec[j - 1].name,
                    ra[0]
                ));
            }
        }
    }
    None
}
