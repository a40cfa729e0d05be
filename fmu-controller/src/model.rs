//! The controller model behind the FMU: the variable table (one source of
//! truth for get/set, modelDescription.xml and the GUID) and the mapping
//! between FMI values and [`crate::controller::Controller`].

use std::sync::OnceLock;

use crate::allocation::AllocationSettings;
use crate::allocation::{AllocationStatus, Allocator};
use crate::controller::{
    ALPHA0_DEFAULT, Controller, ControllerOutput, ControllerSettings, ControllerState,
    Discretization, ForceSource, MEASUREMENT_GATE_SAMPLES_DEFAULT, MeasuredForces,
    MeasurementStatus, OBSERVER_SUBSTEPS_DEFAULT, StepError, Vec15, paper_sta_gains,
};
use crate::observer::SlidingModeObserver;
use crate::reference::{ReferenceState, ReferenceStatus};
use crate::sta::{AdaptiveSuperTwisting, StaGains};
use crate::types::{Joints, N_DOF, Thrusts, Vec14};
use aiauv_dynamics::Params;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::names;
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, Log, Model, ModelError, ModelInfo, Severity,
    TableBuilder, Unit, Values, VarType, Variability,
};
use nalgebra::{Isometry3, Translation3, Vector3, Vector6};

/// Value references of the Real variables, in table order. [`build_info`]
/// checks each offset as it pushes the variables, so these cannot drift.
pub mod vr {
    pub const XI: usize = 0;
    pub const EE_SP_POSITION: usize = XI + 14;
    pub const EE_SP_EULER: usize = EE_SP_POSITION + 3;
    pub const THRUST_MEASURED: usize = EE_SP_EULER + 3;
    pub const TAU_Q_MEASURED: usize = THRUST_MEASURED + 7;
    pub const TAU_THR: usize = TAU_Q_MEASURED + 8;
    pub const TAU_Q: usize = TAU_THR + 7;
    pub const XI_D: usize = TAU_Q + 8;
    pub const ZETA_D: usize = XI_D + 14;
    pub const X1_HAT: usize = ZETA_D + 14;
    pub const X2_HAT: usize = X1_HAT + 14;
    pub const X3_HAT: usize = X2_HAT + 14;
    pub const SIGMA: usize = X3_HAT + 14;
    pub const ALPHA: usize = SIGMA + 14;
    pub const EE_ERROR: usize = ALPHA + 14;
    pub const L: usize = EE_ERROR + 6;
    pub const EPSILON: usize = L + 14;
    pub const LAMBDA: usize = EPSILON + 14;
    pub const GAMMA1: usize = LAMBDA + 14;
    pub const OMEGA1: usize = GAMMA1 + 14;
    pub const ALPHA_M: usize = OMEGA1 + 14;
    pub const ALPHA0: usize = ALPHA_M + 14;
    /// First of [`super::SETTINGS`].
    pub const SETTINGS: usize = ALPHA0 + 14;
    pub const LINK_LENGTH: usize = SETTINGS + super::SETTINGS.len();
    pub const LINK_VOLUME: usize = LINK_LENGTH + 9;
    /// First of [`super::MODEL_PARAMS`].
    pub const MODEL: usize = LINK_VOLUME + 9;
    pub const N_REAL: usize = MODEL + super::MODEL_PARAMS.len();

    /// Integer value references.
    pub const OBSERVER_SUBSTEPS: usize = 0;
    pub const DISCRETIZATION: usize = 1;
    pub const OUTPUT_DELAY_STEPS: usize = 2;
    pub const OBSERVER_FORCE_SOURCE: usize = 3;
    pub const MEASUREMENT_GATE_SAMPLES: usize = 4;
    pub const N_INTEGER: usize = 5;

    /// Boolean value references.
    pub const OBSERVER_START_FROM_MODEL: usize = 0;
    pub const N_BOOLEAN: usize = 1;
}

/// Default end-effector set-point of the default scenario (the plant starts
/// straight and level at the origin, head tip at x = 2.99 m): move the head
/// tip 0.3 m forward, 0.3 m to starboard and 0.2 m down and turn it 0.2 rad
/// to starboard, which bends the body (the straight shape cannot roll with
/// its thrusters) and moves the base a little, as in the paper's Fig. 2-3.
pub const EE_SETPOINT_POSITION_DEFAULT: [f64; 3] = [3.29, 0.3, 0.2];
pub const EE_SETPOINT_EULER_DEFAULT: [f64; 3] = [0.0, 0.0, 0.2];

type SettingField = fn(&mut ControllerSettings) -> &mut f64;

