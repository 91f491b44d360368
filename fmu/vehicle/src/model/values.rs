//! The current value of every variable, typed, and the core scenario that
//! the parameters describe.

use auv_core::fmt::Num;
use auv_core::thruster::Thrusters;
use auv_core::{
    ControlMode, Current, Gains, ObserverGains, ParamError, PathSample, Preset, Scenario, Shape,
    Taylor, Trajectory, VehicleParams,
};

use crate::table::choices::SCENARIOS;
use crate::table::choices::{EXTERNAL_SCENARIO, WAYPOINTS_SCENARIO};
use crate::table::mission;
use crate::table::units::k_to_core;
use crate::table::variables::VARIABLES;
use crate::table::vr;
use fmi_layer::base::table::{Kind, Var};
use fmi_layer::base::{check, error::FmuError, variable::Value};

/// One value per variable, indexed by value reference, each of its
/// variable's type; the one String variable's text apart.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    numbers: [Value; vr::COUNT],
    /// The text of `waypoints`, checked by [`mission::parse`].
    text: String,
}

/// The value references of the trajectory's parameters, in the order of
/// [`Trajectory::PARAMS`].
const TRAJECTORY: [u32; Trajectory::PARAMS.len()] = [
    vr::ACCEL,
    vr::ACCEL_TIME,
    vr::RADIUS,
    vr::RATE,
    vr::Y_OFFSET,
    vr::AMPLITUDE,
    vr::WAVENUMBER,
    vr::CRUISE_SPEED,
    vr::TURN_RADIUS,
];

/// The placeholder of a variable without a start value (outputs).
const fn zero(kind: Kind) -> Value {
    match kind {
        Kind::Real => Value::Real(0.0),
        Kind::Choice(_) => Value::Integer(0),
        Kind::Boolean => Value::Boolean(false),
        // A placeholder: the text is `Values::text`.
        Kind::Count | Kind::Text(_) => Value::Integer(0),
    }
}

/// The core's refusal of a value, as the FMU reports it: the core names
/// the variable by its public name, which is the FMU variable's.
pub fn param_error(e: &ParamError) -> FmuError {
    FmuError::refused(e.to_string())
}

impl Values {
    /// Every variable at its start value (outputs at zero until computed).
    pub fn start() -> Self {
        Self {
            numbers: core::array::from_fn(|i| {
                let var = &VARIABLES[i];
                var.start.unwrap_or(zero(var.kind))
            }),
            text: mission::SURVEY_TEXT.to_owned(),
        }
    }

    /// The value of variable `vr` (a placeholder for the String variable:
    /// its text is [`Values::text`]).
    pub fn get(&self, vr: u32) -> Value {
        self.numbers[vr as usize]
    }

    /// All values, in value-reference order.
    pub fn as_slice(&self) -> &[Value] {
        &self.numbers
    }

    /// The text of the String parameter `waypoints`.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Sets the text of `waypoints` after checking that it parses; on
    /// error nothing changes.
    pub fn set_text(&mut self, text: &str) -> Result<(), FmuError> {
        if text.len() > mission::MAX_TEXT {
            return Err(FmuError::refused(format!(
                "waypoints refused: {} bytes, at most {}",
                text.len(),
                mission::MAX_TEXT
            )));
        }
        mission::parse(text).map_err(FmuError::refused)?;
        self.text = text.to_owned();
        Ok(())
    }

    /// The value of `vr` as messages show it (the String in quotes).
    pub fn shown(&self, vr: u32) -> String {
        match VARIABLES[vr as usize].kind {
            Kind::Text(_) => format!("{:?}", self.text),
            _ => shown(self.get(vr)),
        }
    }

    /// Sets variable `vr` after checking the value on its own (see
    /// [`check()`]); on error nothing changes.
    pub fn set(&mut self, vr: u32, value: Value) -> Result<(), FmuError> {
        let var = &VARIABLES[vr as usize];
        check(var, value)?;
        self.numbers[vr as usize] = value;
        Ok(())
    }

    /// Writes a computed output.
    pub fn put_output(&mut self, vr: u32, value: Value) {
        debug_assert!(VARIABLES[vr as usize].causality.computed());
        self.numbers[vr as usize] = value;
    }

    /// The Real `vr`.
    pub fn real(&self, vr: u32) -> f64 {
        match self.get(vr) {
            Value::Real(x) => x,
            _ => f64::NAN,
        }
    }

    fn boolean(&self, vr: u32) -> bool {
        matches!(self.get(vr), Value::Boolean(true))
    }

    fn integer(&self, vr: u32) -> i32 {
        match self.get(vr) {
            Value::Integer(k) => k,
            _ => 0,
        }
    }

    /// The open-loop surge force (N) and yaw moment (N m).
    pub fn open_loop(&self) -> (f64, f64) {
        (self.real(vr::TAU_U_IN), self.real(vr::TAU_R_IN))
    }

    /// The ocean current the inputs `current_speed` (m/s) and
    /// `current_direction` (rad) describe.
    pub fn current(&self) -> Current {
        Current::new(self.real(vr::CURRENT), self.real(vr::CURRENT + 1))
    }

