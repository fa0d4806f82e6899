//! `uavtrack convert flight.ulg --out flight.mcap`: a ULog file as an MCAP that Foxglove
//! opens, written in one streaming pass.
//!
//! - `/px4/pose` (`foxglove.PoseInFrame`, frame `ned`) and `/tf` (`foxglove.FrameTransforms`,
//!   `ned` → `vehicle`): the vehicle pose of [`super::pose`] (the pairing `analyze` uses), at
//!   each position time; x north, y east, z down, m; attitude body FRD → NED.
//! - `/ulog/<topic>/<multi_id>`: every data message of every topic instance as JSON (schema
//!   `px4.<topic>`, a JSON schema derived from the ULog format: arrays as arrays, `char[n]` as
//!   strings, nested types as objects, padding left out); messages without a `timestamp`
//!   field are not written (counted).
//! - `/px4/log` (`foxglove.Log`): the logged text messages (tagged ones named `tag N`).
//! - Metadata records `ulog_header`, `ulog_info`, `ulog_multi_info`, `ulog_parameters`,
//!   `ulog_default_parameters`, `ulog_parameter_changes`, `ulog_conversion`.
//!
//! Log time of every message = its ULog timestamp × 1000 (ns), samples from before the
//! header timestamp placed at it ([`super::log_time_of_us`]). The output depends only on the
//! input's bytes (no path, no clock; zstd on the calling thread).

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use crate::format::{
    FrameTransform, FrameTransforms, Log, Message, Pose, PoseInFrame, Quaternion, Timestamp,
    Vector3, schema_json,
};

use super::pose::PairingQueue;
use super::{Event, UlogError, UlogReader, log_time_ns, log_time_of_us};

/// Topic of the vehicle pose.
pub const POSE_TOPIC: &str = "/px4/pose";
/// Topic of the transforms.
pub const TF_TOPIC: &str = "/tf";
/// Topic of the logged text.
pub const LOG_TOPIC: &str = "/px4/log";
/// World frame of the pose (NED at the local origin).
pub const WORLD_FRAME: &str = "ned";
/// Vehicle frame in `/tf` (body FRD).
pub const VEHICLE_FRAME: &str = "vehicle";

