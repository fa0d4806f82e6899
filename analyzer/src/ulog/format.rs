//! ULog format messages (`F`): the `name:type field;type field;…` text parsed into
//! [`FormatDef`], and a subscribed topic's byte layout ([`Layout`]) resolved from them, with
//! nested types, fixed arrays and `_padding` fields; values read little-endian.
//!
//! Bounds: a layout larger than a ULog message can hold (65,535 bytes) is refused before it
//! is expanded, nesting deeper than [`MAX_NESTING`] is refused (this also stops a format that
//! contains itself), so a flattened layout has at most 65,535 fields.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

/// Deepest nesting of types accepted.
pub const MAX_NESTING: usize = 32;
/// Largest payload of one ULog message, bytes.
pub const MAX_MESSAGE_BYTES: usize = u16::MAX as usize;

/// A primitive ULog type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Prim {
    /// `int8_t`.
    I8,
    /// `uint8_t`.
    U8,
    /// `int16_t`.
    I16,
    /// `uint16_t`.
    U16,
    /// `int32_t`.
    I32,
    /// `uint32_t`.
    U32,
    /// `int64_t`.
    I64,
    /// `uint64_t`.
    U64,
    /// `float` (IEEE 754 binary32).
    F32,
    /// `double`.
    F64,
    /// `bool` (one byte, non-zero = true).
    Bool,
    /// `char` (one byte).
    Char,
}

impl Prim {
    /// The primitive of a ULog type name, `None` for a nested type.
    #[must_use]
    pub fn of(name: &str) -> Option<Self> {
        Some(match name {
            "int8_t" => Self::I8,
            "uint8_t" => Self::U8,
            "int16_t" => Self::I16,
            "uint16_t" => Self::U16,
            "int32_t" => Self::I32,
            "uint32_t" => Self::U32,
            "int64_t" => Self::I64,
            "uint64_t" => Self::U64,
            "float" => Self::F32,
            "double" => Self::F64,
            "bool" => Self::Bool,
            "char" => Self::Char,
            _ => return None,
        })
    }

    /// The ULog type name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::I8 => "int8_t",
            Self::U8 => "uint8_t",
            Self::I16 => "int16_t",
            Self::U16 => "uint16_t",
            Self::I32 => "int32_t",
            Self::U32 => "uint32_t",
            Self::I64 => "int64_t",
            Self::U64 => "uint64_t",
            Self::F32 => "float",
            Self::F64 => "double",
            Self::Bool => "bool",
            Self::Char => "char",
        }
    }

    /// Size, bytes.
    #[must_use]
    pub fn size(self) -> usize {
        match self {
            Self::I8 | Self::U8 | Self::Bool | Self::Char => 1,
            Self::I16 | Self::U16 => 2,
            Self::I32 | Self::U32 | Self::F32 => 4,
            Self::I64 | Self::U64 | Self::F64 => 8,
        }
    }

    /// The value at the start of `b` (which holds at least [`Prim::size`] bytes; else
    /// `Null`) as JSON: integers exact, floats as f64 (non-finite: `null`), bools.
    #[must_use]
    pub fn json(self, b: &[u8]) -> serde_json::Value {
        use serde_json::Value;
        let Some(b) = b.get(..self.size()) else { return Value::Null };
        let mut a = [0u8; 8];
        a[..b.len()].copy_from_slice(b);
        match self {
            Self::I8 => Value::from(i8::from_le_bytes([a[0]])),
            Self::U8 | Self::Char => Value::from(a[0]),
            Self::Bool => Value::Bool(a[0] != 0),
            Self::I16 => Value::from(i16::from_le_bytes([a[0], a[1]])),
            Self::U16 => Value::from(u16::from_le_bytes([a[0], a[1]])),
            Self::I32 => Value::from(i32::from_le_bytes([a[0], a[1], a[2], a[3]])),
            Self::U32 => Value::from(u32::from_le_bytes([a[0], a[1], a[2], a[3]])),
            Self::I64 => Value::from(i64::from_le_bytes(a)),
            Self::U64 => Value::from(u64::from_le_bytes(a)),
            Self::F32 => serde_json::Number::from_f64(f64::from(f32::from_le_bytes([
                a[0], a[1], a[2], a[3],
            ])))
            .map_or(Value::Null, Value::Number),
            Self::F64 => serde_json::Number::from_f64(f64::from_le_bytes(a))
                .map_or(Value::Null, Value::Number),
        }
    }

    /// The value as f64 (integers converted, bools 0/1); `None` when `b` is too short.
    #[must_use]
    pub fn f64(self, b: &[u8]) -> Option<f64> {
        let b = b.get(..self.size())?;
        let mut a = [0u8; 8];
        a[..b.len()].copy_from_slice(b);
        Some(match self {
            Self::F32 => f64::from(f32::from_le_bytes([a[0], a[1], a[2], a[3]])),
            Self::F64 => f64::from_le_bytes(a),
            Self::I8 => f64::from(i8::from_le_bytes([a[0]])),
            Self::U8 | Self::Char | Self::Bool => f64::from(a[0]),
            Self::I16 => f64::from(i16::from_le_bytes([a[0], a[1]])),
            Self::U16 => f64::from(u16::from_le_bytes([a[0], a[1]])),
            Self::I32 => f64::from(i32::from_le_bytes([a[0], a[1], a[2], a[3]])),
            Self::U32 => f64::from(u32::from_le_bytes([a[0], a[1], a[2], a[3]])),
            Self::I64 => i64::from_le_bytes(a) as f64,
            Self::U64 => u64::from_le_bytes(a) as f64,
        })
    }
}

