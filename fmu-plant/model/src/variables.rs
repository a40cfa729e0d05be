//! The plant's FMI variables: the value references, the table of scalar
//! parameters and the variable table itself (one source of truth for get/set,
//! modelDescription.xml and the GUID).

use aiauv_dynamics::names::{self, Coordinate};
use aiauv_dynamics::{Params, plant, scenario};
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, ModelInfo, TableBuilder, Unit, VarType, Variability,
};

/// Value references of the Real variables, in table order. The table built in
/// [`build_info`] pushes the variables in exactly this order and checks each
/// offset as it goes, so these constants cannot drift from the XML.
pub mod vr {
    pub const TAU_THR: usize = 0;
    pub const TAU_Q: usize = TAU_THR + 7;
    pub const CURRENT: usize = TAU_Q + 8;
    pub const XI: usize = CURRENT + 3;
    pub const ZETA: usize = XI + 14;
    pub const EE_POSITION: usize = ZETA + 14;
    pub const EE_EULER: usize = EE_POSITION + 3;
    pub const THRUST_APPLIED: usize = EE_EULER + 3;
    pub const TAU_Q_APPLIED: usize = THRUST_APPLIED + 7;
    pub const ENERGY: usize = TAU_Q_APPLIED + 8;
    pub const XI0: usize = ENERGY + 1;
    pub const ZETA0: usize = XI0 + 14;
    pub const LINK_LENGTH: usize = ZETA0 + 14;
    pub const LINK_VOLUME: usize = LINK_LENGTH + 9;
    /// First of the scalar physical parameters of [`super::SCALAR_PARAMS`].
    pub const SCALARS: usize = LINK_VOLUME + 9;
    pub const DT_INTERNAL: usize = SCALARS + super::SCALAR_PARAMS.len();
    // Added after the first release, at the end so that no earlier value reference moves.
    /// Output `energy_relative` (after the parameters: the outputs before it keep their numbers).
    pub const ENERGY_RELATIVE: usize = DT_INTERNAL + 1;
    /// Parameters `tau_q_max[1..8]`.
    pub const TAU_Q_MAX: usize = ENERGY_RELATIVE + 1;
    /// Output `xi_measured[1..14]`: xi as a sensor reports it (noise, bias, quantisation,
    /// dropout; see [`crate::sensor`]).
    pub const XI_MEASURED: usize = TAU_Q_MAX + 8;
    /// Parameters `xi_noise_std[1..14]`.
    pub const XI_NOISE_STD: usize = XI_MEASURED + 14;
    /// Parameters `xi_bias[1..14]`.
    pub const XI_BIAS: usize = XI_NOISE_STD + 14;
    /// Parameters `xi_quantum[1..14]`.
    pub const XI_QUANTUM: usize = XI_BIAS + 14;
    /// Parameter `xi_dropout_probability`.
    pub const XI_DROPOUT_PROBABILITY: usize = XI_QUANTUM + 14;
    /// Parameter `thruster_failure_time`.
    pub const THRUSTER_FAILURE_TIME: usize = XI_DROPOUT_PROBABILITY + 1;
    /// Parameter `thruster_failure_factor`.
    pub const THRUSTER_FAILURE_FACTOR: usize = THRUSTER_FAILURE_TIME + 1;
    pub const N_REAL: usize = THRUSTER_FAILURE_FACTOR + 1;

    /// Integer value references.
    pub const QUADRATURE_POINTS: usize = 0;
    // Added after the first release, at the end.
    /// Parameter `noise_seed`.
    pub const NOISE_SEED: usize = QUADRATURE_POINTS + 1;
    /// Parameter `thruster_failure_index`.
    pub const THRUSTER_FAILURE_INDEX: usize = NOISE_SEED + 1;
    pub const N_INTEGER: usize = THRUSTER_FAILURE_INDEX + 1;
}

type ParamField = fn(&mut Params) -> &mut f64;

