//! The errors as the page reads them ([`WebError`]): each kind's tag, the
//! fields it carries by their public keys, and the texts that list the
//! names a page may choose from.

use auv_core::{ControlError, Margin, ParamError, SimError, PRESETS};
use auv_web::WebError;

fn margin(margin: Margin) -> WebError {
    WebError::Sim(SimError::Control(ControlError::MarginViolated {
        margin,
        value: 0.0999,
        threshold: 0.1,
        t: 34.035,
        u_d: 0.77,
        k2_bound: 1.95,
        k2: 2.0,
        numerator: 0.0,
        delta: 0.0,
    }))
}

#[test]
fn every_kind_is_the_serialized_tag() {
    let all = [
        WebError::Param(ParamError::new("K2", -1.0, "gain must be positive")),
        WebError::Sim(SimError::Param(ParamError::new("t_end", 1e300, "too long"))),
        WebError::UnknownScenario("ellipse".into()),
        WebError::UnknownController("pid".into()),
        WebError::Config("unknown field `x`".into()),
        margin(Margin::DR),
        margin(Margin::DeltaDenominator),
        WebError::Sim(SimError::Control(ControlError::NonFinite {
            quantity: "tau_u",
            t: 1.0,
        })),
        WebError::Sim(SimError::Diverged { t: 2.5 }),
    ];
    let kinds: Vec<&str> = all.iter().map(WebError::kind).collect();
    assert_eq!(
        kinds,
        [
            "param",
            "param",
            "config",
            "config",
            "config",
            "margin",
            "deltaDenominator",
            "nonFinite",
            "diverged"
        ]
    );
    for e in &all {
        let v = serde_json::to_value(e.fields()).unwrap();
        assert_eq!(v["kind"], e.kind(), "{e}");
    }
}

#[test]
fn fields_are_the_core_error_fields_by_their_public_keys() {
    let e = WebError::Param(ParamError::new("tau_dis_u", 3.5, "must be a finite number"));
    assert_eq!(
        serde_json::to_value(e.fields()).unwrap(),
        serde_json::json!({
            "kind": "param", "param": "tau_dis_u", "value": 3.5,
            "reason": "must be a finite number"
        })
    );
    // A waypoint's refusal carries its 0-based index; other refusals
    // have no `index` key.
    let e = WebError::Param(ParamError::new("waypoints", 0.0, "repeats the one before").at(3));
    assert_eq!(
        serde_json::to_value(e.fields()).unwrap(),
        serde_json::json!({
            "kind": "param", "param": "waypoints", "value": 0.0,
            "reason": "repeats the one before", "index": 3
        })
    );
    assert_eq!(
        e.to_string(),
        "invalid waypoints[3] = 0: repeats the one before"
    );
    assert_eq!(
        serde_json::to_value(margin(Margin::DR).fields()).unwrap(),
        serde_json::json!({
            "kind": "margin", "value": 0.0999, "threshold": 0.1, "t": 34.035,
            "u_d": 0.77, "k2Bound": 1.95, "k2": 2.0, "numerator": 0.0, "delta": 0.0
        })
    );
    let e = WebError::Sim(SimError::Diverged { t: 2.5 });
    assert_eq!(
        serde_json::to_value(e.fields()).unwrap(),
        serde_json::json!({ "kind": "diverged", "t": 2.5 })
    );
    assert_eq!(
        serde_json::to_value(WebError::Config("x".into()).fields()).unwrap(),
        serde_json::json!({ "kind": "config" })
    );
}

#[test]
fn an_unknown_scenario_lists_the_core_presets() {
    let text = WebError::UnknownScenario("ellipse".into()).to_string();
    assert!(
        text.starts_with(
            "invalid scenario = \"ellipse\": expected one of circle, sinusoid, \
             circle_as_printed, sinusoid_as_printed, straight"
        ),
        "{text}"
    );
    assert!(text.ends_with(PRESETS[PRESETS.len() - 1].name), "{text}");
}
