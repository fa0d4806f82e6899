//! `uavtrack dump LOG [--topic T]... [--limit N]`: the messages of a log as JSON lines, one
//! per message: `{"log_time_ns": …, "topic": …, "message": {…}}`, the message with the
//! field names of its schema (JSON, protobuf and ROS 2 CDR channels;
//! `uavtrack_analyzer::dump`). Order: log time when the file has a chunk index, else file
//! order.
//!
//! Exit code 0 when every message printed decoded; 1 when the file cannot be opened, a
//! `--topic` is not in the file or is undecodable (named on stderr, nothing printed), or a
//! message could not be decoded or read (each named on stderr, the others still printed).

use std::collections::BTreeSet;
use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use uavtrack_analyzer::decode::Decoder;
use uavtrack_analyzer::dump::{self, DumpError};
use uavtrack_analyzer::read::printable;

/// Arguments of `uavtrack dump`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// An MCAP file.
    #[arg(value_name = "LOG")]
    pub log: PathBuf,
    /// Only this topic (repeatable; default: every topic).
    #[arg(long = "topic", value_name = "T")]
    pub topics: Vec<String>,
    /// Stop after N messages.
    #[arg(long, value_name = "N")]
    pub limit: Option<u64>,
}

/// Runs `uavtrack dump`.
///
/// # Errors
/// Standard output cannot be written (other than a closed pipe, which ends quietly).
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let topics = (!args.topics.is_empty()).then_some(&args.topics[..]);
    let mut msgs = match dump::messages(&args.log, topics) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(1));
        }
    };
    // With a summary, a requested topic that is absent or undecodable is refused up front.
    if let Some(chans) = msgs.log().summary_channels() {
        let mut refused = false;
        for t in &args.topics {
            let found: Vec<_> = chans.values().filter(|c| &c.topic == t).collect();
            if found.is_empty() {
                eprintln!("error: topic {} is not in {}", printable(t), args.log.display());
                refused = true;
            }
            for c in found {
                if let Decoder::Undecodable(r) = Decoder::for_channel(c) {
                    eprintln!("error: topic {} cannot be decoded: {}", printable(t), printable(&r));
                    refused = true;
                }
            }
        }
        if refused {
            return Ok(ExitCode::from(1));
        }
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let (mut printed, mut failed) = (0u64, false);
    let mut undecodable_named: BTreeSet<String> = BTreeSet::new();
    while args.limit.is_none_or(|n| printed < n) {
        let Some(item) = msgs.next() else { break };
        match item {
            Ok(m) => {
                // Written by hand to keep the key order: time, topic, message.
                let res = write!(out, "{{\"log_time_ns\":{},\"topic\":", m.log_time_ns)
                    .and_then(|()| {
                        serde_json::to_writer(&mut out, &m.channel.topic).map_err(Into::into)
                    })
                    .and_then(|()| out.write_all(b",\"message\":"))
                    .and_then(|()| serde_json::to_writer(&mut out, &m.value).map_err(Into::into))
                    .and_then(|()| out.write_all(b"}\n"));
                if let Err(e) = res {
                    if e.kind() == std::io::ErrorKind::BrokenPipe {
                        return Ok(ExitCode::SUCCESS);
                    }
                    return Err(e.into());
                }
                printed += 1;
            }
            Err(DumpError::Decode { source, log_time_ns }) => {
                failed = true;
                // An undecodable channel is named once, a malformed message each time.
                if let uavtrack_analyzer::decode::DecodeError::Undecodable { topic, .. } = &source {
                    if undecodable_named.insert(topic.clone()) {
                        eprintln!(
                            "error: {} (its messages are skipped)",
                            printable(&source.to_string())
                        );
                    }
                } else {
                    eprintln!(
                        "error: at log time {log_time_ns} ns: {}",
                        printable(&source.to_string())
                    );
                }
            }
            Err(e @ DumpError::Read(_)) => {
                failed = true;
                eprintln!("error: {}", printable(&e.to_string()));
            }
        }
    }
    match out.flush() {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
        _ => {}
    }
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}
