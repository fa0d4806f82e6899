//! The `multirotor` FMU: the nonlinear 5-DOF multirotor of `docs/tracking.md` §2
//! (`uavtrack_models::tracking::plant`) — induced drag with wind, attitude and thrust lags,
//! command saturation, RK4 with a maximum internal step — and its camera footprint.
//!
//! Co-Simulation: `do_step` advances the plant with the inputs held. Model Exchange:
//! the nine plant states are the outputs `x_m … thrust`, their derivatives the locals
//! `der(…)`. The initial state is the start values of the state outputs (hover at
//! 20 m by default). Inputs are saturated inside the plant exactly as in the library.
//!
//! This crate is a variable table plus calls into `uavtrack-models`; all FFI lives in
//! `uavtrack-fmu-export`.

use uavtrack_fmu_export::{
    DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo, STANDARD_LOG_CATEGORIES,
    StepOutcome, ValueRef, Variable, export_fmu,
};
use uavtrack_models::tracking::plant::{self, PlantCommand, PlantParams, PlantState};

/// Value references (one table, used by the code and the modelDescription alike).
pub mod vr {
    #![allow(missing_docs)]
    use super::ValueRef;
    pub const TIME: ValueRef = 0;
    pub const MASS: ValueRef = 1;
    pub const G: ValueRef = 2;
    pub const C_DX: ValueRef = 3;
    pub const C_DY: ValueRef = 4;
    pub const TAU_ROLL: ValueRef = 5;
    pub const TAU_PITCH: ValueRef = 6;
    pub const TAU_THRUST: ValueRef = 7;
    pub const TILT_MAX: ValueRef = 8;
    pub const THRUST_MIN: ValueRef = 9;
    pub const THRUST_MAX: ValueRef = 10;
    pub const MAX_STEP: ValueRef = 11;
    pub const ROLL_CMD: ValueRef = 20;
    pub const PITCH_CMD: ValueRef = 21;
    pub const THRUST_CMD: ValueRef = 22;
    pub const WIND_X: ValueRef = 23;
    pub const WIND_Y: ValueRef = 24;
    pub const WIND_Z: ValueRef = 25;
    /// States (x, y, z, vx, vy, vz, roll, pitch, thrust): 30..=38.
    pub const STATE0: ValueRef = 30;
    pub const CAM_X: ValueRef = 39;
    pub const CAM_Y: ValueRef = 40;
    pub const GIMBAL_ROLL: ValueRef = 41;
    pub const GIMBAL_PITCH: ValueRef = 42;
    /// Derivatives of the states: 50..=58.
    pub const DER0: ValueRef = 50;
}

const PI_2: f64 = std::f64::consts::FRAC_PI_2;

