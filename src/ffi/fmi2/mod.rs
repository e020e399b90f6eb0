//! The exported FMI 2.0 C functions, Model Exchange and Co-Simulation (the
//! model is chosen by its GUID and the interface by `fmuType` in
//! `fmi2Instantiate`). Each export's signature is checked at compile time
//! against the `fmi-sys` function type of the same name.

#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::c_char;
use std::panic;
use std::ptr;

use fmi_sys::fmi2::*;

use compressor_physics::blocks::table::LOG_CATEGORIES;

use super::{
    c_text, category_names, check_count, deserialize_state, free_component, free_state, get_state,
    input, new_component, null, output, quiet_panics, read_converted, serialize_state, set_state,
    state_size, text, uri,
};
use crate::generic::instance::{CallKind, CallResult, Category, Fmu, LogSink, Status};
use crate::generic::machine::{Kind, Version};
use crate::generic::registry as models;

fn status_code(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

/// Runs `body` on the instance behind `c` (see [`super::call`]).
#[inline]
fn call(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut (dyn Fmu + 'static)) -> CallResult,
) -> fmi2Status {
    status_code(super::call(c, function, body))
}

// ---------------------------------------------------------------- common

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

/// Creates an instance; NULL when a required argument is missing or wrong.
///
/// # Safety
/// Pointers are NULL or valid as the FMI 2.0 standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    quiet_panics();
    let created = panic::catch_unwind(|| {
        // SAFETY: functions is NULL or points to the importer's callbacks.
        let callbacks = unsafe { functions.as_ref() }?;
        let logger = callbacks.logger?;
        let environment = callbacks.componentEnvironment;
        // SAFETY: the strings are NULL or NUL-terminated per the standard.
        let (name, guid, resources) =
            unsafe { (text(instanceName), text(fmuGUID), text(fmuResourceLocation)) };
        let shown_name = c_text(name.as_deref().unwrap_or("?"));
        let log_early = |message: &str| {
            let message = c_text(message);
            // SAFETY: logger comes from the importer; "%s" takes one string.
            unsafe {
                logger(
                    environment,
                    shown_name.as_ptr(),
                    fmi2Status_fmi2Error,
                    c"logStatusError".as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            };
        };
        let Some(name) = name else {
            log_early("fmi2Instantiate: instanceName is NULL");
            return None;
        };
        let model = match guid.as_deref().map(models::by_guid) {
            Some(Some(model)) => model,
            Some(None) => {
                log_early(&format!(
                    "fmi2Instantiate: GUID {} does not match this FMU's: this library serves {}; the modelDescription.xml belongs to another build",
                    guid.as_deref().unwrap_or_default(),
                    models::served(Version::Fmi2)
                ));
                return None;
            }
            None => {
                log_early("fmi2Instantiate: fmuGUID is NULL");
                return None;
            }
        };
        let kind = match fmuType {
            t if t == fmi2Type_fmi2ModelExchange => Kind::ModelExchange,
            t if t == fmi2Type_fmi2CoSimulation => Kind::CoSimulation,
            other => {
                log_early(&format!(
                    "fmi2Instantiate: fmuType = {other} is neither fmi2ModelExchange ({fmi2Type_fmi2ModelExchange}) nor fmi2CoSimulation ({fmi2Type_fmi2CoSimulation})"
                ));
                return None;
            }
        };
        let instance_name = c_text(&name);
        let sink: LogSink = Box::new(move |status, category, message| {
            let category = c_text(category);
            let message = c_text(message);
            // SAFETY: logger and environment come from the importer and stay
            // valid for the instance's life; "%s" takes exactly one string.
            unsafe {
                logger(
                    environment,
                    instance_name.as_ptr(),
                    status_code(status),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            };
        });
        let instance = model.instantiate(&name, (kind, Version::Fmi2), sink, loggingOn != 0);
        if instance.logs_calls() {
            let location =
                resources
                    .as_deref()
                    .map_or("NULL".to_string(), |r| match uri::resource_path(r) {
                        Some(path) => format!("{r} (directory {})", path.display()),
                        None => format!("{r} (not a file URI; this FMU needs no resources)"),
                    });
            instance.log(
                Status::Ok,
                Category::Calls,
                &format!("fmi2Instantiate: resources at {location}"),
            );
        }
        Some(new_component(instance))
    });
    created.ok().flatten().unwrap_or(ptr::null_mut())
}
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

/// Frees an instance and everything it owns.
///
/// # Safety
/// `c` is NULL or an instance from `fmi2Instantiate`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: the importer passes NULL or a component it no longer uses.
    unsafe { free_component(c) }
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

/// # Safety
/// `categories` points to `nCategories` C strings (or is NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call(c, "fmi2SetDebugLogging", |inst| {
        let known = LOG_CATEGORIES.len();
        check_count(
            "fmi2SetDebugLogging",
            "nCategories",
            nCategories,
            known,
            "log categories",
        )?;
        // SAFETY: the importer passes nCategories valid C strings.
        let names = unsafe { category_names(categories, nCategories) }?;
        inst.set_debug_logging(loggingOn != 0, &names)
    })
}
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode()
    })
}
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", |inst| inst.terminate())
}
const _: fmi2TerminateTYPE = Some(fmi2Terminate);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", |inst| inst.reset())
}
const _: fmi2ResetTYPE = Some(fmi2Reset);

