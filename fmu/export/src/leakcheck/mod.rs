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
use std::ffi::CString;
use std::fmt::Write as _;

use crate::model::FmuModel;

#[macro_use]
mod fmu;
mod paths;

use fmu::{Fmu, Names, Plan, STEPS, Version};
use paths::{PATHS, run_path};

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
