//! Compiles the FMI 2.0 logger shim (`csrc/fmi2_logger.c`, C-variadic, see there) with the
//! system C compiler.

fn main() {
    println!("cargo::rerun-if-changed=csrc/fmi2_logger.c");
    cc::Build::new().file("csrc/fmi2_logger.c").warnings(true).compile("uavtrack_fmi2_logger");
}
