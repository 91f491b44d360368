//! Reference trajectories `p(s) = (x_d(s), y_d(s))` with the path parameter
//! equal to time (`s = t`), and the path quantities the controller needs
//! (eqs. 8 and 14).
//!
//! Every paper trajectory starts with an acceleration phase
//! `x_d = a s² / 2, y_d = 0` for `s < s0` (a = 0.02 m/s², s0 = 50 s, so the
//! speed reaches 1 m/s at `s0`), then continues with a circle, a sinusoid or
//! a straight line in `q = s - s0` (docs/paper-notes.md section 4).

use crate::error::{ParamError, ParamSpec};
use crate::math;
use crate::waypoints::Waypoints;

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

/// A reference given from outside at one instant, extended in time by
/// its quartic Taylor polynomial (docs/external-reference.md): at
/// `s = t0 + tau`, `p = p0 + v0 tau + a0 tau²/2 + j0 tau³/6 + s0 tau⁴/24`,
/// whose derivatives are `v0 + a0 tau + j0 tau²/2 + s0 tau³/6`,
/// `a0 + j0 tau + s0 tau²/2`, `j0 + s0 tau` and the constant snap `s0`.
/// It assumes that `at` and `snap` hold the reference and its first four
/// derivatives at `t0`, consistent with each other; the extension is
/// exact for a quartic and leaves `O(tau⁵)` otherwise. With `snap` zero
/// it is the cubic Taylor polynomial, computed as it always was, bit for
/// bit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Taylor {
    /// Path parameter (= time) at which `at` was given, s.
    pub t0: f64,
    /// The reference and its first three derivatives at `t0`.
    pub at: PathSample,
    /// The fourth derivative at `t0`, `[x, y]`, m/s⁴ (held over the
    /// segment).
    pub snap: [f64; 2],
}

impl Taylor {
    /// The cubic segment of `at` given at `t0` (s): snap zero.
    pub const fn new(t0: f64, at: PathSample) -> Self {
        Self {
            t0,
            at,
            snap: [0.0; 2],
        }
    }

    /// The same segment with the fourth derivative `snap` `[x, y]`
    /// (m/s⁴) at `t0`: the quartic.
    pub const fn with_snap(self, snap: [f64; 2]) -> Self {
        Self { snap, ..self }
    }

    /// The quartic segment of `reference` at `t0` (s): its sample and its
    /// snap there.
    pub fn of(reference: &impl Reference, t0: f64) -> Self {
        Self::new(t0, reference.sample(t0)).with_snap(reference.snap(t0))
    }

    /// Refuses a number that is not finite, under its public name
    /// ([`PathSample::FIELDS`], [`PathSample::SNAP_FIELDS`], or `time` for
    /// `t0`).
    pub fn validate(&self) -> Result<(), ParamError> {
        if !self.t0.is_finite() {
            return Err(ParamError::new("time", self.t0, "must be a finite number"));
        }
        let fields = PathSample::FIELDS.iter().chain(&PathSample::SNAP_FIELDS);
        for (f, v) in fields.zip(self.at.to_array().into_iter().chain(self.snap)) {
            if !v.is_finite() {
                return Err(ParamError::new(f.name, v, "must be a finite number"));
            }
        }
        Ok(())
    }
}

impl Reference for Taylor {
    fn sample(&self, s: f64) -> PathSample {
        let tau = s - self.t0;
        let PathSample { p, d1, d2, d3 } = self.at;
        let (h2, h3) = (0.5 * tau * tau, tau * tau * tau / 6.0);
        if self.snap == [0.0; 2] {
            // The cubic, as it always was: a host that sends no snap gets
            // the same bits (a term 0 tau⁴ could turn a -0 into a +0).
            return PathSample {
                p: core::array::from_fn(|i| p[i] + d1[i] * tau + d2[i] * h2 + d3[i] * h3),
                d1: core::array::from_fn(|i| d1[i] + d2[i] * tau + d3[i] * h2),
                d2: core::array::from_fn(|i| d2[i] + d3[i] * tau),
                d3,
            };
        }
        let (s0, h4) = (self.snap, tau * tau * tau * tau / 24.0);
        PathSample {
            p: core::array::from_fn(|i| p[i] + d1[i] * tau + d2[i] * h2 + d3[i] * h3 + s0[i] * h4),
            d1: core::array::from_fn(|i| d1[i] + d2[i] * tau + d3[i] * h2 + s0[i] * h3),
            d2: core::array::from_fn(|i| d2[i] + d3[i] * tau + s0[i] * h2),
            d3: core::array::from_fn(|i| d3[i] + s0[i] * tau),
        }
    }

