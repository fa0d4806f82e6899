//! Runs one compute kernel in a loop, for profiling under `perf` (the timed figures are
//! the criterion benchmarks'): `cargo run --release -p uavtrack-models --example kernels
//! -- <pf64|pf32|mpc_warm|loop64|loop32> [iterations]`, e.g. under `perf stat -e
//! task-clock` or `perf record`. The inputs are the benchmarks' (`benches/particles.rs`,
//! `benches/mpc.rs`, `benches/tracker.rs`); `loop64`/`loop32` print a hash of a 60 s closed
//! loop, to check that a change kept it bit-identical.

use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use uavtrack_models::tracking::accumulator::{MotionEstimate, MotionSigma};
use uavtrack_models::tracking::linear::Discrete;
use uavtrack_models::tracking::mpc::{CondensedMpc, MpcLimits, MpcSettings, MpcWeights};
use uavtrack_models::tracking::particles::{
    ParticlePrecision, ParticlePredictor, ParticleSettings, TargetPrediction,
};
use uavtrack_models::tracking::sim::{ClosedLoopSettings, run};
use uavtrack_models::tracking::target_motion::MotionParams;
use uavtrack_models::tracking::targets::{SyntheticKind, SyntheticSettings, SyntheticTargets};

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

fn vector(v: &serde_json::Value) -> DVector<f64> {
    let a = v.as_array().unwrap();
    DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().unwrap()))
}

fn matrix(v: &serde_json::Value) -> DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let nc = rows[0].as_array().unwrap().len();
    DMatrix::from_row_iterator(
        rows.len(),
        nc,
        rows.iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap())),
    )
}

/// The warm step of `benches/mpc.rs` (`mpc_constrained_warm_next_step`).
fn mpc_warm(iterations: usize) {
    let json: serde_json::Value =
        serde_json::from_str(&uavtrack_fixtures::read("mpc/qp_case_gimbaled.json")).unwrap();
    let discrete = Discrete { a: matrix(&json["Ad"]), b: matrix(&json["Bd"]), dt_s: 0.2 };
    let r = vector(&json["R"]);
    let weights = MpcWeights { q: vector(&json["Q"]).as_slice().to_vec(), r: [r[0], r[1], r[2]] };
    let limits = MpcLimits {
        tilt_max_rad: 30f64.to_radians(),
        thrust_min: 0.3,
        thrust_max: 2.0,
        rate_max_rad_s: 1.0,
    };
    let settings = MpcSettings::default();
    let mut mpc =
        CondensedMpc::new(&discrete, &matrix(&json["C"]), &weights, &limits, &settings).unwrap();
    let (x0, yr) = (vector(&json["x0"]), vector(&json["Yr"]));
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
