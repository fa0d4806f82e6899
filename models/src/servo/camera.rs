//! Pinhole camera: intrinsics A, projection of camera-frame points to pixels, optional
//! Gaussian pixel noise, image bounds.
//!
//! Camera frame (this module only): z is the optical axis (forward), x image right,
//! y image down. A point m̄ = (X, Y, Z) with Z > 0 has normalized coordinates
//! m = (X/Z, Y/Z, 1) and pixels p = A m with
//! A = [[f_x, s, c_x], [0, f_y, c_y], [0, 0, 1]].

use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::SettingsError;
use crate::error::{non_negative, positive};

/// Intrinsic calibration of a pinhole camera, all in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    /// Focal length along x, px (default 800).
    pub fx_px: f64,
    /// Focal length along y, px (default 800).
    pub fy_px: f64,
    /// Skew, px (default 0).
    pub skew_px: f64,
    /// Principal point x, px (default 320).
    pub cx_px: f64,
    /// Principal point y, px (default 240).
    pub cy_px: f64,
}

impl Default for Intrinsics {
    fn default() -> Self {
        Self { fx_px: 800.0, fy_px: 800.0, skew_px: 0.0, cx_px: 320.0, cy_px: 240.0 }
    }
}

impl Intrinsics {
    /// Checks every field (focal lengths > 0, the rest finite).
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("fx_px", self.fx_px)?;
        positive("fy_px", self.fy_px)?;
        for (name, v) in [("skew_px", self.skew_px), ("cx_px", self.cx_px), ("cy_px", self.cy_px)] {
            if !v.is_finite() {
                return Err(SettingsError::new(name, v, "must be finite"));
            }
        }
        Ok(())
    }

    /// The matrix A.
    #[must_use]
    #[rustfmt::skip]
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.fx_px, self.skew_px, self.cx_px,
            0.0, self.fy_px, self.cy_px,
            0.0, 0.0, 1.0,
        )
    }

    /// A⁻¹ in closed form (upper triangular).
    #[must_use]
    #[rustfmt::skip]
    pub fn inverse(&self) -> Matrix3<f64> {
        let (fx, fy, s, cx, cy) = (self.fx_px, self.fy_px, self.skew_px, self.cx_px, self.cy_px);
        Matrix3::new(
            1.0 / fx, -s / (fx * fy), (s * cy - cx * fy) / (fx * fy),
            0.0, 1.0 / fy, -cy / fy,
            0.0, 0.0, 1.0,
        )
    }

    /// Normalized coordinates m = A⁻¹ p (unit last component).
    #[must_use]
    pub fn normalize(&self, p: &[f64; 2]) -> Vector3<f64> {
        let y = (p[1] - self.cy_px) / self.fy_px;
        let x = (p[0] - self.cx_px - self.skew_px * y) / self.fx_px;
        Vector3::new(x, y, 1.0)
    }

    /// Pixels p = A m of normalized coordinates (m_x, m_y, 1).
    #[must_use]
    pub fn pixel(&self, m: &Vector3<f64>) -> [f64; 2] {
        [self.fx_px * m.x + self.skew_px * m.y + self.cx_px, self.fy_px * m.y + self.cy_px]
    }
}

/// One rendered feature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feature {
    /// Pixel coordinates (with noise); `None` when the point is not in front of the
    /// camera (Z ≤ `min_depth_m`), so there is nothing meaningful to project.
    pub pixel_px: Option<[f64; 2]>,
    /// True when the pixel lies inside the image rectangle [0, width] × [0, height].
    pub in_image: bool,
}

/// A pinhole camera with image bounds and optional pixel noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PinholeCamera {
    /// Intrinsic calibration (default [`Intrinsics::default`]).
    pub intrinsics: Intrinsics,
    /// Image width, px (default 640).
    pub width_px: f64,
    /// Image height, px (default 480).
    pub height_px: f64,
    /// Standard deviation of the Gaussian noise added to each pixel coordinate, px
    /// (default 0).
    pub noise_std_px: f64,
    /// Points with Z at or below this depth are "behind the camera", m (default 1e-6).
    pub min_depth_m: f64,
}

impl Default for PinholeCamera {
    fn default() -> Self {
        Self {
            intrinsics: Intrinsics::default(),
            width_px: 640.0,
            height_px: 480.0,
            noise_std_px: 0.0,
            min_depth_m: 1e-6,
        }
    }
}

