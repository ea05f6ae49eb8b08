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
//!   distance to the nearest pose of the goal region beats the best cost
//!   tries the edge to that pose, and adds it as a node when free (for
//!   screw steering, whose edge is a helix, also the straight line at the
//!   node's rotation then a turn in place: the same chord cost). The start
//!   tries it in the first iteration (which then does nothing else when it
//!   succeeds), so a free start-goal motion is found in iteration 1 at the
//!   region's lower bound. A new planner still holds only the start.
//! - **Informed sampling** ([`Informed`](crate::informed::Informed)): once
//!   solved, poses are drawn uniformly from the set that can still lower the
//!   cost, rotation included; after [`INFORMED_TRIES`] failed tries, from the
//!   whole space.
//!
//! # Work
//! The goal edge is at most two pose checks and three edge checks of at
//! most the bounds' diagonal each (a screw edge's helix at most `pi/2` of
//! that), tried at most once per new node, adding at most two nodes;
//! the ancestor shortcut at most [`ANCESTOR_DEPTH`] edge checks of the same
//! bound; the informed sampler at most [`INFORMED_TRIES`] tries of a few
//! square roots and trigonometric functions each. None allocates or
//! recurses.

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

/// How far inside both goal tolerances (a fraction of each) the goal edge's
/// target lies, so that rounding keeps it in the region.
pub const GOAL_INSET: f64 = 1e-3;

/// Most tries of the informed sampler per sample before the plain sampler.
pub const INFORMED_TRIES: u32 = 32;

/// The constant `k_rrt` of the k-nearest RRT* rule `k(n) = ceil(k_rrt ln n)`
/// ([`Planner::set_k_nearest`]): OMPL's
/// `1.1 e (1 + 1/d)` for `d = 6`, above the `e (1 + 1/d)` that asymptotic
/// optimality needs (Karaman & Frazzoli 2011, Theorem 38).
pub const K_RRT: f64 = 1.1 * core::f64::consts::E * (1.0 + 1.0 / 6.0);

/// Longest run of plain draws after failed informed draws (see
/// [`Planner::set_informed_sampling`]).
pub const INFORMED_BACKOFF_MAX: u32 = 1024;

/// Which anytime steps run (all by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Anytime {
    pub informed: bool,
    pub goal_edge: bool,
    pub ancestors: bool,
    pub k_nearest: bool,
    /// Iterations left that draw plainly after the informed sampler failed.
    pub informed_skip: u32,
    /// The last skip length (doubled on each failure in a row, 0 after a
    /// success).
    pub informed_backoff: u32,
}

impl Anytime {
    pub(super) const ON: Self = Self {
        informed: true,
        goal_edge: true,
        ancestors: true,
        k_nearest: true,
        informed_skip: 0,
        informed_backoff: 0,
    };

    /// Keeps the switches, forgets the informed backoff (for
    /// [`Planner::reset`]: the next steps repeat the first run).
    pub(super) fn restart(&mut self) {
        self.informed_skip = 0;
        self.informed_backoff = 0;
    }
}

impl<'a, R: Real, I: NearestIndex<R>, const K: usize, W: World<R>> Planner<'a, R, I, K, W> {
    /// Turns informed sampling (module docs of [`informed`](crate::informed))
    /// on or off; on by default. Off, every sample is uniform over the space.
    /// On, a draw whose [`INFORMED_TRIES`] tries all fail is made plainly,
    /// and so are the next 1, 2, 4, ... (at most [`INFORMED_BACKOFF_MAX`])
    /// draws after each such failure in a row; a success ends the backoff.
    /// A set that rejection hardly hits (a best cost at the goal region's
    /// lower bound) so costs no more than plain sampling.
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

    /// Turns the k-nearest neighbour cap on or off; on by default. On, an
    /// iteration considers at most `k(n) = ceil(K_RRT ln n)` neighbours
    /// (`n` nodes, at least 1) within the rewire radius, and never more than
    /// `max_neighbours`; off, `max_neighbours`.
    pub fn set_k_nearest(&mut self, on: bool) {
        self.anytime.k_nearest = on;
    }

    /// The neighbour cap of this iteration (see
    /// [`set_k_nearest`](Self::set_k_nearest)). Informed sampling packs the
    /// nodes where a better path can be, so a fixed radius holds ever more
    /// of them; the k-nearest rule keeps the count logarithmic, which is
    /// what asymptotic optimality needs, and so the per-iteration work.
    pub(super) fn neighbour_cap(&self) -> usize {
        let cap = self.config.max_neighbours as usize;
        if !self.anytime.k_nearest {
            return cap;
        }
        let n = R::from_u32(self.tree.len().max(2));
        let k = (R::from_f64(K_RRT) * n.ln()).ceil();
        // k <= K_RRT ln(2^32) < 90, so the cast is exact
        let k = k.to_f64() as usize;
        if k < cap { k.max(1) } else { cap }
    }

