//! The exported FMI 3.0 functions called through their C signatures,
//! in-process, on CompressorSuspension instances of both interfaces: the
//! standard's state tables cell by cell (and Terminated after every
//! `fmi3Error`), the counts and pointers the C arguments carry, states
//! across instances and versions, eight threads, the adjoint derivative
//! against the directional one, and a seeded random sequence of a million
//! calls per interface.

use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Mutex, Once};

use compressor_physics::blocks::compressor_suspension::{BodyValue, CompressorSuspension};
use compressor_physics::blocks::{Block, Causality, Role, ValueType, Variable};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::ffi::random_calls::Draw;

use super::*;
use crate::generic::engine::Engine;
use crate::generic::machine::Phase;
use crate::generic::snapshot::MAX_STATE_BYTES;

/// Messages by instance name (the instance environment is its name).
static MESSAGES: Mutex<Option<HashMap<String, Vec<String>>>> = Mutex::new(None);

unsafe extern "C" fn capture(
    environment: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the environment is a leaked CString (see `instantiate`), the
    // message a NUL-terminated string for the duration of the call.
    let (name, message) = unsafe {
        (
            CStr::from_ptr(environment.cast::<c_char>())
                .to_string_lossy()
                .into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    if let Ok(mut all) = MESSAGES.lock() {
        all.get_or_insert_with(HashMap::new)
            .entry(name)
            .or_default()
            .push(message);
    }
}

fn messages_of(name: &str) -> Vec<String> {
    MESSAGES
        .lock()
        .unwrap()
        .as_ref()
        .and_then(|all| all.get(name).cloned())
        .unwrap_or_default()
}

fn table() -> &'static [Variable<Role<BodyValue>>] {
    &CompressorSuspension::interface().variables
}

fn vr(name: &str) -> u32 {
    CompressorSuspension::interface()
        .value_reference(name)
        .unwrap()
}

fn token() -> CString {
    CString::new(
        models::by_identifier("CompressorSuspension")
            .unwrap()
            .instantiation_token,
    )
    .unwrap()
}

fn restore_panic_messages() {
    // The instantiation silenced panic messages process-wide: restore them
    // for the test harness.
    static HOOK: Once = Once::new();
    HOOK.call_once(|| drop(std::panic::take_hook()));
}

fn instantiate(name: &str, kind: Kind) -> fmi3Instance {
    // Leaked: the environment outlives the instance.
    let environment = CString::new(name).unwrap().into_raw().cast::<c_void>();
    let name = CString::new(name).unwrap();
    let token = token();
    // SAFETY: NUL-terminated strings; the environment and callback outlive the instance.
    let c = unsafe {
        match kind {
            Kind::ModelExchange => fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                false,
                environment,
                Some(capture),
            ),
            Kind::CoSimulation => fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                false,
                false,
                false,
                ptr::null(),
                0,
                environment,
                Some(capture),
                None,
            ),
        }
    };
    assert!(!c.is_null());
    restore_panic_messages();
    c
}

fn started(name: &str, kind: Kind) -> fmi3Instance {
    let c = instantiate(name, kind);
    // SAFETY: c is a live instance.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
    }
    c
}

const KINDS: [Kind; 2] = [Kind::CoSimulation, Kind::ModelExchange];

/// The FMI 3.0.2 state tables (sections 2.3, 3.2 and 4.2), per function
/// for each interface's phases: `i n v m c t x` mark Instantiated,
/// Initialization Mode, Event Mode, Continuous-Time Mode, Step Mode,
/// Terminated and Fatal; `-` a function of the other interface only; an
/// empty cell a function of a capability these FMUs do not declare (no
/// event mode in Co-Simulation, no clocks, no structural parameters).
/// Where a state's list is silent on a query that another part of the
/// standard implies (the nominals in Event Mode) or that Reference-FMUs
/// allows everywhere (values in Instantiated, the two counts), the cell
/// allows it.
const STANDARD: &[(&str, &str, &str)] = &[
    // (function, Co-Simulation, Model Exchange)
    ("fmi3SetDebugLogging", "inct", "invmt"),
    ("fmi3EnterInitializationMode", "i", "i"),
    ("fmi3ExitInitializationMode", "n", "n"),
    ("fmi3Terminate", "c", "vm"),
    ("fmi3Reset", "inct", "invmt"),
    ("fmi3GetFloat64", "inct", "invmt"),
    ("fmi3GetInt32", "inct", "invmt"),
    ("fmi3GetInt64", "inct", "invmt"),
    ("fmi3GetBoolean", "inct", "invmt"),
    ("fmi3GetString", "inct", "invmt"),
    ("fmi3GetFloat32", "inct", "invmt"),
    ("fmi3GetUInt8", "inct", "invmt"),
    ("fmi3GetBinary", "inct", "invmt"),
    ("fmi3SetFloat64", "inc", "invm"),
    ("fmi3SetInt32", "inc", "inv"),
    ("fmi3SetInt64", "inc", "inv"),
    ("fmi3SetBoolean", "inc", "inv"),
    ("fmi3SetString", "inc", "inv"),
    ("fmi3SetInt16", "inc", "inv"),
    ("fmi3SetBinary", "inc", "inv"),
    ("fmi3GetFMUState", "inct", "invmt"),
    ("fmi3SetFMUState", "inct", "invmt"),
    ("fmi3FreeFMUState", "inct", "invmt"),
    ("fmi3SerializedFMUStateSize", "inct", "invmt"),
    ("fmi3SerializeFMUState", "inct", "invmt"),
    ("fmi3DeserializeFMUState", "inct", "invmt"),
    ("fmi3GetDirectionalDerivative", "nct", "nvmt"),
    ("fmi3GetAdjointDerivative", "nct", "nvmt"),
    ("fmi3GetOutputDerivatives", "ct", "-"),
    ("fmi3DoStep", "c", "-"),
    ("fmi3EnterStepMode", "", "-"),
    ("fmi3EnterEventMode", "", "m"),
    ("fmi3UpdateDiscreteStates", "", "v"),
    ("fmi3EnterContinuousTimeMode", "-", "v"),
    ("fmi3CompletedIntegratorStep", "-", "m"),
    ("fmi3SetTime", "-", "m"),
    ("fmi3SetContinuousStates", "-", "m"),
    ("fmi3GetEventIndicators", "-", "nvmt"),
    ("fmi3GetContinuousStates", "-", "nvmt"),
    ("fmi3GetContinuousStateDerivatives", "-", "nvmt"),
    ("fmi3GetNominalsOfContinuousStates", "-", "nvmt"),
    ("fmi3GetNumberOfContinuousStates", "-", "invmt"),
    ("fmi3GetNumberOfEventIndicators", "-", "invmt"),
    ("fmi3GetClock", "", ""),
    ("fmi3SetIntervalDecimal", "", ""),
    ("fmi3EnterConfigurationMode", "", ""),
    ("fmi3EvaluateDiscreteStates", "", ""),
    ("fmi3GetVariableDependencies", "", ""),
];

