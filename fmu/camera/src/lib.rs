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

use std::borrow::Cow;

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo,
    STANDARD_LOG_CATEGORIES, StepOutcome, ValueRef, Variable, export_fmu,
};
use uavtrack_models::servo::body::{BodySettings, CameraBody, Pose};
use uavtrack_models::servo::camera::{Feature, Intrinsics, PinholeCamera};
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene};
use uavtrack_models::servo::teach::{TaughtSequence, TeachSettings, teach};

/// Number of feature-point slots.
pub const N_SLOTS: usize = 8;

/// Value references.
pub mod vr {
    #![allow(missing_docs)]
    use super::ValueRef;
    /// Float64 parameters 1.. in the order of `F64_PARAMS`.
    pub const F64_PARAM0: ValueRef = 1;
    /// Target points: point[i].{x,y,z}_m at 60 + 3 i.
    pub const POINT0: ValueRef = 60;
    pub const N_POINTS: ValueRef = 90;
    pub const SEED: ValueRef = 91;
    pub const LAG_SUBSTEPS: ValueRef = 92;
    pub const MODE: ValueRef = 95;
    /// Inputs v_c (x, y, z) then ω_c (x, y, z): 100..=105.
    pub const TWIST0: ValueRef = 100;
    /// Per slot i: feature[i].{u_px, v_px, du_px_s, dv_px_s} at 200 + 4 i.
    pub const FEATURE0: ValueRef = 200;
    /// Per slot i: feature[i].in_front at 240 + i.
    pub const IN_FRONT0: ValueRef = 240;
    /// Per slot i: feature[i].in_image at 250 + i.
    pub const IN_IMAGE0: ValueRef = 250;
    /// Per slot i: reference[i].{u_px, v_px} at 260 + 2 i.
    pub const REFERENCE0: ValueRef = 260;
    /// Pose: x, y, z (m) then qw, qx, qy, qz: 280..=286.
    pub const POSE0: ValueRef = 280;
}

