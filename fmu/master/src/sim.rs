//! Building and stepping a co-simulation from a [`Scenario`].
//!
//! # Setup (in declared instance order)
//!
//! For each instance: resolve its archive ([`crate::locate`]), instantiate it for
//! Co-Simulation (logging on), set its parameters — the scenario's, then
//! [`derive_seed`] for every seed parameter the scenario leaves unset, then the scenario's
//! [`ParameterScale`](crate::scenario::ParameterScale)s of the instance (each parameter's scenario value or FMU start value
//! times the factor; only when the factor is not 1) — set its
//! constant inputs, enter and leave initialization mode (start time 0). Then every
//! parameter is read back for [`RunInfo`]. Connections are expanded (`[*]` over every slot
//! index both variables exist for) and type-checked: output → input of the same type,
//! every input driven at most once and never also a constant input.
//!
//! # Stepping (documented order, deterministic)
//!
//! Time is an integer tick count: t_n = n · step_s. At macro step n (from t_n to t_n+1),
//! an instance whose step is k macro steps is *due* when n is a multiple of k. The
//! scenario's `stepping` chooses what a due instance's connected inputs are:
//!
//! - **Gauss–Seidel** (`stepping = "gauss-seidel"`, the default): the due instances are
//!   visited in declared order, each gets its inputs from the sources' latest outputs —
//!   those at t_n for sources later in the order (or not due), those after their step for
//!   sources earlier in the order — then `doStep(t_n, step_s_i)`, then its outputs are
//!   read. A connection from an earlier to a later instance has no delay; one from a later
//!   to an earlier instance is one macro step late. E.g. tracker before vehicle: the
//!   command computed from the state at t_n drives the vehicle over [t_n, t_n+1] (the state
//!   reaches the tracker one step late, as it would a sampled controller), exactly
//!   `uavtrack_models::tracking::sim::run`.
//! - **Jacobi** (`stepping = "jacobi"`): every due instance gets its inputs from the
//!   outputs at t_n, then all due instances step, then all outputs are read. Every
//!   connection is one macro step late, whatever the order, and the declared order no
//!   longer matters; this is what masters that step all FMUs "in parallel" do (Ecos,
//!   for one), so with it this master reproduces their trajectories. In the tracking loop
//!   the command now also reaches the vehicle one step late: the vehicle flies [t_n, t_n+1]
//!   on the command computed from the state at t_n−1.
//!
//! After the macro step every instance's outputs form the snapshot at t_n+1 (an instance
//! stepping k > 1 macro steps shows the outputs of its last step until its next one). The
//! snapshot at t = 0 is taken after initialization; the first step's inputs are those
//! outputs in both orders.
//!
//! Same scenario and seed give bit-identical snapshots; FMI 2.0 and 3.0 archives of the
//! same FMUs give identical snapshots (tested).

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::fmu::{Causality, FmiVersion, FmuError, FmuInstance, LogMessage, VarInfo, VarType};
use crate::locate::{self, NotFound};
use crate::scenario::{InstanceSpec, Scenario, ScenarioError, Stepping, derive_seed, is_seed_name};
use crate::sink::{FmuInfo, InputSource, RunInfo, Sink, SinkError, Snapshot, Value};

/// Options of a run that are not part of the scenario.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SimOptions {
    /// Directory with `fmi3/` and `fmi2/` archives (`--fmu-dir`); see [`crate::locate`].
    pub fmu_dir: Option<PathBuf>,
    /// Software version recorded in [`RunInfo`] (default `uavtrack-master <version>`).
    pub software_version: Option<String>,
}

/// What can go wrong building or running a simulation.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// A bad scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// An FMU that is not there.
    #[error(transparent)]
    NotFound(#[from] NotFound),
    /// An FMU that cannot be loaded, or an FMI call that failed.
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// A connection that does not fit the FMUs.
    #[error("connection {from} -> {to}: {reason}")]
    Connection {
        /// As written.
        from: String,
        /// As written.
        to: String,
        /// Why.
        reason: String,
    },
    /// The sink failed.
    #[error("recording at t = {time_s} s: {source}")]
    Sink {
        /// Time of the sample (or of start/finish).
        time_s: f64,
        /// The sink's error.
        source: SinkError,
    },
}

