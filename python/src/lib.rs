//! `auvtrack`: the JUBILEE AUV's tracking simulation from Python, on the
//! same core and with the same vocabulary as the FMU (`AuvTracking.fmu`):
//! one run with its outputs (`simulate`), or a batch of runs spread over
//! all cores with their metrics computed as they go (`run_batch`).
//! docs/python.md is the guide.

#![forbid(unsafe_code)]

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use auv_core::sim::{run_metrics, RunMetrics, Sampling, StopReason};
use auv_core::{SimError, Simulation};
use auv_fmu::model::{real_outputs, step_not_taken};
use auv_fmu::table::variables::VARIABLES;
use auv_fmu::table::vr;
use fmi_layer::base::table::Kind;
use fmi_layer::base::variable::{Causality, Value};
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

mod spec;
use spec::{Run, Runs};

/// Sets the disturbance inputs of `run` at time `t` (s) on `sim`: the
/// constant `tau_dis_*` plus its sine, `mean + amp sin(2 pi / period t +
/// phase)`, evaluated as a Python host evaluates it (`math.sin` is the
/// platform's `sin`, as `f64::sin`), held over the step. Nothing for a
/// run without a sine.
fn drive_disturbance(
    sim: &mut Simulation,
    run: &Run,
    mean: [f64; 3],
    t: f64,
) -> Result<(), SimError> {
    if !run.varies() {
        return Ok(());
    }
    let d: [f64; 3] = core::array::from_fn(|j| {
        let [amp, period, phase] = run.wave[j];
        if amp == 0.0 {
            mean[j]
        } else {
            let w = 2.0 * std::f64::consts::PI / period;
            mean[j] + amp * (w * t + phase).sin()
        }
    });
    sim.set_disturbance(d).map_err(SimError::from)
}

/// The FMU's outputs, by name, in the order of its variable table: the
/// core's outputs (the thruster speeds in rad/s, as the FMU gives them),
/// `saturated` and `leg`.
fn output_names() -> Vec<&'static str> {
    let mut names: Vec<&str> = vr::OUTPUTS
        .iter()
        .map(|&v| VARIABLES[v as usize].name)
        .collect();
    names.push(VARIABLES[vr::SATURATED as usize].name);
    names.push(VARIABLES[vr::LEG as usize].name);
    names
}

/// The outputs of `sim` now, in the order of [`output_names`], as the FMU
/// reports them.
fn outputs_row(sim: &Simulation) -> Result<Vec<f64>, String> {
    let o = sim.outputs().map_err(|e| e.to_string())?;
    let mut row = real_outputs(sim, &o).to_vec();
    row.push(if o.saturated { 1.0 } else { 0.0 });
    row.push(sim.leg() as f64);
    Ok(row)
}

/// simulate(stop_time=500.0, output_interval=0.1, **start_values)
/// --
///
/// One run of the vehicle, as the FMU's co-simulation runs it with a
/// communication step of `output_interval` (s) to `stop_time` (s): the
/// same scenario from the same start values (names and units of the
/// FMU's variables, selectors also by name: `scenario="survey"`,
/// `controller="compensated"`; plant-only coefficients `plant_X_u`, ...),
/// the same steps, bit for bit.
///
/// Returns a dict of 1-D numpy float64 arrays: `"time"` (s) and every
/// output of the FMU by its name (`x`, `y`, `pos_error`, `n_p` in rad/s,
/// `saturated` 0/1, `leg`, ...). A run that stops (a controller margin,
/// a value that is not finite) raises RuntimeError with the FMU's message
/// and the time; a refused value raises ValueError naming it.
#[pyfunction]
#[pyo3(signature = (stop_time=500.0, output_interval=0.1, **start_values))]
fn simulate<'py>(
    py: Python<'py>,
    stop_time: f64,
    output_interval: f64,
    start_values: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    if !(output_interval.is_finite() && output_interval > 0.0) {
        return Err(PyValueError::new_err(format!(
            "output_interval = {output_interval}: must be a positive number of seconds"
        )));
    }
    if !(stop_time.is_finite() && stop_time >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "stop_time = {stop_time}: must be a number of seconds >= 0"
        )));
    }
    let mut runs = Runs::from_specs(start_values)?.runs;
    if runs.len() != 1 {
        return Err(PyValueError::new_err(
            "simulate takes one value per start value; run_batch takes sequences",
        ));
    }
    let run = runs.pop().expect("one run");
    let names = output_names();
    let (time, rows) = py
        .detach(|| -> Result<(Vec<f64>, Vec<Vec<f64>>), String> {
            let mut sim = spec::simulation(&run.values).map_err(|e| e.message)?;
            let mean = sim.scenario().disturbance;
            let n = (stop_time / output_interval).round() as u64;
            let mut time = vec![0.0];
            let mut rows = vec![outputs_row(&sim)?];
            for k in 1..=n {
                let t = (k - 1) as f64 * output_interval;
                drive_disturbance(&mut sim, &run, mean, t).map_err(|e| e.to_string())?;
                sim.advance(output_interval)
                    .map_err(|e| step_not_taken(&e, t, output_interval))?;
                time.push(k as f64 * output_interval);
                rows.push(outputs_row(&sim)?);
            }
            Ok((time, rows))
        })
        .map_err(PyRuntimeError::new_err)?;
    let out = PyDict::new(py);
    out.set_item("time", time.into_pyarray(py))?;
    for (j, name) in names.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[j]).collect();
        out.set_item(*name, col.into_pyarray(py))?;
    }
    Ok(out)
}

