//! Reference generation (Section 2, "desired velocities", and Section 4.2):
//! closed-loop inverse kinematics (CLIK) from the end-effector set-point to
//! body-fixed velocity references zeta_d (eq 6) for the base and the joints,
//! integrated into xi_d = [eta1_d; eta2_d; q_d] from the first measured state,
//! so the initial base error is zero as in the paper.
//!
//! Per step, with the reference's own end-effector pose and Jacobian
//! J_ee(q_d) (6x14, ee twist in the ee frame = J_ee zeta):
//!
//! ```text
//! e      = [R_ee^T (p_sp - p_ee); 2 sgn(w) vec(q_ee^-1 q_sp)]       pose error, ee frame
//! zeta_ik = W^-1 J^T (J W^-1 J^T + mu^2 I)^-1 K e  +  (I - J# J) z0   damped least squares
//! z0_i   = -k_ns W^-1 dH/dq_i + k_b max(0, b_min - |q_d|) d_i           joint limits, bend barrier
//! z0    += -w k_l W^-1 g(xi_d) / (W BG) - w_u k_u W^-1 dH_u/dzeta        levelling, unloading
//! zeta_d_ddot = (zeta_ik - zeta_d) / T_f^2 - 2 zeta_d_dot / T_f          critically damped filter
//! xi_d_dot = J(eta2_d) zeta_d                                           eq (5)
//! ```
//!
//! - W = diag(w_lin I3, w_ang I3, w_q (1 + |g(q_i)|)) weights the base heavily
//!   so the joints do most of the work, and raises the weight of a joint as it
//!   approaches its +-65 deg limit (Chan and Dubey, 1995), g(q) being the
//!   barrier gradient below that is zero away from the limits and diverges at
//!   them: a joint at its limit is not used, the base takes over (the floating
//!   base keeps J W^-1 J^T full rank), so the limits hold.
//! - mu^2 is zero away from singularities and grows smoothly as the smallest
//!   eigenvalue of J W^-1 J^T drops below a threshold (only reachable when the
//!   base weight is made very large, i.e. the arm alone must do the task).
//! - The filter makes zeta_d and its derivative continuous, so
//!   x1_d_dot = J(eta2_d) zeta_d and x2_d_dot = d/dt(J) zeta_d + J zeta_d_dot
//!   needed by the control law (21) never step, even when the set-point does.
//! - The levelling and unloading terms act only while the thrusters are loaded
//!   (w, w_u: [`level_weight`] of the last output's thrust load, and for w_u
//!   of the configuration's own load too): the first descends the hydrostatic
//!   potential V, the second the thrust the configuration needs, H_u
//!   ([`HoldThrust::cost`]).
//! - K e is limited in norm (linear and angular separately), which bounds the
//!   reference speeds for large set-point changes without a discontinuity.

use crate::allocation::{AllocationSettings, MinimumNorm};
use crate::linalg::{DampedFactor, damped_factor, reset_direction, symmetric_product};
use crate::types::{Joints, Mat6x14, N_DOF, Thrusts, Vec14};
use aiauv_dynamics::kinematics::VelocityTransform;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::{Config, Robot};
use nalgebra::{Isometry3, Matrix6, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};

/// What the reference generator needs from a kinematic model; implemented by
/// the dynamics crate's [`Robot`] and, in tests, by independent models.
pub trait EndEffectorKinematics {
    /// End-effector pose in NED for a configuration.
    fn ee_pose(&self, c: &Config) -> Isometry3<f64>;
    /// J_ee(q): ee twist [v; omega] in the ee frame = J_ee zeta.
    fn ee_jacobian(&self, q: &Joints) -> Mat6x14;
    /// Both for one configuration (what the CLIK needs every sub-step). The
    /// default calls the two; a model whose Jacobian already holds the
    /// forward kinematics overrides it.
    fn ee_pose_and_jacobian(&self, c: &Config) -> (Isometry3<f64>, Mat6x14) {
        (self.ee_pose(c), self.ee_jacobian(&c.q))
    }
    /// The restoring (gravity and buoyancy) generalized force g(xi) of eq (1)
    /// in zeta coordinates, the gradient of the hydrostatic potential; None
    /// for a kinematic model without one (the levelling term is then off).
    fn restoring_force(&self, _c: &Config) -> Option<Vec14> {
        None
    }
    /// Thruster loads of the configuration `c`, for the unloading term:
    /// the thrusts that hold the base rows of the restoring force, and those
    /// that produce a unit roll moment [N per N.m] (both the allocation's
    /// minimum-norm solve damped by `damping`, [`MinimumNorm`]); None for a
    /// model without thrusters (the unloading term is then off).
    fn hold_thrust(&self, _c: &Config, _damping: f64) -> Option<HoldThrust> {
        None
    }
}

/// What [`EndEffectorKinematics::hold_thrust`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoldThrust {
    /// Thrusts (N) that hold the restoring force's base rows (body frame).
    pub restoring: Thrusts,
    /// Thrusts [N/(N.m)] of a unit roll moment about the base's x axis.
    pub roll: Thrusts,
}

impl HoldThrust {
    /// The unloading term's cost H = (|f_g|^2 + kappa^2 |f_r|^2) / (2 f_max^2),
    /// kappa = [`UNLOAD_ROLL_RESERVE`].
    pub fn cost(&self, thrust_max: f64) -> f64 {
        let k2 = UNLOAD_ROLL_RESERVE * UNLOAD_ROLL_RESERVE;
        0.5 * (self.restoring.norm_squared() + k2 * self.roll.norm_squared())
            / (thrust_max * thrust_max)
    }

    /// The larger of the two loads (largest thrust / f_max): the restoring
    /// force's and the roll reserve's.
    pub fn load(&self, thrust_max: f64) -> f64 {
        self.restoring
            .amax()
            .max(UNLOAD_ROLL_RESERVE * self.roll.amax())
            / thrust_max
    }
}

/// Roll moment kappa [N.m] the unloading term keeps in reserve: the thrust a
/// 1 N.m roll correction needs enters its cost and its load. In the
/// scenario's bent start it is 19 N (load 0.38, below [`LEVEL_LOAD_ON`], so
/// the term stays off in a current that loads the thrusters there); in
/// shapes with little roll authority (the middle joints straight) it is
/// 28-33 N. With 1.3 N.m the term came on in 0.6 m/s currents and lost 9
/// more of 80 runs there.
pub const UNLOAD_ROLL_RESERVE: f64 = 1.0;

