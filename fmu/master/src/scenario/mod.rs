//! Scenarios: which FMUs run, with which parameters, wired how, for how long.
//!
//! # File format (TOML)
//!
//! ```toml
//! name = "tracking-gimbaled"          # required
//! description = "one line"           # optional
//! kind = "tracking"                  # a label for the sink (e.g. which channels a recorder writes)
//! duration_s = 120.0                 # stop time, s (start is always 0)
//! step_s = 0.01                      # macro step of the master, s
//! seed = 42                          # master seed (see derive_seed)
//! fmi_version = 3                    # 3 or 2: which archive of every FMU is loaded
//! stepping = "gauss-seidel"          # or "jacobi": the order of a macro step (crate::sim)
//!
//! [settings]                         # optional: keys exactly as with --set (the master's
//! seed = 7                           # own, a project's KeyHook's, <instance>.<variable>)
//! "tracker.buffer_m" = 5.0           # dotted keys may be quoted or nested tables
//!
//! [[instance]]                       # stepping order = declaration order
//! name = "tracker"                   # instance name (unique, no '.')
//! fmu = "tracker"                    # model identifier, or a path to a .fmu
//! step_s = 0.01                      # this instance's communication step (k * step_s)
//! [instance.parameters]              # FMU parameters by variable name
//! buffer_m = 4.0
//! [instance.inputs]                  # constant inputs, set once before initialization
//!
//! [[connection]]                     # output -> input, both "instance.variable"
//! from = "vehicle.x_m"
//! to = "tracker.x_m"
//! [[connection]]                     # [*]: every slot index present in both FMUs
//! from = "targets.target[*].x_meas_m"
//! to = "tracker.target[*].x_meas_m"
//! ```
//!
//! `fmu` is a model identifier (resolved by [`crate::locate`]) unless it contains a path
//! separator or ends in `.fmu`; a relative path is relative to the scenario file's
//! directory. An SSP system (`.ssp`) is read into this same type by the `uavtrack-ssp`
//! crate; the master itself reads TOML only.
//!
//! # Keys (`--set key=value` and `[settings]`)
//!
//! The master's own keys are `duration_s`, `step_s`, `seed`, `fmi_version`, `stepping` and
//! `<instance>.<variable>`: the latter sets that FMU parameter directly; its value is read
//! as a TOML literal (`1.5`, `3`, `true`, `"text"`), else as a bare string, and type-checked
//! against the modelDescription when the simulation is built. A project adds its own
//! shortcut keys through a [`KeyHook`] given to [`Scenario::from_toml`] (e.g. one key that
//! sets two FMU parameters, or a [`ParameterScale`], which needs the FMU's start values and
//! is applied when the simulation is built, so it stays in `[settings]`). Keys apply in
//! order: the last write wins.
//!
//! Parsing and validation are here; applying keys is `keys.rs`, writing the resolved
//! scenario back as TOML `write.rs`.
//!
//! # Seeds
//!
//! Every Int32 parameter named `seed` or ending in `_seed` that the scenario does not set
//! explicitly gets [`derive_seed`]`(seed, instance, parameter)`: same master seed, same
//! FMU seeds; different instances and parameters get unrelated streams.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::fmu::FmiVersion;
use crate::sink::Value;

mod keys;
mod write;

pub use keys::{KeyHook, Keys, bad, parse_choice, parse_f64};

/// The order in which a macro step visits the instances (see [`crate::sim`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Stepping {
    /// In declared order, each instance's inputs from the latest outputs: those of
    /// instances earlier in the order are already at t_n+1 (the default).
    #[default]
    GaussSeidel,
    /// Every instance's inputs from the outputs at t_n, whatever the order: each connection
    /// delays by one macro step (what most masters, e.g. Ecos, do).
    Jacobi,
}

impl Stepping {
    /// The scenario-file and `--set` spelling: `gauss-seidel` or `jacobi`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::GaussSeidel => "gauss-seidel",
            Self::Jacobi => "jacobi",
        }
    }

    /// Parses [`Stepping::as_str`]'s spelling.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        match text.trim() {
            "gauss-seidel" => Some(Self::GaussSeidel),
            "jacobi" => Some(Self::Jacobi),
            _ => None,
        }
    }
}

