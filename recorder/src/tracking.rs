//! Tracking runs: the multirotor, targets and tracker FMUs → messages.
//!
//! | topic | from | rate |
//! |---|---|---|
//! | `/tf` | world→vehicle: the multirotor's position and R_y(pitch) R_x(roll); vehicle→camera: the mount in the optical convention ([`geometry::Mount`]: the gimbal angles of the multirotor for `camera = gimbaled`, the tracker's `camera_tilt_*` for `fixed`), zero translation (the camera sits at the mass center) | every `state_period_s` |
//! | `/vehicle/pose` | the vehicle pose in world | every `state_period_s` |
//! | `/vehicle/state` | multirotor outputs, the tracker's commands, the wind (the multirotor instance's `wind_*` inputs: the scenario's constants, else the FMU's start values, else the outputs that drive them, e.g. the `wind` FMU's), gimbal angles (0 for a fixed camera) | every `state_period_s` |
//! | `/camera/calibration` | the pinhole derived from the tracker's `fov_x_rad`, `fov_y_rad` ([`geometry::TrackingIntrinsics`]) | first sample, then every whole second |
//! | `/targets/truth` | every slot of the targets FMU (kind codes 0 walk, 1 bike, 2 car, 3 other) | every `targets_period_s` |
//! | `/targets/measured` | the newest measurement of every slot | every `targets_period_s` |
//! | `/tracker/status` | tracker outputs; ids by slot (slot i of the tracker is slot i of the targets); `saturated` = a command at the tracker's own limit (`tilt_max_rad`, `thrust_min`, `thrust_max`, relative tolerance 1e-9) | every `targets_period_s` |
//! | `/scene` | one entity per valid target (`target/<id>`: sphere of 1 m at the target, colored in view / out of view / rejected, label, metadata), `footprint` (image corners projected on z = 0, a line loop; absent while a corner misses the ground), `reference` (the tracker's reference point); every update deletes all entities first | every `scene_period_s` |
//!
//! "In view" in the scene is computed from the logged geometry (tf and K), the same test
//! the analyzer recomputes; `tests/record_geometry.rs` proves it equals
//! `uavtrack_models::tracking::camera::CameraModel::in_view`.

use super::geometry::{self, Mount, PlacedCamera, TrackingIntrinsics};
use super::{Batch, ChannelSpec, Outputs, Params, RecordError, RecorderOptions, colors, one_of};
use uavtrack_flightlog::{
    self as format, CameraCalibration, FrameTransform, FrameTransforms, KeyValuePair,
    LinePrimitive, Point3, Pose, PoseInFrame, SceneEntity, SceneEntityDeletion, SceneUpdate,
    SpherePrimitive, TargetMeasurement, TargetMeasurements, TargetTruth, Targets, TextPrimitive,
    Timestamp, TrackerStatus, Vector3, VehicleState, topics,
};
use uavtrack_master::{FmuInfo, InputSource, RunInfo};

/// How the camera is mounted (from the tracker's `camera` parameter).
#[derive(Clone, Copy, Debug, PartialEq)]
enum MountKind {
    Gimbaled,
    Fixed { tilt_pitch_rad: f64, tilt_roll_rad: f64 },
}

/// A decimation clock on the nanosecond grid: due at the first sample and then at the
/// first sample at or after each multiple of the period (period 0: every sample).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Every {
    period_ns: u64,
    next_ns: Option<u64>,
}

impl Every {
    pub(crate) fn new(period_s: f64) -> Self {
        Self { period_ns: Timestamp::nanos_of_seconds(period_s), next_ns: None }
    }

    pub(crate) fn due(&mut self, t_ns: u64) -> bool {
        if self.next_ns.is_some_and(|n| t_ns < n) {
            return false;
        }
        self.next_ns = Some(match t_ns.checked_div(self.period_ns) {
            Some(k) => (k + 1) * self.period_ns,
            None => t_ns + 1,
        });
        true
    }
}