impl EndEffectorKinematics for Robot {
    fn ee_pose(&self, c: &Config) -> Isometry3<f64> {
        self.end_effector_pose(c)
    }
    fn ee_jacobian(&self, q: &Joints) -> Mat6x14 {
        self.end_effector_jacobian(q)
    }
    fn restoring_force(&self, c: &Config) -> Option<Vec14> {
        Some(Robot::restoring_force(self, c))
    }
    /// The damping is the allocation's largest (`alloc_damping_max`), so the
    /// straight body's roll singularity gives a large but finite load (at
    /// most 1 / (2 mu) per N.m of roll: 50 N with the default 1e-4) and a
    /// gradient that points away from it.
    fn hold_thrust(&self, c: &Config, damping: f64) -> Option<HoldThrust> {
        let (g, t) = self.restoring_and_thruster_matrix(c);
        let solve = MinimumNorm::new(t.fixed_rows::<6>(0).into_owned(), damping)?;
        let roll = Vector6::new(0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
        Some(HoldThrust {
            restoring: solve.thrusts(&g.fixed_rows::<6>(0).into_owned()),
            roll: solve.thrusts(&roll),
        })
    }
    /// One pass of forward kinematics instead of two: the pose is read off
    /// the Jacobian's base block ([`ee_pose_from_jacobian`]), which the
    /// dynamics library builds from the same link transforms as its
    /// `end_effector_pose` (agreement to rounding is tested).
    fn ee_pose_and_jacobian(&self, c: &Config) -> (Isometry3<f64>, Mat6x14) {
        let j = self.end_effector_jacobian(&c.q);
        (ee_pose_from_jacobian(c, &j), j)
    }
}

/// The end-effector pose in NED from the base pose of `c` and the base block
/// of J_ee(q).
///
/// With the joints frozen the end effector moves rigidly with the base, so the
/// base columns of J_ee (base twist [v; omega] in base coordinates -> ee twist
/// in ee coordinates) are the motion transform X = [E, -E [r]x; 0, E] from the
/// base frame to the ee frame: E = R_be^T (R_be the ee axes in base
/// coordinates) and r the ee origin in base coordinates. Hence R_be = E^T
/// (angular block transposed) and [r]x = -R_be B (B the linear-angular
/// block); r is taken from the antisymmetric part. Then p_ee = eta1 + R_b r
/// and R_ee = R_b R_be.
pub fn ee_pose_from_jacobian(c: &Config, j: &Mat6x14) -> Isometry3<f64> {
    let r_be = j.fixed_view::<3, 3>(3, 3).transpose();
    let s = -(r_be * j.fixed_view::<3, 3>(0, 3));
    let r = Vector3::new(
        0.5 * (s[(2, 1)] - s[(1, 2)]),
        0.5 * (s[(0, 2)] - s[(2, 0)]),
        0.5 * (s[(1, 0)] - s[(0, 1)]),
    );
    let q_be = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r_be));
    Isometry3::from_parts(
        Translation3::from(c.eta1 + c.orientation * r),
        c.orientation * q_be,
    )
}

/// Settings of the reference generator (FMU parameters `ik_*`, `joint_limit*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceSettings {
    /// Weight of the base linear velocity in W [-].
    pub weight_base_linear: f64,
    /// Weight of the base angular velocity in W [-].
    pub weight_base_angular: f64,
    /// Weight of each joint rate in W away from its limits [-].
    pub weight_joint: f64,
    /// mu^2 reached at a singularity.
    pub damping_max: f64,
    /// Eigenvalue of J W^-1 J^T below which damping starts.
    pub singular_threshold: f64,
    /// CLIK gain on the position error [1/s].
    pub gain_position: f64,
    /// CLIK gain on the orientation error [1/s].
    pub gain_orientation: f64,
    /// Largest commanded end-effector speed |K_p e_p| [m/s].
    pub max_speed: f64,
    /// Largest commanded end-effector rate |K_o e_o| [rad/s].
    pub max_rate: f64,
    /// Time constant T_f of the critically damped zeta_d filter [s].
    pub filter_time_constant: f64,
    /// Joint limit q_max [rad] (the real robot's +-65 deg).
    pub joint_limit: f64,
    /// Fraction of q_max where the joint-limit barrier starts [-].
    pub joint_limit_activation: f64,
    /// Null-space gain k_ns pushing joints away from their limits [1/s].
    pub nullspace_gain: f64,
    /// Gain k_b [1/s] of the null-space bend barrier (0 = off): while the
    /// reference's bend |q_d| (norm over the 8 joints) is below `bend_min`,
    /// the joints bend out along their present shape. Straight, the
    /// thrusters lose their authority over the base roll (the tunnel
    /// thrusters' lines of action pass through the roll axis).
    pub bend_gain: f64,
    /// Smallest bend b_min [rad] the barrier keeps.
    pub bend_min: f64,
    /// Shape the barrier bends a straight body into (its direction only).
    pub bend_shape: Joints,
    /// Gain k_l [1/s] of the null-space levelling term (0 = off): while the
    /// thrusters are loaded (see [`level_weight`]), the reference descends
    /// the robot's hydrostatic potential V(xi_d) in the task's null space,
    /// so the end effector keeps its pose while the body takes a shape whose
    /// restoring moments the thrusters need not hold. Near-straight shapes
    /// have little roll authority: 1.2 N.m of restoring roll moment
    /// saturated two thrusters at 50 N in a reachable-looking pose.
    pub level_gain: f64,
    /// Gain k_u [1/s] of the null-space unloading term (0 = off): while the
    /// thrusters are loaded and the reference's configuration is why (see
    /// [`ReferenceState::clik_velocity`]), the reference descends the
    /// thrust that configuration needs, H = (|f_g|^2 + kappa^2 |f_r|^2) /
    /// (2 f_max^2) with f_g the thrusts that hold the restoring force and
    /// f_r those of a [`UNLOAD_ROLL_RESERVE`] roll correction
    /// ([`HoldThrust`]). Where the levelling descends the potential, which
    /// near the straight body straightens it further (less roll authority),
    /// this descends the load itself, which there bends the body.
    pub unload_gain: f64,
}

/// Thrust load (largest |thrust| / thrust_max of the last output) at which
/// the levelling term starts, and at which it has its full gain: at rest in
/// the default scenario the load is 0.3, so the term is off there and the
/// reference settles; a thruster held near its limit (a pose whose
/// restoring moments it cannot hold, a strong current) turns it on.
pub const LEVEL_LOAD_ON: f64 = 0.5;
pub const LEVEL_LOAD_FULL: f64 = 0.8;

