//! The exported FMI 3.0 C functions, Model Exchange and Co-Simulation (the
//! model is chosen by its instantiation token, the interface by the
//! instantiation function). They serve the same instances as the 2.0
//! functions, with 3.0's state machine ([`Version::Fmi3`]). Every function
//! of `fmi3Functions.h` is exported: those of capabilities these FMUs do
//! not declare (Scheduled Execution, clocks, structural parameters,
//! per-element dependencies, the value types no variable has) refuse with a
//! message saying so. Each export's signature is checked at compile time
//! against the `fmi-sys` function type of the same name.
//!
//! `fmi3Boolean` arrays are read as bytes (any non-zero byte is true): a
//! Rust `bool` must be 0 or 1, and an importer's array is not checked for it.

#![allow(non_snake_case)]

use std::ffi::c_char;
use std::panic;
use std::ptr;

use fmi_sys::fmi3::*;

use super::{
    c_text, category_names, check_count, deserialize_state, free_component, free_state, get_state,
    input, new_component, null, output, quiet_panics, read_converted, serialize_state, set_state,
    state_size, text,
};
use crate::generic::instance::{
    CallKind, CallResult, Category, Fmu, LogSink, Status, NO_EVENT_MODE,
};
use crate::generic::machine::{Call, Kind, Version};
use crate::generic::registry as models;
use crate::generic::status::error;

fn status_code(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        Status::Fatal => fmi3Status_fmi3Fatal,
    }
}

/// Runs `body` on the instance behind `c` (see [`super::call`]): a refusal
/// with `fmi3Error` leaves it Terminated, as the standard prescribes.
#[inline]
fn call(
    c: fmi3Instance,
    function: &str,
    body: impl FnOnce(&mut (dyn Fmu + 'static)) -> CallResult,
) -> fmi3Status {
    status_code(super::call(c, function, body))
}

/// Refuses `nValues` other than `nValueReferences`: every variable of these
/// FMUs is a scalar.
fn check_scalars(function: &str, n_refs: usize, n_values: usize) -> CallResult {
    if n_values != n_refs {
        return Err(error(format!(
            "{function}: nValues = {n_values} differs from nValueReferences = {n_refs}; \
             every variable of this FMU is a scalar"
        )));
    }
    Ok(())
}

// ---------------------------------------------------------------- instantiation

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}
const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);

/// The arguments the three instantiation functions share, as the importer
/// passed them.
struct Request {
    name: fmi3String,
    token: fmi3String,
    resources: fmi3String,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
}

