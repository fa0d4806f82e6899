//! Checks of a variable table and the unit table used by the modelDescription.

use crate::model::{Causality, FmuModel, Initial, Start, VarType, Variability, Variable};

/// A unit as SI base-unit exponents (FMI `BaseUnit`), with a factor to SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    /// Unit name as used in the `unit` attribute.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of A.
    pub a: i32,
    /// Exponent of K.
    pub k: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Factor to SI (value_SI = factor * value).
    pub factor: f64,
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> UnitDef {
    UnitDef { name, kg, m, s, a: 0, k: 0, rad, factor: 1.0 }
}

/// Every unit a variable may use. Add here when a model needs a new one.
pub const KNOWN_UNITS: &[UnitDef] = &[
    unit("1", 0, 0, 0, 0),
    unit("m", 0, 1, 0, 0),
    unit("s", 0, 0, 1, 0),
    unit("kg", 1, 0, 0, 0),
    unit("rad", 0, 0, 0, 1),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
    unit("1/s", 0, 0, -1, 0),
    unit("N", 1, 1, -2, 0),
    unit("m2", 0, 2, 0, 0),
    unit("s/m", 0, -1, 1, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("N.m/s", 1, 2, -3, 0),
    unit("px", 0, 0, 0, 0),
    unit("px/s", 0, 0, -1, 0),
    unit("1/m2", 0, -2, 0, 0),
    unit("m2/s5", 0, 2, -5, 0),
    unit("1/rad2", 0, 0, 0, -2),
    unit("s2/rad2", 0, 0, 2, -2),
];

/// The definition of `name`, if known.
#[must_use]
pub fn find_unit(name: &str) -> Option<&'static UnitDef> {
    KNOWN_UNITS.iter().find(|u| u.name == name)
}

fn is_c_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch == '_' || ch.is_ascii_alphabetic())
        && c.all(|ch| ch == '_' || ch.is_ascii_alphanumeric())
}

fn legal(c: Causality, v: Variability, i: Option<Initial>) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    matches!(
        (c, v, i),
        (C::Parameter, V::Fixed | V::Tunable, Some(I::Exact))
            | (C::CalculatedParameter, V::Fixed | V::Tunable, Some(I::Calculated | I::Approx))
            | (C::Input, V::Discrete | V::Continuous, Some(I::Exact))
            | (C::Output, V::Constant, Some(I::Exact))
            | (C::Output, V::Discrete | V::Continuous, Some(_))
            | (C::Local, V::Constant, Some(I::Exact))
            | (C::Local, V::Fixed | V::Tunable, Some(I::Calculated | I::Approx))
            | (C::Local, V::Discrete | V::Continuous, Some(_))
            | (C::Independent, V::Continuous, None)
    )
}

/// Checks the table and the model information of `M`: unique names and value
/// references, one independent Float64 variable, start values of the right type
/// where required and absent where forbidden, legal causality / variability /
/// initial combinations, bounds consistent with the start, known units, state
/// derivatives that point at continuous Float64 states.
///
/// # Errors
/// The first problem found, naming the variable.
pub fn validate_table<M: FmuModel>() -> Result<(), String> {
    validate_variables::<M>(&M::variables())
}

/// [`validate_table`] of an already built table of `M`.
pub(crate) fn validate_variables<M: FmuModel>(vars: &[Variable]) -> Result<(), String> {
    let info = M::INFO;
    crate::fields::check_fields(M::FIELDS)?;
    if !is_c_identifier(info.model_identifier) {
        return Err(format!(
            "model identifier \"{}\" is not a C identifier",
            info.model_identifier
        ));
    }
    let mut names: Vec<&str> = vars.iter().map(|v| &*v.name).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("variable name \"{}\" is not unique", w[0]));
    }
    let mut vrs: Vec<u32> = vars.iter().map(|v| v.vr).collect();
    vrs.sort_unstable();
    if let Some(w) = vrs.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("value reference {} is not unique", w[0]));
    }
    let independents: Vec<_> =
        vars.iter().filter(|v| v.causality == Causality::Independent).collect();
    if independents.len() != 1 || independents[0].ty != VarType::Float64 {
        return Err("exactly one independent Float64 variable (time) is required".to_owned());
    }
    for v in vars {
        let n = &v.name;
        if n.is_empty() {
            return Err(format!("variable with value reference {} has an empty name", v.vr));
        }
        let init = v.effective_initial();
        if !legal(v.causality, v.variability, init) {
            return Err(format!(
                "\"{n}\": causality {} with variability {} and initial {:?} is not allowed",
                v.causality.as_str(),
                v.variability.as_str(),
                init.map(Initial::as_str)
            ));
        }
        if v.ty != VarType::Float64 && v.variability == Variability::Continuous {
            return Err(format!("\"{n}\": only Float64 variables can be continuous"));
        }
        let needs_start = matches!(init, Some(Initial::Exact | Initial::Approx))
            || v.causality == Causality::Input;
        let forbids_start = init == Some(Initial::Calculated) || init.is_none();
        match (v.start, needs_start, forbids_start) {
            (None, true, _) => return Err(format!("\"{n}\" needs a start value")),
            (Some(_), _, true) => return Err(format!("\"{n}\" must not have a start value")),
            _ => {}
        }
        let start_num = match (v.ty, v.start) {
            (_, None) => None,
            (VarType::Float64, Some(Start::Float64(x))) => Some(x),
            (VarType::Int32, Some(Start::Int32(x))) => Some(f64::from(x)),
            (VarType::Boolean, Some(Start::Boolean(_)))
            | (VarType::String, Some(Start::String(_))) => None,
            _ => {
                return Err(format!(
                    "\"{n}\": start value type does not match {}",
                    v.ty.fmi3_name()
                ));
            }
        };
        if matches!(v.ty, VarType::Boolean | VarType::String)
            && (v.min.is_some() || v.max.is_some())
        {
            return Err(format!("\"{n}\": min/max only for Float64 and Int32"));
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo.partial_cmp(&hi).is_none_or(|o| o.is_gt()) {
                return Err(format!("\"{n}\": min {lo} > max {hi}"));
            }
        }
        if let Some(x) = start_num {
            if !x.is_finite() {
                return Err(format!("\"{n}\": start value is not finite"));
            }
            if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                return Err(format!("\"{n}\": start value {x} outside [min, max]"));
            }
        }
        if let Some(u) = v.unit {
            if v.ty != VarType::Float64 {
                return Err(format!("\"{n}\": only Float64 variables have units"));
            }
            if find_unit(u).is_none() {
                return Err(format!("\"{n}\": unit \"{u}\" is not in KNOWN_UNITS"));
            }
        }
        if let Some(s) = v.derivative_of {
            let Some(state) = vars.iter().find(|w| w.vr == s) else {
                return Err(format!("\"{n}\": derivative of unknown value reference {s}"));
            };
            if v.ty != VarType::Float64
                || state.ty != VarType::Float64
                || state.variability != Variability::Continuous
                || v.variability != Variability::Continuous
                || s == v.vr
                || state.causality == Causality::Independent
            {
                return Err(format!(
                    "\"{n}\": a derivative and its state \"{}\" must be distinct continuous Float64 variables",
                    state.name
                ));
            }
        }
    }
    if !info.supports_model_exchange && vars.iter().any(|v| v.derivative_of.is_some()) {
        // Harmless, but almost certainly a forgotten flag.
        return Err("state derivatives declared but supports_model_exchange is false".to_owned());
    }
    Ok(())
}
