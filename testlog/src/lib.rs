//! Test support: writes known-answer flight logs in the project's format from given
//! trajectories (closures of time), independent of the recorder. Used by the tests, the
//! fuzz test and the memory benchmark; not part of the analyzer (a dev-dependency only).
//!
//! What it must not know: the recorder (a second, independent writer is the point: a
//! recorder bug cannot hide in a test log written by the same code) and the analyzer.
//!
//! Every message at step k has log time k·dt (integer nanoseconds); messages of one step are
//! written in the order pose, tf, calibration (k = 0 only), truth, status.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use serde::Serialize;

use uavtrack_flightlog::{
    self as format, CameraCalibration, FrameTransform, FrameTransforms, Pose, PoseInFrame,
    Quaternion, ServoCalibration, ServoFeature, ServoFeatures, ServoState, TargetTruth, Targets,
    Timestamp, TrackerStatus, Vector3, topics,
};

/// Features (u, v, desired u, desired v) at a time.
pub type FeaturesFn = Box<dyn Fn(f64) -> Vec<[f64; 4]>>;
/// Live and desired camera poses at a time.
pub type PosesFn = Box<dyn Fn(f64) -> (Pose, Pose)>;

/// A position and orientation at a time.
pub type PoseFn = Box<dyn Fn(f64) -> ([f64; 3], Quaternion)>;

/// One target of a test log.
pub struct TestTarget {
    /// Id.
    pub id: i64,
    /// Kind.
    pub kind: String,
    /// World position at t (`None`: not valid then).
    pub pos: Box<dyn Fn(f64) -> Option<[f64; 3]>>,
}

/// A tracking log to write.
pub struct TrackingLogSpec {
    /// Steps (k = 0..=steps).
    pub steps: u64,
    /// Step, s.
    pub dt_s: f64,
    /// World→vehicle pose.
    pub vehicle: PoseFn,
    /// Vehicle→camera transform (`None`: not logged).
    pub mount: Option<([f64; 3], Quaternion)>,
    /// Calibration (`None`: not logged).
    pub calibration: Option<CameraCalibration>,
    /// Targets.
    pub targets: Vec<TestTarget>,
    /// Rejected ids at t (`None`: no status topic).
    pub rejected: Option<Box<dyn Fn(f64) -> Vec<i64>>>,
    /// Chunk compression.
    pub compression: Option<mcap::Compression>,
}

/// A square pinhole calibration: width = height = `size_px`, full field of view `fov_rad`.
#[must_use]
pub fn square_calibration(size_px: u32, fov_rad: f64) -> CameraCalibration {
    let f = f64::from(size_px) / 2.0 / (fov_rad / 2.0).tan();
    let c = f64::from(size_px) / 2.0;
    CameraCalibration {
        timestamp: Timestamp::default(),
        frame_id: format::FRAME_CAMERA.into(),
        width: size_px,
        height: size_px,
        distortion_model: "plumb_bob".into(),
        D: vec![0.0; 5],
        K: vec![f, 0.0, c, 0.0, f, c, 0.0, 0.0, 1.0],
        R: vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        P: vec![f, 0.0, c, 0.0, 0.0, f, c, 0.0, 0.0, 0.0, 1.0, 0.0],
    }
}

/// The quaternion of a rotation by `angle_rad` about a unit axis.
#[must_use]
pub fn axis_angle(axis: [f64; 3], angle_rad: f64) -> Quaternion {
    let (s, c) = (angle_rad / 2.0).sin_cos();
    Quaternion { x: axis[0] * s, y: axis[1] * s, z: axis[2] * s, w: c }
}

/// Hamilton product a·b.
#[must_use]
pub fn quat_mul(a: Quaternion, b: Quaternion) -> Quaternion {
    Quaternion {
        w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
        x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    }
}

/// The project's downward camera in the vehicle frame: optical axis = body −z, image right =
/// body x (a rotation by π about body x).
#[must_use]
pub fn camera_down() -> Quaternion {
    Quaternion { x: 1.0, y: 0.0, z: 0.0, w: 0.0 }
}

struct Out<W: Write + Seek> {
    w: mcap::Writer<W>,
    seq: u32,
}

