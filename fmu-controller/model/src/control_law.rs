//! The control law of eq (21), in the corrected order (**erratum 3**):
//!
//! ```text
//! tau = M(q) J(eta2)^-1 ( -x2_hat - z1 + x1_d_dot - x3_hat - z2 + x2_d_dot + u_sta )
//! ```
//!
//! The paper prints J^-1 M; with the observer's input term J M^-1 tau of
//! (10), only M J^-1 makes the observer's sigma_hat obey sigma_hat_dot = u_sta
//! (22): J M^-1 (M J^-1 w) = w.

use crate::types::{Mat14, Vec14};
use aiauv_dynamics::kinematics::{VelocityTransform, apply_j_inverse};
use nalgebra::Vector3;

/// The bracket of eq (21): the acceleration-level command w, such that the
/// observer's x2_hat_dot becomes x3_hat + z2 + w.
#[allow(
    clippy::too_many_arguments,
    reason = "one argument per term of the bracket of eq (21), in the paper's order"
)]
pub fn commanded_acceleration(
    x2_hat: &Vec14,
    x3_hat: &Vec14,
    z1: &Vec14,
    z2: &Vec14,
    x1_d_dot: &Vec14,
    x2_d_dot: &Vec14,
    u_sta: &Vec14,
) -> Vec14 {
    -x2_hat - z1 + x1_d_dot - x3_hat - z2 + x2_d_dot + u_sta
}

/// The PD baseline's replacement of u_sta in the bracket of (21), for the
/// estimate's errors e1 = x1_hat - x1_d, e2 = x2_hat - x2_d.
///
/// With (21) the estimate obeys e1_dot = e2 + z1 and e2_dot = -e2 - z1 + u
/// (the bracket's -x2_hat + x1_d_dot term is a unit velocity feedback
/// already). u = -Kp e1 - (Kd - 1) e2 therefore gives, with the observer
/// converged (z1 = 0), the computed-torque PD e1_ddot = -Kp e1 - Kd e1_dot:
/// linear, no switching, no adaptation, the same model terms and the same
/// disturbance estimate x3_hat as the super-twisting law.
pub fn pd_term(e1: &Vec14, e2: &Vec14, kp: &Vec14, kd: &Vec14) -> Vec14 {
    Vec14::from_fn(|i, _| -kp[i] * e1[i] - (kd[i] - 1.0) * e2[i])
}

/// tau = M(q) J(eta2)^-1 w.
pub fn generalized_force(m: &Mat14, eta2: &Vector3<f64>, w: &Vec14) -> Vec14 {
    m * apply_j_inverse(eta2, w)
}

/// [`generalized_force`] with J(eta2) already evaluated (same result).
pub fn generalized_force_with(m: &Mat14, j: &VelocityTransform, w: &Vec14) -> Vec14 {
    m * j.apply_inverse(w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observer::{ObserverGains, SlidingModeObserver};
    use aiauv_dynamics::kinematics::apply_j;

    #[test]
    fn closed_loop_gives_sigma_dot_equal_u_sta() {
        // Eq (20)-(22): with tau of (21) fed to the observer as J M^-1 tau,
        // d/dt sigma_hat = u_sta exactly (one Euler step is linear in dt, so
        // the difference quotient of sigma_hat equals u_sta to rounding).
        let eta2 = Vector3::new(0.1, -0.2, 0.7);
        // A symmetric positive definite "mass matrix".
        let a = Mat14::from_fn(|i, j| ((i * 3 + j * 5) % 7) as f64 * 0.1);
        let m = a * a.transpose() + Mat14::identity() * 20.0;
        let x1 = Vec14::from_fn(|i, _| 0.01 * i as f64);
        let mut obs = SlidingModeObserver::new(&Vec14::zeros());
        obs.x2_hat = Vec14::from_fn(|i, _| 0.02 * i as f64 - 0.1);
        obs.x3_hat = Vec14::from_fn(|i, _| -0.03 * i as f64 + 0.2);
        let gains = ObserverGains::from_l(&Vec14::repeat(6.0));
        let x1_d = Vec14::from_fn(|i, _| 0.005 * i as f64);
        let x2_d = Vec14::from_fn(|i, _| 0.01 * (i as f64).sin());
        // Reference moving with constant derivatives over the step.
        let x1_d_dot = x2_d;
        let x2_d_dot = Vec14::from_fn(|i, _| 0.02 * (i as f64).cos());
        let u_sta = Vec14::from_fn(|i, _| 0.3 - 0.04 * i as f64);

        let z = obs.injections(&x1, &gains);
        let w = commanded_acceleration(
            &obs.x2_hat,
            &obs.x3_hat,
            &z.z1,
            &z.z2,
            &x1_d_dot,
            &x2_d_dot,
            &u_sta,
        );
        let tau = generalized_force(&m, &eta2, &w);
        let known = apply_j(&eta2, &m.cholesky().unwrap().solve(&tau));
        let sigma0 = (obs.x1_hat - x1_d) + (obs.x2_hat - x2_d);
        let dt = 1e-3;
        obs.step(&x1, &known, &gains, dt);
        let sigma1 = (obs.x1_hat - (x1_d + x1_d_dot * dt)) + (obs.x2_hat - (x2_d + x2_d_dot * dt));
        // Rounding of M's factorisation (cond ~ 2) on O(1) numbers: 1e-10.
        assert!(((sigma1 - sigma0) / dt - u_sta).amax() < 1e-10);
    }
}
