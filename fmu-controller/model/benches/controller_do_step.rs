//! One controller doStep through the `Model` interface (M(q) and its Cholesky
//! factor, the observer, the IK reference with J_ee, the STA, the control law,
//! T(q) and the allocation, the outputs). Target: <= 5 us.

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::model::vr;
use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_export::{Model, Values};

use fmi2_export::logging::Silent;

fn start_values() -> Values {
    fmi2_export::instance::start_values(ControllerModel::info())
}

fn bench(c: &mut Criterion) {
    let mut v = start_values();
    let q = [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0];
    v.real[vr::XI + 6..vr::XI + 14].copy_from_slice(&q);
    let mut m = ControllerModel::new();
    m.exit_initialization(&mut v, &mut Silent).unwrap();
    let mut t = 0.0;
    for _ in 0..100 {
        m.do_step(&mut v, t, 1e-3, &mut Silent).unwrap();
        t += 1e-3;
    }
    c.bench_function("controller_do_step", |b| {
        b.iter(|| {
            m.do_step(&mut v, t, 1e-3, &mut Silent).unwrap();
            t += 1e-3;
        })
    });
}

/// The dynamics-library calls one doStep makes, for the README's breakdown
/// (and the M(q) factorisation, nalgebra's and the controller's).
fn parts(c: &mut Criterion) {
    use aiauv_dynamics::{Params, Robot};
    let robot = Robot::new(&Params::default()).unwrap();
    let q =
        aiauv_dynamics::Joints::from_column_slice(&[0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0]);
    let mut g = c.benchmark_group("parts");
    g.bench_function("mass_matrix", |b| {
        b.iter(|| robot.mass_matrix(std::hint::black_box(&q)))
    });
    let m = robot.mass_matrix(&q);
    g.bench_function("cholesky14", |b| {
        b.iter(|| std::hint::black_box(m).cholesky())
    });
    // What the controller factors M(q) with (reciprocal pivots, same factor).
    g.bench_function("cholesky_factor14", |b| {
        b.iter(|| aiauv_controller_model::linalg::CholeskyFactor::new(std::hint::black_box(&m)))
    });
    g.bench_function("thruster_matrix", |b| {
        b.iter(|| robot.thruster_matrix(std::hint::black_box(&q)))
    });
    g.bench_function("end_effector_jacobian", |b| {
        b.iter(|| robot.end_effector_jacobian(std::hint::black_box(&q)))
    });
    let cfg = aiauv_dynamics::Config {
        q,
        ..aiauv_dynamics::Config::straight()
    };
    g.bench_function("end_effector_pose", |b| {
        b.iter(|| robot.end_effector_pose(std::hint::black_box(&cfg)))
    });
    g.finish();
}

criterion_group!(benches, bench, parts);
criterion_main!(benches);
