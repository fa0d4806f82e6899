//! The "accumulator" (`docs/tracking.md` §5): motion estimates of one target from its recent
//! measured positions. The paper omits its equations; this is the project's choice.
//!
//! Over a sliding window (default 2 s) of measured positions (t_j, p_j):
//!
//! 1. consecutive differences give a speed s_i = |p_{i+1} − p_i| / (t_{i+1} − t_i) and a
//!    heading h_i = atan2(Δeast, Δnorth) at the midpoint time m_i;
//! 2. a least-squares line through (m_i, s_i) gives a_lon = its slope and the speed at
//!    the last sample; a least-squares line through the *unwrapped* headings (only of
//!    differences at least `heading_speed_min_m_s` fast) gives ψ at the last sample and
//!    ψ̇; a_lat = v(m̄) ψ̇ with v taken at the heading fit's mean time m̄ (where the
//!    fitted slope best represents ψ̇ = a_lat / v);
//! 3. standard deviations are the fits' standard errors (of the value at "now" and of
//!    the slope), σ_lat from first-order propagation √((v σ_ψ̇)² + (ψ̇ σ_v)²), each
//!    floored at a configurable minimum (σ_ψ is also capped at π);
//! 4. if "now" is later than the last sample, position, speed and heading are carried
//!    forward with the closed-form motion ([`crate::tracking::target_motion`]).
//!
//! The standard errors treat the differences as independent. Consecutive differences
//! of noisy positions share a sample and are negatively correlated, which makes these
//! errors conservative (for the slopes by roughly √(m/3) for m differences). Speeds
//! from |Δp| are biased upward by noise (by about σ_p² / (|Δp| Δt)). Noise-free
//! curvature biases the speed by −(ψ̇ Δt)²/24 (chord vs arc), and, when a_lon ≠ 0, ψ(t)
//! is not a line: the heading at the window's end is off by about |ψ̈| T²/12.
//!
//! Degenerate cases: with fewer than `min_samples` samples (in particular one), only
//! the position is known: v₀ = ψ₀ = a_lon = a_lat = 0 with the `*_unknown` sigmas and
//! σ_ψ = π. With fewer than three differences fast enough for a heading (a stationary
//! target), the heading is unknown: ψ₀ = the latest usable difference heading (or 0),
//! a_lat = 0, σ_ψ = π, σ_lat = its floor.
//!
//! **Noisy measurements** (`meas_noise_m` > 0): the differences above amplify noise
//! (0.3 m at 5 Hz gives speeds off by ~2 m/s), so instead a constant-acceleration
//! Kalman filter ([`crate::tracking::ca_filter`]) runs over every measurement as it
//! arrives, with measurement σ = `meas_noise_m` and white jerk of PSD `jerk_psd_m2_s5`.
//! Its state predicted to "now" gives position, velocity v = (v_e, v_n) and
//! acceleration a; with t̂ = v/|v| and the right normal n̂ = (t̂_n, −t̂_e):
//! v₀ = |v|, ψ₀ = atan2(v_e, v_n), a_lon = a·t̂, a_lat = a·n̂, and, to first order in the
//! filter's covariance (P_vv, P_va, P_aa, the same on both axes):
//! σ_v² = P_vv, σ_ψ² = P_vv / v₀², σ_lon² = P_aa + P_vv a_lat²/v₀²,
//! σ_lat² = P_aa − 2 P_va a_lon/v₀ + P_vv a_lon²/v₀² (each floored as above). Below
//! `heading_speed_min_m_s` the heading is unknown (σ_ψ = π, a_lon = a_lat = 0). Fewer
//! than `min_samples` updates: position (filtered) only, as above.
//!
//! Memory: the samples live in a `VecDeque` whose capacity settles at the window's
//! size; in steady state neither `push` nor `estimate` allocates.

use std::collections::VecDeque;
use std::f64::consts::PI;

use crate::SettingsError;
use crate::error::{non_negative, positive};
use crate::tracking::ca_filter::CaFilter;
use crate::tracking::target_motion::{MotionParams, MotionState};

/// Settings of the accumulator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccumulatorSettings {
    /// Length of the sliding window, s (default 2.0); samples older than the newest one
    /// minus this are dropped.
    pub window_s: f64,
    /// Fewest samples for a motion fit, ≥ 4 so the speed line has a residual (default 4).
    pub min_samples: usize,
    /// Differences slower than this are left out of the heading fit, m/s (default 0.2).
    pub heading_speed_min_m_s: f64,
    /// Floor of σ_v, m/s (default 0.1).
    pub sigma_v_floor_m_s: f64,
    /// Floor of σ_ψ, rad (default 0.05).
    pub sigma_psi_floor_rad: f64,
    /// Floor of σ_lon, m/s² (default 0.3; with a walker at 1.4 m/s about 18 % of the
    /// particles then stop within 5 s, cf. `docs/tracking.md` §4.3).
    pub sigma_lon_floor_m_s2: f64,
    /// Floor of σ_lat, m/s² (default 0.3).
    pub sigma_lat_floor_m_s2: f64,
    /// σ_v when the speed is unknown (fewer than `min_samples` samples), m/s (default 1.0).
    pub sigma_v_unknown_m_s: f64,
    /// σ_lon when unknown, m/s² (default 0.5).
    pub sigma_lon_unknown_m_s2: f64,
    /// σ_lat when unknown, m/s² (default 0.5).
    pub sigma_lat_unknown_m_s2: f64,
    /// Standard deviation of the measurement noise per axis the estimator assumes, m
    /// (default 0: exact measurements, the finite-difference fits). Above 0 the
    /// constant-acceleration Kalman filter runs instead, with this as its r.
    pub meas_noise_m: f64,
    /// Kalman filter: power spectral density q of the white jerk, m²/s⁵ (default 0.01,
    /// tuned for walkers: the acceleration may wander by √(q t) ≈ 0.2 m/s² in 4 s, about
    /// a synthetic walker's change per manoeuvre; bikes and cars want ~0.5–1.5).
    pub jerk_psd_m2_s5: f64,
    /// Kalman filter: σ of the velocity at the first measurement, m/s (default 5.0).
    pub sigma_v_init_m_s: f64,
    /// Kalman filter: σ of the acceleration at the first measurement, m/s² (default 1.0).
    pub sigma_a_init_m_s2: f64,
}

