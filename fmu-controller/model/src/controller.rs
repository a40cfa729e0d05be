//! The complete control chain of one communication step, without FFI:
//! reference (CLIK) -> sliding-mode observer (10)-(11) -> sliding variable
//! (15) -> adaptive super-twisting (16)-(19) -> control law (21) ->
//! allocation onto thrusters and joint motors.
//!
//! Discrete implementation (fmu-controller/README.md, "Deviations"): the
//! measurement xi is sampled at the start of the step and held; the observer
//! is integrated over the step in `observer_substeps` forward-Euler sub-steps
//! with the generalized force that was applied over it (the previous output,
//! as realised by the allocation); the reference is advanced over the step;
//! then sigma_hat, u_sta and tau are evaluated at the end of the step and
//! held by the master over the next one. The outputs depend on the inputs
//! only through this state, so there is no direct feed-through and Jacobi
//! and Gauss-Seidel masters see the same controller.

use crate::allocation::{
    Allocation, AllocationSettings, AllocationStatus, Allocator, joint_torques_for_thrust,
};
use crate::control_law::{commanded_acceleration, generalized_force_with, pd_term};
use crate::health::ThrusterHealth;
use crate::linalg::CholeskyFactor;
use crate::observer::{ObserverGains, SlidingModeObserver};
use crate::reference::{
    Levelling, ReferenceSettings, ReferenceState, ReferenceStatus, config_from_xi, level_weight,
};
use crate::sta::{AdaptiveSuperTwisting, StaGains};
use crate::types::Mat14;
use crate::types::{Joints, N_DOF, N_THRUSTERS, Thrusts, Vec14};
use aiauv_dynamics::kinematics::VelocityTransform;
use aiauv_dynamics::{Params, Robot};
use nalgebra::{Isometry3, Vector6};
use std::ops::AddAssign;

/// How the observer and the super-twisting algorithm are discretised over a
/// communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Discretization {
    /// Forward Euler (the paper's equations sampled; chatters by O(k3 h) in x3_hat).
    Explicit,
    /// Implicit Euler with set-valued sgn (no numerical chattering).
    Implicit,
}

/// Where the observer's known input J M^-1 tau of (10) comes from: the
/// force the plant applied over the step just ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceSource {
    /// The controller's own output `output_delay_steps` steps back: right
    /// only when the delay of the master's ordering is known.
    OwnOutput,
    /// The plant's applied thruster forces and joint torques, given to
    /// [`Controller::step_with`] (`thrust_measured`, `tau_q_measured` of the
    /// FMU): right in any master ordering, and with thruster lag.
    Measured,
}

/// The law acting on the observer's tracking error, inside the bracket of
/// eq (21): everything else (reference, observer, the model terms of (21),
/// allocation, anti-windup of the thrust limit) is the same for both.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlLaw {
    /// The paper's adaptive super-twisting algorithm (16)-(19) on sigma (15).
    SuperTwisting,
    /// The baseline: a linear computed-torque PD on the same estimate,
    /// e1_ddot = -Kp e1 - Kd e1_dot ([`crate::control_law::pd_term`]).
    Pd,
}

/// What the super-twisting algorithm does on a step whose command the
/// allocation had to clip (FMU parameter `anti_windup`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AntiWindup {
    /// Nothing: alpha adapts and v integrates as if nothing was clipped.
    Off,
    /// Alpha is held and v takes the acceleration deficit
    /// J M^-1 (tau_realised - tau) (back-calculation; the default).
    BackCalculation,
    /// Alpha is held and v bleeds towards 0 at [`V_BLEED_RATE`] (the
    /// real-robot settings, README "Settings for the real robot").
    Bleed,
}

/// Rate [1/s] at which v bleeds towards 0 on a clipped step with
/// [`AntiWindup::Bleed`]: v_dot = -k v on top of (16), a time constant of
/// 67 ms. Why v may go: the observer's x3_hat is the windup-free integral
/// action (it is fed the force the plant realised, so it settles on the
/// true perturbation whatever was clipped), while v integrates sigma, which
/// a clipped command cannot bring to zero. Bled away, v hands the
/// disturbance over to x3_hat instead of pushing the demand further beyond
/// the actuators. Measured in the Rust loop (real-robot settings, currents
/// of 0.5, 0.55 and 0.6 m/s from 8 directions, both orderings, 5 set-points
/// within 1 mm of the scenario's, 240 runs of 30 s): 176 settle with v
/// left free, 213 with k = 10, 223 with k = 15; the PD baseline (no v at
/// all) settles 230, losing only 0.6 m/s across the body (90 deg), where
/// the minimum-norm allocation of the holding wrench puts 60 N on one
/// thruster.
pub const V_BLEED_RATE: f64 = 15.0;

