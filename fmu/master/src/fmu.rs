//! One FMU instance loaded from its `.fmu` archive with the `fmi` crate, either version,
//! addressed by variable names, with every FMI status checked and the FMU's log messages
//! collected per instance.
//!
//! # The fmi-schema `unit` workaround
//!
//! `fmi-schema` 0.8.0 parses FMI 3.0 `<Float64>` variables strictly and does not know the
//! `unit` attribute (nor `quantity`, `displayUnit`, …), which FMI 3.0 allows on every
//! Float64 variable (`fmi3RealVariableAttributes`; `fmpy validate` accepts our files).
//! `fmi::import::from_path` then fails with `UnknownField { name: "FmiFloat64", field:
//! "unit" }`. [`load_fmi3`] tries it first and, on exactly that error, extracts the archive
//! itself, removes the `unit` attributes from the `<Float64>` start tags of the
//! modelDescription text ([`strip_float64_units`]) and hands both to `Fmi3Import::new`:
//! the binary and everything else is unchanged, only the (unused here) unit names are lost.
//!
//! # Log messages
//!
//! The `fmi` crate forwards every FMU log message to the `log` facade (FMI 3.0: module
//! path `fmu`, target = category; FMI 2.0: module path `logger`, target = instance name).
//! [`install_logger`] installs a `log` logger that keeps exactly those records in a
//! thread-local buffer; every FMI call of an [`FmuInstance`] drains that buffer into the
//! instance's own message list afterwards (FMU calls are synchronous, so the messages
//! belong to the instance just called). If the application installed another `log` logger
//! before, the messages go there instead and errors carry none.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS as Cs2};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS as Cs3;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport;

use crate::sink::Value;

/// Most log messages kept per instance (the oldest are dropped first).
pub const MAX_MESSAGES: usize = 200;

/// FMI version of an archive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2,
    /// FMI 3.0.
    V3,
}

impl FmiVersion {
    /// 2 or 3.
    #[must_use]
    pub fn major(self) -> u32 {
        match self {
            Self::V2 => 2,
            Self::V3 => 3,
        }
    }

    /// `"2.0"` or `"3.0"`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::V2 => "2.0",
            Self::V3 => "3.0",
        }
    }

    /// From 2 or 3.
    #[must_use]
    pub fn from_major(v: i64) -> Option<Self> {
        match v {
            2 => Some(Self::V2),
            3 => Some(Self::V3),
            _ => None,
        }
    }
}

/// Type of a variable (FMI 3.0 names; FMI 2.0 Real/Integer/Enumeration/Boolean/String map
/// onto Float64/Int32/Int32/Boolean/String).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VarType {
    /// Float64 / Real.
    Float64,
    /// Int32 / Integer / Enumeration.
    Int32,
    /// Boolean.
    Boolean,
    /// String.
    String,
}

impl VarType {
    /// FMI 3.0 type name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Float64 => "Float64",
            Self::Int32 => "Int32",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

/// Causality of a variable, as far as the master cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// A parameter (FMI 3.0 also calculated and structural parameters).
    Parameter,
    /// An input.
    Input,
    /// An output.
    Output,
    /// Anything else (local, independent).
    Other,
}

/// One variable of a modelDescription.
#[derive(Clone, Debug, PartialEq)]
pub struct VarInfo {
    /// Value reference.
    pub vr: u32,
    /// Type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
}

/// One log message of an FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct LogMessage {
    /// `Info`, `Warn` or `Error` (from the FMI status of the message).
    pub level: String,
    /// Log category (FMI 3.0) or instance name (FMI 2.0).
    pub category: String,
    /// The message.
    pub message: String,
}

impl std::fmt::Display for LogMessage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{} {}] {}", self.level, self.category, self.message)
    }
}

