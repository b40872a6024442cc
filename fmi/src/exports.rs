//! [`export_fmi2!`](crate::export_fmi2): defines every FMI 2.0 C function for a model.

/// Defines all FMI 2.0 functions (common, co-simulation, and model-exchange
/// stubs that refuse) as `#[no_mangle] pub unsafe extern "C" fn`, each a thin
/// shim over the generic function of the same name in [`crate::ffi`].
///
/// Invoke it once, in the model's `cdylib` crate (or a test binary):
///
/// ```ignore
/// fmi2::export_fmi2!(my_model::MyModel);
/// ```
///
/// The model type must implement [`crate::CoSimModel`]. Only one invocation per
/// linked binary (the symbol names are fixed by the standard). The functions are
/// defined at the invocation site (all paths fully qualified, nothing imported),
/// so they can also be called from Rust, e.g. by tests: `fmi2DoStep(c, t, h, 1)`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        // ----- common functions -----
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_types_platform()
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_version()
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::types::Component,
            loggingOn: ::std::os::raw::c_int,
            nCategories: usize,
            categories: *const *const ::std::os::raw::c_char,
        ) -> $crate::types::Status {
            $crate::ffi::set_debug_logging::<$model>(c, loggingOn, nCategories, categories)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: *const ::std::os::raw::c_char,
            fmuType: ::std::os::raw::c_int,
            fmuGUID: *const ::std::os::raw::c_char,
            fmuResourceLocation: *const ::std::os::raw::c_char,
            functions: *const $crate::types::CallbackFunctions,
            visible: ::std::os::raw::c_int,
            loggingOn: ::std::os::raw::c_int,
        ) -> $crate::types::Component {
            $crate::ffi::instantiate::<$model>(
                instanceName,
                fmuType,
                fmuGUID,
                fmuResourceLocation,
                functions,
                visible,
                loggingOn,
            )
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::Component) {
            $crate::ffi::free_instance::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::types::Component,
            toleranceDefined: ::std::os::raw::c_int,
            tolerance: f64,
            startTime: f64,
            stopTimeDefined: ::std::os::raw::c_int,
            stopTime: f64,
        ) -> $crate::types::Status {
            $crate::ffi::setup_experiment::<$model>(
                c,
                toleranceDefined,
                tolerance,
                startTime,
                stopTimeDefined,
                stopTime,
            )
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::enter_initialization_mode::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::exit_initialization_mode::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Terminate(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::terminate::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Reset(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::reset::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *mut f64,
        ) -> $crate::types::Status {
            $crate::ffi::get_real::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *mut ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::get_integer::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *mut ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::get_boolean::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *mut *const ::std::os::raw::c_char,
        ) -> $crate::types::Status {
            $crate::ffi::get_string::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *const f64,
        ) -> $crate::types::Status {
            $crate::ffi::set_real::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *const ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::set_integer::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *const ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::set_boolean::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::types::Component,
            vr: *const u32,
            nvr: usize,
            value: *const *const ::std::os::raw::c_char,
        ) -> $crate::types::Status {
            $crate::ffi::set_string::<$model>(c, vr, nvr, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::types::Component,
            FMUstate: *mut $crate::types::FmuStatePtr,
        ) -> $crate::types::Status {
            $crate::ffi::get_fmu_state::<$model>(c, FMUstate)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::types::Component,
            FMUstate: $crate::types::FmuStatePtr,
        ) -> $crate::types::Status {
            $crate::ffi::set_fmu_state::<$model>(c, FMUstate)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::types::Component,
            FMUstate: *mut $crate::types::FmuStatePtr,
        ) -> $crate::types::Status {
            $crate::ffi::free_fmu_state::<$model>(c, FMUstate)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::types::Component,
            FMUstate: $crate::types::FmuStatePtr,
            size: *mut usize,
        ) -> $crate::types::Status {
            $crate::ffi::serialized_fmu_state_size::<$model>(c, FMUstate, size)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::types::Component,
            FMUstate: $crate::types::FmuStatePtr,
            serializedState: *mut ::std::os::raw::c_char,
            size: usize,
        ) -> $crate::types::Status {
            $crate::ffi::serialize_fmu_state::<$model>(c, FMUstate, serializedState, size)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::types::Component,
            serializedState: *const ::std::os::raw::c_char,
            size: usize,
            FMUstate: *mut $crate::types::FmuStatePtr,
        ) -> $crate::types::Status {
            $crate::ffi::deserialize_fmu_state::<$model>(c, serializedState, size, FMUstate)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::types::Component,
            _vUnknown_ref: *const u32,
            _nUnknown: usize,
            _vKnown_ref: *const u32,
            _nKnown: usize,
            _dvKnown: *const f64,
            _dvUnknown: *mut f64,
        ) -> $crate::types::Status {
            $crate::ffi::unsupported::<$model>(
                c,
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative=\"false\"",
            )
        }

        // ----- model exchange (not provided: refuse) -----
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2EnterEventMode")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::types::Component,
            _fmi2eventInfo: $crate::ffi::EventInfoPtr,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2NewDiscreteStates")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2EnterContinuousTimeMode")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::types::Component,
            _noSetFMUStatePriorToCurrentPoint: ::std::os::raw::c_int,
            _enterEventMode: *mut ::std::os::raw::c_int,
            _terminateSimulation: *mut ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2CompletedIntegratorStep")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetTime(c: $crate::types::Component, _time: f64) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2SetTime")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::types::Component,
            _x: *const f64,
            _nx: usize,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2SetContinuousStates")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::types::Component,
            _derivatives: *mut f64,
            _nx: usize,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2GetDerivatives")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::types::Component,
            _eventIndicators: *mut f64,
            _ni: usize,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2GetEventIndicators")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::types::Component,
            _x: *mut f64,
            _nx: usize,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2GetContinuousStates")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::types::Component,
            _x_nominal: *mut f64,
            _nx: usize,
        ) -> $crate::types::Status {
            $crate::ffi::model_exchange_only::<$model>(c, "fmi2GetNominalsOfContinuousStates")
        }

        // ----- co-simulation -----
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::types::Component,
            _vr: *const u32,
            _nvr: usize,
            _order: *const ::std::os::raw::c_int,
            _value: *const f64,
        ) -> $crate::types::Status {
            $crate::ffi::unsupported::<$model>(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::types::Component,
            _vr: *const u32,
            _nvr: usize,
            _order: *const ::std::os::raw::c_int,
            _value: *mut f64,
        ) -> $crate::types::Status {
            $crate::ffi::unsupported::<$model>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"")
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::types::Component,
            currentCommunicationPoint: f64,
            communicationStepSize: f64,
            noSetFMUStatePriorToCurrentPoint: ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::do_step::<$model>(
                c,
                currentCommunicationPoint,
                communicationStepSize,
                noSetFMUStatePriorToCurrentPoint,
            )
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(c: $crate::types::Component) -> $crate::types::Status {
            $crate::ffi::cancel_step::<$model>(c)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::types::Component,
            s: ::std::os::raw::c_int,
            value: *mut $crate::types::Status,
        ) -> $crate::types::Status {
            $crate::ffi::get_status::<$model>(c, s, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::types::Component,
            s: ::std::os::raw::c_int,
            value: *mut f64,
        ) -> $crate::types::Status {
            $crate::ffi::get_real_status::<$model>(c, s, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::types::Component,
            s: ::std::os::raw::c_int,
            value: *mut ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::get_integer_status::<$model>(c, s, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::types::Component,
            s: ::std::os::raw::c_int,
            value: *mut ::std::os::raw::c_int,
        ) -> $crate::types::Status {
            $crate::ffi::get_boolean_status::<$model>(c, s, value)
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::types::Component,
            s: ::std::os::raw::c_int,
            value: *mut *const ::std::os::raw::c_char,
        ) -> $crate::types::Status {
            $crate::ffi::get_string_status::<$model>(c, s, value)
        }
    };
}
