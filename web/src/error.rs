//! Why a call from the page was refused or a run stopped. In the browser each
//! becomes a `JsError` with the [`Display`](core::fmt::Display) text as its
//! message; [`WebError::kind`] tells the page which message to show.

use core::fmt;

use auv_core::{ControlError, Margin, ParamError, SimError};

use crate::config::ScenarioName;

/// A refused input or a stopped run.
#[derive(Clone, Debug, PartialEq)]
pub enum WebError {
    /// A number of the configuration, or an argument, was refused; the
    /// core's error names it.
    Param(ParamError),
    /// The run stopped: the controller margin, or divergence.
    Sim(SimError),
    /// A scenario name that is not one of [`ScenarioName::ALL`].
    UnknownScenario(String),
    /// The configuration object could not be read (wrong type, unknown
    /// field); the text names the field.
    Config(String),
}

impl WebError {
    /// Short machine-readable kind for the page: `"param"`, `"config"`,
    /// `"margin"` (`D_r` fell below its threshold), `"deltaDenominator"`
    /// (eq. 6 became singular), `"nonFinite"` or `"diverged"`.
    pub fn kind(&self) -> &'static str {
        match self {
            WebError::Param(_) | WebError::Sim(SimError::Param(_)) => "param",
            WebError::UnknownScenario(_) | WebError::Config(_) => "config",
            WebError::Sim(SimError::Control(ControlError::MarginViolated { margin, .. })) => {
                match margin {
                    Margin::DR => "margin",
                    Margin::DeltaDenominator => "deltaDenominator",
                }
            }
            WebError::Sim(SimError::Control(ControlError::NonFinite { .. })) => "nonFinite",
            WebError::Sim(SimError::Diverged { .. }) => "diverged",
        }
    }
}

impl fmt::Display for WebError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WebError::Param(e) => e.fmt(f),
            WebError::Sim(e) => e.fmt(f),
            WebError::UnknownScenario(name) => {
                write!(f, "invalid scenario = {name:?}: expected one of")?;
                for (i, n) in ScenarioName::ALL.iter().enumerate() {
                    write!(f, "{}{n}", if i == 0 { " " } else { ", " })?;
                }
                Ok(())
            }
            WebError::Config(msg) => write!(f, "invalid configuration: {msg}"),
        }
    }
}

impl std::error::Error for WebError {}

impl From<ParamError> for WebError {
    fn from(e: ParamError) -> Self {
        WebError::Param(e)
    }
}

impl From<SimError> for WebError {
    fn from(e: SimError) -> Self {
        WebError::Sim(e)
    }
}
