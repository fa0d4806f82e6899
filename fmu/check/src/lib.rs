//! `uavtrack fmu check` / `fmu-check`: a compliance check of FMI 2.0 and 3.0 FMUs
//! (Co-Simulation and Model Exchange), issue 18.
//!
//! Three groups of checks, each one line of the report with pass / warn / fail / skip and
//! the clause of the standard it comes from (`docs/fmu-check.md` lists
//! them all):
//!
//! - **static** ([`statics`]): the archive's layout, the modelDescription's well-formedness,
//!   the schema's structure and the standard's semantic rules, each check listing every
//!   offender;
//! - **binary** ([`binary`]): the binary of this platform loads and exports every function of
//!   the interfaces it declares;
//! - **dynamic** ([`dynamic`]): runs (CS: fixed communication step; ME: explicit Euler with
//!   events) with results written as CSV, misuse probes, FMU state round trips, reset and
//!   two instances — in a child process per FMU, so a crash is a failed check.
//!
//! The report is text, JSON (`--json`) or JUnit XML (`--junit FILE`); the exit code is 1
//! when any check failed. The entry point for a CLI is [`cli_main`].

pub mod binary;
pub mod dynamic;
mod ffi;
pub mod fuzz;
pub mod model;
pub mod statics;

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Outcome of one check.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Satisfies the standard.
    Pass,
    /// Not applicable, or a feature the checker does not support (said in the message).
    Skip,
    /// Allowed by the standard but questionable (e.g. NaN inputs accepted silently).
    Warn,
    /// Violates the standard, or crashed.
    Fail,
}

impl Status {
    /// `PASS`, `SKIP`, `WARN`, `FAIL`.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Pass => "PASS",
            Self::Skip => "SKIP",
            Self::Warn => "WARN",
            Self::Fail => "FAIL",
        }
    }
}

/// Group of a check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Category {
    /// Archive and modelDescription.
    Static,
    /// The shared library.
    Binary,
    /// Running the FMU.
    Dynamic,
}

/// One line of the report.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Check {
    /// E.g. `static.variables.value-references`.
    pub id: String,
    /// Group.
    pub category: Category,
    /// Outcome.
    pub status: Status,
    /// Where in the standard the rule is, e.g. `FMI 3.0 §2.4.7 model variables`.
    pub clause: String,
    /// What was found.
    pub message: String,
}

/// The report of one FMU.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct FmuReport {
    /// The archive.
    pub path: PathBuf,
    /// `2.0` or `3.0`, when the modelDescription was read.
    pub fmi_version: Option<String>,
    /// Interfaces declared (`CoSimulation`, `ModelExchange`, `ScheduledExecution`).
    pub interfaces: Vec<String>,
    /// Every check, in order.
    pub checks: Vec<Check>,
    /// Wall-clock time of all checks of this FMU, s.
    pub seconds: f64,
}

impl FmuReport {
    /// Whether any check failed.
    #[must_use]
    pub fn failed(&self) -> bool {
        self.checks.iter().any(|c| c.status == Status::Fail)
    }
}

/// Which groups to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Only {
    /// All three.
    All,
    /// Static only.
    Static,
    /// Binary only.
    Binary,
    /// Dynamic only.
    Dynamic,
}

/// Options of a check run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Which groups.
    pub only: Only,
    /// Options of the dynamic checks.
    pub dynamic: dynamic::Options,
    /// How to start the child process of the dynamic checks.
    pub child: dynamic::ChildCommand,
}

