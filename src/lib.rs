//! Collision-free six-degree-of-freedom pose paths for spacecraft rendezvous
//! and docking: RRT* over SE(3) with poses as unit dual quaternions, edges by
//! screw linear interpolation (ScLERP) or, as the baseline, a straight line
//! and SLERP. Built to run inside flight software, so every call works in
//! caller memory, does a bounded amount of work and cannot panic.
//!
//! # Architecture
//! Start at [`Planner::step`]: it is one RRT* iteration, and the
//! [`planner`] module around it says what each step costs and why rewiring
//! never makes a cycle. The modules form a stack, from the bottom; each
//! builds on those below it:
//!
//! - [`math`]: the sealed [`Real`] trait over `f32` and `f64` (all
//!   transcendental functions from `libm`), [`Vec3`], [`Quat`],
//!   [`UnitDualQuat`] and [`Pose`] with log, exp and ScLERP, and the
//!   [`Metric`];
//! - [`rng`]: the seeded xorshift stream and the uniform box and rotation
//!   samplers;
//! - [`space`]: bounds, goal region, sampling, and steering along screw or
//!   decoupled edges ([`Steering`]);
//! - [`tree`]: the fixed-capacity node arena with index links ([`Arena`]);
//! - [`nn`]: nearest-neighbour indexes over node ids, the exact uniform grid
//!   [`Grid`] over caller storage ([`GridStorage`]) and the brute-force
//!   [`Linear`], which is also the tests' oracle;
//! - [`world`]: the constraints behind one trait, [`World`] (prepare an
//!   iteration, pose validity, edge freedom, clearance), the keep-out
//!   spheres [`SphereWorld`], and the edge check with its margin argument;
//! - [`planner`]: [`Config`], [`Problem`] and [`Planner`], which builds a
//!   [`SphereWorld`] and takes any other world through
//!   [`Planner::with_world`].
//!
//! On top of the stack, [`trajectory`] turns a planned path into a timed
//! trajectory ([`Trajectory`]): rest-to-rest timing of each edge under
//! [`RateLimits`] (speed, angular rate, acceleration with the helix's
//! centripetal part, angular acceleration), samples of pose, velocities and
//! control acceleration in the target's Hill frame of an [`Orbit`], the
//! delta-v of flying it, and the two-impulse Clohessy-Wiltshire transfer as
//! a reference. It uses `math`, `space` and the planner's output (poses);
//! nothing below uses it.
//!
//! Beside the stack, [`error`] holds the small `Copy` errors every layer
//! returns, and [`metrics`] measures finished paths.
//!
//! # Guarantees
//! - **No heap**: nodes, index and zone order live in caller memory
//!   ([`Arena`], [`GridStorage`] or plain slices); the repository's `nostd/`
//!   links the library into a binary with no allocator.
//! - **Deterministic to the bit**: the same problem, configuration and seed
//!   give the same path on x86_64, Cortex-M4F, big-endian Cortex-R5F and
//!   LEON3 (`docs/embedded.md` says what that takes).
//! - **Bounded work per call**: [`Planner::step`] runs one iteration and
//!   [`Planner::run`] a given number, with no clock and no callback (the
//!   bound is in [`planner`](crate::planner#worst-case-work-of-one-iteration)).
//! - **No panics**: bad input is a [`ConfigError`] naming the field, and
//!   nothing is half-built (`docs/robustness.md` has one test per input class
//!   and the fuzz targets).
//! - **No recursion**: CI checks the call graph of the machine code
//!   (`.ci/no_recursion.sh`), which also bounds the stack of one step.
//! - **C API**: the `dqrrt-ffi` crate and its cbindgen header
//!   `include/dqrrt.h`; the contract is `ffi/README.md`.
//!
//! The repository's `README.md` has the set-up commands, a Rust and a C
//! example and the layout; `docs/` has the measurements and the arguments.
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_code)]

// The README is no longer the crate doc, but its Rust example must still
// compile and run: rustdoc tests it as this item's doc, which exists only
// under `cargo test --doc`.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub mod error;
mod heuristic;
pub mod informed;
pub mod math;
pub mod metrics;
pub mod nn;
pub mod planner;
pub mod rng;
pub mod space;
pub mod trajectory;
pub mod tree;
pub mod world;

pub use error::{BufferTooSmall, ConfigError, ConfigInput, Constraint, PathError, TrajectoryError};
pub use math::dual_quat::{DecoupledPath, DualQuat, Pose, Screw, ScrewPath, UnitDualQuat};
pub use math::metric::Metric;
pub use math::quat::Quat;
pub use math::real::Real;
pub use math::vec3::Vec3;
pub use nn::{Grid, GridStorage, Linear, NearestIndex, Neighbour, Neighbours, Query};
pub use planner::{Config, Cost, Planner, Problem, Progress, Rewire, validate_capacity};
pub use rng::Rng;
pub use space::{Bounds, Edge, GoalTolerance, Steering};
pub use trajectory::{
    EdgeEffort, EdgeTiming, Effort, Orbit, RateLimits, Sample, Trajectory, TwoImpulse,
};
pub use tree::{Arena, MAX_NODES, Node, NodeId, Tree};
pub use world::{
    Alignment, Approach, BodyWorld, Clearance, ConstrainedWorld, Constraints, EdgeQuery, Ellipsoid,
    KeepIn, KeepOutCone, Limits, Margins, Scope, Sphere, SphereWorld, World,
};
