//! The RRT* planner over SE(3) with screw (ScLERP) or decoupled steering.
//!
//! Heads up: read [`Planner::step`] first; it is one RRT* iteration
//! (Karaman & Frazzoli 2011, with the seed paper's dual-quaternion steering):
//! 1. sample a pose (the goal with probability `goal_bias`; once solved, a
//!    pose of the informed set, see [`informed`](crate::informed); a world
//!    may guide the uniform samples, [`World::guide`]);
//! 2. find the nearest node in the metric and steer toward the sample: the
//!    pose at `alpha = min(1, max_step / d)` along the edge (exactly
//!    `max_step` away for decoupled edges; a screw edge's chord is not
//!    proportional to `alpha`, so its new pose can lie somewhat further, at
//!    most `pi/2 max_step`);
//! 3. gather the neighbours within the rewire radius (the closest
//!    `min(max_neighbours, ceil(K_RRT ln n))`, the k-nearest RRT* rule,
//!    [`set_k_nearest`](Planner::set_k_nearest)), sort them by the cost they would give the new node,
//!    and take the first whose edge is collision-free as the parent (the
//!    radius query proves membership with bounds and leaves most distances
//!    as lower bounds: only the candidates that come up, here and in step 4,
//!    pay for the exact `atan2`; see [`Neighbours`]);
//! 4. rewire: every neighbour that the new node would make cheaper, and whose
//!    edge from the new node is free, is moved under it; the cost change is
//!    propagated to its subtree;
//!    Before rewiring, the new node is hung on its grandparent when that is
//!    cheaper and free (the ancestor shortcut); after it, the new node tries
//!    the edge to the nearest pose of the goal region when that would lower
//!    the best cost (the goal edge; the start tries it in the first
//!    iteration, which does nothing else when that solves): see the
//!    `anytime` steps' docs ([`set_goal_edge`](Planner::set_goal_edge));
//! 5. keep the cheapest node inside the goal region;
//! 6. once solved, shorten the best path by one step (see below).
//!
//! When the arena is full, step 3 and 4 run on the existing node nearest the
//! sample instead of a new node ("rewire only"), so the tree still improves;
//! before that, pruning and reclaiming may free a slot (see "Memory" below).
//! Once a node is in the goal region, step 1 stops sampling the goal: a goal
//! sample would only add a copy of an existing pose (OMPL's RRT* does the
//! same); the goal edge keeps trying the goal region itself.
//!
//! # Best-path shortcut (step 6)
//! A cursor walks the best path from the goal end toward the root. Each
//! iteration it looks at one node `x` with parent `p` and grandparent `g`:
//! by the triangle inequality `cost(g) + d(g, x) <= cost(p) + d(p, x)`, so
//! when the edge `g -> x` is free, `x` is hung on `g` (its subtree's costs
//! follow) and the cursor stays on `x`; otherwise it moves up to `p`. At the
//! root it starts again from the best node. This is the path-optimisation
//! step of RRT*-Smart (Nasir et al. 2013) done inside the tree, so costs stay
//! the sums of edge costs and the path is still a tree path. It costs one
//! edge check per iteration, uses no random numbers, and makes the paths of
//! the scenario files markedly cheaper at the same iteration count (plain
//! RRT* leaves long zig-zags of randomly rotated nodes on the path;
//! docs/performance.md has the figures).
//! [`Planner::set_path_shortcut`] turns it off (plain RRT*).
//!
//! # Memory: pruning and reclaiming
//! Each iteration begins by freeing slots of the arena (`planner/reclaim.rs`);
//! both parts remove leaves only, never the root or the best node, so never
//! a node of the best path (each of its nodes has a child on it), and the
//! arena stays dense: the last node moves into the freed slot and takes its
//! id ([`Tree`], "Removal keeps the arena dense"), the index
//! follows ([`NearestIndex::swap_remove`]; the grid stays exact), and so do
//! the best node and the shortcut's cursor. Node ids are therefore valid
//! until the next step, and [`nodes`](Planner::nodes) is always the live
//! tree.
//! - **Pruning** ([`set_pruning`](Planner::set_pruning), on by default), once
//!   a path of cost `c_best` exists: a cursor looks at 8 slots per
//!   iteration; a node with `cost(x) + h(x) >= c_best`, `h` the metric's
//!   lower bound to the goal region (the tolerances subtracted), cannot lie
//!   on a cheaper path with its current cost-to-come, nor can its
//!   descendants (`h` is consistent: `h(x) <= d(x, y) + h(y)`); its
//!   subtree is removed one leaf per look, the cursor staying on it until
//!   it is gone. A full solved arena so gets free slots again and keeps
//!   adding nodes where a better path can be. (Like OMPL's RRT* pruning with
//!   the current cost-to-come rather than a lower bound of it: a node whose
//!   cost could still fall by rewiring may go; its region is sampled again.)
//! - **Reclaiming** ([`set_reclaim`](Planner::set_reclaim), on by default),
//!   while no path exists and the arena is full: the leaf of highest
//!   `cost + h` (ties: the first) among 16 slots from a cursor is removed,
//!   and the iteration then extends as usual (RRT*-FN, Adiyatov & Varol
//!   2013, with a deterministic choice instead of a random leaf). Without
//!   it a full unsolved arena only rewires, and no new pose is ever tried.
//!
//! What reclaiming guarantees, precisely: it is not a completeness proof.
//! An arena of `N` nodes holds trees of `N` nodes, so a problem whose every
//! solution needs a longer chain of `max_step` edges than that cannot be
//! solved at all. What holds is that a full unsolved arena never stops
//! exploring: an iteration frees a slot whenever one of the 16 slots it
//! looks at holds a leaf (in practice nearly always: about half the nodes
//! of a tree are leaves), and at least once per pass of the cursor over the
//! arena (`n / 16` iterations), since every tree of two or more nodes has a
//! leaf; the iteration then runs the ordinary extension, which adds the
//! steered pose when it and its edge are free; the goal is still sampled
//! with probability `goal_bias`. The tree between the start and the frontier
//! is kept (only leaves go), and the leaves given up first are those
//! farthest from reaching the goal cheaply, so the frontier moves toward
//! the goal. On clutter-300 with 1,000, 1,200 and 1,500 nodes every seed of
//! 1-20 is solved within 20,000 iterations, both steerings
//! (tests/planner_memory.rs; docs/performance.md has the table), where
//! without reclaiming seed 5 never is.
//!
//! # Cost: the chord or the flown motion
//! An edge costs the seed paper's metric between its end poses by default
//! ([`Cost::Chord`]). [`Planner::set_cost`]`(`[`Cost::Motion`]`)` makes it
//! the length of the motion actually flown instead: `w_t` times the arc
//! length of the translation along the edge (the helix of a screw edge; the
//! line of a decoupled edge, where it equals the chord) plus the same
//! rotation term. Set it before the first step: a change resets the tree.
//! The motion cost is at least the metric (a helix is at least its chord),
//! so every metric distance the planner uses is a lower bound of an edge
//! cost: choose-parent is a branch and bound over the candidates in
//! `cost + metric` order (it stops once that bound is no better than the
//! cheapest free true cost found, so it still finds the cheapest free
//! parent, with at most one edge check per candidate as before); rewiring,
//! the shortcuts, the goal edge and propagation use the true cost; pruning's
//! `h` and the informed set stay admissible. The argument is in
//! `planner/cost.rs`. With the chord cost the plans are the same bits as
//! before the option. Work: a motion cost is one screw set-up (a dual
//! quaternion log) per edge cost evaluated, in choose-parent, rewiring and
//! propagation; docs/screw-vs-decoupled.md ("What is flown") has the
//! figures.
//!
//! # Worst-case work of one iteration
//! With `n` nodes, `K = max_neighbours` (the k-nearest cap only lowers it), `Z` keep-out zones, `E` checked poses
//! per edge (at most `ceil(pi/2 * r / (w_t * edge_resolution))` for an edge of
//! metric length `r`; a helix is at most `pi/2` times its chord): one sample,
//! two index queries (O(n) for [`Linear`]; O(cells + n) for [`Grid`](crate::nn::Grid), whose
//! insert walks at most 64 empty cells and which relinks all `n` nodes each
//! time the tree doubles until its full layout), at most `2K + 1` edge checks of
//! `E * Z` sphere tests each, and cost propagation: each of up to `K`
//! rewired neighbours updates its subtree, so at most `K * n` node updates
//! (in practice the subtrees are small and disjoint); at most `K + 1` exact
//! distances for deferred neighbours, in at most `2K + 3` choose-parent
//! rounds of `O(K)` each; the shortcut adds one
//! edge check (its chord is at most the bounds' diagonal) and one more
//! propagation of at most `n` nodes. The anytime steps add at most
//! [`INFORMED_TRIES`] tries of the informed sampler (a few square roots and
//! trigonometric functions each), [`ANCESTOR_DEPTH`] edge checks and one
//! propagation of the ancestor shortcut, and three edge checks, one pose
//! check, two node inserts and one propagation of at most `n` nodes for the
//! goal edge (each of the bounds' diagonal at most, times `pi/2` for a
//! helix; two pose checks); one iteration adds at most
//! [`MAX_NODES_PER_STEP`] nodes. Freeing slots adds, per iteration, at most
//! 8 looks of pruning, each an evaluation of `h` (one square root, one
//! `atan2`), a walk down to a leaf (O(depth) <= n) and one removal, and at
//! most 16 evaluations of `h` and one removal for reclaiming; a removal
//! costs O(siblings of two parents + children of the moved node) <= 3n in
//! the tree and, in the grid, two unlinks and one link of at most 64 empty
//! cells plus the nodes of two cells each (O(n) at worst). Most of that
//! bound is never spent:
//! see the sphere world's broad phase ([`world`](crate::world)).
//! Nothing else loops; nothing allocates; nothing recurses.
//!
//! # Why rewiring never makes a cycle
//! A neighbour `x` is moved under the new node `v` only when
//! `cost(v) + d(v, x) < cost(x)`. If `x` were an ancestor of `v`, then
//! `cost(v) >= cost(x)` (edge costs are non-negative and float addition of a
//! non-negative number never decreases), so the test fails. The shortcut
//! and the ancestor shortcut hang a node on one of its own ancestors, which
//! is never in its subtree; the goal edge only adds new leaves.

