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
//! the FMU's state format version ([`FMU_STATE_VERSION`]), the parameters, the inputs,
//! the newest measurement time per id, the next sample index, the outputs and the
//! controller's own state (`uavtrack_models::state`: generator position, measurement
//! windows, rejection timers, previous plan, wind estimate, solver state); its size
//! and the time to restore it do not depend on the run's length (about 11 kB with five
//! targets, see `examples/state_size.rs`). Deserializing builds the controller from the
//! parameters and restores that state into it, bit for bit.

use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field, fields,
};
use uavtrack_models::state::{SaveState as _, StateReader};
use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::mpc::MpcStatus;
use uavtrack_models::tracking::plant::{PlantCommand, PlantState};
use uavtrack_models::tracking::targets::Measurement;
use uavtrack_models::tracking::tracker::{Tracker, TrackerOutput, TrackerSettings};

mod vars;
use vars::FIELDS;

/// Number of target slots.
pub const N_SLOTS: usize = 16;
/// Value-reference stride of the per-slot inputs `target[i].*` (base 300).
const SLOT_IN: u32 = 5;
/// Value-reference stride of the per-slot outputs `target[i].*` (base 700).
const SLOT_OUT: u32 = 3;

/// The inputs of one target slot.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SlotInput {
    id: i32,
    measured: bool,
    x_meas_m: f64,
    y_meas_m: f64,
    t_meas_s: f64,
}

impl Default for SlotInput {
    fn default() -> Self {
        Self { id: -1, measured: false, x_meas_m: 0.0, y_meas_m: 0.0, t_meas_s: 0.0 }
    }
}

/// The inputs at one controller run (their defaults are the inputs' start values).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    vehicle: PlantState,
    slots: [SlotInput; N_SLOTS],
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            vehicle: PlantState { pos_m: [0.0, 0.0, 20.0], thrust: 1.0, ..PlantState::default() },
            slots: [SlotInput::default(); N_SLOTS],
        }
    }
}

/// The outputs of one target slot.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct SlotOutput {
    tracked: bool,
    rejected: bool,
    predicted_in_view: bool,
}

/// The outputs (the command for the current controller period).
#[derive(Debug, Clone, Default, PartialEq)]
struct Outputs {
    roll_cmd_rad: f64,
    pitch_cmd_rad: f64,
    thrust_cmd: f64,
    ref_x_m: f64,
    ref_y_m: f64,
    ref_z_m: f64,
    z_required_m: f64,
    wind_est_x_m_s: f64,
    wind_est_y_m_s: f64,
    mpc_status: i32,
    fallback_count: i32,
    active_constraints: i32,
    band: i32,
    tracked_count: i32,
    rejection_events: i32,
    slots: [SlotOutput; N_SLOTS],
}

/// The tracker model behind the FMU.
#[derive(Debug, Clone)]
pub struct TrackerFmu {
    /// The parameters, bound field by field in `FIELDS` (the camera mount is set
    /// from `camera` and the tilts at the end of initialization).
    settings: TrackerSettings,
    /// `"gimbaled"` or `"fixed"`.
    camera: &'static str,
    /// Fixed camera: mounting pitch relative to the body.
    tilt_pitch_rad: f64,
    /// Fixed camera: mounting roll relative to the body.
    tilt_roll_rad: f64,
    /// Test hook: panic inside `do_step` (feature `test-hooks` only).
    #[cfg(feature = "test-hooks")]
    test_panic_in_do_step: bool,
    inputs: Inputs,
    tracker: Option<Tracker>,
    /// Newest measurement time seen per id.
    seen: std::collections::BTreeMap<i32, f64>,
    /// Sample index of the next controller run.
    next_sample: u64,
    out: Outputs,
}

/// Format version of the tracker FMU's model bytes in a serialized FMU state (the first
/// byte). Version 1 was the journal of inputs replayed on restore; 2 is the state
/// itself. Raise it when the layout below changes; the controller's own part has its
/// version inside (`TRACKER_STATE_VERSION`).
pub const FMU_STATE_VERSION: u8 = 2;

impl TrackerFmu {
    /// The model with every parameter and input at its default (`TrackerSettings::default()`).
    fn fresh() -> Self {
        let settings = TrackerSettings::default();
        let (tilt_pitch_rad, tilt_roll_rad) = match settings.camera.mount {
            CameraMount::Fixed { tilt_pitch_rad, tilt_roll_rad } => (tilt_pitch_rad, tilt_roll_rad),
            CameraMount::Gimbaled => (0.0, 0.0),
        };
        let camera = if settings.camera.mount.is_gimbaled() { "gimbaled" } else { "fixed" };
        Self {
            settings,
            camera,
            tilt_pitch_rad,
            tilt_roll_rad,
            #[cfg(feature = "test-hooks")]
            test_panic_in_do_step: false,
            inputs: Inputs::default(),
            tracker: None,
            seen: Default::default(),
            next_sample: 0,
            out: Self::hover_outputs(),
        }
    }

