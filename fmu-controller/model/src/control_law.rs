//! The control law of eq (21), in the corrected order (**erratum 3**):
//!
//! ```text
//! tau = M(q) J(eta2)^-1 ( -x2_hat - z1 + x1_d_dot - x3_hat - z2 + x2_d_dot + u_sta )
//! ```
//!
//! The paper prints J^-1 M; with the observer's input term J M^-1 tau of
//! (10), only M J^-1 makes the observer's sigma_hat obey sigma_hat_dot = u_sta
//! (22): J M^-1 (M J^-1 w) = w.
//!
//! u_sta comes from a [`Law`], chosen once from the settings: the paper's
//! adaptive super-twisting algorithm (16)-(19) on sigma (15), each channel
//! with its discretisation or boundary layer ([`ChannelLaw`]) and the
//! anti-windup of the thrust and torque limits; or the PD baseline.

use crate::config::{
    AntiWindup, ControlLaw, ControllerSettings, Discretization, LAG_BANDWIDTH,
    REAL_ROBOT_STA_BANDWIDTH, V_BLEED_RATE,
};
use crate::sta::{AdaptiveSuperTwisting, StaGains, bandwidth_ki_min};
use crate::types::{Mat14, N_DOF, Vec14};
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

/// How one channel of the super-twisting algorithm is stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChannelLaw {
    /// (16)-(19) as the paper has it, discretised.
    Paper(Discretization),
    /// The boundary-layer form ([`AdaptiveSuperTwisting::step_limited`]):
    /// a PI of proportional gain `omega_c` near the sliding surface, with an
    /// integral gain of at least `ki_min`; `omega_quiet`: the bandwidth a
    /// quiet sensor raises `omega_c` to at most ([`Law::u`]).
    Limited {
        omega_c: f64,
        ki_min: f64,
        omega_quiet: f64,
    },
}

/// The super-twisting law: gains, one [`ChannelLaw`] per channel, and what
/// it does when the actuators clip the command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SuperTwistingLaw {
    pub gains: StaGains<N_DOF>,
    pub channels: [ChannelLaw; N_DOF],
    pub anti_windup: AntiWindup,
    /// The thrusters lag: the thrust demand takes the joint rows' u_sta
    /// without its fast |sigma|^(1/2) term (see [`Law::thrust_demand`]).
    pub slow_joint_demand: bool,
}

/// The law inside the bracket of (21).
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "built once per controller and read in place: never moved in the step"
)]
pub enum Law {
    SuperTwisting(SuperTwistingLaw),
    /// The PD baseline ([`pd_term`]), with its stiffness and damping.
    Pd {
        kp: Vec14,
        kd: Vec14,
    },
}

/// The observer's tracking error at t_k: e1 = x1_hat - x1_d,
/// e2 = x2_hat - x2_d, and what the law needs to look one step ahead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingError {
    pub e1: Vec14,
    pub e2: Vec14,
    /// Steps between this output and the step the plant applies it over.
    pub delay: usize,
    /// u_sta of the output on its way to the plant.
    pub u_sent: Vec14,
}

impl TrackingError {
    /// The sliding variable (15) the law acts on: sigma_hat at t_k, or with a
    /// delay of 1 the one predicted at t_{k+1}, when the output starts to act.
    /// Until then the plant follows the previous output, under which sigma_hat
    /// moves as (22), sigma_hat_dot = u_sta (the reference's motion
    /// included): sigma(t_{k+1}) = sigma(t_k) + h u_sta,previous.
    pub fn sigma(&self, h: f64) -> Vec14 {
        let mut sigma = self.e1 + self.e2;
        if self.delay == 1 {
            sigma += self.u_sent * h;
        }
        sigma
    }
}

/// omega_c T of the STA against a thruster lag T the controller does not
/// model: the largest at which a quickened STA may act (README, "Real
/// sensors"), so the STA quickens only below 1.7 ms of estimated lag and
/// reaches 10 rad/s below 0.5 ms. With a perfect sensor and a 20 ms lag:
/// at 0.05 the STA quickened in the first second, while the estimate
/// (median of the thrusters) was still 5 ms, and 264 steps were clipped; at
/// 0.02 the loop settled into a 34 N peak-to-peak cycle; at 0.005 it
/// settles at 14.9 s with 0.10 N. Lags of 2 and 5 ms held at all three.
pub const UNMODELLED_LAG_PRODUCT: f64 = 0.005;

