//! The exported functions called through their C signatures, in-process, on
//! CompressorSuspension instances of both interfaces: the standard's call
//! tables cell by cell, the counts the C arguments carry, and a seeded random
//! sequence of a million calls per interface.

use std::ffi::CString;
use std::sync::{Mutex, Once};

use compressor_physics::blocks::compressor_suspension::{BodyValue, CompressorSuspension};
use compressor_physics::blocks::{Block, Causality, Role, ValueType, Variable};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::ffi::random_calls::Draw;

use super::*;
use crate::generic::engine::Engine;
use crate::generic::machine::{Call, Phase, Version};
use crate::generic::snapshot::MAX_STATE_BYTES;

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

fn table() -> &'static [Variable<Role<BodyValue>>] {
    &CompressorSuspension::interface().variables
}

fn vr(name: &str) -> u32 {
    CompressorSuspension::interface()
        .value_reference(name)
        .unwrap()
}

fn type_of(kind: Kind) -> fmi2Type {
    match kind {
        Kind::ModelExchange => fmi2Type_fmi2ModelExchange,
        Kind::CoSimulation => fmi2Type_fmi2CoSimulation,
    }
}

fn instantiate(name: &str, kind: Kind) -> fmi2Component {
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
    let guid = CString::new(models::by_identifier("CompressorSuspension").unwrap().guid).unwrap();
    // SAFETY: NUL-terminated strings; the callbacks are leaked, so they outlive the instance.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            type_of(kind),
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

fn started(name: &str, kind: Kind) -> fmi2Component {
    let c = instantiate(name, kind);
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

const KINDS: [Kind; 2] = [Kind::CoSimulation, Kind::ModelExchange];

#[test]
fn caller_counts_are_checked_before_any_array_is_touched() {
    for kind in KINDS {
        let name = format!("counts-{kind:?}");
        let c = started(&name, kind);
        let vrs = [1u32];
        let mut out = [0.0f64];
        let ints = [8];
        let mut bytes = [0u8; 8];
        let mut state: fmi2FMUstate = ptr::null_mut();
        for n in [table().len() + 1, 1 << 32, usize::MAX] {
            // SAFETY: the arrays hold one element; the count is refused before they are read.
            unsafe {
                assert_eq!(
                    fmi2GetReal(c, vrs.as_ptr(), n, out.as_mut_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetReal(c, vrs.as_ptr(), n, out.as_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetInteger(c, vrs.as_ptr(), n, ints.as_ptr()),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetRealInputDerivatives(c, vrs.as_ptr(), n, ints.as_ptr(), out.as_ptr()),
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
                assert_eq!(
                    fmi2GetDirectionalDerivative(
                        c,
                        vrs.as_ptr(),
                        n,
                        vrs.as_ptr(),
                        1,
                        out.as_ptr(),
                        out.as_mut_ptr()
                    ),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2GetContinuousStates(c, out.as_mut_ptr(), n),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2SetContinuousStates(c, out.as_ptr(), n),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2GetDerivatives(c, out.as_mut_ptr(), n),
                    fmi2Status_fmi2Error
                );
                assert_eq!(
                    fmi2GetEventIndicators(c, out.as_mut_ptr(), n),
                    fmi2Status_fmi2Error
                );
            }
        }
        assert!(state.is_null());
        let messages = messages_of(&name);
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
        let reals: Vec<u32> = (0..table().len() as u32)
            .filter(|vr| table()[*vr as usize].value_type == ValueType::Real)
            .collect();
        let mut values = vec![0.0; reals.len()];
        // SAFETY: both arrays hold reals.len() elements.
        let status = unsafe { fmi2GetReal(c, reals.as_ptr(), reals.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2Status_fmi2OK);
        // SAFETY: c is live and freed once.
        unsafe { fmi2FreeInstance(c) };
    }
}

/// The FMI 2.0.5 call tables (sections 3.2.3 and 4.2.4), per function for
/// each interface's phases: `i n v m c f t e x` mark Instantiated,
/// InitializationMode, Event Mode, Continuous-Time Mode, StepComplete,
/// StepFailed, Terminated, Error and Fatal; `-` a function of the other
/// interface only.
const STANDARD: &[(&str, &str, &str)] = &[
    // (function, Co-Simulation, Model Exchange)
    ("fmi2SetDebugLogging", "incfte", "invmte"),
    ("fmi2SetupExperiment", "i", "i"),
    ("fmi2EnterInitializationMode", "i", "i"),
    ("fmi2ExitInitializationMode", "n", "n"),
    ("fmi2Terminate", "cf", "vm"),
    ("fmi2Reset", "incfte", "invmte"),
    ("fmi2GetReal", "ncfte", "nvmte"),
    ("fmi2GetInteger", "ncfte", "nvmte"),
    ("fmi2GetBoolean", "ncfte", "nvmte"),
    ("fmi2GetString", "ncfte", "nvmte"),
    ("fmi2SetReal", "inc", "invm"),
    ("fmi2SetInteger", "inc", "inv"),
    ("fmi2SetBoolean", "inc", "inv"),
    ("fmi2SetString", "inc", "inv"),
    ("fmi2GetFMUstate", "incfte", "invmte"),
    ("fmi2SetFMUstate", "incfte", "invmte"),
    ("fmi2FreeFMUstate", "incfte", "invmte"),
    ("fmi2SerializedFMUstateSize", "incfte", "invmte"),
    ("fmi2SerializeFMUstate", "incfte", "invmte"),
    ("fmi2DeSerializeFMUstate", "incfte", "invmte"),
    ("fmi2GetDirectionalDerivative", "ncfte", "nvmte"),
    ("fmi2SetRealInputDerivatives", "inc", "-"),
    ("fmi2GetRealOutputDerivatives", "cfte", "-"),
    ("fmi2DoStep", "c", "-"),
    // Only in StepInProgress, which a synchronous FMU never enters.
    ("fmi2CancelStep", "", "-"),
    ("fmi2GetStatus", "cft", "-"),
    ("fmi2GetRealStatus", "cft", "-"),
    ("fmi2GetIntegerStatus", "cft", "-"),
    ("fmi2GetBooleanStatus", "cft", "-"),
    ("fmi2GetStringStatus", "cft", "-"),
    ("fmi2EnterEventMode", "-", "vm"),
    ("fmi2NewDiscreteStates", "-", "v"),
    ("fmi2EnterContinuousTimeMode", "-", "v"),
    ("fmi2CompletedIntegratorStep", "-", "m"),
    // In Event Mode only for a pure discrete-time FMU, which these are not.
    ("fmi2SetTime", "-", "m"),
    ("fmi2SetContinuousStates", "-", "m"),
    ("fmi2GetEventIndicators", "-", "nvmte"),
    ("fmi2GetContinuousStates", "-", "nvmte"),
    ("fmi2GetDerivatives", "-", "nvmte"),
    ("fmi2GetNominalsOfContinuousStates", "-", "invmte"),
];

const PHASES: [(char, Phase); 9] = [
    ('i', Phase::Instantiated),
    ('n', Phase::InitializationMode),
    ('v', Phase::EventMode),
    ('m', Phase::ContinuousTimeMode),
    ('c', Phase::StepComplete),
    ('f', Phase::StepFailed),
    ('t', Phase::Terminated),
    ('e', Phase::Error),
    ('x', Phase::Fatal),
];

fn call_of(function: &str) -> Call {
    let typed = |f: &str| {
        ["Real", "Integer", "Boolean", "String"]
            .iter()
            .any(|t| f.ends_with(t))
    };
    match function {
        "fmi2SetDebugLogging" => Call::SetDebugLogging,
        "fmi2SetupExperiment" => Call::SetupExperiment,
        "fmi2EnterInitializationMode" => Call::EnterInitializationMode,
        "fmi2ExitInitializationMode" => Call::ExitInitializationMode,
        "fmi2Terminate" => Call::Terminate,
        "fmi2Reset" => Call::Reset,
        "fmi2SetReal" => Call::SetReal,
        f if f.starts_with("fmi2Get") && typed(f) && !f.contains("Status") => Call::GetValues,
        f if f.starts_with("fmi2Set") && typed(f) => Call::SetDiscrete,
        "fmi2SetFMUstate" => Call::RestoreState,
        f if f.contains("FMUstate") => Call::SaveState,
        "fmi2GetDirectionalDerivative" => Call::GetDirectionalDerivative,
        "fmi2SetRealInputDerivatives" => Call::SetInputDerivatives,
        "fmi2GetRealOutputDerivatives" => Call::GetOutputDerivatives,
        "fmi2DoStep" => Call::DoStep,
        "fmi2CancelStep" => Call::CancelStep,
        "fmi2EnterEventMode" => Call::EnterEventMode,
        "fmi2NewDiscreteStates" => Call::NewDiscreteStates,
        "fmi2EnterContinuousTimeMode" => Call::EnterContinuousTimeMode,
        "fmi2CompletedIntegratorStep" => Call::CompletedIntegratorStep,
        "fmi2SetTime" => Call::SetTime,
        "fmi2SetContinuousStates" => Call::SetContinuousStates,
        "fmi2GetEventIndicators" => Call::GetEventIndicators,
        "fmi2GetContinuousStates" => Call::GetContinuousStates,
        "fmi2GetDerivatives" => Call::GetDerivatives,
        "fmi2GetNominalsOfContinuousStates" => Call::GetNominals,
        _ => Call::GetStatus,
    }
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

#[test]
fn every_function_and_phase_cell_follows_the_standard() {
    let mut checked = 0;
    for kind in KINDS {
        for (function, _, _) in STANDARD {
            let call = call_of(function);
            let own = call.interface().is_none_or(|k| k == kind);
            assert_eq!(
                own,
                cells(function, kind).is_some(),
                "{function} in {kind:?}"
            );
            if !own {
                continue;
            }
            for (_, phase) in PHASES.iter().filter(|(_, p)| p.belongs_to(kind)) {
                assert_eq!(
                    call.is_allowed_in(Version::Fmi2, *phase),
                    standard_allows(function, kind, *phase),
                    "{function} in {} ({kind:?})",
                    phase.name(Version::Fmi2)
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 400, "{checked} cells");
}

/// Calls `function` with harmless valid arguments; returns its status.
fn call_with_valid_arguments(c: fmi2Component, function: &str) -> fmi2Status {
    let speed = vr("crank.speed");
    let sensor = vr("sensor.ax");
    let coils = vr("spring.Na");
    let gravity = vr("mount.gravityStiffness");
    let (mut real, mut int, mut boolean) = (0.0, 0, 0);
    let mut text: fmi2String = ptr::null();
    let mut status_out = 0;
    let mut size = 0usize;
    let mut state: fmi2FMUstate = ptr::null_mut();
    let order = 1;
    let category = c"logCalls".as_ptr();
    let nx = crate::generic::registry::CompressorSuspensionEngine::state_count();
    let mut states = vec![0.0; nx];
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let (mut event, mut terminate) = (0, 0);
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
                    "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, state, &mut size),
                    "fmi2SerializeFMUstate" => {
                        fmi2SerializeFMUstate(c, state, buffer.as_mut_ptr().cast(), buffer.len())
                    }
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
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut status_out),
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
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, &mut info),
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                fmi2CompletedIntegratorStep(c, 1, &mut event, &mut terminate)
            }
            "fmi2SetTime" => fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, states.as_ptr(), nx),
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, ptr::null_mut(), 0),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, states.as_mut_ptr(), nx),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, states.as_mut_ptr(), nx),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, states.as_mut_ptr(), nx)
            }
            other => panic!("no call for {other}"),
        }
    }
}

