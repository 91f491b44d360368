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

/// How the reference within a communication step is made.
#[derive(Clone, Copy, PartialEq)]
enum Within {
    /// The inputs held: every RK4 stage reads the sample of the step's
    /// start (what a host that holds inputs gives model exchange).
    Hold,
    /// The cubic Taylor segment, the snap left at 0.
    Cubic,
    /// The quartic Taylor segment.
    Quartic,
    /// Every RK4 stage reads the reference at its own time, as [`Within::Hold`]
    /// is integrated: the check of that integration.
    Exact,
}

/// The largest distance (m) from `from` (s) to `end` between the run of
/// `reference` inside and that given its sample every `every` internal
/// steps of 0.01 s, the communication step of `every` × 0.01 s, extended
/// `within` it. The held inputs are integrated by the core's RK4 over
/// [`Simulation::rhs`], a segment at each stage's time holding them
/// (and [`Within::Exact`] so).
fn given_every(reference: Trajectory, within: Within, every: usize, from: f64, end: f64) -> f64 {
    let scenario = Scenario {
        trajectory: reference,
        ..Scenario::circle()
    };
    let mut inside = Simulation::new(scenario).unwrap();
    let mut fed = Simulation::new(Scenario {
        trajectory: Trajectory::external(Taylor::of(&reference, 0.0)),
        ..scenario
    })
    .unwrap();
    let h = scenario.step;
    let (mut x, mut given, mut worst) = (*fed.state(), 0.0, 0.0f64);
    for k in 0..(end / h).round() as usize {
        let t = k as f64 * h;
        if k % every == 0 {
            given = t;
            let seg = Taylor::of(&reference, t);
            let seg = if within == Within::Cubic {
                seg.with_snap([0.0; 2])
            } else {
                seg
            };
            fed.set_reference(seg).unwrap();
        }
        if within == Within::Hold || within == Within::Exact {
            let mut f = |s: f64, xs: &auv_core::sim::State| {
                let at = if within == Within::Hold { given } else { s };
                fed.set_reference(Taylor::new(s, reference.sample(at)))
                    .unwrap();
                fed.rhs(s, xs).unwrap()
            };
            let k1 = f(t, &x);
            let k2 = f(t + h / 2.0, &(x + k1 * (h / 2.0)));
            let k3 = f(t + h / 2.0, &(x + k2 * (h / 2.0)));
            let k4 = f(t + h, &(x + k3 * h));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        } else {
            fed.step().unwrap();
            x = *fed.state();
        }
        inside.step().unwrap();
        let b = inside.state();
        if inside.time() >= from {
            worst = worst.max((x[0] - b[0]).hypot(x[1] - b[1]));
        }
    }
    worst
}

/// Held inputs, the cubic and the quartic at communication steps of
/// 0.01, 0.05 and 0.1 s (the table of docs/external-reference.md), on the
/// survey (all of it) and on the circle from 100 s on (past the jump's
/// transient): held inputs cost first order in the step everywhere; the
/// cubic too where the jerk changes; the quartic second order in the
/// survey's turns, and on the circle, whose snap hardly changes, it adds
/// nothing to the jump's residual 1.0e-7 m at any of the three steps.
#[test]
fn the_orders_at_larger_communication_steps() {
    let survey = Trajectory::SURVEY.resolved();
    let study = |reference: Trajectory, from: f64, end: f64| {
        [Within::Hold, Within::Cubic, Within::Quartic]
            .map(|w| [1, 5, 10].map(|every| given_every(reference, w, every, from, end)))
    };
    let names = ["held", "cubic", "quartic"];
    let [s, c] = [
        (survey, 0.0, SURVEY_END),
        (Trajectory::CIRCLE, 100.0, 300.0),
    ]
    .map(|(r, from, end)| study(r, from, end));
    for (i, name) in names.iter().enumerate() {
        eprintln!(
            "{name}: survey {:.2e} {:.2e} {:.2e} m, circle from 100 s {:.2e} {:.2e} {:.2e} m",
            s[i][0], s[i][1], s[i][2], c[i][0], c[i][1], c[i][2]
        );
    }
    let first =
        |d: [f64; 3]| (4.0..6.5).contains(&(d[1] / d[0])) && (8.0..13.0).contains(&(d[2] / d[0]));
    let second = |d: [f64; 3]| {
        (18.0..32.0).contains(&(d[1] / d[0])) && (70.0..130.0).contains(&(d[2] / d[0]))
    };
    assert!(
        first(s[0]) && first(c[0]) && s[0][0] > 1e-3,
        "{:?} {:?}",
        s[0],
        c[0]
    );
    assert!(
        first(s[1]) && first(c[1]) && s[1][0] > 1e-4,
        "{:?} {:?}",
        s[1],
        c[1]
    );
    assert!(second(s[2]) && s[2][0] < 1e-5, "{:?}", s[2]);
    assert!(c[2].iter().all(|&d| d < 2e-7), "{:?}", c[2]);
    // The held inputs' integration, given the reference at each stage.
    let exact = given_every(survey, Within::Exact, 1, 0.0, SURVEY_END);
    eprintln!("each stage's own reference: survey {exact:.2e} m");
    assert!(exact < 1e-12, "{exact}");
}