/// Float64 parameters: (name, unit, min, max, description); value references 1.. in order.
const F64_PARAMS: &[(&str, &str, f64, f64, &str)] = &[
    ("fx_px", "px", 1e-3, 1e7, "True intrinsics: focal length along x"),
    ("fy_px", "px", 1e-3, 1e7, "True intrinsics: focal length along y"),
    ("skew_px", "px", -1e6, 1e6, "True intrinsics: skew"),
    ("cx_px", "px", -1e6, 1e6, "True intrinsics: principal point x"),
    ("cy_px", "px", -1e6, 1e6, "True intrinsics: principal point y"),
    ("width_px", "px", 1.0, 1e6, "Image width (features outside [0, width] are flagged)"),
    ("height_px", "px", 1.0, 1e6, "Image height (features outside [0, height] are flagged)"),
    ("noise_std_px", "px", 0.0, 100.0, "Standard deviation of the Gaussian pixel noise"),
    ("min_depth_m", "m", 0.0, 1e3, "Points at or below this depth are behind the camera"),
    ("lag_time_constant_s", "s", 0.0, 100.0, "Servo mode: first-order velocity lag (0 = ideal)"),
    ("ref_x_m", "m", -1e6, 1e6, "Reference pose F*: camera origin x (world)"),
    ("ref_y_m", "m", -1e6, 1e6, "Reference pose F*: camera origin y (world)"),
    ("ref_z_m", "m", -1e6, 1e6, "Reference pose F*: camera origin z (world)"),
    ("ref_qw", "1", -1.0, 1.0, "Reference pose F*: quaternion w of world <- camera"),
    ("ref_qx", "1", -1.0, 1.0, "Reference pose F*: quaternion x of world <- camera"),
    ("ref_qy", "1", -1.0, 1.0, "Reference pose F*: quaternion y of world <- camera"),
    ("ref_qz", "1", -1.0, 1.0, "Reference pose F*: quaternion z of world <- camera"),
    ("initial_rot_x_rad", "rad", -3.0, 3.0, "Servo mode: initial rotation offset (own frame) x"),
    ("initial_rot_y_rad", "rad", -3.0, 3.0, "Servo mode: initial rotation offset (own frame) y"),
    ("initial_rot_z_rad", "rad", -3.0, 3.0, "Servo mode: initial rotation offset (own frame) z"),
    ("initial_offset_x_m", "m", -100.0, 100.0, "Servo mode: initial offset (own frame) x"),
    ("initial_offset_y_m", "m", -100.0, 100.0, "Servo mode: initial offset (own frame) y"),
    ("initial_offset_z_m", "m", -100.0, 100.0, "Servo mode: initial offset (own frame) z"),
    ("teach_duration_s", "s", 0.0, 1e4, "Teach script duration T (0: one frame at F*)"),
    ("teach_frame_dt_s", "s", 1e-4, 10.0, "Teach script: time between recorded frames"),
    ("teach_start_rot_x_rad", "rad", -3.0, 3.0, "Teach script: start rotation offset x (in F*)"),
    ("teach_start_rot_y_rad", "rad", -3.0, 3.0, "Teach script: start rotation offset y (in F*)"),
    ("teach_start_rot_z_rad", "rad", -3.0, 3.0, "Teach script: start rotation offset z (in F*)"),
    ("teach_start_offset_x_m", "m", -10.0, 10.0, "Teach script: start offset x (in F*)"),
    ("teach_start_offset_y_m", "m", -10.0, 10.0, "Teach script: start offset y (in F*)"),
    ("teach_start_offset_z_m", "m", -10.0, 10.0, "Teach script: start offset z (in F*)"),
    ("teach_wiggle_rot_x_rad", "rad", -3.0, 3.0, "Teach script: wiggle rotation amplitude x"),
    ("teach_wiggle_rot_y_rad", "rad", -3.0, 3.0, "Teach script: wiggle rotation amplitude y"),
    ("teach_wiggle_rot_z_rad", "rad", -3.0, 3.0, "Teach script: wiggle rotation amplitude z"),
    ("teach_wiggle_offset_x_m", "m", -10.0, 10.0, "Teach script: wiggle offset amplitude x"),
    ("teach_wiggle_offset_y_m", "m", -10.0, 10.0, "Teach script: wiggle offset amplitude y"),
    ("teach_wiggle_offset_z_m", "m", -10.0, 10.0, "Teach script: wiggle offset amplitude z"),
];

/// Extra coplanar points (world plane z = 0) for the slots beyond the default scene's four.
const EXTRA_POINTS: [[f64; 3]; 4] =
    [[0.05, 0.3, 0.0], [0.32, -0.03, 0.0], [-0.04, -0.28, 0.0], [-0.31, 0.02, 0.0]];

/// The parameters.
#[derive(Debug, Clone, PartialEq)]
struct Params {
    f64: Vec<f64>,
    points: [[f64; 3]; N_SLOTS],
    n_points: i32,
    seed: i32,
    lag_substeps: i32,
    mode: String,
}

impl Params {
    /// The defaults of `ClosedLoopSettings::default()` and `Scene::default()`.
    fn new() -> Self {
        let s = ClosedLoopSettings::default();
        let scene = Scene::default();
        let k = s.live_camera.intrinsics;
        let c = s.live_camera;
        let q = quaternion_of(&scene.reference.world_from_camera);
        let p = scene.reference.position_w_m;
        let t = s.teach;
        let mut f = vec![
            k.fx_px,
            k.fy_px,
            k.skew_px,
            k.cx_px,
            k.cy_px,
            c.width_px,
            c.height_px,
            c.noise_std_px,
            c.min_depth_m,
            s.body.lag_time_constant_s,
            p.x,
            p.y,
            p.z,
            q[0],
            q[1],
            q[2],
            q[3],
        ];
        f.extend(s.initial_rot_rad);
        f.extend(s.initial_offset_m);
        f.push(t.duration_s);
        f.push(t.frame_dt_s);
        f.extend(t.start_rot_rad);
        f.extend(t.start_offset_m);
        f.extend(t.wiggle_rot_rad);
        f.extend(t.wiggle_offset_m);
        debug_assert_eq!(f.len(), F64_PARAMS.len());
        let mut points = [[0.0; 3]; N_SLOTS];
        for (i, slot) in points.iter_mut().enumerate() {
            *slot = match scene.points_w_m.get(i) {
                Some(v) => [v.x, v.y, v.z],
                None => EXTRA_POINTS[i - scene.points_w_m.len()],
            };
        }
        Self {
            f64: f,
            points,
            n_points: scene.points_w_m.len() as i32,
            seed: s.seed as i32,
            lag_substeps: s.body.lag_substeps as i32,
            mode: "servo".into(),
        }
    }