/// One field of a format message, as written: type name, array length, field name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldDef {
    /// Type name (a primitive or another format's name).
    pub type_name: String,
    /// Array length (`None`: a scalar).
    pub array: Option<usize>,
    /// Field name.
    pub name: String,
}

impl FieldDef {
    /// Whether the field is padding (`_padding…`), left out of values and field lists.
    #[must_use]
    pub fn is_padding(&self) -> bool {
        self.name.starts_with("_padding")
    }
}

/// A format message: a type name and its fields.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FormatDef {
    /// Type name.
    pub name: String,
    /// Fields in order.
    pub fields: Vec<FieldDef>,
}

impl FormatDef {
    /// Parses `name:type field;type[n] field;…`.
    ///
    /// # Errors
    /// A missing `:`, an empty name, a field without a name, a bad array length.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (name, rest) =
            text.split_once(':').ok_or_else(|| format!("format `{text}` has no `:`"))?;
        if name.is_empty() {
            return Err("format with an empty type name".into());
        }
        let mut fields = Vec::new();
        for f in rest.split(';').filter(|f| !f.is_empty()) {
            let (ty, fname) = f
                .split_once(' ')
                .ok_or_else(|| format!("format {name}: field `{f}` is not `type name`"))?;
            if fname.is_empty() || ty.is_empty() {
                return Err(format!("format {name}: field `{f}` is not `type name`"));
            }
            let (type_name, array) = match ty.split_once('[') {
                None => (ty.to_string(), None),
                Some((t, n)) => {
                    let n = n
                        .strip_suffix(']')
                        .and_then(|n| n.parse::<usize>().ok())
                        .filter(|n| *n <= MAX_MESSAGE_BYTES)
                        .ok_or_else(|| format!("format {name}: field `{f}`: bad array length"))?;
                    (t.to_string(), Some(n))
                }
            };
            fields.push(FieldDef { type_name, array, name: fname.to_string() });
        }
        Ok(Self { name: name.to_string(), fields })
    }
}

/// What a field holds.
#[derive(Debug, Clone)]
pub enum Kind {
    /// A primitive.
    Prim(Prim),
    /// A nested type (shared: each type is resolved once).
    Nested(Arc<Layout>),
}

/// A field placed in a message.
#[derive(Debug, Clone)]
pub struct Placed {
    /// Field name.
    pub name: String,
    /// Array length (`None`: a scalar).
    pub array: Option<usize>,
    /// Element type.
    pub kind: Kind,
    /// Offset from the start of the enclosing type, bytes.
    pub offset: usize,
    /// Size of one element, bytes.
    pub elem_size: usize,
    /// Padding (`_padding…`).
    pub padding: bool,
}

/// A type's layout: its fields with offsets, and its size.
#[derive(Debug, Clone)]
pub struct Layout {
    /// Type name.
    pub name: String,
    /// Fields in order.
    pub fields: Vec<Placed>,
    /// Size with every field, bytes.
    pub size: usize,
}

