//! Every `.fmu` under `target/fmu/fmi3/` and `target/fmu/fmi2/` loaded with the `fmi`
//! crate (the Rust import side, independent of our export layer), instantiated for
//! Co-Simulation, given a parameter, initialized, stepped for a few seconds, and its
//! outputs read and checked. The FMUs are built by `cargo xtask fmu` (scripts/test.sh
//! runs it before the Rust tests).
//!
//! Known issue of the importer, worked around here: `fmi-schema` 0.8.0 parses FMI 3.0
//! `<Float64>` variables strictly and does not know the `unit` attribute (nor
//! quantity, displayUnit, relativeQuantity, unbounded, nominal), which FMI 3.0 allows
//! on every Float64 variable (fmi3RealVariableAttributes; `fmpy validate` accepts our
//! files). `fmi::import::from_path` then fails with `UnknownField { name: "FmiFloat64",
//! field: "unit" }`. [`load3`] tries it first and, on exactly that error, extracts the
//! archive itself, removes the `unit` attributes from the `<Float64>` elements of the
//! modelDescription text, and hands both to `Fmi3Import::new`: the binary is unchanged.

use std::collections::BTreeMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS as Cs2};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS as Cs3;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport;

fn fmu_dir(version: u32) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../target/fmu/fmi{version}"));
    assert!(
        dir.is_dir(),
        "{} is missing: run `cargo xtask fmu` first (it builds every FMU)",
        dir.display()
    );
    dir
}

