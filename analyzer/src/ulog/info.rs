//! `uavtrack info flight.ulg`: what a ULog file contains, in one pass over the data section —
//! header, topics (name, instance, message count, rate, field names and types), parameters,
//! info, logged text, dropouts. Memory: the definitions and the per-topic counters; logged
//! text is kept up to [`MAX_TEXT_MESSAGES`] (all are counted).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use super::{Event, Flags, UlogError, UlogReader, Value};

/// Logged text messages kept for the report, at most (the rest are counted only).
pub const MAX_TEXT_MESSAGES: usize = 100_000;
/// Topic instances listed, at most (a subscription repeated with the same msg_id, name and
/// instance is listed once).
pub const MAX_TOPICS: usize = 65_536;

/// One field of a topic (flattened as `q[0]`, `a.b`; padding left out).
#[derive(Debug, Clone, Serialize)]
pub struct FieldInfo {
    /// Name.
    pub name: String,
    /// ULog type (`float`, `uint64_t`, …).
    #[serde(rename = "type")]
    pub type_name: String,
}

/// One subscribed topic instance.
#[derive(Debug, Clone, Serialize)]
pub struct TopicInfo {
    /// Topic name.
    pub name: String,
    /// Instance.
    pub multi_id: u8,
    /// Message id in the file.
    pub msg_id: u16,
    /// Data messages.
    pub message_count: u64,
    /// Messages per second over the file's time span (`null` without a span).
    pub rate_hz: Option<f64>,
    /// First and last `timestamp`, µs.
    pub first_timestamp_us: Option<u64>,
    /// Last `timestamp`, µs.
    pub last_timestamp_us: Option<u64>,
    /// Message size, bytes (with every field).
    pub size_bytes: usize,
    /// Fields.
    pub fields: Vec<FieldInfo>,
}

/// A logged text message.
#[derive(Debug, Clone, Serialize)]
pub struct TextInfo {
    /// Time, µs.
    pub timestamp_us: u64,
    /// Level name (`INFO`, `WARNING`, …).
    pub level: String,
    /// Tag of a tagged message.
    pub tag: Option<u16>,
    /// The text (as logged; the text form escapes control characters).
    pub text: String,
}

/// A parameter change in flight.
#[derive(Debug, Clone, Serialize)]
pub struct ParameterChange {
    /// The latest data timestamp before it, µs.
    pub timestamp_us: u64,
    /// Name.
    pub name: String,
    /// New value.
    pub value: serde_json::Value,
}

/// What a ULog file contains (`uavtrack info --json`).
#[derive(Debug, Clone, Serialize)]
pub struct UlogInfo {
    /// The file.
    pub file: String,
    /// Always `ulog`.
    pub format: &'static str,
    /// Size, bytes.
    pub size_bytes: u64,
    /// ULog version (header).
    pub version: u8,
    /// Header timestamp, µs.
    pub header_timestamp_us: u64,
    /// Flag bits.
    pub flags: Flags,
    /// Offset of the data section.
    pub data_offset: u64,
    /// Data messages read.
    pub message_count: u64,
    /// Earliest message time (data `timestamp`, logged text; a time before the header
    /// timestamp counts as the header timestamp), µs.
    pub start_us: Option<u64>,
    /// Latest message time, µs.
    pub end_us: Option<u64>,
    /// `end − start`, s.
    pub duration_s: Option<f64>,
    /// Topics, by (name, instance, msg_id).
    pub topics: Vec<TopicInfo>,
    /// Number of initial parameters.
    pub parameter_count: usize,
    /// Initial parameters.
    pub parameters: BTreeMap<String, serde_json::Value>,
    /// Parameter changes in flight.
    pub changed_parameters: Vec<ParameterChange>,
    /// Default parameters (name → list of `{types, value}`).
    pub default_parameter_count: usize,
    /// Info messages: key → value.
    pub info: BTreeMap<String, serde_json::Value>,
    /// Multi-info: key → lists of values.
    pub multi_info: BTreeMap<String, Vec<Vec<serde_json::Value>>>,
    /// Logged text messages (`L` and `C`).
    pub logged_message_count: u64,
    /// Tagged ones among them (`C`).
    pub tagged_logged_message_count: u64,
    /// The logged text (at most [`MAX_TEXT_MESSAGES`]).
    pub logged_messages: Vec<TextInfo>,
    /// Dropouts.
    pub dropout_count: u64,
    /// Their total duration, ms.
    pub dropout_total_ms: u64,
    /// Sync messages.
    pub sync_count: u64,
    /// Messages of an unknown type (skipped).
    pub unknown_message_count: u64,
    /// Where reading stopped early, or `null`.
    pub read_error: Option<String>,
}

