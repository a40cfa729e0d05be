//! The plant model behind the FMU: the mapping between FMI values (the table
//! of [`crate::variables`]) and the dynamics library's state, parameters and
//! integrator.

use std::sync::OnceLock;

use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Config, Joints, Params, Robot, State, Thrusts, Vec14, names};
use fmi2_export::{Log, Model, ModelError, ModelInfo, Severity, Values};
use nalgebra::{UnitQuaternion, Vector3};

use crate::sensor::{Sensor, SensorParams};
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
    /// The sensor behind `xi_measured`: its generator and last sample.
    sensor: Sensor,
    /// Whether the thruster failure has begun (`thruster_failure_index` > 0 and
    /// `thruster_failure_time` reached).
    failed: bool,
}

/// The thruster failure the parameters describe, if any.
#[derive(Clone, Copy, Debug)]
struct Failure {
    /// 0-based thruster index.
    thruster: usize,
    time: f64,
    factor: f64,
}

fn failure_from(values: &Values) -> Option<Failure> {
    let k = values.integer[vr::THRUSTER_FAILURE_INDEX];
    (1..=aiauv_dynamics::N_THRUSTERS as i32)
        .contains(&k)
        .then(|| Failure {
            thruster: (k - 1) as usize,
            time: values.real[vr::THRUSTER_FAILURE_TIME],
            factor: values.real[vr::THRUSTER_FAILURE_FACTOR],
        })
}

