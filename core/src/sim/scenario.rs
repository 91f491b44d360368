//! What a simulation runs: the [`ControlMode`] and the [`Scenario`]
//! (vehicle and plant, gains, thrusters, disturbance, current, step,
//! initial state, mode, exact rates, observer, trajectory), the bounds of
//! the step ([`MIN_STEP`], [`MAX_STEP`]), the paper's disturbance, and the
//! checks of finite numbers the settings share.

use crate::controller::gains::Gains;
use crate::current::Current;
use crate::error::ParamError;
use crate::observer::ObserverGains;
use crate::params::VehicleParams;
use crate::reference::trajectory::Trajectory;
use crate::thruster::Thrusters;

/// Who sets the thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ControlMode {
    /// The backstepping law of eqs. (6)-(20).
    #[default]
    Backstepping,
    /// `tau_u`, `tau_r` are set from outside ([`Simulation::set_open_loop`](crate::Simulation::set_open_loop)).
    OpenLoop,
    /// The backstepping law with a disturbance observer and compensation
    /// (docs/compensated.md).
    Compensated,
}

impl ControlMode {
    /// Every mode, in the order the FMU numbers them (from 1).
    pub const ALL: [Self; 3] = [Self::Backstepping, Self::OpenLoop, Self::Compensated];

    /// Public name (`snake_case`).
    pub const fn name(self) -> &'static str {
        match self {
            Self::Backstepping => "backstepping",
            Self::OpenLoop => "open_loop",
            Self::Compensated => "compensated",
        }
    }

    /// One line on who sets the thrust.
    pub const fn description(self) -> &'static str {
        match self {
            Self::Backstepping => "the backstepping tracking law, eqs. (6)-(20)",
            Self::OpenLoop => "tau_u = tau_u_in, tau_r = tau_r_in",
            Self::Compensated => {
                "the backstepping law with a disturbance observer: surge and yaw \
                 disturbances cancelled, delta corrected for the sway force"
            }
        }
    }

    /// The mode called `name`, if any.
    pub fn by_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The mode numbered `index` (1-based, as the FMU's `controller`).
    pub fn by_index(index: i32) -> Option<Self> {
        let i = usize::try_from(index).ok()?.checked_sub(1)?;
        Self::ALL.get(i).copied()
    }
}

/// Everything that defines a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// Vehicle (Table II, SNAME form): the model the law and the observer
    /// use, and the plant unless [`Scenario::plant`] says otherwise.
    pub vehicle: VehicleParams,
    /// The plant's own coefficients where they differ from the law's
    /// model (a vehicle whose Table II is known only to 20 %, say);
    /// `None`: the plant is [`Scenario::vehicle`], as in the paper.
    pub plant: Option<VehicleParams>,
    /// Control gains.
    pub gains: Gains,
    /// Thrusters.
    pub thrusters: Thrusters,
    /// Constant body-frame disturbance `[X, Y, N]` (N, N, N m).
    pub disturbance: [f64; 3],
    /// Earth-fixed ocean current (docs/current.md); [`Current::NONE`] for
    /// still water, the paper's case.
    pub current: Current,
    /// Internal RK4 step, s.
    pub step: f64,
    /// Initial `[x, y, psi, u, v, r]`; `None`: at rest with the transformed
    /// point of eq. (10) on the reference (`x = -eps`, `y = 0`, `psi = 0`),
    /// so that all initial errors are zero, as in the paper.
    pub initial: Option<[f64; 6]>,
    /// Closed or open loop.
    pub mode: ControlMode,
    /// Whether the law differentiates `beta` and `gamma` exactly (default)
    /// or holds them constant as the paper does; see
    /// [`Controller::exact_rates`](crate::Controller::exact_rates).
    pub exact_rates: bool,
    /// Observer tuning and bounds of [`ControlMode::Compensated`].
    pub observer: ObserverGains,
    /// Reference trajectory.
    pub trajectory: Trajectory,
}

impl Default for Scenario {
    fn default() -> Self {
        Self::circle()
    }
}

/// Largest internal step accepted, s.
pub const MAX_STEP: f64 = 1.0;

/// Smallest internal step accepted, s.
pub const MIN_STEP: f64 = 1e-6;

/// The paper's disturbance: 5 N surge, 5 N sway, 2 N m yaw.
pub const PAPER_DISTURBANCE: [f64; 3] = [5.0, 5.0, 2.0];

impl Scenario {
    /// Default circle (R = 25 m, 1 m/s), default gains, no disturbance,
    /// 0.01 s step.
    pub fn circle() -> Self {
        Self {
            vehicle: VehicleParams::JUBILEE,
            plant: None,
            gains: Gains::DEFAULT,
            trajectory: Trajectory::CIRCLE,
            thrusters: Thrusters::JUBILEE,
            disturbance: [0.0; 3],
            current: Current::NONE,
            step: 0.01,
            initial: None,
            mode: ControlMode::Backstepping,
            exact_rates: true,
            observer: ObserverGains::DEFAULT,
        }
    }

    /// Default sinusoid (A = 10 m, 0.032 rad/s), otherwise as [`Self::circle`].
    pub fn sinusoid() -> Self {
        Self {
            trajectory: Trajectory::SINUSOID,
            ..Self::circle()
        }
    }

    /// The same scenario with the paper's disturbance (5 N, 5 N, 2 N m).
    pub fn with_paper_disturbance(self) -> Self {
        Self {
            disturbance: PAPER_DISTURBANCE,
            ..self
        }
    }

    /// Checks every number of the scenario; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.vehicle.validate()?;
        if let Some(plant) = &self.plant {
            plant.validate_as_plant()?;
        }
        self.gains.validate()?;
        self.trajectory.validate()?;
        self.thrusters.validate()?;
        self.observer.validate()?;
        self.current.validate()?;
        all_finite(DISTURBANCE_NAMES, self.disturbance)?;
        finite("step", self.step)?;
        if !(MIN_STEP..=MAX_STEP).contains(&self.step) {
            return Err(ParamError::new(
                "step",
                self.step,
                "internal step must be in [1e-6, 1] s",
            ));
        }
        if let Some(init) = self.initial {
            all_finite(["x0", "y0", "psi0", "u0", "v0", "r0"], init)?;
        }
        Ok(())
    }
}

/// Public names of the components of [`Scenario::disturbance`].
pub(super) const DISTURBANCE_NAMES: [&str; 3] = ["tau_dis_u", "tau_dis_v", "tau_dis_r"];

/// Refuses the first of `values` that is not finite, under its name in
/// `names`.
pub(super) fn all_finite<const N: usize>(
    names: [&'static str; N],
    values: [f64; N],
) -> Result<(), ParamError> {
    for (name, v) in names.into_iter().zip(values) {
        finite(name, v)?;
    }
    Ok(())
}

/// Refuses `v` under `name` unless it is finite.
pub(super) fn finite(name: &'static str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ParamError::new(name, v, "must be a finite number"))
    }
}
