//! The mission model behind the FMI layer: the parameters, the trajectory
//! they describe (built by the core, [`Trajectory::of_params`]) and its
//! reference at the communication time. The FMI rules (state machine,
//! access, logging, C types, saved states' envelope) are the generic
//! layer's, in [`fmi_layer::base`]. Co-simulation only.

use auv_core::fmt::Num;
use auv_core::waypoints::text::{self, MAX_TEXT};
use auv_core::{PathFrame, Preset, Reference, Shape, Trajectory};
use fmi_layer::base::serial::Reader;
use fmi_layer::base::{
    capabilities::Capabilities,
    check,
    error::FmuError,
    machine::ModelState,
    model::{CompletedStep, EventInfo, Model, StepOutcome, Warnings},
    variable::{Access, Value},
};

use crate::table::variables::{self, vr, GUID, SCENARIOS, VARIABLES, WAYPOINTS_SCENARIO};
use fmi_layer::base::table::Kind;

/// The capability flags of co-simulation, from which the model description
/// writes its `<CoSimulation>`; there is no `<ModelExchange>`
/// ([`Model::MODEL_EXCHANGE`] is false).
pub const CAPABILITIES: Capabilities = Capabilities {
    needs_execution_tool: false,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
    completed_integrator_step_not_needed: true,
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    can_run_asynchronuously: false,
};

/// Number of trajectory parameters ([`Trajectory::PARAMS`]).
const N_PARAMS: usize = Trajectory::PARAMS.len();

/// The scenario time `s` (s, from `startTime`) of the communication point.
/// Over a run of equal communication steps `h` it is `offset + n h`, as
/// the vehicle's clock is `n step` over its step grid, so that stepped at
/// the vehicle's step the two sample the reference at the same `s`, bit
/// for bit, and a long run accumulates no rounding; a step of another
/// size starts a new run from where the clock is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clock {
    /// Where the run of equal steps began, s.
    offset: f64,
    /// Steps taken in it.
    steps: u64,
    /// Their size, s (0 before the first).
    h: f64,
}

impl Clock {
    const START: Self = Self {
        offset: 0.0,
        steps: 0,
        h: 0.0,
    };

    /// The scenario time, s.
    pub fn now(&self) -> f64 {
        self.offset + self.steps as f64 * self.h
    }

    /// The clock after a step of `h` (s).
    fn after(self, h: f64) -> Self {
        if h.to_bits() == self.h.to_bits() {
            Self {
                steps: self.steps + 1,
                ..self
            }
        } else {
            Self {
                offset: self.now(),
                steps: 1,
                h,
            }
        }
    }
}

/// The values a host sets, and where the instance is in time: everything
/// a saved FMU state holds (the trajectory is built again from it).
#[derive(Clone, Debug, PartialEq)]
pub struct MissionState {
    /// `scenario`.
    scenario: i32,
    /// The trajectory parameters, in the order of [`Trajectory::PARAMS`].
    params: [f64; N_PARAMS],
    /// The text of `waypoints`, as [`text::parse`] accepts it.
    text: String,
    /// `startTime`, s.
    start_time: f64,
    /// `stopTime`, s, if defined.
    stop_time: Option<f64>,
    /// Communication time, s.
    time: f64,
    /// Scenario time of the communication point.
    clock: Clock,
    /// Whether initialization has ended (the trajectory is then built and
    /// the values fixed).
    initialized: bool,
}

/// One instance of the mission model.
pub struct MissionModel {
    state: MissionState,
    /// The trajectory of the values, once built (resolved: a named mission
    /// is built into its waypoints).
    trajectory: Option<Trajectory>,
}

/// The refusal of the core's [`auv_core::ParamError`]: it names the
/// variable by its public name, which is the FMU variable's.
fn param_error(e: &auv_core::ParamError) -> FmuError {
    FmuError::refused(e.to_string())
}

