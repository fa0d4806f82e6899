//! Teach mode: a scripted smooth trajectory flown with the teaching camera (intrinsics
//! A_d), recorded as a sequence of images p_d(t_k) whose last frame is p*; and the
//! desired signals ê_ωd, m̂_ed derived from it with their rates.
//!
//! Script: pose(t) = F* ∘ (φ(t), t(t)) (a displacement in F*'s own frame) with
//! φ(t) = s(τ) φ₀ + b(τ) φ₁, t(t) = s(τ) t₀ + b(τ) t₁, τ = t / T,
//! s(τ) = 1 − (10τ³ − 15τ⁴ + 6τ⁵) (from the start offset to F*, zero velocity and
//! acceleration at both ends) and b(τ) = sin²(πτ) (a wiggle). After T the pose is F*.
//!
//! Rates: central differences over neighbouring frames, one-sided at the two ends;
//! after the last frame the desired image is p* and the rates are zero.

use nalgebra::Vector3;
use rand::Rng;

use super::body::Pose;
use super::camera::PinholeCamera;
use super::control::{DesiredRates, ServoSettings, ViewTracker};
use super::homography::HomographyStatus;
use crate::SettingsError;
use crate::error::{non_negative, positive};

/// The scripted teach trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeachSettings {
    /// Duration T of the taught motion, s; 0 gives a single frame (regulation to F*)
    /// (default 6).
    pub duration_s: f64,
    /// Time between recorded frames, s (default 0.01).
    pub frame_dt_s: f64,
    /// Start rotation offset φ₀ from F*, in F*, rad (default (0.15, −0.1, 0.3)).
    pub start_rot_rad: [f64; 3],
    /// Start translation offset t₀ from F*, in F*, m (default (0.2, −0.1, −0.3)).
    pub start_offset_m: [f64; 3],
    /// Wiggle rotation amplitude φ₁, rad (default (0, 0.1, −0.1)).
    pub wiggle_rot_rad: [f64; 3],
    /// Wiggle translation amplitude t₁, m (default (−0.1, 0.1, 0)).
    pub wiggle_offset_m: [f64; 3],
}

impl Default for TeachSettings {
    fn default() -> Self {
        Self {
            duration_s: 6.0,
            frame_dt_s: 0.01,
            start_rot_rad: [0.15, -0.1, 0.3],
            start_offset_m: [0.2, -0.1, -0.3],
            wiggle_rot_rad: [0.0, 0.1, -0.1],
            wiggle_offset_m: [-0.1, 0.1, 0.0],
        }
    }
}

impl TeachSettings {
    /// Regulation only: a single frame at F*.
    pub const REGULATION: Self = Self {
        duration_s: 0.0,
        frame_dt_s: 0.01,
        start_rot_rad: [0.0; 3],
        start_offset_m: [0.0; 3],
        wiggle_rot_rad: [0.0; 3],
        wiggle_offset_m: [0.0; 3],
    };

    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        non_negative("duration_s", self.duration_s)?;
        positive("frame_dt_s", self.frame_dt_s)?;
        let all =
            [self.start_rot_rad, self.start_offset_m, self.wiggle_rot_rad, self.wiggle_offset_m];
        let names = ["start_rot_rad", "start_offset_m", "wiggle_rot_rad", "wiggle_offset_m"];
        for (v, name) in all.iter().zip(names) {
            if let Some(x) = v.iter().find(|x| !x.is_finite() || x.abs() > 10.0) {
                return Err(SettingsError::new(name, x, "components must be finite, |x| <= 10"));
            }
        }
        Ok(())
    }

    /// Number of recorded frames: round(T / Δt) + 1.
    #[must_use]
    pub fn frame_count(&self) -> usize {
        (self.duration_s / self.frame_dt_s).round() as usize + 1
    }

    /// The scripted pose at `t_s` for the reference pose `reference` (F*).
    #[must_use]
    pub fn pose_at(&self, t_s: f64, reference: &Pose) -> Pose {
        if self.duration_s <= 0.0 || t_s >= self.duration_s {
            return *reference;
        }
        let tau = (t_s / self.duration_s).max(0.0);
        let s = 1.0 - tau.powi(3) * (10.0 - 15.0 * tau + 6.0 * tau * tau);
        let b = (std::f64::consts::PI * tau).sin().powi(2);
        let phi = Vector3::from(self.start_rot_rad) * s + Vector3::from(self.wiggle_rot_rad) * b;
        let t = Vector3::from(self.start_offset_m) * s + Vector3::from(self.wiggle_offset_m) * b;
        reference.compose_local(&phi, &t)
    }
}

