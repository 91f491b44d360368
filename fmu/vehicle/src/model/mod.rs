//! The AUV model behind the FMI layer: variable values to and from a core
//! [`auv_core::Simulation`], stepping, outputs and saved states. The FMI
//! rules (state machine, access, logging, C types) are the generic
//! layer's, in [`fmi_layer::base`].

pub mod exchange;
pub mod serialize;
pub mod state;
pub mod values;

use auv_core::fmt::Num;
use auv_core::{ControlMode, Outputs, Shape, SimError, Simulation};

use crate::table::states::{NOMINALS, NX};
use crate::table::units::RAD_S_PER_RPM;
use crate::table::variables::{variable, GUID, VARIABLES};
use crate::table::vr::{self, OUTPUT_NAMES};
use fmi_layer::base::{
    capabilities::Capabilities,
    check,
    error::FmuError,
    machine::ModelState,
    model::{CompletedStep, EventInfo, Model, StepOutcome, Warnings},
    variable::{Access, Causality, Value},
};
pub use state::AuvState;
use state::VarSet;
use values::{param_error, Values};

/// Most internal RK4 substeps one `fmi2DoStep` may take. A communication
/// step that needs more is refused, so that every call returns promptly
/// (10⁶ substeps take well under a second here; see the benchmark).
pub const MAX_SUBSTEPS: f64 = 1e6;

/// The capability flags of both interfaces, from which the model
/// description writes its own. `completedIntegratorStepNotNeeded` is false:
/// `fmi2CompletedIntegratorStep` is where model exchange warns that a
/// thruster reached `max_thrust`, as `fmi2DoStep` does.
pub const CAPABILITIES: Capabilities = Capabilities {
    needs_execution_tool: false,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
    completed_integrator_step_not_needed: false,
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    can_run_asynchronuously: false,
};

/// One instance of the AUV model.
pub struct AuvModel {
    values: Values,
    sim: Option<Simulation>,
    /// Communication time, s: `start_time` plus the simulation's own clock,
    /// which starts at 0 with the scenario (the path parameter is
    /// `s = t - start_time`).
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Whether the outputs in `values` belong to the current state; they
    /// are computed when first read.
    outputs_fresh: bool,
    /// Whether a thruster was at its limit at the current communication
    /// point (for the warning when one reaches it).
    saturated: bool,
    /// The variables the host set before initialization ended (for the
    /// warning about values that are not used).
    set_by_host: VarSet,
}

/// Index in the core's `Outputs::to_array` of the Real output `vr`.
const fn output_index(vr: u32) -> usize {
    let mut i = 0;
    while vr::OUTPUTS[i] != vr {
        i += 1;
    }
    i + 1
}

/// The FMU's Real outputs of `sim`, whose outputs are `o`, in the order of
/// [`vr::OUTPUTS`]: the core's, with the thruster speeds in SI (the core
/// gives rpm) and, when no law runs, 0 for the margin and the denominator
/// (the core has NaN; D_r = 0 is no running law's margin, which stops
/// below 0.1).
pub fn real_outputs(sim: &Simulation, o: &Outputs) -> [f64; OUTPUT_NAMES.len()] {
    let mut all = o.to_array();
    for i in [vr::N_P, vr::N_S] {
        all[output_index(i)] *= RAD_S_PER_RPM;
    }
    if sim.scenario().mode == ControlMode::OpenLoop {
        for i in [vr::D_R, vr::DELTA_DEN] {
            all[output_index(i)] = 0.0;
        }
    }
    core::array::from_fn(|i| all[i + 1])
}

/// The reason `fmi2DoStep` gives for a step from `t` by `h` (s) that the
/// simulation refused with `e` (a control error is in scenario time).
pub fn step_not_taken(e: &SimError, t: f64, h: f64) -> String {
    let clock = match e {
        SimError::Control(_) => "scenario time; ",
        _ => "",
    };
    format!(
        "{e} ({clock}the step from t = {} by h = {} was not taken)",
        Num(t),
        Num(h)
    )
}

