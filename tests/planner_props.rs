//! Planner properties on random small problems (proptest), in both
//! precisions and both steerings:
//! - every returned path passes the independent re-check of
//!   `fuzz/src/check.rs` (fine re-sampling with the pose math, tests in f64);
//! - the best cost never rises, step by step or across `run` chunks;
//! - the tree stays consistent: each node's cost is bit for bit its parent's
//!   cost plus the metric of the edge, no cycles, every node reaches the root;
//! - determinism: two planners on the same inputs give the same bits, and a
//!   reset repeats the run;
//! - the grid index and the linear scan give the same tree and path, bit
//!   for bit (both are exact, with the same tie rule).
//!
//! Problems are built from uniform fractions, so nothing is filtered away:
//! zones that would contain the start or goal are dropped.

#[path = "../fuzz/src/check.rs"]
mod check;

use check::{PathSpec, check_path, check_tree};
use dqrrt::nn::Grid;
use dqrrt::{
    Bounds, Config, GoalTolerance, Linear, Node, Planner, Pose, Problem, Quat, Real, Rewire,
    Sphere, Steering, Vec3,
};
use proptest::prelude::*;

/// The planner's neighbour scratch in these tests.
const K: usize = 16;
type P<'a, R> = Planner<'a, R, Linear, K>;

/// A random problem and configuration, as drawn (f64, fractions).
#[derive(Clone, Debug)]
struct Case {
    planar: bool,
    origin: [f64; 3],
    extent: [f64; 3],
    start: ([f64; 3], [f64; 3]),
    goal: ([f64; 3], [f64; 3]),
    zones: Vec<([f64; 3], f64)>,
    tol: (f64, f64),
    max_step: f64,
    goal_bias: f64,
    w_t: f64,
    w_r: f64,
    resolution: f64,
    rewire: (bool, f64),
    max_neighbours: u32,
    seed: u64,
    decoupled: bool,
    capacity: usize,
    iterations: u32,
    /// The anytime steps off (informed sampling, goal edge, ancestor
    /// shortcut): plain RRT* with the best-path shortcut, whose trees grow
    /// larger and fill their arenas more often.
    plain: bool,
}

fn unit3() -> impl Strategy<Value = [f64; 3]> {
    (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0).prop_map(|(a, b, c)| [a, b, c])
}

prop_compose! {
    fn case()(
        planar in prop::bool::weighted(0.25),
        origin in (-50.0f64..50.0, -50.0f64..50.0, -50.0f64..50.0),
        extent in (4.0f64..40.0, 4.0f64..40.0, 4.0f64..40.0),
        start in (unit3(), unit3()),
        goal in (unit3(), unit3()),
        zones in prop::collection::vec((unit3(), 0.0f64..1.0), 0..8),
        tol in (0.2f64..3.0, 0.05f64..3.2),
        max_step in 1.0f64..10.0,
        goal_bias in 0.0f64..0.3,
        w_t in 0.5f64..2.0,
        w_r in 0.0f64..5.0,
        resolution in 0.1f64..1.0,
        rewire in (any::<bool>(), 0.0f64..15.0),
        max_neighbours in 1u32..=K as u32,
        seed in any::<u64>(),
        decoupled in any::<bool>(),
        capacity in 4usize..=96,
        iterations in 0u32..=250,
        plain in any::<bool>(),
    ) -> Case {
        Case {
            planar,
            origin: [origin.0, origin.1, origin.2],
            extent: [extent.0, extent.1, extent.2],
            start, goal, zones, tol, max_step, goal_bias, w_t, w_r, resolution, rewire,
            max_neighbours, seed, decoupled, capacity, iterations, plain,
        }
    }
}

/// A uniform rotation from three fractions (Shoemake), or a rotation about z
/// for planar problems.
fn rotation(u: [f64; 3], planar: bool) -> [f64; 4] {
    use std::f64::consts::TAU;
    if planar {
        let h = 0.5 * TAU * (u[0] - 0.5);
        [h.cos(), 0.0, 0.0, h.sin()]
    } else {
        let (r1, r2) = ((1.0 - u[0]).sqrt(), u[0].sqrt());
        let (a, b) = (TAU * u[1], TAU * u[2]);
        [r2 * b.cos(), r1 * a.sin(), r1 * a.cos(), r2 * b.sin()]
    }
}

