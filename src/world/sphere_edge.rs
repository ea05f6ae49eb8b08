//! The sphere world's edge check: the decisions of testing every sample of
//! the edge (module docs of [`world`](super)) against the keep-out spheres
//! and the bounds, with most tests proven unnecessary before any point is
//! computed. Spheres and bounds only constrain the translation, so edges are
//! checked on their [`Track`] (the translation alone: no pose, no
//! renormalisation per point).
//!
//! - **broad phase per edge**: a path of arc length `L` from `a` to `b` lies
//!   in the prolate spheroid `|p - a| + |p - b| <= L`, so a zone can matter
//!   only if `|c - a| + |c - b| <= L + 2 (r + margin)`. A helix is at most
//!   `pi/2` times its chord (its angle is at most `pi`), so before any
//!   logarithm `L <= pi/2 |b - a|` (`|b - a|` for a line); the exact `L`
//!   then narrows the set. With no zone left, no interior point can fail a
//!   sphere test;
//! - **bounds**: when the ball `(midpoint, L/2)`, which holds the spheroid,
//!   lies inside the box on every free axis, and on each fixed axis the path
//!   provably stays within the planar tolerance (from the end poses alone
//!   when it can, see `stays_planar`, else from [`Track::reach_along`]),
//!   interior points are not tested against the bounds (the end pose always
//!   is);
//! - **chunks**: otherwise the `n` points are split into at most 32 chunks;
//!   the chunk ends are tested in bisection order, then each chunk whose own
//!   spheroid (ends and arc length of the chunk) a remaining zone or the box
//!   may meet has its inside points tested, in bisection order.
//!
//! Every test that is skipped is one the exact path passes (all the bounds
//! carry a rounding slack, [`slack`]), so the continuous-path guarantee is
//! unchanged. For the root's first piece the clearances are the minima over
//! the remaining zones: a zone left out is farther than the margin from
//! every point, so its own sum is above `2 margin >= delta`.

use super::Limits;
use super::bisection::Bisection;
use super::sphere::Sphere;
use super::zones::slacked;
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;
use crate::space::{Steering, Track};

/// `true` when the sphere `s`, inflated by `margin`, may meet the prolate
/// spheroid `{p : |p - a| + |p - b| <= sum}` (which holds every point of a
/// path of length `sum` from `a` to `b`): a point `p` of both would give
/// `|c - a| + |c - b| <= |p - a| + |p - b| + 2 |c - p| <= sum + 2 (r + margin)`.
/// A rounding slack is added, so `false` is certain.
#[inline]
pub(super) fn meets_spheroid<R: Real>(
    s: &Sphere<R>,
    a: Vec3<R>,
    b: Vec3<R>,
    sum: R,
    margin: R,
) -> bool {
    let lim = sum + (s.radius + margin) * R::TWO;
    let scale = lim
        + s.center.x.abs()
        + s.center.y.abs()
        + s.center.z.abs()
        + a.x.abs()
        + a.y.abs()
        + a.z.abs();
    let lim = lim + slack::rel::<R>() * (R::ONE + scale);
    // the spheroid lies in the ball (midpoint, sum / 2): a far zone is ruled
    // out without a square root (`|c - a| + |c - b| >= 2 |c - m|`)
    let half = lim * R::HALF;
    if (s.center - (a + b).scale(R::HALF)).norm_squared()
        > half * half * (R::ONE + slack::rel_square::<R>())
    {
        return false;
    }
    s.center.distance(a) + s.center.distance(b) <= lim
}

/// A set of zones: a list of indices, or all of them.
#[derive(Clone, Copy)]
enum Zones<'z> {
    Some(&'z [u32]),
    All,
}

/// Calls `f` on each zone of the set until it returns `false`; returns
/// whether it never did.
#[inline]
fn all_zones<R: Real>(
    zones: &[Sphere<R>],
    set: Zones<'_>,
    mut f: impl FnMut(&Sphere<R>) -> bool,
) -> bool {
    match set {
        Zones::All => zones.iter().all(f),
        Zones::Some(idx) => idx
            .iter()
            .all(|&i| zones.get(i as usize).is_none_or(&mut f)),
    }
}

