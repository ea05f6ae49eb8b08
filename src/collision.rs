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
//!
//! # The sphere fast path ([`MotionCheck::check_edge`])
//! Spheres and bounds only constrain the translation, so the planner checks
//! edges on their [`Track`] (the translation alone: no pose, no
//! renormalisation per point) and proves most tests unnecessary before
//! computing any point. The decisions are those of testing every point; only
//! the work differs:
//! - **zones per iteration**: every edge of one iteration has an end at the
//!   new pose `x` and the other within translation `D` of it, so it lies
//!   within `D (1/2 + pi/4)` of `x`; the zones meeting that ball are gathered
//!   once ([`NearZones`]) and each edge looks only at those. With many zones
//!   and storage for their order ([`ZoneOrder`],
//!   [`Planner::order_zones`](crate::Planner::order_zones)) they are kept
//!   in order along the axis their centres spread most on, and the
//!   gathering reads only the slab of centres within `D (1/2 + pi/4)` plus
//!   the largest radius and the margin of `x` along it (a binary search,
//!   then a scan);
//! - **broad phase per edge**: a path of arc length `L` from `a` to `b` lies in
//!   the prolate spheroid `|p - a| + |p - b| <= L`, so a zone can matter only
//!   if `|c - a| + |c - b| <= L + 2 (r + margin)`. A helix is at most `pi/2`
//!   times its chord (its angle is at most `pi`), so before any logarithm
//!   `L <= pi/2 |b - a|` (`|b - a|` for a line); the exact `L` then narrows
//!   the set. With no zone left, no interior point can fail a sphere test;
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
//! carry a rounding slack), so the continuous-path guarantee above is
//! unchanged. For the root's first piece the clearances are the minima over
//! the remaining zones: a zone left out is farther than the margin from every
//! point, so its own sum is above `2 margin >= delta`.

use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::space::{Bounds, Edge, Steering, Track};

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

/// Indices of the zones near a point, gathered once per planner iteration so
/// that each edge looks at a handful of zones, not all of them. Holds up to
/// `N`; with more, [`as_slice`](Self::as_slice) is `None` (use every zone).
#[derive(Clone, Copy, Debug)]
pub struct NearZones<const N: usize> {
    idx: [u32; N],
    len: usize,
    overflow: bool,
}

impl<const N: usize> Default for NearZones<N> {
    fn default() -> Self {
        Self::new()
    }
}

/// `reach` grown by a rounding slack for points of size `scale`.
#[inline]
fn slacked<R: Real>(reach: R, scale: R) -> R {
    reach + R::EPSILON * R::from_f64(64.0) * (R::ONE + scale + reach)
}

/// `true` when the sphere `s`, inflated by `margin`, may meet the ball
/// `(center, reach)` (`reach` already slacked).
#[inline]
fn meets<R: Real>(s: &Sphere<R>, center: Vec3<R>, reach: R, margin: R) -> bool {
    let r = reach + s.radius + margin;
    let r = r + R::EPSILON
        * R::from_f64(64.0)
        * (r + s.center.x.abs() + s.center.y.abs() + s.center.z.abs());
    (s.center - center).norm_squared() <= r * r
}

/// `true` when the sphere `s`, inflated by `margin`, may meet the prolate
/// spheroid `{p : |p - a| + |p - b| <= sum}` (which holds every point of a
/// path of length `sum` from `a` to `b`): a point `p` of both would give
/// `|c - a| + |c - b| <= |p - a| + |p - b| + 2 |c - p| <= sum + 2 (r + margin)`.
/// A rounding slack is added, so `false` is certain.
#[inline]
fn meets_spheroid<R: Real>(s: &Sphere<R>, a: Vec3<R>, b: Vec3<R>, sum: R, margin: R) -> bool {
    let lim = sum + (s.radius + margin) * R::TWO;
    let scale = lim
        + s.center.x.abs()
        + s.center.y.abs()
        + s.center.z.abs()
        + a.x.abs()
        + a.y.abs()
        + a.z.abs();
    let lim = lim + R::EPSILON * R::from_f64(64.0) * (R::ONE + scale);
    // the spheroid lies in the ball (midpoint, sum / 2): a far zone is ruled
    // out without a square root (`|c - a| + |c - b| >= 2 |c - m|`)
    let half = lim * R::HALF;
    if (s.center - (a + b).scale(R::HALF)).norm_squared()
        > half * half * (R::ONE + R::EPSILON * R::from_f64(16.0))
    {
        return false;
    }
    s.center.distance(a) + s.center.distance(b) <= lim
}

