//! The plant model behind the FMU: the variable table (one source of truth for
//! get/set, modelDescription.xml and the GUID) and the mapping between FMI
//! values and the dynamics library's state, parameters and integrator.

use std::sync::OnceLock;

use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::names::{self, Coordinate};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14};
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, Log, Model, ModelError, ModelInfo, Severity,
    TableBuilder, Unit, Values, VarType, Variability,
};
use nalgebra::{UnitQuaternion, Vector3};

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
    pub const N_REAL: usize = DT_INTERNAL + 1;

    /// Integer value references.
    pub const QUADRATURE_POINTS: usize = 0;
    pub const N_INTEGER: usize = 1;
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
        Some("N.m.s2"),
        "Quadratic roll damping per metre of link",
        |p| &mut p.roll_damping_quadratic,
    ),
    (
        "roll_damping_linear",
        Some("N.m.s"),
        "Linear roll damping per metre of link",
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

fn units() -> Vec<Unit> {
    // Exponents from the one catalogue both FMUs use; this order is the XML's.
    fmi2_export::units::units(&[
        "m", "m/s", "m/s2", "m3", "rad", "rad/s", "s", "kg/m3", "N", "N.m", "N.s/m2", "N.m.s",
        "N.m.s2", "J",
    ])
}

fn build_info() -> ModelInfo {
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
            format!("Torque of the motor of joint {}", i + 1),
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
                "Torque joint {} motor applies now (= the input tau_q[{}]; with thrust_applied, what a \
                 controller's observer needs whatever the master's ordering)",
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
    b.expect_real_at(vr::XI0, "xi0");
    for (i, c) in names::XI.iter().enumerate() {
        b.real(
            format!("xi0[{}]", i + 1),
            format!("Initial value of {}", describe(c)),
            Parameter,
            Fixed,
            Some(0.0),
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

/// The plant FMU's model: the dynamics library's robot and plant state, plus
/// what is needed to keep the Euler-angle outputs continuous.
#[derive(Clone, Debug)]
pub struct PlantModel {
    /// Built from the parameters at exitInitializationMode.
    robot: Option<Robot>,
    state: PlantState,
    /// Euler angles last reported, so that phi and psi are unwrapped against them.
    euler: Vector3<f64>,
    dt_internal: f64,
}

fn params_from(values: &Values) -> Params {
    let mut p = Params::default();
    p.link_length
        .copy_from_slice(&values.real[vr::LINK_LENGTH..vr::LINK_LENGTH + 9]);
    p.link_volume
        .copy_from_slice(&values.real[vr::LINK_VOLUME..vr::LINK_VOLUME + 9]);
    for (k, (_, _, _, field)) in SCALAR_PARAMS.iter().enumerate() {
        *field(&mut p) = values.real[vr::SCALARS + k];
    }
    p.quadrature_points = values.integer[vr::QUADRATURE_POINTS].max(0) as usize;
    p
}

fn initial_state(values: &Values) -> (PlantState, Vector3<f64>) {
    let xi0 = &values.real[vr::XI0..vr::XI0 + 14];
    let eta2 = Vector3::new(xi0[3], xi0[4], xi0[5]);
    let config = Config {
        eta1: Vector3::new(xi0[0], xi0[1], xi0[2]),
        orientation: quaternion_from_euler(&eta2),
        q: Joints::from_column_slice(&xi0[6..14]),
    };
    let zeta = Vec14::from_column_slice(&values.real[vr::ZETA0..vr::ZETA0 + 14]);
    let state = PlantState {
        rigid: State { config, zeta },
        thrust: Thrusts::zeros(),
    };
    (state, eta2)
}

fn inputs_from(values: &Values) -> PlantInputs {
    let r = &values.real;
    PlantInputs {
        tau_thr: Thrusts::from_column_slice(&r[vr::TAU_THR..vr::TAU_THR + 7]),
        tau_q: Joints::from_column_slice(&r[vr::TAU_Q..vr::TAU_Q + 8]),
        current_ned: Vector3::new(r[vr::CURRENT], r[vr::CURRENT + 1], r[vr::CURRENT + 2]),
    }
}

/// The FMI name of a Real value reference (for messages only).
fn real_name(vr: usize) -> &'static str {
    PlantModel::info().real_name(vr).unwrap_or("?")
}

/// The first Real in `range` (value references) that is not finite, with its
/// FMI name, so the master's log says which variable it was.
fn first_non_finite(values: &Values, range: std::ops::Range<usize>) -> Option<(&'static str, f64)> {
    range
        .map(|vr| (vr, values.real[vr]))
        .find(|(_, x)| !x.is_finite())
        .map(|(vr, x)| (real_name(vr), x))
}

/// Inputs: the thrust, torque and current inputs.
const INPUTS: std::ops::Range<usize> = vr::TAU_THR..vr::XI;
/// Outputs: everything from `xi[1]` to `energy`.
const OUTPUTS: std::ops::Range<usize> = vr::XI..vr::XI0;
/// The initial state parameters `xi0`, `zeta0`.
const INITIAL_STATE: std::ops::Range<usize> = vr::XI0..vr::LINK_LENGTH;

/// At most this many internal steps per communication step: a step that
/// would need more (h = 1e300, or dt_internal = 1e-300) is refused instead of
/// hanging the master. 1e6 RK4 steps take a few seconds.
pub const MAX_SUBSTEPS: f64 = 1e6;

/// Smallest accepted `dt_internal` [s].
pub const DT_INTERNAL_MIN: f64 = 1e-7;

fn check_inputs(values: &Values) -> Result<(), ModelError> {
    match first_non_finite(values, INPUTS) {
        Some((name, x)) => Err(ModelError::Error(format!(
            "input {name} is {x}, expected a finite number"
        ))),
        None => Ok(()),
    }
}

/// The FMI variable that carries the quantity the integrator found non-finite.
fn fmi_name_of(e: &plant::NonFinite) -> String {
    let k = e.index;
    match e.quantity {
        "eta1" => format!("xi[{}]", k + 1),
        "orientation" => "the base orientation (xi[4..6])".to_string(),
        "q" => format!("xi[{}]", k + 7),
        "zeta" => format!("zeta[{}]", k + 1),
        "thrust" => format!("thrust_applied[{}]", k + 1),
        _ => e.to_string(),
    }
}

fn check_initial_state(values: &Values) -> Result<(), ModelError> {
    match first_non_finite(values, INITIAL_STATE) {
        Some((name, x)) => Err(ModelError::Error(format!(
            "initial state {name} is {x}, expected a finite number"
        ))),
        None => Ok(()),
    }
}

/// A model whose outputs are not finite must not report fmi2OK.
fn check_outputs(values: &Values, when: std::fmt::Arguments<'_>) -> Result<(), ModelError> {
    match first_non_finite(values, OUTPUTS) {
        Some((name, x)) => Err(ModelError::Error(format!(
            "output {name} became {x} {when}; the state is kept as it was before"
        ))),
        None => Ok(()),
    }
}

impl PlantModel {
    /// Writes every output from the current state; no allocation.
    fn write_outputs(&mut self, robot: &Robot, values: &mut Values) {
        let inputs = inputs_from(values);
        let s = &self.state.rigid;
        self.euler = euler_from_quaternion(&s.config.orientation, Some(&self.euler));
        let r = &mut values.real;
        r[vr::XI..vr::XI + 3].copy_from_slice(s.config.eta1.as_slice());
        r[vr::XI + 3..vr::XI + 6].copy_from_slice(self.euler.as_slice());
        r[vr::XI + 6..vr::XI + 14].copy_from_slice(s.config.q.as_slice());
        r[vr::ZETA..vr::ZETA + 14].copy_from_slice(s.zeta.as_slice());
        let ee = robot.end_effector_pose(&s.config);
        r[vr::EE_POSITION..vr::EE_POSITION + 3].copy_from_slice(ee.translation.vector.as_slice());
        // Unwrapped against the end-effector's own last reported angles (not
        // the base's), so its yaw stays continuous too.
        let previous = Vector3::new(r[vr::EE_EULER], r[vr::EE_EULER + 1], r[vr::EE_EULER + 2]);
        let previous = previous.iter().all(|x| x.is_finite()).then_some(previous);
        let ee_euler = euler_from_quaternion(&ee.rotation, previous.as_ref());
        r[vr::EE_EULER..vr::EE_EULER + 3].copy_from_slice(ee_euler.as_slice());
        let applied = plant::applied_thrust(robot, &self.state, &inputs);
        r[vr::THRUST_APPLIED..vr::THRUST_APPLIED + 7].copy_from_slice(applied.as_slice());
        r[vr::TAU_Q_APPLIED..vr::TAU_Q_APPLIED + 8].copy_from_slice(inputs.tau_q.as_slice());
        r[vr::ENERGY] = robot.energy(s);
    }
}

impl Model for PlantModel {
    fn info() -> &'static ModelInfo {
        static INFO: OnceLock<ModelInfo> = OnceLock::new();
        INFO.get_or_init(build_info)
    }

    fn new() -> Self {
        PlantModel {
            robot: None,
            state: PlantState {
                rigid: State {
                    config: Config {
                        eta1: Vector3::zeros(),
                        orientation: UnitQuaternion::identity(),
                        q: Joints::zeros(),
                    },
                    zeta: Vec14::zeros(),
                },
                thrust: Thrusts::zeros(),
            },
            euler: Vector3::zeros(),
            dt_internal: plant::DEFAULT_DT_INTERNAL,
        }
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let robot = Robot::new(&params_from(values))
            .map_err(|e| ModelError::Error(format!("invalid plant parameter: {e}")))?;
        let dt = values.real[vr::DT_INTERNAL];
        if !(dt.is_finite() && dt >= DT_INTERNAL_MIN) {
            return Err(ModelError::Error(format!(
                "dt_internal = {dt}, expected a finite step >= {DT_INTERNAL_MIN} s"
            )));
        }
        check_initial_state(values)?;
        let (state, eta2) = initial_state(values);
        self.state = state;
        // Ideal thrusters apply the (saturated) command from t = 0; lagged ones start at rest.
        if robot.params().thruster_time_constant == 0.0 {
            self.state.thrust = plant::applied_thrust(&robot, &self.state, &inputs_from(values));
        }
        self.euler = eta2;
        self.dt_internal = dt;
        log.log(
            Severity::Info,
            "logPlant",
            format_args!(
                "initialised: total mass {:.4} kg, internal step {dt} s",
                robot.params().link_volume.iter().sum::<f64>() * robot.params().rho
            ),
        );
        self.robot = Some(robot);
        self.write_outputs_initialized(values);
        check_outputs(values, format_args!("at initialization (t = start time)"))
    }

    fn calculate_values(
        &mut self,
        values: &mut Values,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        match &self.robot {
            Some(_) => {
                self.write_outputs_initialized(values);
                Ok(())
            }
            None => {
                // Initialization mode: outputs follow the current xi0/zeta0 and
                // parameters, as libcosim reads them there.
                let robot = Robot::new(&params_from(values))
                    .map_err(|e| ModelError::Error(format!("invalid plant parameter: {e}")))?;
                check_initial_state(values)?;
                let (state, eta2) = initial_state(values);
                self.state = state;
                self.euler = eta2;
                self.write_outputs(&robot, values);
                check_outputs(values, format_args!("in initialization mode"))
            }
        }
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        check_inputs(values)?;
        let substeps = (h / self.dt_internal).ceil();
        if !substeps.is_finite() || substeps > MAX_SUBSTEPS {
            return Err(ModelError::Error(format!(
                "a step of {h} s from t = {t} s needs {substeps:e} internal steps of dt_internal = {} s; \
                 at most {MAX_SUBSTEPS:e} are taken per communication step",
                self.dt_internal
            )));
        }
        let inputs = inputs_from(values);
        let robot = self.robot.take().ok_or_else(|| {
            ModelError::Error("doStep before the plant was initialised".to_string())
        })?;
        let result = plant::advance(&robot, &mut self.state, &inputs, h, self.dt_internal);
        let outcome = match result {
            Ok(()) => {
                self.write_outputs(&robot, values);
                check_outputs(
                    values,
                    format_args!("in the step from t = {t} s to t = {} s", t + h),
                )
            }
            Err(e) => Err(ModelError::Error(format!(
                "{} became non-finite in the step from t = {t} s to t = {} s; \
                 the state is kept as it was at t = {t} s",
                fmi_name_of(&e),
                t + h
            ))),
        };
        self.robot = Some(robot);
        outcome
    }

    fn serialize_state(&self, out: &mut Vec<f64>) {
        let s = &self.state;
        out.extend_from_slice(s.rigid.config.eta1.as_slice());
        out.extend_from_slice(s.rigid.config.orientation.as_ref().coords.as_slice());
        out.extend_from_slice(s.rigid.config.q.as_slice());
        out.extend_from_slice(s.rigid.zeta.as_slice());
        out.extend_from_slice(s.thrust.as_slice());
        out.extend_from_slice(self.euler.as_slice());
        out.push(self.dt_internal);
        out.push(if self.robot.is_some() { 1.0 } else { 0.0 });
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        const LEN: usize = 3 + 4 + 8 + 14 + 7 + 3 + 1 + 1;
        if data.len() != LEN {
            return Err(ModelError::Error(format!(
                "plant state has {} numbers, expected {LEN}",
                data.len()
            )));
        }
        if let Some(k) = data.iter().position(|x| !x.is_finite()) {
            return Err(ModelError::Error(format!(
                "plant state word {k} is {}, expected a finite number",
                data[k]
            )));
        }
        let initialized = data[LEN - 1] == 1.0;
        let robot = if initialized {
            Some(
                Robot::new(&params_from(values))
                    .map_err(|e| ModelError::Error(format!("invalid plant parameter: {e}")))?,
            )
        } else {
            None
        };
        let quat = nalgebra::Quaternion::new(data[6], data[3], data[4], data[5]);
        if !(quat.norm() - 1.0).abs().lt(&1e-6) {
            return Err(ModelError::Error(format!(
                "plant state orientation quaternion has norm {}, expected 1",
                quat.norm()
            )));
        }
        self.state = PlantState {
            rigid: State {
                config: Config {
                    eta1: Vector3::from_column_slice(&data[0..3]),
                    orientation: UnitQuaternion::new_unchecked(quat),
                    q: Joints::from_column_slice(&data[7..15]),
                },
                zeta: Vec14::from_column_slice(&data[15..29]),
            },
            thrust: Thrusts::from_column_slice(&data[29..36]),
        };
        self.euler = Vector3::from_column_slice(&data[36..39]);
        self.dt_internal = data[39];
        self.robot = robot;
        Ok(())
    }
}

impl PlantModel {
    fn write_outputs_initialized(&mut self, values: &mut Values) {
        let robot = self.robot.take().expect("called when initialised");
        self.write_outputs(&robot, values);
        self.robot = Some(robot);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    }
}
