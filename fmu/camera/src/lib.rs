//! The `camera` FMU: the 6-DOF camera body of the homography visual servo
//! (`docs/servo.md` §7–8), built from `uavtrack_models::servo::{body, camera, teach}`.
//!
//! Frames: the world frame of the scene (the target points `point[i]` and the reference
//! pose F* are given in it); the camera frame has z along the optical axis, x image
//! right, y image down. The pose outputs are the camera origin in the world frame and
//! the unit quaternion (w ≥ 0) of the rotation world ← camera (its columns are the
//! camera axes in the world frame). The reference pose F* is given the same way
//! (`ref_q*`, normalized at initialization; the default (0, 1, 0, 0) is F* 1.5 m above
//! the plane z = 0 looking straight down, camera x = world x).
//!
//! Two modes (String parameter `mode`):
//!
//! - `servo`: the live camera. The body starts at the first pose of the teach script
//!   (below) moved by `initial_rot_*`, `initial_offset_*` (a displacement in its own
//!   frame), and is driven by the inputs v_c, ω_c (camera frame, held over each
//!   `doStep`, integrated exactly on SO(3) as `servo::body::CameraBody::advance` does,
//!   optionally through a first-order lag). The outputs at t are the pixels of the
//!   first `n_points` target points seen from the pose at t through the true
//!   intrinsics A (`fx_px` … `cy_px`), with Gaussian noise `noise_std_px` (seeded by
//!   `seed`; one draw pair per point in front of the camera per communication point,
//!   at initialization and after every `doStep`), flags `in_front` (depth above
//!   `min_depth_m`) and `in_image` (inside [0, width] × [0, height]), and the true pose.
//!   `feature[i].du_px_s`, `dv_px_s` are zero; `reference[i]` holds the noise-free
//!   pixels seen from F* through A.
//! - `teach`: the teaching camera ("the prerecorded video"). At initialization the body
//!   flies the script of `servo::teach::TeachSettings` (`teach_*` parameters; duration
//!   0 = a single frame at F*, regulation) with this camera's intrinsics (then A_d) and
//!   records a frame every `teach_frame_dt_s` (noise from `seed`); initialization fails
//!   if a feature leaves the image or goes behind the camera. The outputs at t are
//!   p_d(t) (`feature[i].u_px`, `v_px`: linear interpolation between frames, the last
//!   frame after the end), the pixel rates dp_d/dt (`feature[i].du_px_s`, `dv_px_s`:
//!   central differences over neighbouring frames, one-sided at the ends, interpolated;
//!   zero after the last frame), p* (`reference[i]`: the last frame), and the true
//!   scripted pose at t. The v_c, ω_c inputs are ignored.
//!
//! With every parameter at its default, a `servo` instance, a `teach` instance and the
//! `servo` FMU reproduce `uavtrack_models::servo::sim::run(&ClosedLoopSettings::default(),
//! &Scene::default())` (the default scene, regulation to F*).
//!
//! Unused slots (index ≥ `n_points`) output zeros and false flags.
//!
//! State save/restore: get/set clones the model; serialization writes parameters,
//! inputs, body state, the generator's position and the outputs; the taught sequence
//! is recomputed from the parameters (deterministic).

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field, fields,
};
use uavtrack_models::servo::body::{BodySettings, CameraBody, Pose};
use uavtrack_models::servo::camera::{Feature, PinholeCamera};
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene};
use uavtrack_models::servo::teach::{TaughtSequence, TeachSettings, teach};

mod vars;
use vars::FIELDS;

/// Number of feature-point slots.
pub const N_SLOTS: usize = 8;

/// Extra coplanar points (world plane z = 0) for the slots beyond the default scene's four.
const EXTRA_POINTS: [[f64; 3]; 4] =
    [[0.05, 0.3, 0.0], [0.32, -0.03, 0.0], [-0.04, -0.28, 0.0], [-0.31, 0.02, 0.0]];

/// The parameters, bound field by field in `FIELDS`.
#[derive(Debug, Clone, PartialEq)]
struct Params {
    /// The true camera (intrinsics, image size, noise, minimum depth).
    camera: PinholeCamera,
    /// The body's velocity lag.
    body: BodySettings,
    /// Reference pose F*: camera origin (world).
    ref_pos_m: [f64; 3],
    /// Reference pose F*: quaternion (w, x, y, z) of world ← camera.
    ref_q: [f64; 4],
    /// Servo mode: initial rotation offset (own frame).
    initial_rot_rad: [f64; 3],
    /// Servo mode: initial offset (own frame).
    initial_offset_m: [f64; 3],
    /// The teach script.
    teach: TeachSettings,
    points: [[f64; 3]; N_SLOTS],
    n_points: i32,
    seed: u64,
    /// `"servo"` or `"teach"`.
    mode: &'static str,
}

