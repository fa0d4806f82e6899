//! What a model author writes: the variable table, the model information and the
//! [`FmuModel`] trait. Everything here is safe Rust and knows nothing about C.

use std::borrow::Cow;
use std::path::PathBuf;

use crate::fields::Field;
use crate::log::Logger;

/// A value reference: the number by which the master names a variable.
pub type ValueRef = u32;

/// The type of a variable. FMI 2.0 `Real` is `Float64`, `Integer` is `Int32`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// 64-bit float (FMI 2.0 `Real`).
    Float64,
    /// 32-bit signed integer (FMI 2.0 `Integer`).
    Int32,
    /// Boolean.
    Boolean,
    /// UTF-8 string.
    String,
}

impl VarType {
    /// The FMI 3.0 element / type name.
    #[must_use]
    pub const fn fmi3_name(self) -> &'static str {
        match self {
            Self::Float64 => "Float64",
            Self::Int32 => "Int32",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }

    /// The FMI 2.0 element / type name.
    #[must_use]
    pub const fn fmi2_name(self) -> &'static str {
        match self {
            Self::Float64 => "Real",
            Self::Int32 => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

/// Causality: how the variable is visible from the outside.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the master before (fixed) or also during (tunable) the simulation.
    Parameter,
    /// Computed from parameters during initialization (read-only).
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Read by the master.
    Output,
    /// Internal, exposed for inspection (read-only after initialization).
    Local,
    /// The independent variable (time); exactly one per model, with no start value.
    Independent,
}

impl Causality {
    /// The attribute value in the modelDescription.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

/// Variability: when the value may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Changes only at events / communication points by the master (tunable parameters).
    Tunable,
    /// Changes only at events / communication points.
    Discrete,
    /// May change continuously (Float64 only).
    Continuous,
}

impl Variability {
    /// The attribute value in the modelDescription.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// How the start value is used during initialization.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess; the model may change it.
    Approx,
    /// Computed by the model; no start value.
    Calculated,
}

impl Initial {
    /// The attribute value in the modelDescription.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// A start value; its kind must match the variable's [`VarType`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Float64 start value.
    Float64(f64),
    /// Int32 start value.
    Int32(i32),
    /// Boolean start value.
    Boolean(bool),
    /// String start value.
    String(&'static str),
}

/// One row of the variable table. Build it with the `const` constructors and
/// builder methods, e.g.
/// `Variable::float64(1, "k").parameter().fixed().start_f64(1.0).range(0.0, 10.0).unit("1/s")`;
/// generated names of array elements with [`Variable::in_array`].
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `target[3].x`: a literal, or owned when generated.
    pub name: Cow<'static, str>,
    /// Value reference, unique across all variables of the model.
    pub vr: ValueRef,
    /// The type.
    pub ty: VarType,
    /// The causality (default: local).
    pub causality: Causality,
    /// The variability (default: continuous for Float64, discrete otherwise).
    pub variability: Variability,
    /// `Some` overrides the initial attribute derived from causality and start.
    pub initial: Option<Initial>,
    /// Start value (required for parameters and inputs; forbidden for calculated ones).
    pub start: Option<Start>,
    /// Lower bound, checked by every setter (Float64 and Int32 only).
    pub min: Option<f64>,
    /// Upper bound, checked by every setter (Float64 and Int32 only).
    pub max: Option<f64>,
    /// Unit (Float64 only); must be one of [`crate::units::KNOWN_UNITS`].
    pub unit: Option<&'static str>,
    /// One-line description.
    pub description: &'static str,
    /// For a state derivative: the value reference of the state it is the derivative of.
    pub derivative_of: Option<ValueRef>,
}

impl Variable {
    const fn new(vr: ValueRef, name: &'static str, ty: VarType, variability: Variability) -> Self {
        Self {
            name: Cow::Borrowed(name),
            vr,
            ty,
            causality: Causality::Local,
            variability,
            initial: None,
            start: None,
            min: None,
            max: None,
            unit: None,
            description: "",
            derivative_of: None,
        }
    }

    /// A Float64 variable (local, continuous until changed).
    #[must_use]
    pub const fn float64(vr: ValueRef, name: &'static str) -> Self {
        Self::new(vr, name, VarType::Float64, Variability::Continuous)
    }

    /// An Int32 variable (local, discrete until changed).
    #[must_use]
    pub const fn int32(vr: ValueRef, name: &'static str) -> Self {
        Self::new(vr, name, VarType::Int32, Variability::Discrete)
    }

    /// A Boolean variable (local, discrete until changed).
    #[must_use]
    pub const fn boolean(vr: ValueRef, name: &'static str) -> Self {
        Self::new(vr, name, VarType::Boolean, Variability::Discrete)
    }

