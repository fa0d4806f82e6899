//! The C boundary of the import side: an FMU's shared library loaded with `libloading`,
//! its functions resolved with the types of `uavtrack-fmi-abi`, one Co-Simulation
//! instance per [`Instance3`] / [`Instance2`], and the log callbacks. The only `unsafe`
//! code of the master is here; everything above it is safe.
//!
//! Soundness rests on three rules, each kept in this file:
//!
//! - a function pointer is called only while the [`libloading::Library`] it came from is
//!   loaded (the library is a field of the same struct, dropped after `FreeInstance`);
//! - every array handed to the FMU has the length the call says (checked before the call);
//! - the log environment handed to the FMU (a boxed [`LogEnv`]) lives, at a fixed address,
//!   until the instance is freed; the callbacks only lock its mutex and never unwind.
//!
//! # Log messages
//!
//! FMI 3.0's `logMessage` callback is [`log3`]. FMI 2.0's `logger` is C-variadic (a
//! `printf` format and its arguments), which stable Rust cannot define: `csrc/fmi2_logger.c`
//! (compiled by `build.rs` with the system C compiler) formats the message with
//! `vsnprintf` and calls the [`LogEnv::fmi2_sink`] that is the first field of the
//! environment. The export layer logs `("%s", message)`, so the text arrives unchanged.

#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::sync::Mutex;

use libloading::Library;
use uavtrack_fmi_abi::{fmi2 as f2, fmi3 as f3};

use super::{LogMessage, MAX_MESSAGES};

/// `F` of an `Option<F>`: the function-pointer type inside a `…TYPE` of the ABI crate.
trait FnOf {
    type F: Copy;
}
impl<F: Copy> FnOf for Option<F> {
    type F = F;
}

/// A loading failure: the library, a symbol, or the instantiation itself.
#[derive(Debug)]
pub(super) enum Failure {
    /// The library cannot be loaded or lacks a function: what and why.
    Load(String),
    /// The instantiate function returned null.
    Instantiate {
        /// `fmi3InstantiateCoSimulation` or `fmi2Instantiate`.
        call: &'static str,
        /// What the FMU logged meanwhile.
        messages: Vec<LogMessage>,
    },
}

// ------------------------------------------------------------------ log messages

/// The environment of one instance: the FMI 2.0 sink the C shim calls (first, `repr(C)`:
/// the shim reads only this field) and the messages not yet collected.
#[repr(C)]
pub(super) struct LogEnv {
    fmi2_sink: unsafe extern "C" fn(
        env: *mut c_void,
        instance_name: *const c_char,
        status: c_uint,
        category: *const c_char,
        message: *const c_char,
    ),
    pending: Mutex<Vec<LogMessage>>,
}

impl LogEnv {
    fn new() -> Box<Self> {
        Box::new(Self { fmi2_sink: log2, pending: Mutex::new(Vec::new()) })
    }

    fn as_env(&self) -> *mut c_void {
        std::ptr::from_ref(self).cast_mut().cast()
    }

    fn push(&self, level: &str, category: *const c_char, message: *const c_char) {
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU passes NUL-terminated strings valid during the callback.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let m = LogMessage {
            level: level.to_owned(),
            category: text(category),
            message: text(message),
        };
        let mut v = self.pending.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if v.len() >= MAX_MESSAGES {
            v.remove(0);
        }
        v.push(m);
    }

    fn take(&self) -> Vec<LogMessage> {
        std::mem::take(&mut *self.pending.lock().unwrap_or_else(std::sync::PoisonError::into_inner))
    }
}

/// The level of a log message from its status (`Info` for OK).
fn level(status: c_uint, pending: bool) -> String {
    match status {
        0 => "Info".to_owned(),
        _ => status_name(status, pending),
    }
}

/// The name of a status; `pending` says whether 5 is FMI 2.0's `fmi2Pending`.
pub(super) fn status_name(status: c_uint, pending: bool) -> String {
    match status {
        0 => "OK".to_owned(),
        1 => "Warning".to_owned(),
        2 => "Discard".to_owned(),
        3 => "Error".to_owned(),
        4 => "Fatal".to_owned(),
        5 if pending => "Pending".to_owned(),
        s => format!("status {s}, which is no FMI status"),
    }
}

