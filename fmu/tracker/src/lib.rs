//! The `tracker` FMU: the multi-target tracking controller of `uavtrack_models::tracking::tracker`
//! (accumulator, particle prediction, rejection, minimum-altitude reference, MPC) as a
//! sampled Co-Simulation FMU.
//!
//! Sampling: the controller runs at t_k = k · control_period_s. When the master calls
//! `doStep(t, h)` and a sample time lies in [t, t + h), the controller runs once with
//! the inputs at t (the most recent sample time in the interval is used; the default
//! 0.2 s period with a 0.2 s or shorter communication step runs it exactly at t_k).
//! The outputs read after that `doStep` are the command for [t_k, t_k + period).
//! A master that steps the tracker first in each macro step and then hands its
//! outputs to the plant reproduces `uavtrack_models::tracking::sim::run` exactly.
//!
//! Targets come in through `N_SLOTS` fixed slots: `target[i].id`, `.measured`
//! (a measurement is available), `.x_meas_m`, `.y_meas_m`, `.t_meas_s`. A slot's
//! measurement is used when it is newer than the last one seen for that id.
//!
//! State save/restore: get/set FMU state clones the controller. Serialization writes
//! the parameters and the journal of inputs at every controller run; deserializing
//! rebuilds the controller and replays the journal, which by determinism restores the
//! state bit for bit.

use std::borrow::Cow;

use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo,
    STANDARD_LOG_CATEGORIES, StepOutcome, ValueRef, Variable, export_fmu,
};
use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::mpc::MpcStatus;
use uavtrack_models::tracking::plant::{PlantCommand, PlantState};
use uavtrack_models::tracking::targets::Measurement;
use uavtrack_models::tracking::tracker::{Tracker, TrackerOutput, TrackerSettings};

/// Number of target slots.
pub const N_SLOTS: usize = 16;

/// Float64 parameters: (name, unit, min, max, description); value references 1.. in
/// this order. Each maps one to one onto a `TrackerSettings` field.
const F64_PARAMS: &[(&str, &str, f64, f64, &str)] = &[
    ("control_period_s", "s", 0.01, 10.0, "Controller sample period = MPC step = particle step"),
    ("fov_x_rad", "rad", 0.01, 3.1, "Full field-of-view angle across the image x axis"),
    ("fov_y_rad", "rad", 0.01, 3.1, "Full field-of-view angle across the image y axis"),
    (
        "camera_tilt_pitch_rad",
        "rad",
        -1.5,
        1.5,
        "Fixed camera: mounting pitch relative to the body",
    ),
    ("camera_tilt_roll_rad", "rad", -1.5, 1.5, "Fixed camera: mounting roll relative to the body"),
    ("buffer_m", "m", 0.0, 1000.0, "Buffer added around the target box"),
    ("z_min_m", "m", 0.1, 10000.0, "Lowest reference altitude"),
    ("z_ceiling_m", "m", 0.2, 10000.0, "Ceiling: highest reference altitude"),
    ("w_distance", "1", 0.0, 100.0, "Rejection weight w1 of the distance to the others' centroid"),
    ("w_altitude", "1", 0.0, 100.0, "Rejection weight w2 of the required-altitude drop"),
    ("w_spread", "1", 0.0, 100.0, "Rejection weight w3 of the prediction spread"),
    ("readmit_margin_frac", "1", 0.0, 0.9, "Re-admission margin as a fraction of the ceiling"),
    ("readmit_hold_s", "s", 0.0, 1000.0, "Re-admission hold time"),
    ("q_xy", "1/m2", 0.0, 1e6, "MPC weight on horizontal position error (1/m2)"),
    ("q_z", "1/m2", 0.0, 1e6, "MPC weight on altitude error (1/m2)"),
    ("q_attitude", "1/rad2", 0.0, 1e6, "MPC weight on roll and pitch (1/rad2)"),
    ("q_footprint", "1/m2", 0.0, 1e6, "MPC weight on the footprint error, fixed camera (1/m2)"),
    ("r_rate", "s2/rad2", 1e-9, 1e6, "MPC weight on the commanded roll/pitch rates (s2/rad2)"),
    ("r_thrust", "1", 1e-9, 1e6, "MPC weight on the thrust command deviation from hover"),
    ("rate_max_rad_s", "rad/s", 1e-3, 100.0, "Limit of the commanded roll and pitch rates"),
    ("target_timeout_s", "s", 1e-3, 1000.0, "A target not measured for this long is dropped"),
    ("wind_observer_gain", "1", 0.0, 1.0, "Gain of the wind observer per step (0 = off)"),
    ("window_s", "s", 0.05, 100.0, "Accumulator window of measured positions"),
    ("model_g_m_s2", "m/s2", 0.1, 100.0, "Planning model: gravitational acceleration"),
    ("model_c_dx_s_m", "s/m", 0.0, 10.0, "Planning model: drag coefficient along body x"),
    ("model_c_dy_s_m", "s/m", 0.0, 10.0, "Planning model: drag coefficient along body y"),
    ("model_tau_roll_s", "s", 1e-4, 100.0, "Planning model: roll lag time constant"),
    ("model_tau_pitch_s", "s", 1e-4, 100.0, "Planning model: pitch lag time constant"),
    ("model_tau_thrust_s", "s", 1e-4, 100.0, "Planning model: thrust lag time constant"),
    ("tilt_max_rad", "rad", 1e-3, 1.5, "Limit of the commanded roll and pitch"),
    ("thrust_min", "1", 0.0, 1.0, "Lower limit of the normalized thrust command"),
    ("thrust_max", "1", 1.0, 10.0, "Upper limit of the normalized thrust command"),
];