impl<W: Write + Seek> Out<W> {
    fn channel<T: format::Message>(&mut self, topic: &str) -> mcap::McapResult<u16> {
        let schema = format::schema_json::<T>();
        let sid = self.w.add_schema(T::SCHEMA_NAME, "jsonschema", schema.as_bytes())?;
        self.w.add_channel(sid, topic, "json", &BTreeMap::new())
    }

    fn write<T: Serialize>(&mut self, ch: u16, t_ns: u64, msg: &T) -> mcap::McapResult<()> {
        let data =
            serde_json::to_vec(msg).map_err(|e| mcap::McapError::Io(std::io::Error::other(e)))?;
        self.seq = self.seq.wrapping_add(1);
        self.w.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id: ch,
                sequence: self.seq,
                log_time: t_ns,
                publish_time: t_ns,
            },
            &data,
        )
    }
}

fn pose_of(p: [f64; 3], q: Quaternion) -> Pose {
    Pose { position: Vector3 { x: p[0], y: p[1], z: p[2] }, orientation: q }
}

/// Writes a tracking log; returns the writer's output.
///
/// # Errors
/// Whatever the MCAP writer reports.
pub fn write_tracking_log<W: Write + Seek>(out: W, spec: &TrackingLogSpec) -> mcap::McapResult<W> {
    let w = mcap::WriteOptions::new().compression(spec.compression).create(out)?;
    let mut o = Out { w, seq: 0 };
    let pose_ch = o.channel::<PoseInFrame>(topics::VEHICLE_POSE)?;
    let tf_ch = o.channel::<FrameTransforms>(topics::TF)?;
    let cal_ch = match spec.calibration {
        Some(_) => Some(o.channel::<CameraCalibration>(topics::CAMERA_CALIBRATION)?),
        None => None,
    };
    let truth_ch = o.channel::<Targets>(topics::TARGETS_TRUTH)?;
    let status_ch = match spec.rejected {
        Some(_) => Some(o.channel::<TrackerStatus>(topics::TRACKER_STATUS)?),
        None => None,
    };
    for k in 0..=spec.steps {
        let t = k as f64 * spec.dt_s;
        let t_ns = Timestamp::nanos_of_seconds(t);
        let ts = Timestamp::from_nanos(t_ns);
        let (p, q) = (spec.vehicle)(t);
        o.write(
            pose_ch,
            t_ns,
            &PoseInFrame {
                timestamp: ts,
                frame_id: format::FRAME_WORLD.into(),
                pose: pose_of(p, q),
            },
        )?;
        let mut tf = vec![FrameTransform {
            timestamp: ts,
            parent_frame_id: format::FRAME_WORLD.into(),
            child_frame_id: format::FRAME_VEHICLE.into(),
            translation: Vector3 { x: p[0], y: p[1], z: p[2] },
            rotation: q,
        }];
        if let Some((mp, mq)) = spec.mount {
            tf.push(FrameTransform {
                timestamp: ts,
                parent_frame_id: format::FRAME_VEHICLE.into(),
                child_frame_id: format::FRAME_CAMERA.into(),
                translation: Vector3 { x: mp[0], y: mp[1], z: mp[2] },
                rotation: mq,
            });
        }
        o.write(tf_ch, t_ns, &FrameTransforms { transforms: tf })?;
        if let (Some(ch), Some(c), 0) = (cal_ch, &spec.calibration, k) {
            o.write(ch, t_ns, &CameraCalibration { timestamp: ts, ..c.clone() })?;
        }
        let targets = spec
            .targets
            .iter()
            .enumerate()
            .map(|(slot, tt)| {
                let pos = (tt.pos)(t);
                let [x, y, z] = pos.unwrap_or([0.0; 3]);
                TargetTruth {
                    slot: slot as u32,
                    id: tt.id,
                    kind: tt.kind.clone(),
                    valid: pos.is_some(),
                    x_m: x,
                    y_m: y,
                    z_m: z,
                    vx_m_s: 0.0,
                    vy_m_s: 0.0,
                }
            })
            .collect();
        o.write(
            truth_ch,
            t_ns,
            &Targets { timestamp: ts, frame_id: format::FRAME_WORLD.into(), targets },
        )?;
        if let (Some(ch), Some(rej)) = (status_ch, &spec.rejected) {
            let rejected_ids = rej(t);
            let tracked_ids =
                spec.targets.iter().map(|x| x.id).filter(|id| !rejected_ids.contains(id)).collect();
            o.write(
                ch,
                t_ns,
                &TrackerStatus {
                    timestamp: ts,
                    z_required_m: p[2],
                    tracked_ids,
                    rejected_ids,
                    mpc_status_text: "ok".into(),
                    ..TrackerStatus::default()
                },
            )?;
        }
    }
    o.w.finish()?;
    Ok(o.w.into_inner())
}

