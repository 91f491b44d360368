//! The outputs of a simulation at one instant, as the paper plots them:
//! [`Outputs`], their public names ([`Outputs::FIELDS`]), and
//! [`Simulation::outputs`], which reads them off the closed loop.

use crate::error::SimError;

use super::scenario::ControlMode;
use super::simulation::Simulation;

/// Every quantity the paper plots, at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Time, s.
    pub t: f64,
    /// Earth-frame position `x`, m.
    pub x: f64,
    /// Earth-frame position `y`, m.
    pub y: f64,
    /// Heading `psi`, rad (continuous, not wrapped).
    pub psi: f64,
    /// Surge velocity `u`, m/s.
    pub u: f64,
    /// Sway velocity `v`, m/s.
    pub v: f64,
    /// Yaw rate `r`, rad/s.
    pub r: f64,
    /// Reference `x_d`, m.
    pub x_d: f64,
    /// Reference `y_d`, m.
    pub y_d: f64,
    /// Path heading `psi_d` (eq. 14), rad.
    pub psi_d: f64,
    /// Tangential error `x_e` (eq. 13), m.
    pub x_e: f64,
    /// Cross-track error `y_e` (eq. 13), m.
    pub y_e: f64,
    /// Modified heading error `psi_e = psi - psi_d + delta` (eq. 16), rad.
    pub psi_e: f64,
    /// Heading error `psi - psi_d`, wrapped to (-pi, pi], rad.
    pub heading_error: f64,
    /// Position error `sqrt(x_e² + y_e²)` of the transformed point, m.
    pub pos_error: f64,
    /// Surge force acting on the plant, N.
    pub tau_u: f64,
    /// Yaw moment acting on the plant, N m.
    pub tau_r: f64,
    /// Port thruster speed, rpm.
    pub n_p: f64,
    /// Starboard thruster speed, rpm.
    pub n_s: f64,
    /// Whether a thruster is saturated.
    pub saturated: bool,
    /// Reference speed `ubar_d = |p'|` (eq. 8), m/s.
    pub ubar_d: f64,
    /// Reference yaw rate `rbar_d` (eq. 8), the reference's speed times its
    /// signed curvature, rad/s.
    pub rbar_d: f64,
    /// Controller state `delta` (eq. 6), rad.
    pub delta: f64,
    /// Margin `D_r` (eq. 20); NaN in open loop.
    pub d_r: f64,
    /// Denominator of eq. (6), m/s; NaN in open loop.
    pub delta_den: f64,
    /// Estimate of the body-frame disturbance `[X, Y, N]` by the observer
    /// of the compensated law (C1; the law uses it clipped, C4), N, N, N m;
    /// 0 in the other modes.
    pub tau_dis_hat: [f64; 3],
    /// Surge velocity relative to the water `u_r = u - u_c` (K2), m/s.
    pub u_r: f64,
    /// Sway velocity relative to the water `v_r = v - v_c` (K2), m/s.
    pub v_r: f64,
    /// Crab angle: course over ground less heading, `atan2(v, u)`, rad
    /// (0 at rest).
    pub crab_angle: f64,
    /// The compensated law's estimate of the current in the earth frame
    /// (C11), m/s; 0 in the other modes.
    pub current_hat: [f64; 2],
}

impl Outputs {
    /// Name and unit of each entry of [`Outputs::to_array`], in order. The
    /// names are those of the FMU's output variables (the paper's symbols);
    /// `saturated` is 1 or 0 and `D_r` is dimensionless.
    pub const FIELDS: [(&'static str, &'static str); 33] = [
        ("t", "s"),
        ("x", "m"),
        ("y", "m"),
        ("psi", "rad"),
        ("u", "m/s"),
        ("v", "m/s"),
        ("r", "rad/s"),
        ("x_d", "m"),
        ("y_d", "m"),
        ("psi_d", "rad"),
        ("x_e", "m"),
        ("y_e", "m"),
        ("psi_e", "rad"),
        ("heading_error", "rad"),
        ("pos_error", "m"),
        ("tau_u", "N"),
        ("tau_r", "N m"),
        ("n_p", "rpm"),
        ("n_s", "rpm"),
        ("delta", "rad"),
        ("D_r", "1"),
        ("delta_den", "m/s"),
        ("tau_dis_u_hat", "N"),
        ("tau_dis_v_hat", "N"),
        ("tau_dis_r_hat", "N m"),
        ("u_r", "m/s"),
        ("v_r", "m/s"),
        ("crab_angle", "rad"),
        ("current_x_hat", "m/s"),
        ("current_y_hat", "m/s"),
        ("ubar_d", "m/s"),
        ("rbar_d", "rad/s"),
        ("saturated", "1"),
    ];

    /// Every quantity as a number, in the order of [`Outputs::FIELDS`].
    pub fn to_array(&self) -> [f64; 33] {
        [
            self.t,
            self.x,
            self.y,
            self.psi,
            self.u,
            self.v,
            self.r,
            self.x_d,
            self.y_d,
            self.psi_d,
            self.x_e,
            self.y_e,
            self.psi_e,
            self.heading_error,
            self.pos_error,
            self.tau_u,
            self.tau_r,
            self.n_p,
            self.n_s,
            self.delta,
            self.d_r,
            self.delta_den,
            self.tau_dis_hat[0],
            self.tau_dis_hat[1],
            self.tau_dis_hat[2],
            self.u_r,
            self.v_r,
            self.crab_angle,
            self.current_hat[0],
            self.current_hat[1],
            self.ubar_d,
            self.rbar_d,
            if self.saturated { 1.0 } else { 0.0 },
        ]
    }
}

impl Simulation {
    /// The outputs at the current time and state.
    pub fn outputs(&self) -> Result<Outputs, SimError> {
        let t = self.time();
        let x = &self.x;
        let fresh;
        let e = match self.kept_at(t) {
            Some(kept) => kept.as_ref().map_err(|e| *e)?,
            None => {
                fresh = self.eval(t, &self.frame(t), x)?;
                &fresh
            }
        };
        let [x_e, y_e, heading_error, psi_e] = e.errors;
        let [d_r, delta_den] = e.margins;
        let (sp, cp) = libm::sincos(x[2]);
        let nu_c = crate::current::body(self.current_earth, sp, cp);
        Ok(Outputs {
            t,
            x: x[0],
            y: x[1],
            psi: x[2],
            u: x[3],
            v: x[4],
            r: x[5],
            x_d: e.reference[0],
            y_d: e.reference[1],
            psi_d: e.reference[2],
            ubar_d: e.reference[3],
            rbar_d: e.reference[4],
            x_e,
            y_e,
            psi_e,
            heading_error,
            pos_error: libm::hypot(x_e, y_e),
            tau_u: e.alloc.tau_u,
            tau_r: e.alloc.tau_r,
            n_p: e.alloc.n_p,
            n_s: e.alloc.n_s,
            saturated: e.alloc.saturated,
            delta: x[6],
            d_r,
            delta_den,
            tau_dis_hat: e.tau_hat,
            u_r: x[3] - nu_c[0],
            v_r: x[4] - nu_c[1],
            crab_angle: if x[3] == 0.0 && x[4] == 0.0 {
                0.0
            } else {
                libm::atan2(x[4], x[3])
            },
            current_hat: if self.scenario.mode == ControlMode::Compensated {
                crate::current::clamped([x[13], x[14]])
            } else {
                [0.0; 2]
            },
        })
    }
}
