//! The `ros2msg` schema text of a rosbag2 MCAP channel, parsed into message types.
//!
//! The text is the channel's message definition, then each type it uses, separated by lines
//! of `=` (three or more) and each headed by `MSG: pkg/Type`. A field line is
//! `TYPE NAME [DEFAULT]`, a constant line `TYPE NAME=VALUE` (kept out of the layout: a
//! constant is not serialized); `#` starts a comment outside quoted strings. Types:
//!
//! - the primitives `bool byte char int8 … uint64 float32 float64 string wstring`, strings
//!   optionally bounded (`string<=22`);
//! - other messages as `Type` (same package as the section), `pkg/Type` or `pkg/msg/Type`;
//!   `builtin_interfaces/Time` and `Duration` are known without a definition;
//! - each of them as a fixed array `T[3]`, an unbounded sequence `T[]` or a bounded one
//!   `T[<=5]`.
//!
//! Default values are parsed (kept as text, checked for a closing quote) and do not change
//! decoding. Errors name the line of the schema text (1-based).

use std::collections::HashMap;

/// Deepest nesting of message types accepted (bounds the decoder's recursion).
pub const MAX_NESTING: usize = 64;

/// A schema that cannot be used, with the line (1-based; 0: the schema as a whole).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("ros2msg schema `{schema}`, line {line}: {what}")]
pub struct SchemaError {
    /// The schema name.
    pub schema: String,
    /// Line of the schema text (1-based; 0 for the whole schema).
    pub line: usize,
    /// What is wrong.
    pub what: String,
}

/// A primitive type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Primitive {
    /// `bool` (one byte, 0 or not).
    Bool,
    /// `byte` (one unsigned byte).
    Byte,
    /// `char` (one unsigned byte in ROS 2).
    Char,
    /// `int8`.
    I8,
    /// `uint8`.
    U8,
    /// `int16`.
    I16,
    /// `uint16`.
    U16,
    /// `int32`.
    I32,
    /// `uint32`.
    U32,
    /// `int64`.
    I64,
    /// `uint64`.
    U64,
    /// `float32`.
    F32,
    /// `float64`.
    F64,
    /// `string`, with its bound (characters) if any.
    String(Option<u32>),
    /// `wstring`, with its bound if any.
    WString(Option<u32>),
}

impl Primitive {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "bool" => Self::Bool,
            "byte" => Self::Byte,
            "char" => Self::Char,
            "int8" => Self::I8,
            "uint8" => Self::U8,
            "int16" => Self::I16,
            "uint16" => Self::U16,
            "int32" => Self::I32,
            "uint32" => Self::U32,
            "int64" => Self::I64,
            "uint64" => Self::U64,
            "float32" => Self::F32,
            "float64" => Self::F64,
            "string" => Self::String(None),
            "wstring" => Self::WString(None),
            _ => return None,
        })
    }

    /// Size and alignment in CDR, bytes (strings: their 4-byte length).
    #[must_use]
    pub fn size(self) -> usize {
        match self {
            Self::Bool | Self::Byte | Self::Char | Self::I8 | Self::U8 => 1,
            Self::I16 | Self::U16 => 2,
            Self::I32 | Self::U32 | Self::F32 | Self::String(_) | Self::WString(_) => 4,
            Self::I64 | Self::U64 | Self::F64 => 8,
        }
    }

    /// The name as written in a definition (`string<=5` for a bounded string).
    #[must_use]
    pub fn name(self) -> String {
        match self {
            Self::Bool => "bool".into(),
            Self::Byte => "byte".into(),
            Self::Char => "char".into(),
            Self::I8 => "int8".into(),
            Self::U8 => "uint8".into(),
            Self::I16 => "int16".into(),
            Self::U16 => "uint16".into(),
            Self::I32 => "int32".into(),
            Self::U32 => "uint32".into(),
            Self::I64 => "int64".into(),
            Self::U64 => "uint64".into(),
            Self::F32 => "float32".into(),
            Self::F64 => "float64".into(),
            Self::String(None) => "string".into(),
            Self::String(Some(n)) => format!("string<={n}"),
            Self::WString(None) => "wstring".into(),
            Self::WString(Some(n)) => format!("wstring<={n}"),
        }
    }
}

