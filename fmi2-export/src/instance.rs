//! One FMU instance: the model, its values, the simulation clock, the state of
//! the state machine, and the logger. Methods here do the work of each FMI
//! function after `api` has checked the pointer and the call order; they
//! return `Outcome` and log their own error messages.

use std::any::TypeId;

use crate::fmi3::layout::Layout;
use crate::logging::Logger;
use crate::model::{
    Causality, Initial, Model, ModelError, ModelInfo, Values, VarType, Variability, Variable,
};
use crate::state::{Api, Func, State};
use crate::types::fmi2Status;
use crate::validate::effective_initial;

/// First word of every instance, to reject pointers that are not one.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI2INST");

/// Why a call failed; the status is logged where the failure is detected.
/// (fmi2Fatal has no variant: it only comes from a caught panic, which the
/// guard in `api` handles itself.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Fail {
    Discard,
    Error,
}

/// `Ok(fmi2OK | fmi2Warning)` or how the call failed.
pub(crate) type Outcome = Result<fmi2Status, Fail>;

/// Tolerance for comparing a master's communication point with the FMU's time.
/// Masters that accumulate `t += h` drift from the exact `n h` by about
/// `n` ulps; after 10^6 steps that is ~2e-10 relative, so 1e-9 relative (1e-9 s
/// absolute near zero) accepts them while still catching a skipped or repeated
/// step (those are off by a whole h, >= 1e-6 s for any sensible step). A few
/// ulps on top would be redundant: 4 ulp(t) ~ 9e-16 |t| is below 1e-9 |t|.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Everything fmi2GetFMUstate saves and fmi2Reset re-creates.
#[derive(Clone)]
pub(crate) struct Run<M> {
    pub state: State,
    pub model: M,
    pub values: Values,
    /// A setter changed values since outputs were last computed.
    pub dirty: bool,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    /// The step size of the first step, enforced when the model cannot
    /// handle a variable communication step size.
    pub fixed_step: Option<f64>,
}

impl<M: Model> Run<M> {
    pub(crate) fn fresh(start_values: &Values) -> Run<M> {
        Run {
            state: State::Instantiated,
            model: M::new(),
            values: start_values.clone(),
            // Outputs without start values are only known once calculated.
            dirty: true,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            fixed_step: None,
        }
    }
}

/// Copies values without allocating when the vectors already have the length
/// (`derive(Clone)`'s `clone_from` would build new vectors; `Vec::clone_from`
/// reuses the buffers).
pub(crate) fn copy_values(dst: &mut Values, src: &Values) {
    dst.real.clone_from(&src.real);
    dst.integer.clone_from(&src.integer);
    dst.boolean.clone_from(&src.boolean);
}

/// Start values of the table (0 / false where the standard gives none: those
/// are calculated before anyone can read them).
pub fn start_values(info: &ModelInfo) -> Values {
    let mut v = Values::default();
    for var in &info.variables {
        match var.var_type {
            VarType::Real { start, .. } => v.real.push(start.unwrap_or(0.0)),
            VarType::Integer { start, .. } => v.integer.push(start.unwrap_or(0)),
            VarType::Boolean { start } => v.boolean.push(start.unwrap_or(false)),
        }
    }
    v
}

/// One parameter value of a named set of parameters (a preset), as a master sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParameterValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The parameters (name, value) whose value in `changed` differs from `defaults`, in the
/// variable table's order: what a preset sets, written as start values for any master.
pub fn changed_parameters(
    info: &'static ModelInfo,
    defaults: &Values,
    changed: &Values,
) -> Vec<(&'static str, ParameterValue)> {
    info.variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .filter_map(|v| {
            let k = v.value_reference as usize;
            let value = match v.var_type {
                VarType::Real { .. } => (changed.real[k] != defaults.real[k])
                    .then_some(ParameterValue::Real(changed.real[k])),
                VarType::Integer { .. } => (changed.integer[k] != defaults.integer[k])
                    .then_some(ParameterValue::Integer(changed.integer[k])),
                VarType::Boolean { .. } => (changed.boolean[k] != defaults.boolean[k])
                    .then_some(ParameterValue::Boolean(changed.boolean[k])),
            };
            value.map(|x| (v.name.as_str(), x))
        })
        .collect()
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// In which states fmi2Set* may change this variable (FMI 2.0.4 section 4.2.4,
/// footnotes of the Co-Simulation table), and the rule in words for messages.
pub(crate) fn settable_in(var: &Variable, state: State) -> Result<(), &'static str> {
    use State::*;
    if var.variability == Variability::Constant {
        return Err("constants can never be set");
    }
    match var.causality {
        Causality::Input => Ok(()), // the state table already limits Set* to instantiated/initializationMode/stepComplete
        Causality::Independent => Err("the independent variable (time) can never be set"),
        Causality::Parameter if var.variability == Variability::Tunable => Ok(()),
        Causality::Parameter => match state {
            Instantiated | InitializationMode => Ok(()),
            _ => Err("fixed parameters can only be set before fmi2ExitInitializationMode"),
        },
        Causality::CalculatedParameter | Causality::Output | Causality::Local => {
            match effective_initial(var) {
                Some(Initial::Exact) if matches!(state, Instantiated | InitializationMode) => {
                    Ok(())
                }
                Some(Initial::Exact) => Err(
                    "variables with initial=exact can only be set before fmi2ExitInitializationMode",
                ),
                Some(Initial::Approx) if state == Instantiated => Ok(()),
                Some(Initial::Approx) => {
                    Err("variables with initial=approx (a guess) can only be set in instantiated")
                }
                _ => Err(
                    "outputs and calculated parameters with initial=calculated are computed by the FMU and cannot be set",
                ),
            }
        }
    }
}

