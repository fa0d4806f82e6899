//! One FMU instance loaded from its `.fmu` archive by the project's own importer, either
//! FMI version, addressed by variable names, with every FMI status checked and the FMU's
//! log messages collected per instance.
//!
//! # Loading
//!
//! [`FmuInstance::instantiate`]:
//!
//! 1. reads `modelDescription.xml` from the archive (`zip`, deflate only) and parses what
//!    the master needs (`description.rs`, with `roxmltree`): fmiVersion, the Co-Simulation
//!    `modelIdentifier`, the instantiation token (FMI 2.0: guid), and each variable's
//!    value reference, type and causality. Attributes the master does not use (units,
//!    ranges, …) are not read, so any valid modelDescription loads;
//! 2. extracts the archive into a temporary directory (removed when the instance is
//!    dropped) and loads `binaries/<platform>/<modelIdentifier>.<so|dylib|dll>` for the
//!    running machine (FMI 3.0 `x86_64-linux`, …; FMI 2.0 `linux64`, …) with `libloading`;
//! 3. resolves each function the master calls with its type from `uavtrack-fmi-abi` and
//!    instantiates it for Co-Simulation (logging on, not visible; FMI 3.0 without event mode
//!    or early return). The resources are passed as the standard says: FMI 3.0 an absolute
//!    path with a trailing separator, FMI 2.0 a `file://` URI.
//!
//! A missing or malformed modelDescription, a wrong fmiVersion, a missing binary for this
//! platform, a missing symbol: each is an [`FmuError::Load`] naming the archive, the file
//! inside it and the element or function. The archive itself (limits, bounded extraction,
//! platform directories) is `archive.rs`; the `unsafe` code is confined to `ffi.rs`.
//!
//! # Log messages
//!
//! Every instance gets its own log environment: the FMU's messages (FMI 3.0 `logMessage`,
//! FMI 2.0 `logger` through a small C shim that formats the `printf` arguments, see
//! `ffi.rs`) are kept there and moved into the instance's list after every call, at most
//! [`MAX_MESSAGES`]; an [`FmuError::Call`] carries the most recent ones.

mod archive;
mod description;
mod ffi;

use std::collections::BTreeMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use crate::sink::Value;

/// Most log messages kept per instance (the oldest are dropped first).
pub const MAX_MESSAGES: usize = 200;

/// FMI version of an archive (the one definition is in `uavtrack-fmi-abi`).
pub use uavtrack_fmi_abi::FmiVersion;

pub use archive::{
    MAX_ARCHIVE_ENTRIES, MAX_EXTRACTED_BYTES, extract_archive, file_uri, peek_version, platform_dir,
};
use archive::{MODEL_DESCRIPTION, extract_bounded, open_archive, read_model_description};
pub use description::Description;

/// The modelDescription of the archive at `path`, without loading its binary: what the
/// master reads of it, and its text (within the archive's limits; for writers of system
/// files that need more, e.g. unit definitions).
///
/// # Errors
/// [`FmuError::Load`] naming the archive: not a regular file or not a zip archive, too
/// many entries, no or too large a modelDescription, or one the master refuses.
pub fn describe(path: &Path) -> Result<(Description, String), FmuError> {
    let mut archive = open_archive(path)?;
    let xml = read_model_description(path, &mut archive)?;
    let md = description::parse(&xml)
        .map_err(|e| load_error(path, format!("{MODEL_DESCRIPTION}: {e}")))?;
    Ok((md, xml))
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
    /// The start value as the modelDescription writes it (`None`: no start value).
    pub start: Option<String>,
    /// The unit as the modelDescription declares it (FMI 3.0 `unit` attribute, FMI 2.0 the
    /// type element's; `None`: none declared).
    pub unit: Option<String>,
}

/// One log message of an FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct LogMessage {
    /// The FMI status of the message: `Info` (OK), `Warning`, `Discard`, `Error` or `Fatal`.
    pub level: String,
    /// Log category (e.g. `logStatusError`), both FMI versions.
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
    /// The archive cannot be opened, extracted or parsed, or its binary not loaded: the
    /// reason names the file inside the archive and the element or symbol.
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

/// The FMI 2.0 logger of the importer (`csrc/fmi2_logger.c`) as a plain C function
/// pointer: it formats the message and calls the sink whose pointer is the first field of
/// the component environment (`void (*)(void *env, const char *instance, unsigned status,
/// const char *category, const char *message)`).
#[must_use]
pub fn fmi2_logger_shim() -> uavtrack_fmi_abi::fmi2::fmi2CallbackLogger {
    ffi::fmi2_logger_shim()
}

