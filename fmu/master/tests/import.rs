//! The master's own importer (`uavtrack_master::fmu`) on the demo FMU of `target/fmu`
//! (built by `cargo xtask fmu --test-hooks`): every call of [`FmuInstance`] in both FMI versions, the
//! FMU's log messages (FMI 2.0 through the variadic C shim, byte for byte), and the load
//! errors of broken archives, each naming the file and what is wrong.

#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};

use uavtrack_master::fmu::{Causality, FmiVersion, FmuError, FmuInstance, VarType, peek_version};
use uavtrack_master::{LogMessage, Value};

fn demo(v: FmiVersion) -> PathBuf {
    let p = PathBuf::from(format!(
        "{}/../../target/fmu/fmi{}/demo.fmu",
        env!("CARGO_MANIFEST_DIR"),
        v.major()
    ));
    assert!(p.is_file(), "{} is missing: run `cargo xtask fmu --test-hooks` first", p.display());
    p
}

const BOTH: [FmiVersion; 2] = [FmiVersion::V3, FmiVersion::V2];

/// Parameters, initialization, 50 steps; returns the outputs and the instance's messages.
fn fly(v: FmiVersion, label: &str) -> (Vec<(f64, i64, bool)>, Vec<LogMessage>) {
    let mut f = FmuInstance::instantiate("lag", &demo(v), v).unwrap();
    assert_eq!((f.name(), f.model_identifier(), f.version()), ("lag", "demo", v));
    assert_eq!(f.instantiation_token(), "{5f6c1b2e-8d3a-4c7e-9a41-0e2d7b9c3a10}");
    assert_eq!(f.variables()["tau"].ty, VarType::Float64);
    assert_eq!(f.variables()["n_substeps"].ty, VarType::Int32);
    assert_eq!(f.variables()["label"].ty, VarType::String);
    assert_eq!(f.variables()["saturated"].ty, VarType::Boolean);
    assert_eq!(f.names(Causality::Input), ["u"]);
    assert_eq!(f.names(Causality::Output), ["label_length", "saturated", "steps", "y"]);

    f.set_value("tau", &Value::Real(0.2)).unwrap();
    f.set_value("n_substeps", &Value::Int(8)).unwrap();
    f.set_value("label", &Value::Str(label.to_owned())).unwrap();
    f.set_value("test_panic_in_do_step", &Value::Bool(false)).unwrap();
    f.set_value("y_max", &Value::Int(2)).unwrap(); // an integer for a Float64
    assert_eq!(f.get_value("label").unwrap(), Value::Str(label.to_owned()));
    f.enter_initialization(0.0).unwrap();
    f.exit_initialization().unwrap();
    let u = f.var("u", Some(Causality::Input)).unwrap().vr;
    f.set_f64(&[u], &[3.0]).unwrap();
    let mut out = Vec::new();
    for n in 0..50 {
        f.do_step(f64::from(n) * 0.02, 0.02).unwrap();
        let Value::Real(y) = f.get_value("y").unwrap() else { panic!() };
        let Value::Int(steps) = f.get_value("steps").unwrap() else { panic!() };
        let Value::Bool(sat) = f.get_value("saturated").unwrap() else { panic!() };
        out.push((y, steps, sat));
    }
    assert_eq!(f.get_value("label_length").unwrap(), Value::Int(label.len() as i64));
    f.terminate().unwrap();
    (out, f.messages().to_vec())
}

#[test]
fn every_call_works_and_both_versions_agree() {
    // A label with printf conversions: the FMI 2.0 message must arrive as it was logged.
    let label = "lag %d %s %% 100%";
    let (y3, m3) = fly(FmiVersion::V3, label);
    let (y2, m2) = fly(FmiVersion::V2, label);
    assert_eq!(y3, y2, "FMI 3.0 and 2.0 give the same outputs");
    assert_eq!(y3.last().unwrap().1, 50);
    assert!(y3.iter().any(|x| x.2), "y saturates at y_max = 2 (input 3)");
    let info = LogMessage {
        level: "Info".to_owned(),
        category: "logEvents".to_owned(),
        message: format!("demo \"{label}\" initialized: tau = 0.2 s"),
    };
    assert!(m3.contains(&info), "{m3:?}");
    assert_eq!(m3, m2, "the same messages through both callbacks");
}