/// A servo log to write.
pub struct ServoLogSpec {
    /// Steps (k = 0..=steps).
    pub steps: u64,
    /// Step, s.
    pub dt_s: f64,
    /// ‖ê_v‖ at t.
    pub e_v: Box<dyn Fn(f64) -> f64>,
    /// ‖ẽ_ωn‖ at t.
    pub e_w: Box<dyn Fn(f64) -> f64>,
    /// Gains (k_v, k_ω), written in every state message and in the calibration message.
    pub gains: (f64, f64),
    /// Features (u, v, desired u, desired v) at t (`None`: no features topic).
    pub features: Option<FeaturesFn>,
    /// Live and desired camera poses at t (`None`: not logged).
    pub poses: Option<PosesFn>,
}

/// Writes a servo log.
///
/// # Errors
/// Whatever the MCAP writer reports.
pub fn write_servo_log<W: Write + Seek>(out: W, spec: &ServoLogSpec) -> mcap::McapResult<W> {
    let w = mcap::WriteOptions::new().create(out)?;
    let mut o = Out { w, seq: 0 };
    let state_ch = o.channel::<ServoState>(topics::SERVO_STATE)?;
    let cal_ch = o.channel::<ServoCalibration>(topics::SERVO_CALIBRATION)?;
    let feat_ch = match spec.features {
        Some(_) => Some(o.channel::<ServoFeatures>(topics::SERVO_FEATURES)?),
        None => None,
    };
    let pose_chs = match spec.poses {
        Some(_) => Some((
            o.channel::<PoseInFrame>(topics::CAMERA_POSE_LIVE)?,
            o.channel::<PoseInFrame>(topics::CAMERA_POSE_DESIRED)?,
        )),
        None => None,
    };
    let (k_v, k_w) = spec.gains;
    for k in 0..=spec.steps {
        let t = k as f64 * spec.dt_s;
        let t_ns = Timestamp::nanos_of_seconds(t);
        let ts = Timestamp::from_nanos(t_ns);
        if k == 0 {
            o.write(
                cal_ch,
                t_ns,
                &ServoCalibration { timestamp: ts, k_v, k_w, ..ServoCalibration::default() },
            )?;
        }
        let (ev, ew) = ((spec.e_v)(t), (spec.e_w)(t));
        o.write(
            state_ch,
            t_ns,
            &ServoState {
                timestamp: ts,
                e_v: Vector3 { x: ev, y: 0.0, z: 0.0 },
                e_v_norm: ev,
                e_wn_rad: Vector3 { x: 0.0, y: 0.0, z: ew },
                e_wn_norm_rad: ew,
                k_v,
                k_w,
                ..ServoState::default()
            },
        )?;
        if let (Some(ch), Some(f)) = (feat_ch, &spec.features) {
            let features = f(t)
                .into_iter()
                .enumerate()
                .map(|(i, [u, v, du, dv])| ServoFeature {
                    index: i as u32,
                    u_px: u,
                    v_px: v,
                    desired_u_px: du,
                    desired_v_px: dv,
                    in_front: true,
                    in_image: true,
                    ..ServoFeature::default()
                })
                .collect();
            o.write(ch, t_ns, &ServoFeatures { timestamp: ts, features })?;
        }
        if let (Some((cl, cd)), Some(p)) = (pose_chs, &spec.poses) {
            let (live, desired) = p(t);
            o.write(
                cl,
                t_ns,
                &PoseInFrame { timestamp: ts, frame_id: format::FRAME_WORLD.into(), pose: live },
            )?;
            o.write(
                cd,
                t_ns,
                &PoseInFrame { timestamp: ts, frame_id: format::FRAME_WORLD.into(), pose: desired },
            )?;
        }
    }
    o.w.finish()?;
    Ok(o.w.into_inner())
}
