//! Fuzz-style robustness of the ROS 2 path: every message of the rosbag2 test bags
//! (`fixtures/logs/rosbag2/`) truncated, byte-flipped and given huge counts, each decoded
//! (as defined and reshaped for the analysis); the schemas byte-flipped and parsed; the bag
//! files truncated and flipped and read through `dump`, `info` and `analyze`. Nothing may
//! panic, and every error must be printable and, for CDR, name its byte offset.
//! Deterministic: a fixed xorshift sequence.

use std::path::PathBuf;
use std::sync::Arc;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::decode::Decoder;
use uavtrack_analyzer::read::{ChannelInfo, LogFile};
use uavtrack_analyzer::ros2::Schema;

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

fn bags() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(uavtrack_fixtures::dir().join("logs/rosbag2"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mcap"))
        .filter(|p| !p.to_string_lossy().contains("wrong_rmw"))
        .collect();
    v.sort();
    assert_eq!(v.len(), 5, "{v:?}");
    v
}

fn readable(s: &str) -> bool {
    !s.trim().is_empty() && s.chars().all(|c| !c.is_control() || c == '\n' || c == '\t')
}

/// Every (channel, message) of the bags, as read.
fn messages() -> Vec<(Arc<ChannelInfo>, Vec<u8>)> {
    let mut out = Vec::new();
    for b in bags() {
        let log = LogFile::open(&b).unwrap();
        let mut s = log.messages(None).unwrap();
        while let Some(m) = s.next_message() {
            let m = m.unwrap();
            out.push((Arc::clone(m.channel), m.data.to_vec()));
        }
    }
    out
}

fn mutate(rng: &mut Rng, data: &[u8]) -> (Vec<u8>, String) {
    let mut d = data.to_vec();
    match rng.below(4) {
        0 => {
            let n = rng.below(d.len());
            d.truncate(n);
            (d, format!("truncated to {n}"))
        }
        1 => {
            let k = 1 + rng.below(4);
            for _ in 0..k {
                let i = rng.below(d.len());
                if let Some(b) = d.get_mut(i) {
                    *b ^= 1 << rng.below(8);
                }
            }
            (d, format!("{k} bit flips"))
        }
        2 => {
            // A huge count (or length) at an aligned word after the header.
            let words = d.len().saturating_sub(4) / 4;
            let i = 4 + 4 * rng.below(words);
            if let Some(w) = d.get_mut(i..i + 4) {
                w.copy_from_slice(&[0xFF, 0xFF, 0xFF, 0x7F - (rng.below(2) as u8)]);
            }
            (d, format!("huge word at {i}"))
        }
        _ => {
            // The other byte order, or an unsupported encapsulation.
            if d.len() > 1 {
                d[1] = rng.below(12) as u8;
            }
            (d, "encapsulation changed".into())
        }
    }
}

#[test]
fn mutated_messages_never_panic_and_errors_name_the_offset() {
    let msgs = messages();
    assert!(msgs.len() > 1000, "{}", msgs.len());
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut failed) = (0u32, 0u32);
    let decoders: Vec<Decoder> = msgs.iter().map(|(c, _)| Decoder::for_channel(c)).collect();
    for case in 0..4000 {
        let k = rng.below(msgs.len());
        let (ch, data) = &msgs[k];
        let (bad, what) = mutate(&mut rng, data);
        let label = format!("case {case}: {} message, {what}", ch.topic);
        let dec = &decoders[k];
        let r = std::panic::catch_unwind(|| {
            (
                dec.decode_value(&ch.topic, &bad).map(|_| ()),
                dec.decode::<serde_json::Value>(&ch.topic, &bad).map(|_| ()),
            )
        })
        .unwrap_or_else(|_| panic!("{label}: panicked"));
        for e in [r.0.err(), r.1.err()].into_iter().flatten() {
            let text = e.to_string();
            assert!(readable(&text), "{label}: unreadable {text:?}");
            assert!(text.contains("CDR: at byte "), "{label}: {text}");
            failed += 1;
        }
        ok += 1;
    }
    eprintln!(
        "{} messages; 4000 mutated, {failed} of their 8000 decodes failed, every error printable",
        msgs.len()
    );
    assert!(ok == 4000 && failed > 1000, "{failed} errors");
}

