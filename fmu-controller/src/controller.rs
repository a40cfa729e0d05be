//! The complete control chain of one communication step, without FFI:
//! reference (CLIK) -> sliding-mode observer (10)-(11) -> sliding variable
//! (15) -> adaptive super-twisting (16)-(19) -> control law (21) ->
//! allocation onto thrusters and joint motors.
//!
//! Discrete implementation (controller.md, "Discrete implementation"): the
//! measurement xi is sampled at the start of the step and held; the observer
//! is integrated over the step in `observer_substeps` forward-Euler sub-steps
//! with the generalized force that was applied over it (the previous output,
//! as realised by the allocation); the reference is advanced over the step;
//! then sigma_hat, u_sta and tau are evaluated at the end of the step and
//! held by the master over the next one. The outputs depend on the inputs
//! only through this state, so there is no direct feed-through and Jacobi
//! and Gauss-Seidel masters see the same controller.

use crate::allocation::{Allocation, AllocationSettings, AllocationStatus, Allocator};
use crate::control_law::{commanded_acceleration, generalized_force_with};
use crate::linalg::CholeskyFactor;
use crate::observer::{ObserverGains, SlidingModeObserver};
use crate::reference::{ReferenceSettings, ReferenceState, ReferenceStatus, config_from_xi};
use crate::sta::{AdaptiveSuperTwisting, StaGains};
use crate::transforms::VelocityTransform;
use crate::types::{Joints, N_DOF, Thrusts, Vec14};
use aiauv_dynamics::{Params, Robot};
use nalgebra::{Isometry3, Vector6};

/// How the observer and the super-twisting algorithm are discretised over a
/// communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Discretization {
    /// Forward Euler (controller.md's baseline; chatters by O(k3 h) in x3_hat).
    Explicit,
    /// Implicit Euler with set-valued sgn (no numerical chattering).
    Implicit,
}

/// Every setting of the controller.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSettings {
    /// Discretisation of (10) and (16).
    pub discretization: Discretization,
    /// Communication steps between an output and the step over which the
    /// plant applies it: 0 for a Gauss-Seidel master that steps the
    /// controller first (the plant applies the output over the next step),
    /// 1 for a Jacobi master (the plant applies the output one step later).
    /// The observer must be fed the force the plant actually applied.
    pub output_delay_steps: usize,
    /// Observer gain L of k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (paper: 6).
    pub observer_l: Vec14,
    /// Forward-Euler sub-steps of the observer per communication step.
    pub observer_substeps: usize,
    pub sta: StaGains<N_DOF>,
    /// Initial adaptive gain alpha (not given by the paper).
    pub alpha0: Vec14,
    pub reference: ReferenceSettings,
    pub allocation: AllocationSettings,
    /// The controller's own model (defaults = the plant's nominal values).
    pub params: Params,
}

/// The paper's gains (Section 4.2).
pub fn paper_sta_gains() -> StaGains<N_DOF> {
    let mut lambda = Vec14::repeat(5.0);
    lambda.fixed_rows_mut::<6>(0).fill(0.1);
    StaGains {
        epsilon: Vec14::repeat(1e-4),
        lambda,
        gamma1: Vec14::repeat(1.0),
        omega1: Vec14::repeat(8.0),
        alpha_m: Vec14::repeat(0.005),
    }
}

/// Default initial alpha: chosen (the paper gives none) so that the
/// |sigma|^(1/2) term already dominates the O(alpha_m) boundary layer at the
/// start; adaptation then raises it where needed.
pub const ALPHA0_DEFAULT: f64 = 1.0;

/// Default observer sub-steps per communication step (see README: step study).
pub const OBSERVER_SUBSTEPS_DEFAULT: usize = 1;

impl Default for ControllerSettings {
    fn default() -> Self {
        let params = Params::default();
        Self {
            discretization: Discretization::Implicit,
            output_delay_steps: 0,
            observer_l: Vec14::repeat(6.0),
            observer_substeps: OBSERVER_SUBSTEPS_DEFAULT,
            sta: paper_sta_gains(),
            alpha0: Vec14::repeat(ALPHA0_DEFAULT),
            reference: ReferenceSettings::default(),
            allocation: AllocationSettings {
                thrust_max: params.thrust_max,
                ..AllocationSettings::default()
            },
            params,
        }
    }
}

