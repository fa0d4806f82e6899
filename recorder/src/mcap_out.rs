//! A streaming MCAP writer whose memory does not grow with the log.
//!
//! Why not `mcap::Writer`: it keeps one `ChunkIndex` per chunk in memory until `finish`
//! (about 310 bytes each with its map and string), so a day-long run's recorder grows by
//! several MB. This writer serializes each chunk index as it closes the chunk into a
//! temporary file (anonymous, deleted by the OS when dropped) and copies that file into the
//! summary section at the end. Everything else it keeps is bounded: the open chunk (up to
//! [`FlatWriter::new`]'s `chunk_size_bytes` plus one message), the current chunk's message
//! indexes, one counter per channel, and the few schema, channel, metadata and attachment
//! index records of a run.
//!
//! The file it writes (MCAP specification, format version 0x30): magic, Header (profile
//! empty, library `uavtrack-recorder <version>`), the data section — metadata records,
//! attachments, Schema and Channel records (all before the first chunk in a uavtrack log),
//! then zstd chunks each followed by one MessageIndex per channel present, in channel order —
//! DataEnd with the data-section CRC, and a summary section in the order the `mcap` crate
//! writes it: schemas, channels, statistics, chunk indexes, attachment indexes, metadata
//! indexes, summary offsets; Footer with the summary CRC; magic. Chunk CRCs (of the
//! uncompressed records) and attachment CRCs are written. Compression runs on the calling
//! thread with a reused context, so the bytes depend only on the input.
//!
//! Channel ids count from 0 and schema ids from 1 (0 means "no schema"), as `mcap::Writer`
//! numbers them.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{self, BufWriter, Read, Seek, SeekFrom, Write};

/// MCAP magic: `\x89MCAP0\r\n`.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";

/// Record opcodes of the MCAP specification.
mod op {
    pub const HEADER: u8 = 0x01;
    pub const FOOTER: u8 = 0x02;
    pub const SCHEMA: u8 = 0x03;
    pub const CHANNEL: u8 = 0x04;
    pub const MESSAGE: u8 = 0x05;
    pub const CHUNK: u8 = 0x06;
    pub const MESSAGE_INDEX: u8 = 0x07;
    pub const CHUNK_INDEX: u8 = 0x08;
    pub const ATTACHMENT: u8 = 0x09;
    pub const ATTACHMENT_INDEX: u8 = 0x0A;
    pub const STATISTICS: u8 = 0x0B;
    pub const METADATA: u8 = 0x0C;
    pub const METADATA_INDEX: u8 = 0x0D;
    pub const SUMMARY_OFFSET: u8 = 0x0E;
    pub const DATA_END: u8 = 0x0F;
}

/// Little-endian record body builder (the MCAP primitive encodings).
#[derive(Default)]
struct Body(Vec<u8>);

impl Body {
    fn u8(&mut self, v: u8) -> &mut Self {
        self.0.push(v);
        self
    }
    fn u16(&mut self, v: u16) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn u32(&mut self, v: u32) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn u64(&mut self, v: u64) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn len32(&mut self, n: usize) -> io::Result<&mut Self> {
        let n = u32::try_from(n).map_err(|_| too_long("a string, map or array"))?;
        Ok(self.u32(n))
    }
    fn string(&mut self, s: &str) -> io::Result<&mut Self> {
        self.len32(s.len())?;
        self.0.extend_from_slice(s.as_bytes());
        Ok(self)
    }
    fn string_map(&mut self, m: &BTreeMap<String, String>) -> io::Result<&mut Self> {
        let bytes: usize = m.iter().map(|(k, v)| 8 + k.len() + v.len()).sum();
        self.len32(bytes)?;
        for (k, v) in m {
            self.string(k)?.string(v)?;
        }
        Ok(self)
    }
    fn u16_u64_map(&mut self, m: &BTreeMap<u16, u64>) -> io::Result<&mut Self> {
        self.len32(m.len() * 10)?;
        for (k, v) in m {
            self.u16(*k).u64(*v);
        }
        Ok(self)
    }
}

