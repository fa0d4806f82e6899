//! Particle prediction of a target's location over the planning horizon (tracking.md
//! §3, paper Eqs. 27–31).
//!
//! Every planning step, N_p particles start at the estimated position (they are
//! regenerated, not resampled). Particle j draws, **in this order**, four standard
//! normals z₁…z₄ from the caller's generator and sets
//!
//! ```text
//! ã_lon = a_lon + σ_lon z₁,  ã_lat = a_lat + σ_lat z₂,  ṽ₀ = v₀ + σ_v z₃,  ψ̃₀ = ψ₀ + σ_ψ z₄
//! ```
//!
//! (particles in index order, so the draws are 4 N_p normals, particle-major). Each
//! particle follows the closed-form motion of [`crate::target_motion`] (with its
//! v → 0 guards) to the K step times kΔt, k = 1…K. The prediction is the particle mean
//! and the sample covariance (divisor N_p − 1) at each step, computed in two passes
//! over stored positions for accuracy. The same generator state gives bit-identical
//! output.
//!
//! **Speed.** The closed form is evaluated step to step: from the state (v, w = e^{iψ},
//! position) at t_k the piece to t_{k+1} is, with s = a Δt/(2v + aΔt), τ = ∫dt/v =
//! 2Δt/(2v + aΔt) · atanh(s)/s, δ = a_lat τ, c = 2a + i a_lat,
//!
//! ```text
//! Δp = w · [ (v₁² − v²) + v₁² (e^{iδ} − 1) ] / c,   w₁ = w e^{iδ},   v₁ = v + aΔt
//! ```
//!
//! which is exactly [`crate::target_motion::MotionState::advance`] rearranged. In the
//! common case (speed above the turn floor for the whole step, |s| ≤ 0.1, |δ| ≤ 0.5)
//! atanh(s)/s, sin δ and cos δ − 1 are short Taylor polynomials (truncation below
//! 10⁻¹⁶ relative) evaluated for blocks of particles at once (the compiler vectorizes
//! them); any particle outside that case for a step (turn floor crossed, stopped,
//! straight, extreme values) takes the general closed form for that step instead.

use rand::Rng;
use rand_distr::StandardNormal;

use crate::SettingsError;
use crate::accumulator::MotionEstimate;
use crate::error::positive;
use crate::target_motion::{MotionParams, MotionState, STRAIGHT_ACCEL_TINY_M_S2, TURN_SPEED_MIN_M_S};

/// Settings of the particle predictor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParticleSettings {
    /// Number of particles per target, N_p ≥ 1 (default 200).
    pub n_particles: usize,
    /// Number of horizon steps, K ≥ 1 (default 25).
    pub horizon_steps: usize,
    /// Step length Δt, s (default 0.2; H = K Δt = 5 s).
    pub dt_s: f64,
}

impl Default for ParticleSettings {
    fn default() -> Self {
        Self { n_particles: 200, horizon_steps: 25, dt_s: 0.2 }
    }
}

impl ParticleSettings {
    /// Checks every field (at most 10⁶ particles and 10⁴ steps).
    pub fn validate(&self) -> Result<(), SettingsError> {
        if !(1..=1_000_000).contains(&self.n_particles) {
            return Err(SettingsError::new("n_particles", self.n_particles, "must be in [1, 1e6]"));
        }
        if !(1..=10_000).contains(&self.horizon_steps) {
            return Err(SettingsError::new(
                "horizon_steps",
                self.horizon_steps,
                "must be in [1, 1e4]",
            ));
        }
        positive("dt_s", self.dt_s)
    }
}

/// Predicted location of one target at the K step times Δt, 2Δt, …, KΔt.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TargetPrediction {
    /// Particle mean (east, north), m, per step.
    pub mean_m: Vec<[f64; 2]>,
    /// Particle covariance [xx, xy, yy], m², per step.
    pub cov_m2: Vec<[f64; 3]>,
}

impl TargetPrediction {
    /// An empty prediction with room for `steps` steps.
    #[must_use]
    pub fn with_capacity(steps: usize) -> Self {
        Self { mean_m: Vec::with_capacity(steps), cov_m2: Vec::with_capacity(steps) }
    }

    /// Number of steps.
    #[must_use]
    pub fn len(&self) -> usize {
        self.mean_m.len()
    }

