//! The node arena: a fixed-capacity tree with index links.
//!
//! Each node holds its pose, its cost from the root, and three links:
//! parent, first child and next sibling, packed as 21-bit ids into one
//! `u64` (so a node is 40 bytes in `f32`; capacity at most [`MAX_NODES`]).
//! The child lists make cost
//! propagation a walk over the subtree, done **without recursion and without
//! a stack**: down through first children, across through siblings, up
//! through parents. The arena is caller memory (`&mut [Node]`); a full arena
//! is reported by [`Tree::push`] returning `Err(Full)`, never a panic.
//!
//! # Removal keeps the arena dense
//! The live nodes are always the slots `0..len`, so [`Tree::nodes`] (and the
//! planner's node export, the indices' scans, the plots) never see a dead
//! slot. Only a leaf other than the root is removed
//! (`Tree::remove_leaf`): the last node moves into its slot (swap-remove)
//! and takes its id, so its parent's child list, its children's parent
//! links and every id the caller keeps must be relabelled from `len - 1` to
//! the freed id; nothing else moves. A subtree goes leaf by leaf: the
//! ancestors of a kept node are never leaves, so removing only leaves
//! never cuts a kept node off the root.
//!
//! Complexity: `push` O(1); `reparent` O(siblings of the old parent);
//! `remove_leaf` O(siblings of both parents + children of the moved node);
//! `propagate` O(subtree); `path` O(depth).

use crate::math::dual_quat::Pose;
use crate::math::real::Real;

/// The id of a node: its index in the arena. The root is 0.
pub type NodeId = u32;

/// The "no node" link.
pub const NONE: NodeId = u32::MAX;

/// Bits of one packed link.
const LINK_BITS: u32 = 21;
/// The packed "no node".
const LINK_NONE: u64 = (1 << LINK_BITS) - 1;

/// The largest node capacity: ids must fit a 21-bit link next to the
/// "no node" value (2,097,151 nodes, 84 MB of `f32` nodes).
pub const MAX_NODES: usize = LINK_NONE as usize;

/// One tree node.
///
/// # Storage
/// `#[repr(C)]`: pose (7 scalars), cost, then one `u64` holding `parent`
/// (bits 0..21), `first_child` (21..42) and `next_sibling` (42..63), each
/// `2^21 - 1` for "none": 40 bytes in `f32`, 72 in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Node<R> {
    pose: Pose<R>,
    cost: R,
    links: u64,
}

/// Packs an id (`NONE` or below [`MAX_NODES`]) into a link field.
#[inline]
const fn pack(id: NodeId) -> u64 {
    if id as u64 >= LINK_NONE {
        LINK_NONE
    } else {
        id as u64
    }
}

#[inline]
const fn unpack(l: u64) -> NodeId {
    let v = l & LINK_NONE;
    if v == LINK_NONE { NONE } else { v as NodeId }
}

const ALL_NONE: u64 = LINK_NONE | (LINK_NONE << LINK_BITS) | (LINK_NONE << (2 * LINK_BITS));

impl<R: Real> Node<R> {
    /// An unused slot (for initialising storage).
    pub const EMPTY: Self = Self {
        pose: Pose::IDENTITY,
        cost: R::ZERO,
        links: ALL_NONE,
    };

    /// A node at `pose` with cost `cost` and no links (the root of nothing):
    /// for testing a [`NearestIndex`](crate::NearestIndex) on hand-made
    /// clouds and for tools; the planner's tree makes its own nodes.
    pub const fn new(pose: Pose<R>, cost: R) -> Self {
        Self {
            pose,
            cost,
            links: ALL_NONE,
        }
    }

    #[inline]
    fn linked(
        pose: Pose<R>,
        cost: R,
        parent: NodeId,
        first_child: NodeId,
        next_sibling: NodeId,
    ) -> Self {
        Self {
            pose,
            cost,
            links: pack(parent)
                | (pack(first_child) << LINK_BITS)
                | (pack(next_sibling) << (2 * LINK_BITS)),
        }
    }

    #[inline]
    fn par(&self) -> NodeId {
        unpack(self.links)
    }

    #[inline]
    fn first(&self) -> NodeId {
        unpack(self.links >> LINK_BITS)
    }

    #[inline]
    fn next(&self) -> NodeId {
        unpack(self.links >> (2 * LINK_BITS))
    }

