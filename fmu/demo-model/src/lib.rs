//! A tiny test FMU for the export layer: a first-order lag
//! `dy/dt = (gain·u − y) / tau`, output clamped to `[y_min, y_max]` in
//! Co-Simulation (RK4 with `n_substeps` sub-steps per communication step), the bare
//! ODE in Model Exchange. It has a parameter of each type (Float64 with
//! min/max/unit, Int32, Boolean, String), an input, outputs, one continuous state,
//! and, with the cargo feature `test-hooks` (off by default, so not in the committed
//! modelDescription), the test-only Boolean parameter `test_panic_in_do_step` that makes
//! `do_step` panic (to prove the panic guard).
//!
//! It depends only on the export layer; it is not a uavtrack model.

use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, field, fields,
};

/// Value references.
pub mod vr {
    /// Time, s.
    pub const TIME: u32 = 0;
    /// Time constant, s.
    pub const TAU: u32 = 1;
    /// Gain.
    pub const GAIN: u32 = 2;
    /// Input.
    pub const U: u32 = 3;
    /// Output / state.
    pub const Y: u32 = 4;
    /// State derivative.
    pub const DER_Y: u32 = 5;
    /// RK4 sub-steps per communication step.
    pub const N_SUBSTEPS: u32 = 6;
    /// Lower clamp of y.
    pub const Y_MIN: u32 = 7;
    /// Upper clamp of y.
    pub const Y_MAX: u32 = 8;
    /// A label (String parameter).
    pub const LABEL: u32 = 9;
    /// Test-only: panic in do_step (feature `test-hooks`).
    pub const TEST_PANIC: u32 = 10;
    /// Number of steps taken.
    pub const STEPS: u32 = 11;
    /// Whether the last step clamped y.
    pub const SATURATED: u32 = 12;
    /// Length of the label in bytes.
    pub const LABEL_LEN: u32 = 13;
}

/// The variable table: each variable bound to the field it reads and writes (start
/// values explicit here: the demo shows both ways, see `uavtrack_fmu_export::fields`).
const FIELDS: &[Field<Demo>] = &[
    Field::time(vr::TIME),
    field!(
        f64,
        Variable::float64(vr::TAU, "tau")
            .parameter()
            .fixed()
            .start_f64(0.5)
            .range(1e-3, 100.0)
            .unit("s")
            .description("Time constant"),
        |m, _| m.tau_s
    ),
    field!(
        f64,
        Variable::float64(vr::GAIN, "gain")
            .parameter()
            .tunable()
            .start_f64(1.0)
            .range(-10.0, 10.0)
            .unit("1")
            .description("Static gain"),
        |m, _| m.gain
    ),
    field!(
        f64,
        Variable::float64(vr::U, "u")
            .input()
            .continuous()
            .start_f64(0.0)
            .range(-1000.0, 1000.0)
            .unit("m")
            .description("Input"),
        |m, _| m.u
    ),
    field!(
        f64,
        Variable::float64(vr::Y, "y")
            .output()
            .continuous()
            .start_f64(0.0)
            .unit("m")
            .description("Output, the lag's state"),
        |m, _| m.y
    ),
    field!(
        ro f64,
        Variable::float64(vr::DER_Y, "der(y)")
            .local()
            .continuous()
            .unit("m/s")
            .derivative_of(vr::Y)
            .description("Derivative of y"),
        |m, _| m.f(m.y)
    ),
    field!(
        i32,
        Variable::int32(vr::N_SUBSTEPS, "n_substeps")
            .parameter()
            .fixed()
            .start_i32(4)
            .range(1.0, 1000.0)
            .description("RK4 sub-steps per communication step (Co-Simulation)"),
        |m, _| m.n_substeps
    ),
    field!(
        f64,
        Variable::float64(vr::Y_MIN, "y_min")
            .parameter()
            .fixed()
            .start_f64(-100.0)
            .unit("m")
            .description("Lower clamp of y (Co-Simulation); must be below y_max"),
        |m, _| m.y_min
    ),
    field!(
        f64,
        Variable::float64(vr::Y_MAX, "y_max")
            .parameter()
            .fixed()
            .start_f64(100.0)
            .unit("m")
            .description("Upper clamp of y (Co-Simulation); must be above y_min"),
        |m, _| m.y_max
    ),
    Field::str(
        Variable::string(vr::LABEL, "label")
            .parameter()
            .fixed()
            .start_str("demo")
            .description("A label, to test String parameters (non-empty)"),
        |m, _| &m.label,
        Some(|m, _, v| {
            if v.is_empty() {
                return Err("label must not be empty".to_owned());
            }
            v.clone_into(&mut m.label);
            Ok(())
        }),
    ),
    #[cfg(feature = "test-hooks")]
    field!(
        bool,
        Variable::boolean(vr::TEST_PANIC, "test_panic_in_do_step")
            .parameter()
            .tunable()
            .start_bool(false)
            .description("Test only: do_step panics when true"),
        |m, _| m.test_panic
    ),
    field!(
        ro i32,
        Variable::int32(vr::STEPS, "steps")
            .output()
            .discrete()
            .description("Number of communication steps taken"),
        |m, _| m.steps
    ),
    field!(
        ro bool,
        Variable::boolean(vr::SATURATED, "saturated")
            .output()
            .discrete()
            .description("Whether the last step clamped y"),
        |m, _| m.saturated
    ),
    field!(
        ro i32,
        Variable::int32(vr::LABEL_LEN, "label_length")
            .output()
            .discrete()
            .description("Length of label in bytes"),
        |m, _| i32::try_from(m.label.len()).unwrap_or(i32::MAX)
    ),
];

