//! Reading MCAP files in bounded memory.
//!
//! [`LogFile::open`] reads the file header and, when the file has one, the summary section
//! (channels, schemas, statistics, chunk, metadata and attachment indexes) — never the data.
//! [`LogFile::messages`] then streams messages one at a time:
//!
//! - with a chunk index: chunk by chunk through `mcap`'s indexed reader, in log-time order
//!   (only the chunks that overlap in time are decompressed at once);
//! - without one (no summary, or a truncated file): a linear scan from the start, in file
//!   order, reading the file in pieces of at most [`READ_PIECE_BYTES`].
//!
//! Memory is bounded by the chunk size, never by the file size. Every length read from the
//! file is checked against the file size and [`RECORD_LENGTH_LIMIT_BYTES`] before anything is
//! allocated; a corrupt or truncated file ends the stream with a [`ReadError`] after the
//! messages that could be read. Nothing here panics on file data; as a last line of defence
//! the stream turns a panic inside the `mcap` crate into [`ReadError::Internal`].

use std::collections::{BTreeMap, HashMap, HashSet};
use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mcap::records::Record;
use mcap::sans_io::indexed_reader::{IndexedReadEvent, IndexedReader, IndexedReaderOptions};
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};
use mcap::sans_io::summary_reader::{SummaryReadEvent, SummaryReader, SummaryReaderOptions};

/// Largest record (or decompressed chunk) the reader accepts, bytes (1 GiB).
pub const RECORD_LENGTH_LIMIT_BYTES: usize = 1 << 30;
/// Largest piece read from the file at once in a linear scan, bytes (1 MiB).
pub const READ_PIECE_BYTES: usize = 1 << 20;

/// What can go wrong reading an MCAP file.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file does not start with the MCAP magic.
    #[error("{path}: not an MCAP file (the first 8 bytes are not the MCAP magic)")]
    NotMcap {
        /// The file.
        path: PathBuf,
    },
    /// The file's structure is damaged at some point.
    #[error("{path}: corrupt or truncated MCAP ({what}){}", after_message(*messages_read))]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What the MCAP reader reported.
        what: String,
        /// Messages read before the damage.
        messages_read: u64,
    },
    /// Not a regular file (a FIFO, a device, a directory): refused without being read, so
    /// nothing blocks (see `uavtrack_io`).
    #[error(transparent)]
    NotRegular(uavtrack_io::InputError),
    /// A bug in a dependency was caught (reported, never a crash).
    #[error("{path}: internal error of the MCAP reader while reading damaged data ({what})")]
    Internal {
        /// The file.
        path: PathBuf,
        /// The panic message.
        what: String,
    },
}

/// `s` with control characters escaped (`\u{4}`), for messages that quote file content.
#[must_use]
pub fn printable(s: &str) -> String {
    if !s.chars().any(char::is_control) {
        return s.to_string();
    }
    s.chars()
        .map(|c| if c.is_control() { c.escape_default().to_string() } else { c.to_string() })
        .collect()
}

fn after_message(n: u64) -> String {
    if n == 0 { String::new() } else { format!(" after {n} messages") }
}

/// One channel and its schema.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelInfo {
    /// Channel id.
    pub id: u16,
    /// Topic.
    pub topic: String,
    /// Message encoding (`json`, `protobuf`, `cdr`, …).
    pub message_encoding: String,
    /// Schema name (empty: no schema).
    pub schema_name: String,
    /// Schema encoding (`jsonschema`, `protobuf`, `ros2msg`, …; empty: no schema).
    pub schema_encoding: String,
    /// Schema data (a JSON schema, a protobuf `FileDescriptorSet`, …).
    pub schema_data: Arc<[u8]>,
    /// Channel metadata.
    pub metadata: BTreeMap<String, String>,
}

impl ChannelInfo {
    fn of_mcap(c: &mcap::Channel<'_>) -> Self {
        let (name, enc, data) = match &c.schema {
            Some(s) => (s.name.clone(), s.encoding.clone(), Arc::from(&s.data[..])),
            None => (String::new(), String::new(), Arc::from(&[][..])),
        };
        Self {
            id: c.id,
            topic: c.topic.clone(),
            message_encoding: c.message_encoding.clone(),
            schema_name: name,
            schema_encoding: enc,
            schema_data: data,
            metadata: c.metadata.clone(),
        }
    }
}

