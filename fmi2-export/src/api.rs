//! The FMI 2.0 functions, generic over the model. `exports.rs` turns each into
//! an exported C symbol with one call; everything else happens here.
//!
//! Every function that takes an `fmi2Component` goes through one guard:
//! `catch_unwind` around everything (a panic becomes fmi2Fatal and a log
//! message, never an unwind into the master), the null and magic check of the
//! component, the call-order check against [`Func::allowed_states`], then the
//! work, and finally the state transition of its status: fmi2Error moves the
//! instance to `error` (FMI 2.0.4 section 4.2.4: "a function call for this
//! instance returns fmi2Error"), fmi2Fatal to `fatal`, fmi2Discard from
//! fmi2DoStep to `stepFailed`. Pointer arguments are checked where they are
//! turned into slices: a null array is an error unless its length is 0.
//!
//! # Safety
//! All functions here are `unsafe`: the pointers must be what the FMI 2.0
//! standard says they are (arrays of the given lengths, NUL-terminated strings,
//! a component returned by fmi2Instantiate of this FMU and not freed). Null
//! pointers and foreign components are detected; dangling ones cannot be, in
//! particular a second fmi2FreeInstance of the same component is undefined
//! behaviour (the magic is cleared on free, which catches many, not all, cases).

use std::any::TypeId;
use std::ffi::{CStr, c_char, c_void};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::fmustate::{self, Snapshot};
use crate::instance::{Fail, INSTANCE_MAGIC, Instance, Outcome};
use crate::logging::Logger;
use crate::model::Model;
use crate::state::{Api, Func, State};
use crate::types::*;

fn panic_message(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(no message)")
}

/// The instance behind a component, if it is one of this model's.
///
/// # Safety
/// `c` must be null or point to at least 24 readable bytes.
pub(crate) unsafe fn instance<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    let p = c.cast::<Instance<M>>();
    // SAFETY: the first fields are plain data at fixed offsets (repr(C)).
    let (magic, type_id) = unsafe {
        (
            std::ptr::addr_of!((*p).magic).read_unaligned(),
            std::ptr::addr_of!((*p).type_id).read_unaligned(),
        )
    };
    // SAFETY: magic and type id identify an instance this code created.
    (magic == INSTANCE_MAGIC && type_id == TypeId::of::<M>()).then(|| unsafe { &mut *p })
}

pub(crate) fn status_of(outcome: Outcome) -> fmi2Status {
    match outcome {
        Ok(s) => s,
        Err(Fail::Discard) => fmi2Status::fmi2Discard,
        Err(Fail::Error) => fmi2Status::fmi2Error,
    }
}

/// The one guard of every function that takes a component (of either API).
pub(crate) unsafe fn guard<M: Model>(
    c: fmi2Component,
    func: Func,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: per this module's contract.
        let Some(inst) = (unsafe { instance::<M>(c) }) else {
            // Nothing to log through: the master's logger lives in the instance.
            return fmi2Status::fmi2Error;
        };
        if inst.log.tracing() {
            inst.log.emit(
                fmi2Status::fmi2OK,
                "logFmiCalls",
                format_args!("{}({args})", func.name_in(inst.api)),
            );
        }
        let state = inst.run.state;
        let outcome = if func.allowed_states().contains(state) {
            body(inst)
        } else {
            let allowed: Vec<&str> = func.allowed_states().names_in(inst.api).collect();
            let why = match (func, state) {
                (_, State::Fatal) => " (the instance failed fatally; only fmi2FreeInstance is allowed)".to_string(),
                (Func::CancelStep, _) => {
                    " (fmi2DoStep is synchronous and never returns fmi2Pending, so there is no step to cancel)".to_string()
                }
                _ => format!(", allowed in: {}", if allowed.is_empty() { "none".into() } else { allowed.join(", ") }),
            };
            Err(inst.error(
                func,
                format_args!(
                    "illegal call sequence: called in state {}{why}",
                    state.name_in(inst.api)
                ),
            ))
        };
        match outcome {
            Err(Fail::Error) if inst.run.state != State::Fatal => inst.run.state = State::Error,
            _ => {}
        }
        status_of(outcome)
    }));
    result.unwrap_or_else(|payload| {
        // SAFETY: as above; the borrow inside the closure ended with the unwind.
        if let Some(inst) = unsafe { instance::<M>(c) } {
            inst.run.state = State::Fatal;
            let msg = panic_message(payload.as_ref());
            inst.log.emit(
                fmi2Status::fmi2Fatal,
                "logStatusFatal",
                format_args!(
                    "{}: internal error (panic: {msg}); the instance is unusable, only fmi2FreeInstance is allowed",
                    func.name_in(inst.api)
                ),
            );
        }
        fmi2Status::fmi2Fatal
    })
}

