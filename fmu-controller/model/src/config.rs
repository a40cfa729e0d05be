//! Every setting of the controller ([`ControllerSettings`]), its defaults
//! (the paper's controller), the constructors of the two documented setting
//! groups, and the one check of their values ([`ControllerSettings::validate`]).
//!
//! These are the settings a user writes; [`crate::controller::Controller::new`]
//! turns them once into the typed configuration of each stage of the step
//! (a law, an observer scheme, a delay mode, the null-space terms), so the
//! step itself never compares a setting with zero.

use crate::allocation::AllocationSettings;
use crate::reference::ReferenceSettings;
use crate::sta::StaGains;
use crate::types::{Joints, N_DOF, Vec14};
use aiauv_dynamics::Params;

/// How the observer and the super-twisting algorithm are discretised over a
/// communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Discretization {
    /// Forward Euler: the paper's equations sampled. Chatters by O(k3 h) in
    /// x3_hat and diverges in the closed loop at every step tried; kept for
    /// the step study that shows it (not an FMU parameter).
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
    /// [`crate::controller::Controller::step_with`] (`thrust_measured`,
    /// `tau_q_measured` of the FMU): right in any master ordering, and with
    /// thruster lag.
    Measured,
}

/// The law acting on the observer's tracking error, inside the bracket of
/// eq (21): everything else (reference, observer, the model terms of (21),
/// allocation) is the same for both.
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
/// 67 ms. v may go because the observer's x3_hat is the windup-free
/// integral action (it is fed the force the plant realised, so it settles on
/// the true perturbation whatever was clipped), while v integrates sigma,
/// which a clipped command cannot bring to zero: bled away, v hands the
/// disturbance over to x3_hat instead of pushing the demand further beyond
/// the actuators. The README's "Settings for the real robot" gives the
/// rates tried.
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
    /// Give the observer and the law (21) the controller model's own
    /// dynamics: the observer's known input becomes
    /// J M^-1 (tau - n(xi_hat, zeta_hat)) + J_dot zeta_hat (n = C zeta +
    /// D zeta + g of eq (1), still water), so x3_hat estimates only what the
    /// model does not know (currents, model error), and the law adds the same
    /// term to x3_hat; M(q), J(eta2) and T(q) are evaluated at the estimate
    /// x1_hat instead of the raw sample (README, "Real sensors"). false
    /// (the paper's): everything but J M^-1 tau is the unknown F of (12).
    pub observer_model: bool,
    /// Innovation threshold per element of xi [m or rad] of the linear
    /// band's schedule ([`crate::observer::InnovationSchedule`]; README,
    /// "Real sensors"): the band's bandwidth doubles where the innovation's
    /// mean over [`Self::observer_innovation_time`] reaches it, and grows to
    /// [`Self::observer_gain_max`] times. 0 (default): fixed.
    pub observer_innovation_threshold: Vec14,
    /// Largest scale of the band's bandwidth (>= 1).
    pub observer_gain_max: f64,
    /// Low-pass time of the innovation's mean [s] (> 0).
    pub observer_innovation_time: f64,
    /// The sensor noise each element of xi's band is designed for [m or
    /// rad], as the RMS of the change of the one-step prediction error
    /// between new samples ([`crate::observer::InnovationSchedule`]; README,
    /// "Real sensors"): where the measured noise is below it, the band
    /// narrows and quickens towards the paper's observer and the STA's
    /// bandwidth rises towards the real-robot settings'. 0 (default): the
    /// band as designed whatever the noise.
    pub observer_noise_design: Vec14,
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
    /// [`crate::sta::AdaptiveSuperTwisting::step_bandwidth_limited`] instead
    /// of a dead-beat step. 0 (default): the paper's STA.
    pub sta_bandwidth: f64,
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
    /// [`ForceSource::Measured`]): the base channels' STA is limited to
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

/// Largest `thruster_time_constant` [s].
pub const THRUSTER_TIME_CONSTANT_MAX: f64 = 10.0;

/// Largest `measurement_gate_samples`.
pub const MEASUREMENT_GATE_SAMPLES_MAX: usize = 1000;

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
/// law's time (fmu-controller/README.md, "PD baseline", gives the sweep).
pub const PD_KP_DEFAULT: f64 = 16.0;
pub const PD_KD_DEFAULT: f64 = 8.0;