    #[inline]
    fn set(&mut self, shift: u32, id: NodeId) {
        self.links = (self.links & !(LINK_NONE << shift)) | (pack(id) << shift);
    }

    #[inline]
    fn set_par(&mut self, id: NodeId) {
        self.set(0, id);
    }

    #[inline]
    fn set_first(&mut self, id: NodeId) {
        self.set(LINK_BITS, id);
    }

    #[inline]
    fn set_next(&mut self, id: NodeId) {
        self.set(2 * LINK_BITS, id);
    }

    /// The node's pose.
    #[inline]
    pub fn pose(&self) -> &Pose<R> {
        &self.pose
    }

    /// Cost from the root: the sum of the metric over the edges to it.
    #[inline]
    pub fn cost(&self) -> R {
        self.cost
    }

    /// The parent's id, `None` for the root.
    #[inline]
    pub fn parent(&self) -> Option<NodeId> {
        let p = self.par();
        if p == NONE { None } else { Some(p) }
    }
}

impl<R: Real> Default for Node<R> {
    fn default() -> Self {
        Self::EMPTY
    }
}

/// Node storage with its capacity fixed at compile time, for a `static` or a
/// stack planner: `Arena::<f32, 4096>::new()`.
#[derive(Clone, Debug)]
pub struct Arena<R, const N: usize> {
    nodes: [Node<R>; N],
}

impl<R: Real, const N: usize> Arena<R, N> {
    /// Empty storage for `N` nodes (`N = 0` or above [`MAX_NODES`] is
    /// refused at compile time).
    pub const fn new() -> Self {
        const { assert!(N > 0 && N <= MAX_NODES, "capacity must be in 1..=MAX_NODES") };
        Self {
            nodes: [Node::EMPTY; N],
        }
    }

    /// The slots, to hand to [`Planner::new`](crate::Planner::new).
    pub fn as_mut_slice(&mut self) -> &mut [Node<R>] {
        &mut self.nodes
    }
}

impl<R: Real, const N: usize> Default for Arena<R, N> {
    fn default() -> Self {
        Self::new()
    }
}

/// A node capacity was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Full;

/// The tree over caller-provided node slots.
#[derive(Debug)]
pub struct Tree<'a, R> {
    nodes: &'a mut [Node<R>],
    len: u32,
    /// What [`Tree::get`] returns if the tree had no node at all (it always
    /// has the root): a total fallback instead of a panicking `nodes[0]`.
    sentinel: Node<R>,
}

impl<'a, R: Real> Tree<'a, R> {
    /// A tree holding only the root. `nodes` must have between 1 and
    /// `u32::MAX - 1` slots (checked by the planner).
    pub(crate) fn with_root(nodes: &'a mut [Node<R>], root: Pose<R>) -> Option<Self> {
        let slot = nodes.first_mut()?;
        *slot = Node {
            pose: root,
            cost: R::ZERO,
            ..Node::EMPTY
        };
        Some(Self {
            nodes,
            len: 1,
            sentinel: Node::EMPTY,
        })
    }

    /// Drops every node but the root.
    pub(crate) fn truncate_to_root(&mut self) {
        self.len = 1;
        if let Some(r) = self.nodes.first_mut() {
            r.set_first(NONE);
        }
    }

    /// Number of nodes.
    #[inline]
    pub fn len(&self) -> u32 {
        self.len
    }

    /// Never true: the root always exists.
    #[inline]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Slot count.
    #[inline]
    pub fn capacity(&self) -> usize {
        self.nodes.len()
    }

    /// The live nodes.
    #[inline]
    pub fn nodes(&self) -> &[Node<R>] {
        self.nodes.get(..self.len as usize).unwrap_or(&[])
    }

    /// The node `id` (an id from this tree; out of range gives the root).
    #[inline]
    pub fn get(&self, id: NodeId) -> &Node<R> {
        let n = self.nodes();
        match n.get(id as usize).or(n.first()) {
            Some(x) => x,
            // not reached: the root always exists
            None => &self.sentinel,
        }
    }

    #[inline]
    fn get_mut(&mut self, id: NodeId) -> Option<&mut Node<R>> {
        let len = self.len as usize;
        self.nodes.get_mut(..len)?.get_mut(id as usize)
    }

