//! Conservation laws of the model (README.md, "Tests"): energy without
//! dissipation, energy change = joint work, and total momentum (bodies + added fluid mass)
//! under internal joint torques. Run with `--release` for speed (they also pass in debug).

mod common;

use aiauv_dynamics::plant::{DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance};
use aiauv_dynamics::{Joints, Params, Robot, State, Thrusts};
use common::Rng;

fn start(rng: &mut Rng, speed: f64) -> State {
    let mut s = rng.state();
    s.zeta *= speed;
    s
}

#[test]
fn energy_is_conserved_without_dissipation() {
    // Params::conservative(): added mass and hydrostatics (z_g = 0.015 m restoring moment),
    // every damping coefficient zero; no thrust, no torque, 20 s at the default step.
    // RK4's local error at 1 ms on these motions (rates <= 1 rad/s) is ~1e-13 relative per
    // step; the bound of the brief, 1e-6 over 20 s, leaves room for the conditioning of the
    // light tip links.
    let robot = Robot::new(&Params::conservative()).unwrap();
    let mut rng = Rng::new(31);
    let mut worst: f64 = 0.0;
    for _ in 0..2 {
        let s0 = start(&mut rng, 0.8);
        let e0 = robot.energy(&s0);
        let mut s = PlantState {
            rigid: s0,
            thrust: Thrusts::zeros(),
        };
        let u = PlantInputs::zero();
        let mut max_dev: f64 = 0.0;
        for _ in 0..20_000 {
            advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
            max_dev = max_dev.max((robot.energy(&s.rigid) - e0).abs());
        }
        let rel = max_dev / e0.abs();
        worst = worst.max(rel);
        // The motion is not trivial: the shape changed.
        assert!((s.rigid.config.q - s0.config.q).amax() > 0.1);
    }
    println!("relative energy drift over 20 s: {worst:e}");
    assert!(worst <= 1e-6, "relative energy drift {worst:e}");
}

#[test]
fn energy_relative_to_the_water_is_conserved_in_a_current() {
    // Params::conservative() (neutrally buoyant, CG 0.015 m below CB), no input, a constant
    // current with all three components, 20 s at the default step. The motion is then the
    // still-water motion carried along with the water (Galilean invariance, tested in
    // dynamics.rs), so 1/2 nu_r^T M nu_r + potential is constant up to the integrator's error,
    // as the still-water energy is (test above: 8.5e-8). `energy` with absolute velocities is
    // not: it must drift by orders of magnitude more in the same run (it checks that the
    // test can tell the two apart).
    let robot = Robot::new(&Params::conservative()).unwrap();
    let current = nalgebra::Vector3::new(0.4, -0.3, 0.2);
    let mut rng = Rng::new(34);
    let s0 = start(&mut rng, 0.8);
    let e0 = robot.energy_relative(&s0, &current);
    let a0 = robot.energy(&s0);
    let mut s = PlantState {
        rigid: s0,
        thrust: Thrusts::zeros(),
    };
    let u = PlantInputs {
        current_ned: current,
        ..PlantInputs::zero()
    };
    let (mut dev, mut dev_abs): (f64, f64) = (0.0, 0.0);
    for _ in 0..20_000 {
        advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
        dev = dev.max((robot.energy_relative(&s.rigid, &current) - e0).abs());
        dev_abs = dev_abs.max((robot.energy(&s.rigid) - a0).abs());
    }
    let rel = dev / e0.abs();
    let rel_abs = dev_abs / a0.abs();
    println!(
        "energy_relative {e0:.6} J: relative drift {rel:e}; energy {a0:.6} J: relative drift {rel_abs:e}"
    );
    assert!(
        (s.rigid.config.q - s0.config.q).amax() > 0.1,
        "the shape must change"
    );
    // Same bound as the still-water energy test: integration error only.
    assert!(rel <= 1e-6, "relative drift of energy_relative {rel:e}");
    assert!(
        rel_abs > 1e3 * rel,
        "energy (absolute velocities) drifts only {rel_abs:e}: the current does not matter?"
    );
    // Without current the two are the same number.
    assert_eq!(
        robot.energy_relative(&s.rigid, &nalgebra::Vector3::zeros()),
        robot.energy(&s.rigid)
    );
}

