//! The master's only `unsafe`: one FMI 2.0 instance (Co-Simulation or Model
//! Exchange) called
//! through the function table the `fmi` crate loaded (fmi-sys bindings), with
//! the master's own callbacks so that every instance keeps its own log.

use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use fmi_sys::fmi2 as raw;

/// An FMI status as the C API returns it.
pub type Status = raw::fmi2Status;

/// `fmi2OK`.
pub const OK: Status = raw::fmi2Status_fmi2OK;
/// `fmi2Warning`.
pub const WARNING: Status = raw::fmi2Status_fmi2Warning;

/// How many messages an instance keeps.
const KEPT: usize = 16;

/// One message an FMU logged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogMessage {
    /// The status it was logged with.
    pub status: Status,
    /// Its category.
    pub category: String,
    /// Its text, formatted.
    pub text: String,
}

/// The messages of one instance, newest last.
#[derive(Debug, Default)]
pub struct InstanceLog {
    messages: Mutex<VecDeque<LogMessage>>,
    logged: AtomicU64,
}

impl InstanceLog {
    /// How many messages were logged so far (cheap: no lock).
    pub fn count(&self) -> u64 {
        self.logged.load(Ordering::Acquire)
    }

    /// The newest message, if any was logged after `count` messages.
    pub fn newest_since(&self, count: u64) -> Option<LogMessage> {
        if self.count() == count {
            return None;
        }
        self.messages.lock().ok()?.back().cloned()
    }

    fn push(&self, message: LogMessage) {
        self.logged.fetch_add(1, Ordering::AcqRel);
        if let Ok(mut queue) = self.messages.lock() {
            if queue.len() == KEPT {
                queue.pop_front();
            }
            queue.push_back(message);
        }
    }

    /// Takes every kept message, oldest first.
    pub fn take(&self) -> Vec<LogMessage> {
        self.messages
            .lock()
            .map(|mut q| q.drain(..).collect())
            .unwrap_or_default()
    }
}

extern "C" {
    /// The variadic logger of `logger.c`.
    fn suspension_master_logger(
        environment: raw::fmi2ComponentEnvironment,
        instance: raw::fmi2String,
        status: raw::fmi2Status,
        category: raw::fmi2String,
        message: raw::fmi2String,
        ...
    );
}

/// Called by `logger.c` with one formatted message.
#[no_mangle]
extern "C" fn suspension_master_log_sink(
    environment: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    text: *const c_char,
) {
    if environment.is_null() || text.is_null() {
        return;
    }
    let text_of = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: logger.c passes NUL-terminated strings (the FMU's category, its own buffer).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let message = LogMessage {
        status: Status::try_from(status).unwrap_or(raw::fmi2Status_fmi2Error),
        category: text_of(category),
        text: text_of(text),
    };
    // SAFETY: the environment is the `InstanceLog` box of a live `Instance`: it is
    // passed to fmi2Instantiate and freed only after fmi2FreeInstance returned.
    let log = unsafe { &*(environment as *const InstanceLog) };
    // Never unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| log.push(message)));
}

/// Which FMI 2.0 interface an instance serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// Co-Simulation: the FMU steps itself (`fmi2DoStep`).
    CoSimulation,
    /// Model Exchange: the importer's solver integrates the FMU's states.
    ModelExchange,
}

/// The functions an instance of `interface` needs, checked when it is made.
fn missing_function(b: &raw::Fmi2Binding, interface: Interface) -> Option<&'static str> {
    let common = exports(b)
        .into_iter()
        .find(|(name, ok)| !ok && NEEDED.contains(name))
        .map(|(name, _)| name);
    common.or_else(|| match interface {
        Interface::CoSimulation => b.fmi2DoStep.is_err().then_some("fmi2DoStep"),
        Interface::ModelExchange => model_exchange_exports(b)
            .into_iter()
            .find(|(_, ok)| !ok)
            .map(|(name, _)| name),
    })
}

/// The common functions a master session calls; an FMU may lack the others.
const NEEDED: [&str; 12] = [
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
];

