//! Kinematics: the end-effector Jacobian and the thruster matrix against finite differences of
//! the link poses (independent of the spatial-algebra recursions), Euler angles and eq. (5).

mod common;

use aiauv_dynamics::kinematics::{
    euler_from_quaternion, euler_rate, quaternion_from_euler, velocity_transform,
};
use aiauv_dynamics::{Config, Joints, Params, Robot, Vec14};
use common::{Rng, perturb};
use nalgebra::{Point3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

// Central differences of poses (values of order 1-4 m) with h = 1e-6: truncation
// ~ h^2 |x'''| ~ 1e-11, round-off ~ 1e-16 * 4 / 1e-6 ~ 4e-10. Tolerance 1e-8.
const H: f64 = 1e-6;
const FD_TOL: f64 = 1e-8;

#[test]
fn end_effector_jacobian_matches_finite_differences() {
    let robot = Robot::new(&Params::default()).unwrap();
    let mut rng = Rng::new(21);
    for _ in 0..20 {
        let c = rng.state().config;
        let jac = robot.end_effector_jacobian(&c.q);
        let ee = robot.end_effector_pose(&c);
        for k in 0..14 {
            let plus = robot.end_effector_pose(&perturb(&c, k, H));
            let minus = robot.end_effector_pose(&perturb(&c, k, -H));
            // Twist in the end-effector frame: R^T dp/dt, and omega from R^T R(eps).
            let v = ee.rotation.inverse() * (plus.translation.vector - minus.translation.vector)
                / (2.0 * H);
            let w = ((ee.rotation.inverse() * plus.rotation).scaled_axis()
                - (ee.rotation.inverse() * minus.rotation).scaled_axis())
                / (2.0 * H);
            for r in 0..3 {
                assert!(
                    (jac[(r, k)] - v[r]).abs() < FD_TOL,
                    "v col {k}: {} vs {}",
                    jac[(r, k)],
                    v[r]
                );
                assert!(
                    (jac[(3 + r, k)] - w[r]).abs() < FD_TOL,
                    "w col {k}: {} vs {}",
                    jac[(3 + r, k)],
                    w[r]
                );
            }
        }
    }
}

#[test]
fn end_effector_pose_of_the_straight_robot() {
    // Straight: the tip is L1/2 + L2 + ... + L9 ahead of the base centre, as oriented as the base.
    let p = Params::default();
    let robot = Robot::new(&p).unwrap();
    let ee = robot.end_effector_pose(&Config::straight());
    let expected = 0.5 * p.link_length[0] + p.link_length[1..].iter().sum::<f64>();
    assert!((ee.translation.vector - Vector3::new(expected, 0.0, 0.0)).amax() < 1e-14);
    assert!(ee.rotation.angle() < 1e-14);
    // Joint 1 (about z) at +90 deg turns everything ahead of it to starboard (+y of NED).
    let mut c = Config::straight();
    c.q[0] = PI / 2.0;
    let ee = robot.end_effector_pose(&c);
    let ahead = expected - 0.5 * p.link_length[0];
    assert!(
        (ee.translation.vector - Vector3::new(0.5 * p.link_length[0], ahead, 0.0)).amax() < 1e-14
    );
    // Joint 2 (about y) at +90 deg turns the links ahead of it upward (-z of NED): the
    // right-hand rotation about y takes x to -z.
    let mut c = Config::straight();
    c.q[1] = PI / 2.0;
    let ee = robot.end_effector_pose(&c);
    let joint2 = 0.5 * p.link_length[0] + p.link_length[1];
    assert!(
        (ee.translation.vector - Vector3::new(joint2, 0.0, -(expected - joint2))).amax() < 1e-14
    );
}

#[test]
fn thruster_matrix_is_the_virtual_work_of_the_thrusters() {
    // T[k][j] = t_ned . d p_ned / d(coordinate k): the work of a unit thrust j in a virtual
    // displacement along generalized coordinate k (the base ones as body-frame twists).
    let robot = Robot::new(&Params::default()).unwrap();
    let mut rng = Rng::new(22);
    for _ in 0..20 {
        let c = rng.state().config;
        let t = robot.thruster_matrix(&c.q);
        let poses = robot.link_poses(&c);
        for (j, th) in robot.thrusters().iter().enumerate() {
            let t_ned = poses[th.link].rotation * th.direction;
            for k in 0..14 {
                let point =
                    |cfg: &Config| robot.link_poses(cfg)[th.link] * Point3::from(th.position);
                let dp = (point(&perturb(&c, k, H)) - point(&perturb(&c, k, -H))) / (2.0 * H);
                let work = t_ned.dot(&dp);
                assert!(
                    (t[(k, j)] - work).abs() < FD_TOL,
                    "T[{k}][{j}] = {} vs {work}",
                    t[(k, j)]
                );
            }
        }
        // A thruster loads only the joints between the base and its link (erratum 2).
        for (j, th) in robot.thrusters().iter().enumerate() {
            for joint in th.link..8 {
                assert_eq!(t[(6 + joint, j)], 0.0);
            }
        }
    }
    // Straight robot: the surge thrusters 3 and 4 push +x with equal and opposite yaw moments.
    let t = robot.thruster_matrix(&Joints::zeros());
    assert!((t[(0, 2)] - 1.0).abs() < 1e-15 && (t[(0, 3)] - 1.0).abs() < 1e-15);
    assert!((t[(5, 2)] + t[(5, 3)]).abs() < 1e-15 && t[(5, 2)].abs() > 0.05);
}

#[test]
fn euler_angles_round_trip_and_stay_continuous() {
    let mut rng = Rng::new(23);
    for _ in 0..1000 {
        let e = Vector3::new(rng.sym(PI), rng.sym(PI / 2.0 - 1e-3), rng.sym(PI));
        let q = quaternion_from_euler(&e);
        let back = euler_from_quaternion(&q, None);
        // Away from theta = +-pi/2 the decomposition is well conditioned: round-off only.
        assert!((back - e).amax() < 1e-9, "{e} -> {back}");
        // R = Rz(psi) Ry(theta) Rx(phi).
        let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), e.z)
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), e.y)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), e.x);
        assert!(r.angle_to(&q) < 1e-12);
    }
    // A yaw spinning through +-pi several times keeps psi continuous (no 2 pi jumps).
    let mut prev = Vector3::zeros();
    for k in 0..=4000 {
        let psi = 0.005 * k as f64;
        let q = quaternion_from_euler(&Vector3::new(0.1, 0.2, psi));
        let e = euler_from_quaternion(&q, Some(&prev));
        assert!((e.z - psi).abs() < 1e-9, "{} vs {psi}", e.z);
        assert!((e.x - 0.1).abs() < 1e-9);
        prev = e;
    }
}

