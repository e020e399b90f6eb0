//! The one error type of the physics library. It depends on nothing but
//! [`Range`]: the constructors that name a parameter (`ModelError::out_of_range`,
//! `ModelError::unknown`) live beside the parameter table in `params.rs`.

use crate::model::range::Range;

/// Why a parameter set or a request was refused. Every message names the
/// value and what would have been valid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A value outside its parameter's range (NaN and infinities included).
    #[error("{name} = {value} is out of range: valid is {range}{unit}")]
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Valid range.
        range: Range,
        /// Unit, with a leading space, or empty.
        unit: String,
    },
    /// A fractional value for an integer or boolean parameter.
    #[error("{name} = {value} must be a whole number in {range}")]
    NotWhole {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Valid range.
        range: Range,
    },
    /// An enumeration value that names no item.
    #[error("{name} = {value} is not one of {choices}")]
    NotAChoice {
        /// Parameter name.
        name: &'static str,
        /// Offending text or number.
        value: String,
        /// The valid items.
        choices: String,
    },
    /// Text that is not a number.
    #[error("{name} = '{text}' is not a number; valid is {range}")]
    NotANumber {
        /// Parameter name.
        name: &'static str,
        /// Offending text.
        text: String,
        /// Valid range.
        range: Range,
    },
    /// A name that is not in the parameter table.
    #[error("unknown parameter '{name}'{hint}")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// ", did you mean 'x'?" or empty.
        hint: String,
    },
    /// Values that are each valid but impossible together (for example d >= D).
    #[error("{0}")]
    Inconsistent(String),
    /// A preset that cannot be read.
    #[error("preset {preset}: {reason}")]
    Preset {
        /// Preset name or path.
        preset: String,
        /// What is wrong.
        reason: String,
    },
    /// A request to a solver that it cannot honour (for example a step h <= 0).
    #[error("{0}")]
    InvalidRequest(String),
}
