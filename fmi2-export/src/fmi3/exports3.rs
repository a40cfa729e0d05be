// The FMI 3.0 Co-Simulation entry points of an FMU crate: all 75 functions
// of fmi3Functions.h.
//
// Like `exports.rs` (FMI 2.0), this file is not a module of fmi2-export: the
// FMI 3.0 cdylib crate of each FMU includes it at its root after naming its
// model,
//
//     pub type FmuModel = aiauv_plant_model::PlantModel;
//     include!("../../../fmi2-export/src/fmi3/exports3.rs");
//
// and cbindgen (`cargo xtask generate`) reads exactly this source to write
// packaging/include/aiauv_fmi3.h. Each function has the C signature of
// fmi3Functions.h and makes one call into `fmi2_export::fmi3::api`, where the
// checks live (over the core shared with FMI 2.0: state machine, guard,
// catch_unwind, FMU state, logging).

use ::fmi2_export::fmi3::api as fmi3_api;
use ::fmi2_export::fmi3::types::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Clock, fmi3ClockUpdateCallback, fmi3DependencyKind,
    fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment, fmi3Int16,
    fmi3Int32, fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback, fmi3IntervalQualifier,
    fmi3LockPreemptionCallback, fmi3LogMessageCallback, fmi3Status, fmi3String, fmi3UInt16,
    fmi3UInt32, fmi3UInt64, fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
};

/// `fmi3GetVersion` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments, clippy::missing_safety_doc)]
pub unsafe extern "C" fn fmi3GetVersion(
    
) -> *const ::std::ffi::c_char {
    fmi3_api::get_version()
}

/// `fmi3SetDebugLogging` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String
) -> fmi3Status {
    unsafe { fmi3_api::set_debug_logging::<FmuModel>(instance, loggingOn, nCategories, categories) }
}

/// `fmi3InstantiateModelExchange` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback
) -> fmi3Instance {
    unsafe { fmi3_api::instantiate_unsupported::<FmuModel>("fmi3InstantiateModelExchange", instanceName, instanceEnvironment, logMessage) }
}

/// `fmi3InstantiateCoSimulation` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback
) -> fmi3Instance {
    unsafe { fmi3_api::instantiate_co_simulation::<FmuModel>(instanceName, instantiationToken, resourcePath, visible, loggingOn, eventModeUsed, earlyReturnAllowed, requiredIntermediateVariables, nRequiredIntermediateVariables, instanceEnvironment, logMessage, intermediateUpdate) }
}

/// `fmi3InstantiateScheduledExecution` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback
) -> fmi3Instance {
    unsafe { fmi3_api::instantiate_unsupported::<FmuModel>("fmi3InstantiateScheduledExecution", instanceName, instanceEnvironment, logMessage) }
}

/// `fmi3FreeInstance` of FMI 3.0 (see `fmi2_export::api::free_instance`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    unsafe { ::fmi2_export::api::free_instance::<FmuModel>(instance) }
}

/// `fmi3EnterInitializationMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::enter_initialization_mode::<FmuModel>(instance, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime) }
}

/// `fmi3ExitInitializationMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { ::fmi2_export::api::exit_initialization_mode::<FmuModel>(instance).into() }
}

/// `fmi3Terminate` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3Terminate(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { ::fmi2_export::api::terminate::<FmuModel>(instance).into() }
}

/// `fmi3Reset` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3Reset(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { ::fmi2_export::api::reset::<FmuModel>(instance).into() }
}

/// `fmi3EnterEventMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EnterEventMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3EnterEventMode", fmi3_api::NO_EVENT_MODE) }
}

/// `fmi3GetFloat32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetFloat32", "Float32", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetFloat64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::get_float64::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3GetInt8` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetInt8", "Int8", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetUInt8` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetUInt8", "UInt8", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetInt16` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetInt16", "Int16", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetUInt16` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetUInt16", "UInt16", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetInt32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::get_int32::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3GetUInt32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetUInt32", "UInt32", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetInt64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetInt64", "Int64", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetUInt64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetUInt64", "UInt64", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetBoolean` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::get_boolean::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3GetString` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetString", "String", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetBinary` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetBinary", "Binary", false, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3GetClock` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3GetClock", "Clock", false, valueReferences, nValueReferences, values.cast(), 0) }
}

/// `fmi3SetFloat32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetFloat32", "Float32", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetFloat64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::set_float64::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3SetInt8` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetInt8", "Int8", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetUInt8` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetUInt8", "UInt8", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetInt16` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetInt16", "Int16", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetUInt16` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetUInt16", "UInt16", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetInt32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::set_int32::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3SetUInt32` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetUInt32", "UInt32", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetInt64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetInt64", "Int64", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetUInt64` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetUInt64", "UInt64", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetBoolean` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::set_boolean::<FmuModel>(instance, valueReferences, nValueReferences, values, nValues) }
}

/// `fmi3SetString` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetString", "String", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetBinary` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetBinary", "Binary", true, valueReferences, nValueReferences, values.cast(), nValues) }
}

/// `fmi3SetClock` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock
) -> fmi3Status {
    unsafe { fmi3_api::no_such_type::<FmuModel>(instance, "fmi3SetClock", "Clock", true, valueReferences, nValueReferences, values.cast(), 0) }
}