/// Scalar settings of the reference generator and the allocation:
/// (name, unit, description, field).
pub const SETTINGS: &[(&str, Option<&str>, &str, SettingField)] = &[
    (
        "ik_weight_base_linear",
        None,
        "IK weight W of the base linear velocity (large: the joints do most of the work). Not given in the paper",
        |s| &mut s.reference.weight_base_linear,
    ),
    (
        "ik_weight_base_angular",
        None,
        "IK weight W of the base angular velocity. Not given in the paper",
        |s| &mut s.reference.weight_base_angular,
    ),
    (
        "ik_weight_joint",
        None,
        "IK weight W of a joint rate away from its limits (raised towards the limits, Chan-Dubey)",
        |s| &mut s.reference.weight_joint,
    ),
    (
        "ik_damping_max",
        None,
        "IK damped least squares: damping mu^2 reached at a kinematic singularity (0 away from it)",
        |s| &mut s.reference.damping_max,
    ),
    (
        "ik_singular_threshold",
        None,
        "IK: smallest eigenvalue of J W^-1 J^T below which damping starts",
        |s| &mut s.reference.singular_threshold,
    ),
    (
        "ik_gain_position",
        Some("1/s"),
        "CLIK gain on the end-effector position error",
        |s| &mut s.reference.gain_position,
    ),
    (
        "ik_gain_orientation",
        Some("1/s"),
        "CLIK gain on the end-effector orientation error",
        |s| &mut s.reference.gain_orientation,
    ),
    (
        "ik_max_speed",
        Some("m/s"),
        "Largest commanded end-effector speed of the CLIK (norm limit of K e)",
        |s| &mut s.reference.max_speed,
    ),
    (
        "ik_max_rate",
        Some("rad/s"),
        "Largest commanded end-effector angular rate of the CLIK",
        |s| &mut s.reference.max_rate,
    ),
    (
        "ik_filter_time_constant",
        Some("s"),
        "Time constant of the critically damped filter on zeta_d (keeps x1_d_dot and x2_d_dot continuous)",
        |s| &mut s.reference.filter_time_constant,
    ),
    (
        "joint_limit",
        Some("rad"),
        "Joint limit of the reference (the real robot's +-65 deg)",
        |s| &mut s.reference.joint_limit,
    ),
    (
        "joint_limit_activation",
        None,
        "Fraction of joint_limit where the joint-limit barrier (weighting and null-space term) starts",
        |s| &mut s.reference.joint_limit_activation,
    ),
    (
        "ik_nullspace_gain",
        Some("1/s"),
        "Gain of the null-space term pushing joints away from their limits",
        |s| &mut s.reference.nullspace_gain,
    ),
    (
        "alloc_singular_threshold",
        None,
        "Allocation: smallest eigenvalue of T_base T_base^T below which damping starts",
        |s| &mut s.allocation.singular_threshold,
    ),
    (
        "alloc_damping_max",
        None,
        "Allocation damped least squares: damping mu^2 at a singular thruster configuration",
        |s| &mut s.allocation.damping_max,
    ),
    (
        "measurement_gate",
        None,
        "Largest credible jump [m or rad] of any xi element from the observer's one-step prediction; a sample \
         beyond it (a master handing 0.0 before its first exchange, a sensor spike) is replaced by the \
         prediction, with a warning. 0 = off",
        |s| &mut s.measurement_gate,
    ),
];

type ParamField = fn(&mut Params) -> &mut f64;

/// The controller's own model: the plant's parameters of the same names.
pub const MODEL_PARAMS: &[(&str, Option<&str>, &str, ParamField)] = &[
    (
        "rho",
        Some("kg/m3"),
        "Controller model: water density (masses rho V, added mass in M(q))",
        |p| &mut p.rho,
    ),
    (
        "gravity",
        Some("m/s2"),
        "Controller model: gravity. Enters only the observer's start (observer_start_from_model): the \
         control law treats g(q, eta2) as part of the unknown F of eq (12), estimated by the observer",
        |p| &mut p.gravity,
    ),
    (
        "radius",
        Some("m"),
        "Controller model: module radius (inertia, added mass)",
        |p| &mut p.radius,
    ),
    (
        "buoyancy_ratio",
        None,
        "Controller model: buoyancy over weight. Enters only the observer's start \
         (observer_start_from_model): g(q, eta2) is part of the observer's unknown F of eq (12)",
        |p| &mut p.buoyancy_ratio,
    ),
    (
        "cg_below_cb",
        Some("m"),
        "Controller model: centre of gravity below the centre of buoyancy (enters M(q))",
        |p| &mut p.cg_below_cb,
    ),
    (
        "added_mass_axial",
        None,
        "Controller model: axial added-mass coefficient alpha (enters M(q))",
        |p| &mut p.added_mass_axial,
    ),
    (
        "added_mass_ca",
        None,
        "Controller model: transverse added-mass coefficient Ca (enters M(q))",
        |p| &mut p.added_mass_ca,
    ),
    (
        "thrust_max",
        Some("N"),
        "Thrust limit the allocation respects (paper Section 4.3: 50 N)",
        |p| &mut p.thrust_max,
    ),
];

/// Unit of d/dt xi and d^2/dt^2 xi per element.
const XI_RATE_UNITS: [&str; 14] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s",
    "rad/s", "rad/s", "rad/s",
];
const XI_ACC_UNITS: [&str; 14] = [
    "m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2",
    "rad/s2", "rad/s2", "rad/s2", "rad/s2",
];

/// The HTML body of documentation/index.html (the packaging tool appends the
/// generated variables table).
pub const DOCUMENTATION_HTML: &str = include_str!("../doc/body.html");

fn units() -> Vec<Unit> {
    // Exponents from the one catalogue both FMUs use; this order is the XML's.
    fmi2_export::units::units(&[
        "m", "m/s", "m/s2", "m3", "rad", "rad/s", "rad/s2", "s", "1/s", "kg/m3", "N", "N.m",
    ])
}

