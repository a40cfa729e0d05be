//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`,
//! `fmi3FunctionTypes.h`) with the standard's names, so that the header
//! cbindgen writes from `exports3.rs` (`packaging/include/aiauv_fmi3.h`)
//! spells every signature as `fmi3Functions.h` does.
//!
//! `fmi3Boolean` (C `bool`) and `fmi3Clock` are `u8` here, with the same size
//! and passing convention: a Rust `bool` holding anything but 0 or 1 would be
//! undefined behaviour, and a master may pass any byte. Any non-zero byte is
//! true. Enumerations from the master are `c_int` aliases, as in FMI 2.0.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{CStr, c_char, c_int, c_void};

use crate::types::fmi2Status;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Version` of `fmi3Functions.h`, returned by fmi3GetVersion.
pub const fmi3Version: &CStr = c"3.0";

/// Status of every function, numerically the same as [`fmi2Status`] (which
/// the core produces; FMI 3.0 has no pending status).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    fn from(s: fmi2Status) -> fmi3Status {
        match s {
            fmi2Status::fmi2OK => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error => fmi3Status::fmi3Error,
            // Never produced (doStep is synchronous); the closest is an error.
            fmi2Status::fmi2Fatal | fmi2Status::fmi2Pending => fmi3Status::fmi3Fatal,
        }
    }
}

pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