// ---------------------------------------------------------------- values

/// Reads values as f64 and converts them with `convert`.
fn get_values<T>(
    c: fmi2Component,
    function: &'static str,
    kind: CallKind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(f64) -> T,
) -> fmi2Status {
    call(c, function, |inst| {
        check_count(function, "nvr", nvr, inst.variable_count(), "variables")?;
        // SAFETY: vr and value hold nvr elements per the FMI contract.
        let (vrs, out) = unsafe { (input(vr, nvr)?, output(value, nvr)?) };
        read_converted(inst, function, kind, vrs, out, convert)
    })
}

fn set_values<T: Copy>(
    c: fmi2Component,
    function: &'static str,
    kind: CallKind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> f64,
) -> fmi2Status {
    call(c, function, |inst| {
        check_count(function, "nvr", nvr, inst.variable_count(), "variables")?;
        // SAFETY: vr and value hold nvr elements per the FMI contract.
        let (vrs, given) = unsafe { (input(vr, nvr)?, input(value, nvr)?) };
        inst.set(function, kind, vrs, &|k| convert(given[k]))
    })
}

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let function = "fmi2GetReal";
    // The values are f64 already: read straight into the importer's array.
    call(c, function, |inst| {
        check_count(function, "nvr", nvr, inst.variable_count(), "variables")?;
        // SAFETY: vr and value hold nvr elements per the FMI contract.
        let (vrs, out) = unsafe { (input(vr, nvr)?, output(value, nvr)?) };
        inst.get(function, CallKind::Real, vrs, out)
    })
}
const _: fmi2GetRealTYPE = Some(fmi2GetReal);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(
        c,
        "fmi2GetInteger",
        CallKind::Integer,
        vr,
        nvr,
        value,
        |v| v as fmi2Integer,
    )
}
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(
        c,
        "fmi2GetBoolean",
        CallKind::Boolean,
        vr,
        nvr,
        value,
        |v| fmi2Boolean::from(v != 0.0),
    )
}
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get_values(c, "fmi2GetString", CallKind::String, vr, nvr, value, |_| {
        ptr::null()
    })
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", CallKind::Real, vr, nvr, value, |v| v)
}
const _: fmi2SetRealTYPE = Some(fmi2SetReal);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(
        c,
        "fmi2SetInteger",
        CallKind::Integer,
        vr,
        nvr,
        value,
        f64::from,
    )
}
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(
        c,
        "fmi2SetBoolean",
        CallKind::Boolean,
        vr,
        nvr,
        value,
        |v| {
            if v != 0 {
                1.0
            } else {
                0.0
            }
        },
    )
}
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

/// # Safety
/// `vr` and `value` point to `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_values(c, "fmi2SetString", CallKind::String, vr, nvr, value, |_| {
        0.0
    })
}
const _: fmi2SetStringTYPE = Some(fmi2SetString);

// ---------------------------------------------------------------- FMU state

/// # Safety
/// `FMUstate` points to NULL or to a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2GetFMUstate", |inst| {
        // SAFETY: FMUstate is a valid out-pointer per the standard.
        unsafe { get_state(inst, "fmi2GetFMUstate", FMUstate) }
    })
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

/// # Safety
/// `FMUstate` is a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2SetFMUstate", |inst| {
        // SAFETY: the importer passes a state this library returned.
        unsafe { set_state(inst, FMUstate) }
    })
}
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

/// # Safety
/// `FMUstate` points to NULL or to a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // Freeing states stays allowed in every phase, Fatal included.
    // SAFETY: FMUstate is NULL or a valid pointer to a state pointer.
    call(c, "fmi2FreeFMUstate", |_| unsafe { free_state(FMUstate) })
}
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

