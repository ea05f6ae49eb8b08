//! Error values: small, `Copy`, one enum per operation.
//!
//! A failed call leaves everything as it was before the call.

use core::fmt;

/// Why a problem or configuration was rejected by [`Planner::new`](crate::Planner::new).
///
/// Each variant names one input ([`input`](Self::input)); the planner is
/// never half-built.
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
    /// A body sphere ([`BodyWorld`](crate::BodyWorld)) has a non-finite
    /// offset, or a radius that is not a positive finite number; or the body
    /// is so large that an edge's sweep would need more checked poses than
    /// a `u32` counts at the edge resolution.
    BodyInvalid,
    /// A keep-out ellipsoid has a non-finite centre, a semi-axis that is not
    /// a positive finite number, or an orientation that cannot be
    /// normalised (zero, too small or too large, or not finite).
    EllipsoidInvalid,
    /// The approach corridor ([`Approach`](crate::Approach)) has a
    /// non-finite port or docking point, an axis that cannot be normalised,
    /// a half-angle outside `(0, pi)`, or a radius that is not a positive
    /// finite number.
    ApproachInvalid,
    /// The approach's alignment cone has a body axis that cannot be
    /// normalised or a half-angle outside `(0, pi)`.
    AlignmentInvalid,
    /// A keep-in cone has a body axis that cannot be normalised, a
    /// non-finite target or a half-angle outside `(0, pi)`; or there are
    /// more than [`MAX_CONES`](crate::world::MAX_CONES).
    KeepInInvalid,
    /// A keep-out cone has a body axis or direction that cannot be
    /// normalised or a half-angle outside `(0, pi)`; or there are more than
    /// [`MAX_CONES`](crate::world::MAX_CONES).
    KeepOutConeInvalid,
    /// The start pose breaks the named constraint.
    StartViolatesConstraint(Constraint),
    /// The goal pose breaks the named constraint.
    GoalViolatesConstraint(Constraint),
}

/// One constraint of a [`ConstrainedWorld`](crate::ConstrainedWorld), named
/// by a start or goal error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Constraint {
    /// The approach corridor.
    Corridor,
    /// The approach's alignment cone.
    Alignment,
    /// The keep-in cone of this index.
    KeepIn(u16),
    /// The keep-out cone of this index.
    KeepOut(u16),
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Corridor => f.write_str("the approach corridor"),
            Self::Alignment => f.write_str("the alignment cone"),
            Self::KeepIn(i) => write!(f, "keep-in cone {i}"),
            Self::KeepOut(i) => write!(f, "keep-out cone {i}"),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Self::StartViolatesConstraint(c) => return write!(f, "start violates {c}"),
            Self::GoalViolatesConstraint(c) => return write!(f, "goal violates {c}"),
            Self::ApproachInvalid => {
                "approach is not finite, its axis is zero, its half-angle is not in (0, pi) or its radius is not positive"
            }
            Self::AlignmentInvalid => {
                "alignment axis is zero or not finite, or its half-angle is not in (0, pi)"
            }
            Self::KeepInInvalid => {
                "keep-in cone is not finite, its axis is zero, its half-angle is not in (0, pi), or there are too many"
            }
            Self::KeepOutConeInvalid => {
                "keep-out cone axis or direction is zero or not finite, its half-angle is not in (0, pi), or there are too many"
            }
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
            Self::BodyInvalid => "body sphere is not finite or its radius is not positive",
            Self::EllipsoidInvalid => {
                "keep-out ellipsoid is not finite, has a non-positive semi-axis or a zero orientation"
            }
        };
        f.write_str(s)
    }
}

impl core::error::Error for ConfigError {}

