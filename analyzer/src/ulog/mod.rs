//! PX4 ULog (`.ulg`) files in bounded memory: the project's own reader.
//!
//! [`UlogReader::open`] reads the file header (magic, version, timestamp), the flag bits
//! (an unknown incompatible flag is refused; the appended-data offsets are followed) and the
//! definitions section: formats (`F`), info (`I`), multi-info (`M`), parameters (`P`) and
//! default parameters (`Q`). [`UlogReader::next_event`] then streams the data section one
//! message at a time: subscriptions (`A`, `R`), data (`D`), logged text (`L`, tagged `C`),
//! dropouts (`O`), sync (`S`) and parameter or info changes. Memory holds the definitions and
//! one message (≤ 64 KiB), never the data.
//!
//! Every size read from the file is checked against what is left of the file (and of the
//! segment being read) before it is used; nothing here panics on file data. A damaged or
//! truncated file ends the stream with [`UlogError::Corrupt`], which names the byte offset and
//! the message; everything before it has been delivered. The file is opened through
//! `uavtrack-io` (regular files only).

pub mod convert;
pub mod format;
pub mod info;
pub mod pose;

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use format::{FormatDef, Layout, Prim};

/// The first seven bytes of every ULog file.
pub const MAGIC: [u8; 7] = *b"ULog\x01\x12\x35";
/// Definition bytes kept at most (formats, info, parameters), bytes (64 MiB).
pub const MAX_DEFINITION_BYTES: u64 = 64 << 20;
/// Bytes read from the file at once, at most.
const READ_BUFFER_BYTES: usize = 1 << 20;

/// What can go wrong reading a ULog file.
#[derive(Debug, thiserror::Error)]
pub enum UlogError {
    /// The file could not be opened (not a regular file, missing, unreadable).
    #[error(transparent)]
    Input(#[from] uavtrack_io::InputError),
    /// A read failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file does not start with the ULog magic.
    #[error("{path}: not a ULog file (the first 7 bytes are not `ULog` 01 12 35)")]
    NotUlog {
        /// The file.
        path: PathBuf,
    },
    /// The file uses something this reader does not know.
    #[error("{path}: ULog: {what}")]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// What.
        what: String,
    },
    /// The file is damaged at `offset`.
    #[error("{path}: ULog: at byte {offset}: {what}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// Offset of the message (or header) that could not be read.
        offset: u64,
        /// What is wrong.
        what: String,
    },
}

/// Whether `path` is a readable regular file that starts with the ULog magic (false on any
/// error: the caller's own open reports it).
#[must_use]
pub fn sniff(path: &Path) -> bool {
    let Ok((mut f, size)) = uavtrack_io::open(path, "log") else { return false };
    let mut m = [0u8; 7];
    size >= 7 && f.read_exact(&mut m).is_ok() && m == MAGIC
}

/// A value of an info or parameter message.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// An integer type.
    Int(i64),
    /// An unsigned 64-bit integer beyond `i64`.
    UInt(u64),
    /// `float` / `double`.
    Float(f64),
    /// `char[n]`.
    Text(String),
    /// Anything else: the raw bytes.
    Bytes(Vec<u8>),
}

impl Value {
    fn parse(type_name: &str, b: &[u8]) -> Self {
        if type_name.starts_with("char[") {
            return Self::Text(String::from_utf8_lossy(b).trim_end_matches('\0').to_string());
        }
        match Prim::of(type_name) {
            Some(p) if b.len() == p.size() => match p {
                Prim::F32 | Prim::F64 => Self::Float(p.f64(b).unwrap_or(f64::NAN)),
                Prim::U64 => {
                    let v = p.json(b).as_u64().unwrap_or(0);
                    i64::try_from(v).map_or(Self::UInt(v), Self::Int)
                }
                _ => p.json(b).as_i64().map_or_else(|| Self::Bytes(b.to_vec()), Self::Int),
            },
            _ => Self::Bytes(b.to_vec()),
        }
    }

