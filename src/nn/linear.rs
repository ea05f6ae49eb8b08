//! Exact linear scan: production code for small trees and the oracle that
//! the grid index is tested against.
//!
//! Cost: O(n) per query, but the full metric (its `atan2`) is computed only
//! for the nodes that [`distance_within`](super::distance_within) cannot rule out.

use super::{Collector, NearestIndex, Neighbour, Neighbours, Scorer};
use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::space::Bounds;
use crate::tree::{Node, NodeId};

/// The linear-scan index (no storage of its own).
#[derive(Clone, Copy, Debug, Default)]
pub struct Linear;

impl<R: Real> NearestIndex<R> for Linear {
    fn reset(&mut self, _: &Bounds<R>, _: &Metric<R>, _: usize) -> Result<(), ConfigError> {
        Ok(())
    }

    fn insert(&mut self, _: NodeId, _: &Pose<R>) {}

    /// The scan reads the tree's nodes as they are: nothing to follow.
    fn swap_remove(&mut self, _: NodeId, _: &[Node<R>]) -> bool {
        true
    }

    fn nearest(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
    ) -> Option<Neighbour<R>> {
        scan_nearest(nodes, metric, query)
    }

    fn within<const K: usize>(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
        radius: R,
        out: &mut Neighbours<R, K>,
    ) {
        scan_within(nodes, metric, query, radius, out);
    }
}

/// The nearest of `nodes` (ties: lowest id), by scanning them all.
pub(crate) fn scan_nearest<R: Real>(
    nodes: &[Node<R>],
    metric: &Metric<R>,
    query: &Pose<R>,
) -> Option<Neighbour<R>> {
    let scorer = Scorer::new(metric, query);
    let mut best: Option<Neighbour<R>> = None;
    let mut far2 = R::INFINITY;
    for (i, n) in nodes.iter().enumerate() {
        let bound = best.map_or(R::INFINITY, |b| b.distance);
        if let Some(d) = scorer.score_far_first(n.pose(), bound, far2) {
            // ascending ids and a strict test: a tie keeps the lower id
            if d < bound {
                best = Some(Neighbour {
                    id: i as NodeId,
                    distance: d,
                });
                far2 = Scorer::<R>::far_threshold(d);
            }
        }
    }
    best
}

/// The nodes of `nodes` within `radius`, by scanning them all.
pub(crate) fn scan_within<R: Real, const K: usize>(
    nodes: &[Node<R>],
    metric: &Metric<R>,
    query: &Pose<R>,
    radius: R,
    out: &mut Neighbours<R, K>,
) {
    if !(radius >= R::ZERO) {
        return;
    }
    let scorer = Scorer::new(metric, query);
    let limit = radius.min(out.worst());
    let mut c = Collector {
        scorer: &scorer,
        out,
        nodes,
        radius,
        limit,
        far2: Scorer::<R>::far_threshold(limit),
    };
    for (i, n) in nodes.iter().enumerate() {
        if !scorer.far(n.pose(), c.far2) {
            c.node(i as NodeId, n.pose());
        }
    }
}
