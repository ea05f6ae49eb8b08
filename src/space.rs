//! The state space: bounds, goal region, sampling and steering (local paths).
//!
//! Knows poses and the metric; knows nothing of obstacles or the tree.

use crate::math::dual_quat::{DecoupledPath, Pose, ScrewPath};
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::rng::Rng;

/// The translation sampling box. An axis with `min == max` is fixed; with
/// exactly one fixed axis the problem is planar.
///
/// # Storage
/// `#[repr(C)]`: `min` then `max`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Bounds<R> {
    /// Lower corner.
    pub min: Vec3<R>,
    /// Upper corner.
    pub max: Vec3<R>,
}

impl<R: Real> Bounds<R> {
    /// A box from its corners.
    pub const fn new(min: Vec3<R>, max: Vec3<R>) -> Self {
        Self { min, max }
    }

    /// The normal of the plane when exactly one axis has zero extent.
    pub fn planar_normal(&self) -> Option<Vec3<R>> {
        let fixed = [
            self.min.x == self.max.x,
            self.min.y == self.max.y,
            self.min.z == self.max.z,
        ];
        match fixed {
            [true, false, false] => Some(Vec3::new(R::ONE, R::ZERO, R::ZERO)),
            [false, true, false] => Some(Vec3::new(R::ZERO, R::ONE, R::ZERO)),
            [false, false, true] => Some(Vec3::new(R::ZERO, R::ZERO, R::ONE)),
            _ => None,
        }
    }

    /// `true` when `p` lies in the box. A fixed axis accepts a rounding-level
    /// offset (`tol`) so that an in-plane screw motion, which is planar
    /// analytically, is not rejected for a `1e-16` wobble.
    #[inline]
    pub fn contains(&self, p: Vec3<R>, tol: R) -> bool {
        let ok = |v: R, lo: R, hi: R| {
            if lo == hi {
                (v - lo).abs() <= tol
            } else {
                v >= lo && v <= hi
            }
        };
        ok(p.x, self.min.x, self.max.x)
            && ok(p.y, self.min.y, self.max.y)
            && ok(p.z, self.min.z, self.max.z)
    }

    /// The length of the box's diagonal.
    pub fn diagonal(&self) -> R {
        self.min.distance(self.max)
    }
}

/// The goal region: both tolerances must hold.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct GoalTolerance<R> {
    /// Largest distance (m) between the translation and the goal's.
    pub translation: R,
    /// Largest **full** rotation angle (rad), `2 acos(|q . q_goal|)`.
    pub rotation: R,
}

impl<R: Real> GoalTolerance<R> {
    /// `true` when `p` is inside the goal region around `goal`.
    #[inline]
    pub fn contains(&self, goal: &Pose<R>, p: &Pose<R>) -> bool {
        (p.translation - goal.translation).norm_squared() <= self.translation * self.translation
            && p.rotation.angle_to(goal.rotation) <= self.rotation
    }
}

/// How edges interpolate between two poses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(u8)]
pub enum Steering {
    /// Screw linear interpolation of unit dual quaternions (ScLERP): the seed
    /// paper's planner; the translation moves on a helix.
    Screw = 0,
    /// Straight-line translation and SLERP rotation: the decoupled baseline.
    Decoupled = 1,
}

/// A local path (edge) between two poses, prepared for many evaluations.
#[derive(Clone, Copy, Debug)]
pub enum Edge<R> {
    /// A screw motion.
    Screw(ScrewPath<R>),
    /// A straight line with SLERP.
    Decoupled(DecoupledPath<R>),
}

impl<R: Real> Edge<R> {
    /// The edge from `a` to `b` under `steering`.
    #[inline]
    pub fn new(steering: Steering, a: &Pose<R>, b: &Pose<R>) -> Self {
        match steering {
            Steering::Screw => Edge::Screw(ScrewPath::new(a.to_dual_quat(), b.to_dual_quat())),
            Steering::Decoupled => Edge::Decoupled(DecoupledPath::new(*a, *b)),
        }
    }

    /// The pose at `s` in `[0, 1]`.
    #[inline]
    pub fn at(&self, s: R) -> Pose<R> {
        match self {
            Edge::Screw(p) => p.at(s).to_pose(),
            Edge::Decoupled(p) => p.at(s),
        }
    }

    /// The length of the path traced by the translation (helix or line).
    #[inline]
    pub fn translation_length(&self) -> R {
        match self {
            Edge::Screw(p) => p.translation_length(),
            Edge::Decoupled(p) => p.translation_length(),
        }
    }

    /// The rotation angle swept, in `[0, pi]`.
    #[inline]
    pub fn angle(&self) -> R {
        match self {
            Edge::Screw(p) => p.angle(),
            Edge::Decoupled(p) => p.angle(),
        }
    }
}

/// Steers from `near` toward `target`: the pose at `alpha = min(1, max_step / d)`
/// along the edge, where `d` is their metric distance. Returns the target
/// itself when it is within one step.
#[inline]
pub fn steer<R: Real>(
    steering: Steering,
    max_step: R,
    near: &Pose<R>,
    target: &Pose<R>,
    d: R,
) -> Pose<R> {
    if d <= max_step {
        return *target;
    }
    Edge::new(steering, near, target).at(max_step / d)
}

/// Draws a sample: the goal with probability `goal_bias`, otherwise a
/// uniform translation in the bounds and a uniform rotation (about the plane
/// normal only, for planar problems).
///
/// The stream is consumed in a fixed order: one draw for the bias, then (when
/// not the goal) three for the translation and three (one, planar) for the
/// rotation.
#[inline]
pub fn sample<R: Real>(
    rng: &mut Rng,
    bounds: &Bounds<R>,
    planar_normal: Option<Vec3<R>>,
    goal: &Pose<R>,
    goal_bias: R,
) -> Pose<R> {
    if rng.unit::<R>() < goal_bias {
        return *goal;
    }
    let translation = rng.point_in_box(bounds.min, bounds.max);
    let rotation: Quat<R> = match planar_normal {
        Some(n) => rng.rotation_about(n),
        None => rng.rotation(),
    };
    Pose {
        translation,
        rotation,
    }
}
