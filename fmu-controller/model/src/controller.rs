//! The control chain of one communication step, without FFI. The step is a
//! fixed pipeline of stages, each in its own module and configured once, at
//! [`Controller::new`], from the [`ControllerSettings`]:
//!
//! 1. conditioning ([`crate::conditioning`]): the measurement gate, the
//!    measured forces (unconnected or implausible ones dropped), the output
//!    delay of the master's ordering;
//! 2. health ([`crate::health`]): each thruster's effectiveness from the
//!    measured thrust;
//! 3. observer ([`crate::observer`]): the sliding-mode observer (10)-(11)
//!    over the step with the measurement held and the force the plant applied
//!    over it (measured, or the controller's own output as realised by the
//!    allocation), implicit by default;
//! 4. reference ([`crate::reference`]): the CLIK advanced over the step;
//! 5. law ([`crate::control_law`]): sigma (15) at the end of the step (one
//!    step ahead by (22) when the master applies the output a step later),
//!    u_sta of the super-twisting algorithm (16)-(19) or the PD baseline, the
//!    control law (21);
//! 6. allocation ([`crate::allocation`]): tau onto the thrusters and the
//!    joint motors, leaving out a failed thruster, with the joint torques for
//!    the thrust a lagging thruster will apply ([`crate::lag`]);
//! 7. commit: the anti-windup of the law on a clipped step, the new state and
//!    the output, which the master holds over the next step.
//!
//! The outputs depend on the inputs only through this state, so there is no
//! direct feed-through, and Jacobi and Gauss-Seidel masters see the same
//! controller.

use crate::allocation::{Allocation, AllocationStatus, Allocator, joint_torques_for_thrust};
use crate::conditioning::{ConditionedForces, DelayMode, Gate, condition_forces, stack};
use crate::control_law::{
    Law, Quickening, TrackingError, commanded_acceleration, generalized_force_with,
};
use crate::health::ThrusterHealth;
use crate::lag::ThrusterLag;
use crate::linalg::CholeskyFactor;
use crate::observer::{
    Actuators, Innovation, InnovationSchedule, ObserverStage, SlidingModeObserver, XI_GROUPS,
};
use crate::reference::{
    ReferenceConfig, ReferenceSignals, ReferenceState, ReferenceStatus, config_from_xi,
};
use crate::sta::AdaptiveSuperTwisting;
use crate::types::{Joints, Mat14, Mat14x7, N_DOF, N_THRUSTERS, Thrusts, Vec14};
use aiauv_dynamics::kinematics::VelocityTransform;
use aiauv_dynamics::{Robot, State};
use nalgebra::{Isometry3, Vector3, Vector6};
use std::ops::AddAssign;

pub use crate::conditioning::{
    ImplausibleForce, MEASURED_FORCE_PLAUSIBLE, MeasuredForces, MeasurementStatus, Vec15,
    detect_delay, detect_delay_joints, implausible_measured_force, measured_forces_unconnected,
};
pub use crate::config::*;
pub use crate::observer::observer_band;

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
            StepError::EulerSingularity { what, theta } => {
                // Named as the FMI variable it is (or is the estimate of).
                let name = if *what == "reference" {
                    "xi_d[5]"
                } else {
                    "xi[5]"
                };
                write!(
                    f,
                    "{what} pitch theta ({name}) = {theta} rad is at the Euler-angle singularity \
                     (|theta| = 90 deg): J(eta2) of eq (5) cannot be inverted (paper, Remark 1)"
                )
            }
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
    /// Consecutive samples the measurement gate has replaced.
    pub gated: usize,
    /// The last two outputs [tau_thr; tau_q] as sent, newest first, to
    /// recognise which one the measured forces echo.
    pub sent: [Vec15; 2],
    /// Output delay in use (configured, or the last one detected).
    pub delay: usize,
    /// u_sta of the last output (the one on its way to the plant when the
    /// delay is 1).
    pub u_sta_sent: Vec14,
    /// Each thruster's estimated effectiveness ([`crate::health`]).
    pub health: ThrusterHealth,
    /// The innovation's mean and spread of the observer's schedule
    /// ([`crate::observer::InnovationSchedule`]; zeros without one).
    pub innovation: Innovation<14>,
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
    /// What the measurement gate did on this step.
    pub measurement: MeasurementStatus,
    /// The measured forces looked unconnected on this step
    /// ([`measured_forces_unconnected`]): the observer was fed the
    /// controller's own output, with the configured delay (0 when detected).
    pub measured_forces_unconnected: bool,
    /// The first implausible measured force of this step
    /// ([`implausible_measured_force`]); when there is one, the observer was
    /// fed the controller's own output, with the delay in use, and the
    /// health fit skipped the step.
    pub measured_forces_implausible: Option<ImplausibleForce>,
    /// Thrusters found failed on this step ([`crate::health`]).
    pub thrusters_found_failed: [bool; N_THRUSTERS],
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
            measurement: MeasurementStatus::Accepted,
            measured_forces_unconnected: false,
            measured_forces_implausible: None,
            thrusters_found_failed: [false; N_THRUSTERS],
        }
    }
}

