//! fmi2DoStep (and the get/set calls around it) must not touch the heap: the
//! backup is copied into preallocated buffers. Counted with a global allocator
//! in this test binary, per thread.

include!("support/oscillator.rs");
pub type FmuModel = Oscillator;
include!("../src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("support/harness.rs");
}

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    // Per thread, as in the dynamics crate's and the controller's no_alloc
    // tests: the test harness's own threads may allocate meanwhile.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    let seen = allocations();
    drop(std::hint::black_box(vec![0u8; 64]));
    assert!(
        allocations() > seen,
        "the counter sees this thread's allocations"
    );
    let f = harness::Fmu::initialized(0.0);
    let mut x = [0.0; 3];
    let vr_out = [vr::X, vr::V, vr::ENERGY];
    // Warm up once (nothing should be lazily allocated, but be fair).
    assert_eq!(f.step(0.0, 0.01), harness::OK);
    let before = allocations();
    let mut t = 0.01;
    for i in 0..1000 {
        let force = (i as f64 * 0.01).sin();
        unsafe {
            assert_eq!(fmi2SetReal(f.c, &vr::F, 1, &force), harness::OK);
            assert_eq!(fmi2DoStep(f.c, t, 0.01, 0), harness::OK);
            assert_eq!(
                fmi2GetReal(f.c, vr_out.as_ptr(), 3, x.as_mut_ptr()),
                harness::OK
            );
        }
        t += 0.01;
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "heap allocations in 1000 set/doStep/get cycles"
    );
    assert!(x[0].is_finite());
}