/// The problem's parts in precision `R`.
struct Built<R> {
    plain: bool,
    bounds: Bounds<R>,
    start: Pose<R>,
    goal: Pose<R>,
    tol: GoalTolerance<R>,
    zones: Vec<Sphere<R>>,
    config: Config<R>,
}

fn build<R: Real>(c: &Case) -> Built<R> {
    let f = R::from_f64;
    let mut ext = c.extent;
    if c.planar {
        ext[2] = 0.0;
    }
    let at = |u: [f64; 3]| [0, 1, 2].map(|i| c.origin[i] + u[i] * ext[i]);
    let pose = |(u, r): ([f64; 3], [f64; 3])| {
        let t = at(u);
        let q = rotation(r, c.planar);
        Pose {
            translation: Vec3::new(f(t[0]), f(t[1]), f(t[2])),
            rotation: Quat::new(f(q[0]), f(q[1]), f(q[2]), f(q[3])),
        }
    };
    let (start, goal) = (pose(c.start), pose(c.goal));
    let min_ext = ext
        .iter()
        .copied()
        .filter(|&e| e > 0.0)
        .fold(f64::INFINITY, f64::min);
    let mut zones = Vec::new();
    for (u, r) in &c.zones {
        let centre = at(*u);
        let radius = 0.2 + r * 0.25 * min_ext;
        let clear = |p: &Pose<R>| {
            let t = [p.translation.x, p.translation.y, p.translation.z].map(Real::to_f64);
            let d = (0..3)
                .map(|i| (t[i] - centre[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            d > radius * 1.001
        };
        if clear(&start) && clear(&goal) {
            zones.push(Sphere {
                center: Vec3::new(f(centre[0]), f(centre[1]), f(centre[2])),
                radius: f(radius),
            });
        }
    }
    let lo = c.origin;
    let hi = [0, 1, 2].map(|i| c.origin[i] + ext[i]);
    Built {
        plain: c.plain,
        bounds: Bounds::new(
            Vec3::new(f(lo[0]), f(lo[1]), f(lo[2])),
            Vec3::new(f(hi[0]), f(hi[1]), f(hi[2])),
        ),
        start,
        goal,
        tol: GoalTolerance {
            translation: f(c.tol.0),
            rotation: f(c.tol.1),
        },
        zones,
        config: Config {
            max_step: f(c.max_step),
            goal_bias: f(c.goal_bias),
            w_t: f(c.w_t),
            w_r: f(c.w_r),
            edge_resolution: f(c.resolution),
            rewire: if c.rewire.0 {
                Rewire::Fixed(f(c.rewire.1))
            } else {
                Rewire::Shrinking {
                    gamma: f(c.rewire.1),
                }
            },
            max_neighbours: c.max_neighbours,
            seed: c.seed,
            steering: if c.decoupled {
                Steering::Decoupled
            } else {
                Steering::Screw
            },
        },
    }
}

impl<R: Real> Built<R> {
    fn problem(&self) -> Problem<'_, R> {
        Problem {
            bounds: self.bounds,
            start: self.start,
            goal: self.goal,
            goal_tolerance: self.tol,
            keep_out: &self.zones,
        }
    }

    fn planner<'a>(&'a self, nodes: &'a mut [Node<R>]) -> P<'a, R> {
        match P::new(self.problem(), self.config, nodes, Linear) {
            Ok(mut p) => {
                if self.plain {
                    p.set_informed_sampling(false);
                    p.set_goal_edge(false);
                    p.set_ancestor_shortcut(false);
                }
                p
            }
            Err(e) => panic!("a generated problem was rejected: {e:?}"),
        }
    }
}

fn spec<'a, R: Real>(p: &P<'a, R>, zones: &'a [Sphere<R>]) -> PathSpec<'a, R> {
    let pr = p.problem();
    PathSpec {
        bounds: pr.bounds,
        spheres: zones,
        steering: p.config().steering,
        resolution: p.config().edge_resolution,
        start: pr.start,
        goal: pr.goal,
        tolerance: pr.goal_tolerance,
    }
}

fn path_of<R: Real>(p: &P<'_, R>) -> Option<Vec<Pose<R>>> {
    let n = p.path_len()?;
    let mut out = vec![Pose::IDENTITY; n];
    assert_eq!(p.path(&mut out), Ok(n));
    Some(out)
}

/// The bits of a tree: pose, cost and parent of every node.
fn tree_bits<R: Real>(nodes: &[Node<R>]) -> Vec<(Vec<u64>, u64, Option<u32>)> {
    nodes
        .iter()
        .map(|n| {
            let p = n.pose();
            let mut b: Vec<u64> = [p.translation.x, p.translation.y, p.translation.z]
                .map(R::to_bits_u64)
                .to_vec();
            b.extend(p.rotation.to_array().map(R::to_bits_u64));
            (b, n.cost().to_bits_u64(), n.parent())
        })
        .collect()
}

fn paths_recheck<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let mut nodes = vec![Node::<R>::EMPTY; c.capacity];
    let mut p = b.planner(&mut nodes);
    // check the path every time it changes, not only at the end
    let mut last = None;
    for _ in 0..c.iterations {
        let pr = p.step();
        if pr.solved && last != Some(pr.best_cost.to_bits_u64()) {
            last = Some(pr.best_cost.to_bits_u64());
            let path = path_of(&p).ok_or_else(|| TestCaseError::fail("solved without a path"))?;
            if let Err(v) = check_path(&spec(&p, &b.zones), &path) {
                return Err(TestCaseError::fail(format!(
                    "path fails the re-check: {v:?}"
                )));
            }
        }
    }
    Ok(())
}

fn cost_never_rises<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let mut nodes = vec![Node::<R>::EMPTY; c.capacity];
    let mut p = b.planner(&mut nodes);
    let mut best = p.progress().best_cost;
    for i in 0..c.iterations {
        // alternate single steps and small run() chunks
        let pr = if i % 3 == 0 { p.run(3) } else { p.step() };
        prop_assert!(
            !(pr.best_cost > best),
            "best cost rose from {:?} to {:?}",
            best.to_f64(),
            pr.best_cost.to_f64()
        );
        prop_assert!(!pr.best_cost.is_nan());
        prop_assert_eq!(pr.best_cost.is_finite(), pr.solved);
        best = pr.best_cost;
    }
    Ok(())
}