impl AuvModel {
    /// A simulation of `values` at their start, as the FMU builds it when
    /// initialization ends.
    pub fn simulation(values: &Values) -> Result<Simulation, FmuError> {
        let mut sim = Simulation::new(values.scenario()?).map_err(|e| param_error(&e))?;
        let (tau_u, tau_r) = values.open_loop();
        sim.set_open_loop(tau_u, tau_r)
            .map_err(|e| param_error(&e))?;
        Ok(sim)
    }

    /// Gives the simulation the external reference's inputs as they are,
    /// as the reference and its derivatives at its current time: the
    /// segment that extends them by their quartic Taylor polynomial
    /// (scenario = external; nothing otherwise).
    fn anchor_reference(sim: &mut Simulation, values: &Values) -> Result<(), FmuError> {
        if values.external() {
            sim.set_reference(values.segment(sim.time()))
                .map_err(|e| param_error(&e))?;
        }
        Ok(())
    }

    /// The path parameter (s) at which the external reference's segment
    /// was given; 0 without one.
    fn reference_start(sim: &Simulation) -> f64 {
        match sim.scenario().trajectory.shape {
            Shape::External(seg) => seg.t0,
            _ => 0.0,
        }
    }

    /// At an accepted point (a communication point, or a completed
    /// integrator step in model exchange): the warning when a thruster has
    /// just reached its limit. Only clipped thrust can saturate; otherwise
    /// the outputs wait until they are read.
    /// When the outputs cannot be computed the flag stays as it was.
    fn saturation_warning(&mut self) -> Result<Option<String>, FmuError> {
        let clipped = self
            .sim
            .as_ref()
            .is_some_and(|s| s.scenario().thrusters.saturate);
        let now = if clipped {
            self.refresh_outputs()?;
            self.values.get(vr::SATURATED) == Value::Boolean(true)
        } else {
            false
        };
        let was = std::mem::replace(&mut self.saturated, now);
        Ok((now && !was)
            .then(|| format!("a thruster reached max_thrust at t = {}", Num(self.time))))
    }

    /// Computes the outputs of the current state, if not yet done. In
    /// initialization mode the simulation of the values set so far is built
    /// for it.
    fn refresh_outputs(&mut self) -> Result<(), FmuError> {
        if self.outputs_fresh {
            return Ok(());
        }
        if self.sim.is_none() {
            self.sim = Some(Self::simulation(&self.values)?);
        }
        let Some(sim) = &self.sim else {
            return Err(FmuError::fatal("no simulation (internal error)"));
        };
        // At a state where the law cannot be evaluated (a model exchange
        // solver's trial state beyond the margin) the outputs are
        // discarded; co-simulation, where fmi2GetReal may not discard,
        // refuses them (the FMI layer's rule).
        let o = sim
            .outputs()
            .map_err(|e| FmuError::discard(format!("outputs at t = {}: {e}", Num(self.time))))?;
        // SI at the boundary, and numbers every tool can store.
        let all = real_outputs(sim, &o);
        for (&v, &x) in vr::OUTPUTS.iter().zip(&all) {
            self.values.put_output(v, Value::Real(x));
        }
        self.values
            .put_output(vr::SATURATED, Value::Boolean(o.saturated));
        // At most 63 legs.
        self.values
            .put_output(vr::LEG, Value::Integer(sim.leg() as i32));
        self.outputs_fresh = true;
        Ok(())
    }

    /// Checks the arguments of `fmi2DoStep` against the clock, the stop
    /// time and the substep limit.
    fn check_step(&self, t: f64, h: f64) -> Result<(), FmuError> {
        check::communication_step(self.time, t, h, self.stop_time)?;
        let step = self.values.real(vr::STEP);
        if h / step > MAX_SUBSTEPS {
            return Err(FmuError::refused(format!(
                "communicationStepSize = {} s needs {:.3e} internal steps of {} s; at most {MAX_SUBSTEPS:e} per call",
                Num(h),
                (h / step).ceil(),
                Num(step)
            )));
        }
        Ok(())
    }
}