/// What may quicken the bandwidth-limited STA of a step: the observer
/// band's smallest quickening q (>= 1, [`crate::observer::Innovation`])
/// and the thrusters' unmodelled lag [s]
/// ([`crate::health::ThrusterHealth::unmodelled_lag`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quickening {
    pub q: f64,
    pub unmodelled_lag: f64,
}

impl Quickening {
    /// The quickened bandwidth of a channel limited to `omega_c`, at most
    /// `omega_quiet` and [`UNMODELLED_LAG_PRODUCT`] over the unmodelled
    /// lag; None where it stays `omega_c`.
    pub fn omega(&self, omega_c: f64, omega_quiet: f64) -> Option<f64> {
        let cap = if self.unmodelled_lag > 0.0 {
            omega_quiet.min(UNMODELLED_LAG_PRODUCT / self.unmodelled_lag)
        } else {
            omega_quiet
        };
        let w = (omega_c * self.q).min(cap);
        (w > omega_c).then_some(w)
    }
}

impl Law {
    /// The law of the settings. With thruster lag (`thruster_time_constant`
    /// T > 0) the base channels, which act through the lagging thrusters, are
    /// limited to the bandwidth [`LAG_BANDWIDTH`] / T (the smaller of it and
    /// `sta_bandwidth` when that is set); the joint channels keep theirs, as
    /// their motors act at once.
    pub fn of(s: &ControllerSettings) -> Law {
        match s.control_law {
            ControlLaw::Pd => Law::Pd {
                kp: s.pd_kp,
                kd: s.pd_kd,
            },
            ControlLaw::SuperTwisting => {
                let lag = s.thruster_time_constant;
                let channels = std::array::from_fn(|i| {
                    let base_lags = i < 6 && lag > 0.0;
                    if s.sta_bandwidth > 0.0 {
                        let omega_c = if base_lags {
                            s.sta_bandwidth.min(LAG_BANDWIDTH / lag)
                        } else {
                            s.sta_bandwidth
                        };
                        // A quiet sensor quickens the STA up to the
                        // real-robot settings' bandwidth, never beyond the
                        // lag's.
                        let quiet = REAL_ROBOT_STA_BANDWIDTH.max(s.sta_bandwidth);
                        ChannelLaw::Limited {
                            omega_c,
                            ki_min: bandwidth_ki_min(omega_c),
                            omega_quiet: if base_lags {
                                quiet.min(LAG_BANDWIDTH / lag)
                            } else {
                                quiet
                            },
                        }
                    } else if base_lags {
                        ChannelLaw::Limited {
                            omega_c: LAG_BANDWIDTH / lag,
                            ki_min: 0.0,
                            omega_quiet: LAG_BANDWIDTH / lag,
                        }
                    } else {
                        ChannelLaw::Paper(s.discretization)
                    }
                });
                Law::SuperTwisting(SuperTwistingLaw {
                    gains: s.sta,
                    channels,
                    anti_windup: s.anti_windup,
                    slow_joint_demand: lag > 0.0,
                })
            }
        }
    }