    fn hover_outputs() -> Outputs {
        Outputs { thrust_cmd: 1.0, ..Outputs::default() }
    }

    /// The settings the parameters describe (range checks were done by the setters;
    /// `TrackerSettings::validate` checks them together).
    fn settings(&self) -> Result<TrackerSettings, String> {
        let mut s = self.settings.clone();
        s.camera.mount = match self.camera {
            "fixed" => CameraMount::Fixed {
                tilt_pitch_rad: self.tilt_pitch_rad,
                tilt_roll_rad: self.tilt_roll_rad,
            },
            _ => CameraMount::Gimbaled,
        };
        // `PlantParams::validate` (inside) checks thrust_min < thrust_max first and
        // names both bounds.
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }

    fn run_controller(&mut self, k: u64) {
        let tracker = self.tracker.as_mut().expect("initialized before stepping");
        let t = k as f64 * tracker.settings().control_period_s;
        let inp = &self.inputs;
        let mut meas = Vec::with_capacity(N_SLOTS);
        for slot in &inp.slots {
            let id = slot.id;
            if id < 0 || !slot.measured {
                continue;
            }
            let tm = slot.t_meas_s;
            let newer = self.seen.get(&id).is_none_or(|&last| tm > last);
            if newer {
                self.seen.insert(id, tm);
                meas.push(Measurement {
                    id: id as u32,
                    t_s: tm,
                    pos_m: [slot.x_meas_m, slot.y_meas_m],
                });
            }
        }
        let out = tracker.step(t, &inp.vehicle, &meas);
        self.write_outputs(&out);
    }

    fn write_outputs(&mut self, out: &TrackerOutput) {
        let o = &mut self.out;
        let PlantCommand { roll_rad, pitch_rad, thrust } = out.command;
        o.roll_cmd_rad = roll_rad;
        o.pitch_cmd_rad = pitch_rad;
        o.thrust_cmd = thrust;
        // No tracked target: the reference outputs hold the vehicle's position.
        let [x, y, z] = out
            .reference
            .map_or(self.inputs.vehicle.pos_m, |r| [r.center_m[0], r.center_m[1], r.z_m]);
        (o.ref_x_m, o.ref_y_m, o.ref_z_m) = (x, y, z);
        o.z_required_m = out.z_required_m;
        [o.wind_est_x_m_s, o.wind_est_y_m_s] = out.wind_estimate_m_s;
        let status = match out.status {
            MpcStatus::Unconstrained => 0,
            MpcStatus::Constrained => 1,
            MpcStatus::Fallback { .. } => 2,
        };
        o.mpc_status = status;
        o.fallback_count += i32::from(status == 2);
        o.active_constraints = out.active_constraints as i32;
        o.band = out.band as i32;
        o.tracked_count = out.targets.iter().filter(|t| t.tracked).count() as i32;
        o.rejection_events += out.events.len() as i32;
        for (slot, inp) in o.slots.iter_mut().zip(&self.inputs.slots) {
            let st = out.targets.iter().find(|t| i64::from(t.id) == i64::from(inp.id));
            *slot = st.map_or(SlotOutput::default(), |t| SlotOutput {
                tracked: t.tracked,
                rejected: t.rejected,
                predicted_in_view: t.predicted_in_view,
            });
        }
    }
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

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn start_values() -> Option<Self> {
        Some(Self::fresh())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self::fresh())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        let settings = self.settings()?;
        self.tracker = Some(Tracker::new(settings).map_err(|e| e.to_string())?);
        self.next_sample = 0;
        self.out = Self::hover_outputs();
        Ok(())
    }

    fn do_step(
        &mut self,
        t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        #[cfg(feature = "test-hooks")]
        if self.test_panic_in_do_step {
            panic!("test_panic_in_do_step is set: deliberate panic inside doStep");
        }
        let period = self.settings.control_period_s;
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
        let mut b = vec![FMU_STATE_VERSION];
        fields::write_parameters(FIELDS, self, &mut b);
        write_inputs(&mut b, &self.inputs);
        put_u32(&mut b, self.seen.len() as u32);
        for (id, t) in &self.seen {
            b.extend(id.to_le_bytes());
            b.extend(t.to_le_bytes());
        }
        b.extend(self.next_sample.to_le_bytes());
        write_outputs(&mut b, &self.out);
        b.push(u8::from(self.tracker.is_some()));
        let tracker = self.tracker.as_ref().map(Tracker::state_bytes).unwrap_or_default();
        b.extend((tracker.len() as u64).to_le_bytes());
        b.extend(tracker);
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "tracker state");
        let version = r.u8()?;
        if version != FMU_STATE_VERSION {
            return Err(format!(
                "tracker state: format version {version}, this FMU reads {FMU_STATE_VERSION} \
                 (a state of another build)"
            )
            .into());
        }
        let mut next = Self::fresh();
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("tracker state: {e}"))?;
        next.inputs = read_inputs(&mut r)?;
        let n = r.u32()? as usize;
        if n.saturating_mul(12) > bytes.len() - r.position() {
            return Err("tracker state: measurement times: count larger than the bytes left".into());
        }
        for _ in 0..n {
            let id = r.i32()?;
            let t = r.f64()?;
            if next.seen.insert(id, t).is_some() {
                return Err(format!("tracker state: measurement time of id {id} twice").into());
            }
        }
        next.next_sample = r.u64()?;
        next.out = read_outputs(&mut r)?;
        let initialized = match r.u8()? {
            0 => false,
            1 => true,
            x => return Err(format!("tracker state: bad initialized flag {x}").into()),
        };
        let len = usize::try_from(r.u64()?).map_err(|_| "tracker state: truncated")?;
        let tracker_bytes = r.take(len)?;
        r.finish()?;
        if initialized {
            let settings = next.settings()?;
            // The controller of these parameters: this instance's when they agree (no
            // matrices to compute again), else a new one; its state from the bytes.
            let mut tracker = match &self.tracker {
                Some(t) if *t.settings() == settings => t.clone(),
                _ => Tracker::new(settings).map_err(|e| e.to_string())?,
            };
            let mut sr = StateReader::new(tracker_bytes);
            tracker
                .restore_state(&mut sr)
                .and_then(|()| sr.finish("tracker state"))
                .map_err(|e| format!("tracker state: controller: {e}"))?;
            next.tracker = Some(tracker);
        } else if !tracker_bytes.is_empty() {
            return Err("tracker state: controller state of an uninitialized instance".into());
        }
        *self = next;
        Ok(())
    }
}