/// One FMU instance of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct InstanceSpec {
    /// Instance name (unique, no `.`).
    pub name: String,
    /// Model identifier (e.g. `multirotor`) or path of a `.fmu`.
    pub fmu: String,
    /// Communication step of this instance, s: a whole multiple of the macro step.
    pub step_s: f64,
    /// FMU parameters by variable name.
    pub parameters: BTreeMap<String, Value>,
    /// Constant inputs by variable name (set before initialization, never changed).
    pub inputs: BTreeMap<String, Value>,
}

/// One connection as written: `instance.variable`, with `[*]` for every slot.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConnectionSpec {
    /// Output, e.g. `vehicle.x_m` or `targets.target[*].x_meas_m`.
    pub from: String,
    /// Input, e.g. `tracker.x_m` or `tracker.target[*].x_meas_m`.
    pub to: String,
}

/// A scenario (see the module docs for the file format).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Name (built-in name or the file's `name`).
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Kind: a word the master does not interpret, handed to the sink in
    /// [`RunInfo::scenario_kind`](crate::RunInfo::scenario_kind) (a recorder may choose its
    /// channels from it).
    pub kind: String,
    /// Stop time, s (start time is 0).
    pub duration_s: f64,
    /// Macro step, s.
    pub step_s: f64,
    /// Master seed.
    pub seed: u64,
    /// FMI version of the archives loaded.
    pub fmi_version: FmiVersion,
    /// The order of a macro step (default Gauss–Seidel).
    pub stepping: Stepping,
    /// Parameters set relative to their value, applied when the simulation is built (the
    /// master knows no parameter names; the keys that make these do).
    pub scales: Vec<ParameterScale>,
    /// Instances in stepping order.
    pub instances: Vec<InstanceSpec>,
    /// Connections.
    pub connections: Vec<ConnectionSpec>,
    /// Directory that relative `.fmu` paths are relative to (the scenario file's).
    pub base_dir: Option<PathBuf>,
    /// The project's keys, if any (see [`KeyHook`]).
    pub keys: Option<Keys>,
}

/// A group of FMU parameters multiplied by one factor: each parameter's value in the
/// scenario, else the FMU's start value, times `factor`, set when the simulation is built
/// (only when `factor` is not 1). Made by a key (e.g. `tracker.mpc_weight_scale`), which is
/// how the resolved TOML writes it back, in `[settings]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterScale {
    /// The key that set it, written back by [`Scenario::to_toml`].
    pub key: String,
    /// The instance whose parameters are scaled.
    pub instance: String,
    /// The parameters scaled.
    pub parameters: Vec<String>,
    /// The factor (> 0).
    pub factor: f64,
}

/// A bad scenario or key.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// Neither a built-in nor a readable file.
    #[error("`{name}` is neither a built-in scenario ({builtins}) nor a readable file: {reason}")]
    NotFound {
        /// What was asked for.
        name: String,
        /// The built-in names.
        builtins: String,
        /// The file error.
        reason: String,
    },
    /// A scenario file that exists but is refused or cannot be read: not a regular file,
    /// larger than [`uavtrack_io::limits::SCENARIO_BYTES`], not UTF-8, no permission.
    #[error("{0}")]
    Unreadable(String),
    /// Not TOML.
    #[error("{origin}: not valid TOML: {message}")]
    Parse {
        /// File or built-in name.
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// A key that does not exist there.
    #[error("{place}: unknown key `{key}`; valid keys: {valid}")]
    UnknownKey {
        /// Where (file, table or `--set`).
        place: String,
        /// The key.
        key: String,
        /// The valid keys.
        valid: String,
    },
    /// A value that does not fit its key.
    #[error("{key} = {value:?}: {expected}")]
    BadValue {
        /// The key.
        key: String,
        /// The value as given.
        value: String,
        /// What is expected.
        expected: String,
    },
    /// A missing required field.
    #[error("{origin}: missing `{field}`")]
    Missing {
        /// File or built-in name, and table.
        origin: String,
        /// The field.
        field: String,
    },
    /// A scenario that is well-formed but inconsistent.
    #[error("scenario {scenario}: {reason}")]
    Invalid {
        /// Scenario name.
        scenario: String,
        /// Why.
        reason: String,
    },
}

