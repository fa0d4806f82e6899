//! `cargo xtask fmu --platforms [LIST] [--out DIR]`: every FMU built for several platforms
//! and bundled into one archive per FMU and FMI version (`docs/platforms.md`).
//!
//! LIST is comma-separated `linux` (x86_64-linux), `windows` (x86_64-windows, MinGW-w64),
//! `linux-arm` (aarch64-linux), or `available` (the default): every platform this machine
//! can build, saying what it skipped and how to enable it. A platform named explicitly
//! that cannot be built is an error. The binaries are built in the `dist` profile (release,
//! symbols stripped) with one cargo invocation for all targets; the modelDescriptions come
//! from the host's `describe-<id>` binaries and must equal the committed ones.
//!
//! `--test-hooks`: the FMUs with their test-only variables (as `cargo xtask fmu
//! --test-hooks`), for the probes of `scripts/cross-test.sh`; the modelDescriptions are then
//! not compared with the committed ones.
//!
//! Output: `DIR/fmi3/<id>.fmu` with `binaries/{x86_64-linux,x86_64-windows,aarch64-linux}/`
//! and `DIR/fmi2/<id>.fmu` with `binaries/{linux64,win64}/` (FMI 2.0 defines no ARM
//! folder); DIR defaults to `target/fmu-dist`. `target/fmu/` (the demo's and the tests'
//! host-only FMUs) is left alone.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context as _, Result, bail};
use uavtrack_fmu_bundle::{Layout, Platform, bundle_fmu};

/// The linker each cross target needs (the same names as `.cargo/config.toml`), with the
/// Debian package that provides it.
const fn linker(p: Platform) -> Option<(&'static str, &'static str)> {
    match p {
        Platform::X86_64Linux => None,
        Platform::X86_64Windows => {
            Some(("x86_64-w64-mingw32-gcc-posix", "gcc-mingw-w64-x86-64-posix"))
        }
        Platform::Aarch64Linux => {
            Some(("aarch64-linux-gnu-gcc", "gcc-aarch64-linux-gnu libc6-dev-arm64-cross"))
        }
    }
}

/// What `--platforms` asked for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Selection {
    /// Every platform the machine can build.
    Available,
    /// Exactly these (sorted, no duplicates).
    Exactly(Vec<Platform>),
}

/// Parses LIST.
///
/// # Errors
/// An unknown name or an empty list.
pub fn parse_list(list: Option<&str>) -> Result<Selection> {
    let Some(list) = list.filter(|l| *l != "available") else {
        return Ok(Selection::Available);
    };
    let mut out = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let Some(p) = Platform::from_name(name) else {
            let known: Vec<&str> = Platform::ALL.iter().map(|p| p.name()).collect();
            bail!("unknown platform `{name}` (known: {}, or `available`)", known.join(", "));
        };
        out.push(p);
    }
    if out.is_empty() {
        bail!("--platforms: empty list");
    }
    out.sort();
    out.dedup();
    Ok(Selection::Exactly(out))
}

/// Why this machine cannot build `p` (`None`: it can).
fn missing(p: Platform) -> Option<String> {
    if p == Platform::X86_64Linux && !(cfg!(target_os = "linux") && cfg!(target_arch = "x86_64")) {
        return Some(
            "the FMUs' host platform must be x86_64 Linux (the describe binaries run here)".into(),
        );
    }
    let sysroot = Command::new("rustc").args(["--print", "sysroot"]).output().ok()?;
    let sysroot = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim());
    let std_dir = sysroot.join("lib/rustlib").join(p.rust_target()).join("lib");
    if !std_dir.is_dir() {
        return Some(format!(
            "the Rust standard library for {t} is not installed (rustup target add {t})",
            t = p.rust_target()
        ));
    }
    if let Some((cmd, package)) = linker(p) {
        let found = std::env::var_os("PATH")
            .is_some_and(|path| std::env::split_paths(&path).any(|d| d.join(cmd).is_file()));
        if !found {
            return Some(format!("no linker `{cmd}` on PATH (Debian: apt-get install {package})"));
        }
    }
    None
}

/// The platforms to build, after checking the machine.
///
/// # Errors
/// A platform named explicitly that cannot be built; nothing buildable at all.
pub fn resolve(sel: &Selection) -> Result<Vec<Platform>> {
    match sel {
        Selection::Exactly(ps) => {
            for &p in ps {
                if let Some(why) = missing(p) {
                    bail!("cannot build for {} ({}): {why}", p.name(), p.rust_target());
                }
            }
            Ok(ps.clone())
        }
        Selection::Available => {
            let mut ok = Vec::new();
            for p in Platform::ALL {
                match missing(p) {
                    None => ok.push(p),
                    Some(why) => println!("skipped {} ({}): {why}", p.name(), p.rust_target()),
                }
            }
            if ok.is_empty() {
                bail!("this machine can build the FMUs for no platform");
            }
            Ok(ok)
        }
    }
}

