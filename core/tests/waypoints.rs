//! The waypoint reference (docs/waypoints.md): C3 at every joint of random
//! missions, straight legs, the curvature bound, the speed floor, the
//! paper's law on the survey, and every bad input refused by name.

mod common;
use auv_core::thruster::RATED_THRUST;
use auv_core::waypoints::{self, Waypoints, MAX_TURN, SPEED_FLOOR};
use auv_core::{
    ControlMode, PathFrame, PathSample, Preset, Reference, Scenario, Simulation, Thrusters,
};
use common::Rng;

/// A random mission of `n` waypoints: legs of 60 to 160 m (the first
/// longer, for the start), turns of up to 145 deg either way, a random
/// cruise speed and a radius at or above the default.
fn random_mission(rng: &mut Rng, n: usize) -> Waypoints {
    loop {
        let speed = rng.uniform(0.4, 1.6);
        let radius = waypoints::default_turn_radius(speed).unwrap() * rng.uniform(1.0, 1.5);
        let mut points = vec![[rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)]];
        let mut heading = rng.uniform(-3.0, 3.0);
        for i in 1..n {
            if i > 1 {
                heading += rng.uniform(-145f64, 145.0).to_radians();
            }
            let len = rng.uniform(60.0, 160.0) * if i == 1 { 2.0 } else { 1.0 };
            let p = points[i - 1];
            points.push([p[0] + len * heading.cos(), p[1] + len * heading.sin()]);
        }
        if let Ok(m) = Waypoints::new(&points, speed, Some(radius)) {
            return m;
        }
    }
}

fn missions() -> Vec<Waypoints> {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut all = vec![Waypoints::survey(), Waypoints::zigzag()];
    for n in [2, 3, 5, 12, 30, 64] {
        all.push(random_mission(&mut rng, n));
    }
    all
}

fn parts(s: &PathSample) -> [[f64; 2]; 4] {
    [s.p, s.d1, s.d2, s.d3]
}

/// At every joint (and halfway between joints) the analytic derivatives
/// match central differences of the lower ones, and nothing jumps across
/// a joint beyond rounding: position, velocity, acceleration and jerk
/// agree 1e-9 s either side of it.
#[test]
fn every_joint_is_c3() {
    let mut joints_checked = 0;
    for m in missions() {
        let joints: Vec<f64> = m.joints().collect();
        assert_eq!(joints.len(), 2 * m.points().len() - 2);
        let mut times = joints.clone();
        times.extend(joints.windows(2).map(|w| 0.5 * (w[0] + w[1])));
        for &t in &times {
            // Smaller steps for the higher derivatives: at a joint the
            // derivative above the third jumps, so the central difference
            // of the acceleration is off by the snap times the step.
            for (k, h) in [(0, 1e-4), (1, 1e-5), (2, 1e-6)] {
                let (a, b, mid) = (m.sample(t - h), m.sample(t + h), m.sample(t));
                let (a, b, mid) = (parts(&a), parts(&b), parts(&mid));
                for i in 0..2 {
                    let fd = (b[k][i] - a[k][i]) / (2.0 * h);
                    let scale = 1.0 + mid[k + 1][i].abs();
                    assert!(
                        (fd - mid[k + 1][i]).abs() < 1e-6 * scale,
                        "derivative {} at t = {t}: {fd} vs {}",
                        k + 1,
                        mid[k + 1][i]
                    );
                }
            }
        }
        for &t in &joints {
            let (l, r) = (parts(&m.sample(t - 1e-9)), parts(&m.sample(t + 1e-9)));
            for k in 0..4 {
                for i in 0..2 {
                    let jump = (l[k][i] - r[k][i]).abs();
                    // Position moves U * 2e-9 m in the interval.
                    let allowed = if k == 0 { 5e-9 } else { 1e-9 };
                    assert!(jump < allowed, "derivative {k} jumps {jump} at t = {t}");
                }
            }
            joints_checked += 1;
        }
    }
    assert!(joints_checked > 200, "{joints_checked}");
}

