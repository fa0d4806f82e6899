//! The `tracker` FMU's outputs: `Tracker::step` at the sample times k · control_period_s
//! with the inputs of the communication step that contains the sample.
//!
//! Semantics restated from the FMU's crate doc: a step [t, t + h) that contains sample
//! times runs the controller once, at the latest of them, with the inputs set at t;
//! the outputs read after the step are that run's (held until the next run; before
//! the first run: hover, thrust_cmd 1, everything else 0/false). A slot's measurement
//! (id ≥ 0, measured) goes to the tracker when its time is newer than the last one
//! seen for that id. Without a tracked target the reference outputs hold the
//! vehicle's position. fallback_count and rejection_events count over the run.

use std::collections::BTreeMap;

use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::mpc::MpcStatus;
use uavtrack_models::tracking::plant::PlantState;
use uavtrack_models::tracking::targets::Measurement;
use uavtrack_models::tracking::tracker::{Tracker, TrackerOutput, TrackerSettings};

use crate::Case;
use crate::io::{BoundInputs, Cell, OutputTable, parse_bool, parse_f64, parse_i32};

/// Number of target slots of the FMU.
const N_SLOTS: usize = 16;

/// Vehicle inputs (name, start value), in `PlantState` order.
const VEHICLE: [(&str, f64); 9] = [
    ("x_m", 0.0),
    ("y_m", 0.0),
    ("z_m", 20.0),
    ("vx_m_s", 0.0),
    ("vy_m_s", 0.0),
    ("vz_m_s", 0.0),
    ("roll_rad", 0.0),
    ("pitch_rad", 0.0),
    ("thrust", 1.0),
];

/// Per-slot inputs (suffix, start value, discrete).
const SLOT_IN: [(&str, f64, bool); 5] = [
    ("id", -1.0, true),
    ("measured", 0.0, true),
    ("x_meas_m", 0.0, false),
    ("y_meas_m", 0.0, false),
    ("t_meas_s", 0.0, false),
];

const SLOT_OUT: [&str; 3] = ["tracked", "rejected", "predicted_in_view"];

/// Applies one `--set` to the settings (`camera` and the fixed-camera tilts are kept
/// aside: they make the mount together).
fn set(
    s: &mut TrackerSettings,
    camera: &mut (String, f64, f64),
    name: &str,
    v: &str,
) -> Result<(), String> {
    let f = || parse_f64(name, v);
    let p = &mut s.plant;
    match name {
        "control_period_s" => s.control_period_s = f()?,
        "fov_x_rad" => s.camera.fov_x_rad = f()?,
        "fov_y_rad" => s.camera.fov_y_rad = f()?,
        "camera_tilt_pitch_rad" => camera.1 = f()?,
        "camera_tilt_roll_rad" => camera.2 = f()?,
        "buffer_m" => s.reference.buffer_m = f()?,
        "z_min_m" => s.reference.z_min_m = f()?,
        "z_ceiling_m" => s.reference.z_ceiling_m = f()?,
        "w_distance" => s.rejection.w_distance = f()?,
        "w_altitude" => s.rejection.w_altitude = f()?,
        "w_spread" => s.rejection.w_spread = f()?,
        "readmit_margin_frac" => s.rejection.readmit_margin_frac = f()?,
        "readmit_hold_s" => s.rejection.readmit_hold_s = f()?,
        "q_xy" => s.weights.q_xy = f()?,
        "q_z" => s.weights.q_z = f()?,
        "q_attitude" => s.weights.q_attitude = f()?,
        "q_footprint" => s.weights.q_footprint = f()?,
        "r_rate" => s.weights.r_rate = f()?,
        "r_thrust" => s.weights.r_thrust = f()?,
        "rate_max_rad_s" => s.rate_max_rad_s = f()?,
        "target_timeout_s" => s.target_timeout_s = f()?,
        "wind_observer_gain" => s.wind_observer_gain = f()?,
        "window_s" => s.accumulator.window_s = f()?,
        "meas_noise_m" => s.accumulator.meas_noise_m = f()?,
        "jerk_psd_m2_s5" => s.accumulator.jerk_psd_m2_s5 = f()?,
        "climb_rate_max_m_s" => s.rejection.climb_rate_max_m_s = f()?,
        "majority_hold_s" => s.rejection.majority_hold_s = f()?,
        "fixed_noise_buffer_gain" => s.fixed_noise_buffer_gain = f()?,
        "model_g_m_s2" => p.g_m_s2 = f()?,
        "model_c_dx_s_m" => p.c_dx_s_m = f()?,
        "model_c_dy_s_m" => p.c_dy_s_m = f()?,
        "model_tau_roll_s" => p.tau_roll_s = f()?,
        "model_tau_pitch_s" => p.tau_pitch_s = f()?,
        "model_tau_thrust_s" => p.tau_thrust_s = f()?,
        "tilt_max_rad" => p.tilt_max_rad = f()?,
        "thrust_min" => p.thrust_min = f()?,
        "thrust_max" => p.thrust_max = f()?,
        "horizon_steps" | "n_particles" | "altitude_bands" => {
            let n = usize::try_from(parse_i32(name, v)?)
                .map_err(|_| format!("--set {name}={v}: must be >= 0"))?;
            match name {
                "horizon_steps" => s.horizon_steps = n,
                "n_particles" => s.n_particles = n,
                _ => s.altitude_bands = n,
            }
        }
        "seed" => {
            s.seed = u64::try_from(parse_i32(name, v)?).map_err(|_| "seed must be >= 0")?;
        }
        "rejection" => s.rejection.enabled = parse_bool(name, v)?,
        "majority_trigger" => s.rejection.majority_trigger = parse_bool(name, v)?,
        "attitude_feedforward" => s.attitude_feedforward = parse_bool(name, v)?,
        "camera" => camera.0 = v.to_string(),
        _ => return Err(format!("--set {name}: the tracker FMU has no such parameter")),
    }
    Ok(())
}

