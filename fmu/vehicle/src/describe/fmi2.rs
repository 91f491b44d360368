//! FMI 2.0's `modelDescription.xml`, by the layer's writer over the
//! variable table ([`super::description`]), and `documentation/index.html`.

use std::fmt::Write;

use crate::table::choices::{CONTROLLERS, SCENARIOS};
use crate::table::variables::{GUID, VARIABLES};
use fmi_layer::base::table::{Kind, Var, COPYRIGHT, LICENSE, VERSION};
use fmi_layer::base::xml::{self as shared, escape as esc, value as shown};
use fmi_layer::fmi2;

/// The platforms the FMU is built for (`binaries/<platform>`), as `make
/// fmu` packages them.
pub const PLATFORMS: [(&str, &str); 2] = [
    ("linux64", "x86-64 Linux with glibc 2.17 or later"),
    ("win64", "64-bit Windows 10 or later"),
];

fn causality(v: &Var) -> &'static str {
    shared::causality(v.causality)
}

fn variability(v: &Var) -> &'static str {
    shared::variability(v.variability)
}

/// The complete `modelDescription.xml`, by the layer's FMI 2.0 writer.
pub fn model_description() -> String {
    let tool = super::generation_tool();
    fmi2::describe::model_description(&super::description(&tool))
}

/// `documentation/index.html`: the model, how it reads the paper, its
/// units, selectors, messages and variables. It refers to nothing outside
/// the FMU.
pub fn documentation() -> String {
    let mut out = String::new();
    shared::html_start(
        &mut out,
        "AuvTracking FMU",
        "AuvTracking: JUBILEE AUV with backstepping tracking control",
    );
    out.push_str(ABOUT);
    let _ = writeln!(
        out,
        "<p>Version {VERSION}, GUID <code>{GUID}</code>. License: {LICENSE} ({COPYRIGHT}).</p>"
    );
    let platforms: Vec<String> = PLATFORMS
        .iter()
        .map(|(p, what)| format!("<code>{p}</code> ({what})"))
        .collect();
    let _ = writeln!(
        out,
        "<p>Platforms: {}. The <code>binaries/</code> folder of this FMU holds the ones it was built with.</p>",
        platforms.join(", ")
    );
    out.push_str(READING);
    SCENARIOS.html(&mut out, "scenario");
    CONTROLLERS.html(&mut out, "controller");
    out.push_str(BEHAVIOUR);
    variables_table(&mut out);
    out.push_str(shared::HTML_END);
    out
}

/// The table of every variable, from the variable table.
fn variables_table(out: &mut String) {
    out.push_str("<h2>Variables</h2>\n");
    let bound = |b: Option<f64>| b.map(|x| format!("{x}")).unwrap_or_default();
    let rows = VARIABLES.iter().map(|v| {
        let start = match v.kind {
            Kind::Text(text) => format!("{text:?}"),
            _ => v.start.map(shown).unwrap_or_default(),
        };
        vec![
            v.name.to_owned(),
            v.vr.to_string(),
            causality(v).to_owned(),
            variability(v).to_owned(),
            v.unit.unwrap_or("").to_owned(),
            v.display_unit.unwrap_or("").to_owned(),
            start,
            bound(v.min),
            bound(v.max),
            esc(&v.full_description()),
        ]
    });
    let header = [
        "name",
        "vr",
        "causality",
        "variability",
        "unit",
        "display unit",
        "start",
        "min",
        "max",
        "description",
    ];
    shared::html_table(out, &header, rows);
}

/// The documentation's opening: what the FMU is and how it steps.
const ABOUT: &str = concat!(
        "<p>An FMI 2.0 FMU for co-simulation and model exchange of an underactuated autonomous underwater vehicle in the ",
        "horizontal plane (surge, sway, yaw; eqs. 1-2 of the paper) with the backstepping trajectory-tracking ",
        "controller of eqs. (6)-(20), after <em>Planar Tracking Control of an Underactuated Autonomous ",
        "Underwater Vehicle</em> (JUBILEE AUV, after Do and Pan). Parameters default to Table II of the paper. ",
        "Each <code>fmi2DoStep</code> integrates the closed loop with fixed-step RK4 in ",
        "<code>ceil(h / step)</code> equal substeps; a communication step that is a whole number of ",
        "<code>step</code>s follows the same grid whatever its size.</p>\n",
);

