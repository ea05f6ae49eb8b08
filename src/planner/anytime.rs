//! The planner's anytime steps: informed sampling once solved, the edge to
//! the goal from new nodes (and from the start), and the ancestor shortcut
//! of a new node. Each is on by default and has a setter.
//!
//! # Why these (performance journal, item "anytime")
//! Without them the best cost froze after the first few milliseconds: the
//! best-path shortcut leaves a path of 3-5 poses with long edges, and the
//! goal node's cost can only fall through a node within the rewire radius
//! of it whose own cost is low; the nodes off the best path keep plain RRT*
//! costs (zig-zags of random rotations), so none ever is.
//! - The **ancestor shortcut** (Quick-RRT*, Jeong et al. 2019): a new node
//!   is hung on its parent's ancestors while the edge is free and cheaper
//!   (at most [`ANCESTOR_DEPTH`] edge checks), so every node, not only the
//!   best path's, gets near-visibility-graph costs.
//! - The **goal edge** (BIT*'s first batch tries the start-goal edge; RRT
//!   planners' goal connection): a new node whose cost plus its metric
//!   distance to the goal beats the best cost tries the edge to the goal
//!   pose; the first such edge adds the goal pose as a node, later ones hang
//!   that node on the new node. The start tries it when the planner is made.
//! - **Informed sampling** ([`Informed`](crate::informed::Informed)): once
//!   solved, poses are drawn uniformly from the set that can still lower the
//!   cost, rotation included; after [`INFORMED_TRIES`] failed tries, from the
//!   whole space.
//!
//! # Work
//! The goal edge is one edge check of at most the bounds' diagonal (a screw
//! edge's helix at most `pi/2` of that), tried at most once per new node;
//! the ancestor shortcut at most [`ANCESTOR_DEPTH`] edge checks of the same
//! bound; the informed sampler at most [`INFORMED_TRIES`] tries of a few
//! square roots and trigonometric functions each. Rewiring the goal node
//! propagates at most its subtree. None allocates or recurses.

use super::{Planner, Real};
use crate::math::dual_quat::Pose;
use crate::nn::NearestIndex;
use crate::space;
use crate::tree::NodeId;
use crate::world::{EdgeQuery, Scope, World};

/// Most ancestors of a new node's parent that the ancestor shortcut tries.
pub const ANCESTOR_DEPTH: u32 = 1;

/// Most nodes one iteration adds: the new node, then the goal edge's corner
/// pose and the goal pose.
pub const MAX_NODES_PER_STEP: u32 = 3;

/// Most tries of the informed sampler per sample before the plain sampler.
pub const INFORMED_TRIES: u32 = 32;

/// Which anytime steps run (all by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Anytime {
    pub informed: bool,
    pub goal_edge: bool,
    pub ancestors: bool,
}

impl Anytime {
    pub(super) const ON: Self = Self {
        informed: true,
        goal_edge: true,
        ancestors: true,
    };
}

impl<'a, R: Real, I: NearestIndex<R>, const K: usize, W: World<R>> Planner<'a, R, I, K, W> {
    /// Turns informed sampling (module docs of [`informed`](crate::informed))
    /// on or off; on by default. Off, every sample is uniform over the space.
    pub fn set_informed_sampling(&mut self, on: bool) {
        self.anytime.informed = on;
    }

    /// Turns the goal edge (the edge from new nodes and from the start to the
    /// goal pose) on or off; on by default.
    pub fn set_goal_edge(&mut self, on: bool) {
        self.anytime.goal_edge = on;
    }

    /// Turns the ancestor shortcut of new nodes on or off; on by default.
    pub fn set_ancestor_shortcut(&mut self, on: bool) {
        self.anytime.ancestors = on;
    }

    /// This iteration's target: once solved (and informed sampling on), a
    /// pose of the informed set; otherwise the plain sampler's.
    pub(super) fn draw_target(&mut self) -> Pose<R> {
        if self.anytime.informed
            && let Some(c) = self.best_cost()
            && let Some(x) = self.informed.sample(&mut self.rng, c, INFORMED_TRIES)
        {
            return x;
        }
        space::sample(
            &mut self.rng,
            &self.problem.bounds,
            self.planar_normal,
            &self.problem.goal,
            // once the goal region is reached, a goal sample would only add a
            // copy of an existing pose (as in OMPL's RRT*: no more goal samples)
            if self.best.is_some() {
                R::ZERO
            } else {
                self.config.goal_bias
            },
        )
    }

    /// Is the edge `from -> to` free, anywhere in the world? (`from` is a
    /// node; `to` was checked with the margin.)
    fn edge_free_anywhere(&self, from: NodeId, to: &Pose<R>) -> bool {
        let from_pose = *self.tree.get(from).pose();
        self.world.edge_free(
            &self.limits,
            &EdgeQuery {
                steering: self.config.steering,
                from: &from_pose,
                to,
                from_checked: !(from == 0 && self.root_tight),
                scope: Scope::Anywhere,
            },
        )
    }