const PHASES: [(char, Phase); 7] = [
    ('i', Phase::Instantiated),
    ('n', Phase::InitializationMode),
    ('v', Phase::EventMode),
    ('m', Phase::ContinuousTimeMode),
    ('c', Phase::StepComplete),
    ('t', Phase::Terminated),
    ('x', Phase::Fatal),
];

/// The machine's call of `function`, `None` for the functions of a
/// capability these FMUs lack (refused before any phase is looked at).
fn call_of(function: &str) -> Option<Call> {
    let typed = |f: &str| {
        [
            "Float64", "Float32", "Int32", "Int64", "Int16", "UInt8", "Boolean", "String", "Binary",
        ]
        .iter()
        .any(|t| f.ends_with(t))
    };
    Some(match function {
        "fmi3SetDebugLogging" => Call::SetDebugLogging,
        "fmi3EnterInitializationMode" => Call::EnterInitializationMode,
        "fmi3ExitInitializationMode" => Call::ExitInitializationMode,
        "fmi3Terminate" => Call::Terminate,
        "fmi3Reset" => Call::Reset,
        "fmi3SetFloat64" => Call::SetReal,
        f if f.starts_with("fmi3Get") && typed(f) => Call::GetValues,
        f if f.starts_with("fmi3Set") && typed(f) => Call::SetDiscrete,
        "fmi3SetFMUState" => Call::RestoreState,
        f if f.contains("FMUState") => Call::SaveState,
        "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
            Call::GetDirectionalDerivative
        }
        "fmi3GetOutputDerivatives" => Call::GetOutputDerivatives,
        "fmi3DoStep" => Call::DoStep,
        "fmi3EnterEventMode" => Call::EnterEventMode,
        "fmi3UpdateDiscreteStates" => Call::NewDiscreteStates,
        "fmi3EnterContinuousTimeMode" => Call::EnterContinuousTimeMode,
        "fmi3EnterStepMode" => Call::EnterStepMode,
        "fmi3CompletedIntegratorStep" => Call::CompletedIntegratorStep,
        "fmi3SetTime" => Call::SetTime,
        "fmi3SetContinuousStates" => Call::SetContinuousStates,
        "fmi3GetEventIndicators" => Call::GetEventIndicators,
        "fmi3GetContinuousStates" => Call::GetContinuousStates,
        "fmi3GetContinuousStateDerivatives" => Call::GetDerivatives,
        "fmi3GetNominalsOfContinuousStates" => Call::GetNominals,
        f if f.starts_with("fmi3GetNumberOf") => Call::GetNumbers,
        _ => return None,
    })
}

/// The cells of `function` for `kind`; `None` when it is the other interface's.
fn cells(function: &str, kind: Kind) -> Option<&'static str> {
    let (_, cs, me) = STANDARD
        .iter()
        .find(|(f, _, _)| *f == function)
        .unwrap_or_else(|| panic!("{function} not in the table"));
    let cells = match kind {
        Kind::CoSimulation => *cs,
        Kind::ModelExchange => *me,
    };
    (cells != "-").then_some(cells)
}

fn standard_allows(function: &str, kind: Kind, phase: Phase) -> bool {
    cells(function, kind).is_some_and(|cells| {
        PHASES
            .iter()
            .any(|(mark, p)| *p == phase && cells.contains(*mark))
    })
}

/// The phases of `kind` in FMI 3.0 (no Error, no StepFailed).
fn phases_of(kind: Kind) -> impl Iterator<Item = Phase> {
    PHASES
        .into_iter()
        .map(|(_, p)| p)
        .filter(move |p| p.belongs_to(kind))
}

