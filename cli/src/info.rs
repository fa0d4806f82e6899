//! `uavtrack info LOG...`: what MCAP files contain (channels, schemas, encodings, counts,
//! rates, time span, metadata, attachments), from the summary or, without one, a scan; for
//! a PX4 ULog file (recognized by its magic, not its name): header, topics, parameters,
//! info, logged text and dropouts.
//!
//! Exit code 0; 1 when a file cannot be opened or is not MCAP (the others are still shown).

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `uavtrack info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// MCAP or PX4 ULog files (told apart by their first bytes).
    #[arg(required = true, value_name = "LOG")]
    pub logs: Vec<PathBuf>,
    /// Print JSON (one object; an array for several files).
    #[arg(long)]
    pub json: bool,
    /// Scan every record even when the file has a summary (counts what is really there, and
    /// shows how far a damaged file can be read).
    #[arg(long)]
    pub scan: bool,
}

/// Runs `uavtrack info`.
///
/// # Errors
/// JSON serialization failure.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut failed = false;
    let mut infos = Vec::new();
    for p in &args.logs {
        if uavtrack_analyzer::ulog::sniff(p) {
            match uavtrack_analyzer::ulog::info::ulog_info(p) {
                Ok(i) => infos.push(Described::Ulog(Box::new(i))),
                Err(e) => {
                    eprintln!("error: {e}");
                    failed = true;
                }
            }
            continue;
        }
        match uavtrack_analyzer::info::file_info(p, args.scan) {
            Ok(i) => infos.push(Described::Mcap(Box::new(i))),
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
            }
        }
    }
    if args.json {
        let values = infos.iter().map(Described::json).collect::<Result<Vec<_>, _>>()?;
        let text = if values.len() == 1 {
            serde_json::to_string_pretty(&values[0])?
        } else {
            serde_json::to_string_pretty(&values)?
        };
        crate::outln!("{text}");
    } else {
        for i in &infos {
            match i {
                Described::Mcap(i) => crate::outln!("{}", i.to_text()),
                Described::Ulog(i) => crate::outln!("{}", i.to_text()),
            }
        }
    }
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}

/// What `info` found in one file.
enum Described {
    Mcap(Box<uavtrack_analyzer::info::FileInfo>),
    Ulog(Box<uavtrack_analyzer::ulog::info::UlogInfo>),
}

impl Described {
    fn json(&self) -> serde_json::Result<serde_json::Value> {
        match self {
            Self::Mcap(i) => serde_json::to_value(i),
            Self::Ulog(i) => serde_json::to_value(i),
        }
    }
}
