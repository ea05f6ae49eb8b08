//! Nearest-neighbour indexes over the tree's poses, in the metric.
//!
//! Two exact implementations share one contract, so either can serve the
//! planner and the same seed gives the same path with both:
//! - [`nearest`](NearestIndex::nearest): the node with the smallest metric
//!   distance to the query; ties go to the lowest node id;
//! - [`within`](NearestIndex::within): the nodes at distance `<= radius`,
//!   keeping the `cap` closest by (distance, id) when there are more,
//!   written to a [`Neighbours`] buffer, where a distance nobody needed yet
//!   may be left as a lower bound (see [`Neighbours`];
//!   [`Neighbours::finish`] gives the exact, ranked form).
//!
//! Distances are `metric.distance(node pose, query)`, node first.
//! An index sees node ids and poses, never tree links.
//!
//! # Why both indexes give the same bits
//! Every candidate goes through one scorer: for a nearest query it either
//! returns exactly `metric.distance(node, query)` or proves, with bounds that
//! are safe under rounding, that this distance exceeds a limit the caller
//! would reject anyway ([`distance_within`]); for a radius query it may also
//! prove the node inside the radius and return a lower bound instead. The
//! indexes differ only in which nodes they offer and in which order, and the
//! answers (the `(distance, id)` minimum; the set of the `cap` smallest
//! within the radius, each with the same exact distance or the same bound)
//! do not depend on that order.

pub mod grid;
pub mod linear;

pub use grid::{Grid, GridStorage};
pub use linear::Linear;

use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::space::Bounds;
use crate::tree::{Node, NodeId};

/// One neighbour: its id and metric distance to the query.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Neighbour<R> {
    /// Node id.
    pub id: NodeId,
    /// Metric distance from the node to the query.
    pub distance: R,
}

/// A bounded neighbour list (capacity `K`, at most `cap` used) that the
/// radius queries fill.
///
/// # Deferred distances
/// While a query collects (fewer than `cap` nodes in the radius so far), a
/// node that is certainly in the radius is kept with only a lower bound of
/// its distance: the exact distance costs an `atan2`, and most neighbours
/// never need it (choose-parent tries one or two, rewiring looks at the few
/// that would get cheaper). [`is_exact`](Self::is_exact) tells which entries
/// are exact; [`finish`](Self::finish) makes them all exact. Membership is
/// always exact: the set is the same as with exact distances everywhere.
///
/// # Order
/// Entries are in the order the index found them until more than `cap`
/// nodes were in the radius: then every distance is made exact and the
/// entries are kept as a max-heap by (distance, id), so the farthest can be
/// dropped in `O(log cap)`. [`finish`](Self::finish) ranks them nearest
/// first (ties: lower id) in every case; that canonical form is the same
/// whichever exact index filled the list.
#[derive(Clone, Debug)]
pub struct Neighbours<R, const K: usize> {
    items: heapless::Vec<Neighbour<R>, K>,
    /// `exact[i]`: `items[i].distance` is the exact distance (else a lower
    /// bound of it).
    exact: heapless::Vec<bool, K>,
    cap: usize,
    /// `cap` entries, every distance exact, in max-heap order.
    heap: bool,
}

/// `a` goes before `b` in (distance, id) order.
#[inline(always)]
fn before<R: Real>(a: &Neighbour<R>, b: &Neighbour<R>) -> bool {
    a.distance < b.distance || (a.distance == b.distance && a.id < b.id)
}

/// Swaps `v[i]` and `v[j]` for `i < j` (nothing when out of range; no panic path).
#[inline(always)]
fn swap_pair<T>(v: &mut [T], i: usize, j: usize) {
    if let Some((a, b)) = v.split_at_mut_checked(j)
        && let (Some(x), Some(y)) = (a.get_mut(i), b.first_mut())
    {
        core::mem::swap(x, y);
    }
}

/// Restores the max-heap below `i` (by (distance, id)).
///
/// The zone order's `heap_sort` (src/collision.rs) has its own sift: one
/// generic sift for both made the same plans but cost 1.7 % more
/// instructions per run on Cortex-M4F and Cortex-R5F in `f32` (exact QEMU
/// counts), and 0.3-2.3 % more on the host when kept out of line.
fn sift_down<R: Real>(v: &mut [Neighbour<R>], mut i: usize) {
    let n = v.len();
    // each round moves one level down: at most log2(K) rounds
    while 2 * i + 1 < n {
        let mut c = 2 * i + 1;
        if let (Some(l), Some(r)) = (v.get(c), v.get(c + 1))
            && before(l, r)
        {
            c += 1;
        }
        match (v.get(i), v.get(c)) {
            (Some(p), Some(ch)) if before(p, ch) => swap_pair(v, i, c),
            _ => break,
        }
        i = c;
    }
}

