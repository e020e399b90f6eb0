//! The exported FMI 2.0 C functions: thin shims that check pointers, catch
//! panics and hand over to the instance's [`Fmu`] methods (one dynamic call
//! per FMI call; the model was chosen by its GUID in `fmi2Instantiate`). Each export's signature is checked at
//! compile time against the `fmi-sys` function type of the same name.
//!
//! This is the only module with `unsafe` code.

#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{self, AssertUnwindSafe};
use std::ptr;
use std::sync::Once;

use fmi_sys::fmi2::*;

use crate::fmi2::instance::{CallResult, Category, Fmu, LogSink, Refusal, Status};
use crate::fmi2::machine::Call;
use crate::fmi2::models;
use crate::fmi2::snapshot::MAX_STATE_BYTES;
use crate::fmi2::table::{CallKind, LOG_CATEGORIES};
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
        if fmuType != fmi2Type_fmi2CoSimulation {
            log_early("fmi2Instantiate: this FMU supports Co-Simulation only, not Model Exchange");
            return None;
        }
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
        let instance = (model.instantiate)(&name, sink, loggingOn != 0);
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
/// Arrays as in the standard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetDirectionalDerivative", |inst| {
        Err(inst.unsupported(
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative is false",
        ))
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

#[cfg(test)]
mod tests {
    //! The exported functions called through their C signatures, in-process.

    use std::ffi::CString;
    use std::sync::{Mutex, Once};

    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::fmi2::machine::Phase;
    use crate::fmi2::variables::{self, Causality, ValueType};

    static MESSAGES: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

    struct Capture;

    impl log::Log for Capture {
        fn enabled(&self, _: &log::Metadata) -> bool {
            true
        }
        fn log(&self, record: &log::Record) {
            if let Ok(mut m) = MESSAGES.lock() {
                m.push((record.target().to_string(), record.args().to_string()));
            }
        }
        fn flush(&self) {}
    }

