//! Tests of the reference types: derivatives against finite differences,
//! the limits at a point of rest, the presets and the named missions.

use super::frame::PathFrame;
use super::presets::{Preset, PRESETS};
use super::sample::{PathSample, Reference};
use super::taylor::Taylor;
use super::trajectory::{Shape, Trajectory};
use super::waypoints::mission::Waypoints;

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