impl<R: Real, const K: usize> Neighbours<R, K> {
    /// An empty list keeping at most `min(cap, K)` entries.
    pub fn new(cap: usize) -> Self {
        Self {
            items: heapless::Vec::new(),
            exact: heapless::Vec::new(),
            cap: if cap < K { cap } else { K },
            heap: false,
        }
    }

    /// Empties the list and sets its limit.
    pub fn reset(&mut self, cap: usize) {
        self.items.clear();
        self.exact.clear();
        self.cap = if cap < K { cap } else { K };
        self.heap = false;
    }

    /// The entries (see the type's docs for their order and distances).
    pub fn as_slice(&self) -> &[Neighbour<R>] {
        &self.items
    }

    /// `true` when entry `i` holds its exact distance (`false` also past the end).
    #[inline]
    pub fn is_exact(&self, i: usize) -> bool {
        self.exact.get(i).copied().unwrap_or(false)
    }

    /// Records the exact distance of entry `i` (nothing past the end). The
    /// caller vouches that it is `metric.distance(node, query)`.
    #[inline]
    pub fn set_exact(&mut self, i: usize, distance: R) {
        if let (Some(n), Some(e)) = (self.items.get_mut(i), self.exact.get_mut(i)) {
            n.distance = distance;
            *e = true;
        }
    }

    /// Makes every distance exact (`metric.distance(node, query)` for the
    /// query the list was filled for; nodes missing from `nodes` keep their
    /// bound) and ranks the entries nearest first: the canonical form.
    pub fn finish(&mut self, nodes: &[Node<R>], metric: &Metric<R>, query: &Pose<R>) {
        self.resolve(|id| {
            nodes
                .get(id as usize)
                .map(|n| metric.distance(n.pose(), query))
        });
        self.sort_by_distance();
    }

    /// Exact distances for the deferred entries, from `exact(id)`.
    #[inline]
    pub(crate) fn resolve(&mut self, mut exact: impl FnMut(NodeId) -> Option<R>) {
        for (n, e) in self.items.iter_mut().zip(self.exact.iter_mut()) {
            if !*e && let Some(d) = exact(n.id) {
                n.distance = d;
                *e = true;
            }
        }
    }

    /// Sorts the entries by (distance, id) whatever their exactness
    /// (insertion sort: `K` is small).
    pub(crate) fn sort_by_distance(&mut self) {
        let (v, e) = (self.items.as_mut_slice(), self.exact.as_mut_slice());
        for i in 1..v.len() {
            let mut j = i;
            while j > 0 {
                match (v.get_mut(j - 1..=j), e.get_mut(j - 1..=j)) {
                    (Some([a, b]), Some([x, y])) if before(b, a) => {
                        core::mem::swap(a, b);
                        core::mem::swap(x, y);
                    }
                    _ => break,
                }
                j -= 1;
            }
        }
        self.heap = false;
    }

    /// The distance a candidate must beat to enter: infinite until more than
    /// `cap` nodes were offered (the list is then a full heap).
    #[inline]
    pub fn worst(&self) -> R {
        if self.heap {
            self.items.first().map_or(R::INFINITY, |n| n.distance)
        } else {
            R::INFINITY
        }
    }

    /// `true` when a node in the radius may still be kept with a deferred
    /// distance (room left, nothing dropped yet).
    #[inline]
    pub(crate) fn can_defer(&self) -> bool {
        self.items.len() < self.cap
    }

    /// `true` once the list is a full max-heap of exact distances.
    #[inline]
    pub(crate) fn is_heap(&self) -> bool {
        self.heap
    }

    /// Keeps a node certainly in the radius with a lower bound of its
    /// distance; only while [`can_defer`](Self::can_defer).
    #[inline]
    pub(crate) fn push_deferred(&mut self, id: NodeId, lower: R) {
        if self.items.len() < self.cap
            && self
                .items
                .push(Neighbour {
                    id,
                    distance: lower,
                })
                .is_ok()
        {
            let _ = self.exact.push(false);
        }
    }

    /// Offers a candidate with its exact distance; kept when among the `cap`
    /// best by (distance, id). When more than `cap` were offered, the
    /// entries must all be exact (the crate's queries see to that; a
    /// deferred bound would otherwise count as it is).
    #[inline]
    pub fn offer(&mut self, id: NodeId, distance: R) {
        if self.cap == 0 {
            return;
        }
        let new = Neighbour { id, distance };
        if !self.heap {
            if self.items.len() < self.cap {
                if self.items.push(new).is_ok() {
                    let _ = self.exact.push(true);
                }
                return;
            }
            // full: from now on a max-heap (bottom-up build, O(cap))
            for i in (0..self.items.len() / 2).rev() {
                sift_down(&mut self.items, i);
            }
            self.exact.iter_mut().for_each(|e| *e = true);
            self.heap = true;
        }
        match self.items.first_mut() {
            Some(top) if before(&new, top) => *top = new,
            _ => return,
        }
        sift_down(&mut self.items, 0);
    }