/// What one element of a field is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Base {
    /// A primitive.
    Primitive(Primitive),
    /// A message: index into [`Schema::types`].
    Message(usize),
}

/// How many elements a field has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arity {
    /// One.
    Single,
    /// A fixed array of this length (no length on the wire).
    Fixed(u32),
    /// A sequence (a 4-byte count on the wire), bounded when `Some`.
    Sequence(Option<u32>),
}

/// One field of a message type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    /// Name.
    pub name: String,
    /// Element type.
    pub base: Base,
    /// Element count.
    pub arity: Arity,
    /// The default value as written (it does not affect decoding).
    pub default: Option<String>,
}

/// One message type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MessageType {
    /// Full name, `pkg/Type`.
    pub name: String,
    /// Fields in order (empty: the message serializes as one padding byte).
    pub fields: Vec<Field>,
    /// Fewest bytes a message of this type takes on the wire (alignment aside): bounds the
    /// element count of a sequence of it by the bytes left.
    pub min_bytes: usize,
}

/// A parsed schema: the channel's type (`types[root]`) and every type it uses.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Schema {
    /// Every message type.
    pub types: Vec<MessageType>,
    /// The channel's type.
    pub root: usize,
}

/// A field type before names are resolved.
struct RawField {
    line: usize,
    name: String,
    ty: RawType,
    arity: Arity,
    default: Option<String>,
}

enum RawType {
    Primitive(Primitive),
    Named(String),
}

struct RawSection {
    name: String,
    fields: Vec<RawField>,
}

/// `pkg/msg/Type` → `pkg/Type`; a bare `Type` gets the section's package.
fn normalize(name: &str, package: &str) -> String {
    let parts: Vec<&str> = name.split('/').collect();
    match parts.as_slice() {
        [t] => format!("{package}/{t}"),
        [p, "msg", t] => format!("{p}/{t}"),
        _ => match (parts.first(), parts.last()) {
            (Some(p), Some(t)) => format!("{p}/{t}"),
            _ => name.to_string(),
        },
    }
}

fn package_of(name: &str) -> &str {
    name.split('/').next().unwrap_or("")
}

impl Schema {
    /// Parses the `ros2msg` text of the schema named `schema_name` (e.g.
    /// `geometry_msgs/msg/PoseStamped`).
    ///
    /// # Errors
    /// A line that is not a field or constant, an unknown type, a type used but not
    /// defined, a recursive type, a section without its `MSG:` line.
    pub fn parse_ros2msg(schema_name: &str, text: &str) -> Result<Self, SchemaError> {
        let err =
            |line: usize, what: String| SchemaError { schema: schema_name.to_string(), line, what };
        let mut sections: Vec<RawSection> = Vec::new();
        let mut current = RawSection { name: normalize(schema_name, ""), fields: Vec::new() };
        let mut expect_header = false;
        for (i, raw) in text.lines().enumerate() {
            let n = i + 1;
            let line = raw.trim();
            if line.len() >= 3 && line.bytes().all(|b| b == b'=') {
                sections.push(std::mem::replace(
                    &mut current,
                    RawSection { name: String::new(), fields: Vec::new() },
                ));
                expect_header = true;
                continue;
            }
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            if expect_header {
                let Some(name) = line.strip_prefix("MSG:") else {
                    return Err(err(
                        n,
                        format!("expected `MSG: pkg/Type` after a `===` line, found `{line}`"),
                    ));
                };
                let name = name.trim();
                if name.is_empty() || name.contains(char::is_whitespace) {
                    return Err(err(n, format!("bad type name in `{line}`")));
                }
                current.name = normalize(name, "");
                expect_header = false;
                continue;
            }
            let package = package_of(&current.name).to_string();
            if let Some(f) = parse_line(line, n, &package).map_err(|w| err(n, w))? {
                if current.fields.iter().any(|g| g.name == f.name) {
                    return Err(err(n, format!("field `{}` defined twice", f.name)));
                }
                current.fields.push(f);
            }
        }
        if !expect_header {
            sections.push(current);
        }
        resolve(schema_name, sections)
    }