/// Scalar physical parameters: (name, unit, description, field of `Params`).
/// The start value of each is the dynamics library's default.
pub const SCALAR_PARAMS: &[(&str, Option<&str>, &str, ParamField)] = &[
    ("rho", Some("kg/m3"), "Water density", |p| &mut p.rho),
    (
        "gravity",
        Some("m/s2"),
        "Acceleration of gravity (+z in NED)",
        |p| &mut p.gravity,
    ),
    (
        "radius",
        Some("m"),
        "Radius of every module (cylinder)",
        |p| &mut p.radius,
    ),
    (
        "buoyancy_ratio",
        None,
        "Buoyancy over weight of every module: 1 = neutrally buoyant, 0 = no buoyancy",
        |p| &mut p.buoyancy_ratio,
    ),
    (
        "cg_below_cb",
        Some("m"),
        "Distance of each link's centre of gravity below its centre of buoyancy (link z axis)",
        |p| &mut p.cg_below_cb,
    ),
    (
        "added_mass_axial",
        None,
        "Axial added-mass coefficient alpha: A11 = alpha*rho*pi*r^2*L",
        |p| &mut p.added_mass_axial,
    ),
    (
        "added_mass_ca",
        None,
        "Transverse added-mass coefficient Ca of the cylinder (sway, heave, pitch, yaw)",
        |p| &mut p.added_mass_ca,
    ),
    (
        "drag_cross_cd",
        None,
        "Quadratic cross-flow drag coefficient Cd (force per metre 1/2 rho 2r Cd |v_perp| v_perp)",
        |p| &mut p.drag_cross_cd,
    ),
    (
        "drag_cross_linear",
        Some("N.s/m2"),
        "Linear cross-flow damping per metre of link",
        |p| &mut p.drag_cross_linear,
    ),
    (
        "skin_friction_cf",
        None,
        "Axial skin-friction coefficient on the wetted surface of every link",
        |p| &mut p.skin_friction_cf,
    ),
    (
        "axial_form_cd",
        None,
        "Axial form-drag coefficient of the two end links",
        |p| &mut p.axial_form_cd,
    ),
    (
        "roll_damping_quadratic",
        Some("N.s2"),
        "Quadratic roll damping k per metre of link: roll moment -k L |p| p on a link of length L",
        |p| &mut p.roll_damping_quadratic,
    ),
    (
        "roll_damping_linear",
        Some("N.s"),
        "Linear roll damping d per metre of link: roll moment -d L p on a link of length L",
        |p| &mut p.roll_damping_linear,
    ),
    (
        "thrust_max",
        Some("N"),
        "Saturation of every thruster force",
        |p| &mut p.thrust_max,
    ),
    (
        "thruster_time_constant",
        Some("s"),
        "First-order thruster lag time constant (0 = ideal thrusters)",
        |p| &mut p.thruster_time_constant,
    ),
];

/// The description of an element of xi or zeta: its symbol, then what it is
/// (`"x, base position north (NED)"`).
fn describe(c: &Coordinate) -> String {
    format!("{}, {}", c.symbol, c.meaning)
}

/// The HTML body of documentation/index.html (the generated variables table
/// is appended by the packaging tool).
pub const DOCUMENTATION_HTML: &str = include_str!("../doc/body.html");

/// Smallest accepted `dt_internal` [s].
pub const DT_INTERNAL_MIN: f64 = 1e-7;

fn units() -> Vec<Unit> {
    // Exponents from the one catalogue both FMUs use; this order is the XML's.
    fmi2_export::units::units(&[
        "m", "m/s", "m/s2", "m3", "rad", "rad/s", "s", "kg/m3", "N", "N.m", "N.s/m2", "N.s",
        "N.s2", "J",
    ])
}

