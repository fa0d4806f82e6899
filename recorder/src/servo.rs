//! Servo runs: the live and teaching camera FMUs and the servo FMU → messages.
//!
//! | topic | from | rate |
//! |---|---|---|
//! | `/tf` | world→`camera_live`, world→`camera_desired`: the cameras' true poses (their frame is already Foxglove's optical frame: z optical axis, x right, y down) | every `state_period_s` |
//! | `/camera/calibration`, `/camera/desired/calibration` | the true intrinsics and image size of the live / teaching camera (`fx_px` … `height_px`; K with skew) | first sample, then every whole second |
//! | `/servo/features` | per feature i < the servo's `n_points`: live pixels and flags, the teaching camera's p_d(t) (its `feature[i]`), p* (its `reference[i]`) | every `state_period_s` |
//! | `/servo/state` | the servo's errors, commands, ẑ₁, status (text from the servo FMU's codes), homography diagnostics; gains from its parameters | every `state_period_s` |
//! | `/servo/calibration` | gains, ẑ₁*, the guesses Â, Â_d (servo parameters) and the true A, A_d (camera parameters) | first sample |
//! | `/camera/annotations` | current features (filled circles), desired (rings), a line from each current to its desired pixel, indices | every `annotations_period_s` |
//! | `/camera/pose/live`, `/camera/pose/desired` | the true poses in world | every `state_period_s` |

use super::tracking::Every;
use super::{Batch, ChannelSpec, Outputs, Params, RecordError, RecorderOptions, colors};
use uavtrack_flightlog::{
    self as format, CameraCalibration, CircleAnnotation, FrameTransform, FrameTransforms,
    ImageAnnotations, Intrinsics, Point2, PointsAnnotation, Pose, PoseInFrame, Quaternion,
    ServoCalibration, ServoFeature, ServoFeatures, ServoState, TextAnnotation, Timestamp, Vector3,
    topics,
};
use uavtrack_master::{FmuInfo, RunInfo};

/// One camera's true calibration.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CameraParams {
    intrinsics: Intrinsics,
    width_px: u32,
    height_px: u32,
}

fn camera_params(fmu: &FmuInfo) -> Result<CameraParams, RecordError> {
    let p = Params::new(fmu);
    let size = |name: &str| -> Result<u32, RecordError> {
        let v = p.real(name)?;
        if v >= 1.0 && v <= f64::from(u32::MAX) {
            Ok(v.round() as u32)
        } else {
            Err(RecordError::BadParameter {
                instance: fmu.instance.clone(),
                variable: name.into(),
                reason: format!("{v} is not an image size"),
            })
        }
    };
    Ok(CameraParams {
        intrinsics: Intrinsics {
            fx_px: p.real("fx_px")?,
            fy_px: p.real("fy_px")?,
            skew_px: p.real("skew_px")?,
            cx_px: p.real("cx_px")?,
            cy_px: p.real("cy_px")?,
        },
        width_px: size("width_px")?,
        height_px: size("height_px")?,
    })
}

fn guess(p: &Params<'_>, prefix: &str) -> Result<Intrinsics, RecordError> {
    let f = |x: &str| p.real(&format!("{prefix}_{x}_px"));
    Ok(Intrinsics {
        fx_px: f("fx")?,
        fy_px: f("fy")?,
        skew_px: f("skew")?,
        cx_px: f("cx")?,
        cy_px: f("cy")?,
    })
}

/// The servo layout: instances, calibrations, clocks.
#[derive(Debug)]
pub struct ServoLayout {
    servo: String,
    live: String,
    teach: String,
    n_points: u32,
    live_camera: CameraParams,
    teach_camera: CameraParams,
    calibration_message: ServoCalibration,
    calibration: Every,
    state: Every,
    annotations: Every,
    first: bool,
}

