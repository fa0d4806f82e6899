//! The closed loop: teach (fly the script with the teaching camera, record the video),
//! then servo (the live camera body starts near the first taught pose and is driven by
//! the controller). Time is t = n · dt, never accumulated.
//!
//! Each control tick: render the target through the live camera (true A, noise from
//! the seeded generator), sample the desired signals at t, run the controller, record,
//! then advance the body by dt with the command held.

use nalgebra::{Matrix3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::body::{BodySettings, CameraBody, Pose};
use super::camera::PinholeCamera;
use super::control::{ServoController, ServoSettings, ServoStatus};
use super::teach::{DesiredTrack, TeachError, TeachSettings, teach};
use crate::SettingsError;
use crate::error::positive;

/// The observed target and the reference pose F*.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Coplanar target points in the world frame, m; point 0 is "point 1" (`docs/servo.md` §1).
    pub points_w_m: Vec<Vector3<f64>>,
    /// The reference pose F* (end of the taught trajectory).
    pub reference: Pose,
}

impl Default for Scene {
    /// Four points on the ground plane z = 0 (no three collinear) and F* 1.5 m above
    /// them looking straight down (camera z = −world z, camera x = world x).
    fn default() -> Self {
        Self {
            points_w_m: vec![
                Vector3::new(-0.2, 0.15, 0.0),
                Vector3::new(0.25, 0.2, 0.0),
                Vector3::new(0.2, -0.22, 0.0),
                Vector3::new(-0.22, -0.18, 0.0),
            ],
            reference: Pose {
                world_from_camera: Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)),
                position_w_m: Vector3::new(0.0, 0.0, 1.5),
            },
        }
    }
}

/// Settings of a closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoopSettings {
    /// Control period, s (default 0.01).
    pub dt_s: f64,
    /// Duration of the servo phase, s (default 15).
    pub duration_s: f64,
    /// Controller settings (default [`ServoSettings::default`]).
    pub servo: ServoSettings,
    /// Live camera with the true A (default [`PinholeCamera::default`]).
    pub live_camera: PinholeCamera,
    /// Teaching camera with the true A_d (default [`PinholeCamera::default`]).
    pub teach_camera: PinholeCamera,
    /// Teach script (default [`TeachSettings::REGULATION`]).
    pub teach: TeachSettings,
    /// Camera body (default ideal velocity tracking).
    pub body: BodySettings,
    /// Initial rotation offset of the live camera from the first taught pose, in its
    /// frame, rad (default (0.1, −0.15, 0.3)).
    pub initial_rot_rad: [f64; 3],
    /// Initial translation offset of the live camera from the first taught pose, in its
    /// frame, m (default (0.1, 0.05, −0.2)).
    pub initial_offset_m: [f64; 3],
    /// Seed of the pixel-noise generator (default 1).
    pub seed: u64,
}

impl Default for ClosedLoopSettings {
    fn default() -> Self {
        Self {
            dt_s: 0.01,
            duration_s: 15.0,
            servo: ServoSettings::default(),
            live_camera: PinholeCamera::default(),
            teach_camera: PinholeCamera::default(),
            teach: TeachSettings::REGULATION,
            body: BodySettings::default(),
            initial_rot_rad: [0.1, -0.15, 0.3],
            initial_offset_m: [0.1, 0.05, -0.2],
            seed: 1,
        }
    }
}

impl ClosedLoopSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("dt_s", self.dt_s)?;
        positive("duration_s", self.duration_s)?;
        self.servo.validate()?;
        self.live_camera.validate()?;
        self.teach_camera.validate()?;
        self.teach.validate()?;
        self.body.validate()
    }
}

/// Why a run could not be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// Invalid settings.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// Teaching failed.
    #[error(transparent)]
    Teach(#[from] TeachError),
}