#[test]
fn every_function_and_phase_cell_follows_the_standard() {
    let mut checked = 0;
    for kind in KINDS {
        for (function, _, _) in STANDARD {
            let Some(call) = call_of(function) else {
                assert_eq!(cells(function, kind), Some(""), "{function}");
                continue;
            };
            let own = call.interface().is_none_or(|k| k == kind)
                // 3.0's Event Mode calls are common to both interfaces.
                || matches!(call, Call::EnterEventMode | Call::NewDiscreteStates);
            assert_eq!(
                own,
                cells(function, kind).is_some(),
                "{function} in {kind:?}"
            );
            if call.interface().is_some_and(|k| k != kind) {
                continue;
            }
            for phase in phases_of(kind) {
                assert_eq!(
                    call.is_allowed_in(Version::Fmi3, phase),
                    standard_allows(function, kind, phase),
                    "{function} in {} ({kind:?})",
                    phase.name(Version::Fmi3)
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 300, "{checked} cells");
}

/// Calls `function` with harmless valid arguments; returns its status.
fn call_with_valid_arguments(c: fmi3Instance, function: &str) -> fmi3Status {
    let speed = vr("crank.speed");
    let sensor = vr("sensor.ax");
    let coils = vr("spring.Na");
    let mode = vr("spring.mode");
    let gravity = vr("mount.gravityStiffness");
    let (mut real, mut int, mut long, mut boolean) = (0.0, 0i32, 0i64, false);
    let mut text: fmi3String = ptr::null();
    let mut size = 0usize;
    let mut state: fmi3FMUState = ptr::null_mut();
    let category = c"logCalls".as_ptr();
    let nx = crate::generic::registry::CompressorSuspensionEngine::state_count();
    let mut states = vec![0.0; nx];
    let mut flags = [false; 5];
    let [a, b, d, e, f] = &mut flags;
    let mut count = 0usize;
    // SAFETY: every pointer is to a live local of the right type and count.
    unsafe {
        match function {
            "fmi3SetDebugLogging" => fmi3SetDebugLogging(c, false, 1, &category),
            "fmi3EnterInitializationMode" => {
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0)
            }
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3Reset" => fmi3Reset(c),
            "fmi3GetFloat64" => fmi3GetFloat64(c, &sensor, 1, &mut real, 1),
            "fmi3GetInt32" => fmi3GetInt32(c, &coils, 1, &mut int, 1),
            "fmi3GetInt64" => fmi3GetInt64(c, &mode, 1, &mut long, 1),
            "fmi3GetBoolean" => fmi3GetBoolean(c, &gravity, 1, &mut boolean, 1),
            "fmi3GetString" => fmi3GetString(c, &sensor, 0, &mut text, 0),
            "fmi3GetFloat32" => fmi3GetFloat32(c, &sensor, 0, &mut 0.0, 0),
            "fmi3GetUInt8" => fmi3GetUInt8(c, &sensor, 0, &mut 0, 0),
            "fmi3GetBinary" => fmi3GetBinary(c, &sensor, 0, &mut size, &mut ptr::null(), 0),
            "fmi3SetFloat64" => fmi3SetFloat64(c, &speed, 1, &50.0, 1),
            "fmi3SetInt32" => fmi3SetInt32(c, &coils, 1, &8, 1),
            "fmi3SetInt64" => fmi3SetInt64(c, &mode, 1, &1, 1),
            "fmi3SetBoolean" => fmi3SetBoolean(c, &gravity, 0, &false, 0),
            "fmi3SetString" => fmi3SetString(c, &speed, 0, &text, 0),
            "fmi3SetInt16" => fmi3SetInt16(c, &speed, 0, &0, 0),
            "fmi3SetBinary" => fmi3SetBinary(c, &speed, 0, &size, &ptr::null(), 0),
            "fmi3GetFMUState"
            | "fmi3SetFMUState"
            | "fmi3FreeFMUState"
            | "fmi3SerializedFMUStateSize"
            | "fmi3SerializeFMUState"
            | "fmi3DeserializeFMUState" => {
                let s = fmi3GetFMUState(c, &mut state);
                if s != fmi3Status_fmi3OK {
                    return s;
                }
                let mut buffer = [0u8; MAX_STATE_BYTES];
                let s = match function {
                    "fmi3SetFMUState" => fmi3SetFMUState(c, state),
                    "fmi3SerializedFMUStateSize" => fmi3SerializedFMUStateSize(c, state, &mut size),
                    "fmi3SerializeFMUState" => {
                        fmi3SerializeFMUState(c, state, buffer.as_mut_ptr(), buffer.len())
                    }
                    "fmi3DeserializeFMUState" => {
                        fmi3SerializedFMUStateSize(c, state, &mut size);
                        fmi3SerializeFMUState(c, state, buffer.as_mut_ptr(), size);
                        fmi3DeserializeFMUState(c, buffer.as_ptr(), size, &mut state)
                    }
                    _ => fmi3Status_fmi3OK,
                };
                fmi3FreeFMUState(c, &mut state);
                s
            }
            "fmi3GetDirectionalDerivative" => {
                fmi3GetDirectionalDerivative(c, &sensor, 1, &speed, 1, &1.0, 1, &mut real, 1)
            }
            "fmi3GetAdjointDerivative" => {
                fmi3GetAdjointDerivative(c, &sensor, 1, &speed, 1, &1.0, 1, &mut real, 1)
            }
            "fmi3GetOutputDerivatives" => fmi3GetOutputDerivatives(c, &sensor, 1, &1, &mut real, 1),
            "fmi3DoStep" => {
                let mut now = 0.0;
                fmi3GetFloat64(c, &vr("time"), 1, &mut now, 1);
                fmi3DoStep(c, now, 1e-3, true, a, b, d, &mut real)
            }
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3UpdateDiscreteStates" => fmi3UpdateDiscreteStates(c, a, b, d, e, f, &mut real),
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => fmi3CompletedIntegratorStep(c, true, a, b),
            "fmi3SetTime" => fmi3SetTime(c, 0.0),
            "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, states.as_ptr(), nx),
            "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, ptr::null_mut(), 0),
            "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, states.as_mut_ptr(), nx),
            "fmi3GetContinuousStateDerivatives" => {
                fmi3GetContinuousStateDerivatives(c, states.as_mut_ptr(), nx)
            }
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3GetNominalsOfContinuousStates(c, states.as_mut_ptr(), nx)
            }
            "fmi3GetNumberOfContinuousStates" => fmi3GetNumberOfContinuousStates(c, &mut count),
            "fmi3GetNumberOfEventIndicators" => fmi3GetNumberOfEventIndicators(c, &mut count),
            "fmi3GetClock" => fmi3GetClock(c, &speed, 0, a),
            "fmi3SetIntervalDecimal" => fmi3SetIntervalDecimal(c, &speed, 0, &0.0),
            "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
            "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
            "fmi3GetVariableDependencies" => fmi3GetVariableDependencies(
                c,
                speed,
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                0,
            ),
            other => panic!("no call for {other}"),
        }
    }
}

/// An instance of `kind` brought to `phase` through the C functions.
fn in_phase(name: &str, kind: Kind, phase: Phase) -> fmi3Instance {
    let c = instantiate(name, kind);
    // SAFETY: c is a live instance.
    unsafe {
        if phase != Phase::Instantiated {
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0);
        }
        if !matches!(phase, Phase::Instantiated | Phase::InitializationMode) {
            fmi3ExitInitializationMode(c);
        }
        if phase == Phase::ContinuousTimeMode {
            fmi3EnterContinuousTimeMode(c);
        }
        if phase == Phase::Terminated {
            fmi3Terminate(c);
        }
    }
    c
}

