//! Frames and shared ground geometry: the leaf module every other module may use and
//! that uses none of them.
//!
//! **Frames.** The inertial frame I is flat-Earth, **z up**, x east, y north. The body
//! frame B is reached from I by pitch θ about J_I, then roll φ about I_B; yaw is zero:
//! `inertial_from_body` = R_y(θ) R_x(φ), whose columns are the body axes I_B, J_B, K_B
//! expressed in I. Matrices are row-major `m[row][col]`; angles in radians.
//!
//! **Ground geometry** (flat ground z = 0), computed here once for the whole crate:
//!
//! - [`ground_point`]: where a ray from a point above the ground meets it (the
//!   camera's boresight and footprint corners, `tracking::camera`);
//! - [`nadir_boresight_offset`]: paper Eqs. 6–7 in closed form, the ground offset of the
//!   boresight of a body-fixed nadir camera (along −K_B) from the point below the
//!   vehicle: (−z tan θ, z tan φ / cos θ). The plant reports the footprint center with
//!   it (`tracking::plant::fixed_camera_footprint_center`, an FMU output) and the
//!   tracker inverts it to place the vehicle so the boresight lands on a point;
//! - [`nadir_half_extent_m`] and [`nadir_altitude_m`]: a nadir camera of full view angle
//!   α at height z sees the ground within z tan(α/2) of the point below it, so seeing
//!   a half-extent s takes z = s / tan(α/2) (the reference generator, rejection and the
//!   closed-loop scores).
//!
//! The servo module (`servo/`) keeps its own camera frame (z optical axis, y image down)
//! and its SO(3) code on nalgebra types; it shares nothing with this module.

