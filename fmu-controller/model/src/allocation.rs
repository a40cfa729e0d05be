//! Allocation of the generalized force tau (6 base + 8 joints) onto the seven
//! thrusters and the eight joint motors.
//!
//! The plant realises `tau = T(q) tau_thr + [0; tau_q]` with the (6+8)x7
//! thruster matrix T(q) (**erratum 2**: the paper's eq (2) puts zeros under
//! T(q), but thrusters on links 3, 5 and 7 also load the joints). So:
//!
//! 1. the 6 base rows are solved for tau_thr: minimum-norm least squares
//!    `tau_thr = T_b^T (T_b T_b^T + mu^2 I)^-1 tau_base`, with mu = 0 unless
//!    T_b T_b^T is close to singular (a straight robot cannot roll with its
//!    thrusters: then mu grows smoothly and a warning is raised);
//! 2. thrusters beyond +-f_max are clamped at their limit and the rest of the
//!    base wrench is redistributed over the unsaturated thrusters (redistributed
//!    pseudo-inverse); if that leaves a larger base-wrench residual than
//!    scaling the unconstrained solution uniformly into the limits (possible
//!    when few thrusters remain free), the scaled solution is used. The result
//!    never exceeds the limit; saturation is reported through
//!    [`AllocationStatus::saturated`] and the controller's anti-windup;
//! 3. `tau_q = tau_joint - T_j(q) tau_thr`, so the joint motors cancel the
//!    thrusters' joint torques and the joint rows are realised exactly, unless a
//!    motor would exceed its limit +-tau_q_max[j]: then that torque is clamped
//!    (reported through [`AllocationStatus::joint_saturated`]; the controller's
//!    anti-windup treats it as it treats thrust saturation).
//!
//! The realised generalized force is returned too: the observer must be fed
//! what the plant will actually receive, not the demand.

use crate::linalg::{CholeskyFactor, DampedFactor, damped_factor, gram};
use crate::types::{Joints, Mat14, Mat14x7, N_THRUSTERS, Thrusts, Vec14};
use nalgebra::{Matrix6, SMatrix, Vector6};

/// The base rows T_b of the thruster matrix.
pub type Mat6x7 = SMatrix<f64, 6, 7>;

/// Settings of the allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AllocationSettings {
    /// Thrust limit f_max [N] (paper Section 4.3: 50 N).
    pub thrust_max: f64,
    /// Torque limit of each joint motor [N m] (the plant's `tau_q_max`).
    pub tau_q_max: Joints,
    /// Squared-singular-value threshold [N^0... dimensionless^2] of T_b T_b^T below
    /// which damping starts. T_b has entries of O(1) (forces) and O(1 m) (moments).
    pub singular_threshold: f64,
    /// Maximum damping mu^2 reached at an exact singularity.
    pub damping_max: f64,
}

impl Default for AllocationSettings {
    fn default() -> Self {
        Self {
            thrust_max: 50.0,
            tau_q_max: Joints::repeat(aiauv_dynamics::TAU_Q_MAX_DEFAULT),
            // sigma_min(T_b) below ~3 mm (a 3 mm lever arm per newton) counts
            // as singular. The bent Eelume has sigma_min ~ 0.02 (roll is
            // produced through lever arms of a few cm): damping above that
            // would leave a persistent error in the realised roll moment that
            // the super-twisting integrator winds up on.
            singular_threshold: 1e-5,
            damping_max: 1e-4,
        }
    }
}

/// What happened in one allocation.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct AllocationStatus {
    /// Estimate of the smallest eigenvalue of T_b T_b^T (all thrusters).
    pub s2_min: f64,
    /// Damping mu^2 used for the unsaturated solve (0 away from singularities).
    pub damping: f64,
    /// At least one thruster was at its limit.
    pub saturated: bool,
    /// At least one joint torque was clamped at its limit.
    pub joint_saturated: bool,
}

/// Allocation with its warm-started eigenvector estimate (the only state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocator {
    /// Warm-started eigenvector estimate (serialized by [`crate::state`]).
    pub(crate) u_min: Vector6<f64>,
}

impl Default for Allocator {
    fn default() -> Self {
        let mut u_min = Vector6::zeros();
        crate::linalg::reset_direction(&mut u_min);
        Self { u_min }
    }
}

/// Result of an allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    pub tau_thr: Thrusts,
    pub tau_q: Joints,
    /// T(q) tau_thr + [0; tau_q]: the generalized force the plant receives.
    pub tau_realised: Vec14,
    pub status: AllocationStatus,
}

impl Allocator {
    pub fn state(&self) -> &Vector6<f64> {
        &self.u_min
    }

