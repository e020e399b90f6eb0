//! What a model provides to the generic FMI layer: its variable table and
//! the few operations only it knows. Everything else (the state machine,
//! value-reference lookup, all-or-nothing set, time, logging, FMU-state
//! framing, the C functions) is the layer's, the same for every model.
//!
//! Errors are plain messages; the layer prefixes the FMI function's name.

use crate::fmi2::clock::Clock;
use crate::fmi2::table::Variable;

/// One model served by the FMU library.
pub trait Binding: Sized + 'static {
    /// What a variable of this model reads or writes.
    type Source: Copy + PartialEq + 'static;
    /// The model's part of an FMU state: self-contained and pointer-free.
    type Saved: serde::Serialize + serde::de::DeserializeOwned;

    /// Model identifier (library and archive name).
    const IDENTIFIER: &'static str;
    /// The generated `modelDescription.xml`.
    const DESCRIPTION: &'static str;
    /// The GUID of [`Binding::DESCRIPTION`].
    const GUID: &'static str;
    /// The highest order of `fmi2GetRealOutputDerivatives` served, as the
    /// description declares it (0: none).
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 0;

    /// The variable table; a value reference is an index.
    fn table() -> &'static [Variable<Self::Source>];

    /// The model as freshly instantiated: start values.
    fn fresh() -> Self;

    /// The value of `source` now (integers and booleans as whole numbers).
    /// Before initialisation, the values the run would start from.
    fn read(&mut self, clock: &Clock, source: Self::Source) -> Result<f64, String>;

    /// Checks one value for a settable variable on its own (range, choice).
    fn validate(source: Self::Source, value: f64) -> Result<(), String>;

    /// Checks that `changes`, applied together between steps, leave a valid
    /// model. Nothing is applied.
    fn check_combination(&self, changes: &[(Self::Source, f64)]) -> Result<(), String>;

    /// Applies one value that [`Binding::validate`] and, between steps,
    /// [`Binding::check_combination`] accepted.
    fn write(&mut self, source: Self::Source, value: f64) -> Result<(), String>;

    /// The derivative of order `order` (1 to
    /// [`Binding::MAX_OUTPUT_DERIVATIVE_ORDER`]) of the continuous output
    /// `source` now.
    fn output_derivative(
        &mut self,
        _clock: &Clock,
        _source: Self::Source,
        _order: u32,
    ) -> Result<f64, String> {
        Err("this model serves no output derivatives".to_string())
    }

    /// Sets the first time derivative of an input for the next step.
    fn set_input_derivative(&mut self, source: Self::Source, value: f64) -> Result<(), String>;

    /// `fmi2ExitInitializationMode`: checks the values together and places
    /// the model on its start state at `clock.start_time`.
    fn initialize(&mut self, clock: &Clock) -> Result<(), String>;

    /// Advances from `clock.time` by `h`; on error nothing has changed.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String>;

    /// The model's part of an FMU state.
    fn save(&self) -> Self::Saved;

    /// The model from saved values, each checked (finite, in range,
    /// consistent with `clock`); refused values give an error.
    fn restore(saved: Self::Saved, clock: &Clock) -> Result<Self, String>;
}