/// What the instantiation functions share: the checked arguments, the
/// logger, and the instance (NULL, with the reason logged, when refused or
/// when `refusal` gives a reason).
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` is NULL or the
/// importer's callback, valid with `environment` for the instance's life.
unsafe fn instantiate(
    function: &str,
    kind: Kind,
    request: Request,
    refusal: Option<String>,
) -> fmi3Instance {
    quiet_panics();
    let Request {
        name,
        token,
        resources,
        logging_on,
        environment,
        log_message,
    } = request;
    let created = panic::catch_unwind(|| {
        // A NULL logger means the importer takes no messages (the standard).
        let log_early = |message: &str| {
            if let Some(logger) = log_message {
                let message = c_text(message);
                // SAFETY: the importer's callback; both strings live across the call.
                unsafe {
                    logger(
                        environment,
                        fmi3Status_fmi3Error,
                        c"logStatusError".as_ptr(),
                        message.as_ptr(),
                    )
                };
            }
        };
        // SAFETY: the strings are NULL or NUL-terminated per the standard.
        let (name, token, resources) = unsafe { (text(name), text(token), text(resources)) };
        let Some(name) = name.filter(|n| !n.trim().is_empty()) else {
            log_early(&format!(
                "{function}: instanceName is NULL or blank; the standard requires a non-empty name"
            ));
            return None;
        };
        let model = match token.as_deref().map(models::by_token) {
            Some(Some(model)) => model,
            Some(None) => {
                log_early(&format!(
                    "{function}: instantiationToken {} does not match this FMU's: this library \
                     serves {}; the modelDescription.xml belongs to another build",
                    token.as_deref().unwrap_or_default(),
                    models::served(Version::Fmi3)
                ));
                return None;
            }
            None => {
                log_early(&format!("{function}: instantiationToken is NULL"));
                return None;
            }
        };
        if let Some(why) = &refusal {
            log_early(&format!("{function}: {why}"));
            return None;
        }
        let sink: LogSink = match log_message {
            Some(logger) => Box::new(move |status, category, message| {
                let category = c_text(category);
                let message = c_text(message);
                // SAFETY: logger and environment come from the importer and
                // stay valid for the instance's life; the strings live across the call.
                unsafe {
                    logger(
                        environment,
                        status_code(status),
                        category.as_ptr(),
                        message.as_ptr(),
                    )
                };
            }),
            None => Box::new(|_, _, _| {}),
        };
        let instance = model.instantiate(&name, (kind, Version::Fmi3), sink, logging_on);
        if instance.logs_calls() {
            let location = resources
                .as_deref()
                .unwrap_or("NULL (this FMU needs no resources)");
            instance.log(
                Status::Ok,
                Category::Calls,
                &format!("{function}: resources at {location}"),
            );
        }
        Some(new_component(instance))
    });
    created.ok().flatten().unwrap_or(ptr::null_mut())
}

/// Creates a Model Exchange instance; NULL when an argument is wrong.
///
/// # Safety
/// Pointers are NULL or valid as the FMI 3.0 standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: forwarded contract.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Kind::ModelExchange,
            Request {
                name: instanceName,
                token: instantiationToken,
                resources: resourcePath,
                logging_on: loggingOn,
                environment: instanceEnvironment,
                log_message: logMessage,
            },
            None,
        )
    }
}
const _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);

/// Creates a Co-Simulation instance; NULL when an argument is wrong. These
/// FMUs have no event mode (`hasEventMode = false`) and no variable for
/// intermediate update.
///
/// # Safety
/// Pointers are NULL or valid as the FMI 3.0 standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let refusal = if eventModeUsed {
        Some(format!("eventModeUsed = true, but {NO_EVENT_MODE}"))
    } else if nRequiredIntermediateVariables != 0 {
        Some(format!(
            "nRequiredIntermediateVariables = {nRequiredIntermediateVariables}, but no variable \
             of this FMU has intermediateUpdate = true (valid: 0)"
        ))
    } else {
        None
    };
    // SAFETY: forwarded contract.
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Kind::CoSimulation,
            Request {
                name: instanceName,
                token: instantiationToken,
                resources: resourcePath,
                logging_on: loggingOn,
                environment: instanceEnvironment,
                log_message: logMessage,
            },
            refusal,
        )
    }
}
const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);

/// Always NULL: these FMUs have no `<ScheduledExecution>` interface.
///
/// # Safety
/// Pointers are NULL or valid as the FMI 3.0 standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    // SAFETY: forwarded contract; the refusal makes it return NULL.
    unsafe {
        instantiate(
            "fmi3InstantiateScheduledExecution",
            Kind::CoSimulation,
            Request {
                name: instanceName,
                token: instantiationToken,
                resources: resourcePath,
                logging_on: loggingOn,
                environment: instanceEnvironment,
                log_message: logMessage,
            },
            Some(
                "this FMU has no Scheduled Execution interface (only ModelExchange and CoSimulation)"
                    .to_string(),
            ),
        )
    }
}
const _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);

/// Frees an instance and everything it owns.
///
/// # Safety
/// `instance` is NULL or an instance of this library, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: the importer passes NULL or an instance it no longer uses.
    unsafe { free_component(instance) }
}
const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);

/// # Safety
/// `categories` points to `nCategories` C strings (or is NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let function = "fmi3SetDebugLogging";
    call(instance, function, |inst| {
        let known = compressor_physics::blocks::table::LOG_CATEGORIES.len();
        check_count(
            function,
            "nCategories",
            nCategories,
            known,
            "log categories",
        )?;
        // SAFETY: the importer passes nCategories valid C strings.
        let names = unsafe { category_names(categories, nCategories) }?;
        inst.set_debug_logging(loggingOn, &names)
    })
}
const _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);

// ---------------------------------------------------------------- phases

/// Sets up the experiment and enters Initialization Mode (2.0's
/// `fmi2SetupExperiment` and `fmi2EnterInitializationMode` in one call).
///
/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    call(instance, "fmi3EnterInitializationMode", |inst| {
        inst.setup_experiment(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        )?;
        inst.enter_initialization_mode()
    })
}
const _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);

/// Leaves Initialization Mode: Event Mode for Model Exchange, Step Mode for
/// Co-Simulation (no event mode).
///
/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}
const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3EnterEventMode", |inst| {
        inst.enter_event_mode()
    })
}
const _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3Terminate", |inst| inst.terminate())
}
const _: fmi3TerminateTYPE = Some(fmi3Terminate);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3Reset", |inst| inst.reset())
}
const _: fmi3ResetTYPE = Some(fmi3Reset);

// ---------------------------------------------------------------- values

/// `fmi3Get*` of `kind`: the counts checked, then the values read as f64
/// and converted with `convert`.
#[allow(clippy::too_many_arguments)]
fn get_values<T>(
    instance: fmi3Instance,
    function: &'static str,
    kind: CallKind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    convert: impl Fn(f64) -> T,
) -> fmi3Status {
    call(instance, function, |inst| {
        check_count(
            function,
            "nValueReferences",
            nvr,
            inst.variable_count(),
            "variables",
        )?;
        check_scalars(function, nvr, n_values)?;
        // SAFETY: vr and values hold nvr elements per the FMI contract.
        let (vrs, out) = unsafe { (input(vr, nvr)?, output(values, nvr)?) };
        read_converted(inst, function, kind, vrs, out, convert)
    })
}

/// `fmi3Set*` of `kind`: the counts checked, then every value converted
/// with `convert` and checked before any is applied.
#[allow(clippy::too_many_arguments)]
fn set_values<T: Copy>(
    instance: fmi3Instance,
    function: &'static str,
    kind: CallKind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> f64,
) -> fmi3Status {
    call(instance, function, |inst| {
        check_count(
            function,
            "nValueReferences",
            nvr,
            inst.variable_count(),
            "variables",
        )?;
        check_scalars(function, nvr, n_values)?;
        // SAFETY: vr and values hold nvr elements per the FMI contract.
        let (vrs, given) = unsafe { (input(vr, nvr)?, input(values, nvr)?) };
        inst.set(function, kind, vrs, &|k| convert(given[k]))
    })
}

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let function = "fmi3GetFloat64";
    // The values are f64 already: read straight into the importer's array.
    call(instance, function, |inst| {
        let n = nValueReferences;
        check_count(
            function,
            "nValueReferences",
            n,
            inst.variable_count(),
            "variables",
        )?;
        check_scalars(function, n, nValues)?;
        // SAFETY: valueReferences and values hold n elements per the FMI contract.
        let (vrs, out) = unsafe { (input(valueReferences, n)?, output(values, n)?) };
        inst.get(function, CallKind::Real, vrs, out)
    })
}
const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    set_values(
        instance,
        "fmi3SetFloat64",
        CallKind::Real,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v,
    )
}
const _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    get_values(
        instance,
        "fmi3GetInt32",
        CallKind::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as fmi3Int32,
    )
}
const _: fmi3GetInt32TYPE = Some(fmi3GetInt32);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    set_values(
        instance,
        "fmi3SetInt32",
        CallKind::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        f64::from,
    )
}
const _: fmi3SetInt32TYPE = Some(fmi3SetInt32);

/// Enumerations (FMI 3.0 reads and writes them as Int64).
///
/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    get_values(
        instance,
        "fmi3GetInt64",
        CallKind::Int64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as fmi3Int64,
    )
}
const _: fmi3GetInt64TYPE = Some(fmi3GetInt64);

/// Enumerations; a value beyond 2^53 in size can be no item and is refused
/// with the value given (it would not convert to f64 exactly).
///
/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    let function = "fmi3SetInt64";
    call(instance, function, |inst| {
        let n = nValueReferences;
        check_count(
            function,
            "nValueReferences",
            n,
            inst.variable_count(),
            "variables",
        )?;
        check_scalars(function, n, nValues)?;
        // SAFETY: valueReferences and values hold n elements per the FMI contract.
        let (vrs, given) = unsafe { (input(valueReferences, n)?, input(values, n)?) };
        if let Some((vr, v)) = vrs
            .iter()
            .zip(given)
            .find(|(_, v)| v.unsigned_abs() > 1 << 53)
        {
            return Err(error(format!(
                "{function}: {v} for value reference {vr} is no enumeration item of this FMU \
                 (every item is an integer of size at most 2^53)"
            )));
        }
        inst.set(function, CallKind::Int64, vrs, &|k| given[k] as f64)
    })
}
const _: fmi3SetInt64TYPE = Some(fmi3SetInt64);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    get_values(
        instance,
        "fmi3GetBoolean",
        CallKind::Boolean,
        valueReferences,
        nValueReferences,
        values.cast::<u8>(),
        nValues,
        |v| u8::from(v != 0.0),
    )
}
const _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    set_values(
        instance,
        "fmi3SetBoolean",
        CallKind::Boolean,
        valueReferences,
        nValueReferences,
        values.cast::<u8>(),
        nValues,
        |v| if v != 0 { 1.0 } else { 0.0 },
    )
}
const _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    get_values(
        instance,
        "fmi3GetString",
        CallKind::String,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |_| ptr::null(),
    )
}
const _: fmi3GetStringTYPE = Some(fmi3GetString);

/// # Safety
/// `valueReferences` and `values` hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    set_values(
        instance,
        "fmi3SetString",
        CallKind::String,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |_| 0.0,
    )
}
const _: fmi3SetStringTYPE = Some(fmi3SetString);

/// The getter and setter of a type no variable of these FMUs has: the
/// counts and phase are checked, and any value reference is refused as
/// being of another type.
macro_rules! absent_type {
    ($get:ident, $get_type:ident, $set:ident, $set_type:ident, $t:ty, $name:literal) => {
        /// No variable of this type: a call with value references is refused.
        ///
        /// # Safety
        /// `valueReferences` and `values` hold `nValueReferences` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            get_values(
                instance,
                stringify!($get),
                CallKind::Absent($name),
                valueReferences,
                nValueReferences,
                values,
                nValues,
                |_| <$t>::default(),
            )
        }
        const _: $get_type = Some($get);

        /// No variable of this type: a call with value references is refused.
        ///
        /// # Safety
        /// `valueReferences` and `values` hold `nValueReferences` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            set_values(
                instance,
                stringify!($set),
                CallKind::Absent($name),
                valueReferences,
                nValueReferences,
                values,
                nValues,
                |_| 0.0,
            )
        }
        const _: $set_type = Some($set);
    };
}

absent_type!(
    fmi3GetFloat32,
    fmi3GetFloat32TYPE,
    fmi3SetFloat32,
    fmi3SetFloat32TYPE,
    fmi3Float32,
    "Float32"
);
absent_type!(
    fmi3GetInt8,
    fmi3GetInt8TYPE,
    fmi3SetInt8,
    fmi3SetInt8TYPE,
    fmi3Int8,
    "Int8"
);
absent_type!(
    fmi3GetUInt8,
    fmi3GetUInt8TYPE,
    fmi3SetUInt8,
    fmi3SetUInt8TYPE,
    fmi3UInt8,
    "UInt8"
);
absent_type!(
    fmi3GetInt16,
    fmi3GetInt16TYPE,
    fmi3SetInt16,
    fmi3SetInt16TYPE,
    fmi3Int16,
    "Int16"
);
absent_type!(
    fmi3GetUInt16,
    fmi3GetUInt16TYPE,
    fmi3SetUInt16,
    fmi3SetUInt16TYPE,
    fmi3UInt16,
    "UInt16"
);
absent_type!(
    fmi3GetUInt32,
    fmi3GetUInt32TYPE,
    fmi3SetUInt32,
    fmi3SetUInt32TYPE,
    fmi3UInt32,
    "UInt32"
);
absent_type!(
    fmi3GetUInt64,
    fmi3GetUInt64TYPE,
    fmi3SetUInt64,
    fmi3SetUInt64TYPE,
    fmi3UInt64,
    "UInt64"
);

/// No Binary variable: a call with value references is refused.
///
/// # Safety
/// The arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    get_values(
        instance,
        "fmi3GetBinary",
        CallKind::Absent("Binary"),
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |_| ptr::null(),
    )
}
const _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);

/// No Binary variable: a call with value references is refused.
///
/// # Safety
/// The arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    set_values(
        instance,
        "fmi3SetBinary",
        CallKind::Absent("Binary"),
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |_| 0.0,
    )
}
const _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);

// ---------------------------------------------------------------- what these FMUs do not have

/// The refusal of a function of a capability these FMUs do not declare.
fn not_provided(instance: fmi3Instance, function: &str, why: &str) -> fmi3Status {
    call(instance, function, |inst| {
        Err(inst.unsupported(function, why))
    })
}

const NO_CLOCKS: &str = "this FMU has no clocks";

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    not_provided(instance, "fmi3GetClock", NO_CLOCKS)
}
const _: fmi3GetClockTYPE = Some(fmi3GetClock);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    not_provided(instance, "fmi3SetClock", NO_CLOCKS)
}
const _: fmi3SetClockTYPE = Some(fmi3SetClock);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    not_provided(instance, "fmi3GetIntervalDecimal", NO_CLOCKS)
}
const _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    not_provided(instance, "fmi3GetIntervalFraction", NO_CLOCKS)
}
const _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *mut fmi3Float64,
) -> fmi3Status {
    not_provided(instance, "fmi3GetShiftDecimal", NO_CLOCKS)
}
const _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    not_provided(instance, "fmi3GetShiftFraction", NO_CLOCKS)
}
const _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *const fmi3Float64,
) -> fmi3Status {
    not_provided(instance, "fmi3SetIntervalDecimal", NO_CLOCKS)
}
const _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    not_provided(instance, "fmi3SetIntervalFraction", NO_CLOCKS)
}
const _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *const fmi3Float64,
) -> fmi3Status {
    not_provided(instance, "fmi3SetShiftDecimal", NO_CLOCKS)
}
const _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    not_provided(instance, "fmi3SetShiftFraction", NO_CLOCKS)
}
const _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    not_provided(
        instance,
        "fmi3ActivateModelPartition",
        "this FMU has no Scheduled Execution interface",
    )
}
const _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);

const NO_STRUCTURAL_PARAMETERS: &str = "this FMU has no structural parameters";

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    not_provided(
        instance,
        "fmi3EnterConfigurationMode",
        NO_STRUCTURAL_PARAMETERS,
    )
}
const _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    not_provided(
        instance,
        "fmi3ExitConfigurationMode",
        NO_STRUCTURAL_PARAMETERS,
    )
}
const _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);

const NO_ELEMENT_DEPENDENCIES: &str =
    "providesPerElementDependencies is false; the dependencies are in <ModelStructure>";

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    not_provided(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        NO_ELEMENT_DEPENDENCIES,
    )
}
const _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);

/// # Safety
/// Never dereferences its arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    not_provided(
        instance,
        "fmi3GetVariableDependencies",
        NO_ELEMENT_DEPENDENCIES,
    )
}
const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    not_provided(
        instance,
        "fmi3EvaluateDiscreteStates",
        "providesEvaluateDiscreteStates is false",
    )
}
const _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);

// ---------------------------------------------------------------- FMU state

/// # Safety
/// `FMUState` points to NULL or to a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, "fmi3GetFMUState", |inst| {
        // SAFETY: FMUState is a valid out-pointer per the standard.
        unsafe { get_state(inst, "fmi3GetFMUState", FMUState) }
    })
}
const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);

/// # Safety
/// `FMUState` is a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    call(instance, "fmi3SetFMUState", |inst| {
        // SAFETY: the importer passes a state this library returned.
        unsafe { set_state(inst, FMUState) }
    })
}
const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);

/// # Safety
/// `FMUState` points to NULL or to a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: FMUState is NULL or a valid pointer to a state pointer.
    call(instance, "fmi3FreeFMUState", |_| unsafe {
        free_state(FMUState)
    })
}
const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);

/// # Safety
/// `FMUState` is a state from this library; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let function = "fmi3SerializedFMUStateSize";
    // SAFETY: the importer passes a state from this library and an out-pointer.
    call(instance, function, |inst| unsafe {
        state_size(inst, function, FMUState, size)
    })
}
const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);

/// # Safety
/// `FMUState` is a state from this library; `serializedState` has `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let function = "fmi3SerializeFMUState";
    // SAFETY: a state from this library and size writable bytes.
    call(instance, function, |inst| unsafe {
        serialize_state(inst, function, FMUState, serializedState, size)
    })
}
const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);

