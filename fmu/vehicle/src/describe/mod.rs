//! The files generated from the variable table: FMI 2.0's
//! `modelDescription.xml` and the documentation page ([`fmi2`]), FMI 3.0's
//! `modelDescription.xml` and `terminalsAndIcons.xml` ([`fmi3`]), both
//! model descriptions written by the layer's writers of the one
//! [`Description`] of the model ([`description`]). Above the table and
//! the model's capabilities; nothing below reads them.

use crate::model::CAPABILITIES;
use crate::table::states::NOMINALS;
use crate::table::units::UNITS;
use crate::table::variables::{direct_inputs, GUID, MODEL_IDENTIFIER, VARIABLES};
use crate::table::vr;
use fmi_layer::base::table::{Description, States, VERSION};

pub mod fmi2;
pub mod fmi3;

/// One line on the model (`description` in the model description).
pub const DESCRIPTION: &str =
    "JUBILEE AUV in the horizontal plane with a backstepping trajectory-tracking controller";

/// `generationTool`: this crate and its version.
pub fn generation_tool() -> String {
    format!("auv-fmu {VERSION}")
}

/// What both model descriptions say of the model, `tool` the
/// `generationTool`: both interfaces, 0 to 500 s by 0.01 s, the table, the
/// continuous states and the outputs' direct inputs.
pub fn description(tool: &str) -> Description<'_> {
    Description {
        model_identifier: MODEL_IDENTIFIER,
        guid: GUID,
        description: DESCRIPTION,
        generation_tool: tool,
        capabilities: &CAPABILITIES,
        model_exchange: true,
        units: &UNITS,
        experiment: (0.0, 500.0, 0.01),
        variables: &VARIABLES,
        states: States {
            states: &vr::STATES,
            derivatives: &vr::DERIVATIVES,
            nominals: &NOMINALS,
        },
        direct_inputs,
        time_vr: vr::TIME,
    }
}
