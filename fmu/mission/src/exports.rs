//! The exported C symbols of FMI 2.0 bound to the mission model by the
//! generic layer's macro ([`fmi_layer::fmi2_exports!`]; its module
//! documentation states their safety contract). The model's capability
//! flags leave model exchange out, so the layer refuses its functions. No
//! logic lives here.

#![allow(non_snake_case)]

fmi_layer::fmi2_exports!(crate::model::MissionModel);
