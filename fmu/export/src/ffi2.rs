//! FMI 2.0 entry points, generic over the model (see [`crate::ffi3`]). Real is
//! Float64, Integer is Int32; Boolean is a C int (nonzero = true).

#![allow(clippy::missing_safety_doc, missing_docs)]

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};

use uavtrack_fmi_abi::fmi2 as c;
pub use uavtrack_fmi_abi::fmi2::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate,
    fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

use crate::ffi::{self, c_str, run, slice, slice_mut, write_out};
use crate::instance::Instance;
use crate::log::{Logger, Sink, Status};
use crate::model::{FmiVersion, FmuModel, InstantiateContext, InterfaceType};

/// The FMI 2.0 status of a [`Status`].
#[must_use]
pub const fn status2(s: Status) -> fmi2Status {
    match s {
        Status::Ok => c::fmi2OK,
        Status::Warning => c::fmi2Warning,
        Status::Discard => c::fmi2Discard,
        Status::Error => c::fmi2Error,
        Status::Fatal => c::fmi2Fatal,
    }
}

type Comp = fmi2Component;
type Vr = *const fmi2ValueReference;

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: FmuModel>(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> Comp {
    let fname = "fmi2Instantiate";
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, aligned; the master passes a valid struct (copied here, as
        // the standard allows the master to free it after the call).
        let cbs = unsafe { *functions };
        // SAFETY: NUL-terminated or null.
        let name_str =
            unsafe { c_str(name, "instanceName") }.ok().flatten().unwrap_or("").to_owned();
        let cname = std::ffi::CString::new(name_str.clone()).unwrap_or_default();
        let mut log = Logger::new(
            Sink::Fmi2 { cb: cbs.logger, env: cbs.componentEnvironment, name: cname },
            logging_on != 0,
            M::INFO.log_categories,
        );
        let made =
            (|| -> Result<(String, String, InterfaceType, Option<std::path::PathBuf>), String> {
                let name = unsafe { c_str(name, "instanceName") }?
                    .ok_or_else(|| "instanceName is null".to_owned())?;
                let guid = unsafe { c_str(guid, "fmuGUID") }?
                    .ok_or_else(|| "fmuGUID is null".to_owned())?;
                let interface = match fmu_type {
                    c::fmi2CoSimulation => InterfaceType::CoSimulation,
                    c::fmi2ModelExchange => InterfaceType::ModelExchange,
                    other => return Err(format!("unknown fmuType {other}")),
                };
                let resource_dir = match unsafe { c_str(resource_location, "fmuResourceLocation") }?
                {
                    None | Some("") => None,
                    Some(uri) => Some(ffi::decode_file_uri(uri).ok_or_else(|| {
                        format!("fmuResourceLocation \"{uri}\" is not a local file URI")
                    })?),
                };
                Ok((name.to_owned(), guid.to_owned(), interface, resource_dir))
            })();
        let (name, guid, interface, resource_dir) = match made {
            Ok(x) => x,
            Err(e) => {
                log.error(&format!("{fname}: {e}"));
                return std::ptr::null_mut();
            }
        };
        let ctx = InstantiateContext {
            instance_name: name,
            resource_dir,
            interface,
            fmi_version: FmiVersion::V2,
        };
        match Instance::<M>::instantiate(ctx, &guid, log) {
            Ok(i) => ffi::into_raw(i),
            Err((mut log, e)) => {
                log.error(&format!("{fname}: {e}"));
                std::ptr::null_mut()
            }
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: FmuModel>(i: Comp) {
    unsafe { ffi::free::<M>(i) }
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    i: Comp,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> fmi2Status {
    let f = "fmi2SetDebugLogging";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let cats = slice(cats, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                names.push(
                    c_str(p, "category")?
                        .ok_or_else(|| "null category name".to_owned())?
                        .to_owned(),
                );
            }
            inst.set_debug_logging(f, on != 0, &names)
        })
    })
}

pub unsafe fn setup_experiment<M: FmuModel>(
    i: Comp,
    _tol_defined: fmi2Boolean,
    _tol: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    let f = "fmi2SetupExperiment";
    status2(unsafe {
        run::<M>(i, f, |inst| inst.setup_experiment(f, start, (stop_defined != 0).then_some(stop)))
    })
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(i: Comp) -> fmi2Status {
    let f = "fmi2EnterInitializationMode";
    status2(unsafe { run::<M>(i, f, |inst| inst.enter_initialization(f, None)) })
}

macro_rules! simple {
    ($($fn_name:ident => $c_name:literal, $method:ident;)*) => {$(
        pub unsafe fn $fn_name<M: FmuModel>(i: Comp) -> fmi2Status {
            status2(unsafe { run::<M>(i, $c_name, |inst| inst.$method($c_name)) })
        }
    )*};
}

simple! {
    exit_initialization_mode => "fmi2ExitInitializationMode", exit_initialization;
    terminate => "fmi2Terminate", terminate;
    reset => "fmi2Reset", reset;
    enter_event_mode => "fmi2EnterEventMode", enter_event_mode;
    enter_continuous_time_mode => "fmi2EnterContinuousTimeMode", enter_continuous_time_mode;
}

macro_rules! get_set {
    ($($get:ident, $set:ident, $t:ty, $gname:literal, $sname:literal, $core_get:ident, $core_set:ident;)*) => {$(
        pub unsafe fn $get<M: FmuModel>(i: Comp, vr: Vr, nvr: usize, v: *mut $t) -> fmi2Status {
            status2(unsafe {
                run::<M>(i, $gname, |inst| {
                    let vrs = slice(vr, nvr, "vr")?;
                    let out = slice_mut(v, nvr, "value")?;
                    inst.$core_get($gname, vrs, out)
                })
            })
        }
        pub unsafe fn $set<M: FmuModel>(i: Comp, vr: Vr, nvr: usize, v: *const $t) -> fmi2Status {
            status2(unsafe {
                run::<M>(i, $sname, |inst| {
                    let vrs = slice(vr, nvr, "vr")?;
                    let vals = slice(v, nvr, "value")?;
                    inst.$core_set($sname, vrs, vals)
                })
            })
        }
    )*};
}

get_set! {
    get_real, set_real, f64, "fmi2GetReal", "fmi2SetReal", get_f64, set_f64;
    get_integer, set_integer, i32, "fmi2GetInteger", "fmi2SetInteger", get_i32, set_i32;
}

pub unsafe fn get_boolean<M: FmuModel>(
    i: Comp,
    vr: Vr,
    nvr: usize,
    v: *mut fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2GetBoolean";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(v, nvr, "value")?;
            let mut b = vec![false; nvr];
            let s = inst.get_bool(f, vrs, &mut b)?;
            for (o, x) in out.iter_mut().zip(b) {
                *o = fmi2Boolean::from(x);
            }
            Ok(s)
        })
    })
}