/// # Safety
/// `serializedState` holds `size` readable bytes; `FMUState` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let function = "fmi3DeserializeFMUState";
    // SAFETY: size readable bytes and a valid out-pointer per the standard.
    call(instance, function, |inst| unsafe {
        deserialize_state(inst, function, serializedState, size, FMUState)
    })
}
const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);

// ---------------------------------------------------------------- derivatives

/// The four arrays of a directional or adjoint derivative, checked: `nSeed`
/// must be `seeds` and `nSensitivity` must be `sensitivities` (scalars).
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn derivative_arrays<'a>(
    inst: &dyn Fmu,
    function: &str,
    (unknowns, n_unknowns): (*const fmi3ValueReference, usize),
    (knowns, n_knowns): (*const fmi3ValueReference, usize),
    (seed, n_seed, seeds): (*const fmi3Float64, usize, usize),
    (sensitivity, n_sensitivity, sensitivities): (*mut fmi3Float64, usize, usize),
) -> CallResult<(&'a [u32], &'a [u32], &'a [f64], &'a mut [f64])> {
    let count = inst.variable_count();
    check_count(function, "nUnknowns", n_unknowns, count, "variables")?;
    check_count(function, "nKnowns", n_knowns, count, "variables")?;
    for (name, n, expected) in [
        ("nSeed", n_seed, seeds),
        ("nSensitivity", n_sensitivity, sensitivities),
    ] {
        if n != expected {
            return Err(error(format!(
                "{function}: {name} = {n}, but {expected} values are needed (every variable is a scalar)"
            )));
        }
    }
    // SAFETY: the arrays hold the counts given per the standard (checked above).
    unsafe {
        Ok((
            input(unknowns, n_unknowns)?,
            input(knowns, n_knowns)?,
            input(seed, n_seed)?,
            output(sensitivity, n_sensitivity)?,
        ))
    }
}

