use std::io::{BufReader, Read as _, Write as _};
use std::time::{Duration, Instant};

use super::*;

fn temp_with(bytes: &[u8]) -> tempfile::NamedTempFile {
    let mut f = tempfile::NamedTempFile::new().unwrap();
    f.write_all(bytes).unwrap();
    f.flush().unwrap();
    f
}

fn all_lines<R: BufRead>(mut l: Lines<R>) -> Result<Vec<String>, InputError> {
    let mut out = Vec::new();
    while let Some(s) = l.next_line()? {
        out.push(s.to_owned());
    }
    Ok(out)
}

fn lines_of(bytes: &[u8], limits: LineLimits) -> Result<Vec<String>, InputError> {
    all_lines(Lines::new(bytes, "test input", "<memory>", limits))
}

#[test]
fn whole_file_within_the_limit() {
    let f = temp_with(b"name = \"x\"\n");
    assert_eq!(read_to_string(f.path(), "scenario file", 11).unwrap(), "name = \"x\"\n");
    assert_eq!(read(f.path(), "scenario file", 100).unwrap().len(), 11);
    let e = read_to_string(f.path(), "scenario file", 10).unwrap_err();
    assert!(matches!(e.problem(), Problem::TooLarge { size: Some(11), limit: 10 }));
    assert!(e.is_limit() && !e.is_not_found());
    let msg = e.with_hint("raise it with --big").to_string();
    assert_eq!(
        msg,
        format!(
            "scenario file `{}`: 11 bytes (11 bytes), more than the limit of 10 bytes (10 bytes); raise it with --big",
            f.path().display()
        )
    );
}

#[test]
fn missing_file_and_directory() {
    let e = read("/no/such/file.toml", "scenario file", 10).unwrap_err();
    assert!(e.is_not_found(), "{e}");
    assert!(e.to_string().starts_with("scenario file `/no/such/file.toml`: cannot open it: "));
    let dir = tempfile::tempdir().unwrap();
    let e = read(dir.path(), "scenario file", 10).unwrap_err();
    assert!(matches!(e.problem(), Problem::NotRegular(FileKind::Directory)), "{e}");
    assert!(e.to_string().contains("not a regular file but a directory"), "{e}");
}

#[test]
fn dev_zero_is_refused_without_reading() {
    let t = Instant::now();
    for e in [
        read("/dev/zero", "x", u64::MAX).unwrap_err(),
        Lines::open("/dev/zero", "x", LineLimits::default()).unwrap_err(),
        open("/dev/null", "x").unwrap_err(),
    ] {
        assert!(matches!(e.problem(), Problem::NotRegular(FileKind::CharDevice)), "{e}");
        assert!(e.to_string().contains("character device"), "{e}");
    }
    assert!(t.elapsed() < Duration::from_secs(1));
}

#[test]
fn a_fifo_without_writer_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let st = std::process::Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(st.success());
    let t = Instant::now();
    let e = read_to_string(&fifo, "targets CSV", 1 << 20).unwrap_err();
    assert!(matches!(e.problem(), Problem::NotRegular(FileKind::Fifo)), "{e}");
    assert!(e.to_string().contains("FIFO (named pipe)"), "{e}");
    let e = Lines::open(&fifo, "targets CSV", LineLimits::default()).unwrap_err();
    assert!(matches!(e.problem(), Problem::NotRegular(FileKind::Fifo)), "{e}");
    assert!(t.elapsed() < Duration::from_secs(1));
}

#[test]
fn a_symlink_to_a_regular_file_is_followed_and_to_a_device_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = temp_with(b"ok\n");
    let good = dir.path().join("good");
    let bad = dir.path().join("bad");
    std::os::unix::fs::symlink(f.path(), &good).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &bad).unwrap();
    assert_eq!(read_to_string(&good, "x", 10).unwrap(), "ok\n");
    assert!(matches!(read(&bad, "x", 10).unwrap_err().problem(), Problem::NotRegular(_)));
}

#[test]
fn a_sparse_file_is_refused_by_its_size() {
    let f = tempfile::NamedTempFile::new().unwrap();
    f.as_file().set_len(5 << 30).unwrap(); // 5 GiB, no blocks
    let t = Instant::now();
    let e = read(f.path(), "scenario file", limits::SCENARIO_BYTES).unwrap_err();
    assert!(matches!(e.problem(), Problem::TooLarge { size: Some(s), .. } if *s == 5 << 30));
    assert!(
        e.to_string()
            .contains("5368709120 bytes (5 GiB), more than the limit of 1048576 bytes (1 MiB)"),
        "{e}"
    );
    // Line by line: the zeros are one line with no end.
    let e = all_lines(Lines::open(f.path(), "csv", LineLimits::default()).unwrap()).unwrap_err();
    assert!(matches!(e.problem(), Problem::LineTooLong { line: 1, limit: 65536 }), "{e}");
    assert!(t.elapsed() < Duration::from_secs(2));
}

#[test]
fn a_file_growing_past_the_limit_is_refused() {
    // /proc files report size 0; /proc/self/maps of a test process is well above 64 bytes.
    let e = read("/proc/self/maps", "x", 64).unwrap_err();
    assert!(matches!(e.problem(), Problem::TooLarge { size: None, limit: 64 }), "{e}");
    assert!(e.to_string().contains("grew past the limit"), "{e}");
}