/// How the model reads the paper, its units, and its two selectors.
const READING: &str = concat!(
        "<h2>How the model reads the paper</h2>\n<ul>\n",
        "<li>The hydrodynamic derivatives are entered as Table II prints them, in SNAME form (dissipative ",
        "derivatives negative, e.g. <code>X_u = -2.12</code>); the control law uses the positive damping ",
        "coefficients <code>d_ij = -derivative</code>, the only reading with which eq. (12) cancels the ",
        "plant's damping. The disturbance <code>tau_dis</code> is a constant force and moment in the body frame.</li>\n",
        "<li>The law is eqs. (6)-(20) with the misprints of the text repaired; its time derivatives are ",
        "analytic. With <code>exact_rates = true</code> (default) the rates of the damping terms beta and ",
        "gamma are included; <code>false</code> holds them constant, as the paper's eq. (19) does.</li>\n",
        "<li><code>K2</code> defaults to 0.5, not the printed 2: the cross-track loop needs the margin ",
        "<code>D_r = 1 - K2 (alpha u_d - gamma) / (beta Delta^2)</code> to stay positive, and with K2 = 2 it ",
        "crosses zero at <code>u_d</code> = 0.76 m/s, during the acceleration phase. The other gains are as printed.</li>\n",
        "<li>The printed circle and sinusoid do not join the acceleration phase continuously (a 23 m jump in ",
        "<code>y_d</code>; a heading jump of 72.6 deg and 3.35 m/s); the default scenarios are the readings ",
        "that keep position and speed continuous, and the printed ones are kept as scenarios 3 and 4.</li>\n",
        "<li>The paper gives neither the thrusters' lever arm nor their thrust coefficient: ",
        "<code>lever</code> = 0.15 m is assumed, and <code>k_thrust</code> is chosen so that the 2.9 kgf ",
        "rating is reached at 1500 rpm.</li>\n",
        "<li>Without disturbance the default circle and sinusoid converge to numerical zero (position error ",
        "about 1e-12 m); with the paper's disturbance (5 N, 5 N, 2 N m) the error stays bounded at about 1.1 m, ",
        "since the law has no disturbance compensation.</li>\n</ul>\n",
        "<h2>Units</h2>\n<p>Every variable is in SI units; <code>displayUnit</code> names the unit tools should ",
        "show: angles in <code>deg</code>, yaw rates in <code>deg/s</code>, the thruster speeds <code>n_p</code> ",
        "and <code>n_s</code> (rad/s) in <code>rpm</code>. The thrust coefficient <code>k_thrust</code> of ",
        "<code>T = k n|n|</code> is in N/(rad/s)<sup>2</sup> (unit <code>N.s2/rad2</code>, shown in ",
        "<code>N/rpm2</code>), so that the law holds with the FMU's own <code>k_thrust</code>, <code>n_p</code> ",
        "and <code>n_s</code>: the default 1.1526e-3 N/(rad/s)<sup>2</sup> is 1.264e-5 N/rpm<sup>2</sup>.</p>\n",
        "<h2>Scenario and controller</h2>\n<p>Both are Integer parameters (not Enumerations, which several ",
        "co-simulation engines ignore) with <code>min</code> and <code>max</code>; their descriptions list the values.</p>\n",
);

