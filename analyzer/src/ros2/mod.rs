//! ROS 2 messages in MCAP (rosbag2's storage): the `ros2msg` schema text parsed
//! ([`schema`]), CDR decoded against it into JSON ([`cdr`]), and the common message types
//! reshaped into the analyzer's inputs ([`convert`]), with automatic topic choices
//! ([`auto`]). Analysis reads the common types without the JSON tree: CDR deserialized
//! straight into the input types by a per-channel plan ([`de`]), equal to the JSON path. `ros2idl` schemas are not parsed
//! (named as undecodable).

pub mod auto;
pub mod cdr;
pub mod convert;
pub mod de;
pub mod schema;

use std::sync::Arc;

use crate::read::{ChannelInfo, printable};

pub use cdr::CdrError;
pub use schema::{Schema, SchemaError};

/// The decoder of one `cdr` channel: its parsed schema.
#[derive(Debug, Clone)]
pub struct Ros2Decoder {
    /// The schema name (`geometry_msgs/msg/PoseStamped`).
    pub schema_name: String,
    /// The parsed schema.
    pub schema: Arc<Schema>,
    /// The fast path's plan for analysis ([`de`]).
    pub plan: Arc<de::Plan>,
}

impl Ros2Decoder {
    /// The decoder of a `cdr` channel, or why there is none.
    ///
    /// # Errors
    /// A schema encoding other than `ros2msg`, text that is not UTF-8, a schema error.
    pub fn for_channel(ch: &ChannelInfo) -> Result<Self, String> {
        match ch.schema_encoding.as_str() {
            "ros2msg" => {}
            "ros2idl" => {
                return Err(format!(
                    "schema `{}` is `ros2idl` (OMG IDL), which the analyzer does not parse; it reads `ros2msg` schemas",
                    ch.schema_name
                ));
            }
            "" => return Err("cdr messages without a schema cannot be decoded".into()),
            other => {
                return Err(format!(
                    "cdr messages need a `ros2msg` schema, the channel's is `{other}`"
                ));
            }
        }
        let text = std::str::from_utf8(&ch.schema_data).map_err(|e| {
            printable(&format!("schema `{}` is not UTF-8 text: {e}", ch.schema_name))
        })?;
        // The error quotes the schema text: control characters escaped.
        let schema =
            Schema::parse_ros2msg(&ch.schema_name, text).map_err(|e| printable(&e.to_string()))?;
        let plan = de::Plan::compile(&ch.schema_name, &schema);
        Ok(Self {
            schema_name: ch.schema_name.clone(),
            schema: Arc::new(schema),
            plan: Arc::new(plan),
        })
    }

    /// One message as decoded (field names of the definition).
    ///
    /// # Errors
    /// See [`cdr::decode`].
    pub fn decode_raw(&self, data: &[u8]) -> Result<serde_json::Value, CdrError> {
        cdr::decode(&self.schema, data)
    }

    /// One message as `T` by the fast path ([`de`]): the value the JSON path
    /// ([`Self::decode_for_analysis`], then `serde_json::from_value`) gives, or
    /// [`de::Refused`] when that path must decide (every error included).
    ///
    /// # Errors
    /// [`de::Refused`].
    pub fn decode_fast<T: serde::de::DeserializeOwned>(
        &self,
        data: &[u8],
    ) -> Result<T, de::Refused> {
        de::deserialize(&self.schema, &self.plan, data)
    }

    /// One message in the shape of the analyzer's inputs ([`convert`]).
    ///
    /// # Errors
    /// See [`cdr::decode`].
    pub fn decode_for_analysis(&self, data: &[u8]) -> Result<serde_json::Value, CdrError> {
        Ok(convert::to_analyzer_json(&self.schema_name, self.decode_raw(data)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decode::Decoder;

    fn channel(schema_encoding: &str, text: &str) -> ChannelInfo {
        ChannelInfo {
            id: 1,
            topic: "/chatter".into(),
            message_encoding: "cdr".into(),
            schema_name: "std_msgs/msg/String".into(),
            schema_encoding: schema_encoding.into(),
            schema_data: Arc::from(text.as_bytes()),
            metadata: std::collections::BTreeMap::new(),
        }
    }

    #[test]
    fn ros2idl_and_broken_schemas_are_named_undecodable() {
        let Decoder::Undecodable(r) =
            Decoder::for_channel(&channel("ros2idl", "module std_msgs { };"))
        else {
            panic!("ros2idl decoded")
        };
        assert!(r.contains("ros2idl"), "{r}");
        let Decoder::Undecodable(r) = Decoder::for_channel(&channel("ros2msg", "strin\u{1} data"))
        else {
            panic!("a bad schema decoded")
        };
        assert!(r.contains("line 1") && r.contains("\\u{1}"), "{r}");
    }

    #[test]
    fn a_message_error_names_topic_offset_and_field() {
        let d = Decoder::for_channel(&channel("ros2msg", "string data\n"));
        let mut bytes = vec![0, 1, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF];
        bytes.extend_from_slice(&[0; 12]);
        let e = d.decode_value("/chatter", &bytes).unwrap_err();
        assert_eq!(
            e.to_string(),
            "topic /chatter: CDR: at byte 4 in field data: string length 4294967295 exceeds the 12 bytes left"
        );
        let ok = [0, 1, 0, 0, 3, 0, 0, 0, b'h', b'i', 0];
        assert_eq!(d.decode_value("/chatter", &ok).unwrap(), serde_json::json!({"data": "hi"}));
    }
}
