// The FMI 2.0 Co-Simulation entry points of an FMU crate.
//
// This file is not a module of fmi2-export: each FMU crate includes it at its
// root after naming its model,
//
//     pub type FmuModel = model::PlantModel;
//     include!("../../fmi2-export/src/exports.rs");
//
// so that the exported symbols are compiled into that crate's cdylib, and so
// that cbindgen (`cargo xtask generate`) reads exactly this source to write
// packaging/include/aiauv_fmi2.h. Each function has the C signature of
// fmi2Functions.h (parameter names included) and makes one call into
// `fmi2_export::api`, where the checks, the state machine and catch_unwind live.

use ::fmi2_export::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer,
    fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

// ---- Common functions (FMI 2.0.4 section 2.1) ----

/// `fmi2GetTypesPlatform` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
    ::fmi2_export::api::get_types_platform()
}

/// `fmi2GetVersion` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> fmi2String {
    ::fmi2_export::api::get_version()
}

/// `fmi2SetDebugLogging` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::set_debug_logging::<FmuModel>(c, loggingOn, nCategories, categories)
    }
}

/// `fmi2Instantiate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    unsafe {
        ::fmi2_export::api::instantiate::<FmuModel>(
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            visible,
            loggingOn,
        )
    }
}

/// `fmi2FreeInstance` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    unsafe { ::fmi2_export::api::free_instance::<FmuModel>(c) }
}

/// `fmi2SetupExperiment` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::setup_experiment::<FmuModel>(
            c,
            toleranceDefined,
            tolerance,
            startTime,
            stopTimeDefined,
            stopTime,
        )
    }
}

/// `fmi2EnterInitializationMode` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { ::fmi2_export::api::enter_initialization_mode::<FmuModel>(c) }
}

/// `fmi2ExitInitializationMode` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { ::fmi2_export::api::exit_initialization_mode::<FmuModel>(c) }
}

/// `fmi2Terminate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { ::fmi2_export::api::terminate::<FmuModel>(c) }
}

/// `fmi2Reset` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { ::fmi2_export::api::reset::<FmuModel>(c) }
}

/// `fmi2GetReal` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_real::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2GetInteger` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_integer::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2GetBoolean` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_boolean::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2GetString` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_string::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2SetReal` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_real::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2SetInteger` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_integer::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2SetBoolean` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_boolean::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2SetString` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_string::<FmuModel>(c, vr, nvr, value) }
}

/// `fmi2GetFMUstate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_fmu_state::<FmuModel>(c, FMUstate) }
}

/// `fmi2SetFMUstate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_fmu_state::<FmuModel>(c, FMUstate) }
}

/// `fmi2FreeFMUstate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::free_fmu_state::<FmuModel>(c, FMUstate) }
}

/// `fmi2SerializedFMUstateSize` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::serialized_fmu_state_size::<FmuModel>(c, FMUstate, size) }
}

/// `fmi2SerializeFMUstate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::serialize_fmu_state::<FmuModel>(c, FMUstate, serializedState, size)
    }
}

/// `fmi2DeSerializeFMUstate` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::deserialize_fmu_state::<FmuModel>(c, serializedState, size, FMUstate)
    }
}

/// `fmi2GetDirectionalDerivative` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::get_directional_derivative::<FmuModel>(
            c,
            vUnknown_ref,
            nUnknown,
            vKnown_ref,
            nKnown,
            dvKnown,
            dvUnknown,
        )
    }
}

// ---- Co-Simulation functions (FMI 2.0.4 section 4.2) ----

/// `fmi2SetRealInputDerivatives` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::set_real_input_derivatives::<FmuModel>(c, vr, nvr, order, value) }
}

/// `fmi2GetRealOutputDerivatives` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_real_output_derivatives::<FmuModel>(c, vr, nvr, order, value) }
}

/// `fmi2DoStep` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        ::fmi2_export::api::do_step::<FmuModel>(
            c,
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint,
        )
    }
}

/// `fmi2CancelStep` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe { ::fmi2_export::api::cancel_step::<FmuModel>(c) }
}

/// `fmi2GetStatus` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_status::<FmuModel>(c, s, value) }
}

/// `fmi2GetRealStatus` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_real_status::<FmuModel>(c, s, value) }
}

/// `fmi2GetIntegerStatus` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_integer_status::<FmuModel>(c, s, value) }
}

/// `fmi2GetBooleanStatus` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_boolean_status::<FmuModel>(c, s, value) }
}

/// `fmi2GetStringStatus` of FMI 2.0 (see `fmi2_export::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { ::fmi2_export::api::get_string_status::<FmuModel>(c, s, value) }
}
