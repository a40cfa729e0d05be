//! Criterion benchmarks of the hot paths (README.md, "Benchmarks"): run with
//! `cargo bench -p aiauv-dynamics -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use aiauv_dynamics::plant::{DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance, rk4_step};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{UnitQuaternion, Vector3};

/// A generic moving state: bent joints, tilted base, every velocity non-zero.
fn state() -> State {
    State {
        config: Config {
            eta1: Vector3::new(1.0, -2.0, 3.0),
            orientation: UnitQuaternion::from_euler_angles(0.2, -0.3, 1.1),
            q: Joints::from_fn(|j, _| 0.4 * (1.7 * j as f64).sin()),
        },
        zeta: Vec14::from_fn(|i, _| 0.3 * (0.9 * i as f64 + 0.4).cos()),
    }
}

fn inputs() -> PlantInputs {
    PlantInputs {
        tau_thr: Thrusts::from_fn(|k, _| 30.0 * (k as f64).sin()),
        tau_q: Joints::from_fn(|j, _| 2.0 * (j as f64).cos()),
        current_ned: Vector3::new(0.3, -0.2, 0.05),
    }
}

fn benches(c: &mut Criterion) {
    let robot = Robot::new(&Params::default()).unwrap();
    let s = state();
    let current = Vector3::new(0.3, -0.2, 0.05);
    let tau = Vec14::from_fn(|i, _| 5.0 * (i as f64).sin());
    c.bench_function("mass_matrix", |b| {
        b.iter(|| robot.mass_matrix(black_box(&s.config.q)))
    });
    c.bench_function("bias", |b| {
        b.iter(|| robot.bias(black_box(&s), black_box(&current)))
    });
    c.bench_function("forward_dynamics_hydro", |b| {
        b.iter(|| robot.forward_dynamics(black_box(&s), black_box(&tau), black_box(&current)))
    });
    let u = inputs();
    let plant = PlantState {
        rigid: s,
        thrust: Thrusts::zeros(),
    };
    c.bench_function("rk4_step", |b| {
        b.iter(|| {
            let mut p = black_box(plant);
            rk4_step(&robot, &mut p, black_box(&u), DEFAULT_DT_INTERNAL);
            p
        })
    });
    c.bench_function("advance_1ms", |b| {
        b.iter(|| {
            let mut p = black_box(plant);
            advance(&robot, &mut p, black_box(&u), 1e-3, DEFAULT_DT_INTERNAL).unwrap();
            p
        })
    });
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);
