//! Closed-loop acceptance tests of the tracking core (plant 0.01 s, tracker 0.2 s,
//! wind with gusts, default settings unless stated). Scores are recomputed from
//! truth by `sim::score`; every test prints its numbers (`--nocapture` shows them).

use uavtrack_models::tracking::camera::CameraMount;
use uavtrack_models::tracking::rejection::RejectionEvent;
use uavtrack_models::tracking::sim::{
    ClosedLoopResult, ClosedLoopSettings, ScoreOptions, Scores, WindSettings, run, score,
};
use uavtrack_models::tracking::targets::{
    GroupSettings, GroupTargets, RecordedTargets, RogueSettings, SyntheticKind, SyntheticSettings,
    SyntheticTargets, TargetSource,
};

fn synthetic(kind: SyntheticKind, count: usize, seed: u64) -> SyntheticTargets {
    // Spread over ~40 m: start in a 40 m disc and roam within 20 m of its center.
    let s = SyntheticSettings {
        count,
        kind,
        spread_m: 40.0,
        roam_radius_m: Some(20.0),
        ..SyntheticSettings::default()
    };
    SyntheticTargets::new(s, seed).unwrap()
}

fn settings(mount: CameraMount, duration_s: f64) -> ClosedLoopSettings {
    let mut s = ClosedLoopSettings { duration_s, ..ClosedLoopSettings::default() };
    s.tracker.camera.mount = mount;
    s
}

fn scores(
    r: &ClosedLoopResult,
    s: &ClosedLoopSettings,
    from_s: f64,
    grace_s: f64,
    exclude: Vec<u32>,
) -> Scores {
    score(r, &ScoreOptions { from_s, grace_s, exclude, z_floor_m: s.tracker.reference.z_min_m })
}

fn report(name: &str, r: &ClosedLoopResult, sc: &Scores) {
    let fallbacks = r
        .tracker
        .iter()
        .filter(|o| matches!(o.status, uavtrack_models::tracking::mpc::MpcStatus::Fallback { .. }))
        .count();
    println!(
        "{name}: all-in-view {:.2} %, mean retention {:.2} %, min retention {:.2} %, mean z {:.2} m, geometric min {:.2} m, ratio {:.3}, max z {:.1} m, fallbacks {fallbacks}",
        100.0 * sc.all_in_view_frac,
        100.0 * sc.mean_retention,
        100.0 * sc.min_retention,
        sc.mean_altitude_m,
        sc.mean_min_altitude_m,
        sc.altitude_ratio,
        sc.max_altitude_m,
    );
}

#[test]
fn gimbaled_five_walkers_all_in_view_at_low_altitude() {
    let s = settings(CameraMount::Gimbaled, 120.0);
    let r = run(&s, &mut synthetic(SyntheticKind::Walk, 5, 42)).unwrap();
    let sc = scores(&r, &s, 10.0, 0.0, vec![]);
    report("gimbaled walkers", &r, &sc);
    assert!(sc.all_in_view_frac >= 0.98, "all in view {}", sc.all_in_view_frac);
    assert!(sc.altitude_ratio <= 1.35, "altitude ratio {}", sc.altitude_ratio);
}

#[test]
fn fixed_camera_five_walkers_all_in_view() {
    let s = settings(CameraMount::FIXED_NADIR, 120.0);
    let r = run(&s, &mut synthetic(SyntheticKind::Walk, 5, 42)).unwrap();
    let sc = scores(&r, &s, 10.0, 0.0, vec![]);
    report("fixed walkers", &r, &sc);
    assert!(sc.all_in_view_frac >= 0.90, "all in view {}", sc.all_in_view_frac);
    assert!(sc.altitude_ratio <= 1.5, "altitude ratio {}", sc.altitude_ratio);
}