/// The range `[min, max]` of a Real when `v` is outside it (NaN is outside
/// every range): the one rule of both setters (fmi2SetReal, fmi3SetFloat64).
pub(crate) fn real_out_of_range(var: &Variable, v: f64) -> Option<(f64, f64)> {
    let VarType::Real { min, max, .. } = var.var_type else {
        unreachable!("Real table holds Real variables")
    };
    let (lo, hi) = (
        min.unwrap_or(f64::NEG_INFINITY),
        max.unwrap_or(f64::INFINITY),
    );
    (v.is_nan() || min.is_some_and(|lo| v < lo) || max.is_some_and(|hi| v > hi)).then_some((lo, hi))
}

/// As [`real_out_of_range`], for an Integer (fmi2SetInteger, fmi3SetInt32).
pub(crate) fn integer_out_of_range(var: &Variable, v: i32) -> Option<(i32, i32)> {
    let VarType::Integer { min, max, .. } = var.var_type else {
        unreachable!("Integer table holds Integer variables")
    };
    (min.is_some_and(|lo| v < lo) || max.is_some_and(|hi| v > hi))
        .then_some((min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX)))
}

/// The FMU instance behind an `fmi2Component`. `repr(C)` so that the magic and
/// the model's type id sit at fixed offsets and can be checked before the rest
/// of a pointer is trusted.
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) type_id: TypeId,
    pub(crate) run: Run<M>,
    backup_model: M,
    backup_values: Values,
    pub(crate) start_values: Values,
    pub(crate) log: Logger,
    pub(crate) info: &'static ModelInfo,
    pub(crate) guid: String,
    /// The C API the instance was created through (names in messages).
    pub(crate) api: Api,
    /// The FMI 3.0 variables (arrays onto the table's value references), for
    /// an instance of the FMI 3.0 API.
    pub(crate) layout3: Option<Box<Layout>>,
    /// Table index of each variable, by value reference, per base type.
    real_vars: Vec<usize>,
    integer_vars: Vec<usize>,
    boolean_vars: Vec<usize>,
}

impl<M: Model> Instance<M> {
    /// `info` must have passed [`crate::validate::validate`] (value references
    /// contiguous per type), which fmi2Instantiate checks first.
    pub(crate) fn new(
        log: Logger,
        guid: String,
        api: Api,
        layout3: Option<Box<Layout>>,
    ) -> Instance<M> {
        let info = M::info();
        let start = start_values(info);
        let mut real_vars = Vec::new();
        let mut integer_vars = Vec::new();
        let mut boolean_vars = Vec::new();
        for (i, var) in info.variables.iter().enumerate() {
            match var.var_type {
                VarType::Real { .. } => real_vars.push(i),
                VarType::Integer { .. } => integer_vars.push(i),
                VarType::Boolean { .. } => boolean_vars.push(i),
            }
        }
        let run = Run::<M>::fresh(&start);
        Instance {
            magic: INSTANCE_MAGIC,
            type_id: TypeId::of::<M>(),
            backup_model: run.model.clone(),
            backup_values: start.clone(),
            run,
            start_values: start,
            log,
            info,
            guid,
            api,
            layout3,
            real_vars,
            integer_vars,
            boolean_vars,
        }
    }

    pub(crate) fn fail(
        &mut self,
        func: Func,
        fail: Fail,
        message: std::fmt::Arguments<'_>,
    ) -> Fail {
        let status = match fail {
            Fail::Discard => fmi2Status::fmi2Discard,
            Fail::Error => fmi2Status::fmi2Error,
        };
        self.log.emit(
            status,
            status.category(),
            format_args!("{}: {}", func.name_in(self.api), message),
        );
        fail
    }

    pub(crate) fn error(&mut self, func: Func, message: std::fmt::Arguments<'_>) -> Fail {
        self.fail(func, Fail::Error, message)
    }