    fn v3(&self, i: usize) -> [f64; 3] {
        [self.f64[i], self.f64[i + 1], self.f64[i + 2]]
    }

    fn camera(&self) -> PinholeCamera {
        let f = &self.f64;
        PinholeCamera {
            intrinsics: Intrinsics {
                fx_px: f[0],
                fy_px: f[1],
                skew_px: f[2],
                cx_px: f[3],
                cy_px: f[4],
            },
            width_px: f[5],
            height_px: f[6],
            noise_std_px: f[7],
            min_depth_m: f[8],
        }
    }

    fn teach_settings(&self) -> TeachSettings {
        TeachSettings {
            duration_s: self.f64[23],
            frame_dt_s: self.f64[24],
            start_rot_rad: self.v3(25),
            start_offset_m: self.v3(28),
            wiggle_rot_rad: self.v3(31),
            wiggle_offset_m: self.v3(34),
        }
    }

    fn reference(&self) -> Result<Pose, String> {
        let f = &self.f64;
        let q = Quaternion::new(f[13], f[14], f[15], f[16]);
        if q.norm() < 1e-6 {
            return Err(format!(
                "ref_qw, ref_qx, ref_qy, ref_qz = ({}, {}, {}, {}): the quaternion must not be zero",
                f[13], f[14], f[15], f[16]
            ));
        }
        Ok(Pose {
            world_from_camera: UnitQuaternion::new_normalize(q).to_rotation_matrix().into_inner(),
            position_w_m: Vector3::new(f[10], f[11], f[12]),
        })
    }

    fn points(&self) -> Vec<Vector3<f64>> {
        self.points[..self.n_points as usize].iter().map(|p| Vector3::from(*p)).collect()
    }

    fn serialize(&self, b: &mut Vec<u8>) {
        self.f64.iter().for_each(|v| b.extend(v.to_le_bytes()));
        self.points.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        for v in [self.n_points, self.seed, self.lag_substeps] {
            b.extend(v.to_le_bytes());
        }
        b.push(u8::from(self.mode == "teach"));
    }

    fn deserialize(r: &mut ByteReader<'_>) -> Result<Self, String> {
        let mut p = Self::new();
        for v in &mut p.f64 {
            *v = r.f64()?;
        }
        for v in p.points.iter_mut().flatten() {
            *v = r.f64()?;
        }
        p.n_points = r.i32()?;
        p.seed = r.i32()?;
        p.lag_substeps = r.i32()?;
        if !(4..=N_SLOTS as i32).contains(&p.n_points) || p.lag_substeps < 1 {
            return Err("camera state: n_points or lag_substeps out of range".into());
        }
        p.mode = if r.u8()? != 0 { "teach" } else { "servo" }.into();
        Ok(p)
    }
}