impl Default for AccumulatorSettings {
    fn default() -> Self {
        Self {
            window_s: 2.0,
            min_samples: 4,
            heading_speed_min_m_s: 0.2,
            sigma_v_floor_m_s: 0.1,
            sigma_psi_floor_rad: 0.05,
            sigma_lon_floor_m_s2: 0.3,
            sigma_lat_floor_m_s2: 0.3,
            sigma_v_unknown_m_s: 1.0,
            sigma_lon_unknown_m_s2: 0.5,
            sigma_lat_unknown_m_s2: 0.5,
            meas_noise_m: 0.0,
            jerk_psd_m2_s5: 0.01,
            sigma_v_init_m_s: 5.0,
            sigma_a_init_m_s2: 1.0,
        }
    }
}

impl AccumulatorSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("window_s", self.window_s)?;
        if self.min_samples < 4 {
            return Err(SettingsError::new("min_samples", self.min_samples, "must be >= 4"));
        }
        non_negative("heading_speed_min_m_s", self.heading_speed_min_m_s)?;
        non_negative("sigma_v_floor_m_s", self.sigma_v_floor_m_s)?;
        non_negative("sigma_psi_floor_rad", self.sigma_psi_floor_rad)?;
        non_negative("sigma_lon_floor_m_s2", self.sigma_lon_floor_m_s2)?;
        non_negative("sigma_lat_floor_m_s2", self.sigma_lat_floor_m_s2)?;
        non_negative("sigma_v_unknown_m_s", self.sigma_v_unknown_m_s)?;
        non_negative("sigma_lon_unknown_m_s2", self.sigma_lon_unknown_m_s2)?;
        non_negative("sigma_lat_unknown_m_s2", self.sigma_lat_unknown_m_s2)?;
        crate::error::in_range("meas_noise_m", self.meas_noise_m, 0.0, 1e4)?;
        crate::error::in_range("jerk_psd_m2_s5", self.jerk_psd_m2_s5, 1e-9, 1e6)?;
        positive("sigma_v_init_m_s", self.sigma_v_init_m_s)?;
        positive("sigma_a_init_m_s2", self.sigma_a_init_m_s2)
    }

    /// Whether the Kalman filter estimates (measurement noise assumed above 0).
    #[must_use]
    pub fn filtered(&self) -> bool {
        self.meas_noise_m > 0.0
    }
}

/// Standard deviations of the [`MotionParams`] of an estimate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionSigma {
    /// σ of v₀, m/s.
    pub v0_m_s: f64,
    /// σ of ψ₀, rad (π when the heading is unknown).
    pub psi0_rad: f64,
    /// σ of a_lon, m/s².
    pub a_lon_m_s2: f64,
    /// σ of a_lat, m/s².
    pub a_lat_m_s2: f64,
}

/// The motion of one target at "now": where it is, how it moves, how sure we are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionEstimate {
    /// Position at now, m (east, north): the last measurement, carried forward with the
    /// fitted motion if now is later.
    pub pos_m: [f64; 2],
    /// Speed, heading (wrapped to (−π, π]) and accelerations at now.
    pub params: MotionParams,
    /// Their standard deviations.
    pub sigma: MotionSigma,
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    t_s: f64,
    pos_m: [f64; 2],
}

/// One finite difference of consecutive samples, times relative to the last sample.
#[derive(Debug, Clone, Copy)]
struct Diff {
    t_mid_s: f64,
    speed_m_s: f64,
    heading_rad: f64,
}

/// The sliding-window measurement history of one target.
#[derive(Debug, Clone)]
pub struct TargetHistory {
    settings: AccumulatorSettings,
    samples: VecDeque<Sample>,
    /// The Kalman filter's state (only with `meas_noise_m` > 0; None before the first
    /// measurement).
    filter: Option<CaFilter>,
}

