//! The table of the AUV model's variables: one row per FMI variable, with
//! its value reference, type, causality, variability, unit, start value,
//! bounds and description. The names, units and descriptions of the vehicle
//! parameters, gains, thrusters, presets and controllers, and the names,
//! order and units of the outputs, come from the core (`auv_core`'s
//! `FIELDS`, `PRESETS`, `ControlMode`, `Outputs::FIELDS`; the rows are
//! built in `rows.rs`), so that adding one is one change there.
//! `modelDescription.xml` and `documentation/index.html` are generated from
//! this table (see [`crate::describe`]), and a test fails when the committed
//! `modelDescription/modelDescription.xml` drifts.

use auv_core::current::MAX_CURRENT_SPEED;
use auv_core::thruster::Thrusters;
use auv_core::waypoints::MAX_WAYPOINTS;
use auv_core::PathSample;

use super::choices::{CONTROLLERS, SCENARIOS};
use super::mission::SURVEY_TEXT;
use super::rows::*;
use super::units::{k_from_core, THRUST_COEFFICIENT};

use super::vr;
use fmi_layer::base::table::Var;
use fmi_layer::base::variable::{Causality, Value, Variability};

/// `modelIdentifier` and base name of the shared library.
pub const MODEL_IDENTIFIER: &str = "AuvTracking";

/// The GUID of this model interface; changes whenever the variables change.
pub const GUID: &str = "{77ab9f63-bc63-4fd5-9e23-f8fb13f96e63}";

/// Bounds of `k_thrust`, N/(rad/s)²: in the core's units about
/// [1.1e-12, 1.1] N/rpm², above the core's smallest accepted
/// [`auv_core::thruster::MIN_K`].
pub const K_THRUST_BOUNDS: (f64, f64) = (1e-10, 100.0);

use Causality::Parameter;
use Variability::{Fixed, Tunable};

