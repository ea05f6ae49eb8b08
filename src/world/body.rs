//! A chaser with a body: spheres fixed in the body frame, among keep-out
//! spheres and keep-out ellipsoids. The pose's attitude now decides whether
//! it is valid, and a screw edge sweeps other volumes than a decoupled one.
//!
//! # Validity
//! Body sphere `j` (offset `c_j` in the body frame, radius `rho_j`) is at
//! `w_j = R(q) c_j + t`. A pose is valid when every `w_j` is farther than
//! `r_k + rho_j` from every keep-out sphere's centre and farther than
//! `rho_j` from every keep-out ellipsoid (the distance test of
//! [`Ellipsoid::is_clear_of`]). The bounds constrain the body origin only.
//! An empty body is a point at the origin (radius 0).
//!
//! # Why the continuous motion is safe
//! Along an edge the origin's translation has arc length `L_t` and the
//! rotation turns by `theta` at a constant rate (both steerings), so a body
//! point at `|c| <= rho_max` from the origin moves at most `L_t +
//! theta rho_max` (its velocity is `v + w x c`). The edge is checked at `n =
//! ceil((L_t + theta rho_max) / res)` poses evenly spaced in the edge
//! parameter; both speeds are constant in it, so every body centre moves at
//! most `res` between two checked poses and every pose of the continuous
//! motion has each body centre within `res / 2` of where a checked pose put
//! it. A checked pose must therefore clear each zone by `rho_j + res / 2`;
//! distances to spheres and to ellipsoids are 1-Lipschitz in the point, so
//! the whole motion then clears them. The root's first piece (the root need
//! only be valid) passes when the smallest body clearance at both ends adds
//! up to more than the piece's body-point step.
//!
//! # Broad phase
//! Every body point is within `extent = max_j (|c_j| + rho_j)` of the
//! origin. Per iteration, the zones are gathered around the new pose with
//! the sphere world's reach plus `extent`; per edge, a zone (an ellipsoid by
//! its bounding sphere) is kept only if it may meet the origin path's
//! spheroid grown by `extent` ([`meets_spheroid`]). With none left only the
//! bounds are checked, by the sphere world's edge check on no zones.

use super::bisection::Bisection;
use super::ellipsoid::Ellipsoid;
use super::sphere::Sphere;
use super::sphere_edge::{check_edge, meets_spheroid};
use super::zones::{meets, slacked};
use super::{Clearance, EdgeQuery, Limits, Scope, World};
use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;
use crate::space::{Edge, Steering};

/// Zones of each kind remembered per iteration and per edge (more: all).
const NEAR: usize = 64;

/// Indices of zones, or all of them after an overflow.
#[derive(Clone, Copy, Debug)]
struct Near<const N: usize> {
    idx: [u32; N],
    len: usize,
    overflow: bool,
}

impl<const N: usize> Near<N> {
    const fn new() -> Self {
        Self {
            idx: [0; N],
            len: 0,
            overflow: false,
        }
    }

    fn clear(&mut self) {
        self.len = 0;
        self.overflow = false;
    }

    fn push(&mut self, i: usize) {
        match self.idx.get_mut(self.len) {
            Some(slot) => {
                *slot = i as u32;
                self.len += 1;
            }
            None => self.overflow = true,
        }
    }

    /// The kept indices, or `None` after an overflow.
    fn as_slice(&self) -> Option<&[u32]> {
        if self.overflow {
            None
        } else {
            self.idx.get(..self.len)
        }
    }
}

/// Calls `f` on every index of `set` (all `0..n` for `None`) until it
/// returns `false`; returns whether it never did.
#[inline]
fn all_of(set: Option<&[u32]>, n: usize, mut f: impl FnMut(usize) -> bool) -> bool {
    match set {
        Some(idx) => idx.iter().all(|&i| f(i as usize)),
        None => (0..n).all(f),
    }
}

/// The bounding sphere of an ellipsoid, for the broad phase.
#[inline]
fn bounding<R: Real>(e: &Ellipsoid<R>) -> Sphere<R> {
    Sphere {
        center: e.center,
        radius: e.reach(),
    }
}

/// A chaser body among keep-out spheres and ellipsoids (all borrowed).
#[derive(Clone, Copy, Debug)]
pub struct BodyWorld<'a, R> {
    body: &'a [Sphere<R>],
    spheres: &'a [Sphere<R>],
    ellipsoids: &'a [Ellipsoid<R>],
    /// `max_j |c_j|`: how far a rotation moves a body centre per radian.
    rho_max: R,
    /// `max_j (|c_j| + rho_j)`: every body point is this close to the origin.
    extent: R,
    near_spheres: Near<NEAR>,
    near_ellipsoids: Near<NEAR>,
}