#[test]
fn the_rigid_body_truth_plant_keeps_walkers_in_view() {
    use uavtrack_models::tracking::rigid_body::RigidBodyParams;
    for (mount, bound) in [(CameraMount::Gimbaled, 0.98), (CameraMount::FIXED_NADIR, 0.90)] {
        let lag = settings(mount, 60.0);
        let s = ClosedLoopSettings { rigid_body: Some(RigidBodyParams::default()), ..lag.clone() };
        let r = run(&s, &mut synthetic(SyntheticKind::Walk, 5, 42)).unwrap();
        let sc = scores(&r, &s, 10.0, 0.0, vec![]);
        report(&format!("rigid body, {mount:?}"), &r, &sc);
        assert!(sc.all_in_view_frac >= bound, "all in view {}", sc.all_in_view_frac);
        // The option reaches the loop: the rigid body flies differently from the lag plant.
        let l = run(&lag, &mut synthetic(SyntheticKind::Walk, 5, 42)).unwrap();
        let last = |r: &ClosedLoopResult| r.samples.last().unwrap().vehicle.pos_m;
        let d = (0..3).map(|i| (last(&r)[i] - last(&l)[i]).abs()).fold(0.0, f64::max);
        assert!(d > 1e-3, "{d}");
    }
}

#[test]
fn bikers_and_cars_are_reported() {
    // Faster targets, as groups (a bunch of cyclists, a convoy) 30 m across that
    // maneuver together: reported, with sanity bounds asserted. The paper's finding is
    // that the fixed camera degrades when the targets are as fast as the vehicle.
    for kind in [SyntheticKind::Bike, SyntheticKind::Car] {
        let mut retention = Vec::new();
        for (mount, name) in
            [(CameraMount::Gimbaled, "gimbaled"), (CameraMount::FIXED_NADIR, "fixed")]
        {
            let s = settings(mount, 60.0);
            let mut src = GroupTargets::new(GroupSettings::of(kind, 5, 30.0), 42).unwrap();
            let r = run(&s, &mut src).unwrap();
            let sc = scores(&r, &s, 10.0, 0.0, vec![]);
            report(&format!("{name} {kind:?}"), &r, &sc);
            assert!(sc.max_altitude_m <= s.tracker.reference.z_ceiling_m);
            retention.push(sc.mean_retention);
        }
        assert!(retention[0] > 0.8, "gimbaled {kind:?}: mean retention {}", retention[0]);
        assert!(
            retention[1] <= retention[0],
            "fixed better than gimbaled for {kind:?}: {retention:?}"
        );
    }
}

#[test]
fn recorded_roundabout_gimbaled_per_target_retention() {
    // Not redistributable: in ../shared/data only (skipped with the reason when absent).
    let Some(text) = uavtrack_fixtures::read_shared("targets/dut_roundabout_07_peds_cars.csv")
    else {
        return;
    };
    let mut rec = RecordedTargets::parse_csv(&text).unwrap();
    let ids = rec.auto_subset(16, 0.0);
    assert_eq!(ids.len(), 16);
    rec.select_ids(&ids).unwrap();
    let (t0, t1) = rec.time_span().unwrap();
    assert!(t0 <= 0.0 + 1e-9);
    let s = settings(CameraMount::Gimbaled, (t1 - 0.5).floor());
    let r = run(&s, &mut rec).unwrap();
    let sc = scores(&r, &s, 0.0, 2.0, vec![]);
    report("roundabout 16 targets", &r, &sc);
    for (id, ret) in &sc.retention {
        println!("  target {id}: retention {:.3}", ret);
    }
    assert!(sc.min_retention >= 0.95, "per-target retention {:?}", sc.retention);
    assert!(sc.max_altitude_m <= s.tracker.reference.z_ceiling_m);
}

