//! Tests of the variable table.

use super::super::units::{k_to_core, RAD_S_PER_RPM};
use super::*;
use auv_core::{Gains, VehicleParams};

#[test]
fn value_references_are_indices_and_names_unique() {
    for (i, v) in VARIABLES.iter().enumerate() {
        assert_eq!(v.vr as usize, i, "{}", v.name);
        assert_eq!(
            VARIABLES.iter().filter(|w| w.name == v.name).count(),
            1,
            "{}",
            v.name
        );
        if let Some(u) = v.unit {
            let unit = UNITS.iter().find(|unit| unit.name == u);
            assert!(unit.is_some(), "unit {u}");
            if let (Some(unit), Some(d)) = (unit, v.display_unit) {
                assert!(unit.display.iter().any(|(n, _)| *n == d), "{d}");
            }
        } else {
            assert_eq!(v.display_unit, None, "{}", v.name);
        }
        if let Some(start) = v.start {
            assert_eq!(start.scalar_type(), v.kind.scalar_type(), "{}", v.name);
        }
        assert_eq!(v.start.is_none(), v.causality.computed());
    }
    for (v, name) in [
        (vr::N_P, "n_p"),
        (vr::N_S, "n_s"),
        (vr::D_R, "D_r"),
        (vr::DELTA_DEN, "delta_den"),
    ] {
        assert_eq!(VARIABLES[v as usize].name, name);
    }
    // The states are named after the core's, their derivatives der_<state>.
    for (i, (&s, name)) in vr::STATES
        .iter()
        .zip(auv_core::sim::STATE_NAMES)
        .enumerate()
    {
        assert_eq!(VARIABLES[s as usize].name, name);
        let der = &VARIABLES[vr::DERIVATIVE as usize + i];
        assert_eq!(der.name, format!("der_{name}"));
        assert_eq!(VARIABLES[s as usize].variability, Variability::Continuous);
        assert_eq!(der.causality, Causality::Local);
    }
    assert_eq!(vr::DERIVATIVE as usize + vr::STATES.len(), vr::COUNT);
}

/// The outputs are the core's output fields after `t`, in its order, with
/// its units in the FMU's SI spelling; the thruster speeds, the only
/// outputs the FMU converts, are the ones the core gives in rpm.
#[test]
fn outputs_are_the_cores_fields_in_si_units() {
    let core = &auv_core::Outputs::FIELDS;
    assert_eq!(core.len(), OUTPUT_NAMES.len() + 2);
    for (i, &(name, core_unit)) in core[1..core.len() - 1].iter().enumerate() {
        let v = &VARIABLES[vr::FIRST_OUTPUT as usize + i];
        assert_eq!((v.name, v.kind), (name, Kind::Real));
        assert_eq!((OUTPUT_NAMES[i], v.causality), (name, Causality::Output));
        let unit = match core_unit {
            "1" => None,
            "N m" => Some("N.m"),
            "rpm" => Some("rad/s"),
            u => Some(u),
        };
        assert_eq!(v.unit, unit, "{name}");
        assert_eq!(
            core_unit == "rpm",
            [vr::N_P, vr::N_S].contains(&v.vr),
            "{name}"
        );
    }
    let rad_s = UNITS.iter().find(|u| u.name == "rad/s").unwrap();
    assert!(rad_s.display.contains(&("rpm", 1.0 / RAD_S_PER_RPM)));
    let saturated = &VARIABLES[vr::SATURATED as usize];
    assert_eq!(
        (saturated.name, saturated.kind),
        (core[core.len() - 1].0, Kind::Boolean)
    );
    // Value references are the model description's: a change of the
    // core's order must show here (and change the GUID).
    assert_eq!(
        [vr::N_P, vr::D_R, vr::ESTIMATE, vr::SATURATED, vr::STATES[6]],
        [69, 72, 74, 77, 71]
    );
}

#[test]
#[should_panic(expected = "not a Real output")]
fn a_name_that_is_no_core_output_has_no_value_reference() {
    vr::output("saturated");
}

#[test]
fn bounds_hold_the_start_values_and_the_core_limits() {
    for v in &VARIABLES {
        if let (Some(Value::Real(x)), Some(lo), Some(hi)) = (v.start, v.min, v.max) {
            assert!(lo <= x && x <= hi, "{} = {x} outside [{lo}, {hi}]", v.name);
        }
    }
    let min = |vr: u32| VARIABLES[vr as usize].min;
    assert_eq!(min(vr::STEP), Some(auv_core::sim::MIN_STEP));
    assert_eq!(min(vr::LEVER), Some(auv_core::thruster::MIN_LEVER));
    // k_thrust in SI; its smallest value is above the core's least k.
    let k_min = min(vr::K_THRUST).unwrap();
    assert!(k_to_core(k_min) >= auv_core::thruster::MIN_K);
    assert_eq!(
        VARIABLES[vr::K_THRUST as usize].start,
        Some(Value::Real(k_from_core(Thrusters::JUBILEE.k)))
    );
}

#[test]
fn named_rows_are_the_cores_parameters() {
    let rows = |first: u32, n: usize| &VARIABLES[first as usize..first as usize + n];
    for (v, (name, value)) in rows(vr::VEHICLE, 18)
        .iter()
        .zip(VehicleParams::JUBILEE.named())
    {
        assert_eq!((v.name, v.start), (name, Some(Value::Real(value))));
    }
    for (v, (name, value)) in rows(vr::GAINS, 5).iter().zip(Gains::DEFAULT.named()) {
        assert_eq!((v.name, v.start), (name, Some(Value::Real(value))));
    }
    assert_eq!(VARIABLES[vr::K2 as usize].name, "K2");
    for (v, f) in rows(vr::LEVER, 3).iter().zip(Thrusters::FIELDS) {
        assert_eq!(v.name, f.name);
    }
    assert_eq!(
        SCENARIOS.items[2],
        ("circle_as_printed", 3, auv_core::PRESETS[2].description)
    );
    assert_eq!(CONTROLLERS.items[1].0, "open_loop");
    let scenario = &VARIABLES[vr::SCENARIO as usize];
    assert_eq!((scenario.min, scenario.max), (Some(1.0), Some(5.0)));
    let controller = &VARIABLES[vr::CONTROLLER as usize];
    assert_eq!(
        controller.max,
        Some(auv_core::ControlMode::ALL.len() as f64)
    );
}