pub(crate) fn build_info() -> ModelInfo {
    let defaults = Params::default();
    let mut b = TableBuilder::new();
    use Causality::*;
    use Variability::*;

    b.expect_real_at(vr::TAU_THR, "tau_thr");
    for (j, name) in names::THRUSTERS.iter().enumerate() {
        b.real(
            format!("tau_thr[{}]", j + 1),
            format!("Commanded force of {name}; saturated at thrust_max"),
            Input,
            Continuous,
            Some(0.0),
            Some("N"),
        );
    }
    b.expect_real_at(vr::TAU_Q, "tau_q");
    for i in 0..8 {
        b.real(
            format!("tau_q[{}]", i + 1),
            format!(
                "Commanded torque of the motor of joint {}; saturated at tau_q_max[{}]",
                i + 1,
                i + 1
            ),
            Input,
            Continuous,
            Some(0.0),
            Some("N.m"),
        );
    }
    b.expect_real_at(vr::CURRENT, "current_ned");
    for (k, axis) in ["north", "east", "down"].iter().enumerate() {
        b.real(
            format!("current_ned[{}]", k + 1),
            format!("Ocean current velocity, {axis} component (NED), constant and irrotational"),
            Input,
            Continuous,
            Some(0.0),
            Some("m/s"),
        );
    }
    b.expect_real_at(vr::XI, "xi");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi[{}]", i + 1),
            describe(c),
            Output,
            Continuous,
            None,
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::ZETA, "zeta");
    for (i, c) in names::ZETA.iter().enumerate() {
        b.real(
            format!("zeta[{}]", i + 1),
            describe(c),
            Output,
            Continuous,
            None,
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::EE_POSITION, "ee_position");
    for (k, axis) in ["north", "east", "down"].iter().enumerate() {
        b.real(
            format!("ee_position[{}]", k + 1),
            format!("End-effector (head tip) position, {axis} (NED)"),
            Output,
            Continuous,
            None,
            Some("m"),
        );
    }
    b.expect_real_at(vr::EE_EULER, "ee_euler");
    for (k, angle) in ["roll phi", "pitch theta", "yaw psi (continuous)"]
        .iter()
        .enumerate()
    {
        b.real(
            format!("ee_euler[{}]", k + 1),
            format!("End-effector orientation, {angle}"),
            Output,
            Continuous,
            None,
            Some("rad"),
        );
    }
    b.expect_real_at(vr::THRUST_APPLIED, "thrust_applied");
    for (j, name) in names::THRUSTERS.iter().enumerate() {
        b.real(
            format!("thrust_applied[{}]", j + 1),
            format!("Force {name} applies now (after saturation and lag)"),
            Output,
            Continuous,
            None,
            Some("N"),
        );
    }
    b.expect_real_at(vr::TAU_Q_APPLIED, "tau_q_applied");
    for i in 0..8 {
        b.real(
            format!("tau_q_applied[{}]", i + 1),
            format!(
                "Torque joint {} motor applies now (the input tau_q[{}] saturated at tau_q_max[{}]; with \
                 thrust_applied, what a controller's observer needs whatever the master's ordering)",
                i + 1,
                i + 1,
                i + 1
            ),
            Output,
            Continuous,
            None,
            Some("N.m"),
        );
    }
    b.expect_real_at(vr::ENERGY, "energy");
    b.real(
        "energy",
        "Kinetic energy (rigid body + added mass) plus potential energy of gravity and buoyancy",
        Output,
        Continuous,
        None,
        Some("J"),
    );
    // Default: the paper's scenario (aiauv_dynamics::scenario::XI0, the bent
    // start the system files bind too), so that the FMUs with nothing but
    // their connections run it.
    b.expect_real_at(vr::XI0, "xi0");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi0[{}]", i + 1),
            format!("Initial value of {}", describe(c)),
            Parameter,
            Fixed,
            Some(scenario::XI0[i]),
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::ZETA0, "zeta0");
    for (i, c) in names::ZETA.iter().enumerate() {
        b.real(
            format!("zeta0[{}]", i + 1),
            format!("Initial value of {}", describe(c)),
            Parameter,
            Fixed,
            Some(0.0),
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::LINK_LENGTH, "link_length");
    for (i, l) in defaults.link_length.iter().enumerate() {
        b.real(
            format!("link_length[{}]", i + 1),
            format!("Length of link {} (paper Table 1)", i + 1),
            Parameter,
            Fixed,
            Some(*l),
            Some("m"),
        );
    }
    b.expect_real_at(vr::LINK_VOLUME, "link_volume");
    for (i, v) in defaults.link_volume.iter().enumerate() {
        b.real(
            format!("link_volume[{}]", i + 1),
            format!(
                "Displaced volume of link {} (paper Table 1 corrected: its volumes are 10x too large)",
                i + 1
            ),
            Parameter,
            Fixed,
            Some(*v),
            Some("m3"),
        );
    }
    b.expect_real_at(vr::SCALARS, "scalar parameters");
    for (name, unit, desc, field) in SCALAR_PARAMS {
        let mut p = defaults.clone();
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
    b.expect_real_at(vr::DT_INTERNAL, "dt_internal");
    b.push(
        "dt_internal",
        "Largest internal RK4 step; each communication step is split into equal sub-steps no longer than this",
        Parameter,
        Fixed,
        VarType::Real {
            start: Some(plant::DEFAULT_DT_INTERNAL),
            unit: Some("s"),
            min: Some(DT_INTERNAL_MIN),
            max: None,
        },
    );
    b.expect_real_at(vr::ENERGY_RELATIVE, "energy_relative");
    b.real(
        "energy_relative",
        "Energy of the motion relative to the water: 1/2 nu_r^T M nu_r (rigid body + added mass, \
         nu_r the velocity relative to the current of the last step, or the initial current_ned) plus \
         the same potential energy as energy; constant without dissipation and inputs in a constant \
         current (energy is not: it uses absolute velocities)",
        Output,
        Continuous,
        None,
        Some("J"),
    );
    b.expect_real_at(vr::TAU_Q_MAX, "tau_q_max");
    for (i, m) in defaults.tau_q_max.iter().enumerate() {
        b.real(
            format!("tau_q_max[{}]", i + 1),
            format!(
                "Torque limit of the motor of joint {}: the applied torque saturates at +-tau_q_max",
                i + 1
            ),
            Parameter,
            Fixed,
            Some(*m),
            Some("N.m"),
        );
    }
    sensor_and_failure_reals(&mut b);
    b.expect_real_at(vr::N_REAL, "end of Real variables");

    b.expect_integer_at(vr::QUADRATURE_POINTS, "quadrature_points");
    b.push(
        "quadrature_points",
        "Gauss-Legendre points per link for the cross-flow drag integral",
        Parameter,
        Fixed,
        VarType::Integer {
            start: Some(defaults.quadrature_points as i32),
            min: Some(1),
            max: Some(aiauv_dynamics::MAX_QUADRATURE_POINTS as i32),
        },
    );
    b.expect_integer_at(vr::NOISE_SEED, "noise_seed");
    b.push(
        "noise_seed",
        "Seed of the sensor-noise generator (SplitMix64 started at the seed's 32 bits): the same seed \
         gives the same xi_measured sequence",
        Parameter,
        Fixed,
        VarType::Integer {
            start: Some(0),
            min: None,
            max: None,
        },
    );
    b.expect_integer_at(vr::THRUSTER_FAILURE_INDEX, "thruster_failure_index");
    b.push(
        "thruster_failure_index",
        "Thruster that fails at thruster_failure_time (1..7, the order of tau_thr); 0 = none",
        Parameter,
        Fixed,
        VarType::Integer {
            start: Some(0),
            min: Some(0),
            max: Some(aiauv_dynamics::N_THRUSTERS as i32),
        },
    );
    b.expect_integer_at(vr::N_INTEGER, "end of Integer variables");

    ModelInfo {
        model_name: "aiauv_plant",
        model_identifier: "aiauv_plant",
        description: "Eelume-class articulated intervention AUV: 9-link floating-base chain \
                      (6-DOF base + 8 revolute joints) with added mass, strip-theory drag, \
                      gravity and buoyancy, ocean current and 7 thrusters \
                      (Borlaug, Pettersen, Gravdahl)",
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
            "logPlant",
            "Plant model messages (parameters, numerical faults)",
        )],
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
        },
        variables: b.finish(),
    }
}

