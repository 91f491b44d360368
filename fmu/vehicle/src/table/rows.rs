//! The constructors of the rows of [`VARIABLES`](super::variables::VARIABLES):
//! the parameters, gains, thrusters, observer settings and outputs take
//! their names, start values, descriptions and units from the core
//! (`FIELDS` of `VehicleParams`, `Gains`, `Thrusters`, `ObserverGains` and
//! `Outputs`), bounds and the FMU's own wording from here.

use auv_core::thruster::Thrusters;
use auv_core::{Current, Gains, ObserverGains, Outputs, PathSample, Trajectory, VehicleParams};

use super::choices::Choices;
use super::text::same;
use super::vr;
use fmi_layer::base::table::{Kind, Var};
use fmi_layer::base::variable::{Causality, Value, Variability};

/// The model description's unit of a core output given in `core_unit`
/// (as [`Outputs::FIELDS`] writes it): none for a number (`1`), the FMI
/// spelling `N.m` of `N m`, and rad/s for the thruster speeds, which the
/// core gives in rpm and the FMU in SI ([`super::units::RAD_S_PER_RPM`]);
/// otherwise the same.
pub(super) const fn si_unit(core_unit: &'static str) -> Option<&'static str> {
    if same(core_unit, "1") {
        None
    } else if same(core_unit, "N m") {
        Some("N.m")
    } else if same(core_unit, "rpm") {
        Some("rad/s")
    } else {
        Some(core_unit)
    }
}

pub(super) const fn param(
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
        display_unit: None,
        start: Some(Value::Real(start)),
        min: None,
        max: None,
        description,
    }
}

pub(super) const fn fixed(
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
pub(super) const fn within(mut v: Var, lo: f64, hi: f64) -> Var {
    v.min = Some(lo);
    v.max = Some(hi);
    v
}

pub(super) const fn input(name: &'static str, vr: u32, unit: &'static str, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit: Some(unit),
        display_unit: None,
        start: Some(Value::Real(0.0)),
        min: None,
        max: None,
        description: d,
    }
}

/// A local: a model-exchange state that is not an output, or a state
/// derivative (computed, continuous, no start value).
pub(super) const fn local(name: &'static str, vr: u32, unit: &'static str, d: &'static str) -> Var {
    Var {
        causality: Causality::Local,
        ..computed(name, vr, Some(unit), d)
    }
}

/// A Real the FMU computes: an output (no start value, continuous).
const fn computed(name: &'static str, vr: u32, unit: Option<&'static str>, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        description: d,
    }
}

/// The core's Real output `name` (value reference [`vr::output`]), with
/// its unit from [`Outputs::FIELDS`] ([`si_unit`]) and the description `d`.
pub(super) const fn output(name: &'static str, d: &'static str) -> Var {
    let unit = si_unit(Outputs::FIELDS[vr::output_position(name) + 1].1);
    computed(name, vr::output(name), unit, d)
}

/// The Boolean output `saturated`, the core's last output field: whether a
/// thruster is at `max_thrust`.
pub(super) const SATURATED: Var = Var {
    name: Outputs::FIELDS[Outputs::FIELDS.len() - 1].0,
    vr: vr::SATURATED,
    kind: Kind::Boolean,
    causality: Causality::Output,
    variability: Variability::Discrete,
    unit: None,
    display_unit: None,
    start: None,
    min: None,
    max: None,
    description: "a thruster is at max_thrust",
};

pub(super) const fn boolean(
    name: &'static str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    start: Option<Value>,
    d: &'static str,
) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Boolean,
        causality,
        variability,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        description: d,
    }
}

/// An Integer output that counts from 0 to `max` (no choices, no unit).
pub(super) const fn count(name: &'static str, vr: u32, max: i32, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Count,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: None,
        display_unit: None,
        start: None,
        min: Some(0.0),
        max: Some(max as f64),
        description: d,
    }
}

/// A fixed String parameter starting at `start`.
pub(super) const fn text(name: &'static str, vr: u32, start: &'static str, d: &'static str) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Text(start),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        description: d,
    }
}

/// A selector: an Integer parameter in `1..=choices.max()`, starting at 1.
pub(super) const fn choice(name: &'static str, vr: u32, choices: &'static Choices) -> Var {
    Var {
        name,
        vr,
        kind: Kind::Choice(choices),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        start: Some(Value::Integer(1)),
        min: Some(1.0),
        max: Some(choices.max() as f64),
        description: choices.what,
    }
}

/// `v` shown in `display` (a display unit of its unit).
pub(super) const fn shown_in(mut v: Var, display: &'static str) -> Var {
    v.display_unit = Some(display);
    v
}

/// Gain `i` of `Gains::FIELDS`, tunable, in [0, 1000].
pub(super) const fn gain(i: usize) -> Var {
    let f = Gains::FIELDS[i];
    let g = Gains::DEFAULT;
    let start = [g.c1, g.c2, g.c3, g.k1, g.k2][i];
    let v = param(
        f.name,
        vr::GAINS + i as u32,
        Some(f.unit),
        start,
        Variability::Tunable,
        f.description,
    );
    within(v, 0.0, 1000.0)
}

/// Vehicle parameter `i` of `VehicleParams::FIELDS`, fixed: mass and
/// inertia in [0, 1e6], `xg` in [-100, 100] m, the derivatives in
/// [-1e6, 1e6].
pub(super) const fn vehicle(i: usize) -> Var {
    let f = VehicleParams::FIELDS[i];
    let start = VehicleParams::JUBILEE.to_array()[i];
    let v = fixed(f.name, vr::VEHICLE + i as u32, f.unit, start, f.description);
    match i {
        0 | 1 => within(v, 0.0, 1e6),
        2 => within(v, -100.0, 100.0),
        _ => within(v, -1e6, 1e6),
    }
}

