//! The safe core of one FMU instance: state machine, checked getters and setters,
//! time keeping, FMU state snapshots and their byte format. No C types, no `unsafe`.

use std::borrow::Cow;
use std::ffi::{CString, c_char, c_void};

use crate::log::{Logger, Status};
use crate::model::{
    Causality, FmiVersion, FmuModel, Initial, InstantiateContext, InterfaceType, Start,
    StepOutcome, ValueRef, VarType, Variability, Variable,
};
use crate::table::validate_variables;

/// The states of an instance (FMI 3.0 names; FMI 2.0 maps onto the same set:
/// stepComplete = StepMode).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// Created; start values set; parameters may be changed.
    Instantiated,
    /// Between enter and exit initialization mode.
    InitializationMode,
    /// Co-Simulation: stepping.
    StepMode,
    /// Model Exchange: event mode (after initialization, or entered from continuous time).
    EventMode,
    /// Model Exchange: the master integrates.
    ContinuousTimeMode,
    /// After terminate: only getters, reset and free.
    Terminated,
    /// A call failed: only getters, set FMU state, reset and free.
    Error,
}

impl State {
    const fn bit(self) -> u8 {
        match self {
            Self::Instantiated => 1,
            Self::InitializationMode => 2,
            Self::StepMode => 4,
            Self::EventMode => 8,
            Self::ContinuousTimeMode => 16,
            Self::Terminated => 32,
            Self::Error => 64,
        }
    }

    const fn code(self) -> u8 {
        match self {
            Self::Instantiated => 0,
            Self::InitializationMode => 1,
            Self::StepMode => 2,
            Self::EventMode => 3,
            Self::ContinuousTimeMode => 4,
            Self::Terminated => 5,
            Self::Error => 6,
        }
    }

    fn from_code(c: u8) -> Option<Self> {
        [
            Self::Instantiated,
            Self::InitializationMode,
            Self::StepMode,
            Self::EventMode,
            Self::ContinuousTimeMode,
            Self::Terminated,
            Self::Error,
        ]
        .into_iter()
        .find(|s| s.code() == c)
    }
}

/// A set of states, as a bit mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateSet(u8);

impl StateSet {
    /// Every state.
    pub const ANY: Self = Self(0x7f);
    /// Every state but Error.
    pub const NOT_ERROR: Self = Self(0x7f & !State::Error.bit());
    /// Model Exchange evaluation states (derivatives, states, nominals).
    pub const ME_EVAL: Self = Self::of(&[
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
    ]);

    /// The set of the given states.
    #[must_use]
    pub const fn of(states: &[State]) -> Self {
        let mut b = 0;
        let mut i = 0;
        while i < states.len() {
            b |= states[i].bit();
            i += 1;
        }
        Self(b)
    }

    /// Whether `s` is in the set.
    #[must_use]
    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

/// The layer's own part of an instance's state (saved with the model in snapshots).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LayerState {
    pub(crate) state: State,
    pub(crate) time_s: f64,
    pub(crate) start_time_s: f64,
    pub(crate) stop_time_s: Option<f64>,
    pub(crate) terminate_requested: bool,
}

impl LayerState {
    const fn fresh() -> Self {
        Self {
            state: State::Instantiated,
            time_s: 0.0,
            start_time_s: 0.0,
            stop_time_s: None,
            terminate_requested: false,
        }
    }
}

const INSTANCE_MAGIC: u64 = 0x5541_5654_494e_5354; // "UAVTINST"
/// Largest serialized FMU state accepted by `fmi3DeserializeFMUState` /
/// `fmi2DeSerializeFMUstate`, bytes (1 GiB): larger bytes are refused with an Error status
/// before any of them is read. A model's own `deserialize` checks every count it reads
/// against the bytes left (see [`crate::ByteReader`]), so it allocates at most about the
/// size of the state it is given.
pub const MAX_SERIALIZED_STATE_BYTES: usize = 1 << 30;

fn check_state_size(len: usize, limit: usize) -> Result<(), String> {
    if len > limit {
        return Err(format!(
            "serialized FMU state of {len} bytes refused: more than the limit of {limit} bytes \
             this FMU deserializes"
        ));
    }
    Ok(())
}

const SERIAL_MAGIC: &[u8; 8] = b"UAVTFMUS";
const SERIAL_VERSION: u16 = 2;