impl PinholeCamera {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        self.intrinsics.validate()?;
        positive("width_px", self.width_px)?;
        positive("height_px", self.height_px)?;
        non_negative("noise_std_px", self.noise_std_px)?;
        non_negative("min_depth_m", self.min_depth_m)
    }

    /// Renders camera-frame points `points_c_m` to pixels. Noise is drawn from `rng`
    /// only when `noise_std_px > 0` (two normal draws per point in front of the camera).
    pub fn project<R: Rng + ?Sized>(
        &self,
        points_c_m: &[Vector3<f64>],
        rng: &mut R,
    ) -> Vec<Feature> {
        points_c_m
            .iter()
            .map(|pt| {
                let mut noise = [0.0; 2];
                if self.noise_std_px > 0.0 && self.in_front(pt) {
                    let nx: f64 = StandardNormal.sample(rng);
                    let ny: f64 = StandardNormal.sample(rng);
                    noise = [self.noise_std_px * nx, self.noise_std_px * ny];
                }
                self.render(pt, noise)
            })
            .collect()
    }

    /// Noise-free projection, without a generator.
    #[must_use]
    pub fn project_exact(&self, points_c_m: &[Vector3<f64>]) -> Vec<Feature> {
        points_c_m.iter().map(|pt| self.render(pt, [0.0; 2])).collect()
    }

    fn in_front(&self, pt: &Vector3<f64>) -> bool {
        pt.z > self.min_depth_m && pt.iter().all(|v| v.is_finite())
    }

    fn render(&self, pt: &Vector3<f64>, noise_px: [f64; 2]) -> Feature {
        if !self.in_front(pt) {
            return Feature { pixel_px: None, in_image: false };
        }
        let mut p = self.intrinsics.pixel(&(pt / pt.z));
        p[0] += noise_px[0];
        p[1] += noise_px[1];
        let in_image =
            (0.0..=self.width_px).contains(&p[0]) && (0.0..=self.height_px).contains(&p[1]);
        Feature { pixel_px: Some(p), in_image }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn odd() -> Intrinsics {
        Intrinsics { fx_px: 750.0, fy_px: 820.0, skew_px: 3.0, cx_px: 300.0, cy_px: 250.0 }
    }

    /// A⁻¹ A = I to 1e-15 relative; normalize inverts pixel to 1e-12.
    #[test]
    fn inverse_and_round_trip() {
        let k = odd();
        assert!((k.inverse() * k.matrix() - Matrix3::identity()).norm() < 1e-15);
        let m = Vector3::new(0.12, -0.3, 1.0);
        assert!((k.normalize(&k.pixel(&m)) - m).norm() < 1e-12);
    }

    /// Known answer: (0.1, −0.2, 2) with f = 800, c = (320, 240) → (360, 160) exactly;
    /// a point behind is None; out-of-bounds flagged.
    #[test]
    fn projection_bounds_and_behind() {
        let cam = PinholeCamera::default();
        let f = cam.project_exact(&[
            Vector3::new(0.1, -0.2, 2.0),
            Vector3::new(0.0, 0.0, -1.0),
            Vector3::new(5.0, 0.0, 1.0),
        ]);
        assert_eq!(f[0].pixel_px, Some([360.0, 160.0]));
        assert!(f[0].in_image);
        assert_eq!(f[1], Feature { pixel_px: None, in_image: false });
        assert!(f[2].pixel_px.is_some() && !f[2].in_image);
    }

    /// Noise: the sample standard deviation of 4000 draws is within 5 % of σ = 0.5 px.
    #[test]
    fn noise_has_requested_sigma() {
        let cam = PinholeCamera { noise_std_px: 0.5, ..PinholeCamera::default() };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let pts = vec![Vector3::new(0.0, 0.0, 1.0); 2000];
        let f = cam.project(&pts, &mut rng);
        let d: Vec<f64> = f
            .iter()
            .flat_map(|x| {
                let p = x.pixel_px.unwrap();
                [p[0] - 320.0, p[1] - 240.0]
            })
            .collect();
        let var = d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64;
        assert!((var.sqrt() / 0.5 - 1.0).abs() < 0.05, "σ = {}", var.sqrt());
    }
}
