//! Field-bound variables: each entry of a model's table names a variable, gives its
//! explicit value reference and metadata ([`Variable`]) and binds it to the model
//! field it reads and writes (plain `fn` pointers, no capture, so the table is a
//! `const`). Get, set, start values, parameter serialization and the modelDescription
//! are all derived from the one table ([`FmuModel::FIELDS`]).
//!
//! ```ignore
//! const FIELDS: &[Field<Lag>] = &[
//!     Field::time(0),
//!     field!(f64, Variable::float64(1, "k").parameter().unit("1/s"), |m, _| m.settings.k),
//!     field!(ro f64, Variable::float64(2, "y").output(), |m, _| m.y),
//!     // 16 slots, value references 300, 305, …, 375 (stride 5), named target[i].id
//!     field!(i32, Variable::int32(300, "id").input(), |m, i| m.slot_id[i], array("target", 16, 5)),
//! ];
//! ```
//!
//! Rules:
//! - Value references are literals in the table and never derived from the position
//!   of an entry: inserting an entry changes no other value reference. The committed
//!   `modelDescription/*.xml` are the golden list (the drift test of each FMU crate
//!   fails when a name, value reference, causality or type changes, and names the
//!   variable whose value reference changed).
//! - An array entry (`field!(…, array(name, len, stride))`, or [`Field::array`]) stands
//!   for `len` variables `name[i].<var name>` with value references `vr + i * stride`;
//!   its accessors get the element index `i` (0 for a scalar entry). The variables are
//!   listed in entry order, a run of consecutive array entries of one length element by
//!   element (see [`expand`]).
//! - Start values: an explicit `start_*` on the [`Variable`] wins; otherwise every
//!   entry that needs one (parameters, inputs, explicit `initial` exact/approx) takes
//!   the value its getter reads from [`FmuModel::start_values`] — normally the model
//!   built from its settings' `Default`, so the defaults live in one place. String
//!   entries need an explicit start.
//! - An entry without a setter is read-only for the master (outputs, locals,
//!   calculated parameters); the layer checks causality, range and finiteness before
//!   a setter runs, so a setter only stores (a String setter may refuse a value).

use crate::bytes::ByteReader;
use crate::model::{Causality, FmuModel, Initial, ModelError, Start, ValueRef, VarType, Variable};

/// The setter of a String entry: stores element `i`, or refuses the value with a message.
pub type StrSetter<M> = fn(&mut M, usize, &str) -> Result<(), String>;

/// How the element `i` of an entry is read and written.
pub enum Access<M> {
    /// The independent variable (time): kept by the layer, not by the model.
    Time,
    /// Float64.
    F64 {
        /// Reads element `i`.
        get: fn(&M, usize) -> f64,
        /// Writes element `i` (`None`: read-only).
        set: Option<fn(&mut M, usize, f64)>,
    },
    /// Int32.
    I32 {
        /// Reads element `i`.
        get: fn(&M, usize) -> i32,
        /// Writes element `i` (`None`: read-only).
        set: Option<fn(&mut M, usize, i32)>,
    },
    /// Boolean.
    Bool {
        /// Reads element `i`.
        get: fn(&M, usize) -> bool,
        /// Writes element `i` (`None`: read-only).
        set: Option<fn(&mut M, usize, bool)>,
    },
    /// String.
    Str {
        /// Reads element `i`.
        get: fn(&M, usize) -> &str,
        /// Writes element `i`, or refuses the value with a message (`None`: read-only).
        set: Option<StrSetter<M>>,
    },
}

impl<M> Access<M> {
    const fn ty(&self) -> VarType {
        match self {
            Self::Time | Self::F64 { .. } => VarType::Float64,
            Self::I32 { .. } => VarType::Int32,
            Self::Bool { .. } => VarType::Boolean,
            Self::Str { .. } => VarType::String,
        }
    }
}

/// An array entry: `len` elements named `name[i].<variable name>` at value
/// references `vr + i * stride`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Array {
    /// The structured name's array part, e.g. `target`.
    pub name: &'static str,
    /// Number of elements.
    pub len: u32,
    /// Value-reference distance between consecutive elements.
    pub stride: u32,
}

