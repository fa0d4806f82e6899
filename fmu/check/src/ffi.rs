//! The C boundary of the checker: an FMU binary loaded with `libloading`, every function
//! looked up by name with its type from `uavtrack-fmi-abi` when it is called (so a missing
//! function is a reported result, not a load failure), one instance of either FMI version
//! and either interface per [`Inst`]. The checker's only `unsafe` code is here.
//!
//! The master's importer (`uavtrack-master`) only knows FMI Co-Simulation and the four
//! types it needs; the checker also calls Model Exchange, FMU state, serialization and
//! reset, so it has this thin layer of its own. It reuses the importer's archive
//! extraction, platform directory and FMI 2.0 logger shim (`uavtrack_master::fmu`).
//!
//! Soundness: a function pointer is called only while its [`Lib`] is loaded (an [`Inst`]
//! borrows its `Lib`); every array handed to the FMU has the length the call says; the log
//! environment and the FMI 2.0 callback struct are boxed and live until the instance is
//! freed. What an FMU does inside a call is its own business: a crash there takes the
//! process down, which is why the dynamic checks run in a child process.

#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_uint, c_void};
use std::path::Path;
use std::sync::Mutex;

use libloading::Library;
use uavtrack_fmi_abi::{fmi2 as f2, fmi3 as f3};

/// `F` of an `Option<F>`: the function-pointer type inside a `…TYPE` of the ABI crate.
trait FnOf {
    type F: Copy;
}
impl<F: Copy> FnOf for Option<F> {
    type F = F;
}

/// A status (0 OK … 4 Fatal) or why the call was not made (a missing function).
pub type R<T = ()> = Result<(u32, T), String>;

/// A loaded FMU binary.
pub struct Lib {
    lib: Library,
    /// FMI 3.0 (else 2.0).
    pub v3: bool,
}

impl Lib {
    /// Loads the shared library.
    ///
    /// # Errors
    /// The loader's message.
    pub fn open(path: &Path, v3: bool) -> Result<Self, String> {
        // SAFETY: loading runs the library's initializers; an FMU binary is trusted code by
        // the nature of co-simulation, and the dynamic checks run it in a child process.
        let lib = unsafe { Library::new(path) }.map_err(|e| e.to_string())?;
        Ok(Self { lib, v3 })
    }

    /// Whether the library exports `name`.
    #[must_use]
    pub fn has(&self, name: &str) -> bool {
        // SAFETY: only the address is looked at, never called.
        unsafe { self.lib.get::<*const c_void>(name.as_bytes()) }.is_ok_and(|p| !p.is_null())
    }

    fn sym<T: FnOf>(&self, name: &str) -> Result<T::F, String> {
        // SAFETY: `T` is the type the standard gives this symbol (uavtrack-fmi-abi); the
        // pointer is used only while `self` is loaded (callers borrow `self`).
        let f: Option<T::F> = unsafe { self.lib.get::<Option<T::F>>(name.as_bytes()) }
            .map(|s| *s)
            .map_err(|_| format!("the binary does not export {name}"))?;
        f.ok_or_else(|| format!("the binary exports {name} as a null symbol"))
    }
}

macro_rules! sym {
    ($lib:expr, $m:ident :: $ty:ident, $name:literal) => {
        $lib.sym::<$m::$ty>($name)?
    };
}

// ------------------------------------------------------------------ log messages

/// Log environment of an instance: the FMI 2.0 sink first (`repr(C)`, the importer's C shim
/// reads only that field), then the messages.
#[repr(C)]
struct Env {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_uint, *const c_char, *const c_char),
    messages: Mutex<Vec<String>>,
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid during the callback.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

impl Env {
    fn push(&self, status: c_uint, category: *const c_char, message: *const c_char) {
        let mut v = self.messages.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if v.len() >= 50 {
            v.remove(0);
        }
        v.push(format!("[{} {}] {}", status_name(status), text(category), text(message)));
    }
}

unsafe extern "C" fn sink2(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_uint,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: the environment is the boxed `Env` of a live instance.
        let env = unsafe { &*env.cast::<Env>() };
        env.push(status, category, message);
    }));
}

unsafe extern "C" fn log3(
    env: *mut c_void,
    status: f3::fmi3Status,
    category: f3::fmi3String,
    message: f3::fmi3String,
) {
    // SAFETY: as `sink2`.
    unsafe { sink2(env, std::ptr::null(), status, category, message) }
}