    pub fn set_state(&mut self, u: Vector6<f64>) {
        self.u_min = u;
    }

    /// Allocate `tau` with the thruster matrix `t` (rows 0..6 base, 6..14 joints).
    pub fn allocate(
        &mut self,
        t: &Mat14x7,
        tau: &Vec14,
        settings: &AllocationSettings,
    ) -> Allocation {
        let t_base: Mat6x7 = t.fixed_rows::<6>(0).into_owned();
        let tau_base: Vector6<f64> = tau.fixed_rows::<6>(0).into_owned();
        let f_max = settings.thrust_max;

        // Step 1: all thrusters free.
        let gram_all = gram(&t_base);
        let (unconstrained, s2_min, mu2) =
            self.solve(&t_base, &gram_all, &tau_base, settings, true, false);

        // Step 2: clamp and redistribute, or scale.
        let (tau_thr, saturated) =
            self.clamp_and_redistribute(&t_base, &tau_base, unconstrained, settings);
        let tau_thr = if saturated {
            scaled_if_better(&t_base, &tau_base, &unconstrained, tau_thr, f_max)
        } else {
            tau_thr
        };

        // Step 3: joint motors take the joint rows, cancelling the thrusters'.
        let tau_joint = tau.fixed_rows::<8>(6).into_owned();
        let t_joint = t.fixed_rows::<8>(6);
        let unclamped: Joints = tau_joint - t_joint * tau_thr;
        // A torque within its limit passes bit for bit.
        let m = &settings.tau_q_max;
        let tau_q = Joints::from_fn(|j, _| unclamped[j].clamp(-m[j], m[j]));
        let joint_saturated = tau_q != unclamped;
        let mut tau_realised = Vec14::zeros();
        tau_realised
            .fixed_rows_mut::<6>(0)
            .copy_from(&(t_base * tau_thr));
        tau_realised
            .fixed_rows_mut::<8>(6)
            .copy_from(&(t_joint * tau_thr + tau_q));

        Allocation {
            tau_thr,
            tau_q,
            tau_realised,
            status: AllocationStatus {
                s2_min,
                damping: mu2,
                saturated,
                joint_saturated,
            },
        }
    }

    /// Step 2: thrusters beyond +-f_max clamped at their limit, the rest of
    /// the base wrench redistributed over the free ones. Each pass fixes at
    /// least one more thruster at its limit, so N_THRUSTERS passes always
    /// terminate. Returns the thrusts and whether any was clamped.
    fn clamp_and_redistribute(
        &mut self,
        t_base: &Mat6x7,
        tau_base: &Vector6<f64>,
        unconstrained: Thrusts,
        settings: &AllocationSettings,
    ) -> (Thrusts, bool) {
        let f_max = settings.thrust_max;
        let mut tau_thr = unconstrained;
        let mut fixed = [false; N_THRUSTERS];
        let mut saturated = false;
        for _ in 0..N_THRUSTERS {
            let mut new_saturation = false;
            for i in 0..N_THRUSTERS {
                if !fixed[i] && tau_thr[i].abs() > f_max {
                    fixed[i] = true;
                    new_saturation = true;
                    tau_thr[i] = f_max.copysign(tau_thr[i]);
                }
            }
            if !new_saturation {
                break;
            }
            saturated = true;
            let mut t_free = *t_base;
            let mut f_fixed = Thrusts::zeros();
            for i in 0..N_THRUSTERS {
                if fixed[i] {
                    t_free.column_mut(i).fill(0.0);
                    f_fixed[i] = tau_thr[i];
                }
            }
            let residual = tau_base - t_base * f_fixed;
            let gram_free = gram(&t_free);
            // Fewer than six free thrusters cannot span the 6-D base wrench:
            // their Gram matrix is singular, fully damped without trying.
            let n_free = fixed.iter().filter(|&&f| !f).count();
            let (f_free, _, _) =
                self.solve(&t_free, &gram_free, &residual, settings, false, n_free < 6);
            // Zeroed columns give exactly zero entries in the minimum-norm
            // solution, so the sum keeps the fixed thrusters at their limits.
            tau_thr = f_fixed + f_free;
        }
        // Limits are never exceeded, whatever happened above (also guards the
        // last pass when every thruster ended up fixed).
        for f in tau_thr.iter_mut() {
            *f = f.clamp(-f_max, f_max);
        }
        (tau_thr, saturated)
    }

