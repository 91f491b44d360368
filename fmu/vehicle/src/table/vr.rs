//! Value references, by name. Those of the first release (0 to 90) never
//! move, since hosts connect by them: variables added since take new value
//! references after them (the current and the compensated law's extension
//! from [`CURRENT`] on).
#![allow(missing_docs)]

use auv_core::sim::STATE_LEN;
use auv_core::Outputs;

use super::text::same;

pub const SCENARIO: u32 = 0;
pub const CONTROLLER: u32 = 1;
/// First of the five gains, in the order of `Gains::FIELDS`.
pub const GAINS: u32 = 2;
pub const C1: u32 = 2;
pub const K2: u32 = 6;
pub const EXACT_RATES: u32 = 7;
/// First of the 18 vehicle parameters, in the order of
/// `VehicleParams::FIELDS`.
pub const VEHICLE: u32 = 8;
pub const ACCEL: u32 = 26;
pub const ACCEL_TIME: u32 = 27;
pub const RADIUS: u32 = 28;
pub const RATE: u32 = 29;
pub const Y_OFFSET: u32 = 30;
pub const AMPLITUDE: u32 = 31;
pub const WAVENUMBER: u32 = 32;
pub const LEVER: u32 = 33;
pub const K_THRUST: u32 = 34;
pub const MAX_THRUST: u32 = 35;
pub const SATURATE: u32 = 36;
pub const START_ON_REFERENCE: u32 = 37;
/// First of x0, y0, psi0, u0, v0, r0.
pub const INITIAL: u32 = 38;
pub const STEP: u32 = 44;
/// First of tau_dis_u, tau_dis_v, tau_dis_r.
pub const TAU_DIS: u32 = 45;
pub const TAU_U_IN: u32 = 48;
pub const TAU_R_IN: u32 = 49;
/// First of L_obs, dis_max_force, dis_max_moment, the first three of
/// `ObserverGains::FIELDS` (the other two from [`OBSERVER_EXT`]).
pub const OBSERVER: u32 = 50;
/// First output; the core's Real outputs up to tau_dis_r_hat run from
/// here in the order of [`OUTPUT_NAMES`], the later ones from
/// [`CURRENT_OUTPUT`] ([`OUTPUTS`] has them all).
pub const FIRST_OUTPUT: u32 = 53;
/// How many of the core's Real outputs have value references from
/// [`FIRST_OUTPUT`]: those of the first release, up to tau_dis_r_hat.
pub const FIRST_OUTPUTS: usize = 24;
pub const N_P: u32 = output("n_p");
pub const N_S: u32 = output("n_s");
pub const D_R: u32 = output("D_r");
pub const DELTA_DEN: u32 = output("delta_den");
/// First of the observer's estimates tau_dis_u_hat, _v_hat, _r_hat.
pub const ESTIMATE: u32 = output("tau_dis_u_hat");
/// The Boolean output, after the Real ones of the first release.
pub const SATURATED: u32 = FIRST_OUTPUT + FIRST_OUTPUTS as u32;
/// First of the observer's states z_u, z_v, z_r (locals).
pub const Z: u32 = 78;
/// First of the derivatives der_x .. der_z_r (locals) of the first ten
/// states; [`DERIVATIVES`] has them all.
pub const DERIVATIVE: u32 = 81;
/// current_speed, then current_direction, in the order of
/// `Current::FIELDS` (inputs).
pub const CURRENT: u32 = 91;
/// K_int, then K_cur: the last two of `ObserverGains::FIELDS`.
pub const OBSERVER_EXT: u32 = 93;
/// First of the core's Real outputs after tau_dis_r_hat: u_r, v_r,
/// crab_angle, current_x_hat, current_y_hat.
pub const CURRENT_OUTPUT: u32 = 95;
/// First of the compensated law's extension states b_u, b_v, b_r, c_x,
/// c_y (locals).
pub const EXTENSION: u32 = 100;
/// First of their derivatives der_b_u .. der_c_y (locals).
pub const EXTENSION_DERIVATIVE: u32 = 105;
/// First of the core's Real outputs after current_y_hat: ubar_d,
/// rbar_d.
pub const REFERENCE_OUTPUT: u32 = 110;
/// Number of the core's Real outputs from [`CURRENT_OUTPUT`] (u_r ..
/// current_y_hat); the ones after them run from [`REFERENCE_OUTPUT`].
pub const CURRENT_OUTPUTS: usize = 5;
/// The cruise speed of a waypoint mission (m/s).
pub const CRUISE_SPEED: u32 = 112;
/// The turn radius of a waypoint mission (m; 0: the model's default).
pub const TURN_RADIUS: u32 = 113;
/// The waypoint leg tracked (Integer output; 0 without waypoints).
pub const LEG: u32 = 114;
/// The points of the `waypoints` scenario (String parameter).
pub const WAYPOINTS: u32 = 115;
/// First of the external reference's inputs x_ref .. jy_ref, in the
/// order of `PathSample::FIELDS` (scenario = external).
pub const REFERENCE_INPUT: u32 = 116;
/// First of the external reference's snap inputs sx_ref, sy_ref, in
/// the order of `PathSample::SNAP_FIELDS` (scenario = external).
pub const SNAP_INPUT: u32 = 124;
/// The continuous states of model exchange, in the order of the core's
/// `State`: x, y, psi, u, v, r, delta, z_u, z_v, z_r, b_u, b_v, b_r,
/// c_x, c_y.
pub const STATES: [u32; STATE_LEN] = [
    FIRST_OUTPUT,
    FIRST_OUTPUT + 1,
    FIRST_OUTPUT + 2,
    FIRST_OUTPUT + 3,
    FIRST_OUTPUT + 4,
    FIRST_OUTPUT + 5,
    output("delta"),
    Z,
    Z + 1,
    Z + 2,
    EXTENSION,
    EXTENSION + 1,
    EXTENSION + 2,
    EXTENSION + 3,
    EXTENSION + 4,
];
/// The derivatives of [`STATES`], in their order.
pub const DERIVATIVES: [u32; STATE_LEN] = {
    let mut d = [0; STATE_LEN];
    let mut i = 0;
    while i < STATE_LEN {
        d[i] = if i < 10 {
            DERIVATIVE + i as u32
        } else {
            EXTENSION_DERIVATIVE + (i - 10) as u32
        };
        i += 1;
    }
    d
};
/// Whether the plant has coefficients of its own (Boolean parameter).
pub const PLANT_OWN: u32 = 126;
/// First of the 18 plant-only coefficients plant_m .. plant_N_rr, in
/// the order of `VehicleParams::FIELDS`.
pub const PLANT: u32 = 127;
/// Number of variables.
pub const COUNT: usize = 145;
/// Value reference of the independent variable `time` (FMI 3.0
/// declares it; FMI 2.0 does not): far above the table's, which grows
/// at its end. `fmi3GetFloat64` reads it (the model's time, s); it
/// cannot be set.
pub const TIME: u32 = 10_000;