/// Plant-only coefficient `i` ([`VehicleParams::PLANT_NAMES`]): the unit,
/// start value and bounds of vehicle parameter `i`, used by the plant
/// alone when `plant_own` is true.
pub(super) const fn plant(i: usize) -> Var {
    let mut v = vehicle(i);
    v.name = VehicleParams::PLANT_NAMES[i];
    v.vr = vr::PLANT + i as u32;
    v.description = PLANT_DESCRIPTIONS[i];
    v
}

/// The descriptions of the plant-only coefficients, in the order of
/// [`VehicleParams::FIELDS`].
const PLANT_DESCRIPTIONS: [&str; 18] = [
    "mass of the plant alone (plant_own = true); m is the law's model",
    "yaw moment of inertia of the plant alone (plant_own = true); Iz is the law's model",
    "centre of gravity of the plant alone (plant_own = true); xg is the law's model",
    "added mass in surge of the plant alone (plant_own = true); X_udot is the law's model",
    "added mass in sway of the plant alone (plant_own = true); Y_vdot is the law's model",
    "added mass of the plant alone (plant_own = true); Y_rdot is the law's model",
    "added inertia of the plant alone (plant_own = true); N_vdot is the law's model",
    "added inertia in yaw of the plant alone (plant_own = true); N_rdot is the law's model",
    "surge linear drag of the plant alone (plant_own = true); X_u is the law's model",
    "surge quadratic drag of the plant alone (plant_own = true); X_uu is the law's model",
    "sway linear drag of the plant alone (plant_own = true); Y_v is the law's model",
    "sway force from yaw rate of the plant alone (plant_own = true); Y_r is the law's model",
    "sway quadratic drag of the plant alone (plant_own = true); Y_vv is the law's model",
    "sway quadratic force of the plant alone (plant_own = true); Y_rr is the law's model",
    "yaw moment from sway velocity of the plant alone (plant_own = true); N_v is the law's model",
    "yaw linear drag of the plant alone (plant_own = true); N_r is the law's model",
    "yaw quadratic moment of the plant alone (plant_own = true); N_vv is the law's model",
    "yaw quadratic drag of the plant alone (plant_own = true); N_rr is the law's model",
];

/// Thruster parameter `i` of `Thrusters::FIELDS`, with its unit, start
/// value, bounds and description as given (`k_thrust` is in SI units
/// here, N/(rad/s)², not in the core's N/rpm²).
pub(super) const fn thruster(
    i: usize,
    unit: &'static str,
    start: f64,
    (lo, hi): (f64, f64),
    description: &'static str,
) -> Var {
    let f = Thrusters::FIELDS[i];
    let v = param(
        f.name,
        vr::LEVER + i as u32,
        Some(unit),
        start,
        Variability::Fixed,
        description,
    );
    within(v, lo, hi)
}

/// Observer parameter `i` of `ObserverGains::FIELDS` (value reference
/// [`vr::observer`]), tunable, in `bounds`.
pub(super) const fn observer(i: usize, unit: &'static str, bounds: (f64, f64)) -> Var {
    let f = ObserverGains::FIELDS[i];
    let start = ObserverGains::DEFAULT.to_array()[i];
    let v = param(
        f.name,
        vr::observer(i),
        Some(unit),
        start,
        Variability::Tunable,
        f.description,
    );
    within(v, bounds.0, bounds.1)
}

/// Entry `i` of `Current::FIELDS`, in the core's unit: a continuous input
/// starting at 0, still water.
pub(super) const fn current(i: usize) -> Var {
    let f = Current::FIELDS[i];
    input(f.name, vr::CURRENT + i as u32, f.unit, f.description)
}

/// Input `i` of the external reference, `PathSample::FIELDS[i]`
/// (scenario = external), bounded as the initial state is: 1e7 m, 100 m/s,
/// and 1e3 m/s2, 1e4 m/s3.
pub(super) const fn reference_input(i: usize) -> Var {
    let f = PathSample::FIELDS[i];
    let bound = [1e7, 100.0, 1e3, 1e4][i / 2];
    let v = input(
        f.name,
        vr::REFERENCE_INPUT + i as u32,
        f.unit,
        f.description,
    );
    within(v, -bound, bound)
}

/// Input `i` of the external reference's snap, `PathSample::SNAP_FIELDS[i]`
/// (value reference [`vr::SNAP_INPUT`] + `i`), bounded by 1e5 m/s4, ten
/// times the jerk's bound as the jerk's is the acceleration's.
pub(super) const fn snap_input(i: usize) -> Var {
    let f = PathSample::SNAP_FIELDS[i];
    let v = input(f.name, vr::SNAP_INPUT + i as u32, f.unit, f.description);
    within(v, -1e5, 1e5)
}

/// Trajectory parameter `i` of [`Trajectory::PARAMS`] (name, unit, start,
/// bounds and description from the core, as the mission FMU has them) at
/// value reference `vr`, fixed.
pub(super) const fn trajectory(i: usize, vr: u32) -> Var {
    let p = Trajectory::PARAMS[i];
    let d = p.spec.description;
    within(
        fixed(p.spec.name, vr, p.spec.unit, p.start, d),
        p.min,
        p.max,
    )
}

pub(super) const TH: Thrusters = Thrusters::JUBILEE;
