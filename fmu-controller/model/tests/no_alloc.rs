//! doStep must not touch the heap (the export layer's contract, and a real-time
//! requirement): a counting global allocator around 1000 controller steps.

mod common;

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::model::vr;
use common::{Silent, start_values};
use fmi2_export::{Model, Values};

include!("../../../tests/support/per_thread_allocations.rs");

/// The model initialised from `v`, its set-point then moved 3 m in y: the
/// steps go through saturation and the warm-up of the first step.
fn started_towards_a_far_set_point(v: &mut Values) -> ControllerModel {
    let mut m = ControllerModel::new();
    m.exit_initialization(v, &mut Silent).unwrap();
    v.real[vr::EE_SP_POSITION + 1] = 3.0;
    m
}

#[test]
fn do_step_does_not_allocate() {
    assert_the_counter_counts();
    // Without and with the thruster lag model (whose path needs measured
    // forces: fed here as a lagging echo of the outputs), the PD baseline and
    // the measurement-noise settings (observer band, bandwidth-limited STA),
    // and the real robot's levelling, anti-windup (v bled on clipped steps)
    // and fault detection with thruster 1 dead (its measured force 0: found,
    // then allocated around), with 10 steps of an implausible measured force.
    // The start shape (|q| = 0.485 rad) is inside the IK bend barrier's range,
    // so that path runs too. One test, so that no other test's allocations
    // land in the count.
    // And the real-sensor settings' model terms in the observer (one
    // inverse-dynamics pass per step) with their band and its innovation
    // schedule (a threshold of 1e-6 raises the band on the set-point move).
    for (lag, law, bandwidth, fault, model) in [
        (0.0, 0, 0.0, false, false),
        (0.1, 0, 0.0, false, false),
        (0.0, 1, 0.0, false, false),
        (0.0, 0, 10.0, false, false),
        (0.0, 0, 0.0, true, false),
        (0.0, 0, 0.8, false, true),
    ] {
        let mut v = start_values::<ControllerModel>();
        let q = [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0];
        v.real[vr::XI + 6..vr::XI + 14].copy_from_slice(&q);
        v.real[vr::THRUSTER_TIME_CONSTANT] = lag;
        v.integer[vr::CONTROL_LAW] = law;
        v.real[vr::OBSERVER_BANDWIDTH..vr::OBSERVER_BANDWIDTH + 14].fill(bandwidth);
        v.real[vr::STA_BANDWIDTH] = 0.4 * bandwidth;
        v.boolean[vr::OBSERVER_MODEL] = model;
        if model {
            let th = vr::OBSERVER_INNOVATION_THRESHOLD;
            v.real[th..th + 14].fill(1e-6);
            v.real[vr::OBSERVER_GAIN_MAX] = 4.0;
            // The band that follows the noise, quickened by the quiet
            // measurement (its groups' medians sorted on the stack).
            let nd = vr::OBSERVER_NOISE_DESIGN;
            v.real[nd..nd + 14].fill(1e-5);
        }
        if fault {
            v.integer[vr::THRUSTER_FAULT_DETECTION] = 1;
            v.real[vr::IK_LEVEL_GAIN] = 4.0;
            v.integer[vr::ANTI_WINDUP] = 2;
        }
        let mut m = started_towards_a_far_set_point(&mut v);
        let before = allocations();
        let mut t = 0.0;
        for k in 0..1000 {
            // A measurement that moves, so every branch of the observer is used.
            v.real[vr::XI + 2] = 1e-4 * (k as f64 * 0.01).sin();
            if lag > 0.0 {
                for i in 0..7 {
                    let (c, x) = (v.real[vr::TAU_THR + i], v.real[vr::THRUST_MEASURED + i]);
                    v.real[vr::THRUST_MEASURED + i] = x + 0.01 * (c - x);
                }
                for i in 0..8 {
                    v.real[vr::TAU_Q_MEASURED + i] = v.real[vr::TAU_Q + i];
                }
            }
            if fault {
                for i in 0..7 {
                    v.real[vr::THRUST_MEASURED + i] =
                        if i == 0 { 0.0 } else { v.real[vr::TAU_THR + i] };
                }
                for i in 0..8 {
                    v.real[vr::TAU_Q_MEASURED + i] = v.real[vr::TAU_Q + i];
                }
                // And through the implausible-measurement path.
                if (500..510).contains(&k) {
                    v.real[vr::THRUST_MEASURED + 3] = 1e6;
                }
            }
            m.do_step(&mut v, t, 1e-3, &mut Silent).unwrap();
            t += 1e-3;
        }
        let after = allocations();
        if fault {
            assert_eq!(
                v.real[vr::THRUSTER_EFFECTIVENESS],
                0.0,
                "thruster 1 not found failed"
            );
        }
        assert_eq!(
            after - before,
            0,
            "lag {lag}, control_law {law}, bandwidth {bandwidth}, fault {fault}, model {model}: doStep allocated {} times in 1000 steps",
            after - before
        );
    }
    // The real robot's unloading term: a nearly straight body rolled
    // 0.13 rad (its restoring moment needs 0.78 of thrust_max) towards a far
    // set-point that loads the thrusters. The term's path runs: the
    // reference differs from the one without it.
    let run = |unload_gain: f64| {
        let mut v = start_values::<ControllerModel>();
        v.real[vr::XI + 3] = 0.13;
        let q = [0.05, -0.04, 0.06, 0.03, -0.05, 0.04, 0.02, -0.03];
        v.real[vr::XI + 6..vr::XI + 14].copy_from_slice(&q);
        v.real[vr::IK_LEVEL_GAIN] = 4.0;
        v.real[vr::IK_UNLOAD_GAIN] = unload_gain;
        v.integer[vr::ANTI_WINDUP] = 2;
        let mut m = started_towards_a_far_set_point(&mut v);
        let before = allocations();
        let mut t = 0.0;
        for _ in 0..1000 {
            m.do_step(&mut v, t, 1e-3, &mut Silent).unwrap();
            t += 1e-3;
        }
        let allocated = allocations() - before;
        assert_eq!(
            allocated, 0,
            "unload_gain {unload_gain}: doStep allocated {allocated} times in 1000 steps"
        );
        v.real[vr::XI_D..vr::XI_D + 14].to_vec()
    };
    assert_ne!(run(2.0), run(0.0), "the unloading term did not act");
}
