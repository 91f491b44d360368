//! A failed FMI call: how bad it is and the message the logger receives.

use std::fmt;

use super::types::Status;

/// How a failed call leaves the instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// `fmi2Error`, and nothing changed: an illegal call, a refused
    /// argument or value. The instance stays in its state.
    Refused,
    /// `fmi2Discard`, and nothing changed: the call cannot give its result
    /// at the current values (a function outside its domain). In model
    /// exchange the standard's advice to the solver is a smaller step;
    /// where the standard does not allow `fmi2Discard` for the call, the
    /// FMI layer returns a refusal instead ([`FmuError::for_call`]).
    Discard,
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

    /// A result that cannot be given at the current values
    /// (`fmi2Discard`, state unchanged) with `message`.
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Discard,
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

    /// The error as the call returns it: a discard becomes a refusal
    /// where `discard_allowed` is false (the standard lists the functions
    /// that may return `fmi2Discard`, per interface).
    pub fn for_call(mut self, discard_allowed: bool) -> Self {
        if self.severity == Severity::Discard && !discard_allowed {
            self.severity = Severity::Refused;
        }
        self
    }

    /// The status the call returns.
    pub fn status(&self) -> Status {
        match self.severity {
            Severity::Discard => Status::Discard,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_discard_is_a_refusal_where_the_call_may_not_discard() {
        let e = FmuError::discard("outside the domain");
        assert_eq!(e.status(), Status::Discard);
        assert_eq!(e.clone().for_call(true), e);
        let refused = e.for_call(false);
        assert_eq!(refused.severity, Severity::Refused);
        assert_eq!(refused.status(), Status::Error);
        assert_eq!(refused.message, "outside the domain");
        // Other errors are as they were.
        for e in [FmuError::failed("f"), FmuError::fatal("x")] {
            assert_eq!(e.clone().for_call(false), e);
        }
    }
}
