//! Identities of the equations of motion: M(q) from CRBA, bias from RNEA, zeta_dot from ABA,
//! checked against each other and against the Lagrangian form of eq. (1) computed from
//! finite differences of M(q) and of the potential energy (independent of the recursions).

mod common;

use aiauv_dynamics::plant::{PlantInputs, PlantState, rk4_step};
use aiauv_dynamics::{Mat14, Params, Robot, State, Thrusts, Vec14};
use common::{Rng, amax, perturb};
use nalgebra::Vector3;

fn robots() -> Vec<(&'static str, Robot)> {
    vec![
        ("default", Robot::new(&Params::default()).unwrap()),
        ("conservative", Robot::new(&Params::conservative()).unwrap()),
        (
            "rigid_body_only",
            Robot::new(&Params::rigid_body_only()).unwrap(),
        ),
    ]
}

fn current() -> Vector3<f64> {
    Vector3::new(0.4, -0.25, 0.1)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = Rng::new(11);
    for (name, robot) in robots() {
        for _ in 0..50 {
            let s = rng.state();
            let m = robot.mass_matrix(&s.config.q);
            // Symmetry: the CRBA writes both triangles from the same numbers, so it must be exact
            // to round-off of entries of order 100.
            assert!((m - m.transpose()).amax() <= 1e-12, "{name}");
            let eig = m.symmetric_eigen().eigenvalues;
            // The smallest eigenvalue belongs to the light tip link's joint (about 0.1 kg m^2).
            assert!(eig.min() > 1e-3, "{name}: min eigenvalue {}", eig.min());
        }
    }
}

#[test]
fn crba_equals_rnea_with_unit_accelerations() {
    // M e_k = ID(zeta_dot = e_k) - ID(0): the two algorithms share only the link inertias and
    // joint transforms, so agreement to round-off (entries of order 100, 14-term sums: 1e-11)
    // checks the composite-inertia recursion and the force propagation of the CRBA.
    let mut rng = Rng::new(12);
    for (name, robot) in robots() {
        for _ in 0..20 {
            let s = rng.state();
            let c = current();
            let m = robot.mass_matrix(&s.config.q);
            let b = robot.inverse_dynamics(&s, &Vec14::zeros(), &c);
            let mut m_rnea = Mat14::zeros();
            for k in 0..14 {
                let mut e = Vec14::zeros();
                e[k] = 1.0;
                m_rnea.set_column(k, &(robot.inverse_dynamics(&s, &e, &c) - b));
            }
            assert!(
                (m - m_rnea).amax() < 1e-11,
                "{name}: {:e}",
                (m - m_rnea).amax()
            );
            assert_eq!(robot.bias(&s, &c), b);
        }
    }
}

#[test]
fn forward_dynamics_inverts_mass_matrix_and_bias() {
    // ABA and CRBA/RNEA are independent recursions: M zeta_dot + bias = tau to round-off
    // (tau and bias of order 100-1000 N, 1e-9 absolute).
    let mut rng = Rng::new(13);
    for (name, robot) in robots() {
        for _ in 0..20 {
            let s = rng.state();
            let c = current();
            let tau = Vec14::from_fn(|_, _| rng.sym(100.0));
            let zeta_dot = robot.forward_dynamics(&s, &tau, &c);
            let m = robot.mass_matrix(&s.config.q);
            let b = robot.bias(&s, &c);
            let resid = (m * zeta_dot + b - tau).amax();
            assert!(resid < 1e-9, "{name}: residual {resid:e}");
            // And the same through the thrusters applied inside the recursion.
            let thrust = Thrusts::from_fn(|_, _| rng.sym(50.0));
            let tau_q = tau.fixed_rows::<8>(6).into_owned();
            let mut tau_full = robot.thruster_matrix(&s.config.q) * thrust;
            for k in 0..8 {
                tau_full[6 + k] += tau_q[k];
            }
            let a = robot.forward_dynamics(&s, &tau_full, &c);
            let b2 = robot.forward_dynamics_thrusters(&s, &thrust, &tau_q, &c);
            assert!((a - b2).amax() < 1e-10, "{name}: {:e}", (a - b2).amax());
        }
    }
}

/// Lagrange's equations in the quasi-velocities zeta (Euler-Poincare for the base):
/// with T = 1/2 zeta^T M(q) zeta and p = M zeta,
///   base:   d/dt p_base + nu0 x* p_base = tau_base
///   joints: d/dt p_k - dT/dq_k = tau_k
/// so with zeta_dot = 0 the velocity terms are C zeta = M_dot zeta + [nu0 x* p_base; -dT/dq].
/// M_dot and dT/dq come from central differences of the CRBA mass matrix.
fn coriolis_from_lagrangian(robot: &Robot, s: &State) -> Vec14 {
    let h = 1e-5;
    let zeta = s.zeta;
    let mut dm = [Mat14::zeros(); 8];
    for (k, d) in dm.iter_mut().enumerate() {
        let plus = perturb(&s.config, 6 + k, h);
        let minus = perturb(&s.config, 6 + k, -h);
        *d = (robot.mass_matrix(&plus.q) - robot.mass_matrix(&minus.q)) / (2.0 * h);
    }
    let mut m_dot = Mat14::zeros();
    for k in 0..8 {
        m_dot += dm[k] * zeta[6 + k];
    }
    let p = robot.mass_matrix(&s.config.q) * zeta;
    let mut c = m_dot * zeta;
    let nu0 = aiauv_dynamics::spatial::Motion(zeta.fixed_rows::<6>(0).into_owned());
    let p_base = aiauv_dynamics::spatial::Force(p.fixed_rows::<6>(0).into_owned());
    let gyro = nu0.cross_force(&p_base);
    for r in 0..6 {
        c[r] += gyro.0[r];
    }
    for k in 0..8 {
        c[6 + k] -= 0.5 * zeta.dot(&(dm[k] * zeta));
    }
    c
}

