//! The `wind` FMU: the wind at the vehicle — a mean wind (speed, and the direction it
//! blows from) plus Dryden turbulence of a chosen severity
//! (`uavtrack_models::tracking::dryden`, MIL-F-8785C low altitude; `docs/tracking.md`,
//! "Wind and turbulence"), seeded. Its outputs `wind_x_m_s`, `wind_y_m_s`, `wind_z_m_s`
//! drive the multirotor's wind inputs.
//!
//! Inputs: the vehicle's altitude (the scale lengths and intensities) and velocity (the
//! airspeed |w_mean − v| that turns the spatial field into time, floored at
//! `airspeed_floor_m_s`). Co-Simulation only: `do_step` advances the gust filters,
//! exactly discretized for the step, with the inputs held; the outputs after a step are
//! the wind at its end. At initialization the filters start in their stationary
//! distribution (the wind at t = 0 is already turbulent).
//!
//! This crate is a variable table plus calls into `uavtrack-models`; all FFI lives in
//! `uavtrack-fmu-export`.

use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field, fields,
};
use uavtrack_models::tracking::dryden::{self, Dryden, DrydenParams, Turbulence};

/// The variable table (explicit, stable value references; never renumber).
const FIELDS: &[Field<WindFmu>] = &[
    Field::time(0),
    field!(
        f64,
        Variable::float64(1, "mean_speed_m_s")
            .parameter()
            .range(0.0, 50.0)
            .unit("m/s")
            .description("Mean wind speed (horizontal)"),
        |m, _| m.mean_speed_m_s
    ),
    field!(
        f64,
        Variable::float64(2, "direction_rad")
            .parameter()
            .range(-7.0, 7.0)
            .unit("rad")
            .description("Direction the mean wind blows from, clockwise from north (3*pi/2 = west wind, blowing east)"),
        |m, _| m.direction_rad
    ),
    Field::str(
        Variable::string(3, "turbulence")
            .parameter()
            .start_str("light")
            .description("Dryden turbulence severity: none | light | moderate | severe (W20 = 0, 15, 30, 45 kt)"),
        |m, _| m.turbulence.name(),
        Some(|m, _, v| {
            m.turbulence = Turbulence::from_name(v).ok_or_else(|| {
                format!("turbulence = `{v}`: expected none, light, moderate or severe")
            })?;
            Ok(())
        }),
    ),
    field!(
        i32,
        Variable::int32(4, "seed")
            .parameter()
            .range(0.0, i32::MAX as f64)
            .description("Seed of the turbulence"),
        |m, _| m.seed
    ),
    field!(
        f64,
        Variable::float64(5, "airspeed_floor_m_s")
            .parameter()
            .range(0.1, 100.0)
            .unit("m/s")
            .description("Floor of the airspeed that sets the gust filters' time constants (hover)"),
        |m, _| m.airspeed_floor_m_s
    ),
    // Inputs: the vehicle.
    field!(
        f64,
        Variable::float64(10, "z_m")
            .input()
            .range(-1e4, 1e4)
            .unit("m")
            .description("Vehicle altitude (sets intensities and scale lengths; clamped to 10-1000 ft)"),
        |m, _| m.z_m
    ),
    field!(
        f64,
        Variable::float64(11, "vx_m_s").input().range(-200.0, 200.0).unit("m/s").description(
            "Vehicle velocity east"
        ),
        |m, _| m.vel_m_s[0]
    ),
    field!(
        f64,
        Variable::float64(12, "vy_m_s").input().range(-200.0, 200.0).unit("m/s").description(
            "Vehicle velocity north"
        ),
        |m, _| m.vel_m_s[1]
    ),
    field!(
        f64,
        Variable::float64(13, "vz_m_s").input().range(-200.0, 200.0).unit("m/s").description(
            "Vehicle velocity up"
        ),
        |m, _| m.vel_m_s[2]
    ),
    // Outputs.
    field!(
        ro f64,
        Variable::float64(20, "wind_x_m_s").output().unit("m/s").description("Wind velocity east (mean + gust)"),
        |m, _| m.wind()[0]
    ),
    field!(
        ro f64,
        Variable::float64(21, "wind_y_m_s").output().unit("m/s").description("Wind velocity north (mean + gust)"),
        |m, _| m.wind()[1]
    ),
    field!(
        ro f64,
        Variable::float64(22, "wind_z_m_s").output().unit("m/s").description("Wind velocity up (gust)"),
        |m, _| m.wind()[2]
    ),
    field!(
        ro f64,
        Variable::float64(23, "gust_u_m_s").output().unit("m/s").description("Longitudinal gust (along the mean wind)"),
        |m, _| m.gust()[0]
    ),
    field!(
        ro f64,
        Variable::float64(24, "gust_v_m_s").output().unit("m/s").description("Lateral gust (90 deg left of the mean wind)"),
        |m, _| m.gust()[1]
    ),
    field!(
        ro f64,
        Variable::float64(25, "gust_w_m_s").output().unit("m/s").description("Vertical gust (up)"),
        |m, _| m.gust()[2]
    ),
    field!(
        ro f64,
        Variable::float64(26, "airspeed_m_s").output().unit("m/s").description(
            "Airspeed that sets the filters: |mean wind - vehicle velocity|, floored"
        ),
        |m, _| m.airspeed()
    ),
];

