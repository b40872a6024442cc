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
/// linked binary (the symbol names are fixed by the standard).
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use ::std::os::raw::{c_char, c_int};
            use $crate::ffi;
            use $crate::types::{CallbackFunctions, Component, FmuStatePtr, Status};
            type M = $model;

            // ----- common functions -----
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                ffi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                ffi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Component,
                loggingOn: c_int,
                nCategories: usize,
                categories: *const *const c_char,
            ) -> Status {
                ffi::set_debug_logging::<M>(c, loggingOn, nCategories, categories)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: *const c_char,
                fmuType: c_int,
                fmuGUID: *const c_char,
                fmuResourceLocation: *const c_char,
                functions: *const CallbackFunctions,
                visible: c_int,
                loggingOn: c_int,
            ) -> Component {
                ffi::instantiate::<M>(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
                ffi::free_instance::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Component,
                toleranceDefined: c_int,
                tolerance: f64,
                startTime: f64,
                stopTimeDefined: c_int,
                stopTime: f64,
            ) -> Status {
                ffi::setup_experiment::<M>(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
                ffi::enter_initialization_mode::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
                ffi::exit_initialization_mode::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
                ffi::terminate::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
                ffi::reset::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(c: Component, vr: *const u32, nvr: usize, value: *mut f64) -> Status {
                ffi::get_real::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(c: Component, vr: *const u32, nvr: usize, value: *mut c_int) -> Status {
                ffi::get_integer::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(c: Component, vr: *const u32, nvr: usize, value: *mut c_int) -> Status {
                ffi::get_boolean::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: Component,
                vr: *const u32,
                nvr: usize,
                value: *mut *const c_char,
            ) -> Status {
                ffi::get_string::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(c: Component, vr: *const u32, nvr: usize, value: *const f64) -> Status {
                ffi::set_real::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(c: Component, vr: *const u32, nvr: usize, value: *const c_int) -> Status {
                ffi::set_integer::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(c: Component, vr: *const u32, nvr: usize, value: *const c_int) -> Status {
                ffi::set_boolean::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: Component,
                vr: *const u32,
                nvr: usize,
                value: *const *const c_char,
            ) -> Status {
                ffi::set_string::<M>(c, vr, nvr, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, FMUstate: *mut FmuStatePtr) -> Status {
                ffi::get_fmu_state::<M>(c, FMUstate)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, FMUstate: FmuStatePtr) -> Status {
                ffi::set_fmu_state::<M>(c, FMUstate)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, FMUstate: *mut FmuStatePtr) -> Status {
                ffi::free_fmu_state::<M>(c, FMUstate)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: Component, FMUstate: FmuStatePtr, size: *mut usize) -> Status {
                ffi::serialized_fmu_state_size::<M>(c, FMUstate, size)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Component,
                FMUstate: FmuStatePtr,
                serializedState: *mut c_char,
                size: usize,
            ) -> Status {
                ffi::serialize_fmu_state::<M>(c, FMUstate, serializedState, size)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Component,
                serializedState: *const c_char,
                size: usize,
                FMUstate: *mut FmuStatePtr,
            ) -> Status {
                ffi::deserialize_fmu_state::<M>(c, serializedState, size, FMUstate)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Component,
                _vUnknown_ref: *const u32,
                _nUnknown: usize,
                _vKnown_ref: *const u32,
                _nKnown: usize,
                _dvKnown: *const f64,
                _dvUnknown: *mut f64,
            ) -> Status {
                ffi::unsupported::<M>(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"")
            }

            // ----- model exchange (not provided: refuse) -----
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Component) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2EnterEventMode")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Component, _fmi2eventInfo: ffi::EventInfoPtr) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2NewDiscreteStates")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2EnterContinuousTimeMode")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Component,
                _noSetFMUStatePriorToCurrentPoint: c_int,
                _enterEventMode: *mut c_int,
                _terminateSimulation: *mut c_int,
            ) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2CompletedIntegratorStep")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: Component, _time: f64) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2SetTime")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: Component, _x: *const f64, _nx: usize) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2SetContinuousStates")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: Component, _derivatives: *mut f64, _nx: usize) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2GetDerivatives")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: Component, _eventIndicators: *mut f64, _ni: usize) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2GetEventIndicators")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: Component, _x: *mut f64, _nx: usize) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2GetContinuousStates")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: Component, _x_nominal: *mut f64, _nx: usize) -> Status {
                ffi::model_exchange_only::<M>(c, "fmi2GetNominalsOfContinuousStates")
            }

            // ----- co-simulation -----
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Component,
                _vr: *const u32,
                _nvr: usize,
                _order: *const c_int,
                _value: *const f64,
            ) -> Status {
                ffi::unsupported::<M>(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Component,
                _vr: *const u32,
                _nvr: usize,
                _order: *const c_int,
                _value: *mut f64,
            ) -> Status {
                ffi::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Component,
                currentCommunicationPoint: f64,
                communicationStepSize: f64,
                noSetFMUStatePriorToCurrentPoint: c_int,
            ) -> Status {
                ffi::do_step::<M>(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
                ffi::cancel_step::<M>(c)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(c: Component, s: c_int, value: *mut Status) -> Status {
                ffi::get_status::<M>(c, s, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, s: c_int, value: *mut f64) -> Status {
                ffi::get_real_status::<M>(c, s, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Component, s: c_int, value: *mut c_int) -> Status {
                ffi::get_integer_status::<M>(c, s, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, s: c_int, value: *mut c_int) -> Status {
                ffi::get_boolean_status::<M>(c, s, value)
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: Component, s: c_int, value: *mut *const c_char) -> Status {
                ffi::get_string_status::<M>(c, s, value)
            }
        }
        #[allow(unused_imports)]
        pub use __fmi2_exports::*;
    };
}
