//! The shortcut keys of `--set` and `[settings]` (`camera`, `plant`, `targets.*`,
//! `tracker.*`, `wind.*`): the project's names for FMU parameters of the instances named
//! `tracker`, `targets`, `vehicle` and `wind`, and the table that documents every key ([`keys`], [`keys_markdown`]: the one
//! list that validation, `uavtrack scenarios --keys` and the README table come from).
//!
//! The one place that knows the project's FMUs' parameter names; the master's scenario
//! format is generic and calls these keys through [`ProjectKeys`], its
//! [`KeyHook`].

use std::fmt::Write as _;

use uavtrack_master::scenario::{KeyHook, bad, parse_choice, parse_f64};
use uavtrack_master::{ParameterScale, Scenario, ScenarioError, Value};

/// The MPC state weights `tracker.mpc_weight_scale` multiplies.
pub const MPC_STATE_WEIGHTS: [&str; 4] = ["q_xy", "q_z", "q_attitude", "q_footprint"];

/// Documentation of one key of `--set` / `[settings]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyDoc {
    /// The key.
    pub key: &'static str,
    /// Valid values (type, range or choices).
    pub values: &'static str,
    /// Unit (`-` for none).
    pub unit: &'static str,
    /// Default (of the built-ins / the FMU).
    pub default: &'static str,
    /// What it sets.
    pub description: &'static str,
}

const KEYS: &[KeyDoc] = &[
    KeyDoc {
        key: "duration_s",
        values: "real > 0, a multiple of step_s",
        unit: "s",
        default: "per scenario (tracking 120, rogue 90, servo 15)",
        description: "Stop time of the run (start is 0)",
    },
    KeyDoc {
        key: "step_s",
        values: "real > 0",
        unit: "s",
        default: "0.01",
        description: "Macro step of the master; every instance's step_s must be a multiple",
    },
    KeyDoc {
        key: "seed",
        values: "integer >= 0",
        unit: "-",
        default: "42",
        description: "Master seed; every FMU seed not set explicitly is derive_seed(seed, instance, parameter)",
    },
    KeyDoc {
        key: "fmi_version",
        values: "2 | 3",
        unit: "-",
        default: "3",
        description: "Which archive of every FMU is loaded (target/fmu/fmiN/ID.fmu)",
    },
    KeyDoc {
        key: "stepping",
        values: "gauss-seidel | jacobi",
        unit: "-",
        default: "gauss-seidel",
        description: "Order of a macro step: declared order, each instance sees the outputs of those before it; or every instance from the previous step's outputs (as Ecos and most masters)",
    },
    KeyDoc {
        key: "camera",
        values: "gimbaled | fixed",
        unit: "-",
        default: "gimbaled",
        description: "Camera mount of the tracker (tracker.camera)",
    },
    KeyDoc {
        key: "targets.source",
        values: "synthetic | group | csv",
        unit: "-",
        default: "synthetic",
        description: "Where the targets come from (targets.source)",
    },
    KeyDoc {
        key: "targets.path",
        values: "file path",
        unit: "-",
        default: "\"\"",
        description: "CSV t_s,target_id,x_m,y_m,kind replayed with targets.source=csv (targets.csv_path)",
    },
    KeyDoc {
        key: "targets.ids",
        values: "comma list of integers >= 0, or empty",
        unit: "-",
        default: "\"\" (the count longest present)",
        description: "CSV: which target ids are replayed (targets.target_ids)",
    },
    KeyDoc {
        key: "targets.count",
        values: "integer 1..=16",
        unit: "-",
        default: "5",
        description: "Number of synthetic targets; CSV: most targets replayed (targets.count)",
    },
    KeyDoc {
        key: "targets.kind",
        values: "walk | bike | car | mixed",
        unit: "-",
        default: "walk",
        description: "Kind of the synthetic targets (targets.kind)",
    },
    KeyDoc {
        key: "targets.noise_m",
        values: "real in [0, 100]",
        unit: "m",
        default: "0",
        description: "Measurement noise σ per axis (targets.noise_sigma_m) and the σ the tracker's estimator assumes (tracker.meas_noise_m; above 0 its Kalman filter runs)",
    },
    KeyDoc {
        key: "targets.dropout",
        values: "real in [0, 1]",
        unit: "-",
        default: "0",
        description: "Probability that a measurement is dropped (targets.dropout_prob)",
    },
    KeyDoc {
        key: "tracker.fov_deg",
        values: "real in [1, 170]",
        unit: "deg",
        default: "60",
        description: "Full square field of view (tracker.fov_x_rad = tracker.fov_y_rad)",
    },
    KeyDoc {
        key: "tracker.buffer_m",
        values: "real in [0, 1000]",
        unit: "m",
        default: "4",
        description: "Buffer added around the target box (tracker.buffer_m)",
    },
    KeyDoc {
        key: "tracker.ceiling_m",
        values: "real in (0, 10000]",
        unit: "m",
        default: "120 (rogue: 70)",
        description: "Highest reference altitude (tracker.z_ceiling_m)",
    },
    KeyDoc {
        key: "tracker.rejection",
        values: "on | off",
        unit: "-",
        default: "on",
        description: "Rejection of rogue targets (tracker.rejection)",
    },
    KeyDoc {
        key: "tracker.mpc_weight_scale",
        values: "real > 0",
        unit: "-",
        default: "1",
        description: "Factor on the MPC state weights q_xy, q_z, q_attitude, q_footprint (value in the scenario, else the FMU's start value), for sweeps",
    },
    KeyDoc {
        key: "plant",
        values: "rigid-body | lag",
        unit: "-",
        default: "rigid-body",
        description: "Truth plant of the multirotor: the 6-DOF rigid body with its inner loop, or the controller's own lag model (vehicle.plant)",
    },
    KeyDoc {
        key: "wind.mean_m_s",
        values: "real in [0, 50]",
        unit: "m/s",
        default: "2.236 (2 east + 1 north)",
        description: "Mean wind speed (wind.mean_speed_m_s)",
    },
    KeyDoc {
        key: "wind.direction_deg",
        values: "real in [-360, 360]",
        unit: "deg",
        default: "243.43 (blowing toward east-north-east)",
        description: "Direction the mean wind blows from, clockwise from north (wind.direction_rad)",
    },
    KeyDoc {
        key: "wind.turbulence",
        values: "none | light | moderate | severe",
        unit: "-",
        default: "light",
        description: "Dryden turbulence severity, MIL-F-8785C low altitude: W20 = 0, 15, 30, 45 kt (wind.turbulence)",
    },
    KeyDoc {
        key: "mode",
        values: "project | paper",
        unit: "-",
        default: "project",
        description: "paper: the tracking paper's configuration, no wind observer (tracker.wind_observer_gain = 0), no attitude feedforward (tracker.attitude_feedforward = false), calm air (wind.mean_speed_m_s = 0, wind.turbulence = none); project: the scenario as it is",
    },
    KeyDoc {
        key: "<instance>.<variable>",
        values: "TOML literal of the variable's type (or a bare string)",
        unit: "the variable's",
        default: "the FMU's start value",
        description: "Any FMU parameter of an instance, e.g. tracker.q_xy=2 or vehicle.tau_roll_s=0.2",
    },
];

