//! What an MCAP file contains: channels, schemas, encodings, message counts, rates, time
//! span, metadata and attachments. From the summary section when there is one (fast: no
//! data is read); otherwise (or with `scan`) by a linear scan of the whole file, which also
//! reports how far a damaged file could be read.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use crate::decode::Decoder;
use crate::read::{LogFile, ReadError};

/// One channel.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ChannelSummary {
    /// Channel id.
    pub id: u16,
    /// Topic.
    pub topic: String,
    /// Message encoding.
    pub message_encoding: String,
    /// Schema name.
    pub schema_name: String,
    /// Schema encoding.
    pub schema_encoding: String,
    /// Messages (`null` when the summary has no statistics).
    pub message_count: Option<u64>,
    /// Messages per second over the file's time span.
    pub rate_hz: Option<f64>,
    /// How the analyzer decodes it: `json`, `protobuf`, `ros2` or `undecodable`.
    pub decoder: String,
    /// Why it is undecodable (`null` otherwise).
    pub undecodable_reason: Option<String>,
    /// The decoded field layout of a ROS 2 channel, one entry per primitive field
    /// (`header.stamp.sec: int32`); `null` for other decoders.
    pub fields: Option<Vec<FieldLayout>>,
}

/// One primitive field of a decoded layout.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FieldLayout {
    /// Path from the message root (`poses[].position.x`; `[]` a sequence, `[N]` an array).
    pub name: String,
    /// Its type (`float64`, `string<=22`, …).
    #[serde(rename = "type")]
    pub type_name: String,
}

/// A metadata record.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MetadataSummary {
    /// Name.
    pub name: String,
    /// Entries.
    pub entries: BTreeMap<String, String>,
}

/// An attachment.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct AttachmentSummary {
    /// Name.
    pub name: String,
    /// Media type.
    pub media_type: String,
    /// Size, bytes.
    pub size_bytes: u64,
    /// Log time, ns.
    pub log_time_ns: u64,
}

/// What a file contains.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FileInfo {
    /// Path as given.
    pub file: String,
    /// Size, bytes.
    pub size_bytes: u64,
    /// Header profile.
    pub profile: String,
    /// Header library (the writer).
    pub library: String,
    /// `summary` or `scan`.
    pub source: String,
    /// Why there is no usable summary (`null` when there is one).
    pub summary_problem: Option<String>,
    /// Total messages.
    pub message_count: Option<u64>,
    /// First message log time, ns.
    pub start_ns: Option<u64>,
    /// Last message log time, ns.
    pub end_ns: Option<u64>,
    /// end − start, s.
    pub duration_s: Option<f64>,
    /// Chunks (summary only).
    pub chunk_count: Option<u64>,
    /// Chunk compressions and their counts (summary only).
    pub compression: BTreeMap<String, u64>,
    /// Channels by id.
    pub channels: Vec<ChannelSummary>,
    /// Metadata records.
    pub metadata: Vec<MetadataSummary>,
    /// Attachments.
    pub attachments: Vec<AttachmentSummary>,
    /// The error that ended a scan early (damaged file), if any.
    pub read_error: Option<String>,
}

/// Describes a file: from its summary, or by a scan when there is none or `force_scan`.
///
/// # Errors
/// The file cannot be opened or is not MCAP.
pub fn file_info(path: &Path, force_scan: bool) -> Result<FileInfo, ReadError> {
    let log = LogFile::open(path)?;
    let (profile, library) = log.header();
    let mut info = FileInfo {
        file: path.display().to_string(),
        size_bytes: log.size_bytes(),
        profile: profile.to_string(),
        library: library.to_string(),
        source: String::new(),
        summary_problem: log.summary_problem().map(str::to_string),
        message_count: None,
        start_ns: None,
        end_ns: None,
        duration_s: None,
        chunk_count: None,
        compression: BTreeMap::new(),
        channels: Vec::new(),
        metadata: Vec::new(),
        attachments: Vec::new(),
        read_error: None,
    };
    if let (Some(s), false) = (log.summary(), force_scan) {
        info.source = "summary".into();
        let counts = s.stats.as_ref().map(|st| &st.channel_message_counts);
        if let Some(st) = &s.stats {
            info.message_count = Some(st.message_count);
            if st.message_count > 0 {
                info.start_ns = Some(st.message_start_time);
                info.end_ns = Some(st.message_end_time);
            }
        }
        info.chunk_count = Some(s.chunk_indexes.len() as u64);
        for c in &s.chunk_indexes {
            let name = if c.compression.is_empty() { "none" } else { &c.compression };
            *info.compression.entry(name.to_string()).or_default() += 1;
        }
        let channels = log.summary_channels().unwrap_or_default();
        info.channels = channels
            .values()
            .map(|c| {
                let n = counts.map(|m| m.get(&c.id).copied().unwrap_or(0));
                channel_summary(c, n)
            })
            .collect();
        let (meta, _problems) = log.indexed_metadata();
        info.metadata = meta
            .into_iter()
            .map(|m| MetadataSummary { name: m.name, entries: m.entries })
            .collect();
        info.attachments = log
            .indexed_attachments()
            .into_iter()
            .map(|a| AttachmentSummary {
                name: a.name,
                media_type: a.media_type,
                size_bytes: a.size_bytes,
                log_time_ns: a.log_time_ns,
            })
            .collect();
    } else {
        info.source = "scan".into();
        // A scan reads in file order; the indexed reader is skipped to see every record.
        let mut stream = log.scan()?;
        let mut counts: BTreeMap<u16, u64> = BTreeMap::new();
        let (mut start, mut end, mut total) = (u64::MAX, 0u64, 0u64);
        while let Some(m) = stream.next_message() {
            match m {
                Ok(m) => {
                    *counts.entry(m.channel.id).or_default() += 1;
                    start = start.min(m.log_time_ns);
                    end = end.max(m.log_time_ns);
                    total += 1;
                }
                Err(e) => {
                    info.read_error = Some(e.to_string());
                    break;
                }
            }
        }
        info.message_count = Some(total);
        if total > 0 {
            info.start_ns = Some(start);
            info.end_ns = Some(end);
        }
        info.channels = stream
            .channels()
            .values()
            .map(|c| channel_summary(c, Some(counts.get(&c.id).copied().unwrap_or(0))))
            .collect();
        info.metadata = stream
            .scanned_metadata()
            .iter()
            .map(|m| MetadataSummary { name: m.name.clone(), entries: m.entries.clone() })
            .collect();
        info.attachments = stream
            .scanned_attachments()
            .iter()
            .map(|a| AttachmentSummary {
                name: a.name.clone(),
                media_type: a.media_type.clone(),
                size_bytes: a.size_bytes,
                log_time_ns: a.log_time_ns,
            })
            .collect();
    }
    if let (Some(a), Some(b)) = (info.start_ns, info.end_ns) {
        info.duration_s = Some(b.saturating_sub(a) as f64 * 1e-9);
    }
    let dur = info.duration_s.filter(|d| *d > 0.0);
    for c in &mut info.channels {
        c.rate_hz = c.message_count.zip(dur).map(|(n, d)| n as f64 / d);
    }
    Ok(info)
}