    /// This iteration's target: once solved (and informed sampling on), a
    /// pose of the informed set; otherwise the plain sampler's.
    pub(super) fn draw_target(&mut self) -> Pose<R> {
        if self.anytime.informed
            && let Some(c) = self.best_cost()
        {
            if self.anytime.informed_skip > 0 {
                self.anytime.informed_skip -= 1;
            } else if let Some(x) = self.informed.sample(&mut self.rng, c, INFORMED_TRIES) {
                self.anytime.informed_backoff = 0;
                return x;
            } else {
                // the set is (nearly) empty: a best cost at the region's
                // lower bound leaves a thin shell that 32 tries seldom hit;
                // skip 1, 2, 4, ... iterations before trying again
                let b = self.anytime.informed_backoff.saturating_mul(2).max(1);
                self.anytime.informed_backoff = b.min(INFORMED_BACKOFF_MAX);
                self.anytime.informed_skip = self.anytime.informed_backoff;
            }
        }
        let mut target = space::sample(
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
        );
        // the world may guide uniform samples (never the goal's: see
        // `World::guide`); informed samples are left as drawn
        if target != self.problem.goal {
            self.world.guide(&self.limits, &mut self.rng, &mut target);
        }
        target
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
            let c = self.tree.get(g).cost() + self.edge_cost(&gp, &pose);
            if !(c < self.tree.get(v).cost()) || !self.edge_free(g, &gp, &pose) {
                return;
            }
            self.reparent(v, g, c);
            up = self.tree.get(g).parent();
        }
    }

    /// The pose of the goal region nearest `from` in the metric, pulled
    /// [`GOAL_INSET`] inside both tolerances (so that rounding keeps it in the
    /// region): the goal's translation moved toward `from` by the translation
    /// tolerance, the goal's rotation turned toward `from`'s by half the
    /// full-angle tolerance (the metric's half angle). `None` when `from` is
    /// in the region already.
    fn goal_target(&self, from: &Pose<R>) -> Option<Pose<R>> {
        let goal = self.problem.goal;
        let tol = self.problem.goal_tolerance;
        if tol.contains(&goal, from) {
            return None;
        }
        let keep = R::ONE - R::from_f64(GOAL_INSET);
        let dt = from.translation - goal.translation;
        let dist = dt.norm();
        let step = (tol.translation * keep).min(dist);
        let translation = if dist > R::ZERO {
            goal.translation + dt.scale(step / dist)
        } else {
            goal.translation
        };
        let a = goal.rotation.half_angle_to(from.rotation);
        let turn = (tol.rotation * R::HALF * keep).min(a);
        let rotation = if a > R::ZERO {
            goal.rotation.slerp(from.rotation, turn / a)
        } else {
            goal.rotation
        };
        let target = Pose::try_new(translation, rotation)?;
        // rounding could still leave it outside: then the goal pose itself
        Some(if tol.contains(&goal, &target) {
            target
        } else {
            goal
        })
    }

    /// Tries the edge from node `v` to the nearest pose of the goal region
    /// ([`goal_target`](Self::goal_target)) when it would lower the best
    /// cost, and adds that pose as a node under `v` when it is free.
    pub(super) fn goal_edge(&mut self, v: NodeId) {
        if !self.anytime.goal_edge || self.tree.len() as usize >= self.tree.capacity() {
            return;
        }
        let from = *self.tree.get(v).pose();
        let Some(target) = self.goal_target(&from) else {
            return;
        };
        let c = self.tree.get(v).cost() + self.edge_cost(&from, &target);
        if !self.beats(c) || !self.world.pose_free(&self.limits, &target, Scope::Anywhere) {
            return;
        }
        if self.edge_free_anywhere(v, &target) {
            self.add_node(target, c, v);
            return;
        }
        // a screw edge between poses of different rotation is a helix; the
        // same chord cost is reached by the straight line at `v`'s rotation
        // and a turn in place at the target (the metric adds the two terms)
        if self.config.steering != crate::space::Steering::Screw
            || self.tree.len() as usize + 2 > self.tree.capacity()
        {
            return;
        }
        let corner = Pose {
            translation: target.translation,
            rotation: from.rotation,
        };
        if !self.world.pose_free(&self.limits, &corner, Scope::Anywhere)
            || !self.edge_free_anywhere(v, &corner)
        {
            return;
        }
        let cc = self.tree.get(v).cost() + self.edge_cost(&from, &corner);
        let c2 = cc + self.edge_cost(&corner, &target);
        let corner_ok = self.world.edge_free(
            &self.limits,
            &EdgeQuery {
                steering: self.config.steering,
                from: &corner,
                to: &target,
                from_checked: true,
                scope: Scope::Anywhere,
            },
        );
        if !corner_ok || !self.beats(c2) {
            return;
        }
        if let Some(k) = self.add_node(corner, cc, v) {
            self.add_node(target, c2, k);
        }
    }

    /// The first iteration's goal edge from the start: `true` when it added
    /// nodes (then it is that iteration's whole work).
    pub(super) fn start_goal_edge(&mut self) -> bool {
        let before = self.tree.len();
        self.goal_edge(0);
        self.tree.len() != before
    }

    /// Would a path of cost `c` into the goal region beat the best one?
    fn beats(&self, c: R) -> bool {
        self.best_cost().is_none_or(|b| c < b)
    }

    /// Adds a node (the goal edge's: not a neighbour of this iteration's
    /// pose, so no rewiring) and watches the goal region.
    fn add_node(&mut self, pose: Pose<R>, cost: R, parent: NodeId) -> Option<NodeId> {
        let id = self.tree.push(pose, cost, parent).ok()?;
        self.index.insert(id, &pose);
        self.index.grow(self.tree.nodes());
        self.consider_goal(id);
        Some(id)
    }
}
