//! FMI 3.0 entry points, generic over the model. [`crate::export_fmu!`] emits one
//! `#[no_mangle]` shim per C function that calls the function of the same role here.
//! Each converts pointers to slices (checked), then calls the safe core under
//! [`crate::ffi::run`].

#![allow(clippy::missing_safety_doc, missing_docs)]

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};

use uavtrack_fmi_abi::fmi3 as c;
pub use uavtrack_fmi_abi::fmi3::{
    fmi3Boolean, fmi3Byte, fmi3FMUState, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment,
    fmi3Int32, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback, fmi3Status, fmi3String,
    fmi3ValueReference,
};

use crate::ffi::{self, c_str, run, slice, slice_mut, write_out};
use crate::instance::Instance;
use crate::log::{Logger, Sink, Status};
use crate::model::{FmiVersion, FmuModel, InstantiateContext, InterfaceType};

/// The FMI 3.0 status of a [`Status`].
#[must_use]
pub const fn status3(s: Status) -> fmi3Status {
    match s {
        Status::Ok => c::fmi3OK,
        Status::Warning => c::fmi3Warning,
        Status::Discard => c::fmi3Discard,
        Status::Error => c::fmi3Error,
        Status::Fatal => c::fmi3Fatal,
    }
}

type Inst = fmi3Instance;
type Vr = *const fmi3ValueReference;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

#[allow(clippy::too_many_arguments)]
unsafe fn instantiate<M: FmuModel>(
    fname: &str,
    interface: InterfaceType,
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    env: fmi3InstanceEnvironment,
    cb: fmi3LogMessageCallback,
    extra_check: Result<(), String>,
) -> Inst {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let mut log = Logger::new(Sink::Fmi3 { cb, env }, logging_on, M::INFO.log_categories);
        let made = (|| -> Result<(String, String, Option<std::path::PathBuf>), String> {
            extra_check?;
            // SAFETY: the master passes NUL-terminated strings or null.
            let name = unsafe { c_str(name, "instanceName") }?
                .ok_or_else(|| "instanceName is null".to_owned())?;
            let token = unsafe { c_str(token, "instantiationToken") }?
                .ok_or_else(|| "instantiationToken is null".to_owned())?;
            let resource_dir = if resource_path.is_null() {
                None
            } else {
                // SAFETY: non-null and NUL-terminated.
                let bytes = unsafe { std::ffi::CStr::from_ptr(resource_path) }.to_bytes();
                Some(crate::ffi::path_from_bytes(bytes).ok_or_else(|| {
                    "resourcePath is not UTF-8 (needed on this platform)".to_owned()
                })?)
            };
            Ok((name.to_owned(), token.to_owned(), resource_dir))
        })();
        let (name, token, resource_dir) = match made {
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
            fmi_version: FmiVersion::V3,
        };
        match Instance::<M>::instantiate(ctx, &token, log) {
            Ok(i) => ffi::into_raw(i),
            Err((mut log, e)) => {
                log.error(&format!("{fname}: {e}"));
                std::ptr::null_mut()
            }
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_cs<M: FmuModel>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    n_required: usize,
    env: fmi3InstanceEnvironment,
    cb: fmi3LogMessageCallback,
    _intermediate: fmi3IntermediateUpdateCallback,
) -> Inst {
    let check = if event_mode_used {
        Err("eventModeUsed = true, but this FMU has no event mode in Co-Simulation".to_owned())
    } else if n_required > 0 {
        Err("requiredIntermediateVariables given, but this FMU provides no intermediate update"
            .to_owned())
    } else {
        Ok(())
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateCoSimulation",
            InterfaceType::CoSimulation,
            name,
            token,
            resource_path,
            logging_on,
            env,
            cb,
            check,
        )
    }
}

pub unsafe fn instantiate_me<M: FmuModel>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    cb: fmi3LogMessageCallback,
) -> Inst {
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            InterfaceType::ModelExchange,
            name,
            token,
            resource_path,
            logging_on,
            env,
            cb,
            Ok(()),
        )
    }
}