/// A saved FMU state: a clone of the model and of the layer state.
#[derive(Debug, Clone)]
pub struct Snapshot<M> {
    token: &'static str,
    model: M,
    layer: LayerState,
}

/// Relative tolerance of the communication point check in `do_step`.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// One FMU instance: the model plus the layer's state machine, logger and caches.
/// Everything the instance allocates is owned here and freed with it: the variable
/// table, the strings and the FMU states handed to the master.
pub struct Instance<M: FmuModel> {
    pub(crate) magic: u64,
    model: M,
    pub(crate) log: Logger,
    ctx: InstantiateContext,
    layer: LayerState,
    /// The model's variable table (built by [`FmuModel::variables`] at instantiation).
    vars: Cow<'static, [Variable]>,
    /// `(vr, index into the table)`, sorted by vr.
    index: Vec<(ValueRef, usize)>,
    states: Vec<ValueRef>,
    derivatives: Vec<ValueRef>,
    /// Strings handed out by the last string getter (valid until the next one).
    strings: Vec<CString>,
    /// FMU states handed out by get / deserialize FMU state, until the master frees
    /// them — or the instance is freed: FMI's freeInstance frees all memory the
    /// instance allocated, and a state cannot be freed through a freed instance. The
    /// master's FMU state pointer is the address of the boxed snapshot, only ever
    /// compared, never dereferenced.
    fmu_states: Vec<Box<Snapshot<M>>>,
}

impl<M: FmuModel> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("model", &M::INFO.model_name)
            .field("instance_name", &self.ctx.instance_name)
            .field("state", &self.layer.state)
            .field("time_s", &self.layer.time_s)
            .finish_non_exhaustive()
    }
}

fn fmt_f64(v: f64) -> String {
    format!("{v:?}")
}

impl<M: FmuModel> Instance<M> {
    /// Creates an instance: checks the token, the table and the interface, creates
    /// the model and applies the start values.
    ///
    /// # Errors
    /// The logger (to report with) and the message.
    pub fn instantiate(
        ctx: InstantiateContext,
        token: &str,
        mut log: Logger,
    ) -> Result<Self, (Logger, String)> {
        if token != M::INFO.instantiation_token {
            let msg = format!(
                "instantiation token / GUID \"{token}\" does not match \"{}\" of model {}",
                M::INFO.instantiation_token,
                M::INFO.model_name
            );
            return Err((log, msg));
        }
        let vars = M::variables();
        if let Err(e) = validate_variables::<M>(&vars) {
            return Err((log, format!("invalid variable table: {e}")));
        }
        if ctx.interface == InterfaceType::ModelExchange && !M::INFO.supports_model_exchange {
            return Err((
                log,
                format!("model {} has no Model Exchange interface", M::INFO.model_name),
            ));
        }
        let model = match std::panic::catch_unwind(|| M::new(&ctx)) {
            Ok(Ok(m)) => m,
            Ok(Err(e)) => return Err((log, format!("model creation failed: {e}"))),
            Err(p) => {
                return Err((log, format!("panic in model creation: {}", panic_message(&*p))));
            }
        };
        let mut index: Vec<(ValueRef, usize)> =
            vars.iter().enumerate().map(|(i, v)| (v.vr, i)).collect();
        index.sort_unstable();
        let derivatives: Vec<ValueRef> =
            vars.iter().filter(|v| v.derivative_of.is_some()).map(|v| v.vr).collect();
        let states: Vec<ValueRef> = vars.iter().filter_map(|v| v.derivative_of).collect();
        log.take_worst();
        let mut inst = Self {
            magic: INSTANCE_MAGIC,
            model,
            log,
            ctx,
            layer: LayerState::fresh(),
            vars,
            index,
            states,
            derivatives,
            strings: Vec::new(),
            fmu_states: Vec::new(),
        };
        if let Err(e) = inst.apply_start_values() {
            return Err((inst.log, e));
        }
        Ok(inst)
    }

    pub(crate) fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    pub(crate) fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// The current state.
    #[must_use]
    pub fn state(&self) -> State {
        self.layer.state
    }

    /// The current time, s.
    #[must_use]
    pub fn time_s(&self) -> f64 {
        self.layer.time_s
    }

    /// The model (read-only).
    #[must_use]
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The logger (e.g. to read captured records in tests).
    #[must_use]
    pub fn logger(&self) -> &Logger {
        &self.log
    }

    /// The interface this instance was created for.
    #[must_use]
    pub fn interface(&self) -> InterfaceType {
        self.ctx.interface
    }