/// A feature was lost while teaching.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum TeachError {
    /// Point `index` was behind the teaching camera or outside its image in `frame`.
    #[error("feature {index} not visible in taught frame {frame}")]
    FeatureLost {
        /// Frame index.
        frame: usize,
        /// Feature index.
        index: usize,
    },
    /// The desired homography failed on `frame`.
    #[error("desired homography failed on frame {frame}: {status:?}")]
    Homography {
        /// Frame index.
        frame: usize,
        /// Why.
        status: HomographyStatus,
    },
}

/// The prerecorded video: p_d(t_k), k = 0..N−1, t_k = k Δt, and p* = p_d(t_{N−1}).
#[derive(Debug, Clone, PartialEq)]
pub struct TaughtSequence {
    /// Δt between frames, s.
    pub frame_dt_s: f64,
    /// Pixels of every frame.
    pub frames_px: Vec<Vec<[f64; 2]>>,
    /// True teaching-camera pose of every frame (ground truth, not for the controller).
    pub poses: Vec<Pose>,
}

impl TaughtSequence {
    /// The reference image p* (the last frame).
    #[must_use]
    pub fn reference_px(&self) -> &[[f64; 2]] {
        self.frames_px.last().map_or(&[], |f| f.as_slice())
    }

    /// Time of the last frame, s.
    #[must_use]
    pub fn end_s(&self) -> f64 {
        (self.frames_px.len().saturating_sub(1)) as f64 * self.frame_dt_s
    }

    /// Pixel rates dp_d/dt of every frame, px/s: central differences over neighbouring
    /// frames, one-sided at the two ends, zero for a single frame (the rule of the
    /// desired-signal rates, applied to the pixels).
    #[must_use]
    pub fn pixel_rates(&self) -> Vec<Vec<[f64; 2]>> {
        let f = &self.frames_px;
        let n = f.len();
        let dt = self.frame_dt_s;
        let diff = |a: &[[f64; 2]], b: &[[f64; 2]], h: f64| -> Vec<[f64; 2]> {
            a.iter().zip(b).map(|(a, b)| [(b[0] - a[0]) / h, (b[1] - a[1]) / h]).collect()
        };
        (0..n)
            .map(|k| match (k, n) {
                (_, 1) => vec![[0.0; 2]; f[0].len()],
                (0, _) => diff(&f[0], &f[1], dt),
                (k, n) if k == n - 1 => diff(&f[n - 2], &f[n - 1], dt),
                (k, _) => diff(&f[k - 1], &f[k + 1], 2.0 * dt),
            })
            .collect()
    }

    /// Where `t_s` falls in the sequence (the interpolation rule of
    /// [`DesiredTrack::sample`]).
    #[must_use]
    pub fn position(&self, t_s: f64) -> FramePosition {
        let last = self.frames_px.len().saturating_sub(1);
        let u = (t_s / self.frame_dt_s).max(0.0);
        // Snap to a frame within round-off, so that t = k Δt reads frame k exactly.
        let ur = u.round();
        let u = if (u - ur).abs() < 1e-9 { ur } else { u };
        if u > last as f64 {
            FramePosition::After
        } else if u == last as f64 {
            FramePosition::Last
        } else {
            let k = u.floor() as usize;
            FramePosition::Between { k, f: u - k as f64 }
        }
    }

    /// p_d(t) and dp_d/dt(t) for the rates `rates` of [`Self::pixel_rates`]: linear
    /// interpolation between frames; at the last frame its one-sided rate; after it p*
    /// and zero rates.
    #[must_use]
    pub fn sample_pixels(
        &self,
        rates: &[Vec<[f64; 2]>],
        t_s: f64,
    ) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let last = self.frames_px.len() - 1;
        let lerp = |a: &[[f64; 2]], b: &[[f64; 2]], f: f64| -> Vec<[f64; 2]> {
            a.iter()
                .zip(b)
                .map(|(a, b)| [a[0] * (1.0 - f) + b[0] * f, a[1] * (1.0 - f) + b[1] * f])
                .collect()
        };
        match self.position(t_s) {
            FramePosition::After => {
                (self.frames_px[last].clone(), vec![[0.0; 2]; self.frames_px[last].len()])
            }
            FramePosition::Last => (self.frames_px[last].clone(), rates[last].clone()),
            FramePosition::Between { k, f } => (
                lerp(&self.frames_px[k], &self.frames_px[k + 1], f),
                lerp(&rates[k], &rates[k + 1], f),
            ),
        }
    }
}

