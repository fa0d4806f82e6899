//! Rigid transforms, quaternions and the pinhole camera used to recompute in-view.
//!
//! Transforms are named `a_from_b`: `p_a = R · p_b + t`, the Foxglove `FrameTransform`
//! convention (parent = a, child = b).

use crate::format::{CameraCalibration, Pose, Quaternion};

/// A 3-vector.
pub type V3 = [f64; 3];
/// A 3×3 matrix, row-major.
pub type M3 = [[f64; 3]; 3];

/// Identity matrix.
pub const I3: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Matrix product.
#[must_use]
pub fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    c
}

/// Matrix times vector.
#[must_use]
pub fn mul_v(a: &M3, v: &V3) -> V3 {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

/// Transposed matrix times vector.
#[must_use]
pub fn mul_tv(a: &M3, v: &V3) -> V3 {
    [
        a[0][0] * v[0] + a[1][0] * v[1] + a[2][0] * v[2],
        a[0][1] * v[0] + a[1][1] * v[1] + a[2][1] * v[2],
        a[0][2] * v[0] + a[1][2] * v[1] + a[2][2] * v[2],
    ]
}

/// Unit quaternion (w, x, y, z); a zero or non-finite input gives the identity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quat {
    /// Scalar part.
    pub w: f64,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

impl Quat {
    /// Identity.
    pub const IDENTITY: Self = Self { w: 1.0, x: 0.0, y: 0.0, z: 0.0 };

    /// Normalized quaternion of a Foxglove quaternion.
    #[must_use]
    pub fn of(q: &Quaternion) -> Self {
        Self { w: q.w, x: q.x, y: q.y, z: q.z }.normalized()
    }

    /// Normalized (identity when degenerate).
    #[must_use]
    pub fn normalized(self) -> Self {
        let n = (self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z).sqrt();
        if n.is_finite() && n > 1e-12 {
            Self { w: self.w / n, x: self.x / n, y: self.y / n, z: self.z / n }
        } else {
            Self::IDENTITY
        }
    }

    /// Rotation matrix.
    #[must_use]
    pub fn matrix(&self) -> M3 {
        let Self { w, x, y, z } = *self;
        [
            [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
            [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
            [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
        ]
    }

    /// Spherical linear interpolation from `self` (s = 0) to `b` (s = 1), shortest arc.
    #[must_use]
    pub fn slerp(&self, b: &Self, s: f64) -> Self {
        let mut d = self.w * b.w + self.x * b.x + self.y * b.y + self.z * b.z;
        let mut b = *b;
        if d < 0.0 {
            d = -d;
            b = Self { w: -b.w, x: -b.x, y: -b.y, z: -b.z };
        }
        let (ka, kb) = if d > 0.9995 {
            (1.0 - s, s)
        } else {
            let th = d.clamp(-1.0, 1.0).acos();
            let st = th.sin();
            (((1.0 - s) * th).sin() / st, (s * th).sin() / st)
        };
        Self {
            w: ka * self.w + kb * b.w,
            x: ka * self.x + kb * b.x,
            y: ka * self.y + kb * b.y,
            z: ka * self.z + kb * b.z,
        }
        .normalized()
    }
}

/// A rigid transform `a_from_b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rigid {
    /// Rotation (columns: b's axes in a).
    pub r: M3,
    /// b's origin in a.
    pub t: V3,
}

impl Rigid {
    /// Identity.
    pub const IDENTITY: Self = Self { r: I3, t: [0.0; 3] };

    /// From a Foxglove pose (the pose of b in a).
    #[must_use]
    pub fn of_pose(p: &Pose) -> Self {
        Self { r: Quat::of(&p.orientation).matrix(), t: [p.position.x, p.position.y, p.position.z] }
    }

    /// `self ∘ other` (a_from_b · b_from_c = a_from_c).
    #[must_use]
    pub fn then(&self, other: &Self) -> Self {
        let rt = mul_v(&self.r, &other.t);
        Self {
            r: mul(&self.r, &other.r),
            t: [rt[0] + self.t[0], rt[1] + self.t[1], rt[2] + self.t[2]],
        }
    }

    /// A point of a expressed in b.
    #[must_use]
    pub fn inverse_apply(&self, p_a: &V3) -> V3 {
        mul_tv(&self.r, &[p_a[0] - self.t[0], p_a[1] - self.t[1], p_a[2] - self.t[2]])
    }
}

/// A pose sample that can be interpolated: position + quaternion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseSample {
    /// Position.
    pub p: V3,
    /// Orientation.
    pub q: Quat,
}

impl PoseSample {
    /// Linear position, slerp orientation.
    #[must_use]
    pub fn interpolate(&self, b: &Self, s: f64) -> Self {
        Self {
            p: [
                self.p[0] + s * (b.p[0] - self.p[0]),
                self.p[1] + s * (b.p[1] - self.p[1]),
                self.p[2] + s * (b.p[2] - self.p[2]),
            ],
            q: self.q.slerp(&b.q, s),
        }
    }

    /// As a transform.
    #[must_use]
    pub fn rigid(&self) -> Rigid {
        Rigid { r: self.q.matrix(), t: self.p }
    }
}

/// Frame convention of the world and body frames of a log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FrameConvention {
    /// World x east, y north, z up; body x forward, y left, z up (the project's).
    #[default]
    Enu,
    /// World x north, y east, z down; body x forward, y right, z down (PX4, aerospace).
    Ned,
}

/// World ENU from world NED (a symmetric permutation with a sign).
const ENU_FROM_NED: M3 = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];
/// Body FRD from body FLU (= FLU from FRD).
const FRD_FROM_FLU: M3 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