/// Scheduled Execution is not offered: logs and returns null.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_se<M: FmuModel>(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    cb: fmi3LogMessageCallback,
) -> Inst {
    let _ = catch_unwind(|| {
        let mut log = Logger::new(Sink::Fmi3 { cb, env }, logging_on, M::INFO.log_categories);
        log.error(
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not supported by this FMU",
        );
    });
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: FmuModel>(i: Inst) {
    unsafe { ffi::free::<M>(i) }
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    i: Inst,
    on: fmi3Boolean,
    n: usize,
    cats: *const fmi3String,
) -> fmi3Status {
    status3(unsafe {
        run::<M>(i, "fmi3SetDebugLogging", |inst| {
            let cats = slice(cats, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                names.push(
                    c_str(p, "category")?
                        .ok_or_else(|| "null category name".to_owned())?
                        .to_owned(),
                );
            }
            inst.set_debug_logging("fmi3SetDebugLogging", on, &names)
        })
    })
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(
    i: Inst,
    _tol_defined: fmi3Boolean,
    _tol: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> fmi3Status {
    let f = "fmi3EnterInitializationMode";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            inst.enter_initialization(f, Some((start, stop_defined.then_some(stop))))
        })
    })
}

/// Generates the `fn(instance) -> status` entry points.
macro_rules! simple {
    ($($fn_name:ident => $c_name:literal, $method:ident;)*) => {$(
        pub unsafe fn $fn_name<M: FmuModel>(i: Inst) -> fmi3Status {
            status3(unsafe { run::<M>(i, $c_name, |inst| inst.$method($c_name)) })
        }
    )*};
}

simple! {
    exit_initialization_mode => "fmi3ExitInitializationMode", exit_initialization;
    terminate => "fmi3Terminate", terminate;
    reset => "fmi3Reset", reset;
    enter_event_mode => "fmi3EnterEventMode", enter_event_mode;
    enter_continuous_time_mode => "fmi3EnterContinuousTimeMode", enter_continuous_time_mode;
}

/// fmi3EnterStepMode: only reachable from event mode, which this layer's
/// Co-Simulation never enters, so it is an illegal call in every state.
pub unsafe fn enter_step_mode<M: FmuModel>(i: Inst) -> fmi3Status {
    let f = "fmi3EnterStepMode";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            inst.require(f, crate::instance::StateSet::of(&[]))?;
            Ok(Status::Ok)
        })
    })
}

/// Generates getters and setters of the supported types.
macro_rules! get_set {
    ($($get:ident, $set:ident, $t:ty, $gname:literal, $sname:literal, $core_get:ident, $core_set:ident;)*) => {$(
        pub unsafe fn $get<M: FmuModel>(i: Inst, vr: Vr, nvr: usize, v: *mut $t, nv: usize) -> fmi3Status {
            status3(unsafe {
                run::<M>(i, $gname, |inst| {
                    let vrs = slice(vr, nvr, "valueReferences")?;
                    let out = slice_mut(v, nv, "values")?;
                    inst.$core_get($gname, vrs, out)
                })
            })
        }
        pub unsafe fn $set<M: FmuModel>(i: Inst, vr: Vr, nvr: usize, v: *const $t, nv: usize) -> fmi3Status {
            status3(unsafe {
                run::<M>(i, $sname, |inst| {
                    let vrs = slice(vr, nvr, "valueReferences")?;
                    let vals = slice(v, nv, "values")?;
                    inst.$core_set($sname, vrs, vals)
                })
            })
        }
    )*};
}

get_set! {
    get_float64, set_float64, f64, "fmi3GetFloat64", "fmi3SetFloat64", get_f64, set_f64;
    get_int32, set_int32, i32, "fmi3GetInt32", "fmi3SetInt32", get_i32, set_i32;
}

pub unsafe fn get_boolean<M: FmuModel>(
    i: Inst,
    vr: Vr,
    nvr: usize,
    v: *mut bool,
    nv: usize,
) -> fmi3Status {
    let f = "fmi3GetBoolean";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(v, nv, "values")?;
            inst.get_bool(f, vrs, out)
        })
    })
}