    fn snap(&self, _s: f64) -> [f64; 2] {
        self.snap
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

/// Path quantities derived from a [`PathSample`]: eqs. (8) and (14).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PathFrame {
    /// `(x_d, y_d)`, m.
    pub p: [f64; 2],
    /// Path heading `psi_d = atan2(y_d', x_d')` (eq. 14), rad.
    pub psi_d: f64,
    /// Unit tangent `(cos psi_d, sin psi_d)` of the path, `p'/|p'|`.
    pub tangent: [f64; 2],
    /// Reference speed `U = ubar_d = |p'|` (eq. 8), m/s.
    pub speed: f64,
    /// `dU/ds`, m/s².
    pub speed_dot: f64,
    /// `d²U/ds²`, m/s³.
    pub speed_ddot: f64,
    /// Reference yaw rate `rbar_d = (x_d' y_d'' - x_d'' y_d') / U²` (eq. 8),
    /// rad/s.
    pub rbar: f64,
    /// `d rbar_d / ds`, rad/s².
    pub rbar_dot: f64,
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Relative size, against `|a| |b|`, below which [`cross_exact_zero`] takes
/// a cross product for that of parallel vectors: `4 eps`. Two vectors
/// along one direction `d`, `a = v d` and `b = w d` with every component
/// rounded once, have a computed cross product of at most about
/// `3.5 u |a| |b|` (u = eps/2, the unit roundoff) where the exact one is 0;
/// the bound is twice that. A curved path reaches it only at a curvature
/// below `4 eps |p''| / U²` (2e-14 1/m at the paper's 0.02 m/s² start,
/// 0.02 m/s), a radius of 5e13 m.
const PARALLEL: f64 = 4.0 * f64::EPSILON;

/// The cross product `a × b`, exactly 0 when it is of the size that
/// rounding leaves for parallel vectors ([`PARALLEL`]): a straight piece
/// at any angle (a leg of a mission starting from rest, a straight line
/// sent as an external reference) then has a yaw rate of exactly 0, as
/// along an axis, and eq. (6) leaves `delta` at 0 there.
fn cross_exact_zero(a: [f64; 2], b: [f64; 2]) -> f64 {
    let c = cross(a, b);
    if c * c <= PARALLEL * PARALLEL * dot(a, a) * dot(b, b) {
        0.0
    } else {
        c
    }
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

impl PathFrame {
    /// Heading, speed, yaw rate and their derivatives from the derivatives
    /// of the path.
    ///
    /// At a point of rest (`p' = 0`, as at the start of every paper
    /// trajectory) the formulas of (8) are 0/0; their limits along the path
    /// are used instead. With `p' ≈ p'' s + p''' s²/2` near the rest point:
    /// the heading of `p''`, `U' = |p''|`, `U'' = p''·p'''/|p''|`,
    /// `rbar = (p'' × p''')/(2 |p''|²)`, and `rbar' = 0` (the last would need
    /// the fourth derivative; it is exact for the straight start of the
    /// paper's trajectories).
    pub fn from_sample(sample: &PathSample) -> Self {
        let PathSample { p, d1, d2, d3 } = *sample;
        let u2 = dot(d1, d1);
        if u2 > 0.0 {
            let speed = math::sqrt(u2);
            let (inv_speed, inv_u2) = (1.0 / speed, 1.0 / u2);
            let speed_dot = dot(d1, d2) * inv_speed;
            let speed_ddot = (dot(d2, d2) + dot(d1, d3) - speed_dot * speed_dot) * inv_speed;
            let rbar = cross_exact_zero(d1, d2) * inv_u2;
            let rbar_dot = cross_exact_zero(d1, d3) * inv_u2 - 2.0 * rbar * speed_dot * inv_speed;
            Self {
                p,
                psi_d: libm::atan2(d1[1], d1[0]),
                tangent: [d1[0] * inv_speed, d1[1] * inv_speed],
                speed,
                speed_dot,
                speed_ddot,
                rbar,
                rbar_dot,
            }
        } else {
            let a2 = dot(d2, d2);
            let a = math::sqrt(a2);
            let psi_d = libm::atan2(d2[1], d2[0]);
            let (speed_ddot, rbar, tangent) = if a2 > 0.0 {
                (
                    dot(d2, d3) / a,
                    cross_exact_zero(d2, d3) / (2.0 * a2),
                    [d2[0] / a, d2[1] / a],
                )
            } else {
                (0.0, 0.0, [libm::cos(psi_d), libm::sin(psi_d)])
            };
            Self {
                p,
                psi_d,
                tangent,
                speed: 0.0,
                speed_dot: a,
                speed_ddot,
                rbar,
                rbar_dot: 0.0,
            }
        }
    }
}

/// What follows the acceleration phase.
#[derive(Clone, Copy, Debug, PartialEq)]
// A mission is held by value: the core allocates nothing, and a Scenario
// stays Copy. Nothing copies a scenario per step (docs/waypoints.md).
#[allow(clippy::large_enum_variant)]
pub enum Shape {
    /// `x_d = R sin(w q) + x0`, `y_d = R cos(w q) - y_offset`, with `x0`
    /// where the acceleration phase ends. For `w > 0` the path turns towards
    /// negative y; the speed is `R |w|`.
    Circle {
        /// Radius `R`, m.
        radius: f64,
        /// Angular rate `w`, rad/s.
        rate: f64,
        /// Offset subtracted from `y_d`, m (`R` for a continuous start;
        /// 2 as printed).
        y_offset: f64,
    },
    /// `x_d = U0 q + x0`, `y_d = A sin(k q)`, with `U0` the speed reached in
    /// the acceleration phase (the paper's `q + 25` for U0 = 1 m/s).
    Sinusoid {
        /// Amplitude `A`, m.
        amplitude: f64,
        /// Rate `k` of the phase in `q`, rad/s (the wavenumber in rad/m at
        /// U0 = 1 m/s).
        wavenumber: f64,
    },
    /// `x_d = U0 q + x0`, `y_d = 0`: continues at the speed reached.
    Straight,
    /// A waypoint mission (docs/waypoints.md). It has its own start from
    /// rest at its first waypoint, so the trajectory's `accel` and
    /// `accel_time` are not used. 26 kB: a [`Trajectory`] holding one is
    /// that large.
    Waypoints(Waypoints),
    /// The survey preset, [`Waypoints::survey`], named rather than held so
    /// that [`PRESETS`] stays a constant; [`Trajectory::resolved`] (which
    /// a [`Simulation`](crate::Simulation) applies when it is built) turns
    /// it into [`Shape::Waypoints`].
    Survey,
    /// The zigzag preset, [`Waypoints::zigzag`]; as [`Shape::Survey`].
    Zigzag,
    /// A reference given from outside, held as the [`Taylor`] segment of
    /// its last sample ([`Simulation::set_reference`](crate::Simulation::set_reference)
    /// replaces it); like a mission it has no acceleration phase of its
    /// own, so the trajectory's `accel` and `accel_time` are not used.
    External(Taylor),
}

impl Shape {
    /// The mission this shape is or names, built if named (a few
    /// microseconds); `None` for the shapes without waypoints.
    pub fn waypoints(&self) -> Option<Waypoints> {
        match self {
            Self::Waypoints(w) => Some(*w),
            Self::Survey => Some(Waypoints::survey()),
            Self::Zigzag => Some(Waypoints::zigzag()),
            Self::Circle { .. } | Self::Sinusoid { .. } | Self::Straight | Self::External(_) => {
                None
            }
        }
    }
}

/// A paper trajectory: the acceleration phase, then a [`Shape`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trajectory {
    /// Acceleration of the start phase, m/s² (`x_d = a s²/2`; 0.02 in the
    /// paper, written `0.01 s²`).
    pub accel: f64,
    /// Duration of the acceleration phase `s0`, s (50 in the paper).
    pub accel_time: f64,
    /// The shape after the acceleration phase.
    pub shape: Shape,
}

impl Trajectory {
    /// Default circle: R = 25 m at 0.04 rad/s, continuous in position and
    /// speed (1 m/s) at s = 50 s (docs/paper-notes.md section 4).
    pub const CIRCLE: Self = Self::accelerated(Shape::Circle {
        radius: 25.0,
        rate: 0.04,
        y_offset: 25.0,
    });
    /// Circle as printed: `25 sin(0.08 q) + 25`, `25 cos(0.08 q) - 2`; jumps
    /// 23 m in y_d and from 1 to 2 m/s at s = 50 s.
    pub const CIRCLE_AS_PRINTED: Self = Self::accelerated(Shape::Circle {
        radius: 25.0,
        rate: 0.08,
        y_offset: 2.0,
    });
    /// Default sinusoid: `x_d = q + 25`, `y_d = 10 sin(0.032 q)`.
    pub const SINUSOID: Self = Self::accelerated(Shape::Sinusoid {
        amplitude: 10.0,
        wavenumber: 0.032,
    });
    /// Sinusoid as printed: `y_d = 10 sin(0.32 q)`, needing up to 3.35 m/s.
    pub const SINUSOID_AS_PRINTED: Self = Self::accelerated(Shape::Sinusoid {
        amplitude: 10.0,
        wavenumber: 0.32,
    });
    /// Straight line at 1 m/s after the acceleration phase.
    pub const STRAIGHT: Self = Self::accelerated(Shape::Straight);

    /// The survey mission (docs/waypoints.md, "Missions"), by name.
    pub const SURVEY: Self = Self::accelerated(Shape::Survey);
    /// The zigzag mission (docs/waypoints.md, "Missions"), by name.
    pub const ZIGZAG: Self = Self::accelerated(Shape::Zigzag);

    /// The trajectory of the waypoint `mission`.
    pub const fn waypoints(mission: Waypoints) -> Self {
        Self::accelerated(Shape::Waypoints(mission))
    }

    /// The reference given from outside, starting as the segment
    /// `start`.
    pub const fn external(start: Taylor) -> Self {
        Self::accelerated(Shape::External(start))
    }

    /// The same trajectory with a named mission ([`Shape::Survey`],
    /// [`Shape::Zigzag`]) built into [`Shape::Waypoints`], so that
    /// sampling it costs what sampling a mission costs; other shapes
    /// unchanged.
    pub fn resolved(&self) -> Self {
        match self.shape {
            Shape::Survey | Shape::Zigzag => Self {
                shape: self.shape.waypoints().map_or(self.shape, Shape::Waypoints),
                ..*self
            },
            _ => *self,
        }
    }

    const fn accelerated(shape: Shape) -> Self {
        Self {
            accel: 0.02,
            accel_time: 50.0,
            shape,
        }
    }

    /// Checks that the numbers are finite and meaningful.
    pub fn validate(&self) -> Result<(), ParamError> {
        let finite = |name, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(ParamError::new(name, v, "must be a finite number"))
            }
        };
        finite("accel", self.accel)?;
        finite("accel_time", self.accel_time)?;
        if self.accel <= 0.0 {
            return Err(ParamError::new("accel", self.accel, "must be positive"));
        }
        if self.accel_time <= 0.0 {
            return Err(ParamError::new(
                "accel_time",
                self.accel_time,
                "must be positive",
            ));
        }
        match self.shape {
            Shape::Circle {
                radius,
                rate,
                y_offset,
            } => {
                finite("radius", radius)?;
                finite("rate", rate)?;
                finite("y_offset", y_offset)?;
                if radius <= 0.0 {
                    return Err(ParamError::new("radius", radius, "must be positive"));
                }
                if rate == 0.0 {
                    return Err(ParamError::new("rate", rate, "must be non-zero"));
                }
            }
            Shape::Sinusoid {
                amplitude,
                wavenumber,
            } => {
                finite("amplitude", amplitude)?;
                finite("wavenumber", wavenumber)?;
            }
            Shape::External(seg) => seg.validate()?,
            // A mission is checked when it is built (Waypoints::new).
            Shape::Straight | Shape::Waypoints(_) | Shape::Survey | Shape::Zigzag => {}
        }
        Ok(())
    }

