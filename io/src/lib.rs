//! Bounded reading of the files uavtrack is given: the one place where the FMUs, the
//! master and the analyzer open an input.
//!
//! A path pointed at the wrong file — `/dev/zero`, a multi-gigabyte file, a FIFO nobody
//! writes to — must be refused at once with a message naming the file and the limit,
//! never read into memory until the machine runs out (an FMU must never take its host
//! process down). The rules:
//!
//! - **Regular files only.** A directory, FIFO (named pipe), socket, character or block
//!   device is refused before it is opened: its type is read with `stat`, which never
//!   blocks, and the file is then opened with `O_NONBLOCK | O_NOCTTY` and its type
//!   checked again on the open handle, so a file swapped for a FIFO in between cannot
//!   block the open either. Nothing is ever read from a pipe, so no read waits for a
//!   writer (there is no timeout to tune). Symbolic links are followed. To feed a pipe's
//!   output, write it to a file first. (A regular file on a hung network file system can
//!   still block in the kernel; that is outside what a process can bound.)
//! - **Whole-file reads** ([`read`], [`read_to_string`]) check the size the file system
//!   reports against the limit before allocating anything, then read at most limit + 1
//!   bytes, so a file that grows while being read (or reports size 0, as `/proc` files
//!   do) is refused too. A sparse file (`truncate -s 5G`) is refused by its size alone.
//! - **Line-by-line reads** ([`Lines`]) hold one line at a time: a line longer than its
//!   limit is refused after limit + 1 bytes (a file of one endless line, a sparse file of
//!   zero bytes), and so is a file with more lines than its limit. Lines must be UTF-8;
//!   `\n` and `\r\n` ends are accepted, as by [`str::lines`].
//!
//! Every error is an [`InputError`]: what the input is (`scenario file`, `csv_path`,
//! `targets CSV`), its path, the problem with the limit it broke, and how to raise the
//! limit where raising makes sense (the caller attaches that hint).
//!
//! # The limits
//!
//! | input | read | limit | raised by |
//! |---|---|---|---|
//! | scenario TOML (`uavtrack simulate FILE`, `fmu-master`) | whole file | [`limits::SCENARIO_BYTES`] = 1 MiB | — (a scenario is a few kB) |
//! | targets CSV of the `targets` FMU (`csv_path`) | line by line | [`limits::CSV_LINES`] = 1,000,000 lines (header and blank lines count), [`limits::LINE_BYTES`] = 64 KiB per line; 100,000 distinct target ids (`uavtrack_models::tracking::targets::CsvParser`) | the FMU parameter `csv_max_rows` (scenario key `targets.csv_max_rows`) |
//! | targets CSV of the analyzer (`uavtrack analyze --targets-csv`) | line by line | the same lines and line length; `kind` at most 64 bytes, 1,024 distinct kinds | `--targets-csv-max-rows N` |
//! | sweep shard tables (`uavtrack merge`) | whole file | [`limits::SWEEP_TABLE_BYTES`] = 256 MiB each | — |
//! | serialized FMU state (`fmi3DeserializeFMUState`, `fmi2DeSerializeFMUstate`) | bytes in the master's memory | `uavtrack_fmu_export::MAX_SERIALIZED_STATE_BYTES` = 1 GiB, checked before a byte is read; every count inside checked against the bytes left | — |
//! | MCAP logs (`uavtrack analyze`, `info`) | streamed chunk by chunk (the analyzer's reader) | regular files only; record lengths checked by the reader | — |
//!
//! The `.fmu` archives opened by the master's import side are opened through [`open`]
//! (regular files only); their extraction is bounded there (`uavtrack_master::fmu`:
//! 1 GiB extracted, 100,000 entries, a 64 MiB `modelDescription.xml`).
//!
//! ```
//! use std::io::Write as _;
//! let mut f = tempfile::NamedTempFile::new().unwrap();
//! writeln!(f, "t_s,target_id\n0,1").unwrap();
//! let text = uavtrack_io::read_to_string(f.path(), "table", 1024).unwrap();
//! assert_eq!(text.lines().count(), 2);
//! let e = uavtrack_io::read_to_string(f.path(), "table", 4).unwrap_err();
//! assert!(e.to_string().contains("more than the limit of 4 bytes"), "{e}");
//! assert!(uavtrack_io::read_to_string("/dev/zero", "table", 4)
//!     .unwrap_err()
//!     .to_string()
//!     .contains("not a regular file but a character device"));
//! ```

