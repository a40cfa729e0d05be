//! The controller's variable table: [`VARIABLES`], one row per variable or
//! vector of variables with its explicit value reference, and
//! [`build_info`], which turns it into the model description (and so the
//! FMU's getters, setters, start values, modelDescription.xml and GUID). The
//! parameter rows also name their [`ControllerSettings`] field:
//! [`crate::settings`] reads and writes the settings through them, and every
//! parameter's start value is that field in [`fmu_defaults`].
//!
//! Adding a parameter is one row (at the next free value reference of its
//! type, so that no value reference in users' scripts moves) plus the stage
//! that uses the field.

use crate::controller::{AntiWindup, ControlLaw, ControllerSettings, ForceSource};
use crate::settings::fmu_defaults;
use aiauv_dynamics::{names, scenario};
use fmi2_export::fmi3::{Fmi3Spec, Split, Terminal, generalized_split};
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, ModelInfo, TableBuilder, Unit, VarType, Variability,
};
use std::slice::from_mut as one;

/// Value references the model's code and tests index [`fmi2_export::Values`]
/// with (the Reals unless said otherwise). Each is the `vr` of its row in
/// [`VARIABLES`], which [`build_info`] checks as it pushes the rows.
pub mod vr {
    pub const XI: usize = 0;
    pub const EE_SP_POSITION: usize = 14;
    pub const EE_SP_EULER: usize = 17;
    pub const THRUST_MEASURED: usize = 20;
    pub const TAU_Q_MEASURED: usize = 27;
    pub const TAU_THR: usize = 35;
    pub const TAU_Q: usize = 42;
    pub const XI_D: usize = 50;
    pub const ZETA_D: usize = 64;
    pub const X1_HAT: usize = 78;
    pub const X2_HAT: usize = 92;
    pub const X3_HAT: usize = 106;
    pub const SIGMA: usize = 120;
    pub const ALPHA: usize = 134;
    pub const EE_ERROR: usize = 148;
    pub const L: usize = 154;
    pub const EPSILON: usize = 168;
    pub const LAMBDA: usize = 182;
    pub const GAMMA1: usize = 196;
    pub const OMEGA1: usize = 210;
    pub const ALPHA_M: usize = 224;
    pub const ALPHA0: usize = 238;
    /// First of the reference's and the allocation's scalar settings
    /// (`ik_weight_base_linear` .. `measurement_gate`).
    pub const SETTINGS: usize = 252;
    pub const LINK_LENGTH: usize = 268;
    pub const LINK_VOLUME: usize = 277;
    /// First of the controller model's scalar parameters (`rho` .. `thrust_max`).
    pub const MODEL: usize = 286;
    pub const TAU_Q_MAX: usize = 294;
    pub const PD_KP: usize = 302;
    pub const PD_KD: usize = 316;
    pub const IK_BEND_GAIN: usize = 330;
    pub const IK_BEND_MIN: usize = 331;
    pub const IK_BEND_SHAPE: usize = 332;
    pub const THRUSTER_TIME_CONSTANT: usize = 340;
    pub const OBSERVER_BANDWIDTH: usize = 341;
    pub const STA_BANDWIDTH: usize = 355;
    pub const IK_LEVEL_GAIN: usize = 356;
    pub const THRUSTER_EFFECTIVENESS: usize = 357;
    pub const IK_UNLOAD_GAIN: usize = 364;
    pub const OBSERVER_INNOVATION_THRESHOLD: usize = 365;
    pub const OBSERVER_GAIN_MAX: usize = 379;
    pub const OBSERVER_INNOVATION_TIME: usize = 380;
    pub const OBSERVER_NOISE_DESIGN: usize = 381;
    pub const N_REAL: usize = 395;

    /// Integer value references (the export layer numbers each base type
    /// from 0 without gaps).
    pub const OUTPUT_DELAY_STEPS: usize = 0;
    pub const OBSERVER_FORCE_SOURCE: usize = 1;
    pub const MEASUREMENT_GATE_SAMPLES: usize = 2;
    pub const CONTROL_LAW: usize = 3;
    pub const ANTI_WINDUP: usize = 4;
    pub const THRUSTER_FAULT_DETECTION: usize = 5;
    pub const N_INTEGER: usize = 6;

    /// Boolean value references.
    pub const OBSERVER_START_FROM_MODEL: usize = 0;
    pub const OBSERVER_MODEL: usize = 1;
    pub const N_BOOLEAN: usize = 2;
}

/// Default end-effector set-point (position NED [m], Euler angles [rad]):
/// the paper's scenario, the end-effector pose of the plant's default `xi0`
/// (`aiauv_dynamics::scenario::XI0`, the bent start) plus the scenario's
/// offsets, rounded to 1e-6, by the function the system files' scenario uses
/// (`aiauv_system::Scenario::ee_setpoint`), so the FMUs with nothing but
/// their connections run the scenario the system files bind.
pub fn ee_setpoint_default() -> ([f64; 3], [f64; 3]) {
    scenario::default_ee_setpoint()
}

