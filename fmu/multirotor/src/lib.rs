//! The `multirotor` FMU: the truth plant of the tracking loop, selected by the parameter
//! `plant` — `rigid-body` (default; `uavtrack_models::tracking::rigid_body`: 6-DOF rigid
//! body, Euler kinematics, moment equations, rotor lag, the attitude inner loop with
//! rate and torque limits) or `lag` (`uavtrack_models::tracking::plant`: the 5-DOF
//! first-order lag model the controller uses) — with induced drag and wind, command
//! saturation, RK4 with a maximum internal step, and its camera footprint.
//!
//! Co-Simulation: `do_step` advances the plant with the inputs held. Model Exchange:
//! the sixteen states are the outputs `x_m … thrust` and `yaw_rad … torque_z_n_m`,
//! their derivatives the locals `der(…)`; with `plant = lag` the last seven are frozen
//! (derivative zero). The initial state is the start values of the state outputs (hover
//! at 20 m by default). Inputs are saturated inside the plant exactly as in the library.
//!
//! This crate is a variable table plus calls into `uavtrack-models`; all FFI lives in
//! `uavtrack-fmu-export`.

use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, Initial, InstantiateContext, Logger,
    ModelError, ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field,
    fields,
};
use uavtrack_models::frames;
use uavtrack_models::tracking::plant::{self, PlantCommand, PlantParams, PlantState};
use uavtrack_models::tracking::rigid_body::{self, RigidBodyParams, RigidBodyState};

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
    Field::str(
        Variable::string(12, "plant").parameter().start_str("rigid-body").description(
            "Truth plant: rigid-body (6-DOF with its attitude inner loop, the default) or \
                 lag (the controller's own first-order lag model, for comparisons)",
        ),
        |m, _| m.plant,
        Some(|m, _, v| {
            m.plant = match v {
                "rigid-body" => "rigid-body",
                "lag" => "lag",
                _ => return Err(format!("plant = `{v}`: expected `rigid-body` or `lag`")),
            };
            Ok(())
        }),
    ),
    field!(
        f64,
        Variable::float64(60, "inertia_xx_kg_m2")
            .parameter()
            .range(1e-5, 100.0)
            .unit("kg.m2")
            .description("Rigid body: moment of inertia about the body x axis"),
        |m, _| m.rb.inertia_kg_m2[0]
    ),
    field!(
        f64,
        Variable::float64(61, "inertia_yy_kg_m2")
            .parameter()
            .range(1e-5, 100.0)
            .unit("kg.m2")
            .description("Rigid body: moment of inertia about the body y axis"),
        |m, _| m.rb.inertia_kg_m2[1]
    ),
    field!(
        f64,
        Variable::float64(62, "inertia_zz_kg_m2")
            .parameter()
            .range(1e-5, 100.0)
            .unit("kg.m2")
            .description("Rigid body: moment of inertia about the body z axis"),
        |m, _| m.rb.inertia_kg_m2[2]
    ),
    field!(
        f64,
        Variable::float64(63, "tau_rotor_s")
            .parameter()
            .range(1e-4, 10.0)
            .unit("s")
            .description("Rigid body: rotor time constant of thrust and torque"),
        |m, _| m.rb.tau_rotor_s
    ),
    field!(
        f64,
        Variable::float64(64, "k_angle_1_s")
            .parameter()
            .range(1e-3, 1000.0)
            .unit("1/s")
            .description("Rigid body: roll and pitch angle-loop gain"),
        |m, _| m.rb.k_angle_1_s
    ),
    field!(
        f64,
        Variable::float64(65, "k_yaw_1_s")
            .parameter()
            .range(1e-3, 1000.0)
            .unit("1/s")
            .description("Rigid body: yaw angle-loop gain (yaw held at zero)"),
        |m, _| m.rb.k_yaw_1_s
    ),
    field!(
        f64,
        Variable::float64(66, "k_rate_1_s")
            .parameter()
            .range(1e-3, 10000.0)
            .unit("1/s")
            .description("Rigid body: rate-loop gain of all three axes"),
        |m, _| m.rb.k_rate_1_s
    ),
    field!(
        f64,
        Variable::float64(67, "rate_max_rad_s")
            .parameter()
            .range(1e-3, 100.0)
            .unit("rad/s")
            .description("Rigid body: limit of the roll and pitch rate commands"),
        |m, _| m.rb.rate_max_rad_s
    ),
    field!(
        f64,
        Variable::float64(68, "yaw_rate_max_rad_s")
            .parameter()
            .range(1e-3, 100.0)
            .unit("rad/s")
            .description("Rigid body: limit of the yaw rate command"),
        |m, _| m.rb.yaw_rate_max_rad_s
    ),
    field!(
        f64,
        Variable::float64(69, "torque_max_n_m")
            .parameter()
            .range(1e-4, 1000.0)
            .unit("N.m")
            .description("Rigid body: limit of the roll and pitch torque commands"),
        |m, _| m.rb.torque_max_n_m
    ),
    field!(
        f64,
        Variable::float64(70, "yaw_torque_max_n_m")
            .parameter()
            .range(1e-4, 1000.0)
            .unit("N.m")
            .description("Rigid body: limit of the yaw torque command"),
        |m, _| m.rb.yaw_torque_max_n_m
    ),
    field!(
        f64,
        Variable::float64(71, "rb_max_step_s")
            .parameter()
            .range(1e-6, 1.0)
            .unit("s")
            .description("Rigid body: longest internal RK4 step"),
        |m, _| m.rb.max_step_s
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
        f64,
        Variable::float64(43, "yaw_rad")
            .output()
            .initial(Initial::Exact)
            .unit("rad")
            .description("Yaw (rigid body; held near zero by its own loop; 0 with plant = lag)"),
        |m, _| m.extra.euler_rad[2]
    ),
    field!(
        f64,
        Variable::float64(44, "p_rad_s")
            .output()
            .initial(Initial::Exact)
            .unit("rad/s")
            .description("Body rate about the body x axis (rigid body)"),
        |m, _| m.extra.rate_rad_s[0]
    ),
    field!(
        f64,
        Variable::float64(45, "q_rad_s")
            .output()
            .initial(Initial::Exact)
            .unit("rad/s")
            .description("Body rate about the body y axis (rigid body)"),
        |m, _| m.extra.rate_rad_s[1]
    ),
    field!(
        f64,
        Variable::float64(46, "r_rad_s")
            .output()
            .initial(Initial::Exact)
            .unit("rad/s")
            .description("Body rate about the body z axis (rigid body)"),
        |m, _| m.extra.rate_rad_s[2]
    ),
    field!(
        f64,
        Variable::float64(47, "torque_x_n_m")
            .output()
            .initial(Initial::Exact)
            .unit("N.m")
            .description("Rotor torque about the body x axis (rigid body)"),
        |m, _| m.extra.torque_n_m[0]
    ),
    field!(
        f64,
        Variable::float64(48, "torque_y_n_m")
            .output()
            .initial(Initial::Exact)
            .unit("N.m")
            .description("Rotor torque about the body y axis (rigid body)"),
        |m, _| m.extra.torque_n_m[1]
    ),
    field!(
        f64,
        Variable::float64(49, "torque_z_n_m")
            .output()
            .initial(Initial::Exact)
            .unit("N.m")
            .description("Rotor torque about the body z axis (rigid body)"),
        |m, _| m.extra.torque_n_m[2]
    ),
    field!(
        ro f64,
        Variable::float64(39, "cam_x_m")
            .output()
            .unit("m")
            .description("Ground point of a body-fixed nadir camera's boresight, east"),
        |m, _| m.footprint()[0]
    ),
    field!(
        ro f64,
        Variable::float64(40, "cam_y_m")
            .output()
            .unit("m")
            .description("Ground point of a body-fixed nadir camera's boresight, north"),
        |m, _| m.footprint()[1]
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
        |m, _| m.derivative().0.pos_m[0]
    ),
    field!(
        ro f64,
        Variable::float64(51, "der(y_m)")
            .local()
            .unit("m/s")
            .derivative_of(31)
            .description("d y_m / dt"),
        |m, _| m.derivative().0.pos_m[1]
    ),
    field!(
        ro f64,
        Variable::float64(52, "der(z_m)")
            .local()
            .unit("m/s")
            .derivative_of(32)
            .description("d z_m / dt"),
        |m, _| m.derivative().0.pos_m[2]
    ),
    field!(
        ro f64,
        Variable::float64(53, "der(vx_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(33)
            .description("d vx / dt"),
        |m, _| m.derivative().0.vel_m_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(54, "der(vy_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(34)
            .description("d vy / dt"),
        |m, _| m.derivative().0.vel_m_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(55, "der(vz_m_s)")
            .local()
            .unit("m/s2")
            .derivative_of(35)
            .description("d vz / dt"),
        |m, _| m.derivative().0.vel_m_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(56, "der(roll_rad)")
            .local()
            .unit("rad/s")
            .derivative_of(36)
            .description("d roll / dt"),
        |m, _| m.derivative().0.roll_rad
    ),
    field!(
        ro f64,
        Variable::float64(57, "der(pitch_rad)")
            .local()
            .unit("rad/s")
            .derivative_of(37)
            .description("d pitch / dt"),
        |m, _| m.derivative().0.pitch_rad
    ),
    field!(
        ro f64,
        Variable::float64(58, "der(thrust)")
            .local()
            .unit("1/s")
            .derivative_of(38)
            .description("d thrust / dt"),
        |m, _| m.derivative().0.thrust
    ),
    field!(
        ro f64,
        Variable::float64(80, "der(yaw_rad)")
            .local()
            .unit("rad/s")
            .derivative_of(43)
            .description("d yaw_rad / dt"),
        |m, _| m.derivative().1.euler_rad[2]
    ),
    field!(
        ro f64,
        Variable::float64(81, "der(p_rad_s)")
            .local()
            .unit("rad/s2")
            .derivative_of(44)
            .description("d p_rad_s / dt"),
        |m, _| m.derivative().1.rate_rad_s[0]
    ),
    field!(
        ro f64,
        Variable::float64(82, "der(q_rad_s)")
            .local()
            .unit("rad/s2")
            .derivative_of(45)
            .description("d q_rad_s / dt"),
        |m, _| m.derivative().1.rate_rad_s[1]
    ),
    field!(
        ro f64,
        Variable::float64(83, "der(r_rad_s)")
            .local()
            .unit("rad/s2")
            .derivative_of(46)
            .description("d r_rad_s / dt"),
        |m, _| m.derivative().1.rate_rad_s[2]
    ),
    field!(
        ro f64,
        Variable::float64(84, "der(torque_x_n_m)")
            .local()
            .unit("N.m/s")
            .derivative_of(47)
            .description("d torque_x_n_m / dt"),
        |m, _| m.derivative().1.torque_n_m[0]
    ),
    field!(
        ro f64,
        Variable::float64(85, "der(torque_y_n_m)")
            .local()
            .unit("N.m/s")
            .derivative_of(48)
            .description("d torque_y_n_m / dt"),
        |m, _| m.derivative().1.torque_n_m[1]
    ),
    field!(
        ro f64,
        Variable::float64(86, "der(torque_z_n_m)")
            .local()
            .unit("N.m/s")
            .derivative_of(49)
            .description("d torque_z_n_m / dt"),
        |m, _| m.derivative().1.torque_n_m[2]
    ),
];

/// The rigid body's states beyond the lag plant's (yaw, body rates, rotor torque).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Extra {
    euler_rad: [f64; 3],
    rate_rad_s: [f64; 3],
    torque_n_m: [f64; 3],
}

