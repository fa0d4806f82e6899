//! Fuzz-style robustness of the ULog reader: truncations and byte flips of a real PX4 flight
//! (`fixtures/logs/px4/sample_log_small.ulg`) never panic in `info`, `analyze` (with a
//! targets CSV, so the pose path runs) or `convert`, and every message they return is
//! readable. The cases come from a fixed seed (the same on every run).

use std::io::Cursor;
use std::path::Path;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::mapping::CameraMount;
use uavtrack_analyzer::ulog::{UlogReader, convert::convert, info::ulog_info};

/// xorshift64*: a fixed, dependency-free sequence.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn readable(s: &str) -> bool {
    !s.trim().is_empty() && s.chars().all(|c| !c.is_control() || c == '\n' || c == '\t')
}

fn fixture() -> Vec<u8> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/logs/px4/sample_log_small.ulg");
    std::fs::read(p).unwrap()
}

/// Outcomes: (refused at open, read with a `read_error`, read cleanly), counted by `info`.
fn check(path: &Path, opts: &AnalyzeOptions, case: &str) -> usize {
    let r = std::panic::catch_unwind(|| ulog_info(path));
    let outcome = match r.unwrap_or_else(|_| panic!("info panicked on {case}")) {
        Ok(i) => {
            assert!(!i.to_text().is_empty());
            if let Some(e) = &i.read_error {
                assert!(readable(e) && e.contains("at byte"), "{case}: {e:?}");
                1
            } else {
                2
            }
        }
        Err(e) => {
            assert!(readable(&e.to_string()), "{case}: unreadable error {e:?}");
            0
        }
    };
    let r = std::panic::catch_unwind(|| analyze_file(path, opts));
    match r.unwrap_or_else(|_| panic!("analyze panicked on {case}")) {
        Ok(a) => {
            for m in
                a.report.missing.iter().chain(&a.report.warnings).chain(a.report.read_error.iter())
            {
                assert!(readable(m), "{case}: unreadable message {m:?}");
            }
        }
        Err(e) => assert!(readable(&e.to_string()), "{case}: unreadable error {e:?}"),
    }
    let r = std::panic::catch_unwind(|| {
        UlogReader::open(path).map(|reader| convert(reader, Cursor::new(Vec::new()), 0))
    });
    match r.unwrap_or_else(|_| panic!("convert panicked on {case}")) {
        Ok(Ok((_, s))) => {
            if let Some(e) = &s.read_error {
                assert!(readable(e), "{case}: {e:?}");
            }
        }
        Ok(Err(e)) => panic!("{case}: writing to memory failed: {e}"),
        Err(e) => assert!(readable(&e.to_string()), "{case}: unreadable error {e:?}"),
    }
    outcome
}

#[test]
fn truncations_and_byte_flips_of_a_ulog_never_panic() {
    // A directory of this run's own: two runs of the suite in one target directory
    // must not overwrite each other's cases.
    let tmp = tempfile::Builder::new()
        .prefix("ulog_fuzz")
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .unwrap();
    let dir = tmp.path();
    let csv = dir.join("targets.csv");
    let mut text = String::from("t_s,target_id,x_m,y_m,kind\n");
    for k in 0..300 {
        let t = f64::from(k) * 0.5;
        text.push_str(&format!("{t},1,0.0,0.0,car\n{t},2,3.0,-2.0,car\n"));
    }
    std::fs::write(&csv, text).unwrap();
    let mut opts = AnalyzeOptions::default();
    opts.mapping.targets_csv = Some(csv);
    opts.mapping.camera_fov_rad = Some((1.2, 0.9));
    opts.mapping.camera_mount = Some(CameraMount::Body);
    opts.grace_s = 0.0;

    let orig = fixture();
    // Where the definitions end: the formats, info and parameters are damaged there.
    let defs_end = usize::try_from(
        UlogReader::open(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/logs/px4/sample_log_small.ulg"),
        )
        .unwrap()
        .data_offset,
    )
    .unwrap();
    let path = dir.join("case.ulg");
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut outcomes = [0u32; 3];
    for case in 0..240 {
        let mut bytes = orig.clone();
        let what = match case % 4 {
            0 => {
                let n = rng.below(bytes.len());
                bytes.truncate(n);
                format!("truncated to {n}")
            }
            1 => {
                let i = rng.below(bytes.len());
                bytes[i] ^= 1 << rng.below(8);
                format!("bit flip at {i}")
            }
            2 => {
                let k = 1 + rng.below(16);
                for _ in 0..k {
                    let i = rng.below(defs_end);
                    bytes[i] = rng.next() as u8;
                }
                format!("{k} random bytes in the definitions")
            }
            _ => {
                let k = 1 + rng.below(8);
                for _ in 0..k {
                    let i = defs_end + rng.below(bytes.len() - defs_end);
                    bytes[i] = rng.next() as u8;
                }
                let n = bytes.len() - rng.below(4000);
                bytes.truncate(n);
                format!("{k} random bytes in the data, truncated to {n}")
            }
        };
        std::fs::write(&path, &bytes).unwrap();
        outcomes[check(&path, &opts, &format!("case {case} ({what})"))] += 1;
    }
    eprintln!(
        "240 cases: {} refused at open, {} read up to a named offset, {} read through",
        outcomes[0], outcomes[1], outcomes[2]
    );
    // Every kind of outcome occurred: the cases reach past the header.
    assert!(outcomes.iter().all(|n| *n > 0), "{outcomes:?}");
}