impl ControllerSettings {
    /// Names the first invalid setting.
    pub fn validate(&self) -> Result<(), String> {
        let vectors: [(&str, &Vec14, bool); 7] = [
            ("L", &self.observer_l, true),
            ("epsilon", &self.sta.epsilon, false),
            ("lambda", &self.sta.lambda, false),
            ("gamma1", &self.sta.gamma1, false),
            ("omega1", &self.sta.omega1, false),
            ("alpha_m", &self.sta.alpha_m, false),
            ("alpha0", &self.alpha0, false),
        ];
        for (name, v, strictly) in vectors {
            for (i, &x) in v.iter().enumerate() {
                let ok = x.is_finite() && if strictly { x > 0.0 } else { x >= 0.0 };
                if !ok {
                    let want = if strictly { "> 0" } else { ">= 0" };
                    return Err(format!(
                        "{name}[{}] = {x}, expected a finite value {want}",
                        i + 1
                    ));
                }
            }
        }
        if self.output_delay_steps > 1 {
            return Err(format!(
                "output_delay_steps = {}, expected 0 or 1",
                self.output_delay_steps
            ));
        }
        if self.observer_substeps == 0 || self.observer_substeps > 10_000 {
            return Err(format!(
                "observer_substeps = {}, expected an integer in 1..=10000",
                self.observer_substeps
            ));
        }
        self.reference.validate()?;
        let a = &self.allocation;
        for (n, x) in [
            ("alloc_singular_threshold", a.singular_threshold),
            ("alloc_damping_max", a.damping_max),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("{n} = {x}, expected a finite value >= 0"));
            }
        }
        if !(a.thrust_max.is_finite() && a.thrust_max > 0.0) {
            return Err(format!(
                "thrust_max = {}, expected a finite value > 0",
                a.thrust_max
            ));
        }
        Ok(())
    }
}

/// Why a step failed. The controller's state is unchanged by a failed step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// A measurement or set-point is NaN or infinite.
    NonFinite {
        what: &'static str,
        index: usize,
        value: f64,
    },
    /// theta at +-90 deg: J(eta2) of eq (5) is singular (Remark 1).
    EulerSingularity { what: &'static str, theta: f64 },
    /// The controller's M(q) is not positive definite (wrong model parameters).
    MassMatrix,
    /// Something non-finite appeared inside the controller (never expected
    /// with finite inputs; reported rather than emitted as a force).
    Internal(&'static str),
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::NonFinite { what, index, value } => {
                write!(
                    f,
                    "{what}[{}] is {value}, expected a finite number",
                    index + 1
                )
            }
            StepError::EulerSingularity { what, theta } => write!(
                f,
                "{what} pitch theta = {theta} rad is at the Euler-angle singularity (|theta| = 90 deg): \
                 J(eta2) of eq (5) cannot be inverted (paper, Remark 1)"
            ),
            StepError::MassMatrix => {
                write!(
                    f,
                    "the controller's M(q) is not positive definite: check its model parameters"
                )
            }
            StepError::Internal(what) => write!(f, "internal value {what} became non-finite"),
        }
    }
}

/// Everything the controller integrates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerState {
    pub observer: SlidingModeObserver<N_DOF>,
    pub sta: AdaptiveSuperTwisting<N_DOF>,
    pub reference: ReferenceState,
    pub allocator: Allocator,
    /// Generalized force realised by the last allocation, fed to the
    /// observer over the next step when `output_delay_steps` = 0.
    pub tau_applied: Vec14,
    /// The one before (what a Jacobi master's plant applies).
    pub tau_applied_previous: Vec14,
}

/// Outputs and diagnostics of a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerOutput {
    pub tau_thr: Thrusts,
    pub tau_q: Joints,
    /// Generalized force demanded by eq (21).
    pub tau: Vec14,
    pub sigma: Vec14,
    pub reference_status: ReferenceStatus,
    pub allocation_status: AllocationStatus,
}

impl ControllerOutput {
    /// Before the first measurement: zero forces.
    pub fn zero() -> Self {
        Self {
            tau_thr: Thrusts::zeros(),
            tau_q: Joints::zeros(),
            tau: Vec14::zeros(),
            sigma: Vec14::zeros(),
            reference_status: ReferenceStatus::default(),
            allocation_status: AllocationStatus::default(),
        }
    }
}

/// The controller: settings, its model, and its state once started.
#[derive(Clone, Debug)]
pub struct Controller {
    pub settings: ControllerSettings,
    robot: Robot,
    gains: ObserverGains<N_DOF>,
    state: Option<ControllerState>,
    output: ControllerOutput,
}