/// `fmi3GetNumberOfVariableDependencies` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetNumberOfVariableDependencies", "the FMU lists no dependencies (ModelStructure without dependencies means: depends on all)") }
}

/// `fmi3GetVariableDependencies` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetVariableDependencies", "the FMU lists no dependencies (ModelStructure without dependencies means: depends on all)") }
}

/// `fmi3GetFMUState` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState
) -> fmi3Status {
    unsafe { ::fmi2_export::api::get_fmu_state::<FmuModel>(instance, FMUState).into() }
}

/// `fmi3SetFMUState` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState
) -> fmi3Status {
    unsafe { ::fmi2_export::api::set_fmu_state::<FmuModel>(instance, FMUState).into() }
}

/// `fmi3FreeFMUState` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState
) -> fmi3Status {
    unsafe { ::fmi2_export::api::free_fmu_state::<FmuModel>(instance, FMUState).into() }
}

/// `fmi3SerializedFMUStateSize` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize
) -> fmi3Status {
    unsafe { ::fmi2_export::api::serialized_fmu_state_size::<FmuModel>(instance, FMUState, size).into() }
}

/// `fmi3SerializeFMUState` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize
) -> fmi3Status {
    unsafe { ::fmi2_export::api::serialize_fmu_state::<FmuModel>(instance, FMUState, serializedState.cast(), size).into() }
}

/// `fmi3DeserializeFMUState` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState
) -> fmi3Status {
    unsafe { ::fmi2_export::api::deserialize_fmu_state::<FmuModel>(instance, serializedState.cast(), size, FMUState).into() }
}

/// `fmi3GetDirectionalDerivative` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetDirectionalDerivative", "the FMU declares providesDirectionalDerivatives=\"false\"") }
}

/// `fmi3GetAdjointDerivative` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetAdjointDerivative", "the FMU declares providesAdjointDerivatives=\"false\"") }
}

/// `fmi3EnterConfigurationMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3EnterConfigurationMode", "the FMU has no structural parameters, so there is no Configuration Mode") }
}

/// `fmi3ExitConfigurationMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3ExitConfigurationMode", "the FMU has no structural parameters, so there is no Configuration Mode") }
}

/// `fmi3GetIntervalDecimal` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetIntervalDecimal", fmi3_api::NO_CLOCKS) }
}

/// `fmi3GetIntervalFraction` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetIntervalFraction", fmi3_api::NO_CLOCKS) }
}

/// `fmi3GetShiftDecimal` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetShiftDecimal", fmi3_api::NO_CLOCKS) }
}

/// `fmi3GetShiftFraction` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetShiftFraction", fmi3_api::NO_CLOCKS) }
}

/// `fmi3SetIntervalDecimal` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetIntervalDecimal", fmi3_api::NO_CLOCKS) }
}

/// `fmi3SetIntervalFraction` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetIntervalFraction", fmi3_api::NO_CLOCKS) }
}

/// `fmi3SetShiftDecimal` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetShiftDecimal", fmi3_api::NO_CLOCKS) }
}

/// `fmi3SetShiftFraction` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetShiftFraction", fmi3_api::NO_CLOCKS) }
}

/// `fmi3EvaluateDiscreteStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3EvaluateDiscreteStates", fmi3_api::NO_CLOCKS) }
}

/// `fmi3UpdateDiscreteStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3UpdateDiscreteStates", fmi3_api::NO_EVENT_MODE) }
}

/// `fmi3EnterContinuousTimeMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3EnterContinuousTimeMode", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3CompletedIntegratorStep` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3CompletedIntegratorStep", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3SetTime` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetTime(
    instance: fmi3Instance,
    time: fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetTime", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3SetContinuousStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3SetContinuousStates", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetContinuousStateDerivatives` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetContinuousStateDerivatives", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetEventIndicators` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetEventIndicators", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetContinuousStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetContinuousStates", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetNominalsOfContinuousStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetNominalsOfContinuousStates", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetNumberOfEventIndicators` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetNumberOfEventIndicators", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3GetNumberOfContinuousStates` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetNumberOfContinuousStates", fmi3_api::NO_MODEL_EXCHANGE) }
}

/// `fmi3EnterStepMode` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3EnterStepMode(
    instance: fmi3Instance
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3EnterStepMode", fmi3_api::NO_EVENT_MODE) }
}

/// `fmi3GetOutputDerivatives` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3GetOutputDerivatives", "the FMU declares maxOutputDerivativeOrder=\"0\"") }
}

/// `fmi3DoStep` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::do_step::<FmuModel>(instance, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint, eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime) }
}

/// `fmi3ActivateModelPartition` of FMI 3.0 (see `fmi2_export::fmi3::api`).
///
/// # Safety
/// The pointer arguments must follow the FMI 3.0 calling contract.
#[unsafe(no_mangle)]
#[allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64
) -> fmi3Status {
    unsafe { fmi3_api::unsupported::<FmuModel>(instance, "fmi3ActivateModelPartition", fmi3_api::NO_CLOCKS) }
}