/// # Safety
/// The arrays hold the counts given, as in the standard.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let function = "fmi3GetDirectionalDerivative";
    call(instance, function, |inst| {
        let (unknowns, knowns, seed, out) = derivative_arrays(
            inst,
            function,
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed, nKnowns),
            (sensitivity, nSensitivity, nUnknowns),
        )?;
        inst.directional_derivative(unknowns, knowns, seed, out)
    })
}
const _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);

/// # Safety
/// The arrays hold the counts given, as in the standard.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let function = "fmi3GetAdjointDerivative";
    call(instance, function, |inst| {
        let (unknowns, knowns, seed, out) = derivative_arrays(
            inst,
            function,
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed, nUnknowns),
            (sensitivity, nSensitivity, nKnowns),
        )?;
        inst.adjoint_derivative(unknowns, knowns, seed, out)
    })
}
const _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);

/// # Safety
/// The arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let function = "fmi3GetOutputDerivatives";
    call(instance, function, |inst| {
        let n = nValueReferences;
        check_count(
            function,
            "nValueReferences",
            n,
            inst.variable_count(),
            "variables",
        )?;
        check_scalars(function, n, nValues)?;
        // SAFETY: the three arrays hold n elements per the standard.
        let (vrs, orders, out) = unsafe {
            (
                input(valueReferences, n)?,
                input(orders, n)?,
                output(values, n)?,
            )
        };
        inst.get_output_derivatives(vrs, orders, out)
    })
}
const _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);

