//! The exported C functions of both FMI versions, [`fmi2`] and [`fmi3`],
//! and what their shims share: tagged instance and FMU-state pointers, the
//! call wrapper that catches panics and logs refusals, checked arrays and
//! strings, and the FMU-state operations. Every shim is thin: it checks
//! pointers and hands over to the instance's [`Fmu`] methods (one dynamic
//! call per FMI call; the model was chosen at instantiation by its GUID or
//! instantiation token).
//!
//! This is the only module with `unsafe` code.

#![allow(unsafe_code)]

use std::ffi::{c_void, CStr, CString};
use std::panic::{self, AssertUnwindSafe};
use std::ptr;
use std::sync::Once;

use crate::generic::instance::{CallKind, CallResult, Category, Fmu, Refusal, Status};
use crate::generic::machine::Call;
use crate::generic::snapshot::MAX_STATE_BYTES;

mod fmi2;
mod fmi3;
#[cfg(test)]
mod random_calls;
pub mod uri;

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

/// What an `fmi2Component` or `fmi3Instance` points to: a tag that catches
/// freed or foreign pointers, then the instance of the model chosen.
#[repr(C)]
struct Component {
    tag: u64,
    instance: Box<dyn Fmu>,
}

/// The pointer an importer holds for `instance`.
fn new_component(instance: Box<dyn Fmu>) -> *mut c_void {
    let component = Component {
        tag: COMPONENT_TAG,
        instance,
    };
    Box::into_raw(Box::new(component)).cast()
}