/// Summary of a finished run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSummary {
    /// Macro steps taken.
    pub macro_steps: u64,
    /// Snapshots handed to the sink (macro steps + 1).
    pub samples: u64,
    /// Stop time, s.
    pub stop_time_s: f64,
    /// Every instance's collected log messages.
    pub messages: BTreeMap<String, Vec<LogMessage>>,
}

/// Reads a set of variables of one instance in one call per type.
#[derive(Default, Debug)]
struct Batch {
    f64_vr: Vec<u32>,
    f64_pos: Vec<usize>,
    i32_vr: Vec<u32>,
    i32_pos: Vec<usize>,
    bool_vr: Vec<u32>,
    bool_pos: Vec<usize>,
    str_vr: Vec<u32>,
    str_pos: Vec<usize>,
}

impl Batch {
    fn push(&mut self, ty: VarType, vr: u32, pos: usize) {
        let (v, p) = match ty {
            VarType::Float64 => (&mut self.f64_vr, &mut self.f64_pos),
            VarType::Int32 => (&mut self.i32_vr, &mut self.i32_pos),
            VarType::Boolean => (&mut self.bool_vr, &mut self.bool_pos),
            VarType::String => (&mut self.str_vr, &mut self.str_pos),
        };
        v.push(vr);
        p.push(pos);
    }
}

/// Scratch buffers for batched FMI calls.
#[derive(Default, Debug)]
struct Scratch {
    f: Vec<f64>,
    i: Vec<i32>,
    b: Vec<bool>,
    s: Vec<String>,
}

#[derive(Debug)]
struct Slot {
    fmu: FmuInstance,
    ratio: u64,
    step_s: f64,
    /// Output names in name order (= snapshot order) and their latest values.
    out_names: Vec<String>,
    cache: Vec<Value>,
    outputs: Batch,
    /// Connected inputs: destination batch (pos = index into `sources`).
    inputs: Batch,
    /// (source slot, position in its cache) per connected input.
    sources: Vec<(usize, usize)>,
}

/// A built simulation, initialized and ready to run.
#[derive(Debug)]
pub struct Simulation {
    slots: Vec<Slot>,
    info: RunInfo,
    macro_step_s: f64,
    macro_steps: u64,
    stepping: Stepping,
}

fn read_outputs(slot: &mut Slot, sc: &mut Scratch) -> Result<(), FmuError> {
    let b = &slot.outputs;
    if !b.f64_vr.is_empty() {
        sc.f.resize(b.f64_vr.len(), 0.0);
        slot.fmu.get_f64(&b.f64_vr, &mut sc.f)?;
        for (&p, &x) in b.f64_pos.iter().zip(&sc.f) {
            slot.cache[p] = Value::Real(x);
        }
    }
    if !b.i32_vr.is_empty() {
        sc.i.resize(b.i32_vr.len(), 0);
        slot.fmu.get_i32(&b.i32_vr, &mut sc.i)?;
        for (&p, &x) in b.i32_pos.iter().zip(&sc.i) {
            slot.cache[p] = Value::Int(i64::from(x));
        }
    }
    if !b.bool_vr.is_empty() {
        sc.b.resize(b.bool_vr.len(), false);
        slot.fmu.get_bool(&b.bool_vr, &mut sc.b)?;
        for (&p, &x) in b.bool_pos.iter().zip(&sc.b) {
            slot.cache[p] = Value::Bool(x);
        }
    }
    if !b.str_vr.is_empty() {
        sc.s.resize(b.str_vr.len(), String::new());
        slot.fmu.get_str(&b.str_vr, &mut sc.s)?;
        for (&p, x) in b.str_pos.iter().zip(&sc.s) {
            slot.cache[p] = Value::Str(x.clone());
        }
    }
    Ok(())
}

