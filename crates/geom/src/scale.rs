//! The range radii and coordinates are kept within, so that squares neither underflow to 0
//! nor overflow to infinity (either would break a distance test).

/// Radii and coordinates are kept within `[SCALE_MIN, SCALE_MAX]`: a radius squared below
/// 1e-308 underflows to 0 and a coordinate squared above 1e308 overflows.
pub const SCALE_MIN: f64 = 1e-150;
/// See [`SCALE_MIN`].
pub const SCALE_MAX: f64 = 1e150;
