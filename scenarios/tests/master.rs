//! The master end to end on the project's built-in scenarios, through the real `.fmu`
//! archives of `target/fmu` (built by `cargo xtask fmu --test-hooks`): every built-in runs,
//! overrides reach the right FMU parameter,
//! errors are clear, runs are deterministic, FMI 2.0 and 3.0 give identical snapshots.

use std::path::PathBuf;

use uavtrack_master::csv::CollectSink;
use uavtrack_master::scenario::derive_seed;
use uavtrack_master::{
    FmuError, MasterError, RunInfo, Scenario, ScenarioError, SimOptions, Simulation, Snapshot,
    Value,
};
use uavtrack_scenarios::BUILTINS;

fn fmu_dir() -> PathBuf {
    let d = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu"));
    for v in ["fmi3", "fmi2"] {
        for id in ["multirotor", "targets", "tracker", "camera", "servo"] {
            let p = d.join(v).join(format!("{id}.fmu"));
            assert!(
                p.is_file(),
                "{} is missing: run `cargo xtask fmu --test-hooks` first",
                p.display()
            );
        }
    }
    d
}

fn opts() -> SimOptions {
    SimOptions { fmu_dir: Some(fmu_dir()), software_version: Some("test".to_owned()) }
}

fn scenario(name: &str, sets: &[&str]) -> Scenario {
    let mut s = uavtrack_scenarios::load(name).unwrap();
    s.apply_sets(sets).unwrap();
    s
}

fn run(s: &Scenario) -> CollectSink {
    let mut sink = CollectSink::default();
    let mut last = -1.0;
    let mut calls = 0;
    Simulation::new(s, &opts())
        .unwrap()
        .run(&mut sink, &mut |f| {
            assert!(f >= last && f <= 1.0, "progress {f} after {last}");
            last = f;
            calls += 1;
        })
        .unwrap();
    assert_eq!(last, 1.0);
    assert!(calls <= 1002);
    assert!(sink.finished);
    sink
}

fn param<'a>(info: &'a RunInfo, instance: &str, name: &str) -> &'a Value {
    let f = info.fmus.iter().find(|f| f.instance == instance).unwrap();
    f.parameters.get(name).unwrap_or_else(|| panic!("{instance}.{name} not read back"))
}

/// Snapshots as text (reals in shortest round-trip form: equal text = equal bits, NaN too).
fn text(snaps: &[Snapshot]) -> Vec<String> {
    snaps
        .iter()
        .map(|s| {
            let mut line = format!("{:?}", s.time_s);
            for (i, m) in &s.outputs {
                for (k, v) in m {
                    line.push_str(&format!(" {i}.{k}={}", v.to_text()));
                }
            }
            line
        })
        .collect()
}

#[test]
fn every_builtin_runs_two_seconds() {
    for b in BUILTINS {
        let s = scenario(b.name, &["duration_s=2"]);
        let sink = run(&s);
        let info = sink.info.as_ref().unwrap();
        assert_eq!(info.scenario_name, b.name);
        // tracking: tracker, vehicle, targets, wind; servo: three.
        let n = if b.name.starts_with("tracking") { 4 } else { 3 };
        assert_eq!(info.fmus.len(), n, "{}", b.name);
        assert_eq!(sink.snapshots.len(), 201, "{}", b.name);
        for (k, snap) in sink.snapshots.iter().enumerate() {
            assert_eq!(snap.time_s, k as f64 * 0.01);
            for (i, m) in &snap.outputs {
                for (n, v) in m {
                    if let Value::Real(x) = v {
                        assert!(x.is_finite(), "{}: {i}.{n} = {x} at {}", b.name, snap.time_s);
                    }
                }
            }
        }
        for f in &info.fmus {
            assert!(!f.instantiation_token.is_empty());
            assert!(f.path.ends_with(".fmu"));
            assert!(!f.parameters.is_empty());
        }
        // The loop is closed: something moved.
        let (inst, var) =
            if b.name.starts_with("tracking") { ("vehicle", "z_m") } else { ("live", "x_m") };
        let first = sink.snapshots[0].real(inst, var).unwrap();
        let last = sink.snapshots[200].real(inst, var).unwrap();
        assert_ne!(first, last, "{}: {inst}.{var} did not move", b.name);
    }
}

#[test]
fn builtin_descriptions_match_their_files() {
    for b in BUILTINS {
        assert_eq!(uavtrack_scenarios::builtin(b.name).unwrap().description, b.description);
    }
}

