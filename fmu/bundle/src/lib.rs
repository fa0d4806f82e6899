//! Zips an FMU: `modelDescription.xml`, one shared library per platform under
//! `binaries/<platform>/<modelIdentifier>.<so|dll>`, and `resources/…` (and optional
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
    /// FMI 3.0 platform tuples: `binaries/x86_64-linux/<id>.so`, `x86_64-windows/<id>.dll`,
    /// `aarch64-linux/<id>.so`.
    Fmi3,
    /// FMI 2.0 platform folders: `binaries/linux64/<id>.so`, `win64/<id>.dll` (FMI 2.0
    /// defines no folder for 64-bit ARM).
    Fmi2,
}

impl Layout {
    /// The platform directory of the Linux x86-64 binary.
    #[must_use]
    pub const fn platform_dir(self) -> &'static str {
        match Platform::X86_64Linux.dir(self) {
            Some(d) => d,
            None => unreachable!(),
        }
    }
}

/// A platform the FMU binaries are built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Platform {
    /// 64-bit x86 Linux (glibc), Rust target `x86_64-unknown-linux-gnu`.
    X86_64Linux,
    /// 64-bit x86 Windows, Rust target `x86_64-pc-windows-gnu` (MinGW-w64; the DLLs import
    /// only Windows' own system DLLs).
    X86_64Windows,
    /// 64-bit ARM Linux (glibc), Rust target `aarch64-unknown-linux-gnu`.
    Aarch64Linux,
}

impl Platform {
    /// Every platform, in archive order.
    pub const ALL: [Self; 3] = [Self::X86_64Linux, Self::X86_64Windows, Self::Aarch64Linux];

