//! Prints this FMU's modelDescription.xml: `describe-camera fmi3|fmi2` (used by `cargo xtask fmu`).

fn main() {
    std::process::exit(uavtrack_fmu_export::describe_main::<camera_fmu::CameraFmu>());
}