/// Derived FMU seed: SplitMix64 of `master ^ FNV-1a-64("instance.parameter")`, top 31
/// bits (0 ..= 2^31 − 1, the range of an Int32 seed parameter).
#[must_use]
pub fn derive_seed(master: u64, instance: &str, parameter: &str) -> i32 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in instance.bytes().chain(std::iter::once(b'.')).chain(parameter.bytes()) {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mut z = (master ^ h).wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 33) as i32
}

/// Whether an Int32 parameter name is a seed ([`derive_seed`] applies).
#[must_use]
pub fn is_seed_name(name: &str) -> bool {
    name == "seed" || name.ends_with("_seed")
}

fn toml_to_value(v: &toml::Value) -> Option<Value> {
    match v {
        toml::Value::Float(x) => Some(Value::Real(*x)),
        toml::Value::Integer(i) => Some(Value::Int(*i)),
        toml::Value::Boolean(b) => Some(Value::Bool(*b)),
        toml::Value::String(s) => Some(Value::Str(s.clone())),
        _ => None,
    }
}

/// Text of a TOML scalar as `--set` would receive it.
fn toml_to_text(v: &toml::Value) -> Option<String> {
    match v {
        toml::Value::String(s) => Some(s.clone()),
        toml::Value::Float(x) => Some(format!("{x:?}")),
        toml::Value::Integer(i) => Some(i.to_string()),
        toml::Value::Boolean(b) => Some(b.to_string()),
        _ => None,
    }
}

/// A `--set` value of a generic key: a TOML literal, else the bare text.
fn parse_literal(raw: &str) -> Value {
    let t = raw.trim();
    let wrapped = format!("v = {t}");
    if let Ok(tab) = wrapped.parse::<toml::Table>()
        && let Some(v) = tab.get("v").and_then(toml_to_value)
    {
        return v;
    }
    Value::Str(raw.to_owned())
}

fn flatten(prefix: &str, t: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in t {
        let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match v {
            toml::Value::Table(sub) => flatten(&key, sub, out),
            v => out.push((key, v.clone())),
        }
    }
}