/// One primitive of a flattened layout, named as pyulog names it (`q[0]`, `a.b[2].c`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FlatField {
    /// Flattened name.
    pub name: String,
    /// Type.
    pub prim: Prim,
    /// Offset in the message, bytes.
    pub offset: usize,
}

impl Layout {
    /// Resolves type `name` against `formats`.
    ///
    /// # Errors
    /// An unknown type, nesting deeper than [`MAX_NESTING`], a size beyond
    /// [`MAX_MESSAGE_BYTES`].
    pub fn resolve(name: &str, formats: &BTreeMap<String, FormatDef>) -> Result<Self, String> {
        Self::resolve_at(name, formats, 0, &mut HashMap::new())
    }

    fn resolve_at(
        name: &str,
        formats: &BTreeMap<String, FormatDef>,
        depth: usize,
        memo: &mut HashMap<String, Arc<Layout>>,
    ) -> Result<Self, String> {
        if depth > MAX_NESTING {
            return Err(format!("type {name}: nested more than {MAX_NESTING} levels deep"));
        }
        let def =
            formats.get(name).ok_or_else(|| format!("no format message for type `{name}`"))?;
        let mut fields = Vec::with_capacity(def.fields.len());
        let mut offset = 0usize;
        for f in &def.fields {
            let (kind, elem_size) = match Prim::of(&f.type_name) {
                Some(p) => (Kind::Prim(p), p.size()),
                None => {
                    let l = match memo.get(&f.type_name) {
                        Some(l) => Arc::clone(l),
                        None => {
                            let l = Arc::new(
                                Self::resolve_at(&f.type_name, formats, depth + 1, memo)
                                    .map_err(|e| format!("{name}.{}: {e}", f.name))?,
                            );
                            memo.insert(f.type_name.clone(), Arc::clone(&l));
                            l
                        }
                    };
                    if l.size == 0 {
                        return Err(format!(
                            "{name}.{}: nested type `{}` has no bytes",
                            f.name, f.type_name
                        ));
                    }
                    let s = l.size;
                    (Kind::Nested(l), s)
                }
            };
            let total = elem_size
                .checked_mul(f.array.unwrap_or(1))
                .and_then(|s| s.checked_add(offset))
                .filter(|s| *s <= MAX_MESSAGE_BYTES)
                .ok_or_else(|| {
                    format!("type {name} is larger than a ULog message ({MAX_MESSAGE_BYTES} bytes)")
                })?;
            fields.push(Placed {
                name: f.name.clone(),
                array: f.array,
                kind,
                offset,
                elem_size,
                padding: f.is_padding(),
            });
            offset = total;
        }
        Ok(Self { name: name.to_string(), fields, size: offset })
    }

    /// Size without the padding fields at the end (the logger may leave them out).
    #[must_use]
    pub fn size_without_trailing_padding(&self) -> usize {
        self.fields
            .iter()
            .rev()
            .find(|f| !f.padding)
            .map_or(0, |f| f.offset + f.elem_size * f.array.unwrap_or(1))
    }

    /// Every primitive, flattened (padding left out).
    #[must_use]
    pub fn flat(&self) -> Vec<FlatField> {
        let mut out = Vec::new();
        self.flatten("", 0, &mut out);
        out
    }

    fn flatten(&self, prefix: &str, base: usize, out: &mut Vec<FlatField>) {
        for f in self.fields.iter().filter(|f| !f.padding) {
            let n = f.array.unwrap_or(1);
            for i in 0..n {
                let name = match f.array {
                    Some(_) => format!("{prefix}{}[{i}]", f.name),
                    None => format!("{prefix}{}", f.name),
                };
                let at = base + f.offset + i * f.elem_size;
                match &f.kind {
                    Kind::Prim(p) => out.push(FlatField { name, prim: *p, offset: at }),
                    Kind::Nested(l) => l.flatten(&format!("{name}."), at, out),
                }
            }
        }
    }