/// Every FMU of the registry (`uavtrack_fixtures::fmus`, the root `Cargo.toml`), each of
/// which must be built.
fn fmus(version: u32) -> Vec<PathBuf> {
    let dir = fmu_dir(version);
    let mut v: Vec<PathBuf> = uavtrack_fixtures::fmus()
        .iter()
        .map(|f| {
            let p = dir.join(format!("{}.fmu", f.identifier));
            assert!(
                p.is_file(),
                "no {}.fmu in target/fmu/fmi{version}: run `cargo xtask fmu`",
                f.identifier
            );
            p
        })
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

/// Removes every ` unit="…"` attribute inside `<Float64 …>` start tags.
fn strip_float64_units(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(i) = rest.find("<Float64 ") {
        out.push_str(&rest[..i]);
        let end = i + rest[i..].find('>').expect("unterminated tag");
        let mut tag = &rest[i..=end];
        let mut cleaned = String::new();
        while let Some(u) = tag.find(" unit=\"") {
            cleaned.push_str(&tag[..u]);
            let close = u + 7 + tag[u + 7..].find('"').expect("unterminated attribute");
            tag = &tag[close + 1..];
        }
        cleaned.push_str(tag);
        out.push_str(&cleaned);
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out
}

/// Loads an FMI 3.0 FMU; see the crate doc for the `unit` workaround.
fn load3(path: &Path) -> Fmi3Import {
    match fmi::import::from_path::<Fmi3Import>(path) {
        Ok(import) => import,
        Err(e) if e.to_string().contains("FmiFloat64") && e.to_string().contains("unit") => {
            eprintln!(
                "{}: fmi-schema rejects `unit` on Float64 ({e}); loading with the units stripped",
                path.display()
            );
            let dir = tempfile::tempdir().unwrap();
            let file = std::fs::File::open(path).unwrap();
            zip::ZipArchive::new(file).unwrap().extract(dir.path()).unwrap();
            let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).unwrap();
            Fmi3Import::new(dir, &strip_float64_units(&xml)).unwrap_or_else(|e| {
                panic!("{}: not loadable even without units: {e}", path.display())
            })
        }
        Err(e) => panic!("{}: the fmi crate cannot load it: {e}", path.display()),
    }
}

/// One Co-Simulation instance of either version, addressed by variable names.
#[allow(clippy::large_enum_variant)] // one per test, never moved around
enum Instance {
    V3(Cs3),
    V2(Cs2),
}

/// A variable: value reference and type ("Float64", "Int32", "Boolean", "String").
type Vars = BTreeMap<String, (u32, &'static str)>;

struct Fmu {
    name: String,
    inst: Instance,
    vars: Vars,
    outputs: Vec<String>,
    t_s: f64,
    // Keeps the extracted archive alive as long as the instance.
    _import: Box<dyn std::any::Any>,
}

impl Fmu {
    fn open(path: &Path, version: u32) -> Self {
        let name = stem(path);
        let mut vars = Vars::new();
        let mut outputs = Vec::new();
        if version == 3 {
            use fmi::schema::fmi3::Causality;
            let import = load3(path);
            let md = import.model_description();
            assert_eq!(md.fmi_version, "3.0");
            let mv = &md.model_variables;
            outputs.extend(
                mv.iter_abstract()
                    .filter(|v| v.causality() == Causality::Output)
                    .map(|v| v.name().to_string()),
            );
            for v in mv.float64() {
                vars.insert(v.name.clone(), (v.value_reference, "Float64"));
            }
            for v in mv.int32() {
                vars.insert(v.name.clone(), (v.value_reference, "Int32"));
            }
            for v in mv.boolean() {
                vars.insert(v.name.clone(), (v.value_reference, "Boolean"));
            }
            for v in mv.string() {
                vars.insert(v.name.clone(), (v.value_reference, "String"));
            }
            let inst = import
                .instantiate_cs(&format!("{name}-fmi3"), false, true, false, false, &[])
                .unwrap_or_else(|e| panic!("{name} (FMI 3.0): instantiate: {e}"));
            Self {
                name,
                inst: Instance::V3(inst),
                vars,
                outputs,
                t_s: 0.0,
                _import: Box::new(import),
            }
        } else {
            use fmi::schema::fmi2::{Causality, ScalarVariableElement as E};
            let import: Fmi2Import = fmi::import::from_path(path).unwrap_or_else(|e| {
                panic!("{}: the fmi crate cannot load it: {e}", path.display())
            });
            let md = import.model_description();
            assert_eq!(md.fmi_version, "2.0");
            for v in md.get_model_variables() {
                let ty = match v.elem {
                    E::Real { .. } => "Float64",
                    E::Integer { .. } => "Int32",
                    E::Boolean { .. } => "Boolean",
                    E::String => "String",
                    E::Enumeration => "Int32",
                };
                vars.insert(v.name.clone(), (v.value_reference, ty));
                if v.causality == Causality::Output {
                    outputs.push(v.name.clone());
                }
            }
            let mut inst = import
                .instantiate_cs(&format!("{name}-fmi2"), false, true)
                .unwrap_or_else(|e| panic!("{name} (FMI 2.0): instantiate: {e}"));
            inst.setup_experiment(None, 0.0, None).unwrap();
            Self {
                name,
                inst: Instance::V2(inst),
                vars,
                outputs,
                t_s: 0.0,
                _import: Box::new(import),
            }
        }
    }

    fn var(&self, name: &str, ty: &str) -> u32 {
        let (vr, t) =
            *self.vars.get(name).unwrap_or_else(|| panic!("{}: no variable `{name}`", self.name));
        assert_eq!(t, ty, "{}: `{name}` is {t}, not {ty}", self.name);
        vr
    }

    fn set_f64(&mut self, name: &str, x: f64) {
        let vr = [self.var(name, "Float64")];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.set_float64(&vr, &[x]).is_ok(),
            Instance::V2(i) => i.set_real(&vr, &[x]).is_ok(),
        };
        assert!(ok, "{}: set {name} = {x} failed", self.name);
    }

    fn set_i32(&mut self, name: &str, x: i32) {
        let vr = [self.var(name, "Int32")];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.set_int32(&vr, &[x]).is_ok(),
            Instance::V2(i) => i.set_integer(&vr, &[x]).is_ok(),
        };
        assert!(ok, "{}: set {name} = {x} failed", self.name);
    }

    fn set_bool(&mut self, name: &str, x: bool) {
        let vr = [self.var(name, "Boolean")];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.set_boolean(&vr, &[x]).is_ok(),
            Instance::V2(i) => i.set_boolean(&vr, &[i32::from(x)]).is_ok(),
        };
        assert!(ok, "{}: set {name} = {x} failed", self.name);
    }

    fn set_str(&mut self, name: &str, x: &str) {
        let vr = [self.var(name, "String")];
        let v = [CString::new(x).unwrap()];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.set_string(&vr, &v).is_ok(),
            Instance::V2(i) => i.set_string(&vr, &v).is_ok(),
        };
        assert!(ok, "{}: set {name} = {x:?} failed", self.name);
    }

    fn f64(&mut self, name: &str) -> f64 {
        let vr = [self.var(name, "Float64")];
        let mut v = [f64::NAN];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.get_float64(&vr, &mut v).is_ok(),
            Instance::V2(i) => i.get_real(&vr, &mut v).is_ok(),
        };
        assert!(ok, "{}: get {name} failed", self.name);
        v[0]
    }

    fn i32(&mut self, name: &str) -> i32 {
        let vr = [self.var(name, "Int32")];
        let mut v = [i32::MIN];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.get_int32(&vr, &mut v).is_ok(),
            Instance::V2(i) => i.get_integer(&vr, &mut v).is_ok(),
        };
        assert!(ok, "{}: get {name} failed", self.name);
        v[0]
    }

    fn bool(&mut self, name: &str) -> bool {
        let vr = [self.var(name, "Boolean")];
        match &mut self.inst {
            Instance::V3(i) => {
                let mut v = [false];
                assert!(i.get_boolean(&vr, &mut v).is_ok(), "{}: get {name} failed", self.name);
                v[0]
            }
            Instance::V2(i) => {
                let mut v = [-1];
                assert!(i.get_boolean(&vr, &mut v).is_ok(), "{}: get {name} failed", self.name);
                assert!(
                    v[0] == 0 || v[0] == 1,
                    "{}: {name} = {} is no fmi2Boolean",
                    self.name,
                    v[0]
                );
                v[0] == 1
            }
        }
    }

    fn str(&mut self, name: &str) -> String {
        let vr = [self.var(name, "String")];
        let mut v = [CString::default()];
        let ok = match &mut self.inst {
            Instance::V3(i) => i.get_string(&vr, &mut v).is_ok(),
            Instance::V2(i) => i.get_string(&vr, &mut v).is_ok(),
        };
        assert!(ok, "{}: get {name} failed", self.name);
        v[0].to_string_lossy().into_owned()
    }

    fn initialize(&mut self) {
        let ok = match &mut self.inst {
            Instance::V3(i) => {
                i.enter_initialization_mode(None, 0.0, None).is_ok()
                    && i.exit_initialization_mode().is_ok()
            }
            Instance::V2(i) => {
                i.enter_initialization_mode().is_ok() && i.exit_initialization_mode().is_ok()
            }
        };
        assert!(ok, "{}: initialization failed", self.name);
    }

    /// One step from the current time to `t_next_s` (callers pass n·h, so the time grid
    /// is never a float accumulator).
    fn step_to(&mut self, t_next_s: f64) {
        let (t, h) = (self.t_s, t_next_s - self.t_s);
        let ok = match &mut self.inst {
            Instance::V3(i) => {
                let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                let r = i.do_step(t, h, true, &mut ev, &mut term, &mut early, &mut last);
                r.is_ok() && !term && !early
            }
            Instance::V2(i) => i.do_step(t, h, true).is_ok(),
        };
        assert!(ok, "{}: doStep({t}, {h}) failed", self.name);
        self.t_s = t_next_s;
    }

    fn terminate(&mut self) {
        let ok = match &mut self.inst {
            Instance::V3(i) => i.terminate().is_ok(),
            Instance::V2(i) => i.terminate().is_ok(),
        };
        assert!(ok, "{}: terminate failed", self.name);
    }

    /// Every Float64 output is finite.
    fn assert_outputs_finite(&mut self) {
        for name in self.outputs.clone() {
            if self.vars[&name].1 == "Float64" {
                let x = self.f64(&name);
                assert!(x.is_finite(), "{}: output {name} = {x} at t = {}", self.name, self.t_s);
            }
        }
    }
}