impl Model for AuvModel {
    const GUID: &'static str = GUID;
    const CAPABILITIES: Capabilities = CAPABILITIES;
    const SERIALIZED_SIZE: usize = serialize::SIZE;
    const SERIAL_VERSION: u32 = serialize::FORMAT;
    type State = AuvState;
    const NX: usize = NX;
    const NZ: usize = 0;
    const TIME_VALUE_REFERENCE: Option<u32> = Some(vr::TIME);

    fn new() -> Self {
        Self {
            values: Values::start(),
            sim: None,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_fresh: false,
            saturated: false,
            set_by_host: VarSet::EMPTY,
        }
    }

    fn access(vr: u32) -> Option<Access> {
        variable(vr).map(|v| v.access())
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        check::experiment(start, stop)?;
        self.time = start;
        self.start_time = start;
        self.stop_time = stop;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.outputs_fresh = false;
        Ok(())
    }

    /// Warns of each value the host set that these values do not use
    /// (see [`Values::unused_because`]), e.g. `x0 = 5 is ignored because
    /// start_on_reference = true`.
    fn exit_initialization_mode(&mut self) -> Result<Warnings, FmuError> {
        let sim = Self::simulation(&self.values).map_err(|e| FmuError::failed(e.message))?;
        self.sim = Some(sim);
        self.outputs_fresh = false;
        let warnings = (0..vr::COUNT as u32)
            .filter(|&v| self.set_by_host.contains(v))
            .filter_map(|v| {
                let why = self.values.unused_because(v)?;
                let name = VARIABLES[v as usize].name;
                let value = self.values.shown(v);
                Some(format!("{name} = {value} is ignored because {why}"))
            })
            .collect();
        Ok(warnings)
    }

    fn terminate(&mut self) -> Result<(), FmuError> {
        Ok(())
    }

    fn get(&mut self, vr: u32) -> Result<Value, FmuError> {
        match VARIABLES[vr as usize].causality {
            Causality::Output => self.refresh_outputs()?,
            Causality::Local => return self.me_local(vr).map(Value::Real),
            _ => {}
        }
        Ok(self.values.get(vr))
    }

    /// Before initialization ends, values are checked one by one and how
    /// they fit together at `fmi2ExitInitializationMode`, so the order of
    /// the set calls does not matter; in step mode the change takes effect
    /// at once, so the whole scenario is checked and inputs and tunable
    /// parameters go to the simulation.
    fn set(&mut self, state: ModelState, changes: &[(u32, Value)]) -> Result<(), FmuError> {
        let mut values = self.values.clone();
        for &(v, x) in changes {
            values.set(v, x)?;
        }
        if state.running() {
            let scenario = values.scenario()?;
            if let Some(sim) = &mut self.sim {
                let (tau_u, tau_r) = values.open_loop();
                sim.set_gains(scenario.gains)
                    .and_then(|()| sim.set_thrusters(scenario.thrusters))
                    .and_then(|()| sim.set_disturbance(scenario.disturbance))
                    .and_then(|()| sim.set_current(scenario.current))
                    .and_then(|()| sim.set_observer(scenario.observer))
                    .and_then(|()| sim.set_open_loop(tau_u, tau_r))
                    .map_err(|e| param_error(&e))?;
                Self::anchor_reference(sim, &values)?;
            }
        } else {
            self.sim = None;
            for &(v, _) in changes {
                self.set_by_host.insert(v);
            }
        }
        self.values = values;
        self.outputs_fresh = false;
        Ok(())
    }

    fn get_string(&mut self, vr: u32) -> Result<String, FmuError> {
        match vr {
            vr::WAYPOINTS => Ok(self.values.text().to_owned()),
            _ => Err(FmuError::fatal(format!(
                "value reference {vr} is no String (internal error)"
            ))),
        }
    }

