//! The path-following law: leg, line-of-sight guidance, reference filter
//! and autopilot in one evaluation, and the continuous states it adds to
//! the closed loop.

use nalgebra::Vector3;

use super::autopilot::{autopilot, AutopilotGains, Setpoint};
use super::leg::{Leg, LegErrors};
use super::los::{filter_acceleration, LosGains, LosLaw};
use crate::error::ParamError;
use crate::plant::Plant;

/// Time constant with which the surge setpoint settles on the cruise
/// speed at the end of its ramp, s.
pub const SPEED_SETTLE: f64 = 10.0;

/// A path-following law: which LOS law, its settings, the autopilot's and
/// the speed to hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathFollower {
    /// ALOS or ILOS.
    pub law: LosLaw,
    /// The guidance law's settings.
    pub los: LosGains,
    /// The autopilot's bandwidths.
    pub autopilot: AutopilotGains,
    /// Cruise speed, m/s.
    pub cruise_speed: f64,
    /// Largest rate of the surge setpoint, m/s² (its ramp from the start).
    pub accel: f64,
}

/// The law's continuous states, integrated with the plant's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FollowerState {
    /// The LOS law's own state: `beta_hat` (ALOS, rad) or `y_int` (ILOS, m).
    pub los: f64,
    /// Filtered heading `psi_d`, rad (not wrapped).
    pub psi_d: f64,
    /// Filtered yaw rate `r_d`, rad/s.
    pub r_d: f64,
    /// Surge setpoint `u_d`, m/s.
    pub u_d: f64,
    /// Integral of the surge error, m.
    pub z_u: f64,
    /// Integral of the heading error, rad s.
    pub z_psi: f64,
}

/// One evaluation of the law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FollowerOutput {
    /// Surge force, N.
    pub tau_u: f64,
    /// Yaw moment, N m.
    pub tau_r: f64,
    /// Time derivatives of the law's states.
    pub rates: FollowerState,
    /// The LOS law's heading reference `psi_ref`, rad.
    pub psi_ref: f64,
    /// The vehicle's errors to the leg, m.
    pub errors: LegErrors,
    /// The crab angle the law's state stands for, rad.
    pub crab_angle_hat: f64,
}

impl PathFollower {
    /// Checks the settings, naming the first at fault:
    /// - `lookahead` `Delta > 0`, finite;
    /// - `cruise_speed` `U` and `accel` `> 0`, finite;
    /// - `gamma_alos` in `[0, U / (4 Delta^2)]` and `kappa_ilos` in
    ///   `(0, U / 4]`: the bounds at which the cross-track error's
    ///   linearization, `y_e'' + (U / Delta) y_e' + U gamma y_e = 0` for
    ///   ALOS and `y_e'' + (U / Delta) y_e' + (U kappa / Delta^2) y_e = 0`
    ///   for ILOS, is critically damped; beyond them it rings, and with the
    ///   heading loop's lag it goes unstable;
    /// - the filter's rate bound `> 0` (infinite allowed), `beta_max` in
    ///   `(0, pi/2)`, the filter's and the autopilot's bandwidths `> 0`,
    ///   finite.
    pub fn validate(&self) -> Result<(), ParamError> {
        let g = &self.los;
        let positive = "must be finite and > 0";
        for (name, v) in [
            ("lookahead", g.lookahead),
            ("cruise_speed", self.cruise_speed),
            ("accel", self.accel),
            ("los_filter_omega", g.filter_omega),
            ("omega_u", self.autopilot.omega_u),
            ("omega_psi", self.autopilot.omega_psi),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::new(name, v, positive));
            }
        }
        let (u, d) = (self.cruise_speed, g.lookahead);
        if !(g.gamma >= 0.0 && g.gamma <= u / (4.0 * d * d)) {
            return Err(ParamError::new(
                "gamma_alos",
                g.gamma,
                "must be in [0, U / (4 Delta^2)] (cruise speed U, lookahead Delta)",
            ));
        }
        if self.law == LosLaw::Ilos && !(g.kappa > 0.0 && g.kappa <= u / 4.0) {
            return Err(ParamError::new(
                "kappa_ilos",
                g.kappa,
                "must be in (0, U / 4] (cruise speed U in m/s)",
            ));
        }
        if g.filter_rate_max.is_nan() || g.filter_rate_max <= 0.0 {
            return Err(ParamError::new(
                "los_filter_rate_max",
                g.filter_rate_max,
                "must be > 0 (infinite: no bound)",
            ));
        }
        if !(g.beta_max > 0.0 && g.beta_max < core::f64::consts::FRAC_PI_2) {
            return Err(ParamError::new(
                "beta_max",
                g.beta_max,
                "must be in (0, pi/2) rad",
            ));
        }
        Ok(())
    }

    /// The law's states at the start: the filter at the vehicle's heading
    /// and yaw rate, the surge setpoint at its speed through the water
    /// (`nu`, m/s, m/s, rad/s), the rest zero.
    pub fn initial_state(&self, psi: f64, nu: &Vector3<f64>) -> FollowerState {
        FollowerState {
            psi_d: psi,
            r_d: nu[2],
            u_d: nu[0],
            ..FollowerState::default()
        }
    }

    /// The law at pose `eta = [x, y, psi]` (m, m, rad) and velocity
    /// through the water `nu` (m/s, m/s, rad/s) on `leg`, with the law's
    /// model `plant`. Only the autopilot reads `nu`; the guidance needs
    /// the position alone.
    pub fn evaluate(
        &self,
        plant: &Plant,
        leg: &Leg,
        eta: [f64; 3],
        nu: &Vector3<f64>,
        s: &FollowerState,
    ) -> FollowerOutput {
        let errors = leg.errors([eta[0], eta[1]]);
        let cmd = self
            .law
            .command(&self.los, leg.angle(), errors.cross, s.los);
        let r_d_dot = filter_acceleration(
            self.los.filter_omega,
            self.los.filter_rate_max,
            cmd.psi_ref,
            s.psi_d,
            s.r_d,
        );
        let u_d_dot = ((self.cruise_speed - s.u_d) / SPEED_SETTLE).clamp(-self.accel, self.accel);
        let sp = Setpoint {
            u_d: s.u_d,
            u_d_dot,
            psi_d: s.psi_d,
            r_d: s.r_d,
            r_d_dot,
        };
        let out = autopilot(plant, &self.autopilot, &sp, eta[2], nu, s.z_u, s.z_psi);
        FollowerOutput {
            tau_u: out.tau_u,
            tau_r: out.tau_r,
            rates: FollowerState {
                los: cmd.state_rate,
                psi_d: s.r_d,
                r_d: r_d_dot,
                u_d: u_d_dot,
                z_u: out.z_u_rate,
                z_psi: out.z_psi_rate,
            },
            psi_ref: cmd.psi_ref,
            errors,
            crab_angle_hat: self.law.crab_angle(&self.los, s.los),
        }
    }
}

#[cfg(test)]
mod tests;
