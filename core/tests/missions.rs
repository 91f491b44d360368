//! Every mission a user can draw runs (docs/waypoints.md): seeded random
//! missions of 2 to 64 waypoints in any directions, at cruise speeds of
//! 0.2 to 2 m/s, with the default radius and explicit ones, complete with
//! the paper's law and the compensated law in still water, under the
//! paper's disturbance and in a 0.2 m/s current from a random direction,
//! and from starts away from the mission; malformed mission texts are
//! refused with the position named.

mod common;
use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::waypoints::{self, Waypoints, MAX_TURN};
use auv_core::{ControlMode, Current, Scenario, Simulation, Thrusters};
use common::Rng;
use std::sync::Mutex;

/// How many missions: `AUV_MISSIONS` or 1 000.
fn count() -> usize {
    std::env::var("AUV_MISSIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000)
}

/// A drawn mission: its points, cruise speed and explicit radius (`None`:
/// the default).
#[derive(Clone, Debug)]
struct Draw {
    points: Vec<[f64; 2]>,
    speed: f64,
    radius: Option<f64>,
}

/// A random mission: 2 to 64 points (the count log-uniform, so that short
/// and long missions are both common), a first heading and turns of up to
/// 5 deg short of `MAX_TURN` either way, a cruise speed in [0.2, 2] m/s,
/// half with the default radius and half with one of 1 to 2 times it
/// (at least 1 m), and legs drawn from 1 to 2.5 times what their turns
/// need: a leg the mission refuses as too short is lengthened until it
/// fits.
fn draw(rng: &mut Rng) -> Draw {
    let n = libm::exp(rng.uniform(libm::log(2.0), libm::log(65.0))) as usize;
    let n = n.clamp(2, 64);
    let speed = rng.uniform(0.2, 2.0);
    let default = waypoints::default_turn_radius(speed).unwrap();
    let radius = (rng.uniform(0.0, 1.0) < 0.5).then(|| (default * rng.uniform(1.0, 2.0)).max(1.0));
    let r = radius.unwrap_or(default);
    let start = [rng.uniform(-300.0, 300.0), rng.uniform(-300.0, 300.0)];
    let mut heading = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    let limit = MAX_TURN - 5f64.to_radians();
    let mut headings = vec![heading];
    for _ in 2..n {
        heading += rng.uniform(-limit, limit);
        headings.push(heading);
    }
    // What a leg needs, roughly: the cut-backs of its two turns (R tan of
    // half the turn) and a little straight; the first leg also the start.
    let cut = |turn: f64| r * libm::tan(0.5 * turn.abs()) + 0.5 * r;
    let mut lens: Vec<f64> = (0..n - 1)
        .map(|i| {
            let before = if i > 0 {
                cut(headings[i] - headings[i - 1])
            } else {
                0.0
            };
            let after = if i + 2 < n {
                cut(headings[i + 1] - headings[i])
            } else {
                0.0
            };
            (before + after + 0.5 * r) * rng.uniform(1.0, 1.5)
        })
        .collect();
    lens[0] += 35.0 * speed * speed;
    loop {
        let mut points = vec![start];
        for (h, l) in headings.iter().zip(&lens) {
            let p = points[points.len() - 1];
            points.push([p[0] + l * libm::cos(*h), p[1] + l * libm::sin(*h)]);
        }
        match Waypoints::new(&points, speed, radius) {
            Ok(_) => {
                return Draw {
                    points,
                    speed,
                    radius,
                }
            }
            Err(e) => {
                let i = e.index.expect("only a leg too short is refused") - 1;
                assert!(e.value > 0.0 && i < lens.len(), "{e}");
                lens[i] *= 1.1;
            }
        }
    }
}

/// What a run did: the error that stopped it, if any, the steps taken
/// and the position error at the end, m.
struct Outcome {
    error: Option<String>,
    steps: u64,
    final_error: f64,
}

/// Runs `scenario` on `mission` to 30 s past the arrival at the last
/// waypoint.
fn run(scenario: Scenario, mission: Waypoints) -> Outcome {
    let mut sim = Simulation::with_waypoints(scenario, mission).unwrap();
    let n = libm::ceil((mission.arrival_time() + 30.0) / scenario.step) as u64;
    for i in 0..n {
        if let Err(e) = sim.step() {
            let error = Some(e.to_string());
            return Outcome {
                error,
                steps: i,
                final_error: f64::NAN,
            };
        }
    }
    let final_error = sim.outputs().unwrap().pos_error;
    Outcome {
        error: None,
        steps: n,
        final_error,
    }
}

/// The conditions of each mission: the sea, and where the vehicle starts.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Case {
    StillWater,
    PaperDisturbance,
    Current,
    /// At rest up to 50 m from the first waypoint, heading anywhere, in
    /// still water, with the thrusters saturating at their rating.
    Away,
}

