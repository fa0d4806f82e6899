//! Particle prediction of a target's location over the planning horizon (`docs/tracking.md`
//! §6, paper Eqs. 27–31).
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
//! particle follows the closed-form motion of [`crate::tracking::target_motion`] (with its
//! v → 0 guards) to the K step times kΔt, k = 1…K. The prediction is the particle mean
//! and the sample covariance (divisor N_p − 1) at each step. They are accumulated in
//! one pass as sums of d = (particle − nominal trajectory), the nominal being the σ = 0
//! closed form: this "shifted data" form keeps the sums small (of the order of the
//! spread), so var = (Σd² − n d̄²)/(n − 1) does not suffer from cancellation. The same
//! generator state gives bit-identical output.
//!
//! **Speed.** The closed form is evaluated step to step: from the state (v, w = e^{iψ},
//! position) at t_k the piece to t_{k+1} is, with s = a Δt/(2v + aΔt), τ = ∫dt/v =
//! 2Δt/(2v + aΔt) · atanh(s)/s, δ = a_lat τ, c = 2a + i a_lat,
//!
//! ```text
//! Δp = w · [ (v₁² − v²) + v₁² (e^{iδ} − 1) ] / c,   w₁ = w e^{iδ},   v₁ = v + aΔt
//! ```
//!
//! which is exactly [`crate::tracking::target_motion::MotionState::advance`] rearranged. In the
//! common case (speed above the turn floor for the whole step, |s| ≤ 0.2, |δ| ≤ 0.5)
//! atanh(s)/s, sin δ and cos δ − 1 are Taylor polynomials (truncation below 10⁻¹⁶
//! relative) evaluated for blocks of 8 particles at once (element-wise array code the
//! compiler vectorizes). Since v_k, δ_k and q_k depend only on the speed sequence, they
//! are computed for all K steps first (no carried dependency), then a cheap loop
//! carries w and the position. A particle outside the common case for a step (turn
//! floor crossed, straight below the floor, extreme values) takes the general closed
//! form for that step; a stopped particle is frozen.

use rand::Rng;
use rand_distr::StandardNormal;

use crate::SettingsError;
use crate::error::positive;
use crate::tracking::accumulator::MotionEstimate;
use crate::tracking::target_motion::{
    MotionParams, MotionState, STRAIGHT_ACCEL_TINY_M_S2, TURN_SPEED_MIN_M_S,
};

/// Settings of the particle predictor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParticleSettings {
    /// Number of particles per target, N_p ≥ 1 (default 200).
    pub n_particles: usize,
    /// Number of horizon steps, K ≥ 1 (default 25).
    pub horizon_steps: usize,
    /// Step length Δt, s (default 0.2; H = K Δt = 5 s).
    pub dt_s: f64,
    /// Arithmetic of the propagation kernel (default [`ParticlePrecision::F64`]).
    pub precision: ParticlePrecision,
}

/// Arithmetic of the particle propagation kernel. The draws and the start of every
/// particle are f64 in both; the results differ by rounding only (bound in
/// `docs/tracking.md` §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ParticlePrecision {
    /// f64 throughout, polynomials to full f64 accuracy (the reference).
    #[default]
    F64,
    /// f32 carried state, coefficients and per-lane sums, reduced in f64: about twice
    /// the lanes per SIMD register and shorter polynomials.
    F32,
}

