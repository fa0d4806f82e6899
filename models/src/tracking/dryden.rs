//! Dryden turbulence, the low-altitude form of MIL-F-8785C (also in MIL-HDBK-1797), on
//! top of a mean wind (`docs/tracking.md`, "Wind and turbulence").
//!
//! **Intensities** from the wind speed at 20 ft, W₂₀ (light 15 kt, moderate 30 kt,
//! severe 45 kt), and the altitude h in feet (clamped to the form's range 10–1000 ft):
//!
//! ```text
//! σ_w = 0.1 W₂₀,    σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4
//! L_w = h,          L_u = L_v = h / (0.177 + 0.000823 h)^1.2          (feet)
//! ```
//!
//! **Spectra** (one-sided, temporal frequency ω in rad/s, V the airspeed; frozen
//! turbulence: the spatial field is swept past the vehicle at V, so ω = V Ω):
//!
//! ```text
//! Φ_u(ω) = σ_u² (2 L_u / (π V)) / (1 + (L_u ω / V)²)
//! Φ_v(ω) = σ_v² (L_v / (π V)) (1 + 3 (L_v ω / V)²) / (1 + (L_v ω / V)²)²     (w: L_w, σ_w)
//! ```
//!
//! each with ∫₀^∞ Φ dω = σ². **Filters**: with T = L/V, u is a first-order
//! Gauss–Markov process, u̇ = −u/T + noise; v (and w) is white noise of intensity
//! q = σ²/T through T (1 + √3 T s)/(1 + T s)², realized as the chain
//! ẋ₁ = −x₁/T + n, ẋ₂ = (x₁ − x₂)/T, y = √3 x₁ + (1 − √3) x₂ (its variance is q T = σ²).
//! Both are **discretized exactly** for the step h (transition e^{A h} and the
//! integrated noise covariance ∫₀ʰ e^{A s} B q Bᵀ e^{Aᵀ s} ds in closed form), so the
//! sampled sequence has the continuous process's statistics for any h while T holds.
//! When T changes (altitude, airspeed) the new T applies from the next step.
//!
//! **Axes**: u along the mean wind's horizontal direction (east when the mean is zero),
//! v horizontal and 90° to its left, w up.
//!
//! **Hover** (the airspeed that sets T): V = |w_mean − v_vehicle|, floored at
//! [`DrydenParams::airspeed_floor_m_s`]. Frozen turbulence assumes the vehicle moves
//! through the air much faster than the gusts evolve; a hovering multirotor does not,
//! so at low airspeed the model is an assumption — the gusts become slow (T = L/V of
//! tens of seconds at a few m/s), which is the conservative reading for a tracker (a
//! slowly wandering wind its observer must follow).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::SettingsError;
use crate::error::{in_range, non_negative};

/// Metres per foot.
const FT: f64 = 0.3048;
/// Metres per second per knot.
const KT: f64 = 1852.0 / 3600.0;

/// Severity of the turbulence (MIL-F-8785C low altitude: the wind speed at 20 ft).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Turbulence {
    /// No turbulence: the mean wind only.
    None,
    /// W₂₀ = 15 kt.
    Light,
    /// W₂₀ = 30 kt.
    Moderate,
    /// W₂₀ = 45 kt.
    Severe,
}

impl Turbulence {
    /// Every severity, in order.
    pub const ALL: [Self; 4] = [Self::None, Self::Light, Self::Moderate, Self::Severe];

    /// The wind speed at 20 ft that sets the intensities, m/s.
    #[must_use]
    pub fn w20_m_s(self) -> f64 {
        KT * match self {
            Self::None => 0.0,
            Self::Light => 15.0,
            Self::Moderate => 30.0,
            Self::Severe => 45.0,
        }
    }

    /// The name (`none`, `light`, `moderate`, `severe`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Light => "light",
            Self::Moderate => "moderate",
            Self::Severe => "severe",
        }
    }

    /// The severity of a name, `None` if the name is not one.
    #[must_use]
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.name() == s)
    }
}

/// Settings of the gust model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenParams {
    /// Wind speed at 20 ft that sets the intensities, m/s (default light: 15 kt).
    pub w20_m_s: f64,
    /// Floor of the airspeed that sets the filters' time constants, m/s (default 1).
    pub airspeed_floor_m_s: f64,
}

impl Default for DrydenParams {
    fn default() -> Self {
        Self { w20_m_s: Turbulence::Light.w20_m_s(), airspeed_floor_m_s: 1.0 }
    }
}

