//! Vehicle parameters: Table II of the paper in SNAME form, and the model
//! coefficients derived from them (paper eq. 2).
//!
//! A user types the hydrodynamic derivatives as a data sheet gives them,
//! with SNAME signs (negative for dissipative terms, e.g. `X_u = -2.12`).
//! [`VehicleParams::validate`] converts them into the positive damping
//! coefficients `d_ij = -(derivative)` used by the plant and the controller
//! (docs/paper-notes.md, section 1).

use crate::error::{ParamError, ParamSpec};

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

    /// Every parameter: its public name (the FMU variable's), unit and
    /// meaning, in declaration order. The one list the wrappers use.
    pub const FIELDS: [ParamSpec; 18] = [
        ParamSpec::new("m", "kg", "mass (Table II)"),
        ParamSpec::new("Iz", "kg.m2", "yaw moment of inertia (Table II)"),
        ParamSpec::new(
            "xg",
            "m",
            "longitudinal position of the centre of gravity (not in the paper; 0)",
        ),
        ParamSpec::new("X_udot", "kg", "added mass in surge, SNAME sign (Table II)"),
        ParamSpec::new("Y_vdot", "kg", "added mass in sway, SNAME sign (Table II)"),
        ParamSpec::new(
            "Y_rdot",
            "kg.m",
            "added mass, sway force from yaw acceleration (Table II, kg.m/rad)",
        ),
        ParamSpec::new(
            "N_vdot",
            "kg.m",
            "added inertia, yaw moment from sway acceleration (Table II)",
        ),
        ParamSpec::new(
            "N_rdot",
            "kg.m2",
            "added inertia in yaw, SNAME sign (Table II, kg.m2/rad)",
        ),
        ParamSpec::new("X_u", "kg/s", "surge linear drag, SNAME sign (Table II)"),
        ParamSpec::new(
            "X_uu",
            "kg/m",
            "surge quadratic drag X_u|u|, SNAME sign (Table II)",
        ),
        ParamSpec::new("Y_v", "kg/s", "sway linear drag, SNAME sign (Table II)"),
        ParamSpec::new("Y_r", "kg.m/s", "sway force from yaw rate (Table II)"),
        ParamSpec::new(
            "Y_vv",
            "kg/m",
            "sway quadratic drag Y_v|v|, SNAME sign (Table II)",
        ),
        ParamSpec::new(
            "Y_rr",
            "kg.m",
            "sway quadratic force Y_r|r| (Table II, kg.m/rad2)",
        ),
        ParamSpec::new("N_v", "kg.m/s", "yaw moment from sway velocity (Table II)"),
        ParamSpec::new("N_r", "kg.m2/s", "yaw linear drag, SNAME sign (Table II)"),
        ParamSpec::new("N_vv", "kg", "yaw quadratic moment N_v|v| (Table II)"),
        ParamSpec::new(
            "N_rr",
            "kg.m2",
            "yaw quadratic drag N_r|r|, SNAME sign (Table II, kg.m2/rad2)",
        ),
    ];

    /// Public names of the plant-only parameters
    /// ([`Scenario::plant`](crate::Scenario::plant)), in the order of
    /// [`VehicleParams::FIELDS`]: each `plant_` and the name of the
    /// coefficient it overrides in the plant alone, in the same unit.
    pub const PLANT_NAMES: [&'static str; 18] = [
        "plant_m",
        "plant_Iz",
        "plant_xg",
        "plant_X_udot",
        "plant_Y_vdot",
        "plant_Y_rdot",
        "plant_N_vdot",
        "plant_N_rdot",
        "plant_X_u",
        "plant_X_uu",
        "plant_Y_v",
        "plant_Y_r",
        "plant_Y_vv",
        "plant_Y_rr",
        "plant_N_v",
        "plant_N_r",
        "plant_N_vv",
        "plant_N_rr",
    ];

    /// [`VehicleParams::validate`] for the coefficients of a plant that
    /// differs from the law's model: the same checks, the refusal naming
    /// the parameter by its plant-only name ([`VehicleParams::PLANT_NAMES`]).
    pub fn validate_as_plant(&self) -> Result<Coefficients, ParamError> {
        self.validate().map_err(|mut e| {
            if let Some(i) = Self::FIELDS.iter().position(|f| f.name == e.name) {
                e.name = Self::PLANT_NAMES[i];
            }
            e
        })
    }

    /// The values in the order of [`VehicleParams::FIELDS`].
    pub const fn to_array(&self) -> [f64; 18] {
        [
            self.m,
            self.iz,
            self.xg,
            self.x_udot,
            self.y_vdot,
            self.y_rdot,
            self.n_vdot,
            self.n_rdot,
            self.x_u,
            self.x_uu,
            self.y_v,
            self.y_r,
            self.y_vv,
            self.y_rr,
            self.n_v,
            self.n_r,
            self.n_vv,
            self.n_rr,
        ]
    }

    fn slots_mut(&mut self) -> [&mut f64; 18] {
        [
            &mut self.m,
            &mut self.iz,
            &mut self.xg,
            &mut self.x_udot,
            &mut self.y_vdot,
            &mut self.y_rdot,
            &mut self.n_vdot,
            &mut self.n_rdot,
            &mut self.x_u,
            &mut self.x_uu,
            &mut self.y_v,
            &mut self.y_r,
            &mut self.y_vv,
            &mut self.y_rr,
            &mut self.n_v,
            &mut self.n_r,
            &mut self.n_vv,
            &mut self.n_rr,
        ]
    }

    /// Every parameter with its public name, in the order of
    /// [`VehicleParams::FIELDS`].
    pub fn named(&self) -> [(&'static str, f64); 18] {
        let values = self.to_array();
        core::array::from_fn(|i| (Self::FIELDS[i].name, values[i]))
    }

    /// The parameter called `name` (as in [`VehicleParams::FIELDS`]).
    pub fn get(&self, name: &str) -> Option<f64> {
        let i = Self::FIELDS.iter().position(|f| f.name == name)?;
        Some(self.to_array()[i])
    }

    /// Sets the parameter called `name` (as in [`VehicleParams::FIELDS`]);
    /// returns `None` for a name that is not one. The value is checked by
    /// [`VehicleParams::validate`], not here.
    pub fn set(&mut self, name: &str, value: f64) -> Option<()> {
        let i = Self::FIELDS.iter().position(|f| f.name == name)?;
        *self.slots_mut()[i] = value;
        Some(())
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
            return Err(ParamError::new("Iz", self.iz, "inertia must be positive"));
        }
        let c = self.coefficients_unchecked();
        self.check_inertia(&c)?;
        self.check_drag()?;
        Ok(c)
    }

    /// The inertia part of [`VehicleParams::validate`]: `m11`, `m22`,
    /// `m33` of the derived coefficients `c` positive and the sway-yaw
    /// block not singular.
    fn check_inertia(&self, c: &Coefficients) -> Result<(), ParamError> {
        let positive = [
            (
                "X_udot",
                self.x_udot,
                c.m11,
                "m11 = m - X_udot must be positive",
            ),
            (
                "Y_vdot",
                self.y_vdot,
                c.m22,
                "m22 = m - Y_vdot must be positive",
            ),
            (
                "N_rdot",
                self.n_rdot,
                c.m33,
                "m33 = Iz - N_rdot must be positive",
            ),
        ];
        for (name, value, derived, reason) in positive {
            if derived <= 0.0 {
                return Err(ParamError::new(name, value, reason));
            }
        }
        if c.det_sway_yaw() <= 0.0 {
            return Err(ParamError::new(
                "Y_rdot",
                self.y_rdot,
                "sway-yaw inertia m22 m33 - m23 m32 must be positive (M singular or indefinite)",
            ));
        }
        Ok(())
    }

    /// The drag part of [`VehicleParams::validate`]: every drag
    /// coefficient dissipative (SNAME signs).
    fn check_drag(&self) -> Result<(), ParamError> {
        let dissipative = [
            (
                "X_u",
                self.x_u,
                self.x_u > 0.0,
                "surge drag must be <= 0 (SNAME sign)",
            ),
            (
                "X_uu",
                self.x_uu,
                self.x_uu > 0.0,
                "surge drag must be <= 0 (SNAME sign)",
            ),
            (
                "Y_v",
                self.y_v,
                self.y_v >= 0.0,
                "sway drag must be < 0 (SNAME sign)",
            ),
            (
                "Y_vv",
                self.y_vv,
                self.y_vv > 0.0,
                "sway drag must be <= 0 (SNAME sign)",
            ),
            (
                "N_r",
                self.n_r,
                self.n_r > 0.0,
                "yaw drag must be <= 0 (SNAME sign)",
            ),
            (
                "N_rr",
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
        Ok(())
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
    fn every_field_is_reached_by_its_name() {
        let p = VehicleParams::JUBILEE;
        for (i, (name, value)) in p.named().into_iter().enumerate() {
            assert_eq!(name, VehicleParams::FIELDS[i].name);
            assert_eq!(p.get(name), Some(value));
            let mut q = p;
            q.set(name, 1234.5).unwrap();
            assert_eq!(q.get(name), Some(1234.5));
            // Only that field changed.
            let changed = p
                .named()
                .iter()
                .zip(q.named())
                .filter(|(a, b)| a.1 != b.1)
                .count();
            assert_eq!(changed, 1, "{name}");
        }
        assert_eq!(p.get("iz"), None);
        let mut q = p;
        assert_eq!(q.set("mass", 1.0), None);
    }

    #[test]
    fn non_physical_values_are_named() {
        type Mutation = fn(&mut VehicleParams);
        let cases: [(Mutation, &str); 8] = [
            (|p| p.m = f64::NAN, "m"),
            (|p| p.iz = f64::INFINITY, "Iz"),
            (|p| p.m = 0.0, "m"),
            (|p| p.iz = -3.7, "Iz"),
            (|p| p.y_vdot = 50.0, "Y_vdot"),
            (|p| p.y_rdot = -500.0, "Y_rdot"),
            (|p| p.y_v = 0.0, "Y_v"),
            (|p| p.n_rr = 1.0, "N_rr"),
        ];
        for (mutate, name) in cases {
            let mut p = VehicleParams::JUBILEE;
            mutate(&mut p);
            let err = p.validate().unwrap_err();
            assert_eq!(err.name, name, "{err}");
        }
    }
}
