//! Unit tests of the safe core and of the generic entry points (called in-process).

use std::ffi::{CStr, c_char, c_void};

use crate::ffi3;
use crate::instance::{Instance, State};
use crate::log::{Logger, Status};
use crate::model::*;
use crate::table::validate_table;
use crate::{decode_file_uri, model_description_fmi2, model_description_fmi3};

/// x' = -k x + u, with a parameter of each type.
#[derive(Debug, Clone, PartialEq)]
struct T {
    k: f64,
    u: f64,
    x: f64,
    n: i32,
    flag: bool,
    name: String,
    lo: f64,
    hi: f64,
}

static VARS: &[Variable] = &[
    Variable::time(0),
    Variable::float64(1, "k").parameter().fixed().start_f64(2.0).range(0.0, 10.0).unit("1/s"),
    Variable::float64(2, "u").input().start_f64(0.0).range(-5.0, 5.0).unit("m/s"),
    Variable::float64(3, "x").output().start_f64(1.0).unit("m"),
    Variable::float64(4, "der(x)").local().unit("m/s").derivative_of(3),
    Variable::int32(5, "n").parameter().tunable().start_i32(3).range(1.0, 9.0),
    Variable::boolean(6, "panic").parameter().tunable().start_bool(false),
    Variable::string(7, "name").parameter().fixed().start_str("a&b"),
    Variable::float64(8, "lo").parameter().fixed().start_f64(0.0),
    Variable::float64(9, "hi").parameter().fixed().start_f64(1.0),
];

impl FmuModel for T {
    const INFO: ModelInfo = ModelInfo {
        model_name: "t",
        model_identifier: "t",
        instantiation_token: "{t}",
        description: "test",
        generation_tool: "tests",
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 1.0,
            step_size_s: 0.1,
        },
        can_handle_variable_step: true,
        supports_model_exchange: true,
        log_categories: STANDARD_LOG_CATEGORIES,
    };
    fn variables() -> std::borrow::Cow<'static, [Variable]> {
        VARS.into()
    }
    fn new(_: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self {
            k: 0.0,
            u: 0.0,
            x: 0.0,
            n: 0,
            flag: false,
            name: String::new(),
            lo: 0.0,
            hi: 0.0,
        })
    }
    fn get_f64(&self, vr: ValueRef) -> Option<f64> {
        Some(match vr {
            1 => self.k,
            2 => self.u,
            3 => self.x,
            4 => -self.k * self.x + self.u,
            8 => self.lo,
            9 => self.hi,
            _ => return None,
        })
    }
    fn set_f64(&mut self, vr: ValueRef, v: f64) -> Result<(), ModelError> {
        match vr {
            1 => self.k = v,
            2 => self.u = v,
            3 => self.x = v,
            8 => self.lo = v,
            9 => self.hi = v,
            _ => return Err("no".into()),
        }
        Ok(())
    }
    fn get_i32(&self, vr: ValueRef) -> Option<i32> {
        (vr == 5).then_some(self.n)
    }
    fn set_i32(&mut self, _: ValueRef, v: i32) -> Result<(), ModelError> {
        self.n = v;
        Ok(())
    }
    fn get_bool(&self, vr: ValueRef) -> Option<bool> {
        (vr == 6).then_some(self.flag)
    }
    fn set_bool(&mut self, _: ValueRef, v: bool) -> Result<(), ModelError> {
        self.flag = v;
        Ok(())
    }
    fn get_str(&self, vr: ValueRef) -> Option<&str> {
        (vr == 7).then_some(self.name.as_str())
    }
    fn set_str(&mut self, _: ValueRef, v: &str) -> Result<(), ModelError> {
        self.name = v.to_owned();
        Ok(())
    }
    fn exit_initialization(&mut self, _: &mut Logger) -> Result<(), ModelError> {
        if self.lo < self.hi {
            Ok(())
        } else {
            Err(format!("lo = {} must be below hi = {}", self.lo, self.hi).into())
        }
    }
    fn do_step(&mut self, _t: f64, h: f64, _: &mut Logger) -> Result<StepOutcome, ModelError> {
        assert!(!self.flag, "forced panic");
        self.x += h * (-self.k * self.x + self.u);
        Ok(StepOutcome::Continue)
    }
    fn serialize(&self) -> Vec<u8> {
        [self.k, self.u, self.x].iter().flat_map(|v| v.to_le_bytes()).collect()
    }
    fn deserialize(&mut self, b: &[u8]) -> Result<(), ModelError> {
        if b.len() != 24 {
            return Err("length".into());
        }
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        (self.k, self.u, self.x) = (f(0), f(1), f(2));
        Ok(())
    }
}

