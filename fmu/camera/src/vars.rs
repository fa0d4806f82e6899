//! The variable table of the `camera` FMU: every variable with its name, explicit
//! value reference, metadata and the model field it reads or writes
//! (`uavtrack_fmu_export::fields`). Adding a parameter is one entry here plus the
//! settings field it is bound to.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The variable table: each variable with its explicit, stable value reference and
/// the field it reads or writes (see `uavtrack_fmu_export::fields`); start values
/// from `Params::new()` (`ClosedLoopSettings::default()`, `Scene::default()`). Value
/// references: Float64 parameters 1..; `point[i].{x,y,z}_m` at 60 + 3 i; 90, 91, 92,
/// 95; inputs v_c, ω_c 100..105; per slot i `feature[i].{u_px, v_px, du_px_s,
/// dv_px_s}` at 200 + 4 i, `in_front` 240 + i, `in_image` 250 + i, `reference[i]` at
/// 260 + 2 i; the pose 280..286. Never renumber: the committed modelDescriptions are
/// the golden list.
pub(crate) const FIELDS: &[Field<CameraFmu>] = &[
    Field::time(0),
    field!(
        f64,
        Variable::float64(1, "fx_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("True intrinsics: focal length along x"),
        |m, _| m.params.camera.intrinsics.fx_px
    ),
    field!(
        f64,
        Variable::float64(2, "fy_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("True intrinsics: focal length along y"),
        |m, _| m.params.camera.intrinsics.fy_px
    ),
    field!(
        f64,
        Variable::float64(3, "skew_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("True intrinsics: skew"),
        |m, _| m.params.camera.intrinsics.skew_px
    ),
    field!(
        f64,
        Variable::float64(4, "cx_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("True intrinsics: principal point x"),
        |m, _| m.params.camera.intrinsics.cx_px
    ),
    field!(
        f64,
        Variable::float64(5, "cy_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("True intrinsics: principal point y"),
        |m, _| m.params.camera.intrinsics.cy_px
    ),
    field!(
        f64,
        Variable::float64(6, "width_px")
            .parameter()
            .range(1.0, 1e6)
            .unit("px")
            .description("Image width (features outside [0, width] are flagged)"),
        |m, _| m.params.camera.width_px
    ),
    field!(
        f64,
        Variable::float64(7, "height_px")
            .parameter()
            .range(1.0, 1e6)
            .unit("px")
            .description("Image height (features outside [0, height] are flagged)"),
        |m, _| m.params.camera.height_px
    ),
    field!(
        f64,
        Variable::float64(8, "noise_std_px")
            .parameter()
            .range(0.0, 100.0)
            .unit("px")
            .description("Standard deviation of the Gaussian pixel noise"),
        |m, _| m.params.camera.noise_std_px
    ),
    field!(
        f64,
        Variable::float64(9, "min_depth_m")
            .parameter()
            .range(0.0, 1e3)
            .unit("m")
            .description("Points at or below this depth are behind the camera"),
        |m, _| m.params.camera.min_depth_m
    ),
    field!(
        f64,
        Variable::float64(10, "lag_time_constant_s")
            .parameter()
            .range(0.0, 100.0)
            .unit("s")
            .description("Servo mode: first-order velocity lag (0 = ideal)"),
        |m, _| m.params.body.lag_time_constant_s
    ),
    field!(
        f64,
        Variable::float64(11, "ref_x_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Reference pose F*: camera origin x (world)"),
        |m, _| m.params.ref_pos_m[0]
    ),
    field!(
        f64,
        Variable::float64(12, "ref_y_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Reference pose F*: camera origin y (world)"),
        |m, _| m.params.ref_pos_m[1]
    ),
    field!(
        f64,
        Variable::float64(13, "ref_z_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Reference pose F*: camera origin z (world)"),
        |m, _| m.params.ref_pos_m[2]
    ),
    field!(
        f64,
        Variable::float64(14, "ref_qw")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Reference pose F*: quaternion w of world <- camera"),
        |m, _| m.params.ref_q[0]
    ),
    field!(
        f64,
        Variable::float64(15, "ref_qx")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Reference pose F*: quaternion x of world <- camera"),
        |m, _| m.params.ref_q[1]
    ),
    field!(
        f64,
        Variable::float64(16, "ref_qy")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Reference pose F*: quaternion y of world <- camera"),
        |m, _| m.params.ref_q[2]
    ),
    field!(
        f64,
        Variable::float64(17, "ref_qz")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Reference pose F*: quaternion z of world <- camera"),
        |m, _| m.params.ref_q[3]
    ),
    field!(
        f64,
        Variable::float64(18, "initial_rot_x_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Servo mode: initial rotation offset (own frame) x"),
        |m, _| m.params.initial_rot_rad[0]
    ),
    field!(
        f64,
        Variable::float64(19, "initial_rot_y_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Servo mode: initial rotation offset (own frame) y"),
        |m, _| m.params.initial_rot_rad[1]
    ),
    field!(
        f64,
        Variable::float64(20, "initial_rot_z_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Servo mode: initial rotation offset (own frame) z"),
        |m, _| m.params.initial_rot_rad[2]
    ),
    field!(
        f64,
        Variable::float64(21, "initial_offset_x_m")
            .parameter()
            .range(-100.0, 100.0)
            .unit("m")
            .description("Servo mode: initial offset (own frame) x"),
        |m, _| m.params.initial_offset_m[0]
    ),
    field!(
        f64,
        Variable::float64(22, "initial_offset_y_m")
            .parameter()
            .range(-100.0, 100.0)
            .unit("m")
            .description("Servo mode: initial offset (own frame) y"),
        |m, _| m.params.initial_offset_m[1]
    ),
    field!(
        f64,
        Variable::float64(23, "initial_offset_z_m")
            .parameter()
            .range(-100.0, 100.0)
            .unit("m")
            .description("Servo mode: initial offset (own frame) z"),
        |m, _| m.params.initial_offset_m[2]
    ),
    field!(
        f64,
        Variable::float64(24, "teach_duration_s")
            .parameter()
            .range(0.0, 1e4)
            .unit("s")
            .description("Teach script duration T (0: one frame at F*)"),
        |m, _| m.params.teach.duration_s
    ),
    field!(
        f64,
        Variable::float64(25, "teach_frame_dt_s")
            .parameter()
            .range(1e-4, 10.0)
            .unit("s")
            .description("Teach script: time between recorded frames"),
        |m, _| m.params.teach.frame_dt_s
    ),
    field!(
        f64,
        Variable::float64(26, "teach_start_rot_x_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: start rotation offset x (in F*)"),
        |m, _| m.params.teach.start_rot_rad[0]
    ),
    field!(
        f64,
        Variable::float64(27, "teach_start_rot_y_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: start rotation offset y (in F*)"),
        |m, _| m.params.teach.start_rot_rad[1]
    ),
    field!(
        f64,
        Variable::float64(28, "teach_start_rot_z_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: start rotation offset z (in F*)"),
        |m, _| m.params.teach.start_rot_rad[2]
    ),
    field!(
        f64,
        Variable::float64(29, "teach_start_offset_x_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: start offset x (in F*)"),
        |m, _| m.params.teach.start_offset_m[0]
    ),
    field!(
        f64,
        Variable::float64(30, "teach_start_offset_y_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: start offset y (in F*)"),
        |m, _| m.params.teach.start_offset_m[1]
    ),
    field!(
        f64,
        Variable::float64(31, "teach_start_offset_z_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: start offset z (in F*)"),
        |m, _| m.params.teach.start_offset_m[2]
    ),
    field!(
        f64,
        Variable::float64(32, "teach_wiggle_rot_x_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: wiggle rotation amplitude x"),
        |m, _| m.params.teach.wiggle_rot_rad[0]
    ),
    field!(
        f64,
        Variable::float64(33, "teach_wiggle_rot_y_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: wiggle rotation amplitude y"),
        |m, _| m.params.teach.wiggle_rot_rad[1]
    ),
    field!(
        f64,
        Variable::float64(34, "teach_wiggle_rot_z_rad")
            .parameter()
            .range(-3.0, 3.0)
            .unit("rad")
            .description("Teach script: wiggle rotation amplitude z"),
        |m, _| m.params.teach.wiggle_rot_rad[2]
    ),
    field!(
        f64,
        Variable::float64(35, "teach_wiggle_offset_x_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: wiggle offset amplitude x"),
        |m, _| m.params.teach.wiggle_offset_m[0]
    ),
    field!(
        f64,
        Variable::float64(36, "teach_wiggle_offset_y_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: wiggle offset amplitude y"),
        |m, _| m.params.teach.wiggle_offset_m[1]
    ),
    field!(
        f64,
        Variable::float64(37, "teach_wiggle_offset_z_m")
            .parameter()
            .range(-10.0, 10.0)
            .unit("m")
            .description("Teach script: wiggle offset amplitude z"),
        |m, _| m.params.teach.wiggle_offset_m[2]
    ),
    field!(
        f64,
        Variable::float64(60, "x_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Target point on the plane (world frame); the first n_points are used"),
        |m, i| m.params.points[i][0],
        array("point", N_SLOTS as u32, 3)
    ),
    field!(
        f64,
        Variable::float64(61, "y_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Target point on the plane (world frame); the first n_points are used"),
        |m, i| m.params.points[i][1],
        array("point", N_SLOTS as u32, 3)
    ),
    field!(
        f64,
        Variable::float64(62, "z_m")
            .parameter()
            .range(-1e6, 1e6)
            .unit("m")
            .description("Target point on the plane (world frame); the first n_points are used"),
        |m, i| m.params.points[i][2],
        array("point", N_SLOTS as u32, 3)
    ),
    field!(
        i32,
        Variable::int32(90, "n_points")
            .parameter()
            .range(4.0, N_SLOTS as f64)
            .description("Number of target points rendered (slots 0 .. n_points-1)"),
        |m, _| m.params.n_points
    ),
    Field::i32(
        Variable::int32(91, "seed")
            .parameter()
            .range(0.0, i32::MAX as f64)
            .description("Seed of the pixel-noise generator"),
        |m, _| m.params.seed as i32,
        Some(|m, _, v| m.params.seed = v as u64),
    ),
    Field::i32(
        Variable::int32(92, "lag_substeps")
            .parameter()
            .range(1.0, 10_000.0)
            .description("Sub-steps per doStep when the velocity lag is on"),
        |m, _| m.params.body.lag_substeps as i32,
        Some(|m, _, v| m.params.body.lag_substeps = v as usize),
    ),
    Field::str(
        Variable::string(95, "mode")
            .parameter()
            .start_str("servo")
            .description("servo: driven by v_c, w_c; teach: flies the teach script (p_d(t), p*)"),
        |m, _| m.params.mode,
        Some(|m, _, v| {
            m.params.mode = match v {
                "servo" => "servo",
                "teach" => "teach",
                _ => return Err(format!("mode = `{v}`: expected `servo` or `teach`")),
            };
            Ok(())
        }),
    ),
    field!(
        f64,
        Variable::float64(100, "v_c_x_m_s")
            .input()
            .range(-1e3, 1e3)
            .unit("m/s")
            .description("Commanded linear velocity, camera frame x"),
        |m, _| m.v_c_m_s[0]
    ),
    field!(
        f64,
        Variable::float64(101, "v_c_y_m_s")
            .input()
            .range(-1e3, 1e3)
            .unit("m/s")
            .description("Commanded linear velocity, camera frame y"),
        |m, _| m.v_c_m_s[1]
    ),
    field!(
        f64,
        Variable::float64(102, "v_c_z_m_s")
            .input()
            .range(-1e3, 1e3)
            .unit("m/s")
            .description("Commanded linear velocity, camera frame z (optical axis)"),
        |m, _| m.v_c_m_s[2]
    ),
    field!(
        f64,
        Variable::float64(103, "w_c_x_rad_s")
            .input()
            .range(-1e3, 1e3)
            .unit("rad/s")
            .description("Commanded angular velocity, camera frame x"),
        |m, _| m.w_c_rad_s[0]
    ),
    field!(
        f64,
        Variable::float64(104, "w_c_y_rad_s")
            .input()
            .range(-1e3, 1e3)
            .unit("rad/s")
            .description("Commanded angular velocity, camera frame y"),
        |m, _| m.w_c_rad_s[1]
    ),
    field!(
        f64,
        Variable::float64(105, "w_c_z_rad_s")
            .input()
            .range(-1e3, 1e3)
            .unit("rad/s")
            .description("Commanded angular velocity, camera frame z"),
        |m, _| m.w_c_rad_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(200, "u_px").output().unit("px").description(
            "Pixel u (image right) of the point; teach mode: p_d(t)"
        ).discrete(),
        |m, i| m.out.feature[i].u_px,
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        ro f64,
        Variable::float64(201, "v_px").output().unit("px").description(
            "Pixel v (image down) of the point; teach mode: p_d(t)"
        ).discrete(),
        |m, i| m.out.feature[i].v_px,
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        ro f64,
        Variable::float64(202, "du_px_s").output().unit("px/s").description(
            "Teach mode: rate of p_d u (frame differences); servo mode: 0"
        ).discrete(),
        |m, i| m.out.feature[i].du_px_s,
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        ro f64,
        Variable::float64(203, "dv_px_s").output().unit("px/s").description(
            "Teach mode: rate of p_d v (frame differences); servo mode: 0"
        ).discrete(),
        |m, i| m.out.feature[i].dv_px_s,
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        ro bool,
        Variable::boolean(240, "in_front")
            .output()
            .description("The point is in front of the camera (depth > min_depth_m)"),
        |m, i| m.out.feature[i].in_front,
        array("feature", N_SLOTS as u32, 1)
    ),
    field!(
        ro bool,
        Variable::boolean(250, "in_image")
            .output()
            .description("The pixel lies inside the image [0, width] x [0, height]"),
        |m, i| m.out.feature[i].in_image,
        array("feature", N_SLOTS as u32, 1)
    ),
    field!(
        ro f64,
        Variable::float64(260, "u_px")
            .output()
            .unit("px")
            .description("Reference pixels p* (teach: last taught frame; servo: seen from F*)")
            .discrete(),
        |m, i| m.out.reference[i][0],
        array("reference", N_SLOTS as u32, 2)
    ),
    field!(
        ro f64,
        Variable::float64(261, "v_px")
            .output()
            .unit("px")
            .description("Reference pixels p* (teach: last taught frame; servo: seen from F*)")
            .discrete(),
        |m, i| m.out.reference[i][1],
        array("reference", N_SLOTS as u32, 2)
    ),
    field!(
        ro f64,
        Variable::float64(280, "x_m").output().unit("m").description("True camera origin x (world)").discrete(),
        |m, _| m.out.position_m[0]
    ),
    field!(
        ro f64,
        Variable::float64(281, "y_m").output().unit("m").description("True camera origin y (world)").discrete(),
        |m, _| m.out.position_m[1]
    ),
    field!(
        ro f64,
        Variable::float64(282, "z_m").output().unit("m").description("True camera origin z (world)").discrete(),
        |m, _| m.out.position_m[2]
    ),
    field!(
        ro f64,
        Variable::float64(283, "qw").output().unit("1").description("True orientation: quaternion w (>= 0) of world <- camera").discrete(),
        |m, _| m.out.q[0]
    ),
    field!(
        ro f64,
        Variable::float64(284, "qx").output().unit("1").description("True orientation: quaternion x of world <- camera").discrete(),
        |m, _| m.out.q[1]
    ),
    field!(
        ro f64,
        Variable::float64(285, "qy").output().unit("1").description("True orientation: quaternion y of world <- camera").discrete(),
        |m, _| m.out.q[2]
    ),
    field!(
        ro f64,
        Variable::float64(286, "qz").output().unit("1").description("True orientation: quaternion z of world <- camera").discrete(),
        |m, _| m.out.q[3]
    ),
];