pub unsafe fn set_boolean<M: FmuModel>(
    i: Comp,
    vr: Vr,
    nvr: usize,
    v: *const fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2SetBoolean";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals: Vec<bool> = slice(v, nvr, "value")?.iter().map(|&x| x != 0).collect();
            inst.set_bool(f, vrs, &vals)
        })
    })
}

pub unsafe fn get_string<M: FmuModel>(
    i: Comp,
    vr: Vr,
    nvr: usize,
    v: *mut fmi2String,
) -> fmi2Status {
    let f = "fmi2GetString";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(v, nvr, "value")?;
            inst.get_str(f, vrs, out)
        })
    })
}

pub unsafe fn set_string<M: FmuModel>(
    i: Comp,
    vr: Vr,
    nvr: usize,
    v: *const fmi2String,
) -> fmi2Status {
    let f = "fmi2SetString";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let ptrs = slice(v, nvr, "value")?;
            let mut vals = Vec::with_capacity(nvr);
            for &p in ptrs {
                vals.push(c_str(p, "string value")?.ok_or_else(|| "null string value".to_owned())?);
            }
            inst.set_str(f, vrs, &vals)
        })
    })
}

pub unsafe fn unsupported<M: FmuModel>(i: Comp, fname: &'static str) -> fmi2Status {
    status2(unsafe { run::<M>(i, fname, |inst| inst.unsupported(fname)) })
}

/// fmi2DoStep. A model that asks to terminate makes the step return Discard, and
/// `fmi2GetBooleanStatus(fmi2Terminated)` then reports true (FMI 2.0 §4.2.3).
pub unsafe fn do_step<M: FmuModel>(
    i: Comp,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2DoStep";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.do_step(f, t, h)?;
            Ok(if term { s.max(Status::Discard) } else { s })
        })
    })
}

pub unsafe fn get_status<M: FmuModel>(
    i: Comp,
    _kind: fmi2StatusKind,
    _v: *mut fmi2Status,
) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2GetStatus", |inst| {
            inst.log.info("fmi2GetStatus: no asynchronous step, no status available");
            Ok(Status::Discard)
        })
    })
}

pub unsafe fn get_real_status<M: FmuModel>(
    i: Comp,
    kind: fmi2StatusKind,
    v: *mut fmi2Real,
) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2GetRealStatus", |inst| {
            if kind == c::fmi2LastSuccessfulTime {
                write_out(v, inst.time_s(), "value")?;
                Ok(inst.done())
            } else {
                Ok(Status::Discard)
            }
        })
    })
}

pub unsafe fn get_boolean_status<M: FmuModel>(
    i: Comp,
    kind: fmi2StatusKind,
    v: *mut fmi2Boolean,
) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2GetBooleanStatus", |inst| {
            if kind == c::fmi2Terminated {
                write_out(v, fmi2Boolean::from(inst.terminate_requested()), "value")?;
                Ok(inst.done())
            } else {
                Ok(Status::Discard)
            }
        })
    })
}

