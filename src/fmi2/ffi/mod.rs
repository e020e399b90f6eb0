//! The exported FMI 2.0 C functions, Model Exchange and Co-Simulation: thin
//! shims that check pointers, catch panics and hand over to the instance's
//! [`Fmu`] methods (one dynamic call per FMI call; the model was chosen by
//! its GUID and the interface by `fmuType` in `fmi2Instantiate`). Each
//! export's signature is checked at compile time against the `fmi-sys`
//! function type of the same name.
//!
//! This is the only module with `unsafe` code.

#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{self, AssertUnwindSafe};
use std::ptr;
use std::sync::Once;

use fmi_sys::fmi2::*;

use compressor_physics::blocks::table::LOG_CATEGORIES;

use crate::fmi2::instance::{CallKind, CallResult, Category, Fmu, LogSink, Refusal, Status};
use crate::fmi2::machine::{Call, Kind};
use crate::fmi2::registry as models;
use crate::fmi2::snapshot::MAX_STATE_BYTES;
use crate::fmi2::uri;

fn status_code(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

/// A C string for the logger; interior NULs become spaces.
fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

/// Silences the default panic message on stderr. The hook belongs to this
/// library's own copy of std (a cdylib links its own), not to the host's.
fn quiet_panics() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| panic::set_hook(Box::new(|_| {})));
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Tag at the start of every component, cleared when it is freed.
const COMPONENT_TAG: u64 = 0x4353_5553_5045_4e44;

/// What an `fmi2Component` points to: a tag that catches freed or foreign
/// pointers, then the instance of the model its GUID chose.
#[repr(C)]
struct Component {
    tag: u64,
    instance: Box<dyn Fmu>,
}

/// Whether `p` points to a `u64` equal to `tag` (read without making a reference).
///
/// # Safety
/// `p` is NULL or points to at least 8 readable bytes.
unsafe fn tagged(p: *const std::ffi::c_void, tag: u64) -> bool {
    // SAFETY: per the contract, a non-null p has 8 readable bytes; read_unaligned
    // creates no reference and needs no alignment.
    !p.is_null() && unsafe { ptr::read_unaligned(p.cast::<u64>()) } == tag
}

/// # Safety
/// `c` is null or a pointer returned by `fmi2Instantiate`. Callbacks must not
/// re-enter the FMU with the same component while a call is running.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut (dyn Fmu + 'static)> {
    // SAFETY: checked to carry our tag first; then it is a live Component.
    unsafe { tagged(c, COMPONENT_TAG).then(|| &mut *(*c.cast::<Component>()).instance) }
}

/// Runs `body` on the instance behind `c`, turning refusals and panics into
/// statuses and log messages.
fn call(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut (dyn Fmu + 'static)) -> CallResult,
) -> fmi2Status {
    // SAFETY: the importer passes the component fmi2Instantiate returned.
    let Some(inst) = (unsafe { instance(c) }) else {
        return fmi2Status_fmi2Error;
    };
    if inst.logs_calls() {
        inst.log(Status::Ok, Category::Calls, function);
    }
    match panic::catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(())) => fmi2Status_fmi2OK,
        Ok(Err(Refusal { status, message })) => {
            let category = if status >= Status::Error {
                Category::Error
            } else {
                Category::Warning
            };
            inst.log(status, category, &message);
            status_code(status)
        }
        Err(payload) => {
            inst.set_fatal();
            let message = format!("{function}: internal error: {}", panic_text(&*payload));
            let _ = panic::catch_unwind(AssertUnwindSafe(|| {
                inst.log(Status::Fatal, Category::Error, &message)
            }));
            fmi2Status_fmi2Fatal
        }
    }
}

/// Refuses a caller's count above `limit` before any array is touched or
/// anything is allocated for it.
fn check_count(function: &str, name: &str, n: usize, limit: usize, what: &str) -> CallResult {
    if n > limit {
        return Err(Refusal {
            status: Status::Error,
            message: format!("{function}: {name} = {n} exceeds the {limit} {what} of this FMU"),
        });
    }
    Ok(())
}

/// Refuses array lengths no real array can have.
fn check_length<T>(n: usize) -> Result<(), Refusal> {
    if n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) || n > 1 << 32 {
        return Err(Refusal {
            status: Status::Error,
            message: format!("an array length of {n} values is impossible"),
        });
    }
    Ok(())
}

/// # Safety
/// `data` is null only when `n` is 0, else points to `n` readable values.
unsafe fn input<'a, T>(data: *const T, n: usize) -> Result<&'a [T], Refusal> {
    if n == 0 {
        return Ok(&[]);
    }
    check_length::<T>(n)?;
    if data.is_null() {
        return Err(Refusal {
            status: Status::Error,
            message: format!("a NULL array was passed for {n} values"),
        });
    }
    // SAFETY: non-null and, per the FMI contract, n elements long.
    Ok(unsafe { std::slice::from_raw_parts(data, n) })
}