    /// Maps a model failure outside doStep: there is no step to discard, so a
    /// Discard is an error too.
    fn model_error(&mut self, func: Func, what: &str, e: ModelError) -> Fail {
        let msg = match &e {
            ModelError::Discard(m) | ModelError::Error(m) => m.as_str(),
        };
        self.error(func, format_args!("{what} failed: {msg}"))
    }

    fn variable(&mut self, func: Func, kind: Kind, vr: u32) -> Result<&'static Variable, Fail> {
        let table = match kind {
            Kind::Real => &self.real_vars,
            Kind::Integer => &self.integer_vars,
            Kind::Boolean => &self.boolean_vars,
            Kind::String => &[][..],
        };
        match table.get(vr as usize) {
            Some(&i) => Ok(&self.info.variables[i]),
            None if table.is_empty() => Err(self.error(
                func,
                format_args!(
                    "unknown value reference {vr}: this model has no {} variables",
                    kind.name()
                ),
            )),
            None => {
                let n = table.len();
                Err(self.error(
                    func,
                    format_args!(
                        "unknown value reference {vr}: {} value references are 0..={}",
                        kind.name(),
                        n - 1
                    ),
                ))
            }
        }
    }

    fn check_settable(&mut self, func: Func, var: &'static Variable) -> Result<(), Fail> {
        let state = self.run.state;
        settable_in(var, state).map_err(|rule| {
            self.error(
                func,
                format_args!(
                    "cannot set `{}` (vr {}, {} {}) in state {}: {rule}",
                    var.name,
                    var.value_reference,
                    var.variability.as_str(),
                    var.causality.as_str(),
                    state.name_in(self.api)
                ),
            )
        })
    }

    /// Recomputes outputs if a setter made them stale (initialization mode and
    /// stepping only: in the other readable states no setter can have run, and
    /// in `error` the values are returned as they are, for debugging).
    pub(crate) fn refresh(&mut self, func: Func) -> Result<(), Fail> {
        if self.run.dirty
            && matches!(
                self.run.state,
                State::InitializationMode | State::StepComplete
            )
        {
            let run = &mut self.run;
            match run.model.calculate_values(&mut run.values, &mut self.log) {
                Ok(()) => run.dirty = false,
                Err(e) => return Err(self.model_error(func, "calculating the outputs", e)),
            }
        }
        Ok(())
    }

    pub(crate) fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Outcome {
        self.refresh(Func::GetReal)?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.variable(Func::GetReal, Kind::Real, *r)?;
            *o = self.run.values.real[var.value_reference as usize];
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Outcome {
        self.refresh(Func::GetInteger)?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.variable(Func::GetInteger, Kind::Integer, *r)?;
            *o = self.run.values.integer[var.value_reference as usize];
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Outcome {
        self.refresh(Func::GetBoolean)?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.variable(Func::GetBoolean, Kind::Boolean, *r)?;
            *o = i32::from(self.run.values.boolean[var.value_reference as usize]);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// This layer has no String variables: any value reference is unknown.
    pub(crate) fn string_vr(&mut self, func: Func, vr: &[u32]) -> Outcome {
        if let Some(&r) = vr.first() {
            self.variable(func, Kind::String, r)?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// All checks first, then all writes: a rejected call changes nothing.
    pub(crate) fn set_real(&mut self, vr: &[u32], value: &[f64]) -> Outcome {
        const F: Func = Func::SetReal;
        for (&r, &v) in vr.iter().zip(value) {
            let var = self.variable(F, Kind::Real, r)?;
            self.check_settable(F, var)?;
            if let Some((lo, hi)) = real_out_of_range(var, v) {
                return Err(self.error(
                    F,
                    format_args!(
                        "value {v:?} for `{}` (vr {r}) is outside its range [{lo}, {hi}]; nothing was set",
                        var.name,
                    ),
                ));
            }
        }
        for (&r, &v) in vr.iter().zip(value) {
            self.run.values.real[r as usize] = v;
        }
        self.run.dirty |= !vr.is_empty();
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn set_integer(&mut self, vr: &[u32], value: &[i32]) -> Outcome {
        const F: Func = Func::SetInteger;
        for (&r, &v) in vr.iter().zip(value) {
            let var = self.variable(F, Kind::Integer, r)?;
            self.check_settable(F, var)?;
            if let Some((lo, hi)) = integer_out_of_range(var, v) {
                return Err(self.error(
                    F,
                    format_args!(
                        "value {v} for `{}` (vr {r}) is outside its range [{lo}, {hi}]; nothing was set",
                        var.name,
                    ),
                ));
            }
        }
        for (&r, &v) in vr.iter().zip(value) {
            self.run.values.integer[r as usize] = v;
        }
        self.run.dirty |= !vr.is_empty();
        Ok(fmi2Status::fmi2OK)
    }

    /// Any non-zero fmi2Boolean is true, as in C.
    pub(crate) fn set_boolean(&mut self, vr: &[u32], value: &[i32]) -> Outcome {
        const F: Func = Func::SetBoolean;
        for &r in vr {
            let var = self.variable(F, Kind::Boolean, r)?;
            self.check_settable(F, var)?;
        }
        for (&r, &v) in vr.iter().zip(value) {
            self.run.values.boolean[r as usize] = v != 0;
        }
        self.run.dirty |= !vr.is_empty();
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn setup_experiment(
        &mut self,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> Outcome {
        const F: Func = Func::SetupExperiment;
        if !start.is_finite() {
            return Err(self.error(F, format_args!("startTime must be finite, got {start}")));
        }
        if stop_defined && !(stop.is_finite() && stop >= start) {
            return Err(self.error(
                F,
                format_args!("stopTime must be finite and >= startTime {start}, got {stop}"),
            ));
        }
        let run = &mut self.run;
        run.start_time = start;
        run.time = start;
        run.last_successful_time = start;
        run.stop_time = stop_defined.then_some(stop);
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Outcome {
        self.run.state = State::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Outcome {
        let run = &mut self.run;
        match run
            .model
            .exit_initialization(&mut run.values, &mut self.log)
        {
            Ok(()) => {
                run.dirty = false;
                run.state = State::StepComplete;
                run.last_successful_time = run.time;
                Ok(fmi2Status::fmi2OK)
            }
            Err(e) => Err(self.model_error(Func::ExitInitializationMode, "initialisation", e)),
        }
    }

    pub(crate) fn terminate(&mut self) -> Outcome {
        self.run.state = State::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    /// Back to the state right after fmi2Instantiate: a fresh model, the start
    /// values, time 0, no experiment. Logging settings are kept (they belong to
    /// the master's session, not to the simulation run).
    pub(crate) fn reset(&mut self) -> Outcome {
        self.run = Run::fresh(&self.start_values);
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2DoStep: checks, backup, model step, then commit or roll back.
    /// Allocation-free on the success path: the backup reuses its buffers.
    pub(crate) fn do_step(&mut self, tc: f64, h: f64) -> Outcome {
        const F: Func = Func::DoStep;
        let t = self.run.time;
        let tol = time_tolerance(t);
        if !tc.is_finite() || (tc - t).abs() > tol {
            return Err(self.error(
                F,
                format_args!(
                    "currentCommunicationPoint must equal the FMU's time {t:?} (within {tol:e}); got {tc:?}: a step was skipped or repeated"
                ),
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(self.error(
                F,
                format_args!("communicationStepSize must be finite and > 0, got {h:?}"),
            ));
        }
        if let Some(stop) = self.run.stop_time
            && tc + h > stop + time_tolerance(stop)
        {
            return Err(self.error(
                F,
                format_args!(
                    "the step from {tc:?} by {h:?} ends at {:?}, past stopTime {stop:?}",
                    tc + h
                ),
            ));
        }
        if !self
            .info
            .capabilities
            .can_handle_variable_communication_step_size
        {
            match self.run.fixed_step {
                Some(h0) if (h - h0).abs() > 1e-9 * h0 => {
                    return Err(self.error(
                        F,
                        format_args!(
                            "canHandleVariableCommunicationStepSize is false: expected the step size of the first step {h0:?}, got {h:?}"
                        ),
                    ));
                }
                Some(_) => {}
                None => self.run.fixed_step = Some(h),
            }
        }

        self.backup_model.clone_from(&self.run.model);
        copy_values(&mut self.backup_values, &self.run.values);
        let run = &mut self.run;
        match run.model.do_step(&mut run.values, tc, h, &mut self.log) {
            Ok(()) => {
                run.time = tc + h;
                run.last_successful_time = run.time;
                run.dirty = false;
                Ok(fmi2Status::fmi2OK)
            }
            Err(e) => {
                // Roll back: the model may have advanced part of the way.
                std::mem::swap(&mut run.model, &mut self.backup_model);
                std::mem::swap(&mut run.values, &mut self.backup_values);
                match e {
                    ModelError::Discard(msg) => {
                        run.state = State::StepFailed;
                        Err(self.fail(
                            F,
                            Fail::Discard,
                            format_args!(
                                "step from {tc:?} by {h:?} discarded, state rolled back to t = {t:?}: {msg}"
                            ),
                        ))
                    }
                    ModelError::Error(msg) => Err(self.error(
                        F,
                        format_args!("step from {tc:?} by {h:?} failed, values rolled back to t = {t:?}: {msg}"),
                    )),
                }
            }
        }
    }
}
