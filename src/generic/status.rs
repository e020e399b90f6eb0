//! What an FMI call returns: a status, and for a refusal the message the
//! logger receives.

/// FMI status values, in the standard's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// `fmi2OK`.
    Ok,
    /// `fmi2Warning`.
    Warning,
    /// `fmi2Discard`.
    Discard,
    /// `fmi2Error`.
    Error,
    /// `fmi2Fatal`.
    Fatal,
}

/// A refused or failed call: its status and the message for the logger.
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    /// Status to return.
    pub status: Status,
    /// What went wrong, naming the value and what is valid.
    pub message: String,
}

/// Result of an FMI call.
pub type CallResult<T = ()> = Result<T, Refusal>;

/// An `fmi2Error` refusal with `message`.
pub fn error(message: impl Into<String>) -> Refusal {
    Refusal {
        status: Status::Error,
        message: message.into(),
    }
}

/// Log categories, in the order of `compressor_physics::blocks::table::LOG_CATEGORIES`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Errors.
    Error = 0,
    /// Warnings.
    Warning = 1,
    /// Calls (debug).
    Calls = 2,
    /// Model Exchange's events (debug).
    Events = 3,
}

/// Number of log categories.
pub const CATEGORIES: usize = 4;

/// Receives `(status, category, message)`.
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;