/// # Safety
/// `data` is null only when `n` is 0, else points to `n` writable values.
unsafe fn output<'a, T>(data: *mut T, n: usize) -> Result<&'a mut [T], Refusal> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_length::<T>(n)?;
    if data.is_null() {
        return Err(Refusal {
            status: Status::Error,
            message: format!("a NULL array was passed for {n} values"),
        });
    }
    // SAFETY: non-null and, per the FMI contract, n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(data, n) })
}

/// # Safety
/// `text` is null or a NUL-terminated string.
unsafe fn text(text: fmi2String) -> Option<String> {
    if text.is_null() {
        return None;
    }
    // SAFETY: non-null, NUL-terminated per the FMI contract.
    Some(
        unsafe { CStr::from_ptr(text) }
            .to_string_lossy()
            .into_owned(),
    )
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
                    models::served_guids()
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
        let instance = model.instantiate(&name, kind, sink, loggingOn != 0);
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
        let component = Component {
            tag: COMPONENT_TAG,
            instance,
        };
        Some(Box::into_raw(Box::new(component)).cast::<std::ffi::c_void>())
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
    // SAFETY: the importer passes NULL or a component; a freed one has lost its tag.
    if !unsafe { tagged(c, COMPONENT_TAG) } {
        return;
    }
    // SAFETY: c came from Box::into_raw in fmi2Instantiate and carries its tag.
    let mut boxed = unsafe { Box::from_raw(c.cast::<Component>()) };
    boxed.tag = 0;
    let _ = panic::catch_unwind(AssertUnwindSafe(move || drop(boxed)));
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
        let names: Vec<String> = unsafe { input(categories, nCategories) }?
            .iter()
            // SAFETY: each entry is NULL or a NUL-terminated string.
            .map(|p| unsafe { text(*p) }.unwrap_or_default())
            .collect();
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

/// Values read per `Fmu::get` call by the `fmi2Get*` shims.
const GET_CHUNK: usize = 64;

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
        if vrs.is_empty() {
            // No chunk below: the call's phase is checked all the same.
            return inst.get(function, kind, &[], &mut []);
        }
        // Read through a fixed buffer: nothing is allocated per call.
        let mut buffer = [0.0; GET_CHUNK];
        for (vrs, out) in vrs.chunks(GET_CHUNK).zip(out.chunks_mut(GET_CHUNK)) {
            let values = &mut buffer[..vrs.len()];
            inst.get(function, kind, vrs, values)?;
            for (slot, v) in out.iter_mut().zip(values.iter()) {
                *slot = convert(*v);
            }
        }
        Ok(())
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

const STATE_TAG: u64 = 0x4353_464d_5553_5431;

/// What an `fmi2FMUstate` points to: the instance's bytes behind a tag that
/// catches pointers that are not ours (a best effort: a pointer to freed
/// memory is still the importer's error).
#[repr(C)]
struct SavedState {
    tag: u64,
    bytes: Vec<u8>,
}

/// Checks the tag of `state` before any reference to it is made.
///
/// # Safety
/// `state` is NULL or points to at least 8 readable bytes.
unsafe fn check_state(state: fmi2FMUstate) -> Result<(), Refusal> {
    if state.is_null() {
        return Err(Refusal {
            status: Status::Error,
            message: "the FMU state is NULL".to_string(),
        });
    }
    // SAFETY: non-null with 8 readable bytes per the contract.
    if unsafe { tagged(state, STATE_TAG) } {
        Ok(())
    } else {
        Err(Refusal {
            status: Status::Error,
            message: "the FMU state was not made by this FMU, or was freed".to_string(),
        })
    }
}

/// # Safety
/// `state` is NULL or a pointer made by this library.
unsafe fn saved<'a>(state: fmi2FMUstate) -> Result<&'a SavedState, Refusal> {
    // SAFETY: forwarded contract.
    unsafe { check_state(state) }?;
    // SAFETY: it carries our tag, so it is a live SavedState from new_state.
    Ok(unsafe { &*state.cast::<SavedState>() })
}

/// # Safety
/// As [`saved`]; no other reference to the state is alive.
unsafe fn saved_mut<'a>(state: fmi2FMUstate) -> Result<&'a mut SavedState, Refusal> {
    // SAFETY: forwarded contract.
    unsafe { check_state(state) }?;
    // SAFETY: it carries our tag, so it is a live SavedState from new_state.
    Ok(unsafe { &mut *state.cast::<SavedState>() })
}

fn new_state(bytes: Vec<u8>) -> fmi2FMUstate {
    Box::into_raw(Box::new(SavedState {
        tag: STATE_TAG,
        bytes,
    }))
    .cast()
}

/// # Safety
/// `FMUstate` points to NULL or to a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2GetFMUstate", |inst| {
        let bytes = inst.save()?;
        // SAFETY: FMUstate is a valid out-pointer per the standard.
        let slot = unsafe { FMUstate.as_mut() }.ok_or_else(|| Refusal {
            status: Status::Error,
            message: "fmi2GetFMUstate: FMUstate is NULL".to_string(),
        })?;
        if slot.is_null() {
            *slot = new_state(bytes);
        } else {
            // SAFETY: a non-null *FMUstate is a state returned earlier (reuse).
            unsafe { saved_mut(*slot) }?.bytes = bytes;
        }
        Ok(())
    })
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