/// Default initial alpha: chosen (the paper gives none) so that the
/// |sigma|^(1/2) term already dominates the O(alpha_m) boundary layer at the
/// start; adaptation then raises it where needed.
pub const ALPHA0_DEFAULT: f64 = 1.0;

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
            observer_model: false,
            observer_innovation_threshold: Vec14::zeros(),
            observer_gain_max: 1.0,
            observer_innovation_time: 0.5,
            observer_noise_design: Vec14::zeros(),
            measurement_gate: MEASUREMENT_GATE_DEFAULT,
            measurement_gate_samples: MEASUREMENT_GATE_SAMPLES_DEFAULT,
            observer_l: Vec14::repeat(6.0),
            observer_bandwidth: Vec14::zeros(),
            sta_bandwidth: 0.0,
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
/// limits. The angular weight stays 20: with a lower one the base must roll
/// against the restoring moment, which the thrusters hold worst.
pub const REAL_ROBOT_WEIGHT_BASE_LINEAR: f64 = 5.0;
/// `ik_level_gain` of the real-robot settings [1/s] (default 0): the
/// reference levels the body while the thrusters are loaded beyond half
/// their limit (README, "Settings for the real robot", gives the gains tried).
pub const REAL_ROBOT_LEVEL_GAIN: f64 = 4.0;
/// `ik_unload_gain` of the real-robot settings [1/s] (default 0): the
/// reference reshapes the body towards less thrust while the thrusters are
/// loaded and the shape is why; the middle of the range of gains that
/// settled every case tried (README, "Settings for the real robot").
pub const REAL_ROBOT_UNLOAD_GAIN: f64 = 2.0;

