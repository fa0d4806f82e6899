//! The variable table of the `servo` FMU: every variable with its name, explicit
//! value reference, metadata and the model field it reads or writes
//! (`uavtrack_fmu_export::fields`). Adding a parameter is one entry here plus the
//! settings field it is bound to.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The variable table: each variable with its explicit, stable value reference and
/// the field it reads or writes (see `uavtrack_fmu_export::fields`); start values
/// from `ServoFmu::fresh()` (`ServoSettings::default()`). Value references:
/// parameters 1.. and 30, 31; per slot i the live feature at 100 + 4 i (u, v,
/// in_front, in_image), the desired image at 140 + 4 i (u, v, du, dv), the reference
/// at 180 + 2 i (u, v); outputs 300.. (Float64), 330.. (Int32), 340. Never renumber:
/// the committed modelDescriptions are the golden list.
pub(crate) const FIELDS: &[Field<ServoFmu>] = &[
    Field::time(0),
    field!(
        f64,
        Variable::float64(1, "k_v")
            .parameter()
            .range(1e-6, 1e3)
            .unit("1/s")
            .description("Translation gain k_v"),
        |m, _| m.p.k_v_per_s
    ),
    field!(
        f64,
        Variable::float64(2, "k_w")
            .parameter()
            .range(1e-6, 1e3)
            .unit("1/s")
            .description("Rotation gain k_w"),
        |m, _| m.p.k_w_per_s
    ),
    field!(
        f64,
        Variable::float64(3, "z1_star_hat_m")
            .parameter()
            .range(1e-6, 1e6)
            .unit("m")
            .description("Constant estimate of the reference depth of point 0"),
        |m, _| m.p.z1_star_hat_m
    ),
    field!(
        f64,
        Variable::float64(4, "a_hat_fx_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("Live camera guess A^: focal length x"),
        |m, _| m.p.a_hat.fx_px
    ),
    field!(
        f64,
        Variable::float64(5, "a_hat_fy_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("Live camera guess A^: focal length y"),
        |m, _| m.p.a_hat.fy_px
    ),
    field!(
        f64,
        Variable::float64(6, "a_hat_skew_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Live camera guess A^: skew"),
        |m, _| m.p.a_hat.skew_px
    ),
    field!(
        f64,
        Variable::float64(7, "a_hat_cx_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Live camera guess A^: principal point x"),
        |m, _| m.p.a_hat.cx_px
    ),
    field!(
        f64,
        Variable::float64(8, "a_hat_cy_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Live camera guess A^: principal point y"),
        |m, _| m.p.a_hat.cy_px
    ),
    field!(
        f64,
        Variable::float64(9, "a_d_hat_fx_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("Teaching camera guess A^_d: focal length x"),
        |m, _| m.p.a_d_hat.fx_px
    ),
    field!(
        f64,
        Variable::float64(10, "a_d_hat_fy_px")
            .parameter()
            .range(1e-3, 1e7)
            .unit("px")
            .description("Teaching camera guess A^_d: focal length y"),
        |m, _| m.p.a_d_hat.fy_px
    ),
    field!(
        f64,
        Variable::float64(11, "a_d_hat_skew_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Teaching camera guess A^_d: skew"),
        |m, _| m.p.a_d_hat.skew_px
    ),
    field!(
        f64,
        Variable::float64(12, "a_d_hat_cx_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Teaching camera guess A^_d: principal point x"),
        |m, _| m.p.a_d_hat.cx_px
    ),
    field!(
        f64,
        Variable::float64(13, "a_d_hat_cy_px")
            .parameter()
            .range(-1e6, 1e6)
            .unit("px")
            .description("Teaching camera guess A^_d: principal point y"),
        |m, _| m.p.a_d_hat.cy_px
    ),
    field!(
        f64,
        Variable::float64(14, "normal_x")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Approximate plane normal in F* (estimated coordinates) x"),
        |m, _| m.p.normal_ref[0]
    ),
    field!(
        f64,
        Variable::float64(15, "normal_y")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Approximate plane normal in F* (estimated coordinates) y"),
        |m, _| m.p.normal_ref[1]
    ),
    field!(
        f64,
        Variable::float64(16, "normal_z")
            .parameter()
            .range(-1.0, 1.0)
            .unit("1")
            .description("Approximate plane normal in F* (estimated coordinates) z"),
        |m, _| m.p.normal_ref[2]
    ),
    field!(
        f64,
        Variable::float64(17, "rate_step_s")
            .parameter()
            .range(1e-6, 1.0)
            .unit("s")
            .description("Time step tau of the directional difference of the rates"),
        |m, _| m.rate_step_s
    ),
    field!(
        i32,
        Variable::int32(30, "n_points")
            .parameter()
            .range(4.0, N_SLOTS as f64)
            .description("Number of feature points used (slots 0 .. n_points-1)"),
        |m, _| m.n_points
    ),
    field!(
        bool,
        Variable::boolean(31, "require_in_image")
            .parameter()
            .description("Refuse live features flagged outside the image (status 2)"),
        |m, _| m.p.require_in_image
    ),
    field!(
        f64,
        Variable::float64(100, "u_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Live image p(t): pixel of the point"),
        |m, i| m.inputs.live[i][0],
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(101, "v_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Live image p(t): pixel of the point"),
        |m, i| m.inputs.live[i][1],
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        bool,
        Variable::boolean(102, "in_front")
            .input()
            .description("The live point is in front of the camera"),
        |m, i| m.inputs.in_front[i],
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        bool,
        Variable::boolean(103, "in_image")
            .input()
            .description("The live point is inside the image"),
        |m, i| m.inputs.in_image[i],
        array("feature", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(140, "u_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Desired image p_d(t): pixel u"),
        |m, i| m.inputs.desired[i].u_px,
        array("desired", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(141, "v_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Desired image p_d(t): pixel v"),
        |m, i| m.inputs.desired[i].v_px,
        array("desired", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(142, "du_px_s")
            .input()
            .range(-1e7, 1e7)
            .unit("px/s")
            .description("Desired pixel rate dp_d/dt: u"),
        |m, i| m.inputs.desired[i].du_px_s,
        array("desired", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(143, "dv_px_s")
            .input()
            .range(-1e7, 1e7)
            .unit("px/s")
            .description("Desired pixel rate dp_d/dt: v"),
        |m, i| m.inputs.desired[i].dv_px_s,
        array("desired", N_SLOTS as u32, 4)
    ),
    field!(
        f64,
        Variable::float64(180, "u_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Reference image p* (last taught frame)"),
        |m, i| m.inputs.reference[i][0],
        array("reference", N_SLOTS as u32, 2)
    ),
    field!(
        f64,
        Variable::float64(181, "v_px")
            .input()
            .range(-1e7, 1e7)
            .unit("px")
            .description("Reference image p* (last taught frame)"),
        |m, i| m.inputs.reference[i][1],
        array("reference", N_SLOTS as u32, 2)
    ),
    field!(
        ro f64,
        Variable::float64(300, "v_c_x_m_s")
            .output()
            .unit("m/s")
            .description("Linear velocity command, camera frame x")
            .discrete(),
        |m, _| m.out.v_c_m_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(301, "v_c_y_m_s")
            .output()
            .unit("m/s")
            .description("Linear velocity command, camera frame y")
            .discrete(),
        |m, _| m.out.v_c_m_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(302, "v_c_z_m_s")
            .output()
            .unit("m/s")
            .description("Linear velocity command, camera frame z (optical axis)")
            .discrete(),
        |m, _| m.out.v_c_m_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(303, "w_c_x_rad_s")
            .output()
            .unit("rad/s")
            .description("Angular velocity command, camera frame x")
            .discrete(),
        |m, _| m.out.w_c_rad_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(304, "w_c_y_rad_s")
            .output()
            .unit("rad/s")
            .description("Angular velocity command, camera frame y")
            .discrete(),
        |m, _| m.out.w_c_rad_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(305, "w_c_z_rad_s")
            .output()
            .unit("rad/s")
            .description("Angular velocity command, camera frame z")
            .discrete(),
        |m, _| m.out.w_c_rad_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(306, "e_v_x")
            .output()
            .unit("1")
            .description("Translation error e_v = m_e - m_ed, x (normalized coordinate)")
            .discrete(),
        |m, _| m.out.e_v[0]
    ),
    field!(
        ro f64,
        Variable::float64(307, "e_v_y")
            .output()
            .unit("1")
            .description("Translation error e_v, y (normalized coordinate)")
            .discrete(),
        |m, _| m.out.e_v[1]
    ),
    field!(
        ro f64,
        Variable::float64(308, "e_v_z")
            .output()
            .unit("1")
            .description("Translation error e_v, z (log depth ratio)")
            .discrete(),
        |m, _| m.out.e_v[2]
    ),
    field!(
        ro f64,
        Variable::float64(309, "e_wn_x_rad")
            .output()
            .unit("rad")
            .description("Rotation tracking error e_wn = e_w - e_wd, x")
            .discrete(),
        |m, _| m.out.e_wn_rad[0]
    ),
    field!(
        ro f64,
        Variable::float64(310, "e_wn_y_rad")
            .output()
            .unit("rad")
            .description("Rotation tracking error e_wn, y")
            .discrete(),
        |m, _| m.out.e_wn_rad[1]
    ),
    field!(
        ro f64,
        Variable::float64(311, "e_wn_z_rad")
            .output()
            .unit("rad")
            .description("Rotation tracking error e_wn, z")
            .discrete(),
        |m, _| m.out.e_wn_rad[2]
    ),
    field!(
        ro f64,
        Variable::float64(312, "e_v_norm")
            .output()
            .unit("1")
            .description("Norm of e_v")
            .discrete(),
        |m, _| m.out.e_v_norm
    ),
    field!(
        ro f64,
        Variable::float64(313, "e_wn_norm_rad")
            .output()
            .unit("rad")
            .description("Norm of e_wn")
            .discrete(),
        |m, _| m.out.e_wn_norm_rad
    ),
    field!(
        ro f64,
        Variable::float64(314, "z1_hat_m")
            .output()
            .unit("m")
            .description("Depth estimate of point 0: alpha_1 * z1_star_hat_m")
            .discrete(),
        |m, _| m.out.z1_hat_m
    ),
    field!(
        ro f64,
        Variable::float64(315, "de_wd_x_rad_s")
            .output()
            .unit("rad/s")
            .description("Desired rotation-error rate used, x")
            .discrete(),
        |m, _| m.out.de_wd_rad_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(316, "de_wd_y_rad_s")
            .output()
            .unit("rad/s")
            .description("Desired rotation-error rate used, y")
            .discrete(),
        |m, _| m.out.de_wd_rad_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(317, "de_wd_z_rad_s")
            .output()
            .unit("rad/s")
            .description("Desired rotation-error rate used, z")
            .discrete(),
        |m, _| m.out.de_wd_rad_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(318, "dm_ed_x_1_s")
            .output()
            .unit("1/s")
            .description("Desired extended-coordinate rate used, x")
            .discrete(),
        |m, _| m.out.dm_ed_1_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(319, "dm_ed_y_1_s")
            .output()
            .unit("1/s")
            .description("Desired extended-coordinate rate used, y")
            .discrete(),
        |m, _| m.out.dm_ed_1_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(320, "dm_ed_z_1_s")
            .output()
            .unit("1/s")
            .description("Desired extended-coordinate rate used, z")
            .discrete(),
        |m, _| m.out.dm_ed_1_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(321, "live_h_condition")
            .output()
            .unit("1")
            .description("sigma_1 / sigma_3 of the live homography (0: not estimated)")
            .discrete(),
        |m, _| m.out.live_h_condition
    ),
    field!(
        ro f64,
        Variable::float64(322, "desired_h_condition")
            .output()
            .unit("1")
            .description("sigma_1 / sigma_3 of the desired homography (0: not estimated)")
            .discrete(),
        |m, _| m.out.desired_h_condition
    ),
    field!(
        ro i32,
        Variable::int32(330, "status").output().description(
            "-1 not run; 0 ok; 1 behind camera; 2 out of image; 3 live H; 4 desired H; \
         5 L_w singular; 6 L_v singular; 7 non-finite; 8 count mismatch; 9 rate difference"
        ),
        |m, _| m.out.status
    ),
    field!(
        ro i32,
        Variable::int32(331, "status_index").output().description(
            "Feature index for status 1 and 2, else -1"
        ),
        |m, _| m.out.status_index
    ),
    field!(
        ro i32,
        Variable::int32(332, "homography_status").output().description(
            "For status 3, 4, 9: 1 too few points, 2 count mismatch, 3 degenerate, 4 non-finite, \
         5 inconsistent depth, 6 no positive-depth solution; else 0"
        ),
        |m, _| m.out.homography_status
    ),
    field!(
        ro i32,
        Variable::int32(333, "live_solutions").output().description(
            "Decompositions of the live homography (4 general, 1 pure rotation)"
        ),
        |m, _| m.out.live_solutions
    ),
    field!(
        ro i32,
        Variable::int32(334, "live_valid_solutions").output().description(
            "Live decompositions passing the positive-depth test"
        ),
        |m, _| m.out.live_valid_solutions
    ),
    field!(
        ro i32,
        Variable::int32(335, "desired_solutions").output().description(
            "Decompositions of the desired homography"
        ),
        |m, _| m.out.desired_solutions
    ),
    field!(
        ro i32,
        Variable::int32(336, "desired_valid_solutions").output().description(
            "Desired decompositions passing the positive-depth test"
        ),
        |m, _| m.out.desired_valid_solutions
    ),
    field!(
        ro bool,
        Variable::boolean(340, "live_pure_rotation")
            .output()
            .description("The live decomposition was treated as a pure rotation"),
        |m, _| m.out.live_pure_rotation
    ),
];
