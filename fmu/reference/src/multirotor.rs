//! The `multirotor` FMU's outputs: `rigid_body::advance` (`plant = rigid-body`, the
//! default) or `plant::advance` (`plant = lag`) over each communication step with the
//! inputs held, from the initial state given by the start values of the state outputs
//! (hover at 20 m by default).

use uavtrack_models::frames;
use uavtrack_models::tracking::plant::{self, PlantCommand, PlantParams};
use uavtrack_models::tracking::rigid_body::{self, RigidBodyParams, RigidBodyState};

use crate::Case;
use crate::io::{BoundInputs, Cell, OutputTable, parse_f64};

/// Inputs: (name, start value).
const INPUTS: [(&str, f64); 6] = [
    ("roll_cmd_rad", 0.0),
    ("pitch_cmd_rad", 0.0),
    ("thrust_cmd", 1.0),
    ("wind_x_m_s", 0.0),
    ("wind_y_m_s", 0.0),
    ("wind_z_m_s", 0.0),
];

/// The state outputs: `PlantState` order, then the rigid body's seven more.
const STATES: [&str; 16] = [
    "x_m",
    "y_m",
    "z_m",
    "vx_m_s",
    "vy_m_s",
    "vz_m_s",
    "roll_rad",
    "pitch_rad",
    "thrust",
    "yaw_rad",
    "p_rad_s",
    "q_rad_s",
    "r_rad_s",
    "torque_x_n_m",
    "torque_y_n_m",
    "torque_z_n_m",
];

fn rb_param<'a>(p: &'a mut RigidBodyParams, name: &str) -> Option<&'a mut f64> {
    Some(match name {
        "inertia_xx_kg_m2" => &mut p.inertia_kg_m2[0],
        "inertia_yy_kg_m2" => &mut p.inertia_kg_m2[1],
        "inertia_zz_kg_m2" => &mut p.inertia_kg_m2[2],
        "tau_rotor_s" => &mut p.tau_rotor_s,
        "k_angle_1_s" => &mut p.k_angle_1_s,
        "k_yaw_1_s" => &mut p.k_yaw_1_s,
        "k_rate_1_s" => &mut p.k_rate_1_s,
        "rate_max_rad_s" => &mut p.rate_max_rad_s,
        "yaw_rate_max_rad_s" => &mut p.yaw_rate_max_rad_s,
        "torque_max_n_m" => &mut p.torque_max_n_m,
        "yaw_torque_max_n_m" => &mut p.yaw_torque_max_n_m,
        "rb_max_step_s" => &mut p.max_step_s,
        _ => return None,
    })
}

/// The remaining outputs.
const DERIVED: [&str; 4] = ["cam_x_m", "cam_y_m", "gimbal_roll_rad", "gimbal_pitch_rad"];

fn param<'a>(p: &'a mut PlantParams, name: &str) -> Option<&'a mut f64> {
    Some(match name {
        "mass_kg" => &mut p.mass_kg,
        "g_m_s2" => &mut p.g_m_s2,
        "c_dx_s_m" => &mut p.c_dx_s_m,
        "c_dy_s_m" => &mut p.c_dy_s_m,
        "tau_roll_s" => &mut p.tau_roll_s,
        "tau_pitch_s" => &mut p.tau_pitch_s,
        "tau_thrust_s" => &mut p.tau_thrust_s,
        "tilt_max_rad" => &mut p.tilt_max_rad,
        "thrust_min" => &mut p.thrust_min,
        "thrust_max" => &mut p.thrust_max,
        "max_step_s" => &mut p.max_step_s,
        _ => return None,
    })
}

/// The rigid body's state from the output order (`STATES`).
fn rigid_from(a: &[f64; 16]) -> RigidBodyState {
    let v3 = |i: usize| [a[i], a[i + 1], a[i + 2]];
    RigidBodyState {
        pos_m: v3(0),
        vel_m_s: v3(3),
        euler_rad: [a[6], a[7], a[9]],
        rate_rad_s: v3(10),
        thrust: a[8],
        torque_n_m: v3(13),
    }
}