fn put_u32(b: &mut Vec<u8>, v: u32) {
    b.extend(v.to_le_bytes());
}

/// The vehicle state in the order x, y, z, vx, vy, vz, roll, pitch, thrust, then per
/// slot id, measured, x, y, t.
fn write_inputs(b: &mut Vec<u8>, inp: &Inputs) {
    let v = &inp.vehicle;
    for x in v.pos_m.iter().chain(&v.vel_m_s).chain(&[v.roll_rad, v.pitch_rad, v.thrust]) {
        b.extend(x.to_le_bytes());
    }
    for s in &inp.slots {
        b.extend(s.id.to_le_bytes());
        b.push(u8::from(s.measured));
        for x in [s.x_meas_m, s.y_meas_m, s.t_meas_s] {
            b.extend(x.to_le_bytes());
        }
    }
}

fn read_inputs(r: &mut ByteReader<'_>) -> Result<Inputs, String> {
    let mut inp = Inputs::default();
    let v = &mut inp.vehicle;
    for x in v.pos_m.iter_mut().chain(&mut v.vel_m_s) {
        *x = r.f64()?;
    }
    v.roll_rad = r.f64()?;
    v.pitch_rad = r.f64()?;
    v.thrust = r.f64()?;
    for s in &mut inp.slots {
        s.id = r.i32()?;
        s.measured = r.u8()? != 0;
        s.x_meas_m = r.f64()?;
        s.y_meas_m = r.f64()?;
        s.t_meas_s = r.f64()?;
    }
    Ok(inp)
}

/// The outputs: the nine Float64, the six Int32, then per slot three flags.
fn write_outputs(b: &mut Vec<u8>, o: &Outputs) {
    let f = [
        o.roll_cmd_rad,
        o.pitch_cmd_rad,
        o.thrust_cmd,
        o.ref_x_m,
        o.ref_y_m,
        o.ref_z_m,
        o.z_required_m,
        o.wind_est_x_m_s,
        o.wind_est_y_m_s,
    ];
    f.iter().for_each(|x| b.extend(x.to_le_bytes()));
    let i = [
        o.mpc_status,
        o.fallback_count,
        o.active_constraints,
        o.band,
        o.tracked_count,
        o.rejection_events,
    ];
    i.iter().for_each(|x| b.extend(x.to_le_bytes()));
    for s in &o.slots {
        b.extend([u8::from(s.tracked), u8::from(s.rejected), u8::from(s.predicted_in_view)]);
    }
}

fn read_outputs(r: &mut ByteReader<'_>) -> Result<Outputs, String> {
    let mut o = Outputs::default();
    for x in [
        &mut o.roll_cmd_rad,
        &mut o.pitch_cmd_rad,
        &mut o.thrust_cmd,
        &mut o.ref_x_m,
        &mut o.ref_y_m,
        &mut o.ref_z_m,
        &mut o.z_required_m,
        &mut o.wind_est_x_m_s,
        &mut o.wind_est_y_m_s,
    ] {
        *x = r.f64()?;
    }
    for x in [
        &mut o.mpc_status,
        &mut o.fallback_count,
        &mut o.active_constraints,
        &mut o.band,
        &mut o.tracked_count,
        &mut o.rejection_events,
    ] {
        *x = r.i32()?;
    }
    for s in &mut o.slots {
        s.tracked = r.u8()? != 0;
        s.rejected = r.u8()? != 0;
        s.predicted_in_view = r.u8()? != 0;
    }
    Ok(o)
}

export_fmu!(TrackerFmu);

uavtrack_fmu_export::model_description_drift_test!(TrackerFmu);