/// A C array as a slice: `n == 0` is an empty slice whatever the pointer
/// (masters pass NULL then), a null pointer with `n > 0` is an error.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller passes an array of n elements (FMI contract).
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: as in `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

pub(crate) fn null_arg<M: Model>(inst: &mut Instance<M>, func: Func, name: &str, n: usize) -> Fail {
    inst.error(
        func,
        format_args!("argument {name} is NULL, expected an array of {n} elements"),
    )
}

pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    // SAFETY: a non-null fmi2String is NUL-terminated (FMI contract).
    (!p.is_null())
        .then(|| unsafe { CStr::from_ptr(p) }.to_str().ok())
        .flatten()
}

/// fmuResourceLocation as masters send it: `file:///dir`, `file:////dir`,
/// `file:/dir`, `file://localhost/dir`, percent-encoded; other schemes give
/// `None` (the location is optional for these models).
pub fn parse_resource_location(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        if after.starts_with('/') {
            after.trim_start_matches('/') // file:///x and file:////x
        } else {
            let (host, p) = after.split_once('/').unwrap_or((after, ""));
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return None; // a remote host cannot be a local folder
            }
            p
        }
    } else {
        rest.strip_prefix('/')? // file:/x
    };
    let mut bytes = Vec::with_capacity(path.len() + 1);
    bytes.push(b'/');
    let raw = path.trim_start_matches('/').as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' {
            let hex = raw
                .get(i + 1..i + 3)
                .filter(|h| h.iter().all(u8::is_ascii_hexdigit))?;
            // Two ASCII hex digits: valid UTF-8 and a valid base-16 byte.
            bytes.push(u8::from_str_radix(std::str::from_utf8(hex).ok()?, 16).ok()?);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

/// fmi2Instantiate. Returns null (after logging why, if a logger was given)
/// for: no callback struct, a null instanceName or GUID, fmuType other than
/// fmi2CoSimulation, a GUID other than this model's, an invalid variable table.
/// A null `logger` is accepted (the instance then cannot report anything);
/// `allocateMemory`/`freeMemory` are never used (Rust's allocator serves all
/// memory; the XML says canNotUseMemoryManagementFunctions="true").
///
/// # Safety
/// Pointers as in the FMI 2.0 standard.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the master's callback struct.
        let cb = unsafe { *functions };
        let info = M::info();
        // SAFETY: NUL-terminated strings or null.
        let name = unsafe { c_str(instance_name) };
        let mut log = Logger::new(
            crate::logging::Callback::Fmi2(cb.logger),
            cb.componentEnvironment,
            name.unwrap_or("?"),
            info,
            logging_on != 0,
        );
        if name.is_none() {
            log.error(format_args!(
                "fmi2Instantiate: instanceName is NULL or not UTF-8, expected a name"
            ));
            return std::ptr::null_mut();
        }
        if fmu_type != fmi2CoSimulation {
            let what = if fmu_type == fmi2ModelExchange {
                "fmi2ModelExchange"
            } else {
                "an unknown fmi2Type"
            };
            log.error(format_args!(
                "fmi2Instantiate: `{}` is a Co-Simulation FMU only: expected fmuType fmi2CoSimulation (1), got {fmu_type} ({what})",
                info.model_identifier
            ));
            return std::ptr::null_mut();
        }
        if let Err(e) = crate::validate::validate(info) {
            log.error(format_args!(
                "fmi2Instantiate: the model's variable table is invalid: {e}"
            ));
            return std::ptr::null_mut();
        }
        let guid = match crate::guid::guid(info) {
            Ok(g) => g,
            Err(e) => {
                log.error(format_args!(
                    "fmi2Instantiate: cannot compute the GUID: {e}"
                ));
                return std::ptr::null_mut();
            }
        };
        // SAFETY: NUL-terminated string or null.
        match unsafe { c_str(fmu_guid) } {
            Some(g) if g == guid => {}
            other => {
                log.error(format_args!(
                    "fmi2Instantiate: GUID mismatch: this binary of `{}` has GUID {guid}, the master passed {}; \
                     the modelDescription.xml does not belong to this binary",
                    info.model_identifier,
                    other.unwrap_or("NULL")
                ));
                return std::ptr::null_mut();
            }
        }
        // The models read no resources, so the location is only checked: a
        // master that sends an unusable one is told, and instantiation goes on.
        // SAFETY: NUL-terminated string or null.
        if let Some(uri) = unsafe { c_str(fmu_resource_location) }
            && parse_resource_location(uri).is_none()
        {
            log.emit(
                fmi2Status::fmi2Warning,
                "logStatusWarning",
                format_args!(
                    "fmi2Instantiate: fmuResourceLocation `{uri}` is not a local file URI; ignored"
                ),
            );
        }
        let inst = Box::new(Instance::<M>::new(log, guid, Api::Fmi2, None));
        Box::into_raw(inst).cast::<c_void>()
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance: frees the instance in any state, also without
/// fmi2Terminate. Null is ignored.
///
/// # Safety
/// `c` must not be used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: per the module contract.
        if let Some(inst) = unsafe { instance::<M>(c) } {
            if inst.log.tracing() {
                inst.log.emit(
                    fmi2Status::fmi2OK,
                    "logFmiCalls",
                    format_args!("fmi2FreeInstance()"),
                );
            }
            inst.magic = 0; // best effort against a second free
            // SAFETY: created by Box::into_raw in `instantiate`.
            drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
        }
    }));
}

