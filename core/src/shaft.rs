//! Thrusters that take time: each shaft's speed as a state, with a
//! first-order lag towards the commanded speed, a rate limit and the speed
//! limit of the rating.
//!
//! ```text
//! n_c' = clamp(n_c, -n_max, n_max)                                       (S1)
//! n_dot = clamp((n_c' - n) / T_n, -n_rate_max, n_rate_max)               (S2)
//! T = k n |n|  from the actual speed n                                   (S3)
//! ```
//!
//! The law commands shaft speeds through the allocation of
//! [`Thrusters::allocate`]; `T_n = 0` means no lag (the shaft is at its
//! command at once, as the paper has it) and adds no state.

use crate::error::{ParamError, ParamSpec};
use crate::thruster::Thrusters;

/// A shaft's dynamics (S1)-(S2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaftDynamics {
    /// Time constant `T_n` of the lag, s; 0: none (default).
    pub time_constant: f64,
    /// Largest rate of the shaft speed `n_rate_max`, rpm/s (default
    /// infinite: no limit).
    pub rate_max: f64,
}

impl Default for ShaftDynamics {
    fn default() -> Self {
        Self::INSTANT
    }
}

impl ShaftDynamics {
    /// The paper's thrusters: at their command at once.
    pub const INSTANT: Self = Self {
        time_constant: 0.0,
        rate_max: f64::INFINITY,
    };

    /// A setting for JUBILEE's class of thruster, a small AUV's 2.9 kgf
    /// propeller: `T_n = 0.3 s` and full speed (1500 rpm) from rest in no
    /// less than 0.75 s, 2000 rpm/s. Between the Otter's 0.1 s and the
    /// REMUS 100's 1 s (docs/navigation.md).
    pub const JUBILEE_CLASS: Self = Self {
        time_constant: 0.3,
        rate_max: 2000.0,
    };

    /// The parameters: public name, unit and meaning, in the order
    /// `T_n`, `n_rate_max`.
    pub const FIELDS: [ParamSpec; 2] = [
        ParamSpec::new(
            "T_n",
            "s",
            "time constant of the thrusters' shaft-speed lag (0: none)",
        ),
        ParamSpec::new(
            "n_rate_max",
            "rpm/s",
            "largest rate of a thruster's shaft speed",
        ),
    ];

    /// Whether the shafts have dynamics (states) at all.
    pub fn is_lagged(&self) -> bool {
        self.time_constant > 0.0
    }

    /// Checks `T_n` finite and `>= 0` and `n_rate_max > 0` (infinite
    /// allowed: no limit).
    pub fn validate(&self) -> Result<(), ParamError> {
        let [t_n, rate] = Self::FIELDS.map(|f| f.name);
        if !(self.time_constant.is_finite() && self.time_constant >= 0.0) {
            return Err(ParamError::new(
                t_n,
                self.time_constant,
                "must be finite and >= 0",
            ));
        }
        if self.rate_max.is_nan() || self.rate_max <= 0.0 {
            return Err(ParamError::new(rate, self.rate_max, "must be > 0"));
        }
        Ok(())
    }

    /// `n_dot` (rpm/s) of a shaft at speed `n` (rpm) commanded to `n_c`
    /// (rpm), with the speed limit `n_max` (rpm) of the rating, (S1)-(S2).
    /// Only for a lagged shaft (`T_n > 0`).
    pub fn rate(&self, n: f64, n_c: f64, n_max: f64) -> f64 {
        let target = n_c.clamp(-n_max, n_max); // (S1)
        ((target - n) / self.time_constant).clamp(-self.rate_max, self.rate_max)
        // (S2)
    }

    /// The speed limit of the rating, rpm: the shaft speed of
    /// `max_thrust`.
    pub fn speed_limit(thrusters: &Thrusters) -> f64 {
        thrusters.rpm(thrusters.max_thrust)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RK4 of one shaft over `seconds` at step `h`, commanded to `n_c`.
    fn step_response(d: &ShaftDynamics, n_c: f64, seconds: f64, h: f64) -> Vec<f64> {
        let n_max = ShaftDynamics::speed_limit(&Thrusters::JUBILEE);
        let mut n = 0.0;
        let mut out = vec![n];
        for _ in 0..(seconds / h).round() as usize {
            let k1 = d.rate(n, n_c, n_max);
            let k2 = d.rate(n + h / 2.0 * k1, n_c, n_max);
            let k3 = d.rate(n + h / 2.0 * k2, n_c, n_max);
            let k4 = d.rate(n + h * k3, n_c, n_max);
            n += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            out.push(n);
        }
        out
    }

    #[test]
    fn the_lag_reaches_63_percent_in_one_time_constant() {
        let d = ShaftDynamics {
            time_constant: 0.5,
            rate_max: f64::INFINITY,
        };
        let n = step_response(&d, 1000.0, 2.0, 0.01);
        let at_tau = n[50];
        let expected = 1000.0 * (1.0 - (-1.0f64).exp());
        assert!(
            (at_tau - expected).abs() < 1e-6,
            "{at_tau} against {expected}"
        );
    }

    #[test]
    fn the_rate_limit_makes_a_ramp_and_the_rating_a_ceiling() {
        // Commanded past the rating (1500 rpm): a ramp at 2000 rpm/s while
        // the lag asks for more, then the lag's tail to 1500 rpm.
        let d = ShaftDynamics::JUBILEE_CLASS;
        let n = step_response(&d, 4000.0, 5.0, 0.01);
        for k in 1..=30 {
            let slope = (n[k] - n[k - 1]) / 0.01;
            assert!((slope - 2000.0).abs() < 1e-6, "slope {slope} at step {k}");
        }
        assert!(n.iter().all(|&v| v <= 1500.0 + 1e-9));
        assert!((n.last().unwrap() - 1500.0).abs() < 1e-3);
    }

    #[test]
    fn bad_settings_are_refused_by_name() {
        let bad = [
            (
                ShaftDynamics {
                    time_constant: -0.1,
                    ..ShaftDynamics::INSTANT
                },
                "T_n",
            ),
            (
                ShaftDynamics {
                    time_constant: f64::NAN,
                    ..ShaftDynamics::INSTANT
                },
                "T_n",
            ),
            (
                ShaftDynamics {
                    rate_max: 0.0,
                    ..ShaftDynamics::JUBILEE_CLASS
                },
                "n_rate_max",
            ),
            (
                ShaftDynamics {
                    rate_max: f64::NAN,
                    ..ShaftDynamics::JUBILEE_CLASS
                },
                "n_rate_max",
            ),
        ];
        for (d, name) in bad {
            assert_eq!(d.validate().unwrap_err().name, name);
        }
        assert!(ShaftDynamics::INSTANT.validate().is_ok());
        assert!(!ShaftDynamics::INSTANT.is_lagged());
        assert!(ShaftDynamics::JUBILEE_CLASS.validate().is_ok());
    }
}