    /// A String variable (local, discrete until changed).
    #[must_use]
    pub const fn string(vr: ValueRef, name: &'static str) -> Self {
        Self::new(vr, name, VarType::String, Variability::Discrete)
    }

    /// The independent variable `time` in seconds (Float64, causality independent).
    #[must_use]
    pub const fn time(vr: ValueRef) -> Self {
        Self::float64(vr, "time").independent().unit("s").description("Simulation time")
    }

    /// Causality parameter, variability fixed (use [`Self::tunable`] after it to change).
    #[must_use]
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }

    /// Causality calculatedParameter, variability fixed.
    #[must_use]
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }

    /// Causality input.
    #[must_use]
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }

    /// Causality output.
    #[must_use]
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self
    }

    /// Causality local.
    #[must_use]
    pub const fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self
    }

    /// Causality independent, variability continuous.
    #[must_use]
    pub const fn independent(mut self) -> Self {
        self.causality = Causality::Independent;
        self.variability = Variability::Continuous;
        self
    }

    /// Variability fixed.
    #[must_use]
    pub const fn fixed(mut self) -> Self {
        self.variability = Variability::Fixed;
        self
    }

    /// Variability tunable.
    #[must_use]
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Variability discrete.
    #[must_use]
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }

    /// Variability continuous.
    #[must_use]
    pub const fn continuous(mut self) -> Self {
        self.variability = Variability::Continuous;
        self
    }

    /// Explicit initial attribute.
    #[must_use]
    pub const fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// Float64 start value.
    #[must_use]
    pub const fn start_f64(mut self, v: f64) -> Self {
        self.start = Some(Start::Float64(v));
        self
    }

    /// Int32 start value.
    #[must_use]
    pub const fn start_i32(mut self, v: i32) -> Self {
        self.start = Some(Start::Int32(v));
        self
    }

    /// Boolean start value.
    #[must_use]
    pub const fn start_bool(mut self, v: bool) -> Self {
        self.start = Some(Start::Boolean(v));
        self
    }

    /// String start value.
    #[must_use]
    pub const fn start_str(mut self, v: &'static str) -> Self {
        self.start = Some(Start::String(v));
        self
    }

    /// Lower bound (inclusive).
    #[must_use]
    pub const fn min(mut self, v: f64) -> Self {
        self.min = Some(v);
        self
    }

    /// Upper bound (inclusive).
    #[must_use]
    pub const fn max(mut self, v: f64) -> Self {
        self.max = Some(v);
        self
    }

    /// Both bounds (inclusive).
    #[must_use]
    pub const fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }

    /// Unit, e.g. `"m/s"`.
    #[must_use]
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// One-line description.
    #[must_use]
    pub const fn description(mut self, d: &'static str) -> Self {
        self.description = d;
        self
    }

    /// Makes the name an element of a structured array: `"x_m"` becomes
    /// `"{array}[{index}].x_m"` (e.g. `Variable::float64(vr, "x_m").in_array("target", 3)`
    /// is `target[3].x_m`). The name is then owned by the table, which the instance
    /// that built it frees (see [`FmuModel::variables`]).
    #[must_use]
    pub fn in_array(mut self, array: &str, index: usize) -> Self {
        self.name = Cow::Owned(format!("{array}[{index}].{}", self.name));
        self
    }

    /// Marks this Float64 variable as the derivative of the state with value reference `state`.
    #[must_use]
    pub const fn derivative_of(mut self, state: ValueRef) -> Self {
        self.derivative_of = Some(state);
        self
    }

    /// The effective initial attribute: the explicit one, or the one derived from
    /// causality and start (parameters and inputs: exact; independent: none;
    /// outputs and locals: exact with a start value, calculated without).
    #[must_use]
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match self.causality {
            Causality::Independent => None,
            Causality::Parameter | Causality::Input => Some(Initial::Exact),
            Causality::CalculatedParameter => Some(Initial::Calculated),
            Causality::Output | Causality::Local => {
                if self.start.is_some() {
                    Some(Initial::Exact)
                } else {
                    Some(Initial::Calculated)
                }
            }
        }
    }
}

/// A log category declared in the modelDescription.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LogCategory {
    /// Category name, e.g. `logEvents`.
    pub name: &'static str,
    /// Description.
    pub description: &'static str,
}

/// The categories the layer itself uses; a model normally declares exactly these.
pub const STANDARD_LOG_CATEGORIES: &[LogCategory] = &[
    LogCategory { name: "logEvents", description: "Log events and informational messages" },
    LogCategory { name: "logStatusWarning", description: "Log messages with status Warning" },
    LogCategory { name: "logStatusDiscard", description: "Log messages with status Discard" },
    LogCategory { name: "logStatusError", description: "Log messages with status Error" },
    LogCategory { name: "logStatusFatal", description: "Log messages with status Fatal" },
    LogCategory { name: "logAll", description: "Log everything" },
];

