//! The plant's integration layer: sub-stepping, error handling, thruster and joint-torque
//! saturation, thruster lag.

mod common;

use aiauv_dynamics::plant::{
    DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance, applied_joint_torque, applied_thrust,
    derivative, rk4_step,
};
use aiauv_dynamics::{Joints, Params, Robot, Thrusts};
use common::Rng;
use nalgebra::Vector3;

fn setup(params: &Params, seed: u64) -> (Robot, PlantState, PlantInputs) {
    let robot = Robot::new(params).unwrap();
    let mut rng = Rng::new(seed);
    let mut rigid = rng.state();
    rigid.zeta *= 0.3;
    let u = PlantInputs {
        tau_thr: Thrusts::from_fn(|_, _| rng.sym(80.0)),
        tau_q: Joints::from_fn(|_, _| rng.sym(2.0)),
        current_ned: Vector3::new(0.2, 0.1, -0.05),
    };
    (
        robot,
        PlantState {
            rigid,
            thrust: Thrusts::zeros(),
        },
        u,
    )
}

#[test]
fn advance_takes_ceil_h_over_dt_max_equal_substeps() {
    let (robot, s0, u) = setup(&Params::default(), 41);
    for (h, dt_max, n) in [
        (1e-3, 1e-3, 1),
        (1e-3, 4e-4, 3),
        (0.01, 1e-3, 10),
        (1e-3, 0.1, 1),
        (0.003, 0.001, 3),
    ] {
        let mut a = s0;
        advance(&robot, &mut a, &u, h, dt_max).unwrap();
        let mut b = s0;
        for _ in 0..n {
            rk4_step(&robot, &mut b, &u, h / n as f64);
        }
        // The same arithmetic in the same order: bit-identical.
        assert_eq!(a, b, "h = {h}, dt_max = {dt_max}, n = {n}");
    }
    // h = 0 does nothing.
    let mut a = s0;
    advance(&robot, &mut a, &u, 0.0, DEFAULT_DT_INTERNAL).unwrap();
    assert_eq!(a, s0);
}

#[test]
fn invalid_steps_are_rejected_and_leave_the_state() {
    let (robot, s0, u) = setup(&Params::default(), 42);
    for (h, dt_max, name) in [
        (-1e-3, 1e-3, "h"),
        (f64::NAN, 1e-3, "h"),
        (f64::INFINITY, 1e-3, "h"),
        (1e-3, 0.0, "dt_max"),
        (1e-3, -1.0, "dt_max"),
        (1e-3, f64::NAN, "dt_max"),
    ] {
        let mut s = s0;
        let e = advance(&robot, &mut s, &u, h, dt_max).unwrap_err();
        assert_eq!(e.quantity, name);
        assert_eq!(s, s0);
        assert!(e.to_string().contains(name));
    }
}

#[test]
fn a_non_finite_state_is_reported_by_name_and_rolled_back() {
    let (robot, s0, u) = setup(&Params::default(), 43);
    // A NaN joint torque makes the joint accelerations NaN in the first stage.
    let mut bad = u;
    bad.tau_q[3] = f64::NAN;
    let mut s = s0;
    let e = advance(&robot, &mut s, &bad, 1e-2, 1e-3).unwrap_err();
    assert_eq!(s, s0, "the state must be as before the call");
    assert!(
        ["eta1", "orientation", "q", "zeta"].contains(&e.quantity),
        "{e}"
    );
    assert!(e.to_string().contains("non-finite"));
    // An overflowing current (1e308 m/s) blows up the drag: caught, rolled back too, and a
    // good call afterwards still works from the untouched state.
    let mut huge = u;
    huge.current_ned = Vector3::new(1e308, 0.0, 0.0);
    let e = advance(&robot, &mut s, &huge, 1e-3, 1e-3).unwrap_err();
    assert_eq!(s, s0);
    assert_eq!(e.quantity, "eta1");
    advance(&robot, &mut s, &u, 1e-3, 1e-3).unwrap();
    assert_ne!(s, s0);
}

#[test]
fn thrust_saturates_at_thrust_max() {
    let (robot, mut s, u) = setup(&Params::default(), 44);
    let applied = applied_thrust(&robot, &s, &u);
    for k in 0..7 {
        assert_eq!(applied[k], u.tau_thr[k].clamp(-50.0, 50.0));
    }
    assert!(
        u.tau_thr.amax() > 50.0,
        "the test must saturate some thruster"
    );
    advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
    assert_eq!(
        s.thrust, applied,
        "with no lag the state holds the applied force"
    );
    // The saturated command is what drives the dynamics: same zeta_dot as with the clamped input.
    let clamped = PlantInputs {
        tau_thr: applied,
        ..u
    };
    assert_eq!(
        derivative(&robot, &s, &u).zeta_dot,
        derivative(&robot, &s, &clamped).zeta_dot
    );
}