/// One 14-vector of gains/parameters with the paper's value in the description.
fn gains(
    b: &mut TableBuilder,
    offset: usize,
    name: &str,
    what: &str,
    default: &Vec14,
    unit: Option<&'static str>,
) {
    b.expect_real_at(offset, name);
    for i in 0..N_DOF {
        b.real(
            format!("{name}[{}]", i + 1),
            format!("{what}, channel {} ({})", i + 1, names::XI[i].symbol),
            Causality::Parameter,
            Variability::Fixed,
            Some(default[i]),
            unit,
        );
    }
}

fn build_info() -> ModelInfo {
    let d = ControllerSettings::default();
    let mut b = TableBuilder::new();
    use Causality::*;
    use Variability::*;

    b.expect_real_at(vr::XI, "xi");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi[{}]", i + 1),
            format!(
                "Measured configuration {} (connect from the plant's xi[{}])",
                c.symbol,
                i + 1
            ),
            Input,
            Continuous,
            Some(0.0),
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::EE_SP_POSITION, "ee_setpoint_position");
    for (k, axis) in ["north", "east", "down"].iter().enumerate() {
        b.real(
            format!("ee_setpoint_position[{}]", k + 1),
            format!("End-effector set-point position, {axis} (NED)"),
            Input,
            Continuous,
            Some(EE_SETPOINT_POSITION_DEFAULT[k]),
            Some("m"),
        );
    }
    b.expect_real_at(vr::EE_SP_EULER, "ee_setpoint_euler");
    for (k, angle) in ["roll phi", "pitch theta", "yaw psi"].iter().enumerate() {
        b.real(
            format!("ee_setpoint_euler[{}]", k + 1),
            format!("End-effector set-point orientation, {angle} (R = Rz(psi) Ry(theta) Rx(phi), to NED)"),
            Input,
            Continuous,
            Some(EE_SETPOINT_EULER_DEFAULT[k]),
            Some("rad"),
        );
    }
    b.expect_real_at(vr::THRUST_MEASURED, "thrust_measured");
    for (j, n) in names::THRUSTERS.iter().enumerate() {
        b.real(
            format!("thrust_measured[{}]", j + 1),
            format!(
                "Force {n} applied over the last communication step, as the plant reports it (connect from the \
                 plant's thrust_applied[{}]; used when observer_force_source = 1)",
                j + 1
            ),
            Input,
            Continuous,
            Some(0.0),
            Some("N"),
        );
    }
    b.expect_real_at(vr::TAU_Q_MEASURED, "tau_q_measured");
    for i in 0..8 {
        b.real(
            format!("tau_q_measured[{}]", i + 1),
            format!(
                "Torque of joint {} motor applied over the last communication step (connect from the plant's \
                 tau_q_applied[{}]; used when observer_force_source = 1)",
                i + 1,
                i + 1
            ),
            Input,
            Continuous,
            Some(0.0),
            Some("N.m"),
        );
    }
    b.expect_real_at(vr::TAU_THR, "tau_thr");
    for (j, n) in names::THRUSTERS.iter().enumerate() {
        b.real(
            format!("tau_thr[{}]", j + 1),
            format!(
                "Commanded force of {n}, within +-thrust_max (connect to the plant's tau_thr[{}])",
                j + 1
            ),
            Output,
            Discrete,
            None,
            Some("N"),
        );
    }
    b.expect_real_at(vr::TAU_Q, "tau_q");
    for i in 0..8 {
        b.real(
            format!("tau_q[{}]", i + 1),
            format!(
                "Commanded torque of joint {} motor, cancelling the thrusters' joint torques (connect to the plant's tau_q[{}])",
                i + 1,
                i + 1
            ),
            Output,
            Discrete,
            None,
            Some("N.m"),
        );
    }
    let vec_out = |b: &mut TableBuilder,
                   offset: usize,
                   name: &str,
                   what: &str,
                   units: &dyn Fn(usize) -> &'static str| {
        b.expect_real_at(offset, name);
        for (i, c) in names::XI.iter().enumerate() {
            b.real(
                format!("{name}[{}]", i + 1),
                format!("{what}, {}", c.symbol),
                Output,
                Discrete,
                None,
                Some(units(i)),
            );
        }
    };
    vec_out(
        &mut b,
        vr::XI_D,
        "xi_d",
        "Reference configuration x1_d = xi_d (CLIK)",
        &|i| names::XI[i].unit,
    );
    vec_out(
        &mut b,
        vr::ZETA_D,
        "zeta_d",
        "Reference body-fixed velocity zeta_d (eq 6)",
        &|i| names::ZETA[i].unit,
    );
    vec_out(
        &mut b,
        vr::X1_HAT,
        "x1_hat",
        "Observer estimate of x1 = xi (eq 10)",
        &|i| names::XI[i].unit,
    );
    vec_out(
        &mut b,
        vr::X2_HAT,
        "x2_hat",
        "Observer estimate of x2 = J(eta2) zeta (eq 10)",
        &|i| XI_RATE_UNITS[i],
    );
    vec_out(
        &mut b,
        vr::X3_HAT,
        "x3_hat",
        "Observer estimate of the unknown acceleration F (eq 12)",
        &|i| XI_ACC_UNITS[i],
    );
    vec_out(
        &mut b,
        vr::SIGMA,
        "sigma",
        "Sliding variable sigma_hat = (x1_hat - x1_d) + (x2_hat - x2_d) (eq 15; the rate part counts with 1 s)",
        &|i| names::XI[i].unit,
    );
    b.expect_real_at(vr::ALPHA, "alpha");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("alpha[{}]", i + 1),
            format!(
                "Adaptive super-twisting gain alpha (eq 17-19), {}",
                c.symbol
            ),
            Output,
            Discrete,
            None,
            None,
        );
    }
    b.expect_real_at(vr::EE_ERROR, "ee_error");
    for (k, (unit, what)) in [
        ("m", "north"),
        ("m", "east"),
        ("m", "down"),
        ("rad", "rotation vector about north"),
        ("rad", "rotation vector about east"),
        ("rad", "rotation vector about down"),
    ]
    .iter()
    .enumerate()
    {
        b.real(
            format!("ee_error[{}]", k + 1),
            format!("Set-point minus measured end-effector pose (from xi and the controller's model), {what} (NED)"),
            Output,
            Discrete,
            None,
            Some(unit),
        );
    }

    let paper = paper_sta_gains();
    gains(
        &mut b,
        vr::L,
        "L",
        "Observer gain L: k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L (eq 11; paper: 6)",
        &d.observer_l,
        None,
    );
    gains(
        &mut b,
        vr::EPSILON,
        "epsilon",
        "STA epsilon of beta (eq 18; paper: 1e-4)",
        &paper.epsilon,
        None,
    );
    gains(
        &mut b,
        vr::LAMBDA,
        "lambda",
        "STA lambda of beta (eq 18; paper: 0.1 base, 5 joints)",
        &paper.lambda,
        None,
    );
    gains(
        &mut b,
        vr::GAMMA1,
        "gamma1",
        "STA gamma1 of the adaptation (eq 19; paper: 1)",
        &paper.gamma1,
        None,
    );
    gains(
        &mut b,
        vr::OMEGA1,
        "omega1",
        "STA omega1 of the adaptation (eq 19; paper: 8)",
        &paper.omega1,
        None,
    );
    gains(
        &mut b,
        vr::ALPHA_M,
        "alpha_m",
        "STA boundary alpha_m of the adaptation (eq 19; paper: 0.005)",
        &paper.alpha_m,
        None,
    );
    gains(
        &mut b,
        vr::ALPHA0,
        "alpha0",
        "Initial adaptive gain alpha (not given in the paper)",
        &Vec14::repeat(ALPHA0_DEFAULT),
        None,
    );

    b.expect_real_at(vr::SETTINGS, "settings");
    for (name, unit, desc, field) in SETTINGS {
        let mut s = d.clone();
        let start = *field(&mut s);
        b.real(
            name.to_string(),
            desc.to_string(),
            Parameter,
            Fixed,
            Some(start),
            *unit,
        );
    }
    b.expect_real_at(vr::LINK_LENGTH, "link_length");
    for (i, l) in d.params.link_length.iter().enumerate() {
        b.real(
            format!("link_length[{}]", i + 1),
            format!("Controller model: length of link {} (paper Table 1)", i + 1),
            Parameter,
            Fixed,
            Some(*l),
            Some("m"),
        );
    }
    b.expect_real_at(vr::LINK_VOLUME, "link_volume");
    for (i, v) in d.params.link_volume.iter().enumerate() {
        b.real(
            format!("link_volume[{}]", i + 1),
            format!(
                "Controller model: volume of link {} (paper Table 1 corrected: its volumes are 10x too large)",
                i + 1
            ),
            Parameter,
            Fixed,
            Some(*v),
            Some("m3"),
        );
    }
    b.expect_real_at(vr::MODEL, "model parameters");
    for (name, unit, desc, field) in MODEL_PARAMS {
        let mut p = d.params.clone();
        let start = *field(&mut p);
        b.real(
            name.to_string(),
            desc.to_string(),
            Parameter,
            Fixed,
            Some(start),
            *unit,
        );
    }
    b.expect_real_at(vr::N_REAL, "end of Real variables");

    // Every Integer is a fixed parameter with a start value and a range.
    let int = |b: &mut TableBuilder,
               vr: usize,
               name: &str,
               description: &str,
               start: i32,
               min: i32,
               max: i32| {
        b.expect_integer_at(vr, name);
        b.push(
            name,
            description,
            Parameter,
            Fixed,
            VarType::Integer {
                start: Some(start),
                min: Some(min),
                max: Some(max),
            },
        );
    };
    int(
        &mut b,
        vr::OBSERVER_SUBSTEPS,
        "observer_substeps",
        "Forward-Euler sub-steps of the sliding-mode observer per communication step \
         (measurement held; the paper ran everything at 1e-5 s)",
        OBSERVER_SUBSTEPS_DEFAULT as i32,
        1,
        10_000,
    );
    int(
        &mut b,
        vr::DISCRETIZATION,
        "discretization",
        "Discretisation of the observer (10) and the super-twisting algorithm (16): 1 = implicit Euler with \
         set-valued sgn (default, no numerical chattering), 0 = forward Euler (controller.md's baseline, \
         diverges in the closed-loop step study at every step tried, down to 1e-4 s; the paper used 1e-5 s)",
        1,
        0,
        1,
    );
    int(
        &mut b,
        vr::OUTPUT_DELAY_STEPS,
        "output_delay_steps",
        "Steps between an output and the step over which the plant applies it: 0 = Gauss-Seidel master stepping \
         the controller first (default), 1 = Jacobi master (the STA then acts on sigma predicted one step ahead by \
         (22), and, with observer_force_source = 0, the observer is fed the output of two steps back), -1 = detect \
         it every step from which output the measured forces echo (needs observer_force_source = 1; the shipped \
         system files use it)",
        0,
        -1,
        1,
    );
    int(
        &mut b,
        vr::OBSERVER_FORCE_SOURCE,
        "observer_force_source",
        "Force the observer's J M^-1 tau of (10) is computed from: 0 = the controller's own outputs, delayed by \
         output_delay_steps (default; needs only xi connected); 1 = the inputs thrust_measured and tau_q_measured \
         (connect them from the plant's thrust_applied and tau_q_applied: right in any master ordering, Jacobi or \
         Gauss-Seidel, and with thruster lag; the shipped system files do this)",
        0,
        0,
        1,
    );
    int(
        &mut b,
        vr::MEASUREMENT_GATE_SAMPLES,
        "measurement_gate_samples",
        "Consecutive samples the measurement gate may replace; the next one restarts the observer and the reference \
         at the measurement, with a warning",
        MEASUREMENT_GATE_SAMPLES_DEFAULT as i32,
        0,
        1000,
    );
    b.expect_integer_at(vr::N_INTEGER, "end of Integer variables");

    b.expect_boolean_at(vr::OBSERVER_START_FROM_MODEL, "observer_start_from_model");
    b.push(
        "observer_start_from_model",
        "Start the observer's x3_hat at the controller model's acceleration at rest, -J M^-1 g(xi) \
         (gravity and buoyancy), instead of 0: x3_hat moves at most k3 = 6 L per second, and from 0 \
         it needs ~50 ms to learn the bent shape's roll acceleration while the thrusters saturate. \
         The paper gives no initial estimate",
        Parameter,
        Fixed,
        VarType::Boolean { start: Some(true) },
    );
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
    }
}

