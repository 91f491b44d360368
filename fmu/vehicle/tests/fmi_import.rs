//! Loads the packaged `dist/AuvTracking.fmu` with the `fmi` crate (an
//! independent FMI 2.0 importer) and checks it against the core
//! simulation. Build the FMU first: `make fmu`.

use auv_core::{Gains, Scenario, Simulation};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

use fmu_testkit::vr;

fn fmu() -> Fmi2Import {
    fmu_testkit::import("AuvTracking.fmu")
}

#[test]
fn sinusoid_with_disturbance_matches_the_core() {
    let import = fmu();
    assert_eq!(import.model_description().fmi_version, "2.0");
    let names = [
        "x",
        "y",
        "psi",
        "u",
        "v",
        "r",
        "tau_u",
        "tau_r",
        "pos_error",
    ];
    let outs: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
    let mut inst = import
        .instantiate_cs("fmi-crate", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, Some(500.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr(&import, "scenario")], &[2]).unwrap();
    let dist = ["tau_dis_u", "tau_dis_v", "tau_dis_r"].map(|n| vr(&import, n));
    inst.set_real(&dist, &[5.0, 5.0, 2.0]).unwrap();
    inst.exit_initialization_mode().unwrap();

    let mut sim = Simulation::new(Scenario::sinusoid().with_paper_disturbance()).unwrap();
    let mut values = vec![0.0; outs.len()];
    let mut worst = 0.0f64;
    for k in 0..500 {
        inst.do_step(k as f64, 1.0, true).expect("doStep");
        sim.advance(1.0).unwrap();
        inst.get_real(&outs, &mut values).unwrap();
        let o = sim.outputs().unwrap();
        let core = [
            o.x,
            o.y,
            o.psi,
            o.u,
            o.v,
            o.r,
            o.tau_u,
            o.tau_r,
            o.pos_error,
        ];
        for (a, b) in values.iter().zip(core) {
            worst = worst.max((a - b).abs() / (1.0 + b.abs()));
        }
    }
    assert!(worst <= 1e-12, "relative difference {worst:e}");
    // Bounded error with the disturbance, as the core predicts.
    assert!(
        values[8] > 0.5 && values[8] < 2.0,
        "pos_error {}",
        values[8]
    );
}

#[test]
fn printed_gains_fail_the_step_at_the_same_time_as_the_core() {
    let import = fmu();
    let mut inst = import
        .instantiate_cs("printed", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr(&import, "K2")], &[Gains::AS_PRINTED.k2])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut sim = Simulation::new(Scenario {
        gains: Gains::AS_PRINTED,
        ..Scenario::circle()
    })
    .unwrap();
    let core_fail = (0..100)
        .find(|_| sim.advance(1.0).is_err())
        .expect("the core stops");
    let fmu_fail = (0..100)
        .find(|&k| inst.do_step(k as f64, 1.0, true).is_err())
        .expect("the FMU stops");
    assert_eq!(fmu_fail, core_fail);
    assert_eq!(fmu_fail, 34);
}