/// Hover inputs: the multirotor stays where it starts (RK4 keeps an equilibrium exactly).
fn check_multirotor(f: &mut Fmu) {
    f.set_str("plant", "lag"); // the lag plant: its roll is a known closed form
    f.set_f64("z_m", 12.5); // start value of a state
    f.set_f64("tau_roll_s", 0.2); // parameter
    f.initialize();
    for n in 1..=300 {
        f.step_to(n as f64 * 0.01);
    }
    assert!((f.f64("z_m") - 12.5).abs() <= 1e-9, "z_m = {}", f.f64("z_m"));
    for s in ["x_m", "y_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad"] {
        assert!(f.f64(s).abs() <= 1e-9, "{s} = {} while hovering", f.f64(s));
    }
    assert!((f.f64("thrust") - 1.0).abs() <= 1e-9);
    // Then a roll command: the roll lag with τ = 0.2 s reaches 1 − e^{−1} of it in 0.2 s
    // (RK4 at 0.01 s: error ~1e-9).
    f.set_f64("roll_cmd_rad", 0.1);
    for n in 301..=320 {
        f.step_to(n as f64 * 0.01);
    }
    let expected = 0.1 * (1.0 - (-1.0f64).exp());
    assert!((f.f64("roll_rad") - expected).abs() < 1e-8, "roll = {}", f.f64("roll_rad"));
    assert!(f.f64("vy_m_s").abs() > 1e-3, "a rolled vehicle accelerates sideways");
    f.assert_outputs_finite();
}