/// Int32 parameters: (name, min, max, description); value references 100.. in order.
const I32_PARAMS: &[(&str, i32, i32, &str)] = &[
    ("horizon_steps", 1, 200, "MPC and prediction horizon in steps"),
    ("n_particles", 1, 100_000, "Particles per target"),
    ("altitude_bands", 1, 100, "Log-spaced altitude bands of precomputed MPC matrices"),
    ("seed", 0, i32::MAX, "Seed of the particle generator"),
];

/// Boolean parameters: value references 120.. in order.
const BOOL_PARAMS: &[(&str, &str)] = &[
    ("rejection", "Target rejection on"),
    ("attitude_feedforward", "Steady-attitude reference (false: the paper's zero attitude)"),
    ("test_panic_in_do_step", "Test only: panic inside doStep (the FMU must report Error)"),
];

const VR_CAMERA: ValueRef = 130;
const VR_VEHICLE0: ValueRef = 200; // 9 inputs
const VR_SLOT0: ValueRef = 300; // 5 inputs per slot: id, measured, x, y, t
const SLOT_IN: u32 = 5;
const VR_OUT0: ValueRef = 600;
const VR_SLOT_OUT0: ValueRef = 700; // 3 outputs per slot: tracked, rejected, in view
const SLOT_OUT: u32 = 3;

const VEHICLE: [(&str, &str, f64, &str); 9] = [
    ("x_m", "m", 0.0, "Vehicle position east"),
    ("y_m", "m", 0.0, "Vehicle position north"),
    ("z_m", "m", 20.0, "Vehicle altitude (z up)"),
    ("vx_m_s", "m/s", 0.0, "Vehicle velocity east"),
    ("vy_m_s", "m/s", 0.0, "Vehicle velocity north"),
    ("vz_m_s", "m/s", 0.0, "Vehicle velocity up"),
    ("roll_rad", "rad", 0.0, "Vehicle roll"),
    ("pitch_rad", "rad", 0.0, "Vehicle pitch"),
    ("thrust", "1", 1.0, "Vehicle normalized thrust T/(m g)"),
];