/// The level name of a ULog log level byte.
#[must_use]
pub fn level_name(level: u8) -> &'static str {
    match level {
        b'0' => "EMERGENCY",
        b'1' => "ALERT",
        b'2' => "CRITICAL",
        b'3' => "ERROR",
        b'4' => "WARNING",
        b'5' => "NOTICE",
        b'6' => "INFO",
        b'7' => "DEBUG",
        _ => "UNKNOWN",
    }
}

/// Reads a ULog file through.
///
/// # Errors
/// The file cannot be opened, is not ULog, or its definitions are damaged (a damaged data
/// section is `read_error`).
#[allow(clippy::too_many_lines)]
pub fn ulog_info(path: &Path) -> Result<UlogInfo, UlogError> {
    let mut r = UlogReader::open(path)?;
    let mut topics: BTreeMap<u16, Vec<TopicInfo>> = BTreeMap::new();
    let mut changed = Vec::new();
    let mut texts = Vec::new();
    let (
        mut n_text,
        mut n_tagged,
        mut n_data,
        mut dropouts,
        mut dropout_ms,
        mut syncs,
        mut unknown,
    ) = (0u64, 0u64, 0u64, 0u64, 0u64, 0u64, 0u64);
    let (mut start, mut end): (Option<u64>, Option<u64>) = (None, None);
    let mut last_ts = r.header_timestamp_us;
    let mut read_error = None;
    let header = r.header_timestamp_us;
    let mut n_topics = 0usize;
    while let Some(e) = r.next_event() {
        let e = match e {
            Ok(e) => e,
            Err(e) => {
                read_error = Some(e.to_string());
                break;
            }
        };
        let mut seen = |t: u64| {
            let t = t.max(header);
            start = Some(start.map_or(t, |s| s.min(t)));
            end = Some(end.map_or(t, |s| s.max(t)));
        };
        match e {
            Event::Subscribed(sub) => {
                let list = topics.entry(sub.msg_id).or_default();
                if list.last().is_some_and(|t| t.name == sub.name && t.multi_id == sub.multi_id)
                    || n_topics >= MAX_TOPICS
                {
                    continue;
                }
                n_topics += 1;
                let fields = sub
                    .layout
                    .flat()
                    .into_iter()
                    .map(|f| FieldInfo { name: f.name, type_name: f.prim.name().to_string() })
                    .collect();
                list.push(TopicInfo {
                    name: sub.name.clone(),
                    multi_id: sub.multi_id,
                    msg_id: sub.msg_id,
                    message_count: 0,
                    rate_hz: None,
                    first_timestamp_us: None,
                    last_timestamp_us: None,
                    size_bytes: sub.layout.size,
                    fields,
                });
            }
            Event::Data { sub, timestamp_us, .. } => {
                n_data += 1;
                if let Some(t) = topics.get_mut(&sub.msg_id).and_then(|v| v.last_mut()) {
                    t.message_count += 1;
                    if let Some(ts) = timestamp_us {
                        t.first_timestamp_us.get_or_insert(ts);
                        t.last_timestamp_us = Some(ts);
                    }
                }
                if let Some(ts) = timestamp_us {
                    seen(ts);
                    last_ts = last_ts.max(ts);
                }
            }
            Event::Text { level, tag, timestamp_us, text } => {
                n_text += 1;
                n_tagged += u64::from(tag.is_some());
                seen(timestamp_us);
                if texts.len() < MAX_TEXT_MESSAGES {
                    texts.push(TextInfo {
                        timestamp_us,
                        level: level_name(level).to_string(),
                        tag,
                        text,
                    });
                }
            }
            Event::Dropout(ms) => {
                dropouts += 1;
                dropout_ms += u64::from(ms);
            }
            Event::Sync => syncs += 1,
            Event::Parameter(name, value) => {
                changed.push(ParameterChange { timestamp_us: last_ts, name, value: value.json() });
            }
            Event::Unknown(_) => unknown += 1,
            Event::Unsubscribed(_) | Event::Definition => {}
        }
    }
    let duration_s = match (start, end) {
        (Some(s), Some(e)) if e > s => Some((e - s) as f64 * 1e-6),
        _ => None,
    };
    let mut topics: Vec<TopicInfo> = topics.into_values().flatten().collect();
    for t in &mut topics {
        t.rate_hz = duration_s.map(|d| t.message_count as f64 / d);
    }
    topics.sort_by(|a, b| (&a.name, a.multi_id, a.msg_id).cmp(&(&b.name, b.multi_id, b.msg_id)));
    let json_map = |m: &BTreeMap<String, Value>| {
        m.iter().map(|(k, v)| (k.clone(), v.json())).collect::<BTreeMap<_, _>>()
    };
    Ok(UlogInfo {
        file: path.display().to_string(),
        format: "ulog",
        size_bytes: r.size_bytes(),
        version: r.version,
        header_timestamp_us: r.header_timestamp_us,
        flags: r.flags.clone(),
        data_offset: r.data_offset,
        message_count: n_data,
        start_us: start,
        end_us: end,
        duration_s,
        topics,
        parameter_count: r.parameters.len(),
        parameters: json_map(&r.parameters),
        changed_parameters: changed,
        default_parameter_count: r.default_parameters.len(),
        info: r.info.iter().map(|(k, (_, v))| (k.clone(), v.json())).collect(),
        multi_info: r
            .multi_info
            .iter()
            .map(|(k, v)| {
                (k.clone(), v.iter().map(|l| l.iter().map(Value::json).collect()).collect())
            })
            .collect(),
        logged_message_count: n_text,
        tagged_logged_message_count: n_tagged,
        logged_messages: texts,
        dropout_count: dropouts,
        dropout_total_ms: dropout_ms,
        sync_count: syncs,
        unknown_message_count: unknown,
        read_error,
    })
}

