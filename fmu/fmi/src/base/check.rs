//! The refusals that any model words the same way: of a value set through
//! `fmi2Set*`, a Real that is not finite or lies outside its variable's
//! bounds and an Integer selector's value that is not one of its choices;
//! of the times of `fmi2SetupExperiment` and `fmi2DoStep`. Each names the
//! argument or the variable and the value.

use auv_core::fmt::Num;

use super::error::FmuError;

/// The refusal of `x` for the variable `name`, `which` (below its minimum,
/// above its maximum) `bound`. Where `x` would show as the bound's digits,
/// it is shown in full, so that the message never reads `1000 refused:
/// above its maximum 1000`.
fn out_of_bounds(name: &str, x: f64, which: &str, bound: f64) -> FmuError {
    let (value, bound) = (Num(x).to_string(), Num(bound).to_string());
    let value = if value == bound { x.to_string() } else { value };
    FmuError::refused(format!("{name} = {value} refused: {which} {bound}"))
}

/// Refuses a Real `x` of the variable `name` that is not finite or lies
/// below `min` or above `max` (those given): `"radius = -1 refused: below
/// its minimum 0"`.
pub fn real(name: &str, x: f64, min: Option<f64>, max: Option<f64>) -> Result<(), FmuError> {
    if !x.is_finite() {
        return Err(FmuError::refused(format!(
            "{name} = {} refused: must be a finite number",
            Num(x)
        )));
    }
    if let Some(m) = min.filter(|&m| x < m) {
        return Err(out_of_bounds(name, x, "below its minimum", m));
    }
    if let Some(m) = max.filter(|&m| x > m) {
        return Err(out_of_bounds(name, x, "above its maximum", m));
    }
    Ok(())
}

/// The refusal of `k` for the selector `name`, whose values are `1..=max`
/// listed as `listing` (`1 circle, 2 sinusoid, ...`).
pub fn choice_refused(name: &str, k: i32, max: i32, listing: &str) -> FmuError {
    FmuError::refused(format!(
        "{name} = {k} refused: not one of 1..{max} ({listing})"
    ))
}

/// Refuses the arguments of `fmi2SetupExperiment`: a `startTime` that is
/// not finite, a `stopTime` (if defined) that is not finite or before it.
pub fn experiment(start: f64, stop: Option<f64>) -> Result<(), FmuError> {
    if !start.is_finite() {
        return Err(FmuError::refused(format!(
            "startTime = {} is not finite",
            Num(start)
        )));
    }
    match stop {
        Some(stop) if !(stop.is_finite() && stop >= start) => Err(FmuError::refused(format!(
            "stopTime = {} must be finite and not before startTime = {}",
            Num(stop),
            Num(start)
        ))),
        _ => Ok(()),
    }
}

/// Refuses the arguments of `fmi2DoStep(t, h)` of an FMU at time `now` (s)
/// with the stop time `stop`: `t` not `now` (to within 1e-9 relative), `h`
/// not positive and finite, `t + h` past the stop time.
pub fn communication_step(now: f64, t: f64, h: f64, stop: Option<f64>) -> Result<(), FmuError> {
    if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
        return Err(FmuError::refused(format!(
            "currentCommunicationPoint = {} does not match the FMU's time {}",
            Num(t),
            Num(now)
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(FmuError::refused(format!(
            "communicationStepSize = {} must be positive and finite",
            Num(h)
        )));
    }
    match stop {
        Some(stop) if t + h > stop + 1e-9 * stop.abs().max(1.0) => Err(FmuError::refused(format!(
            "t + h = {} passes the stop time {}",
            Num(t + h),
            Num(stop)
        ))),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_refusal_names_the_variable_and_the_value() {
        let why = |r: Result<(), FmuError>| r.unwrap_err().message;
        assert_eq!(
            why(real("radius", -1.0, Some(0.0), None)),
            "radius = -1 refused: below its minimum 0"
        );
        assert_eq!(
            why(real("rate", f64::NAN, None, None)),
            "rate = NaN refused: must be a finite number"
        );
        let e = why(real("r", 1000.0000000001, None, Some(1000.0)));
        assert!(
            e.starts_with("r = 1000.0000000001 refused: above its maximum 1000"),
            "{e}"
        );
        assert!(real("r", 5.0, Some(0.0), Some(10.0)).is_ok());
        assert_eq!(
            choice_refused("scenario", 9, 8, "1 a, 2 b").message,
            "scenario = 9 refused: not one of 1..8 (1 a, 2 b)"
        );
    }

    #[test]
    fn times_of_the_experiment_and_the_step() {
        let why = |r: Result<(), FmuError>| r.unwrap_err().message;
        assert!(experiment(0.0, None).is_ok() && experiment(1.0, Some(1.0)).is_ok());
        assert_eq!(
            why(experiment(f64::NAN, None)),
            "startTime = NaN is not finite"
        );
        assert_eq!(
            why(experiment(2.0, Some(1.0))),
            "stopTime = 1 must be finite and not before startTime = 2"
        );
        assert!(communication_step(1.0, 1.0 + 1e-12, 0.5, Some(1.5)).is_ok());
        assert_eq!(
            why(communication_step(1.0, 0.5, 0.5, None)),
            "currentCommunicationPoint = 0.5 does not match the FMU's time 1"
        );
        assert_eq!(
            why(communication_step(1.0, 1.0, 0.0, None)),
            "communicationStepSize = 0 must be positive and finite"
        );
        assert_eq!(
            why(communication_step(1.0, 1.0, 1.0, Some(1.5))),
            "t + h = 2 passes the stop time 1.5"
        );
    }
}