/// # Safety
/// See the module docs.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: Func = Func::SetDebugLogging;
    unsafe {
        guard::<M>(
            c,
            F,
            format_args!("loggingOn={logging_on}, nCategories={n_categories}"),
            |inst| {
                let Some(cats) = slice(categories, n_categories) else {
                    return Err(null_arg(inst, F, "categories", n_categories));
                };
                let mut indices = Vec::with_capacity(cats.len());
                for (i, &p) in cats.iter().enumerate() {
                    let Some(name) = c_str(p) else {
                        return Err(inst.error(
                            F,
                            format_args!("categories[{i}] is NULL, expected a category name"),
                        ));
                    };
                    match inst.log.category_index(name) {
                        Some(k) => indices.push(k),
                        None => {
                            let known = inst.log.category_names().join(", ");
                            return Err(inst.error(
                                F,
                                format_args!(
                                    "unknown log category `{name}`; the categories are: {known}"
                                ),
                            ));
                        }
                    }
                }
                inst.log.set_enabled(logging_on != 0, &indices);
                Ok(fmi2Status::fmi2OK)
            },
        )
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // The tolerance is accepted and ignored: the models integrate with their
    // own fixed internal step, not an error-controlled solver.
    unsafe {
        guard::<M>(
            c,
            Func::SetupExperiment,
            format_args!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            ),
            |inst| inst.setup_experiment(start_time, stop_time_defined != 0, stop_time),
        )
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, Func::EnterInitializationMode, format_args!(""), |i| {
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, Func::ExitInitializationMode, format_args!(""), |i| {
            i.exit_initialization_mode()
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { guard::<M>(c, Func::Terminate, format_args!(""), |i| i.terminate()) }
}

/// # Safety
/// See the module docs.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { guard::<M>(c, Func::Reset, format_args!(""), |i| i.reset()) }
}

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $t:ty, $method:ident) => {
        $(#[$doc])*
        /// # Safety
        /// See the module docs.
        pub unsafe fn $name<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $t) -> fmi2Status {
            const F: Func = $func;
            unsafe {
                guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
                    let Some(vr) = slice(vr, nvr) else { return Err(null_arg(inst, F, "vr", nvr)) };
                    let Some(value) = slice_mut(value, nvr) else { return Err(null_arg(inst, F, "value", nvr)) };
                    inst.$method(vr, value)
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $func:expr, $t:ty, $method:ident) => {
        /// # Safety
        /// See the module docs.
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            const F: Func = $func;
            unsafe {
                guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
                    let Some(vr) = slice(vr, nvr) else {
                        return Err(null_arg(inst, F, "vr", nvr));
                    };
                    let Some(value) = slice(value, nvr) else {
                        return Err(null_arg(inst, F, "value", nvr));
                    };
                    inst.$method(vr, value)
                })
            }
        }
    };
}

