//! The one error type of the physics library.

use crate::model::params::{Param, Range};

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

impl ModelError {
    /// An out-of-range error for `param`.
    pub fn out_of_range(param: Param, value: f64) -> Self {
        let spec = param.spec();
        ModelError::OutOfRange {
            name: spec.name,
            value,
            range: spec.range,
            unit: if spec.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", spec.unit)
            },
        }
    }

    /// An unknown-name error, with the closest known name as a hint.
    pub fn unknown(name: &str) -> Self {
        let hint = closest_name(name)
            .map(|best| format!(", did you mean '{best}'?"))
            .unwrap_or_default();
        ModelError::UnknownParameter {
            name: name.to_string(),
            hint,
        }
    }
}

/// The parameter name nearest to `name` by edit distance, if reasonably near.
pub fn closest_name(name: &str) -> Option<&'static str> {
    Param::ALL
        .iter()
        .map(|p| {
            (
                strsim::levenshtein(&name.to_lowercase(), &p.name().to_lowercase()),
                p.name(),
            )
        })
        .min_by_key(|(distance, _)| *distance)
        .filter(|(distance, _)| *distance <= name.len().max(4) / 2)
        .map(|(_, best)| best)
}