/// Float64 outputs, value references 600.. in order.
const F64_OUT: [(&str, &str, &str); 9] = [
    ("roll_cmd_rad", "rad", "Commanded roll"),
    ("pitch_cmd_rad", "rad", "Commanded pitch"),
    ("thrust_cmd", "1", "Commanded normalized thrust"),
    ("ref_x_m", "m", "Reference position east (first horizon step)"),
    ("ref_y_m", "m", "Reference position north (first horizon step)"),
    ("ref_z_m", "m", "Reference altitude (first horizon step)"),
    (
        "z_required_m",
        "m",
        "Largest unclamped required altitude of the tracked set over the horizon",
    ),
    ("wind_est_x_m_s", "m/s", "Estimated wind east"),
    ("wind_est_y_m_s", "m/s", "Estimated wind north"),
];

/// Int32 outputs, value references 620.. in order.
const I32_OUT: [(&str, &str); 6] = [
    ("mpc_status", "0 unconstrained optimum, 1 constrained QP, 2 fallback"),
    ("fallback_count", "Number of MPC fallbacks so far"),
    ("active_constraints", "Active inequality constraints at the solution"),
    ("band", "Altitude band of the MPC matrices"),
    ("tracked_count", "Targets in the tracked set"),
    ("rejection_events", "Rejections and re-admissions so far"),
];

/// The variable table, built for each instance (see `FmuModel::variables`).
fn table() -> Vec<Variable> {
    let d = Defaults::new();
    let mut v = vec![Variable::time(0)];
    for (i, (name, unit, lo, hi, desc)) in F64_PARAMS.iter().enumerate() {
        v.push(
            Variable::float64(1 + i as u32, name)
                .parameter()
                .start_f64(d.f64[i])
                .range(*lo, *hi)
                .unit(unit)
                .description(desc),
        );
    }
    for (i, (name, lo, hi, desc)) in I32_PARAMS.iter().enumerate() {
        v.push(
            Variable::int32(100 + i as u32, name)
                .parameter()
                .start_i32(d.i32[i])
                .range(f64::from(*lo), f64::from(*hi))
                .description(desc),
        );
    }
    for (i, (name, desc)) in BOOL_PARAMS.iter().enumerate() {
        v.push(
            Variable::boolean(120 + i as u32, name)
                .parameter()
                .start_bool(d.bool[i])
                .description(desc),
        );
    }
    v.push(
        Variable::string(VR_CAMERA, "camera")
            .parameter()
            .start_str("gimbaled")
            .description("Camera mount: gimbaled (nadir-stabilized) or fixed (body-mounted)"),
    );
    for (i, (name, unit, start, desc)) in VEHICLE.iter().enumerate() {
        v.push(
            Variable::float64(VR_VEHICLE0 + i as u32, name)
                .input()
                .start_f64(*start)
                .range(-1e7, 1e7)
                .unit(unit)
                .description(desc),
        );
    }
    for s in 0..N_SLOTS as u32 {
        let r = VR_SLOT0 + s * SLOT_IN;
        v.push(
            Variable::int32(r, "id")
                .in_array("target", s as usize)
                .input()
                .start_i32(-1)
                .range(-1.0, f64::from(i32::MAX))
                .description("Id of the target in this slot (-1: empty)"),
        );
        v.push(
            Variable::boolean(r + 1, "measured")
                .in_array("target", s as usize)
                .input()
                .start_bool(false)
                .description("A measurement of this slot's target is available"),
        );
        for (k, (n, u, desc)) in [
            ("x_meas_m", "m", "Measured position east"),
            ("y_meas_m", "m", "Measured position north"),
            ("t_meas_s", "s", "Time of the measurement"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                Variable::float64(r + 2 + k as u32, n)
                    .in_array("target", s as usize)
                    .input()
                    .start_f64(0.0)
                    .range(if *u == "s" { -1e9 } else { -1e7 }, if *u == "s" { 1e9 } else { 1e7 })
                    .unit(u)
                    .description(desc),
            );
        }
    }
    for (i, (name, unit, desc)) in F64_OUT.iter().enumerate() {
        v.push(
            Variable::float64(VR_OUT0 + i as u32, name)
                .output()
                .unit(unit)
                .description(desc)
                .discrete(),
        );
    }
    for (i, (name, desc)) in I32_OUT.iter().enumerate() {
        v.push(Variable::int32(VR_OUT0 + 20 + i as u32, name).output().description(desc));
    }
    for s in 0..N_SLOTS as u32 {
        let r = VR_SLOT_OUT0 + s * SLOT_OUT;
        for (k, (n, desc)) in [
            ("tracked", "The slot's target is in the tracked set"),
            ("rejected", "The slot's target is rejected"),
            ("predicted_in_view", "The estimated position is in the field of view now"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                Variable::boolean(r + k as u32, n)
                    .in_array("target", s as usize)
                    .output()
                    .description(desc),
            );
        }
    }
    v
}

