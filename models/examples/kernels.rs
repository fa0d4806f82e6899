//! Runs one compute kernel in a loop, for profiling under `perf` (the timed figures are
//! the criterion benchmarks'): `cargo run --release -p uavtrack-models --example kernels
//! -- <pf64|pf32|mpc_warm> [iterations]`, e.g. under `perf stat -e cycles:u` or
//! `perf record`. The inputs are the benchmarks' (`benches/particles.rs`, `benches/mpc.rs`).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use uavtrack_models::tracking::accumulator::{MotionEstimate, MotionSigma};
use uavtrack_models::tracking::particles::{
    ParticlePrecision, ParticlePredictor, ParticleSettings, TargetPrediction,
};
use uavtrack_models::tracking::target_motion::MotionParams;

/// The ten targets of `benches/particles.rs`.
fn targets() -> Vec<MotionEstimate> {
    (0..10)
        .map(|i| {
            let f = f64::from(i);
            MotionEstimate {
                pos_m: [3.0 * f, -2.0 * f],
                params: MotionParams {
                    v0_m_s: 1.0 + 0.4 * f,
                    psi0_rad: 0.6 * f - 3.0,
                    a_lon_m_s2: 0.05 * (f - 4.5),
                    a_lat_m_s2: 0.04 * (4.5 - f),
                },
                sigma: MotionSigma {
                    v0_m_s: 0.1,
                    psi0_rad: 0.05,
                    a_lon_m_s2: 0.3,
                    a_lat_m_s2: 0.3,
                },
            }
        })
        .collect()
}

fn particles(precision: ParticlePrecision, iterations: usize) {
    let ests = targets();
    let settings = ParticleSettings { precision, ..ParticleSettings::default() };
    let mut pred = ParticlePredictor::new(settings).unwrap();
    let mut outs: Vec<TargetPrediction> =
        (0..ests.len()).map(|_| TargetPrediction::with_capacity(25)).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let t0 = std::time::Instant::now();
    for _ in 0..iterations {
        for (e, out) in ests.iter().zip(outs.iter_mut()) {
            pred.predict(black_box(e), &mut rng, out);
        }
        black_box(outs[9].spread_m(24));
    }
    let per = t0.elapsed().as_secs_f64() / iterations as f64;
    println!("{precision:?}: {:.1} µs per 10 targets (wall clock)", per * 1e6);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let iterations = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(2000);
    match args.get(1).map(String::as_str) {
        Some("pf32") => particles(ParticlePrecision::F32, iterations),
        _ => particles(ParticlePrecision::F64, iterations),
    }
}