    /// Appends a child of `parent`; `Err(Full)` when no slot is left.
    pub fn push(&mut self, pose: Pose<R>, cost: R, parent: NodeId) -> Result<NodeId, Full> {
        let id = self.len;
        if id as usize >= self.nodes.len() || id as usize >= MAX_NODES || parent >= id {
            return Err(Full);
        }
        let sibling = self.nodes.get(parent as usize).map_or(NONE, |p| p.first());
        let slot = self.nodes.get_mut(id as usize).ok_or(Full)?;
        *slot = Node::linked(pose, cost, parent, NONE, sibling);
        if let Some(p) = self.nodes.get_mut(parent as usize) {
            p.set_first(id);
        }
        self.len += 1;
        Ok(id)
    }

    /// Moves `child` under `new_parent` with cost `cost`. The caller
    /// guarantees that `new_parent` is not in `child`'s subtree (RRT*'s strict
    /// cost decrease does: see the planner).
    pub(crate) fn reparent(&mut self, child: NodeId, new_parent: NodeId, cost: R) {
        let old = self.get(child).par();
        if old == NONE || child == 0 {
            return;
        }
        // unlink from the old parent's child list
        let next = self.get(child).next();
        self.replace_child(old, child, next);
        let head = self.get(new_parent).first();
        if let Some(x) = self.get_mut(child) {
            x.set_par(new_parent);
            x.set_next(head);
            x.cost = cost;
        }
        if let Some(p) = self.get_mut(new_parent) {
            p.set_first(child);
        }
    }

    /// In `parent`'s child list, puts `with` where `child` was (`with` is
    /// `child`'s next sibling to unlink it, or a new id to relabel it).
    /// O(siblings).
    fn replace_child(&mut self, parent: NodeId, child: NodeId, with: NodeId) {
        if self.get(parent).first() == child {
            if let Some(p) = self.get_mut(parent) {
                p.set_first(with);
            }
            return;
        }
        let mut c = self.get(parent).first();
        let mut guard = self.len;
        while c != NONE && guard > 0 {
            let n = self.get(c).next();
            if n == child {
                if let Some(x) = self.get_mut(c) {
                    x.set_next(with);
                }
                return;
            }
            c = n;
            guard -= 1;
        }
    }

    /// `true` when `id` is a live node without children.
    #[inline]
    pub(crate) fn is_leaf(&self, id: NodeId) -> bool {
        id < self.len && self.get(id).first() == NONE
    }

    /// A leaf of `id`'s subtree (`id` itself when it is one), down the
    /// first-child links: O(depth).
    pub(crate) fn leaf_below(&self, id: NodeId) -> NodeId {
        let mut c = id.min(self.len.saturating_sub(1));
        let mut guard = self.len;
        while guard > 0 {
            let f = self.get(c).first();
            if f == NONE {
                break;
            }
            c = f;
            guard -= 1;
        }
        c
    }

    /// Removes the leaf `id` (not the root): the last node moves into its
    /// slot and takes its id (module docs, "Removal keeps the arena dense").
    /// Returns the id the moved node had (`len - 1` before the call; `id`
    /// itself when it was the last), or `None`, with nothing changed, when
    /// `id` is the root, not live, or has children.
    pub(crate) fn remove_leaf(&mut self, id: NodeId) -> Option<NodeId> {
        if id == 0 || !self.is_leaf(id) {
            return None;
        }
        let parent = self.get(id).par();
        let next = self.get(id).next();
        self.replace_child(parent, id, next);
        let last = self.len - 1;
        if id != last {
            let moved = *self.get(last);
            // `moved` is not `id` (a leaf has no children, `last != id`), and
            // its parent's list no longer holds `id`
            self.replace_child(moved.par(), last, id);
            let mut c = moved.first();
            let mut guard = self.len;
            while c != NONE && guard > 0 {
                let Some(n) = self.get_mut(c) else { break };
                n.set_par(id);
                c = n.next();
                guard -= 1;
            }
            if let Some(slot) = self.get_mut(id) {
                *slot = moved;
            }
        }
        self.len = last;
        Some(last)
    }