/// FMI 3.0 `logMessage`.
unsafe extern "C" fn log3(
    env: f3::fmi3InstanceEnvironment,
    status: f3::fmi3Status,
    category: f3::fmi3String,
    message: f3::fmi3String,
) {
    if env.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the environment is the `LogEnv` this instance was created with, alive
        // until after `fmi3FreeInstance`.
        let env = unsafe { &*env.cast::<LogEnv>() };
        env.push(&level(status, false), category, message);
    }));
}

/// FMI 2.0: the finished message from `csrc/fmi2_logger.c`.
unsafe extern "C" fn log2(
    env: *mut c_void,
    _instance_name: *const c_char,
    status: c_uint,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as in `log3` (the shim passes the component environment through).
        let env = unsafe { &*env.cast::<LogEnv>() };
        env.push(&level(status, true), category, message);
    }));
}

unsafe extern "C" {
    /// `csrc/fmi2_logger.c`: an `fmi2CallbackLogger`.
    fn uavtrack_fmi2_logger(
        component_environment: f2::fmi2ComponentEnvironment,
        instance_name: f2::fmi2String,
        status: f2::fmi2Status,
        category: f2::fmi2String,
        message: f2::fmi2String,
        ...
    );
    /// The C library's `calloc`, as `fmi2CallbackAllocateMemory`.
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    /// The C library's `free`, as `fmi2CallbackFreeMemory`.
    fn free(obj: *mut c_void);
}

/// `csrc/fmi2_logger.c` as an `fmi2CallbackLogger` (see [`super::fmi2_logger_shim`]).
pub(super) fn fmi2_logger_shim() -> f2::fmi2CallbackLogger {
    Some(uavtrack_fmi2_logger)
}

// ------------------------------------------------------------------ loading

fn open(lib: &Path, shown: &str) -> Result<Library, Failure> {
    // SAFETY: loading runs the library's initializers; an FMU binary is trusted code by
    // the nature of co-simulation (the master runs it anyway). RTLD_LOCAL (the default of
    // libloading on Unix) keeps the FMI symbols of different FMUs apart.
    unsafe { Library::new(lib) }
        .map_err(|e| Failure::Load(format!("{shown}: cannot be loaded: {e}")))
}

/// One symbol as the function type `T` (an `Option<fn>` of the ABI crate).
fn symbol<T: FnOf>(lib: &Library, shown: &str, name: &str) -> Result<T::F, Failure> {
    let missing = |e: String| Failure::Load(format!("{shown}: no function {name} ({e})"));
    // SAFETY: `T` is the type the FMI standard gives this symbol (uavtrack-fmi-abi, checked
    // against the official headers); the pointer is used only while `lib` is loaded.
    let f: Option<T::F> = unsafe { lib.get::<Option<T::F>>(name.as_bytes()) }
        .map(|s| *s)
        .map_err(|e| missing(e.to_string()))?;
    f.ok_or_else(|| missing("a null symbol".to_owned()))
}