/// The default experiment written to the modelDescription.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time_s: f64,
    /// Stop time, s.
    pub stop_time_s: f64,
    /// Communication step size, s.
    pub step_size_s: f64,
}

/// Facts about the model that go into the modelDescription and are checked at instantiation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    /// Model name (`modelName`).
    pub model_name: &'static str,
    /// Model identifier: a C identifier, the shared library's file stem inside the `.fmu`.
    pub model_identifier: &'static str,
    /// FMI 3.0 `instantiationToken` and FMI 2.0 `guid` (e.g. `{8c4e810f-...}`).
    pub instantiation_token: &'static str,
    /// Description.
    pub description: &'static str,
    /// Generation tool.
    pub generation_tool: &'static str,
    /// Default experiment.
    pub default_experiment: DefaultExperiment,
    /// Whether the model accepts varying communication step sizes.
    pub can_handle_variable_step: bool,
    /// Whether a Model Exchange interface is offered (needs state derivatives in the table).
    pub supports_model_exchange: bool,
    /// Log categories (normally [`STANDARD_LOG_CATEGORIES`]).
    pub log_categories: &'static [LogCategory],
}

/// Which interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InterfaceType {
    /// Co-Simulation: the model integrates itself in `do_step`.
    CoSimulation,
    /// Model Exchange: the master integrates the continuous states.
    ModelExchange,
}

pub use uavtrack_fmi_abi::FmiVersion;

/// The error of a model's call (creation, a setter, initialization, a step, restoring
/// a state): the message the layer logs with status Error, naming what was refused.
/// Model code builds it from a `String` or `&str` (`Err(format!(..).into())`, or `?`
/// on a `Result<_, String>`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError(String);

impl ModelError {
    /// An error with this message.
    #[must_use]
    pub fn new(message: impl Into<String>) -> Self {
        Self(message.into())
    }

    /// The message.
    #[must_use]
    pub fn message(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        Self(s.to_owned())
    }
}

impl From<ModelError> for String {
    fn from(e: ModelError) -> Self {
        e.0
    }
}

/// What the model gets at instantiation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InstantiateContext {
    /// The instance name given by the master.
    pub instance_name: String,
    /// The FMU's `resources/` directory on disk (decoded from the FMI 2.0 URI), if given.
    pub resource_dir: Option<PathBuf>,
    /// The interface the instance is used through.
    pub interface: InterfaceType,
    /// The FMI version the master uses.
    pub fmi_version: FmiVersion,
}

/// The result of a successful step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepOutcome {
    /// Go on.
    Continue,
    /// The model asks the master to end the simulation (e.g. a replayed file ran out).
    Terminate,
}