/// One message, borrowed from the stream until the next call.
#[derive(Debug, Clone, Copy)]
pub struct MessageRef<'a> {
    /// Its channel.
    pub channel: &'a Arc<ChannelInfo>,
    /// Log time, ns.
    pub log_time_ns: u64,
    /// Publish time, ns.
    pub publish_time_ns: u64,
    /// Encoded message.
    pub data: &'a [u8],
}

/// A metadata record.
#[derive(Debug, Clone, PartialEq)]
pub struct MetadataRecord {
    /// Name.
    pub name: String,
    /// Key-value pairs.
    pub entries: BTreeMap<String, String>,
}

/// An attachment (its description, not its data).
#[derive(Debug, Clone, PartialEq)]
pub struct AttachmentInfo {
    /// Name.
    pub name: String,
    /// Media type.
    pub media_type: String,
    /// Size of the data, bytes.
    pub size_bytes: u64,
    /// Log time, ns.
    pub log_time_ns: u64,
}

/// An open MCAP file: header and summary read, data not yet.
#[derive(Debug)]
pub struct LogFile {
    path: PathBuf,
    size_bytes: u64,
    profile: String,
    library: String,
    summary: Option<mcap::Summary>,
    summary_problem: Option<String>,
}

/// Opens a log if it is a regular file (never blocks on a FIFO or device), with its size.
fn open_log(path: &Path) -> Result<(File, u64), ReadError> {
    uavtrack_io::open(path, "log").map_err(|e| {
        if let uavtrack_io::Problem::NotRegular(_) = e.problem() {
            return ReadError::NotRegular(e);
        }
        let source = match e.into_problem() {
            uavtrack_io::Problem::Open(source) | uavtrack_io::Problem::Read(source) => source,
            other => std::io::Error::other(other.to_string()),
        };
        ReadError::Io { path: path.to_owned(), source }
    })
}