    /// Recomputes the cost of every node below `top` as its parent's cost plus
    /// `edge_cost(parent pose, pose)`, and calls `visit` on each, in
    /// pre-order. Iterative: O(subtree), no stack.
    pub(crate) fn propagate(
        &mut self,
        top: NodeId,
        mut edge_cost: impl FnMut(&Pose<R>, &Pose<R>) -> R,
        mut visit: impl FnMut(NodeId, &Node<R>),
    ) {
        let mut cur = self.get(top).first();
        let mut budget = self.len; // a tree has fewer edges than nodes
        while cur != NONE && budget > 0 {
            budget -= 1;
            let parent = self.get(cur).par();
            let pc = self.get(parent).cost;
            let c = pc + edge_cost(&self.get(parent).pose, &self.get(cur).pose);
            if let Some(n) = self.get_mut(cur) {
                n.cost = c;
            }
            visit(cur, self.get(cur));
            // next in pre-order, not leaving the subtree of `top`
            let fc = self.get(cur).first();
            if fc != NONE {
                cur = fc;
                continue;
            }
            loop {
                if cur == top {
                    cur = NONE;
                    break;
                }
                let ns = self.get(cur).next();
                if ns != NONE {
                    cur = ns;
                    break;
                }
                cur = self.get(cur).par();
                if cur == NONE || cur == top {
                    cur = NONE;
                    break;
                }
            }
        }
    }

    /// Number of nodes from the root to `id`, both included.
    pub fn depth(&self, id: NodeId) -> usize {
        let mut n = 0;
        let mut c = id;
        while c != NONE && n <= self.len as usize {
            n += 1;
            c = self.get(c).par();
        }
        n
    }