/// Every setting of the controller.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSettings {
    /// Super-twisting (the paper's) or the PD baseline.
    pub control_law: ControlLaw,
    /// PD baseline: stiffness Kp [1/s^2] and damping Kd [1/s] per element
    /// of xi (used only with [`ControlLaw::Pd`]).
    pub pd_kp: Vec14,
    pub pd_kd: Vec14,
    /// Discretisation of (10) and (16).
    pub discretization: Discretization,
    /// Source of the applied force the observer is fed.
    pub force_source: ForceSource,
    /// Communication steps between an output and the step over which the
    /// plant applies it: `Some(0)` for a Gauss-Seidel master that steps the
    /// controller first (the plant applies the output over the same step),
    /// `Some(1)` for a Jacobi master (the plant applies it one step later);
    /// `None`: detected every step from the measured forces, which echo
    /// either the last output (0) or the one before (1) (needs
    /// [`ForceSource::Measured`]). The delay selects the force the observer
    /// is fed (without measured forces) and the reference sample the output
    /// aims at: t_k with 0, t_{k+1} with 1, when the output starts to act.
    pub output_delay_steps: Option<usize>,
    /// Start x3_hat at the controller model's acceleration at rest,
    /// -J M^-1 g(xi) (gravity and buoyancy), instead of 0. The paper gives no
    /// initial estimate; the observer's x3_hat can move only k3 = 6 L per
    /// second, so from 0 it needs ~50 ms to learn the 1.7 rad/s^2 roll
    /// acceleration the bent default shape has at rest, and the thrusters
    /// saturate meanwhile.
    pub observer_start_from_model: bool,
    /// Largest credible jump of any element of xi from the observer's
    /// one-step prediction [m or rad]; 0 switches the gate off. A sample
    /// beyond it (a master that hands 0.0 before its first exchange, a
    /// sensor spike) is replaced by the prediction.
    pub measurement_gate: f64,
    /// Consecutive samples the gate may replace; the next one restarts the
    /// observer and the reference at the measurement (the measurement was
    /// right and the controller's start was not).
    pub measurement_gate_samples: usize,
    /// Observer gain L of k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (paper: 6).
    pub observer_l: Vec14,
    /// Bandwidth omega_o [rad/s] of the observer's linear band per element
    /// of xi, for measurement noise (README, "Measurement noise"): inside
    /// |e1| < delta = L / omega_o^3 the injections (11) are linear, with the
    /// observer's poles about omega_o, and the control law (21) leaves that
    /// element's injections z1, z2 out. 0 (default): the paper's observer
    /// and law.
    pub observer_bandwidth: Vec14,
    /// Bandwidth limit omega_c [rad/s] of the super-twisting algorithm on
    /// every channel (README, "Measurement noise" and "Settings for the real
    /// robot"): near the sliding surface it becomes the PI of
    /// [`AdaptiveSuperTwisting::step_bandwidth_limited`] instead of a
    /// dead-beat step. 0 (default): the paper's STA.
    pub sta_bandwidth: f64,
    /// Forward-Euler sub-steps of the observer per communication step.
    pub observer_substeps: usize,
    pub sta: StaGains<N_DOF>,
    /// Initial adaptive gain alpha (not given by the paper).
    pub alpha0: Vec14,
    pub reference: ReferenceSettings,
    pub allocation: AllocationSettings,
    /// The controller's own model (defaults = the plant's nominal values).
    pub params: Params,
    /// Anti-windup of the STA when the allocation saturates.
    pub anti_windup: AntiWindup,
    /// First-order time constant T [s] the controller assumes for the
    /// thrusters (README, "Thruster lag"); 0 (default): they apply their
    /// command at once, the paper's controller. With T > 0 (needs
    /// [`ForceSource::Measured`]): the base channels' STA is gain-limited to
    /// the bandwidth [`LAG_BANDWIDTH`] / T, the joint torques are computed for
    /// the thrust the plant will apply (predicted from the measured one), the
    /// thrust demand leaves out the joints' fast STA term, and the output
    /// delay is detected from the joint torques.
    pub thruster_time_constant: f64,
    /// Estimate each thruster's effectiveness from the measured thrust and
    /// leave a failed one out of the allocation ([`crate::health`]; needs
    /// [`ForceSource::Measured`] with the inputs connected).
    pub thruster_fault_detection: bool,
}

/// omega_c T: the bandwidth of the base channels' STA when the thrusters lag
/// with the time constant T ([`ControllerSettings::thruster_time_constant`]).
/// The base loop is then about an integrator, the lag and a PI of gain
/// omega_c: closed-loop damping 1 / (2 (omega_c T)^(1/2)) = 0.5 with the
/// assumed T, 0.35 with a plant twice as slow (README, "Thruster lag").
pub const LAG_BANDWIDTH: f64 = 1.0;

/// Largest `observer_bandwidth` and `sta_bandwidth` [rad/s]: beyond a
/// tenth of the Nyquist rate of a 0.1 ms step nothing is filtered.
pub const BANDWIDTH_MAX: f64 = 1000.0;