fn too_long(what: &str) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, format!("{what} is too long for an MCAP record"))
}

/// A writer that counts the bytes it passes on and folds them into a CRC-32.
struct Counting<W: Write> {
    inner: W,
    pos: u64,
    crc: crc32fast::Hasher,
}

impl<W: Write> Counting<W> {
    fn put(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.inner.write_all(bytes)?;
        self.crc.update(bytes);
        self.pos += bytes.len() as u64;
        Ok(())
    }

    fn record(&mut self, opcode: u8, body: &[u8]) -> io::Result<()> {
        self.put(&[opcode])?;
        self.put(&(body.len() as u64).to_le_bytes())?;
        self.put(body)
    }

    /// Returns the CRC of everything so far and starts a new one.
    fn take_crc(&mut self) -> u32 {
        std::mem::take(&mut self.crc).finalize()
    }
}

/// A record appended to a byte buffer (opcode, u64 length, body).
fn push_record(buf: &mut Vec<u8>, opcode: u8, body: &[u8]) {
    buf.push(opcode);
    buf.extend_from_slice(&(body.len() as u64).to_le_bytes());
    buf.extend_from_slice(body);
}

struct SchemaRec {
    id: u16,
    name: String,
    encoding: String,
    data: Vec<u8>,
}

struct ChannelRec {
    id: u16,
    schema_id: u16,
    topic: String,
    encoding: String,
    metadata: BTreeMap<String, String>,
}

/// The open chunk.
#[derive(Default)]
struct OpenChunk {
    /// Uncompressed records.
    records: Vec<u8>,
    start_ns: u64,
    end_ns: u64,
    /// Per channel id: (log time, offset in `records`) of each message. The vectors are
    /// kept (cleared) between chunks.
    index: BTreeMap<u16, Vec<(u64, u64)>>,
    messages: u64,
}

/// Streaming MCAP writer; see the module docs.
pub struct FlatWriter<W: Write> {
    out: Counting<W>,
    chunk_size_bytes: u64,
    compressor: zstd::bulk::Compressor<'static>,
    compressed: Vec<u8>,
    chunk: OpenChunk,
    /// Serialized ChunkIndex records, one per closed chunk.
    spill: BufWriter<File>,
    chunk_count: u32,
    schemas: Vec<SchemaRec>,
    channels: Vec<ChannelRec>,
    channel_counts: BTreeMap<u16, u64>,
    message_count: u64,
    bounds_ns: Option<(u64, u64)>,
    attachment_indexes: Vec<u8>,
    attachment_count: u32,
    metadata_indexes: Vec<u8>,
    metadata_count: u32,
    finished: bool,
}

impl<W: Write> FlatWriter<W> {
    /// Starts the file: magic and Header. `zstd_level` 0 is zstd's default level.
    ///
    /// # Errors
    /// The temporary file for the chunk indexes cannot be created, or writing fails.
    pub fn new(inner: W, chunk_size_bytes: u64, zstd_level: u32) -> io::Result<Self> {
        let level = i32::try_from(zstd_level)
            .map_err(|_| io::Error::new(io::ErrorKind::InvalidInput, "zstd level too large"))?;
        let mut out = Counting { inner, pos: 0, crc: crc32fast::Hasher::new() };
        out.put(MAGIC)?;
        let mut header = Body::default();
        header.string("")?.string(concat!("uavtrack-recorder ", env!("CARGO_PKG_VERSION")))?;
        out.record(op::HEADER, &header.0)?;
        Ok(Self {
            out,
            chunk_size_bytes,
            compressor: zstd::bulk::Compressor::new(level)?,
            compressed: Vec::new(),
            chunk: OpenChunk::default(),
            spill: BufWriter::new(tempfile::tempfile()?),
            chunk_count: 0,
            schemas: Vec::new(),
            channels: Vec::new(),
            channel_counts: BTreeMap::new(),
            message_count: 0,
            bounds_ns: None,
            attachment_indexes: Vec::new(),
            attachment_count: 0,
            metadata_indexes: Vec::new(),
            metadata_count: 0,
            finished: false,
        })
    }