/// Checks a value of `vr` on its own: its type, a Real finite and within
/// its bounds, `scenario` one of its values.
fn check_value(vr: u32, value: Value) -> Result<(), FmuError> {
    let var = &VARIABLES[vr as usize];
    match (var.kind, value) {
        (Kind::Real, Value::Real(x)) => check::real(var.name, x, var.min, var.max),
        (Kind::Choice(_), Value::Integer(k)) => SCENARIOS.check(var.name, k),
        (_, v) => Err(FmuError::fatal(format!(
            "{} = {v:?} is not of the variable's type (internal error)",
            var.name
        ))),
    }
}

impl MissionState {
    fn start() -> Self {
        Self {
            scenario: 1,
            params: core::array::from_fn(|i| Trajectory::PARAMS[i].start),
            text: variables::WAYPOINTS_START.to_owned(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            clock: Clock::START,
            initialized: false,
        }
    }

    /// The trajectory these values describe, built and checked by the
    /// core, resolved for sampling.
    fn trajectory(&self) -> Result<Trajectory, FmuError> {
        let preset = if self.scenario == WAYPOINTS_SCENARIO {
            None
        } else {
            SCENARIOS.check("scenario", self.scenario)?;
            let p = Preset::by_index(self.scenario);
            Some(p.ok_or_else(|| FmuError::fatal("no preset (internal error)"))?)
        };
        let points = match preset {
            None => text::parse(&self.text).map_err(FmuError::refused)?,
            Some(_) => Vec::new(),
        };
        Trajectory::of_params(preset, &self.params, &points)
            .map(|t| t.resolved())
            .map_err(|e| param_error(&e))
    }
}

impl MissionModel {
    /// The trajectory, built from the values set so far if not yet.
    fn built(&mut self) -> Result<&Trajectory, FmuError> {
        if self.trajectory.is_none() {
            self.trajectory = Some(self.state.trajectory()?);
        }
        self.trajectory
            .as_ref()
            .ok_or_else(|| FmuError::fatal("no trajectory (internal error)"))
    }

    /// The output `vr` at the communication point.
    fn output(&mut self, vr: u32) -> Result<Value, FmuError> {
        let s = self.state.clock.now();
        let trajectory = self.built()?;
        let mission = match &trajectory.shape {
            Shape::Waypoints(m) => Some(m),
            _ => None,
        };
        let sample = trajectory.sample(s);
        let value = match vr {
            vr::PSI_D => Value::Real(PathFrame::from_sample(&sample).psi_d),
            // At most 63 legs.
            vr::LEG => Value::Integer(mission.map_or(0, |m| m.leg_at(s)) as i32),
            vr::DONE => Value::Boolean(mission.is_some_and(|m| s >= m.arrival_time())),
            v if v >= vr::SNAP => Value::Real(trajectory.snap(s)[(v - vr::SNAP) as usize]),
            _ => Value::Real(sample.to_array()[(vr - vr::REFERENCE) as usize]),
        };
        Ok(value)
    }
}

/// Model exchange is not provided: the layer refuses `fmi2ModelExchange`
/// at `fmi2Instantiate`, so these are never reached.
fn no_model_exchange() -> FmuError {
    FmuError::fatal("this FMU provides co-simulation only (internal error)")
}

/// Bytes of a serialized [`MissionState`] (see [`MissionModel::serialize`]).
const SIZE: usize = 4 + 8 * N_PARAMS + 8 + 1 + 8 + 8 + 8 + 8 + 8 + 1 + 4 + MAX_TEXT;

impl Model for MissionModel {
    const GUID: &'static str = GUID;
    const CAPABILITIES: Capabilities = CAPABILITIES;
    const SERIALIZED_SIZE: usize = SIZE;
    const SERIAL_VERSION: u32 = 1;
    type State = MissionState;
    const MODEL_EXCHANGE: bool = false;
    const NX: usize = 0;
    const NZ: usize = 0;
    const TIME_VALUE_REFERENCE: Option<u32> = Some(vr::TIME);

    fn new() -> Self {
        Self {
            state: MissionState::start(),
            trajectory: None,
        }
    }

    fn access(vr: u32) -> Option<Access> {
        variables::variable(vr).map(|v| v.access())
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        check::experiment(start, stop)?;
        self.state.start_time = start;
        self.state.stop_time = stop;
        self.state.time = start;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        Ok(())
    }