fn ctx(interface: InterfaceType) -> InstantiateContext {
    InstantiateContext {
        instance_name: "i".into(),
        resource_dir: None,
        interface,
        fmi_version: FmiVersion::V3,
    }
}

fn cs() -> Instance<T> {
    Instance::<T>::instantiate(
        ctx(InterfaceType::CoSimulation),
        "{t}",
        Logger::capture(STANDARD_LOG_CATEGORIES),
    )
    .unwrap()
}

fn get(i: &mut Instance<T>, vr: u32) -> f64 {
    let mut o = [0.0];
    i.get_f64("get", &[vr], &mut o).unwrap();
    o[0]
}

fn to_step_mode(i: &mut Instance<T>) {
    i.enter_initialization("e", Some((0.0, None))).unwrap();
    i.exit_initialization("x").unwrap();
    assert_eq!(i.state(), State::StepMode);
}

#[test]
fn table_is_valid_and_start_values_applied() {
    validate_table::<T>().unwrap();
    let mut i = cs();
    assert_eq!(get(&mut i, 1), 2.0);
    assert_eq!(get(&mut i, 3), 1.0);
    assert_eq!(i.model().name, "a&b");
}

#[test]
fn illegal_call_sequence() {
    let mut i = cs();
    let e = i.do_step("fmi3DoStep", 0.0, 0.1).unwrap_err();
    assert_eq!(e, "illegal call sequence: fmi3DoStep in state Instantiated");
    assert!(i.exit_initialization("fmi3ExitInitializationMode").is_err());
    assert!(i.set_time("fmi3SetTime", 0.0).is_err(), "ME call on a CS instance");
    to_step_mode(&mut i);
    assert!(i.enter_initialization("e", None).unwrap_err().contains("in state StepMode"));
}

#[test]
fn setters_refuse_bad_values_and_keep_the_old_one() {
    let mut i = cs();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 10.5, -0.1] {
        let e = i.set_f64("s", &[1], &[bad]).unwrap_err();
        assert!(e.contains("\"k\"") && e.contains(&format!("{bad:?}")), "{e}");
        assert_eq!(get(&mut i, 1), 2.0);
    }
    // All-or-nothing: the valid first value is not stored either.
    assert!(i.set_f64("s", &[2, 1], &[1.0, f64::NAN]).is_err());
    assert_eq!(get(&mut i, 2), 0.0);
    assert!(i.set_i32("s", &[5], &[0]).unwrap_err().contains("below min"));
    assert!(i.set_f64("s", &[99], &[0.0]).unwrap_err().contains("unknown value reference 99"));
    assert!(i.set_f64("s", &[5], &[0.0]).unwrap_err().contains("type Int32"));
    assert!(i.set_f64("s", &[1, 2], &[0.0]).is_err(), "length mismatch");
    assert!(i.set_f64("s", &[0], &[0.0]).is_err(), "time is not settable");
    assert!(i.set_f64("s", &[4], &[0.0]).is_err(), "calculated local");
}

#[test]
fn causality_and_variability_rules_after_initialization() {
    let mut i = cs();
    to_step_mode(&mut i);
    assert!(i.set_f64("s", &[1], &[1.0]).unwrap_err().contains("cannot be set in state StepMode"));
    assert!(i.set_f64("s", &[3], &[1.0]).is_err(), "output");
    assert!(i.set_str("s", &[7], &["z"]).is_err(), "fixed string parameter");
    i.set_f64("s", &[2], &[1.0]).unwrap(); // input
    i.set_i32("s", &[5], &[4]).unwrap(); // tunable parameter
}