/// Checks one FMU.
#[must_use]
pub fn check_fmu(path: &Path, opts: &Options) -> FmuReport {
    let t0 = Instant::now();
    let (mut checks, model) = statics::run(path);
    if opts.only != Only::Static && opts.only != Only::All {
        checks.clear();
    }
    let mut interfaces = Vec::new();
    if let Some(m) = &model {
        for (n, i) in
            [("CoSimulation", &m.cs), ("ModelExchange", &m.me), ("ScheduledExecution", &m.se)]
        {
            if i.is_some() {
                interfaces.push(n.to_owned());
            }
        }
    }
    if let Some(m) = &model {
        if matches!(opts.only, Only::All | Only::Binary | Only::Dynamic) {
            let bin = match tempfile::tempdir() {
                Ok(dir) => match uavtrack_master::fmu::extract_archive(path, dir.path()) {
                    Ok(()) => binary::run(dir.path(), m),
                    Err(e) => vec![Check {
                        id: "binary".into(),
                        category: Category::Binary,
                        status: Status::Fail,
                        clause: statics::clause(m.v3, "archive"),
                        message: format!("cannot extract: {e}"),
                    }],
                },
                Err(e) => vec![Check {
                    id: "binary".into(),
                    category: Category::Binary,
                    status: Status::Fail,
                    clause: String::new(),
                    message: format!("no temporary directory: {e}"),
                }],
            };
            let loads =
                bin.iter().all(|c| c.status != Status::Fail || c.message.contains("missing"));
            if opts.only != Only::Dynamic {
                checks.extend(bin);
            }
            if matches!(opts.only, Only::All | Only::Dynamic) {
                if loads {
                    checks.extend(dynamic::run(path, m, &opts.dynamic, &opts.child));
                } else {
                    checks.push(Check {
                        id: "dynamic".into(),
                        category: Category::Dynamic,
                        status: Status::Fail,
                        clause: statics::clause(m.v3, "api"),
                        message: "not run: the binary is missing or does not load".into(),
                    });
                }
            }
        }
    } else if opts.only != Only::Static {
        checks.push(Check {
            id: "binary".into(),
            category: Category::Binary,
            status: Status::Fail,
            clause: statics::clause(true, "xml"),
            message: "not run: the modelDescription could not be read (see the static checks)"
                .into(),
        });
    }
    FmuReport {
        path: path.to_owned(),
        fmi_version: model.as_ref().map(|m| if m.v3 { "3.0".into() } else { "2.0".into() }),
        interfaces,
        checks,
        seconds: t0.elapsed().as_secs_f64(),
    }
}

// ------------------------------------------------------------------ reports

/// The text report: one line per check, a summary per FMU.
#[must_use]
pub fn text_report(reports: &[FmuReport]) -> String {
    let mut s = String::new();
    for r in reports {
        s.push_str(&format!(
            "{} (FMI {}, {})\n",
            r.path.display(),
            r.fmi_version.as_deref().unwrap_or("?"),
            if r.interfaces.is_empty() {
                "no interface".to_owned()
            } else {
                r.interfaces.join(", ")
            }
        ));
        for c in &r.checks {
            s.push_str(&format!(
                "  {} {:<44} [{}] {}\n",
                c.status.label(),
                c.id,
                c.clause,
                c.message
            ));
        }
        let count = |st| r.checks.iter().filter(|c| c.status == st).count();
        s.push_str(&format!(
            "  => {}: {} pass, {} warn, {} fail, {} skip, {:.2} s\n",
            if r.failed() { "FAIL" } else { "ok" },
            count(Status::Pass),
            count(Status::Warn),
            count(Status::Fail),
            count(Status::Skip),
            r.seconds
        ));
    }
    s
}

fn xml_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

/// JUnit XML: one `<testsuite>` per FMU, one `<testcase>` per check; fail → `<failure>`,
/// skip → `<skipped>`, warn → a passing case with the warning in `<system-out>`.
#[must_use]
pub fn junit_report(reports: &[FmuReport]) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let total = reports.iter().map(|r| r.checks.len()).sum::<usize>();
    let fails = reports.iter().flat_map(|r| &r.checks).filter(|c| c.status == Status::Fail).count();
    let time = reports.iter().map(|r| r.seconds).sum::<f64>();
    s.push_str(&format!("<testsuites name=\"fmu-check\" tests=\"{total}\" failures=\"{fails}\" time=\"{time:.3}\">\n"));
    for r in reports {
        let name = r.path.display().to_string();
        let count = |st| r.checks.iter().filter(|c| c.status == st).count();
        s.push_str(&format!(
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" time=\"{:.3}\">\n",
            xml_escape(&name),
            r.checks.len(),
            count(Status::Fail),
            count(Status::Skip),
            r.seconds
        ));
        for c in &r.checks {
            s.push_str(&format!(
                "    <testcase classname=\"{}\" name=\"{}\">",
                xml_escape(&name),
                xml_escape(&c.id)
            ));
            let text = xml_escape(&format!("[{}] {}", c.clause, c.message));
            match c.status {
                Status::Pass => s.push_str(&format!("<system-out>{text}</system-out>")),
                Status::Warn => s.push_str(&format!("<system-out>WARNING: {text}</system-out>")),
                Status::Skip => s.push_str(&format!("<skipped message=\"{text}\"/>")),
                Status::Fail => {
                    s.push_str(&format!("<failure message=\"{text}\">{text}</failure>"))
                }
            }
            s.push_str("</testcase>\n");
        }
        s.push_str("  </testsuite>\n");
    }
    s.push_str("</testsuites>\n");
    s
}

// ------------------------------------------------------------------ command line

const USAGE: &str = "\
usage: fmu-check FILE.fmu... [--json] [--junit REPORT.xml] [--only static|binary|dynamic]
                 [--stop-time S] [--step S] [--out DIR] [--timeout S]