/// Weight in [0, 1] of the levelling term at thrust `load`: a C1 smoothstep
/// from [`LEVEL_LOAD_ON`] to [`LEVEL_LOAD_FULL`], so the reference's
/// acceleration does not step as the load crosses the band.
pub fn level_weight(load: f64) -> f64 {
    let x = ((load - LEVEL_LOAD_ON) / (LEVEL_LOAD_FULL - LEVEL_LOAD_ON)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Step [rad] of the unloading cost's forward differences (the cost is
/// O(1) with O(10) derivatives: truncation ~1e-5, rounding ~1e-10 of it).
const HOLD_STEP: f64 = 1e-6;

/// Largest rate [norm of zeta, m/s and rad/s] of the unloading term: the
/// bend barrier's [`BEND_RATE_MAX`], for the same reason (the base must be
/// held while the body reshapes).
const UNLOAD_RATE_MAX: f64 = 0.5;

/// Largest bending rate of the barrier [rad/s, norm over the joints]: from
/// the straight shape the body bends out over ~5 s, slowly enough for the
/// thrusters to hold the base meanwhile (at k_b b_min = 2 rad/s they saturate).
const BEND_RATE_MAX: f64 = 0.5;

/// Bend [rad] of `bend_shape` mixed into the direction of the present shape:
/// defines the direction at the straight shape, negligible once bent.
const BEND_DIRECTION_BLEND: f64 = 1e-3;

impl Default for ReferenceSettings {
    fn default() -> Self {
        Self {
            weight_base_linear: 20.0,
            weight_base_angular: 20.0,
            weight_joint: 1.0,
            damping_max: 1e-2,
            singular_threshold: 1e-3,
            gain_position: 0.5,
            gain_orientation: 0.5,
            max_speed: 0.1,
            max_rate: 0.2,
            filter_time_constant: 0.5,
            joint_limit: 65f64.to_radians(),
            joint_limit_activation: 0.7,
            nullspace_gain: 0.5,
            bend_gain: BEND_GAIN_DEFAULT,
            bend_min: BEND_MIN_DEFAULT,
            bend_shape: Joints::from_column_slice(&aiauv_dynamics::scenario::XI0[6..14]),
            level_gain: 0.0,
            unload_gain: 0.0,
        }
    }
}

/// Default gain [1/s] and smallest bend [rad] of the bend barrier
/// (fmu-controller/README.md, "Large set-points": the scenario's bent start
/// has |q| = 0.755 rad, so the barrier is off in the default scenario).
pub const BEND_GAIN_DEFAULT: f64 = 1.0;
pub const BEND_MIN_DEFAULT: f64 = 0.5;

impl ReferenceSettings {
    /// Names the first invalid setting.
    pub fn validate(&self) -> Result<(), String> {
        let pos = [
            ("ik_weight_base_linear", self.weight_base_linear),
            ("ik_weight_base_angular", self.weight_base_angular),
            ("ik_weight_joint", self.weight_joint),
            ("ik_filter_time_constant", self.filter_time_constant),
            ("joint_limit", self.joint_limit),
            ("ik_max_speed", self.max_speed),
            ("ik_max_rate", self.max_rate),
        ];
        for (n, x) in pos {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("{n} = {x}, expected a finite value > 0"));
            }
        }
        let nonneg = [
            ("ik_damping_max", self.damping_max),
            ("ik_singular_threshold", self.singular_threshold),
            ("ik_gain_position", self.gain_position),
            ("ik_gain_orientation", self.gain_orientation),
            ("ik_nullspace_gain", self.nullspace_gain),
            ("ik_bend_gain", self.bend_gain),
            ("ik_level_gain", self.level_gain),
            ("ik_unload_gain", self.unload_gain),
            ("ik_bend_min", self.bend_min),
        ];
        for (n, x) in nonneg {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("{n} = {x}, expected a finite value >= 0"));
            }
        }
        if !(self.joint_limit_activation >= 0.0 && self.joint_limit_activation < 1.0) {
            return Err(format!(
                "joint_limit_activation = {}, expected a value in [0, 1)",
                self.joint_limit_activation
            ));
        }
        if !(self.bend_shape.iter().all(|q| q.is_finite()) && self.bend_shape.norm() > 0.0) {
            return Err(format!(
                "ik_bend_shape = {:?}, expected finite angles, not all 0",
                self.bend_shape.as_slice()
            ));
        }
        if self.joint_limit >= std::f64::consts::PI {
            return Err(format!(
                "joint_limit = {}, expected a value < pi rad",
                self.joint_limit
            ));
        }
        Ok(())
    }

    /// Barrier gradient g(q) = dH/dq of one joint: zero for |q| below the
    /// activation angle, s^2/(1-s) sgn(q) beyond it with s the fraction of the
    /// remaining range used (C1 at the activation angle, infinite at the limit).
    pub fn barrier_gradient(&self, q: f64) -> f64 {
        let q_act = self.joint_limit_activation * self.joint_limit;
        let a = q.abs();
        if a <= q_act {
            return 0.0;
        }
        let s = (a - q_act) / (self.joint_limit - q_act);
        if s >= 1.0 {
            // At or beyond the limit (possible for a measured start state):
            // a large finite value keeps the algebra finite.
            return 1e12 * q.signum();
        }
        s * s / (1.0 - s) * q.signum()
    }
}

/// Diagnostics of one reference update.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ReferenceStatus {
    /// Smallest eigenvalue estimate of J W^-1 J^T.
    pub s2_min: f64,
    /// Damping mu^2 applied (0 away from singularities).
    pub damping: f64,
}

/// The reference trajectory and what the control law needs of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceState {
    /// xi_d = x1_d.
    pub xi_d: Vec14,
    /// zeta_d of eq (6).
    pub zeta_d: Vec14,
    /// d/dt zeta_d (state of the filter).
    pub zeta_d_dot: Vec14,
    /// Warm-started eigenvector of J W^-1 J^T for the damping schedule.
    pub u_min: Vector6<f64>,
}

/// Reference quantities of eq (13)-(21) at the current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceSignals {
    pub x1_d: Vec14,
    pub x2_d: Vec14,
    pub x1_d_dot: Vec14,
    pub x2_d_dot: Vec14,
}

impl ReferenceState {
    /// Start at the measured configuration, at rest: the initial base error
    /// is zero (Section 4.2) and zeta_d starts at zero without a step.
    pub fn new(xi: &Vec14) -> Self {
        let mut u_min = Vector6::zeros();
        reset_direction(&mut u_min);
        Self {
            xi_d: *xi,
            zeta_d: Vec14::zeros(),
            zeta_d_dot: Vec14::zeros(),
            u_min,
        }
    }

    /// The reference configuration as the kinematics library's Config.
    pub fn config(&self) -> Config {
        config_from_xi(&self.xi_d)
    }

    /// x1_d, x2_d and their derivatives (exact for the integrated reference).
    pub fn signals(&self) -> ReferenceSignals {
        let j = VelocityTransform::new(&self.xi_d.fixed_rows::<3>(3).into_owned());
        let x2_d = j.apply(&self.zeta_d);
        let x2_d_dot = j.apply_dot(&self.zeta_d) + j.apply(&self.zeta_d_dot);
        ReferenceSignals {
            x1_d: self.xi_d,
            x2_d,
            x1_d_dot: x2_d,
            x2_d_dot,
        }
    }

