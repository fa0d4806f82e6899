//! Tests of the particle predictor.

use super::*;
use crate::tracking::accumulator::MotionSigma;
use crate::tracking::target_motion::displacement;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::cell::Cell;

std::thread_local! {
    /// Set by a test to run the block kernels in their baseline build on this thread.
    pub(super) static BASELINE_ONLY: Cell<bool> = const { Cell::new(false) };
}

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
    let z: [[f64; 4]; LANES] = std::array::from_fn(|l| zs[l % zs.len()]);
    init_block(&mut b, &p, &sg, &z, 0.2, [wr, wi]);
    let mut reference = b;
    let mut coefs = [StepCoef::ZERO; 3];
    block_coefs(&b, 0.2, &mut coefs);
    let mut on_seq = [true; LANES];
    for k in 0..3 {
        let general = advance_block(&mut b, &coefs[k], &mut on_seq, 0.2);
        assert_eq!(general, 0, "walkers must stay on the fast path");
        for l in 0..LANES {
            general_step(&mut reference, l, 0.2);
            assert!((b.x[l] - reference.x[l]).abs() <= 1e-14, "k={k} l={l}");
            assert!((b.y[l] - reference.y[l]).abs() <= 1e-14, "k={k} l={l}");
            assert!((b.psi[l] - reference.psi[l]).abs() <= 1e-14);
            assert!((b.w_re[l] - reference.w_re[l]).abs() <= 1e-14);
            assert!((b.w_im[l] - reference.w_im[l]).abs() <= 1e-14);
        }
    }
}

/// Standard normal CDF via erfc (Abramowitz–Stegun 7.1.26, |error| ≤ 1.5e-7).
fn phi(x: f64) -> f64 {
    let z = x.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.327_591_1 * z);
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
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

/// Largest |mean difference| (m) and |covariance difference| relative to the f64
/// trace + 1e-6 m², over the steps, of the f32 kernel against the f64 kernel (same
/// seed, same draws).
fn f32_deviation(e: &MotionEstimate, n: usize, seed: u64) -> (f64, f64) {
    let s64 = ParticleSettings { n_particles: n, ..Default::default() };
    let s32 = ParticleSettings { precision: ParticlePrecision::F32, ..s64 };
    let (a, b) = (run(s64, e, seed), run(s32, e, seed));
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..a.len() {
        let dm = (a.mean_m[k][0] - b.mean_m[k][0]).hypot(a.mean_m[k][1] - b.mean_m[k][1]);
        let scale = a.cov_m2[k][0] + a.cov_m2[k][2] + 1e-6;
        let dc = (0..3).map(|i| (a.cov_m2[k][i] - b.cov_m2[k][i]).abs()).fold(0.0, f64::max);
        worst = (worst.0.max(dm), worst.1.max(dc / scale));
    }
    worst
}

#[test]
fn f32_kernel_agrees_with_f64() {
    // The bound of docs/tracking.md §6: mean within 2e-5 m, covariance within 2e-5 of
    // the trace (+1e-6 m²), on the cases above at 1× and 4× the floors, 203 particles
    // (a padded block).
    let mut worst = (0.0f64, 0.0f64);
    for &(v0, psi0, a, l) in &CASES {
        for f in [1.0, 4.0] {
            let e = est(v0, psi0, a, l, scaled(floors(), f));
            let d = f32_deviation(&e, 203, 7);
            assert!(d.0 <= 2e-5 && d.1 <= 2e-5, "{:?} ×{f}: {d:?}", e.params);
            worst = (worst.0.max(d.0), worst.1.max(d.1));
        }
    }
    eprintln!(
        "f32 kernel: worst mean deviation {:.2e} m, covariance {:.2e} of trace",
        worst.0, worst.1
    );
}

#[test]
fn f32_kernel_deterministic_per_seed() {
    let s = ParticleSettings { precision: ParticlePrecision::F32, ..Default::default() };
    let e = est(1.4, 0.3, -0.3, 0.2, floors());
    assert_eq!(run(s, &e, 9), run(s, &e, 9)); // bit-identical
    assert_ne!(run(s, &e, 9), run(s, &e, 10));
}

#[test]
fn f32_polynomials_match_libm() {
    // Over the ranges where they are used: sin δ and cos δ − 1 (half-angle form,
    // |δ| ≤ 1) within 4e-7 relative, atanh(s)/s (|s| ≤ 0.2) within 2e-7 relative —
    // a few f32 rounding units (6e-8) each.
    for i in -1000..=1000 {
        let d = single::DELTA_MAX_F32 * f64::from(i) / 1000.0;
        let (sn, cm) = single::sin_cosm1_wide32(d as f32);
        let cm_ref = -2.0 * (0.5 * d).sin().powi(2);
        assert!((f64::from(sn) - d.sin()).abs() <= 4e-7 * d.abs(), "sin {d}");
        assert!((f64::from(cm) - cm_ref).abs() <= 4e-7 * cm_ref.abs(), "cosm1 {d}");
        let s = S_MAX * f64::from(i) / 1000.0;
        let reference = if s == 0.0 { 1.0 } else { s.atanh() / s };
        let got = f64::from(single::atanh_over_s32((s * s) as f32));
        assert!((got - reference).abs() <= 2e-7, "atanh {s}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    /// Random targets over the walker-to-car range and sigmas up to 4× the floors: the
    /// f32 kernel stays within the stated bound of the f64 kernel.
    #[test]
    fn f32_kernel_within_bound(
        v0 in 0.0f64..15.0,
        psi0 in -3.2f64..3.2,
        a in -2.0f64..2.0,
        a_lat in -2.0f64..2.0,
        f in 0.1f64..4.0,
        seed in 0u64..1000,
    ) {
        let d = f32_deviation(&est(v0, psi0, a, a_lat, scaled(floors(), f)), 64, seed);
        proptest::prop_assert!(d.0 <= 2e-5 && d.1 <= 2e-5, "{d:?}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
    /// The AVX2 build of the block kernels (taken when the CPU has it) gives the same bits
    /// as the baseline build, f64 and f32, 1 to 203 particles (padded blocks included).
    #[test]
    fn avx2_build_is_bit_identical(
        v0 in 0.0f64..15.0,
        psi0 in -3.2f64..3.2,
        a in -2.0f64..2.0,
        a_lat in -2.0f64..2.0,
        f in 0.0f64..4.0,
        n in 1usize..204,
        f32_kernel in proptest::bool::ANY,
        seed in 0u64..1000,
    ) {
        let precision = if f32_kernel { ParticlePrecision::F32 } else { ParticlePrecision::F64 };
        let s = ParticleSettings { n_particles: n, precision, ..Default::default() };
        let e = est(v0, psi0, a, a_lat, scaled(floors(), f));
        let dispatched = run(s, &e, seed);
        BASELINE_ONLY.with(|b| b.set(true));
        let baseline = run(s, &e, seed);
        BASELINE_ONLY.with(|b| b.set(false));
        let bits = |p: &TargetPrediction| -> Vec<u64> {
            p.mean_m.iter().flatten().chain(p.cov_m2.iter().flatten()).map(|x| x.to_bits()).collect()
        };
        proptest::prop_assert_eq!(bits(&dispatched), bits(&baseline));
    }
}
