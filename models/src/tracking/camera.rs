//! Camera geometry: mounting, field of view, and the exact in-view test.
//!
//! Used by the controller (which targets does the camera see now?) and by the log
//! analyzer (recompute "target in view" from ground truth). Exact geometry: no small
//! angle approximations, flat ground z = 0 for the footprint.
//!
//! Frames ([`crate::frames`]). Inertial I: z up, x east, y north. Body B: from I by
//! pitch θ about J_I, then roll φ about I_B, so `inertial_from_body` = R_y(θ) R_x(φ)
//! (yaw is zero). Camera
//! C: the optical axis (boresight) is the camera's **−z**; image "right" is camera +x
//! and image "up" is camera +y.
//!
//! - Gimbaled: the gimbal cancels roll and pitch (gimbal angles −φ, −θ), so C = I
//!   whatever the attitude: boresight −K_I, image right = east, image up = north.
//! - Fixed: C is the body frame rotated by the mounting rotation
//!   `body_from_camera` = R_y(tilt_pitch) R_x(tilt_roll); with zero tilt the boresight
//!   is −K_B, image right = I_B, image up = J_B.
//!
//! Normalized image coordinates of a point with camera-frame coordinates
//! (c_x, c_y, c_z) are (u, v) = (c_x / d, c_y / d) with depth d = −c_z along the
//! boresight. A point is in view when d > 0, |u| ≤ tan(fov_x/2) and |v| ≤ tan(fov_y/2)
//! (full field-of-view angles fov_x, fov_y).

use crate::SettingsError;
use crate::frames::{
    IDENTITY, Mat3, ground_point, inertial_from_body, mat_mul, mat_t_vec, mat_vec, rot_x, rot_y,
};
use crate::tracking::plant::PlantState;

/// How the camera is attached to the vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CameraMount {
    /// On a gimbal that cancels roll and pitch (gimbal angles −φ, −θ): the optical axis
    /// points straight down (−K_I) whatever the attitude.
    Gimbaled,
    /// Rigidly fixed to the body, optical axis along −K_B after an optional mounting
    /// rotation (tilt) relative to the body.
    Fixed {
        /// Mounting pitch of the camera relative to the body, rad (0 = nadir in body).
        tilt_pitch_rad: f64,
        /// Mounting roll of the camera relative to the body, rad.
        tilt_roll_rad: f64,
    },
}

impl CameraMount {
    /// A fixed camera with no mounting tilt (nadir in the body frame).
    pub const FIXED_NADIR: Self = Self::Fixed { tilt_pitch_rad: 0.0, tilt_roll_rad: 0.0 };

    /// True for the gimbaled camera.
    #[must_use]
    pub fn is_gimbaled(&self) -> bool {
        matches!(self, Self::Gimbaled)
    }
}

/// Field-of-view model of the camera: mount and full view angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraModel {
    /// How the camera is attached (default [`CameraMount::Gimbaled`]).
    pub mount: CameraMount,
    /// Full field-of-view angle along image x (camera +x, "right"), rad (default 60°).
    pub fov_x_rad: f64,
    /// Full field-of-view angle along image y (camera +y, "up"), rad (default 60°).
    pub fov_y_rad: f64,
}

impl Default for CameraModel {
    fn default() -> Self {
        Self::square(CameraMount::Gimbaled, 60f64.to_radians())
    }
}

/// Vehicle pose as the camera sees it: the camera sits at the mass center.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CameraPose {
    /// Position of the vehicle (and camera) in I, m.
    pub pos_m: [f64; 3],
    /// Vehicle roll φ, rad.
    pub roll_rad: f64,
    /// Vehicle pitch θ, rad.
    pub pitch_rad: f64,
}

impl CameraPose {
    /// A level pose (φ = θ = 0) at `pos_m`.
    #[must_use]
    pub fn level(pos_m: [f64; 3]) -> Self {
        Self { pos_m, roll_rad: 0.0, pitch_rad: 0.0 }
    }
}

impl From<&PlantState> for CameraPose {
    fn from(s: &PlantState) -> Self {
        Self { pos_m: s.pos_m, roll_rad: s.roll_rad, pitch_rad: s.pitch_rad }
    }
}