    /// The damped least-squares CLIK velocity zeta_ik for the set-point,
    /// with the null-space terms of `cfg`; `load` is the thrust load of the
    /// last output (largest |thrust| / f_max), which turns the levelling and
    /// the unloading on.
    pub fn clik_velocity<K: EndEffectorKinematics>(
        &mut self,
        kin: &K,
        setpoint: &Isometry3<f64>,
        cfg: &ReferenceConfig,
        load: f64,
    ) -> (Vec14, ReferenceStatus) {
        let s = &cfg.settings;
        let config = self.config();
        let (ee, j) = kin.ee_pose_and_jacobian(&config);
        let task = task_command(&pose_error(&ee, setpoint), s);
        let (w_inv, barrier) = self.weights(s);

        // J W^-1 and the Gram matrix A = J W^-1 J^T (6x6).
        let mut jw = j;
        for c in 0..N_DOF {
            let wc = w_inv[c];
            jw.column_mut(c).scale_mut(wc);
        }
        let a: Matrix6<f64> = symmetric_product(&jw, &j);
        // One factorisation serves the eigenvalue estimate and, away from
        // singularities (mu = 0), the solves (see linalg::damped_factor).
        let DampedFactor {
            factor,
            s2_min,
            damping,
        } = damped_factor(
            &a,
            false,
            &mut self.u_min,
            2,
            s.singular_threshold,
            s.damping_max,
        );
        let status = ReferenceStatus { s2_min, damping };
        let Some(chol) = factor else {
            // Only with non-finite kinematics, which the caller has excluded.
            return (Vec14::zeros(), status);
        };

        // Primary task: W^-1 J^T A^-1 K e.
        let zeta_task = jw.transpose() * chol.solve(&task);
        // Secondary: the null-space terms' z0, projected on the (W-weighted)
        // null space of the task: z0 - W^-1 J^T A^-1 J z0.
        let at = NullSpacePoint {
            kin,
            xi_d: &self.xi_d,
            config: &config,
            w_inv: &w_inv,
            barrier: &barrier,
            load,
        };
        let z0 = cfg.terms.sum(&at);
        // Zero (every term off, the usual case): so is its projection, up to
        // the sign of zero.
        let zeta_ns = if z0.iter().all(|&x| x == 0.0) {
            Vec14::zeros()
        } else {
            z0 - jw.transpose() * chol.solve(&(j * z0))
        };
        (zeta_task + zeta_ns, status)
    }

    /// W^-1 as a vector (W is diagonal), and the joint-limit barrier
    /// gradient g(q_d) that raises each joint's weight (zero on the base).
    fn weights(&self, s: &ReferenceSettings) -> (Vec14, Vec14) {
        let mut w_inv = Vec14::zeros();
        let mut grad = Vec14::zeros();
        for i in 0..3 {
            w_inv[i] = 1.0 / s.weight_base_linear;
            w_inv[3 + i] = 1.0 / s.weight_base_angular;
        }
        for i in 0..8 {
            let g = s.barrier_gradient(self.xi_d[6 + i]);
            grad[6 + i] = g;
            w_inv[6 + i] = 1.0 / (s.weight_joint * (1.0 + g.abs()));
        }
        (w_inv, grad)
    }

    /// Advance the reference over `h` (sub-stepped so that every sub-step is at
    /// most T_f / 20, which keeps the explicit filter accurate); `load` as
    /// in [`Self::clik_velocity`], held over the step.
    pub fn advance<K: EndEffectorKinematics>(
        &mut self,
        kin: &K,
        setpoint: &Isometry3<f64>,
        cfg: &ReferenceConfig,
        load: f64,
        h: f64,
    ) -> Result<ReferenceStatus, String> {
        let s = &cfg.settings;
        let n = ((h / (0.05 * s.filter_time_constant)).ceil() as usize).clamp(1, 10_000);
        let dt = h / n as f64;
        let wf = 1.0 / s.filter_time_constant;
        let mut status = ReferenceStatus::default();
        for _ in 0..n {
            let eta2_d = self.xi_d.fixed_rows::<3>(3).into_owned();
            let j = VelocityTransform::new(&eta2_d);
            if !j.regular() {
                return Err(format!(
                    "the reference pitch theta_d = {} rad reached the Euler-angle singularity (Remark 1)",
                    eta2_d[1]
                ));
            }
            let (zeta_ik, st) = self.clik_velocity(kin, setpoint, cfg, load);
            status = st;
            let acc = (zeta_ik - self.zeta_d) * (wf * wf) - self.zeta_d_dot * (2.0 * wf);
            // Semi-implicit Euler: stable for wf dt < 2, here wf dt <= 0.05.
            let xi_rate = j.apply(&self.zeta_d);
            self.zeta_d_dot += acc * dt;
            self.zeta_d += self.zeta_d_dot * dt;
            self.xi_d += xi_rate * dt;
        }
        Ok(status)
    }
}

/// The task-space command K e, its position and orientation halves each
/// limited in norm.
fn task_command(e: &Vector6<f64>, s: &ReferenceSettings) -> Vector6<f64> {
    let mut task = Vector6::zeros();
    let vp = clamp_norm(
        e.fixed_rows::<3>(0).into_owned() * s.gain_position,
        s.max_speed,
    );
    let vo = clamp_norm(
        e.fixed_rows::<3>(3).into_owned() * s.gain_orientation,
        s.max_rate,
    );
    task.fixed_rows_mut::<3>(0).copy_from(&vp);
    task.fixed_rows_mut::<3>(3).copy_from(&vo);
    task
}

/// The reference generator's configuration: its settings and the
/// null-space terms they switch on, built once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceConfig {
    pub settings: ReferenceSettings,
    pub terms: NullSpaceTerms,
}

impl ReferenceConfig {
    /// `righting` is the model's righting moment scale W BG [N.m] (the
    /// levelling's unit of potential; <= 0 leaves the levelling off), and
    /// `limits` the allocation's thrust limit and damping, which the
    /// unloading's hold thrusts use.
    pub fn new(settings: ReferenceSettings, righting: f64, limits: &AllocationSettings) -> Self {
        Self {
            settings,
            terms: NullSpaceTerms::new(&settings, righting, limits),
        }
    }
}

/// Where the null-space terms are evaluated: the reference's configuration
/// and what the CLIK has computed there.
pub struct NullSpacePoint<'a, K> {
    pub kin: &'a K,
    pub xi_d: &'a Vec14,
    pub config: &'a Config,
    /// W^-1 (diagonal).
    pub w_inv: &'a Vec14,
    /// The joint-limit barrier gradient g(q_d) (zero on the base).
    pub barrier: &'a Vec14,
    /// Thrust load of the last output.
    pub load: f64,
}

/// A secondary task of the CLIK: a velocity z0 that is projected on the
/// end-effector task's null space, so the end effector keeps its pose.
pub trait NullSpaceTerm {
    /// Adds this term's z0 (W^-1-weighted, before the projection).
    fn add_to<K: EndEffectorKinematics>(&self, z0: &mut Vec14, at: &NullSpacePoint<'_, K>);
}

/// The CLIK's null-space terms, each present only when its gain is not 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NullSpaceTerms {
    pub joint_limits: JointLimits,
    pub bend: Option<BendBarrier>,
    pub level: Option<Levelling>,
    pub unload: Option<Unloading>,
}

impl NullSpaceTerms {
    pub fn new(s: &ReferenceSettings, righting: f64, limits: &AllocationSettings) -> Self {
        Self {
            joint_limits: JointLimits {
                gain: s.nullspace_gain,
            },
            bend: (s.bend_gain > 0.0).then(|| BendBarrier {
                gain: s.bend_gain,
                min: s.bend_min,
                blend: s.bend_shape * (BEND_DIRECTION_BLEND / s.bend_shape.norm()),
            }),
            level: (s.level_gain > 0.0 && righting > 0.0).then_some(Levelling {
                coefficient: s.level_gain / righting,
            }),
            unload: (s.unload_gain > 0.0).then_some(Unloading {
                gain: s.unload_gain,
                thrust_max: limits.thrust_max,
                damping: limits.damping_max,
            }),
        }
    }