/// The half-width delta = L / omega_o^3 of the observer's linear band per
/// element (0 where omega_o is 0): the band in which the homogeneous
/// injections (11), linearised through +-delta, give the characteristic
/// polynomial s^3 + 6 omega_o s^2 + 11 L^(-1/6) omega_o^2 s + 6 omega_o^3
/// (`ObserverGains::band_gains`), so omega_o sets the linear observer's
/// bandwidth whatever L is.
pub fn observer_band(l: &Vec14, omega_o: &Vec14) -> Vec14 {
    Vec14::from_fn(|i, _| {
        let w = omega_o[i];
        if w > 0.0 { l[i] / (w * w * w) } else { 0.0 }
    })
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

/// PD baseline defaults: critically damped, natural frequency 4 rad/s
/// (Kp = wn^2, Kd = 2 wn): the default scenario settles at the super-twisting
/// law's time with after-settling errors below 10x Table 3 in both orderings
/// (fmu-controller/README.md, "PD baseline", gives the sweep).
pub const PD_KP_DEFAULT: f64 = 16.0;
pub const PD_KD_DEFAULT: f64 = 8.0;

/// Default initial alpha: chosen (the paper gives none) so that the
/// |sigma|^(1/2) term already dominates the O(alpha_m) boundary layer at the
/// start; adaptation then raises it where needed.
pub const ALPHA0_DEFAULT: f64 = 1.0;

/// Default observer sub-steps per communication step (see README: step study).
pub const OBSERVER_SUBSTEPS_DEFAULT: usize = 1;

/// Default measurement gate [m or rad]: 0.1 m (or rad) in one step is 100 m/s
/// at 1 ms and still 1 m/s at 0.1 s steps, beyond what the robot does; the
/// observer's prediction error is ~1e-5 in the scenario.
pub const MEASUREMENT_GATE_DEFAULT: f64 = 0.1;

/// Default number of consecutive samples the gate may replace.
pub const MEASUREMENT_GATE_SAMPLES_DEFAULT: usize = 3;

impl Default for ControllerSettings {
    fn default() -> Self {
        let params = Params::default();
        Self {
            control_law: ControlLaw::SuperTwisting,
            pd_kp: Vec14::repeat(PD_KP_DEFAULT),
            pd_kd: Vec14::repeat(PD_KD_DEFAULT),
            discretization: Discretization::Implicit,
            force_source: ForceSource::OwnOutput,
            output_delay_steps: Some(0),
            observer_start_from_model: true,
            measurement_gate: MEASUREMENT_GATE_DEFAULT,
            measurement_gate_samples: MEASUREMENT_GATE_SAMPLES_DEFAULT,
            observer_l: Vec14::repeat(6.0),
            observer_bandwidth: Vec14::zeros(),
            sta_bandwidth: 0.0,
            observer_substeps: OBSERVER_SUBSTEPS_DEFAULT,
            sta: paper_sta_gains(),
            alpha0: Vec14::repeat(ALPHA0_DEFAULT),
            reference: ReferenceSettings::default(),
            allocation: AllocationSettings {
                thrust_max: params.thrust_max,
                tau_q_max: Joints::from(params.tau_q_max),
                ..AllocationSettings::default()
            },
            params,
            anti_windup: AntiWindup::BackCalculation,
            thruster_time_constant: 0.0,
            thruster_fault_detection: false,
        }
    }
}

/// The real-robot settings of README "Settings for the real robot":
/// `sta_bandwidth` [rad/s], `ik_max_speed` [m/s], `ik_max_rate` [rad/s]
/// (with [`AntiWindup::Bleed`] and [`REAL_ROBOT_WEIGHT_BASE_LINEAR`]).
pub const REAL_ROBOT_STA_BANDWIDTH: f64 = 10.0;
pub const REAL_ROBOT_MAX_SPEED: f64 = 0.03;
pub const REAL_ROBOT_MAX_RATE: f64 = 0.05;
/// `ik_weight_base_linear` of the real-robot settings (default 20): large
/// translations move the base rather than bend the joints to their torque
/// limits. The angular weight stays 20: a lower one lost every bent roll
/// offset (the base must then roll against the restoring moment).
pub const REAL_ROBOT_WEIGHT_BASE_LINEAR: f64 = 5.0;
/// `ik_level_gain` of the real-robot settings [1/s] (default 0): the
/// reference levels the body while the thrusters are loaded beyond half
/// their limit. 2 settled the same combined offsets as 4, 4 with 2-6x
/// smaller after-settling errors.
pub const REAL_ROBOT_LEVEL_GAIN: f64 = 4.0;
/// `ik_unload_gain` of the real-robot settings [1/s] (default 0): the
/// reference reshapes the body towards less thrust while the thrusters are
/// loaded and the shape is why. 1, 2 and 4 settled all of 80 seeded
/// combined offsets, 0.5 lost one; 2 is the middle of that range.
pub const REAL_ROBOT_UNLOAD_GAIN: f64 = 2.0;

/// The measurement-noise settings of README "Measurement noise": observer
/// bandwidths 5 rad/s on x, y, z and 10 rad/s on the angles and joints, the
/// STA limited to 4 rad/s.
pub const NOISE_OBSERVER_BANDWIDTH: [f64; 3] = [5.0, 10.0, 10.0];
pub const NOISE_STA_BANDWIDTH: f64 = 4.0;

impl ControllerSettings {
    /// These settings with the measurement-noise mode of README
    /// "Measurement noise" ([`NOISE_OBSERVER_BANDWIDTH`] for the base
    /// position, the Euler angles and the joints, [`NOISE_STA_BANDWIDTH`]).
    pub fn for_noisy_measurements(self) -> Self {
        let [p, a, q] = NOISE_OBSERVER_BANDWIDTH;
        Self {
            observer_bandwidth: Vec14::from_fn(|i, _| match i {
                0..3 => p,
                3..6 => a,
                _ => q,
            }),
            sta_bandwidth: NOISE_STA_BANDWIDTH,
            ..self
        }
    }

    /// These settings with the real-robot changes of README "Settings for
    /// the real robot": the STA bandwidth-limited to
    /// [`REAL_ROBOT_STA_BANDWIDTH`], the anti-windup holding alpha and
    /// bleeding v ([`AntiWindup::Bleed`]), the
    /// CLIK's end-effector speed and rate limits lowered to
    /// [`REAL_ROBOT_MAX_SPEED`] and [`REAL_ROBOT_MAX_RATE`], and its base
    /// linear weight to [`REAL_ROBOT_WEIGHT_BASE_LINEAR`], its levelling on at
    /// [`REAL_ROBOT_LEVEL_GAIN`] and its unloading at
    /// [`REAL_ROBOT_UNLOAD_GAIN`], and the thruster fault detection on.
    pub fn for_the_real_robot(self) -> Self {
        let mut s = Self {
            sta_bandwidth: REAL_ROBOT_STA_BANDWIDTH,
            anti_windup: AntiWindup::Bleed,
            ..self
        };
        s.reference.max_speed = REAL_ROBOT_MAX_SPEED;
        s.reference.max_rate = REAL_ROBOT_MAX_RATE;
        s.reference.weight_base_linear = REAL_ROBOT_WEIGHT_BASE_LINEAR;
        s.reference.level_gain = REAL_ROBOT_LEVEL_GAIN;
        s.reference.unload_gain = REAL_ROBOT_UNLOAD_GAIN;
        s.thruster_fault_detection = true;
        s
    }

    /// Names the first invalid setting.
    pub fn validate(&self) -> Result<(), String> {
        let vectors: [(&str, &Vec14, bool); 9] = [
            ("pd_kp", &self.pd_kp, false),
            ("pd_kd", &self.pd_kd, false),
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
        match self.output_delay_steps {
            Some(0 | 1) => {}
            Some(d) => {
                return Err(format!(
                    "output_delay_steps = {d}, expected -1 (auto), 0 or 1"
                ));
            }
            None if self.force_source != ForceSource::Measured => {
                return Err(
                    "output_delay_steps = -1 (detect the delay) needs observer_force_source = 1: the delay is \
                     detected from the measured forces"
                        .to_string(),
                );
            }
            None => {}
        }
        let bandwidths = self
            .observer_bandwidth
            .iter()
            .enumerate()
            .map(|(i, &w)| (format!("observer_bandwidth[{}]", i + 1), w))
            .chain([("sta_bandwidth".to_string(), self.sta_bandwidth)]);
        for (name, w) in bandwidths {
            if !(w.is_finite() && (0.0..=BANDWIDTH_MAX).contains(&w)) {
                return Err(format!(
                    "{name} = {w}, expected a value in 0..={BANDWIDTH_MAX} rad/s (0 = the paper's)"
                ));
            }
        }
        let tc = self.thruster_time_constant;
        if !(tc.is_finite() && (0.0..=10.0).contains(&tc)) {
            return Err(format!(
                "thruster_time_constant = {tc}, expected a value in 0..=10 s (0 = ideal thrusters)"
            ));
        }
        if tc > 0.0 && self.force_source != ForceSource::Measured {
            return Err(
                "thruster_time_constant > 0 needs observer_force_source = 1: the joint torques are computed \
                 for the measured thrust"
                    .to_string(),
            );
        }
        if !(self.measurement_gate.is_finite() && self.measurement_gate >= 0.0) {
            return Err(format!(
                "measurement_gate = {}, expected a finite value >= 0 (0 = off)",
                self.measurement_gate
            ));
        }
        if self.measurement_gate_samples > 1000 {
            return Err(format!(
                "measurement_gate_samples = {}, expected an integer in 0..=1000",
                self.measurement_gate_samples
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
        for (j, &m) in a.tau_q_max.iter().enumerate() {
            if !(m.is_finite() && m > 0.0) {
                return Err(format!(
                    "tau_q_max[{}] = {m}, expected a finite value > 0",
                    j + 1
                ));
            }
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
}

/// [tau_thr; tau_q]: what the controller sends and the plant reports back.
pub type Vec15 = nalgebra::SVector<f64, 15>;

fn stack(thrust: &Thrusts, tau_q: &Joints) -> Vec15 {
    let mut v = Vec15::zeros();
    v.fixed_rows_mut::<7>(0).copy_from(thrust);
    v.fixed_rows_mut::<8>(7).copy_from(tau_q);
    v
}

/// Which output the measured forces echo: 0 (the last one), 1 (the one
/// before), or `None` when they cannot tell (equal outputs, or neither
/// matches, e.g. with thruster lag). The plant applies a command within the
/// thrust limit unchanged, so a match is exact up to the relative 1e-9 left
/// for a master that converts the doubles.
pub fn detect_delay(measured: &Vec15, sent: &[Vec15; 2]) -> Option<usize> {
    let tol = 1e-9 * measured.amax().max(1.0);
    let echoes = |o: &Vec15| (measured - o).amax() <= tol;
    match (echoes(&sent[0]), echoes(&sent[1])) {
        (true, false) => Some(0),
        (false, true) => Some(1),
        _ => None,
    }
}

/// [`detect_delay`] on the joint torques alone (`tau_q`, the last 8 of the
/// outputs): with thruster lag the thrusters never echo a command, the joint
/// motors still apply theirs unchanged.
pub fn detect_delay_joints(tau_q: &Joints, sent: &[Vec15; 2]) -> Option<usize> {
    let tol = 1e-9 * tau_q.amax().max(1.0);
    let echoes = |o: &Vec15| (tau_q - o.fixed_rows::<8>(7)).amax() <= tol;
    match (echoes(&sent[0]), echoes(&sent[1])) {
        (true, false) => Some(0),
        (false, true) => Some(1),
        _ => None,
    }
}

/// Whether the measured forces look unconnected: every element exactly 0
/// while neither of the last two outputs was all 0. A connected plant
/// reports one of them (or, with thruster lag, a force on its way to one),
/// never exactly 0 after two non-zero commands; a master leaves an
/// unconnected input at its start value, 0. The first step (nothing sent)
/// and the second (one output sent, the Jacobi plant applying 0) cannot
/// tell and say no.
pub fn measured_forces_unconnected(measured: &Vec15, sent: &[Vec15; 2]) -> bool {
    measured.iter().all(|&x| x == 0.0) && sent.iter().all(|o| o.iter().any(|&x| x != 0.0))
}

/// Measured forces beyond this multiple of the actuator limits are taken
/// as a fault of the measurement, not as a force: the plant clamps what it
/// applies at `thrust_max` and `tau_q_max`, so such a value is a sensor or
/// wiring fault (a glitch, a unit error, a conformance sweep's 1e60). The
/// margin over 1 leaves room for a plant whose limits are set above the
/// controller's.
pub const MEASURED_FORCE_PLAUSIBLE: f64 = 1.5;

/// A measured force beyond [`MEASURED_FORCE_PLAUSIBLE`] times its
/// actuator's limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplausibleForce {
    /// `thrust_measured` or `tau_q_measured`.
    pub name: &'static str,
    /// 0-based element.
    pub index: usize,
    pub value: f64,
    /// The plausible bound it is beyond [N or N m].
    pub limit: f64,
}

/// The first implausible measured force, thrusts first, with the limits
/// of `limits`; None when every element is plausible.
pub fn implausible_measured_force(
    f: &MeasuredForces,
    limits: &AllocationSettings,
) -> Option<ImplausibleForce> {
    let thrust_limit = MEASURED_FORCE_PLAUSIBLE * limits.thrust_max;
    if let Some(k) = f.thrust.iter().position(|x| x.abs() > thrust_limit) {
        return Some(ImplausibleForce {
            name: "thrust_measured",
            index: k,
            value: f.thrust[k],
            limit: thrust_limit,
        });
    }
    (0..f.tau_q.len())
        .map(|j| (j, MEASURED_FORCE_PLAUSIBLE * limits.tau_q_max[j]))
        .find(|&(j, limit)| f.tau_q[j].abs() > limit)
        .map(|(j, limit)| ImplausibleForce {
            name: "tau_q_measured",
            index: j,
            value: f.tau_q[j],
            limit,
        })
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

/// What the measurement gate did with a step's sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum MeasurementStatus {
    /// Used as measured.
    #[default]
    Accepted,
    /// Replaced by the prediction: the sample was `jump` away from it in
    /// element `index`.
    Gated { index: usize, jump: f64 },
    /// Accepted after `measurement_gate_samples` replaced ones: the
    /// observer and the reference restarted at it.
    Restarted { index: usize, jump: f64 },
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

/// The forces the plant applied over the step just ended, as it reports
/// them (input of [`Controller::step_with`] with [`ForceSource::Measured`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasuredForces {
    pub thrust: Thrusts,
    pub tau_q: Joints,
}

/// The controller: settings, its model, and its state once started.
#[derive(Clone, Debug)]
pub struct Controller {
    pub settings: ControllerSettings,
    robot: Robot,
    /// k_l / (W BG) [1/(N.m.s)]: the levelling gain over the model's
    /// righting moment scale (0 without a righting moment, cg_below_cb <= 0).
    level_coefficient: f64,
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
        let gains = ObserverGains::with_band(
            &settings.observer_l,
            &observer_band(&settings.observer_l, &settings.observer_bandwidth),
        );
        let righting = robot.total_mass() * settings.params.gravity * settings.params.cg_below_cb;
        let level_coefficient = if righting > 0.0 {
            settings.reference.level_gain / righting
        } else {
            0.0
        };
        Ok(Self {
            settings,
            robot,
            level_coefficient,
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

    /// The state at the first measurement `xi`: the observer at `xi`, at
    /// rest, and (with `observer_start_from_model`) x3_hat at the
    /// acceleration the controller's model gives at rest in that shape,
    /// -J M^-1 g(xi): gravity and buoyancy, the only part of F of eq (12)
    /// that does not vanish with the velocity.
    fn initial_state(
        &self,
        xi: &Vec14,
        j: &VelocityTransform,
        chol: &CholeskyFactor<N_DOF>,
    ) -> ControllerState {
        let mut observer = SlidingModeObserver::new(xi);
        if self.settings.observer_start_from_model {
            let g = self.robot.restoring_force(&config_from_xi(xi));
            observer.x3_hat = -j.apply(&chol.solve(&g));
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
            delay: self.settings.output_delay_steps.unwrap_or(0),
            u_sta_sent: Vec14::zeros(),
            health: ThrusterHealth::default(),
        }
    }

    /// Starts (or restarts) the observer and the reference at `xi`, as the
    /// first [`Self::step`] would: the FMU calls it at
    /// fmi2ExitInitializationMode with its `xi` inputs, so a master whose
    /// first doStep hands a placeholder (fmpy's `simulate_ssp` hands 0.0)
    /// meets the measurement gate instead of starting the reference there.
    pub fn start_at(&mut self, xi: &Vec14) -> Result<(), StepError> {
        check_finite("xi", xi.as_slice())?;
        let (j, _, chol) = self.model_at(xi)?;
        self.state = Some(self.initial_state(xi, &j, &chol));
        self.output = ControllerOutput::zero();
        Ok(())
    }

    /// J(eta2), M(q) and its Cholesky factor at the configuration `xi`.
    fn model_at(
        &self,
        xi: &Vec14,
    ) -> Result<(VelocityTransform, Mat14, CholeskyFactor<N_DOF>), StepError> {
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
        Ok((j, m, chol))
    }

    /// The measurement gate: the sample, or the observer's one-step
    /// prediction x1_hat + h x2_hat in its place, and what was done.
    fn gate(&self, xi: &Vec14, h: f64) -> (Vec14, MeasurementStatus) {
        let s = &self.settings;
        let Some(st) = &self.state else {
            return (*xi, MeasurementStatus::Accepted);
        };
        if s.measurement_gate <= 0.0 {
            return (*xi, MeasurementStatus::Accepted);
        }
        let predicted = st.observer.x1_hat + st.observer.x2_hat * h;
        let d = xi - predicted;
        let index = d.iamax();
        let jump = d[index].abs();
        if jump <= s.measurement_gate {
            (*xi, MeasurementStatus::Accepted)
        } else if st.gated < s.measurement_gate_samples {
            (predicted, MeasurementStatus::Gated { index, jump })
        } else {
            (*xi, MeasurementStatus::Restarted { index, jump })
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

    /// [`Self::step`] with the forces the plant reports it applied over the
    /// step just ended, used by the observer when the settings say
    /// [`ForceSource::Measured`].
    pub fn step_with(
        &mut self,
        xi: &Vec14,
        setpoint: &Isometry3<f64>,
        measured: Option<&MeasuredForces>,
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
        if let Some(f) = measured {
            check_finite("thrust_measured", f.thrust.as_slice())?;
            check_finite("tau_q_measured", f.tau_q.as_slice())?;
        }
        let (sample, measurement) = self.gate(xi, h);
        let xi = &sample;
        // J(eta2) of the measurement, evaluated once for the step's three
        // products with it; M(q) at the measured shape, held over the step;
        // its Cholesky factor serves the observer's J M^-1 tau.
        let (j, m, chol) = self.model_at(xi)?;
        let q: Joints = xi.fixed_rows::<8>(6).into_owned();
        let mut st = match (self.state, measurement) {
            (Some(st), MeasurementStatus::Accepted) => ControllerState { gated: 0, ..st },
            (Some(st), MeasurementStatus::Gated { .. }) => ControllerState {
                gated: st.gated + 1,
                ..st
            },
            (None, _) => self.initial_state(xi, &j, &chol),
            // A restart is about the measurement: a failed thruster stays failed.
            (Some(st), MeasurementStatus::Restarted { .. }) => ControllerState {
                health: st.health,
                ..self.initial_state(xi, &j, &chol)
            },
        };
        let s = &self.settings;
        let t = self.robot.thruster_matrix(&q);
        let measured = measured.filter(|_| s.force_source == ForceSource::Measured);
        // Measured forces that are not connected (exactly 0 while the
        // controller commands forces) are no measurement: the observer takes
        // the controller's own output, applied at once unless configured
        // otherwise (a Gauss-Seidel master stepping the controller first).
        let unconnected = measured
            .is_some_and(|f| measured_forces_unconnected(&stack(&f.thrust, &f.tau_q), &st.sent));
        let measured = measured.filter(|_| !unconnected);
        // Implausible ones neither: the step goes on as if they were not
        // connected, with the delay in use (they say nothing about it).
        let implausible = measured.and_then(|f| implausible_measured_force(f, &s.allocation));
        let measured = measured.filter(|_| implausible.is_none());
        st.delay = match (s.output_delay_steps, measured) {
            (Some(d), _) => d,
            // Lagging thrusters never echo the command, and at rest their
            // state is within the tolerance of an older one (a false 1 in a
            // Gauss-Seidel loop): with a lag model the joint motors alone
            // tell, and they cannot tell wrongly.
            (None, Some(f)) if s.thruster_time_constant > 0.0 => {
                detect_delay_joints(&f.tau_q, &st.sent).unwrap_or(st.delay)
            }
            (None, Some(f)) => {
                detect_delay(&stack(&f.thrust, &f.tau_q), &st.sent).unwrap_or(st.delay)
            }
            (None, None) if unconnected => 0,
            (None, None) => st.delay,
        };
        // Thruster health, from the force the plant applied over the step
        // just ended under the command it was given then.
        let mut thrusters_found_failed = [false; N_THRUSTERS];
        if s.thruster_fault_detection
            && let Some(f) = measured
        {
            let commanded: Thrusts = st.sent[st.delay.min(1)].fixed_rows::<7>(0).into_owned();
            thrusters_found_failed =
                st.health
                    .update(&commanded, &f.thrust, s.thruster_time_constant, h);
        }
        let applied = match measured {
            Some(f) => {
                let mut tau = t * f.thrust;
                tau.fixed_rows_mut::<8>(6).add_assign(&f.tau_q);
                tau
            }
            None if st.delay == 0 => st.tau_applied,
            None => st.tau_applied_previous,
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

        // The reference now (t_k), for sigma, and at the time the output
        // will start to act, for the feed-forward x1_d_dot, x2_d_dot of
        // (21): t_k with no delay, t_{k+1} with one step of delay. The
        // reference is advanced to t_{k+1} for the next step either way. (Comparing the
        // estimate at t_k with the reference at t_{k+1} in a Gauss-Seidel
        // loop made the plant lead its reference by one step: an error of
        // h x1_d_dot, 3x the after-settling base errors of the default
        // scenario.)
        let r_now = st.reference.signals();
        // The thrust load of the last output turns the levelling on.
        let load = st.sent[0].fixed_rows::<7>(0).amax() / s.allocation.thrust_max;
        let level = Levelling {
            potential: self.level_coefficient * level_weight(load),
            load,
            thrust_max: s.allocation.thrust_max,
        };
        let reference_status = st
            .reference
            .advance(&self.robot, setpoint, &s.reference, level, h)
            .map_err(|_| StepError::EulerSingularity {
                what: "reference",
                theta: st.reference.xi_d[4],
            })?;
        let r = if st.delay == 0 {
            r_now
        } else {
            st.reference.signals()
        };
        // Sliding variable (15), STA (16)-(19), control law (21), on the
        // observer's estimate at t_k. (Carrying the whole estimate one step
        // ahead with the output on its way, through the observer's model,
        // was tried for the delayed case: it settles into a period-2 limit
        // cycle of the thrust, +-7 N at 1 ms, with 5e-5 rad offsets. The
        // prediction of sigma alone, below, is what (22) says.)
        let z = z_end.unwrap_or_else(|| st.observer.injections(xi, &self.gains));
        let obs = &st.observer;
        let mut sigma = (obs.x1_hat - r_now.x1_d) + (obs.x2_hat - r_now.x2_d);
        if st.delay == 1 {
            // The output computed now acts from t_{k+1}; until then the
            // plant follows the previous one, under which the sliding
            // variable moves as (22), sigma_hat_dot = u_sta (the reference's
            // motion included). So the STA acts on the predicted
            // sigma(t_{k+1}) = sigma(t_k) + h u_sta,previous, and the
            // feed-forward below is the reference's at t_{k+1}.
            sigma += st.u_sta_sent * h;
        }
        let sta_before = st.sta;
        let lag = s.thruster_time_constant;
        let mut u_sta = match s.control_law {
            ControlLaw::SuperTwisting if s.sta_bandwidth > 0.0 => {
                // Bandwidth-limited on every channel (alpha held); with lag
                // the base channels take the smaller of omega_c and 1 / T.
                Vec14::from_fn(|i, _| {
                    let wc = if i < 6 && lag > 0.0 {
                        s.sta_bandwidth.min(LAG_BANDWIDTH / lag)
                    } else {
                        s.sta_bandwidth
                    };
                    st.sta.step_bandwidth_limited(i, sigma[i], &s.sta, h, wc)
                })
            }
            ControlLaw::SuperTwisting => match s.discretization {
                Discretization::Explicit => st.sta.step(&sigma, &s.sta, h),
                Discretization::Implicit => st.sta.step_implicit(&sigma, &s.sta, h),
            },
            ControlLaw::Pd => {
                // The same estimate and the same one-step prediction with a
                // delay of 1: e1 moves with e2, e2 with (22)'s -e2 + u.
                let mut e1 = obs.x1_hat - r_now.x1_d;
                let mut e2 = obs.x2_hat - r_now.x2_d;
                if st.delay == 1 {
                    e1 += e2 * h;
                    e2 += (st.u_sta_sent - e2) * h;
                }
                pd_term(&e1, &e2, &s.pd_kp, &s.pd_kd)
            }
        };
        // (The PD baseline is gain-limited already: its u stays as it is;
        // the bandwidth-limited STA has taken the lag into account above.)
        if lag > 0.0 && s.control_law == ControlLaw::SuperTwisting && s.sta_bandwidth == 0.0 {
            // The base channels act through the lagging thrusters: their STA
            // is redone gain-limited from its state before the step (alpha
            // held). The joint channels keep (16): their motors act at once,
            // and the joint torques below account for the lagging thrust.
            st.sta
                .alpha
                .fixed_rows_mut::<6>(0)
                .copy_from(&sta_before.alpha.fixed_rows::<6>(0));
            st.sta
                .v
                .fixed_rows_mut::<6>(0)
                .copy_from(&sta_before.v.fixed_rows::<6>(0));
            for i in 0..6 {
                u_sta[i] = st
                    .sta
                    .step_gain_limited(i, sigma[i], &s.sta, h, LAG_BANDWIDTH / lag);
            }
        }
        let mut z1 = z.z1;
        let mut z2 = z.z2;
        for i in 0..N_DOF {
            if s.observer_bandwidth[i] > 0.0 {
                z1[i] = 0.0;
                z2[i] = 0.0;
            }
        }
        let w = commanded_acceleration(
            &obs.x2_hat,
            &obs.x3_hat,
            &z1,
            &z2,
            &r.x1_d_dot,
            &r.x2_d_dot,
            &u_sta,
        );
        st.u_sta_sent = u_sta;
        let tau = if lag > 0.0 && s.control_law == ControlLaw::SuperTwisting {
            // The force demand the allocation shares out, with the joint
            // rows' u_sta reduced to its integral part v: the lagging
            // thrusters cannot deliver the base's reaction to the joints'
            // fast |sigma|^(1/2) term in time, and asking them to closes a
            // loop (joint STA -> thrust -> error of the predicted thrust ->
            // joint STA) that chatters when the assumed T is off and T ~ h.
            // The joints still get all of w: their torques are computed
            // below for the thrust the plant applies.
            let mut w_demand = w;
            for i in 6..N_DOF {
                w_demand[i] += st.sta.v[i] - u_sta[i];
            }
            generalized_force_with(&m, &j, &w_demand)
        } else {
            generalized_force_with(&m, &j, &w)
        };
        check_finite("tau", tau.as_slice()).map_err(|_| StepError::Internal("tau"))?;

        // Allocation.
        let Allocation {
            tau_thr,
            tau_q,
            tau_realised,
            status,
        } = if st.health.all_healthy() {
            st.allocator.allocate(&t, &tau, &s.allocation)
        } else {
            // T(q) diag(e): a failed thruster's column is its effective one
            // (zero when dead: the minimum-norm solution then leaves it out).
            let mut t_eff = t;
            for k in 0..N_THRUSTERS {
                t_eff.column_mut(k).scale_mut(st.health.effectiveness[k]);
            }
            st.allocator.allocate(&t_eff, &tau, &s.allocation)
        };
        // The force the plant applies per newton commanded.
        let e = st.health.effectiveness;
        let (tau_q, status) = match measured {
            Some(f) if lag > 0.0 => {
                // The thrust the plant applies over the step this output acts
                // in: from the measured one (t_k) under the output on its way
                // first when the delay is 1, then towards tau_thr, averaged
                // over the step (x(t) = c + (x0 - c) exp(-t / T)).
                let decay = (-h / lag).exp();
                let mean = lag / h * (1.0 - decay);
                let on_its_way: Thrusts = st.sent[0].fixed_rows::<7>(0).component_mul(&e);
                let x0 = if st.delay == 1 {
                    on_its_way + (f.thrust - on_its_way) * decay
                } else {
                    f.thrust
                };
                let target = tau_thr.component_mul(&e);
                let thrust = target + (x0 - target) * mean;
                let nu_q: Joints = j.apply_inverse(&w).fixed_rows::<8>(6).into_owned();
                let (tau_q, clamped) =
                    joint_torques_for_thrust(&m, &t, &nu_q, &thrust, &s.allocation.tau_q_max)
                        .ok_or(StepError::MassMatrix)?;
                (
                    tau_q,
                    AllocationStatus {
                        joint_saturated: clamped,
                        ..status
                    },
                )
            }
            _ => (tau_q, status),
        };
        // tau_realised stays the allocation's (the command realised as if
        // applied at once): the anti-windup's deficit is the saturation's,
        // and with lag the observer is fed the measured forces anyway.
        check_finite("tau_thr", tau_thr.as_slice()).map_err(|_| StepError::Internal("tau_thr"))?;
        check_finite("tau_q", tau_q.as_slice()).map_err(|_| StepError::Internal("tau_q"))?;
        st.tau_applied_previous = st.tau_applied;
        st.tau_applied = tau_realised;
        st.sent = [stack(&tau_thr, &tau_q), st.sent[0]];
        if (status.saturated || status.joint_saturated)
            && s.anti_windup != AntiWindup::Off
            && s.control_law == ControlLaw::SuperTwisting
        {
            // Anti-windup, on thrust and on joint-torque saturation alike (a
            // clamped joint torque leaves a deficit in the joint rows of
            // tau_realised - tau, as a clamped thruster does in the base rows).
            // What sigma_hat will feel is u_sta plus the
            // acceleration deficit J M^-1 (tau_realised - tau) (the observer is
            // fed the realised force). Back-calculation: v takes the deficit,
            // so the integrator holds the achievable value instead of winding
            // up, and alpha does not adapt on a step the actuators could not
            // follow (its growth would be a response to saturation, not to
            // the disturbance it is meant to dominate).
            //
            // With AntiWindup::Bleed the deficit is not written into v: it is
            // a coupled one (a clipped thruster changes every channel's
            // acceleration through M^-1, by up to 27 rad/s^2 in roll, whose
            // inertia is tiny), and in v it would stay, since v unwinds only
            // at beta <= 5 per second. Nor is v left to integrate on: over a
            // stretch of saturation it winds up at beta per second, and the
            // demand it adds keeps the thrusters at their limits (a 0.5 m/s
            // current across the body folded the chain that way; 25 s of a
            // set-point beyond the thrusters left v so large that a later
            // feasible one was never reached). v bleeds towards 0 instead
            // (implicit Euler of v_dot = -k v, stable for any step), and
            // x3_hat, fed the realised force, takes the disturbance over.
            match s.anti_windup {
                AntiWindup::BackCalculation => {
                    let deficit = j.apply(&chol.solve(&(tau_realised - tau)));
                    st.sta.v += deficit;
                }
                AntiWindup::Bleed => st.sta.v /= 1.0 + V_BLEED_RATE * h,
                AntiWindup::Off => {}
            }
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
            measurement,
            measured_forces_unconnected: unconnected,
            measured_forces_implausible: implausible,
            thrusters_found_failed,
        };
        Ok(&self.output)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delay_is_read_from_which_output_the_measured_forces_echo() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let b = Vec15::from_fn(|i, _| 0.5 * i as f64);
        assert_eq!(detect_delay(&a, &[a, b]), Some(0));
        assert_eq!(detect_delay(&b, &[a, b]), Some(1));
        // Equal outputs (a steady command, or the start at zero): no evidence.
        assert_eq!(detect_delay(&a, &[a, a]), None);
        // Neither (thruster lag, a plant limit below the controller's): none.
        assert_eq!(detect_delay(&(a * 0.9), &[a, b]), None);
        // Last-bit changes by a master still match (relative 1e-9); a
        // relative 1e-7 (float32 rounding) does not.
        let near = a.map(|x| x * (1.0 + 1e-12));
        assert_eq!(detect_delay(&near, &[a, b]), Some(0));
        let coarse = a.map(|x| x * (1.0 + 1e-7));
        assert_eq!(detect_delay(&coarse, &[a, b]), None);
    }

    #[test]
    fn with_thruster_lag_the_delay_is_read_from_the_joint_torques() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let b = Vec15::from_fn(|i, _| 0.5 * i as f64);
        let joints = |o: &Vec15| -> Joints { o.fixed_rows::<8>(7).into_owned() };
        // The thrust lags (matches neither output), the joint torques echo.
        assert_eq!(detect_delay(&(a * 0.9), &[a, b]), None);
        assert_eq!(detect_delay_joints(&joints(&a), &[a, b]), Some(0));
        assert_eq!(detect_delay_joints(&joints(&b), &[a, b]), Some(1));
        assert_eq!(detect_delay_joints(&joints(&a), &[a, a]), None);
        assert_eq!(detect_delay_joints(&(joints(&a) * 0.9), &[a, b]), None);
        // At rest a lagging thrust can sit within the tolerance of an older
        // command and not of the last one: the whole vector then says 1 in a
        // Gauss-Seidel loop (the joint torques echo the last output); the
        // joint torques alone say 0.
        let mut last = a;
        last[0] += 1e-6;
        let mut measured = a;
        measured
            .fixed_rows_mut::<8>(7)
            .copy_from(&last.fixed_rows::<8>(7));
        assert_eq!(detect_delay(&measured, &[last, a]), Some(1));
        assert_eq!(detect_delay_joints(&joints(&measured), &[last, a]), None);
        last[10] += 1e-6;
        let mut measured = a;
        measured
            .fixed_rows_mut::<8>(7)
            .copy_from(&last.fixed_rows::<8>(7));
        assert_eq!(detect_delay(&measured, &[last, a]), None);
        assert_eq!(detect_delay_joints(&joints(&measured), &[last, a]), Some(0));
    }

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
    fn measured_forces_look_unconnected_only_when_all_zero_after_two_outputs() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let z = Vec15::zeros();
        assert!(measured_forces_unconnected(&z, &[a, a]));
        // First steps: nothing or one output sent (a Jacobi plant applies 0).
        assert!(!measured_forces_unconnected(&z, &[z, z]));
        assert!(!measured_forces_unconnected(&z, &[a, z]));
        // Anything non-zero is a measurement, however small.
        let mut tiny = z;
        tiny[14] = 1e-300;
        assert!(!measured_forces_unconnected(&tiny, &[a, a]));
        assert!(!measured_forces_unconnected(&a, &[a, a]));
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