impl DrydenParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        non_negative("w20_m_s", self.w20_m_s)?;
        in_range("airspeed_floor_m_s", self.airspeed_floor_m_s, 0.1, 100.0)
    }
}

/// Intensities and scale lengths at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// σ_u, σ_v, σ_w, m/s.
    pub sigma_m_s: [f64; 3],
    /// L_u, L_v, L_w, m.
    pub length_m: [f64; 3],
}

/// MIL-F-8785C low-altitude intensities and scale lengths for W₂₀ and altitude
/// `altitude_m` (clamped to 10–1000 ft).
#[must_use]
pub fn scales(w20_m_s: f64, altitude_m: f64) -> Scales {
    let h = (altitude_m / FT).clamp(10.0, 1000.0);
    let d = 0.177 + 0.000823 * h;
    let sw = 0.1 * w20_m_s;
    let su = sw / d.powf(0.4);
    let lu = h / d.powf(1.2) * FT;
    Scales { sigma_m_s: [su, su, sw], length_m: [lu, lu, h * FT] }
}

/// Φ_u(ω): one-sided PSD of the longitudinal gust, (m/s)² per rad/s.
#[must_use]
pub fn psd_longitudinal(omega_rad_s: f64, sigma_m_s: f64, length_m: f64, airspeed_m_s: f64) -> f64 {
    let t = length_m / airspeed_m_s;
    sigma_m_s * sigma_m_s * 2.0 * t / std::f64::consts::PI / (1.0 + (t * omega_rad_s).powi(2))
}

/// Φ_v(ω) (and Φ_w with L_w, σ_w): one-sided PSD of a transverse gust, (m/s)² per rad/s.
#[must_use]
pub fn psd_transverse(omega_rad_s: f64, sigma_m_s: f64, length_m: f64, airspeed_m_s: f64) -> f64 {
    let t = length_m / airspeed_m_s;
    let x = (t * omega_rad_s).powi(2);
    sigma_m_s * sigma_m_s * t / std::f64::consts::PI * (1.0 + 3.0 * x) / (1.0 + x).powi(2)
}

/// I_k = ∫₀ʰ s^k e^{−a s} ds for k = 0, 1, 2 (series for small a h, closed form above).
fn moments(a: f64, h: f64) -> [f64; 3] {
    let x = a * h;
    if x < 0.5 {
        // ∫₀ʰ s^k e^{−a s} ds = Σ_n (−a)^n h^{n+k+1} / (n! (n+k+1)); 30 terms: < 1e-18 rel.
        let mut out = [0.0; 3];
        for (k, o) in out.iter_mut().enumerate() {
            let mut term = h.powi(k as i32 + 1); // (−a)^n h^{n+k+1} / n!
            for n in 0..30 {
                *o += term / (n + k + 1) as f64;
                term *= -x / (n + 1) as f64;
            }
        }
        out
    } else {
        let e = (-x).exp();
        [
            (1.0 - e) / a,
            (1.0 - e * (1.0 + x)) / (a * a),
            (2.0 - e * (x * x + 2.0 * x + 2.0)) / (a * a * a),
        ]
    }
}

/// The Dryden gust generator: three filters driven by a seeded generator.
#[derive(Debug, Clone)]
pub struct Dryden {
    params: DrydenParams,
    rng: ChaCha8Rng,
    /// Longitudinal gust, m/s.
    u: f64,
    /// Lateral chain (x₁, x₂).
    v: [f64; 2],
    /// Vertical chain (x₁, x₂).
    w: [f64; 2],
    started: bool,
}

impl Dryden {
    /// A generator with every gust at zero until its first step draws the stationary
    /// initial state.
    pub fn new(params: DrydenParams, seed: u64) -> Result<Self, SettingsError> {
        params.validate()?;
        Ok(Self {
            params,
            rng: ChaCha8Rng::seed_from_u64(seed),
            u: 0.0,
            v: [0.0; 2],
            w: [0.0; 2],
            started: false,
        })
    }

    /// The settings.
    #[must_use]
    pub fn params(&self) -> &DrydenParams {
        &self.params
    }

    /// The gust (u, v, w): along the mean wind, to its left, up, m/s.
    #[must_use]
    pub fn gust_m_s(&self) -> [f64; 3] {
        let y = |c: [f64; 2]| 3f64.sqrt() * c[0] + (1.0 - 3f64.sqrt()) * c[1];
        [self.u, y(self.v), y(self.w)]
    }