/// The stages' configuration, built once from the settings.
#[derive(Clone, Debug)]
struct Stages {
    gate: Option<Gate>,
    delay: DelayMode,
    force_source: ForceSource,
    lag: Option<ThrusterLag>,
    fault_detection: bool,
    observer: ObserverStage<N_DOF>,
    /// [`ControllerSettings::observer_model`].
    model_terms: bool,
    reference: ReferenceConfig,
    law: Law,
}

impl Stages {
    fn new(s: &ControllerSettings, robot: &Robot) -> Self {
        let righting = robot.total_mass() * s.params.gravity * s.params.cg_below_cb;
        Self {
            gate: Gate::of(s),
            delay: DelayMode::of(s),
            force_source: s.force_source,
            lag: ThrusterLag::of(s.thruster_time_constant),
            fault_detection: s.thruster_fault_detection,
            observer: ObserverStage::new(&s.observer_l, &s.observer_bandwidth, s.discretization)
                .with_schedule(
                    s.observer_innovation_threshold
                        .iter()
                        .chain(s.observer_noise_design.iter())
                        .any(|&x| x > 0.0)
                        .then_some(InnovationSchedule {
                            threshold: s.observer_innovation_threshold,
                            gain_max: s.observer_gain_max,
                            time: s.observer_innovation_time,
                            noise_design: s.observer_noise_design,
                            groups: &XI_GROUPS,
                        }),
                ),
            model_terms: s.observer_model,
            reference: ReferenceConfig::new(s.reference, righting, &s.allocation),
            law: Law::of(s),
        }
    }
}

/// What the observer stage gives the law: the injections z1, z2 at the end
/// of the step, the estimate of the lumped F of (12) the law (21) cancels
/// (x3_hat, or with the model's terms their acceleration plus x3_hat, the
/// part the model does not know), and what may quicken the STA.
struct ObserverOut {
    z: (Vec14, Vec14),
    f_hat: Vec14,
    quick: Quickening,
}

/// What the law stage asks for.
struct Demand {
    /// sigma (15) the law acted on.
    sigma: Vec14,
    /// The bracket of (21), for the joints.
    w: Vec14,
    /// The acceleration the generalized force is computed for
    /// ([`Law::thrust_demand`]).
    thrust_demand: Vec14,
}

/// The controller's model at the step's measurement: J(eta2), M(q) and its
/// Cholesky factor (held over the step), T(q).
struct ModelAt {
    j: VelocityTransform,
    m: Mat14,
    chol: CholeskyFactor<N_DOF>,
    t: Mat14x7,
}