mod cost;
mod reclaim;

use crate::error::{ConfigError, PathError};
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::math::slack;
use crate::nn::{Linear, NearestIndex, Neighbour, Neighbours, Query};
use crate::rng::Rng;
use crate::space::{self, Bounds, Edge, GoalTolerance, Steering};
use crate::tree::{Node, NodeId, Tree};
use crate::world::{EdgeQuery, Limits, Scope, Sphere, SphereWorld, World};
pub use cost::Cost;
use cost::edge_cost;
use reclaim::Memory;

mod anytime;
pub use anytime::{
    ANCESTOR_DEPTH, GOAL_INSET, INFORMED_BACKOFF_MAX, INFORMED_TRIES, K_RRT, MAX_NODES_PER_STEP,
};

/// How the neighbourhood radius is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Rewire<R> {
    /// A fixed radius in metric units (the scenario files' `rewire_radius`).
    Fixed(R),
    /// The shrinking RRT* radius `min(gamma (ln n / n)^(1/6), max_step)`.
    Shrinking {
        /// Scale of the radius.
        gamma: R,
    },
}

/// Planner settings.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Config<R> {
    /// Longest extension, in metric units.
    pub max_step: R,
    /// Probability of sampling the goal pose, in `[0, 1]`.
    pub goal_bias: R,
    /// Metric weight of the translation distance (positive).
    pub w_t: R,
    /// Metric weight of the half rotation angle (non-negative).
    pub w_r: R,
    /// Longest arc length (m) between two collision checks along an edge.
    pub edge_resolution: R,
    /// Neighbourhood radius rule.
    pub rewire: Rewire<R>,
    /// Most neighbours considered for choose-parent and rewiring (at most the
    /// planner's `K`).
    pub max_neighbours: u32,
    /// PRNG seed: the same seed gives the same path.
    pub seed: u64,
    /// Edge interpolation.
    pub steering: Steering,
}

