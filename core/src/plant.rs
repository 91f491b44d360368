//! The vehicle: kinematics (eq. 1) and kinetics (eq. 2) in the horizontal
//! plane.

use nalgebra::{Matrix3, Vector3};

use crate::error::ParamError;
use crate::params::{Coefficients, VehicleParams};

/// Rotation from body to earth frame, `J(psi)` of eq. (1).
pub fn j(psi: f64) -> Matrix3<f64> {
    let (s, c) = libm::sincos(psi);
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The 3-DOF plant `M nu_dot = -C(nu) nu - D(nu) nu + tau + tau_dis` (eq. 2).
///
/// `nu = [u, v, r]` (m/s, m/s, rad/s) in the body frame; forces in N,
/// moments in N m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    c: Coefficients,
    m_inv: Matrix3<f64>,
}

impl Plant {
    /// A plant from validated parameters.
    pub fn new(params: &VehicleParams) -> Result<Self, ParamError> {
        Self::from_coefficients(params.validate()?)
    }

    /// A plant from coefficients, e.g. those [`VehicleParams::validate`]
    /// accepted with the quadratic damping removed. Refuses a singular
    /// inertia matrix.
    pub fn from_coefficients(c: Coefficients) -> Result<Self, ParamError> {
        let m_inv = Self::mass_matrix_of(&c)
            .try_inverse()
            .ok_or(ParamError::new(
                "m22",
                c.m22,
                "inertia matrix M is singular",
            ))?;
        Ok(Self { c, m_inv })
    }

    /// The model coefficients.
    pub fn coefficients(&self) -> &Coefficients {
        &self.c
    }

    fn mass_matrix_of(c: &Coefficients) -> Matrix3<f64> {
        Matrix3::new(
            c.m11, 0.0, 0.0, //
            0.0, c.m22, c.m23, //
            0.0, c.m32, c.m33,
        )
    }

