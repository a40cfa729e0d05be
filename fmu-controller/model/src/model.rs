//! The controller model behind the FMU: [`ControllerModel`], the
//! `fmi2_export::Model` that runs [`crate::controller::Controller`] on FMI
//! values. Its parts: the variable table ([`crate::variables`]), the mapping
//! of parameters and inputs ([`crate::settings`]), the status logging
//! ([`crate::status`]) and the FMU state words ([`crate::state`]).

use std::sync::OnceLock;

use crate::controller::{Controller, MeasuredForces, MeasurementStatus, StepError};
use crate::settings::{build_controller, check_inputs, measurement, setpoint};
use crate::status::{Reported, StepContext};
use crate::types::{Joints, Thrusts, Vec14};
use crate::variables::build_info;
use fmi2_export::{Log, Model, ModelError, ModelInfo, Severity, Values};
use nalgebra::Isometry3;

pub use crate::settings::fmu_defaults;
pub use crate::variables::{ee_setpoint_default, vr};

/// The HTML body of documentation/index.html (the packaging tool appends the
/// generated variables table).
pub const DOCUMENTATION_HTML: &str = include_str!("../doc/body.html");

/// The controller FMU's model.
#[derive(Clone, Debug)]
pub struct ControllerModel {
    /// Built from the parameters at exitInitializationMode.
    controller: Option<Controller>,
    reported: Reported,
    /// The measured forces were reported unconnected (once per
    /// initialisation; not part of the FMU state, which only logging reads).
    unconnected_reported: bool,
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
                r[vr::THRUSTER_EFFECTIVENESS..vr::THRUSTER_EFFECTIVENESS + 7]
                    .copy_from_slice(st.health.effectiveness.as_slice());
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
                r[vr::ALPHA..vr::ALPHA + 14]
                    .copy_from_slice(controller.settings().alpha0.as_slice());
                r[vr::THRUSTER_EFFECTIVENESS..vr::THRUSTER_EFFECTIVENESS + 7].fill(1.0);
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
}

impl Model for ControllerModel {
    fn info() -> &'static ModelInfo {
        static INFO: OnceLock<ModelInfo> = OnceLock::new();
        INFO.get_or_init(build_info)
    }

    fn new() -> Self {
        ControllerModel {
            controller: None,
            reported: Reported::default(),
            unconnected_reported: false,
        }
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        check_inputs(Self::info(), values, "at fmi2ExitInitializationMode")?;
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
                "initialised: observer L = {:.3}, thrust limit {} N",
                c.settings().observer_l[0],
                c.settings().allocation.thrust_max
            ),
        );
        Self::write_outputs(&c, values);
        self.controller = Some(c);
        self.reported = Reported::default();
        self.unconnected_reported = false;
        Ok(())
    }

    fn calculate_values(
        &mut self,
        values: &mut Values,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        check_inputs(Self::info(), values, "when the outputs were read")?;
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
        let out = match c.step_with(&xi, &sp, Some(&measured_forces(values)), h) {
            Ok(out) => *out,
            Err(e) => return Err(refused(&e, t, h)),
        };
        let c = self.controller.as_ref().expect("checked above");
        log_measurement(c, &out.measurement, &xi, t, log);
        log_failed_thrusters(c, &out.thrusters_found_failed, t + h, log);
        if out.measured_forces_unconnected && !self.unconnected_reported {
            log_unconnected(c, t, log);
            self.unconnected_reported = true;
        }
        Self::write_outputs_for(c, values, &xi, &sp);
        let step = step_context(c, values, t, h);
        self.reported.report(&out, &step, log);
        Ok(())
    }

    fn serialize_state(&self, out: &mut Vec<f64>) {
        crate::state::serialize(self.controller.as_ref(), &self.reported, out);
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        let (controller, reported) = crate::state::deserialize(data, values)?;
        self.controller = controller;
        self.reported = reported;
        Ok(())
    }
}

/// The forces the plant reports it applied over the last step.
fn measured_forces(values: &Values) -> MeasuredForces {
    let r = &values.real;
    MeasuredForces {
        thrust: Thrusts::from_column_slice(&r[vr::THRUST_MEASURED..vr::THRUST_MEASURED + 7]),
        tau_q: Joints::from_column_slice(&r[vr::TAU_Q_MEASURED..vr::TAU_Q_MEASURED + 8]),
    }
}

/// A refused step as the FMI status: discard for a non-finite or singular
/// result, error otherwise.
fn refused(e: &StepError, t: f64, h: f64) -> ModelError {
    let msg = format!(
        "step from t = {t} s to t = {} s refused: {e}; the outputs keep their previous values",
        t + h
    );
    match e {
        StepError::NonFinite { .. } | StepError::EulerSingularity { .. } => {
            ModelError::Discard(msg)
        }
        _ => ModelError::Error(msg),
    }
}

/// A measurement the gate replaced, or the restart after too many.
fn log_measurement(
    c: &Controller,
    status: &MeasurementStatus,
    xi: &Vec14,
    t: f64,
    log: &mut dyn Log,
) {
    let gate = c.settings().measurement_gate;
    match *status {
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
                c.settings().measurement_gate_samples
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
                c.settings().measurement_gate_samples
            ),
        ),
    }
}

/// Each thruster the health monitor found failed in the step ending at `t_end`.
fn log_failed_thrusters(c: &Controller, failed: &[bool], t_end: f64, log: &mut dyn Log) {
    for k in (0..failed.len()).filter(|&k| failed[k]) {
        let st = c.state().expect("a step was made");
        log.log(
            Severity::Warning,
            "logController",
            format_args!(
                "t = {:.3} s: thruster {} delivers {:.2} of its command (thrust_measured[{}] against the \
                 command, fitted over the last 0.2 s): it counts as failed, and the allocation uses it at \
                 its estimated effectiveness from now on (thruster_effectiveness[{}]; 0 = left out)",
                t_end,
                k + 1,
                st.health.effectiveness[k],
                k + 1,
                k + 1
            ),
        );
    }
}

/// The measured-force inputs look unconnected: what the observer uses instead.
fn log_unconnected(c: &Controller, t: f64, log: &mut dyn Log) {
    let (delay, when) = match c.settings().output_delay_steps {
        Some(1) => (1, "one step later"),
        _ => (0, "at once"),
    };
    log.log(
        Severity::Warning,
        "logController",
        format_args!(
            "step at t = {t} s: thrust_measured and tau_q_measured are all exactly 0 while the controller \
             commands non-zero forces, so they look unconnected (connect them from the plant's \
             thrust_applied and tau_q_applied): the observer uses the controller's own output as applied \
             {when} (output_delay_steps = {delay}; 0 suits a Gauss-Seidel master that steps the controller \
             first, 1 a Jacobi master)"
        ),
    );
}

/// What the status report needs besides the step's output: the end-effector
/// error norms from the outputs just written.
fn step_context(c: &Controller, values: &Values, t: f64, h: f64) -> StepContext {
    let e = &values.real[vr::EE_ERROR..vr::EE_ERROR + 6];
    let norm = |x: &[f64]| x.iter().map(|x| x * x).sum::<f64>().sqrt();
    StepContext {
        t_end: t + h,
        h,
        ee_error: (norm(&e[..3]), norm(&e[3..])),
        levelling: c.settings().reference.level_gain > 0.0,
    }
}
