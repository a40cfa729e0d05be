//! The plant's FMI variables: the value references, the table of scalar
//! parameters and the variable table itself (one source of truth for get/set,
//! modelDescription.xml and the GUID).

use aiauv_dynamics::names::{self, Coordinate};
use aiauv_dynamics::{
    MAX_QUADRATURE_POINTS, N_DOF, N_JOINTS, N_LINKS, N_THRUSTERS, Params, plant, scenario,
};
use fmi2_export::Causality::{self, Input, Output, Parameter};
use fmi2_export::Variability::{self, Continuous, Fixed};
use fmi2_export::fmi3::{Fmi3Spec, Terminal, generalized_split};
use fmi2_export::{Capabilities, DefaultExperiment, ModelInfo, TableBuilder, Unit, VarType};

use crate::sensor::LATENCY_STEPS_MAX;

/// Value references of the Real variables, in table order. Each row of
/// [`REALS`] and [`INTEGERS`] names the constant of its first variable and
/// [`build_info`] checks it against the value reference the variable gets, so
/// these constants cannot drift from the XML.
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
    /// Parameters `xi_sample_period[1..14]` (sample and hold, see [`crate::sensor`]).
    pub const XI_SAMPLE_PERIOD: usize = THRUSTER_FAILURE_FACTOR + 1;
    /// Parameter `xi_latency`.
    pub const XI_LATENCY: usize = XI_SAMPLE_PERIOD + 14;
    /// Parameters `xi_drift_std[1..14]` (Gauss-Markov drift).
    pub const XI_DRIFT_STD: usize = XI_LATENCY + 1;
    /// Parameter `xi_drift_time`.
    pub const XI_DRIFT_TIME: usize = XI_DRIFT_STD + 14;
    pub const N_REAL: usize = XI_DRIFT_TIME + 1;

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

/// The description of an element, from its 0-based index in the row.
type Describe = fn(usize) -> String;
/// The start value of an element, from the dynamics library's defaults and the
/// element's index; `None` for an output, which the model calculates.
type StartOf = fn(&Params, usize) -> Option<f64>;
/// The unit of an element, from its index.
type UnitOf = fn(usize) -> Option<&'static str>;