impl TargetHistory {
    /// An empty history. `settings` should have passed
    /// [`AccumulatorSettings::validate`]; invalid values give poor estimates, never panics.
    #[must_use]
    pub fn new(settings: AccumulatorSettings) -> Self {
        Self { settings, samples: VecDeque::with_capacity(32), filter: None }
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &AccumulatorSettings {
        &self.settings
    }

    /// Adds a measurement at `t_s` and drops samples older than `t_s − window_s`.
    /// Ignores non-finite input and times not later than the last sample's.
    pub fn push(&mut self, t_s: f64, pos_m: [f64; 2]) {
        if !(t_s.is_finite() && pos_m[0].is_finite() && pos_m[1].is_finite()) {
            return;
        }
        if self.last_time().is_some_and(|t_last| t_s <= t_last) {
            return;
        }
        self.samples.push_back(Sample { t_s, pos_m });
        let st = &self.settings;
        if st.filtered() {
            match &mut self.filter {
                Some(f) => f.update(st.jerk_psd_m2_s5, st.meas_noise_m, t_s, pos_m),
                None => {
                    self.filter = Some(CaFilter::start(
                        t_s,
                        pos_m,
                        st.meas_noise_m,
                        st.sigma_v_init_m_s,
                        st.sigma_a_init_m_s2,
                    ));
                }
            }
        }
        let oldest = t_s - self.settings.window_s;
        while self.samples.front().is_some_and(|s| s.t_s < oldest) {
            self.samples.pop_front();
        }
    }

    /// Number of samples in the window.
    #[must_use]
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// True when there are no samples.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Drops all samples and the filter state (keeps the allocation).
    pub fn clear(&mut self) {
        self.samples.clear();
        self.filter = None;
    }

    /// The Kalman filter's state (None without noise or before the first measurement).
    #[must_use]
    pub fn filter(&self) -> Option<&CaFilter> {
        self.filter.as_ref()
    }

    /// Time of the newest sample, s.
    #[must_use]
    pub fn last_time(&self) -> Option<f64> {
        self.samples.back().map(|s| s.t_s)
    }

    /// The motion estimate at `t_now_s` (a time before the last sample, or NaN, is
    /// taken as the last sample's time). None when there are no samples.
    #[must_use]
    pub fn estimate(&self, t_now_s: f64) -> Option<MotionEstimate> {
        let last = *self.samples.back()?;
        let st = &self.settings;
        let t_e = (t_now_s - last.t_s).max(0.0); // NaN → 0
        let position_only = MotionEstimate {
            pos_m: last.pos_m,
            params: MotionParams::default(),
            sigma: MotionSigma {
                v0_m_s: st.sigma_v_unknown_m_s,
                psi0_rad: PI,
                a_lon_m_s2: st.sigma_lon_unknown_m_s2,
                a_lat_m_s2: st.sigma_lat_unknown_m_s2,
            },
        };
        if let Some(f) = &self.filter {
            return Some(self.filtered_estimate(f, t_now_s, position_only));
        }
        if self.samples.len() < st.min_samples.max(3) {
            return Some(position_only);
        }
        let Some(sp) = LineFit::fit(|| self.diffs(last.t_s).map(|d| (d.t_mid_s, d.speed_m_s)))
        else {
            return Some(position_only);
        };
        let v_last = sp.value(0.0).max(0.0);
        let a_lon = sp.slope;
        let sigma_v = floor_or(sp.se_value(t_e), st.sigma_v_floor_m_s, st.sigma_v_unknown_m_s);
        let sigma_lon = floor_or(sp.se_slope(), st.sigma_lon_floor_m_s2, st.sigma_lon_unknown_m_s2);

        let hf = LineFit::fit(|| self.headings(last.t_s)).filter(|f| f.n >= 3);
        let (psi_last, a_lat, sigma_psi, sigma_lat) = match hf {
            Some(hf) => {
                let v_c = sp.value(hf.t_mean).max(0.0);
                let psi_dot = hf.slope;
                let a_lat = v_c * psi_dot;
                let s_psi = hf.se_value(t_e).map_or(PI, |s| s.max(st.sigma_psi_floor_rad).min(PI));
                let s_lat = match (hf.se_slope(), sp.se_value(hf.t_mean)) {
                    (Some(s_pd), Some(s_vc)) => {
                        (v_c * s_pd).hypot(psi_dot * s_vc).max(st.sigma_lat_floor_m_s2)
                    }
                    _ => st.sigma_lat_unknown_m_s2,
                };
                (hf.value(0.0), a_lat, s_psi, s_lat)
            }
            None => {
                let psi = self.headings(last.t_s).last().map_or(0.0, |(_, h)| h);
                (psi, 0.0, PI, st.sigma_lat_floor_m_s2)
            }
        };
        let at_last = MotionParams {
            v0_m_s: v_last,
            psi0_rad: psi_last,
            a_lon_m_s2: a_lon,
            a_lat_m_s2: a_lat,
        };
        let mut state = MotionState::start(&at_last);
        state.advance(&at_last, t_e);
        Some(MotionEstimate {
            pos_m: [last.pos_m[0] + state.pos_m[0], last.pos_m[1] + state.pos_m[1]],
            params: MotionParams {
                v0_m_s: state.speed_m_s,
                psi0_rad: wrap_pi(state.heading_rad),
                a_lon_m_s2: a_lon,
                a_lat_m_s2: a_lat,
            },
            sigma: MotionSigma {
                v0_m_s: sigma_v,
                psi0_rad: sigma_psi,
                a_lon_m_s2: sigma_lon,
                a_lat_m_s2: sigma_lat,
            },
        })
    }

    /// The estimate from the Kalman filter's state predicted to `t_now_s` (see the module
    /// doc); `unknown` supplies the position-only sigmas.
    fn filtered_estimate(
        &self,
        f: &CaFilter,
        t_now_s: f64,
        unknown: MotionEstimate,
    ) -> MotionEstimate {
        let st = &self.settings;
        let (e, n, p) = f.predicted(st.jerk_psd_m2_s5, t_now_s);
        let pos_m = [e[0], n[0]];
        if (f.updates as usize) < st.min_samples {
            return MotionEstimate { pos_m, ..unknown };
        }
        let (p_vv, p_va, p_aa) = (p[1][1].max(0.0), p[1][2], p[2][2].max(0.0));
        let v0 = e[1].hypot(n[1]);
        let sigma_v = p_vv.sqrt().max(st.sigma_v_floor_m_s);
        if !(v0 >= st.heading_speed_min_m_s && v0 > 0.0) {
            let psi = if v0 > 0.0 { e[1].atan2(n[1]) } else { 0.0 };
            return MotionEstimate {
                pos_m,
                params: MotionParams {
                    v0_m_s: v0,
                    psi0_rad: psi,
                    a_lon_m_s2: 0.0,
                    a_lat_m_s2: 0.0,
                },
                sigma: MotionSigma {
                    v0_m_s: sigma_v,
                    psi0_rad: PI,
                    a_lon_m_s2: p_aa.sqrt().max(st.sigma_lon_floor_m_s2),
                    a_lat_m_s2: p_aa.sqrt().max(st.sigma_lat_floor_m_s2),
                },
            };
        }
        let t_hat = [e[1] / v0, n[1] / v0];
        let n_hat = [t_hat[1], -t_hat[0]];
        let a_lon = e[2] * t_hat[0] + n[2] * t_hat[1];
        let a_lat = e[2] * n_hat[0] + n[2] * n_hat[1];
        let var_lon = p_aa + p_vv * (a_lat / v0).powi(2);
        let var_lat = p_aa - 2.0 * p_va * a_lon / v0 + p_vv * (a_lon / v0).powi(2);
        MotionEstimate {
            pos_m,
            params: MotionParams {
                v0_m_s: v0,
                psi0_rad: e[1].atan2(n[1]),
                a_lon_m_s2: a_lon,
                a_lat_m_s2: a_lat,
            },
            sigma: MotionSigma {
                v0_m_s: sigma_v,
                psi0_rad: (p_vv.sqrt() / v0).clamp(st.sigma_psi_floor_rad, PI),
                a_lon_m_s2: var_lon.max(0.0).sqrt().max(st.sigma_lon_floor_m_s2),
                a_lat_m_s2: var_lat.max(0.0).sqrt().max(st.sigma_lat_floor_m_s2),
            },
        }
    }

    /// Finite differences of consecutive samples, midpoint times relative to `t_ref`.
    fn diffs(&self, t_ref: f64) -> impl Iterator<Item = Diff> + '_ {
        self.samples.iter().zip(self.samples.iter().skip(1)).map(move |(a, b)| {
            let de = b.pos_m[0] - a.pos_m[0];
            let dn = b.pos_m[1] - a.pos_m[1];
            let dt = b.t_s - a.t_s;
            Diff {
                t_mid_s: 0.5 * (a.t_s + b.t_s) - t_ref,
                speed_m_s: de.hypot(dn) / dt,
                heading_rad: de.atan2(dn),
            }
        })
    }