/// Whether the instance is Terminated: fmi3EnterInitializationMode says so.
fn is_terminated(c: fmi3Instance, name: &str) -> bool {
    // SAFETY: c is a live instance.
    unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) };
    messages_of(name)
        .last()
        .is_some_and(|m| m.contains("not allowed in state Terminated"))
}

#[test]
fn every_function_is_refused_where_the_standard_forbids_it_and_an_error_terminates() {
    for kind in KINDS {
        for (function, _, _) in STANDARD {
            for phase in phases_of(kind).filter(|p| *p != Phase::Fatal) {
                let name = format!("cell-{kind:?}-{function}-{}", phase.name(Version::Fmi3));
                let c = in_phase(&name, kind, phase);
                let status = call_with_valid_arguments(c, function);
                let messages = messages_of(&name);
                let refused = |what: &str| messages.iter().any(|m| m.contains(what));
                if standard_allows(function, kind, phase) {
                    // Accepted, or refused only for a capability this model
                    // lacks (CompressorSuspension has no output derivatives).
                    assert!(
                        status == fmi3Status_fmi3OK || refused("not supported"),
                        "{function} in {}: {messages:?}",
                        phase.name(Version::Fmi3)
                    );
                } else {
                    assert_eq!(
                        status,
                        fmi3Status_fmi3Error,
                        "{function} in {} ({kind:?})",
                        phase.name(Version::Fmi3)
                    );
                    // Functions the FMU does not provide, and those of the
                    // other interface, say so instead.
                    assert!(
                        refused("illegal call sequence")
                            || refused("not supported")
                            || refused("instantiated for"),
                        "{function} in {} ({kind:?}): {messages:?}",
                        phase.name(Version::Fmi3)
                    );
                    assert!(
                        is_terminated(c, &name),
                        "{function} in {} ({kind:?}): not Terminated after fmi3Error",
                        phase.name(Version::Fmi3)
                    );
                }
                // SAFETY: c is live and freed once.
                unsafe { fmi3FreeInstance(c) };
            }
        }
    }
}

