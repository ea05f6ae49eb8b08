//! Slot reuse in the node arena, through the public API: a full arena
//! without a path keeps exploring (reclaiming) and solves the case,
//! clutter-300 at 1,500 nodes with seed 5; a full solved arena frees slots
//! (pruning) and keeps improving; the grid and the scan give the same bits
//! while nodes are removed; with both off the tree only grows. The 20-seed
//! table at 1,000, 1,200 and 1,500 nodes runs behind the `_slow` feature.
//! Every path goes through the independent checker.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Spec, check_path, check_tree};
use dqrrt::{
    Config, Grid, Linear, NearestIndex, Node, Planner, Pose, Problem, Real, Sphere, Steering,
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

/// The best path, which must pass the checker with the reported cost, and
/// the tree, which must be consistent.
fn check_solution<R: Real, I: NearestIndex<R>>(
    p: &Planner<'_, R, I>,
    problem: &Problem<'_, R>,
    config: &Config<R>,
    tag: &str,
) {
    let spec = Spec::new(problem, config);
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let w = p.path(&mut path).unwrap_or_else(|e| panic!("{tag}: {e}"));
    assert_eq!(w, path.len(), "{tag}");
    let cost = p.best_cost().map(|c| c.to_f64());
    check_path(
        &spec,
        &path,
        Expect {
            cost,
            reaches_goal: true,
        },
    )
    .unwrap_or_else(|e| panic!("{tag}: path fails the checker: {e}"));
    check_tree(p.nodes(), spec.w_t, spec.w_r, spec.cost_rel_tol())
        .unwrap_or_else(|e| panic!("{tag}: tree: {e}"));
}

/// The planner's grid storage for a scenario at `capacity` nodes.
fn grid_words(sc: &Scenario, steering: Steering, capacity: usize) -> Vec<u32> {
    let config = sc.config::<f64>(steering, 1);
    let (bounds, ..) = sc.parts::<f64>();
    vec![0u32; Grid::<f64>::required_words(&bounds, config.neighbour_reach(), capacity)]
}

/// Runs until solved or `budget` iterations; returns the iteration count.
#[cfg(feature = "_slow")]
fn until_solved<R: Real, I: NearestIndex<R>>(p: &mut Planner<'_, R, I>, budget: u32) -> u32 {
    while !p.progress().solved && p.progress().iterations < budget {
        p.step();
    }
    p.progress().iterations
}

/// The case: clutter-300 at 1,500 nodes, seed 5, screw steering,
/// fills the arena before it reaches the goal. Reclaiming off, the full
/// arena only rewires: from then on no node pose changes, none is added
/// (stuck for good). On (the default), each iteration of the full
/// unsolved arena removes a leaf and extends: nodes keep changing, and the
/// goal is reached within 20,000 iterations, on a path the checker passes.
/// The goal edge is off in both runs: clutter-300's start-goal line is free,
/// so with it the planner solves in its first iteration and never fills.
#[test]
fn a_full_arena_without_a_path_keeps_exploring_and_solves_clutter_seed_5() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(Steering::Screw, 5);
    let cap = 1500;
    let tag = "clutter-300 at 1500 nodes, seed 5";

    // reclaiming on: full before solved, then solved
    let mut words = grid_words(&sc, Steering::Screw, cap);
    let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut nodes = vec![Node::<f64>::EMPTY; cap];
    let mut p: Planner<'_, f64, Grid<'_, f64>> =
        Planner::new(problem, config, &mut nodes, grid).unwrap_or_else(|e| panic!("{e}"));
    p.set_goal_edge(false);
    let mut full_at = None;
    while !p.progress().solved && p.progress().iterations < 20_000 {
        let now = p.step();
        if now.full && full_at.is_none() {
            full_at = Some(now.iterations);
        }
    }
    let end = p.progress();
    let full_at = full_at.unwrap_or_else(|| panic!("{tag}: the arena never filled"));
    assert!(
        end.solved,
        "{tag}: not solved in 20000 iterations (full at {full_at})"
    );
    let reclaimed = p.removed_nodes().1;
    assert!(
        full_at < end.iterations && reclaimed > 0,
        "{tag}: full at {full_at}, solved at {}, {reclaimed} reclaimed: the case no longer \
         needs reclaiming",
        end.iterations
    );
    check_solution(&p, &problem, &config, tag);
    eprintln!(
        "{tag}: full at iteration {full_at}, solved at {} after {reclaimed} leaves reclaimed, \
         cost {:.4}",
        end.iterations, end.best_cost
    );

    // reclaiming off: once full and unsolved, the poses never change again
    let mut words = grid_words(&sc, Steering::Screw, cap);
    let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut nodes = vec![Node::<f64>::EMPTY; cap];
    let mut q: Planner<'_, f64, Grid<'_, f64>> =
        Planner::new(problem, config, &mut nodes, grid).unwrap_or_else(|e| panic!("{e}"));
    q.set_reclaim(false);
    q.set_goal_edge(false);
    q.run(full_at);
    assert!(q.progress().full && !q.progress().solved, "{tag}");
    let poses: Vec<Pose<f64>> = q.nodes().iter().map(|n| *n.pose()).collect();
    for _ in 0..2000 {
        let now = q.step();
        assert!(now.full && !now.solved, "{tag}, reclaiming off: {now:?}");
    }
    let after: Vec<Pose<f64>> = q.nodes().iter().map(|n| *n.pose()).collect();
    assert_eq!(
        poses, after,
        "{tag}: reclaiming off, a full arena changed a pose"
    );
    assert_eq!(q.removed_nodes(), (0, 0));
}