    /// The external reference's inputs x_ref .. jy_ref and sx_ref,
    /// sy_ref as given at the path parameter `t0` (s): the segment of
    /// their quartic Taylor polynomial from there.
    pub fn segment(&self, t0: f64) -> Taylor {
        let at = PathSample::from_array(core::array::from_fn(|i| {
            self.real(vr::REFERENCE_INPUT + i as u32)
        }));
        let snap = core::array::from_fn(|i| self.real(vr::SNAP_INPUT + i as u32));
        Taylor::new(t0, at).with_snap(snap)
    }

    /// Whether `scenario` is [`EXTERNAL_SCENARIO`], the reference of the
    /// inputs.
    pub fn external(&self) -> bool {
        self.integer(vr::SCENARIO) == EXTERNAL_SCENARIO
    }

    /// The trajectory preset `scenario` selects; `None` for
    /// [`WAYPOINTS_SCENARIO`], the mission of `waypoints`, and for
    /// [`EXTERNAL_SCENARIO`], the reference of the inputs.
    fn preset(&self) -> Result<Option<&'static Preset>, FmuError> {
        let k = self.integer(vr::SCENARIO);
        if k == WAYPOINTS_SCENARIO || k == EXTERNAL_SCENARIO {
            return Ok(None);
        }
        Preset::by_index(k)
            .map(Some)
            .ok_or_else(|| refused_choice(vr::SCENARIO, k))
    }

    /// The name of the scenario selected, as messages show it:
    /// `scenario = 2 (sinusoid)`.
    fn scenario_shown(&self) -> String {
        let k = self.integer(vr::SCENARIO);
        let name = SCENARIOS.item(k).map_or("?", |item| item.0);
        format!("scenario = {k} ({name})")
    }

    /// The control mode `controller` selects.
    pub fn mode(&self) -> Result<ControlMode, FmuError> {
        let k = self.integer(vr::CONTROLLER);
        ControlMode::by_index(k).ok_or_else(|| refused_choice(vr::CONTROLLER, k))
    }

    /// Why the value of parameter `vr` is not used with these values, if
    /// it is not: the selector that rules it out with its value, e.g.
    /// `start_on_reference = true`. `x0..r0` are used only when
    /// `start_on_reference = false`; `radius`, `rate`, `y_offset` only for
    /// an adjustable circle preset and `amplitude`, `wavenumber` only for an
    /// adjustable sinusoid; the gains and `exact_rates` only when a control
    /// law runs (not in open loop); the observer's parameters only for
    /// the compensated law; x_ref .. jy_ref, sx_ref and sy_ref only when
    /// scenario = external.
    pub fn unused_because(&self, vr: u32) -> Option<String> {
        let initial = vr::INITIAL..vr::INITIAL + 6;
        let circle = [vr::RADIUS, vr::RATE, vr::Y_OFFSET];
        let sinusoid = [vr::AMPLITUDE, vr::WAVENUMBER];
        let law = vr::GAINS..vr::GAINS + Gains::FIELDS.len() as u32;
        let mut observer = (0..ObserverGains::FIELDS.len()).map(vr::observer);
        let reference = vr::REFERENCE_INPUT..vr::REFERENCE_INPUT + 8;
        let snap = vr::SNAP_INPUT..vr::SNAP_INPUT + 2;
        if reference.contains(&vr) || snap.contains(&vr) {
            return (!self.external()).then(|| self.scenario_shown());
        }
        if initial.contains(&vr) {
            return self
                .boolean(vr::START_ON_REFERENCE)
                .then(|| "start_on_reference = true".to_owned());
        }
        if (vr::PLANT..vr::PLANT + VehicleParams::FIELDS.len() as u32).contains(&vr) {
            return (!self.boolean(vr::PLANT_OWN)).then(|| "plant_own = false".to_owned());
        }
        if circle.contains(&vr) || sinusoid.contains(&vr) {
            let preset = self.preset().ok()?;
            let used = preset.is_some_and(|preset| {
                preset.adjustable
                    && match preset.trajectory.shape {
                        Shape::Circle { .. } => circle.contains(&vr),
                        Shape::Sinusoid { .. } => sinusoid.contains(&vr),
                        Shape::Straight => false,
                        Shape::Waypoints(_)
                        | Shape::Survey
                        | Shape::Zigzag
                        | Shape::External(_) => false,
                    }
            });
            return (!used).then(|| self.scenario_shown());
        }
        if vr == vr::CRUISE_SPEED || vr == vr::TURN_RADIUS || vr == vr::WAYPOINTS {
            let preset = self.preset().ok()?;
            let used = match preset {
                None => self.integer(vr::SCENARIO) == WAYPOINTS_SCENARIO,
                Some(p) => {
                    vr != vr::WAYPOINTS && p.adjustable && p.trajectory.shape.waypoints().is_some()
                }
            };
            return (!used).then(|| self.scenario_shown());
        }
        if law.contains(&vr) || vr == vr::EXACT_RATES {
            let mode = self.mode().ok()?;
            let k = self.integer(vr::CONTROLLER);
            return (mode == ControlMode::OpenLoop)
                .then(|| format!("controller = {k} ({})", mode.name()));
        }
        if observer.any(|o| o == vr) {
            let mode = self.mode().ok()?;
            let k = self.integer(vr::CONTROLLER);
            return (mode != ControlMode::Compensated)
                .then(|| format!("controller = {k} ({})", mode.name()));
        }
        None
    }

    /// The scenario these values describe, validated by the core: the
    /// trajectory of the preset (or of the mission of `waypoints`, its
    /// refusal naming the waypoint, 0-based) with the trajectory's
    /// parameters, built by the core as the mission FMU builds it
    /// ([`Trajectory::of_params`]).
    pub fn scenario(&self) -> Result<Scenario, FmuError> {
        if self.external() {
            // The inputs as given at the start, the path parameter's 0.
            return self.finish(Shape::External(self.segment(0.0)));
        }
        let preset = self.preset()?;
        let points = match preset {
            None => mission::parse(&self.text).map_err(FmuError::refused)?,
            Some(_) => Vec::new(),
        };
        let values = TRAJECTORY.map(|v| self.real(v));
        let trajectory =
            Trajectory::of_params(preset, &values, &points).map_err(|e| param_error(&e))?;
        self.finish(trajectory.shape)
    }

    /// The scenario of these values with the trajectory's `shape`,
    /// validated by the core.
    fn finish(&self, shape: Shape) -> Result<Scenario, FmuError> {
        let r = |k: u32| self.real(k);
        // The coefficients of Table II from value reference `first` on.
        let params = |first: u32| {
            let mut p = VehicleParams::JUBILEE;
            for (i, f) in VehicleParams::FIELDS.iter().enumerate() {
                p.set(f.name, r(first + i as u32));
            }
            p
        };
        let vehicle = params(vr::VEHICLE);
        // The plant's own coefficients, when it has them (plant_own).
        let plant = self.boolean(vr::PLANT_OWN).then(|| params(vr::PLANT));
        let mut gains = Gains::DEFAULT;
        for (i, f) in Gains::FIELDS.iter().enumerate() {
            gains.set(f.name, r(vr::GAINS + i as u32));
        }
        let trajectory = Trajectory {
            accel: r(vr::ACCEL),
            accel_time: r(vr::ACCEL_TIME),
            shape,
        };
        let mode = self.mode()?;
        let initial = if self.boolean(vr::START_ON_REFERENCE) {
            None
        } else {
            Some(core::array::from_fn(|i| r(vr::INITIAL + i as u32)))
        };
        let scenario = Scenario {
            vehicle,
            plant,
            gains,
            trajectory,
            thrusters: Thrusters {
                lever: r(vr::LEVER),
                // N/(rad/s)² here, N/rpm² in the core.
                k: k_to_core(r(vr::K_THRUST)),
                max_thrust: r(vr::MAX_THRUST),
                saturate: self.boolean(vr::SATURATE),
            },
            disturbance: core::array::from_fn(|i| r(vr::TAU_DIS + i as u32)),
            step: r(vr::STEP),
            initial,
            mode,
            exact_rates: self.boolean(vr::EXACT_RATES),
            observer: ObserverGains {
                l: r(vr::observer(0)),
                max_force: r(vr::observer(1)),
                max_moment: r(vr::observer(2)),
                k_int: r(vr::observer(3)),
                k_cur: r(vr::observer(4)),
            },
            current: self.current(),
        };
        scenario.validate().map_err(|e| param_error(&e))?;
        Ok(scenario)
    }
}

