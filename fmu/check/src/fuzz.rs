//! The FMI call fuzzer: seeded random sequences of FMI 3.0 or 2.0 Co-Simulation calls on
//! one FMU through its C ABI (the checker's own FFI, [`crate::ffi`]), legal and illegal
//! ones per the standard's state machine, with random values — NaN, ±inf, huge, zero and
//! negative step sizes, wrong communication points, unknown value references, the wrong
//! type, FMI 3.0 value counts that do not match, null arrays, FMU states serialized and
//! then cut or flipped.
//!
//! Checked on every call: the status is an FMI status (OK … Fatal) and never Fatal; a call
//! the state machine forbids in the current state, a step that is not positive and finite
//! or not at the FMU's time, a count mismatch, null arrays with a count, an unknown value
//! reference and a damaged state blob return Error; every Error comes with a logged
//! message. Checked per sequence: the same calls on a fresh instance give the same
//! statuses and bit-identical values and state bytes (every sequence of calls that
//! succeed — "legal" ones — is among them, since a share of the sequences make only
//! legal calls). A crash or abort is caught by the caller, who runs this in a child
//! process (`fmu-check --fuzz-child`): the child writes the sequence it is in, call by
//! call, to a file first, so the caller can show the seed and the calls that killed it.
//!
//! Values are chosen so that a legal sequence stays cheap: parameters near their start
//! values (an Int32 parameter ± 1: `n_particles` at its maximum would make every step
//! slow, not wrong), legal step sizes up to 10 s; a step of 1e300 s is among the wild
//! values (it made the targets FMU loop for ever before it refused steps over 10⁴ s).

use std::collections::BTreeMap;
use std::ffi::c_void;
use std::io::Write;
use std::path::Path;

use crate::ffi::{Inst, Kind, Lib};
use crate::model::{Model, Var};

/// SplitMix64: small, seeded, good enough to pick calls.
#[derive(Debug, Clone)]
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> Option<&'a T> {
        if v.is_empty() { None } else { Some(&v[self.below(v.len())]) }
    }
}

/// The fuzzer's view of the instance's state (FMI 3.0 names; FMI 2.0 alike).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Step,
    Terminated,
    Error,
}

/// One call, with concrete arguments (so it can be replayed).
#[derive(Debug, Clone)]
enum Op {
    EnterInit {
        start: f64,
        stop: Option<f64>,
    },
    ExitInit,
    DoStep {
        t: f64,
        h: f64,
    },
    GetF64(Vec<u32>),
    SetF64(Vec<u32>, Vec<f64>),
    GetI32(Vec<u32>),
    SetI32(Vec<u32>, Vec<i32>),
    GetBool(Vec<u32>),
    SetBool(Vec<u32>, Vec<bool>),
    /// FMI 3.0: get (false) or set (true) with a value count other than the references'.
    Counts {
        set: bool,
        vrs: Vec<u32>,
        n_values: usize,
        null: bool,
    },
    GetState,
    SetState(usize),
    FreeState(usize),
    /// Serialize state `i`, then deserialize the bytes, cut to `cut` bytes or with byte
    /// `flip` xor 0x5A when given.
    RoundTrip {
        i: usize,
        cut: Option<usize>,
        flip: Option<usize>,
    },
    Reset,
    Terminate,
}

/// What the child reports.
#[derive(Debug, Default, Clone, serde::Serialize, serde::Deserialize)]
pub struct Summary {
    /// FMI calls made (replays included).
    pub calls: u64,
    /// Sequences run.
    pub sequences: u64,
    /// Sequences replayed on a fresh instance and compared.
    pub replayed: u64,
    /// Calls per status name.
    pub statuses: BTreeMap<String, u64>,
    /// Calls per kind and status (`DoStep OK`, …).
    pub kinds: BTreeMap<String, u64>,
    /// Violations (empty: passed).
    pub failures: Vec<String>,
}

struct Vars {
    f64s: Vec<Var>,
    i32s: Vec<Var>,
    bools: Vec<Var>,
    all_vrs: Vec<u32>,
}

fn settable(v: &Var) -> bool {
    matches!(v.causality.as_str(), "parameter" | "input")
}

fn legal_f64(r: &mut Rng, v: &Var) -> f64 {
    let start = v.start.as_deref().and_then(|s| s.parse::<f64>().ok()).unwrap_or(0.0);
    let x =
        if r.chance(0.5) { start } else { start * (1.0 + 0.2 * (r.unit() - 0.5)) + 0.1 * r.unit() };
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    x.clamp(lo, hi)
}