    /// Speed at the end of the acceleration phase, m/s.
    pub fn cruise_speed(&self) -> f64 {
        self.accel * self.accel_time
    }
}

/// A named reference trajectory. [`PRESETS`] is the one list of them: the
/// FMU's `scenario` items (numbered from 1 in this order), the page's
/// scenario menu and the model description all come from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Public name (`snake_case`), as the FMU documents it and the page's
    /// configuration object takes it.
    pub name: &'static str,
    /// One line on what the trajectory is.
    pub description: &'static str,
    /// The trajectory with its default numbers.
    pub trajectory: Trajectory,
    /// Whether the numbers of the shape are parameters a user may set (the
    /// FMU's `radius`, `rate`, `y_offset`, `amplitude`, `wavenumber`); the
    /// as-printed presets are fixed, since they exist to show the paper's
    /// printed numbers.
    pub adjustable: bool,
}

/// Every trajectory preset, in the order the FMU numbers them (from 1). A
/// `static`, not a `const`: [`Shape`] is 26 kB wide (it can hold a
/// mission), and each use of a constant would copy the list.
pub static PRESETS: [Preset; 7] = [
    Preset {
        name: "circle",
        description: "acceleration phase, then circle of radius R at rate w (defaults: 25 m, 0.04 rad/s, 1 m/s)",
        trajectory: Trajectory::CIRCLE,
        adjustable: true,
    },
    Preset {
        name: "sinusoid",
        description: "acceleration phase, then y_d = A sin(k q) (defaults: 10 m, 0.032 rad/s)",
        trajectory: Trajectory::SINUSOID,
        adjustable: true,
    },
    Preset {
        name: "circle_as_printed",
        description: "the paper's circle as printed: 25 sin(0.08 q) + 25, 25 cos(0.08 q) - 2",
        trajectory: Trajectory::CIRCLE_AS_PRINTED,
        adjustable: false,
    },
    Preset {
        name: "sinusoid_as_printed",
        description: "the paper's sinusoid as printed: 10 sin(0.32 q)",
        trajectory: Trajectory::SINUSOID_AS_PRINTED,
        adjustable: false,
    },
    Preset {
        name: "straight",
        description: "acceleration phase, then a straight line at the speed reached",
        trajectory: Trajectory::STRAIGHT,
        adjustable: true,
    },
    Preset {
        name: "survey",
        description: "waypoint mission: a lawnmower survey of 6 lines of 100 m, 20 m apart (cruise speed and turn radius adjustable; defaults 1 m/s, 5.74 m)",
        trajectory: Trajectory::SURVEY,
        adjustable: true,
    },
    Preset {
        name: "zigzag",
        description: "waypoint mission: 80 m east, then five legs of 100 m at +60 and -60 deg (cruise speed and turn radius adjustable; defaults 1 m/s, 5.74 m)",
        trajectory: Trajectory::ZIGZAG,
        adjustable: true,
    },
];