fn settings_from(values: &Values) -> ControllerSettings {
    let r = &values.real;
    let v14 = |o: usize| Vec14::from_column_slice(&r[o..o + 14]);
    let mut s = ControllerSettings {
        observer_l: v14(vr::L),
        sta: StaGains {
            epsilon: v14(vr::EPSILON),
            lambda: v14(vr::LAMBDA),
            gamma1: v14(vr::GAMMA1),
            omega1: v14(vr::OMEGA1),
            alpha_m: v14(vr::ALPHA_M),
        },
        alpha0: v14(vr::ALPHA0),
        ..ControllerSettings::default()
    };
    for (k, (_, _, _, field)) in SETTINGS.iter().enumerate() {
        *field(&mut s) = r[vr::SETTINGS + k];
    }
    s.params
        .link_length
        .copy_from_slice(&r[vr::LINK_LENGTH..vr::LINK_LENGTH + 9]);
    s.params
        .link_volume
        .copy_from_slice(&r[vr::LINK_VOLUME..vr::LINK_VOLUME + 9]);
    for (k, (_, _, _, field)) in MODEL_PARAMS.iter().enumerate() {
        *field(&mut s.params) = r[vr::MODEL + k];
    }
    s.allocation = AllocationSettings {
        thrust_max: s.params.thrust_max,
        ..s.allocation
    };
    // A negative integer maps to 0, which validation rejects with its value.
    s.observer_substeps = values.integer[vr::OBSERVER_SUBSTEPS].max(0) as usize;
    s.discretization = match values.integer[vr::DISCRETIZATION] {
        0 => Discretization::Explicit,
        _ => Discretization::Implicit,
    };
    // Out-of-range values map to 2, which validation rejects with its value.
    s.output_delay_steps = match values.integer[vr::OUTPUT_DELAY_STEPS] {
        -1 => None,
        d @ 0..=1 => Some(d as usize),
        _ => Some(2),
    };
    s.force_source = match values.integer[vr::OBSERVER_FORCE_SOURCE] {
        0 => ForceSource::OwnOutput,
        _ => ForceSource::Measured,
    };
    // Out-of-range values map to 1001, which validation rejects.
    s.measurement_gate_samples =
        values.integer[vr::MEASUREMENT_GATE_SAMPLES].clamp(0, 1001) as usize;
    s.observer_start_from_model = values.boolean[vr::OBSERVER_START_FROM_MODEL];
    s
}

