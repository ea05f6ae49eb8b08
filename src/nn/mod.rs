//! Nearest-neighbour indexes over the tree's poses, in the metric.
//!
//! Two exact implementations share one contract, so either can serve the
//! planner and the same seed gives the same path with both:
//! - [`nearest`](NearestIndex::nearest): the node with the smallest metric
//!   distance to the query; ties go to the lowest node id;
//! - [`within`](NearestIndex::within): the nodes at distance `<= radius`,
//!   keeping the `cap` closest when there are more (ordered by distance, then
//!   id), written to a [`Neighbours`] buffer.
//!
//! Distances are `metric.distance(node pose, query)`, node first.
//! An index sees node ids and poses, never tree links.
//!
//! # Why both indexes give the same bits
//! Every candidate goes through one function, [`distance_within`]: it either
//! returns exactly `metric.distance(node, query)` or proves, with bounds that
//! are safe under rounding, that this distance exceeds a limit the caller
//! would reject anyway. The indexes differ only in which nodes they offer to
//! it and in which order, and both answers (the `(distance, id)` minimum, the
//! `cap` smallest within the radius) do not depend on that order.

pub mod grid;
pub mod linear;

pub use grid::{Grid, GridStorage};
pub use linear::Linear;

use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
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

/// A bounded, sorted neighbour list (capacity `K`, at most `cap` used).
#[derive(Clone, Debug)]
pub struct Neighbours<R, const K: usize> {
    items: heapless::Vec<Neighbour<R>, K>,
    cap: usize,
}

impl<R: Real, const K: usize> Neighbours<R, K> {
    /// An empty list keeping at most `min(cap, K)` entries.
    pub fn new(cap: usize) -> Self {
        Self {
            items: heapless::Vec::new(),
            cap: if cap < K { cap } else { K },
        }
    }

    /// Empties the list and sets its limit.
    pub fn reset(&mut self, cap: usize) {
        self.items.clear();
        self.cap = if cap < K { cap } else { K };
    }

    /// The entries, nearest first (ties: lower id first).
    pub fn as_slice(&self) -> &[Neighbour<R>] {
        &self.items
    }

    /// The entries, mutable (the planner re-sorts them by cost).
    pub fn as_mut_slice(&mut self) -> &mut [Neighbour<R>] {
        &mut self.items
    }

    /// The distance a candidate must beat to enter: infinite while not full.
    #[inline]
    pub fn worst(&self) -> R {
        if self.items.len() < self.cap {
            R::INFINITY
        } else {
            self.items.last().map_or(R::INFINITY, |n| n.distance)
        }
    }

    /// Offers a candidate; kept when among the `cap` best by (distance, id).
    #[inline]
    pub fn offer(&mut self, id: NodeId, distance: R) {
        if self.cap == 0 {
            return;
        }
        // `a` goes before `b` in (distance, id) order
        let before = |a: &Neighbour<R>, b: &Neighbour<R>| {
            a.distance < b.distance || (a.distance == b.distance && a.id < b.id)
        };
        let new = Neighbour { id, distance };
        if self.items.len() >= self.cap {
            match self.items.last_mut() {
                Some(last) if before(&new, last) => *last = new,
                _ => return,
            }
        } else if self.items.push(new).is_err() {
            return;
        }
        // insertion from the back: predictable, and no memmove call
        let v = self.items.as_mut_slice();
        let mut j = v.len().saturating_sub(1);
        while j > 0 {
            match v.get_mut(j - 1..=j) {
                Some([a, b]) if before(b, a) => core::mem::swap(a, b),
                _ => break,
            }
            j -= 1;
        }
    }

    /// Adds an entry at the end, ignoring order and the limit (capacity `K`
    /// still holds; `false` when full).
    pub fn push_unsorted(&mut self, id: NodeId, distance: R) -> bool {
        self.items.push(Neighbour { id, distance }).is_ok()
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
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scorer<'m, R> {
    metric: &'m Metric<R>,
    query: Pose<R>,
    /// `w_t^2 (1 - 16 eps)`.
    wt2: R,
    /// `|q2|^2 (1 - 12 eps)`: with the node's squared norm, a lower bound of
    /// the product of the squared norms.
    qn2: R,
    /// Both weights are non-negative: the shortcuts are sound.
    sound: bool,
}

impl<'m, R: Real> Scorer<'m, R> {
    #[inline(always)]
    pub(crate) fn new(metric: &'m Metric<R>, query: &Pose<R>) -> Self {
        Self {
            metric,
            query: *query,
            wt2: metric.w_t * metric.w_t * (R::ONE - R::EPSILON * R::from_f64(16.0)),
            qn2: query.rotation.norm_squared() * (R::ONE - R::EPSILON * R::from_f64(12.0)),
            sound: metric.w_t >= R::ZERO && metric.w_r >= R::ZERO,
        }
    }

    /// [`score`](Self::score) behind a cheap translation-only test with its
    /// own branch: for scans where most nodes are far (the branch is then
    /// predictable). `w_t^2 |dt|^2 (1 - 16 eps) > limit^2` implies `tt > limit`.
    #[inline(always)]
    pub(crate) fn score_far_first(&self, node: &Pose<R>, limit: R) -> Option<R> {
        let dt = node.translation - self.query.translation;
        if self.sound && dt.norm_squared() * self.wt2 > limit * limit {
            return None;
        }
        self.score(node, limit)
    }

    #[inline(always)]
    pub(crate) fn score(&self, node: &Pose<R>, limit: R) -> Option<R> {
        let (metric, query) = (self.metric, &self.query);
        if !self.sound {
            return Some(metric.distance(node, query));
        }
        // every bound is computed and one branch decides: the individual tests
        // are data-dependent coin flips, so branching on each costs more in
        // mispredictions than computing all of them
        let dt = node.translation - query.translation;
        // the same operations as `Metric::translation_term`, so the same bits
        let tt = metric.w_t * dt.norm_squared().sqrt();
        let q1 = node.rotation;
        let c = q1.dot(self.query.rotation).abs();
        let n12 = q1.norm_squared() * self.qn2;
        // an upper bound of 1 / min(n12, 1): 3 - 2x >= 1/x on [1/2, 1]
        let inv = if n12 >= R::HALF {
            (R::from_f64(3.0) - R::TWO * n12).max(R::ONE)
        } else {
            R::ONE / n12
        };
        let cos_up = c * (R::ONE + R::EPSILON * R::from_f64(20.0)) * inv;
        let lb = (R::TWO * (R::ONE - cos_up)).max(R::ZERO).sqrt()
            * (R::ONE - R::EPSILON * R::from_f64(4.0));
        // `tt + w_r lb >= tt`, so this also rejects `tt > limit`, a negative
        // limit and NaN
        if !(tt + metric.w_r * lb <= limit) {
            return None;
        }
        Some(tt + metric.rotation_term(node, query))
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