impl Default for ParticleSettings {
    fn default() -> Self {
        Self { n_particles: 200, horizon_steps: 25, dt_s: 0.2, precision: ParticlePrecision::F64 }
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
const LANES: usize = 8;
/// Largest |s| = |aΔt/(2v + aΔt)| for the polynomial path.
const S_MAX: f64 = 0.2;
/// Largest |δ| (heading change per step, rad) for the polynomial path.
const DELTA_MAX: f64 = 0.5;

/// Regenerates particles and predicts target locations; holds the scratch buffers so
/// that [`ParticlePredictor::predict`] does not allocate.
#[derive(Debug, Clone)]
pub struct ParticlePredictor {
    settings: ParticleSettings,
    /// Nominal (σ = 0) displacement per step: the shift of the accumulated sums.
    refs: Vec<[f64; 2]>,
    /// Per-step sums of shifted particle displacements, one lane per block lane.
    sums: Vec<Sums>,
    /// Per-step coefficients of the block being propagated.
    coefs: Vec<StepCoef>,
    /// The same for the f32 kernel (empty for [`ParticlePrecision::F64`]).
    refs32: Vec<[f32; 2]>,
    sums32: Vec<single::Sums32>,
    coefs32: Vec<single::StepCoef32>,
}

/// Per-lane sums of d = (particle displacement − nominal) at one step.
#[derive(Debug, Clone, Copy)]
struct Sums {
    x: F,
    y: F,
    xx: F,
    xy: F,
    yy: F,
}

impl Sums {
    const ZERO: Self = Self {
        x: F([0.0; LANES]),
        y: F([0.0; LANES]),
        xx: F([0.0; LANES]),
        xy: F([0.0; LANES]),
        yy: F([0.0; LANES]),
    };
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
        let k = settings.horizon_steps;
        let k32 = if settings.precision == ParticlePrecision::F32 { k } else { 0 };
        Ok(Self {
            settings,
            refs: vec![[0.0; 2]; k],
            sums: vec![Sums::ZERO; k],
            coefs: vec![StepCoef::ZERO; k],
            refs32: vec![[0.0; 2]; k32],
            sums32: vec![single::Sums32::ZERO; k32],
            coefs32: vec![single::StepCoef32::ZERO; k32],
        })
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
        let mut nominal = MotionState::start(p);
        for r in &mut self.refs {
            nominal.advance(p, dt);
            *r = nominal.pos_m;
        }
        self.sums.fill(Sums::ZERO);
        let f32_kernel = self.settings.precision == ParticlePrecision::F32;
        if f32_kernel {
            self.sums32.fill(single::Sums32::ZERO);
            for (r32, r) in self.refs32.iter_mut().zip(&self.refs) {
                *r32 = [r[0] as f32, r[1] as f32];
            }
        }
        let mut j0 = 0;
        while j0 < n {
            let lanes = LANES.min(n - j0);
            // The draws in the documented order (particle-major), then every lane's
            // start at once; padding lanes (l ≥ lanes) repeat lane 0's draws and their
            // results are unused.
            let mut z = [[0.0f64; 4]; LANES];
            for zl in z.iter_mut().take(lanes) {
                *zl = std::array::from_fn(|_| rng.sample(StandardNormal));
            }
            for l in lanes..LANES {
                z[l] = z[0];
            }
            let mut b = Block::default();
            init_block(&mut b, p, sg, &z, dt, [w0_re, w0_im]);
            if f32_kernel {
                let weight = single::G(std::array::from_fn(|l| if l < lanes { 1.0 } else { 0.0 }));
                single::propagate(
                    &mut b,
                    &self.refs32,
                    &mut self.sums32,
                    &mut self.coefs32,
                    weight,
                    dt,
                );
                j0 += lanes;
                continue;
            }
            let weight = F(std::array::from_fn(|l| if l < lanes { 1.0 } else { 0.0 }));
            propagate64(&mut b, &self.refs, &mut self.sums, &mut self.coefs, weight, dt);
            j0 += lanes;
        }
        out.mean_m.clear();
        out.cov_m2.clear();
        let nf = n as f64;
        let inv_n1 = if n > 1 { 1.0 / (nf - 1.0) } else { 0.0 };
        for (k, r) in self.refs.iter().enumerate().take(k_steps) {
            let [sx, sy, sxx, sxy, syy] = if f32_kernel {
                let acc = &self.sums32[k];
                [acc.x, acc.y, acc.xx, acc.xy, acc.yy].map(single::G::sum64)
            } else {
                let acc = &self.sums[k];
                [acc.x, acc.y, acc.xx, acc.xy, acc.yy].map(F::sum)
            };
            let mx = sx / nf;
            let my = sy / nf;
            let cxx = ((sxx - nf * mx * mx) * inv_n1).max(0.0);
            let cxy = (sxy - nf * mx * my) * inv_n1;
            let cyy = ((syy - nf * my * my) * inv_n1).max(0.0);
            out.mean_m.push([est.pos_m[0] + r[0] + mx, est.pos_m[1] + r[1] + my]);
            out.cov_m2.push([cxx, cxy, cyy]);
        }
    }
}

/// Whether the block kernels run in their AVX2 build (x86-64 CPUs that have it; the
/// answer is cached by `std`). The two builds give the same bits: AVX2 only widens the
/// registers the element-wise IEEE operations run in (4 f64 or 8 f32 lanes instead of 2
/// or 4); no fused multiply-add is enabled and nothing is reassociated.
#[inline]
pub(super) fn avx2() -> bool {
    #[cfg(test)]
    if tests::BASELINE_ONLY.with(|b| b.get()) {
        return false;
    }
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Defines the function `$name` that runs `$body` (an `#[inline(always)]` function with
/// the same parameters) compiled for AVX2 when the CPU has it ([`avx2`]), else in the
/// baseline build. No FMA is enabled, so both builds give the same bits (the property
/// test `avx2_build_is_bit_identical`).
macro_rules! avx2_dispatch {
    ($(#[$doc:meta])* $vis:vis fn $name:ident = $body:ident($($arg:ident: $ty:ty),* $(,)?);) => {
        $(#[$doc])*
        $vis fn $name($($arg: $ty),*) {
            #[cfg(target_arch = "x86_64")]
            if $crate::tracking::particles::avx2() {
                #[target_feature(enable = "avx2")]
                fn with_avx2($($arg: $ty),*) {
                    $body($($arg),*);
                }
                // SAFETY: the CPU has AVX2, checked by `avx2()` just above.
                #[allow(unsafe_code)]
                unsafe {
                    with_avx2($($arg),*);
                }
                return;
            }
            $body($($arg),*);
        }
    };
}

avx2_dispatch! {
    /// Propagates the block `b` over the K steps of `refs` (the nominal displacements) and
    /// adds the shifted sums into `sums`; `weight` is 1 for real lanes, 0 for padding. In
    /// the AVX2 build when the CPU has it ([`avx2`]), else in the baseline build.
    fn propagate64 = propagate64_body(
        b: &mut Block,
        refs: &[[f64; 2]],
        sums: &mut [Sums],
        coefs: &mut [StepCoef],
        weight: F,
        dt: f64,
    );
}

#[inline(always)]
fn propagate64_body(
    b: &mut Block,
    refs: &[[f64; 2]],
    sums: &mut [Sums],
    coefs: &mut [StepCoef],
    weight: F,
    dt: f64,
) {
    block_coefs(b, dt, coefs);
    let mut on_seq = [true; LANES];
    for ((r, acc), c) in refs.iter().zip(sums.iter_mut()).zip(coefs.iter()) {
        let _general_lanes = advance_block(b, c, &mut on_seq, dt);
        let dx = (F(b.x) - r[0]) * weight;
        let dy = (F(b.y) - r[1]) * weight;
        acc.x = acc.x + dx;
        acc.y = acc.y + dy;
        acc.xx = acc.xx + dx * dx;
        acc.xy = acc.xy + dx * dy;
        acc.yy = acc.yy + dy * dy;
    }
}

/// Sets every lane l of `b` from the estimate and its four standard normals `z[l]`:
/// scalar code in a loop over the lanes (vectorized), then the rare lanes whose heading
/// draw is outside the polynomial's range.
#[inline(always)]
fn init_block(
    b: &mut Block,
    p: &MotionParams,
    sg: &crate::tracking::accumulator::MotionSigma,
    z: &[[f64; 4]; LANES],
    dt: f64,
    w0: [f64; 2],
) {
    let mut dpsi = [0.0; LANES];
    for l in 0..LANES {
        let a = p.a_lon_m_s2 + sg.a_lon_m_s2 * z[l][0];
        let a_lat = p.a_lat_m_s2 + sg.a_lat_m_s2 * z[l][1];
        let v0 = p.v0_m_s + sg.v0_m_s * z[l][2];
        let d = sg.psi0_rad * z[l][3];
        dpsi[l] = d;
        b.a[l] = a;
        b.a_lat[l] = a_lat;
        b.adt[l] = a * dt;
        let c2 = 4.0 * a * a + a_lat * a_lat;
        b.general[l] = !(a.abs() + a_lat.abs() >= STRAIGHT_ACCEL_TINY_M_S2 && c2.is_finite());
        let inv = 1.0 / c2;
        b.inv_c_re[l] = 2.0 * a * inv;
        b.inv_c_im[l] = -a_lat * inv;
        b.v[l] = if v0 < 0.0 { 0.0 } else { v0 };
        b.psi[l] = p.psi0_rad + d;
        // e^{iψ̃₀} = e^{iψ₀} e^{i dψ}; polynomial rotation when the draw is small.
        let (sn, cm) = sin_cosm1_poly(d);
        b.w_re[l] = w0[0] + (w0[0] * cm - w0[1] * sn);
        b.w_im[l] = w0[1] + (w0[1] * cm + w0[0] * sn);
        b.x[l] = 0.0;
        b.y[l] = 0.0;
    }
    for (l, &d) in dpsi.iter().enumerate() {
        // Also a NaN draw (as the polynomial test above it would route it).
        if d.abs() > DELTA_MAX || d.is_nan() {
            let (s, c) = d.sin_cos();
            let (sn, cm) = (s, c - 1.0);
            b.w_re[l] = w0[0] + (w0[0] * cm - w0[1] * sn);
            b.w_im[l] = w0[1] + (w0[1] * cm + w0[0] * sn);
        }
    }
}

/// A block of `LANES` values with element-wise arithmetic, written so that the compiler
/// turns each operation into SIMD instructions.
#[derive(Debug, Clone, Copy, PartialEq)]
struct F([f64; LANES]);

impl F {
    /// Sum of the lanes.
    #[inline(always)]
    fn sum(self) -> f64 {
        self.0.iter().sum()
    }
}

macro_rules! f_binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl std::ops::$tr for F {
            type Output = F;
            #[inline(always)]
            fn $f(self, o: F) -> F {
                let mut r = self;
                for l in 0..LANES {
                    r.0[l] = self.0[l] $op o.0[l];
                }
                r
            }
        }
        impl std::ops::$tr<f64> for F {
            type Output = F;
            #[inline(always)]
            fn $f(self, o: f64) -> F {
                let mut r = self;
                for l in 0..LANES {
                    r.0[l] = self.0[l] $op o;
                }
                r
            }
        }
    };
}
f_binop!(Add, add, +);
f_binop!(Sub, sub, -);
f_binop!(Mul, mul, *);

/// (sin δ, cos δ − 1) by Taylor polynomials, |δ| ≤ 0.5: truncation ≤ 3e-17 relative.
#[inline(always)]
fn sin_cosm1_poly(d: f64) -> (f64, f64) {
    let d2 = d * d;
    // sin δ = δ Σ (−1)ⁿ δ²ⁿ/(2n+1)!, n = 0…6
    let s = (((((d2 * (1.0 / 6_227_020_800.0) + -1.0 / 39_916_800.0) * d2 + 1.0 / 362_880.0)
        * d2
        + -1.0 / 5040.0)
        * d2
        + 1.0 / 120.0)
        * d2
        + -1.0 / 6.0)
        * d2
        + 1.0;
    // cos δ − 1 = δ² Σ (−1)ⁿ δ²⁽ⁿ⁻¹⁾/(2n)!, n = 1…7
    let c = (((((d2 * (-1.0 / 87_178_291_200.0) + 1.0 / 479_001_600.0) * d2
        + -1.0 / 3_628_800.0)
        * d2
        + 1.0 / 40_320.0)
        * d2
        + -1.0 / 720.0)
        * d2
        + 1.0 / 24.0)
        * d2
        + -0.5;
    (d * s, d2 * c)
}

/// atanh(s)/s = Σ s²ⁿ/(2n+1), n = 0…11, for |s| ≤ 0.2 (truncation ≤ 7e-19 relative).
#[inline(always)]
fn atanh_over_s_poly(s2: f64) -> f64 {
    // Estrin-like split into two halves in s⁸ to shorten the dependency chain.
    let lo = (((s2 * (1.0 / 7.0) + 1.0 / 5.0) * s2 + 1.0 / 3.0) * s2) + 1.0;
    let mid = ((s2 * (1.0 / 15.0) + 1.0 / 13.0) * s2 + 1.0 / 11.0) * s2 + 1.0 / 9.0;
    let hi = ((s2 * (1.0 / 23.0) + 1.0 / 21.0) * s2 + 1.0 / 19.0) * s2 + 1.0 / 17.0;
    let s4 = s2 * s2;
    let s8 = s4 * s4;
    lo + (mid + hi * s8) * s8
}

/// The per-step coefficients of one block, for lanes whose speed follows the unguarded
/// sequence v_{k+1} = v_k + aΔt: they depend on the speed only, so all K steps are
/// computed in a loop without a carried dependency (pipelines well).
#[derive(Debug, Clone, Copy)]
struct StepCoef {
    /// Speed at the end of the step.
    v1: F,
    /// sin δ and cos δ − 1 of the heading change δ.
    sn: F,
    cm: F,
    delta: F,
    /// q = [(v1² − v²) + v1² (e^{iδ} − 1)] / c: the displacement is w q.
    q_re: F,
    q_im: F,
    /// The polynomial path is valid for the lane.
    ok: [bool; LANES],
}

impl StepCoef {
    const ZERO: Self = Self {
        v1: F([0.0; LANES]),
        sn: F([0.0; LANES]),
        cm: F([0.0; LANES]),
        delta: F([0.0; LANES]),
        q_re: F([0.0; LANES]),
        q_im: F([0.0; LANES]),
        ok: [false; LANES],
    };
}

/// Fills `coefs` (one per step) for the block's current speeds. Written as scalar code in
/// a loop over the lanes (no carried dependency between lanes), which the loop vectorizer
/// turns into full-width SIMD; the operations and their order are those of the scalar
/// closed form, so every lane's bits do not depend on the vector width.
#[inline(always)]
fn block_coefs(b: &Block, dt: f64, coefs: &mut [StepCoef]) {
    let mut v = b.v;
    let two_dt = 2.0 * dt;
    for c in coefs {
        let mut bad = [0i64; LANES];
        for l in 0..LANES {
            let adt = b.adt[l];
            let v0 = v[l];
            let v1 = v0 + adt;
            let sum = v0 + v1;
            let r = 1.0 / sum;
            let s = adt * r;
            let tau = r * two_dt * atanh_over_s_poly(s * s);
            let delta = b.a_lat[l] * tau;
            let (sn, cm) = sin_cosm1_poly(delta);
            let v1v1 = v1 * v1;
            let m_re = adt * sum + v1v1 * cm;
            let m_im = v1v1 * sn;
            let vmin = if v1 < v0 { v1 } else { v0 };
            // Lane masks as integers (0 or −1) so that the comparisons vectorize.
            let m = |ok: bool| if ok { 0i64 } else { -1 };
            bad[l] = m(vmin >= TURN_SPEED_MIN_M_S)
                | m(s.abs() <= S_MAX)
                | m(delta.abs() <= DELTA_MAX)
                | m(!b.general[l]);
            let (icr, ici) = (b.inv_c_re[l], b.inv_c_im[l]);
            c.v1.0[l] = v1;
            c.sn.0[l] = sn;
            c.cm.0[l] = cm;
            c.delta.0[l] = delta;
            c.q_re.0[l] = m_re * icr - m_im * ici;
            c.q_im.0[l] = m_re * ici + m_im * icr;
            v[l] = v1;
        }
        c.ok = bad.map(|x| x == 0);
    }
}

/// Advances every lane of `b` by one step with coefficients `c`. `on_seq[l]` says lane
/// l's speed is still the sequence value `c` was computed for; lanes off it (after a
/// floor crossing or stop) are frozen when stopped and else take the general closed
/// form. Returns how many lanes took the general path.
#[inline(always)]
fn advance_block(b: &mut Block, c: &StepCoef, on_seq: &mut [bool; LANES], dt: f64) -> usize {
    let (wr, wi) = (F(b.w_re), F(b.w_im));
    let mut fast = [false; LANES];
    for l in 0..LANES {
        fast[l] = c.ok[l] & on_seq[l];
    }
    let ny = F(b.y) + (wr * c.q_re - wi * c.q_im);
    let nx = F(b.x) + (wr * c.q_im + wi * c.q_re);
    let nwr = wr + (wr * c.cm - wi * c.sn);
    let nwi = wi + (wi * c.cm + wr * c.sn);
    let npsi = F(b.psi) + c.delta;
    if fast.iter().all(|&f| f) {
        b.x = nx.0;
        b.y = ny.0;
        b.v = c.v1.0;
        b.psi = npsi.0;
        b.w_re = nwr.0;
        b.w_im = nwi.0;
        return 0;
    }
    let mut general = 0;
    for l in 0..LANES {
        if fast[l] {
            b.x[l] = nx.0[l];
            b.y[l] = ny.0[l];
            b.v[l] = c.v1.0[l];
            b.psi[l] = npsi.0[l];
            b.w_re[l] = nwr.0[l];
            b.w_im[l] = nwi.0[l];
        } else if b.v[l] == 0.0 && b.a[l] <= 0.0 {
            // Stopped: stays put for good.
            on_seq[l] = false;
        } else {
            general_step(b, l, dt);
            // Back on the sequence when the general step ended at the same speed (it
            // computes v + aΔt identically when no guard switched).
            on_seq[l] = b.v[l] == c.v1.0[l];
            general += 1;
        }
    }
    general
}

/// One step of lane `l` with the general closed form.
#[cold]
#[inline(never)]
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

mod single;
#[cfg(test)]
mod tests;
