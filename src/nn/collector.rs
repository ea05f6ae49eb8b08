//! The radius query's visitor, shared by both indexes: each candidate an
//! index offers is scored ([`Scorer`]) and kept in the [`Neighbours`] list
//! with an exact or a deferred distance, and the limit shrinks once the list
//! is full, so that every index keeps the same nodes with the same
//! distances.

use super::neighbours::Neighbours;
use super::scorer::{Scored, Scorer};
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::tree::{Node, NodeId};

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