/// One entry of a field-bound table: the variable (its value reference is that of
/// element 0), an optional array shape and the accessors.
pub struct Field<M> {
    /// Name, value reference, causality, variability, type, unit, bounds, description.
    pub var: Variable,
    /// `Some` for an array of `len` variables.
    pub array: Option<Array>,
    /// The accessors.
    pub access: Access<M>,
}

impl<M> Field<M> {
    /// The independent variable `time` (seconds) at value reference `vr`.
    #[must_use]
    pub const fn time(vr: ValueRef) -> Self {
        Self { var: Variable::time(vr), array: None, access: Access::Time }
    }

    /// A Float64 entry (`var` must be a Float64 variable).
    #[must_use]
    pub const fn f64(
        var: Variable,
        get: fn(&M, usize) -> f64,
        set: Option<fn(&mut M, usize, f64)>,
    ) -> Self {
        Self { var, array: None, access: Access::F64 { get, set } }
    }

    /// An Int32 entry.
    #[must_use]
    pub const fn i32(
        var: Variable,
        get: fn(&M, usize) -> i32,
        set: Option<fn(&mut M, usize, i32)>,
    ) -> Self {
        Self { var, array: None, access: Access::I32 { get, set } }
    }

    /// A Boolean entry.
    #[must_use]
    pub const fn bool(
        var: Variable,
        get: fn(&M, usize) -> bool,
        set: Option<fn(&mut M, usize, bool)>,
    ) -> Self {
        Self { var, array: None, access: Access::Bool { get, set } }
    }

    /// A String entry.
    #[must_use]
    pub const fn str(var: Variable, get: fn(&M, usize) -> &str, set: Option<StrSetter<M>>) -> Self {
        Self { var, array: None, access: Access::Str { get, set } }
    }

    /// Makes this entry an array of `len` elements `name[i].<var name>`, value
    /// references `vr + i * stride`.
    #[must_use]
    pub const fn array(mut self, name: &'static str, len: u32, stride: u32) -> Self {
        self.array = Some(Array { name, len, stride });
        self
    }

    fn len(&self) -> u32 {
        self.array.map_or(1, |a| a.len)
    }

    /// The value reference of element `i`.
    fn vr_of(&self, i: u32) -> ValueRef {
        self.var.vr + self.array.map_or(0, |a| i * a.stride)
    }

    /// The element index of `vr` in this entry.
    fn index_of(&self, vr: ValueRef) -> Option<usize> {
        let d = vr.checked_sub(self.var.vr)?;
        match self.array {
            None => (d == 0).then_some(0),
            Some(a) => {
                let s = a.stride.max(1);
                (d % s == 0 && d / s < a.len).then_some((d / s) as usize)
            }
        }
    }
}

/// Builds a [`Field`] whose getter and setter share one place expression:
/// `field!(f64, var, |m, _| m.settings.k)` reads `m.settings.k` and writes it;
/// `field!(ro f64, var, |m, i| m.out[i])` only reads (types: `f64`, `i32`, `bool`);
/// `field!(str, var, |m, _| m.p.name)` binds a `String` field (read as `&str`, written
/// by copying the new text in; a setter that checks the text is a `Field::str`).
/// The second closure parameter is the element index of an array entry, declared by a
/// trailing `array(name, len, stride)` (see [`Field::array`]).
#[macro_export]
macro_rules! field {
    (str, $var:expr, |$m:ident, $i:pat_param| $e:expr $(,)?) => {
        $crate::Field::str(
            $var,
            |$m, $i| &$e,
            Some(|$m, $i, value| {
                value.clone_into(&mut $e);
                Ok(())
            }),
        )
    };
    (ro $ty:ident, $var:expr, |$m:ident, $i:pat_param| $e:expr $(,)?) => {
        $crate::Field::$ty($var, |$m, $i| $e, None)
    };
    (ro $ty:ident, $var:expr, |$m:ident, $i:pat_param| $e:expr, array($n:expr, $len:expr, $stride:expr) $(,)?) => {
        $crate::Field::array($crate::Field::$ty($var, |$m, $i| $e, None), $n, $len, $stride)
    };
    ($ty:ident, $var:expr, |$m:ident, $i:pat_param| $e:expr $(,)?) => {
        $crate::Field::$ty($var, |$m, $i| $e, Some(|$m, $i, value| $e = value))
    };
    ($ty:ident, $var:expr, |$m:ident, $i:pat_param| $e:expr, array($n:expr, $len:expr, $stride:expr) $(,)?) => {
        $crate::Field::array(
            $crate::Field::$ty($var, |$m, $i| $e, Some(|$m, $i, value| $e = value)),
            $n,
            $len,
            $stride,
        )
    };
}