impl<R: Real> Config<R> {
    /// The settings of the scenario files (`max_step` 8, bias 0.05,
    /// `w_t` 1, `w_r` 10, resolution 0.5, fixed radius 20, 64 neighbours,
    /// seed 1, screw steering).
    pub fn scenario_defaults() -> Self {
        Self {
            max_step: R::from_f64(8.0),
            goal_bias: R::from_f64(0.05),
            w_t: R::ONE,
            w_r: R::from_f64(10.0),
            edge_resolution: R::HALF,
            rewire: Rewire::Fixed(R::from_f64(20.0)),
            max_neighbours: 64,
            seed: 1,
            steering: Steering::Screw,
        }
    }

    /// The metric these weights define.
    pub fn metric(&self) -> Metric<R> {
        Metric::new(self.w_t, self.w_r)
    }
}

/// A planning problem. The keep-out zones are borrowed for the planner's
/// lifetime; they make the planner's default world ([`SphereWorld`]).
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a, R> {
    /// Translation sampling box (an axis with `min == max` is fixed).
    pub bounds: Bounds<R>,
    /// Start pose (the root).
    pub start: Pose<R>,
    /// Goal pose (sampled with `goal_bias`).
    pub goal: Pose<R>,
    /// Goal region around `goal`.
    pub goal_tolerance: GoalTolerance<R>,
    /// Keep-out spheres.
    pub keep_out: &'a [Sphere<R>],
}

/// What a call to [`Planner::step`] or [`Planner::run`] reports.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Progress<R> {
    /// Iterations run since the planner was made (or reset).
    pub iterations: u32,
    /// Nodes in the tree.
    pub nodes: u32,
    /// Cost of the best path, infinite while unsolved.
    pub best_cost: R,
    /// `true` once a node reached the goal region.
    pub solved: bool,
    /// `true` when the arena is full (iterations then only rewire, unless
    /// pruning or reclaiming frees a slot: module docs, "Memory").
    pub full: bool,
}

/// The RRT* planner.
///
/// `I` is the nearest-neighbour index ([`Linear`] or
/// the grid index); `K` the neighbour scratch capacity (a
/// `[Neighbour; K]` inside the planner, so visible in `size_of`); `W` the
/// world that decides which poses and edges are allowed ([`SphereWorld`],
/// made from the problem's keep-out zones by [`new`](Self::new); any other
/// through [`with_world`](Self::with_world)).
pub struct Planner<
    'a,
    R: Real,
    I: NearestIndex<R> = Linear,
    const K: usize = 64,
    W: World<R> = SphereWorld<'a, R>,
> {
    problem: Problem<'a, R>,
    config: Config<R>,
    metric: Metric<R>,
    limits: Limits<R>,
    world: W,
    planar_normal: Option<crate::math::vec3::Vec3<R>>,
    /// The root does not clear the constraints by the margin (it need only
    /// be valid): its edges' first pieces get the clearance-sum test.
    root_tight: bool,
    tree: Tree<'a, R>,
    index: I,
    rng: Rng,
    iterations: u32,
    best: Option<NodeId>,
    first_solution_iteration: Option<u32>,
    nbrs: Neighbours<R, K>,
    /// The shortcut step's state.
    sc: Shortcut<R>,
    /// Step 6 on (the default) or off.
    shortcut_on: bool,
    /// The anytime steps that run ([`anytime`]).
    anytime: anytime::Anytime,
    /// The informed sampler of the problem.
    informed: crate::informed::Informed<R>,
    /// Slot reuse: pruning and reclaiming (module docs, "Memory").
    memory: Memory,
    /// What an edge costs ([`Cost`]; the chord by default).
    cost: Cost,
}

const NONE_ID: NodeId = NodeId::MAX;

/// The edges of this iteration that end at `to`, checked in the world's
/// prepared region: borrows only what the check needs, so that it can run
/// while the neighbour list is borrowed.
struct EdgeTo<'e, R, W> {
    world: &'e W,
    limits: &'e Limits<R>,
    steering: Steering,
    root_tight: bool,
    to: &'e Pose<R>,
}

impl<R: Real, W: World<R>> EdgeTo<'_, R, W> {
    /// Is the edge from node `from` (at `from_pose`) free?
    #[inline]
    fn from(&self, from: NodeId, from_pose: &Pose<R>) -> bool {
        self.world.edge_free(
            self.limits,
            &EdgeQuery {
                steering: self.steering,
                from: from_pose,
                to: self.to,
                from_checked: !(from == 0 && self.root_tight),
                scope: Scope::Prepared,
            },
        )
    }
}