/// Outputs, messages, the current, model exchange, time and initialization.
const BEHAVIOUR: &str = concat!(
        "<p>Every output is a finite number in every mode. When no control law runs (<code>controller</code> = ",
        "open_loop), <code>D_r</code> and <code>delta_den</code> are 0: the law is not running. <code>D_r</code> = 0 ",
        "is the sign of it: a running law stops below <code>D_r</code> = 0.1. (A running law's <code>delta_den</code> ",
        "passes through 0 on a straight stretch, where eq. (6) keeps delta at 0; wherever the path curves the law ",
        "stops below |<code>delta_den</code>| = 1e-3 m/s.)</p>\n",
        "<h2>Errors and warnings</h2>\n<p>Invalid values (NaN, infinite, non-physical) are refused with <code>fmi2Error</code> ",
        "and a message naming the variable. When the controller margin <code>D_r</code> falls below 0.1 ",
        "(for example with the printed gain K2 = 2), <code>fmi2DoStep</code> returns <code>fmi2Error</code> ",
        "with a message; the step is not taken and the outputs stay readable at the last good ",
        "communication point.</p>\n",
        "<p><code>fmi2ExitInitializationMode</code> returns <code>fmi2Warning</code>, with one message per value in ",
        "the category <code>logStatusWarning</code>, when a value was set that the other values leave unused: ",
        "<code>x0</code>..<code>r0</code> while <code>start_on_reference = true</code> (the default; for example ",
        "\"x0 = 5 is ignored because start_on_reference = true\"), the circle's <code>radius</code>, <code>rate</code>, ",
        "<code>y_offset</code> or the sinusoid's <code>amplitude</code>, <code>wavenumber</code> when the scenario is ",
        "another one, and the gains or <code>exact_rates</code> in open loop. <code>fmi2DoStep</code> (in model exchange ",
        "<code>fmi2CompletedIntegratorStep</code>) returns <code>fmi2Warning</code> when a thruster reaches ",
        "<code>max_thrust</code> (with <code>saturate = true</code>).</p>\n",
        "<h2>Ocean current</h2>\n<p>The inputs <code>current_speed</code> (0 to 2 m/s) and <code>current_direction</code> ",
        "(the direction the water flows towards, from the earth x axis like <code>psi</code>) set an earth-fixed current; ",
        "the default 0 is still water, the paper's case, in which every result is the one without a current. Damping and ",
        "added-mass Coriolis act on the velocity relative to the water, <code>u_r</code> and <code>v_r</code> (outputs), ",
        "and the vehicle moves over the ground at that velocity plus the current. A current set between communication ",
        "steps applies from the next step: the state (the velocity over the ground) is kept, the velocity relative to the ",
        "water changes at once. <code>crab_angle</code> is the course over ground less the heading. The compensated law ",
        "estimates the current (<code>current_x_hat</code>, <code>current_y_hat</code>, at the rate <code>K_cur</code>) ",
        "and a constant body-frame force (the integral part <code>b_u</code>, <code>b_v</code>, <code>b_r</code> of its ",
        "estimate, at the rate <code>K_int</code>); with <code>L_obs</code> = 1 and <code>K_int</code> = <code>K_cur</code> = 0 ",
        "it is the law without these estimates.</p>\n",
        "<h2>Model exchange</h2>\n<p>The continuous states are <code>x</code>, <code>y</code>, <code>psi</code>, ",
        "<code>u</code>, <code>v</code>, <code>r</code>, <code>delta</code> (outputs), the observer's <code>z_u</code>, ",
        "<code>z_v</code>, <code>z_r</code> and its extension's <code>b_u</code>, <code>b_v</code>, <code>b_r</code>, ",
        "<code>c_x</code>, <code>c_y</code> (locals, constant 0 unless controller = compensated); their derivatives are ",
        "<code>der_x</code> .. <code>der_c_y</code>. The end of the acceleration phase, <code>startTime + accel_time</code>, ",
        "is a time event (<code>nextEventTime</code> of <code>fmi2NewDiscreteStates</code>); on a waypoint mission, which ",
        "has no acceleration phase, the time events are the joints of its reference (the end of the constant acceleration, ",
        "the end of the start, and the start and end of each turn). Tunable parameters change only in ",
        "event mode; the inputs (the disturbance, the current and the open-loop thrust) at any time, the derivatives using ",
        "the values in force, a step in them being the host's to treat as an event. Thrust ",
        "saturation keeps the right-hand side continuous and needs no event; there are no event indicators. When the law's ",
        "margin is violated, <code>fmi2GetDerivatives</code> (and <code>fmi2GetReal</code> of an output or a derivative) ",
        "returns <code>fmi2Discard</code> with the message of co-simulation: the state is outside the law's domain, and a ",
        "solver should try a smaller step; the instance stays usable. ",
        "<code>fmi2SetContinuousStates</code> refuses NaN and infinite values and a wrong <code>nx</code> (15).</p>\n",
        "<h2>Time and initialization</h2>\n<p>The scenario starts at <code>startTime</code> ",
        "(the path parameter is <code>s = t - startTime</code>). Values are checked one by one when ",
        "set; how they fit together is checked at <code>fmi2ExitInitializationMode</code>. FMU states ",
        "belong to the instance that made them and are freed with it; serialize a state to move it ",
        "to another instance. At most 10<sup>6</sup> internal steps are taken per ",
        "<code>fmi2DoStep</code>.</p>\n",
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::CAPABILITIES;

    #[test]
    fn documentation_refers_to_nothing_outside_the_fmu() {
        let html = documentation();
        for outside in ["docs/", ".md", "href=", "src="] {
            assert!(!html.contains(outside), "{outside}");
        }
        assert!(html.contains(&format!("License: {LICENSE}")));
        assert!(html.contains(VERSION));
        for (p, _) in PLATFORMS {
            assert!(html.contains(p));
        }
    }

    /// The FMI Library (libcosim, OMSimulator, PyFMI) reads the interfaces
    /// in the schema's order and skips a `<ModelExchange>` after
    /// `<CoSimulation>`.
    #[test]
    fn model_exchange_comes_first_and_both_carry_the_models_capabilities() {
        let xml = model_description();
        let element = |name: &str| {
            let at = xml.find(&format!("<{name}\n")).expect(name);
            (at, &xml[at..at + xml[at..].find("/>").unwrap()])
        };
        let (me_at, me) = element("ModelExchange");
        let (cs_at, cs) = element("CoSimulation");
        assert!(me_at < cs_at && cs_at < xml.find("<UnitDefinitions>").unwrap());
        for (text, attributes) in [
            (me, CAPABILITIES.model_exchange()),
            (cs, CAPABILITIES.co_simulation()),
        ] {
            assert_eq!(text.matches('=').count(), 1 + attributes.len(), "{text}");
            for (name, value) in attributes {
                assert!(
                    text.contains(&format!("\n    {name}=\"{value}\"")),
                    "{name}"
                );
            }
        }
        assert!(me.contains("completedIntegratorStepNotNeeded=\"false\""));
        assert!(cs.contains("canHandleVariableCommunicationStepSize=\"true\""));
    }

    #[test]
    fn the_documented_thrust_coefficient_is_the_start_value() {
        use crate::table::units::k_from_core;
        let k = k_from_core(auv_core::thruster::Thrusters::JUBILEE.k);
        assert_eq!(format!("{k:.4e}"), "1.1526e-3");
        assert!(documentation().contains("1.1526e-3 N/(rad/s)"));
    }
}
