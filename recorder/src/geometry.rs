//! The geometry the recorder writes into the log: rotations and quaternions, the vehicle
//! attitude, the camera mounting in Foxglove's optical convention, the tracking camera's
//! pinhole intrinsics derived from its field of view, projection through K and the ground
//! footprint.
//!
//! Frames (see [`uavtrack_flightlog`]): world z up, x east, y north; the vehicle (body) frame is
//! reached from world by pitch θ about world y, then roll φ about body x, so
//! `world_from_vehicle` = R_y(θ) R_x(φ) (yaw is zero). The models' camera frame C has the
//! boresight along −z, image right +x and image up +y
//! (`uavtrack_models::tracking::camera`); the logged camera frame is Foxglove's optical
//! frame O (+x right, +y down, +z forward), so
//! `C_from_O` = diag(1, −1, −1), a rotation by π about x.
//!
//! Tracking intrinsics: the models describe the camera by its full view angles only, so the
//! log fixes an image width ([`TrackingIntrinsics::DEFAULT_WIDTH_PX`] = 1280 px) and derives
//! a pinhole that maps the field of view exactly onto the image: c_x = W/2, f_x = c_x /
//! tan(fov_x/2); H = round(W · tan(fov_y/2) / tan(fov_x/2)) (at least 1), c_y = H/2, f_y =
//! c_y / tan(fov_y/2). A point is then in view (models: depth > 0, |u| ≤ tan(fov_x/2), |v| ≤
//! tan(fov_y/2)) exactly when its optical-frame z > 0 and its pixel lies in [0, W] × [0, H].

use uavtrack_flightlog::{Quaternion, Vector3};

/// A 3×3 matrix, row-major: `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// The identity.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// `C_from_O`: the optical frame's axes in the models' camera frame (rotation by π about x).
pub const MODEL_CAMERA_FROM_OPTICAL: Mat3 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

/// R_x(a).
#[must_use]
pub fn rot_x(a_rad: f64) -> Mat3 {
    let (s, c) = a_rad.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// R_y(a).
#[must_use]
pub fn rot_y(a_rad: f64) -> Mat3 {
    let (s, c) = a_rad.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// a · b.
#[must_use]
pub fn mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}

/// aᵀ.
#[must_use]
pub fn transpose(a: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[j][i];
        }
    }
    m
}

