//! Unit tests of the scenario format and seeds.

use super::*;

#[test]
fn builtins_parse_and_round_trip() {
    for b in BUILTINS {
        let s = Scenario::builtin(b.name).unwrap();
        assert_eq!(s.name, b.name);
        let back = Scenario::from_toml(&s.to_toml(), "round trip", None).unwrap();
        assert_eq!(back, s, "{}", b.name);
    }
}

#[test]
fn derived_seeds_are_stable_and_distinct() {
    let a = derive_seed(42, "targets", "seed");
    assert_eq!(a, derive_seed(42, "targets", "seed"));
    assert_ne!(a, derive_seed(43, "targets", "seed"));
    assert_ne!(a, derive_seed(42, "targets", "measurement_seed"));
    assert_ne!(a, derive_seed(42, "tracker", "seed"));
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