/// The Model Exchange functions a strongly coupled run calls.
fn model_exchange_exports(b: &raw::Fmi2Binding) -> [(&'static str, bool); 9] {
    [
        ("fmi2SetTime", b.fmi2SetTime.is_ok()),
        ("fmi2SetContinuousStates", b.fmi2SetContinuousStates.is_ok()),
        ("fmi2GetContinuousStates", b.fmi2GetContinuousStates.is_ok()),
        ("fmi2GetDerivatives", b.fmi2GetDerivatives.is_ok()),
        (
            "fmi2GetNominalsOfContinuousStates",
            b.fmi2GetNominalsOfContinuousStates.is_ok(),
        ),
        ("fmi2EnterEventMode", b.fmi2EnterEventMode.is_ok()),
        ("fmi2NewDiscreteStates", b.fmi2NewDiscreteStates.is_ok()),
        (
            "fmi2EnterContinuousTimeMode",
            b.fmi2EnterContinuousTimeMode.is_ok(),
        ),
        (
            "fmi2CompletedIntegratorStep",
            b.fmi2CompletedIntegratorStep.is_ok(),
        ),
    ]
}

/// What `fmi2NewDiscreteStates` reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    /// Another event iteration is needed.
    pub new_discrete_states_needed: bool,
    /// The FMU asks to end the run.
    pub terminate_simulation: bool,
    /// The continuous states changed: read them again.
    pub values_of_continuous_states_changed: bool,
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

/// Every common and Co-Simulation function of FMI 2.0 and whether the
/// library exports it.
fn exports(b: &raw::Fmi2Binding) -> [(&'static str, bool); 34] {
    [
        ("fmi2CancelStep", b.fmi2CancelStep.is_ok()),
        ("fmi2DeSerializeFMUstate", b.fmi2DeSerializeFMUstate.is_ok()),
        ("fmi2DoStep", b.fmi2DoStep.is_ok()),
        (
            "fmi2EnterInitializationMode",
            b.fmi2EnterInitializationMode.is_ok(),
        ),
        (
            "fmi2ExitInitializationMode",
            b.fmi2ExitInitializationMode.is_ok(),
        ),
        ("fmi2FreeFMUstate", b.fmi2FreeFMUstate.is_ok()),
        ("fmi2FreeInstance", b.fmi2FreeInstance.is_ok()),
        ("fmi2GetBoolean", b.fmi2GetBoolean.is_ok()),
        ("fmi2GetBooleanStatus", b.fmi2GetBooleanStatus.is_ok()),
        (
            "fmi2GetDirectionalDerivative",
            b.fmi2GetDirectionalDerivative.is_ok(),
        ),
        ("fmi2GetFMUstate", b.fmi2GetFMUstate.is_ok()),
        ("fmi2GetInteger", b.fmi2GetInteger.is_ok()),
        ("fmi2GetIntegerStatus", b.fmi2GetIntegerStatus.is_ok()),
        ("fmi2GetReal", b.fmi2GetReal.is_ok()),
        (
            "fmi2GetRealOutputDerivatives",
            b.fmi2GetRealOutputDerivatives.is_ok(),
        ),
        ("fmi2GetRealStatus", b.fmi2GetRealStatus.is_ok()),
        ("fmi2GetStatus", b.fmi2GetStatus.is_ok()),
        ("fmi2GetString", b.fmi2GetString.is_ok()),
        ("fmi2GetStringStatus", b.fmi2GetStringStatus.is_ok()),
        ("fmi2GetTypesPlatform", b.fmi2GetTypesPlatform.is_ok()),
        ("fmi2GetVersion", b.fmi2GetVersion.is_ok()),
        ("fmi2Instantiate", b.fmi2Instantiate.is_ok()),
        ("fmi2Reset", b.fmi2Reset.is_ok()),
        ("fmi2SerializeFMUstate", b.fmi2SerializeFMUstate.is_ok()),
        (
            "fmi2SerializedFMUstateSize",
            b.fmi2SerializedFMUstateSize.is_ok(),
        ),
        ("fmi2SetBoolean", b.fmi2SetBoolean.is_ok()),
        ("fmi2SetDebugLogging", b.fmi2SetDebugLogging.is_ok()),
        ("fmi2SetFMUstate", b.fmi2SetFMUstate.is_ok()),
        ("fmi2SetInteger", b.fmi2SetInteger.is_ok()),
        ("fmi2SetReal", b.fmi2SetReal.is_ok()),
        (
            "fmi2SetRealInputDerivatives",
            b.fmi2SetRealInputDerivatives.is_ok(),
        ),
        ("fmi2SetString", b.fmi2SetString.is_ok()),
        ("fmi2SetupExperiment", b.fmi2SetupExperiment.is_ok()),
        ("fmi2Terminate", b.fmi2Terminate.is_ok()),
    ]
}

/// The common and Co-Simulation functions of FMI 2.0 that the shared
/// library at `path` does not export, after loading it; Err when it cannot
/// be loaded on this platform at all.
pub fn missing_cs_functions(path: &std::path::Path) -> Result<Vec<&'static str>, String> {
    // SAFETY: loading runs the library's initialisers; the caller has checked
    // that it is an ELF shared object for this platform.
    let b = unsafe { raw::Fmi2Binding::new(path) }.map_err(|e| e.to_string())?;
    Ok(exports(&b)
        .iter()
        .filter(|(_, ok)| !ok)
        .map(|(name, _)| *name)
        .collect())
}

/// The FMI 3.0 functions of Model Exchange and Co-Simulation (the common
/// ones included) that the shared library at `path` does not export; Err
/// when it cannot be loaded on this platform at all.
pub fn missing_fmi3_functions(path: &std::path::Path) -> Result<Vec<&'static str>, String> {
    // SAFETY: loading runs the library's initialisers; the caller has checked
    // that it is an ELF shared object for this platform.
    let b = unsafe { fmi_sys::fmi3::Fmi3Binding::new(path) }.map_err(|e| e.to_string())?;
    macro_rules! exported {
        ($($function:ident),* $(,)?) => {
            [$((stringify!($function), b.$function.is_ok())),*]
        };
    }
    let functions = exported!(
        fmi3GetVersion,
        fmi3SetDebugLogging,
        fmi3InstantiateModelExchange,
        fmi3InstantiateCoSimulation,
        fmi3FreeInstance,
        fmi3EnterInitializationMode,
        fmi3ExitInitializationMode,
        fmi3EnterEventMode,
        fmi3Terminate,
        fmi3Reset,
        fmi3GetFloat64,
        fmi3SetFloat64,
        fmi3GetInt32,
        fmi3SetInt32,
        fmi3GetInt64,
        fmi3SetInt64,
        fmi3GetBoolean,
        fmi3SetBoolean,
        fmi3GetString,
        fmi3SetString,
        fmi3GetFMUState,
        fmi3SetFMUState,
        fmi3FreeFMUState,
        fmi3SerializedFMUStateSize,
        fmi3SerializeFMUState,
        fmi3DeserializeFMUState,
        fmi3GetDirectionalDerivative,
        fmi3GetAdjointDerivative,
        fmi3UpdateDiscreteStates,
        fmi3EnterContinuousTimeMode,
        fmi3CompletedIntegratorStep,
        fmi3SetTime,
        fmi3SetContinuousStates,
        fmi3GetContinuousStateDerivatives,
        fmi3GetEventIndicators,
        fmi3GetContinuousStates,
        fmi3GetNominalsOfContinuousStates,
        fmi3GetNumberOfEventIndicators,
        fmi3GetNumberOfContinuousStates,
        fmi3EnterStepMode,
        fmi3GetOutputDerivatives,
        fmi3DoStep,
    );
    Ok(functions
        .iter()
        .filter(|(_, ok)| !ok)
        .map(|(name, _)| *name)
        .collect())
}

