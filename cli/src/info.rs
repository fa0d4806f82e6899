//! `uavtrack info LOG...`: what MCAP files contain (channels, schemas, encodings, counts,
//! rates, time span, metadata, attachments), from the summary or, without one, a scan.
//!
//! Exit code 0; 1 when a file cannot be opened or is not MCAP (the others are still shown).

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `uavtrack info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// MCAP files.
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
        match uavtrack_analyzer::info::file_info(p, args.scan) {
            Ok(i) => infos.push(i),
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
            }
        }
    }
    if args.json {
        let text = if infos.len() == 1 {
            serde_json::to_string_pretty(&infos[0])?
        } else {
            serde_json::to_string_pretty(&infos)?
        };
        println!("{text}");
    } else {
        for i in &infos {
            println!("{}", i.to_text());
        }
    }
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}