/// Every key of `--set` and `[settings]`, with unit and default (for docs and README
/// generation).
#[must_use]
pub fn keys() -> &'static [KeyDoc] {
    KEYS
}

/// The key list as a Markdown table (README generation).
#[must_use]
pub fn keys_markdown() -> String {
    let mut s = String::from("| key | values | unit | default | sets |\n|---|---|---|---|---|\n");
    let esc = |x: &str| x.replace('|', "\\|");
    for k in KEYS {
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} |",
            k.key,
            esc(k.values),
            esc(k.unit),
            esc(k.default),
            esc(k.description)
        );
    }
    s
}

/// The project's shortcut keys as the master's [`KeyHook`].
#[derive(Clone, Copy, Debug, Default)]
pub struct ProjectKeys;

impl KeyHook for ProjectKeys {
    fn apply(
        &self,
        scenario: &mut Scenario,
        key: &str,
        raw: &str,
    ) -> Option<Result<(), ScenarioError>> {
        SHORTCUTS.contains(&key).then(|| apply_shortcut(scenario, key, raw))
    }

    fn valid_keys(&self) -> String {
        KEYS.iter().map(|k| k.key).collect::<Vec<_>>().join(", ")
    }
}

const SHORTCUTS: &[&str] = &[
    "camera",
    "targets.source",
    "targets.path",
    "targets.ids",
    "targets.count",
    "targets.kind",
    "targets.noise_m",
    "targets.dropout",
    "tracker.fov_deg",
    "tracker.buffer_m",
    "tracker.ceiling_m",
    "tracker.rejection",
    "tracker.mpc_weight_scale",
    "plant",
    "wind.mean_m_s",
    "wind.direction_deg",
    "wind.turbulence",
    "mode",
];