#[test]
fn utf8_errors_name_the_line() {
    let f = temp_with(b"a\nb\n\xff\n");
    let e = read_to_string(f.path(), "x", 100).unwrap_err();
    assert!(matches!(e.problem(), Problem::NotUtf8 { line: 3 }), "{e}");
    let e = lines_of(b"a\nb\n\xffc\n", LineLimits::default()).unwrap_err();
    assert!(matches!(e.problem(), Problem::NotUtf8 { line: 3 }), "{e}");
    assert_eq!(e.to_string(), "test input `<memory>`: line 3 is not UTF-8 text");
}

#[test]
fn lines_match_str_lines() {
    for text in ["", "\n", "a", "a\n", "a\r\nb", "a\n\n\nb\r\n", "\r\n\r\n", "x\ry\n", "é,ü\n"] {
        let want: Vec<String> = text.lines().map(str::to_owned).collect();
        assert_eq!(lines_of(text.as_bytes(), LineLimits::default()).unwrap(), want, "{text:?}");
        // Through a one-byte buffer: lines spanning buffer refills.
        let small = BufReader::with_capacity(1, text.as_bytes());
        let got = all_lines(Lines::new(small, "t", "<m>", LineLimits::default())).unwrap();
        assert_eq!(got, want, "{text:?}");
    }
}

#[test]
fn line_length_limit_is_exact() {
    let limits = LineLimits { max_line_bytes: 4, ..LineLimits::default() };
    assert_eq!(lines_of(b"abcd\nabcd\r\n", limits.clone()).unwrap(), ["abcd", "abcd"]);
    let e = lines_of(b"abcd\nabcde\n", limits.clone()).unwrap_err();
    assert!(matches!(e.problem(), Problem::LineTooLong { line: 2, limit: 4 }), "{e}");
    let e = lines_of(b"abcd\r\nabcd\r\r\n", limits.clone()).unwrap_err();
    assert!(matches!(e.problem(), Problem::LineTooLong { line: 2, .. }), "{e}");
    let e = lines_of(b"abcdef", limits).unwrap_err();
    assert!(matches!(e.problem(), Problem::LineTooLong { line: 1, .. }), "{e}");
}

#[test]
fn an_endless_line_is_refused_after_the_limit() {
    // An endless stream of 'a' without a line end: refused once 64 KiB + 2 bytes are seen.
    let endless = BufReader::new(std::io::repeat(b'a'));
    let mut l = Lines::new(endless, "csv", "<endless>", LineLimits::default());
    let t = Instant::now();
    let e = l.next_line().unwrap_err();
    assert!(matches!(e.problem(), Problem::LineTooLong { line: 1, limit: 65536 }), "{e}");
    assert!(l.next_line().unwrap().is_none());
    assert!(t.elapsed() < Duration::from_secs(1));
    assert!(l.buf.capacity() <= 3 * limits::LINE_BYTES, "{}", l.buf.capacity());
}

#[test]
fn too_many_lines_are_refused_with_the_hint() {
    let limits =
        LineLimits { max_lines: 3, lines_hint: Some("raise --max".into()), ..Default::default() };
    assert_eq!(lines_of(b"1\n2\n3\n", limits.clone()).unwrap().len(), 3);
    let e = lines_of(b"1\n2\n3\n4", limits).unwrap_err();
    assert!(matches!(e.problem(), Problem::TooManyLines { limit: 3 }), "{e}");
    assert_eq!(e.to_string(), "test input `<memory>`: more than the limit of 3 lines; raise --max");
    // An endless stream of blank lines at the default limit of a million: quick.
    let t = Instant::now();
    let endless = BufReader::new(std::io::repeat(b'\n'));
    let mut l = Lines::new(endless, "csv", "<endless>", LineLimits::default());
    let mut n = 0u64;
    let e = loop {
        match l.next_line() {
            Ok(Some(_)) => n += 1,
            Ok(None) => panic!("ended"),
            Err(e) => break e,
        }
    };
    assert_eq!(n, limits::CSV_LINES);
    assert!(matches!(e.problem(), Problem::TooManyLines { .. }), "{e}");
    assert!(t.elapsed() < Duration::from_secs(5));
}

#[test]
fn ten_million_rows_stop_at_the_limit() {
    // 10^7 CSV rows as a file: refused after limits::CSV_LINES, memory one line.
    let rows = (0..10_000_000u64).map(|i| format!("{i},1,0,0,walk\n"));
    let mut f = tempfile::NamedTempFile::new().unwrap();
    {
        let mut w = std::io::BufWriter::new(f.as_file_mut());
        for r in rows {
            w.write_all(r.as_bytes()).unwrap();
        }
    }
    let mut l = Lines::open(f.path(), "targets CSV", LineLimits::default()).unwrap();
    let mut n = 0;
    let e = loop {
        match l.next_line() {
            Ok(Some(_)) => n += 1,
            Ok(None) => panic!("ended"),
            Err(e) => break e,
        }
    };
    assert_eq!(n, 1_000_000);
    assert!(e.to_string().ends_with("more than the limit of 1000000 lines"), "{e}");
    assert!(l.buf.capacity() < 1024);
}

#[test]
fn reading_a_regular_file_by_handle_works() {
    let f = temp_with(b"abc");
    let (mut h, len) = open(f.path(), "x").unwrap();
    assert_eq!(len, 3);
    let mut s = String::new();
    h.read_to_string(&mut s).unwrap();
    assert_eq!(s, "abc");
}

#[test]
fn human_sizes() {
    assert_eq!(human(10), "10 bytes");
    assert_eq!(human(1 << 20), "1 MiB");
    assert_eq!(human(1536), "1.5 KiB");
    assert_eq!(human(5 << 30), "5 GiB");
}