/// # Safety
/// `FMUstate` is a state from this library; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let function = "fmi2SerializedFMUstateSize";
    // SAFETY: the importer passes a state from this library and an out-pointer.
    call(c, function, |inst| unsafe {
        state_size(inst, function, FMUstate, size)
    })
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

/// # Safety
/// `FMUstate` is a state from this library; `serializedState` has `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let function = "fmi2SerializeFMUstate";
    call(c, function, |inst| {
        // SAFETY: a state from this library and size writable bytes.
        unsafe { serialize_state(inst, function, FMUstate, serializedState.cast(), size) }
    })
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

/// # Safety
/// `serializedState` holds `size` readable bytes; `FMUstate` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let function = "fmi2DeSerializeFMUstate";
    call(c, function, |inst| {
        // SAFETY: size readable bytes and a valid out-pointer per the standard.
        unsafe { deserialize_state(inst, function, serializedState.cast(), size, FMUstate) }
    })
}
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

// ---------------------------------------------------------------- derivatives

/// # Safety
/// Arrays hold `nUnknown` and `nKnown` elements as in the standard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let function = "fmi2GetDirectionalDerivative";
    call(c, function, |inst| {
        let count = inst.variable_count();
        check_count(function, "nUnknown", nUnknown, count, "variables")?;
        check_count(function, "nKnown", nKnown, count, "variables")?;
        // SAFETY: the arrays hold nUnknown and nKnown elements per the standard.
        let (unknowns, knowns, seed, out) = unsafe {
            (
                input(vUnknown_ref, nUnknown)?,
                input(vKnown_ref, nKnown)?,
                input(dvKnown, nKnown)?,
                output(dvUnknown, nUnknown)?,
            )
        };
        inst.directional_derivative(unknowns, knowns, seed, out)
    })
}
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

/// # Safety
/// Arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetRealInputDerivatives", |inst| {
        check_count(
            "fmi2SetRealInputDerivatives",
            "nvr",
            nvr,
            inst.variable_count(),
            "variables",
        )?;
        // SAFETY: the three arrays hold nvr elements per the standard.
        let (vrs, orders, values) =
            unsafe { (input(vr, nvr)?, input(order, nvr)?, input(value, nvr)?) };
        inst.set_input_derivatives(vrs, orders, values)
    })
}
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

/// # Safety
/// Arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let function = "fmi2GetRealOutputDerivatives";
    call(c, function, |inst| {
        check_count(function, "nvr", nvr, inst.variable_count(), "variables")?;
        // SAFETY: the three arrays hold nvr elements per the standard.
        let (vrs, orders, out) =
            unsafe { (input(vr, nvr)?, input(order, nvr)?, output(value, nvr)?) };
        inst.get_output_derivatives(vrs, orders, out)
    })
}
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

// ---------------------------------------------------------------- stepping

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2DoStep", |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}
const _: fmi2DoStepTYPE = Some(fmi2DoStep);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2CancelStep", |inst| {
        Err(inst.unsupported(
            "fmi2CancelStep",
            "steps are synchronous (canRunAsynchronuously is false)",
        ))
    })
}
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    call(c, "fmi2GetStatus", |inst| {
        Err(inst.unsupported("fmi2GetStatus", "steps are synchronous and never pending"))
    })
}
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetRealStatus", |inst| {
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return Err(inst.unsupported(
                "fmi2GetRealStatus",
                "only fmi2LastSuccessfulTime is a Real status",
            ));
        }
        let time = inst.last_successful_time()?;
        // SAFETY: value is a valid out-pointer per the standard.
        unsafe { output(value, 1) }?[0] = time;
        Ok(())
    })
}
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2GetIntegerStatus", |inst| {
        Err(inst.unsupported("fmi2GetIntegerStatus", "FMI 2.0 defines no Integer status"))
    })
}
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2GetBooleanStatus", |inst| {
        if s != fmi2StatusKind_fmi2Terminated {
            return Err(inst.unsupported(
                "fmi2GetBooleanStatus",
                "only fmi2Terminated is a Boolean status",
            ));
        }
        let terminated = inst.terminated()?;
        // SAFETY: value is a valid out-pointer per the standard.
        unsafe { output(value, 1) }?[0] = fmi2Boolean::from(terminated);
        Ok(())
    })
}
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    call(c, "fmi2GetStringStatus", |inst| {
        Err(inst.unsupported(
            "fmi2GetStringStatus",
            "steps are synchronous and never pending",
        ))
    })
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

