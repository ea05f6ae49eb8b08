//! The bounded neighbour list a radius query fills, and the protocol that
//! keeps its distances honest: entries may hold a lower bound instead of the
//! exact distance (deferred), and only this module turns a bound into the
//! exact distance, computed from the query the list was filled for
//! ([`Query`]). The planner asks for candidates in order of the cost they
//! would give ([`Neighbours::cheapest_first`]) and for the neighbours a node
//! would make cheaper ([`Neighbours::keep_improving`]); both hand back exact
//! distances and pay the exact `atan2` only for the entries that come up.

use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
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
    pub(crate) cap: usize,
    /// `cap` entries, every distance exact, in max-heap order.
    heap: bool,
    /// [`cheapest_first`](Self::cheapest_first)'s scratch.
    order: heapless::Vec<Via<R>, K>,
}

/// The query a list was filled for: the tree's nodes, the metric and the
/// query pose. Exact distances are `metric.distance(node pose, query)`,
/// node first, as the indexes compute them.
#[derive(Clone, Copy, Debug)]
pub struct Query<'q, R> {
    /// The tree's nodes (`nodes[id]` is node `id`).
    pub nodes: &'q [Node<R>],
    /// The metric.
    pub metric: &'q Metric<R>,
    /// The query pose.
    pub pose: &'q Pose<R>,
}

impl<R: Real> Query<'_, R> {
    /// The exact distance of node `id` (`None` past the nodes).
    #[inline]
    fn exact(&self, id: NodeId) -> Option<R> {
        self.nodes
            .get(id as usize)
            .map(|n| self.metric.distance(n.pose(), self.pose))
    }
}

/// A candidate for [`Neighbours::cheapest_first`]: the node, its entry in
/// the list and the cost through it (a lower bound while its distance is
/// deferred).
#[derive(Clone, Copy, Debug)]
struct Via<R> {
    id: NodeId,
    slot: u32,
    cost: R,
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
/// The zone order's `heap_sort` (src/world/zones.rs) has its own sift: one
/// generic sift for both was measured slower on the flight targets
/// (docs/performance-journal.md, item 16).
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
            order: heapless::Vec::new(),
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

    /// Records the exact distance of entry `i` (nothing past the end), which
    /// must be `metric.distance(node, query)`.
    #[inline]
    fn set_exact(&mut self, i: usize, distance: R) {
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
    fn push_unsorted(&mut self, id: NodeId, distance: R) -> bool {
        let ok = self.items.push(Neighbour { id, distance }).is_ok();
        if ok {
            let _ = self.exact.push(true);
            self.heap = false;
        }
        ok
    }

    /// Replaces the farthest entry (by (distance, id); every entry must be
    /// exact) with an exact one: for a list full to its capacity `K`.
    fn replace_farthest(&mut self, id: NodeId, distance: R) {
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

    /// Makes node `id` an entry, with its exact distance, unless it is one
    /// already: even past the limit or the radius (the planner's nearest
    /// node is always a parent candidate). When the list is full to its
    /// capacity `K`, `id` takes the farthest entry's place (every distance
    /// is made exact first, so "farthest" is exact). Nothing for an `id`
    /// past the query's nodes.
    pub fn include(&mut self, query: &Query<'_, R>, id: NodeId) {
        if self.items.iter().any(|x| x.id == id) {
            return;
        }
        let Some(d) = query.exact(id) else {
            return;
        };
        if !self.push_unsorted(id, d) {
            self.resolve(|i| query.exact(i));
            self.replace_farthest(id, d);
        }
    }

    /// The entries in order of the cost they would give the query pose,
    /// `cost(id) + distance` (ties: lower id), each with that cost computed
    /// from its **exact** distance. Exact distances are computed only for the
    /// candidates that come up: a deferred entry is ordered by its lower
    /// bound, and when it comes up first its exact distance is recorded in
    /// the list and the choice made again, so the order is the one exact
    /// distances give. Stopping early leaves the rest deferred.
    ///
    /// Each step picks the next smallest (`O(len)`): the caller usually
    /// stops at the first or second candidate, so this beats a full sort.
    /// At most `2 len + 1` rounds in all, each resolving a distance or
    /// handing out a candidate.
    pub fn cheapest_first<'s, C: Fn(NodeId) -> R>(
        &'s mut self,
        query: Query<'s, R>,
        cost: C,
    ) -> CheapestFirst<'s, R, K, C> {
        self.order.clear();
        for (slot, c) in self.items.iter().enumerate() {
            let _ = self.order.push(Via {
                id: c.id,
                slot: slot as u32,
                cost: cost(c.id) + c.distance,
            });
        }
        let rounds = 2 * self.order.len() + 1;
        CheapestFirst {
            list: self,
            query,
            cost,
            next: 0,
            rounds,
        }
    }

    /// Keeps only the entries other than `exclude` that the query pose,
    /// reached at cost `base`, would make cheaper (`base + d < cost(id)`),
    /// with exact distances, nearest first by (distance, id). A deferred
    /// entry pays for its exact distance only when its lower bound does not
    /// already rule it out.
    pub fn keep_improving(
        &mut self,
        query: &Query<'_, R>,
        exclude: NodeId,
        base: R,
        cost: impl Fn(NodeId) -> R,
    ) {
        for i in 0..self.items.len() {
            let (Some(&c), exact) = (self.items.get(i), self.is_exact(i)) else {
                break;
            };
            if c.id == exclude || exact || !(base + c.distance < cost(c.id)) {
                continue;
            }
            if let Some(d) = query.exact(c.id) {
                self.set_exact(i, d);
            }
        }
        self.retain(|c, exact| exact && c.id != exclude && base + c.distance < cost(c.id));
        self.sort_by_distance();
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

/// The iterator of [`Neighbours::cheapest_first`]: `(id, cost)` pairs.
pub struct CheapestFirst<'s, R, const K: usize, C> {
    list: &'s mut Neighbours<R, K>,
    query: Query<'s, R>,
    cost: C,
    /// Candidates before `next` were handed out.
    next: usize,
    /// Rounds left (each resolves a distance or hands out a candidate).
    rounds: usize,
}

impl<R: Real, const K: usize, C: Fn(NodeId) -> R> Iterator for CheapestFirst<'_, R, K, C> {
    type Item = (NodeId, R);

    fn next(&mut self) -> Option<(NodeId, R)> {
        while self.rounds > 0 {
            self.rounds -= 1;
            let i = self.next;
            let order = &mut self.list.order;
            let &first = order.get(i)?;
            // the best so far in registers, not re-read through `m`: the
            // scan is then a chain of selects, not of loads
            let (mut m, mut best) = (i, first);
            for (j, a) in order.iter().enumerate().skip(i + 1) {
                if a.cost < best.cost || (a.cost == best.cost && a.id < best.id) {
                    m = j;
                    best = *a;
                }
            }
            // swap without an index that could panic: `m >= i` by construction
            if let Some([first, .., last]) = order.get_mut(i..=m) {
                core::mem::swap(first, last);
            }
            if !self.list.is_exact(best.slot as usize) {
                let d = self.query.exact(best.id)?;
                self.list.set_exact(best.slot as usize, d);
                if let Some(v) = self.list.order.get_mut(i) {
                    v.cost = (self.cost)(best.id) + d;
                }
                continue;
            }
            self.next = i + 1;
            return Some((best.id, best.cost));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