/// The name of an FMI status.
#[must_use]
pub fn status_name(s: u32) -> String {
    match s {
        0 => "OK".into(),
        1 => "Warning".into(),
        2 => "Discard".into(),
        3 => "Error".into(),
        4 => "Fatal".into(),
        5 => "Pending".into(),
        s => format!("status {s} (no FMI status)"),
    }
}

// ------------------------------------------------------------------ instances

/// Which interface to instantiate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Co-Simulation.
    Cs,
    /// Model Exchange.
    Me,
}

/// What a discrete-state update reports.
#[derive(Clone, Copy, Debug, Default)]
pub struct Update {
    /// Another iteration is needed.
    pub again: bool,
    /// The model asks to stop.
    pub terminate: bool,
    /// The continuous states changed.
    pub states_changed: bool,
    /// The next time event, if any.
    pub next_time: Option<f64>,
}

/// One instance of either version; freed when dropped.
pub struct Inst<'a> {
    lib: &'a Lib,
    ptr: *mut c_void,
    env: Box<Env>,
    _cb2: Box<f2::fmi2CallbackFunctions>,
}

impl<'a> Inst<'a> {
    /// Instantiates (logging on, not visible; FMI 3.0 CS without event mode or early
    /// return). `resources` is the extracted `resources/` directory.
    ///
    /// # Errors
    /// A missing function, or null from the instantiate function (with the log).
    pub fn new(
        lib: &'a Lib,
        kind: Kind,
        name: &str,
        token: &str,
        resources: &Path,
    ) -> Result<Self, String> {
        let env = Box::new(Env { sink: sink2, messages: Mutex::new(Vec::new()) });
        let envp = std::ptr::from_ref::<Env>(&env).cast_mut().cast::<c_void>();
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let ctoken = CString::new(token).map_err(|_| "the token contains a NUL byte")?;
        let cb2 = Box::new(f2::fmi2CallbackFunctions {
            logger: uavtrack_master::fmu::fmi2_logger_shim(),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: envp,
        });
        let ptr = if lib.v3 {
            let mut res = resources.to_string_lossy().into_owned();
            if !res.ends_with('/') {
                res.push('/');
            }
            let cres = CString::new(res).map_err(|e| e.to_string())?;
            match kind {
                Kind::Cs => {
                    let f = sym!(
                        lib,
                        f3::fmi3InstantiateCoSimulationTYPE,
                        "fmi3InstantiateCoSimulation"
                    );
                    // SAFETY: declared type; strings live for the call; env outlives the instance.
                    unsafe {
                        f(
                            cname.as_ptr(),
                            ctoken.as_ptr(),
                            cres.as_ptr(),
                            false,
                            true,
                            false,
                            false,
                            std::ptr::null(),
                            0,
                            envp,
                            Some(log3),
                            None,
                        )
                    }
                }
                Kind::Me => {
                    let f = sym!(
                        lib,
                        f3::fmi3InstantiateModelExchangeTYPE,
                        "fmi3InstantiateModelExchange"
                    );
                    // SAFETY: as above.
                    unsafe {
                        f(
                            cname.as_ptr(),
                            ctoken.as_ptr(),
                            cres.as_ptr(),
                            false,
                            true,
                            envp,
                            Some(log3),
                        )
                    }
                }
            }
        } else {
            let uri = uavtrack_master::fmu::file_uri(resources);
            let curi = CString::new(uri).map_err(|e| e.to_string())?;
            let f = sym!(lib, f2::fmi2InstantiateTYPE, "fmi2Instantiate");
            let ty = match kind {
                Kind::Cs => f2::fmi2CoSimulation,
                Kind::Me => f2::fmi2ModelExchange,
            };
            // SAFETY: as above; the callback struct is boxed and kept with the instance.
            unsafe { f(cname.as_ptr(), ty, ctoken.as_ptr(), curi.as_ptr(), &raw const *cb2, 0, 1) }
        };
        if ptr.is_null() {
            let log = env.messages.lock().map(|m| m.join("; ")).unwrap_or_default();
            return Err(format!("the instantiate function returned null; the FMU logged: {log}"));
        }
        Ok(Self { lib, ptr, env, _cb2: cb2 })
    }