/// A 3×3 matrix, row-major: `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// The identity matrix.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Rotation by `a` about x: R_x(a).
#[must_use]
pub fn rot_x(a_rad: f64) -> Mat3 {
    let (s, c) = a_rad.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// Rotation by `a` about y: R_y(a).
#[must_use]
pub fn rot_y(a_rad: f64) -> Mat3 {
    let (s, c) = a_rad.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// The product a·b.
#[must_use]
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}

/// The product a·v.
#[must_use]
pub fn mat_vec(a: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

/// The product aᵀ·v.
#[must_use]
pub fn mat_t_vec(a: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        a[0][0] * v[0] + a[1][0] * v[1] + a[2][0] * v[2],
        a[0][1] * v[0] + a[1][1] * v[1] + a[2][1] * v[2],
        a[0][2] * v[0] + a[1][2] * v[1] + a[2][2] * v[2],
    ]
}

/// Body axes (I_B, J_B, K_B) expressed in I for roll φ and pitch θ (yaw zero): the
/// columns of R_y(θ) R_x(φ), written out.
#[must_use]
pub fn body_axes(roll_rad: f64, pitch_rad: f64) -> [[f64; 3]; 3] {
    let (sp, cp) = roll_rad.sin_cos();
    let (st, ct) = pitch_rad.sin_cos();
    [[ct, 0.0, -st], [st * sp, cp, ct * sp], [st * cp, -sp, ct * cp]]
}

/// `inertial_from_body` = R_y(θ) R_x(φ): its columns are I_B, J_B, K_B in I (the axes
/// of [`body_axes`]).
#[must_use]
pub fn inertial_from_body(roll_rad: f64, pitch_rad: f64) -> Mat3 {
    let [ib, jb, kb] = body_axes(roll_rad, pitch_rad);
    [[ib[0], jb[0], kb[0]], [ib[1], jb[1], kb[1]], [ib[2], jb[2], kb[2]]]
}

/// Ground point (z = 0) of the ray from `origin_m` along `dir` (any length); `None`
/// unless the origin is above the ground and the ray points downward.
#[must_use]
pub fn ground_point(origin_m: [f64; 3], dir: [f64; 3]) -> Option<[f64; 2]> {
    let h = origin_m[2];
    if !(h > 0.0 && dir[2] < 0.0) {
        return None;
    }
    let s = -h / dir[2];
    Some([origin_m[0] + s * dir[0], origin_m[1] + s * dir[1]])
}

/// Paper Eqs. 6–7: the ground offset, east and north, of the point hit by the optical
/// axis of a nadir-pointing body-fixed camera (along −K_B) at height `z_m` from the
/// point straight below the vehicle: (−z tan θ, z tan φ / cos θ). The exact closed
/// form of [`ground_point`] along −K_B (the camera looks toward −x when pitched
/// positive).
#[must_use]
pub fn nadir_boresight_offset(z_m: f64, roll_rad: f64, pitch_rad: f64) -> [f64; 2] {
    [-(z_m * pitch_rad.tan()), z_m * roll_rad.tan() / pitch_rad.cos()]
}

/// Ground point hit by the optical axis of a nadir-pointing body-fixed camera at
/// `pos_m`: the position plus [`nadir_boresight_offset`] (paper Eqs. 6–7,
/// x_cam = x − z tan θ, y_cam = y + z tan φ / cos θ).
#[must_use]
pub fn nadir_boresight_ground_point(pos_m: [f64; 3], roll_rad: f64, pitch_rad: f64) -> [f64; 2] {
    let [dx, dy] = nadir_boresight_offset(pos_m[2], roll_rad, pitch_rad);
    [pos_m[0] + dx, pos_m[1] + dy]
}

/// Half-extent of the ground seen by a nadir camera of full view angle `fov_rad` from
/// height `z_m`, measured from the point below it along that image axis: z tan(α/2), m.
#[must_use]
pub fn nadir_half_extent_m(z_m: f64, fov_rad: f64) -> f64 {
    z_m * (fov_rad / 2.0).tan()
}

/// Height at which a nadir camera of full view angle `fov_rad` sees the ground out to
/// `half_extent_m` from the point below it: s / tan(α/2), m (the inverse of
/// [`nadir_half_extent_m`]).
#[must_use]
pub fn nadir_altitude_m(half_extent_m: f64, fov_rad: f64) -> f64 {
    half_extent_m / (fov_rad / 2.0).tan()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    #[test]
    fn body_axes_are_orthonormal_and_match_the_spec() {
        let [ib, jb, kb] = body_axes(0.3, -0.2);
        for (a, b) in [(ib, jb), (jb, kb), (ib, kb)] {
            assert!(dot(a, b).abs() < 1e-15);
        }
        for a in [ib, jb, kb] {
            assert_relative_eq!(dot(a, a), 1.0, epsilon = 1e-15);
        }
        // K_B = (sθ cφ, −sφ, cθ cφ).
        assert_relative_eq!(kb[0], (-0.2f64).sin() * 0.3f64.cos(), epsilon = 1e-15);
        assert_relative_eq!(kb[1], -(0.3f64).sin(), epsilon = 1e-15);
    }

    #[test]
    fn inertial_from_body_is_ry_times_rx() {
        // R_y(θ) R_x(φ) multiplied out equals the matrix of body axes; 1e-15.
        let (roll, pitch) = (0.25, -0.4);
        let want = mat_mul(&rot_y(pitch), &rot_x(roll));
        let got = inertial_from_body(roll, pitch);
        for i in 0..3 {
            for j in 0..3 {
                assert_relative_eq!(got[i][j], want[i][j], epsilon = 1e-15);
            }
        }
        // Transpose-times-vector undoes the rotation (1e-15).
        let v = [1.0, -2.0, 3.0];
        let back = mat_t_vec(&got, mat_vec(&got, v));
        for k in 0..3 {
            assert_relative_eq!(back[k], v[k], epsilon = 1e-14);
        }
    }

    #[test]
    fn ground_point_hand_cases() {
        // From (1, 2, 10) along (1, 0, −1): 10 m east of the origin's foot.
        assert_eq!(ground_point([1.0, 2.0, 10.0], [1.0, 0.0, -1.0]), Some([11.0, 2.0]));
        // Straight down: the foot itself.
        assert_eq!(ground_point([3.0, -4.0, 7.0], [0.0, 0.0, -2.0]), Some([3.0, -4.0]));
        // Level or upward rays, or an origin at or below the ground, miss.
        assert_eq!(ground_point([0.0, 0.0, 10.0], [1.0, 0.0, 0.0]), None);
        assert_eq!(ground_point([0.0, 0.0, 10.0], [0.0, 0.0, 1.0]), None);
        assert_eq!(ground_point([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]), None);
    }

    #[test]
    fn the_closed_form_footprint_is_the_ray_along_minus_kb() {
        // Eqs. 6–7 equal the ground point of the ray along −K_B to 1e-12 m.
        for (roll, pitch) in [(0.0, 0.0), (0.0, 0.2), (0.15, 0.2), (-0.3, -0.1), (0.4, 0.45)] {
            let pos = [5.0, -3.0, 20.0];
            let [_, _, kb] = body_axes(roll, pitch);
            let ray = ground_point(pos, [-kb[0], -kb[1], -kb[2]]).unwrap();
            let closed = nadir_boresight_ground_point(pos, roll, pitch);
            assert_relative_eq!(closed[0], ray[0], epsilon = 1e-12);
            assert_relative_eq!(closed[1], ray[1], epsilon = 1e-12);
        }
        // θ = 0.2 alone: x − z tan θ, y unchanged (exact).
        let p = nadir_boresight_ground_point([4.0, -7.0, 25.0], 0.0, 0.2);
        assert_eq!(p, [4.0 - 25.0 * 0.2f64.tan(), -7.0]);
    }

    #[test]
    fn nadir_extent_and_altitude_are_inverse() {
        // 60° at 20 m: 20 tan 30° = 11.547 m; and back (1e-15 relative).
        let fov = 60f64.to_radians();
        let s = nadir_half_extent_m(20.0, fov);
        assert_relative_eq!(s, 20.0 / 3f64.sqrt(), max_relative = 1e-15);
        assert_relative_eq!(nadir_altitude_m(s, fov), 20.0, max_relative = 1e-15);
        // 90°: the half-extent equals the height.
        assert_relative_eq!(nadir_altitude_m(15.0, std::f64::consts::FRAC_PI_2), 15.0);
    }
}