#[test]
fn energy_change_equals_joint_work() {
    // Torques held over each 1 ms step do the work tau . (q(t+h) - q(t)) exactly in that step,
    // so sum of tau_k . dq_k is the joint work, independent of the integrator. Energy change
    // must match it to the integrator's accuracy; tolerance 1e-7 of the work done.
    let robot = Robot::new(&Params::conservative()).unwrap();
    let mut rng = Rng::new(32);
    let s0 = start(&mut rng, 0.3);
    let e0 = robot.energy(&s0);
    let mut s = PlantState {
        rigid: s0,
        thrust: Thrusts::zeros(),
    };
    let amp = Joints::from_fn(|_, _| rng.sym(4.0));
    let freq = Joints::from_fn(|_, _| 0.5 + rng.uniform() * 2.0);
    let mut work = 0.0;
    let mut work_abs = 0.0;
    for step in 0..5000 {
        let t = step as f64 * 1e-3;
        let tau_q = Joints::from_fn(|i, _| amp[i] * (freq[i] * t).sin());
        let u = PlantInputs {
            tau_q,
            ..PlantInputs::zero()
        };
        let q_before = s.rigid.config.q;
        advance(&robot, &mut s, &u, 1e-3, DEFAULT_DT_INTERNAL).unwrap();
        let dw = tau_q.dot(&(s.rigid.config.q - q_before));
        work += dw;
        work_abs += dw.abs();
    }
    let de = robot.energy(&s.rigid) - e0;
    println!("energy change {de}, joint work {work}");
    assert!(work_abs > 1.0, "the torques must do real work");
    assert!((de - work).abs() < 1e-7 * work_abs, "dE = {de}, W = {work}");
}

/// Largest deviation of the total momentum from its initial value over 5 s of wriggling, and
/// the joint-rate scale reached, at internal step `dt`.
fn momentum_drift(robot: &Robot, dt: f64) -> (f64, f64, f64) {
    let mut rng = Rng::new(33);
    let s0 = start(&mut rng, 0.5);
    let h0 = robot.momentum(&s0);
    let mut s = PlantState {
        rigid: s0,
        thrust: Thrusts::zeros(),
    };
    let amp = Joints::from_fn(|_, _| rng.sym(3.0));
    let mut worst: f64 = 0.0;
    let mut shape_change: f64 = 0.0;
    for step in 0..5000 {
        let t = step as f64 * 1e-3;
        let tau_q = Joints::from_fn(|i, _| amp[i] * (3.0 * t + i as f64).sin());
        let u = PlantInputs {
            tau_q,
            ..PlantInputs::zero()
        };
        advance(robot, &mut s, &u, 1e-3, dt).unwrap();
        worst = worst.max((robot.momentum(&s.rigid) - h0).amax());
        shape_change = shape_change.max((s.rigid.config.q - s0.config.q).amax());
    }
    (worst, h0.amax(), shape_change)
}

#[test]
fn momentum_is_conserved_under_joint_torques() {
    // Drag off, CG = CB, neutral buoyancy, no current: the only forces are the internal joint
    // torques (sinusoids of up to 3 N m), so the Kirchhoff
    // momentum of bodies + added fluid mass is constant in NED. RK4 conserves linear invariants
    // exactly but this one is nonlinear in the state (it depends on the pose), so it drifts at
    // the integrator's error. Two checks: the drift at the default step is below 1e-7 of the
    // momentum scale, and it falls like dt^4 when the step is halved (ratio 16; accepted 10..22),
    // which shows that what remains is integration error and not a modelling error. A wrong
    // sign of the Coriolis term, or added mass left out of it, gives an O(1) drift instead.
    let p = Params {
        cg_below_cb: 0.0,
        buoyancy_ratio: 1.0,
        ..Params::conservative()
    };
    let robot = Robot::new(&p).unwrap();
    let (drift, scale, shape) = momentum_drift(&robot, DEFAULT_DT_INTERNAL);
    let (drift_half, _, _) = momentum_drift(&robot, 0.5 * DEFAULT_DT_INTERNAL);
    println!("momentum drift {drift:e} (dt), {drift_half:e} (dt/2), scale {scale}");
    assert!(shape > 0.3, "the robot must wriggle");
    assert!(
        drift < 1e-7 * scale,
        "momentum drift {drift:e} (scale {scale})"
    );
    let ratio = drift / drift_half;
    assert!(
        (10.0..22.0).contains(&ratio),
        "order of the drift: ratio {ratio}"
    );
}

#[test]
fn kinetic_energy_is_half_zeta_m_zeta() {
    // energy() sums link by link; 1/2 zeta^T M zeta uses the CRBA: two independent routes.
    let robot = Robot::new(&Params {
        gravity: 0.0,
        ..Params::default()
    })
    .unwrap();
    let mut rng = Rng::new(34);
    for _ in 0..20 {
        let s = rng.state();
        let m = robot.mass_matrix(&s.config.q);
        let t = 0.5 * s.zeta.dot(&(m * s.zeta));
        assert!((robot.energy(&s) - t).abs() < 1e-11 * t);
    }
}