#[test]
fn overrides_reach_the_right_fmu_parameters() {
    let s = scenario(
        "tracking-gimbaled",
        &[
            "duration_s=0.1",
            "seed=9",
            "camera=fixed",
            "targets.count=3",
            "targets.kind=bike",
            "targets.source=group",
            "targets.ids=4, 2",
            "targets.path=somewhere.csv",
            "tracker.fov_deg=50",
            "tracker.buffer_m=6.5",
            "tracker.ceiling_m=80",
            "tracker.rejection=off",
            "tracker.mpc_weight_scale=2",
            "tracker.q_z=3",
            "vehicle.tau_roll_s=0.2",
        ],
    );
    let info = run(&s).info.unwrap();
    let p = |i, n| param(&info, i, n).clone();
    assert_eq!(p("tracker", "camera"), Value::Str("fixed".into()));
    assert_eq!(p("targets", "count"), Value::Int(3));
    assert_eq!(p("targets", "kind"), Value::Str("bike".into()));
    assert_eq!(p("targets", "source"), Value::Str("group".into()));
    assert_eq!(p("targets", "target_ids"), Value::Str("4,2".into()));
    assert_eq!(p("targets", "csv_path"), Value::Str("somewhere.csv".into()));
    assert_eq!(p("tracker", "fov_x_rad"), Value::Real(50f64.to_radians()));
    assert_eq!(p("tracker", "fov_y_rad"), Value::Real(50f64.to_radians()));
    assert_eq!(p("tracker", "buffer_m"), Value::Real(6.5));
    assert_eq!(p("tracker", "z_ceiling_m"), Value::Real(80.0));
    assert_eq!(p("tracker", "rejection"), Value::Bool(false));
    // Scale 2 on the FMU defaults (q_xy 1, q_attitude 5, q_footprint 1) and on the set q_z.
    assert_eq!(p("tracker", "q_xy"), Value::Real(2.0));
    assert_eq!(p("tracker", "q_z"), Value::Real(6.0));
    assert_eq!(p("tracker", "q_attitude"), Value::Real(10.0));
    assert_eq!(p("tracker", "q_footprint"), Value::Real(2.0));
    // The weights that are not state weights stay.
    assert_eq!(p("tracker", "r_rate"), Value::Real(20.0));
    assert_eq!(p("vehicle", "tau_roll_s"), Value::Real(0.2));
    // Seeds derived from the master seed.
    for (i, n) in [("targets", "seed"), ("targets", "measurement_seed"), ("tracker", "seed")] {
        assert_eq!(p(i, n), Value::Int(i64::from(derive_seed(9, i, n))), "{i}.{n}");
    }
    // An explicit seed wins over the derived one.
    let s = scenario("tracking-gimbaled", &["duration_s=0.1", "targets.seed=123"]);
    assert_eq!(param(&run(&s).info.unwrap(), "targets", "seed"), &Value::Int(123));
}

#[test]
fn setting_keys_and_files_give_clear_errors() {
    let mut s = uavtrack_scenarios::builtin("tracking-gimbaled").unwrap();
    let e = s.set("nonsense", "1").unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, ScenarioError::UnknownKey { .. }));
    assert!(
        m.contains("nonsense") && m.contains("targets.count") && m.contains("tracker.fov_deg"),
        "{m}"
    );
    let e = s.set("nosuchinstance.x", "1").unwrap_err().to_string();
    assert!(e.contains("tracker, vehicle, targets"), "{e}");
    for (k, v, want) in [
        ("targets.count", "17", "1..=16"),
        ("targets.kind", "plane", "walk | bike | car | mixed"),
        ("camera", "upside-down", "gimbaled | fixed"),
        ("tracker.fov_deg", "abc", "[1, 170]"),
        ("tracker.rejection", "maybe", "on | off"),
        ("duration_s", "-1", "(0,"),
        ("seed", "-3", "integer >= 0"),
        ("fmi_version", "4", "2 or 3"),
        ("targets.ids", "1,x", "comma-separated"),
    ] {
        let e = s.set(k, v).unwrap_err();
        assert!(matches!(e, ScenarioError::BadValue { .. }), "{k}: {e}");
        assert!(e.to_string().contains(want), "{k}={v}: {e}");
    }
    let e = s.apply_sets(&["no-equals-sign"]).unwrap_err().to_string();
    assert!(e.contains("key=value"), "{e}");
    // Tracking keys on a servo scenario.
    let mut servo = uavtrack_scenarios::builtin("servo-calibrated").unwrap();
    let e = servo.set("camera", "fixed").unwrap_err().to_string();
    assert!(e.contains("`tracker`") && e.contains("servo, live, teach"), "{e}");
    // Steps that do not fit.
    let e = uavtrack_scenarios::builtin("tracking-gimbaled")
        .map(|mut s| s.apply_sets(&["duration_s=1.005", "step_s=0.01"]))
        .unwrap()
        .unwrap_err()
        .to_string();
    assert!(e.contains("whole number"), "{e}");
    // Files: bad TOML, unknown key, missing field, not found.
    let e = uavtrack_scenarios::from_toml("name = ", "x.toml", None).unwrap_err();
    assert!(matches!(e, ScenarioError::Parse { .. }), "{e}");
    let text = uavtrack_scenarios::builtin("servo-calibrated").unwrap().to_toml();
    let e =
        uavtrack_scenarios::from_toml(&format!("bogus = 1\n{text}"), "x.toml", None).unwrap_err();
    assert!(
        e.to_string().contains("unknown key `bogus`") && e.to_string().contains("duration_s"),
        "{e}"
    );
    let e = uavtrack_scenarios::from_toml(&text.replace("seed = 42\n", ""), "x.toml", None)
        .unwrap_err();
    assert!(e.to_string().contains("missing `seed`"), "{e}");
    let e = uavtrack_scenarios::load("no-such-scenario").unwrap_err().to_string();
    assert!(e.contains("tracking-gimbaled") && e.contains("no-such-scenario"), "{e}");
}