    /// Builds the trajectory; a mission the core refuses (a turn too
    /// sharp, waypoints too close) is refused here, naming the waypoint.
    fn exit_initialization_mode(&mut self) -> Result<Warnings, FmuError> {
        let trajectory = self
            .state
            .trajectory()
            .map_err(|e| FmuError::failed(e.message))?;
        self.trajectory = Some(trajectory);
        self.state.initialized = true;
        Ok(Warnings::new())
    }

    fn terminate(&mut self) -> Result<(), FmuError> {
        Ok(())
    }

    fn get(&mut self, vr: u32) -> Result<Value, FmuError> {
        match vr {
            vr::SCENARIO => Ok(Value::Integer(self.state.scenario)),
            v if (vr::PARAMS..vr::REFERENCE).contains(&v) => {
                Ok(Value::Real(self.state.params[(v - vr::PARAMS) as usize]))
            }
            _ => self.output(vr),
        }
    }

    /// Every parameter is fixed: the layer lets them change only before
    /// initialization ends. Each value is checked on its own; how they fit
    /// together at `fmi2ExitInitializationMode`.
    fn set(&mut self, _state: ModelState, changes: &[(u32, Value)]) -> Result<(), FmuError> {
        let mut next = self.state.clone();
        for &(v, value) in changes {
            check_value(v, value)?;
            match (v, value) {
                (vr::SCENARIO, Value::Integer(k)) => next.scenario = k,
                (v, Value::Real(x)) => next.params[(v - vr::PARAMS) as usize] = x,
                _ => {
                    return Err(FmuError::fatal(format!(
                        "value reference {v} (internal error)"
                    )))
                }
            }
        }
        self.state = next;
        self.trajectory = None;
        Ok(())
    }

    fn get_string(&mut self, vr: u32) -> Result<String, FmuError> {
        match vr {
            vr::WAYPOINTS => Ok(self.state.text.clone()),
            _ => Err(FmuError::fatal(format!(
                "value reference {vr} is no String (internal error)"
            ))),
        }
    }

    /// The text is checked when set (the core's parser names the character
    /// and the point); the mission at `fmi2ExitInitializationMode`.
    fn set_strings(
        &mut self,
        _state: ModelState,
        changes: &[(u32, String)],
    ) -> Result<(), FmuError> {
        let mut next = self.state.text.clone();
        for (v, t) in changes {
            if *v != vr::WAYPOINTS {
                return Err(FmuError::fatal(format!(
                    "value reference {v} is no String (internal error)"
                )));
            }
            text::parse(t).map_err(FmuError::refused)?;
            next.clone_from(t);
        }
        self.state.text = next;
        self.trajectory = None;
        Ok(())
    }

    /// Moves the clock to `t + h`; the reference there is computed when
    /// read. Nothing can fail once the arguments and a finite end are
    /// accepted.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmuError> {
        check::communication_step(self.state.time, t, h, self.state.stop_time)?;
        let clock = self.state.clock.after(h);
        if !(t + h).is_finite() || !clock.now().is_finite() {
            return Err(FmuError::refused(format!(
                "t + h = {} is not a finite time",
                Num(t + h)
            )));
        }
        self.state.clock = clock;
        self.state.time = t + h;
        Ok(StepOutcome::Completed)
    }

    fn last_successful_time(&self) -> f64 {
        self.state.time
    }

    fn save(&self) -> MissionState {
        self.state.clone()
    }

    fn restore(&mut self, saved: &MissionState) -> Result<(), FmuError> {
        let trajectory = if saved.initialized {
            Some(saved.trajectory()?)
        } else {
            None
        };
        self.state = saved.clone();
        self.trajectory = trajectory;
        Ok(())
    }