/// Between the turns the reference lies on the line through the two
/// waypoints of its leg to 1e-9 m, at the cruise speed, without
/// acceleration or jerk; before the first turn and after the last
/// waypoint too.
#[test]
fn legs_are_straight() {
    for m in missions() {
        let n = m.points().len();
        let pts = m.points();
        let end = m.arrival_time() + 200.0;
        for leg in 1..n {
            let t0 = if leg == 1 {
                0.0
            } else {
                m.turn_times(leg - 1).unwrap().1
            };
            let t1 = m.turn_times(leg).map_or(end, |t| t.0);
            let (a, d) = (pts[leg - 1], m.direction(leg));
            for j in 0..=200 {
                let t = (t0 + (t1 - t0) * j as f64 / 200.0).min(t1);
                let s = m.sample(t);
                let off = (s.p[0] - a[0]) * d[1] - (s.p[1] - a[1]) * d[0];
                assert!(off.abs() < 1e-9, "leg {leg}, t = {t}: {off} m off the line");
                if j < 200 || leg == n - 1 {
                    assert_eq!(m.leg_at(t), leg, "t = {t}");
                }
                if t >= m.start_time() {
                    let f = PathFrame::from_sample(&s);
                    assert!((f.speed - m.cruise_speed()).abs() < 1e-12);
                    assert_eq!(s.d2, [0.0; 2]);
                    assert_eq!(s.d3, [0.0; 2]);
                }
            }
        }
        // The reference passes through the last waypoint and goes on.
        let last = pts[n - 1];
        let p = m.sample(m.arrival_time()).p;
        assert!(libm::hypot(p[0] - last[0], p[1] - last[1]) < 1e-9);
        assert_eq!(m.leg_at(end), n - 1);
    }
}

/// The curvature over every turn, sampled densely, never exceeds
/// `1 / turn_radius` and reaches it (the cut-back is no longer than the
/// bound needs); the speed stays above the floor after the start, and
/// [`Waypoints::min_speed`] and the pass distance are those sampled.
#[test]
fn turns_keep_the_curvature_bound_and_the_speed() {
    for m in missions() {
        let (bound, u) = (1.0 / m.turn_radius(), m.cruise_speed());
        for i in 1..m.points().len() - 1 {
            let (t0, t1) = m.turn_times(i).unwrap();
            let (mut kmax, mut vmin, mut closest) = (0.0f64, f64::INFINITY, f64::INFINITY);
            let w = m.points()[i];
            for j in 0..=20_000 {
                let t = t0 + (t1 - t0) * j as f64 / 20_000.0;
                let s = m.sample(t);
                let (speed, yaw_rate) = m.speed_and_yaw_rate(t);
                kmax = kmax.max((yaw_rate / speed).abs());
                vmin = vmin.min(speed);
                closest = closest.min(libm::hypot(s.p[0] - w[0], s.p[1] - w[1]));
                assert_eq!(
                    m.leg_at(t),
                    i + 1,
                    "a turn belongs to the leg it leads into"
                );
            }
            assert!(kmax <= bound, "curvature {kmax} > {bound}");
            if m.cut_back(i) > 0.5 * m.turn_radius() * 1.001 {
                assert!(kmax > bound * (1.0 - 1e-5), "{kmax} vs {bound}");
            }
            assert!(vmin >= SPEED_FLOOR * u && vmin >= m.min_speed() - 1e-9);
            assert!((closest - m.pass_distance(i)).abs() < 1e-6 * m.cut_back(i));
        }
        assert!(m.max_curvature() <= bound);
        for j in 0..=5000 {
            let t = m.start_time() + (m.arrival_time() - m.start_time()) * j as f64 / 5000.0;
            assert!(m.speed_and_yaw_rate(t).0 >= m.min_speed() - 1e-9);
        }
    }
}