/// Where the best-path shortcut is: one pass walks the path from the goal
/// end to the root; a pass that changes nothing makes it idle until the best
/// cost falls, so a failed edge is not checked again and again.
#[derive(Clone, Copy, Debug)]
struct Shortcut<R> {
    cursor: NodeId,
    /// Best cost when the pass began.
    pass_cost: R,
    /// A node was moved in this pass.
    progress: bool,
    idle: bool,
}

impl<R: Real> Shortcut<R> {
    fn new() -> Self {
        Self {
            cursor: NONE_ID,
            pass_cost: R::INFINITY,
            progress: false,
            idle: false,
        }
    }
}

impl<'a, R: Real, I: NearestIndex<R>, const K: usize> Planner<'a, R, I, K> {
    /// Validates everything ([`validate_capacity`], [`Problem::validate`])
    /// and makes a planner whose tree holds the start, in the world of the
    /// problem's keep-out spheres.
    ///
    /// `nodes` is the arena (its length is the capacity); `index` is reset
    /// here. On error nothing is built and the storage is untouched.
    pub fn new(
        problem: Problem<'a, R>,
        config: Config<R>,
        nodes: &'a mut [Node<R>],
        index: I,
    ) -> Result<Self, ConfigError> {
        validate_capacity(nodes.len())?;
        problem.validate(&config, K)?;
        Self::build(
            problem,
            config,
            nodes,
            index,
            SphereWorld::new(problem.keep_out),
        )
    }

    /// Keeps the keep-out zones' indices in `storage` in order along one
    /// axis ([`SphereWorld::order_zones`]), so that each iteration reads only
    /// the zones in a slab around its new pose. Plans are the same bits
    /// either way. `false`, with nothing changed, when the zones are too
    /// few or too many or `storage` is short.
    pub fn order_zones(&mut self, storage: &'a mut [u16]) -> bool {
        self.world.order_zones(storage)
    }
}

impl<'a, R: Real, I: NearestIndex<R>, const K: usize, W: World<R>> Planner<'a, R, I, K, W> {
    /// [`new`](Planner::new) with `world` deciding which poses and edges
    /// are allowed ([`Problem::validate_in`]). The world holds every
    /// constraint, so `problem.keep_out` must be empty
    /// ([`ConfigError::KeepOutInvalid`] otherwise); a world that adds to the
    /// spheres wraps a [`SphereWorld`].
    pub fn with_world(
        problem: Problem<'a, R>,
        config: Config<R>,
        nodes: &'a mut [Node<R>],
        index: I,
        world: W,
    ) -> Result<Self, ConfigError> {
        validate_capacity(nodes.len())?;
        problem.validate_in(&config, K, &world)?;
        if !problem.keep_out.is_empty() {
            return Err(ConfigError::KeepOutInvalid);
        }
        Self::build(problem, config, nodes, index, world)
    }

    /// The planner of a validated problem.
    fn build(
        problem: Problem<'a, R>,
        config: Config<R>,
        nodes: &'a mut [Node<R>],
        mut index: I,
        world: W,
    ) -> Result<Self, ConfigError> {
        let problem = Problem {
            start: Pose::try_new(problem.start.translation, problem.start.rotation)
                .ok_or(ConfigError::StartInvalid)?,
            goal: Pose::try_new(problem.goal.translation, problem.goal.rotation)
                .ok_or(ConfigError::GoalInvalid)?,
            ..problem
        };
        let metric = config.metric();
        index.reset(&problem.bounds, &metric, nodes.len())?;
        let limits = Limits::new(problem.bounds, config.edge_resolution);
        let root_tight = !world.pose_free(&limits, &problem.start, Scope::Anywhere);
        let tree = Tree::with_root(nodes, problem.start).ok_or(ConfigError::ZeroCapacity)?;
        index.insert(0, &problem.start);
        let mut p = Self {
            problem,
            config,
            metric,
            limits,
            world,
            planar_normal: problem.bounds.planar_normal(),
            root_tight,
            tree,
            index,
            rng: Rng::new(config.seed),
            iterations: 0,
            best: None,
            first_solution_iteration: None,
            nbrs: Neighbours::new(config.max_neighbours as usize),
            sc: Shortcut::new(),
            shortcut_on: true,
            anytime: anytime::Anytime::ON,
            informed: crate::informed::Informed::new(
                problem.bounds,
                problem.start,
                problem.goal,
                problem.goal_tolerance,
                metric,
            ),
            memory: Memory::new(),
            cost: Cost::Chord,
        };
        p.consider_goal(0);
        Ok(p)
    }

    /// The world the planner checks poses and edges in.
    pub fn world(&self) -> &W {
        &self.world
    }

    /// Forgets the tree (keeping the problem and configuration) and restarts
    /// the random stream from the seed: the next steps repeat the first run.
    pub fn reset(&mut self) {
        self.tree.truncate_to_root();
        // cannot fail: the same bounds and capacity were accepted by `new`
        let _ = self
            .index
            .reset(&self.problem.bounds, &self.metric, self.tree.capacity());
        self.index.insert(0, &self.problem.start);
        self.rng = Rng::new(self.config.seed);
        self.iterations = 0;
        self.best = None;
        self.first_solution_iteration = None;
        self.sc = Shortcut::new();
        self.memory = Memory {
            prune_on: self.memory.prune_on,
            reclaim_on: self.memory.reclaim_on,
            ..Memory::new()
        };
        self.anytime.restart();
        self.consider_goal(0);
    }