    /// Little-endian: i32 scenario, the parameters as f64 in their order,
    /// f64 start time, u8 stop-time flag, f64 stop time (0 if none), f64
    /// time, the clock (f64 offset, u64 steps, f64 h), u8 initialized flag,
    /// u32 length of the waypoints' text in bytes, then [`MAX_TEXT`] bytes:
    /// the text (UTF-8), zero after it.
    fn serialize(saved: &MissionState, out: &mut Vec<u8>) {
        out.extend(saved.scenario.to_le_bytes());
        for x in saved.params {
            out.extend(x.to_le_bytes());
        }
        out.extend(saved.start_time.to_le_bytes());
        out.push(u8::from(saved.stop_time.is_some()));
        out.extend(saved.stop_time.unwrap_or(0.0).to_le_bytes());
        out.extend(saved.time.to_le_bytes());
        out.extend(saved.clock.offset.to_le_bytes());
        out.extend(saved.clock.steps.to_le_bytes());
        out.extend(saved.clock.h.to_le_bytes());
        out.push(u8::from(saved.initialized));
        // At most MAX_TEXT bytes (text::parse refuses more).
        let bytes = &saved.text.as_bytes()[..saved.text.len().min(MAX_TEXT)];
        out.extend((bytes.len() as u32).to_le_bytes());
        out.extend(bytes);
        out.resize(out.len() + MAX_TEXT - bytes.len(), 0);
    }

    /// Reads what [`Model::serialize`] wrote, checking every field as if
    /// it were set through the API, and that the state's values build a
    /// trajectory when initialization had ended.
    fn deserialize(bytes: &[u8], state: ModelState) -> Result<MissionState, String> {
        if bytes.len() != SIZE {
            return Err(format!("{} bytes, expected {SIZE}", bytes.len()));
        }
        let why = |e: FmuError| e.message;
        let mut r = Reader(bytes);
        let scenario = r.i32();
        check_value(vr::SCENARIO, Value::Integer(scenario)).map_err(why)?;
        let mut params = [0.0; N_PARAMS];
        for (i, p) in params.iter_mut().enumerate() {
            *p = r.f64();
            check_value(vr::PARAMS + i as u32, Value::Real(*p)).map_err(why)?;
        }
        let start_time = r.f64();
        let has_stop = r.flag("stop time")?;
        let stop = r.f64();
        let stop_time = has_stop.then_some(stop);
        let time = r.f64();
        let clock = Clock {
            offset: r.f64(),
            steps: r.u64(),
            h: r.f64(),
        };
        let initialized = r.flag("initialized")?;
        let len = r.u32() as usize;
        if len > MAX_TEXT {
            return Err(format!("waypoints text of {len} bytes, at most {MAX_TEXT}"));
        }
        let text = std::str::from_utf8(&r.0[..len])
            .map_err(|e| format!("waypoints text is not UTF-8: {e}"))?
            .to_owned();
        text::parse(&text)?;
        let times = [
            start_time,
            time,
            clock.offset,
            clock.h,
            stop_time.unwrap_or(0.0),
        ];
        if times.iter().any(|t| !t.is_finite()) || time < start_time || clock.now() < 0.0 {
            return Err(format!(
                "the times (start {}, now {}, clock {}) are not finite or out of order",
                Num(start_time),
                Num(time),
                Num(clock.now())
            ));
        }
        let before = matches!(
            state,
            ModelState::Instantiated | ModelState::InitializationMode
        );
        if (state.running() && !initialized) || (before && initialized) {
            return Err(format!(
                "initialized = {initialized} in machine state {state:?}"
            ));
        }
        let saved = MissionState {
            scenario,
            params,
            text,
            start_time,
            stop_time,
            time,
            clock,
            initialized,
        };
        if initialized {
            saved.trajectory().map_err(why)?;
        }
        Ok(saved)
    }

    fn set_time(&mut self, _t: f64) -> Result<(), FmuError> {
        Err(no_model_exchange())
    }

    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), FmuError> {
        Err(no_model_exchange())
    }

    fn continuous_states(&mut self, _x: &mut [f64]) -> Result<(), FmuError> {
        Err(no_model_exchange())
    }

    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), FmuError> {
        Err(no_model_exchange())
    }

    fn nominals(&self, _x: &mut [f64]) {}

    fn event_indicators(&mut self, _z: &mut [f64]) -> Result<(), FmuError> {
        Err(no_model_exchange())
    }

    fn new_discrete_states(&mut self) -> Result<EventInfo, FmuError> {
        Err(no_model_exchange())
    }

    fn completed_integrator_step(&mut self) -> Result<CompletedStep, FmuError> {
        Err(no_model_exchange())
    }
}

#[cfg(test)]
mod tests;