    /// As JSON (bytes as a lowercase hex string; a non-finite float as `null`).
    #[must_use]
    pub fn json(&self) -> serde_json::Value {
        match self {
            Self::Int(v) => (*v).into(),
            Self::UInt(v) => (*v).into(),
            Self::Float(v) => {
                serde_json::Number::from_f64(*v).map_or(serde_json::Value::Null, Into::into)
            }
            Self::Text(s) => s.clone().into(),
            Self::Bytes(b) => b.iter().map(|x| format!("{x:02x}")).collect::<String>().into(),
        }
    }

    /// As text (floats in shortest round-trip form).
    #[must_use]
    pub fn text(&self) -> String {
        match self {
            Self::Float(v) => zmij::Buffer::new().format(*v).to_string(),
            Self::Text(s) => s.clone(),
            other => match other.json() {
                serde_json::Value::String(s) => s,
                v => v.to_string(),
            },
        }
    }
}

/// A subscription (`A`): a topic instance and its layout.
#[derive(Debug)]
pub struct Subscription {
    /// Message id in the data messages.
    pub msg_id: u16,
    /// Instance of the topic (0 for the first).
    pub multi_id: u8,
    /// Topic (format) name.
    pub name: String,
    /// Layout of its messages (shared by the subscriptions of one type).
    pub layout: Arc<Layout>,
    /// Smallest accepted data size (trailing padding left out), bytes.
    pub min_size: usize,
    /// Offset of the top-level `uint64_t timestamp` field (µs), if there is one.
    pub timestamp_offset: Option<usize>,
}

impl Subscription {
    /// The `timestamp` of one data payload, µs.
    #[must_use]
    pub fn timestamp_us(&self, data: &[u8]) -> Option<u64> {
        let o = self.timestamp_offset?;
        let b: [u8; 8] = data.get(o..o + 8)?.try_into().ok()?;
        Some(u64::from_le_bytes(b))
    }
}

/// One message of the data section.
#[derive(Debug)]
pub enum Event<'a> {
    /// A topic instance was subscribed (`A`).
    Subscribed(Arc<Subscription>),
    /// A subscription was removed (`R`).
    Unsubscribed(u16),
    /// A data message (`D`) of `sub`: its payload after the msg_id.
    Data {
        /// The subscription.
        sub: Arc<Subscription>,
        /// Its `timestamp` field, µs.
        timestamp_us: Option<u64>,
        /// The message bytes.
        data: &'a [u8],
    },
    /// Logged text (`L`; `C` with a tag).
    Text {
        /// Level: b'0' (emergency) … b'7' (debug).
        level: u8,
        /// The tag of a tagged message.
        tag: Option<u16>,
        /// Time, µs.
        timestamp_us: u64,
        /// The text.
        text: String,
    },
    /// Data lost (`O`), ms.
    Dropout(u16),
    /// A sync message (`S`).
    Sync,
    /// A parameter changed in flight (`P` in the data section).
    Parameter(String, Value),
    /// An info, multi-info or default-parameter message in the data section (applied to the
    /// reader's tables).
    Definition,
    /// A message type this reader does not know (skipped).
    Unknown(u8),
}

/// Flag bits (`B`).
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct Flags {
    /// Compatible flags.
    pub compat: [u8; 8],
    /// Incompatible flags (bit 0 of byte 0: data appended).
    pub incompat: [u8; 8],
    /// Offsets of appended data (non-zero ones).
    pub appended_offsets: Vec<u64>,
}

/// A ULog file being read.
pub struct UlogReader {
    path: PathBuf,
    file: BufReader<File>,
    size: u64,
    pos: u64,
    /// File format version (header).
    pub version: u8,
    /// Header timestamp, µs.
    pub header_timestamp_us: u64,
    /// Flag bits (default: none).
    pub flags: Flags,
    /// Format messages by type name.
    pub formats: BTreeMap<String, FormatDef>,
    /// Info messages: key → (type, value).
    pub info: BTreeMap<String, (String, Value)>,
    /// Multi-info: key → list of lists (a new list where `is_continued` is 0).
    pub multi_info: BTreeMap<String, Vec<Vec<Value>>>,
    /// Initial parameters (the definitions section).
    pub parameters: BTreeMap<String, Value>,
    /// Default parameters: name → (default-type bits, value).
    pub default_parameters: BTreeMap<String, Vec<(u8, Value)>>,
    /// Offset of the data section.
    pub data_offset: u64,
    subs: HashMap<u16, Arc<Subscription>>,
    /// Layouts resolved so far, by type name (cleared when a format changes).
    layouts: HashMap<String, Arc<Layout>>,
    segment_end: u64,
    next_segments: VecDeque<u64>,
    definition_bytes: u64,
    buf: Vec<u8>,
    done: bool,
}

