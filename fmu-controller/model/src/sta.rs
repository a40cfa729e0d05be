//! Adaptive super-twisting algorithm, eqs (16)-(19) of the paper (Shtessel et
//! al., 2010, with the adaptation law the paper implements).
//!
//! ```text
//! u_sta = -alpha |sigma|^(1/2) sgn(sigma) + v                       (16)
//! v_dot = -beta sgn(sigma)
//! alpha_dot = omega1 sqrt(gamma1 / 2)  if |sigma| > alpha_m, else 0  (19)
//! beta = 2 epsilon alpha + lambda + 4 epsilon^2                      (18)
//! ```
//!
//! **Erratum 4**: the paper's (19) writes `alpha_x` in beta; it is alpha of (18).
//!
//! The paper does not give the initial alpha: it is a parameter here
//! (`alpha0`). As in the paper, alpha never decreases.
//!
//! Discretisations, per channel: the implicit one of Brogliato, Polyakov and
//! Efimov (the controller's default, [`AdaptiveSuperTwisting::step_implicit`]),
//! forward Euler (the paper's equations sampled, [`AdaptiveSuperTwisting::step`]),
//! and the boundary-layer forms for a lagging actuator or a noisy
//! measurement ([`AdaptiveSuperTwisting::step_limited`]). Every channel is
//! independent, so a law may step each channel with its own form.

use crate::observer::sgn;
use nalgebra::SVector;

/// Gains of eqs (16)-(19), one per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaGains<const N: usize> {
    pub epsilon: SVector<f64, N>,
    pub lambda: SVector<f64, N>,
    pub gamma1: SVector<f64, N>,
    pub omega1: SVector<f64, N>,
    pub alpha_m: SVector<f64, N>,
}

/// Adaptive super-twisting state: the adaptive gain alpha and the integral
/// term v of eq (16).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSuperTwisting<const N: usize> {
    pub alpha: SVector<f64, N>,
    pub v: SVector<f64, N>,
}

impl<const N: usize> AdaptiveSuperTwisting<N> {
    pub fn new(alpha0: &SVector<f64, N>) -> Self {
        Self {
            alpha: *alpha0,
            v: SVector::zeros(),
        }
    }