/// Which variables a row of [`REALS`] stands for.
enum Names {
    /// One variable.
    One(&'static str),
    /// The array `name[1]`..`name[n]`.
    Array(&'static str, usize),
    /// One variable per row of [`SCALAR_PARAMS`], named as there.
    ScalarParams,
}

/// A row of [`REALS`]: one Real variable, or an array of them that differ only
/// in their index.
struct Real {
    /// The `vr` constant of the row's first variable, checked against the value
    /// reference it gets.
    at: usize,
    names: Names,
    causality: Causality,
    variability: Variability,
    description: Describe,
    start: StartOf,
    unit: UnitOf,
    /// `min` and `max`.
    bounds: (Option<f64>, Option<f64>),
}

/// A row of [`INTEGERS`]: one Integer variable.
struct Integer {
    at: usize,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    description: &'static str,
    start: fn(&Params) -> i32,
    bounds: (Option<i32>, Option<i32>),
}

const NO_START: StartOf = |_, _| None;
const ZERO: StartOf = |_, _| Some(0.0);
const XI_UNIT: UnitOf = |i| Some(names::XI[i].unit);
const ZETA_UNIT: UnitOf = |i| Some(names::ZETA[i].unit);
const UNBOUNDED: (Option<f64>, Option<f64>) = (None, None);
const NON_NEGATIVE: (Option<f64>, Option<f64>) = (Some(0.0), None);
const FRACTION: (Option<f64>, Option<f64>) = (Some(0.0), Some(1.0));
const NED: [&str; 3] = ["north", "east", "down"];
const EULER: [&str; 3] = ["roll phi", "pitch theta", "yaw psi (continuous)"];

/// The Real variables, in value-reference order: modelDescription.xml's
/// ModelVariables are these rows, then [`INTEGERS`].
static REALS: &[Real] = &[
    Real {
        at: vr::TAU_THR,
        names: Names::Array("tau_thr", N_THRUSTERS),
        causality: Input,
        variability: Continuous,
        description: |j| {
            let name = names::THRUSTERS[j];
            format!("Commanded force of {name}; saturated at thrust_max")
        },
        start: ZERO,
        unit: |_| Some("N"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::TAU_Q,
        names: Names::Array("tau_q", N_JOINTS),
        causality: Input,
        variability: Continuous,
        description: |i| {
            let n = i + 1;
            format!("Commanded torque of the motor of joint {n}; saturated at tau_q_max[{n}]")
        },
        start: ZERO,
        unit: |_| Some("N.m"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::CURRENT,
        names: Names::Array("current_ned", NED.len()),
        causality: Input,
        variability: Continuous,
        description: |k| {
            let axis = NED[k];
            format!("Ocean current velocity, {axis} component (NED), constant and irrotational")
        },
        start: ZERO,
        unit: |_| Some("m/s"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::XI,
        names: Names::Array("xi", N_DOF),
        causality: Output,
        variability: Continuous,
        description: |i| describe(&names::XI[i]),
        start: NO_START,
        unit: XI_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::ZETA,
        names: Names::Array("zeta", N_DOF),
        causality: Output,
        variability: Continuous,
        description: |i| describe(&names::ZETA[i]),
        start: NO_START,
        unit: ZETA_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::EE_POSITION,
        names: Names::Array("ee_position", NED.len()),
        causality: Output,
        variability: Continuous,
        description: |k| format!("End-effector (head tip) position, {} (NED)", NED[k]),
        start: NO_START,
        unit: |_| Some("m"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::EE_EULER,
        names: Names::Array("ee_euler", EULER.len()),
        causality: Output,
        variability: Continuous,
        description: |k| format!("End-effector orientation, {}", EULER[k]),
        start: NO_START,
        unit: |_| Some("rad"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::THRUST_APPLIED,
        names: Names::Array("thrust_applied", N_THRUSTERS),
        causality: Output,
        variability: Continuous,
        description: |j| {
            let name = names::THRUSTERS[j];
            format!("Force {name} applies now (after saturation and lag)")
        },
        start: NO_START,
        unit: |_| Some("N"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::TAU_Q_APPLIED,
        names: Names::Array("tau_q_applied", N_JOINTS),
        causality: Output,
        variability: Continuous,
        description: |i| {
            let n = i + 1;
            format!(
                "Torque joint {n} motor applies now (the input tau_q[{n}] saturated at tau_q_max[{n}]; \
                 with thrust_applied, what a controller's observer needs whatever the master's ordering)"
            )
        },
        start: NO_START,
        unit: |_| Some("N.m"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::ENERGY,
        names: Names::One("energy"),
        causality: Output,
        variability: Continuous,
        description: |_| {
            "Kinetic energy (rigid body + added mass) plus potential energy of gravity and buoyancy"
                .into()
        },
        start: NO_START,
        unit: |_| Some("J"),
        bounds: UNBOUNDED,
    },
    // Default: the paper's scenario (aiauv_dynamics::scenario::XI0, the bent
    // start the system files bind too), so that the FMUs with nothing but
    // their connections run it.
    Real {
        at: vr::XI0,
        names: Names::Array("xi0", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| format!("Initial value of {}", describe(&names::XI[i])),
        start: |_, i| Some(scenario::XI0[i]),
        unit: XI_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::ZETA0,
        names: Names::Array("zeta0", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| format!("Initial value of {}", describe(&names::ZETA[i])),
        start: ZERO,
        unit: ZETA_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::LINK_LENGTH,
        names: Names::Array("link_length", N_LINKS),
        causality: Parameter,
        variability: Fixed,
        description: |i| format!("Length of link {} (paper Table 1)", i + 1),
        start: |p, i| Some(p.link_length[i]),
        unit: |_| Some("m"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::LINK_VOLUME,
        names: Names::Array("link_volume", N_LINKS),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let n = i + 1;
            format!(
                "Displaced volume of link {n} (paper Table 1 corrected: its volumes are 10x too large)"
            )
        },
        start: |p, i| Some(p.link_volume[i]),
        unit: |_| Some("m3"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::SCALARS,
        names: Names::ScalarParams,
        causality: Parameter,
        variability: Fixed,
        description: |k| SCALAR_PARAMS[k].2.into(),
        start: |p, k| Some(*(SCALAR_PARAMS[k].3)(&mut p.clone())),
        unit: |k| SCALAR_PARAMS[k].1,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::DT_INTERNAL,
        names: Names::One("dt_internal"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            "Largest internal RK4 step; each communication step is split into equal sub-steps no \
             longer than this"
                .into()
        },
        start: |_, _| Some(plant::DEFAULT_DT_INTERNAL),
        unit: |_| Some("s"),
        bounds: (Some(DT_INTERNAL_MIN), None),
    },
    Real {
        at: vr::ENERGY_RELATIVE,
        names: Names::One("energy_relative"),
        causality: Output,
        variability: Continuous,
        description: |_| {
            "Energy of the motion relative to the water: 1/2 nu_r^T M nu_r (rigid body + added mass, \
             nu_r the velocity relative to the current of the last step, or the initial current_ned) \
             plus the same potential energy as energy; constant without dissipation and inputs in a \
             constant current (energy is not: it uses absolute velocities)"
                .into()
        },
        start: NO_START,
        unit: |_| Some("J"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::TAU_Q_MAX,
        names: Names::Array("tau_q_max", N_JOINTS),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let n = i + 1;
            format!(
                "Torque limit of the motor of joint {n}: the applied torque saturates at +-tau_q_max"
            )
        },
        start: |p, i| Some(p.tau_q_max[i]),
        unit: |_| Some("N.m"),
        bounds: UNBOUNDED,
    },
    // The sensor model (see crate::sensor) and the thruster failure.
    Real {
        at: vr::XI_MEASURED,
        names: Names::Array("xi_measured", N_DOF),
        causality: Output,
        variability: Continuous,
        description: |i| {
            let (what, n) = (describe(&names::XI[i]), i + 1);
            format!(
                "Measured {what}: xi[{n}] of xi_latency ago + xi_bias[{n}] + a Gauss-Markov drift \
                 (xi_drift_std[{n}], xi_drift_time) + white noise of std xi_noise_std[{n}], rounded \
                 to xi_quantum[{n}], sampled every xi_sample_period[{n}] (0 = every step) and held \
                 (a dropped sample holds the last value); equal to xi[{n}] with the default (zero) \
                 sensor parameters"
            )
        },
        start: NO_START,
        unit: XI_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::XI_NOISE_STD,
        names: Names::Array("xi_noise_std", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let (n, symbol) = (i + 1, names::XI[i].symbol);
            format!("Standard deviation of the white Gaussian noise on xi_measured[{n}] ({symbol})")
        },
        start: ZERO,
        unit: XI_UNIT,
        bounds: NON_NEGATIVE,
    },
    Real {
        at: vr::XI_BIAS,
        names: Names::Array("xi_bias", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let (n, symbol) = (i + 1, names::XI[i].symbol);
            format!("Constant bias of xi_measured[{n}] ({symbol})")
        },
        start: ZERO,
        unit: XI_UNIT,
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::XI_QUANTUM,
        names: Names::Array("xi_quantum", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let (n, symbol) = (i + 1, names::XI[i].symbol);
            format!(
                "Quantisation step of xi_measured[{n}] ({symbol}): the value is rounded to the \
                 nearest multiple; 0 = none"
            )
        },
        start: ZERO,
        unit: XI_UNIT,
        bounds: NON_NEGATIVE,
    },
    Real {
        at: vr::XI_DROPOUT_PROBABILITY,
        names: Names::One("xi_dropout_probability"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            "Probability that a sample of xi_measured is dropped: every element then holds the last \
             measured value (the initial sample is never dropped)"
                .into()
        },
        start: ZERO,
        unit: |_| None,
        bounds: FRACTION,
    },
    Real {
        at: vr::THRUSTER_FAILURE_TIME,
        names: Names::One("thruster_failure_time"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            "Time from which thruster thruster_failure_index delivers only thruster_failure_factor x \
             its force (a step that contains it is split there)"
                .into()
        },
        start: ZERO,
        unit: |_| Some("s"),
        bounds: UNBOUNDED,
    },
    Real {
        at: vr::THRUSTER_FAILURE_FACTOR,
        names: Names::One("thruster_failure_factor"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            "Fraction of its (saturated, lagged) force the failed thruster delivers: 0 = stuck at \
             zero force, 0.5 = half; thrust_applied shows it, the controller is not told"
                .into()
        },
        start: ZERO,
        unit: |_| None,
        bounds: FRACTION,
    },
    Real {
        at: vr::XI_SAMPLE_PERIOD,
        names: Names::Array("xi_sample_period", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let (n, symbol) = (i + 1, names::XI[i].symbol);
            format!(
                "Sample period of xi_measured[{n}] ({symbol}): a sample at the first communication \
                 point at or after each start time + j x period, held until the next; 0 = every step"
            )
        },
        start: ZERO,
        unit: |_| Some("s"),
        bounds: NON_NEGATIVE,
    },
    Real {
        at: vr::XI_LATENCY,
        names: Names::One("xi_latency"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            format!(
                "Latency of xi_measured: the reading reported is of xi at the latest communication \
                 point at or before xi_latency ago (at most {LATENCY_STEPS_MAX} steps)"
            )
        },
        start: ZERO,
        unit: |_| Some("s"),
        bounds: NON_NEGATIVE,
    },
    Real {
        at: vr::XI_DRIFT_STD,
        names: Names::Array("xi_drift_std", N_DOF),
        causality: Parameter,
        variability: Fixed,
        description: |i| {
            let (n, symbol) = (i + 1, names::XI[i].symbol);
            format!(
                "Stationary standard deviation of the first-order Gauss-Markov drift on \
                 xi_measured[{n}] ({symbol}); 0 = none"
            )
        },
        start: ZERO,
        unit: XI_UNIT,
        bounds: NON_NEGATIVE,
    },
    Real {
        at: vr::XI_DRIFT_TIME,
        names: Names::One("xi_drift_time"),
        causality: Parameter,
        variability: Fixed,
        description: |_| {
            "Correlation time of the Gauss-Markov drift of xi_measured (> 0 when an xi_drift_std \
             is not 0)"
                .into()
        },
        start: ZERO,
        unit: |_| Some("s"),
        bounds: NON_NEGATIVE,
    },
];

/// The Integer variables, in value-reference order (after [`REALS`] in the XML).
static INTEGERS: &[Integer] = &[
    Integer {
        at: vr::QUADRATURE_POINTS,
        name: "quadrature_points",
        causality: Parameter,
        variability: Fixed,
        description: "Gauss-Legendre points per link for the cross-flow drag integral",
        start: |p| p.quadrature_points as i32,
        bounds: (Some(1), Some(MAX_QUADRATURE_POINTS as i32)),
    },
    Integer {
        at: vr::NOISE_SEED,
        name: "noise_seed",
        causality: Parameter,
        variability: Fixed,
        description: "Seed of the sensor-noise generator (SplitMix64 started at the seed's 32 bits): \
                      the same seed gives the same xi_measured sequence",
        start: |_| 0,
        bounds: (None, None),
    },
    Integer {
        at: vr::THRUSTER_FAILURE_INDEX,
        name: "thruster_failure_index",
        causality: Parameter,
        variability: Fixed,
        description: "Thruster that fails at thruster_failure_time (1..7, the order of tau_thr); \
                      0 = none",
        start: |_| 0,
        bounds: (Some(0), Some(N_THRUSTERS as i32)),
    },
];

impl Names {
    /// What the layout check calls the row, and how many variables it stands for.
    fn what_and_len(&self) -> (&'static str, usize) {
        match *self {
            Names::One(name) => (name, 1),
            Names::Array(name, n) => (name, n),
            Names::ScalarParams => ("scalar parameters", SCALAR_PARAMS.len()),
        }
    }

    /// The name of the row's variable `i` (0-based).
    fn name(&self, i: usize) -> String {
        match *self {
            Names::One(name) => name.to_string(),
            Names::Array(name, _) => format!("{name}[{}]", i + 1),
            Names::ScalarParams => SCALAR_PARAMS[i].0.to_string(),
        }
    }
}

impl Real {
    /// The row's variables, with the next value references of `b` (the first
    /// checked against [`Real::at`]).
    fn push(&self, b: &mut TableBuilder, defaults: &Params) {
        let (what, len) = self.names.what_and_len();
        b.expect_real_at(self.at, what);
        let (min, max) = self.bounds;
        for i in 0..len {
            let var_type = VarType::Real {
                start: (self.start)(defaults, i),
                unit: (self.unit)(i),
                min,
                max,
            };
            b.push(
                self.names.name(i),
                (self.description)(i),
                self.causality,
                self.variability,
                var_type,
            );
        }
    }
}

impl Integer {
    /// The variable, with the next Integer value reference of `b` (checked
    /// against [`Integer::at`]).
    fn push(&self, b: &mut TableBuilder, defaults: &Params) {
        b.expect_integer_at(self.at, self.name);
        let (min, max) = self.bounds;
        let var_type = VarType::Integer {
            start: Some((self.start)(defaults)),
            min,
            max,
        };
        b.push(
            self.name,
            self.description,
            self.causality,
            self.variability,
            var_type,
        );
    }
}

pub(crate) fn build_info() -> ModelInfo {
    let defaults = Params::default();
    let mut b = TableBuilder::new();
    for row in REALS {
        row.push(&mut b, &defaults);
    }
    b.expect_real_at(vr::N_REAL, "end of Real variables");
    for row in INTEGERS {
        row.push(&mut b, &defaults);
    }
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
        fmi3: fmi3_spec(),
    }
}

/// The FMI 3.0 arrays and terminals: every vector laid out like xi = [eta1;
/// eta2; q] or zeta = [nu1; nu2; dq] split by unit in the paper's names.
fn fmi3_spec() -> Fmi3Spec {
    const JOINTS: usize = 8;
    let pose = |array, suffix: &str, what: &str| {
        let names = ["eta1", "eta2", "q"].map(|n| format!("{n}{suffix}"));
        generalized_split(
            array,
            names,
            [
                format!("{what}base position (NED)"),
                format!("{what}base orientation (Euler angles)"),
                format!("{what}joint angles"),
            ],
            JOINTS,
        )
    };
    let rate = |array, suffix: &str, what: &str| {
        let names = ["nu1", "nu2", "dq"].map(|n| format!("{n}{suffix}"));
        generalized_split(
            array,
            names,
            [
                format!("{what}base linear velocity (body frame)"),
                format!("{what}base angular velocity (body frame)"),
                format!("{what}joint rates"),
            ],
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
            pose("xi", "", ""),
            rate("zeta", "", ""),
            pose("xi0", "_0", "Initial "),
            rate("zeta0", "_0", "Initial "),
            pose("xi_measured", "_measured", "Measured "),
            pose(
                "xi_noise_std",
                "_noise_std",
                "Noise standard deviation of the measured ",
            ),
            pose("xi_bias", "_bias", "Bias of the measured "),
            pose(
                "xi_quantum",
                "_quantum",
                "Quantisation step of the measured ",
            ),
            pose(
                "xi_sample_period",
                "_sample_period",
                "Sample period of the measured ",
            ),
            pose(
                "xi_drift_std",
                "_drift_std",
                "Drift standard deviation of the measured ",
            ),
        ],
        terminals: vec![
            Terminal {
                name: "actuators",
                description: "Actuator bus: thruster forces and joint torques (eq. 2), from the controller",
                members: members(&[("tau_thr", "tau_thr"), ("tau_q", "tau_q")]),
            },
            Terminal {
                name: "sensors",
                description: "Sensor bus: the true configuration xi = [eta1; eta2; q] and the applied forces, to the controller",
                members: members(&[
                    ("eta1", "eta1"),
                    ("eta2", "eta2"),
                    ("q", "q"),
                    ("thrust_applied", "thrust"),
                    ("tau_q_applied", "tau_q"),
                ]),
            },
            Terminal {
                name: "sensors_measured",
                description: "Sensor bus with the configuration through the sensor model (eta1_measured, ...), to the controller",
                members: members(&[
                    ("eta1_measured", "eta1"),
                    ("eta2_measured", "eta2"),
                    ("q_measured", "q"),
                    ("thrust_applied", "thrust"),
                    ("tau_q_applied", "tau_q"),
                ]),
            },
        ],
    }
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
        assert_eq!(by_name("thruster_failure_factor"), vr::XI_SAMPLE_PERIOD - 1);
        assert_eq!(by_name("xi_latency"), vr::XI_LATENCY);
        assert_eq!(by_name("xi_drift_std[1]"), vr::XI_DRIFT_STD);
        assert_eq!(by_name("xi_drift_time"), vr::N_REAL - 1);
        assert_eq!(by_name("noise_seed"), vr::NOISE_SEED);
        assert_eq!(by_name("thruster_failure_index"), vr::N_INTEGER - 1);
    }
}