#[test]
fn euler_rate_maps_body_rates_to_angle_rates() {
    // eta2(t) of R(t) = R0 exp(t omega^): d eta2/dt at t = 0 equals T(eta2) omega.
    let mut rng = Rng::new(24);
    for _ in 0..100 {
        let e = Vector3::new(rng.sym(PI), rng.sym(1.3), rng.sym(PI));
        let w = Vector3::new(rng.sym(1.0), rng.sym(1.0), rng.sym(1.0));
        let q0 = quaternion_from_euler(&e);
        let at = |t: f64| {
            euler_from_quaternion(&(q0 * UnitQuaternion::from_scaled_axis(w * t)), Some(&e))
        };
        let fd = (at(H) - at(-H)) / (2.0 * H);
        // Entries of T grow like 1/cos(theta) <= 4 here: FD tolerance scaled by 10.
        assert!((euler_rate(&e) * w - fd).amax() < 10.0 * FD_TOL);
        // J(eta2) of eq. (5): xi_dot = J zeta, R maps body velocities to NED.
        let zeta = Vec14::from_fn(|_, _| rng.sym(1.0));
        let xi_dot = velocity_transform(&e) * zeta;
        let v = Vector3::new(zeta[0], zeta[1], zeta[2]);
        assert!(((q0 * v) - xi_dot.fixed_rows::<3>(0)).amax() < 1e-14);
        assert!((xi_dot.fixed_rows::<8>(6) - zeta.fixed_rows::<8>(6)).amax() == 0.0);
    }
}
