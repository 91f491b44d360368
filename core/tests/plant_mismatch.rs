//! A plant whose coefficients differ from the law's model
//! (`Scenario::plant`): the same plant gives the same run bit for bit, a
//! plant 20 % off is a disturbance the paper's law leaves an error for and
//! the compensated law's observer takes out, and a bad plant coefficient
//! is refused by its plant-only name.

use auv_core::{ControlMode, Scenario, Simulation, VehicleParams};

/// The largest position error over 300-500 s of `scenario` on the circle.
fn steady(scenario: Scenario) -> f64 {
    let mut sim = Simulation::new(scenario).unwrap();
    let mut worst = 0.0f64;
    sim.run_until(500.0, |o| {
        if o.t >= 300.0 {
            worst = worst.max(o.pos_error);
        }
    })
    .unwrap();
    worst
}

#[test]
fn the_law_s_own_model_as_plant_is_the_same_run() {
    let base = Scenario::circle().with_paper_disturbance();
    let same = Scenario {
        plant: Some(VehicleParams::JUBILEE),
        ..base
    };
    let (mut a, mut b) = (
        Simulation::new(base).unwrap(),
        Simulation::new(same).unwrap(),
    );
    for _ in 0..5000 {
        a.step().unwrap();
        b.step().unwrap();
    }
    let bits = |s: &Simulation| s.state().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn a_plant_twenty_percent_off_is_a_disturbance_the_observer_takes_out() {
    let mut plant = VehicleParams::JUBILEE;
    for name in ["X_u", "X_uu", "Y_v", "N_r", "N_rr"] {
        plant.set(name, 1.2 * plant.get(name).unwrap()).unwrap();
    }
    let paper = Scenario {
        plant: Some(plant),
        ..Scenario::circle()
    };
    let compensated = Scenario {
        mode: ControlMode::Compensated,
        ..paper
    };
    let exact = steady(Scenario::circle());
    let (p, c) = (steady(paper), steady(compensated));
    println!("steady position error: exact model {exact:.3e} m, 20 % off: paper's law {p:.3e} m, compensated {c:.3e} m");
    assert!(exact < 1e-9, "{exact}");
    assert!(
        p > 1e-3,
        "the mismatch moves the paper's law off the circle: {p}"
    );
    assert!(c < 0.2 * p, "the observer takes most of it out: {c} vs {p}");
}

#[test]
fn a_bad_plant_coefficient_is_refused_by_its_plant_name() {
    let mut plant = VehicleParams::JUBILEE;
    plant.set("m", -1.0).unwrap();
    let e = Simulation::new(Scenario {
        plant: Some(plant),
        ..Scenario::circle()
    })
    .unwrap_err();
    assert_eq!((e.name, e.value), ("plant_m", -1.0));
    plant.set("m", f64::NAN).unwrap();
    let e = Scenario {
        plant: Some(plant),
        ..Scenario::circle()
    }
    .validate()
    .unwrap_err();
    assert_eq!(e.name, "plant_m");
    for (i, f) in VehicleParams::FIELDS.iter().enumerate() {
        assert_eq!(VehicleParams::PLANT_NAMES[i], format!("plant_{}", f.name));
    }
}