/// A model behind an FMU. Implement it in safe Rust and export it with
/// [`crate::export_fmu!`].
///
/// The layer has already checked the state machine, the value reference, the type,
/// causality/variability against the current state, finiteness and `[min, max]`
/// before it calls a setter; a setter only stores (and may refuse with a message).
/// After [`FmuModel::new`] and after a reset the layer applies every start value of
/// the table through the setters, so `new` need not repeat them.
pub trait FmuModel: Clone + Send + 'static {
    /// The model information.
    const INFO: ModelInfo;

    /// The field-bound variable table (see [`crate::fields`]): every variable with its
    /// explicit value reference, metadata and accessors. The default implementations
    /// of [`Self::variables`] and of the getters and setters are driven by it; a model
    /// that overrides all of them may leave it empty. The layer reads and writes a
    /// variable bound here (same value reference and type) through its entry's accessors
    /// directly, located once per instance, not through [`Self::get_f64`] and its
    /// siblings, which serve only the variables that are not in the table (Float64,
    /// Int32, Boolean; strings always go through [`Self::get_str`] / [`Self::set_str`]).
    const FIELDS: &'static [Field<Self>] = &[];

    /// The model whose field values are the start values of the [`Self::FIELDS`]
    /// entries without an explicit start (normally built from the settings'
    /// `Default`). `None`: every entry that needs a start value declares it.
    #[must_use]
    fn start_values() -> Option<Self> {
        None
    }

    /// The variable table. Each instance calls this once, at instantiation, and
    /// keeps the table until it is freed; the modelDescription generator calls it
    /// too. The default expands [`Self::FIELDS`] (arrays named with
    /// [`Variable::in_array`], start values from [`Self::start_values`]) into a table
    /// owned by the caller. An override returns `Cow::Borrowed` of a `static` table
    /// written with the `const` builders, or `Cow::Owned` of a table built in this call.
    ///
    /// Never build the table once into a static (`LazyLock`, `OnceLock`,
    /// `Box::leak`ed names): statics are never freed, and a master may unload the
    /// library after every `freeInstance` and load it again (fmpy does), which then
    /// loses the whole table at every instance (issue 19). The `leak-check` feature's
    /// test requires every byte to be freed by `freeInstance`, from the first on.
    fn variables() -> Cow<'static, [Variable]> {
        Cow::Owned(crate::fields::default_variables::<Self>())
    }

    /// A fresh model (start values are applied by the layer afterwards).
    ///
    /// # Errors
    /// A message when the model cannot be created (e.g. a missing resource).
    fn new(ctx: &InstantiateContext) -> Result<Self, ModelError>;

    /// The current value of a Float64 variable, `None` for an unknown reference
    /// (default: through [`Self::FIELDS`]).
    fn get_f64(&self, vr: ValueRef) -> Option<f64> {
        crate::fields::get_f64(Self::FIELDS, self, vr)
    }

    /// Stores a Float64 value (default: through [`Self::FIELDS`]).
    ///
    /// # Errors
    /// A message when the model refuses the value.
    fn set_f64(&mut self, vr: ValueRef, v: f64) -> Result<(), ModelError> {
        crate::fields::set_f64(Self::FIELDS, self, vr, v)
    }

    /// The current value of an Int32 variable (default: through [`Self::FIELDS`]).
    fn get_i32(&self, vr: ValueRef) -> Option<i32> {
        crate::fields::get_i32(Self::FIELDS, self, vr)
    }

    /// Stores an Int32 value (default: through [`Self::FIELDS`]).
    ///
    /// # Errors
    /// A message when the model refuses the value.
    fn set_i32(&mut self, vr: ValueRef, v: i32) -> Result<(), ModelError> {
        crate::fields::set_i32(Self::FIELDS, self, vr, v)
    }

    /// The current value of a Boolean variable (default: through [`Self::FIELDS`]).
    fn get_bool(&self, vr: ValueRef) -> Option<bool> {
        crate::fields::get_bool(Self::FIELDS, self, vr)
    }

    /// Stores a Boolean value (default: through [`Self::FIELDS`]).
    ///
    /// # Errors
    /// A message when the model refuses the value.
    fn set_bool(&mut self, vr: ValueRef, v: bool) -> Result<(), ModelError> {
        crate::fields::set_bool(Self::FIELDS, self, vr, v)
    }

    /// The current value of a String variable (default: through [`Self::FIELDS`]).
    fn get_str(&self, vr: ValueRef) -> Option<&str> {
        crate::fields::get_str(Self::FIELDS, self, vr)
    }

    /// Stores a String value (default: through [`Self::FIELDS`]).
    ///
    /// # Errors
    /// A message when the model refuses the value.
    fn set_str(&mut self, vr: ValueRef, v: &str) -> Result<(), ModelError> {
        crate::fields::set_str(Self::FIELDS, self, vr, v)
    }

    /// Called when the master enters initialization mode, with the start time.
    ///
    /// # Errors
    /// A message that fails the call.
    fn enter_initialization(
        &mut self,
        _start_time_s: f64,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// Called when the master leaves initialization mode: validate the parameters
    /// together here (e.g. `thrust_min < thrust_max`) and compute derived values.
    ///
    /// # Errors
    /// A message naming the inconsistent parameters; initialization fails.
    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances the model from `t_s` by `h_s` (Co-Simulation).
    ///
    /// # Errors
    /// A message; the instance goes into the error state.
    fn do_step(&mut self, t_s: f64, h_s: f64, log: &mut Logger) -> Result<StepOutcome, ModelError>;

    /// The model's complete state as bytes (for `fmi3SerializeFMUState`).
    fn serialize(&self) -> Vec<u8>;

    /// Restores the state written by [`FmuModel::serialize`].
    ///
    /// # Errors
    /// A message for malformed bytes (never panic).
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;

    /// Model Exchange: the master sets the time (the states are the variables named by
    /// `derivative_of` in the table and are set through [`FmuModel::set_f64`]; the
    /// derivatives are read through [`FmuModel::get_f64`]).
    fn set_time(&mut self, _t_s: f64) {}

    /// Model Exchange: the master completed an integrator step.
    ///
    /// # Errors
    /// A message; the instance goes into the error state.
    fn completed_integrator_step(&mut self, _log: &mut Logger) -> Result<StepOutcome, ModelError> {
        Ok(StepOutcome::Continue)
    }
}
