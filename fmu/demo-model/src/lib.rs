//! A tiny test FMU for the export layer: a first-order lag
//! `dy/dt = (gain·u − y) / tau`, output clamped to `[y_min, y_max]` in
//! Co-Simulation (RK4 with `n_substeps` sub-steps per communication step), the bare
//! ODE in Model Exchange. It has a parameter of each type (Float64 with
//! min/max/unit, Int32, Boolean, String), an input, outputs, one continuous state,
//! and the test-only Boolean parameter `test_panic_in_do_step` that makes `do_step`
//! panic (to prove the panic guard).
//!
//! It depends only on the export layer; it is not a uavtrack model.

use uavtrack_fmu_export::{
    DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo, STANDARD_LOG_CATEGORIES,
    StepOutcome, ValueRef, Variable,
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
    /// Test-only: panic in do_step.
    pub const TEST_PANIC: u32 = 10;
    /// Number of steps taken.
    pub const STEPS: u32 = 11;
    /// Whether the last step clamped y.
    pub const SATURATED: u32 = 12;
    /// Length of the label in bytes.
    pub const LABEL_LEN: u32 = 13;
}

static VARIABLES: &[Variable] = &[
    Variable::time(vr::TIME),
    Variable::float64(vr::TAU, "tau")
        .parameter()
        .fixed()
        .start_f64(0.5)
        .range(1e-3, 100.0)
        .unit("s")
        .description("Time constant"),
    Variable::float64(vr::GAIN, "gain")
        .parameter()
        .tunable()
        .start_f64(1.0)
        .range(-10.0, 10.0)
        .unit("1")
        .description("Static gain"),
    Variable::float64(vr::U, "u")
        .input()
        .continuous()
        .start_f64(0.0)
        .range(-1000.0, 1000.0)
        .unit("m")
        .description("Input"),
    Variable::float64(vr::Y, "y")
        .output()
        .continuous()
        .start_f64(0.0)
        .unit("m")
        .description("Output, the lag's state"),
    Variable::float64(vr::DER_Y, "der(y)")
        .local()
        .continuous()
        .unit("m/s")
        .derivative_of(vr::Y)
        .description("Derivative of y"),
    Variable::int32(vr::N_SUBSTEPS, "n_substeps")
        .parameter()
        .fixed()
        .start_i32(4)
        .range(1.0, 1000.0)
        .description("RK4 sub-steps per communication step (Co-Simulation)"),
    Variable::float64(vr::Y_MIN, "y_min")
        .parameter()
        .fixed()
        .start_f64(-100.0)
        .unit("m")
        .description("Lower clamp of y (Co-Simulation); must be below y_max"),
    Variable::float64(vr::Y_MAX, "y_max")
        .parameter()
        .fixed()
        .start_f64(100.0)
        .unit("m")
        .description("Upper clamp of y (Co-Simulation); must be above y_min"),
    Variable::string(vr::LABEL, "label")
        .parameter()
        .fixed()
        .start_str("demo")
        .description("A label, to test String parameters (non-empty)"),
    Variable::boolean(vr::TEST_PANIC, "test_panic_in_do_step")
        .parameter()
        .tunable()
        .start_bool(false)
        .description("Test only: do_step panics when true"),
    Variable::int32(vr::STEPS, "steps")
        .output()
        .discrete()
        .description("Number of communication steps taken"),
    Variable::boolean(vr::SATURATED, "saturated")
        .output()
        .discrete()
        .description("Whether the last step clamped y"),
    Variable::int32(vr::LABEL_LEN, "label_length")
        .output()
        .discrete()
        .description("Length of label in bytes"),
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
    test_panic: bool,
    steps: i32,
    saturated: bool,
}

impl Demo {
    fn f(&self, y: f64) -> f64 {
        (self.gain * self.u - y) / self.tau_s
    }
}