/// The tracking layout: instance names, camera, limits, clocks.
#[derive(Debug)]
pub struct TrackingLayout {
    vehicle: String,
    targets: String,
    tracker: String,
    mount: MountKind,
    intrinsics: TrackingIntrinsics,
    tilt_max_rad: f64,
    thrust_min: f64,
    thrust_max: f64,
    wind: [WindAxis; 3],
    calibration: Every,
    state_clock: Every,
    targets_clock: Every,
    scene_clock: Every,
    /// The output names of each target slot seen so far (built once, not per sample).
    slot_names: Vec<SlotNames>,
}

/// The output names `target[<slot>].<field>` of one slot that the recorder reads.
#[derive(Debug)]
struct SlotNames {
    names: Vec<(&'static str, String)>,
}

impl SlotNames {
    /// The fields read per slot (targets FMU, then the tracker's flags).
    const FIELDS: [&'static str; 14] = [
        "id",
        "kind",
        "valid",
        "x_m",
        "y_m",
        "vx_m_s",
        "vy_m_s",
        "measured",
        "x_meas_m",
        "y_meas_m",
        "t_meas_s",
        "tracked",
        "rejected",
        "predicted_in_view",
    ];

    fn new(slot: u32) -> Self {
        Self { names: Self::FIELDS.iter().map(|f| (*f, format!("target[{slot}].{f}"))).collect() }
    }

