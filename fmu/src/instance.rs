//! The safe FMU instance: the FMI 2.0 co-simulation state machine, variable
//! access and stepping over [`auv_core::Simulation`]. Every method returns
//! `Result<_, FmuError>`; the C shims in [`crate::ffi`] only convert
//! arguments and results.

use std::fmt;

use auv_core::thruster::Thrusters;
use auv_core::{
    ControlMode, Gains, ParamError, Scenario, Shape, SimError, Simulation, Snapshot, Trajectory,
    VehicleParams,
};

use crate::logger::{Category, Logger};
use crate::variables::{
    vr, Causality, Kind, Start, Var, Variability, CONTROLLER_ITEMS, OUTPUT_NAMES, SCENARIO_ITEMS,
    VARIABLES,
};
use crate::GUID;

/// Most internal RK4 substeps one `fmi2DoStep` may take. A communication
/// step that needs more is refused, so that every call returns promptly
/// (10⁶ substeps take well under a second here; see the benchmark).
pub const MAX_SUBSTEPS: f64 = 1e6;

/// Status of a failed call, as FMI reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// `fmi2Error`: the call failed; the instance may go on after a reset.
    Error,
    /// `fmi2Fatal`: the instance is unusable.
    Fatal,
}

/// A failed call: its severity and the message the logger receives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FmuError {
    /// Severity.
    pub severity: Severity,
    /// Human-readable reason.
    pub message: String,
}

impl FmuError {
    /// An `fmi2Error` with `message`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            message: message.into(),
        }
    }
}

impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// States of the FMI 2.0 co-simulation state machine (section 4.2.4 of the
/// standard). `StepInProgress` and `StepCanceled` never occur: `fmi2DoStep`
/// always completes synchronously.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call returned `fmi2Error`.
    Error,
    /// After a call returned `fmi2Fatal`.
    Fatal,
}

impl ModelState {
    const fn bit(self) -> u8 {
        match self {
            ModelState::Instantiated => 1,
            ModelState::InitializationMode => 2,
            ModelState::StepComplete => 4,
            ModelState::Terminated => 8,
            ModelState::Error => 16,
            ModelState::Fatal => 32,
        }
    }

    pub(crate) fn code(self) -> u8 {
        self.bit()
    }

    pub(crate) fn from_code(c: u8) -> Option<Self> {
        [
            ModelState::Instantiated,
            ModelState::InitializationMode,
            ModelState::StepComplete,
            ModelState::Terminated,
            ModelState::Error,
            ModelState::Fatal,
        ]
        .into_iter()
        .find(|s| s.bit() == c)
    }
}