fn load_error(path: &Path, reason: impl Into<String>) -> FmuError {
    FmuError::Load { path: path.to_owned(), reason: reason.into() }
}

#[allow(clippy::large_enum_variant)] // a handful per run, never moved around
enum Inst {
    V3(ffi::Instance3),
    V2(ffi::Instance2),
}

impl Inst {
    fn take_messages(&self) -> Vec<LogMessage> {
        match self {
            Self::V3(i) => i.take_messages(),
            Self::V2(i) => i.take_messages(),
        }
    }
}

/// One Co-Simulation instance of an FMU of either version.
pub struct FmuInstance {
    name: String,
    model_identifier: String,
    version: FmiVersion,
    token: String,
    path: PathBuf,
    vars: BTreeMap<String, VarInfo>,
    // Freed (and its library unloaded) when dropped, before the directory below.
    inst: Inst,
    messages: Vec<LogMessage>,
    time_s: f64,
    // The extracted archive; declared last so it is removed after the instance is freed.
    _dir: tempfile::TempDir,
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
    /// logging on (see the module docs).
    ///
    /// # Errors
    /// Load or version errors; [`FmuError::Call`] when instantiation fails.
    pub fn instantiate(name: &str, path: &Path, version: FmiVersion) -> Result<Self, FmuError> {
        let mut archive = open_archive(path)?;
        let xml = read_model_description(path, &mut archive)?;
        let md = description::parse(&xml)
            .map_err(|e| load_error(path, format!("{MODEL_DESCRIPTION}: {e}")))?;
        if md.version != version {
            return Err(FmuError::Version {
                path: path.to_owned(),
                found: md.version.as_str().to_owned(),
                expected: version.as_str().to_owned(),
            });
        }
        let platform = platform_dir(version).ok_or_else(|| {
            load_error(
                path,
                format!(
                    "FMI {} defines no binary directory for {}-{}",
                    version.as_str(),
                    std::env::consts::ARCH,
                    std::env::consts::OS
                ),
            )
        })?;
        let binary =
            format!("binaries/{platform}/{}{}", md.model_identifier, std::env::consts::DLL_SUFFIX);
        if archive.index_for_name(&binary).is_none() {
            let mut present: Vec<&str> = archive
                .file_names()
                .filter(|n| n.starts_with("binaries/") && !n.ends_with('/'))
                .collect();
            present.sort_unstable();
            let present = if present.is_empty() { "none".to_owned() } else { present.join(", ") };
            return Err(load_error(
                path,
                format!(
                    "no binary for this platform: {binary} is not in the archive (binaries: {present})"
                ),
            ));
        }
        let dir = tempfile::Builder::new()
            .prefix("uavtrack-fmu-")
            .tempdir()
            .map_err(|e| load_error(path, format!("temporary directory: {e}")))?;
        extract_bounded(path, &mut archive, dir.path(), MAX_EXTRACTED_BYTES)?;
        let resources = dir.path().join("resources");
        let lib = dir.path().join(&binary);
        let made = match version {
            FmiVersion::V3 => {
                let mut res = resources.to_string_lossy().into_owned();
                res.push(std::path::MAIN_SEPARATOR);
                ffi::Instance3::instantiate(&lib, &binary, name, &md.token, &res).map(Inst::V3)
            }
            FmiVersion::V2 => {
                ffi::Instance2::instantiate(&lib, &binary, name, &md.token, &file_uri(&resources))
                    .map(Inst::V2)
            }
        };
        let inst = made.map_err(|f| match f {
            ffi::Failure::Load(reason) => load_error(path, reason),
            ffi::Failure::Instantiate { call, messages } => FmuError::Call {
                instance: name.to_owned(),
                call: call.to_owned(),
                time_s: 0.0,
                status: "a null instance".to_owned(),
                messages,
            },
        })?;
        let messages = inst.take_messages();
        Ok(Self {
            name: name.to_owned(),
            model_identifier: md.model_identifier,
            version,
            token: md.token,
            path: path.to_owned(),
            vars: md.vars,
            inst,
            messages,
            time_s: 0.0,
            _dir: dir,
        })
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
        let new = self.inst.take_messages();
        if !new.is_empty() {
            self.messages.extend(new);
            if self.messages.len() > MAX_MESSAGES {
                let drop = self.messages.len() - MAX_MESSAGES;
                self.messages.drain(..drop);
            }
        }
    }

    fn check<T>(
        &mut self,
        r: Result<T, String>,
        call: impl FnOnce() -> String,
    ) -> Result<T, FmuError> {
        self.collect();
        r.map_err(|status| FmuError::Call {
            instance: self.name.clone(),
            call: call(),
            time_s: self.time_s,
            status,
            messages: self.messages.clone(),
        })
    }