/// Observer gain L of the real-robot settings: with it the linear band's
/// polynomial s^3 + 6 w s^2 + 11 L^(-1/6) w^2 s + 6 w^3 (w the
/// `observer_bandwidth`) is s^3 + 3 p s^2 + 3 p^2 s + 0.75 p^3 with p = 2 w,
/// three poles near -p (11 L^(-1/6) = 12): the slowest poles for the
/// least noise bandwidth, instead of the paper's L = 6, whose band has a
/// pole at -4.5 w that lets through 1.8x the noise for the same slow pair
/// (README, "Real sensors").
pub const REAL_SENSOR_L: f64 = 0.5933;
/// `observer_bandwidth` of the real-robot settings [rad/s]: x, y, z, and the
/// angles and joints (poles near 0.8 and 1.6 rad/s).
pub const REAL_SENSOR_OBSERVER_BANDWIDTH: [f64; 2] = [0.4, 0.8];
/// `observer_innovation_threshold` of the real-sensor settings [m, rad]: x y z,
/// roll and pitch, heading, joints. About 6-8 standard deviations of the
/// innovation's mean at rest with the navigation grade (1 mm held at 100 Hz
/// averaged over 0.5 s: sigma / 10), so that noise leaves the bandwidth near
/// omega_o and a current the observer has not learnt raises it. At 4-5
/// standard deviations noise raised the band at rest (2.10 N peak-to-peak
/// instead of 2.00) and the band, raised too often, left a 180 deg current
/// converging at 60 s (2.98 mm instead of 0.96); at 10 the current settles
/// later (21.9 s instead of 17.6 s at 180 deg).
pub const REAL_SENSOR_INNOVATION_THRESHOLD: [f64; 4] = [8e-4, 3.2e-4, 6.4e-4, 2.4e-4];
/// `observer_noise_design` of the real-sensor settings [m, rad]: x y z,
/// roll and pitch, heading, joints. A tenth of what the navigation grade
/// gives at rest (the RMS of the prediction error's change between new
/// samples, measured 4-5e-4 m and 2-2.5e-4 rad, heading 4.5e-4 rad), so
/// that the navigation and MEMS grades keep the band as designed, and a
/// sensor at least ten times quieter starts to quicken it.
pub const REAL_SENSOR_NOISE_DESIGN: [f64; 4] = [4e-5, 1.6e-5, 3.2e-5, 1.2e-5];
/// `observer_gain_max` of the real-sensor settings.
pub const REAL_SENSOR_GAIN_MAX: f64 = 4.0;
/// `observer_innovation_time` of the real-sensor settings [s].
pub const REAL_SENSOR_INNOVATION_TIME: f64 = 0.5;
/// `sta_bandwidth` of the real-sensor settings [rad/s]: 4 loses a 20 ms
/// thruster lag the controller is not told about (87 N peak-to-peak), 2 a
/// 0.3 m/s current from astern (README, "Real sensors").
pub const REAL_SENSOR_STA_BANDWIDTH: f64 = 3.0;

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
    /// bleeding v ([`AntiWindup::Bleed`]), the CLIK's end-effector speed and
    /// rate limits lowered to [`REAL_ROBOT_MAX_SPEED`] and
    /// [`REAL_ROBOT_MAX_RATE`], and its base linear weight to
    /// [`REAL_ROBOT_WEIGHT_BASE_LINEAR`], its levelling on at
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

    /// The real-robot settings with the sensor design of README "Real
    /// sensors" (preset `real-sensors`): the observer given the model's
    /// dynamics ([`Self::observer_model`]), its linear band with the
    /// binomial gains of [`REAL_SENSOR_L`] at
    /// [`REAL_SENSOR_OBSERVER_BANDWIDTH`], and the STA limited to
    /// [`REAL_SENSOR_STA_BANDWIDTH`] instead of [`REAL_ROBOT_STA_BANDWIDTH`].
    pub fn for_real_sensors(self) -> Self {
        let [p, rest] = REAL_SENSOR_OBSERVER_BANDWIDTH;
        let [tp, ta, ty, tq] = REAL_SENSOR_INNOVATION_THRESHOLD;
        let [np, na, ny, nq] = REAL_SENSOR_NOISE_DESIGN;
        Self {
            observer_noise_design: Vec14::from_fn(|i, _| match i {
                0..3 => np,
                3..5 => na,
                5 => ny,
                _ => nq,
            }),
            observer_model: true,
            observer_innovation_threshold: Vec14::from_fn(|i, _| match i {
                0..3 => tp,
                3..5 => ta,
                5 => ty,
                _ => tq,
            }),
            observer_gain_max: REAL_SENSOR_GAIN_MAX,
            observer_innovation_time: REAL_SENSOR_INNOVATION_TIME,
            observer_l: Vec14::repeat(REAL_SENSOR_L),
            observer_bandwidth: Vec14::from_fn(|i, _| if i < 3 { p } else { rest }),
            sta_bandwidth: REAL_SENSOR_STA_BANDWIDTH,
            ..self.for_the_real_robot()
        }
    }

    /// Names the first invalid setting (and, for a rule between two
    /// settings, both).
    pub fn validate(&self) -> Result<(), String> {
        self.validate_gains()?;
        self.validate_delay_and_lag()?;
        self.validate_bandwidths()?;
        self.validate_schedule()?;
        self.validate_gate()?;
        self.reference.validate()?;
        self.validate_allocation()
    }

    /// The per-channel gain vectors: finite, >= 0 (L > 0).
    fn validate_gains(&self) -> Result<(), String> {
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
        Ok(())
    }

    /// The output delay and the lag model, and the measured forces both of
    /// their detected / predicted modes need.
    fn validate_delay_and_lag(&self) -> Result<(), String> {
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
        let tc = self.thruster_time_constant;
        if !(tc.is_finite() && (0.0..=THRUSTER_TIME_CONSTANT_MAX).contains(&tc)) {
            return Err(format!(
                "thruster_time_constant = {tc}, expected a value in 0..={THRUSTER_TIME_CONSTANT_MAX} s \
                 (0 = ideal thrusters)"
            ));
        }
        if tc > 0.0 && self.force_source != ForceSource::Measured {
            return Err(
                "thruster_time_constant > 0 needs observer_force_source = 1: the joint torques are computed \
                 for the measured thrust"
                    .to_string(),
            );
        }
        Ok(())
    }

    fn validate_schedule(&self) -> Result<(), String> {
        let vectors = [
            (
                "observer_innovation_threshold",
                &self.observer_innovation_threshold,
                "fixed",
            ),
            (
                "observer_noise_design",
                &self.observer_noise_design,
                "the band as designed",
            ),
        ];
        for (name, v, zero) in vectors {
            if let Some((i, x)) = v
                .iter()
                .enumerate()
                .find(|(_, x)| !(x.is_finite() && **x >= 0.0))
            {
                return Err(format!(
                    "{name}[{}] = {x}, expected a finite value >= 0 (0 = {zero})",
                    i + 1
                ));
            }
        }
        let g = self.observer_gain_max;
        if !(g.is_finite() && (1.0..=100.0).contains(&g)) {
            return Err(format!(
                "observer_gain_max = {g}, expected a value in 1..=100"
            ));
        }
        let t = self.observer_innovation_time;
        if !(t.is_finite() && t > 0.0 && t <= 100.0) {
            return Err(format!(
                "observer_innovation_time = {t}, expected a value in (0, 100] s"
            ));
        }
        Ok(())
    }

    fn validate_bandwidths(&self) -> Result<(), String> {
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
        Ok(())
    }

    fn validate_gate(&self) -> Result<(), String> {
        if !(self.measurement_gate.is_finite() && self.measurement_gate >= 0.0) {
            return Err(format!(
                "measurement_gate = {}, expected a finite value >= 0 (0 = off)",
                self.measurement_gate
            ));
        }
        if self.measurement_gate_samples > MEASUREMENT_GATE_SAMPLES_MAX {
            return Err(format!(
                "measurement_gate_samples = {}, expected an integer in 0..={MEASUREMENT_GATE_SAMPLES_MAX}",
                self.measurement_gate_samples
            ));
        }
        Ok(())
    }

    fn validate_allocation(&self) -> Result<(), String> {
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