getter!(get_real, Func::GetReal, fmi2Real, get_real);
getter!(get_integer, Func::GetInteger, fmi2Integer, get_integer);
getter!(get_boolean, Func::GetBoolean, fmi2Boolean, get_boolean);
setter!(set_real, Func::SetReal, fmi2Real, set_real);
setter!(set_integer, Func::SetInteger, fmi2Integer, set_integer);
setter!(set_boolean, Func::SetBoolean, fmi2Boolean, set_boolean);

/// fmi2GetString: the models have no String variables, so only `nvr = 0` succeeds.
///
/// # Safety
/// See the module docs.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: Func = Func::GetString;
    unsafe {
        guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
            let Some(vr) = slice(vr, nvr) else {
                return Err(null_arg(inst, F, "vr", nvr));
            };
            if slice_mut(value, nvr).is_none() {
                return Err(null_arg(inst, F, "value", nvr));
            }
            inst.string_vr(F, vr)
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: Func = Func::SetString;
    unsafe {
        guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
            let Some(vr) = slice(vr, nvr) else {
                return Err(null_arg(inst, F, "vr", nvr));
            };
            if slice(value, nvr).is_none() {
                return Err(null_arg(inst, F, "value", nvr));
            }
            inst.string_vr(F, vr)
        })
    }
}

pub(crate) fn require_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    func: Func,
    serialize: bool,
) -> Result<(), Fail> {
    let caps = &inst.info.capabilities;
    if !caps.can_get_and_set_fmu_state {
        return Err(inst.error(
            func,
            format_args!("not supported: the model declares canGetAndSetFMUstate=\"false\""),
        ));
    }
    if serialize && !caps.can_serialize_fmu_state {
        return Err(inst.error(
            func,
            format_args!("not supported: the model declares canSerializeFMUstate=\"false\""),
        ));
    }
    Ok(())
}

