//! The planner's promises, through its public API only: determinism (bits),
//! the best cost never rises and the tree stays consistent after every step,
//! a full arena is a status that keeps the best path, and the path outputs
//! (`path`, `dense_path`) with their errors.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, P64, Path64, Spec, check_path, check_tree, p64};
use dqrrt::{
    Bounds, Config, GoalTolerance, Linear, Node, PathError, Planner, Pose, Problem, Quat, Real,
    Rewire, Sphere, Steering, Vec3,
};
use scenario::Scenario;

fn load(name: &str) -> Scenario {
    let text = scenario::ALL
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The scenario's problem in precision `R` (zones owned by the caller).
fn problem_of<'a, R: Real>(sc: &Scenario, zones: &'a [Sphere<R>]) -> Problem<'a, R> {
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: zones,
    }
}

fn pose_bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(|x| x.to_bits_u64())
}

fn node_bits<R: Real>(n: &Node<R>) -> ([u64; 7], u64, Option<u32>) {
    (pose_bits(n.pose()), n.cost().to_bits_u64(), n.parent())
}

/// Everything observable after a run, as bits.
#[derive(Debug, PartialEq, Eq)]
struct Fingerprint {
    iterations: u32,
    nodes: u32,
    solved: bool,
    best_cost: u64,
    best_node: Option<u32>,
    first_solution_iteration: Option<u32>,
    path: Vec<[u64; 7]>,
    tree: Vec<([u64; 7], u64, Option<u32>)>,
}

fn fingerprint<R: Real>(p: &Planner<'_, R>) -> Fingerprint {
    let prog = p.progress();
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let _ = p.path(&mut path);
    Fingerprint {
        iterations: prog.iterations,
        nodes: prog.nodes,
        solved: prog.solved,
        best_cost: prog.best_cost.to_bits_u64(),
        best_node: p.best_node(),
        first_solution_iteration: p.first_solution_iteration(),
        path: path.iter().map(pose_bits).collect(),
        tree: p.nodes().iter().map(node_bits).collect(),
    }
}

/// Plans `iterations` on fresh storage pre-filled from another run (so that
/// leftovers in the slots cannot leak into the result unnoticed).
fn run_fingerprint<R: Real>(
    sc: &Scenario,
    steering: Steering,
    seed: u64,
    iterations: u32,
) -> Fingerprint {
    let zones = sc.spheres::<R>();
    let problem = problem_of(sc, &zones);
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    {
        // leave garbage from a different seed and steering in the storage
        let other = match steering {
            Steering::Screw => Steering::Decoupled,
            Steering::Decoupled => Steering::Screw,
        };
        let mut p: Planner<'_, R> =
            Planner::new(problem, sc.config(other, seed + 1000), &mut nodes, Linear)
                .unwrap_or_else(|e| panic!("{e}"));
        p.run(iterations / 2);
    }
    let mut p: Planner<'_, R> =
        Planner::new(problem, sc.config(steering, seed), &mut nodes, Linear)
            .unwrap_or_else(|e| panic!("{e}"));
    p.run(iterations);
    fingerprint(&p)
}

fn determinism<R: Real>() {
    for name in ["multi-obstacle-3d", "planar-2d"] {
        let sc = load(name);
        for steering in [Steering::Screw, Steering::Decoupled] {
            let n = 1500;
            let a = run_fingerprint::<R>(&sc, steering, 5, n);
            let b = run_fingerprint::<R>(&sc, steering, 5, n);
            assert!(
                a.solved,
                "{name} {steering:?}: want a solved run to compare paths"
            );
            assert!(
                a == b,
                "{name} {steering:?} {}: two runs differ",
                core::any::type_name::<R>()
            );
            let c = run_fingerprint::<R>(&sc, steering, 6, n);
            assert_ne!(
                a.tree, c.tree,
                "{name} {steering:?}: seeds 5 and 6 gave the same tree"
            );
            // the very first extension already differs
            assert_ne!(
                a.tree.get(1),
                c.tree.get(1),
                "{name} {steering:?}: seeds 5 and 6 agree on node 1"
            );
        }
    }
}