    /// Adds an exact entry at the end, ignoring order and the limit
    /// (capacity `K` still holds; `false` when full).
    pub fn push_unsorted(&mut self, id: NodeId, distance: R) -> bool {
        let ok = self.items.push(Neighbour { id, distance }).is_ok();
        if ok {
            let _ = self.exact.push(true);
            self.heap = false;
        }
        ok
    }

    /// Replaces the farthest entry (by (distance, id); every entry must be
    /// exact) with an exact one: for a list full to its capacity `K`.
    pub fn replace_farthest(&mut self, id: NodeId, distance: R) {
        let mut far: Option<usize> = None;
        for (i, n) in self.items.iter().enumerate() {
            if far
                .and_then(|f| self.items.get(f))
                .is_none_or(|f| before(f, n))
            {
                far = Some(i);
            }
        }
        if let Some(i) = far {
            self.set_exact(i, distance);
            if let Some(n) = self.items.get_mut(i) {
                n.id = id;
            }
            self.heap = false;
        }
    }

    /// Drops the entry of node `id`, keeping the others in order.
    pub fn remove(&mut self, id: NodeId) {
        self.retain(|n, _| n.id != id);
    }

    /// Keeps the entries for which `keep(entry, exact)` holds, in order.
    pub(crate) fn retain(&mut self, mut keep: impl FnMut(&Neighbour<R>, bool) -> bool) {
        let mut w = 0;
        for r in 0..self.items.len() {
            let (Some(&n), Some(&e)) = (self.items.get(r), self.exact.get(r)) else {
                break;
            };
            if keep(&n, e) {
                if let (Some(a), Some(b)) = (self.items.get_mut(w), self.exact.get_mut(w)) {
                    *a = n;
                    *b = e;
                }
                w += 1;
            }
        }
        self.items.truncate(w);
        self.exact.truncate(w);
        self.heap = false;
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// `true` when empty.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

/// The radius query's visitor, shared by both indexes so that they keep the
/// same nodes with the same (exact or deferred) distances.
pub(crate) struct Collector<'s, 'm, 'o, 'n, R, const K: usize, const UNIT: bool = false> {
    pub(crate) scorer: &'s Scorer<'m, R, UNIT>,
    pub(crate) out: &'o mut Neighbours<R, K>,
    pub(crate) nodes: &'n [Node<R>],
    pub(crate) radius: R,
    /// `min(radius, out.worst())`, kept up to date.
    pub(crate) limit: R,
    /// `Scorer::far_threshold(limit)`, for the linear scan's pre-test.
    pub(crate) far2: R,
}

impl<R: Real, const K: usize, const UNIT: bool> Collector<'_, '_, '_, '_, R, K, UNIT> {
    /// Offers node `id` (whose pose is `pose`).
    #[inline(always)]
    pub(crate) fn node(&mut self, id: NodeId, pose: &Pose<R>) {
        let defer = self.out.can_defer();
        match self.scorer.score_in(pose, self.limit, self.radius, defer) {
            Scored::Far => {}
            Scored::Deferred(lower) => self.out.push_deferred(id, lower),
            Scored::Exact(d) => {
                if !(d <= self.radius) {
                    return;
                }
                if !defer && !self.out.is_heap() {
                    // the first node past the cap: the list needs exact
                    // distances now to drop the farthest
                    let (scorer, nodes) = (self.scorer, self.nodes);
                    self.out
                        .resolve(|i| nodes.get(i as usize).map(|n| scorer.exact(n.pose())));
                }
                self.out.offer(id, d);
                let limit = self.radius.min(self.out.worst());
                if limit != self.limit {
                    self.limit = limit;
                    self.far2 = Scorer::<R>::far_threshold(limit);
                }
            }
        }
    }
}

/// What [`Scorer::score_in`] found.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Scored<R> {
    /// Certainly farther than the limit.
    Far,
    /// Certainly within the radius; a lower bound of the distance.
    Deferred(R),
    /// The exact distance.
    Exact(R),
}

/// `metric.distance(node, query)`, or `None` when it is certain that this
/// distance exceeds `limit` (so a caller accepting only distances `<= limit`
/// loses nothing).
///
/// The expensive part of the metric is the `atan2` of the rotation term. It
/// is skipped when a cheaper bound already decides:
/// 1. the exact translation term `tt > limit`;
/// 2. a lower bound of the half angle `h` from the dot product alone
///    (`c = |q1.q2|`, 7 flops, no cross product): `cos h <= C`, with
///    `C = c (1 + 20 eps) / min(|q1|^2 |q2|^2 (1 - 12 eps), 1)` (the minimum
///    makes it an upper bound for any norms; `1/x <= 3 - 2x` on `[1/2, 1]`
///    replaces the division for near-unit ones), and `h >= 2 sin(h/2) =
///    sqrt(2 (1 - cos h)) >= sqrt(2 (1 - C))`; shrunk by `4 eps` for the
///    rounding of libm's `atan2` (which the metric uses) and of the square
///    root. Then `tt + w_r * bound > limit` implies that the computed distance
///    is above `limit` too (rounding is monotonic).
///
/// A negative or NaN weight disables every shortcut.
#[inline]
pub fn distance_within<R: Real>(
    metric: &Metric<R>,
    node: &Pose<R>,
    query: &Pose<R>,
    limit: R,
) -> Option<R> {
    Scorer::new(metric, query).score(node, limit)
}

/// [`distance_within`] with the per-query numbers computed once.
///
/// `UNIT`: every node's squared rotation norm is known to be within
/// [`UNIT_SLACK`] of 1 (see [`Scorer::for_unit_nodes`]): the two per-node
/// norm terms are then per-query constants (a type parameter, so that the
/// per-node code has no branch on it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scorer<'m, R, const UNIT: bool = false> {
    metric: &'m Metric<R>,
    query: Pose<R>,
    /// `w_t^2 (1 - 16 eps)`.
    wt2: R,
    /// `|q2|^2 (1 - 12 eps)`: with the node's squared norm, a lower bound of
    /// the product of the squared norms.
    qn2: R,
    /// Both weights are non-negative: the shortcuts are sound.
    sound: bool,
    /// With `UNIT`: an upper bound of `1 / min(N, 1)` for every node
    /// (`N = |q1|^2 |q2|^2`), the factor of [`Scorer::lower`]'s `cos_up`.
    inv_unit: R,
    /// With `UNIT`: an upper bound of `N` for every node, for the deferral
    /// test of [`Scorer::score_in`].
    n_unit: R,
    /// With `UNIT`: `2 inv_unit (1 + 24 eps)`, so that `c * k2_unit` is at
    /// least twice the general `cos_up` bound.
    k2_unit: R,
    /// With `UNIT`: `w_r (1 - 6 eps)`, the general bound's `1 - 4 eps` with
    /// room for its own rounding and the product's.
    wr_lo: R,
}