impl ServoLayout {
    /// The channels of a servo run, in writing order.
    #[must_use]
    pub fn channels() -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::of::<FrameTransforms>(topics::TF),
            ChannelSpec::of::<CameraCalibration>(topics::CAMERA_CALIBRATION),
            ChannelSpec::of::<CameraCalibration>(topics::CAMERA_DESIRED_CALIBRATION),
            ChannelSpec::of::<ServoFeatures>(topics::SERVO_FEATURES),
            ChannelSpec::of::<ServoState>(topics::SERVO_STATE),
            ChannelSpec::of::<ServoCalibration>(topics::SERVO_CALIBRATION),
            ChannelSpec::of::<ImageAnnotations>(topics::CAMERA_ANNOTATIONS),
            ChannelSpec::of::<PoseInFrame>(topics::CAMERA_POSE_LIVE),
            ChannelSpec::of::<PoseInFrame>(topics::CAMERA_POSE_DESIRED),
        ]
    }

    /// Finds the servo and the two cameras (by their `mode` parameter) and reads the
    /// calibrations.
    ///
    /// # Errors
    /// A missing FMU or parameter.
    pub fn new(info: &RunInfo, options: &RecorderOptions) -> Result<Self, RecordError> {
        let servo = super::one_of(info, "servo", "servo")?;
        let cameras = super::instances_of(info, "camera");
        let by_mode = |mode: &str| -> Result<&FmuInfo, RecordError> {
            let found: Vec<&FmuInfo> = cameras
                .iter()
                .copied()
                .filter(|f| Params::new(f).string("mode").is_ok_and(|m| m == mode))
                .collect();
            match found.as_slice() {
                [one] => Ok(one),
                _ => Err(RecordError::MissingFmu {
                    kind: "servo",
                    what: format!(
                        "exactly one `camera` FMU with mode = \"{mode}\" (found {})",
                        found.len()
                    ),
                    have: super::describe_fmus(info),
                }),
            }
        };
        let (live, teach) = (by_mode("servo")?, by_mode("teach")?);
        let p = Params::new(servo);
        let n = p.int("n_points")?;
        let n_points = u32::try_from(n).ok().filter(|&n| n <= 64).ok_or_else(|| {
            RecordError::BadParameter {
                instance: servo.instance.clone(),
                variable: "n_points".into(),
                reason: format!("{n} is not a feature count"),
            }
        })?;
        let (live_camera, teach_camera) = (camera_params(live)?, camera_params(teach)?);
        let calibration_message = ServoCalibration {
            timestamp: Timestamp::default(),
            k_v: p.real("k_v")?,
            k_w: p.real("k_w")?,
            z1_star_hat_m: p.real("z1_star_hat_m")?,
            a_hat: guess(&p, "a_hat")?,
            a_d_hat: guess(&p, "a_d_hat")?,
            a_true: live_camera.intrinsics,
            a_d_true: teach_camera.intrinsics,
        };
        Ok(Self {
            servo: servo.instance.clone(),
            live: live.instance.clone(),
            teach: teach.instance.clone(),
            n_points,
            live_camera,
            teach_camera,
            calibration_message,
            calibration: Every::new(1.0),
            state: Every::new(options.state_period_s),
            annotations: Every::new(options.annotations_period_s),
            first: true,
        })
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
        let state_due = self.state.due(t_ns);
        let calibration_due = self.calibration.due(t_ns);
        let annotations_due = self.annotations.due(t_ns);
        if !(state_due || calibration_due || annotations_due) {
            return Ok(());
        }
        let ts = Timestamp::from_nanos(t_ns);
        let (s, live, teach) = (self.servo.as_str(), self.live.as_str(), self.teach.as_str());
        let live_pose = camera_pose(o, live)?;
        let teach_pose = camera_pose(o, teach)?;
        let transform = |child: &str, p: &Pose| FrameTransform {
            timestamp: ts,
            parent_frame_id: format::FRAME_WORLD.into(),
            child_frame_id: child.into(),
            translation: p.position,
            rotation: p.orientation,
        };
        if state_due {
            batch.push(
                topics::TF,
                &FrameTransforms {
                    transforms: vec![
                        transform(format::FRAME_CAMERA_LIVE, &live_pose),
                        transform(format::FRAME_CAMERA_DESIRED, &teach_pose),
                    ],
                },
            );
        }
        if calibration_due {
            batch.push(
                topics::CAMERA_CALIBRATION,
                &calibration(&self.live_camera, format::FRAME_CAMERA_LIVE, ts),
            );
            batch.push(
                topics::CAMERA_DESIRED_CALIBRATION,
                &calibration(&self.teach_camera, format::FRAME_CAMERA_DESIRED, ts),
            );
        }

        let mut features = Vec::with_capacity(self.n_points as usize);
        for i in 0..self.n_points {
            let n = |x: &str| format!("feature[{i}].{x}");
            let r = |x: &str| format!("reference[{i}].{x}");
            features.push(ServoFeature {
                index: i,
                u_px: o.real(live, &n("u_px"))?,
                v_px: o.real(live, &n("v_px"))?,
                desired_u_px: o.real(teach, &n("u_px"))?,
                desired_v_px: o.real(teach, &n("v_px"))?,
                reference_u_px: o.real(teach, &r("u_px"))?,
                reference_v_px: o.real(teach, &r("v_px"))?,
                in_front: o.boolean(live, &n("in_front"))?,
                in_image: o.boolean(live, &n("in_image"))?,
            });
        }
        let v3 = |o: &mut Outputs<'_>, names: [&str; 3]| -> Result<Vector3, RecordError> {
            Ok(Vector3 {
                x: o.real(s, names[0])?,
                y: o.real(s, names[1])?,
                z: o.real(s, names[2])?,
            })
        };
        let status = o.int(s, "status")?;
        let status_index = o.int(s, "status_index")?;
        let homography_status = o.int(s, "homography_status")?;
        let state = ServoState {
            timestamp: ts,
            e_v: v3(o, ["e_v_x", "e_v_y", "e_v_z"])?,
            e_v_norm: o.real(s, "e_v_norm")?,
            e_wn_rad: v3(o, ["e_wn_x_rad", "e_wn_y_rad", "e_wn_z_rad"])?,
            e_wn_norm_rad: o.real(s, "e_wn_norm_rad")?,
            v_c_m_s: v3(o, ["v_c_x_m_s", "v_c_y_m_s", "v_c_z_m_s"])?,
            w_c_rad_s: v3(o, ["w_c_x_rad_s", "w_c_y_rad_s", "w_c_z_rad_s"])?,
            k_v: self.calibration_message.k_v,
            k_w: self.calibration_message.k_w,
            z1_hat_m: o.real(s, "z1_hat_m")?,
            status,
            status_text: status_text(status, status_index, homography_status),
            homography_status,
            live_h_condition: o.real(s, "live_h_condition")?,
            desired_h_condition: o.real(s, "desired_h_condition")?,
            live_solutions: o.int(s, "live_solutions")?,
            live_valid_solutions: o.int(s, "live_valid_solutions")?,
            desired_solutions: o.int(s, "desired_solutions")?,
            desired_valid_solutions: o.int(s, "desired_valid_solutions")?,
            live_pure_rotation: o.boolean(s, "live_pure_rotation")?,
        };
        let annotations = annotations_due.then(|| annotate(&features, ts));
        if state_due {
            batch.push(topics::SERVO_FEATURES, &ServoFeatures { timestamp: ts, features });
            batch.push(topics::SERVO_STATE, &state);
        }
        if self.first {
            self.first = false;
            batch.push(
                topics::SERVO_CALIBRATION,
                &ServoCalibration { timestamp: ts, ..self.calibration_message.clone() },
            );
        }
        if let Some(a) = annotations {
            batch.push(topics::CAMERA_ANNOTATIONS, &a);
        }
        let in_world =
            |pose: Pose| PoseInFrame { timestamp: ts, frame_id: format::FRAME_WORLD.into(), pose };
        if state_due {
            batch.push(topics::CAMERA_POSE_LIVE, &in_world(live_pose));
            batch.push(topics::CAMERA_POSE_DESIRED, &in_world(teach_pose));
        }
        Ok(())
    }
}