    /// `target[<slot>].<field>` (`field` one of [`Self::FIELDS`]).
    fn get(&self, field: &str) -> &str {
        self.names.iter().find(|(f, _)| *f == field).map_or("", |(_, n)| n.as_str())
    }
}

impl TrackingLayout {
    /// The channels of a tracking run, in writing order.
    #[must_use]
    pub fn channels() -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::of::<FrameTransforms>(topics::TF),
            ChannelSpec::of::<PoseInFrame>(topics::VEHICLE_POSE),
            ChannelSpec::of::<VehicleState>(topics::VEHICLE_STATE),
            ChannelSpec::of::<CameraCalibration>(topics::CAMERA_CALIBRATION),
            ChannelSpec::of::<Targets>(topics::TARGETS_TRUTH),
            ChannelSpec::of::<TargetMeasurements>(topics::TARGETS_MEASURED),
            ChannelSpec::of::<TrackerStatus>(topics::TRACKER_STATUS),
            ChannelSpec::of::<SceneUpdate>(topics::SCENE),
        ]
    }

    /// Finds the instances and reads the camera and limits from the tracker's parameters.
    ///
    /// # Errors
    /// A missing FMU or parameter, or a field of view the pinhole cannot represent.
    pub fn new(info: &RunInfo, options: &RecorderOptions) -> Result<Self, RecordError> {
        let vehicle = one_of(info, "tracking", "multirotor")?;
        let targets = one_of(info, "tracking", "targets")?;
        let tracker = one_of(info, "tracking", "tracker")?;
        let p = Params::new(tracker);
        let mount = match p.string("camera")? {
            "gimbaled" => MountKind::Gimbaled,
            "fixed" => MountKind::Fixed {
                tilt_pitch_rad: p.real("camera_tilt_pitch_rad")?,
                tilt_roll_rad: p.real("camera_tilt_roll_rad")?,
            },
            other => {
                return Err(RecordError::BadParameter {
                    instance: tracker.instance.clone(),
                    variable: "camera".into(),
                    reason: format!("`{other}`: expected gimbaled or fixed"),
                });
            }
        };
        let (fx, fy) = (p.real("fov_x_rad")?, p.real("fov_y_rad")?);
        let intrinsics =
            TrackingIntrinsics::from_fov(fx, fy, options.image_width_px).ok_or_else(|| {
                RecordError::BadParameter {
                    instance: tracker.instance.clone(),
                    variable: "fov_x_rad, fov_y_rad".into(),
                    reason: format!("({fx}, {fy}) must both be in (0, pi), image width > 0"),
                }
            })?;
        Ok(Self {
            vehicle: vehicle.instance.clone(),
            targets: targets.instance.clone(),
            tracker: tracker.instance.clone(),
            mount,
            intrinsics,
            tilt_max_rad: p.real("tilt_max_rad")?,
            thrust_min: p.real("thrust_min")?,
            thrust_max: p.real("thrust_max")?,
            wind: run_wind(vehicle)?,
            calibration: Every::new(1.0),
            state_clock: Every::new(options.state_period_s),
            targets_clock: Every::new(options.targets_period_s),
            scene_clock: Every::new(options.scene_period_s),
            slot_names: Vec::new(),
        })
    }

    /// The derived intrinsics.
    #[must_use]
    pub fn intrinsics(&self) -> TrackingIntrinsics {
        self.intrinsics
    }

    /// The messages of one sample.
    ///
    /// # Errors
    /// A missing or mistyped output.
    pub fn sample(
        &mut self,
        o: &mut Outputs<'_>,
        t_ns: u64,
        batch: &mut Batch,
    ) -> Result<(), RecordError> {
        let state_due = self.state_clock.due(t_ns);
        let calibration_due = self.calibration.due(t_ns);
        let targets_due = self.targets_clock.due(t_ns);
        let scene_due = self.scene_clock.due(t_ns);
        if !(state_due || calibration_due || targets_due || scene_due) {
            return Ok(());
        }
        let ts = Timestamp::from_nanos(t_ns);
        let (v, tr, tg) = (self.vehicle.as_str(), self.tracker.as_str(), self.targets.as_str());
        let pos = [o.real(v, "x_m")?, o.real(v, "y_m")?, o.real(v, "z_m")?];
        let vel = [o.real(v, "vx_m_s")?, o.real(v, "vy_m_s")?, o.real(v, "vz_m_s")?];
        let (roll, pitch) = (o.real(v, "roll_rad")?, o.real(v, "pitch_rad")?);
        let (g_roll, g_pitch) = match self.mount {
            MountKind::Gimbaled => (o.real(v, "gimbal_roll_rad")?, o.real(v, "gimbal_pitch_rad")?),
            MountKind::Fixed { .. } => (0.0, 0.0),
        };
        let mount = match self.mount {
            MountKind::Gimbaled => {
                Mount::Gimbaled { gimbal_roll_rad: g_roll, gimbal_pitch_rad: g_pitch }
            }
            MountKind::Fixed { tilt_pitch_rad, tilt_roll_rad } => {
                Mount::Fixed { tilt_pitch_rad, tilt_roll_rad }
            }
        };
        let world_from_vehicle = geometry::world_from_vehicle(roll, pitch);
        let vehicle_from_optical = mount.vehicle_from_optical();
        let q_vehicle = geometry::quaternion_of(&world_from_vehicle);
        let q_camera = geometry::quaternion_of(&vehicle_from_optical);
        let camera = PlacedCamera {
            world_from_optical: geometry::mul(&world_from_vehicle, &vehicle_from_optical),
            origin_m: pos,
        };

        let cmd =
            [o.real(tr, "roll_cmd_rad")?, o.real(tr, "pitch_cmd_rad")?, o.real(tr, "thrust_cmd")?];
        if state_due {
            let mut wind = [0.0; 3];
            for (w, axis) in wind.iter_mut().zip(&self.wind) {
                *w = match axis {
                    WindAxis::Constant(x) => *x,
                    WindAxis::Output { instance, variable } => o.real(instance, variable)?,
                };
            }
            batch.push(
                topics::TF,
                &FrameTransforms {
                    transforms: vec![
                        FrameTransform {
                            timestamp: ts,
                            parent_frame_id: format::FRAME_WORLD.into(),
                            child_frame_id: format::FRAME_VEHICLE.into(),
                            translation: geometry::vector3(pos),
                            rotation: q_vehicle,
                        },
                        FrameTransform {
                            timestamp: ts,
                            parent_frame_id: format::FRAME_VEHICLE.into(),
                            child_frame_id: format::FRAME_CAMERA.into(),
                            translation: Vector3::default(),
                            rotation: q_camera,
                        },
                    ],
                },
            );
            batch.push(
                topics::VEHICLE_POSE,
                &PoseInFrame {
                    timestamp: ts,
                    frame_id: format::FRAME_WORLD.into(),
                    pose: Pose { position: geometry::vector3(pos), orientation: q_vehicle },
                },
            );
            batch.push(
                topics::VEHICLE_STATE,
                &VehicleState {
                    timestamp: ts,
                    position_m: geometry::vector3(pos),
                    velocity_m_s: geometry::vector3(vel),
                    roll_rad: roll,
                    pitch_rad: pitch,
                    thrust: o.real(v, "thrust")?,
                    roll_cmd_rad: cmd[0],
                    pitch_cmd_rad: cmd[1],
                    thrust_cmd: cmd[2],
                    wind_m_s: geometry::vector3(wind),
                    gimbal_roll_rad: g_roll,
                    gimbal_pitch_rad: g_pitch,
                },
            );
        }
        if calibration_due {
            batch.push(topics::CAMERA_CALIBRATION, &calibration(&self.intrinsics, ts));
        }
        if !(targets_due || scene_due) {
            return Ok(());
        }

        // Slots, in index order, as many as the targets FMU has.
        let mut truth = Vec::new();
        let mut measured = Vec::new();
        let mut tracked = Vec::new();
        let mut rejected = Vec::new();
        let mut predicted = Vec::new();
        for slot in 0u32.. {
            if self.slot_names.len() <= slot as usize {
                self.slot_names.push(SlotNames::new(slot));
            }
            let names = &self.slot_names[slot as usize];
            let n = |x: &str| names.get(x);
            if !o.has(tg, n("id")) {
                break;
            }
            let id = o.int(tg, n("id"))?;
            truth.push(TargetTruth {
                slot,
                id,
                kind: kind_text(o.int(tg, n("kind"))?).into(),
                valid: o.boolean(tg, n("valid"))?,
                x_m: o.real(tg, n("x_m"))?,
                y_m: o.real(tg, n("y_m"))?,
                z_m: 0.0,
                vx_m_s: o.real(tg, n("vx_m_s"))?,
                vy_m_s: o.real(tg, n("vy_m_s"))?,
            });
            measured.push(TargetMeasurement {
                slot,
                id,
                measured: o.boolean(tg, n("measured"))?,
                x_m: o.real(tg, n("x_meas_m"))?,
                y_m: o.real(tg, n("y_meas_m"))?,
                t_meas_s: o.real(tg, n("t_meas_s"))?,
            });
            let flag = |x: &str| -> Result<bool, RecordError> {
                // The tracker may have fewer slots than the targets FMU.
                if o.has(tr, n(x)) { o.boolean(tr, n(x)) } else { Ok(false) }
            };
            let (is_tracked, is_rejected, is_predicted) =
                (flag("tracked")?, flag("rejected")?, flag("predicted_in_view")?);
            if id >= 0 {
                if is_tracked {
                    tracked.push(id);
                }
                if is_rejected {
                    rejected.push(id);
                }
                if is_predicted {
                    predicted.push(id);
                }
            }
        }
        let reference = [o.real(tr, "ref_x_m")?, o.real(tr, "ref_y_m")?, o.real(tr, "ref_z_m")?];

        if targets_due {
            let mpc_status = o.int(tr, "mpc_status")?;
            let tol = 1e-9;
            let saturated = cmd[0].abs() >= self.tilt_max_rad * (1.0 - tol)
                || cmd[1].abs() >= self.tilt_max_rad * (1.0 - tol)
                || cmd[2] <= self.thrust_min * (1.0 + tol)
                || cmd[2] >= self.thrust_max * (1.0 - tol);
            batch.push(
                topics::TARGETS_TRUTH,
                &Targets {
                    timestamp: ts,
                    frame_id: format::FRAME_WORLD.into(),
                    targets: truth.clone(),
                },
            );
            batch.push(
                topics::TARGETS_MEASURED,
                &TargetMeasurements {
                    timestamp: ts,
                    frame_id: format::FRAME_WORLD.into(),
                    targets: measured,
                },
            );
            batch.push(
                topics::TRACKER_STATUS,
                &TrackerStatus {
                    timestamp: ts,
                    reference_m: geometry::vector3(reference),
                    z_required_m: o.real(tr, "z_required_m")?,
                    band: o.int(tr, "band")?,
                    tracked_ids: tracked,
                    rejected_ids: rejected.clone(),
                    predicted_in_view_ids: predicted,
                    mpc_status,
                    mpc_status_text: mpc_status_text(mpc_status).into(),
                    active_constraints: o.int(tr, "active_constraints")?,
                    fallback_count: o.int(tr, "fallback_count")?,
                    rejection_events: o.int(tr, "rejection_events")?,
                    wind_estimate_m_s: Vector3 {
                        x: o.real(tr, "wind_est_x_m_s")?,
                        y: o.real(tr, "wind_est_y_m_s")?,
                        z: 0.0,
                    },
                    roll_cmd_rad: cmd[0],
                    pitch_cmd_rad: cmd[1],
                    thrust_cmd: cmd[2],
                    saturated,
                },
            );
        }
        if scene_due {
            batch.push(topics::SCENE, &self.scene(ts, &camera, &truth, &rejected, reference));
        }
        Ok(())
    }

    fn scene(
        &self,
        ts: Timestamp,
        camera: &PlacedCamera,
        truth: &[TargetTruth],
        rejected: &[i64],
        reference: [f64; 3],
    ) -> SceneUpdate {
        let entity = |id: String| SceneEntity {
            timestamp: ts,
            frame_id: format::FRAME_WORLD.into(),
            id,
            ..SceneEntity::default()
        };
        let at = |p: [f64; 3]| Pose { position: geometry::vector3(p), ..Pose::default() };
        let mut entities = Vec::new();
        for t in truth.iter().filter(|t| t.valid) {
            let p = [t.x_m, t.y_m, t.z_m];
            let in_view = self.intrinsics.in_view(camera.to_optical(p));
            let is_rejected = rejected.contains(&t.id);
            let color = if is_rejected {
                colors::REJECTED
            } else if in_view {
                colors::IN_VIEW
            } else {
                colors::OUT_OF_VIEW
            };
            let kv = |k: &str, v: String| KeyValuePair { key: k.into(), value: v };
            entities.push(SceneEntity {
                metadata: vec![
                    kv("id", t.id.to_string()),
                    kv("kind", t.kind.clone()),
                    kv("in_view", in_view.to_string()),
                    kv("rejected", is_rejected.to_string()),
                ],
                spheres: vec![SpherePrimitive {
                    pose: at(p),
                    size: Vector3 { x: 1.0, y: 1.0, z: 1.0 },
                    color,
                }],
                texts: vec![TextPrimitive {
                    pose: at([p[0], p[1], p[2] + 1.5]),
                    billboard: true,
                    font_size: 14.0,
                    scale_invariant: true,
                    color: colors::TEXT,
                    text: format!("{} {}", t.id, t.kind),
                }],
                ..entity(format!("target/{}", t.id))
            });
        }
        let mut footprint = entity("footprint".into());
        if let Some(corners) = camera.ground_footprint(&self.intrinsics) {
            footprint.lines.push(LinePrimitive {
                line_type: 1,
                pose: Pose::default(),
                thickness: 2.0,
                scale_invariant: true,
                points: corners.iter().map(|c| Point3 { x: c[0], y: c[1], z: c[2] }).collect(),
                color: colors::FOOTPRINT,
                ..LinePrimitive::default()
            });
        }
        entities.push(footprint);
        let mut reference_entity = entity("reference".into());
        reference_entity.spheres.push(SpherePrimitive {
            pose: at(reference),
            size: Vector3 { x: 0.8, y: 0.8, z: 0.8 },
            color: colors::REFERENCE,
        });
        entities.push(reference_entity);
        SceneUpdate {
            deletions: vec![SceneEntityDeletion {
                timestamp: ts,
                deletion_type: 1,
                id: String::new(),
            }],
            entities,
        }
    }
}