/// How far from 1 a computed squared rotation norm may be for
/// [`Scorer::for_unit_nodes`] (relative, in units of `R::EPSILON`): the
/// planner's poses are normalised, so theirs are within a few `eps`.
pub(crate) const UNIT_SLACK: f64 = 64.0;

/// `true` when the computed `|q|^2` of `rotation` is within
/// [`UNIT_SLACK`]` eps` of 1 (`false` for NaN).
#[inline]
pub(crate) fn is_unit<R: Real>(rotation: &Quat<R>) -> bool {
    let d = R::EPSILON * R::from_f64(UNIT_SLACK);
    let n = rotation.norm_squared();
    n >= R::ONE - d && n <= R::ONE + d
}

/// An upper bound of `1 / min(x, 1)` for `x > 0`: `3 - 2x >= 1/x` on
/// `[1/2, 1]`, a division below.
#[inline(always)]
fn inv_min_one<R: Real>(x: R) -> R {
    if x >= R::HALF {
        (R::from_f64(3.0) - R::TWO * x).max(R::ONE)
    } else {
        R::ONE / x
    }
}

/// The bounds [`Scorer::lower`] computed on the way.
#[derive(Clone, Copy)]
pub(crate) struct Lower<R> {
    /// The exact translation term.
    tt: R,
    /// `|q1.q2|`.
    c: R,
    /// `|q1|^2` (1 for unit nodes: not needed then).
    n1: R,
    /// `tt + w_r lb`: a lower bound of the computed distance.
    lower: R,
}

impl<'m, R: Real> Scorer<'m, R> {
    /// The scorer for any nodes.
    #[inline(always)]
    pub(crate) fn new(metric: &'m Metric<R>, query: &Pose<R>) -> Self {
        Self::base(metric, query)
    }
}