/// The keep-out zones in order along one axis (by centre), so that
/// gathering the zones near a point reads only the slab of them that can
/// reach it instead of every zone. The indices live in caller storage (one
/// `u16` per zone); the zones themselves stay where and as they are.
#[derive(Clone, Copy, Debug)]
pub struct ZoneOrder<'a, R> {
    /// Zone indices by `(centre[axis], index)`; empty: none in order.
    order: &'a [u16],
    axis: usize,
    /// The largest zone radius.
    r_max: R,
    /// The largest `|c.x| + |c.y| + |c.z|` of a centre.
    c_max: R,
}

impl<'a, R: Real> ZoneOrder<'a, R> {
    /// Below this many zones a pass over all of them is as cheap (with 30
    /// and 48 zones the ordered gathering ran more instructions).
    pub const MIN_ZONES: usize = 64;

    /// No zones in order (gathering reads every zone).
    pub const NONE: Self = Self {
        order: &[],
        axis: 0,
        r_max: R::ZERO,
        c_max: R::ZERO,
    };

    /// Puts the indices of `zones` (valid spheres: finite centres) in
    /// `storage`, in order along the axis their centres spread most on,
    /// ties by index (so the order is unique). `None`, with `storage`
    /// untouched, for fewer than [`MIN_ZONES`](Self::MIN_ZONES) zones, more
    /// than 65,536, or a `storage` shorter than `zones`.
    pub fn new(zones: &[Sphere<R>], storage: &'a mut [u16]) -> Option<Self> {
        let n = zones.len();
        if n < Self::MIN_ZONES || n > usize::from(u16::MAX) + 1 {
            return None;
        }
        let ids = storage.get_mut(..n)?;
        let inf = R::INFINITY;
        let (mut lo, mut hi) = (Vec3::new(inf, inf, inf), Vec3::new(-inf, -inf, -inf));
        let (mut r_max, mut c_max) = (R::ZERO, R::ZERO);
        for s in zones {
            let c = s.center;
            lo = Vec3::new(lo.x.min(c.x), lo.y.min(c.y), lo.z.min(c.z));
            hi = Vec3::new(hi.x.max(c.x), hi.y.max(c.y), hi.z.max(c.z));
            r_max = r_max.max(s.radius);
            c_max = c_max.max(c.x.abs() + c.y.abs() + c.z.abs());
        }
        let spread = hi - lo;
        let axis = if spread.x >= spread.y && spread.x >= spread.z {
            0
        } else if spread.y >= spread.z {
            1
        } else {
            2
        };
        for (i, slot) in ids.iter_mut().enumerate() {
            *slot = i as u16;
        }
        let key = |i: u16| {
            zones
                .get(i as usize)
                .map_or(R::ZERO, |s| s.center.axis(axis))
        };
        // (key, index) order: keys are finite, so this is total
        let before = |a: u16, b: u16| key(a) < key(b) || (key(a) == key(b) && a < b);
        heap_sort(ids, before);
        Some(Self {
            order: ids,
            axis,
            r_max,
            c_max,
        })
    }

    /// `true` when the zones are in order (gathering reads a slab).
    pub fn is_ordered(&self) -> bool {
        !self.order.is_empty()
    }
}

/// Sorts `v` by `before` (a strict total order) with no recursion and no
/// extra memory.
fn heap_sort(v: &mut [u16], before: impl Fn(u16, u16) -> bool) {
    let sift = |v: &mut [u16], mut i: usize, n: usize| {
        // one level down per round
        while 2 * i + 1 < n {
            let mut c = 2 * i + 1;
            if c + 1 < n
                && let (Some(&l), Some(&r)) = (v.get(c), v.get(c + 1))
                && before(l, r)
            {
                c += 1;
            }
            match (v.get(i), v.get(c)) {
                (Some(&p), Some(&ch)) if before(p, ch) => v.swap(i, c),
                _ => break,
            }
            i = c;
        }
    };
    let n = v.len();
    for i in (0..n / 2).rev() {
        sift(v, i, n);
    }
    for end in (1..n).rev() {
        v.swap(0, end);
        sift(v, 0, end);
    }
}

impl<const N: usize> NearZones<N> {
    /// No zones.
    pub const fn new() -> Self {
        Self {
            idx: [0; N],
            len: 0,
            overflow: false,
        }
    }

