//! The world: everything that decides whether a pose or an edge is allowed,
//! behind one interface ([`World`]) that the planner asks and nothing else.
//!
//! The planner holds no collision state. Each iteration it tells its world
//! where the iteration's edges will be ([`World::prepare`]: one end at the
//! new pose, the other within a translation reach of it), then asks whether
//! the new pose is free ([`World::pose_free`]) and whether edges are free
//! ([`World::edge_free`]). [`SphereWorld`] (keep-out spheres and the bounds,
//! for a point chaser) is the planner's default; [`BodyWorld`] is a chaser
//! with a body among keep-out spheres and [`Ellipsoid`]s; a constraint on
//! attitude is another world, or a world that wraps one of these:
//! [`ConstrainedWorld`] adds a docking corridor, an alignment cone and
//! keep-in / keep-out cones to any world. Two methods have defaults that
//! change nothing: [`World::check_ends`] names what is wrong with a start
//! or goal, and [`World::guide`] may replace a uniform sample (the
//! constrained world draws some in its corridor).
//!
//! # What every world promises: the continuous path is safe
//! An edge is free only when **every** pose of its continuous motion (the
//! screw or decoupled interpolation, [`Edge::at`]) is valid, not only the
//! checked ones. The sampled check of this module ([`sampled_edge_free`],
//! for worlds that report a [`Clearance`]) gets that from spacing: the edge
//! is checked at `n = ceil(L / res)` poses spaced `delta = L / n <= res`
//! apart in arc length along the translation's actual path (the helix of a
//! screw edge, whose speed is constant; the line of a decoupled one), and
//! `phi = theta / n` apart in rotation angle (both steerings turn at a
//! constant rate). Every pose of the motion is then within arc length,
//! hence translation, `delta / 2` and rotation `phi / 2` of a checked pose,
//! so a checked pose must have a clearance of more than `res / 2` in
//! translation and more than `phi / 2` in rotation. The end pose is always
//! checked. The start pose is a tree node: every node but the root passed
//! the margin test as the end of its own edge. For the root (the problem's
//! start, which need only be valid), the first piece is accepted when both
//! ends' translation clearances add up to more than `delta` and both
//! rotation clearances exceed `phi`: a pose of that piece at arc length `u`
//! is within `u` of the start or within `delta - u` of the first checked
//! pose, and within `phi` of both in rotation.
//!
//! [`SphereWorld`] proves the same for spheres with a broad phase that
//! skips most tests (see its module); its decisions are those of testing
//! every point at the same spacing.

mod bisection;
mod body;
mod constraints;
mod ellipsoid;
mod sphere;
mod sphere_edge;
mod zones;

pub use bisection::Bisection;
pub use body::BodyWorld;
pub use constraints::{
    Alignment, Approach, ConstrainedWorld, Constraint, Constraints, GUIDE_ATTITUDE, GUIDE_CORRIDOR,
    KEEP_OUT_TRIES, KeepIn, KeepOutCone, MAX_CONES, Margins,
};
pub use ellipsoid::Ellipsoid;
pub use sphere::{Sphere, SphereWorld};
pub use zones::{NearZones, ZoneOrder};

use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::rng::Rng;
use crate::space::{Bounds, Edge, Steering};

/// How far a pose is from becoming invalid: every pose whose translation is
/// less than `translation` (m) away and whose rotation is less than
/// `rotation` (rad, full angle) away is valid too. `<= 0` in either: the
/// pose may be invalid. A constraint that does not depend on the attitude
/// reports an infinite `rotation`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Clearance<R> {
    /// Translation clearance (m).
    pub translation: R,
    /// Rotation clearance (rad).
    pub rotation: R,
}

impl<R: Real> Clearance<R> {
    /// The clearance of a pose no constraint comes near.
    pub const UNBOUNDED: Self = Self {
        translation: R::INFINITY,
        rotation: R::INFINITY,
    };

    /// The smaller of the two in each part.
    #[inline]
    pub fn min(self, other: Self) -> Self {
        Self {
            translation: self.translation.min(other.translation),
            rotation: self.rotation.min(other.rotation),
        }
    }
}

/// What the planner fixes for every check: the box the poses must lie in,
/// its planar tolerance, and the edge resolution (the longest arc length
/// between two checked poses; every checked pose clears the constraints by
/// half of it, [`margin`](Self::margin)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Limits<R> {
    /// The box every checked pose's translation must lie in.
    pub bounds: Bounds<R>,
    /// Tolerance for a fixed (planar) axis
    /// ([`Bounds::planar_tolerance`]).
    pub planar_tol: R,
    /// Longest arc length (m) between two checked poses.
    pub resolution: R,
}

impl<R: Real> Limits<R> {
    /// The limits of planning in `bounds` at `resolution`.
    pub fn new(bounds: Bounds<R>, resolution: R) -> Self {
        Self {
            bounds,
            planar_tol: bounds.planar_tolerance(),
            resolution,
        }
    }

    /// The translation margin (m) every checked pose must clear: half the
    /// resolution.
    #[inline]
    pub fn margin(&self) -> R {
        self.resolution * R::HALF
    }

    /// Number of checked poses after the start for an edge of translation
    /// arc length `length` (at least 1: the end pose), saturating at
    /// `u32::MAX`.
    #[inline]
    pub fn samples(&self, length: R) -> u32 {
        let n = (length / self.resolution).ceil();
        if n >= R::ONE {
            n.to_u32_saturating()
        } else {
            1
        }
    }
}