impl<'m, R: Real> Scorer<'m, R, true> {
    /// [`Scorer::new`] for nodes whose computed squared rotation norms
    /// all passed [`is_unit`] (the grid checks each node as it is inserted):
    /// the same answers, with the norm terms computed once per query;
    /// `None` for a query whose own norm is too far from 1 (or NaN).
    ///
    /// With `n1c` the computed `|q1|^2` of a node, `1 - d <= n1c <= 1 + d`
    /// (`d = UNIT_SLACK eps`, a power of two: `1 - d` and `1 + d` are
    /// exact). The general bounds use the computed `n1c * qn2` as a lower
    /// bound of `N` and the computed `n1c * qn2 (1 + 32 eps)` as an upper
    /// one; here the computed `(1 - d) qn2 (1 - 4 eps)` is below the first
    /// for every node and the computed `(1 + d) qn2 (1 + 32 eps) (1 + 8
    /// eps)` above the second (the extra factors cover the roundings of both
    /// products, at most `3 eps` each way). The bounds are monotonic in
    /// these numbers, so every bound still holds, only `d` looser.
    ///
    /// The per-node lower bound is folded into two constants. `c k2_unit`:
    /// `k2_unit / 2` is at least `inv (1 + 24 eps) (1 - eps)`, so `c k2_unit
    /// / 2` is at least `c inv (1 + 21 eps)`, above the least value the
    /// general `c (1 + 20 eps) inv` can round to, which its argument covers.
    /// `lb * wr_lo` with `wr_lo <= w_r (1 - 6 eps) (1 + eps)` is at most `w_r
    /// lb (1 - 5 eps)`, below `w_r` times the general rounded `lb (1 - 4
    /// eps)`: the same half-angle bound, so the same `lower <= distance`.
    #[inline(always)]
    pub(crate) fn for_unit_nodes(metric: &'m Metric<R>, query: &Pose<R>) -> Option<Self> {
        let mut s = Self::base(metric, query);
        let eps = R::EPSILON;
        let d = eps * R::from_f64(UNIT_SLACK);
        let lo = (R::ONE - d) * s.qn2 * (R::ONE - eps * R::from_f64(4.0));
        let hi = (R::ONE + d)
            * s.qn2
            * (R::ONE + eps * R::from_f64(32.0))
            * (R::ONE + eps * R::from_f64(8.0));
        s.inv_unit = inv_min_one(lo);
        s.n_unit = hi;
        s.k2_unit = R::TWO * (s.inv_unit * (R::ONE + eps * R::from_f64(24.0)));
        (lo > R::ZERO && s.inv_unit.is_finite() && hi.is_finite()).then_some(s)
    }
}

impl<'m, R: Real, const UNIT: bool> Scorer<'m, R, UNIT> {
    /// The per-query numbers both kinds share.
    #[inline(always)]
    fn base(metric: &'m Metric<R>, query: &Pose<R>) -> Self {
        let qn2 = query.rotation.norm_squared() * (R::ONE - R::EPSILON * R::from_f64(12.0));
        Self {
            metric,
            query: *query,
            wt2: {
                // a subnormal square has lost the relative precision the
                // factor below relies on, and an infinite one would call
                // every node far: then no translation shortcut
                let w2 = metric.w_t * metric.w_t * (R::ONE - R::EPSILON * R::from_f64(16.0));
                if w2 >= R::MIN_POSITIVE && w2.is_finite() {
                    w2
                } else {
                    R::ZERO
                }
            },
            qn2,
            sound: metric.w_t >= R::ZERO && metric.w_r >= R::ZERO,
            inv_unit: R::INFINITY,
            n_unit: R::INFINITY,
            k2_unit: R::INFINITY,
            wr_lo: metric.w_r * (R::ONE - R::EPSILON * R::from_f64(6.0)),
        }
    }

    /// [`score`](Self::score) behind a cheap translation-only test with its
    /// own branch: for scans where most nodes are far (the branch is then
    /// predictable). `far2` is [`far_threshold`](Self::far_threshold)`(limit)`,
    /// which the scan keeps up to date as its limit shrinks.
    #[inline(always)]
    pub(crate) fn score_far_first(&self, node: &Pose<R>, limit: R, far2: R) -> Option<R> {
        if self.far(node, far2) {
            return None;
        }
        self.score(node, limit)
    }

    /// The threshold for [`far`](Self::far): `limit^2`, but at least the
    /// smallest normal number (a subnormal square is too coarse for the
    /// relative factor of `w_t^2`; a larger threshold only prunes less).
    #[inline(always)]
    pub(crate) fn far_threshold(limit: R) -> R {
        (limit * limit).max(R::MIN_POSITIVE)
    }

    /// The translation term alone is certainly above the limit whose
    /// [`far_threshold`](Self::far_threshold) is `far2`: `w_t^2 |dt|^2 (1 -
    /// 16 eps) > limit^2` implies `tt > limit` (with `w_t^2` normal, see
    /// [`new`](Self::new); a product that underflows only says "not far").
    #[inline(always)]
    pub(crate) fn far(&self, node: &Pose<R>, far2: R) -> bool {
        let dt = node.translation - self.query.translation;
        self.sound && dt.norm_squared() * self.wt2 > far2
    }

    /// The exact distance, `metric.distance(node, query)` (the same bits
    /// as [`score`](Self::score)'s).
    #[inline(always)]
    pub(crate) fn exact(&self, node: &Pose<R>) -> R {
        self.metric.distance(node, &self.query)
    }

