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

/// Why a path could not be timed, sampled or costed
/// ([`trajectory`](crate::trajectory)).
///
/// Each variant names one input; a failed call writes nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum TrajectoryError {
    /// `v_max` (m/s) is not a positive finite number.
    SpeedLimitInvalid,
    /// `w_max` (rad/s) is not a positive finite number.
    RateLimitInvalid,
    /// `a_max` (m/s^2) is not a positive finite number.
    AccelerationLimitInvalid,
    /// `alpha_max` (rad/s^2) is not a positive finite number.
    AngularAccelerationLimitInvalid,
    /// The mean motion (rad/s) is not a positive finite number, or it is so
    /// large that the path's control acceleration would overflow.
    MeanMotionInvalid,
    /// The altitude (m) is negative or not finite, or the orbit it gives has
    /// no finite positive mean motion in the format.
    AltitudeInvalid,
    /// The path has fewer than two poses (no edge to time).
    PathTooShort,
    /// A pose of the path has a non-finite number or a rotation that is not
    /// unit (to `sqrt(eps)`); `index` is its place in the path.
    PoseInvalid {
        /// Index of the first bad pose.
        index: usize,
    },
    /// The limits and an edge's length or angle are so far apart that the
    /// edge's duration, peak rate or acceleration is not a finite positive
    /// number in the format; `edge` is its index.
    TimingOverflow {
        /// Index of the first such edge.
        edge: usize,
    },
    /// The sampling step `dt` (s) is not a positive finite number.
    TimeStepInvalid,
    /// `dt` is so small that the samples would not fit a `u32` count.
    TooManySamples,
    /// A caller buffer is too short; `needed` elements would fit.
    BufferTooSmall {
        /// The length that would have been enough.
        needed: usize,
    },
    /// A position or velocity given to a transfer is not finite.
    StateInvalid,
    /// The duration of the two-impulse Clohessy-Wiltshire transfer of edge
    /// `edge` makes its block `Phi_rv` singular to the format's precision
    /// (or is not positive).
    TransferSingular {
        /// Index of the first such edge.
        edge: usize,
    },
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SpeedLimitInvalid => f.write_str("v_max is not positive and finite"),
            Self::RateLimitInvalid => f.write_str("w_max is not positive and finite"),
            Self::AccelerationLimitInvalid => f.write_str("a_max is not positive and finite"),
            Self::AngularAccelerationLimitInvalid => {
                f.write_str("alpha_max is not positive and finite")
            }
            Self::MeanMotionInvalid => f.write_str(
                "mean motion is not positive and finite (or too large for the path's scale)",
            ),
            Self::AltitudeInvalid => f.write_str("altitude is negative or not finite"),
            Self::PathTooShort => f.write_str("path has fewer than two poses"),
            Self::PoseInvalid { index } => {
                write!(
                    f,
                    "path pose {index} is not finite or its rotation is not unit"
                )
            }
            Self::TimingOverflow { edge } => write!(
                f,
                "edge {edge}: duration or rate not finite (limits and lengths too far apart)"
            ),
            Self::TimeStepInvalid => f.write_str("dt is not positive and finite"),
            Self::TooManySamples => f.write_str("dt is too small: more than u32::MAX samples"),
            Self::BufferTooSmall { needed } => {
                write!(f, "buffer too small: {needed} elements needed")
            }
            Self::StateInvalid => f.write_str("transfer state is not finite"),
            Self::TransferSingular { edge } => write!(
                f,
                "edge {edge}: CW transfer duration makes Phi_rv singular (or is not positive)"
            ),
        }
    }
}

impl core::error::Error for TrajectoryError {}
