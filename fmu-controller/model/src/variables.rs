//! The controller's variable table: the value-reference constants ([`vr`]) and
//! [`build_info`], the one source of truth for get/set, modelDescription.xml and
//! the GUID. The mapping from these values to the controller's settings is in
//! [`crate::settings`].

use crate::controller::{
    ALPHA0_DEFAULT, ControllerSettings, MEASUREMENT_GATE_SAMPLES_DEFAULT, paper_sta_gains,
};
use crate::settings::{MODEL_PARAMS, SETTINGS};
use crate::types::{N_DOF, Vec14};
use aiauv_dynamics::{names, scenario};
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, ModelInfo, TableBuilder, Unit, VarType, Variability,
};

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
    /// First of [`crate::settings::SETTINGS`].
    pub const SETTINGS: usize = ALPHA0 + 14;
    pub const LINK_LENGTH: usize = SETTINGS + crate::settings::SETTINGS.len();
    pub const LINK_VOLUME: usize = LINK_LENGTH + 9;
    /// First of [`crate::settings::MODEL_PARAMS`].
    pub const MODEL: usize = LINK_VOLUME + 9;
    /// `tau_q_max[1..8]`, added at the end so that no earlier value reference moves.
    pub const TAU_Q_MAX: usize = MODEL + crate::settings::MODEL_PARAMS.len();
    /// PD baseline gains `pd_kp[1..14]`, `pd_kd[1..14]`.
    pub const PD_KP: usize = TAU_Q_MAX + 8;
    pub const PD_KD: usize = PD_KP + 14;
    /// Reference bend barrier: `ik_bend_gain`, `ik_bend_min`, `ik_bend_shape[1..8]`.
    pub const IK_BEND_GAIN: usize = PD_KD + 14;
    pub const IK_BEND_MIN: usize = IK_BEND_GAIN + 1;
    pub const IK_BEND_SHAPE: usize = IK_BEND_MIN + 1;
    /// `thruster_time_constant`, added at the end for the same reason.
    pub const THRUSTER_TIME_CONSTANT: usize = IK_BEND_SHAPE + 8;
    /// Measurement-noise mode: `observer_bandwidth[1..14]`, `sta_bandwidth`.
    pub const OBSERVER_BANDWIDTH: usize = THRUSTER_TIME_CONSTANT + 1;
    pub const STA_BANDWIDTH: usize = OBSERVER_BANDWIDTH + 14;
    /// Reference levelling: `ik_level_gain`.
    pub const IK_LEVEL_GAIN: usize = STA_BANDWIDTH + 1;
    /// Output `thruster_effectiveness[1..7]` (crate::health).
    pub const THRUSTER_EFFECTIVENESS: usize = IK_LEVEL_GAIN + 1;
    /// Reference unloading: `ik_unload_gain`, added at the end.
    pub const IK_UNLOAD_GAIN: usize = THRUSTER_EFFECTIVENESS + 7;
    pub const N_REAL: usize = IK_UNLOAD_GAIN + 1;

    /// Integer value references.
    pub const OBSERVER_SUBSTEPS: usize = 0;
    pub const DISCRETIZATION: usize = 1;
    pub const OUTPUT_DELAY_STEPS: usize = 2;
    pub const OBSERVER_FORCE_SOURCE: usize = 3;
    pub const MEASUREMENT_GATE_SAMPLES: usize = 4;
    pub const CONTROL_LAW: usize = 5;
    pub const ANTI_WINDUP: usize = 6;
    pub const THRUSTER_FAULT_DETECTION: usize = 7;
    pub const N_INTEGER: usize = 8;

    /// Boolean value references.
    pub const OBSERVER_START_FROM_MODEL: usize = 0;
    pub const N_BOOLEAN: usize = 1;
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

/// Unit of d/dt xi and d^2/dt^2 xi per element.
const XI_RATE_UNITS: [&str; 14] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s",
    "rad/s", "rad/s", "rad/s",
];
const XI_ACC_UNITS: [&str; 14] = [
    "m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s2",
    "rad/s2", "rad/s2", "rad/s2", "rad/s2",
];

