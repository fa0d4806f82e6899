//! The safe core of one FMU instance: state machine, checked getters and setters,
//! time keeping, FMU state snapshots and their byte format. No C types, no `unsafe`.

use std::borrow::Cow;
use std::ffi::{CString, c_char, c_void};

use crate::log::{Logger, Status};
use crate::model::{
    Causality, FmiVersion, FmuModel, Initial, InstantiateContext, InterfaceType, ModelError, Start,
    StepOutcome, ValueRef, VarType, Variability, Variable,
};
use crate::table::validate_variables;

mod access;
mod lifecycle;
mod model_exchange;
mod state;

pub use state::MAX_SERIALIZED_STATE_BYTES;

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

/// A saved FMU state: a clone of the model and of the layer state.
#[derive(Debug, Clone)]
pub struct Snapshot<M> {
    token: &'static str,
    model: M,
    layer: LayerState,
}

/// Relative tolerance of the communication point check in `do_step`.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Largest value reference for which an instance keeps a direct vr → variable table
/// (4 bytes per possible vr up to it); beyond, the sorted index is searched.
const DIRECT_VR_MAX: ValueRef = 1 << 16;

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
    /// vr → index into the table (`u32::MAX`: none), when the largest vr is at most
    /// [`DIRECT_VR_MAX`]; empty otherwise (then `index` is searched).
    by_vr: Vec<u32>,
    /// Per variable (table order): its entry and element in [`FmuModel::FIELDS`], when it
    /// is bound there. The getters and setters of the layer use the entry's accessors
    /// directly; the model's `get_*` / `set_*` methods serve the variables not in FIELDS.
    bound: Vec<Option<(u32, u32)>>,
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
        let by_vr = match index.last() {
            Some(&(max, _)) if max <= DIRECT_VR_MAX => {
                let mut t = vec![u32::MAX; max as usize + 1];
                for &(vr, i) in &index {
                    t[vr as usize] = i as u32;
                }
                t
            }
            _ => Vec::new(),
        };
        let bound = vars
            .iter()
            .map(|v| {
                crate::fields::position(M::FIELDS, v.vr)
                    .filter(|&(k, _)| M::FIELDS[k].var.ty == v.ty)
                    .map(|(k, i)| (k as u32, i as u32))
            })
            .collect();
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
            by_vr,
            bound,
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
        self.var_pos(vr).map(|i| &self.vars[i])
    }

    /// The index of `vr` in the variable table.
    fn var_pos(&self, vr: ValueRef) -> Result<usize, String> {
        let unknown = || format!("unknown value reference {vr}");
        if self.by_vr.is_empty() {
            self.index
                .binary_search_by_key(&vr, |&(v, _)| v)
                .map(|i| self.index[i].1)
                .map_err(|_| unknown())
        } else {
            match self.by_vr.get(vr as usize) {
                Some(&i) if i != u32::MAX => Ok(i as usize),
                _ => Err(unknown()),
            }
        }
    }

    /// Reads the Float64 variable at table position `pos` (value reference `vr`):
    /// through its FIELDS entry when bound, else the model.
    fn read_f64_at(&self, pos: usize, vr: ValueRef) -> Option<f64> {
        match self.bound_pos(pos) {
            Some((k, i)) => crate::fields::get_f64_at(M::FIELDS, k, &self.model, i),
            None => self.model.get_f64(vr),
        }
    }

    /// Reads an Int32 variable (see [`Self::read_f64_at`]).
    fn read_i32_at(&self, pos: usize, vr: ValueRef) -> Option<i32> {
        match self.bound_pos(pos) {
            Some((k, i)) => crate::fields::get_i32_at(M::FIELDS, k, &self.model, i),
            None => self.model.get_i32(vr),
        }
    }

    /// Reads a Boolean variable (see [`Self::read_f64_at`]).
    fn read_bool_at(&self, pos: usize, vr: ValueRef) -> Option<bool> {
        match self.bound_pos(pos) {
            Some((k, i)) => crate::fields::get_bool_at(M::FIELDS, k, &self.model, i),
            None => self.model.get_bool(vr),
        }
    }

    /// Writes a Float64 variable: through its FIELDS entry when bound, else the model.
    fn write_f64(&mut self, vr: ValueRef, x: f64) -> Result<(), ModelError> {
        match self.bound_at(vr) {
            Some((k, i)) => crate::fields::set_f64_at(M::FIELDS, k, &mut self.model, i, vr, x),
            None => self.model.set_f64(vr, x),
        }
    }

    /// Writes an Int32 variable (see [`Self::write_f64`]).
    fn write_i32(&mut self, vr: ValueRef, x: i32) -> Result<(), ModelError> {
        match self.bound_at(vr) {
            Some((k, i)) => crate::fields::set_i32_at(M::FIELDS, k, &mut self.model, i, vr, x),
            None => self.model.set_i32(vr, x),
        }
    }

    /// Writes a Boolean variable (see [`Self::write_f64`]).
    fn write_bool(&mut self, vr: ValueRef, x: bool) -> Result<(), ModelError> {
        match self.bound_at(vr) {
            Some((k, i)) => crate::fields::set_bool_at(M::FIELDS, k, &mut self.model, i, vr, x),
            None => self.model.set_bool(vr, x),
        }
    }

    /// Where `vr` is bound in [`FmuModel::FIELDS`] (entry, element), if it is.
    fn bound_at(&self, vr: ValueRef) -> Option<(usize, usize)> {
        self.bound_pos(self.var_pos(vr).ok()?)
    }

    /// Where the variable at table position `pos` is bound (see [`Self::bound_at`]).
    fn bound_pos(&self, pos: usize) -> Option<(usize, usize)> {
        let (k, i) = (*self.bound.get(pos)?)?;
        Some((k as usize, i as usize))
    }

    /// The message of a value the model refused (`what` names the kind of value).
    fn refused(&self, what: &str, vr: ValueRef, e: &dyn std::fmt::Display) -> String {
        let name = self.var(vr).map_or("?", |v| &v.name);
        format!("{what} \"{name}\": {e}")
    }

    fn typed_var(&self, vr: ValueRef, ty: VarType) -> Result<&Variable, String> {
        self.typed_pos(vr, ty).map(|(_, v)| v)
    }

    /// The table position and the variable of `vr`, checked to be of type `ty` (one
    /// lookup for the check and the read).
    fn typed_pos(&self, vr: ValueRef, ty: VarType) -> Result<(usize, &Variable), String> {
        let pos = self.var_pos(vr)?;
        let v = &self.vars[pos];
        if v.ty == ty {
            Ok((pos, v))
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
        for idx in 0..self.vars.len() {
            let v = &self.vars[idx];
            if v.effective_initial() == Some(Initial::Calculated) {
                continue;
            }
            let (vr, start) = (v.vr, v.start);
            let r = match start {
                None => Ok(()),
                Some(Start::Float64(x)) => self.write_f64(vr, x),
                Some(Start::Int32(x)) => self.write_i32(vr, x),
                Some(Start::Boolean(x)) => self.write_bool(vr, x),
                Some(Start::String(x)) => self.model.set_str(vr, x),
            };
            r.map_err(|e| format!("start value of \"{}\" refused: {e}", self.vars[idx].name))?;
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
