//! The inputs shared by the benchmarks (`benches/particles.rs`, `benches/mpc.rs`) and the
//! examples that profile or export the same problems (`examples/kernels.rs`,
//! `examples/export_qp.rs`), included by each with `#[path]`: one definition, so the
//! profiled and the timed problems cannot drift apart.

// Each includer uses a part of it.
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};
use serde_json::Value;
use uavtrack_models::tracking::accumulator::{MotionEstimate, MotionSigma};
use uavtrack_models::tracking::linear::Discrete;
use uavtrack_models::tracking::mpc::{CondensedMpc, MpcLimits, MpcSettings, MpcWeights};
use uavtrack_models::tracking::target_motion::MotionParams;

/// The known-answer MPC case (in `fixtures/`): K = 25, 75 variables, 250 rows.
pub const MPC_CASE: &str = "mpc/qp_case_gimbaled.json";

/// Ten walker-to-cyclist targets with the accumulator's default sigma floors.
pub fn targets() -> Vec<MotionEstimate> {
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

/// A JSON array of numbers as a vector.
pub fn vector(v: &Value) -> DVector<f64> {
    let a = v.as_array().unwrap();
    DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().unwrap()))
}

/// A JSON array of rows as a matrix.
pub fn matrix(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let nc = rows[0].as_array().unwrap().len();
    DMatrix::from_row_iterator(
        rows.len(),
        nc,
        rows.iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap())),
    )
}

/// The MPC of the known-answer case with `settings`, its discrete model, x0 and Yr.
pub fn mpc_case(settings: &MpcSettings) -> (CondensedMpc, Discrete, DVector<f64>, DVector<f64>) {
    let json: Value = serde_json::from_str(&uavtrack_fixtures::read(MPC_CASE)).unwrap();
    let discrete = Discrete { a: matrix(&json["Ad"]), b: matrix(&json["Bd"]), dt_s: 0.2 };
    let r = vector(&json["R"]);
    let weights = MpcWeights { q: vector(&json["Q"]).as_slice().to_vec(), r: [r[0], r[1], r[2]] };
    let limits = MpcLimits {
        tilt_max_rad: 30f64.to_radians(),
        thrust_min: 0.3,
        thrust_max: 2.0,
        rate_max_rad_s: 1.0,
    };
    let mpc =
        CondensedMpc::new(&discrete, &matrix(&json["C"]), &weights, &limits, settings).unwrap();
    (mpc, discrete, vector(&json["x0"]), vector(&json["Yr"]))
}