    /// True when there are no steps.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.mean_m.is_empty()
    }

    /// Spread at step index `k` (0-based, i.e. time (k+1)Δt): √(trace of the
    /// covariance), m. None when `k` is out of range.
    #[must_use]
    pub fn spread_m(&self, k: usize) -> Option<f64> {
        self.cov_m2.get(k).map(|c| (c[0] + c[2]).max(0.0).sqrt())
    }
}

/// Particles per block in the vectorized kernel.
const LANES: usize = 4;
/// Largest |s| = |aΔt/(2v + aΔt)| for the polynomial path.
const S_MAX: f64 = 0.1;
/// Largest |δ| (heading change per step, rad) for the polynomial path.
const DELTA_MAX: f64 = 0.5;

/// Regenerates particles and predicts target locations; holds the scratch buffers so
/// that [`ParticlePredictor::predict`] does not allocate.
#[derive(Debug, Clone)]
pub struct ParticlePredictor {
    settings: ParticleSettings,
    /// Particle displacements, step-major: index k N_p + j.
    xs: Vec<f64>,
    ys: Vec<f64>,
}

/// SoA state of one block of particles.
#[derive(Debug, Clone, Copy, Default)]
struct Block {
    a: [f64; LANES],
    a_lat: [f64; LANES],
    adt: [f64; LANES],
    inv_c_re: [f64; LANES],
    inv_c_im: [f64; LANES],
    general: [bool; LANES],
    v: [f64; LANES],
    psi: [f64; LANES],
    w_re: [f64; LANES],
    w_im: [f64; LANES],
    x: [f64; LANES],
    y: [f64; LANES],
}