impl Scenario {
    /// Parses a scenario from TOML text; `origin` names it in errors. Applies `[settings]`
    /// with the master's keys and those of `keys`.
    ///
    /// # Errors
    /// Parse errors, unknown keys, bad values, missing fields, an invalid scenario.
    pub fn from_toml(
        text: &str,
        origin: &str,
        base_dir: Option<PathBuf>,
        keys: Option<Keys>,
    ) -> Result<Self, ScenarioError> {
        let t: toml::Table = text.parse().map_err(|e: toml::de::Error| ScenarioError::Parse {
            origin: origin.to_owned(),
            message: e.to_string(),
        })?;
        const TOP: &[&str] = &[
            "name",
            "description",
            "kind",
            "duration_s",
            "step_s",
            "seed",
            "fmi_version",
            "stepping",
            "settings",
            "instance",
            "connection",
        ];
        check_keys(origin, &t, TOP)?;
        let missing = |field: &str| ScenarioError::Missing {
            origin: origin.to_owned(),
            field: field.to_owned(),
        };
        let wrong = |field: &str, v: &toml::Value, expected: &str| ScenarioError::BadValue {
            key: format!("{origin}: {field}"),
            value: v.to_string(),
            expected: expected.to_owned(),
        };
        let str_field = |field: &str, required: bool| -> Result<String, ScenarioError> {
            match t.get(field) {
                Some(toml::Value::String(s)) => Ok(s.clone()),
                Some(v) => Err(wrong(field, v, "a string")),
                None if required => Err(missing(field)),
                None => Ok(String::new()),
            }
        };
        let num_field = |field: &str| -> Result<f64, ScenarioError> {
            match t.get(field) {
                Some(toml::Value::Float(x)) => Ok(*x),
                Some(toml::Value::Integer(i)) => Ok(*i as f64),
                Some(v) => Err(wrong(field, v, "a number")),
                None => Err(missing(field)),
            }
        };
        let name = str_field("name", true)?;
        let description = str_field("description", false)?;
        let kind = str_field("kind", true)?;
        if kind.is_empty()
            || !kind.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
        {
            return Err(bad(&format!("{origin}: kind"), &kind, "a word (letters, digits, _ or -)"));
        }
        let duration_s = num_field("duration_s")?;
        let step_s = num_field("step_s")?;
        let seed = match t.get("seed") {
            Some(toml::Value::Integer(i)) if *i >= 0 => *i as u64,
            Some(v) => return Err(wrong("seed", v, "an integer >= 0")),
            None => return Err(missing("seed")),
        };
        let fmi_version = match t.get("fmi_version") {
            None => FmiVersion::V3,
            Some(toml::Value::Integer(i)) => FmiVersion::from_major(*i)
                .ok_or_else(|| wrong("fmi_version", &t["fmi_version"], "2 or 3"))?,
            Some(v) => return Err(wrong("fmi_version", v, "2 or 3")),
        };
        let stepping = match t.get("stepping") {
            None => Stepping::default(),
            Some(v @ toml::Value::String(s)) => {
                Stepping::parse(s).ok_or_else(|| wrong("stepping", v, "gauss-seidel | jacobi"))?
            }
            Some(v) => return Err(wrong("stepping", v, "gauss-seidel | jacobi")),
        };
        let mut instances = Vec::new();
        match t.get("instance") {
            Some(toml::Value::Array(a)) => {
                for (i, v) in a.iter().enumerate() {
                    let place = format!("{origin}: instance {}", i + 1);
                    let toml::Value::Table(it) = v else {
                        return Err(wrong("instance", v, "[[instance]] tables"));
                    };
                    instances.push(parse_instance(&place, it)?);
                }
            }
            Some(v) => return Err(wrong("instance", v, "[[instance]] tables")),
            None => return Err(missing("instance")),
        }
        let mut connections = Vec::new();
        match t.get("connection") {
            Some(toml::Value::Array(a)) => {
                for (i, v) in a.iter().enumerate() {
                    let place = format!("{origin}: connection {}", i + 1);
                    let toml::Value::Table(ct) = v else {
                        return Err(wrong("connection", v, "[[connection]] tables"));
                    };
                    check_keys(&place, ct, &["from", "to"])?;
                    let get = |k: &str| match ct.get(k) {
                        Some(toml::Value::String(s)) => Ok(s.clone()),
                        Some(v) => Err(wrong(&format!("connection {} {k}", i + 1), v, "a string")),
                        None => Err(ScenarioError::Missing {
                            origin: place.clone(),
                            field: k.to_owned(),
                        }),
                    };
                    connections.push(ConnectionSpec { from: get("from")?, to: get("to")? });
                }
            }
            Some(v) => return Err(wrong("connection", v, "[[connection]] tables")),
            None => {}
        }
        let mut s = Self {
            name,
            description,
            kind,
            duration_s,
            step_s,
            seed,
            fmi_version,
            stepping,
            scales: Vec::new(),
            instances,
            connections,
            base_dir,
            keys,
        };
        match t.get("settings") {
            Some(toml::Value::Table(st)) => {
                let mut flat = Vec::new();
                flatten("", st, &mut flat);
                for (k, v) in flat {
                    let text = toml_to_text(&v)
                        .ok_or_else(|| wrong(&format!("settings.{k}"), &v, "a scalar"))?;
                    s.set(&k, &text)?;
                }
            }
            Some(v) => return Err(wrong("settings", v, "a table")),
            None => {}
        }
        s.validate()?;
        Ok(s)
    }

