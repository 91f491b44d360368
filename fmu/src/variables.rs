//! The table of model variables: one row per FMI variable, with its value
//! reference, type, causality, variability, unit, start value and
//! description. `modelDescription.xml` and `documentation/index.html` are
//! generated from this table (see [`crate::xml`]), and a test fails when the
//! committed `modelDescription/modelDescription.xml` drifts from it.

use auv_core::thruster::Thrusters;
use auv_core::{Gains, Trajectory, VehicleParams};

/// Base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer holding an item of the named enumeration type.
    Enumeration(&'static str),
    /// fmi2Boolean.
    Boolean,
}

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization (fixed) or between steps (tunable).
    Parameter,
    /// Set by the master between steps.
    Input,
    /// Computed by the FMU.
    Output,
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// May change between steps.
    Tunable,
    /// Continuous-time.
    Continuous,
    /// Changes only at communication points.
    Discrete,
}

/// Start value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// A Real start value.
    Real(f64),
    /// An enumeration item.
    Int(i32),
    /// A Boolean start value.
    Bool(bool),
    /// Outputs have none (initial = "calculated").
    None,
}

/// One model variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    /// Name in the model description.
    pub name: &'static str,
    /// Value reference (equal to the row's index in [`VARIABLES`]).
    pub vr: u32,
    /// Base type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit name from [`UNITS`], if any.
    pub unit: Option<&'static str>,
    /// Start value.
    pub start: Start,
    /// Lower bound, if any (values below are refused).
    pub min: Option<f64>,
    /// Upper bound, if any (values above are refused).
    pub max: Option<f64>,
    /// Description.
    pub description: &'static str,
}

/// Items of the `Scenario` enumeration: (name, value, description).
pub const SCENARIO_ITEMS: [(&str, i32, &str); 5] = [
    (
        "circle",
        1,
        "acceleration phase, then circle of radius R at rate w (defaults: 25 m, 0.04 rad/s, 1 m/s)",
    ),
    (
        "sinusoid",
        2,
        "acceleration phase, then y_d = A sin(k q) (defaults: 10 m, 0.032 rad/s)",
    ),
    (
        "circle_as_printed",
        3,
        "the paper's circle as printed: 25 sin(0.08 q) + 25, 25 cos(0.08 q) - 2",
    ),
    (
        "sinusoid_as_printed",
        4,
        "the paper's sinusoid as printed: 10 sin(0.32 q)",
    ),
    (
        "straight",
        5,
        "acceleration phase, then a straight line at the speed reached",
    ),
];

/// Items of the `Controller` enumeration.
pub const CONTROLLER_ITEMS: [(&str, i32, &str); 2] = [
    (
        "backstepping",
        1,
        "the backstepping tracking law, eqs. (6)-(20)",
    ),
    ("open_loop", 2, "tau_u = tau_u_in, tau_r = tau_r_in"),
];

/// A unit: (name, SI base-unit exponents of kg, m, s, rad, factor to the
/// base units, optional display unit with its factor).
pub type Unit = (&'static str, [i32; 4], f64, Option<(&'static str, f64)>);

/// Units of the model description.
pub const UNITS: [Unit; 18] = [
    ("m", [0, 1, 0, 0], 1.0, None),
    (
        "rad",
        [0, 0, 0, 1],
        1.0,
        Some(("deg", 57.295_779_513_082_32)),
    ),
    ("s", [0, 0, 1, 0], 1.0, None),
    ("m/s", [0, 1, -1, 0], 1.0, None),
    ("m/s2", [0, 1, -2, 0], 1.0, None),
    (
        "rad/s",
        [0, 0, -1, 1],
        1.0,
        Some(("deg/s", 57.295_779_513_082_32)),
    ),
    ("1/s", [0, 0, -1, 0], 1.0, None),
    ("1/m", [0, -1, 0, 0], 1.0, None),
    ("N", [1, 1, -2, 0], 1.0, None),
    ("N.m", [1, 2, -2, 0], 1.0, None),
    ("kg", [1, 0, 0, 0], 1.0, None),
    ("kg.m", [1, 1, 0, 0], 1.0, None),
    ("kg.m2", [1, 2, 0, 0], 1.0, None),
    ("kg/s", [1, 0, -1, 0], 1.0, None),
    ("kg/m", [1, -1, 0, 0], 1.0, None),
    ("kg.m/s", [1, 1, -1, 0], 1.0, None),
    ("kg.m2/s", [1, 2, -1, 0], 1.0, None),
    ("rpm", [0, 0, -1, 1], core::f64::consts::PI / 30.0, None),
];