    /// Chooses what an edge costs (module docs, "Cost"; [`Cost::Chord`] by
    /// default). The tree's costs are sums of edge costs, so a different
    /// cost restarts the tree: the planner is [`reset`](Self::reset) (the
    /// same seed, the other switches kept). Call it before the first step;
    /// the same cost again changes nothing.
    pub fn set_cost(&mut self, cost: Cost) {
        if cost != self.cost {
            self.cost = cost;
            self.reset();
        }
    }

    /// What an edge costs ([`set_cost`](Self::set_cost)).
    pub fn cost_kind(&self) -> Cost {
        self.cost
    }

    /// The cost of the edge `a -> b`.
    fn edge_cost(&self, a: &Pose<R>, b: &Pose<R>) -> R {
        edge_cost(self.cost, self.config.steering, &self.metric, a, b)
    }

    /// Turns the best-path shortcut (step 6 of the module docs) on or off;
    /// it is on by default. Off, the planner is plain RRT*.
    pub fn set_path_shortcut(&mut self, on: bool) {
        self.shortcut_on = on;
        self.sc = Shortcut::new();
    }

    /// Runs `n` iterations (bounded work; see the module docs) and reports.
    pub fn run(&mut self, n: u32) -> Progress<R> {
        for _ in 0..n {
            self.iterate();
        }
        self.progress()
    }

    /// Runs one iteration and reports.
    pub fn step(&mut self) -> Progress<R> {
        self.iterate();
        self.progress()
    }

    /// The current state.
    pub fn progress(&self) -> Progress<R> {
        Progress {
            iterations: self.iterations,
            nodes: self.tree.len(),
            best_cost: self.best_cost().unwrap_or(R::INFINITY),
            solved: self.best.is_some(),
            full: self.tree.len() as usize >= self.tree.capacity(),
        }
    }

    /// Cost of the best path, `None` while unsolved.
    pub fn best_cost(&self) -> Option<R> {
        self.best.map(|b| self.tree.get(b).cost())
    }

    /// The iteration (1-based) in which the goal region was first reached;
    /// `Some(0)` when the start already lies in it.
    pub fn first_solution_iteration(&self) -> Option<u32> {
        self.first_solution_iteration
    }

    /// The tree's live nodes (read-only; for checking and drawing): slots
    /// `0..len`, never a removed one. An id (an index here) is valid until
    /// the next step, since pruning and reclaiming move the last node into
    /// a freed slot (module docs, "Memory").
    pub fn nodes(&self) -> &[Node<R>] {
        self.tree.nodes()
    }

    /// The node in the goal region with the lowest cost (an id valid until
    /// the next step: see [`nodes`](Self::nodes)).
    pub fn best_node(&self) -> Option<NodeId> {
        self.best
    }