/// An instance of `kind` brought to `phase` through the C functions.
fn in_phase(name: &str, kind: Kind, phase: Phase) -> fmi2Component {
    let c = instantiate(name, kind);
    // SAFETY: c is a live instance.
    unsafe {
        if phase != Phase::Instantiated {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
        }
        if !matches!(phase, Phase::Instantiated | Phase::InitializationMode) {
            fmi2ExitInitializationMode(c);
        }
        if phase == Phase::ContinuousTimeMode {
            fmi2EnterContinuousTimeMode(c);
        }
        if phase == Phase::Terminated {
            fmi2Terminate(c);
        }
    }
    c
}

#[test]
fn every_function_is_refused_exactly_where_the_standard_forbids_it() {
    for kind in KINDS {
        let reachable: Vec<Phase> = [
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::EventMode,
            Phase::ContinuousTimeMode,
            Phase::StepComplete,
            Phase::Terminated,
        ]
        .into_iter()
        .filter(|p| p.belongs_to(kind))
        .collect();
        for (function, _, _) in STANDARD {
            for phase in &reachable {
                let name = format!("cell-{kind:?}-{function}-{}", phase.name(Version::Fmi2));
                let c = in_phase(&name, kind, *phase);
                let status = call_with_valid_arguments(c, function);
                let messages = messages_of(&name);
                let refused = |what: &str| messages.iter().any(|m| m.contains(what));
                if standard_allows(function, kind, *phase) {
                    assert!(
                        !refused("illegal call sequence"),
                        "{function} refused in {}",
                        phase.name(Version::Fmi2)
                    );
                    assert!(
                        !refused("instantiated for"),
                        "{function} refused in {kind:?}"
                    );
                } else {
                    assert_eq!(
                        status,
                        fmi2Status_fmi2Error,
                        "{function} in {} ({kind:?})",
                        phase.name(Version::Fmi2)
                    );
                    // Functions the FMU does not provide, and those of the
                    // other interface, say so instead.
                    assert!(
                        refused("illegal call sequence")
                            || refused("not supported")
                            || refused("instantiated for"),
                        "{function} in {} ({kind:?}): {messages:?}",
                        phase.name(Version::Fmi2)
                    );
                }
                // SAFETY: c is live and freed once.
                unsafe { fmi2FreeInstance(c) };
            }
        }
    }
}

