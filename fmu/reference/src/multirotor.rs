//! The `multirotor` FMU's outputs: `plant::advance` over each communication step with
//! the inputs held, from the initial state given by the start values of the state
//! outputs (hover at 20 m by default).

use uavtrack_models::tracking::plant::{self, PlantCommand, PlantParams, PlantState};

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

/// The state outputs, in `PlantState` order.
const STATES: [&str; 9] =
    ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust"];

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

fn state_array(s: &PlantState) -> [f64; 9] {
    let [x, y, z] = s.pos_m;
    let [vx, vy, vz] = s.vel_m_s;
    [x, y, z, vx, vy, vz, s.roll_rad, s.pitch_rad, s.thrust]
}

fn state_from(a: [f64; 9]) -> PlantState {
    PlantState {
        pos_m: [a[0], a[1], a[2]],
        vel_m_s: [a[3], a[4], a[5]],
        roll_rad: a[6],
        pitch_rad: a[7],
        thrust: a[8],
    }
}

fn outputs(s: &PlantState) -> Vec<Cell> {
    let cam = plant::fixed_camera_footprint_center(s);
    let gimbal = plant::nadir_gimbal_angles(s);
    state_array(s).into_iter().chain([cam[0], cam[1], gimbal[0], gimbal[1]]).map(Cell::F).collect()
}

/// The output CSV of the multirotor for `case`.
pub fn run(case: &Case) -> Result<String, String> {
    let mut params = PlantParams::default();
    let mut x0 = state_array(&PlantState::hover_at([0.0, 0.0, 20.0]));
    let mut starts: Vec<f64> = INPUTS.iter().map(|i| i.1).collect();
    for (name, v) in &case.sets {
        let v = parse_f64(name, v)?;
        if let Some(slot) = param(&mut params, name) {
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
    let names: Vec<String> = INPUTS.iter().map(|i| i.0.to_string()).collect();
    let inputs = BoundInputs::new(&case.input, &names, starts, vec![false; 6], &case.grid)?;

    let out_names: Vec<String> = STATES.iter().chain(&DERIVED).map(|s| s.to_string()).collect();
    let mut out = OutputTable::new(&out_names);
    let mut state = state_from(x0);
    out.row(case.grid[0], &outputs(&state));
    for w in case.grid.windows(2) {
        let (t, h) = (w[0], w[1] - w[0]);
        let u = inputs.at(t);
        let command = PlantCommand { roll_rad: u[0], pitch_rad: u[1], thrust: u[2] };
        state = plant::advance(&params, &state, &command, [u[3], u[4], u[5]], h);
        out.row(w[1], &outputs(&state));
    }
    Ok(out.into_text())
}