use std::fmt;
use std::fs::{File, Metadata};
use std::io::{self, BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

/// The documented limits (see the crate doc's table).
pub mod limits {
    /// Largest scenario TOML file, bytes (1 MiB; the built-ins are about 4 kB).
    pub const SCENARIO_BYTES: u64 = 1 << 20;
    /// Longest line of a CSV input, bytes, without its line end (64 KiB).
    pub const LINE_BYTES: usize = 64 << 10;
    /// Default most lines of a targets CSV, header and blank lines included (1,000,000:
    /// about 24 MB of samples once parsed; a 10 Hz recording of 20 targets for 80 min).
    pub const CSV_LINES: u64 = 1_000_000;
    /// Largest sweep shard table read by `uavtrack merge`, bytes (256 MiB).
    pub const SWEEP_TABLE_BYTES: u64 = 256 << 20;
}

/// What a path that is not a regular file is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A directory.
    Directory,
    /// A FIFO (named pipe), including `/dev/fd/N` of a shell pipe.
    Fifo,
    /// A Unix socket.
    Socket,
    /// A character device (`/dev/zero`, `/dev/urandom`, a terminal).
    CharDevice,
    /// A block device (a disk).
    BlockDevice,
    /// Anything else that is not a regular file.
    Other,
}

impl FileKind {
    fn of(meta: &Metadata) -> Option<Self> {
        let t = meta.file_type();
        if t.is_file() {
            return None;
        }
        if t.is_dir() {
            return Some(Self::Directory);
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt as _;
            if t.is_fifo() {
                return Some(Self::Fifo);
            }
            if t.is_socket() {
                return Some(Self::Socket);
            }
            if t.is_char_device() {
                return Some(Self::CharDevice);
            }
            if t.is_block_device() {
                return Some(Self::BlockDevice);
            }
        }
        Some(Self::Other)
    }
}

impl fmt::Display for FileKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Directory => "a directory",
            Self::Fifo => "a FIFO (named pipe)",
            Self::Socket => "a socket",
            Self::CharDevice => "a character device",
            Self::BlockDevice => "a block device",
            Self::Other => "not a file",
        })
    }
}

/// What is wrong with an input.
#[derive(Debug)]
#[non_exhaustive]
pub enum Problem {
    /// The file cannot be opened (missing, no permission, ...).
    Open(io::Error),
    /// Reading failed.
    Read(io::Error),
    /// Not a regular file.
    NotRegular(FileKind),
    /// Larger than the limit. `size` is what the file system reports, or `None` when the
    /// file grew past the limit while being read.
    TooLarge {
        /// Reported size, bytes.
        size: Option<u64>,
        /// The limit, bytes.
        limit: u64,
    },
    /// A line longer than the limit (1-based line number).
    LineTooLong {
        /// The line.
        line: u64,
        /// The limit, bytes.
        limit: usize,
    },
    /// More lines than the limit.
    TooManyLines {
        /// The limit.
        limit: u64,
    },
    /// Not UTF-8 text (1-based line of the first bad byte).
    NotUtf8 {
        /// The line.
        line: u64,
    },
}

fn human(bytes: u64) -> String {
    const UNITS: [(&str, u64); 3] = [("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)];
    for (unit, size) in UNITS {
        if bytes >= size {
            let v = bytes as f64 / size as f64;
            return if bytes % size == 0 {
                format!("{v:.0} {unit}")
            } else {
                format!("{v:.1} {unit}")
            };
        }
    }
    format!("{bytes} bytes")
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Open(e) => write!(f, "cannot open it: {e}"),
            Self::Read(e) => write!(f, "cannot read it: {e}"),
            Self::NotRegular(kind) => write!(
                f,
                "not a regular file but {kind} (inputs are read from regular files only; \
                 write a pipe's output to a file first)"
            ),
            Self::TooLarge { size: Some(size), limit } => write!(
                f,
                "{size} bytes ({}), more than the limit of {limit} bytes ({})",
                human(*size),
                human(*limit)
            ),
            Self::TooLarge { size: None, limit } => write!(
                f,
                "grew past the limit of {limit} bytes ({}) while being read",
                human(*limit)
            ),
            Self::LineTooLong { line, limit } => write!(
                f,
                "line {line} is longer than the limit of {limit} bytes ({}) per line \
                 (not a text file of short lines?)",
                human(*limit as u64)
            ),
            Self::TooManyLines { limit } => write!(f, "more than the limit of {limit} lines"),
            Self::NotUtf8 { line } => write!(f, "line {line} is not UTF-8 text"),
        }
    }
}

/// An input that was refused or could not be read: what, where, why, and how to raise the
/// limit when there is a way.
#[derive(Debug)]
pub struct InputError {
    what: String,
    path: PathBuf,
    problem: Problem,
    hint: Option<String>,
}

impl InputError {
    /// An error about the input `what` (e.g. `scenario file`) at `path`.
    #[must_use]
    pub fn new(what: impl Into<String>, path: impl Into<PathBuf>, problem: Problem) -> Self {
        Self { what: what.into(), path: path.into(), problem, hint: None }
    }