/// The true pose of a camera instance (position, quaternion world ← camera).
fn camera_pose(o: &mut Outputs<'_>, instance: &str) -> Result<Pose, RecordError> {
    let position = Vector3 {
        x: o.real(instance, "x_m")?,
        y: o.real(instance, "y_m")?,
        z: o.real(instance, "z_m")?,
    };
    let mut q = Quaternion {
        w: o.real(instance, "qw")?,
        x: o.real(instance, "qx")?,
        y: o.real(instance, "qy")?,
        z: o.real(instance, "qz")?,
    };
    if q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0 {
        q = Quaternion::default();
    }
    Ok(Pose { position, orientation: q })
}

fn calibration(c: &CameraParams, frame: &str, ts: Timestamp) -> CameraCalibration {
    let k = c.intrinsics;
    CameraCalibration {
        timestamp: ts,
        frame_id: frame.into(),
        width: c.width_px,
        height: c.height_px,
        distortion_model: "plumb_bob".into(),
        D: vec![0.0; 5],
        K: vec![k.fx_px, k.skew_px, k.cx_px, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 1.0],
        R: vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        P: vec![k.fx_px, k.skew_px, k.cx_px, 0.0, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0],
    }
}

fn annotate(features: &[ServoFeature], ts: Timestamp) -> ImageAnnotations {
    let mut a = ImageAnnotations::default();
    let mut lines = Vec::new();
    for f in features {
        let current = Point2 { x: f.u_px, y: f.v_px };
        let desired = Point2 { x: f.desired_u_px, y: f.desired_v_px };
        a.circles.push(CircleAnnotation {
            timestamp: ts,
            position: desired,
            diameter: 16.0,
            thickness: 2.0,
            fill_color: colors::NONE,
            outline_color: colors::DESIRED,
        });
        a.circles.push(CircleAnnotation {
            timestamp: ts,
            position: current,
            diameter: 8.0,
            thickness: 1.0,
            fill_color: colors::CURRENT,
            outline_color: colors::CURRENT,
        });
        lines.extend([current, desired]);
        a.texts.push(TextAnnotation {
            timestamp: ts,
            position: Point2 { x: f.u_px + 8.0, y: f.v_px - 8.0 },
            text: f.index.to_string(),
            font_size: 14.0,
            text_color: colors::TEXT,
            background_color: colors::NONE,
        });
    }
    a.points.push(PointsAnnotation {
        timestamp: ts,
        points_type: 4,
        points: lines,
        outline_color: colors::ERROR_LINE,
        outline_colors: Vec::new(),
        fill_color: colors::NONE,
        thickness: 1.5,
    });
    a
}

