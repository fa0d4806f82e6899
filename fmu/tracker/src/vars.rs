//! The variable table of the `tracker` FMU: every variable with its name, explicit
//! value reference, metadata and the model field it reads or writes
//! (`uavtrack_fmu_export::fields`). Adding a parameter is one entry here plus the
//! settings field it is bound to.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The variable table: every variable with its explicit, stable value reference and
/// the field it reads and writes (see `uavtrack_fmu_export::fields`). Start values
/// are those of `TrackerFmu::fresh()`, i.e. of `TrackerSettings::default()`. Value
/// references: parameters 1.. (Float64), 100.. (Int32), 120.. (Boolean), 130
/// (String); vehicle inputs 200..; slot inputs 300 + 5 i; outputs 600.. (Float64),
/// 620.. (Int32); slot outputs 700 + 3 i. Never renumber: the committed
/// modelDescriptions are the golden list (`committed_model_descriptions_are_current`).
pub(crate) const FIELDS: &[Field<TrackerFmu>] = &[
    Field::time(0),
    field!(
        f64,
        Variable::float64(1, "control_period_s")
            .parameter()
            .range(0.01, 10.0)
            .unit("s")
            .description("Controller sample period = MPC step = particle step"),
        |m, _| m.settings.control_period_s
    ),
    field!(
        f64,
        Variable::float64(2, "fov_x_rad")
            .parameter()
            .range(0.01, 3.1)
            .unit("rad")
            .description("Full field-of-view angle across the image x axis"),
        |m, _| m.settings.camera.fov_x_rad
    ),
    field!(
        f64,
        Variable::float64(3, "fov_y_rad")
            .parameter()
            .range(0.01, 3.1)
            .unit("rad")
            .description("Full field-of-view angle across the image y axis"),
        |m, _| m.settings.camera.fov_y_rad
    ),
    field!(
        f64,
        Variable::float64(4, "camera_tilt_pitch_rad")
            .parameter()
            .range(-1.5, 1.5)
            .unit("rad")
            .description("Fixed camera: mounting pitch relative to the body"),
        |m, _| m.tilt_pitch_rad
    ),
    field!(
        f64,
        Variable::float64(5, "camera_tilt_roll_rad")
            .parameter()
            .range(-1.5, 1.5)
            .unit("rad")
            .description("Fixed camera: mounting roll relative to the body"),
        |m, _| m.tilt_roll_rad
    ),
    field!(
        f64,
        Variable::float64(6, "buffer_m")
            .parameter()
            .range(0.0, 1000.0)
            .unit("m")
            .description("Buffer added around the target box"),
        |m, _| m.settings.reference.buffer_m
    ),
    field!(
        f64,
        Variable::float64(7, "z_min_m")
            .parameter()
            .range(0.1, 10000.0)
            .unit("m")
            .description("Lowest reference altitude"),
        |m, _| m.settings.reference.z_min_m
    ),
    field!(
        f64,
        Variable::float64(8, "z_ceiling_m")
            .parameter()
            .range(0.2, 10000.0)
            .unit("m")
            .description("Ceiling: highest reference altitude"),
        |m, _| m.settings.reference.z_ceiling_m
    ),
    field!(
        f64,
        Variable::float64(9, "w_distance")
            .parameter()
            .range(0.0, 100.0)
            .unit("1")
            .description("Rejection weight w1 of the distance to the others' centroid"),
        |m, _| m.settings.rejection.w_distance
    ),
    field!(
        f64,
        Variable::float64(10, "w_altitude")
            .parameter()
            .range(0.0, 100.0)
            .unit("1")
            .description("Rejection weight w2 of the required-altitude drop"),
        |m, _| m.settings.rejection.w_altitude
    ),
    field!(
        f64,
        Variable::float64(11, "w_spread")
            .parameter()
            .range(0.0, 100.0)
            .unit("1")
            .description("Rejection weight w3 of the prediction spread"),
        |m, _| m.settings.rejection.w_spread
    ),
    field!(
        f64,
        Variable::float64(12, "readmit_margin_frac")
            .parameter()
            .range(0.0, 0.9)
            .unit("1")
            .description("Re-admission margin as a fraction of the ceiling"),
        |m, _| m.settings.rejection.readmit_margin_frac
    ),
    field!(
        f64,
        Variable::float64(13, "readmit_hold_s")
            .parameter()
            .range(0.0, 1000.0)
            .unit("s")
            .description("Re-admission hold time"),
        |m, _| m.settings.rejection.readmit_hold_s
    ),
    field!(
        f64,
        Variable::float64(14, "q_xy")
            .parameter()
            .range(0.0, 1e6)
            .unit("1/m2")
            .description("MPC weight on horizontal position error (1/m2)"),
        |m, _| m.settings.weights.q_xy
    ),
    field!(
        f64,
        Variable::float64(15, "q_z")
            .parameter()
            .range(0.0, 1e6)
            .unit("1/m2")
            .description("MPC weight on altitude error (1/m2)"),
        |m, _| m.settings.weights.q_z
    ),
    field!(
        f64,
        Variable::float64(16, "q_attitude")
            .parameter()
            .range(0.0, 1e6)
            .unit("1/rad2")
            .description("MPC weight on roll and pitch (1/rad2)"),
        |m, _| m.settings.weights.q_attitude
    ),
    field!(
        f64,
        Variable::float64(17, "q_footprint")
            .parameter()
            .range(0.0, 1e6)
            .unit("1/m2")
            .description("MPC weight on the footprint error, fixed camera (1/m2)"),
        |m, _| m.settings.weights.q_footprint
    ),
    field!(
        f64,
        Variable::float64(18, "r_rate")
            .parameter()
            .range(1e-9, 1e6)
            .unit("s2/rad2")
            .description("MPC weight on the commanded roll/pitch rates (s2/rad2)"),
        |m, _| m.settings.weights.r_rate
    ),
    field!(
        f64,
        Variable::float64(19, "r_thrust")
            .parameter()
            .range(1e-9, 1e6)
            .unit("1")
            .description("MPC weight on the thrust command deviation from hover"),
        |m, _| m.settings.weights.r_thrust
    ),
    field!(
        f64,
        Variable::float64(20, "rate_max_rad_s")
            .parameter()
            .range(1e-3, 100.0)
            .unit("rad/s")
            .description("Limit of the commanded roll and pitch rates"),
        |m, _| m.settings.rate_max_rad_s
    ),
    field!(
        f64,
        Variable::float64(21, "target_timeout_s")
            .parameter()
            .range(1e-3, 1000.0)
            .unit("s")
            .description("A target not measured for this long is dropped"),
        |m, _| m.settings.target_timeout_s
    ),
    field!(
        f64,
        Variable::float64(22, "wind_observer_gain")
            .parameter()
            .range(0.0, 1.0)
            .unit("1")
            .description("Gain of the wind observer per step (0 = off)"),
        |m, _| m.settings.wind_observer_gain
    ),
    field!(
        f64,
        Variable::float64(23, "window_s")
            .parameter()
            .range(0.05, 100.0)
            .unit("s")
            .description("Accumulator window of measured positions"),
        |m, _| m.settings.accumulator.window_s
    ),
    field!(
        f64,
        Variable::float64(33, "meas_noise_m")
            .parameter()
            .range(0.0, 10000.0)
            .unit("m")
            .description("Measurement noise sigma per axis the estimator assumes (0: exact, finite differences; above 0: Kalman filter)"),
        |m, _| m.settings.accumulator.meas_noise_m
    ),
    field!(
        f64,
        Variable::float64(34, "jerk_psd_m2_s5")
            .parameter()
            .range(1e-9, 1e6)
            .unit("m2/s5")
            .description("Kalman filter: power spectral density of the targets' white jerk"),
        |m, _| m.settings.accumulator.jerk_psd_m2_s5
    ),
    field!(
        f64,
        Variable::float64(35, "climb_rate_max_m_s")
            .parameter()
            .range(0.001, 1000.0)
            .unit("m/s")
            .description("Rejection's majority trigger: fastest growth of the required altitude the set may ask for"),
        |m, _| m.settings.rejection.climb_rate_max_m_s
    ),
    field!(
        f64,
        Variable::float64(36, "majority_hold_s")
            .parameter()
            .range(0.0, 1000.0)
            .unit("s")
            .description("Rejection's majority trigger: how long the set must stay unreachable before it acts"),
        |m, _| m.settings.rejection.majority_hold_s
    ),
    field!(
        f64,
        Variable::float64(37, "fixed_noise_buffer_gain")
            .parameter()
            .range(0.0, 1000.0)
            .unit("1")
            .description("Fixed camera only: buffer added per metre of meas_noise_m (the footprint margin that noisy estimates cost a fixed camera)"),
        |m, _| m.settings.fixed_noise_buffer_gain
    ),
    field!(
        f64,
        Variable::float64(24, "model_g_m_s2")
            .parameter()
            .range(0.1, 100.0)
            .unit("m/s2")
            .description("Planning model: gravitational acceleration"),
        |m, _| m.settings.plant.g_m_s2
    ),
    field!(
        f64,
        Variable::float64(25, "model_c_dx_s_m")
            .parameter()
            .range(0.0, 10.0)
            .unit("s/m")
            .description("Planning model: drag coefficient along body x"),
        |m, _| m.settings.plant.c_dx_s_m
    ),
    field!(
        f64,
        Variable::float64(26, "model_c_dy_s_m")
            .parameter()
            .range(0.0, 10.0)
            .unit("s/m")
            .description("Planning model: drag coefficient along body y"),
        |m, _| m.settings.plant.c_dy_s_m
    ),
    field!(
        f64,
        Variable::float64(27, "model_tau_roll_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Planning model: roll lag time constant"),
        |m, _| m.settings.plant.tau_roll_s
    ),
    field!(
        f64,
        Variable::float64(28, "model_tau_pitch_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Planning model: pitch lag time constant"),
        |m, _| m.settings.plant.tau_pitch_s
    ),
    field!(
        f64,
        Variable::float64(29, "model_tau_thrust_s")
            .parameter()
            .range(1e-4, 100.0)
            .unit("s")
            .description("Planning model: thrust lag time constant"),
        |m, _| m.settings.plant.tau_thrust_s
    ),
    field!(
        f64,
        Variable::float64(30, "tilt_max_rad")
            .parameter()
            .range(1e-3, 1.5)
            .unit("rad")
            .description("Limit of the commanded roll and pitch"),
        |m, _| m.settings.plant.tilt_max_rad
    ),
    field!(
        f64,
        Variable::float64(31, "thrust_min")
            .parameter()
            .range(0.0, 1.0)
            .unit("1")
            .description("Lower limit of the normalized thrust command"),
        |m, _| m.settings.plant.thrust_min
    ),
    field!(
        f64,
        Variable::float64(32, "thrust_max")
            .parameter()
            .range(1.0, 10.0)
            .unit("1")
            .description("Upper limit of the normalized thrust command"),
        |m, _| m.settings.plant.thrust_max
    ),
    Field::i32(
        Variable::int32(100, "horizon_steps")
            .parameter()
            .range(1.0, 200.0)
            .description("MPC and prediction horizon in steps"),
        |m, _| m.settings.horizon_steps as i32,
        Some(|m, _, v| m.settings.horizon_steps = v as usize),
    ),
    Field::i32(
        Variable::int32(101, "n_particles")
            .parameter()
            .range(1.0, 100_000.0)
            .description("Particles per target"),
        |m, _| m.settings.n_particles as i32,
        Some(|m, _, v| m.settings.n_particles = v as usize),
    ),
    Field::i32(
        Variable::int32(102, "altitude_bands")
            .parameter()
            .range(1.0, 100.0)
            .description("Log-spaced altitude bands of precomputed MPC matrices"),
        |m, _| m.settings.altitude_bands as i32,
        Some(|m, _, v| m.settings.altitude_bands = v as usize),
    ),
    Field::i32(
        Variable::int32(103, "seed")
            .parameter()
            .range(0.0, i32::MAX as f64)
            .description("Seed of the particle generator"),
        |m, _| m.settings.seed as i32,
        Some(|m, _, v| m.settings.seed = v as u64),
    ),
    field!(
        bool,
        Variable::boolean(120, "rejection").parameter().description("Target rejection on"),
        |m, _| m.settings.rejection.enabled
    ),
    field!(
        bool,
        Variable::boolean(121, "attitude_feedforward")
            .parameter()
            .description("Steady-attitude reference (false: the paper's zero attitude)"),
        |m, _| m.settings.attitude_feedforward
    ),
    field!(
        bool,
        Variable::boolean(123, "majority_trigger")
            .parameter()
            .description("Rejection's second trigger: drop a target whose predicted motion needs a faster climb than climb_rate_max_m_s while the rest would fit"),
        |m, _| m.settings.rejection.majority_trigger
    ),
    #[cfg(feature = "test-hooks")]
    field!(
        bool,
        Variable::boolean(122, "test_panic_in_do_step")
            .parameter()
            .description("Test only: panic inside doStep (the FMU must report Error)"),
        |m, _| m.test_panic_in_do_step
    ),
    Field::str(
        Variable::string(130, "camera")
            .parameter()
            .start_str("gimbaled")
            .description("Camera mount: gimbaled (nadir-stabilized) or fixed (body-mounted)"),
        |m, _| m.camera,
        Some(|m, _, v| {
            m.camera = match v {
                "gimbaled" => "gimbaled",
                "fixed" => "fixed",
                _ => return Err(format!("camera = `{v}`: expected `gimbaled` or `fixed`")),
            };
            Ok(())
        }),
    ),
    field!(f64, vehicle_var(200, "x_m", "m", "Vehicle position east"), |m, _| m
        .inputs
        .vehicle
        .pos_m[0]),
    field!(f64, vehicle_var(201, "y_m", "m", "Vehicle position north"), |m, _| m
        .inputs
        .vehicle
        .pos_m[1]),
    field!(f64, vehicle_var(202, "z_m", "m", "Vehicle altitude (z up)"), |m, _| m
        .inputs
        .vehicle
        .pos_m[2]),
    field!(f64, vehicle_var(203, "vx_m_s", "m/s", "Vehicle velocity east"), |m, _| m
        .inputs
        .vehicle
        .vel_m_s[0]),
    field!(f64, vehicle_var(204, "vy_m_s", "m/s", "Vehicle velocity north"), |m, _| m
        .inputs
        .vehicle
        .vel_m_s[1]),
    field!(f64, vehicle_var(205, "vz_m_s", "m/s", "Vehicle velocity up"), |m, _| m
        .inputs
        .vehicle
        .vel_m_s[2]),
    field!(f64, vehicle_var(206, "roll_rad", "rad", "Vehicle roll"), |m, _| m
        .inputs
        .vehicle
        .roll_rad),
    field!(f64, vehicle_var(207, "pitch_rad", "rad", "Vehicle pitch"), |m, _| m
        .inputs
        .vehicle
        .pitch_rad),
    field!(f64, vehicle_var(208, "thrust", "1", "Vehicle normalized thrust T/(m g)"), |m, _| m
        .inputs
        .vehicle
        .thrust),
    field!(
        i32,
        Variable::int32(300, "id")
            .input()
            .range(-1.0, i32::MAX as f64)
            .description("Id of the target in this slot (-1: empty)"),
        |m, i| m.inputs.slots[i].id,
        array("target", N_SLOTS as u32, SLOT_IN)
    ),
    field!(
        bool,
        Variable::boolean(301, "measured")
            .input()
            .description("A measurement of this slot's target is available"),
        |m, i| m.inputs.slots[i].measured,
        array("target", N_SLOTS as u32, SLOT_IN)
    ),
    field!(
        f64,
        Variable::float64(302, "x_meas_m")
            .input()
            .range(-1e7, 1e7)
            .unit("m")
            .description("Measured position east"),
        |m, i| m.inputs.slots[i].x_meas_m,
        array("target", N_SLOTS as u32, SLOT_IN)
    ),
    field!(
        f64,
        Variable::float64(303, "y_meas_m")
            .input()
            .range(-1e7, 1e7)
            .unit("m")
            .description("Measured position north"),
        |m, i| m.inputs.slots[i].y_meas_m,
        array("target", N_SLOTS as u32, SLOT_IN)
    ),
    field!(
        f64,
        Variable::float64(304, "t_meas_s")
            .input()
            .range(-1e9, 1e9)
            .unit("s")
            .description("Time of the measurement"),
        |m, i| m.inputs.slots[i].t_meas_s,
        array("target", N_SLOTS as u32, SLOT_IN)
    ),
    field!(ro f64, output_var(600, "roll_cmd_rad", "rad", "Commanded roll"), |m, _| m.out.roll_cmd_rad),
    field!(ro f64, output_var(601, "pitch_cmd_rad", "rad", "Commanded pitch"), |m, _| m.out.pitch_cmd_rad),
    field!(ro f64, output_var(602, "thrust_cmd", "1", "Commanded normalized thrust"), |m, _| m.out.thrust_cmd),
    field!(
        ro f64,
        output_var(603, "ref_x_m", "m", "Reference position east (first horizon step)"),
        |m, _| m.out.ref_x_m
    ),
    field!(
        ro f64,
        output_var(604, "ref_y_m", "m", "Reference position north (first horizon step)"),
        |m, _| m.out.ref_y_m
    ),
    field!(
        ro f64,
        output_var(605, "ref_z_m", "m", "Reference altitude (first horizon step)"),
        |m, _| m.out.ref_z_m
    ),
    field!(
        ro f64,
        output_var(
            606,
            "z_required_m",
            "m",
            "Largest unclamped required altitude of the tracked set over the horizon"
        ),
        |m, _| m.out.z_required_m
    ),
    field!(ro f64, output_var(607, "wind_est_x_m_s", "m/s", "Estimated wind east"), |m, _| m.out.wind_est_x_m_s),
    field!(ro f64, output_var(608, "wind_est_y_m_s", "m/s", "Estimated wind north"), |m, _| m.out.wind_est_y_m_s),
    field!(
        ro i32,
        Variable::int32(620, "mpc_status")
            .output()
            .description("0 unconstrained optimum, 1 constrained QP, 2 fallback"),
        |m, _| m.out.mpc_status
    ),
    field!(
        ro i32,
        Variable::int32(621, "fallback_count").output().description("Number of MPC fallbacks so far"),
        |m, _| m.out.fallback_count
    ),
    field!(
        ro i32,
        Variable::int32(622, "active_constraints")
            .output()
            .description("Active inequality constraints at the solution"),
        |m, _| m.out.active_constraints
    ),
    field!(
        ro i32,
        Variable::int32(623, "band").output().description("Altitude band of the MPC matrices"),
        |m, _| m.out.band
    ),
    field!(
        ro i32,
        Variable::int32(624, "tracked_count").output().description("Targets in the tracked set"),
        |m, _| m.out.tracked_count
    ),
    field!(
        ro i32,
        Variable::int32(625, "rejection_events")
            .output()
            .description("Rejections and re-admissions so far"),
        |m, _| m.out.rejection_events
    ),
    field!(
        ro bool,
        Variable::boolean(700, "tracked")
            .output()
            .description("The slot's target is in the tracked set"),
        |m, i| m.out.slots[i].tracked,
        array("target", N_SLOTS as u32, SLOT_OUT)
    ),
    field!(
        ro bool,
        Variable::boolean(701, "rejected").output().description("The slot's target is rejected"),
        |m, i| m.out.slots[i].rejected,
        array("target", N_SLOTS as u32, SLOT_OUT)
    ),
    field!(
        ro bool,
        Variable::boolean(702, "predicted_in_view")
            .output()
            .description("The estimated position is in the field of view now"),
        |m, i| m.out.slots[i].predicted_in_view,
        array("target", N_SLOTS as u32, SLOT_OUT)
    ),
];

/// A vehicle-state input (Float64, range ±1e7).
const fn vehicle_var(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    desc: &'static str,
) -> Variable {
    Variable::float64(vr, name).input().range(-1e7, 1e7).unit(unit).description(desc)
}

/// A Float64 controller output (discrete: it changes only at controller runs).
const fn output_var(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    desc: &'static str,
) -> Variable {
    Variable::float64(vr, name).output().unit(unit).description(desc).discrete()
}
