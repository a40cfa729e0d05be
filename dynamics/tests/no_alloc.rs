//! `plant::advance` must not touch the heap (it runs inside fmi2DoStep at every communication
//! step). A counting global allocator records every allocation made by this thread.
//!
//! This file is its own test binary so that no other test shares the allocator
//! (tests/support/per_thread_allocations.rs: per thread, so the test harness's own threads
//! cannot disturb it).

use aiauv_dynamics::plant::{DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14};
use nalgebra::Vector3;

include!("../../tests/support/per_thread_allocations.rs");

#[test]
fn advance_does_not_allocate() {
    let params = Params {
        thruster_time_constant: 0.05,
        ..Params::default()
    };
    let robot = Robot::new(&params).unwrap();
    let mut s = PlantState {
        rigid: State {
            config: Config {
                q: Joints::from_fn(|i, _| 0.3 * (i as f64 - 3.5)),
                ..Config::straight()
            },
            zeta: Vec14::from_fn(|i, _| 0.1 * (i as f64).sin()),
        },
        thrust: Thrusts::zeros(),
    };
    let u = PlantInputs {
        tau_thr: Thrusts::from_fn(|i, _| 60.0 * (i as f64).cos()),
        tau_q: Joints::from_fn(|i, _| (i as f64).sin()),
        current_ned: Vector3::new(0.3, 0.1, 0.0),
    };
    assert_the_counter_counts();

    let before = allocations();
    for _ in 0..10 {
        advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
    }
    // Also the error path (non-finite input) and several sub-steps per call.
    let bad = PlantInputs {
        tau_q: Joints::from_element(f64::NAN),
        ..u
    };
    let err = advance(&robot, &mut s, &bad, 1e-3, DEFAULT_DT_INTERNAL / 4.0);
    let after = allocations();
    assert!(err.is_err());
    assert_eq!(
        after - before,
        0,
        "plant::advance allocated {} times",
        after - before
    );
}
