//! Every byte the servo FMU allocates is freed by `freeInstance`, on every life cycle
//! of FMI 3.0 and 2.0, from the very first instance of the process on (a master may
//! unload the library after each instance: nothing may stay behind in a static). The
//! export layer's leak check, counted by the allocator (issue 19).

use uavtrack_fmu_export::leakcheck::{CountingAllocator, assert_no_leaks};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

#[test]
fn free_instance_frees_everything() {
    assert_no_leaks::<servo_fmu::ServoFmu>();
}