/// Builds and bundles; prints one line per archive with its size.
///
/// # Errors
/// Build failures, a modelDescription that differs from the committed one, I/O.
pub fn build(sel: &Selection, out_dir: Option<PathBuf>, test_hooks: bool) -> Result<()> {
    let platforms = resolve(sel)?;
    let root = crate::root();
    let target = crate::target_dir();
    let out_dir = out_dir.unwrap_or_else(|| target.join("fmu-dist"));
    let fmus = crate::fmus();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());

    // The describe binaries of the host (dev profile, as `cargo xtask fmu` builds them).
    let mut describe = Command::new(&cargo);
    describe.current_dir(&root).args(["build", "--locked", "--bins"]);
    // The libraries for every platform in one invocation (cargo builds the targets in
    // parallel and shares the host build scripts and proc macros).
    let mut libs = Command::new(&cargo);
    libs.current_dir(&root).args(["build", "--locked", "--lib", "--profile", "dist"]);
    for f in &fmus {
        describe.args(["-p", f.package.as_str()]);
        libs.args(["-p", f.package.as_str()]);
    }
    for p in &platforms {
        libs.args(["--target", p.rust_target()]);
    }
    if test_hooks {
        let features: Vec<String> =
            fmus.iter().map(|f| format!("{}/test-hooks", f.package)).collect();
        describe.args(["--features", &features.join(",")]);
        libs.args(["--features", &features.join(",")]);
    }
    for (what, cmd) in [("describe binaries", &mut describe), ("FMU libraries", &mut libs)] {
        let status = cmd.status().with_context(|| format!("running cargo build ({what})"))?;
        if !status.success() {
            bail!("cargo build of the {what} failed");
        }
    }

    println!("{:<12} {:<5} {:>10}  binaries", "FMU", "FMI", "size");
    for f in &fmus {
        let describe = target.join("debug").join(format!("describe-{}", f.identifier));
        let readme = format!(
            "{id}: an FMU of uavtrack (FMI 3.0 and 2.0 from one binary).\n\
             Parameters, inputs and outputs: modelDescription.xml (units, ranges, descriptions).\n\
             Binaries: {list}.\n",
            id = f.identifier,
            list = platforms.iter().map(|p| p.rust_target()).collect::<Vec<_>>().join(", ")
        );
        let lib_paths: Vec<(Platform, PathBuf)> = platforms
            .iter()
            .map(|&p| {
                (p, target.join(p.rust_target()).join("dist").join(p.cargo_file_name(&f.lib)))
            })
            .collect();
        for (layout, dir) in [(Layout::Fmi3, "fmi3"), (Layout::Fmi2, "fmi2")] {
            let xml = crate::describe_xml(&describe, dir)?;
            let committed = crate::description_path(&f.identifier, dir);
            if !test_hooks
                && std::fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str())
            {
                bail!(
                    "{}: the built modelDescription differs from the committed {} (run `cargo xtask fmu` and commit it)",
                    f.identifier,
                    committed.display()
                );
            }
            let bins: Vec<(Platform, &Path)> = lib_paths
                .iter()
                .filter(|(p, _)| p.dir(layout).is_some())
                .map(|(p, path)| (*p, path.as_path()))
                .collect();
            let out = out_dir.join(dir).join(format!("{}.fmu", f.identifier));
            let readme = readme.as_bytes();
            bundle_fmu(layout, &f.identifier, &bins, &xml, &[], &[("readme.txt", readme)], &out)
                .with_context(|| format!("bundling {}", out.display()))?;
            let size = std::fs::metadata(&out)?.len();
            let names: Vec<&str> = bins.iter().filter_map(|(p, _)| p.dir(layout)).collect();
            println!(
                "{:<12} {:<5} {:>7} KiB  {}",
                f.identifier,
                if layout == Layout::Fmi3 { "3.0" } else { "2.0" },
                size.div_ceil(1024),
                names.join(" ")
            );
        }
    }
    println!("archives in {}", out_dir.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_parse() {
        assert_eq!(parse_list(None).unwrap(), Selection::Available);
        assert_eq!(parse_list(Some("available")).unwrap(), Selection::Available);
        assert_eq!(
            parse_list(Some("linux-arm,linux,windows,linux")).unwrap(),
            Selection::Exactly(vec![
                Platform::X86_64Linux,
                Platform::X86_64Windows,
                Platform::Aarch64Linux
            ])
        );
        let e = parse_list(Some("linux,macos")).unwrap_err().to_string();
        assert!(e.contains("unknown platform `macos`"), "{e}");
        assert!(parse_list(Some(",")).is_err());
    }

    #[test]
    fn the_host_platform_is_always_buildable_here() {
        assert_eq!(missing(Platform::X86_64Linux), None);
    }
}
