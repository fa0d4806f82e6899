//! Zips an FMU: `modelDescription.xml`, the shared library under
//! `binaries/<platform>/<modelIdentifier>.so`, and `resources/…` (and optional
//! `documentation/…`) into a `.fmu` archive, in the FMI 3.0 or FMI 2.0 layout.
//!
//! It knows nothing about models or the export layer (it takes the XML as a string),
//! so the zip dependency never reaches an FMU binary. Archives are deterministic:
//! fixed entry order and a fixed timestamp.

use std::io::Write;
use std::path::Path;

/// The FMI version of the archive layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// `binaries/x86_64-linux/<id>.so`.
    Fmi3,
    /// `binaries/linux64/<id>.so`.
    Fmi2,
}

impl Layout {
    /// The platform directory of the Linux x86-64 binary.
    #[must_use]
    pub const fn platform_dir(self) -> &'static str {
        match self {
            Self::Fmi3 => "x86_64-linux",
            Self::Fmi2 => "linux64",
        }
    }
}

/// Errors of [`bundle_fmu`].
#[derive(Debug)]
pub enum BundleError {
    /// Reading the library or writing the archive failed.
    Io(std::io::Error),
    /// The zip writer failed.
    Zip(zip::result::ZipError),
    /// A resource path is absolute, empty, or contains `..` / backslashes.
    BadResourcePath(String),
}

impl std::fmt::Display for BundleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io(e) => write!(f, "I/O: {e}"),
            Self::Zip(e) => write!(f, "zip: {e}"),
            Self::BadResourcePath(p) => write!(f, "bad resource path \"{p}\""),
        }
    }
}

impl std::error::Error for BundleError {}

impl From<std::io::Error> for BundleError {
    fn from(e: std::io::Error) -> Self {
        Self::Io(e)
    }
}

impl From<zip::result::ZipError> for BundleError {
    fn from(e: zip::result::ZipError) -> Self {
        Self::Zip(e)
    }
}

fn check_rel(p: &str) -> Result<(), BundleError> {
    if p.is_empty() || p.starts_with('/') || p.contains('\\') || p.split('/').any(|c| c == "..") {
        return Err(BundleError::BadResourcePath(p.to_owned()));
    }
    Ok(())
}

/// Writes the `.fmu` archive `out_path` (parent directories are created).
/// `resources` and `documentation` are `(path relative to resources/ or
/// documentation/, bytes)`.
///
/// # Errors
/// I/O and zip errors, bad relative paths.
pub fn bundle_fmu(
    layout: Layout,
    model_identifier: &str,
    cdylib_path: &Path,
    model_description_xml: &str,
    resources: &[(&str, &[u8])],
    documentation: &[(&str, &[u8])],
    out_path: &Path,
) -> Result<(), BundleError> {
    for (p, _) in resources.iter().chain(documentation) {
        check_rel(p)?;
    }
    let lib = std::fs::read(cdylib_path)?;
    if let Some(dir) = out_path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let file = std::fs::File::create(out_path)?;
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    z.start_file("modelDescription.xml", opts)?;
    z.write_all(model_description_xml.as_bytes())?;
    z.start_file(
        format!("binaries/{}/{model_identifier}.so", layout.platform_dir()),
        opts.unix_permissions(0o755),
    )?;
    z.write_all(&lib)?;
    for (dir, files) in [("resources", resources), ("documentation", documentation)] {
        for (p, bytes) in files {
            z.start_file(format!("{dir}/{p}"), opts)?;
            z.write_all(bytes)?;
        }
    }
    z.finish()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_and_bad_paths() {
        let dir = std::env::temp_dir().join(format!("uavtrack-bundle-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let lib = dir.join("libx.so");
        std::fs::write(&lib, b"\x7fELF fake").unwrap();
        let out = dir.join("x.fmu");
        bundle_fmu(Layout::Fmi2, "x", &lib, "<x/>", &[("a/b.csv", b"1,2")], &[], &out).unwrap();
        let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let names: Vec<String> =
            (0..z.len()).map(|i| z.by_index(i).unwrap().name().to_owned()).collect();
        assert_eq!(names, ["modelDescription.xml", "binaries/linux64/x.so", "resources/a/b.csv"]);
        assert!(matches!(
            bundle_fmu(Layout::Fmi3, "x", &lib, "", &[("../e", b"")], &[], &out),
            Err(BundleError::BadResourcePath(_))
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