/// Every real output and calculated parameter, read in one call.
fn observed() -> Vec<u32> {
    table()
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

/// The phase a call that returned fmi2OK leads to.
fn next_phase(function: &str, kind: Kind, phase: Phase, restored: Option<Phase>) -> Phase {
    match function {
        "fmi2EnterInitializationMode" => Phase::InitializationMode,
        "fmi2ExitInitializationMode" => Phase::running(kind),
        "fmi2Terminate" => Phase::Terminated,
        "fmi2Reset" => Phase::Instantiated,
        "fmi2EnterEventMode" => Phase::EventMode,
        "fmi2EnterContinuousTimeMode" => Phase::ContinuousTimeMode,
        "fmi2SetFMUstate" => restored.unwrap_or(phase),
        _ => phase,
    }
}

/// A million random calls through the C functions on an instance of
/// `kind`: none crashes, none returns a status beyond Error, every call the
/// standard forbids and every bad value is refused, and the outputs are
/// always finite.
fn random_calls(kind: Kind, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let c = instantiate(&format!("random-{kind:?}"), kind);
    let table = table();
    let watched = observed();
    let nx = crate::generic::registry::CompressorSuspensionEngine::state_count();
    let mut phase = Phase::Instantiated;
    let mut saved: Option<(fmi2FMUstate, Phase)> = None;
    let functions: Vec<&str> = STANDARD
        .iter()
        .filter(|(f, _, _)| cells(f, kind).is_some())
        .map(|(f, _, _)| *f)
        .collect();
    let hot: &[&str] = match kind {
        Kind::CoSimulation => &[
            "fmi2DoStep",
            "fmi2SetReal",
            "fmi2GetReal",
            "corrupted state",
        ],
        Kind::ModelExchange => &[
            "fmi2SetTime",
            "fmi2SetContinuousStates",
            "fmi2GetDerivatives",
            "fmi2SetReal",
            "corrupted state",
        ],
    };
    let mut time = 0.0;
    let mut calls = 0u64;
    let mut accepted = 0u64;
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
        // SAFETY: every pointer is to a live local of the right type and count.
        let status = unsafe {
            match function {
                "fmi2DoStep" => fmi2DoStep(c, t, h, 1),
                "fmi2SetTime" => fmi2SetTime(c, t + rng.random_range(0.0..1e-3)),
                "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, states.as_ptr(), nx),
                "fmi2GetDerivatives" => fmi2GetDerivatives(c, buffer.as_mut_ptr(), nx),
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
                    let mut bytes = [0u8; MAX_STATE_BYTES];
                    let mut size = 0;
                    if fmi2GetFMUstate(c, &mut state) == fmi2Status_fmi2OK {
                        fmi2SerializedFMUstateSize(c, state, &mut size);
                        fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size);
                        fmi2FreeFMUstate(c, &mut state);
                    }
                    let bit = rng.random_range(0..size.max(1) * 8);
                    bytes[bit / 8] ^= 1 << (bit % 8);
                    let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), size, &mut state);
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
            "fmi2SetReal" => draw.bad_value(),
            "fmi2SetContinuousStates" => draw.bad_states(),
            "fmi2DoStep" => draw.bad_step(time),
            _ => false,
        };
        if bad_value {
            assert_eq!(
                status, fmi2Status_fmi2Error,
                "call {calls}: {function} {value} {t} {h}"
            );
        }
        if function != "corrupted state" && !standard_allows(function, kind, phase) {
            assert_eq!(
                status,
                fmi2Status_fmi2Error,
                "call {calls}: {function} in {}",
                phase.name(Version::Fmi2)
            );
        }
        if status != fmi2Status_fmi2OK {
            continue;
        }
        accepted += 1;
        phase = next_phase(function, kind, phase, saved.map(|(_, p)| p));
        if kind == Kind::CoSimulation {
            let mut now = time;
            // SAFETY: now is a live f64.
            if unsafe { fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut now) }
                == fmi2Status_fmi2OK
            {
                time = now;
            }
        }
        if matches!(
            phase,
            Phase::StepComplete | Phase::Terminated | Phase::EventMode | Phase::ContinuousTimeMode
        ) {
            let mut values = vec![0.0; watched.len()];
            // SAFETY: both arrays hold watched.len() elements.
            let s = unsafe { fmi2GetReal(c, watched.as_ptr(), watched.len(), values.as_mut_ptr()) };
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

#[test]
#[ignore = "a million calls: run with --release -- --ignored"]
fn a_million_random_co_simulation_calls_never_crash_and_never_accept_an_illegal_call() {
    random_calls(Kind::CoSimulation, 12);
}

#[test]
#[ignore = "a million calls: run with --release -- --ignored"]
fn a_million_random_model_exchange_calls_never_crash_and_never_accept_an_illegal_call() {
    random_calls(Kind::ModelExchange, 13);
}
