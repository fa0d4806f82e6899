//! The life cycles a master can follow (the paths), and one cycle run through them.

use std::ptr::{null, null_mut};
use std::sync::atomic::Ordering;

use super::fmu::*;
use crate::log::Status;
use crate::model::FmuModel;

/// The life cycles of one check, each ending with `freeInstance`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Path {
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

pub(super) const PATHS: [Path; 18] = [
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
    pub(super) const fn name(self) -> &'static str {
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
pub(super) fn run_path<M: FmuModel>(v: Version, path: Path, plan: &Plan, n: &Names) -> bool {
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
