//! The paper's trajectories, [`Trajectory`]: an acceleration phase
//! `x_d = a s² / 2, y_d = 0` for `s < s0` (a = 0.02 m/s², s0 = 50 s, so the
//! speed reaches 1 m/s at `s0`), then a [`Shape`]: a circle, a sinusoid or
//! a straight line in `q = s - s0` (docs/paper-notes.md section 4), a
//! waypoint mission, or a reference given from outside. The path
//! parameter is time (`s = t`).

use crate::error::ParamError;

use super::sample::{PathSample, Reference};
use super::taylor::Taylor;
use super::waypoints::mission::Waypoints;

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
    /// that [`PRESETS`](super::presets::PRESETS) stays a constant;
    /// [`Trajectory::resolved`] (which a [`Simulation`](crate::Simulation)
    /// applies when it is built) turns it into [`Shape::Waypoints`].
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
