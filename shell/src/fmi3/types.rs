//! The C types of `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` that the FMU's functions
//! take, spelled as the headers do.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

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
/// C's `bool`, taken as a byte: a Rust `bool` holding anything but 0 or 1 would be undefined
/// behaviour, and an importer's byte is not checked by the compiler. Non-zero means true.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// A clock's value: C's `bool`, as [`fmi3Boolean`].
pub type fmi3Clock = u8;

pub const FMI3_TRUE: fmi3Boolean = 1;
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3Status`, returned as a C enum.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    OK = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl From<crate::status::Status> for fmi3Status {
    #[inline]
    fn from(s: crate::status::Status) -> Self {
        use crate::status::Status;
        match s {
            Status::Ok => fmi3Status::OK,
            Status::Warning => fmi3Status::Warning,
            Status::Discard => fmi3Status::Discard,
            Status::Error => fmi3Status::Error,
            Status::Fatal => fmi3Status::Fatal,
        }
    }
}

/// `fmi3DependencyKind` and `fmi3IntervalQualifier`: C enums the FMU only receives arrays
/// of, never reads (it provides neither per-element dependencies nor clocks).
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback`, NULL allowed.
pub type fmi3LogMessageCallback = Option<crate::logger::Fmi3Logger>;
/// `fmi3IntermediateUpdateCallback`: never called (no intermediate update).
pub type fmi3IntermediateUpdateCallback = Option<unsafe extern "C" fn()>;
/// The callbacks of scheduled execution, which the FMU does not offer.
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
