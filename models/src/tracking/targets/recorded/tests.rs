//! Tests of the recorded-targets CSV parser and replay.

use super::*;

/// A recording that may be redistributed, committed in `fixtures/targets/`.
fn fixture(name: &str) -> String {
    uavtrack_fixtures::read(&format!("targets/{name}"))
}

/// A recording of `../shared/data/targets/` (not redistributable): `None` when that
/// folder is absent, and the test returns (skipped, with the reason printed).
#[track_caller]
fn shared(name: &str) -> Option<String> {
    uavtrack_fixtures::read_shared(&format!("targets/{name}"))
}

fn truth(rec: &mut RecordedTargets, t: f64) -> Vec<TargetTruth> {
    let mut out = Vec::new();
    rec.truth_at(t, &mut out);
    out
}

#[test]
fn dut_roundabout_matches_its_readme() {
    // README: 47 pedestrians + 4 cars (ids 1000–1003), up to 24 at once, mean 18.3,
    // 25.9 s at dt = 0.125 s (≈ 8 Hz).
    let Some(text) = shared("dut_roundabout_07_peds_cars.csv") else { return };
    let mut rec = RecordedTargets::parse_csv(&text).unwrap();
    let ids = rec.all_ids();
    assert_eq!(ids.len(), 51);
    let cars: Vec<u32> =
        ids.iter().copied().filter(|&i| rec.kind(i) == Some(TargetKind::Car)).collect();
    assert_eq!(cars, [1000, 1001, 1002, 1003]);
    assert_eq!(ids.iter().filter(|&&i| rec.kind(i) == Some(TargetKind::Walk)).count(), 47);
    let (t0, t1) = rec.time_span().unwrap();
    assert_eq!(t0, 0.0);
    assert!((t1 - 25.9).abs() < 0.05, "end {t1}");
    // Median interval 0.125 s → default max gap 0.3125 s (tolerance 1e-9 s).
    assert!((rec.max_gap_s() - 0.3125).abs() < 1e-9);
    // Count valid targets at every sample time of the file.
    let mut times: Vec<f64> =
        text.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    times.dedup();
    let counts: Vec<usize> =
        times.iter().map(|&t| truth(&mut rec, t).iter().filter(|x| x.valid).count()).collect();
    assert_eq!(counts.iter().max(), Some(&24));
    let mean = counts.iter().sum::<usize>() as f64 / counts.len() as f64;
    assert!((mean - 18.3).abs() < 0.05, "mean {mean}");
    // Units are meters: walkers below 4 m/s, cars below 10 m/s everywhere.
    for k in 0..=259 {
        for x in truth(&mut rec, k as f64 * 0.1).iter().filter(|x| x.valid) {
            let speed = x.vel_m_s[0].hypot(x.vel_m_s[1]);
            let cap = if x.kind == TargetKind::Car { 10.0 } else { 4.0 };
            assert!(speed < cap, "{} at {k}: {speed} m/s", x.id);
        }
    }
}

#[test]
fn dut_auto_subset_picks_the_longest_present() {
    let Some(text) = shared("dut_roundabout_07_peds_cars.csv") else { return };
    let rec = RecordedTargets::parse_csv(&text).unwrap();
    let sub = rec.auto_subset(8, 0.0);
    assert_eq!(sub.len(), 8);
    assert!(sub.windows(2).all(|w| w[0] < w[1]));
    let worst_in = sub.iter().map(|&i| rec.presence_s(i, 0.0)).fold(f64::MAX, f64::min);
    for id in rec.all_ids().into_iter().filter(|i| !sub.contains(i)) {
        assert!(rec.presence_s(id, 0.0) <= worst_in);
    }
    assert_eq!(sub, rec.auto_subset(8, 0.0));
    // From 20 s on only targets still present then count.
    let late = rec.auto_subset(100, 20.0);
    assert!(late.len() <= 24 && !late.is_empty());
    let mut r2 = rec.clone();
    let mut out = Vec::new();
    r2.select_ids(&late).unwrap();
    r2.truth_at(20.5, &mut out);
    assert!(out.iter().filter(|x| x.valid).count() >= out.len() / 2);
}

