//! The exported C symbols of FMI 2.0, co-simulation and model exchange,
//! bound to the AUV model by the generic layer's macro
//! ([`fmi_layer::fmi2_exports!`]; its module documentation states their
//! safety contract). No logic lives here.

#![allow(non_snake_case)]

fmi_layer::fmi2_exports!(crate::model::AuvModel);
