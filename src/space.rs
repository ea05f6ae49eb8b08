//! The state space: bounds, goal region, sampling and steering (local paths).
//!
//! Knows poses and the metric; knows nothing of obstacles or the tree.

use crate::math::dual_quat::{DecoupledPath, Pose, ScrewPath};
use crate::math::quat::{Quat, sinc};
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

    /// `true` unless the box is planar and `q` turns about another axis than
    /// its normal: the vector part's component off the normal is at most
    /// [`slack::NOT_PLANAR`](crate::math::slack::NOT_PLANAR). `q` is a
    /// normalised rotation.
    pub fn admits_rotation(&self, q: &Quat<R>) -> bool {
        let Some(n) = self.planar_normal() else {
            return true;
        };
        let v = q.vector();
        !((v - n.scale(v.dot(n))).norm() > R::from_f64(crate::math::slack::NOT_PLANAR))
    }

    /// A bound on the fixed-axis wobble of planar screw motions in the box:
    /// [`slack::rel`](crate::math::slack::rel) of `1 + ` its diagonal.
    #[inline]
    pub fn planar_tolerance(&self) -> R {
        let scale = R::ONE + self.diagonal();
        scale * crate::math::slack::rel::<R>()
    }

    /// The length of the box's diagonal.
    pub fn diagonal(&self) -> R {
        self.min.distance(self.max)
    }

    /// `true` when axis `i` (0, 1, 2) has zero extent.
    #[inline]
    pub fn is_fixed(&self, i: usize) -> bool {
        self.min.axis(i) == self.max.axis(i)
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

/// The translation of an edge alone, as a function of `s` in `[0, 1]`: what
/// the keep-out and bounds tests need, at a fraction of the cost of a pose.
///
/// For a screw edge with logarithm `[0, a] + eps [0, b]` (in the start's
/// frame, `h = |a|` the half angle), the origin's path is the helix
/// `t(s) = 2s b_par + 2s sinc(2hs) b_perp + 2s^2 sinc(hs)^2 (a x b)`, where
/// `b_par`, `b_perp` split `b` along and across `a`; with
/// `sinc(2x) = sinc(x) cos(x)` one point costs one `sin` and one `cos`
/// (no product, no renormalisation). At `h = 0` it is the straight line
/// `2s b`. The three vectors are rotated into the world frame once.
#[derive(Clone, Copy, Debug)]
pub enum Track<R> {
    /// A straight line (decoupled steering).
    Line {
        /// Start.
        a: Vec3<R>,
        /// End.
        b: Vec3<R>,
    },
    /// A helix (screw steering): `t0 + p s + q s sinc(hs) cos(hs) + c (s sinc(hs))^2`.
    Helix {
        /// Start.
        t0: Vec3<R>,
        /// `2 R b_par`.
        p: Vec3<R>,
        /// `2 R b_perp`.
        q: Vec3<R>,
        /// `2 R (a x b)`.
        c: Vec3<R>,
        /// Half angle `|a|`.
        h: R,
        /// Arc length `2 |b|`.
        length: R,
    },
}

impl<R: Real> Track<R> {
    /// The translation path of the edge `from -> to` under `steering`.
    #[inline]
    pub fn new(steering: Steering, from: &Pose<R>, to: &Pose<R>) -> Self {
        match steering {
            Steering::Decoupled => Track::Line {
                a: from.translation,
                b: to.translation,
            },
            Steering::Screw => {
                let xi = ScrewPath::new(from.to_dual_quat(), to.to_dual_quat()).log();
                let a = xi.real.vector();
                let b = xi.dual.vector();
                let h2 = a.norm_squared();
                // below this the split of `b` does not matter (sinc(2hs) = 1)
                let b_par = if h2 > R::from_f64(1e-30) {
                    a.scale(a.dot(b) / h2)
                } else {
                    b
                };
                let b_perp = b - b_par;
                let r = from.rotation;
                Track::Helix {
                    t0: from.translation,
                    p: r.rotate(b_par.scale(R::TWO)),
                    q: r.rotate(b_perp.scale(R::TWO)),
                    c: r.rotate(a.cross(b).scale(R::TWO)),
                    h: h2.sqrt(),
                    length: b.norm() * R::TWO,
                }
            }
        }
    }

    /// The translation at `s`.
    #[inline]
    pub fn at(&self, s: R) -> Vec3<R> {
        match self {
            Track::Line { a, b } => a.lerp(*b, s),
            Track::Helix { t0, p, q, c, h, .. } => {
                let x = *h * s;
                let (sn, cs) = (x.sin(), x.cos());
                let sx = s * sinc(x, sn);
                *t0 + p.scale(s) + q.scale(sx * cs) + c.scale(sx * sx)
            }
        }
    }

    /// The arc length (the same number as [`Edge::translation_length`]).
    #[inline]
    pub fn length(&self) -> R {
        match self {
            Track::Line { a, b } => a.distance(*b),
            Track::Helix { length, .. } => *length,
        }
    }

    /// Largest deviation from the start along `axis` (0, 1, 2) over the
    /// whole path, bounded from the coefficients (every factor of `s` is in
    /// `[0, 1]`): a planar edge has exactly 0 here.
    #[inline]
    pub fn reach_along(&self, axis: usize) -> R {
        match self {
            Track::Line { a, b } => (b.axis(axis) - a.axis(axis)).abs(),
            Track::Helix { p, q, c, .. } => {
                p.axis(axis).abs() + q.axis(axis).abs() + c.axis(axis).abs()
            }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The track's points are the translations of the full edge's poses.
    #[test]
    fn track_matches_the_pose_path() {
        let mut rng = Rng::new(5);
        let lo = Vec3::new(-50.0f64, -50.0, -50.0);
        let hi = Vec3::new(50.0, 50.0, 50.0);
        for k in 0..400 {
            let a = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let mut b = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            match k % 5 {
                0 => b.rotation = a.rotation, // pure translation
                1 => b.rotation = a.rotation * Quat::exp_pure(Vec3::new(1e-9, 0.0, 0.0)), // tiny turn
                2 => {
                    b.rotation = a.rotation
                        * Quat::from_axis_angle(
                            Vec3::new(0.0, 0.0, 1.0),
                            core::f64::consts::PI - 1e-4,
                        )
                } // near pi
                _ => {}
            }
            for steering in [Steering::Screw, Steering::Decoupled] {
                let e = Edge::new(steering, &a, &b);
                let t = Track::new(steering, &a, &b);
                assert_eq!(t.length().to_bits(), e.translation_length().to_bits());
                for i in 0..=16 {
                    let s = f64::from(i) / 16.0;
                    let d = (t.at(s) - e.at(s).translation).norm();
                    assert!(d < 1e-9 * (1.0 + t.length()), "k={k} s={s} d={d}");
                }
            }
        }
    }

    #[test]
    fn planar_track_has_no_reach_off_the_plane() {
        let z = Vec3::new(0.0f64, 0.0, 1.0);
        let a = Pose {
            translation: Vec3::new(1.0, 2.0, 0.0),
            rotation: Quat::from_axis_angle(z, 0.3),
        };
        let b = Pose {
            translation: Vec3::new(9.0, -4.0, 0.0),
            rotation: Quat::from_axis_angle(z, 2.9),
        };
        assert_eq!(Track::new(Steering::Screw, &a, &b).reach_along(2), 0.0);
        let c = Pose {
            translation: Vec3::new(9.0, -4.0, 0.0),
            rotation: Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.5),
        };
        assert!(Track::new(Steering::Screw, &a, &c).reach_along(2) > 0.01);
    }
}
