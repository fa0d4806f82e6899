//! CDR (the classic, XCDR1 encoding of ROS 2 messages) decoded against a [`Schema`] into a
//! `serde_json::Value`.
//!
//! - A 4-byte encapsulation header: bytes 0–1 the kind, big-endian (`0x0000` CDR_BE,
//!   `0x0001` CDR_LE; any other kind — parameter lists, XCDR2 — is refused with its name),
//!   bytes 2–3 options (ignored).
//! - Each primitive is aligned to its size (1, 2, 4 or 8) counted from the end of the header.
//! - `string`: a `uint32` byte count including the terminating NUL, then the bytes (an empty
//!   string may be written with count 0 or 1); invalid UTF-8 is replaced by U+FFFD.
//!   `wstring`: a `uint32` character count, then one 4-byte code unit per character (as
//!   Fast DDS writes it; no NUL).
//! - Sequences: a `uint32` element count, then the elements; fixed arrays: the elements only.
//! - A message type without fields is one padding byte.
//!
//! Output: objects with the fields by name, arrays for sequences and fixed arrays (byte
//! arrays too), numbers (`uint64` exact), `NaN`/`±inf` as `null` (JSON has no such numbers).
//! Nothing here panics on data: every count is checked against the bytes left before
//! anything is allocated, and errors carry the byte offset and the field path.

use serde_json::{Map, Number, Value};

use super::schema::{Arity, Base, Field, Primitive, Schema};

/// Why a message does not decode: where (byte offset in the message, field path) and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("CDR: at byte {offset}{}: {what}", field_text(path))]
pub struct CdrError {
    /// Byte offset within the message (the header included).
    pub offset: usize,
    /// The field path, outermost first (`poses`, `[3]`, `position`, `x`).
    pub path: Vec<String>,
    /// What is wrong.
    pub what: String,
}

fn field_text(path: &[String]) -> String {
    if path.is_empty() {
        return String::new();
    }
    let mut s = String::from(" in field ");
    for (i, p) in path.iter().enumerate() {
        if i > 0 && !p.starts_with('[') {
            s.push('.');
        }
        s.push_str(p);
    }
    s
}

/// The encapsulation kinds by number, for naming the refused ones.
fn kind_name(kind: u16) -> &'static str {
    match kind {
        0x0002 => "PL_CDR_BE (parameter list)",
        0x0003 => "PL_CDR_LE (parameter list)",
        0x0006 => "CDR2_BE (XCDR2)",
        0x0007 => "CDR2_LE (XCDR2)",
        0x0008 => "D_CDR2_BE (XCDR2 delimited)",
        0x0009 => "D_CDR2_LE (XCDR2 delimited)",
        0x000a => "PL_CDR2_BE (XCDR2 parameter list)",
        0x000b => "PL_CDR2_LE (XCDR2 parameter list)",
        _ => "unknown",
    }
}

/// Decodes one CDR message (header included) of the schema's root type.
///
/// # Errors
/// A header that is not CDR_BE/CDR_LE, data that ends early, a count larger than the bytes
/// left, a string bound exceeded, bytes left over are not an error (padding).
pub fn decode(schema: &Schema, data: &[u8]) -> Result<Value, CdrError> {
    let little = header(data)?;
    let mut r = Reader { data, pos: 4, little };
    r.message(schema, schema.root)
}

/// The cursor over one message's bytes, shared with the fast path ([`super::de`]) so that
/// both apply the same checks.
pub(super) struct Reader<'a> {
    pub(super) data: &'a [u8],
    pub(super) pos: usize,
    pub(super) little: bool,
}

/// The byte order after the encapsulation header, or why the header is refused.
pub(super) fn header(data: &[u8]) -> Result<bool, CdrError> {
    let Some(head) = data.get(..4) else {
        return Err(CdrError {
            offset: 0,
            path: Vec::new(),
            what: format!("{} bytes, less than the 4-byte encapsulation header", data.len()),
        });
    };
    let kind = u16::from_be_bytes([head[0], head[1]]);
    match kind {
        0x0000 => Ok(false),
        0x0001 => Ok(true),
        k => Err(CdrError {
            offset: 0,
            path: Vec::new(),
            what: format!(
                "encapsulation kind {k:#06x} ({}) is not supported; only CDR_BE (0x0000) and CDR_LE (0x0001)",
                kind_name(k)
            ),
        }),
    }
}

/// Adds one path segment to an error on its way out.
fn within(name: &str) -> impl FnOnce(CdrError) -> CdrError + '_ {
    move |mut e| {
        e.path.insert(0, name.to_string());
        e
    }
}

