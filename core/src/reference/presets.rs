//! The named trajectories, [`PRESETS`], and the numbering of the FMUs'
//! `scenario` that follows them ([`SCENARIO_ITEMS`]).

use super::trajectory::Trajectory;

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
/// `static`, not a `const`: [`Shape`](super::trajectory::Shape) is 26 kB wide (it can hold a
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

/// The FMUs' values of `scenario` that every FMU of the project has, as
/// (name, value, description): the presets ([`PRESETS`]) numbered from 1,
/// then `waypoints`, the mission of the String parameter `waypoints`.
pub const SCENARIO_ITEMS: [(&str, i32, &str); PRESETS.len() + 1] = {
    let mut items = [("", 0, ""); PRESETS.len() + 1];
    let mut i = 0;
    while i < PRESETS.len() {
        items[i] = (PRESETS[i].name, i as i32 + 1, PRESETS[i].description);
        i += 1;
    }
    items[i] = (
        "waypoints",
        i as i32 + 1,
        "waypoint mission through the points of the String parameter waypoints, \
         at cruise_speed on turn_radius",
    );
    items
};
