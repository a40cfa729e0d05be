//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`),
//! `#[repr(C)]`, with the standard's names so that the cbindgen-generated header
//! `packaging/include/aiauv_fmi2.h` spells every exported signature exactly as
//! `fmi2Functions.h` does (the C header test compiles both together).
//!
//! Enumerations that arrive *from* the master (`fmi2Type`, `fmi2StatusKind`) are
//! plain `c_int` aliases with named constants, not Rust enums: a Rust enum
//! holding a value outside its variants is undefined behaviour, and a master is
//! free to pass any integer. `fmi2Status` only ever travels from the FMU to the
//! master (return values, `fmi2GetStatus`, the logger), so it is a real enum.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{CStr, c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2TypesPlatform` of `fmi2TypesPlatform.h`, returned by fmi2GetTypesPlatform.
pub const fmi2TypesPlatform: &CStr = c"default";
/// `fmi2Version` of `fmi2Functions.h`, returned by fmi2GetVersion.
pub const fmi2Version: &CStr = c"2.0";

/// Status returned by every function. Ordered by severity up to `fmi2Fatal`, so
/// "worst wins" is `max` (`fmi2Pending` is never produced: doStep is synchronous).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

impl fmi2Status {
    /// The log category FMI 2.0 section 2.2.4 suggests for messages of this status.
    pub fn category(self) -> &'static str {
        match self {
            fmi2Status::fmi2OK => "logAll",
            fmi2Status::fmi2Warning => "logStatusWarning",
            fmi2Status::fmi2Discard => "logStatusDiscard",
            fmi2Status::fmi2Error => "logStatusError",
            fmi2Status::fmi2Fatal => "logStatusFatal",
            fmi2Status::fmi2Pending => "logStatusPending",
        }
    }
}

/// `fmi2Type`: which interface the master wants from fmi2Instantiate.
pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind`: what fmi2Get*Status is asked for.
pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: variadic; the export layer always calls it with the
/// message `"%s"` and the text as the one variadic argument, so a `%` in a
/// message can never be read as a conversion by the master's printf.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions` (the 2019 header without `const` fields; same layout).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::{align_of, size_of};

    /// Layouts the x86_64 System V ABI gives the C declarations.
    #[test]
    fn layouts_match_the_c_headers() {
        assert_eq!(size_of::<fmi2Status>(), size_of::<c_int>());
        assert_eq!(
            size_of::<fmi2CallbackFunctions>(),
            5 * size_of::<*const c_void>()
        );
        assert_eq!(
            align_of::<fmi2CallbackFunctions>(),
            align_of::<*const c_void>()
        );
        assert_eq!(size_of::<fmi2CallbackLogger>(), size_of::<*const c_void>());
        assert!(fmi2Status::fmi2Error > fmi2Status::fmi2Discard);
        assert!(fmi2Status::fmi2Fatal > fmi2Status::fmi2Error);
    }
}
