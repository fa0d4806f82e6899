//! The fast path of analysis: CDR deserialized straight into the analyzer's input types
//! (a `serde::Deserializer` driven by the schema), with the reshaping of [`super::convert`]
//! compiled once per channel into a [`Plan`] instead of applied to a JSON tree per message.
//!
//! The reference is the JSON path (`cdr::decode`, then `convert::to_analyzer_json`, then
//! `serde_json::from_value`): this path must give the same value on every message it
//! accepts. Hence:
//!
//! - every primitive is handed to the visitor through the very `serde_json::Value` the
//!   reference builds (numbers and booleans cost no allocation), so numeric conversions,
//!   NaN as `null`, strings and their errors are the reference's;
//! - messages are maps keyed by field name, arrays sequences (a visitor that leaves elements
//!   or entries unread is refused, as `serde_json` refuses it);
//! - fields the target does not read, and those the reshaping drops, are skipped with the
//!   decoder's own checks (`cdr::Reader`): a message skipped without error decodes without
//!   error;
//! - anything this path does not handle, and every error, is [`Refused`]: the caller then
//!   decodes the message again by the reference path, whose value or error (byte offset,
//!   field path) is the one reported. Errors are rare; their text is unchanged.
//!
//! `px4_msgs/VehicleOdometry` (fields regrouped across the message) and the unusual shapes
//! that [`Plan::compile`] refuses (a `frame_id` that is a float, a transform list that is
//! not a list of messages…) have no plan: their channels take the reference path.

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::Value;

use super::cdr::Reader;
use super::convert::short_name;
use super::schema::{Arity, Base, Field, Primitive, Schema};

/// The fast path declined or failed; the reference path decides.
#[derive(Debug)]
pub struct Refused;

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("refused by the CDR fast path")
    }
}

impl std::error::Error for Refused {}

impl de::Error for Refused {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        Self
    }
}

impl From<super::CdrError> for Refused {
    fn from(_: super::CdrError) -> Self {
        Self
    }
}

impl From<serde_json::Error> for Refused {
    fn from(_: serde_json::Error) -> Self {
        Self
    }
}

type R<T> = Result<T, Refused>;

/// How one channel's messages are read on the fast path.
#[derive(Debug, Clone)]
pub enum Plan {
    /// The message as decoded (types `convert` passes on unchanged).
    Generic,
    /// A reshaped message (the common ROS 2 types of `convert`).
    View(View),
    /// No fast path: every message takes the reference path.
    None,
}

