//! Decoding messages into the [`crate::format`] types, whatever tool wrote them.
//!
//! - `json` messages (any schema encoding: the project's `jsonschema`, Foxglove's JSON
//!   channels) are deserialized directly; the Foxglove types default missing fields.
//! - `protobuf` messages are decoded dynamically with the channel's embedded
//!   `FileDescriptorSet` (prost-reflect) and mapped field by field onto the same types:
//!   `google.protobuf.Timestamp`/`Duration` (`seconds`, `nanos`) become `{sec, nsec}`, enums
//!   their numbers, bytes fields are dropped (no analyzed type uses them).
//! - `cdr` messages with a `ros2msg` schema (ROS 2 bags) are deserialized straight into the
//!   same types by a plan compiled per channel ([`crate::ros2::de`]), which reshapes the
//!   common ROS 2 types as [`crate::ros2::convert`] does; a message it refuses (every error)
//!   is decoded dynamically into JSON and reshaped (the reference, whose error is reported).
//! - Anything else (`ros2idl` schemas, `ros1`, `cbor`, unknown) is [`Decoder::Undecodable`]
//!   with the reason: named, never a crash.
//!
//! [`Decoder::decode_value`] gives any decodable message as JSON, as its schema names the
//! fields (for `uavtrack dump`).

use prost_reflect::{DescriptorPool, DynamicMessage, MessageDescriptor, ReflectMessage, Value};
use serde::de::DeserializeOwned;

use crate::read::ChannelInfo;
use crate::ros2::{CdrError, Ros2Decoder};

/// Why a message could not be decoded.
#[derive(Debug, thiserror::Error)]
pub enum DecodeError {
    /// The channel's encoding is not supported.
    #[error("topic {topic}: {reason}")]
    Undecodable {
        /// Topic.
        topic: String,
        /// Why.
        reason: String,
    },
    /// The message bytes do not match the schema or the expected type.
    #[error("topic {topic}: message does not decode as {expected}: {reason}")]
    Malformed {
        /// Topic.
        topic: String,
        /// The type the analyzer expected.
        expected: &'static str,
        /// Why.
        reason: String,
    },
    /// A CDR message that does not match its schema (offset and field in `source`).
    #[error("topic {topic}: {source}")]
    Cdr {
        /// Topic.
        topic: String,
        /// Where and what.
        source: CdrError,
    },
}

/// How one channel's messages are decoded.
#[derive(Debug, Clone)]
pub enum Decoder {
    /// JSON text.
    Json,
    /// Protobuf with this message descriptor (from the embedded schema).
    Protobuf(MessageDescriptor),
    /// ROS 2 CDR with its parsed `ros2msg` schema.
    Ros2(Ros2Decoder),
    /// Not decodable, with the reason.
    Undecodable(String),
}

impl Decoder {
    /// The decoder for a channel (never fails: unsupported channels get
    /// [`Decoder::Undecodable`]).
    #[must_use]
    pub fn for_channel(ch: &ChannelInfo) -> Self {
        match ch.message_encoding.as_str() {
            "json" => Self::Json,
            "protobuf" => {
                if ch.schema_encoding != "protobuf" {
                    return Self::Undecodable(format!(
                        "protobuf messages need a protobuf schema, the channel's is `{}`",
                        ch.schema_encoding
                    ));
                }
                match DescriptorPool::decode(&ch.schema_data[..]) {
                    Ok(pool) => match pool.get_message_by_name(&ch.schema_name) {
                        Some(d) => Self::Protobuf(d),
                        None => Self::Undecodable(format!(
                            "the embedded FileDescriptorSet has no message `{}`",
                            ch.schema_name
                        )),
                    },
                    Err(e) => {
                        Self::Undecodable(format!("embedded FileDescriptorSet unreadable: {e}"))
                    }
                }
            }
            "cdr" => Ros2Decoder::for_channel(ch).map_or_else(Self::Undecodable, Self::Ros2),
            other => Self::Undecodable(format!(
                "message encoding `{other}` (schema `{}`, {}) is not supported; the analyzer decodes json, protobuf and cdr (ROS 2)",
                ch.schema_name,
                if ch.schema_encoding.is_empty() { "no schema" } else { &ch.schema_encoding },
            )),
        }
    }