    /// The problem (with start and goal normalised).
    pub fn problem(&self) -> &Problem<'a, R> {
        &self.problem
    }

    /// The configuration.
    pub fn config(&self) -> &Config<R> {
        &self.config
    }

    /// Number of poses in the best path (start and goal node included).
    pub fn path_len(&self) -> Option<usize> {
        self.best.map(|b| self.tree.depth(b))
    }

    /// Copies the best path's node poses, start first, into `out`; returns
    /// how many were written.
    pub fn path(&self, out: &mut [Pose<R>]) -> Result<usize, PathError> {
        let b = self.best.ok_or(PathError::NoSolution)?;
        let needed = self.tree.depth(b);
        if out.len() < needed {
            return Err(PathError::BufferTooSmall { needed });
        }
        Ok(self.tree.write_path(b, out))
    }

    /// Number of poses [`dense_path`](Self::dense_path) writes for `spacing`.
    pub fn dense_path_len(&self, spacing: R) -> Result<usize, PathError> {
        if !(spacing > R::ZERO && spacing.is_finite()) {
            return Err(PathError::SpacingInvalid);
        }
        let b = self.best.ok_or(PathError::NoSolution)?;
        let mut total: usize = 1;
        let mut c = b;
        while let Some(p) = self.tree.get(c).parent() {
            total = total.saturating_add(self.edge_pieces(p, c, spacing) as usize);
            c = p;
        }
        Ok(total)
    }

    fn edge_pieces(&self, from: NodeId, to: NodeId, spacing: R) -> u32 {
        let e = Edge::new(
            self.config.steering,
            self.tree.get(from).pose(),
            self.tree.get(to).pose(),
        );
        let n = (e.translation_length() / spacing).ceil();
        if n >= R::ONE {
            n.to_u32_saturating()
        } else {
            1
        }
    }

    /// Writes the best path sampled along its edges (the actual screw or
    /// decoupled motion), consecutive translations at most `spacing` apart
    /// in arc length, start first and every node included.
    pub fn dense_path(&self, spacing: R, out: &mut [Pose<R>]) -> Result<usize, PathError> {
        let needed = self.dense_path_len(spacing)?;
        if out.len() < needed {
            return Err(PathError::BufferTooSmall { needed });
        }
        let b = self.best.ok_or(PathError::NoSolution)?;
        // walk from the goal node back, filling from the end
        let mut i = needed;
        let mut c = b;
        while let Some(p) = self.tree.get(c).parent() {
            let e = Edge::new(
                self.config.steering,
                self.tree.get(p).pose(),
                self.tree.get(c).pose(),
            );
            let n = self.edge_pieces(p, c, spacing);
            let nf = R::from_u32(n);
            let mut k = n;
            while k >= 1 && i > 0 {
                i -= 1;
                if let Some(slot) = out.get_mut(i) {
                    *slot = if k == n {
                        *self.tree.get(c).pose()
                    } else {
                        e.at(R::from_u32(k) / nf)
                    };
                }
                k -= 1;
            }
            c = p;
        }
        if let Some(slot) = out.get_mut(0) {
            *slot = *self.tree.get(0).pose();
        }
        Ok(needed)
    }

    fn radius(&self) -> R {
        match self.config.rewire {
            Rewire::Fixed(r) => r,
            Rewire::Shrinking { gamma } => {
                let n = R::from_u32(self.tree.len().max(1));
                let r = gamma * (n.ln() / n).powf(R::ONE / R::from_f64(6.0));
                r.min(self.config.max_step)
            }
        }
    }

    /// Is the edge `from -> to` free? One end is this iteration's pose, so
    /// the edge lies in the world's prepared region.
    fn edge_free(&self, from: NodeId, from_pose: &Pose<R>, to: &Pose<R>) -> bool {
        EdgeTo {
            world: &self.world,
            limits: &self.limits,
            steering: self.config.steering,
            root_tight: self.root_tight,
            to,
        }
        .from(from, from_pose)
    }

    fn consider_goal(&mut self, id: NodeId) {
        let n = self.tree.get(id);
        if !self
            .problem
            .goal_tolerance
            .contains(&self.problem.goal, n.pose())
        {
            return;
        }
        let better = match self.best {
            None => true,
            Some(b) => n.cost() < self.tree.get(b).cost(),
        };
        if better {
            self.best = Some(id);
            if self.first_solution_iteration.is_none() {
                self.first_solution_iteration = Some(self.iterations);
            }
        }
    }

    /// One RRT* iteration.
    fn iterate(&mut self) {
        // the first iteration tries the start's goal edge; when it solves,
        // that is the iteration's work (so it adds at most two nodes)
        if self.iterations == 0 {
            // counted first, so that a solution here is iteration 1's
            self.iterations = 1;
            if self.start_goal_edge() {
                return;
            }
            self.iterations = 0;
        }
        self.free_slots();
        self.extend();
        if self.shortcut_on {
            self.shortcut();
        }
    }

    /// One step of best-path shortening: tries to hang the cursor node on
    /// its grandparent (cheaper by the triangle inequality), else moves up.
    fn shortcut(&mut self) {
        let Some(best) = self.best else { return };
        let best_cost = self.tree.get(best).cost();
        if self.sc.idle {
            // nothing left to try on this path: wait until it changes
            if !(best_cost < self.sc.pass_cost) {
                return;
            }
            self.sc = Shortcut {
                cursor: best,
                pass_cost: best_cost,
                progress: false,
                idle: false,
            };
        }
        let mut x = self.sc.cursor;
        if x == NONE_ID || x >= self.tree.len() {
            x = best;
        }
        let pp = self
            .tree
            .get(x)
            .parent()
            .and_then(|p| Some((p, self.tree.get(p).parent()?)));
        let Some((p, pp)) = pp else {
            // end of a pass: idle when it changed nothing, else pass again
            let unchanged = !self.sc.progress && !(best_cost < self.sc.pass_cost);
            self.sc = Shortcut {
                cursor: best,
                pass_cost: best_cost,
                progress: false,
                idle: unchanged,
            };
            return;
        };
        let (xp, ppp) = (*self.tree.get(x).pose(), *self.tree.get(pp).pose());
        let c = self.tree.get(pp).cost() + self.edge_cost(&ppp, &xp);
        if c < self.tree.get(x).cost()
            && self.world.edge_free(
                &self.limits,
                &EdgeQuery {
                    steering: self.config.steering,
                    from: &ppp,
                    to: &xp,
                    from_checked: !(pp == 0 && self.root_tight),
                    scope: Scope::Anywhere,
                },
            )
        {
            self.reparent(x, pp, c);
            self.sc.progress = true;
        } else {
            self.sc.cursor = p;
        }
    }

    /// The RRT* iteration proper.
    fn extend(&mut self) {
        self.iterations = self.iterations.saturating_add(1);
        let target = self.draw_target();
        let Some(near) = self.index.nearest(self.tree.nodes(), &self.metric, &target) else {
            return;
        };
        if self.tree.len() as usize >= self.tree.capacity() {
            self.rewire_existing(near.id);
            return;
        }
        let near_pose = *self.tree.get(near.id).pose();
        let new = space::steer(
            self.config.steering,
            self.config.max_step,
            &near_pose,
            &target,
            near.distance,
        );
        let Some(new) = Pose::try_new(new.translation, new.rotation) else {
            return;
        };
        let radius = self.radius();
        // every edge of this iteration ends at `new` and starts at a neighbour
        // (translation term <= radius) or at `near`
        let reach = (radius / self.metric.w_t).max(near_pose.translation.distance(new.translation));
        self.world.prepare(&self.limits, &new, reach);
        if !self.world.pose_free(&self.limits, &new, Scope::Prepared) {
            return;
        }
        self.nbrs.reset(self.neighbour_cap());
        self.index.within(
            self.tree.nodes(),
            &self.metric,
            &new,
            radius,
            &mut self.nbrs,
        );
        let Some((parent, cost)) = self.choose_parent(&new, Some(near)) else {
            return;
        };
        let Ok(id) = self.tree.push(Pose { ..new }, cost, parent) else {
            return;
        };
        self.index.insert(id, &new);
        self.index.grow(self.tree.nodes());
        self.consider_goal(id);
        self.ancestor_shortcut(id, reach);
        self.rewire_through(id);
        self.goal_edge(id);
    }

    /// The candidates (the neighbours, plus `near` when missing) in order
    /// of the cost they give `pose` (ties: lower id): the first with a free
    /// edge. Exact distances are computed only for the candidates that come
    /// up ([`Neighbours::cheapest_first`]), so the result is the one exact
    /// costs give.
    fn choose_parent(&mut self, pose: &Pose<R>, near: Option<Neighbour<R>>) -> Option<(NodeId, R)> {
        let query = Query {
            nodes: self.tree.nodes(),
            metric: &self.metric,
            pose,
        };
        if let Some(n) = near {
            // the nearest is always a candidate, even past the cap or radius
            self.nbrs.include(&query, n.id);
        }
        let tree = &self.tree;
        let edges = EdgeTo {
            world: &self.world,
            limits: &self.limits,
            steering: self.config.steering,
            root_tight: self.root_tight,
            to: pose,
        };
        let mut candidates = self.nbrs.cheapest_first(query, |id| tree.get(id).cost());
        let (kind, steering, metric) = (self.cost, self.config.steering, self.metric);
        if kind == Cost::Chord {
            return candidates.find(|&(id, _)| edges.from(id, tree.get(id).pose()));
        }
        // branch and bound: `cost + metric` is a lower bound of the true
        // cost (module `cost`), handed out in increasing order; once it is
        // no better than the best free candidate, none after it is either
        let mut best: Option<(NodeId, R)> = None;
        for (id, bound) in candidates {
            if best.is_some_and(|(_, b)| !(bound < b)) {
                break;
            }
            let from = tree.get(id).pose();
            let c = tree.get(id).cost() + edge_cost(kind, steering, &metric, from, pose);
            if best.is_none_or(|(_, b)| c < b) && edges.from(id, from) {
                best = Some((id, c));
            }
        }
        best
    }

    /// Moves every neighbour that `id` makes cheaper under `id`.
    /// `self.nbrs` holds `(neighbour, metric distance to id)`, exact or a
    /// lower bound.
    ///
    /// In (distance, id) order, each neighbour that is cheaper through `id`
    /// than its cost at that moment moves when its edge is free. Costs only
    /// fall while rewiring, so a neighbour not cheaper through `id` before
    /// the first move never is: the list first keeps those that are
    /// ([`Neighbours::keep_improving`]), then they move in that order.
    fn rewire_through(&mut self, id: NodeId) {
        let pose = *self.tree.get(id).pose();
        let base = self.tree.get(id).cost();
        let tree = &self.tree;
        let query = Query {
            nodes: tree.nodes(),
            metric: &self.metric,
            pose: &pose,
        };
        self.nbrs
            .keep_improving(&query, id, base, |c| tree.get(c).cost());
        for i in 0..self.nbrs.len() {
            let Some(&c) = self.nbrs.as_slice().get(i) else {
                break;
            };
            let to = *self.tree.get(c.id).pose();
            // `c.distance` is the metric from `c` to `id` (symmetric to the
            // bit), the chord cost; the motion cost is at least it, so the
            // list kept every neighbour that cost could improve
            let new_cost = match self.cost {
                Cost::Chord => base + c.distance,
                Cost::Motion => base + self.edge_cost(&pose, &to),
            };
            if !(new_cost < self.tree.get(c.id).cost()) {
                continue;
            }
            if self.edge_free(id, &pose, &to) {
                self.reparent(c.id, id, new_cost);
            }
        }
    }

    /// Hangs `x` on `parent` at cost `cost` (lower than its own) and keeps
    /// the best node current: `x` and its subtree are cheaper now, and any
    /// of them may be the best path's end.
    fn reparent(&mut self, x: NodeId, parent: NodeId, cost: R) {
        self.tree.reparent(x, parent, cost);
        self.consider_goal(x);
        self.propagate(x);
    }

    /// After `top`'s cost fell: recompute its subtree and watch the goal.
    fn propagate(&mut self, top: NodeId) {
        let (kind, steering, metric) = (self.cost, self.config.steering, self.metric);
        let goal = self.problem.goal;
        let tol = self.problem.goal_tolerance;
        let mut best = self.best.map(|b| (b, self.tree.get(b).cost()));
        let mut improved = false;
        self.tree.propagate(
            top,
            |a, b| edge_cost(kind, steering, &metric, a, b),
            |id, n| {
                if tol.contains(&goal, n.pose()) && best.is_none_or(|(_, c)| n.cost() < c) {
                    best = Some((id, n.cost()));
                    improved = true;
                }
            },
        );
        if improved && let Some((b, _)) = best {
            self.best = Some(b);
        }
        // the best node itself may sit in the subtree with a lower cost now
        // (its id is unchanged, so nothing else to do)
    }

    /// Full arena: choose-parent and rewiring for the existing node `x`.
    fn rewire_existing(&mut self, x: NodeId) {
        if x == 0 {
            return;
        }
        let pose = *self.tree.get(x).pose();
        let radius = self.radius();
        self.world
            .prepare(&self.limits, &pose, radius / self.metric.w_t);
        self.nbrs.reset(self.neighbour_cap());
        self.index.within(
            self.tree.nodes(),
            &self.metric,
            &pose,
            radius,
            &mut self.nbrs,
        );
        // drop x itself from the candidates
        self.nbrs.remove(x);
        // choose-parent without a `near` only makes distances exact, which
        // rewiring can use as they are: no copy of the list needed
        let old = self.tree.get(x).cost();
        if let Some((p, cost)) = self.choose_parent(&pose, None)
            && cost < old
            && Some(p) != self.tree.get(x).parent()
        {
            self.reparent(x, p, cost);
        }
        self.rewire_through(x);
    }
}

