//! `fmu-check` end to end on Reference FMUs of `fixtures/fmus/reference-fmus` (the pytest
//! suite in `tests/check` compares it with fmpy; this is the Rust-only smoke test).

use std::process::Command;

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fmu-check")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into_owned())
}

fn reports(json: &str) -> Vec<uavtrack_fmu_check::FmuReport> {
    serde_json::from_str(json).unwrap()
}

#[test]
fn dahlquist_passes_in_both_versions_with_a_json_and_junit_report() {
    let out = tempfile::tempdir().unwrap();
    let junit = out.path().join("r.xml");
    let f2 = uavtrack_fixtures::path("fmus/reference-fmus/fmi2/Dahlquist.fmu");
    let f3 = uavtrack_fixtures::path("fmus/reference-fmus/fmi3/Dahlquist.fmu");
    let (rc, json) = run(&[
        "--json",
        "--junit",
        junit.to_str().unwrap(),
        "--out",
        out.path().to_str().unwrap(),
        f2.to_str().unwrap(),
        f3.to_str().unwrap(),
    ]);
    assert_eq!(rc, 0, "{json}");
    let r = reports(&json);
    assert_eq!(r.len(), 2);
    for fmu in &r {
        assert!(!fmu.failed(), "{fmu:?}");
        let ids: Vec<&str> = fmu.checks.iter().map(|c| c.id.as_str()).collect();
        for id in [
            "static.archive",
            "binary.cosimulation",
            "binary.modelexchange",
            "dynamic.run-cs",
            "dynamic.run-me",
            "dynamic.state",
        ] {
            assert!(ids.contains(&id), "{id} missing in {ids:?}");
        }
    }
    assert_eq!(r[0].fmi_version.as_deref(), Some("2.0"));
    assert_eq!(r[1].fmi_version.as_deref(), Some("3.0"));
    let csv = std::fs::read_to_string(out.path().join("Dahlquist.fmi3.cs.csv")).unwrap();
    assert!(csv.starts_with("time,x\n0.0,1.0\n"), "{csv}");
    assert_eq!(csv.lines().count(), 102);
    let xml = std::fs::read_to_string(&junit).unwrap();
    assert!(xml.contains(r#"failures="0""#) && xml.matches("<testsuite ").count() == 2);
}

#[test]
fn usage_errors_exit_2_and_only_selects_a_group() {
    assert_eq!(run(&[]).0, 2);
    assert_eq!(run(&["--only", "everything", "x.fmu"]).0, 2);
    let f = uavtrack_fixtures::path("fmus/reference-fmus/fmi3/Stair.fmu");
    let (rc, json) = run(&["--only", "static", "--json", f.to_str().unwrap()]);
    assert_eq!(rc, 0);
    assert!(reports(&json)[0].checks.iter().all(|c| c.id.starts_with("static.")));
}

#[test]
fn a_file_that_is_no_fmu_fails_and_the_report_finishes() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("not.fmu");
    std::fs::write(&p, "hello").unwrap();
    let (rc, text) = run(&[p.to_str().unwrap()]);
    assert_eq!(rc, 1);
    assert!(text.contains("FAIL static.archive") && text.contains("not a zip archive"), "{text}");
    assert!(text.contains("=> FAIL"), "{text}");
}
