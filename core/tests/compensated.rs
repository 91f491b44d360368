//! The compensated law (docs/compensated.md) against its targets on the
//! paper's cases, 500 s at the default step: steady values are the maxima
//! over 300-500 s.

use auv_core::{ControlMode, Scenario, Simulation};

/// Per run: steady max position error (m), max position error from 60 s
/// on (m), transient peak (m), steady max |heading error| (deg), steady
/// max thrust of one thruster (N), the final disturbance estimate.
struct Run {
    steady: f64,
    after_60: f64,
    peak: f64,
    heading_deg: f64,
    thrust: f64,
    estimate: [f64; 3],
}

fn run(scenario: Scenario, sway: impl Fn(f64) -> Option<f64>) -> Run {
    let lever = scenario.thrusters.lever;
    let mut sim = Simulation::new(scenario).expect("valid scenario");
    let mut r = Run {
        steady: 0.0,
        after_60: 0.0,
        peak: 0.0,
        heading_deg: 0.0,
        thrust: 0.0,
        estimate: [0.0; 3],
    };
    let mut record = |o: &auv_core::Outputs| {
        r.peak = r.peak.max(o.pos_error);
        if o.t >= 60.0 {
            r.after_60 = r.after_60.max(o.pos_error);
        }
        if o.t >= 300.0 {
            r.steady = r.steady.max(o.pos_error);
            r.heading_deg = r.heading_deg.max(o.heading_error.abs().to_degrees());
            let (tp, ts) = (
                0.5 * (o.tau_u + o.tau_r / lever),
                0.5 * (o.tau_u - o.tau_r / lever),
            );
            r.thrust = r.thrust.max(tp.abs()).max(ts.abs());
        }
        r.estimate = o.tau_dis_hat;
    };
    record(&sim.outputs().unwrap());
    while sim.time() < 500.0 - 1e-9 {
        if let Some(y) = sway(sim.time()) {
            let [x, _, n] = scenario.disturbance;
            sim.set_disturbance([x, y, n]).unwrap();
        }
        sim.step().expect("no margin stop");
        record(&sim.outputs().unwrap());
    }
    r
}

fn compensated(s: Scenario) -> Scenario {
    Scenario {
        mode: ControlMode::Compensated,
        ..s
    }
}

/// The compensated law without its extension (C10-C14): no integral part,
/// no current estimate, the observer bandwidth of 1 1/s it had before the
/// extension; this is the law of docs/compensated.md sections 1-7.
fn without_extension(s: Scenario) -> Scenario {
    let mut s = compensated(s);
    s.observer.l = 1.0;
    s.observer.k_int = 0.0;
    s.observer.k_cur = 0.0;
    s
}

#[test]
fn meets_the_specification_under_the_papers_disturbance() {
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        let paper = run(base.with_paper_disturbance(), |_| None);
        let comp = run(without_extension(base.with_paper_disturbance()), |_| None);
        // The paper's law: about 1.1 m (docs/reproduction.md); it has no
        // observer, and reports a zero estimate.
        assert!(paper.steady > 1.0, "paper's law {}", paper.steady);
        assert_eq!(paper.estimate, [0.0; 3]);
        // Measured: 7.4e-13 m (circle), 1.5e-12 m (sinusoid).
        assert!(comp.steady <= 1e-9, "steady {}", comp.steady);
        // Within Table I's 0.5 m over the whole run, the start from rest
        // included (measured peak 0.479 m at 10.2 s; with L_obs = 0.5 it
        // was 0.515 m), and close to the path from 60 s on.
        assert!(comp.peak <= 0.49, "peak {}", comp.peak);
        assert!(comp.after_60 <= 0.05, "after 60 s {}", comp.after_60);
        // Steady thrust within the 2.9 kgf rating (measured about 7 N).
        assert!(comp.thrust <= auv_core::thruster::RATED_THRUST);
        // The estimate is the disturbance.
        for (e, d) in comp.estimate.iter().zip(auv_core::sim::PAPER_DISTURBANCE) {
            assert!((e - d).abs() < 1e-9, "{:?}", comp.estimate);
        }
        // The vehicle crabs into the side force: 4-6 deg, beyond the
        // +-2 deg heading limit (measured 5.2 deg circle, 4.4 sinusoid).
        assert!(
            (4.0..6.0).contains(&comp.heading_deg),
            "{}",
            comp.heading_deg
        );
    }
}

#[test]
fn without_disturbance_it_is_the_papers_law() {
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        let paper = run(base, |_| None);
        for comp in [
            run(compensated(base), |_| None),
            run(without_extension(base), |_| None),
        ] {
            assert!(comp.steady <= 1e-6 && paper.steady <= 1e-6);
            assert!(
                (comp.peak - paper.peak).abs() < 1e-6,
                "{} {}",
                comp.peak,
                paper.peak
            );
            assert!(comp.estimate.iter().all(|e| e.abs() < 1e-9));
        }
    }
    // Transient peak on the circle: 0.036 m (target 0.05 m).
    assert!(run(compensated(Scenario::circle()), |_| None).peak <= 0.05);
}

#[test]
fn a_slowly_varying_sway_force_is_tracked() {
    // Sway 5 N +- 2 N with a period of 100 s, surge and yaw as in the paper.
    let sway = |t: f64| Some(5.0 + 2.0 * (2.0 * core::f64::consts::PI * t / 100.0).sin());
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        let comp = run(without_extension(base.with_paper_disturbance()), sway);
        // Measured 0.016 m (circle), 0.017 m (sinusoid); target 0.1 m.
        assert!(comp.steady <= 0.05, "steady {}", comp.steady);
    }
}

#[test]
fn control_terms_are_those_of_the_compensated_law() {
    let mut sim = Simulation::new(without_extension(
        Scenario::circle().with_paper_disturbance(),
    ))
    .unwrap();
    sim.advance(100.0).unwrap();
    let (terms, o) = (sim.control_terms().unwrap(), sim.outputs().unwrap());
    // No saturation: the thrust acting is the law's demand.
    assert_eq!((terms.tau_u, terms.tau_r), (o.tau_u, o.tau_r));
}

/// With its extension (the default), the law still meets the goal under
/// the paper's body disturbance alone, though not at the numerical floor:
/// until the heading has turned enough, the estimate cannot tell the body
/// force from a current, and takes part of it for one (docs/compensated.md
/// section 9).
#[test]
fn with_the_current_estimate_the_papers_disturbance_stays_within_the_goal() {
    let sway = |t: f64| Some(5.0 + 2.0 * (2.0 * core::f64::consts::PI * t / 100.0).sin());
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        let comp = run(compensated(base.with_paper_disturbance()), |_| None);
        // Measured 3.1e-3 m (circle), 1.9e-3 m (sinusoid).
        assert!(comp.steady <= 0.01, "steady {}", comp.steady);
        // Measured peak 0.463 m: within Table I's 0.5 m from the start.
        assert!(comp.peak <= 0.49, "peak {}", comp.peak);
        assert!(comp.thrust <= auv_core::thruster::RATED_THRUST);
        // Measured 4.7e-3 m (circle), 7.6e-3 m (sinusoid).
        let varying = run(compensated(base.with_paper_disturbance()), sway);
        assert!(varying.steady <= 0.02, "varying {}", varying.steady);
    }
}
