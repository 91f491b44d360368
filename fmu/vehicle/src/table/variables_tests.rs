//! Tests of the variable table.

use super::super::units::{k_to_core, RAD_S_PER_RPM, UNITS};
use super::super::vr::OUTPUT_NAMES;
use super::*;
use auv_core::{Gains, VehicleParams};
use fmi_layer::base::table::Kind;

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
        // A String's start value is its kind's.
        let text = matches!(v.kind, Kind::Text(_));
        assert_eq!(v.start.is_none(), v.causality.computed() || text);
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
    for ((&s, &d), name) in vr::STATES
        .iter()
        .zip(&vr::DERIVATIVES)
        .zip(auv_core::sim::STATE_NAMES)
    {
        assert_eq!(VARIABLES[s as usize].name, name);
        let der = &VARIABLES[d as usize];
        assert_eq!(der.name, format!("der_{name}"));
        assert_eq!(VARIABLES[s as usize].variability, Variability::Continuous);
        assert_eq!(der.causality, Causality::Local);
    }
    // Every local is a state or a derivative.
    for v in VARIABLES.iter().filter(|v| v.causality == Causality::Local) {
        assert!(
            vr::STATES.contains(&v.vr) || vr::DERIVATIVES.contains(&v.vr),
            "{}",
            v.name
        );
    }
    assert_eq!(
        vr::EXTENSION_DERIVATIVE as usize + 5,
        vr::REFERENCE_OUTPUT as usize
    );
    assert_eq!(vr::WAYPOINTS + 1, vr::REFERENCE_INPUT);
    assert_eq!(vr::REFERENCE_INPUT + 8, vr::SNAP_INPUT);
    assert_eq!(vr::SNAP_INPUT + 2, vr::PLANT_OWN);
    assert_eq!(vr::PLANT_OWN + 1, vr::PLANT);
    assert_eq!(
        vr::PLANT as usize + auv_core::VehicleParams::FIELDS.len(),
        vr::COUNT
    );
}

/// Hosts connect by value reference: the variables of the first release
/// keep theirs (0 to 90, as in its model description), and those added
/// since come after them.
#[test]
// The released value references, one line each: a table, not a procedure.
#[allow(clippy::too_many_lines)]
fn the_first_releases_value_references_did_not_move() {
    let at = |vr: u32| VARIABLES[vr as usize].name;
    assert_eq!(
        [
            at(0),
            at(7),
            at(49),
            at(50),
            at(52),
            at(53),
            at(76),
            at(77),
            at(78),
            at(81),
            at(90)
        ],
        [
            "scenario",
            "exact_rates",
            "tau_r_in",
            "L_obs",
            "dis_max_moment",
            "x",
            "tau_dis_r_hat",
            "saturated",
            "z_u",
            "der_x",
            "der_z_r"
        ]
    );
    let names: Vec<_> = VARIABLES[91..].iter().map(|v| v.name).collect();
    assert_eq!(
        names,
        [
            "current_speed",
            "current_direction",
            "K_int",
            "K_cur",
            "u_r",
            "v_r",
            "crab_angle",
            "current_x_hat",
            "current_y_hat",
            "b_u",
            "b_v",
            "b_r",
            "c_x",
            "c_y",
            "der_b_u",
            "der_b_v",
            "der_b_r",
            "der_c_x",
            "der_c_y",
            "ubar_d",
            "rbar_d",
            "cruise_speed",
            "turn_radius",
            "leg",
            "waypoints",
            "x_ref",
            "y_ref",
            "vx_ref",
            "vy_ref",
            "ax_ref",
            "ay_ref",
            "jx_ref",
            "jy_ref",
            "sx_ref",
            "sy_ref",
            "plant_own",
            "plant_m",
            "plant_Iz",
            "plant_xg",
            "plant_X_udot",
            "plant_Y_vdot",
            "plant_Y_rdot",
            "plant_N_vdot",
            "plant_N_rdot",
            "plant_X_u",
            "plant_X_uu",
            "plant_Y_v",
            "plant_Y_r",
            "plant_Y_vv",
            "plant_Y_rr",
            "plant_N_v",
            "plant_N_r",
            "plant_N_vv",
            "plant_N_rr"
        ]
    );
}

