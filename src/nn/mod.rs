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

mod collector;
pub mod grid;
pub mod linear;
mod neighbours;
mod scorer;

pub(crate) use collector::Collector;
pub use grid::{Grid, GridStorage};
pub use linear::Linear;
pub use neighbours::{Neighbour, Neighbours, Query};
pub use scorer::distance_within;
pub(crate) use scorer::{Scorer, is_unit};

use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::space::Bounds;
use crate::tree::{Node, NodeId};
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

    /// Adds node `id` (ids arrive in order 0, 1, 2, ...: the next id is
    /// always the number of nodes, also after a
    /// [`swap_remove`](Self::swap_remove)).
    fn insert(&mut self, id: NodeId, pose: &Pose<R>);

    /// Called after each insert with the tree's nodes (`nodes[id]` is the
    /// pose inserted as `id`): an index may reorganise itself here as the
    /// tree grows. The default does nothing.
    #[inline]
    fn grow(&mut self, nodes: &[Node<R>]) {
        let _ = nodes;
    }

    /// Node `id` leaves the tree and the last node, `nodes.len() - 1`, takes
    /// its id (the tree's swap-remove: see [`Tree`](crate::Tree)). `nodes`
    /// is the tree as it was before, so both poses are there; the next
    /// insert is id `nodes.len() - 1`. Returns `true` when the index
    /// followed; the default returns `false` and changes nothing, and the
    /// planner then removes no node (no pruning, no reclaiming), so an
    /// index written before removal existed keeps working as it did.
    #[inline]
    fn swap_remove(&mut self, id: NodeId, nodes: &[Node<R>]) -> bool {
        let _ = (id, nodes);
        false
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
    use crate::math::quat::Quat;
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
}