impl Preset {
    /// The preset called `name`, if any.
    pub fn by_name(name: &str) -> Option<&'static Preset> {
        PRESETS.iter().find(|p| p.name == name)
    }

    /// The preset numbered `index` (1-based, as the FMU's `scenario`).
    pub fn by_index(index: i32) -> Option<&'static Preset> {
        let i = usize::try_from(index).ok()?.checked_sub(1)?;
        PRESETS.get(i)
    }
}

impl Reference for Trajectory {
    /// The reference at `s`; a named mission ([`Shape::Survey`],
    /// [`Shape::Zigzag`]) is built at every call, so sample
    /// [`Trajectory::resolved`] instead where it is sampled often.
    fn sample(&self, s: f64) -> PathSample {
        match &self.shape {
            Shape::Waypoints(w) => return w.sample(s),
            Shape::External(seg) => return seg.sample(s),
            Shape::Survey | Shape::Zigzag => return self.resolved().sample(s),
            _ => {}
        }
        let s0 = self.accel_time;
        if s < s0 {
            // Acceleration phase: x_d = a s²/2 (the paper's 0.01 s²).
            let a = self.accel;
            return PathSample {
                p: [0.5 * a * s * s, 0.0],
                d1: [a * s, 0.0],
                d2: [a, 0.0],
                d3: [0.0, 0.0],
            };
        }
        let q = s - s0;
        let x0 = 0.5 * self.accel * s0 * s0;
        let u0 = self.cruise_speed();
        match self.shape {
            Shape::Circle {
                radius,
                rate,
                y_offset,
            } => {
                let (sn, cs) = libm::sincos(rate * q);
                let (rw, rw2, rw3) = (
                    radius * rate,
                    radius * rate * rate,
                    radius * rate * rate * rate,
                );
                PathSample {
                    p: [radius * sn + x0, radius * cs - y_offset],
                    d1: [rw * cs, -rw * sn],
                    d2: [-rw2 * sn, -rw2 * cs],
                    d3: [-rw3 * cs, rw3 * sn],
                }
            }
            Shape::Sinusoid {
                amplitude,
                wavenumber: k,
            } => {
                let (sn, cs) = libm::sincos(k * q);
                PathSample {
                    p: [u0 * q + x0, amplitude * sn],
                    d1: [u0, amplitude * k * cs],
                    d2: [0.0, -amplitude * k * k * sn],
                    d3: [0.0, -amplitude * k * k * k * cs],
                }
            }
            Shape::Straight
            | Shape::Waypoints(_)
            | Shape::Survey
            | Shape::Zigzag
            | Shape::External(_) => PathSample {
                p: [u0 * q + x0, 0.0],
                d1: [u0, 0.0],
                d2: [0.0, 0.0],
                d3: [0.0, 0.0],
            },
        }
    }