    /// (time, unwrapped heading) of the differences fast enough to have a heading.
    fn headings(&self, t_ref: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        let thr = self.settings.heading_speed_min_m_s;
        self.diffs(t_ref).filter(move |d| d.speed_m_s >= thr).scan(
            None,
            |prev: &mut Option<f64>, d| {
                let h = match *prev {
                    None => d.heading_rad,
                    Some(p) => p + wrap_pi(d.heading_rad - p),
                };
                *prev = Some(h);
                Some((d.t_mid_s, h))
            },
        )
    }
}

/// `se` floored at `floor`, or `unknown` when there is no standard error.
fn floor_or(se: Option<f64>, floor: f64, unknown: f64) -> f64 {
    se.map_or(unknown, |s| s.max(floor))
}

/// The angle wrapped to (−π, π].
#[must_use]
fn wrap_pi(a: f64) -> f64 {
    let w = a - 2.0 * PI * (a / (2.0 * PI)).round();
    if w <= -PI { w + 2.0 * PI } else { w }
}

/// Ordinary least-squares line y = ȳ + b (t − t̄), computed in two passes (plus one for
/// the residuals) for accuracy.
#[derive(Debug, Clone, Copy)]
struct LineFit {
    n: usize,
    t_mean: f64,
    y_mean: f64,
    slope: f64,
    sxx: f64,
    /// Residual variance; None without residual degrees of freedom (n = 2).
    resid_var: Option<f64>,
}

impl LineFit {
    fn fit<I: Iterator<Item = (f64, f64)>>(points: impl Fn() -> I) -> Option<Self> {
        let (mut n, mut st, mut sy) = (0usize, 0.0, 0.0);
        for (t, y) in points() {
            n += 1;
            st += t;
            sy += y;
        }
        if n < 2 {
            return None;
        }
        let (t_mean, y_mean) = (st / n as f64, sy / n as f64);
        let (mut sxx, mut sxy) = (0.0, 0.0);
        for (t, y) in points() {
            sxx += (t - t_mean) * (t - t_mean);
            sxy += (t - t_mean) * (y - y_mean);
        }
        if sxx.is_nan() || sxx <= 0.0 {
            return None;
        }
        let slope = sxy / sxx;
        let resid_var = (n > 2).then(|| {
            let ss: f64 = points().map(|(t, y)| (y - y_mean - slope * (t - t_mean)).powi(2)).sum();
            ss / (n - 2) as f64
        });
        Some(Self { n, t_mean, y_mean, slope, sxx, resid_var })
    }

    fn value(&self, t: f64) -> f64 {
        self.y_mean + self.slope * (t - self.t_mean)
    }

    fn se_value(&self, t: f64) -> Option<f64> {
        let d = t - self.t_mean;
        self.resid_var.map(|s2| (s2 * (1.0 / self.n as f64 + d * d / self.sxx)).sqrt())
    }

    fn se_slope(&self) -> Option<f64> {
        self.resid_var.map(|s2| (s2 / self.sxx).sqrt())
    }
}

/// The state of a history is its window of samples (time, east, north), bounded by
/// `window_s` times the measurement rate, and the Kalman filter's state (present or not;
/// time, east and north [p, v, a], covariance row by row, update count). The settings
/// are not in it.
impl crate::state::SaveState for TargetHistory {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.len(self.samples.len());
        for s in &self.samples {
            w.f64s(&[s.t_s, s.pos_m[0], s.pos_m[1]]);
        }
        w.bool(self.filter.is_some());
        if let Some(f) = &self.filter {
            w.f64(f.t_s);
            w.f64s(&f.east);
            w.f64s(&f.north);
            for row in &f.p {
                w.f64s(row);
            }
            w.u32(f.updates);
        }
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        const WHAT: &str = "accumulator samples";
        let n = r.len(WHAT, 24)?;
        let mut samples = VecDeque::with_capacity(n);
        for _ in 0..n {
            let mut v = [0.0; 3];
            r.finite_into(WHAT, &mut v)?;
            if samples.back().is_some_and(|s: &Sample| v[0] <= s.t_s) {
                return Err(crate::state::StateError::new(WHAT, "times not increasing"));
            }
            samples.push_back(Sample { t_s: v[0], pos_m: [v[1], v[2]] });
        }
        const FILTER: &str = "accumulator Kalman filter";
        let filter = if r.bool(FILTER)? {
            let mut v = [0.0; 16];
            r.finite_into(FILTER, &mut v)?;
            let p: crate::tracking::ca_filter::Mat3 =
                std::array::from_fn(|i| std::array::from_fn(|j| v[7 + 3 * i + j]));
            Some(CaFilter {
                t_s: v[0],
                east: [v[1], v[2], v[3]],
                north: [v[4], v[5], v[6]],
                p,
                updates: r.u32(FILTER)?,
            })
        } else {
            None
        };
        self.samples = samples;
        self.filter = filter;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::target_motion::{displacement, heading, speed};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// Feeds 10 Hz samples over [−2, 0] s of the motion `p` started at t = −2 s at the
    /// origin, with Gaussian noise `sigma_m` (0 = none). Returns the history.
    fn feed(p: &MotionParams, sigma_m: f64, rng: &mut ChaCha8Rng) -> TargetHistory {
        feed_with(AccumulatorSettings::default(), p, sigma_m, rng)
    }