    /// [`score`](Self::score) for a radius query: `Far` when the distance
    /// is certainly above `limit`; with `defer`, `Deferred(lower bound)` when
    /// it is certainly at most `radius` (no `atan2`); else the exact distance.
    ///
    /// The upper bound of the computed half angle `h`: with `c = |q1.q2|`
    /// and `N = |q1|^2 |q2|^2` in `[1/2, 2]`, the angle `phi` between the
    /// quaternions has `cos phi = c / sqrt(N) >= c min(1, 2 - N)` (`1/x >=
    /// 2 - x`), so `cos phi >= C`, with `c` and `N` moved by `64 eps` and
    /// `32 eps` against the rounding of the dot product and the norms; then
    /// `phi <= (pi / (2 sqrt 2)) sqrt(2 (1 - C))` (`sin x / x >= (2 sqrt 2)
    /// / pi` on `[0, pi/4]`), and the computed `h = atan2(|v|, c)` is within
    /// `256 eps` of `phi` (the rounding of `v`, `c` and `atan2` is below
    /// `50 eps` for such norms). Rounding is monotonic, so `tt + w_r * ub <=
    /// radius` implies that the computed distance is too.
    #[inline(always)]
    pub(crate) fn score_in(&self, node: &Pose<R>, limit: R, radius: R, defer: bool) -> Scored<R> {
        let (metric, query) = (self.metric, &self.query);
        if !self.sound {
            return Scored::Exact(metric.distance(node, query));
        }
        let Some(Lower { tt, c, n1, lower }) = self.lower(node, limit) else {
            return Scored::Far;
        };
        if defer {
            let eps = R::EPSILON;
            // `n` is an upper bound of N: qn2 carries a (1 - 12 eps) factor
            let n = if UNIT {
                self.n_unit
            } else {
                n1 * self.qn2 * (R::ONE + eps * R::from_f64(32.0))
            };
            if n >= R::HALF && n <= R::TWO {
                let cos_lo = (c - eps * R::from_f64(64.0))
                    * (R::TWO - n).min(R::ONE)
                    * (R::ONE - eps * R::from_f64(4.0));
                let chord = (R::TWO * (R::ONE - cos_lo)).max(R::ZERO).sqrt()
                    * (R::ONE + eps * R::from_f64(4.0));
                let ub = chord * R::from_f64(1.110_720_8) * (R::ONE + eps * R::from_f64(4.0))
                    + eps * R::from_f64(256.0);
                if tt + metric.w_r * ub <= radius {
                    return Scored::Deferred(lower);
                }
            }
        }
        Scored::Exact(tt + metric.rotation_term(node, query))
    }

    #[inline(always)]
    pub(crate) fn score(&self, node: &Pose<R>, limit: R) -> Option<R> {
        let (metric, query) = (self.metric, &self.query);
        if !self.sound {
            return Some(metric.distance(node, query));
        }
        let l = self.lower(node, limit)?;
        Some(l.tt + metric.rotation_term(node, query))
    }

    /// The lower bound of the distance (the module docs' steps 1 and 2), or
    /// `None` when it is above `limit`. Only for sound weights.
    #[inline(always)]
    fn lower(&self, node: &Pose<R>, limit: R) -> Option<Lower<R>> {
        let metric = self.metric;
        // every bound is computed and one branch decides: the individual tests
        // are data-dependent coin flips, so branching on each costs more in
        // mispredictions than computing all of them
        let dt = node.translation - self.query.translation;
        let n2 = dt.norm_squared();
        let q1 = node.rotation;
        let c = q1.dot(self.query.rotation).abs();
        // `w_r` times the lower bound of the half angle
        let (n1, rot) = if UNIT {
            // the per-query constants of `for_unit_nodes`: `2 (1 - C)` is
            // `2 - c k2` (scaling by 2 is exact)
            let lb = (R::TWO - c * self.k2_unit).max(R::ZERO).sqrt();
            (R::ONE, lb * self.wr_lo)
        } else {
            let n1 = q1.norm_squared();
            // an upper bound of 1 / min(n1 qn2, 1)
            let inv = inv_min_one(n1 * self.qn2);
            let cos_up = c * (R::ONE + R::EPSILON * R::from_f64(20.0)) * inv;
            let lb = (R::TWO * (R::ONE - cos_up)).max(R::ZERO).sqrt()
                * (R::ONE - R::EPSILON * R::from_f64(4.0));
            (n1, metric.w_r * lb)
        };
        // the same operations as `Metric::translation_term`, so the same bits
        let tt = metric.w_t * n2.sqrt();
        let lower = tt + rot;
        // `tt + w_r lb >= tt`, so this also rejects `tt > limit`, a negative
        // limit and NaN
        if !(lower <= limit) {
            return None;
        }
        Some(Lower { tt, c, n1, lower })
    }
}

/// A nearest-neighbour index (the planner's seam; cf. OMPL's
/// `NearestNeighbors`). Statically dispatched.
pub trait NearestIndex<R: Real> {
    /// Forgets every node and prepares for a tree in `bounds` with up to
    /// `capacity` nodes, searched with `metric`. Called by the planner
    /// before the root is inserted; an error leaves the index unusable until
    /// the next successful reset.
    fn reset(
        &mut self,
        bounds: &Bounds<R>,
        metric: &Metric<R>,
        capacity: usize,
    ) -> Result<(), ConfigError>;