    /// The number of continuous states (Model Exchange).
    #[must_use]
    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    fn version_prefix(&self) -> &'static str {
        match self.ctx.fmi_version {
            FmiVersion::V2 => "fmi2",
            FmiVersion::V3 => "fmi3",
        }
    }

    /// Logs `msg` as an error of `fname`, puts the instance into the Error state.
    pub(crate) fn fail(&mut self, fname: &str, msg: &str) -> Status {
        self.layer.state = State::Error;
        self.log.error(&format!("{fname}: {msg}"));
        self.log.take_worst();
        Status::Error
    }

    /// Checks that `fname` may be called in the current state.
    ///
    /// # Errors
    /// "illegal call sequence: ..." otherwise.
    pub fn require(&self, fname: &str, allowed: StateSet) -> Result<(), String> {
        if allowed.contains(self.layer.state) {
            Ok(())
        } else {
            Err(format!("illegal call sequence: {fname} in state {:?}", self.layer.state))
        }
    }

    fn require_interface(&self, fname: &str, it: InterfaceType) -> Result<(), String> {
        if self.ctx.interface == it {
            Ok(())
        } else {
            Err(format!("illegal call: {fname} on a {:?} instance", self.ctx.interface))
        }
    }

    /// Finishes a successful call: Ok, or Warning if a warning was logged.
    pub(crate) fn done(&mut self) -> Status {
        self.log.take_worst()
    }

    fn var(&self, vr: ValueRef) -> Result<&Variable, String> {
        self.index
            .binary_search_by_key(&vr, |&(v, _)| v)
            .map(|i| &self.vars[self.index[i].1])
            .map_err(|_| format!("unknown value reference {vr}"))
    }

    /// The message of a value the model refused (`what` names the kind of value).
    fn refused(&self, what: &str, vr: ValueRef, e: &dyn std::fmt::Display) -> String {
        let name = self.var(vr).map_or("?", |v| &v.name);
        format!("{what} \"{name}\": {e}")
    }

    fn typed_var(&self, vr: ValueRef, ty: VarType) -> Result<&Variable, String> {
        let v = self.var(vr)?;
        if v.ty == ty {
            Ok(v)
        } else {
            Err(format!(
                "value reference {vr} is variable \"{}\" of type {}, not {}",
                v.name,
                v.ty.fmi3_name(),
                ty.fmi3_name()
            ))
        }
    }

    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        use State as S;
        let st = self.layer.state;
        let me = self.ctx.interface == InterfaceType::ModelExchange;
        let ok = match v.causality {
            Causality::Independent | Causality::CalculatedParameter => false,
            Causality::Parameter => match v.variability {
                Variability::Fixed => matches!(st, S::Instantiated | S::InitializationMode),
                Variability::Tunable => {
                    matches!(
                        st,
                        S::Instantiated | S::InitializationMode | S::StepMode | S::EventMode
                    )
                }
                _ => false,
            },
            Causality::Input => match st {
                S::Instantiated | S::InitializationMode | S::StepMode | S::EventMode => true,
                S::ContinuousTimeMode => me && v.variability == Variability::Continuous,
                _ => false,
            },
            Causality::Output | Causality::Local => match v.effective_initial() {
                Some(Initial::Exact) => matches!(st, S::Instantiated | S::InitializationMode),
                Some(Initial::Approx) => st == S::Instantiated,
                _ => false,
            },
        };
        if ok {
            Ok(())
        } else {
            Err(format!(
                "variable \"{}\" (causality {}, variability {}) cannot be set in state {st:?}",
                v.name,
                v.causality.as_str(),
                v.variability.as_str()
            ))
        }
    }

    fn check_range(v: &Variable, x: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!("variable \"{}\": value {} is not finite", v.name, fmt_f64(x)));
        }
        if let Some(min) = v.min {
            if x < min {
                return Err(format!(
                    "variable \"{}\": value {} is below min = {}",
                    v.name,
                    fmt_f64(x),
                    fmt_f64(min)
                ));
            }
        }
        if let Some(max) = v.max {
            if x > max {
                return Err(format!(
                    "variable \"{}\": value {} is above max = {}",
                    v.name,
                    fmt_f64(x),
                    fmt_f64(max)
                ));
            }
        }
        Ok(())
    }

    fn apply_start_values(&mut self) -> Result<(), String> {
        for v in self.vars.iter() {
            if v.effective_initial() == Some(Initial::Calculated) {
                continue;
            }
            let r = match v.start {
                None => Ok(()),
                Some(Start::Float64(x)) => self.model.set_f64(v.vr, x),
                Some(Start::Int32(x)) => self.model.set_i32(v.vr, x),
                Some(Start::Boolean(x)) => self.model.set_bool(v.vr, x),
                Some(Start::String(x)) => self.model.set_str(v.vr, x),
            };
            r.map_err(|e| format!("start value of \"{}\" refused: {e}", v.name))?;
        }
        Ok(())
    }

    fn check_lengths(nvr: usize, nvalues: usize) -> Result<(), String> {
        if nvr == nvalues {
            Ok(())
        } else {
            Err(format!("{nvr} value references but {nvalues} values (all variables are scalars)"))
        }
    }

    // ---------------------------------------------------------------- getters

    /// Reads Float64 (FMI 2.0 Real) variables.
    ///
    /// # Errors
    /// Illegal state, unknown reference, wrong type, length mismatch.
    pub fn get_f64(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [f64],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.typed_var(*vr, VarType::Float64)?;
            *o = if v.causality == Causality::Independent {
                self.layer.time_s
            } else {
                self.model
                    .get_f64(*vr)
                    .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?
            };
        }
        Ok(self.done())
    }

    /// Reads Int32 (FMI 2.0 Integer) variables.
    ///
    /// # Errors
    /// As [`Self::get_f64`].
    pub fn get_i32(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [i32],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.typed_var(*vr, VarType::Int32)?;
            *o = self
                .model
                .get_i32(*vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
        }
        Ok(self.done())
    }

    /// Reads Boolean variables.
    ///
    /// # Errors
    /// As [`Self::get_f64`].
    pub fn get_bool(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [bool],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.typed_var(*vr, VarType::Boolean)?;
            *o = self
                .model
                .get_bool(*vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
        }
        Ok(self.done())
    }

    /// Reads String variables into C string pointers that stay valid until the next
    /// string getter call on this instance (or its reset / free).
    ///
    /// # Errors
    /// As [`Self::get_f64`]; a string with an interior NUL.
    pub fn get_str(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [*const c_char],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        let mut fresh = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::String)?;
            let s = self
                .model
                .get_str(*vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
            fresh.push(
                CString::new(s)
                    .map_err(|_| format!("value of \"{}\" contains a NUL character", v.name))?,
            );
        }
        for (o, c) in out.iter_mut().zip(&fresh) {
            // The heap buffer of a CString does not move when the Vec holding it moves.
            *o = c.as_ptr();
        }
        self.strings = fresh;
        Ok(self.done())
    }

    // ---------------------------------------------------------------- setters

    /// Sets Float64 variables. All values are checked (state, causality, finite,
    /// `[min, max]`) before any is stored; on error nothing changes.
    ///
    /// # Errors
    /// The first violation, naming the variable and the value.
    pub fn set_f64(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[f64],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for (vr, x) in vrs.iter().zip(vals) {
            let v = self.typed_var(*vr, VarType::Float64)?;
            self.check_settable(v)?;
            Self::check_range(v, *x)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.model.set_f64(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets Int32 variables (checked like [`Self::set_f64`]).
    ///
    /// # Errors
    /// The first violation.
    pub fn set_i32(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[i32],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for (vr, x) in vrs.iter().zip(vals) {
            let v = self.typed_var(*vr, VarType::Int32)?;
            self.check_settable(v)?;
            Self::check_range(v, f64::from(*x))?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.model.set_i32(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets Boolean variables.
    ///
    /// # Errors
    /// The first violation.
    pub fn set_bool(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[bool],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::Boolean)?;
            self.check_settable(v)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.model.set_bool(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets String variables.
    ///
    /// # Errors
    /// The first violation.
    pub fn set_str(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[&str],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::String)?;
            self.check_settable(v)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.model.set_str(*vr, x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    // ---------------------------------------------------------------- life cycle

    /// FMI 2.0 `fmi2SetupExperiment`: records start and stop time.
    ///
    /// # Errors
    /// Illegal state, non-finite times, stop before start.
    pub fn setup_experiment(
        &mut self,
        fname: &str,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::Instantiated]))?;
        self.set_times(start_s, stop_s)?;
        Ok(self.done())
    }

    fn set_times(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), String> {
        if !start_s.is_finite() {
            return Err(format!("start time {} is not finite", fmt_f64(start_s)));
        }
        if let Some(stop) = stop_s {
            if stop.is_nan() || stop < start_s {
                return Err(format!(
                    "stop time {} is before start time {}",
                    fmt_f64(stop),
                    fmt_f64(start_s)
                ));
            }
        }
        self.layer.start_time_s = start_s;
        self.layer.time_s = start_s;
        self.layer.stop_time_s = stop_s;
        Ok(())
    }

    /// Enters initialization mode. `times = Some((start, stop))` for FMI 3.0 (FMI 2.0
    /// passes its times through [`Self::setup_experiment`] and gives `None`).
    ///
    /// # Errors
    /// Illegal state, bad times, model refusal.
    pub fn enter_initialization(
        &mut self,
        fname: &str,
        times: Option<(f64, Option<f64>)>,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::Instantiated]))?;
        if let Some((start, stop)) = times {
            self.set_times(start, stop)?;
        }
        self.model.enter_initialization(self.layer.start_time_s, &mut self.log)?;
        self.layer.state = State::InitializationMode;
        Ok(self.done())
    }

    /// Leaves initialization mode: the model validates its parameters together.
    /// Co-Simulation goes to StepMode, Model Exchange to EventMode.
    ///
    /// # Errors
    /// Illegal state; the model's message for an inconsistent parameter set.
    pub fn exit_initialization(&mut self, fname: &str) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::InitializationMode]))?;
        self.model
            .exit_initialization(&mut self.log)
            .map_err(|e| format!("initialization failed: {e}"))?;
        self.layer.state = match self.ctx.interface {
            InterfaceType::CoSimulation => State::StepMode,
            InterfaceType::ModelExchange => State::EventMode,
        };
        Ok(self.done())
    }

    /// Co-Simulation step from `t_s` (must equal the instance's time within
    /// [`TIME_TOLERANCE`] relative) by `h_s > 0`. The new time is `t_s + h_s`: the
    /// master's own communication point plus the step, never an accumulated sum.
    /// Returns the status and whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state, time mismatch, bad step size, the model's error.
    pub fn do_step(&mut self, fname: &str, t_s: f64, h_s: f64) -> Result<(Status, bool), String> {
        self.require(fname, StateSet::of(&[State::StepMode]))?;
        self.require_interface(fname, InterfaceType::CoSimulation)?;
        if self.layer.terminate_requested {
            return Err("the model asked to terminate; call terminate".to_owned());
        }
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!("communication step size {} is not positive", fmt_f64(h_s)));
        }
        let now = self.layer.time_s;
        if !t_s.is_finite() || (t_s - now).abs() > TIME_TOLERANCE * now.abs().max(1.0) {
            return Err(format!(
                "currentCommunicationPoint {} does not match the FMU time {}",
                fmt_f64(t_s),
                fmt_f64(now)
            ));
        }
        let outcome = self.model.do_step(t_s, h_s, &mut self.log)?;
        self.layer.time_s = t_s + h_s;
        let terminate = outcome == StepOutcome::Terminate;
        self.layer.terminate_requested = terminate;
        if terminate {
            self.log.info(&format!(
                "{fname}: the model asks to terminate at t = {}",
                fmt_f64(t_s + h_s)
            ));
        }
        Ok((self.done(), terminate))
    }

    /// Whether the model asked to terminate (FMI 2.0 `fmi2GetBooleanStatus(fmi2Terminated)`).
    #[must_use]
    pub fn terminate_requested(&self) -> bool {
        self.layer.terminate_requested
    }

    /// Terminates the simulation.
    ///
    /// # Errors
    /// Illegal state.
    pub fn terminate(&mut self, fname: &str) -> Result<Status, String> {
        self.require(
            fname,
            StateSet::of(&[State::StepMode, State::EventMode, State::ContinuousTimeMode]),
        )?;
        self.layer.state = State::Terminated;
        Ok(self.done())
    }

    /// Back to the freshly instantiated state with start values (logging settings
    /// kept, and the FMU states handed out: they are the master's until it frees them).
    ///
    /// # Errors
    /// Model creation failure.
    pub fn reset(&mut self, fname: &str) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        self.model = M::new(&self.ctx).map_err(|e| format!("model creation failed: {e}"))?;
        self.layer = LayerState::fresh();
        self.strings.clear();
        self.apply_start_values()?;
        Ok(self.done())
    }

    /// Changes debug logging.
    ///
    /// # Errors
    /// An unknown category.
    pub fn set_debug_logging(
        &mut self,
        fname: &str,
        on: bool,
        categories: &[String],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        self.log.set_debug_logging(on, categories)?;
        Ok(self.done())
    }

    // ---------------------------------------------------------------- FMU state

    /// A snapshot of the model and the layer state.
    ///
    /// # Errors
    /// In the Error state.
    pub fn get_fmu_state(&mut self, fname: &str) -> Result<Snapshot<M>, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Ok(Snapshot {
            token: M::INFO.instantiation_token,
            model: self.model.clone(),
            layer: self.layer,
        })
    }

    /// Restores a snapshot (also from the Error state).
    ///
    /// # Errors
    /// A snapshot of another model.
    pub fn set_fmu_state(&mut self, fname: &str, s: &Snapshot<M>) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        if s.token != M::INFO.instantiation_token {
            return Err("FMU state belongs to another model".to_owned());
        }
        self.model = s.model.clone();
        self.layer = s.layer;
        Ok(self.done())
    }

    // ------------------------------------------------- FMU states held for the master

    fn fmu_state_index(&self, p: *mut c_void) -> Result<usize, String> {
        self.fmu_states
            .iter()
            .position(|b| std::ptr::eq(&raw const **b, p.cast::<Snapshot<M>>()))
            .ok_or_else(|| {
                "FMU state pointer is not a live FMU state of this instance (freed, or \
                 from another instance)"
                    .to_owned()
            })
    }

    /// Keeps `s` as an FMU state handed to the master and returns its pointer: in
    /// place of the live state `cur` when it is not null (FMI 3.0 §2.2.6.4: a
    /// non-null `*FMUState` is reused), a new one otherwise.
    ///
    /// # Errors
    /// A non-null `cur` that is not a live state of this instance.
    pub(crate) fn store_fmu_state(
        &mut self,
        cur: *mut c_void,
        s: Snapshot<M>,
    ) -> Result<*mut c_void, String> {
        if cur.is_null() {
            let b = Box::new(s);
            let p = std::ptr::from_ref::<Snapshot<M>>(&*b).cast_mut().cast::<c_void>();
            self.fmu_states.push(b);
            Ok(p)
        } else {
            let i = self.fmu_state_index(cur)?;
            *self.fmu_states[i] = s;
            Ok(cur)
        }
    }

    /// The live FMU state behind the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn fmu_state(&self, p: *mut c_void) -> Result<&Snapshot<M>, String> {
        Ok(&self.fmu_states[self.fmu_state_index(p)?])
    }

    /// [`Self::set_fmu_state`] from the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn set_fmu_state_at(
        &mut self,
        fname: &str,
        p: *mut c_void,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        let i = self.fmu_state_index(p)?;
        let (model, layer) = (self.fmu_states[i].model.clone(), self.fmu_states[i].layer);
        self.model = model;
        self.layer = layer;
        Ok(self.done())
    }

    /// Frees the FMU state behind the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn free_fmu_state(&mut self, p: *mut c_void) -> Result<(), String> {
        let i = self.fmu_state_index(p)?;
        drop(self.fmu_states.swap_remove(i));
        Ok(())
    }

    /// The number of FMU states handed out and not freed yet.
    #[must_use]
    pub fn live_fmu_states(&self) -> usize {
        self.fmu_states.len()
    }

    /// The versioned byte format of a snapshot: magic `UAVTFMUS`, format version
    /// (u16 LE), token (u32 LE length + bytes), layer state (state code u8, time,
    /// start time as f64 LE bits, stop-time flag u8 + f64, terminate flag u8), model
    /// bytes (u64 LE length + bytes), FNV-1a 64 checksum of all preceding bytes.
    #[must_use]
    pub fn serialize_snapshot(s: &Snapshot<M>) -> Vec<u8> {
        let model = s.model.serialize();
        let mut b = Vec::with_capacity(64 + s.token.len() + model.len());
        b.extend_from_slice(SERIAL_MAGIC);
        b.extend_from_slice(&SERIAL_VERSION.to_le_bytes());
        b.extend_from_slice(&(s.token.len() as u32).to_le_bytes());
        b.extend_from_slice(s.token.as_bytes());
        b.push(s.layer.state.code());
        b.extend_from_slice(&s.layer.time_s.to_le_bytes());
        b.extend_from_slice(&s.layer.start_time_s.to_le_bytes());
        b.push(u8::from(s.layer.stop_time_s.is_some()));
        b.extend_from_slice(&s.layer.stop_time_s.unwrap_or(0.0).to_le_bytes());
        b.push(u8::from(s.layer.terminate_requested));
        b.extend_from_slice(&(model.len() as u64).to_le_bytes());
        b.extend_from_slice(&model);
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Parses bytes written by [`Self::serialize_snapshot`] into a snapshot (the model
    /// part through [`FmuModel::deserialize`] on a clone of this instance's model).
    ///
    /// # Errors
    /// Any malformed input (never panics on garbage).
    pub fn deserialize_snapshot(
        &mut self,
        fname: &str,
        bytes: &[u8],
    ) -> Result<Snapshot<M>, String> {
        self.require(fname, StateSet::ANY)?;
        check_state_size(bytes.len(), MAX_SERIALIZED_STATE_BYTES)?;
        if bytes.len() < 8 + 8 {
            return Err(format!("serialized FMU state too short ({} bytes)", bytes.len()));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader { b: body };
        if r.take(8)? != SERIAL_MAGIC {
            return Err("serialized FMU state: bad magic".to_owned());
        }
        if fnv1a(body).to_le_bytes() != sum {
            return Err("serialized FMU state: checksum mismatch (corrupted bytes)".to_owned());
        }
        let version = u16::from_le_bytes(r.array()?);
        if version != SERIAL_VERSION {
            return Err(format!("serialized FMU state: unsupported format version {version}"));
        }
        let tlen = u32::from_le_bytes(r.array()?) as usize;
        if r.take(tlen)? != M::INFO.instantiation_token.as_bytes() {
            return Err("serialized FMU state belongs to another model".to_owned());
        }
        let state = State::from_code(r.array::<1>()?[0])
            .ok_or_else(|| "serialized FMU state: bad state code".to_owned())?;
        let time_s = f64::from_le_bytes(r.array()?);
        let start_time_s = f64::from_le_bytes(r.array()?);
        let has_stop = r.array::<1>()?[0] != 0;
        let stop = f64::from_le_bytes(r.array()?);
        let terminate_requested = r.array::<1>()?[0] != 0;
        let mlen = usize::try_from(u64::from_le_bytes(r.array()?))
            .map_err(|_| "serialized FMU state: model length overflows".to_owned())?;
        let mbytes = r.take(mlen)?;
        if !r.b.is_empty() {
            return Err("serialized FMU state: trailing bytes".to_owned());
        }
        let mut model = self.model.clone();
        model.deserialize(mbytes).map_err(|e| format!("serialized FMU state: model: {e}"))?;
        Ok(Snapshot {
            token: M::INFO.instantiation_token,
            model,
            layer: LayerState {
                state,
                time_s,
                start_time_s,
                stop_time_s: has_stop.then_some(stop),
                terminate_requested,
            },
        })
    }

    // ---------------------------------------------------------------- Model Exchange

    fn require_me(&self, fname: &str, allowed: StateSet) -> Result<(), String> {
        self.require(fname, allowed)?;
        self.require_interface(fname, InterfaceType::ModelExchange)
    }

    fn check_n(&self, what: &str, n: usize) -> Result<(), String> {
        if n == self.states.len() {
            Ok(())
        } else {
            Err(format!("{what}: {n} given, the model has {} continuous states", self.states.len()))
        }
    }

    /// Sets the time (Model Exchange).
    ///
    /// # Errors
    /// Illegal state, non-finite time.
    pub fn set_time(&mut self, fname: &str, t_s: f64) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::EventMode, State::ContinuousTimeMode]))?;
        if !t_s.is_finite() {
            return Err(format!("time {} is not finite", fmt_f64(t_s)));
        }
        self.layer.time_s = t_s;
        self.model.set_time(t_s);
        Ok(self.done())
    }

    /// Sets the continuous states (finite values only).
    ///
    /// # Errors
    /// Illegal state, wrong count, non-finite value.
    pub fn set_states(&mut self, fname: &str, x: &[f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        self.check_n("continuous states", x.len())?;
        for (vr, xi) in self.states.iter().zip(x) {
            if !xi.is_finite() {
                let v = self.var(*vr)?;
                return Err(format!("state \"{}\": value {} is not finite", v.name, fmt_f64(*xi)));
            }
        }
        for (&vr, xi) in self.states.iter().zip(x) {
            self.model.set_f64(vr, *xi).map_err(|e| self.refused("state", vr, &e))?;
        }
        Ok(self.done())
    }

    fn read_vrs(&self, vrs: &[ValueRef], out: &mut [f64]) -> Result<(), String> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o =
                self.model.get_f64(*vr).ok_or_else(|| format!("model has no value for vr {vr}"))?;
        }
        Ok(())
    }

    /// Reads the continuous states.
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_states(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("continuous states", out.len())?;
        self.read_vrs(&self.states, out)?;
        Ok(self.done())
    }

    /// Reads the state derivatives.
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_derivatives(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("state derivatives", out.len())?;
        self.read_vrs(&self.derivatives, out)?;
        Ok(self.done())
    }

    /// Nominal values of the states (all 1).
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_nominals(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("nominals", out.len())?;
        out.fill(1.0);
        Ok(self.done())
    }

    /// Event indicators: the models have none, so only `n = 0` is accepted.
    ///
    /// # Errors
    /// Illegal state, nonzero count.
    pub fn get_event_indicators(&mut self, fname: &str, n: usize) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        if n != 0 {
            return Err(format!("{n} event indicators requested, the model has 0"));
        }
        Ok(self.done())
    }

    /// Continuous-time mode → event mode.
    ///
    /// # Errors
    /// Illegal state.
    pub fn enter_event_mode(&mut self, fname: &str) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        self.layer.state = State::EventMode;
        Ok(self.done())
    }

    /// Event mode → continuous-time mode.
    ///
    /// # Errors
    /// Illegal state.
    pub fn enter_continuous_time_mode(&mut self, fname: &str) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::EventMode]))?;
        self.layer.state = State::ContinuousTimeMode;
        Ok(self.done())
    }

    /// Event iteration: the models have no discrete states, so nothing to update.
    /// Returns whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state.
    pub fn update_discrete_states(&mut self, fname: &str) -> Result<(Status, bool), String> {
        self.require_me(fname, StateSet::of(&[State::EventMode]))?;
        Ok((self.done(), self.layer.terminate_requested))
    }

    /// An integrator step is complete; returns whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state, the model's error.
    pub fn completed_integrator_step(&mut self, fname: &str) -> Result<(Status, bool), String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        let outcome = self.model.completed_integrator_step(&mut self.log)?;
        if outcome == StepOutcome::Terminate {
            self.layer.terminate_requested = true;
        }
        Ok((self.done(), self.layer.terminate_requested))
    }

    /// A stub for a function the layer does not implement: logs and fails.
    ///
    /// # Errors
    /// Always.
    pub fn unsupported(&mut self, fname: &str) -> Result<Status, String> {
        Err(format!("{fname} is not supported by this FMU ({})", self.version_prefix()))
    }

    /// Getters / setters of a type no variable has: fine for zero references.
    ///
    /// # Errors
    /// Any reference (there is no variable of that type), or an illegal state.
    pub fn no_variables_of_type(
        &mut self,
        fname: &str,
        ty: &str,
        vrs: &[ValueRef],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        match vrs.first() {
            None => Ok(self.done()),
            Some(vr) => match self.var(*vr) {
                Ok(v) => Err(format!(
                    "value reference {vr} is variable \"{}\" of type {}, not {ty} (unsupported type)",
                    v.name,
                    v.ty.fmi3_name()
                )),
                Err(_) => {
                    Err(format!("unknown value reference {vr} (this FMU has no {ty} variables)"))
                }
            },
        }
    }
}

/// The text of a panic payload.
#[must_use]
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_owned()
    }
}

fn fnv1a(b: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in b {
        h ^= u64::from(x);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

struct Reader<'a> {
    b: &'a [u8],
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if n > self.b.len() {
            return Err("serialized FMU state truncated".to_owned());
        }
        let (h, t) = self.b.split_at(n);
        self.b = t;
        Ok(h)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let s = self.take(N)?;
        let mut a = [0; N];
        a.copy_from_slice(s);
        Ok(a)
    }
}

#[cfg(test)]
mod state_size_tests {
    #[test]
    fn states_above_the_limit_are_refused_before_reading() {
        assert!(super::check_state_size(10, 10).is_ok());
        let e = super::check_state_size(11, 10).unwrap_err();
        assert_eq!(
            e,
            "serialized FMU state of 11 bytes refused: more than the limit of 10 bytes this FMU deserializes"
        );
        assert_eq!(super::MAX_SERIALIZED_STATE_BYTES, 1 << 30);
    }
}