    fn check_open(&self) -> io::Result<()> {
        if self.finished {
            return Err(io::Error::other("MCAP writer used after finish"));
        }
        Ok(())
    }

    /// Adds a schema (written to the data section now and to the summary); its id.
    pub fn add_schema(&mut self, name: &str, encoding: &str, data: &[u8]) -> io::Result<u16> {
        self.check_open()?;
        self.close_chunk()?;
        let id = u16::try_from(self.schemas.len() + 1).map_err(|_| too_long("the schema list"))?;
        let rec = SchemaRec { id, name: name.into(), encoding: encoding.into(), data: data.into() };
        let body = schema_body(&rec)?;
        self.out.record(op::SCHEMA, &body)?;
        self.schemas.push(rec);
        Ok(id)
    }

    /// Adds a channel on `schema_id` (written to the data section now and to the summary);
    /// its id.
    pub fn add_channel(
        &mut self,
        schema_id: u16,
        topic: &str,
        encoding: &str,
        metadata: &BTreeMap<String, String>,
    ) -> io::Result<u16> {
        self.check_open()?;
        self.close_chunk()?;
        if usize::from(schema_id) > self.schemas.len() {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "unknown schema id"));
        }
        let id = u16::try_from(self.channels.len()).map_err(|_| too_long("the channel list"))?;
        let rec = ChannelRec {
            id,
            schema_id,
            topic: topic.into(),
            encoding: encoding.into(),
            metadata: metadata.clone(),
        };
        self.out.record(op::CHANNEL, &channel_body(&rec)?)?;
        self.channel_counts.insert(id, 0);
        self.channels.push(rec);
        Ok(id)
    }

    /// Writes a metadata record (outside chunks) and indexes it.
    pub fn write_metadata(
        &mut self,
        name: &str,
        metadata: &BTreeMap<String, String>,
    ) -> io::Result<()> {
        self.check_open()?;
        self.close_chunk()?;
        let mut body = Body::default();
        body.string(name)?.string_map(metadata)?;
        let offset = self.out.pos;
        self.out.record(op::METADATA, &body.0)?;
        let mut index = Body::default();
        index.u64(offset).u64(self.out.pos - offset).string(name)?;
        push_record(&mut self.metadata_indexes, op::METADATA_INDEX, &index.0);
        self.metadata_count += 1;
        Ok(())
    }

    /// Writes an attachment (outside chunks, with its CRC) and indexes it.
    pub fn attach(
        &mut self,
        log_time_ns: u64,
        create_time_ns: u64,
        name: &str,
        media_type: &str,
        data: &[u8],
    ) -> io::Result<()> {
        self.check_open()?;
        self.close_chunk()?;
        let mut body = Body::default();
        body.u64(log_time_ns).u64(create_time_ns).string(name)?.string(media_type)?;
        body.u64(data.len() as u64);
        body.0.extend_from_slice(data);
        let crc = crc32fast::hash(&body.0);
        body.u32(crc);
        let offset = self.out.pos;
        self.out.record(op::ATTACHMENT, &body.0)?;
        let mut index = Body::default();
        index
            .u64(offset)
            .u64(self.out.pos - offset)
            .u64(log_time_ns)
            .u64(create_time_ns)
            .u64(data.len() as u64)
            .string(name)?
            .string(media_type)?;
        push_record(&mut self.attachment_indexes, op::ATTACHMENT_INDEX, &index.0);
        self.attachment_count += 1;
        Ok(())
    }

    /// Writes a message on a channel added before; chunks close at the size threshold.
    pub fn write_message(
        &mut self,
        channel_id: u16,
        sequence: u32,
        log_time_ns: u64,
        publish_time_ns: u64,
        data: &[u8],
    ) -> io::Result<()> {
        self.check_open()?;
        let Some(count) = self.channel_counts.get_mut(&channel_id) else {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "unknown channel id"));
        };
        *count += 1;
        self.message_count += 1;
        self.bounds_ns = Some(match self.bounds_ns {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        let c = &mut self.chunk;
        if c.messages == 0 {
            c.start_ns = log_time_ns;
            c.end_ns = log_time_ns;
        } else {
            c.start_ns = c.start_ns.min(log_time_ns);
            c.end_ns = c.end_ns.max(log_time_ns);
        }
        c.messages += 1;
        c.index.entry(channel_id).or_default().push((log_time_ns, c.records.len() as u64));
        c.records.push(op::MESSAGE);
        c.records.extend_from_slice(&(22 + data.len() as u64).to_le_bytes());
        c.records.extend_from_slice(&channel_id.to_le_bytes());
        c.records.extend_from_slice(&sequence.to_le_bytes());
        c.records.extend_from_slice(&log_time_ns.to_le_bytes());
        c.records.extend_from_slice(&publish_time_ns.to_le_bytes());
        c.records.extend_from_slice(data);
        if c.records.len() as u64 >= self.chunk_size_bytes {
            self.close_chunk()?;
        }
        Ok(())
    }

    /// Compresses and writes the open chunk and its message indexes; spills its chunk index.
    fn close_chunk(&mut self) -> io::Result<()> {
        if self.chunk.messages == 0 {
            return Ok(());
        }
        let c = &mut self.chunk;
        let uncompressed_crc = crc32fast::hash(&c.records);
        self.compressed.clear();
        self.compressed.reserve(zstd::zstd_safe::compress_bound(c.records.len()));
        self.compressor.compress_to_buffer(&c.records, &mut self.compressed)?;
        let chunk_start = self.out.pos;
        let mut head = Body::default();
        head.u64(c.start_ns)
            .u64(c.end_ns)
            .u64(c.records.len() as u64)
            .u32(uncompressed_crc)
            .string("zstd")?
            .u64(self.compressed.len() as u64);
        self.out.put(&[op::CHUNK])?;
        self.out.put(&((head.0.len() + self.compressed.len()) as u64).to_le_bytes())?;
        self.out.put(&head.0)?;
        self.out.put(&self.compressed)?;
        let chunk_length = self.out.pos - chunk_start;
        let index_start = self.out.pos;
        let mut offsets = BTreeMap::new();
        for (&channel, entries) in &mut c.index {
            if entries.is_empty() {
                continue;
            }
            offsets.insert(channel, self.out.pos);
            let mut body = Body::default();
            body.u16(channel).len32(entries.len() * 16)?;
            for &(t, o) in entries.iter() {
                body.u64(t).u64(o);
            }
            self.out.record(op::MESSAGE_INDEX, &body.0)?;
            entries.clear();
        }
        let mut index = Body::default();
        index
            .u64(c.start_ns)
            .u64(c.end_ns)
            .u64(chunk_start)
            .u64(chunk_length)
            .u16_u64_map(&offsets)?
            .u64(self.out.pos - index_start)
            .string("zstd")?
            .u64(self.compressed.len() as u64)
            .u64(c.records.len() as u64);
        self.spill.write_all(&[op::CHUNK_INDEX])?;
        self.spill.write_all(&(index.0.len() as u64).to_le_bytes())?;
        self.spill.write_all(&index.0)?;
        self.chunk_count += 1;
        c.records.clear();
        c.messages = 0;
        Ok(())
    }

    /// Closes the last chunk, writes DataEnd, the summary section, the footer and the
    /// closing magic, and flushes. Returns the inner writer.
    ///
    /// # Errors
    /// Writing fails, or `finish` was called before.
    pub fn finish(mut self) -> io::Result<W> {
        self.check_open()?;
        self.close_chunk()?;
        self.finished = true;
        let data_crc = self.out.take_crc();
        self.out.record(op::DATA_END, &data_crc.to_le_bytes())?;
        let _ = self.out.take_crc();

        let summary_start = self.out.pos;
        let mut groups: Vec<(u8, u64, u64)> = Vec::new();
        let mut group = |out: &mut Counting<W>, opcode: u8, start: u64| {
            if out.pos > start {
                groups.push((opcode, start, out.pos - start));
            }
        };
        let start = self.out.pos;
        for s in &self.schemas {
            self.out.record(op::SCHEMA, &schema_body(s)?)?;
        }
        group(&mut self.out, op::SCHEMA, start);
        let start = self.out.pos;
        for c in &self.channels {
            self.out.record(op::CHANNEL, &channel_body(c)?)?;
        }
        group(&mut self.out, op::CHANNEL, start);
        let start = self.out.pos;
        let (t0, t1) = self.bounds_ns.unwrap_or((0, 0));
        let mut stats = Body::default();
        stats
            .u64(self.message_count)
            .u16(u16::try_from(self.schemas.len()).map_err(|_| too_long("the schema list"))?)
            .u32(self.channels.len() as u32)
            .u32(self.attachment_count)
            .u32(self.metadata_count)
            .u32(self.chunk_count)
            .u64(t0)
            .u64(t1)
            .u16_u64_map(&self.channel_counts)?;
        self.out.record(op::STATISTICS, &stats.0)?;
        group(&mut self.out, op::STATISTICS, start);
        let start = self.out.pos;
        let mut spill = self.spill.into_inner().map_err(io::IntoInnerError::into_error)?;
        spill.seek(SeekFrom::Start(0))?;
        let mut buf = vec![0u8; 64 * 1024];
        loop {
            let n = spill.read(&mut buf)?;
            if n == 0 {
                break;
            }
            self.out.put(&buf[..n])?;
        }
        drop(spill);
        group(&mut self.out, op::CHUNK_INDEX, start);
        let start = self.out.pos;
        self.out.put(&self.attachment_indexes)?;
        group(&mut self.out, op::ATTACHMENT_INDEX, start);
        let start = self.out.pos;
        self.out.put(&self.metadata_indexes)?;
        group(&mut self.out, op::METADATA_INDEX, start);
        let summary_offset_start = self.out.pos;
        for (opcode, start, length) in groups {
            let mut body = Body::default();
            body.u8(opcode).u64(start).u64(length);
            self.out.record(op::SUMMARY_OFFSET, &body.0)?;
        }
        // The footer's CRC covers the summary section and the footer up to the CRC itself.
        self.out.put(&[op::FOOTER])?;
        self.out.put(&20u64.to_le_bytes())?;
        self.out.put(&summary_start.to_le_bytes())?;
        self.out.put(&summary_offset_start.to_le_bytes())?;
        let summary_crc = self.out.take_crc();
        self.out.put(&summary_crc.to_le_bytes())?;
        self.out.put(MAGIC)?;
        self.out.inner.flush()?;
        Ok(self.out.inner)
    }
}

fn schema_body(s: &SchemaRec) -> io::Result<Vec<u8>> {
    let mut body = Body::default();
    body.u16(s.id).string(&s.name)?.string(&s.encoding)?.len32(s.data.len())?;
    body.0.extend_from_slice(&s.data);
    Ok(body.0)
}

fn channel_body(c: &ChannelRec) -> io::Result<Vec<u8>> {
    let mut body = Body::default();
    body.u16(c.id)
        .u16(c.schema_id)
        .string(&c.topic)?
        .string(&c.encoding)?
        .string_map(&c.metadata)?;
    Ok(body.0)
}

#[cfg(test)]
mod tests;