impl FrameConvention {
    /// The pose of the body in the world, converted to world ENU / body FLU.
    #[must_use]
    pub fn world_from_body(&self, r: Rigid) -> Rigid {
        match self {
            Self::Enu => r,
            Self::Ned => Rigid {
                r: mul(&mul(&ENU_FROM_NED, &r.r), &FRD_FROM_FLU),
                t: mul_v(&ENU_FROM_NED, &r.t),
            },
        }
    }

    /// A child of the body (e.g. the camera), converted from body FRD to body FLU.
    #[must_use]
    pub fn body_from_child(&self, r: Rigid) -> Rigid {
        match self {
            Self::Enu => r,
            Self::Ned => Rigid { r: mul(&FRD_FROM_FLU, &r.r), t: mul_v(&FRD_FROM_FLU, &r.t) },
        }
    }

    /// A world point converted to world ENU.
    #[must_use]
    pub fn world_point(&self, p: V3) -> V3 {
        match self {
            Self::Enu => p,
            Self::Ned => mul_v(&ENU_FROM_NED, &p),
        }
    }
}

/// The camera's optical frame in the body (FLU) frame for a body-fixed, downward camera:
/// optical z = body −z (down), image right (x) = body x (forward), image down (y) = body −y.
pub const BODY_FROM_CAMERA_DOWN: M3 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

/// Pinhole intrinsics with an image size (no distortion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pinhole {
    /// Focal length along u, px.
    pub fx: f64,
    /// Focal length along v, px.
    pub fy: f64,
    /// Skew, px.
    pub skew: f64,
    /// Principal point u, px.
    pub cx: f64,
    /// Principal point v, px.
    pub cy: f64,
    /// Image width, px.
    pub width: f64,
    /// Image height, px.
    pub height: f64,
}

impl Pinhole {
    /// From a `CameraCalibration` (`K` row-major).
    ///
    /// # Errors
    /// `K` is not 9 finite numbers with positive focal lengths, or the size is zero.
    pub fn of_calibration(c: &CameraCalibration) -> Result<Self, String> {
        if c.K.len() != 9 || c.K.iter().any(|v| !v.is_finite()) {
            return Err(format!("K must be 9 finite numbers, got {:?}", c.K));
        }
        let p = Self {
            fx: c.K[0],
            skew: c.K[1],
            cx: c.K[2],
            fy: c.K[4],
            cy: c.K[5],
            width: f64::from(c.width),
            height: f64::from(c.height),
        };
        if p.fx <= 0.0 || p.fy <= 0.0 || c.width == 0 || c.height == 0 {
            return Err(format!(
                "focal lengths and image size must be positive (fx {}, fy {}, {}×{})",
                p.fx, p.fy, c.width, c.height
            ));
        }
        Ok(p)
    }