#[test]
fn counts_and_pointers_are_checked_before_anything_is_touched() {
    for kind in KINDS {
        let vrs = [vr("sensor.ax")];
        let mut out = [0.0f64];
        let mut state: fmi3FMUState = ptr::null_mut();
        let bytes = [0u8; 8];
        for n in [table().len() + 1, 1 << 32, usize::MAX] {
            let name = format!("counts-{kind:?}-{n}");
            let c = started(&name, kind);
            // SAFETY: the arrays hold one element; the count is refused before they are read.
            let statuses = unsafe {
                [
                    fmi3GetFloat64(c, vrs.as_ptr(), n, out.as_mut_ptr(), n),
                    fmi3SetFloat64(c, vrs.as_ptr(), n, out.as_ptr(), n),
                    fmi3SetDebugLogging(c, true, n, ptr::null()),
                    fmi3DeserializeFMUState(c, bytes.as_ptr(), n, &mut state),
                    fmi3GetDirectionalDerivative(
                        c,
                        vrs.as_ptr(),
                        n,
                        vrs.as_ptr(),
                        1,
                        out.as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        n,
                    ),
                    fmi3GetContinuousStates(c, out.as_mut_ptr(), n),
                    fmi3SetContinuousStates(c, out.as_ptr(), n),
                ]
            };
            assert!(
                statuses.iter().all(|s| *s == fmi3Status_fmi3Error),
                "{statuses:?}"
            );
            assert!(state.is_null());
            // SAFETY: c is live and freed once.
            unsafe { fmi3FreeInstance(c) };
        }
        // nValues other than nValueReferences, nSeed other than nKnowns.
        let name = format!("scalars-{kind:?}");
        let c = started(&name, kind);
        let mut two = [0.0; 2];
        // SAFETY: the arrays hold at least the counts the FMU may read.
        unsafe {
            assert_eq!(
                fmi3GetFloat64(c, vrs.as_ptr(), 1, two.as_mut_ptr(), 2),
                fmi3Status_fmi3Error
            );
        }
        assert!(messages_of(&name)
            .iter()
            .any(|m| m.contains("nValues = 2 differs from nValueReferences = 1")));
        // SAFETY: c is live and freed once.
        unsafe { fmi3FreeInstance(c) };
        let name = format!("seeds-{kind:?}");
        let c = started(&name, kind);
        // SAFETY: the arrays hold at least the counts the FMU may read.
        unsafe {
            assert_eq!(
                fmi3GetDirectionalDerivative(
                    c,
                    vrs.as_ptr(),
                    1,
                    vrs.as_ptr(),
                    1,
                    two.as_ptr(),
                    2,
                    out.as_mut_ptr(),
                    1
                ),
                fmi3Status_fmi3Error
            );
            fmi3FreeInstance(c);
        }
        assert!(messages_of(&name)
            .iter()
            .any(|m| m.contains("nSeed = 2, but 1 values are needed")));
    }
    // NULL out-pointers of the calls that report flags.
    let name = "nulls-cs";
    let c = started(name, Kind::CoSimulation);
    let mut flag = false;
    let mut time = 0.0;
    // SAFETY: the non-NULL pointers are live locals; the NULLs are refused.
    unsafe {
        assert_eq!(
            fmi3DoStep(
                c,
                0.0,
                1e-3,
                true,
                &mut flag,
                ptr::null_mut(),
                &mut flag,
                &mut time
            ),
            fmi3Status_fmi3Error
        );
        fmi3FreeInstance(c);
    }
    assert!(messages_of(name)
        .iter()
        .any(|m| m.contains("fmi3DoStep: terminateSimulation is NULL")));
    let name = "nulls-me";
    let c = started(name, Kind::ModelExchange);
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            fmi3UpdateDiscreteStates(
                c,
                &mut flag,
                &mut flag,
                &mut flag,
                &mut flag,
                &mut flag,
                ptr::null_mut()
            ),
            fmi3Status_fmi3Error
        );
        fmi3FreeInstance(c);
    }
    assert!(messages_of(name)
        .iter()
        .any(|m| m.contains("nextEventTime is NULL")));
    // A pointer that is not an instance of this library, and NULL.
    let foreign = [0u64; 4];
    // SAFETY: the pointer has 32 readable bytes and no tag; NULL is ignored.
    unsafe {
        let foreign = foreign.as_ptr().cast_mut().cast::<c_void>();
        assert_eq!(
            fmi3DoStep(foreign, 0.0, 1e-3, true, &mut flag, &mut flag, &mut flag, &mut time),
            fmi3Status_fmi3Error
        );
        assert_eq!(fmi3Reset(ptr::null_mut()), fmi3Status_fmi3Error);
        fmi3FreeInstance(foreign);
        fmi3FreeInstance(ptr::null_mut());
    }
}

#[test]
fn instantiation_refuses_what_these_fmus_cannot_serve_and_logs_why() {
    let environment = CString::new("refused").unwrap().into_raw().cast::<c_void>();
    let name = c"refused";
    let token = token();
    // SAFETY: NUL-terminated strings; the environment is leaked.
    unsafe {
        let with = |token: *const c_char, event_mode: bool, intermediate: usize| {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token,
                ptr::null(),
                false,
                false,
                event_mode,
                false,
                [0u32].as_ptr(),
                intermediate,
                environment,
                Some(capture),
                None,
            )
        };
        assert!(with(c"{not-a-token}".as_ptr(), false, 0).is_null());
        assert!(with(ptr::null(), false, 0).is_null());
        assert!(with(token.as_ptr(), true, 0).is_null());
        assert!(with(token.as_ptr(), false, 1).is_null());
        assert!(fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            environment,
            Some(capture),
            None,
            None,
            None,
        )
        .is_null());
        // A blank name, and no logger at all: refused, nothing logged, no crash.
        assert!(fmi3InstantiateModelExchange(
            c" ".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            environment,
            None
        )
        .is_null());
        // No logger is allowed: the instance works and stays silent.
        let c = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            true,
            ptr::null_mut(),
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3Error);
        fmi3FreeInstance(c);
    }
    restore_panic_messages();
    let messages = messages_of("refused");
    for expected in [
        "instantiationToken {not-a-token} does not match this FMU's",
        "instantiationToken is NULL",
        "eventModeUsed = true, but this FMU has no event mode",
        "nRequiredIntermediateVariables = 1",
        "no Scheduled Execution interface",
    ] {
        assert!(
            messages.iter().any(|m| m.contains(expected)),
            "{expected}: {messages:?}"
        );
    }
}