/// A reshaped message: the fields of one message type, flattened through nested messages,
/// each skipped or emitted under a key; keys the schema lacks get their reference default.
#[derive(Debug, Clone)]
pub struct View {
    /// The message type read.
    ty: usize,
    /// In wire order.
    ops: Vec<Op>,
    /// Keys with no field, emitted after the fields.
    consts: Vec<(&'static str, Value)>,
}

#[derive(Debug, Clone)]
enum Op {
    Skip(Field),
    Emit(&'static str, Src),
}

#[derive(Debug, Clone)]
enum Src {
    /// The field as decoded.
    Pass(Field),
    /// `header.stamp` as `{sec, nsec}` (`convert::header_stamp`).
    Stamp(Field),
    /// A list of reshaped messages (the field: an array of the view's type).
    List(Field, Box<View>),
    /// `PoseArray.poses` as targets: the pose type, the position field's index in it and
    /// the indices of x, y, z in the position type.
    Targets(Field, usize, [usize; 3]),
}

/// What a key of a view is read from.
enum Want {
    Pass,
    /// Pass, `""` when absent (`convert::header_frame`; a float field, which may be `null`,
    /// is refused at compile time).
    Frame,
    Stamp,
    List(Vec<(&'static str, &'static [&'static str], Want)>),
    Targets,
}

type Spec = Vec<(&'static str, &'static [&'static str], Want)>;

fn header_spec(frame_key: &'static str) -> Spec {
    vec![
        ("timestamp", &["header", "stamp"][..], Want::Stamp),
        (frame_key, &["header", "frame_id"][..], Want::Frame),
    ]
}

impl Plan {
    /// The plan of a channel of type `schema_name` (`pkg/msg/Type`).
    #[must_use]
    pub fn compile(schema_name: &str, schema: &Schema) -> Self {
        let spec = match short_name(schema_name).as_str() {
            "geometry_msgs/PoseStamped" => {
                let mut s = header_spec("frame_id");
                s.push(("pose", &["pose"][..], Want::Pass));
                s
            }
            "geometry_msgs/PoseWithCovarianceStamped" | "nav_msgs/Odometry" => {
                let mut s = header_spec("frame_id");
                s.push(("pose", &["pose", "pose"][..], Want::Pass));
                s
            }
            "tf2_msgs/TFMessage" => {
                let mut t = header_spec("parent_frame_id");
                t.extend([
                    ("child_frame_id", &["child_frame_id"][..], Want::Pass),
                    ("translation", &["transform", "translation"][..], Want::Pass),
                    ("rotation", &["transform", "rotation"][..], Want::Pass),
                ]);
                vec![("transforms", &["transforms"][..], Want::List(t))]
            }
            "geometry_msgs/PoseArray" => vec![("targets", &["poses"][..], Want::Targets)],
            "sensor_msgs/CameraInfo" => {
                let mut s = header_spec("frame_id");
                s.extend([
                    ("width", &["width"][..], Want::Pass),
                    ("height", &["height"][..], Want::Pass),
                    ("distortion_model", &["distortion_model"][..], Want::Pass),
                ]);
                // ROS 2's lower-case matrices, else ROS 1's upper-case ones.
                let root = schema.root_type();
                for (key, lower, upper) in [
                    ("D", &["d"][..], &["D"][..]),
                    ("K", &["k"][..], &["K"][..]),
                    ("R", &["r"][..], &["R"][..]),
                    ("P", &["p"][..], &["P"][..]),
                ] {
                    match root.fields.iter().find(|f| f.name == lower[0]) {
                        // A float may be `null`, and then the upper-case one is read.
                        Some(f) if f.arity == Arity::Single && is_float(&f.base) => {
                            return Self::None;
                        }
                        Some(_) => s.push((key, lower, Want::Pass)),
                        None => s.push((key, upper, Want::Pass)),
                    }
                }
                s
            }
            "px4_msgs/VehicleOdometry" => return Self::None,
            _ => return Self::Generic,
        };
        let mut prefix = Vec::new();
        compile_view(schema, schema.root, &spec, &mut prefix).map_or(Self::None, Self::View)
    }
}

fn is_float(base: &Base) -> bool {
    matches!(base, Base::Primitive(Primitive::F32 | Primitive::F64))
}

/// The view of message type `ty` for `spec`, or `None` for a shape left to the reference.
fn compile_view(schema: &Schema, ty: usize, spec: &Spec, prefix: &mut Vec<String>) -> Option<View> {
    let mut ops = Vec::new();
    let mut bound = vec![false; spec.len()];
    flatten(schema, ty, spec, &mut bound, prefix, &mut ops)?;
    let mut consts = Vec::new();
    for (i, (key, _, want)) in spec.iter().enumerate() {
        if !bound[i] {
            consts.push((
                *key,
                match want {
                    Want::Pass => Value::Null,
                    Want::Frame => Value::String(String::new()),
                    Want::Stamp => serde_json::json!({"sec": 0, "nsec": 0}),
                    Want::List(_) | Want::Targets => Value::Array(Vec::new()),
                },
            ));
        }
    }
    Some(View { ty, ops, consts })
}

fn flatten(
    schema: &Schema,
    ty: usize,
    spec: &Spec,
    bound: &mut [bool],
    prefix: &mut Vec<String>,
    ops: &mut Vec<Op>,
) -> Option<()> {
    for f in &schema.types[ty].fields {
        prefix.push(f.name.clone());
        let exact = spec.iter().position(|(_, p, _)| p.len() == prefix.len() && starts(p, prefix));
        let inner = spec.iter().any(|(_, p, _)| p.len() > prefix.len() && starts(p, prefix));
        if let Some(i) = exact {
            bound[i] = true;
            let key = spec[i].0;
            let src = match &spec[i].2 {
                Want::Pass => Src::Pass(f.clone()),
                Want::Frame => {
                    if f.arity == Arity::Single && is_float(&f.base) {
                        return None;
                    }
                    Src::Pass(f.clone())
                }
                Want::Stamp => Src::Stamp(f.clone()),
                Want::List(elem) => {
                    let (Base::Message(m), Arity::Fixed(_) | Arity::Sequence(_)) =
                        (&f.base, f.arity)
                    else {
                        return None;
                    };
                    let mut sub = Vec::new();
                    Src::List(f.clone(), Box::new(compile_view(schema, *m, elem, &mut sub)?))
                }
                Want::Targets => targets_src(schema, f)?,
            };
            ops.push(Op::Emit(key, src));
        } else if inner
            && let (Base::Message(m), Arity::Single) = (&f.base, f.arity)
            && !schema.types[*m].fields.is_empty()
        {
            flatten(schema, *m, spec, bound, prefix, ops)?;
        } else {
            ops.push(Op::Skip(f.clone()));
        }
        prefix.pop();
    }
    Some(())
}

fn starts(path: &[&str], prefix: &[String]) -> bool {
    path.iter().zip(prefix).all(|(a, b)| *a == b.as_str())
}

/// `poses`: an array of messages whose `position` is a message with float `x`, `y`, `z`.
fn targets_src(schema: &Schema, f: &Field) -> Option<Src> {
    let (Base::Message(pose), Arity::Fixed(_) | Arity::Sequence(_)) = (&f.base, f.arity) else {
        return None;
    };
    let pt = schema.types[*pose].fields.iter().position(|g| g.name == "position")?;
    let pf = &schema.types[*pose].fields[pt];
    let (Base::Message(point), Arity::Single) = (&pf.base, pf.arity) else {
        return None;
    };
    let fields = &schema.types[*point].fields;
    let mut xyz = [0; 3];
    for (k, name) in ["x", "y", "z"].into_iter().enumerate() {
        xyz[k] = fields.iter().position(|g| g.name == name)?;
        let g = &fields[xyz[k]];
        if g.arity != Arity::Single || !is_float(&g.base) {
            return None;
        }
    }
    Some(Src::Targets(f.clone(), pt, xyz))
}

/// Deserializes one message (header included) as `T` by `plan`.
///
/// # Errors
/// [`Refused`] for anything the reference path must decide.
pub fn deserialize<T: de::DeserializeOwned>(schema: &Schema, plan: &Plan, data: &[u8]) -> R<T> {
    let little = super::cdr::header(data)?;
    let mut r = Reader { data, pos: 4, little };
    match plan {
        Plan::Generic => {
            let root = Base::Message(schema.root);
            T::deserialize(Elem { r: &mut r, s: schema, base: &root })
        }
        Plan::View(v) => T::deserialize(ViewDe { r: &mut r, s: schema, v }),
        Plan::None => Err(Refused),
    }
}

/// Forwards the listed `deserialize_*` methods to `serde_json::Value` built from the element.
macro_rules! via_value {
    ($($m:ident)*) => {$(
        fn $m<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            Ok(self.value()?.$m(visitor)?)
        }
    )*};
}

/// Refuses the listed methods (shapes the reference would refuse too or that the analyzer's
/// types never ask for).
macro_rules! refuse {
    ($($m:ident)*) => {$(
        fn $m<V: Visitor<'de>>(self, _visitor: V) -> R<V::Value> {
            Err(Refused)
        }
    )*};
}

/// One element: a message (a map) or a primitive.
struct Elem<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    base: &'r Base,
}

impl Elem<'_, '_> {
    /// A primitive as the reference decodes it.
    fn value(self) -> R<Value> {
        match self.base {
            Base::Primitive(p) => Ok(self.r.primitive(*p)?),
            Base::Message(_) => Err(Refused),
        }
    }
}

impl<'de> Deserializer<'de> for Elem<'_, '_> {
    type Error = Refused;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        match self.base {
            Base::Message(m) => {
                let t = &self.s.types[*m];
                if t.fields.is_empty() {
                    self.r.take::<1>("padding byte of an empty message")?;
                }
                let mut map = Fields { r: self.r, s: self.s, fields: &t.fields, i: 0 };
                let out = visitor.visit_map(&mut map)?;
                if map.i == t.fields.len() { Ok(out) } else { Err(Refused) }
            }
            Base::Primitive(p) => Ok(self.r.primitive(*p)?.deserialize_any(visitor)?),
        }
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        match self.base {
            Base::Message(_) => self.deserialize_any(visitor),
            Base::Primitive(_) => Ok(self.value()?.deserialize_map(visitor)?),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        match self.base {
            Base::Message(_) => self.deserialize_any(visitor),
            Base::Primitive(_) => Ok(self.value()?.deserialize_struct(name, fields, visitor)?),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        match self.base {
            Base::Message(_) => visitor.visit_some(self),
            Base::Primitive(_) => Ok(self.value()?.deserialize_option(visitor)?),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        match self.base {
            Base::Message(_) => visitor.visit_newtype_struct(self),
            Base::Primitive(_) => Ok(self.value()?.deserialize_newtype_struct(name, visitor)?),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        self.r.skip_element(self.s, self.base)?;
        visitor.visit_unit()
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        Ok(self.value()?.deserialize_unit_struct(name, visitor)?)
    }

    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, visitor: V) -> R<V::Value> {
        Ok(self.value()?.deserialize_tuple(len, visitor)?)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        len: usize,
        visitor: V,
    ) -> R<V::Value> {
        Ok(self.value()?.deserialize_tuple_struct(name, len, visitor)?)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        Ok(self.value()?.deserialize_enum(name, variants, visitor)?)
    }

    via_value! {
        deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64
        deserialize_u128 deserialize_f32 deserialize_f64 deserialize_char deserialize_str
        deserialize_string deserialize_bytes deserialize_byte_buf deserialize_unit
        deserialize_seq deserialize_identifier
    }
}

/// The fields of a message as map entries.
struct Fields<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    fields: &'r [Field],
    i: usize,
}

impl<'de> MapAccess<'de> for Fields<'_, '_> {
    type Error = Refused;

    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> R<Option<K::Value>> {
        match self.fields.get(self.i) {
            Some(f) => seed.deserialize(Key(&f.name)).map(Some),
            None => Ok(None),
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> R<V::Value> {
        let fields: &[Field] = self.fields;
        let f = fields.get(self.i).ok_or(Refused)?;
        self.i += 1;
        seed.deserialize(FieldDe { r: &mut *self.r, s: self.s, f })
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.fields.len() - self.i)
    }
}

/// A map key: a field name (as the reference's string keys, `visit_str`).
struct Key<'k>(&'k str);

impl<'de> Deserializer<'de> for Key<'_> {
    type Error = Refused;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        visitor.visit_str(self.0)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct enum identifier ignored_any
    }
}

/// One field's value: an element, or an array of them.
struct FieldDe<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    f: &'r Field,
}

impl FieldDe<'_, '_> {
    /// The element count of the array, checked as the decoder checks it.
    fn count(&mut self) -> R<usize> {
        Ok(match self.f.arity {
            Arity::Single => return Err(Refused),
            Arity::Fixed(n) => {
                self.r.fixed_check(self.s, &self.f.base, n as usize)?;
                n as usize
            }
            Arity::Sequence(bound) => self.r.sequence_count(self.s, &self.f.base, bound)?,
        })
    }