/// The demo model.
#[derive(Debug, Clone, PartialEq)]
pub struct Demo {
    tau_s: f64,
    gain: f64,
    u: f64,
    y: f64,
    n_substeps: i32,
    y_min: f64,
    y_max: f64,
    label: String,
    /// Test hook: panic in `do_step` (feature `test-hooks` only).
    #[cfg(feature = "test-hooks")]
    test_panic: bool,
    steps: i32,
    saturated: bool,
}

impl Demo {
    fn f(&self, y: f64) -> f64 {
        (self.gain * self.u - y) / self.tau_s
    }
}

impl FmuModel for Demo {
    const INFO: ModelInfo = ModelInfo {
        model_name: "demo",
        model_identifier: "demo",
        instantiation_token: "{5f6c1b2e-8d3a-4c7e-9a41-0e2d7b9c3a10}",
        description: "First-order lag, a test FMU of the uavtrack export layer",
        generation_tool: "uavtrack-fmu-export",
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 2.0,
            step_size_s: 0.01,
        },
        can_handle_variable_step: true,
        supports_model_exchange: true,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn new(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self {
            tau_s: 1.0,
            gain: 1.0,
            u: 0.0,
            y: 0.0,
            n_substeps: 1,
            y_min: f64::NEG_INFINITY,
            y_max: f64::INFINITY,
            label: String::new(),
            #[cfg(feature = "test-hooks")]
            test_panic: false,
            steps: 0,
            saturated: false,
        })
    }

    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        if self.y_min >= self.y_max {
            return Err(
                format!("y_min = {} must be below y_max = {}", self.y_min, self.y_max).into()
            );
        }
        log.info(&format!("demo \"{}\" initialized: tau = {} s", self.label, self.tau_s));
        Ok(())
    }

    fn do_step(
        &mut self,
        _t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        #[cfg(feature = "test-hooks")]
        assert!(!self.test_panic, "test_panic_in_do_step is set");
        let n = self.n_substeps.max(1);
        let dt = h_s / f64::from(n);
        let mut y = self.y;
        for _ in 0..n {
            let k1 = self.f(y);
            let k2 = self.f(y + 0.5 * dt * k1);
            let k3 = self.f(y + 0.5 * dt * k2);
            let k4 = self.f(y + dt * k3);
            y += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        let clamped = y.clamp(self.y_min, self.y_max);
        self.saturated = clamped != y;
        self.y = clamped;
        self.steps = self.steps.saturating_add(1);
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        fields::write_parameters(FIELDS, self, &mut b);
        for x in [self.u, self.y] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.extend_from_slice(&self.steps.to_le_bytes());
        b.push(u8::from(self.saturated));
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "demo state");
        let mut next = self.clone();
        fields::read_parameters(FIELDS, &mut next, &mut r)?;
        next.u = r.f64()?;
        next.y = r.f64()?;
        next.steps = r.i32()?;
        next.saturated = r.u8()? != 0;
        r.finish()?;
        *self = next;
        Ok(())
    }

    fn set_time(&mut self, _t_s: f64) {}
}

uavtrack_fmu_export::export_fmu!(Demo);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_valid() {
        uavtrack_fmu_export::validate_table::<Demo>().unwrap();
    }

    #[test]
    fn serialize_round_trip() {
        let ctx = InstantiateContext {
            instance_name: "t".into(),
            resource_dir: None,
            interface: uavtrack_fmu_export::InterfaceType::CoSimulation,
            fmi_version: uavtrack_fmu_export::FmiVersion::V3,
        };
        let mut a = Demo::new(&ctx).unwrap();
        a.label = "x y".into();
        a.y = 0.25;
        a.steps = 7;
        let mut b = Demo::new(&ctx).unwrap();
        b.deserialize(&a.serialize()).unwrap();
        assert_eq!(a, b);
        assert!(b.deserialize(&[1, 2, 3]).is_err());
        let mut bad = a.serialize();
        bad.push(0);
        assert!(b.deserialize(&bad).is_err());
    }
}
