//! The String parameter `waypoints`: a mission's points as text,
//! `"x1, y1; x2, y2; ..."` (m), parsed by the core
//! ([`auv_core::waypoints::text`]), whose refusal names the position of the
//! first thing wrong.

pub use auv_core::waypoints::text::{parse, MAX_TEXT, SURVEY_TEXT};
