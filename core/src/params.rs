//! Vehicle parameters: Table II of the paper in SNAME form, and the model
//! coefficients derived from them (paper eq. 2).
//!
//! A user types the hydrodynamic derivatives as a data sheet gives them,
//! with SNAME signs (negative for dissipative terms, e.g. `X_u = -2.12`).
//! [`VehicleParams::validate`] converts them into the positive damping
//! coefficients `d_ij = -(derivative)` used by the plant and the controller
//! (docs/paper-notes.md, section 1).

use crate::error::ParamError;

/// Rigid-body and hydrodynamic parameters of the vehicle, SNAME notation
/// (body frame: x forward, y starboard, z down; yaw positive to starboard).
///
/// [`Default`] is the JUBILEE AUV of Table II with `x_g = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleParams {
    /// Mass `m`, kg.
    pub m: f64,
    /// Yaw moment of inertia about the body origin `I_z`, kg m².
    pub iz: f64,
    /// Longitudinal position of the centre of gravity `x_g`, m (not given in
    /// the paper; 0 by default).
    pub xg: f64,
    /// Added mass in surge `X_u̇`, kg.
    pub x_udot: f64,
    /// Added mass in sway `Y_v̇`, kg.
    pub y_vdot: f64,
    /// Added mass coupling sway to yaw acceleration `Y_ṙ`, kg m / rad.
    pub y_rdot: f64,
    /// Added inertia coupling yaw to sway acceleration `N_v̇`, kg m.
    pub n_vdot: f64,
    /// Added inertia in yaw `N_ṙ`, kg m² / rad.
    pub n_rdot: f64,
    /// Surge linear drag `X_u`, kg/s.
    pub x_u: f64,
    /// Surge quadratic drag `X_u|u|`, kg/m.
    pub x_uu: f64,
    /// Sway linear drag `Y_v`, kg/s.
    pub y_v: f64,
    /// Sway force from yaw rate `Y_r`, kg m / s.
    pub y_r: f64,
    /// Sway quadratic drag `Y_v|v|`, kg/m.
    pub y_vv: f64,
    /// Sway quadratic force from yaw rate `Y_r|r|`, kg m / rad².
    pub y_rr: f64,
    /// Yaw moment from sway velocity `N_v`, kg m / s.
    pub n_v: f64,
    /// Yaw linear drag `N_r`, kg m² / s.
    pub n_r: f64,
    /// Yaw quadratic moment from sway velocity `N_v|v|`, kg.
    pub n_vv: f64,
    /// Yaw quadratic drag `N_r|r|`, kg m² / rad².
    pub n_rr: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self::JUBILEE
    }
}

/// Model coefficients of eq. (2) derived from [`VehicleParams`]: inertia
/// including added mass, and positive damping coefficients
/// (`d_ij = -(SNAME derivative)`, docs/paper-notes.md section 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// `m11 = m - X_u̇`, kg.
    pub m11: f64,
    /// `m22 = m - Y_v̇`, kg.
    pub m22: f64,
    /// `m23 = m x_g - Y_ṙ`, kg m.
    pub m23: f64,
    /// `m32 = m x_g - N_v̇`, kg m.
    pub m32: f64,
    /// `m33 = I_z - N_ṙ`, kg m².
    pub m33: f64,
    /// Linear damping `d11 = -X_u`, kg/s.
    pub d11: f64,
    /// Linear damping `d22 = -Y_v`, kg/s.
    pub d22: f64,
    /// Linear damping `d23 = -Y_r`, kg m/s.
    pub d23: f64,
    /// Linear damping `d32 = -N_v`, kg m/s.
    pub d32: f64,
    /// Linear damping `d33 = -N_r`, kg m²/s.
    pub d33: f64,
    /// Quadratic damping `dn11 = -X_u|u|`, kg/m.
    pub dn11: f64,
    /// Quadratic damping `dn22 = -Y_v|v|`, kg/m.
    pub dn22: f64,
    /// Quadratic damping `dn23 = -Y_r|r|`, kg m.
    pub dn23: f64,
    /// Quadratic damping `dn32 = -N_v|v|`, kg.
    pub dn32: f64,
    /// Quadratic damping `dn33 = -N_r|r|`, kg m².
    pub dn33: f64,
}

impl Coefficients {
    /// Determinant of the sway-yaw block of M, `m22 m33 - m23 m32`, kg² m².
    pub fn det_sway_yaw(&self) -> f64 {
        self.m22 * self.m33 - self.m23 * self.m32
    }

