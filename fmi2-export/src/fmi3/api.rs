//! The FMI 3.0 Co-Simulation functions, generic over the model: a thin layer
//! over the same core as [`crate::api`]. Every function that takes an
//! instance goes through the one guard of the core (catch_unwind, null and
//! magic check, the call-order table of [`crate::state`], the state
//! transition of its status); FMU state, logging and the model calls are the
//! core's. What is FMI 3.0's own is here:
//! - instantiation (fmi3InstantiateCoSimulation's arguments, the
//!   instantiationToken, the FMI 3.0 logger);
//! - array variables: an FMI 3.0 value reference names a whole array of the
//!   [`super::layout`], mapped onto the table's per-type value references, and
//!   `nValues` is checked against the sum of the array sizes;
//! - fmi3EnterInitializationMode (which takes the experiment of
//!   fmi2SetupExperiment) and fmi3DoStep's output arguments;
//! - the functions of features the FMUs do not have (Model Exchange, Event
//!   Mode, clocks, scheduled execution, configuration mode, derivatives,
//!   other base types): each checks the instance and call order, logs why it
//!   is not supported and returns fmi3Error.
//!
//! Value references of a type the model has no variables of (Float32, Int8,
//! ..., String, Binary, Clock) are unknown: a call with none succeeds, a call
//! with any is an error that says which type the value reference has.
//!
//! # Safety
//! As [`crate::api`]: pointers as the FMI 3.0 standard says.

use std::ffi::{c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::layout::{Base, Layout, Var3, layout};
use super::types::*;
use crate::api::{c_str, guard, null_arg, slice, slice_mut};
use crate::instance::{
    Fail, Instance, Outcome, integer_out_of_range, real_out_of_range, settable_in,
};
use crate::logging::{Callback, Logger};
use crate::model::Model;
use crate::state::{Api, Func, States};
use crate::types::fmi2Status;

pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// fmi3InstantiateCoSimulation. Returns NULL (after logging why, if a logger
/// was given) for a NULL instanceName or token, a token other than this
/// model's, `eventModeUsed` (the FMU has no Event Mode), required
/// intermediate variables (no intermediate update), an invalid table.
/// `earlyReturnAllowed` is accepted: fmi3DoStep never returns early.
///
/// # Safety
/// Pointers as in the FMI 3.0 standard.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        // SAFETY: NUL-terminated strings or null.
        let name = unsafe { c_str(instance_name) };
        let mut log = Logger::new(
            Callback::Fmi3(log_message),
            instance_environment,
            name.unwrap_or("?"),
            info,
            logging_on != 0,
        );
        if name.is_none() {
            log.error(format_args!(
                "{F}: instanceName is NULL or not UTF-8, expected a name"
            ));
            return std::ptr::null_mut();
        }
        if event_mode_used != 0 {
            log.error(format_args!(
                "{F}: eventModeUsed must be false, got true: `{}` declares hasEventMode=\"false\"",
                info.model_identifier
            ));
            return std::ptr::null_mut();
        }
        if n_required_intermediate_variables != 0 {
            log.error(format_args!(
                "{F}: nRequiredIntermediateVariables must be 0, got {n_required_intermediate_variables}: \
                 the FMU declares providesIntermediateUpdate=\"false\""
            ));
            return std::ptr::null_mut();
        }
        if let Err(e) = crate::validate::validate(info) {
            log.error(format_args!(
                "{F}: the model's variable table is invalid: {e}"
            ));
            return std::ptr::null_mut();
        }
        let (layout, token) = match layout(info)
            .and_then(|l| super::xml::instantiation_token(info).map(|t| (l, t)))
        {
            Ok(x) => x,
            Err(e) => {
                log.error(format_args!("{F}: the FMI 3.0 variables are invalid: {e}"));
                return std::ptr::null_mut();
            }
        };
        // SAFETY: NUL-terminated string or null.
        match unsafe { c_str(instantiation_token) } {
            Some(t) if t == token => {}
            other => {
                log.error(format_args!(
                    "{F}: instantiationToken mismatch: this binary of `{}` has {token}, the importer passed {}; \
                     the modelDescription.xml does not belong to this binary",
                    info.model_identifier,
                    other.unwrap_or("NULL")
                ));
                return std::ptr::null_mut();
            }
        }
        let inst = Box::new(Instance::<M>::new(
            log,
            token,
            Api::Fmi3,
            Some(Box::new(layout)),
        ));
        Box::into_raw(inst).cast::<c_void>()
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateModelExchange / fmi3InstantiateScheduledExecution: NULL,
/// with a message through the logger if one was given.
///
/// # Safety
/// Pointers as in the FMI 3.0 standard.
pub unsafe fn instantiate_unsupported<M: Model>(
    func: &str,
    instance_name: fmi3String,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        // SAFETY: NUL-terminated string or null.
        let name = unsafe { c_str(instance_name) }.unwrap_or("?");
        let mut log = Logger::new(
            Callback::Fmi3(log_message),
            instance_environment,
            name,
            info,
            false,
        );
        log.error(format_args!(
            "{func}: `{}` is a Co-Simulation FMU only (no ModelExchange or ScheduledExecution element): \
             expected fmi3InstantiateCoSimulation",
            info.model_identifier
        ));
    }));
    std::ptr::null_mut()
}