/// One recorded control tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRecord {
    /// Time, s.
    pub t_s: f64,
    /// ‖ê_v‖.
    pub e_v_norm: f64,
    /// ‖ẽ_ωn‖, rad.
    pub e_wn_norm: f64,
    /// Euclidean rotation error between F and the true F_d(t), rad.
    pub rot_err_rad: f64,
    /// Euclidean position error between F and the true F_d(t), m.
    pub pos_err_m: f64,
    /// Controller status.
    pub status: ServoStatus,
    /// Commanded linear speed ‖v_c‖, m/s.
    pub v_c_norm_mps: f64,
    /// Commanded angular speed ‖ω_c‖, rad/s.
    pub w_c_norm_radps: f64,
}

/// Result of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoopResult {
    /// Every control tick.
    pub records: Vec<StepRecord>,
    /// Time at which the taught motion ends (the desired pose is F* after it), s.
    pub teach_end_s: f64,
    /// Final live pose.
    pub final_pose: Pose,
}

/// Runs teach then servo.
pub fn run(settings: &ClosedLoopSettings, scene: &Scene) -> Result<ClosedLoopResult, SimError> {
    settings.validate()?;
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let seq = teach(
        &settings.teach,
        &scene.reference,
        &settings.teach_camera,
        &scene.points_w_m,
        &mut rng,
    )?;
    let teach_end_s = seq.end_s();
    let track = DesiredTrack::new(seq, &settings.servo)?;
    let mut ctrl = ServoController::new(settings.servo, track.sequence().reference_px().to_vec())?;
    let start = settings.teach.pose_at(0.0, &scene.reference).compose_local(
        &Vector3::from(settings.initial_rot_rad),
        &Vector3::from(settings.initial_offset_m),
    );
    let mut body = CameraBody::new(settings.body, start)?;
    let n = (settings.duration_s / settings.dt_s).round() as usize;
    let mut records = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = k as f64 * settings.dt_s;
        let feats =
            settings.live_camera.project(&body.pose.points_in_camera(&scene.points_w_m), &mut rng);
        let desired = track.sample(t);
        let out = ctrl.step(t, &feats, &desired.pixels_px, &desired.rates);
        let (rot_err_rad, pos_err_m) =
            body.pose.error_to(&settings.teach.pose_at(t, &scene.reference));
        records.push(StepRecord {
            t_s: t,
            e_v_norm: out.diagnostics.e_v.norm(),
            e_wn_norm: out.diagnostics.e_wn.norm(),
            rot_err_rad,
            pos_err_m,
            status: out.status,
            v_c_norm_mps: out.v_c_mps.norm(),
            w_c_norm_radps: out.w_c_radps.norm(),
        });
        body.advance(&out.v_c_mps, &out.w_c_radps, settings.dt_s);
    }
    Ok(ClosedLoopResult { records, teach_end_s, final_pose: body.pose })
}

/// Least-squares decay rate k of ln e(t) = a − k t over the samples with `t_from ≤ t`
/// and `floor < e < ceiling`; `None` with fewer than 3 such samples.
#[must_use]
pub fn fit_decay_rate(t: &[f64], e: &[f64], t_from: f64, floor: f64, ceiling: f64) -> Option<f64> {
    let pts: Vec<(f64, f64)> = t
        .iter()
        .zip(e)
        .filter(|(t, e)| **t >= t_from && **e > floor && **e < ceiling)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    Some(-sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fit recovers k = 0.7 from an exact exponential to 1e-12, ignoring samples
    /// outside the window.
    #[test]
    fn fit_recovers_rate() {
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 0.1).collect();
        let e: Vec<f64> =
            t.iter().map(|t| 3.0 * (-0.7 * t).exp() + if *t > 8.0 { 1.0 } else { 0.0 }).collect();
        let k = fit_decay_rate(&t, &e, 0.0, 1e-6, 0.5).unwrap();
        assert!((k - 0.7).abs() < 1e-12, "{k}");
        assert_eq!(fit_decay_rate(&t, &e, 20.0, 0.0, 1.0), None);
    }

    /// Settings validation names the field.
    #[test]
    fn settings_validate() {
        assert!(ClosedLoopSettings::default().validate().is_ok());
        let bad = ClosedLoopSettings { dt_s: -1.0, ..ClosedLoopSettings::default() };
        assert_eq!(bad.validate().unwrap_err().field, "dt_s");
    }
}