    /// beta of eq (18) for the current alpha.
    pub fn beta(&self, gains: &StaGains<N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.beta_of(i, gains))
    }

    /// beta of eq (18) of channel `i`.
    fn beta_of(&self, i: usize, gains: &StaGains<N>) -> f64 {
        let eps = gains.epsilon[i];
        2.0 * eps * self.alpha[i] + gains.lambda[i] + 4.0 * eps * eps
    }

    /// alpha of channel `i` advanced by (19) over `dt`.
    fn adapt(&mut self, i: usize, sigma: f64, gains: &StaGains<N>, dt: f64) {
        if sigma.abs() > gains.alpha_m[i] {
            self.alpha[i] += gains.omega1[i] * (0.5 * gains.gamma1[i]).sqrt() * dt;
        }
    }

    /// u_sta of eq (16) for `sigma`, then advance alpha (19) and v (16) over
    /// `dt`: forward Euler at the communication step (u uses the states at
    /// the start of the step).
    pub fn step(
        &mut self,
        sigma: &SVector<f64, N>,
        gains: &StaGains<N>,
        dt: f64,
    ) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.step_explicit_channel(i, sigma[i], gains, dt))
    }

    /// Channel `i` of [`Self::step`].
    pub fn step_explicit_channel(
        &mut self,
        i: usize,
        sigma: f64,
        gains: &StaGains<N>,
        dt: f64,
    ) -> f64 {
        let beta = self.beta_of(i, gains);
        let s = sgn(sigma);
        let u = -self.alpha[i] * sigma.abs().sqrt() * s + self.v[i];
        self.v[i] -= beta * s * dt;
        self.adapt(i, sigma, gains, dt);
        u
    }

    /// u_sta by the implicit discretization of the super-twisting algorithm
    /// (Brogliato, Polyakov, Efimov, 2020): u is the value that brings the
    /// predicted sigma(t + dt) = sigma + dt u onto the implicit STA, with
    /// sgn(0) the set [-1, 1]. Same continuous-time limit as (16); no
    /// numerical chattering (the explicit form chatters with an amplitude
    /// O(alpha dt) in u). alpha is adapted by (19) with the sigma given.
    ///
    /// Per channel, r = sigma + dt v: if |r| <= dt^2 beta the prediction is
    /// sigma' = 0 and s = r / (dt^2 beta); otherwise c = |sigma'|^(1/2)
    /// solves c^2 + dt alpha c = |r| - dt^2 beta. Then v' = v - dt beta s and
    /// u = v' - alpha c s.
    pub fn step_implicit(
        &mut self,
        sigma: &SVector<f64, N>,
        gains: &StaGains<N>,
        dt: f64,
    ) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.step_implicit_channel(i, sigma[i], gains, dt))
    }

    /// Channel `i` of [`Self::step_implicit`].
    pub fn step_implicit_channel(
        &mut self,
        i: usize,
        sigma: f64,
        gains: &StaGains<N>,
        dt: f64,
    ) -> f64 {
        let beta = self.beta_of(i, gains);
        let a = self.alpha[i];
        let r = sigma + dt * self.v[i];
        let thr = dt * dt * beta;
        let (c, s) = if r.abs() <= thr {
            (0.0, if thr > 0.0 { r / thr } else { 0.0 })
        } else {
            let rhs = r.abs() - thr;
            let h_a = dt * a;
            // Positive root of c^2 + h_a c - rhs, in the cancellation-free form.
            (2.0 * rhs / (h_a + (h_a * h_a + 4.0 * rhs).sqrt()), sgn(r))
        };
        self.v[i] -= dt * beta * s;
        let u = self.v[i] - a * c * s;
        self.adapt(i, sigma, gains, dt);
        u
    }

    /// Channel `i` of the STA with a boundary layer of width
    /// phi = (alpha / omega_c)^2 [1/s]: outside it the algorithm is (16);
    /// inside it |sigma|^(1/2) sgn(sigma) is replaced by its secant
    /// sigma / phi^(1/2) and sgn(sigma) by sigma / phi (both continuous at
    /// phi), so near the sliding surface u_sta = -k_p sigma + v,
    /// v_dot = -k_i sigma: a PI with k_p = alpha / phi^(1/2) = omega_c and
    /// k_i = max(beta / phi, `ki_min`), instead of the unbounded gain
    /// alpha / (2 |sigma|^(1/2)) of (16) near 0. alpha is held: raising the
    /// gain until sigma slides is what a lagging actuator or a noisy
    /// measurement cannot follow. v is advanced first (explicit Euler,
    /// k_p dt << 1) and u uses the new v, as [`Self::step_implicit`] does.
    ///
    /// With `ki_min` = 0 it is gain-limited: for a loop whose actuator lags
    /// (`thruster_time_constant` > 0; README, "Thruster lag"). With
    /// `ki_min` = omega_c^2 / 4 it is bandwidth-limited: the PI then has a
    /// double pole at omega_c / 2 at least, instead of a slow one at about
    /// beta / (alpha^2 / omega_c) (0.4 rad/s on the base channels at
    /// omega_c = 4 with the paper's lambda = 0.1); `sta_bandwidth`
    /// (README, "Measurement noise").
    pub fn step_limited(
        &mut self,
        i: usize,
        sigma: f64,
        gains: &StaGains<N>,
        dt: f64,
        omega_c: f64,
        ki_min: f64,
    ) -> f64 {
        let a = self.alpha[i];
        let beta = self.beta_of(i, gains);
        let phi = (a / omega_c).powi(2);
        let (psi, rate) = if sigma.abs() >= phi {
            (sigma.abs().sqrt() * sgn(sigma), beta * sgn(sigma))
        } else if beta < ki_min * phi {
            (sigma / phi.sqrt(), ki_min * sigma)
        } else {
            (sigma / phi.sqrt(), beta * (sigma / phi))
        };
        self.v[i] -= rate * dt;
        self.v[i] - a * psi
    }

    /// [`Self::step_limited`] gain-limited (`ki_min` = 0).
    pub fn step_gain_limited(
        &mut self,
        i: usize,
        sigma: f64,
        gains: &StaGains<N>,
        dt: f64,
        omega_c: f64,
    ) -> f64 {
        self.step_limited(i, sigma, gains, dt, omega_c, 0.0)
    }

    /// [`Self::step_limited`] bandwidth-limited (`ki_min` = omega_c^2 / 4).
    pub fn step_bandwidth_limited(
        &mut self,
        i: usize,
        sigma: f64,
        gains: &StaGains<N>,
        dt: f64,
        omega_c: f64,
    ) -> f64 {
        self.step_limited(i, sigma, gains, dt, omega_c, bandwidth_ki_min(omega_c))
    }
}