/// The `foxglove.CameraCalibration` of the tracking camera.
#[must_use]
pub fn calibration(k: &TrackingIntrinsics, ts: Timestamp) -> CameraCalibration {
    CameraCalibration {
        timestamp: ts,
        frame_id: format::FRAME_CAMERA.into(),
        width: k.width_px,
        height: k.height_px,
        distortion_model: "plumb_bob".into(),
        D: vec![0.0; 5],
        K: k.k().to_vec(),
        R: vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        P: vec![k.fx_px, 0.0, k.cx_px, 0.0, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0],
    }
}

/// Target kind code of the targets FMU → text.
#[must_use]
pub fn kind_text(code: i64) -> &'static str {
    match code {
        0 => "walk",
        1 => "bike",
        2 => "car",
        _ => "other",
    }
}

/// The tracker FMU's `mpc_status` → text.
#[must_use]
pub fn mpc_status_text(code: i64) -> &'static str {
    match code {
        0 => "unconstrained optimum",
        1 => "constrained QP",
        2 => "fallback",
        _ => "unknown",
    }
}

/// Where one axis of the wind on the vehicle comes from.
#[derive(Debug, Clone, PartialEq)]
enum WindAxis {
    /// A constant of the run.
    Constant(f64),
    /// An output, read at every snapshot (e.g. the `wind` FMU's turbulence).
    Output { instance: String, variable: String },
}