/// An Integer parameter: its FMI value from the settings, the settings from
/// it, and its range.
pub(crate) struct IntegerField {
    pub(crate) get: fn(&ControllerSettings) -> i32,
    pub(crate) set: fn(&mut ControllerSettings, i32),
    pub(crate) min: i32,
    pub(crate) max: i32,
}

/// What a row is, and for a parameter where its value lives.
pub(crate) enum Kind {
    /// A Real input; the start value of element `i` (0-based).
    Input(fn(usize) -> f64),
    /// A Real output the model writes.
    Output,
    /// Real parameters: the settings' field, `len` elements.
    Real(fn(&mut ControllerSettings) -> &mut [f64]),
    Integer(IntegerField),
    Boolean(fn(&mut ControllerSettings) -> &mut bool),
}

/// Unit of each element of a Real row.
#[derive(Clone, Copy)]
pub(crate) enum Units {
    None,
    All(&'static str),
    /// The unit of each element of xi (`names::XI`).
    Xi,
    /// The unit of each element of zeta (`names::ZETA`).
    Zeta,
    Each(&'static [&'static str]),
}

impl Units {
    fn of(self, i: usize) -> Option<&'static str> {
        match self {
            Units::None => None,
            Units::All(u) => Some(u),
            Units::Xi => Some(names::XI[i].unit),
            Units::Zeta => Some(names::ZETA[i].unit),
            Units::Each(u) => Some(u[i]),
        }
    }
}

/// One row of [`VARIABLES`]: a scalar (`len` 1, named `name`) or a vector
/// `name[1..len]` at the consecutive value references from `vr`.
///
/// `description` is a template for each element: `{i}` is its index from 1,
/// `{xi}` the symbol of that element of xi, `{thruster}` the thruster's
/// name, `{label}` the row's `labels[i]`.
pub(crate) struct Row {
    pub(crate) name: &'static str,
    pub(crate) vr: usize,
    pub(crate) len: usize,
    pub(crate) units: Units,
    pub(crate) labels: &'static [&'static str],
    pub(crate) description: &'static str,
    pub(crate) kind: Kind,
}

impl Row {
    /// The element names and descriptions (one for a scalar).
    fn elements(&self) -> impl Iterator<Item = (String, String)> + '_ {
        (0..self.len).map(move |i| {
            let name = match self.len {
                1 => self.name.to_string(),
                _ => format!("{}[{}]", self.name, i + 1),
            };
            let mut d = self.description.replace("{i}", &(i + 1).to_string());
            if d.contains("{xi}") {
                d = d.replace("{xi}", names::XI[i].symbol);
            }
            if d.contains("{thruster}") {
                d = d.replace("{thruster}", names::THRUSTERS[i]);
            }
            if d.contains("{label}") {
                d = d.replace("{label}", self.labels[i]);
            }
            (name, d)
        })
    }
}

/// Unit of d/dt xi and d^2/dt^2 xi per element.
const XI_RATE_UNITS: [&str; 14] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s",
    "rad/s", "rad/s", "rad/s",
];
const XI_ACC_UNITS: [&str; 14] = [
    "m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2",
    "rad/s2", "rad/s2", "rad/s2", "rad/s2",
];

const fn row(
    name: &'static str,
    vr: usize,
    len: usize,
    units: Units,
    description: &'static str,
    kind: Kind,
) -> Row {
    Row {
        name,
        vr,
        len,
        units,
        labels: &[],
        description,
        kind,
    }
}

/// A 14-vector of Real parameters, one element per channel of xi.
const fn channels(
    name: &'static str,
    vr: usize,
    units: Units,
    what: &'static str,
    field: fn(&mut ControllerSettings) -> &mut [f64],
) -> Row {
    row(name, vr, 14, units, what, Kind::Real(field))
}

/// A scalar Real parameter.
const fn real(
    name: &'static str,
    vr: usize,
    units: Units,
    description: &'static str,
    field: fn(&mut ControllerSettings) -> &mut [f64],
) -> Row {
    row(name, vr, 1, units, description, Kind::Real(field))
}

/// A 14-vector output, one element per channel of xi.
const fn output14(name: &'static str, vr: usize, units: Units, what: &'static str) -> Row {
    row(name, vr, 14, units, what, Kind::Output)
}

const fn integer(
    name: &'static str,
    vr: usize,
    description: &'static str,
    field: IntegerField,
) -> Row {
    row(name, vr, 1, Units::None, description, Kind::Integer(field))
}

