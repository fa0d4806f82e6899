//! `fmu-check FILE.fmu...`: the compliance check of `uavtrack-fmu-check` as its own binary
//! (`uavtrack fmu check` calls the same [`uavtrack_fmu_check::cli_main`]).

fn main() -> std::process::ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    uavtrack_fmu_check::cli_main(&args)
}
