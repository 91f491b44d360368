//! The quantities of the law that depend on the vehicle only, derived once
//! from its coefficients, and the primary controls of eq. (12) they serve.

use nalgebra::Vector3;

use crate::params::Coefficients;

/// The quantities of the law that depend on the vehicle only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct VehicleConstants {
    /// The coefficients the rest is derived from.
    pub(super) coeffs: Coefficients,
    /// `alpha = m11/m22` (eq. 9).
    pub(super) alpha: f64,
    /// `eps = m23/m22` (eq. 10), m.
    pub(super) eps: f64,
    /// `beta = beta0 + beta_v |v|` (eq. 9): `d22/m22` (1/s), `dn22/m22`
    /// (1/m).
    pub(super) beta0: f64,
    pub(super) beta_v: f64,
    /// `gamma = gamma0 + gamma_v |v| - gamma_r |r|` (eq. 9):
    /// `d22 m23/m22² - d23/m22` (m/s), `dn22 m23/m22²` (1),
    /// `dn23/m22` (m).
    pub(super) gamma0: f64,
    pub(super) gamma_v: f64,
    pub(super) gamma_r: f64,
    /// `(m23 + m32)/2` (eq. 12), kg m.
    m_sum_half: f64,
    /// `1/m22` (1/kg) and `m32/m22` (m), for the compensated law (C6b, C7,
    /// C9).
    pub(super) inv_m22: f64,
    pub(super) m32_m22: f64,
    /// The yaw moment of eq. (12) divided through by `m22`:
    /// `(m22 m33 - m23 m32)/m22` (kg m²) multiplies `taubar_r`, and
    /// `(m11 m22 - m22²)`, `(m11 m32 - m22 (m23 + m32)/2)`,
    /// `(m32 d22 - m22 d32)`, `(m22 d33 - m32 d23)`, `(m32 dn22 - m22 dn32)`,
    /// `(m22 dn33 - m32 dn23)`, each over `m22` (kg, kg m, kg m/s,
    /// kg m²/s, kg, kg m²), multiply `u v`, `u r`, `v`, `r`, `|v| v`,
    /// `|r| r`.
    det: f64,
    k_uv: f64,
    k_ur: f64,
    k_v: f64,
    k_r: f64,
    k_vv: f64,
    k_rr: f64,
}

impl VehicleConstants {
    /// The constants of the vehicle with coefficients `c`.
    pub(super) fn new(c: &Coefficients) -> Self {
        let m_sum_half = (c.m23 + c.m32) / 2.0;
        let m22sq = c.m22 * c.m22;
        Self {
            coeffs: *c,
            alpha: c.alpha(),
            eps: c.eps(),
            beta0: c.d22 / c.m22,
            beta_v: c.dn22 / c.m22,
            gamma0: c.d22 * c.m23 / m22sq - c.d23 / c.m22,
            gamma_v: c.dn22 * c.m23 / m22sq,
            gamma_r: c.dn23 / c.m22,
            m_sum_half,
            inv_m22: 1.0 / c.m22,
            m32_m22: c.m32 / c.m22,
            det: c.det_sway_yaw() / c.m22,
            k_uv: (c.m11 * c.m22 - m22sq) / c.m22,
            k_ur: (c.m11 * c.m32 - c.m22 * m_sum_half) / c.m22,
            k_v: (c.m32 * c.d22 - c.m22 * c.d32) / c.m22,
            k_r: (c.m22 * c.d33 - c.m32 * c.d23) / c.m22,
            k_vv: (c.m32 * c.dn22 - c.m22 * c.dn32) / c.m22,
            k_rr: (c.m22 * c.dn33 - c.m32 * c.dn23) / c.m22,
        }
    }

    /// Primary controls of eq. (12), `(tau_u, tau_r)` in N and N m.
    #[inline(always)]
    pub(super) fn primary_controls(
        &self,
        nu: &Vector3<f64>,
        taubar_u: f64,
        taubar_r: f64,
    ) -> (f64, f64) {
        let c = &self.coeffs;
        let (u, v, r) = (nu[0], nu[1], nu[2]);
        let (au, av, ar) = (libm::fabs(u), libm::fabs(v), libm::fabs(r));
        let tau_u = c.m11 * taubar_u - c.m22 * v * r + c.d11 * u + c.dn11 * au * u
            - self.m_sum_half * r * r;
        let tau_r = self.det * taubar_r
            - (self.k_uv * u * v + self.k_ur * u * r + self.k_v * v - self.k_r * r
                + self.k_vv * av * v
                - self.k_rr * ar * r);
        (tau_u, tau_r)
    }
}