    /// Adds node `id` (ids arrive in order 0, 1, 2, ...).
    fn insert(&mut self, id: NodeId, pose: &Pose<R>);

    /// Called after each insert with the tree's nodes (`nodes[id]` is the
    /// pose inserted as `id`): an index may reorganise itself here as the
    /// tree grows. The default does nothing.
    #[inline]
    fn grow(&mut self, nodes: &[Node<R>]) {
        let _ = nodes;
    }

    /// The nearest node to `query` and its distance; `None` only when empty.
    fn nearest(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
    ) -> Option<Neighbour<R>>;

    /// The nodes within `radius` of `query`, the closest `out`'s limit of them.
    fn within<const K: usize>(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
        radius: R,
        out: &mut Neighbours<R, K>,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3::Vec3;
    use crate::rng::Rng;

    /// A cloud of random poses as (unlinked) nodes.
    fn cloud(n: usize, seed: u64) -> Vec<Node<f64>> {
        let (lo, hi) = (Vec3::new(0.0, 0.0, 0.0), Vec3::new(40.0, 40.0, 40.0));
        let mut rng = Rng::new(seed);
        (0..n)
            .map(|_| {
                let translation = rng.point_in_box(lo, hi);
                let rotation = rng.rotation();
                Node::new(
                    Pose {
                        translation,
                        rotation,
                    },
                    0.0,
                )
            })
            .collect()
    }

    /// The scan's translation pre-test with `w_t^2` overflowing (`f32`,
    /// `w_t` 5e30): it called every node after the first far, so the scan
    /// returned the first node, not the nearest (fuzz finding 8). The scan
    /// must give the metric's own minimum (ties: lower id) and radius set.
    #[test]
    fn scan_is_the_metric_minimum_when_the_weight_squared_overflows() {
        let metric = Metric::<f32> {
            w_t: 5e30,
            w_r: 1e-30,
        };
        let mut rng = Rng::new(3);
        let (lo, hi) = (Vec3::new(0.0, 0.0, 0.0), Vec3::new(1e-16, 1e-16, 1e-16));
        let nodes: Vec<Node<f32>> = (0..50)
            .map(|_| {
                let p = Pose {
                    translation: rng.point_in_box(lo, hi),
                    rotation: rng.rotation(),
                };
                Node::new(p, 0.0)
            })
            .collect();
        for t in 0..100 {
            let q = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let best = nodes
                .iter()
                .enumerate()
                .map(|(i, n)| (metric.distance(n.pose(), &q), i))
                .fold(None, |b: Option<(f32, usize)>, (d, i)| match b {
                    Some((bd, _)) if !(d < bd) => b,
                    _ => Some((d, i)),
                });
            let got = crate::nn::Linear.nearest(&nodes, &metric, &q);
            assert_eq!(got.map(|n| (n.distance, n.id as usize)), best, "query {t}");
            let radius = best.map_or(0.0, |b| b.0) * 3.0;
            let mut out: Neighbours<f32, 64> = Neighbours::new(64);
            crate::nn::Linear.within(&nodes, &metric, &q, radius, &mut out);
            out.finish(&nodes, &metric, &q);
            let want = nodes
                .iter()
                .filter(|n| metric.distance(n.pose(), &q) <= radius)
                .count();
            assert_eq!(out.len(), want, "query {t}");
        }
    }

    #[test]
    fn radius_query_defers_inside_and_is_exact_past_the_cap() {
        let nodes = cloud(600, 7);
        let metric = Metric::new(1.0, 10.0);
        let q = Pose {
            translation: Vec3::new(20.0, 20.0, 20.0),
            rotation: Quat::IDENTITY,
        };
        // room for everything in the radius: some entries stay deferred
        let mut roomy: Neighbours<f64, 256> = Neighbours::new(256);
        Linear.within(&nodes, &metric, &q, 20.0, &mut roomy);
        let n = roomy.len();
        let deferred = (0..n).filter(|&i| !roomy.is_exact(i)).count();
        assert!(n > 8 && n < 256, "{n} in the radius");
        assert!(deferred > 0 && deferred < n, "{deferred} of {n} deferred");
        // a cap below that: every kept distance is exact, and they are the nearest
        let mut capped: Neighbours<f64, 256> = Neighbours::new(5);
        Linear.within(&nodes, &metric, &q, 20.0, &mut capped);
        assert_eq!(capped.len(), 5);
        assert!((0..5).all(|i| capped.is_exact(i)));
        roomy.finish(&nodes, &metric, &q);
        let mut kept: Vec<_> = capped.as_slice().to_vec();
        kept.sort_by(|a, b| a.distance.total_cmp(&b.distance).then(a.id.cmp(&b.id)));
        assert_eq!(kept.as_slice(), &roomy.as_slice()[..5]);
    }

    /// The per-query bounds for unit nodes are exact or a proof, as the
    /// general ones: on random pairs, pairs a hair apart (cosine near 1)
    /// and at limits equal to the distance, in both precisions.
    fn unit_scorer_is_exact_or_a_proof<R: Real>() {
        let mut rng = Rng::new(11);
        let metric = Metric::new(R::ONE, R::from_f64(10.0));
        let (lo, hi) = (
            Vec3::new(R::ZERO, R::ZERO, R::ZERO),
            Vec3::new(R::from_f64(30.0), R::from_f64(30.0), R::from_f64(30.0)),
        );
        for i in 0..20_000 {
            let q: Pose<R> = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let rotation = if i % 3 == 0 {
                // a hair away from the query's rotation
                let e = R::from_f64(1e-4) * rng.unit::<R>();
                let r = q.rotation;
                Quat::new(r.w + e, r.x - e, r.y, r.z + e)
                    .try_normalize()
                    .unwrap_or(r)
            } else {
                rng.rotation()
            };
            let node = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation,
            };
            assert!(is_unit(&node.rotation) && is_unit(&q.rotation));
            let fast = Scorer::for_unit_nodes(&metric, &q).expect("a unit query");
            let d = metric.distance(&node, &q);
            for limit in [
                d,
                d * R::from_f64(0.9),
                d * R::from_f64(1.1),
                R::from_f64(15.0),
            ] {
                match fast.score(&node, limit) {
                    Some(x) => assert_eq!(x.to_bits_u64(), d.to_bits_u64()),
                    None => assert!(d > limit, "pruned {d:?} <= {limit:?}"),
                }
                match fast.score_in(&node, limit, limit, true) {
                    Scored::Far => assert!(d > limit),
                    Scored::Deferred(lower) => {
                        assert!(lower <= d && d <= limit, "{lower:?} {d:?} {limit:?}")
                    }
                    Scored::Exact(x) => assert_eq!(x.to_bits_u64(), d.to_bits_u64()),
                }
            }
            // at the exact distance nothing may be pruned
            assert!(fast.score(&node, d).is_some());
        }
    }