fn number_f64(x: f64) -> Value {
    Number::from_f64(x).map_or(Value::Null, Value::Number)
}

impl Reader<'_> {
    pub(super) fn fail(&self, what: String) -> CdrError {
        CdrError { offset: self.pos, path: Vec::new(), what }
    }

    pub(super) fn left(&self) -> usize {
        self.data.len().saturating_sub(self.pos)
    }

    pub(super) fn align(&mut self, size: usize) -> Result<(), CdrError> {
        let rel = self.pos - 4;
        let pad = (size - rel % size) % size;
        if pad > self.left() {
            return Err(self.fail(format!(
                "the data ends inside the {pad}-byte alignment padding ({} bytes left)",
                self.left()
            )));
        }
        self.pos += pad;
        Ok(())
    }

    pub(super) fn take<const N: usize>(&mut self, what: &str) -> Result<[u8; N], CdrError> {
        self.align(N)?;
        let Some(b) = self.data.get(self.pos..self.pos + N) else {
            return Err(self.fail(format!("a {what} needs {N} bytes, {} left", self.left())));
        };
        let mut out = [0u8; N];
        out.copy_from_slice(b);
        if !self.little {
            out.reverse();
        }
        self.pos += N;
        Ok(out)
    }

    pub(super) fn u32(&mut self, what: &str) -> Result<u32, CdrError> {
        Ok(u32::from_le_bytes(self.take::<4>(what)?))
    }

    /// A count read from the data, checked: `count × min_bytes` must fit in the bytes left.
    pub(super) fn count(&mut self, what: &str, min_bytes: usize) -> Result<usize, CdrError> {
        let at = self.pos;
        let n = self.u32(what)? as usize;
        let need = n.saturating_mul(min_bytes.max(1));
        if need > self.left() {
            return Err(CdrError {
                offset: at,
                path: Vec::new(),
                what: format!("{what} {n} exceeds the {} bytes left", self.left()),
            });
        }
        Ok(n)
    }

    pub(super) fn message(&mut self, schema: &Schema, ty: usize) -> Result<Value, CdrError> {
        let t = &schema.types[ty];
        if t.fields.is_empty() {
            self.take::<1>("padding byte of an empty message")?;
            return Ok(Value::Object(Map::new()));
        }
        let mut obj = Map::new();
        for f in &t.fields {
            let v = match f.arity {
                Arity::Single => self.element(schema, &f.base),
                Arity::Fixed(n) => self.elements(schema, &f.base, n as usize, true),
                Arity::Sequence(bound) => self
                    .sequence_count(schema, &f.base, bound)
                    .and_then(|n| self.elements(schema, &f.base, n, false)),
            }
            .map_err(within(&f.name))?;
            obj.insert(f.name.clone(), v);
        }
        Ok(Value::Object(obj))
    }

    pub(super) fn min_bytes(&self, schema: &Schema, base: &Base) -> usize {
        match base {
            Base::Primitive(p) => p.size(),
            Base::Message(m) => schema.types[*m].min_bytes,
        }
    }

    fn elements(
        &mut self,
        schema: &Schema,
        base: &Base,
        n: usize,
        fixed: bool,
    ) -> Result<Value, CdrError> {
        if fixed {
            self.fixed_check(schema, base, n)?;
        }
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let v = self.element(schema, base).map_err(|mut e| {
                e.path.insert(0, format!("[{i}]"));
                e
            })?;
            out.push(v);
        }
        Ok(Value::Array(out))
    }

    fn element(&mut self, schema: &Schema, base: &Base) -> Result<Value, CdrError> {
        match base {
            Base::Message(m) => self.message(schema, *m),
            Base::Primitive(p) => self.primitive(*p),
        }
    }

    pub(super) fn primitive(&mut self, p: Primitive) -> Result<Value, CdrError> {
        Ok(match p {
            Primitive::Bool => Value::Bool(self.take::<1>("bool")?[0] != 0),
            Primitive::Byte | Primitive::Char | Primitive::U8 => {
                Value::from(self.take::<1>("uint8")?[0])
            }
            Primitive::I8 => Value::from(i8::from_le_bytes(self.take::<1>("int8")?)),
            Primitive::I16 => Value::from(i16::from_le_bytes(self.take::<2>("int16")?)),
            Primitive::U16 => Value::from(u16::from_le_bytes(self.take::<2>("uint16")?)),
            Primitive::I32 => Value::from(i32::from_le_bytes(self.take::<4>("int32")?)),
            Primitive::U32 => Value::from(u32::from_le_bytes(self.take::<4>("uint32")?)),
            Primitive::I64 => Value::from(i64::from_le_bytes(self.take::<8>("int64")?)),
            Primitive::U64 => Value::from(u64::from_le_bytes(self.take::<8>("uint64")?)),
            Primitive::F32 => number_f64(f64::from(f32::from_le_bytes(self.take::<4>("float32")?))),
            Primitive::F64 => number_f64(f64::from_le_bytes(self.take::<8>("float64")?)),
            Primitive::String(bound) => {
                let text = self.string_bytes(bound)?;
                Value::String(String::from_utf8_lossy(text).into_owned())
            }
            Primitive::WString(bound) => {
                let n = self.wstring_count(bound)?;
                let mut s = String::with_capacity(n);
                for _ in 0..n {
                    let u = self.u32("wstring character")?;
                    s.push(char::from_u32(u).unwrap_or(char::REPLACEMENT_CHARACTER));
                }
                Value::String(s)
            }
        })
    }
}

