//! The measurement model: what the controller is told about the targets.
//!
//! Sample times are t_k = k / rate_hz, k = 0, 1, 2, … (integer counter, no float
//! accumulation). [`MeasurementModel::measure`] is called with the truth at the
//! caller's time t; when t has reached the next t_k (within 1e-9 s), it emits one
//! measurement per valid target that does not drop out, stamped t_k when |t − t_k| ≤
//! 1e-9 s and t otherwise (a caller whose time grid skips t_k gets the truth of its
//! own time). Sample times the caller jumped over are skipped, not caught up.
//!
//! Per valid target and sample: dropout with probability `dropout_prob` (one uniform
//! draw, only when `dropout_prob > 0`), else position + N(0, σ²) per axis (two normal
//! draws, only when σ > 0). Same generator state and inputs → same output.

use super::TargetTruth;
use crate::SettingsError;
use rand::Rng;
use rand_distr::StandardNormal;

/// Slack on the sample time comparisons, s.
const TIME_SLACK_S: f64 = 1e-9;

/// Settings of [`MeasurementModel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasurementSettings {
    /// Measurement rate, Hz (default 5).
    pub rate_hz: f64,
    /// Standard deviation of the position noise per axis, m (default 0: exact positions,
    /// the paper's zero-measurement-noise assumption).
    pub noise_sigma_m: f64,
    /// Probability that a target's measurement is missing at a sample (default 0).
    pub dropout_prob: f64,
}

impl Default for MeasurementSettings {
    fn default() -> Self {
        Self { rate_hz: 5.0, noise_sigma_m: 0.0, dropout_prob: 0.0 }
    }
}

impl MeasurementSettings {
    /// Checks every field: rate in (0, 1e6], σ ≥ 0, dropout in [0, 1].
    pub fn validate(&self) -> Result<(), SettingsError> {
        crate::error::positive("rate_hz", self.rate_hz)?;
        if self.rate_hz > 1e6 {
            return Err(SettingsError::new("rate_hz", self.rate_hz, "must be <= 1e6"));
        }
        crate::error::non_negative("noise_sigma_m", self.noise_sigma_m)?;
        crate::error::in_range("dropout_prob", self.dropout_prob, 0.0, 1.0)
    }
}

/// One position measurement of one target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Target id.
    pub id: u32,
    /// Time of the measurement, s.
    pub t_s: f64,
    /// Measured position on the ground, m.
    pub pos_m: [f64; 2],
}

/// Samples truth at a fixed rate with noise and dropouts (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasurementModel {
    settings: MeasurementSettings,
    /// Index k of the next sample time k / rate.
    next_k: u64,
}

impl MeasurementModel {
    /// A model for `settings`; the first sample is at t = 0.
    pub fn new(settings: MeasurementSettings) -> Result<Self, SettingsError> {
        settings.validate()?;
        Ok(Self { settings, next_k: 0 })
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &MeasurementSettings {
        &self.settings
    }

    /// Time of the next sample, s.
    #[must_use]
    pub fn next_sample_s(&self) -> f64 {
        self.next_k as f64 / self.settings.rate_hz
    }

    /// Starts again at k = 0.
    pub fn reset(&mut self) {
        self.next_k = 0;
    }

    /// Clears `out`, then, if `t_s` has reached the next sample time, fills it with the
    /// measurements of the valid targets in `truth` (the truth at `t_s`) and returns
    /// true; returns false (and leaves `out` empty) between sample times.
    pub fn measure<R: Rng>(
        &mut self,
        t_s: f64,
        truth: &[TargetTruth],
        rng: &mut R,
        out: &mut Vec<Measurement>,
    ) -> bool {
        out.clear();
        let rate = self.settings.rate_hz;
        if !(t_s.is_finite() && t_s + TIME_SLACK_S >= self.next_sample_s()) {
            return false;
        }
        // Latest sample index with k / rate ≤ t + slack.
        let k = ((t_s + TIME_SLACK_S) * rate).floor().max(self.next_k as f64) as u64;
        let t_k = k as f64 / rate;
        let stamp_s = if (t_s - t_k).abs() <= TIME_SLACK_S { t_k } else { t_s };
        self.next_k = k + 1;
        let (sigma, p) = (self.settings.noise_sigma_m, self.settings.dropout_prob);
        for target in truth.iter().filter(|t| t.valid) {
            if p > 0.0 && rng.random::<f64>() < p {
                continue;
            }
            let mut pos_m = target.pos_m;
            if sigma > 0.0 {
                pos_m[0] += sigma * rng.sample::<f64, _>(StandardNormal);
                pos_m[1] += sigma * rng.sample::<f64, _>(StandardNormal);
            }
            out.push(Measurement { id: target.id, t_s: stamp_s, pos_m });
        }
        true
    }
}