    /// The channel's type.
    #[must_use]
    pub fn root_type(&self) -> &MessageType {
        &self.types[self.root]
    }

    /// The field layout: one `(path, type)` per primitive leaf, e.g.
    /// `("header.stamp.sec", "int32")`, `("poses[].position.x", "float64")`; sequences are
    /// `[]`, `[<=N]`, fixed arrays `[N]`. At most `limit` entries (a huge nested layout is
    /// cut, the last entry then says so).
    #[must_use]
    pub fn layout(&self, limit: usize) -> Vec<(String, String)> {
        let mut out = Vec::new();
        self.layout_of(self.root, "", &mut out, limit);
        out
    }

    fn layout_of(&self, ty: usize, prefix: &str, out: &mut Vec<(String, String)>, limit: usize) {
        let t = &self.types[ty];
        for f in &t.fields {
            if out.len() >= limit {
                if out.last().is_none_or(|l| l.0 != "…") {
                    out.push(("…".into(), "(layout cut)".into()));
                }
                return;
            }
            let suffix = match f.arity {
                Arity::Single => String::new(),
                Arity::Fixed(n) => format!("[{n}]"),
                Arity::Sequence(None) => "[]".into(),
                Arity::Sequence(Some(n)) => format!("[<={n}]"),
            };
            let path = if prefix.is_empty() {
                format!("{}{suffix}", f.name)
            } else {
                format!("{prefix}.{}{suffix}", f.name)
            };
            match &f.base {
                Base::Primitive(p) => out.push((path, p.name())),
                Base::Message(m) => {
                    if self.types[*m].fields.is_empty() {
                        out.push((path, format!("{} (empty)", self.types[*m].name)));
                    } else {
                        self.layout_of(*m, &path, out, limit);
                    }
                }
            }
        }
    }
}

/// One line of a definition: a field (`Some`), or a constant (`None`).
fn parse_line(line: &str, n: usize, package: &str) -> Result<Option<RawField>, String> {
    let (ty_text, rest) = line
        .split_once(char::is_whitespace)
        .ok_or_else(|| format!("`{line}` is not `TYPE NAME`"))?;
    let rest = rest.trim_start();
    let name_len =
        rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(rest.len());
    let name = &rest[..name_len];
    if name.is_empty() || !name.starts_with(|c: char| c.is_ascii_alphabetic()) {
        return Err(format!("`{line}`: the field name must start with a letter"));
    }
    let after = rest[name_len..].trim_start();
    if after.starts_with('=') {
        // A constant: parsed for its type only (constants are not serialized).
        parse_type(ty_text, package)?;
        return Ok(None);
    }
    let (ty, arity) = parse_type(ty_text, package)?;
    let is_string = matches!(ty, RawType::Primitive(Primitive::String(_) | Primitive::WString(_)));
    let default = parse_default(after, is_string && arity == Arity::Single)?;
    Ok(Some(RawField { line: n, name: name.to_string(), ty, arity, default }))
}

/// The default value after a field name (comments removed), or `None`.
fn parse_default(after: &str, string: bool) -> Result<Option<String>, String> {
    let after = after.trim();
    if after.is_empty() || after.starts_with('#') {
        return Ok(None);
    }
    if string && (after.starts_with('"') || after.starts_with('\'')) {
        let quote = after.chars().next().unwrap_or('"');
        let mut escaped = false;
        for (i, c) in after.char_indices().skip(1) {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == quote {
                let tail = after[i + 1..].trim();
                if !(tail.is_empty() || tail.starts_with('#')) {
                    return Err(format!("text after the quoted default value: `{tail}`"));
                }
                return Ok(Some(after[..=i].to_string()));
            }
        }
        return Err(format!("the default value {after} has no closing quote"));
    }
    let value = if string { after } else { after.split('#').next().unwrap_or("").trim() };
    Ok(Some(value.to_string()))
}

