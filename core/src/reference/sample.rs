//! What a reference gives at one instant: the [`PathSample`] (position
//! and its first three derivatives, with the public names a system passes
//! them by) and the [`Reference`] trait every trajectory implements (the
//! sample and the fourth derivative). A leaf: it names no other module of
//! the reference.

use crate::error::ParamSpec;

/// Position of a planar reference and its first three derivatives with
/// respect to the path parameter `s` (= time), earth frame: what the law
/// reads. The fourth derivative, which only the external reference's
/// extension uses, is apart ([`Reference::snap`], [`PathSample::SNAP_FIELDS`]),
/// so that the law's per-stage work does not carry it.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PathSample {
    /// `(x_d, y_d)`, m.
    pub p: [f64; 2],
    /// First derivative, m/s.
    pub d1: [f64; 2],
    /// Second derivative, m/s².
    pub d2: [f64; 2],
    /// Third derivative, m/s³.
    pub d3: [f64; 2],
}

impl PathSample {
    /// Public name, unit and meaning of each number, in the order of
    /// [`PathSample::to_array`]: the reference as a system passes it from
    /// a guidance block to the vehicle (the mission FMU's outputs and the
    /// vehicle FMU's inputs of the same names).
    pub const FIELDS: [ParamSpec; 8] = [
        ParamSpec::new("x_ref", "m", "reference position x_d, earth frame"),
        ParamSpec::new("y_ref", "m", "reference position y_d, earth frame"),
        ParamSpec::new("vx_ref", "m/s", "first time derivative of x_d"),
        ParamSpec::new("vy_ref", "m/s", "first time derivative of y_d"),
        ParamSpec::new("ax_ref", "m/s2", "second time derivative of x_d"),
        ParamSpec::new("ay_ref", "m/s2", "second time derivative of y_d"),
        ParamSpec::new("jx_ref", "m/s3", "third time derivative of x_d"),
        ParamSpec::new("jy_ref", "m/s3", "third time derivative of y_d"),
    ];

    /// Public name, unit and meaning of the fourth derivative `[x, y]`
    /// ([`Reference::snap`]), which a system passes after
    /// [`PathSample::FIELDS`] (the mission FMU's outputs and the vehicle
    /// FMU's inputs of the same names).
    pub const SNAP_FIELDS: [ParamSpec; 2] = [
        ParamSpec::new("sx_ref", "m/s4", "fourth time derivative of x_d (snap)"),
        ParamSpec::new("sy_ref", "m/s4", "fourth time derivative of y_d (snap)"),
    ];

    /// The values in the order of [`PathSample::FIELDS`]: `x, y`, then
    /// the first, second and third derivatives of each.
    pub const fn to_array(&self) -> [f64; 8] {
        [
            self.p[0], self.p[1], self.d1[0], self.d1[1], self.d2[0], self.d2[1], self.d3[0],
            self.d3[1],
        ]
    }

    /// The sample of [`PathSample::to_array`]'s values.
    pub const fn from_array(a: [f64; 8]) -> Self {
        Self {
            p: [a[0], a[1]],
            d1: [a[2], a[3]],
            d2: [a[4], a[5]],
            d3: [a[6], a[7]],
        }
    }
}

/// A planar reference trajectory, smooth enough to give derivatives up to
/// third order (the law needs `r_d_dot`, which needs the third derivative),
/// and the fourth, which the external reference's extension takes.
pub trait Reference {
    /// Position and derivatives at path parameter `s`, s.
    fn sample(&self, s: f64) -> PathSample;

    /// The fourth derivative `[x, y]` at path parameter `s` (s), m/s⁴;
    /// apart from [`Reference::sample`], so that what the law samples at
    /// every stage costs what it did. Where the snap jumps (a joint of
    /// pieces), that of the piece that begins there.
    fn snap(&self, s: f64) -> [f64; 2];
}