impl ConfigError {
    /// The input this error is about. Every variant names exactly one
    /// input; several variants may name the same one (e.g.
    /// [`StartInvalid`](Self::StartInvalid), [`StartOutOfBounds`](Self::StartOutOfBounds)
    /// and [`StartInCollision`](Self::StartInCollision) all name
    /// [`ConfigInput::Start`]).
    ///
    /// `ConfigError` is `#[non_exhaustive]`, so a match on it in another
    /// crate needs a wildcard arm, where a new variant would land unnoticed.
    /// Matching on the (exhaustive) [`ConfigInput`] instead turns a new kind
    /// of input into a compile error there; a new error about a known input
    /// is mapped here, where the match is exhaustive.
    pub const fn input(self) -> ConfigInput {
        use ConfigInput as I;
        match self {
            Self::ZeroCapacity | Self::CapacityTooLarge => I::Capacity,
            Self::BoundsNotFinite | Self::BoundsInverted => I::Bounds,
            Self::StartInvalid
            | Self::StartOutOfBounds
            | Self::StartInCollision
            | Self::StartViolatesConstraint(_) => I::Start,
            Self::GoalInvalid
            | Self::GoalOutOfBounds
            | Self::GoalInCollision
            | Self::GoalViolatesConstraint(_) => I::Goal,
            Self::NotPlanar => I::StartOrGoalAttitude,
            Self::GoalToleranceInvalid => I::GoalTolerance,
            Self::KeepOutInvalid => I::KeepOut,
            Self::MaxStepInvalid => I::MaxStep,
            Self::GoalBiasInvalid => I::GoalBias,
            Self::TranslationWeightInvalid => I::TranslationWeight,
            Self::RotationWeightInvalid => I::RotationWeight,
            Self::EdgeResolutionInvalid | Self::ResolutionTooFine => I::EdgeResolution,
            Self::RewireRadiusInvalid => I::RewireRadius,
            Self::NeighbourCapInvalid => I::MaxNeighbours,
            Self::IndexSetup => I::Index,
            Self::BodyInvalid => I::Body,
            Self::EllipsoidInvalid => I::Ellipsoid,
            Self::ApproachInvalid => I::Approach,
            Self::AlignmentInvalid => I::Alignment,
            Self::KeepInInvalid => I::KeepIn,
            Self::KeepOutConeInvalid => I::KeepOutCone,
        }
    }
}

/// The input a [`ConfigError`] names ([`ConfigError::input`]): one variant
/// per input of [`Planner::new`](crate::Planner::new) that can be wrong.
///
/// Deliberately **not** `#[non_exhaustive]`: a caller that matches on it
/// without a wildcard (the C API, which names each input as a C field) stops
/// compiling when an input is added, instead of reporting it as "other".
/// Adding a variant is therefore a breaking change of this crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ConfigInput {
    /// The node storage's length, the tree's capacity.
    Capacity,
    /// The bounds (`Problem::bounds`).
    Bounds,
    /// The start pose.
    Start,
    /// The goal pose.
    Goal,
    /// The attitude of the start or of the goal in a planar problem
    /// ([`ConfigError::NotPlanar`]): the error does not say which;
    /// [`Bounds::admits_rotation`](crate::Bounds::admits_rotation) on the
    /// normalised start rotation does.
    StartOrGoalAttitude,
    /// The goal tolerance.
    GoalTolerance,
    /// A keep-out zone.
    KeepOut,
    /// `Config::max_step`.
    MaxStep,
    /// `Config::goal_bias`.
    GoalBias,
    /// `Config::w_t`, the translation weight.
    TranslationWeight,
    /// `Config::w_r`, the rotation weight.
    RotationWeight,
    /// `Config::edge_resolution` (alone, or against the bounds:
    /// [`ConfigError::ResolutionTooFine`]).
    EdgeResolution,
    /// The rewire radius of `Config::rewire`: the fixed radius or the
    /// shrinking radius' `gamma`, whichever the rule uses.
    RewireRadius,
    /// `Config::max_neighbours`.
    MaxNeighbours,
    /// The nearest-neighbour index (its storage, or the bounds and capacity
    /// it must serve).
    Index,
    /// A body sphere of the chaser.
    Body,
    /// A keep-out ellipsoid.
    Ellipsoid,
    /// The approach corridor of a constrained world.
    Approach,
    /// The approach's alignment cone.
    Alignment,
    /// A keep-in cone.
    KeepIn,
    /// A keep-out cone (on a direction; keep-out spheres are
    /// [`KeepOut`](Self::KeepOut)).
    KeepOutCone,
}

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
///
/// Not `#[non_exhaustive]`, like [`ConfigInput`]: the C API maps every
/// variant to its own status with an exhaustive match, so a variant added
/// here does not compile there until it has one. Adding a variant is
/// therefore a breaking change of this crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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

#[cfg(test)]
mod tests {
    use super::{ConfigError as E, ConfigInput as I, Constraint};

