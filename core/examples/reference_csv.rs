//! Writes the core's own simulation of the paper cases as CSV, every
//! second, for comparison with the FMU:
//! `cargo run --release -p auv-core --example reference_csv -- OUTDIR`.
//!
//! Files: `circle.csv`, `circle_disturbed.csv`, `sinusoid.csv`,
//! `sinusoid_disturbed.csv`, `open_loop.csv` (tau_u = 9.53 N,
//! tau_r = 0.5 N m from rest).

use std::io::Write;

use auv_core::{ControlMode, Outputs, Scenario, Simulation};

fn write(dir: &str, name: &str, mut sim: Simulation, duration: f64) -> std::io::Result<()> {
    let path = format!("{dir}/{name}.csv");
    let mut out = std::io::BufWriter::new(std::fs::File::create(&path)?);
    // The core's output fields; `t` is called `time`, as in FMPy's results.
    let header: Vec<&str> = Outputs::FIELDS
        .iter()
        .map(|(n, _)| if *n == "t" { "time" } else { *n })
        .collect();
    writeln!(out, "{}", header.join(","))?;
    let every = (1.0 / sim.scenario().step).round() as u64;
    let mut n = 0u64;
    let mut rows = Vec::new();
    sim.run_until(duration, |o| {
        if n % every == 0 {
            let row: Vec<String> = o.to_array().iter().map(|v| format!("{v:?}")).collect();
            rows.push(row.join(","));
        }
        n += 1;
    })
    .map_err(|e| std::io::Error::other(e.to_string()))?;
    for row in rows {
        writeln!(out, "{row}")?;
    }
    Ok(())
}

fn main() -> std::io::Result<()> {
    let dir = std::env::args().nth(1).unwrap_or_else(|| ".".into());
    std::fs::create_dir_all(&dir)?;
    let sim = |s| Simulation::new(s).map_err(|e| std::io::Error::other(e.to_string()));
    write(&dir, "circle", sim(Scenario::circle())?, 500.0)?;
    write(
        &dir,
        "circle_disturbed",
        sim(Scenario::circle().with_paper_disturbance())?,
        500.0,
    )?;
    write(&dir, "sinusoid", sim(Scenario::sinusoid())?, 500.0)?;
    write(
        &dir,
        "sinusoid_disturbed",
        sim(Scenario::sinusoid().with_paper_disturbance())?,
        500.0,
    )?;
    let mut open = sim(Scenario {
        mode: ControlMode::OpenLoop,
        ..Scenario::circle()
    })?;
    open.set_open_loop(9.53, 0.5)
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    write(&dir, "open_loop", open, 200.0)?;
    Ok(())
}