    /// As [`Model::set`]: `waypoints` is a fixed parameter, so the layer
    /// lets it change only before initialization ends; its text is checked
    /// when set, the mission at `fmi2ExitInitializationMode`.
    fn set_strings(
        &mut self,
        state: ModelState,
        changes: &[(u32, String)],
    ) -> Result<(), FmuError> {
        let mut values = self.values.clone();
        for (v, text) in changes {
            match *v {
                vr::WAYPOINTS => values.set_text(text)?,
                _ => {
                    return Err(FmuError::fatal(format!(
                        "value reference {v} is no String (internal error)"
                    )))
                }
            }
        }
        if state.running() {
            return Err(FmuError::fatal(
                "a String changed after initialization (internal error)",
            ));
        }
        self.sim = None;
        for (v, _) in changes {
            self.set_by_host.insert(*v);
        }
        self.values = values;
        self.outputs_fresh = false;
        Ok(())
    }

    /// Advances from `t` by `h` in equal RK4 substeps of at most `step`.
    /// When the controller stops (a margin is violated) or the state
    /// diverges, the simulation goes back to the communication point `t`,
    /// where the outputs stay readable, the instance enters `Error`, and the
    /// message says why; a smaller step would fail at the same time, so
    /// this is an error, not a discarded step.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmuError> {
        self.check_step(t, h)?;
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| FmuError::fatal("no simulation (internal error)"))?;
        // The inputs at the communication point extend over the step.
        Self::anchor_reference(sim, &self.values)?;
        let before = sim.snapshot();
        self.outputs_fresh = false;
        if let Err(e) = sim.advance(h) {
            sim.restore(&before)
                .map_err(|e| FmuError::fatal(e.to_string()))?;
            return Err(FmuError::failed(step_not_taken(&e, t, h)));
        }
        self.time = t + h;
        // The step was taken: outputs that cannot be computed at its end
        // are a failure (not fmi2DoStep's discard, "step not taken").
        match self
            .saturation_warning()
            .map_err(|e| FmuError::failed(e.message))?
        {
            Some(w) => Ok(StepOutcome::Warning(w)),
            None => Ok(StepOutcome::Completed),
        }
    }

    fn last_successful_time(&self) -> f64 {
        self.time
    }

    fn save(&self) -> AuvState {
        AuvState {
            values: self.values.clone(),
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            sim: self.sim.as_ref().map(|s| s.snapshot()),
            reference_start: self.sim.as_ref().map_or(0.0, Self::reference_start),
            saturated: self.saturated,
            set_by_host: self.set_by_host,
        }
    }

    fn restore(&mut self, s: &AuvState) -> Result<(), FmuError> {
        let sim = match &s.sim {
            Some(snap) => {
                let mut sim = Self::simulation(&s.values)?;
                sim.restore(snap).map_err(|e| param_error(&e))?;
                if s.values.external() {
                    sim.set_reference(s.values.segment(s.reference_start))
                        .map_err(|e| param_error(&e))?;
                }
                Some(sim)
            }
            None => None,
        };
        self.values = s.values.clone();
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.sim = sim;
        self.saturated = s.saturated;
        self.set_by_host = s.set_by_host;
        self.outputs_fresh = false;
        Ok(())
    }

    fn serialize(saved: &AuvState, out: &mut Vec<u8>) {
        serialize::write(saved, out);
    }

    fn deserialize(bytes: &[u8], state: ModelState) -> Result<AuvState, String> {
        serialize::read(bytes, state)
    }

    fn set_time(&mut self, t: f64) -> Result<(), FmuError> {
        self.me_set_time(t)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmuError> {
        self.me_set_states(x)
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), FmuError> {
        self.me_states(x)
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), FmuError> {
        self.me_derivatives(dx)
    }

    fn nominals(&self, x: &mut [f64]) {
        x.copy_from_slice(&NOMINALS);
    }

    fn event_indicators(&mut self, _z: &mut [f64]) -> Result<(), FmuError> {
        Ok(())
    }

    fn new_discrete_states(&mut self) -> Result<EventInfo, FmuError> {
        Ok(self.me_event_info())
    }

    fn completed_integrator_step(&mut self) -> Result<CompletedStep, FmuError> {
        self.me_completed_step()
    }
}

#[cfg(test)]
mod tests;