    /// Checks what can be checked without the FMUs: positive times, steps that are whole
    /// multiples of the macro step, a duration that is a whole number of every instance's
    /// step, unique instance names, connections naming declared instances.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`].
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let inv = |reason: String| ScenarioError::Invalid { scenario: self.name.clone(), reason };
        if !(self.step_s.is_finite() && self.step_s > 0.0) {
            return Err(inv(format!("step_s = {} must be > 0", self.step_s)));
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return Err(inv(format!("duration_s = {} must be > 0", self.duration_s)));
        }
        let n = self.macro_steps();
        if (n as f64 * self.step_s - self.duration_s).abs() > 1e-9 * self.duration_s {
            return Err(inv(format!(
                "duration_s = {} is not a whole number of macro steps step_s = {}",
                self.duration_s, self.step_s
            )));
        }
        if self.instances.is_empty() {
            return Err(inv("no instances".to_owned()));
        }
        for (i, a) in self.instances.iter().enumerate() {
            if a.name.is_empty() || a.name.contains('.') || a.name.contains(char::is_whitespace) {
                return Err(inv(format!(
                    "instance name {:?}: non-empty, no '.' or spaces",
                    a.name
                )));
            }
            if self.instances[..i].iter().any(|b| b.name == a.name) {
                return Err(inv(format!("instance name `{}` declared twice", a.name)));
            }
            let r = self.ratio(a).map_err(inv)?;
            if n % r != 0 {
                return Err(inv(format!(
                    "duration_s = {} is not a whole number of steps of `{}` (step_s = {})",
                    self.duration_s, a.name, a.step_s
                )));
            }
        }
        for c in &self.connections {
            for end in [&c.from, &c.to] {
                let inst = end.split_once('.').map(|(i, _)| i);
                if !inst.is_some_and(|i| self.instances.iter().any(|x| x.name == i)) {
                    return Err(inv(format!(
                        "connection {} -> {}: `{end}` is not `instance.variable` of a declared instance ({})",
                        c.from,
                        c.to,
                        self.instance_names()
                    )));
                }
            }
            if c.from.contains("[*]") != c.to.contains("[*]") {
                return Err(inv(format!(
                    "connection {} -> {}: use [*] on both sides or neither",
                    c.from, c.to
                )));
            }
        }
        for sc in &self.scales {
            if !(sc.factor.is_finite() && sc.factor > 0.0) {
                return Err(inv(format!("{} = {} must be > 0", sc.key, sc.factor)));
            }
        }
        Ok(())
    }

    /// Number of macro steps, round(duration_s / step_s).
    #[must_use]
    pub fn macro_steps(&self) -> u64 {
        (self.duration_s / self.step_s).round() as u64
    }

    /// An instance's step as a whole number of macro steps.
    ///
    /// # Errors
    /// A message when it is not a positive whole multiple.
    pub fn ratio(&self, inst: &InstanceSpec) -> Result<u64, String> {
        let r = inst.step_s / self.step_s;
        if !(inst.step_s.is_finite() && r.round() >= 1.0 && (r - r.round()).abs() <= 1e-9 * r) {
            return Err(format!(
                "`{}`: step_s = {} is not a whole multiple of the macro step {}",
                inst.name, inst.step_s, self.step_s
            ));
        }
        Ok(r.round() as u64)
    }
}

fn parse_instance(place: &str, t: &toml::Table) -> Result<InstanceSpec, ScenarioError> {
    check_keys(place, t, &["name", "fmu", "step_s", "parameters", "inputs"])?;
    let missing =
        |f: &str| ScenarioError::Missing { origin: place.to_owned(), field: f.to_owned() };
    let wrong = |f: &str, v: &toml::Value, e: &str| ScenarioError::BadValue {
        key: format!("{place}: {f}"),
        value: v.to_string(),
        expected: e.to_owned(),
    };
    let string = |f: &str| match t.get(f) {
        Some(toml::Value::String(s)) => Ok(s.clone()),
        Some(v) => Err(wrong(f, v, "a string")),
        None => Err(missing(f)),
    };
    let name = string("name")?;
    let fmu = string("fmu")?;
    let step_s = match t.get("step_s") {
        Some(toml::Value::Float(x)) => *x,
        Some(toml::Value::Integer(i)) => *i as f64,
        Some(v) => return Err(wrong("step_s", v, "a number")),
        None => return Err(missing("step_s")),
    };
    let map = |f: &str| -> Result<BTreeMap<String, Value>, ScenarioError> {
        let mut m = BTreeMap::new();
        match t.get(f) {
            Some(toml::Value::Table(pt)) => {
                let mut flat = Vec::new();
                flatten("", pt, &mut flat);
                for (k, v) in flat {
                    let x = toml_to_value(&v).ok_or_else(|| {
                        wrong(&format!("{f}.{k}"), &v, "a number, boolean or string")
                    })?;
                    m.insert(k, x);
                }
            }
            Some(v) => return Err(wrong(f, v, "a table")),
            None => {}
        }
        Ok(m)
    };
    Ok(InstanceSpec { name, fmu, step_s, parameters: map("parameters")?, inputs: map("inputs")? })
}

fn check_keys(place: &str, t: &toml::Table, valid: &[&str]) -> Result<(), ScenarioError> {
    for k in t.keys() {
        if !valid.contains(&k.as_str()) {
            return Err(ScenarioError::UnknownKey {
                place: place.to_owned(),
                key: k.clone(),
                valid: valid.join(", "),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