/// The Reals added with the sensor model and the thruster failure (value references
/// [`vr::XI_MEASURED`] .. [`vr::N_REAL`]).
fn sensor_and_failure_reals(b: &mut TableBuilder) {
    use Causality::*;
    use Variability::*;
    let bounded = |start: f64, unit: Option<&'static str>, min: Option<f64>, max: Option<f64>| {
        VarType::Real {
            start: Some(start),
            unit,
            min,
            max,
        }
    };
    b.expect_real_at(vr::XI_MEASURED, "xi_measured");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi_measured[{}]", i + 1),
            format!(
                "Measured {}: xi[{}] + xi_bias[{}] + white noise of std xi_noise_std[{}], rounded to \
                 xi_quantum[{}], sampled once per step (a dropped sample holds the last value); \
                 equal to xi[{}] with the default (zero) noise parameters",
                describe(c),
                i + 1,
                i + 1,
                i + 1,
                i + 1,
                i + 1
            ),
            Output,
            Continuous,
            None,
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::XI_NOISE_STD, "xi_noise_std");
    for (i, c) in names::XI.iter().enumerate() {
        b.push(
            format!("xi_noise_std[{}]", i + 1),
            format!(
                "Standard deviation of the white Gaussian noise on xi_measured[{}] ({})",
                i + 1,
                c.symbol
            ),
            Parameter,
            Fixed,
            bounded(0.0, Some(c.unit), Some(0.0), None),
        );
    }
    b.expect_real_at(vr::XI_BIAS, "xi_bias");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi_bias[{}]", i + 1),
            format!("Constant bias of xi_measured[{}] ({})", i + 1, c.symbol),
            Parameter,
            Fixed,
            Some(0.0),
            Some(c.unit),
        );
    }
    b.expect_real_at(vr::XI_QUANTUM, "xi_quantum");
    for (i, c) in names::XI.iter().enumerate() {
        b.push(
            format!("xi_quantum[{}]", i + 1),
            format!(
                "Quantisation step of xi_measured[{}] ({}): the value is rounded to the nearest \
                 multiple; 0 = none",
                i + 1,
                c.symbol
            ),
            Parameter,
            Fixed,
            bounded(0.0, Some(c.unit), Some(0.0), None),
        );
    }
    b.expect_real_at(vr::XI_DROPOUT_PROBABILITY, "xi_dropout_probability");
    b.push(
        "xi_dropout_probability",
        "Probability that a sample of xi_measured is dropped: every element then holds the last \
         measured value (the initial sample is never dropped)",
        Parameter,
        Fixed,
        bounded(0.0, None, Some(0.0), Some(1.0)),
    );
    b.expect_real_at(vr::THRUSTER_FAILURE_TIME, "thruster_failure_time");
    b.real(
        "thruster_failure_time",
        "Time from which thruster thruster_failure_index delivers only thruster_failure_factor x its \
         force (a step that contains it is split there)",
        Parameter,
        Fixed,
        Some(0.0),
        Some("s"),
    );
    b.expect_real_at(vr::THRUSTER_FAILURE_FACTOR, "thruster_failure_factor");
    b.push(
        "thruster_failure_factor",
        "Fraction of its (saturated, lagged) force the failed thruster delivers: 0 = stuck at zero \
         force, 0.5 = half; thrust_applied shows it, the controller is not told",
        Parameter,
        Fixed,
        bounded(0.0, None, Some(0.0), Some(1.0)),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::Model;

    use crate::PlantModel;

    #[test]
    fn table_layout_matches_value_reference_constants() {
        let info = PlantModel::info();
        let reals = info
            .variables
            .iter()
            .filter(|v| matches!(v.var_type, VarType::Real { .. }));
        assert_eq!(reals.count(), vr::N_REAL);
        let by_name = |n: &str| info.variable(n).unwrap().value_reference as usize;
        assert_eq!(by_name("tau_thr[1]"), vr::TAU_THR);
        assert_eq!(by_name("xi[1]"), vr::XI);
        assert_eq!(by_name("zeta[14]"), vr::ZETA + 13);
        assert_eq!(by_name("energy"), vr::ENERGY);
        assert_eq!(by_name("rho"), vr::SCALARS);
        assert_eq!(by_name("dt_internal"), vr::DT_INTERNAL);
        assert_eq!(by_name("energy_relative"), vr::ENERGY_RELATIVE);
        assert_eq!(by_name("tau_q_max[1]"), vr::TAU_Q_MAX);
        assert_eq!(by_name("tau_q_max[8]"), vr::XI_MEASURED - 1);
        assert_eq!(by_name("xi_measured[1]"), vr::XI_MEASURED);
        assert_eq!(by_name("xi_quantum[14]"), vr::XI_DROPOUT_PROBABILITY - 1);
        assert_eq!(by_name("thruster_failure_factor"), vr::N_REAL - 1);
        assert_eq!(by_name("noise_seed"), vr::NOISE_SEED);
        assert_eq!(by_name("thruster_failure_index"), vr::N_INTEGER - 1);
    }
}