/// Whether the variable needs a start value in the modelDescription.
fn needs_start(v: &Variable) -> bool {
    matches!(v.effective_initial(), Some(Initial::Exact | Initial::Approx))
        || v.causality == Causality::Input
}

/// The variables of `fields`, arrays expanded, start values read from `start`
/// (see the module documentation). Order: the entries' order, except that a run of
/// consecutive array entries of the same length is listed element by element (all
/// of element 0, then all of element 1, …: `target[0].id`, `target[0].x`,
/// `target[1].id`, …), as a structured array of records reads.
#[must_use]
pub fn expand<M>(fields: &[Field<M>], start: Option<&M>) -> Vec<Variable> {
    let mut out = Vec::with_capacity(fields.iter().map(|f| f.len() as usize).sum());
    let mut j = 0;
    while j < fields.len() {
        let Some(a) = fields[j].array else {
            out.push(element(&fields[j], 0, start));
            j += 1;
            continue;
        };
        let run =
            fields[j..].iter().take_while(|f| f.array.is_some_and(|b| b.len == a.len)).count();
        for i in 0..a.len {
            for f in &fields[j..j + run] {
                out.push(element(f, i, start));
            }
        }
        j += run;
    }
    out
}

/// The variable of element `i` of `f`.
fn element<M>(f: &Field<M>, i: u32, start: Option<&M>) -> Variable {
    let mut v = f.var.clone();
    v.vr = f.vr_of(i);
    if let Some(a) = f.array {
        v = v.in_array(a.name, i as usize);
    }
    if v.start.is_none() && needs_start(&v) {
        if let Some(m) = start {
            let k = i as usize;
            v.start = match &f.access {
                Access::F64 { get, .. } => Some(Start::Float64(get(m, k))),
                Access::I32 { get, .. } => Some(Start::Int32(get(m, k))),
                Access::Bool { get, .. } => Some(Start::Boolean(get(m, k))),
                Access::Time | Access::Str { .. } => None,
            };
        }
    }
    v
}

/// Checks that each entry's accessor type matches its variable's type.
///
/// # Errors
/// The first mismatch, naming the variable.
pub fn check_fields<M>(fields: &[Field<M>]) -> Result<(), String> {
    for f in fields {
        if f.access.ty() != f.var.ty {
            return Err(format!(
                "\"{}\": accessor type does not match variable type {}",
                f.var.name,
                f.var.ty.fmi3_name()
            ));
        }
        if f.array.is_some_and(|a| a.stride == 0 && a.len > 1) {
            return Err(format!("\"{}\": array with stride 0", f.var.name));
        }
    }
    Ok(())
}

/// The entry holding `vr` and the element index.
#[must_use]
pub fn find<M>(fields: &[Field<M>], vr: ValueRef) -> Option<(&Field<M>, usize)> {
    fields.iter().find_map(|f| f.index_of(vr).map(|i| (f, i)))
}

/// Where `vr` is bound: (index of its entry in `fields`, element index). The instance
/// computes this once per variable at instantiation and then reads and writes through
/// [`get_f64_at`] and its siblings, without searching the table at every call.
#[must_use]
pub fn position<M>(fields: &[Field<M>], vr: ValueRef) -> Option<(usize, usize)> {
    fields.iter().enumerate().find_map(|(k, f)| f.index_of(vr).map(|i| (k, i)))
}

/// Reads element `i` of entry `k` as Float64 (`None`: not a Float64 entry).
#[must_use]
pub fn get_f64_at<M>(fields: &[Field<M>], k: usize, m: &M, i: usize) -> Option<f64> {
    match &fields.get(k)?.access {
        Access::F64 { get, .. } => Some(get(m, i)),
        _ => None,
    }
}

/// Reads element `i` of entry `k` as Int32 (`None`: not an Int32 entry).
#[must_use]
pub fn get_i32_at<M>(fields: &[Field<M>], k: usize, m: &M, i: usize) -> Option<i32> {
    match &fields.get(k)?.access {
        Access::I32 { get, .. } => Some(get(m, i)),
        _ => None,
    }
}

