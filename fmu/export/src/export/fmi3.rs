//! The FMI 3.0 half of [`export_fmu!`](crate::export_fmu): a `#[no_mangle]` shim per
//! C function of FMI 3.0, each a one-line call into `ffi3`.

/// The FMI 3.0 shims of [`export_fmu!`](crate::export_fmu) for the model type `$m`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3 {
    ($m:ty) => {
        const _: () = {
            type M = $m;
            use ::std::ffi::c_char;
            use $crate::__sys::fmi3 as f3;
            use $crate::ffi3 as i3;
            type Vr3 = *const f3::fmi3ValueReference;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                i3::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                i: f3::fmi3Instance,
                on: bool,
                n: usize,
                c: *const f3::fmi3String,
            ) -> f3::fmi3Status {
                unsafe { i3::set_debug_logging::<M>(i, on, n, c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: f3::fmi3String,
                token: f3::fmi3String,
                res: f3::fmi3String,
                vis: bool,
                log: bool,
                env: f3::fmi3InstanceEnvironment,
                cb: f3::fmi3LogMessageCallback,
            ) -> f3::fmi3Instance {
                unsafe { i3::instantiate_me::<M>(name, token, res, vis, log, env, cb) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: f3::fmi3String,
                token: f3::fmi3String,
                res: f3::fmi3String,
                vis: bool,
                log: bool,
                ev: bool,
                early: bool,
                req: Vr3,
                nreq: usize,
                env: f3::fmi3InstanceEnvironment,
                cb: f3::fmi3LogMessageCallback,
                iu: f3::fmi3IntermediateUpdateCallback,
            ) -> f3::fmi3Instance {
                unsafe {
                    i3::instantiate_cs::<M>(
                        name, token, res, vis, log, ev, early, req, nreq, env, cb, iu,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: f3::fmi3String,
                token: f3::fmi3String,
                res: f3::fmi3String,
                vis: bool,
                log: bool,
                env: f3::fmi3InstanceEnvironment,
                cb: f3::fmi3LogMessageCallback,
                _cu: f3::fmi3ClockUpdateCallback,
                _lp: f3::fmi3LockPreemptionCallback,
                _up: f3::fmi3UnlockPreemptionCallback,
            ) -> f3::fmi3Instance {
                unsafe { i3::instantiate_se::<M>(name, token, res, vis, log, env, cb) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(i: f3::fmi3Instance) {
                unsafe { i3::free_instance::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                i: f3::fmi3Instance,
                td: bool,
                tol: f64,
                t0: f64,
                sd: bool,
                t1: f64,
            ) -> f3::fmi3Status {
                unsafe { i3::enter_initialization_mode::<M>(i, td, tol, t0, sd, t1) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                i: f3::fmi3Instance,
            ) -> f3::fmi3Status {
                unsafe { i3::exit_initialization_mode::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(i: f3::fmi3Instance) -> f3::fmi3Status {
                unsafe { i3::enter_event_mode::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(i: f3::fmi3Instance) -> f3::fmi3Status {
                unsafe { i3::terminate::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(i: f3::fmi3Instance) -> f3::fmi3Status {
                unsafe { i3::reset::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat64(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *mut f64,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_float64::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat64(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *const f64,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::set_float64::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt32(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *mut i32,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_int32::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt32(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *const i32,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::set_int32::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBoolean(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *mut bool,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_boolean::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBoolean(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *const bool,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::set_boolean::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *mut f3::fmi3String,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_string::<M>(i, v, n, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                x: *const f3::fmi3String,
                nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::set_string::<M>(i, v, n, x, nx) }
            }
            $crate::__fmu_no_type3! { M;
                fmi3GetFloat32, fmi3SetFloat32, f32, "Float32";
                fmi3GetInt8, fmi3SetInt8, i8, "Int8";
                fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8";
                fmi3GetInt16, fmi3SetInt16, i16, "Int16";
                fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16";
                fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32";
                fmi3GetInt64, fmi3SetInt64, i64, "Int64";
                fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64";
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                _s: *mut usize,
                _x: *mut f3::fmi3Binary,
                _nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::no_type::<M>(i, "fmi3GetBinary", "Binary", v, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                _s: *const usize,
                _x: *const f3::fmi3Binary,
                _nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::no_type::<M>(i, "fmi3SetBinary", "Binary", v, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                _x: *mut bool,
            ) -> f3::fmi3Status {
                unsafe { i3::no_type::<M>(i, "fmi3GetClock", "Clock", v, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                i: f3::fmi3Instance,
                v: Vr3,
                n: usize,
                _x: *const bool,
            ) -> f3::fmi3Status {
                unsafe { i3::no_type::<M>(i, "fmi3SetClock", "Clock", v, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                i: f3::fmi3Instance,
                _v: u32,
                _n: *mut usize,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetNumberOfVariableDependencies") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                i: f3::fmi3Instance,
                _d: u32,
                _e: *mut usize,
                _ind: *mut u32,
                _ei: *mut usize,
                _k: *mut f3::fmi3DependencyKind,
                _n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetVariableDependencies") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                i: f3::fmi3Instance,
                s: *mut f3::fmi3FMUState,
            ) -> f3::fmi3Status {
                unsafe { i3::get_fmu_state::<M>(i, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                i: f3::fmi3Instance,
                s: f3::fmi3FMUState,
            ) -> f3::fmi3Status {
                unsafe { i3::set_fmu_state::<M>(i, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                i: f3::fmi3Instance,
                s: *mut f3::fmi3FMUState,
            ) -> f3::fmi3Status {
                unsafe { i3::free_fmu_state::<M>(i, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                i: f3::fmi3Instance,
                s: f3::fmi3FMUState,
                n: *mut usize,
            ) -> f3::fmi3Status {
                unsafe { i3::serialized_fmu_state_size::<M>(i, s, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                i: f3::fmi3Instance,
                s: f3::fmi3FMUState,
                b: *mut u8,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::serialize_fmu_state::<M>(i, s, b, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                i: f3::fmi3Instance,
                b: *const u8,
                n: usize,
                s: *mut f3::fmi3FMUState,
            ) -> f3::fmi3Status {
                unsafe { i3::deserialize_fmu_state::<M>(i, b, n, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                i: f3::fmi3Instance,
                _u: Vr3,
                _nu: usize,
                _k: Vr3,
                _nk: usize,
                _s: *const f64,
                _ns: usize,
                _o: *mut f64,
                _no: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetDirectionalDerivative") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                i: f3::fmi3Instance,
                _u: Vr3,
                _nu: usize,
                _k: Vr3,
                _nk: usize,
                _s: *const f64,
                _ns: usize,
                _o: *mut f64,
                _no: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetAdjointDerivative") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                i: f3::fmi3Instance,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3EnterConfigurationMode") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                i: f3::fmi3Instance,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3ExitConfigurationMode") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _x: *mut f64,
                _q: *mut f3::fmi3IntervalQualifier,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetIntervalDecimal") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _c: *mut u64,
                _r: *mut u64,
                _q: *mut f3::fmi3IntervalQualifier,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetIntervalFraction") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _x: *mut f64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetShiftDecimal") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _c: *mut u64,
                _r: *mut u64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetShiftFraction") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _x: *const f64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3SetIntervalDecimal") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _c: *const u64,
                _r: *const u64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3SetIntervalFraction") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _x: *const f64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3SetShiftDecimal") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _c: *const u64,
                _r: *const u64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3SetShiftFraction") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                i: f3::fmi3Instance,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3EvaluateDiscreteStates") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                i: f3::fmi3Instance,
                a: *mut bool,
                b: *mut bool,
                c: *mut bool,
                d: *mut bool,
                e: *mut bool,
                t: *mut f64,
            ) -> f3::fmi3Status {
                unsafe { i3::update_discrete_states::<M>(i, a, b, c, d, e, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                i: f3::fmi3Instance,
            ) -> f3::fmi3Status {
                unsafe { i3::enter_continuous_time_mode::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                i: f3::fmi3Instance,
                p: bool,
                e: *mut bool,
                t: *mut bool,
            ) -> f3::fmi3Status {
                unsafe { i3::completed_integrator_step::<M>(i, p, e, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(i: f3::fmi3Instance, t: f64) -> f3::fmi3Status {
                unsafe { i3::set_time::<M>(i, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                i: f3::fmi3Instance,
                x: *const f64,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::set_continuous_states::<M>(i, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                i: f3::fmi3Instance,
                x: *mut f64,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_continuous_state_derivatives::<M>(i, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                i: f3::fmi3Instance,
                x: *mut f64,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_event_indicators::<M>(i, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                i: f3::fmi3Instance,
                x: *mut f64,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_continuous_states::<M>(i, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                i: f3::fmi3Instance,
                x: *mut f64,
                n: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_nominals_of_continuous_states::<M>(i, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                i: f3::fmi3Instance,
                n: *mut usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_number_of_event_indicators::<M>(i, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                i: f3::fmi3Instance,
                n: *mut usize,
            ) -> f3::fmi3Status {
                unsafe { i3::get_number_of_continuous_states::<M>(i, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterStepMode(i: f3::fmi3Instance) -> f3::fmi3Status {
                unsafe { i3::enter_step_mode::<M>(i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                i: f3::fmi3Instance,
                _v: Vr3,
                _n: usize,
                _o: *const i32,
                _x: *mut f64,
                _nx: usize,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3GetOutputDerivatives") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                i: f3::fmi3Instance,
                t: f64,
                h: f64,
                p: bool,
                ev: *mut bool,
                term: *mut bool,
                early: *mut bool,
                last: *mut f64,
            ) -> f3::fmi3Status {
                unsafe { i3::do_step::<M>(i, t, h, p, ev, term, early, last) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                i: f3::fmi3Instance,
                _c: u32,
                _t: f64,
            ) -> f3::fmi3Status {
                unsafe { i3::unsupported::<M>(i, "fmi3ActivateModelPartition") }
            }
        };
    };
}

/// Stubs of FMI 3.0 getters and setters of types no variable has.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmu_no_type3 {
    ($m:ty; $($get:ident, $set:ident, $t:ty, $tn:literal;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            i: $crate::__sys::fmi3::fmi3Instance, v: *const u32, n: usize, _x: *mut $t, _nx: usize,
        ) -> $crate::__sys::fmi3::fmi3Status {
            unsafe { $crate::ffi3::no_type::<$m>(i, stringify!($get), $tn, v, n) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            i: $crate::__sys::fmi3::fmi3Instance, v: *const u32, n: usize, _x: *const $t, _nx: usize,
        ) -> $crate::__sys::fmi3::fmi3Status {
            unsafe { $crate::ffi3::no_type::<$m>(i, stringify!($set), $tn, v, n) }
        }
    )*};
}
