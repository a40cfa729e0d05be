//! The step study that sets the default internal step (plant parameter `dt_internal`):
//! xi at the default step must be within 1e-6 of xi at a 10x smaller step on a demanding input.
//! `cargo test --release -p aiauv-dynamics --test step_study -- --nocapture` prints the table
//! of the crate README, which the second test checks figure by figure.

mod common;

use aiauv_dynamics::kinematics::euler_from_quaternion;
use aiauv_dynamics::plant::{DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14};
use nalgebra::{SVector, Vector3};

/// Communication step of the study [s]: inputs are held over it, as a master does.
const H: f64 = 0.02;
/// Simulated time [s].
const T_END: f64 = 5.0;

/// xi = [eta1; eta2; q].
fn xi(s: &State, previous: &Vector3<f64>) -> SVector<f64, 14> {
    let e = euler_from_quaternion(&s.config.orientation, Some(previous));
    let mut x = SVector::<f64, 14>::zeros();
    x.fixed_rows_mut::<3>(0).copy_from(&s.config.eta1);
    x.fixed_rows_mut::<3>(3).copy_from(&e);
    x.fixed_rows_mut::<8>(6).copy_from(&s.config.q);
    x
}

/// Joint-torque amplitude of the default scenario [N m]: the robot then rolls and bends at up
/// to about 10 rad/s, several times faster than a tracking controller moves it.
const TORQUE: f64 = 3.0;

/// The demanding input at time t: thrust commands of 70 N amplitude (saturating at 50 N),
/// joint torques of amplitude `torque`, all with different frequencies so every DOF moves,
/// in a 0.5 m/s current, with a 50 ms thruster lag.
fn input(t: f64, torque: f64) -> PlantInputs {
    PlantInputs {
        tau_thr: Thrusts::from_fn(|k, _| {
            70.0 * (1.3 * t * (1.0 + 0.37 * k as f64) + k as f64).sin()
        }),
        tau_q: Joints::from_fn(|j, _| {
            torque * (2.1 * t * (1.0 + 0.23 * j as f64) + 0.5 * j as f64).sin()
        }),
        current_ned: Vector3::new(0.4, -0.3, 0.1),
    }
}

/// Runs the scenario at internal step `dt` and returns xi every communication step and the
/// largest |zeta_i| met.
fn run(robot: &Robot, dt: f64, torque: f64) -> (Vec<SVector<f64, 14>>, f64) {
    let mut s = PlantState {
        rigid: State {
            config: Config {
                q: Joints::from_fn(|j, _| 0.2 * (j as f64 - 3.5).sin()),
                ..Config::straight()
            },
            zeta: Vec14::from_fn(|i, _| 0.2 * (1.0 + i as f64).cos()),
        },
        thrust: Thrusts::zeros(),
    };
    let n = (T_END / H).round() as usize;
    let mut out = Vec::with_capacity(n);
    let mut eta2 = Vector3::zeros();
    let mut fastest: f64 = 0.0;
    for k in 0..n {
        advance(robot, &mut s, &input(k as f64 * H, torque), H, dt).unwrap();
        let x = xi(&s.rigid, &eta2);
        eta2 = x.fixed_rows::<3>(3).into_owned();
        out.push(x);
        fastest = fastest.max(s.rigid.zeta.amax());
    }
    (out, fastest)
}

fn max_difference(a: &[SVector<f64, 14>], b: &[SVector<f64, 14>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).amax())
        .fold(0.0, f64::max)
}

fn robot() -> Robot {
    Robot::new(&Params {
        thruster_time_constant: 0.05,
        ..Params::default()
    })
    .unwrap()
}

#[test]
fn default_step_is_within_1e_6_of_a_ten_times_smaller_step() {
    let robot = robot();
    let (coarse, fastest) = run(&robot, DEFAULT_DT_INTERNAL, TORQUE);
    let (fine, _) = run(&robot, DEFAULT_DT_INTERNAL / 10.0, TORQUE);
    let err = max_difference(&coarse, &fine);
    // The scenario is demanding: the robot translates, turns and bends substantially.
    let last = coarse.last().unwrap();
    println!("dt = {DEFAULT_DT_INTERNAL}: max |xi - xi_ref| = {err:e}, max |zeta_i| = {fastest}");
    assert!(last.fixed_rows::<3>(0).norm() > 1.0);
    assert!(last.fixed_rows::<8>(6).amax() > 0.3);
    assert!(fastest > 5.0);
    assert!(err <= 1e-6, "max |xi(dt) - xi(dt/10)| = {err:e}");
}

/// The table of the crate README ("Step study: the default internal step"), as measured:
/// (torque amplitude [N m], max |zeta_i|, error at dt = 4, 2, 1, 0.5, 0.25 ms).
const README_TABLE: [(f64, f64, [f64; 5]); 5] = [
    (1.0, 10.8, [1.9e-6, 1.2e-7, 7.5e-9, 4.6e-10, 9.2e-11]),
    (2.0, 9.3, [6.1e-7, 3.7e-8, 2.1e-9, 1.8e-10, 6.4e-12]),
    (3.0, 10.2, [5.1e-5, 3.6e-6, 1.7e-7, 4.7e-9, 2.2e-10]),
    (5.0, 18.0, [2.4e-3, 1.5e-4, 9.5e-6, 6.1e-7, 3.8e-8]),
    (10.0, 27.9, [2.0e-2, 1.4e-3, 9.8e-5, 6.9e-6, 3.8e-7]),
];

/// Every figure of the README's table, recomputed (about 13 s in release; 14 s of it the
/// 10x finer reference runs). The README prints two digits, so each value must be within
/// 10 % of it, plus a factor 1.5 below 1e-10 where round-off of the reference run (about
/// 1e-12 on a 1 m scale) is a visible share of the difference. And the claim beside it:
/// where the error is well above round-off (> 1e-8), halving dt divides it by 8..32
/// (RK4's 16, with the held inputs' switching adding some scatter).
#[test]
fn step_study_table_matches_the_readme() {
    let robot = robot();
    for (torque, zeta_readme, errors) in README_TABLE {
        let mut previous: Option<f64> = None;
        for (dt, readme) in [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4].into_iter().zip(errors) {
            let (coarse, fastest) = run(&robot, dt, torque);
            let (fine, _) = run(&robot, dt / 10.0, torque);
            let err = max_difference(&coarse, &fine);
            println!(
                "torque {torque} N m, dt = {dt:e}: max |xi - xi_ref| = {err:.1e}, max |zeta_i| = {fastest:.1}"
            );
            let tol = if readme < 1e-10 { 0.5 } else { 0.1 };
            assert!(
                (err / readme - 1.0).abs() <= tol,
                "torque {torque}, dt {dt}: {err:e} against the README's {readme:e}"
            );
            assert!(
                (fastest - zeta_readme).abs() <= 0.05,
                "torque {torque}: max |zeta_i| {fastest}"
            );
            if let Some(p) = previous
                && err > 1e-8
            {
                let ratio = p / err;
                assert!(
                    (8.0..=32.0).contains(&ratio),
                    "torque {torque}, dt {dt}: ratio {ratio}"
                );
            }
            previous = Some(err);
        }
    }
}