/// The multirotor model behind the FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Multirotor {
    /// `rigid-body` or `lag`.
    plant: &'static str,
    params: PlantParams,
    /// The rigid body's own parameters; mass, g, drag, tilt and thrust limits come
    /// from `params` (one parameter each, shared by both plants).
    rb: RigidBodyParams,
    command: PlantCommand,
    wind_m_s: [f64; 3],
    state: PlantState,
    /// Yaw (in `euler_rad[2]`; roll and pitch live in `state`), body rates, torque.
    extra: Extra,
}

impl Multirotor {
    /// The model with every parameter, input and state at its default.
    fn fresh() -> Self {
        Self {
            plant: "rigid-body",
            params: PlantParams::default(),
            rb: RigidBodyParams::default(),
            command: PlantCommand::HOVER,
            wind_m_s: [0.0; 3],
            state: PlantState::hover_at([0.0, 0.0, 20.0]),
            extra: Extra::default(),
        }
    }

    fn is_rigid(&self) -> bool {
        self.plant == "rigid-body"
    }

    /// The rigid body's parameters with the shared ones from `params`.
    fn rigid_params(&self) -> RigidBodyParams {
        let p = &self.params;
        RigidBodyParams {
            mass_kg: p.mass_kg,
            g_m_s2: p.g_m_s2,
            c_dx_s_m: p.c_dx_s_m,
            c_dy_s_m: p.c_dy_s_m,
            tilt_max_rad: p.tilt_max_rad,
            thrust_min: p.thrust_min,
            thrust_max: p.thrust_max,
            ..self.rb
        }
    }

