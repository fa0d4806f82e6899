//! Where the `.fmu` archive of an instance is found.
//!
//! 1. The scenario's `fmu` is a path (it contains a path separator or ends in `.fmu`):
//!    that file, relative to the scenario file's directory when relative.
//! 2. Else `fmu` is a model identifier, looked up as `<dir>/fmi<version>/<id>.fmu` in the
//!    first of: the directory the caller passes (`--fmu-dir`), the environment variable
//!    `UAVTRACK_FMU_DIR`, or `target/fmu` of the build the running executable belongs to
//!    (the nearest ancestor directory of the executable named `target`, so
//!    `target/release/fmu-master`, `target/debug/uavtrack` and test binaries in
//!    `target/debug/deps/` all find `target/fmu`).
//!
//! There is no further fallback: a missing file is an error naming it, how its directory
//! was chosen, and that `cargo xtask fmu` builds the FMUs.

use std::path::{Path, PathBuf};

use crate::fmu::FmiVersion;

/// Environment variable naming the FMU directory (containing `fmi3/` and `fmi2/`).
pub const FMU_DIR_ENV: &str = "UAVTRACK_FMU_DIR";

/// An FMU that is not where it should be.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "instance `{instance}`: FMU not found: {} ({how}); run `cargo xtask fmu` (or `cargo xtask fmu --release`) to build the FMUs",
    path.display()
)]
pub struct NotFound {
    /// Instance name.
    pub instance: String,
    /// The path looked at.
    pub path: PathBuf,
    /// How that path was chosen.
    pub how: String,
}

/// Whether a scenario's `fmu` is a path rather than a model identifier.
#[must_use]
pub fn is_path(fmu: &str) -> bool {
    fmu.contains('/') || fmu.contains(std::path::MAIN_SEPARATOR) || fmu.ends_with(".fmu")
}

/// `target/fmu` of the build the running executable belongs to, if any.
#[must_use]
pub fn exe_fmu_dir() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    exe.ancestors()
        .skip(1)
        .find(|a| a.file_name().is_some_and(|n| n == "target"))
        .map(|t| t.join("fmu"))
}

/// The FMU directory: `explicit`, else `UAVTRACK_FMU_DIR`, else [`exe_fmu_dir`]; with a
/// description of the choice.
#[must_use]
pub fn fmu_dir(explicit: Option<&Path>) -> (Option<PathBuf>, String) {
    if let Some(d) = explicit {
        return (Some(d.to_owned()), "from the FMU directory given".to_owned());
    }
    if let Some(d) = std::env::var_os(FMU_DIR_ENV).filter(|d| !d.is_empty()) {
        return (Some(PathBuf::from(d)), format!("from {FMU_DIR_ENV}"));
    }
    match exe_fmu_dir() {
        Some(d) => (Some(d), "target/fmu next to the running executable".to_owned()),
        None => (
            None,
            format!(
                "no FMU directory given, {FMU_DIR_ENV} unset, and the executable is not inside a target/ directory"
            ),
        ),
    }
}

/// Resolves an instance's archive (see the module docs).
///
/// # Errors
/// [`NotFound`] when the file does not exist.
pub fn resolve(
    instance: &str,
    fmu: &str,
    version: FmiVersion,
    explicit_dir: Option<&Path>,
    scenario_dir: Option<&Path>,
) -> Result<PathBuf, NotFound> {
    let (path, how) = if is_path(fmu) {
        let p = Path::new(fmu);
        let p = match scenario_dir {
            Some(d) if p.is_relative() => d.join(p),
            _ => p.to_owned(),
        };
        (p, "the path in the scenario".to_owned())
    } else {
        let (dir, how) = fmu_dir(explicit_dir);
        let file = format!("{fmu}.fmu");
        let sub = format!("fmi{}", version.major());
        match dir {
            Some(d) => (d.join(sub).join(file), how),
            None => (PathBuf::from(sub).join(file), how),
        }
    };
    if path.is_file() {
        Ok(path)
    } else {
        Err(NotFound { instance: instance.to_owned(), path, how })
    }
}
