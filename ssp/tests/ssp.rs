//! The SSP writer and reader on the project's tracking loop through the real archives of
//! `target/fmu` (`cargo xtask fmu --test-hooks` first): the export is deterministic, reads
//! back into a scenario that runs the same snapshots as the original (both stepping
//! orders, both FMI versions), and every malformed or unsupported archive is refused with a
//! message naming the element.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use uavtrack_master::csv::CollectSink;
use uavtrack_master::{RunInfo, Scenario, SimOptions, Simulation, Snapshot, Stepping};
use uavtrack_ssp::{ReadOptions, SSD_NAME, SspError, export, open};

mod common;
use common::{CompressionMethod::Deflated, entries, zip_of};

fn fmu_dir() -> PathBuf {
    let d = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu"));
    for v in ["fmi3", "fmi2"] {
        for id in ["multirotor", "targets", "tracker"] {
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

fn tracking(sets: &[&str]) -> Scenario {
    let mut s = uavtrack_scenarios::load("tracking-gimbaled").unwrap();
    s.apply_sets(sets).unwrap();
    s
}

fn run(s: &Scenario) -> (RunInfo, Vec<Snapshot>) {
    let mut sink = CollectSink::default();
    Simulation::new(s, &opts()).unwrap().run(&mut sink, &mut |_| {}).unwrap();
    (sink.info.unwrap(), sink.snapshots)
}

fn write_tmp(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// The exported archive with its `.ssd` text changed by `f`.
fn with_ssd(bytes: &[u8], f: impl Fn(&str) -> String) -> Vec<u8> {
    let mut e = entries(bytes);
    let text = String::from_utf8(e[0].1.clone()).unwrap();
    assert_eq!(e[0].0, SSD_NAME);
    let changed = f(&text);
    assert_ne!(changed, text, "the mutation must change the .ssd");
    e[0].1 = changed.into_bytes();
    zip_of(&e, Deflated)
}

fn open_err(dir: &Path, name: &str, bytes: &[u8]) -> String {
    let p = write_tmp(dir, name, bytes);
    match open(&p, &ReadOptions::default()) {
        Ok(_) => panic!("{name}: accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn export_is_deterministic_and_round_trips_both_orders_and_versions() {
    let tmp = tempfile::tempdir().unwrap();
    for (fmi, stepping) in [("3", "gauss-seidel"), ("2", "jacobi")] {
        let s = tracking(&[
            "duration_s=1",
            &format!("fmi_version={fmi}"),
            &format!("stepping={stepping}"),
            "tracker.mpc_weight_scale=2",
        ]);
        let a = export(&s, &opts(), "test").unwrap();
        let b = export(&s, &opts(), "test").unwrap();
        assert!(a == b, "two exports of the same scenario differ");
        let p = write_tmp(tmp.path(), &format!("tg{fmi}.ssp"), &a);
        let sys = open(&p, &ReadOptions::default()).unwrap();
        assert!(sys.has_step && sys.has_kind);
        let r = &sys.scenario;
        assert_eq!(
            (r.name.as_str(), r.kind.as_str(), r.seed),
            ("tracking-gimbaled", "tracking", 42)
        );
        assert_eq!(r.stepping, Stepping::parse(stepping).unwrap());
        assert_eq!(r.fmi_version.major().to_string(), fmi);
        let names: Vec<&str> = r.instances.iter().map(|i| i.name.as_str()).collect();
        assert_eq!(
            names,
            ["tracker", "vehicle", "targets", "wind"],
            "the component order is the stepping order"
        );
        // The scaled MPC weights and the derived seeds became plain parameters.
        assert!(r.scales.is_empty());
        assert!(
            r.instances[0].parameters.contains_key("q_xy")
                && r.instances[0].parameters.contains_key("seed")
        );
        // The wind comes from the wind FMU (its parameters carried), not constant inputs.
        assert!(r.instances[1].inputs.is_empty(), "the vehicle's wind is connected");
        assert!(r.instances[3].parameters.contains_key("turbulence"));
        // 12 scalar connections, 7 of the wind loop and 5 per-slot connections over 16 slots.
        assert_eq!(r.connections.len(), 12 + 7 + 5 * 16);
        let (info_a, snaps_a) = run(&s);
        let (info_b, snaps_b) = run(r);
        assert_eq!(snaps_a.len(), 101);
        assert!(
            snaps_a == snaps_b,
            "FMI {fmi}, {stepping}: the SSP run differs from the scenario's"
        );
        for (fa, fb) in info_a.fmus.iter().zip(&info_b.fmus) {
            assert_eq!(
                fa.parameters, fb.parameters,
                "{}: parameters after initialization",
                fa.instance
            );
            assert_eq!(fa.inputs, fb.inputs, "{}: input sources", fa.instance);
            assert_eq!(Path::new(&fa.path).file_name(), Path::new(&fb.path).file_name());
        }
    }
}

#[test]
fn jacobi_is_not_gauss_seidel() {
    // The option changes the run (else the Ecos comparison of tests/ssp could not fail).
    let gs = run(&tracking(&["duration_s=1"])).1;
    let j = run(&tracking(&["duration_s=1", "stepping=jacobi"])).1;
    assert_eq!(gs[0], j[0], "same state at t = 0");
    assert_ne!(
        gs[1].get("vehicle", "x_m"),
        j[1].get("vehicle", "x_m"),
        "the command reaches the vehicle one step later"
    );
}

#[test]
fn malformed_and_unsupported_archives_name_the_element() {
    let tmp = tempfile::tempdir().unwrap();
    let good = export(&tracking(&["duration_s=1"]), &opts(), "test").unwrap();
    let conn = r#"<ssd:Connection startElement="vehicle" startConnector="x_m" endElement="tracker" endConnector="x_m"/>"#;
    assert!(String::from_utf8_lossy(&entries(&good)[0].1).contains(conn));
    let cases: Vec<(&str, Vec<u8>, &[&str])> = vec![
        (
            "bad-xml",
            with_ssd(&good, |t| t.replacen("</ssd:System>", "", 1)),
            &["not well-formed XML"],
        ),
        (
            "unknown-connector",
            with_ssd(&good, |t| {
                t.replace(conn, &conn.replace(r#"endConnector="x_m""#, r#"endConnector="nope""#))
            }),
            &[
                "<Connection startConnector=\"x_m\">",
                "unknown connector: `nope` is not a connector of component `tracker`",
            ],
        ),
        (
            "unknown-component",
            with_ssd(&good, |t| {
                t.replace(conn, &conn.replace(r#"endElement="tracker""#, r#"endElement="ghost""#))
            }),
            &["unknown component `ghost`"],
        ),
        (
            "type-mismatch",
            with_ssd(&good, |t| {
                t.replacen(
                    r#"<ssd:Connector name="buffer_m" kind="parameter">
            <ssc:Real unit="m"/>"#,
                    r#"<ssd:Connector name="buffer_m" kind="parameter">
            <ssc:Integer/>"#,
                    1,
                )
            }),
            &[
                "<Connector name=\"buffer_m\">",
                "type mismatch: the connector is Int32 but the FMU variable is Float64",
            ],
        ),
        (
            "binding-type",
            with_ssd(&good, |t| {
                t.replacen(r#"<ssv:Real value="4.0"/>"#, r#"<ssv:String value="four"/>"#, 1)
            }),
            &["<String> (line", "type mismatch: `tracker.buffer_m` is Float64"],
        ),
        (
            "binding-unknown",
            with_ssd(&good, |t| {
                t.replacen(
                    r#"<ssv:Parameter name="buffer_m">"#,
                    r#"<ssv:Parameter name="buffer_mm">"#,
                    1,
                )
            }),
            &["`buffer_mm` is no variable of the FMU of `tracker`"],
        ),
        (
            "missing-fmu",
            {
                let e: Vec<_> = entries(&good)
                    .into_iter()
                    .filter(|(n, _)| n != "resources/targets.fmu")
                    .collect();
                zip_of(&e, Deflated)
            },
            &[
                "<Component name=\"targets\">",
                "source=\"resources/targets.fmu\": the FMU is not in the archive",
            ],
        ),
        (
            "nested-system",
            with_ssd(&good, |t| {
                t.replacen("</ssd:Elements>", r#"<ssd:System name="inner"/></ssd:Elements>"#, 1)
            }),
            &["<System name=\"inner\">", "a nested system is not supported"],
        ),
        (
            "signal-dictionary",
            with_ssd(&good, |t| {
                t.replacen(
                    "</ssd:Elements>",
                    r#"<ssd:SignalDictionaryReference name="d" dictionary="d"/></ssd:Elements>"#,
                    1,
                )
            }),
            &["a signal dictionary is not supported"],
        ),
        (
            "transformation",
            with_ssd(&good, |t| {
                t.replace(
                    conn,
                    &conn.replace(
                        "/>",
                        r#"><ssc:LinearTransformation factor="2"/></ssd:Connection>"#,
                    ),
                )
            }),
            &["a connection transformation (LinearTransformation) is not supported"],
        ),
        (
            "unit-conversion",
            with_ssd(&good, |t| {
                t.replacen(r#"<ssv:Real value="4.0"/>"#, r#"<ssv:Real value="4.0" unit="km"/>"#, 1)
            }),
            &["a unit conversion (km to the FMU's m) is not supported"],
        ),
        (
            "system-connector",
            with_ssd(&good, |t| t.replace(conn, &conn.replace(r#"startElement="vehicle" "#, ""))),
            &["a connection to the system's own connectors"],
        ),
        (
            "ssp-2",
            with_ssd(&good, |t| {
                t.replacen(
                    r#"version="1.0" name="tracking-gimbaled""#,
                    r#"version="2.0" name="tracking-gimbaled""#,
                    1,
                )
            }),
            &["SSP version 2.0 (this reader reads 1.0) is not supported"],
        ),
        ("not-a-zip", b"SystemStructure".to_vec(), &["not a zip archive"]),
        (
            "no-ssd",
            zip_of(&entries(&good)[1..], Deflated),
            &["no SystemStructure.ssd in the archive"],
        ),
        (
            "traversal",
            {
                let mut e = entries(&good);
                e.push(("../escape.txt".to_owned(), b"x".to_vec()));
                zip_of(&e, Deflated)
            },
            &["entry \"../escape.txt\" has a path outside the archive"],
        ),
    ];
    for (name, bytes, want) in cases {
        let msg = open_err(tmp.path(), &format!("{name}.ssp"), &bytes);
        for w in want {
            assert!(msg.contains(w), "{name}: {msg:?} should contain {w:?}");
        }
        assert!(msg.contains(&format!("{name}.ssp")), "{name}: the message names the file: {msg}");
    }
    assert!(!tmp.path().join("../escape.txt").exists());
}

#[test]
fn an_oversized_ssd_is_refused_before_inflating() {
    // 17 MiB of spaces deflate to a few kB: the declared size is checked first.
    let tmp = tempfile::tempdir().unwrap();
    let big = vec![b' '; 17 << 20];
    let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    z.start_file(SSD_NAME, zip::write::SimpleFileOptions::default()).unwrap();
    z.write_all(&big).unwrap();
    let bytes = z.finish().unwrap().into_inner();
    assert!(bytes.len() < 1 << 20);
    let p = write_tmp(tmp.path(), "big.ssp", &bytes);
    let e = open(&p, &ReadOptions::default()).unwrap_err();
    assert!(matches!(e, SspError::Archive { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("SystemStructure.ssd: 17825792 bytes, more than the limit of 16777216"),
        "{e}"
    );
}