fn check_finite(what: &'static str, v: &[f64]) -> Result<(), StepError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(StepError::NonFinite {
            what,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

impl Controller {
    pub fn new(settings: ControllerSettings) -> Result<Self, String> {
        settings.validate()?;
        let robot = Robot::new(&settings.params).map_err(|e| format!("controller model: {e}"))?;
        let gains = ObserverGains::from_l(&settings.observer_l);
        Ok(Self {
            settings,
            robot,
            gains,
            state: None,
            output: ControllerOutput::zero(),
        })
    }

    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    pub fn state(&self) -> Option<&ControllerState> {
        self.state.as_ref()
    }

    pub fn set_state(&mut self, state: Option<ControllerState>, output: ControllerOutput) {
        self.state = state;
        self.output = output;
    }

    pub fn output(&self) -> &ControllerOutput {
        &self.output
    }

    /// End-effector pose error of the measured configuration towards the
    /// set-point, in NED: [p_sp - p_ee; rotation vector of R_sp R_ee^T].
    pub fn ee_error(&self, xi: &Vec14, setpoint: &Isometry3<f64>) -> Vector6<f64> {
        let ee = self.robot.end_effector_pose(&config_from_xi(xi));
        let dp = setpoint.translation.vector - ee.translation.vector;
        let dr = (setpoint.rotation * ee.rotation.inverse()).scaled_axis();
        Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
    }

    /// One communication step of length `h` with the measurement `xi` and
    /// the end-effector set-point. The first call starts the observer and
    /// the reference at `xi`. On error nothing changes.
    pub fn step(
        &mut self,
        xi: &Vec14,
        setpoint: &Isometry3<f64>,
        h: f64,
    ) -> Result<&ControllerOutput, StepError> {
        check_finite("xi", xi.as_slice())?;
        check_finite(
            "ee_setpoint_position",
            setpoint.translation.vector.as_slice(),
        )?;
        check_finite(
            "ee_setpoint_orientation",
            setpoint.rotation.coords.as_slice(),
        )?;
        let eta2 = xi.fixed_rows::<3>(3).into_owned();
        // J(eta2) of the measurement, evaluated once for the step's three
        // products with it.
        let j = VelocityTransform::new(&eta2);
        if !j.regular() {
            return Err(StepError::EulerSingularity {
                what: "measured",
                theta: eta2[1],
            });
        }
        let mut st = self.state.unwrap_or_else(|| ControllerState {
            observer: SlidingModeObserver::new(xi),
            sta: AdaptiveSuperTwisting::new(&self.settings.alpha0),
            reference: ReferenceState::new(xi),
            allocator: Allocator::default(),
            tau_applied: Vec14::zeros(),
            tau_applied_previous: Vec14::zeros(),
        });
        let s = &self.settings;
        let q: Joints = xi.fixed_rows::<8>(6).into_owned();

        // M(q) at the measured shape, held over the step; its Cholesky factor
        // serves the observer's J M^-1 tau.
        let m = self.robot.mass_matrix(&q);
        let chol = CholeskyFactor::new(&m).ok_or(StepError::MassMatrix)?;
        let applied = if s.output_delay_steps == 0 {
            st.tau_applied
        } else {
            st.tau_applied_previous
        };
        let known_accel = j.apply(&chol.solve(&applied));

        // Observer (10)-(11) over the step, measurement held. The implicit
        // step solves for the end-of-step error, so it also gives the
        // injections (11) the control law needs at the end of the step.
        let n = s.observer_substeps;
        let dt = h / n as f64;
        let mut z_end = None;
        for _ in 0..n {
            match s.discretization {
                Discretization::Explicit => st.observer.step(xi, &known_accel, &self.gains, dt),
                Discretization::Implicit => {
                    z_end = Some(st.observer.step_implicit_injections(
                        xi,
                        &known_accel,
                        &self.gains,
                        dt,
                    ))
                }
            }
        }

        // Reference over the step.
        let reference_status = st
            .reference
            .advance(&self.robot, setpoint, &s.reference, h)
            .map_err(|_| StepError::EulerSingularity {
                what: "reference",
                theta: st.reference.xi_d[4],
            })?;
        let r = st.reference.signals();

        // Sliding variable (15), STA (16)-(19), control law (21).
        let z = z_end.unwrap_or_else(|| st.observer.injections(xi, &self.gains));
        let sigma = (st.observer.x1_hat - r.x1_d) + (st.observer.x2_hat - r.x2_d);
        let sta_before = st.sta;
        let u_sta = match s.discretization {
            Discretization::Explicit => st.sta.step(&sigma, &s.sta, h),
            Discretization::Implicit => st.sta.step_implicit(&sigma, &s.sta, h),
        };
        let w = commanded_acceleration(
            &st.observer.x2_hat,
            &st.observer.x3_hat,
            &z.z1,
            &z.z2,
            &r.x1_d_dot,
            &r.x2_d_dot,
            &u_sta,
        );
        let tau = generalized_force_with(&m, &j, &w);
        check_finite("tau", tau.as_slice()).map_err(|_| StepError::Internal("tau"))?;

        // Allocation.
        let t = self.robot.thruster_matrix(&q);
        let Allocation {
            tau_thr,
            tau_q,
            tau_realised,
            status,
        } = st.allocator.allocate(&t, &tau, &s.allocation);
        check_finite("tau_thr", tau_thr.as_slice()).map_err(|_| StepError::Internal("tau_thr"))?;
        check_finite("tau_q", tau_q.as_slice()).map_err(|_| StepError::Internal("tau_q"))?;
        st.tau_applied_previous = st.tau_applied;
        st.tau_applied = tau_realised;
        if status.saturated {
            // Anti-windup. What sigma_hat will feel is u_sta plus the
            // acceleration deficit J M^-1 (tau_realised - tau) (the observer is
            // fed the realised force). Back-calculation: v takes the deficit,
            // so the integrator holds the achievable value instead of winding
            // up, and alpha does not adapt on a step the actuators could not
            // follow (its growth would be a response to saturation, not to
            // the disturbance it is meant to dominate).
            let deficit = j.apply(&chol.solve(&(tau_realised - tau)));
            st.sta.v += deficit;
            st.sta.alpha = sta_before.alpha;
        }

        self.state = Some(st);
        self.output = ControllerOutput {
            tau_thr,
            tau_q,
            tau,
            sigma,
            reference_status,
            allocation_status: status,
        };
        Ok(&self.output)
    }
}