fn check_tilt(field: &'static str, value: f64) -> Result<(), SettingsError> {
    if value.is_finite() && value.abs() < std::f64::consts::FRAC_PI_2 {
        Ok(())
    } else {
        Err(SettingsError::new(field, value, "must be finite with |tilt| < pi/2"))
    }
}

fn check_fov(field: &'static str, value: f64) -> Result<(), SettingsError> {
    if value.is_finite() && value > 0.0 && value < std::f64::consts::PI {
        Ok(())
    } else {
        Err(SettingsError::new(field, value, "must be finite and in (0, pi) (full angle)"))
    }
}

impl CameraModel {
    /// A camera with a square field of view of full angle `fov_rad`.
    #[must_use]
    pub fn square(mount: CameraMount, fov_rad: f64) -> Self {
        Self { mount, fov_x_rad: fov_rad, fov_y_rad: fov_rad }
    }

    /// Checks the view angles (finite, in (0, π) exclusive) and, for a fixed mount, the
    /// tilts (finite, |tilt| < π/2).
    pub fn validate(&self) -> Result<(), SettingsError> {
        check_fov("fov_x_rad", self.fov_x_rad)?;
        check_fov("fov_y_rad", self.fov_y_rad)?;
        if let CameraMount::Fixed { tilt_pitch_rad, tilt_roll_rad } = self.mount {
            check_tilt("tilt_pitch_rad", tilt_pitch_rad)?;
            check_tilt("tilt_roll_rad", tilt_roll_rad)?;
        }
        Ok(())
    }

    /// (tan(fov_x/2), tan(fov_y/2)): the half-extents of the image in normalized
    /// coordinates.
    #[must_use]
    pub fn tan_half_fov(&self) -> [f64; 2] {
        [(0.5 * self.fov_x_rad).tan(), (0.5 * self.fov_y_rad).tan()]
    }

    /// `inertial_from_camera`: its columns are the camera axes x_c, y_c, z_c in I (the
    /// boresight is −z_c). Gimbaled: identity. Fixed: R_y(θ) R_x(φ) R_y(tilt_pitch)
    /// R_x(tilt_roll).
    #[must_use]
    pub fn rotation_inertial_from_camera(&self, pose: &CameraPose) -> Mat3 {
        match self.mount {
            CameraMount::Gimbaled => IDENTITY,
            CameraMount::Fixed { tilt_pitch_rad, tilt_roll_rad } => {
                let body = inertial_from_body(pose.roll_rad, pose.pitch_rad);
                let body_from_camera = mat_mul(&rot_y(tilt_pitch_rad), &rot_x(tilt_roll_rad));
                mat_mul(&body, &body_from_camera)
            }
        }
    }

    /// Coordinates in the camera frame C of the inertial point `point_m`, m.
    #[must_use]
    pub fn point_in_camera(&self, pose: &CameraPose, point_m: [f64; 3]) -> [f64; 3] {
        let d =
            [point_m[0] - pose.pos_m[0], point_m[1] - pose.pos_m[1], point_m[2] - pose.pos_m[2]];
        mat_t_vec(&self.rotation_inertial_from_camera(pose), d)
    }

    /// Normalized image coordinates (u, v) = (c_x/d, c_y/d) of `point_m`, where d = −c_z
    /// is the depth along the boresight; `None` when d ≤ 0 (behind the camera or in its
    /// image plane). The field of view is not checked (see [`Self::in_view`]).
    #[must_use]
    pub fn project(&self, pose: &CameraPose, point_m: [f64; 3]) -> Option<[f64; 2]> {
        let c = self.point_in_camera(pose, point_m);
        let depth = -c[2];
        (depth > 0.0).then(|| [c[0] / depth, c[1] / depth])
    }

    /// True when `point_m` is in front of the camera and inside the field of view,
    /// edges included: d > 0, |u| ≤ tan(fov_x/2), |v| ≤ tan(fov_y/2).
    #[must_use]
    pub fn in_view(&self, pose: &CameraPose, point_m: [f64; 3]) -> bool {
        let [tx, ty] = self.tan_half_fov();
        self.project(pose, point_m).is_some_and(|[u, v]| u.abs() <= tx && v.abs() <= ty)
    }

