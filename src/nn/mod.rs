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
        let before =
            |n: &Neighbour<R>| n.distance < distance || (n.distance == distance && n.id < id);
        let pos = self
            .items
            .iter()
            .position(|n| !before(n))
            .unwrap_or(self.items.len());
        if pos >= self.cap {
            return;
        }
        if self.items.len() >= self.cap {
            self.items.pop();
        }
        // cannot fail: one slot was freed or len < cap <= K
        let _ = self.items.insert(pos, Neighbour { id, distance });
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
/// 1. translation only: `w_t^2 |dt|^2 (1 - 16 eps) > limit^2` (no square root);
/// 2. the exact translation term `tt > limit`;
/// 3. a lower bound of the half angle: with `s = |vec(q1* q2)|`, `c = |q1.q2|`,
///    `x = s / max(s^2 + c^2, 1) <= sin(angle)` and
///    `angle >= asin(x) >= x + x^3/6 + 3x^5/40`; the bound is shrunk by `16 eps`
///    to cover the rounding of `s`, of libm's `atan2` (< 1 ulp) and of the
///    products, so `tt + w_r * bound > limit` implies that the computed
///    distance is above `limit` too (rounding is monotonic).
///
/// Non-unit quaternions only weaken the bound (the `max(.., 1)`); a negative
/// or NaN weight disables every shortcut.
#[inline]
pub fn distance_within<R: Real>(
    metric: &Metric<R>,
    node: &Pose<R>,
    query: &Pose<R>,
    limit: R,
) -> Option<R> {
    let (wt, wr) = (metric.w_t, metric.w_r);
    if !(wt >= R::ZERO && wr >= R::ZERO) {
        return Some(metric.distance(node, query));
    }
    let slack = R::ONE - R::EPSILON * R::from_f64(16.0);
    if limit < R::ZERO {
        return None;
    }
    let dt = node.translation - query.translation;
    if dt.norm_squared() * (wt * wt) * slack > limit * limit {
        return None;
    }
    let tt = metric.translation_term(node, query);
    if tt > limit {
        return None;
    }
    if wr > R::ZERO {
        let (q1, q2) = (node.rotation, query.rotation);
        let (v1, v2) = (q1.vector(), q2.vector());
        let v = v2.scale(q1.w) - v1.scale(q2.w) - v1.cross(v2);
        let s2 = v.norm_squared();
        let c = q1.dot(q2).abs();
        let n2 = s2 + c * c;
        let s = s2.sqrt();
        let x = if n2 > R::ONE { s / n2 } else { s };
        let x = x * slack;
        let x2 = x * x;
        let asin_lb = x * (R::ONE + x2 * (R::from_f64(1.0 / 6.0) + x2 * R::from_f64(3.0 / 40.0)));
        if tt + wr * (asin_lb * slack) > limit {
            return None;
        }
    }
    Some(tt + metric.rotation_term(node, query))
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