/// The least integral gain of the bandwidth-limited STA, omega_c^2 / 4.
pub fn bandwidth_ki_min(omega_c: f64) -> f64 {
    0.25 * omega_c * omega_c
}

#[cfg(test)]
mod tests {
    use super::*;

    type V2 = SVector<f64, 2>;

    /// The paper's gains: channel 0 a base DOF (lambda = 0.1), channel 1 a
    /// joint (lambda = 5).
    fn paper_gains() -> StaGains<2> {
        StaGains {
            epsilon: V2::repeat(1e-4),
            lambda: V2::new(0.1, 5.0),
            gamma1: V2::repeat(1.0),
            omega1: V2::repeat(8.0),
            alpha_m: V2::repeat(0.005),
        }
    }

    /// Bounded disturbance with bounded derivative (|d| <= 0.5, |d_dot| <= 1.4),
    /// unknown to the controller.
    fn disturbance(t: f64) -> V2 {
        V2::new(
            0.3 * (2.0 * t).sin() + 0.2 * (5.0 * t).cos() + 0.1,
            -0.4 * (1.3 * t).cos() + 0.1 * (3.0 * t).sin(),
        )
    }

    #[test]
    fn the_gain_limited_sta_is_a_pi_inside_its_boundary_layer_and_16_outside() {
        let g = paper_gains();
        let omega_c = 5.0;
        let alpha = 2.0;
        let phi = (alpha / omega_c) * (alpha / omega_c);
        let beta = 2.0 * 1e-4 * alpha + 0.1 + 4e-8;
        let mut sta = AdaptiveSuperTwisting::new(&V2::repeat(alpha));
        sta.v[0] = 0.3;
        // Inside: u = v' - omega_c sigma, v' = v - beta sigma / phi dt.
        let sigma = 0.25 * phi;
        let u = sta.step_gain_limited(0, sigma, &g, 1e-3, omega_c);
        let v1 = 0.3 - beta * sigma / phi * 1e-3;
        assert!((sta.v[0] - v1).abs() < 1e-15);
        assert!((u - (v1 - omega_c * sigma)).abs() < 1e-15);
        // Outside: (16) with the new v.
        let sigma = -4.0 * phi;
        let u = sta.step_gain_limited(0, sigma, &g, 1e-3, omega_c);
        let v2 = v1 + beta * 1e-3;
        assert!((u - (v2 + alpha * (4.0 * phi).sqrt())).abs() < 1e-14);
        // Continuous at the boundary, alpha held, the other channel untouched.
        let mut a = AdaptiveSuperTwisting::new(&V2::repeat(alpha));
        let mut b = a;
        let ua = a.step_gain_limited(0, phi * (1.0 - 1e-12), &g, 1e-3, omega_c);
        let ub = b.step_gain_limited(0, phi, &g, 1e-3, omega_c);
        assert!((ua - ub).abs() < 1e-9);
        assert_eq!(sta.alpha, V2::repeat(alpha));
        assert_eq!(sta.v[1], 0.0);
    }

