//! The plant model behind the FMU: the mapping between FMI values (the table
//! of [`crate::variables`]) and the dynamics library's state, parameters and
//! integrator.

use std::sync::OnceLock;

use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14};
use fmi2_export::{Log, Model, ModelError, ModelInfo, Severity, Values};
use nalgebra::{UnitQuaternion, Vector3};

use crate::variables::build_info;
pub use crate::variables::{DOCUMENTATION_HTML, DT_INTERNAL_MIN, SCALAR_PARAMS, vr};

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
    /// Which joints' saturation has been reported (see [`PlantModel::report_saturation`]).
    joint_saturated: [bool; 8],
    /// The current the state was last advanced with (the initial `current_ned` at
    /// initialization): `energy_relative` is relative to it, so that a newly set input,
    /// refused at the next step if it is not finite, never makes an output NaN.
    current: Vector3<f64>,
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
    p.tau_q_max
        .copy_from_slice(&values.real[vr::TAU_Q_MAX..vr::TAU_Q_MAX + 8]);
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
/// Outputs: everything from `xi[1]` to `energy`, and `energy_relative`.
const OUTPUTS: [std::ops::Range<usize>; 2] = [
    vr::XI..vr::XI0,
    vr::ENERGY_RELATIVE..vr::ENERGY_RELATIVE + 1,
];
/// The initial state parameters `xi0`, `zeta0`.
const INITIAL_STATE: std::ops::Range<usize> = vr::XI0..vr::LINK_LENGTH;

/// At most this many internal steps per communication step: a step that
/// would need more (h = 1e300, or dt_internal = 1e-300) is refused instead of
/// hanging the master. 1e6 RK4 steps take a few seconds.
pub const MAX_SUBSTEPS: f64 = 1e6;

fn check_inputs(values: &Values) -> Result<(), ModelError> {
    match first_non_finite(values, INPUTS) {
        Some((name, x)) => Err(ModelError::Error(format!(
            "input {name} is {x}, expected a finite number"
        ))),
        None => Ok(()),
    }
}

/// The initial current: `energy_relative` is computed with it from initialization on.
fn check_initial_current(values: &Values) -> Result<(), ModelError> {
    match first_non_finite(values, vr::CURRENT..vr::CURRENT + 3) {
        Some((name, x)) => Err(ModelError::Error(format!(
            "input {name} is {x} at initialization, expected a finite number (energy_relative is \
             computed with it)"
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
    match OUTPUTS
        .iter()
        .find_map(|range| first_non_finite(values, range.clone()))
    {
        Some((name, x)) => Err(ModelError::Error(format!(
            "output {name} became {x} {when}; the state is kept as it was before"
        ))),
        None => Ok(()),
    }
}

impl PlantModel {
    /// Writes every output from the current state; no allocation.
    fn write_outputs(&mut self, robot: &Robot, values: &mut Values) {
        // Outputs depend on the state, the parameters, the commands (saturated) and the current
        // of the state, never on a current_ned set since the last step.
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
        let tau_q = plant::applied_joint_torque(robot, &inputs);
        r[vr::TAU_Q_APPLIED..vr::TAU_Q_APPLIED + 8].copy_from_slice(tau_q.as_slice());
        r[vr::ENERGY] = robot.energy(s);
        r[vr::ENERGY_RELATIVE] = robot.energy_relative(s, &self.current);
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
            joint_saturated: [false; 8],
            current: Vector3::zeros(),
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
        check_initial_current(values)?;
        let (state, eta2) = initial_state(values);
        self.state = state;
        self.current = inputs_from(values).current_ned;
        // Ideal thrusters apply the (saturated) command from t = 0; lagged ones start at rest.
        if robot.params().thruster_time_constant == 0.0 {
            self.state.thrust = plant::applied_thrust(&robot, &self.state, &inputs_from(values));
        }
        self.euler = eta2;
        self.dt_internal = dt;
        self.joint_saturated = [false; 8];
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
                check_initial_current(values)?;
                let (state, eta2) = initial_state(values);
                self.state = state;
                self.current = inputs_from(values).current_ned;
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
        log: &mut dyn Log,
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
                self.current = inputs.current_ned;
                self.report_saturation(&robot, &inputs, t, log);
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
        out.extend(self.joint_saturated.map(f64::from));
        out.extend_from_slice(self.current.as_slice());
        out.push(if self.robot.is_some() { 1.0 } else { 0.0 });
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        const LEN: usize = 3 + 4 + 8 + 14 + 7 + 3 + 1 + 8 + 3 + 1;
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
        self.joint_saturated = std::array::from_fn(|j| data[40 + j] == 1.0);
        self.current = Vector3::from_column_slice(&data[48..51]);
        self.robot = robot;
        Ok(())
    }
}

impl PlantModel {
    /// Joint-torque saturation, logged as the controller logs its thrust saturation
    /// (`status.rs` of aiauv-controller-model): once when it starts, with the joint, the
    /// commanded and applied torques and the time, and once when that joint is back within
    /// its limit, not every step. Called after a successful step from `t` over which
    /// `inputs` were applied.
    fn report_saturation(
        &mut self,
        robot: &Robot,
        inputs: &PlantInputs,
        t: f64,
        log: &mut dyn Log,
    ) {
        let applied = plant::applied_joint_torque(robot, inputs);
        for j in 0..8 {
            let sat = applied[j] != inputs.tau_q[j];
            if sat == self.joint_saturated[j] {
                continue;
            }
            if sat {
                log.log(
                    Severity::Warning,
                    "logPlant",
                    format_args!(
                        "joint {} torque saturated from t = {t} s: commanded tau_q[{}] = {} N.m, applied {} N.m \
                         (tau_q_max[{}] = {} N.m)",
                        j + 1,
                        j + 1,
                        inputs.tau_q[j],
                        applied[j],
                        j + 1,
                        robot.params().tau_q_max[j]
                    ),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logPlant",
                    format_args!(
                        "joint {} torque back within tau_q_max[{}] at t = {t} s",
                        j + 1,
                        j + 1
                    ),
                );
            }
            self.joint_saturated[j] = sat;
        }
    }

    fn write_outputs_initialized(&mut self, values: &mut Values) {
        let robot = self.robot.take().expect("called when initialised");
        self.write_outputs(&robot, values);
        self.robot = Some(robot);
    }
}