/// The wind of the run: the multirotor instance's inputs `wind_x_m_s`, `wind_y_m_s`,
/// `wind_z_m_s` as the master reports them ([`FmuInfo::inputs`]): a constant input of the
/// scenario, else the FMU's start value, else the output that drives it (read at every
/// snapshot).
///
/// # Errors
/// An axis that is not an input of the instance, a connection that does not name
/// `instance.variable`, or a constant that is not a finite number.
fn run_wind(vehicle: &FmuInfo) -> Result<[WindAxis; 3], RecordError> {
    let mut wind = [const { WindAxis::Constant(0.0) }; 3];
    for (w, axis) in wind.iter_mut().zip(["wind_x_m_s", "wind_y_m_s", "wind_z_m_s"]) {
        let bad = |reason: String| RecordError::BadParameter {
            instance: vehicle.instance.clone(),
            variable: axis.into(),
            reason,
        };
        let value = match vehicle.inputs.get(axis) {
            None => return Err(bad("is not an input of the multirotor FMU".into())),
            Some(InputSource::Constant(v)) => v.as_f64(),
            Some(InputSource::Start(start)) => start.as_deref().and_then(|s| s.parse().ok()),
            Some(InputSource::Connection(from)) => {
                let (instance, variable) = from.split_once('.').ok_or_else(|| {
                    bad(format!("is driven by `{from}`, not an instance.variable"))
                })?;
                *w = WindAxis::Output { instance: instance.into(), variable: variable.into() };
                continue;
            }
        };
        *w = WindAxis::Constant(
            value
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| bad("has no finite numeric value".into()))?,
        );
    }
    Ok(wind)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;
    use uavtrack_master::Value;

    #[test]
    fn clock_is_due_on_the_grid() {
        let mut e = Every::new(0.1);
        let due: Vec<u64> = (0..25u64).map(|k| k * 10_000_000).filter(|&t| e.due(t)).collect();
        assert_eq!(due, vec![0, 100_000_000, 200_000_000]);
        let mut every = Every::new(0.0);
        assert!((0..5u64).all(|t| every.due(t)));
    }

    #[test]
    fn wind_comes_from_the_vehicle_instance_inputs() {
        let mut vehicle = FmuInfo {
            instance: "vehicle".into(),
            model_identifier: "multirotor".into(),
            fmi_version: uavtrack_master::FmiVersion::V3,
            instantiation_token: String::new(),
            path: String::new(),
            step_s: 0.01,
            parameters: BTreeMap::new(),
            inputs: BTreeMap::from([
                ("wind_x_m_s".into(), InputSource::Constant(Value::Real(2.0))),
                ("wind_y_m_s".into(), InputSource::Constant(Value::Int(1))),
                ("wind_z_m_s".into(), InputSource::Start(Some("0.0".into()))),
            ]),
        };
        let c = WindAxis::Constant;
        assert_eq!(run_wind(&vehicle).unwrap(), [c(2.0), c(1.0), c(0.0)]);
        vehicle.inputs.insert("wind_z_m_s".into(), InputSource::Start(None));
        assert!(run_wind(&vehicle).unwrap_err().to_string().contains("wind_z_m_s"));
        vehicle.inputs.insert("wind_z_m_s".into(), InputSource::Connection("gust.w".into()));
        assert_eq!(
            run_wind(&vehicle).unwrap()[2],
            WindAxis::Output { instance: "gust".into(), variable: "w".into() }
        );
        vehicle.inputs.insert("wind_z_m_s".into(), InputSource::Connection("gust".into()));
        assert!(run_wind(&vehicle).unwrap_err().to_string().contains("gust"));
        vehicle.inputs.remove("wind_z_m_s");
        assert!(run_wind(&vehicle).is_err());
    }
}
