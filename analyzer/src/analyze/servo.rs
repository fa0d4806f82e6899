//! Homography servo convergence, accumulated one message at a time.
//!
//! Rules (also in `docs/analyzer.md`):
//! - Rates: least squares of ln‖e‖ against t over the *decay window*: from the first servo
//!   state sample at or after `from_s` up to and including the first sample whose norm is at
//!   most `fit_floor_fraction` (default 1 %) of the initial norm, or the last sample. Samples
//!   with a zero or non-finite norm are left out. `rate_per_s` = −slope, with R².
//! - Gains: k_v, k_ω from the servo state messages (the last non-zero value), else from the
//!   servo calibration message.
//! - Settling time to x %: time from the first sample to the first sample after which the norm
//!   stays ≤ x % of the initial norm (`null` if the last sample is above).
//! - Pixel RMS per features message: sqrt(mean over features of the squared pixel distance
//!   between current and desired pixels).
//! - Converged: both final norms ≤ `final_to_initial_max` (default 5 %) of their initial norms
//!   (a zero initial norm counts as converged), and, when features are logged and the live and
//!   teaching cameras are the same (A = A_d, from `/servo/calibration`), the final pixel RMS ≤
//!   `pixel_rms_final_max_px` (default 2 px). With A ≠ A_d the camera-independent servo drives
//!   the normalized errors to zero, not the pixel differences between two different cameras,
//!   so the pixel criterion does not apply (`pixel_criterion_applied` is false).
//! - Samples in which the servo reports a negative status (no command computed yet, e.g. the
//!   t = 0 snapshot before its first step) are skipped.

use super::input::{ServoFeaturesIn, ServoStateIn};
use super::report::{AxisReport, ConvergedThresholds, ServoReport};
use super::stats::{Decimated, LineFit, Quantiles};

/// Options of the servo part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoOptions {
    /// Score from this time on, s since the log start.
    pub from_s: f64,
    /// End of the decay window as a fraction of the initial norm.
    pub fit_floor_fraction: f64,
    /// Verdict thresholds.
    pub thresholds: ConvergedThresholds,
}

impl Default for ServoOptions {
    fn default() -> Self {
        Self {
            from_s: 0.0,
            fit_floor_fraction: 0.01,
            thresholds: ConvergedThresholds {
                final_to_initial_max: 0.05,
                pixel_rms_final_max_px: 2.0,
            },
        }
    }
}

#[derive(Debug, Default, Clone)]
struct NormAcc {
    t0: Option<f64>,
    e0: Option<f64>,
    last: Option<(f64, f64)>,
    fit: LineFit,
    fitting: bool,
    below5: Option<f64>,
    below1: Option<f64>,
    gain: Option<f64>,
}

impl NormAcc {
    fn add(&mut self, t: f64, e: f64, floor: f64) {
        if !e.is_finite() {
            return;
        }
        if self.t0.is_none() {
            self.t0 = Some(t);
            self.e0 = Some(e);
            self.fitting = true;
        }
        let e0 = self.e0.unwrap_or(e);
        if self.fitting && e > 0.0 {
            self.fit.push(t, e.ln());
            if e <= floor * e0 {
                self.fitting = false;
            }
        }
        for (thr, slot) in [(0.05, &mut self.below5), (0.01, &mut self.below1)] {
            if e <= thr * e0 {
                slot.get_or_insert(t);
            } else {
                *slot = None;
            }
        }
        self.last = Some((t, e));
    }

    fn report(&self) -> AxisReport {
        let fit = self.fit.fit();
        let rate = fit.map(|(b, _, _)| -b);
        AxisReport {
            rate_per_s: rate,
            gain_per_s: self.gain,
            rate_to_gain: match (rate, self.gain) {
                (Some(r), Some(g)) if g != 0.0 => Some(r / g),
                _ => None,
            },
            r_squared: fit.map(|(_, _, r2)| r2),
            fit_window_s: self.fit.span.map(|(a, b)| [a, b]),
            fit_samples: self.fit.count(),
            initial_norm: self.e0,
            final_norm: self.last.map(|l| l.1),
            settling_time_5pct_s: self.below5.zip(self.t0).map(|(b, t0)| b - t0),
            settling_time_1pct_s: self.below1.zip(self.t0).map(|(b, t0)| b - t0),
        }
    }

