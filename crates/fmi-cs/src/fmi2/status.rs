//! The layer's status: ordered so that the worst status so far is a `max`, and failures that carry their sentence.

use super::model::ModelError;
use super::types::fmi2Status;

/// An FMI status without `Pending` (the layer never runs a step asynchronously).
///
/// Ordered `Ok < Warning < Discard < Error < Fatal`, so the worst of several is their `max`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    pub const fn to_fmi2(self) -> fmi2Status {
        match self {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Discard => fmi2Status::fmi2Discard,
            Status::Error => fmi2Status::fmi2Error,
            Status::Fatal => fmi2Status::fmi2Fatal,
        }
    }

    /// The standard log category for messages with this status.
    pub const fn log_category(self) -> &'static str {
        match self {
            Status::Ok => "logEvents",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        }
    }
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> Self {
        s.to_fmi2()
    }
}

/// A call that did not succeed: the status to return (`Discard`, `Error` or `Fatal`) and one sentence
/// naming the value and the rule. The layer prefixes the FMI function's name when it logs it.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub status: Status,
    pub message: String,
}

impl Failure {
    pub fn error(message: impl Into<String>) -> Self {
        Self { status: Status::Error, message: message.into() }
    }

    pub fn discard(message: impl Into<String>) -> Self {
        Self { status: Status::Discard, message: message.into() }
    }

    pub fn fatal(message: impl Into<String>) -> Self {
        Self { status: Status::Fatal, message: message.into() }
    }
}

impl From<ModelError> for Failure {
    fn from(e: ModelError) -> Self {
        Failure::error(e.message)
    }
}

/// What an instance method's body returns: the worst non-failing status (`Ok` or `Warning`), or a failure.
pub type CallResult = Result<Status, Failure>;

/// An argument converted at the C boundary: the value, or the sentence saying why it is unusable
/// (reported after the state check, so a wrong-state call is reported as such).
pub type Arg<T> = Result<T, Failure>;
