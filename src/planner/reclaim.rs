//! Slot reuse in the node arena: pruning the nodes that cannot improve the
//! best path, and reclaiming leaves when a full arena has no path yet (the
//! planner's module docs, "Memory", have the rules and the argument).
//!
//! Both remove leaves only, one at a time, through [`Planner::remove_leaf`]:
//! the index follows first ([`NearestIndex::swap_remove`]), then the tree
//! moves its last node into the freed slot, then the ids the planner keeps
//! are relabelled. Both scan the arena with a cursor that survives from one
//! iteration to the next, a bounded number of slots per iteration, in slot
//! order: no random numbers, so the same seed gives the same bits.

use super::Planner;
use crate::heuristic;
use crate::math::real::Real;
use crate::nn::NearestIndex;
use crate::tree::NodeId;
use crate::world::World;

/// Slots the pruning step looks at per iteration (each may cost a walk down
/// to a leaf and one removal).
pub(super) const PRUNE_PER_ITERATION: u32 = 8;

/// Slots the reclaiming step looks at per iteration for a leaf to remove.
pub(super) const RECLAIM_WINDOW: u32 = 16;

/// The state of slot reuse.
#[derive(Clone, Copy, Debug)]
pub(super) struct Memory {
    /// Pruning on (the default).
    pub(super) prune_on: bool,
    /// Reclaiming on (the default).
    pub(super) reclaim_on: bool,
    /// The index refused a removal (an index without
    /// [`NearestIndex::swap_remove`]): no node is removed until the reset.
    pub(super) refused: bool,
    /// Next slot the pruning step looks at.
    pub(super) prune_cursor: NodeId,
    /// Next slot the reclaiming step looks at.
    pub(super) reclaim_cursor: NodeId,
    /// Nodes removed since the reset, by pruning and by reclaiming.
    pub(super) pruned: u32,
    pub(super) reclaimed: u32,
}

impl Memory {
    pub(super) const fn new() -> Self {
        Self {
            prune_on: true,
            reclaim_on: true,
            refused: false,
            prune_cursor: 1,
            reclaim_cursor: 1,
            pruned: 0,
            reclaimed: 0,
        }
    }
}

impl<R: Real, I: NearestIndex<R>, const K: usize, W: World<R>> Planner<'_, R, I, K, W> {
    /// Turns pruning on or off (on by default): once a path exists, each
    /// iteration looks at a few nodes and removes those that cannot lie on a
    /// cheaper path, freeing their slots for new nodes (module docs,
    /// "Memory"). Off, the tree only grows.
    pub fn set_pruning(&mut self, on: bool) {
        self.memory.prune_on = on;
    }

    /// Turns reclaiming on or off (on by default): while no path exists and
    /// the arena is full, each iteration removes one leaf (the least
    /// promising of a few) so that the tree keeps exploring (module docs,
    /// "Memory"). Off, a full arena without a path only rewires.
    pub fn set_reclaim(&mut self, on: bool) {
        self.memory.reclaim_on = on;
    }

    /// Nodes removed since the planner was made (or reset): by pruning and
    /// by reclaiming.
    pub fn removed_nodes(&self) -> (u32, u32) {
        (self.memory.pruned, self.memory.reclaimed)
    }

    /// The slot-reuse part of an iteration, before the extension.
    pub(super) fn free_slots(&mut self) {
        if self.memory.refused {
            return;
        }
        if self.memory.prune_on {
            self.prune();
        }
        if self.memory.reclaim_on {
            self.reclaim();
        }
    }

    /// `cost(x) + h(x)`: the least cost of a path to the goal region through
    /// `x` with `x`'s current cost-to-come.
    fn promise(&self, x: NodeId) -> R {
        let n = self.tree.get(x);
        n.cost()
            + heuristic::to_goal_region(
                &self.metric,
                &self.problem.goal,
                &self.problem.goal_tolerance,
                n.pose(),
            )
    }

    /// Looks at [`PRUNE_PER_ITERATION`] slots from the cursor: a node whose
    /// promise is at least the best cost leads to a leaf of its subtree
    /// (whose promise is no lower: module docs of the heuristic), which is
    /// removed when its own promise says so. The cursor stays on a slot
    /// while its subtree is being removed.
    fn prune(&mut self) {
        let Some(best) = self.best else { return };
        let c_best = self.tree.get(best).cost();
        let mut x = self.memory.prune_cursor;
        for _ in 0..PRUNE_PER_ITERATION {
            if x == 0 || x >= self.tree.len() {
                x = 1;
                if x >= self.tree.len() {
                    break;
                }
            }
            if !(self.promise(x) < c_best) {
                let leaf = self.tree.leaf_below(x);
                if !(self.promise(leaf) < c_best) && self.remove_leaf(leaf) {
                    self.memory.pruned = self.memory.pruned.saturating_add(1);
                    continue;
                }
            }
            x += 1;
        }
        self.memory.prune_cursor = x;
    }

    /// While unsolved with a full arena: removes the leaf of highest promise
    /// among [`RECLAIM_WINDOW`] slots from the cursor (ties: the first), the
    /// one farthest from reaching the goal cheaply.
    fn reclaim(&mut self) {
        let len = self.tree.len();
        if self.best.is_some() || (len as usize) < self.tree.capacity() || len < 2 {
            return;
        }
        let mut x = self.memory.reclaim_cursor;
        let mut pick: Option<(NodeId, R)> = None;
        for _ in 0..RECLAIM_WINDOW {
            if x == 0 || x >= len {
                x = 1;
            }
            if self.tree.is_leaf(x) {
                let p = self.promise(x);
                if pick.is_none_or(|(_, b)| p > b) {
                    pick = Some((x, p));
                }
            }
            x += 1;
        }
        self.memory.reclaim_cursor = x;
        if let Some((leaf, _)) = pick
            && self.remove_leaf(leaf)
        {
            self.memory.reclaimed = self.memory.reclaimed.saturating_add(1);
        }
    }

    /// Removes the leaf `x` (never the root, never the best node, so never a
    /// node of the best path: its nodes all have a child on it) from the
    /// index and the tree, and relabels the moved last node; `false`, with
    /// nothing changed, when `x` may not or cannot go.
    fn remove_leaf(&mut self, x: NodeId) -> bool {
        if x == 0 || Some(x) == self.best || !self.tree.is_leaf(x) {
            return false;
        }
        if !self.index.swap_remove(x, self.tree.nodes()) {
            self.memory.refused = true;
            return false;
        }
        // `x` is a live leaf other than the root: the tree removes it
        let Some(moved) = self.tree.remove_leaf(x) else {
            return false;
        };
        if self.best == Some(moved) {
            self.best = Some(x);
        }
        if self.sc.cursor == x {
            // the shortcut's cursor was on the removed node: start a pass over
            self.sc.cursor = super::NONE_ID;
        } else if self.sc.cursor == moved {
            self.sc.cursor = x;
        }
        true
    }
}