fn positive<R: Real>(x: R) -> bool {
    x > R::ZERO && x.is_finite()
}

/// Checks a node capacity: at least the start, at most
/// [`MAX_NODES`](crate::tree::MAX_NODES).
pub fn validate_capacity(capacity: usize) -> Result<(), ConfigError> {
    if capacity == 0 {
        return Err(ConfigError::ZeroCapacity);
    }
    if capacity > crate::tree::MAX_NODES {
        return Err(ConfigError::CapacityTooLarge);
    }
    Ok(())
}

impl<R: Real> Config<R> {
    /// The translation (m) within which the planner's neighbour queries look:
    /// `max(rewire radius, max_step) / w_t` (the shrinking radius never
    /// exceeds `max_step`). The grid index is laid out for it
    /// ([`Grid::new`](crate::nn::Grid::new)).
    pub fn neighbour_reach(&self) -> R {
        let r = match self.rewire {
            Rewire::Fixed(r) => r,
            Rewire::Shrinking { .. } => self.max_step,
        };
        r.max(self.max_step) / self.w_t
    }

    /// Checks the settings, the bounds they plan in, and the neighbour cap
    /// against a planner's scratch capacity `k` (its `K`), in that order;
    /// the first wrong input is the error. Builds nothing.
    pub fn validate(&self, bounds: &Bounds<R>, k: usize) -> Result<(), ConfigError> {
        use ConfigError as E;
        let c = self;
        if !(positive(c.max_step)) {
            return Err(E::MaxStepInvalid);
        }
        if !(c.goal_bias >= R::ZERO && c.goal_bias <= R::ONE) {
            return Err(E::GoalBiasInvalid);
        }
        if !positive(c.w_t) {
            return Err(E::TranslationWeightInvalid);
        }
        if !(c.w_r >= R::ZERO && c.w_r.is_finite()) {
            return Err(E::RotationWeightInvalid);
        }
        if !positive(c.edge_resolution) {
            return Err(E::EdgeResolutionInvalid);
        }
        let r = match c.rewire {
            Rewire::Fixed(r) => r,
            Rewire::Shrinking { gamma } => gamma,
        };
        if !(r >= R::ZERO && r.is_finite()) {
            return Err(E::RewireRadiusInvalid);
        }
        if c.max_neighbours == 0 || c.max_neighbours as usize > k {
            return Err(E::NeighbourCapInvalid);
        }
        let b = bounds;
        if !(b.min.is_finite() && b.max.is_finite()) {
            return Err(E::BoundsNotFinite);
        }
        if !(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z) {
            return Err(E::BoundsInverted);
        }
        // the longest possible edge (a helix is at most pi/2 its chord) must be
        // countable in u32 checks, and the diagonal itself finite; a fixed axis
        // admits poses `planar_tolerance` off the plane on either side, so the
        // box the poses can span is that much wider on each of the three axes
        let diag = b.diagonal() + b.planar_tolerance() * R::from_f64(6.0);
        if !diag.is_finite()
            || !((diag * R::FRAC_PI_2 / c.edge_resolution) < R::from_f64(slack::MAX_EDGE_CHECKS))
        {
            return Err(E::ResolutionTooFine);
        }
        // a coordinate is only known to its rounding, and the computed motion of
        // an edge wobbles by a few roundings of its coordinates (up to about
        // 7 eps |t| for a screw edge): a resolution near that checks noise, so
        // it must be at least `slack::rel` times the bounds' largest coordinate
        let far = [b.min, b.max].iter().fold(R::ZERO, |m, v| {
            m.max(v.x.abs()).max(v.y.abs()).max(v.z.abs())
        });
        if !(c.edge_resolution >= far * slack::rel::<R>()) {
            return Err(E::ResolutionTooFine);
        }
        Ok(())
    }
}