    fn seq<'de, V: Visitor<'de>>(mut self, visitor: V) -> R<V::Value> {
        let n = self.count()?;
        let mut seq = Elems { r: self.r, s: self.s, base: &self.f.base, n, i: 0 };
        let out = visitor.visit_seq(&mut seq)?;
        if seq.i == n { Ok(out) } else { Err(Refused) }
    }
}

/// Methods that an array answers with a sequence; a single element answers them itself.
macro_rules! field_seq {
    ($($m:ident)*) => {$(
        fn $m<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            match self.f.arity {
                Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }.$m(visitor),
                _ => self.seq(visitor),
            }
        }
    )*};
}

/// Methods that an array refuses (as `serde_json::Value` refuses them for an array).
macro_rules! field_elem {
    ($($m:ident)*) => {$(
        fn $m<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            match self.f.arity {
                Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }.$m(visitor),
                _ => Err(Refused),
            }
        }
    )*};
}

impl<'de> Deserializer<'de> for FieldDe<'_, '_> {
    type Error = Refused;

    field_seq! { deserialize_any deserialize_seq deserialize_bytes deserialize_byte_buf }
    field_elem! {
        deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64
        deserialize_u128 deserialize_f32 deserialize_f64 deserialize_char deserialize_str
        deserialize_string deserialize_unit deserialize_map deserialize_identifier
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => {
                Elem { r: self.r, s: self.s, base: &self.f.base }.deserialize_option(visitor)
            }
            _ => visitor.visit_some(self),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        self.r.skip_field(self.s, self.f)?;
        visitor.visit_unit()
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }
                .deserialize_newtype_struct(name, visitor),
            _ => visitor.visit_newtype_struct(self),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }
                .deserialize_struct(name, fields, visitor),
            _ => self.seq(visitor),
        }
    }

    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, visitor: V) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => {
                Elem { r: self.r, s: self.s, base: &self.f.base }.deserialize_tuple(len, visitor)
            }
            _ => self.seq(visitor),
        }
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        len: usize,
        visitor: V,
    ) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }
                .deserialize_tuple_struct(name, len, visitor),
            _ => self.seq(visitor),
        }
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }
                .deserialize_unit_struct(name, visitor),
            _ => Err(Refused),
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        match self.f.arity {
            Arity::Single => Elem { r: self.r, s: self.s, base: &self.f.base }
                .deserialize_enum(name, variants, visitor),
            _ => Err(Refused),
        }
    }
}