#[test]
fn exit_initialization_validates_parameters_together() {
    let mut i = cs();
    i.set_f64("s", &[8, 9], &[2.0, 1.0]).unwrap();
    i.enter_initialization("e", Some((0.0, None))).unwrap();
    let e = i.exit_initialization("x").unwrap_err();
    assert!(e.contains("lo = 2 must be below hi = 1"), "{e}");
}

#[test]
fn communication_point_must_match() {
    let mut i = cs();
    to_step_mode(&mut i);
    i.do_step("d", 0.0, 0.1).unwrap();
    // The master's own point 0.1 (within 1e-9 relative) is accepted, 0.2 is not.
    i.do_step("d", 0.1 + 1e-12, 0.25).unwrap();
    assert!(i.do_step("d", 0.2, 0.1).unwrap_err().contains("does not match"));
    assert!(i.do_step("d", i.time_s(), 0.0).unwrap_err().contains("not positive"));
    assert!(i.do_step("d", i.time_s(), f64::NAN).is_err());
}

#[test]
fn strings_read_back_and_stay_valid() {
    let mut i = cs();
    i.set_str("s", &[7], &["hello"]).unwrap();
    let mut p = [std::ptr::null::<c_char>()];
    i.get_str("g", &[7], &mut p).unwrap();
    // SAFETY: the pointer is valid until the next string getter call.
    assert_eq!(unsafe { CStr::from_ptr(p[0]) }.to_str().unwrap(), "hello");
    i.do_step("d", 0.0, 0.1).ok();
    assert_eq!(unsafe { CStr::from_ptr(p[0]) }.to_str().unwrap(), "hello");
}

#[test]
fn fmu_state_and_serialization_round_trip() {
    let mut i = cs();
    to_step_mode(&mut i);
    i.do_step("d", 0.0, 0.1).unwrap();
    let snap = i.get_fmu_state("g").unwrap();
    let bytes = Instance::<T>::serialize_snapshot(&snap);
    let run = |i: &mut Instance<T>| {
        let t = i.time_s();
        i.set_f64("s", &[2], &[0.7]).unwrap();
        i.do_step("d", t, 0.1).unwrap();
        i.do_step("d", i.time_s(), 0.3).unwrap();
        (get(i, 3).to_bits(), i.time_s().to_bits())
    };
    let a = run(&mut i);
    i.set_fmu_state("s", &snap).unwrap();
    let b = run(&mut i);
    let restored = i.deserialize_snapshot("d", &bytes).unwrap();
    i.set_fmu_state("s", &restored).unwrap();
    let c = run(&mut i);
    // Bit-identical continuation (exact equality of the f64 bit patterns).
    assert_eq!(a, b);
    assert_eq!(a, c);
    // Garbage, truncation and a flipped bit are refused.
    assert!(i.deserialize_snapshot("d", b"garbage").is_err());
    assert!(i.deserialize_snapshot("d", &bytes[..bytes.len() - 1]).is_err());
    let mut flipped = bytes.clone();
    flipped[20] ^= 1;
    assert!(i.deserialize_snapshot("d", &flipped).unwrap_err().contains("checksum"));
    assert!(i.deserialize_snapshot("d", &[]).is_err());
}

#[test]
fn reset_restores_start_values() {
    let mut i = cs();
    to_step_mode(&mut i);
    i.do_step("d", 0.0, 0.5).unwrap();
    i.set_f64("s", &[2], &[3.0]).unwrap();
    i.reset("r").unwrap();
    assert_eq!(i.state(), State::Instantiated);
    assert_eq!((get(&mut i, 2), get(&mut i, 3), i.time_s()), (0.0, 1.0, 0.0));
}

#[test]
fn model_exchange_states_and_derivatives() {
    let mut i = Instance::<T>::instantiate(
        ctx(InterfaceType::ModelExchange),
        "{t}",
        Logger::capture(STANDARD_LOG_CATEGORIES),
    )
    .unwrap();
    i.enter_initialization("e", Some((0.0, None))).unwrap();
    i.exit_initialization("x").unwrap();
    assert_eq!(i.state(), State::EventMode);
    assert!(i.do_step("d", 0.0, 0.1).is_err(), "CS call on an ME instance");
    i.enter_continuous_time_mode("c").unwrap();
    i.set_states("s", &[4.0]).unwrap();
    let mut d = [0.0];
    i.get_derivatives("g", &mut d).unwrap();
    assert_eq!(d[0], -8.0); // -k x + u = -2·4 + 0, exact
    assert!(i.set_states("s", &[f64::NAN]).is_err());
    assert!(i.get_derivatives("g", &mut [0.0, 0.0]).is_err(), "wrong count");
}