/// Value references, by name.
#[allow(missing_docs)]
pub mod vr {
    pub const SCENARIO: u32 = 0;
    pub const CONTROLLER: u32 = 1;
    pub const C1: u32 = 2;
    pub const C2: u32 = 3;
    pub const C3: u32 = 4;
    pub const K1: u32 = 5;
    pub const K2: u32 = 6;
    pub const EXACT_RATES: u32 = 7;
    /// First of the 18 vehicle parameters, in the order of
    /// `VehicleParams::named`.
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
    /// First output; outputs run to [`LAST_OUTPUT`] in the order of
    /// [`super::OUTPUT_NAMES`].
    pub const FIRST_OUTPUT: u32 = 50;
    pub const SATURATED: u32 = 71;
    pub const LAST_OUTPUT: u32 = 71;
    /// Number of variables.
    pub const COUNT: usize = 72;
}

/// Real outputs in value-reference order from [`vr::FIRST_OUTPUT`].
pub const OUTPUT_NAMES: [&str; 21] = [
    "x",
    "y",
    "psi",
    "u",
    "v",
    "r",
    "x_d",
    "y_d",
    "psi_d",
    "x_e",
    "y_e",
    "psi_e",
    "heading_error",
    "pos_error",
    "tau_u",
    "tau_r",
    "n_p",
    "n_s",
    "delta",
    "D_r",
    "delta_den",
];

const fn param(
    name: &'static str,
    vr: u32,
    unit: Option<&'static str>,
    start: f64,
    variability: Variability,
    description: &'static str,
) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Real,
        causality: Causality::Parameter,
        variability,
        unit,
        start: Start::Real(start),
        min: None,
        max: None,
        description,
    }
}

const fn fixed(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    start: f64,
    d: &'static str,
) -> Var {
    param(name, vr, Some(unit), start, Variability::Fixed, d)
}

/// Bounds `[lo, hi]`: generous physical limits, so that a mistyped or
/// hostile value is refused with a message instead of driving the model
/// far outside anything it was built for.
const fn within(mut v: Var, lo: f64, hi: f64) -> Var {
    v.min = Some(lo);
    v.max = Some(hi);
    v
}

const fn input(name: &'static str, vr: u32, unit: &'static str, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit: Some(unit),
        start: Start::Real(0.0),
        min: None,
        max: None,
        description: d,
    }
}

const fn output(name: &'static str, vr: u32, unit: Option<&'static str>, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit,
        start: Start::None,
        min: None,
        max: None,
        description: d,
    }
}

const fn boolean(
    name: &'static str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    start: Start,
    d: &'static str,
) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Boolean,
        causality,
        variability,
        unit: None,
        start,
        min: None,
        max: None,
        description: d,
    }
}

const V: VehicleParams = VehicleParams::JUBILEE;
const G: Gains = Gains::DEFAULT;
const TH: Thrusters = Thrusters::JUBILEE;
const TR: Trajectory = Trajectory::CIRCLE;
use Variability::{Fixed, Tunable};