    /// The fourth derivative at `s`, as [`Trajectory::sample`] places its
    /// pieces (a named mission is built at every call).
    fn snap(&self, s: f64) -> [f64; 2] {
        match &self.shape {
            Shape::Waypoints(w) => return w.snap(s),
            Shape::External(seg) => return seg.snap(s),
            Shape::Survey | Shape::Zigzag => return self.resolved().snap(s),
            _ => {}
        }
        let s0 = self.accel_time;
        if s < s0 {
            // The acceleration phase is a quadratic.
            return [0.0; 2];
        }
        let q = s - s0;
        match self.shape {
            Shape::Circle { radius, rate, .. } => {
                let (sn, cs) = libm::sincos(rate * q);
                let rw4 = radius * rate * rate * rate * rate;
                [rw4 * sn, rw4 * cs]
            }
            Shape::Sinusoid {
                amplitude,
                wavenumber: k,
            } => {
                let (sn, _) = libm::sincos(k * q);
                [0.0, amplitude * k * k * k * k * sn]
            }
            Shape::Straight
            | Shape::Waypoints(_)
            | Shape::Survey
            | Shape::Zigzag
            | Shape::External(_) => [0.0; 2],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_goes_through_its_array_and_back_in_the_order_of_its_fields() {
        let sample = Trajectory::CIRCLE.sample(73.0);
        let a = sample.to_array();
        assert_eq!(PathSample::from_array(a), sample);
        assert_eq!(
            (a[0], a[3], a[6]),
            (sample.p[0], sample.d1[1], sample.d3[0])
        );
        let names: Vec<_> = PathSample::FIELDS.iter().map(|f| f.name).collect();
        assert_eq!(names[0], "x_ref");
        assert_eq!(names[3], "vy_ref");
        assert_eq!(names[6], "jx_ref");
    }

    fn fd_check(traj: &impl Reference, s: f64) {
        let h = 1e-5;
        let a = traj.sample(s - h);
        let b = traj.sample(s + h);
        let m = traj.sample(s);
        for i in 0..2 {
            let d1 = (b.p[i] - a.p[i]) / (2.0 * h);
            let d2 = (b.d1[i] - a.d1[i]) / (2.0 * h);
            let d3 = (b.d2[i] - a.d2[i]) / (2.0 * h);
            assert!((d1 - m.d1[i]).abs() < 1e-6, "d1 at {s}");
            assert!((d2 - m.d2[i]).abs() < 1e-6, "d2 at {s}");
            assert!((d3 - m.d3[i]).abs() < 1e-6, "d3 at {s}");
        }
        let fa = PathFrame::from_sample(&a);
        let fb = PathFrame::from_sample(&b);
        let fm = PathFrame::from_sample(&m);
        assert!(((fb.speed - fa.speed) / (2.0 * h) - fm.speed_dot).abs() < 1e-6);
        assert!(((fb.speed_dot - fa.speed_dot) / (2.0 * h) - fm.speed_ddot).abs() < 1e-6);
        assert!(((fb.psi_d - fa.psi_d) / (2.0 * h) - fm.rbar).abs() < 1e-6);
        assert!(((fb.rbar - fa.rbar) / (2.0 * h) - fm.rbar_dot).abs() < 1e-6);
        let (sn, cs) = libm::sincos(fm.psi_d);
        assert!((fm.tangent[0] - cs).abs() < 1e-15 && (fm.tangent[1] - sn).abs() < 1e-15);
    }

    /// The snap at `s` against the finite differences of the third
    /// derivative (m/s⁴), away from a joint where it jumps.
    fn fd_snap(traj: &impl Reference, s: f64) {
        let h = 1e-5;
        let (a, b, snap) = (traj.sample(s - h), traj.sample(s + h), traj.snap(s));
        for (i, want) in snap.into_iter().enumerate() {
            let d4 = (b.d3[i] - a.d3[i]) / (2.0 * h);
            assert!((d4 - want).abs() < 1e-9, "d4 at {s}: {d4} vs {want}");
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for traj in PRESETS.map(|p| p.trajectory) {
            for s in [10.0, 49.0, 60.0, 123.4, 333.3] {
                fd_check(&traj, s);
            }
            // 60 s is where the missions' start ends and their snap jumps.
            for s in [10.0, 49.0, 60.5, 123.4, 333.3] {
                fd_snap(&traj, s);
            }
        }
    }

    /// The snap, the fourth derivative, across the survey's start (its
    /// ease), across its first corner (the septic's, which is where it is
    /// largest) and on the straight after it; and on the circle and the
    /// sinusoid, where it is nowhere zero. Each is checked against the
    /// finite differences of the third derivative.
    #[test]
    fn the_snap_matches_finite_differences_across_a_corner() {
        let survey = Waypoints::survey();
        let (t0, t1) = survey.turn_times(1).unwrap();
        let mut largest = 0.0f64;
        for j in 0..=40 {
            // From 1 s before the turn to 1 s after, never on a joint.
            let s = t0 - 1.0 + (t1 - t0 + 2.0) * (j as f64 + 0.5) / 41.0;
            fd_snap(&survey, s);
            largest = largest.max(libm::hypot(survey.snap(s)[0], survey.snap(s)[1]));
        }
        assert!(largest > 1e-4, "{largest}");
        assert_eq!(survey.snap(t1 + 0.5), [0.0; 2]);
        // The ease from 40 s to 60 s: 6 a (2 tau - 1) / Tb², Tb = 20 s.
        let [sx, sy] = survey.snap(45.0);
        assert!((libm::hypot(sx, sy) - 0.5 * 6.0 * 0.02 / 400.0).abs() < 1e-18);
        for s in (0..30).map(|j| 0.7 + j as f64 * 2.1) {
            fd_snap(&survey, s);
        }
        for traj in [Trajectory::CIRCLE, Trajectory::SINUSOID_AS_PRINTED] {
            for s in [50.5, 77.7, 200.0] {
                fd_snap(&traj, s);
                assert_ne!(traj.snap(s), [0.0; 2]);
            }
        }
    }

    /// The quartic segment: its snap is the one given, its derivatives
    /// are those of its position, and with snap 0 it is the cubic.
    #[test]
    fn the_quartic_segment_holds_its_snap() {
        let seg = Taylor::of(&Trajectory::CIRCLE, 120.0);
        assert_eq!(seg.snap(130.0), Trajectory::CIRCLE.snap(120.0));
        for s in [120.0, 120.37, 125.0] {
            fd_check(&seg, s);
            fd_snap(&seg, s);
        }
        assert_eq!(seg.sample(120.0), Trajectory::CIRCLE.sample(120.0));
        // A second on, the quartic misses the circle by R w⁵ / 120 =
        // 2.1e-8 m at most, the cubic by about R w⁴ / 24 = 2.7e-6 m.
        let cubic = Taylor::new(120.0, seg.at);
        let at = Trajectory::CIRCLE.sample(121.0).p;
        let miss = |t: &Taylor| {
            let p = t.sample(121.0).p;
            libm::hypot(p[0] - at[0], p[1] - at[1])
        };
        assert!(miss(&seg) < 2.2e-8, "{}", miss(&seg));
        assert!(miss(&cubic) > 2.5e-6, "{}", miss(&cubic));
        let (c, q) = (cubic.sample(121.0), seg.sample(121.0));
        for i in 0..2 {
            assert!((q.p[i] - c.p[i] - seg.snap[i] / 24.0).abs() < 1e-12);
            assert!((q.d3[i] - c.d3[i] - seg.snap[i]).abs() < 1e-18);
        }
        // A snap that is not finite is refused under its name.
        let e = seg.with_snap([0.0, f64::NAN]).validate().unwrap_err();
        assert_eq!(e.name, "sy_ref");
    }

    #[test]
    fn default_readings_are_continuous_at_the_junction() {
        for traj in [Trajectory::CIRCLE, Trajectory::STRAIGHT] {
            let before = traj.sample(50.0 - 1e-9);
            let after = traj.sample(50.0);
            assert!((before.p[0] - after.p[0]).abs() < 1e-6);
            assert!((before.p[1] - after.p[1]).abs() < 1e-6);
            let (sb, sa) = (
                PathFrame::from_sample(&before).speed,
                PathFrame::from_sample(&after).speed,
            );
            assert!((sb - 1.0).abs() < 1e-6 && (sa - 1.0).abs() < 1e-9);
        }
        // Any sine reading starts at an angle: the heading jumps by
        // atan(A k) = 17.7 deg and the speed by sqrt(1 + (A k)²).
        let before = Trajectory::SINUSOID.sample(50.0 - 1e-9);
        let after = Trajectory::SINUSOID.sample(50.0);
        assert!((before.p[0] - after.p[0]).abs() < 1e-6 && after.p[1] == 0.0);
        let f = PathFrame::from_sample(&after);
        assert!((f.psi_d.to_degrees() - 17.74).abs() < 0.01);
        assert!((f.speed - 1.1024f64.sqrt()).abs() < 1e-12);
        // The printed circle jumps 23 m in y_d and doubles the speed.
        let after = Trajectory::CIRCLE_AS_PRINTED.sample(50.0);
        assert_eq!(after.p[1], 23.0);
        assert!((PathFrame::from_sample(&after).speed - 2.0).abs() < 1e-12);
        // The circle has radius 25 m and yaw rate -0.04 rad/s (clockwise).
        let f = PathFrame::from_sample(&Trajectory::CIRCLE.sample(200.0));
        assert!((f.rbar + 0.04).abs() < 1e-12);
        assert!((f.speed - 1.0).abs() < 1e-12);
    }

    #[test]
    fn rest_point_uses_limits() {
        let f = PathFrame::from_sample(&Trajectory::CIRCLE.sample(0.0));
        assert_eq!(f.speed, 0.0);
        assert_eq!(f.psi_d, 0.0);
        assert_eq!(f.speed_dot, 0.02);
        assert_eq!(f.rbar, 0.0);
        assert_eq!(f.tangent, [1.0, 0.0]);
        assert!(f.rbar.is_finite() && f.speed_ddot.is_finite());
    }

    /// A curved start from rest: the rest-point yaw rate is the limit of
    /// eq. (8) along the path (regression: it was twice the limit).
    #[test]
    fn rest_point_yaw_rate_is_the_limit_on_a_curved_start() {
        struct Curved;
        impl Reference for Curved {
            fn sample(&self, s: f64) -> PathSample {
                PathSample {
                    p: [0.01 * s * s, 0.001 * s * s * s / 6.0],
                    d1: [0.02 * s, 0.0005 * s * s],
                    d2: [0.02, 0.001 * s],
                    d3: [0.0, 0.001],
                }
            }
            fn snap(&self, _s: f64) -> [f64; 2] {
                [0.0; 2]
            }
        }
        let at_rest = PathFrame::from_sample(&Curved.sample(0.0));
        let near = PathFrame::from_sample(&Curved.sample(1e-6));
        assert!((at_rest.rbar - 0.025).abs() < 1e-12, "{}", at_rest.rbar);
        assert!((near.rbar - at_rest.rbar).abs() < 1e-6);
        assert!((near.speed_dot - at_rest.speed_dot).abs() < 1e-6);
    }

    #[test]
    fn presets_are_found_by_name_and_number() {
        for (i, p) in PRESETS.iter().enumerate() {
            assert_eq!(Preset::by_name(p.name), Some(p));
            assert_eq!(Preset::by_index(i as i32 + 1), Some(p));
            assert!(p.trajectory.validate().is_ok(), "{}", p.name);
        }
        assert_eq!(Preset::by_name("ellipse"), None);
        assert_eq!(Preset::by_index(0), None);
        assert_eq!(Preset::by_index(8), None);
        assert_eq!(Preset::by_index(-1), None);
    }

    /// The named missions are the core's survey and zigzag once resolved;
    /// other shapes resolve to themselves.
    #[test]
    fn named_missions_resolve_to_their_waypoints() {
        let survey = Preset::by_name("survey").unwrap().trajectory;
        assert_eq!(survey.shape, Shape::Survey);
        assert_eq!(
            survey.resolved().shape,
            Shape::Waypoints(Waypoints::survey())
        );
        assert_eq!(
            Trajectory::ZIGZAG.resolved().shape.waypoints(),
            Some(Waypoints::zigzag())
        );
        assert_eq!(Trajectory::CIRCLE.resolved(), Trajectory::CIRCLE);
        assert_eq!(Trajectory::CIRCLE.shape.waypoints(), None);
        // Sampled by name or resolved, the same numbers.
        for t in [0.0, 61.0, 150.0, 1e4] {
            assert_eq!(survey.sample(t), survey.resolved().sample(t));
        }
        assert_eq!(survey.sample(150.0), Waypoints::survey().sample(150.0));
    }

    #[test]
    fn bad_shapes_are_refused() {
        let mut t = Trajectory::CIRCLE;
        t.shape = Shape::Circle {
            radius: -1.0,
            rate: 0.04,
            y_offset: 25.0,
        };
        assert_eq!(t.validate().unwrap_err().name, "radius");
        let mut t = Trajectory::SINUSOID;
        t.accel = f64::NAN;
        assert_eq!(t.validate().unwrap_err().name, "accel");
    }
}