    /// Damped minimum-norm solve of `a x = b` for a 6x7 `a` with Gram matrix
    /// `gram` = a a^T, `singular` when a has rank < 6 for certain (then
    /// s2_min = 0 without factorising). Returns (x, s2_min estimate, mu^2).
    fn solve(
        &mut self,
        a: &Mat6x7,
        gram: &Matrix6<f64>,
        b: &Vector6<f64>,
        settings: &AllocationSettings,
        track: bool,
        singular: bool,
    ) -> (Thrusts, f64, f64) {
        // The eigenvector is tracked only for the full matrix, whose spectrum
        // changes slowly; masked matrices of the redistribution start fresh.
        let mut u_local = self.u_min;
        if !track {
            crate::linalg::reset_direction(&mut u_local);
        }
        let DampedFactor {
            factor,
            s2_min,
            damping: mu2,
        } = damped_factor(
            gram,
            singular,
            &mut u_local,
            3,
            settings.singular_threshold,
            settings.damping_max,
        );
        if track {
            self.u_min = u_local;
        }
        let x = match factor {
            Some(c) => a.transpose() * c.solve(b),
            // Only reachable with non-finite input, which the caller rejects.
            None => Thrusts::zeros(),
        };
        (x, s2_min, mu2)
    }
}

/// Redistribution onto few remaining thrusters can do worse than scaling
/// the unconstrained solution down into the limits (which keeps the
/// direction of the base wrench): whichever leaves the smaller base-wrench
/// residual.
fn scaled_if_better(
    t_base: &Mat6x7,
    tau_base: &Vector6<f64>,
    unconstrained: &Thrusts,
    redistributed: Thrusts,
    f_max: f64,
) -> Thrusts {
    let peak = unconstrained.amax();
    if peak.is_finite() && peak > 0.0 {
        let scaled = unconstrained * (f_max / peak);
        let r_scaled = (t_base * scaled - tau_base).norm_squared();
        let r_redis = (t_base * redistributed - tau_base).norm_squared();
        if r_scaled < r_redis {
            // The product can round a hair beyond f_max: clamp.
            return scaled.map(|f| f.clamp(-f_max, f_max));
        }
    }
    redistributed
}

/// The damped minimum-norm thrusts of base wrenches,
/// tau_thr = T_b^T (T_b T_b^T + mu^2 I)^-1 w: the allocation's first step
/// as it solves it at a singular thruster configuration (fully damped,
/// mu^2 = `alloc_damping_max`), for a configuration other than the
/// measured one (the reference's unloading term).
pub struct MinimumNorm {
    t_base: Mat6x7,
    factor: CholeskyFactor<6>,
}

impl MinimumNorm {
    /// None when T_b T_b^T + mu^2 I is not positive definite (mu = 0 at a
    /// singular configuration, or non-finite entries).
    /// Takes T_b by value: it is the caller's copy of the base rows, kept
    /// for the solves. Inlined: the unloading term builds 11 of these a step,
    /// and returning the factor through the Option otherwise costs a copy of
    /// it each time (2.7k instructions a step, measured).
    #[inline(always)]
    pub fn new(t_base: Mat6x7, damping: f64) -> Option<Self> {
        let factor = CholeskyFactor::new(&(gram(&t_base) + Matrix6::identity() * damping))?;
        Some(Self { t_base, factor })
    }

    #[inline(always)]
    pub fn thrusts(&self, wrench: &Vector6<f64>) -> Thrusts {
        self.t_base.transpose() * self.factor.solve(wrench)
    }
}

