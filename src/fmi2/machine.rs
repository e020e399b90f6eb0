//! The FMI 2.0 Co-Simulation state machine as data: one mask of allowed
//! phases per call, checked in one place.

/// Where an instance is in its life.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// A step failed part-way; values can be read.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// A failure left the instance unusable until reset or restored.
    Error,
    /// A panic or corruption: only `fmi2FreeInstance` is allowed.
    Fatal,
}

impl Phase {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The phase's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepComplete => "StepComplete",
            Phase::StepFailed => "StepFailed",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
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
    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    SetValues,
    /// `fmi2GetFMUstate`, serialisation and freeing of states.
    SaveState,
    /// `fmi2SetFMUstate`.
    RestoreState,
    /// `fmi2SetRealInputDerivatives`.
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetOutputDerivatives,
    /// `fmi2GetDirectionalDerivative`.
    GetDirectionalDerivative,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus` and the typed status queries.
    GetStatus,
}

const I: u8 = Phase::Instantiated.bit();
const N: u8 = Phase::InitializationMode.bit();
const C: u8 = Phase::StepComplete.bit();
const F: u8 = Phase::StepFailed.bit();
const T: u8 = Phase::Terminated.bit();
const E: u8 = Phase::Error.bit();

impl Call {
    /// Phases in which the call is legal (FMI 2.0, section 4.2.4).
    pub fn allowed(self) -> u8 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::SaveState | Call::RestoreState => {
                I | N | C | F | T | E
            }
            Call::SetupExperiment | Call::EnterInitializationMode => I,
            Call::ExitInitializationMode => N,
            Call::Terminate => C | F,
            Call::GetValues | Call::GetDirectionalDerivative => N | C | F | T | E,
            Call::SetValues | Call::SetInputDerivatives => I | N | C,
            Call::GetOutputDerivatives => C | F | T | E,
            Call::DoStep => C,
            Call::CancelStep => 0,
            Call::GetStatus => C | F | T,
        }
    }

    /// Whether the call is legal in `phase`.
    pub fn is_allowed_in(self, phase: Phase) -> bool {
        self.allowed() & phase.bit() != 0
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
        ] {
            assert!(!call.is_allowed_in(Phase::Fatal));
        }
        assert!(Call::DoStep.is_allowed_in(Phase::StepComplete));
        assert!(!Call::DoStep.is_allowed_in(Phase::InitializationMode));
        assert!(!Call::SetupExperiment.is_allowed_in(Phase::InitializationMode));
        assert!(Call::Reset.is_allowed_in(Phase::Error));
    }
}
