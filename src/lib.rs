#![doc = include_str!("../README.md")]
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod error;
pub mod math;
pub mod metrics;
pub mod nn;
pub mod planner;
pub mod rng;
pub mod space;
pub mod tree;
pub mod world;

pub use error::{BufferTooSmall, ConfigError, PathError};
pub use math::dual_quat::{DecoupledPath, DualQuat, Pose, Screw, ScrewPath, UnitDualQuat};
pub use math::metric::Metric;
pub use math::quat::Quat;
pub use math::real::Real;
pub use math::vec3::Vec3;
pub use nn::{Grid, GridStorage, Linear, NearestIndex, Neighbour, Neighbours};
pub use planner::{Config, Planner, Problem, Progress, Rewire, validate_capacity};
pub use rng::Rng;
pub use space::{Bounds, Edge, GoalTolerance, Steering};
pub use tree::{Arena, MAX_NODES, Node, NodeId, Tree};
pub use world::{Clearance, EdgeQuery, Limits, Scope, Sphere, SphereWorld, World};