    /// The filter states (u, v₁, v₂, w₁, w₂), whether the stationary state was drawn,
    /// and the generator's word position (for FMU state serialization).
    #[must_use]
    pub fn snapshot(&self) -> ([f64; 5], bool, u128) {
        (
            [self.u, self.v[0], self.v[1], self.w[0], self.w[1]],
            self.started,
            self.rng.get_word_pos(),
        )
    }

    /// Restores a [`Dryden::snapshot`] into a generator of the same seed.
    pub fn restore(&mut self, x: [f64; 5], started: bool, word_pos: u128) {
        self.u = x[0];
        self.v = [x[1], x[2]];
        self.w = [x[3], x[4]];
        self.started = started;
        self.rng.set_word_pos(word_pos);
    }

    fn normal(&mut self) -> f64 {
        StandardNormal.sample(&mut self.rng)
    }

    /// Draws the stationary state for the scales at `altitude_m`, `airspeed_m_s` (the
    /// first call of [`Dryden::step`] does it; later calls keep the state).
    pub fn start(&mut self, altitude_m: f64, airspeed_m_s: f64) {
        if self.started {
            return;
        }
        self.started = true;
        // The stationary state depends on the intensities only (not on T).
        let _ = airspeed_m_s;
        let sc = scales(self.params.w20_m_s, altitude_m);
        self.u = sc.sigma_m_s[0] * self.normal();
        for (axis, i) in [(0usize, 1usize), (1, 2)] {
            // Stationary covariance of the chain for q = σ²/T: P = q T [[1/2, 1/4], [1/4, 1/4]]
            // (from A P + P Aᵀ + B q Bᵀ = 0), so y has variance q T = σ².
            let s2 = sc.sigma_m_s[i].powi(2);
            let (p11, p12, p22) = (0.5 * s2, 0.25 * s2, 0.25 * s2);
            let l11 = p11.sqrt();
            let l21 = if l11 > 0.0 { p12 / l11 } else { 0.0 };
            let l22 = (p22 - l21 * l21).max(0.0).sqrt();
            let (n1, n2) = (self.normal(), self.normal());
            let c = [l11 * n1, l21 * n1 + l22 * n2];
            if axis == 0 {
                self.v = c;
            } else {
                self.w = c;
            }
        }
    }

    /// Advances the gusts by `h_s` with the scales of `altitude_m` and the airspeed
    /// `airspeed_m_s` (floored) held over the step.
    pub fn step(&mut self, h_s: f64, altitude_m: f64, airspeed_m_s: f64) {
        self.start(altitude_m, airspeed_m_s);
        if h_s <= 0.0 {
            return;
        }
        let sc = scales(self.params.w20_m_s, altitude_m);
        let vel = airspeed_m_s.max(self.params.airspeed_floor_m_s);
        // u: first-order Gauss–Markov, exact.
        let tu = sc.length_m[0] / vel;
        let a = (-h_s / tu).exp();
        let n = self.normal();
        self.u = a * self.u + sc.sigma_m_s[0] * (1.0 - a * a).max(0.0).sqrt() * n;
        for i in [1usize, 2] {
            let t = sc.length_m[i] / vel;
            let q = sc.sigma_m_s[i].powi(2) / t;
            let e = (-h_s / t).exp();
            let [i0, i1, i2] = moments(2.0 / t, h_s);
            let (q11, q12, q22) = (q * i0, q * i1 / t, q * i2 / (t * t));
            let l11 = q11.sqrt();
            let l21 = if l11 > 0.0 { q12 / l11 } else { 0.0 };
            let l22 = (q22 - l21 * l21).max(0.0).sqrt();
            let (n1, n2) = (self.normal(), self.normal());
            let x = if i == 1 { self.v } else { self.w };
            // e^{A h} = e^{−h/T} [[1, 0], [h/T, 1]].
            let next = [e * x[0] + l11 * n1, e * (h_s / t * x[0] + x[1]) + l21 * n1 + l22 * n2];
            if i == 1 {
                self.v = next;
            } else {
                self.w = next;
            }
        }
    }
}

/// The wind in I: the mean `mean_m_s` plus the gust (u, v, w) in the mean wind's axes.
#[must_use]
pub fn wind_in_inertial(mean_m_s: [f64; 3], gust_m_s: [f64; 3]) -> [f64; 3] {
    let n = mean_m_s[0].hypot(mean_m_s[1]);
    let d = if n > 1e-12 { [mean_m_s[0] / n, mean_m_s[1] / n] } else { [1.0, 0.0] };
    let left = [-d[1], d[0]];
    let [u, v, w] = gust_m_s;
    [mean_m_s[0] + u * d[0] + v * left[0], mean_m_s[1] + u * d[1] + v * left[1], mean_m_s[2] + w]
}