fn write_inputs(slots: &mut [Slot], i: usize, sc: &mut Scratch) -> Result<(), FmuError> {
    // Gather from the caches first (immutable), then set on slot i.
    let src = |slots: &[Slot], k: usize| -> Value {
        let (s, p) = slots[i].sources[k];
        slots[s].cache[p].clone()
    };
    sc.f.clear();
    for &k in &slots[i].inputs.f64_pos {
        sc.f.push(src(slots, k).as_f64().unwrap_or(f64::NAN));
    }
    sc.i.clear();
    for &k in &slots[i].inputs.i32_pos {
        sc.i.push(src(slots, k).as_i64().unwrap_or(0) as i32);
    }
    sc.b.clear();
    for &k in &slots[i].inputs.bool_pos {
        sc.b.push(src(slots, k).as_bool().unwrap_or(false));
    }
    sc.s.clear();
    for &k in &slots[i].inputs.str_pos {
        sc.s.push(match src(slots, k) {
            Value::Str(s) => s,
            v => v.to_text(),
        });
    }
    let slot = &mut slots[i];
    let b = &slot.inputs;
    if !b.f64_vr.is_empty() {
        slot.fmu.set_f64(&b.f64_vr, &sc.f)?;
    }
    if !b.i32_vr.is_empty() {
        slot.fmu.set_i32(&b.i32_vr, &sc.i)?;
    }
    if !b.bool_vr.is_empty() {
        slot.fmu.set_bool(&b.bool_vr, &sc.b)?;
    }
    if !b.str_vr.is_empty() {
        slot.fmu.set_str(&b.str_vr, &sc.s)?;
    }
    Ok(())
}

/// Expands the variable parts of a connection (`target[*].x_meas_m`) against the variables
/// of its two FMUs: the (from, to) variable names for every slot index present in both, in
/// index order; a name without `[*]` as it is.
#[must_use]
pub fn expand_connection(
    from_var: &str,
    to_var: &str,
    from: &BTreeMap<String, VarInfo>,
    to: &BTreeMap<String, VarInfo>,
) -> Vec<(String, String)> {
    let Some((fp, fs)) = from_var.split_once("[*]") else {
        return vec![(from_var.to_owned(), to_var.to_owned())];
    };
    let Some((tp, ts)) = to_var.split_once("[*]") else {
        return Vec::new();
    };
    let mut idx: Vec<u32> = from
        .keys()
        .filter_map(|n| {
            let rest = n.strip_prefix(fp)?.strip_prefix('[')?;
            let (i, tail) = rest.split_once(']')?;
            (tail == fs).then(|| i.parse().ok())?
        })
        .collect();
    idx.sort_unstable();
    idx.into_iter()
        .map(|i| (format!("{fp}[{i}]{fs}"), format!("{tp}[{i}]{ts}")))
        .filter(|(_, t)| to.contains_key(t))
        .collect()
}