pub unsafe fn set_boolean<M: FmuModel>(
    i: Inst,
    vr: Vr,
    nvr: usize,
    v: *const bool,
    nv: usize,
) -> fmi3Status {
    let f = "fmi3SetBoolean";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            // Read as bytes: a C bool other than 0/1 must not become an invalid Rust bool.
            let raw = slice(v.cast::<u8>(), nv, "values")?;
            let vals: Vec<bool> = raw.iter().map(|&b| b != 0).collect();
            inst.set_bool(f, vrs, &vals)
        })
    })
}

pub unsafe fn get_string<M: FmuModel>(
    i: Inst,
    vr: Vr,
    nvr: usize,
    v: *mut fmi3String,
    nv: usize,
) -> fmi3Status {
    let f = "fmi3GetString";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(v, nv, "values")?;
            inst.get_str(f, vrs, out)
        })
    })
}

pub unsafe fn set_string<M: FmuModel>(
    i: Inst,
    vr: Vr,
    nvr: usize,
    v: *const fmi3String,
    nv: usize,
) -> fmi3Status {
    let f = "fmi3SetString";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let ptrs = slice(v, nv, "values")?;
            let mut vals = Vec::with_capacity(nv);
            for &p in ptrs {
                vals.push(c_str(p, "string value")?.ok_or_else(|| "null string value".to_owned())?);
            }
            inst.set_str(f, vrs, &vals)
        })
    })
}

/// Getters/setters of a type no variable has (Float32, Int8, ..., Binary, Clock).
pub unsafe fn no_type<M: FmuModel>(
    i: Inst,
    fname: &'static str,
    ty: &'static str,
    vr: Vr,
    nvr: usize,
) -> fmi3Status {
    status3(unsafe {
        run::<M>(i, fname, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            inst.no_variables_of_type(fname, ty, vrs)
        })
    })
}

/// A function this layer does not implement: logs "not supported", returns Error.
pub unsafe fn unsupported<M: FmuModel>(i: Inst, fname: &'static str) -> fmi3Status {
    status3(unsafe { run::<M>(i, fname, |inst| inst.unsupported(fname)) })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: FmuModel>(
    i: Inst,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_time: *mut f64,
) -> fmi3Status {
    let f = "fmi3DoStep";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.do_step(f, t, h)?;
            write_out(event_needed, false, "eventHandlingNeeded")?;
            write_out(terminate, term, "terminateSimulation")?;
            write_out(early_return, false, "earlyReturn")?;
            write_out(last_time, inst.time_s(), "lastSuccessfulTime")?;
            Ok(s)
        })
    })
}

pub unsafe fn get_fmu_state<M: FmuModel>(i: Inst, out: *mut fmi3FMUState) -> fmi3Status {
    let f = "fmi3GetFMUState";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let s = inst.get_fmu_state(f)?;
            ffi::store_snapshot(inst, out, s)?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn set_fmu_state<M: FmuModel>(i: Inst, state: fmi3FMUState) -> fmi3Status {
    let f = "fmi3SetFMUState";
    status3(unsafe { run::<M>(i, f, |inst| inst.set_fmu_state_at(f, state)) })
}

pub unsafe fn free_fmu_state<M: FmuModel>(i: Inst, state: *mut fmi3FMUState) -> fmi3Status {
    let f = "fmi3FreeFMUState";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            ffi::free_snapshot(inst, state)?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    i: Inst,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = "fmi3SerializedFMUStateSize";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let s = inst.fmu_state(state)?;
            write_out(size, Instance::<M>::serialize_snapshot(s).len(), "size")?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    i: Inst,
    state: fmi3FMUState,
    buf: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = "fmi3SerializeFMUState";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let s = inst.fmu_state(state)?;
            let bytes = Instance::<M>::serialize_snapshot(s);
            if size < bytes.len() {
                return Err(format!("buffer of {size} bytes too small for {} bytes", bytes.len()));
            }
            slice_mut(buf, bytes.len(), "serializedState")?.copy_from_slice(&bytes);
            Ok(inst.done())
        })
    })
}

pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    i: Inst,
    buf: *const fmi3Byte,
    size: usize,
    out: *mut fmi3FMUState,
) -> fmi3Status {
    let f = "fmi3DeserializeFMUState";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let bytes = slice(buf, size, "serializedState")?;
            let s = inst.deserialize_snapshot(f, bytes)?;
            ffi::store_snapshot(inst, out, s)?;
            Ok(inst.done())
        })
    })
}

// ------------------------------------------------------------------ Model Exchange

pub unsafe fn set_time<M: FmuModel>(i: Inst, t: fmi3Float64) -> fmi3Status {
    let f = "fmi3SetTime";
    status3(unsafe { run::<M>(i, f, |inst| inst.set_time(f, t)) })
}

pub unsafe fn set_continuous_states<M: FmuModel>(i: Inst, x: *const f64, n: usize) -> fmi3Status {
    let f = "fmi3SetContinuousStates";
    status3(unsafe { run::<M>(i, f, |inst| inst.set_states(f, slice(x, n, "continuousStates")?)) })
}

macro_rules! me_array_out {
    ($($fn_name:ident => $c_name:literal, $method:ident;)*) => {$(
        pub unsafe fn $fn_name<M: FmuModel>(i: Inst, x: *mut f64, n: usize) -> fmi3Status {
            status3(unsafe { run::<M>(i, $c_name, |inst| inst.$method($c_name, slice_mut(x, n, "values")?)) })
        }
    )*};
}

me_array_out! {
    get_continuous_states => "fmi3GetContinuousStates", get_states;
    get_continuous_state_derivatives => "fmi3GetContinuousStateDerivatives", get_derivatives;
    get_nominals_of_continuous_states => "fmi3GetNominalsOfContinuousStates", get_nominals;
}

pub unsafe fn get_event_indicators<M: FmuModel>(i: Inst, _x: *mut f64, n: usize) -> fmi3Status {
    let f = "fmi3GetEventIndicators";
    status3(unsafe { run::<M>(i, f, |inst| inst.get_event_indicators(f, n)) })
}

pub unsafe fn get_number_of_continuous_states<M: FmuModel>(i: Inst, n: *mut usize) -> fmi3Status {
    status3(unsafe {
        run::<M>(i, "fmi3GetNumberOfContinuousStates", |inst| {
            write_out(n, inst.n_states(), "nContinuousStates")?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn get_number_of_event_indicators<M: FmuModel>(i: Inst, n: *mut usize) -> fmi3Status {
    status3(unsafe {
        run::<M>(i, "fmi3GetNumberOfEventIndicators", |inst| {
            write_out(n, 0, "nEventIndicators")?;
            Ok(inst.done())
        })
    })
}

pub unsafe fn completed_integrator_step<M: FmuModel>(
    i: Inst,
    _no_set_prior: fmi3Boolean,
    enter_event: *mut bool,
    terminate: *mut bool,
) -> fmi3Status {
    let f = "fmi3CompletedIntegratorStep";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.completed_integrator_step(f)?;
            write_out(enter_event, false, "enterEventMode")?;
            write_out(terminate, term, "terminateSimulation")?;
            Ok(s)
        })
    })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: FmuModel>(
    i: Inst,
    need_update: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_defined: *mut bool,
    next_time: *mut f64,
) -> fmi3Status {
    let f = "fmi3UpdateDiscreteStates";
    status3(unsafe {
        run::<M>(i, f, |inst| {
            let (s, term) = inst.update_discrete_states(f)?;
            write_out(need_update, false, "discreteStatesNeedUpdate")?;
            write_out(terminate, term, "terminateSimulation")?;
            write_out(nominals_changed, false, "nominalsOfContinuousStatesChanged")?;
            write_out(values_changed, false, "valuesOfContinuousStatesChanged")?;
            write_out(next_defined, false, "nextEventTimeDefined")?;
            // nextEventTime is only meaningful when defined; may be left untouched.
            let _ = next_time;
            Ok(s)
        })
    })
}