impl UlogReader {
    /// Opens a file and reads everything up to the data section.
    ///
    /// # Errors
    /// Not a regular file, not ULog, an unknown incompatible flag, a damaged definitions
    /// section.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, UlogError> {
        let path = path.as_ref().to_path_buf();
        let (file, size) = uavtrack_io::open(&path, "log")?;
        let mut r = Self {
            path,
            file: BufReader::with_capacity(READ_BUFFER_BYTES, file),
            size,
            pos: 0,
            version: 0,
            header_timestamp_us: 0,
            flags: Flags::default(),
            formats: BTreeMap::new(),
            info: BTreeMap::new(),
            multi_info: BTreeMap::new(),
            parameters: BTreeMap::new(),
            default_parameters: BTreeMap::new(),
            data_offset: 0,
            subs: HashMap::new(),
            layouts: HashMap::new(),
            segment_end: size,
            next_segments: VecDeque::new(),
            definition_bytes: 0,
            buf: Vec::with_capacity(format::MAX_MESSAGE_BYTES),
            done: false,
        };
        let mut head = [0u8; 16];
        if size < 16 {
            return Err(
                if r.read_exact_at_pos(&mut head[..size.min(7) as usize]).is_ok()
                    && size >= 7
                    && head[..7] == MAGIC
                {
                    r.corrupt(0, format!("the file header needs 16 bytes, the file has {size}"))
                } else {
                    UlogError::NotUlog { path: r.path }
                },
            );
        }
        r.read_exact_at_pos(&mut head)?;
        if head[..7] != MAGIC {
            return Err(UlogError::NotUlog { path: r.path });
        }
        r.version = head[7];
        r.header_timestamp_us = u64::from_le_bytes(head[8..16].try_into().unwrap_or([0; 8]));
        r.read_definitions()?;
        Ok(r)
    }

    /// The file.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// File size, bytes.
    #[must_use]
    pub fn size_bytes(&self) -> u64 {
        self.size
    }

    /// Offset of the next message.
    #[must_use]
    pub fn position(&self) -> u64 {
        self.pos
    }

    /// The current subscriptions by msg_id.
    #[must_use]
    pub fn subscriptions(&self) -> &HashMap<u16, Arc<Subscription>> {
        &self.subs
    }

    fn corrupt(&self, offset: u64, what: impl Into<String>) -> UlogError {
        UlogError::Corrupt {
            path: self.path.clone(),
            offset,
            what: crate::read::printable(&what.into()),
        }
    }

    fn io(&self, source: std::io::Error) -> UlogError {
        UlogError::Io { path: self.path.clone(), source }
    }

    fn read_exact_at_pos(&mut self, b: &mut [u8]) -> Result<(), UlogError> {
        self.file.read_exact(b).map_err(|e| self.io(e))?;
        self.pos += b.len() as u64;
        Ok(())
    }

    fn seek(&mut self, to: u64) -> Result<(), UlogError> {
        self.file.seek(SeekFrom::Start(to)).map_err(|e| self.io(e))?;
        self.pos = to;
        Ok(())
    }

    /// The next message: (offset, type, payload in `self.buf`); `None` at the end.
    fn raw_next(&mut self) -> Result<Option<(u64, u8)>, UlogError> {
        loop {
            let at = self.pos;
            let left = self.segment_end.saturating_sub(at);
            if left == 0 || (left < 3 && !self.next_segments.is_empty()) {
                match self.next_segments.pop_front() {
                    None => return Ok(None),
                    Some(next) => {
                        self.segment_end = self.next_segments.front().copied().unwrap_or(self.size);
                        self.seek(next)?;
                        continue;
                    }
                }
            }
            if left < 3 {
                return Err(self.corrupt(
                    at,
                    format!("truncated: {left} bytes left, a message header needs 3"),
                ));
            }
            let mut h = [0u8; 3];
            self.read_exact_at_pos(&mut h)?;
            let len = usize::from(u16::from_le_bytes([h[0], h[1]]));
            let ty = h[2];
            if len as u64 > left - 3 {
                if !self.next_segments.is_empty() {
                    // Cut at the start of appended data: continue there.
                    self.pos = self.segment_end;
                    continue;
                }
                return Err(self.corrupt(
                    at,
                    format!(
                        "truncated: message '{}' declares {len} bytes, {} are left in the file",
                        type_char(ty),
                        left - 3
                    ),
                ));
            }
            if ty == 0 {
                return Err(self.corrupt(at, "message type 0 (zeroed or damaged data)"));
            }
            self.buf.resize(len, 0);
            let mut b = std::mem::take(&mut self.buf);
            let r = self.read_exact_at_pos(&mut b);
            self.buf = b;
            r?;
            return Ok(Some((at, ty)));
        }
    }

    fn keep_definition(&mut self, at: u64, len: usize) -> Result<(), UlogError> {
        self.definition_bytes += len as u64;
        if self.definition_bytes > MAX_DEFINITION_BYTES {
            return Err(self.corrupt(
                at,
                format!(
                    "more than {MAX_DEFINITION_BYTES} bytes of formats, info and parameters (a limit of this reader)"
                ),
            ));
        }
        Ok(())
    }

    fn read_definitions(&mut self) -> Result<(), UlogError> {
        let mut first = true;
        loop {
            let Some((at, ty)) = self.raw_next()? else {
                self.data_offset = self.pos;
                return Ok(());
            };
            match ty {
                b'B' => {
                    if !first {
                        return Err(
                            self.corrupt(at, "flag bits message 'B' after the first message")
                        );
                    }
                    self.flag_bits(at)?;
                }
                b'F' => {
                    self.keep_definition(at, self.buf.len())?;
                    let text = String::from_utf8_lossy(&self.buf).into_owned();
                    let f = FormatDef::parse(text.trim_end_matches('\0'))
                        .map_err(|e| self.corrupt(at, format!("format message 'F': {e}")))?;
                    self.formats.insert(f.name.clone(), f);
                }
                b'I' | b'M' | b'P' | b'Q' => {
                    self.keep_definition(at, self.buf.len())?;
                    self.definition(at, ty, true)?;
                }
                b'A' | b'L' | b'C' | b'D' | b'R' | b'O' | b'S' => {
                    self.data_offset = at;
                    self.seek(at)?;
                    return Ok(());
                }
                _ => {}
            }
            first = false;
        }
    }

    fn flag_bits(&mut self, at: u64) -> Result<(), UlogError> {
        let b = &self.buf;
        if b.len() < 40 {
            return Err(
                self.corrupt(at, format!("flag bits message 'B' is {} bytes, needs 40", b.len()))
            );
        }
        let mut f = Flags::default();
        f.compat.copy_from_slice(&b[0..8]);
        f.incompat.copy_from_slice(&b[8..16]);
        for i in 0..3 {
            let o = 16 + 8 * i;
            let v = u64::from_le_bytes(b[o..o + 8].try_into().unwrap_or([0; 8]));
            if v != 0 {
                f.appended_offsets.push(v);
            }
        }
        if f.incompat[0] & !1 != 0 || f.incompat[1..].iter().any(|x| *x != 0) {
            return Err(UlogError::Unsupported {
                path: self.path.clone(),
                what: format!(
                    "unknown incompatible flag bits {:02x?} in the flag bits message at byte {at} (this reader knows only bit 0, data appended): refusing to guess the layout",
                    f.incompat
                ),
            });
        }
        if f.incompat[0] & 1 != 0 {
            let mut prev = self.pos;
            for &o in &f.appended_offsets {
                if o < prev || o > self.size {
                    return Err(self.corrupt(
                        at,
                        format!("appended-data offset {o} is outside the file ({} bytes) or out of order", self.size),
                    ));
                }
                prev = o;
            }
            self.next_segments = f.appended_offsets.iter().copied().collect();
            self.segment_end = self.next_segments.front().copied().unwrap_or(self.size);
        }
        self.flags = f;
        Ok(())
    }

    /// `I`, `M`, `P`, `Q` in `self.buf`; a parameter of the data section is returned.
    fn definition(
        &mut self,
        at: u64,
        ty: u8,
        initial: bool,
    ) -> Result<Option<(String, Value)>, UlogError> {
        let b = std::mem::take(&mut self.buf);
        let r = self.definition_of(at, ty, initial, &b);
        self.buf = b;
        r
    }

    fn definition_of(
        &mut self,
        at: u64,
        ty: u8,
        initial: bool,
        b: &[u8],
    ) -> Result<Option<(String, Value)>, UlogError> {
        let skip = match ty {
            b'M' | b'Q' => 1,
            _ => 0,
        };
        let what = type_char(ty);
        let key_len = usize::from(*b.get(skip).ok_or_else(|| {
            self.corrupt(
                at,
                format!("message '{what}' is {} bytes, too short for its key", b.len()),
            )
        })?);
        let key = b.get(skip + 1..skip + 1 + key_len).ok_or_else(|| {
            self.corrupt(
                at,
                format!(
                    "message '{what}': key of {key_len} bytes, {} bytes left",
                    b.len() - skip - 1
                ),
            )
        })?;
        let key = String::from_utf8_lossy(key).into_owned();
        let (type_name, name) = key.split_once(' ').ok_or_else(|| {
            self.corrupt(at, format!("message '{what}': key `{key}` is not `type name`"))
        })?;
        let value = Value::parse(type_name, &b[skip + 1 + key_len..]);
        let (type_name, name) = (type_name.to_string(), name.to_string());
        match ty {
            b'I' => {
                self.info.insert(name, (type_name, value));
            }
            b'M' => {
                let lists = self.multi_info.entry(name).or_default();
                if b[0] != 0
                    && let Some(last) = lists.last_mut()
                {
                    last.push(value);
                } else {
                    lists.push(vec![value]);
                }
            }
            b'P' => {
                if initial {
                    self.parameters.insert(name, value);
                } else {
                    return Ok(Some((name, value)));
                }
            }
            _ => {
                self.default_parameters.entry(name).or_default().push((b[0], value));
            }
        }
        Ok(None)
    }

    /// The next message of the data section; `None` at the end of the file. After an error
    /// the stream is over (`None`).
    pub fn next_event(&mut self) -> Option<Result<Event<'_>, UlogError>> {
        if self.done {
            return None;
        }
        self.next_event_impl().transpose()
    }

    #[allow(clippy::too_many_lines)]
    /// Marks the stream over unless a message is returned.
    fn next_event_impl(&mut self) -> Result<Option<Event<'_>>, UlogError> {
        self.done = true;
        let Some((at, ty)) = self.raw_next()? else { return Ok(None) };
        let n = self.buf.len();
        let u16_at = |b: &[u8], i: usize| u16::from_le_bytes([b[i], b[i + 1]]);
        let ev = match ty {
            b'A' => {
                if n < 3 {
                    return Err(self.corrupt(
                        at,
                        format!("add-logged message 'A' is {n} bytes, needs at least 3"),
                    ));
                }
                let multi_id = self.buf[0];
                let msg_id = u16_at(&self.buf, 1);
                let name =
                    String::from_utf8_lossy(&self.buf[3..]).trim_end_matches('\0').to_string();
                let layout = match self.layouts.get(&name) {
                    Some(l) => Arc::clone(l),
                    None => {
                        let l = Arc::new(Layout::resolve(&name, &self.formats).map_err(|e| {
                            self.corrupt(
                                at,
                                format!("add-logged message 'A' for msg_id {msg_id} ({name}): {e}"),
                            )
                        })?);
                        self.layouts.insert(name.clone(), Arc::clone(&l));
                        l
                    }
                };
                let timestamp_offset = layout
                    .fields
                    .iter()
                    .find(|f| f.name == "timestamp" && f.array.is_none())
                    .filter(|f| matches!(f.kind, format::Kind::Prim(Prim::U64)))
                    .map(|f| f.offset);
                let sub = Arc::new(Subscription {
                    msg_id,
                    multi_id,
                    name,
                    min_size: layout.size_without_trailing_padding(),
                    layout,
                    timestamp_offset,
                });
                self.subs.insert(msg_id, Arc::clone(&sub));
                Event::Subscribed(sub)
            }
            b'R' => {
                if n < 2 {
                    return Err(
                        self.corrupt(at, format!("remove message 'R' is {n} bytes, needs 2"))
                    );
                }
                let id = u16_at(&self.buf, 0);
                self.subs.remove(&id);
                Event::Unsubscribed(id)
            }
            b'D' => {
                if n < 2 {
                    return Err(self
                        .corrupt(at, format!("data message 'D' is {n} bytes, needs at least 2")));
                }
                let id = u16_at(&self.buf, 0);
                let Some(sub) = self.subs.get(&id).cloned() else {
                    return Err(self.corrupt(
                        at,
                        format!(
                            "data message for msg_id {id}, which no add-logged message defined"
                        ),
                    ));
                };
                let len = n - 2;
                if len < sub.min_size || len > sub.layout.size {
                    return Err(self.corrupt(
                        at,
                        format!(
                            "data message for msg_id {id} ({}) is {len} bytes, its format needs {}",
                            sub.name,
                            if sub.min_size == sub.layout.size {
                                sub.min_size.to_string()
                            } else {
                                format!("{} to {}", sub.min_size, sub.layout.size)
                            }
                        ),
                    ));
                }
                let data = &self.buf[2..];
                Event::Data { timestamp_us: sub.timestamp_us(data), sub, data }
            }
            b'L' | b'C' => {
                let (tag, head) = if ty == b'C' { (true, 11) } else { (false, 9) };
                if n < head {
                    return Err(self.corrupt(
                        at,
                        format!(
                            "logged text message '{}' is {n} bytes, needs at least {head}",
                            type_char(ty)
                        ),
                    ));
                }
                let b = &self.buf;
                let t0 = if tag { 3 } else { 1 };
                let ts = u64::from_le_bytes(b[t0..t0 + 8].try_into().unwrap_or([0; 8]));
                Event::Text {
                    level: b[0],
                    tag: tag.then(|| u16_at(b, 1)),
                    timestamp_us: ts,
                    text: String::from_utf8_lossy(&b[head..]).trim_end_matches('\0').to_string(),
                }
            }
            b'O' => {
                if n < 2 {
                    return Err(
                        self.corrupt(at, format!("dropout message 'O' is {n} bytes, needs 2"))
                    );
                }
                Event::Dropout(u16_at(&self.buf, 0))
            }
            b'S' => Event::Sync,
            b'I' | b'M' | b'P' | b'Q' => {
                self.keep_definition(at, n)?;
                match self.definition(at, ty, false)? {
                    Some((k, v)) => Event::Parameter(k, v),
                    None => Event::Definition,
                }
            }
            b'F' => {
                self.keep_definition(at, n)?;
                let text = String::from_utf8_lossy(&self.buf).into_owned();
                if let Ok(f) = FormatDef::parse(text.trim_end_matches('\0')) {
                    self.formats.insert(f.name.clone(), f);
                    self.layouts.clear();
                }
                Event::Definition
            }
            other => Event::Unknown(other),
        };
        self.done = false;
        Ok(Some(ev))
    }
}

