//! The C declarations of FMI 3.0 ([`fmi3`]) and FMI 2.0.4 ([`fmi2`]), written once for
//! uavtrack: the platform types, the enumerations and their constants, the callback types,
//! the structs, and the function-pointer type of every function the standard headers
//! declare (`fmi3DoStepTYPE`, `fmi2InstantiateTYPE`, …). The export layer
//! (`uavtrack-fmu-export`) implements these functions; the master (`uavtrack-master`)
//! loads them from an FMU's shared library and calls them.
//!
//! # Where they come from
//!
//! The facts are those of the official headers of the Modelica Association:
//!
//! - FMI 3.0: `fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`, `fmi3Functions.h`;
//! - FMI 2.0.4: `fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`, `fmi2Functions.h`.
//!
//! The text is the project's own. The crate has no dependencies and no build script, so
//! neither an FMU nor the master needs bindgen or libclang to build.
//!
//! # Representation
//!
//! The declarations are written the way a C-to-Rust binding generator renders those
//! headers on the supported platforms (Linux, x86-64 and aarch64), so that they are the very
//! same Rust types as such bindings (the `fmi-sys` crate) and can be swapped in and out:
//!
//! - a C `typedef` is a Rust type alias (`fmi3Float64 = f64`, `fmi2Integer = c_int`,
//!   `fmi3Instance = *mut c_void`, `fmi3String = *const c_char`);
//! - a C `enum` is an alias of `c_uint` plus one constant per enumerator, named as in C
//!   (`fmi3OK`, `fmi2CoSimulation`);
//! - a function type `fmi3XTYPE` (and a callback pointer type) is
//!   `Option<unsafe extern "C" fn(...)>`, so that a null pointer is `None`; a C array
//!   parameter `T x[]` is a pointer (`*const T` when `const`), `size_t` is `usize`;
//! - the two structs of FMI 2.0 (`fmi2CallbackFunctions`, `fmi2EventInfo`) are `#[repr(C)]`
//!   with the C field names and order;
//! - `fmi2CallbackLogger` is C-variadic, as in the header. Rust can call such a pointer but
//!   cannot define such a function on stable; a master formats the message in C (the
//!   master's `csrc/fmi2_logger.c`).
//!
//! # How drift is checked
//!
//! `fmu/reference/tests/abi_drift.rs` (a test-only place: it dev-depends on `fmi-sys`,
//! whose build script runs bindgen on the official headers it vendors) asserts for every
//! item of this crate that it is the *same type* as the generated one (a compile-time
//! check: the test does not build otherwise), that the structs have the same size,
//! alignment, field offsets and field types, and that every constant has the same value.
//! It also reads the headers themselves and fails if they declare a function type, an
//! enumerator or a struct that the test does not check, so nothing can be left out.

#![no_std]
// The C names, on purpose: an item is found by the name the standard gives it.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

pub mod fmi2;
pub mod fmi3;

/// An FMI version: of an archive (the master) or of the interface a master uses for
/// an instance (the export layer).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2,
    /// FMI 3.0.
    V3,
}

impl FmiVersion {
    /// 2 or 3.
    #[must_use]
    pub fn major(self) -> u32 {
        match self {
            Self::V2 => 2,
            Self::V3 => 3,
        }
    }

    /// `"2.0"` or `"3.0"`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::V2 => "2.0",
            Self::V3 => "3.0",
        }
    }

    /// From 2 or 3.
    #[must_use]
    pub fn from_major(v: i64) -> Option<Self> {
        match v {
            2 => Some(Self::V2),
            3 => Some(Self::V3),
            _ => None,
        }
    }
}