#[test]
fn gps_walk_has_its_nine_long_gaps() {
    // README: one target, 19 min (last fix 1139 s), 1 Hz typical, 9 gaps of
    // 20–204 s. Default max gap 2.5 × 1 s; with 19.5 s exactly the 9 long gaps are
    // invalid stretches.
    let Some(text) = shared("gps_walk_geolife010.csv") else { return };
    let mut rec = RecordedTargets::parse_csv(&text).unwrap();
    assert_eq!(rec.ids(), &[1]);
    assert_eq!(rec.kind(1), Some(TargetKind::Walk));
    assert_eq!(rec.time_span(), Some((0.0, 1139.0)));
    assert!((rec.max_gap_s() - 2.5).abs() < 1e-12);
    rec.set_max_gap_s(19.5).unwrap();
    let mut stretches = 0;
    let mut was_valid = true;
    for k in 0..=2278 {
        let v = truth(&mut rec, k as f64 * 0.5)[0].valid;
        if was_valid && !v {
            stretches += 1;
        }
        was_valid = v;
    }
    assert_eq!(stretches, 9);
    assert!(!truth(&mut rec, 1139.5)[0].valid);
    assert!(truth(&mut rec, 1139.0)[0].valid);
    assert!(rec.set_max_gap_s(-1.0).is_err());
}

fn check_one_gps_track(name: &str, text: &str, kind: TargetKind) {
    let rec = RecordedTargets::parse_csv(text).unwrap();
    assert_eq!(rec.all_ids(), [1], "{name}");
    assert_eq!(rec.kind(1), Some(kind));
    assert_eq!(rec.sample_count(1), Some(text.lines().count() - 1), "{name}");
}

#[test]
fn gps_car_and_bike_parse() {
    for (name, kind) in [
        ("gps_car_bus304_limerick.csv", TargetKind::Car),
        ("gps_bike_fit_edge810.csv", TargetKind::Bike),
    ] {
        check_one_gps_track(name, &fixture(name), kind);
    }
}

#[test]
fn geolife_car_and_bike_parse() {
    for (name, kind) in [
        ("gps_car_geolife010_taxi.csv", TargetKind::Car),
        ("gps_bike_geolife020.csv", TargetKind::Bike),
    ] {
        let Some(text) = shared(name) else { return };
        check_one_gps_track(name, &text, kind);
    }
}

#[test]
fn interpolation_is_exact_on_linear_motion() {
    // Target 3: x = 1 + 2t, y = 3 − 0.5t at irregular times; target 5 only on
    // [0.5, 1.5]. Tolerance 1e-12 m, 1e-12 m/s.
    let mut text = String::from("t_s,target_id,x_m,y_m,kind\n");
    for t in [0.0, 0.4, 0.5, 1.0, 1.1, 1.5, 2.0] {
        text += &format!("{t},3,{},{},car\n", 1.0 + 2.0 * t, 3.0 - 0.5 * t);
        if (0.5..=1.5).contains(&t) {
            text += &format!("{t},5,{},0,walk\n", -t);
        }
    }
    let mut rec = RecordedTargets::parse_csv(&text).unwrap();
    assert_eq!(rec.ids(), &[3, 5]);
    for t in [0.0, 0.1, 0.4, 0.77, 1.05, 1.9999, 2.0] {
        let x = truth(&mut rec, t)[0];
        assert!(x.valid);
        assert!((x.pos_m[0] - (1.0 + 2.0 * t)).abs() < 1e-12);
        assert!((x.pos_m[1] - (3.0 - 0.5 * t)).abs() < 1e-12);
        assert!((x.vel_m_s[0] - 2.0).abs() < 1e-12 && (x.vel_m_s[1] + 0.5).abs() < 1e-12);
    }
    for (t, valid) in
        [(-0.1, false), (0.49, false), (0.5, true), (1.2, true), (1.5, true), (1.51, false)]
    {
        let x = truth(&mut rec, t)[1];
        assert_eq!(x.valid, valid, "t = {t}");
        if valid {
            assert!((x.pos_m[0] + t).abs() < 1e-12 && (x.vel_m_s[0] + 1.0).abs() < 1e-12);
        } else {
            assert_eq!((x.pos_m, x.vel_m_s), ([0.0; 2], [0.0; 2]));
        }
    }
    assert!(!truth(&mut rec, 2.01)[0].valid);
    // Selection reorders the slots.
    rec.select_ids(&[5, 3]).unwrap();
    assert_eq!(rec.ids(), &[5, 3]);
    assert_eq!(truth(&mut rec, 1.0)[0].id, 5);
    assert_eq!(rec.time_span(), Some((0.0, 2.0)));
    assert_eq!(rec.select_ids(&[3, 4]), Err(TargetsError::UnknownId(4)));
    assert_eq!(rec.select_ids(&[3, 3]), Err(TargetsError::DuplicateId(3)));
    assert_eq!(rec.ids(), &[5, 3]);
    rec.select_ids(&[]).unwrap();
    assert_eq!(rec.time_span(), None);
    rec.select_all();
    assert_eq!(rec.ids(), &[3, 5]);
}

