//! Project automation (`cargo xtask …`, an alias in `.cargo/config.toml`).
//!
//! - `cargo xtask fmu [--release]`: builds every FMU crate as a shared library, bundles
//!   each into `target/fmu/fmi3/<name>.fmu` and `target/fmu/fmi2/<name>.fmu` (one binary
//!   exporting both APIs, two modelDescriptions), and rewrites the committed
//!   `modelDescription/<name>.fmi3.xml` and `<name>.fmi2.xml`. `--test-hooks`: the same
//!   FMUs with their test-only variables (cargo feature `test-hooks` of each FMU crate,
//!   e.g. `test_panic_in_do_step`), as the test suites need; the committed
//!   modelDescriptions are not rewritten then. `--out DIR`: the archives into
//!   `DIR/fmi3/` and `DIR/fmi2/` instead (`scripts/bench.sh`).
//! - `cargo xtask fmu --platforms [linux,windows,linux-arm|available] [--out DIR]`: every
//!   FMU for several platforms, one archive per FMU and FMI version with all binaries, in
//!   `target/fmu-dist/` (module [`platforms`], `docs/platforms.md`).
//! - `cargo xtask docs [--check]`: writes `docs/fmus.md` (parameters, inputs, outputs of
//!   every FMU) and the parameter tables of `README.md` from the committed
//!   modelDescriptions, and the README's scenario key table from `uavtrack-scenarios`;
//!   `--check` only reports whether they are stale (module [`docs`]).
//!
//! - `cargo xtask demo [--out DIR] [--timings]`: the README's main job (module [`demo`]): builds the FMUs
//!   and `uavtrack`, simulates three built-in scenarios through the FMUs, scores the logs.
//!
//! The drift check lives in each FMU crate (`committed_model_descriptions_are_current`).

mod demo;
mod docs;
mod platforms;
mod summary;

use std::path::PathBuf;
use std::process::Command;

use anyhow::{Context, Result, bail};
use uavtrack_fmu_bundle::{Layout, Platform, bundle_fmu};

/// Every FMU, from the registry of the root `Cargo.toml` (`[workspace.metadata.uavtrack]
/// fmus`, read by `uavtrack_fixtures::fmus`). Each crate has a `describe-<identifier>`
/// binary printing its modelDescription (the FMU crates cannot be linked together: each
/// exports the FMI symbols).
fn fmus() -> Vec<uavtrack_fixtures::FmuEntry> {
    uavtrack_fixtures::fmus()
}

/// The workspace root, normalized (printed paths carry no `xtask/..`).
fn root() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::canonicalize(&root).unwrap_or(root)
}

fn target_dir() -> PathBuf {
    let dir =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), PathBuf::from);
    std::fs::canonicalize(&dir).unwrap_or(dir)
}

fn description_path(id: &str, version: &str) -> PathBuf {
    root().join("modelDescription").join(format!("{id}.{version}.xml"))
}

/// `timings`: cargo's `--timings` report (`target/cargo-timings/`), for `docs/build.md`.
fn build_fmus(release: bool, timings: bool) -> Result<()> {
    build_fmus_with(release, timings, false, None)
}

/// `test_hooks`: the FMUs with their test-only variables (feature `test-hooks` of every
/// FMU crate), for the test suites; the committed modelDescriptions are then left alone.
/// `out`: where the `fmi3/` and `fmi2/` folders go (default `target/fmu`).
fn build_fmus_with(
    release: bool,
    timings: bool,
    test_hooks: bool,
    out: Option<PathBuf>,
) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root()).args(["build", "--locked", "--lib", "--bins"]);
    if release {
        cmd.arg("--release");
    }
    if timings {
        cmd.arg("--timings");
    }
    let fmus = fmus();
    for f in &fmus {
        cmd.args(["-p", f.package.as_str()]);
    }
    if test_hooks {
        let features: Vec<String> =
            fmus.iter().map(|f| format!("{}/test-hooks", f.package)).collect();
        cmd.args(["--features", &features.join(",")]);
    }
    let status = cmd.status().context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of the FMU crates failed");
    }
    let profile = if release { "release" } else { "debug" };
    let out_dir = out.unwrap_or_else(|| target_dir().join("fmu"));
    for f in &fmus {
        let describe = target_dir().join(profile).join(format!("describe-{}", f.identifier));
        let xml = |version: &str| describe_xml(&describe, version);
        let lib = target_dir().join(profile).join(Platform::X86_64Linux.cargo_file_name(&f.lib));
        let readme = format!(
            "{id}: an FMU of uavtrack (FMI 3.0 and 2.0 from one binary).\n\
             Parameters, inputs and outputs: modelDescription.xml (units, ranges, descriptions).\n",
            id = f.identifier
        );
        for (layout, dir) in [(Layout::Fmi3, "fmi3"), (Layout::Fmi2, "fmi2")] {
            let xml = xml(dir)?;
            let out = out_dir.join(dir).join(format!("{}.fmu", f.identifier));
            bundle_fmu(
                layout,
                &f.identifier,
                &[(Platform::X86_64Linux, lib.as_path())],
                &xml,
                &[],
                &[("readme.txt", readme.as_bytes())],
                &out,
            )
            .with_context(|| format!("bundling {}", out.display()))?;
            if !test_hooks {
                std::fs::write(description_path(&f.identifier, dir), &xml)?;
            }
            println!("{}", out.display());
        }
    }
    Ok(())
}

/// The modelDescription (`version`: `fmi3` or `fmi2`) a `describe-<id>` binary prints.
fn describe_xml(describe: &std::path::Path, version: &str) -> Result<String> {
    let out = Command::new(describe)
        .arg(version)
        .output()
        .with_context(|| format!("running {}", describe.display()))?;
    if !out.status.success() {
        bail!("{} {version}: {}", describe.display(), String::from_utf8_lossy(&out.stderr));
    }
    Ok(String::from_utf8(out.stdout)?)
}

/// The value after `--name`, when there is one that is not itself an option.
fn value_of<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    let i = args.iter().position(|a| a == name)?;
    args.get(i + 1).map(String::as_str).filter(|v| !v.starts_with("--"))
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    match args.first().map(String::as_str) {
        Some("fmu") if flag("--platforms") => {
            let sel = platforms::parse_list(value_of(&args, "--platforms"))?;
            platforms::build(
                &sel,
                value_of(&args, "--out").map(PathBuf::from),
                flag("--test-hooks"),
            )
        }
        Some("fmu") => build_fmus_with(
            flag("--release"),
            flag("--timings"),
            flag("--test-hooks"),
            value_of(&args, "--out").map(PathBuf::from),
        ),
        Some("docs") => docs::run(&root(), flag("--check")),
        Some("demo") => {
            let out = args.iter().position(|a| a == "--out").and_then(|i| args.get(i + 1));
            demo::demo(&root(), &target_dir(), out.map(PathBuf::from), flag("--timings"))
        }
        _ => {
            eprintln!(
                "usage: cargo xtask fmu [--release] [--timings] [--test-hooks] [--out DIR] | cargo xtask fmu --platforms [linux,windows,linux-arm|available] [--test-hooks] [--out DIR] | cargo xtask docs [--check] | cargo xtask demo [--out DIR] [--timings]"
            );
            std::process::exit(2)
        }
    }
}