    /// Offset of the transformed point ahead of the body origin,
    /// `eps = m23 / m22` (eq. 10), m.
    pub fn eps(&self) -> f64 {
        self.m23 / self.m22
    }

    /// `alpha = m11 / m22` (eq. 9), dimensionless.
    pub fn alpha(&self) -> f64 {
        self.m11 / self.m22
    }

    /// `beta = beta1 + beta2 = (d22 + dn22 |v|) / m22` (eq. 9), 1/s, at sway
    /// velocity `v` (m/s).
    pub fn beta(&self, v: f64) -> f64 {
        (self.d22 + self.dn22 * libm::fabs(v)) / self.m22
    }

    /// `gamma = gamma1 + gamma2` (eq. 9), m/s, at sway velocity `v` (m/s)
    /// and yaw rate `r` (rad/s):
    /// `d22 m23/m22² - d23/m22 + dn22 m23 |v|/m22² - dn23 |r|/m22`.
    pub fn gamma(&self, v: f64, r: f64) -> f64 {
        let m22sq = self.m22 * self.m22;
        self.d22 * self.m23 / m22sq - self.d23 / self.m22
            + self.dn22 * self.m23 * libm::fabs(v) / m22sq
            - self.dn23 * libm::fabs(r) / self.m22
    }

    /// The same model without quadratic damping (all `dn_ij = 0`). Useful
    /// for checks where `beta` and `gamma` must be constant.
    pub fn without_quadratic_damping(mut self) -> Self {
        self.dn11 = 0.0;
        self.dn22 = 0.0;
        self.dn23 = 0.0;
        self.dn32 = 0.0;
        self.dn33 = 0.0;
        self
    }
}

impl VehicleParams {
    /// The JUBILEE AUV, Table II of the paper, with `x_g = 0` (not given).
    pub const JUBILEE: Self = Self {
        m: 39.0,
        iz: 3.7,
        xg: 0.0,
        x_udot: -1.17,
        y_vdot: -34.84,
        y_rdot: 1.04,
        n_vdot: -1.04,
        n_rdot: -2.66,
        x_u: -2.12,
        x_uu: -7.41,
        y_v: -62.45,
        y_r: 0.12,
        y_vv: -112.21,
        y_rr: 0.25,
        n_v: 12.0,
        n_r: -31.25,
        n_vv: 2.24,
        n_rr: -59.75,
    };