fn wild_f64(r: &mut Rng, v: &Var) -> f64 {
    match r.below(8) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e308,
        4 => -1e308,
        5 => v.max.map_or(1e300, |m| m + 1.0 + m.abs()),
        6 => v.min.map_or(-1e300, |m| m - 1.0 - m.abs()),
        _ => -0.0,
    }
}

fn legal_i32(r: &mut Rng, v: &Var) -> i32 {
    let start = v.start.as_deref().and_then(|s| s.parse::<i32>().ok()).unwrap_or(0);
    let x = i64::from(start) + r.below(3) as i64 - 1;
    let lo = v.min.map_or(i64::from(i32::MIN), |m| m as i64);
    let hi = v.max.map_or(i64::from(i32::MAX), |m| m as i64);
    x.clamp(lo, hi) as i32
}

/// The fuzzer of one FMU binary.
struct Fuzzer<'a> {
    lib: &'a Lib,
    token: String,
    resources: std::path::PathBuf,
    vars: Vars,
    calls_log: std::fs::File,
    summary: Summary,
}

/// Result of one call: status, the values it returned (as bits), and a label.
struct Done {
    status: u32,
    trace: String,
}

impl Fuzzer<'_> {
    fn start_log(&mut self, seq: u64, replay: bool) {
        use std::io::Seek;
        let _ = self.calls_log.set_len(0);
        let _ = self.calls_log.rewind();
        let what = if replay { "replay of sequence" } else { "sequence" };
        let _ = writeln!(self.calls_log, "{what} {seq}");
    }

    fn log_call(&mut self, seq: u64, k: usize, op: &Op) {
        let _ = writeln!(self.calls_log, "seq {seq} call {k}: {op:?}");
    }

    fn fail(&mut self, msg: String) {
        if self.summary.failures.len() < 20 {
            self.summary.failures.push(msg);
        }
    }

    /// Makes one call. `states`: the live FMU state pointers of this instance (index →
    /// pointer, None once freed).
    fn call(
        &mut self,
        inst: &mut Inst<'_>,
        op: &Op,
        states: &mut Vec<Option<*mut c_void>>,
    ) -> Done {
        self.summary.calls += 1;
        let bits = |v: &[f64]| {
            v.iter().map(|x| format!("{:x}", x.to_bits())).collect::<Vec<_>>().join(",")
        };
        let r: Result<(u32, String), String> = match op {
            Op::EnterInit { start, stop } => {
                inst.enter_init(*start, *stop).map(|(s, ())| (s, String::new()))
            }
            Op::ExitInit => inst.exit_init().map(|(s, ())| (s, String::new())),
            Op::DoStep { t, h } => inst.do_step(*t, *h).map(|(s, term)| (s, format!("{term}"))),
            Op::GetF64(vrs) => {
                let mut out = vec![0.0; vrs.len()];
                inst.get_real(vrs, &mut out)
                    .map(|(s, ())| (s, if s <= 1 { bits(&out) } else { String::new() }))
            }
            Op::SetF64(vrs, v) => inst.set_real(vrs, v).map(|(s, ())| (s, String::new())),
            Op::GetI32(vrs) => {
                let mut out = vec![0; vrs.len()];
                inst.get_int(vrs, &mut out)
                    .map(|(s, ())| (s, if s <= 1 { format!("{out:?}") } else { String::new() }))
            }
            Op::SetI32(vrs, v) => inst.set_int(vrs, v).map(|(s, ())| (s, String::new())),
            Op::GetBool(vrs) => {
                let mut out = vec![false; vrs.len()];
                inst.get_bool(vrs, &mut out)
                    .map(|(s, ())| (s, if s <= 1 { format!("{out:?}") } else { String::new() }))
            }
            Op::SetBool(vrs, v) => inst.set_bool(vrs, v).map(|(s, ())| (s, String::new())),
            Op::Counts { set, vrs, n_values, null } => {
                inst.float64_counts(*set, vrs, *n_values, *null).map(|(s, ())| (s, String::new()))
            }
            Op::GetState => inst.get_state().map(|(s, p)| {
                if s <= 1 && !p.is_null() {
                    states.push(Some(p));
                }
                (s, String::new())
            }),
            Op::SetState(i) => match states.get(*i).copied().flatten() {
                Some(p) => inst.set_state(p).map(|(s, ())| (s, String::new())),
                None => Ok((99, String::new())), // not made: no such state
            },
            Op::FreeState(i) => match states.get(*i).copied().flatten() {
                Some(p) => inst.free_state(p).map(|(s, ())| {
                    if s <= 1 {
                        states[*i] = None;
                    }
                    (s, String::new())
                }),
                None => Ok((99, String::new())),
            },
            Op::RoundTrip { i, cut, flip } => match states.get(*i).copied().flatten() {
                Some(p) => match inst.serialize(p) {
                    Ok((s, b)) if s <= 1 => {
                        self.summary.calls += 1;
                        let mut b2 = b.clone();
                        if let Some(c) = cut {
                            b2.truncate(*c % b.len().max(1));
                        }
                        if let Some(f) = flip {
                            let n = b2.len();
                            if n > 0 {
                                b2[*f % n] ^= 0x5A;
                            }
                        }
                        let h = fnv(&b);
                        inst.deserialize(&b2).map(|(s2, q)| {
                            if s2 <= 1 && !q.is_null() {
                                states.push(Some(q));
                            }
                            (s2, format!("{h:x}"))
                        })
                    }
                    other => other.map(|(s, _)| (s, String::new())),
                },
                None => Ok((99, String::new())),
            },
            Op::Reset => inst.reset().map(|(s, ())| (s, String::new())),
            Op::Terminate => inst.terminate().map(|(s, ())| (s, String::new())),
        };
        match r {
            Ok((status, trace)) => {
                if status == 99 {
                    self.summary.calls -= 1;
                } else {
                    let name = crate::ffi::status_name(status);
                    let dbg = format!("{op:?}");
                    let kind = dbg.split(|c: char| !c.is_alphanumeric()).next().unwrap_or("");
                    *self.summary.kinds.entry(format!("{kind} {name}")).or_default() += 1;
                    *self.summary.statuses.entry(name).or_default() += 1;
                }
                Done { status, trace }
            }
            Err(e) => {
                self.fail(format!("{op:?}: the call could not be made: {e}"));
                Done { status: 99, trace: String::new() }
            }
        }
    }

    fn pick_vrs(&self, r: &mut Rng, of: &[Var], n: usize) -> Vec<u32> {
        (0..n).filter_map(|_| r.pick(of).map(|v| v.vr)).collect()
    }

    /// The next call for the fuzzer's state `st` at FMU time `t`.
    fn next_op(&self, r: &mut Rng, st: St, t: f64, legal_only: bool, n_states: usize) -> Op {
        let vars = &self.vars;
        let wild = !legal_only && r.chance(0.25);
        let n = 1 + r.below(4);
        // Half of the calls move the instance along its life cycle, so that sequences
        // spend their calls stepping rather than resetting.
        if r.chance(0.5) {
            let h = [1e-3, 0.01, 0.05, 0.2, 0.2, 1.0][r.below(6)];
            let op = match st {
                St::Instantiated => Op::EnterInit { start: 0.0, stop: None },
                St::Init => Op::ExitInit,
                St::Step if r.chance(0.7) => Op::DoStep { t, h },
                St::Step => {
                    let cands: Vec<Var> =
                        vars.f64s.iter().filter(|v| v.causality == "input").cloned().collect();
                    let picked: Vec<&Var> = (0..n).filter_map(|_| r.pick(&cands)).collect();
                    let vals = picked.iter().map(|v| legal_f64(r, v)).collect();
                    Op::SetF64(picked.iter().map(|v| v.vr).collect(), vals)
                }
                St::Terminated | St::Error => Op::Reset,
            };
            return op;
        }
        loop {
            let op = match r.below(16) {
                0 => Op::EnterInit {
                    start: if wild {
                        [f64::NAN, -1.0, f64::INFINITY, 1e300][r.below(4)]
                    } else {
                        0.0
                    },
                    stop: r.chance(0.5).then(|| if wild { -5.0 } else { 100.0 + 1e3 * r.unit() }),
                },
                1 => Op::ExitInit,
                2..=4 => {
                    let legal_h =
                        [1e-3, 0.01, 0.05, 0.2, 0.2, 0.3, 1.0, 10.0 * r.unit() + 1e-6][r.below(8)];
                    let h = if wild {
                        let bad = [
                            0.0,
                            -0.2,
                            f64::NAN,
                            f64::INFINITY,
                            -f64::INFINITY,
                            f64::MIN_POSITIVE,
                            1e300,
                        ];
                        bad[r.below(bad.len())]
                    } else {
                        legal_h
                    };
                    let t_call = if wild && r.chance(0.3) { t + 1.0 + r.unit() } else { t };
                    Op::DoStep { t: t_call, h }
                }
                5 => Op::GetF64(if wild {
                    vec![r.next() as u32 | 0x8000_0000]
                } else {
                    self.pick_vrs(r, &vars.f64s, n)
                }),
                6 | 7 => {
                    let cands: Vec<Var> =
                        vars.f64s.iter().filter(|v| settable(v) || wild).cloned().collect();
                    let picked: Vec<&Var> = (0..n).filter_map(|_| r.pick(&cands)).collect();
                    let vals = picked
                        .iter()
                        .map(|v| if wild { wild_f64(r, v) } else { legal_f64(r, v) })
                        .collect();
                    Op::SetF64(picked.iter().map(|v| v.vr).collect(), vals)
                }
                8 => {
                    // The wrong type: an Int32 or Boolean reference read as Int32 / Float64.
                    if wild {
                        Op::GetI32(self.pick_vrs(r, &vars.f64s, 1))
                    } else {
                        Op::GetI32(self.pick_vrs(r, &vars.i32s, n))
                    }
                }
                9 => {
                    let cands: Vec<Var> =
                        vars.i32s.iter().filter(|v| settable(v)).cloned().collect();
                    let picked: Vec<&Var> = (0..n).filter_map(|_| r.pick(&cands)).collect();
                    let vals = picked
                        .iter()
                        .map(|v| {
                            if wild {
                                [i32::MIN, i32::MAX, -1, 0][r.below(4)]
                            } else {
                                legal_i32(r, v)
                            }
                        })
                        .collect();
                    Op::SetI32(picked.iter().map(|v| v.vr).collect(), vals)
                }
                10 => {
                    if r.chance(0.5) {
                        Op::GetBool(self.pick_vrs(r, &vars.bools, n))
                    } else {
                        let cands: Vec<Var> = vars
                            .bools
                            .iter()
                            // Test hooks (a deliberate panic) are for their own tests.
                            .filter(|v| settable(v) && !v.name.starts_with("test_"))
                            .cloned()
                            .collect();
                        let picked: Vec<&Var> = (0..n).filter_map(|_| r.pick(&cands)).collect();
                        let vals = picked.iter().map(|_| r.chance(0.5)).collect();
                        Op::SetBool(picked.iter().map(|v| v.vr).collect(), vals)
                    }
                }
                11 if wild && self.lib.v3 => {
                    let vrs = self.pick_vrs(r, &vars.f64s, n);
                    let null = r.chance(0.3);
                    let n_values = if null { vrs.len() } else { vrs.len() + 1 + r.below(3) };
                    Op::Counts { set: r.chance(0.5), vrs, n_values, null }
                }
                12 => Op::GetState,
                13 if n_states > 0 => {
                    let i = r.below(n_states);
                    match r.below(3) {
                        0 => Op::SetState(i),
                        1 => Op::FreeState(i),
                        _ => Op::RoundTrip {
                            i,
                            cut: (wild && r.chance(0.5)).then(|| r.below(1 << 20)),
                            flip: (wild && r.chance(0.5)).then(|| r.below(1 << 20)),
                        },
                    }
                }
                14 if r.chance(0.3) => Op::Reset,
                15 => Op::Terminate,
                _ => continue,
            };
            if legal_only && !legal_in(&op, st) {
                continue;
            }
            return op;
        }
    }

    /// One sequence: the calls made and their traces.
    fn sequence(&mut self, seq: u64, r: &mut Rng, replay: Option<&[Op]>) -> (Vec<Op>, Vec<String>) {
        self.start_log(seq, replay.is_some());
        let name = format!("fuzz{seq}");
        let mut inst = match Inst::new(self.lib, Kind::Cs, &name, &self.token, &self.resources) {
            Ok(i) => i,
            Err(e) => {
                self.fail(format!("sequence {seq}: instantiate failed: {e}"));
                return (Vec::new(), Vec::new());
            }
        };
        self.summary.calls += 1;
        let legal_only = r.chance(0.35);
        let len = replay.map_or(5 + r.below(50), <[Op]>::len);
        let (mut st, mut t) = (St::Instantiated, 0.0);
        let mut snaps: Vec<(St, f64)> = Vec::new();
        let mut states = Vec::new();
        let (mut ops, mut traces) = (Vec::new(), Vec::new());
        for k in 0..len {
            let op = match replay {
                Some(ops) => ops[k].clone(),
                None => self.next_op(r, st, t, legal_only, states.len()),
            };
            self.log_call(seq, k, &op);
            inst.take_log();
            let d = self.call(&mut inst, &op, &mut states);
            let logged = inst.take_log();
            traces.push(format!("{}|{}", d.status, d.trace));
            if d.status != 99 {
                let (next, ok) = self.expect(&op, st, t, d.status, &logged, &snaps, seq, k);
                if !ok {
                    break;
                }
                match (&op, d.status <= 1) {
                    (Op::EnterInit { start, .. }, true) => t = *start,
                    (Op::DoStep { t: t0, h }, true) => t = t0 + h,
                    (Op::GetState, true) => snaps.push((st, t)),
                    (Op::RoundTrip { i, .. }, true) => snaps.push(snaps[*i]),
                    (Op::SetState(i), true) => t = snaps[*i].1,
                    (Op::Reset, true) => t = 0.0,
                    _ => {}
                }
                st = next;
            }
            ops.push(op);
        }
        (ops, traces)
    }

    /// Checks the status of `op` made in state `st`; returns the next state and whether
    /// to go on.
    #[allow(clippy::too_many_arguments)]
    fn expect(
        &mut self,
        op: &Op,
        st: St,
        t: f64,
        status: u32,
        logged: &[String],
        snaps: &[(St, f64)],
        seq: u64,
        k: usize,
    ) -> (St, bool) {
        let what = format!("sequence {seq} call {k} {op:?} in {st:?}");
        if status > 3 {
            self.fail(format!(
                "{what}: status {} (never allowed here)",
                crate::ffi::status_name(status)
            ));
            return (st, false);
        }
        let must_fail = must_fail(op, st, t, &self.vars.all_vrs);
        if must_fail && status != 3 {
            self.fail(format!(
                "{what}: {} where the standard's state machine or the arguments require Error",
                crate::ffi::status_name(status)
            ));
            return (st, false);
        }
        if status == 3 && logged.is_empty() {
            self.fail(format!("{what}: Error without a logged message"));
        }
        if status == 3 {
            return (St::Error, true);
        }
        let next = match op {
            Op::EnterInit { .. } => St::Init,
            Op::ExitInit => St::Step,
            Op::Terminate => St::Terminated,
            Op::Reset => St::Instantiated,
            Op::SetState(i) => snaps[*i].0,
            _ => st,
        };
        (next, true)
    }
}