#[test]
fn gaps_longer_than_the_limit_are_not_interpolated() {
    // Samples at 0, 1, 2, 10, 11 (x = t): median interval 1 s → max gap 2.5 s, so
    // (2, 10) is a gap. Its border samples stay valid with the neighbor segment's
    // velocity (1 m/s) and the exact position.
    let text = "target_id,t_s,kind,x_m,y_m,extra\n\
                7,0,bike,0,0,a\n7,1,bike,1,0,b\n7,2,bike,2,0,c\n\n7,10,bike,10,0,d\n7,11,bike,11,0,e\n";
    let mut rec = RecordedTargets::parse_csv(text).unwrap();
    assert!((rec.max_gap_s() - 2.5).abs() < 1e-12);
    let at = |rec: &mut RecordedTargets, t| truth(rec, t)[0];
    assert!(!at(&mut rec, 5.0).valid);
    let x = at(&mut rec, 2.0);
    assert!(x.valid && x.pos_m == [2.0, 0.0] && x.vel_m_s == [1.0, 0.0]);
    let x = at(&mut rec, 10.0);
    assert!(x.valid && x.pos_m == [10.0, 0.0] && x.vel_m_s == [1.0, 0.0]);
    assert!((rec.presence_s(7, 0.0) - 3.0).abs() < 1e-12);
    rec.set_max_gap_s(8.0).unwrap();
    let x = at(&mut rec, 5.0);
    assert!(x.valid && (x.pos_m[0] - 5.0).abs() < 1e-12);
    assert!((rec.presence_s(7, 0.0) - 11.0).abs() < 1e-12);
    assert!((rec.presence_s(7, 10.5) - 0.5).abs() < 1e-12);
}