static VARIABLES: &[Variable] = &[
    Variable::time(vr::TIME),
    // Parameters (the PlantParams fields, one to one).
    Variable::float64(vr::MASS, "mass_kg")
        .parameter()
        .start_f64(1.5)
        .range(0.01, 1000.0)
        .unit("kg")
        .description("Vehicle mass (cancels in the dynamics)"),
    Variable::float64(vr::G, "g_m_s2")
        .parameter()
        .start_f64(9.81)
        .range(0.1, 100.0)
        .unit("m/s2")
        .description("Gravitational acceleration"),
    Variable::float64(vr::C_DX, "c_dx_s_m")
        .parameter()
        .start_f64(0.03)
        .range(0.0, 10.0)
        .unit("s/m")
        .description("Induced-drag coefficient along the body x axis"),
    Variable::float64(vr::C_DY, "c_dy_s_m")
        .parameter()
        .start_f64(0.03)
        .range(0.0, 10.0)
        .unit("s/m")
        .description("Induced-drag coefficient along the body y axis"),
    Variable::float64(vr::TAU_ROLL, "tau_roll_s")
        .parameter()
        .start_f64(0.15)
        .range(1e-4, 100.0)
        .unit("s")
        .description("Roll lag time constant (seconds, not a rate)"),
    Variable::float64(vr::TAU_PITCH, "tau_pitch_s")
        .parameter()
        .start_f64(0.15)
        .range(1e-4, 100.0)
        .unit("s")
        .description("Pitch lag time constant (seconds, not a rate)"),
    Variable::float64(vr::TAU_THRUST, "tau_thrust_s")
        .parameter()
        .start_f64(0.08)
        .range(1e-4, 100.0)
        .unit("s")
        .description("Thrust lag time constant (seconds, not a rate)"),
    Variable::float64(vr::TILT_MAX, "tilt_max_rad")
        .parameter()
        .start_f64(0.5235987755982988)
        .range(1e-3, 1.5)
        .unit("rad")
        .description("Saturation of the roll and pitch commands"),
    Variable::float64(vr::THRUST_MIN, "thrust_min")
        .parameter()
        .start_f64(0.3)
        .range(0.0, 1.0)
        .unit("1")
        .description("Lower saturation of the normalized thrust command (1 = hover)"),
    Variable::float64(vr::THRUST_MAX, "thrust_max")
        .parameter()
        .start_f64(2.0)
        .range(1.0, 10.0)
        .unit("1")
        .description("Upper saturation of the normalized thrust command (1 = hover)"),
    Variable::float64(vr::MAX_STEP, "max_step_s")
        .parameter()
        .start_f64(0.01)
        .range(1e-6, 1.0)
        .unit("s")
        .description("Longest internal RK4 step"),
    // Inputs.
    Variable::float64(vr::ROLL_CMD, "roll_cmd_rad")
        .input()
        .start_f64(0.0)
        .range(-PI_2, PI_2)
        .unit("rad")
        .description("Commanded roll (saturated at tilt_max_rad)"),
    Variable::float64(vr::PITCH_CMD, "pitch_cmd_rad")
        .input()
        .start_f64(0.0)
        .range(-PI_2, PI_2)
        .unit("rad")
        .description("Commanded pitch (saturated at tilt_max_rad)"),
    Variable::float64(vr::THRUST_CMD, "thrust_cmd")
        .input()
        .start_f64(1.0)
        .range(0.0, 10.0)
        .unit("1")
        .description("Commanded normalized thrust T/(m g), saturated to [thrust_min, thrust_max]"),
    Variable::float64(vr::WIND_X, "wind_x_m_s")
        .input()
        .start_f64(0.0)
        .range(-100.0, 100.0)
        .unit("m/s")
        .description("Wind velocity east (inertial frame, z up)"),
    Variable::float64(vr::WIND_Y, "wind_y_m_s")
        .input()
        .start_f64(0.0)
        .range(-100.0, 100.0)
        .unit("m/s")
        .description("Wind velocity north"),
    Variable::float64(vr::WIND_Z, "wind_z_m_s")
        .input()
        .start_f64(0.0)
        .range(-100.0, 100.0)
        .unit("m/s")
        .description("Wind velocity up"),
    // States (outputs; their start values are the initial state).
    Variable::float64(vr::STATE0, "x_m")
        .output()
        .start_f64(0.0)
        .unit("m")
        .description("Position east"),
    Variable::float64(vr::STATE0 + 1, "y_m")
        .output()
        .start_f64(0.0)
        .unit("m")
        .description("Position north"),
    Variable::float64(vr::STATE0 + 2, "z_m")
        .output()
        .start_f64(20.0)
        .unit("m")
        .description("Altitude (z up)"),
    Variable::float64(vr::STATE0 + 3, "vx_m_s")
        .output()
        .start_f64(0.0)
        .unit("m/s")
        .description("Velocity east"),
    Variable::float64(vr::STATE0 + 4, "vy_m_s")
        .output()
        .start_f64(0.0)
        .unit("m/s")
        .description("Velocity north"),
    Variable::float64(vr::STATE0 + 5, "vz_m_s")
        .output()
        .start_f64(0.0)
        .unit("m/s")
        .description("Velocity up"),
    Variable::float64(vr::STATE0 + 6, "roll_rad")
        .output()
        .start_f64(0.0)
        .unit("rad")
        .description("Roll (about the body x axis, after pitch)"),
    Variable::float64(vr::STATE0 + 7, "pitch_rad")
        .output()
        .start_f64(0.0)
        .unit("rad")
        .description("Pitch (about the inertial y axis)"),
    Variable::float64(vr::STATE0 + 8, "thrust")
        .output()
        .start_f64(1.0)
        .unit("1")
        .description("Normalized thrust T/(m g)"),
    Variable::float64(vr::CAM_X, "cam_x_m")
        .output()
        .unit("m")
        .description("Ground point of a body-fixed nadir camera's boresight, east"),
    Variable::float64(vr::CAM_Y, "cam_y_m")
        .output()
        .unit("m")
        .description("Ground point of a body-fixed nadir camera's boresight, north"),
    Variable::float64(vr::GIMBAL_ROLL, "gimbal_roll_rad")
        .output()
        .unit("rad")
        .description("Gimbal roll that keeps a gimbaled camera nadir (= -roll)"),
    Variable::float64(vr::GIMBAL_PITCH, "gimbal_pitch_rad")
        .output()
        .unit("rad")
        .description("Gimbal pitch that keeps a gimbaled camera nadir (= -pitch)"),
    // Derivatives (Model Exchange).
    Variable::float64(vr::DER0, "der(x_m)")
        .local()
        .unit("m/s")
        .derivative_of(vr::STATE0)
        .description("d x_m / dt"),
    Variable::float64(vr::DER0 + 1, "der(y_m)")
        .local()
        .unit("m/s")
        .derivative_of(vr::STATE0 + 1)
        .description("d y_m / dt"),
    Variable::float64(vr::DER0 + 2, "der(z_m)")
        .local()
        .unit("m/s")
        .derivative_of(vr::STATE0 + 2)
        .description("d z_m / dt"),
    Variable::float64(vr::DER0 + 3, "der(vx_m_s)")
        .local()
        .unit("m/s2")
        .derivative_of(vr::STATE0 + 3)
        .description("d vx / dt"),
    Variable::float64(vr::DER0 + 4, "der(vy_m_s)")
        .local()
        .unit("m/s2")
        .derivative_of(vr::STATE0 + 4)
        .description("d vy / dt"),
    Variable::float64(vr::DER0 + 5, "der(vz_m_s)")
        .local()
        .unit("m/s2")
        .derivative_of(vr::STATE0 + 5)
        .description("d vz / dt"),
    Variable::float64(vr::DER0 + 6, "der(roll_rad)")
        .local()
        .unit("rad/s")
        .derivative_of(vr::STATE0 + 6)
        .description("d roll / dt"),
    Variable::float64(vr::DER0 + 7, "der(pitch_rad)")
        .local()
        .unit("rad/s")
        .derivative_of(vr::STATE0 + 7)
        .description("d pitch / dt"),
    Variable::float64(vr::DER0 + 8, "der(thrust)")
        .local()
        .unit("1/s")
        .derivative_of(vr::STATE0 + 8)
        .description("d thrust / dt"),
];