/// The elements of an array.
struct Elems<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    base: &'r Base,
    n: usize,
    i: usize,
}

impl<'de> SeqAccess<'de> for Elems<'_, '_> {
    type Error = Refused;

    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> R<Option<T::Value>> {
        if self.i == self.n {
            return Ok(None);
        }
        self.i += 1;
        seed.deserialize(Elem { r: &mut *self.r, s: self.s, base: self.base }).map(Some)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.n - self.i)
    }
}

/// Map entries from values already built (a stamp, a target).
struct Entries<const N: usize> {
    entries: [(&'static str, Value); N],
    i: usize,
}

impl<'de, const N: usize> MapAccess<'de> for Entries<N> {
    type Error = Refused;

    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> R<Option<K::Value>> {
        match self.entries.get(self.i) {
            Some((k, _)) => seed.deserialize(Key(k)).map(Some),
            None => Ok(None),
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> R<V::Value> {
        let v = self.entries.get_mut(self.i).ok_or(Refused)?.1.take();
        self.i += 1;
        Ok(seed.deserialize(v)?)
    }
}

/// A value that is a map of built entries.
struct EntriesDe<const N: usize>(Entries<N>);

impl<'de, const N: usize> Deserializer<'de> for EntriesDe<N> {
    type Error = Refused;

    fn deserialize_any<V: Visitor<'de>>(mut self, visitor: V) -> R<V::Value> {
        let out = visitor.visit_map(&mut self.0)?;
        if self.0.i == N { Ok(out) } else { Err(Refused) }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        self.deserialize_any(visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        self.deserialize_any(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        visitor.visit_some(self)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        visitor.visit_unit()
    }

    refuse! {
        deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64
        deserialize_u128 deserialize_f32 deserialize_f64 deserialize_char deserialize_str
        deserialize_string deserialize_unit deserialize_identifier deserialize_seq
        deserialize_bytes deserialize_byte_buf
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(self, _: &'static str, _: V) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_tuple<V: Visitor<'de>>(self, _: usize, _: V) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: usize,
        _: V,
    ) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        _: V,
    ) -> R<V::Value> {
        Err(Refused)
    }
}

/// A reshaped message: a map of the view's keys.
struct ViewDe<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    v: &'r View,
}

impl<'de> Deserializer<'de> for ViewDe<'_, '_> {
    type Error = Refused;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        if self.s.types[self.v.ty].fields.is_empty() {
            self.r.take::<1>("padding byte of an empty message")?;
        }
        let mut map = ViewMap { r: self.r, s: self.s, v: self.v, op: 0, konst: 0, cur: None };
        let out = visitor.visit_map(&mut map)?;
        if map.op == map.v.ops.len() && map.konst == map.v.consts.len() && map.cur.is_none() {
            Ok(out)
        } else {
            Err(Refused)
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> R<V::Value> {
        self.deserialize_any(visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        self.deserialize_any(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        visitor.visit_some(self)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> R<V::Value> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        self.r.skip_element(self.s, &Base::Message(self.v.ty))?;
        visitor.visit_unit()
    }

    refuse! {
        deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64
        deserialize_u128 deserialize_f32 deserialize_f64 deserialize_char deserialize_str
        deserialize_string deserialize_unit deserialize_identifier deserialize_seq
        deserialize_bytes deserialize_byte_buf
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(self, _: &'static str, _: V) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_tuple<V: Visitor<'de>>(self, _: usize, _: V) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: usize,
        _: V,
    ) -> R<V::Value> {
        Err(Refused)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        _: V,
    ) -> R<V::Value> {
        Err(Refused)
    }
}

struct ViewMap<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    v: &'r View,
    /// Next op.
    op: usize,
    /// Next constant (after the ops).
    konst: usize,
    /// The source of the key just given.
    cur: Option<Cur<'r>>,
}

enum Cur<'r> {
    Src(&'r Src),
    Const(&'r Value),
}

impl<'de> MapAccess<'de> for ViewMap<'_, '_> {
    type Error = Refused;

    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> R<Option<K::Value>> {
        if self.cur.is_some() {
            return Err(Refused);
        }
        let v: &View = self.v;
        while let Some(op) = v.ops.get(self.op) {
            self.op += 1;
            match op {
                Op::Skip(f) => self.r.skip_field(self.s, f)?,
                Op::Emit(key, src) => {
                    self.cur = Some(Cur::Src(src));
                    return seed.deserialize(Key(key)).map(Some);
                }
            }
        }
        match v.consts.get(self.konst) {
            Some((key, c)) => {
                self.konst += 1;
                self.cur = Some(Cur::Const(c));
                seed.deserialize(Key(key)).map(Some)
            }
            None => Ok(None),
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> R<V::Value> {
        let (r, s) = (&mut *self.r, self.s);
        match self.cur.take().ok_or(Refused)? {
            Cur::Const(v) => Ok(seed.deserialize(v.clone())?),
            Cur::Src(Src::Pass(f)) => seed.deserialize(FieldDe { r, s, f }),
            Cur::Src(Src::Stamp(f)) => seed.deserialize(EntriesDe(stamp(r, s, f)?)),
            Cur::Src(Src::List(f, view)) => seed.deserialize(ListDe { r, s, f, view }),
            Cur::Src(Src::Targets(f, pt, xyz)) => {
                seed.deserialize(TargetsDe { r, s, f, pt: *pt, xyz: *xyz })
            }
        }
    }
}

/// `convert::header_stamp`: `sec` as `i64` clamped to `0 ..= u32::MAX`, `nanosec` as `u64`
/// at most `u32::MAX`; absent, negative or non-integer parts 0.
fn stamp(r: &mut Reader<'_>, s: &Schema, f: &Field) -> R<Entries<2>> {
    let (mut sec, mut nsec) = (Value::Null, Value::Null);
    match (&f.base, f.arity) {
        (Base::Message(m), Arity::Single) if !s.types[*m].fields.is_empty() => {
            for g in &s.types[*m].fields {
                let slot = match g.name.as_str() {
                    "sec" => &mut sec,
                    "nanosec" => &mut nsec,
                    _ => {
                        r.skip_field(s, g)?;
                        continue;
                    }
                };
                match (&g.base, g.arity) {
                    (Base::Primitive(p), Arity::Single) => *slot = r.primitive(*p)?,
                    _ => r.skip_field(s, g)?,
                }
            }
        }
        _ => r.skip_field(s, f)?,
    }
    let sec = sec.as_i64().unwrap_or(0).clamp(0, i64::from(u32::MAX));
    let nsec = nsec.as_u64().unwrap_or(0).min(u64::from(u32::MAX));
    Ok(Entries { entries: [("sec", Value::from(sec)), ("nsec", Value::from(nsec))], i: 0 })
}

/// Methods of an array value answered with its sequence (`read`).
macro_rules! array_value {
    ($($m:ident)*) => {$(
        fn $m<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            self.read(visitor)
        }
    )*};
}

macro_rules! array_common {
    () => {
        array_value! { deserialize_any deserialize_seq deserialize_bytes deserialize_byte_buf }

        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            _: &'static [&'static str],
            visitor: V,
        ) -> R<V::Value> {
            self.read(visitor)
        }

        fn deserialize_tuple<V: Visitor<'de>>(self, _: usize, visitor: V) -> R<V::Value> {
            self.read(visitor)
        }

        fn deserialize_tuple_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            _: usize,
            visitor: V,
        ) -> R<V::Value> {
            self.read(visitor)
        }

        fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            visitor.visit_some(self)
        }

        fn deserialize_newtype_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            visitor: V,
        ) -> R<V::Value> {
            visitor.visit_newtype_struct(self)
        }

        fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
            self.r.skip_field(self.s, self.f)?;
            visitor.visit_unit()
        }

        refuse! {
            deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
            deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64
            deserialize_u128 deserialize_f32 deserialize_f64 deserialize_char deserialize_str
            deserialize_string deserialize_unit deserialize_identifier deserialize_map
        }

        fn deserialize_unit_struct<V: Visitor<'de>>(self, _: &'static str, _: V) -> R<V::Value> {
            Err(Refused)
        }

        fn deserialize_enum<V: Visitor<'de>>(
            self,
            _: &'static str,
            _: &'static [&'static str],
            _: V,
        ) -> R<V::Value> {
            Err(Refused)
        }
    };
}