    /// Inertia matrix `M` including added mass (eq. 2), kg, kg m, kg m².
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        Self::mass_matrix_of(&self.c)
    }

    /// Coriolis and centripetal matrix `C(nu)` (eq. 2) with
    /// `c13 = -m22 v - (m23 + m32) r / 2`, `c23 = m11 u`.
    pub fn coriolis(&self, nu: &Vector3<f64>) -> Matrix3<f64> {
        let c = &self.c;
        let (u, v, r) = (nu[0], nu[1], nu[2]);
        let c13 = -c.m22 * v - (c.m23 + c.m32) * r / 2.0;
        let c23 = c.m11 * u;
        Matrix3::new(
            0.0, 0.0, c13, //
            0.0, 0.0, c23, //
            -c13, -c23, 0.0,
        )
    }

    /// Damping matrix `D(nu) = D_L + D_NL(nu)` (eq. 2 with positive
    /// coefficients, docs/paper-notes.md section 1).
    pub fn damping(&self, nu: &Vector3<f64>) -> Matrix3<f64> {
        let c = &self.c;
        let (au, av, ar) = (libm::fabs(nu[0]), libm::fabs(nu[1]), libm::fabs(nu[2]));
        Matrix3::new(
            c.d11 + c.dn11 * au,
            0.0,
            0.0,
            0.0,
            c.d22 + c.dn22 * av,
            c.d23 + c.dn23 * ar,
            0.0,
            c.d32 + c.dn32 * av,
            c.d33 + c.dn33 * ar,
        )
    }

    /// Body-frame acceleration `nu_dot` from eq. (2) for control
    /// `tau = [tau_u, 0, tau_r]` and disturbance `tau_dis`.
    pub fn nu_dot(
        &self,
        nu: &Vector3<f64>,
        tau: &Vector3<f64>,
        tau_dis: &Vector3<f64>,
    ) -> Vector3<f64> {
        self.m_inv * (self.forces(nu, tau) + tau_dis)
    }

    /// Body-frame acceleration `nu_dot` in an earth-fixed current whose
    /// body-frame velocity is `nu_c = [u_c, v_c, 0]` (m/s, from
    /// [`current::body`](crate::current::body), K1), docs/current.md:
    ///
    /// ```text
    /// nu_r = nu - nu_c                                                   (K2)
    /// M nu_r_dot = -C(nu_r) nu_r - D(nu_r) nu_r + tau + tau_dis          (K3)
    /// nu_dot = nu_r_dot + [r v_c, -r u_c, 0]                             (K4)
    /// ```
    ///
    /// (K4) is the rate of change of a constant earth-fixed current seen
    /// from the turning body. With `nu_c = 0` this is [`Plant::nu_dot`]
    /// up to the sign of zero entries.
    pub fn nu_dot_in_current(
        &self,
        nu: &Vector3<f64>,
        nu_c: [f64; 2],
        tau: &Vector3<f64>,
        tau_dis: &Vector3<f64>,
    ) -> Vector3<f64> {
        let nu_r = Vector3::new(nu[0] - nu_c[0], nu[1] - nu_c[1], nu[2]);
        let nu_r_dot = self.nu_dot(&nu_r, tau, tau_dis);
        let r = nu[2];
        Vector3::new(
            nu_r_dot[0] + r * nu_c[1],
            nu_r_dot[1] - r * nu_c[0],
            nu_r_dot[2],
        )
    }

    /// The force an earth-fixed current whose body-frame velocity is
    /// `nu_c = [u_c, v_c, 0]` (m/s) adds to eq. (2) written in the
    /// absolute velocity, N, N, N m: with it
    /// `M nu_dot = -C(nu) nu - D(nu) nu + tau + tau_dis + g`, which is
    /// (K3)-(K4) rearranged (docs/compensated.md, C12):
    ///
    /// ```text
    /// g = h(nu - nu_c) - h(nu) + M [r v_c, -r u_c, 0],   h(nu) = -C(nu) nu - D(nu) nu
    /// ```
    pub fn current_force(&self, nu: &Vector3<f64>, nu_c: [f64; 2]) -> Vector3<f64> {
        let nu_r = Vector3::new(nu[0] - nu_c[0], nu[1] - nu_c[1], nu[2]);
        let r = nu[2];
        let zero = Vector3::zeros();
        self.forces(&nu_r, &zero) - self.forces(nu, &zero)
            + self.momentum(&Vector3::new(r * nu_c[1], -r * nu_c[0], 0.0))
    }

    /// The right side of eq. (2) without the disturbance,
    /// `-C(nu) nu - D(nu) nu + tau` (N, N, N m): `M nu_dot` of the
    /// undisturbed plant.
    pub fn forces(&self, nu: &Vector3<f64>, tau: &Vector3<f64>) -> Vector3<f64> {
        -self.coriolis(nu) * nu - self.damping(nu) * nu + tau
    }

    /// The momentum `M nu` (eq. 2), kg m/s, kg m/s, kg m²/s.
    pub fn momentum(&self, nu: &Vector3<f64>) -> Vector3<f64> {
        let c = &self.c;
        Vector3::new(
            c.m11 * nu[0],
            c.m22 * nu[1] + c.m23 * nu[2],
            c.m32 * nu[1] + c.m33 * nu[2],
        )
    }

    /// Earth-frame velocity `eta_dot = J(psi) nu` (eq. 1).
    pub fn eta_dot(&self, psi: f64, nu: &Vector3<f64>) -> Vector3<f64> {
        j(psi) * nu
    }

    /// Kinetic energy of the symmetric part of `M`, `nu^T (M + M^T)/4 nu`, J.
    ///
    /// `C(nu)` is skew-symmetric, so without thrust and disturbance this
    /// energy can change only through damping and the skew part of `M`.
    pub fn kinetic_energy(&self, nu: &Vector3<f64>) -> f64 {
        let m = self.mass_matrix();
        let sym = (m + m.transpose()) * 0.5;
        0.5 * nu.dot(&(sym * nu))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant() -> Plant {
        Plant::new(&VehicleParams::JUBILEE).unwrap()
    }

    #[test]
    fn coriolis_is_skew_symmetric() {
        let p = plant();
        let c = p.coriolis(&Vector3::new(1.2, -0.3, 0.4));
        assert_eq!(c + c.transpose(), Matrix3::zeros());
    }

    #[test]
    fn surge_at_rest_responds_to_thrust_over_m11() {
        let p = plant();
        let a = p.nu_dot(
            &Vector3::zeros(),
            &Vector3::new(10.0, 0.0, 0.0),
            &Vector3::zeros(),
        );
        assert!((a[0] - 10.0 / 40.17).abs() < 1e-15);
        assert_eq!((a[1], a[2]), (0.0, 0.0));
    }

    #[test]
    fn surge_terminal_speed_balances_drag() {
        // tau_u = d11 u + dn11 u^2 at u = 1 m/s: 2.12 + 7.41 = 9.53 N.
        let p = plant();
        let a = p.nu_dot(
            &Vector3::new(1.0, 0.0, 0.0),
            &Vector3::new(9.53, 0.0, 0.0),
            &Vector3::zeros(),
        );
        assert!(a.norm() < 1e-14, "{a}");
    }

    #[test]
    fn at_rest_in_the_water_it_drifts_with_the_current() {
        // nu = nu_c (nu_r = 0), no thrust, no disturbance, not turning:
        // no force acts, and the body-frame current does not change.
        let p = plant();
        let nu_c = [0.17, -0.09];
        let nu = Vector3::new(nu_c[0], nu_c[1], 0.0);
        let a = p.nu_dot_in_current(&nu, nu_c, &Vector3::zeros(), &Vector3::zeros());
        assert_eq!(a, Vector3::zeros());
    }

    #[test]
    fn current_acts_through_the_relative_velocity() {
        // In a current the forces are those of the relative velocity, plus
        // the turning of the current seen from the body (K4).
        let p = plant();
        let nu = Vector3::new(1.1, -0.2, 0.05);
        let nu_c = [0.15, 0.1];
        let tau = Vector3::new(9.0, 0.0, 0.4);
        let dis = Vector3::new(5.0, 5.0, 2.0);
        let a = p.nu_dot_in_current(&nu, nu_c, &tau, &dis);
        let nu_r = Vector3::new(1.1 - 0.15, -0.2 - 0.1, 0.05);
        let m = p.mass_matrix();
        let residual = m * (a - Vector3::new(0.05 * 0.1, -0.05 * 0.15, 0.0))
            - (-p.coriolis(&nu_r) * nu_r - p.damping(&nu_r) * nu_r + tau + dis);
        assert!(residual.norm() < 1e-12, "{residual}");
    }

    #[test]
    fn yaw_moment_with_coupled_inertia() {
        // Pure yaw moment at rest: [m22 m23; m32 m33] [v_dot r_dot] = [0 N].
        let p = plant();
        let n = 2.0;
        let a = p.nu_dot(
            &Vector3::zeros(),
            &Vector3::new(0.0, 0.0, n),
            &Vector3::zeros(),
        );
        let c = p.coefficients();
        let det = c.det_sway_yaw();
        assert!((a[1] - (-c.m23 * n / det)).abs() < 1e-15);
        assert!((a[2] - (c.m22 * n / det)).abs() < 1e-15);
    }
}
