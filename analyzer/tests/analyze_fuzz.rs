//! Fuzz-style robustness: 1,000 truncations and byte flips of a sample log never panic, and
//! every message the analyzer returns is readable (non-empty, printable).

use std::f64::consts::PI;
use std::path::Path;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::info::file_info;
use uavtrack_flightlog::Quaternion;
use uavtrack_testlog::{
    ServoLogSpec, TestTarget, TrackingLogSpec, camera_down, square_calibration, write_servo_log,
    write_tracking_log,
};

/// xorshift64*: a fixed, dependency-free sequence (the cases are the same on every run).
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

fn sample_logs() -> Vec<Vec<u8>> {
    let tracking = TrackingLogSpec {
        steps: 60,
        dt_s: 0.1,
        vehicle: Box::new(|t| ([t, 0.0, 20.0], Quaternion::default())),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(640, PI / 3.0)),
        targets: (0..3)
            .map(|i| TestTarget {
                id: i,
                kind: "walk".into(),
                pos: Box::new(move |t| Some([f64::from(i as i32) * 3.0 + t, 1.0, 0.0])),
            })
            .collect(),
        rejected: Some(Box::new(|t| if t > 3.0 { vec![2] } else { vec![] })),
        compression: Some(mcap::Compression::Zstd),
    };
    let mut a =
        write_tracking_log(std::io::Cursor::new(Vec::new()), &tracking).unwrap().into_inner();
    let servo = ServoLogSpec {
        steps: 60,
        dt_s: 0.05,
        e_v: Box::new(|t| (-t).exp()),
        e_w: Box::new(|t| 0.5 * (-2.0 * t).exp()),
        gains: (1.0, 2.0),
        features: Some(Box::new(|t| vec![[10.0 + t, 10.0, 10.0, 10.0]])),
        poses: None,
    };
    let b = write_servo_log(std::io::Cursor::new(Vec::new()), &servo).unwrap().into_inner();
    a.shrink_to_fit();
    vec![a, b]
}

fn readable(s: &str) -> bool {
    !s.trim().is_empty() && s.chars().all(|c| !c.is_control() || c == '\n' || c == '\t')
}

fn check(path: &Path, case: &str) {
    let opts = AnalyzeOptions::default();
    let r = std::panic::catch_unwind(|| analyze_file(path, &opts));
    let r = r.unwrap_or_else(|_| panic!("analyze panicked on {case}"));
    match r {
        Ok(a) => {
            for m in
                a.report.missing.iter().chain(&a.report.warnings).chain(a.report.read_error.iter())
            {
                assert!(readable(m), "{case}: unreadable message {m:?}");
            }
            if let Some(e) = &a.report.read_error {
                assert!(
                    !e.contains("internal error"),
                    "{case}: a panic was caught inside the reader: {e}"
                );
            }
        }
        Err(e) => assert!(readable(&e.to_string()), "{case}: unreadable error {e:?}"),
    }
    let r = std::panic::catch_unwind(|| file_info(path, false).map(|i| i.read_error));
    match r.unwrap_or_else(|_| panic!("info panicked on {case}")) {
        Ok(Some(e)) => assert!(readable(&e), "{case}: {e:?}"),
        Ok(None) => {}
        Err(e) => assert!(readable(&e.to_string()), "{case}: {e:?}"),
    }
}

#[test]
fn a_thousand_truncations_and_byte_flips_never_panic() {
    // A directory of this run's own: two runs of the suite in one target directory
    // must not overwrite each other's cases.
    let tmp = tempfile::Builder::new()
        .prefix("analyze_fuzz")
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .unwrap();
    let dir = tmp.path();
    let path = dir.join("case.mcap");
    let logs = sample_logs();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for case in 0..1000 {
        let orig = &logs[case % logs.len()];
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
                    let i = rng.below(bytes.len());
                    bytes[i] = rng.next() as u8;
                }
                format!("{k} random bytes")
            }
            _ => {
                // Damage the end (footer, summary offsets, indexes) where the lengths live.
                let i = bytes.len() - 1 - rng.below(bytes.len().min(600));
                bytes[i] = rng.next() as u8;
                let n = bytes.len() - rng.below(40);
                bytes.truncate(n);
                format!("tail byte {i}, truncated to {n}")
            }
        };
        std::fs::write(&path, &bytes).unwrap();
        check(&path, &format!("case {case} ({what})"));
    }
}