    #[test]
    fn unit_scorer_is_exact_or_a_proof_f64() {
        unit_scorer_is_exact_or_a_proof::<f64>();
    }

    #[test]
    fn unit_scorer_is_exact_or_a_proof_f32() {
        unit_scorer_is_exact_or_a_proof::<f32>();
    }

    #[test]
    fn unit_check_takes_normalised_rotations_only() {
        let Some(q) = Quat::new(0.3f64, -0.5, 0.7, 0.1).try_normalize() else {
            panic!("a non-zero quaternion normalises");
        };
        assert!(is_unit(&q));
        assert!(!is_unit(&q.scale(1.001)));
        assert!(!is_unit(&Quat::new(f64::NAN, 0.0, 0.0, 0.0)));
        // a query far from unit norm gets the general scorer
        let m = Metric::new(1.0, 10.0);
        let p = |r| Pose {
            translation: Vec3::new(0.0, 0.0, 0.0),
            rotation: r,
        };
        assert!(Scorer::for_unit_nodes(&m, &p(q)).is_some());
        assert!(Scorer::for_unit_nodes(&m, &p(Quat::new(0.0, 0.0, 0.0, 0.0))).is_none());
    }

    #[test]
    fn finish_ranks_and_remove_keeps_order() {
        let mut l: Neighbours<f64, 8> = Neighbours::new(8);
        for (id, d) in [(4, 3.0), (1, 1.0), (7, 3.0), (2, 0.5)] {
            l.offer(id, d);
        }
        l.finish(&[], &Metric::new(1.0, 1.0), &Pose::IDENTITY);
        let ids: heapless::Vec<NodeId, 8> = l.as_slice().iter().map(|n| n.id).collect();
        assert_eq!(ids.as_slice(), &[2, 1, 4, 7]);
        l.remove(1);
        let ids: heapless::Vec<NodeId, 8> = l.as_slice().iter().map(|n| n.id).collect();
        assert_eq!(ids.as_slice(), &[2, 4, 7]);
        // full: the farthest (by distance, then id) gives way
        let mut f: Neighbours<f64, 3> = Neighbours::new(3);
        for (id, d) in [(4, 3.0), (1, 1.0), (7, 3.0), (2, 0.5), (9, 3.0)] {
            f.offer(id, d);
        }
        assert_eq!(f.worst(), 3.0);
        f.finish(&[], &Metric::new(1.0, 1.0), &Pose::IDENTITY);
        let ids: heapless::Vec<NodeId, 3> = f.as_slice().iter().map(|n| n.id).collect();
        assert_eq!(ids.as_slice(), &[2, 1, 4]);
    }
}