// ---------------------------------------------------------------- Co-Simulation

/// One communication step. These FMUs always reach the end of the step
/// (no early return), ask for no event and never for the end of the run.
///
/// # Safety
/// The four out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let function = "fmi3DoStep";
    call(instance, function, |inst| {
        // Checked before the step, so that a NULL never leaves it half reported.
        // SAFETY: valid out-pointers per the standard (NULL refused).
        let (event, terminate, early, last) = unsafe {
            (
                eventHandlingNeeded.cast::<u8>().as_mut(),
                terminateSimulation.cast::<u8>().as_mut(),
                earlyReturn.cast::<u8>().as_mut(),
                lastSuccessfulTime.as_mut(),
            )
        };
        let event = event.ok_or_else(|| null(function, "eventHandlingNeeded"))?;
        let terminate = terminate.ok_or_else(|| null(function, "terminateSimulation"))?;
        let early = early.ok_or_else(|| null(function, "earlyReturn"))?;
        let last = last.ok_or_else(|| null(function, "lastSuccessfulTime"))?;
        inst.do_step(currentCommunicationPoint, communicationStepSize)?;
        *event = 0;
        *terminate = 0;
        *early = 0;
        *last = inst.current_time();
        Ok(())
    })
}
const _: fmi3DoStepTYPE = Some(fmi3DoStep);