/// Value references of the core's Real outputs, in the order of
/// [`OUTPUT_NAMES`].
pub const OUTPUTS: [u32; OUTPUT_NAMES.len()] = {
    let mut v = [0; OUTPUT_NAMES.len()];
    let mut i = 0;
    while i < v.len() {
        v[i] = if i < FIRST_OUTPUTS {
            FIRST_OUTPUT + i as u32
        } else if i < FIRST_OUTPUTS + CURRENT_OUTPUTS {
            CURRENT_OUTPUT + (i - FIRST_OUTPUTS) as u32
        } else {
            REFERENCE_OUTPUT + (i - FIRST_OUTPUTS - CURRENT_OUTPUTS) as u32
        };
        i += 1;
    }
    v
};

/// Value reference of observer parameter `i` of
/// `ObserverGains::FIELDS`.
pub const fn observer(i: usize) -> u32 {
    if i < 3 {
        OBSERVER + i as u32
    } else {
        OBSERVER_EXT + (i - 3) as u32
    }
}

/// Value reference of the core's Real output `name`, one of
/// [`OUTPUT_NAMES`]; any other name fails the build.
pub const fn output(name: &str) -> u32 {
    OUTPUTS[output_position(name)]
}

/// Position of the core's Real output `name` in
/// [`OUTPUT_NAMES`]; any other name fails the build.
pub const fn output_position(name: &str) -> usize {
    let mut i = 0;
    while i < OUTPUT_NAMES.len() {
        if same(OUTPUT_NAMES[i], name) {
            return i;
        }
        i += 1;
    }
    panic!("not a Real output of the core (Outputs::FIELDS)")
}

// The outputs of the first release end where they always did, and the
// later ones end where the extension's states begin.
const _: () = assert!(output_position("tau_dis_r_hat") + 1 == FIRST_OUTPUTS);
const _: () = assert!(CURRENT_OUTPUT as usize + CURRENT_OUTPUTS == EXTENSION as usize);
const _: () = assert!(output_position("current_y_hat") + 1 == FIRST_OUTPUTS + CURRENT_OUTPUTS);
const _: () = assert!(
    REFERENCE_OUTPUT as usize + OUTPUT_NAMES.len() - FIRST_OUTPUTS - CURRENT_OUTPUTS
        == CRUISE_SPEED as usize
);

/// Number of Real outputs: the core's output fields but `t` and
/// `saturated`.
const N_REAL_OUTPUTS: usize = Outputs::FIELDS.len() - 2;

/// The core's Real outputs ([`Outputs::FIELDS`] after `t`, up to
/// `saturated`, which is the FMU's one Boolean output [`SATURATED`]),
/// in the core's order; their value references are [`OUTPUTS`].
pub const OUTPUT_NAMES: [&str; N_REAL_OUTPUTS] = {
    assert!(same(Outputs::FIELDS[0].0, "t"));
    assert!(same(Outputs::FIELDS[N_REAL_OUTPUTS + 1].0, "saturated"));
    let mut names = [""; N_REAL_OUTPUTS];
    let mut i = 0;
    while i < N_REAL_OUTPUTS {
        names[i] = Outputs::FIELDS[1 + i].0;
        i += 1;
    }
    names
};