impl Params {
    /// The defaults of `ClosedLoopSettings::default()` and `Scene::default()`.
    fn new() -> Self {
        let s = ClosedLoopSettings::default();
        let scene = Scene::default();
        let p = scene.reference.position_w_m;
        let mut points = [[0.0; 3]; N_SLOTS];
        for (i, slot) in points.iter_mut().enumerate() {
            *slot = match scene.points_w_m.get(i) {
                Some(v) => [v.x, v.y, v.z],
                None => EXTRA_POINTS[i - scene.points_w_m.len()],
            };
        }
        Self {
            camera: s.live_camera,
            body: s.body,
            ref_pos_m: [p.x, p.y, p.z],
            ref_q: quaternion_of(&scene.reference.world_from_camera),
            initial_rot_rad: s.initial_rot_rad,
            initial_offset_m: s.initial_offset_m,
            teach: s.teach,
            points,
            n_points: scene.points_w_m.len() as i32,
            seed: s.seed,
            mode: "servo",
        }
    }

    fn reference(&self) -> Result<Pose, String> {
        let [w, x, y, z] = self.ref_q;
        let q = Quaternion::new(w, x, y, z);
        if q.norm() < 1e-6 {
            return Err(format!(
                "ref_qw, ref_qx, ref_qy, ref_qz = ({w}, {x}, {y}, {z}): the quaternion must not be zero"
            ));
        }
        Ok(Pose {
            world_from_camera: UnitQuaternion::new_normalize(q).to_rotation_matrix().into_inner(),
            position_w_m: Vector3::from(self.ref_pos_m),
        })
    }

    fn points(&self) -> Vec<Vector3<f64>> {
        self.points[..self.n_points as usize].iter().map(|p| Vector3::from(*p)).collect()
    }
}

/// Quaternion (w, x, y, z), w ≥ 0, of a rotation matrix.
fn quaternion_of(r: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// One feature slot of the outputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct FeatureOut {
    u_px: f64,
    v_px: f64,
    du_px_s: f64,
    dv_px_s: f64,
    in_front: bool,
    in_image: bool,
}

/// The values the master reads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Outputs {
    feature: [FeatureOut; N_SLOTS],
    /// Pixel (u, v) per slot.
    reference: [[f64; 2]; N_SLOTS],
    /// True camera origin (world).
    position_m: [f64; 3],
    /// True orientation (w, x, y, z) of world ← camera.
    q: [f64; 4],
}

impl Outputs {
    fn to_bytes(self, b: &mut Vec<u8>) {
        for f in &self.feature {
            for v in [f.u_px, f.v_px, f.du_px_s, f.dv_px_s] {
                b.extend(v.to_le_bytes());
            }
        }
        b.extend(self.feature.iter().map(|f| u8::from(f.in_front)));
        b.extend(self.feature.iter().map(|f| u8::from(f.in_image)));
        self.reference.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        self.position_m.iter().chain(&self.q).for_each(|v| b.extend(v.to_le_bytes()));
    }

    fn from_bytes(r: &mut ByteReader<'_>) -> Result<Self, String> {
        let mut o = Self::default();
        for f in &mut o.feature {
            for v in [&mut f.u_px, &mut f.v_px, &mut f.du_px_s, &mut f.dv_px_s] {
                *v = r.f64()?;
            }
        }
        for f in &mut o.feature {
            f.in_front = r.u8()? != 0;
        }
        for f in &mut o.feature {
            f.in_image = r.u8()? != 0;
        }
        for v in o.reference.iter_mut().flatten() {
            *v = r.f64()?;
        }
        for v in o.position_m.iter_mut().chain(&mut o.q) {
            *v = r.f64()?;
        }
        Ok(o)
    }
}

/// What runs after initialization.
#[derive(Debug, Clone)]
enum Run {
    /// The live camera body.
    Servo {
        body: CameraBody,
        rng: Box<ChaCha8Rng>,
        camera: PinholeCamera,
        points: Vec<Vector3<f64>>,
    },
    /// The taught sequence and its pixel rates.
    Teach {
        sequence: TaughtSequence,
        rates: Vec<Vec<[f64; 2]>>,
        script: TeachSettings,
        reference: Pose,
    },
}

/// The camera model behind the FMU.
#[derive(Debug, Clone)]
pub struct CameraFmu {
    params: Params,
    /// Input v_c, camera frame.
    v_c_m_s: [f64; 3],
    /// Input ω_c, camera frame.
    w_c_rad_s: [f64; 3],
    run: Option<Run>,
    out: Outputs,
}

