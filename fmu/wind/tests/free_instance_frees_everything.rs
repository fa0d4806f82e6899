//! Every byte the wind FMU allocates is freed by `freeInstance`, on every life cycle of
//! FMI 3.0 and 2.0 (the export layer's leak check, counted by the allocator).

use uavtrack_fmu_export::leakcheck::{CountingAllocator, assert_no_leaks};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

#[test]
fn free_instance_frees_everything() {
    assert_no_leaks::<wind_fmu::WindFmu>();
}