/// The measurement and the set-point must be finite before any output is
/// computed from them: a NaN diagnostic must never be read with fmi2OK.
/// Names the first offending input, as the master's log should.
fn check_inputs(values: &Values, when: &str) -> Result<(), ModelError> {
    let Some(bad) = values.real[vr::XI..vr::TAU_THR]
        .iter()
        .position(|x| !x.is_finite())
    else {
        return Ok(());
    };
    let vr = vr::XI + bad;
    let name = ControllerModel::info()
        .variables
        .iter()
        .find(|v| matches!(v.var_type, VarType::Real { .. }) && v.value_reference as usize == vr)
        .map_or("?", |v| v.name.as_str());
    Err(ModelError::Error(format!(
        "input {name} is {} {when}, expected a finite number; no output was computed from it",
        values.real[vr]
    )))
}

fn measurement(values: &Values) -> Vec14 {
    Vec14::from_column_slice(&values.real[vr::XI..vr::XI + 14])
}

fn setpoint(values: &Values) -> Isometry3<f64> {
    let r = &values.real;
    let p = Vector3::new(
        r[vr::EE_SP_POSITION],
        r[vr::EE_SP_POSITION + 1],
        r[vr::EE_SP_POSITION + 2],
    );
    let e = Vector3::new(
        r[vr::EE_SP_EULER],
        r[vr::EE_SP_EULER + 1],
        r[vr::EE_SP_EULER + 2],
    );
    Isometry3::from_parts(Translation3::from(p), quaternion_from_euler(&e))
}