fn tree_consistent<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let mut nodes = vec![Node::<R>::EMPTY; c.capacity];
    let mut p = b.planner(&mut nodes);
    let metric = b.config.metric();
    for i in 0..c.iterations {
        p.step();
        if i % 10 == 9 || i + 1 == c.iterations {
            if let Err(v) = check_tree(p.nodes(), &metric) {
                return Err(TestCaseError::fail(format!("after {} steps: {v:?}", i + 1)));
            }
            // the reported best node is in the goal region with the reported cost
            if let Some(id) = p.best_node() {
                let n = p
                    .nodes()
                    .get(id as usize)
                    .ok_or_else(|| TestCaseError::fail("best node id out of range"))?;
                prop_assert_eq!(Some(n.cost()), p.best_cost());
                prop_assert!(b.tol.contains(&p.problem().goal, n.pose()));
            }
        }
    }
    Ok(())
}

fn deterministic<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let (mut n1, mut n2) = (
        vec![Node::<R>::EMPTY; c.capacity],
        vec![Node::<R>::EMPTY; c.capacity],
    );
    let mut p1 = b.planner(&mut n1);
    let mut p2 = b.planner(&mut n2);
    let r1 = p1.run(c.iterations);
    for _ in 0..c.iterations {
        p2.step();
    }
    let r2 = p2.progress();
    prop_assert_eq!(r1.best_cost.to_bits_u64(), r2.best_cost.to_bits_u64());
    prop_assert_eq!(
        (r1.iterations, r1.nodes, r1.solved),
        (r2.iterations, r2.nodes, r2.solved)
    );
    prop_assert_eq!(tree_bits(p1.nodes()), tree_bits(p2.nodes()));
    let bits = tree_bits(p1.nodes());
    p1.reset();
    p1.run(c.iterations);
    prop_assert_eq!(
        tree_bits(p1.nodes()),
        bits,
        "a reset did not repeat the run"
    );
    Ok(())
}