/// Refused: without event mode a Co-Simulation instance never leaves Step Mode.
///
/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    let function = "fmi3EnterStepMode";
    call(instance, function, |inst| {
        if inst.kind() == Kind::CoSimulation {
            return Err(inst.unsupported(function, NO_EVENT_MODE));
        }
        // A Model Exchange instance: refused as a call of the other interface.
        inst.check_phase(Call::EnterStepMode, function)
    })
}
const _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);

// ---------------------------------------------------------------- Model Exchange

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    call(instance, "fmi3SetTime", |inst| inst.set_time(time))
}
const _: fmi3SetTimeTYPE = Some(fmi3SetTime);

/// # Safety
/// `continuousStates` holds `nContinuousStates` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let function = "fmi3SetContinuousStates";
    call(instance, function, |inst| {
        let n = nContinuousStates;
        check_count(
            function,
            "nContinuousStates",
            n,
            inst.state_count(),
            "continuous states",
        )?;
        // SAFETY: continuousStates holds n values per the standard (n checked above).
        let values = unsafe { input(continuousStates, n) }?;
        inst.set_continuous_states(values)
    })
}
const _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);

/// Runs `body` on the `n` writable values at `out`, after the count is
/// checked against the number of continuous states.
fn with_states_out(
    instance: fmi3Instance,
    function: &'static str,
    out: *mut fmi3Float64,
    n: usize,
    body: impl FnOnce(&mut dyn Fmu, &mut [f64]) -> CallResult,
) -> fmi3Status {
    call(instance, function, |inst| {
        check_count(
            function,
            "nContinuousStates",
            n,
            inst.state_count(),
            "continuous states",
        )?;
        // SAFETY: out holds n writable values per the standard (n checked above).
        let values = unsafe { output(out, n) }?;
        body(inst, values)
    })
}