#[test]
fn a_failed_call_names_instance_call_time_and_the_fmus_message() {
    for v in BOTH {
        let mut f = FmuInstance::instantiate("lag", &demo(v), v).unwrap();
        let e = f.set_value("label", &Value::Str(String::new())).unwrap_err();
        let FmuError::Call { instance, call, time_s, status, messages } = &e else {
            panic!("{e:?}")
        };
        let p = if v == FmiVersion::V3 { "fmi3" } else { "fmi2" };
        assert_eq!(
            (instance.as_str(), call.as_str()),
            ("lag", format!("{p}SetString(vr [9])").as_str())
        );
        assert_eq!((*time_s, status.as_str()), (0.0, "Error"));
        let last = messages.last().unwrap();
        assert_eq!((last.level.as_str(), last.category.as_str()), ("Error", "logStatusError"));
        assert!(last.message.contains("label must not be empty"), "{last:?}");
        assert!(e.to_string().contains("the FMU logged:"), "{e}");
        // Inconsistent parameters: refused at exit initialization, at the start time.
        let mut f = FmuInstance::instantiate("lag", &demo(v), v).unwrap();
        f.set_value("y_min", &Value::Real(200.0)).unwrap();
        f.enter_initialization(1.5).unwrap();
        let e = f.exit_initialization().unwrap_err().to_string();
        assert!(
            e.contains(&format!("lag: {p}ExitInitializationMode at t = 1.5 s returned Error")),
            "{e}"
        );
        assert!(e.contains("y_min = 200 must be below y_max = 100"), "{e}");
        // A type mismatch is refused before any call.
        let e = f.set_value("tau", &Value::Bool(true)).unwrap_err().to_string();
        assert_eq!(e, "lag.tau: is Float64, got a boolean (true)");
        // Lengths that do not match are never passed to the FMU.
        let e = f.set_f64(&[1, 2], &[1.0]).unwrap_err().to_string();
        assert!(e.contains("not called: 1 values for 2 value references"), "{e}");
    }
}

/// A copy of `src` with its entries passed through `edit` (None drops an entry).
fn rewrite(
    src: &Path,
    dir: &Path,
    name: &str,
    edit: impl Fn(&str, Vec<u8>) -> Option<(String, Vec<u8>)>,
) -> PathBuf {
    let mut z = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let dst = dir.join(name);
    let mut w = zip::ZipWriter::new(std::fs::File::create(&dst).unwrap());
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for i in 0..z.len() {
        let mut e = z.by_index(i).unwrap();
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).unwrap();
        if let Some((n, b)) = edit(e.name(), bytes) {
            w.start_file(n, opts).unwrap();
            w.write_all(&b).unwrap();
        }
    }
    w.finish().unwrap();
    dst
}

fn load_error(path: &Path, v: FmiVersion) -> String {
    match FmuInstance::instantiate("x", path, v) {
        Err(e @ FmuError::Load { .. }) => {
            let m = e.to_string();
            assert!(m.starts_with(&path.display().to_string()), "names the archive: {m}");
            m
        }
        other => panic!("expected a load error, got {other:?}"),
    }
}

fn xml_edit(
    from: &'static str,
    to: &'static str,
) -> impl Fn(&str, Vec<u8>) -> Option<(String, Vec<u8>)> {
    move |n, b| {
        if n == "modelDescription.xml" {
            let s = String::from_utf8(b).unwrap();
            assert!(s.contains(from), "{from}");
            Some((n.to_owned(), s.replacen(from, to, 1).into_bytes()))
        } else {
            Some((n.to_owned(), b))
        }
    }
}

