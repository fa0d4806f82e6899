//! Shared by the recorder tests: run infos and snapshots built by hand (no FMUs), a tiny
//! seeded generator, and reading a recorded log back.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::Cursor;

use uavtrack_master::{FmuInfo, InputSource, RunInfo, Sink, Snapshot, Value};
use uavtrack_recorder::{McapRecorder, RecorderOptions};

/// splitmix64: a small deterministic generator for test inputs.
pub struct Gen(pub u64);

impl Gen {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn fmu(instance: &str, model: &str, params: &[(&str, Value)]) -> FmuInfo {
    FmuInfo {
        instance: instance.into(),
        model_identifier: model.into(),
        fmi_version: uavtrack_master::FmiVersion::V3,
        instantiation_token: format!("{{token-{model}}}"),
        path: format!("/somewhere/target/fmu/fmi3/{model}.fmu"),
        step_s: 0.01,
        parameters: params.iter().map(|(k, v)| ((*k).to_string(), v.clone())).collect(),
        inputs: BTreeMap::new(),
    }
}

/// The multirotor instance: a constant 2 m/s east wind, the other axes at their start value.
fn vehicle() -> FmuInfo {
    let mut v = fmu("vehicle", "multirotor", &[]);
    v.inputs = BTreeMap::from([
        ("wind_x_m_s".to_string(), InputSource::Constant(Value::Real(2.0))),
        ("wind_y_m_s".to_string(), InputSource::Start(Some("0.0".into()))),
        ("wind_z_m_s".to_string(), InputSource::Start(Some("0.0".into()))),
    ]);
    v
}

/// The tracking camera of a test run.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    pub fixed: bool,
    pub tilt_pitch_rad: f64,
    pub tilt_roll_rad: f64,
    pub fov_x_rad: f64,
    pub fov_y_rad: f64,
}

pub fn tracking_info(c: &Camera) -> RunInfo {
    let tracker = fmu(
        "tracker",
        "tracker",
        &[
            ("camera", Value::Str(if c.fixed { "fixed" } else { "gimbaled" }.into())),
            ("fov_x_rad", Value::Real(c.fov_x_rad)),
            ("fov_y_rad", Value::Real(c.fov_y_rad)),
            ("camera_tilt_pitch_rad", Value::Real(c.tilt_pitch_rad)),
            ("camera_tilt_roll_rad", Value::Real(c.tilt_roll_rad)),
            ("tilt_max_rad", Value::Real(0.5)),
            ("thrust_min", Value::Real(0.3)),
            ("thrust_max", Value::Real(2.0)),
            ("seed", Value::Int(3)),
        ],
    );
    RunInfo {
        scenario_name: "test-tracking".into(),
        scenario_kind: "tracking".to_owned(),
        scenario_toml: "name = \"test-tracking\"\n[[instance]]\nname = \"vehicle\"\n\
                        [instance.inputs]\nwind_x_m_s = 2.0\n"
            .into(),
        seed: 42,
        start_time_s: 0.0,
        stop_time_s: 1.0,
        step_s: 0.01,
        software_version: "test".into(),
        fmus: vec![tracker, vehicle(), fmu("targets", "targets", &[])],
    }
}

/// One vehicle state and the target positions of a tracking snapshot.
#[derive(Clone, Debug)]
pub struct TrackingSample {
    pub time_s: f64,
    pub pos_m: [f64; 3],
    pub roll_rad: f64,
    pub pitch_rad: f64,
    /// (x, y, valid, rejected) per slot.
    pub targets: Vec<(f64, f64, bool, bool)>,
}

pub fn tracking_snapshot(s: &TrackingSample) -> Snapshot {
    let mut vehicle = BTreeMap::new();
    let r = |m: &mut BTreeMap<String, Value>, k: &str, v: f64| {
        m.insert(k.to_string(), Value::Real(v));
    };
    for (k, v) in [
        ("x_m", s.pos_m[0]),
        ("y_m", s.pos_m[1]),
        ("z_m", s.pos_m[2]),
        ("vx_m_s", 0.5),
        ("vy_m_s", -0.25),
        ("vz_m_s", 0.0),
        ("roll_rad", s.roll_rad),
        ("pitch_rad", s.pitch_rad),
        ("thrust", 1.0),
        ("cam_x_m", 0.0),
        ("cam_y_m", 0.0),
        ("gimbal_roll_rad", -s.roll_rad),
        ("gimbal_pitch_rad", -s.pitch_rad),
    ] {
        r(&mut vehicle, k, v);
    }
    let mut tracker = BTreeMap::new();
    for (k, v) in [
        ("roll_cmd_rad", 0.1),
        ("pitch_cmd_rad", -0.5),
        ("thrust_cmd", 1.1),
        ("ref_x_m", 1.0),
        ("ref_y_m", 2.0),
        ("ref_z_m", 30.0),
        ("z_required_m", 28.0),
        ("wind_est_x_m_s", 1.9),
        ("wind_est_y_m_s", 0.9),
    ] {
        r(&mut tracker, k, v);
    }
    for (k, v) in [
        ("mpc_status", 1),
        ("fallback_count", 0),
        ("active_constraints", 2),
        ("band", 3),
        ("tracked_count", 0),
        ("rejection_events", 1),
    ] {
        tracker.insert(k.to_string(), Value::Int(v));
    }
    let mut targets = BTreeMap::new();
    targets.insert("valid_count".to_string(), Value::Int(0));
    for (i, &(x, y, valid, rejected)) in s.targets.iter().enumerate() {
        let n = |k: &str| format!("target[{i}].{k}");
        targets.insert(n("id"), Value::Int(if valid { 100 + i as i64 } else { -1 }));
        targets.insert(n("valid"), Value::Bool(valid));
        targets.insert(n("kind"), Value::Int((i % 4) as i64));
        for (k, v) in [("x_m", x), ("y_m", y), ("vx_m_s", 1.0), ("vy_m_s", 0.0)] {
            targets.insert(n(k), Value::Real(v));
        }
        targets.insert(n("measured"), Value::Bool(valid));
        for (k, v) in [("x_meas_m", x + 0.1), ("y_meas_m", y - 0.1), ("t_meas_s", s.time_s)] {
            targets.insert(n(k), Value::Real(v));
        }
        tracker.insert(n("tracked"), Value::Bool(valid && !rejected));
        tracker.insert(n("rejected"), Value::Bool(valid && rejected));
        tracker.insert(n("predicted_in_view"), Value::Bool(false));
    }
    Snapshot {
        time_s: s.time_s,
        outputs: BTreeMap::from([
            ("vehicle".to_string(), vehicle),
            ("tracker".to_string(), tracker),
            ("targets".to_string(), targets),
        ]),
    }
}

/// Records a run into memory.
pub fn record(info: &RunInfo, snapshots: &[Snapshot], options: RecorderOptions) -> Vec<u8> {
    let mut rec = McapRecorder::new(Cursor::new(Vec::new()), options);
    rec.start(info).unwrap();
    for s in snapshots {
        rec.sample(s).unwrap();
    }
    rec.finish().unwrap();
    rec.into_inner().unwrap().into_inner()
}

/// (topic, log time, JSON) of every message, in file order.
pub fn messages(bytes: &[u8]) -> Vec<(String, u64, serde_json::Value)> {
    mcap::MessageStream::new(bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            assert_eq!(m.log_time, m.publish_time);
            (m.channel.topic.clone(), m.log_time, serde_json::from_slice(&m.data).unwrap())
        })
        .collect()
}