/// # Safety
/// `continuousStates` has room for `nContinuousStates` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_states_out(
        instance,
        "fmi3GetContinuousStates",
        continuousStates,
        nContinuousStates,
        |i, v| i.get_continuous_states(v),
    )
}
const _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);

/// # Safety
/// `derivatives` has room for `nContinuousStates` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_states_out(
        instance,
        "fmi3GetContinuousStateDerivatives",
        derivatives,
        nContinuousStates,
        |i, v| i.get_derivatives(v),
    )
}
const _: fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);

/// # Safety
/// `nominals` has room for `nContinuousStates` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_states_out(
        instance,
        "fmi3GetNominalsOfContinuousStates",
        nominals,
        nContinuousStates,
        |i, v| i.get_nominals(v),
    )
}
const _: fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);

/// # Safety
/// `eventIndicators` has room for `nEventIndicators` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    // No block of this library has event indicators: nothing is written,
    // and a count above 0 is refused by the instance.
    call(instance, "fmi3GetEventIndicators", |inst| {
        inst.get_event_indicators(nEventIndicators)
    })
}
const _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);

/// The count `pick` chooses of the instance's (states, event indicators).
fn number(
    instance: fmi3Instance,
    function: &'static str,
    out: *mut usize,
    pick: fn((usize, usize)) -> usize,
) -> fmi3Status {
    call(instance, function, |inst| {
        let numbers = inst.numbers(function)?;
        // SAFETY: a valid out-pointer per the standard (NULL refused).
        let slot = unsafe { out.as_mut() }.ok_or_else(|| null(function, "the count"))?;
        *slot = pick(numbers);
        Ok(())
    })
}