    /// Signed angular margin of `point_m` to the field of view, rad: the angle between
    /// the line of sight and the nearest of the four side planes of the view pyramid,
    /// positive inside and negative outside (also behind the camera).
    ///
    /// With a = fov_x/2, b = fov_y/2, camera coordinates c and depth d = −c_z:
    /// `asin(min(d sin a − |c_x| cos a, d sin b − |c_y| cos b) / |c|)`. It is ≥ 0
    /// exactly when [`Self::in_view`] holds (up to rounding on the edges), so the
    /// controller can use it as a soft "how close to leaving the image" measure. A
    /// point at the camera center gets −π/2.
    #[must_use]
    pub fn view_margin(&self, pose: &CameraPose, point_m: [f64; 3]) -> f64 {
        let c = self.point_in_camera(pose, point_m);
        let norm = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        if norm == 0.0 {
            return -std::f64::consts::FRAC_PI_2;
        }
        let depth = -c[2];
        let (sa, ca) = (0.5 * self.fov_x_rad).sin_cos();
        let (sb, cb) = (0.5 * self.fov_y_rad).sin_cos();
        let mx = depth * sa - c[0].abs() * ca;
        let my = depth * sb - c[1].abs() * cb;
        (mx.min(my) / norm).clamp(-1.0, 1.0).asin()
    }

    /// Ground point (z = 0) hit by the ray through normalized image coordinates (u, v),
    /// i.e. along camera direction (u, v, −1); `None` unless the camera is above the
    /// ground and the ray points downward (hits the ground ahead).
    #[must_use]
    pub fn ray_ground_point(&self, pose: &CameraPose, u: f64, v: f64) -> Option<[f64; 2]> {
        ground_point(pose.pos_m, mat_vec(&self.rotation_inertial_from_camera(pose), [u, v, -1.0]))
    }

    /// Ground point (z = 0) on the boresight; `None` when it does not hit the ground
    /// ahead. For a fixed nadir camera this is paper Eqs. 6–7
    /// ([`crate::frames::nadir_boresight_ground_point`], to rounding).
    #[must_use]
    pub fn boresight_ground_point(&self, pose: &CameraPose) -> Option<[f64; 2]> {
        self.ray_ground_point(pose, 0.0, 0.0)
    }