/// a · v.
#[must_use]
pub fn mat_vec(a: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

/// The unit quaternion of a rotation matrix (Shepperd's method), sign chosen so w ≥ 0.
#[must_use]
pub fn quaternion_of(m: &Mat3) -> Quaternion {
    let tr = m[0][0] + m[1][1] + m[2][2];
    let (w, x, y, z) = if tr > 0.0 {
        let s = 2.0 * (1.0 + tr).sqrt();
        (0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s)
    } else if m[0][0] > m[1][1] && m[0][0] > m[2][2] {
        let s = 2.0 * (1.0 + m[0][0] - m[1][1] - m[2][2]).sqrt();
        ((m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s)
    } else if m[1][1] > m[2][2] {
        let s = 2.0 * (1.0 + m[1][1] - m[0][0] - m[2][2]).sqrt();
        ((m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s)
    } else {
        let s = 2.0 * (1.0 + m[2][2] - m[0][0] - m[1][1]).sqrt();
        ((m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s)
    };
    let n = (w * w + x * x + y * y + z * z).sqrt();
    let sign = if w < 0.0 { -1.0 } else { 1.0 } / n;
    Quaternion { x: sign * x, y: sign * y, z: sign * z, w: sign * w }
}

/// The rotation matrix of a (not necessarily normalized) quaternion.
#[must_use]
pub fn rotation_of(q: &Quaternion) -> Mat3 {
    let n = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
    let (w, x, y, z) = (q.w / n, q.x / n, q.y / n, q.z / n);
    [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
    ]
}

/// `world_from_vehicle` = R_y(pitch) R_x(roll).
#[must_use]
pub fn world_from_vehicle(roll_rad: f64, pitch_rad: f64) -> Mat3 {
    mul(&rot_y(pitch_rad), &rot_x(roll_rad))
}

/// How the tracking camera sits on the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mount {
    /// On the gimbal: `vehicle_from_C` = R_x(gimbal_roll) R_y(gimbal_pitch), which with the
    /// multirotor's angles (−φ, −θ) undoes the attitude exactly (C = world axes).
    Gimbaled {
        /// Gimbal roll (the multirotor's `gimbal_roll_rad`), rad.
        gimbal_roll_rad: f64,
        /// Gimbal pitch (the multirotor's `gimbal_pitch_rad`), rad.
        gimbal_pitch_rad: f64,
    },
    /// Body-fixed: `vehicle_from_C` = R_y(tilt_pitch) R_x(tilt_roll) (the tracker's
    /// `camera_tilt_*` parameters).
    Fixed {
        /// Mounting pitch, rad.
        tilt_pitch_rad: f64,
        /// Mounting roll, rad.
        tilt_roll_rad: f64,
    },
}

impl Mount {
    /// `vehicle_from_O`: the optical frame's axes in the vehicle frame.
    #[must_use]
    pub fn vehicle_from_optical(&self) -> Mat3 {
        let vehicle_from_c = match *self {
            Mount::Gimbaled { gimbal_roll_rad, gimbal_pitch_rad } => {
                mul(&rot_x(gimbal_roll_rad), &rot_y(gimbal_pitch_rad))
            }
            Mount::Fixed { tilt_pitch_rad, tilt_roll_rad } => {
                mul(&rot_y(tilt_pitch_rad), &rot_x(tilt_roll_rad))
            }
        };
        mul(&vehicle_from_c, &MODEL_CAMERA_FROM_OPTICAL)
    }
}

/// Pinhole intrinsics of the tracking camera (no skew, no distortion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingIntrinsics {
    /// Image width, px.
    pub width_px: u32,
    /// Image height, px.
    pub height_px: u32,
    /// Focal length along x, px.
    pub fx_px: f64,
    /// Focal length along y, px.
    pub fy_px: f64,
    /// Principal point x, px.
    pub cx_px: f64,
    /// Principal point y, px.
    pub cy_px: f64,
}

impl TrackingIntrinsics {
    /// The image width the recorder uses, px.
    pub const DEFAULT_WIDTH_PX: u32 = 1280;

    /// The pinhole whose image spans exactly the full view angles (module docs). `None`
    /// unless 0 < fov < π for both axes and the width is positive.
    #[must_use]
    pub fn from_fov(fov_x_rad: f64, fov_y_rad: f64, width_px: u32) -> Option<Self> {
        let ok = |a: f64| a.is_finite() && a > 0.0 && a < std::f64::consts::PI;
        if !(ok(fov_x_rad) && ok(fov_y_rad)) || width_px == 0 {
            return None;
        }
        let (tx, ty) = ((0.5 * fov_x_rad).tan(), (0.5 * fov_y_rad).tan());
        let w = f64::from(width_px);
        let h = (w * ty / tx).round().clamp(1.0, f64::from(u32::MAX));
        let (cx, cy) = (0.5 * w, 0.5 * h);
        Some(Self {
            width_px,
            height_px: h as u32,
            fx_px: cx / tx,
            fy_px: cy / ty,
            cx_px: cx,
            cy_px: cy,
        })
    }

    /// K, row-major.
    #[must_use]
    pub fn k(&self) -> [f64; 9] {
        [self.fx_px, 0.0, self.cx_px, 0.0, self.fy_px, self.cy_px, 0.0, 0.0, 1.0]
    }

    /// Pixel of an optical-frame point; `None` unless z > 0.
    #[must_use]
    pub fn project(&self, p_optical: [f64; 3]) -> Option<[f64; 2]> {
        let [x, y, z] = p_optical;
        (z > 0.0).then(|| [self.cx_px + self.fx_px * x / z, self.cy_px + self.fy_px * y / z])
    }

    /// The optical-frame point is in front of the camera and projects into [0, W] × [0, H].
    #[must_use]
    pub fn in_view(&self, p_optical: [f64; 3]) -> bool {
        self.project(p_optical).is_some_and(|[u, v]| {
            (0.0..=f64::from(self.width_px)).contains(&u)
                && (0.0..=f64::from(self.height_px)).contains(&v)
        })
    }

    /// Image corners (top left, top right, bottom right, bottom left) as optical-frame
    /// directions (z = 1).
    #[must_use]
    pub fn corner_rays(&self) -> [[f64; 3]; 4] {
        let (w, h) = (f64::from(self.width_px), f64::from(self.height_px));
        [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
            .map(|[u, v]| [(u - self.cx_px) / self.fx_px, (v - self.cy_px) / self.fy_px, 1.0])
    }
}

/// A camera placed in the world: `world_from_optical` and its origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedCamera {
    /// Rotation world ← optical.
    pub world_from_optical: Mat3,
    /// Camera origin in world, m.
    pub origin_m: [f64; 3],
}

impl PlacedCamera {
    /// The world point in the optical frame.
    #[must_use]
    pub fn to_optical(&self, p_world: [f64; 3]) -> [f64; 3] {
        let d = [
            p_world[0] - self.origin_m[0],
            p_world[1] - self.origin_m[1],
            p_world[2] - self.origin_m[2],
        ];
        mat_vec(&transpose(&self.world_from_optical), d)
    }

    /// Where the optical-frame ray `dir` hits the ground z = 0; `None` unless the camera is
    /// above the ground and the ray points down.
    #[must_use]
    pub fn ray_on_ground(&self, dir_optical: [f64; 3]) -> Option<[f64; 3]> {
        let r = mat_vec(&self.world_from_optical, dir_optical);
        let h = self.origin_m[2];
        if !(h > 0.0 && r[2] < 0.0) {
            return None;
        }
        let s = -h / r[2];
        Some([self.origin_m[0] + s * r[0], self.origin_m[1] + s * r[1], 0.0])
    }

    /// The image corners projected onto z = 0 (module docs); `None` if any corner ray misses
    /// the ground.
    #[must_use]
    pub fn ground_footprint(&self, k: &TrackingIntrinsics) -> Option<[[f64; 3]; 4]> {
        let [a, b, c, d] = k.corner_rays();
        Some([
            self.ray_on_ground(a)?,
            self.ray_on_ground(b)?,
            self.ray_on_ground(c)?,
            self.ray_on_ground(d)?,
        ])
    }
}

/// A `foxglove.Vector3` of an array.
#[must_use]
pub fn vector3(v: [f64; 3]) -> Vector3 {
    Vector3 { x: v[0], y: v[1], z: v[2] }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Mat3, b: &Mat3, tol: f64) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() <= tol))
    }

    #[test]
    fn quaternion_round_trips_rotations_of_every_branch() {
        for (r, p) in [(0.0, 0.0), (0.3, -0.2), (3.0, 0.1), (0.1, 3.0), (-2.9, 2.8), (1.6, -1.5)] {
            for m in [world_from_vehicle(r, p), mul(&world_from_vehicle(r, p), &rot_x(3.1))] {
                let q = quaternion_of(&m);
                assert!(q.w >= 0.0);
                assert!(close(&rotation_of(&q), &m, 1e-12), "{r} {p}");
            }
        }
    }

    #[test]
    fn gimbal_angles_cancel_the_attitude() {
        let (r, p) = (0.25, -0.4);
        let m = Mount::Gimbaled { gimbal_roll_rad: -r, gimbal_pitch_rad: -p };
        let w = mul(&world_from_vehicle(r, p), &m.vehicle_from_optical());
        assert!(close(&w, &MODEL_CAMERA_FROM_OPTICAL, 1e-15));
    }

    #[test]
    fn intrinsics_span_the_field_of_view() {
        let k = TrackingIntrinsics::from_fov(1.0, 0.7, 1280).unwrap();
        assert_eq!(k.width_px, 1280);
        let h = (1280.0 * 0.35f64.tan() / 0.5f64.tan()).round() as u32;
        assert_eq!(k.height_px, h);
        let [u, _] = k.project([0.5f64.tan(), 0.0, 1.0]).unwrap();
        assert!((u - 1280.0).abs() < 1e-9);
        let [_, v] = k.project([0.0, -(0.35f64.tan()), 1.0]).unwrap();
        assert!(v.abs() < 1e-9);
        assert!(TrackingIntrinsics::from_fov(0.0, 1.0, 1280).is_none());
        assert!(TrackingIntrinsics::from_fov(1.0, 1.0, 0).is_none());
    }

    #[test]
    fn nadir_footprint_is_centered_under_the_camera() {
        let k = TrackingIntrinsics::from_fov(1.0, 1.0, 1000).unwrap();
        let cam = PlacedCamera {
            world_from_optical: MODEL_CAMERA_FROM_OPTICAL,
            origin_m: [3.0, 4.0, 10.0],
        };
        let f = cam.ground_footprint(&k).unwrap();
        let half = 10.0 * 0.5f64.tan();
        // Top left of the image: image up is north, so top left is west-north.
        assert!((f[0][0] - (3.0 - half)).abs() < 1e-9 && (f[0][1] - (4.0 + half)).abs() < 1e-9);
        assert!((f[2][0] - (3.0 + half)).abs() < 1e-9 && (f[2][1] - (4.0 - half)).abs() < 1e-9);
        let below = PlacedCamera { origin_m: [0.0, 0.0, -1.0], ..cam };
        assert!(below.ground_footprint(&k).is_none());
    }
}