impl LogFile {
    /// Opens a file: checks the magic, reads the header record and the summary section.
    /// A missing or damaged summary is not an error (see [`LogFile::summary_problem`]): the
    /// messages are then read by a linear scan.
    ///
    /// # Errors
    /// The file cannot be opened or is not MCAP.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, ReadError> {
        let path = path.as_ref().to_path_buf();
        let (mut file, size_bytes) = open_log(&path)?;
        let mut head = [0u8; 8];
        if size_bytes < 8 || file.read_exact(&mut head).is_err() || head != *mcap::MAGIC {
            return Err(ReadError::NotMcap { path });
        }
        let (profile, library) = read_header(&mut file, size_bytes).unwrap_or_default();
        let (summary, summary_problem) = match guarded(|| read_summary(&mut file, size_bytes)) {
            Ok(Ok(Some(s))) => match check_summary(&s, size_bytes) {
                Ok(()) => (Some(s), None),
                Err(e) => (None, Some(e)),
            },
            Ok(Ok(None)) => (None, Some("the file has no summary section".to_string())),
            Ok(Err(e)) if e.contains("Bad magic") || e.contains("Footer") => (
                None,
                Some(format!(
                    "no footer: the file does not end with the MCAP magic (truncated, or still being written): {e}"
                )),
            ),
            Ok(Err(e)) => (None, Some(printable(&format!("summary unreadable: {e}")))),
            Err(what) => (None, Some(printable(&format!("summary unreadable: {what}")))),
        };
        Ok(Self { path, size_bytes, profile, library, summary, summary_problem })
    }

    /// The file's path.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// File size, bytes.
    #[must_use]
    pub fn size_bytes(&self) -> u64 {
        self.size_bytes
    }

    /// The header's profile (`ros2`, empty, …) and writing library.
    #[must_use]
    pub fn header(&self) -> (&str, &str) {
        (&self.profile, &self.library)
    }

    /// The summary section, when present and consistent.
    #[must_use]
    pub fn summary(&self) -> Option<&mcap::Summary> {
        self.summary.as_ref()
    }

    /// Why there is no usable summary (`None` when there is one).
    #[must_use]
    pub fn summary_problem(&self) -> Option<&str> {
        self.summary_problem.as_deref()
    }

    /// Channels listed in the summary, by id (`None` without a summary).
    #[must_use]
    pub fn summary_channels(&self) -> Option<BTreeMap<u16, ChannelInfo>> {
        self.summary
            .as_ref()
            .map(|s| s.channels.iter().map(|(id, c)| (*id, ChannelInfo::of_mcap(c))).collect())
    }

    /// Metadata records listed in the summary's index, read from the file (records that
    /// cannot be read are skipped and reported in the returned error strings).
    #[must_use]
    pub fn indexed_metadata(&self) -> (Vec<MetadataRecord>, Vec<String>) {
        let (mut out, mut problems) = (Vec::new(), Vec::new());
        let Some(s) = &self.summary else { return (out, problems) };
        let Ok((mut file, _)) = open_log(&self.path) else { return (out, problems) };
        for idx in &s.metadata_indexes {
            match read_record_at(&mut file, idx.offset, idx.length, self.size_bytes) {
                Ok(Record::Metadata(m)) => {
                    out.push(MetadataRecord { name: m.name, entries: m.metadata });
                }
                Ok(_) => {
                    problems.push(format!("metadata index `{}`: not a metadata record", idx.name))
                }
                Err(e) => problems.push(format!("metadata index `{}`: {e}", idx.name)),
            }
        }
        (out, problems)
    }

    /// Attachments listed in the summary's index.
    #[must_use]
    pub fn indexed_attachments(&self) -> Vec<AttachmentInfo> {
        self.summary.as_ref().map_or_else(Vec::new, |s| {
            s.attachment_indexes
                .iter()
                .map(|a| AttachmentInfo {
                    name: a.name.clone(),
                    media_type: a.media_type.clone(),
                    size_bytes: a.data_size,
                    log_time_ns: a.log_time,
                })
                .collect()
        })
    }

    /// Streams the messages (of `topics` only, when given): in log-time order through the
    /// chunk index when there is one, else by a linear scan in file order.
    ///
    /// # Errors
    /// The file cannot be reopened, or the index is unusable.
    pub fn messages(&self, topics: Option<&[String]>) -> Result<MessageStream, ReadError> {
        let (file, _) = open_log(&self.path)?;
        let filter = topics.map(|t| t.to_vec());
        if let Some(s) = &self.summary
            && !s.chunk_indexes.is_empty()
        {
            let mut opts =
                IndexedReaderOptions::new().with_record_length_limit(RECORD_LENGTH_LIMIT_BYTES);
            if let Some(t) = &filter {
                opts = opts.include_topics(t.clone());
            }
            let reader = guarded(|| IndexedReader::new_with_options(s, opts));
            let reader = match reader {
                Ok(Ok(r)) => r,
                Ok(Err(e)) => return Err(self.corrupt(e.to_string(), 0)),
                Err(what) => {
                    return Err(ReadError::Internal {
                        path: self.path.clone(),
                        what: printable(&what),
                    });
                }
            };
            let channels =
                s.channels.iter().map(|(id, c)| (*id, Arc::new(ChannelInfo::of_mcap(c)))).collect();
            let mode = Mode::Indexed { reader: Box::new(reader), buf: Vec::new() };
            return Ok(self.stream(file, mode, channels, filter));
        }
        self.linear(file, filter)
    }

    /// Streams every record of the file in file order by a linear scan (ignoring the index),
    /// e.g. to check a whole file or describe one without a summary.
    ///
    /// # Errors
    /// The file cannot be reopened.
    pub fn scan(&self) -> Result<MessageStream, ReadError> {
        let (file, _) = open_log(&self.path)?;
        self.linear(file, None)
    }

    fn linear(&self, file: File, filter: Option<Vec<String>>) -> Result<MessageStream, ReadError> {
        let reader = LinearReader::new_with_options(
            LinearReaderOptions::default().with_record_length_limit(RECORD_LENGTH_LIMIT_BYTES),
        );
        Ok(self.stream(file, Mode::Linear { reader: Box::new(reader) }, HashMap::new(), filter))
    }

    /// A fresh stream over `file` in `mode` (nothing read yet).
    fn stream(
        &self,
        file: File,
        mode: Mode,
        channels: HashMap<u16, Arc<ChannelInfo>>,
        filter: Option<Vec<String>>,
    ) -> MessageStream {
        MessageStream {
            path: self.path.clone(),
            size_bytes: self.size_bytes,
            file,
            mode,
            channels,
            schemas: HashMap::new(),
            filter,
            skipped: HashSet::new(),
            messages_read: 0,
            done: false,
            current: Current::default(),
            metadata: Vec::new(),
            attachments: Vec::new(),
            unknown_channel_messages: 0,
        }
    }

    fn corrupt(&self, what: String, messages_read: u64) -> ReadError {
        ReadError::Corrupt { path: self.path.clone(), what: printable(&what), messages_read }
    }
}