    /// z0: the sum of the terms that are on, in a fixed order.
    pub fn sum<K: EndEffectorKinematics>(&self, at: &NullSpacePoint<'_, K>) -> Vec14 {
        // -0 is the identity of floating-point addition (0 + -0 would be +0),
        // so the first term's z0 is its own to the bit.
        let mut z0 = Vec14::repeat(-0.0);
        self.joint_limits.add_to(&mut z0, at);
        if let Some(t) = &self.bend {
            t.add_to(&mut z0, at);
        }
        if let Some(t) = &self.level {
            t.add_to(&mut z0, at);
        }
        if let Some(t) = &self.unload {
            t.add_to(&mut z0, at);
        }
        z0
    }
}

/// Joint limits: z0 = -k_ns W^-1 g(q_d), the barrier's gradient descended
/// (zero while every joint is below its activation angle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// k_ns [1/s].
    pub gain: f64,
}

impl NullSpaceTerm for JointLimits {
    fn add_to<K: EndEffectorKinematics>(&self, z0: &mut Vec14, at: &NullSpacePoint<'_, K>) {
        for i in 0..N_DOF {
            z0[i] += at.barrier[i] * at.w_inv[i] * (-self.gain);
        }
    }
}

/// Bend barrier: H = k_b (b_min - |q_d|)^2 / 2 while |q_d| < b_min,
/// descended radially at a limited rate,
/// z0_q = min(k_b (b_min - |q_d|), [`BEND_RATE_MAX`]) d with d the direction
/// of the present shape (of `bend_shape` when straight): the body bends out
/// to |q| = b_min in its own shape, without reconfiguring, and the base, in
/// the null space, keeps the end effector on its task.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendBarrier {
    /// k_b [1/s].
    pub gain: f64,
    /// b_min [rad].
    pub min: f64,
    /// `bend_shape` scaled to [`BEND_DIRECTION_BLEND`].
    pub blend: Joints,
}

impl NullSpaceTerm for BendBarrier {
    fn add_to<K: EndEffectorKinematics>(&self, z0: &mut Vec14, at: &NullSpacePoint<'_, K>) {
        let q_d = at.xi_d.fixed_rows::<8>(6).into_owned();
        let deficit = self.min - q_d.norm();
        if deficit > 0.0 {
            let d = q_d + self.blend;
            let d = d / d.norm();
            let rate = (self.gain * deficit).min(BEND_RATE_MAX);
            for i in 0..8 {
                z0[6 + i] += rate * d[i];
            }
        }
    }
}

/// Levelling: descend the hydrostatic potential V(xi_d) while the thrusters
/// are loaded, z0 += -w k_l / (W BG) W^-1 g(xi_d), w = [`level_weight`] of
/// the load (g = dV/dzeta, the restoring force of eq (1); the base's linear
/// part is left out: it would only move a robot that is not neutral up or
/// down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Levelling {
    /// k_l / (W BG) [1/(N.m.s)].
    pub coefficient: f64,
}

impl NullSpaceTerm for Levelling {
    fn add_to<K: EndEffectorKinematics>(&self, z0: &mut Vec14, at: &NullSpacePoint<'_, K>) {
        let potential = self.coefficient * level_weight(at.load);
        if potential > 0.0
            && let Some(g) = at.kin.restoring_force(at.config)
        {
            for i in 3..N_DOF {
                z0[i] -= potential * at.w_inv[i] * g[i];
            }
        }
    }
}

/// Unloading: descend H(xi_d) ([`HoldThrust::cost`]) in the null space,
/// z0 += -k_u w W^-1 dH/dzeta, limited in norm to [`UNLOAD_RATE_MAX`]. Its
/// weight w is that of the smaller of two loads: the last output's, and the
/// larger of the restoring force's and the roll reserve's in the
/// reference's configuration. So it is on while the thrusters are loaded
/// and the shape is the reason, and off in a current that loads a well-bent
/// body (moving the shape there only costs thrust). The gradient is taken by
/// forward differences in xi over the coordinates the loads depend on
/// (roll, pitch, the joints; not the position, not the yaw), then
/// dH/dzeta = J(eta2)^T dH/dxi.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unloading {
    /// k_u [1/s].
    pub gain: f64,
    /// f_max [N].
    pub thrust_max: f64,
    /// mu^2 of the hold thrusts' minimum-norm solve (the allocation's).
    pub damping: f64,
}

impl NullSpaceTerm for Unloading {
    fn add_to<K: EndEffectorKinematics>(&self, z0: &mut Vec14, at: &NullSpacePoint<'_, K>) {
        let f_max = self.thrust_max;
        // Both loads above the band's start (a NaN load leaves it off).
        let loaded = |load: f64| load > LEVEL_LOAD_ON;
        if !loaded(at.load) {
            return;
        }
        let Some(f0) = at.kin.hold_thrust(at.config, self.damping) else {
            return;
        };
        if !loaded(f0.load(f_max)) {
            return;
        }
        let w = level_weight(at.load.min(f0.load(f_max)));
        let h0 = f0.cost(f_max);
        let mut dh = Vec14::zeros();
        for i in [3, 4, 6, 7, 8, 9, 10, 11, 12, 13] {
            let mut xi = *at.xi_d;
            xi[i] += HOLD_STEP;
            if let Some(f) = at.kin.hold_thrust(&config_from_xi(&xi), self.damping) {
                dh[i] = (f.cost(f_max) - h0) / HOLD_STEP;
            }
        }
        let euler_rate_t =
            aiauv_dynamics::kinematics::euler_rate(&at.xi_d.fixed_rows::<3>(3).into_owned())
                .transpose();
        let dh_angular = euler_rate_t * dh.fixed_rows::<3>(3);
        dh.fixed_rows_mut::<3>(3).copy_from(&dh_angular);
        let mut dz = Vec14::zeros();
        for i in 3..N_DOF {
            dz[i] = -self.gain * w * at.w_inv[i] * dh[i];
        }
        let n = dz.norm();
        if n > UNLOAD_RATE_MAX {
            dz *= UNLOAD_RATE_MAX / n;
        }
        *z0 += dz;
    }
}

/// Config from xi = [eta1; eta2; q].
pub fn config_from_xi(xi: &Vec14) -> Config {
    let eta2 = xi.fixed_rows::<3>(3).into_owned();
    Config {
        eta1: xi.fixed_rows::<3>(0).into_owned(),
        orientation: quaternion_from_euler(&eta2),
        q: xi.fixed_rows::<8>(6).into_owned(),
    }
}

