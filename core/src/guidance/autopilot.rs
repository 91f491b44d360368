//! Surge-speed and heading control for path following, by computed torque
//! on eq. (2).
//!
//! Surge and yaw are the two actuated degrees of freedom. With
//! `f(nu) = -C(nu) nu - D(nu) nu` (eq. 2) and `tau = [tau_u, 0, tau_r]`,
//! the surge row of eq. (2) and the yaw row of its inverse read
//!
//! ```text
//! u_dot = (f_u + tau_u) / m11
//! r_dot = (m22 (f_r + tau_r) - m32 f_v) / (m22 m33 - m23 m32)
//! ```
//!
//! so the autopilot asks for the accelerations
//!
//! ```text
//! a_u = u_d_dot - k_u (u - u_d) - k_ui z_u                               (A1)
//! a_r = r_d_dot - k_r (r - r_d) - k_psi ssa(psi - psi_d) - k_i z_psi     (A2)
//! z_u_dot = u - u_d,  z_psi_dot = ssa(psi - psi_d)                       (A3)
//! ```
//!
//! and solves the two rows for `tau_u` and `tau_r` (A4). The sway velocity
//! is left to its own dynamics, as in any underactuated heading autopilot.
//! `nu` is the velocity through the water (what a speed log or a DVL's
//! water track measures), in which eq. (2) holds in a current (K3 of
//! docs/current.md): computed over ground instead, the Munk moment
//! `(m22 - m11) u v` is cancelled at the wrong speed, and in a head
//! current of 0.2 m/s the heading loop then rings in a limit cycle of
//! metres across the line.
//! The gains place the closed loop's poles: a double pole at `-omega_u` in
//! surge and a triple pole at `-omega_psi` in heading; the integrals take
//! the part of a current or a disturbance that the model leaves out.

use nalgebra::Vector3;

use crate::controller::wrap_angle;
use crate::plant::Plant;

/// The autopilot's bandwidths, rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutopilotGains {
    /// Surge bandwidth `omega_u`: `k_u = 2 omega_u`, `k_ui = omega_u^2`.
    pub omega_u: f64,
    /// Heading bandwidth `omega_psi`: `k_psi = 3 omega_psi^2`,
    /// `k_r = 3 omega_psi`, `k_i = omega_psi^3`.
    pub omega_psi: f64,
}

/// What the autopilot is asked to hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setpoint {
    /// Surge speed `u_d`, m/s, and its rate, m/s².
    pub u_d: f64,
    /// Rate of `u_d`, m/s².
    pub u_d_dot: f64,
    /// Heading `psi_d`, rad.
    pub psi_d: f64,
    /// Yaw rate `r_d`, rad/s.
    pub r_d: f64,
    /// Yaw acceleration `r_d_dot`, rad/s².
    pub r_d_dot: f64,
}

/// The autopilot's output: the control forces and its integrals' rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutopilotOutput {
    /// Surge force `tau_u`, N.
    pub tau_u: f64,
    /// Yaw moment `tau_r`, N m.
    pub tau_r: f64,
    /// `z_u_dot = u - u_d`, m/s.
    pub z_u_rate: f64,
    /// `z_psi_dot = ssa(psi - psi_d)`, rad.
    pub z_psi_rate: f64,
}

/// (A1)-(A4) at heading `psi` (rad), velocity through the water `nu`
/// (m/s, m/s, rad/s) and
/// integrals `z_u` (m), `z_psi` (rad s), on the law's model `plant`.
pub fn autopilot(
    plant: &Plant,
    g: &AutopilotGains,
    sp: &Setpoint,
    psi: f64,
    nu: &Vector3<f64>,
    z_u: f64,
    z_psi: f64,
) -> AutopilotOutput {
    let c = plant.coefficients();
    let (wu, wp) = (g.omega_u, g.omega_psi);
    let e_u = nu[0] - sp.u_d;
    let e_psi = wrap_angle(psi - sp.psi_d);
    let a_u = sp.u_d_dot - 2.0 * wu * e_u - wu * wu * z_u; // (A1)
    let a_r =
        sp.r_d_dot - 3.0 * wp * (nu[2] - sp.r_d) - 3.0 * wp * wp * e_psi - wp * wp * wp * z_psi; // (A2)
    let f = plant.forces(nu, &Vector3::zeros());
    let det = c.det_sway_yaw();
    AutopilotOutput {
        tau_u: c.m11 * a_u - f[0],                        // (A4)
        tau_r: (det * a_r + c.m32 * f[1]) / c.m22 - f[2], // (A4)
        z_u_rate: e_u,                                    // (A3)
        z_psi_rate: e_psi,                                // (A3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::VehicleParams;

    #[test]
    fn the_plant_gets_the_accelerations_asked_for() {
        let plant = Plant::new(&VehicleParams::JUBILEE).unwrap();
        let g = AutopilotGains {
            omega_u: 0.3,
            omega_psi: 0.5,
        };
        let sp = Setpoint {
            u_d: 1.0,
            u_d_dot: 0.01,
            psi_d: 0.2,
            r_d: 0.05,
            r_d_dot: -0.002,
        };
        let nu = Vector3::new(0.8, 0.1, -0.02);
        let out = autopilot(&plant, &g, &sp, 0.1, &nu, 0.5, -0.3);
        let tau = Vector3::new(out.tau_u, 0.0, out.tau_r);
        let nu_dot = plant.nu_dot(&nu, &tau, &Vector3::zeros());
        let a_u = 0.01 - 0.6 * (0.8 - 1.0) - 0.09 * 0.5;
        let a_r = -0.002 - 1.5 * (-0.02 - 0.05) - 0.75 * (0.1 - 0.2) - 0.125 * -0.3;
        assert!((nu_dot[0] - a_u).abs() < 1e-14, "{}", nu_dot[0] - a_u);
        assert!((nu_dot[2] - a_r).abs() < 1e-14, "{}", nu_dot[2] - a_r);
        assert!((out.z_u_rate + 0.2).abs() < 1e-15);
        assert!((out.z_psi_rate + 0.1).abs() < 1e-15);
    }
}
