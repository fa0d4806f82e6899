//! The leak check catches what issue 19 was: a variable table built once into a
//! static (`LazyLock`), which every load of the library leaks when a master unloads it
//! after `freeInstance`; and memory that a model keeps per step. Negative controls for
//! the FMU crates' `free_instance_frees_everything` tests.

use std::borrow::Cow;
use std::sync::LazyLock;

use uavtrack_fmu_export::leakcheck::{CountingAllocator, check};
use uavtrack_fmu_export::{
    DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelError, ModelInfo,
    STANDARD_LOG_CATEGORIES, StepOutcome, ValueRef, Variable,
};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

const INFO: ModelInfo = ModelInfo {
    model_name: "leaky",
    model_identifier: "leaky",
    instantiation_token: "{leaky}",
    description: "leak-check negative control",
    generation_tool: "tests",
    default_experiment: DefaultExperiment {
        start_time_s: 0.0,
        stop_time_s: 1.0,
        step_size_s: 0.01,
    },
    can_handle_variable_step: true,
    supports_model_exchange: false,
    log_categories: STANDARD_LOG_CATEGORIES,
};

fn table() -> Vec<Variable> {
    let mut v = vec![Variable::time(0)];
    for i in 0..4 {
        v.push(Variable::float64(1 + i as u32, "x").in_array("slot", i).output());
    }
    v
}

/// The pattern of issue 19: the table in a `LazyLock`, built on first use.
static CACHED: LazyLock<Vec<Variable>> = LazyLock::new(table);

/// `HOARD` false: table cached in a static; true: a fresh table, but every step keeps
/// 64 bytes in the model, given to the host with `Box::leak`.
#[derive(Clone)]
struct Leaky<const HOARD: bool>;

impl<const HOARD: bool> FmuModel for Leaky<HOARD> {
    const INFO: ModelInfo = INFO;
    fn variables() -> Cow<'static, [Variable]> {
        if HOARD { Cow::Owned(table()) } else { Cow::Borrowed(&CACHED) }
    }
    fn new(_: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self)
    }
    fn get_f64(&self, vr: ValueRef) -> Option<f64> {
        (1..=4).contains(&vr).then_some(0.0)
    }
    fn set_f64(&mut self, _: ValueRef, _: f64) -> Result<(), ModelError> {
        Err("outputs only".into())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut Logger) -> Result<StepOutcome, ModelError> {
        if HOARD {
            std::hint::black_box(Box::leak(Box::new([0u8; 64])));
        }
        Ok(StepOutcome::Continue)
    }
    fn serialize(&self) -> Vec<u8> {
        Vec::new()
    }
    fn deserialize(&mut self, _: &[u8]) -> Result<(), ModelError> {
        Ok(())
    }
}

#[test]
fn a_table_cached_in_a_static_is_a_leak_of_the_first_cycle() {
    let r = check::<Leaky<false>>();
    let leaks = r.leaks();
    assert_eq!(leaks.len(), 1, "{r}");
    assert!(leaks[0].path.starts_with("first cycle"), "{r}");
    // One Vec of 5 variables and 4 owned names.
    assert_eq!(leaks[0].left.unwrap().blocks, 5, "{r}");
}

#[test]
fn memory_kept_per_step_is_a_leak_of_every_stepping_cycle() {
    let r = check::<Leaky<true>>();
    let first = r.cycles[0].left.unwrap();
    assert_eq!(first.bytes, 20 * 64, "{r}");
    let normal: Vec<_> = r.cycles.iter().filter(|c| c.path.starts_with("normal")).collect();
    assert_eq!(normal.len(), 4, "{r}");
    assert!(normal.iter().all(|c| c.left.unwrap().bytes == 20 * 64), "{r}");
    // Paths without a step leave nothing.
    assert!(
        r.cycles.iter().filter(|c| c.path == "free right after instantiate").all(|c| c
            .left
            .unwrap()
            .bytes
            == 0)
    );
}