/// The current's inputs and the extension's rates: names, units and
/// meaning from the core, bounds from its limits.
#[test]
fn the_current_and_the_extension_are_the_cores() {
    use auv_core::current::MAX_CURRENT_SPEED;
    use auv_core::{Current, ObserverGains};
    for (i, f) in Current::FIELDS.iter().enumerate() {
        let v = &VARIABLES[vr::CURRENT as usize + i];
        assert_eq!(
            (v.name, v.unit, v.description),
            (f.name, Some(f.unit), f.description)
        );
        assert_eq!(
            (v.causality, v.variability, v.start),
            (
                Causality::Input,
                Variability::Continuous,
                Some(Value::Real(0.0))
            )
        );
    }
    let speed = &VARIABLES[vr::CURRENT as usize];
    assert_eq!((speed.min, speed.max), (Some(0.0), Some(MAX_CURRENT_SPEED)));
    let direction = &VARIABLES[vr::CURRENT as usize + 1];
    // Any angle the host means, like psi0's bounds: a hostile 1e300 is
    // refused.
    assert_eq!(
        (direction.min, direction.max, direction.display_unit),
        (Some(-1000.0), Some(1000.0), Some("deg"))
    );
    for (i, f) in ObserverGains::FIELDS.iter().enumerate() {
        let v = &VARIABLES[vr::observer(i) as usize];
        let start = ObserverGains::DEFAULT.to_array()[i];
        assert_eq!((v.name, v.start), (f.name, Some(Value::Real(start))));
        assert_eq!(v.variability, Variability::Tunable);
    }
    for i in [3, 4] {
        assert_eq!(VARIABLES[vr::observer(i) as usize].min, Some(0.0));
    }
}

/// The outputs are the core's output fields after `t`, in its order, with
/// its units in the FMU's SI spelling; the thruster speeds, the only
/// outputs the FMU converts, are the ones the core gives in rpm.
#[test]
fn outputs_are_the_cores_fields_in_si_units() {
    let core = &auv_core::Outputs::FIELDS;
    assert_eq!(core.len(), OUTPUT_NAMES.len() + 2);
    for (i, &(name, core_unit)) in core[1..core.len() - 1].iter().enumerate() {
        let v = &VARIABLES[vr::OUTPUTS[i] as usize];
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
    assert_eq!(
        [
            vr::output("u_r"),
            vr::output("current_y_hat"),
            vr::STATES[14]
        ],
        [95, 99, 104]
    );
    assert_eq!(
        [vr::output("ubar_d"), vr::output("rbar_d"), vr::LEG],
        [110, 111, 114]
    );
    // Every output is one of the core's, once, or leg.
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    assert_eq!(outputs, OUTPUT_NAMES.len() + 2);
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
    assert_eq!((scenario.min, scenario.max), (Some(1.0), Some(9.0)));
    let reference = auv_core::PathSample::FIELDS.iter();
    for (v, f) in rows(vr::REFERENCE_INPUT, 10)
        .iter()
        .zip(reference.chain(&auv_core::PathSample::SNAP_FIELDS))
    {
        assert_eq!((v.name, v.unit), (f.name, Some(f.unit)));
        assert_eq!(
            (v.causality, v.variability),
            (Causality::Input, Variability::Continuous)
        );
        assert_eq!(v.start, Some(Value::Real(0.0)));
    }
    let controller = &VARIABLES[vr::CONTROLLER as usize];
    assert_eq!(
        controller.max,
        Some(auv_core::ControlMode::ALL.len() as f64)
    );
}