/// Every variable, in value-reference order per base type (the order of
/// modelDescription.xml).
pub(crate) static VARIABLES: &[Row] = &[
    row(
        "xi",
        vr::XI,
        14,
        Units::Xi,
        "Measured configuration {xi} (connect from the plant's xi[{i}])",
        // The plant's default xi0: the controller starts consistently
        // in a master that does not propagate outputs in initialisation.
        Kind::Input(|i| scenario::XI0[i]),
    ),
    Row {
        labels: &["north", "east", "down"],
        ..row(
            "ee_setpoint_position",
            vr::EE_SP_POSITION,
            3,
            Units::All("m"),
            "End-effector set-point position, {label} (NED)",
            Kind::Input(|i| ee_setpoint_default().0[i]),
        )
    },
    Row {
        labels: &["roll phi", "pitch theta", "yaw psi"],
        ..row(
            "ee_setpoint_euler",
            vr::EE_SP_EULER,
            3,
            Units::All("rad"),
            "End-effector set-point orientation, {label} (R = Rz(psi) Ry(theta) Rx(phi), to NED)",
            Kind::Input(|i| ee_setpoint_default().1[i]),
        )
    },
    row(
        "thrust_measured",
        vr::THRUST_MEASURED,
        7,
        Units::All("N"),
        "Force {thruster} applied over the last communication step, as the plant reports it (connect from \
         the plant's thrust_applied[{i}]; used when observer_force_source = 1)",
        Kind::Input(|_| 0.0),
    ),
    row(
        "tau_q_measured",
        vr::TAU_Q_MEASURED,
        8,
        Units::All("N.m"),
        "Torque of joint {i} motor applied over the last communication step (connect from the plant's \
         tau_q_applied[{i}]; used when observer_force_source = 1)",
        Kind::Input(|_| 0.0),
    ),
    row(
        "tau_thr",
        vr::TAU_THR,
        7,
        Units::All("N"),
        "Commanded force of {thruster}, within +-thrust_max (connect to the plant's tau_thr[{i}])",
        Kind::Output,
    ),
    row(
        "tau_q",
        vr::TAU_Q,
        8,
        Units::All("N.m"),
        "Commanded torque of joint {i} motor, cancelling the thrusters' joint torques, within +-tau_q_max[{i}] \
         (connect to the plant's tau_q[{i}])",
        Kind::Output,
    ),
    output14(
        "xi_d",
        vr::XI_D,
        Units::Xi,
        "Reference configuration x1_d = xi_d (CLIK), {xi}",
    ),
    output14(
        "zeta_d",
        vr::ZETA_D,
        Units::Zeta,
        "Reference body-fixed velocity zeta_d (eq 6), {xi}",
    ),
    output14(
        "x1_hat",
        vr::X1_HAT,
        Units::Xi,
        "Observer estimate of x1 = xi (eq 10), {xi}",
    ),
    output14(
        "x2_hat",
        vr::X2_HAT,
        Units::Each(&XI_RATE_UNITS),
        "Observer estimate of x2 = J(eta2) zeta (eq 10), {xi}",
    ),
    output14(
        "x3_hat",
        vr::X3_HAT,
        Units::Each(&XI_ACC_UNITS),
        "Observer estimate of the unknown acceleration F (eq 12), {xi}",
    ),
    output14(
        "sigma",
        vr::SIGMA,
        Units::Xi,
        "Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s), {xi}",
    ),
    output14(
        "alpha",
        vr::ALPHA,
        Units::None,
        "Adaptive super-twisting gain alpha (eq 17-19), {xi}",
    ),
    Row {
        labels: &[
            "north",
            "east",
            "down",
            "rotation vector about north",
            "rotation vector about east",
            "rotation vector about down",
        ],
        ..row(
            "ee_error",
            vr::EE_ERROR,
            6,
            Units::Each(&["m", "m", "m", "rad", "rad", "rad"]),
            "Set-point minus measured end-effector pose (from xi and the controller's model), {label} (NED)",
            Kind::Output,
        )
    },
    channels(
        "L",
        vr::L,
        Units::None,
        "Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6), channel {i} ({xi})",
        |s| s.observer_l.as_mut_slice(),
    ),
    channels(
        "epsilon",
        vr::EPSILON,
        Units::None,
        "STA epsilon of beta (eq 18; paper: 1e-4), channel {i} ({xi})",
        |s| s.sta.epsilon.as_mut_slice(),
    ),
    channels(
        "lambda",
        vr::LAMBDA,
        Units::None,
        "STA lambda of beta (eq 18; paper: 0.1 base, 5 joints), channel {i} ({xi})",
        |s| s.sta.lambda.as_mut_slice(),
    ),
    channels(
        "gamma1",
        vr::GAMMA1,
        Units::None,
        "STA gamma1 of the adaptation (eq 19; paper: 1), channel {i} ({xi})",
        |s| s.sta.gamma1.as_mut_slice(),
    ),
    channels(
        "omega1",
        vr::OMEGA1,
        Units::None,
        "STA omega1 of the adaptation (eq 19; paper: 8), channel {i} ({xi})",
        |s| s.sta.omega1.as_mut_slice(),
    ),
    channels(
        "alpha_m",
        vr::ALPHA_M,
        Units::None,
        "STA boundary alpha_m of the adaptation (eq 19; paper: 0.005), channel {i} ({xi})",
        |s| s.sta.alpha_m.as_mut_slice(),
    ),
    channels(
        "alpha0",
        vr::ALPHA0,
        Units::None,
        "Initial adaptive gain alpha (not given in the paper), channel {i} ({xi})",
        |s| s.alpha0.as_mut_slice(),
    ),
    real(
        "ik_weight_base_linear",
        vr::SETTINGS,
        Units::None,
        "IK weight W of the base linear velocity (large: the joints do most of the work). Not given in the paper",
        |s| one(&mut s.reference.weight_base_linear),
    ),
    real(
        "ik_weight_base_angular",
        253,
        Units::None,
        "IK weight W of the base angular velocity. Not given in the paper",
        |s| one(&mut s.reference.weight_base_angular),
    ),
    real(
        "ik_weight_joint",
        254,
        Units::None,
        "IK weight W of a joint rate away from its limits (raised towards the limits, Chan-Dubey)",
        |s| one(&mut s.reference.weight_joint),
    ),
    real(
        "ik_damping_max",
        255,
        Units::None,
        "IK damped least squares: damping mu^2 reached at a kinematic singularity (0 away from it)",
        |s| one(&mut s.reference.damping_max),
    ),
    real(
        "ik_singular_threshold",
        256,
        Units::None,
        "IK: smallest eigenvalue of J W^-1 J^T below which damping starts",
        |s| one(&mut s.reference.singular_threshold),
    ),
    real(
        "ik_gain_position",
        257,
        Units::All("1/s"),
        "CLIK gain on the end-effector position error",
        |s| one(&mut s.reference.gain_position),
    ),
    real(
        "ik_gain_orientation",
        258,
        Units::All("1/s"),
        "CLIK gain on the end-effector orientation error",
        |s| one(&mut s.reference.gain_orientation),
    ),
    real(
        "ik_max_speed",
        259,
        Units::All("m/s"),
        "Largest commanded end-effector speed of the CLIK (norm limit of K e)",
        |s| one(&mut s.reference.max_speed),
    ),
    real(
        "ik_max_rate",
        260,
        Units::All("rad/s"),
        "Largest commanded end-effector angular rate of the CLIK",
        |s| one(&mut s.reference.max_rate),
    ),
    real(
        "ik_filter_time_constant",
        261,
        Units::All("s"),
        "Time constant of the critically damped filter on zeta_d (keeps x1_d_dot and x2_d_dot continuous)",
        |s| one(&mut s.reference.filter_time_constant),
    ),
    real(
        "joint_limit",
        262,
        Units::All("rad"),
        "Joint limit of the reference (the real robot's +-65 deg)",
        |s| one(&mut s.reference.joint_limit),
    ),
    real(
        "joint_limit_activation",
        263,
        Units::None,
        "Fraction of joint_limit where the joint-limit barrier (weighting and null-space term) starts",
        |s| one(&mut s.reference.joint_limit_activation),
    ),
    real(
        "ik_nullspace_gain",
        264,
        Units::All("1/s"),
        "Gain of the null-space term pushing joints away from their limits",
        |s| one(&mut s.reference.nullspace_gain),
    ),
    real(
        "alloc_singular_threshold",
        265,
        Units::None,
        "Allocation: smallest eigenvalue of T_base T_base^T below which damping starts",
        |s| one(&mut s.allocation.singular_threshold),
    ),
    real(
        "alloc_damping_max",
        266,
        Units::None,
        "Allocation damped least squares: damping mu^2 at a singular thruster configuration",
        |s| one(&mut s.allocation.damping_max),
    ),
    real(
        "measurement_gate",
        267,
        Units::None,
        "Largest credible jump [m or rad] of any xi element from the observer's one-step prediction; a sample \
         beyond it (a master handing 0.0 before its first exchange, a sensor spike) is replaced by the \
         prediction, with a warning. 0 = off",
        |s| one(&mut s.measurement_gate),
    ),
    row(
        "link_length",
        vr::LINK_LENGTH,
        9,
        Units::All("m"),
        "Controller model: length of link {i} (paper Table 1)",
        Kind::Real(|s| &mut s.params.link_length),
    ),
    row(
        "link_volume",
        vr::LINK_VOLUME,
        9,
        Units::All("m3"),
        "Controller model: volume of link {i} (paper Table 1 corrected: its volumes are 10x too large)",
        Kind::Real(|s| &mut s.params.link_volume),
    ),
    real(
        "rho",
        vr::MODEL,
        Units::All("kg/m3"),
        "Controller model: water density (masses rho V, added mass in M(q))",
        |s| one(&mut s.params.rho),
    ),
    real(
        "gravity",
        287,
        Units::All("m/s2"),
        "Controller model: gravity. Enters only the observer's start (observer_start_from_model): the \
         control law treats g(q, eta2) as part of the unknown F of eq (12), estimated by the observer",
        |s| one(&mut s.params.gravity),
    ),
    real(
        "radius",
        288,
        Units::All("m"),
        "Controller model: module radius (inertia, added mass)",
        |s| one(&mut s.params.radius),
    ),
    real(
        "buoyancy_ratio",
        289,
        Units::None,
        "Controller model: buoyancy over weight. Enters only the observer's start \
         (observer_start_from_model): g(q, eta2) is part of the observer's unknown F of eq (12)",
        |s| one(&mut s.params.buoyancy_ratio),
    ),
    real(
        "cg_below_cb",
        290,
        Units::All("m"),
        "Controller model: centre of gravity below the centre of buoyancy (enters M(q))",
        |s| one(&mut s.params.cg_below_cb),
    ),
    real(
        "added_mass_axial",
        291,
        Units::None,
        "Controller model: axial added-mass coefficient alpha (enters M(q))",
        |s| one(&mut s.params.added_mass_axial),
    ),
    real(
        "added_mass_ca",
        292,
        Units::None,
        "Controller model: transverse added-mass coefficient Ca (enters M(q))",
        |s| one(&mut s.params.added_mass_ca),
    ),
    real(
        "thrust_max",
        293,
        Units::All("N"),
        "Thrust limit the allocation respects (paper Section 4.3: 50 N)",
        |s| one(&mut s.params.thrust_max),
    ),
    row(
        "tau_q_max",
        vr::TAU_Q_MAX,
        8,
        Units::All("N.m"),
        "Torque limit of joint motor {i} the allocation respects (set it to the plant's tau_q_max[{i}])",
        Kind::Real(|s| &mut s.params.tau_q_max),
    ),
    channels(
        "pd_kp",
        vr::PD_KP,
        Units::All("1/s2"),
        "PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot, channel {i} ({xi})",
        |s| s.pd_kp.as_mut_slice(),
    ),
    channels(
        "pd_kd",
        vr::PD_KD,
        Units::All("1/s"),
        "PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot, channel {i} ({xi})",
        |s| s.pd_kd.as_mut_slice(),
    ),
    real(
        "ik_bend_gain",
        vr::IK_BEND_GAIN,
        Units::All("1/s"),
        "Gain of the IK null-space bend barrier: while the reference's bend |q_d| (norm over the 8 joints) is \
         below ik_bend_min, the joints bend out along their present shape at k (ik_bend_min - |q_d|) and the \
         base keeps the end effector on its task. Straight, the thrusters cannot hold the base roll (0 = off)",
        |s| one(&mut s.reference.bend_gain),
    ),
    real(
        "ik_bend_min",
        vr::IK_BEND_MIN,
        Units::All("rad"),
        "Smallest bend |q_d| (norm over the 8 joints) the IK bend barrier keeps (the scenario's bent start: 0.755)",
        |s| one(&mut s.reference.bend_min),
    ),
    row(
        "ik_bend_shape",
        vr::IK_BEND_SHAPE,
        8,
        Units::All("rad"),
        "Joint {i} of the shape (its direction only) the bend barrier bends a straight body into \
         (default: the scenario's bent start)",
        Kind::Real(|s| s.reference.bend_shape.as_mut_slice()),
    ),
    real(
        "thruster_time_constant",
        vr::THRUSTER_TIME_CONSTANT,
        Units::All("s"),
        "First-order time constant the controller assumes for the thrusters (set it to the plant's \
         thruster_time_constant; a factor 2 off either way is tolerated). 0 (default) = ideal thrusters, the \
         paper's controller, which settles with at most ~2 ms of lag. > 0: the base channels' super-twisting is \
         gain-limited to the bandwidth 1/T, the joint torques are computed for the thrust the plant will apply \
         (from thrust_measured), the output delay is detected from the joint torques; needs \
         observer_force_source = 1",
        |s| one(&mut s.thruster_time_constant),
    ),
    channels(
        "observer_bandwidth",
        vr::OBSERVER_BANDWIDTH,
        Units::All("rad/s"),
        "For measurement noise: bandwidth omega_o of the observer's linear band. Inside |e1| < L / omega_o^3 \
         the injections (11) are linear (poles about omega_o) and the control law leaves this element's \
         injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the \
         paper's observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise), channel {i} ({xi})",
        |s| s.observer_bandwidth.as_mut_slice(),
    ),
    real(
        "sta_bandwidth",
        vr::STA_BANDWIDTH,
        Units::All("rad/s"),
        "For measurement noise: largest gain omega_c of the super-twisting algorithm on every channel; near \
         the sliding surface it becomes a PI of proportional gain omega_c (alpha held) instead of a step that \
         zeroes sigma at once. 0 (default) = the paper's algorithm",
        |s| one(&mut s.sta_bandwidth),
    ),
    real(
        "ik_level_gain",
        vr::IK_LEVEL_GAIN,
        Units::All("1/s"),
        "Gain k_l of the IK null-space levelling term: while the largest thrust is above half of thrust_max \
         (full gain at 0.8), the reference descends the robot's hydrostatic potential in the end-effector \
         task's null space, so the body takes a shape whose restoring moments the thrusters can hold \
         (the rate is k_l W^-1 g(xi_d) / (W BG)). 0 (default) = off",
        |s| one(&mut s.reference.level_gain),
    ),
    // An output amid the parameters: each row took the next free value
    // reference, so that no earlier one moved.
    row(
        "thruster_effectiveness",
        vr::THRUSTER_EFFECTIVENESS,
        7,
        Units::None,
        "Force thruster {i} applies per newton commanded, as the allocation uses it: 1 unless \
         thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)",
        Kind::Output,
    ),
    real(
        "ik_unload_gain",
        vr::IK_UNLOAD_GAIN,
        Units::All("1/s"),
        "Gain k_u of the IK null-space unloading term: while the largest thrust is above half of thrust_max \
         and so is the thrust the reference's shape needs (to hold its gravity and buoyancy, or for a 1 N.m \
         roll correction), the reference descends that needed thrust in the end-effector task's null space: \
         the body takes the shape the thrusters hold most easily, which near the straight body means bending \
         for roll authority. 0 (default) = off",
        |s| one(&mut s.reference.unload_gain),
    ),
    channels(
        "observer_innovation_threshold",
        vr::OBSERVER_INNOVATION_THRESHOLD,
        Units::Xi,
        "Schedule of the observer's linear band: where the mean of the one-step prediction error over \
         observer_innovation_time reaches this value (and twice the error's RMS over 60 times as long) the \
         band's bandwidth is doubled, up to observer_gain_max times (noise averages out of the mean, a \
         disturbance not yet learnt does not). 0 (default) = fixed bandwidth; channel {i} ({xi})",
        |s| s.observer_innovation_threshold.as_mut_slice(),
    ),
    real(
        "observer_gain_max",
        vr::OBSERVER_GAIN_MAX,
        Units::None,
        "Largest scale of the observer band's bandwidth under its innovation schedule (>= 1)",
        |s| one(&mut s.observer_gain_max),
    ),
    real(
        "observer_innovation_time",
        vr::OBSERVER_INNOVATION_TIME,
        Units::All("s"),
        "Low-pass time of the innovation's mean of the observer band's schedule",
        |s| one(&mut s.observer_innovation_time),
    ),
    channels(
        "observer_noise_design",
        vr::OBSERVER_NOISE_DESIGN,
        Units::Xi,
        "Sensor noise the observer's linear band is designed for, as the RMS of the change of the one-step \
         prediction error between new samples (estimated over 0.1 s, the median over x y z, the attitude, the \
         joints): where the measured noise is below it the band quickens by (design / noise)^(1/2), up to \
         1000x, towards the paper's observer (L raised up to 6), and the STA's bandwidth with it up to 10 rad/s. \
         0 (default) = the band as designed whatever the noise; channel {i} ({xi})",
        |s| s.observer_noise_design.as_mut_slice(),
    ),
    integer(
        "output_delay_steps",
        vr::OUTPUT_DELAY_STEPS,
        "Steps between an output and the step over which the plant applies it: 0 = Gauss-Seidel master stepping \
         the controller first, 1 = Jacobi master (the STA then acts on sigma predicted one step ahead by (22), and, \
         with observer_force_source = 0, the observer is fed the output of two steps back), -1 = detect it every \
         step from which output the measured forces echo (default; needs observer_force_source = 1; with the \
         measured-force inputs not connected it falls back to 0)",
        IntegerField {
            get: |s| s.output_delay_steps.map_or(-1, |d| d as i32),
            // Out-of-range values map to 2, which validation rejects with its value.
            set: |s, v| {
                s.output_delay_steps = match v {
                    -1 => None,
                    d @ 0..=1 => Some(d as usize),
                    _ => Some(2),
                }
            },
            min: -1,
            max: 1,
        },
    ),
    integer(
        "observer_force_source",
        vr::OBSERVER_FORCE_SOURCE,
        "Force the observer's J M^-1 tau of (10) is computed from: 0 = the controller's own outputs, delayed by \
         output_delay_steps (needs only xi connected); 1 = the inputs thrust_measured and tau_q_measured (default: \
         connect them from the plant's thrust_applied and tau_q_applied: right in any master ordering, Jacobi or \
         Gauss-Seidel, and with thruster lag; while they stay exactly 0 as the controller commands non-zero \
         forces, i.e. not connected, the controller uses its own outputs and says so once)",
        IntegerField {
            get: |s| match s.force_source {
                ForceSource::OwnOutput => 0,
                ForceSource::Measured => 1,
            },
            set: |s, v| {
                s.force_source = match v {
                    0 => ForceSource::OwnOutput,
                    _ => ForceSource::Measured,
                }
            },
            min: 0,
            max: 1,
        },
    ),
    integer(
        "measurement_gate_samples",
        vr::MEASUREMENT_GATE_SAMPLES,
        "Consecutive samples the measurement gate may replace; the next one restarts the observer and the reference \
         at the measurement, with a warning",
        IntegerField {
            get: |s| s.measurement_gate_samples as i32,
            // Out-of-range values map to 1001, which validation rejects.
            set: |s, v| s.measurement_gate_samples = v.clamp(0, 1001) as usize,
            min: 0,
            max: 1000,
        },
    ),
    integer(
        "control_law",
        vr::CONTROL_LAW,
        "Law on the observer's tracking error inside (21): 0 = the paper's adaptive super-twisting algorithm \
         (default), 1 = the baseline computed-torque PD (gains pd_kp, pd_kd) with the same reference, observer, \
         model terms and allocation",
        IntegerField {
            get: |s| match s.control_law {
                ControlLaw::SuperTwisting => 0,
                ControlLaw::Pd => 1,
            },
            set: |s, v| {
                s.control_law = match v {
                    0 => ControlLaw::SuperTwisting,
                    _ => ControlLaw::Pd,
                }
            },
            min: 0,
            max: 1,
        },
    ),
    integer(
        "anti_windup",
        vr::ANTI_WINDUP,
        "Super-twisting on a step whose command the allocation clipped: 0 = nothing, 1 = alpha held and v takes \
         the acceleration deficit (default), 2 = alpha held and v bled towards 0 at 15/s (the real-robot settings: \
         with 1 a clipped thruster writes its coupled deficit into every channel's v, and a 0.5 m/s current \
         loses 4 of 8 directions; left to integrate, v winds up under long saturation)",
        IntegerField {
            get: |s| match s.anti_windup {
                AntiWindup::Off => 0,
                AntiWindup::BackCalculation => 1,
                AntiWindup::Bleed => 2,
            },
            set: |s, v| {
                s.anti_windup = match v {
                    0 => AntiWindup::Off,
                    2 => AntiWindup::Bleed,
                    _ => AntiWindup::BackCalculation,
                }
            },
            min: 0,
            max: 2,
        },
    ),
    integer(
        "thruster_fault_detection",
        vr::THRUSTER_FAULT_DETECTION,
        "1 = estimate each thruster's effectiveness from thrust_measured (a least-squares fit of applied on \
         commanded force over the last 0.2 s) and, once one delivers less than half its command, allocate \
         with its effective force (a dead one is left out) and say so; the real-robot settings. 0 (default) \
         = the allocation counts on every thruster. Needs observer_force_source = 1 with the inputs connected",
        IntegerField {
            get: |s| i32::from(s.thruster_fault_detection),
            set: |s, v| s.thruster_fault_detection = v != 0,
            min: 0,
            max: 1,
        },
    ),
    row(
        "observer_start_from_model",
        vr::OBSERVER_START_FROM_MODEL,
        1,
        Units::None,
        "Start the observer's x3_hat at the controller model's acceleration at rest, -J M^-1 g(xi) \
         (gravity and buoyancy), instead of 0: x3_hat moves at most k3 = 6 L per second, and from 0 \
         it needs ~50 ms to learn the bent shape's roll acceleration while the thrusters saturate. \
         The paper gives no initial estimate",
        Kind::Boolean(|s| &mut s.observer_start_from_model),
    ),
    row(
        "observer_model",
        vr::OBSERVER_MODEL,
        1,
        Units::None,
        "Give the observer and the law (21) the controller model's dynamics: the observer's known input is \
         J M^-1 (tau - C zeta - D zeta - g) + J_dot zeta at the estimate, so x3_hat estimates only what the model \
         does not know, and M, J and T are evaluated at the estimate x1_hat instead of the raw sample (a filtered \
         configuration for noisy sensors). false = the paper's observer, all but J M^-1 tau in the unknown F",
        Kind::Boolean(|s| &mut s.observer_model),
    ),
];