#[test]
fn same_seed_gives_bit_identical_results_f64() {
    determinism::<f64>();
}

#[test]
fn same_seed_gives_bit_identical_results_f32() {
    determinism::<f32>();
}

#[test]
fn step_run_and_reset_follow_the_same_stream() {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(Steering::Screw, 3);
    let n = 1200;
    let mut s1 = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut a: Planner<'_, f64> =
        Planner::new(problem, config, &mut s1, Linear).unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..n {
        a.step();
    }
    let fa = fingerprint(&a);
    let mut s2 = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut b: Planner<'_, f64> =
        Planner::new(problem, config, &mut s2, Linear).unwrap_or_else(|e| panic!("{e}"));
    b.run(300);
    b.run(0);
    b.run(n - 300);
    assert!(
        fa == fingerprint(&b),
        "run(n) in pieces differs from n steps"
    );
    // reset: the next steps repeat the first run
    b.run(500);
    b.reset();
    let p = b.progress();
    assert_eq!((p.iterations, p.nodes, p.solved), (0, 1, false));
    assert!(b.best_cost().is_none() && b.path_len().is_none());
    b.run(n);
    assert!(fa == fingerprint(&b), "after reset the run differs");
}

// ---------------------------------------------------------------------------
// Best cost never rises; the tree stays consistent
// ---------------------------------------------------------------------------

/// Goal-region membership from the definition, in f64 (no slack).
fn in_goal(spec: &Spec, p: &P64) -> bool {
    let full = 2.0 * checker::half_angle(p.q, spec.goal.q);
    checker::dist(p.t, spec.goal.t) <= spec.tol_translation && full <= spec.tol_rotation
}

/// The goal-region lower bound from its definition, in f64: the distance
/// to the translation ball plus the distance to the rotation ball (half
/// angles), each weighted.
fn to_goal(spec: &Spec, p: &P64) -> f64 {
    let dt = (checker::dist(p.t, spec.goal.t) - spec.tol_translation).max(0.0);
    let dr = (checker::half_angle(p.q, spec.goal.q) - spec.tol_rotation / 2.0).max(0.0);
    spec.w_t * dt + spec.w_r * dr
}