/// # Safety
/// `nContinuousStates` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    number(
        instance,
        "fmi3GetNumberOfContinuousStates",
        nContinuousStates,
        |(states, _)| states,
    )
}
const _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);

/// # Safety
/// `nEventIndicators` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    number(
        instance,
        "fmi3GetNumberOfEventIndicators",
        nEventIndicators,
        |(_, indicators)| indicators,
    )
}
const _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3EnterContinuousTimeMode", |inst| {
        inst.enter_continuous_time_mode()
    })
}
const _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);

/// # Safety
/// The six out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let function = "fmi3UpdateDiscreteStates";
    call(instance, function, |inst| {
        let flag = |p: *mut fmi3Boolean, name: &str| {
            // SAFETY: a valid out-pointer per the standard (NULL refused).
            unsafe { p.cast::<u8>().as_mut() }.ok_or_else(|| null(function, name))
        };
        let need = flag(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?;
        let terminate = flag(terminateSimulation, "terminateSimulation")?;
        let nominals = flag(
            nominalsOfContinuousStatesChanged,
            "nominalsOfContinuousStatesChanged",
        )?;
        let values = flag(
            valuesOfContinuousStatesChanged,
            "valuesOfContinuousStatesChanged",
        )?;
        let defined = flag(nextEventTimeDefined, "nextEventTimeDefined")?;
        // SAFETY: a valid out-pointer per the standard (NULL refused).
        let next =
            unsafe { nextEventTime.as_mut() }.ok_or_else(|| null(function, "nextEventTime"))?;
        let info = inst.new_discrete_states()?;
        *need = 0;
        *terminate = 0;
        *nominals = 0;
        *values = 0;
        *defined = u8::from(info.next_time_event.is_some());
        *next = info.next_time_event.unwrap_or(0.0);
        Ok(())
    })
}
const _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);

/// # Safety
/// `enterEventMode` and `terminateSimulation` are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let function = "fmi3CompletedIntegratorStep";
    call(instance, function, |inst| {
        // SAFETY: valid out-pointers per the standard (NULL refused).
        let (event, terminate) = unsafe {
            (
                enterEventMode.cast::<u8>().as_mut(),
                terminateSimulation.cast::<u8>().as_mut(),
            )
        };
        let event = event.ok_or_else(|| null(function, "enterEventMode"))?;
        let terminate = terminate.ok_or_else(|| null(function, "terminateSimulation"))?;
        let completion = inst.completed_integrator_step()?;
        *event = u8::from(completion.enter_event_mode);
        *terminate = u8::from(completion.terminate);
        Ok(())
    })
}
const _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);

#[cfg(test)]
mod tests;