    /// Keeps the zones of `zones` whose sphere inflated by `margin` comes
    /// within `reach` of `center` (a superset: rounding slack is added).
    pub fn gather<R: Real>(&mut self, zones: &[Sphere<R>], center: Vec3<R>, reach: R, margin: R) {
        self.len = 0;
        self.overflow = false;
        let reach = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
        for (i, s) in zones.iter().enumerate() {
            if meets(s, center, reach, margin) && !self.push(i as u32) {
                return;
            }
        }
    }

    /// [`gather`](Self::gather) through `order` (made from these `zones`):
    /// the same zones (in the order's order), reading only those whose
    /// centre is within the largest reach any zone could need along the
    /// order's axis. With no order, the plain pass.
    pub fn gather_ordered<R: Real>(
        &mut self,
        zones: &[Sphere<R>],
        order: &ZoneOrder<'_, R>,
        center: Vec3<R>,
        reach: R,
        margin: R,
    ) {
        let ids = order.order;
        if ids.is_empty() {
            return self.gather(zones, center, reach, margin);
        }
        // `meets` keeps a zone only if `|c - center|` is at most its
        // slacked `reach + radius + margin`; `w` bounds that for every zone,
        // with room for the rounding of `w` itself and of `c_a - p`
        let sixty_four_eps = R::EPSILON * R::from_f64(64.0);
        let p = center.axis(order.axis);
        let reach_s = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
        let w = reach_s + order.r_max + margin;
        let w = (w + sixty_four_eps * (w + order.c_max)) * (R::ONE + sixty_four_eps)
            + sixty_four_eps * p.abs();
        // `meets` compares squares: when a zone's `r * r` overflows it keeps
        // the zone however far (inf <= inf), which no slab reproduces; `w`
        // bounds every zone's `r`, so a finite `w * w` rules that out
        if !(w.is_finite() && p.is_finite() && (w * w).is_finite()) {
            return self.gather(zones, center, reach, margin);
        }
        self.len = 0;
        self.overflow = false;
        let key = |i: u16| {
            zones
                .get(i as usize)
                .map_or(R::ZERO, |s| s.center.axis(order.axis))
        };
        let (lo, hi) = (p - w, p + w);
        let start = ids.partition_point(|&i| key(i) < lo);
        for &i in ids.get(start..).unwrap_or(&[]) {
            let Some(s) = zones.get(i as usize) else {
                continue;
            };
            if s.center.axis(order.axis) > hi {
                break;
            }
            if meets(s, center, reach_s, margin) && !self.push(u32::from(i)) {
                return;
            }
        }
    }

    /// Keeps zone `i`; `false` (and the overflow flag) when the list is full.
    #[inline]
    fn push(&mut self, i: u32) -> bool {
        match self.idx.get_mut(self.len) {
            Some(slot) => {
                *slot = i;
                self.len += 1;
                true
            }
            None => {
                self.overflow = true;
                false
            }
        }
    }

