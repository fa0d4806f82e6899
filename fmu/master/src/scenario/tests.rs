//! Unit tests of the scenario format and seeds.

use super::*;

const GENERIC: &str = r#"
name = "generic"
kind = "tracking"
duration_s = 1.0
step_s = 0.01
seed = 7

[settings]
"a.gain" = 2.5

[[instance]]
name = "a"
fmu = "demo"
step_s = 0.01

[[instance]]
name = "b"
fmu = "demo"
step_s = 0.02

[[connection]]
from = "a.y"
to = "b.u"
"#;

#[test]
fn generic_scenario_round_trips_without_project_keys() {
    let s = Scenario::from_toml(GENERIC, "generic", None, None).unwrap();
    assert_eq!(s.instances[0].parameters.get("gain"), Some(&Value::Real(2.5)));
    let back = Scenario::from_toml(&s.to_toml(), "round trip", None, None).unwrap();
    assert_eq!(back, s);
    let e = s.clone().set("camera", "fixed");
    assert!(matches!(e, Err(ScenarioError::UnknownKey { .. })), "{e:?}");
}

#[test]
fn derived_seeds_are_stable_and_distinct() {
    let a = derive_seed(42, "targets", "seed");
    assert_eq!(a, derive_seed(42, "targets", "seed"));
    assert_ne!(a, derive_seed(43, "targets", "seed"));
    assert_ne!(a, derive_seed(42, "targets", "measurement_seed"));
    assert_ne!(a, derive_seed(42, "other", "seed"));
    assert!(a >= 0);
}

#[test]
fn literal_values() {
    assert_eq!(parse_literal("1.5"), Value::Real(1.5));
    assert_eq!(parse_literal("3"), Value::Int(3));
    assert_eq!(parse_literal("true"), Value::Bool(true));
    assert_eq!(parse_literal("\"x y\""), Value::Str("x y".to_owned()));
    assert_eq!(parse_literal("walk"), Value::Str("walk".to_owned()));
}
