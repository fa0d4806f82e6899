//! One FMU instance driven through the C entry points of one FMI version, the log
//! callback that counts messages, and the plan of variables a cycle reads and writes.

use std::ffi::{CStr, CString, c_char, c_void};
use std::marker::PhantomData;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::log::Status;
use crate::model::{Causality, FmuModel, Start, VarType};
use crate::{ffi2, ffi3};

/// Messages delivered to the FMI 3.0 log callback (counted, not stored: storing
/// would allocate).
pub(super) static MESSAGES: AtomicUsize = AtomicUsize::new(0);

pub(super) unsafe extern "C" fn log3(
    _env: ffi3::fmi3InstanceEnvironment,
    _status: ffi3::fmi3Status,
    category: ffi3::fmi3String,
    message: ffi3::fmi3String,
) {
    // Read both strings as a master would (they must be valid NUL-terminated text).
    // SAFETY: the layer passes NUL-terminated strings that live during the call.
    let n = unsafe {
        CStr::from_ptr(category).to_bytes().len() + CStr::from_ptr(message).to_bytes().len()
    };
    if n > 0 {
        MESSAGES.fetch_add(1, Ordering::Relaxed);
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Version {
    Fmi3,
    Fmi2,
}

pub(super) fn from3(s: ffi3::fmi3Status) -> Status {
    [Status::Ok, Status::Warning, Status::Discard, Status::Error, Status::Fatal]
        .into_iter()
        .find(|&x| ffi3::status3(x) == s)
        .unwrap_or(Status::Fatal)
}

pub(super) fn from2(s: ffi2::fmi2Status) -> Status {
    [Status::Ok, Status::Warning, Status::Discard, Status::Error, Status::Fatal]
        .into_iter()
        .find(|&x| ffi2::status2(x) == s)
        .unwrap_or(Status::Fatal)
}

/// What the driver reads and writes, taken from the variable table once (after the
/// first cycle, so that a table built on first use is caught by that cycle).
pub(super) struct Plan {
    pub(super) f64s: Vec<u32>,
    pub(super) i32s: Vec<u32>,
    pub(super) bools: Vec<u32>,
    pub(super) strs: Vec<u32>,
    /// Parameters and inputs with their start values (set again before initialization).
    pub(super) start_f64: Vec<(u32, f64)>,
    pub(super) start_i32: Vec<(u32, i32)>,
    pub(super) start_bool: Vec<(u32, bool)>,
    pub(super) start_str: Vec<(u32, CString)>,
    /// A Float64 input, else parameter (set to NaN: refused with Error).
    pub(super) settable_f64: Option<u32>,
    /// The Boolean parameter `test_panic_in_do_step`, if the model has it.
    pub(super) panic_vr: Option<u32>,
}

impl Plan {
    pub(super) fn new<M: FmuModel>() -> Self {
        let vars = M::variables();
        let of = |ty: VarType| -> Vec<u32> {
            vars.iter().filter(|v| v.ty == ty).map(|v| v.vr).collect()
        };
        let settable: Vec<_> = vars
            .iter()
            .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
            .collect();
        let mut p = Self {
            f64s: of(VarType::Float64),
            i32s: of(VarType::Int32),
            bools: of(VarType::Boolean),
            strs: of(VarType::String),
            start_f64: Vec::new(),
            start_i32: Vec::new(),
            start_bool: Vec::new(),
            start_str: Vec::new(),
            settable_f64: settable
                .iter()
                .filter(|v| v.ty == VarType::Float64)
                .min_by_key(|v| v.causality != Causality::Input)
                .map(|v| v.vr),
            panic_vr: vars
                .iter()
                .find(|v| v.ty == VarType::Boolean && v.name == "test_panic_in_do_step")
                .map(|v| v.vr),
        };
        for v in settable {
            match v.start {
                Some(Start::Float64(x)) => p.start_f64.push((v.vr, x)),
                Some(Start::Int32(x)) => p.start_i32.push((v.vr, x)),
                Some(Start::Boolean(x)) => p.start_bool.push((v.vr, x)),
                Some(Start::String(s)) => {
                    p.start_str.push((v.vr, CString::new(s).expect("start value without NUL")));
                }
                None => {}
            }
        }
        p
    }
}

/// The status of the FMI 3.0 call `$f3` or the FMI 2.0 call `$f2`, as version `$v` says
/// (a macro, not closures: both calls may borrow the same buffers mutably).
macro_rules! st {
    ($v:expr, $f3:expr, $f2:expr $(,)?) => {
        match $v {
            // SAFETY: the caller's comment at the call site.
            Version::Fmi3 => from3(unsafe { $f3 }),
            Version::Fmi2 => from2(unsafe { $f2 }),
        }
    };
}

/// One instance, through the entry points of one FMI version.
pub(super) struct Fmu<M> {
    pub(super) v: Version,
    pub(super) p: *mut c_void,
    pub(super) t: f64,
    pub(super) path: &'static str,
    pub(super) _m: PhantomData<M>,
}

pub(super) const H: f64 = 0.01;
pub(super) const STEPS: usize = 20;

pub(super) struct Names {
    pub(super) name: CString,
    pub(super) token: CString,
}

impl<M: FmuModel> Fmu<M> {
    /// Instantiates Co-Simulation (`me` false) or Model Exchange; FMI 3.0 instances
    /// log through a callback (debug logging on), FMI 2.0 ones have no logger (a
    /// variadic callback cannot be written in stable Rust).
    pub(super) fn new(v: Version, n: &Names, me: bool, path: &'static str) -> Self {
        let p = Self::instantiate(v, n.name.as_ptr(), n.token.as_ptr(), me);
        assert!(!p.is_null(), "{path} ({v:?}): instantiate failed");
        Self { v, p, t: 0.0, path, _m: PhantomData }
    }

    pub(super) fn instantiate(
        v: Version,
        name: *const c_char,
        token: *const c_char,
        me: bool,
    ) -> *mut c_void {
        // SAFETY: valid NUL-terminated strings (or null where tested), null resources,
        // a callback of the right signature.
        unsafe {
            match (v, me) {
                (Version::Fmi3, false) => ffi3::instantiate_cs::<M>(
                    name,
                    token,
                    null(),
                    false,
                    true,
                    false,
                    false,
                    null(),
                    0,
                    null_mut(),
                    Some(log3),
                    None,
                ),
                (Version::Fmi3, true) => ffi3::instantiate_me::<M>(
                    name,
                    token,
                    null(),
                    false,
                    true,
                    null_mut(),
                    Some(log3),
                ),
                (Version::Fmi2, _) => {
                    let cb = ffi2::fmi2CallbackFunctions {
                        logger: None,
                        allocateMemory: None,
                        freeMemory: None,
                        stepFinished: None,
                        componentEnvironment: null_mut(),
                    };
                    // fmi2Type: fmi2ModelExchange = 0, fmi2CoSimulation = 1.
                    let ty: ffi2::fmi2Type = if me { 0 } else { 1 };
                    ffi2::instantiate::<M>(name, ty, token, null(), &raw const cb, 0, 1)
                }
            }
        }
    }

    pub(super) fn check(&self, got: Status, want: Status, what: &str) {
        assert_eq!(
            got, want,
            "{} ({:?}): {what} returned {got:?}, expected {want:?}",
            self.path, self.v
        );
    }

    pub(super) fn enter_init(&mut self) -> Status {
        let p = self.p;
        self.t = 0.0;
        // SAFETY: a live instance.
        st!(self.v, ffi3::enter_initialization_mode::<M>(p, false, 0.0, 0.0, false, 0.0), {
            let s = ffi2::setup_experiment::<M>(p, 0, 0.0, 0.0, 0, 0.0);
            if from2(s) == Status::Ok { ffi2::enter_initialization_mode::<M>(p) } else { s }
        })
    }

    pub(super) fn exit_init(&mut self) -> Status {
        let p = self.p;
        // SAFETY: a live instance.
        st!(self.v, ffi3::exit_initialization_mode::<M>(p), ffi2::exit_initialization_mode::<M>(p))
    }

    pub(super) fn init(&mut self) {
        let s = self.enter_init();
        self.check(s, Status::Ok, "enter initialization mode");
        let s = self.exit_init();
        self.check(s, Status::Ok, "exit initialization mode");
    }

    pub(super) fn step(&mut self) -> Status {
        let (p, t) = (self.p, self.t);
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: a live instance and valid output pointers.
        let s = st!(
            self.v,
            ffi3::do_step::<M>(p, t, H, true, &mut ev, &mut term, &mut early, &mut last),
            ffi2::do_step::<M>(p, t, H, 1)
        );
        if s == Status::Ok {
            self.t += H;
        }
        s
    }

    pub(super) fn steps(&mut self, n: usize, plan: Option<&Plan>) {
        for _ in 0..n {
            let s = self.step();
            self.check(s, Status::Ok, "doStep");
            if let Some(plan) = plan {
                self.get_all(plan);
            }
        }
    }

    pub(super) fn simple(
        &mut self,
        f3: unsafe fn(*mut c_void) -> ffi3::fmi3Status,
        f2: unsafe fn(*mut c_void) -> ffi2::fmi2Status,
    ) -> Status {
        let p = self.p;
        // SAFETY: a live instance.
        st!(self.v, f3(p), f2(p))
    }

    pub(super) fn terminate(&mut self) {
        let s = self.simple(ffi3::terminate::<M>, ffi2::terminate::<M>);
        self.check(s, Status::Ok, "terminate");
    }

    pub(super) fn reset(&mut self) {
        let s = self.simple(ffi3::reset::<M>, ffi2::reset::<M>);
        self.check(s, Status::Ok, "reset");
    }

    pub(super) fn free(self) {
        // SAFETY: a live instance, not used afterwards.
        unsafe {
            match self.v {
                Version::Fmi3 => ffi3::free_instance::<M>(self.p),
                Version::Fmi2 => ffi2::free_instance::<M>(self.p),
            }
        }
    }

    /// Reads every variable of every type (strings included, as a master does).
    pub(super) fn get_all(&mut self, plan: &Plan) {
        let p = self.p;
        let mut f = vec![0.0; plan.f64s.len()];
        let mut i = vec![0; plan.i32s.len()];
        let mut b3 = vec![false; plan.bools.len()];
        let mut b2 = vec![0; plan.bools.len()];
        let mut s: Vec<*const c_char> = vec![null(); plan.strs.len()];
        let (fv, iv, bv, sv) = (&plan.f64s, &plan.i32s, &plan.bools, &plan.strs);
        // SAFETY: a live instance; every array has the length of its references.
        let st = [
            st!(
                self.v,
                ffi3::get_float64::<M>(p, fv.as_ptr(), fv.len(), f.as_mut_ptr(), f.len()),
                ffi2::get_real::<M>(p, fv.as_ptr(), fv.len(), f.as_mut_ptr())
            ),
            st!(
                self.v,
                ffi3::get_int32::<M>(p, iv.as_ptr(), iv.len(), i.as_mut_ptr(), i.len()),
                ffi2::get_integer::<M>(p, iv.as_ptr(), iv.len(), i.as_mut_ptr())
            ),
            st!(
                self.v,
                ffi3::get_boolean::<M>(p, bv.as_ptr(), bv.len(), b3.as_mut_ptr(), b3.len()),
                ffi2::get_boolean::<M>(p, bv.as_ptr(), bv.len(), b2.as_mut_ptr())
            ),
            st!(
                self.v,
                ffi3::get_string::<M>(p, sv.as_ptr(), sv.len(), s.as_mut_ptr(), s.len()),
                ffi2::get_string::<M>(p, sv.as_ptr(), sv.len(), s.as_mut_ptr())
            ),
        ];
        for x in st {
            self.check(x, Status::Ok, "get (every variable)");
        }
        for &c in &s {
            assert!(!c.is_null(), "{}: null string from the string getter", self.path);
            // SAFETY: the layer hands out NUL-terminated strings valid until the next
            // string getter call.
            let _ = std::hint::black_box(unsafe { CStr::from_ptr(c) }.to_bytes().len());
        }
    }

    /// Sets every parameter and input to its start value (every setter, strings too).
    pub(super) fn set_starts(&mut self, plan: &Plan) {
        let p = self.p;
        for &(vr, x) in &plan.start_f64 {
            // SAFETY: a live instance, one reference and one value.
            let s = st!(
                self.v,
                ffi3::set_float64::<M>(p, &vr, 1, &x, 1),
                ffi2::set_real::<M>(p, &vr, 1, &x)
            );
            self.check(s, Status::Ok, "set Float64 start value");
        }
        for &(vr, x) in &plan.start_i32 {
            // SAFETY: as above.
            let s = st!(
                self.v,
                ffi3::set_int32::<M>(p, &vr, 1, &x, 1),
                ffi2::set_integer::<M>(p, &vr, 1, &x)
            );
            self.check(s, Status::Ok, "set Int32 start value");
        }
        for &(vr, x) in &plan.start_bool {
            let x2 = i32::from(x);
            // SAFETY: as above.
            let s = st!(
                self.v,
                ffi3::set_boolean::<M>(p, &vr, 1, &x, 1),
                ffi2::set_boolean::<M>(p, &vr, 1, &x2)
            );
            self.check(s, Status::Ok, "set Boolean start value");
        }
        for (vr, x) in &plan.start_str {
            let c = x.as_ptr();
            // SAFETY: as above; a NUL-terminated string.
            let s = st!(
                self.v,
                ffi3::set_string::<M>(p, vr, 1, &c, 1),
                ffi2::set_string::<M>(p, vr, 1, &c)
            );
            self.check(s, Status::Ok, "set String start value");
        }
    }

    pub(super) fn set_f64(&mut self, vr: u32, x: f64) -> Status {
        let p = self.p;
        // SAFETY: a live instance, one reference and one value.
        st!(self.v, ffi3::set_float64::<M>(p, &vr, 1, &x, 1), ffi2::set_real::<M>(p, &vr, 1, &x))
    }

    pub(super) fn set_bool(&mut self, vr: u32, x: bool) -> Status {
        let p = self.p;
        let x2 = i32::from(x);
        // SAFETY: as above.
        st!(
            self.v,
            ffi3::set_boolean::<M>(p, &vr, 1, &x, 1),
            ffi2::set_boolean::<M>(p, &vr, 1, &x2)
        )
    }

    pub(super) fn debug_logging(&mut self, on: bool, cats: &[&CStr]) {
        let p = self.p;
        let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: a live instance and `ptrs.len()` NUL-terminated category names.
        let s = st!(
            self.v,
            ffi3::set_debug_logging::<M>(p, on, ptrs.len(), ptrs.as_ptr()),
            ffi2::set_debug_logging::<M>(p, i32::from(on), ptrs.len(), ptrs.as_ptr())
        );
        self.check(s, Status::Ok, "set debug logging");
    }

    pub(super) fn get_state(&mut self, s: &mut *mut c_void) {
        let p = self.p;
        let out: *mut *mut c_void = s;
        // SAFETY: a live instance; `out` points to null or to a state of this instance.
        let st = st!(self.v, ffi3::get_fmu_state::<M>(p, out), ffi2::get_fmu_state::<M>(p, out));
        self.check(st, Status::Ok, "get FMU state");
        assert!(!s.is_null(), "{}: get FMU state gave null", self.path);
    }

    pub(super) fn set_state(&mut self, s: *mut c_void) {
        let p = self.p;
        // SAFETY: a live instance and a state it handed out.
        let st = st!(self.v, ffi3::set_fmu_state::<M>(p, s), ffi2::set_fmu_state::<M>(p, s));
        self.check(st, Status::Ok, "set FMU state");
    }

    pub(super) fn free_state(&mut self, s: &mut *mut c_void) {
        let p = self.p;
        let sp: *mut *mut c_void = s;
        // SAFETY: a live instance and a state it handed out.
        let st = st!(self.v, ffi3::free_fmu_state::<M>(p, sp), ffi2::free_fmu_state::<M>(p, sp));
        self.check(st, Status::Ok, "free FMU state");
        assert!(s.is_null(), "{}: free FMU state left the pointer set", self.path);
    }

    pub(super) fn serialize(&mut self, s: *mut c_void) -> Vec<u8> {
        let p = self.p;
        let mut n = 0usize;
        // SAFETY: a live instance, one of its states, a valid output pointer.
        let st = st!(
            self.v,
            ffi3::serialized_fmu_state_size::<M>(p, s, &mut n),
            ffi2::serialized_fmu_state_size::<M>(p, s, &mut n)
        );
        self.check(st, Status::Ok, "serialized FMU state size");
        let mut b = vec![0u8; n];
        let bp = b.as_mut_ptr();
        // SAFETY: as above; `b` has `n` bytes.
        let st = st!(
            self.v,
            ffi3::serialize_fmu_state::<M>(p, s, bp, n),
            ffi2::serialize_fmu_state::<M>(p, s, bp.cast(), n)
        );
        self.check(st, Status::Ok, "serialize FMU state");
        b
    }

    pub(super) fn deserialize(&mut self, b: &[u8], out: &mut *mut c_void) -> Status {
        let p = self.p;
        let o: *mut *mut c_void = out;
        // SAFETY: a live instance, `b.len()` readable bytes, `o` points to null.
        st!(
            self.v,
            ffi3::deserialize_fmu_state::<M>(p, b.as_ptr(), b.len(), o),
            ffi2::deserialize_fmu_state::<M>(p, b.as_ptr().cast(), b.len(), o)
        )
    }

    /// Model Exchange: event mode → continuous-time mode, states and derivatives
    /// read, time and states set, an integrator step completed.
    pub(super) fn me_steps(&mut self) {
        let p = self.p;
        let s = self
            .simple(ffi3::enter_continuous_time_mode::<M>, ffi2::enter_continuous_time_mode::<M>);
        self.check(s, Status::Ok, "enter continuous-time mode");
        let mut n = 0usize;
        // SAFETY: a live instance and a valid output pointer (FMI 2.0 has no such call;
        // its count comes from the modelDescription, here from FMI 3.0's answer below).
        if self.v == Version::Fmi3 {
            let s = from3(unsafe { ffi3::get_number_of_continuous_states::<M>(p, &mut n) });
            self.check(s, Status::Ok, "get number of continuous states");
        } else {
            n = M::variables().iter().filter(|v| v.derivative_of.is_some()).count();
        }
        let mut x = vec![0.0; n];
        let mut dx = vec![0.0; n];
        for k in 1..=STEPS {
            let t = k as f64 * H;
            // SAFETY: a live instance; arrays of `n` values.
            let st = [
                st!(
                    self.v,
                    ffi3::get_continuous_states::<M>(p, x.as_mut_ptr(), n),
                    ffi2::get_continuous_states::<M>(p, x.as_mut_ptr(), n)
                ),
                st!(
                    self.v,
                    ffi3::get_continuous_state_derivatives::<M>(p, dx.as_mut_ptr(), n),
                    ffi2::get_derivatives::<M>(p, dx.as_mut_ptr(), n)
                ),
            ];
            for s in st {
                self.check(s, Status::Ok, "get states / derivatives");
            }
            for (xi, di) in x.iter_mut().zip(&dx) {
                *xi += H * di;
            }
            let (mut a, mut b) = (false, false);
            let (mut a2, mut b2) = (0, 0);
            // SAFETY: as above; valid output pointers.
            let st = [
                st!(self.v, ffi3::set_time::<M>(p, t), ffi2::set_time::<M>(p, t)),
                st!(
                    self.v,
                    ffi3::set_continuous_states::<M>(p, x.as_ptr(), n),
                    ffi2::set_continuous_states::<M>(p, x.as_ptr(), n)
                ),
                st!(
                    self.v,
                    ffi3::completed_integrator_step::<M>(p, true, &mut a, &mut b),
                    ffi2::completed_integrator_step::<M>(p, 1, &mut a2, &mut b2)
                ),
            ];
            for s in st {
                self.check(s, Status::Ok, "set time / states, completed integrator step");
            }
        }
    }
}