impl CameraFmu {
    /// The model with every parameter and input at its default.
    fn fresh() -> Self {
        Self {
            params: Params::new(),
            v_c_m_s: [0.0; 3],
            w_c_rad_s: [0.0; 3],
            run: None,
            out: Outputs::default(),
        }
    }

    fn set_pose(&mut self, pose: &Pose) {
        let q = quaternion_of(&pose.world_from_camera);
        let p = pose.position_w_m;
        self.out.position_m = [p.x, p.y, p.z];
        self.out.q = q;
    }

    fn write_features(&mut self, feats: &[Feature]) {
        self.out.feature = [FeatureOut::default(); N_SLOTS];
        for (out, f) in self.out.feature.iter_mut().zip(feats) {
            if let Some([u, v]) = f.pixel_px {
                (out.u_px, out.v_px, out.in_front) = (u, v, true);
            }
            out.in_image = f.in_image;
        }
    }

    /// Computes the outputs at time `t_s` (rendering draws noise in servo mode).
    fn render(&mut self, t_s: f64) {
        let Some(run) = self.run.as_mut() else { return };
        match run {
            Run::Servo { body, rng, camera, points } => {
                let feats = camera.project(&body.pose.points_in_camera(points), rng);
                let pose = body.pose;
                self.write_features(&feats);
                self.set_pose(&pose);
            }
            Run::Teach { sequence, rates, script, reference } => {
                let (px, d) = sequence.sample_pixels(rates, t_s);
                let pose = script.pose_at(t_s, reference);
                self.out.feature = [FeatureOut::default(); N_SLOTS];
                for (out, (p, d)) in self.out.feature.iter_mut().zip(px.iter().zip(&d)) {
                    // Every recorded frame had every point in front and in the image;
                    // the image rectangle is convex, so the interpolant is in it too.
                    *out = FeatureOut {
                        u_px: p[0],
                        v_px: p[1],
                        du_px_s: d[0],
                        dv_px_s: d[1],
                        in_front: true,
                        in_image: true,
                    };
                }
                self.set_pose(&pose);
            }
        }
    }

    /// Builds the run from the parameters (also used by deserialization).
    fn build(&mut self) -> Result<(), String> {
        let p = &self.params;
        let camera = p.camera;
        camera.validate().map_err(|e| e.to_string())?;
        let script = p.teach;
        script.validate().map_err(|e| format!("teach script: {e}"))?;
        let reference = p.reference()?;
        let points = p.points();
        let mut reference_px = [[0.0; 2]; N_SLOTS];
        let run = match p.mode {
            "teach" => {
                let mut rng = ChaCha8Rng::seed_from_u64(p.seed);
                let sequence = teach(&script, &reference, &camera, &points, &mut rng)
                    .map_err(|e| format!("teach mode: {e}"))?;
                for (slot, q) in reference_px.iter_mut().zip(sequence.reference_px()) {
                    *slot = *q;
                }
                let rates = sequence.pixel_rates();
                Run::Teach { sequence, rates, script, reference }
            }
            "servo" => {
                let start = script.pose_at(0.0, &reference).compose_local(
                    &Vector3::from(p.initial_rot_rad),
                    &Vector3::from(p.initial_offset_m),
                );
                let body = CameraBody::new(p.body, start).map_err(|e| e.to_string())?;
                for (slot, f) in reference_px
                    .iter_mut()
                    .zip(camera.project_exact(&reference.points_in_camera(&points)))
                {
                    *slot = f.pixel_px.unwrap_or([0.0; 2]);
                }
                let rng = Box::new(ChaCha8Rng::seed_from_u64(p.seed));
                Run::Servo { body, rng, camera, points }
            }
            other => return Err(format!("mode = `{other}`: expected `servo` or `teach`")),
        };
        self.out = Outputs { reference: reference_px, ..Outputs::default() };
        self.run = Some(run);
        Ok(())
    }
}