impl<'a, R: Real> BodyWorld<'a, R> {
    /// A body (spheres in the body frame; none: a point) among keep-out
    /// spheres and ellipsoids ([`World::validate`] checks them all).
    pub fn new(
        body: &'a [Sphere<R>],
        spheres: &'a [Sphere<R>],
        ellipsoids: &'a [Ellipsoid<R>],
    ) -> Self {
        let (mut rho_max, mut extent) = (R::ZERO, R::ZERO);
        for s in body {
            let c = s.center.norm();
            rho_max = rho_max.max(c);
            extent = extent.max(c + s.radius);
        }
        Self {
            body,
            spheres,
            ellipsoids,
            rho_max,
            extent,
            near_spheres: Near::new(),
            near_ellipsoids: Near::new(),
        }
    }

    /// The body spheres (body frame).
    pub fn body(&self) -> &'a [Sphere<R>] {
        self.body
    }

    /// The keep-out spheres.
    pub fn spheres(&self) -> &'a [Sphere<R>] {
        self.spheres
    }

    /// The keep-out ellipsoids.
    pub fn ellipsoids(&self) -> &'a [Ellipsoid<R>] {
        self.ellipsoids
    }

    /// `max_j (|c_j| + rho_j)` (m): every body point is within it of the
    /// origin.
    pub fn extent(&self) -> R {
        self.extent
    }

    /// Calls `f(world centre, radius)` for every body sphere at `pose` (the
    /// origin with radius 0 for an empty body) until it returns `false`.
    #[inline]
    fn each_body_sphere(&self, pose: &Pose<R>, mut f: impl FnMut(Vec3<R>, R) -> bool) -> bool {
        if self.body.is_empty() {
            return f(pose.translation, R::ZERO);
        }
        self.body
            .iter()
            .all(|b| f(pose.rotation.rotate(b.center) + pose.translation, b.radius))
    }

    /// `true` when every body sphere at `pose` clears the zones of the two
    /// sets by `margin`.
    #[inline]
    fn clear(
        &self,
        pose: &Pose<R>,
        spheres: Option<&[u32]>,
        ellipsoids: Option<&[u32]>,
        margin: R,
    ) -> bool {
        self.each_body_sphere(pose, |w, rho| {
            all_of(spheres, self.spheres.len(), |k| {
                self.spheres.get(k).is_none_or(|s| {
                    let r = s.radius + rho + margin;
                    (w - s.center).norm_squared() > r * r
                })
            }) && all_of(ellipsoids, self.ellipsoids.len(), |k| {
                self.ellipsoids
                    .get(k)
                    .is_none_or(|e| e.is_clear_of(w, rho + margin))
            })
        })
    }

    /// The smallest clearance (m) of a body sphere at `pose` from the zones
    /// of the two sets (a lower bound for ellipsoids).
    fn body_clearance(
        &self,
        pose: &Pose<R>,
        spheres: Option<&[u32]>,
        ellipsoids: Option<&[u32]>,
    ) -> R {
        let mut m = R::INFINITY;
        self.each_body_sphere(pose, |w, rho| {
            all_of(spheres, self.spheres.len(), |k| {
                if let Some(s) = self.spheres.get(k) {
                    m = m.min(w.distance(s.center) - s.radius - rho);
                }
                true
            });
            all_of(ellipsoids, self.ellipsoids.len(), |k| {
                if let Some(e) = self.ellipsoids.get(k) {
                    m = m.min(e.distance_lower_bound(w) - rho);
                }
                true
            });
            true
        });
        m
    }

    /// The zones of `set` that may meet the origin path's spheroid
    /// `(a, b, sum)` grown by the extent and `margin`.
    fn edge_set<const N: usize>(
        &self,
        set: Option<&[u32]>,
        n: usize,
        zone: impl Fn(usize) -> Option<Sphere<R>>,
        (a, b, sum): (Vec3<R>, Vec3<R>, R),
        margin: R,
    ) -> Near<N> {
        let mut out = Near::<N>::new();
        all_of(set, n, |k| {
            if let Some(s) = zone(k)
                && meets_spheroid(&s, a, b, sum, margin + self.extent)
            {
                out.push(k);
            }
            !out.overflow
        });
        out
    }
}

