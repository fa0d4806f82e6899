//! Every message of a log as JSON, one at a time: `(channel, log time, value)` in the order
//! of [`crate::read::LogFile::messages`] (log time with a chunk index, else file order), for
//! `uavtrack dump` and for scripts. JSON, protobuf and ROS 2 (CDR) channels decode; a
//! message of an undecodable channel, or one that does not match its schema, is an error
//! item and the stream goes on; a read error ends it. Memory: one message at a time.

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use serde_json::Value;

use crate::decode::{DecodeError, Decoder};
use crate::read::{ChannelInfo, LogFile, MessageStream, ReadError};

/// One decoded message.
#[derive(Debug, Clone)]
pub struct Dumped {
    /// Its channel.
    pub channel: Arc<ChannelInfo>,
    /// Log time, ns.
    pub log_time_ns: u64,
    /// The message, with its schema's field names.
    pub value: Value,
}

/// Why one item of the stream is not a message.
#[derive(Debug, thiserror::Error)]
pub enum DumpError {
    /// The file could not be read further (the stream ends).
    #[error(transparent)]
    Read(#[from] ReadError),
    /// This message could not be decoded (the stream goes on).
    #[error("at log time {log_time_ns} ns: {source}")]
    Decode {
        /// Log time of the message, ns.
        log_time_ns: u64,
        /// Why.
        source: DecodeError,
    },
}

/// The decoded messages of a log; see the module doc.
pub struct Messages {
    log: LogFile,
    stream: MessageStream,
    decoders: HashMap<u16, Decoder>,
}

/// The messages of `path` (of `topics` only, when given), decoded.
///
/// # Errors
/// The file cannot be opened or is not MCAP.
pub fn messages(path: &Path, topics: Option<&[String]>) -> Result<Messages, ReadError> {
    let log = LogFile::open(path)?;
    let stream = log.messages(topics)?;
    Ok(Messages { log, stream, decoders: HashMap::new() })
}

impl Messages {
    /// The open log (its summary, channels).
    #[must_use]
    pub fn log(&self) -> &LogFile {
        &self.log
    }
}

impl Iterator for Messages {
    type Item = Result<Dumped, DumpError>;

    fn next(&mut self) -> Option<Self::Item> {
        let msg = match self.stream.next_message()? {
            Ok(m) => m,
            Err(e) => return Some(Err(e.into())),
        };
        let channel = Arc::clone(msg.channel);
        let dec = self.decoders.entry(channel.id).or_insert_with(|| Decoder::for_channel(&channel));
        let log_time_ns = msg.log_time_ns;
        Some(match dec.decode_value(&channel.topic, msg.data) {
            Ok(value) => Ok(Dumped { channel, log_time_ns, value }),
            Err(source) => Err(DumpError::Decode { log_time_ns, source }),
        })
    }
}