    /// The gathered indices, or `None` after an overflow (then every zone
    /// counts).
    pub fn as_slice(&self) -> Option<&[u32]> {
        if self.overflow {
            None
        } else {
            self.idx.get(..self.len)
        }
    }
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

impl<R: Real> MotionCheck<R> {
    /// `true` when every point of the ball `(center, reach)` (slacked) lies in
    /// the box on each free axis, and `track` (when given) stays within the
    /// planar tolerance on each fixed axis.
    fn ball_inside(
        &self,
        center: Vec3<R>,
        reach: R,
        track: Option<&Track<R>>,
        start: Vec3<R>,
    ) -> bool {
        let reach = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
        (0..3).all(|a| {
            let (lo, hi) = (self.bounds.min.axis(a), self.bounds.max.axis(a));
            if lo == hi {
                match track {
                    Some(t) => {
                        let dev = (start.axis(a) - lo).abs() + t.reach_along(a);
                        slacked(dev, lo.abs() + start.axis(a).abs()) <= self.planar_tol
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
    fn stays_planar(&self, steering: Steering, from: &Pose<R>, to: &Pose<R>) -> bool {
        (0..3).all(|i| {
            if !self.bounds.is_fixed(i) {
                return true;
            }
            let lo = self.bounds.min.axis(i);
            let (fa, ta) = (from.translation.axis(i), to.translation.axis(i));
            match steering {
                Steering::Decoupled => {
                    (fa - lo).abs() <= self.planar_tol && (ta - lo).abs() <= self.planar_tol
                }
                Steering::Screw => {
                    let about_axis = |q: crate::math::quat::Quat<R>| {
                        let v = q.vector();
                        (0..3).all(|j| j == i || v.axis(j) == R::ZERO)
                    };
                    fa == ta
                        && (fa - lo).abs() <= self.planar_tol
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
    pub fn check_edge(
        &self,
        zones: &[Sphere<R>],
        near: Option<&[u32]>,
        steering: Steering,
        from: &Pose<R>,
        to: &Pose<R>,
        tight_start: bool,
    ) -> bool {
        let margin = self.resolution * R::HALF;
        let (a, b) = (from.translation, to.translation);
        if !self.bounds.contains(b, self.planar_tol) {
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
            && self.ball_inside(mid, sum * R::HALF, None, a)
            && self.stays_planar(steering, from, to)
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
        let check_bounds = !self.ball_inside(mid, sum * R::HALF, Some(&track), a);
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
        // free (this only ever rejects; `1e-6` and the tolerance are room
        // for the rounding of a genuine helix)
        if !(length <= chord * k * (R::ONE + R::from_f64(1e-6)) + self.planar_tol) {
            return false;
        }
        let n = self.samples(length);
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
            (!check_bounds || self.bounds.contains(p, self.planar_tol))
                && clear_of(zones, set, p, margin)
        };
        let mut stride = m.checked_next_power_of_two().unwrap_or(1 << 31) / 2;
        while stride >= 1 {
            let mut j = stride;
            while j < m {
                let p = track.at(R::from_u32(j * c) / nf);
                if !point_ok(p, set) {
                    return false;
                }
                if let Some(e) = ends.get_mut(j as usize) {
                    *e = p;
                }
                j += stride * 2;
            }
            stride /= 2;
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
                && !self.ball_inside((p0 + p1).scale(R::HALF), arc * R::HALF, Some(&track), a);
            if inner.is_empty() && !inner_bounds {
                continue;
            }
            let iset = inner.set(set);
            let w = hi - lo;
            let mut stride = w.checked_next_power_of_two().unwrap_or(1 << 31) / 2;
            while stride >= 1 {
                let mut i = stride;
                while i < w {
                    let p = track.at(R::from_u32(lo + i) / nf);
                    if (inner_bounds && !self.bounds.contains(p, self.planar_tol))
                        || !clear_of(zones, iset, p, margin)
                    {
                        return false;
                    }
                    i += stride * 2;
                }
                stride /= 2;
            }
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

    /// Random zones in a box (planar when `flat`), some of them far out.
    fn random_zones<R: Real>(n: usize, seed: u64, flat: bool) -> Vec<Sphere<R>> {
        let mut rng = crate::rng::Rng::new(seed);
        let (lo, hi) = (R::from_f64(-50.0), R::from_f64(50.0));
        let z_hi = if flat { lo } else { hi };
        (0..n)
            .map(|i| {
                let mut c = rng.point_in_box(Vec3::new(lo, lo, lo), Vec3::new(hi, hi, z_hi));
                if i % 23 == 7 {
                    c.y += R::from_f64(1e4); // far along another axis
                }
                Sphere {
                    center: c,
                    radius: rng.uniform(R::from_f64(0.01), R::from_f64(12.0)),
                }
            })
            .collect()
    }

    /// Sorted indices of what `z` gathered, or `None` after an overflow.
    fn gathered<const N: usize>(z: &NearZones<N>) -> Option<Vec<u32>> {
        let mut v = z.as_slice()?.to_vec();
        v.sort_unstable();
        Some(v)
    }

    fn ordered_gather_matches_full_gather<R: Real>() {
        let mut rng = crate::rng::Rng::new(5);
        for (case, &n) in [64usize, 65, 200, 300, 512].iter().enumerate() {
            let zones = random_zones::<R>(n, case as u64 + 1, case % 2 == 1);
            let mut store = vec![0u16; n];
            let Some(order) = ZoneOrder::new(&zones, &mut store) else {
                panic!("{n} zones not ordered");
            };
            assert!(order.is_ordered());
            for q in 0..400 {
                let l = R::from_f64(-70.0);
                let h = R::from_f64(70.0);
                let mut c = rng.point_in_box(Vec3::new(l, l, l), Vec3::new(h, h, h));
                let reach =
                    rng.uniform(R::ZERO, R::from_f64(if q % 7 == 0 { 200.0 } else { 20.0 }));
                let margin = rng.uniform(R::ZERO, R::ONE);
                if q % 5 == 0 {
                    // a zone just within reach along the order's axis (the
                    // largest one at every other such query): the slab's edge
                    let big = zones
                        .iter()
                        .fold(zones[0], |a, &b| if b.radius > a.radius { b } else { a });
                    let s = if q % 10 == 0 { big } else { zones[q % n] };
                    let d = (s.radius + reach + margin) * R::from_f64(1.0 - 1e-5);
                    c = s.center;
                    match order.axis {
                        0 => c.x -= d,
                        1 => c.y -= d,
                        _ => c.z -= d,
                    }
                }
                let (mut all, mut slab) = (NearZones::<64>::new(), NearZones::<64>::new());
                all.gather(&zones, c, reach, margin);
                slab.gather_ordered(&zones, &order, c, reach, margin);
                assert_eq!(gathered(&all), gathered(&slab), "{n} zones, query {q}");
            }
        }
    }

    #[test]
    fn ordered_gather_matches_full_gather_f64() {
        ordered_gather_matches_full_gather::<f64>();
    }

    #[test]
    fn ordered_gather_matches_full_gather_f32() {
        ordered_gather_matches_full_gather::<f32>();
    }

    /// Centres so far out that a zone's slacked reach squared overflows:
    /// the plain pass keeps such zones (`inf <= inf`), so the ordered one
    /// must too (the planner fuzz target found the two disagreeing).
    fn ordered_gather_matches_full_gather_when_squares_overflow<R: Real>() {
        let far = R::MAX / R::from_f64(1e10);
        let mut zones = random_zones::<R>(64, 4, false);
        zones[10].center.x = far;
        zones[20].center.y = -far;
        let mut store = vec![0u16; zones.len()];
        let Some(order) = ZoneOrder::new(&zones, &mut store) else {
            panic!("64 zones not ordered");
        };
        for reach in [R::ZERO, R::ONE, R::from_f64(1e3), far] {
            let c = Vec3::new(R::ZERO, R::ZERO, R::ZERO);
            let (mut all, mut slab) = (NearZones::<128>::new(), NearZones::<128>::new());
            all.gather(&zones, c, reach, R::ZERO);
            slab.gather_ordered(&zones, &order, c, reach, R::ZERO);
            assert_eq!(
                gathered(&all),
                gathered(&slab),
                "reach {:e}",
                reach.to_f64()
            );
        }
    }

    #[test]
    fn ordered_gather_matches_full_gather_when_squares_overflow_f64() {
        ordered_gather_matches_full_gather_when_squares_overflow::<f64>();
    }

    #[test]
    fn ordered_gather_matches_full_gather_when_squares_overflow_f32() {
        ordered_gather_matches_full_gather_when_squares_overflow::<f32>();
    }

    #[test]
    fn zone_order_sorts_by_the_widest_axis_and_index() {
        let mut zones = random_zones::<f64>(300, 9, false);
        for s in zones.iter_mut() {
            s.center.x *= 0.1; // y or z spreads most now
            s.center.y = (s.center.y * 0.1).round(); // ties on y, broken by index
        }
        zones[3].center.y = 1e4; // y spreads most
        let mut store = [0u16; 301];
        let Some(o) = ZoneOrder::new(&zones, &mut store) else {
            panic!("not ordered");
        };
        assert_eq!(o.axis, 1);
        let ids = o.order;
        assert_eq!(ids.len(), 300);
        let mut seen = ids.to_vec();
        seen.sort_unstable();
        assert!(seen.iter().copied().eq(0..300u16), "a permutation");
        for w in ids.windows(2) {
            let (a, b) = (zones[w[0] as usize].center.y, zones[w[1] as usize].center.y);
            assert!(a < b || (a == b && w[0] < w[1]), "{w:?}");
        }
    }

    #[test]
    fn too_few_zones_or_short_storage_order_nothing() {
        let few = random_zones::<f64>(ZoneOrder::<f64>::MIN_ZONES - 1, 2, false);
        let mut store = [7u16; 600];
        assert!(ZoneOrder::new(&few, &mut store).is_none());
        let many = random_zones::<f64>(300, 3, false);
        assert!(ZoneOrder::new(&many, &mut store[..299]).is_none());
        assert!(store.iter().all(|&v| v == 7), "storage untouched");
        // no order: the full pass
        let (mut all, mut none) = (NearZones::<64>::new(), NearZones::<64>::new());
        let c = Vec3::new(1.0, 2.0, 3.0);
        all.gather(&many, c, 15.0, 0.25);
        none.gather_ordered(&many, &ZoneOrder::NONE, c, 15.0, 0.25);
        assert_eq!(gathered(&all), gathered(&none));
        assert!(gathered(&all).is_some_and(|v| !v.is_empty()));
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