    fn rigid_state(&self) -> RigidBodyState {
        let s = &self.state;
        RigidBodyState {
            pos_m: s.pos_m,
            vel_m_s: s.vel_m_s,
            euler_rad: [s.roll_rad, s.pitch_rad, self.extra.euler_rad[2]],
            rate_rad_s: self.extra.rate_rad_s,
            thrust: s.thrust,
            torque_n_m: self.extra.torque_n_m,
        }
    }

    fn set_rigid_state(&mut self, r: &RigidBodyState) {
        self.state = r.pose();
        self.extra =
            Extra { euler_rad: r.euler_rad, rate_rad_s: r.rate_rad_s, torque_n_m: r.torque_n_m };
    }

    /// The time derivative of the state: the lag plant's nine, and the rigid body's
    /// seven more (zero with plant = lag: those states are frozen).
    fn derivative(&self) -> (PlantState, Extra) {
        if self.is_rigid() {
            let p = self.rigid_params();
            let c = p.saturate(self.command);
            let d = rigid_body::derivative(&p, &self.rigid_state(), &c, self.wind_m_s);
            (
                d.pose(),
                Extra {
                    euler_rad: d.euler_rad,
                    rate_rad_s: d.rate_rad_s,
                    torque_n_m: d.torque_n_m,
                },
            )
        } else {
            let c = self.params.saturate(self.command);
            let [x, y, z, vx, vy, vz, roll_rad, pitch_rad, thrust] =
                plant::derivative(&self.params, &self.state, &c, self.wind_m_s);
            (
                PlantState { pos_m: [x, y, z], vel_m_s: [vx, vy, vz], roll_rad, pitch_rad, thrust },
                Extra::default(),
            )
        }
    }