    /// Corners of the field of view on the ground plane z = 0, counter-clockwise seen
    /// from above: the rays through the image corners (+,+), (−,+), (−,−), (+,−) (top
    /// right, top left, bottom left, bottom right). `None` if any corner ray does not
    /// hit the ground ahead (the footprint is then unbounded).
    #[must_use]
    pub fn ground_footprint(&self, pose: &CameraPose) -> Option<[[f64; 2]; 4]> {
        let [tx, ty] = self.tan_half_fov();
        Some([
            self.ray_ground_point(pose, tx, ty)?,
            self.ray_ground_point(pose, -tx, ty)?,
            self.ray_ground_point(pose, -tx, -ty)?,
            self.ray_ground_point(pose, tx, -ty)?,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn gimbaled60() -> CameraModel {
        CameraModel::default()
    }

    fn fixed(tilt_pitch_rad: f64, tilt_roll_rad: f64) -> CameraModel {
        CameraModel {
            mount: CameraMount::Fixed { tilt_pitch_rad, tilt_roll_rad },
            ..CameraModel::default()
        }
    }

    #[test]
    fn default_is_gimbaled_square_60_deg_and_valid() {
        let c = CameraModel::default();
        assert!(c.mount.is_gimbaled());
        assert_eq!(c.fov_x_rad, 60f64.to_radians());
        assert_eq!(c.fov_y_rad, 60f64.to_radians());
        assert!(c.validate().is_ok());
    }

    #[test]
    fn validate_names_the_field() {
        let bad = |c: CameraModel| c.validate().unwrap_err().field;
        let d = CameraModel::default();
        assert_eq!(bad(CameraModel { fov_x_rad: 0.0, ..d }), "fov_x_rad");
        assert_eq!(bad(CameraModel { fov_x_rad: std::f64::consts::PI, ..d }), "fov_x_rad");
        assert_eq!(bad(CameraModel { fov_y_rad: f64::NAN, ..d }), "fov_y_rad");
        assert_eq!(bad(fixed(std::f64::consts::FRAC_PI_2, 0.0)), "tilt_pitch_rad");
        assert_eq!(bad(fixed(0.0, -1.6)), "tilt_roll_rad");
        assert_eq!(bad(fixed(0.0, f64::INFINITY)), "tilt_roll_rad");
        assert!(fixed(1.5, -1.5).validate().is_ok());
    }

    #[test]
    fn gimbaled_edges_at_altitude_20() {
        // At (0,0,20) with a 60° square FOV the view reaches 20 tan 30° = 11.547 m from
        // nadir along x and y. ±1e-6 m around the edge must flip the test (the rounding
        // of the comparison is ~1e-15 m).
        let c = gimbaled60();
        let pose = CameraPose::level([0.0, 0.0, 20.0]);
        let e = 20.0 * 30f64.to_radians().tan();
        for s in [1.0, -1.0] {
            assert!(c.in_view(&pose, [s * (e - 1e-6), 0.0, 0.0]));
            assert!(!c.in_view(&pose, [s * (e + 1e-6), 0.0, 0.0]));
            assert!(c.in_view(&pose, [0.0, s * (e - 1e-6), 0.0]));
            assert!(!c.in_view(&pose, [0.0, s * (e + 1e-6), 0.0]));
        }
        // Corners: (±(e−1e-6), ±(e−1e-6)) in, one coordinate beyond the edge out.
        for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
            assert!(c.in_view(&pose, [sx * (e - 1e-6), sy * (e - 1e-6), 0.0]));
            assert!(!c.in_view(&pose, [sx * (e + 1e-6), sy * (e - 1e-6), 0.0]));
            assert!(!c.in_view(&pose, [sx * (e - 1e-6), sy * (e + 1e-6), 0.0]));
        }
        // The footprint is the square of half-size e, counter-clockwise from (+,+);
        // tolerance 1e-12 m.
        let fp = c.ground_footprint(&pose).unwrap();
        let expected = [[e, e], [-e, e], [-e, -e], [e, -e]];
        for (p, q) in fp.iter().zip(expected.iter()) {
            assert_relative_eq!(p[0], q[0], epsilon = 1e-12);
            assert_relative_eq!(p[1], q[1], epsilon = 1e-12);
        }
        // Projection of (e, −e/2, 0): u = e/20 = tan 30°, v = −tan 30°/2 (image right =
        // east, up = north); tolerance 1e-15.
        let [u, v] = c.project(&pose, [e, -0.5 * e, 0.0]).unwrap();
        assert_relative_eq!(u, 30f64.to_radians().tan(), epsilon = 1e-15);
        assert_relative_eq!(v, -0.5 * 30f64.to_radians().tan(), epsilon = 1e-15);
    }

    #[test]
    fn gimbaled_view_ignores_attitude() {
        let c = gimbaled60();
        let level = CameraPose::level([3.0, -2.0, 20.0]);
        let tilted = CameraPose { roll_rad: 0.4, pitch_rad: -0.3, ..level };
        for p in [[3.0, -2.0, 0.0], [14.0, 5.0, 0.0], [-8.0, -13.5, 0.0], [20.0, 20.0, 0.0]] {
            assert_eq!(c.project(&level, p), c.project(&tilted, p));
            assert_eq!(c.in_view(&level, p), c.in_view(&tilted, p));
        }
        assert_eq!(c.ground_footprint(&level), c.ground_footprint(&tilted));
        assert_eq!(c.boresight_ground_point(&tilted), Some([3.0, -2.0]));
    }

    #[test]
    fn fixed_nadir_boresight_matches_paper_eqs_6_7() {
        // Tolerance 1e-12 m (both are a few flops from the same sin/cos).
        let c = CameraModel { mount: CameraMount::FIXED_NADIR, ..CameraModel::default() };
        for (roll, pitch) in [(0.0, 0.2), (0.15, 0.2), (-0.3, -0.1)] {
            let mut s = PlantState::hover_at([4.0, -7.0, 25.0]);
            s.roll_rad = roll;
            s.pitch_rad = pitch;
            let got = c.boresight_ground_point(&CameraPose::from(&s)).unwrap();
            let want = crate::tracking::plant::fixed_camera_footprint_center(&s);
            assert_relative_eq!(got[0], want[0], epsilon = 1e-12);
            assert_relative_eq!(got[1], want[1], epsilon = 1e-12);
        }
        // θ = 0.2 alone: x − z tan θ = 4 − 25 tan 0.2 = −1.0675... (the camera looks
        // toward −x when pitched positive), y unchanged.
        let pose = CameraPose { pos_m: [4.0, -7.0, 25.0], roll_rad: 0.0, pitch_rad: 0.2 };
        let got = c.boresight_ground_point(&pose).unwrap();
        assert_relative_eq!(got[0], 4.0 - 25.0 * 0.2f64.tan(), epsilon = 1e-12);
        assert_relative_eq!(got[1], -7.0, epsilon = 1e-12);
    }

    #[test]
    fn fixed_camera_exact_special_cases() {
        // Level body, mount tilt_pitch = 45°: camera axes x_c = (c, 0, −s),
        // y_c = (0, 1, 0), z_c = (s, 0, c) with c = s = 1/√2; boresight −z_c looks west
        // and down at 45°. Camera at (0, 0, 10):
        //  - ground point (−10, 0, 0): d = (−10, 0, −10) = 10√2 · (−z_c) → (u, v) = (0, 0);
        //  - nadir (0, 0, 0): d = (0, 0, −10), c = (7.07, 0, −7.07) → (u, v) = (1, 0),
        //    exactly on the right edge of a 90° FOV (tan 45° = 1);
        //  - a point above the camera (0, 0, 20): c_z = +7.07 > 0 → behind → None.
        // Tolerance 1e-15 (a few roundings of sin/cos 45°).
        let c = fixed(std::f64::consts::FRAC_PI_4, 0.0);
        let pose = CameraPose::level([0.0, 0.0, 10.0]);
        let [u, v] = c.project(&pose, [-10.0, 0.0, 0.0]).unwrap();
        assert!(u.abs() < 1e-15 && v.abs() < 1e-15);
        let [u, v] = c.project(&pose, [0.0, 0.0, 0.0]).unwrap();
        assert_relative_eq!(u, 1.0, epsilon = 1e-15);
        assert!(v.abs() < 1e-15);
        assert_eq!(c.project(&pose, [0.0, 0.0, 20.0]), None);
        assert!(!c.in_view(&pose, [0.0, 0.0, 20.0]));
        let b = c.boresight_ground_point(&pose).unwrap();
        assert_relative_eq!(b[0], -10.0, epsilon = 1e-12);

        // Roll φ = 30°, no tilt, at (0, 0, 10): J_B = (0, cφ, sφ), K_B = (0, −sφ, cφ);
        // the nadir point has c = (0, −10 sφ, −10 cφ) → (u, v) = (0, −tan 30°).
        let c = CameraModel { mount: CameraMount::FIXED_NADIR, ..CameraModel::default() };
        let pose = CameraPose { pos_m: [0.0, 0.0, 10.0], roll_rad: 30f64.to_radians(), ..pose };
        let [u, v] = c.project(&pose, [0.0, 0.0, 0.0]).unwrap();
        assert!(u.abs() < 1e-15);
        assert_relative_eq!(v, -30f64.to_radians().tan(), epsilon = 1e-15);
        // ... which is exactly the bottom edge of the 60° FOV; the view margin there is 0
        // (tolerance 1e-15 rad).
        assert!(c.view_margin(&pose, [0.0, 0.0, 0.0]).abs() < 1e-15);
    }

    /// Independent rotation for the test: R_y(θ) R_x(φ) R_y(tp) R_x(tr) multiplied out
    /// from explicit cos/sin matrices.
    fn reference_rotation(roll: f64, pitch: f64, tp: f64, tr: f64) -> [[f64; 3]; 3] {
        let ry = |a: f64| [[a.cos(), 0.0, a.sin()], [0.0, 1.0, 0.0], [-a.sin(), 0.0, a.cos()]];
        let rx = |a: f64| [[1.0, 0.0, 0.0], [0.0, a.cos(), -a.sin()], [0.0, a.sin(), a.cos()]];
        let mul = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| {
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    for k in 0..3 {
                        m[i][j] += a[i][k] * b[k][j];
                    }
                }
            }
            m
        };
        mul(mul(ry(pitch), rx(roll)), mul(ry(tp), rx(tr)))
    }