#[test]
fn broken_csv_errors_name_line_and_column() {
    let h = "t_s,target_id,x_m,y_m,kind\n";
    let err = |body: &str| RecordedTargets::parse_csv(&format!("{h}{body}")).unwrap_err();
    let e = err("0,1,0,0,walk\n0.5,1,abc,0,walk\n");
    assert_eq!(
        e,
        TargetsError::BadValue {
            line: 3,
            column: 3,
            name: "x_m",
            value: "abc".into(),
            reason: "not a number"
        }
    );
    assert_eq!(e.to_string(), "line 3, column 3 (`x_m`): not a number: `abc`");
    let e = err("0,1,0,0,walk\n0.5,1,0,0,truck\n");
    assert!(e.to_string().starts_with("line 3, column 5 (`kind`): unknown kind"), "{e}");
    let e = err("1,1,0,0,walk\n0.5,2,0,0,walk\n");
    assert_eq!(e, TargetsError::Unsorted { line: 3, column: 1, t_s: 0.5, previous_s: 1.0 });
    assert!(e.to_string().starts_with("line 3, column 1 (`t_s`)"), "{e}");
    let e = err("0,1,0,0,walk\n1,1,0\n");
    assert_eq!(e, TargetsError::MissingField { line: 3, column: 4, name: "y_m" });
    assert_eq!(e.to_string(), "line 3, column 4 (`y_m`): missing value");
    let e = err("0,-1,0,0,walk\n");
    assert!(e.to_string().starts_with("line 2, column 2 (`target_id`)"), "{e}");
    let e = err("0,1,0,inf,walk\n");
    assert!(e.to_string().starts_with("line 2, column 4 (`y_m`): not a finite number"), "{e}");
    let e = err("0,1,0,0,walk\n0,1,1,0,walk\n");
    assert_eq!(e, TargetsError::DuplicateSample { line: 3, column: 2, id: 1, t_s: 0.0 });
    let e = err("0,1,0,0,walk\n1,1,1,0,car\n");
    assert!(
        e.to_string().contains("line 3, column 5 (`kind`): target 1 changes kind from walk to car")
    );
    assert_eq!(err(""), TargetsError::Empty);
    assert_eq!(RecordedTargets::parse_csv(""), Err(TargetsError::Empty));
    // Header problems: line 1 (or the first non-blank line).
    let e = RecordedTargets::parse_csv("t_s,target_id,x_m,kind\n0,1,0,walk\n").unwrap_err();
    assert_eq!(e, TargetsError::MissingColumn { line: 1, column: "y_m" });
    assert!(e.to_string().starts_with("line 1: the header has no column `y_m`"));
    let e = RecordedTargets::parse_csv("\n0,1,0,0,walk\n").unwrap_err();
    assert_eq!(e, TargetsError::MissingColumn { line: 2, column: "t_s" });
    let e = RecordedTargets::parse_csv("t_s,target_id,x_m,y_m,kind,x_m\n").unwrap_err();
    assert_eq!(e, TargetsError::DuplicateColumn { line: 1, column: 6, name: "x_m" });
    // Windows line ends and spaces are accepted.
    let rec =
        RecordedTargets::parse_csv("t_s, target_id,x_m,y_m,kind\r\n0, 4 ,1.5,2,other\r\n").unwrap();
    assert_eq!(rec.kind(4), Some(TargetKind::Other));
}

#[test]
fn pushing_lines_is_parsing_the_text() {
    let text = fixture("gps_car_bus304_limerick.csv");
    let whole = RecordedTargets::parse_csv(&text).unwrap();
    let mut p = CsvParser::new();
    for line in text.lines() {
        p.push_line(line).unwrap();
    }
    assert_eq!(p.line_number(), text.lines().count());
    assert_eq!(p.finish().unwrap(), whole);
    // Errors carry the same line numbers line by line.
    let mut p = CsvParser::new();
    for line in ["", "t_s,target_id,x_m,y_m,kind", "0,1,0,0,walk", "", "0.5,1,abc,0,walk"] {
        if let Err(e) = p.push_line(line) {
            assert_eq!(e.to_string(), "line 5, column 3 (`x_m`): not a number: `abc`");
            return;
        }
    }
    panic!("no error");
}

#[test]
fn distinct_ids_are_limited() {
    let mut p = CsvParser::with_max_targets(3);
    p.push_line("t_s,target_id,x_m,y_m,kind").unwrap();
    for (k, id) in [5, 7, 5, 9, 7].iter().enumerate() {
        p.push_line(&format!("{k},{id},0,0,walk")).unwrap();
    }
    let e = p.push_line("9,11,0,0,walk").unwrap_err();
    assert_eq!(e, TargetsError::TooManyTargets { line: 7, id: 11, max: 3 });
    assert_eq!(
        e.to_string(),
        "line 7: target id 11 is one more than the limit of 3 distinct target ids"
    );
    // The default: 100,000 distinct ids, each new id found in O(log n).
    let mut p = CsvParser::new();
    p.push_line("t_s,target_id,x_m,y_m,kind").unwrap();
    for id in 0..CsvParser::DEFAULT_MAX_TARGETS {
        p.push_line(&format!("0,{id},0,0,car")).unwrap();
    }
    assert!(matches!(
        p.push_line("0,4000000000,0,0,car"),
        Err(TargetsError::TooManyTargets { max: 100_000, .. })
    ));
}