/// The multirotor model behind the FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Multirotor {
    params: PlantParams,
    command: PlantCommand,
    wind_m_s: [f64; 3],
    state: PlantState,
}

fn state_slot(s: &mut PlantState, i: u32) -> &mut f64 {
    match i {
        0..=2 => &mut s.pos_m[i as usize],
        3..=5 => &mut s.vel_m_s[i as usize - 3],
        6 => &mut s.roll_rad,
        7 => &mut s.pitch_rad,
        _ => &mut s.thrust,
    }
}

impl Multirotor {
    fn param_slot(&mut self, r: ValueRef) -> Option<&mut f64> {
        let p = &mut self.params;
        Some(match r {
            vr::MASS => &mut p.mass_kg,
            vr::G => &mut p.g_m_s2,
            vr::C_DX => &mut p.c_dx_s_m,
            vr::C_DY => &mut p.c_dy_s_m,
            vr::TAU_ROLL => &mut p.tau_roll_s,
            vr::TAU_PITCH => &mut p.tau_pitch_s,
            vr::TAU_THRUST => &mut p.tau_thrust_s,
            vr::TILT_MAX => &mut p.tilt_max_rad,
            vr::THRUST_MIN => &mut p.thrust_min,
            vr::THRUST_MAX => &mut p.thrust_max,
            vr::MAX_STEP => &mut p.max_step_s,
            vr::ROLL_CMD => &mut self.command.roll_rad,
            vr::PITCH_CMD => &mut self.command.pitch_rad,
            vr::THRUST_CMD => &mut self.command.thrust,
            vr::WIND_X..=vr::WIND_Z => &mut self.wind_m_s[(r - vr::WIND_X) as usize],
            r if (vr::STATE0..vr::STATE0 + 9).contains(&r) => {
                state_slot(&mut self.state, r - vr::STATE0)
            }
            _ => return None,
        })
    }

    fn derivative(&self) -> [f64; 9] {
        let c = self.params.saturate(self.command);
        plant::derivative(&self.params, &self.state, &c, self.wind_m_s)
    }
}