/// An FMU that cannot be loaded or whose FMI call failed.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The archive cannot be opened, extracted or parsed, or its binary not loaded.
    #[error("{path}: cannot load the FMU: {reason}")]
    Load {
        /// The archive.
        path: PathBuf,
        /// What failed.
        reason: String,
    },
    /// The archive is not of the FMI version the scenario asks for.
    #[error("{path}: is FMI {found}, the scenario asks for FMI {expected}")]
    Version {
        /// The archive.
        path: PathBuf,
        /// Version in the modelDescription.
        found: String,
        /// Version asked for.
        expected: String,
    },
    /// An FMI call returned Discard, Error or Fatal (or a Co-Simulation step ended early).
    #[error("{instance}: {call} at t = {time_s} s returned {status}{}", fmt_messages(.messages))]
    Call {
        /// Instance name.
        instance: String,
        /// The FMI call, e.g. `fmi3DoStep(0.5, 0.01)`.
        call: String,
        /// Master time of the call, s.
        time_s: f64,
        /// `Discard`, `Error`, `Fatal`, or what went wrong otherwise.
        status: String,
        /// The instance's most recent log messages.
        messages: Vec<LogMessage>,
    },
    /// No variable of that name.
    #[error("{instance} ({model}): no variable `{variable}`{hint}")]
    UnknownVariable {
        /// Instance name.
        instance: String,
        /// Model identifier.
        model: String,
        /// The name asked for.
        variable: String,
        /// A list of the valid names of the right causality, or empty.
        hint: String,
    },
    /// A value of the wrong type for a variable.
    #[error("{instance}.{variable}: {reason}")]
    BadValue {
        /// Instance name.
        instance: String,
        /// Variable name.
        variable: String,
        /// Why.
        reason: String,
    },
}

fn fmt_messages(m: &[LogMessage]) -> String {
    if m.is_empty() {
        return " (the FMU logged nothing)".to_owned();
    }
    let mut s = String::from("; the FMU logged:");
    for x in m.iter().rev().take(10).rev() {
        s.push_str("\n  ");
        s.push_str(&x.to_string());
    }
    s
}

thread_local! {
    static CAPTURED: RefCell<Vec<LogMessage>> = const { RefCell::new(Vec::new()) };
}

struct CaptureLogger;

impl log::Log for CaptureLogger {
    fn enabled(&self, _: &log::Metadata<'_>) -> bool {
        true
    }

    fn log(&self, record: &log::Record<'_>) {
        if matches!(record.module_path(), Some("fmu" | "logger")) {
            let m = LogMessage {
                level: record.level().to_string(),
                category: record.target().to_owned(),
                message: record.args().to_string(),
            };
            CAPTURED.with(|c| c.borrow_mut().push(m));
        }
    }

    fn flush(&self) {}
}

static LOGGER: CaptureLogger = CaptureLogger;

/// Installs the capturing `log` logger (see the module docs). Idempotent; returns false if
/// another logger was installed first (then FMU messages are not collected).
pub fn install_logger() -> bool {
    static INSTALLED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *INSTALLED.get_or_init(|| {
        let ok = log::set_logger(&LOGGER).is_ok();
        if ok {
            log::set_max_level(log::LevelFilter::Info);
        }
        ok
    })
}

fn take_captured() -> Vec<LogMessage> {
    CAPTURED.with(|c| std::mem::take(&mut *c.borrow_mut()))
}