/// 64 cases per property unless `PROPTEST_CASES` says otherwise.
fn grid_agrees<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let mut n1 = vec![Node::<R>::EMPTY; c.capacity];
    let mut p1 = b.planner(&mut n1);
    let mut n2 = vec![Node::<R>::EMPTY; c.capacity];
    let mut words =
        vec![0u32; Grid::required_words(&b.bounds, b.config.neighbour_reach(), c.capacity)];
    let grid = Grid::from_block(b.config.neighbour_reach(), c.capacity, &mut words)
        .map_err(|e| TestCaseError::fail(format!("grid storage: {e:?}")))?;
    let mut p2 = Planner::<R, Grid<'_, R>, K>::new(b.problem(), b.config, &mut n2, grid)
        .map_err(|e| TestCaseError::fail(format!("rejected with the grid: {e:?}")))?;
    if b.plain {
        p2.set_informed_sampling(false);
        p2.set_goal_edge(false);
        p2.set_ancestor_shortcut(false);
    }
    for i in 0..c.iterations {
        let (r1, r2) = (p1.step(), p2.step());
        prop_assert_eq!(
            r1.best_cost.to_bits_u64(),
            r2.best_cost.to_bits_u64(),
            "step {}",
            i
        );
        prop_assert_eq!((r1.nodes, r1.solved), (r2.nodes, r2.solved), "step {}", i);
    }
    prop_assert_eq!(
        tree_bits(p1.nodes()),
        tree_bits(p2.nodes()),
        "grid and linear trees differ"
    );
    prop_assert_eq!(p1.best_node(), p2.best_node());
    Ok(())
}

fn config() -> ProptestConfig {
    let d = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_some() {
        d
    } else {
        ProptestConfig { cases: 64, ..d }
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn returned_paths_pass_the_independent_recheck(c in case(), f32 in any::<bool>()) {
        if f32 { paths_recheck::<f32>(&c)? } else { paths_recheck::<f64>(&c)? }
    }

    #[test]
    fn best_cost_never_rises(c in case(), f32 in any::<bool>()) {
        if f32 { cost_never_rises::<f32>(&c)? } else { cost_never_rises::<f64>(&c)? }
    }

    #[test]
    fn tree_stays_consistent(c in case(), f32 in any::<bool>()) {
        if f32 { tree_consistent::<f32>(&c)? } else { tree_consistent::<f64>(&c)? }
    }

    #[test]
    fn grid_and_linear_give_the_same_bits(c in case(), f32 in any::<bool>()) {
        if f32 { grid_agrees::<f32>(&c)? } else { grid_agrees::<f64>(&c)? }
    }

    #[test]
    fn same_inputs_give_the_same_bits(c in case(), f32 in any::<bool>()) {
        if f32 { deterministic::<f32>(&c)? } else { deterministic::<f64>(&c)? }
    }
}

/// The properties above are only as good as the cases: this draws 200 cases
/// from the same strategy (deterministic runner) and checks that enough of
/// them exercise what the properties talk about: solved with a path of at
/// least 3 poses (an edge was re-checked through an intermediate node), a
/// full arena at some step (rewire-only iterations), keep-out zones present, a best cost
/// that improved after the first solution.
#[test]
fn the_random_cases_exercise_the_properties() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let (mut solved, mut long_path, mut full, mut zoned, mut improved) = (0, 0, 0, 0, 0);
    for _ in 0..200 {
        let c = case()
            .new_tree(&mut runner)
            .map(|t| t.current())
            .unwrap_or_else(|e| panic!("{e}"));
        let b = build::<f64>(&c);
        let mut nodes = vec![Node::<f64>::EMPTY; c.capacity];
        let mut p = b.planner(&mut nodes);
        let mut first = None;
        let mut was_full = false;
        for _ in 0..c.iterations {
            let pr = p.step();
            if pr.solved && first.is_none() {
                first = Some(pr.best_cost);
            }
            // pruning may free slots of a full arena again: count the cases
            // that were full at some step
            was_full |= pr.full;
        }
        let pr = p.progress();
        solved += usize::from(pr.solved);
        long_path += usize::from(p.path_len().is_some_and(|n| n >= 3));
        full += usize::from(was_full);
        zoned += usize::from(!b.zones.is_empty());
        improved += usize::from(first.is_some_and(|f| pr.best_cost < f));
    }
    eprintln!(
        "of 200: solved {solved}, path >= 3 poses {long_path}, full {full}, with zones {zoned}, improved {improved}"
    );
    assert!(solved >= 40 && long_path >= 20 && full >= 20 && zoned >= 100 && improved >= 10);
}