Checks FMI 2.0 / 3.0 FMUs against the standard: static (archive, modelDescription), binary
(exported functions), dynamic (runs and misuse probes in a child process). One line per
check: PASS / WARN / FAIL / SKIP with the clause of the standard. Exit code 1 on any FAIL.

  --json           the report as JSON on stdout (instead of text)
  --junit FILE     also write a JUnit XML report (one testsuite per FMU)
  --only GROUP     run only the static, binary or dynamic checks
  --stop-time S    stop time of the runs (default: the DefaultExperiment's)
  --step S         communication step (CS) / Euler step (ME) (default: the DefaultExperiment's,
                   else (stop - start) / 500)
  --out DIR        where the result CSV files go (default: fmu-check-results)
  --timeout S      wall-clock limit of one FMU's child process (default: 120)";

/// The command line: `args` are the arguments after the program name (for `fmu-check`) or
/// after `fmu check` (for `uavtrack fmu check`). The dynamic checks re-run the current
/// executable with the same leading arguments and the hidden `--dynamic-child` flag, which
/// this function also handles, so one call is all a CLI needs.
#[must_use]
pub fn cli_main(args: &[OsString]) -> ExitCode {
    let prefix = {
        let all: Vec<OsString> = std::env::args_os().skip(1).collect();
        let k = all.len().saturating_sub(args.len());
        if all[k..] == *args { all[..k].to_vec() } else { Vec::new() }
    };
    if args.first().is_some_and(|a| a == "--dynamic-child") {
        return dynamic::child_main(&args[1..]);
    }
    if args.first().is_some_and(|a| a == "--fuzz-child") {
        return fuzz::child_main(&args[1..]);
    }
    let mut files = Vec::new();
    let (mut json, mut junit, mut only) = (false, None::<PathBuf>, Only::All);
    let mut dopts = dynamic::Options {
        stop: None,
        step: None,
        out_dir: PathBuf::from("fmu-check-results"),
        timeout_s: 120.0,
    };
    let mut it = args.iter();
    let fail = |m: String| {
        eprintln!("fmu-check: {m}\n\n{USAGE}");
        ExitCode::from(2)
    };
    while let Some(a) = it.next() {
        let s = a.to_string_lossy();
        let mut val = |what: &str| {
            it.next()
                .map(|v| v.to_string_lossy().into_owned())
                .ok_or(format!("{what} needs a value"))
        };
        let num = |v: Result<String, String>| -> Result<f64, String> {
            let v = v?;
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x > 0.0)
                .ok_or(format!("{v:?} is not a positive number"))
        };
        match s.as_ref() {
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            "--json" => json = true,
            "--junit" => match val("--junit") {
                Ok(v) => junit = Some(v.into()),
                Err(e) => return fail(e),
            },
            "--only" => {
                only = match val("--only").as_deref() {
                    Ok("static") => Only::Static,
                    Ok("binary") => Only::Binary,
                    Ok("dynamic") => Only::Dynamic,
                    Ok(x) => return fail(format!("--only {x}: one of static, binary, dynamic")),
                    Err(e) => return fail(e.clone()),
                }
            }
            "--stop-time" => match num(val("--stop-time")) {
                Ok(x) => dopts.stop = Some(x),
                Err(e) => return fail(e),
            },
            "--step" => match num(val("--step")) {
                Ok(x) => dopts.step = Some(x),
                Err(e) => return fail(e),
            },
            "--timeout" => match num(val("--timeout")) {
                Ok(x) => dopts.timeout_s = x,
                Err(e) => return fail(e),
            },
            "--out" => match val("--out") {
                Ok(v) => dopts.out_dir = v.into(),
                Err(e) => return fail(e),
            },
            x if x.starts_with('-') => return fail(format!("unknown option {x}")),
            _ => files.push(PathBuf::from(a)),
        }
    }
    if files.is_empty() {
        return fail("no FMU given".into());
    }
    let program = match std::env::current_exe() {
        Ok(p) => p,
        Err(e) => return fail(format!("cannot find the current executable: {e}")),
    };
    let opts = Options { only, dynamic: dopts, child: dynamic::ChildCommand { program, prefix } };
    let reports: Vec<FmuReport> = files.iter().map(|f| check_fmu(f, &opts)).collect();
    if json {
        println!("{}", serde_json::to_string_pretty(&reports).unwrap_or_default());
    } else {
        print!("{}", text_report(&reports));
    }
    if let Some(j) = junit {
        if let Err(e) = std::fs::write(&j, junit_report(&reports)) {
            eprintln!("fmu-check: cannot write {}: {e}", j.display());
            return ExitCode::from(2);
        }
    }
    if reports.iter().any(FmuReport::failed) { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}
