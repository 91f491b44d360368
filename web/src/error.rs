//! Why a call from the page was refused or a run stopped. In the browser each
//! becomes a JS `Error` with the [`Display`](core::fmt::Display) text as its
//! message and the [`ErrorFields`] of [`WebError::fields`] as its own
//! properties, so that the page reads which input to mark, or the bound on
//! K2, from fields instead of the text.

use core::fmt;

use auv_core::{ControlError, Margin, ParamError, SimError, PRESETS};
use serde::Serialize;

use crate::names::CONTROLLER_NAMES;

/// A refused input or a stopped run.
#[derive(Clone, Debug, PartialEq)]
pub enum WebError {
    /// A number of the configuration, or an argument, was refused; the
    /// core's error names it.
    Param(ParamError),
    /// The run stopped: the controller margin, or divergence.
    Sim(SimError),
    /// A scenario name that is not one of the core's [`PRESETS`].
    UnknownScenario(String),
    /// A controller name that is not one of [`CONTROLLER_NAMES`].
    UnknownController(String),
    /// The configuration object could not be read (wrong type, unknown
    /// field); the text names the field.
    Config(String),
}

/// The numbers of a controller margin stop, as the core reports them in
/// [`ControlError::MarginViolated`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MarginFields {
    /// The margin's value at the failing evaluation: `D_r` (dimensionless)
    /// or the denominator of eq. (6) (m/s).
    pub value: f64,
    /// The threshold it fell below, in the unit of `value`.
    pub threshold: f64,
    /// Time of the failing evaluation, s.
    pub t: f64,
    /// Desired surge velocity at the failing evaluation, m/s.
    pub u_d: f64,
    /// For `D_r`, the largest K2 for which `D_r > 0` at this state,
    /// `beta Delta² / (alpha u_d - gamma)`, 1/m; NaN for eq. (6).
    #[serde(rename = "k2Bound")]
    pub k2_bound: f64,
    /// The K2 in use, 1/m.
    pub k2: f64,
    /// For eq. (6), its numerator, m/s²; 0 for `D_r`.
    pub numerator: f64,
    /// The controller state `delta` (eq. 6), rad.
    pub delta: f64,
}

/// What the page learns about a [`WebError`] besides its text. Serialized
/// as a flat object whose `kind` names the variant (`"param"`, `"config"`,
/// `"margin"`, `"deltaDenominator"`, `"nonFinite"`, `"diverged"`) and whose
/// other keys are the variant's fields.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "camelCase")]
pub enum ErrorFields {
    /// A number was refused.
    Param {
        /// Its public name, as in the core's `ParamSpec::name` (`K2`,
        /// `tau_dis_u`, `step`, ...) or a key of the configuration object
        /// (`duration`, `recordEvery`).
        param: &'static str,
        /// The refused value, in the parameter's unit.
        value: f64,
        /// Why it was refused.
        reason: &'static str,
        /// For a waypoint of a mission, its 0-based index (absent from the
        /// serialized fields otherwise).
        #[serde(skip_serializing_if = "Option::is_none")]
        index: Option<usize>,
    },
    /// The configuration object or a scenario name could not be read; only
    /// the message says more.
    Config,
    /// `D_r` fell below its threshold.
    Margin(MarginFields),
    /// The denominator of eq. (6) fell below its threshold in magnitude.
    DeltaDenominator(MarginFields),
    /// A computed quantity was NaN or infinite.
    NonFinite {
        /// The quantity, by the core's name for it.
        quantity: &'static str,
        /// Time of the evaluation, s.
        t: f64,
    },
    /// The state became NaN or infinite.
    Diverged {
        /// Time at which it happened, s.
        t: f64,
    },
}

impl ErrorFields {
    /// The `kind` key of the serialized fields.
    pub const fn kind(&self) -> &'static str {
        match self {
            Self::Param { .. } => "param",
            Self::Config => "config",
            Self::Margin(_) => "margin",
            Self::DeltaDenominator(_) => "deltaDenominator",
            Self::NonFinite { .. } => "nonFinite",
            Self::Diverged { .. } => "diverged",
        }
    }
}

impl WebError {
    /// Short machine-readable kind for the page: `"param"`, `"config"`,
    /// `"margin"` (`D_r` fell below its threshold), `"deltaDenominator"`
    /// (eq. 6 became singular), `"nonFinite"` or `"diverged"`.
    pub fn kind(&self) -> &'static str {
        self.fields().kind()
    }

    /// The error's fields, taken from the core's error.
    pub fn fields(&self) -> ErrorFields {
        match self {
            WebError::Param(e) | WebError::Sim(SimError::Param(e)) => ErrorFields::Param {
                param: e.name,
                value: e.value,
                reason: e.reason,
                index: e.index,
            },
            WebError::UnknownScenario(_) | WebError::UnknownController(_) | WebError::Config(_) => {
                ErrorFields::Config
            }
            WebError::Sim(SimError::Control(e)) => control_fields(*e),
            WebError::Sim(SimError::Diverged { t }) => ErrorFields::Diverged { t: *t },
        }
    }
}

/// The fields of a stop of the controller.
fn control_fields(e: ControlError) -> ErrorFields {
    match e {
        ControlError::MarginViolated {
            margin,
            value,
            threshold,
            t,
            u_d,
            k2_bound,
            k2,
            numerator,
            delta,
        } => {
            let fields = MarginFields {
                value,
                threshold,
                t,
                u_d,
                k2_bound,
                k2,
                numerator,
                delta,
            };
            match margin {
                Margin::DR => ErrorFields::Margin(fields),
                Margin::DeltaDenominator => ErrorFields::DeltaDenominator(fields),
            }
        }
        ControlError::NonFinite { quantity, t } => ErrorFields::NonFinite { quantity, t },
    }
}

impl fmt::Display for WebError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WebError::Param(e) => e.fmt(f),
            WebError::Sim(e) => e.fmt(f),
            WebError::UnknownScenario(name) => {
                write!(f, "invalid scenario = {name:?}: expected one of")?;
                for (i, p) in PRESETS.iter().enumerate() {
                    write!(f, "{}{}", if i == 0 { " " } else { ", " }, p.name)?;
                }
                Ok(())
            }
            WebError::UnknownController(name) => {
                write!(
                    f,
                    "invalid controller = {name:?}: expected one of {}",
                    CONTROLLER_NAMES.join(", ")
                )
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