#[test]
fn tracks_rebuild_the_recording() {
    // Six targets of mixed kinds, sampled at different times, rows interleaved by time.
    let mut text = String::from("t_s,target_id,x_m,y_m,kind\n");
    for k in 0..8 {
        for id in [3_u32, 7, 8, 12, 20, 41] {
            let kind = ["walk", "bike", "car"][id as usize % 3];
            let t = f64::from(k) * 0.5 + f64::from(id) * 0.01;
            text += &format!("{t},{id},{},{},{kind}\n", 1.5 * t + f64::from(id), -0.25 * t);
        }
    }
    let rec = RecordedTargets::parse_csv(&text).unwrap();
    let tracks: Vec<_> =
        rec.tracks().map(|t| (t.id, t.kind, t.t_s.to_vec(), t.pos_m.to_vec())).collect();
    assert_eq!(tracks.len(), 6);
    assert!(tracks.iter().all(|t| t.2.len() == 8));
    let again = RecordedTargets::from_tracks(tracks.clone()).unwrap();
    assert_eq!(again, rec);
    assert_eq!(again.max_gap_s().to_bits(), rec.max_gap_s().to_bits());
    let bad = |f: &dyn Fn(&mut Vec<OwnedTrack>)| {
        let mut t = tracks.clone();
        f(&mut t);
        RecordedTargets::from_tracks(t).unwrap_err().to_string()
    };
    assert!(bad(&|t| t.swap(0, 1)).contains("strictly increasing"));
    assert!(bad(&|t| t[3].2.clear()).contains("no samples"));
    assert!(
        bad(&|t| {
            t[3].2.pop();
        })
        .contains("different numbers")
    );
    assert!(bad(&|t| t[3].2[1] = t[3].2[0]).contains("sample times"));
    assert!(bad(&|t| t[3].2[0] = f64::NAN).contains("sample times"));
    assert!(bad(&|t| t[3].3[0][1] = f64::INFINITY).contains("position"));
    assert_eq!(RecordedTargets::from_tracks(Vec::new()), Err(TargetsError::Empty));
}

proptest::proptest! {
    #[test]
    fn replay_is_the_piecewise_linear_interpolant(
        steps in proptest::collection::vec((0.05..1.0f64, -5.0..5.0f64, -5.0..5.0f64), 2..20),
        f in 0.0..1.0f64,
    ) {
        // Samples (t_k, x_k, y_k) with increasing t; at t = t_k + f (t_{k+1} − t_k)
        // the replay is x_k + f (x_{k+1} − x_k) to 1e-9 m (the CSV text carries the
        // values through `{}` formatting, which round-trips f64 exactly), with the
        // segment's velocity. max_gap is set above every interval.
        let mut t = 0.0;
        let mut samples = Vec::new();
        for (dt, x, y) in &steps {
            samples.push((t, *x, *y));
            t += dt;
        }
        let mut text = String::from("t_s,target_id,x_m,y_m,kind\n");
        for (t, x, y) in &samples {
            text += &format!("{t},1,{x},{y},walk\n");
        }
        let mut rec = RecordedTargets::parse_csv(&text).unwrap();
        rec.set_max_gap_s(2.0).unwrap();
        for w in samples.windows(2) {
            let ((t0, x0, y0), (t1, x1, y1)) = (w[0], w[1]);
            let tq = t0 + f * (t1 - t0);
            let x = truth(&mut rec, tq)[0];
            proptest::prop_assert!(x.valid);
            let g = (tq - t0) / (t1 - t0);
            proptest::prop_assert!((x.pos_m[0] - (x0 + g * (x1 - x0))).abs() < 1e-9);
            proptest::prop_assert!((x.pos_m[1] - (y0 + g * (y1 - y0))).abs() < 1e-9);
            proptest::prop_assert!((x.vel_m_s[0] - (x1 - x0) / (t1 - t0)).abs() < 1e-9);
        }
    }
}