/// The version string a binary reports (`fmi3GetVersion` / `fmi2GetVersion`).
fn version_string(f: unsafe extern "C" fn() -> *const c_char) -> String {
    // SAFETY: a function of the loaded library, no arguments; it returns a static string.
    let p = unsafe { f() };
    if p.is_null() {
        return "(null)".to_owned();
    }
    // SAFETY: non-null, NUL-terminated static string.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// Declares a table of FMI functions: each field the function type of one symbol.
macro_rules! api {
    ($(#[$doc:meta])* $api:ident, $m:ident { $($field:ident: $ty:ident = $sym:literal,)* }) => {
        $(#[$doc])*
        struct $api {
            $( $field: <$m::$ty as FnOf>::F, )*
            // Last: unloaded only after every pointer above is dead.
            _lib: Library,
        }

        impl $api {
            fn load(lib: Library, shown: &str) -> Result<Self, Failure> {
                Ok(Self {
                    $( $field: symbol::<$m::$ty>(&lib, shown, $sym)?, )*
                    _lib: lib,
                })
            }
        }
    };
}

api!(
    /// The FMI 3.0 Co-Simulation functions the master calls.
    Api3, f3 {
        get_version: fmi3GetVersionTYPE = "fmi3GetVersion",
        instantiate: fmi3InstantiateCoSimulationTYPE = "fmi3InstantiateCoSimulation",
        free_instance: fmi3FreeInstanceTYPE = "fmi3FreeInstance",
        enter_initialization_mode: fmi3EnterInitializationModeTYPE = "fmi3EnterInitializationMode",
        exit_initialization_mode: fmi3ExitInitializationModeTYPE = "fmi3ExitInitializationMode",
        terminate: fmi3TerminateTYPE = "fmi3Terminate",
        do_step: fmi3DoStepTYPE = "fmi3DoStep",
        get_float64: fmi3GetFloat64TYPE = "fmi3GetFloat64",
        set_float64: fmi3SetFloat64TYPE = "fmi3SetFloat64",
        get_int32: fmi3GetInt32TYPE = "fmi3GetInt32",
        set_int32: fmi3SetInt32TYPE = "fmi3SetInt32",
        get_boolean: fmi3GetBooleanTYPE = "fmi3GetBoolean",
        set_boolean: fmi3SetBooleanTYPE = "fmi3SetBoolean",
        get_string: fmi3GetStringTYPE = "fmi3GetString",
        set_string: fmi3SetStringTYPE = "fmi3SetString",
    }
);

api!(
    /// The FMI 2.0 Co-Simulation functions the master calls.
    Api2, f2 {
        get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
        instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
        free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
        setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
        enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
        exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
        terminate: fmi2TerminateTYPE = "fmi2Terminate",
        do_step: fmi2DoStepTYPE = "fmi2DoStep",
        get_real: fmi2GetRealTYPE = "fmi2GetReal",
        set_real: fmi2SetRealTYPE = "fmi2SetReal",
        get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
        set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
        get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
        set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
        get_string: fmi2GetStringTYPE = "fmi2GetString",
        set_string: fmi2SetStringTYPE = "fmi2SetString",
    }
);

fn check_version(
    f: unsafe extern "C" fn() -> *const c_char,
    major: &str,
    shown: &str,
    call: &str,
) -> Result<(), Failure> {
    let v = version_string(f);
    if v.split('.').next() == Some(major) {
        Ok(())
    } else {
        Err(Failure::Load(format!("{shown}: {call}() returns \"{v}\", not {major}.0")))
    }
}

fn c_string(s: &str, what: &str) -> Result<CString, Failure> {
    CString::new(s).map_err(|_| Failure::Load(format!("the {what} contains a NUL byte")))
}

/// A status as a result: OK and Warning are success.
fn ok(status: c_uint, pending: bool) -> Result<(), String> {
    match status {
        0 | 1 => Ok(()),
        s => Err(status_name(s, pending)),
    }
}

fn same_len(vrs: usize, values: usize) -> Result<(), String> {
    if vrs == values {
        Ok(())
    } else {
        Err(format!("not called: {values} values for {vrs} value references"))
    }
}

// ------------------------------------------------------------------ FMI 3.0

/// One FMI 3.0 Co-Simulation instance; freed when dropped.
pub(super) struct Instance3 {
    ptr: f3::fmi3Instance,
    api: Api3,
    // After `api`: the FMU may log until `fmi3FreeInstance` returns.
    log: Box<LogEnv>,
}

impl Instance3 {
    /// Loads `lib` (shown as `shown` in errors) and instantiates it for Co-Simulation with
    /// logging on, visible = false, no event mode, no early return.
    pub(super) fn instantiate(
        lib: &Path,
        shown: &str,
        name: &str,
        token: &str,
        resource_path: &str,
    ) -> Result<Self, Failure> {
        let api = Api3::load(open(lib, shown)?, shown)?;
        check_version(api.get_version, "3", shown, "fmi3GetVersion")?;
        let (name, token, res) = (
            c_string(name, "instance name")?,
            c_string(token, "instantiation token")?,
            c_string(resource_path, "resource path")?,
        );
        let log = LogEnv::new();
        // SAFETY: the function of the loaded library with its declared type; the strings
        // live until the call returns (the FMU copies them); no intermediate variables
        // (null, 0); the environment outlives the instance (see `Instance3::drop`).
        let ptr = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                true,
                false,
                false,
                std::ptr::null(),
                0,
                log.as_env(),
                Some(log3),
                None,
            )
        };
        if ptr.is_null() {
            return Err(Failure::Instantiate {
                call: "fmi3InstantiateCoSimulation",
                messages: log.take(),
            });
        }
        Ok(Self { ptr, api, log })
    }

    /// The messages logged since the last call.
    pub(super) fn take_messages(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    pub(super) fn enter_initialization_mode(&mut self, start_s: f64) -> Result<(), String> {
        // SAFETY: a live instance of this library (also for every call below).
        ok(
            unsafe {
                (self.api.enter_initialization_mode)(self.ptr, false, 0.0, start_s, false, 0.0)
            },
            false,
        )
    }

    pub(super) fn exit_initialization_mode(&mut self) -> Result<(), String> {
        ok(unsafe { (self.api.exit_initialization_mode)(self.ptr) }, false)
    }

    pub(super) fn terminate(&mut self) -> Result<(), String> {
        ok(unsafe { (self.api.terminate)(self.ptr) }, false)
    }

    /// One step; on success `(terminateSimulation, earlyReturn, lastSuccessfulTime)`.
    pub(super) fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(bool, bool, f64), String> {
        let (mut event, mut term, mut early, mut last) = (false, false, false, t_s);
        // SAFETY: the four out pointers are to locals.
        let s = unsafe {
            (self.api.do_step)(
                self.ptr, t_s, h_s, true, &mut event, &mut term, &mut early, &mut last,
            )
        };
        ok(s, false).map(|()| (term, early, last))
    }

    pub(super) fn set_f64(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        // SAFETY: both arrays with the lengths passed (also for the setters and getters below).
        ok(
            unsafe {
                (self.api.set_float64)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
            },
            false,
        )
    }

    pub(super) fn get_f64(&mut self, vrs: &[u32], v: &mut [f64]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(
            unsafe {
                (self.api.get_float64)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
            },
            false,
        )
    }

    pub(super) fn set_i32(&mut self, vrs: &[u32], v: &[i32]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(
            unsafe { (self.api.set_int32)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) },
            false,
        )
    }

    pub(super) fn get_i32(&mut self, vrs: &[u32], v: &mut [i32]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(
            unsafe {
                (self.api.get_int32)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
            },
            false,
        )
    }

    pub(super) fn set_bool(&mut self, vrs: &[u32], v: &[bool]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(
            unsafe {
                (self.api.set_boolean)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
            },
            false,
        )
    }

    pub(super) fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), String> {
        same_len(vrs.len(), out.len())?;
        // Read as bytes: a C `bool` other than 0 or 1 would be undefined behaviour in Rust.
        let mut v = vec![0u8; out.len()];
        ok(
            unsafe {
                (self.api.get_boolean)(
                    self.ptr,
                    vrs.as_ptr(),
                    vrs.len(),
                    v.as_mut_ptr().cast(),
                    v.len(),
                )
            },
            false,
        )?;
        for (o, x) in out.iter_mut().zip(v) {
            *o = match x {
                0 => false,
                1 => true,
                x => return Err(format!("{x}, which is no fmi3Boolean")),
            };
        }
        Ok(())
    }

    pub(super) fn set_str(&mut self, vrs: &[u32], v: &[CString]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        let p: Vec<f3::fmi3String> = v.iter().map(|s| s.as_ptr()).collect();
        ok(
            unsafe {
                (self.api.set_string)(self.ptr, vrs.as_ptr(), vrs.len(), p.as_ptr(), p.len())
            },
            false,
        )
    }

    pub(super) fn get_str(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), String> {
        same_len(vrs.len(), out.len())?;
        let mut p: Vec<f3::fmi3String> = vec![std::ptr::null(); out.len()];
        ok(
            unsafe {
                (self.api.get_string)(self.ptr, vrs.as_ptr(), vrs.len(), p.as_mut_ptr(), p.len())
            },
            false,
        )?;
        copy_strings(&p, out)
    }
}