const CASES: [Case; 4] = [
    Case::StillWater,
    Case::PaperDisturbance,
    Case::Current,
    Case::Away,
];
const MODES: [ControlMode; 2] = [ControlMode::Backstepping, ControlMode::Compensated];

/// The scenario of `case` for a mission drawn with `seed`.
fn scenario(mode: ControlMode, case: Case, first: [f64; 2], seed: u64) -> Scenario {
    let mut rng = Rng(seed | 1);
    let direction = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    let base = Scenario {
        mode,
        ..Scenario::circle()
    };
    match case {
        Case::StillWater => base,
        Case::PaperDisturbance => Scenario {
            disturbance: PAPER_DISTURBANCE,
            ..base
        },
        Case::Current => Scenario {
            current: Current::new(0.2, direction),
            ..base
        },
        Case::Away => {
            let (range, bearing) = (rng.uniform(0.0, 50.0), rng.uniform(-3.2, 3.2));
            let psi = rng.uniform(-3.2, 3.2);
            let x = first[0] + range * libm::cos(bearing);
            let y = first[1] + range * libm::sin(bearing);
            let thrusters = Thrusters {
                saturate: true,
                ..Thrusters::JUBILEE
            };
            Scenario {
                initial: Some([x, y, psi, 0.0, 0.0, 0.0]),
                thrusters,
                ..base
            }
        }
    }
}

#[test]
fn every_drawn_mission_completes() {
    let n = count();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let draws: Vec<(Draw, u64)> = (0..n).map(|_| (draw(&mut rng), rng.0)).collect();
    let t0 = std::time::Instant::now();
    let results = Mutex::new(Vec::new());
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|s| {
        for k in 0..threads {
            let (draws, results) = (&draws, &results);
            s.spawn(move || {
                for (i, (d, seed)) in draws.iter().enumerate().skip(k).step_by(threads) {
                    let mission = Waypoints::new(&d.points, d.speed, d.radius).unwrap();
                    for mode in MODES {
                        for case in CASES {
                            let o = run(scenario(mode, case, d.points[0], *seed), mission);
                            results.lock().unwrap().push((i, mode, case, o));
                        }
                    }
                }
            });
        }
    });
    let results = results.into_inner().unwrap();
    let steps: u64 = results.iter().map(|r| r.3.steps).sum();
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "{n} missions, {} runs, {steps} steps in {dt:.1} s ({:.0} ns a step on {threads} threads)",
        results.len(),
        dt * 1e9 * threads as f64 / steps as f64
    );
    for mode in MODES {
        for case in CASES {
            let worst = results
                .iter()
                .filter(|r| r.1 == mode && r.2 == case)
                .map(|r| r.3.final_error)
                .fold(0.0f64, f64::max);
            println!("{mode:?}, {case:?}: largest position error at the end {worst:.3e} m");
        }
    }
    // On the reference in still water both laws track every mission to
    // the RK4 step's rounding; the compensated law holds the paper's
    // disturbance within Table I's 0.5 m.
    let worst = |mode: ControlMode, case: Case| {
        results
            .iter()
            .filter(|r| r.1 == mode && r.2 == case && r.3.error.is_none())
            .map(|r| r.3.final_error)
            .fold(0.0f64, f64::max)
    };
    for mode in MODES {
        assert!(worst(mode, Case::StillWater) < 1e-6, "{mode:?}");
    }
    assert!(worst(ControlMode::Compensated, Case::PaperDisturbance) < 0.5);
    let failures: Vec<String> = results
        .iter()
        .filter_map(|(i, mode, case, o)| {
            let d = &draws[*i].0;
            o.error
                .as_ref()
                .map(|e| format!("mission {i} {d:?}, {mode:?}, {case:?}: {e}"))
        })
        .collect();
    for f in failures.iter().take(20) {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {} runs stopped",
        failures.len(),
        results.len()
    );
}