#[inline]
fn clear_of<R: Real>(zones: &[Sphere<R>], set: Zones<'_>, p: Vec3<R>, margin: R) -> bool {
    all_zones(zones, set, |s| {
        let r = s.radius + margin;
        (p - s.center).norm_squared() > r * r
    })
}

#[inline]
fn clearance_of<R: Real>(zones: &[Sphere<R>], set: Zones<'_>, p: Vec3<R>) -> R {
    let mut m = R::INFINITY;
    all_zones(zones, set, |s| {
        m = m.min(p.distance(s.center) - s.radius);
        true
    });
    m
}

/// Chunks of an edge's points that are proven clear as a whole.
const CHUNKS: u32 = 32;

/// The zones of `src` that may meet a spheroid, in a small buffer; when more
/// meet than fit, the whole of `src`.
struct EdgeZones<const N: usize> {
    idx: [u32; N],
    len: usize,
    overflow: bool,
}

impl<const N: usize> EdgeZones<N> {
    /// The zones of `src` that may meet the spheroid `(a, b, sum)`.
    #[inline]
    fn gather<R: Real>(
        zones: &[Sphere<R>],
        src: Zones<'_>,
        a: Vec3<R>,
        b: Vec3<R>,
        sum: R,
        margin: R,
    ) -> Self {
        let mut e = Self {
            idx: [0; N],
            len: 0,
            overflow: false,
        };
        let mut push = |i: u32, s: &Sphere<R>| {
            if meets_spheroid(s, a, b, sum, margin) {
                match e.idx.get_mut(e.len) {
                    Some(slot) => {
                        *slot = i;
                        e.len += 1;
                        true
                    }
                    None => {
                        e.overflow = true;
                        false
                    }
                }
            } else {
                true
            }
        };
        match src {
            Zones::All => {
                for (i, s) in zones.iter().enumerate() {
                    if !push(i as u32, s) {
                        break;
                    }
                }
            }
            Zones::Some(idx) => {
                for &i in idx {
                    if let Some(s) = zones.get(i as usize)
                        && !push(i, s)
                    {
                        break;
                    }
                }
            }
        }
        e
    }

    #[inline]
    fn is_empty(&self) -> bool {
        !self.overflow && self.len == 0
    }

    /// The set to test: the kept indices, or `src` after an overflow.
    #[inline]
    fn set<'z>(&'z self, src: Zones<'z>) -> Zones<'z> {
        if self.overflow {
            src
        } else {
            Zones::Some(self.idx.get(..self.len).unwrap_or(&[]))
        }
    }
}

/// `true` when every point of the ball `(center, reach)` (slacked) lies in
/// the box on each free axis, and `track` (when given) stays within the
/// planar tolerance on each fixed axis.
fn ball_inside<R: Real>(
    limits: &Limits<R>,
    center: Vec3<R>,
    reach: R,
    track: Option<&Track<R>>,
    start: Vec3<R>,
) -> bool {
    let reach = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
    (0..3).all(|a| {
        let (lo, hi) = (limits.bounds.min.axis(a), limits.bounds.max.axis(a));
        if lo == hi {
            match track {
                Some(t) => {
                    let dev = (start.axis(a) - lo).abs() + t.reach_along(a);
                    slacked(dev, lo.abs() + start.axis(a).abs()) <= limits.planar_tol
                }
                // the caller proves the fixed axes otherwise
                None => true,
            }
        } else {
            let c = center.axis(a);
            c - reach >= lo && c + reach <= hi
        }
    })
}