/// The start of the failure within the step [t, t + h], as the part of the step before it
/// (0: from the start of the step, h: at its end), or `None` if it begins after the step.
/// Times within 1e-9 (relative, as the export layer compares communication points) of the
/// step's ends count as those ends, so that a master's t += h never leaves a sliver step.
fn failure_onset(failure: &Failure, t: f64, h: f64) -> Option<f64> {
    let end = t + h;
    let tol = 1e-9 * end.abs().max(1.0);
    if failure.time > end + tol {
        return None;
    }
    let before = failure.time - t;
    Some(if before <= tol {
        0.0
    } else if before >= h - tol {
        h
    } else {
        before
    })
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
/// Outputs: everything from `xi[1]` to `energy`, `energy_relative` and `xi_measured`.
const OUTPUTS: [std::ops::Range<usize>; 3] = [
    vr::XI..vr::XI0,
    vr::ENERGY_RELATIVE..vr::ENERGY_RELATIVE + 1,
    vr::XI_MEASURED..vr::XI_MEASURED + 14,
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

/// Layout version of the plant's model state words (the first word): 2 added the version word
/// itself, the sensor and the failure flag; 3 the sensor's drift, sampling and delay line. The export layer's GUID check already refuses a
/// state of an FMU with another variable table; this names a layout change that keeps it.
const STATE_LAYOUT_VERSION: f64 = 3.0;

impl PlantModel {
    /// The inputs as the plant applies them: a failed thruster's command is replaced by
    /// `thruster_failure_factor` x its saturated value (within +-thrust_max, so the dynamics'
    /// own saturation keeps it bit for bit, and the lag, being linear, then delivers factor x
    /// the intact thruster's lagged force).
    fn effective_inputs(&self, robot: &Robot, values: &Values) -> PlantInputs {
        let mut u = inputs_from(values);
        if self.failed
            && let Some(f) = failure_from(values)
        {
            let m = robot.params().thrust_max;
            let k = f.thruster;
            u.tau_thr[k] = f.factor * u.tau_thr[k].clamp(-m, m);
        }
        u
    }

    /// The failure begins: the failed thruster's lag state (the force it applies now) drops to
    /// factor x its value, and from now on its command is scaled too ([`Self::effective_inputs`]).
    fn begin_failure(&mut self, failure: &Failure) {
        self.failed = true;
        self.state.thrust[failure.thruster] *= failure.factor;
    }

    /// Writes the sensor's last sample to `xi_measured`.
    fn write_measured(&self, values: &mut Values) {
        values.real[vr::XI_MEASURED..vr::XI_MEASURED + 14].copy_from_slice(self.sensor.measured());
    }

    /// The first sample of the sensor, from the start state (xi as just written).
    fn start_sensor(&mut self, values: &mut Values) {
        let p = SensorParams::from_values(values);
        self.sensor = Sensor::start(&values.real[vr::XI..vr::XI + 14], &p);
        self.write_measured(values);
    }

    /// Writes every output from the current state; no allocation.
    fn write_outputs(&mut self, robot: &Robot, values: &mut Values) {
        // Outputs depend on the state, the parameters, the commands (saturated) and the current
        // of the state, never on a current_ned set since the last step.
        let inputs = self.effective_inputs(robot, values);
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
        self.write_measured(values);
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
            sensor: Sensor::start(&[0.0; 14], &SensorParams::none()),
            failed: false,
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
        SensorParams::from_values(values).check()?;
        let (state, eta2) = initial_state(values);
        self.state = state;
        self.current = inputs_from(values).current_ned;
        self.failed = false;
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
        // A failed exit leaves the values as they were: getters in `error` read them as they
        // are (no recomputation), so no non-finite output may stay behind.
        let before = values.real.clone();
        self.robot = Some(robot);
        self.write_outputs_initialized(values);
        self.start_sensor(values);
        let checked = check_outputs(values, format_args!("at initialization (t = start time)"));
        if checked.is_err() {
            values.real.copy_from_slice(&before);
            self.robot = None;
        }
        checked
    }

    fn calculate_values(
        &mut self,
        values: &mut Values,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        match &self.robot {
            Some(_) => {
                self.write_outputs_initialized(values);
                // Outputs must be finite whenever a getter reports fmi2OK.
                check_outputs(values, format_args!("after a change of the inputs"))
            }
            None => {
                // Initialization mode: outputs follow the current xi0/zeta0 and
                // parameters, as libcosim reads them there.
                let robot = Robot::new(&params_from(values))
                    .map_err(|e| ModelError::Error(format!("invalid plant parameter: {e}")))?;
                check_initial_state(values)?;
                check_initial_current(values)?;
                SensorParams::from_values(values).check()?;
                let (state, eta2) = initial_state(values);
                self.state = state;
                self.current = inputs_from(values).current_ned;
                self.euler = eta2;
                self.failed = false;
                self.write_outputs(&robot, values);
                // The sample exit-initialisation will take (index 0 of the seed's sequence).
                self.start_sensor(values);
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
        let failure = failure_from(values).filter(|_| !self.failed);
        let onset = failure.and_then(|f| failure_onset(&f, t, h).map(|before| (f, before)));
        let result = match onset {
            None => {
                let u = self.effective_inputs(&robot, values);
                plant::advance(&robot, &mut self.state, &u, h, self.dt_internal)
            }
            // The step is split where the failure begins: intact before, failed after.
            Some((f, before)) => {
                plant::advance(&robot, &mut self.state, &inputs, before, self.dt_internal).and_then(
                    |()| {
                        self.begin_failure(&f);
                        let u = self.effective_inputs(&robot, values);
                        plant::advance(&robot, &mut self.state, &u, h - before, self.dt_internal)
                    },
                )
            }
        };
        let outcome = match result {
            Ok(()) => {
                self.current = inputs.current_ned;
                if let Some((f, before)) = onset {
                    self.report_failure(&f, t + before, log);
                }
                self.report_saturation(&robot, &inputs, t, log);
                self.write_outputs(&robot, values);
                let p = SensorParams::from_values(values);
                // Not `?`: the robot must be put back below whatever the outcome.
                let sampled = self
                    .sensor
                    .step(t, h, &values.real[vr::XI..vr::XI + 14], &p);
                self.write_measured(values);
                sampled.and_then(|()| {
                    check_outputs(
                        values,
                        format_args!("in the step from t = {t} s to t = {} s", t + h),
                    )
                })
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

    /// Layout (f64 words): the layout version, eta1 (3), the orientation quaternion (4, i j k w),
    /// q (8), zeta (14), the thrust lag state (7), the last Euler angles (3), dt_internal,
    /// the joints' saturation flags (8), the current (3), initialised (0/1), the sensor
    /// ([`Sensor::serialize`]: generators, last sample, drift, sampling, the delay line's entries
    /// the latency can still need), and
    /// whether the thruster failure has begun (0/1).
    fn serialize_state(&self, out: &mut Vec<f64>) {
        let s = &self.state;
        out.push(STATE_LAYOUT_VERSION);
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
        self.sensor.serialize(out);
        out.push(f64::from(u8::from(self.failed)));
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        // The words before the sensor (the version included), and the sensor's length, which
        // its delay line's entry count sets.
        const SENSOR_AT: usize = 1 + 3 + 4 + 8 + 14 + 7 + 3 + 1 + 8 + 3 + 1;
        if data.first() != Some(&STATE_LAYOUT_VERSION) {
            return Err(ModelError::Error(format!(
                "plant state layout version {:?}, this FMU reads version {STATE_LAYOUT_VERSION} \
                 (a state of an older build of the plant cannot be restored)",
                data.first()
            )));
        }
        let sensor_words = Sensor::words(data.get(SENSOR_AT..).unwrap_or(&[]))?;
        let len = SENSOR_AT + sensor_words + 1;
        if data.len() != len {
            return Err(ModelError::Error(format!(
                "plant state has {} numbers, expected {len}",
                data.len()
            )));
        }
        if let Some(k) = data.iter().position(|x| !x.is_finite()) {
            return Err(ModelError::Error(format!(
                "plant state word {k} is {}, expected a finite number",
                data[k]
            )));
        }
        let flag = |k: usize, what: &str| match data[k] {
            0.0 => Ok(false),
            1.0 => Ok(true),
            x => Err(ModelError::Error(format!(
                "plant state word {k} ({what}) is {x}, expected 0 or 1"
            ))),
        };
        // Word 0 is the version; the rest as before it was added.
        let d = &data[1..];
        let initialized = flag(1 + 51, "initialised")?;
        let failed = flag(len - 1, "thruster failure begun")?;
        let latency = SensorParams::from_values(values).latency;
        let sensor = Sensor::deserialize(&data[SENSOR_AT..len - 1], latency)?;
        let robot = if initialized {
            Some(
                Robot::new(&params_from(values))
                    .map_err(|e| ModelError::Error(format!("invalid plant parameter: {e}")))?,
            )
        } else {
            None
        };
        let quat = nalgebra::Quaternion::new(d[6], d[3], d[4], d[5]);
        if !(quat.norm() - 1.0).abs().lt(&1e-6) {
            return Err(ModelError::Error(format!(
                "plant state orientation quaternion has norm {}, expected 1",
                quat.norm()
            )));
        }
        self.state = PlantState {
            rigid: State {
                config: Config {
                    eta1: Vector3::from_column_slice(&d[0..3]),
                    orientation: UnitQuaternion::new_unchecked(quat),
                    q: Joints::from_column_slice(&d[7..15]),
                },
                zeta: Vec14::from_column_slice(&d[15..29]),
            },
            thrust: Thrusts::from_column_slice(&d[29..36]),
        };
        self.euler = Vector3::from_column_slice(&d[36..39]);
        self.dt_internal = d[39];
        self.joint_saturated = std::array::from_fn(|j| d[40 + j] == 1.0);
        self.current = Vector3::from_column_slice(&d[48..51]);
        self.robot = robot;
        self.sensor = sensor;
        self.failed = failed;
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

    /// The thruster failure began at `t` (logged once, as a warning).
    fn report_failure(&self, f: &Failure, t: f64, log: &mut dyn Log) {
        log.log(
            Severity::Warning,
            "logPlant",
            format_args!(
                "thruster {} ({}) failed at t = {t} s (thruster_failure_time = {} s): it delivers \
                 {} x its force from then on (thruster_failure_factor); thrust_applied[{}] shows it",
                f.thruster + 1,
                names::THRUSTERS[f.thruster],
                f.time,
                f.factor,
                f.thruster + 1
            ),
        );
    }

    fn write_outputs_initialized(&mut self, values: &mut Values) {
        let robot = self.robot.take().expect("called when initialised");
        self.write_outputs(&robot, values);
        self.robot = Some(robot);
    }
}
