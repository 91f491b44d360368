//! The exported C symbols of FMI 3.0, co-simulation and model exchange,
//! bound to the AUV model by the generic layer's macro
//! ([`fmi_layer::fmi3_exports!`]; its module documentation states their
//! safety contract and what is refused). The library exports them beside
//! FMI 2.0's ([`crate::exports`]): AuvTracking-fmi3.fmu ships the same
//! binaries as AuvTracking.fmu. No logic lives here.

#![allow(non_snake_case)]

fmi_layer::fmi3_exports!(crate::model::AuvModel);