    fn converged(&self, max_ratio: f64) -> bool {
        match (self.e0, self.last) {
            (Some(e0), Some((_, e))) => e0 == 0.0 || e <= max_ratio * e0,
            _ => false,
        }
    }
}

/// Plot data of the servo part: (t s, ‖ê_v‖, ‖ẽ_ω‖ rad) and (t s, pixel RMS px).
#[derive(Debug, Clone)]
pub struct ServoPlotData {
    /// Error norms.
    pub norms: Decimated<(f64, f64, f64)>,
    /// Pixel RMS.
    pub pixels: Decimated<(f64, f64)>,
    /// Fitted (rate, intercept) of ln‖ê_v‖ and ln‖ẽ_ω‖.
    pub fits: [Option<(f64, f64)>; 2],
}

/// The servo accumulator.
#[derive(Debug)]
pub struct ServoAcc {
    opts: ServoOptions,
    samples: u64,
    v: NormAcc,
    w: NormAcc,
    calib_gains: Option<(f64, f64)>,
    cameras_differ: Option<bool>,
    px: Quantiles,
    px_first: Option<f64>,
    px_last: Option<f64>,
    /// Latest live and desired camera poses (for the residual).
    pub live: Option<crate::format::Pose>,
    /// See `live`.
    pub desired: Option<crate::format::Pose>,
    plot: Option<ServoPlotData>,
}

impl ServoAcc {
    /// New accumulator.
    #[must_use]
    pub fn new(opts: ServoOptions, plots: bool) -> Self {
        Self {
            opts,
            samples: 0,
            v: NormAcc::default(),
            w: NormAcc::default(),
            calib_gains: None,
            cameras_differ: None,
            px: Quantiles::default(),
            px_first: None,
            px_last: None,
            live: None,
            desired: None,
            plot: plots.then(|| ServoPlotData {
                norms: Decimated::new(2000),
                pixels: Decimated::new(2000),
                fits: [None, None],
            }),
        }
    }

    /// Whether any servo state was seen.
    #[must_use]
    pub fn has_state(&self) -> bool {
        self.samples > 0
    }

    /// Adds a servo state at t.
    pub fn add_state(&mut self, t_s: f64, st: &ServoStateIn) {
        if t_s < self.opts.from_s - 1e-9 || st.status.is_some_and(|s| s < 0) {
            return;
        }
        self.samples += 1;
        let floor = self.opts.fit_floor_fraction;
        let (ev, ew) = (st.e_v(), st.e_w());
        self.v.add(t_s, ev, floor);
        self.w.add(t_s, ew, floor);
        if st.k_v != 0.0 && st.k_v.is_finite() {
            self.v.gain = Some(st.k_v);
        }
        if st.k_w != 0.0 && st.k_w.is_finite() {
            self.w.gain = Some(st.k_w);
        }
        if let Some(p) = &mut self.plot {
            p.norms.push((t_s, ev, ew));
        }
    }

    /// Records the gains of a servo calibration message and whether A ≠ A_d.
    pub fn add_calibration(&mut self, k_v: f64, k_w: f64, cameras_differ: Option<bool>) {
        self.calib_gains = Some((k_v, k_w));
        if cameras_differ.is_some() {
            self.cameras_differ = cameras_differ;
        }
    }

    /// Adds a features message at t.
    pub fn add_features(&mut self, t_s: f64, f: &ServoFeaturesIn) {
        if t_s < self.opts.from_s - 1e-9 || f.features.is_empty() {
            return;
        }
        let ss: f64 = f
            .features
            .iter()
            .map(|p| (p.u_px - p.desired_u_px).powi(2) + (p.v_px - p.desired_v_px).powi(2))
            .sum();
        let rms = (ss / f.features.len() as f64).sqrt();
        if !rms.is_finite() {
            return;
        }
        self.px.push(rms);
        self.px_first.get_or_insert(rms);
        self.px_last = Some(rms);
        if let Some(p) = &mut self.plot {
            p.pixels.push((t_s, rms));
        }
    }