/// The same seed gives the same bits with the grid and the scan while
/// nodes are reclaimed and pruned (the grid unlinks and relinks on every
/// removal).
#[test]
fn grid_and_scan_give_the_same_bits_while_nodes_are_removed() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    for (steering, seed, cap, iterations) in [
        (Steering::Screw, 5, 1500, 2600),
        (Steering::Decoupled, 1, 300, 1500),
    ] {
        let config = sc.config::<f64>(steering, seed);
        let mut words = grid_words(&sc, steering, cap);
        let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
            .unwrap_or_else(|e| panic!("{e}"));
        let mut a_nodes = vec![Node::<f64>::EMPTY; cap];
        let mut b_nodes = vec![Node::<f64>::EMPTY; cap];
        let mut a: Planner<'_, f64, Grid<'_, f64>> =
            Planner::new(problem, config, &mut a_nodes, grid).unwrap_or_else(|e| panic!("{e}"));
        let mut b: Planner<'_, f64> =
            Planner::new(problem, config, &mut b_nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
        for i in 0..iterations {
            let (pa, pb) = (a.step(), b.step());
            assert_eq!(pa, pb, "{steering:?} {cap} nodes, iteration {i}");
        }
        let (ra, rb) = (a.removed_nodes(), b.removed_nodes());
        assert_eq!(ra, rb);
        assert!(ra.0 + ra.1 > 100, "{steering:?}: only {ra:?} removed");
        assert_eq!(
            a.nodes(),
            b.nodes(),
            "{steering:?} {cap} nodes: the trees differ"
        );
        assert_eq!(a.best_node(), b.best_node());
    }
}