impl ParticlePredictor {
    /// A predictor for `settings` (validated).
    pub fn new(settings: ParticleSettings) -> Result<Self, SettingsError> {
        settings.validate()?;
        let n = settings.n_particles * settings.horizon_steps;
        Ok(Self { settings, xs: vec![0.0; n], ys: vec![0.0; n] })
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &ParticleSettings {
        &self.settings
    }

    /// Draws the particles for `est` from `rng` (4 N_p standard normals, order in the
    /// module doc), propagates them and writes mean and covariance per step to `out`
    /// (resized to K entries; no allocation once `out` has the capacity).
    pub fn predict<R: Rng + ?Sized>(
        &mut self,
        est: &MotionEstimate,
        rng: &mut R,
        out: &mut TargetPrediction,
    ) {
        let n = self.settings.n_particles;
        let k_steps = self.settings.horizon_steps;
        let dt = self.settings.dt_s;
        let p = &est.params;
        let sg = &est.sigma;
        let (w0_im, w0_re) = p.psi0_rad.sin_cos();
        let mut j0 = 0;
        while j0 < n {
            let lanes = LANES.min(n - j0);
            let mut b = Block::default();
            for l in 0..LANES {
                // Padding lanes (l ≥ lanes) copy lane 0's draws; their results are unused.
                if l < lanes {
                    let z: [f64; 4] = [
                        rng.sample(StandardNormal),
                        rng.sample(StandardNormal),
                        rng.sample(StandardNormal),
                        rng.sample(StandardNormal),
                    ];
                    init_lane(&mut b, l, p, sg, z, dt, [w0_re, w0_im]);
                } else {
                    copy_lane(&mut b, 0, l);
                }
            }
            for k in 0..k_steps {
                step_block(&mut b, dt);
                let row = k * n + j0;
                self.xs[row..row + lanes].copy_from_slice(&b.x[..lanes]);
                self.ys[row..row + lanes].copy_from_slice(&b.y[..lanes]);
            }
            j0 += lanes;
        }
        out.mean_m.clear();
        out.cov_m2.clear();
        let inv_n = 1.0 / n as f64;
        let inv_n1 = if n > 1 { 1.0 / (n - 1) as f64 } else { 0.0 };
        for k in 0..k_steps {
            let xs = &self.xs[k * n..(k + 1) * n];
            let ys = &self.ys[k * n..(k + 1) * n];
            let mx = xs.iter().sum::<f64>() * inv_n;
            let my = ys.iter().sum::<f64>() * inv_n;
            let (mut cxx, mut cxy, mut cyy) = (0.0, 0.0, 0.0);
            for (&x, &y) in xs.iter().zip(ys) {
                let (dx, dy) = (x - mx, y - my);
                cxx += dx * dx;
                cxy += dx * dy;
                cyy += dy * dy;
            }
            out.mean_m.push([est.pos_m[0] + mx, est.pos_m[1] + my]);
            out.cov_m2.push([cxx * inv_n1, cxy * inv_n1, cyy * inv_n1]);
        }
    }
}

/// Sets lane `l` of `b` from the estimate and the four standard normals `z`.
fn init_lane(
    b: &mut Block,
    l: usize,
    p: &MotionParams,
    sg: &crate::accumulator::MotionSigma,
    z: [f64; 4],
    dt: f64,
    w0: [f64; 2],
) {
    let a = p.a_lon_m_s2 + sg.a_lon_m_s2 * z[0];
    let a_lat = p.a_lat_m_s2 + sg.a_lat_m_s2 * z[1];
    let v0 = p.v0_m_s + sg.v0_m_s * z[2];
    let dpsi = sg.psi0_rad * z[3];
    b.a[l] = a;
    b.a_lat[l] = a_lat;
    b.adt[l] = a * dt;
    let c2 = 4.0 * a * a + a_lat * a_lat;
    b.general[l] = !(a.abs() + a_lat.abs() >= STRAIGHT_ACCEL_TINY_M_S2 && c2.is_finite());
    let inv = 1.0 / c2;
    b.inv_c_re[l] = 2.0 * a * inv;
    b.inv_c_im[l] = -a_lat * inv;
    b.v[l] = if v0 < 0.0 { 0.0 } else { v0 };
    b.psi[l] = p.psi0_rad + dpsi;
    // e^{iψ̃₀} = e^{iψ₀} e^{i dψ}; polynomial rotation when the draw is small.
    let (sn, cm) = if dpsi.abs() <= DELTA_MAX {
        sin_cosm1_poly(dpsi)
    } else {
        let (s, c) = dpsi.sin_cos();
        (s, c - 1.0)
    };
    b.w_re[l] = w0[0] + (w0[0] * cm - w0[1] * sn);
    b.w_im[l] = w0[1] + (w0[1] * cm + w0[0] * sn);
    b.x[l] = 0.0;
    b.y[l] = 0.0;
}

fn copy_lane(b: &mut Block, from: usize, to: usize) {
    b.a[to] = b.a[from];
    b.a_lat[to] = b.a_lat[from];
    b.adt[to] = b.adt[from];
    b.inv_c_re[to] = b.inv_c_re[from];
    b.inv_c_im[to] = b.inv_c_im[from];
    b.general[to] = b.general[from];
    b.v[to] = b.v[from];
    b.psi[to] = b.psi[from];
    b.w_re[to] = b.w_re[from];
    b.w_im[to] = b.w_im[from];
    b.x[to] = b.x[from];
    b.y[to] = b.y[from];
}

/// (sin δ, cos δ − 1) by Taylor polynomials, |δ| ≤ 0.5: truncation ≤ 3e-17 relative.
#[inline(always)]
fn sin_cosm1_poly(d: f64) -> (f64, f64) {
    let d2 = d * d;
    // sin δ = δ Σ (−1)ⁿ δ²ⁿ/(2n+1)!, n = 0…6
    let s = 1.0
        + d2 * (-1.0 / 6.0
            + d2 * (1.0 / 120.0
                + d2 * (-1.0 / 5040.0
                    + d2 * (1.0 / 362_880.0
                        + d2 * (-1.0 / 39_916_800.0 + d2 * (1.0 / 6_227_020_800.0))))));
    // cos δ − 1 = δ² Σ (−1)ⁿ δ²⁽ⁿ⁻¹⁾/(2n)!, n = 1…7
    let c = -0.5
        + d2 * (1.0 / 24.0
            + d2 * (-1.0 / 720.0
                + d2 * (1.0 / 40_320.0
                    + d2 * (-1.0 / 3_628_800.0
                        + d2 * (1.0 / 479_001_600.0 + d2 * (-1.0 / 87_178_291_200.0))))));
    (d * s, d2 * c)
}

/// atanh(s)/s = Σ s²ⁿ/(2n+1), n = 0…7, for |s| ≤ 0.1 (truncation ≤ 6e-18 relative).
#[inline(always)]
fn atanh_over_s_poly(s2: f64) -> f64 {
    1.0 + s2
        * (1.0 / 3.0
            + s2 * (1.0 / 5.0
                + s2 * (1.0 / 7.0
                    + s2 * (1.0 / 9.0 + s2 * (1.0 / 11.0 + s2 * (1.0 / 13.0 + s2 / 15.0))))))
}

/// Advances every lane of `b` by `dt`.
fn step_block(b: &mut Block, dt: f64) {
    let mut nx = [0.0; LANES];
    let mut ny = [0.0; LANES];
    let mut nv = [0.0; LANES];
    let mut npsi = [0.0; LANES];
    let mut nwr = [0.0; LANES];
    let mut nwi = [0.0; LANES];
    let mut ok = [false; LANES];
    for l in 0..LANES {
        let v = b.v[l];
        let adt = b.adt[l];
        let v1 = v + adt;
        let sum = v + v1;
        let r = 1.0 / sum;
        let s = adt * r;
        let tau = 2.0 * dt * r * atanh_over_s_poly(s * s);
        let delta = b.a_lat[l] * tau;
        let (sn, cm) = sin_cosm1_poly(delta);
        let v1v1 = v1 * v1;
        // m = (v1² − v²) + v1² (e^{iδ} − 1), q = m / c
        let m_re = adt * sum + v1v1 * cm;
        let m_im = v1v1 * sn;
        let q_re = m_re * b.inv_c_re[l] - m_im * b.inv_c_im[l];
        let q_im = m_re * b.inv_c_im[l] + m_im * b.inv_c_re[l];
        let (wr, wi) = (b.w_re[l], b.w_im[l]);
        ny[l] = b.y[l] + (wr * q_re - wi * q_im);
        nx[l] = b.x[l] + (wr * q_im + wi * q_re);
        nwr[l] = wr + (wr * cm - wi * sn);
        nwi[l] = wi + (wi * cm + wr * sn);
        npsi[l] = b.psi[l] + delta;
        nv[l] = v1;
        ok[l] = v.min(v1) >= TURN_SPEED_MIN_M_S
            && s.abs() <= S_MAX
            && delta.abs() <= DELTA_MAX
            && !b.general[l];
    }
    if ok.iter().all(|&o| o) {
        b.x = nx;
        b.y = ny;
        b.v = nv;
        b.psi = npsi;
        b.w_re = nwr;
        b.w_im = nwi;
        return;
    }
    for l in 0..LANES {
        if ok[l] {
            b.x[l] = nx[l];
            b.y[l] = ny[l];
            b.v[l] = nv[l];
            b.psi[l] = npsi[l];
            b.w_re[l] = nwr[l];
            b.w_im[l] = nwi[l];
        } else {
            general_step(b, l, dt);
        }
    }
}

/// One step of lane `l` with the general closed form.
#[cold]
fn general_step(b: &mut Block, l: usize, dt: f64) {
    let params =
        MotionParams { v0_m_s: 0.0, psi0_rad: 0.0, a_lon_m_s2: b.a[l], a_lat_m_s2: b.a_lat[l] };
    let mut st = MotionState {
        pos_m: [b.x[l], b.y[l]],
        speed_m_s: b.v[l],
        heading_rad: b.psi[l],
        dir: [b.w_im[l], b.w_re[l]],
    };
    st.advance(&params, dt);
    b.x[l] = st.pos_m[0];
    b.y[l] = st.pos_m[1];
    b.v[l] = st.speed_m_s;
    b.psi[l] = st.heading_rad;
    b.w_im[l] = st.dir[0];
    b.w_re[l] = st.dir[1];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accumulator::MotionSigma;
    use crate::target_motion::displacement;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn est(v0: f64, psi0: f64, a: f64, a_lat: f64, sigma: MotionSigma) -> MotionEstimate {
        MotionEstimate {
            pos_m: [10.0, -5.0],
            params: MotionParams { v0_m_s: v0, psi0_rad: psi0, a_lon_m_s2: a, a_lat_m_s2: a_lat },
            sigma,
        }
    }

    /// The accumulator's default floors (a noise-free walker's estimate sits at them).
    fn floors() -> MotionSigma {
        MotionSigma { v0_m_s: 0.1, psi0_rad: 0.05, a_lon_m_s2: 0.3, a_lat_m_s2: 0.3 }
    }

    fn scaled(s: MotionSigma, f: f64) -> MotionSigma {
        MotionSigma {
            v0_m_s: s.v0_m_s * f,
            psi0_rad: s.psi0_rad * f,
            a_lon_m_s2: s.a_lon_m_s2 * f,
            a_lat_m_s2: s.a_lat_m_s2 * f,
        }
    }

    fn run(settings: ParticleSettings, e: &MotionEstimate, seed: u64) -> TargetPrediction {
        let mut pp = ParticlePredictor::new(settings).unwrap();
        let mut out = TargetPrediction::default();
        pp.predict(e, &mut ChaCha8Rng::seed_from_u64(seed), &mut out);
        out
    }

    const CASES: [(f64, f64, f64, f64); 6] = [
        (1.4, 0.3, 0.1, 0.2),    // walker
        (1.4, 0.3, -0.5, 0.4),   // walker stopping at 2.8 s
        (10.0, -2.0, 1.0, -2.0), // car
        (0.0, 1.0, 0.3, 0.5),    // starting from rest
        (0.0, 1.0, 0.0, 0.0),    // stationary
        (0.3, 0.0, 0.0, 1.2),    // slow tight circle (polynomial range exceeded)
    ];

    #[test]
    fn settings_validate() {
        assert!(ParticleSettings::default().validate().is_ok());
        let bad = ParticleSettings { n_particles: 0, ..Default::default() };
        assert_eq!(ParticlePredictor::new(bad).unwrap_err().field, "n_particles");
        let bad = ParticleSettings { horizon_steps: 0, ..Default::default() };
        assert_eq!(bad.validate().unwrap_err().field, "horizon_steps");
        let bad = ParticleSettings { dt_s: -0.2, ..Default::default() };
        assert_eq!(bad.validate().unwrap_err().field, "dt_s");
    }

    #[test]
    fn zero_sigma_mean_is_closed_form() {
        // All sigmas 1e-12: every particle follows the nominal motion to ~1e-11 m, so the
        // mean equals pos + displacement(k Δt) to 1e-9 m and the spread is below 1e-9 m.
        let s = ParticleSettings::default();
        let tiny = MotionSigma { v0_m_s: 1e-12, psi0_rad: 1e-12, a_lon_m_s2: 1e-12, a_lat_m_s2: 1e-12 };
        for &(v0, psi0, a, l) in &CASES {
            let e = est(v0, psi0, a, l, tiny);
            let out = run(s, &e, 1);
            assert_eq!(out.len(), s.horizon_steps);
            for k in 0..s.horizon_steps {
                let d = displacement(&e.params, s.dt_s * (k + 1) as f64);
                let m = out.mean_m[k];
                let err = (m[0] - e.pos_m[0] - d[0]).hypot(m[1] - e.pos_m[1] - d[1]);
                assert!(err <= 1e-9, "{:?} k={k}: err {err}", e.params);
                assert!(out.spread_m(k).unwrap() <= 1e-9);
            }
        }
    }

    #[test]
    fn matches_per_particle_closed_form() {
        // Same draws, each particle evaluated one-shot with target_motion::displacement:
        // mean and covariance agree to 1e-10 m / 1e-10 m² (the step-to-step polynomial
        // kernel and the general fallback both reproduce the closed form).
        let s = ParticleSettings { n_particles: 203, ..Default::default() }; // not ×LANES
        for &(v0, psi0, a, l) in &CASES {
            let e = est(v0, psi0, a, l, scaled(floors(), 2.0));
            let out = run(s, &e, 42);
            let mut rng = ChaCha8Rng::seed_from_u64(42);
            let parts: Vec<MotionParams> = (0..s.n_particles)
                .map(|_| {
                    let z: [f64; 4] = std::array::from_fn(|_| rng.sample(StandardNormal));
                    MotionParams {
                        a_lon_m_s2: a + e.sigma.a_lon_m_s2 * z[0],
                        a_lat_m_s2: l + e.sigma.a_lat_m_s2 * z[1],
                        v0_m_s: v0 + e.sigma.v0_m_s * z[2],
                        psi0_rad: psi0 + e.sigma.psi0_rad * z[3],
                    }
                })
                .collect();
            for k in 0..s.horizon_steps {
                let t = s.dt_s * (k + 1) as f64;
                let d: Vec<[f64; 2]> = parts.iter().map(|p| displacement(p, t)).collect();
                let n = d.len() as f64;
                let mx = d.iter().map(|q| q[0]).sum::<f64>() / n;
                let my = d.iter().map(|q| q[1]).sum::<f64>() / n;
                let cov = |f: &dyn Fn(&[f64; 2]) -> f64| d.iter().map(f).sum::<f64>() / (n - 1.0);
                let cxx = cov(&|q| (q[0] - mx) * (q[0] - mx));
                let cxy = cov(&|q| (q[0] - mx) * (q[1] - my));
                let cyy = cov(&|q| (q[1] - my) * (q[1] - my));
                let m = out.mean_m[k];
                assert!((m[0] - e.pos_m[0] - mx).abs() <= 1e-10, "k={k} {:?}", e.params);
                assert!((m[1] - e.pos_m[1] - my).abs() <= 1e-10, "k={k} {:?}", e.params);
                let c = out.cov_m2[k];
                assert!((c[0] - cxx).abs() <= 1e-10 && (c[1] - cxy).abs() <= 1e-10);
                assert!((c[2] - cyy).abs() <= 1e-10, "k={k}");
            }
        }
    }

    #[test]
    fn spread_grows_with_sigma_and_horizon() {
        // Same seed, sigmas scaled 0.25…4: the final spread increases strictly with the
        // scale; for each scale it increases strictly over the horizon.
        let s = ParticleSettings::default();
        let mut last = 0.0;
        for &f in &[0.25, 0.5, 1.0, 2.0, 4.0] {
            let out = run(s, &est(1.4, 0.3, 0.1, 0.2, scaled(floors(), f)), 3);
            let spread: Vec<f64> = (0..s.horizon_steps).map(|k| out.spread_m(k).unwrap()).collect();
            assert!(spread[s.horizon_steps - 1] > last, "scale {f}");
            last = spread[s.horizon_steps - 1];
            assert!(spread.windows(2).all(|w| w[1] > w[0]), "scale {f}: {spread:?}");
        }
    }

    #[test]
    fn covariance_psd() {
        // Stored as [xx, xy, yy] (symmetric by construction); PSD to rounding:
        // xx, yy ≥ 0 and xx yy − xy² ≥ −1e-12 (xx + yy)².
        for &(v0, psi0, a, l) in &CASES {
            let out = run(ParticleSettings::default(), &est(v0, psi0, a, l, floors()), 5);
            for c in &out.cov_m2 {
                assert!(c[0] >= 0.0 && c[2] >= 0.0);
                assert!(c[0] * c[2] - c[1] * c[1] >= -1e-12 * (c[0] + c[2]).powi(2), "{c:?}");
            }
        }
    }

    #[test]
    fn deterministic_per_seed() {
        let s = ParticleSettings::default();
        let e = est(1.4, 0.3, 0.1, 0.2, floors());
        assert_eq!(run(s, &e, 9), run(s, &e, 9)); // bit-identical
        assert_ne!(run(s, &e, 9), run(s, &e, 10));
        // Reusing the predictor and the output gives the same result too.
        let mut pp = ParticlePredictor::new(s).unwrap();
        let mut out = TargetPrediction::default();
        pp.predict(&e, &mut ChaCha8Rng::seed_from_u64(9), &mut out);
        pp.predict(&est(5.0, 0.0, 0.0, 0.0, floors()), &mut ChaCha8Rng::seed_from_u64(1), &mut out);
        pp.predict(&e, &mut ChaCha8Rng::seed_from_u64(9), &mut out);
        assert_eq!(out, run(s, &e, 9));
    }

    #[test]
    fn single_particle_has_zero_covariance() {
        let s = ParticleSettings { n_particles: 1, ..Default::default() };
        let out = run(s, &est(1.4, 0.3, 0.1, 0.2, floors()), 2);
        assert!(out.cov_m2.iter().all(|c| *c == [0.0; 3]));
        assert!(out.spread_m(25).is_none());
    }

    #[test]
    fn polynomials_match_libm() {
        // Tolerance 1e-15 relative (a few ulp of result and reference) over the ranges
        // where they are used.
        for i in -500..=500 {
            let d = DELTA_MAX * i as f64 / 500.0;
            let (sn, cm) = sin_cosm1_poly(d);
            let cm_ref = -2.0 * (0.5 * d).sin().powi(2);
            assert!((sn - d.sin()).abs() <= 1e-15 * d.abs(), "sin {d}");
            assert!((cm - cm_ref).abs() <= 1e-15 * cm_ref.abs(), "cosm1 {d}");
            let s = S_MAX * i as f64 / 500.0;
            let reference = if s == 0.0 { 1.0 } else { s.atanh() / s };
            assert!((atanh_over_s_poly(s * s) - reference).abs() <= 1e-15, "atanh {s}");
        }
    }

    #[test]
    fn block_step_fast_path_equals_general_step() {
        // A block of ordinary walkers stays on the polynomial path; one step agrees with
        // the general closed form (MotionState::advance) to 1e-14 m, 1e-14 rad.
        let mut b = Block::default();
        let sg = floors();
        let p = MotionParams { v0_m_s: 1.4, psi0_rad: 0.3, a_lon_m_s2: 0.1, a_lat_m_s2: 0.2 };
        let (wi, wr) = p.psi0_rad.sin_cos();
        let zs = [[0.3, -1.0, 0.5, 1.2], [-0.7, 2.0, -0.4, 0.1], [1.5, 0.2, 0.0, -2.0], [0.0; 4]];
        for (l, z) in zs.iter().enumerate() {
            init_lane(&mut b, l, &p, &sg, *z, 0.2, [wr, wi]);
        }
        let mut reference = b;
        for k in 0..3 {
            step_block(&mut b, 0.2);
            for l in 0..LANES {
                general_step(&mut reference, l, 0.2);
                assert!((b.x[l] - reference.x[l]).abs() <= 1e-14, "k={k} l={l}");
                assert!((b.y[l] - reference.y[l]).abs() <= 1e-14, "k={k} l={l}");
                assert!((b.psi[l] - reference.psi[l]).abs() <= 1e-14);
                assert!((b.w_re[l] - reference.w_re[l]).abs() <= 1e-14);
                assert!((b.w_im[l] - reference.w_im[l]).abs() <= 1e-14);
            }
        }
        // and the walkers really took the fast path: the state differs from a step with
        // the general path only by rounding, so check the fast path's own condition.
        let v = b.v;
        assert!(v.iter().all(|&v| v > 1.0), "{v:?}");
    }

    /// Standard normal CDF via erfc (Abramowitz–Stegun 7.1.26, |error| ≤ 1.5e-7).
    fn phi(x: f64) -> f64 {
        let z = x.abs() / std::f64::consts::SQRT_2;
        let t = 1.0 / (1.0 + 0.327_591_1 * z);
        let poly = t
            * (0.254_829_592
                + t * (-0.284_496_736 + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
        let erfc = poly * (-z * z).exp();
        if x >= 0.0 { 1.0 - 0.5 * erfc } else { 0.5 * erfc }
    }

    #[test]
    fn fraction_stopping_within_horizon() {
        // Walker v0 = 1.4 m/s, a_lon = 0, default floors σ_v = 0.1, σ_lon = 0.3: a particle
        // stops within 5 s iff ṽ0 + 5 ã_lon ≤ 0, probability Φ(−1.4/√(0.1² + 25·0.3²)) ≈
        // 0.176 (spec remark: ~16 %). 20 000 draws in the predictor's order must give
        // that fraction within 4 binomial standard errors (≈ 0.011).
        let e = est(1.4, 0.3, 0.0, 0.0, floors());
        let n = 20_000;
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut stopped = 0;
        for _ in 0..n {
            let z: [f64; 4] = std::array::from_fn(|_| rng.sample(StandardNormal));
            let a = e.sigma.a_lon_m_s2 * z[0];
            let v0 = 1.4 + e.sigma.v0_m_s * z[2];
            stopped += usize::from(v0 + 5.0 * a <= 0.0);
        }
        let frac = stopped as f64 / n as f64;
        let expect = phi(-1.4 / (0.01f64 + 25.0 * 0.09).sqrt());
        let se = (expect * (1.0 - expect) / n as f64).sqrt();
        eprintln!("fraction stopping within 5 s: {frac:.4} (expected {expect:.4})");
        assert!((frac - expect).abs() <= 4.0 * se, "{frac} vs {expect}");
    }
}
