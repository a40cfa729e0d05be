//! fmi2DoStep (and the get/set calls around it) must not touch the heap: the
//! backup is copied into preallocated buffers. Counted with a global allocator
//! in this test binary (one test only, so no other thread allocates meanwhile).

include!("support/oscillator.rs");
pub type FmuModel = Oscillator;
include!("../src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("support/harness.rs");
}

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    let f = harness::Fmu::initialized(0.0);
    let mut x = [0.0; 3];
    let vr_out = [vr::X, vr::V, vr::ENERGY];
    // Warm up once (nothing should be lazily allocated, but be fair).
    assert_eq!(f.step(0.0, 0.01), harness::OK);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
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
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert_eq!(
        after - before,
        0,
        "heap allocations in 1000 set/doStep/get cycles"
    );
    assert!(x[0].is_finite());
}
