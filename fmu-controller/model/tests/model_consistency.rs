//! The controller relies on three things of the dynamics library being
//! mutually consistent: M(q) (control law, observer), T(q) (allocation) and
//! the plant's forward dynamics. Checked here at a bent, moving state.

use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::{Joints, Thrusts, Vec14};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::Vector3;

fn state() -> State {
    let mut xi = Vec14::zeros();
    xi.fixed_rows_mut::<8>(6)
        .copy_from_slice(&[0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.05]);
    xi[3] = 0.05;
    xi[4] = -0.1;
    xi[5] = 0.3;
    let zeta = Vec14::from_fn(|i, _| 0.02 * (i as f64 - 6.0));
    State {
        config: config_from_xi(&xi),
        zeta,
    }
}

#[test]
fn mass_matrix_and_thruster_matrix_agree_with_forward_dynamics() {
    let robot = Robot::new(&Params::default()).unwrap();
    let s = state();
    let c = Vector3::zeros();
    let m = robot.mass_matrix(&s.config.q);
    let bias = robot.bias(&s, &c);
    let thrust = Thrusts::from_fn(|i, _| 3.0 * i as f64 - 8.0);
    let tau_q = Joints::from_fn(|i, _| 0.5 * i as f64 - 1.0);
    let zd = robot.forward_dynamics_thrusters(&s, &thrust, &tau_q, &c);
    let t = robot.thruster_matrix(&s.config.q);
    let mut tau = t * thrust;
    for j in 0..8 {
        tau[6 + j] += tau_q[j];
    }
    // M zeta_dot + bias = T tau_thr + [0; tau_q]: O(100 N) terms, rounding
    // of two different recursions ~1e-12.
    let residual = m * zd + bias - tau;
    eprintln!("residual {:.3e}", residual.amax());
    assert!(residual.amax() < 1e-9, "{}", residual);
    let zd2 = robot.forward_dynamics(&s, &tau, &c);
    assert!((zd2 - zd).amax() < 1e-9);
}
