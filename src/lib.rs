#![doc = include_str!("../README.md")]
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod math;
pub mod rng;

pub use math::dual_quat::{DecoupledPath, DualQuat, Pose, Screw, ScrewPath, UnitDualQuat};
pub use math::metric::Metric;
pub use math::quat::Quat;
pub use math::real::Real;
pub use math::vec3::Vec3;
pub use rng::Rng;
