//! The state machines of Model Exchange and Co-Simulation, FMI 2.0 and 3.0,
//! as data: one mask of allowed phases per call and version, checked in one
//! place. An instance lives in the phases of its interface only, so one mask
//! per call serves both interfaces: the calls of the other interface are
//! refused before their mask is looked at ([`Call::interface`]).

/// Which FMI version's C functions an instance serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Version {
    /// FMI 2.0 (`fmi2*`).
    Fmi2,
    /// FMI 3.0 (`fmi3*`).
    Fmi3,
}

impl Version {
    /// The name of a function in this version: `fmi2` of the 2.0 name, or
    /// `fmi3` of the 3.0 one (the two can differ beyond the prefix).
    #[inline(always)]
    pub fn pick(self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self {
            Version::Fmi2 => fmi2,
            Version::Fmi3 => fmi3,
        }
    }

    /// The prefix of the version's C functions.
    pub fn prefix(self) -> &'static str {
        self.pick("fmi2", "fmi3")
    }
}

/// Which interface an instance serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Kind {
    /// Model Exchange: the importer integrates the states.
    ModelExchange,
    /// Co-Simulation: the FMU steps itself.
    CoSimulation,
}

impl Kind {
    /// The interface's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Kind::ModelExchange => "Model Exchange",
            Kind::CoSimulation => "Co-Simulation",
        }
    }
}

/// Where an instance is in its life.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Model Exchange: at an event (after initialisation or `fmi2EnterEventMode`).
    EventMode,
    /// Model Exchange: between events, while the importer integrates.
    ContinuousTimeMode,
    /// Co-Simulation: ready for `fmi2DoStep` (FMI 3.0's Step Mode).
    StepComplete,
    /// Co-Simulation, FMI 2.0: a step failed part-way; values can be read.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// FMI 2.0: a failure left the instance unusable until reset or
    /// restored (FMI 3.0 goes to Terminated instead).
    Error,
    /// A panic or corruption: only `fmi2FreeInstance` is allowed.
    Fatal,
}

impl Phase {
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The phase's name in messages, as the standard of `version` calls it.
    pub fn name(self, version: Version) -> &'static str {
        match self {
            Phase::StepComplete if version == Version::Fmi3 => "StepMode",
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::EventMode => "EventMode",
            Phase::ContinuousTimeMode => "ContinuousTimeMode",
            Phase::StepComplete => "StepComplete",
            Phase::StepFailed => "StepFailed",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
        }
    }

    /// The phase after `fmi2ExitInitializationMode` in `kind`.
    pub fn running(kind: Kind) -> Phase {
        match kind {
            Kind::ModelExchange => Phase::EventMode,
            Kind::CoSimulation => Phase::StepComplete,
        }
    }

    /// Whether the phase belongs to instances of `kind`.
    pub fn belongs_to(self, kind: Kind) -> bool {
        match self {
            Phase::EventMode | Phase::ContinuousTimeMode => kind == Kind::ModelExchange,
            Phase::StepComplete | Phase::StepFailed => kind == Kind::CoSimulation,
            _ => true,
        }
    }
}