/// Reads element `i` of entry `k` as Boolean (`None`: not a Boolean entry).
#[must_use]
pub fn get_bool_at<M>(fields: &[Field<M>], k: usize, m: &M, i: usize) -> Option<bool> {
    match &fields.get(k)?.access {
        Access::Bool { get, .. } => Some(get(m, i)),
        _ => None,
    }
}

/// Writes element `i` of entry `k` (value reference `vr`, for the message) as Float64.
///
/// # Errors
/// The entry is not a settable Float64 one.
pub fn set_f64_at<M>(
    fields: &[Field<M>],
    k: usize,
    m: &mut M,
    i: usize,
    vr: ValueRef,
    v: f64,
) -> Result<(), ModelError> {
    match fields.get(k).map(|f| &f.access) {
        Some(Access::F64 { set: Some(set), .. }) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Float64", vr).into()),
    }
}

/// Writes element `i` of entry `k` as Int32 (see [`set_f64_at`]).
///
/// # Errors
/// The entry is not a settable Int32 one.
pub fn set_i32_at<M>(
    fields: &[Field<M>],
    k: usize,
    m: &mut M,
    i: usize,
    vr: ValueRef,
    v: i32,
) -> Result<(), ModelError> {
    match fields.get(k).map(|f| &f.access) {
        Some(Access::I32 { set: Some(set), .. }) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Int32", vr).into()),
    }
}

/// Writes element `i` of entry `k` as Boolean (see [`set_f64_at`]).
///
/// # Errors
/// The entry is not a settable Boolean one.
pub fn set_bool_at<M>(
    fields: &[Field<M>],
    k: usize,
    m: &mut M,
    i: usize,
    vr: ValueRef,
    v: bool,
) -> Result<(), ModelError> {
    match fields.get(k).map(|f| &f.access) {
        Some(Access::Bool { set: Some(set), .. }) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Boolean", vr).into()),
    }
}

fn no_setter(ty: &str, vr: ValueRef) -> String {
    format!("no settable {ty} variable with value reference {vr}")
}

/// Reads a Float64 variable.
#[must_use]
pub fn get_f64<M>(fields: &[Field<M>], m: &M, vr: ValueRef) -> Option<f64> {
    match find(fields, vr)? {
        (Field { access: Access::F64 { get, .. }, .. }, i) => Some(get(m, i)),
        _ => None,
    }
}

/// Writes a Float64 variable.
///
/// # Errors
/// No settable Float64 variable has this value reference.
pub fn set_f64<M>(fields: &[Field<M>], m: &mut M, vr: ValueRef, v: f64) -> Result<(), ModelError> {
    match find(fields, vr) {
        Some((Field { access: Access::F64 { set: Some(set), .. }, .. }, i)) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Float64", vr).into()),
    }
}

/// Reads an Int32 variable.
#[must_use]
pub fn get_i32<M>(fields: &[Field<M>], m: &M, vr: ValueRef) -> Option<i32> {
    match find(fields, vr)? {
        (Field { access: Access::I32 { get, .. }, .. }, i) => Some(get(m, i)),
        _ => None,
    }
}

/// Writes an Int32 variable.
///
/// # Errors
/// No settable Int32 variable has this value reference.
pub fn set_i32<M>(fields: &[Field<M>], m: &mut M, vr: ValueRef, v: i32) -> Result<(), ModelError> {
    match find(fields, vr) {
        Some((Field { access: Access::I32 { set: Some(set), .. }, .. }, i)) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Int32", vr).into()),
    }
}

/// Reads a Boolean variable.
#[must_use]
pub fn get_bool<M>(fields: &[Field<M>], m: &M, vr: ValueRef) -> Option<bool> {
    match find(fields, vr)? {
        (Field { access: Access::Bool { get, .. }, .. }, i) => Some(get(m, i)),
        _ => None,
    }
}

/// Writes a Boolean variable.
///
/// # Errors
/// No settable Boolean variable has this value reference.
pub fn set_bool<M>(
    fields: &[Field<M>],
    m: &mut M,
    vr: ValueRef,
    v: bool,
) -> Result<(), ModelError> {
    match find(fields, vr) {
        Some((Field { access: Access::Bool { set: Some(set), .. }, .. }, i)) => {
            set(m, i, v);
            Ok(())
        }
        _ => Err(no_setter("Boolean", vr).into()),
    }
}