/// Steps the planner `steps` times and checks after each step: iterations
/// count up by one; stored poses never change and node costs never rise,
/// nodes being followed by pose when the step removed some (pruning and
/// reclaiming relabel the last node); the node count falls only by the
/// nodes the planner says it removed, and grows by at most
/// `dqrrt::planner::MAX_NODES_PER_STEP` (the new node, and the goal edge's corner and goal node); each
/// removed node was a leaf, and once solved, could not lie on a cheaper
/// path (cost plus the lower bound to the goal region at least the best
/// cost); a full arena stays full unless nodes were removed; the tree is
/// consistent (`check_tree`); the best cost never rises, a solved planner
/// stays solved, and the best node is the cheapest node in the goal region;
/// every `path_every` steps the path passes the checker. Returns how many
/// node costs fell and nodes were reparented (rewires and their
/// propagation) after the arena was full, in steps that removed nothing.
fn watch<R: Real>(
    p: &mut Planner<'_, R>,
    spec: &Spec,
    steps: u32,
    path_every: u32,
    tag: &str,
) -> (u32, u32) {
    let tol = spec.cost_rel_tol();
    let mut prev = p.progress();
    let mut prev_tree: Vec<Node<R>> = p.nodes().to_vec();
    let mut prev_removed = p.removed_nodes();
    let mut lowered_when_full = 0u32;
    let mut reparented_when_full = 0u32;
    for i in 1..=steps {
        let was_full = prev.full;
        let now = p.step();
        let at = format!("{tag}, step {i}");
        let removed_now = p.removed_nodes();
        let gone = (removed_now.0 - prev_removed.0) + (removed_now.1 - prev_removed.1);
        if !prev.solved {
            assert_eq!(removed_now.0, prev_removed.0, "{at}: pruned while unsolved");
        }
        assert_eq!(now.iterations, prev.iterations + 1, "{at}");
        assert!(
            now.nodes + gone >= prev.nodes
                && now.nodes + gone <= prev.nodes + dqrrt::planner::MAX_NODES_PER_STEP,
            "{at}: nodes {} -> {} with {gone} removed",
            prev.nodes,
            now.nodes
        );
        assert_eq!(now.nodes as usize, p.nodes().len(), "{at}");
        assert!(
            !(now.best_cost > prev.best_cost),
            "{at}: best cost rose {} -> {}",
            prev.best_cost,
            now.best_cost
        );
        assert!(now.solved || !prev.solved, "{at}: lost the solution");
        assert_eq!(now.solved, now.best_cost.is_finite(), "{at}");
        if was_full && gone == 0 {
            assert!(now.full, "{at}: a full arena became not full");
            assert_eq!(now.nodes, prev.nodes, "{at}: nodes added to a full arena");
        }
        let nodes = p.nodes();
        if gone == 0 {
            for (k, (old, new)) in prev_tree.iter().zip(nodes).enumerate() {
                assert_eq!(
                    pose_bits(old.pose()),
                    pose_bits(new.pose()),
                    "{at}: node {k} moved"
                );
                assert!(
                    !(new.cost() > old.cost()),
                    "{at}: node {k}'s cost rose {} -> {}",
                    old.cost(),
                    new.cost()
                );
                if was_full && new.cost() < old.cost() {
                    lowered_when_full += 1;
                }
                if was_full && new.parent() != old.parent() {
                    reparented_when_full += 1;
                }
            }
        } else {
            // follow the nodes by pose: each kept one keeps its pose and no
            // cost rises; what is left over was removed
            let mut by_pose: std::collections::HashMap<[u64; 7], Vec<usize>> =
                std::collections::HashMap::new();
            for (k, old) in prev_tree.iter().enumerate() {
                by_pose.entry(pose_bits(old.pose())).or_default().push(k);
            }
            let mut added = 0;
            for new in nodes {
                match by_pose.get_mut(&pose_bits(new.pose())).and_then(Vec::pop) {
                    Some(k) => assert!(
                        !(new.cost() > prev_tree[k].cost()),
                        "{at}: old node {k}'s cost rose"
                    ),
                    None => added += 1,
                }
            }
            assert!(
                added <= dqrrt::planner::MAX_NODES_PER_STEP as usize,
                "{at}: {added} nodes added"
            );
            let removed: Vec<usize> = by_pose.into_values().flatten().collect();
            assert_eq!(removed.len() as u32, gone, "{at}: removed nodes");
            for &k in &removed {
                assert!(k != 0, "{at}: the root was removed");
                // a leaf of the tree before the step (a subtree goes leaf by
                // leaf within one step: a parent may go with its children)
                let kids: Vec<usize> = (0..prev_tree.len())
                    .filter(|&c| prev_tree[c].parent() == Some(k as u32))
                    .collect();
                assert!(
                    kids.iter().all(|c| removed.contains(c)),
                    "{at}: old node {k} removed with children kept"
                );
                if prev.solved && removed_now.1 == prev_removed.1 {
                    let old = &prev_tree[k];
                    let promise = old.cost().to_f64() + to_goal(spec, &p64(old.pose()));
                    // (the planner's bound is computed in R: its rounding)
                    assert!(
                        promise >= prev.best_cost.to_f64() * (1.0 - tol),
                        "{at}: pruned old node {k} of promise {promise} < best {}",
                        prev.best_cost
                    );
                }
            }
        }
        check_tree(nodes, spec.w_t, spec.w_r, tol).unwrap_or_else(|e| panic!("{at}: {e}"));
        if let Some(b) = p.best_node() {
            let best = &nodes[b as usize];
            assert_eq!(
                best.cost().to_bits_u64(),
                now.best_cost.to_bits_u64(),
                "{at}"
            );
            assert!(
                in_goal(spec, &p64(best.pose()))
                    || p.problem()
                        .goal_tolerance
                        .contains(&p.problem().goal, best.pose()),
                "{at}: best node {b} is not in the goal region"
            );
            let cheapest = nodes
                .iter()
                .filter(|n| in_goal(spec, &p64(n.pose())))
                .map(|n| n.cost().to_f64())
                .fold(f64::INFINITY, f64::min);
            assert!(
                best.cost().to_f64() <= cheapest,
                "{at}: a goal node costs {cheapest} < best {}",
                best.cost()
            );
        }
        if now.solved && (i % path_every == 0 || i == steps) {
            let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
            let w = p.path(&mut path).unwrap_or_else(|e| panic!("{at}: {e}"));
            assert_eq!(w, path.len());
            check_path(
                spec,
                &path,
                Expect {
                    cost: Some(now.best_cost.to_f64()),
                    reaches_goal: true,
                },
            )
            .unwrap_or_else(|e| panic!("{at}: {e}"));
        }
        prev = now;
        prev_tree = nodes.to_vec();
        prev_removed = removed_now;
    }
    (lowered_when_full, reparented_when_full)
}

