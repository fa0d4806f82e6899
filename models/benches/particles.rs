//! Particle prediction: 10 targets × N_p particles × 25 steps (`docs/tracking.md` §6 speed
//! target: N_p = 200 in ≤ 0.2 ms on one core), with the f64 kernel (the default) and the
//! f32 kernel (`ParticlePrecision::F32`).

// criterion_group! generates an undocumented `pub fn benches`.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use uavtrack_models::tracking::particles::{
    ParticlePrecision, ParticlePredictor, ParticleSettings, TargetPrediction,
};

#[path = "common/inputs.rs"]
mod inputs;
use inputs::targets;

fn bench_predict(c: &mut Criterion) {
    bench_group(c, "predict_10_targets_25_steps", ParticlePrecision::F64);
    bench_group(c, "predict_10_targets_25_steps_f32", ParticlePrecision::F32);
}

fn bench_group(c: &mut Criterion, name: &str, precision: ParticlePrecision) {
    let ests = targets();
    let mut group = c.benchmark_group(name);
    for &n in &[100usize, 200, 1000] {
        let settings = ParticleSettings { n_particles: n, precision, ..Default::default() };
        let mut pred = ParticlePredictor::new(settings).unwrap();
        let mut outs: Vec<TargetPrediction> =
            (0..ests.len()).map(|_| TargetPrediction::with_capacity(25)).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                for (e, out) in ests.iter().zip(outs.iter_mut()) {
                    pred.predict(black_box(e), &mut rng, out);
                }
                black_box(outs[9].spread_m(24))
            });
        });
    }
    group.finish();
}

criterion_group!(benches, bench_predict);
criterion_main!(benches);