/// Skipping: the checks of decoding (alignment, bytes left, counts, bounds) without building
/// values. A message skipped without error decodes without error, and the reverse.
impl<'a> Reader<'a> {
    /// Skips one field (`f` of a message type).
    pub(super) fn skip_field(&mut self, schema: &Schema, f: &Field) -> Result<(), CdrError> {
        match f.arity {
            Arity::Single => self.skip_element(schema, &f.base),
            Arity::Fixed(n) => self.skip_elements(schema, &f.base, n as usize, true),
            Arity::Sequence(bound) => {
                let n = self.sequence_count(schema, &f.base, bound)?;
                self.skip_elements(schema, &f.base, n, false)
            }
        }
    }

    /// The element count of a sequence, checked against the bytes left and its bound.
    pub(super) fn sequence_count(
        &mut self,
        schema: &Schema,
        base: &Base,
        bound: Option<u32>,
    ) -> Result<usize, CdrError> {
        let min = self.min_bytes(schema, base);
        let n = self.count("sequence length", min)?;
        if let Some(b) = bound
            && n > b as usize
        {
            return Err(self.fail(format!("sequence length {n} exceeds its bound {b}")));
        }
        Ok(n)
    }

    /// The check of a fixed array's length against the bytes left.
    pub(super) fn fixed_check(
        &self,
        schema: &Schema,
        base: &Base,
        n: usize,
    ) -> Result<(), CdrError> {
        let need = n.saturating_mul(self.min_bytes(schema, base));
        if need > self.left() {
            return Err(self.fail(format!(
                "a fixed array of {n} elements needs at least {need} bytes, {} left",
                self.left()
            )));
        }
        Ok(())
    }

    fn skip_elements(
        &mut self,
        schema: &Schema,
        base: &Base,
        n: usize,
        fixed: bool,
    ) -> Result<(), CdrError> {
        if fixed {
            self.fixed_check(schema, base, n)?;
        }
        if n == 0 {
            return Ok(());
        }
        if let Base::Primitive(p) = base
            && !matches!(p, Primitive::String(_) | Primitive::WString(_))
        {
            // Aligned once, then contiguous: as reading them one by one.
            let size = p.size();
            self.align(size)?;
            let need = n.saturating_mul(size);
            if need > self.left() {
                return Err(self.fail(format!(
                    "{n} elements of {size} bytes need {need} bytes, {} left",
                    self.left()
                )));
            }
            self.pos += need;
            return Ok(());
        }
        for _ in 0..n {
            self.skip_element(schema, base)?;
        }
        Ok(())
    }

    /// Skips one element (a message or a primitive).
    pub(super) fn skip_element(&mut self, schema: &Schema, base: &Base) -> Result<(), CdrError> {
        match base {
            Base::Primitive(p) => self.skip_primitive(*p),
            Base::Message(m) => {
                let t = &schema.types[*m];
                if t.fields.is_empty() {
                    self.take::<1>("padding byte of an empty message")?;
                    return Ok(());
                }
                for f in &t.fields {
                    self.skip_field(schema, f)?;
                }
                Ok(())
            }
        }
    }

    /// Skips one primitive.
    pub(super) fn skip_primitive(&mut self, p: Primitive) -> Result<(), CdrError> {
        match p {
            Primitive::String(bound) => {
                self.string_bytes(bound)?;
            }
            Primitive::WString(bound) => {
                let n = self.wstring_count(bound)?;
                // The count is 4-aligned and `4 n` bytes are left (checked by the count).
                self.pos += 4 * n;
            }
            p => {
                let size = p.size();
                self.align(size)?;
                if size > self.left() {
                    return Err(self.fail(format!("a {} needs {size} bytes", p.name())));
                }
                self.pos += size;
            }
        }
        Ok(())
    }

