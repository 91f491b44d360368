//! The files generated from the variable table: FMI 2.0's
//! `modelDescription.xml` and the documentation page ([`fmi2`]), FMI 3.0's
//! `modelDescription.xml` ([`fmi3`]), both model descriptions written by
//! the layer's writers of the one [`Description`] of the model
//! ([`description`]). Above the table and the model's capabilities;
//! nothing below reads them.

use crate::model::CAPABILITIES;
use crate::table::variables::{vr, GUID, MODEL_IDENTIFIER, UNITS, VARIABLES};
use fmi_layer::base::table::{Description, States, Var, VERSION};

pub mod fmi2;
pub mod fmi3;

/// One line on the model (`description` in the model description).
pub const DESCRIPTION: &str = "Reference trajectory of the JUBILEE AUV (a preset or a waypoint mission) as the vehicle FMU's reference inputs";

/// Length of the default experiment, s: past the end of the survey
/// (826.7 s).
pub const STOP_TIME: f64 = 900.0;

/// `generationTool`: this crate and its version.
pub fn generation_tool() -> String {
    format!("auv-mission {VERSION}")
}

/// The outputs depend on the parameters and the time only.
fn no_direct_inputs(_: &Var) -> &'static [&'static str] {
    &[]
}

/// What both model descriptions say of the model, `tool` the
/// `generationTool`: co-simulation only, 0 to [`STOP_TIME`] by 0.01 s, the
/// table, no continuous states, no direct inputs.
pub fn description(tool: &str) -> Description<'_> {
    Description {
        model_identifier: MODEL_IDENTIFIER,
        guid: GUID,
        description: DESCRIPTION,
        generation_tool: tool,
        capabilities: &CAPABILITIES,
        model_exchange: false,
        units: &UNITS,
        experiment: (0.0, STOP_TIME, 0.01),
        variables: &VARIABLES,
        states: States::NONE,
        direct_inputs: no_direct_inputs,
        time_vr: vr::TIME,
    }
}