/// The real outputs and states of CompressorSuspension, and its inputs and
/// tunable parameters: the unknowns and knowns of the derivative tests.
fn reals(causalities: &[Causality]) -> Vec<u32> {
    table()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.value_type == ValueType::Real && causalities.contains(&v.causality))
        .map(|(vr, _)| vr as u32)
        .collect()
}

#[test]
fn adjoint_derivatives_are_the_transpose_of_the_directional_ones() {
    for kind in KINDS {
        let c = started(&format!("adjoint-{kind:?}"), kind);
        let unknowns = reals(&[Causality::Output]);
        let knowns = reals(&[Causality::Input]);
        assert!(unknowns.len() > 3 && knowns.len() > 3);
        let (nu, nk) = (unknowns.len(), knowns.len());
        let mut jacobian = vec![vec![0.0; nu]; nk];
        for (j, column) in jacobian.iter_mut().enumerate() {
            // SAFETY: the arrays hold the counts given.
            let s = unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    unknowns.as_ptr(),
                    nu,
                    &knowns[j],
                    1,
                    &1.0,
                    1,
                    column.as_mut_ptr(),
                    nu,
                )
            };
            assert_eq!(s, fmi3Status_fmi3OK);
        }
        assert!(jacobian.iter().flatten().any(|d| *d != 0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let seed: Vec<f64> = (0..nu).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut adjoint = vec![0.0; nk];
        // SAFETY: the arrays hold the counts given.
        let s = unsafe {
            fmi3GetAdjointDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nu,
                adjoint.as_mut_ptr(),
                nk,
            )
        };
        assert_eq!(s, fmi3Status_fmi3OK);
        for (j, value) in adjoint.iter().enumerate() {
            let expected: f64 = jacobian[j].iter().zip(&seed).map(|(d, s)| d * s).sum();
            // The same products summed in the same order: equal to the bit.
            assert_eq!(*value, expected, "known {j}");
        }
        // SAFETY: c is live and freed once.
        unsafe { fmi3FreeInstance(c) };
    }
}

/// Steps `c` (Co-Simulation) `n` times by 1 ms from `t` with the crank
/// speed rising; returns the sensor accelerations after each step.
fn run(c: fmi3Instance, t: f64, n: usize) -> Vec<f64> {
    let outputs = [vr("sensor.ax"), vr("sensor.ay"), vr("sensor.az")];
    let (mut flag, mut last) = (false, 0.0);
    let mut seen = Vec::new();
    for k in 0..n {
        let mut values = [0.0; 3];
        let time = t + k as f64 * 1e-3;
        // SAFETY: live instance and locals of the right counts.
        unsafe {
            assert_eq!(
                fmi3SetFloat64(c, &vr("crank.speed"), 1, &(40.0 + time), 1),
                fmi3Status_fmi3OK
            );
            let (a, b, d) = (
                &mut flag as *mut bool,
                &mut flag as *mut bool,
                &mut flag as *mut bool,
            );
            assert_eq!(
                fmi3DoStep(c, time, 1e-3, false, a, b, d, &mut last),
                fmi3Status_fmi3OK
            );
            assert_eq!(
                fmi3GetFloat64(c, outputs.as_ptr(), 3, values.as_mut_ptr(), 3),
                fmi3Status_fmi3OK
            );
        }
        seen.extend(values);
    }
    seen
}

#[test]
fn states_restore_across_instances_but_never_across_versions() {
    let a = started("state-a", Kind::CoSimulation);
    run(a, 0.0, 50);
    let mut state: fmi3FMUState = ptr::null_mut();
    let mut size = 0;
    let mut bytes = vec![0u8; MAX_STATE_BYTES];
    // SAFETY: live instance and locals.
    unsafe {
        assert_eq!(fmi3GetFMUState(a, &mut state), fmi3Status_fmi3OK);
        assert_eq!(
            fmi3SerializedFMUStateSize(a, state, &mut size),
            fmi3Status_fmi3OK
        );
        assert_eq!(
            fmi3SerializeFMUState(a, state, bytes.as_mut_ptr(), size),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3FreeFMUState(a, &mut state), fmi3Status_fmi3OK);
        assert!(state.is_null());
    }
    let expected = run(a, 0.05, 50);
    let b = started("state-b", Kind::CoSimulation);
    // SAFETY: live instance; the bytes were serialised above.
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(b, bytes.as_ptr(), size, &mut state),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3SetFMUState(b, state), fmi3Status_fmi3OK);
        fmi3FreeFMUState(b, &mut state);
    }
    assert_eq!(run(b, 0.05, 50), expected);
    // The same bytes offered to an FMI 2.0 instance of the same model.
    let guid = CString::new(models::by_identifier("CompressorSuspension").unwrap().guid).unwrap();
    let callbacks = Box::leak(Box::new(fmi_sys::fmi2::fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    }));
    // SAFETY: NUL-terminated strings and leaked callbacks.
    unsafe {
        let two = crate::ffi::fmi2::fmi2Instantiate(
            c"state-two".as_ptr(),
            fmi_sys::fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            callbacks,
            0,
            0,
        );
        let mut state2: *mut c_void = ptr::null_mut();
        assert_eq!(
            crate::ffi::fmi2::fmi2DeSerializeFMUstate(
                two,
                bytes.as_ptr().cast(),
                size,
                &mut state2
            ),
            fmi_sys::fmi2::fmi2Status_fmi2Error
        );
        assert!(state2.is_null());
        crate::ffi::fmi2::fmi2FreeInstance(two);
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
    restore_panic_messages();
}

