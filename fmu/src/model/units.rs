//! The units of the model description.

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