/// The controller: settings, its model, the stages' configuration, and its
/// state once started.
#[derive(Clone, Debug)]
pub struct Controller {
    settings: ControllerSettings,
    robot: Robot,
    stages: Stages,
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

fn check_inputs(
    xi: &Vec14,
    setpoint: &Isometry3<f64>,
    measured: Option<&MeasuredForces>,
) -> Result<(), StepError> {
    check_finite("xi", xi.as_slice())?;
    check_finite(
        "ee_setpoint_position",
        setpoint.translation.vector.as_slice(),
    )?;
    check_finite(
        "ee_setpoint_orientation",
        setpoint.rotation.coords.as_slice(),
    )?;
    if let Some(f) = measured {
        check_finite("thrust_measured", f.thrust.as_slice())?;
        check_finite("tau_q_measured", f.tau_q.as_slice())?;
    }
    Ok(())
}

impl Controller {
    pub fn new(settings: ControllerSettings) -> Result<Self, String> {
        settings.validate()?;
        let robot = Robot::new(&settings.params).map_err(|e| format!("controller model: {e}"))?;
        Ok(Self {
            stages: Stages::new(&settings, &robot),
            settings,
            robot,
            state: None,
            output: ControllerOutput::zero(),
        })
    }

    /// New settings for a running controller: the stages are built anew,
    /// the state (observer, reference, STA, health) is kept.
    pub fn reconfigure(&mut self, settings: ControllerSettings) -> Result<(), String> {
        let fresh = Controller::new(settings)?;
        *self = Controller {
            state: self.state,
            output: self.output,
            ..fresh
        };
        Ok(())
    }

