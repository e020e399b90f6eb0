//! The CompressorDrive binding: the thermostat's on/off cycle as the crank
//! speed (docs/model.md §12), as the generic FMI layer serves it.
//!
//! No inputs and no state but the clock: the speed and its rate are closed
//! forms of the time since the start, so a step only moves the clock and any
//! communication step gives the same values. `crank.speed` has its first
//! derivative (`fmi2GetRealOutputDerivatives`), `crank.speedRate` too.

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::Clock;
use crate::fmi2::models::common;
use crate::fmi2::models::drive_variables as variables;
use crate::fmi2::models::sources::{Signal, Source};
use crate::fmi2::table::Variable;
use compressor_physics::model::{DriveCycle, ModelError, Parameters};

/// The drive's values that `fmi2Reset` restores and an FMU state saves.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DriveFmuState {
    /// Model parameters (the drive's are the table's).
    pub params: Parameters,
}

/// The drive of one instance.
pub struct CompressorDrive {
    state: DriveFmuState,
}

impl CompressorDrive {
    fn cycle(&self) -> DriveCycle {
        DriveCycle::new(&self.state.params)
    }

    /// Time since the run's start [s] (before initialisation: its start).
    fn elapsed(clock: &Clock) -> f64 {
        clock.time - clock.start_time
    }
}

impl Binding for CompressorDrive {
    type Source = Source;
    type Saved = DriveFmuState;

    const IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const DESCRIPTION: &'static str = crate::generated_description!("CompressorDrive");
    const GUID: &'static str = crate::generated_guid!("CompressorDrive");
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = variables::MAX_OUTPUT_DERIVATIVE_ORDER;

    fn table() -> &'static [Variable<Source>] {
        variables::table()
    }

    fn fresh() -> Self {
        CompressorDrive {
            state: DriveFmuState {
                params: Parameters::default(),
            },
        }
    }

    fn read(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        let s = Self::elapsed(clock);
        Ok(match source {
            Source::Time => clock.time,
            Source::Parameter(p) => self.state.params[p],
            Source::Signal(Signal::CrankSpeed) => self.cycle().speed(s),
            Source::Signal(Signal::CrankSpeedRate) => self.cycle().rate(s),
            other => return Err(common::not_served(other, Self::IDENTIFIER)),
        })
    }

    fn output_derivative(
        &mut self,
        clock: &Clock,
        source: Source,
        _order: u32,
    ) -> Result<f64, String> {
        let s = Self::elapsed(clock);
        match source {
            Source::Signal(Signal::CrankSpeed) => Ok(self.cycle().rate(s)),
            Source::Signal(Signal::CrankSpeedRate) => Ok(self.cycle().rate_of_rate(s)),
            other => Err(common::not_served(other, Self::IDENTIFIER)),
        }
    }

    fn validate(source: Source, value: f64) -> Result<(), String> {
        common::validate(source, value, || {
            common::name_of(variables::table(), source)
        })
    }

    fn check_combination(&self, changes: &[(Source, f64)]) -> Result<(), String> {
        common::check_parameter_changes(&self.state.params, changes, |p| {
            Ok::<_, ModelError>(DriveCycle::new(p))
        })
    }

    fn write(&mut self, source: Source, value: f64) -> Result<(), String> {
        match source {
            Source::Parameter(p) => {
                common::write_parameter(&mut self.state.params, p, value)?;
                Ok(())
            }
            _ => Err("the variable cannot be set".to_string()),
        }
    }

    fn set_input_derivative(&mut self, _source: Source, _value: f64) -> Result<(), String> {
        Err("the drive has no inputs".to_string())
    }

    /// Every value was checked on its own when set; every combination is a cycle.
    fn initialize(&mut self, _clock: &Clock) -> Result<(), String> {
        Ok(())
    }

    /// The speed is a function of time: the clock's advance is the whole step.
    fn step(&mut self, _clock: &Clock, _h: f64) -> Result<(), String> {
        Ok(())
    }

    fn save(&self) -> DriveFmuState {
        self.state.clone()
    }

    /// The parameters were each checked while decoding.
    fn restore(state: DriveFmuState, _clock: &Clock) -> Result<Self, String> {
        Ok(CompressorDrive { state })
    }
}