/// Which degraded conditions have been reported, so each is logged once when
/// it starts and once when it ends, not every step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Reported {
    ik_damped: bool,
    alloc_damped: bool,
    saturated: bool,
}

/// The controller FMU's model.
#[derive(Clone, Debug)]
pub struct ControllerModel {
    /// Built from the parameters at exitInitializationMode.
    controller: Option<Controller>,
    reported: Reported,
}

impl ControllerModel {
    /// Write every output; no allocation.
    fn write_outputs(controller: &Controller, values: &mut Values) {
        let xi = measurement(values);
        let sp = setpoint(values);
        Self::write_outputs_for(controller, values, &xi, &sp);
    }

    /// [`Self::write_outputs`] with the inputs already read from `values`.
    fn write_outputs_for(
        controller: &Controller,
        values: &mut Values,
        xi: &Vec14,
        sp: &Isometry3<f64>,
    ) {
        let xi = *xi;
        let sp = *sp;
        let out = *controller.output();
        let r = &mut values.real;
        r[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(out.tau_thr.as_slice());
        r[vr::TAU_Q..vr::TAU_Q + 8].copy_from_slice(out.tau_q.as_slice());
        r[vr::SIGMA..vr::SIGMA + 14].copy_from_slice(out.sigma.as_slice());
        match controller.state() {
            Some(st) => {
                r[vr::XI_D..vr::XI_D + 14].copy_from_slice(st.reference.xi_d.as_slice());
                r[vr::ZETA_D..vr::ZETA_D + 14].copy_from_slice(st.reference.zeta_d.as_slice());
                r[vr::X1_HAT..vr::X1_HAT + 14].copy_from_slice(st.observer.x1_hat.as_slice());
                r[vr::X2_HAT..vr::X2_HAT + 14].copy_from_slice(st.observer.x2_hat.as_slice());
                r[vr::X3_HAT..vr::X3_HAT + 14].copy_from_slice(st.observer.x3_hat.as_slice());
                r[vr::ALPHA..vr::ALPHA + 14].copy_from_slice(st.sta.alpha.as_slice());
            }
            None => {
                // Not started: what the first doStep will start from.
                let start = if xi.iter().all(|x| x.is_finite()) {
                    xi
                } else {
                    Vec14::zeros()
                };
                r[vr::XI_D..vr::XI_D + 14].copy_from_slice(start.as_slice());
                r[vr::ZETA_D..vr::ZETA_D + 14].fill(0.0);
                r[vr::X1_HAT..vr::X1_HAT + 14].copy_from_slice(start.as_slice());
                r[vr::X2_HAT..vr::X2_HAT + 14].fill(0.0);
                r[vr::X3_HAT..vr::X3_HAT + 14].fill(0.0);
                r[vr::ALPHA..vr::ALPHA + 14].copy_from_slice(controller.settings.alpha0.as_slice());
            }
        }
        let inputs_finite = xi.iter().all(|x| x.is_finite())
            && sp
                .translation
                .vector
                .iter()
                .chain(sp.rotation.coords.iter())
                .all(|x| x.is_finite());
        // With a non-finite input (refused by every caller before this point)
        // the last finite end-effector error is kept rather than a NaN.
        if inputs_finite {
            let e = controller.ee_error(&xi, &sp);
            r[vr::EE_ERROR..vr::EE_ERROR + 6].copy_from_slice(e.as_slice());
        }
    }

    fn report(&mut self, out: &ControllerOutput, log: &mut dyn Log) {
        let ik = out.reference_status.damping > 0.0;
        if ik != self.reported.ik_damped {
            if ik {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!(
                        "inverse kinematics near a singular configuration (smallest eigenvalue of J W^-1 J^T = {:.3e}): \
                         damping mu^2 = {:.3e} applied, the end-effector reference is approximate",
                        out.reference_status.s2_min, out.reference_status.damping
                    ),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("inverse kinematics regular again, damping off"),
                );
            }
            self.reported.ik_damped = ik;
        }
        let al = out.allocation_status.damping > 0.0;
        if al != self.reported.alloc_damped {
            if al {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!(
                        "thruster configuration near singular (smallest eigenvalue of T_base T_base^T = {:.3e}, e.g. a \
                         straight body cannot roll with its thrusters): damped allocation mu^2 = {:.3e}, the base wrench \
                         is realised approximately",
                        out.allocation_status.s2_min, out.allocation_status.damping
                    ),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("thruster configuration regular again, damping off"),
                );
            }
            self.reported.alloc_damped = al;
        }
        let sat = out.allocation_status.saturated;
        if sat != self.reported.saturated {
            if sat {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!("thrust demand beyond thrust_max: thrusters clamped and the rest redistributed"),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("thrusters back within their limits"),
                );
            }
            self.reported.saturated = sat;
        }
    }
}

