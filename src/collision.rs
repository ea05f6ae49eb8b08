//! Keep-out zones and the edge (motion) check.
//!
//! # Why the continuous path is safe, not only the checked poses
//! An edge is checked at `n = ceil(L / res)` poses spaced `delta = L / n <= res`
//! apart **in arc length** along the translation's actual path (the helix
//! for screw edges, whose speed is constant, the line for decoupled ones).
//! Every point of the continuous path is then within arc length, hence
//! Euclidean distance, `delta / 2` of a checked pose. So each checked pose
//! must clear every sphere by more than the margin `res / 2`: the zones are
//! inflated by half the resolution. The one pose that is not re-checked with
//! the margin is the edge's start, which is a tree node: every node but the
//! root passed the margin test as the end of its own edge. For the root (the
//! problem's start, which need only be strictly outside), the first piece of
//! an edge is accepted when `clearance(p0) + clearance(p1) > delta`: a point
//! inside a sphere at arc length `u` from `p0` would make that sum at most
//! `u + (delta - u)`.
//!
//! # Order
//! The end pose first (the most likely to fail, and needed for the new node),
//! then the interior poses in bisection order (`n/2`, then `n/4, 3n/4`, ...),
//! computed arithmetically, with no queue.

use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::space::{Bounds, Edge};

/// A spherical keep-out zone: a valid path keeps every pose's translation
/// strictly outside.
///
/// # Storage
/// `#[repr(C)]`: `center` then `radius`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Sphere<R> {
    /// Center (m).
    pub center: Vec3<R>,
    /// Radius (m), positive.
    pub radius: R,
}

impl<R: Real> Sphere<R> {
    /// `true` when the center is finite and the radius positive and finite.
    pub fn is_valid(&self) -> bool {
        self.center.is_finite() && self.radius.is_finite() && self.radius > R::ZERO
    }
}

/// Decides which poses are allowed, in the style of OMPL's
/// `StateValidityChecker`, with a clearance so that edges can be checked
/// with a guarantee between samples.
pub trait Validity<R: Real> {
    /// `true` when the pose clears every constraint by more than `margin`
    /// metres of translation (with `margin = 0`: the pose is valid).
    fn is_clear(&self, pose: &Pose<R>, margin: R) -> bool;

    /// A lower bound of how far (m) the translation can move before the pose
    /// becomes invalid; `<= 0` when it is invalid.
    fn clearance(&self, pose: &Pose<R>) -> R;
}

/// The keep-out zones of a problem.
#[derive(Clone, Copy, Debug)]
pub struct KeepOut<'a, R> {
    spheres: &'a [Sphere<R>],
}

impl<'a, R: Real> KeepOut<'a, R> {
    /// A set of zones (validated by the planner's constructor).
    pub const fn new(spheres: &'a [Sphere<R>]) -> Self {
        Self { spheres }
    }

    /// The zones.
    pub fn spheres(&self) -> &'a [Sphere<R>] {
        self.spheres
    }
}

impl<R: Real> Validity<R> for KeepOut<'_, R> {
    #[inline]
    fn is_clear(&self, pose: &Pose<R>, margin: R) -> bool {
        let p = pose.translation;
        self.spheres.iter().all(|s| {
            let r = s.radius + margin;
            (p - s.center).norm_squared() > r * r
        })
    }

    #[inline]
    fn clearance(&self, pose: &Pose<R>) -> R {
        let p = pose.translation;
        self.spheres
            .iter()
            .fold(R::INFINITY, |m, s| m.min(p.distance(s.center) - s.radius))
    }
}

/// The edge checker: resolution, bounds and the validity of poses.
#[derive(Clone, Copy, Debug)]
pub struct MotionCheck<R> {
    /// Longest arc length between two checked poses.
    pub resolution: R,
    /// The box every checked pose must lie in.
    pub bounds: Bounds<R>,
    /// Tolerance for a fixed (planar) axis.
    pub planar_tol: R,
}

impl<R: Real> MotionCheck<R> {
    /// Number of checked poses after the start for an edge of this length
    /// (at least 1: the end pose), saturating at `u32::MAX`.
    #[inline]
    pub fn samples(&self, length: R) -> u32 {
        let n = (length / self.resolution).ceil();
        if n >= R::ONE {
            n.to_u32_saturating()
        } else {
            1
        }
    }

