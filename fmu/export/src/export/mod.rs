//! The [`export_fmu!`](crate::export_fmu) macro: one `#[no_mangle]` shim per C
//! function of FMI 3.0 and FMI 2.0, each a one-line call into `ffi3` / `ffi2`.

mod fmi2;
mod fmi3;

/// Exports every FMI 3.0 and FMI 2.0 C function for the model type `$m`
/// (which implements [`FmuModel`](crate::FmuModel)). Use once per cdylib crate:
///
/// ```ignore
/// uavtrack_fmu_export::export_fmu!(MyModel);
/// ```
///
/// Functions the layer does not implement (Scheduled Execution, clocks, intervals,
/// configuration mode, directional and adjoint derivatives, variable dependencies,
/// output / input derivatives, Float32 / 8-, 16-, 64-bit integers / Binary) are
/// exported as stubs that log "not supported" (or "unsupported type") and return
/// Error; nothing aborts.
#[macro_export]
macro_rules! export_fmu {
    ($m:ty) => {
        $crate::__export_fmi3!($m);
        $crate::__export_fmi2!($m);
    };
}