/// A full solved arena with pruning on frees slots (nodes that cannot lie
/// on a cheaper path go) and fills them again with new nodes; the best
/// cost never rises, and the path passes the checker at the end. Off, the
/// same run stays full and adds nothing.
#[test]
fn pruning_frees_slots_of_a_full_solved_arena_for_new_nodes() {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(Steering::Screw, 1);
    let cap = 400;
    for prune in [true, false] {
        let mut nodes = vec![Node::<f64>::EMPTY; cap];
        let mut p: Planner<'_, f64> =
            Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
        p.set_pruning(false);
        while !(p.progress().full && p.progress().solved) {
            p.step();
            assert!(p.progress().iterations < 20_000, "never full and solved");
        }
        p.set_pruning(prune);
        let at_full = p.progress();
        // (the arena may have filled before the goal was reached: reclaimed)
        let reclaimed_before = p.removed_nodes().1;
        let mut freed = false;
        let mut added = 0u32;
        let mut prev = at_full;
        for _ in 0..3000 {
            let now = p.step();
            assert!(!(now.best_cost > prev.best_cost), "best cost rose");
            freed |= !now.full;
            let (pruned, reclaimed) = p.removed_nodes();
            assert_eq!(reclaimed, reclaimed_before, "reclaimed while solved");
            // nodes now = nodes before + added - removed
            added = now.nodes + pruned - at_full.nodes;
            prev = now;
        }
        let tag = format!("multi-obstacle-3d at {cap} nodes, pruning {prune}");
        check_solution(&p, &problem, &config, &tag);
        if prune {
            assert!(
                freed && added > 0,
                "{tag}: freed {freed}, {added} nodes added"
            );
        } else {
            assert!(
                !freed && added == 0,
                "{tag}: freed {freed}, {added} nodes added"
            );
        }
        eprintln!(
            "{tag}: cost {:.4} when full, {:.4} 3000 iterations later; {} pruned, {added} added",
            at_full.best_cost,
            prev.best_cost,
            p.removed_nodes().0
        );
    }
}

/// With pruning and reclaiming off the tree only grows: the node count never
/// falls, nothing is removed (the planner as it was before slot reuse).
#[test]
fn with_both_off_the_tree_only_grows() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let config = sc.config::<f64>(Steering::Decoupled, 2);
    let mut nodes = vec![Node::<f64>::EMPTY; 300];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
    p.set_pruning(false);
    p.set_reclaim(false);
    let mut prev = p.progress();
    for _ in 0..1500 {
        let now = p.step();
        assert!(now.nodes >= prev.nodes, "{prev:?} -> {now:?}");
        prev = now;
    }
    assert!(prev.full, "{prev:?}");
    assert_eq!(p.removed_nodes(), (0, 0));
}

/// The goal as a table: clutter-300 at 1,000, 1,200 and 1,500 nodes
/// solves every seed of 1-20 within 20,000 iterations, both steerings, on
/// paths the checker passes. Release only:
/// `cargo test --release --features _slow --test planner_memory`
#[cfg(feature = "_slow")]
#[test]
fn clutter_300_solves_twenty_seeds_of_twenty_at_1000_1200_1500_nodes() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let problem = problem_of(&sc, &zones);
    let mut failed = Vec::new();
    for cap in [1000, 1200, 1500] {
        for (steering, goal_edge) in [
            (Steering::Screw, true),
            (Steering::Decoupled, true),
            // the goal edge finds the free start-goal line at once; without
            // it the arena fills first on some seeds, and reclaiming decides
            (Steering::Screw, false),
            (Steering::Decoupled, false),
        ] {
            for seed in 1..=20 {
                let config = sc.config::<f64>(steering, seed);
                let mut words = grid_words(&sc, steering, cap);
                let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
                    .unwrap_or_else(|e| panic!("{e}"));
                let mut nodes = vec![Node::<f64>::EMPTY; cap];
                let mut p: Planner<'_, f64, Grid<'_, f64>> =
                    Planner::new(problem, config, &mut nodes, grid)
                        .unwrap_or_else(|e| panic!("{e}"));
                p.set_goal_edge(goal_edge);
                let it = until_solved(&mut p, 20_000);
                let tag = format!("{cap} nodes {steering:?} goal edge {goal_edge} seed {seed}");
                if p.progress().solved {
                    check_solution(&p, &problem, &config, &tag);
                    eprintln!("{tag}: solved at {it}, {:?} removed", p.removed_nodes());
                } else {
                    failed.push(tag);
                }
            }
        }
    }
    assert!(
        failed.is_empty(),
        "not solved in 20000 iterations: {failed:#?}"
    );
}
