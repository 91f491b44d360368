//! Runs the paper's two scenarios, with and without the paper's
//! disturbance, and prints steady errors and peak controls; then runs the
//! printed gain set and shows where it stops.
//!
//! `cargo run --release -p auv-core --example paper_scenarios`

use auv_core::{Gains, Scenario, Simulation};

fn main() {
    println!(
        "{:<22} {:>12} {:>12} {:>10} {:>10} {:>10} {:>9}",
        "case", "pos_err[m]", "head_err[deg]", "|tau_u|[N]", "|tau_r|[Nm]", "|n|[rpm]", "D_r min"
    );
    let cases = [
        ("circle", Scenario::circle()),
        (
            "circle + disturbance",
            Scenario::circle().with_paper_disturbance(),
        ),
        ("sinusoid", Scenario::sinusoid()),
        (
            "sinusoid + disturb.",
            Scenario::sinusoid().with_paper_disturbance(),
        ),
    ];
    for (name, scenario) in cases {
        let mut sim = Simulation::new(scenario).expect("valid scenario");
        let (mut pos, mut head, mut tu, mut tr, mut n, mut dr) =
            (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, f64::INFINITY);
        let result = sim.run_until(500.0, |o| {
            if o.t >= 300.0 {
                pos = pos.max(o.pos_error);
                head = head.max(o.heading_error.abs().to_degrees());
            }
            tu = tu.max(o.tau_u.abs());
            tr = tr.max(o.tau_r.abs());
            n = n.max(o.n_p.abs()).max(o.n_s.abs());
            dr = dr.min(o.d_r);
        });
        match result {
            Ok(()) => println!(
                "{name:<22} {pos:>12.3e} {head:>12.3} {tu:>10.2} {tr:>10.3} {n:>10.0} {dr:>9.3}"
            ),
            Err(e) => println!("{name:<22} stopped: {e}"),
        }
    }
    let printed = Scenario {
        gains: Gains::AS_PRINTED,
        ..Scenario::circle()
    };
    let mut sim = Simulation::new(printed).expect("valid scenario");
    match sim.run_until(500.0, |_| {}) {
        Ok(()) => println!("printed gains (K2 = 2): ran to the end"),
        Err(e) => println!("printed gains (K2 = 2): {e}"),
    }
}