impl Simulation {
    /// Loads, instantiates, parameterizes and initializes every instance of `scenario`.
    ///
    /// # Errors
    /// Scenario, FMU location, load, parameter, connection and initialization errors.
    pub fn new(scenario: &Scenario, options: &SimOptions) -> Result<Self, MasterError> {
        scenario.validate()?;
        let version = scenario.fmi_version;
        let mut slots: Vec<Slot> = Vec::with_capacity(scenario.instances.len());
        let mut infos = Vec::new();
        for spec in &scenario.instances {
            let path = locate::resolve(
                &spec.name,
                &spec.fmu,
                version,
                options.fmu_dir.as_deref(),
                scenario.base_dir.as_deref(),
            )?;
            let mut fmu = FmuInstance::instantiate(&spec.name, &path, version)?;
            let params = resolved_parameters(scenario, spec, &mut fmu)?;
            for (name, v) in &params {
                fmu.set_value(name, v)?;
            }
            for (name, v) in &spec.inputs {
                let info = fmu.var(name, Some(Causality::Input))?;
                if info.causality != Causality::Input {
                    return Err(FmuError::BadValue {
                        instance: spec.name.clone(),
                        variable: name.clone(),
                        reason: "is not an input (constant inputs must be inputs)".to_owned(),
                    }
                    .into());
                }
                set_any(&mut fmu, name, v)?;
            }
            fmu.enter_initialization(0.0)?;
            fmu.exit_initialization()?;
            let mut parameters = BTreeMap::new();
            let names: Vec<String> =
                fmu.names(Causality::Parameter).into_iter().map(str::to_owned).collect();
            for n in names {
                let v = fmu.get_value(&n)?;
                parameters.insert(n, v);
            }
            let inputs = fmu
                .variables()
                .iter()
                .filter(|(_, v)| v.causality == Causality::Input)
                .map(|(n, v)| {
                    let source = spec.inputs.get(n).map_or_else(
                        || InputSource::Start(v.start.clone()),
                        |c| InputSource::Constant(c.clone()),
                    );
                    (n.clone(), source)
                })
                .collect();
            infos.push(FmuInfo {
                instance: spec.name.clone(),
                model_identifier: fmu.model_identifier().to_owned(),
                fmi_version: version,
                instantiation_token: fmu.instantiation_token().to_owned(),
                path: path.display().to_string(),
                step_s: spec.step_s,
                parameters,
                inputs,
            });
            let out_names: Vec<String> =
                fmu.names(Causality::Output).into_iter().map(str::to_owned).collect();
            let mut outputs = Batch::default();
            for (p, n) in out_names.iter().enumerate() {
                let v = &fmu.variables()[n];
                outputs.push(v.ty, v.vr, p);
            }
            let cache = vec![Value::Real(f64::NAN); out_names.len()];
            slots.push(Slot {
                fmu,
                ratio: scenario.ratio(spec).map_err(|reason| ScenarioError::Invalid {
                    scenario: scenario.name.clone(),
                    reason,
                })?,
                step_s: spec.step_s,
                out_names,
                cache,
                outputs,
                inputs: Batch::default(),
                sources: Vec::new(),
            });
        }
        // Connections.
        let names: Vec<String> = slots.iter().map(|s| s.fmu.name().to_owned()).collect();
        let index = |name: &str| names.iter().position(|s| s == name);
        let mut driven: BTreeMap<(usize, String), String> = BTreeMap::new();
        for c in &scenario.connections {
            let err = |reason: String| MasterError::Connection {
                from: c.from.clone(),
                to: c.to.clone(),
                reason,
            };
            let (fi, fv) = c.from.split_once('.').ok_or_else(|| err("no `.`".to_owned()))?;
            let (ti, tv) = c.to.split_once('.').ok_or_else(|| err("no `.`".to_owned()))?;
            let (Some(fs), Some(ts)) = (index(fi), index(ti)) else {
                return Err(err("unknown instance".to_owned()));
            };
            let pairs =
                expand_connection(fv, tv, slots[fs].fmu.variables(), slots[ts].fmu.variables());
            if pairs.is_empty() {
                return Err(err("no matching variables in the two FMUs".to_owned()));
            }
            for (a, b) in pairs {
                let av = slots[fs].fmu.var(&a, Some(Causality::Output))?.clone();
                let bv = slots[ts].fmu.var(&b, Some(Causality::Input))?.clone();
                if av.causality != Causality::Output {
                    return Err(err(format!("{fi}.{a} is not an output")));
                }
                if bv.causality != Causality::Input {
                    return Err(err(format!("{ti}.{b} is not an input")));
                }
                if av.ty != bv.ty {
                    return Err(err(format!(
                        "{fi}.{a} is {} but {ti}.{b} is {}",
                        av.ty.name(),
                        bv.ty.name()
                    )));
                }
                if scenario.instances[ts].inputs.contains_key(&b) {
                    return Err(err(format!("{ti}.{b} is also a constant input")));
                }
                if let Some(prev) = driven.insert((ts, b.clone()), format!("{fi}.{a}")) {
                    return Err(err(format!("{ti}.{b} is already driven by {prev}")));
                }
                infos[ts].inputs.insert(b.clone(), InputSource::Connection(format!("{fi}.{a}")));
                let pos = slots[fs]
                    .out_names
                    .binary_search(&a)
                    .map_err(|_| err(format!("{fi}.{a} is not among the outputs")))?;
                let k = slots[ts].sources.len();
                slots[ts].sources.push((fs, pos));
                slots[ts].inputs.push(bv.ty, bv.vr, k);
            }
        }
        let info = RunInfo {
            scenario_name: scenario.name.clone(),
            scenario_kind: scenario.kind.clone(),
            scenario_toml: scenario.to_toml(),
            seed: scenario.seed,
            start_time_s: 0.0,
            stop_time_s: scenario.macro_steps() as f64 * scenario.step_s,
            step_s: scenario.step_s,
            software_version: options
                .software_version
                .clone()
                .unwrap_or_else(|| format!("uavtrack-master {}", env!("CARGO_PKG_VERSION"))),
            fmus: infos,
        };
        Ok(Self {
            slots,
            info,
            macro_step_s: scenario.step_s,
            macro_steps: scenario.macro_steps(),
            stepping: scenario.stepping,
        })
    }

