//! The motion of one edge as a function of its parameter `s` in `[0, 1]`:
//! the pose (the planner's [`Edge`], so the motion flown is the motion the
//! planner checked), its first and second derivatives in `s`, and the three
//! numbers that bound them — arc length `L = |dp/ds|`, angle
//! `theta = |dw/ds|` and curvature term `kappa = |d^2p/ds^2|` — from which
//! [`Profile`](super::Profile) chooses how fast `s` may run.

use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::space::{Edge, Steering};

/// How the translation moves along the edge.
#[derive(Clone, Copy, Debug)]
enum Shape<R> {
    /// A screw motion: `dp/ds = R(q(s)) db` and `d^2p/ds^2 = R(q(s)) ddb`
    /// with constant body-frame vectors.
    Helix { db: Vec3<R>, ddb: Vec3<R> },
    /// A straight line: `dp/ds = d`, `d^2p/ds^2 = 0`.
    Line { d: Vec3<R> },
}

/// One edge prepared for evaluating its motion and derivatives.
///
/// For a screw edge with relative logarithm `[0, a] + eps [0, b]` (in the
/// start's frame, [`ScrewPath::log`](crate::ScrewPath::log)), the pose is
/// `x(s) = x_a exp(s xi)`, so `x(s)^-1 dx/ds = xi` is constant: the body
/// angular velocity per unit `s` is `2a`, the body-frame velocity of the
/// origin `2b`. Hence `dp/ds = R(q(s)) 2b` (speed `L = 2|b|`, constant),
/// `d^2p/ds^2 = (R 2a) x (R 2b) = R(q(s)) 4 (a x b)` (the centripetal
/// acceleration of the helix, of size `kappa = 4 |a x b| <= theta L`,
/// orthogonal to `dp/ds`), and the world angular velocity per unit `s` is
/// `R(q_a) 2a` (the axis is fixed: `2a` is invariant under rotations about
/// itself). A decoupled edge has `dp/ds = t_b - t_a`, `d^2p/ds^2 = 0` and
/// the same rotation (SLERP), angular velocity `R(q_a) 2 log(q_a* q_b)`.
#[derive(Clone, Copy, Debug)]
pub struct EdgeMotion<R> {
    edge: Edge<R>,
    shape: Shape<R>,
    omega: Vec3<R>,
    length: R,
    angle: R,
    curvature: R,
}

impl<R: Real> EdgeMotion<R> {
    /// The edge `from -> to` under `steering` (as [`Edge::new`]).
    #[inline]
    pub fn new(steering: Steering, from: &Pose<R>, to: &Pose<R>) -> Self {
        let edge = Edge::new(steering, from, to);
        match edge {
            Edge::Screw(p) => {
                let xi = p.log();
                let a2 = xi.real.vector().scale(R::TWO);
                let b2 = xi.dual.vector().scale(R::TWO);
                let ddb = a2.cross(b2);
                Self {
                    edge,
                    shape: Shape::Helix { db: b2, ddb },
                    omega: from.rotation.rotate(a2),
                    length: p.translation_length(),
                    angle: p.angle(),
                    curvature: ddb.norm(),
                }
            }
            Edge::Decoupled(p) => Self {
                edge,
                shape: Shape::Line {
                    d: to.translation - from.translation,
                },
                omega: from.rotation.rotate(p.rotation_log().scale(R::TWO)),
                length: p.translation_length(),
                angle: p.angle(),
                curvature: R::ZERO,
            },
        }
    }

    /// The arc length of the translation, `|dp/ds|` (m; constant along the
    /// edge).
    #[inline]
    pub fn length(&self) -> R {
        self.length
    }

    /// The rotation angle swept, `|omega| / (ds/dt)` (rad, in `[0, pi]`).
    #[inline]
    pub fn angle(&self) -> R {
        self.angle
    }

    /// `|d^2p/ds^2|` (m; constant along the edge): the helix's centripetal
    /// term, 0 for a straight line.
    #[inline]
    pub fn curvature(&self) -> R {
        self.curvature
    }

    /// The world-frame angular velocity per unit `ds/dt` (rad; constant).
    #[inline]
    pub fn omega(&self) -> Vec3<R> {
        self.omega
    }

    /// The pose at `s` (the planner's [`Edge::at`]).
    #[inline]
    pub fn at(&self, s: R) -> Pose<R> {
        self.edge.at(s)
    }

    /// The pose at `s`, `dp/ds` and `d^2p/ds^2` there (world frame).
    #[inline]
    pub fn derivatives(&self, s: R) -> (Pose<R>, Vec3<R>, Vec3<R>) {
        let pose = self.edge.at(s);
        let (d1, d2) = self.derivatives_at(&pose);
        (pose, d1, d2)
    }

    /// `dp/ds` and `d^2p/ds^2` at a pose of this edge.
    #[inline]
    pub fn derivatives_at(&self, pose: &Pose<R>) -> (Vec3<R>, Vec3<R>) {
        match self.shape {
            Shape::Helix { db, ddb } => (pose.rotation.rotate(db), pose.rotation.rotate(ddb)),
            Shape::Line { d } => (d, Vec3::ZERO),
        }
    }
}