    /// Ground point of the boresight of a body-fixed nadir camera: paper Eqs. 6–7 for
    /// the lag plant (yaw zero), the ray along −K_B with yaw for the rigid body (Eqs. 6–7
    /// again when the vehicle is below the ground or upside down).
    fn footprint(&self) -> [f64; 2] {
        if !self.is_rigid() {
            return plant::fixed_camera_footprint_center(&self.state);
        }
        let e = [self.state.roll_rad, self.state.pitch_rad, self.extra.euler_rad[2]];
        let r = rigid_body::inertial_from_body(e);
        let kb = [-r[0][2], -r[1][2], -r[2][2]];
        frames::ground_point(self.state.pos_m, kb)
            .unwrap_or_else(|| plant::fixed_camera_footprint_center(&self.state))
    }
}

impl FmuModel for Multirotor {
    const INFO: ModelInfo = ModelInfo {
        model_name: "multirotor",
        model_identifier: "multirotor",
        instantiation_token: "{6b1f3c3e-2a55-4d0e-9a7e-0c5a8f1e7a01}",
        description: "Multirotor (Miller & Rogers 2015): a 6-DOF rigid body with its attitude \
                      inner loop and rotor lag (default) or the 5-DOF first-order lag model; \
                      induced drag with wind, command saturation, RK4",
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
        self.rigid_params().validate().map_err(|e| e.to_string())?;
        if !self.rigid_state().is_finite() {
            return Err(
                "the initial state (start values of x_m … torque_z_n_m) must be finite".into()
            );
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
        let max_step_s =
            if self.is_rigid() { self.rigid_params().max_step_s } else { self.params.max_step_s };
        let substeps = h_s / max_step_s;
        if substeps > MAX_SUBSTEPS {
            return Err(format!(
                "communication step {h_s} s needs {substeps:.3e} integration sub-steps of \
                 max_step_s = {max_step_s} s; at most {MAX_SUBSTEPS:e} per doStep"
            )
            .into());
        }
        if self.is_rigid() {
            let p = self.rigid_params();
            let next =
                rigid_body::advance(&p, &self.rigid_state(), &self.command, self.wind_m_s, h_s);
            if !next.is_finite() {
                return Err(format!("plant state became non-finite over a {h_s} s step").into());
            }
            self.set_rigid_state(&next);
        } else {
            let next = plant::advance(&self.params, &self.state, &self.command, self.wind_m_s, h_s);
            if !next.is_finite() {
                return Err(format!("plant state became non-finite over a {h_s} s step").into());
            }
            self.state = next;
        }
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        fields::write_parameters(FIELDS, self, &mut b);
        let (c, s) = (&self.command, &self.state);
        let inputs = [c.roll_rad, c.pitch_rad, c.thrust].into_iter().chain(self.wind_m_s);
        let e = &self.extra;
        let state = s
            .pos_m
            .into_iter()
            .chain(s.vel_m_s)
            .chain([s.roll_rad, s.pitch_rad, s.thrust])
            .chain(e.euler_rad)
            .chain(e.rate_rad_s)
            .chain(e.torque_n_m);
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
            .chain(&mut next.extra.euler_rad)
            .chain(&mut next.extra.rate_rad_s)
            .chain(&mut next.extra.torque_n_m)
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