fn type_char(t: u8) -> String {
    if t.is_ascii_graphic() { char::from(t).to_string() } else { format!("\\x{t:02x}") }
}

/// The log time of a ULog timestamp, ns: `max(timestamp, header timestamp)` × 1000 (`None`
/// beyond `u64` nanoseconds). PX4 writes the last sample of a topic when it subscribes to it,
/// with a timestamp from before logging started (0 when the topic was never published); such
/// samples are placed at the start of the log. The time of every message `convert` writes
/// and of every pose `analyze` uses.
#[must_use]
pub fn log_time_of_us(header_timestamp_us: u64, timestamp_us: u64) -> Option<u64> {
    timestamp_us.max(header_timestamp_us).checked_mul(1000)
}

/// The log time ([`log_time_of_us`]) of a data-section message: a data message's
/// `timestamp`, a logged text's time; `None` for the other messages. The log start of a
/// ULog file is the earliest of these (what `convert` writes as the MCAP's first log time).
#[must_use]
pub fn log_time_ns(header_timestamp_us: u64, e: &Event<'_>) -> Option<u64> {
    let us = match e {
        Event::Data { timestamp_us, .. } => (*timestamp_us)?,
        Event::Text { timestamp_us, .. } => *timestamp_us,
        _ => return None,
    };
    log_time_of_us(header_timestamp_us, us)
}