/// Three seeded bikers: valid slots 0..3 with distinct ids, empty slots after them,
/// measurements at 5 Hz no newer than the current time.
fn check_targets(f: &mut Fmu) {
    f.set_i32("count", 3);
    f.set_i32("seed", 7);
    f.set_str("kind", "bike");
    assert_eq!(f.str("kind"), "bike");
    f.initialize();
    for n in 1..=25 {
        f.step_to(n as f64 * 0.2);
        assert_eq!(f.i32("valid_count"), 3);
        let mut ids = Vec::new();
        for s in 0..16 {
            let p = |k: &str| format!("target[{s}].{k}");
            if s < 3 {
                assert!(f.bool(&p("valid")));
                assert_eq!(f.i32(&p("kind")), 1, "bike");
                ids.push(f.i32(&p("id")));
                assert!(f.bool(&p("measured")));
                let tm = f.f64(&p("t_meas_s"));
                assert!(tm <= f.t_s + 1e-9 && tm > f.t_s - 0.2 - 1e-9, "t_meas {tm} at {}", f.t_s);
                // Noise-free measurements (noise_sigma_m = 0) taken now are the truth.
                assert!((f.f64(&p("x_meas_m")) - f.f64(&p("x_m"))).abs() < 1e-9);
            } else {
                assert!(!f.bool(&p("valid")));
                assert_eq!(f.i32(&p("id")), -1);
            }
        }
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), 3, "distinct ids");
    }
    // Bikes move.
    let speed = f.f64("target[0].vx_m_s").hypot(f.f64("target[0].vy_m_s"));
    assert!(speed > 0.5, "a bike at {speed} m/s");
    f.assert_outputs_finite();
}

/// One walking target measured at 5 Hz under a vehicle at 25 m: the tracker tracks it
/// and its commands are finite and within the saturation limits.
fn check_tracker(f: &mut Fmu) {
    f.set_f64("buffer_m", 6.0);
    f.set_i32("n_particles", 100);
    f.set_f64("z_m", 25.0);
    f.initialize();
    for n in 0..25 {
        let t = n as f64 * 0.2;
        f.set_i32("target[0].id", 4);
        f.set_bool("target[0].measured", true);
        f.set_f64("target[0].x_meas_m", 3.0 + 0.8 * t);
        f.set_f64("target[0].y_meas_m", -1.0 + 0.3 * t);
        f.set_f64("target[0].t_meas_s", t);
        f.step_to((n + 1) as f64 * 0.2);
        let thrust = f.f64("thrust_cmd");
        assert!((0.3..=2.0).contains(&thrust), "thrust_cmd {thrust}");
        for a in ["roll_cmd_rad", "pitch_cmd_rad"] {
            assert!(f.f64(a).abs() <= f.f64("tilt_max_rad") + 1e-12, "{a}");
        }
    }
    assert_eq!(f.i32("tracked_count"), 1);
    assert!(f.bool("target[0].tracked"));
    assert!(f.f64("ref_z_m") >= f.f64("z_min_m") - 1e-9);
    f.assert_outputs_finite();
}

/// The demo lag y' = (gain·u − y)/τ from y = 0: y(2 s) = 2 (1 − e^{−10}) for u = 2, τ = 0.2.
fn check_demo(f: &mut Fmu) {
    f.set_f64("tau", 0.2);
    f.initialize();
    f.set_f64("u", 2.0);
    for n in 1..=200 {
        f.step_to(n as f64 * 0.01);
    }
    let exact = 2.0 * (1.0 - (-10.0f64).exp());
    assert!((f.f64("y") - exact).abs() < 1e-8, "y = {}", f.f64("y"));
}

/// Any other FMU: initialize, step 2 s, every Float64 output finite.
fn check_generic(f: &mut Fmu) {
    f.initialize();
    for n in 1..=20 {
        f.step_to(n as f64 * 0.1);
    }
    f.assert_outputs_finite();
}

fn check_all(version: u32) {
    for path in fmus(version) {
        let mut f = Fmu::open(&path, version);
        match f.name.as_str() {
            "multirotor" => check_multirotor(&mut f),
            "targets" => check_targets(&mut f),
            "tracker" => check_tracker(&mut f),
            "demo" => check_demo(&mut f),
            _ => check_generic(&mut f),
        }
        f.terminate();
        eprintln!(
            "{} (FMI {version}.0): loaded by the fmi crate, stepped, outputs checked",
            f.name
        );
    }
}

#[test]
fn every_fmi3_fmu_loads_and_steps_with_the_fmi_crate() {
    check_all(3);
}

#[test]
fn every_fmi2_fmu_loads_and_steps_with_the_fmi_crate() {
    check_all(2);
}

#[test]
fn strip_float64_units_touches_only_float64_units() {
    let xml = r#"<Unit name="m"/><Float64 name="a" unit="m" start="1"/><Int32 name="b" unit="x"/>"#;
    assert_eq!(
        strip_float64_units(xml),
        r#"<Unit name="m"/><Float64 name="a" start="1"/><Int32 name="b" unit="x"/>"#
    );
}