/// The calls whose phase the standard restricts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    GetValues,
    /// `fmi2SetReal`.
    SetReal,
    /// `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    SetDiscrete,
    /// `fmi2GetFMUstate`, serialisation and freeing of states.
    SaveState,
    /// `fmi2SetFMUstate`.
    RestoreState,
    /// `fmi2GetDirectionalDerivative`, `fmi3GetAdjointDerivative`.
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives` (Co-Simulation).
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives` (Co-Simulation).
    GetOutputDerivatives,
    /// `fmi2DoStep` (Co-Simulation).
    DoStep,
    /// `fmi2CancelStep` (Co-Simulation).
    CancelStep,
    /// `fmi2GetStatus` and the typed status queries (Co-Simulation).
    GetStatus,
    /// `fmi2EnterEventMode` (Model Exchange).
    EnterEventMode,
    /// `fmi2NewDiscreteStates` (Model Exchange).
    NewDiscreteStates,
    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    EnterContinuousTimeMode,
    /// `fmi2CompletedIntegratorStep` (Model Exchange).
    CompletedIntegratorStep,
    /// `fmi2SetTime` (Model Exchange).
    SetTime,
    /// `fmi2SetContinuousStates` (Model Exchange).
    SetContinuousStates,
    /// `fmi2GetEventIndicators` (Model Exchange).
    GetEventIndicators,
    /// `fmi2GetContinuousStates` (Model Exchange).
    GetContinuousStates,
    /// `fmi2GetDerivatives` (Model Exchange).
    GetDerivatives,
    /// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
    GetNominals,
    /// `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators`
    /// (Model Exchange, FMI 3.0).
    GetNumbers,
    /// `fmi3EnterStepMode` (Co-Simulation with event mode, FMI 3.0).
    EnterStepMode,
}

const I: u16 = Phase::Instantiated.bit();
const N: u16 = Phase::InitializationMode.bit();
const V: u16 = Phase::EventMode.bit();
const M: u16 = Phase::ContinuousTimeMode.bit();
const C: u16 = Phase::StepComplete.bit();
const F: u16 = Phase::StepFailed.bit();
const T: u16 = Phase::Terminated.bit();
const E: u16 = Phase::Error.bit();

impl Call {
    /// Phases in which the call is legal in `version`.
    #[inline]
    pub fn allowed(self, version: Version) -> u16 {
        match version {
            Version::Fmi2 => self.allowed2(),
            Version::Fmi3 => self.allowed3(),
        }
    }

    /// FMI 3.0.2, section 2.3 and the Model Exchange and Co-Simulation
    /// states of sections 3.2 and 4.2. The FMU-state-settable super state
    /// is every phase but Fatal; Error does not exist (a call that returns
    /// `fmi3Error` moves the instance to Terminated); the experiment is set
    /// up by `fmi3EnterInitializationMode`; values can be read from
    /// Instantiated on; Co-Simulation has no input derivatives and no status
    /// queries, and without event mode (these FMUs have none) never enters
    /// Event Mode. Where a state's list is silent on a query that another
    /// part of the standard implies (the nominals after
    /// `fmi3UpdateDiscreteStates`, 2.3.5) or that Reference-FMUs allows in
    /// every state (the two counts, values in Instantiated), it is allowed.
    fn allowed3(self) -> u16 {
        match self {
            Call::SetDebugLogging
            | Call::Reset
            | Call::SaveState
            | Call::RestoreState
            | Call::GetNumbers => I | N | V | M | C | T,
            Call::SetupExperiment | Call::EnterInitializationMode => I,
            Call::ExitInitializationMode => N,
            Call::Terminate => V | M | C,
            Call::GetValues => I | N | V | M | C | T,
            Call::GetDirectionalDerivative => N | V | M | C | T,
            Call::SetReal => I | N | V | M | C,
            Call::SetDiscrete => I | N | V | C,
            Call::SetInputDerivatives | Call::CancelStep | Call::GetStatus => 0,
            Call::GetOutputDerivatives => C | T,
            Call::DoStep => C,
            Call::EnterEventMode => M,
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode | Call::EnterStepMode => V,
            Call::CompletedIntegratorStep | Call::SetContinuousStates | Call::SetTime => M,
            Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetDerivatives
            | Call::GetNominals => N | V | M | T,
        }
    }

