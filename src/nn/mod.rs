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

pub mod linear;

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