/// Pushes the variables of `row` with their start values from `defaults`.
fn push_row(b: &mut TableBuilder, row: &Row, defaults: &ControllerSettings) {
    use Causality::*;
    use Variability::*;
    let what = row.name;
    match &row.kind {
        Kind::Integer(_) => b.expect_integer_at(row.vr, what),
        Kind::Boolean(_) => b.expect_boolean_at(row.vr, what),
        _ => b.expect_real_at(row.vr, what),
    }
    let mut d = defaults.clone();
    for (i, (name, description)) in row.elements().enumerate() {
        let unit = row.units.of(i);
        match &row.kind {
            Kind::Input(start) => {
                b.real(name, description, Input, Continuous, Some(start(i)), unit)
            }
            Kind::Output => b.real(name, description, Output, Discrete, None, unit),
            Kind::Real(field) => {
                let start = field(&mut d)[i];
                b.real(name, description, Parameter, Fixed, Some(start), unit)
            }
            Kind::Integer(f) => {
                let var_type = VarType::Integer {
                    start: Some((f.get)(&d)),
                    min: Some(f.min),
                    max: Some(f.max),
                };
                b.push(name, description, Parameter, Fixed, var_type)
            }
            Kind::Boolean(field) => {
                let var_type = VarType::Boolean {
                    start: Some(*field(&mut d)),
                };
                b.push(name, description, Parameter, Fixed, var_type)
            }
        }
    }
}

