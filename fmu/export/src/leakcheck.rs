//! Leak check of an FMU (cargo feature `leak-check`, for the FMU crates' tests): a
//! counting global allocator and a driver that takes a model through the FMI 3.0 and
//! FMI 2.0 entry points — the functions `export_fmu!`'s `#[no_mangle]` shims call —
//! on every life cycle a master can follow, and requires that every byte allocated
//! during a cycle is freed when `freeInstance` returns.
//!
//! Why the count must return to the baseline of the very first cycle, not of a warm
//! process: a master may unload the shared library after the last `freeInstance`
//! (fmpy does, at every instance) and load it again for the next one. Rust statics
//! are never dropped, so anything a library keeps on the heap beyond its instances —
//! a table built once in a `LazyLock`, a `Box::leak`ed name, a cache — is lost at
//! every unload. The check counts bytes, not pages: it does not depend on what the
//! allocator gives back to the system.
//!
//! Use, in `tests/<name>.rs` of an FMU crate (one test per test binary, so that no
//! other test allocates meanwhile; counting is per thread all the same):
//!
//! ```ignore
//! use uavtrack_fmu_export::leakcheck::{CountingAllocator, assert_no_leaks};
//!
//! #[global_allocator]
//! static ALLOC: CountingAllocator = CountingAllocator;
//!
//! #[test]
//! fn free_instance_frees_everything() {
//!     assert_no_leaks::<my_fmu::MyModel>();
//! }
//! ```

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::fmt::Write as _;
use std::marker::PhantomData;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::log::Status;
use crate::model::{Causality, FmuModel, Start, VarType};
use crate::{ffi2, ffi3};

// ------------------------------------------------------------------ allocator

thread_local! {
    static LIVE_BYTES: Cell<i64> = const { Cell::new(0) };
    static LIVE_BLOCKS: Cell<i64> = const { Cell::new(0) };
}

fn count(bytes: i64, blocks: i64) {
    // const-initialized, no destructor: never allocates, valid during thread exit.
    let _ = LIVE_BYTES.try_with(|c| c.set(c.get() + bytes));
    let _ = LIVE_BLOCKS.try_with(|c| c.set(c.get() + blocks));
}

fn size(n: usize) -> i64 {
    i64::try_from(n).unwrap_or(i64::MAX)
}

/// The system allocator, counting the bytes and blocks live per thread (allocated
/// minus freed by that thread). Install it with `#[global_allocator]`.
#[derive(Debug, Clone, Copy, Default)]
pub struct CountingAllocator;

// SAFETY: every call is forwarded unchanged to the system allocator; the counters are
// thread-local cells that neither allocate nor unwind.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded with the caller's guarantees.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            count(size(layout.size()), 1);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as above.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            count(size(layout.size()), 1);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) };
        count(-size(layout.size()), -1);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as above.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            count(size(new_size) - size(layout.size()), 0);
        }
        p
    }
}

/// Heap memory live on this thread (allocated minus freed, since the thread started).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Live {
    /// Bytes.
    pub bytes: i64,
    /// Blocks (allocations).
    pub blocks: i64,
}

impl std::ops::Sub for Live {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self { bytes: self.bytes - o.bytes, blocks: self.blocks - o.blocks }
    }
}

/// The live heap of this thread as counted by [`CountingAllocator`] (zeros when it
/// is not the global allocator).
#[must_use]
pub fn live() -> Live {
    Live {
        bytes: LIVE_BYTES.try_with(Cell::get).unwrap_or(0),
        blocks: LIVE_BLOCKS.try_with(Cell::get).unwrap_or(0),
    }
}

fn require_counting_allocator() {
    let before = live();
    let b = std::hint::black_box(Box::new([0u8; 24]));
    let during = live();
    drop(b);
    assert!(
        during.blocks == before.blocks + 1 && live() == before,
        "the leak check needs `#[global_allocator] static A: CountingAllocator = CountingAllocator;` \
         in the test binary"
    );
}

// ------------------------------------------------------------------ driver

