//! The external reference (docs/external-reference.md): the Taylor
//! segment is exact for a cubic, and a closed loop fed the circle preset's
//! own samples every 0.01 s through it follows the run with the circle
//! inside, to within 1e-5 m but in the eleven seconds after the
//! acceleration phase ends (its jump in acceleration), where within
//! 1e-3 m; extended to lower orders it is far worse. On the survey, whose
//! jerk changes over each step in the turns, it takes the snap (the
//! quartic) to follow the mission inside to within 1e-5 m; the cubic
//! misses it by more than 1e-4 m. Run with `--nocapture` for the measured
//! numbers (docs/external-reference.md).

use core::ops::Range;

use auv_core::{PathSample, Reference, Scenario, Simulation, Taylor, Trajectory};

/// The seconds after the jump in the circle's acceleration at 50 s,
/// where the cubic extension of the step before it misses the circle
/// (measured: 8.96e-5 m at most, 1.06e-5 m at 60.0 s, below 1e-5 m from
/// 60.2 s on).
const JUMP: Range<f64> = 50.0..61.0;

/// End of the circle's runs, s.
const END: f64 = 200.0;

/// End of the survey's runs, s: past its last turn (at 807 s), on the
/// straight after its last waypoint.
const SURVEY_END: f64 = 850.0;

/// The cubic `c0 + c1 s + c2 s² + c3 s³` in each coordinate, with its
/// derivatives.
fn cubic(c: [[f64; 4]; 2], s: f64) -> PathSample {
    let f = |k: [f64; 4]| {
        [
            k[0] + s * (k[1] + s * (k[2] + s * k[3])),
            k[1] + s * (2.0 * k[2] + 3.0 * s * k[3]),
            2.0 * k[2] + 6.0 * s * k[3],
            6.0 * k[3],
        ]
    };
    let (x, y) = (f(c[0]), f(c[1]));
    PathSample {
        p: [x[0], y[0]],
        d1: [x[1], y[1]],
        d2: [x[2], y[2]],
        d3: [x[3], y[3]],
    }
}

#[test]
fn the_segment_of_a_cubic_is_the_cubic_with_its_derivatives() {
    let c = [[3.0, -0.5, 0.02, -1e-3], [-7.0, 1.25, -0.04, 2e-3]];
    let t0 = 12.5;
    let seg = Taylor::new(t0, cubic(c, t0));
    for s in [t0, t0 + 0.005, t0 + 0.01, t0 + 1.0, t0 - 3.0, t0 + 40.0] {
        let (got, want) = (seg.sample(s).to_array(), cubic(c, s).to_array());
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let tol = 1e-12 * w.abs().max(1.0);
            assert!(
                (g - w).abs() <= tol,
                "{} at s = {s}: {g} vs {w}",
                PathSample::FIELDS[i].name
            );
        }
    }
    // At its own time it is the sample itself, bit for bit.
    assert_eq!(seg.sample(t0), cubic(c, t0));
}

#[test]
fn a_number_that_is_not_finite_is_refused_under_its_name() {
    let mut sim = Simulation::new(Scenario {
        trajectory: Trajectory::external(Taylor::new(0.0, Trajectory::CIRCLE.sample(0.0))),
        ..Scenario::circle()
    })
    .unwrap();
    let mut bad = Trajectory::CIRCLE.sample(0.0).to_array();
    bad[5] = f64::INFINITY;
    let e = sim
        .set_reference(Taylor::new(0.0, PathSample::from_array(bad)))
        .unwrap_err();
    assert_eq!(e.name, "ay_ref");
    assert!(e.value.is_infinite());
    // The same in the scenario the simulation is built from.
    bad[5] = 0.0;
    bad[0] = f64::NAN;
    let e = Simulation::new(Scenario {
        trajectory: Trajectory::external(Taylor::new(0.0, PathSample::from_array(bad))),
        ..Scenario::circle()
    })
    .unwrap_err();
    assert_eq!(e.name, "x_ref");
    // A trajectory that is not external takes no segment.
    let mut circle = Simulation::new(Scenario::circle()).unwrap();
    let e = circle
        .set_reference(Taylor::new(0.0, Trajectory::CIRCLE.sample(0.0)))
        .unwrap_err();
    assert_eq!(e.name, "scenario");
}