/// Every variable, indexed by value reference (a `static`: a constant this
/// size would be copied where it is used).
pub static VARIABLES: [Var; vr::COUNT] = [
    choice("scenario", vr::SCENARIO, &SCENARIOS),
    choice("controller", vr::CONTROLLER, &CONTROLLERS),
    gain(0),
    gain(1),
    gain(2),
    gain(3),
    gain(4),
    boolean("exact_rates", vr::EXACT_RATES, Parameter, Fixed, Some(Value::Boolean(true)), "differentiate beta and gamma exactly in (19) (true) or hold them constant as the paper does (false)"),
    vehicle(0),
    vehicle(1),
    vehicle(2),
    vehicle(3),
    vehicle(4),
    vehicle(5),
    vehicle(6),
    vehicle(7),
    vehicle(8),
    vehicle(9),
    vehicle(10),
    vehicle(11),
    vehicle(12),
    vehicle(13),
    vehicle(14),
    vehicle(15),
    vehicle(16),
    vehicle(17),
    trajectory(0, vr::ACCEL),
    trajectory(1, vr::ACCEL_TIME),
    trajectory(2, vr::RADIUS),
    shown_in(trajectory(3, vr::RATE), "deg/s"),
    trajectory(4, vr::Y_OFFSET),
    trajectory(5, vr::AMPLITUDE),
    trajectory(6, vr::WAVENUMBER),
    thruster(0, "m", TH.lever, (0.001, 100.0), Thrusters::FIELDS[0].description),
    shown_in(thruster(1, THRUST_COEFFICIENT, k_from_core(TH.k), K_THRUST_BOUNDS, "thrust coefficient k of T = k n|n| with n in rad/s, N/(rad/s)^2 (default: 2.9 kgf at 1500 rpm = 50 pi rad/s)"), "N/rpm2"),
    thruster(2, "N", TH.max_thrust, (0.0, 1e6), Thrusters::FIELDS[2].description),
    boolean("saturate", vr::SATURATE, Parameter, Tunable, Some(Value::Boolean(false)), "clip each thrust to max_thrust (the paper does not)"),
    boolean("start_on_reference", vr::START_ON_REFERENCE, Parameter, Fixed, Some(Value::Boolean(true)), "start at rest with the transformed point on the reference (x = -m23/m22, y = 0, psi = 0); x0..r0 are then not used, and any of them set gets a warning from fmi2ExitInitializationMode"),
    within(fixed("x0", vr::INITIAL, "m", 0.0, "initial x (start_on_reference = false)"), -1e7, 1e7),
    within(fixed("y0", vr::INITIAL + 1, "m", 0.0, "initial y (start_on_reference = false)"), -1e7, 1e7),
    shown_in(within(fixed("psi0", vr::INITIAL + 2, "rad", 0.0, "initial heading (start_on_reference = false)"), -1000.0, 1000.0), "deg"),
    within(fixed("u0", vr::INITIAL + 3, "m/s", 0.0, "initial surge velocity (start_on_reference = false)"), -100.0, 100.0),
    within(fixed("v0", vr::INITIAL + 4, "m/s", 0.0, "initial sway velocity (start_on_reference = false)"), -100.0, 100.0),
    shown_in(within(fixed("r0", vr::INITIAL + 5, "rad/s", 0.0, "initial yaw rate (start_on_reference = false)"), -100.0, 100.0), "deg/s"),
    within(fixed("step", vr::STEP, "s", 0.01, "internal RK4 step; each doStep takes ceil(h / step) equal substeps"), 1e-6, 1.0),
    within(input("tau_dis_u", vr::TAU_DIS, "N", "body-frame disturbance force in surge (the paper's case: 5)"), -1e6, 1e6),
    within(input("tau_dis_v", vr::TAU_DIS + 1, "N", "body-frame disturbance force in sway (the paper's case: 5)"), -1e6, 1e6),
    within(input("tau_dis_r", vr::TAU_DIS + 2, "N.m", "body-frame disturbance moment in yaw (the paper's case: 2)"), -1e6, 1e6),
    within(input("tau_u_in", vr::TAU_U_IN, "N", "surge force commanded when controller = open_loop"), -1e6, 1e6),
    within(input("tau_r_in", vr::TAU_R_IN, "N.m", "yaw moment commanded when controller = open_loop"), -1e6, 1e6),
    observer(0, "1/s", (1e-3, 100.0)),
    observer(1, "N", (1e-3, 1e4)),
    observer(2, "N.m", (1e-3, 1e4)),
    output("x", "earth-frame position x (north)"),
    output("y", "earth-frame position y (east)"),
    shown_in(output("psi", "heading, continuous (not wrapped)"), "deg"),
    output("u", "surge velocity"),
    output("v", "sway velocity"),
    shown_in(output("r", "yaw rate"), "deg/s"),
    output("x_d", "reference x_d"),
    output("y_d", "reference y_d"),
    shown_in(output("psi_d", "path heading psi_d (eq. 14)"), "deg"),
    output("x_e", "tangential error of the transformed point (eq. 13)"),
    output("y_e", "cross-track error of the transformed point (eq. 13)"),
    shown_in(output("psi_e", "modified heading error psi - psi_d + delta (eq. 16)"), "deg"),
    shown_in(output("heading_error", "heading error psi - psi_d, wrapped to (-pi, pi]"), "deg"),
    output("pos_error", "position error sqrt(x_e^2 + y_e^2)"),
    output("tau_u", "surge force acting on the vehicle"),
    output("tau_r", "yaw moment acting on the vehicle"),
    shown_in(output("n_p", "port thruster speed"), "rpm"),
    shown_in(output("n_s", "starboard thruster speed"), "rpm"),
    shown_in(output("delta", "controller state delta (eq. 6)"), "deg"),
    output("D_r", "controller margin D_r (eq. 20); the step fails below 0.1; 0 when the law is not running (controller = open_loop)"),
    output("delta_den", "denominator of eq. (6); the step fails (model exchange: the derivatives are discarded) when |delta_den| < 1e-3 m/s unless eq. (6) is the 0/0 of a straight path (numerator within 1e-12 m/s2, |delta| within 1e-12 rad); 0 when the law is not running (controller = open_loop)"),
    output("tau_dis_u_hat", "the compensated law's estimate of tau_dis_u (its disturbance observer); 0 for the other controllers"),
    output("tau_dis_v_hat", "the compensated law's estimate of tau_dis_v; 0 for the other controllers"),
    output("tau_dis_r_hat", "the compensated law's estimate of tau_dis_r; 0 for the other controllers"),
    SATURATED,
    local("z_u", vr::Z, "N", "state of the compensated law's disturbance observer in surge (a model-exchange state; constant 0 for the other controllers)"),
    local("z_v", vr::Z + 1, "N", "state of the disturbance observer in sway (a model-exchange state)"),
    local("z_r", vr::Z + 2, "N.m", "state of the disturbance observer in yaw (a model-exchange state)"),
    local("der_x", vr::DERIVATIVE, "m/s", "time derivative of x"),
    local("der_y", vr::DERIVATIVE + 1, "m/s", "time derivative of y"),
    local("der_psi", vr::DERIVATIVE + 2, "rad/s", "time derivative of psi"),
    local("der_u", vr::DERIVATIVE + 3, "m/s2", "time derivative of u"),
    local("der_v", vr::DERIVATIVE + 4, "m/s2", "time derivative of v"),
    local("der_r", vr::DERIVATIVE + 5, "rad/s2", "time derivative of r"),
    local("der_delta", vr::DERIVATIVE + 6, "rad/s", "time derivative of delta (eq. 6)"),
    local("der_z_u", vr::DERIVATIVE + 7, "N/s", "time derivative of z_u"),
    local("der_z_v", vr::DERIVATIVE + 8, "N/s", "time derivative of z_v"),
    local("der_z_r", vr::DERIVATIVE + 9, "N.m/s", "time derivative of z_r"),
    within(current(0), 0.0, MAX_CURRENT_SPEED),
    shown_in(within(current(1), -1000.0, 1000.0), "deg"),
    observer(3, "1/s", (0.0, 100.0)),
    observer(4, "1/s", (0.0, 100.0)),
    output("u_r", "surge velocity relative to the water, u - u_c (u_c: the current along the bow)"),
    output("v_r", "sway velocity relative to the water, v - v_c (v_c: the current towards starboard)"),
    shown_in(output("crab_angle", "crab angle atan2(v, u): the course over ground less the heading; 0 at rest"), "deg"),
    output("current_x_hat", "the compensated law's estimate of the current's earth-frame velocity along x, its speed limited to 2 m/s; 0 for the other controllers"),
    output("current_y_hat", "the compensated law's estimate of the current's earth-frame velocity along y; 0 for the other controllers"),
    local("b_u", vr::EXTENSION, "N", "integral part of the compensated law's surge disturbance estimate (a model-exchange state; constant 0 for the other controllers and with K_int = 0)"),
    local("b_v", vr::EXTENSION + 1, "N", "integral part of the sway disturbance estimate (a model-exchange state)"),
    local("b_r", vr::EXTENSION + 2, "N.m", "integral part of the yaw disturbance estimate (a model-exchange state)"),
    local("c_x", vr::EXTENSION + 3, "m/s", "the compensated law's estimate of the current's x velocity before its speed is limited (a model-exchange state; constant 0 for the other controllers and with K_cur = 0)"),
    local("c_y", vr::EXTENSION + 4, "m/s", "the estimate of the current's y velocity before its speed is limited (a model-exchange state)"),
    local("der_b_u", vr::EXTENSION_DERIVATIVE, "N/s", "time derivative of b_u"),
    local("der_b_v", vr::EXTENSION_DERIVATIVE + 1, "N/s", "time derivative of b_v"),
    local("der_b_r", vr::EXTENSION_DERIVATIVE + 2, "N.m/s", "time derivative of b_r"),
    local("der_c_x", vr::EXTENSION_DERIVATIVE + 3, "m/s2", "time derivative of c_x"),
    local("der_c_y", vr::EXTENSION_DERIVATIVE + 4, "m/s2", "time derivative of c_y"),
    output("ubar_d", "reference speed ubar_d = |p'| (eq. 8)"),
    shown_in(output("rbar_d", "reference yaw rate rbar_d (eq. 8): the reference's speed times its signed curvature"), "deg/s"),
    trajectory(7, vr::CRUISE_SPEED),
    trajectory(8, vr::TURN_RADIUS),
    count("leg", vr::LEG, MAX_WAYPOINTS as i32 - 1, "the waypoint leg tracked, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into); 0 where the scenario has no waypoints"),
    text("waypoints", vr::WAYPOINTS, SURVEY_TEXT, "the waypoints of scenario = waypoints, in m: \"x1, y1; x2, y2; ...\", 2 to 64 points (default: the survey's)"),
    reference_input(0),
    reference_input(1),
    reference_input(2),
    reference_input(3),
    reference_input(4),
    reference_input(5),
    reference_input(6),
    reference_input(7),
    snap_input(0),
    snap_input(1),
    boolean("plant_own", vr::PLANT_OWN, Parameter, Fixed, Some(Value::Boolean(false)), "the plant moves with coefficients of its own, plant_m .. plant_N_rr, while the law and its observer keep m .. N_rr as their model (a model error); false: the plant is the law's model and plant_m .. plant_N_rr are not used"),
    plant(0),
    plant(1),
    plant(2),
    plant(3),
    plant(4),
    plant(5),
    plant(6),
    plant(7),
    plant(8),
    plant(9),
    plant(10),
    plant(11),
    plant(12),
    plant(13),
    plant(14),
    plant(15),
    plant(16),
    plant(17),
];