/// The parameter values, in the order of the parameter tables.
#[derive(Debug, Clone, PartialEq)]
struct Defaults {
    f64: Vec<f64>,
    i32: Vec<i32>,
    bool: Vec<bool>,
    camera: String,
}

impl Defaults {
    fn new() -> Self {
        Self::from_settings(&TrackerSettings::default())
    }

    fn from_settings(s: &TrackerSettings) -> Self {
        let (tp, tr) = match s.camera.mount {
            CameraMount::Fixed { tilt_pitch_rad, tilt_roll_rad } => (tilt_pitch_rad, tilt_roll_rad),
            CameraMount::Gimbaled => (0.0, 0.0),
        };
        let p = &s.plant;
        Self {
            f64: vec![
                s.control_period_s,
                s.camera.fov_x_rad,
                s.camera.fov_y_rad,
                tp,
                tr,
                s.reference.buffer_m,
                s.reference.z_min_m,
                s.reference.z_ceiling_m,
                s.rejection.w_distance,
                s.rejection.w_altitude,
                s.rejection.w_spread,
                s.rejection.readmit_margin_frac,
                s.rejection.readmit_hold_s,
                s.weights.q_xy,
                s.weights.q_z,
                s.weights.q_attitude,
                s.weights.q_footprint,
                s.weights.r_rate,
                s.weights.r_thrust,
                s.rate_max_rad_s,
                s.target_timeout_s,
                s.wind_observer_gain,
                s.accumulator.window_s,
                p.g_m_s2,
                p.c_dx_s_m,
                p.c_dy_s_m,
                p.tau_roll_s,
                p.tau_pitch_s,
                p.tau_thrust_s,
                p.tilt_max_rad,
                p.thrust_min,
                p.thrust_max,
            ],
            i32: vec![
                s.horizon_steps as i32,
                s.n_particles as i32,
                s.altitude_bands as i32,
                s.seed as i32,
            ],
            bool: vec![s.rejection.enabled, s.attitude_feedforward, false],
            camera: if s.camera.mount.is_gimbaled() { "gimbaled" } else { "fixed" }.to_string(),
        }
    }

    /// The settings these parameters describe (range checks were done by the setters;
    /// `TrackerSettings::validate` checks them together at the end of initialization).
    fn settings(&self) -> Result<TrackerSettings, String> {
        let f = &self.f64;
        let mut s = TrackerSettings { control_period_s: f[0], ..TrackerSettings::default() };
        s.camera.fov_x_rad = f[1];
        s.camera.fov_y_rad = f[2];
        s.camera.mount = match self.camera.as_str() {
            "gimbaled" => CameraMount::Gimbaled,
            "fixed" => CameraMount::Fixed { tilt_pitch_rad: f[3], tilt_roll_rad: f[4] },
            other => return Err(format!("camera = `{other}`: expected `gimbaled` or `fixed`")),
        };
        s.reference.buffer_m = f[5];
        s.reference.z_min_m = f[6];
        s.reference.z_ceiling_m = f[7];
        s.rejection.w_distance = f[8];
        s.rejection.w_altitude = f[9];
        s.rejection.w_spread = f[10];
        s.rejection.readmit_margin_frac = f[11];
        s.rejection.readmit_hold_s = f[12];
        s.weights.q_xy = f[13];
        s.weights.q_z = f[14];
        s.weights.q_attitude = f[15];
        s.weights.q_footprint = f[16];
        s.weights.r_rate = f[17];
        s.weights.r_thrust = f[18];
        s.rate_max_rad_s = f[19];
        s.target_timeout_s = f[20];
        s.wind_observer_gain = f[21];
        s.accumulator.window_s = f[22];
        let p = &mut s.plant;
        p.g_m_s2 = f[23];
        p.c_dx_s_m = f[24];
        p.c_dy_s_m = f[25];
        p.tau_roll_s = f[26];
        p.tau_pitch_s = f[27];
        p.tau_thrust_s = f[28];
        p.tilt_max_rad = f[29];
        p.thrust_min = f[30];
        p.thrust_max = f[31];
        s.horizon_steps = self.i32[0] as usize;
        s.n_particles = self.i32[1] as usize;
        s.altitude_bands = self.i32[2] as usize;
        s.seed = self.i32[3] as u64;
        s.rejection.enabled = self.bool[0];
        s.attitude_feedforward = self.bool[1];
        // `PlantParams::validate` (inside) checks thrust_min < thrust_max first and
        // names both bounds.
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }
}