#[test]
fn logger_filters_by_category_but_always_delivers_errors() {
    let mut l = Logger::capture(STANDARD_LOG_CATEGORIES);
    l.set_debug_logging(true, &["logStatusWarning".to_owned()]).unwrap();
    l.info("i");
    l.warning("w");
    l.set_debug_logging(false, &[]).unwrap();
    l.info("i2");
    l.error("e");
    let msgs: Vec<&str> = l.records().iter().map(|r| r.message.as_str()).collect();
    assert_eq!(msgs, ["w", "e"]);
    assert!(l.set_debug_logging(true, &["nope".to_owned()]).is_err());
    assert_eq!(l.take_worst(), Status::Warning);
}

#[test]
fn model_descriptions_contain_the_table_and_are_deterministic() {
    let x3 = model_description_fmi3::<T>();
    let x2 = model_description_fmi2::<T>();
    assert_eq!(x3, model_description_fmi3::<T>());
    assert_eq!(x2, model_description_fmi2::<T>());
    for x in [&x3, &x2] {
        assert!(x.contains("<Unit name=\"m/s\">\n      <BaseUnit m=\"1\" s=\"-1\"/>"), "{x}");
        assert!(x.contains("<Unit name=\"1/s\">\n      <BaseUnit s=\"-1\"/>"));
        assert!(!x.contains("name=\"rad\""), "unused units are not listed");
        assert!(x.contains("<Category name=\"logStatusError\""));
        assert!(
            x.contains("<DefaultExperiment startTime=\"0.0\" stopTime=\"1.0\" stepSize=\"0.1\"/>")
        );
        assert!(
            x.contains("canGetAndSet")
                && x.contains("canHandleVariableCommunicationStepSize=\"true\"")
        );
        assert!(x.contains("a&amp;b"), "escaped string start");
    }
    assert!(x3.contains("instantiationToken=\"{t}\""));
    assert!(x3.contains("<Float64 name=\"k\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\" unit=\"1/s\" min=\"0.0\" max=\"10.0\" start=\"2.0\"/>"), "{x3}");
    assert!(x3.contains("derivative=\"3\""));
    assert!(x3.contains("<ContinuousStateDerivative valueReference=\"4\"/>"));
    assert!(x3.contains("<Output valueReference=\"3\"/>"));
    assert!(x3.contains("<InitialUnknown valueReference=\"4\"/>"));
    assert!(x3.contains("<Int32 name=\"n\" valueReference=\"5\" causality=\"parameter\" variability=\"tunable\" min=\"1\" max=\"9\" start=\"3\"/>"));
    assert!(x2.contains("guid=\"{t}\""));
    // FMI 2.0 derivative attribute and ModelStructure use 1-based indices: x is 4th.
    assert!(x2.contains("<Real unit=\"m/s\" derivative=\"4\"/>"), "{x2}");
    assert!(x2.contains("<Derivatives>\n      <Unknown index=\"5\"/>"));
    assert!(x2.contains("<Outputs>\n      <Unknown index=\"4\"/>"));
}

#[test]
fn invalid_tables_are_refused() {
    #[derive(Clone)]
    struct Bad;
    static BAD: &[Variable] =
        &[Variable::time(0), Variable::float64(1, "p").parameter(), Variable::float64(1, "q")];
    impl FmuModel for Bad {
        const INFO: ModelInfo = T::INFO;
        fn variables() -> std::borrow::Cow<'static, [Variable]> {
            BAD.into()
        }
        fn new(_: &InstantiateContext) -> Result<Self, ModelError> {
            Ok(Self)
        }
        fn get_f64(&self, _: ValueRef) -> Option<f64> {
            None
        }
        fn set_f64(&mut self, _: ValueRef, _: f64) -> Result<(), ModelError> {
            Ok(())
        }
        fn do_step(&mut self, _: f64, _: f64, _: &mut Logger) -> Result<StepOutcome, ModelError> {
            Ok(StepOutcome::Continue)
        }
        fn serialize(&self) -> Vec<u8> {
            Vec::new()
        }
        fn deserialize(&mut self, _: &[u8]) -> Result<(), ModelError> {
            Ok(())
        }
    }
    assert!(validate_table::<Bad>().unwrap_err().contains("value reference 1 is not unique"));
    let e =
        Instance::<Bad>::instantiate(ctx(InterfaceType::CoSimulation), "{t}", Logger::silent(&[]))
            .unwrap_err();
    assert!(e.1.contains("invalid variable table"));
    let e =
        Instance::<T>::instantiate(ctx(InterfaceType::CoSimulation), "{x}", Logger::silent(&[]))
            .unwrap_err();
    assert!(e.1.contains("does not match"));
}