    /// The messages logged so far (and clears them).
    pub fn take_log(&self) -> Vec<String> {
        std::mem::take(
            &mut *self.env.messages.lock().unwrap_or_else(std::sync::PoisonError::into_inner),
        )
    }

    /// FMI 2.0 SetupExperiment + EnterInitializationMode, FMI 3.0 EnterInitializationMode.
    pub fn enter_init(&mut self, start: f64, stop: Option<f64>) -> R {
        let (sd, sv) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY (every call below): a live instance of this library, declared types,
        // out pointers to locals, arrays with the lengths passed.
        if self.lib.v3 {
            let f =
                sym!(self.lib, f3::fmi3EnterInitializationModeTYPE, "fmi3EnterInitializationMode");
            Ok((unsafe { f(self.ptr, false, 0.0, start, sd, sv) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetupExperimentTYPE, "fmi2SetupExperiment");
            let s = unsafe { f(self.ptr, 0, 0.0, start, i32::from(sd), sv) };
            if s > 1 {
                return Ok((s, ()));
            }
            let f =
                sym!(self.lib, f2::fmi2EnterInitializationModeTYPE, "fmi2EnterInitializationMode");
            Ok((unsafe { f(self.ptr) }.max(s), ()))
        }
    }

    /// ExitInitializationMode.
    pub fn exit_init(&mut self) -> R {
        if self.lib.v3 {
            let f =
                sym!(self.lib, f3::fmi3ExitInitializationModeTYPE, "fmi3ExitInitializationMode");
            Ok((unsafe { f(self.ptr) }, ()))
        } else {
            let f =
                sym!(self.lib, f2::fmi2ExitInitializationModeTYPE, "fmi2ExitInitializationMode");
            Ok((unsafe { f(self.ptr) }, ()))
        }
    }

    /// DoStep; the flag is terminateSimulation (FMI 3.0) / false.
    pub fn do_step(&mut self, t: f64, h: f64) -> R<bool> {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3DoStepTYPE, "fmi3DoStep");
            let (mut ev, mut term, mut early, mut last) = (false, false, false, t);
            let s = unsafe { f(self.ptr, t, h, true, &mut ev, &mut term, &mut early, &mut last) };
            Ok((s, term))
        } else {
            let f = sym!(self.lib, f2::fmi2DoStepTYPE, "fmi2DoStep");
            let s = unsafe { f(self.ptr, t, h, 1) };
            // Discard: the slave may have terminated (FMI 2.0 §4.2.3); ask it.
            let mut term = false;
            if s == 2 && self.lib.has("fmi2GetBooleanStatus") {
                let g = sym!(self.lib, f2::fmi2GetBooleanStatusTYPE, "fmi2GetBooleanStatus");
                let mut b = 0;
                if unsafe { g(self.ptr, f2::fmi2Terminated, &mut b) } == 0 {
                    term = b != 0;
                }
            }
            Ok((s, term))
        }
    }