pub unsafe fn get_integer_status<M: FmuModel>(
    i: Comp,
    _kind: fmi2StatusKind,
    _v: *mut fmi2Integer,
) -> fmi2Status {
    status2(unsafe { run::<M>(i, "fmi2GetIntegerStatus", |_| Ok(Status::Discard)) })
}

pub unsafe fn get_string_status<M: FmuModel>(
    i: Comp,
    _kind: fmi2StatusKind,
    _v: *mut fmi2String,
) -> fmi2Status {
    status2(unsafe { run::<M>(i, "fmi2GetStringStatus", |_| Ok(Status::Discard)) })
}

pub unsafe fn get_fmu_state<M: FmuModel>(i: Comp, out: *mut fmi2FMUstate) -> fmi2Status {
    let f = "fmi2GetFMUstate";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let s = inst.get_fmu_state(f)?;
            ffi::store_snapshot(inst, out, s)?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn set_fmu_state<M: FmuModel>(i: Comp, state: fmi2FMUstate) -> fmi2Status {
    let f = "fmi2SetFMUstate";
    status2(unsafe { run::<M>(i, f, |inst| inst.set_fmu_state_at(f, state)) })
}

pub unsafe fn free_fmu_state<M: FmuModel>(i: Comp, state: *mut fmi2FMUstate) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2FreeFMUstate", |inst| {
            ffi::free_snapshot(inst, state)?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    i: Comp,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2SerializedFMUstateSize", |inst| {
            let s = inst.fmu_state(state)?;
            write_out(size, Instance::<M>::serialize_snapshot(s).len(), "size")?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    i: Comp,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    status2(unsafe {
        run::<M>(i, "fmi2SerializeFMUstate", |inst| {
            let s = inst.fmu_state(state)?;
            let bytes = Instance::<M>::serialize_snapshot(s);
            if size < bytes.len() {
                return Err(format!("buffer of {size} bytes too small for {} bytes", bytes.len()));
            }
            slice_mut(buf.cast::<u8>(), bytes.len(), "serializedState")?.copy_from_slice(&bytes);
            Ok(inst.done())
        })
    })
}

pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    i: Comp,
    buf: *const fmi2Byte,
    size: usize,
    out: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2DeSerializeFMUstate";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let bytes = slice(buf.cast::<u8>(), size, "serializedState")?;
            let s = inst.deserialize_snapshot(f, bytes)?;
            ffi::store_snapshot(inst, out, s)?;
            Ok(inst.done())
        })
    })
}

// ------------------------------------------------------------------ Model Exchange

pub unsafe fn new_discrete_states<M: FmuModel>(i: Comp, info: *mut fmi2EventInfo) -> fmi2Status {
    let f = "fmi2NewDiscreteStates";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.update_discrete_states(f)?;
            let ev = fmi2EventInfo {
                terminateSimulation: fmi2Boolean::from(term),
                ..fmi2EventInfo::default()
            };
            write_out(info, ev, "eventInfo")?;
            Ok(s)
        })
    })
}

pub unsafe fn completed_integrator_step<M: FmuModel>(
    i: Comp,
    _no_set_prior: fmi2Boolean,
    enter_event: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2CompletedIntegratorStep";
    status2(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.completed_integrator_step(f)?;
            write_out(enter_event, 0, "enterEventMode")?;
            write_out(terminate, fmi2Boolean::from(term), "terminateSimulation")?;
            Ok(s)
        })
    })
}

pub unsafe fn set_time<M: FmuModel>(i: Comp, t: fmi2Real) -> fmi2Status {
    let f = "fmi2SetTime";
    status2(unsafe { run::<M>(i, f, |inst| inst.set_time(f, t)) })
}

pub unsafe fn set_continuous_states<M: FmuModel>(i: Comp, x: *const f64, n: usize) -> fmi2Status {
    let f = "fmi2SetContinuousStates";
    status2(unsafe { run::<M>(i, f, |inst| inst.set_states(f, slice(x, n, "x")?)) })
}

macro_rules! me_array_out {
    ($($fn_name:ident => $c_name:literal, $method:ident;)*) => {$(
        pub unsafe fn $fn_name<M: FmuModel>(i: Comp, x: *mut f64, n: usize) -> fmi2Status {
            status2(unsafe { run::<M>(i, $c_name, |inst| inst.$method($c_name, slice_mut(x, n, "values")?)) })
        }
    )*};
}

me_array_out! {
    get_continuous_states => "fmi2GetContinuousStates", get_states;
    get_derivatives => "fmi2GetDerivatives", get_derivatives;
    get_nominals_of_continuous_states => "fmi2GetNominalsOfContinuousStates", get_nominals;
}

pub unsafe fn get_event_indicators<M: FmuModel>(i: Comp, _x: *mut f64, n: usize) -> fmi2Status {
    let f = "fmi2GetEventIndicators";
    status2(unsafe { run::<M>(i, f, |inst| inst.get_event_indicators(f, n)) })
}