/// Every variable, indexed by value reference.
pub const VARIABLES: [Var; vr::COUNT] = [
    Var {
        name: "scenario",
        vr: vr::SCENARIO,
        kind: Kind::Enumeration("Scenario"),
        causality: Causality::Parameter,
        variability: Fixed,
        unit: None,
        start: Start::Int(1),
        min: None,
        max: None,
        description: "reference trajectory",
    },
    Var {
        name: "controller",
        vr: vr::CONTROLLER,
        kind: Kind::Enumeration("Controller"),
        causality: Causality::Parameter,
        variability: Fixed,
        unit: None,
        start: Start::Int(1),
        min: None,
        max: None,
        description: "who sets tau_u and tau_r",
    },
    within(param("C1", vr::C1, Some("rad/s"), G.c1, Tunable, "gain C1 on the heading error in alpha_r (eq. 20)"), 0.0, 1000.0),
    within(param("C2", vr::C2, Some("1/s"), G.c2, Tunable, "gain C2 on the surge error u_e (eq. 19)"), 0.0, 1000.0),
    within(param("C3", vr::C3, Some("1/s"), G.c3, Tunable, "gain C3 on the yaw-rate error r_e (eq. 19)"), 0.0, 1000.0),
    within(param("K1", vr::K1, Some("1/s"), G.k1, Tunable, "gain K1 on the along-track error x_e (eq. 20)"), 0.0, 1000.0),
    within(param("K2", vr::K2, Some("1/m"), G.k2, Tunable, "gain K2 on the cross-track error z1 (eq. 20); the paper prints 2, which makes D_r cross zero near 0.76 m/s"), 0.0, 1000.0),
    boolean("exact_rates", vr::EXACT_RATES, Causality::Parameter, Fixed, Start::Bool(true), "differentiate beta and gamma exactly in (19) (true) or hold them constant as the paper does (false)"),
    within(fixed("m", vr::VEHICLE, "kg", V.m, "mass (Table II)"), 0.0, 1e6),
    within(fixed("Iz", vr::VEHICLE + 1, "kg.m2", V.iz, "yaw moment of inertia (Table II)"), 0.0, 1e6),
    within(fixed("xg", vr::VEHICLE + 2, "m", V.xg, "longitudinal position of the centre of gravity (not in the paper; 0)"), -100.0, 100.0),
    within(fixed("X_udot", vr::VEHICLE + 3, "kg", V.x_udot, "added mass in surge, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("Y_vdot", vr::VEHICLE + 4, "kg", V.y_vdot, "added mass in sway, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("Y_rdot", vr::VEHICLE + 5, "kg.m", V.y_rdot, "added mass, sway force from yaw acceleration (Table II, kg.m/rad)"), -1e6, 1e6),
    within(fixed("N_vdot", vr::VEHICLE + 6, "kg.m", V.n_vdot, "added inertia, yaw moment from sway acceleration (Table II)"), -1e6, 1e6),
    within(fixed("N_rdot", vr::VEHICLE + 7, "kg.m2", V.n_rdot, "added inertia in yaw, SNAME sign (Table II, kg.m2/rad)"), -1e6, 1e6),
    within(fixed("X_u", vr::VEHICLE + 8, "kg/s", V.x_u, "surge linear drag, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("X_uu", vr::VEHICLE + 9, "kg/m", V.x_uu, "surge quadratic drag X_u|u|, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("Y_v", vr::VEHICLE + 10, "kg/s", V.y_v, "sway linear drag, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("Y_r", vr::VEHICLE + 11, "kg.m/s", V.y_r, "sway force from yaw rate (Table II)"), -1e6, 1e6),
    within(fixed("Y_vv", vr::VEHICLE + 12, "kg/m", V.y_vv, "sway quadratic drag Y_v|v|, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("Y_rr", vr::VEHICLE + 13, "kg.m", V.y_rr, "sway quadratic force Y_r|r| (Table II, kg.m/rad2)"), -1e6, 1e6),
    within(fixed("N_v", vr::VEHICLE + 14, "kg.m/s", V.n_v, "yaw moment from sway velocity (Table II)"), -1e6, 1e6),
    within(fixed("N_r", vr::VEHICLE + 15, "kg.m2/s", V.n_r, "yaw linear drag, SNAME sign (Table II)"), -1e6, 1e6),
    within(fixed("N_vv", vr::VEHICLE + 16, "kg", V.n_vv, "yaw quadratic moment N_v|v| (Table II)"), -1e6, 1e6),
    within(fixed("N_rr", vr::VEHICLE + 17, "kg.m2", V.n_rr, "yaw quadratic drag N_r|r|, SNAME sign (Table II, kg.m2/rad2)"), -1e6, 1e6),
    within(fixed("accel", vr::ACCEL, "m/s2", TR.accel, "acceleration of the start phase, x_d = accel s^2 / 2"), 0.0, 100.0),
    within(fixed("accel_time", vr::ACCEL_TIME, "s", TR.accel_time, "length of the acceleration phase"), 0.0, 1e6),
    within(fixed("radius", vr::RADIUS, "m", 25.0, "circle radius R (scenario = circle)"), 0.0, 1e6),
    within(fixed("rate", vr::RATE, "rad/s", 0.04, "circle angular rate w (scenario = circle); positive turns towards -y"), -100.0, 100.0),
    within(fixed("y_offset", vr::Y_OFFSET, "m", 25.0, "offset subtracted from y_d of the circle (scenario = circle); R keeps it continuous"), -1e6, 1e6),
    within(fixed("amplitude", vr::AMPLITUDE, "m", 10.0, "sinusoid amplitude A (scenario = sinusoid)"), -1e6, 1e6),
    within(fixed("wavenumber", vr::WAVENUMBER, "rad/s", 0.032, "sinusoid phase rate k in q = s - accel_time (scenario = sinusoid)"), -100.0, 100.0),
    within(fixed("lever", vr::LEVER, "m", TH.lever, "half the lateral distance between the thrusters (assumed; not in the paper)"), 0.001, 100.0),
    within(param("k_thrust", vr::K_THRUST, None, TH.k, Fixed, "thrust coefficient k of T = k n|n| in N/rpm^2 (default: 2.9 kgf at 1500 rpm)"), 1e-12, 1.0),
    within(fixed("max_thrust", vr::MAX_THRUST, "N", TH.max_thrust, "largest thrust of one thruster when saturation is on (2.9 kgf)"), 0.0, 1e6),
    boolean("saturate", vr::SATURATE, Causality::Parameter, Tunable, Start::Bool(false), "clip each thrust to max_thrust (the paper does not)"),
    boolean("start_on_reference", vr::START_ON_REFERENCE, Causality::Parameter, Fixed, Start::Bool(true), "start at rest with the transformed point on the reference (x = -m23/m22, y = 0, psi = 0), ignoring x0..r0"),
    within(fixed("x0", vr::INITIAL, "m", 0.0, "initial x (start_on_reference = false)"), -1e7, 1e7),
    within(fixed("y0", vr::INITIAL + 1, "m", 0.0, "initial y (start_on_reference = false)"), -1e7, 1e7),
    within(fixed("psi0", vr::INITIAL + 2, "rad", 0.0, "initial heading (start_on_reference = false)"), -1000.0, 1000.0),
    within(fixed("u0", vr::INITIAL + 3, "m/s", 0.0, "initial surge velocity (start_on_reference = false)"), -100.0, 100.0),
    within(fixed("v0", vr::INITIAL + 4, "m/s", 0.0, "initial sway velocity (start_on_reference = false)"), -100.0, 100.0),
    within(fixed("r0", vr::INITIAL + 5, "rad/s", 0.0, "initial yaw rate (start_on_reference = false)"), -100.0, 100.0),
    within(fixed("step", vr::STEP, "s", 0.01, "internal RK4 step; each doStep takes ceil(h / step) equal substeps"), 1e-6, 1.0),
    within(input("tau_dis_u", vr::TAU_DIS, "N", "body-frame disturbance force in surge (the paper's case: 5)"), -1e6, 1e6),
    within(input("tau_dis_v", vr::TAU_DIS + 1, "N", "body-frame disturbance force in sway (the paper's case: 5)"), -1e6, 1e6),
    within(input("tau_dis_r", vr::TAU_DIS + 2, "N.m", "body-frame disturbance moment in yaw (the paper's case: 2)"), -1e6, 1e6),
    within(input("tau_u_in", vr::TAU_U_IN, "N", "surge force commanded when controller = open_loop"), -1e6, 1e6),
    within(input("tau_r_in", vr::TAU_R_IN, "N.m", "yaw moment commanded when controller = open_loop"), -1e6, 1e6),
    output("x", vr::FIRST_OUTPUT, Some("m"), "earth-frame position x (north)"),
    output("y", vr::FIRST_OUTPUT + 1, Some("m"), "earth-frame position y (east)"),
    output("psi", vr::FIRST_OUTPUT + 2, Some("rad"), "heading, continuous (not wrapped)"),
    output("u", vr::FIRST_OUTPUT + 3, Some("m/s"), "surge velocity"),
    output("v", vr::FIRST_OUTPUT + 4, Some("m/s"), "sway velocity"),
    output("r", vr::FIRST_OUTPUT + 5, Some("rad/s"), "yaw rate"),
    output("x_d", vr::FIRST_OUTPUT + 6, Some("m"), "reference x_d"),
    output("y_d", vr::FIRST_OUTPUT + 7, Some("m"), "reference y_d"),
    output("psi_d", vr::FIRST_OUTPUT + 8, Some("rad"), "path heading psi_d (eq. 14)"),
    output("x_e", vr::FIRST_OUTPUT + 9, Some("m"), "tangential error of the transformed point (eq. 13)"),
    output("y_e", vr::FIRST_OUTPUT + 10, Some("m"), "cross-track error of the transformed point (eq. 13)"),
    output("psi_e", vr::FIRST_OUTPUT + 11, Some("rad"), "modified heading error psi - psi_d + delta (eq. 16)"),
    output("heading_error", vr::FIRST_OUTPUT + 12, Some("rad"), "heading error psi - psi_d, wrapped to (-pi, pi]"),
    output("pos_error", vr::FIRST_OUTPUT + 13, Some("m"), "position error sqrt(x_e^2 + y_e^2)"),
    output("tau_u", vr::FIRST_OUTPUT + 14, Some("N"), "surge force acting on the vehicle"),
    output("tau_r", vr::FIRST_OUTPUT + 15, Some("N.m"), "yaw moment acting on the vehicle"),
    output("n_p", vr::FIRST_OUTPUT + 16, Some("rpm"), "port thruster speed"),
    output("n_s", vr::FIRST_OUTPUT + 17, Some("rpm"), "starboard thruster speed"),
    output("delta", vr::FIRST_OUTPUT + 18, Some("rad"), "controller state delta (eq. 6)"),
    output("D_r", vr::FIRST_OUTPUT + 19, None, "controller margin D_r (eq. 20); the step fails below 0.1; NaN in open loop"),
    output("delta_den", vr::FIRST_OUTPUT + 20, Some("m/s"), "denominator of eq. (6); NaN in open loop"),
    Var {
        name: "saturated",
        vr: vr::SATURATED,
        kind: Kind::Boolean,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: None,
        start: Start::None,
        min: None,
        max: None,
        description: "a thruster is at max_thrust",
    },
];

/// Whether an output depends directly on the open-loop inputs (the thrust
/// outputs do when controller = open_loop).
pub fn feeds_through(v: &Var) -> bool {
    matches!(v.name, "tau_u" | "tau_r" | "n_p" | "n_s" | "saturated")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_indices_and_names_unique() {
        for (i, v) in VARIABLES.iter().enumerate() {
            assert_eq!(v.vr as usize, i, "{}", v.name);
            assert_eq!(
                VARIABLES.iter().filter(|w| w.name == v.name).count(),
                1,
                "{}",
                v.name
            );
            if let Some(u) = v.unit {
                assert!(UNITS.iter().any(|(n, ..)| *n == u), "unit {u}");
            }
        }
        for (i, name) in OUTPUT_NAMES.iter().enumerate() {
            assert_eq!(VARIABLES[vr::FIRST_OUTPUT as usize + i].name, *name);
        }
        assert_eq!(
            vr::FIRST_OUTPUT as usize + OUTPUT_NAMES.len(),
            vr::SATURATED as usize
        );
        // The Real outputs are the core's output fields after `t`.
        let core: Vec<&str> = auv_core::Outputs::FIELDS.iter().map(|(n, _)| *n).collect();
        assert_eq!(&core[1..1 + OUTPUT_NAMES.len()], &OUTPUT_NAMES[..]);
        assert_eq!(core.last(), Some(&"saturated"));
    }

    #[test]
    fn bounds_hold_the_start_values_and_the_core_limits() {
        for v in &VARIABLES {
            if let (Start::Real(x), Some(lo), Some(hi)) = (v.start, v.min, v.max) {
                assert!(lo <= x && x <= hi, "{} = {x} outside [{lo}, {hi}]", v.name);
            }
        }
        let min = |vr: u32| VARIABLES[vr as usize].min;
        assert_eq!(min(vr::STEP), Some(auv_core::sim::MIN_STEP));
        assert_eq!(min(vr::LEVER), Some(auv_core::thruster::MIN_LEVER));
        assert_eq!(min(vr::K_THRUST), Some(auv_core::thruster::MIN_K));
    }

    #[test]
    fn vehicle_rows_follow_vehicle_params_order() {
        let named = VehicleParams::JUBILEE.named();
        for (i, (_, value)) in named.iter().enumerate() {
            let v = &VARIABLES[vr::VEHICLE as usize + i];
            assert_eq!(v.start, Start::Real(*value), "{}", v.name);
        }
    }
}
