//! The FMI 2.0 C API as a master sees it: the platform types, the status and
//! enum constants, one function-pointer type per exported function (the
//! signatures of fmi2FunctionTypes.h), and [`Api`], the table of all 34
//! functions resolved from one shared library.
//!
//! Statuses are read as plain `c_int`, not as a Rust enum: an FMU that returns
//! a value outside fmi2OK..fmi2Pending must be reported, and reading such a
//! value into a Rust enum would be undefined behaviour.

use std::ffi::{c_char, c_int, c_uint, c_void};
use std::path::Path;

pub type Component = *mut c_void;
pub type ComponentEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = c_uint;
pub type Real = f64;
pub type Integer = c_int;
pub type Boolean = c_int;
pub type Byte = c_char;
pub type FmiString = *const c_char;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const PENDING: Status = 5;

pub const TRUE: Boolean = 1;
pub const FALSE: Boolean = 0;

/// fmi2Type.
pub const MODEL_EXCHANGE: c_int = 0;
pub const CO_SIMULATION: c_int = 1;

/// fmi2StatusKind.
pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

pub fn status_name(s: Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        PENDING => "fmi2Pending",
        _ => "(not an fmi2Status)",
    }
}

/// The variadic logger as FMI declares it.
pub type CallbackLogger = Option<
    unsafe extern "C" fn(ComponentEnvironment, FmiString, Status, FmiString, FmiString, ...),
>;
pub type CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type StepFinished = Option<unsafe extern "C" fn(ComponentEnvironment, Status)>;

#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: CallbackLogger,
    pub allocate_memory: CallbackAllocateMemory,
    pub free_memory: CallbackFreeMemory,
    pub step_finished: StepFinished,
    pub component_environment: ComponentEnvironment,
}

pub type GetTypesPlatform = unsafe extern "C" fn() -> FmiString;
pub type GetVersion = unsafe extern "C" fn() -> FmiString;
pub type SetDebugLogging =
    unsafe extern "C" fn(Component, Boolean, usize, *const FmiString) -> Status;
pub type Instantiate = unsafe extern "C" fn(
    FmiString,
    c_int,
    FmiString,
    FmiString,
    *const CallbackFunctions,
    Boolean,
    Boolean,
) -> Component;
pub type FreeInstance = unsafe extern "C" fn(Component);
pub type SetupExperiment =
    unsafe extern "C" fn(Component, Boolean, Real, Real, Boolean, Real) -> Status;
pub type NoArg = unsafe extern "C" fn(Component) -> Status;
pub type GetReal =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Real) -> Status;
pub type GetInteger =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Integer) -> Status;
pub type GetString =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiString) -> Status;
pub type SetReal =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Real) -> Status;
pub type SetInteger =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer) -> Status;
pub type SetString =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiString) -> Status;
pub type GetFmuState = unsafe extern "C" fn(Component, *mut FmuState) -> Status;
pub type SetFmuState = unsafe extern "C" fn(Component, FmuState) -> Status;
pub type SerializedFmuStateSize = unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status;
pub type SerializeFmuState = unsafe extern "C" fn(Component, FmuState, *mut Byte, usize) -> Status;
pub type DeSerializeFmuState =
    unsafe extern "C" fn(Component, *const Byte, usize, *mut FmuState) -> Status;
pub type GetDirectionalDerivative = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const ValueReference,
    usize,
    *const Real,
    *mut Real,
) -> Status;
pub type SetRealInputDerivatives = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const Integer,
    *const Real,
) -> Status;
pub type GetRealOutputDerivatives = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const Integer,
    *mut Real,
) -> Status;
pub type DoStep = unsafe extern "C" fn(Component, Real, Real, Boolean) -> Status;
pub type GetStatus = unsafe extern "C" fn(Component, c_int, *mut Status) -> Status;
pub type GetRealStatus = unsafe extern "C" fn(Component, c_int, *mut Real) -> Status;
pub type GetIntegerStatus = unsafe extern "C" fn(Component, c_int, *mut Integer) -> Status;
pub type GetStringStatus = unsafe extern "C" fn(Component, c_int, *mut FmiString) -> Status;