/// The FMUs' text of a mission's points, `"x1, y1; x2, y2"`, with each
/// point's first character: where its `x` begins, and where its `y`.
fn text_of(points: &[[f64; 2]]) -> (String, Vec<(usize, usize)>) {
    let mut text = String::new();
    let mut at = Vec::new();
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            text.push_str("; ");
        }
        let x = text.chars().count();
        text.push_str(&format!("{}, ", p[0]));
        let y = text.chars().count();
        text.push_str(&format!("{}", p[1]));
        at.push((x, y));
    }
    (text, at)
}

/// Malformed texts of drawn missions are refused at the character and
/// point where they go wrong; drawn missions with a repeated point or a
/// hairpin turn are refused naming that waypoint; nothing refused is
/// built, and every text of a drawn mission parses back to its points.
#[test]
fn malformed_missions_are_refused_where_they_go_wrong() {
    use auv_core::waypoints::text::parse;
    let mut rng = Rng(0x2f6b_4c1e_93a5_d7b1);
    let bad = ["abc", "NaN", "inf", "-inf", "1e999", "", "1.2.3", "0x10"];
    for _ in 0..count() {
        let d = draw(&mut rng);
        let (text, at) = text_of(&d.points);
        assert_eq!(parse(&text).unwrap(), d.points, "{text}");
        let n = d.points.len();
        let p = (rng.uniform(0.0, n as f64) as usize).min(n - 1);
        let token = bad[(rng.uniform(0.0, bad.len() as f64) as usize).min(bad.len() - 1)];
        let mut points: Vec<String> = text.split("; ").map(str::to_string).collect();
        let (expected, kind) = match rng.uniform(0.0, 4.0) as usize {
            // A coordinate that is not a finite number.
            0 => {
                let y = points[p].split(", ").nth(1).unwrap().to_string();
                points[p] = format!("{token}, {y}");
                (at[p].0, "number")
            }
            1 => {
                let x = points[p].split(", ").next().unwrap().to_string();
                points[p] = format!("{x}, {token}");
                (at[p].1, "number")
            }
            // A point without its comma.
            2 => {
                points[p] = points[p].replace(", ", " ");
                (at[p].0, "no comma")
            }
            // An empty point before point p: the refusal names where its
            // piece begins, just after the `;` before it.
            _ => {
                points.insert(p, " ".into());
                (at[p].0.saturating_sub(1), "an empty point")
            }
        };
        let broken = points.join("; ");
        let e = parse(&broken).unwrap_err();
        let named = format!(
            "waypoints refused at character {expected} (point {}): ",
            p + 1
        );
        assert!(e.starts_with(&named) && e.contains(kind), "{broken:?}: {e}");
        // A repeated point, and a turn back on the leg before.
        if n >= 2 {
            let mut repeated = d.points.clone();
            repeated.insert(p + 1, d.points[p]);
            if repeated.len() <= 64 {
                let e = Waypoints::new(&repeated, d.speed, d.radius).unwrap_err();
                assert_eq!(
                    (e.name, e.index, e.value),
                    ("waypoints", Some(p + 1), 0.0),
                    "{e}"
                );
            }
        }
        if n >= 3 {
            let k = 1 + (rng.uniform(0.0, (n - 2) as f64) as usize).min(n - 3);
            let mut hairpin = d.points.clone();
            let (a, b) = (d.points[k - 1], d.points[k]);
            hairpin[k + 1] = [b[0] + 0.5 * (a[0] - b[0]), b[1] + 0.5 * (a[1] - b[1])];
            let e = Waypoints::new(&hairpin, d.speed, d.radius).unwrap_err();
            assert_eq!((e.name, e.index), ("waypoints", Some(k)), "{e}");
            assert!((e.value - 180.0).abs() < 1e-6, "{e}");
        }
    }
    // More than 64 points, as text and as points.
    let many: Vec<[f64; 2]> = (0..65).map(|i| [40.0 * i as f64, 0.0]).collect();
    let e = parse(&text_of(&many).0).unwrap_err();
    assert!(e.contains("(point 65): more than 64 waypoints"), "{e}");
    let e = Waypoints::new(&many, 1.0, None).unwrap_err();
    assert_eq!((e.name, e.index, e.value), ("waypoints", None, 65.0));
}
