//! `fmu-reference`: what each FMU should output, computed by calling `uavtrack-models`
//! directly — the reference that `tests/fmu/test_simulate.py` compares `fmpy simulate`
//! against.
//!
//! ```text
//! fmu-reference multirotor|targets|tracker|servo-loop [--input in.csv] [--set name=value]…
//!               --step S --stop T [--output out.csv]
//! fmu-reference homography [--input cases.json] [--output out.json]
//! ```
//!
//! - `--input`: fmpy's input format (a `time` column, then input variable names);
//!   each step applies the value fmpy applies (see [`io`]).
//! - `--set`: start values and parameters, by the FMU's variable names.
//! - `--step S --stop T`: communication points t_n = n·S up to T (a whole number of
//!   steps), as `fmpy.simulate_fmu(output_interval=S, stop_time=T)` makes them.
//! - output: CSV (stdout by default), `time` then every output variable of the FMU,
//!   one row per communication point.
//!
//! `homography` is not an FMU: it writes the servo's homography estimate and every
//! decomposition for JSON cases, for the comparison with OpenCV (see [`homography`]).
//!
//! Architecture invariant: this crate depends on `uavtrack-models` only, never on the
//! FMU crates or the export layer, so a bug in an FMU's variable table or glue shows
//! up as a difference instead of being shared by both sides. It restates each FMU's
//! documented semantics (the crate docs of `fmu/{multirotor,targets,tracker}`) in its
//! own code.

mod homography;
mod io;
mod multirotor;
mod servo_loop;
mod targets;
mod tracker;

use io::InputTable;

/// The options common to every subcommand.
#[derive(Debug, Clone)]
pub struct Case {
    /// The input table (empty without `--input`).
    pub input: InputTable,
    /// `--set` pairs, in order.
    pub sets: Vec<(String, String)>,
    /// The communication points t_0 = 0 … t_N = stop.
    pub grid: Vec<f64>,
}

const USAGE: &str = "usage: fmu-reference multirotor|targets|tracker|servo-loop [--input in.csv] \
                     [--set name=value]... --step S --stop T [--output out.csv]\n       \
                     fmu-reference homography [--input cases.json] [--output out.json]";

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (model, rest) = args.split_first().ok_or(USAGE)?;
    if model == "homography" {
        return homography::run(rest);
    }
    let (mut input, mut sets, mut step, mut stop, mut output) =
        (None, Vec::new(), None, None, None);
    let mut it = rest.iter();
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value\n{USAGE}"));
        match flag.as_str() {
            "--input" => input = Some(InputTable::read(value()?)?),
            "--set" => {
                let v = value()?;
                let (n, x) = v.split_once('=').ok_or_else(|| format!("--set {v}: no `=`"))?;
                sets.push((n.trim().to_string(), x.trim().to_string()));
            }
            "--step" => step = Some(io::parse_f64("--step", value()?)?),
            "--stop" => stop = Some(io::parse_f64("--stop", value()?)?),
            "--output" => output = Some(value()?.clone()),
            other => return Err(format!("unknown option `{other}`\n{USAGE}")),
        }
    }
    let (step, stop) = match (step, stop) {
        (Some(s), Some(t)) => (s, t),
        _ => return Err(format!("--step and --stop are required\n{USAGE}")),
    };
    let case =
        Case { input: input.unwrap_or_else(InputTable::empty), sets, grid: io::grid(step, stop)? };
    let csv = match model.as_str() {
        "multirotor" => multirotor::run(&case)?,
        "targets" => targets::run(&case)?,
        "tracker" => tracker::run(&case)?,
        "servo-loop" => servo_loop::run(&case)?,
        other => return Err(format!("unknown model `{other}`\n{USAGE}")),
    };
    match output {
        Some(path) => std::fs::write(&path, csv).map_err(|e| format!("{path}: {e}")),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-reference: {e}");
        std::process::exit(1);
    }
}