#[test]
fn mutated_schemas_never_panic_and_errors_name_the_line() {
    let msgs = messages();
    let mut rng = Rng(42);
    let mut errors = 0;
    for case in 0..2000 {
        let (ch, _) = &msgs[rng.below(msgs.len())];
        let mut text = ch.schema_data.to_vec();
        for _ in 0..1 + rng.below(3) {
            let i = rng.below(text.len());
            if let Some(b) = text.get_mut(i) {
                let alphabet = b"abz09 =#[]<>/\n\"'";
                *b = alphabet[rng.below(alphabet.len())];
            }
        }
        let text = String::from_utf8_lossy(&text);
        let r = std::panic::catch_unwind(|| Schema::parse_ros2msg(&ch.schema_name, &text))
            .unwrap_or_else(|_| panic!("case {case}: schema parse panicked"));
        if let Err(e) = r {
            let t = e.to_string();
            assert!(readable(&t) && t.contains(", line "), "case {case}: {t}");
            errors += 1;
        }
    }
    eprintln!("2000 mutated schemas, {errors} errors, each naming its line");
    assert!(errors > 100, "{errors}");
}

#[test]
fn mutated_bag_files_never_panic() {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = Rng(7);
    for (b, bag) in bags().iter().enumerate() {
        let bytes = std::fs::read(bag).unwrap();
        for case in 0..60 {
            let mut d = bytes.clone();
            if case % 2 == 0 {
                d.truncate(rng.below(d.len()));
            } else {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(d.len());
                    d[i] ^= 1 << rng.below(8);
                }
            }
            let p = dir.path().join(format!("{b}_{case}.mcap"));
            std::fs::write(&p, &d).unwrap();
            let label = format!("{} case {case}", bag.display());
            std::panic::catch_unwind(|| {
                if let Ok(it) = uavtrack_analyzer::dump::messages(&p, None) {
                    for item in it {
                        if let Err(e) = item {
                            assert!(readable(&e.to_string()), "{label}: {e}");
                        }
                    }
                }
                let _ = uavtrack_analyzer::info::file_info(&p, false);
                let _ = analyze_file(&p, &AnalyzeOptions::default());
            })
            .unwrap_or_else(|_| panic!("{label}: panicked"));
        }
    }
}

// ---- The fast path (`ros2::de`) against the reference (JSON value, reshaped) ----

const HEADER: &str = "builtin_interfaces/Time stamp\nstring frame_id\n";
const POSE: &str = "Point position\nQuaternion orientation\n";
const XYZ: &str = "float64 x\nfloat64 y\nfloat64 z\n";
const QUAT: &str = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";

fn dep(name: &str, text: &str) -> String {
    format!(
        "================================================================================\nMSG: {name}\n{text}"
    )
}

fn pose_deps() -> String {
    [
        dep("std_msgs/Header", HEADER),
        dep("geometry_msgs/Pose", POSE),
        dep("geometry_msgs/Point", XYZ),
        dep("geometry_msgs/Quaternion", QUAT),
    ]
    .concat()
}

/// A little-endian or big-endian CDR writer (alignment from the end of the header).
struct Cdr(Vec<u8>, bool);
impl Cdr {
    fn new(le: bool) -> Self {
        Self(vec![0, u8::from(le), 0, 0], le)
    }
    fn raw(&mut self, b: &[u8]) {
        while (self.0.len() - 4) % b.len() != 0 {
            self.0.push(0);
        }
        if self.1 {
            self.0.extend_from_slice(b);
        } else {
            self.0.extend(b.iter().rev());
        }
    }
    fn u32(&mut self, v: u32) {
        self.raw(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.raw(&v.to_le_bytes());
    }
    fn string(&mut self, s: &str) {
        self.u32(s.len() as u32 + 1);
        self.0.extend_from_slice(s.as_bytes());
        self.0.push(0);
    }
    fn header(&mut self, sec: i32, frame: &str) {
        self.raw(&sec.to_le_bytes());
        self.u32(123_456_789);
        self.string(frame);
    }
    fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.f64(*x));
    }
}

fn cdr_channel(topic: &str, schema_name: &str, text: &str) -> Arc<ChannelInfo> {
    Arc::new(ChannelInfo {
        id: 1,
        topic: topic.into(),
        message_encoding: "cdr".into(),
        schema_name: schema_name.into(),
        schema_encoding: "ros2msg".into(),
        schema_data: Arc::from(text.as_bytes()),
        metadata: std::collections::BTreeMap::new(),
    })
}