    /// A string's bytes (the NUL stripped), its length and bound checked.
    pub(super) fn string_bytes(&mut self, bound: Option<u32>) -> Result<&'a [u8], CdrError> {
        let at = self.pos;
        let n = self.u32("string length")? as usize;
        if n > self.left() {
            return Err(CdrError {
                offset: at,
                path: Vec::new(),
                what: format!("string length {n} exceeds the {} bytes left", self.left()),
            });
        }
        let data: &'a [u8] = self.data;
        let bytes = &data[self.pos..self.pos + n];
        self.pos += n;
        let text = bytes.strip_suffix(&[0]).unwrap_or(bytes);
        if let Some(b) = bound
            && text.len() > b as usize
        {
            return Err(CdrError {
                offset: at,
                path: Vec::new(),
                what: format!("string of {} bytes exceeds its bound {b}", text.len()),
            });
        }
        Ok(text)
    }

    /// A wstring's character count, checked against the bytes left and its bound.
    fn wstring_count(&mut self, bound: Option<u32>) -> Result<usize, CdrError> {
        let at = self.pos;
        let n = self.count("wstring length", 4)?;
        if let Some(b) = bound
            && n > b as usize
        {
            return Err(CdrError {
                offset: at,
                path: Vec::new(),
                what: format!("wstring of {n} characters exceeds its bound {b}"),
            });
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// A little CDR writer for the known answers: values appended with alignment from the
    /// end of the header, in either byte order.
    struct W {
        b: Vec<u8>,
        le: bool,
    }
    impl W {
        fn new(le: bool) -> Self {
            Self { b: vec![0, u8::from(le), 0, 0], le }
        }
        fn pad(&mut self, n: usize) {
            while (self.b.len() - 4) % n != 0 {
                self.b.push(0xAA); // padding content is not read
            }
        }
        fn raw(&mut self, bytes: &[u8]) -> &mut Self {
            self.pad(bytes.len());
            if self.le {
                self.b.extend_from_slice(bytes);
            } else {
                self.b.extend(bytes.iter().rev());
            }
            self
        }
        fn u8(&mut self, v: u8) -> &mut Self {
            self.raw(&[v])
        }
        fn i32(&mut self, v: i32) -> &mut Self {
            self.raw(&v.to_le_bytes())
        }
        fn u32(&mut self, v: u32) -> &mut Self {
            self.raw(&v.to_le_bytes())
        }
        fn f64(&mut self, v: f64) -> &mut Self {
            self.raw(&v.to_le_bytes())
        }
        fn f32(&mut self, v: f32) -> &mut Self {
            self.raw(&v.to_le_bytes())
        }
        fn u64(&mut self, v: u64) -> &mut Self {
            self.raw(&v.to_le_bytes())
        }
        fn string(&mut self, s: &str) -> &mut Self {
            self.u32(s.len() as u32 + 1);
            self.b.extend_from_slice(s.as_bytes());
            self.b.push(0);
            self
        }
    }

    const SCHEMA: &str = "\
uint8 a
float64 b
string<=8 name
int16[2] pair
Point[] points
builtin_interfaces/Time stamp
Empty e
uint64 big
wstring w
float32 f
================================================================================
MSG: test/Point
float64 x
uint8 tag
================================================================================
MSG: test/Empty
";

    fn schema() -> Schema {
        Schema::parse_ros2msg("test/msg/All", SCHEMA).unwrap()
    }

    fn encode(le: bool) -> Vec<u8> {
        let mut w = W::new(le);
        w.u8(7); // a: offset 4
        w.f64(-2.5); // b: aligned to 8 after the header (pad 7)
        w.string("hi"); // name
        w.raw(&3i16.to_le_bytes()).raw(&(-4i16).to_le_bytes()); // pair
        w.u32(2); // points
        w.f64(1.0).u8(1);
        w.f64(2.0).u8(2);
        w.i32(-3).u32(500); // stamp
        w.u8(0); // empty message: one byte
        w.u64(u64::MAX); // big
        w.u32(2).u32('é' as u32).u32('✓' as u32); // wstring
        w.f32(f32::NAN);
        w.b
    }

    fn expected() -> Value {
        json!({
            "a": 7, "b": -2.5, "name": "hi", "pair": [3, -4],
            "points": [{"x": 1.0, "tag": 1}, {"x": 2.0, "tag": 2}],
            "stamp": {"sec": -3, "nanosec": 500}, "e": {}, "big": u64::MAX,
            "w": "é✓", "f": null,
        })
    }

    #[test]
    fn known_answer_in_both_byte_orders() {
        let s = schema();
        for le in [true, false] {
            let bytes = encode(le);
            assert_eq!(decode(&s, &bytes).unwrap(), expected(), "little endian {le}");
        }
    }

    #[test]
    fn alignment_counts_from_the_end_of_the_header() {
        let s =
            Schema::parse_ros2msg("t/msg/T", "uint8 a\nuint16 b\nuint32 c\nuint64 d\n").unwrap();
        // a at 4, b at 6 (1 byte of padding), c at 8, d at 12: 12 − 4 = 8 is 8-aligned.
        let mut b = vec![0, 1, 0, 0, 1, 0xAA, 2, 0, 3, 0, 0, 0];
        b.extend_from_slice(&4u64.to_le_bytes());
        assert_eq!(decode(&s, &b).unwrap(), json!({"a": 1, "b": 2, "c": 3, "d": 4}));
        // c at 4..8, d at 12 (8 − 4 = 4 is not 8-aligned: 4 bytes of padding), though
        // absolute offset 8 would be.
        let s = Schema::parse_ros2msg("t/msg/T", "uint32 c\nuint64 d\n").unwrap();
        let mut b = vec![0, 0, 0, 0, 0, 0, 0, 3, 0xAA, 0xAA, 0xAA, 0xAA];
        b.extend_from_slice(&4u64.to_be_bytes());
        assert_eq!(decode(&s, &b).unwrap(), json!({"c": 3, "d": 4}));
    }

    #[test]
    fn empty_strings_with_count_zero_or_one_and_bounds() {
        let s = Schema::parse_ros2msg("t/msg/T", "string a\nstring b\nstring<=2 c\n").unwrap();
        let mut w = W::new(true);
        w.u32(0).u32(1);
        w.b.push(0);
        w.string("abc");
        let e = decode(&s, &w.b).unwrap_err();
        assert!(e.what.contains("exceeds its bound 2") && e.path == ["c"], "{e}");
        assert_eq!(
            e.to_string(),
            "CDR: at byte 13 in field c: string of 3 bytes exceeds its bound 2"
        );
        let s = Schema::parse_ros2msg("t/msg/T", "string a\nstring b\n").unwrap();
        let mut w = W::new(true);
        w.u32(0).u32(1);
        w.b.push(0);
        assert_eq!(decode(&s, &w.b).unwrap(), json!({"a": "", "b": ""}));
    }

    #[test]
    fn counts_are_checked_before_allocating() {
        let s = Schema::parse_ros2msg("t/msg/T", "string data\n").unwrap();
        let mut w = W::new(true);
        w.u32(u32::MAX);
        w.b.extend_from_slice(&[0; 12]);
        let e = decode(&s, &w.b).unwrap_err();
        assert_eq!(
            e.to_string(),
            "CDR: at byte 4 in field data: string length 4294967295 exceeds the 12 bytes left"
        );
        let s = Schema::parse_ros2msg("t/msg/T", "P[] ps\n===\nMSG: t/P\nfloat64 x\n").unwrap();
        let mut w = W::new(true);
        w.u32(3).f64(1.0).f64(2.0);
        let e = decode(&s, &w.b).unwrap_err();
        assert!(e.what.contains("sequence length 3 exceeds the 20 bytes left"), "{e}");
        let s = Schema::parse_ros2msg("t/msg/T", "uint8[4000000000] big\n").unwrap();
        assert!(decode(&s, &[0, 1, 0, 0, 1]).unwrap_err().what.contains("fixed array"));
        let s = Schema::parse_ros2msg("t/msg/T", "int32[<=2] v\n").unwrap();
        let mut w = W::new(true);
        w.u32(3).i32(1).i32(2).i32(3);
        assert!(decode(&s, &w.b).unwrap_err().what.contains("bound 2"));
    }

    #[test]
    fn nested_paths_in_errors() {
        let s = schema();
        let bytes = encode(true);
        // Cut inside the second point's x.
        let cut = &bytes[..56];
        let e = decode(&s, cut).unwrap_err();
        assert!(e.to_string().contains("in field points[1].x"), "{e}");
    }

    #[test]
    fn encapsulation_kinds() {
        let s = Schema::parse_ros2msg("t/msg/T", "uint8 a\n").unwrap();
        let e = decode(&s, &[0, 7, 0, 0, 1]).unwrap_err();
        assert!(e.what.contains("0x0007 (CDR2_LE (XCDR2))"), "{e}");
        assert!(decode(&s, &[0, 1]).unwrap_err().what.contains("header"));
        assert_eq!(decode(&s, &[0, 0, 0, 0, 9]).unwrap(), json!({"a": 9}));
    }
}