/// Messages delivered to the FMI 3.0 log callback (counted, not stored: storing
/// would allocate).
static MESSAGES: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn log3(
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
enum Version {
    Fmi3,
    Fmi2,
}

fn from3(s: ffi3::fmi3Status) -> Status {
    [Status::Ok, Status::Warning, Status::Discard, Status::Error, Status::Fatal]
        .into_iter()
        .find(|&x| ffi3::status3(x) == s)
        .unwrap_or(Status::Fatal)
}

fn from2(s: ffi2::fmi2Status) -> Status {
    [Status::Ok, Status::Warning, Status::Discard, Status::Error, Status::Fatal]
        .into_iter()
        .find(|&x| ffi2::status2(x) == s)
        .unwrap_or(Status::Fatal)
}

/// What the driver reads and writes, taken from the variable table once (after the
/// first cycle, so that a table built on first use is caught by that cycle).
struct Plan {
    f64s: Vec<u32>,
    i32s: Vec<u32>,
    bools: Vec<u32>,
    strs: Vec<u32>,
    /// Parameters and inputs with their start values (set again before initialization).
    start_f64: Vec<(u32, f64)>,
    start_i32: Vec<(u32, i32)>,
    start_bool: Vec<(u32, bool)>,
    start_str: Vec<(u32, CString)>,
    /// A Float64 input, else parameter (set to NaN: refused with Error).
    settable_f64: Option<u32>,
    /// The Boolean parameter `test_panic_in_do_step`, if the model has it.
    panic_vr: Option<u32>,
}

impl Plan {
    fn new<M: FmuModel>() -> Self {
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
struct Fmu<M> {
    v: Version,
    p: *mut c_void,
    t: f64,
    path: &'static str,
    _m: PhantomData<M>,
}

const H: f64 = 0.01;
const STEPS: usize = 20;

struct Names {
    name: CString,
    token: CString,
}

impl<M: FmuModel> Fmu<M> {
    /// Instantiates Co-Simulation (`me` false) or Model Exchange; FMI 3.0 instances
    /// log through a callback (debug logging on), FMI 2.0 ones have no logger (a
    /// variadic callback cannot be written in stable Rust).
    fn new(v: Version, n: &Names, me: bool, path: &'static str) -> Self {
        let p = Self::instantiate(v, n.name.as_ptr(), n.token.as_ptr(), me);
        assert!(!p.is_null(), "{path} ({v:?}): instantiate failed");
        Self { v, p, t: 0.0, path, _m: PhantomData }
    }

    fn instantiate(v: Version, name: *const c_char, token: *const c_char, me: bool) -> *mut c_void {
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

    fn check(&self, got: Status, want: Status, what: &str) {
        assert_eq!(
            got, want,
            "{} ({:?}): {what} returned {got:?}, expected {want:?}",
            self.path, self.v
        );
    }

    fn enter_init(&mut self) -> Status {
        let p = self.p;
        self.t = 0.0;
        // SAFETY: a live instance.
        st!(self.v, ffi3::enter_initialization_mode::<M>(p, false, 0.0, 0.0, false, 0.0), {
            let s = ffi2::setup_experiment::<M>(p, 0, 0.0, 0.0, 0, 0.0);
            if from2(s) == Status::Ok { ffi2::enter_initialization_mode::<M>(p) } else { s }
        })
    }

    fn exit_init(&mut self) -> Status {
        let p = self.p;
        // SAFETY: a live instance.
        st!(self.v, ffi3::exit_initialization_mode::<M>(p), ffi2::exit_initialization_mode::<M>(p))
    }

    fn init(&mut self) {
        let s = self.enter_init();
        self.check(s, Status::Ok, "enter initialization mode");
        let s = self.exit_init();
        self.check(s, Status::Ok, "exit initialization mode");
    }

    fn step(&mut self) -> Status {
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

    fn steps(&mut self, n: usize, plan: Option<&Plan>) {
        for _ in 0..n {
            let s = self.step();
            self.check(s, Status::Ok, "doStep");
            if let Some(plan) = plan {
                self.get_all(plan);
            }
        }
    }

    fn simple(
        &mut self,
        f3: unsafe fn(*mut c_void) -> ffi3::fmi3Status,
        f2: unsafe fn(*mut c_void) -> ffi2::fmi2Status,
    ) -> Status {
        let p = self.p;
        // SAFETY: a live instance.
        st!(self.v, f3(p), f2(p))
    }

    fn terminate(&mut self) {
        let s = self.simple(ffi3::terminate::<M>, ffi2::terminate::<M>);
        self.check(s, Status::Ok, "terminate");
    }

    fn reset(&mut self) {
        let s = self.simple(ffi3::reset::<M>, ffi2::reset::<M>);
        self.check(s, Status::Ok, "reset");
    }

    fn free(self) {
        // SAFETY: a live instance, not used afterwards.
        unsafe {
            match self.v {
                Version::Fmi3 => ffi3::free_instance::<M>(self.p),
                Version::Fmi2 => ffi2::free_instance::<M>(self.p),
            }
        }
    }

    /// Reads every variable of every type (strings included, as a master does).
    fn get_all(&mut self, plan: &Plan) {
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
    fn set_starts(&mut self, plan: &Plan) {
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

    fn set_f64(&mut self, vr: u32, x: f64) -> Status {
        let p = self.p;
        // SAFETY: a live instance, one reference and one value.
        st!(self.v, ffi3::set_float64::<M>(p, &vr, 1, &x, 1), ffi2::set_real::<M>(p, &vr, 1, &x))
    }

    fn set_bool(&mut self, vr: u32, x: bool) -> Status {
        let p = self.p;
        let x2 = i32::from(x);
        // SAFETY: as above.
        st!(
            self.v,
            ffi3::set_boolean::<M>(p, &vr, 1, &x, 1),
            ffi2::set_boolean::<M>(p, &vr, 1, &x2)
        )
    }

    fn debug_logging(&mut self, on: bool, cats: &[&CStr]) {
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

    fn get_state(&mut self, s: &mut *mut c_void) {
        let p = self.p;
        let out: *mut *mut c_void = s;
        // SAFETY: a live instance; `out` points to null or to a state of this instance.
        let st = st!(self.v, ffi3::get_fmu_state::<M>(p, out), ffi2::get_fmu_state::<M>(p, out));
        self.check(st, Status::Ok, "get FMU state");
        assert!(!s.is_null(), "{}: get FMU state gave null", self.path);
    }

    fn set_state(&mut self, s: *mut c_void) {
        let p = self.p;
        // SAFETY: a live instance and a state it handed out.
        let st = st!(self.v, ffi3::set_fmu_state::<M>(p, s), ffi2::set_fmu_state::<M>(p, s));
        self.check(st, Status::Ok, "set FMU state");
    }

    fn free_state(&mut self, s: &mut *mut c_void) {
        let p = self.p;
        let sp: *mut *mut c_void = s;
        // SAFETY: a live instance and a state it handed out.
        let st = st!(self.v, ffi3::free_fmu_state::<M>(p, sp), ffi2::free_fmu_state::<M>(p, sp));
        self.check(st, Status::Ok, "free FMU state");
        assert!(s.is_null(), "{}: free FMU state left the pointer set", self.path);
    }

    fn serialize(&mut self, s: *mut c_void) -> Vec<u8> {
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

    fn deserialize(&mut self, b: &[u8], out: &mut *mut c_void) -> Status {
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
    fn me_steps(&mut self) {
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

/// The life cycles of one check, each ending with `freeInstance`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Path {
    Normal,
    DebugLogging,
    NoTerminate,
    FreeInInitialization,
    FreeInstantiated,
    FailedInstantiate,
    IllegalCall,
    RefusedValue,
    Panic,
    ErrorThenReset,
    Reset,
    GetSetState,
    StateLeftToFreeInstance,
    Serialize,
    DeserializedStateLeftToFreeInstance,
    DeserializeGarbage,
    TwoInstances,
    ModelExchange,
}

const PATHS: [Path; 18] = [
    Path::Normal,
    Path::DebugLogging,
    Path::NoTerminate,
    Path::FreeInInitialization,
    Path::FreeInstantiated,
    Path::FailedInstantiate,
    Path::IllegalCall,
    Path::RefusedValue,
    Path::Panic,
    Path::ErrorThenReset,
    Path::Reset,
    Path::GetSetState,
    Path::StateLeftToFreeInstance,
    Path::Serialize,
    Path::DeserializedStateLeftToFreeInstance,
    Path::DeserializeGarbage,
    Path::TwoInstances,
    Path::ModelExchange,
];

impl Path {
    const fn name(self) -> &'static str {
        match self {
            Self::Normal => "normal (set starts, step, get all, terminate)",
            Self::DebugLogging => "debug logging on, categories",
            Self::NoTerminate => "free without terminate",
            Self::FreeInInitialization => "free in initialization mode",
            Self::FreeInstantiated => "free right after instantiate",
            Self::FailedInstantiate => "instantiate refused (token, null name)",
            Self::IllegalCall => "free after an error (illegal call)",
            Self::RefusedValue => "free after an error (NaN refused)",
            Self::Panic => "free after a panic in doStep",
            Self::ErrorThenReset => "error, reset, rerun",
            Self::Reset => "reset, rerun",
            Self::GetSetState => "get / set / reuse / free FMU state",
            Self::StateLeftToFreeInstance => "FMU state not freed by the master",
            Self::Serialize => "serialize, deserialize, set, free",
            Self::DeserializedStateLeftToFreeInstance => "deserialized state not freed",
            Self::DeserializeGarbage => "deserialize garbage (Error)",
            Self::TwoInstances => "two instances interleaved",
            Self::ModelExchange => "Model Exchange",
        }
    }
}

/// Runs one cycle of `path`; false when the path does not apply to the model.
fn run_path<M: FmuModel>(v: Version, path: Path, plan: &Plan, n: &Names) -> bool {
    let name = path.name();
    let new = |me| Fmu::<M>::new(v, n, me, name);
    match path {
        Path::Normal => {
            let mut f = new(false);
            f.set_starts(plan);
            f.get_all(plan);
            f.init();
            f.steps(STEPS, Some(plan));
            f.terminate();
            f.get_all(plan);
            f.free();
        }
        Path::DebugLogging => {
            let mut f = new(false);
            f.debug_logging(true, &[c"logEvents", c"logStatusError"]);
            f.debug_logging(true, &[]);
            f.init();
            f.steps(STEPS, None);
            f.debug_logging(false, &[]);
            f.terminate();
            f.free();
        }
        Path::NoTerminate => {
            let mut f = new(false);
            f.init();
            f.steps(STEPS, Some(plan));
            f.free();
        }
        Path::FreeInInitialization => {
            let mut f = new(false);
            f.set_starts(plan);
            let s = f.enter_init();
            f.check(s, Status::Ok, "enter initialization mode");
            f.free();
        }
        Path::FreeInstantiated => new(false).free(),
        Path::FailedInstantiate => {
            let before = MESSAGES.load(Ordering::Relaxed);
            let bad = Fmu::<M>::instantiate(v, n.name.as_ptr(), c"{not-the-token}".as_ptr(), false);
            assert!(bad.is_null(), "{name} ({v:?}): a wrong token was accepted");
            let bad = Fmu::<M>::instantiate(v, null(), n.token.as_ptr(), false);
            assert!(bad.is_null(), "{name} ({v:?}): a null instance name was accepted");
            if v == Version::Fmi3 {
                assert!(
                    MESSAGES.load(Ordering::Relaxed) > before,
                    "{name}: no error message logged"
                );
            }
        }
        Path::IllegalCall => {
            let mut f = new(false);
            let s = f.step();
            f.check(s, Status::Error, "doStep before initialization");
            f.get_all(plan);
            f.free();
        }
        Path::RefusedValue => {
            let mut f = new(false);
            f.init();
            f.steps(2, None);
            if let Some(vr) = plan.settable_f64 {
                let s = f.set_f64(vr, f64::NAN);
                f.check(s, Status::Error, "set NaN");
            }
            f.free();
        }
        Path::Panic => {
            let Some(vr) = plan.panic_vr else { return false };
            let mut f = new(false);
            let s = f.set_bool(vr, true);
            f.check(s, Status::Ok, "set test_panic_in_do_step");
            f.init();
            let s = f.step();
            f.check(s, Status::Error, "doStep that panics");
            f.free();
        }
        Path::ErrorThenReset => {
            let mut f = new(false);
            let s = f.step();
            f.check(s, Status::Error, "doStep before initialization");
            f.reset();
            f.init();
            f.steps(STEPS, None);
            f.terminate();
            f.free();
        }
        Path::Reset => {
            let mut f = new(false);
            f.init();
            f.steps(STEPS, Some(plan));
            f.reset();
            f.set_starts(plan);
            f.init();
            f.steps(STEPS, Some(plan));
            f.terminate();
            f.reset();
            f.free();
        }
        Path::GetSetState => {
            let mut f = new(false);
            f.init();
            f.steps(5, None);
            let mut s = null_mut();
            f.get_state(&mut s);
            let t0 = f.t;
            f.steps(5, None);
            f.set_state(s);
            f.t = t0;
            f.steps(5, None);
            f.get_state(&mut s); // reuses the state
            let mut s2 = null_mut();
            f.get_state(&mut s2);
            f.free_state(&mut s);
            f.free_state(&mut s2);
            f.terminate();
            f.free();
        }
        Path::StateLeftToFreeInstance => {
            let mut f = new(false);
            f.init();
            f.steps(5, None);
            let mut s = null_mut();
            f.get_state(&mut s);
            f.steps(5, None);
            f.terminate();
            f.free(); // the state is the instance's to free
        }
        Path::Serialize => {
            let mut f = new(false);
            f.init();
            f.steps(5, None);
            let mut s = null_mut();
            f.get_state(&mut s);
            let bytes = f.serialize(s);
            f.free_state(&mut s);
            let t0 = f.t;
            f.steps(5, None);
            let mut d = null_mut();
            let st = f.deserialize(&bytes, &mut d);
            f.check(st, Status::Ok, "deserialize FMU state");
            f.set_state(d);
            f.t = t0;
            f.steps(5, None);
            f.free_state(&mut d);
            f.terminate();
            f.free();
        }
        Path::DeserializedStateLeftToFreeInstance => {
            let mut f = new(false);
            f.init();
            f.steps(5, None);
            let mut s = null_mut();
            f.get_state(&mut s);
            let bytes = f.serialize(s);
            f.free_state(&mut s);
            let mut d = null_mut();
            let st = f.deserialize(&bytes, &mut d);
            f.check(st, Status::Ok, "deserialize FMU state");
            f.set_state(d);
            f.free();
        }
        Path::DeserializeGarbage => {
            let mut f = new(false);
            f.init();
            let mut d = null_mut();
            let st = f.deserialize(b"garbage bytes, not an FMU state", &mut d);
            f.check(st, Status::Error, "deserialize garbage");
            assert!(d.is_null(), "{name}: a state was stored for garbage bytes");
            f.free();
        }
        Path::TwoInstances => {
            let mut a = new(false);
            let mut b = new(false);
            a.init();
            b.init();
            for _ in 0..STEPS {
                a.steps(1, None);
                b.steps(1, Some(plan));
            }
            b.terminate();
            b.free();
            a.free();
        }
        Path::ModelExchange => {
            if !M::INFO.supports_model_exchange {
                return false;
            }
            let mut f = new(true);
            f.init();
            f.me_steps();
            f.terminate();
            f.free();
        }
    }
    true
}

/// One measured cycle: a path, through one FMI version, the first or second time.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Cycle {
    /// What the cycle does.
    pub path: &'static str,
    /// `"fmi3"` or `"fmi2"`.
    pub version: &'static str,
    /// 1 or 2: a leak only in 1 is memory kept once per process (or per library load).
    pub repetition: usize,
    /// Heap still allocated after `freeInstance`; `None`: the path does not apply.
    pub left: Option<Live>,
}

/// What [`check`] measured.
#[derive(Debug, Default)]
pub struct Report {
    /// The model name.
    pub model: &'static str,
    /// Every cycle, in the order run.
    pub cycles: Vec<Cycle>,
}

impl Report {
    /// The cycles that left memory behind.
    #[must_use]
    pub fn leaks(&self) -> Vec<&Cycle> {
        self.cycles.iter().filter(|c| c.left.is_some_and(|l| l != Live::default())).collect()
    }
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{}: heap still allocated after freeInstance, bytes / blocks (-: does not apply)",
            self.model
        )?;
        let cols = [("fmi3", 1), ("fmi3", 2), ("fmi2", 1), ("fmi2", 2)];
        let mut head = format!("  {:<48}", "path");
        for (v, r) in cols {
            let _ = write!(head, " {:>14}", format!("{v} #{r}"));
        }
        writeln!(f, "{head}")?;
        let mut paths: Vec<&str> = Vec::new();
        for c in &self.cycles {
            if !paths.contains(&c.path) {
                paths.push(c.path);
            }
        }
        for p in paths {
            let mut line = format!("  {p:<48}");
            for (v, r) in cols {
                let cell = self
                    .cycles
                    .iter()
                    .find(|c| c.path == p && c.version == v && c.repetition == r)
                    .map_or(String::new(), |c| {
                        c.left.map_or("-".to_owned(), |l| format!("{} / {}", l.bytes, l.blocks))
                    });
                let _ = write!(line, " {cell:>14}");
            }
            writeln!(f, "{}", line.trim_end())?;
        }
        Ok(())
    }
}

/// Runs every path of `M`, FMI 3.0 and 2.0, each twice, and measures what each cycle
/// leaves allocated on this thread. The very first cycle (FMI 3.0: instantiate,
/// initialize, 20 steps, terminate, free) runs before anything else of the model has
/// been called, so that memory a library keeps after its first instance is counted.
///
/// # Panics
/// If [`CountingAllocator`] is not the global allocator, or a call returns another
/// status than the path expects (the path would not be what it claims to test).
#[must_use]
pub fn check<M: FmuModel>() -> Report {
    require_counting_allocator();
    let names = Names {
        name: c"leakcheck".to_owned(),
        token: CString::new(M::INFO.instantiation_token).expect("token without NUL"),
    };
    // The panic path must not print (the test harness captures output into a buffer
    // that grows): a silent hook for the duration of the check.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut report =
        Report { model: M::INFO.model_name, cycles: Vec::with_capacity(4 * PATHS.len() + 1) };

    // First cycle: nothing of the model has run yet (no table read by the driver).
    let base = live();
    {
        let mut f = Fmu::<M>::new(Version::Fmi3, &names, false, "first cycle of the process");
        f.init();
        f.steps(STEPS, None);
        f.terminate();
        f.free();
    }
    let first = live() - base;
    report.cycles.push(Cycle {
        path: "first cycle of the process (20 steps)",
        version: "fmi3",
        repetition: 1,
        left: Some(first),
    });

    let plan = Plan::new::<M>();
    for v in [Version::Fmi3, Version::Fmi2] {
        let vname = match v {
            Version::Fmi3 => "fmi3",
            Version::Fmi2 => "fmi2",
        };
        for path in PATHS {
            for repetition in 1..=2 {
                let base = live();
                let ran = run_path::<M>(v, path, &plan, &names);
                let left = live() - base;
                report.cycles.push(Cycle {
                    path: path.name(),
                    version: vname,
                    repetition,
                    left: ran.then_some(left),
                });
            }
        }
    }
    drop(plan);
    std::panic::set_hook(hook);
    report
}

/// [`check`], then panics with the report if any cycle left memory behind.
///
/// # Panics
/// A leak (the message is the report), or as [`check`].
pub fn assert_no_leaks<M: FmuModel>() {
    let report = check::<M>();
    assert!(report.leaks().is_empty(), "memory outlives freeInstance:\n{report}");
    // `cargo test -- --nocapture` shows the table of a passing check too.
    println!("{report}");
}