/// One live instance; freed on drop.
pub struct Instance {
    binding: raw::Fmi2Binding,
    component: raw::fmi2Component,
    _callbacks: Box<raw::fmi2CallbackFunctions>,
    log: Box<InstanceLog>,
}

/// Why an instance could not be made.
pub enum InstantiateError {
    /// The library lacks a function.
    Missing(&'static str),
    /// A name, GUID or location holds a NUL byte.
    Nul,
    /// `fmi2Instantiate` returned NULL; the FMU's messages.
    Refused(Vec<LogMessage>),
}

fn c_string(text: &str) -> Result<CString, InstantiateError> {
    CString::new(text).map_err(|_| InstantiateError::Nul)
}

impl Instance {
    /// `fmi2Instantiate` for `interface`, not visible, debug logging off
    /// (errors and warnings still reach the instance's log).
    pub fn new(
        binding: raw::Fmi2Binding,
        interface: Interface,
        name: &str,
        guid: &str,
        resources: &str,
    ) -> Result<Instance, InstantiateError> {
        if let Some(function) = missing_function(&binding, interface) {
            return Err(InstantiateError::Missing(function));
        }
        let (name, guid, resources) = (c_string(name)?, c_string(guid)?, c_string(resources)?);
        let log = Box::<InstanceLog>::default();
        let callbacks = Box::new(raw::fmi2CallbackFunctions {
            logger: Some(suspension_master_logger),
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: &*log as *const InstanceLog as *mut c_void,
        });
        // SAFETY: every pointer is valid for the call; the callbacks and the log
        // are boxed and live as long as the instance (they are dropped after it).
        let component = unsafe {
            binding.fmi2Instantiate(
                name.as_ptr(),
                match interface {
                    Interface::CoSimulation => raw::fmi2Type_fmi2CoSimulation,
                    Interface::ModelExchange => raw::fmi2Type_fmi2ModelExchange,
                },
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            return Err(InstantiateError::Refused(log.take()));
        }
        Ok(Instance {
            binding,
            component,
            _callbacks: callbacks,
            log,
        })
    }

    /// The instance's log.
    pub fn log(&self) -> &InstanceLog {
        &self.log
    }

    /// `fmi2SetupExperiment` without a tolerance.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        let (defined, stop) = stop.map_or((0, 0.0), |s| (1, s));
        // SAFETY: a live component; plain values.
        unsafe {
            self.binding
                .fmi2SetupExperiment(self.component, 0, 0.0, start, defined, stop)
        }
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { self.binding.fmi2EnterInitializationMode(self.component) }
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { self.binding.fmi2ExitInitializationMode(self.component) }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { self.binding.fmi2Terminate(self.component) }
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { self.binding.fmi2Reset(self.component) }
    }

