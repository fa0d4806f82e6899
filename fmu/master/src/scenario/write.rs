//! A scenario written back as TOML: the resolved scenario after every `--set`, which parses
//! back to the same scenario.

use std::fmt::Write as _;

use super::{ParameterScale, Scenario, Stepping};
use crate::sink::Value;

impl Scenario {
    /// The scenario as TOML (the resolved scenario after every `--set`; parses back to the
    /// same scenario).
    #[must_use]
    pub fn to_toml(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "name = {}", quote(&self.name));
        if !self.description.is_empty() {
            let _ = writeln!(s, "description = {}", quote(&self.description));
        }
        let _ = writeln!(s, "kind = {}", quote(&self.kind));
        let _ = writeln!(s, "duration_s = {}", real(self.duration_s));
        let _ = writeln!(s, "step_s = {}", real(self.step_s));
        let _ = writeln!(s, "seed = {}", self.seed);
        let _ = writeln!(s, "fmi_version = {}", self.fmi_version.major());
        // Only when not the default, so that existing resolved scenarios stay as they were.
        if self.stepping != Stepping::GaussSeidel {
            let _ = writeln!(s, "stepping = {}", quote(self.stepping.as_str()));
        }
        let scales: Vec<&ParameterScale> = self.scales.iter().filter(|s| s.factor != 1.0).collect();
        if !scales.is_empty() {
            let _ = writeln!(s, "\n[settings]");
            for sc in scales {
                let _ = writeln!(s, "{} = {}", quote(&sc.key), real(sc.factor));
            }
        }
        for i in &self.instances {
            let _ = writeln!(s, "\n[[instance]]");
            let _ = writeln!(s, "name = {}", quote(&i.name));
            let _ = writeln!(s, "fmu = {}", quote(&i.fmu));
            let _ = writeln!(s, "step_s = {}", real(i.step_s));
            for (table, map) in [("parameters", &i.parameters), ("inputs", &i.inputs)] {
                if map.is_empty() {
                    continue;
                }
                let _ = writeln!(s, "[instance.{table}]");
                for (k, v) in map {
                    let _ = writeln!(s, "{} = {}", key(k), value(v));
                }
            }
        }
        for c in &self.connections {
            let _ = writeln!(s, "\n[[connection]]");
            let _ = writeln!(s, "from = {}", quote(&c.from));
            let _ = writeln!(s, "to = {}", quote(&c.to));
        }
        s
    }
}

fn quote(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

fn key(k: &str) -> String {
    if !k.is_empty() && k.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-') {
        k.to_owned()
    } else {
        quote(k)
    }
}

/// A real in TOML: shortest round-trip form, always with a '.' or exponent.
fn real(x: f64) -> String {
    if x.is_nan() {
        "nan".to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".to_owned() } else { "-inf".to_owned() }
    } else {
        format!("{x:?}")
    }
}

fn value(v: &Value) -> String {
    match v {
        Value::Real(x) => real(*x),
        Value::Int(i) => i.to_string(),
        Value::Bool(b) => b.to_string(),
        Value::Str(s) => quote(s),
    }
}