/// Where a time falls in a taught sequence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FramePosition {
    /// Between frame `k` and `k + 1`, at fraction `f` in [0, 1) (frame k exactly at 0).
    Between {
        /// Frame index.
        k: usize,
        /// Fraction of the way to frame k + 1.
        f: f64,
    },
    /// Exactly at the last frame.
    Last,
    /// After the last frame.
    After,
}

/// Flies the script with `camera` (intrinsics A_d, its noise drawn from `rng`) looking
/// at `points_w_m`, ending at `reference`.
pub fn teach<R: Rng + ?Sized>(
    script: &TeachSettings,
    reference: &Pose,
    camera: &PinholeCamera,
    points_w_m: &[Vector3<f64>],
    rng: &mut R,
) -> Result<TaughtSequence, TeachError> {
    let n = script.frame_count();
    let mut frames_px = Vec::with_capacity(n);
    let mut poses = Vec::with_capacity(n);
    for k in 0..n {
        let pose = script.pose_at(k as f64 * script.frame_dt_s, reference);
        let feats = camera.project(&pose.points_in_camera(points_w_m), rng);
        let mut px = Vec::with_capacity(feats.len());
        for (index, f) in feats.iter().enumerate() {
            match f.pixel_px {
                Some(p) if f.in_image => px.push(p),
                _ => return Err(TeachError::FeatureLost { frame: k, index }),
            }
        }
        frames_px.push(px);
        poses.push(pose);
    }
    Ok(TaughtSequence { frame_dt_s: script.frame_dt_s, frames_px, poses })
}

/// The desired signals at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct DesiredSample {
    /// p_d(t) (linear interpolation between frames; p* after the last).
    pub pixels_px: Vec<[f64; 2]>,
    /// Rates of ê_ωd and m̂_ed (interpolated; zero after the last frame).
    pub rates: DesiredRates,
}

/// ê_ωd(t_k), m̂_ed(t_k) of every frame and their finite-difference rates.
#[derive(Debug, Clone, PartialEq)]
pub struct DesiredTrack {
    sequence: TaughtSequence,
    /// ê_ωd of every frame, rad.
    pub e_wd: Vec<Vector3<f64>>,
    /// m̂_ed of every frame.
    pub m_ed: Vec<Vector3<f64>>,
    /// dê_ωd/dt of every frame, rad/s.
    pub de_wd_dt: Vec<Vector3<f64>>,
    /// dm̂_ed/dt of every frame.
    pub dm_ed_dt: Vec<Vector3<f64>>,
}

fn differences(x: &[Vector3<f64>], dt: f64) -> Vec<Vector3<f64>> {
    let n = x.len();
    (0..n)
        .map(|k| match (k, n) {
            (_, 1) => Vector3::zeros(),
            (0, _) => (x[1] - x[0]) / dt,
            (k, n) if k == n - 1 => (x[n - 1] - x[n - 2]) / dt,
            (k, _) => (x[k + 1] - x[k - 1]) / (2.0 * dt),
        })
        .collect()
}

impl DesiredTrack {
    /// Computes the desired signals with the controller's guesses (Â_d, Ẑ*_1, normal).
    pub fn new(sequence: TaughtSequence, settings: &ServoSettings) -> Result<Self, TeachError> {
        let mut tracker = ViewTracker::new(settings.a_d_hat, sequence.reference_px().to_vec());
        let mut e_wd = Vec::with_capacity(sequence.frames_px.len());
        let mut m_ed = Vec::with_capacity(sequence.frames_px.len());
        for (frame, px) in sequence.frames_px.iter().enumerate() {
            let s = tracker
                .update(px, settings)
                .map_err(|status| TeachError::Homography { frame, status })?;
            e_wd.push(s.e_w);
            m_ed.push(s.m_e);
        }
        let de_wd_dt = differences(&e_wd, sequence.frame_dt_s);
        let dm_ed_dt = differences(&m_ed, sequence.frame_dt_s);
        Ok(Self { sequence, e_wd, m_ed, de_wd_dt, dm_ed_dt })
    }

    /// The taught sequence.
    #[must_use]
    pub fn sequence(&self) -> &TaughtSequence {
        &self.sequence
    }