    /// FMI 2.0.5, the tables of sections 3.2.3 and 4.2.4.
    fn allowed2(self) -> u16 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::SaveState | Call::RestoreState => {
                I | N | V | M | C | F | T | E
            }
            Call::SetupExperiment | Call::EnterInitializationMode => I,
            Call::ExitInitializationMode => N,
            Call::Terminate => V | M | C | F,
            Call::GetValues | Call::GetDirectionalDerivative => N | V | M | C | F | T | E,
            Call::SetReal => I | N | V | M | C,
            Call::SetDiscrete => I | N | V | C,
            Call::SetInputDerivatives => I | N | C,
            Call::GetOutputDerivatives => C | F | T | E,
            Call::DoStep => C,
            Call::CancelStep => 0,
            Call::GetStatus => C | F | T,
            Call::EnterEventMode => V | M,
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => V,
            Call::CompletedIntegratorStep | Call::SetTime | Call::SetContinuousStates => M,
            Call::GetEventIndicators | Call::GetContinuousStates | Call::GetDerivatives => {
                N | V | M | T | E
            }
            Call::GetNominals => I | N | V | M | T | E,
            Call::GetNumbers | Call::EnterStepMode => 0,
        }
    }

    /// The interface a call belongs to (`None`: both).
    pub fn interface(self) -> Option<Kind> {
        match self {
            Call::SetInputDerivatives
            | Call::GetOutputDerivatives
            | Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::EnterStepMode => Some(Kind::CoSimulation),
            Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetDerivatives
            | Call::GetNominals
            | Call::GetNumbers => Some(Kind::ModelExchange),
            _ => None,
        }
    }

    /// Whether the call is legal in `phase` of an instance of `version`.
    #[inline]
    pub fn is_allowed_in(self, version: Version, phase: Phase) -> bool {
        self.allowed(version) & phase.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_allows_nothing_and_do_step_needs_step_complete() {
        for call in [
            Call::SetDebugLogging,
            Call::Reset,
            Call::GetValues,
            Call::DoStep,
            Call::GetDerivatives,
        ] {
            assert!(!call.is_allowed_in(Version::Fmi2, Phase::Fatal));
        }
        assert!(Call::DoStep.is_allowed_in(Version::Fmi2, Phase::StepComplete));
        assert!(!Call::DoStep.is_allowed_in(Version::Fmi2, Phase::InitializationMode));
        assert!(!Call::SetupExperiment.is_allowed_in(Version::Fmi2, Phase::InitializationMode));
        assert!(Call::Reset.is_allowed_in(Version::Fmi2, Phase::Error));
    }

    #[test]
    fn fmi3_masks_name_no_phase_fmi3_lacks_and_drop_the_calls_it_lacks() {
        let calls = [
            Call::SetDebugLogging,
            Call::Reset,
            Call::SaveState,
            Call::RestoreState,
            Call::GetValues,
            Call::GetOutputDerivatives,
            Call::Terminate,
            Call::GetNominals,
        ];
        for call in calls {
            for phase in [Phase::Error, Phase::StepFailed, Phase::Fatal] {
                assert!(
                    !call.is_allowed_in(Version::Fmi3, phase),
                    "{call:?} in {phase:?}"
                );
            }
        }
        for call in [Call::SetInputDerivatives, Call::CancelStep, Call::GetStatus] {
            assert_eq!(call.allowed(Version::Fmi3), 0, "{call:?}");
        }
        // Values are readable from Instantiated on in 3.0, not in 2.0.
        assert!(Call::GetValues.is_allowed_in(Version::Fmi3, Phase::Instantiated));
        assert!(!Call::GetValues.is_allowed_in(Version::Fmi2, Phase::Instantiated));
    }

    #[test]
    fn every_phase_a_call_allows_belongs_to_the_calls_interface() {
        let all = [
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::EventMode,
            Phase::ContinuousTimeMode,
            Phase::StepComplete,
            Phase::StepFailed,
            Phase::Terminated,
            Phase::Error,
        ];
        for call in [
            Call::DoStep,
            Call::GetStatus,
            Call::SetTime,
            Call::NewDiscreteStates,
        ] {
            let kind = call.interface().unwrap();
            for phase in all {
                if call.is_allowed_in(Version::Fmi2, phase) {
                    assert!(phase.belongs_to(kind), "{call:?} in {phase:?}");
                }
            }
        }
    }
}