    fn feed_with(
        s: AccumulatorSettings,
        p: &MotionParams,
        sigma_m: f64,
        rng: &mut ChaCha8Rng,
    ) -> TargetHistory {
        let mut h = TargetHistory::new(s);
        for j in 0..=20 {
            let t = 0.1 * j as f64;
            let d = displacement(p, t);
            let ne: f64 = StandardNormal.sample(rng);
            let nn: f64 = StandardNormal.sample(rng);
            h.push(t - 2.0, [d[0] + sigma_m * ne, d[1] + sigma_m * nn]);
        }
        h
    }

    fn mp(v0: f64, psi0: f64, a: f64, a_lat: f64) -> MotionParams {
        MotionParams { v0_m_s: v0, psi0_rad: psi0, a_lon_m_s2: a, a_lat_m_s2: a_lat }
    }

    fn rng() -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(7)
    }

    #[test]
    fn settings_default_valid_and_checked() {
        assert!(AccumulatorSettings::default().validate().is_ok());
        let s = AccumulatorSettings { window_s: 0.0, ..Default::default() };
        assert_eq!(s.validate().unwrap_err().field, "window_s");
        let s = AccumulatorSettings { min_samples: 3, ..Default::default() };
        assert_eq!(s.validate().unwrap_err().field, "min_samples");
        let s = AccumulatorSettings { sigma_lat_floor_m_s2: f64::NAN, ..Default::default() };
        assert_eq!(s.validate().unwrap_err().field, "sigma_lat_floor_m_s2");
    }

    #[test]
    fn straight_accelerating_recovered_exactly() {
        // No curvature: chord speeds equal midpoint speeds, headings are exact, so every
        // parameter is recovered to rounding (tolerance 1e-9).
        let p = mp(1.0, 0.7, 0.3, 0.0);
        let e = feed(&p, 0.0, &mut rng()).estimate(0.0).unwrap();
        assert!((e.params.v0_m_s - speed(&p, 2.0)).abs() <= 1e-9);
        assert!((e.params.a_lon_m_s2 - 0.3).abs() <= 1e-9);
        assert!((e.params.psi0_rad - 0.7).abs() <= 1e-9);
        assert!(e.params.a_lat_m_s2.abs() <= 1e-9);
        let d = displacement(&p, 2.0);
        assert_eq!(e.pos_m, d);
        // Perfect fits: every sigma sits at its floor.
        let s = AccumulatorSettings::default();
        assert_eq!(e.sigma.v0_m_s, s.sigma_v_floor_m_s);
        assert_eq!(e.sigma.psi0_rad, s.sigma_psi_floor_rad);
        assert_eq!(e.sigma.a_lon_m_s2, s.sigma_lon_floor_m_s2);
        assert_eq!(e.sigma.a_lat_m_s2, s.sigma_lat_floor_m_s2);
    }

    #[test]
    fn circle_recovered_within_chord_bias() {
        // a_lon = 0: chord headings are exact tangents at the midpoints; chord speeds are
        // v sinc(ωΔt/2) ≈ v (1 − (ωΔt)²/24). Tolerances: relative (ωΔt)²/24 + 1e-9 for
        // v0 and a_lat, 1e-9 for ψ0 and a_lon.
        let (v, l) = (1.4, 0.6);
        let p = mp(v, 3.0, 0.0, l); // heading crosses +π during the window (unwrapping)
        let e = feed(&p, 0.0, &mut rng()).estimate(0.0).unwrap();
        let bias = (l / v * 0.1f64).powi(2) / 24.0;
        assert!((e.params.v0_m_s - v).abs() <= v * bias + 1e-9, "{e:?}");
        assert!((e.params.a_lat_m_s2 - l).abs() <= l * bias + 1e-9, "{e:?}");
        assert!(e.params.a_lon_m_s2.abs() <= 1e-9);
        let psi_true = wrap_pi(heading(&p, 2.0));
        assert!(heading(&p, 2.0) > PI, "the test case must cross +π");
        assert!(wrap_pi(e.params.psi0_rad - psi_true).abs() <= 1e-9, "{e:?}");
        assert!(e.params.psi0_rad > -PI && e.params.psi0_rad <= PI);
    }

    #[test]
    fn general_motion_recovered_within_curvature_bias() {
        // a_lon and a_lat nonzero: ψ(t) is curved (ψ̈ = −a_lat a_lon / v²), the line fit is
        // off at the window's end by ≈ |ψ̈| T²/12 (T = 2 s); tolerances: ψ0 within 1.5×
        // that, a_lat within 5 % + chord bias, v0 and a_lon within 1e-3 (chord bias
        // (ψ̇Δt)²/24 · v ≈ 1e-4 m/s).
        let p = mp(1.2, -1.0, 0.3, 0.5);
        let e = feed(&p, 0.0, &mut rng()).estimate(0.0).unwrap();
        let v_end = speed(&p, 2.0);
        let psi_dd = 0.5 * 0.3 / (1.2f64 * 1.2);
        assert!((e.params.v0_m_s - v_end).abs() <= 1e-3, "{e:?}");
        assert!((e.params.a_lon_m_s2 - 0.3).abs() <= 1e-3, "{e:?}");
        let dpsi = wrap_pi(e.params.psi0_rad - heading(&p, 2.0));
        assert!(dpsi.abs() <= 1.5 * psi_dd * 4.0 / 12.0, "{dpsi}");
        assert!((e.params.a_lat_m_s2 - 0.5).abs() <= 0.05 * 0.5, "{e:?}");
    }

    #[test]
    fn extrapolates_to_later_now() {
        // Asked 0.5 s after the last sample: position, speed and heading carried forward
        // with the motion model (straight accelerating case: exact to 1e-9).
        let p = mp(1.0, 0.7, 0.3, 0.0);
        let e = feed(&p, 0.0, &mut rng()).estimate(0.5).unwrap();
        let d = displacement(&p, 2.5);
        assert!((e.pos_m[0] - d[0]).abs() <= 1e-9 && (e.pos_m[1] - d[1]).abs() <= 1e-9);
        assert!((e.params.v0_m_s - speed(&p, 2.5)).abs() <= 1e-9);
        // Sigma of the extrapolated value is never smaller (standard error grows).
        let e0 = feed(&mp(1.0, 0.7, 0.3, 0.0), 0.05, &mut rng()).estimate(0.0).unwrap();
        let e1 = feed(&mp(1.0, 0.7, 0.3, 0.0), 0.05, &mut rng()).estimate(0.5).unwrap();
        assert!(e1.sigma.v0_m_s > e0.sigma.v0_m_s);
    }

    #[test]
    fn noisy_truth_within_three_sigma_mostly() {
        // 200 seeds, 2 cm position noise at 10 Hz (speed noise ≈ 0.28 m/s per
        // difference), a low-curvature walker, floors set to zero so the standard errors
        // themselves are tested. Each parameter's error must be within 3 reported sigmas
        // in ≥ 90 % of the seeds (Gaussian: 99.7 %; the sigmas are conservative but the
        // speed has a small noise bias), and the sigmas must not be useless (the median
        // |error|/σ is above 0.1).
        let s = AccumulatorSettings {
            sigma_v_floor_m_s: 0.0,
            sigma_psi_floor_rad: 0.0,
            sigma_lon_floor_m_s2: 0.0,
            sigma_lat_floor_m_s2: 0.0,
            ..Default::default()
        };
        let p = mp(1.3, 0.4, 0.2, 0.2);
        let v_end = speed(&p, 2.0);
        let psi_end = heading(&p, 2.0);
        let mut inside = [0usize; 4];
        let mut z_abs: [Vec<f64>; 4] = Default::default();
        let n = 200;
        for seed in 0..n {
            let mut r = ChaCha8Rng::seed_from_u64(seed);
            let e = feed_with(s, &p, 0.02, &mut r).estimate(0.0).unwrap();
            let err = [
                (e.params.v0_m_s - v_end) / e.sigma.v0_m_s,
                wrap_pi(e.params.psi0_rad - psi_end) / e.sigma.psi0_rad,
                (e.params.a_lon_m_s2 - 0.2) / e.sigma.a_lon_m_s2,
                (e.params.a_lat_m_s2 - 0.2) / e.sigma.a_lat_m_s2,
            ];
            for (i, z) in err.iter().enumerate() {
                inside[i] += usize::from(z.abs() <= 3.0);
                z_abs[i].push(z.abs());
            }
        }
        for (i, c) in inside.iter().enumerate() {
            assert!(*c as f64 >= 0.9 * n as f64, "parameter {i}: {c}/{n} within 3σ");
            z_abs[i].sort_by(f64::total_cmp);
            let median = z_abs[i][z_abs[i].len() / 2];
            eprintln!("parameter {i}: {c}/{n} within 3σ, median |z| {median:.3}");
            assert!(median > 0.1, "parameter {i}: sigmas far too large, median |z| {median}");
        }
    }

    #[test]
    fn noise_free_sigmas_shrink_away_from_floors_with_noise() {
        // Sanity of the standard errors: with zero floors, larger noise → larger sigmas.
        let s = AccumulatorSettings {
            sigma_v_floor_m_s: 0.0,
            sigma_psi_floor_rad: 0.0,
            sigma_lon_floor_m_s2: 0.0,
            sigma_lat_floor_m_s2: 0.0,
            ..Default::default()
        };
        let est = |noise: f64| {
            let mut h = TargetHistory::new(s);
            let mut r = rng();
            let p = mp(1.4, 0.0, 0.1, 0.1);
            for j in 0..=20 {
                let t = 0.1 * j as f64;
                let d = displacement(&p, t);
                let ne: f64 = StandardNormal.sample(&mut r);
                let nn: f64 = StandardNormal.sample(&mut r);
                h.push(t, [d[0] + noise * ne, d[1] + noise * nn]);
            }
            h.estimate(2.0).unwrap().sigma
        };
        let (lo, hi) = (est(0.01), est(0.05));
        assert!(hi.v0_m_s > lo.v0_m_s && hi.psi0_rad > lo.psi0_rad);
        assert!(hi.a_lon_m_s2 > lo.a_lon_m_s2 && hi.a_lat_m_s2 > lo.a_lat_m_s2);
    }

    #[test]
    fn window_evicts_old_samples() {
        let mut h = TargetHistory::new(AccumulatorSettings::default());
        for j in 0..=50 {
            h.push(0.1 * j as f64, [j as f64, 0.0]);
        }
        // Window [3.0, 5.0] at 10 Hz holds 21 samples (boundary up to rounding: 20–21).
        assert!(h.len() == 21 || h.len() == 20, "{}", h.len());
        assert_eq!(h.last_time(), Some(5.0));
        let first = h.samples.front().unwrap().t_s;
        assert!((3.0..3.0 + 0.1 + 1e-9).contains(&first), "{first}");
        // Capacity is not exceeded in steady state (no growth after the first window).
        let cap = h.samples.capacity();
        for j in 51..500 {
            h.push(0.1 * j as f64, [j as f64, 0.0]);
        }
        assert_eq!(h.samples.capacity(), cap);
        h.clear();
        assert!(h.is_empty() && h.estimate(0.0).is_none());
    }

    #[test]
    fn rejects_bad_samples() {
        let mut h = TargetHistory::new(AccumulatorSettings::default());
        h.push(1.0, [0.0, 0.0]);
        h.push(1.0, [1.0, 0.0]); // same time
        h.push(0.5, [1.0, 0.0]); // earlier
        h.push(f64::NAN, [1.0, 0.0]);
        h.push(2.0, [f64::INFINITY, 0.0]);
        assert_eq!(h.len(), 1);
        assert_eq!(h.last_time(), Some(1.0));
    }

    #[test]
    fn one_sample_is_position_only() {
        let mut h = TargetHistory::new(AccumulatorSettings::default());
        assert!(h.estimate(0.0).is_none());
        h.push(1.0, [3.0, 4.0]);
        let e = h.estimate(5.0).unwrap();
        let s = AccumulatorSettings::default();
        assert_eq!(e.pos_m, [3.0, 4.0]);
        assert_eq!(e.params, MotionParams::default());
        assert_eq!(e.sigma.v0_m_s, s.sigma_v_unknown_m_s);
        assert_eq!(e.sigma.psi0_rad, PI);
    }

    #[test]
    fn stationary_target_has_unknown_heading() {
        let mut h = TargetHistory::new(AccumulatorSettings::default());
        for j in 0..=20 {
            h.push(0.1 * j as f64, [5.0, -2.0]);
        }
        let e = h.estimate(2.0).unwrap();
        assert_eq!(e.pos_m, [5.0, -2.0]);
        assert_eq!(e.params.v0_m_s, 0.0);
        assert_eq!(e.params.a_lat_m_s2, 0.0);
        assert!(e.params.a_lon_m_s2.abs() <= 1e-12);
        assert_eq!(e.sigma.psi0_rad, PI);
    }

    /// Settings with the Kalman filter on (σ = `r`).
    fn kf(r: f64) -> AccumulatorSettings {
        AccumulatorSettings { meas_noise_m: r, ..Default::default() }
    }

    #[test]
    fn filter_settings_checked() {
        let bad = |s: AccumulatorSettings| s.validate().unwrap_err().field;
        let d = AccumulatorSettings::default();
        assert!(!d.filtered() && kf(0.3).filtered());
        assert_eq!(bad(AccumulatorSettings { meas_noise_m: -0.1, ..d }), "meas_noise_m");
        assert_eq!(bad(AccumulatorSettings { jerk_psd_m2_s5: 0.0, ..d }), "jerk_psd_m2_s5");
        assert_eq!(
            bad(AccumulatorSettings { sigma_v_init_m_s: f64::NAN, ..d }),
            "sigma_v_init_m_s"
        );
        assert_eq!(bad(AccumulatorSettings { sigma_a_init_m_s2: 0.0, ..d }), "sigma_a_init_m_s2");
    }

    #[test]
    fn filter_is_exact_on_noise_free_constant_acceleration_with_gaps() {
        // A Cartesian constant-acceleration track is the filter's own model: its error
        // decays geometrically to zero. 60 s at irregular times (0.1–0.4 s apart, as
        // with dropouts) from a uniform stream; tolerance 1e-6 on everything. The track
        // is straight (a ∥ v) so v₀, ψ₀, a_lon, a_lat are exact too; asked 0.3 s after
        // the last sample (prediction to "now").
        use rand::Rng;
        let mut r = rng();
        let (v0, a, psi) = (1.2, 0.05, 0.9_f64);
        let dir = [psi.sin(), psi.cos()];
        let at = |t: f64| {
            let s = v0 * t + 0.5 * a * t * t;
            [3.0 + s * dir[0], -2.0 + s * dir[1]]
        };
        let mut h = TargetHistory::new(kf(0.3));
        let mut t = 0.0;
        while t < 60.0 {
            h.push(t, at(t));
            t += r.random_range(0.1..0.4);
        }
        let t_last = h.last_time().unwrap();
        let e = h.estimate(t_last + 0.3).unwrap();
        let tn = t_last + 0.3;
        let p = at(tn);
        assert!((e.pos_m[0] - p[0]).abs() <= 1e-6 && (e.pos_m[1] - p[1]).abs() <= 1e-6, "{e:?}");
        assert!((e.params.v0_m_s - (v0 + a * tn)).abs() <= 1e-6, "{e:?}");
        assert!((e.params.psi0_rad - psi).abs() <= 1e-6, "{e:?}");
        assert!((e.params.a_lon_m_s2 - a).abs() <= 1e-6, "{e:?}");
        assert!(e.params.a_lat_m_s2.abs() <= 1e-6, "{e:?}");
        // A curved Cartesian track (a not along v): p, v and a exact to 1e-6.
        let acc = [0.2, -0.1];
        let at2 = |t: f64| [0.5 * t + 0.5 * acc[0] * t * t, 1.0 * t + 0.5 * acc[1] * t * t];
        let mut h = TargetHistory::new(kf(0.3));
        for j in 0..=300 {
            h.push(0.2 * f64::from(j), at2(0.2 * f64::from(j)));
        }
        let f = h.filter().unwrap();
        let (ve, vn) = (0.5 + acc[0] * 60.0, 1.0 + acc[1] * 60.0);
        assert!((f.east[1] - ve).abs() <= 1e-6 && (f.north[1] - vn).abs() <= 1e-6, "{f:?}");
        assert!((f.east[2] - acc[0]).abs() <= 1e-6 && (f.north[2] - acc[1]).abs() <= 1e-6);
        let e = h.estimate(60.0).unwrap();
        let (t_hat, a_vec) = ([ve / ve.hypot(vn), vn / ve.hypot(vn)], acc);
        let a_lat = a_vec[0] * t_hat[1] - a_vec[1] * t_hat[0];
        assert!((e.params.a_lat_m_s2 - a_lat).abs() <= 1e-6, "{e:?} {a_lat}");
        assert_eq!(f.updates, 301);
    }

    /// Speed estimates at t = 10 s of a 1.4 m/s walker measured at 5 Hz with σ = 0.3 m
    /// and 5 % dropouts, one per seed: (filter, finite differences).
    fn noisy_speeds(seeds: u64) -> (Vec<f64>, Vec<f64>) {
        use rand::Rng;
        let p = mp(1.4, 0.5, 0.0, 0.0);
        let (mut kf_v, mut fd_v) = (Vec::new(), Vec::new());
        for seed in 0..seeds {
            let mut r = ChaCha8Rng::seed_from_u64(100 + seed);
            let mut hk = TargetHistory::new(kf(0.3));
            let mut hd = TargetHistory::new(AccumulatorSettings::default());
            for j in 0..=50 {
                let t = 0.2 * f64::from(j);
                let d = displacement(&p, t);
                let ne: f64 = StandardNormal.sample(&mut r);
                let nn: f64 = StandardNormal.sample(&mut r);
                if r.random::<f64>() < 0.05 {
                    continue;
                }
                let z = [d[0] + 0.3 * ne, d[1] + 0.3 * nn];
                hk.push(t, z);
                hd.push(t, z);
            }
            kf_v.push(hk.estimate(10.0).unwrap().params.v0_m_s);
            fd_v.push(hd.estimate(10.0).unwrap().params.v0_m_s);
        }
        (kf_v, fd_v)
    }

    fn mean_std(v: &[f64]) -> (f64, f64) {
        let n = v.len() as f64;
        let m = v.iter().sum::<f64>() / n;
        (m, (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt())
    }

    #[test]
    fn filter_reduces_the_speed_error_of_noisy_tracks() {
        // 300 seeds. Finite differences: speed noise ~0.3·√2/0.2 ≈ 2 m/s per difference,
        // biased up by |Δp|; the filter averages over its memory. Measured (seeds
        // 100..400): see the eprintln; asserted: the filter's RMS error is below a
        // quarter of the differences' and its bias within 0.15 m/s.
        let (kf_v, fd_v) = noisy_speeds(300);
        let rms =
            |v: &[f64]| (v.iter().map(|x| (x - 1.4).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        let (m_kf, s_kf) = mean_std(&kf_v);
        let (m_fd, s_fd) = mean_std(&fd_v);
        eprintln!(
            "filter: mean {m_kf:.3} std {s_kf:.3} rms {:.3}; differences: mean {m_fd:.3} std {s_fd:.3} rms {:.3}",
            rms(&kf_v),
            rms(&fd_v)
        );
        assert!(rms(&kf_v) < 0.25 * rms(&fd_v));
        assert!((m_kf - 1.4).abs() <= 0.15, "{m_kf}");
    }

    #[test]
    fn filter_sigmas_match_its_errors() {
        // The reported σ_v (floors off) against the spread of the speed over seeds:
        // within a factor 1.5 either way (the speed is |v| of a 2-D Gaussian, nearly
        // Gaussian at 1.4 m/s ≫ σ).
        let s = AccumulatorSettings { sigma_v_floor_m_s: 0.0, ..kf(0.3) };
        let p = mp(1.4, 0.5, 0.0, 0.0);
        let mut v = Vec::new();
        let mut sig = 0.0;
        for seed in 0..300 {
            let mut r = ChaCha8Rng::seed_from_u64(seed);
            let mut h = TargetHistory::new(s);
            for j in 0..=50 {
                let t = 0.2 * f64::from(j);
                let d = displacement(&p, t);
                let ne: f64 = StandardNormal.sample(&mut r);
                let nn: f64 = StandardNormal.sample(&mut r);
                h.push(t, [d[0] + 0.3 * ne, d[1] + 0.3 * nn]);
            }
            let e = h.estimate(10.0).unwrap();
            v.push(e.params.v0_m_s);
            sig = e.sigma.v0_m_s; // the same every seed (P depends on the times only)
        }
        let (_, sd) = mean_std(&v);
        eprintln!("σ_v reported {sig:.3}, measured {sd:.3}");
        assert!(sig / sd < 1.5 && sd / sig < 1.5, "{sig} vs {sd}");
    }

    #[test]
    fn filter_position_only_until_min_samples_and_clear_resets() {
        let mut h = TargetHistory::new(kf(0.3));
        for j in 0..3 {
            h.push(f64::from(j), [f64::from(j), 0.0]);
        }
        let e = h.estimate(2.0).unwrap();
        assert_eq!(e.params, MotionParams::default());
        assert_eq!(e.sigma.psi0_rad, PI);
        h.push(3.0, [3.0, 0.0]);
        assert!(h.estimate(3.0).unwrap().params.v0_m_s > 0.0);
        h.clear();
        assert!(h.filter().is_none() && h.estimate(3.0).is_none());
        // A standing target: heading unknown, no accelerations.
        let mut h = TargetHistory::new(kf(0.3));
        for j in 0..=50 {
            h.push(0.2 * f64::from(j), [5.0, -2.0]);
        }
        let e = h.estimate(10.0).unwrap();
        assert!((e.pos_m[0] - 5.0).abs() < 1e-9 && (e.pos_m[1] + 2.0).abs() < 1e-9);
        assert_eq!(e.sigma.psi0_rad, PI);
        assert_eq!((e.params.a_lon_m_s2, e.params.a_lat_m_s2), (0.0, 0.0));
    }

    #[test]
    fn wrap_pi_range() {
        for &a in &[-10.0, -PI, -3.0, 0.0, 3.0, PI, 10.0, 7.0 * PI] {
            let w = wrap_pi(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!(((a - w) / (2.0 * PI) - ((a - w) / (2.0 * PI)).round()).abs() <= 1e-12);
        }
    }
}