    /// Float64 / Real values.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> R {
        assert_eq!(vrs.len(), out.len());
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3GetFloat64TYPE, "fmi3GetFloat64");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetRealTYPE, "fmi2GetReal");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, ()))
        }
    }

    /// Sets Float64 / Real values.
    pub fn set_real(&mut self, vrs: &[u32], v: &[f64]) -> R {
        assert_eq!(vrs.len(), v.len());
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetFloat64TYPE, "fmi3SetFloat64");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetRealTYPE, "fmi2SetReal");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr()) }, ()))
        }
    }

    /// Int32 / Integer values.
    pub fn get_int(&mut self, vrs: &[u32], out: &mut [i32]) -> R {
        assert_eq!(vrs.len(), out.len());
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3GetInt32TYPE, "fmi3GetInt32");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetIntegerTYPE, "fmi2GetInteger");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, ()))
        }
    }

    /// Sets Int32 / Integer values.
    pub fn set_int(&mut self, vrs: &[u32], v: &[i32]) -> R {
        assert_eq!(vrs.len(), v.len());
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetInt32TYPE, "fmi3SetInt32");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetIntegerTYPE, "fmi2SetInteger");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr()) }, ()))
        }
    }

    /// Boolean values (FMI 2.0 as 0/1 ints, anything non-zero true).
    pub fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> R {
        assert_eq!(vrs.len(), out.len());
        if self.lib.v3 {
            // Read as bytes: an FMU writing 2 into a C bool must not make Rust `bool` invalid.
            let f = sym!(self.lib, f3::fmi3GetBooleanTYPE, "fmi3GetBoolean");
            let mut b = vec![0u8; out.len()];
            let s = unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), b.as_mut_ptr().cast(), b.len()) };
            for (o, x) in out.iter_mut().zip(b) {
                *o = x != 0;
            }
            Ok((s, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetBooleanTYPE, "fmi2GetBoolean");
            let mut b = vec![0i32; out.len()];
            let s = unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), b.as_mut_ptr()) };
            for (o, x) in out.iter_mut().zip(b) {
                *o = x != 0;
            }
            Ok((s, ()))
        }
    }

    /// Sets Boolean values (FMI 2.0 as 0/1 ints).
    pub fn set_bool(&mut self, vrs: &[u32], v: &[bool]) -> R {
        assert_eq!(vrs.len(), v.len());
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetBooleanTYPE, "fmi3SetBoolean");
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetBooleanTYPE, "fmi2SetBoolean");
            let b: Vec<i32> = v.iter().map(|&x| i32::from(x)).collect();
            Ok((unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), b.as_ptr()) }, ()))
        }
    }

    /// FMI 3.0 fmi3SetFloat64 / fmi3GetFloat64 with the counts given apart from the
    /// buffers (a misuse probe: `n_values` ≠ `n_vrs`), and null arrays when `null`. The
    /// buffers are at least as long as either count, so an FMU that reads or writes the
    /// count it was given stays inside them.
    pub fn float64_counts(&mut self, set: bool, vrs: &[u32], n_values: usize, null: bool) -> R {
        if !self.lib.v3 {
            return Err("FMI 3.0 only".into());
        }
        let mut v = vec![0.5; n_values.max(vrs.len())];
        let pv = if null { std::ptr::null() } else { vrs.as_ptr() };
        if set {
            let f = sym!(self.lib, f3::fmi3SetFloat64TYPE, "fmi3SetFloat64");
            let pvals = if null { std::ptr::null() } else { v.as_ptr() };
            Ok((unsafe { f(self.ptr, pv, vrs.len(), pvals, n_values) }, ()))
        } else {
            let f = sym!(self.lib, f3::fmi3GetFloat64TYPE, "fmi3GetFloat64");
            let pvals = if null { std::ptr::null_mut() } else { v.as_mut_ptr() };
            Ok((unsafe { f(self.ptr, pv, vrs.len(), pvals, n_values) }, ()))
        }
    }

    /// GetFMUState; the pointer is freed with [`Inst::free_state`].
    pub fn get_state(&mut self) -> R<*mut c_void> {
        let mut p: *mut c_void = std::ptr::null_mut();
        let s = if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3GetFMUStateTYPE, "fmi3GetFMUState");
            unsafe { f(self.ptr, &mut p) }
        } else {
            let f = sym!(self.lib, f2::fmi2GetFMUstateTYPE, "fmi2GetFMUstate");
            unsafe { f(self.ptr, &mut p) }
        };
        Ok((s, p))
    }

    /// SetFMUState.
    pub fn set_state(&mut self, p: *mut c_void) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetFMUStateTYPE, "fmi3SetFMUState");
            Ok((unsafe { f(self.ptr, p) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetFMUstateTYPE, "fmi2SetFMUstate");
            Ok((unsafe { f(self.ptr, p) }, ()))
        }
    }

    /// FreeFMUState.
    pub fn free_state(&mut self, mut p: *mut c_void) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3FreeFMUStateTYPE, "fmi3FreeFMUState");
            Ok((unsafe { f(self.ptr, &mut p) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2FreeFMUstateTYPE, "fmi2FreeFMUstate");
            Ok((unsafe { f(self.ptr, &mut p) }, ()))
        }
    }

    /// SerializedFMUStateSize + SerializeFMUState.
    pub fn serialize(&mut self, p: *mut c_void) -> R<Vec<u8>> {
        let mut n = 0usize;
        let (s, bytes) = if self.lib.v3 {
            let f =
                sym!(self.lib, f3::fmi3SerializedFMUStateSizeTYPE, "fmi3SerializedFMUStateSize");
            let s = unsafe { f(self.ptr, p, &mut n) };
            if s > 1 {
                return Ok((s, Vec::new()));
            }
            let mut b = vec![0u8; n];
            let f = sym!(self.lib, f3::fmi3SerializeFMUStateTYPE, "fmi3SerializeFMUState");
            (unsafe { f(self.ptr, p, b.as_mut_ptr(), n) }, b)
        } else {
            let f =
                sym!(self.lib, f2::fmi2SerializedFMUstateSizeTYPE, "fmi2SerializedFMUstateSize");
            let s = unsafe { f(self.ptr, p, &mut n) };
            if s > 1 {
                return Ok((s, Vec::new()));
            }
            let mut b = vec![0u8; n];
            let f = sym!(self.lib, f2::fmi2SerializeFMUstateTYPE, "fmi2SerializeFMUstate");
            (unsafe { f(self.ptr, p, b.as_mut_ptr().cast(), n) }, b)
        };
        Ok((s, bytes))
    }

    /// DeserializeFMUState into a new state pointer.
    pub fn deserialize(&mut self, b: &[u8]) -> R<*mut c_void> {
        let mut p: *mut c_void = std::ptr::null_mut();
        let s = if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3DeserializeFMUStateTYPE, "fmi3DeserializeFMUState");
            unsafe { f(self.ptr, b.as_ptr(), b.len(), &mut p) }
        } else {
            let f = sym!(self.lib, f2::fmi2DeSerializeFMUstateTYPE, "fmi2DeSerializeFMUstate");
            unsafe { f(self.ptr, b.as_ptr().cast(), b.len(), &mut p) }
        };
        Ok((s, p))
    }

    /// Reset.
    pub fn reset(&mut self) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3ResetTYPE, "fmi3Reset");
            Ok((unsafe { f(self.ptr) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2ResetTYPE, "fmi2Reset");
            Ok((unsafe { f(self.ptr) }, ()))
        }
    }

    /// Terminate.
    pub fn terminate(&mut self) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3TerminateTYPE, "fmi3Terminate");
            Ok((unsafe { f(self.ptr) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2TerminateTYPE, "fmi2Terminate");
            Ok((unsafe { f(self.ptr) }, ()))
        }
    }

    // -------------------------------------------------------------- Model Exchange

    /// EnterEventMode.
    pub fn enter_event_mode(&mut self) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3EnterEventModeTYPE, "fmi3EnterEventMode");
            Ok((unsafe { f(self.ptr) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2EnterEventModeTYPE, "fmi2EnterEventMode");
            Ok((unsafe { f(self.ptr) }, ()))
        }
    }

    /// UpdateDiscreteStates / NewDiscreteStates.
    pub fn update_discrete(&mut self) -> R<Update> {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3UpdateDiscreteStatesTYPE, "fmi3UpdateDiscreteStates");
            let (mut a, mut t, mut n, mut v, mut d, mut x) =
                (false, false, false, false, false, 0.0);
            let s = unsafe { f(self.ptr, &mut a, &mut t, &mut n, &mut v, &mut d, &mut x) };
            Ok((s, Update { again: a, terminate: t, states_changed: v, next_time: d.then_some(x) }))
        } else {
            let f = sym!(self.lib, f2::fmi2NewDiscreteStatesTYPE, "fmi2NewDiscreteStates");
            let mut e = f2::fmi2EventInfo::default();
            let s = unsafe { f(self.ptr, &mut e) };
            Ok((
                s,
                Update {
                    again: e.newDiscreteStatesNeeded != 0,
                    terminate: e.terminateSimulation != 0,
                    states_changed: e.valuesOfContinuousStatesChanged != 0,
                    next_time: (e.nextEventTimeDefined != 0).then_some(e.nextEventTime),
                },
            ))
        }
    }

    /// EnterContinuousTimeMode.
    pub fn enter_ct(&mut self) -> R {
        if self.lib.v3 {
            let f =
                sym!(self.lib, f3::fmi3EnterContinuousTimeModeTYPE, "fmi3EnterContinuousTimeMode");
            Ok((unsafe { f(self.ptr) }, ()))
        } else {
            let f =
                sym!(self.lib, f2::fmi2EnterContinuousTimeModeTYPE, "fmi2EnterContinuousTimeMode");
            Ok((unsafe { f(self.ptr) }, ()))
        }
    }

    /// SetTime.
    pub fn set_time(&mut self, t: f64) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetTimeTYPE, "fmi3SetTime");
            Ok((unsafe { f(self.ptr, t) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetTimeTYPE, "fmi2SetTime");
            Ok((unsafe { f(self.ptr, t) }, ()))
        }
    }

    /// GetContinuousStates.
    pub fn get_states(&mut self, x: &mut [f64]) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3GetContinuousStatesTYPE, "fmi3GetContinuousStates");
            Ok((unsafe { f(self.ptr, x.as_mut_ptr(), x.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetContinuousStatesTYPE, "fmi2GetContinuousStates");
            Ok((unsafe { f(self.ptr, x.as_mut_ptr(), x.len()) }, ()))
        }
    }

    /// SetContinuousStates.
    pub fn set_states(&mut self, x: &[f64]) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3SetContinuousStatesTYPE, "fmi3SetContinuousStates");
            Ok((unsafe { f(self.ptr, x.as_ptr(), x.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2SetContinuousStatesTYPE, "fmi2SetContinuousStates");
            Ok((unsafe { f(self.ptr, x.as_ptr(), x.len()) }, ()))
        }
    }

    /// GetContinuousStateDerivatives / GetDerivatives.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> R {
        if self.lib.v3 {
            let f = sym!(
                self.lib,
                f3::fmi3GetContinuousStateDerivativesTYPE,
                "fmi3GetContinuousStateDerivatives"
            );
            Ok((unsafe { f(self.ptr, dx.as_mut_ptr(), dx.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetDerivativesTYPE, "fmi2GetDerivatives");
            Ok((unsafe { f(self.ptr, dx.as_mut_ptr(), dx.len()) }, ()))
        }
    }

    /// GetEventIndicators.
    pub fn get_indicators(&mut self, z: &mut [f64]) -> R {
        if self.lib.v3 {
            let f = sym!(self.lib, f3::fmi3GetEventIndicatorsTYPE, "fmi3GetEventIndicators");
            Ok((unsafe { f(self.ptr, z.as_mut_ptr(), z.len()) }, ()))
        } else {
            let f = sym!(self.lib, f2::fmi2GetEventIndicatorsTYPE, "fmi2GetEventIndicators");
            Ok((unsafe { f(self.ptr, z.as_mut_ptr(), z.len()) }, ()))
        }
    }

    /// CompletedIntegratorStep: (enterEventMode, terminateSimulation).
    pub fn completed_step(&mut self) -> R<(bool, bool)> {
        if self.lib.v3 {
            let f =
                sym!(self.lib, f3::fmi3CompletedIntegratorStepTYPE, "fmi3CompletedIntegratorStep");
            let (mut e, mut t) = (false, false);
            let s = unsafe { f(self.ptr, true, &mut e, &mut t) };
            Ok((s, (e, t)))
        } else {
            let f =
                sym!(self.lib, f2::fmi2CompletedIntegratorStepTYPE, "fmi2CompletedIntegratorStep");
            let (mut e, mut t) = (0, 0);
            let s = unsafe { f(self.ptr, 1, &mut e, &mut t) };
            Ok((s, (e != 0, t != 0)))
        }
    }

    /// FMI 3.0 GetNumberOfContinuousStates / GetNumberOfEventIndicators.
    pub fn counts3(&mut self) -> R<(usize, usize)> {
        let f = sym!(
            self.lib,
            f3::fmi3GetNumberOfContinuousStatesTYPE,
            "fmi3GetNumberOfContinuousStates"
        );
        let g = sym!(
            self.lib,
            f3::fmi3GetNumberOfEventIndicatorsTYPE,
            "fmi3GetNumberOfEventIndicators"
        );
        let (mut n, mut m) = (0usize, 0usize);
        let s = unsafe { f(self.ptr, &mut n) };
        let s2 = unsafe { g(self.ptr, &mut m) };
        Ok((s.max(s2), (n, m)))
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // SAFETY: the live instance, freed once; the environment outlives the call.
        if self.lib.v3 {
            if let Ok(f) = self.lib.sym::<f3::fmi3FreeInstanceTYPE>("fmi3FreeInstance") {
                unsafe { f(self.ptr) };
            }
        } else if let Ok(f) = self.lib.sym::<f2::fmi2FreeInstanceTYPE>("fmi2FreeInstance") {
            unsafe { f(self.ptr) };
        }
    }
}

unsafe extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    fn free(obj: *mut c_void);
}
