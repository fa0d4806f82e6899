//! The FMI 2.0 half of [`export_fmu!`](crate::export_fmu): a `#[no_mangle]` shim per
//! C function of FMI 2.0, each a one-line call into `ffi2`.

/// The FMI 2.0 shims of [`export_fmu!`](crate::export_fmu) for the model type `$m`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2 {
    ($m:ty) => {
        const _: () = {
            type M = $m;
            use ::std::ffi::c_char;
            use $crate::__sys::fmi2 as f2;
            use $crate::ffi2 as i2;
            type Vr2 = *const f2::fmi2ValueReference;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                i2::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                i2::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: f2::fmi2Component,
                on: i32,
                n: usize,
                k: *const f2::fmi2String,
            ) -> f2::fmi2Status {
                unsafe { i2::set_debug_logging::<M>(c, on, n, k) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: f2::fmi2String,
                ty: f2::fmi2Type,
                guid: f2::fmi2String,
                res: f2::fmi2String,
                f: *const f2::fmi2CallbackFunctions,
                vis: i32,
                log: i32,
            ) -> f2::fmi2Component {
                unsafe { i2::instantiate::<M>(name, ty, guid, res, f, vis, log) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: f2::fmi2Component) {
                unsafe { i2::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: f2::fmi2Component,
                td: i32,
                tol: f64,
                t0: f64,
                sd: i32,
                t1: f64,
            ) -> f2::fmi2Status {
                unsafe { i2::setup_experiment::<M>(c, td, tol, t0, sd, t1) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(
                c: f2::fmi2Component,
            ) -> f2::fmi2Status {
                unsafe { i2::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(
                c: f2::fmi2Component,
            ) -> f2::fmi2Status {
                unsafe { i2::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: f2::fmi2Component) -> f2::fmi2Status {
                unsafe { i2::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: f2::fmi2Component) -> f2::fmi2Status {
                unsafe { i2::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *mut f64,
            ) -> f2::fmi2Status {
                unsafe { i2::get_real::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *mut i32,
            ) -> f2::fmi2Status {
                unsafe { i2::get_integer::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *mut i32,
            ) -> f2::fmi2Status {
                unsafe { i2::get_boolean::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *mut f2::fmi2String,
            ) -> f2::fmi2Status {
                unsafe { i2::get_string::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *const f64,
            ) -> f2::fmi2Status {
                unsafe { i2::set_real::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *const i32,
            ) -> f2::fmi2Status {
                unsafe { i2::set_integer::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *const i32,
            ) -> f2::fmi2Status {
                unsafe { i2::set_boolean::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: f2::fmi2Component,
                v: Vr2,
                n: usize,
                x: *const f2::fmi2String,
            ) -> f2::fmi2Status {
                unsafe { i2::set_string::<M>(c, v, n, x) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: f2::fmi2Component,
                s: *mut f2::fmi2FMUstate,
            ) -> f2::fmi2Status {
                unsafe { i2::get_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: f2::fmi2Component,
                s: f2::fmi2FMUstate,
            ) -> f2::fmi2Status {
                unsafe { i2::set_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: f2::fmi2Component,
                s: *mut f2::fmi2FMUstate,
            ) -> f2::fmi2Status {
                unsafe { i2::free_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: f2::fmi2Component,
                s: f2::fmi2FMUstate,
                n: *mut usize,
            ) -> f2::fmi2Status {
                unsafe { i2::serialized_fmu_state_size::<M>(c, s, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: f2::fmi2Component,
                s: f2::fmi2FMUstate,
                b: *mut f2::fmi2Byte,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::serialize_fmu_state::<M>(c, s, b, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: f2::fmi2Component,
                b: *const f2::fmi2Byte,
                n: usize,
                s: *mut f2::fmi2FMUstate,
            ) -> f2::fmi2Status {
                unsafe { i2::deserialize_fmu_state::<M>(c, b, n, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: f2::fmi2Component,
                _u: Vr2,
                _nu: usize,
                _k: Vr2,
                _nk: usize,
                _dk: *const f64,
                _du: *mut f64,
            ) -> f2::fmi2Status {
                unsafe { i2::unsupported::<M>(c, "fmi2GetDirectionalDerivative") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: f2::fmi2Component) -> f2::fmi2Status {
                unsafe { i2::enter_event_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: f2::fmi2Component,
                e: *mut f2::fmi2EventInfo,
            ) -> f2::fmi2Status {
                unsafe { i2::new_discrete_states::<M>(c, e) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
                c: f2::fmi2Component,
            ) -> f2::fmi2Status {
                unsafe { i2::enter_continuous_time_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: f2::fmi2Component,
                p: i32,
                e: *mut i32,
                t: *mut i32,
            ) -> f2::fmi2Status {
                unsafe { i2::completed_integrator_step::<M>(c, p, e, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: f2::fmi2Component, t: f64) -> f2::fmi2Status {
                unsafe { i2::set_time::<M>(c, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: f2::fmi2Component,
                x: *const f64,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::set_continuous_states::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: f2::fmi2Component,
                x: *mut f64,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::get_derivatives::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: f2::fmi2Component,
                x: *mut f64,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::get_event_indicators::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: f2::fmi2Component,
                x: *mut f64,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::get_continuous_states::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: f2::fmi2Component,
                x: *mut f64,
                n: usize,
            ) -> f2::fmi2Status {
                unsafe { i2::get_nominals_of_continuous_states::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: f2::fmi2Component,
                _v: Vr2,
                _n: usize,
                _o: *const i32,
                _x: *const f64,
            ) -> f2::fmi2Status {
                unsafe { i2::unsupported::<M>(c, "fmi2SetRealInputDerivatives") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: f2::fmi2Component,
                _v: Vr2,
                _n: usize,
                _o: *const i32,
                _x: *mut f64,
            ) -> f2::fmi2Status {
                unsafe { i2::unsupported::<M>(c, "fmi2GetRealOutputDerivatives") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: f2::fmi2Component,
                t: f64,
                h: f64,
                p: i32,
            ) -> f2::fmi2Status {
                unsafe { i2::do_step::<M>(c, t, h, p) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: f2::fmi2Component) -> f2::fmi2Status {
                unsafe { i2::unsupported::<M>(c, "fmi2CancelStep") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: f2::fmi2Component,
                k: f2::fmi2StatusKind,
                v: *mut f2::fmi2Status,
            ) -> f2::fmi2Status {
                unsafe { i2::get_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: f2::fmi2Component,
                k: f2::fmi2StatusKind,
                v: *mut f64,
            ) -> f2::fmi2Status {
                unsafe { i2::get_real_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: f2::fmi2Component,
                k: f2::fmi2StatusKind,
                v: *mut i32,
            ) -> f2::fmi2Status {
                unsafe { i2::get_integer_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: f2::fmi2Component,
                k: f2::fmi2StatusKind,
                v: *mut i32,
            ) -> f2::fmi2Status {
                unsafe { i2::get_boolean_status::<M>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: f2::fmi2Component,
                k: f2::fmi2StatusKind,
                v: *mut f2::fmi2String,
            ) -> f2::fmi2Status {
                unsafe { i2::get_string_status::<M>(c, k, v) }
            }
        };
    };
}