#[test]
fn file_uris_are_decoded() {
    let p = |s: &str| decode_file_uri(s).map(|p| p.to_string_lossy().into_owned());
    assert_eq!(p("file:///tmp/a%20b/resources/").as_deref(), Some("/tmp/a b/resources/"));
    assert_eq!(p("file://localhost/x").as_deref(), Some("/x"));
    assert_eq!(p("file:/x").as_deref(), Some("/x"));
    assert_eq!(p("http://h/x"), None);
    assert_eq!(p("file:///bad%2"), None);
    // What Windows does with the path of `file:///C:/Users/me/res` (cfg(windows) only).
    let drive = |s: &str| {
        let mut v = s.as_bytes().to_vec();
        crate::ffi::drop_slash_before_drive(&mut v);
        String::from_utf8(v).unwrap()
    };
    assert_eq!(drive("/C:/Users/me/res"), "C:/Users/me/res");
    assert_eq!(drive("/tmp/C:"), "/tmp/C:");
    assert_eq!(drive("/C"), "/C");
}

// ----------------------------------------------------------------- through the C entry points

unsafe extern "C" fn collect(
    env: *mut c_void,
    _status: u32,
    _cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: env is the Vec<String> passed at instantiation; msg is a C string.
    let v = unsafe { &mut *env.cast::<Vec<String>>() };
    v.push(unsafe { CStr::from_ptr(msg) }.to_string_lossy().into_owned());
}

#[test]
fn entry_points_catch_panics_and_null_pointers() {
    let mut log: Vec<String> = Vec::new();
    let env = std::ptr::from_mut(&mut log).cast::<c_void>();
    unsafe {
        let i = ffi3::instantiate_cs::<T>(
            c"i".as_ptr(),
            c"{t}".as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            env,
            Some(collect),
            None,
        );
        assert!(!i.is_null());
        let ok = ffi3::status3(Status::Ok);
        let err = ffi3::status3(Status::Error);
        assert_eq!(ffi3::enter_initialization_mode::<T>(i, false, 0.0, 0.0, false, 0.0), ok);
        assert_eq!(ffi3::exit_initialization_mode::<T>(i), ok);
        // Null array with a nonzero length.
        assert_eq!(ffi3::get_float64::<T>(i, std::ptr::null(), 1, std::ptr::null_mut(), 1), err);
        assert!(log.last().unwrap().contains("null pointer"), "{log:?}");
        // Recover through reset, then force a panic in do_step.
        assert_eq!(ffi3::reset::<T>(i), ok);
        let vr = [6u32];
        assert_eq!(ffi3::set_boolean::<T>(i, vr.as_ptr(), 1, [true].as_ptr(), 1), ok);
        ffi3::enter_initialization_mode::<T>(i, false, 0.0, 0.0, false, 0.0);
        ffi3::exit_initialization_mode::<T>(i);
        let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
        let s = ffi3::do_step::<T>(i, 0.0, 0.1, false, &mut a, &mut b, &mut c, &mut t);
        assert_eq!(s, err);
        assert!(log.last().unwrap().contains("panic: forced panic"), "{log:?}");
        // In the Error state only getters, set state, reset and free work.
        assert_eq!(ffi3::do_step::<T>(i, 0.0, 0.1, false, &mut a, &mut b, &mut c, &mut t), err);
        assert!(log.last().unwrap().contains("in state Error"));
        let mut x = [0.0];
        assert_eq!(ffi3::get_float64::<T>(i, [3u32].as_ptr(), 1, x.as_mut_ptr(), 1), ok);
        ffi3::free_instance::<T>(i);
        // Null instance pointers are errors, not crashes.
        assert_eq!(ffi3::exit_initialization_mode::<T>(std::ptr::null_mut()), err);
        ffi3::free_instance::<T>(std::ptr::null_mut());
        // A wrong token gives null with a logged message.
        let j = ffi3::instantiate_me::<T>(
            c"j".as_ptr(),
            c"{wrong}".as_ptr(),
            std::ptr::null(),
            false,
            false,
            env,
            Some(collect),
        );
        assert!(j.is_null());
        assert!(log.last().unwrap().contains("does not match"));
    }
}