fn slot_name(s: usize, f: &str) -> String {
    format!("target[{s}].{f}")
}

/// The outputs the FMU shows, each named as the FMU names it ([`Shown::columns`]).
#[derive(Debug, Clone, PartialEq)]
struct Shown {
    roll_cmd_rad: f64,
    pitch_cmd_rad: f64,
    thrust_cmd: f64,
    ref_m: [f64; 3],
    z_required_m: f64,
    wind_est_m_s: [f64; 2],
    mpc_status: i32,
    fallback_count: i32,
    active_constraints: i32,
    band: i32,
    tracked_count: i32,
    rejection_events: i32,
    /// Per slot: tracked, rejected, predicted_in_view (the names of `SLOT_OUT`).
    slots: [[bool; 3]; N_SLOTS],
}

impl Shown {
    fn hover() -> Self {
        Self {
            roll_cmd_rad: 0.0,
            pitch_cmd_rad: 0.0,
            thrust_cmd: 1.0,
            ref_m: [0.0; 3],
            z_required_m: 0.0,
            wind_est_m_s: [0.0; 2],
            mpc_status: 0,
            fallback_count: 0,
            active_constraints: 0,
            band: 0,
            tracked_count: 0,
            rejection_events: 0,
            slots: [[false; 3]; N_SLOTS],
        }
    }

    fn update(&mut self, out: &TrackerOutput, vehicle: &PlantState, slot_ids: &[i32]) {
        let c = out.command;
        self.roll_cmd_rad = c.roll_rad;
        self.pitch_cmd_rad = c.pitch_rad;
        self.thrust_cmd = c.thrust;
        self.ref_m = match out.reference {
            Some(r) => [r.center_m[0], r.center_m[1], r.z_m],
            None => vehicle.pos_m,
        };
        self.z_required_m = out.z_required_m;
        self.wind_est_m_s = [out.wind_estimate_m_s[0], out.wind_estimate_m_s[1]];
        self.mpc_status = match out.status {
            MpcStatus::Unconstrained => 0,
            MpcStatus::Constrained => 1,
            MpcStatus::Fallback { .. } => 2,
        };
        self.fallback_count += i32::from(self.mpc_status == 2);
        self.active_constraints = out.active_constraints as i32;
        self.band = out.band as i32;
        self.tracked_count = out.targets.iter().filter(|t| t.tracked).count() as i32;
        self.rejection_events += out.events.len() as i32;
        for (s, &id) in slot_ids.iter().enumerate() {
            let st = out.targets.iter().find(|t| id >= 0 && t.id == id as u32);
            self.slots[s] = st.map_or([false; 3], |t| [t.tracked, t.rejected, t.predicted_in_view]);
        }
    }