fn never_rises<R: Real>(name: &str, steering: Steering, rewire: Option<Rewire<R>>) {
    let sc = load(name);
    let zones = sc.spheres::<R>();
    let problem = problem_of(&sc, &zones);
    let mut config = sc.config::<R>(steering, 1);
    if let Some(r) = rewire {
        config.rewire = r;
    }
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, R> =
        Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
    let spec = Spec::new(&problem, &config);
    let tag = format!("{name} {steering:?} {}", core::any::type_name::<R>());
    watch(&mut p, &spec, sc.planner.max_iterations, 100, &tag);
    assert!(p.progress().solved, "{tag}: not solved");
    // the checks of steps that removed nodes did run
    assert!(p.removed_nodes().0 > 0, "{tag}: nothing was pruned");
}

#[test]
fn best_cost_never_rises_and_tree_stays_consistent_screw() {
    never_rises::<f64>("multi-obstacle-3d", Steering::Screw, None);
}

#[test]
fn best_cost_never_rises_and_tree_stays_consistent_decoupled() {
    never_rises::<f64>("multi-obstacle-3d", Steering::Decoupled, None);
}

#[test]
fn best_cost_never_rises_and_tree_stays_consistent_f32_planar() {
    never_rises::<f32>("planar-2d", Steering::Screw, None);
}

#[test]
fn best_cost_never_rises_with_the_shrinking_radius() {
    never_rises::<f64>(
        "rendezvous-hold-point",
        Steering::Screw,
        Some(Rewire::Shrinking { gamma: 60.0 }),
    );
}