#[test]
fn build_errors_name_the_instance_variable_and_file() {
    // A value of the wrong type for an FMU parameter.
    let s = scenario("tracking-gimbaled", &["tracker.q_xy=wide"]);
    let e = Simulation::new(&s, &opts()).unwrap_err();
    let m = e.to_string();
    assert!(m.contains("tracker.q_xy") && m.contains("Float64"), "{m}");
    // An unknown FMU variable lists the parameters.
    let s = scenario("tracking-gimbaled", &["tracker.bufer_m=1"]);
    let m = Simulation::new(&s, &opts()).unwrap_err().to_string();
    assert!(m.contains("bufer_m") && m.contains("buffer_m"), "{m}");
    // A missing FMU: which file, and how to build it.
    let mut s = uavtrack_scenarios::builtin("servo-calibrated").unwrap();
    s.instances[0].fmu = "nosuchfmu".into();
    let e = Simulation::new(&s, &opts()).unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, MasterError::NotFound(_)));
    assert!(m.contains("fmi3/nosuchfmu.fmu") && m.contains("cargo xtask fmu"), "{m}");
    // An FMU's error status: instance, call, time and the FMU's own message.
    let s = scenario("tracking-gimbaled", &["duration_s=1", "tracker.test_panic_in_do_step=true"]);
    let e = Simulation::new(&s, &opts()).unwrap().run(&mut CollectSink::default(), &mut |_| {});
    let Err(MasterError::Fmu(FmuError::Call { instance, call, time_s, messages, .. })) = e else {
        panic!("expected an FMI call error, got {e:?}");
    };
    assert_eq!(instance, "tracker");
    assert!(call.contains("DoStep"), "{call}");
    assert_eq!(time_s, 0.0);
    assert!(!messages.is_empty(), "the FMU's log message is attached");
    // A connection of mismatched types.
    let mut s = uavtrack_scenarios::builtin("tracking-gimbaled").unwrap();
    s.connections[0].from = "targets.valid_count".into();
    let m = Simulation::new(&s, &opts()).unwrap_err().to_string();
    assert!(m.contains("Int32") && m.contains("Float64"), "{m}");
}

#[test]
fn same_scenario_and_seed_give_identical_snapshots() {
    let s = scenario("tracking-rogue", &["duration_s=3"]);
    let a = text(&run(&s).snapshots);
    let b = text(&run(&s).snapshots);
    assert_eq!(a, b);
    // And a different seed differs (the targets are drawn from it).
    let c = text(&run(&scenario("tracking-rogue", &["duration_s=3", "seed=43"])).snapshots);
    assert_ne!(a, c);
}

#[test]
fn fmi2_and_fmi3_give_identical_snapshots() {
    for name in ["tracking-gimbaled", "servo-uncalibrated"] {
        let a = run(&scenario(name, &["duration_s=3", "fmi_version=3"]));
        let b = run(&scenario(name, &["duration_s=3", "fmi_version=2"]));
        assert_eq!(text(&a.snapshots), text(&b.snapshots), "{name}");
        let (ia, ib) = (a.info.unwrap(), b.info.unwrap());
        assert_eq!(ia.fmus[0].fmi_version.as_str(), "3.0");
        assert_eq!(ib.fmus[0].fmi_version.as_str(), "2.0");
        for (x, y) in ia.fmus.iter().zip(&ib.fmus) {
            assert_eq!(x.parameters, y.parameters, "{name}: {}", x.instance);
        }
    }
}

#[test]
fn multi_rate_instances_step_at_their_own_period() {
    // The tracker at its control period (0.2 s = 20 macro steps): same controller runs,
    // and its outputs hold between its steps.
    let s = scenario("tracking-gimbaled", &["duration_s=2", "tracker.control_period_s=0.2"]);
    let mut s2 = s.clone();
    s2.instances[0].step_s = 0.2;
    let snaps = run(&s2).snapshots;
    for k in 1..snaps.len() {
        if (k - 1) % 20 != 0 {
            assert_eq!(
                snaps[k].get("tracker", "roll_cmd_rad"),
                snaps[k - 1].get("tracker", "roll_cmd_rad"),
                "held at step {k}"
            );
        }
    }
    // A step that is not a multiple is refused.
    let mut bad = s.clone();
    bad.instances[1].step_s = 0.015;
    let m = Simulation::new(&bad, &opts()).unwrap_err().to_string();
    assert!(m.contains("whole multiple"), "{m}");
}

#[test]
fn crate_docs_list_every_key() {
    let lib = include_str!("../src/lib.rs");
    for line in uavtrack_scenarios::keys_markdown().lines() {
        assert!(lib.contains(&format!("//! {line}")), "src/lib.rs lacks the key line {line}");
    }
}