    /// u of the bracket of (21) for the error `e` (its sigma `sigma`),
    /// advancing the STA's state over `h`. `quick`: the observer band's
    /// smallest quickening and the thrusters' unmodelled lag (README, "Real
    /// sensors"), by which the bandwidth-limited channels raise omega_c.
    pub fn u(
        &self,
        sta: &mut AdaptiveSuperTwisting<N_DOF>,
        e: &TrackingError,
        sigma: &Vec14,
        h: f64,
        quick: Quickening,
    ) -> Vec14 {
        match self {
            Law::SuperTwisting(l) => Vec14::from_fn(|i, _| match l.channels[i] {
                ChannelLaw::Paper(Discretization::Implicit) => {
                    sta.step_implicit_channel(i, sigma[i], &l.gains, h)
                }
                ChannelLaw::Paper(Discretization::Explicit) => {
                    sta.step_explicit_channel(i, sigma[i], &l.gains, h)
                }
                ChannelLaw::Limited {
                    omega_c,
                    ki_min,
                    omega_quiet,
                } => match quick.omega(omega_c, omega_quiet) {
                    Some(w) if ki_min > 0.0 => {
                        sta.step_limited(i, sigma[i], &l.gains, h, w, bandwidth_ki_min(w))
                    }
                    _ => sta.step_limited(i, sigma[i], &l.gains, h, omega_c, ki_min),
                },
            }),
            Law::Pd { kp, kd } => {
                // The same estimate and the same one-step prediction with a
                // delay of 1: e1 moves with e2, e2 with (22)'s -e2 + u.
                let mut e1 = e.e1;
                let mut e2 = e.e2;
                if e.delay == 1 {
                    e1 += e2 * h;
                    e2 += (e.u_sent - e2) * h;
                }
                pd_term(&e1, &e2, kp, kd)
            }
        }
    }

    /// The acceleration the thrust demand is computed for, from the
    /// bracket `w` of (21). With lagging thrusters the joint rows' u_sta is
    /// reduced to its integral part v: the thrusters cannot deliver the
    /// base's reaction to the joints' fast |sigma|^(1/2) term in time, and
    /// asking them to closes a loop (joint STA -> thrust -> error of the
    /// predicted thrust -> joint STA) that chatters when the assumed T is off
    /// and T ~ h. The joints still get all of w: their torques are computed
    /// for the thrust the plant applies.
    pub fn thrust_demand(&self, w: &Vec14, sta: &AdaptiveSuperTwisting<N_DOF>, u: &Vec14) -> Vec14 {
        let mut demand = *w;
        if let Law::SuperTwisting(SuperTwistingLaw {
            slow_joint_demand: true,
            ..
        }) = self
        {
            for i in 6..N_DOF {
                demand[i] += sta.v[i] - u[i];
            }
        }
        demand
    }

    /// Anti-windup on a step whose command the allocation clipped (thrust or
    /// joint torque: a clamped joint torque leaves a deficit in the joint
    /// rows of tau_realised - tau, as a clamped thruster does in the base
    /// rows). alpha is held at `alpha_before` (its growth would be a response
    /// to saturation, not to the disturbance it is meant to dominate), and v:
    ///
    /// - [`AntiWindup::BackCalculation`]: takes the acceleration deficit
    ///   `deficit()` = J M^-1 (tau_realised - tau), which is what sigma_hat
    ///   will feel beyond u_sta (the observer is fed the realised force), so
    ///   the integrator holds the achievable value instead of winding up;
    /// - [`AntiWindup::Bleed`]: bleeds towards 0 (implicit Euler of
    ///   v_dot = -k v, stable for any step) and x3_hat, fed the realised
    ///   force, takes the disturbance over. The deficit is not written into
    ///   v there: it is a coupled one (a clipped thruster changes every
    ///   channel's acceleration through M^-1, by up to 27 rad/s^2 in roll,
    ///   whose inertia is tiny), and in v it would stay, since v unwinds only
    ///   at beta <= 5 per second. Nor is v left to integrate on: over a
    ///   stretch of saturation it winds up at beta per second, and the demand
    ///   it adds keeps the thrusters at their limits.
    ///
    /// The PD baseline has no integrator to wind up: nothing happens.
    pub fn on_clipped(
        &self,
        sta: &mut AdaptiveSuperTwisting<N_DOF>,
        alpha_before: &Vec14,
        deficit: impl FnOnce() -> Vec14,
        h: f64,
    ) {
        let Law::SuperTwisting(l) = self else {
            return;
        };
        match l.anti_windup {
            AntiWindup::Off => return,
            AntiWindup::BackCalculation => sta.v += deficit(),
            AntiWindup::Bleed => sta.v /= 1.0 + V_BLEED_RATE * h,
        }
        sta.alpha = *alpha_before;
    }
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
