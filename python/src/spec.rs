//! A study's specs, read from Python: names of the FMU's variables (and
//! the plant-only coefficients) mapped to one value or to one per run,
//! checked as the FMU checks them, into the scenario of every run.

use auv_core::{Scenario, Simulation, VehicleParams};
use auv_fmu::model::values::{param_error, Values};
use auv_fmu::model::variables::{Kind, Var, VARIABLES};
use fmi_layer::fmi2::{Causality, FmuError, Value};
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

/// Where a spec's name leads.
#[derive(Clone, Copy, Debug)]
enum Target {
    /// An FMU variable (a parameter or an input).
    Var(&'static Var),
    /// A plant-only coefficient, by its index in `VehicleParams::FIELDS`.
    Plant(usize),
}

/// A spec's name, its target, and its value for one run or for each.
#[derive(Debug)]
struct Column {
    name: String,
    target: Target,
    values: Vec<Given>,
    per_run: bool,
}

/// Every run of a study, checked: its FMU values and its plant.
pub struct Runs {
    /// The FMU's values of each run, and the plant's coefficients where
    /// the run sets any.
    pub runs: Vec<(Values, Option<VehicleParams>)>,
}

fn value_error(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

/// The variable or plant coefficient called `name`, if a spec may set it.
fn target(name: &str) -> Option<Target> {
    if let Some(i) = VehicleParams::PLANT_NAMES.iter().position(|&n| n == name) {
        return Some(Target::Plant(i));
    }
    VARIABLES
        .iter()
        .find(|v| v.name == name && matches!(v.causality, Causality::Parameter | Causality::Input))
        .map(Target::Var)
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
    let target = target(name).ok_or_else(|| {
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
        name: name.to_owned(),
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
    /// names the variable and the run. Nothing is run.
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
        let mut n: Option<(usize, &str)> = None;
        for c in columns.iter().filter(|c| c.per_run) {
            match n {
                None => n = Some((c.values.len(), &c.name)),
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
        let mut runs = Vec::with_capacity(count);
        for i in 0..count {
            let mut values = Values::start();
            let mut plant: Option<VehicleParams> = None;
            let mut plant_set = Vec::new();
            for c in &columns {
                let g = &c.values[if c.per_run { i } else { 0 }];
                let refused = |msg: String| value_error(format!("run {i}: {msg}"));
                match c.target {
                    Target::Var(var) => match (var.kind, g) {
                        (Kind::Text(_), Given::Text(t)) => {
                            values.set_text(t).map_err(|e| refused(e.message))?
                        }
                        (Kind::Text(_), g) => {
                            return Err(refused(format!("{} = {g:?}: expected a str", var.name)))
                        }
                        _ => {
                            let v = fmu_value(var, g).map_err(&refused)?;
                            values.set(var.vr, v).map_err(|e| refused(e.message))?
                        }
                    },
                    Target::Plant(k) => match g {
                        Given::Number(x) => plant_set.push((k, *x)),
                        g => return Err(refused(format!("{} = {g:?}: expected a number", c.name))),
                    },
                }
            }
            if !plant_set.is_empty() {
                // The plant starts from the law's model of this run.
                let base = values
                    .scenario()
                    .map_err(|e| value_error(format!("run {i}: {}", e.message)))?
                    .vehicle;
                let mut p = base;
                for (k, x) in plant_set {
                    p.set(VehicleParams::FIELDS[k].name, x).expect("a field");
                }
                plant = Some(p);
            }
            let run = (values, plant);
            scenario_of(&run).map_err(|e| value_error(format!("run {i}: {}", e.message)))?;
            runs.push(run);
        }
        Ok(Self { runs })
    }
}

/// The checked scenario of a run.
pub fn scenario_of(run: &(Values, Option<VehicleParams>)) -> Result<Scenario, FmuError> {
    let (values, plant) = run;
    if values.external() {
        return Err(FmuError::refused(
            "scenario = external takes its reference as inputs over time; \
             run it through the FMU",
        ));
    }
    let scenario = Scenario {
        plant: *plant,
        ..values.scenario()?
    };
    scenario.validate().map_err(|e| param_error(&e))?;
    Ok(scenario)
}

/// The simulation of a run at its start, as the FMU builds it.
pub fn simulation(run: &(Values, Option<VehicleParams>)) -> Result<Simulation, FmuError> {
    let mut sim = Simulation::new(scenario_of(run)?).map_err(|e| param_error(&e))?;
    let (tau_u, tau_r) = run.0.open_loop();
    sim.set_open_loop(tau_u, tau_r)
        .map_err(|e| param_error(&e))?;
    Ok(sim)
}