    /// A camera of the given full fields of view (rad) on a 1000-px-wide image, principal
    /// point at the center.
    #[must_use]
    pub fn of_fov(fov_x_rad: f64, fov_y_rad: f64) -> Self {
        let width = 1000.0;
        let fx = width / 2.0 / (fov_x_rad / 2.0).tan();
        let height = (width * (fov_y_rad / 2.0).tan() / (fov_x_rad / 2.0).tan()).round();
        let fy = height / 2.0 / (fov_y_rad / 2.0).tan();
        Self { fx, fy, skew: 0.0, cx: width / 2.0, cy: height / 2.0, width, height }
    }

    /// Pixel of a point in the camera frame (`None` when z ≤ 0).
    #[must_use]
    pub fn project(&self, p_cam: &V3) -> Option<[f64; 2]> {
        if p_cam[2].is_nan() || p_cam[2] <= 0.0 {
            return None;
        }
        let (x, y) = (p_cam[0] / p_cam[2], p_cam[1] / p_cam[2]);
        Some([self.fx * x + self.skew * y + self.cx, self.fy * y + self.cy])
    }

    /// In-view rule: z > 0 and the pixel inside the image shrunk by `margin_px` on every side.
    #[must_use]
    pub fn in_view(&self, p_cam: &V3, margin_px: f64) -> bool {
        self.project(p_cam).is_some_and(|[u, v]| {
            u >= margin_px
                && u <= self.width - margin_px
                && v >= margin_px
                && v <= self.height - margin_px
        })
    }

    /// Tangents of the half fields of view (left + right, top + bottom) of the image shrunk by
    /// the margin, for a camera without skew.
    #[must_use]
    pub fn tan_fov_spans(&self, margin_px: f64) -> [f64; 2] {
        [
            ((self.width - 2.0 * margin_px) / self.fx).max(0.0),
            ((self.height - 2.0 * margin_px) / self.fy).max(0.0),
        ]
    }

    /// Ray direction (camera frame, z = 1) through a pixel.
    #[must_use]
    pub fn ray(&self, u: f64, v: f64) -> V3 {
        let y = (v - self.cy) / self.fy;
        let x = (u - self.cx - self.skew * y) / self.fx;
        [x, y, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_matrix_rotates_x_to_y_for_a_quarter_turn_about_z() {
        let h = std::f64::consts::FRAC_PI_4;
        let q = Quat { w: h.cos(), x: 0.0, y: 0.0, z: h.sin() };
        let v = mul_v(&q.matrix(), &[1.0, 0.0, 0.0]);
        assert!((v[0]).abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
        let half = Quat::IDENTITY.slerp(&q, 0.5);
        let v = mul_v(&half.matrix(), &[1.0, 0.0, 0.0]);
        assert!((v[0] - v[1]).abs() < 1e-12);
    }

    #[test]
    fn ned_level_vehicle_has_a_camera_looking_down() {
        let conv = FrameConvention::Ned;
        let world_from_body = conv.world_from_body(Rigid { r: I3, t: [1.0, 2.0, -10.0] });
        assert_eq!(world_from_body.t, [2.0, 1.0, 10.0]);
        // Body x = north in NED at zero attitude: world y.
        let x = mul_v(&world_from_body.r, &[1.0, 0.0, 0.0]);
        assert_eq!(x, [0.0, 1.0, 0.0]);
        let cam = world_from_body.then(&Rigid { r: BODY_FROM_CAMERA_DOWN, t: [0.0; 3] });
        assert_eq!(mul_v(&cam.r, &[0.0, 0.0, 1.0]), [0.0, 0.0, -1.0]);
    }
}