enum Mode {
    Indexed { reader: Box<IndexedReader>, buf: Vec<u8> },
    Linear { reader: Box<LinearReader> },
}

#[derive(Default)]
struct Current {
    channel_id: u16,
    log_time_ns: u64,
    publish_time_ns: u64,
    data: Vec<u8>,
}

type SchemaEntry = (String, String, Arc<[u8]>);

/// A stream of messages; see [`LogFile::messages`]. Not an `Iterator` because each message
/// borrows the stream's buffer: `while let Some(m) = stream.next_message() { … }`. After an
/// error the stream ends.
pub struct MessageStream {
    path: PathBuf,
    size_bytes: u64,
    file: File,
    mode: Mode,
    channels: HashMap<u16, Arc<ChannelInfo>>,
    schemas: HashMap<u16, SchemaEntry>,
    filter: Option<Vec<String>>,
    skipped: HashSet<u16>,
    messages_read: u64,
    done: bool,
    current: Current,
    metadata: Vec<MetadataRecord>,
    attachments: Vec<AttachmentInfo>,
    unknown_channel_messages: u64,
}

enum Step {
    Continue,
    Message,
    End,
}

impl MessageStream {
    /// The next message, or the error that ends the stream, or `None` at the end.
    pub fn next_message(&mut self) -> Option<Result<MessageRef<'_>, ReadError>> {
        if self.done {
            return None;
        }
        loop {
            let step = match catch_unwind(AssertUnwindSafe(|| self.step())) {
                Ok(Ok(step)) => step,
                Ok(Err(e)) => {
                    self.done = true;
                    return Some(Err(e));
                }
                Err(p) => {
                    self.done = true;
                    return Some(Err(ReadError::Internal {
                        path: self.path.clone(),
                        what: printable(&panic_text(&p)),
                    }));
                }
            };
            match step {
                Step::Continue => {}
                Step::End => {
                    self.done = true;
                    return None;
                }
                Step::Message => {
                    self.messages_read += 1;
                    let c = &self.current;
                    let channel = self.channels.get(&c.channel_id)?;
                    return Some(Ok(MessageRef {
                        channel,
                        log_time_ns: c.log_time_ns,
                        publish_time_ns: c.publish_time_ns,
                        data: &c.data,
                    }));
                }
            }
        }
    }

    /// Messages returned so far.
    #[must_use]
    pub fn messages_read(&self) -> u64 {
        self.messages_read
    }

    /// Messages skipped because their channel was never defined.
    #[must_use]
    pub fn unknown_channel_messages(&self) -> u64 {
        self.unknown_channel_messages
    }

    /// Channels known so far (all of them with a summary; those seen so far in a scan).
    #[must_use]
    pub fn channels(&self) -> BTreeMap<u16, Arc<ChannelInfo>> {
        self.channels.iter().map(|(k, v)| (*k, Arc::clone(v))).collect()
    }

    /// Metadata records met in a linear scan (empty in indexed mode).
    #[must_use]
    pub fn scanned_metadata(&self) -> &[MetadataRecord] {
        &self.metadata
    }

    /// Attachments met in a linear scan (empty in indexed mode).
    #[must_use]
    pub fn scanned_attachments(&self) -> &[AttachmentInfo] {
        &self.attachments
    }

    /// Whether messages come through the chunk index (log-time order) rather than a scan.
    #[must_use]
    pub fn is_indexed(&self) -> bool {
        matches!(self.mode, Mode::Indexed { .. })
    }

    fn corrupt(&self, what: impl std::fmt::Display) -> ReadError {
        ReadError::Corrupt {
            path: self.path.clone(),
            what: printable(&what.to_string()),
            messages_read: self.messages_read,
        }
    }

    fn io(&self, source: std::io::Error) -> ReadError {
        ReadError::Io { path: self.path.clone(), source }
    }

    fn step(&mut self) -> Result<Step, ReadError> {
        match &mut self.mode {
            Mode::Indexed { reader, buf } => {
                let event = match reader.next_event() {
                    None => return Ok(Step::End),
                    Some(Err(e)) => return Err(self.corrupt(e)),
                    Some(Ok(ev)) => ev,
                };
                match event {
                    IndexedReadEvent::ReadChunkRequest { offset, length } => {
                        let end = offset.checked_add(length as u64);
                        if end.is_none_or(|end| end > self.size_bytes) {
                            let what = format!(
                                "the index points to a chunk at bytes {offset}..+{length}, beyond the end of the file ({} bytes)",
                                self.size_bytes
                            );
                            return Err(self.corrupt(what));
                        }
                        buf.resize(length, 0);
                        let res = self
                            .file
                            .seek(SeekFrom::Start(offset))
                            .and_then(|_| self.file.read_exact(buf));
                        if let Err(e) = res {
                            return Err(self.io(e));
                        }
                        if let Err(e) = reader.insert_chunk_record_data(offset, buf) {
                            return Err(self.corrupt(e));
                        }
                        Ok(Step::Continue)
                    }
                    IndexedReadEvent::Message { header, data } => {
                        if !self.channels.contains_key(&header.channel_id) {
                            self.unknown_channel_messages += 1;
                            return Ok(Step::Continue);
                        }
                        let c = &mut self.current;
                        c.channel_id = header.channel_id;
                        c.log_time_ns = header.log_time;
                        c.publish_time_ns = header.publish_time;
                        c.data.clear();
                        c.data.extend_from_slice(data);
                        Ok(Step::Message)
                    }
                }
            }
            Mode::Linear { reader } => {
                let event = match reader.next_event() {
                    None => return Ok(Step::End),
                    Some(Err(e)) => return Err(self.corrupt(e)),
                    Some(Ok(ev)) => ev,
                };
                match event {
                    LinearReadEvent::ReadRequest(n) => {
                        let n = n.clamp(1, READ_PIECE_BYTES);
                        let into = reader.insert(n);
                        let got = match self.file.read(into) {
                            Ok(got) => got,
                            Err(e) => {
                                return Err(ReadError::Io { path: self.path.clone(), source: e });
                            }
                        };
                        reader.notify_read(got);
                        Ok(Step::Continue)
                    }
                    LinearReadEvent::Record { data, opcode } => {
                        let record = match mcap::parse_record(opcode, data) {
                            Ok(r) => r,
                            Err(e) => {
                                let what =
                                    printable(&format!("record with opcode {opcode:#04x}: {e}"));
                                return Err(ReadError::Corrupt {
                                    path: self.path.clone(),
                                    what,
                                    messages_read: self.messages_read,
                                });
                            }
                        };
                        match record {
                            Record::Schema { header, data } => {
                                self.schemas.insert(
                                    header.id,
                                    (header.name, header.encoding, Arc::from(&data[..])),
                                );
                            }
                            Record::Channel(c) => {
                                let (schema_name, schema_encoding, schema_data) =
                                    self.schemas.get(&c.schema_id).cloned().unwrap_or_else(|| {
                                        (String::new(), String::new(), Arc::from(&[][..]))
                                    });
                                let info = ChannelInfo {
                                    id: c.id,
                                    topic: c.topic,
                                    message_encoding: c.message_encoding,
                                    schema_name,
                                    schema_encoding,
                                    schema_data,
                                    metadata: c.metadata,
                                };
                                let wanted =
                                    self.filter.as_ref().is_none_or(|f| f.contains(&info.topic));
                                if wanted {
                                    self.skipped.remove(&info.id);
                                    self.channels.insert(info.id, Arc::new(info));
                                } else {
                                    self.skipped.insert(info.id);
                                }
                            }
                            Record::Message { header, data } => {
                                if self.skipped.contains(&header.channel_id) {
                                    return Ok(Step::Continue);
                                }
                                if !self.channels.contains_key(&header.channel_id) {
                                    self.unknown_channel_messages += 1;
                                    return Ok(Step::Continue);
                                }
                                let c = &mut self.current;
                                c.channel_id = header.channel_id;
                                c.log_time_ns = header.log_time;
                                c.publish_time_ns = header.publish_time;
                                c.data.clear();
                                c.data.extend_from_slice(&data);
                                return Ok(Step::Message);
                            }
                            Record::Metadata(m) => {
                                self.metadata
                                    .push(MetadataRecord { name: m.name, entries: m.metadata });
                            }
                            Record::Attachment { header, data, .. } => {
                                self.attachments.push(AttachmentInfo {
                                    name: header.name,
                                    media_type: header.media_type,
                                    size_bytes: data.len() as u64,
                                    log_time_ns: header.log_time,
                                });
                            }
                            _ => {}
                        }
                        Ok(Step::Continue)
                    }
                }
            }
        }
    }
}