/// The element count of array field `f`, checked as the decoder checks it.
fn array_count(r: &mut Reader<'_>, s: &Schema, f: &Field) -> R<usize> {
    Ok(match f.arity {
        Arity::Single => return Err(Refused),
        Arity::Fixed(n) => {
            r.fixed_check(s, &f.base, n as usize)?;
            n as usize
        }
        Arity::Sequence(bound) => r.sequence_count(s, &f.base, bound)?,
    })
}

/// A list of reshaped messages (`TFMessage.transforms`).
struct ListDe<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    f: &'r Field,
    view: &'r View,
}

impl ListDe<'_, '_> {
    fn read<'de, V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        let n = array_count(self.r, self.s, self.f)?;
        let mut seq = ListSeq { r: self.r, s: self.s, view: self.view, n, i: 0 };
        let out = visitor.visit_seq(&mut seq)?;
        if seq.i == n { Ok(out) } else { Err(Refused) }
    }
}

impl<'de> Deserializer<'de> for ListDe<'_, '_> {
    type Error = Refused;
    array_common!();
}

struct ListSeq<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    view: &'r View,
    n: usize,
    i: usize,
}

impl<'de> SeqAccess<'de> for ListSeq<'_, '_> {
    type Error = Refused;

    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> R<Option<T::Value>> {
        if self.i == self.n {
            return Ok(None);
        }
        self.i += 1;
        seed.deserialize(ViewDe { r: &mut *self.r, s: self.s, v: self.view }).map(Some)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.n - self.i)
    }
}

