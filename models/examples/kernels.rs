//! Runs one compute kernel in a loop, for profiling under `perf` (the timed figures are
//! the criterion benchmarks'): `cargo run --release -p uavtrack-models --example kernels
//! -- <pf64|pf32|mpc_warm|loop64|loop32> [iterations]`, e.g. under `perf stat -e
//! task-clock` or `perf record`. The inputs are the benchmarks' (`benches/particles.rs`,
//! `benches/mpc.rs`, `benches/tracker.rs`); `loop64`/`loop32` print a hash of a 60 s closed
//! loop, to check that a change kept it bit-identical.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use uavtrack_models::tracking::mpc::MpcSettings;
use uavtrack_models::tracking::particles::{
    ParticlePrecision, ParticlePredictor, ParticleSettings, TargetPrediction,
};
use uavtrack_models::tracking::sim::{ClosedLoopSettings, run};
use uavtrack_models::tracking::targets::{SyntheticKind, SyntheticSettings, SyntheticTargets};

#[path = "../benches/common/inputs.rs"]
mod inputs;

fn particles(precision: ParticlePrecision, iterations: usize) {
    let ests = inputs::targets();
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

/// The warm step of `benches/mpc.rs` (`mpc_constrained_warm_next_step`).
fn mpc_warm(iterations: usize) {
    let (mut mpc, discrete, x0, yr) = inputs::mpc_case(&MpcSettings::default());
    let plan = mpc.solve(&x0, &yr, None).u;
    let x1 = &discrete.a * &x0 + &discrete.b * plan.rows(0, 3);
    let t0 = std::time::Instant::now();
    for _ in 0..iterations {
        black_box(mpc.solve(black_box(&x1), black_box(&yr), Some(&plan)));
    }
    let per = t0.elapsed().as_secs_f64() / iterations as f64;
    println!("mpc warm: {:.2} µs per step (wall clock)", per * 1e6);
}

/// A 60 s closed loop of 10 walkers (as `benches/tracker.rs` records) with the given
/// particle precision; prints a hash of every recorded vehicle state and command (a
/// check that a change kept the closed loop bit-identical).
fn closed_loop_hash(particle_precision: ParticlePrecision) {
    use std::hash::{Hash, Hasher};
    let mut s = ClosedLoopSettings { duration_s: 60.0, ..ClosedLoopSettings::default() };
    s.tracker.particle_precision = particle_precision;
    let ts = SyntheticSettings {
        count: 10,
        kind: SyntheticKind::Walk,
        roam_radius_m: Some(20.0),
        ..SyntheticSettings::default()
    };
    let result = run(&s, &mut SyntheticTargets::new(ts, 42).unwrap()).unwrap();
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for smp in &result.samples {
        format!("{:?}{:?}", smp.vehicle, smp.command).hash(&mut h);
    }
    let last = result.samples.last().unwrap();
    println!("{particle_precision:?}: hash {:016x}, final position {:?}", h.finish(), last.vehicle);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let iterations = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(2000);
    match args.get(1).map(String::as_str) {
        Some("pf32") => particles(ParticlePrecision::F32, iterations),
        Some("mpc_warm") => mpc_warm(iterations),
        Some("loop64") => closed_loop_hash(ParticlePrecision::F64),
        Some("loop32") => closed_loop_hash(ParticlePrecision::F32),
        _ => particles(ParticlePrecision::F64, iterations),
    }
}
