//! The refusals of a value set through `fmi2Set*` that any model words the
//! same way: a Real that is not finite or lies outside its variable's
//! bounds, and an Integer selector's value that is not one of its choices.
//! Each names the variable and the value.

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
}