    /// Sets Float64 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_f64(vrs, values),
            Inst::V2(i) => i.set_f64(vrs, values),
        };
        let f = self.fn_name("SetFloat64", "SetReal");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Sets Int32 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_i32(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_i32(vrs, values),
            Inst::V2(i) => i.set_i32(vrs, values),
        };
        let f = self.fn_name("SetInt32", "SetInteger");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Sets Boolean values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.set_bool(vrs, values),
            Inst::V2(i) => i.set_bool(vrs, values),
        };
        let f = self.fn_name("SetBoolean", "SetBoolean");
        self.check(r, || format!("{f}(vr {vrs:?})"))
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
            Inst::V3(i) => i.set_str(vrs, &c),
            Inst::V2(i) => i.set_str(vrs, &c),
        };
        let f = self.fn_name("SetString", "SetString");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Gets Float64 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_f64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_f64(vrs, out),
            Inst::V2(i) => i.get_f64(vrs, out),
        };
        let f = self.fn_name("GetFloat64", "GetReal");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Gets Int32 values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_i32(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_i32(vrs, out),
            Inst::V2(i) => i.get_i32(vrs, out),
        };
        let f = self.fn_name("GetInt32", "GetInteger");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Gets Boolean values.
    ///
    /// # Errors
    /// [`FmuError::Call`]; a boolean other than 0/1 (either version) is an error too.
    pub fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_bool(vrs, out),
            Inst::V2(i) => i.get_bool(vrs, out),
        };
        let f = self.fn_name("GetBoolean", "GetBoolean");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// Gets String values.
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn get_str(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.get_str(vrs, out),
            Inst::V2(i) => i.get_str(vrs, out),
        };
        let f = self.fn_name("GetString", "GetString");
        self.check(r, || format!("{f}(vr {vrs:?})"))
    }

    /// The C name of a function: `fmi3<v3>` or `fmi2<v2>`.
    fn fn_name(&self, v3: &str, v2: &str) -> String {
        match self.version {
            FmiVersion::V3 => format!("fmi3{v3}"),
            FmiVersion::V2 => format!("fmi2{v2}"),
        }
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

    /// Enters initialization mode (start time `start_s`, no stop time, no tolerance; FMI 2.0:
    /// `fmi2SetupExperiment`, then `fmi2EnterInitializationMode`).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn enter_initialization(&mut self, start_s: f64) -> Result<(), FmuError> {
        self.time_s = start_s;
        let (r, f) = match &mut self.inst {
            Inst::V3(i) => (i.enter_initialization_mode(start_s), "fmi3EnterInitializationMode"),
            Inst::V2(i) => match i.setup_experiment(start_s) {
                Ok(()) => (i.enter_initialization_mode(), "fmi2EnterInitializationMode"),
                Err(e) => (Err(e), "fmi2SetupExperiment"),
            },
        };
        self.check(r, || f.to_owned())
    }

    /// Leaves initialization mode.
    ///
    /// # Errors
    /// [`FmuError::Call`] (e.g. an inconsistent parameter set).
    pub fn exit_initialization(&mut self) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.exit_initialization_mode(),
            Inst::V2(i) => i.exit_initialization_mode(),
        };
        let f = self.fn_name("ExitInitializationMode", "ExitInitializationMode");
        self.check(r, || f)
    }

    /// One Co-Simulation step from `t_s` by `h_s`. An FMU that asks to terminate or returns
    /// early is an error too (the master cannot continue on the common time grid).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmuError> {
        self.time_s = t_s;
        let r = match &mut self.inst {
            Inst::V3(i) => match i.do_step(t_s, h_s) {
                Ok((true, _, _)) => Err("terminateSimulation = true".to_owned()),
                Ok((_, true, last)) => Err(format!("earlyReturn at t = {last}")),
                Ok(_) => Ok(()),
                Err(e) => Err(e),
            },
            Inst::V2(i) => i.do_step(t_s, h_s),
        };
        let f = self.fn_name("DoStep", "DoStep");
        self.check(r, || format!("{f}({t_s:?}, {h_s:?})"))
    }

    /// Terminates the instance (it is freed when dropped).
    ///
    /// # Errors
    /// [`FmuError::Call`].
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        let r = match &mut self.inst {
            Inst::V3(i) => i.terminate(),
            Inst::V2(i) => i.terminate(),
        };
        let f = self.fn_name("Terminate", "Terminate");
        self.check(r, || f)
    }
}
