//! The plant's fmi2DoStep (and the set/get calls around it) must not touch the heap, with every
//! sensor stage on (noise, bias, quantisation, dropout, sample and hold, latency, drift) and
//! with it all off: a counting global allocator around 1000 steps of the C API (the export
//! layer's doStep backup, which copies the model with its delay line, included). Its own test
//! binary, so that no other test shares the allocator.

pub type FmuModel = aiauv_plant_model::PlantModel;
include!("../../../fmi2-export/src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("../../../fmi2-export/tests/support/harness.rs");
}

include!("../../../tests/support/per_thread_allocations.rs");

use aiauv_plant_model::model::vr;
use harness::{Fmu, OK};

const H: f64 = 1e-3;

fn range(at: usize, n: usize) -> Vec<u32> {
    (at as u32..(at + n) as u32).collect()
}

/// An initialised instance, with the whole sensor on if `sensor`.
fn instance(sensor: bool) -> Fmu {
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    if sensor {
        let set =
            |at: usize, n: usize, x: f64| assert_eq!(f.set_real(&range(at, n), &vec![x; n]), OK);
        set(vr::XI_NOISE_STD, 14, 1e-3);
        set(vr::XI_BIAS, 14, 2e-3);
        set(vr::XI_QUANTUM + 6, 8, 3.835e-4);
        set(vr::XI_DROPOUT_PROBABILITY, 1, 0.1);
        set(vr::XI_SAMPLE_PERIOD, 6, 0.01);
        set(vr::XI_LATENCY, 1, 0.02);
        set(vr::XI_DRIFT_STD, 14, 5e-3);
        set(vr::XI_DRIFT_TIME, 1, 30.0);
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    f
}

#[test]
fn do_step_does_not_allocate_with_the_sensor_on_or_off() {
    assert_the_counter_counts();
    for sensor in [true, false] {
        let f = instance(sensor);
        let thrust_vr = range(vr::TAU_THR, 7);
        let out_vr = range(vr::XI_MEASURED, 14);
        let mut measured = [0.0; 14];
        // Warm up once (nothing should be lazily allocated, but be fair).
        assert_eq!(f.step(0.0, H), OK);
        let before = allocations();
        for k in 1..=1000 {
            let u = [
                5.0 * (k as f64 * 0.01).sin(),
                -3.0,
                10.0,
                9.0,
                2.0,
                -4.0,
                1.0,
            ];
            unsafe {
                assert_eq!(fmi2SetReal(f.c, thrust_vr.as_ptr(), 7, u.as_ptr()), OK);
                assert_eq!(fmi2DoStep(f.c, k as f64 * H, H, 0), OK);
                assert_eq!(
                    fmi2GetReal(f.c, out_vr.as_ptr(), 14, measured.as_mut_ptr()),
                    OK
                );
            }
        }
        let allocated = allocations() - before;
        assert_eq!(
            allocated, 0,
            "sensor on: {sensor}: {allocated} allocations in 1000 steps"
        );
        assert!(measured.iter().all(|x| x.is_finite()));
    }
}
