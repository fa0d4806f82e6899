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
    ByteReader, DefaultExperiment, Field, FmuModel, Initial, InstantiateContext, Logger,
    ModelError, ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field,
    fields,
};
use uavtrack_models::tracking::plant::{self, PlantCommand, PlantParams, PlantState};

const PI_2: f64 = std::f64::consts::FRAC_PI_2;

/// The variable table: each variable with its explicit, stable value reference and
/// the field it reads or writes (see `uavtrack_fmu_export::fields`); start values
/// from `Multirotor::fresh()` (`PlantParams::default()`, hover at 20 m). Never
/// renumber: the committed modelDescriptions are the golden list.
const FIELDS: &[Field<Multirotor>] = &[
    Field::time(0),
    // Parameters (the PlantParams fields, one to one).
    field!(
        f64,
        Variable::float64(1, "mass_kg")
            .parameter()
            .range(0.01, 1000.0)
            .unit("kg")
            .description("Vehicle mass (cancels in the dynamics)"),
        |m, _| m.params.mass_kg
    ),
    field!(
        f64,
        Variable::float64(2, "g_m_s2")
            .parameter()
            .range(0.1, 100.0)
            .unit("m/s2")
            .description("Gravitational acceleration"),
        |m, _| m.params.g_m_s2
    ),
    field!(
        f64,
        Variable::float64(3, "c_dx_s_m")
            .parameter()
            .range(0.0, 10.0)
            .unit("s/m")
            .description("Induced-drag coefficient along the body x axis"),
        |m, _| m.params.c_dx_s_m
    ),
    field!(
        f64,
        Variable::float64(4, "c_dy_s_m")
            .parameter()
            .range(0.0, 10.0)
            .unit("s/m")
            .description("Induced-drag coefficient along the body y axis"),
        |m, _| m.params.c_dy_s_m
    ),
    field!(
        f64,
        Variable::float64(5, "tau_roll_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Roll lag time constant (seconds, not a rate)"),
        |m, _| m.params.tau_roll_s
    ),
    field!(
        f64,
        Variable::float64(6, "tau_pitch_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Pitch lag time constant (seconds, not a rate)"),
        |m, _| m.params.tau_pitch_s
    ),
    field!(
        f64,
        Variable::float64(7, "tau_thrust_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Thrust lag time constant (seconds, not a rate)"),
        |m, _| m.params.tau_thrust_s
    ),
    field!(
        f64,
        Variable::float64(8, "tilt_max_rad")
            .parameter()
            .range(1e-3, 1.5)
            .unit("rad")
            .description("Saturation of the roll and pitch commands"),
        |m, _| m.params.tilt_max_rad
    ),
    field!(
        f64,
        Variable::float64(9, "thrust_min")
            .parameter()
            .range(0.0, 1.0)
            .unit("1")
            .description("Lower saturation of the normalized thrust command (1 = hover)"),
        |m, _| m.params.thrust_min
    ),
    field!(
        f64,
        Variable::float64(10, "thrust_max")
            .parameter()
            .range(1.0, 10.0)
            .unit("1")
            .description("Upper saturation of the normalized thrust command (1 = hover)"),
        |m, _| m.params.thrust_max
    ),
    field!(
        f64,
        Variable::float64(11, "max_step_s")
            .parameter()
            .range(1e-6, 1.0)
            .unit("s")
            .description("Longest internal RK4 step"),
        |m, _| m.params.max_step_s
    ),
    // Inputs.
    field!(
        f64,
        Variable::float64(20, "roll_cmd_rad")
            .input()
            .range(-PI_2, PI_2)
            .unit("rad")
            .description("Commanded roll (saturated at tilt_max_rad)"),
        |m, _| m.command.roll_rad
    ),
    field!(
        f64,
        Variable::float64(21, "pitch_cmd_rad")
            .input()
            .range(-PI_2, PI_2)
            .unit("rad")
            .description("Commanded pitch (saturated at tilt_max_rad)"),
        |m, _| m.command.pitch_rad
    ),
    field!(
        f64,
        Variable::float64(22, "thrust_cmd").input().range(0.0, 10.0).unit("1").description(
            "Commanded normalized thrust T/(m g), saturated to [thrust_min, thrust_max]"
        ),
        |m, _| m.command.thrust
    ),
    field!(
        f64,
        Variable::float64(23, "wind_x_m_s")
            .input()
            .range(-100.0, 100.0)
            .unit("m/s")
            .description("Wind velocity east (inertial frame, z up)"),
        |m, _| m.wind_m_s[0]
    ),
    field!(
        f64,
        Variable::float64(24, "wind_y_m_s")
            .input()
            .range(-100.0, 100.0)
            .unit("m/s")
            .description("Wind velocity north"),
        |m, _| m.wind_m_s[1]
    ),
    field!(
        f64,
        Variable::float64(25, "wind_z_m_s")
            .input()
            .range(-100.0, 100.0)
            .unit("m/s")
            .description("Wind velocity up"),
        |m, _| m.wind_m_s[2]
    ),
    // States (outputs; their start values are the initial state).
    field!(
        f64,
        Variable::float64(30, "x_m")
            .output()
            .initial(Initial::Exact)
            .unit("m")
            .description("Position east"),
        |m, _| m.state.pos_m[0]
    ),
    field!(
        f64,
        Variable::float64(31, "y_m")
            .output()
            .initial(Initial::Exact)
            .unit("m")
            .description("Position north"),
        |m, _| m.state.pos_m[1]
    ),
    field!(
        f64,
        Variable::float64(32, "z_m")
            .output()
            .initial(Initial::Exact)
            .unit("m")
            .description("Altitude (z up)"),
        |m, _| m.state.pos_m[2]
    ),
    field!(
        f64,
        Variable::float64(33, "vx_m_s")
            .output()
            .initial(Initial::Exact)
            .unit("m/s")
            .description("Velocity east"),
        |m, _| m.state.vel_m_s[0]
    ),
    field!(
        f64,
        Variable::float64(34, "vy_m_s")
            .output()
            .initial(Initial::Exact)
            .unit("m/s")
            .description("Velocity north"),
        |m, _| m.state.vel_m_s[1]
    ),
    field!(
        f64,
        Variable::float64(35, "vz_m_s")
            .output()
            .initial(Initial::Exact)
            .unit("m/s")
            .description("Velocity up"),
        |m, _| m.state.vel_m_s[2]
    ),
    field!(
        f64,
        Variable::float64(36, "roll_rad")
            .output()
            .initial(Initial::Exact)
            .unit("rad")
            .description("Roll (about the body x axis, after pitch)"),
        |m, _| m.state.roll_rad
    ),
    field!(
        f64,
        Variable::float64(37, "pitch_rad")
            .output()
            .initial(Initial::Exact)
            .unit("rad")
            .description("Pitch (about the inertial y axis)"),
        |m, _| m.state.pitch_rad
    ),
    field!(
        f64,
        Variable::float64(38, "thrust")
            .output()
            .initial(Initial::Exact)
            .unit("1")
            .description("Normalized thrust T/(m g)"),
        |m, _| m.state.thrust
    ),
    field!(
        ro f64,
        Variable::float64(39, "cam_x_m")
            .output()
            .unit("m")
            .description("Ground point of a body-fixed nadir camera's boresight, east"),
        |m, _| plant::fixed_camera_footprint_center(&m.state)[0]
    ),
    field!(
        ro f64,
        Variable::float64(40, "cam_y_m")
            .output()
            .unit("m")
            .description("Ground point of a body-fixed nadir camera's boresight, north"),
        |m, _| plant::fixed_camera_footprint_center(&m.state)[1]
    ),
    field!(
        ro f64,
        Variable::float64(41, "gimbal_roll_rad")
            .output()
            .unit("rad")
            .description("Gimbal roll that keeps a gimbaled camera nadir (= -roll)"),
        |m, _| plant::nadir_gimbal_angles(&m.state)[0]
    ),
    field!(
        ro f64,
        Variable::float64(42, "gimbal_pitch_rad")
            .output()
            .unit("rad")
            .description("Gimbal pitch that keeps a gimbaled camera nadir (= -pitch)"),
        |m, _| plant::nadir_gimbal_angles(&m.state)[1]
    ),
    // Derivatives (Model Exchange).
    field!(
        ro f64,
        Variable::float64(50, "der(x_m)")
            .local()
            .unit("m/s")
            .derivative_of(30)
            .description("d x_m / dt"),
        |m, _| m.derivative().pos_m[0]
    ),
    field!(
        ro f64,
        Variable::float64(51, "der(y_m)")
            .local()
            .unit("m/s")
            .derivative_of(31)
            .description("d y_m / dt"),
        |m, _| m.derivative().pos_m[1]
    ),
    field!(
        ro f64,
        Variable::float64(52, "der(z_m)")
            .local()
            .unit("m/s")
            .derivative_of(32)
            .description("d z_m / dt"),
        |m, _| m.derivative().pos_m[2]
    ),
    field!(
        ro f64,
        Variable::float64(53, "der(vx_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(33)
            .description("d vx / dt"),
        |m, _| m.derivative().vel_m_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(54, "der(vy_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(34)
            .description("d vy / dt"),
        |m, _| m.derivative().vel_m_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(55, "der(vz_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(35)
            .description("d vz / dt"),
        |m, _| m.derivative().vel_m_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(56, "der(roll_rad)")
            .local()
            .unit("rad/s")
            .derivative_of(36)
            .description("d roll / dt"),
        |m, _| m.derivative().roll_rad
    ),
    field!(
        ro f64,
        Variable::float64(57, "der(pitch_rad)")
            .local()
            .unit("rad/s")
            .derivative_of(37)
            .description("d pitch / dt"),
        |m, _| m.derivative().pitch_rad
    ),
    field!(
        ro f64,
        Variable::float64(58, "der(thrust)")
            .local()
            .unit("1/s")
            .derivative_of(38)
            .description("d thrust / dt"),
        |m, _| m.derivative().thrust
    ),
];

/// The multirotor model behind the FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Multirotor {
    params: PlantParams,
    command: PlantCommand,
    wind_m_s: [f64; 3],
    state: PlantState,
}

impl Multirotor {
    /// The model with every parameter, input and state at its default.
    fn fresh() -> Self {
        Self {
            params: PlantParams::default(),
            command: PlantCommand::HOVER,
            wind_m_s: [0.0; 3],
            state: PlantState::hover_at([0.0, 0.0, 20.0]),
        }
    }

    /// The time derivative of the state, as a state (the library's order x, y, z, vx,
    /// vy, vz, roll, pitch, thrust).
    fn derivative(&self) -> PlantState {
        let c = self.params.saturate(self.command);
        let [x, y, z, vx, vy, vz, roll_rad, pitch_rad, thrust] =
            plant::derivative(&self.params, &self.state, &c, self.wind_m_s);
        PlantState { pos_m: [x, y, z], vel_m_s: [vx, vy, vz], roll_rad, pitch_rad, thrust }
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

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn start_values() -> Option<Self> {
        Some(Self::fresh())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self::fresh())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        // `PlantParams::validate` checks the pair thrust_min < thrust_max first and
        // names both bounds.
        self.params.validate().map_err(|e| e.to_string())?;
        if !self.state.is_finite() {
            return Err("the initial state (start values of x_m … thrust) must be finite".into());
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        _t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        // The plant integrates in sub-steps of at most max_step_s: a step of 1e300 s
        // would never return (found by the FMI call fuzzer).
        let substeps = h_s / self.params.max_step_s;
        if substeps > MAX_SUBSTEPS {
            return Err(format!(
                "communication step {h_s} s needs {substeps:.3e} integration sub-steps of \
                 max_step_s = {} s; at most {MAX_SUBSTEPS:e} per doStep",
                self.params.max_step_s
            )
            .into());
        }
        let next = plant::advance(&self.params, &self.state, &self.command, self.wind_m_s, h_s);
        if !next.is_finite() {
            return Err(format!("plant state became non-finite over a {h_s} s step").into());
        }
        self.state = next;
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        fields::write_parameters(FIELDS, self, &mut b);
        let (c, s) = (&self.command, &self.state);
        let inputs = [c.roll_rad, c.pitch_rad, c.thrust].into_iter().chain(self.wind_m_s);
        let state = s.pos_m.into_iter().chain(s.vel_m_s).chain([s.roll_rad, s.pitch_rad, s.thrust]);
        inputs.chain(state).for_each(|x| b.extend(x.to_le_bytes()));
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "multirotor state");
        let mut next = *self;
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("multirotor state: {e}"))?;
        let (c, s) = (&mut next.command, &mut next.state);
        for x in [&mut c.roll_rad, &mut c.pitch_rad, &mut c.thrust]
            .into_iter()
            .chain(&mut next.wind_m_s)
            .chain(&mut s.pos_m)
            .chain(&mut s.vel_m_s)
            .chain([&mut s.roll_rad, &mut s.pitch_rad, &mut s.thrust])
        {
            *x = r.f64()?;
        }
        r.finish()?;
        *self = next;
        Ok(())
    }
}

/// Most integration sub-steps one `doStep` takes (longer steps are refused with an
/// Error, not integrated for hours).
const MAX_SUBSTEPS: f64 = 1e7;

export_fmu!(Multirotor);

uavtrack_fmu_export::model_description_drift_test!(Multirotor);
