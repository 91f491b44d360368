//! The AUV model's variable table, rows of the layer's
//! [`Var`](fmi_layer::base::table::Var), and what it is built from: the
//! values of the selectors ([`choices`]), the units ([`units`]), the
//! waypoint text ([`mission`]), the row constructors (`rows`), the value
//! references ([`vr`]), the table itself ([`variables`]) and the
//! continuous states ([`states`]). Below the model and the
//! model descriptions, which both read it; it reads neither.

pub mod choices;
pub mod mission;
mod rows;
pub mod states;
mod text;
pub mod units;
pub mod variables;
pub mod vr;
