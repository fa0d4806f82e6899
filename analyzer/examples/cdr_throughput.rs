//! Throughput of the ROS 2 (CDR) path next to the JSON path, measured, never asserted:
//! `cargo run --release -p uavtrack-analyzer --example cdr_throughput [SIZE_MB] [DIR]`.
//!
//! 1. Decoder alone: the messages of one 10 Hz step of the memory benchmark's flight
//!    (`benches/gen_bench_log.rs`: a vehicle pose, the vehicle and camera transforms, 100
//!    targets) encoded once as ROS 2 CDR (PoseStamped, TFMessage, PoseArray) and once as
//!    the project's JSON, decoded again and again into the analyzer's input types; MB/s of
//!    message bytes.
//! 2. End to end: a rosbag2-style MCAP of SIZE_MB (default 200) megabytes of such steps
//!    (uncompressed chunks, like the benchmark log) written to DIR (default the temporary
//!    directory), analyzed by `analyze_file`, deleted; then the same steps as JSON messages.
//!    MB/s of file bytes (the measure of `scripts/bench-analyzer.sh`) and messages/s (a CDR
//!    message is about 2.4 times smaller than its JSON). Both files give the same scores.

use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::time::Instant;

use serde_json::json;
use uavtrack_analyzer::analyze::input::TargetsIn;
use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::decode::Decoder;
use uavtrack_analyzer::format::{FrameTransforms, PoseInFrame};
use uavtrack_analyzer::read::ChannelInfo;

const HEADER: &str = "builtin_interfaces/Time stamp\nstring frame_id\n";
const TIME: &str = "int32 sec\nuint32 nanosec\n";
const POSE: &str = "Point position\nQuaternion orientation\n";
const POINT: &str = "float64 x\nfloat64 y\nfloat64 z\n";
const QUAT: &str = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
const SEP: &str =
    "================================================================================\n";

fn dep(name: &str, text: &str) -> String {
    format!("{SEP}MSG: {name}\n{text}")
}

fn schemas() -> Vec<(&'static str, &'static str, String)> {
    let common = [
        dep("std_msgs/Header", HEADER),
        dep("builtin_interfaces/Time", TIME),
        dep("geometry_msgs/Pose", POSE),
        dep("geometry_msgs/Point", POINT),
        dep("geometry_msgs/Quaternion", QUAT),
    ]
    .concat();
    vec![
        (
            "/vehicle/pose",
            "geometry_msgs/msg/PoseStamped",
            format!("std_msgs/Header header\nPose pose\n{common}"),
        ),
        (
            "/tf",
            "tf2_msgs/msg/TFMessage",
            format!(
                "geometry_msgs/TransformStamped[] transforms\n{}{}{}{}{}{}",
                dep(
                    "geometry_msgs/TransformStamped",
                    "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"
                ),
                dep("std_msgs/Header", HEADER),
                dep("builtin_interfaces/Time", TIME),
                dep("geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"),
                dep("geometry_msgs/Vector3", POINT),
                dep("geometry_msgs/Quaternion", QUAT),
            ),
        ),
        (
            "/targets/truth",
            "geometry_msgs/msg/PoseArray",
            format!("std_msgs/Header header\nPose[] poses\n{common}"),
        ),
        (
            "/camera/calibration",
            "sensor_msgs/msg/CameraInfo",
            format!(
                "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\n\
                 float64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\n\
                 uint32 binning_y\nRegionOfInterest roi\n{}{}{}",
                dep("std_msgs/Header", HEADER),
                dep("builtin_interfaces/Time", TIME),
                dep(
                    "sensor_msgs/RegionOfInterest",
                    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"
                ),
            ),
        ),
    ]
}