const SERIAL_LEN: usize = 8 * 6 + 4 + 4 + 1 + 1 + 4;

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

    fn variables() -> std::borrow::Cow<'static, [Variable]> {
        std::borrow::Cow::Borrowed(VARIABLES)
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            tau_s: 1.0,
            gain: 1.0,
            u: 0.0,
            y: 0.0,
            n_substeps: 1,
            y_min: f64::NEG_INFINITY,
            y_max: f64::INFINITY,
            label: String::new(),
            test_panic: false,
            steps: 0,
            saturated: false,
        })
    }

    fn get_f64(&self, vr: ValueRef) -> Option<f64> {
        Some(match vr {
            vr::TAU => self.tau_s,
            vr::GAIN => self.gain,
            vr::U => self.u,
            vr::Y => self.y,
            vr::DER_Y => self.f(self.y),
            vr::Y_MIN => self.y_min,
            vr::Y_MAX => self.y_max,
            _ => return None,
        })
    }

    fn set_f64(&mut self, vr: ValueRef, v: f64) -> Result<(), String> {
        match vr {
            vr::TAU => self.tau_s = v,
            vr::GAIN => self.gain = v,
            vr::U => self.u = v,
            vr::Y => self.y = v,
            vr::Y_MIN => self.y_min = v,
            vr::Y_MAX => self.y_max = v,
            _ => return Err(format!("no settable Float64 with value reference {vr}")),
        }
        Ok(())
    }

    fn get_i32(&self, vr: ValueRef) -> Option<i32> {
        match vr {
            vr::N_SUBSTEPS => Some(self.n_substeps),
            vr::STEPS => Some(self.steps),
            vr::LABEL_LEN => i32::try_from(self.label.len()).ok(),
            _ => None,
        }
    }

    fn set_i32(&mut self, vr: ValueRef, v: i32) -> Result<(), String> {
        match vr {
            vr::N_SUBSTEPS => self.n_substeps = v,
            _ => return Err(format!("no settable Int32 with value reference {vr}")),
        }
        Ok(())
    }

    fn get_bool(&self, vr: ValueRef) -> Option<bool> {
        match vr {
            vr::TEST_PANIC => Some(self.test_panic),
            vr::SATURATED => Some(self.saturated),
            _ => None,
        }
    }

    fn set_bool(&mut self, vr: ValueRef, v: bool) -> Result<(), String> {
        match vr {
            vr::TEST_PANIC => self.test_panic = v,
            _ => return Err(format!("no settable Boolean with value reference {vr}")),
        }
        Ok(())
    }

    fn get_str(&self, vr: ValueRef) -> Option<&str> {
        (vr == vr::LABEL).then_some(self.label.as_str())
    }

    fn set_str(&mut self, vr: ValueRef, v: &str) -> Result<(), String> {
        if vr != vr::LABEL {
            return Err(format!("no settable String with value reference {vr}"));
        }
        if v.is_empty() {
            return Err("label must not be empty".to_owned());
        }
        v.clone_into(&mut self.label);
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), String> {
        if self.y_min >= self.y_max {
            return Err(format!("y_min = {} must be below y_max = {}", self.y_min, self.y_max));
        }
        log.info(&format!("demo \"{}\" initialized: tau = {} s", self.label, self.tau_s));
        Ok(())
    }

    fn do_step(&mut self, _t_s: f64, h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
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
        let mut b = Vec::with_capacity(SERIAL_LEN + self.label.len());
        for x in [self.tau_s, self.gain, self.u, self.y, self.y_min, self.y_max] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.extend_from_slice(&self.n_substeps.to_le_bytes());
        b.extend_from_slice(&self.steps.to_le_bytes());
        b.push(u8::from(self.test_panic));
        b.push(u8::from(self.saturated));
        b.extend_from_slice(&(self.label.len() as u32).to_le_bytes());
        b.extend_from_slice(self.label.as_bytes());
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() < SERIAL_LEN {
            return Err(format!("{} bytes, expected at least {SERIAL_LEN}", bytes.len()));
        }
        let f =
            |i: usize| f64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().unwrap_or_default());
        let i32_at = |o: usize| i32::from_le_bytes(bytes[o..o + 4].try_into().unwrap_or_default());
        let len =
            u32::from_le_bytes(bytes[SERIAL_LEN - 4..SERIAL_LEN].try_into().unwrap_or_default());
        let label = bytes
            .get(SERIAL_LEN..)
            .filter(|rest| rest.len() == len as usize)
            .ok_or("label length does not match")?;
        let label = std::str::from_utf8(label).map_err(|_| "label is not UTF-8")?;
        *self = Self {
            tau_s: f(0),
            gain: f(1),
            u: f(2),
            y: f(3),
            y_min: f(4),
            y_max: f(5),
            n_substeps: i32_at(48),
            steps: i32_at(52),
            test_panic: bytes[56] != 0,
            saturated: bytes[57] != 0,
            label: label.to_owned(),
        };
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