/// The FMI functions whose legality depends on the state, with the set of
/// states each may be called in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    Get,
    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    Set,
    /// `fmi2GetFMUstate` and the other FMU-state functions.
    FmuState,
    /// `fmi2GetDirectionalDerivative`.
    DirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus` and its typed variants.
    GetStatus,
}

impl Call {
    /// FMI name of the call, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::FmuState => "fmi2*FMUstate",
            Call::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
        }
    }

    /// Bit set of the states the call is legal in (FMI 2.0, section 4.2.4).
    fn allowed(self) -> u8 {
        use ModelState::*;
        let bits = |states: &[ModelState]| states.iter().fold(0, |m, s| m | s.bit());
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => bits(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                Terminated,
                Error,
            ]),
            Call::SetupExperiment | Call::EnterInitializationMode => bits(&[Instantiated]),
            Call::ExitInitializationMode => bits(&[InitializationMode]),
            Call::Terminate => bits(&[StepComplete]),
            Call::Get | Call::DirectionalDerivative => {
                bits(&[InitializationMode, StepComplete, Terminated, Error])
            }
            Call::Set => bits(&[Instantiated, InitializationMode, StepComplete]),
            Call::SetInputDerivatives => bits(&[Instantiated, InitializationMode, StepComplete]),
            Call::GetOutputDerivatives => bits(&[StepComplete, Terminated, Error]),
            Call::DoStep => bits(&[StepComplete]),
            Call::CancelStep => 0,
            Call::GetStatus => bits(&[StepComplete, Terminated]),
        }
    }
}

/// Current values of every variable, indexed by value reference.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Values {
    pub reals: [f64; vr::COUNT],
    pub ints: [i32; vr::COUNT],
    pub bools: [bool; vr::COUNT],
}

impl Values {
    fn start() -> Self {
        let mut v = Values {
            reals: [0.0; vr::COUNT],
            ints: [0; vr::COUNT],
            bools: [false; vr::COUNT],
        };
        for var in &VARIABLES {
            let i = var.vr as usize;
            match var.start {
                Start::Real(x) => v.reals[i] = x,
                Start::Int(k) => v.ints[i] = k,
                Start::Bool(b) => v.bools[i] = b,
                Start::None => {}
            }
        }
        v
    }

    fn real(&self, vr: u32) -> f64 {
        self.reals[vr as usize]
    }

    /// Checks every settable variable on its own: Reals finite and within
    /// their bounds, enumerations within their items. (How the values fit
    /// together is checked by [`Values::scenario`].)
    pub fn check_each(&self) -> Result<(), FmuError> {
        for var in VARIABLES
            .iter()
            .filter(|v| v.causality != Causality::Output)
        {
            let i = var.vr as usize;
            match var.kind {
                Kind::Real => check_real(var, self.reals[i], "value")?,
                Kind::Enumeration(_) => check_item(var, self.ints[i], "value")?,
                Kind::Boolean => {}
            }
        }
        Ok(())
    }

    /// The scenario these values describe, validated.
    pub fn scenario(&self) -> Result<Scenario, FmuError> {
        let r = |k: u32| self.real(k);
        let p: [f64; 18] = core::array::from_fn(|i| r(vr::VEHICLE + i as u32));
        let vehicle = VehicleParams {
            m: p[0],
            iz: p[1],
            xg: p[2],
            x_udot: p[3],
            y_vdot: p[4],
            y_rdot: p[5],
            n_vdot: p[6],
            n_rdot: p[7],
            x_u: p[8],
            x_uu: p[9],
            y_v: p[10],
            y_r: p[11],
            y_vv: p[12],
            y_rr: p[13],
            n_v: p[14],
            n_r: p[15],
            n_vv: p[16],
            n_rr: p[17],
        };
        let accelerated = |shape| Trajectory {
            accel: r(vr::ACCEL),
            accel_time: r(vr::ACCEL_TIME),
            shape,
        };
        let trajectory = match self.ints[vr::SCENARIO as usize] {
            1 => accelerated(Shape::Circle {
                radius: r(vr::RADIUS),
                rate: r(vr::RATE),
                y_offset: r(vr::Y_OFFSET),
            }),
            2 => accelerated(Shape::Sinusoid {
                amplitude: r(vr::AMPLITUDE),
                wavenumber: r(vr::WAVENUMBER),
            }),
            3 => accelerated(Trajectory::CIRCLE_AS_PRINTED.shape),
            4 => accelerated(Trajectory::SINUSOID_AS_PRINTED.shape),
            5 => accelerated(Shape::Straight),
            k => {
                return Err(FmuError::error(format!(
                    "scenario = {k} is not an item of Scenario (1..5)"
                )))
            }
        };
        let mode = match self.ints[vr::CONTROLLER as usize] {
            1 => ControlMode::Backstepping,
            2 => ControlMode::OpenLoop,
            k => {
                return Err(FmuError::error(format!(
                    "controller = {k} is not an item of Controller (1..2)"
                )))
            }
        };
        let initial = if self.bools[vr::START_ON_REFERENCE as usize] {
            None
        } else {
            Some(core::array::from_fn(|i| r(vr::INITIAL + i as u32)))
        };
        let scenario = Scenario {
            vehicle,
            gains: Gains {
                c1: r(vr::C1),
                c2: r(vr::C2),
                c3: r(vr::C3),
                k1: r(vr::K1),
                k2: r(vr::K2),
            },
            trajectory,
            thrusters: Thrusters {
                lever: r(vr::LEVER),
                k: r(vr::K_THRUST),
                max_thrust: r(vr::MAX_THRUST),
                saturate: self.bools[vr::SATURATE as usize],
            },
            disturbance: core::array::from_fn(|i| r(vr::TAU_DIS + i as u32)),
            step: r(vr::STEP),
            initial,
            mode,
            exact_rates: self.bools[vr::EXACT_RATES as usize],
        };
        scenario.validate().map_err(|e| param_error(&e))?;
        Ok(scenario)
    }
}

/// Refuses a Real that is not finite or lies outside the variable's bounds.
fn check_real(var: &Var, x: f64, setter: &str) -> Result<(), FmuError> {
    let why = if !x.is_finite() {
        "must be a finite number".to_owned()
    } else if var.min.is_some_and(|m| x < m) {
        format!("below its minimum {}", var.min.unwrap_or_default())
    } else if var.max.is_some_and(|m| x > m) {
        format!("above its maximum {}", var.max.unwrap_or_default())
    } else {
        return Ok(());
    };
    Err(FmuError::error(format!(
        "{setter}: {} = {x} refused: {why}",
        var.name
    )))
}

/// Refuses an enumeration value that is not one of its items.
fn check_item(var: &Var, k: i32, setter: &str) -> Result<(), FmuError> {
    let (name, max) = match var.kind {
        Kind::Enumeration("Scenario") => ("Scenario", SCENARIO_ITEMS.len() as i32),
        _ => ("Controller", CONTROLLER_ITEMS.len() as i32),
    };
    if (1..=max).contains(&k) {
        Ok(())
    } else {
        Err(FmuError::error(format!(
            "{setter}: {} = {k} refused: not an item of {name} (1..{max})",
            var.name
        )))
    }
}

fn param_error(e: &ParamError) -> FmuError {
    FmuError::error(format!(
        "invalid {} = {}: {}",
        e.name,
        e.value,
        e.reason
    ))
}

/// Everything `fmi2GetFMUstate` saves.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuState {
    pub(crate) state: ModelState,
    pub(crate) values: Values,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) sim: Option<Snapshot>,
}

/// One instance of the FMU.
pub struct Instance {
    name: String,
    logger: Logger,
    state: ModelState,
    values: Values,
    sim: Option<Simulation>,
    /// Communication time, s: `start_time` plus the simulation's own clock,
    /// which starts at 0 with the scenario (the path parameter is
    /// `s = t - start_time`).
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    outputs_fresh: bool,
}

impl Instance {
    /// `fmi2Instantiate`: refuses anything but co-simulation and the GUID of
    /// this model. A NULL resource location is accepted (none is needed).
    pub fn new(name: &str, fmu_type: i32, guid: &str, logger: Logger) -> Result<Self, FmuError> {
        if fmu_type != crate::ffi::FMI2_COSIMULATION {
            return Err(FmuError::error(format!(
                "fmi2Instantiate: fmuType = {fmu_type} requested, but this FMU supports only co-simulation (1)"
            )));
        }
        if guid != GUID {
            return Err(FmuError::error(format!(
                "fmi2Instantiate: wrong GUID {guid:?}; this FMU has {GUID} (modelDescription.xml from another version?)"
            )));
        }
        Ok(Self {
            name: name.to_owned(),
            logger,
            state: ModelState::Instantiated,
            values: Values::start(),
            sim: None,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_fresh: false,
        })
    }

    /// Instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The logger.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    /// Current state of the state machine.
    pub fn state(&self) -> ModelState {
        self.state
    }

    /// Current communication time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Logs a debug message under `category` if enabled.
    pub fn debug(&self, category: Category, message: &str) {
        self.logger.debug(&self.name, category, message);
    }

    /// Checks that `call` is legal in the current state.
    pub fn check(&self, call: Call) -> Result<(), FmuError> {
        if call.allowed() & self.state.bit() != 0 {
            Ok(())
        } else {
            Err(FmuError::error(format!(
                "{}: Illegal call sequence (instance is in state {:?}).",
                call.name(),
                self.state
            )))
        }
    }

    /// Reports a failed call through the logger. Refusals (illegal call,
    /// bad value) leave the instance as it was; calls that fail part-way
    /// have already moved it to `Error`; a `Fatal` error makes it unusable.
    pub fn report(&mut self, e: &FmuError) {
        if e.severity == Severity::Fatal {
            self.state = ModelState::Fatal;
        }
        self.logger.error(&self.name, e.severity, &e.message);
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmuError> {
        self.check(Call::SetDebugLogging)?;
        self.logger.set_debug_logging(on, categories)
    }

    /// `fmi2SetupExperiment`: records the start and stop time (tolerance is
    /// ignored: the step is fixed).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        self.check(Call::SetupExperiment)?;
        if !start.is_finite() {
            return Err(FmuError::error(format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(FmuError::error(format!(
                    "fmi2SetupExperiment: stopTime = {stop} must be finite and not before startTime = {start}"
                )));
            }
        }
        self.time = start;
        self.start_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.check(Call::EnterInitializationMode)?;
        self.state = ModelState::InitializationMode;
        self.outputs_fresh = false;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: builds the simulation from the values set.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.check(Call::ExitInitializationMode)?;
        if let Err(e) = self.build() {
            self.state = ModelState::Error;
            return Err(e);
        }
        self.state = ModelState::StepComplete;
        Ok(())
    }

    fn build(&mut self) -> Result<(), FmuError> {
        let scenario = self.values.scenario()?;
        let mut sim = Simulation::new(scenario).map_err(|e| param_error(&e))?;
        sim.set_open_loop(
            self.values.real(vr::TAU_U_IN),
            self.values.real(vr::TAU_R_IN),
        )
        .map_err(|e| param_error(&e))?;
        self.sim = Some(sim);
        self.outputs_fresh = false;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        self.check(Call::Terminate)?;
        self.refresh_outputs()?;
        self.state = ModelState::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state after instantiation, with start values.
    pub fn reset(&mut self) -> Result<(), FmuError> {
        self.check(Call::Reset)?;
        self.state = ModelState::Instantiated;
        self.values = Values::start();
        self.sim = None;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.outputs_fresh = false;
        Ok(())
    }

    fn variable(&self, vref: u32, kind: Kind, getter: &str) -> Result<usize, FmuError> {
        let var = VARIABLES
            .get(vref as usize)
            .ok_or_else(|| FmuError::error(format!("{getter}: unknown value reference {vref}")))?;
        let same = matches!(
            (var.kind, kind),
            (Kind::Real, Kind::Real)
                | (Kind::Boolean, Kind::Boolean)
                | (Kind::Enumeration(_), Kind::Enumeration(_))
        );
        if !same {
            return Err(FmuError::error(format!(
                "{getter}: value reference {vref} ({}) is not of this type",
                var.name
            )));
        }
        Ok(vref as usize)
    }

    /// Recomputes the outputs from the simulation, if they are stale.
    fn refresh_outputs(&mut self) -> Result<(), FmuError> {
        if self.outputs_fresh {
            return Ok(());
        }
        let sim = match &self.sim {
            Some(sim) => sim,
            None => {
                // Initialization mode: outputs of the start state.
                self.build()?;
                self.sim.as_ref().expect("just built")
            }
        };
        let o = sim
            .outputs()
            .map_err(|e| FmuError::error(format!("outputs at t = {}: {e}", self.time)))?;
        // The FMU's Real outputs are the core's fields after `t`, up to
        // `saturated` (checked by a test in `variables`).
        let all = o.to_array();
        let values = &all[1..1 + OUTPUT_NAMES.len()];
        let first = vr::FIRST_OUTPUT as usize;
        self.values.reals[first..first + values.len()].copy_from_slice(values);
        self.values.bools[vr::SATURATED as usize] = o.saturated;
        self.outputs_fresh = true;
        Ok(())
    }

    fn prepare_get(&mut self, vrs: &[u32], kind: Kind, getter: &str) -> Result<(), FmuError> {
        self.check(Call::Get)?;
        let mut any_output = false;
        for &v in vrs {
            let i = self.variable(v, kind, getter)?;
            any_output |= VARIABLES[i].causality == Causality::Output;
        }
        if any_output {
            self.refresh_outputs()?;
        }
        Ok(())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        self.prepare_get(vrs, Kind::Real, "fmi2GetReal")?;
        for (o, &v) in out.iter_mut().zip(vrs) {
            *o = self.values.reals[v as usize];
        }
        Ok(())
    }

    /// `fmi2GetInteger` (the enumerations `scenario` and `controller`).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        self.prepare_get(vrs, Kind::Enumeration(""), "fmi2GetInteger")?;
        for (o, &v) in out.iter_mut().zip(vrs) {
            *o = self.values.ints[v as usize];
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        self.prepare_get(vrs, Kind::Boolean, "fmi2GetBoolean")?;
        for (o, &v) in out.iter_mut().zip(vrs) {
            *o = self.values.bools[v as usize];
        }
        Ok(())
    }

    /// `fmi2GetString`: the model has no String variable.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<(), FmuError> {
        self.check(Call::Get)?;
        match vrs.first() {
            None => Ok(()),
            Some(v) => Err(FmuError::error(format!(
                "fmi2GetString: unknown value reference {v} (the model has no String variable)"
            ))),
        }
    }

    /// `fmi2SetString`: the model has no String variable.
    pub fn set_string(&mut self, vrs: &[u32]) -> Result<(), FmuError> {
        self.check(Call::Set)?;
        match vrs.first() {
            None => Ok(()),
            Some(v) => Err(FmuError::error(format!(
                "fmi2SetString: unknown value reference {v} (the model has no String variable)"
            ))),
        }
    }

    /// Whether variable `i` may be set in the current state.
    fn check_settable(&self, i: usize, setter: &str) -> Result<(), FmuError> {
        let var = &VARIABLES[i];
        let ok = match (var.causality, var.variability) {
            (Causality::Output, _) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, _) => self.state != ModelState::StepComplete,
        };
        if ok {
            Ok(())
        } else if var.causality == Causality::Output {
            Err(FmuError::error(format!(
                "{setter}: {} is an output and cannot be set",
                var.name
            )))
        } else {
            Err(FmuError::error(format!(
                "{setter}: {} is a fixed parameter and cannot be set after initialization",
                var.name
            )))
        }
    }

    /// Applies a change of values atomically. Before initialization ends,
    /// values are checked one by one (done by the setters) and how they fit
    /// together is checked at `fmi2ExitInitializationMode`, so the order of
    /// the set calls does not matter; in step mode the change takes effect
    /// at once, so the whole scenario is checked and inputs and tunable
    /// parameters go to the simulation. On error nothing changes.
    fn commit(&mut self, values: Values) -> Result<(), FmuError> {
        if self.state == ModelState::StepComplete {
            let scenario = values.scenario()?;
            if let Some(sim) = &mut self.sim {
                sim.set_gains(scenario.gains).map_err(|e| param_error(&e))?;
                sim.set_thrusters(scenario.thrusters)
                    .map_err(|e| param_error(&e))?;
                sim.set_disturbance(scenario.disturbance)
                    .map_err(|e| param_error(&e))?;
                sim.set_open_loop(values.real(vr::TAU_U_IN), values.real(vr::TAU_R_IN))
                    .map_err(|e| param_error(&e))?;
            }
        } else {
            self.sim = None;
        }
        self.values = values;
        self.outputs_fresh = false;
        Ok(())
    }

    /// `fmi2SetReal`: refuses NaN, infinite and non-physical values, naming
    /// the variable; on error no value changes.
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Result<(), FmuError> {
        self.check(Call::Set)?;
        let mut values = self.values.clone();
        for (&v, &x) in vrs.iter().zip(vals) {
            let i = self.variable(v, Kind::Real, "fmi2SetReal")?;
            self.check_settable(i, "fmi2SetReal")?;
            check_real(&VARIABLES[i], x, "fmi2SetReal")?;
            values.reals[i] = x;
        }
        self.commit(values)
    }

    /// `fmi2SetInteger` (the enumerations).
    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Result<(), FmuError> {
        self.check(Call::Set)?;
        let mut values = self.values.clone();
        for (&v, &k) in vrs.iter().zip(vals) {
            let i = self.variable(v, Kind::Enumeration(""), "fmi2SetInteger")?;
            self.check_settable(i, "fmi2SetInteger")?;
            check_item(&VARIABLES[i], k, "fmi2SetInteger")?;
            values.ints[i] = k;
        }
        self.commit(values)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Result<(), FmuError> {
        self.check(Call::Set)?;
        let mut values = self.values.clone();
        for (&v, &b) in vrs.iter().zip(vals) {
            let i = self.variable(v, Kind::Boolean, "fmi2SetBoolean")?;
            self.check_settable(i, "fmi2SetBoolean")?;
            values.bools[i] = b;
        }
        self.commit(values)
    }

    /// `fmi2DoStep`: advances from `t` by `h` in equal RK4 substeps of at
    /// most `step`. Checks that `t` is the current communication point, that
    /// `h` is positive and finite, that the stop time is not passed, and that
    /// no more than [`MAX_SUBSTEPS`] substeps are needed.
    ///
    /// Returns whether a warning was logged (a thruster reached its limit),
    /// for `fmi2Warning`. When the controller stops (a margin is violated)
    /// or the state diverges, the instance goes back to the communication
    /// point `t`, where the outputs stay readable, enters `Error`, and the
    /// message says why; a smaller step would fail at the same time, so this
    /// is an error, not a discarded step.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<bool, FmuError> {
        self.check(Call::DoStep)?;
        let tol = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(FmuError::error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not match the FMU's time {}",
                self.time
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(FmuError::error(format!(
                "fmi2DoStep: communicationStepSize = {h} must be positive and finite"
            )));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(FmuError::error(format!(
                    "fmi2DoStep: t + h = {} passes the stop time {stop}",
                    t + h
                )));
            }
        }
        let step = self.values.real(vr::STEP);
        if h / step > MAX_SUBSTEPS {
            return Err(FmuError::error(format!(
                "fmi2DoStep: communicationStepSize = {h} s needs {:.3e} internal steps of {step} s; at most {MAX_SUBSTEPS:e} per call",
                (h / step).ceil()
            )));
        }
        let sim = self.sim.as_mut().ok_or_else(|| FmuError {
            severity: Severity::Fatal,
            message: "fmi2DoStep: no simulation (internal error)".into(),
        })?;
        let before = sim.snapshot();
        let was_saturated = self.values.bools[vr::SATURATED as usize];
        self.outputs_fresh = false;
        if let Err(e) = sim.advance(h) {
            sim.restore(&before).map_err(|e| param_error(&e))?;
            self.state = ModelState::Error;
            let message = match e {
                SimError::Control(_) => format!(
                    "fmi2DoStep: {e} (scenario time; the step from t = {t} by h = {h} was not taken)"
                ),
                _ => format!("fmi2DoStep: {e} (the step from t = {t} by h = {h} was not taken)"),
            };
            return Err(FmuError::error(message));
        }
        self.time = t + h;
        self.refresh_outputs()?;
        let saturated = self.values.bools[vr::SATURATED as usize];
        let warn = saturated && !was_saturated && self.logger.enabled(Category::Warning);
        if warn {
            self.logger.warning(
                &self.name,
                &format!("a thruster reached max_thrust at t = {}", self.time),
            );
        }
        Ok(warn)
    }

    /// `fmi2GetFMUstate`: a copy of everything needed to resume.
    pub fn get_fmu_state(&self) -> Result<FmuState, FmuError> {
        self.check(Call::FmuState)?;
        Ok(FmuState {
            state: self.state,
            values: self.values.clone(),
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            sim: self.sim.as_ref().map(|s| s.snapshot()),
        })
    }

    /// `fmi2SetFMUstate`: resumes from a saved state, bit for bit.
    pub fn set_fmu_state(&mut self, s: &FmuState) -> Result<(), FmuError> {
        self.check(Call::FmuState)?;
        let sim = match &s.sim {
            Some(snap) => {
                let scenario = s.values.scenario()?;
                let mut sim = Simulation::new(scenario).map_err(|e| param_error(&e))?;
                sim.set_open_loop(s.values.real(vr::TAU_U_IN), s.values.real(vr::TAU_R_IN))
                    .map_err(|e| param_error(&e))?;
                sim.restore(snap).map_err(|e| param_error(&e))?;
                Some(sim)
            }
            None => None,
        };
        self.state = s.state;
        self.values = s.values.clone();
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.sim = sim;
        self.outputs_fresh = false;
        Ok(())
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}