#[test]
fn long_steps_end_promptly_or_are_refused_and_their_states_restore() {
    let (mut flag, mut last) = (false, 0.0);
    for h in [1e50, 1e308, f64::INFINITY] {
        let name = format!("long-{h}");
        let c = started(&name, Kind::CoSimulation);
        let (a, b, d) = (
            &mut flag as *mut bool,
            &mut flag as *mut bool,
            &mut flag as *mut bool,
        );
        // SAFETY: live instance and locals.
        let status = unsafe { fmi3DoStep(c, 0.0, h, false, a, b, d, &mut last) };
        assert_eq!(status, fmi3Status_fmi3Error, "{h}");
        assert!(
            messages_of(&name)
                .iter()
                .any(|m| m.contains("at most 1e9 s")),
            "{h}"
        );
        // SAFETY: c is live and freed once.
        unsafe { fmi3FreeInstance(c) };
    }
    // Steps that turn the crank by thousands of radians: the state taken
    // after them restores (its angle, sine and cosine agree).
    for h in [39.6459976730408, 82.0, 100.0, 200.0, 1e6] {
        let c = started("long-state", Kind::CoSimulation);
        let mut state: fmi3FMUState = ptr::null_mut();
        let (a, b, d) = (
            &mut flag as *mut bool,
            &mut flag as *mut bool,
            &mut flag as *mut bool,
        );
        // SAFETY: live instance and locals.
        unsafe {
            assert_eq!(
                fmi3DoStep(c, 0.0, h, false, a, b, d, &mut last),
                fmi3Status_fmi3OK,
                "{h}"
            );
            assert_eq!(fmi3GetFMUState(c, &mut state), fmi3Status_fmi3OK, "{h}");
            assert_eq!(fmi3SetFMUState(c, state), fmi3Status_fmi3OK, "{h}");
            fmi3FreeFMUState(c, &mut state);
            fmi3FreeInstance(c);
        }
    }
}

#[test]
fn eight_threads_of_instances_give_the_results_of_one() {
    let one = {
        let c = started("thread-reference", Kind::CoSimulation);
        let seen = run(c, 0.0, 400);
        // SAFETY: c is live and freed once.
        unsafe { fmi3FreeInstance(c) };
        seen
    };
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                scope.spawn(move || {
                    let c = started(&format!("thread-{k}"), Kind::CoSimulation);
                    let seen = run(c, 0.0, 400);
                    // SAFETY: c is live and freed once.
                    unsafe { fmi3FreeInstance(c) };
                    seen
                })
            })
            .collect();
        for handle in handles {
            assert_eq!(handle.join().unwrap(), one);
        }
    });
}

/// The phase a call that returned fmi3OK leads to.
fn next_phase(function: &str, kind: Kind, phase: Phase, restored: Option<Phase>) -> Phase {
    match function {
        "fmi3EnterInitializationMode" => Phase::InitializationMode,
        "fmi3ExitInitializationMode" => Phase::running(kind),
        "fmi3Terminate" => Phase::Terminated,
        "fmi3Reset" => Phase::Instantiated,
        "fmi3EnterEventMode" => Phase::EventMode,
        "fmi3EnterContinuousTimeMode" => Phase::ContinuousTimeMode,
        "fmi3SetFMUState" => restored.unwrap_or(phase),
        _ => phase,
    }
}