/// The cost given to a new node must be its parent's cost plus the metric
/// of the edge to the *new* (steered) pose, also when the nearest node lies
/// outside the rewire radius (a radius below `max_step`, as the shrinking
/// radius always is at first: `ln 1 = 0`).
#[test]
fn new_node_cost_is_parent_cost_plus_edge_when_the_radius_is_small() {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let mut wrong = Vec::new();
    for rewire in [
        Rewire::Shrinking { gamma: 60.0 },
        Rewire::Fixed(2.0),
        Rewire::Fixed(20.0),
    ] {
        for steering in [Steering::Screw, Steering::Decoupled] {
            let config = Config {
                rewire,
                ..sc.config::<f64>(steering, 1)
            };
            let mut nodes = vec![Node::<f64>::EMPTY; 64];
            let mut p: Planner<'_, f64> =
                Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
            while p.progress().nodes < 2 {
                p.step();
            }
            let n = p.nodes();
            let edge = checker::metric(1.0, 10.0, &p64(n[0].pose()), &p64(n[1].pose()));
            if !((n[1].cost() - edge).abs() <= 1e-9 * edge) {
                wrong.push(format!(
                    "{rewire:?} {steering:?}: node 1 (child of the root) has cost {} but its edge is {edge}",
                    n[1].cost()
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

// ---------------------------------------------------------------------------
// Full arena
// ---------------------------------------------------------------------------

/// An open 40 m box with one zone between start and goal: solvable with a
/// few dozen nodes.
fn small_problem(zones: &[Sphere<f64>]) -> Problem<'_, f64> {
    Problem {
        bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(40.0, 40.0, 40.0)),
        start: Pose {
            translation: Vec3::new(5.0, 5.0, 5.0),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: Vec3::new(35.0, 35.0, 35.0),
            rotation: Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1.0),
        },
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.05,
        },
        keep_out: zones,
    }
}

const SMALL_ZONES: [Sphere<f64>; 1] = [Sphere {
    center: Vec3::new(20.0, 20.0, 20.0),
    radius: 6.0,
}];

#[test]
fn full_arena_is_a_status_that_keeps_the_best_path() {
    let problem = small_problem(&SMALL_ZONES);
    for steering in [Steering::Screw, Steering::Decoupled] {
        let config = Config {
            goal_bias: 0.2,
            steering,
            seed: 4,
            ..Config::scenario_defaults()
        };
        let spec = Spec::new(&problem, &config);
        let mut nodes = [Node::<f64>::EMPTY; 50];
        let mut p: Planner<'_, f64> =
            Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
        // the rewire-only mode of a full solved arena: pruning would free
        // slots (its own tests are in planner_memory.rs)
        p.set_pruning(false);
        let tag = format!("50-node arena {steering:?}");
        // fill it, checking every step on the way
        let mut steps = 0;
        while !p.progress().full {
            watch(&mut p, &spec, 1, 1, &tag);
            steps += 1;
            assert!(steps < 10_000, "{tag}: never filled");
        }
        let at_full = p.progress();
        assert_eq!(at_full.nodes, 50, "{tag}");
        assert!(
            at_full.solved,
            "{tag}: not solved when full (pick another seed)"
        );
        // no panic, still full, still solved, best cost never rises, the
        // path passes the checker every 50 steps, the tree stays consistent
        let (lowered, reparented) = watch(&mut p, &spec, 3000, 50, &tag);
        let end = p.progress();
        assert!(end.full && end.solved && end.nodes == 50, "{tag}: {end:?}");
        assert_eq!(end.iterations, at_full.iterations + 3000);
        eprintln!(
            "{tag}: full after {steps} iterations at cost {:.4}; 3000 more: cost {:.4}, \
             {reparented} reparentings, {lowered} node costs lowered",
            at_full.best_cost, end.best_cost
        );
    }
}

#[test]
fn full_arena_still_rewires() {
    // 500 nodes of the multi-obstacle scene fill in ~530 iterations; the
    // "rewire only" mode must then still move nodes to cheaper parents
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(Steering::Screw, 1);
    let spec = Spec::new(&problem, &config);
    let mut nodes = vec![Node::<f64>::EMPTY; 500];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
    // rewire only: without pruning a full solved arena stays full
    p.set_pruning(false);
    while !p.progress().full {
        p.step();
    }
    let (lowered, reparented) = watch(&mut p, &spec, 2000, 100, "500-node arena");
    eprintln!("500-node arena: {reparented} reparentings, {lowered} node costs lowered after full");
    assert!(
        reparented > 0 && lowered >= reparented,
        "no rewiring once full"
    );
}

#[test]
fn capacity_one_never_grows_and_never_panics() {
    let problem = small_problem(&SMALL_ZONES);
    let mut nodes = [Node::<f64>::EMPTY; 1];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, Config::scenario_defaults(), &mut nodes, Linear)
            .unwrap_or_else(|e| panic!("{e}"));
    assert!(p.progress().full);
    let end = p.run(500);
    assert_eq!(
        (end.iterations, end.nodes, end.solved, end.full),
        (500, 1, false, true)
    );
    assert_eq!(p.path(&mut [Pose::IDENTITY; 4]), Err(PathError::NoSolution));
}

#[test]
fn start_inside_the_goal_region_is_solved_at_iteration_zero() {
    let zones: [Sphere<f64>; 0] = [];
    let mut problem = small_problem(&zones);
    problem.goal = Pose {
        translation: problem.start.translation + Vec3::new(0.5, 0.0, 0.0),
        rotation: Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.04),
    };
    let mut nodes = [Node::<f64>::EMPTY; 16];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, Config::scenario_defaults(), &mut nodes, Linear)
            .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(p.first_solution_iteration(), Some(0));
    assert_eq!(p.best_cost(), Some(0.0));
    let mut out = [Pose::IDENTITY; 1];
    assert_eq!(p.path(&mut out), Ok(1));
    assert_eq!(pose_bits(&out[0]), pose_bits(&problem.start));
    p.run(100);
    assert_eq!(p.best_cost(), Some(0.0), "nothing beats the start itself");
}