// ---------------------------------------------------------------- Model Exchange

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call(c, "fmi2SetTime", |inst| inst.set_time(time))
}
const _: fmi2SetTimeTYPE = Some(fmi2SetTime);

/// The `nx` states at `x`, after the count is checked against the FMU's.
///
/// # Safety
/// `x` holds `nx` readable values.
unsafe fn with_states<'a>(
    function: &str,
    inst: &dyn Fmu,
    x: *const fmi2Real,
    nx: usize,
) -> CallResult<&'a [f64]> {
    check_count(function, "nx", nx, inst.state_count(), "continuous states")?;
    // SAFETY: x holds nx values per the standard (nx checked above).
    unsafe { input(x, nx) }
}

/// # Safety
/// `x` holds `nx` readable values.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let function = "fmi2SetContinuousStates";
    call(c, function, |inst| {
        // SAFETY: x holds nx values per the standard.
        let values = unsafe { with_states(function, inst, x, nx) }?;
        inst.set_continuous_states(values)
    })
}
const _: fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);

/// Runs `body` on the `nx` writable values at `out`, after the count is
/// checked against `limit`.
fn with_output(
    c: fmi2Component,
    function: &'static str,
    out: *mut fmi2Real,
    n: usize,
    name: &'static str,
    limit: impl Fn(&dyn Fmu) -> usize,
    body: impl FnOnce(&mut dyn Fmu, &mut [f64]) -> CallResult,
) -> fmi2Status {
    call(c, function, |inst| {
        check_count(function, name, n, limit(inst), "continuous states")?;
        // SAFETY: out holds n writable values per the standard (n checked above).
        let values = unsafe { output(out, n) }?;
        body(inst, values)
    })
}

/// # Safety
/// `x` has room for `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_output(
        c,
        "fmi2GetContinuousStates",
        x,
        nx,
        "nx",
        |i| i.state_count(),
        |i, v| i.get_continuous_states(v),
    )
}
const _: fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);

/// # Safety
/// `derivatives` has room for `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_output(
        c,
        "fmi2GetDerivatives",
        derivatives,
        nx,
        "nx",
        |i| i.state_count(),
        |i, v| i.get_derivatives(v),
    )
}
const _: fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);

/// # Safety
/// `x_nominal` has room for `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_output(
        c,
        "fmi2GetNominalsOfContinuousStates",
        x_nominal,
        nx,
        "nx",
        |i| i.state_count(),
        |i, v| i.get_nominals(v),
    )
}
const _: fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);

/// # Safety
/// `eventIndicators` has room for `ni` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // No block of this library has event indicators: nothing is written,
    // and a count above 0 is refused by the instance.
    call(c, "fmi2GetEventIndicators", |inst| {
        inst.get_event_indicators(ni)
    })
}
const _: fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterEventMode", |inst| inst.enter_event_mode())
}
const _: fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);

/// # Safety
/// `fmi2eventInfo` points to a writable `fmi2EventInfo`.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    call(c, "fmi2NewDiscreteStates", |inst| {
        // SAFETY: a valid out-pointer per the standard.
        let slot = unsafe { fmi2eventInfo.as_mut() }
            .ok_or_else(|| null("fmi2NewDiscreteStates", "fmi2eventInfo"))?;
        let info = inst.new_discrete_states()?;
        *slot = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: fmi2Boolean::from(info.next_time_event.is_some()),
            nextEventTime: info.next_time_event.unwrap_or(0.0),
        };
        Ok(())
    })
}
const _: fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);

/// # Safety
/// `c` is an instance from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterContinuousTimeMode", |inst| {
        inst.enter_continuous_time_mode()
    })
}
const _: fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);

/// # Safety
/// `enterEventMode` and `terminateSimulation` are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2CompletedIntegratorStep", |inst| {
        let function = "fmi2CompletedIntegratorStep";
        // SAFETY: valid out-pointers per the standard.
        let (event, terminate) = unsafe { (enterEventMode.as_mut(), terminateSimulation.as_mut()) };
        let event = event.ok_or_else(|| null(function, "enterEventMode"))?;
        let terminate = terminate.ok_or_else(|| null(function, "terminateSimulation"))?;
        let completion = inst.completed_integrator_step()?;
        *event = fmi2Boolean::from(completion.enter_event_mode);
        *terminate = fmi2Boolean::from(completion.terminate);
        Ok(())
    })
}
const _: fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);

#[cfg(test)]
mod tests;