fn units() -> Vec<Unit> {
    // Exponents from the one catalogue both FMUs use; this order is the XML's.
    fmi2_export::units::units(&[
        "m", "m/s", "m/s2", "m3", "rad", "rad/s", "rad/s2", "s", "1/s", "kg/m3", "N", "N.m", "1/s2",
    ])
}

/// The variable table and the rest of modelDescription.xml (built once, by
/// [`crate::ControllerModel`]'s `info()`).
pub(crate) fn build_info() -> ModelInfo {
    let defaults = fmu_defaults();
    let mut b = TableBuilder::new();
    for row in VARIABLES {
        push_row(&mut b, row, &defaults);
    }
    b.expect_real_at(vr::N_REAL, "end of Real variables");
    b.expect_integer_at(vr::N_INTEGER, "end of Integer variables");
    b.expect_boolean_at(vr::N_BOOLEAN, "end of Boolean variables");
    ModelInfo {
        model_name: "aiauv_controller",
        model_identifier: "aiauv_controller",
        description: "Trajectory-tracking controller of the Eelume-class AIAUV: inverse-kinematics reference, \
                      third-order sliding-mode observer, adaptive super-twisting control and thruster \
                      allocation (Borlaug, Pettersen, Gravdahl)",
        author: "AIAUV co-simulation team",
        version: env!("CARGO_PKG_VERSION"),
        copyright: "AIAUV co-simulation team",
        license: "MIT OR Apache-2.0",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 1e-3,
        },
        units: units(),
        log_categories: vec![(
            "logController",
            "Controller messages (parameters, singular configurations, saturation, faults)",
        )],
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
        },
        variables: b.finish(),
        fmi3: fmi3_spec(),
    }
}