fn units() -> Vec<Unit> {
    // Exponents from the one catalogue both FMUs use; this order is the XML's.
    fmi2_export::units::units(&[
        "m", "m/s", "m/s2", "m3", "rad", "rad/s", "rad/s2", "s", "1/s", "kg/m3", "N", "N.m", "1/s2",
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

/// The variable table and the rest of modelDescription.xml (built once, by
/// [`crate::ControllerModel`]'s `info()`).
pub(crate) fn build_info() -> ModelInfo {
    let d = ControllerSettings::default();
    let (sp_position, sp_euler) = ee_setpoint_default();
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
            // The plant's default xi0: the controller starts consistently
            // in a master that does not propagate outputs in initialisation.
            Some(scenario::XI0[i]),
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
            Some(sp_position[k]),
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
            Some(sp_euler[k]),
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
                "Commanded torque of joint {} motor, cancelling the thrusters' joint torques, within +-tau_q_max[{}] \
                 (connect to the plant's tau_q[{}])",
                i + 1,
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
    b.expect_real_at(vr::TAU_Q_MAX, "tau_q_max");
    for (i, m) in d.params.tau_q_max.iter().enumerate() {
        b.real(
            format!("tau_q_max[{}]", i + 1),
            format!(
                "Torque limit of joint motor {} the allocation respects (set it to the plant's tau_q_max[{}])",
                i + 1,
                i + 1
            ),
            Parameter,
            Fixed,
            Some(*m),
            Some("N.m"),
        );
    }
    gains(
        &mut b,
        vr::PD_KP,
        "pd_kp",
        "PD baseline (control_law = 1): stiffness Kp of e_ddot = -Kp e - Kd e_dot",
        &d.pd_kp,
        Some("1/s2"),
    );
    gains(
        &mut b,
        vr::PD_KD,
        "pd_kd",
        "PD baseline (control_law = 1): damping Kd of e_ddot = -Kp e - Kd e_dot",
        &d.pd_kd,
        Some("1/s"),
    );
    b.expect_real_at(vr::IK_BEND_GAIN, "ik_bend_gain");
    b.real(
        "ik_bend_gain".to_string(),
        "Gain of the IK null-space bend barrier: while the reference's bend |q_d| (norm over the 8 joints) is \
         below ik_bend_min, the joints bend out along their present shape at k (ik_bend_min - |q_d|) and the \
         base keeps the end effector on its task. Straight, the thrusters cannot hold the base roll (0 = off)"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.reference.bend_gain),
        Some("1/s"),
    );
    b.expect_real_at(vr::IK_BEND_MIN, "ik_bend_min");
    b.real(
        "ik_bend_min".to_string(),
        "Smallest bend |q_d| (norm over the 8 joints) the IK bend barrier keeps (the scenario's bent start: 0.755)"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.reference.bend_min),
        Some("rad"),
    );
    b.expect_real_at(vr::IK_BEND_SHAPE, "ik_bend_shape");
    for (i, q) in d.reference.bend_shape.iter().enumerate() {
        b.real(
            format!("ik_bend_shape[{}]", i + 1),
            format!(
                "Joint {} of the shape (its direction only) the bend barrier bends a straight body into \
                 (default: the scenario's bent start)",
                i + 1
            ),
            Parameter,
            Fixed,
            Some(*q),
            Some("rad"),
        );
    }
    b.expect_real_at(vr::THRUSTER_TIME_CONSTANT, "thruster_time_constant");
    b.real(
        "thruster_time_constant".to_string(),
        "First-order time constant the controller assumes for the thrusters (set it to the plant's \
         thruster_time_constant; a factor 2 off either way is tolerated). 0 (default) = ideal thrusters, the \
         paper's controller, which settles with at most ~2 ms of lag. > 0: the base channels' super-twisting is \
         gain-limited to the bandwidth 1/T, the joint torques are computed for the thrust the plant will apply \
         (from thrust_measured), the output delay is detected from the joint torques; needs \
         observer_force_source = 1"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.thruster_time_constant),
        Some("s"),
    );
    gains(
        &mut b,
        vr::OBSERVER_BANDWIDTH,
        "observer_bandwidth",
        "For measurement noise: bandwidth omega_o of the observer's linear band. Inside |e1| < L / omega_o^3 \
         the injections (11) are linear (poles about omega_o) and the control law leaves this element's \
         injections out, so sensor noise is filtered instead of being differentiated. 0 (default) = the \
         paper's observer (dead-beat at rest; it loses the set-point from ~1e-8 of white noise)",
        &d.observer_bandwidth,
        Some("rad/s"),
    );
    b.expect_real_at(vr::STA_BANDWIDTH, "sta_bandwidth");
    b.real(
        "sta_bandwidth".to_string(),
        "For measurement noise: largest gain omega_c of the super-twisting algorithm on every channel; near \
         the sliding surface it becomes a PI of proportional gain omega_c (alpha held) instead of a step that \
         zeroes sigma at once. 0 (default) = the paper's algorithm"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.sta_bandwidth),
        Some("rad/s"),
    );
    b.expect_real_at(vr::IK_LEVEL_GAIN, "ik_level_gain");
    b.real(
        "ik_level_gain".to_string(),
        "Gain k_l of the IK null-space levelling term: while the largest thrust is above half of thrust_max \
         (full gain at 0.8), the reference descends the robot's hydrostatic potential in the end-effector \
         task's null space, so the body takes a shape whose restoring moments the thrusters can hold \
         (the rate is k_l W^-1 g(xi_d) / (W BG)). 0 (default) = off"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.reference.level_gain),
        Some("1/s"),
    );
    b.expect_real_at(vr::THRUSTER_EFFECTIVENESS, "thruster_effectiveness");
    for k in 0..7 {
        b.real(
            format!("thruster_effectiveness[{}]", k + 1),
            format!(
                "Force thruster {} applies per newton commanded, as the allocation uses it: 1 unless \
                 thruster_fault_detection found it failed (then its estimate from thrust_measured, 0 when dead)",
                k + 1
            ),
            Output,
            Discrete,
            None,
            None,
        );
    }
    b.expect_real_at(vr::IK_UNLOAD_GAIN, "ik_unload_gain");
    b.real(
        "ik_unload_gain".to_string(),
        "Gain k_u of the IK null-space unloading term: while the largest thrust is above half of thrust_max \
         and so is the thrust the reference's shape needs (to hold its gravity and buoyancy, or for a 1 N.m \
         roll correction), the reference descends that needed thrust in the end-effector task's null space: \
         the body takes the shape the thrusters hold most easily, which near the straight body means bending \
         for roll authority. 0 (default) = off"
            .to_string(),
        Parameter,
        Fixed,
        Some(d.reference.unload_gain),
        Some("1/s"),
    );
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
        1,
        1,
        10_000,
    );
    int(
        &mut b,
        vr::DISCRETIZATION,
        "discretization",
        "Discretisation of the observer (10) and the super-twisting algorithm (16): 1 = implicit Euler with \
         set-valued sgn (default, no numerical chattering), 0 = forward Euler (the paper's equations sampled at \
         the step; diverges in the closed-loop step study at every step tried, down to 1e-4 s; the paper used 1e-5 s)",
        1,
        0,
        1,
    );
    int(
        &mut b,
        vr::OUTPUT_DELAY_STEPS,
        "output_delay_steps",
        "Steps between an output and the step over which the plant applies it: 0 = Gauss-Seidel master stepping \
         the controller first, 1 = Jacobi master (the STA then acts on sigma predicted one step ahead by (22), and, \
         with observer_force_source = 0, the observer is fed the output of two steps back), -1 = detect it every \
         step from which output the measured forces echo (default; needs observer_force_source = 1; with the \
         measured-force inputs not connected it falls back to 0)",
        -1,
        -1,
        1,
    );
    int(
        &mut b,
        vr::OBSERVER_FORCE_SOURCE,
        "observer_force_source",
        "Force the observer's J M^-1 tau of (10) is computed from: 0 = the controller's own outputs, delayed by \
         output_delay_steps (needs only xi connected); 1 = the inputs thrust_measured and tau_q_measured (default: \
         connect them from the plant's thrust_applied and tau_q_applied: right in any master ordering, Jacobi or \
         Gauss-Seidel, and with thruster lag; while they stay exactly 0 as the controller commands non-zero \
         forces, i.e. not connected, the controller uses its own outputs and says so once)",
        1,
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
    int(
        &mut b,
        vr::CONTROL_LAW,
        "control_law",
        "Law on the observer's tracking error inside (21): 0 = the paper's adaptive super-twisting algorithm \
         (default), 1 = the baseline computed-torque PD (gains pd_kp, pd_kd) with the same reference, observer, \
         model terms and allocation",
        0,
        0,
        1,
    );
    int(
        &mut b,
        vr::ANTI_WINDUP,
        "anti_windup",
        "Super-twisting on a step whose command the allocation clipped: 0 = nothing, 1 = alpha held and v takes \
         the acceleration deficit (default), 2 = alpha held and v bled towards 0 at 15/s (the real-robot settings: \
         with 1 a clipped thruster writes its coupled deficit into every channel's v, and a 0.5 m/s current \
         loses 4 of 8 directions; left to integrate, v winds up under long saturation)",
        1,
        0,
        2,
    );
    int(
        &mut b,
        vr::THRUSTER_FAULT_DETECTION,
        "thruster_fault_detection",
        "1 = estimate each thruster's effectiveness from thrust_measured (a least-squares fit of applied on \
         commanded force over the last 0.2 s) and, once one delivers less than half its command, allocate \
         with its effective force (a dead one is left out) and say so; the real-robot settings. 0 (default) \
         = the allocation counts on every thruster. Needs observer_force_source = 1 with the inputs connected",
        0,
        0,
        1,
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