    /// The scalar outputs, (FMU variable name, value), in the output CSV's column order.
    fn columns(&self) -> [(&'static str, Cell); 15] {
        let [rx, ry, rz] = self.ref_m;
        let [wx, wy] = self.wind_est_m_s;
        [
            ("roll_cmd_rad", Cell::F(self.roll_cmd_rad)),
            ("pitch_cmd_rad", Cell::F(self.pitch_cmd_rad)),
            ("thrust_cmd", Cell::F(self.thrust_cmd)),
            ("ref_x_m", Cell::F(rx)),
            ("ref_y_m", Cell::F(ry)),
            ("ref_z_m", Cell::F(rz)),
            ("z_required_m", Cell::F(self.z_required_m)),
            ("wind_est_x_m_s", Cell::F(wx)),
            ("wind_est_y_m_s", Cell::F(wy)),
            ("mpc_status", Cell::I(self.mpc_status)),
            ("fallback_count", Cell::I(self.fallback_count)),
            ("active_constraints", Cell::I(self.active_constraints)),
            ("band", Cell::I(self.band)),
            ("tracked_count", Cell::I(self.tracked_count)),
            ("rejection_events", Cell::I(self.rejection_events)),
        ]
    }

    fn cells(&self) -> Vec<Cell> {
        let mut c: Vec<Cell> = self.columns().into_iter().map(|(_, v)| v).collect();
        c.extend(self.slots.iter().flatten().map(|&b| Cell::B(b)));
        c
    }
}

/// The output CSV of the tracker FMU for `case`.
pub fn run(case: &Case) -> Result<String, String> {
    let mut settings = TrackerSettings::default();
    let mut camera = ("gimbaled".to_string(), 0.0, 0.0);
    let mut in_names: Vec<String> = VEHICLE.iter().map(|v| v.0.to_string()).collect();
    let mut starts: Vec<f64> = VEHICLE.iter().map(|v| v.1).collect();
    let mut discrete = vec![false; VEHICLE.len()];
    for s in 0..N_SLOTS {
        for (f, start, d) in SLOT_IN {
            in_names.push(slot_name(s, f));
            starts.push(start);
            discrete.push(d);
        }
    }
    for (name, v) in &case.sets {
        if let Some(i) = in_names.iter().position(|n| n == name) {
            starts[i] = if discrete[i] && (v == "true" || v == "false") {
                f64::from(u8::from(parse_bool(name, v)?))
            } else {
                parse_f64(name, v)?
            };
        } else {
            set(&mut settings, &mut camera, name, v)?;
        }
    }
    settings.camera.mount = match camera.0.as_str() {
        "gimbaled" => CameraMount::Gimbaled,
        "fixed" => CameraMount::Fixed { tilt_pitch_rad: camera.1, tilt_roll_rad: camera.2 },
        other => return Err(format!("camera = `{other}`: expected `gimbaled` or `fixed`")),
    };
    settings.validate().map_err(|e| e.to_string())?;
    let period = settings.control_period_s;
    let mut tracker = Tracker::new(settings).map_err(|e| e.to_string())?;
    let inputs = BoundInputs::new(&case.input, &in_names, starts, discrete, &case.grid)?;

    let mut out_names: Vec<String> =
        Shown::hover().columns().iter().map(|(name, _)| (*name).to_owned()).collect();
    for s in 0..N_SLOTS {
        out_names.extend(SLOT_OUT.iter().map(|f| slot_name(s, f)));
    }
    let mut out = OutputTable::new(&out_names);
    let mut shown = Shown::hover();
    out.row(case.grid[0], &shown.cells());
    let mut seen: BTreeMap<i32, f64> = BTreeMap::new();
    let mut next_sample = 0u64;
    for w in case.grid.windows(2) {
        let (t, h) = (w[0], w[1] - w[0]);
        // Samples k·period in [t, t + h), with a slack of 1e-9 periods for rounding.
        let eps = 1e-9 * period;
        let first = ((t - eps) / period).ceil().max(0.0) as u64;
        let end = ((t + h - eps) / period).ceil().max(0.0) as u64;
        if end > first && end > next_sample {
            let k = end - 1;
            next_sample = end;
            let u = inputs.at(t);
            let vehicle = PlantState {
                pos_m: [u[0], u[1], u[2]],
                vel_m_s: [u[3], u[4], u[5]],
                roll_rad: u[6],
                pitch_rad: u[7],
                thrust: u[8],
            };
            let mut slot_ids = [-1i32; N_SLOTS];
            let mut meas = Vec::new();
            for s in 0..N_SLOTS {
                let v = &u[9 + 5 * s..9 + 5 * s + 5];
                // fmpy hands Integer/Boolean inputs over as integers; so does this.
                let id = v[0] as i32;
                slot_ids[s] = id;
                if id < 0 || v[1] == 0.0 {
                    continue;
                }
                let (x, y, tm) = (v[2], v[3], v[4]);
                if seen.get(&id).is_none_or(|&last| tm > last) {
                    seen.insert(id, tm);
                    meas.push(Measurement { id: id as u32, t_s: tm, pos_m: [x, y] });
                }
            }
            let result = tracker.step(k as f64 * period, &vehicle, &meas);
            shown.update(&result, &vehicle, &slot_ids);
        }
        out.row(w[1], &shown.cells());
    }
    Ok(out.into_text())
}
