//! The keys of `--set` and `[settings]`: the master's own (`duration_s`, `step_s`, `seed`,
//! `fmi_version`, `stepping`, `<instance>.<variable>`), the [`KeyHook`] through which a project adds
//! its shortcut keys, and the value parsers those hooks share.

use super::{Scenario, ScenarioError, Stepping, parse_literal};
use crate::fmu::FmiVersion;
use crate::sink::Value;

/// The keys a project adds to `--set` and `[settings]`. The master knows only its own:
/// `duration_s`, `step_s`, `seed`, `fmi_version` and `<instance>.<variable>`; shortcut keys
/// that name FMU parameters (the project's are in `uavtrack-scenarios`) come from a hook.
pub trait KeyHook: Sync {
    /// Applies `key` if it is one of the hook's keys; `None` when it is not (the master then
    /// tries its own).
    fn apply(
        &self,
        scenario: &mut Scenario,
        key: &str,
        raw: &str,
    ) -> Option<Result<(), ScenarioError>>;
    /// Every valid key, comma-separated (the master's own included), for error messages.
    fn valid_keys(&self) -> String;
}

/// A scenario's [`KeyHook`] (compared by the keys it accepts).
#[derive(Clone, Copy)]
pub struct Keys(pub &'static dyn KeyHook);

impl std::fmt::Debug for Keys {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Keys({})", self.0.valid_keys())
    }
}

impl PartialEq for Keys {
    fn eq(&self, other: &Self) -> bool {
        self.0.valid_keys() == other.0.valid_keys()
    }
}

/// The master's own keys.
const OWN_KEYS: &str = "duration_s, step_s, seed, fmi_version, stepping, <instance>.<variable>";

/// A [`ScenarioError::BadValue`]: `value` of `key` is not `expected` (for [`KeyHook`]s).
#[must_use]
pub fn bad(key: &str, value: &str, expected: &str) -> ScenarioError {
    ScenarioError::BadValue {
        key: key.to_owned(),
        value: value.to_owned(),
        expected: expected.to_owned(),
    }
}

/// Parses a finite real in `[lo, hi]` (`(lo, hi]` when `lo_open`) for `key`.
///
/// # Errors
/// [`ScenarioError::BadValue`] naming the range.
pub fn parse_f64(
    key: &str,
    raw: &str,
    lo: f64,
    hi: f64,
    lo_open: bool,
) -> Result<f64, ScenarioError> {
    let expected =
        if lo_open { format!("a real in ({lo}, {hi}]") } else { format!("a real in [{lo}, {hi}]") };
    let x: f64 = raw.trim().parse().map_err(|_| bad(key, raw, &expected))?;
    let ok = x.is_finite() && x <= hi && if lo_open { x > lo } else { x >= lo };
    if ok { Ok(x) } else { Err(bad(key, raw, &expected)) }
}

/// Parses one of `choices` for `key`.
///
/// # Errors
/// [`ScenarioError::BadValue`] listing the choices.
pub fn parse_choice<'a>(
    key: &str,
    raw: &str,
    choices: &[&'a str],
) -> Result<&'a str, ScenarioError> {
    let t = raw.trim();
    choices
        .iter()
        .find(|c| **c == t)
        .copied()
        .ok_or_else(|| bad(key, raw, &format!("one of {}", choices.join(" | "))))
}

impl Scenario {
    /// Applies one `key=value`: the master's own keys, then those of the scenario's
    /// [`KeyHook`], then `<instance>.<variable>`.
    ///
    /// # Errors
    /// Unknown key (listing the valid keys), bad value, or a key that needs an instance this
    /// scenario does not have.
    pub fn set(&mut self, key: &str, raw: &str) -> Result<(), ScenarioError> {
        match key {
            "duration_s" => self.duration_s = parse_f64(key, raw, 0.0, 1e9, true)?,
            "step_s" => self.step_s = parse_f64(key, raw, 0.0, 1e6, true)?,
            "seed" => {
                self.seed = raw.trim().parse().map_err(|_| bad(key, raw, "an integer >= 0"))?;
            }
            "fmi_version" => {
                self.fmi_version = match raw.trim() {
                    "2" | "2.0" => FmiVersion::V2,
                    "3" | "3.0" => FmiVersion::V3,
                    _ => return Err(bad(key, raw, "2 or 3")),
                };
            }
            "stepping" => {
                self.stepping =
                    Stepping::parse(raw).ok_or_else(|| bad(key, raw, "gauss-seidel | jacobi"))?;
            }
            _ => {
                if let Some(k) = self.keys
                    && let Some(r) = k.0.apply(self, key, raw)
                {
                    return r;
                }
                let Some((inst, var)) = key.split_once('.') else {
                    return Err(ScenarioError::UnknownKey {
                        place: format!("scenario {}", self.name),
                        key: key.to_owned(),
                        valid: self.valid_keys(),
                    });
                };
                if var.is_empty() || !self.instances.iter().any(|i| i.name == inst) {
                    return Err(ScenarioError::UnknownKey {
                        place: format!("scenario {}", self.name),
                        key: key.to_owned(),
                        valid: format!(
                            "{}; or <instance>.<variable> with instance one of {}",
                            self.valid_keys(),
                            self.instance_names()
                        ),
                    });
                }
                let i = self.instance_index(key, inst)?;
                self.instances[i].parameters.insert(var.to_owned(), parse_literal(raw));
            }
        }
        Ok(())
    }

    /// Applies `key=value` strings in order (the CLI's `--set`).
    ///
    /// # Errors
    /// A string without `=`; see [`Scenario::set`].
    pub fn apply_sets<S: AsRef<str>>(&mut self, sets: &[S]) -> Result<(), ScenarioError> {
        for kv in sets {
            let kv = kv.as_ref();
            let (k, v) = kv.split_once('=').ok_or_else(|| {
                bad("--set", kv, "key=value (see `fmu-master keys` for the keys)")
            })?;
            self.set(k.trim(), v)?;
        }
        self.validate()
    }

    pub(super) fn valid_keys(&self) -> String {
        self.keys.map_or_else(|| OWN_KEYS.to_owned(), |k| k.0.valid_keys())
    }

    pub(super) fn instance_names(&self) -> String {
        self.instances.iter().map(|i| i.name.as_str()).collect::<Vec<_>>().join(", ")
    }

    /// The index of the instance named `instance`, which `key` needs.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming the key when there is no such instance.
    pub fn instance_index(&self, key: &str, instance: &str) -> Result<usize, ScenarioError> {
        self.instances.iter().position(|i| i.name == instance).ok_or_else(|| {
            ScenarioError::Invalid {
                scenario: self.name.clone(),
                reason: format!(
                    "key `{key}` needs an instance named `{instance}` (this scenario has: {})",
                    self.instance_names()
                ),
            }
        })
    }

    /// Sets parameter `var` of the instance named `instance` (for `key`).
    ///
    /// # Errors
    /// As [`Scenario::instance_index`].
    pub fn set_parameter(
        &mut self,
        key: &str,
        instance: &str,
        var: &str,
        v: Value,
    ) -> Result<(), ScenarioError> {
        let i = self.instance_index(key, instance)?;
        self.instances[i].parameters.insert(var.to_owned(), v);
        Ok(())
    }
}
