//! The camera plant: a 6-DOF rigid body driven by velocity commands in its own frame.
//!
//! Pose: `world_from_camera` R (columns are the camera axes in the world frame) and
//! the camera origin `position_w_m` p. Kinematics ṗ = R v, Ṙ = R [ω]× with (v, ω) in
//! the camera frame. A constant twist held for h is integrated exactly:
//! R⁺ = R exp(ω h), p⁺ = p + R J(ω h) v h (J the SO(3) left Jacobian). An optional
//! first-order lag τ makes the actual twist ν follow the command, ν̇ = (ν_c − ν)/τ;
//! the step is then split into `lag_substeps` pieces, each with ν updated exactly by
//! ν ← ν_c + (ν − ν_c) e^(−h/τ) at its midpoint.

use nalgebra::{Matrix3, Vector3};

use super::rotation::{exp_so3, left_jacobian};
use crate::SettingsError;
use crate::error::non_negative;

/// A camera pose in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Rotation world ← camera.
    pub world_from_camera: Matrix3<f64>,
    /// Camera origin in the world frame, m.
    pub position_w_m: Vector3<f64>,
}

impl Pose {
    /// World points expressed in the camera frame: m̄ = Rᵀ (P − p).
    #[must_use]
    pub fn points_in_camera(&self, points_w_m: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
        points_w_m
            .iter()
            .map(|p| self.world_from_camera.transpose() * (p - self.position_w_m))
            .collect()
    }

    /// This pose moved by a displacement expressed in its own frame: rotation
    /// exp(φ) and translation t (R⁺ = R exp(φ), p⁺ = p + R t).
    #[must_use]
    pub fn compose_local(&self, phi: &Vector3<f64>, t_m: &Vector3<f64>) -> Self {
        Self {
            world_from_camera: self.world_from_camera * exp_so3(phi),
            position_w_m: self.position_w_m + self.world_from_camera * t_m,
        }
    }

    /// Rotation angle between two poses, rad, and distance between origins, m.
    #[must_use]
    pub fn error_to(&self, other: &Self) -> (f64, f64) {
        let dr = self.world_from_camera.transpose() * other.world_from_camera;
        (super::rotation::rotation_angle(&dr), (self.position_w_m - other.position_w_m).norm())
    }
}

/// Settings of the camera body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySettings {
    /// Time constant of the first-order velocity lag, s; 0 = ideal tracking (default 0).
    pub lag_time_constant_s: f64,
    /// Sub-steps per step when the lag is on (default 10).
    pub lag_substeps: usize,
}

impl Default for BodySettings {
    fn default() -> Self {
        Self { lag_time_constant_s: 0.0, lag_substeps: 10 }
    }
}

impl BodySettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        non_negative("lag_time_constant_s", self.lag_time_constant_s)?;
        if self.lag_substeps == 0 {
            return Err(SettingsError::new("lag_substeps", 0, "must be >= 1"));
        }
        Ok(())
    }
}

/// The camera body: pose plus the actual twist (for the lag).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraBody {
    /// Settings.
    pub settings: BodySettings,
    /// Current pose.
    pub pose: Pose,
    /// Actual linear velocity in the camera frame, m/s.
    pub v_mps: Vector3<f64>,
    /// Actual angular velocity in the camera frame, rad/s.
    pub w_radps: Vector3<f64>,
}

impl CameraBody {
    /// A body at rest at `pose`.
    pub fn new(settings: BodySettings, pose: Pose) -> Result<Self, SettingsError> {
        settings.validate()?;
        Ok(Self { settings, pose, v_mps: Vector3::zeros(), w_radps: Vector3::zeros() })
    }

    /// Advances by `dt_s` under the command (v_c, ω_c) held constant. Non-finite
    /// commands are treated as zero.
    pub fn advance(&mut self, v_c: &Vector3<f64>, w_c: &Vector3<f64>, dt_s: f64) {
        let finite = v_c.iter().chain(w_c.iter()).all(|x| x.is_finite());
        let (v_c, w_c) = if finite { (*v_c, *w_c) } else { (Vector3::zeros(), Vector3::zeros()) };
        let tau = self.settings.lag_time_constant_s;
        if tau <= 0.0 {
            self.v_mps = v_c;
            self.w_radps = w_c;
            self.move_by(dt_s);
            return;
        }
        let n = self.settings.lag_substeps;
        let h = dt_s / n as f64;
        for _ in 0..n {
            // Twist at the sub-step midpoint, then the twist at its end.
            let mid = (-0.5 * h / tau).exp();
            let (v0, w0) = (self.v_mps, self.w_radps);
            self.v_mps = v_c + (v0 - v_c) * mid;
            self.w_radps = w_c + (w0 - w_c) * mid;
            self.move_by(h);
            let end = (-h / tau).exp();
            self.v_mps = v_c + (v0 - v_c) * end;
            self.w_radps = w_c + (w0 - w_c) * end;
        }
    }

    fn move_by(&mut self, h: f64) {
        let phi = self.w_radps * h;
        let r = self.pose.world_from_camera;
        self.pose.position_w_m += r * (left_jacobian(&phi) * self.v_mps * h);
        self.pose.world_from_camera = r * exp_so3(&phi);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant twist in one step equals 1000 small steps: tolerance 1e-6 (the small
    /// steps are first-order accurate per step but exact for a constant twist too).
    #[test]
    fn exact_twist_integration() {
        let pose = Pose {
            world_from_camera: exp_so3(&Vector3::new(0.2, -0.1, 0.3)),
            position_w_m: Vector3::new(1.0, 2.0, 3.0),
        };
        let v = Vector3::new(0.3, -0.2, 0.5);
        let w = Vector3::new(0.4, 0.1, -0.7);
        let mut one = CameraBody::new(BodySettings::default(), pose).unwrap();
        one.advance(&v, &w, 2.0);
        let mut many = CameraBody::new(BodySettings::default(), pose).unwrap();
        for _ in 0..1000 {
            many.advance(&v, &w, 0.002);
        }
        assert!((one.pose.position_w_m - many.pose.position_w_m).norm() < 1e-9);
        assert!((one.pose.world_from_camera - many.pose.world_from_camera).norm() < 1e-9);
        // A screw motion: pure rotation about the camera z with v = 0 keeps the origin.
        let mut spin = CameraBody::new(BodySettings::default(), pose).unwrap();
        spin.advance(&Vector3::zeros(), &Vector3::new(0.0, 0.0, 1.0), 1.0);
        assert!((spin.pose.position_w_m - pose.position_w_m).norm() < 1e-15);
    }

    /// With a lag τ = 0.1 s, a step command of 1 m/s along x reaches
    /// 1 − e^(−1) of it after τ (tolerance 1e-12) and travels
    /// t − τ (1 − e^(−t/τ)) (tolerance 1e-4 m, the midpoint rule over 10 sub-steps).
    #[test]
    fn first_order_lag() {
        let s = BodySettings { lag_time_constant_s: 0.1, lag_substeps: 10 };
        let pose = Pose { world_from_camera: Matrix3::identity(), position_w_m: Vector3::zeros() };
        let mut b = CameraBody::new(s, pose).unwrap();
        for _ in 0..10 {
            b.advance(&Vector3::x(), &Vector3::zeros(), 0.01);
        }
        assert!((b.v_mps.x - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
        let want = 0.1 - 0.1 * (1.0 - (-1.0f64).exp());
        assert!((b.pose.position_w_m.x - want).abs() < 1e-4, "{}", b.pose.position_w_m.x);
    }
}