    /// The desired sample at `t_s`.
    #[must_use]
    pub fn sample(&self, t_s: f64) -> DesiredSample {
        let seq = &self.sequence;
        let last = seq.frames_px.len() - 1;
        let (k, f) = match seq.position(t_s) {
            FramePosition::Between { k, f } => (k, f),
            at_end => {
                let rates = if at_end == FramePosition::After {
                    DesiredRates::default()
                } else {
                    DesiredRates { de_wd_dt: self.de_wd_dt[last], dm_ed_dt: self.dm_ed_dt[last] }
                };
                return DesiredSample { pixels_px: seq.frames_px[last].clone(), rates };
            }
        };
        let lerp = |a: &Vector3<f64>, b: &Vector3<f64>| a * (1.0 - f) + b * f;
        let pixels_px = seq.frames_px[k]
            .iter()
            .zip(&seq.frames_px[k + 1])
            .map(|(a, b)| [a[0] * (1.0 - f) + b[0] * f, a[1] * (1.0 - f) + b[1] * f])
            .collect();
        DesiredSample {
            pixels_px,
            rates: DesiredRates {
                de_wd_dt: lerp(&self.de_wd_dt[k], &self.de_wd_dt[k + 1]),
                dm_ed_dt: lerp(&self.dm_ed_dt[k], &self.dm_ed_dt[k + 1]),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences are exact for a quadratic (tolerance 1e-12), one-sided at the
    /// ends (exact for the linear part: error = a Δt for x = a t²).
    #[test]
    fn differences_central_and_one_sided() {
        let dt = 0.1;
        let x: Vec<Vector3<f64>> =
            (0..5).map(|k| Vector3::new((k as f64 * dt).powi(2), k as f64 * dt, 1.0)).collect();
        let d = differences(&x, dt);
        for k in 1..4 {
            assert!((d[k] - Vector3::new(2.0 * k as f64 * dt, 1.0, 0.0)).norm() < 1e-12);
        }
        assert!((d[0] - Vector3::new(dt, 1.0, 0.0)).norm() < 1e-12);
        assert!((d[4] - Vector3::new(2.0 * 0.4 - dt, 1.0, 0.0)).norm() < 1e-12);
        assert_eq!(differences(&x[..1], dt), vec![Vector3::zeros()]);
    }

    /// Pixel rates: a sequence whose pixels move linearly in time (1 px per frame in u,
    /// −2 in v, Δt = 0.01 s) has rates (100, −200) px/s at every frame to 1e-9, also at
    /// the ends; samples interpolate between frames, read frame k at t = kΔt, and give p*
    /// with zero rates after the last frame.
    #[test]
    fn pixel_rates_and_samples() {
        let frames: Vec<Vec<[f64; 2]>> =
            (0..5).map(|k| vec![[10.0 + k as f64, 20.0 - 2.0 * k as f64]; 4]).collect();
        let seq = TaughtSequence { frame_dt_s: 0.01, frames_px: frames, poses: Vec::new() };
        let r = seq.pixel_rates();
        for fr in &r {
            assert!((fr[0][0] - 100.0).abs() < 1e-9 && (fr[3][1] + 200.0).abs() < 1e-9);
        }
        let (p, d) = seq.sample_pixels(&r, 0.025);
        assert!((p[1][0] - 12.5).abs() < 1e-12 && (d[1][0] - 100.0).abs() < 1e-9);
        let (p, _) = seq.sample_pixels(&r, 3.0 * 0.01);
        assert_eq!(p[0], [13.0, 14.0]);
        let (p, d) = seq.sample_pixels(&r, 0.04);
        assert_eq!((p[0], d[0][0] != 0.0), ([14.0, 12.0], true));
        let (p, d) = seq.sample_pixels(&r, 0.05);
        assert_eq!((p[0], d[0]), ([14.0, 12.0], [0.0, 0.0]));
        let single = TaughtSequence { frames_px: vec![vec![[1.0, 2.0]; 4]], ..seq };
        assert_eq!(single.pixel_rates(), vec![vec![[0.0; 2]; 4]]);
    }

    /// The script starts at the offset and ends exactly at F*; it is continuous.
    #[test]
    fn script_ends_at_reference() {
        let s = TeachSettings::default();
        let reference = Pose {
            world_from_camera: nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)),
            position_w_m: Vector3::new(0.0, 0.0, 1.5),
        };
        assert_eq!(s.pose_at(s.duration_s, &reference), reference);
        let start = s.pose_at(0.0, &reference);
        let want = reference
            .compose_local(&Vector3::from(s.start_rot_rad), &Vector3::from(s.start_offset_m));
        assert!((start.position_w_m - want.position_w_m).norm() < 1e-15);
        let (dr, dp) = s.pose_at(s.duration_s - 1e-6, &reference).error_to(&reference);
        assert!(dr < 1e-9 && dp < 1e-9);
        assert_eq!(s.frame_count(), 601);
    }
}
