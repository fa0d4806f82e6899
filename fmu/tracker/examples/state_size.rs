//! The tracker FMU's serialized FMU state at 10 s and at 1 h simulated: its size and
//! the time to serialize it and to deserialize and restore it (the export layer's
//! `Instance`, the code behind `fmi3SerializeFMUState` / `fmi3DeserializeFMUState` +
//! `fmi3SetFMUState`). A measurement, not a test:
//!
//! ```text
//! cargo run --release -p uavtrack-fmu-tracker --example state_size [-- HOURS]
//! ```
//!
//! The feed: a hovering vehicle and five targets circling at 5 Hz measurements, the
//! default parameters (200 particles, 25 steps, 0.2 s), communication step 0.2 s.

use std::time::Instant;

use tracker::TrackerFmu;
use uavtrack_fmu_export::{
    FmiVersion, FmuModel, Instance, InstantiateContext, InterfaceType, Logger,
    STANDARD_LOG_CATEGORIES,
};

const H: f64 = 0.2;
/// Repetitions of each timing (the machine may be shared: the median); the
/// environment variable `REPS` overrides it.
fn reps() -> usize {
    std::env::var("REPS").ok().and_then(|r| r.parse().ok()).unwrap_or(200)
}

fn feed(inst: &mut Instance<TrackerFmu>, k: u64) {
    let t = k as f64 * H;
    let mut vrs = vec![200, 201, 202];
    let mut vals = vec![0.0, 0.0, 25.0];
    for i in 0..5u32 {
        let phase = f64::from(i) * 1.2566 + 0.05 * t;
        let r = 4.0 + 2.0 * f64::from(i);
        vrs.extend([302 + 5 * i, 303 + 5 * i, 304 + 5 * i]);
        vals.extend([r * phase.cos(), r * phase.sin(), t]);
    }
    inst.set_f64("fmi3SetFloat64", &vrs, &vals).unwrap();
}

fn main() {
    let hours: f64 = std::env::args().nth(1).map_or(1.0, |a| a.parse().expect("HOURS"));
    let ctx = InstantiateContext {
        instance_name: "state_size".into(),
        resource_dir: None,
        interface: InterfaceType::CoSimulation,
        fmi_version: FmiVersion::V3,
    };
    let log = Logger::capture(STANDARD_LOG_CATEGORIES);
    let mut inst =
        Instance::<TrackerFmu>::instantiate(ctx, TrackerFmu::INFO.instantiation_token, log)
            .map_err(|(_, e)| e)
            .unwrap();
    inst.enter_initialization("fmi3EnterInitializationMode", Some((0.0, None))).unwrap();
    let ids: Vec<u32> = (0..5).map(|i| 300 + 5 * i).collect();
    inst.set_i32("fmi3SetInt32", &ids, &[1, 2, 3, 4, 5]).unwrap();
    let measured: Vec<u32> = (0..5).map(|i| 301 + 5 * i).collect();
    inst.set_bool("fmi3SetBoolean", &measured, &[true; 5]).unwrap();
    inst.exit_initialization("fmi3ExitInitializationMode").unwrap();
    let marks = [(10.0_f64 / H) as u64, (hours * 3600.0 / H) as u64];
    println!(
        "simulated   state bytes   serialize µs   deserialize+set µs   (median of {})",
        reps()
    );
    let mut k = 0;
    for mark in marks {
        while k < mark {
            feed(&mut inst, k);
            inst.do_step("fmi3DoStep", k as f64 * H, H).unwrap();
            k += 1;
        }
        let snap = inst.get_fmu_state("fmi3GetFMUState").unwrap();
        let mut ser = Vec::new();
        let mut de = Vec::new();
        let mut bytes = Instance::<TrackerFmu>::serialize_snapshot(&snap);
        for _ in 0..reps().div_ceil(10) {
            let s = inst.deserialize_snapshot("fmi3DeserializeFMUState", &bytes).unwrap();
            inst.set_fmu_state("fmi3SetFMUState", &s).unwrap();
        }
        for _ in 0..reps() {
            let t0 = Instant::now();
            bytes = Instance::<TrackerFmu>::serialize_snapshot(&snap);
            ser.push(t0.elapsed().as_secs_f64() * 1e6);
            let t0 = Instant::now();
            let s = inst.deserialize_snapshot("fmi3DeserializeFMUState", &bytes).unwrap();
            inst.set_fmu_state("fmi3SetFMUState", &s).unwrap();
            de.push(t0.elapsed().as_secs_f64() * 1e6);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        println!(
            "{:>8.0} s   {:>11}   {:>12.1}   {:>18.1}",
            k as f64 * H,
            bytes.len(),
            median(&mut ser),
            median(&mut de)
        );
    }
}
