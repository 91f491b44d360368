//! An earth-fixed ocean current (docs/current.md).
//!
//! The water moves at a constant speed `V_c` towards the direction
//! `beta_c`, measured like `psi` from the earth x axis. In the body frame
//! it is
//!
//! ```text
//! nu_c = [u_c, v_c, 0],  [u_c, v_c] = R(psi)^T [V_c cos beta_c, V_c sin beta_c]   (K1)
//! ```
//!
//! and the hydrodynamic forces act on the velocity relative to the water,
//! `nu_r = nu - nu_c` ([`Plant::nu_dot_in_current`](crate::plant::Plant::nu_dot_in_current)).

use crate::error::{ParamError, ParamSpec};

/// Largest current speed accepted, m/s: the vehicle's rated speed (Table I).
/// A faster current carries the vehicle away whatever its thrusters do.
pub const MAX_CURRENT_SPEED: f64 = 2.0;

/// A constant, irrotational current in the earth frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Current {
    /// Speed `V_c`, m/s, in `[0, MAX_CURRENT_SPEED]`.
    #[cfg_attr(feature = "serde", serde(rename = "current_speed"))]
    pub speed: f64,
    /// Direction `beta_c` the water flows towards, rad, measured like `psi`
    /// from the earth x axis (any finite angle).
    #[cfg_attr(feature = "serde", serde(rename = "current_direction"))]
    pub direction: f64,
}

impl Default for Current {
    fn default() -> Self {
        Self::NONE
    }
}

impl Current {
    /// Still water.
    pub const NONE: Self = Self {
        speed: 0.0,
        direction: 0.0,
    };

    /// Public name, unit and meaning of each number, in declaration order.
    pub const FIELDS: [ParamSpec; 2] = [
        ParamSpec::new(
            "current_speed",
            "m/s",
            "speed of the earth-fixed ocean current",
        ),
        ParamSpec::new(
            "current_direction",
            "rad",
            "direction the current flows towards, from the earth x axis like psi",
        ),
    ];

    /// A current of `speed` (m/s) towards `direction` (rad).
    pub const fn new(speed: f64, direction: f64) -> Self {
        Self { speed, direction }
    }

    /// The values in the order of [`Current::FIELDS`].
    pub const fn to_array(&self) -> [f64; 2] {
        [self.speed, self.direction]
    }

    /// Checks that both numbers are finite and the speed is in
    /// `[0, MAX_CURRENT_SPEED]`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let [speed, direction] = Self::FIELDS.map(|f| f.name);
        if !self.speed.is_finite() {
            return Err(ParamError::new(
                speed,
                self.speed,
                "must be a finite number",
            ));
        }
        if self.speed < 0.0 {
            return Err(ParamError::new(
                speed,
                self.speed,
                "must be at least 0 (the direction gives the sense)",
            ));
        }
        if self.speed > MAX_CURRENT_SPEED {
            return Err(ParamError::new(
                speed,
                self.speed,
                "must be at most 2 m/s, the vehicle's rated speed",
            ));
        }
        if !self.direction.is_finite() {
            return Err(ParamError::new(
                direction,
                self.direction,
                "must be a finite number",
            ));
        }
        Ok(())
    }

    /// Whether the water is still (`V_c = 0`): the plant is then eq. (2)
    /// exactly as the paper writes it.
    pub fn is_none(&self) -> bool {
        self.speed == 0.0
    }

    /// The current's velocity in the earth frame,
    /// `[V_c cos beta_c, V_c sin beta_c]`, m/s.
    pub fn earth(&self) -> [f64; 2] {
        let (s, c) = libm::sincos(self.direction);
        [self.speed * c, self.speed * s]
    }
}

/// The current in the body frame, `[u_c, v_c]` (K1), m/s, from its earth
/// velocity `earth` and the sine `sp` and cosine `cp` of the heading.
#[inline(always)]
pub fn body(earth: [f64; 2], sp: f64, cp: f64) -> [f64; 2] {
    [
        cp * earth[0] + sp * earth[1],
        -sp * earth[0] + cp * earth[1],
    ]
}

/// An estimated earth-frame current velocity `c` (m/s) with its speed
/// limited to [`MAX_CURRENT_SPEED`].
#[inline]
pub fn clamped(c: [f64; 2]) -> [f64; 2] {
    let speed = libm::hypot(c[0], c[1]);
    if speed > MAX_CURRENT_SPEED {
        let k = MAX_CURRENT_SPEED / speed;
        [c[0] * k, c[1] * k]
    } else {
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_frame_current_turns_against_the_heading() {
        // Water flowing along the earth y axis (beta_c = 90 deg): for a
        // vehicle heading the same way it is all surge (u_c = V_c); for one
        // heading along the earth x axis (psi = 0, body axes = earth axes)
        // it is all sway (v_c = V_c).
        let c = Current::new(0.3, core::f64::consts::FRAC_PI_2);
        let e = c.earth();
        let psi = core::f64::consts::FRAC_PI_2;
        let [u_c, v_c] = body(e, libm::sin(psi), libm::cos(psi));
        assert!(
            (u_c - 0.3).abs() < 1e-15 && v_c.abs() < 1e-15,
            "{u_c} {v_c}"
        );
        let [u_c, v_c] = body(e, 0.0, 1.0);
        assert!(
            u_c.abs() < 1e-16 && (v_c - 0.3).abs() < 1e-15,
            "{u_c} {v_c}"
        );
    }

    #[test]
    fn body_frame_current_has_the_current_speed() {
        let c = Current::new(0.2, 2.0);
        for psi in [-3.0, -0.7, 0.0, 1.1, 2.9, 20.0] {
            let [u, v] = body(c.earth(), libm::sin(psi), libm::cos(psi));
            assert!((libm::hypot(u, v) - 0.2).abs() < 1e-15);
            // The angle between the current and the bow is beta_c - psi.
            let rel = libm::atan2(v, u) - (2.0 - psi);
            assert!(libm::sin(rel).abs() < 1e-14, "psi = {psi}");
        }
    }

    #[test]
    fn refuses_bad_currents_by_name() {
        let bad = [
            (Current::new(f64::NAN, 0.0), "current_speed"),
            (Current::new(-0.1, 0.0), "current_speed"),
            (Current::new(2.5, 0.0), "current_speed"),
            (Current::new(f64::INFINITY, 0.0), "current_speed"),
            (Current::new(0.2, f64::NAN), "current_direction"),
            (Current::new(0.2, f64::NEG_INFINITY), "current_direction"),
        ];
        for (c, name) in bad {
            assert_eq!(c.validate().unwrap_err().name, name, "{c:?}");
        }
        assert!(Current::new(2.0, -7.0).validate().is_ok());
        assert!(Current::NONE.validate().is_ok() && Current::NONE.is_none());
    }
}
