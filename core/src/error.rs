//! Error types, and the description of a named parameter. Every error names
//! the offending quantity by its public name (the one the FMU variable and
//! the web page use) and carries its value and the limits it broke as
//! fields, so that a wrapper can show them without parsing text.

use core::fmt;

use crate::fmt::Num;

/// A named number of the model, as both wrappers present it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamSpec {
    /// Public name: the FMU variable's name and the key of the page's
    /// configuration object.
    pub name: &'static str,
    /// Unit, in the dotted notation of FMI unit names (`kg.m2`, `N.m`), or
    /// `""` for a pure number.
    pub unit: &'static str,
    /// What it is, for documentation and tool tips.
    pub description: &'static str,
}

impl ParamSpec {
    /// A parameter called `name`, in `unit`, described by `description`.
    pub const fn new(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Self {
            name,
            unit,
            description,
        }
    }
}

/// A user-supplied number that is not acceptable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    /// Public name of the parameter (as in [`ParamSpec::name`]).
    pub name: &'static str,
    /// The rejected value.
    pub value: f64,
    /// Why it was rejected.
    pub reason: &'static str,
    /// For a list of values (the waypoints of a mission), the 0-based
    /// index of the offending entry; `None` for a single value.
    pub index: Option<usize>,
}

impl ParamError {
    /// A new error for parameter `name` with value `value`.
    pub const fn new(name: &'static str, value: f64, reason: &'static str) -> Self {
        Self {
            name,
            value,
            reason,
            index: None,
        }
    }

    /// The same error at entry `index` (0-based) of a list.
    pub const fn at(self, index: usize) -> Self {
        Self {
            index: Some(index),
            ..self
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid {}", self.name)?;
        if let Some(i) = self.index {
            write!(f, "[{i}]")?;
        }
        write!(f, " = {}: {}", Num(self.value), self.reason)
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ParamError {}

/// Which controller margin was violated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Margin {
    /// `D_r = 1 - K2 (alpha u_d - gamma) / (beta Delta²)`, the factor by which
    /// `alpha_r` is divided (eq. 20). The cross-track loop needs `D_r > 0`.
    DR,
    /// The denominator of eq. (6), `u_d cos(delta) (1 - alpha) + gamma`, m/s.
    DeltaDenominator,
}

/// The controller stopped because the closed loop left the region where the
/// control law is defined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlError {
    /// A margin fell below its threshold.
    MarginViolated {
        /// Which margin.
        margin: Margin,
        /// Its value at the failing evaluation.
        value: f64,
        /// The threshold it fell below.
        threshold: f64,
        /// Path parameter (time) of the failing evaluation, s.
        t: f64,
        /// Desired surge velocity at the failing evaluation, m/s.
        u_d: f64,
        /// For [`Margin::DR`], the largest K2 for which `D_r > 0` at this
        /// state, `beta Delta² / (alpha u_d - gamma)`; NaN otherwise.
        k2_bound: f64,
        /// The K2 in use.
        k2: f64,
        /// For [`Margin::DeltaDenominator`], the numerator of eq. (6),
        /// m/s²; 0 for [`Margin::DR`].
        numerator: f64,
        /// The controller state `delta` (eq. 6) at the failing
        /// evaluation, rad.
        delta: f64,
    },
    /// A computed quantity was NaN or infinite (the state diverged or an
    /// input was not finite).
    NonFinite {
        /// The quantity.
        quantity: &'static str,
        /// Time of the evaluation, s.
        t: f64,
    },
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ControlError::MarginViolated {
                margin: Margin::DR,
                value,
                threshold,
                t,
                u_d,
                k2_bound,
                k2,
                ..
            } => write!(
                f,
                "controller margin D_r = {value:.4} fell below {} at t = {t:.3} s \
                 (u_d = {u_d:.3} m/s): with K2 = {}, D_r reaches 0 at \
                 K2 = beta*Delta^2/(alpha*u_d - gamma) = {k2_bound:.4}, a bound that falls \
                 as the speed rises, and eq. (20) becomes singular; lower K2",
                Num(threshold),
                Num(k2),
            ),
            ControlError::MarginViolated {
                margin: Margin::DeltaDenominator,
                value,
                threshold,
                t,
                u_d,
                numerator,
                delta,
                ..
            } => write!(
                f,
                "denominator of eq. (6), u_d*cos(delta)*(1 - alpha) + gamma = {value:.3e} m/s, \
                 fell below {} m/s in magnitude at t = {t:.3} s (u_d = {u_d:.3} m/s) \
                 with its numerator at {numerator:.3e} m/s^2 and delta = {delta:.3e} rad, \
                 where a straight reference has both within {:e}: the reference is too \
                 slow for this vehicle",
                Num(threshold),
                crate::controller::rounding::DELTA_NUM_ROUNDING,
            ),
            ControlError::NonFinite { quantity, t } => {
                write!(f, "{quantity} is not finite at t = {t:.3} s")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ControlError {}

/// Why a simulation could not go on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SimError {
    /// A parameter or input was refused.
    Param(ParamError),
    /// The controller stopped (margin or non-finite value).
    Control(ControlError),
    /// The state became NaN or infinite.
    Diverged {
        /// Time at which it happened, s.
        t: f64,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Param(e) => e.fmt(f),
            SimError::Control(e) => e.fmt(f),
            SimError::Diverged { t } => write!(f, "the state diverged at t = {t:.3} s"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SimError {}

impl From<ParamError> for SimError {
    fn from(e: ParamError) -> Self {
        SimError::Param(e)
    }
}

impl From<ControlError> for SimError {
    fn from(e: ControlError) -> Self {
        SimError::Control(e)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::string::ToString;

    use super::*;

    /// A computed value is printed to 12 significant digits, not with the
    /// rounding noise of its last bits.
    #[test]
    fn messages_print_values_as_people_read_them() {
        let e = ParamError::new("step", 0.1 + 1.4e-15, "must be a multiple of 0.01 s");
        assert_eq!(
            e.to_string(),
            "invalid step = 0.1: must be a multiple of 0.01 s"
        );
        let e = ControlError::MarginViolated {
            margin: Margin::DR,
            value: 0.0999,
            threshold: 0.1,
            t: 12.5,
            u_d: 1.0,
            k2_bound: 2.5,
            k2: 0.1 + 0.2,
            numerator: 0.0,
            delta: 0.0,
        };
        let text = e.to_string();
        assert!(
            text.starts_with("controller margin D_r = 0.0999 fell below 0.1 at t = 12.500 s"),
            "{text}"
        );
        assert!(text.contains("with K2 = 0.3, D_r reaches 0"), "{text}");
        let e = ParamError::new("waypoints", 12.5, "too close").at(3);
        assert_eq!(e.to_string(), "invalid waypoints[3] = 12.5: too close");
    }
}