    #[test]
    fn the_bandwidth_limited_sta_is_a_critically_damped_pi_at_least() {
        let g = paper_gains();
        let (omega_c, alpha, dt) = (4.0, 1.0, 1e-3);
        let phi = (alpha / omega_c) * (alpha / omega_c);
        let mut sta = AdaptiveSuperTwisting::new(&V2::repeat(alpha));
        sta.v = V2::new(0.2, 0.2);
        // Base channel: beta / phi = 1.6 < omega_c^2 / 4 = 4, raised.
        let sigma = 0.1 * phi;
        let u = sta.step_bandwidth_limited(0, sigma, &g, dt, omega_c);
        let v = 0.2 - 4.0 * sigma * dt;
        assert!((sta.v[0] - v).abs() < 1e-15 && (u - (v - omega_c * sigma)).abs() < 1e-15);
        // Joint channel: beta / phi = 80 > 4, the gain-limited STA's.
        let mut same = sta;
        let u = sta.step_bandwidth_limited(1, sigma, &g, dt, omega_c);
        let w = same.step_gain_limited(1, sigma, &g, dt, omega_c);
        assert_eq!((u, sta.v[1]), (w, same.v[1]));
        // Outside the layer (16), as the gain-limited STA.
        let u = sta.step_bandwidth_limited(0, -3.0 * phi, &g, dt, omega_c);
        let w = same.step_gain_limited(0, -3.0 * phi, &g, dt, omega_c);
        assert_eq!(u - sta.v[0], w - same.v[0]);
        assert_eq!(sta.alpha, V2::repeat(alpha));
    }

    #[test]
    fn beta_uses_alpha() {
        let g = paper_gains();
        let sta = AdaptiveSuperTwisting::new(&V2::new(2.0, 3.0));
        let b = sta.beta(&g);
        assert!((b[0] - (2.0 * 1e-4 * 2.0 + 0.1 + 4e-8)).abs() < 1e-15);
        assert!((b[1] - (2.0 * 1e-4 * 3.0 + 5.0 + 4e-8)).abs() < 1e-15);
    }

    #[test]
    fn perturbed_integrator_reaches_sliding_and_alpha_stops_growing() {
        // sigma_dot = u_sta + d(t): the closed loop (22) plus an unmodelled
        // disturbance, integrated at 1e-4 s (finer than the 1e-3 s default
        // communication step, to test the algorithm rather than its sampling).
        let gains = paper_gains();
        let dt = 1e-4;
        let mut sta = AdaptiveSuperTwisting::new(&V2::repeat(0.5));
        let mut sigma = V2::new(0.8, -0.6);
        let n = 300_000; // 30 s
        let mut reached = [None; 2];
        let mut alpha_at_half = V2::zeros();
        let mut max_after = V2::zeros();
        for k in 0..n {
            let t = k as f64 * dt;
            let u = sta.step(&sigma, &gains, dt);
            sigma += (u + disturbance(t)) * dt;
            for i in 0..2 {
                if reached[i].is_none() && sigma[i].abs() <= gains.alpha_m[i] {
                    reached[i] = Some(t);
                }
                if k >= n / 2 {
                    max_after[i] = max_after[i].max(sigma[i].abs());
                }
            }
            if k == n / 2 {
                alpha_at_half = sta.alpha;
            }
        }
        for i in 0..2 {
            let tr = reached[i].expect("sigma never reached the boundary layer");
            assert!(
                tr < 10.0,
                "channel {i} reached |sigma| <= alpha_m only at {tr} s"
            );
            // Stays in the alpha_m boundary layer (the adaptation's own threshold).
            assert!(
                max_after[i] <= gains.alpha_m[i],
                "channel {i}: |sigma| = {}",
                max_after[i]
            );
            // alpha stopped growing: exactly the same value over the last 15 s.
            assert_eq!(
                sta.alpha[i], alpha_at_half[i],
                "channel {i} alpha still growing"
            );
            // ... and it did adapt above its start value to reject d(t).
            assert!(sta.alpha[i] > 0.5);
        }
    }

    #[test]
    fn without_disturbance_sigma_goes_to_zero_and_alpha_is_bounded() {
        // The unperturbed STA converges in finite time; in discrete time to an
        // O(alpha^2 dt^2) neighbourhood.
        let gains = paper_gains();
        let dt = 1e-3;
        let mut sta = AdaptiveSuperTwisting::new(&V2::repeat(1.0));
        let mut sigma = V2::new(0.3, -0.2);
        for _ in 0..20_000 {
            let u = sta.step(&sigma, &gains, dt);
            sigma += u * dt;
        }
        // alpha^2 dt^2 = 1e-6 for alpha ~ 1: 1e-4 leaves margin.
        assert!(sigma.amax() < 1e-4, "sigma = {sigma}");
        assert!(sta.alpha.amax() < 10.0);
    }
}