/// The numbers docs/waypoints.md gives: the default radius, the survey's
/// corners and pass distance, the start.
#[test]
fn the_survey_and_its_numbers() {
    let m = Waypoints::survey();
    assert_eq!(m.points().len(), 12);
    assert!((m.turn_radius() - 5.7408).abs() < 1e-4);
    assert!((m.cut_back(1) - 9.4288).abs() < 1e-4, "{}", m.cut_back(1));
    assert!((m.pass_distance(1) - 2.7547).abs() < 1e-4);
    assert!((m.min_speed() - 0.97250).abs() < 1e-5, "{}", m.min_speed());
    assert!((m.start_time() - 60.0).abs() < 1e-12);
    // At the end of the start: the cruise speed at x = 0 on the first line.
    let s = m.sample(m.start_time());
    assert!(s.p[0].abs() < 1e-12 && s.p[1] == 0.0);
    assert_eq!(PathFrame::from_sample(&s).speed, 1.0);
    // Each line straight at 1 m/s for x in [0, 100].
    for line in 0..6 {
        let (i, y) = (2 * line + 1, 20.0 * line as f64);
        let (into, _) = m.turn_times(i).unwrap_or((m.arrival_time(), 0.0));
        let p = m.sample(into).p;
        let x_end = if line % 2 == 0 { 100.0 } else { 0.0 };
        assert!(
            (p[0] - x_end).abs() < 1e-9 && (p[1] - y).abs() < 1e-9,
            "{p:?}"
        );
    }
    // The first turn is to port: positive yaw rate (east to north).
    let (t0, t1) = m.turn_times(1).unwrap();
    assert!(m.speed_and_yaw_rate(0.5 * (t0 + t1)).1 > 0.1);
    let z = Waypoints::zigzag();
    assert!((z.pass_distance(2) - 6.9750).abs() < 1e-4);
    assert!((z.min_speed() - 0.86458).abs() < 1e-5);
}

/// The paper's law with the default gains and no disturbance tracks the
/// survey to 1e-6 m over the whole mission and 100 s beyond (the start is
/// on the reference, so there is no transient to leave out), with the
/// thrust of either thruster within the rating.
#[test]
fn the_paper_law_tracks_the_survey_within_the_rating() {
    let mission = Waypoints::survey();
    let scenario = Scenario {
        mode: ControlMode::Backstepping,
        ..Scenario::circle()
    };
    let mut sim = Simulation::with_waypoints(scenario, mission).unwrap();
    let th = Thrusters::JUBILEE;
    let (mut worst, mut peak, mut in_turn) = (0.0f64, 0.0f64, 0.0f64);
    let mut last_t = 0.0;
    sim.run_until(mission.arrival_time() + 100.0, |o| {
        worst = worst.max(o.pos_error);
        peak = peak.max(th.thrust(o.n_p).abs()).max(th.thrust(o.n_s).abs());
        if o.t > 160.0 && o.t < 176.0 {
            in_turn = in_turn.max(o.r.abs());
        }
        last_t = o.t;
    })
    .unwrap();
    assert!(last_t > 900.0);
    assert!(worst < 1e-6, "position error {worst} m");
    assert!(
        peak <= RATED_THRUST && peak > 0.7 * RATED_THRUST,
        "{peak} N"
    );
    // The vehicle did turn: about U / R at the top of the first turn.
    assert!(
        (in_turn - 1.0 / mission.turn_radius()).abs() < 0.01,
        "{in_turn}"
    );
    // It started on the reference, heading along the first leg.
    let o = Simulation::with_waypoints(scenario, mission)
        .unwrap()
        .outputs()
        .unwrap();
    assert!(o.pos_error < 1e-12 && o.psi == 0.0);
}