/// run_batch(specs, stop_time=500.0, steady_window=(300.0, 500.0), threads=None, progress=None)
/// --
///
/// Runs a batch of closed-loop runs on `threads` cores (default all) and
/// returns their metrics, computed at every internal step as the runs go
/// (no trajectory is kept).
///
/// `specs` maps the FMU's parameter and input names (and the plant-only
/// coefficients `plant_<name>`, which default to the law's model of the
/// run) to a scalar for every run or to a 1-D sequence (list, tuple,
/// numpy array) of one value per run, all of one length N; selectors by
/// name or number, `waypoints` as a str or a list of str. Every run is
/// checked before any runs: a bad name, value, length or mission raises
/// ValueError naming the variable and the run index.
///
/// Besides the FMU's names, `tau_dis_u_amp`, `tau_dis_u_period`,
/// `tau_dis_u_phase` (and `_v_`, `_r_`) put a sine on a disturbance
/// input: `tau_dis_u + amp sin(2 pi t / period + phase)` (N or N m, s,
/// rad) at each communication point `t`, held over the step, as a host
/// sets the FMU's inputs. `output_interval` (s, default the internal
/// step) is that communication step: each run advances by it as the
/// FMU's `fmi2DoStep` does, and the metrics are taken at each point.
///
/// Returns a dict of numpy arrays of length N:
/// `completed` (bool), `stop_time` (s, NaN if completed), `stop_reason`
/// (str: `completed`, `margin` or `error`), `steady_pos_error_max` (m,
/// over `steady_window`, s), `steady_heading_error_max` (deg),
/// `peak_pos_error` (m), `peak_thrust` (N, either thruster),
/// `peak_shaft_speed` (rpm, either thruster; `peak_n_p`, `peak_n_s` each),
/// `time_over_rating` (s above the 28.44 N
/// rating), `min_D_r` (the margin of eq. 20), `final_leg` (int),
/// `steady_thrust_max` (N), `enter_time` (s from which the position error
/// stays within Table I's 0.5 m; NaN if outside at the end),
/// `steady_current_estimate_error_max` (m/s, the compensated law's
/// |c_hat - c|; NaN otherwise); and `message`, a list of str ("" for a
/// completed run).
///
/// The GIL is released while the batch runs; Ctrl-C stops it within a
/// tenth of a second (KeyboardInterrupt). `progress`, if given, is called
/// as `progress(done, total)` about every quarter second.
#[pyfunction]
#[pyo3(signature = (specs, stop_time=500.0, steady_window=(300.0, 500.0), threads=None, progress=None, output_interval=None))]
fn run_batch<'py>(
    py: Python<'py>,
    specs: &Bound<'py, PyDict>,
    stop_time: f64,
    steady_window: (f64, f64),
    threads: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
    output_interval: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    check_batch_args(stop_time, threads, output_interval)?;
    let sampling = Sampling {
        stop_time,
        steady: steady_window,
        interval: output_interval.unwrap_or(0.0),
    };
    let runs = Runs::from_specs(Some(specs))?.runs;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    let batch = Batch {
        runs: &runs,
        sampling,
        output_interval,
        cancel: AtomicBool::new(false),
        done: AtomicUsize::new(0),
        finished: AtomicBool::new(false),
    };
    let results = std::thread::scope(|s| -> PyResult<Vec<Option<(RunMetrics, String)>>> {
        let worker = s.spawn(|| {
            let out = pool.install(|| batch.run_all());
            batch.finished.store(true, Ordering::Release);
            out
        });
        if let Err(e) = batch.watch(py, progress.as_ref()) {
            batch.cancel.store(true, Ordering::Relaxed);
            let _ = py.detach(|| worker.join());
            return Err(e);
        }
        py.detach(|| worker.join())
            .map_err(|_| PyRuntimeError::new_err("a run panicked (internal error)"))
    })?;
    let results: Vec<(RunMetrics, String)> = results
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.ok_or_else(|| PyRuntimeError::new_err(format!("run {i} was not run"))))
        .collect::<PyResult<_>>()?;
    metrics_dict(py, &results)
}

