//! The `.fmu` archive: opened as a regular file within an entry limit, the modelDescription
//! read within a size limit, extraction into a directory bounded by bytes and confined to
//! it, and where the binary of this platform lives inside (`binaries/<platform>/`).

use std::io::Read as _;
use std::path::Path;

use super::{FmiVersion, FmuError, description, load_error};

/// The file name of the modelDescription inside an archive.
pub(super) const MODEL_DESCRIPTION: &str = "modelDescription.xml";

/// Largest modelDescription read, bytes (ours are a few hundred kB).
const MAX_MODEL_DESCRIPTION: u64 = 64 << 20;

/// Most bytes extracted from one `.fmu` archive, all entries together (1 GiB; the
/// project's FMUs are a few MB). The sizes the archive declares are summed and checked
/// before anything is written, and the bytes actually inflated are counted while writing,
/// so an archive that lies about its sizes (a zip bomb) is stopped at the limit too.
pub const MAX_EXTRACTED_BYTES: u64 = 1 << 30;

/// Most entries in one `.fmu` archive (100,000).
pub const MAX_ARCHIVE_ENTRIES: usize = 100_000;

pub(super) fn open_archive(path: &Path) -> Result<zip::ZipArchive<std::fs::File>, FmuError> {
    // A regular file only: a FIFO or device is refused before it is opened for reading.
    let (file, _) =
        uavtrack_io::open(path, "FMU archive").map_err(|e| load_error(path, e.detail()))?;
    let archive = zip::ZipArchive::new(file)
        .map_err(|e| load_error(path, format!("not a zip archive: {e}")))?;
    if archive.len() > MAX_ARCHIVE_ENTRIES {
        return Err(load_error(
            path,
            format!(
                "{} entries, more than the limit of {MAX_ARCHIVE_ENTRIES} entries in an FMU archive",
                archive.len()
            ),
        ));
    }
    Ok(archive)
}

/// Extracts an archive into `dir` within [`MAX_EXTRACTED_BYTES`]: entries with a path
/// leaving `dir` (absolute, `..`) are refused, and so is an archive that declares or
/// inflates to more than the limit (the partial extraction is left in `dir`, which the
/// caller removes).
pub(super) fn extract_bounded<R: std::io::Read + std::io::Seek>(
    path: &Path,
    archive: &mut zip::ZipArchive<R>,
    dir: &Path,
    limit_bytes: u64,
) -> Result<(), FmuError> {
    let entry_error =
        |name: &str, e: &dyn std::fmt::Display| load_error(path, format!("extracting {name}: {e}"));
    let too_big = |bytes: &str| {
        load_error(
            path,
            format!(
                "{bytes}, more than the limit of {limit_bytes} bytes extracted from an \
                 FMU archive (a zip bomb, or not an FMU)"
            ),
        )
    };
    let mut declared: u64 = 0;
    for i in 0..archive.len() {
        let e = archive.by_index_raw(i).map_err(|e| entry_error(&format!("entry {i}"), &e))?;
        declared = declared.saturating_add(e.size());
    }
    if declared > limit_bytes {
        return Err(too_big(&format!("the entries declare {declared} bytes uncompressed")));
    }
    let mut left = limit_bytes;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| entry_error(&format!("entry {i}"), &e))?;
        let name = entry.name().to_owned();
        let Some(relative) = entry.enclosed_name() else {
            return Err(load_error(path, format!("entry {name:?} has a path outside the archive")));
        };
        let out = dir.join(relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| entry_error(&name, &e))?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| entry_error(&name, &e))?;
        }
        let mut file = std::fs::File::create(&out).map_err(|e| entry_error(&name, &e))?;
        let written = std::io::copy(&mut (&mut entry).take(left + 1), &mut file)
            .map_err(|e| entry_error(&name, &e))?;
        if written > left {
            return Err(too_big(&format!(
                "{name} inflates past what is left of the limit (the archive declared {declared} bytes in all)"
            )));
        }
        left -= written;
    }
    Ok(())
}

pub(super) fn read_model_description(
    path: &Path,
    archive: &mut zip::ZipArchive<std::fs::File>,
) -> Result<String, FmuError> {
    let entry = archive.by_name(MODEL_DESCRIPTION).map_err(|e| match e {
        zip::result::ZipError::FileNotFound => {
            load_error(path, format!("the archive has no {MODEL_DESCRIPTION}"))
        }
        e => load_error(path, format!("{MODEL_DESCRIPTION}: {e}")),
    })?;
    let mut xml = String::new();
    entry
        .take(MAX_MODEL_DESCRIPTION + 1)
        .read_to_string(&mut xml)
        .map_err(|e| load_error(path, format!("{MODEL_DESCRIPTION}: {e}")))?;
    if xml.len() as u64 > MAX_MODEL_DESCRIPTION {
        return Err(load_error(
            path,
            format!("{MODEL_DESCRIPTION} is larger than {MAX_MODEL_DESCRIPTION} bytes"),
        ));
    }
    Ok(xml)
}

/// The FMI version declared by an archive's modelDescription.
///
/// # Errors
/// [`FmuError::Load`] when the archive or its modelDescription cannot be read.
pub fn peek_version(path: &Path) -> Result<FmiVersion, FmuError> {
    let xml = read_model_description(path, &mut open_archive(path)?)?;
    description::version(&xml).map_err(|e| load_error(path, format!("{MODEL_DESCRIPTION}: {e}")))
}