    /// Every parameter with its name, in declaration order.
    pub fn named(&self) -> [(&'static str, f64); 18] {
        [
            ("m", self.m),
            ("iz", self.iz),
            ("xg", self.xg),
            ("x_udot", self.x_udot),
            ("y_vdot", self.y_vdot),
            ("y_rdot", self.y_rdot),
            ("n_vdot", self.n_vdot),
            ("n_rdot", self.n_rdot),
            ("x_u", self.x_u),
            ("x_uu", self.x_uu),
            ("y_v", self.y_v),
            ("y_r", self.y_r),
            ("y_vv", self.y_vv),
            ("y_rr", self.y_rr),
            ("n_v", self.n_v),
            ("n_r", self.n_r),
            ("n_vv", self.n_vv),
            ("n_rr", self.n_rr),
        ]
    }

    /// Checks that the parameters describe a physical vehicle the controller
    /// can be designed for, and returns the derived coefficients.
    ///
    /// Rejected, with the offending parameter named: any NaN or infinite
    /// value; `m <= 0`; `m11`, `m22`, `m33 <= 0` (mass or inertia including
    /// added mass); a singular sway-yaw inertia block (`m22 m33 - m23 m32 <= 0`);
    /// surge and sway drag that is not dissipative (`X_u > 0`, `X_u|u| > 0`,
    /// `Y_v >= 0`, `Y_v|v| > 0`: the law divides by `beta`, which needs
    /// `d22 > 0`); yaw drag that is not dissipative (`N_r > 0`, `N_r|r| > 0`).
    pub fn validate(&self) -> Result<Coefficients, ParamError> {
        for (name, value) in self.named() {
            if !value.is_finite() {
                return Err(ParamError::new(name, value, "must be a finite number"));
            }
        }
        if self.m <= 0.0 {
            return Err(ParamError::new("m", self.m, "mass must be positive"));
        }
        if self.iz <= 0.0 {
            return Err(ParamError::new("iz", self.iz, "inertia must be positive"));
        }
        let c = self.coefficients_unchecked();
        let positive = [
            (
                "x_udot",
                self.x_udot,
                c.m11,
                "m11 = m - x_udot must be positive",
            ),
            (
                "y_vdot",
                self.y_vdot,
                c.m22,
                "m22 = m - y_vdot must be positive",
            ),
            (
                "n_rdot",
                self.n_rdot,
                c.m33,
                "m33 = iz - n_rdot must be positive",
            ),
        ];
        for (name, value, derived, reason) in positive {
            if derived <= 0.0 {
                return Err(ParamError::new(name, value, reason));
            }
        }
        if c.det_sway_yaw() <= 0.0 {
            return Err(ParamError::new(
                "y_rdot",
                self.y_rdot,
                "sway-yaw inertia m22 m33 - m23 m32 must be positive (M singular or indefinite)",
            ));
        }
        let dissipative = [
            (
                "x_u",
                self.x_u,
                self.x_u > 0.0,
                "surge drag must be <= 0 (SNAME sign)",
            ),
            (
                "x_uu",
                self.x_uu,
                self.x_uu > 0.0,
                "surge drag must be <= 0 (SNAME sign)",
            ),
            (
                "y_v",
                self.y_v,
                self.y_v >= 0.0,
                "sway drag must be < 0 (SNAME sign)",
            ),
            (
                "y_vv",
                self.y_vv,
                self.y_vv > 0.0,
                "sway drag must be <= 0 (SNAME sign)",
            ),
            (
                "n_r",
                self.n_r,
                self.n_r > 0.0,
                "yaw drag must be <= 0 (SNAME sign)",
            ),
            (
                "n_rr",
                self.n_rr,
                self.n_rr > 0.0,
                "yaw drag must be <= 0 (SNAME sign)",
            ),
        ];
        for (name, value, bad, reason) in dissipative {
            if bad {
                return Err(ParamError::new(name, value, reason));
            }
        }
        Ok(c)
    }

    /// Derived coefficients (eq. 2, docs/paper-notes.md section 1) without
    /// validation. Prefer [`VehicleParams::validate`].
    pub fn coefficients_unchecked(&self) -> Coefficients {
        let mxg = self.m * self.xg;
        Coefficients {
            m11: self.m - self.x_udot,
            m22: self.m - self.y_vdot,
            m23: mxg - self.y_rdot,
            m32: mxg - self.n_vdot,
            m33: self.iz - self.n_rdot,
            d11: -self.x_u,
            d22: -self.y_v,
            d23: -self.y_r,
            d32: -self.n_v,
            d33: -self.n_r,
            dn11: -self.x_uu,
            dn22: -self.y_vv,
            dn23: -self.y_rr,
            dn32: -self.n_vv,
            dn33: -self.n_rr,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jubilee_coefficients_follow_table_ii() {
        let c = VehicleParams::JUBILEE.validate().unwrap();
        assert_eq!(c.m11, 40.17);
        assert!((c.m22 - 73.84).abs() < 1e-12);
        assert_eq!(c.m23, -1.04);
        assert_eq!(c.m32, 1.04);
        assert!((c.m33 - 6.36).abs() < 1e-12);
        assert_eq!(
            [c.d11, c.d22, c.d23, c.d32, c.d33],
            [2.12, 62.45, -0.12, -12.0, 31.25]
        );
        assert_eq!(
            [c.dn11, c.dn22, c.dn23, c.dn32, c.dn33],
            [7.41, 112.21, -0.25, -2.24, 59.75]
        );
        // eps = m23/m22: the transformed point is 1.4 cm behind the origin.
        assert!((c.eps() + 0.014_084).abs() < 1e-6);
    }

    #[test]
    fn non_physical_values_are_named() {
        type Mutation = fn(&mut VehicleParams);
        let cases: [(Mutation, &str); 8] = [
            (|p| p.m = f64::NAN, "m"),
            (|p| p.iz = f64::INFINITY, "iz"),
            (|p| p.m = 0.0, "m"),
            (|p| p.iz = -3.7, "iz"),
            (|p| p.y_vdot = 50.0, "y_vdot"),
            (|p| p.y_rdot = -500.0, "y_rdot"),
            (|p| p.y_v = 0.0, "y_v"),
            (|p| p.n_rr = 1.0, "n_rr"),
        ];
        for (mutate, name) in cases {
            let mut p = VehicleParams::JUBILEE;
            mutate(&mut p);
            let err = p.validate().unwrap_err();
            assert_eq!(err.name, name, "{err}");
        }
    }
}