/// A valid CSV of `rows` samples of targets 1..=3, sorted by time.
fn valid_csv(rows: usize) -> Vec<String> {
    let mut v = vec!["t_s,target_id,x_m,y_m,kind".to_string()];
    for k in 0..rows {
        let kind = ["walk", "bike", "car"][k % 3];
        v.push(format!(
            "{},{},{},{},{kind}",
            0.1 * k as f64,
            1 + k % 3,
            k as f64 * 0.5,
            -(k as f64)
        ));
    }
    v
}

proptest::proptest! {
    /// Malformed target CSVs (issue 17): unsorted times, duplicate rows, NaN and infinite
    /// values, text where a number belongs, empty fields, missing columns, unknown kinds,
    /// garbage bytes. The parser never panics; a refusal names a line that exists, and the
    /// refusals the format demands happen, at the line of the damage.
    #[test]
    fn malformed_csvs_are_refused_by_line_never_with_a_panic(
        rows in 2usize..30,
        what in 0usize..9,
        at in 0usize..1000,
        col in 0usize..5,
        junk in proptest::collection::vec(proptest::num::u8::ANY, 0..12),
    ) {
        let mut lines = valid_csv(rows);
        let row = 1 + at % rows; // a data line (1-based line number row + 1)
        let mut fields: Vec<String> = lines[row].split(',').map(str::to_string).collect();
        // (must the file be refused, at which 1-based line)
        let expect: Option<usize> = match what {
            0 => {
                // Unsorted: this row's time earlier than the one before.
                if row >= 2 {
                    fields[0] = "-5".into();
                    Some(row + 1)
                } else {
                    None
                }
            }
            1 => {
                lines.insert(row + 1, lines[row].clone()); // a duplicate row
                None
            }
            2 => {
                fields[[0, 2, 3][col % 3]] = ["NaN", "inf", "-inf", "1e999"][at % 4].into();
                Some(row + 1)
            }
            3 => {
                fields[col % 4] = ["abc", "", "1.2.3", "0x10"][at % 4].into();
                Some(row + 1)
            }
            4 => {
                fields.truncate(col % 4 + 1); // fewer fields than columns
                Some(row + 1)
            }
            5 => {
                // A required column missing from the header.
                let mut h: Vec<&str> = lines[0].split(',').collect();
                h.remove(col % 4);
                lines[0] = h.join(",");
                Some(1)
            }
            6 => {
                fields[4] = "spaceship".into();
                None // an unknown kind may be taken as `other`: no panic is what counts
            }
            7 => {
                fields[1] = ["-1", "4294967296", "1.5"][at % 3].into();
                Some(row + 1)
            }
            _ => {
                fields[col % 5] = String::from_utf8_lossy(&junk).into_owned();
                None
            }
        };
        if what != 1 && what != 5 {
            lines[row] = fields.join(",");
        }
        let text = lines.join("\n");
        let n_lines = text.lines().count();
        match RecordedTargets::parse_csv(&text) {
            Ok(_) => proptest::prop_assert!(expect.is_none(), "accepted {what}:\n{text}"),
            Err(e) => {
                let msg = e.to_string();
                let line: usize = msg
                    .strip_prefix("line ")
                    .and_then(|r| r.split(|c: char| !c.is_ascii_digit()).next())
                    .and_then(|d| d.parse().ok())
                    .unwrap_or(0);
                proptest::prop_assert!((1..=n_lines).contains(&line), "{msg}");
                if let Some(l) = expect {
                    proptest::prop_assert_eq!(line, l, "{}", msg);
                }
            }
        }
    }
}