/// A million random calls through the C functions on an instance of
/// `kind`: none crashes, none returns a status beyond Error, every call
/// the standard forbids and every bad value is refused and leaves the
/// instance Terminated, and the outputs are always finite.
fn random_calls(kind: Kind, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let c = instantiate(&format!("random3-{kind:?}"), kind);
    // Every category off: a million refusals are not kept as messages.
    // SAFETY: c is a live instance.
    assert_eq!(
        unsafe { fmi3SetDebugLogging(c, false, 0, ptr::null()) },
        fmi3Status_fmi3OK
    );
    let table = table();
    let watched = reals(&[Causality::Output, Causality::CalculatedParameter]);
    let nx = crate::generic::registry::CompressorSuspensionEngine::state_count();
    let mut phase = Phase::Instantiated;
    let mut saved: Option<(fmi3FMUState, Phase)> = None;
    let functions: Vec<&str> = STANDARD
        .iter()
        .filter(|(f, _, _)| cells(f, kind).is_some())
        .map(|(f, _, _)| *f)
        .collect();
    let hot: &[&str] = match kind {
        Kind::CoSimulation => &[
            "fmi3DoStep",
            "fmi3SetFloat64",
            "fmi3GetFloat64",
            "fmi3Reset",
        ],
        Kind::ModelExchange => &[
            "fmi3SetTime",
            "fmi3SetContinuousStates",
            "fmi3GetContinuousStateDerivatives",
            "fmi3SetFloat64",
            "fmi3Reset",
        ],
    };
    let mut time = 0.0;
    let mut calls = 0u64;
    let mut accepted = 0u64;
    let mut flags = [false; 5];
    // Whether the instance runs, or was terminated by fmi3Terminate after running.
    let mut ran = false;
    while calls < 1_000_000 {
        let function = if rng.random_bool(0.3) {
            hot[rng.random_range(0..hot.len())]
        } else {
            functions[rng.random_range(0..functions.len())]
        };
        let draw = Draw::new(&mut rng, table, time, nx);
        let Draw {
            vr,
            value,
            h,
            t,
            ref states,
        } = draw;
        let mut real = 0.0;
        let mut int = 0;
        let mut buffer = vec![0.0; nx];
        let [a, b, d, ..] = &mut flags;
        // SAFETY: every pointer is to a live local of the right type and count.
        let status = unsafe {
            match function {
                "fmi3DoStep" => fmi3DoStep(c, t, h, true, a, b, d, &mut real),
                "fmi3SetTime" => fmi3SetTime(c, t + rng.random_range(0.0..1e-3)),
                "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, states.as_ptr(), nx),
                "fmi3GetContinuousStateDerivatives" => {
                    fmi3GetContinuousStateDerivatives(c, buffer.as_mut_ptr(), nx)
                }
                "fmi3SetFloat64" => fmi3SetFloat64(c, &vr, 1, &value, 1),
                "fmi3SetInt32" => fmi3SetInt32(c, &vr, 1, &(value as i32), 1),
                "fmi3SetBoolean" => fmi3SetBoolean(c, &vr, 1, &(value > 30.0), 1),
                "fmi3GetFloat64" => fmi3GetFloat64(c, &vr, 1, &mut real, 1),
                "fmi3GetInt32" => fmi3GetInt32(c, &vr, 1, &mut int, 1),
                "fmi3EnterInitializationMode" => {
                    fmi3EnterInitializationMode(c, false, 0.0, value.clamp(-1e3, 1e3), false, 0.0)
                }
                "fmi3GetFMUState" => {
                    let mut state = saved.map_or(ptr::null_mut(), |(s, _)| s);
                    let s = fmi3GetFMUState(c, &mut state);
                    if s == fmi3Status_fmi3OK {
                        saved = Some((state, phase));
                    }
                    s
                }
                "fmi3SetFMUState" => match saved {
                    Some((state, _)) => fmi3SetFMUState(c, state),
                    None => fmi3SetFMUState(c, ptr::null_mut()),
                },
                "fmi3FreeFMUState" => {
                    let mut state = saved.take().map_or(ptr::null_mut(), |(s, _)| s);
                    fmi3FreeFMUState(c, &mut state)
                }
                other => call_with_valid_arguments(c, other),
            }
        };
        calls += 1;
        assert!(
            [
                fmi3Status_fmi3OK,
                fmi3Status_fmi3Warning,
                fmi3Status_fmi3Error
            ]
            .contains(&status),
            "call {calls}: {function} returned {status}"
        );
        let bad_value = match function {
            "fmi3SetFloat64" => draw.bad_value(),
            "fmi3SetContinuousStates" => draw.bad_states(),
            "fmi3DoStep" => draw.bad_step(time),
            _ => false,
        };
        if bad_value || !standard_allows(function, kind, phase) {
            assert_eq!(
                status,
                fmi3Status_fmi3Error,
                "call {calls}: {function} {value} {t} {h} in {}",
                phase.name(Version::Fmi3)
            );
        }
        if status != fmi3Status_fmi3OK {
            // FMI 3.0: an fmi3Error leaves the instance Terminated, perhaps
            // with values that were never initialised.
            phase = Phase::Terminated;
            ran = false;
            continue;
        }
        accepted += 1;
        phase = next_phase(function, kind, phase, saved.map(|(_, p)| p));
        ran = match phase {
            Phase::Instantiated | Phase::InitializationMode => false,
            Phase::Terminated => ran && function != "fmi3SetFMUState",
            _ => true,
        };
        let mut now = time;
        // SAFETY: now is a live f64.
        if unsafe { fmi3GetFloat64(c, &0, 1, &mut now, 1) } == fmi3Status_fmi3OK {
            time = now;
        }
        calls += 1;
        if ran {
            let mut values = vec![0.0; watched.len()];
            // SAFETY: both arrays hold watched.len() elements.
            let s = unsafe {
                fmi3GetFloat64(
                    c,
                    watched.as_ptr(),
                    watched.len(),
                    values.as_mut_ptr(),
                    watched.len(),
                )
            };
            calls += 1;
            assert_eq!(
                s,
                fmi3Status_fmi3OK,
                "call {calls}: outputs after {function} in {}",
                phase.name(Version::Fmi3)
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
            fmi3FreeFMUState(c, &mut state);
        }
        fmi3FreeInstance(c);
    }
}

#[test]
#[ignore = "a million calls: run with --release -- --ignored"]
fn a_million_random_fmi3_co_simulation_calls_never_crash_and_never_accept_an_illegal_call() {
    random_calls(Kind::CoSimulation, 22);
}

#[test]
#[ignore = "a million calls: run with --release -- --ignored"]
fn a_million_random_fmi3_model_exchange_calls_never_crash_and_never_accept_an_illegal_call() {
    random_calls(Kind::ModelExchange, 23);
}