    /// `fmi2SetReal`; the slices have equal lengths.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least n elements.
        unsafe {
            self.binding
                .fmi2SetReal(self.component, vrs.as_ptr(), n, values.as_ptr())
        }
    }

    /// `fmi2GetReal`; the slices have equal lengths.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least n elements; the FMU writes n values.
        unsafe {
            self.binding
                .fmi2GetReal(self.component, vrs.as_ptr(), n, values.as_mut_ptr())
        }
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least n elements.
        unsafe {
            self.binding
                .fmi2SetInteger(self.component, vrs.as_ptr(), n, values.as_ptr())
        }
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        let values: Vec<raw::fmi2Boolean> = values.iter().map(|b| c_int::from(*b)).collect();
        let n = vrs.len().min(values.len());
        // SAFETY: both arrays hold at least n elements.
        unsafe {
            self.binding
                .fmi2SetBoolean(self.component, vrs.as_ptr(), n, values.as_ptr())
        }
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[CString]) -> Status {
        let pointers: Vec<*const c_char> = values.iter().map(|s| s.as_ptr()).collect();
        let n = vrs.len().min(pointers.len());
        // SAFETY: both arrays hold at least n elements; the strings outlive the call.
        unsafe {
            self.binding
                .fmi2SetString(self.component, vrs.as_ptr(), n, pointers.as_ptr())
        }
    }

    /// `fmi2SetRealInputDerivatives`, or None when the library lacks it.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Option<Status> {
        self.binding.fmi2SetRealInputDerivatives.as_ref().ok()?;
        let n = vrs.len().min(orders.len()).min(values.len());
        // SAFETY: the three arrays hold at least n elements.
        Some(unsafe {
            self.binding.fmi2SetRealInputDerivatives(
                self.component,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                values.as_ptr(),
            )
        })
    }

    /// `fmi2GetRealOutputDerivatives`, or None when the library lacks it.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Option<Status> {
        self.binding.fmi2GetRealOutputDerivatives.as_ref().ok()?;
        let n = vrs.len().min(orders.len()).min(values.len());
        // SAFETY: the three arrays hold at least n elements; values is writable.
        Some(unsafe {
            self.binding.fmi2GetRealOutputDerivatives(
                self.component,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                values.as_mut_ptr(),
            )
        })
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        // SAFETY: a live component; plain values.
        unsafe { self.binding.fmi2DoStep(self.component, t, h, 1) }
    }

    /// `fmi2SetTime` (Model Exchange).
    pub fn set_time(&mut self, t: f64) -> Status {
        // SAFETY: a live Model Exchange component (its functions were checked).
        unsafe { self.binding.fmi2SetTime(self.component, t) }
    }

    /// `fmi2SetContinuousStates` (Model Exchange).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        // SAFETY: x holds x.len() values.
        unsafe {
            self.binding
                .fmi2SetContinuousStates(self.component, x.as_ptr(), x.len())
        }
    }

    /// `fmi2GetContinuousStates` (Model Exchange).
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        // SAFETY: x is writable for x.len() values.
        unsafe {
            self.binding
                .fmi2GetContinuousStates(self.component, x.as_mut_ptr(), x.len())
        }
    }

    /// `fmi2GetDerivatives` (Model Exchange).
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        // SAFETY: dx is writable for dx.len() values.
        unsafe {
            self.binding
                .fmi2GetDerivatives(self.component, dx.as_mut_ptr(), dx.len())
        }
    }

    /// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> Status {
        // SAFETY: nominals is writable for nominals.len() values.
        unsafe {
            self.binding.fmi2GetNominalsOfContinuousStates(
                self.component,
                nominals.as_mut_ptr(),
                nominals.len(),
            )
        }
    }

    /// `fmi2EnterEventMode` (Model Exchange).
    pub fn enter_event_mode(&mut self) -> Status {
        // SAFETY: a live Model Exchange component.
        unsafe { self.binding.fmi2EnterEventMode(self.component) }
    }

    /// `fmi2NewDiscreteStates` (Model Exchange).
    pub fn new_discrete_states(&mut self) -> (Status, EventInfo) {
        let mut info = raw::fmi2EventInfo::default();
        // SAFETY: info is a writable event-info struct.
        let status = unsafe {
            self.binding
                .fmi2NewDiscreteStates(self.component, &mut info)
        };
        let info = EventInfo {
            new_discrete_states_needed: info.newDiscreteStatesNeeded != 0,
            terminate_simulation: info.terminateSimulation != 0,
            values_of_continuous_states_changed: info.valuesOfContinuousStatesChanged != 0,
            next_event_time: (info.nextEventTimeDefined != 0).then_some(info.nextEventTime),
        };
        (status, info)
    }

    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        // SAFETY: a live Model Exchange component.
        unsafe { self.binding.fmi2EnterContinuousTimeMode(self.component) }
    }

    /// `fmi2CompletedIntegratorStep` without FMU-state rollback: the
    /// status and whether the FMU asks for event mode or for termination.
    pub fn completed_integrator_step(&mut self) -> (Status, bool, bool) {
        let (mut enter, mut terminate) = (0, 0);
        // SAFETY: both flags are writable fmi2Booleans.
        let status = unsafe {
            self.binding
                .fmi2CompletedIntegratorStep(self.component, 1, &mut enter, &mut terminate)
        };
        (status, enter != 0, terminate != 0)
    }

    /// `fmi2GetDirectionalDerivative`, or None when the library lacks it:
    /// the unknowns' changes for the knowns' changes `seed`.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Option<Status> {
        self.binding.fmi2GetDirectionalDerivative.as_ref().ok()?;
        let (n_known, n_unknown) = (knowns.len().min(seed.len()), unknowns.len().min(out.len()));
        // SAFETY: knowns and seed hold n_known values, unknowns and out n_unknown.
        Some(unsafe {
            self.binding.fmi2GetDirectionalDerivative(
                self.component,
                unknowns.as_ptr(),
                n_unknown,
                knowns.as_ptr(),
                n_known,
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed once; the callbacks outlive the call.
        unsafe { self.binding.fmi2FreeInstance(self.component) }
    }
}