    /// What a sink is told before the first sample.
    #[must_use]
    pub fn run_info(&self) -> &RunInfo {
        &self.info
    }

    /// FMI version of the loaded archives.
    #[must_use]
    pub fn fmi_version(&self) -> FmiVersion {
        self.slots.first().map_or(FmiVersion::V3, |s| s.fmu.version())
    }

    /// Runs to the stop time: [`Sink::start`], a [`Sink::sample`] at t = 0 and after every
    /// macro step, [`Sink::finish`]; `progress` gets the fraction done (0 to 1, at most
    /// ~1000 calls, the last with 1.0). Every instance is terminated at the end.
    ///
    /// # Errors
    /// An FMI call that fails (naming instance, call and time, with the FMU's messages);
    /// a sink error.
    pub fn run(
        mut self,
        sink: &mut dyn Sink,
        progress: &mut dyn FnMut(f64),
    ) -> Result<RunSummary, MasterError> {
        let sink_err = |time_s: f64| move |source: SinkError| MasterError::Sink { time_s, source };
        sink.start(&self.info).map_err(sink_err(0.0))?;
        let mut sc = Scratch::default();
        for slot in &mut self.slots {
            read_outputs(slot, &mut sc)?;
        }
        let mut snap = Snapshot { time_s: 0.0, outputs: BTreeMap::new() };
        for slot in &self.slots {
            let m: BTreeMap<String, Value> =
                slot.out_names.iter().cloned().zip(slot.cache.iter().cloned()).collect();
            snap.outputs.insert(slot.fmu.name().to_owned(), m);
        }
        sink.sample(&snap).map_err(sink_err(0.0))?;
        let n_steps = self.macro_steps;
        let every = (n_steps / 1000).max(1);
        progress(0.0);
        for n in 0..n_steps {
            let t = n as f64 * self.macro_step_s;
            match self.stepping {
                Stepping::GaussSeidel => {
                    for i in 0..self.slots.len() {
                        if n % self.slots[i].ratio != 0 {
                            continue;
                        }
                        write_inputs(&mut self.slots, i, &mut sc)?;
                        let h = self.slots[i].step_s;
                        self.slots[i].fmu.do_step(t, h)?;
                        read_outputs(&mut self.slots[i], &mut sc)?;
                    }
                }
                Stepping::Jacobi => {
                    // Every input from the outputs at t_n: set them all before any step.
                    for i in 0..self.slots.len() {
                        if n % self.slots[i].ratio == 0 {
                            write_inputs(&mut self.slots, i, &mut sc)?;
                        }
                    }
                    for slot in &mut self.slots {
                        if n % slot.ratio == 0 {
                            slot.fmu.do_step(t, slot.step_s)?;
                        }
                    }
                    for slot in &mut self.slots {
                        if n % slot.ratio == 0 {
                            read_outputs(slot, &mut sc)?;
                        }
                    }
                }
            }
            let t_next = (n + 1) as f64 * self.macro_step_s;
            snap.time_s = t_next;
            for slot in &self.slots {
                if let Some(m) = snap.outputs.get_mut(slot.fmu.name()) {
                    for (dst, src) in m.values_mut().zip(&slot.cache) {
                        dst.clone_from(src);
                    }
                }
            }
            sink.sample(&snap).map_err(sink_err(t_next))?;
            if (n + 1) % every == 0 || n + 1 == n_steps {
                progress((n + 1) as f64 / n_steps as f64);
            }
        }
        let stop = n_steps as f64 * self.macro_step_s;
        let mut messages = BTreeMap::new();
        for slot in &mut self.slots {
            slot.fmu.terminate()?;
            messages.insert(slot.fmu.name().to_owned(), slot.fmu.messages().to_vec());
        }
        sink.finish().map_err(sink_err(stop))?;
        Ok(RunSummary { macro_steps: n_steps, samples: n_steps + 1, stop_time_s: stop, messages })
    }
}