#[test]
fn rogue_target_is_rejected_and_the_rest_stay_in_view() {
    let mut s = settings(CameraMount::Gimbaled, 90.0);
    s.tracker.reference.z_ceiling_m = 70.0;
    let rogue = RogueSettings { index: 2, start_s: 15.0, speed_m_s: 5.0, heading_rad: 1.0 };
    let ts = SyntheticSettings {
        count: 5,
        rogue: Some(rogue),
        roam_radius_m: Some(20.0),
        ..SyntheticSettings::default()
    };
    let mut src = SyntheticTargets::new(ts, 42).unwrap();
    let rogue_id = src.ids()[2];
    let r = run(&s, &mut src).unwrap();
    let rejected_at = r
        .tracker
        .iter()
        .flat_map(|o| o.events.iter())
        .find_map(|e| match e {
            RejectionEvent::Rejected { id, t_s, .. } if *id == rogue_id => Some(*t_s),
            _ => None,
        })
        .expect("the rogue target is rejected");
    println!("rogue rejected at {rejected_at:.1} s");
    assert!(rejected_at > 15.0);
    // Nobody else is ever rejected.
    for o in &r.tracker {
        for e in &o.events {
            if let RejectionEvent::Rejected { id, .. } = e {
                assert_eq!(*id, rogue_id, "a well-behaved target was rejected at {}", o.t_s);
            }
        }
    }
    let sc = scores(&r, &s, 10.0, 0.0, vec![rogue_id]);
    report("rogue (others)", &r, &sc);
    assert!(sc.all_in_view_frac >= 0.95, "others all in view {}", sc.all_in_view_frac);
    assert!(
        sc.max_altitude_m <= s.tracker.reference.z_ceiling_m + 2.0,
        "max z {}",
        sc.max_altitude_m
    );
}

#[test]
fn same_seed_bit_identical_trajectories() {
    let s = settings(CameraMount::FIXED_NADIR, 15.0);
    let a = run(&s, &mut synthetic(SyntheticKind::Mixed, 4, 3)).unwrap();
    let b = run(&s, &mut synthetic(SyntheticKind::Mixed, 4, 3)).unwrap();
    assert_eq!(a.samples.len(), b.samples.len());
    for (x, y) in a.samples.iter().zip(&b.samples) {
        // Bit-identical: compare the IEEE bit patterns (so NaN would also have to match).
        let bits = |v: &uavtrack_models::tracking::plant::PlantState| {
            [v.pos_m, v.vel_m_s, [v.roll_rad, v.pitch_rad, v.thrust]]
                .concat()
                .iter()
                .map(|f| f.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&x.vehicle), bits(&y.vehicle), "t = {}", x.t_s);
    }
    assert_eq!(a.tracker, b.tracker);
    // A different particle seed changes the trajectory.
    let mut s2 = s.clone();
    s2.tracker.seed += 1;
    let c = run(&s2, &mut synthetic(SyntheticKind::Mixed, 4, 3)).unwrap();
    assert_ne!(a.samples.last().unwrap().vehicle, c.samples.last().unwrap().vehicle);
}

#[test]
fn wind_observer_finds_a_steady_wind_and_removes_the_offset() {
    // Constant wind, no gusts, one static target: the estimate converges to the true
    // wind (5 % tolerance: the linear model's drag at hover thrust) and the vehicle
    // holds over the target (≤ 0.3 m); with the observer off it is blown off station.
    let csv = "t_s,target_id,x_m,y_m,kind\n0,1,5,5,walk\n100,1,5,5,walk\n";
    let mut errors = Vec::new();
    for gain in [0.3, 0.0] {
        let mut s = settings(CameraMount::Gimbaled, 60.0);
        s.wind = WindSettings { mean_m_s: [4.0, -3.0, 0.0], gust_sigma_m_s: 0.0, gust_tau_s: 1.0 };
        s.tracker.wind_observer_gain = gain;
        let r = run(&s, &mut RecordedTargets::parse_csv(csv).unwrap()).unwrap();
        let last = r.tracker.last().unwrap();
        if gain > 0.0 {
            let w = last.wind_estimate_m_s;
            assert!((w[0] - 4.0).abs() < 0.2 && (w[1] + 3.0).abs() < 0.15, "estimate {w:?}");
        }
        let p = r.samples.last().unwrap().vehicle.pos_m;
        errors.push((p[0] - 5.0).hypot(p[1] - 5.0));
    }
    println!("station-keeping error with / without the wind observer: {errors:?} m");
    assert!(errors[0] < 0.3, "{errors:?}");
    assert!(errors[1] > 1.0, "{errors:?}");
}