/// `true` when the exact path provably keeps every fixed axis within the
/// planar tolerance, without computing it: a line between two poses that
/// are within the tolerance stays so (convexity); a screw motion between
/// two poses at the same height whose rotations both turn about that axis
/// only (the other two vector components exactly 0) is a rotation about
/// that axis plus an in-plane slide, so it stays at that height.
#[inline]
fn stays_planar<R: Real>(
    limits: &Limits<R>,
    steering: Steering,
    from: &Pose<R>,
    to: &Pose<R>,
) -> bool {
    (0..3).all(|i| {
        if !limits.bounds.is_fixed(i) {
            return true;
        }
        let lo = limits.bounds.min.axis(i);
        let (fa, ta) = (from.translation.axis(i), to.translation.axis(i));
        match steering {
            Steering::Decoupled => {
                (fa - lo).abs() <= limits.planar_tol && (ta - lo).abs() <= limits.planar_tol
            }
            Steering::Screw => {
                let about_axis = |q: crate::math::quat::Quat<R>| {
                    let v = q.vector();
                    (0..3).all(|j| j == i || v.axis(j) == R::ZERO)
                };
                fa == ta
                    && (fa - lo).abs() <= limits.planar_tol
                    && about_axis(from.rotation)
                    && about_axis(to.rotation)
            }
        }
    })
}