/// The servo FMU's `homography_status` → text.
#[must_use]
pub fn homography_status_text(code: i64) -> &'static str {
    match code {
        0 => "none",
        1 => "too few points",
        2 => "count mismatch",
        3 => "degenerate (collinear or coincident points)",
        4 => "non-finite",
        5 => "inconsistent depth signs",
        6 => "no positive-depth solution",
        _ => "unknown",
    }
}

/// The servo FMU's `status` (with `status_index` and `homography_status`) → text.
#[must_use]
pub fn status_text(status: i64, index: i64, homography: i64) -> String {
    let h = homography_status_text(homography);
    match status {
        -1 => "not run yet".into(),
        0 => "ok".into(),
        1 => format!("live feature {index} behind the camera"),
        2 => format!("live feature {index} outside the image"),
        3 => format!("live homography failed: {h}"),
        4 => format!("desired homography failed: {h}"),
        5 => "rotation interaction matrix singular".into(),
        6 => "translation interaction matrix singular (depth estimate <= 0)".into(),
        7 => "non-finite rate or result".into(),
        8 => "feature counts differ".into(),
        9 => format!("desired-rate difference failed: {h}"),
        other => format!("unknown status {other}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_texts_name_the_feature_and_the_homography_failure() {
        assert_eq!(status_text(0, -1, 0), "ok");
        assert_eq!(status_text(1, 2, 0), "live feature 2 behind the camera");
        assert_eq!(
            status_text(3, -1, 3),
            "live homography failed: degenerate (collinear or coincident points)"
        );
        assert_eq!(status_text(42, -1, 0), "unknown status 42");
    }
}