/// A function of a feature the FMUs do not have: call order checked like any
/// other (it is an error in `fatal` too), then fmi3Error with `why`.
///
/// # Safety
/// See the module docs.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, name: &'static str, why: &str) -> fmi3Status {
    let f = Func::Named(name, States::ANY_BUT_FATAL);
    unsafe {
        guard::<M>(c, f, format_args!(""), |inst| {
            Err(inst.error(f, format_args!("not supported: {why}")))
        })
    }
    .into()
}

pub const NO_EVENT_MODE: &str = "the FMU declares hasEventMode=\"false\" (and fmi3InstantiateCoSimulation requires eventModeUsed=false), so an instance never is in Event Mode: after fmi3ExitInitializationMode it is in Step Mode";
pub const NO_CLOCKS: &str = "the FMU has no clocks (no Clock variables, no scheduled execution)";
pub const NO_MODEL_EXCHANGE: &str = "the FMU is Co-Simulation only (no ModelExchange element)";

/// # Safety
/// See the module docs.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        crate::api::set_debug_logging::<M>(c, i32::from(logging_on != 0), n_categories, categories)
    }
    .into()
}

/// fmi3EnterInitializationMode: fmi2SetupExperiment's checks of the
/// experiment, then initialization mode. The tolerance is ignored, as in FMI
/// 2.0 (fixed internal step).
///
/// # Safety
/// See the module docs.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        guard::<M>(
            c,
            Func::EnterInitializationMode,
            format_args!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            ),
            |inst| {
                inst.setup_experiment(start_time, stop_time_defined != 0, stop_time)?;
                inst.enter_initialization_mode()
            },
        )
    }
    .into()
}

/// The FMI 3.0 variables of an instance, lent out for the body (the instance
/// stays usable for messages); put back afterwards.
fn with_layout<M: Model>(
    inst: &mut Instance<M>,
    body: impl FnOnce(&mut Instance<M>, &Layout) -> Outcome,
) -> Outcome {
    let Some(layout) = inst.layout3.take() else {
        unreachable!("an FMI 3.0 instance has its layout")
    };
    let result = body(inst, &layout);
    inst.layout3 = Some(layout);
    result
}

/// Checks that every value reference names a variable of `base` (a type
/// name: "Float64", "Int32", ...) and returns the number of values.
fn count_values<M: Model>(
    inst: &mut Instance<M>,
    f: Func,
    layout: &Layout,
    base: &str,
    vrs: &[u32],
) -> Result<usize, Fail> {
    let mut total = 0;
    for &vr in vrs {
        match layout.get(vr) {
            Some(v) if v.base.element() == base => total += v.len(),
            Some(v) => {
                return Err(inst.error(
                    f,
                    format_args!(
                        "value reference {vr} is `{}`, a {}{}, expected a {base}",
                        v.name,
                        v.base.element(),
                        match v.dimension {
                            Some(n) => format!(" array of {n}"),
                            None => String::new(),
                        }
                    ),
                ));
            }
            None => {
                return Err(inst.error(
                    f,
                    format_args!(
                        "unknown value reference {vr}: the value references are 0..={}",
                        layout.vars.len() - 1
                    ),
                ));
            }
        }
    }
    Ok(total)
}

fn check_n_values<M: Model>(
    inst: &mut Instance<M>,
    f: Func,
    total: usize,
    n_values: usize,
    nvr: usize,
) -> Result<(), Fail> {
    if total == n_values {
        return Ok(());
    }
    Err(inst.error(
        f,
        format_args!(
            "nValues must be {total} (the number of values of the {nvr} variables), got {n_values}"
        ),
    ))
}

