//! Bundles the demo FMU: `cargo build -p uavtrack-fmu-demo` first, then
//! `cargo run -p uavtrack-fmu-bundle --example bundle_demo`. Writes
//! `target/fmu/fmi3/demo.fmu` and `target/fmu/fmi2/demo.fmu`.

use std::path::PathBuf;

use uavtrack_fmu_bundle::{Layout, bundle_fmu};
use uavtrack_fmu_demo::Demo;
use uavtrack_fmu_export::{FmuModel, model_description_fmi2, model_description_fmi3};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let lib = target.join("debug/libuavtrack_fmu_demo.so");
    uavtrack_fmu_export::validate_table::<Demo>()?;
    let id = Demo::INFO.model_identifier;
    let readme: &[u8] = b"demo: a first-order lag test FMU of the uavtrack export layer\n";
    for (layout, xml, dir) in [
        (Layout::Fmi3, model_description_fmi3::<Demo>(), "fmi3"),
        (Layout::Fmi2, model_description_fmi2::<Demo>(), "fmi2"),
    ] {
        let out = target.join("fmu").join(dir).join(format!("{id}.fmu"));
        bundle_fmu(layout, id, &lib, &xml, &[("readme.txt", readme)], &[], &out)?;
        println!("{}", out.display());
    }
    Ok(())
}