/// Joint-motor torques for thrusters that lag (`thruster_time_constant` > 0;
/// README, "Thruster lag"): given the thrust the plant will apply over the
/// step (`thrust`, predicted from the measured one), the torques that give
/// the joints the accelerations `nu_q` the law asks for, whatever the base
/// gets. With M(q) = [A B; B^T C] (base, joints) and the base wrench
/// tau_b = T_b thrust fixed, M nu = tau gives nu_b = A^-1 (tau_b - B nu_q), so
/// the joint rows need tau_j = B^T nu_b + C nu_q, of which the thrusters
/// supply T_j thrust. Step 3 of [`Allocator::allocate`] cancels T_j of the
/// commanded thrust and takes the base acceleration as demanded, which is
/// right only when the thrusters apply their command at once. Each torque is
/// clamped at +-tau_q_max[j]; returns the torques and whether one was clamped.
/// `None` when A is not positive definite (never for a valid M(q)).
pub fn joint_torques_for_thrust(
    m: &Mat14,
    t: &Mat14x7,
    nu_q: &Joints,
    thrust: &Thrusts,
    tau_q_max: &Joints,
) -> Option<(Joints, bool)> {
    let a: Matrix6<f64> = m.fixed_view::<6, 6>(0, 0).into_owned();
    let b = m.fixed_view::<6, 8>(0, 6);
    let c = m.fixed_view::<8, 8>(6, 6);
    let tau_b: Vector6<f64> = t.fixed_rows::<6>(0) * thrust;
    let nu_b = CholeskyFactor::new(&a)?.solve(&(tau_b - b * nu_q));
    let unclamped: Joints = b.transpose() * nu_b + c * nu_q - t.fixed_rows::<8>(6) * thrust;
    let tau_q = Joints::from_fn(|j, _| unclamped[j].clamp(-tau_q_max[j], tau_q_max[j]));
    Some((tau_q, tau_q != unclamped))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A thruster matrix with the structure of the Eelume in a bent
    /// configuration: pseudo-random but fixed, O(1) entries.
    fn bent_t() -> Mat14x7 {
        Mat14x7::from_fn(|i, j| {
            let x = ((i * 13 + j * 7 + 3) % 17) as f64 / 17.0 - 0.5;
            if i < 6 {
                x + if i == j { 1.0 } else { 0.0 }
            } else {
                0.3 * x
            }
        })
    }

    fn check_limits(a: &Allocation, f_max: f64) {
        for f in a.tau_thr.iter() {
            assert!(f.abs() <= f_max, "thrust {f} beyond {f_max}");
        }
    }

    #[test]
    fn joint_torques_for_a_given_thrust_give_the_joints_their_acceleration() {
        // An SPD "M(q)", the bent-like T(q), a thrust that is not the one the
        // base would need: the joints still get nu_q exactly.
        let r = Mat14::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 * 0.05);
        let m = r * r.transpose() + Mat14::identity() * 5.0;
        let t = bent_t();
        let nu_q = Joints::from_fn(|j, _| 0.1 * j as f64 - 0.3);
        let thrust = Thrusts::from_fn(|i, _| 3.0 - i as f64);
        let big = Joints::repeat(1e300);
        let (tau_q, clamped) = joint_torques_for_thrust(&m, &t, &nu_q, &thrust, &big).unwrap();
        assert!(!clamped);
        let mut tau = t * thrust;
        for j in 0..8 {
            tau[6 + j] += tau_q[j];
        }
        let nu = m.cholesky().unwrap().solve(&tau);
        assert!((nu.fixed_rows::<8>(6) - nu_q).amax() < 1e-12);
        // Clamped at the limit, and said so.
        let (tau_q, clamped) =
            joint_torques_for_thrust(&m, &t, &nu_q, &thrust, &Joints::repeat(1e-3)).unwrap();
        assert!(clamped && tau_q.amax() <= 1e-3);
    }

    #[test]
    fn unsaturated_demand_is_reproduced_exactly() {
        let t = bent_t();
        let tau = Vec14::from_fn(|i, _| ((i * 5 % 7) as f64 - 3.0) * 2.0);
        let mut alloc = Allocator::default();
        let a = alloc.allocate(&t, &tau, &AllocationSettings::default());
        assert!(!a.status.saturated);
        assert_eq!(a.status.damping, 0.0);
        let mut realised = t * a.tau_thr;
        for j in 0..8 {
            realised[6 + j] += a.tau_q[j];
        }
        // |tau| ~ 6 N and cond(T_b) ~ 10: rounding gives ~1e-14; 1e-12 is the
        // issue's bound and leaves a factor 100.
        assert!(
            (realised - tau).amax() < 1e-12,
            "{}",
            (realised - tau).amax()
        );
        assert!((a.tau_realised - tau).amax() < 1e-12);
        check_limits(&a, 50.0);
        // Minimum norm: tau_thr lies in the row space of T_b, tau_thr = T_b^T y.
        let tb = t.fixed_rows::<6>(0).into_owned();
        let y = (tb * tb.transpose())
            .cholesky()
            .unwrap()
            .solve(&tau.fixed_rows::<6>(0).into_owned());
        assert!((tb.transpose() * y - a.tau_thr).amax() < 1e-12);
    }

    #[test]
    fn saturated_demand_respects_limits_and_redistributes() {
        let t = bent_t();
        let mut alloc = Allocator::default();
        // Thrust saturation only: this demand's joint rows (19 N m each, plus
        // the thrusters' joint torques to cancel) exceed the default joint
        // limit of 20 N m, whose clamp is tested below.
        let settings = AllocationSettings {
            tau_q_max: Joints::repeat(1e300),
            ..AllocationSettings::default()
        };
        // Scale a demand until the unconstrained thrust needs ~2x the limit.
        let dir = Vec14::from_fn(|i, _| if i < 6 { i as f64 - 2.5 } else { 1.0 });
        let unsat = alloc.allocate(&t, &dir, &settings);
        let scale = 1.3 * 50.0 / unsat.tau_thr.amax();
        let tau = dir * scale;
        let a = alloc.allocate(&t, &tau, &settings);
        assert!(a.status.saturated);
        check_limits(&a, 50.0);
        assert!(a.tau_thr.iter().any(|f| f.abs() == 50.0));
        // Joint rows are still exact.
        let joints = t.fixed_rows::<8>(6) * a.tau_thr + a.tau_q;
        assert!((joints - tau.fixed_rows::<8>(6)).amax() < 1e-12);
        // Redistribution does at least as well as scaling the unconstrained
        // solution uniformly down into the limits.
        let tb = t.fixed_rows::<6>(0).into_owned();
        let scaled = unsat.tau_thr * (50.0 / unsat.tau_thr.amax());
        let err_redis = (tb * a.tau_thr - tau.fixed_rows::<6>(0)).norm();
        let err_scaled = (tb * scaled - tau.fixed_rows::<6>(0)).norm();
        assert!(
            err_redis <= err_scaled + 1e-9,
            "{err_redis} vs {err_scaled}"
        );
        // Absurd demand: still inside the limits, still finite.
        let huge = alloc.allocate(&t, &(dir * 1e9), &settings);
        check_limits(&huge, 50.0);
        assert!(huge.tau_q.iter().all(|x| x.is_finite()));
    }

    #[test]
    fn joint_torques_are_clamped_at_tau_q_max() {
        let t = bent_t();
        let mut alloc = Allocator::default();
        let mut settings = AllocationSettings::default();
        settings.tau_q_max[2] = 1.0;
        // Base demand small (no thruster saturates), joint 3 asks for 4 N m, joint 5 for
        // 30 N m (beyond the default 20), the others for 0.5 N m.
        let mut tau = Vec14::from_fn(|i, _| if i < 6 { 1.0 } else { 0.5 });
        tau[6 + 2] = 4.0;
        tau[6 + 4] = -30.0;
        let a = alloc.allocate(&t, &tau, &settings);
        assert!(!a.status.saturated, "no thruster at its limit");
        assert!(a.status.joint_saturated);
        let wanted = tau.fixed_rows::<8>(6) - t.fixed_rows::<8>(6) * a.tau_thr;
        for j in 0..8 {
            let m = settings.tau_q_max[j];
            assert!(
                a.tau_q[j].abs() <= m,
                "joint {j}: {} beyond {m}",
                a.tau_q[j]
            );
            if wanted[j].abs() <= m {
                assert_eq!(
                    a.tau_q[j], wanted[j],
                    "joint {j} within its limit is untouched"
                );
            }
        }
        assert_eq!((a.tau_q[2], a.tau_q[4]), (1.0, -20.0));
        // The realised force is what the clamped motors give (the observer is fed this).
        let joints = t.fixed_rows::<8>(6) * a.tau_thr + a.tau_q;
        assert_eq!(a.tau_realised.fixed_rows::<8>(6).into_owned(), joints);
        assert!((a.tau_realised[6 + 2] - 4.0).abs() > 1.0);
        // Within every limit: not saturated, and the same numbers as without the clamp.
        let calm = Vec14::from_fn(|i, _| if i < 6 { 1.0 } else { 0.5 });
        let b = alloc.allocate(&t, &calm, &settings);
        assert!(!b.status.joint_saturated);
        assert_eq!(
            b.tau_q,
            calm.fixed_rows::<8>(6) - t.fixed_rows::<8>(6) * b.tau_thr
        );
    }

    #[test]
    fn singular_thruster_matrix_is_damped() {
        // A straight robot: no thruster produces roll (row 3 of T_b is zero).
        let mut t = bent_t();
        t.row_mut(3).fill(0.0);
        let mut tau = Vec14::zeros();
        tau[3] = 10.0; // demand a roll moment
        tau[0] = 5.0;
        let mut alloc = Allocator::default();
        let a = alloc.allocate(&t, &tau, &AllocationSettings::default());
        assert!(a.status.s2_min < 1e-9);
        assert!(a.status.damping > 0.0);
        assert!(a.tau_thr.iter().all(|f| f.is_finite() && f.abs() <= 50.0));
        // Surge still realised to within the damping's bias, on both sides:
        // measured 1.9e-3 N short of 5 N (mu^2 / s2 ~ 1e-2 relative would be
        // 5e-2 N); the bound leaves a factor 5 over the measurement.
        let surge_error = ((t.row(0) * a.tau_thr)[(0, 0)] - 5.0).abs();
        assert!(surge_error < 1e-2, "surge error {surge_error}");
    }
}