#[test]
fn fmu_states_belong_to_their_instance() {
    let mut log: Vec<String> = Vec::new();
    let env = std::ptr::from_mut(&mut log).cast::<c_void>();
    let null = std::ptr::null_mut::<c_void>();
    unsafe {
        let new = || {
            ffi3::instantiate_cs::<T>(
                c"i".as_ptr(),
                c"{t}".as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                env,
                Some(collect),
                None,
            )
        };
        let (a, b) = (new(), new());
        let ok = ffi3::status3(Status::Ok);
        let err = ffi3::status3(Status::Error);
        let mut s = null;
        assert_eq!(ffi3::get_fmu_state::<T>(a, &mut s), ok);
        let first = s;
        // A non-null *state is reused: same pointer, still one live state.
        assert_eq!(ffi3::get_fmu_state::<T>(a, &mut s), ok);
        assert_eq!(s, first);
        let mut s2 = null;
        assert_eq!(ffi3::get_fmu_state::<T>(a, &mut s2), ok);
        assert_ne!(s2, s);
        // A state of another instance, or a freed one, is refused, never dereferenced.
        assert_eq!(ffi3::set_fmu_state::<T>(b, s), err);
        assert!(log.last().unwrap().contains("not a live FMU state of this instance"), "{log:?}");
        assert_eq!(ffi3::reset::<T>(b), ok);
        let mut stale = s;
        assert_eq!(ffi3::free_fmu_state::<T>(a, &mut s), ok);
        assert!(s.is_null());
        assert_eq!(ffi3::set_fmu_state::<T>(a, stale), err);
        assert_eq!(ffi3::free_fmu_state::<T>(a, &mut stale), err);
        // Garbage into a reused output pointer is refused too.
        assert_eq!(ffi3::reset::<T>(a), ok);
        let mut garbage = std::ptr::from_mut(&mut log).cast::<c_void>();
        assert_eq!(ffi3::get_fmu_state::<T>(a, &mut garbage), err);
        // s2 is left to freeInstance, which frees it (the leak check counts it).
        ffi3::free_instance::<T>(a);
        ffi3::free_instance::<T>(b);
    }
}

/// A changed value reference fails the drift check with a message naming the variable,
/// even when everything else of the description is regenerated.
#[test]
fn drift_check_names_a_changed_value_reference() {
    let dir = std::env::temp_dir().join(format!("uavtrack-vr-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let id = T::INFO.model_identifier;
    let fmi3 = model_description_fmi3::<T>();
    let pairs = crate::description::value_references(&fmi3);
    assert!(
        pairs.len() >= 3 && pairs.iter().all(|(n, v)| !n.is_empty() && v.parse::<u32>().is_ok())
    );
    let (name, vr) = pairs[1];
    let moved = fmi3.replace(
        &format!("name=\"{name}\" valueReference=\"{vr}\""),
        &format!("name=\"{name}\" valueReference=\"9999\""),
    );
    std::fs::write(dir.join(format!("{id}.fmi3.xml")), &moved).unwrap();
    std::fs::write(dir.join(format!("{id}.fmi2.xml")), model_description_fmi2::<T>()).unwrap();
    let e = std::panic::catch_unwind(|| crate::assert_descriptions_current::<T>(&dir))
        .expect_err("a changed value reference must fail");
    let m = crate::instance::panic_message(&*e);
    assert!(m.contains(&format!("value reference of `{name}` changed from 9999 to {vr}")), "{m}");
    std::fs::remove_dir_all(&dir).unwrap();
}
