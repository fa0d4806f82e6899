//! Prints this FMU's modelDescription.xml: `describe-demo fmi3|fmi2` (used by `cargo xtask fmu`).

fn main() {
    std::process::exit(uavtrack_fmu_export::describe_main::<uavtrack_fmu_demo::Demo>());
}
