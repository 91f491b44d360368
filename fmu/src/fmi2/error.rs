//! A failed FMI call: how bad it is and the message the logger receives.

use std::fmt;

use super::types::Status;

/// How a failed call leaves the instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// `fmi2Error`, and nothing changed: an illegal call, a refused
    /// argument or value. The instance stays in its state.
    Refused,
    /// `fmi2Error` after the call started to act: the instance enters the
    /// `Error` state (it can be reset or set to a saved FMU state).
    Error,
    /// `fmi2Fatal`: the instance is unusable.
    Fatal,
}

/// A failed call.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FmuError {
    /// How the call leaves the instance.
    pub severity: Severity,
    /// Human-readable reason.
    pub message: String,
}

impl FmuError {
    /// A refusal (`fmi2Error`, state unchanged) with `message`.
    pub fn refused(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Refused,
            message: message.into(),
        }
    }

    /// A failure part-way (`fmi2Error`, instance enters `Error`).
    pub fn failed(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            message: message.into(),
        }
    }

    /// A fatal error (`fmi2Fatal`).
    pub fn fatal(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Fatal,
            message: message.into(),
        }
    }

    /// The same error with `context: ` before its message.
    pub fn context(mut self, context: &str) -> Self {
        self.message = format!("{context}: {}", self.message);
        self
    }

    /// The status the call returns.
    pub fn status(&self) -> Status {
        match self.severity {
            Severity::Refused | Severity::Error => Status::Error,
            Severity::Fatal => Status::Fatal,
        }
    }
}

impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for FmuError {}