    /// Hangs the new leaf `v` on its parent's ancestors while that is cheaper
    /// and the edge is free (at most [`ANCESTOR_DEPTH`] tries). `reach` is
    /// the translation the world was prepared for around `v`; it is widened
    /// to the farthest ancestor tried, so the checks stay in the prepared
    /// region (the rewiring after it still is: the region only grew).
    pub(super) fn ancestor_shortcut(&mut self, v: NodeId, reach: R) {
        if !self.anytime.ancestors {
            return;
        }
        let pose = *self.tree.get(v).pose();
        let first = self
            .tree
            .get(v)
            .parent()
            .and_then(|p| self.tree.get(p).parent());
        let (mut far, mut up) = (reach, first);
        for _ in 0..ANCESTOR_DEPTH {
            let Some(g) = up else { break };
            far = far.max(
                self.tree
                    .get(g)
                    .pose()
                    .translation
                    .distance(pose.translation),
            );
            up = self.tree.get(g).parent();
        }
        if far > reach {
            self.world.prepare(&self.limits, &pose, far);
        }
        let mut up = first;
        for _ in 0..ANCESTOR_DEPTH {
            let Some(g) = up else { return };
            let gp = *self.tree.get(g).pose();
            let c = self.tree.get(g).cost() + self.metric.distance(&gp, &pose);
            if !(c < self.tree.get(v).cost()) || !self.edge_free(g, &gp, &pose) {
                return;
            }
            self.reparent(v, g, c);
            up = self.tree.get(g).parent();
        }
    }

    /// Tries the edge from node `v` to the goal pose when it would lower the
    /// best cost: the first free one adds the goal pose as a node, later ones
    /// hang that node on `v`.
    pub(super) fn goal_edge(&mut self, v: NodeId) {
        if !self.anytime.goal_edge || !self.goal_free || Some(v) == self.goal_node {
            return;
        }
        let goal = self.problem.goal;
        let from = *self.tree.get(v).pose();
        let d = self.metric.distance(&from, &goal);
        if !(d > R::ZERO) {
            return;
        }
        let c = self.tree.get(v).cost() + d;
        let beats = match (self.goal_node, self.best_cost()) {
            (Some(g), _) => c < self.tree.get(g).cost(),
            (None, Some(b)) => c < b,
            (None, None) => true,
        };
        if !beats {
            return;
        }
        if self.edge_free_anywhere(v, &goal) {
            self.hang_goal(v, c);
            return;
        }
        // a screw edge between poses of different rotation is a helix; the
        // same chord cost is reached by the straight line at `v`'s rotation
        // and a turn in place at the goal (the metric adds the two terms)
        if self.config.steering != crate::space::Steering::Screw
            || self.tree.len() as usize + 2 > self.tree.capacity()
        {
            return;
        }
        let corner = Pose {
            translation: goal.translation,
            rotation: from.rotation,
        };
        if !self.world.pose_free(&self.limits, &corner, Scope::Anywhere)
            || !self.edge_free_anywhere(v, &corner)
        {
            return;
        }
        let cc = self.tree.get(v).cost() + self.metric.distance(&from, &corner);
        let c2 = cc + self.metric.distance(&corner, &goal);
        let corner_ok = self.world.edge_free(
            &self.limits,
            &EdgeQuery {
                steering: self.config.steering,
                from: &corner,
                to: &goal,
                from_checked: true,
                scope: Scope::Anywhere,
            },
        );
        if !corner_ok || !(c2 < c + c * R::from_f64(1e-9) + R::from_f64(1e-9)) {
            return;
        }
        let Ok(k) = self.tree.push(corner, cc, v) else {
            return;
        };
        self.index.insert(k, &corner);
        self.index.grow(self.tree.nodes());
        self.consider_goal(k);
        let beats = match (self.goal_node, self.best_cost()) {
            (Some(g), _) => c2 < self.tree.get(g).cost(),
            (None, Some(b)) => c2 < b,
            (None, None) => true,
        };
        if beats {
            self.hang_goal(k, c2);
        }
    }

    /// Adds the goal pose as a node under `v` at cost `c`, or, once it is a
    /// node, hangs it on `v` (cheaper: `v` is not below it, since its cost
    /// would then be at least the goal node's).
    fn hang_goal(&mut self, v: NodeId, c: R) {
        let goal = self.problem.goal;
        match self.goal_node {
            Some(g) => self.reparent(g, v, c),
            None => {
                let Ok(id) = self.tree.push(goal, c, v) else {
                    return;
                };
                self.index.insert(id, &goal);
                self.index.grow(self.tree.nodes());
                self.goal_node = Some(id);
                self.consider_goal(id);
            }
        }
    }
}