    #[test]
    fn fixed_camera_with_roll_pitch_and_tilt_matches_hand_rotation() {
        // φ = 0.1, θ = 0.2, tilt_pitch = 0.3, tilt_roll = −0.15, camera at (1, 2, 30),
        // ground point (−5, 4, 0). Expected: c = Rᵀ (p − r) with R from
        // `reference_rotation`, (u, v) = (c_x, c_y)/(−c_z). Tolerance 1e-14.
        let (roll, pitch, tp, tr) = (0.1, 0.2, 0.3, -0.15);
        let r = reference_rotation(roll, pitch, tp, tr);
        let d = [-6.0, 2.0, -30.0];
        let cc: Vec<f64> = (0..3).map(|j| (0..3).map(|i| r[i][j] * d[i]).sum()).collect();
        let (u0, v0) = (cc[0] / -cc[2], cc[1] / -cc[2]);
        let cam = fixed(tp, tr);
        let pose = CameraPose { pos_m: [1.0, 2.0, 30.0], roll_rad: roll, pitch_rad: pitch };
        let m = cam.rotation_inertial_from_camera(&pose);
        for i in 0..3 {
            for j in 0..3 {
                assert_relative_eq!(m[i][j], r[i][j], epsilon = 1e-15);
            }
        }
        let [u, v] = cam.project(&pose, [-5.0, 4.0, 0.0]).unwrap();
        assert_relative_eq!(u, u0, epsilon = 1e-14);
        assert_relative_eq!(v, v0, epsilon = 1e-14);
        // Sanity on the hand numbers: the net forward tilt (θ + tp = 0.5 rad about y)
        // makes the camera look toward −x, so a point 6 m west of the vehicle is
        // roughly at u ≈ tan(0.5 − atan(6/30)) ≈ 0.31, right of center.
        assert!(u0 > 0.2 && u0 < 0.4, "u0 = {u0}");
    }

