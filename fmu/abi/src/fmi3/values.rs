//! FMI 3.0 getters and setters of every variable type.

use super::*;

// ------------------------------------------------------------------ getters

/// `fmi3GetFloat32`.
pub type fmi3GetFloat32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Float32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetFloat64`.
pub type fmi3GetFloat64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt8`.
pub type fmi3GetInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt8`.
pub type fmi3GetUInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt16`.
pub type fmi3GetInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt16`.
pub type fmi3GetUInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt32`.
pub type fmi3GetInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt32`.
pub type fmi3GetUInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt64`.
pub type fmi3GetInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt64`.
pub type fmi3GetUInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetBoolean`.
pub type fmi3GetBooleanTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetString`: the strings stay valid until the next call into the instance.
pub type fmi3GetStringTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3String,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetBinary`: pointers and sizes of the values.
pub type fmi3GetBinaryTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *mut usize,
        values: *mut fmi3Binary,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetClock`: one value per value reference (no `nValues`).
pub type fmi3GetClockTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Clock,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ setters

/// `fmi3SetFloat32`.
pub type fmi3SetFloat32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Float32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetFloat64`.
pub type fmi3SetFloat64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Float64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt8`.
pub type fmi3SetInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt8`.
pub type fmi3SetUInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt16`.
pub type fmi3SetInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt16`.
pub type fmi3SetUInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt32`.
pub type fmi3SetInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt32`.
pub type fmi3SetUInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt64`.
pub type fmi3SetInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt64`.
pub type fmi3SetUInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetBoolean`.
pub type fmi3SetBooleanTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetString`.
pub type fmi3SetStringTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3String,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetBinary`: pointers and sizes of the values.
pub type fmi3SetBinaryTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *const usize,
        values: *const fmi3Binary,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetClock`: one value per value reference (no `nValues`).
pub type fmi3SetClockTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Clock,
    ) -> fmi3Status,
>;