/// The output order (`STATES`) of a rigid-body state.
fn rigid_array(s: &RigidBodyState) -> [f64; 16] {
    let mut a = [0.0; 16];
    a[0..3].copy_from_slice(&s.pos_m);
    a[3..6].copy_from_slice(&s.vel_m_s);
    a[6] = s.euler_rad[0];
    a[7] = s.euler_rad[1];
    a[8] = s.thrust;
    a[9] = s.euler_rad[2];
    a[10..13].copy_from_slice(&s.rate_rad_s);
    a[13..16].copy_from_slice(&s.torque_n_m);
    a
}

fn outputs(a: &[f64; 16], rigid: bool) -> Vec<Cell> {
    let s = rigid_from(a).pose();
    let cam = if rigid {
        let r = rigid_body::inertial_from_body([a[6], a[7], a[9]]);
        frames::ground_point(s.pos_m, [-r[0][2], -r[1][2], -r[2][2]])
            .unwrap_or_else(|| plant::fixed_camera_footprint_center(&s))
    } else {
        plant::fixed_camera_footprint_center(&s)
    };
    let gimbal = plant::nadir_gimbal_angles(&s);
    a.iter().copied().chain([cam[0], cam[1], gimbal[0], gimbal[1]]).map(Cell::F).collect()
}

/// The output CSV of the multirotor for `case`.
pub fn run(case: &Case) -> Result<String, String> {
    let mut params = PlantParams::default();
    let mut rb = RigidBodyParams::default();
    let mut rigid = true;
    let mut x0 = rigid_array(&RigidBodyState::hover_at([0.0, 0.0, 20.0]));
    let mut starts: Vec<f64> = INPUTS.iter().map(|i| i.1).collect();
    for (name, v) in &case.sets {
        if name == "plant" {
            rigid = match v.as_str() {
                "rigid-body" => true,
                "lag" => false,
                _ => return Err(format!("--set plant={v}: expected rigid-body or lag")),
            };
            continue;
        }
        let v = parse_f64(name, v)?;
        if let Some(slot) = rb_param(&mut rb, name) {
            *slot = v;
        } else if let Some(slot) = param(&mut params, name) {
            *slot = v;
        } else if let Some(i) = STATES.iter().position(|s| s == name) {
            x0[i] = v;
        } else if let Some(i) = INPUTS.iter().position(|s| s.0 == name) {
            starts[i] = v;
        } else {
            return Err(format!(
                "--set {name}: the multirotor has no such parameter or start value"
            ));
        }
    }
    params.validate().map_err(|e| e.to_string())?;
    // Shared with the lag plant's parameters, as in the FMU.
    let rb = RigidBodyParams {
        mass_kg: params.mass_kg,
        g_m_s2: params.g_m_s2,
        c_dx_s_m: params.c_dx_s_m,
        c_dy_s_m: params.c_dy_s_m,
        tilt_max_rad: params.tilt_max_rad,
        thrust_min: params.thrust_min,
        thrust_max: params.thrust_max,
        ..rb
    };
    rb.validate().map_err(|e| e.to_string())?;
    let names: Vec<String> = INPUTS.iter().map(|i| i.0.to_string()).collect();
    let inputs = BoundInputs::new(&case.input, &names, starts, vec![false; 6], &case.grid)?;

    let out_names: Vec<String> = STATES.iter().chain(&DERIVED).map(|s| s.to_string()).collect();
    let mut out = OutputTable::new(&out_names);
    let mut state = x0;
    out.row(case.grid[0], &outputs(&state, rigid));
    for w in case.grid.windows(2) {
        let (t, h) = (w[0], w[1] - w[0]);
        let u = inputs.at(t);
        let command = PlantCommand { roll_rad: u[0], pitch_rad: u[1], thrust: u[2] };
        let wind = [u[3], u[4], u[5]];
        if rigid {
            state = rigid_array(&rigid_body::advance(&rb, &rigid_from(&state), &command, wind, h));
        } else {
            // The lag plant moves its nine states; the rigid body's seven stay frozen.
            let s = rigid_from(&state).pose();
            let n = plant::advance(&params, &s, &command, wind, h);
            let [x, y, z] = n.pos_m;
            let [vx, vy, vz] = n.vel_m_s;
            state[..9].copy_from_slice(&[x, y, z, vx, vy, vz, n.roll_rad, n.pitch_rad, n.thrust]);
        }
        out.row(w[1], &outputs(&state, rigid));
    }
    Ok(out.into_text())
}