/// The inputs at one controller run.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    vehicle: [f64; 9],
    slot_id: [i32; N_SLOTS],
    slot_measured: [bool; N_SLOTS],
    slot_xyt: [[f64; 3]; N_SLOTS],
}

impl Default for Inputs {
    fn default() -> Self {
        let mut vehicle = [0.0; 9];
        for (v, (_, _, start, _)) in vehicle.iter_mut().zip(VEHICLE) {
            *v = start;
        }
        Self {
            vehicle,
            slot_id: [-1; N_SLOTS],
            slot_measured: [false; N_SLOTS],
            slot_xyt: [[0.0; 3]; N_SLOTS],
        }
    }
}

/// The tracker model behind the FMU.
#[derive(Debug, Clone)]
pub struct TrackerFmu {
    params: Defaults,
    inputs: Inputs,
    tracker: Option<Tracker>,
    /// Newest measurement time seen per id.
    seen: std::collections::BTreeMap<i32, f64>,
    /// Sample index of the next controller run.
    next_sample: u64,
    out: Outputs,
    /// (sample index, inputs) of every controller run, for serialization.
    journal: Vec<(u64, Inputs)>,
}

#[derive(Debug, Clone, Default, PartialEq)]
struct Outputs {
    f64: [f64; 9],
    i32: [i32; 6],
    slots: [[bool; 3]; N_SLOTS],
}

impl TrackerFmu {
    fn hover_outputs() -> Outputs {
        let mut o = Outputs::default();
        o.f64[2] = 1.0;
        o
    }

    fn run_controller(&mut self, k: u64) {
        let tracker = self.tracker.as_mut().expect("initialized before stepping");
        let t = k as f64 * tracker.settings().control_period_s;
        let inp = &self.inputs;
        let v = inp.vehicle;
        let vehicle = PlantState {
            pos_m: [v[0], v[1], v[2]],
            vel_m_s: [v[3], v[4], v[5]],
            roll_rad: v[6],
            pitch_rad: v[7],
            thrust: v[8],
        };
        let mut meas = Vec::with_capacity(N_SLOTS);
        for s in 0..N_SLOTS {
            let id = inp.slot_id[s];
            if id < 0 || !inp.slot_measured[s] {
                continue;
            }
            let [x, y, tm] = inp.slot_xyt[s];
            let newer = self.seen.get(&id).is_none_or(|&last| tm > last);
            if newer {
                self.seen.insert(id, tm);
                meas.push(Measurement { id: id as u32, t_s: tm, pos_m: [x, y] });
            }
        }
        let out = tracker.step(t, &vehicle, &meas);
        self.write_outputs(&out);
        self.journal.push((k, self.inputs));
    }

