//! Writes a large tracking log for the analyzer's memory benchmark
//! (`scripts/bench-analyzer.sh`): `gen_bench_log OUT SIZE_MB [TARGETS]`.
//!
//! 10 Hz, uncompressed chunks (so the file is large for little generation time), `TARGETS`
//! walkers (default 100) on circles under a vehicle flying a slow figure eight at 40 m, a
//! tracker status rejecting one target part of the time. The number of steps is chosen from a
//! 200-step trial so the file reaches at least `SIZE_MB` megabytes (10⁶ bytes).

use std::f64::consts::PI;

use uavtrack_flightlog::Quaternion;
use uavtrack_testlog::{
    TestTarget, TrackingLogSpec, camera_down, square_calibration, write_tracking_log,
};

fn spec(steps: u64, n: i64) -> TrackingLogSpec {
    TrackingLogSpec {
        steps,
        dt_s: 0.1,
        vehicle: Box::new(|t| {
            let w = 2.0 * PI / 600.0;
            ([30.0 * (w * t).sin(), 15.0 * (2.0 * w * t).sin(), 40.0], Quaternion::default())
        }),
        mount: Some(([0.0; 3], camera_down())),
        calibration: Some(square_calibration(1024, PI / 3.0)),
        targets: (0..n)
            .map(|i| {
                let r = 5.0 + (i % 17) as f64;
                let ph = i as f64 * 0.7;
                TestTarget {
                    id: i,
                    kind: "walk".into(),
                    pos: Box::new(move |t| {
                        let a = ph + t * 1.4 / r;
                        Some([r * a.cos(), r * a.sin(), 0.0])
                    }),
                }
            })
            .collect(),
        rejected: Some(Box::new(|t| if (t / 60.0) as i64 % 2 == 1 { vec![0] } else { vec![] })),
        compression: None,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let (Some(out), Some(size_mb)) =
        (args.first(), args.get(1).and_then(|s| s.parse::<f64>().ok()))
    else {
        eprintln!("usage: gen_bench_log OUT SIZE_MB [TARGETS]");
        std::process::exit(2);
    };
    let n: i64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let trial = write_tracking_log(std::io::Cursor::new(Vec::new()), &spec(200, n))
        .expect("trial log")
        .into_inner()
        .len() as f64;
    let steps = (size_mb * 1e6 / (trial / 201.0) * 1.01).ceil() as u64;
    let file = std::fs::File::create(out).expect("create the output file");
    let w = write_tracking_log(std::io::BufWriter::with_capacity(1 << 20, file), &spec(steps, n))
        .expect("write the log");
    drop(w);
    let len = std::fs::metadata(out).map(|m| m.len()).unwrap_or(0);
    println!("{out}: {steps} steps, {n} targets, {len} bytes");
}
