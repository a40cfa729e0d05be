//! Analytic cases: a straight robot under constant surge thrust (README.md, "Tests"), and
//! the strip-theory drag of simple motions against closed-form integrals.

mod common;

use aiauv_dynamics::plant::{DEFAULT_DT_INTERNAL, PlantInputs, PlantState, advance};
use aiauv_dynamics::{Config, Params, Robot, State, Thrusts};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// Surge thrust `f_total` shared by the two forward thrusters (3 and 4, indices 2 and 3).
fn surge(f_total: f64) -> PlantInputs {
    let mut tau_thr = Thrusts::zeros();
    tau_thr[2] = 0.5 * f_total;
    tau_thr[3] = 0.5 * f_total;
    PlantInputs {
        tau_thr,
        ..PlantInputs::zero()
    }
}

/// m_total + axial added mass, computed from the parameters (not from the Robot).
fn surge_inertia(p: &Params) -> f64 {
    let m: f64 = p.link_volume.iter().map(|v| p.rho * v).sum();
    let a: f64 = p
        .link_length
        .iter()
        .map(|l| p.added_mass_axial * p.rho * PI * p.radius * p.radius * l)
        .sum();
    m + a
}

/// k of the axial drag F = -k |u| u: skin friction 1/2 rho Cf (2 pi r L) on every link plus
/// form drag 1/2 rho Cd (pi r^2) on the two end links.
fn axial_drag_coefficient(p: &Params) -> f64 {
    let r = p.radius;
    let length: f64 = p.link_length.iter().sum();
    0.5 * p.rho * (p.skin_friction_cf * 2.0 * PI * r * length + 2.0 * p.axial_form_cd * PI * r * r)
}

