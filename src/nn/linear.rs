//! Exact linear scan: production code for small trees and the oracle that
//! the grid index is tested against.
//!
//! Cost: O(n) metric evaluations per query, but the rotation term (an
//! `atan2`) is skipped whenever the translation term alone already loses.

use super::{NearestIndex, Neighbour, Neighbours};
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

    fn nearest(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
    ) -> Option<Neighbour<R>> {
        let mut best: Option<Neighbour<R>> = None;
        for (i, n) in nodes.iter().enumerate() {
            let bound = best.map_or(R::INFINITY, |b| b.distance);
            let tt = metric.translation_term(n.pose(), query);
            if tt > bound {
                continue;
            }
            let d = tt + metric.rotation_term(n.pose(), query);
            if d < bound {
                best = Some(Neighbour {
                    id: i as NodeId,
                    distance: d,
                });
            }
        }
        best
    }

    fn within<const K: usize>(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
        radius: R,
        out: &mut Neighbours<R, K>,
    ) {
        for (i, n) in nodes.iter().enumerate() {
            let tt = metric.translation_term(n.pose(), query);
            if tt > radius || tt > out.worst() {
                continue;
            }
            let d = tt + metric.rotation_term(n.pose(), query);
            if d <= radius {
                out.offer(i as NodeId, d);
            }
        }
    }
}