    /// Short name: `json`, `protobuf`, `ros2` or `undecodable`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Json => "json",
            Self::Protobuf(_) => "protobuf",
            Self::Ros2(_) => "ros2",
            Self::Undecodable(_) => "undecodable",
        }
    }

    /// Decodes one message of `topic` as `T`.
    ///
    /// # Errors
    /// Undecodable channel, or bytes that do not match.
    pub fn decode<T: DeserializeOwned>(&self, topic: &str, data: &[u8]) -> Result<T, DecodeError> {
        let malformed = |reason: String| DecodeError::Malformed {
            topic: topic.to_string(),
            expected: std::any::type_name::<T>().rsplit("::").next().unwrap_or("message"),
            reason,
        };
        match self {
            Self::Json => serde_json::from_slice(data).map_err(|e| malformed(e.to_string())),
            Self::Protobuf(desc) => {
                let msg = DynamicMessage::decode(desc.clone(), data)
                    .map_err(|e| malformed(e.to_string()))?;
                serde_json::from_value(message_to_json(&msg)).map_err(|e| malformed(e.to_string()))
            }
            Self::Ros2(dec) => match dec.decode_fast(data) {
                Ok(v) => Ok(v),
                // Refused (an error, or a shape the plan leaves to it): the reference decides,
                // so values and error texts are the JSON path's.
                Err(_) => self.decode_reference(topic, data),
            },
            Self::Undecodable(reason) => {
                Err(DecodeError::Undecodable { topic: topic.to_string(), reason: reason.clone() })
            }
        }
    }

    /// [`Decoder::decode`] without the ROS 2 fast path: CDR decoded into JSON, reshaped
    /// ([`crate::ros2::convert`]) and deserialized. The reference that the fast path equals
    /// (the tests compare them); the same as [`Decoder::decode`] for the other encodings.
    ///
    /// # Errors
    /// Undecodable channel, or bytes that do not match.
    pub fn decode_reference<T: DeserializeOwned>(
        &self,
        topic: &str,
        data: &[u8],
    ) -> Result<T, DecodeError> {
        let Self::Ros2(dec) = self else { return self.decode(topic, data) };
        let v = dec
            .decode_for_analysis(data)
            .map_err(|source| DecodeError::Cdr { topic: topic.to_string(), source })?;
        serde_json::from_value(v).map_err(|e| DecodeError::Malformed {
            topic: topic.to_string(),
            expected: std::any::type_name::<T>().rsplit("::").next().unwrap_or("message"),
            reason: e.to_string(),
        })
    }

    /// Decodes one message of `topic` as JSON with the field names of its own schema (JSON
    /// text parsed; protobuf as [`Decoder::decode`] reads it; ROS 2 as defined, not reshaped).
    ///
    /// # Errors
    /// Undecodable channel, or bytes that do not match.
    pub fn decode_value(&self, topic: &str, data: &[u8]) -> Result<serde_json::Value, DecodeError> {
        let malformed = |reason: String| DecodeError::Malformed {
            topic: topic.to_string(),
            expected: "its schema",
            reason,
        };
        match self {
            Self::Json => serde_json::from_slice(data).map_err(|e| malformed(e.to_string())),
            Self::Protobuf(desc) => DynamicMessage::decode(desc.clone(), data)
                .map(|m| message_to_json(&m))
                .map_err(|e| malformed(e.to_string())),
            Self::Ros2(dec) => dec
                .decode_raw(data)
                .map_err(|source| DecodeError::Cdr { topic: topic.to_string(), source }),
            Self::Undecodable(reason) => {
                Err(DecodeError::Undecodable { topic: topic.to_string(), reason: reason.clone() })
            }
        }
    }

    /// The field layout of a ROS 2 channel (`(path, type)`, see
    /// [`crate::ros2::Schema::layout`]); `None` for other decoders.
    #[must_use]
    pub fn layout(&self) -> Option<Vec<(String, String)>> {
        match self {
            Self::Ros2(d) => Some(d.schema.layout(LAYOUT_MAX_FIELDS)),
            _ => None,
        }
    }
}

/// Most fields listed in a channel's layout (`info`).
pub const LAYOUT_MAX_FIELDS: usize = 1000;

/// A protobuf message as the JSON the Foxglove JSON encoding would give.
fn message_to_json(msg: &DynamicMessage) -> serde_json::Value {
    let desc = msg.descriptor();
    let name = desc.full_name();
    if name == "google.protobuf.Timestamp" || name == "google.protobuf.Duration" {
        let get = |f: &str| {
            desc.get_field_by_name(f).map_or(0, |fd| match &*msg.get_field(&fd) {
                Value::I64(v) => *v,
                Value::I32(v) => i64::from(*v),
                _ => 0,
            })
        };
        return serde_json::json!({ "sec": get("seconds"), "nsec": get("nanos") });
    }
    let mut out = serde_json::Map::new();
    for fd in desc.fields() {
        let v = msg.get_field(&fd);
        if let Some(j) = value_to_json(&v) {
            out.insert(fd.name().to_string(), j);
        }
    }
    serde_json::Value::Object(out)
}

fn value_to_json(v: &Value) -> Option<serde_json::Value> {
    use serde_json::Value as J;
    Some(match v {
        Value::Bool(b) => J::Bool(*b),
        Value::I32(x) => J::from(*x),
        Value::I64(x) => J::from(*x),
        Value::U32(x) => J::from(*x),
        Value::U64(x) => J::from(*x),
        Value::F32(x) => serde_json::Number::from_f64(f64::from(*x)).map_or(J::Null, J::Number),
        Value::F64(x) => serde_json::Number::from_f64(*x).map_or(J::Null, J::Number),
        Value::String(s) => J::String(s.clone()),
        Value::Bytes(_) => return None,
        Value::EnumNumber(n) => J::from(*n),
        Value::Message(m) => message_to_json(m),
        Value::List(items) => J::Array(items.iter().filter_map(value_to_json).collect()),
        Value::Map(m) => J::Object(
            m.iter()
                .filter_map(|(k, v)| {
                    let key = match k {
                        prost_reflect::MapKey::Bool(b) => b.to_string(),
                        prost_reflect::MapKey::I32(x) => x.to_string(),
                        prost_reflect::MapKey::I64(x) => x.to_string(),
                        prost_reflect::MapKey::U32(x) => x.to_string(),
                        prost_reflect::MapKey::U64(x) => x.to_string(),
                        prost_reflect::MapKey::String(s) => s.clone(),
                    };
                    value_to_json(v).map(|j| (key, j))
                })
                .collect(),
        ),
    })
}