impl<R: Real> World<R> for BodyWorld<'_, R> {
    /// Besides the shapes' numbers: a body centre at `rho_max` sweeps up to
    /// `pi rho_max` beyond the translation along an edge, so the body is
    /// refused when the longest edge's sweep (a helix of `pi/2` times the
    /// box's diagonal, plus that) would need more checked poses than
    /// [`slack::MAX_EDGE_CHECKS`] (fuzz finding 12).
    fn validate(&self, limits: &Limits<R>) -> Result<(), ConfigError> {
        if !self.body.iter().all(Sphere::is_valid) {
            return Err(ConfigError::BodyInvalid);
        }
        if !self.spheres.iter().all(Sphere::is_valid) {
            return Err(ConfigError::KeepOutInvalid);
        }
        if !self.ellipsoids.iter().all(Ellipsoid::is_valid) {
            return Err(ConfigError::EllipsoidInvalid);
        }
        let diag = limits.bounds.diagonal() + limits.planar_tol * R::from_f64(6.0);
        let sweep = diag * R::FRAC_PI_2 + R::PI * self.rho_max;
        if !(self.extent.is_finite()
            && sweep / limits.resolution < R::from_f64(slack::MAX_EDGE_CHECKS))
        {
            return Err(ConfigError::BodyInvalid);
        }
        Ok(())
    }

    fn is_valid(&self, pose: &Pose<R>) -> bool {
        self.clear(pose, None, None, R::ZERO)
    }

    /// A translation of `dt` and a rotation of `phi` move a body centre by at
    /// most `dt + phi rho_max`: half the body clearance to each.
    fn clearance(&self, pose: &Pose<R>) -> Clearance<R> {
        let c = self.body_clearance(pose, None, None);
        if self.rho_max > R::ZERO {
            Clearance {
                translation: c * R::HALF,
                rotation: c * R::HALF / self.rho_max,
            }
        } else {
            Clearance {
                translation: c,
                rotation: R::INFINITY,
            }
        }
    }

    fn prepare(&mut self, limits: &Limits<R>, center: &Pose<R>, reach: R) {
        let c = center.translation;
        let r = reach * (R::HALF + R::FRAC_PI_2 * R::HALF) + self.extent;
        let r = slacked(r, c.x.abs() + c.y.abs() + c.z.abs());
        let margin = limits.margin();
        self.near_spheres.clear();
        for (k, s) in self.spheres.iter().enumerate() {
            if meets(s, c, r, margin) {
                self.near_spheres.push(k);
            }
        }
        self.near_ellipsoids.clear();
        for (k, e) in self.ellipsoids.iter().enumerate() {
            if meets(&bounding(e), c, r, margin) {
                self.near_ellipsoids.push(k);
            }
        }
    }

    fn pose_free(&self, limits: &Limits<R>, pose: &Pose<R>, scope: Scope) -> bool {
        if !limits.bounds.contains(pose.translation, limits.planar_tol) {
            return false;
        }
        match scope {
            Scope::Prepared => self.clear(
                pose,
                self.near_spheres.as_slice(),
                self.near_ellipsoids.as_slice(),
                limits.margin(),
            ),
            Scope::Anywhere => self.clear(pose, None, None, limits.margin()),
        }
    }

    fn edge_free(&self, limits: &Limits<R>, q: &EdgeQuery<'_, R>) -> bool {
        // the bounds, on the origin's path (the sphere check on no zones)
        if !check_edge(limits, &[], None, q.steering, q.from, q.to, false) {
            return false;
        }
        let (a, b) = (q.from.translation, q.to.translation);
        let k = match q.steering {
            Steering::Screw => R::FRAC_PI_2,
            Steering::Decoupled => R::ONE,
        };
        let sum = a.distance(b) * k;
        let margin = limits.margin();
        let (ss, es) = match q.scope {
            Scope::Prepared => (
                self.near_spheres.as_slice(),
                self.near_ellipsoids.as_slice(),
            ),
            Scope::Anywhere => (None, None),
        };
        let spheres = self.edge_set::<NEAR>(
            ss,
            self.spheres.len(),
            |i| self.spheres.get(i).copied(),
            (a, b, sum),
            margin,
        );
        let ellipsoids = self.edge_set::<NEAR>(
            es,
            self.ellipsoids.len(),
            |i| self.ellipsoids.get(i).map(bounding),
            (a, b, sum),
            margin,
        );
        // an overflow keeps the whole source set
        let sset = if spheres.overflow {
            ss
        } else {
            spheres.as_slice()
        };
        let eset = if ellipsoids.overflow {
            es
        } else {
            ellipsoids.as_slice()
        };
        if sset.is_some_and(<[u32]>::is_empty) && eset.is_some_and(<[u32]>::is_empty) {
            return true;
        }
        let motion = Edge::new(q.steering, q.from, q.to);
        let sweep = motion.translation_length() + motion.angle() * self.rho_max;
        // validation bounds the sweep; a longer one (rounding noise of huge
        // coordinates) is refused rather than checked more coarsely
        if !(sweep / limits.resolution < R::from_f64(slack::MAX_EDGE_CHECKS)) {
            return false;
        }
        let n = limits.samples(sweep);
        let nf = R::from_u32(n);
        let ok = |p: &Pose<R>| self.clear(p, sset, eset, margin);
        if !ok(&motion.at(R::ONE)) {
            return false;
        }
        if !q.from_checked {
            let delta = sweep / nf;
            let p1 = if n == 1 {
                *q.to
            } else {
                motion.at(R::ONE / nf)
            };
            if !(self.body_clearance(q.from, sset, eset) + self.body_clearance(&p1, sset, eset)
                > delta)
            {
                return false;
            }
        }
        Bisection::new(n).all(|i| ok(&motion.at(R::from_u32(i) / nf)))
    }
}