/// Extracts the `.fmu` archive at `path` into `dir`, within [`MAX_EXTRACTED_BYTES`] and
/// [`MAX_ARCHIVE_ENTRIES`], no entry leaving `dir` (for other importers of the workspace,
/// e.g. `uavtrack-fmu-check`).
///
/// # Errors
/// [`FmuError::Load`] naming what failed.
pub fn extract_archive(path: &Path, dir: &Path) -> Result<(), FmuError> {
    extract_bounded(path, &mut open_archive(path)?, dir, MAX_EXTRACTED_BYTES)
}

/// The binary directory of this platform: FMI 3.0 `<arch>-<os>`, FMI 2.0 `<os><bits>`.
#[must_use]
pub fn platform_dir(version: FmiVersion) -> Option<String> {
    let (os, arch) = (std::env::consts::OS, std::env::consts::ARCH);
    match version {
        FmiVersion::V3 => {
            let os = match os {
                "linux" => "linux",
                "macos" => "darwin",
                "windows" => "windows",
                _ => return None,
            };
            let arch = match arch {
                "x86_64" | "aarch64" => arch,
                "x86" => "x86",
                _ => return None,
            };
            Some(format!("{arch}-{os}"))
        }
        FmiVersion::V2 => match (os, arch) {
            ("linux", "x86_64") => Some("linux64".to_owned()),
            ("linux", "x86") => Some("linux32".to_owned()),
            ("macos", _) => Some("darwin64".to_owned()),
            ("windows", "x86_64") => Some("win64".to_owned()),
            ("windows", "x86") => Some("win32".to_owned()),
            _ => None,
        },
    }
}

/// `file://` URI of an absolute path (FMI 2.0 `fmuResourceLocation`): every byte but the
/// unreserved characters and `/` percent-encoded. A Windows path (`C:\dir\res`) becomes
/// `file:///C:/dir/res`: separators as `/`, the drive after a `/` with its colon kept.
pub fn file_uri(path: &Path) -> String {
    uri_of_bytes(path.as_os_str().as_encoded_bytes(), cfg!(windows))
}

fn uri_of_bytes(bytes: &[u8], windows: bool) -> String {
    let mut s = String::from("file://");
    let drive = windows && bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':';
    let bytes = if drive {
        s.push('/');
        s.push(char::from(bytes[0]));
        s.push(':');
        &bytes[2..]
    } else {
        bytes
    };
    for &b in bytes {
        if windows && b == b'\\' {
            s.push('/');
        } else if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            s.push(char::from(b));
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    /// An in-memory archive of (name, bytes) entries, stored (no compression).
    fn archive(entries: &[(&str, &[u8])]) -> zip::ZipArchive<std::io::Cursor<Vec<u8>>> {
        use std::io::Write as _;
        let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        for (name, bytes) in entries {
            w.start_file(*name, opts).unwrap();
            w.write_all(bytes).unwrap();
        }
        zip::ZipArchive::new(std::io::Cursor::new(w.finish().unwrap().into_inner())).unwrap()
    }

    #[test]
    fn extraction_is_bounded_and_stays_inside() {
        let path = std::path::Path::new("x.fmu");
        let dir = tempfile::tempdir().unwrap();
        let big = vec![0u8; 10_000];
        // Within the limit: every entry written, subfolders made.
        let mut ok = archive(&[("a.txt", b"abc"), ("resources/b.bin", &big)]);
        extract_bounded(path, &mut ok, dir.path(), 10_003).unwrap();
        assert_eq!(std::fs::read(dir.path().join("resources/b.bin")).unwrap(), big);
        // One byte over: refused from the declared sizes, naming the limit.
        let dir = tempfile::tempdir().unwrap();
        let e = extract_bounded(path, &mut ok, dir.path(), 10_002).unwrap_err();
        let e = e.to_string();
        assert!(e.contains("declare 10003 bytes") && e.contains("limit of 10002 bytes"), "{e}");
        assert!(std::fs::read_dir(dir.path()).unwrap().next().is_none(), "nothing written");
        // A path leaving the directory (zip slip) is refused.
        let mut evil = archive(&[("../evil.txt", b"x")]);
        let e = extract_bounded(path, &mut evil, dir.path(), 100).unwrap_err();
        assert!(e.to_string().contains("outside the archive"), "{e}");
    }

    use super::*;

    #[test]
    fn resource_uri_percent_encodes() {
        assert_eq!(file_uri(Path::new("/tmp/a b/ü~x")), "file:///tmp/a%20b/%C3%BC~x");
        assert_eq!(
            super::uri_of_bytes(br"C:\users\me\Temp\a b\resources", true),
            "file:///C:/users/me/Temp/a%20b/resources"
        );
        assert_eq!(super::uri_of_bytes(br"C:\x", false), "file://C%3A%5Cx");
    }

    #[test]
    fn this_platform_has_binary_directories() {
        if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
            assert_eq!(platform_dir(FmiVersion::V3).as_deref(), Some("x86_64-linux"));
            assert_eq!(platform_dir(FmiVersion::V2).as_deref(), Some("linux64"));
        }
    }
}