impl UlogInfo {
    /// A readable summary (the first 10 logged messages; `--json` has them all).
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let _ =
            writeln!(s, "{} ({} bytes): ULog version {}", self.file, self.size_bytes, self.version);
        let _ = writeln!(
            s,
            "  header timestamp {} µs; {} data messages, {} to {} µs ({} s); data appended: {}",
            self.header_timestamp_us,
            self.message_count,
            self.start_us.map_or("-".into(), |v| v.to_string()),
            self.end_us.map_or("-".into(), |v| v.to_string()),
            self.duration_s.map_or("-".into(), |v| format!("{v:.3}")),
            if self.flags.incompat[0] & 1 != 0 { "yes" } else { "no" },
        );
        let _ = writeln!(s, "  topics ({}):", self.topics.len());
        let _ = writeln!(
            s,
            "    {:<36} {:>5} {:>8} {:>9}  fields",
            "name", "multi", "count", "rate_hz"
        );
        for t in &self.topics {
            let mut fields: Vec<String> =
                t.fields.iter().take(6).map(|f| format!("{} {}", f.type_name, f.name)).collect();
            if t.fields.len() > 6 {
                fields.push(format!("… ({} fields; --json lists them)", t.fields.len()));
            }
            let _ = writeln!(
                s,
                "    {:<36} {:>5} {:>8} {:>9}  {}",
                t.name,
                t.multi_id,
                t.message_count,
                t.rate_hz.map_or("-".into(), |r| format!("{r:.2}")),
                fields.join(", ")
            );
        }
        let _ = writeln!(
            s,
            "  parameters: {} ({} changed in flight, {} with defaults)",
            self.parameter_count,
            self.changed_parameters.len(),
            self.default_parameter_count
        );
        let _ = writeln!(s, "  info:");
        for (k, v) in &self.info {
            let v = match v {
                serde_json::Value::String(x) => x.clone(),
                x => x.to_string(),
            };
            let _ = writeln!(s, "    {k}: {}", crate::read::printable(&v));
        }
        for (k, v) in &self.multi_info {
            let _ = writeln!(s, "    {k}: {} list(s) (multi-info)", v.len());
        }
        let _ = writeln!(
            s,
            "  logged messages: {} ({} tagged)",
            self.logged_message_count, self.tagged_logged_message_count
        );
        for m in self.logged_messages.iter().take(10) {
            let _ = writeln!(
                s,
                "    {} µs {}: {}",
                m.timestamp_us,
                m.level,
                crate::read::printable(&m.text)
            );
        }
        let _ =
            writeln!(s, "  dropouts: {} ({} ms in all)", self.dropout_count, self.dropout_total_ms);
        if self.unknown_message_count > 0 {
            let _ =
                writeln!(s, "  messages of unknown type skipped: {}", self.unknown_message_count);
        }
        if let Some(e) = &self.read_error {
            let _ = writeln!(s, "  read error (the counts cover what came before): {e}");
        }
        s
    }
}