    pub fn settings(&self) -> &ControllerSettings {
        &self.settings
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

    /// The state at the first measurement `xi`: the observer at `xi`, at
    /// rest, and (with `observer_start_from_model`) x3_hat at the
    /// acceleration the controller's model gives at rest in that shape,
    /// -J M^-1 g(xi): gravity and buoyancy, the only part of F of eq (12)
    /// that does not vanish with the velocity.
    fn initial_state(&self, xi: &Vec14, model: &ModelAt) -> ControllerState {
        let mut observer = SlidingModeObserver::new(xi);
        // With the model's terms in the observer, g is known: x3_hat starts at 0.
        if self.settings.observer_start_from_model && !self.stages.model_terms {
            let g = self.robot.restoring_force(&config_from_xi(xi));
            observer.x3_hat = -model.j.apply(&model.chol.solve(&g));
        }
        ControllerState {
            observer,
            sta: AdaptiveSuperTwisting::new(&self.settings.alpha0),
            reference: ReferenceState::new(xi),
            allocator: Allocator::default(),
            tau_applied: Vec14::zeros(),
            tau_applied_previous: Vec14::zeros(),
            gated: 0,
            sent: [Vec15::zeros(); 2],
            delay: self.stages.delay.initial(),
            u_sta_sent: Vec14::zeros(),
            health: ThrusterHealth::default(),
            innovation: self.stages.observer.start_innovation(xi),
        }
    }

    /// Starts (or restarts) the observer and the reference at `xi`, as the
    /// first [`Self::step`] would: the FMU calls it at
    /// fmi2ExitInitializationMode with its `xi` inputs, so a master whose
    /// first doStep hands a placeholder (fmpy's `simulate_ssp` hands 0.0)
    /// meets the measurement gate instead of starting the reference there.
    pub fn start_at(&mut self, xi: &Vec14) -> Result<(), StepError> {
        check_finite("xi", xi.as_slice())?;
        let model = self.model_at(xi)?;
        self.state = Some(self.initial_state(xi, &model));
        self.output = ControllerOutput::zero();
        Ok(())
    }

    /// J(eta2), M(q), its Cholesky factor and T(q) at the configuration `xi`.
    fn model_at(&self, xi: &Vec14) -> Result<ModelAt, StepError> {
        let eta2 = xi.fixed_rows::<3>(3).into_owned();
        let j = VelocityTransform::new(&eta2);
        if !j.regular() {
            return Err(StepError::EulerSingularity {
                what: "measured",
                theta: eta2[1],
            });
        }
        let q: Joints = xi.fixed_rows::<8>(6).into_owned();
        let m = self.robot.mass_matrix(&q);
        let chol = CholeskyFactor::new(&m).ok_or(StepError::MassMatrix)?;
        let t = self.robot.thruster_matrix(&q);
        Ok(ModelAt { j, m, chol, t })
    }

    /// The sample the step uses and what the gate did (the gate needs the
    /// observer's prediction: nothing to gate before the start).
    fn gate(&self, xi: &Vec14, h: f64) -> (Vec14, MeasurementStatus) {
        match (&self.stages.gate, &self.state) {
            (Some(gate), Some(st)) => gate.apply(xi, &st.observer, st.gated, h),
            _ => (*xi, MeasurementStatus::Accepted),
        }
    }

    /// The state the step starts from: the last one, counting the gated
    /// samples, or a fresh start at the sample (the first step, or a restart
    /// after the gate; a restart is about the measurement: a failed thruster
    /// stays failed).
    fn state_for(
        &self,
        measurement: MeasurementStatus,
        xi: &Vec14,
        model: &ModelAt,
    ) -> ControllerState {
        match (self.state, measurement) {
            (Some(st), MeasurementStatus::Accepted) => ControllerState { gated: 0, ..st },
            (Some(st), MeasurementStatus::Gated { .. }) => ControllerState {
                gated: st.gated + 1,
                ..st
            },
            (None, _) => self.initial_state(xi, model),
            (Some(st), MeasurementStatus::Restarted { .. }) => ControllerState {
                health: st.health,
                ..self.initial_state(xi, model)
            },
        }
    }

    /// Health stage: each thruster's effectiveness, from the force the plant
    /// applied over the step just ended under the command it was given then.
    fn health_stage(
        &self,
        st: &mut ControllerState,
        forces: &ConditionedForces,
        h: f64,
    ) -> [bool; N_THRUSTERS] {
        match forces.measured {
            Some(f) if self.stages.fault_detection => {
                let commanded: Thrusts = st.sent[st.delay.min(1)].fixed_rows::<7>(0).into_owned();
                st.health.update(&commanded, &f.thrust, self.stages.lag, h)
            }
            _ => [false; N_THRUSTERS],
        }
    }

    /// The controller model's acceleration of x2 = J zeta at the estimate
    /// without the input: J M^-1 (-n(xi_hat, zeta_hat)) + J_dot zeta_hat,
    /// n = C zeta + D zeta + g of eq (1) in still water, zeta_hat =
    /// J^-1 x2_hat ([`ControllerSettings::observer_model`]). `model` is at
    /// x1_hat.
    fn model_acceleration(&self, observer: &SlidingModeObserver<N_DOF>, model: &ModelAt) -> Vec14 {
        let zeta = model.j.apply_inverse(&observer.x2_hat);
        let state = State {
            config: config_from_xi(&observer.x1_hat),
            zeta,
        };
        let n = self.robot.bias(&state, &Vector3::zeros());
        model.j.apply_dot(&zeta) - model.j.apply(&model.chol.solve(&n))
    }

    /// The observer's known input J M^-1 tau of (10): the generalized force
    /// the plant applied over the step just ended, measured, or the
    /// controller's own realised output of the step the delay points at.
    fn known_acceleration(
        &self,
        st: &ControllerState,
        forces: &ConditionedForces,
        model: &ModelAt,
    ) -> Vec14 {
        let applied = match forces.measured {
            Some(f) => {
                let mut tau = model.t * f.thrust;
                tau.fixed_rows_mut::<8>(6).add_assign(&f.tau_q);
                tau
            }
            None if st.delay == 0 => st.tau_applied,
            None => st.tau_applied_previous,
        };
        model.j.apply(&model.chol.solve(&applied))
    }

    /// Reference stage: the reference now (t_k), for sigma, and at the time
    /// the output will start to act, for the feed-forward x1_d_dot, x2_d_dot
    /// of (21): t_k with no delay, t_{k+1} with one step of delay (comparing
    /// the estimate at t_k with the reference at t_{k+1} in a Gauss-Seidel
    /// loop would make the plant lead its reference by one step). The
    /// reference is advanced to t_{k+1} either way; the thrust load of the
    /// last output turns its levelling and unloading on.
    fn reference_stage(
        &self,
        st: &mut ControllerState,
        setpoint: &Isometry3<f64>,
        h: f64,
    ) -> Result<(ReferenceSignals, ReferenceSignals, ReferenceStatus), StepError> {
        let r_now = st.reference.signals();
        let load = st.sent[0].fixed_rows::<7>(0).amax() / self.settings.allocation.thrust_max;
        let status = st
            .reference
            .advance(&self.robot, setpoint, &self.stages.reference, load, h)
            .map_err(|_| StepError::EulerSingularity {
                what: "reference",
                theta: st.reference.xi_d[4],
            })?;
        let r = if st.delay == 0 {
            r_now
        } else {
            st.reference.signals()
        };
        Ok((r_now, r, status))
    }

    /// Allocation stage: tau onto the thrusters and the joint motors, with
    /// T(q) diag(e) when a thruster failed (its column is its effective one:
    /// zero when dead, so the minimum-norm solution leaves it out).
    fn allocation_stage(
        &self,
        st: &mut ControllerState,
        model: &ModelAt,
        tau: &Vec14,
    ) -> Allocation {
        let limits = &self.settings.allocation;
        if st.health.all_healthy() {
            st.allocator.allocate(&model.t, tau, limits)
        } else {
            let mut t_eff = model.t;
            for k in 0..N_THRUSTERS {
                t_eff.column_mut(k).scale_mut(st.health.effectiveness[k]);
            }
            st.allocator.allocate(&t_eff, tau, limits)
        }
    }

    /// With lagging thrusters and measured forces: the thrust the plant will
    /// apply over the step this output acts in ([`ThrusterLag::mean_thrust`]
    /// of the force per newton commanded).
    fn predicted_thrust(
        st: &ControllerState,
        measured: &MeasuredForces,
        lag: &ThrusterLag,
        alloc: &Allocation,
        h: f64,
    ) -> Thrusts {
        let e = st.health.effectiveness;
        let on_its_way: Thrusts = st.sent[0].fixed_rows::<7>(0).component_mul(&e);
        let target = alloc.tau_thr.component_mul(&e);
        lag.mean_thrust(&measured.thrust, &on_its_way, &target, st.delay, h)
    }

    /// The joint torques that give the joints all of the bracket `w` of (21)
    /// under the predicted `thrust`, and whether one was clamped.
    fn lagging_joint_torques(
        &self,
        thrust: &Thrusts,
        model: &ModelAt,
        w: &Vec14,
    ) -> Result<(Joints, bool), StepError> {
        let nu_q: Joints = model.j.apply_inverse(w).fixed_rows::<8>(6).into_owned();
        joint_torques_for_thrust(
            &model.m,
            &model.t,
            &nu_q,
            thrust,
            &self.settings.allocation.tau_q_max,
        )
        .ok_or(StepError::MassMatrix)
    }

    /// Law stage: the observer's tracking error at t_k against the reference
    /// now, its sigma (15), u_sta of the law (advancing the STA), and the
    /// bracket w of (21) with the reference's feed-forward `r`.
    fn law_stage(
        &self,
        st: &mut ControllerState,
        o: &ObserverOut,
        r_now: &ReferenceSignals,
        r: &ReferenceSignals,
        h: f64,
    ) -> Demand {
        let obs = st.observer;
        let error = TrackingError {
            e1: obs.x1_hat - r_now.x1_d,
            e2: obs.x2_hat - r_now.x2_d,
            delay: st.delay,
            u_sent: st.u_sta_sent,
        };
        let sigma = error.sigma(h);
        let law = &self.stages.law;
        let u_sta = law.u(&mut st.sta, &error, &sigma, h, o.quick);
        let (z1, z2) = &o.z;
        let w = commanded_acceleration(
            &obs.x2_hat,
            &o.f_hat,
            z1,
            z2,
            &r.x1_d_dot,
            &r.x2_d_dot,
            &u_sta,
        );
        st.u_sta_sent = u_sta;
        Demand {
            sigma,
            w,
            thrust_demand: law.thrust_demand(&w, &st.sta, &u_sta),
        }
    }

    /// One communication step of length `h` with the measurement `xi` and
    /// the end-effector set-point, the observer fed the controller's own
    /// outputs ([`ForceSource::OwnOutput`] whatever the setting). The first
    /// call starts the observer and the reference at `xi` unless
    /// [`Self::start_at`] did. On error nothing changes.
    pub fn step(
        &mut self,
        xi: &Vec14,
        setpoint: &Isometry3<f64>,
        h: f64,
    ) -> Result<&ControllerOutput, StepError> {
        self.step_with(xi, setpoint, None, h)
    }

    /// The observer over the step with the measurement `xi` held
    /// ([`ObserverOut`]).
    fn observer_stage(
        &self,
        st: &mut ControllerState,
        forces: &ConditionedForces,
        model: &ModelAt,
        xi: &Vec14,
        h: f64,
    ) -> ObserverOut {
        let mut known_accel = self.known_acceleration(st, forces, model);
        let a_model = self
            .stages
            .model_terms
            .then(|| self.model_acceleration(&st.observer, model));
        if let Some(a) = &a_model {
            known_accel += a;
        }
        // The thruster health has judged this step's forces already.
        let unmodelled_lag = st.health.unmodelled_lag();
        let actuators = Actuators {
            clipped: self.output.allocation_status.saturated,
            unmodelled_lag,
        };
        let z = self.stages.observer.step(
            &mut st.observer,
            &mut st.innovation,
            xi,
            &known_accel,
            actuators,
            h,
        );
        let f_hat = match &a_model {
            Some(a) => st.observer.x3_hat + a,
            None => st.observer.x3_hat,
        };
        ObserverOut {
            z,
            f_hat,
            quick: Quickening {
                q: st.innovation.quickening.min(),
                unmodelled_lag,
            },
        }
    }

    /// [`Self::step`] with the forces the plant reports it applied over the
    /// step just ended, used by the observer when the settings say
    /// [`ForceSource::Measured`]. The stages of the module docs, in order.
    pub fn step_with(
        &mut self,
        xi: &Vec14,
        setpoint: &Isometry3<f64>,
        measured: Option<&MeasuredForces>,
        h: f64,
    ) -> Result<&ControllerOutput, StepError> {
        // 1. Conditioning.
        check_inputs(xi, setpoint, measured)?;
        let (sample, measurement) = self.gate(xi, h);
        let xi = &sample;
        // The model at the estimate with the model's terms (a filtered
        // configuration), else at the sample, as the paper (and at a start).
        let at = match (&self.state, measurement) {
            (Some(st), MeasurementStatus::Accepted | MeasurementStatus::Gated { .. })
                if self.stages.model_terms =>
            {
                st.observer.x1_hat
            }
            _ => *xi,
        };
        let model = self.model_at(&at)?;
        let mut st = self.state_for(measurement, xi, &model);
        let forces = condition_forces(
            self.stages.force_source,
            measured,
            &st.sent,
            &self.settings.allocation,
        );
        st.delay = self.stages.delay.update(&forces, &st.sent, st.delay);

        // 2. Health.
        let thrusters_found_failed = self.health_stage(&mut st, &forces, h);

        // 3. Observer over the step, the measurement held.
        let observed = self.observer_stage(&mut st, &forces, &model, xi, h);

        // 4. Reference.
        let (r_now, r, reference_status) = self.reference_stage(&mut st, setpoint, h)?;

        // 5. Law: sigma (15), u_sta, the bracket w and tau of (21).
        let alpha_before = st.sta.alpha;
        let demand = self.law_stage(&mut st, &observed, &r_now, &r, h);
        let tau = generalized_force_with(&model.m, &model.j, &demand.thrust_demand);
        check_finite("tau", tau.as_slice()).map_err(|_| StepError::Internal("tau"))?;

        // 6. Allocation.
        let alloc = self.allocation_stage(&mut st, &model, &tau);
        let (tau_q, status) = match (forces.measured, &self.stages.lag) {
            (Some(f), Some(lag)) => {
                let thrust = Self::predicted_thrust(&st, &f, lag, &alloc, h);
                let (tau_q, clamped) = self.lagging_joint_torques(&thrust, &model, &demand.w)?;
                let status = AllocationStatus {
                    joint_saturated: clamped,
                    ..alloc.status
                };
                (tau_q, status)
            }
            _ => (alloc.tau_q, alloc.status),
        };
        let tau_thr = alloc.tau_thr;
        check_finite("tau_thr", tau_thr.as_slice()).map_err(|_| StepError::Internal("tau_thr"))?;
        check_finite("tau_q", tau_q.as_slice()).map_err(|_| StepError::Internal("tau_q"))?;

        // 7. Commit. tau_realised stays the allocation's (the command
        // realised as if applied at once): the anti-windup's deficit is the
        // saturation's, and with lag the observer is fed the measured forces.
        st.tau_applied_previous = st.tau_applied;
        st.tau_applied = alloc.tau_realised;
        st.sent = [stack(&tau_thr, &tau_q), st.sent[0]];
        if status.saturated || status.joint_saturated {
            let deficit = || {
                model
                    .j
                    .apply(&model.chol.solve(&(alloc.tau_realised - tau)))
            };
            self.stages
                .law
                .on_clipped(&mut st.sta, &alpha_before, deficit, h);
        }
        self.state = Some(st);
        self.output = ControllerOutput {
            tau_thr,
            tau_q,
            tau,
            sigma: demand.sigma,
            reference_status,
            allocation_status: status,
            measurement,
            measured_forces_unconnected: forces.unconnected,
            measured_forces_implausible: forces.implausible,
            thrusters_found_failed,
        };
        Ok(&self.output)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_thruster_time_constant_needs_measured_forces_and_a_sane_value() {
        let measured = ControllerSettings {
            force_source: ForceSource::Measured,
            thruster_time_constant: 0.1,
            ..ControllerSettings::default()
        };
        assert_eq!(measured.validate(), Ok(()));
        let own = ControllerSettings {
            force_source: ForceSource::OwnOutput,
            ..measured.clone()
        };
        assert!(
            own.validate()
                .unwrap_err()
                .contains("observer_force_source = 1")
        );
        for bad in [-1e-3, 11.0, f64::NAN] {
            let s = ControllerSettings {
                thruster_time_constant: bad,
                ..measured.clone()
            };
            assert!(s.validate().unwrap_err().contains("thruster_time_constant"));
        }
    }

    #[test]
    fn bandwidths_are_checked_and_the_bad_element_named() {
        let presets = [
            ControllerSettings::default().for_noisy_measurements(),
            ControllerSettings::default().for_the_real_robot(),
        ];
        for s in &presets {
            assert_eq!(s.validate(), Ok(()));
        }
        for bad in [-1.0, BANDWIDTH_MAX * 1.5, f64::NAN, f64::INFINITY] {
            let mut s = presets[0].clone();
            s.observer_bandwidth[2] = bad;
            let e = s.validate().unwrap_err();
            assert!(e.starts_with("observer_bandwidth[3] = "), "{e}");
            let s = ControllerSettings {
                sta_bandwidth: bad,
                ..presets[1].clone()
            };
            let e = s.validate().unwrap_err();
            assert!(e.starts_with("sta_bandwidth = "), "{e}");
        }
    }

    #[test]
    fn auto_delay_needs_measured_forces() {
        let s = ControllerSettings {
            output_delay_steps: None,
            ..ControllerSettings::default()
        };
        let e = s.validate().unwrap_err();
        assert!(e.contains("observer_force_source = 1"), "{e}");
        let s = ControllerSettings {
            output_delay_steps: Some(2),
            ..ControllerSettings::default()
        };
        assert!(s.validate().unwrap_err().contains("output_delay_steps = 2"));
    }
}