fn parse_bound(s: &str, what: &str) -> Result<u32, String> {
    s.trim().parse::<u32>().map_err(|_| format!("bad {what} `{s}`"))
}

/// `T`, `T[N]`, `T[]`, `T[<=N]`, with `string<=N` for `T`.
fn parse_type(text: &str, package: &str) -> Result<(RawType, Arity), String> {
    let (elem, arity) = match text.find('[') {
        None => (text, Arity::Single),
        Some(i) => {
            let inner = text[i + 1..]
                .strip_suffix(']')
                .ok_or_else(|| format!("type `{text}`: `[` without a closing `]`"))?;
            let arity = if inner.is_empty() {
                Arity::Sequence(None)
            } else if let Some(b) = inner.strip_prefix("<=") {
                Arity::Sequence(Some(parse_bound(b, "sequence bound")?))
            } else {
                Arity::Fixed(parse_bound(inner, "array length")?)
            };
            (&text[..i], arity)
        }
    };
    let ty = if let Some((base, bound)) = elem.split_once("<=") {
        let bound = Some(parse_bound(bound, "string bound")?);
        match base {
            "string" => RawType::Primitive(Primitive::String(bound)),
            "wstring" => RawType::Primitive(Primitive::WString(bound)),
            _ => return Err(format!("type `{text}`: only strings take a bound `<=N`")),
        }
    } else if let Some(p) = Primitive::parse(elem) {
        RawType::Primitive(p)
    } else if elem == "time" || elem == "duration" {
        // ROS 1 spellings, as some converters write them.
        let t = if elem == "time" { "Time" } else { "Duration" };
        RawType::Named(format!("builtin_interfaces/{t}"))
    } else {
        if elem.is_empty()
            || !elem.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/')
        {
            return Err(format!("`{text}` is not a type"));
        }
        RawType::Named(normalize(elem, package))
    };
    Ok((ty, arity))
}

