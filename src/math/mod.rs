//! Pose math: scalars, vectors, quaternions, dual quaternions, the metric.
//!
//! Pure functions with no state; none of them panics, and degenerate input
//! (a zero quaternion, non-finite numbers) gives `None` where it could
//! otherwise produce a NaN.

pub mod dual_quat;
pub mod metric;
pub mod quat;
pub mod real;
pub mod slack;
pub mod vec3;
