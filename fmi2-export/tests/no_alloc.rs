//! fmi2DoStep (and the get/set calls around it) must not touch the heap: the
//! backup is copied into preallocated buffers. Counted with a global allocator
//! in this test binary, per thread (tests/support/per_thread_allocations.rs).

include!("support/oscillator.rs");
pub type FmuModel = Oscillator;
include!("../src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("support/harness.rs");
}

include!("../../tests/support/per_thread_allocations.rs");

#[test]
fn stepping_does_not_allocate() {
    assert_the_counter_counts();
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