/// Names resolved to indices; the built-in time types added when used but not defined;
/// recursion refused; each type's minimum size computed.
fn resolve(schema_name: &str, sections: Vec<RawSection>) -> Result<Schema, SchemaError> {
    let err =
        |line: usize, what: String| SchemaError { schema: schema_name.to_string(), line, what };
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut raw: Vec<RawSection> = Vec::new();
    for s in sections {
        // A type listed twice (some writers repeat dependencies) is kept once.
        if !index.contains_key(&s.name) {
            index.insert(s.name.clone(), raw.len());
            raw.push(s);
        }
    }
    for builtin in ["builtin_interfaces/Time", "builtin_interfaces/Duration"] {
        if !index.contains_key(builtin) {
            index.insert(builtin.to_string(), raw.len());
            raw.push(RawSection {
                name: builtin.to_string(),
                fields: vec![
                    RawField {
                        line: 0,
                        name: "sec".into(),
                        ty: RawType::Primitive(Primitive::I32),
                        arity: Arity::Single,
                        default: None,
                    },
                    RawField {
                        line: 0,
                        name: "nanosec".into(),
                        ty: RawType::Primitive(Primitive::U32),
                        arity: Arity::Single,
                        default: None,
                    },
                ],
            });
        }
    }
    let mut types = Vec::with_capacity(raw.len());
    for s in &raw {
        let mut fields = Vec::with_capacity(s.fields.len());
        for f in &s.fields {
            let base = match &f.ty {
                RawType::Primitive(p) => Base::Primitive(*p),
                RawType::Named(name) => {
                    let found = index.get(name).copied().or_else(|| {
                        // `Header` alone means std_msgs/Header in older definitions.
                        name.ends_with("/Header")
                            .then(|| index.get("std_msgs/Header").copied())
                            .flatten()
                    });
                    match found {
                        Some(i) => Base::Message(i),
                        None => {
                            return Err(err(
                                f.line,
                                format!(
                                    "field `{}` of `{}` has type `{name}`, which the schema does not define",
                                    f.name, s.name
                                ),
                            ));
                        }
                    }
                }
            };
            fields.push(Field {
                name: f.name.clone(),
                base,
                arity: f.arity,
                default: f.default.clone(),
            });
        }
        types.push(MessageType { name: s.name.clone(), fields, min_bytes: 0 });
    }
    // Depth-first: refuses cycles and deep nesting, computes minimum sizes bottom-up.
    let mut state = vec![0u8; types.len()]; // 0 new, 1 in progress, 2 done
    fn visit(
        t: usize,
        depth: usize,
        types: &mut Vec<MessageType>,
        state: &mut Vec<u8>,
    ) -> Result<(), String> {
        if state[t] == 2 {
            return Ok(());
        }
        if state[t] == 1 {
            return Err(format!("type `{}` contains itself", types[t].name));
        }
        if depth > MAX_NESTING {
            return Err(format!("types nested deeper than {MAX_NESTING} levels"));
        }
        state[t] = 1;
        let children: Vec<usize> = types[t]
            .fields
            .iter()
            .filter_map(|f| if let Base::Message(m) = f.base { Some(m) } else { None })
            .collect();
        for c in children {
            visit(c, depth + 1, types, state)?;
        }
        let mut min = 0usize;
        for f in &types[t].fields {
            let elem = match &f.base {
                Base::Primitive(p) => p.size(),
                Base::Message(m) => types[*m].min_bytes,
            };
            min = min.saturating_add(match f.arity {
                Arity::Single => elem,
                Arity::Fixed(n) => elem.saturating_mul(n as usize),
                Arity::Sequence(_) => 4,
            });
        }
        types[t].min_bytes = min.max(1);
        state[t] = 2;
        Ok(())
    }
    let root = 0;
    if raw.is_empty() {
        return Err(err(0, "empty schema".into()));
    }
    for t in 0..types.len() {
        visit(t, 0, &mut types, &mut state).map_err(|w| err(0, w))?;
    }
    Ok(Schema { types, root })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_fields_constants_defaults_and_dependencies() {
        let text = "# c\nuint8 A=1\nstring S=\"x # y\"\nstring<=5 s \"a#b\" # comment\n\
                    int32[3] arr [1, 2, 3]\nfloat64[<=4] b\nInner[] items\nstd_msgs/msg/Header header\n\
                    ================================================================================\n\
                    MSG: pkg/Inner\nbool v true\n\
                    ===\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n";
        let s = Schema::parse_ros2msg("pkg/msg/Top", text).unwrap();
        let top = s.root_type();
        assert_eq!(top.name, "pkg/Top");
        let names: Vec<&str> = top.fields.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["s", "arr", "b", "items", "header"]);
        assert_eq!(top.fields[0].default.as_deref(), Some("\"a#b\""));
        assert_eq!(top.fields[0].base, Base::Primitive(Primitive::String(Some(5))));
        assert_eq!(top.fields[1].arity, Arity::Fixed(3));
        assert_eq!(top.fields[1].default.as_deref(), Some("[1, 2, 3]"));
        assert_eq!(top.fields[2].arity, Arity::Sequence(Some(4)));
        let layout = s.layout(100);
        assert!(layout.contains(&("header.stamp.sec".into(), "int32".into())), "{layout:?}");
        assert!(layout.contains(&("items[].v".into(), "bool".into())));
    }

    #[test]
    fn errors_name_the_line() {
        let e = Schema::parse_ros2msg("p/msg/T", "int32 a\nfoo-bar b\n").unwrap_err();
        assert_eq!(e.line, 2, "{e}");
        let e = Schema::parse_ros2msg("p/msg/T", "int32 a\nMissing m\n").unwrap_err();
        assert!(e.line == 2 && e.what.contains("p/Missing"), "{e}");
        let e = Schema::parse_ros2msg("p/msg/T", "string s \"open\n").unwrap_err();
        assert!(e.what.contains("closing quote"), "{e}");
        let e = Schema::parse_ros2msg("p/msg/T", "T t\n").unwrap_err();
        assert!(e.what.contains("contains itself"), "{e}");
        let e = Schema::parse_ros2msg("p/msg/T", "int32 a\n===\nint32 b\n").unwrap_err();
        assert!(e.line == 3 && e.what.contains("MSG:"), "{e}");
    }
}