/// What went wrong writing.
#[derive(Debug, thiserror::Error)]
pub enum ConvertError {
    /// The MCAP writer failed.
    #[error("writing MCAP: {0}")]
    Write(#[from] mcap::McapError),
    /// An output write failed.
    #[error("writing MCAP: {0}")]
    Io(#[from] std::io::Error),
}

/// What a conversion wrote.
#[derive(Debug, Clone, Default)]
pub struct ConvertSummary {
    /// Messages written.
    pub messages: u64,
    /// Topic channels (`/ulog/...`).
    pub topic_channels: usize,
    /// Poses written.
    pub poses: u64,
    /// Logged text messages written.
    pub texts: u64,
    /// Data messages not written: no `timestamp` field, or one beyond u64 nanoseconds.
    pub without_time: u64,
    /// Where the ULog reading stopped early (the MCAP holds what came before).
    pub read_error: Option<String>,
}

/// Foxglove log level of a ULog level byte.
fn foxglove_level(level: u8) -> u8 {
    match level {
        b'0'..=b'2' => 5,
        b'3' => 4,
        b'4' => 3,
        b'5' | b'6' => 2,
        b'7' => 1,
        _ => 0,
    }
}

struct Out<W: Write + Seek> {
    w: mcap::Writer<W>,
    seq: BTreeMap<u16, u32>,
    messages: u64,
}

impl<W: Write + Seek> Out<W> {
    fn add<T: Message>(&mut self, topic: &str) -> Result<u16, ConvertError> {
        let s = self.w.add_schema(T::SCHEMA_NAME, "jsonschema", schema_json::<T>().as_bytes())?;
        Ok(self.w.add_channel(s, topic, "json", &BTreeMap::new())?)
    }

    fn write(&mut self, ch: u16, t_ns: u64, data: &[u8]) -> Result<(), ConvertError> {
        let seq = self.seq.entry(ch).or_default();
        let header = mcap::records::MessageHeader {
            channel_id: ch,
            sequence: *seq,
            log_time: t_ns,
            publish_time: t_ns,
        };
        *seq = seq.wrapping_add(1);
        self.w.write_to_known_channel(&header, data)?;
        self.messages += 1;
        Ok(())
    }
}

fn to_vec<T: serde::Serialize>(v: &T) -> Vec<u8> {
    serde_json::to_vec(v).unwrap_or_default()
}

/// Converts the data section of `r` (opened, definitions read) into an MCAP on `out`;
/// `instance`: the topic instance of the pose.
///
/// # Errors
/// Writing fails. A damaged ULog data section is not an error: the MCAP holds what was read
/// before it, and [`ConvertSummary::read_error`] says where reading stopped.
#[allow(clippy::too_many_lines)]
pub fn convert<W: Write + Seek>(
    mut r: UlogReader,
    out: W,
    instance: u8,
) -> Result<(W, ConvertSummary), ConvertError> {
    let w = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .compression_threads(0)
        .use_chunks(true)
        .profile("")
        .create(out)?;
    let mut o = Out { w, seq: BTreeMap::new(), messages: 0 };
    let pose_ch = o.add::<PoseInFrame>(POSE_TOPIC)?;
    let tf_ch = o.add::<FrameTransforms>(TF_TOPIC)?;
    let log_ch = o.add::<Log>(LOG_TOPIC)?;
    let mut sum = ConvertSummary::default();
    // (name, multi_id, schema text) → channel.
    let mut channels: BTreeMap<(String, u8, String), u16> = BTreeMap::new();
    let mut by_msg_id: BTreeMap<u16, u16> = BTreeMap::new();
    let mut pairing = PairingQueue::new(instance);
    let mut poses = Vec::new();
    let mut changes: BTreeMap<String, String> = BTreeMap::new();
    let header = r.header_timestamp_us;
    let mut last_ts = header;
    let (mut dropouts, mut dropout_ms) = (0u64, 0u64);
    while let Some(e) = r.next_event() {
        let e = match e {
            Ok(e) => e,
            Err(e) => {
                sum.read_error = Some(match e {
                    UlogError::Corrupt { offset, what, .. } => format!("at byte {offset}: {what}"),
                    other => other.to_string(),
                });
                break;
            }
        };
        pairing.accept(&e, &mut poses);
        match &e {
            Event::Subscribed(sub) => {
                let schema = serde_json::to_string(&sub.layout.json_schema()).unwrap_or_default();
                let key = (sub.name.clone(), sub.multi_id, schema);
                let ch = match channels.get(&key) {
                    Some(c) => *c,
                    None => {
                        let s = o.w.add_schema(
                            &format!("px4.{}", sub.name),
                            "jsonschema",
                            key.2.as_bytes(),
                        )?;
                        let meta = BTreeMap::from([
                            ("ulog_topic".to_string(), sub.name.clone()),
                            ("ulog_multi_id".to_string(), sub.multi_id.to_string()),
                        ]);
                        let c = o.w.add_channel(
                            s,
                            &format!("/ulog/{}/{}", sub.name, sub.multi_id),
                            "json",
                            &meta,
                        )?;
                        channels.insert(key, c);
                        c
                    }
                };
                by_msg_id.insert(sub.msg_id, ch);
            }
            Event::Data { sub, data, .. } => {
                let ts = log_time_ns(header, &e);
                match (ts, by_msg_id.get(&sub.msg_id)) {
                    (Some(t), Some(&ch)) => {
                        last_ts = last_ts.max(t / 1000);
                        o.write(ch, t, &to_vec(&sub.layout.json(data)))?;
                    }
                    _ => sum.without_time += 1,
                }
            }
            Event::Text { level, tag, text, .. } => {
                if let Some(t) = log_time_ns(header, &e) {
                    let msg = Log {
                        timestamp: Timestamp::from_nanos(t),
                        level: foxglove_level(*level),
                        message: text.clone(),
                        name: tag.map_or_else(|| "px4".to_string(), |g| format!("tag {g}")),
                        file: String::new(),
                        line: 0,
                    };
                    o.write(log_ch, t, &to_vec(&msg))?;
                    sum.texts += 1;
                }
            }
            Event::Parameter(name, value) => {
                changes.insert(
                    format!("{:06}", changes.len()),
                    format!("{name}={} at {last_ts} us", value.text()),
                );
            }
            Event::Dropout(ms) => {
                dropouts += 1;
                dropout_ms += u64::from(*ms);
            }
            _ => {}
        }
        for (t_us, p) in poses.drain(..) {
            let Some(t) = log_time_of_us(header, t_us) else { continue };
            let stamp = Timestamp::from_nanos(t);
            let orientation = Quaternion { x: p.q.x, y: p.q.y, z: p.q.z, w: p.q.w };
            let position = Vector3 { x: p.p[0], y: p.p[1], z: p.p[2] };
            let pose = PoseInFrame {
                timestamp: stamp,
                frame_id: WORLD_FRAME.into(),
                pose: Pose { position, orientation },
            };
            o.write(pose_ch, t, &to_vec(&pose))?;
            let tf = FrameTransforms {
                transforms: vec![FrameTransform {
                    timestamp: stamp,
                    parent_frame_id: WORLD_FRAME.into(),
                    child_frame_id: VEHICLE_FRAME.into(),
                    translation: position,
                    rotation: orientation,
                }],
            };
            o.write(tf_ch, t, &to_vec(&tf))?;
            sum.poses += 1;
        }
    }
    pairing.finish();
    let meta = |name: &str, m: BTreeMap<String, String>| mcap::records::Metadata {
        name: name.to_string(),
        metadata: m,
    };
    let f = &r.flags;
    o.w.write_metadata(&meta(
        "ulog_header",
        BTreeMap::from([
            ("version".into(), r.version.to_string()),
            ("header_timestamp_us".into(), r.header_timestamp_us.to_string()),
            ("compat_flags".into(), format!("{:02x?}", f.compat)),
            ("incompat_flags".into(), format!("{:02x?}", f.incompat)),
            ("appended_offsets".into(), format!("{:?}", f.appended_offsets)),
        ]),
    ))?;
    o.w.write_metadata(&meta(
        "ulog_info",
        r.info.iter().map(|(k, (_, v))| (k.clone(), v.text())).collect(),
    ))?;
    let mut multi = BTreeMap::new();
    for (k, lists) in &r.multi_info {
        for (i, l) in lists.iter().enumerate() {
            multi.insert(
                format!("{k}[{i}]"),
                l.iter().map(super::Value::text).collect::<Vec<_>>().join(""),
            );
        }
    }
    o.w.write_metadata(&meta("ulog_multi_info", multi))?;
    o.w.write_metadata(&meta(
        "ulog_parameters",
        r.parameters.iter().map(|(k, v)| (k.clone(), v.text())).collect(),
    ))?;
    o.w.write_metadata(&meta(
        "ulog_default_parameters",
        r.default_parameters
            .iter()
            .map(|(k, v)| {
                let s: Vec<String> =
                    v.iter().map(|(bits, v)| format!("types {bits:#04x}: {}", v.text())).collect();
                (k.clone(), s.join("; "))
            })
            .collect(),
    ))?;
    o.w.write_metadata(&meta("ulog_parameter_changes", changes))?;
    let d = pairing.dropped;
    o.w.write_metadata(&meta(
        "ulog_conversion",
        BTreeMap::from([
            ("poses".into(), sum.poses.to_string()),
            ("pose_instance".into(), instance.to_string()),
            (
                "positions_without_attitude".into(),
                (d.before_attitude + d.after_attitude).to_string(),
            ),
            ("samples_out_of_order".into(), d.out_of_order.to_string()),
            ("data_messages_without_time".into(), sum.without_time.to_string()),
            ("dropouts".into(), dropouts.to_string()),
            ("dropout_total_ms".into(), dropout_ms.to_string()),
            ("read_error".into(), sum.read_error.clone().unwrap_or_default()),
        ]),
    ))?;
    o.w.finish()?;
    sum.messages = o.messages;
    sum.topic_channels = channels.len();
    let mut w = o.w.into_inner();
    w.flush()?;
    Ok((w, sum))
}
