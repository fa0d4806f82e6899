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

impl Ctx {
    fn load(fmu: &Path, opts: &Options) -> Result<Self, String> {
        let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
        uavtrack_master::fmu::extract_archive(fmu, dir.path()).map_err(|e| e.to_string())?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| e.to_string())?;
        let doc = roxmltree::Document::parse(&xml).map_err(|e| e.to_string())?;
        let m = crate::model::read(&doc);
        let open = |i: &Option<crate::model::Interface>| -> Result<Option<Lib>, String> {
            let Some(i) = i else { return Ok(None) };
            let p = crate::binary::library_path(dir.path(), &m, &i.model_identifier)
                .ok_or_else(|| format!("no binary for {} on this platform", i.model_identifier))?;
            Lib::open(&p, m.v3).map(Some)
        };
        let cs = open(&m.cs)?;
        let me = open(&m.me)?;
        let start = m.start.unwrap_or(0.0);
        let mut stop = opts.stop.or(m.stop).unwrap_or(start + 1.0);
        // A default experiment far longer than the FMU's fixed internal step can cover in a
        // check (Roberts: 1e8 s of 1e-3 s steps) is shortened to MAX_INTERNAL_STEPS steps.
        let mut note = String::new();
        if let (None, Some(f)) = (opts.stop, m.cs.as_ref().and_then(|c| c.fixed_internal_step)) {
            if f > 0.0 && (stop - start) / f > MAX_INTERNAL_STEPS {
                stop = start + MAX_INTERNAL_STEPS * f;
                note = format!(
                    "; stop time shortened to {stop} s ({MAX_INTERNAL_STEPS:e} internal steps of the fixedInternalStepSize {f} s; --stop-time overrides)"
                );
            }
        }
        let h = opts.step.or(m.step).unwrap_or((stop - start) / 500.0);
        let n = if h > 0.0 { ((stop - start) / h).round().max(0.0) as usize } else { 0 };
        let rec = m
            .vars
            .iter()
            .filter(|v| v.causality == "output" && !v.array)
            .filter(|v| {
                matches!(v.ty.as_str(), "Float64" | "Int32" | "Boolean")
                    || (!m.v3 && v.ty == "Enumeration")
            })
            .cloned()
            .collect();
        Ok(Self {
            m,
            fmu: fmu.to_owned(),
            dir,
            cs,
            me,
            start,
            stop,
            h,
            n,
            out_dir: opts.out_dir.clone(),
            rec,
            note,
        })
    }

    fn check(&self, id: &str) -> Check {
        let v3 = self.m.v3;
        let r = match id {
            "run-cs" => self.run_cs(),
            "run-me" => self.run_me(),
            "nan-inputs" => self.bad_inputs(&[f64::NAN], "NaN"),
            "inf-inputs" => self.bad_inputs(&[f64::INFINITY, f64::NEG_INFINITY], "±inf"),
            "param-range" => self.param_range(),
            "call-order" => self.call_order(),
            "bad-vr" => self.bad_vr(),
            "wrong-type" => self.wrong_type(),
            "state" => self.state(),
            "reset" => self.reset(),
            "two-instances" => self.two_instances(),
            _ => Err(format!("unknown check {id}")),
        };
        match r {
            Ok((s, msg)) => mk(v3, id, s, msg),
            Err(e) => mk(v3, id, Status::Fail, e),
        }
    }

    fn f(&self, v3: &str, v2: &str) -> String {
        if self.m.v3 { format!("fmi3{v3}") } else { format!("fmi2{v2}") }
    }

    fn new_inst<'a>(&self, lib: &'a Lib, kind: Kind, name: &str) -> Result<Inst<'a>, String> {
        Inst::new(lib, kind, name, &self.m.token, &self.dir.path().join("resources"))
    }

    fn ok(&self, inst: &Inst<'_>, r: crate::ffi::R<impl Sized>, call: &str) -> Result<(), String> {
        match r {
            Err(e) => Err(e),
            Ok((s, _)) if st(s) => Ok(()),
            Ok((s, _)) => {
                let log = inst.take_log();
                let log = if log.is_empty() {
                    String::new()
                } else {
                    format!("; the FMU logged: {}", log.join(" "))
                };
                Err(format!("{call} returned {}{log}", status_name(s)))
            }
        }
    }

    /// A started CS instance (instantiated, initialized).
    fn start_cs<'a>(&self, lib: &'a Lib, name: &str) -> Result<Inst<'a>, String> {
        let mut i = self.new_inst(lib, Kind::Cs, name)?;
        self.init(&mut i)?;
        Ok(i)
    }

    fn init(&self, i: &mut Inst<'_>) -> Result<(), String> {
        let r = i.enter_init(self.start, Some(self.stop));
        self.ok(
            i,
            r,
            &self.f("EnterInitializationMode", "SetupExperiment/EnterInitializationMode"),
        )?;
        let r = i.exit_init();
        self.ok(i, r, &self.f("ExitInitializationMode", "ExitInitializationMode"))
    }

    fn sample(&self, i: &mut Inst<'_>, t: f64) -> Result<Vec<f64>, String> {
        let mut row = Vec::with_capacity(self.rec.len() + 1);
        row.push(t);
        for v in &self.rec {
            let x = match v.ty.as_str() {
                "Float64" => {
                    let mut x = [0.0];
                    let r = i.get_real(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetFloat64", "GetReal"))?;
                    x[0]
                }
                "Boolean" => {
                    let mut x = [false];
                    let r = i.get_bool(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetBoolean", "GetBoolean"))?;
                    f64::from(u8::from(x[0]))
                }
                _ => {
                    let mut x = [0];
                    let r = i.get_int(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetInt32", "GetInteger"))?;
                    f64::from(x[0])
                }
            };
            row.push(x);
        }
        Ok(row)
    }

    fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.h
    }

    /// Steps `from..to` (step indices), sampling after each. When the FMU asks to terminate
    /// the simulation (FMI 3.0 `terminateSimulation`; FMI 2.0 Discard with
    /// `fmi2Terminated`), the rows stop there: fewer than `to - from` rows (FMI 3.0 includes
    /// the row of the step that asked, which completed; FMI 2.0 does not).
    fn steps(&self, i: &mut Inst<'_>, from: usize, to: usize) -> Result<Rows, String> {
        self.steps_t(i, from, to).map(|x| x.0)
    }

    /// [`Self::steps`], and whether the FMU asked to terminate.
    fn steps_t(&self, i: &mut Inst<'_>, from: usize, to: usize) -> Result<(Rows, bool), String> {
        let mut rows = Vec::new();
        for k in from..to {
            let t = self.time(k);
            let r = i.do_step(t, self.h);
            if let Ok((s, true)) = r {
                if st(s) {
                    rows.push(self.sample(i, self.time(k + 1))?);
                }
                if st(s) || s == 2 {
                    return Ok((rows, true));
                }
            }
            self.ok(i, r, &format!("{}({t}, {})", self.f("DoStep", "DoStep"), self.h))?;
            rows.push(self.sample(i, self.time(k + 1))?);
        }
        Ok((rows, false))
    }

    fn full_cs(&self, i: &mut Inst<'_>) -> Result<Rows, String> {
        let mut rows = vec![self.sample(i, self.start)?];
        rows.extend(self.steps(i, 0, self.n)?);
        Ok(rows)
    }

    fn write_csv(&self, kind: &str, rows: &Rows) -> Result<PathBuf, String> {
        std::fs::create_dir_all(&self.out_dir)
            .map_err(|e| format!("{}: {e}", self.out_dir.display()))?;
        let stem = self.fmu.file_stem().map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
        let p =
            self.out_dir.join(format!("{stem}.fmi{}.{kind}.csv", if self.m.v3 { 3 } else { 2 }));
        let mut s = String::from("time");
        for v in &self.rec {
            s.push(',');
            s.push_str(&csv_field(&v.name));
        }
        s.push('\n');
        for r in rows {
            let line: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
            s.push_str(&line.join(","));
            s.push('\n');
        }
        std::fs::write(&p, s).map_err(|e| format!("{}: {e}", p.display()))?;
        Ok(p)
    }

    fn finite(&self, rows: &Rows) -> Result<(), String> {
        for r in rows {
            for (j, x) in r.iter().enumerate().skip(1) {
                if !x.is_finite() {
                    return Err(format!(
                        "output {:?} is {x} at t = {}",
                        self.rec[j - 1].name,
                        r[0]
                    ));
                }
            }
        }
        Ok(())
    }

    fn run_cs(&self) -> Result<(Status, String), String> {
        let Some(lib) = &self.cs else {
            return Ok((Status::Skip, "not applicable: no Co-Simulation interface".into()));
        };
        let mut i = self.start_cs(lib, "run")?;
        let rows = self.full_cs(&mut i)?;
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let csv = self.write_csv("cs", &rows)?;
        self.finite(&rows)?;
        let end = if rows.len() < self.n + 1 {
            format!(
                " (the FMU terminated the simulation at t = {} s)",
                rows.last().map_or(self.start, |r| r[0])
            )
        } else {
            String::new()
        };
        Ok((
            Status::Pass,
            format!(
                "{} steps of {} s from {} to {} s{end}, {} outputs finite; results: {}{}",
                self.n,
                self.h,
                self.start,
                self.stop,
                self.rec.len(),
                csv.display(),
                self.note
            ),
        ))
    }

    fn run_me(&self) -> Result<(Status, String), String> {
        let Some(lib) = &self.me else {
            return Ok((Status::Skip, "not applicable: no Model Exchange interface".into()));
        };
        let mut i = self.new_inst(lib, Kind::Me, "run-me")?;
        self.init(&mut i)?;
        let (nx, nz) = if self.m.v3 {
            let r = i.counts3();
            let (s, c) = r.clone()?;
            self.ok(&i, Ok((s, ())), "fmi3GetNumberOf…")?;
            c
        } else {
            (self.m.n_states, self.m.n_indicators)
        };
        let upd = self.f("UpdateDiscreteStates", "NewDiscreteStates");
        let mut next_time: Option<f64> = None;
        let mut events = 0usize;
        // Event iteration (after initialization the FMU is in event mode).
        // (terminate, the continuous states changed)
        let iterate =
            |i: &mut Inst<'_>, next_time: &mut Option<f64>| -> Result<(bool, bool), String> {
                let mut changed = false;
                for _ in 0..1000 {
                    let r = i.update_discrete();
                    let u = r.clone().map(|x| x.1).unwrap_or_default();
                    self.ok(i, r, &upd)?;
                    *next_time = u.next_time;
                    changed |= u.states_changed;
                    if u.terminate || !u.again {
                        return Ok((u.terminate, changed));
                    }
                }
                Err(format!("{upd} asked for more than 1000 event iterations"))
            };
        let mut terminated = iterate(&mut i, &mut next_time)?.0;
        let r = i.enter_ct();
        self.ok(&i, r, &self.f("EnterContinuousTimeMode", "EnterContinuousTimeMode"))?;
        let (mut x, mut dx, mut z, mut z2) =
            (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz], vec![0.0; nz]);
        let r = i.get_states(&mut x);
        self.ok(&i, r, &self.f("GetContinuousStates", "GetContinuousStates"))?;
        let r = i.get_indicators(&mut z);
        self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
        let mut t = self.start;
        let mut diverged = None::<f64>;
        let mut rows = vec![self.sample(&mut i, t)?];
        'grid: for k in 1..=self.n {
            let t_grid = self.time(k);
            while t < t_grid - 1e-12 * self.h.max(1.0) {
                if terminated {
                    break 'grid;
                }
                let t_next = match next_time {
                    Some(te) if te > t && te < t_grid => te,
                    _ => t_grid,
                };
                let r = i.get_derivatives(&mut dx);
                self.ok(&i, r, &self.f("GetContinuousStateDerivatives", "GetDerivatives"))?;
                let dt = t_next - t;
                for (xi, di) in x.iter_mut().zip(&dx) {
                    *xi += dt * di;
                }
                t = t_next;
                if x.iter().any(|v| v.is_nan() || v.abs() >= DIVERGED)
                    && dx.iter().all(|d| d.is_finite())
                {
                    diverged = Some(t);
                    break 'grid;
                }
                let r = i.set_time(t);
                self.ok(&i, r, &self.f("SetTime", "SetTime"))?;
                let r = i.set_states(&x);
                self.ok(&i, r, &self.f("SetContinuousStates", "SetContinuousStates"))?;
                let r = i.get_indicators(&mut z2);
                self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
                let state_event = z.iter().zip(&z2).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
                let time_event = next_time.is_some_and(|te| te <= t + 1e-12 * self.h.max(1.0));
                let r = i.completed_step();
                let (step_event, term) = r.clone().map(|x| x.1).unwrap_or_default();
                self.ok(&i, r, &self.f("CompletedIntegratorStep", "CompletedIntegratorStep"))?;
                if term {
                    terminated = true;
                }
                if state_event || time_event || step_event {
                    events += 1;
                    let r = i.enter_event_mode();
                    self.ok(&i, r, &self.f("EnterEventMode", "EnterEventMode"))?;
                    let (term, states_changed) = iterate(&mut i, &mut next_time)?;
                    terminated |= term;
                    let r = i.enter_ct();
                    self.ok(&i, r, &self.f("EnterContinuousTimeMode", "EnterContinuousTimeMode"))?;
                    if states_changed {
                        let r = i.get_states(&mut x);
                        self.ok(&i, r, &self.f("GetContinuousStates", "GetContinuousStates"))?;
                    }
                    let r = i.get_indicators(&mut z2);
                    self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
                }
                std::mem::swap(&mut z, &mut z2);
            }
            rows.push(self.sample(&mut i, t_grid)?);
        }
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let csv = self.write_csv("me", &rows)?;
        if let Some(td) = diverged {
            return Ok((
                Status::Warn,
                format!(
                    "explicit Euler with a step of {} s diverged at t = {td} s (a state beyond {DIVERGED:e} while the derivatives were finite): the model is too stiff for this check's integrator at this step; rerun with a smaller --step; results up to there: {}{}",
                    self.h,
                    csv.display(),
                    self.note
                ),
            ));
        }
        self.finite(&rows)?;
        let end =
            if terminated { format!(" (the FMU terminated at t = {t} s)") } else { String::new() };
        Ok((
            Status::Pass,
            format!(
                "explicit Euler, {} steps of {} s to {} s, {nx} states, {nz} event indicators, {events} events{end}, {} outputs finite; results: {}{}",
                self.n,
                self.h,
                self.stop,
                self.rec.len(),
                csv.display(),
                self.note
            ),
        ))
    }

    fn cs_or_skip(&self) -> Result<&Lib, (Status, String)> {
        self.cs.as_ref().ok_or((
            Status::Skip,
            "not run: the probes use Co-Simulation, which this FMU lacks".to_owned(),
        ))
    }

    fn bad_inputs(&self, values: &[f64], what: &str) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let inputs: Vec<&Var> = self
            .m
            .vars
            .iter()
            .filter(|v| v.causality == "input" && v.ty == "Float64" && !v.array)
            .collect();
        if inputs.is_empty() {
            return Ok((Status::Skip, "not applicable: no Float64 inputs".into()));
        }
        let (mut accepted, mut rejected) = (Vec::new(), Vec::new());
        for &x in values {
            let mut i = self.start_cs(lib, "probe")?;
            let vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
            let r = i.set_real(&vrs, &vec![x; vrs.len()]);
            let (s, _) = r?;
            if !st(s) {
                rejected.push(format!(
                    "{} of {x} returned {}",
                    self.f("SetFloat64", "SetReal"),
                    status_name(s)
                ));
                continue;
            }
            let (s, _) = i.do_step(self.start, self.h)?;
            if !st(s) {
                rejected.push(format!(
                    "{x}: {} returned {}",
                    self.f("DoStep", "DoStep"),
                    status_name(s)
                ));
                continue;
            }
            let row = self.sample(&mut i, self.start + self.h).unwrap_or_default();
            let bad = row.iter().skip(1).filter(|y| !y.is_finite()).count();
            accepted.push(format!("{x} (then {bad} of {} outputs non-finite)", self.rec.len()));
        }
        let n = inputs.len();
        if accepted.is_empty() {
            Ok((
                Status::Pass,
                format!("{what} on all {n} Float64 inputs rejected: {}", rejected.join("; ")),
            ))
        } else {
            Ok((
                Status::Warn,
                format!(
                    "{what} on all {n} Float64 inputs accepted silently (status OK from set and doStep): {}",
                    accepted.join(", ")
                ),
            ))
        }
    }

    fn param_range(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let Some(p) = self.m.vars.iter().find(|v| {
            v.causality == "parameter"
                && !v.array
                && matches!(v.ty.as_str(), "Float64" | "Int32")
                && (v.max.is_some() || v.min.is_some())
        }) else {
            return Ok((
                Status::Skip,
                "not applicable: no Float64/Int32 parameter with min or max".into(),
            ));
        };
        let x = match (p.max, p.min) {
            (Some(hi), _) => hi + hi.abs().max(1.0),
            (None, Some(lo)) => lo - lo.abs().max(1.0),
            _ => unreachable!(),
        };
        let mut i = self.new_inst(lib, Kind::Cs, "probe")?;
        let (s, _) = if p.ty == "Float64" {
            i.set_real(&[p.vr], &[x])?
        } else {
            i.set_int(&[p.vr], &[x.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32])?
        };
        let bound = |b: Option<f64>| b.map_or("-".to_owned(), |x| x.to_string());
        let range = format!("[{}, {}]", bound(p.min), bound(p.max));
        if !st(s) {
            return Ok((
                Status::Pass,
                format!("{:?} = {x} outside {range}: set returned {}", p.name, status_name(s)),
            ));
        }
        let (s1, _) = i.enter_init(self.start, Some(self.stop))?;
        let s2 = if st(s1) { i.exit_init()?.0 } else { s1 };
        if !st(s2) {
            return Ok((
                Status::Pass,
                format!(
                    "{:?} = {x} outside {range}: initialization returned {}",
                    p.name,
                    status_name(s2)
                ),
            ));
        }
        Ok((
            Status::Warn,
            format!("{:?} = {x} outside {range} accepted (set and initialization OK)", p.name),
        ))
    }

    fn call_order(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let step = self.f("DoStep", "DoStep");
        let mut accepted = Vec::new();
        let mut i = self.new_inst(lib, Kind::Cs, "probe")?;
        let (s, _) = i.do_step(self.start, self.h)?;
        let before = status_name(s);
        if st(s) {
            accepted.push(format!("{step} before initialization"));
        }
        let (s, _) = i.exit_init()?;
        let exit = status_name(s);
        if st(s) {
            accepted.push(format!(
                "{} without entering it",
                self.f("ExitInitializationMode", "ExitInitializationMode")
            ));
        }
        drop(i);
        let mut i = self.start_cs(lib, "probe")?;
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let (s, _) = i.do_step(self.start, self.h)?;
        let after = status_name(s);
        if st(s) {
            accepted.push(format!("{step} after Terminate"));
        }
        let msg = format!(
            "{step} before initialization: {before}; ExitInitializationMode first: {exit}; {step} after Terminate: {after}"
        );
        if accepted.is_empty() {
            Ok((Status::Pass, msg))
        } else {
            Ok((Status::Warn, format!("accepted {}: {msg}", accepted.join(", "))))
        }
    }

    fn bad_vr(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let used: std::collections::BTreeSet<u32> = self.m.vars.iter().map(|v| v.vr).collect();
        let Some(bad) = (0..u32::MAX).rev().find(|r| !used.contains(r)) else {
            return Ok((Status::Skip, "no unused value reference".into()));
        };
        let mut i = self.start_cs(lib, "probe")?;
        let mut x = [0.0];
        let (g, _) = i.get_real(&[bad], &mut x)?;
        let (s, _) = i.set_real(&[bad], &[1.0])?;
        let msg = format!(
            "unknown valueReference {bad}: {} returned {}, {} returned {}",
            self.f("GetFloat64", "GetReal"),
            status_name(g),
            self.f("SetFloat64", "SetReal"),
            status_name(s)
        );
        if st(g) || st(s) {
            Ok((Status::Warn, format!("accepted an {msg}")))
        } else {
            Ok((Status::Pass, msg))
        }
    }

    fn wrong_type(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let ints = crate::model::by_vr(&self.m);
        let Some(v) = self.m.vars.iter().find(|v| {
            v.ty == "Float64"
                && !v.array
                && !ints.contains_key(&("Int32".to_owned(), v.vr))
                && (self.m.v3 || !ints.contains_key(&("Enumeration".to_owned(), v.vr)))
        }) else {
            return Ok((
                Status::Skip,
                "not applicable: no Float64 variable without an Int32 of the same value reference"
                    .into(),
            ));
        };
        let mut i = self.start_cs(lib, "probe")?;
        let mut x = [0];
        let (s, _) = i.get_int(&[v.vr], &mut x)?;
        let msg = format!(
            "{} of the Float64 {:?} (vr {}) returned {}",
            self.f("GetInt32", "GetInteger"),
            v.name,
            v.vr,
            status_name(s)
        );
        if st(s) { Ok((Status::Warn, format!("accepted: {msg}"))) } else { Ok((Status::Pass, msg)) }
    }

    fn state(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let iface = self.m.cs.as_ref().expect("cs");
        if !iface.can_get_set_state {
            return Ok((Status::Skip, "not applicable: canGetAndSetFMUState is false".into()));
        }
        let mid = self.n / 2;
        let mut i = self.start_cs(lib, "state")?;
        self.steps(&mut i, 0, mid)?;
        let r = i.get_state();
        let s = r.clone().map(|x| x.1).unwrap_or(std::ptr::null_mut());
        self.ok(&i, r, &self.f("GetFMUState", "GetFMUstate"))?;
        let blob = if iface.can_serialize {
            let r = i.serialize(s);
            let b = r.clone().map(|x| x.1).unwrap_or_default();
            self.ok(&i, r, &self.f("SerializeFMUState", "SerializeFMUstate"))?;
            Some(b)
        } else {
            None
        };
        let a = self.steps(&mut i, mid, self.n)?;
        let r = i.set_state(s);
        self.ok(&i, r, &self.f("SetFMUState", "SetFMUstate"))?;
        let b = self.steps(&mut i, mid, self.n)?;
        if let Some(d) = first_diff(&a, &b, &self.rec) {
            return Ok((Status::Fail, format!("after SetFMUState the continuation differs: {d}")));
        }
        let r = i.free_state(s);
        self.ok(&i, r, &self.f("FreeFMUState", "FreeFMUstate"))?;
        let Some(blob) = blob else {
            return Ok((
                Status::Pass,
                format!(
                    "get/set state at step {mid} of {}: continuation bit-identical (serialization not declared)",
                    self.n
                ),
            ));
        };
        // The blob restored into the first instance and into a fresh one.
        let mut msgs = Vec::new();
        for (which, fresh) in [("the same instance", false), ("a fresh instance", true)] {
            let mut j;
            let inst = if fresh {
                j = self.start_cs(lib, "state2")?;
                &mut j
            } else {
                &mut i
            };
            let r = inst.deserialize(&blob);
            let s2 = r.clone().map(|x| x.1).unwrap_or(std::ptr::null_mut());
            if let Err(e) = self.ok(inst, r, &self.f("DeserializeFMUState", "DeSerializeFMUstate"))
            {
                return Ok((
                    Status::Fail,
                    format!(
                        "the serialized state ({} bytes) does not restore into {which}: {e}",
                        blob.len()
                    ),
                ));
            }
            let r = inst.set_state(s2);
            if let Err(e) = self.ok(inst, r, &self.f("SetFMUState", "SetFMUstate")) {
                return Ok((
                    Status::Fail,
                    format!("the deserialized state does not restore into {which}: {e}"),
                ));
            }
            let c = self.steps(inst, mid, self.n)?;
            if let Some(d) = first_diff(&a, &c, &self.rec) {
                return Ok((
                    Status::Fail,
                    format!(
                        "the serialized state ({} bytes) restored into {which}: the continuation differs: {d}",
                        blob.len()
                    ),
                ));
            }
            let _ = inst.free_state(s2);
            msgs.push(which);
        }
        Ok((
            Status::Pass,
            format!(
                "state at step {mid} of {}: get/set, and serialized ({} bytes) into {}: continuations bit-identical",
                self.n,
                blob.len(),
                msgs.join(" and ")
            ),
        ))
    }

    fn reset(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let mut i = self.start_cs(lib, "reset")?;
        let a = self.full_cs(&mut i)?;
        let r = i.reset();
        self.ok(&i, r, &self.f("Reset", "Reset"))?;
        self.init(&mut i)?;
        let b = self.full_cs(&mut i)?;
        match first_diff(&a, &b, &self.rec) {
            Some(d) => {
                Ok((Status::Fail, format!("the run after Reset differs from the first: {d}")))
            }
            None => Ok((
                Status::Pass,
                format!("Reset, initialize and rerun: {} rows bit-identical", a.len()),
            )),
        }
    }

    fn two_instances(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        if self.m.cs.as_ref().is_some_and(|c| c.only_once_per_process) {
            return Ok((
                Status::Skip,
                "not applicable: canBeInstantiatedOnlyOncePerProcess".into(),
            ));
        }
        let single = {
            let mut i = self.start_cs(lib, "single")?;
            self.full_cs(&mut i)?
        };
        let mut a = self.start_cs(lib, "a")?;
        let mut b = self.start_cs(lib, "b")?;
        let (mut ra, mut rb) =
            (vec![self.sample(&mut a, self.start)?], vec![self.sample(&mut b, self.start)?]);
        for k in 0..self.n {
            let ((sa, ta), (sb, tb)) =
                (self.steps_t(&mut a, k, k + 1)?, self.steps_t(&mut b, k, k + 1)?);
            let done = ta || tb;
            ra.extend(sa);
            rb.extend(sb);
            if done {
                break;
            }
        }
        if let Some(d) = first_diff(&single, &ra, &self.rec) {
            return Ok((
                Status::Fail,
                format!("instance a, stepped beside b, differs from a single instance: {d}"),
            ));
        }
        if let Some(d) = first_diff(&single, &rb, &self.rec) {
            return Ok((
                Status::Fail,
                format!("instance b, stepped beside a, differs from a single instance: {d}"),
            ));
        }
        Ok((
            Status::Pass,
            format!(
                "two instances stepped alternately: both bit-identical to a single instance ({} rows)",
                single.len()
            ),
        ))
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// The first difference of two runs (bit for bit; NaN equal to the same NaN bits).
fn first_diff(a: &Rows, b: &Rows, rec: &[Var]) -> Option<String> {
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