impl FmuModel for Multirotor {
    const INFO: ModelInfo = ModelInfo {
        model_name: "multirotor",
        model_identifier: "multirotor",
        instantiation_token: "{6b1f3c3e-2a55-4d0e-9a7e-0c5a8f1e7a01}",
        description: "Nonlinear 5-DOF multirotor (Miller & Rogers 2015): induced drag with wind, \
                      first-order attitude and thrust lags, command saturation, RK4",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 10.0,
            step_size_s: 0.01,
        },
        can_handle_variable_step: true,
        supports_model_exchange: true,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    fn variables() -> std::borrow::Cow<'static, [Variable]> {
        std::borrow::Cow::Borrowed(VARIABLES)
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            params: PlantParams::default(),
            command: PlantCommand::HOVER,
            wind_m_s: [0.0; 3],
            state: PlantState::hover_at([0.0, 0.0, 20.0]),
        })
    }

    fn get_f64(&self, r: ValueRef) -> Option<f64> {
        let s = &self.state;
        Some(match r {
            vr::CAM_X => plant::fixed_camera_footprint_center(s)[0],
            vr::CAM_Y => plant::fixed_camera_footprint_center(s)[1],
            vr::GIMBAL_ROLL => plant::nadir_gimbal_angles(s)[0],
            vr::GIMBAL_PITCH => plant::nadir_gimbal_angles(s)[1],
            r if (vr::DER0..vr::DER0 + 9).contains(&r) => {
                self.derivative()[(r - vr::DER0) as usize]
            }
            // The layer answers time itself; the rest are plain fields (a copy of
            // 26 floats lets one accessor serve both get and set).
            r => {
                let mut copy = *self;
                *copy.param_slot(r)?
            }
        })
    }

    fn set_f64(&mut self, r: ValueRef, v: f64) -> Result<(), String> {
        match self.param_slot(r) {
            Some(slot) => {
                *slot = v;
                Ok(())
            }
            None => Err(format!("no settable Float64 variable with value reference {r}")),
        }
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), String> {
        // `PlantParams::validate` checks the pair thrust_min < thrust_max first and
        // names both bounds.
        self.params.validate().map_err(|e| e.to_string())?;
        if !self.state.is_finite() {
            return Err("the initial state (start values of x_m … thrust) must be finite".into());
        }
        Ok(())
    }

    fn do_step(&mut self, _t_s: f64, h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
        let next = plant::advance(&self.params, &self.state, &self.command, self.wind_m_s, h_s);
        if !next.is_finite() {
            return Err(format!("plant state became non-finite over a {h_s} s step"));
        }
        self.state = next;
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let p = &self.params;
        let mut v = vec![
            p.mass_kg,
            p.g_m_s2,
            p.c_dx_s_m,
            p.c_dy_s_m,
            p.tau_roll_s,
            p.tau_pitch_s,
            p.tau_thrust_s,
            p.tilt_max_rad,
            p.thrust_min,
            p.thrust_max,
            p.max_step_s,
            self.command.roll_rad,
            self.command.pitch_rad,
            self.command.thrust,
        ];
        v.extend(self.wind_m_s);
        let mut s = self.state;
        v.extend((0..9).map(|i| *state_slot(&mut s, i)));
        v.iter().flat_map(|x| x.to_le_bytes()).collect()
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        const N: usize = 11 + 3 + 3 + 9;
        if bytes.len() != 8 * N {
            return Err(format!("multirotor state has {} bytes, expected {}", bytes.len(), 8 * N));
        }
        let v: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        let refs = [
            vr::MASS,
            vr::G,
            vr::C_DX,
            vr::C_DY,
            vr::TAU_ROLL,
            vr::TAU_PITCH,
            vr::TAU_THRUST,
            vr::TILT_MAX,
            vr::THRUST_MIN,
            vr::THRUST_MAX,
            vr::MAX_STEP,
            vr::ROLL_CMD,
            vr::PITCH_CMD,
            vr::THRUST_CMD,
            vr::WIND_X,
            vr::WIND_Y,
            vr::WIND_Z,
        ];
        let mut next = *self;
        for (r, x) in refs.iter().chain(&(vr::STATE0..vr::STATE0 + 9).collect::<Vec<_>>()).zip(v) {
            *next.param_slot(*r).expect("known reference") = x;
        }
        *self = next;
        Ok(())
    }
}

export_fmu!(Multirotor);

uavtrack_fmu_export::model_description_drift_test!(Multirotor);