/// A little-endian CDR writer (alignment from the end of the header).
struct Cdr(Vec<u8>);
impl Cdr {
    fn new() -> Self {
        Self(vec![0, 1, 0, 0])
    }
    fn pad(&mut self, n: usize) {
        while (self.0.len() - 4) % n != 0 {
            self.0.push(0);
        }
    }
    fn u32(&mut self, v: u32) {
        self.pad(4);
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn i32(&mut self, v: i32) {
        self.pad(4);
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.pad(8);
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn string(&mut self, s: &str) {
        self.u32(s.len() as u32 + 1);
        self.0.extend_from_slice(s.as_bytes());
        self.0.push(0);
    }
    fn header(&mut self, t_ns: u64, frame: &str) {
        self.i32((t_ns / 1_000_000_000) as i32);
        self.u32((t_ns % 1_000_000_000) as u32);
        self.string(frame);
    }
    fn pose(&mut self, p: [f64; 3], q: [f64; 4]) {
        for v in p.into_iter().chain(q) {
            self.f64(v);
        }
    }
}

const CAMERA_DOWN: [f64; 4] = [1.0, 0.0, 0.0, 0.0]; // x, y, z, w: 180° about x

fn vehicle(t: f64) -> [f64; 3] {
    let w = 2.0 * PI / 600.0;
    [30.0 * (w * t).sin(), 15.0 * (2.0 * w * t).sin(), 40.0]
}

fn target(i: usize, t: f64) -> [f64; 3] {
    let r = 5.0 + (i % 17) as f64;
    let a = i as f64 * 0.7 + t * 1.4 / r;
    [r * a.cos(), r * a.sin(), 0.0]
}

/// One step's messages, (topic, CDR, JSON).
fn step(k: u64, n_targets: usize) -> Vec<(&'static str, Vec<u8>, Vec<u8>)> {
    let t_ns = k * 100_000_000;
    let t = t_ns as f64 * 1e-9;
    let ts = json!({"sec": t_ns / 1_000_000_000, "nsec": t_ns % 1_000_000_000});
    let p = vehicle(t);
    let mut pose = Cdr::new();
    pose.header(t_ns, "world");
    pose.pose(p, [0.0, 0.0, 0.0, 1.0]);
    let pose_json = json!({"timestamp": ts, "frame_id": "world", "pose": {
        "position": {"x": p[0], "y": p[1], "z": p[2]},
        "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}});
    let mut tf = Cdr::new();
    tf.u32(2);
    tf.header(t_ns, "world");
    tf.string("vehicle");
    tf.pose(p, [0.0, 0.0, 0.0, 1.0]);
    tf.header(t_ns, "vehicle");
    tf.string("camera");
    tf.pose([0.0; 3], CAMERA_DOWN);
    let q = |x: [f64; 4]| json!({"x": x[0], "y": x[1], "z": x[2], "w": x[3]});
    let v3 = |x: [f64; 3]| json!({"x": x[0], "y": x[1], "z": x[2]});
    let tf_json = json!({"transforms": [
        {"timestamp": ts, "parent_frame_id": "world", "child_frame_id": "vehicle",
         "translation": v3(p), "rotation": q([0.0, 0.0, 0.0, 1.0])},
        {"timestamp": ts, "parent_frame_id": "vehicle", "child_frame_id": "camera",
         "translation": v3([0.0; 3]), "rotation": q(CAMERA_DOWN)}]});
    let mut targets = Cdr::new();
    targets.header(t_ns, "world");
    targets.u32(n_targets as u32);
    let mut tj = Vec::new();
    for i in 0..n_targets {
        let x = target(i, t);
        targets.pose(x, [0.0, 0.0, 0.0, 1.0]);
        tj.push(
            json!({"id": i, "kind": "walk", "valid": true, "x_m": x[0], "y_m": x[1], "z_m": x[2],
            "vx_m_s": 0.0, "vy_m_s": 0.0, "slot": i}),
        );
    }
    let targets_json = json!({"timestamp": ts, "frame_id": "world", "targets": tj});
    let enc = |v: serde_json::Value| serde_json::to_vec(&v).unwrap_or_default();
    vec![
        ("/vehicle/pose", pose.0, enc(pose_json)),
        ("/tf", tf.0, enc(tf_json)),
        ("/targets/truth", targets.0, enc(targets_json)),
    ]
}

fn calibration() -> Vec<u8> {
    let mut c = Cdr::new();
    c.header(0, "camera");
    c.u32(1024);
    c.u32(1024);
    c.string("plumb_bob");
    c.u32(5);
    for _ in 0..5 {
        c.f64(0.0);
    }
    let f = 512.0 / (PI / 6.0).tan();
    for v in [f, 0.0, 512.0, 0.0, f, 512.0, 0.0, 0.0, 1.0] {
        c.f64(v);
    }
    for v in [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0] {
        c.f64(v);
    }
    for v in [f, 0.0, 512.0, 0.0, 0.0, f, 512.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        c.f64(v);
    }
    for _ in 0..6 {
        c.u32(0);
    }
    c.0.push(0);
    c.0
}

fn channel(
    topic: &str,
    encoding: &str,
    schema_name: &str,
    schema_encoding: &str,
    text: &str,
) -> ChannelInfo {
    ChannelInfo {
        id: 0,
        topic: topic.into(),
        message_encoding: encoding.into(),
        schema_name: schema_name.into(),
        schema_encoding: schema_encoding.into(),
        schema_data: std::sync::Arc::from(text.as_bytes()),
        metadata: BTreeMap::new(),
    }
}

fn decoder_throughput() {
    let msgs = step(1234, 100);
    let s = schemas();
    let cdr: Vec<Decoder> = s
        .iter()
        .take(3)
        .map(|(t, n, text)| Decoder::for_channel(&channel(t, "cdr", n, "ros2msg", text)))
        .collect();
    let json = Decoder::Json;
    let cdr_bytes: usize = msgs.iter().map(|m| m.1.len()).sum();
    let json_bytes: usize = msgs.iter().map(|m| m.2.len()).sum();
    let time = |name: &str, per_round: usize, f: &dyn Fn()| {
        let start = Instant::now();
        let mut rounds = 0u64;
        while start.elapsed().as_secs_f64() < 2.0 {
            for _ in 0..50 {
                f();
            }
            rounds += 50;
        }
        let s = start.elapsed().as_secs_f64();
        let mb_s = rounds as f64 * per_round as f64 / 1e6 / s;
        println!(
            "  {name:<40} {per_round:>6} bytes/step  {mb_s:8.1} MB/s  ({rounds} steps in {s:.2} s)"
        );
    };
    println!("decoder alone (one step: pose, 2 transforms, 100 targets):");
    time("CDR → analyzer inputs", cdr_bytes, &|| {
        let _ = cdr[0].decode::<PoseInFrame>("p", &msgs[0].1).expect("pose");
        let _ = cdr[1].decode::<FrameTransforms>("t", &msgs[1].1).expect("tf");
        let _ = cdr[2].decode::<TargetsIn>("x", &msgs[2].1).expect("targets");
    });
    time("CDR → JSON value (as dump prints it)", cdr_bytes, &|| {
        for (d, m) in cdr.iter().zip(&msgs) {
            let _ = d.decode_value("p", &m.1).expect("value");
        }
    });
    time("JSON → analyzer inputs", json_bytes, &|| {
        let _ = json.decode::<PoseInFrame>("p", &msgs[0].2).expect("pose");
        let _ = json.decode::<FrameTransforms>("t", &msgs[1].2).expect("tf");
        let _ = json.decode::<TargetsIn>("x", &msgs[2].2).expect("targets");
    });
}

/// Writes `steps` steps as CDR (`json` false) or JSON messages, analyzes the file, prints.
fn end_to_end(steps: u64, json: bool, dir: &std::path::Path) {
    let what = if json { "json" } else { "cdr" };
    let path = dir.join(format!("uavtrack-{what}-bench-{}.mcap", std::process::id()));
    let t0 = Instant::now();
    {
        let file = std::fs::File::create(&path).expect("create the bag");
        let opts = mcap::WriteOptions::new().compression(None).profile("ros2");
        let mut w = opts.create(std::io::BufWriter::with_capacity(1 << 20, file)).expect("writer");
        let mut ids = BTreeMap::new();
        for (topic, name, text) in schemas() {
            let cid = if json {
                w.add_channel(0, topic, "json", &BTreeMap::new()).expect("channel")
            } else {
                let sid = w.add_schema(name, "ros2msg", text.as_bytes()).expect("schema");
                w.add_channel(sid, topic, "cdr", &BTreeMap::new()).expect("channel")
            };
            ids.insert(topic, cid);
        }
        let cal = if json { calibration_json() } else { calibration() };
        let mut seq = 0u32;
        let mut write = |w: &mut mcap::Writer<_>, topic: &str, t_ns: u64, data: &[u8]| {
            seq += 1;
            let header = mcap::records::MessageHeader {
                channel_id: ids[topic],
                sequence: seq,
                log_time: t_ns,
                publish_time: t_ns,
            };
            w.write_to_known_channel(&header, data).expect("message");
        };
        write(&mut w, "/camera/calibration", 0, &cal);
        for k in 0..steps {
            for (topic, cdr, js) in step(k, 100) {
                write(&mut w, topic, k * 100_000_000, if json { &js } else { &cdr });
            }
        }
        w.finish().expect("finish");
    }
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!(
        "end to end, {what}: wrote {:.1} MB ({steps} steps) in {:.1} s",
        bytes as f64 / 1e6,
        t0.elapsed().as_secs_f64()
    );
    let t0 = Instant::now();
    let a = analyze_file(&path, &AnalyzeOptions::default()).expect("analyze");
    let s = t0.elapsed().as_secs_f64();
    let _ = std::fs::remove_file(&path);
    let t = a.report.tracking.as_ref().expect("tracking scores");
    println!(
        "  analyze_file: {} messages, {} samples scored, mean retention {:.6}: {s:.1} s, {:.1} MB/s, {:.0} messages/s",
        a.report.messages_read,
        t.samples,
        t.mean_retention.unwrap_or(f64::NAN),
        bytes as f64 / 1e6 / s,
        a.report.messages_read as f64 / s
    );
}

fn calibration_json() -> Vec<u8> {
    let f = 512.0 / (PI / 6.0).tan();
    serde_json::to_vec(&json!({
        "timestamp": {"sec": 0, "nsec": 0}, "frame_id": "camera", "width": 1024, "height": 1024,
        "distortion_model": "plumb_bob", "D": [0.0, 0.0, 0.0, 0.0, 0.0],
        "K": [f, 0.0, 512.0, 0.0, f, 512.0, 0.0, 0.0, 1.0],
        "R": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        "P": [f, 0.0, 512.0, 0.0, 0.0, f, 512.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    }))
    .unwrap_or_default()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let size_mb = args.first().and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let dir = args.get(1).map_or_else(std::env::temp_dir, std::path::PathBuf::from);
    decoder_throughput();
    // The same steps in both encodings: SIZE_MB of CDR (the JSON file is larger).
    let per_step: usize = step(0, 100).iter().map(|m| m.1.len() + 31 + m.0.len()).sum();
    let steps = (size_mb * 1e6 / per_step as f64).ceil() as u64;
    end_to_end(steps, false, &dir);
    end_to_end(steps, true, &dir);
}