#[test]
fn coriolis_terms_equal_the_lagrangian_form() {
    // Gravity off, damping off, no current: the bias is C(zeta) zeta alone. This pins the sign
    // and the added-mass part of the Coriolis term (which an energy test cannot see).
    // Tolerance: central differences with h = 1e-5 on M of order 100 give truncation
    // ~ h^2 |M'''| ~ 1e-8 and round-off ~ 1e-16 * 100 / h ~ 1e-9; 1e-6 leaves margin.
    let p = Params {
        gravity: 0.0,
        ..Params::conservative()
    };
    let p_rigid = Params {
        gravity: 0.0,
        ..Params::rigid_body_only()
    };
    let mut rng = Rng::new(14);
    for params in [p, p_rigid] {
        let robot = Robot::new(&params).unwrap();
        for _ in 0..10 {
            let s = rng.state();
            let bias = robot.bias(&s, &Vector3::zeros());
            let lag = coriolis_from_lagrangian(&robot, &s);
            let err = (bias - lag).amax();
            assert!(err < 1e-6, "error {err:e}, bias {bias}");
            assert!(
                amax(bias.as_slice()) > 10.0,
                "the test must exercise real Coriolis forces"
            );
        }
    }
}

#[test]
fn restoring_forces_are_the_gradient_of_the_potential() {
    // At rest, bias = g(q, eta2) = dU/d(generalized coordinate), the base ones along body-frame
    // twists. The base is put at the origin so U stays of order 10 J (far away, W z and B z
    // cancel to a small difference of large numbers). Central differences with h = 1e-5:
    // truncation ~ h^2 |U'''| ~ 1e-9, round-off ~ 1e-16 * 10 / 1e-5 = 1e-10; tolerance 1e-7 N.
    let p = Params {
        buoyancy_ratio: 1.03,
        cg_below_cb: 0.02,
        ..Params::default()
    };
    let robot = Robot::new(&p).unwrap();
    let mut rng = Rng::new(15);
    for _ in 0..10 {
        let mut s = rng.state();
        s.zeta = Vec14::zeros();
        s.config.eta1 = Vector3::zeros();
        let g = robot.bias(&s, &Vector3::zeros());
        let h = 1e-5;
        for k in 0..14 {
            let up = robot.potential_energy(&perturb(&s.config, k, h));
            let down = robot.potential_energy(&perturb(&s.config, k, -h));
            let grad = (up - down) / (2.0 * h);
            assert!((grad - g[k]).abs() < 1e-7, "k = {k}: {grad} vs {}", g[k]);
        }
        assert!(amax(g.as_slice()) > 1.0);
    }
}

#[test]
fn current_is_galilean() {
    // In a uniform constant current c the motion relative to the water is the still-water
    // motion: x_c(t) = x_0(t) + c t, same attitude and joints, v_c = v_0 + R^T c. Every fluid
    // term (added mass on the relative acceleration incl. omega x c_b, drag on the relative
    // velocity) must respect this. Two different RK4 runs of the same solution differ by the
    // integrator error only: O(dt^4) ~ 1e-12 here; tolerance 1e-9.
    let robot = Robot::new(&Params::default()).unwrap();
    let mut rng = Rng::new(16);
    let c = Vector3::new(0.5, -0.3, 0.2);
    let start = rng.state();
    let tau_q = nalgebra::SVector::<f64, 8>::from_fn(|_, _| rng.sym(5.0));
    let tau_thr = Thrusts::from_fn(|_, _| rng.sym(30.0));
    let mut with = PlantState {
        rigid: start,
        thrust: Thrusts::zeros(),
    };
    let mut still = with;
    let c_b = start.config.orientation.inverse() * c;
    for r in 0..3 {
        still.rigid.zeta[r] -= c_b[r];
    }
    let u_with = PlantInputs {
        tau_thr,
        tau_q,
        current_ned: c,
    };
    let u_still = PlantInputs {
        current_ned: Vector3::zeros(),
        ..u_with
    };
    let dt = 1e-3;
    let n = 2000;
    for _ in 0..n {
        rk4_step(&robot, &mut with, &u_with, dt);
        rk4_step(&robot, &mut still, &u_still, dt);
    }
    let t = n as f64 * dt;
    let dx = with.rigid.config.eta1 - still.rigid.config.eta1 - c * t;
    assert!(dx.amax() < 1e-9, "{dx}");
    assert!(
        with.rigid
            .config
            .orientation
            .angle_to(&still.rigid.config.orientation)
            < 1e-9
    );
    assert!((with.rigid.config.q - still.rigid.config.q).amax() < 1e-9);
    let c_b = with.rigid.config.orientation.inverse() * c;
    let mut dz = with.rigid.zeta - still.rigid.zeta;
    for r in 0..3 {
        dz[r] -= c_b[r];
    }
    assert!(dz.amax() < 1e-9, "{dz}");
    // The robot really moved and turned (the omega x c term was exercised).
    assert!(still.rigid.config.orientation.angle() > 0.1);
}

#[test]
fn drag_only_dissipates() {
    // D(zeta) zeta . zeta >= 0 for every state: the damping terms (bias with the conservative
    // part subtracted) never feed power in.
    let damped = Robot::new(&Params::default()).unwrap();
    let undamped = Robot::new(&Params::conservative()).unwrap();
    let mut rng = Rng::new(17);
    for _ in 0..200 {
        let s = rng.state();
        let d = damped.bias(&s, &Vector3::zeros()) - undamped.bias(&s, &Vector3::zeros());
        assert!(d.dot(&s.zeta) > 0.0);
    }
}