// ---------------------------------------------------------------------------
// Path output
// ---------------------------------------------------------------------------

const SENTINEL: Pose<f64> = Pose {
    translation: Vec3::new(-7.0, -7.0, -7.0),
    rotation: Quat::new(0.0, 1.0, 0.0, 0.0),
};

/// A solved planner on the multi-obstacle scene.
fn with_solved<R>(steering: Steering, f: impl FnOnce(&Planner<'_, f64>, &Spec) -> R) -> R {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(steering, 2);
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
    p.run(sc.planner.max_iterations);
    assert!(p.progress().solved);
    let spec = Spec::new(&problem, &config);
    f(&p, &spec)
}

/// The best node's ancestry, root first, read from `nodes()` (independent of
/// `path_len` / `path`).
fn ancestry(p: &Planner<'_, f64>) -> Vec<u32> {
    let nodes = p.nodes();
    let mut c = p.best_node().unwrap_or_else(|| panic!("unsolved"));
    let mut ids = vec![c];
    while let Some(q) = nodes[c as usize].parent() {
        ids.push(q);
        c = q;
        assert!(ids.len() <= nodes.len(), "cycle");
    }
    ids.reverse();
    ids
}

#[test]
fn path_reports_the_needed_length_and_copies_the_node_poses() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        with_solved(steering, |p, spec| {
            let ids = ancestry(p);
            let needed = ids.len();
            assert_eq!(p.path_len(), Some(needed));
            for short in [0, 1, needed - 1] {
                let mut buf = vec![SENTINEL; short];
                assert_eq!(
                    p.path(&mut buf),
                    Err(PathError::BufferTooSmall { needed }),
                    "len {short}"
                );
                assert!(
                    buf.iter().all(|x| *x == SENTINEL),
                    "a failed path() wrote into the buffer"
                );
            }
            let mut buf = vec![SENTINEL; needed + 3];
            assert_eq!(p.path(&mut buf), Ok(needed));
            for (k, id) in ids.iter().enumerate() {
                assert_eq!(
                    pose_bits(&buf[k]),
                    pose_bits(p.nodes()[*id as usize].pose()),
                    "pose {k}"
                );
            }
            assert!(
                buf[needed..].iter().all(|x| *x == SENTINEL),
                "path() wrote past its length"
            );
            assert_eq!(pose_bits(&buf[0]), pose_bits(&p.problem().start));
            let cost = p.best_cost().unwrap_or(f64::NAN);
            check_path(
                spec,
                &buf[..needed],
                Expect {
                    cost: Some(cost),
                    reaches_goal: true,
                },
            )
            .unwrap_or_else(|e| panic!("{e}"));
        });
    }
}