/// Quaternion (w, x, y, z), w ≥ 0, of a rotation matrix.
fn quaternion_of(r: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// The variable table, built for each instance (see `FmuModel::variables`).
fn table() -> Vec<Variable> {
    let d = Params::new();
    let mut v = vec![Variable::time(0)];
    for (i, (name, unit, lo, hi, desc)) in F64_PARAMS.iter().enumerate() {
        v.push(
            Variable::float64(vr::F64_PARAM0 + i as u32, name)
                .parameter()
                .start_f64(d.f64[i])
                .range(*lo, *hi)
                .unit(unit)
                .description(desc),
        );
    }
    for i in 0..N_SLOTS {
        for (k, axis) in ["x_m", "y_m", "z_m"].iter().enumerate() {
            v.push(
                Variable::float64(vr::POINT0 + 3 * i as u32 + k as u32, axis)
                    .in_array("point", i)
                    .parameter()
                    .start_f64(d.points[i][k])
                    .range(-1e6, 1e6)
                    .unit("m")
                    .description(
                        "Target point on the plane (world frame); the first n_points are used",
                    ),
            );
        }
    }
    v.push(
        Variable::int32(vr::N_POINTS, "n_points")
            .parameter()
            .start_i32(d.n_points)
            .range(4.0, N_SLOTS as f64)
            .description("Number of target points rendered (slots 0 .. n_points-1)"),
    );
    v.push(
        Variable::int32(vr::SEED, "seed")
            .parameter()
            .start_i32(d.seed)
            .range(0.0, f64::from(i32::MAX))
            .description("Seed of the pixel-noise generator"),
    );
    v.push(
        Variable::int32(vr::LAG_SUBSTEPS, "lag_substeps")
            .parameter()
            .start_i32(d.lag_substeps)
            .range(1.0, 10_000.0)
            .description("Sub-steps per doStep when the velocity lag is on"),
    );
    v.push(
        Variable::string(vr::MODE, "mode")
            .parameter()
            .start_str("servo")
            .description("servo: driven by v_c, w_c; teach: flies the teach script (p_d(t), p*)"),
    );
    let twist = [
        ("v_c_x_m_s", "m/s", "Commanded linear velocity, camera frame x"),
        ("v_c_y_m_s", "m/s", "Commanded linear velocity, camera frame y"),
        ("v_c_z_m_s", "m/s", "Commanded linear velocity, camera frame z (optical axis)"),
        ("w_c_x_rad_s", "rad/s", "Commanded angular velocity, camera frame x"),
        ("w_c_y_rad_s", "rad/s", "Commanded angular velocity, camera frame y"),
        ("w_c_z_rad_s", "rad/s", "Commanded angular velocity, camera frame z"),
    ];
    for (i, (name, unit, desc)) in twist.iter().enumerate() {
        v.push(
            Variable::float64(vr::TWIST0 + i as u32, name)
                .input()
                .start_f64(0.0)
                .range(-1e3, 1e3)
                .unit(unit)
                .description(desc),
        );
    }
    for i in 0..N_SLOTS {
        let r = vr::FEATURE0 + 4 * i as u32;
        for (k, (n, unit, desc)) in [
            ("u_px", "px", "Pixel u (image right) of the point; teach mode: p_d(t)"),
            ("v_px", "px", "Pixel v (image down) of the point; teach mode: p_d(t)"),
            ("du_px_s", "px/s", "Teach mode: rate of p_d u (frame differences); servo mode: 0"),
            ("dv_px_s", "px/s", "Teach mode: rate of p_d v (frame differences); servo mode: 0"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                Variable::float64(r + k as u32, n)
                    .in_array("feature", i)
                    .output()
                    .unit(unit)
                    .description(desc)
                    .discrete(),
            );
        }
        v.push(
            Variable::boolean(vr::IN_FRONT0 + i as u32, "in_front")
                .in_array("feature", i)
                .output()
                .description("The point is in front of the camera (depth > min_depth_m)"),
        );
        v.push(
            Variable::boolean(vr::IN_IMAGE0 + i as u32, "in_image")
                .in_array("feature", i)
                .output()
                .description("The pixel lies inside the image [0, width] x [0, height]"),
        );
        for (k, n) in ["u_px", "v_px"].iter().enumerate() {
            v.push(
                Variable::float64(vr::REFERENCE0 + 2 * i as u32 + k as u32, n)
                    .in_array("reference", i)
                    .output()
                    .unit("px")
                    .description(
                        "Reference pixels p* (teach: last taught frame; servo: seen from F*)",
                    )
                    .discrete(),
            );
        }
    }
    for (k, (n, unit, desc)) in [
        ("x_m", "m", "True camera origin x (world)"),
        ("y_m", "m", "True camera origin y (world)"),
        ("z_m", "m", "True camera origin z (world)"),
        ("qw", "1", "True orientation: quaternion w (>= 0) of world <- camera"),
        ("qx", "1", "True orientation: quaternion x of world <- camera"),
        ("qy", "1", "True orientation: quaternion y of world <- camera"),
        ("qz", "1", "True orientation: quaternion z of world <- camera"),
    ]
    .iter()
    .enumerate()
    {
        v.push(
            Variable::float64(vr::POSE0 + k as u32, n)
                .output()
                .unit(unit)
                .description(desc)
                .discrete(),
        );
    }
    v
}

/// The values the master reads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Outputs {
    /// u, v, du, dv per slot.
    feature: [[f64; 4]; N_SLOTS],
    in_front: [bool; N_SLOTS],
    in_image: [bool; N_SLOTS],
    reference: [[f64; 2]; N_SLOTS],
    /// x, y, z, qw, qx, qy, qz.
    pose: [f64; 7],
}

