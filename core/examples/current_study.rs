//! The laws under an earth-fixed current (docs/current.md): steady position
//! error (300-500 s), the time from which the error stays within 0.5 m,
//! and the steady thrust of the busier thruster, for both laws, both paths,
//! currents of 0.1, 0.2 and 0.3 m/s from 8 directions, with and without the
//! paper's body disturbance:
//! `cargo run --release -p auv-core --example current_study [-- csv]`.

use auv_core::current::Current;
use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{ControlMode, Scenario, Simulation};

/// One run's figures of merit.
struct Row {
    steady: f64,
    within: Option<f64>,
    thrust: f64,
    stop: Option<String>,
}

fn run(s: Scenario) -> Row {
    s.current.validate().expect("a valid current");
    let th = s.thrusters;
    let mut sim = Simulation::new(s).expect("a valid scenario");
    let (mut steady, mut thrust, mut last_out) = (0.0f64, 0.0f64, None);
    let res = sim.run_until(500.0, |o| {
        if o.pos_error > 0.5 {
            last_out = Some(o.t);
        }
        if o.t >= 300.0 {
            steady = steady.max(o.pos_error);
            let t = |n: f64| th.k * n * n.abs();
            thrust = thrust.max(t(o.n_p).abs()).max(t(o.n_s).abs());
        }
    });
    Row {
        steady,
        within: match last_out {
            None => Some(0.0),
            Some(t) if t < 499.0 => Some(t),
            Some(_) => None,
        },
        thrust,
        stop: res.err().map(|e| e.to_string()),
    }
}

fn main() {
    let csv = std::env::args().nth(1).as_deref() == Some("csv");
    if csv {
        println!("law,path,disturbance,speed,direction_deg,steady_m,within_0_5_m_from_s,steady_thrust_n,stop");
    }
    let only_comp = std::env::var("ONLY_COMP").is_ok();
    for mode in [ControlMode::Backstepping, ControlMode::Compensated] {
        if only_comp && mode != ControlMode::Compensated {
            continue;
        }
        for (path, base) in [
            ("circle", Scenario::circle()),
            ("sinusoid", Scenario::sinusoid()),
        ] {
            for dis in [false, true] {
                let speeds: Vec<f64> = std::env::var("SPEEDS")
                    .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect())
                    .unwrap_or(vec![0.1, 0.2, 0.3]);
                for speed in speeds {
                    let mut worst = (0.0f64, 0.0f64, 0.0f64);
                    for k in 0..8 {
                        let dir = k as f64 * 45.0;
                        let mut s = base;
                        s.mode = mode;
                        if let Ok(v) = std::env::var("K_INT") {
                            s.observer.k_int = v.parse().unwrap();
                        }
                        if let Ok(v) = std::env::var("K_CUR") {
                            s.observer.k_cur = v.parse().unwrap();
                        }
                        if let Ok(v) = std::env::var("L_OBS") {
                            s.observer.l = v.parse().unwrap();
                        }
                        if dis {
                            s.disturbance = PAPER_DISTURBANCE;
                        }
                        s.current = Current::new(speed, dir.to_radians());
                        let r = run(s);
                        let within = r.within.unwrap_or(f64::INFINITY);
                        if csv {
                            println!(
                                "{},{path},{dis},{speed},{dir},{:e},{within},{:.3},{}",
                                mode.name(),
                                r.steady,
                                r.thrust,
                                r.stop.unwrap_or_default().replace(',', ";")
                            );
                        }
                        worst = (
                            worst.0.max(r.steady),
                            worst.1.max(within),
                            worst.2.max(r.thrust),
                        );
                    }
                    if !csv {
                        println!(
                            "{:<13} {path:<9} dist={dis:<5} V_c={speed}: steady <= {:.3e} m, within 0.5 m from {:>7.2} s, steady thrust <= {:.2} N",
                            mode.name(),
                            worst.0,
                            worst.1,
                            worst.2
                        );
                    }
                }
            }
        }
    }
}