/// # Safety
/// `FMUstate` is a state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2SetFMUstate", |inst| {
        // SAFETY: the importer passes a state this library returned.
        let state = unsafe { saved(FMUstate) }?;
        inst.restore(&state.bytes)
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
    call(c, "fmi2FreeFMUstate", |_| {
        // SAFETY: FMUstate is NULL or a valid pointer to a state pointer.
        let Some(slot) = (unsafe { FMUstate.as_mut() }) else {
            return Ok(());
        };
        if !slot.is_null() {
            // SAFETY: refuses anything without our tag (foreign or already freed).
            unsafe { check_state(*slot) }?;
            // SAFETY: a live SavedState from Box::into_raw, freed once: its tag is cleared.
            let mut state = unsafe { Box::from_raw(slot.cast::<SavedState>()) };
            state.tag = 0;
            drop(state);
            *slot = ptr::null_mut();
        }
        Ok(())
    })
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
    call(c, "fmi2SerializedFMUstateSize", |inst| {
        inst.check_phase(Call::SaveState, "fmi2SerializedFMUstateSize")?;
        // SAFETY: the importer passes a state from this library.
        let state = unsafe { saved(FMUstate) }?;
        // SAFETY: size is a valid out-pointer per the standard.
        let out = unsafe { output(size, 1) }?;
        out[0] = state.bytes.len();
        Ok(())
    })
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

/// # Safety
/// `serializedState` has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call(c, "fmi2SerializeFMUstate", |inst| {
        inst.check_phase(Call::SaveState, "fmi2SerializeFMUstate")?;
        // SAFETY: the importer passes a state from this library.
        let state = unsafe { saved(FMUstate) }?;
        if size < state.bytes.len() {
            return Err(Refusal {
                status: Status::Error,
                message: format!(
                    "fmi2SerializeFMUstate: size = {size} is smaller than the state's {} bytes",
                    state.bytes.len()
                ),
            });
        }
        // SAFETY: serializedState has size >= len writable bytes.
        let out = unsafe { output(serializedState.cast::<u8>(), state.bytes.len()) }?;
        out.copy_from_slice(&state.bytes);
        Ok(())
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
    call(c, "fmi2DeSerializeFMUstate", |inst| {
        check_count(
            "fmi2DeSerializeFMUstate",
            "size",
            size,
            MAX_STATE_BYTES,
            "bytes an FMU state can have",
        )?;
        // SAFETY: serializedState holds size bytes per the standard.
        let given = unsafe { input(serializedState.cast::<u8>(), size) }?;
        inst.check_state_bytes(given)?;
        let bytes = given.to_vec();
        // SAFETY: FMUstate is a valid out-pointer per the standard.
        let slot = unsafe { FMUstate.as_mut() }.ok_or_else(|| Refusal {
            status: Status::Error,
            message: "fmi2DeSerializeFMUstate: FMUstate is NULL".to_string(),
        })?;
        if slot.is_null() {
            *slot = new_state(bytes);
        } else {
            // SAFETY: a non-null *FMUstate is a state returned earlier (reuse).
            unsafe { saved_mut(*slot) }?.bytes = bytes;
        }
        Ok(())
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
        let slot = unsafe { fmi2eventInfo.as_mut() }.ok_or_else(|| Refusal {
            status: Status::Error,
            message: "fmi2NewDiscreteStates: fmi2eventInfo is NULL".to_string(),
        })?;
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
        let null = |name: &str| Refusal {
            status: Status::Error,
            message: format!("fmi2CompletedIntegratorStep: {name} is NULL"),
        };
        // SAFETY: valid out-pointers per the standard.
        let (event, terminate) = unsafe { (enterEventMode.as_mut(), terminateSimulation.as_mut()) };
        let event = event.ok_or_else(|| null("enterEventMode"))?;
        let terminate = terminate.ok_or_else(|| null("terminateSimulation"))?;
        let completion = inst.completed_integrator_step()?;
        *event = fmi2Boolean::from(completion.enter_event_mode);
        *terminate = fmi2Boolean::from(completion.terminate);
        Ok(())
    })
}
const _: fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);

#[cfg(test)]
mod tests;