    /// Every error with the input it must name, in declaration order.
    const MAPPING: [(E, I); 30] = [
        (E::ZeroCapacity, I::Capacity),
        (E::CapacityTooLarge, I::Capacity),
        (E::BoundsNotFinite, I::Bounds),
        (E::BoundsInverted, I::Bounds),
        (E::StartInvalid, I::Start),
        (E::GoalInvalid, I::Goal),
        (E::StartOutOfBounds, I::Start),
        (E::GoalOutOfBounds, I::Goal),
        (E::StartInCollision, I::Start),
        (E::GoalInCollision, I::Goal),
        (E::NotPlanar, I::StartOrGoalAttitude),
        (E::GoalToleranceInvalid, I::GoalTolerance),
        (E::KeepOutInvalid, I::KeepOut),
        (E::MaxStepInvalid, I::MaxStep),
        (E::GoalBiasInvalid, I::GoalBias),
        (E::TranslationWeightInvalid, I::TranslationWeight),
        (E::RotationWeightInvalid, I::RotationWeight),
        (E::EdgeResolutionInvalid, I::EdgeResolution),
        (E::ResolutionTooFine, I::EdgeResolution),
        (E::RewireRadiusInvalid, I::RewireRadius),
        (E::NeighbourCapInvalid, I::MaxNeighbours),
        (E::IndexSetup, I::Index),
        (E::BodyInvalid, I::Body),
        (E::EllipsoidInvalid, I::Ellipsoid),
        (E::ApproachInvalid, I::Approach),
        (E::AlignmentInvalid, I::Alignment),
        (E::KeepInInvalid, I::KeepIn),
        (E::KeepOutConeInvalid, I::KeepOutCone),
        (E::StartViolatesConstraint(Constraint::Corridor), I::Start),
        (E::GoalViolatesConstraint(Constraint::KeepOut(1)), I::Goal),
    ];

    /// The row of `e` in `MAPPING`. An exhaustive match: a new variant does
    /// not compile until it has a row (and a row here).
    fn row(e: E) -> usize {
        match e {
            E::ZeroCapacity => 0,
            E::CapacityTooLarge => 1,
            E::BoundsNotFinite => 2,
            E::BoundsInverted => 3,
            E::StartInvalid => 4,
            E::GoalInvalid => 5,
            E::StartOutOfBounds => 6,
            E::GoalOutOfBounds => 7,
            E::StartInCollision => 8,
            E::GoalInCollision => 9,
            E::NotPlanar => 10,
            E::GoalToleranceInvalid => 11,
            E::KeepOutInvalid => 12,
            E::MaxStepInvalid => 13,
            E::GoalBiasInvalid => 14,
            E::TranslationWeightInvalid => 15,
            E::RotationWeightInvalid => 16,
            E::EdgeResolutionInvalid => 17,
            E::ResolutionTooFine => 18,
            E::RewireRadiusInvalid => 19,
            E::NeighbourCapInvalid => 20,
            E::IndexSetup => 21,
            E::BodyInvalid => 22,
            E::EllipsoidInvalid => 23,
            E::ApproachInvalid => 24,
            E::AlignmentInvalid => 25,
            E::KeepInInvalid => 26,
            E::KeepOutConeInvalid => 27,
            E::StartViolatesConstraint(_) => 28,
            E::GoalViolatesConstraint(_) => 29,
        }
    }

    /// An exhaustive match over the inputs: a new input does not compile
    /// until this test names an error for it.
    fn some_error_names(input: I) -> bool {
        let named = |i: I| MAPPING.iter().any(|&(_, j)| j == i);
        match input {
            I::Capacity
            | I::Bounds
            | I::Start
            | I::Goal
            | I::StartOrGoalAttitude
            | I::GoalTolerance
            | I::KeepOut
            | I::MaxStep
            | I::GoalBias
            | I::TranslationWeight
            | I::RotationWeight
            | I::EdgeResolution
            | I::RewireRadius
            | I::MaxNeighbours
            | I::Index
            | I::Body
            | I::Ellipsoid
            | I::Approach
            | I::Alignment
            | I::KeepIn
            | I::KeepOutCone => named(input),
        }
    }

    #[test]
    fn every_error_names_its_input() {
        for (i, &(e, input)) in MAPPING.iter().enumerate() {
            assert_eq!(row(e), i, "{e:?} is listed once, in its row");
            assert_eq!(e.input(), input, "{e:?}");
        }
        let inputs = [
            I::Capacity,
            I::Bounds,
            I::Start,
            I::Goal,
            I::StartOrGoalAttitude,
            I::GoalTolerance,
            I::KeepOut,
            I::MaxStep,
            I::GoalBias,
            I::TranslationWeight,
            I::RotationWeight,
            I::EdgeResolution,
            I::RewireRadius,
            I::MaxNeighbours,
            I::Index,
            I::Body,
            I::Ellipsoid,
            I::Approach,
            I::Alignment,
            I::KeepIn,
            I::KeepOutCone,
        ];
        for input in inputs {
            assert!(some_error_names(input), "no error names {input:?}");
        }
    }
}