    #[test]
    fn points_behind_the_camera_project_to_none() {
        let c = gimbaled60();
        let pose = CameraPose::level([0.0, 0.0, 20.0]);
        assert_eq!(c.project(&pose, [0.0, 0.0, 25.0]), None);
        assert_eq!(c.project(&pose, [5.0, 0.0, 20.0]), None); // in the image plane
        assert!(!c.in_view(&pose, [0.0, 0.0, 25.0]));
        assert!(c.view_margin(&pose, [0.0, 0.0, 25.0]) < 0.0);
        assert_eq!(c.view_margin(&pose, pose.pos_m), -std::f64::consts::FRAC_PI_2);
        // Camera below the ground: no footprint.
        assert_eq!(c.ground_footprint(&CameraPose::level([0.0, 0.0, -1.0])), None);
    }

    #[test]
    fn footprint_is_none_when_a_corner_ray_misses_the_ground() {
        // Fixed nadir camera, 60° FOV, pitched 1.2 rad: the boresight is 1.2 rad from
        // nadir and the image x edges are ±30° (0.524 rad) around it in the pitch plane,
        // so one edge is at 1.2 + 0.524 = 1.72 rad > π/2 from nadir: above the horizon.
        let c = CameraModel { mount: CameraMount::FIXED_NADIR, ..CameraModel::default() };
        let pose = CameraPose { pos_m: [0.0, 0.0, 20.0], roll_rad: 0.0, pitch_rad: 1.2 };
        assert!(c.boresight_ground_point(&pose).is_some());
        assert_eq!(c.ground_footprint(&pose), None);
    }

    fn pose_strategy() -> impl Strategy<Value = CameraPose> {
        (-100.0..100.0f64, -100.0..100.0f64, 1.0..100.0f64, -0.6..0.6f64, -0.6..0.6f64).prop_map(
            |(x, y, z, roll, pitch)| CameraPose {
                pos_m: [x, y, z],
                roll_rad: roll,
                pitch_rad: pitch,
            },
        )
    }

    fn model_strategy() -> impl Strategy<Value = CameraModel> {
        (0.1..2.5f64, 0.1..2.5f64, -1.2..1.2f64, -1.2..1.2f64, any::<bool>()).prop_map(
            |(fx, fy, tp, tr, gimbaled)| CameraModel {
                mount: if gimbaled {
                    CameraMount::Gimbaled
                } else {
                    CameraMount::Fixed { tilt_pitch_rad: tp, tilt_roll_rad: tr }
                },
                fov_x_rad: fx,
                fov_y_rad: fy,
            },
        )
    }

