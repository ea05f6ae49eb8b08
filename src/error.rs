//! Error values: small, `Copy`, one enum per operation.
//!
//! A failed call leaves everything as it was before the call.

use core::fmt;

/// Why a problem or configuration was rejected by [`Planner::new`](crate::Planner::new).
///
/// Each variant names one input; the planner is never half-built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ConfigError {
    /// The node storage has no room for even the start node.
    ZeroCapacity,
    /// The node storage is larger than [`MAX_NODES`](crate::tree::MAX_NODES): node links are packed 21-bit ids.
    CapacityTooLarge,
    /// A bound is NaN or infinite.
    BoundsNotFinite,
    /// `bounds.min > bounds.max` on some axis.
    BoundsInverted,
    /// The start pose has a non-finite number, or a quaternion too close to
    /// zero (or too large) to normalise exactly.
    StartInvalid,
    /// The goal pose has a non-finite number, or a quaternion too close to
    /// zero (or too large) to normalise exactly.
    GoalInvalid,
    /// The start lies outside the bounds.
    StartOutOfBounds,
    /// The goal lies outside the bounds.
    GoalOutOfBounds,
    /// The start lies inside (or on) a keep-out zone.
    StartInCollision,
    /// The goal lies inside (or on) a keep-out zone.
    GoalInCollision,
    /// In a planar problem the start or goal rotates about another axis than
    /// the plane's normal (more than 1e-6 rad off).
    NotPlanar,
    /// A goal tolerance is negative, NaN or infinite.
    GoalToleranceInvalid,
    /// A keep-out zone has a non-finite center, or a radius that is not a
    /// positive finite number; or zones were given beside a custom world
    /// ([`Planner::with_world`](crate::Planner::with_world)), or that
    /// world's own inputs are invalid.
    KeepOutInvalid,
    /// `max_step` is not a positive finite number.
    MaxStepInvalid,
    /// `goal_bias` is not in `[0, 1]`.
    GoalBiasInvalid,
    /// `w_t` is not a positive finite number.
    TranslationWeightInvalid,
    /// `w_r` is negative, NaN or infinite.
    RotationWeightInvalid,
    /// `edge_resolution` is not a positive finite number.
    EdgeResolutionInvalid,
    /// The rewire radius (or the shrinking radius' `gamma`) is negative, NaN
    /// or infinite.
    RewireRadiusInvalid,
    /// `max_neighbours` is 0 or larger than the planner's scratch capacity.
    NeighbourCapInvalid,
    /// An edge would need more collision checks than `u32` counts (the bounds
    /// are too large for the edge resolution), or the resolution is below
    /// `64 eps` times the bounds' largest coordinate (so far from the origin
    /// that the coordinates' rounding is not far below it).
    ResolutionTooFine,
    /// The nearest-neighbour index could not be set up for these bounds or
    /// this capacity (e.g. its storage is too small).
    IndexSetup,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Self::ZeroCapacity => "node capacity is zero",
            Self::CapacityTooLarge => "node capacity exceeds MAX_NODES (2^21 - 1)",
            Self::BoundsNotFinite => "bounds are not finite",
            Self::BoundsInverted => "bounds min > max",
            Self::StartInvalid => {
                "start pose is not finite or its quaternion is zero or too small or large to normalise"
            }
            Self::GoalInvalid => {
                "goal pose is not finite or its quaternion is zero or too small or large to normalise"
            }
            Self::StartOutOfBounds => "start is outside the bounds",
            Self::GoalOutOfBounds => "goal is outside the bounds",
            Self::StartInCollision => "start is inside a keep-out zone",
            Self::GoalInCollision => "goal is inside a keep-out zone",
            Self::NotPlanar => "planar problem with an out-of-plane rotation",
            Self::GoalToleranceInvalid => "goal tolerance is negative or not finite",
            Self::KeepOutInvalid => {
                "keep-out zone is not finite or its radius is not positive (or zones beside a custom world)"
            }
            Self::MaxStepInvalid => "max_step is not positive and finite",
            Self::GoalBiasInvalid => "goal_bias is not in [0, 1]",
            Self::TranslationWeightInvalid => "w_t is not positive and finite",
            Self::RotationWeightInvalid => "w_r is negative or not finite",
            Self::EdgeResolutionInvalid => "edge_resolution is not positive and finite",
            Self::RewireRadiusInvalid => "rewire radius is negative or not finite",
            Self::NeighbourCapInvalid => "max_neighbours is 0 or above the scratch capacity",
            Self::ResolutionTooFine => "edge_resolution is too fine for the bounds",
            Self::IndexSetup => "nearest-neighbour index cannot be set up",
        };
        f.write_str(s)
    }
}

impl core::error::Error for ConfigError {}

/// A caller buffer was too small; `needed` elements would fit the answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BufferTooSmall {
    /// The length that would have been enough.
    pub needed: usize,
}

impl fmt::Display for BufferTooSmall {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "buffer too small: {} elements needed", self.needed)
    }
}

impl core::error::Error for BufferTooSmall {}

/// Why a path could not be copied out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum PathError {
    /// No node has reached the goal region yet.
    NoSolution,
    /// The buffer is too short; `needed` poses would fit.
    BufferTooSmall {
        /// The length that would have been enough.
        needed: usize,
    },
    /// The dense-path spacing is not a positive finite number.
    SpacingInvalid,
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoSolution => f.write_str("no solution yet"),
            Self::BufferTooSmall { needed } => {
                write!(f, "buffer too small: {needed} poses needed")
            }
            Self::SpacingInvalid => f.write_str("spacing is not positive and finite"),
        }
    }
}

impl core::error::Error for PathError {}