#[test]
fn broken_archives_give_errors_naming_the_file_and_element() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let v3 = demo(FmiVersion::V3);

    // Not a zip file; no modelDescription.
    std::fs::write(d.join("text.fmu"), "not a zip").unwrap();
    let m = load_error(&d.join("text.fmu"), FmiVersion::V3);
    assert!(m.contains("not a zip archive"), "{m}");
    let p = rewrite(&v3, d, "nomd.fmu", |n, b| {
        (n != "modelDescription.xml").then(|| (n.to_owned(), b))
    });
    assert!(load_error(&p, FmiVersion::V3).contains("the archive has no modelDescription.xml"));

    // Bad XML, wrong root, a version that is neither, a bad value reference.
    let p = rewrite(&v3, d, "badxml.fmu", xml_edit("</ModelVariables>", "</ModelVariable>"));
    let m = load_error(&p, FmiVersion::V3);
    assert!(m.contains("modelDescription.xml: not well-formed XML"), "{m}");
    let p = rewrite(&v3, d, "v4.fmu", xml_edit("fmiVersion=\"3.0\"", "fmiVersion=\"4.0\""));
    let m = load_error(&p, FmiVersion::V3);
    assert!(
        m.contains(
            "modelDescription.xml: <fmiModelDescription> (line 2): fmiVersion=\"4.0\" is neither"
        ),
        "{m}"
    );
    assert!(matches!(peek_version(&p), Err(FmuError::Load { .. })));
    let p = rewrite(&v3, d, "vr.fmu", xml_edit("valueReference=\"6\"", "valueReference=\"-6\""));
    let m = load_error(&p, FmiVersion::V3);
    assert!(m.contains("<Int32 name=\"n_substeps\"> (line 35): valueReference=\"-6\""), "{m}");
    let p = rewrite(
        &v3,
        d,
        "nocs.fmu",
        xml_edit("<CoSimulation modelIdentifier", "<NoCoSimulation modelIdentifier"),
    );
    assert!(load_error(&p, FmiVersion::V3).contains("has no <CoSimulation> element"));

    // The version the scenario asks for.
    assert_eq!(peek_version(&v3).unwrap(), FmiVersion::V3);
    let e = FmuInstance::instantiate("x", &v3, FmiVersion::V2).unwrap_err();
    assert!(matches!(e, FmuError::Version { .. }), "{e:?}");
    assert!(e.to_string().ends_with("is FMI 3.0, the scenario asks for FMI 2.0"), "{e}");

    // No binary for this platform (only one for another).
    let p = rewrite(&v3, d, "mac.fmu", |n, b| {
        Some((n.replace("binaries/x86_64-linux/demo.so", "binaries/aarch64-darwin/demo.dylib"), b))
    });
    let m = load_error(&p, FmiVersion::V3);
    assert!(
        m.contains("no binary for this platform: binaries/x86_64-linux/demo.so is not in the archive (binaries: binaries/aarch64-darwin/demo.dylib)"),
        "{m}"
    );
    let p = rewrite(&demo(FmiVersion::V2), d, "nobin2.fmu", |n, b| {
        (!n.starts_with("binaries/")).then(|| (n.to_owned(), b))
    });
    let m = load_error(&p, FmiVersion::V2);
    assert!(m.contains("binaries/linux64/demo.so is not in the archive (binaries: none)"), "{m}");

    // A shared library without the FMI functions.
    if let Some(libm) = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
    ]
    .into_iter()
    .find(|p| Path::new(p).is_file())
    {
        let bytes = std::fs::read(libm).unwrap();
        let p = rewrite(&v3, d, "libm.fmu", |n, b| {
            Some((n.to_owned(), if n.starts_with("binaries/") { bytes.clone() } else { b }))
        });
        let m = load_error(&p, FmiVersion::V3);
        assert!(m.contains("binaries/x86_64-linux/demo.so: no function fmi3GetVersion"), "{m}");
    }
    // A binary that is not a shared library.
    let p = rewrite(&v3, d, "junk.fmu", |n, b| {
        Some((n.to_owned(), if n.starts_with("binaries/") { b"junk".to_vec() } else { b }))
    });
    assert!(
        load_error(&p, FmiVersion::V3).contains("binaries/x86_64-linux/demo.so: cannot be loaded")
    );

    // A token the binary does not know: instantiation fails, with the FMU's reason.
    for (v, f) in
        [(FmiVersion::V3, "fmi3InstantiateCoSimulation"), (FmiVersion::V2, "fmi2Instantiate")]
    {
        let p = rewrite(
            &demo(v),
            d,
            &format!("token{}.fmu", v.major()),
            xml_edit("{5f6c1b2e", "{00000000"),
        );
        let e = FmuInstance::instantiate("x", &p, v).unwrap_err();
        let FmuError::Call { call, status, messages, .. } = &e else { panic!("{e:?}") };
        assert_eq!((call.as_str(), status.as_str()), (f, "a null instance"));
        assert!(messages.iter().any(|m| m.message.contains("does not match")), "{messages:?}");
    }
}
