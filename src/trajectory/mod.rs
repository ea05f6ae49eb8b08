//! From path to trajectory: times a planned path under rate limits, samples
//! it, and costs it in relative orbital motion, for a trajectory optimiser's
//! initial guess. Every edge is flown rest to rest (hold-point style) along
//! the planner's own motion ([`Edge`](crate::space::Edge)) with the fastest
//! trapezoid (or triangle) profile in its parameter `s` whose linear speed,
//! angular rate, linear acceleration (the helix's centripetal part included)
//! and angular acceleration stay within [`RateLimits`] ([`profile`]); with an
//! [`Orbit`] the scenario frame is the target's Hill frame and the control
//! acceleration is what the Clohessy-Wiltshire equations leave to the
//! thrusters ([`effort`]), with the two-impulse natural-motion transfer as a
//! reference ([`cw`]). Read [`Trajectory::new`] first. Like the planner it
//! allocates nothing (the edge timings and the samples go into caller
//! buffers), does a bounded amount of work per call (stated on each
//! function), never panics or recurses, and a failed call writes nothing.
//! It uses `math`, `space` and the planner's output (a slice of poses);
//! nothing below it uses it. The method, the limit argument and the
//! measurements are in the repository's `docs/trajectory.md`.

pub mod cw;
pub mod effort;
pub mod limits;
pub mod motion;
pub mod orbit;
pub mod profile;
pub mod timed;

pub use cw::{TwoImpulse, cw_propagate, cw_transfer};
pub use effort::{EdgeEffort, Effort};
pub use limits::RateLimits;
pub use motion::EdgeMotion;
pub use orbit::{EARTH_MU, EARTH_RADIUS, Orbit};
pub use profile::{Phase, Profile};
pub use timed::{EdgeTiming, MAX_SAMPLES, Sample, Trajectory, validate_time_step};