/// Whether the standard (and the arguments) require the call to fail in state `st`.
fn must_fail(op: &Op, st: St, t: f64, all_vrs: &[u32]) -> bool {
    let unknown = |vrs: &[u32]| vrs.iter().any(|v| !all_vrs.contains(v));
    let in_error = st == St::Error;
    match op {
        Op::EnterInit { start, stop } => {
            st != St::Instantiated
                || !start.is_finite()
                || stop.is_some_and(|s| s.partial_cmp(start).is_none_or(std::cmp::Ordering::is_lt))
        }
        Op::ExitInit => st != St::Init,
        Op::DoStep { t: t0, h } => {
            st != St::Step
                || !(h.is_finite() && *h > 0.0)
                || (t0 - t).abs() > 1e-9 * t.abs().max(1.0)
        }
        Op::GetF64(vrs) | Op::GetI32(vrs) | Op::GetBool(vrs) => unknown(vrs),
        Op::SetF64(vrs, v) => in_error || unknown(vrs) || v.iter().any(|x| !x.is_finite()),
        Op::SetI32(vrs, _) | Op::SetBool(vrs, _) => in_error || unknown(vrs),
        Op::Counts { vrs, n_values, null, .. } => {
            (*null && !vrs.is_empty()) || *n_values != vrs.len()
        }
        Op::GetState => in_error,
        Op::RoundTrip { cut, flip, .. } => cut.is_some() || flip.is_some(),
        Op::Terminate => !matches!(st, St::Step),
        Op::SetState(_) | Op::FreeState(_) | Op::Reset => false,
    }
}