/// Frees a component; NULL and pointers without the tag are ignored.
///
/// # Safety
/// `c` is NULL or a pointer from [`new_component`], not used afterwards.
unsafe fn free_component(c: *mut c_void) {
    // SAFETY: the importer passes NULL or a component; a freed one has lost its tag.
    if !unsafe { tagged(c, COMPONENT_TAG) } {
        return;
    }
    // SAFETY: c came from Box::into_raw in new_component and carries its tag.
    let mut boxed = unsafe { Box::from_raw(c.cast::<Component>()) };
    boxed.tag = 0;
    let _ = panic::catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// Whether `p` points to a `u64` equal to `tag` (read without making a reference).
///
/// # Safety
/// `p` is NULL or points to at least 8 readable bytes.
unsafe fn tagged(p: *const c_void, tag: u64) -> bool {
    // SAFETY: per the contract, a non-null p has 8 readable bytes; read_unaligned
    // creates no reference and needs no alignment.
    !p.is_null() && unsafe { ptr::read_unaligned(p.cast::<u64>()) } == tag
}

/// # Safety
/// `c` is null or a pointer returned by an instantiation. Callbacks must
/// not re-enter the FMU with the same component while a call is running.
unsafe fn instance<'a>(c: *mut c_void) -> Option<&'a mut (dyn Fmu + 'static)> {
    // SAFETY: checked to carry our tag first; then it is a live Component.
    unsafe { tagged(c, COMPONENT_TAG).then(|| &mut *(*c.cast::<Component>()).instance) }
}

/// Runs `body` on the instance behind `c`, turning refusals and panics into
/// statuses and log messages (and a refusal into the phase the version's
/// standard prescribes, [`Fmu::refused`]).
#[inline]
fn call(
    c: *mut c_void,
    function: &str,
    body: impl FnOnce(&mut (dyn Fmu + 'static)) -> CallResult,
) -> Status {
    // SAFETY: the importer passes the component its instantiation returned.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Status::Error;
    };
    if inst.logs_calls() {
        inst.log(Status::Ok, Category::Calls, function);
    }
    match panic::catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(())) => Status::Ok,
        Ok(Err(Refusal { status, message })) => {
            let category = if status >= Status::Error {
                Category::Error
            } else {
                Category::Warning
            };
            inst.log(status, category, &message);
            inst.refused(status);
            status
        }
        Err(payload) => {
            inst.set_fatal();
            let message = format!("{function}: internal error: {}", panic_text(&*payload));
            let _ = panic::catch_unwind(AssertUnwindSafe(|| {
                inst.log(Status::Fatal, Category::Error, &message)
            }));
            Status::Fatal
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
unsafe fn text(text: *const std::ffi::c_char) -> Option<String> {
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

/// The names of `n` log categories at `categories`.
///
/// # Safety
/// `categories` points to `n` C strings (or is NULL when `n` is 0).
unsafe fn category_names(
    categories: *const *const std::ffi::c_char,
    n: usize,
) -> CallResult<Vec<String>> {
    // SAFETY: the importer passes n valid C strings.
    Ok(unsafe { input(categories, n) }?
        .iter()
        // SAFETY: each entry is NULL or a NUL-terminated string.
        .map(|p| unsafe { text(*p) }.unwrap_or_default())
        .collect())
}

/// Values read per `Fmu::get` call by [`read_converted`].
const GET_CHUNK: usize = 64;

/// Reads the values of `vrs` as f64 through a fixed buffer (nothing is
/// allocated per call) and converts them into `out` with `convert`.
fn read_converted<T>(
    inst: &mut dyn Fmu,
    function: &str,
    kind: CallKind,
    vrs: &[u32],
    out: &mut [T],
    convert: impl Fn(f64) -> T,
) -> CallResult {
    if vrs.is_empty() {
        // No chunk below: the call's phase is checked all the same.
        return inst.get(function, kind, &[], &mut []);
    }
    let mut buffer = [0.0; GET_CHUNK];
    for (vrs, out) in vrs.chunks(GET_CHUNK).zip(out.chunks_mut(GET_CHUNK)) {
        let values = &mut buffer[..vrs.len()];
        inst.get(function, kind, vrs, values)?;
        for (slot, v) in out.iter_mut().zip(values.iter()) {
            *slot = convert(*v);
        }
    }
    Ok(())
}

/// A NULL out-pointer's refusal.
fn null(function: &str, name: &str) -> Refusal {
    Refusal {
        status: Status::Error,
        message: format!("{function}: {name} is NULL"),
    }
}

// ---------------------------------------------------------------- FMU states

const STATE_TAG: u64 = 0x4353_464d_5553_5431;

/// What an `fmi2FMUstate` or `fmi3FMUState` points to: the instance's bytes
/// behind a tag that catches pointers that are not ours (a best effort: a
/// pointer to freed memory is still the importer's error).
#[repr(C)]
struct SavedState {
    tag: u64,
    bytes: Vec<u8>,
}

/// Checks the tag of `state` before any reference to it is made.
///
/// # Safety
/// `state` is NULL or points to at least 8 readable bytes.
unsafe fn check_state(state: *mut c_void) -> Result<(), Refusal> {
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
unsafe fn saved<'a>(state: *mut c_void) -> Result<&'a SavedState, Refusal> {
    // SAFETY: forwarded contract.
    unsafe { check_state(state) }?;
    // SAFETY: it carries our tag, so it is a live SavedState from new_state.
    Ok(unsafe { &*state.cast::<SavedState>() })
}

/// # Safety
/// As [`saved`]; no other reference to the state is alive.
unsafe fn saved_mut<'a>(state: *mut c_void) -> Result<&'a mut SavedState, Refusal> {
    // SAFETY: forwarded contract.
    unsafe { check_state(state) }?;
    // SAFETY: it carries our tag, so it is a live SavedState from new_state.
    Ok(unsafe { &mut *state.cast::<SavedState>() })
}

/// Puts `bytes` into the state `*slot`: a new one when it is NULL, else the
/// one given (reused, as the standard allows).
///
/// # Safety
/// `slot` is NULL or a valid pointer to NULL or to a state of this library.
unsafe fn store_state(function: &str, slot: *mut *mut c_void, bytes: Vec<u8>) -> CallResult {
    // SAFETY: slot is a valid out-pointer per the standard.
    let slot = unsafe { slot.as_mut() }.ok_or_else(|| null(function, "FMUState"))?;
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(SavedState {
            tag: STATE_TAG,
            bytes,
        }))
        .cast();
    } else {
        // SAFETY: a non-null *slot is a state returned earlier (reuse).
        unsafe { saved_mut(*slot) }?.bytes = bytes;
    }
    Ok(())
}

/// `*GetFMUState`: the instance's bytes into `*slot`.
///
/// # Safety
/// As [`store_state`].
unsafe fn get_state(inst: &mut dyn Fmu, function: &str, slot: *mut *mut c_void) -> CallResult {
    let bytes = inst.save()?;
    // SAFETY: forwarded contract.
    unsafe { store_state(function, slot, bytes) }
}

/// `*SetFMUState`.
///
/// # Safety
/// `state` is NULL or a state of this library.
unsafe fn set_state(inst: &mut dyn Fmu, state: *mut c_void) -> CallResult {
    // SAFETY: the importer passes a state this library returned.
    let state = unsafe { saved(state) }?;
    inst.restore(&state.bytes)
}

/// `*FreeFMUState`: frees `*slot` and sets it to NULL (NULL is ignored).
///
/// # Safety
/// `slot` is NULL or a valid pointer to NULL or to a state of this library.
unsafe fn free_state(slot: *mut *mut c_void) -> CallResult {
    // SAFETY: slot is NULL or a valid pointer to a state pointer.
    let Some(slot) = (unsafe { slot.as_mut() }) else {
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
}

/// `*SerializedFMUStateSize`.
///
/// # Safety
/// `state` is a state of this library; `size` is writable.
unsafe fn state_size(
    inst: &dyn Fmu,
    function: &str,
    state: *mut c_void,
    size: *mut usize,
) -> CallResult {
    inst.check_phase(Call::SaveState, function)?;
    // SAFETY: the importer passes a state from this library.
    let state = unsafe { saved(state) }?;
    // SAFETY: size is a valid out-pointer per the standard.
    unsafe { output(size, 1) }?[0] = state.bytes.len();
    Ok(())
}

/// `*SerializeFMUState` into the `size` bytes at `out`.
///
/// # Safety
/// `state` is a state of this library; `out` has `size` writable bytes.
unsafe fn serialize_state(
    inst: &dyn Fmu,
    function: &str,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> CallResult {
    inst.check_phase(Call::SaveState, function)?;
    // SAFETY: the importer passes a state from this library.
    let state = unsafe { saved(state) }?;
    if size < state.bytes.len() {
        return Err(Refusal {
            status: Status::Error,
            message: format!(
                "{function}: size = {size} is smaller than the state's {} bytes",
                state.bytes.len()
            ),
        });
    }
    // SAFETY: out has size >= len writable bytes.
    let out = unsafe { output(out, state.bytes.len()) }?;
    out.copy_from_slice(&state.bytes);
    Ok(())
}

/// `*DeserializeFMUState` of the `size` bytes at `bytes` into `*slot`,
/// checked to restore before anything is stored.
///
/// # Safety
/// `bytes` holds `size` readable bytes; `slot` as [`store_state`].
unsafe fn deserialize_state(
    inst: &dyn Fmu,
    function: &str,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> CallResult {
    check_count(
        function,
        "size",
        size,
        MAX_STATE_BYTES,
        "bytes an FMU state can have",
    )?;
    // SAFETY: bytes holds size bytes per the standard.
    let given = unsafe { input(bytes, size) }?;
    inst.check_state_bytes(given)?;
    // SAFETY: forwarded contract.
    unsafe { store_state(function, slot, given.to_vec()) }
}