#[test]
fn bad_missions_are_refused_by_name() {
    let ok = [[0.0, 0.0], [100.0, 0.0], [100.0, 50.0]];
    let refused = |points: &[[f64; 2]], speed: f64, radius: Option<f64>| {
        let e = Waypoints::new(points, speed, radius).unwrap_err();
        (e.name, e.index, e.value)
    };
    assert!(Waypoints::new(&ok, 1.0, None).is_ok());
    assert_eq!(refused(&ok[..1], 1.0, None), ("waypoints", None, 1.0));
    assert_eq!(
        refused(&[[0.0; 2]; 65], 1.0, None),
        ("waypoints", None, 65.0)
    );
    let mut p = ok;
    p[2][1] = f64::NAN;
    assert_eq!(refused(&p, 1.0, None).0, "waypoints");
    assert_eq!(refused(&p, 1.0, None).1, Some(2));
    p[2][1] = f64::INFINITY;
    assert_eq!(
        refused(&p, 1.0, None),
        ("waypoints", Some(2), f64::INFINITY)
    );
    // A repeated point, a leg too short for its turns, a first leg too
    // short for the start from rest (34.8 m plus the turn's cut-back).
    assert_eq!(
        refused(&[[0.0, 0.0], [100.0, 0.0], [100.0, 0.0]], 1.0, None),
        ("waypoints", Some(2), 0.0)
    );
    let short = refused(
        &[[0.0, 0.0], [100.0, 0.0], [100.0, 15.0], [0.0, 15.0]],
        1.0,
        None,
    );
    assert_eq!((short.0, short.1), ("waypoints", Some(2)));
    assert_eq!(short.2, 15.0);
    let start = refused(&[[0.0, 0.0], [40.0, 0.0], [40.0, 50.0]], 1.0, None);
    assert_eq!((start.0, start.1, start.2), ("waypoints", Some(1), 40.0));
    assert!(Waypoints::new(&[[0.0, 0.0], [40.0, 0.0]], 1.0, None).is_ok());
    assert!(Waypoints::new(&[[0.0, 0.0], [34.0, 0.0]], 1.0, None).is_err());
    // A reversal and a turn sharper than 150 deg.
    let back = refused(&[[0.0, 0.0], [100.0, 0.0], [0.0, 0.0]], 1.0, None);
    assert_eq!((back.0, back.1), ("waypoints", Some(1)));
    assert!((back.2 - 180.0).abs() < 1e-12);
    let (s, c) = libm::sincos(MAX_TURN + 0.01);
    let sharp = [[0.0, 0.0], [100.0, 0.0], [100.0 + 100.0 * c, 100.0 * s]];
    assert_eq!(refused(&sharp, 1.0, None).1, Some(1));
    let (s, c) = libm::sincos(MAX_TURN - 0.01);
    let fine = [[0.0, 0.0], [100.0, 0.0], [100.0 + 100.0 * c, 100.0 * s]];
    assert!(Waypoints::new(&fine, 1.0, None).is_ok());
    // Cruise speed in [0.2, 2] m/s; radius in [1, 1000] m and one the
    // thrusters can hold.
    for speed in [0.19, 2.01, f64::NAN, f64::INFINITY, -1.0] {
        assert_eq!(refused(&ok, speed, None).0, "cruise_speed", "{speed}");
    }
    for radius in [0.99, 1000.5, f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(refused(&ok, 1.0, Some(radius)).0, "turn_radius", "{radius}");
    }
    let full = waypoints::smallest_radius(
        &auv_core::VehicleParams::JUBILEE,
        &Thrusters::JUBILEE,
        1.0,
        1.0,
    )
    .unwrap();
    assert!(full > 1.0 && full < waypoints::default_turn_radius(1.0).unwrap());
    assert_eq!(refused(&ok, 1.0, Some(0.99 * full)).0, "turn_radius");
    assert!(Waypoints::new(&ok, 1.0, Some(1.01 * full)).is_ok());
    assert!(
        Waypoints::new(&ok, 2.0, None).is_err(),
        "the start needs 139 m at 2 m/s"
    );
}

/// A scenario whose trajectory is the survey preset runs the survey: the
/// simulation holds the mission built, starts where `with_waypoints`
/// starts, and reports the leg and the reference's speed and yaw rate.
#[test]
fn the_survey_preset_is_the_survey_mission() {
    let scenario = Scenario {
        trajectory: Preset::by_name("survey").unwrap().trajectory,
        ..Scenario::circle()
    };
    let mut by_name = Simulation::new(scenario).unwrap();
    let mut by_mission = Simulation::with_waypoints(scenario, Waypoints::survey()).unwrap();
    assert_eq!(by_name.waypoints(), Some(&Waypoints::survey()));
    assert_eq!(by_name.state(), by_mission.state());
    assert_eq!(by_name.leg(), 1);
    let (t0, t1) = Waypoints::survey().turn_times(1).unwrap();
    by_name.run_until(0.5 * (t0 + t1), |_| {}).unwrap();
    by_mission.run_until(0.5 * (t0 + t1), |_| {}).unwrap();
    assert_eq!(by_name.state(), by_mission.state());
    assert_eq!(by_name.leg(), 2);
    let o = by_name.outputs().unwrap();
    let (speed, rate) = Waypoints::survey().speed_and_yaw_rate(by_name.time());
    assert_eq!((o.ubar_d, o.rbar_d), (speed, rate));
    assert!(o.rbar_d > 0.1, "{}", o.rbar_d);
    // The circle has no waypoints: leg 0, and its reference's speed and
    // yaw rate after the acceleration phase.
    let mut circle = Simulation::new(Scenario::circle()).unwrap();
    assert_eq!(circle.leg(), 0);
    circle.run_until(100.0, |_| {}).unwrap();
    let o = circle.outputs().unwrap();
    assert!((o.ubar_d - 1.0).abs() < 1e-12 && (o.rbar_d + 0.04).abs() < 1e-12);
}