/// Reads a String variable.
#[must_use]
pub fn get_str<'m, M>(fields: &[Field<M>], m: &'m M, vr: ValueRef) -> Option<&'m str> {
    match find(fields, vr)? {
        (Field { access: Access::Str { get, .. }, .. }, i) => Some(get(m, i)),
        _ => None,
    }
}

/// Writes a String variable.
///
/// # Errors
/// No settable String variable has this value reference, or the model refuses the value.
pub fn set_str<M>(fields: &[Field<M>], m: &mut M, vr: ValueRef, v: &str) -> Result<(), ModelError> {
    match find(fields, vr) {
        Some((Field { access: Access::Str { set: Some(set), .. }, .. }, i)) => Ok(set(m, i, v)?),
        _ => Err(no_setter("String", vr).into()),
    }
}

fn parameters<M>(fields: &[Field<M>]) -> impl Iterator<Item = (&Field<M>, usize)> {
    fields
        .iter()
        .filter(|f| f.var.causality == Causality::Parameter)
        .flat_map(|f| (0..f.len() as usize).map(move |i| (f, i)))
}

/// Appends every parameter (causality `parameter`, in table order, arrays element by
/// element) to `b`: a `u32` count, then each value (Float64 and Int32 little endian,
/// Boolean one byte, String a `u32` length and UTF-8 bytes).
pub fn write_parameters<M>(fields: &[Field<M>], m: &M, b: &mut Vec<u8>) {
    let n = parameters(fields).count() as u32;
    b.extend(n.to_le_bytes());
    for (f, i) in parameters(fields) {
        match &f.access {
            Access::Time => {}
            Access::F64 { get, .. } => b.extend(get(m, i).to_le_bytes()),
            Access::I32 { get, .. } => b.extend(get(m, i).to_le_bytes()),
            Access::Bool { get, .. } => b.push(u8::from(get(m, i))),
            Access::Str { get, .. } => {
                let s = get(m, i);
                b.extend((s.len() as u32).to_le_bytes());
                b.extend(s.as_bytes());
            }
        }
    }
}

/// Reads the parameters written by [`write_parameters`] into `m` through the setters;
/// NaN and numbers outside the variable's `[min, max]` are refused.
///
/// # Errors
/// Truncated or malformed bytes, a wrong parameter count, a refused value.
pub fn read_parameters<M>(
    fields: &[Field<M>],
    m: &mut M,
    r: &mut ByteReader<'_>,
) -> Result<(), ModelError> {
    let n = r.u32()? as usize;
    let expected = parameters(fields).count();
    if n != expected {
        return Err(format!("{n} parameters in the state, expected {expected}").into());
    }
    let check = |f: &Field<M>, x: f64| {
        let v = &f.var;
        if x.is_nan() || v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
            Err(format!("parameter \"{}\": value {x} out of range", v.name))
        } else {
            Ok(())
        }
    };
    for (f, i) in parameters(fields) {
        match &f.access {
            Access::Time => {}
            Access::F64 { set, .. } => {
                let x = r.f64()?;
                check(f, x)?;
                if let Some(set) = set {
                    set(m, i, x);
                }
            }
            Access::I32 { set, .. } => {
                let x = r.i32()?;
                check(f, f64::from(x))?;
                if let Some(set) = set {
                    set(m, i, x);
                }
            }
            Access::Bool { set, .. } => {
                let x = r.u8()? != 0;
                if let Some(set) = set {
                    set(m, i, x);
                }
            }
            Access::Str { set, .. } => {
                let len = r.u32()? as usize;
                let s = std::str::from_utf8(r.take(len)?)
                    .map_err(|_| format!("parameter \"{}\" is not UTF-8", f.var.name))?;
                if let Some(set) = set {
                    set(m, i, s)?;
                }
            }
        }
    }
    Ok(())
}

/// Validation helper of the trait's default table: the expanded variables of `M`.
pub(crate) fn default_variables<M: FmuModel>() -> Vec<Variable> {
    expand(M::FIELDS, M::start_values().as_ref())
}