impl FmuModel for CameraFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "camera",
        model_identifier: "camera",
        instantiation_token: "{4d2c9e71-3a5b-4f08-9c6e-1b7a2d5e8f13}",
        description: "6-DOF camera body for the homography visual servo: servo mode (driven by \
                      v_c, w_c, renders the target through its true intrinsics) or teach mode \
                      (flies a scripted trajectory, outputs p_d(t), its rates and p*)",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 15.0,
            step_size_s: 0.01,
        },
        can_handle_variable_step: true,
        supports_model_exchange: false,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn start_values() -> Option<Self> {
        Some(Self::fresh())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self::fresh())
    }

    fn enter_initialization(
        &mut self,
        start_time_s: f64,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        if start_time_s != 0.0 {
            return Err(format!(
                "start time {start_time_s} s: the camera FMU starts its script at t = 0"
            )
            .into());
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        self.build()?;
        self.render(0.0);
        Ok(())
    }

    fn do_step(
        &mut self,
        t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        if let Some(Run::Servo { body, .. }) = self.run.as_mut() {
            let v = Vector3::from(self.v_c_m_s);
            let w = Vector3::from(self.w_c_rad_s);
            body.advance(&v, &w, h_s);
            if !(body.pose.position_w_m.iter().chain(body.pose.world_from_camera.iter()))
                .all(|x| x.is_finite())
            {
                return Err(format!("camera pose became non-finite over a {h_s} s step").into());
            }
        }
        self.render(t_s + h_s);
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        fields::write_parameters(FIELDS, self, &mut b);
        self.v_c_m_s.iter().chain(&self.w_c_rad_s).for_each(|v| b.extend(v.to_le_bytes()));
        match &self.run {
            None => b.push(0),
            Some(Run::Teach { .. }) => b.push(1),
            Some(Run::Servo { body, rng, .. }) => {
                b.push(2);
                let p = &body.pose;
                p.world_from_camera
                    .iter()
                    .chain(p.position_w_m.iter())
                    .chain(body.v_mps.iter())
                    .chain(body.w_radps.iter())
                    .for_each(|v| b.extend(v.to_le_bytes()));
                b.extend(rng.get_word_pos().to_le_bytes());
            }
        }
        self.out.to_bytes(&mut b);
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "camera state");
        let mut next = Self::fresh();
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("camera state: {e}"))?;
        for v in next.v_c_m_s.iter_mut().chain(&mut next.w_c_rad_s) {
            *v = r.f64()?;
        }
        let kind = r.u8()?;
        if kind != 0 {
            next.build()?;
        }
        match (kind, next.run.as_mut()) {
            (0, _) | (1, Some(Run::Teach { .. })) => {}
            (2, Some(Run::Servo { body, rng, .. })) => {
                // As written by `serialize`: rotation (column major), position, v, ω.
                let p = &mut body.pose;
                for v in p
                    .world_from_camera
                    .iter_mut()
                    .chain(p.position_w_m.iter_mut())
                    .chain(body.v_mps.iter_mut())
                    .chain(body.w_radps.iter_mut())
                {
                    *v = r.f64()?;
                }
                let pos = r.u128()?;
                rng.set_word_pos(pos);
            }
            _ => return Err("camera state: mode and run kind disagree".into()),
        }
        next.out = Outputs::from_bytes(&mut r)?;
        r.finish()?;
        *self = next;
        Ok(())
    }
}

export_fmu!(CameraFmu);

#[cfg(test)]
mod tests {
    use super::*;
    use uavtrack_fmu_export::InterfaceType;

    fn ctx() -> InstantiateContext {
        InstantiateContext {
            instance_name: "t".into(),
            resource_dir: None,
            interface: InterfaceType::CoSimulation,
            fmi_version: uavtrack_fmu_export::FmiVersion::V3,
        }
    }

    /// The default reference quaternion (0, 1, 0, 0) gives exactly the default scene's
    /// F* matrix diag(1, −1, −1) (bit-identical, so the FMU and `sim::run` agree).
    #[test]
    fn default_reference_is_the_scene_reference() {
        let p = Params::new();
        assert_eq!(p.ref_q, [0.0, 1.0, 0.0, 0.0]);
        assert_eq!(p.reference().unwrap(), Scene::default().reference);
    }

    /// Serialize → deserialize → the same outputs after the same next step, bit for bit
    /// (servo mode with noise, so the generator position matters).
    #[test]
    fn serialize_round_trip_continues_identically() {
        let mut log = Logger::capture(STANDARD_LOG_CATEGORIES);
        let mut a = CameraFmu::new(&ctx()).unwrap();
        a.params.camera.noise_std_px = 0.5;
        a.exit_initialization(&mut log).unwrap();
        (a.v_c_m_s, a.w_c_rad_s) = ([0.1, -0.2, 0.05], [0.3, 0.0, -0.1]);
        a.do_step(0.0, 0.01, &mut log).unwrap();
        let bytes = a.serialize();
        let mut b = CameraFmu::new(&ctx()).unwrap();
        b.deserialize(&bytes).unwrap();
        assert_eq!(b.serialize(), bytes);
        a.do_step(0.01, 0.01, &mut log).unwrap();
        b.do_step(0.01, 0.01, &mut log).unwrap();
        assert_eq!(a.serialize(), b.serialize());
        assert!(b.deserialize(&bytes[..bytes.len() - 1]).is_err());
    }
}

uavtrack_fmu_export::model_description_drift_test!(CameraFmu);