    proptest! {
        #[test]
        fn ray_points_project_back(
            cam in model_strategy(),
            pose in pose_strategy(),
            u in -2.0..2.0f64,
            v in -2.0..2.0f64,
            depth in 0.5..100.0f64,
        ) {
            // point = pose + depth · R (u, v, −1) must project to (u, v): tolerance 1e-12
            // (positions ≤ ~400 m, depth ≥ 0.5 m: rounding ~1e-13 in u, v).
            let r = cam.rotation_inertial_from_camera(&pose);
            let ray = mat_vec(&r, [u, v, -1.0]);
            let p = [
                pose.pos_m[0] + depth * ray[0],
                pose.pos_m[1] + depth * ray[1],
                pose.pos_m[2] + depth * ray[2],
            ];
            let [pu, pv] = cam.project(&pose, p).unwrap();
            prop_assert!((pu - u).abs() <= 1e-12 && (pv - v).abs() <= 1e-12);
            // Away from the edges (1e-9 in normalized units) in_view ⇔ |u|,|v| ≤ tan(half
            // fov), and the sign of the margin agrees.
            let [tx, ty] = cam.tan_half_fov();
            prop_assume!((u.abs() - tx).abs() > 1e-9 && (v.abs() - ty).abs() > 1e-9);
            let inside = u.abs() <= tx && v.abs() <= ty;
            prop_assert_eq!(cam.in_view(&pose, p), inside);
            prop_assert_eq!(cam.view_margin(&pose, p) > 0.0, inside);
            // The mirrored point behind the camera is never in view.
            let q = [
                pose.pos_m[0] - depth * ray[0],
                pose.pos_m[1] - depth * ray[1],
                pose.pos_m[2] - depth * ray[2],
            ];
            prop_assert!(cam.project(&pose, q).is_none());
            prop_assert!(cam.view_margin(&pose, q) < 0.0);
        }

        #[test]
        fn rotation_is_orthonormal(cam in model_strategy(), pose in pose_strategy()) {
            // RᵀR = I and det R = +1 to 1e-14.
            let r = cam.rotation_inertial_from_camera(&pose);
            for i in 0..3 {
                for j in 0..3 {
                    let dot: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                    let want = if i == j { 1.0 } else { 0.0 };
                    prop_assert!((dot - want).abs() < 1e-14);
                }
            }
            let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
                - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
                + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
            prop_assert!((det - 1.0).abs() < 1e-14);
        }

        #[test]
        fn footprint_corners_project_to_image_corners(
            fov_x in 0.1..1.5f64,
            fov_y in 0.1..1.5f64,
            tilts in (-0.4..0.4f64, -0.4..0.4f64),
            gimbaled in any::<bool>(),
            pose in pose_strategy(),
        ) {
            let mount = if gimbaled {
                CameraMount::Gimbaled
            } else {
                CameraMount::Fixed { tilt_pitch_rad: tilts.0, tilt_roll_rad: tilts.1 }
            };
            let cam = CameraModel { mount, fov_x_rad: fov_x, fov_y_rad: fov_y };
            let fp = cam.ground_footprint(&pose);
            // Unbounded footprints are rejected (and too many rejections fail the test).
            prop_assume!(fp.is_some());
            let fp = fp.unwrap();
            let [tx, ty] = cam.tan_half_fov();
            let want = [[tx, ty], [-tx, ty], [-tx, -ty], [tx, -ty]];
            for (corner, w) in fp.iter().zip(want.iter()) {
                // Relative tolerance 1e-9: far-away corners of grazing rays lose digits
                // in the ground intersection.
                let [u, v] = cam.project(&pose, [corner[0], corner[1], 0.0]).unwrap();
                prop_assert!((u - w[0]).abs() <= 1e-9 * (1.0 + w[0].abs()), "u {} vs {}", u, w[0]);
                prop_assert!((v - w[1]).abs() <= 1e-9 * (1.0 + w[1].abs()), "v {} vs {}", v, w[1]);
            }
            // Counter-clockwise: positive shoelace area.
            let mut area2 = 0.0;
            for i in 0..4 {
                let (a, b) = (fp[i], fp[(i + 1) % 4]);
                area2 += a[0] * b[1] - b[0] * a[1];
            }
            prop_assert!(area2 > 0.0);
            // The boresight hits the ground inside the footprint and is in view.
            let b = cam.boresight_ground_point(&pose).unwrap();
            prop_assert!(cam.in_view(&pose, [b[0], b[1], 0.0]));
        }
    }
}