/// A value as messages show it: a Real to [`Num`]'s significant digits.
pub fn shown(value: Value) -> String {
    match value {
        Value::Real(x) => Num(x).to_string(),
        Value::Integer(k) => k.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// The refusal of `k` for the selector `vr`.
fn refused_choice(vr: u32, k: i32) -> FmuError {
    let var = &VARIABLES[vr as usize];
    match var.kind {
        Kind::Choice(c) => check::choice_refused(var.name, k, c.max(), &c.listing()),
        _ => FmuError::fatal(format!("{} is not a selector (internal error)", var.name)),
    }
}

/// Refuses a value of `var` that is not of its type, a Real that is not
/// finite or lies outside the variable's bounds, and a selector value that
/// is not one of its choices.
pub fn check(var: &Var, value: Value) -> Result<(), FmuError> {
    let why = match (var.kind, value) {
        (Kind::Real, Value::Real(x)) => return check::real(var.name, x, var.min, var.max),
        (Kind::Choice(c), Value::Integer(k)) => {
            if c.item(k).is_some() {
                return Ok(());
            }
            return Err(refused_choice(var.vr, k));
        }
        (Kind::Boolean, Value::Boolean(_)) => return Ok(()),
        (_, v) => format!("{v:?} is not of the variable's type"),
    };
    Err(FmuError::refused(format!(
        "{} = {} refused: {why}",
        var.name,
        shown(value)
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trajectory_rows_are_those_of_the_cores_parameters() {
        for (v, p) in TRAJECTORY.iter().zip(&Trajectory::PARAMS) {
            assert_eq!(VARIABLES[*v as usize].name, p.spec.name);
        }
    }
}
