//! FMI 3.0's `modelDescription.xml`, by the layer's writer over the same
//! table as FMI 2.0's ([`super::description`]): co-simulation only.

use fmi_layer::fmi3;

/// The complete FMI 3.0 `modelDescription.xml`, by the layer's FMI 3.0
/// writer.
pub fn model_description() -> String {
    let tool = super::generation_tool();
    fmi3::describe::model_description(&super::description(&tool))
}