#[test]
fn dense_path_respects_the_spacing_and_lies_on_the_edges() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        with_solved(steering, |p, spec| {
            let mut nodes_path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
            let _ = p.path(&mut nodes_path);
            for spacing in [0.05, 0.5, 1.0, 3.0, 7.9, 1000.0] {
                let tag = format!("{steering:?} spacing {spacing}");
                let needed = p
                    .dense_path_len(spacing)
                    .unwrap_or_else(|e| panic!("{tag}: {e}"));
                assert!(needed >= nodes_path.len(), "{tag}");
                let mut short = vec![SENTINEL; needed - 1];
                assert_eq!(
                    p.dense_path(spacing, &mut short),
                    Err(PathError::BufferTooSmall { needed }),
                    "{tag}"
                );
                assert!(
                    short.iter().all(|x| *x == SENTINEL),
                    "{tag}: a failed dense_path() wrote"
                );
                let mut dense = vec![SENTINEL; needed + 2];
                assert_eq!(p.dense_path(spacing, &mut dense), Ok(needed), "{tag}");
                assert!(
                    dense[needed..].iter().all(|x| *x == SENTINEL),
                    "{tag}: wrote past its length"
                );
                let dense = &dense[..needed];
                // starts at the start, ends at the goal node
                assert_eq!(pose_bits(&dense[0]), pose_bits(&p.problem().start), "{tag}");
                let best = p.nodes()[p.best_node().unwrap_or(0) as usize].pose();
                assert_eq!(pose_bits(&dense[needed - 1]), pose_bits(best), "{tag}");
                // consecutive translations at most `spacing` apart
                for (k, w) in dense.windows(2).enumerate() {
                    let d = w[0].translation.distance(w[1].translation);
                    assert!(
                        d <= spacing * (1.0 + 1e-9) + 1e-9,
                        "{tag}: poses {k}, {} are {d} m apart",
                        k + 1
                    );
                }
                // every node appears, in order; between two nodes the dense
                // poses lie on that edge: their sub-edges add up to its length
                let mut j = 0;
                for (k, w) in nodes_path.windows(2).enumerate() {
                    while pose_bits(&dense[j]) != pose_bits(&w[0]) {
                        j += 1;
                        assert!(j < needed, "{tag}: node {k} missing from the dense path");
                    }
                    let start_j = j;
                    let mut sub = 0.0;
                    while pose_bits(&dense[j]) != pose_bits(&w[1]) {
                        let flip = dense[j].rotation.dot(dense[j + 1].rotation) < 0.0;
                        sub += Path64::new(steering, &p64(&dense[j]), &p64(&dense[j + 1]), flip)
                            .length();
                        j += 1;
                        assert!(
                            j < needed,
                            "{tag}: node {} missing from the dense path",
                            k + 1
                        );
                    }
                    let flip = w[0].rotation.dot(w[1].rotation) < 0.0;
                    let whole = Path64::new(steering, &p64(&w[0]), &p64(&w[1]), flip).length();
                    assert!(
                        (sub - whole).abs() <= 1e-9 * (1.0 + whole),
                        "{tag}: edge {k}: dense sub-edges ({} of them) add up to {sub}, the edge is {whole}",
                        j - start_j
                    );
                    // as many pieces as the spacing asks for, no more
                    let pieces = j - start_j;
                    assert!(
                        pieces as f64 <= (whole / spacing).ceil().max(1.0),
                        "{tag}: edge {k}: {pieces} pieces"
                    );
                }
                assert_eq!(j, needed - 1, "{tag}");
                check_path(
                    spec,
                    dense,
                    Expect {
                        cost: None,
                        reaches_goal: true,
                    },
                )
                .unwrap_or_else(|e| panic!("{tag}: {e}"));
            }
        });
    }
}

#[test]
fn path_outputs_before_a_solution_and_with_a_bad_spacing() {
    let problem = small_problem(&SMALL_ZONES);
    let mut nodes = [Node::<f64>::EMPTY; 64];
    let p: Planner<'_, f64> =
        Planner::new(problem, Config::scenario_defaults(), &mut nodes, Linear)
            .unwrap_or_else(|e| panic!("{e}"));
    let mut buf = [SENTINEL; 8];
    assert_eq!(p.path_len(), None);
    assert_eq!(p.best_cost(), None);
    assert_eq!(p.progress().best_cost, f64::INFINITY);
    assert_eq!(p.path(&mut buf), Err(PathError::NoSolution));
    assert_eq!(p.dense_path(1.0, &mut buf), Err(PathError::NoSolution));
    assert_eq!(p.dense_path_len(1.0), Err(PathError::NoSolution));
    assert!(buf.iter().all(|x| *x == SENTINEL));
    with_solved(Steering::Screw, |p, _| {
        let mut buf = vec![SENTINEL; 100_000];
        for s in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, -f64::INFINITY] {
            assert_eq!(p.dense_path_len(s), Err(PathError::SpacingInvalid), "{s}");
            assert_eq!(
                p.dense_path(s, &mut buf),
                Err(PathError::SpacingInvalid),
                "{s}"
            );
        }
        assert!(buf.iter().all(|x| *x == SENTINEL));
    });
}