/// The parameters [`Simulation::new`] sets on one instance, by name: the scenario's, then
/// [`derive_seed`] for every Int32 seed parameter (see [`is_seed_name`]) the scenario leaves
/// unset, then the scenario's [`ParameterScale`](crate::ParameterScale)s of the instance
/// applied (each parameter's scenario value, else the FMU's start value read from `fmu`,
/// times the factor; only when the factor is not 1). A writer of another system format
/// (e.g. SSP) sets exactly these and gets the same run.
///
/// # Errors
/// A scaled parameter that is not a number, or that the FMU does not have.
pub fn resolved_parameters(
    scenario: &Scenario,
    spec: &InstanceSpec,
    fmu: &mut FmuInstance,
) -> Result<BTreeMap<String, Value>, FmuError> {
    let mut params = spec.parameters.clone();
    for (name, v) in fmu.variables() {
        if v.causality == Causality::Parameter
            && v.ty == VarType::Int32
            && is_seed_name(name)
            && !params.contains_key(name)
        {
            let s = derive_seed(scenario.seed, &spec.name, name);
            params.insert(name.clone(), Value::Int(i64::from(s)));
        }
    }
    for sc in scenario.scales.iter().filter(|s| s.instance == spec.name && s.factor != 1.0) {
        for q in &sc.parameters {
            let base = match params.get(q) {
                Some(v) => v.as_f64().ok_or_else(|| FmuError::BadValue {
                    instance: spec.name.clone(),
                    variable: q.clone(),
                    reason: format!("{} is not a number", v.to_text()),
                })?,
                None => fmu.get_value(q)?.as_f64().unwrap_or(f64::NAN),
            };
            params.insert(q.clone(), Value::Real(base * sc.factor));
        }
    }
    Ok(params)
}

/// Sets any variable (parameter or input) from a [`Value`] with the same conversions as
/// [`FmuInstance::set_value`].
fn set_any(fmu: &mut FmuInstance, name: &str, v: &Value) -> Result<(), FmuError> {
    let info = fmu.var(name, None)?.clone();
    let bad = |reason: String| FmuError::BadValue {
        instance: fmu.name().to_owned(),
        variable: name.to_owned(),
        reason,
    };
    match (info.ty, v) {
        (VarType::Float64, Value::Real(x)) => fmu.set_f64(&[info.vr], &[*x]),
        (VarType::Float64, Value::Int(x)) => fmu.set_f64(&[info.vr], &[*x as f64]),
        (VarType::Int32, Value::Int(x)) => {
            let x = i32::try_from(*x).map_err(|_| bad(format!("{x} is outside Int32")))?;
            fmu.set_i32(&[info.vr], &[x])
        }
        (VarType::Boolean, Value::Bool(b)) => fmu.set_bool(&[info.vr], &[*b]),
        (VarType::String, Value::Str(s)) => fmu.set_str(&[info.vr], std::slice::from_ref(s)),
        (ty, v) => Err(bad(format!("is {}, got {}", ty.name(), v.to_text()))),
    }
}

/// Builds and runs `scenario` in one call (see [`Simulation::new`] and
/// [`Simulation::run`]).
///
/// # Errors
/// See those.
pub fn run(
    scenario: &Scenario,
    options: &SimOptions,
    sink: &mut dyn Sink,
    progress: &mut dyn FnMut(f64),
) -> Result<RunSummary, MasterError> {
    Simulation::new(scenario, options)?.run(sink, progress)
}