/// The FMI 3.0 arrays and terminals: every vector laid out like xi = [eta1;
/// eta2; q] or zeta = [nu1; nu2; dq] split by unit in the paper's names.
fn fmi3_spec() -> Fmi3Spec {
    const JOINTS: usize = 8;
    let split = |array, names: [&str; 3], what: &str| {
        generalized_split(
            array,
            names.map(String::from),
            ["base position part", "base orientation part", "joint part"]
                .map(|p| format!("{what}, {p}")),
            JOINTS,
        )
    };
    // array_eta1, array_eta2, array_q.
    let suffixed = |array: &'static str, what: &str| {
        generalized_split(
            array,
            ["eta1", "eta2", "q"].map(|p| format!("{array}_{p}")),
            ["base position part", "base orientation part", "joint part"]
                .map(|p| format!("{what}, {p}")),
            JOINTS,
        )
    };
    let members = |list: &[(&str, &str)]| -> Vec<(String, String)> {
        list.iter()
            .map(|(v, m)| (v.to_string(), m.to_string()))
            .collect()
    };
    Fmi3Spec {
        splits: vec![
            split("xi", ["eta1", "eta2", "q"], "Measured configuration xi"),
            split(
                "xi_d",
                ["eta1_d", "eta2_d", "q_d"],
                "Reference configuration xi_d",
            ),
            split(
                "zeta_d",
                ["nu1_d", "nu2_d", "dq_d"],
                "Reference velocity zeta_d",
            ),
            suffixed("x1_hat", "Observer estimate x1_hat"),
            suffixed("x2_hat", "Observer estimate x2_hat"),
            suffixed("x3_hat", "Observer estimate x3_hat"),
            suffixed(
                "observer_innovation_threshold",
                "Observer innovation threshold",
            ),
            suffixed("observer_noise_design", "Observer noise design"),
            suffixed("sigma", "Sliding variable sigma"),
            Split {
                array: "ee_error",
                parts: vec![
                    (
                        "ee_error_position".into(),
                        3,
                        "End-effector position error".into(),
                    ),
                    (
                        "ee_error_rotation".into(),
                        3,
                        "End-effector orientation error".into(),
                    ),
                ],
            },
        ],
        terminals: vec![
            Terminal {
                name: "actuators",
                description: "Actuator bus: thruster forces and joint torques (eq. 2), to the plant",
                members: members(&[("tau_thr", "tau_thr"), ("tau_q", "tau_q")]),
            },
            Terminal {
                name: "sensors",
                description: "Sensor bus: the measured configuration xi = [eta1; eta2; q] and the applied forces, from the plant",
                members: members(&[
                    ("eta1", "eta1"),
                    ("eta2", "eta2"),
                    ("q", "q"),
                    ("thrust_measured", "thrust"),
                    ("tau_q_measured", "tau_q"),
                ]),
            },
        ],
    }
}