    /// Adds how to raise the limit ("raise it with the parameter csv_max_rows"), shown after
    /// the problem. Only sensible for [`InputError::is_limit`] errors.
    #[must_use]
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }

    /// The input's path.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What is wrong.
    #[must_use]
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The problem and the hint without what and where, e.g. to follow a caller's own
    /// `path:` prefix.
    #[must_use]
    pub fn detail(&self) -> String {
        match &self.hint {
            Some(h) => format!("{}; {h}", self.problem),
            None => self.problem.to_string(),
        }
    }

    /// What is wrong, by value (e.g. to keep the [`io::Error`] of [`Problem::Open`]).
    #[must_use]
    pub fn into_problem(self) -> Problem {
        self.problem
    }

    /// Whether the file does not exist.
    #[must_use]
    pub fn is_not_found(&self) -> bool {
        matches!(&self.problem, Problem::Open(e) if e.kind() == io::ErrorKind::NotFound)
    }

    /// Whether a size, line-length or line-count limit was exceeded.
    #[must_use]
    pub fn is_limit(&self) -> bool {
        matches!(
            self.problem,
            Problem::TooLarge { .. } | Problem::LineTooLong { .. } | Problem::TooManyLines { .. }
        )
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} `{}`: {}", self.what, self.path.display(), self.problem)?;
        if let Some(h) = &self.hint {
            write!(f, "; {h}")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.problem {
            Problem::Open(e) | Problem::Read(e) => Some(e),
            _ => None,
        }
    }
}

#[cfg(unix)]
fn open_flags(o: &mut std::fs::OpenOptions) {
    use std::os::unix::fs::OpenOptionsExt as _;
    // O_NONBLOCK: an open of a FIFO without writer returns at once instead of waiting (on a
    // regular file the flag has no effect). O_NOCTTY: a terminal never becomes ours.
    o.custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY);
}

#[cfg(not(unix))]
fn open_flags(_: &mut std::fs::OpenOptions) {}

/// Opens `path` for reading if it is a regular file (see the crate doc), with its size in
/// bytes as the file system reports it. Never blocks on a FIFO or device.
///
/// # Errors
/// [`Problem::Open`] (missing, no permission) or [`Problem::NotRegular`].
pub fn open(path: impl AsRef<Path>, what: &str) -> Result<(File, u64), InputError> {
    let path = path.as_ref();
    let err = |p| InputError::new(what, path, p);
    let meta = std::fs::metadata(path).map_err(|e| err(Problem::Open(e)))?;
    if let Some(kind) = FileKind::of(&meta) {
        return Err(err(Problem::NotRegular(kind)));
    }
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    open_flags(&mut o);
    let file = o.open(path).map_err(|e| err(Problem::Open(e)))?;
    // Again on the handle: the path may have been replaced since the stat.
    let meta = file.metadata().map_err(|e| err(Problem::Open(e)))?;
    if let Some(kind) = FileKind::of(&meta) {
        return Err(err(Problem::NotRegular(kind)));
    }
    Ok((file, meta.len()))
}

/// The whole of a regular file of at most `max_bytes` bytes.
///
/// # Errors
/// As [`open`]; [`Problem::TooLarge`] before anything is read when the reported size is
/// above the limit, or when more than `max_bytes` bytes turn out to be there;
/// [`Problem::Read`].
pub fn read(path: impl AsRef<Path>, what: &str, max_bytes: u64) -> Result<Vec<u8>, InputError> {
    let path = path.as_ref();
    let err = |p| InputError::new(what, path, p);
    let (file, size) = open(path, what)?;
    if size > max_bytes {
        return Err(err(Problem::TooLarge { size: Some(size), limit: max_bytes }));
    }
    // The reported size is a hint (0 for /proc files); never trust it beyond the limit.
    let mut out = Vec::with_capacity(usize::try_from(size).unwrap_or(0).saturating_add(1));
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut out)
        .map_err(|e| err(Problem::Read(e)))?;
    if out.len() as u64 > max_bytes {
        return Err(err(Problem::TooLarge { size: None, limit: max_bytes }));
    }
    Ok(out)
}

/// Like [`read`], as UTF-8 text.
///
/// # Errors
/// As [`read`]; [`Problem::NotUtf8`] naming the line of the first bad byte.
pub fn read_to_string(
    path: impl AsRef<Path>,
    what: &str,
    max_bytes: u64,
) -> Result<String, InputError> {
    let path = path.as_ref();
    let bytes = read(path, what, max_bytes)?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count() as u64;
        InputError::new(what, path, Problem::NotUtf8 { line })
    })
}

/// Limits of a line-by-line read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LineLimits {
    /// Longest line, bytes, without its line end.
    pub max_line_bytes: usize,
    /// Most lines (blank ones included).
    pub max_lines: u64,
    /// How to raise `max_lines`, added to a [`Problem::TooManyLines`] error.
    pub lines_hint: Option<String>,
}