/// Which constraints a query can meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Scope {
    /// The query lies in the region of the last [`World::prepare`]: an
    /// edge with one end at its centre and the other within its reach, or
    /// the centre pose itself. A world may then look only at what it
    /// gathered there.
    Prepared,
    /// Anywhere: every constraint counts.
    Anywhere,
}

/// One edge to check.
#[derive(Clone, Copy, Debug)]
pub struct EdgeQuery<'p, R> {
    /// The interpolation.
    pub steering: Steering,
    /// Start pose (a tree node).
    pub from: &'p Pose<R>,
    /// End pose.
    pub to: &'p Pose<R>,
    /// `false` when `from` was not checked with the margin (the root): then
    /// the first piece needs the clearance-sum test of the module docs.
    pub from_checked: bool,
    /// Where the edge lies.
    pub scope: Scope,
}

/// Decides which poses and edges are allowed (in the style of OMPL's
/// `StateValidityChecker` and `MotionValidator` together). The planner calls
/// only these methods; implementations must be deterministic, bounded and
/// panic-free, like the planner.
pub trait World<R: Real> {
    /// Checks the world's own inputs (for spheres: finite centres, positive
    /// radii) against the limits it will be checked in (a world whose edges
    /// could need more checked poses than a `u32` counts at this resolution
    /// must refuse). Called by
    /// [`Problem::validate_in`](crate::Problem::validate_in) before anything
    /// is built.
    fn validate(&self, limits: &Limits<R>) -> Result<(), ConfigError>;

    /// `true` when the pose is valid (no margin, bounds not included): the
    /// test the start and goal must pass.
    fn is_valid(&self, pose: &Pose<R>) -> bool;

    /// A lower bound of the pose's clearance (see [`Clearance`]).
    fn clearance(&self, pose: &Pose<R>) -> Clearance<R>;

    /// Gets ready for the queries of one iteration: until the next call,
    /// queries in [`Scope::Prepared`] are edges with one end at `center` and
    /// the other within translation `reach` of it, or `center` itself.
    fn prepare(&mut self, limits: &Limits<R>, center: &Pose<R>, reach: R);

    /// `true` when `pose` lies in the bounds and clears every constraint by
    /// the margin ([`Limits::margin`]): the test a new node passes.
    fn pose_free(&self, limits: &Limits<R>, pose: &Pose<R>, scope: Scope) -> bool;

    /// `true` when every pose of the edge's continuous motion is valid, and
    /// its end pose is free (see the module docs).
    fn edge_free(&self, limits: &Limits<R>, edge: &EdgeQuery<'_, R>) -> bool;

    /// The start and goal against the world's own constraints, for an error
    /// that names what is wrong (a [`ConstrainedWorld`] names the
    /// constraint). Called by
    /// [`Problem::validate_in`](crate::Problem::validate_in) once both are
    /// normalised and in the bounds, before [`is_valid`](Self::is_valid).
    /// The default refuses nothing.
    fn check_ends(&self, start: &Pose<R>, goal: &Pose<R>) -> Result<(), ConfigError> {
        let _ = (start, goal);
        Ok(())
    }

    /// May change a uniform sample (never a goal sample) before the planner
    /// steers toward it, drawing from `rng` (a [`ConstrainedWorld`] draws
    /// samples in its corridor). A world that overrides it must keep the
    /// sample density bounded below on the free space, which RRT*'s
    /// asymptotic argument needs. The default leaves the sample and draws
    /// nothing, so plans are unchanged.
    fn guide(&self, limits: &Limits<R>, rng: &mut Rng, sample: &mut Pose<R>) {
        let _ = (limits, rng, sample);
    }
}

/// The sampled edge check of the module docs, for a world that reports
/// clearances: every checked pose (the end first, then the interior in
/// bisection order) must lie in the bounds with a clearance above half the
/// spacing in translation and in rotation, and the root's first piece
/// passes the clearance-sum test. `clearance` is the world's.
pub fn sampled_edge_free<R: Real>(
    limits: &Limits<R>,
    edge: &EdgeQuery<'_, R>,
    clearance: impl Fn(&Pose<R>) -> Clearance<R>,
) -> bool {
    let motion = Edge::new(edge.steering, edge.from, edge.to);
    let length = motion.translation_length();
    let n = limits.samples(length);
    let nf = R::from_u32(n);
    let phi = edge.from.rotation.angle_to(edge.to.rotation) / nf;
    let margin = Clearance {
        translation: limits.margin(),
        rotation: phi * R::HALF,
    };
    let ok = |p: &Pose<R>| {
        let c = clearance(p);
        limits.bounds.contains(p.translation, limits.planar_tol)
            && c.translation > margin.translation
            && c.rotation > margin.rotation
    };
    if !ok(&motion.at(R::ONE)) {
        return false;
    }
    if !edge.from_checked {
        let delta = length / nf;
        let p1 = if n == 1 {
            *edge.to
        } else {
            motion.at(R::ONE / nf)
        };
        let (c0, c1) = (clearance(edge.from), clearance(&p1));
        if !(c0.translation + c1.translation > delta && c0.rotation > phi && c1.rotation > phi) {
            return false;
        }
    }
    Bisection::new(n).all(|i| ok(&motion.at(R::from_u32(i) / nf)))
}
