//! The `uavtrack` command line; see `uavtrack --help`.

use clap::Parser as _;

fn main() -> std::process::ExitCode {
    let cli = uavtrack_cli::Cli::parse();
    match uavtrack_cli::run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}