fn channel_summary(c: &crate::read::ChannelInfo, count: Option<u64>) -> ChannelSummary {
    let dec = Decoder::for_channel(c);
    ChannelSummary {
        id: c.id,
        topic: c.topic.clone(),
        message_encoding: c.message_encoding.clone(),
        schema_name: c.schema_name.clone(),
        schema_encoding: c.schema_encoding.clone(),
        message_count: count,
        rate_hz: None,
        decoder: dec.kind().to_string(),
        fields: dec.layout().map(|l| {
            l.into_iter().map(|(name, type_name)| FieldLayout { name, type_name }).collect()
        }),
        undecodable_reason: match dec {
            Decoder::Undecodable(r) => Some(r),
            _ => None,
        },
    }
}

impl FileInfo {
    /// A readable description (like `mcap info`).
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "file:        {} ({} bytes)", self.file, self.size_bytes);
        if !self.library.is_empty() || !self.profile.is_empty() {
            let _ = writeln!(
                s,
                "library:     {}   profile: {}",
                self.library,
                if self.profile.is_empty() { "-" } else { &self.profile }
            );
        }
        let _ = writeln!(s, "read from:   {}", self.source);
        if let Some(p) = &self.summary_problem {
            let _ = writeln!(s, "summary:     {p}");
        }
        if let Some(n) = self.message_count {
            let _ = writeln!(s, "messages:    {n}");
        }
        if let (Some(a), Some(b), Some(d)) = (self.start_ns, self.end_ns, self.duration_s) {
            let _ = writeln!(
                s,
                "time:        {:.9} – {:.9} s  ({d:.3} s)",
                a as f64 * 1e-9,
                b as f64 * 1e-9
            );
        }
        if let Some(c) = self.chunk_count {
            let comp: Vec<String> =
                self.compression.iter().map(|(k, v)| format!("{k}: {v}")).collect();
            let _ = writeln!(s, "chunks:      {c}  [{}]", comp.join(", "));
        }
        let _ = writeln!(s, "channels:    {}", self.channels.len());
        let w = self.channels.iter().map(|c| c.topic.len()).max().unwrap_or(5).max(5);
        for c in &self.channels {
            let count = c.message_count.map_or("-".to_string(), |n| n.to_string());
            let rate = c.rate_hz.map_or(String::new(), |r| format!("{r:.2} Hz"));
            let schema = if c.schema_name.is_empty() {
                "(no schema)".to_string()
            } else {
                format!("{} [{}]", c.schema_name, c.schema_encoding)
            };
            let _ = writeln!(
                s,
                "  ({:>3}) {:<w$}  {:>8} msgs  {:>11}  {} / {}{}",
                c.id,
                crate::read::printable(&c.topic),
                count,
                rate,
                crate::read::printable(&c.message_encoding),
                crate::read::printable(&schema),
                if c.decoder == "undecodable" { "  (undecodable)" } else { "" },
            );
            if let Some(r) = &c.undecodable_reason {
                let _ = writeln!(s, "        undecodable: {}", crate::read::printable(r));
            }
            for f in c.fields.iter().flatten() {
                let _ = writeln!(
                    s,
                    "        {}: {}",
                    crate::read::printable(&f.name),
                    crate::read::printable(&f.type_name)
                );
            }
        }
        let _ = writeln!(s, "metadata:    {}", self.metadata.len());
        for m in &self.metadata {
            let _ = writeln!(s, "  {} ({} entries)", m.name, m.entries.len());
        }
        let _ = writeln!(s, "attachments: {}", self.attachments.len());
        for a in &self.attachments {
            let _ = writeln!(s, "  {} [{}] {} bytes", a.name, a.media_type, a.size_bytes);
        }
        if let Some(e) = &self.read_error {
            let _ = writeln!(s, "read error:  {e}");
        }
        s
    }
}