    fn messages_of(name: &str) -> Vec<String> {
        MESSAGES
            .lock()
            .unwrap()
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, m)| m.clone())
            .collect()
    }

    fn instantiate(name: &str) -> fmi2Component {
        static LOGGER: Once = Once::new();
        LOGGER.call_once(|| {
            let _ = log::set_logger(&Capture);
            log::set_max_level(log::LevelFilter::Trace);
        });
        let callbacks = Box::leak(Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        }));
        let name = CString::new(name).unwrap();
        let guid = CString::new(crate::fmi2::GUID).unwrap();
        // SAFETY: NUL-terminated strings; the callbacks are leaked, so they outlive the instance.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        // fmi2Instantiate silenced panic messages process-wide: restore them
        // for the test harness.
        static HOOK: Once = Once::new();
        HOOK.call_once(|| drop(std::panic::take_hook()));
        c
    }

    fn started(name: &str) -> fmi2Component {
        let c = instantiate(name);
        // SAFETY: c is a live instance.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status_fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
        }
        c
    }

    #[test]
    fn caller_counts_are_checked_before_any_array_is_touched() {
        let c = started("counts");
        let vr = [1u32];
        let mut out = [0.0f64];
        let ints = [8];
        let mut bytes = [0u8; 8];
        let mut state: fmi2FMUstate = ptr::null_mut();
        for n in [variables::table().len() + 1, 1 << 32, usize::MAX] {
            // SAFETY: the arrays hold one element; the count is refused before they are read.
            unsafe {
                assert_eq!(
                    fmi2GetReal(c, vr.as_ptr(), n, out.as_mut_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetReal(c, vr.as_ptr(), n, out.as_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetInteger(c, vr.as_ptr(), n, ints.as_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetRealInputDerivatives(c, vr.as_ptr(), n, ints.as_ptr(), out.as_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetDebugLogging(c, 1, n, ptr::null()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2DeSerializeFMUstate(c, bytes.as_mut_ptr().cast(), n, &mut state),
                    fmi2Status_fmi2Error
                );
            }
        }
        assert!(state.is_null());
        let messages = messages_of("counts");
        assert!(
            messages
                .iter()
                .any(|m| m.contains("fmi2GetReal: nvr = 4294967296 exceeds the")),
            "{messages:?}"
        );
        assert!(messages
            .iter()
            .any(|m| m.contains("fmi2DeSerializeFMUstate: size = ")));
        // Still usable: the largest legal count works.
        let all: Vec<u32> = (0..variables::table().len() as u32).collect();
        let mut values = vec![0.0; all.len()];
        let reals: Vec<u32> = all
            .iter()
            .copied()
            .filter(|vr| variables::table()[*vr as usize].value_type == ValueType::Real)
            .collect();
        // SAFETY: both arrays hold reals.len() elements.
        let status = unsafe { fmi2GetReal(c, reals.as_ptr(), reals.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2Status_fmi2OK);
        // SAFETY: c is live and freed once.
        unsafe { fmi2FreeInstance(c) };
    }

    /// The FMI 2.0 Co-Simulation state table (section 4.2.4), written out per
    /// function for the phases this FMU can be in; `i n c f t e x` mark
    /// Instantiated, InitializationMode, StepComplete, StepFailed, Terminated,
    /// Error and Fatal.
    const STANDARD: &[(&str, &str)] = &[
        ("fmi2SetDebugLogging", "incfte"),
        ("fmi2SetupExperiment", "i"),
        ("fmi2EnterInitializationMode", "i"),
        ("fmi2ExitInitializationMode", "n"),
        ("fmi2Terminate", "cf"),
        ("fmi2Reset", "incfte"),
        ("fmi2GetReal", "ncfte"),
        ("fmi2GetInteger", "ncfte"),
        ("fmi2GetBoolean", "ncfte"),
        ("fmi2GetString", "ncfte"),
        ("fmi2SetReal", "inc"),
        ("fmi2SetInteger", "inc"),
        ("fmi2SetBoolean", "inc"),
        ("fmi2SetString", "inc"),
        ("fmi2GetFMUstate", "incfte"),
        ("fmi2SetFMUstate", "incfte"),
        ("fmi2FreeFMUstate", "incfte"),
        ("fmi2SerializedFMUstateSize", "incfte"),
        ("fmi2SerializeFMUstate", "incfte"),
        ("fmi2DeSerializeFMUstate", "incfte"),
        ("fmi2GetDirectionalDerivative", "ncfte"),
        ("fmi2SetRealInputDerivatives", "inc"),
        ("fmi2GetRealOutputDerivatives", "cfte"),
        ("fmi2DoStep", "c"),
        // Only in StepInProgress, which a synchronous FMU never enters.
        ("fmi2CancelStep", ""),
        ("fmi2GetStatus", "cft"),
        ("fmi2GetRealStatus", "cft"),
        ("fmi2GetIntegerStatus", "cft"),
        ("fmi2GetBooleanStatus", "cft"),
        ("fmi2GetStringStatus", "cft"),
    ];

    const PHASES: [(char, Phase); 7] = [
        ('i', Phase::Instantiated),
        ('n', Phase::InitializationMode),
        ('c', Phase::StepComplete),
        ('f', Phase::StepFailed),
        ('t', Phase::Terminated),
        ('e', Phase::Error),
        ('x', Phase::Fatal),
    ];

    fn call_of(function: &str) -> Call {
        match function {
            "fmi2SetDebugLogging" => Call::SetDebugLogging,
            "fmi2SetupExperiment" => Call::SetupExperiment,
            "fmi2EnterInitializationMode" => Call::EnterInitializationMode,
            "fmi2ExitInitializationMode" => Call::ExitInitializationMode,
            "fmi2Terminate" => Call::Terminate,
            "fmi2Reset" => Call::Reset,
            f if f.starts_with("fmi2Get")
                && ["Real", "Integer", "Boolean", "String"]
                    .iter()
                    .any(|t| f.ends_with(t))
                && !f.contains("Status") =>
            {
                Call::GetValues
            }
            f if f.starts_with("fmi2Set")
                && ["Real", "Integer", "Boolean", "String"]
                    .iter()
                    .any(|t| f.ends_with(t)) =>
            {
                Call::SetValues
            }
            "fmi2SetFMUstate" => Call::RestoreState,
            f if f.contains("FMUstate") => Call::SaveState,
            "fmi2GetDirectionalDerivative" => Call::GetDirectionalDerivative,
            "fmi2SetRealInputDerivatives" => Call::SetInputDerivatives,
            "fmi2GetRealOutputDerivatives" => Call::GetOutputDerivatives,
            "fmi2DoStep" => Call::DoStep,
            "fmi2CancelStep" => Call::CancelStep,
            _ => Call::GetStatus,
        }
    }

    fn standard_allows(function: &str, phase: Phase) -> bool {
        let (_, cells) = STANDARD
            .iter()
            .find(|(f, _)| *f == function)
            .unwrap_or_else(|| panic!("{function} not in the table"));
        PHASES
            .iter()
            .any(|(mark, p)| *p == phase && cells.contains(*mark))
    }

    #[test]
    fn every_function_and_phase_cell_follows_the_standard() {
        let mut cells = 0;
        for (function, _) in STANDARD {
            for (_, phase) in PHASES {
                assert_eq!(
                    call_of(function).is_allowed_in(phase),
                    standard_allows(function, phase),
                    "{function} in {}",
                    phase.name()
                );
                cells += 1;
            }
        }
        assert_eq!(cells, STANDARD.len() * PHASES.len());
    }

    /// Calls `function` with harmless valid arguments; returns its status.
    fn call_with_valid_arguments(c: fmi2Component, function: &str) -> fmi2Status {
        let speed = variables::value_reference("crank.speed").unwrap();
        let sensor = variables::value_reference("sensor.ax").unwrap();
        let coils = variables::value_reference("spring.Na").unwrap();
        let gravity = variables::value_reference("mount.gravityStiffness").unwrap();
        let (mut real, mut int, mut boolean) = (0.0, 0, 0);
        let mut text: fmi2String = ptr::null();
        let mut status_out = 0;
        let mut size = 0usize;
        let mut state: fmi2FMUstate = ptr::null_mut();
        let order = 1;
        let category = c"logCalls".as_ptr();
        // SAFETY: every pointer is to a live local of the right type and count.
        unsafe {
            match function {
                "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 0, 1, &category),
                "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
                "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
                "fmi2Terminate" => fmi2Terminate(c),
                "fmi2Reset" => fmi2Reset(c),
                "fmi2GetReal" => fmi2GetReal(c, &sensor, 1, &mut real),
                "fmi2GetInteger" => fmi2GetInteger(c, &coils, 1, &mut int),
                "fmi2GetBoolean" => fmi2GetBoolean(c, &gravity, 1, &mut boolean),
                "fmi2GetString" => fmi2GetString(c, &sensor, 0, &mut text),
                "fmi2SetReal" => fmi2SetReal(c, &speed, 1, &50.0),
                "fmi2SetInteger" => fmi2SetInteger(c, &coils, 1, &8),
                "fmi2SetBoolean" => fmi2SetBoolean(c, &gravity, 0, &0),
                "fmi2SetString" => fmi2SetString(c, &speed, 0, &text),
                "fmi2GetFMUstate"
                | "fmi2SetFMUstate"
                | "fmi2FreeFMUstate"
                | "fmi2SerializedFMUstateSize"
                | "fmi2SerializeFMUstate"
                | "fmi2DeSerializeFMUstate" => {
                    let s = fmi2GetFMUstate(c, &mut state);
                    if s != fmi2Status_fmi2OK {
                        return s;
                    }
                    let mut buffer = [0u8; MAX_STATE_BYTES];
                    let s = match function {
                        "fmi2SetFMUstate" => fmi2SetFMUstate(c, state),
                        "fmi2SerializedFMUstateSize" => {
                            fmi2SerializedFMUstateSize(c, state, &mut size)
                        }
                        "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(
                            c,
                            state,
                            buffer.as_mut_ptr().cast(),
                            buffer.len(),
                        ),
                        "fmi2DeSerializeFMUstate" => {
                            fmi2SerializedFMUstateSize(c, state, &mut size);
                            fmi2SerializeFMUstate(c, state, buffer.as_mut_ptr().cast(), size);
                            fmi2DeSerializeFMUstate(c, buffer.as_ptr().cast(), size, &mut state)
                        }
                        _ => fmi2Status_fmi2OK,
                    };
                    fmi2FreeFMUstate(c, &mut state);
                    s
                }
                "fmi2GetDirectionalDerivative" => {
                    fmi2GetDirectionalDerivative(c, &sensor, 1, &speed, 1, &1.0, &mut real)
                }
                "fmi2SetRealInputDerivatives" => {
                    fmi2SetRealInputDerivatives(c, &speed, 1, &order, &0.0)
                }
                "fmi2GetRealOutputDerivatives" => {
                    fmi2GetRealOutputDerivatives(c, &sensor, 1, &order, &mut real)
                }
                "fmi2DoStep" => {
                    let mut now = 0.0;
                    fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut now);
                    fmi2DoStep(c, now, 1e-3, 1)
                }
                "fmi2CancelStep" => fmi2CancelStep(c),
                "fmi2GetStatus" => {
                    fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut status_out)
                }
                "fmi2GetRealStatus" => {
                    fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut real)
                }
                "fmi2GetIntegerStatus" => {
                    fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut int)
                }
                "fmi2GetBooleanStatus" => {
                    fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut boolean)
                }
                "fmi2GetStringStatus" => {
                    fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut text)
                }
                other => panic!("no call for {other}"),
            }
        }
    }

    /// An instance brought to `phase` through the C functions.
    fn in_phase(name: &str, phase: Phase) -> fmi2Component {
        let c = instantiate(name);
        // SAFETY: c is a live instance.
        unsafe {
            if phase != Phase::Instantiated {
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(c);
            }
            if matches!(phase, Phase::StepComplete | Phase::Terminated) {
                fmi2ExitInitializationMode(c);
            }
            if phase == Phase::Terminated {
                fmi2Terminate(c);
            }
        }
        c
    }

    #[test]
    fn every_function_is_refused_exactly_where_the_standard_forbids_it() {
        let reachable = [
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::StepComplete,
            Phase::Terminated,
        ];
        for (function, _) in STANDARD {
            for phase in reachable {
                let name = format!("cell-{function}-{}", phase.name());
                let c = in_phase(&name, phase);
                let status = call_with_valid_arguments(c, function);
                let illegal = messages_of(&name)
                    .iter()
                    .any(|m| m.contains("illegal call sequence"));
                if standard_allows(function, phase) {
                    assert!(!illegal, "{function} refused in {}", phase.name());
                } else {
                    assert_eq!(
                        status,
                        fmi2Status_fmi2Error,
                        "{function} in {}",
                        phase.name()
                    );
                    // Functions the FMU does not provide say so instead.
                    let unsupported = messages_of(&name)
                        .iter()
                        .any(|m| m.contains("not supported"));
                    assert!(illegal || unsupported, "{function} in {}", phase.name());
                }
                // SAFETY: c is live and freed once.
                unsafe { fmi2FreeInstance(c) };
            }
        }
    }

    /// Every real output and calculated parameter, read in one call.
    fn observed() -> Vec<u32> {
        variables::table()
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.value_type == ValueType::Real
                    && matches!(
                        v.causality,
                        Causality::Output | Causality::CalculatedParameter
                    )
            })
            .map(|(vr, _)| vr as u32)
            .collect()
    }

    #[test]
    #[ignore = "a million calls: run with --release -- --ignored"]
    fn a_million_random_calls_never_crash_and_never_accept_an_illegal_call() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let c = instantiate("random");
        let table = variables::table();
        let watched = observed();
        let mut phase = Phase::Instantiated;
        let mut saved: Option<(fmi2FMUstate, Phase)> = None;
        let functions: Vec<&str> = STANDARD.iter().map(|(f, _)| *f).collect();
        let mut time = 0.0;
        let mut calls = 0u64;
        let mut accepted = 0u64;
        while calls < 1_000_000 {
            let function = if rng.random_bool(0.3) {
                [
                    "fmi2DoStep",
                    "fmi2SetReal",
                    "fmi2GetReal",
                    "corrupted state",
                ][rng.random_range(0..4)]
            } else {
                functions[rng.random_range(0..functions.len())]
            };
            let vr = rng.random_range(0..table.len() as u32 + 3);
            let value = match rng.random_range(0..8) {
                0 => f64::NAN,
                1 => f64::INFINITY,
                2 => -1e300,
                3 => table
                    .get(vr as usize)
                    .and_then(|v| v.range)
                    .map_or(1.0, |r| r.0),
                4 => table
                    .get(vr as usize)
                    .and_then(|v| v.range)
                    .map_or(1.0, |r| r.1),
                5 => table.get(vr as usize).and_then(|v| v.start).unwrap_or(0.0),
                _ => rng.random_range(0.0..60.0),
            };
            let h = [1e-3, 2.5e-4, 1e-16, 0.0, -1e-3, f64::NAN, 0.37][rng.random_range(0..7)];
            let t = if rng.random_bool(0.9) {
                time
            } else {
                time + rng.random_range(-1.0..1.0)
            };
            let mut real = 0.0;
            let mut int = 0;
            // SAFETY: every pointer is to a live local of the right type and count.
            let status = unsafe {
                match function {
                    "fmi2DoStep" => fmi2DoStep(c, t, h, 1),
                    "fmi2SetReal" => fmi2SetReal(c, &vr, 1, &value),
                    "fmi2SetInteger" => fmi2SetInteger(c, &vr, 1, &(value as i32)),
                    "fmi2SetBoolean" => fmi2SetBoolean(c, &vr, 1, &i32::from(value > 30.0)),
                    "fmi2GetReal" => fmi2GetReal(c, &vr, 1, &mut real),
                    "fmi2GetInteger" => fmi2GetInteger(c, &vr, 1, &mut int),
                    "fmi2SetRealInputDerivatives" => {
                        fmi2SetRealInputDerivatives(c, &vr, 1, &1, &(value - 30.0))
                    }
                    "fmi2SetupExperiment" => {
                        fmi2SetupExperiment(c, 0, 0.0, value.clamp(-1e3, 1e3), 0, 0.0)
                    }
                    "fmi2GetFMUstate" => {
                        let mut state = saved.map_or(ptr::null_mut(), |(s, _)| s);
                        let s = fmi2GetFMUstate(c, &mut state);
                        if s == fmi2Status_fmi2OK {
                            saved = Some((state, phase));
                        }
                        s
                    }
                    "fmi2SetFMUstate" => match saved {
                        Some((state, _)) => fmi2SetFMUstate(c, state),
                        None => fmi2SetFMUstate(c, ptr::null_mut()),
                    },
                    "fmi2FreeFMUstate" => {
                        let mut state = saved.take().map_or(ptr::null_mut(), |(s, _)| s);
                        fmi2FreeFMUstate(c, &mut state)
                    }
                    "corrupted state" => {
                        // A state of this instance with one random bit flipped.
                        let mut state: fmi2FMUstate = ptr::null_mut();
                        let mut buffer = [0u8; MAX_STATE_BYTES];
                        let mut size = 0;
                        if fmi2GetFMUstate(c, &mut state) == fmi2Status_fmi2OK {
                            fmi2SerializedFMUstateSize(c, state, &mut size);
                            fmi2SerializeFMUstate(c, state, buffer.as_mut_ptr().cast(), size);
                            fmi2FreeFMUstate(c, &mut state);
                        }
                        let bit = rng.random_range(0..size.max(1) * 8);
                        buffer[bit / 8] ^= 1 << (bit % 8);
                        let s =
                            fmi2DeSerializeFMUstate(c, buffer.as_ptr().cast(), size, &mut state);
                        fmi2FreeFMUstate(c, &mut state);
                        assert_ne!(s, fmi2Status_fmi2OK, "call {calls}: a flipped bit restored");
                        s
                    }
                    other => call_with_valid_arguments(c, other),
                }
            };
            calls += 1;
            assert!(
                [
                    fmi2Status_fmi2OK,
                    fmi2Status_fmi2Warning,
                    fmi2Status_fmi2Error
                ]
                .contains(&status),
                "call {calls}: {function} returned {status}"
            );
            let bad_value = match function {
                "fmi2SetReal" => !value.is_finite(),
                "fmi2DoStep" => {
                    h.is_nan() || h <= 0.0 || (t - time).abs() > 1e-9 * time.abs().max(1.0)
                }
                _ => false,
            };
            if bad_value {
                assert_eq!(
                    status, fmi2Status_fmi2Error,
                    "call {calls}: {function} {value} {t} {h}"
                );
            }
            if function != "corrupted state" && !standard_allows(function, phase) {
                assert_eq!(
                    status,
                    fmi2Status_fmi2Error,
                    "call {calls}: {function} in {}",
                    phase.name()
                );
            }
            if status != fmi2Status_fmi2OK {
                continue;
            }
            accepted += 1;
            phase = match function {
                "fmi2EnterInitializationMode" => Phase::InitializationMode,
                "fmi2ExitInitializationMode" => Phase::StepComplete,
                "fmi2Terminate" => Phase::Terminated,
                "fmi2Reset" => Phase::Instantiated,
                "fmi2SetFMUstate" => saved.map_or(phase, |(_, p)| p),
                _ => phase,
            };
            let mut now = time;
            // SAFETY: now is a live f64.
            if unsafe { fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut now) }
                == fmi2Status_fmi2OK
            {
                time = now;
            }
            if matches!(phase, Phase::StepComplete | Phase::Terminated) {
                let mut values = vec![0.0; watched.len()];
                // SAFETY: both arrays hold watched.len() elements.
                let s =
                    unsafe { fmi2GetReal(c, watched.as_ptr(), watched.len(), values.as_mut_ptr()) };
                calls += 1;
                assert_eq!(
                    s, fmi2Status_fmi2OK,
                    "call {calls}: outputs after {function}"
                );
                assert!(
                    values.iter().all(|x| x.is_finite()),
                    "call {calls}: {function}: {values:?}"
                );
            }
        }
        assert!(accepted > 100_000, "only {accepted} calls accepted");
        // SAFETY: c is live and freed once; the saved state is freed first.
        unsafe {
            if let Some((mut state, _)) = saved {
                fmi2FreeFMUstate(c, &mut state);
            }
            fmi2FreeInstance(c);
        }
    }
}