/// The wind model behind the FMU.
#[derive(Debug, Clone)]
pub struct WindFmu {
    mean_speed_m_s: f64,
    direction_rad: f64,
    turbulence: Turbulence,
    seed: i32,
    airspeed_floor_m_s: f64,
    z_m: f64,
    vel_m_s: [f64; 3],
    /// Built at the end of initialization.
    dryden: Option<Dryden>,
}

impl WindFmu {
    fn fresh() -> Self {
        Self {
            mean_speed_m_s: 0.0,
            direction_rad: 1.5 * std::f64::consts::PI,
            turbulence: Turbulence::Light,
            seed: 1,
            airspeed_floor_m_s: DrydenParams::default().airspeed_floor_m_s,
            z_m: 20.0,
            vel_m_s: [0.0; 3],
            dryden: None,
        }
    }

    fn mean(&self) -> [f64; 3] {
        dryden::mean_wind_from(self.mean_speed_m_s, self.direction_rad.to_degrees())
    }

    fn gust(&self) -> [f64; 3] {
        self.dryden.as_ref().map_or([0.0; 3], Dryden::gust_m_s)
    }

    fn wind(&self) -> [f64; 3] {
        dryden::wind_in_inertial(self.mean(), self.gust())
    }

    fn airspeed(&self) -> f64 {
        dryden::airspeed_m_s(self.mean(), self.vel_m_s).max(self.airspeed_floor_m_s)
    }

    fn build(&mut self) -> Result<(), ModelError> {
        let p = DrydenParams {
            w20_m_s: self.turbulence.w20_m_s(),
            airspeed_floor_m_s: self.airspeed_floor_m_s,
        };
        let mut d = Dryden::new(p, self.seed as u64).map_err(|e| e.to_string())?;
        d.start(self.z_m, self.airspeed());
        self.dryden = Some(d);
        Ok(())
    }
}

impl FmuModel for WindFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "wind",
        model_identifier: "wind",
        instantiation_token: "{4d1c8a52-7e0b-4f6a-b3f1-9a2e6c0d5b17}",
        description: "Wind at the vehicle: mean wind plus seeded Dryden turbulence \
                      (MIL-F-8785C low altitude; intensities from W20, scale lengths from altitude)",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 10.0,
            step_size_s: 0.01,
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
        if !(self.mean_speed_m_s.is_finite() && self.direction_rad.is_finite()) {
            return Err("mean_speed_m_s and direction_rad must be finite".into());
        }
        if self.seed < 0 {
            return Err(format!("seed = {}: must be >= 0", self.seed).into());
        }
        if !(self.z_m.is_finite() && self.vel_m_s.iter().all(|v| v.is_finite())) {
            return Err("the inputs z_m, vx_m_s, vy_m_s, vz_m_s must be finite".into());
        }
        self.build()
    }

    fn do_step(
        &mut self,
        _t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        if !(self.z_m.is_finite() && self.vel_m_s.iter().all(|v| v.is_finite())) {
            return Err("the inputs z_m, vx_m_s, vy_m_s, vz_m_s must be finite".into());
        }
        let (z, v) = (self.z_m, self.airspeed());
        if self.dryden.is_none() {
            self.build()?;
        }
        if let Some(d) = self.dryden.as_mut() {
            d.step(h_s, z, v);
        }
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        fields::write_parameters(FIELDS, self, &mut b);
        self.vel_m_s.iter().chain([&self.z_m]).for_each(|x| b.extend(x.to_le_bytes()));
        match &self.dryden {
            None => b.push(0),
            Some(d) => {
                b.push(1);
                let (x, started, pos) = d.snapshot();
                x.iter().for_each(|v| b.extend(v.to_le_bytes()));
                b.push(u8::from(started));
                b.extend(pos.to_le_bytes());
            }
        }
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "wind state");
        let mut next = self.clone();
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("wind state: {e}"))?;
        for x in next.vel_m_s.iter_mut().chain([&mut next.z_m]) {
            *x = r.f64()?;
        }
        next.dryden = None;
        if r.u8()? != 0 {
            let mut x = [0.0; 5];
            for v in &mut x {
                *v = r.f64()?;
            }
            let started = r.u8()? != 0;
            let lo = r.u64()? as u128;
            let hi = r.u64()? as u128;
            next.build()?;
            if let Some(d) = next.dryden.as_mut() {
                d.restore(x, started, lo | (hi << 64));
            }
        }
        r.finish()?;
        *self = next;
        Ok(())
    }
}

export_fmu!(WindFmu);

uavtrack_fmu_export::model_description_drift_test!(WindFmu);