/// Pose error of `ee` towards `setpoint`, in the ee frame: position
/// R_ee^T (p_sp - p_ee) and orientation 2 sgn(w) vec(q_ee^-1 q_sp) (the
/// rotation vector to first order, bounded and smooth away from a half turn).
pub fn pose_error(ee: &Isometry3<f64>, setpoint: &Isometry3<f64>) -> Vector6<f64> {
    let dp = ee.rotation.inverse() * (setpoint.translation.vector - ee.translation.vector);
    let dq: UnitQuaternion<f64> = ee.rotation.inverse() * setpoint.rotation;
    let sign = if dq.w < 0.0 { -1.0 } else { 1.0 };
    let dv = dq.imag() * (2.0 * sign);
    Vector6::new(dp.x, dp.y, dp.z, dv.x, dv.y, dv.z)
}

/// x scaled down to norm `max` if longer (continuous in x).
fn clamp_norm(x: Vector3<f64>, max: f64) -> Vector3<f64> {
    let n = x.norm();
    if n > max { x * (max / n) } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testkit::EelumeChain;
    use aiauv_dynamics::kinematics::apply_j;
    use nalgebra::Translation3;

    /// The reference's configuration without levelling (no righting moment)
    /// and with the default allocation's limits.
    fn cfg(s: ReferenceSettings) -> ReferenceConfig {
        ReferenceConfig::new(s, 0.0, &AllocationSettings::default())
    }

    fn bent_xi() -> Vec14 {
        let mut xi = Vec14::zeros();
        xi[0] = 1.0;
        xi[2] = 5.0;
        xi[5] = 0.3;
        let q = [0.3, 0.15, -0.35, -0.1, 0.3, 0.15, -0.3, 0.1];
        xi.fixed_rows_mut::<8>(6).copy_from_slice(&q);
        xi
    }

    fn offset_setpoint(
        chain: &EelumeChain,
        xi: &Vec14,
        dp: Vector3<f64>,
        rot: Vector3<f64>,
    ) -> Isometry3<f64> {
        let ee = chain.fk(&config_from_xi(xi));
        Isometry3::from_parts(
            Translation3::from(ee.translation.vector + dp),
            UnitQuaternion::from_scaled_axis(rot) * ee.rotation,
        )
    }

    /// A purely kinematic robot: integrates zeta_d itself, with a unit
    /// quaternion for the base (not the reference's Euler angles).
    struct KinematicRobot {
        c: Config,
    }

    impl KinematicRobot {
        fn step(&mut self, zeta: &Vec14, dt: f64) {
            let v = zeta.fixed_rows::<3>(0).into_owned();
            let w = zeta.fixed_rows::<3>(3).into_owned();
            self.c.eta1 += self.c.orientation * v * dt;
            self.c.orientation *= UnitQuaternion::from_scaled_axis(w * dt);
            self.c.q += zeta.fixed_rows::<8>(6) * dt;
        }
    }

    struct Run {
        max_joint: f64,
        max_dzeta: f64,
        max_dx2_dot: f64,
        final_error: f64,
        kinematic_error: f64,
        max_damping: f64,
    }

    fn run(xi0: &Vec14, sp: &[(f64, Isometry3<f64>)], s: &ReferenceSettings, t_end: f64) -> Run {
        let chain = EelumeChain::default();
        let h = 1e-3;
        let mut r = ReferenceState::new(xi0);
        let mut robot = KinematicRobot {
            c: config_from_xi(xi0),
        };
        let mut prev = r.signals();
        let mut prev_zeta = r.zeta_d;
        let mut out = Run {
            max_joint: 0.0,
            max_dzeta: 0.0,
            max_dx2_dot: 0.0,
            final_error: 0.0,
            kinematic_error: 0.0,
            max_damping: 0.0,
        };
        let steps = (t_end / h).round() as usize;
        let mut target = sp[0].1;
        for k in 0..steps {
            let t = k as f64 * h;
            for (ts, p) in sp {
                if t >= *ts {
                    target = *p;
                }
            }
            // The kinematic robot moves with the reference velocity held over the step.
            robot.step(&r.zeta_d, h);
            let st = r.advance(&chain, &target, &cfg(*s), 0.0, h).unwrap();
            out.max_damping = out.max_damping.max(st.damping);
            let sig = r.signals();
            out.max_joint = out.max_joint.max(r.xi_d.fixed_rows::<8>(6).amax());
            out.max_dzeta = out.max_dzeta.max((r.zeta_d - prev_zeta).amax());
            out.max_dx2_dot = out.max_dx2_dot.max((sig.x2_d_dot - prev.x2_d_dot).amax());
            prev = sig;
            prev_zeta = r.zeta_d;
        }
        out.final_error = pose_error(&chain.fk(&r.config()), &target).amax();
        out.kinematic_error = pose_error(&chain.fk(&robot.c), &target).amax();
        eprintln!(
            "ik run: max |q_d| {:.4} rad, max dzeta {:.2e}, max dx2_dot {:.2e}, final error {:.2e}, kinematic robot {:.2e}",
            out.max_joint, out.max_dzeta, out.max_dx2_dot, out.final_error, out.kinematic_error
        );
        out
    }

    #[test]
    fn end_effector_error_decays_to_zero_without_steps() {
        let chain = EelumeChain::default();
        let xi0 = bent_xi();
        let sp1 = offset_setpoint(
            &chain,
            &xi0,
            Vector3::new(0.3, -0.2, 0.15),
            Vector3::new(0.0, 0.1, 0.2),
        );
        // A second set-point step at t = 20 s: the velocity references must
        // still be continuous.
        let sp2 = offset_setpoint(
            &chain,
            &xi0,
            Vector3::new(0.1, 0.2, 0.0),
            Vector3::new(0.1, 0.0, -0.1),
        );
        let s = ReferenceSettings::default();
        let r = run(&xi0, &[(0.0, sp1), (20.0, sp2)], &s, 45.0);
        // 25 s after the last step with K = 0.5 1/s and a 0.5 s filter the
        // error has decayed by e^-11 (1e-5 of a 0.4 m step, ~ 1e-5 m, the
        // estimate): measured 8.1e-7. The bound is 10x the measurement: the
        // run is deterministic, other machines' libm rounding moves it by
        // many orders less, and a slower decay (a changed gain or filter)
        // fails.
        assert!(r.final_error < 8e-6, "final ee error {}", r.final_error);
        // The kinematic robot integrates the same zeta_d on SO(3) instead of
        // Euler angles: it agrees to the O(h) difference of two first-order
        // integrations (h = 1 ms over a 0.5 m, 0.3 rad motion), which has
        // decayed with the motion: measured 9.1e-7, bound 10x as above.
        assert!(
            r.kinematic_error < 9e-6,
            "kinematic robot ee error {}",
            r.kinematic_error
        );
        assert!(r.max_joint < s.joint_limit);
        // No step: zeta_d changes by h |zeta_d_dot| per 1 ms step, with
        // |zeta_d_dot| ~ max_speed / T_f = 0.2 (measured 1.2e-4 per step);
        // without the filter the set-point step would move zeta_d by O(0.1)
        // in one step.
        assert!(r.max_dzeta < 1e-3, "zeta_d jumped by {}", r.max_dzeta);
        // x2_d_dot continuous too: it changes by h |zeta_d_ddot| ~ h speed /
        // T_f^2 = 4e-4 per step (measured 6.7e-4); a step would be O(0.1-1).
        assert!(r.max_dx2_dot < 5e-3, "x2_d_dot jumped by {}", r.max_dx2_dot);
        assert_eq!(
            r.max_damping, 0.0,
            "the floating base keeps J W^-1 J^T regular"
        );
    }

    #[test]
    fn joint_limits_hold_when_the_task_wants_more() {
        // A heavy base pushes the task onto the joints, and the set-point is a
        // 1.5 m sideways move plus a yaw turn that the arm alone cannot reach.
        let chain = EelumeChain::default();
        let xi0 = bent_xi();
        let sp = offset_setpoint(
            &chain,
            &xi0,
            Vector3::new(-0.5, 1.5, 0.3),
            Vector3::new(0.0, 0.0, 1.0),
        );
        let s = ReferenceSettings {
            weight_base_linear: 1e3,
            weight_base_angular: 1e3,
            max_speed: 0.3,
            ..ReferenceSettings::default()
        };
        let r = run(&xi0, &[(0.0, sp)], &s, 60.0);
        assert!(
            r.max_joint < s.joint_limit,
            "joint reached {} rad",
            r.max_joint
        );
        assert!(
            r.max_joint > 0.8 * s.joint_limit,
            "the test did not push the joints ({})",
            r.max_joint
        );
        // The base takes over: the task is still achieved. Measured 1.5e-9
        // (the README's "ee error 1.5e-9" is this run); bound 10x.
        assert!(r.final_error < 1.5e-8, "final ee error {}", r.final_error);
    }

    #[test]
    fn unloading_descends_the_needed_thrust_in_the_null_space() {
        // A nearly straight body rolled 0.13 rad (the start of the seeded
        // combined offset the levelling alone lost, README "Large
        // set-points"): its restoring roll moment needs thrust that the little
        // roll authority gives dearly (load 0.78). The set-point is its own
        // end-effector pose and the bend barrier is off, so the unloading term
        // is the only one: its velocity is what it adds to the CLIK's.
        let robot = Robot::new(&aiauv_dynamics::Params::default()).unwrap();
        let mut xi0 = Vec14::zeros();
        xi0[3] = 0.13;
        xi0.fixed_rows_mut::<8>(6)
            .copy_from_slice(&[0.05, -0.04, 0.06, 0.03, -0.05, 0.04, 0.02, -0.03]);
        let sp = robot.end_effector_pose(&config_from_xi(&xi0));
        let f_max = 50.0;
        let damping = AllocationSettings::default().damping_max;
        let hold = |xi: &Vec14| robot.hold_thrust(&config_from_xi(xi), damping).unwrap();
        let h0 = hold(&xi0).cost(f_max);
        assert!(hold(&xi0).load(f_max) > LEVEL_LOAD_ON + 0.2);
        let plain = ReferenceSettings {
            bend_gain: 0.0,
            ..ReferenceSettings::default()
        };
        let unloading = ReferenceSettings {
            unload_gain: 2.0,
            ..plain
        };
        let (unloading, plain) = (cfg(unloading), cfg(plain));
        assert!(unloading.terms.unload.is_some() && plain.terms.unload.is_none());
        let term = |load: f64| {
            let (with, _) = ReferenceState::new(&xi0).clik_velocity(&robot, &sp, &unloading, load);
            let (without, _) = ReferenceState::new(&xi0).clik_velocity(&robot, &sp, &plain, load);
            with - without
        };
        let dz = term(1.0);
        // Limited in norm before the projection (the needed thrust is steep
        // near the straight body: dH/dq_5 = -63 per rad); 0.35 after it.
        assert!(
            dz.norm() > 0.1 && dz.norm() <= UNLOAD_RATE_MAX,
            "{}",
            dz.norm()
        );
        // A descent direction of H along xi_dot = J(eta2) zeta (measured
        // dH/ds = -18.7 per unit of s; forward difference of 1e-6 in s, the
        // truncation error O(1e-5) relative)...
        let xi_rate = apply_j(&xi0.fixed_rows::<3>(3).into_owned(), &dz);
        let rate = (hold(&(xi0 + xi_rate * 1e-6)).cost(f_max) - h0) / 1e-6;
        assert!(rate < -10.0, "dH/ds = {rate}");
        // ...in the task's null space: the end effector's twist is zero to
        // rounding (J_ee entries O(1 m)).
        let twist = robot.end_effector_jacobian(&xi0.fixed_rows::<8>(6).into_owned()) * dz;
        assert!(twist.amax() < 1e-12, "ee twist {}", twist.amax());
        // Off below the load band: the term adds exactly nothing.
        assert_eq!(term(LEVEL_LOAD_ON).amax(), 0.0);
        // And off where the shape is not why the thrusters are loaded: the
        // scenario's bent start needs 15 N to hold and 19 N per N.m of roll
        // (load 0.38), whatever the last output's load.
        let bent = Vec14::from_row_slice(&aiauv_dynamics::scenario::XI0);
        assert!(hold(&bent).load(f_max) < LEVEL_LOAD_ON);
        let sp_bent = robot.end_effector_pose(&config_from_xi(&bent));
        let (a, _) = ReferenceState::new(&bent).clik_velocity(&robot, &sp_bent, &unloading, 1.0);
        let (b, _) = ReferenceState::new(&bent).clik_velocity(&robot, &sp_bent, &plain, 1.0);
        assert_eq!(a, b);
    }

    #[test]
    fn levelling_lowers_the_potential_and_keeps_the_end_effector() {
        // A bent, tilted shape where the thrusters must hold 1.2 N.m of
        // restoring roll moment; the set-point is its own end-effector pose,
        // so without levelling the reference stays put. With it, the
        // potential (the dynamics library's potential_energy, not the
        // restoring force the term uses) falls and the end effector stays.
        let robot = Robot::new(&aiauv_dynamics::Params::default()).unwrap();
        let mut xi0 = bent_xi();
        xi0.fixed_rows_mut::<3>(3)
            .copy_from(&Vector3::new(-0.025, -0.018, -0.012));
        xi0.fixed_rows_mut::<8>(6)
            .copy_from_slice(&[0.233, -0.426, 0.505, 0.421, -0.297, -0.237, 0.516, 0.438]);
        let sp = robot.end_effector_pose(&config_from_xi(&xi0));
        let p = robot.params();
        let righting = robot.total_mass() * p.gravity * p.cg_below_cb;
        let s = ReferenceConfig::new(
            ReferenceSettings {
                level_gain: 4.0,
                ..ReferenceSettings::default()
            },
            righting,
            &AllocationSettings::default(),
        );
        let v0 = robot.potential_energy(&config_from_xi(&xi0));
        let mut still = ReferenceState::new(&xi0);
        let mut levelled = ReferenceState::new(&xi0);
        for _ in 0..2000 {
            // Load 0: the levelling's weight is 0; load 1: its full gain.
            still.advance(&robot, &sp, &s, 0.0, 1e-3).unwrap();
            levelled.advance(&robot, &sp, &s, 1.0, 1e-3).unwrap();
        }
        assert!((still.xi_d - xi0).amax() < 1e-12);
        let v = robot.potential_energy(&levelled.config());
        let moved = (levelled.xi_d - xi0).fixed_rows::<8>(6).amax();
        assert!(v < v0 - 0.05, "V {v0} -> {v} J");
        assert!(moved > 0.01, "joints moved {moved} rad");
        // The end effector strays while the body moves (the zeta_d filter
        // lags the projection; measured 4.1e-3 m, rad), then, levelling off,
        // returns at the CLIK's rate exp(-K t), K = 0.5 /s: after 5 s at
        // most 4.1e-3 e^-2.5 = 3.4e-4 (measured 1.9e-4).
        let e = pose_error(&robot.end_effector_pose(&levelled.config()), &sp);
        assert!(e.amax() < 5e-3, "ee strayed {}", e.amax());
        let shape = levelled.xi_d;
        for _ in 0..5000 {
            levelled.advance(&robot, &sp, &s, 0.0, 1e-3).unwrap();
        }
        let e = pose_error(&robot.end_effector_pose(&levelled.config()), &sp);
        assert!(e.amax() < 3.4e-4, "ee error {} after 5 s", e.amax());
        assert!(robot.potential_energy(&levelled.config()) < v0 - 0.05);
        let levelled = shape;
        // The base restoring moments the thrusters hold fall: roll, their
        // weak axis, -1.18 -> -0.96 N.m in these 2 s, pitch -2.49 -> -2.30.
        let g = |xi: &Vec14| robot.restoring_force(&config_from_xi(xi));
        let (m0, m) = (g(&xi0), g(&levelled));
        assert!(
            m[3].abs() < 0.85 * m0[3].abs(),
            "roll {} -> {}",
            m0[3],
            m[3]
        );
        assert!(m[4].abs() < m0[4].abs(), "pitch {} -> {}", m0[4], m[4]);
    }

    #[test]
    fn the_levelling_weight_is_a_smooth_step_of_the_load() {
        assert_eq!(level_weight(0.0), 0.0);
        assert_eq!(level_weight(LEVEL_LOAD_ON), 0.0);
        assert_eq!(level_weight(LEVEL_LOAD_FULL), 1.0);
        assert_eq!(level_weight(1.0), 1.0);
        let mid = 0.5 * (LEVEL_LOAD_ON + LEVEL_LOAD_FULL);
        assert!((level_weight(mid) - 0.5).abs() < 1e-12);
        let mut last = 0.0;
        for k in 0..=1000 {
            let w = level_weight(k as f64 * 1e-3);
            assert!(w >= last && w - last < 5e-3, "load {}", k as f64 * 1e-3);
            last = w;
        }
    }

    #[test]
    fn arm_only_singularity_is_damped() {
        // Straight robot, base practically frozen: the joints alone cannot
        // move the head tip along x or roll it, J W^-1 J^T is singular.
        let chain = EelumeChain::default();
        let xi0 = Vec14::zeros();
        let sp = offset_setpoint(
            &chain,
            &xi0,
            Vector3::new(0.2, 0.0, 0.0),
            Vector3::new(0.2, 0.0, 0.0),
        );
        let s = ReferenceSettings {
            weight_base_linear: 1e12,
            weight_base_angular: 1e12,
            ..ReferenceSettings::default()
        };
        let mut r = ReferenceState::new(&xi0);
        let (zeta, st) = r.clik_velocity(&chain, &sp, &cfg(s), 0.0);
        assert!(st.s2_min < 1e-9, "s2_min = {}", st.s2_min);
        assert!(st.damping > 0.9 * s.damping_max);
        assert!(zeta.iter().all(|x| x.is_finite()));
        // Damped least squares: the velocity stays bounded (|J^T e| / mu^2).
        assert!(zeta.amax() < 10.0, "{}", zeta.amax());
    }

    #[test]
    fn pose_read_off_the_jacobian_is_the_forward_kinematics() {
        // Against the dynamics library's own forward kinematics (what the
        // Robot override replaces) and the independent chain of the tests.
        let robot = Robot::new(&aiauv_dynamics::Params::default()).unwrap();
        let chain = EelumeChain::default();
        let mut xi = bent_xi();
        xi[3] = -0.4;
        xi[4] = 0.6;
        for k in 0..6 {
            xi[5] = 0.3 + 0.9 * k as f64;
            xi[6 + k] = -0.8 + 0.3 * k as f64;
            let c = config_from_xi(&xi);
            let reference = robot.end_effector_pose(&c);
            let (pose, j) = robot.ee_pose_and_jacobian(&c);
            assert_eq!(j, robot.end_effector_jacobian(&c.q));
            // Positions O(5 m), rotations O(1): rounding of two different
            // products of eight joint transforms.
            let dp = (pose.translation.vector - reference.translation.vector).amax();
            let dr = pose.rotation.angle_to(&reference.rotation);
            assert!(dp < 1e-13 && dr < 1e-13, "dp {dp:e}, dr {dr:e}");
            // The chain's Jacobian is by central differences (h = 1e-6:
            // rounding eps / h ~ 1e-10 per entry); a sign or transpose slip
            // in the relation would be O(1).
            let from_chain = ee_pose_from_jacobian(&c, &chain.ee_jacobian(&c.q));
            let fk = chain.fk(&c);
            assert!((from_chain.translation.vector - fk.translation.vector).amax() < 1e-8);
            assert!(from_chain.rotation.angle_to(&fk.rotation) < 1e-8);
        }
    }

    #[test]
    fn barrier_gradient_shape() {
        let s = ReferenceSettings::default();
        assert_eq!(s.barrier_gradient(0.0), 0.0);
        assert_eq!(s.barrier_gradient(0.69 * s.joint_limit), 0.0);
        assert!(s.barrier_gradient(0.9 * s.joint_limit) > 0.0);
        assert!(s.barrier_gradient(-0.9 * s.joint_limit) < 0.0);
        assert!(s.barrier_gradient(0.999 * s.joint_limit) > 100.0);
        assert!(s.barrier_gradient(1.2 * s.joint_limit).is_finite());
    }

    #[test]
    fn pose_error_is_zero_at_the_setpoint_and_first_order_elsewhere() {
        let p = Isometry3::from_parts(
            Translation3::new(1.0, 2.0, 3.0),
            UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
        );
        assert!(pose_error(&p, &p).amax() < 1e-15);
        let small = Vector3::new(1e-4, -2e-4, 3e-4);
        let q = Isometry3::from_parts(
            p.translation,
            p.rotation * UnitQuaternion::from_scaled_axis(small),
        );
        let e = pose_error(&p, &q);
        // 2 vec(q) = theta axis (1 - theta^2/24): relative 6e-9 at 3.7e-4 rad,
        // i.e. 2e-12 absolute.
        assert!((e.fixed_rows::<3>(3) - small).amax() < 1e-11);
    }
}