/// `run_batch`'s own arguments, checked before any run.
fn check_batch_args(
    stop_time: f64,
    threads: Option<usize>,
    output_interval: Option<f64>,
) -> PyResult<()> {
    if let Some(h) = output_interval {
        if !(h.is_finite() && h > 0.0) {
            return Err(PyValueError::new_err(format!(
                "output_interval = {h}: must be a positive number of seconds"
            )));
        }
    }
    if !(stop_time.is_finite() && stop_time >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "stop_time = {stop_time}: must be a number of seconds >= 0"
        )));
    }
    if threads == Some(0) {
        return Err(PyValueError::new_err("threads = 0: must be at least 1"));
    }
    Ok(())
}

/// A batch in flight: its runs, how they are sampled, and the flags the
/// workers and the watching thread share.
struct Batch<'a> {
    runs: &'a [spec::Run],
    sampling: Sampling,
    output_interval: Option<f64>,
    /// Set to stop every run at its next communication point.
    cancel: AtomicBool,
    /// Runs finished.
    done: AtomicUsize,
    /// Set when every run has finished.
    finished: AtomicBool,
}

impl Batch<'_> {
    /// Every run on the current rayon pool, in order; `None` for a run
    /// not started (cancelled) or refused.
    fn run_all(&self) -> Vec<Option<(RunMetrics, String)>> {
        use rayon::prelude::*;
        self.runs.par_iter().map(|run| self.run_one(run)).collect()
    }

    /// One run's metrics and its message ("" if completed).
    fn run_one(&self, run: &spec::Run) -> Option<(RunMetrics, String)> {
        if self.cancel.load(Ordering::Relaxed) {
            return None;
        }
        let mut sim = spec::simulation(&run.values).ok()?;
        let mean = sim.scenario().disturbance;
        let m = run_metrics(&mut sim, &self.sampling, |sim, t| {
            drive_disturbance(sim, run, mean, t)?;
            Ok(!self.cancel.load(Ordering::Relaxed))
        });
        self.done.fetch_add(1, Ordering::Relaxed);
        let h = self.output_interval.unwrap_or(sim.scenario().step);
        let msg = m
            .error
            .map_or(String::new(), |e| step_not_taken(&e, m.stop_time, h));
        Some((m, msg))
    }

    /// Waits for the workers with the GIL released, waking every 0.1 s for
    /// Ctrl-C and every 0.25 s (and at the end) for `progress(done,
    /// total)`; an error of either is returned.
    fn watch(&self, py: Python<'_>, progress: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let total = self.runs.len();
        let mut last = Instant::now();
        loop {
            let over = py.detach(|| {
                let t0 = Instant::now();
                while !self.finished.load(Ordering::Acquire)
                    && t0.elapsed() < Duration::from_millis(100)
                {
                    std::thread::sleep(Duration::from_millis(2));
                }
                self.finished.load(Ordering::Acquire)
            });
            py.check_signals()?;
            if let Some(p) = progress {
                if over || last.elapsed() >= Duration::from_millis(250) {
                    last = Instant::now();
                    p.call1((self.done.load(Ordering::Relaxed), total))?;
                }
            }
            if over {
                return Ok(());
            }
        }
    }
}