/// The edge check of the module docs for keep-out spheres, on the
/// translation alone, with the broad phase. `near` (from
/// [`NearZones`]) lists the only zones that can matter, or `None` for all
/// of them; `tight_start` as in [`check`](Self::check).
pub(super) fn check_edge<R: Real>(
    limits: &Limits<R>,
    zones: &[Sphere<R>],
    near: Option<&[u32]>,
    steering: Steering,
    from: &Pose<R>,
    to: &Pose<R>,
    tight_start: bool,
) -> bool {
    let margin = limits.resolution * R::HALF;
    let (a, b) = (from.translation, to.translation);
    if !limits.bounds.contains(b, limits.planar_tol) {
        return false;
    }
    let src = match near {
        Some(idx) => Zones::Some(idx),
        None => Zones::All,
    };
    let mid = (a + b).scale(R::HALF);
    let chord = a.distance(b);
    let k = match steering {
        Steering::Screw => R::FRAC_PI_2,
        Steering::Decoupled => R::ONE,
    };
    // a path of length <= k * chord: in the spheroid with that sum, which
    // lies in the ball (mid, sum / 2)
    let mut sum = chord * k;
    let mut local = EdgeZones::<64>::gather(zones, src, a, b, sum, margin);
    if local.is_empty()
        && ball_inside(limits, mid, sum * R::HALF, None, a)
        && stays_planar(limits, steering, from, to)
    {
        return true;
    }
    let track = Track::new(steering, from, to);
    let length = track.length();
    if let Steering::Screw = steering
        && length < sum
    {
        sum = length;
        local = EdgeZones::<64>::gather(zones, local.set(src), a, b, sum, margin);
    }
    let check_bounds = !ball_inside(limits, mid, sum * R::HALF, Some(&track), a);
    if local.is_empty() && !check_bounds {
        return true;
    }
    let set = local.set(src);
    if !clear_of(zones, set, b, margin) {
        return false;
    }
    // a helix is at most `pi/2` times its chord (a line exactly its
    // chord): a longer computed track is rounding noise (translations
    // far from the origin, e.g. 1e31 m in a point box), and checking it
    // at the resolution would be billions of poses; such an edge is not
    // free (this only ever rejects; `slack::HELIX_LENGTH` and the tolerance are room
    // for the rounding of a genuine helix)
    if !(length <= chord * k * (R::ONE + R::from_f64(slack::HELIX_LENGTH)) + limits.planar_tol) {
        return false;
    }
    let n = limits.samples(length);
    let nf = R::from_u32(n);
    if tight_start {
        let delta = length / nf;
        let p1 = if n == 1 { b } else { track.at(R::ONE / nf) };
        if !(clearance_of(zones, set, a) + clearance_of(zones, set, p1) > delta) {
            return false;
        }
    }
    // Two levels: the chunk boundaries (every `c`-th point) in bisection
    // order, then the inside of each chunk whose own spheroid a zone (or
    // the box) may meet; the other chunks' points provably pass.
    let c = n.div_ceil(CHUNKS).max(8);
    let m = n.div_ceil(c); // chunks, at most CHUNKS
    let mut ends = [a; CHUNKS as usize + 1];
    if let Some(e) = ends.get_mut(m as usize) {
        *e = b;
    }
    let point_ok = |p: Vec3<R>, set: Zones<'_>| {
        (!check_bounds || limits.bounds.contains(p, limits.planar_tol))
            && clear_of(zones, set, p, margin)
    };
    for j in Bisection::new(m) {
        let p = track.at(R::from_u32(j * c) / nf);
        if !point_ok(p, set) {
            return false;
        }
        if let Some(e) = ends.get_mut(j as usize) {
            *e = p;
        }
    }
    for j in 0..m {
        let lo = j * c;
        let hi = (lo + c).min(n);
        if hi - lo < 2 {
            continue;
        }
        let (p0, p1) = match (ends.get(j as usize), ends.get(j as usize + 1)) {
            (Some(&p0), Some(&p1)) => (p0, p1),
            _ => (a, b),
        };
        let arc = length * R::from_u32(hi - lo) / nf;
        let inner = EdgeZones::<16>::gather(zones, set, p0, p1, arc, margin);
        let inner_bounds = check_bounds
            && !ball_inside(
                limits,
                (p0 + p1).scale(R::HALF),
                arc * R::HALF,
                Some(&track),
                a,
            );
        if inner.is_empty() && !inner_bounds {
            continue;
        }
        let iset = inner.set(set);
        let w = hi - lo;
        for i in Bisection::new(w) {
            let p = track.at(R::from_u32(lo + i) / nf);
            if (inner_bounds && !limits.bounds.contains(p, limits.planar_tol))
                || !clear_of(zones, iset, p, margin)
            {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::super::{EdgeQuery, Limits, Scope, SphereWorld, World, sampled_edge_free};
    use super::*;
    use crate::math::quat::Quat;
    use crate::space::Bounds;

    fn pose(x: f64, y: f64, z: f64) -> Pose<f64> {
        Pose {
            translation: Vec3::new(x, y, z),
            rotation: Quat::IDENTITY,
        }
    }

    fn limits() -> Limits<f64> {
        Limits {
            resolution: 0.5,
            bounds: Bounds::new(
                Vec3::new(-100.0, -100.0, -100.0),
                Vec3::new(100.0, 100.0, 100.0),
            ),
            planar_tol: 1e-9,
        }
    }

    /// The fast check and the sampled one (its oracle) on one edge: they
    /// must agree, and the answer is returned.
    fn free(zones: &[Sphere<f64>], a: &Pose<f64>, b: &Pose<f64>) -> bool {
        let w = SphereWorld::new(zones);
        let q = EdgeQuery {
            steering: Steering::Decoupled,
            from: a,
            to: b,
            from_checked: true,
            scope: Scope::Anywhere,
        };
        let fast = w.edge_free(&limits(), &q);
        let slow = sampled_edge_free(&limits(), &q, |p| w.clearance(p));
        assert_eq!(fast, slow, "fast and sampled checks disagree");
        fast
    }

    #[test]
    fn straight_edge_through_sphere_is_rejected() {
        let zones = [Sphere {
            center: Vec3::new(5.0, 0.0, 0.0),
            radius: 1.0,
        }];
        assert!(!free(&zones, &pose(0.0, 0.0, 0.0), &pose(10.0, 0.0, 0.0)));
        assert!(free(&zones, &pose(0.0, 3.0, 0.0), &pose(10.0, 3.0, 0.0)));
    }

    #[test]
    fn grazing_edge_is_rejected_by_the_margin() {
        // passes 0.2 m from the surface between samples: outside, but within margin 0.25
        let zones = [Sphere {
            center: Vec3::new(5.0, 0.0, 0.0),
            radius: 1.0,
        }];
        assert!(!free(&zones, &pose(0.0, 1.2, 0.0), &pose(10.0, 1.2, 0.0)));
    }
}