/// The opening every getter and setter shares: the guard, the two arrays
/// (`values` turns the values pointer into a slice, `None` if NULL), every
/// value reference of type `base`, `nValues` the number of their values;
/// then `body` with the layout, the value references, the values and their
/// number.
#[allow(clippy::too_many_arguments)]
unsafe fn access<M: Model, V>(
    c: fmi3Instance,
    f: Func,
    base: &'static str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    n_values: usize,
    values: impl FnOnce() -> Option<V>,
    body: impl FnOnce(&mut Instance<M>, &Layout, &[u32], V, usize) -> Outcome,
) -> fmi3Status {
    unsafe {
        guard::<M>(
            c,
            f,
            format_args!("nValueReferences={nvr}, nValues={n_values}"),
            |inst| {
                let Some(vrs) = slice(vrs, nvr) else {
                    return Err(null_arg(inst, f, "valueReferences", nvr));
                };
                let Some(values) = values() else {
                    return Err(null_arg(inst, f, "values", n_values));
                };
                with_layout(inst, |inst, layout| {
                    let total = count_values(inst, f, layout, base, vrs)?;
                    check_n_values(inst, f, total, n_values, nvr)?;
                    body(inst, layout, vrs, values, total)
                })
            },
        )
    }
    .into()
}

/// The elements of the variables `vrs` in the order of their values: the
/// variable and the element's index in it.
fn elements<'a>(layout: &'a Layout, vrs: &'a [u32]) -> impl Iterator<Item = (&'a Var3, usize)> {
    vrs.iter().flat_map(|&vr| {
        let var = &layout.vars[vr as usize];
        (0..var.len()).map(move |e| (var, e))
    })
}

/// How a getter reads one element of a variable from the instance.
type Read<M, T> = fn(&Instance<M>, &Var3, usize) -> T;

/// Every getter of a type the model has: checks, lazy recomputation, copy.
#[allow(clippy::too_many_arguments)]
unsafe fn get<M: Model, T>(
    c: fmi3Instance,
    f: Func,
    base: &'static str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    read: Read<M, T>,
) -> fmi3Status {
    unsafe {
        access::<M, _>(
            c,
            f,
            base,
            vrs,
            nvr,
            n_values,
            || slice_mut(values, n_values),
            |inst, layout, vrs, out, _| {
                inst.refresh(f)?;
                for (k, (var, e)) in elements(layout, vrs).enumerate() {
                    out[k] = read(inst, var, e);
                }
                Ok(fmi2Status::fmi2OK)
            },
        )
    }
}

fn read_float64<M: Model>(inst: &Instance<M>, var: &Var3, e: usize) -> f64 {
    match var.base {
        Base::Time => inst.run.time,
        _ => inst.run.values.real[var.flat[e] as usize],
    }
}

fn read_int32<M: Model>(inst: &Instance<M>, var: &Var3, e: usize) -> i32 {
    inst.run.values.integer[var.flat[e] as usize]
}

fn read_boolean<M: Model>(inst: &Instance<M>, var: &Var3, e: usize) -> fmi3Boolean {
    u8::from(inst.run.values.boolean[var.flat[e] as usize])
}

/// # Safety
/// See the module docs.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        get::<M, f64>(
            c,
            Func::GetReal,
            "Float64",
            vrs,
            nvr,
            values,
            n_values,
            read_float64,
        )
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        get::<M, i32>(
            c,
            Func::GetInteger,
            "Int32",
            vrs,
            nvr,
            values,
            n_values,
            read_int32,
        )
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        get::<M, u8>(
            c,
            Func::GetBoolean,
            "Boolean",
            vrs,
            nvr,
            values,
            n_values,
            read_boolean,
        )
    }
}

/// A getter or setter of a type the model has no variables of (`name` is
/// the C function, `base` its type): only value references of other types
/// can be passed, which is an error naming them.
///
/// # Safety
/// See the module docs.
#[allow(clippy::too_many_arguments)]
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    name: &'static str,
    base: &'static str,
    setter: bool,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const c_void,
    n_values: usize,
) -> fmi3Status {
    let f = Func::Named(
        name,
        if setter {
            States::SETTABLE
        } else {
            States::READABLE
        },
    );
    // No variable has type `base`: a value reference is an error, and the
    // number of values of none is 0.
    unsafe {
        access::<M, _>(
            c,
            f,
            base,
            vrs,
            nvr,
            n_values,
            || slice(values.cast::<u8>(), n_values),
            |_, _, _, _, _| Ok(fmi2Status::fmi2OK),
        )
    }
}

/// The message of a variable that cannot be set in the current state.
fn not_settable<M: Model>(inst: &mut Instance<M>, f: Func, var: &Var3, rule: &str) -> Fail {
    let state = inst.run.state.name_in(Api::Fmi3);
    let kind = match var.first(inst.info) {
        Some(row) => format!("{} {}", row.variability.as_str(), row.causality.as_str()),
        None => "continuous independent".into(),
    };
    inst.error(
        f,
        format_args!(
            "cannot set `{}` (vr {}, {kind}) in state {state}: {rule}",
            var.name, var.value_reference
        ),
    )
}