    /// Writes the poses from the root to `id` into `out[..depth]`; the caller
    /// checked `out.len() >= depth(id)`.
    pub(crate) fn write_path(&self, id: NodeId, out: &mut [Pose<R>]) -> usize {
        let d = self.depth(id);
        let mut c = id;
        let mut i = d;
        while c != NONE && i > 0 {
            i -= 1;
            if let Some(slot) = out.get_mut(i) {
                *slot = self.get(c).pose;
            }
            c = self.get(c).par();
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64) -> Pose<f64> {
        let mut q = Pose::IDENTITY;
        q.translation.x = x;
        q
    }

    #[test]
    fn push_until_full() {
        let mut a = Arena::<f64, 3>::new();
        let mut t = Tree::with_root(a.as_mut_slice(), p(0.0)).unwrap_or_else(|| unreachable!());
        assert_eq!(t.push(p(1.0), 1.0, 0), Ok(1));
        assert_eq!(t.push(p(2.0), 2.0, 1), Ok(2));
        assert_eq!(t.push(p(3.0), 3.0, 2), Err(Full));
        assert_eq!(t.len(), 3);
    }

    #[test]
    fn packed_links_round_trip_and_node_size() {
        assert_eq!(core::mem::size_of::<Node<f32>>(), 40);
        assert_eq!(core::mem::size_of::<Node<f64>>(), 72);
        let top = (MAX_NODES - 1) as NodeId;
        for (a, b, c) in [
            (0, 1, 2),
            (top, NONE, top - 1),
            (NONE, NONE, NONE),
            (5, top, NONE),
        ] {
            let mut n = Node::<f32>::linked(Pose::IDENTITY, 1.0, a, b, c);
            assert_eq!((n.par(), n.first(), n.next()), (a, b, c));
            n.set_first(7);
            assert_eq!((n.par(), n.first(), n.next()), (a, 7, c));
            n.set_par(NONE);
            n.set_next(3);
            assert_eq!((n.par(), n.first(), n.next()), (NONE, 7, 3));
            assert_eq!(n.parent(), None);
        }
    }

    /// Every live node's links agree: the parent lists the node among its
    /// children, the child lists hold exactly the nodes naming that parent,
    /// and every node reaches the root. Returns the set of poses (by x).
    fn check_links(t: &Tree<'_, f64>) -> Vec<f64> {
        let n = t.len();
        for id in 0..n {
            let node = t.get(id);
            let mut kids = 0usize;
            let mut c = node.first();
            while c != NONE {
                assert!(c < n, "child {c} of {id} dead");
                assert_eq!(t.get(c).par(), id, "child {c} of {id}");
                kids += 1;
                c = t.get(c).next();
                assert!(kids <= n as usize);
            }
            let naming = (0..n).filter(|&c| t.get(c).par() == id).count();
            assert_eq!(kids, naming, "children of {id}");
            assert!(t.depth(id) <= n as usize, "{id} off the root");
            assert_eq!(t.get(id).parent().is_none(), id == 0);
        }
        let mut xs: Vec<f64> = t.nodes().iter().map(|n| n.pose().translation.x).collect();
        xs.sort_by(f64::total_cmp);
        xs
    }

    /// Random trees, leaves removed in random order (and refused for inner
    /// nodes and the root), slots refilled: the links stay a tree over
    /// exactly the poses kept, and the moved node keeps its pose, cost,
    /// parent and children under its new id.
    #[test]
    fn remove_leaf_relabels_the_last_node_and_keeps_a_tree() {
        let mut rng = crate::rng::Rng::new(4);
        for case in 0..40 {
            let mut a = Arena::<f64, 64>::new();
            let mut t = Tree::with_root(a.as_mut_slice(), p(0.0)).unwrap_or_else(|| unreachable!());
            let mut kept: Vec<f64> = vec![0.0];
            let mut next_x = 1.0;
            for round in 0..300 {
                let len = t.len();
                let r: f64 = rng.unit();
                if r < 0.55 && (len as usize) < t.capacity() {
                    let parent = ((rng.unit::<f64>() * len as f64) as u32).min(len - 1);
                    let cost = t.get(parent).cost() + 1.0;
                    assert_eq!(t.push(p(next_x), cost, parent), Ok(len));
                    kept.push(next_x);
                    next_x += 1.0;
                } else if r < 0.65 && len > 2 {
                    // reparenting keeps working after removals
                    let c = 1 + ((rng.unit::<f64>() * (len - 1) as f64) as u32).min(len - 2);
                    let to = t.leaf_below(0);
                    let mut a = to;
                    let mut below = false;
                    while a != NONE {
                        below |= a == c;
                        a = t.get(a).par();
                    }
                    if !below {
                        t.reparent(c, to, t.get(to).cost() + 1.0);
                    }
                } else {
                    let id = ((rng.unit::<f64>() * len as f64) as u32).min(len - 1);
                    let before = *t.get(len - 1);
                    let gone = t.get(id).pose().translation.x;
                    let leaf = t.is_leaf(id);
                    let got = t.remove_leaf(id);
                    if id == 0 || !leaf {
                        assert_eq!(got, None, "case {case} round {round}");
                        assert_eq!(t.len(), len);
                    } else {
                        assert_eq!(got, Some(len - 1));
                        assert_eq!(t.len(), len - 1);
                        kept.retain(|&x| x != gone);
                        if id != len - 1 {
                            let now = t.get(id);
                            assert_eq!((now.pose(), now.cost()), (before.pose(), before.cost()));
                            assert_eq!(now.parent(), before.parent());
                        }
                    }
                }
                let mut want = kept.clone();
                want.sort_by(f64::total_cmp);
                assert_eq!(check_links(&t), want, "case {case} round {round}");
            }
        }
    }

    #[test]
    fn reparent_and_propagate() {
        let mut a = Arena::<f64, 8>::new();
        let mut t = Tree::with_root(a.as_mut_slice(), p(0.0)).unwrap_or_else(|| unreachable!());
        let n1 = t.push(p(5.0), 5.0, 0).unwrap_or(0); // 1 under root
        let n2 = t.push(p(6.0), 6.0, n1).unwrap_or(0); // 2 under 1
        let n3 = t.push(p(7.0), 7.0, n2).unwrap_or(0); // 3 under 2
        let n4 = t.push(p(1.0), 1.0, 0).unwrap_or(0); // 4 under root
        let cost = |a: &Pose<f64>, b: &Pose<f64>| (a.translation.x - b.translation.x).abs();
        // move 2 under 4: cost 1 + 5
        t.reparent(n2, n4, 6.0);
        let mut seen = [false; 8];
        t.propagate(n2, cost, |id, _| seen[id as usize] = true);
        assert!(seen[n3 as usize] && !seen[n1 as usize]);
        assert_eq!(t.get(n3).cost(), 7.0);
        assert_eq!(t.get(n2).parent(), Some(n4));
        assert_eq!(t.depth(n3), 4);
        let mut out = [Pose::IDENTITY; 4];
        assert_eq!(t.write_path(n3, &mut out), 4);
        assert_eq!(out[1].translation.x, 1.0);
        assert_eq!(out[3].translation.x, 7.0);
        // node 1 lost its only child
        assert_eq!(t.get(n1).first(), NONE);
    }
}