    fn write_outputs(&mut self, out: &TrackerOutput) {
        let o = &mut self.out;
        let PlantCommand { roll_rad, pitch_rad, thrust } = out.command;
        let r = out.reference;
        o.f64 = [
            roll_rad,
            pitch_rad,
            thrust,
            r.map_or(f64::NAN, |r| r.center_m[0]),
            r.map_or(f64::NAN, |r| r.center_m[1]),
            r.map_or(f64::NAN, |r| r.z_m),
            out.z_required_m,
            out.wind_estimate_m_s[0],
            out.wind_estimate_m_s[1],
        ];
        // No tracked target: the reference outputs hold the vehicle's position.
        if r.is_none() {
            o.f64[3] = self.inputs.vehicle[0];
            o.f64[4] = self.inputs.vehicle[1];
            o.f64[5] = self.inputs.vehicle[2];
        }
        let status = match out.status {
            MpcStatus::Unconstrained => 0,
            MpcStatus::Constrained => 1,
            MpcStatus::Fallback { .. } => 2,
        };
        o.i32[0] = status;
        o.i32[1] += i32::from(status == 2);
        o.i32[2] = out.active_constraints as i32;
        o.i32[3] = out.band as i32;
        o.i32[4] = out.targets.iter().filter(|t| t.tracked).count() as i32;
        o.i32[5] += out.events.len() as i32;
        for s in 0..N_SLOTS {
            let id = self.inputs.slot_id[s];
            let st = out.targets.iter().find(|t| i64::from(t.id) == i64::from(id));
            o.slots[s] = st.map_or([false; 3], |t| [t.tracked, t.rejected, t.predicted_in_view]);
        }
    }
}

/// (slot, field) of a per-slot input value reference; fields in the order id,
/// measured, x_meas, y_meas, t_meas.
fn slot_input(r: ValueRef) -> Option<(usize, usize)> {
    let i = r.checked_sub(VR_SLOT0)?;
    (i < SLOT_IN * N_SLOTS as u32).then_some(((i / SLOT_IN) as usize, (i % SLOT_IN) as usize))
}

fn f64_param_index(r: ValueRef) -> Option<usize> {
    let i = r.checked_sub(1)? as usize;
    (i < F64_PARAMS.len()).then_some(i)
}