/// Applies one shortcut key to `s` (see [`keys`]).
fn apply_shortcut(s: &mut Scenario, key: &str, raw: &str) -> Result<(), ScenarioError> {
    match key {
        "camera" => {
            let c = parse_choice(key, raw, &["gimbaled", "fixed"])?;
            s.set_parameter(key, "tracker", "camera", Value::Str(c.to_owned()))?;
        }
        "targets.source" => {
            let c = parse_choice(key, raw, &["synthetic", "group", "csv"])?;
            s.set_parameter(key, "targets", "source", Value::Str(c.to_owned()))?;
        }
        "targets.path" => {
            s.set_parameter(key, "targets", "csv_path", Value::Str(raw.to_owned()))?;
        }
        "targets.ids" => {
            let mut ids = Vec::new();
            for p in raw.split(',').map(str::trim).filter(|p| !p.is_empty()) {
                let id: u32 = p.parse().map_err(|_| {
                    bad(key, raw, "a comma-separated list of integers >= 0 (or empty)")
                })?;
                ids.push(id.to_string());
            }
            s.set_parameter(key, "targets", "target_ids", Value::Str(ids.join(",")))?;
        }
        "targets.count" => {
            let n: i64 = raw
                .trim()
                .parse()
                .ok()
                .filter(|n| (1..=16).contains(n))
                .ok_or_else(|| bad(key, raw, "an integer in 1..=16"))?;
            s.set_parameter(key, "targets", "count", Value::Int(n))?;
        }
        "targets.kind" => {
            let c = parse_choice(key, raw, &["walk", "bike", "car", "mixed"])?;
            s.set_parameter(key, "targets", "kind", Value::Str(c.to_owned()))?;
        }
        "targets.noise_m" => {
            let x = parse_f64(key, raw, 0.0, 100.0, false)?;
            s.set_parameter(key, "targets", "noise_sigma_m", Value::Real(x))?;
            s.set_parameter(key, "tracker", "meas_noise_m", Value::Real(x))?;
        }
        "targets.dropout" => {
            let x = parse_f64(key, raw, 0.0, 1.0, false)?;
            s.set_parameter(key, "targets", "dropout_prob", Value::Real(x))?;
        }
        "tracker.fov_deg" => {
            let deg = parse_f64(key, raw, 1.0, 170.0, false)?;
            let rad = deg.to_radians();
            s.set_parameter(key, "tracker", "fov_x_rad", Value::Real(rad))?;
            s.set_parameter(key, "tracker", "fov_y_rad", Value::Real(rad))?;
        }
        "tracker.buffer_m" => {
            let x = parse_f64(key, raw, 0.0, 1000.0, false)?;
            s.set_parameter(key, "tracker", "buffer_m", Value::Real(x))?;
        }
        "tracker.ceiling_m" => {
            let x = parse_f64(key, raw, 0.0, 10000.0, true)?;
            s.set_parameter(key, "tracker", "z_ceiling_m", Value::Real(x))?;
        }
        "tracker.rejection" => {
            let on = match raw.trim() {
                "on" | "true" => true,
                "off" | "false" => false,
                _ => return Err(bad(key, raw, "on | off")),
            };
            s.set_parameter(key, "tracker", "rejection", Value::Bool(on))?;
        }
        "tracker.mpc_weight_scale" => {
            s.instance_index(key, "tracker")?;
            let factor = parse_f64(key, raw, 0.0, 1e6, true)?;
            s.scales.retain(|s| s.key != key);
            s.scales.push(ParameterScale {
                key: key.to_owned(),
                instance: "tracker".to_owned(),
                parameters: MPC_STATE_WEIGHTS.iter().map(|q| (*q).to_owned()).collect(),
                factor,
            });
        }
        "plant" => {
            let c = parse_choice(key, raw, &["rigid-body", "lag"])?;
            s.set_parameter(key, "vehicle", "plant", Value::Str(c.to_owned()))?;
        }
        "wind.mean_m_s" => {
            let x = parse_f64(key, raw, 0.0, 50.0, false)?;
            s.set_parameter(key, "wind", "mean_speed_m_s", Value::Real(x))?;
        }
        "wind.direction_deg" => {
            let x = parse_f64(key, raw, -360.0, 360.0, false)?;
            s.set_parameter(key, "wind", "direction_rad", Value::Real(x.to_radians()))?;
        }
        "wind.turbulence" => {
            let c = parse_choice(key, raw, &["none", "light", "moderate", "severe"])?;
            s.set_parameter(key, "wind", "turbulence", Value::Str(c.to_owned()))?;
        }
        "mode" => {
            if parse_choice(key, raw, &["project", "paper"])? == "paper" {
                s.instance_index(key, "wind")?;
                s.set_parameter(key, "tracker", "wind_observer_gain", Value::Real(0.0))?;
                s.set_parameter(key, "tracker", "attitude_feedforward", Value::Bool(false))?;
                s.set_parameter(key, "wind", "mean_speed_m_s", Value::Real(0.0))?;
                s.set_parameter(key, "wind", "turbulence", Value::Str("none".to_owned()))?;
            }
        }
        _ => unreachable!("not a shortcut key: {key}"),
    }
    Ok(())
}
