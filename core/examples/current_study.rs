//! Both laws under an earth-fixed current (docs/current.md,
//! docs/compensated.md section 9): for the circle and the sinusoid,
//! currents of 0.1, 0.2 and 0.3 m/s from 8 directions (every 45 deg), with
//! and without the paper's body disturbance, 500 s each. Per group of 8
//! directions it prints the worst steady position error (max over
//! 300-500 s), the latest time from which the error stays within 0.5 m,
//! the largest steady thrust of one thruster and the number of runs that
//! stopped:
//!
//! ```text
//! cargo run --release -p auv-core --example current_study          # summary
//! cargo run --release -p auv-core --example current_study -- csv   # one row per run
//! ```
//!
//! For tuning, the environment variables `L_OBS`, `K_INT`, `K_CUR` replace
//! the compensated law's defaults, `SPEEDS` (e.g. `0.2` or `0.1,0.3`) the
//! current speeds, and `ONLY_COMP` leaves out the paper's law.

use auv_core::current::Current;
use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{ControlMode, Scenario, Simulation};

/// One run's figures of merit.
struct Row {
    /// Max position error over 300-500 s, m.
    steady: f64,
    /// Time from which the error stays within 0.5 m, s; infinite if it
    /// never does.
    within: f64,
    /// Max thrust of one thruster over 300-500 s, N.
    thrust: f64,
    /// Why the run stopped, if it did.
    stop: Option<String>,
}

fn run(s: Scenario) -> Row {
    let th = s.thrusters;
    let mut sim = Simulation::new(s).expect("a valid scenario");
    let (mut steady, mut thrust, mut last_out) = (0.0f64, 0.0f64, None);
    let res = sim.run_until(500.0, |o| {
        if o.pos_error > 0.5 {
            last_out = Some(o.t);
        }
        if o.t >= 300.0 {
            steady = steady.max(o.pos_error);
            let t = |n: f64| (th.k * n * n.abs()).abs();
            thrust = thrust.max(t(o.n_p)).max(t(o.n_s));
        }
    });
    let stop = res.err().map(|e| e.to_string());
    Row {
        steady,
        within: match last_out {
            _ if stop.is_some() => f64::INFINITY,
            None => 0.0,
            Some(t) if t < 499.0 => t,
            Some(_) => f64::INFINITY,
        },
        thrust,
        stop,
    }
}

/// The number in the environment variable `name`, if set.
fn env(name: &str) -> Option<f64> {
    let v = std::env::var(name).ok()?;
    Some(
        v.parse()
            .unwrap_or_else(|_| panic!("{name} = {v} is not a number")),
    )
}

fn main() {
    let csv = std::env::args().nth(1).as_deref() == Some("csv");
    let speeds: Vec<f64> = match std::env::var("SPEEDS") {
        Ok(v) => v
            .split(',')
            .map(|x| x.parse().expect("SPEEDS: numbers"))
            .collect(),
        Err(_) => vec![0.1, 0.2, 0.3],
    };
    let laws: &[ControlMode] = if std::env::var("ONLY_COMP").is_ok() {
        &[ControlMode::Compensated]
    } else {
        &[ControlMode::Backstepping, ControlMode::Compensated]
    };
    if csv {
        println!("law,path,disturbance,speed,direction_deg,steady_m,within_0_5_m_from_s,steady_thrust_n,stop");
    }
    for &mode in laws {
        for (path, base) in [
            ("circle", Scenario::circle()),
            ("sinusoid", Scenario::sinusoid()),
        ] {
            for dis in [false, true] {
                for &speed in &speeds {
                    let (mut steady, mut within, mut thrust, mut stops) =
                        (0.0f64, 0.0f64, 0.0f64, 0);
                    for k in 0..8 {
                        let dir = f64::from(k) * 45.0;
                        let mut s = base;
                        s.mode = mode;
                        s.observer.l = env("L_OBS").unwrap_or(s.observer.l);
                        s.observer.k_int = env("K_INT").unwrap_or(s.observer.k_int);
                        s.observer.k_cur = env("K_CUR").unwrap_or(s.observer.k_cur);
                        if dis {
                            s.disturbance = PAPER_DISTURBANCE;
                        }
                        s.current = Current::new(speed, dir.to_radians());
                        let r = run(s);
                        if csv {
                            println!(
                                "{},{path},{dis},{speed},{dir},{:e},{},{:.3},{}",
                                mode.name(),
                                r.steady,
                                r.within,
                                r.thrust,
                                r.stop.as_deref().unwrap_or("").replace(',', ";")
                            );
                        }
                        steady = steady.max(r.steady);
                        within = within.max(r.within);
                        thrust = thrust.max(r.thrust);
                        stops += usize::from(r.stop.is_some());
                    }
                    if !csv {
                        println!(
                            "{:<13} {path:<9} disturbance {:<3} V_c = {speed} m/s: steady <= {steady:.3e} m, \
                             within 0.5 m from {within:>6.2} s, steady thrust <= {thrust:.2} N, {stops} of 8 stopped",
                            mode.name(),
                            if dis { "yes" } else { "no" },
                        );
                    }
                }
            }
        }
    }
}