impl Outputs {
    fn to_bytes(self, b: &mut Vec<u8>) {
        self.feature.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        b.extend(self.in_front.iter().map(|&x| u8::from(x)));
        b.extend(self.in_image.iter().map(|&x| u8::from(x)));
        self.reference.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        self.pose.iter().for_each(|v| b.extend(v.to_le_bytes()));
    }

    fn from_bytes(r: &mut ByteReader<'_>) -> Result<Self, String> {
        let mut o = Self::default();
        for v in o.feature.iter_mut().flatten() {
            *v = r.f64()?;
        }
        for v in &mut o.in_front {
            *v = r.u8()? != 0;
        }
        for v in &mut o.in_image {
            *v = r.u8()? != 0;
        }
        for v in o.reference.iter_mut().flatten() {
            *v = r.f64()?;
        }
        for v in &mut o.pose {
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
    /// v_c then ω_c, camera frame.
    twist: [f64; 6],
    run: Option<Run>,
    out: Outputs,
}

impl CameraFmu {
    fn set_pose(&mut self, pose: &Pose) {
        let q = quaternion_of(&pose.world_from_camera);
        let p = pose.position_w_m;
        self.out.pose = [p.x, p.y, p.z, q[0], q[1], q[2], q[3]];
    }

    fn write_features(&mut self, feats: &[Feature]) {
        self.out.feature = [[0.0; 4]; N_SLOTS];
        self.out.in_front = [false; N_SLOTS];
        self.out.in_image = [false; N_SLOTS];
        for (i, f) in feats.iter().enumerate() {
            if let Some(p) = f.pixel_px {
                self.out.feature[i] = [p[0], p[1], 0.0, 0.0];
                self.out.in_front[i] = true;
            }
            self.out.in_image[i] = f.in_image;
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
                self.out.feature = [[0.0; 4]; N_SLOTS];
                self.out.in_front = [false; N_SLOTS];
                self.out.in_image = [false; N_SLOTS];
                for (i, (p, d)) in px.iter().zip(&d).enumerate() {
                    self.out.feature[i] = [p[0], p[1], d[0], d[1]];
                    // Every recorded frame had every point in front and in the image;
                    // the image rectangle is convex, so the interpolant is in it too.
                    self.out.in_front[i] = true;
                    self.out.in_image[i] = true;
                }
                self.set_pose(&pose);
            }
        }
    }

    /// Builds the run from the parameters (also used by deserialization).
    fn build(&mut self) -> Result<(), String> {
        let p = &self.params;
        let camera = p.camera();
        camera.validate().map_err(|e| e.to_string())?;
        let script = p.teach_settings();
        script.validate().map_err(|e| format!("teach script: {e}"))?;
        let reference = p.reference()?;
        let points = p.points();
        let mut reference_px = [[0.0; 2]; N_SLOTS];
        let run = match p.mode.as_str() {
            "teach" => {
                let mut rng = ChaCha8Rng::seed_from_u64(p.seed as u64);
                let sequence = teach(&script, &reference, &camera, &points, &mut rng)
                    .map_err(|e| format!("teach mode: {e}"))?;
                for (slot, q) in reference_px.iter_mut().zip(sequence.reference_px()) {
                    *slot = *q;
                }
                let rates = sequence.pixel_rates();
                Run::Teach { sequence, rates, script, reference }
            }
            "servo" => {
                let body_settings = BodySettings {
                    lag_time_constant_s: p.f64[9],
                    lag_substeps: p.lag_substeps as usize,
                };
                let start = script
                    .pose_at(0.0, &reference)
                    .compose_local(&Vector3::from(p.v3(17)), &Vector3::from(p.v3(20)));
                let body = CameraBody::new(body_settings, start).map_err(|e| e.to_string())?;
                for (slot, f) in reference_px
                    .iter_mut()
                    .zip(camera.project_exact(&reference.points_in_camera(&points)))
                {
                    *slot = f.pixel_px.unwrap_or([0.0; 2]);
                }
                let rng = Box::new(ChaCha8Rng::seed_from_u64(p.seed as u64));
                Run::Servo { body, rng, camera, points }
            }
            other => return Err(format!("mode = `{other}`: expected `servo` or `teach`")),
        };
        self.out = Outputs { reference: reference_px, ..Outputs::default() };
        self.run = Some(run);
        Ok(())
    }
}

fn f64_param_index(r: ValueRef) -> Option<usize> {
    let i = r.checked_sub(vr::F64_PARAM0)? as usize;
    (i < F64_PARAMS.len()).then_some(i)
}

fn point_index(r: ValueRef) -> Option<(usize, usize)> {
    let i = r.checked_sub(vr::POINT0)? as usize;
    (i < 3 * N_SLOTS).then_some((i / 3, i % 3))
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

    fn variables() -> Cow<'static, [Variable]> {
        Cow::Owned(table())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self { params: Params::new(), twist: [0.0; 6], run: None, out: Outputs::default() })
    }

    fn get_f64(&self, r: ValueRef) -> Option<f64> {
        if let Some(i) = f64_param_index(r) {
            return Some(self.params.f64[i]);
        }
        if let Some((i, k)) = point_index(r) {
            return Some(self.params.points[i][k]);
        }
        let o = &self.out;
        match r {
            r if (vr::TWIST0..vr::TWIST0 + 6).contains(&r) => {
                Some(self.twist[(r - vr::TWIST0) as usize])
            }
            r if (vr::FEATURE0..vr::FEATURE0 + 4 * N_SLOTS as u32).contains(&r) => {
                let i = (r - vr::FEATURE0) as usize;
                Some(o.feature[i / 4][i % 4])
            }
            r if (vr::REFERENCE0..vr::REFERENCE0 + 2 * N_SLOTS as u32).contains(&r) => {
                let i = (r - vr::REFERENCE0) as usize;
                Some(o.reference[i / 2][i % 2])
            }
            r if (vr::POSE0..vr::POSE0 + 7).contains(&r) => Some(o.pose[(r - vr::POSE0) as usize]),
            _ => None,
        }
    }

    fn set_f64(&mut self, r: ValueRef, v: f64) -> Result<(), String> {
        if let Some(i) = f64_param_index(r) {
            self.params.f64[i] = v;
        } else if let Some((i, k)) = point_index(r) {
            self.params.points[i][k] = v;
        } else if (vr::TWIST0..vr::TWIST0 + 6).contains(&r) {
            self.twist[(r - vr::TWIST0) as usize] = v;
        } else {
            return Err(format!("no settable Float64 variable with value reference {r}"));
        }
        Ok(())
    }

    fn get_i32(&self, r: ValueRef) -> Option<i32> {
        match r {
            vr::N_POINTS => Some(self.params.n_points),
            vr::SEED => Some(self.params.seed),
            vr::LAG_SUBSTEPS => Some(self.params.lag_substeps),
            _ => None,
        }
    }

    fn set_i32(&mut self, r: ValueRef, v: i32) -> Result<(), String> {
        match r {
            vr::N_POINTS => self.params.n_points = v,
            vr::SEED => self.params.seed = v,
            vr::LAG_SUBSTEPS => self.params.lag_substeps = v,
            _ => return Err(format!("no settable Int32 variable with value reference {r}")),
        }
        Ok(())
    }

    fn get_bool(&self, r: ValueRef) -> Option<bool> {
        match r {
            r if (vr::IN_FRONT0..vr::IN_FRONT0 + N_SLOTS as u32).contains(&r) => {
                Some(self.out.in_front[(r - vr::IN_FRONT0) as usize])
            }
            r if (vr::IN_IMAGE0..vr::IN_IMAGE0 + N_SLOTS as u32).contains(&r) => {
                Some(self.out.in_image[(r - vr::IN_IMAGE0) as usize])
            }
            _ => None,
        }
    }

    fn get_str(&self, r: ValueRef) -> Option<&str> {
        (r == vr::MODE).then_some(self.params.mode.as_str())
    }

    fn set_str(&mut self, r: ValueRef, v: &str) -> Result<(), String> {
        if r != vr::MODE {
            return Err(format!("no String variable with value reference {r}"));
        }
        if v != "servo" && v != "teach" {
            return Err(format!("mode = `{v}`: expected `servo` or `teach`"));
        }
        self.params.mode = v.to_string();
        Ok(())
    }

    fn enter_initialization(&mut self, start_time_s: f64, _log: &mut Logger) -> Result<(), String> {
        if start_time_s != 0.0 {
            return Err(format!(
                "start time {start_time_s} s: the camera FMU starts its script at t = 0"
            ));
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), String> {
        self.build()?;
        self.render(0.0);
        Ok(())
    }

    fn do_step(&mut self, t_s: f64, h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
        if let Some(Run::Servo { body, .. }) = self.run.as_mut() {
            let v = Vector3::new(self.twist[0], self.twist[1], self.twist[2]);
            let w = Vector3::new(self.twist[3], self.twist[4], self.twist[5]);
            body.advance(&v, &w, h_s);
            if !(body.pose.position_w_m.iter().chain(body.pose.world_from_camera.iter()))
                .all(|x| x.is_finite())
            {
                return Err(format!("camera pose became non-finite over a {h_s} s step"));
            }
        }
        self.render(t_s + h_s);
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        self.params.serialize(&mut b);
        self.twist.iter().for_each(|v| b.extend(v.to_le_bytes()));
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

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = ByteReader::new(bytes, "camera state");
        let params = Params::deserialize(&mut r)?;
        let mut next = Self { params, twist: [0.0; 6], run: None, out: Outputs::default() };
        for v in &mut next.twist {
            *v = r.f64()?;
        }
        let kind = r.u8()?;
        if kind != 0 {
            next.build()?;
        }
        match (kind, next.run.as_mut()) {
            (0, _) | (1, Some(Run::Teach { .. })) => {}
            (2, Some(Run::Servo { body, rng, .. })) => {
                let mut x = [0.0; 18];
                for v in &mut x {
                    *v = r.f64()?;
                }
                body.pose.world_from_camera = Matrix3::from_column_slice(&x[..9]);
                body.pose.position_w_m = Vector3::new(x[9], x[10], x[11]);
                body.v_mps = Vector3::new(x[12], x[13], x[14]);
                body.w_radps = Vector3::new(x[15], x[16], x[17]);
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
        assert_eq!(&p.f64[13..17], &[0.0, 1.0, 0.0, 0.0]);
        assert_eq!(p.reference().unwrap(), Scene::default().reference);
    }

    /// Serialize → deserialize → the same outputs after the same next step, bit for bit
    /// (servo mode with noise, so the generator position matters).
    #[test]
    fn serialize_round_trip_continues_identically() {
        let mut log = Logger::capture(STANDARD_LOG_CATEGORIES);
        let mut a = CameraFmu::new(&ctx()).unwrap();
        a.params.f64[7] = 0.5;
        a.exit_initialization(&mut log).unwrap();
        a.twist = [0.1, -0.2, 0.05, 0.3, 0.0, -0.1];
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
