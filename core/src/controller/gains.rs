//! The gains of the control law, by their public names.

use crate::error::{ParamError, ParamSpec};

/// Gains of the control law (eqs. 19-20). All must be positive.
///
/// With the `serde` feature it reads and writes as an object keyed by the
/// public names `{C1, C2, C3, K1, K2}`; a missing gain takes its
/// [`Gains::DEFAULT`] value and an unknown key is refused.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Gains {
    /// `C1`, heading-error gain in `alpha_r` (eq. 20), rad/s. Typical 0.05-1.
    #[cfg_attr(feature = "serde", serde(rename = "C1"))]
    pub c1: f64,
    /// `C2`, surge-velocity error gain in `taubar_u` (eq. 19), 1/s.
    /// Typical 0.1-2.
    #[cfg_attr(feature = "serde", serde(rename = "C2"))]
    pub c2: f64,
    /// `C3`, yaw-rate error gain in `taubar_r` (eq. 19), 1/s. Typical 0.5-5.
    #[cfg_attr(feature = "serde", serde(rename = "C3"))]
    pub c3: f64,
    /// `K1`, along-track gain in `alpha_u = -K1 x_e + u_d` (eq. 20), 1/s.
    #[cfg_attr(feature = "serde", serde(rename = "K1"))]
    pub k1: f64,
    /// `K2`, cross-track gain in `alpha_psi = -asin(K2 z1 / Delta)`
    /// (eq. 20), 1/m. Must stay below `beta / (alpha u_d - gamma)` (about
    /// 1.5 at 1 m/s for JUBILEE) or `D_r` changes sign.
    #[cfg_attr(feature = "serde", serde(rename = "K2"))]
    pub k2: f64,
}

impl Default for Gains {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl Gains {
    /// The project's default: the paper's gains with K2 = 0.5
    /// (docs/paper-notes.md section 3).
    pub const DEFAULT: Self = Self {
        c1: 0.1,
        c2: 0.1,
        c3: 1.5,
        k1: 2.0,
        k2: 0.5,
    };

    /// The gains printed in Section IV: `C1 = 0.1, C2 = 0.1, C3 = 1.5,
    /// K1 = 2, K2 = 2`. K2 = 2 makes `D_r` cross zero near u_d = 0.76 m/s,
    /// so the controller stops with [`ControlError::MarginViolated`](crate::ControlError::MarginViolated).
    pub const AS_PRINTED: Self = Self {
        c1: 0.1,
        c2: 0.1,
        c3: 1.5,
        k1: 2.0,
        k2: 2.0,
    };

    /// Every gain: public name, unit and meaning, in declaration order.
    pub const FIELDS: [ParamSpec; 5] = [
        ParamSpec::new(
            "C1",
            "rad/s",
            "gain C1 on the heading error in alpha_r (eq. 20)",
        ),
        ParamSpec::new("C2", "1/s", "gain C2 on the surge error u_e (eq. 19)"),
        ParamSpec::new("C3", "1/s", "gain C3 on the yaw-rate error r_e (eq. 19)"),
        ParamSpec::new(
            "K1",
            "1/s",
            "gain K1 on the along-track error x_e (eq. 20)",
        ),
        ParamSpec::new(
            "K2",
            "1/m",
            "gain K2 on the cross-track error z1 (eq. 20); the paper prints 2, which makes D_r cross zero near 0.76 m/s",
        ),
    ];

    /// Every gain with its public name, in the order of [`Gains::FIELDS`].
    pub fn named(&self) -> [(&'static str, f64); 5] {
        let v = [self.c1, self.c2, self.c3, self.k1, self.k2];
        core::array::from_fn(|i| (Self::FIELDS[i].name, v[i]))
    }

    /// The gain called `name` (as in [`Gains::FIELDS`]).
    pub fn get(&self, name: &str) -> Option<f64> {
        self.named()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
    }

    /// Sets the gain called `name` (as in [`Gains::FIELDS`]); `None` for a
    /// name that is not a gain. The value is checked by
    /// [`Gains::validate`], not here.
    pub fn set(&mut self, name: &str, value: f64) -> Option<()> {
        let slot = match name {
            "C1" => &mut self.c1,
            "C2" => &mut self.c2,
            "C3" => &mut self.c3,
            "K1" => &mut self.k1,
            "K2" => &mut self.k2,
            _ => return None,
        };
        *slot = value;
        Some(())
    }

    /// Checks that every gain is finite and positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, value) in self.named() {
            if !value.is_finite() {
                return Err(ParamError::new(name, value, "gain must be a finite number"));
            }
            if value <= 0.0 {
                return Err(ParamError::new(name, value, "gain must be positive"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_are_reached_by_their_names() {
        let g = Gains::DEFAULT;
        for (name, value) in g.named() {
            assert_eq!(g.get(name), Some(value));
            let mut h = g;
            h.set(name, 9.0).unwrap();
            assert_eq!(h.get(name), Some(9.0));
        }
        assert_eq!(g.get("k2"), None);
        let mut h = g;
        assert_eq!(h.set("K3", 1.0), None);
    }

    #[test]
    fn gains_are_validated_by_name() {
        let mut g = Gains::DEFAULT;
        g.c3 = 0.0;
        assert_eq!(g.validate().unwrap_err().name, "C3");
        g = Gains::DEFAULT;
        g.k2 = f64::NAN;
        assert_eq!(g.validate().unwrap_err().name, "K2");
        g.k2 = -1.0;
        assert_eq!(g.validate().unwrap_err().name, "K2");
        assert!(Gains::AS_PRINTED.validate().is_ok());
    }
}
