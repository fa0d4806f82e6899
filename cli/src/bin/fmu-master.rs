//! `fmu-master`: runs a scenario through the FMUs and writes every snapshot as CSV.
//!
//! ```text
//! fmu-master run <builtin|file.toml> [--set k=v]... [--fmi 2|3] [--fmu-dir D] --csv out.csv
//! fmu-master scenarios            # the built-ins, one per line with their description
//! fmu-master show <builtin|file.toml> [--set k=v]... [--fmi 2|3]   # the resolved TOML
//! fmu-master keys                 # the --set keys (Markdown table)
//! ```
//!
//! `--csv -` writes to standard output. Exit code 0 on success, 1 on any error, 2 on a
//! usage error.

use std::io::{BufWriter, Write as _};
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context as _, Result, bail};
use uavtrack_master::csv::CsvSink;
use uavtrack_master::{Scenario, SimOptions, Simulation};
use uavtrack_scenarios::BUILTINS;

const USAGE: &str = "usage:
  fmu-master run <builtin|file.toml> [--set key=value]... [--fmi 2|3] [--fmu-dir DIR] --csv OUT.csv
  fmu-master show <builtin|file.toml> [--set key=value]... [--fmi 2|3]
  fmu-master scenarios
  fmu-master keys";

struct Args {
    scenario: String,
    sets: Vec<String>,
    fmi: Option<String>,
    fmu_dir: Option<PathBuf>,
    csv: Option<String>,
}

enum Usage {
    Bad(String),
}

fn parse(rest: &[String]) -> Result<Args, Usage> {
    let mut a =
        Args { scenario: String::new(), sets: Vec::new(), fmi: None, fmu_dir: None, csv: None };
    let mut it = rest.iter();
    while let Some(x) = it.next() {
        let mut val = |name: &str| {
            it.next().cloned().ok_or_else(|| Usage::Bad(format!("{name} needs a value")))
        };
        match x.as_str() {
            "--set" => a.sets.push(val("--set")?),
            "--fmi" => a.fmi = Some(val("--fmi")?),
            "--fmu-dir" => a.fmu_dir = Some(PathBuf::from(val("--fmu-dir")?)),
            "--csv" => a.csv = Some(val("--csv")?),
            s if s.starts_with("--") => return Err(Usage::Bad(format!("unknown option {s}"))),
            s if a.scenario.is_empty() => a.scenario = s.to_owned(),
            s => return Err(Usage::Bad(format!("unexpected argument {s}"))),
        }
    }
    if a.scenario.is_empty() {
        return Err(Usage::Bad("no scenario given".to_owned()));
    }
    Ok(a)
}

fn resolve(a: &Args) -> Result<Scenario> {
    let mut s = uavtrack_scenarios::load(&a.scenario)?;
    s.apply_sets(&a.sets)?;
    if let Some(v) = &a.fmi {
        s.set("fmi_version", v)?;
    }
    Ok(s)
}

fn run(a: &Args) -> Result<()> {
    let s = resolve(a)?;
    let Some(csv) = &a.csv else { bail!("run needs --csv OUT.csv (or --csv - for stdout)") };
    let opts = SimOptions { fmu_dir: a.fmu_dir.clone(), software_version: None };
    let sim = Simulation::new(&s, &opts)?;
    let t0 = std::time::Instant::now();
    let summary = if csv == "-" {
        let mut sink = CsvSink::new(BufWriter::new(std::io::stdout().lock()));
        sim.run(&mut sink, &mut |_| {})?
    } else {
        let f = std::fs::File::create(csv).with_context(|| format!("creating {csv}"))?;
        let mut sink = CsvSink::new(BufWriter::new(f));
        sim.run(&mut sink, &mut |_| {})?
    };
    let wall = t0.elapsed().as_secs_f64();
    eprintln!(
        "{}: {} s simulated in {} macro steps, {wall:.2} s wall time (real-time factor {:.1})",
        s.name,
        summary.stop_time_s,
        summary.macro_steps,
        summary.stop_time_s / wall
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(cmd) = args.first() else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    let result = match cmd.as_str() {
        "scenarios" => {
            let mut out = std::io::stdout().lock();
            for b in BUILTINS {
                let _ = writeln!(out, "{:<20} {}", b.name, b.description);
            }
            Ok(())
        }
        "keys" => {
            print!("{}", uavtrack_scenarios::keys_markdown());
            Ok(())
        }
        "run" | "show" => match parse(&args[1..]) {
            Err(Usage::Bad(m)) => {
                eprintln!("fmu-master: {m}\n{USAGE}");
                return ExitCode::from(2);
            }
            Ok(a) if cmd == "run" => run(&a),
            Ok(a) => resolve(&a).map(|s| print!("{}", s.to_toml())),
        },
        "-h" | "--help" | "help" => {
            println!("{USAGE}");
            Ok(())
        }
        c => {
            eprintln!("fmu-master: unknown command {c}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-master: {e:#}");
            ExitCode::FAILURE
        }
    }
}