/// The names of the external reference's inputs, `PathSample::FIELDS`.
const REFERENCE_INPUTS: [&str; 8] = {
    let mut names = [""; 8];
    let mut i = 0;
    while i < names.len() {
        names[i] = PathSample::FIELDS[i].name;
        i += 1;
    }
    names
};

/// The open-loop thrust, then the external reference's inputs.
const THRUST_INPUTS: [&str; 10] = {
    let mut names = ["tau_u_in", "tau_r_in", "", "", "", "", "", "", "", ""];
    let mut i = 0;
    while i < REFERENCE_INPUTS.len() {
        names[2 + i] = REFERENCE_INPUTS[i];
        i += 1;
    }
    names
};

/// The inputs an output depends on directly (not through the states): the
/// thrust outputs on the open-loop thrust (when controller = open_loop)
/// and on the external reference (when scenario = external, through the
/// law), the velocities relative to the water on the current, the
/// reference's outputs, the law's errors and its margins on the external
/// reference. Not on the snap (sx_ref, sy_ref): the segment at its own
/// time is the inputs x_ref .. jy_ref themselves, and the snap acts only
/// over a co-simulation step, through the states.
pub fn direct_inputs(v: &Var) -> &'static [&'static str] {
    match v.name {
        "tau_u" | "tau_r" | "n_p" | "n_s" | "saturated" => &THRUST_INPUTS,
        "u_r" | "v_r" => &["current_speed", "current_direction"],
        "x_d" | "y_d" | "psi_d" | "ubar_d" | "rbar_d" | "x_e" | "y_e" | "psi_e"
        | "heading_error" | "pos_error" | "D_r" | "delta_den" => &REFERENCE_INPUTS,
        _ => &[],
    }
}

/// The variable with value reference `vr`, if any.
pub fn variable(vr: u32) -> Option<&'static Var> {
    VARIABLES.get(vr as usize)
}

#[cfg(test)]
#[path = "variables_tests.rs"]
mod tests;