/// The mean wind vector in I for a speed and the direction it blows **from**, clockwise
/// from north (the meteorological convention: 270° is a west wind, blowing east).
#[must_use]
pub fn mean_wind_from(speed_m_s: f64, from_direction_deg: f64) -> [f64; 3] {
    let (s, c) = from_direction_deg.to_radians().sin_cos();
    [-speed_m_s * s, -speed_m_s * c, 0.0]
}

/// The airspeed that sets the filters: |mean wind − vehicle velocity| (the vehicle
/// moves through the mean air mass; the gust itself is left out).
#[must_use]
pub fn airspeed_m_s(mean_m_s: [f64; 3], vehicle_vel_m_s: [f64; 3]) -> f64 {
    let d = [
        mean_m_s[0] - vehicle_vel_m_s[0],
        mean_m_s[1] - vehicle_vel_m_s[1],
        mean_m_s[2] - vehicle_vel_m_s[2],
    ];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn scales_follow_the_low_altitude_form() {
        // At 100 ft: d = 0.177 + 0.0823 = 0.2593; light W20 = 15 kt.
        let sc = scales(Turbulence::Light.w20_m_s(), 100.0 * FT);
        let sw = 0.1 * 15.0 * KT;
        assert_relative_eq!(sc.sigma_m_s[2], sw, max_relative = 1e-12);
        assert_relative_eq!(sc.sigma_m_s[0], sw / 0.2593f64.powf(0.4), max_relative = 1e-12);
        assert_relative_eq!(sc.length_m[2], 100.0 * FT, max_relative = 1e-12);
        assert_relative_eq!(sc.length_m[0], 100.0 / 0.2593f64.powf(1.2) * FT, max_relative = 1e-12);
        // The form's range: below 10 ft, the 10 ft values.
        assert_eq!(scales(7.7, 0.5), scales(7.7, 10.0 * FT));
    }

    #[test]
    fn spectra_integrate_to_the_variance() {
        // ∫₀^∞ Φ dω = σ² (trapezoid on ω = tan(x)/T, x ∈ [0, π/2)).
        let (s, l, v) = (1.3, 40.0, 5.0);
        let t = l / v;
        let n = 200_000;
        for f in [psd_longitudinal, psd_transverse] {
            let mut acc = 0.0;
            for k in 0..n {
                let x = (k as f64 + 0.5) / n as f64 * std::f64::consts::FRAC_PI_2;
                let w = x.tan() / t;
                let dw = (1.0 + x.tan().powi(2)) / t * std::f64::consts::FRAC_PI_2 / n as f64;
                acc += f(w, s, l, v) * dw;
            }
            assert_relative_eq!(acc, s * s, max_relative = 1e-6);
        }
    }

    #[test]
    fn moments_series_and_closed_form_agree_at_the_switch() {
        let h = 0.1;
        let lo = moments(4.999_999 / 1.0, h);
        let hi = moments(5.000_001, h);
        for k in 0..3 {
            assert_relative_eq!(lo[k], hi[k], max_relative = 1e-5);
        }
    }

    /// Averaged periodogram (Welch: Hann window, 50 % overlap) of `x` at the bins
    /// `bins` of segments of length `n`, one-sided, per rad/s.
    fn welch(x: &[f64], n: usize, h: f64, bins: std::ops::Range<usize>) -> Vec<f64> {
        let win: Vec<f64> = (0..n)
            .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
            .collect();
        let u: f64 = win.iter().map(|w| w * w).sum();
        // Window × twiddle per bin, computed once.
        let tw: Vec<Vec<(f64, f64)>> = bins
            .clone()
            .map(|b| {
                let w = 2.0 * std::f64::consts::PI * b as f64 / n as f64;
                (0..n)
                    .map(|i| {
                        let (sn, cs) = (w * i as f64).sin_cos();
                        (win[i] * cs, win[i] * sn)
                    })
                    .collect()
            })
            .collect();
        let mut acc = vec![0.0; bins.len()];
        let mut segs = 0;
        let mut start = 0;
        while start + n <= x.len() {
            let seg = &x[start..start + n];
            let mean = seg.iter().sum::<f64>() / n as f64;
            for (j, t) in tw.iter().enumerate() {
                let (mut re, mut im) = (0.0, 0.0);
                for (s, (c, sn)) in seg.iter().zip(t) {
                    re += (s - mean) * c;
                    im += (s - mean) * sn;
                }
                acc[j] += re * re + im * im;
            }
            segs += 1;
            start += n / 2;
        }
        // One-sided PSD per Hz is 2 h |X|² / U; per rad/s divide by 2π.
        acc.iter().map(|a| a / segs as f64 * 2.0 * h / u / (2.0 * std::f64::consts::PI)).collect()
    }

    #[test]
    fn sampled_spectra_match_the_analytic_psd_over_a_decade() {
        // Fixed scales (altitude 30 m, airspeed 20 m/s: T_u ≈ 4.8 s, T_w = 1.5 s),
        // h = 0.05 s. Welch over segments of 2048 samples (102 s, bins of 0.0098 Hz),
        // 50 % overlap, about 310 segments; compared in bands of 8 bins over the decade
        // 0.03–0.3 Hz (ω ≈ 0.2–2 rad/s, across the knee of every spectrum). The
        // estimate's relative standard error per band is ≈ 1/√(8·310·0.7) ≈ 2.4 %, so
        // 10 % is 4σ; the long segments keep the window's leakage bias below 1 %.
        let (alt, vel, h) = (30.0, 20.0, 0.05);
        let mut d = Dryden::new(DrydenParams::default(), 11).unwrap();
        let n_samples = 320_000;
        let mut rec = [vec![], vec![], vec![]];
        for _ in 0..n_samples {
            d.step(h, alt, vel);
            let g = d.gust_m_s();
            for k in 0..3 {
                rec[k].push(g[k]);
            }
        }
        let sc = scales(DrydenParams::default().w20_m_s, alt);
        let n = 2048;
        let df = 1.0 / (n as f64 * h);
        let (b0, b1) = ((0.03 / df).round() as usize, (0.3 / df).round() as usize + 1);
        for k in 0..3 {
            let est = welch(&rec[k], n, h, b0..b1);
            let mut worst = 0.0f64;
            for band in est.chunks(8).zip((b0..b1).collect::<Vec<_>>().chunks(8)) {
                let (e, bs) = band;
                let e_mean = e.iter().sum::<f64>() / e.len() as f64;
                let a_mean = bs
                    .iter()
                    .map(|b| {
                        let w = 2.0 * std::f64::consts::PI * *b as f64 * df;
                        if k == 0 {
                            psd_longitudinal(w, sc.sigma_m_s[0], sc.length_m[0], vel)
                        } else {
                            psd_transverse(w, sc.sigma_m_s[k], sc.length_m[k], vel)
                        }
                    })
                    .sum::<f64>()
                    / bs.len() as f64;
                worst = worst.max((e_mean / a_mean - 1.0).abs());
            }
            eprintln!("axis {k}: worst band off by {:.1} %", 100.0 * worst);
            assert!(worst < 0.10, "axis {k}: worst band off by {:.1} %", 100.0 * worst);
            // And the variance is σ².
            let var = rec[k].iter().map(|x| x * x).sum::<f64>() / n_samples as f64;
            assert_relative_eq!(var, sc.sigma_m_s[k].powi(2), max_relative = 0.1);
        }
    }

    #[test]
    fn same_seed_same_gusts_and_none_is_calm() {
        let run = |seed| {
            let mut d = Dryden::new(DrydenParams::default(), seed).unwrap();
            (0..100)
                .map(|_| {
                    d.step(0.01, 20.0, 3.0);
                    d.gust_m_s()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5), run(6));
        let mut calm = Dryden::new(DrydenParams { w20_m_s: 0.0, ..Default::default() }, 1).unwrap();
        calm.step(0.01, 20.0, 3.0);
        assert_eq!(calm.gust_m_s(), [0.0; 3]);
    }

    #[test]
    fn mean_wind_convention_and_axes() {
        // A west wind (from 270°) blows east.
        let m = mean_wind_from(3.0, 270.0);
        assert_relative_eq!(m[0], 3.0, epsilon = 1e-12);
        assert_relative_eq!(m[1], 0.0, epsilon = 1e-12);
        // u along the mean, v to its left (north for an east-blowing wind), w up.
        let w = wind_in_inertial(m, [1.0, 2.0, 0.5]);
        assert_relative_eq!(w[0], 4.0, epsilon = 1e-12);
        assert_relative_eq!(w[1], 2.0, epsilon = 1e-12);
        assert_relative_eq!(w[2], 0.5, epsilon = 1e-12);
        assert_relative_eq!(airspeed_m_s(m, [1.0, 0.0, 0.0]), 2.0, epsilon = 1e-12);
    }
}
