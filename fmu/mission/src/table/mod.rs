//! The mission model's variable table, rows of the layer's
//! [`Var`](fmi_layer::base::table::Var), with its value references, units
//! and scenarios ([`variables`]). Below the model and the model
//! descriptions, which both read it; it reads neither.

pub mod variables;
