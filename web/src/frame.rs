//! A frame: the core's [`Outputs`] at one state as the page receives them
//! (`takeFrames`, `current`) and its CSV writes them, a flat array of
//! numbers; the names and units of its values, in order.

use auv_core::Outputs;

/// Name and unit of each value of a frame, in order: the core's
/// [`Outputs::FIELDS`] (`saturated` is 1 or 0, `D_r` is dimensionless).
pub const FRAME_FIELDS: [(&str, &str); Outputs::FIELDS.len()] = Outputs::FIELDS;

/// Number of values in one frame.
pub const FRAME_LEN: usize = FRAME_FIELDS.len();

/// One frame: the [`Outputs`] in the order of [`FRAME_FIELDS`].
pub type Frame = [f64; FRAME_LEN];

/// The outputs as a frame.
pub fn frame(o: &Outputs) -> Frame {
    o.to_array()
}