/// The names of every function of a complete FMI 2.0 Co-Simulation FMU, in the
/// order of [`Api`] (FMI 2.0.4 sections 2.1 and 4.2). Transcribed from the
/// standard here, not taken from fmi2-export's list: the suite is the
/// independent oracle of the layer it tests.
pub const FUNCTION_NAMES: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Every function of one loaded FMU binary.
#[derive(Clone, Copy)]
pub struct Api {
    pub get_types_platform: GetTypesPlatform,
    pub get_version: GetVersion,
    pub set_debug_logging: SetDebugLogging,
    pub instantiate: Instantiate,
    pub free_instance: FreeInstance,
    pub setup_experiment: SetupExperiment,
    pub enter_initialization_mode: NoArg,
    pub exit_initialization_mode: NoArg,
    pub terminate: NoArg,
    pub reset: NoArg,
    pub get_real: GetReal,
    pub get_integer: GetInteger,
    pub get_boolean: GetInteger,
    pub get_string: GetString,
    pub set_real: SetReal,
    pub set_integer: SetInteger,
    pub set_boolean: SetInteger,
    pub set_string: SetString,
    pub get_fmu_state: GetFmuState,
    pub set_fmu_state: SetFmuState,
    pub free_fmu_state: GetFmuState,
    pub serialized_fmu_state_size: SerializedFmuStateSize,
    pub serialize_fmu_state: SerializeFmuState,
    pub de_serialize_fmu_state: DeSerializeFmuState,
    pub get_directional_derivative: GetDirectionalDerivative,
    pub set_real_input_derivatives: SetRealInputDerivatives,
    pub get_real_output_derivatives: GetRealOutputDerivatives,
    pub do_step: DoStep,
    pub cancel_step: NoArg,
    pub get_status: GetStatus,
    pub get_real_status: GetRealStatus,
    pub get_integer_status: GetIntegerStatus,
    pub get_boolean_status: GetIntegerStatus,
    pub get_string_status: GetStringStatus,
}

impl Api {
    /// dlopens `path` (RTLD_NOW, so a missing symbol of the library's own
    /// imports fails here, not at the first call) and resolves every function.
    /// The library is never closed: a process-lifetime load is what masters do,
    /// and unloading a Rust cdylib with live thread-local destructors is unsafe.
    pub fn load(path: &Path) -> Result<Api, String> {
        use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
        // SAFETY: loading runs the library's initialisers; a Rust cdylib has none
        // that could misbehave.
        let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL) }
            .map_err(|e| format!("dlopen {}: {e}", path.display()))?;
        let lib: &'static Library = Box::leak(Box::new(lib));
        macro_rules! sym {
            ($name:literal, $t:ty) => {{
                // SAFETY: the symbol is the FMI function of that name; its type
                // is the standard's (checked against fmi2FunctionTypes.h by the
                // xtask header test), and the library lives forever.
                let s = unsafe { lib.get::<*const ()>(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| format!("{}: {}: {e}", path.display(), $name))?;
                let p: *const () = *s;
                if p.is_null() {
                    return Err(format!("{}: {} is NULL", path.display(), $name));
                }
                // SAFETY: as above.
                unsafe { std::mem::transmute::<*const (), $t>(p) }
            }};
        }
        Ok(Api {
            get_types_platform: sym!("fmi2GetTypesPlatform", GetTypesPlatform),
            get_version: sym!("fmi2GetVersion", GetVersion),
            set_debug_logging: sym!("fmi2SetDebugLogging", SetDebugLogging),
            instantiate: sym!("fmi2Instantiate", Instantiate),
            free_instance: sym!("fmi2FreeInstance", FreeInstance),
            setup_experiment: sym!("fmi2SetupExperiment", SetupExperiment),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode", NoArg),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode", NoArg),
            terminate: sym!("fmi2Terminate", NoArg),
            reset: sym!("fmi2Reset", NoArg),
            get_real: sym!("fmi2GetReal", GetReal),
            get_integer: sym!("fmi2GetInteger", GetInteger),
            get_boolean: sym!("fmi2GetBoolean", GetInteger),
            get_string: sym!("fmi2GetString", GetString),
            set_real: sym!("fmi2SetReal", SetReal),
            set_integer: sym!("fmi2SetInteger", SetInteger),
            set_boolean: sym!("fmi2SetBoolean", SetInteger),
            set_string: sym!("fmi2SetString", SetString),
            get_fmu_state: sym!("fmi2GetFMUstate", GetFmuState),
            set_fmu_state: sym!("fmi2SetFMUstate", SetFmuState),
            free_fmu_state: sym!("fmi2FreeFMUstate", GetFmuState),
            serialized_fmu_state_size: sym!("fmi2SerializedFMUstateSize", SerializedFmuStateSize),
            serialize_fmu_state: sym!("fmi2SerializeFMUstate", SerializeFmuState),
            de_serialize_fmu_state: sym!("fmi2DeSerializeFMUstate", DeSerializeFmuState),
            get_directional_derivative: sym!(
                "fmi2GetDirectionalDerivative",
                GetDirectionalDerivative
            ),
            set_real_input_derivatives: sym!(
                "fmi2SetRealInputDerivatives",
                SetRealInputDerivatives
            ),
            get_real_output_derivatives: sym!(
                "fmi2GetRealOutputDerivatives",
                GetRealOutputDerivatives
            ),
            do_step: sym!("fmi2DoStep", DoStep),
            cancel_step: sym!("fmi2CancelStep", NoArg),
            get_status: sym!("fmi2GetStatus", GetStatus),
            get_real_status: sym!("fmi2GetRealStatus", GetRealStatus),
            get_integer_status: sym!("fmi2GetIntegerStatus", GetIntegerStatus),
            get_boolean_status: sym!("fmi2GetBooleanStatus", GetIntegerStatus),
            get_string_status: sym!("fmi2GetStringStatus", GetStringStatus),
        })
    }
}