/// How a setter checks one value for one element (`Err` with the range).
type Check<T> = fn(&crate::model::Variable, T) -> Result<(), String>;
/// How a setter writes one element.
type Write<M, T> = fn(&mut Instance<M>, &Var3, usize, T);

/// Every setter of a type the model has: all checks first (type, nValues,
/// settable in this state, range), then all writes: a rejected call changes
/// nothing, as in FMI 2.0.
#[allow(clippy::too_many_arguments)]
unsafe fn set<M: Model, T: Copy + std::fmt::Debug>(
    c: fmi3Instance,
    f: Func,
    base: &'static str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    check: Check<T>,
    write: Write<M, T>,
) -> fmi3Status {
    unsafe {
        access::<M, _>(
            c,
            f,
            base,
            vrs,
            nvr,
            n_values,
            || slice(values, n_values),
            |inst, layout, vrs, values, total| {
                let mut k = 0;
                for &vr in vrs {
                    let var = &layout.vars[vr as usize];
                    let Some(row) = var.first(inst.info) else {
                        return Err(not_settable(
                            inst,
                            f,
                            var,
                            "the independent variable (time) can never be set",
                        ));
                    };
                    if let Err(rule) = settable_in(row, inst.run.state) {
                        return Err(not_settable(inst, f, var, rule));
                    }
                    for e in 0..var.len() {
                        let v = values[k];
                        k += 1;
                        let element = &inst.info.variables[var.rows[e]];
                        if let Err(range) = check(element, v) {
                            return Err(inst.error(
                                f,
                                format_args!(
                                    "value {v:?} for `{}` (vr {vr}) is outside its range {range}; nothing was set",
                                    var.element_name(e)
                                ),
                            ));
                        }
                    }
                }
                for (k, (var, e)) in elements(layout, vrs).enumerate() {
                    write(inst, var, e, values[k]);
                }
                inst.run.dirty |= total > 0;
                Ok(fmi2Status::fmi2OK)
            },
        )
    }
}

fn check_float64(var: &crate::model::Variable, v: f64) -> Result<(), String> {
    match real_out_of_range(var, v) {
        Some((lo, hi)) => Err(format!("[{lo}, {hi}]")),
        None => Ok(()),
    }
}

fn check_int32(var: &crate::model::Variable, v: i32) -> Result<(), String> {
    match integer_out_of_range(var, v) {
        Some((lo, hi)) => Err(format!("[{lo}, {hi}]")),
        None => Ok(()),
    }
}

fn check_boolean(_: &crate::model::Variable, _: u8) -> Result<(), String> {
    Ok(())
}

/// # Safety
/// See the module docs.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        set::<M, f64>(
            c,
            Func::SetReal,
            "Float64",
            vrs,
            nvr,
            values,
            n_values,
            check_float64,
            |inst, var, e, v| inst.run.values.real[var.flat[e] as usize] = v,
        )
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        set::<M, i32>(
            c,
            Func::SetInteger,
            "Int32",
            vrs,
            nvr,
            values,
            n_values,
            check_int32,
            |inst, var, e, v| inst.run.values.integer[var.flat[e] as usize] = v,
        )
    }
}

/// Any non-zero byte is true.
///
/// # Safety
/// See the module docs.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        set::<M, u8>(
            c,
            Func::SetBoolean,
            "Boolean",
            vrs,
            nvr,
            values,
            n_values,
            check_boolean,
            |inst, var, e, v| inst.run.values.boolean[var.flat[e] as usize] = v != 0,
        )
    }
}

/// fmi3DoStep: the core's step (checks, backup, model step, commit or roll
/// back; allocation-free), then the output arguments: never an event, never
/// a request to terminate, never an early return; lastSuccessfulTime is the
/// end of the step, or its start after fmi3Discard.
///
/// # Safety
/// See the module docs.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: Func = Func::DoStep;
    unsafe {
        guard::<M>(
            c,
            F,
            format_args!(
                "currentCommunicationPoint={current_communication_point:?}, communicationStepSize={communication_step_size:?}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
            ),
            |inst| {
                for (name, null) in [
                    ("eventHandlingNeeded", event_handling_needed.is_null()),
                    ("terminateSimulation", terminate_simulation.is_null()),
                    ("earlyReturn", early_return.is_null()),
                    ("lastSuccessfulTime", last_successful_time.is_null()),
                ] {
                    if null {
                        return Err(inst.error(
                            F,
                            format_args!("argument {name} is NULL, expected a pointer to write to"),
                        ));
                    }
                }
                let outcome =
                    inst.do_step(current_communication_point, communication_step_size);
                *event_handling_needed = fmi3False;
                *terminate_simulation = fmi3False;
                *early_return = fmi3False;
                *last_successful_time = inst.run.last_successful_time;
                outcome
            },
        )
    }
    .into()
}
