//! `uavtrack convert flight.ulg --out flight.mcap`: a PX4 ULog file as an MCAP with Foxglove
//! schemas (the vehicle pose, `/tf`, every logged topic as JSON, the logged text, parameters
//! and info as metadata; `uavtrack_analyzer::ulog::convert`).
//!
//! The input is opened and its definitions read before anything is created; the MCAP is
//! written to `<out>.partial` and renamed to `<out>` at the end, so a refusal writes nothing
//! and a failure leaves no truncated file under the requested name. A damaged ULog data
//! section is converted up to the damage, with a warning on stderr (exit code 0).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;

/// Arguments of `uavtrack convert`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The ULog file (recognized by its magic).
    #[arg(value_name = "FLIGHT.ulg")]
    pub input: PathBuf,
    /// The MCAP to write.
    #[arg(long, value_name = "FILE.mcap")]
    pub out: PathBuf,
    /// Instance (multi_id) of vehicle_local_position and vehicle_attitude for the pose.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub ulog_instance: u8,
}

/// Runs `uavtrack convert`.
///
/// # Errors
/// The input is not a readable ULog file; the output cannot be written.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let reader = uavtrack_analyzer::ulog::UlogReader::open(&args.input)?;
    let mut name = args.out.as_os_str().to_owned();
    name.push(".partial");
    let partial = PathBuf::from(name);
    let file = std::fs::File::create(&partial)
        .with_context(|| format!("creating {}", partial.display()))?;
    let result = uavtrack_analyzer::ulog::convert::convert(
        reader,
        std::io::BufWriter::new(file),
        args.ulog_instance,
    );
    let summary = match result {
        Ok((w, s)) => {
            drop(w);
            s
        }
        Err(e) => {
            let _ = std::fs::remove_file(&partial);
            return Err(e).context(format!("converting {}", args.input.display()));
        }
    };
    std::fs::rename(&partial, &args.out)
        .with_context(|| format!("renaming {} to {}", partial.display(), args.out.display()))?;
    if let Some(e) = &summary.read_error {
        eprintln!(
            "warning: {}: reading stopped early, the MCAP holds what came before: {e}",
            args.input.display()
        );
    }
    crate::outln!(
        "{}: {} messages ({} topic channels, {} poses, {} logged texts; {} data messages without a timestamp left out)",
        args.out.display(),
        summary.messages,
        summary.topic_channels,
        summary.poses,
        summary.texts,
        summary.without_time
    );
    Ok(ExitCode::SUCCESS)
}