/// The earliest [`log_time_ns`] of a file (one pass over the data section) and the error
/// that ended the pass early, if any.
///
/// # Errors
/// The file cannot be opened or its definitions read.
pub fn first_log_time_ns(path: &Path) -> Result<(Option<u64>, Option<UlogError>), UlogError> {
    let mut r = UlogReader::open(path)?;
    let header = r.header_timestamp_us;
    let mut first: Option<u64> = None;
    while let Some(e) = r.next_event() {
        match e {
            Ok(e) => {
                if let Some(t) = log_time_ns(header, &e) {
                    first = Some(first.map_or(t, |f| f.min(t)));
                }
            }
            Err(e) => return Ok((first, Some(e))),
        }
    }
    Ok((first, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn msg(ty: u8, payload: &[u8]) -> Vec<u8> {
        let mut v = u16::try_from(payload.len()).unwrap().to_le_bytes().to_vec();
        v.push(ty);
        v.extend_from_slice(payload);
        v
    }

    fn header() -> Vec<u8> {
        let mut v = MAGIC.to_vec();
        v.push(1);
        v.extend_from_slice(&1000u64.to_le_bytes());
        v
    }

    fn flags(incompat0: u8, appended: u64) -> Vec<u8> {
        let mut p = vec![0u8; 8];
        p.extend_from_slice(&[incompat0, 0, 0, 0, 0, 0, 0, 0]);
        p.extend_from_slice(&appended.to_le_bytes());
        p.extend_from_slice(&[0u8; 16]);
        msg(b'B', &p)
    }

    fn key_value(key: &str, value: &[u8]) -> Vec<u8> {
        let mut p = vec![u8::try_from(key.len()).unwrap()];
        p.extend_from_slice(key.as_bytes());
        p.extend_from_slice(value);
        p
    }

    fn data(id: u16, t_us: u64, v: f32) -> Vec<u8> {
        let mut p = id.to_le_bytes().to_vec();
        p.extend_from_slice(&t_us.to_le_bytes());
        p.extend_from_slice(&v.to_le_bytes());
        msg(b'D', &p) // trailing padding (3 bytes) left out, as PX4 does
    }

    fn events(path: &Path) -> (UlogReader, Vec<String>, Option<String>) {
        let mut r = UlogReader::open(path).unwrap();
        let mut out = Vec::new();
        let mut err = None;
        while let Some(e) = r.next_event() {
            match e {
                Ok(Event::Data { sub, timestamp_us, data }) => {
                    out.push(format!(
                        "D {} {:?} {}",
                        sub.name,
                        timestamp_us,
                        sub.layout.json(data)
                    ));
                }
                Ok(Event::Text { level, tag, timestamp_us, text }) => {
                    out.push(format!("T {level} {tag:?} {timestamp_us} {text}"));
                }
                Ok(Event::Parameter(k, v)) => out.push(format!("P {k} {}", v.text())),
                Ok(Event::Dropout(ms)) => out.push(format!("O {ms}")),
                Ok(_) => {}
                Err(e) => err = Some(e.to_string()),
            }
        }
        (r, out, err)
    }

    #[test]
    fn a_handmade_file_with_appended_data_reads_completely() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.ulg");
        let mut f = header();
        let flags_at = f.len();
        f.extend(flags(1, 0));
        f.extend(msg(b'F', b"topic:uint64_t timestamp;float v;uint8_t[3] _padding0;"));
        f.extend(msg(b'I', &key_value("char[3] sys", b"px4")));
        f.extend(msg(b'P', &key_value("float GAIN", &1.5f32.to_le_bytes())));
        f.extend(msg(b'P', &key_value("int32_t MODE", &7i32.to_le_bytes())));
        let mut add = vec![0u8];
        add.extend_from_slice(&3u16.to_le_bytes());
        add.extend_from_slice(b"topic");
        f.extend(msg(b'A', &add));
        f.extend(data(3, 2000, 0.5));
        let mut tagged = vec![b'6'];
        tagged.extend_from_slice(&9u16.to_le_bytes());
        tagged.extend_from_slice(&2500u64.to_le_bytes());
        tagged.extend_from_slice(b"hello");
        f.extend(msg(b'C', &tagged));
        f.extend(msg(b'O', &40u16.to_le_bytes()));
        f.extend(msg(b'P', &key_value("float GAIN", &2.0f32.to_le_bytes())));
        // A message cut by the start of the appended data, then the appended data.
        f.extend(&data(3, 2600, 9.0)[..5]);
        let appended = f.len() as u64;
        f.extend(data(3, 3000, 0.25));
        f[flags_at + 3 + 16..flags_at + 3 + 24].copy_from_slice(&appended.to_le_bytes());
        std::fs::write(&path, &f).unwrap();
        let (r, ev, err) = events(&path);
        assert_eq!(err, None);
        assert_eq!(r.flags.appended_offsets, vec![appended]);
        assert_eq!(r.info["sys"].1, Value::Text("px4".into()));
        assert_eq!(r.parameters["GAIN"], Value::Float(1.5));
        assert_eq!(r.parameters["MODE"], Value::Int(7));
        assert_eq!(
            ev,
            vec![
                r#"D topic Some(2000) {"timestamp":2000,"v":0.5}"#,
                "T 54 Some(9) 2500 hello",
                "O 40",
                "P GAIN 2.0",
                r#"D topic Some(3000) {"timestamp":3000,"v":0.25}"#,
            ]
        );
    }

    #[test]
    fn damage_is_named_with_its_offset() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.ulg");
        // An unknown incompatible flag is refused.
        let mut f = header();
        f.extend(flags(2, 0));
        std::fs::write(&path, &f).unwrap();
        let e = UlogReader::open(&path).err().unwrap().to_string();
        assert!(e.contains("incompatible flag"), "{e}");
        // A data message of the wrong size stops the stream where it is.
        let mut f = header();
        f.extend(msg(b'F', b"topic:uint64_t timestamp;float v;"));
        let mut add = vec![0u8];
        add.extend_from_slice(&1u16.to_le_bytes());
        add.extend_from_slice(b"topic");
        f.extend(msg(b'A', &add));
        let at = f.len();
        let mut short = 1u16.to_le_bytes().to_vec();
        short.extend_from_slice(&[0u8; 5]);
        f.extend(msg(b'D', &short));
        std::fs::write(&path, &f).unwrap();
        let (_, ev, err) = events(&path);
        assert!(ev.is_empty());
        let err = err.unwrap();
        assert!(
            err.contains(&format!(
                "at byte {at}: data message for msg_id 1 (topic) is 5 bytes, its format needs 12"
            )),
            "{err}"
        );
        // Not ULog at all.
        std::fs::write(&path, b"not a ulog file at all").unwrap();
        assert!(matches!(UlogReader::open(&path), Err(UlogError::NotUlog { .. })));
        assert!(!sniff(&path));
    }
}