#[test]
fn initial_surge_acceleration_is_thrust_over_mass_plus_added_mass() {
    let f = 60.0;
    // CG = CB: surge decouples exactly from pitch, so a = F / (m + A_11) to round-off.
    let p = Params {
        cg_below_cb: 0.0,
        ..Params::default()
    };
    let robot = Robot::new(&p).unwrap();
    let s = State::at_rest(Config::straight());
    let zeta_dot = robot.forward_dynamics(
        &s,
        &(robot.thruster_matrix(&s.config.q) * surge(f).tau_thr),
        &Vector3::zeros(),
    );
    let expected = f / surge_inertia(&p);
    assert!(
        (zeta_dot[0] - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        zeta_dot[0]
    );
    for k in 1..14 {
        assert!(zeta_dot[k].abs() < 1e-12, "zeta_dot[{k}] = {}", zeta_dot[k]);
    }
    // Default z_g = 0.015 m: the thrust line passes z_g above the centre of gravity, which
    // couples surge to pitch through m z_g; the relative change of the surge acceleration is
    // about (m z_g)^2 / ((m + A_11) I_pitch) ~ 1e-4. Accept 1e-3.
    let p = Params::default();
    let robot = Robot::new(&p).unwrap();
    let zeta_dot = robot.forward_dynamics(
        &s,
        &(robot.thruster_matrix(&s.config.q) * surge(f).tau_thr),
        &Vector3::zeros(),
    );
    let expected = f / surge_inertia(&p);
    let rel = (zeta_dot[0] - expected).abs() / expected;
    assert!(rel < 1e-3 && rel > 0.0, "relative difference {rel}");
}

#[test]
fn surge_reaches_the_speed_where_thrust_equals_axial_drag() {
    // (m + A_11) du/dt = F - k u^2 has the solution u(t) = u_T tanh(t k u_T / (m + A_11)),
    // u_T = sqrt(F / k). Compared along 30 s of simulation; the RK4 error at 1 ms on a
    // motion with a 3 s time constant is ~1e-13, tolerance 1e-9 m/s. Thrust 2 x 40 N.
    let p = Params {
        cg_below_cb: 0.0,
        ..Params::default()
    };
    let robot = Robot::new(&p).unwrap();
    let f = 80.0;
    let k = axial_drag_coefficient(&p);
    let mass = surge_inertia(&p);
    let u_t = (f / k).sqrt();
    let mut s = PlantState {
        rigid: State::at_rest(Config::straight()),
        thrust: Thrusts::zeros(),
    };
    let u = surge(f);
    let mut worst: f64 = 0.0;
    let h = 1e-2;
    for step in 1..=3000 {
        advance(&robot, &mut s, &u, h, DEFAULT_DT_INTERNAL).unwrap();
        let t = step as f64 * h;
        let exact = u_t * (t * k * u_t / mass).tanh();
        worst = worst.max((s.rigid.zeta[0] - exact).abs());
    }
    println!(
        "terminal speed {u_t} m/s, reached {}, worst error {worst:e}",
        s.rigid.zeta[0]
    );
    assert!(worst < 1e-9, "{worst:e}");
    assert!((s.rigid.zeta[0] - u_t).abs() < 1e-6 * u_t);
    // Straight, level, on course: nothing else moved.
    assert!(s.rigid.zeta.rows(1, 13).amax() < 1e-12);
    assert!(s.rigid.config.q.amax() < 1e-12);
    // And it covered the distance of the closed form: x = (m/k) ln cosh(t k u_T / m).
    let x = mass / k * (30.0 * k * u_t / mass).cosh().ln();
    assert!(
        (s.rigid.config.eta1.x - x).abs() < 1e-8,
        "{} vs {x}",
        s.rigid.config.eta1.x
    );
}

#[test]
fn cross_flow_drag_of_a_straight_robot_in_sway() {
    // Uniform sway v: every strip sees v_perp = (v, 0), force per metre
    // -(1/2 rho 2 r Cd |v| + d) v, exact for any number of Gauss points (constant integrand).
    // Total over the whole length, and the yaw moment about the base centre is that force
    // times the position of each link centre.
    let p = Params {
        gravity: 0.0,
        ..Params::default()
    };
    let undamped = Robot::new(&Params {
        gravity: 0.0,
        ..Params::conservative()
    })
    .unwrap();
    for n in 1..=8 {
        let p = Params {
            quadrature_points: n,
            ..p.clone()
        };
        let robot = Robot::new(&p).unwrap();
        let v = 0.7;
        let mut s = State::at_rest(Config::straight());
        s.zeta[1] = v;
        let d = robot.bias(&s, &Vector3::zeros()) - undamped.bias(&s, &Vector3::zeros());
        let per_metre =
            (0.5 * p.rho * 2.0 * p.radius * p.drag_cross_cd * v.abs() + p.drag_cross_linear) * v;
        let length: f64 = p.link_length.iter().sum();
        // Yaw moment: sum over links of force * x of the link centre (base centre at x = 0).
        let mut x0 = 0.5 * p.link_length[0];
        let mut moment = 0.0;
        for l in &p.link_length[1..] {
            moment += per_metre * l * (x0 + 0.5 * l);
            x0 += l;
        }
        assert!(
            (d[1] - per_metre * length).abs() < 1e-12 * per_metre * length,
            "n = {n}"
        );
        assert!(
            (d[5] - moment).abs() < 1e-12 * moment.abs(),
            "n = {n}: {} vs {moment}",
            d[5]
        );
        for k in [0, 2, 3, 4] {
            assert!(d[k].abs() < 1e-12);
        }
    }
}

#[test]
fn cross_flow_drag_of_a_spinning_robot() {
    // Yaw rate r about the base centre, straight robot, quadratic drag only: at a point x
    // ahead of the base centre v_perp = r x, force per metre -K |r x| r x, K = 1/2 rho 2r Cd.
    // Links 2..9 lie at x > 0 (polynomial integrand, exact for n >= 2: the yaw moment
    // -K r|r| int x^3 dx); the base link straddles x = 0 where |x| x has a kink, so Gauss
    // quadrature is only approximate there: its moment is -K r|r| 2 (L/2)^4 / 4 exactly.
    let base = Params {
        gravity: 0.0,
        drag_cross_linear: 0.0,
        ..Params::default()
    };
    let undamped = Robot::new(&Params {
        gravity: 0.0,
        ..Params::conservative()
    })
    .unwrap();
    let k = 0.5 * base.rho * 2.0 * base.radius * base.drag_cross_cd;
    let r = 0.9;
    let half = 0.5 * base.link_length[0];
    let mut x0 = half;
    let mut exact_links = 0.0;
    for l in &base.link_length[1..] {
        exact_links += -k * r * r.abs() * ((x0 + l).powi(4) - x0.powi(4)) / 4.0;
        x0 += l;
    }
    let exact_base = -k * r * r.abs() * 2.0 * half.powi(4) / 4.0;
    let exact = exact_links + exact_base;
    let mut report = Vec::new();
    for n in 1..=8 {
        let robot = Robot::new(&Params {
            quadrature_points: n,
            ..base.clone()
        })
        .unwrap();
        let mut s = State::at_rest(Config::straight());
        s.zeta[5] = r;
        let d = robot.bias(&s, &Vector3::zeros()) - undamped.bias(&s, &Vector3::zeros());
        // The yaw moment is the only generalized force on the base besides the sway force.
        let err = (d[5] + exact).abs() / exact.abs();
        report.push((n, err));
        // Only the base link's kink contributes; its share of the moment is small
        // (|exact_base / exact| ~ 1e-4). n-point Gauss errs on the integral of |x| x^2 over
        // [-1, 1] by 23 % (n = 2), 3.3 % (n = 3), 0.9 % (n = 4) and less beyond.
        let share = (exact_base / exact).abs();
        // (n = 1 is not exact even on links 2..9: the midpoint rule misses the cubic.)
        let allowed = match n {
            1 => continue,
            2 => 0.25,
            3 => 0.04,
            _ => 0.01,
        };
        assert!(err <= allowed * share + 1e-12, "n = {n}: {err:e}");
    }
    println!("relative yaw-moment error of the spinning robot by n: {report:?}");
}