/// Removes every ` unit="…"` attribute inside `<Float64 …>` start tags (see the module
/// docs). Other elements and attributes are untouched.
#[must_use]
pub fn strip_float64_units(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(i) = rest.find("<Float64 ") {
        out.push_str(&rest[..i]);
        let Some(len) = rest[i..].find('>') else {
            break;
        };
        let end = i + len;
        let mut tag = &rest[i..=end];
        while let Some(u) = tag.find(" unit=\"") {
            let Some(close) = tag[u + 7..].find('"') else {
                break;
            };
            out.push_str(&tag[..u]);
            tag = &tag[u + 7 + close + 1..];
        }
        out.push_str(tag);
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out
}

/// Loads an FMI 3.0 archive, with the `unit` workaround of the module docs.
///
/// # Errors
/// [`FmuError::Load`] when the archive cannot be read or parsed even without units.
pub fn load_fmi3(path: &Path) -> Result<Fmi3Import, FmuError> {
    let load = |reason: String| FmuError::Load { path: path.to_owned(), reason };
    match fmi::import::from_path::<Fmi3Import>(path) {
        Ok(import) => Ok(import),
        Err(e) if e.to_string().contains("FmiFloat64") && e.to_string().contains("unit") => {
            let dir = tempfile::Builder::new()
                .prefix("uavtrack-fmu-")
                .tempdir()
                .map_err(|e| load(format!("temporary directory: {e}")))?;
            let file = std::fs::File::open(path).map_err(|e| load(e.to_string()))?;
            zip::ZipArchive::new(file)
                .and_then(|mut z| z.extract(dir.path()))
                .map_err(|e| load(format!("extracting: {e}")))?;
            let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
                .map_err(|e| load(format!("modelDescription.xml: {e}")))?;
            Fmi3Import::new(dir, &strip_float64_units(&xml))
                .map_err(|e| load(format!("modelDescription.xml (units stripped): {e}")))
        }
        Err(e) => Err(load(e.to_string())),
    }
}

/// The FMI version declared by an archive's modelDescription.
///
/// # Errors
/// [`FmuError::Load`] when the archive or its modelDescription cannot be read.
pub fn peek_version(path: &Path) -> Result<FmiVersion, FmuError> {
    let v = fmi::import::peek_descr_path(path)
        .map_err(|e| FmuError::Load { path: path.to_owned(), reason: e.to_string() })?;
    let s = fmi::schema::traits::FmiModelDescription::version_string(&v).to_owned();
    if s.starts_with('3') {
        Ok(FmiVersion::V3)
    } else if s.starts_with('2') {
        Ok(FmiVersion::V2)
    } else {
        Err(FmuError::Load { path: path.to_owned(), reason: format!("FMI version {s:?}") })
    }
}

#[allow(clippy::large_enum_variant)] // a handful per run, never moved around
enum Inst {
    V3(Cs3),
    V2(Cs2),
}

/// One Co-Simulation instance of an FMU of either version.
pub struct FmuInstance {
    name: String,
    model_identifier: String,
    version: FmiVersion,
    token: String,
    path: PathBuf,
    vars: BTreeMap<String, VarInfo>,
    inst: Inst,
    messages: Vec<LogMessage>,
    time_s: f64,
    // Keeps the extracted archive (and the loaded library) alive as long as the instance;
    // declared last so it is dropped after the instance is freed.
    _import: Box<dyn std::any::Any>,
}

impl std::fmt::Debug for FmuInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuInstance")
            .field("name", &self.name)
            .field("model_identifier", &self.model_identifier)
            .field("version", &self.version)
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

impl FmuInstance {
    /// Loads `path` (FMI `version`) and instantiates it for Co-Simulation as `name`, with
    /// logging on.
    ///
    /// # Errors
    /// Load or version errors; [`FmuError::Call`] when instantiation fails.
    pub fn instantiate(name: &str, path: &Path, version: FmiVersion) -> Result<Self, FmuError> {
        install_logger();
        let _ = take_captured();
        let found = peek_version(path)?;
        if found != version {
            return Err(FmuError::Version {
                path: path.to_owned(),
                found: found.as_str().to_owned(),
                expected: version.as_str().to_owned(),
            });
        }
        let mut vars = BTreeMap::new();
        let fail = |call: &str, e: String| FmuError::Call {
            instance: name.to_owned(),
            call: call.to_owned(),
            time_s: 0.0,
            status: e,
            messages: take_captured(),
        };
        match version {
            FmiVersion::V3 => {
                use fmi::schema::fmi3::{AbstractVariableTrait as _, Causality as C};
                let import = load_fmi3(path)?;
                let md = import.model_description();
                let model_identifier =
                    md.co_simulation.as_ref().map(|cs| cs.model_identifier.clone()).ok_or_else(
                        || FmuError::Load {
                            path: path.to_owned(),
                            reason: "no Co-Simulation interface".to_owned(),
                        },
                    )?;
                let token = md.instantiation_token.clone();
                let mv = &md.model_variables;
                let cz = |c: C| match c {
                    C::Parameter | C::CalculatedParameter | C::StructuralParameter => {
                        Causality::Parameter
                    }
                    C::Input => Causality::Input,
                    C::Output => Causality::Output,
                    _ => Causality::Other,
                };
                for v in mv.float64() {
                    vars.insert(
                        v.name().to_owned(),
                        VarInfo {
                            vr: v.value_reference(),
                            ty: VarType::Float64,
                            causality: cz(v.causality()),
                        },
                    );
                }
                for v in mv.int32() {
                    let info = VarInfo {
                        vr: v.value_reference(),
                        ty: VarType::Int32,
                        causality: cz(v.causality()),
                    };
                    vars.insert(v.name().to_owned(), info);
                }
                for v in mv.boolean() {
                    let info = VarInfo {
                        vr: v.value_reference(),
                        ty: VarType::Boolean,
                        causality: cz(v.causality()),
                    };
                    vars.insert(v.name().to_owned(), info);
                }
                for v in mv.string() {
                    let info = VarInfo {
                        vr: v.value_reference(),
                        ty: VarType::String,
                        causality: cz(v.causality()),
                    };
                    vars.insert(v.name().to_owned(), info);
                }
                let inst = import
                    .instantiate_cs(name, false, true, false, false, &[])
                    .map_err(|e| fail("fmi3InstantiateCoSimulation", e.to_string()))?;
                let messages = take_captured();
                Ok(Self {
                    name: name.to_owned(),
                    model_identifier,
                    version,
                    token,
                    path: path.to_owned(),
                    vars,
                    inst: Inst::V3(inst),
                    messages,
                    time_s: 0.0,
                    _import: Box::new(import),
                })
            }
            FmiVersion::V2 => {
                use fmi::schema::fmi2::{Causality as C, ScalarVariableElement as E};
                let import: Fmi2Import = fmi::import::from_path(path)
                    .map_err(|e| FmuError::Load { path: path.to_owned(), reason: e.to_string() })?;
                let md = import.model_description();
                let model_identifier =
                    md.co_simulation.as_ref().map(|cs| cs.model_identifier.clone()).ok_or_else(
                        || FmuError::Load {
                            path: path.to_owned(),
                            reason: "no Co-Simulation interface".to_owned(),
                        },
                    )?;
                let token = md.guid.clone();
                for v in md.get_model_variables() {
                    let ty = match v.elem {
                        E::Real { .. } => VarType::Float64,
                        E::Integer { .. } | E::Enumeration => VarType::Int32,
                        E::Boolean { .. } => VarType::Boolean,
                        E::String => VarType::String,
                    };
                    let causality = match v.causality {
                        C::Parameter | C::CalculatedParameter => Causality::Parameter,
                        C::Input => Causality::Input,
                        C::Output => Causality::Output,
                        _ => Causality::Other,
                    };
                    vars.insert(v.name.clone(), VarInfo { vr: v.value_reference, ty, causality });
                }
                let inst = import
                    .instantiate_cs(name, false, true)
                    .map_err(|e| fail("fmi2Instantiate", e.to_string()))?;
                let messages = take_captured();
                Ok(Self {
                    name: name.to_owned(),
                    model_identifier,
                    version,
                    token,
                    path: path.to_owned(),
                    vars,
                    inst: Inst::V2(inst),
                    messages,
                    time_s: 0.0,
                    _import: Box::new(import),
                })
            }
        }
    }

    /// Instance name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Model identifier of the Co-Simulation interface.
    #[must_use]
    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    /// FMI version.
    #[must_use]
    pub fn version(&self) -> FmiVersion {
        self.version
    }

    /// FMI 3.0 instantiationToken or FMI 2.0 guid.
    #[must_use]
    pub fn instantiation_token(&self) -> &str {
        &self.token
    }

    /// Path of the archive.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Every variable by name.
    #[must_use]
    pub fn variables(&self) -> &BTreeMap<String, VarInfo> {
        &self.vars
    }

    /// Names of the variables of one causality, in name order.
    #[must_use]
    pub fn names(&self, causality: Causality) -> Vec<&str> {
        self.vars
            .iter()
            .filter(|(_, v)| v.causality == causality)
            .map(|(n, _)| n.as_str())
            .collect()
    }

    /// The log messages collected so far (at most [`MAX_MESSAGES`]).
    #[must_use]
    pub fn messages(&self) -> &[LogMessage] {
        &self.messages
    }

    /// One variable, with an error listing the valid names of `causality` if unknown.
    ///
    /// # Errors
    /// [`FmuError::UnknownVariable`].
    pub fn var(&self, name: &str, causality: Option<Causality>) -> Result<&VarInfo, FmuError> {
        self.vars.get(name).ok_or_else(|| {
            let hint = match causality {
                Some(c) => {
                    let names: Vec<&str> =
                        self.names(c).into_iter().filter(|n| !n.contains('[')).collect();
                    let what = match c {
                        Causality::Parameter => "parameters",
                        Causality::Input => "inputs",
                        Causality::Output => "outputs",
                        Causality::Other => "other variables",
                    };
                    format!("; its {what} are: {} (plus the array slots)", names.join(", "))
                }
                None => String::new(),
            };
            FmuError::UnknownVariable {
                instance: self.name.clone(),
                model: self.model_identifier.clone(),
                variable: name.to_owned(),
                hint,
            }
        })
    }

    fn collect(&mut self) {
        let new = take_captured();
        if !new.is_empty() {
            self.messages.extend(new);
            if self.messages.len() > MAX_MESSAGES {
                let drop = self.messages.len() - MAX_MESSAGES;
                self.messages.drain(..drop);
            }
        }
    }

    fn check<T, E: std::fmt::Display>(
        &mut self,
        r: Result<T, E>,
        call: impl FnOnce() -> String,
    ) -> Result<T, FmuError> {
        self.collect();
        r.map_err(|e| FmuError::Call {
            instance: self.name.clone(),
            call: call(),
            time_s: self.time_s,
            status: e.to_string(),
            messages: self.messages.clone(),
        })
    }

    fn prefix(&self) -> &'static str {
        match self.version {
            FmiVersion::V3 => "fmi3",
            FmiVersion::V2 => "fmi2",
        }
    }

    /// Sets Float64 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_float64(vrs, values).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.set_real(vrs, values).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}SetFloat64/Real(vr {vrs:?})"))
    }

    /// Sets Int32 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_int32(vrs, values).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.set_integer(vrs, values).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}SetInt32/Integer(vr {vrs:?})"))
    }

    /// Sets Boolean values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_boolean(vrs, values).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => {
                let v: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
                i.set_boolean(vrs, &v).map(drop).map_err(|e| e.to_string())
            }
        };
        let p = self.prefix();
        self.check(r, || format!("{p}SetBoolean(vr {vrs:?})"))
    }

    /// Sets String values.
    ///
    /// # Errors
    /// [`FmuError::Call`]; [`FmuError::BadValue`] for a string with a NUL byte.
    pub fn set_str(&mut self, vrs: &[u32], values: &[String]) -> Result<(), FmuError> {
        let mut c = Vec::with_capacity(values.len());
        for s in values {
            c.push(CString::new(s.as_str()).map_err(|_| FmuError::BadValue {
                instance: self.name.clone(),
                variable: format!("vr {vrs:?}"),
                reason: "a string with a NUL byte".to_owned(),
            })?);
        }
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_string(vrs, &c).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.set_string(vrs, &c).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}SetString(vr {vrs:?})"))
    }

    /// Gets Float64 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_f64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_float64(vrs, out).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.get_real(vrs, out).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}GetFloat64/Real(vr {vrs:?})"))
    }

    /// Gets Int32 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_i32(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_int32(vrs, out).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.get_integer(vrs, out).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}GetInt32/Integer(vr {vrs:?})"))
    }

    /// Gets Boolean values.
    ///
    /// # Errors
    /// [`FmuError::Call`]; an FMI 2.0 boolean other than 0/1 is an error too.
    pub fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_boolean(vrs, out).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => {
                let mut v = vec![-1i32; vrs.len()];
                match i.get_boolean(vrs, &mut v) {
                    Ok(_) => {
                        let mut bad = None;
                        for (o, x) in out.iter_mut().zip(&v) {
                            match x {
                                0 => *o = false,
                                1 => *o = true,
                                x => bad = Some(*x),
                            }
                        }
                        match bad {
                            Some(x) => Err(format!("{x}, which is no fmi2Boolean")),
                            None => Ok(()),
                        }
                    }
                    Err(e) => Err(e.to_string()),
                }
            }
        };
        let p = self.prefix();
        self.check(r, || format!("{p}GetBoolean(vr {vrs:?})"))
    }

    /// Gets String values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_str(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), FmuError> {
        let mut v = vec![CString::default(); vrs.len()];
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_string(vrs, &mut v).map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.get_string(vrs, &mut v).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}GetString(vr {vrs:?})"))?;
        for (o, s) in out.iter_mut().zip(v) {
            *o = s.to_string_lossy().into_owned();
        }
        Ok(())
    }

    /// Sets one variable by name from a [`Value`], converting integers to reals for
    /// Float64 variables; any other type mismatch is an error.
    ///
    /// # Errors
    /// Unknown variable, [`FmuError::BadValue`], [`FmuError::Call`].
    pub fn set_value(&mut self, name: &str, value: &Value) -> Result<(), FmuError> {
        let v = self.var(name, Some(Causality::Parameter))?.clone();
        let bad = |reason: String| FmuError::BadValue {
            instance: self.name.clone(),
            variable: name.to_owned(),
            reason,
        };
        let got = match value {
            Value::Real(_) => "a real",
            Value::Int(_) => "an integer",
            Value::Bool(_) => "a boolean",
            Value::Str(_) => "a string",
        };
        match (v.ty, value) {
            (VarType::Float64, Value::Real(x)) => self.set_f64(&[v.vr], &[*x]),
            (VarType::Float64, Value::Int(x)) => self.set_f64(&[v.vr], &[*x as f64]),
            (VarType::Int32, Value::Int(x)) => {
                let x = i32::try_from(*x)
                    .map_err(|_| bad(format!("{x} is outside the Int32 range")))?;
                self.set_i32(&[v.vr], &[x])
            }
            (VarType::Boolean, Value::Bool(b)) => self.set_bool(&[v.vr], &[*b]),
            (VarType::String, Value::Str(s)) => self.set_str(&[v.vr], std::slice::from_ref(s)),
            (ty, _) => Err(bad(format!("is {}, got {got} ({})", ty.name(), value.to_text()))),
        }
    }

    /// Reads one variable by name.
    ///
    /// # Errors
    /// Unknown variable, [`FmuError::Call`].
    pub fn get_value(&mut self, name: &str) -> Result<Value, FmuError> {
        let v = self.var(name, None)?.clone();
        Ok(match v.ty {
            VarType::Float64 => {
                let mut x = [0.0];
                self.get_f64(&[v.vr], &mut x)?;
                Value::Real(x[0])
            }
            VarType::Int32 => {
                let mut x = [0];
                self.get_i32(&[v.vr], &mut x)?;
                Value::Int(i64::from(x[0]))
            }
            VarType::Boolean => {
                let mut x = [false];
                self.get_bool(&[v.vr], &mut x)?;
                Value::Bool(x[0])
            }
            VarType::String => {
                let mut x = [String::new()];
                self.get_str(&[v.vr], &mut x)?;
                Value::Str(std::mem::take(&mut x[0]))
            }
        })
    }

    /// Enters initialization mode (start time `start_s`, no stop time, no tolerance).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn enter_initialization(&mut self, start_s: f64) -> Result<(), FmuError> {
        self.time_s = start_s;
        let r = match &mut self.inst {
            Inst::V3(i) => i
                .enter_initialization_mode(None, start_s, None)
                .map(drop)
                .map_err(|e| e.to_string()),
            Inst::V2(i) => i
                .setup_experiment(None, start_s, None)
                .and_then(|_| i.enter_initialization_mode())
                .map(drop)
                .map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}EnterInitializationMode"))
    }

    /// Leaves initialization mode.
    ///
    /// # Errors
    /// [`FmuError::Call`] (e.g. an inconsistent parameter set).
    pub fn exit_initialization(&mut self) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.exit_initialization_mode().map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.exit_initialization_mode().map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}ExitInitializationMode"))
    }

    /// One Co-Simulation step from `t_s` by `h_s`. An FMU that asks to terminate or returns
    /// early is an error too (the master cannot continue on the common time grid).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmuError> {
        self.time_s = t_s;
        let r = match &mut self.inst {
            Inst::V3(i) => {
                let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                match i.do_step(t_s, h_s, true, &mut ev, &mut term, &mut early, &mut last) {
                    Ok(_) if term => Err("terminateSimulation = true".to_owned()),
                    Ok(_) if early => Err(format!("earlyReturn at t = {last}")),
                    Ok(_) => Ok(()),
                    Err(e) => Err(e.to_string()),
                }
            }
            Inst::V2(i) => i.do_step(t_s, h_s, true).map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}DoStep({t_s:?}, {h_s:?})"))
    }

    /// Terminates the instance (it is freed when dropped).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.terminate().map(drop).map_err(|e| e.to_string()),
            Inst::V2(i) => i.terminate().map(drop).map_err(|e| e.to_string()),
        };
        let p = self.prefix();
        self.check(r, || format!("{p}Terminate"))
    }
}

#[cfg(test)]
mod tests {
    use super::strip_float64_units;

    #[test]
    fn strip_float64_units_touches_only_float64_units() {
        let xml =
            r#"<Unit name="m"/><Float64 name="a" unit="m" start="1"/><Int32 name="b" unit="x"/>"#;
        assert_eq!(
            strip_float64_units(xml),
            r#"<Unit name="m"/><Float64 name="a" start="1"/><Int32 name="b" unit="x"/>"#
        );
    }
}