/// fmi2GetFMUstate: a new snapshot, or the one `*state` points to overwritten.
///
/// # Safety
/// See the module docs; `*state` must be null or a state of this FMU.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: Func = Func::GetFMUstate;
    unsafe {
        guard::<M>(c, F, format_args!(""), |inst| {
            require_fmu_state(inst, F, false)?;
            if state.is_null() {
                return Err(inst.error(
                    F,
                    format_args!(
                        "argument FMUstate is NULL, expected a pointer to an fmi2FMUstate"
                    ),
                ));
            }
            if (*state).is_null() {
                *state = Box::into_raw(Snapshot::new(&inst.run)).cast();
            } else {
                match Snapshot::<M>::from_ptr(*state) {
                    Ok(s) => s.store(&inst.run),
                    Err(e) => {
                        return Err(inst.error(
                            F,
                            format_args!("*FMUstate is not NULL and cannot be reused: {e}"),
                        ));
                    }
                }
            }
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: Func = Func::SetFMUstate;
    unsafe {
        guard::<M>(c, F, format_args!(""), |inst| {
            require_fmu_state(inst, F, false)?;
            match Snapshot::<M>::from_ptr(state) {
                Ok(s) => {
                    inst.run.clone_from(&s.run);
                    Ok(fmi2Status::fmi2OK)
                }
                Err(e) => Err(inst.error(F, format_args!("{e}"))),
            }
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: Func = Func::FreeFMUstate;
    unsafe {
        guard::<M>(c, F, format_args!(""), |inst| {
            require_fmu_state(inst, F, false)?;
            if state.is_null() {
                return Err(inst.error(
                    F,
                    format_args!(
                        "argument FMUstate is NULL, expected a pointer to an fmi2FMUstate"
                    ),
                ));
            }
            if (*state).is_null() {
                return Ok(fmi2Status::fmi2OK);
            }
            match Snapshot::<M>::from_ptr(*state) {
                Ok(s) => {
                    s.magic = 0;
                    drop(Box::from_raw((*state).cast::<Snapshot<M>>()));
                    *state = std::ptr::null_mut();
                    Ok(fmi2Status::fmi2OK)
                }
                Err(e) => Err(inst.error(F, format_args!("{e}"))),
            }
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: Func = Func::SerializedFMUstateSize;
    unsafe {
        guard::<M>(c, F, format_args!(""), |inst| {
            require_fmu_state(inst, F, true)?;
            if size.is_null() {
                return Err(inst.error(F, format_args!("argument size is NULL")));
            }
            match Snapshot::<M>::from_ptr(state) {
                Ok(s) => {
                    *size = fmustate::serialize(&s.run, &inst.guid).len();
                    Ok(fmi2Status::fmi2OK)
                }
                Err(e) => Err(inst.error(F, format_args!("{e}"))),
            }
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: Func = Func::SerializeFMUstate;
    unsafe {
        guard::<M>(c, F, format_args!("size={size}"), |inst| {
            require_fmu_state(inst, F, true)?;
            let bytes = match Snapshot::<M>::from_ptr(state) {
                Ok(s) => fmustate::serialize(&s.run, &inst.guid),
                Err(e) => return Err(inst.error(F, format_args!("{e}"))),
            };
            if size != bytes.len() {
                return Err(inst.error(
                    F,
                    format_args!(
                        "size must be fmi2SerializedFMUstateSize's {}, got {size}",
                        bytes.len()
                    ),
                ));
            }
            let Some(out) = slice_mut(serialized.cast::<u8>(), size) else {
                return Err(null_arg(inst, F, "serializedState", size));
            };
            out.copy_from_slice(&bytes);
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: Func = Func::DeSerializeFMUstate;
    unsafe {
        guard::<M>(c, F, format_args!("size={size}"), |inst| {
            require_fmu_state(inst, F, true)?;
            if state.is_null() {
                return Err(inst.error(
                    F,
                    format_args!(
                        "argument FMUstate is NULL, expected a pointer to an fmi2FMUstate"
                    ),
                ));
            }
            let Some(bytes) = slice(serialized.cast::<u8>(), size) else {
                return Err(null_arg(inst, F, "serializedState", size));
            };
            let run = match fmustate::deserialize::<M>(bytes, &inst.guid, &inst.start_values) {
                Ok(r) => r,
                Err(e) => return Err(inst.error(F, format_args!("rejected: {e}"))),
            };
            if (*state).is_null() {
                *state = Box::into_raw(Snapshot::new(&run)).cast();
            } else {
                match Snapshot::<M>::from_ptr(*state) {
                    Ok(s) => s.run = run,
                    Err(e) => {
                        return Err(inst.error(
                            F,
                            format_args!("*FMUstate is not NULL and cannot be reused: {e}"),
                        ));
                    }
                }
            }
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// Not supported (providesDirectionalDerivative="false").
///
/// # Safety
/// See the module docs.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    n_unknown: usize,
    _known: *const fmi2ValueReference,
    n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: Func = Func::GetDirectionalDerivative;
    unsafe {
        guard::<M>(
            c,
            F,
            format_args!("nUnknown={n_unknown}, nKnown={n_known}"),
            |inst| {
                Err(inst.error(
                    F,
                    format_args!(
                        "not supported: the FMU declares providesDirectionalDerivative=\"false\""
                    ),
                ))
            },
        )
    }
}

/// Not supported (canInterpolateInputs="false").
///
/// # Safety
/// See the module docs.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    const F: Func = Func::SetRealInputDerivatives;
    unsafe {
        guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
            Err(inst.error(
                F,
                format_args!("not supported: the FMU declares canInterpolateInputs=\"false\""),
            ))
        })
    }
}

/// Not supported (maxOutputDerivativeOrder="0").
///
/// # Safety
/// See the module docs.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const F: Func = Func::GetRealOutputDerivatives;
    unsafe {
        guard::<M>(c, F, format_args!("nvr={nvr}"), |inst| {
            Err(inst.error(
                F,
                format_args!("not supported: the FMU declares maxOutputDerivativeOrder=\"0\""),
            ))
        })
    }
}

/// fmi2DoStep. `noSetFMUStatePriorToCurrentPoint` is ignored: keeping the
/// ability to go back costs nothing here.
///
/// # Safety
/// See the module docs.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard::<M>(
            c,
            Func::DoStep,
            format_args!(
                "currentCommunicationPoint={current_communication_point:?}, communicationStepSize={communication_step_size:?}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
            ),
            |inst| inst.do_step(current_communication_point, communication_step_size),
        )
    }
}

/// Always an error: the call-order table allows it only in stepInProgress,
/// which a synchronous doStep never enters; the guard's message says so.
///
/// # Safety
/// See the module docs.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, Func::CancelStep, format_args!(""), |_| {
            unreachable!("never allowed")
        })
    }
}

fn kind_name(s: fmi2StatusKind) -> &'static str {
    match s {
        x if x == fmi2DoStepStatus => "fmi2DoStepStatus",
        x if x == fmi2PendingStatus => "fmi2PendingStatus",
        x if x == fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        x if x == fmi2Terminated => "fmi2Terminated",
        _ => "an unknown fmi2StatusKind",
    }
}

/// A status kind this FMU cannot report. FMI 2.0 (section 4.2.3): a status
/// that is not available is answered with fmi2Discard, which leaves the
/// instance usable (an Error would move it to the error state).
fn wrong_kind<M: Model>(
    inst: &mut Instance<M>,
    func: Func,
    s: fmi2StatusKind,
    expected: &str,
) -> Fail {
    inst.fail(
        func,
        Fail::Discard,
        format_args!(
            "status kind {s} ({}) is not available here; {expected}",
            kind_name(s)
        ),
    )
}

const NOT_PENDING: &str = "fmi2DoStepStatus and fmi2PendingStatus only exist while a step is pending, and fmi2DoStep is synchronous";

/// # Safety
/// See the module docs.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: Func = Func::GetStatus;
    unsafe {
        guard::<M>(c, F, format_args!("s={s}"), |inst| {
            if value.is_null() {
                return Err(inst.error(F, format_args!("argument value is NULL")));
            }
            Err(wrong_kind(inst, F, s, NOT_PENDING))
        })
    }
}

/// fmi2LastSuccessfulTime: the end of the last successful step (the start of
/// the discarded one after fmi2Discard).
///
/// # Safety
/// See the module docs.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: Func = Func::GetRealStatus;
    unsafe {
        guard::<M>(c, F, format_args!("s={s}"), |inst| {
            if value.is_null() {
                return Err(inst.error(F, format_args!("argument value is NULL")));
            }
            if s != fmi2LastSuccessfulTime {
                return Err(wrong_kind(
                    inst,
                    F,
                    s,
                    "the Real status kind is fmi2LastSuccessfulTime (2)",
                ));
            }
            *value = inst.run.last_successful_time;
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: Func = Func::GetIntegerStatus;
    unsafe {
        guard::<M>(c, F, format_args!("s={s}"), |inst| {
            if value.is_null() {
                return Err(inst.error(F, format_args!("argument value is NULL")));
            }
            Err(wrong_kind(
                inst,
                F,
                s,
                "FMI 2.0 defines no Integer status kind",
            ))
        })
    }
}

/// fmi2Terminated: always false, the models never ask to stop the simulation.
///
/// # Safety
/// See the module docs.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: Func = Func::GetBooleanStatus;
    unsafe {
        guard::<M>(c, F, format_args!("s={s}"), |inst| {
            if value.is_null() {
                return Err(inst.error(F, format_args!("argument value is NULL")));
            }
            if s != fmi2Terminated {
                return Err(wrong_kind(
                    inst,
                    F,
                    s,
                    "the Boolean status kind is fmi2Terminated (3)",
                ));
            }
            *value = fmi2False;
            Ok(fmi2Status::fmi2OK)
        })
    }
}

/// # Safety
/// See the module docs.
pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: Func = Func::GetStringStatus;
    unsafe {
        guard::<M>(c, F, format_args!("s={s}"), |inst| {
            if value.is_null() {
                return Err(inst.error(F, format_args!("argument value is NULL")));
            }
            Err(wrong_kind(inst, F, s, NOT_PENDING))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::parse_resource_location;
    use std::path::PathBuf;

    #[test]
    fn resource_locations_in_the_forms_masters_send() {
        let p = |s: &str| parse_resource_location(s);
        let expect = Some(PathBuf::from("/tmp/fmu dir/resources"));
        assert_eq!(p("file:///tmp/fmu%20dir/resources"), expect);
        assert_eq!(p("file:////tmp/fmu%20dir/resources"), expect);
        assert_eq!(p("file:/tmp/fmu%20dir/resources"), expect);
        assert_eq!(p("file://localhost/tmp/fmu%20dir/resources"), expect);
        assert_eq!(p("file:///tmp/r/"), Some(PathBuf::from("/tmp/r/")));
        assert_eq!(p("http://example.org/x"), None);
        assert_eq!(p("file://otherhost/x"), None);
        assert_eq!(p("file:///bad%2"), None);
        assert_eq!(p("file:///bad%zz"), None);
        assert_eq!(p("/tmp/x"), None);
    }
}