impl Drop for Instance3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once; the library is still loaded.
        unsafe { (self.api.free_instance)(self.ptr) };
    }
}

/// Copies the strings an FMU returned (valid only until its next call).
fn copy_strings(p: &[*const c_char], out: &mut [String]) -> Result<(), String> {
    for (o, &s) in out.iter_mut().zip(p) {
        if s.is_null() {
            return Err("a null string pointer".to_owned());
        }
        // SAFETY: non-null, NUL-terminated, valid until the FMU's next call.
        *o = unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned();
    }
    Ok(())
}

// ------------------------------------------------------------------ FMI 2.0

/// One FMI 2.0 Co-Simulation instance; freed when dropped.
pub(super) struct Instance2 {
    ptr: f2::fmi2Component,
    api: Api2,
    // Kept for the instance's lifetime (FMI 2.0.0 allowed an FMU to keep the pointer).
    _callbacks: Box<f2::fmi2CallbackFunctions>,
    log: Box<LogEnv>,
}

impl Instance2 {
    /// Loads `lib` and instantiates it for Co-Simulation with logging on, visible = false.
    pub(super) fn instantiate(
        lib: &Path,
        shown: &str,
        name: &str,
        guid: &str,
        resource_uri: &str,
    ) -> Result<Self, Failure> {
        let api = Api2::load(open(lib, shown)?, shown)?;
        check_version(api.get_version, "2", shown, "fmi2GetVersion")?;
        let (name, guid, res) = (
            c_string(name, "instance name")?,
            c_string(guid, "guid")?,
            c_string(resource_uri, "resource location")?,
        );
        let log = LogEnv::new();
        let callbacks = Box::new(f2::fmi2CallbackFunctions {
            logger: Some(uavtrack_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: log.as_env(),
        });
        // SAFETY: as for FMI 3.0; the callbacks struct and the environment outlive the
        // instance.
        let ptr = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                f2::fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &raw const *callbacks,
                f2::fmi2False,
                f2::fmi2True,
            )
        };
        if ptr.is_null() {
            return Err(Failure::Instantiate { call: "fmi2Instantiate", messages: log.take() });
        }
        Ok(Self { ptr, api, _callbacks: callbacks, log })
    }

    /// The messages logged since the last call.
    pub(super) fn take_messages(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    pub(super) fn setup_experiment(&mut self, start_s: f64) -> Result<(), String> {
        // SAFETY: a live instance of this library (also for every call below).
        ok(
            unsafe {
                (self.api.setup_experiment)(
                    self.ptr,
                    f2::fmi2False,
                    0.0,
                    start_s,
                    f2::fmi2False,
                    0.0,
                )
            },
            true,
        )
    }

    pub(super) fn enter_initialization_mode(&mut self) -> Result<(), String> {
        ok(unsafe { (self.api.enter_initialization_mode)(self.ptr) }, true)
    }

    pub(super) fn exit_initialization_mode(&mut self) -> Result<(), String> {
        ok(unsafe { (self.api.exit_initialization_mode)(self.ptr) }, true)
    }

    pub(super) fn terminate(&mut self) -> Result<(), String> {
        ok(unsafe { (self.api.terminate)(self.ptr) }, true)
    }

    pub(super) fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), String> {
        ok(unsafe { (self.api.do_step)(self.ptr, t_s, h_s, f2::fmi2True) }, true)
    }

    pub(super) fn set_f64(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        // SAFETY: `v` has one value per value reference (also for the calls below).
        ok(unsafe { (self.api.set_real)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr()) }, true)
    }

    pub(super) fn get_f64(&mut self, vrs: &[u32], v: &mut [f64]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(unsafe { (self.api.get_real)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }, true)
    }

    pub(super) fn set_i32(&mut self, vrs: &[u32], v: &[i32]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(unsafe { (self.api.set_integer)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr()) }, true)
    }

    pub(super) fn get_i32(&mut self, vrs: &[u32], v: &mut [i32]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        ok(
            unsafe { (self.api.get_integer)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            true,
        )
    }

    pub(super) fn set_bool(&mut self, vrs: &[u32], v: &[bool]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        let v: Vec<f2::fmi2Boolean> = v.iter().map(|&b| f2::fmi2Boolean::from(b)).collect();
        ok(unsafe { (self.api.set_boolean)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr()) }, true)
    }

    /// Gets booleans; a value other than 0 or 1 is an error.
    pub(super) fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), String> {
        same_len(vrs.len(), out.len())?;
        let mut v: Vec<f2::fmi2Boolean> = vec![-1; out.len()];
        ok(
            unsafe { (self.api.get_boolean)(self.ptr, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            true,
        )?;
        for (o, x) in out.iter_mut().zip(v) {
            *o = match x {
                0 => false,
                1 => true,
                x => return Err(format!("{x}, which is no fmi2Boolean")),
            };
        }
        Ok(())
    }

    pub(super) fn set_str(&mut self, vrs: &[u32], v: &[CString]) -> Result<(), String> {
        same_len(vrs.len(), v.len())?;
        let p: Vec<f2::fmi2String> = v.iter().map(|s| s.as_ptr()).collect();
        ok(unsafe { (self.api.set_string)(self.ptr, vrs.as_ptr(), vrs.len(), p.as_ptr()) }, true)
    }

    pub(super) fn get_str(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), String> {
        same_len(vrs.len(), out.len())?;
        let mut p: Vec<f2::fmi2String> = vec![std::ptr::null(); out.len()];
        ok(
            unsafe { (self.api.get_string)(self.ptr, vrs.as_ptr(), vrs.len(), p.as_mut_ptr()) },
            true,
        )?;
        copy_strings(&p, out)
    }
}

impl Drop for Instance2 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once; the library is still loaded.
        unsafe { (self.api.free_instance)(self.ptr) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_c_shim_formats_and_forwards_fmi2_messages() {
        let env = LogEnv::new();
        let cat = c"logStatusError";
        let pct = c"%d%% of %s";
        let arg = c"it";
        // SAFETY: the shim with the argument list its format needs.
        unsafe {
            uavtrack_fmi2_logger(
                env.as_env(),
                c"inst".as_ptr(),
                f2::fmi2Error,
                cat.as_ptr(),
                c"%s".as_ptr(),
                c"100% exact".as_ptr(),
            );
            uavtrack_fmi2_logger(
                env.as_env(),
                c"inst".as_ptr(),
                f2::fmi2OK,
                cat.as_ptr(),
                pct.as_ptr(),
                7 as std::ffi::c_int,
                arg.as_ptr(),
            );
            uavtrack_fmi2_logger(
                std::ptr::null_mut(),
                c"inst".as_ptr(),
                f2::fmi2OK,
                cat.as_ptr(),
                c"dropped".as_ptr(),
            );
        }
        let long = "x".repeat(5000);
        let long_c = CString::new(long.clone()).unwrap();
        // SAFETY: as above.
        unsafe {
            uavtrack_fmi2_logger(
                env.as_env(),
                std::ptr::null(),
                f2::fmi2Warning,
                std::ptr::null(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
        }
        let m = env.take();
        assert_eq!(m.len(), 3);
        assert_eq!(
            (m[0].level.as_str(), m[0].category.as_str(), m[0].message.as_str()),
            ("Error", "logStatusError", "100% exact")
        );
        assert_eq!((m[1].level.as_str(), m[1].message.as_str()), ("Info", "7% of it"));
        assert_eq!((m[2].level.as_str(), m[2].category.as_str()), ("Warning", ""));
        assert_eq!(m[2].message, long, "longer than the shim's stack buffer");
    }

    #[test]
    fn at_most_max_messages_are_pending() {
        let env = LogEnv::new();
        for i in 0..MAX_MESSAGES + 5 {
            let c = CString::new(i.to_string()).unwrap();
            env.push("Info", c"c".as_ptr(), c.as_ptr());
        }
        let m = env.take();
        assert_eq!(m.len(), MAX_MESSAGES);
        assert_eq!(m[0].message, "5");
        assert!(env.take().is_empty());
    }
}
