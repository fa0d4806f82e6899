//! Throughput of the ULog reader (`cargo bench -p uavtrack-analyzer --bench ulog_throughput
//! [-- SIZE_MB]`, default 500): a large ULog is made from the real PX4 flight
//! `fixtures/logs/px4/sample_px4_events.ulg` (its header and definitions, then its data
//! section repeated), then timed three ways — the reader alone (every message decoded into
//! events, each data message's timestamp read), `info` (`ulog_info`), and `analyze`
//! (`analyze_file` with a targets CSV: two passes, the first for the log start). Prints MB/s
//! of the file size; the file is deleted afterwards. No assertion: a measurement.
//!
//! For a comparison on the same machine, a second argument names an MCAP log (e.g. one of
//! `gen_bench_log`, as `scripts/bench-analyzer.sh` makes) whose `analyze_file` is timed too.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::mapping::CameraMount;
use uavtrack_analyzer::ulog::{Event, UlogReader, info::ulog_info};

fn main() {
    let size_mb: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(500);
    let src =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/logs/px4/sample_px4_events.ulg");
    let bytes = std::fs::read(&src).expect("the fixture");
    let data_offset =
        usize::try_from(UlogReader::open(&src).expect("a ULog").data_offset).expect("small");
    let (defs, data) = bytes.split_at(data_offset);
    let dir = std::env::temp_dir();
    let big: PathBuf = dir.join(format!("uavtrack-ulog-bench-{}.ulg", std::process::id()));
    let csv = dir.join(format!("uavtrack-ulog-bench-{}.csv", std::process::id()));
    {
        let mut f = std::io::BufWriter::new(std::fs::File::create(&big).expect("create"));
        f.write_all(defs).expect("write");
        let reps = (size_mb * 1_000_000).div_ceil(data.len());
        for _ in 0..reps {
            f.write_all(data).expect("write");
        }
        f.flush().expect("flush");
    }
    let mut t = String::from("t_s,target_id,x_m,y_m,kind\n");
    for k in 0..150 {
        t.push_str(&format!("{},1,0.0,0.0,car\n", f64::from(k) * 0.2));
    }
    std::fs::write(&csv, t).expect("csv");
    let mb = std::fs::metadata(&big).expect("size").len() as f64 / 1e6;
    println!(
        "ULog file: {mb:.1} MB ({} copies of the data section of {})",
        (size_mb * 1_000_000).div_ceil(data.len()),
        src.display()
    );

    let t0 = Instant::now();
    let mut r = UlogReader::open(&big).expect("open");
    let (mut n, mut ts_sum) = (0u64, 0u64);
    while let Some(e) = r.next_event() {
        if let Event::Data { timestamp_us, .. } = e.expect("a clean file") {
            ts_sum = ts_sum.wrapping_add(timestamp_us.unwrap_or(0));
        }
        n += 1;
    }
    let s = t0.elapsed().as_secs_f64();
    println!("reader:  {n} messages in {s:.2} s: {:.0} MB/s (checksum {ts_sum})", mb / s);

    let t0 = Instant::now();
    let info = ulog_info(&big).expect("info");
    let s = t0.elapsed().as_secs_f64();
    println!("info:    {} data messages in {s:.2} s: {:.0} MB/s", info.message_count, mb / s);

    let mut opts = AnalyzeOptions::default();
    opts.mapping.targets_csv = Some(csv.clone());
    opts.mapping.camera_fov_rad = Some((1.2, 0.9));
    opts.mapping.camera_mount = Some(CameraMount::Body);
    let t0 = Instant::now();
    let a = analyze_file(&big, &opts).expect("analyze");
    let s = t0.elapsed().as_secs_f64();
    println!(
        "analyze: {} pose messages read, {} samples scored, in {s:.2} s: {:.0} MB/s",
        a.report.messages_read,
        a.report.tracking.map_or(0, |t| t.samples),
        mb / s
    );
    let _ = std::fs::remove_file(&big);
    let _ = std::fs::remove_file(&csv);

    if let Some(mcap) = std::env::args().skip(1).rfind(|a| a.ends_with(".mcap")) {
        let mb = std::fs::metadata(&mcap).expect("the MCAP").len() as f64 / 1e6;
        let t0 = Instant::now();
        let a = analyze_file(Path::new(&mcap), &AnalyzeOptions::default()).expect("analyze");
        let s = t0.elapsed().as_secs_f64();
        println!(
            "MCAP (JSON) analyze of {mcap}: {mb:.1} MB, {} messages in {s:.2} s: {:.0} MB/s",
            a.report.messages_read,
            mb / s
        );
    }
}
