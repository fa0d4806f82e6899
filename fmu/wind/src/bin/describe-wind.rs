//! Prints this FMU's modelDescription.xml: `describe-wind fmi3|fmi2` (used by `cargo xtask fmu`).

fn main() {
    std::process::exit(uavtrack_fmu_export::describe_main::<wind_fmu::WindFmu>());
}