    /// The message `b` as a JSON object: arrays as arrays, `char[n]` as a string (up to the
    /// first NUL), nested types as objects; padding left out. Bytes missing at the end (left
    /// out trailing padding) read as `null`.
    #[must_use]
    pub fn json(&self, b: &[u8]) -> serde_json::Value {
        let mut m = serde_json::Map::new();
        for f in self.fields.iter().filter(|f| !f.padding) {
            let elem = |i: usize| -> serde_json::Value {
                let at = f.offset + i * f.elem_size;
                let s = b.get(at..).unwrap_or(&[]);
                match &f.kind {
                    Kind::Prim(p) => p.json(s),
                    Kind::Nested(l) => l.json(s.get(..l.size).unwrap_or(s)),
                }
            };
            let v = match (f.array, &f.kind) {
                (Some(n), Kind::Prim(Prim::Char)) => {
                    let s = b.get(f.offset..(f.offset + n).min(b.len())).unwrap_or(&[]);
                    let s = s.split(|c| *c == 0).next().unwrap_or(&[]);
                    serde_json::Value::String(String::from_utf8_lossy(s).into_owned())
                }
                (Some(n), _) => serde_json::Value::Array((0..n).map(elem).collect()),
                (None, _) => elem(0),
            };
            m.insert(f.name.clone(), v);
        }
        serde_json::Value::Object(m)
    }

    /// A JSON schema (draft 2020-12) of [`Layout::json`].
    #[must_use]
    pub fn json_schema(&self) -> serde_json::Value {
        let mut props = serde_json::Map::new();
        for f in self.fields.iter().filter(|f| !f.padding) {
            let elem = match &f.kind {
                Kind::Prim(p) => prim_schema(*p),
                Kind::Nested(l) => l.json_schema(),
            };
            let v = match (f.array, &f.kind) {
                (Some(_), Kind::Prim(Prim::Char)) => serde_json::json!({"type": "string"}),
                (Some(n), _) => serde_json::json!({
                    "type": "array", "items": elem, "minItems": n, "maxItems": n
                }),
                (None, _) => elem,
            };
            props.insert(f.name.clone(), v);
        }
        serde_json::json!({"title": self.name, "type": "object", "properties": props})
    }
}

fn prim_schema(p: Prim) -> serde_json::Value {
    match p {
        Prim::F32 | Prim::F64 => serde_json::json!({"type": ["number", "null"]}),
        Prim::Bool => serde_json::json!({"type": "boolean"}),
        _ => serde_json::json!({"type": "integer"}),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn formats(texts: &[&str]) -> BTreeMap<String, FormatDef> {
        texts
            .iter()
            .map(|t| {
                let f = FormatDef::parse(t).unwrap();
                (f.name.clone(), f)
            })
            .collect()
    }

    #[test]
    fn nested_arrays_and_padding_flatten_like_pyulog() {
        let f = formats(&[
            "inner:float a;uint8_t[2] b;",
            "outer:uint64_t timestamp;inner[2] x;char[4] s;uint8_t[3] _padding0;",
        ]);
        let l = Layout::resolve("outer", &f).unwrap();
        assert_eq!(l.size, 8 + 2 * 6 + 4 + 3);
        assert_eq!(l.size_without_trailing_padding(), 8 + 12 + 4);
        let names: Vec<_> = l.flat().into_iter().map(|f| (f.name, f.offset)).collect();
        assert_eq!(names[0], ("timestamp".to_string(), 0));
        assert_eq!(names[1], ("x[0].a".to_string(), 8));
        assert_eq!(names[4], ("x[1].a".to_string(), 14));
        assert_eq!(names.last().unwrap(), &("s[3]".to_string(), 23));
        let mut b = vec![0u8; 24];
        b[20..23].copy_from_slice(b"abc");
        let j = l.json(&b);
        assert_eq!(j["s"], "abc");
        assert_eq!(j["x"][1]["b"][1], 0);
    }

    #[test]
    fn self_nesting_and_huge_types_are_refused() {
        let f = formats(&["a:a x;"]);
        assert!(Layout::resolve("a", &f).unwrap_err().contains("nested"));
        let f = formats(&["b:uint8_t[60000] x;", "c:b[60000] y;"]);
        assert!(Layout::resolve("c", &f).unwrap_err().contains("larger"));
        assert!(FormatDef::parse("x:uint8_t[99999999999999999999] y;").is_err());
        assert!(FormatDef::parse("nocolon").is_err());
    }
}
