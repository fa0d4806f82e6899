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

/// The state of the measurement model: the index of the next sample time (the noise and
/// dropout generator is the caller's).
impl crate::state::SaveState for MeasurementModel {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.u64(self.next_k);
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        self.next_k = r.u64("measurement next sample")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::TargetKind;
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn target(id: u32, x: f64, valid: bool) -> TargetTruth {
        TargetTruth { id, kind: TargetKind::Walk, pos_m: [x, -x], vel_m_s: [0.0; 2], valid }
    }

    #[test]
    fn samples_at_k_over_rate_only_valid_targets() {
        // Called every 0.01 s for 10 s at 5 Hz: batches at k/5, k = 0..=50, stamped
        // exactly k/5 even though n · 0.01 is not; exact positions with σ = 0.
        let mut m = MeasurementModel::new(MeasurementSettings::default()).unwrap();
        let truth = [target(1, 1.0, true), target(2, 2.0, false), target(3, 3.0, true)];
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut out = Vec::new();
        let mut stamps = Vec::new();
        for n in 0..=1000 {
            let t = n as f64 * 0.01;
            if m.measure(t, &truth, &mut rng, &mut out) {
                assert_eq!(out.len(), 2);
                assert_eq!((out[0].id, out[1].id), (1, 3));
                assert_eq!(out[1].pos_m, [3.0, -3.0]);
                stamps.push(out[0].t_s);
            } else {
                assert!(out.is_empty());
            }
        }
        let want: Vec<f64> = (0..=50).map(|k| k as f64 / 5.0).collect();
        assert_eq!(stamps, want);
        assert_eq!(m.next_sample_s(), 51.0 / 5.0);
        m.reset();
        assert_eq!(m.next_sample_s(), 0.0);
    }

    #[test]
    fn off_grid_calls_get_one_batch_per_sample_interval() {
        // Calls every 0.37 s at 5 Hz (period 0.2 s): each call after a sample time
        // emits one batch stamped with its own time; skipped sample times are dropped.
        let mut m = MeasurementModel::new(MeasurementSettings::default()).unwrap();
        let truth = [target(1, 0.0, true)];
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut out = Vec::new();
        let mut n_batches = 0;
        for n in 0..100 {
            let t = n as f64 * 0.37;
            if m.measure(t, &truth, &mut rng, &mut out) {
                n_batches += 1;
                assert_eq!(out[0].t_s, t);
            }
        }
        // Every call crosses at least one sample time (0.37 > 0.2).
        assert_eq!(n_batches, 100);
        assert!(!m.measure(36.63 + 0.01, &truth, &mut rng, &mut out));
    }

    #[test]
    fn noise_statistics_match_sigma() {
        // σ = 0.5 m, 40 000 samples per axis: the sample std has relative standard error
        // 1/√(2n) ≈ 0.35 %, so 5 % is a > 10σ bound; the mean is within 4σ/√n.
        let s = MeasurementSettings { noise_sigma_m: 0.5, ..Default::default() };
        let mut m = MeasurementModel::new(s).unwrap();
        let truth = [target(9, 10.0, true)];
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut out = Vec::new();
        let (mut ex, mut ey) = (Vec::new(), Vec::new());
        for k in 0..40_000u32 {
            assert!(m.measure(f64::from(k) / 5.0, &truth, &mut rng, &mut out));
            ex.push(out[0].pos_m[0] - 10.0);
            ey.push(out[0].pos_m[1] + 10.0);
        }
        for e in [ex, ey] {
            let n = e.len() as f64;
            let mean = e.iter().sum::<f64>() / n;
            let sd = (e.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            assert!((sd - 0.5).abs() < 0.05 * 0.5, "sd {sd}");
            assert!(mean.abs() < 4.0 * 0.5 / n.sqrt(), "mean {mean}");
        }
    }

    #[test]
    fn dropouts_are_independent_with_the_given_probability() {
        // p = 0.3, 10 targets × 5000 samples: the fraction has std 0.002; bound 0.01.
        // Both extremes: p = 1 drops everything (batches are still reported).
        let s = MeasurementSettings { dropout_prob: 0.3, ..Default::default() };
        let mut m = MeasurementModel::new(s).unwrap();
        let truth: Vec<TargetTruth> = (0..10).map(|i| target(i, 0.0, true)).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut out = Vec::new();
        let mut kept = 0usize;
        let mut per_target = [0usize; 10];
        for k in 0..5000u32 {
            assert!(m.measure(f64::from(k) * 0.2, &truth, &mut rng, &mut out));
            kept += out.len();
            for x in &out {
                per_target[x.id as usize] += 1;
            }
        }
        let dropped = 1.0 - kept as f64 / 50_000.0;
        assert!((dropped - 0.3).abs() < 0.01, "dropped {dropped}");
        // Each target separately (std 0.0065): within 0.04.
        for c in per_target {
            assert!((c as f64 / 5000.0 - 0.7).abs() < 0.04);
        }
        let s = MeasurementSettings { dropout_prob: 1.0, ..Default::default() };
        let mut m = MeasurementModel::new(s).unwrap();
        assert!(m.measure(0.0, &truth, &mut rng, &mut out));
        assert!(out.is_empty());
    }

    #[test]
    fn validate_names_the_field() {
        let bad = |s: MeasurementSettings| MeasurementModel::new(s).unwrap_err().field;
        let d = MeasurementSettings::default();
        assert_eq!(bad(MeasurementSettings { rate_hz: 0.0, ..d }), "rate_hz");
        assert_eq!(bad(MeasurementSettings { rate_hz: f64::INFINITY, ..d }), "rate_hz");
        assert_eq!(bad(MeasurementSettings { noise_sigma_m: -0.1, ..d }), "noise_sigma_m");
        assert_eq!(bad(MeasurementSettings { dropout_prob: 1.5, ..d }), "dropout_prob");
        assert!(d.validate().is_ok());
    }
}