    /// `true` when the pose is in the bounds and clears the zones by the
    /// margin `resolution / 2`.
    #[inline]
    pub fn pose_ok<V: Validity<R>>(&self, v: &V, p: &Pose<R>) -> bool {
        self.bounds.contains(p.translation, self.planar_tol)
            && v.is_clear(p, self.resolution * R::HALF)
    }

    /// Checks the edge (see the module docs). `tight_start` says that the
    /// start pose was not checked with the margin (the root); then the first
    /// piece gets the clearance-sum test. The end pose is checked even when
    /// it is already known to be valid, so the answer is self-contained.
    pub fn check<V: Validity<R>>(
        &self,
        v: &V,
        edge: &Edge<R>,
        start: &Pose<R>,
        tight_start: bool,
    ) -> bool {
        let n = self.samples(edge.translation_length());
        let nf = R::from_u32(n);
        if !self.pose_ok(v, &edge.at(R::ONE)) {
            return false;
        }
        if tight_start {
            let delta = edge.translation_length() / nf;
            let p1 = if n == 1 {
                edge.at(R::ONE)
            } else {
                edge.at(R::ONE / nf)
            };
            if !(v.clearance(start) + v.clearance(&p1) > delta) {
                return false;
            }
        }
        // bisection order over 1..n: odd multiples of each power-of-two stride
        let mut stride = n.checked_next_power_of_two().unwrap_or(1 << 31) / 2;
        while stride >= 1 {
            let mut i = stride;
            while i < n {
                if !self.pose_ok(v, &edge.at(R::from_u32(i) / nf)) {
                    return false;
                }
                i = match i.checked_add(stride * 2) {
                    Some(j) => j,
                    None => break,
                };
            }
            stride /= 2;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::Quat;
    use crate::space::Steering;

    fn pose(x: f64, y: f64, z: f64) -> Pose<f64> {
        Pose {
            translation: Vec3::new(x, y, z),
            rotation: Quat::IDENTITY,
        }
    }

    fn checker() -> MotionCheck<f64> {
        MotionCheck {
            resolution: 0.5,
            bounds: Bounds::new(
                Vec3::new(-100.0, -100.0, -100.0),
                Vec3::new(100.0, 100.0, 100.0),
            ),
            planar_tol: 1e-9,
        }
    }

    #[test]
    fn straight_edge_through_sphere_is_rejected() {
        let zones = [Sphere {
            center: Vec3::new(5.0, 0.0, 0.0),
            radius: 1.0,
        }];
        let v = KeepOut::new(&zones);
        let (a, b) = (pose(0.0, 0.0, 0.0), pose(10.0, 0.0, 0.0));
        let e = Edge::new(Steering::Decoupled, &a, &b);
        assert!(!checker().check(&v, &e, &a, false));
        let c = pose(10.0, 3.0, 0.0);
        let e = Edge::new(Steering::Decoupled, &pose(0.0, 3.0, 0.0), &c);
        assert!(checker().check(&v, &e, &a, false));
    }

    #[test]
    fn bisection_visits_every_interior_index_once() {
        for n in 1u32..70 {
            let mut seen = [0u32; 70];
            let mut stride = n.next_power_of_two() / 2;
            while stride >= 1 {
                let mut i = stride;
                while i < n {
                    seen[i as usize] += 1;
                    i += stride * 2;
                }
                stride /= 2;
            }
            for (i, &c) in seen.iter().enumerate().take(n as usize).skip(1) {
                assert_eq!(c, 1, "n={n} i={i}");
            }
        }
    }

    #[test]
    fn grazing_edge_is_rejected_by_the_margin() {
        // passes 0.2 m from the surface between samples: outside, but within margin 0.25
        let zones = [Sphere {
            center: Vec3::new(5.0, 0.0, 0.0),
            radius: 1.0,
        }];
        let v = KeepOut::new(&zones);
        let (a, b) = (pose(0.0, 1.2, 0.0), pose(10.0, 1.2, 0.0));
        let e = Edge::new(Steering::Decoupled, &a, &b);
        assert!(!checker().check(&v, &e, &a, false));
    }
}
