//! The terms of eq. (19) as affine functions of the yaw acceleration,
//! so that the rates are computed in one pass and solved for `r_dot` once.

/// A term of eq. (19) as an affine function of the plant's yaw
/// acceleration `r_dot` (rad/s²): `at0 + per r_dot`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Affine {
    /// Value at `r_dot = 0`.
    pub(super) at0: f64,
    /// Change per unit of `r_dot`, s².
    pub(super) per: f64,
}

impl Affine {
    pub(super) const ZERO: Self = Self { at0: 0.0, per: 0.0 };
    /// `r_dot` itself.
    pub(super) const R_DOT: Self = Self { at0: 0.0, per: 1.0 };

    /// The value at yaw acceleration `r_dot`.
    pub(super) fn at(self, r_dot: f64) -> f64 {
        self.at0 + self.per * r_dot
    }
}

impl core::ops::Add for Affine {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            at0: self.at0 + o.at0,
            per: self.per + o.per,
        }
    }
}

impl core::ops::Sub for Affine {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self {
            at0: self.at0 - o.at0,
            per: self.per - o.per,
        }
    }
}

impl core::ops::Add<f64> for Affine {
    type Output = Self;
    fn add(self, o: f64) -> Self {
        Self {
            at0: self.at0 + o,
            per: self.per,
        }
    }
}

impl core::ops::Sub<f64> for Affine {
    type Output = Self;
    fn sub(self, o: f64) -> Self {
        Self {
            at0: self.at0 - o,
            per: self.per,
        }
    }
}

impl core::ops::Add<Affine> for f64 {
    type Output = Affine;
    fn add(self, o: Affine) -> Affine {
        o + self
    }
}

impl core::ops::Sub<Affine> for f64 {
    type Output = Affine;
    fn sub(self, o: Affine) -> Affine {
        Affine {
            at0: self - o.at0,
            per: -o.per,
        }
    }
}

impl core::ops::Mul<f64> for Affine {
    type Output = Self;
    fn mul(self, o: f64) -> Self {
        Self {
            at0: self.at0 * o,
            per: self.per * o,
        }
    }
}
