//! Benchmark of one tracker step (accumulator, particles, rejection, reference, MPC)
//! for 1/5/10/16 targets × N_p = 100/200/1000, on inputs recorded from a closed loop
//! (synthetic walkers, gimbaled camera), replayed cyclically; and 10 × 200 with the f32
//! particle kernel (`tracker_step_f32`).

// `criterion_group!` generates an undocumented public function.
#![allow(missing_docs)]

use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, black_box, criterion_group, criterion_main};
use uavtrack_models::tracking::particles::ParticlePrecision;
use uavtrack_models::tracking::plant::PlantState;
use uavtrack_models::tracking::sim::{ClosedLoopSettings, run};
use uavtrack_models::tracking::targets::{
    Measurement, MeasurementModel, MeasurementSettings, SyntheticKind, SyntheticSettings,
    SyntheticTargets,
};
use uavtrack_models::tracking::tracker::{Tracker, TrackerSettings};

/// (t, vehicle state, measurements) at each tracker step of a 60 s closed loop.
fn record(n_targets: usize) -> Vec<(f64, PlantState, Vec<Measurement>)> {
    let s = ClosedLoopSettings { duration_s: 60.0, ..ClosedLoopSettings::default() };
    let ts = SyntheticSettings {
        count: n_targets,
        kind: SyntheticKind::Walk,
        roam_radius_m: Some(20.0),
        ..SyntheticSettings::default()
    };
    let result = run(&s, &mut SyntheticTargets::new(ts, 42).unwrap()).unwrap();
    let mut meas = MeasurementModel::new(MeasurementSettings::default()).unwrap();
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
    let mut out = Vec::new();
    for smp in result.samples.iter().step_by(20) {
        let mut m = Vec::new();
        meas.measure(smp.t_s, &smp.targets, &mut rng, &mut m);
        out.push((smp.t_s, smp.vehicle, m));
    }
    out
}

fn bench_tracker(c: &mut Criterion) {
    bench_group(c, "tracker_step", ParticlePrecision::F64, &[1, 5, 10, 16], &[100, 200, 1000]);
    bench_group(c, "tracker_step_f32", ParticlePrecision::F32, &[10], &[200]);
}

fn bench_group(
    c: &mut Criterion,
    name: &str,
    particle_precision: ParticlePrecision,
    targets: &[usize],
    particles: &[usize],
) {
    let mut group = c.benchmark_group(name);
    group.measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_millis(500));
    for &n_targets in targets {
        let inputs = record(n_targets);
        for &n_p in particles {
            let settings = TrackerSettings {
                n_particles: n_p,
                particle_precision,
                ..TrackerSettings::default()
            };
            let mut tracker = Tracker::new(settings).unwrap();
            // Skip the first 2 s (histories filling) so every step predicts every target.
            let start = 10;
            let mut i = 0;
            for (t, v, m) in &inputs[..start] {
                tracker.step(*t, v, m);
            }
            group.bench_with_input(
                BenchmarkId::new(format!("{n_targets}_targets"), n_p),
                &n_p,
                |b, _| {
                    b.iter_custom(|iters| {
                        let mut total = Duration::ZERO;
                        for _ in 0..iters {
                            if start + i >= inputs.len() {
                                tracker.reset();
                                for (t, v, m) in &inputs[..start] {
                                    tracker.step(*t, v, m);
                                }
                                i = 0;
                            }
                            let (t, v, m) = &inputs[start + i];
                            let t0 = Instant::now();
                            black_box(tracker.step(*t, v, m));
                            total += t0.elapsed();
                            i += 1;
                        }
                        total
                    })
                },
            );
        }
    }
    group.finish();
}

criterion_group!(benches, bench_tracker);
criterion_main!(benches);