impl<R: Real> Problem<'_, R> {
    /// Checks the configuration ([`Config::validate`], with the planner's
    /// scratch capacity `k`), then the problem against it with its keep-out
    /// spheres as the world: what [`Planner::new`] checks besides the node
    /// capacity, in the same order. Builds nothing.
    pub fn validate(&self, config: &Config<R>, k: usize) -> Result<(), ConfigError> {
        self.validate_in(config, k, &SphereWorld::new(self.keep_out))
    }

    /// [`validate`](Self::validate) with `world` holding the constraints
    /// (what [`Planner::with_world`] checks): `keep_out` must then be empty,
    /// since the world, not the problem, holds every constraint.
    pub fn validate_in<W: World<R>>(
        &self,
        config: &Config<R>,
        k: usize,
        world: &W,
    ) -> Result<(), ConfigError> {
        use ConfigError as E;
        config.validate(&self.bounds, k)?;
        let b = &self.bounds;
        let t = &self.goal_tolerance;
        if !(t.translation >= R::ZERO
            && t.translation.is_finite()
            && t.rotation >= R::ZERO
            && t.rotation.is_finite())
        {
            return Err(E::GoalToleranceInvalid);
        }
        world.validate(&Limits::new(self.bounds, config.edge_resolution))?;
        let start =
            Pose::try_new(self.start.translation, self.start.rotation).ok_or(E::StartInvalid)?;
        let goal =
            Pose::try_new(self.goal.translation, self.goal.rotation).ok_or(E::GoalInvalid)?;
        let tol = b.planar_tolerance();
        if !b.contains(start.translation, tol) {
            return Err(E::StartOutOfBounds);
        }
        if !b.contains(goal.translation, tol) {
            return Err(E::GoalOutOfBounds);
        }
        world.check_ends(&start, &goal)?;
        if !world.is_valid(&start) {
            return Err(E::StartInCollision);
        }
        if !world.is_valid(&goal) {
            return Err(E::GoalInCollision);
        }
        if !b.admits_rotation(&start.rotation) || !b.admits_rotation(&goal.rotation) {
            return Err(E::NotPlanar);
        }
        Ok(())
    }
}