/// Whether a call is legal in `st` with its arguments (the legal-only sequences).
fn legal_in(op: &Op, st: St) -> bool {
    match op {
        Op::EnterInit { start, .. } => st == St::Instantiated && *start == 0.0,
        Op::ExitInit => st == St::Init,
        Op::DoStep { h, .. } => st == St::Step && h.is_finite() && *h > 0.0,
        Op::Terminate => st == St::Step,
        Op::Counts { .. } => false,
        Op::RoundTrip { cut, flip, .. } => cut.is_none() && flip.is_none() && st != St::Error,
        Op::Reset | Op::SetState(_) | Op::FreeState(_) => true,
        Op::GetF64(_) | Op::GetI32(_) | Op::GetBool(_) => true,
        _ => st != St::Error,
    }
}

fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325, |h, &x| (h ^ u64::from(x)).wrapping_mul(0x0100_0000_01b3))
}

/// Runs `calls` fuzzed calls (about) on the FMU archive `fmu` with `seed`, writing the
/// sequence in progress to `calls_log`.
///
/// # Errors
/// The archive cannot be opened.
pub fn fuzz(fmu: &Path, seed: u64, calls: u64, calls_log: &Path) -> Result<Summary, String> {
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    uavtrack_master::fmu::extract_archive(fmu, dir.path()).map_err(|e| e.to_string())?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .map_err(|e| e.to_string())?;
    let doc = roxmltree::Document::parse(&xml).map_err(|e| e.to_string())?;
    let m: Model = crate::model::read(&doc);
    let cs = m.cs.as_ref().ok_or("no Co-Simulation interface")?;
    let p = crate::binary::library_path(dir.path(), &m, &cs.model_identifier)
        .ok_or("no binary for this platform")?;
    let lib = Lib::open(&p, m.v3)?;
    let of = |ty: &[&str]| {
        m.vars
            .iter()
            .filter(|v| ty.contains(&v.ty.as_str()) && v.causality != "independent")
            .cloned()
            .collect::<Vec<_>>()
    };
    let vars = Vars {
        f64s: of(&["Float64", "Real"]),
        i32s: of(&["Int32", "Integer"]),
        bools: of(&["Boolean"]),
        all_vrs: m.vars.iter().map(|v| v.vr).collect(),
    };
    let mut fz = Fuzzer {
        lib: &lib,
        token: m.token.clone(),
        resources: dir.path().join("resources"),
        vars,
        calls_log: std::fs::File::create(calls_log).map_err(|e| e.to_string())?,
        summary: Summary::default(),
    };
    let mut r = Rng(seed);
    let mut seq = 0;
    while fz.summary.calls < calls && fz.summary.failures.is_empty() {
        let (ops, traces) = fz.sequence(seq, &mut r, None);
        fz.summary.sequences += 1;
        // Replay on a fresh instance: the same statuses, values and state bytes.
        if r.chance(0.5) || !traces.iter().any(|t| t.starts_with('3')) {
            let (_, again) = fz.sequence(seq, &mut r.clone(), Some(&ops));
            fz.summary.replayed += 1;
            if let Some(k) = traces.iter().zip(&again).position(|(a, b)| a != b) {
                let msg = format!(
                    "sequence {seq}: replayed on a fresh instance, call {k} ({:?}) differs: {} then {}",
                    ops[k], traces[k], again[k]
                );
                fz.fail(msg);
            }
        }
        seq += 1;
    }
    Ok(fz.summary)
}

/// The hidden child mode `fmu-check --fuzz-child FMU SEED CALLS CALLS_LOG`: prints the
/// summary as one JSON line; exit 1 on a violation.
pub fn child_main(args: &[std::ffi::OsString]) -> std::process::ExitCode {
    let a: Vec<String> = args.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    let [fmu, seed, calls, log] = a.as_slice() else {
        eprintln!("usage: fmu-check --fuzz-child FMU SEED CALLS CALLS_LOG");
        return std::process::ExitCode::from(2);
    };
    let (Ok(seed), Ok(calls)) = (seed.parse(), calls.parse()) else {
        eprintln!("--fuzz-child: SEED and CALLS are integers");
        return std::process::ExitCode::from(2);
    };
    match fuzz(Path::new(fmu), seed, calls, Path::new(log)) {
        Ok(s) => {
            println!("{}", serde_json::to_string(&s).unwrap_or_default());
            std::process::ExitCode::from(u8::from(!s.failures.is_empty()))
        }
        Err(e) => {
            eprintln!("--fuzz-child: {e}");
            std::process::ExitCode::from(2)
        }
    }
}