impl Default for LineLimits {
    /// [`limits::LINE_BYTES`] and [`limits::CSV_LINES`], no hint.
    fn default() -> Self {
        Self { max_line_bytes: limits::LINE_BYTES, max_lines: limits::CSV_LINES, lines_hint: None }
    }
}

/// Reads text one line at a time within [`LineLimits`]; memory is bounded by the longest
/// line allowed, whatever the file. Lines are numbered from 1, like
/// [`str::lines`] (a last line without line end counts; `\r\n` is accepted).
///
/// ```
/// let mut lines = uavtrack_io::Lines::new(&b"a\r\n\nbb"[..], "text", "<memory>", Default::default());
/// assert_eq!(lines.next_line().unwrap(), Some("a"));
/// assert_eq!(lines.next_line().unwrap(), Some(""));
/// assert_eq!(lines.next_line().unwrap(), Some("bb"));
/// assert_eq!(lines.line_number(), 3);
/// assert_eq!(lines.next_line().unwrap(), None);
/// ```
#[derive(Debug)]
pub struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    line: u64,
    limits: LineLimits,
    what: String,
    path: PathBuf,
    done: bool,
}

impl Lines<BufReader<File>> {
    /// Opens a regular file (see [`open`]) to read it line by line.
    ///
    /// # Errors
    /// As [`open`].
    pub fn open(
        path: impl AsRef<Path>,
        what: &str,
        limits: LineLimits,
    ) -> Result<Self, InputError> {
        let path = path.as_ref();
        let (file, _) = open(path, what)?;
        Ok(Self::new(BufReader::with_capacity(64 << 10, file), what, path, limits))
    }
}

impl<R: BufRead> Lines<R> {
    /// Lines of any buffered reader; `what` and `path` name it in errors.
    pub fn new(reader: R, what: &str, path: impl Into<PathBuf>, limits: LineLimits) -> Self {
        Self {
            reader,
            buf: Vec::new(),
            line: 0,
            limits,
            what: what.to_owned(),
            path: path.into(),
            done: false,
        }
    }

    fn err(&self, problem: Problem) -> InputError {
        InputError::new(self.what.clone(), self.path.clone(), problem)
    }

    /// The 1-based number of the line last returned (0 before the first).
    #[must_use]
    pub fn line_number(&self) -> u64 {
        self.line
    }

    /// The next line without its line end, `None` at the end of the input.
    ///
    /// # Errors
    /// [`Problem::LineTooLong`] as soon as the line exceeds the limit,
    /// [`Problem::TooManyLines`] when a line beyond the limit starts, [`Problem::NotUtf8`],
    /// [`Problem::Read`]. After an error the reader returns `None`.
    pub fn next_line(&mut self) -> Result<Option<&str>, InputError> {
        if self.done {
            return Ok(None);
        }
        self.buf.clear();
        // The limit plus room for "\r".
        let cap = self.limits.max_line_bytes.saturating_add(1);
        let mut ended = false;
        let mut any = false;
        loop {
            let chunk = match self.reader.fill_buf() {
                Ok(c) => c,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => {
                    self.done = true;
                    return Err(self.err(Problem::Read(e)));
                }
            };
            if chunk.is_empty() {
                break;
            }
            any = true;
            let (take, found) = match chunk.iter().position(|&b| b == b'\n') {
                Some(i) => (i, true),
                None => (chunk.len(), false),
            };
            if self.buf.len() + take > cap {
                self.done = true;
                return Err(self.err(Problem::LineTooLong {
                    line: self.line + 1,
                    limit: self.limits.max_line_bytes,
                }));
            }
            self.buf.extend_from_slice(&chunk[..take]);
            self.reader.consume(if found { take + 1 } else { take });
            if found {
                ended = true;
                break;
            }
        }
        if !any && !ended {
            self.done = true;
            return Ok(None);
        }
        if self.buf.last() == Some(&b'\r') {
            self.buf.pop();
        }
        if self.buf.len() > self.limits.max_line_bytes {
            self.done = true;
            return Err(self.err(Problem::LineTooLong {
                line: self.line + 1,
                limit: self.limits.max_line_bytes,
            }));
        }
        if self.line >= self.limits.max_lines {
            self.done = true;
            let mut e = self.err(Problem::TooManyLines { limit: self.limits.max_lines });
            if let Some(h) = &self.limits.lines_hint {
                e = e.with_hint(h.clone());
            }
            return Err(e);
        }
        self.line += 1;
        match std::str::from_utf8(&self.buf) {
            Ok(s) => Ok(Some(s)),
            Err(_) => {
                self.done = true;
                Err(self.err(Problem::NotUtf8 { line: self.line }))
            }
        }
    }
}

#[cfg(test)]
mod tests;