/// Runs `f`, turning a panic into its message.
fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| panic_text(&p))
}

fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_string()
    }
}

/// Reads the header record right after the magic: (profile, library).
fn read_header(file: &mut File, size_bytes: u64) -> Option<(String, String)> {
    let mut op_len = [0u8; 9];
    file.seek(SeekFrom::Start(8)).ok()?;
    file.read_exact(&mut op_len).ok()?;
    if op_len[0] != mcap::records::op::HEADER {
        return None;
    }
    let len = u64::from_le_bytes(op_len[1..9].try_into().ok()?);
    if len > size_bytes.saturating_sub(17) || len > 1 << 20 {
        return None;
    }
    let mut body = vec![0u8; usize::try_from(len).ok()?];
    file.read_exact(&mut body).ok()?;
    match guarded(|| {
        mcap::parse_record(op_len[0], &body).map(|r| match r {
            Record::Header(h) => Some((h.profile, h.library)),
            _ => None,
        })
    }) {
        Ok(Ok(h)) => h,
        _ => None,
    }
}

fn read_summary(file: &mut File, size_bytes: u64) -> Result<Option<mcap::Summary>, String> {
    let mut reader = SummaryReader::new_with_options(
        SummaryReaderOptions::default()
            .with_file_size(size_bytes)
            .with_record_length_limit(RECORD_LENGTH_LIMIT_BYTES),
    );
    while let Some(event) = reader.next_event() {
        match event.map_err(|e| e.to_string())? {
            SummaryReadEvent::ReadRequest(n) => {
                let n = n.min(RECORD_LENGTH_LIMIT_BYTES);
                let got = file.read(reader.insert(n)).map_err(|e| e.to_string())?;
                reader.notify_read(got);
            }
            SummaryReadEvent::SeekRequest(to) => {
                let pos = file.seek(to).map_err(|e| e.to_string())?;
                reader.notify_seeked(pos);
            }
        }
    }
    Ok(reader.finish())
}