#[test]
fn joint_torques_saturate_at_tau_q_max() {
    // Per-joint limits (different on purpose), commands beyond them on some joints only.
    let limits = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
    let (robot, mut s, mut u) = setup(
        &Params {
            tau_q_max: limits,
            ..Params::default()
        },
        47,
    );
    u.tau_q = Joints::from_column_slice(&[-1.5, 1.9, 9.0, -4.0, -50.0, 0.25, 7.5, -8.0]);
    let applied = applied_joint_torque(&robot, &u);
    assert_eq!(
        applied.as_slice(),
        &[-1.0, 1.9, 3.0, -4.0, -5.0, 0.25, 7.0, -8.0],
        "clamped where beyond the limit, the command itself (bit for bit) at or within it"
    );
    // The applied torque is what drives the dynamics, in the derivative and in the integrator.
    let clamped = PlantInputs {
        tau_q: applied,
        ..u
    };
    assert_eq!(
        derivative(&robot, &s, &u).zeta_dot,
        derivative(&robot, &s, &clamped).zeta_dot
    );
    assert_ne!(
        derivative(&robot, &s, &u).zeta_dot,
        derivative(&Robot::new(&Params::default()).unwrap(), &s, &u).zeta_dot,
        "the limits of 1..8 N m must change something"
    );
    let mut s_clamped = s;
    advance(&robot, &mut s, &u, 0.01, DEFAULT_DT_INTERNAL).unwrap();
    advance(&robot, &mut s_clamped, &clamped, 0.01, DEFAULT_DT_INTERNAL).unwrap();
    assert_eq!(s, s_clamped);
    // A non-finite command stays non-finite (and is then reported by the integrator).
    u.tau_q[2] = f64::NAN;
    assert!(applied_joint_torque(&robot, &u)[2].is_nan());
}

#[test]
fn thruster_lag_follows_the_exact_first_order_response() {
    // x(t) = sat(u) + (x0 - sat(u)) exp(-t / T): the lag is integrated exactly, so after any
    // number of steps the thrust state matches the closed form to round-off (1e-12 N).
    let t_thr = 0.08;
    let (robot, mut s, u) = setup(
        &Params {
            thruster_time_constant: t_thr,
            ..Params::default()
        },
        45,
    );
    let target = u.tau_thr.map(|x| x.clamp(-50.0, 50.0));
    let x0 = Thrusts::from_fn(|k, _| 10.0 - 3.0 * k as f64);
    s.thrust = x0;
    // With a lag, the applied force is the lag state, not the command.
    assert_eq!(applied_thrust(&robot, &s, &u), x0);
    let d = derivative(&robot, &s, &u);
    assert!((d.thrust_dot - (target - x0) / t_thr).amax() < 1e-12);
    for step in 1..=300 {
        advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
        let t = step as f64 * 1e-3;
        let exact = target + (x0 - target) * (-t / t_thr).exp();
        assert!((s.thrust - exact).amax() < 1e-12, "t = {t}");
    }
    // Even a time constant far below the step is stable (no RK4 stiffness limit).
    let (robot, mut s, u) = setup(
        &Params {
            thruster_time_constant: 1e-6,
            ..Params::default()
        },
        45,
    );
    advance(&robot, &mut s, &u, 1e-3, 1e-3).unwrap();
    assert!((s.thrust - target).amax() < 1e-9);
}

#[test]
fn derivative_is_the_kinematics_and_dynamics_of_the_model() {
    let (robot, s, u) = setup(&Params::default(), 46);
    let d = derivative(&robot, &s, &u);
    let z = &s.rigid.zeta;
    let quat = s.rigid.config.orientation;
    // eta1_dot = R v (eq. 5, with R body -> NED: erratum 5).
    assert!((d.eta1_dot - quat * Vector3::new(z[0], z[1], z[2])).amax() < 1e-14);
    // q_dot = zeta[6..].
    assert_eq!(d.q_dot, z.fixed_rows::<8>(6).into_owned());
    // quat_dot = 1/2 quat (0, omega): the rotation over a small time matches exp(omega dt).
    let dt = 1e-7;
    let stepped =
        nalgebra::UnitQuaternion::from_quaternion(quat.into_inner() + d.orientation_dot * dt);
    let exact =
        quat * nalgebra::UnitQuaternion::from_scaled_axis(Vector3::new(z[3], z[4], z[5]) * dt);
    assert!(stepped.angle_to(&exact) < 1e-13);
    // zeta_dot from eq. (1) with tau = T(q) sat(tau_thr) + [0; tau_q].
    let thrust = applied_thrust(&robot, &s, &u);
    let mut tau = robot.thruster_matrix(&s.rigid.config.q) * thrust;
    for k in 0..8 {
        tau[6 + k] += u.tau_q[k];
    }
    let expected = robot.forward_dynamics(&s.rigid, &tau, &u.current_ned);
    assert!((d.zeta_dot - expected).amax() < 1e-10);
}

#[test]
fn the_quaternion_stays_unit() {
    let (robot, mut s, u) = setup(&Params::default(), 47);
    for _ in 0..2000 {
        advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
        assert!((s.rigid.config.orientation.norm() - 1.0).abs() < 1e-15);
    }
}
