//! The files generated from the variable table: FMI 2.0's
//! `modelDescription.xml` and the documentation page ([`fmi2`]), FMI 3.0's
//! `modelDescription.xml` and `terminalsAndIcons.xml` ([`fmi3`]). Above
//! the table and the model's capabilities; nothing below reads them.

pub mod fmi2;
pub mod fmi3;