/// The metrics of `results` as the dict of `run_batch`.
fn metrics_dict<'py>(
    py: Python<'py>,
    results: &[(RunMetrics, String)],
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let f = |g: fn(&RunMetrics) -> f64| -> Bound<'py, PyArray1<f64>> {
        results
            .iter()
            .map(|(m, _)| g(m))
            .collect::<Vec<_>>()
            .into_pyarray(py)
    };
    let completed: Vec<bool> = results
        .iter()
        .map(|(m, _)| m.stop_reason == StopReason::Completed)
        .collect();
    out.set_item("completed", completed.into_pyarray(py))?;
    out.set_item("stop_time", f(|m| m.stop_time))?;
    let reasons: Vec<&str> = results.iter().map(|(m, _)| m.stop_reason.name()).collect();
    let np = py.import("numpy")?;
    out.set_item("stop_reason", np.call_method1("asarray", (reasons,))?)?;
    out.set_item("steady_pos_error_max", f(|m| m.steady_pos_error_max))?;
    out.set_item(
        "steady_heading_error_max",
        f(|m| m.steady_heading_error_max),
    )?;
    out.set_item("peak_pos_error", f(|m| m.peak_pos_error))?;
    out.set_item("peak_thrust", f(|m| m.peak_thrust))?;
    out.set_item("peak_shaft_speed", f(|m| m.peak_shaft_speed()))?;
    out.set_item("peak_n_p", f(|m| m.peak_n[0]))?;
    out.set_item("peak_n_s", f(|m| m.peak_n[1]))?;
    out.set_item("time_over_rating", f(|m| m.time_over_rating))?;
    out.set_item("steady_thrust_max", f(|m| m.steady_thrust_max))?;
    out.set_item("enter_time", f(|m| m.enter_time))?;
    out.set_item(
        "steady_current_estimate_error_max",
        f(|m| m.steady_current_estimate_error_max),
    )?;
    out.set_item("min_D_r", f(|m| m.min_d_r))?;
    let legs: Vec<i64> = results.iter().map(|(m, _)| m.final_leg as i64).collect();
    out.set_item("final_leg", legs.into_pyarray(py))?;
    let messages: Vec<&str> = results.iter().map(|(_, s)| s.as_str()).collect();
    out.set_item("message", PyList::new(py, messages)?)?;
    Ok(out)
}

/// variables()
/// --
///
/// Every variable a spec may set or an output may give, as a list of
/// dicts: `name`, `causality` (parameter, input, output), `type` (Real,
/// Integer, Boolean, String), `unit` (SI; None for a number), `start`,
/// `min`, `max` (None where the FMU has none), `description` (a
/// selector's with its items: `1 circle, 2 sinusoid, ...`): the FMU's
/// variables, from the core's vocabulary, the plant-only coefficients
/// `plant_own`, `plant_m` .. `plant_N_rr` among them.
#[pyfunction]
fn variables(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for v in VARIABLES.iter() {
        let d = PyDict::new(py);
        d.set_item("name", v.name)?;
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            _ => "output",
        };
        d.set_item("causality", causality)?;
        let ty = match v.kind {
            Kind::Real => "Real",
            Kind::Choice(_) | Kind::Count => "Integer",
            Kind::Boolean => "Boolean",
            Kind::Text(_) => "String",
        };
        d.set_item("type", ty)?;
        d.set_item("unit", v.unit)?;
        match (v.kind, v.start) {
            (Kind::Text(t), _) => d.set_item("start", t)?,
            (_, Some(Value::Real(x))) => d.set_item("start", x)?,
            (_, Some(Value::Integer(k))) => d.set_item("start", k)?,
            (_, Some(Value::Boolean(b))) => d.set_item("start", b)?,
            (_, None) => d.set_item("start", py.None())?,
        }
        d.set_item("min", v.min)?;
        d.set_item("max", v.max)?;
        d.set_item("description", v.full_description().as_ref())?;
        list.append(d)?;
    }
    Ok(list)
}

/// The JUBILEE AUV's tracking simulation: one run (`simulate`), a batch
/// of runs on all cores (`run_batch`), the variables (`variables`).
#[pymodule]
fn auvtrack(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(run_batch, m)?)?;
    m.add_function(wrap_pyfunction!(variables, m)?)?;
    Ok(())
}
