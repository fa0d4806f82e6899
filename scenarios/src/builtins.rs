//! The built-in scenarios: the TOML files of `scenarios/builtin/`, embedded, with their
//! names and one-line descriptions. Project data, not master logic: the master reads them
//! like any scenario file.

/// A built-in scenario.
#[derive(Clone, Copy, Debug)]
pub struct Builtin {
    /// Name (a contract: `uavtrack scenarios` lists these).
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The TOML text.
    pub toml: &'static str,
}

/// The built-in scenarios (`scenarios/builtin/<name>.toml`, embedded).
pub const BUILTINS: &[Builtin] = &[
    Builtin {
        name: "tracking-gimbaled",
        description: "5 walkers roaming within 20 m, gimbaled nadir camera, 2 m/s east + 1 m/s north wind with light turbulence, rigid-body plant, 120 s",
        toml: include_str!("../builtin/tracking-gimbaled.toml"),
    },
    Builtin {
        name: "tracking-fixed",
        description: "5 walkers roaming within 20 m, body-fixed nadir camera, 2 m/s east + 1 m/s north wind with light turbulence, rigid-body plant, 120 s",
        toml: include_str!("../builtin/tracking-fixed.toml"),
    },
    Builtin {
        name: "tracking-rogue",
        description: "5 walkers, one leaves at 5 m/s from 15 s; ceiling 70 m: the tracker rejects it, 90 s",
        toml: include_str!("../builtin/tracking-rogue.toml"),
    },
    Builtin {
        name: "servo-calibrated",
        description: "homography visual servo, regulation to the taught pose, exact calibration (A = A_d = guesses), 15 s",
        toml: include_str!("../builtin/servo-calibrated.toml"),
    },
    Builtin {
        name: "servo-uncalibrated",
        description: "homography visual servo, A != A_d, guesses with 20 % focal and 10 px principal-point errors, 15 s",
        toml: include_str!("../builtin/servo-uncalibrated.toml"),
    },
];

/// The built-in names, comma-separated.
#[must_use]
pub fn builtin_names() -> String {
    BUILTINS.iter().map(|b| b.name).collect::<Vec<_>>().join(", ")
}