impl FmuModel for TrackerFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "tracker",
        model_identifier: "tracker",
        instantiation_token: "{0f5b8a52-7c1d-4f61-8d3b-3e9b2f6a9c02}",
        description: "Multi-target tracking controller (Miller & Rogers 2015): particle prediction, \
                      minimum-altitude reference, condensed MPC, target rejection",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 60.0,
            step_size_s: 0.2,
        },
        can_handle_variable_step: true,
        supports_model_exchange: false,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    fn variables() -> Cow<'static, [Variable]> {
        Cow::Owned(table())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            params: Defaults::new(),
            inputs: Inputs::default(),
            tracker: None,
            seen: Default::default(),
            next_sample: 0,
            out: Self::hover_outputs(),
            journal: Vec::new(),
        })
    }

    fn get_f64(&self, r: ValueRef) -> Option<f64> {
        if let Some(i) = f64_param_index(r) {
            return Some(self.params.f64[i]);
        }
        match r {
            r if (VR_VEHICLE0..VR_VEHICLE0 + 9).contains(&r) => {
                Some(self.inputs.vehicle[(r - VR_VEHICLE0) as usize])
            }
            r if slot_input(r).is_some() => {
                let (s, k) = slot_input(r)?;
                (k >= 2).then(|| self.inputs.slot_xyt[s][k - 2])
            }
            r if (VR_OUT0..VR_OUT0 + F64_OUT.len() as u32).contains(&r) => {
                Some(self.out.f64[(r - VR_OUT0) as usize])
            }
            _ => None,
        }
    }

    fn set_f64(&mut self, r: ValueRef, v: f64) -> Result<(), String> {
        if let Some(i) = f64_param_index(r) {
            self.params.f64[i] = v;
            return Ok(());
        }
        match r {
            r if (VR_VEHICLE0..VR_VEHICLE0 + 9).contains(&r) => {
                self.inputs.vehicle[(r - VR_VEHICLE0) as usize] = v
            }
            r if slot_input(r).is_some_and(|(_, k)| k >= 2) => {
                let (s, k) = slot_input(r).expect("checked by the guard");
                self.inputs.slot_xyt[s][k - 2] = v;
            }
            _ => return Err(format!("no settable Float64 variable with value reference {r}")),
        }
        Ok(())
    }

    fn get_i32(&self, r: ValueRef) -> Option<i32> {
        match r {
            100..=103 => Some(self.params.i32[(r - 100) as usize]),
            r if slot_input(r).is_some_and(|(_, k)| k == 0) => {
                slot_input(r).map(|(s, _)| self.inputs.slot_id[s])
            }
            r if (VR_OUT0 + 20..VR_OUT0 + 26).contains(&r) => {
                Some(self.out.i32[(r - VR_OUT0 - 20) as usize])
            }
            _ => None,
        }
    }

    fn set_i32(&mut self, r: ValueRef, v: i32) -> Result<(), String> {
        match r {
            100..=103 => self.params.i32[(r - 100) as usize] = v,
            r if slot_input(r).is_some_and(|(_, k)| k == 0) => {
                self.inputs.slot_id[slot_input(r).expect("checked by the guard").0] = v;
            }
            _ => return Err(format!("no settable Int32 variable with value reference {r}")),
        }
        Ok(())
    }

    fn get_bool(&self, r: ValueRef) -> Option<bool> {
        match r {
            120..=122 => Some(self.params.bool[(r - 120) as usize]),
            r if slot_input(r).is_some_and(|(_, k)| k == 1) => {
                slot_input(r).map(|(s, _)| self.inputs.slot_measured[s])
            }
            r if (VR_SLOT_OUT0..VR_SLOT_OUT0 + SLOT_OUT * N_SLOTS as u32).contains(&r) => {
                let (s, k) = ((r - VR_SLOT_OUT0) / SLOT_OUT, (r - VR_SLOT_OUT0) % SLOT_OUT);
                Some(self.out.slots[s as usize][k as usize])
            }
            _ => None,
        }
    }

    fn set_bool(&mut self, r: ValueRef, v: bool) -> Result<(), String> {
        match r {
            120..=122 => self.params.bool[(r - 120) as usize] = v,
            r if slot_input(r).is_some_and(|(_, k)| k == 1) => {
                self.inputs.slot_measured[slot_input(r).expect("checked by the guard").0] = v;
            }
            _ => return Err(format!("no settable Boolean variable with value reference {r}")),
        }
        Ok(())
    }

    fn get_str(&self, r: ValueRef) -> Option<&str> {
        (r == VR_CAMERA).then_some(self.params.camera.as_str())
    }

    fn set_str(&mut self, r: ValueRef, v: &str) -> Result<(), String> {
        if r != VR_CAMERA {
            return Err(format!("no String variable with value reference {r}"));
        }
        if v != "gimbaled" && v != "fixed" {
            return Err(format!("camera = `{v}`: expected `gimbaled` or `fixed`"));
        }
        self.params.camera = v.to_string();
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), String> {
        let settings = self.params.settings()?;
        self.tracker = Some(Tracker::new(settings).map_err(|e| e.to_string())?);
        self.next_sample = 0;
        self.out = Self::hover_outputs();
        Ok(())
    }

    fn do_step(&mut self, t_s: f64, h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
        if self.params.bool[2] {
            panic!("test_panic_in_do_step is set: deliberate panic inside doStep");
        }
        let period = self.params.f64[0];
        // Sample times k·period in [t, t + h) (a relative slack absorbs rounding of
        // the master's time grid); run once, at the latest of them.
        let eps = 1e-9 * period;
        let first = ((t_s - eps) / period).ceil().max(0.0) as u64;
        let last_excl = ((t_s + h_s - eps) / period).ceil().max(0.0) as u64;
        if last_excl > first && last_excl > self.next_sample {
            let k = last_excl - 1;
            self.run_controller(k);
            self.next_sample = k + 1;
        }
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        let p = &self.params;
        put_u32(&mut b, p.f64.len() as u32);
        p.f64.iter().for_each(|v| b.extend(v.to_le_bytes()));
        put_u32(&mut b, p.i32.len() as u32);
        p.i32.iter().for_each(|v| b.extend(v.to_le_bytes()));
        put_u32(&mut b, p.bool.len() as u32);
        b.extend(p.bool.iter().map(|&v| u8::from(v)));
        put_u32(&mut b, p.camera.len() as u32);
        b.extend(p.camera.as_bytes());
        b.push(u8::from(self.tracker.is_some()));
        put_u32(&mut b, self.journal.len() as u32);
        for (k, inp) in &self.journal {
            b.extend(k.to_le_bytes());
            write_inputs(&mut b, inp);
        }
        write_inputs(&mut b, &self.inputs);
        b.extend(self.next_sample.to_le_bytes());
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = ByteReader::new(bytes, "tracker state");
        let mut params = Defaults::new();
        let n = r.u32()? as usize;
        if n != params.f64.len() {
            return Err(format!(
                "tracker state: {n} Float64 parameters, expected {}",
                params.f64.len()
            ));
        }
        for v in &mut params.f64 {
            *v = r.f64()?;
        }
        let n = r.u32()? as usize;
        if n != params.i32.len() {
            return Err("tracker state: wrong number of Int32 parameters".into());
        }
        for v in &mut params.i32 {
            *v = r.i32()?;
        }
        let n = r.u32()? as usize;
        if n != params.bool.len() {
            return Err("tracker state: wrong number of Boolean parameters".into());
        }
        for v in &mut params.bool {
            *v = r.u8()? != 0;
        }
        let n = r.u32()? as usize;
        params.camera = String::from_utf8(r.take(n)?.to_vec())
            .map_err(|_| "tracker state: camera is not UTF-8")?;
        let initialized = r.u8()? != 0;
        let mut next = Self {
            params,
            inputs: Inputs::default(),
            tracker: None,
            seen: Default::default(),
            next_sample: 0,
            out: Self::hover_outputs(),
            journal: Vec::new(),
        };
        let n = r.u32()? as usize;
        let mut journal = Vec::with_capacity(n.min(1 << 20));
        for _ in 0..n {
            let k = r.u64()?;
            journal.push((k, read_inputs(&mut r)?));
        }
        let inputs = read_inputs(&mut r)?;
        let next_sample = r.u64()?;
        r.finish()?;
        if initialized {
            next.exit_initialization(&mut Logger::capture(STANDARD_LOG_CATEGORIES))?;
            for (k, inp) in journal {
                next.inputs = inp;
                next.run_controller(k);
            }
        }
        next.inputs = inputs;
        next.next_sample = next_sample;
        *self = next;
        Ok(())
    }
}

fn put_u32(b: &mut Vec<u8>, v: u32) {
    b.extend(v.to_le_bytes());
}

fn write_inputs(b: &mut Vec<u8>, inp: &Inputs) {
    inp.vehicle.iter().for_each(|v| b.extend(v.to_le_bytes()));
    for s in 0..N_SLOTS {
        b.extend(inp.slot_id[s].to_le_bytes());
        b.push(u8::from(inp.slot_measured[s]));
        inp.slot_xyt[s].iter().for_each(|v| b.extend(v.to_le_bytes()));
    }
}

fn read_inputs(r: &mut ByteReader<'_>) -> Result<Inputs, String> {
    let mut inp = Inputs::default();
    for v in &mut inp.vehicle {
        *v = r.f64()?;
    }
    for s in 0..N_SLOTS {
        inp.slot_id[s] = r.i32()?;
        inp.slot_measured[s] = r.u8()? != 0;
        for v in &mut inp.slot_xyt[s] {
            *v = r.f64()?;
        }
    }
    Ok(inp)
}

export_fmu!(TrackerFmu);

uavtrack_fmu_export::model_description_drift_test!(TrackerFmu);