    /// The short name `cargo xtask fmu --platforms` takes: `linux`, `windows`, `linux-arm`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::X86_64Linux => "linux",
            Self::X86_64Windows => "windows",
            Self::Aarch64Linux => "linux-arm",
        }
    }

    /// The platform of a short name ([`Platform::name`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The Rust target triple.
    #[must_use]
    pub const fn rust_target(self) -> &'static str {
        match self {
            Self::X86_64Linux => "x86_64-unknown-linux-gnu",
            Self::X86_64Windows => "x86_64-pc-windows-gnu",
            Self::Aarch64Linux => "aarch64-unknown-linux-gnu",
        }
    }

    /// The folder under `binaries/` in `layout`, `None` where that FMI version defines none.
    #[must_use]
    pub const fn dir(self, layout: Layout) -> Option<&'static str> {
        match (layout, self) {
            (Layout::Fmi3, Self::X86_64Linux) => Some("x86_64-linux"),
            (Layout::Fmi3, Self::X86_64Windows) => Some("x86_64-windows"),
            (Layout::Fmi3, Self::Aarch64Linux) => Some("aarch64-linux"),
            (Layout::Fmi2, Self::X86_64Linux) => Some("linux64"),
            (Layout::Fmi2, Self::X86_64Windows) => Some("win64"),
            (Layout::Fmi2, Self::Aarch64Linux) => None,
        }
    }

    /// The shared-library file extension: `so` or `dll`.
    #[must_use]
    pub const fn extension(self) -> &'static str {
        match self {
            Self::X86_64Linux | Self::Aarch64Linux => "so",
            Self::X86_64Windows => "dll",
        }
    }

    /// The file cargo writes for the cdylib crate whose library is named `lib`:
    /// `lib<lib>.so` or `<lib>.dll`.
    #[must_use]
    pub fn cargo_file_name(self, lib: &str) -> String {
        match self {
            Self::X86_64Linux | Self::Aarch64Linux => format!("lib{lib}.so"),
            Self::X86_64Windows => format!("{lib}.dll"),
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
    /// A binary for a platform the layout defines no folder for, the same platform twice,
    /// or no binary at all.
    BadBinaries(String),
}

impl std::fmt::Display for BundleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io(e) => write!(f, "I/O: {e}"),
            Self::Zip(e) => write!(f, "zip: {e}"),
            Self::BadResourcePath(p) => write!(f, "bad resource path \"{p}\""),
            Self::BadBinaries(why) => write!(f, "binaries: {why}"),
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

/// Writes the `.fmu` archive `out_path` (parent directories are created) with the shared
/// libraries `binaries` (`(platform, path of the built library)`, at least one, each
/// platform once and defined by `layout`, written in [`Platform::ALL`] order).
/// `resources` and `documentation` are `(path relative to resources/ or documentation/,
/// bytes)`.
///
/// # Errors
/// I/O and zip errors, bad relative paths, bad binaries.
pub fn bundle_fmu(
    layout: Layout,
    model_identifier: &str,
    binaries: &[(Platform, &Path)],
    model_description_xml: &str,
    resources: &[(&str, &[u8])],
    documentation: &[(&str, &[u8])],
    out_path: &Path,
) -> Result<(), BundleError> {
    for (p, _) in resources.iter().chain(documentation) {
        check_rel(p)?;
    }
    let mut sorted: Vec<(Platform, &Path)> = binaries.to_vec();
    sorted.sort_by_key(|(p, _)| *p);
    if sorted.is_empty() {
        return Err(BundleError::BadBinaries("none given".to_owned()));
    }
    if sorted.windows(2).any(|w| w[0].0 == w[1].0) {
        return Err(BundleError::BadBinaries("a platform given twice".to_owned()));
    }
    let mut libs = Vec::with_capacity(sorted.len());
    for (platform, path) in sorted {
        let Some(dir) = platform.dir(layout) else {
            return Err(BundleError::BadBinaries(format!(
                "{layout:?} defines no binaries folder for {}",
                platform.rust_target()
            )));
        };
        let name = format!("binaries/{dir}/{model_identifier}.{}", platform.extension());
        libs.push((name, std::fs::read(path)?));
    }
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
    for (name, lib) in &libs {
        z.start_file(name.as_str(), opts.unix_permissions(0o755))?;
        z.write_all(lib)?;
    }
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
        let dll = dir.join("x.dll");
        std::fs::write(&dll, b"MZ fake").unwrap();
        let out = dir.join("x.fmu");
        let names = |out: &Path| -> Vec<String> {
            let mut z = zip::ZipArchive::new(std::fs::File::open(out).unwrap()).unwrap();
            (0..z.len()).map(|i| z.by_index(i).unwrap().name().to_owned()).collect()
        };
        let linux = [(Platform::X86_64Linux, lib.as_path())];
        bundle_fmu(Layout::Fmi2, "x", &linux, "<x/>", &[("a/b.csv", b"1,2")], &[], &out).unwrap();
        assert_eq!(
            names(&out),
            ["modelDescription.xml", "binaries/linux64/x.so", "resources/a/b.csv"]
        );
        assert!(matches!(
            bundle_fmu(Layout::Fmi3, "x", &linux, "", &[("../e", b"")], &[], &out),
            Err(BundleError::BadResourcePath(_))
        ));

        // Every platform, given in any order, lands in the standard's folders in one order.
        let all = [
            (Platform::Aarch64Linux, lib.as_path()),
            (Platform::X86_64Windows, dll.as_path()),
            (Platform::X86_64Linux, lib.as_path()),
        ];
        bundle_fmu(Layout::Fmi3, "x", &all, "<x/>", &[], &[], &out).unwrap();
        assert_eq!(
            names(&out),
            [
                "modelDescription.xml",
                "binaries/x86_64-linux/x.so",
                "binaries/x86_64-windows/x.dll",
                "binaries/aarch64-linux/x.so"
            ]
        );
        // FMI 2.0 has no aarch64 folder: refused, not silently dropped.
        let e = bundle_fmu(Layout::Fmi2, "x", &all, "<x/>", &[], &[], &out).unwrap_err();
        assert!(e.to_string().contains("aarch64-unknown-linux-gnu"), "{e}");
        bundle_fmu(Layout::Fmi2, "x", &all[1..], "<x/>", &[], &[], &out).unwrap();
        assert_eq!(
            names(&out),
            ["modelDescription.xml", "binaries/linux64/x.so", "binaries/win64/x.dll"]
        );
        let twice =
            [(Platform::X86_64Linux, lib.as_path()), (Platform::X86_64Linux, lib.as_path())];
        assert!(matches!(
            bundle_fmu(Layout::Fmi3, "x", &twice, "", &[], &[], &out),
            Err(BundleError::BadBinaries(_))
        ));
        assert!(matches!(
            bundle_fmu(Layout::Fmi3, "x", &[], "", &[], &[], &out),
            Err(BundleError::BadBinaries(_))
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn platform_names_round_trip() {
        for p in Platform::ALL {
            assert_eq!(Platform::from_name(p.name()), Some(p));
        }
        assert_eq!(Platform::from_name("macos"), None);
        assert_eq!(Platform::X86_64Windows.cargo_file_name("tracker"), "tracker.dll");
        assert_eq!(Platform::Aarch64Linux.cargo_file_name("tracker"), "libtracker.so");
        assert_eq!(Layout::Fmi3.platform_dir(), "x86_64-linux");
        assert_eq!(Layout::Fmi2.platform_dir(), "linux64");
    }
}