    /// The report (`None` without servo state) and plot data.
    #[must_use]
    pub fn finish(mut self) -> (Option<ServoReport>, Option<ServoPlotData>) {
        if self.samples == 0 {
            return (None, None);
        }
        if let Some((kv, kw)) = self.calib_gains {
            self.v.gain = self.v.gain.or((kv != 0.0).then_some(kv));
            self.w.gain = self.w.gain.or((kw != 0.0).then_some(kw));
        }
        let th = self.opts.thresholds;
        let (pos_err, rot_err) = match (&self.live, &self.desired) {
            (Some(a), Some(b)) => {
                let d = [
                    a.position.x - b.position.x,
                    a.position.y - b.position.y,
                    a.position.z - b.position.z,
                ];
                let qa = super::geometry::Quat::of(&a.orientation);
                let qb = super::geometry::Quat::of(&b.orientation);
                let dot = (qa.w * qb.w + qa.x * qb.x + qa.y * qb.y + qa.z * qb.z).abs().min(1.0);
                (Some((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()), Some(2.0 * dot.acos()))
            }
            _ => (None, None),
        };
        let pixel_criterion_applied = self.px_last.is_some() && self.cameras_differ != Some(true);
        let pixel_ok =
            !pixel_criterion_applied || self.px_last.is_none_or(|p| p <= th.pixel_rms_final_max_px);
        let converged = self.v.converged(th.final_to_initial_max)
            && self.w.converged(th.final_to_initial_max)
            && pixel_ok;
        let report = ServoReport {
            samples: self.samples,
            translation: self.v.report(),
            rotation: self.w.report(),
            pixel_rms_initial_px: self.px_first,
            pixel_rms_final_px: self.px_last,
            pixel_rms_mean_px: self.px.mean(),
            pixel_rms_max_px: self.px.max(),
            final_position_error_m: pos_err,
            final_rotation_error_rad: rot_err,
            converged,
            pixel_criterion_applied,
            converged_thresholds: th,
        };
        if let Some(p) = &mut self.plot {
            p.fits = [
                self.v.fit.fit().map(|(b, a, _)| (-b, a)),
                self.w.fit.fit().map(|(b, a, _)| (-b, a)),
            ];
        }
        (Some(report), self.plot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analyze::input::{FeatureIn, ServoFeaturesIn, ServoStateIn};

    /// ‖e‖ = e0·exp(−k t) from t = 0.1 s on, after a t = 0 sample with status −1 and zero
    /// errors (what the master's first snapshot holds); features 90 px off at the end.
    fn run(cameras_differ: Option<bool>) -> ServoReport {
        let mut acc = ServoAcc::new(ServoOptions::default(), false);
        acc.add_calibration(1.0, 1.0, cameras_differ);
        acc.add_state(
            0.0,
            &ServoStateIn {
                e_v_norm: Some(0.0),
                e_wn_norm_rad: Some(0.0),
                status: Some(-1),
                ..Default::default()
            },
        );
        for i in 1..=200 {
            let t = f64::from(i) * 0.1;
            let e = 0.2 * (-(t - 0.1)).exp();
            acc.add_state(
                t,
                &ServoStateIn {
                    e_v_norm: Some(e),
                    e_wn_norm_rad: Some(2.0 * e),
                    k_v: 1.0,
                    k_w: 1.0,
                    status: Some(0),
                    ..Default::default()
                },
            );
            let f = FeatureIn { u_px: 90.0, ..Default::default() };
            acc.add_features(t, &ServoFeaturesIn { features: vec![f] });
        }
        acc.finish().0.unwrap()
    }

    #[test]
    fn samples_before_the_first_command_are_skipped() {
        let r = run(Some(true));
        assert_eq!(r.samples, 200);
        // Initial norm is the first computed one, not the t = 0 zeros; rate to 1e-9.
        assert_eq!(r.translation.initial_norm, Some(0.2));
        assert!((r.translation.rate_per_s.unwrap() - 1.0).abs() < 1e-9);
        assert!(r.translation.settling_time_5pct_s.is_some());
    }

    #[test]
    fn the_pixel_criterion_applies_only_to_one_camera() {
        // A ≠ A_d: the pixels of two different cameras need not meet; the errors converged.
        let r = run(Some(true));
        assert!(!r.pixel_criterion_applied);
        assert!(r.converged);
        // Same camera (or unknown): 90 px off at the end is not converged.
        for differ in [Some(false), None] {
            let r = run(differ);
            assert!(r.pixel_criterion_applied);
            assert!(!r.converged, "{differ:?}");
        }
    }
}
