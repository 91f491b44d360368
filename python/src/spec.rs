//! A study's specs, read from Python: names of the FMU's variables (and
//! the plant-only coefficients) mapped to one value or to one per run,
//! checked as the FMU checks them, into the scenario of every run.

use auv_core::{Scenario, Simulation, VehicleParams};
use auv_fmu::model::values::Values;
use auv_fmu::model::AuvModel;
use auv_fmu::table::variables::VARIABLES;
use auv_fmu::table::vr;
use fmi_layer::base::error::FmuError;
use fmi_layer::base::table::{Kind, Var};
use fmi_layer::base::variable::{Causality, Value};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};

/// One value of a spec as Python gave it.
#[derive(Clone, Debug)]
pub enum Given {
    /// A number (a Real, or a selector by its number, or a Boolean 0/1).
    Number(f64),
    /// A Boolean.
    Bool(bool),
    /// A text: a selector's item by name, or the waypoints.
    Text(String),
}

/// What a spec's name sets.
#[derive(Clone, Copy, Debug)]
enum Target {
    /// An FMU variable (a parameter or an input).
    Var(&'static Var),
    /// A part of a sine on the disturbance input of `axis` (0 surge, 1
    /// sway, 2 yaw): 0 its amplitude, 1 its period, 2 its phase.
    Wave { axis: usize, part: usize },
}

/// The names of the disturbance's sine parts, by axis and part.
pub const WAVE_NAMES: [[&str; 3]; 3] = [
    ["tau_dis_u_amp", "tau_dis_u_period", "tau_dis_u_phase"],
    ["tau_dis_v_amp", "tau_dis_v_period", "tau_dis_v_phase"],
    ["tau_dis_r_amp", "tau_dis_r_period", "tau_dis_r_phase"],
];

/// A spec's name, what it sets, and its value for one run or for each.
#[derive(Debug)]
struct Column {
    name: &'static str,
    target: Target,
    values: Vec<Given>,
    per_run: bool,
}

/// One run of a study, checked.
#[derive(Clone, Debug)]
pub struct Run {
    /// The FMU's values of the run.
    pub values: Values,
    /// A sine on each disturbance input, `[amplitude (N or N m), period
    /// (s), phase (rad)]`: the input is `tau_dis_* + amplitude sin(2 pi t
    /// / period + phase)` at each communication point `t`, held over the
    /// step; amplitude 0: constant.
    pub wave: [[f64; 3]; 3],
}

impl Run {
    /// Whether a disturbance input varies over the run.
    pub fn varies(&self) -> bool {
        self.wave.iter().any(|w| w[0] != 0.0)
    }
}

/// Every run of a study, checked.
pub struct Runs {
    /// The runs.
    pub runs: Vec<Run>,
}

fn value_error(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

/// What `name` sets, with its name, if a spec may set it: a parameter or
/// an input of the FMU, or a part of a disturbance sine.
fn target(name: &str) -> Option<(&'static str, Target)> {
    for (axis, parts) in WAVE_NAMES.iter().enumerate() {
        if let Some(part) = parts.iter().position(|&n| n == name) {
            return Some((parts[part], Target::Wave { axis, part }));
        }
    }
    VARIABLES
        .iter()
        .find(|v| v.name == name && matches!(v.causality, Causality::Parameter | Causality::Input))
        .map(|v| (v.name, Target::Var(v)))
}

/// A Python scalar as a [`Given`].
fn given(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Given> {
    if v.is_instance_of::<PyBool>() {
        return Ok(Given::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Given::Text(v.extract()?));
    }
    match v.extract::<f64>() {
        Ok(x) => Ok(Given::Number(x)),
        Err(_) => Err(value_error(format!(
            "{name}: expected a number, a bool, a str or a 1-D sequence of them, got {}",
            v.get_type().name()?
        ))),
    }
}

/// The column of spec `name` = `v`: a scalar for every run, or a 1-D
/// sequence (list, tuple, numpy array) with one value per run.
fn column(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Column> {
    let (name, target) = target(name).ok_or_else(|| {
        value_error(format!(
            "{name}: no such parameter or input (auvtrack.variables() lists them)"
        ))
    })?;
    let scalar = v.is_instance_of::<PyString>() || v.extract::<f64>().is_ok();
    let (values, per_run) = if scalar {
        (vec![given(name, v)?], false)
    } else {
        let items: Vec<Bound<'_, PyAny>> = v
            .try_iter()
            .map_err(|_| value_error(format!("{name}: expected a scalar or a 1-D sequence")))?
            .collect::<PyResult<_>>()?;
        let values = items
            .iter()
            .map(|x| given(name, x))
            .collect::<PyResult<Vec<_>>>()?;
        (values, true)
    };
    Ok(Column {
        name,
        target,
        values,
        per_run,
    })
}

/// The FMU value of `given` for `var`: a selector also by its item's name.
fn fmu_value(var: &Var, given: &Given) -> Result<Value, String> {
    match (var.kind, given) {
        (Kind::Real, Given::Number(x)) => Ok(Value::Real(*x)),
        (Kind::Boolean, Given::Bool(b)) => Ok(Value::Boolean(*b)),
        (Kind::Boolean, Given::Number(x)) if *x == 0.0 || *x == 1.0 => {
            Ok(Value::Boolean(*x == 1.0))
        }
        (Kind::Choice(_), Given::Number(x)) if x.fract() == 0.0 && x.abs() < 1e9 => {
            Ok(Value::Integer(*x as i32))
        }
        (Kind::Choice(c), Given::Text(t)) => c
            .items
            .iter()
            .find(|(n, _, _)| n == t)
            .map(|&(_, k, _)| Value::Integer(k))
            .ok_or_else(|| {
                let names: Vec<&str> = c.items.iter().map(|(n, _, _)| *n).collect();
                format!("{} = {t:?}: expected one of {}", var.name, names.join(", "))
            }),
        (_, g) => Err(format!(
            "{} = {g:?}: not a value of this variable's type",
            var.name
        )),
    }
}

impl Runs {
    /// The runs of `specs`, every one checked (the FMU's checks of each
    /// value, the core's of the scenario they make); the first refusal
    /// names the variable and the run. Nothing is run. A plant
    /// coefficient `plant_<name>` given without `plant_own` gives the
    /// plant coefficients of its own: `plant_own` is set, and those not
    /// given take the law's values of the run.
    pub fn from_specs(specs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut columns = Vec::new();
        if let Some(specs) = specs {
            for (k, v) in specs.iter() {
                let name: String = k
                    .extract()
                    .map_err(|_| value_error("spec names must be str"))?;
                columns.push(column(&name, &v)?);
            }
        }
        let count = run_count(&columns)?;
        let plant = vr::PLANT..vr::PLANT + VehicleParams::FIELDS.len() as u32;
        let given = |v: u32| {
            columns
                .iter()
                .any(|c| matches!(c.target, Target::Var(var) if var.vr == v))
        };
        let own_plant = plant.clone().any(given) && !given(vr::PLANT_OWN);
        let mut runs = Vec::with_capacity(count);
        for i in 0..count {
            let refused = |msg: String| value_error(format!("run {i}: {msg}"));
            let (mut values, wave) = run_values(&columns, i).map_err(&refused)?;
            if own_plant {
                values
                    .set(vr::PLANT_OWN, Value::Boolean(true))
                    .map_err(|e| refused(e.message))?;
                for (k, p) in plant.clone().enumerate() {
                    if !given(p) {
                        let law = values.get(vr::VEHICLE + k as u32);
                        values.set(p, law).map_err(|e| refused(e.message))?;
                    }
                }
            }
            check_waves(&wave).map_err(&refused)?;
            scenario_of(&values).map_err(|e| refused(e.message))?;
            runs.push(Run { values, wave });
        }
        Ok(Self { runs })
    }
}

/// The number of runs: the common length of the per-run columns (1 if
/// there is none); a refusal names two columns of different lengths.
fn run_count(columns: &[Column]) -> PyResult<usize> {
    let mut n: Option<(usize, &str)> = None;
    for c in columns.iter().filter(|c| c.per_run) {
        match n {
            None => n = Some((c.values.len(), c.name)),
            Some((len, first)) if len != c.values.len() => {
                return Err(value_error(format!(
                "{} has {} values but {first} has {len}: every per-run spec needs the same length",
                c.name,
                c.values.len()
            )))
            }
            _ => {}
        }
    }
    let count = n.map_or(1, |(len, _)| len);
    if count == 0 {
        return Err(value_error("the per-run specs are empty: no run to make"));
    }
    Ok(count)
}

/// Run `i`'s values and disturbance sines from the columns, each value
/// checked as the FMU checks it; the refusal's text without the run.
fn run_values(columns: &[Column], i: usize) -> Result<(Values, [[f64; 3]; 3]), String> {
    let mut values = Values::start();
    let mut wave = [[0.0, f64::NAN, 0.0]; 3];
    for c in columns {
        let g = &c.values[if c.per_run { i } else { 0 }];
        let var = match c.target {
            Target::Var(var) => var,
            Target::Wave { axis, part } => {
                wave[axis][part] = match g {
                    Given::Number(x) if x.is_finite() => *x,
                    g => return Err(format!("{} = {g:?}: must be a finite number", c.name)),
                };
                continue;
            }
        };
        match (var.kind, g) {
            (Kind::Text(_), Given::Text(t)) => values.set_text(t).map_err(|e| e.message)?,
            (Kind::Text(_), g) => return Err(format!("{} = {g:?}: expected a str", var.name)),
            _ => {
                let v = fmu_value(var, g)?;
                values.set(var.vr, v).map_err(|e| e.message)?
            }
        }
    }
    Ok((values, wave))
}

/// Refuses a disturbance sine with an amplitude but no period > 0.
fn check_waves(wave: &[[f64; 3]; 3]) -> Result<(), String> {
    for (axis, w) in wave.iter().enumerate() {
        let [amp, period, _] = *w;
        if amp != 0.0 && (period.is_nan() || period <= 0.0) {
            return Err(format!(
                "{} = {period}: a disturbance sine of amplitude {amp} needs a period > 0 s",
                WAVE_NAMES[axis][1]
            ));
        }
    }
    Ok(())
}

/// Refuses a run of `scenario = external`, whose reference comes as
/// inputs over time, which a spec cannot give.
fn refuse_external(values: &Values) -> Result<(), FmuError> {
    if values.external() {
        return Err(FmuError::refused(
            "scenario = external takes its reference as inputs over time; \
             run it through the FMU",
        ));
    }
    Ok(())
}

/// The checked scenario of a run.
pub fn scenario_of(values: &Values) -> Result<Scenario, FmuError> {
    refuse_external(values)?;
    values.scenario()
}

/// The simulation of a run at its start, as the FMU builds it.
pub fn simulation(values: &Values) -> Result<Simulation, FmuError> {
    refuse_external(values)?;
    AuvModel::simulation(values)
}