/// Messages of the types `convert` reshapes, in both byte orders, with NaN and negative
/// stamps, and a custom type passed on as decoded.
fn common_messages() -> Vec<(Arc<ChannelInfo>, Vec<u8>)> {
    let nan = f64::NAN;
    let pose_stamped = cdr_channel(
        "/pose",
        "geometry_msgs/msg/PoseStamped",
        &format!("std_msgs/Header header\nPose pose\n{}", pose_deps()),
    );
    let with_cov = cdr_channel(
        "/pose_cov",
        "geometry_msgs/msg/PoseWithCovarianceStamped",
        &format!(
            "std_msgs/Header header\nPoseWithCovariance pose\n{}{}",
            dep("geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"),
            pose_deps()
        ),
    );
    let odom = cdr_channel(
        "/odom",
        "nav_msgs/msg/Odometry",
        &format!(
            "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n\
             float64[3] twist\n{}{}",
            dep("geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"),
            pose_deps()
        ),
    );
    let tf = cdr_channel(
        "/tf",
        "tf2_msgs/msg/TFMessage",
        &format!(
            "geometry_msgs/TransformStamped[] transforms\n{}{}{}{}{}",
            dep(
                "geometry_msgs/TransformStamped",
                "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"
            ),
            dep("std_msgs/Header", HEADER),
            dep("geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"),
            dep("geometry_msgs/Vector3", XYZ),
            dep("geometry_msgs/Quaternion", QUAT),
        ),
    );
    let pose_array = cdr_channel(
        "/truth",
        "geometry_msgs/msg/PoseArray",
        &format!("std_msgs/Header header\nPose[] poses\n{}", pose_deps()),
    );
    let camera = |upper: bool| {
        let m = |s: &str| if upper { s.to_uppercase() } else { s.to_string() };
        cdr_channel(
            "/camera_info",
            "sensor_msgs/msg/CameraInfo",
            &format!(
                "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\n\
                 float64[] {}\nfloat64[9] {}\nfloat64[9] {}\nfloat64[12] {}\nuint32 binning_x\n\
                 uint32 binning_y\nRegionOfInterest roi\n{}{}",
                m("d"),
                m("k"),
                m("r"),
                m("p"),
                dep("std_msgs/Header", HEADER),
                dep(
                    "sensor_msgs/RegionOfInterest",
                    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"
                ),
            ),
        )
    };
    let px4 = cdr_channel(
        "/fmu/out/vehicle_odometry",
        "px4_msgs/msg/VehicleOdometry",
        "uint64 timestamp\nuint64 timestamp_sample\nuint8 pose_frame\nfloat32[3] position\n\
         float32[4] q\nfloat32[3] velocity\n",
    );
    let status = cdr_channel(
        "/tracker/status",
        "uavtrack_msgs/msg/TrackerStatus",
        "int64[] rejected_ids\nfloat64 z_required_m\nint32 mpc_status\nstring mpc_status_text\n\
         uint32 fallback_count\nint64 rejection_events\nbool saturated\nstd_msgs/Header header\n\
         ===\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n",
    );
    let mut out = Vec::new();
    for le in [true, false] {
        for (i, sec) in [12, -3, 0].into_iter().enumerate() {
            let x = if i == 1 { nan } else { 1.5 };
            let mut c = Cdr::new(le);
            c.header(sec, "world");
            c.f64s(&[x, -2.0, 40.0, 0.0, 0.0, 0.0, 1.0]);
            out.push((Arc::clone(&pose_stamped), c.0));
            let mut c = Cdr::new(le);
            c.header(sec, "map");
            c.f64s(&[x, -2.0, 40.0, 0.0, 0.0, 0.0, 1.0]);
            c.f64s(&[0.5; 36]);
            out.push((Arc::clone(&with_cov), c.0.clone()));
            let mut c = Cdr::new(le);
            c.header(sec, "odom");
            c.string("base_link");
            c.f64s(&[x, -2.0, 40.0, 0.0, 0.0, 0.0, 1.0]);
            c.f64s(&[0.5; 36]);
            c.f64s(&[1.0, 2.0, 3.0]);
            out.push((Arc::clone(&odom), c.0));
            let mut c = Cdr::new(le);
            c.u32(2);
            c.header(sec, "world");
            c.string("vehicle");
            c.f64s(&[x, 2.0, 40.0, 0.0, 0.0, 0.0, 1.0]);
            c.header(sec, "vehicle");
            c.string("camera");
            c.f64s(&[0.0, 0.0, -0.1, 1.0, 0.0, 0.0, 0.0]);
            out.push((Arc::clone(&tf), c.0));
            let mut c = Cdr::new(le);
            c.header(sec, "world");
            c.u32(5);
            for k in 0..5 {
                let v = if k == 2 { x } else { k as f64 };
                c.f64s(&[v, -v, 0.0, 0.0, 0.0, 0.0, 1.0]);
            }
            out.push((Arc::clone(&pose_array), c.0));
            for upper in [false, true] {
                let mut c = Cdr::new(le);
                c.header(sec, "camera");
                c.u32(480);
                c.u32(640);
                c.string("plumb_bob");
                c.u32(5);
                c.f64s(&[0.1, x, 0.0, 0.0, 0.0]);
                c.f64s(&[500.0, 0.0, 320.0, 0.0, 500.0, 240.0, 0.0, 0.0, 1.0]);
                c.f64s(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
                c.f64s(&[500.0, 0.0, 320.0, 0.0, 0.0, 500.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
                for _ in 0..6 {
                    c.u32(0);
                }
                c.0.push(0);
                out.push((camera(upper), c.0));
            }
            let mut c = Cdr::new(le);
            c.raw(&1_500_000u64.to_le_bytes());
            c.raw(&1_400_000u64.to_le_bytes());
            c.0.push(1);
            for v in [x as f32, 2.0, -3.0, 1.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.3] {
                c.raw(&v.to_le_bytes());
            }
            out.push((Arc::clone(&px4), c.0));
            let mut c = Cdr::new(le);
            c.u32(2);
            c.raw(&3i64.to_le_bytes());
            c.raw(&(-7i64).to_le_bytes());
            c.f64(x);
            c.raw(&(i32::from(sec == 0) - 1).to_le_bytes());
            c.string("ok");
            c.u32(4);
            c.raw(&5i64.to_le_bytes());
            c.0.push(1);
            c.header(sec, "");
            out.push((Arc::clone(&status), c.0));
        }
    }
    out
}

/// The fast path of `dec` against its reference for `T` on `data`: a value the fast path
/// gives is the reference's value; `Decoder::decode` is the reference (values and error
/// texts). Returns whether the fast path answered.
fn same<T: serde::de::DeserializeOwned + std::fmt::Debug>(
    dec: &Decoder,
    topic: &str,
    data: &[u8],
    label: &str,
) -> bool {
    let Decoder::Ros2(r) = dec else { panic!("{label}: not a ROS 2 channel") };
    let fast = r.decode_fast::<T>(data);
    let reference = dec.decode_reference::<T>(topic, data);
    let used = dec.decode::<T>(topic, data);
    let text = |x: &Result<T, uavtrack_analyzer::decode::DecodeError>| match x {
        Ok(v) => format!("{v:?}"),
        Err(e) => format!("error {e}"),
    };
    assert_eq!(text(&used), text(&reference), "{label}: decode is not the reference");
    match fast {
        Ok(v) => {
            let Ok(want) = &reference else {
                panic!(
                    "{label}: the fast path accepted what the reference refuses: {v:?}, {}",
                    text(&reference)
                )
            };
            assert_eq!(format!("{v:?}"), format!("{want:?}"), "{label}");
            true
        }
        Err(_) => false,
    }
}

/// Every analysis type (and the raw JSON value) through both paths.
fn all_types(dec: &Decoder, topic: &str, data: &[u8], label: &str) -> u32 {
    use uavtrack_analyzer::analyze::input::{
        ServoCalibrationIn, ServoFeaturesIn, ServoStateIn, TargetsIn, TrackerStatusIn,
    };
    use uavtrack_analyzer::format::{CameraCalibration, FrameTransforms, PoseInFrame};
    [
        same::<PoseInFrame>(dec, topic, data, label),
        same::<FrameTransforms>(dec, topic, data, label),
        same::<CameraCalibration>(dec, topic, data, label),
        same::<TargetsIn>(dec, topic, data, label),
        same::<TrackerStatusIn>(dec, topic, data, label),
        same::<ServoStateIn>(dec, topic, data, label),
        same::<ServoCalibrationIn>(dec, topic, data, label),
        same::<ServoFeaturesIn>(dec, topic, data, label),
        same::<serde_json::Value>(dec, topic, data, label),
    ]
    .into_iter()
    .map(u32::from)
    .sum()
}

#[test]
fn fast_path_equals_the_reference_on_bags_and_common_types() {
    let mut msgs = messages();
    let common = common_messages();
    msgs.extend(common.iter().cloned());
    let decoders: Vec<Decoder> = msgs.iter().map(|(c, _)| Decoder::for_channel(c)).collect();
    let mut answered = 0;
    for (k, ((ch, data), dec)) in msgs.iter().zip(&decoders).enumerate() {
        if matches!(dec, Decoder::Ros2(_)) {
            answered += all_types(dec, &ch.topic, data, &format!("message {k} of {}", ch.topic));
        }
    }
    // The common types decode by the fast path as their analysis type.
    use uavtrack_analyzer::analyze::input::{TargetsIn, TrackerStatusIn};
    use uavtrack_analyzer::format::{CameraCalibration, FrameTransforms, PoseInFrame};
    for (ch, data) in &common {
        let dec = Decoder::for_channel(ch);
        let Decoder::Ros2(r) = &dec else { panic!("{}", ch.topic) };
        let topic = ch.topic.as_str();
        // (fast path answered, reference answered)
        let both = |f: bool, r: bool| (f, r);
        let (fast, reference) = match topic {
            "/pose" | "/pose_cov" | "/odom" => both(
                r.decode_fast::<PoseInFrame>(data).is_ok(),
                dec.decode_reference::<PoseInFrame>(topic, data).is_ok(),
            ),
            "/tf" => both(
                r.decode_fast::<FrameTransforms>(data).is_ok(),
                dec.decode_reference::<FrameTransforms>(topic, data).is_ok(),
            ),
            "/camera_info" => both(
                r.decode_fast::<CameraCalibration>(data).is_ok(),
                dec.decode_reference::<CameraCalibration>(topic, data).is_ok(),
            ),
            "/truth" => both(
                r.decode_fast::<TargetsIn>(data).is_ok(),
                dec.decode_reference::<TargetsIn>(topic, data).is_ok(),
            ),
            "/tracker/status" => both(
                r.decode_fast::<TrackerStatusIn>(data).is_ok(),
                dec.decode_reference::<TrackerStatusIn>(topic, data).is_ok(),
            ),
            _ => (true, true), // px4: no plan, the reference decodes it
        };
        // A NaN position is no pose (`null` is no f64): both refuse; else both answer.
        let fast = fast == reference;
        assert!(fast, "{}: refused by the fast path", ch.topic);
    }
    eprintln!("{} messages, {answered} fast-path values equal to the reference", msgs.len());
}

#[test]
fn fast_path_equals_the_reference_on_mutated_messages() {
    let mut msgs = messages();
    msgs.extend(common_messages());
    let decoders: Vec<Decoder> = msgs.iter().map(|(c, _)| Decoder::for_channel(c)).collect();
    let mut rng = Rng(0x51_7CC1_B727_220A);
    let mut answered = 0;
    for case in 0..3000 {
        // Half of the cases on the common types (the end of the list).
        let k = if case % 2 == 0 {
            msgs.len() - 1 - rng.below(common_messages_len())
        } else {
            rng.below(msgs.len())
        };
        let (ch, data) = &msgs[k];
        let (bad, what) = mutate(&mut rng, data);
        let label = format!("case {case}: {} message, {what}", ch.topic);
        if matches!(decoders[k], Decoder::Ros2(_)) {
            answered +=
                std::panic::catch_unwind(|| all_types(&decoders[k], &ch.topic, &bad, &label))
                    .unwrap_or_else(|_| panic!("{label}: panicked"));
        }
    }
    eprintln!("3000 mutated messages, {answered} fast-path values equal to the reference");
    assert!(answered > 1000, "{answered}");
}

fn common_messages_len() -> usize {
    common_messages().len()
}