/// The largest distance between the positions of the run of `reference`
/// inside and that fed its samples at every step (0.01 s) through a
/// segment whose derivatives above `order` are zero (4: the snap too),
/// up to `end` (s): outside `jump` and within.
fn fed(reference: Trajectory, order: usize, end: f64, jump: Range<f64>) -> (f64, f64) {
    let given = |t: f64| {
        let mut a = reference.sample(t).to_array();
        a[2 * (order.min(3) + 1)..].fill(0.0);
        let snap = if order == 4 {
            reference.snap(t)
        } else {
            [0.0; 2]
        };
        Taylor::new(t, PathSample::from_array(a)).with_snap(snap)
    };
    let scenario = Scenario {
        trajectory: reference,
        ..Scenario::circle()
    };
    let mut inside = Simulation::new(scenario).unwrap();
    let mut fed = Simulation::new(Scenario {
        trajectory: Trajectory::external(given(0.0)),
        ..scenario
    })
    .unwrap();
    assert_eq!(fed.state(), inside.state(), "the start on the reference");
    let (mut outside, mut within) = (0.0f64, 0.0f64);
    while inside.time() < end - 1e-9 {
        let t = fed.time();
        fed.set_reference(given(t)).unwrap();
        fed.step().unwrap();
        inside.step().unwrap();
        let (a, b) = (fed.state(), inside.state());
        let d = (a[0] - b[0]).hypot(a[1] - b[1]);
        let t = inside.time();
        if jump.contains(&t) {
            within = within.max(d);
        } else {
            outside = outside.max(d);
        }
    }
    let names = ["", "first order", "quadratic", "cubic", "quartic"];
    eprintln!(
        "{}: max |p - p_inside| {outside:.3e} m outside [{}, {}) s, {within:.3e} m within",
        names[order], jump.start, jump.end
    );
    (outside, within)
}

/// [`fed`] on the circle to [`END`], outside and within [`JUMP`].
fn fed_against_inside(order: usize) -> (f64, f64) {
    fed(Trajectory::CIRCLE, order, END, JUMP)
}

/// [`fed`] on the survey, the whole of it (no jump of its acceleration).
fn survey_fed(order: usize) -> f64 {
    fed(Trajectory::SURVEY.resolved(), order, SURVEY_END, 0.0..0.0).0
}

#[test]
fn the_cubic_extension_follows_the_circle_inside() {
    let (outside, within) = fed_against_inside(3);
    assert!(outside < 1e-5, "{outside}");
    assert!(within < 1e-3, "{within}");
    // The path's position and velocity alone leave far more.
    let (outside, _) = fed_against_inside(1);
    assert!(outside > 1e-4, "{outside}");
}

/// The quartic on the circle: as close as the cubic outside the jump
/// (where the circle's snap, R w⁴ = 6.4e-5 m/s⁴, adds next to nothing
/// over a step), and closer within it.
#[test]
fn the_quartic_extension_follows_the_circle_inside() {
    let (outside, within) = fed_against_inside(4);
    assert!(outside < 1e-5, "{outside}");
    assert!(within < 1e-3, "{within}");
}

/// The survey fed from its own samples, with the snap, follows the
/// survey inside to within 1e-5 m over the whole mission; without it the
/// jerk held over each step in the turns leaves more than 1e-4 m.
#[test]
fn the_snap_makes_the_survey_follow_the_mission_inside() {
    let quartic = survey_fed(4);
    assert!(quartic < 1e-5, "{quartic}");
    let cubic = survey_fed(3);
    assert!(cubic > 1e-4, "{cubic}");
}

#[test]
fn each_order_left_out_costs_more() {
    let cubic = fed_against_inside(3).0;
    let quadratic = fed_against_inside(2).0;
    let first = fed_against_inside(1).0;
    assert!(quadratic > 10.0 * cubic, "{quadratic} vs {cubic}");
    assert!(first > 10.0 * quadratic, "{first} vs {quadratic}");
}

/// The start on the reference as given: the transformed point of eq. (10)
/// on its position, heading along its velocity, at rest.
#[test]
fn the_start_is_on_the_reference_as_given() {
    let at = PathSample {
        p: [10.0, 5.0],
        d1: [0.0, 1.0],
        ..PathSample::default()
    };
    let sim = Simulation::new(Scenario {
        trajectory: Trajectory::external(Taylor::new(0.0, at)),
        ..Scenario::circle()
    })
    .unwrap();
    let eps = sim.plant().coefficients().eps();
    let x = sim.state();
    assert_eq!([x[0], x[1]], [10.0, 5.0 - eps]);
    assert_eq!(x[2], core::f64::consts::FRAC_PI_2);
    assert!(x.iter().skip(3).all(|&v| v == 0.0));
    let o = sim.outputs().unwrap();
    assert_eq!((o.x_d, o.y_d, o.x_e, o.y_e), (10.0, 5.0, 0.0, 0.0));
}