/// `PoseArray.poses` as `uavtrack.Targets` entries (`convert::to_analyzer_json`).
struct TargetsDe<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    f: &'r Field,
    pt: usize,
    xyz: [usize; 3],
}

impl TargetsDe<'_, '_> {
    fn read<'de, V: Visitor<'de>>(self, visitor: V) -> R<V::Value> {
        let n = array_count(self.r, self.s, self.f)?;
        let Base::Message(pose) = self.f.base else { return Err(Refused) };
        let mut seq = TargetSeq { r: self.r, s: self.s, pose, pt: self.pt, xyz: self.xyz, n, i: 0 };
        let out = visitor.visit_seq(&mut seq)?;
        if seq.i == n { Ok(out) } else { Err(Refused) }
    }
}

impl<'de> Deserializer<'de> for TargetsDe<'_, '_> {
    type Error = Refused;
    array_common!();
}

struct TargetSeq<'r, 'a> {
    r: &'r mut Reader<'a>,
    s: &'r Schema,
    pose: usize,
    pt: usize,
    xyz: [usize; 3],
    n: usize,
    i: usize,
}

impl TargetSeq<'_, '_> {
    /// One pose read: the position's coordinates (`None`: not finite), the rest skipped.
    fn pose(&mut self) -> R<[Option<f64>; 3]> {
        let s = self.s;
        let mut c = [None; 3];
        for (j, f) in s.types[self.pose].fields.iter().enumerate() {
            if j != self.pt {
                self.r.skip_field(s, f)?;
                continue;
            }
            let Base::Message(point) = f.base else { return Err(Refused) };
            for (k, g) in s.types[point].fields.iter().enumerate() {
                match (self.xyz.iter().position(|&x| x == k), &g.base) {
                    (Some(axis), Base::Primitive(p)) => c[axis] = self.r.primitive(*p)?.as_f64(),
                    _ => self.r.skip_field(s, g)?,
                }
            }
        }
        Ok(c)
    }
}

impl<'de> SeqAccess<'de> for TargetSeq<'_, '_> {
    type Error = Refused;

    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> R<Option<T::Value>> {
        if self.i == self.n {
            return Ok(None);
        }
        let id = self.i;
        self.i += 1;
        let [x, y, z] = self.pose()?;
        let valid = x.is_some() && y.is_some() && z.is_some();
        let entries = [
            ("id", Value::from(id)),
            ("kind", Value::String("other".into())),
            ("valid", Value::Bool(valid)),
            ("x_m", Value::from(x.unwrap_or(0.0))),
            ("y_m", Value::from(y.unwrap_or(0.0))),
            ("z_m", Value::from(z.unwrap_or(0.0))),
        ];
        seed.deserialize(EntriesDe(Entries { entries, i: 0 })).map(Some)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.n - self.i)
    }
}