/// Rejects a summary whose chunk index points outside the file.
fn check_summary(s: &mcap::Summary, size_bytes: u64) -> Result<(), String> {
    for c in &s.chunk_indexes {
        let end = c.chunk_start_offset.checked_add(c.chunk_length);
        if end.is_none_or(|e| e > size_bytes) || c.compressed_size > c.chunk_length {
            return Err(format!(
                "the chunk index points outside the file (chunk at {} of length {}, file {} bytes)",
                c.chunk_start_offset, c.chunk_length, size_bytes
            ));
        }
    }
    Ok(())
}

fn read_record_at(
    file: &mut File,
    offset: u64,
    length: u64,
    size_bytes: u64,
) -> Result<Record<'static>, String> {
    if offset.checked_add(length).is_none_or(|e| e > size_bytes) || !(9..=1 << 24).contains(&length)
    {
        return Err(format!("record at {offset} of length {length} is outside the file"));
    }
    let mut buf = vec![0u8; length as usize];
    file.seek(SeekFrom::Start(offset)).map_err(|e| e.to_string())?;
    file.read_exact(&mut buf).map_err(|e| e.to_string())?;
    let op = buf[0];
    let body = buf.get(9..).unwrap_or_default();
    let r = guarded(|| mcap::parse_record(op, body).map(|r| r.into_owned()))?;
    r.map_err(|e| e.to_string())
}