fn build_controller(values: &Values) -> Result<Controller, ModelError> {
    Controller::new(settings_from(values))
        .map_err(|e| ModelError::Error(format!("invalid controller parameter: {e}")))
}

/// Length of the serialized state.
const STATE_LEN: usize = 1
    + 3 * 14
    + 2 * 14
    + (3 * 14 + 6)
    + 6
    + 2 * 14
    + 1
    + 2 * 15
    + 1
    + 14
    + (7 + 8 + 14 + 14)
    + 2 * 2
    + 1
    + 3;

impl Model for ControllerModel {
    fn info() -> &'static ModelInfo {
        static INFO: OnceLock<ModelInfo> = OnceLock::new();
        INFO.get_or_init(build_info)
    }

    fn new() -> Self {
        ControllerModel {
            controller: None,
            reported: Reported::default(),
        }
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        check_inputs(values, "at fmi2ExitInitializationMode")?;
        let mut c = build_controller(values)?;
        // Start at the xi the master set in initialisation mode (propagated
        // from the plant, or the start values the system file binds).
        c.start_at(&measurement(values)).map_err(|e| {
            ModelError::Error(format!(
                "cannot start at the xi inputs at fmi2ExitInitializationMode: {e}"
            ))
        })?;
        log.log(
            Severity::Info,
            "logController",
            format_args!(
                "initialised: observer L = {:.3}, {} observer sub-step(s) per communication step, thrust limit {} N",
                c.settings.observer_l[0], c.settings.observer_substeps, c.settings.allocation.thrust_max
            ),
        );
        Self::write_outputs(&c, values);
        self.controller = Some(c);
        self.reported = Reported::default();
        Ok(())
    }

    fn calculate_values(
        &mut self,
        values: &mut Values,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        check_inputs(values, "when the outputs were read")?;
        match &self.controller {
            Some(c) => Self::write_outputs(c, values),
            // Initialization mode: zero forces, diagnostics from the current
            // inputs and parameters (libcosim reads outputs here).
            None => Self::write_outputs(&build_controller(values)?, values),
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let xi = measurement(values);
        let sp = setpoint(values);
        let c = self.controller.as_mut().ok_or_else(|| {
            ModelError::Error("doStep before the controller was initialised".to_string())
        })?;
        let r = &values.real;
        let measured = MeasuredForces {
            thrust: Thrusts::from_column_slice(&r[vr::THRUST_MEASURED..vr::THRUST_MEASURED + 7]),
            tau_q: Joints::from_column_slice(&r[vr::TAU_Q_MEASURED..vr::TAU_Q_MEASURED + 8]),
        };
        let out = match c.step_with(&xi, &sp, Some(&measured), h) {
            Ok(out) => *out,
            Err(e) => {
                let msg = format!(
                    "step from t = {t} s to t = {} s refused: {e}; the outputs keep their previous values",
                    t + h
                );
                return Err(match e {
                    StepError::NonFinite { .. } | StepError::EulerSingularity { .. } => {
                        ModelError::Discard(msg)
                    }
                    _ => ModelError::Error(msg),
                });
            }
        };
        let c = self.controller.as_ref().expect("checked above");
        let gate = c.settings.measurement_gate;
        match out.measurement {
            MeasurementStatus::Accepted => {}
            MeasurementStatus::Gated { index, jump } => log.log(
                Severity::Warning,
                "logController",
                format_args!(
                    "step at t = {t} s: xi[{}] = {} is {jump:.3e} from the observer's prediction, beyond \
                     measurement_gate = {gate}: sample replaced by the prediction ({} of at most {} in a row)",
                    index + 1,
                    xi[index],
                    c.state().map_or(0, |st| st.gated),
                    c.settings.measurement_gate_samples
                ),
            ),
            MeasurementStatus::Restarted { index, jump } => log.log(
                Severity::Warning,
                "logController",
                format_args!(
                    "step at t = {t} s: xi[{}] = {} is still {jump:.3e} from the observer's prediction after {} \
                     replaced samples: observer and reference restarted at the measurement (check that the \
                     controller's xi start values match the plant)",
                    index + 1,
                    xi[index],
                    c.settings.measurement_gate_samples
                ),
            ),
        }
        Self::write_outputs_for(c, values, &xi, &sp);
        self.report(&out, log);
        Ok(())
    }

    fn serialize_state(&self, out: &mut Vec<f64>) {
        let start = out.len();
        match self.controller.as_ref().map(|c| (c, c.state())) {
            None | Some((_, None)) => {
                // Not initialised (0) or initialised but not started (1): only
                // the tag and the flags matter; zeros keep the length fixed.
                out.push(if self.controller.is_some() { 1.0 } else { 0.0 });
                out.resize(start + STATE_LEN - 3, 0.0);
            }
            Some((c, Some(st))) => {
                out.push(2.0);
                for v in [
                    &st.observer.x1_hat,
                    &st.observer.x2_hat,
                    &st.observer.x3_hat,
                    &st.sta.alpha,
                    &st.sta.v,
                ] {
                    out.extend_from_slice(v.as_slice());
                }
                out.extend_from_slice(st.reference.xi_d.as_slice());
                out.extend_from_slice(st.reference.zeta_d.as_slice());
                out.extend_from_slice(st.reference.zeta_d_dot.as_slice());
                out.extend_from_slice(st.reference.u_min.as_slice());
                out.extend_from_slice(st.allocator.state().as_slice());
                out.extend_from_slice(st.tau_applied.as_slice());
                out.extend_from_slice(st.tau_applied_previous.as_slice());
                out.push(st.gated as f64);
                out.extend_from_slice(st.sent[0].as_slice());
                out.extend_from_slice(st.sent[1].as_slice());
                out.push(st.delay as f64);
                out.extend_from_slice(st.u_sta_sent.as_slice());
                let o = c.output();
                out.extend_from_slice(o.tau_thr.as_slice());
                out.extend_from_slice(o.tau_q.as_slice());
                out.extend_from_slice(o.tau.as_slice());
                out.extend_from_slice(o.sigma.as_slice());
                out.extend_from_slice(&[
                    o.reference_status.s2_min,
                    o.reference_status.damping,
                    o.allocation_status.s2_min,
                    o.allocation_status.damping,
                ]);
                out.push(if o.allocation_status.saturated {
                    1.0
                } else {
                    0.0
                });
            }
        }
        out.extend_from_slice(&[
            self.reported.ik_damped as u8 as f64,
            self.reported.alloc_damped as u8 as f64,
            self.reported.saturated as u8 as f64,
        ]);
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        if data.len() != STATE_LEN {
            return Err(ModelError::Error(format!(
                "controller state has {} numbers, expected {STATE_LEN}",
                data.len()
            )));
        }
        if let Some(bad) = data.iter().position(|x| !x.is_finite()) {
            return Err(ModelError::Error(format!(
                "controller state element {bad} is {}, expected finite",
                data[bad]
            )));
        }
        let flags = &data[STATE_LEN - 3..];
        self.reported = Reported {
            ik_damped: flags[0] != 0.0,
            alloc_damped: flags[1] != 0.0,
            saturated: flags[2] != 0.0,
        };
        match data[0] as i64 {
            0 => {
                self.controller = None;
                Ok(())
            }
            1 => {
                self.controller = Some(build_controller(values)?);
                Ok(())
            }
            2 => {
                let mut c = build_controller(values)?;
                let mut k = 1;
                let mut take = |n: usize| {
                    let s = &data[k..k + n];
                    k += n;
                    s
                };
                let v14 = |s: &[f64]| Vec14::from_column_slice(s);
                let observer = SlidingModeObserver {
                    x1_hat: v14(take(14)),
                    x2_hat: v14(take(14)),
                    x3_hat: v14(take(14)),
                };
                let sta = AdaptiveSuperTwisting {
                    alpha: v14(take(14)),
                    v: v14(take(14)),
                };
                let reference = ReferenceState {
                    xi_d: v14(take(14)),
                    zeta_d: v14(take(14)),
                    zeta_d_dot: v14(take(14)),
                    u_min: Vector6::from_column_slice(take(6)),
                };
                let mut allocator = Allocator::default();
                allocator.set_state(Vector6::from_column_slice(take(6)));
                let tau_applied = v14(take(14));
                let tau_applied_previous = v14(take(14));
                let gated = take(1)[0];
                if !((0.0..=1000.0).contains(&gated) && gated.fract() == 0.0) {
                    return Err(ModelError::Error(format!(
                        "controller state: gated-sample count {gated}, expected an integer in 0..=1000"
                    )));
                }
                let gated = gated as usize;
                let sent = [
                    Vec15::from_column_slice(take(15)),
                    Vec15::from_column_slice(take(15)),
                ];
                let delay = take(1)[0];
                if delay != 0.0 && delay != 1.0 {
                    return Err(ModelError::Error(format!(
                        "controller state: output delay {delay}, expected 0 or 1"
                    )));
                }
                let delay = delay as usize;
                let u_sta_sent = v14(take(14));
                let tau_thr = Thrusts::from_column_slice(take(7));
                let tau_q = Joints::from_column_slice(take(8));
                let tau = v14(take(14));
                let sigma = v14(take(14));
                let st = take(4);
                let saturated = take(1)[0] != 0.0;
                let output = ControllerOutput {
                    tau_thr,
                    tau_q,
                    tau,
                    sigma,
                    reference_status: ReferenceStatus {
                        s2_min: st[0],
                        damping: st[1],
                    },
                    allocation_status: AllocationStatus {
                        s2_min: st[2],
                        damping: st[3],
                        saturated,
                    },
                    measurement: MeasurementStatus::Accepted,
                };
                c.set_state(
                    Some(ControllerState {
                        observer,
                        sta,
                        reference,
                        allocator,
                        tau_applied,
                        tau_applied_previous,
                        gated,
                        sent,
                        delay,
                        u_sta_sent,
                    }),
                    output,
                );
                self.controller = Some(c);
                Ok(())
            }
            other => Err(ModelError::Error(format!(
                "controller state tag {other}, expected 0, 1 or 2"
            ))),
        }
    }
}
