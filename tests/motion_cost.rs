//! The optional motion-length cost (`Cost::Motion`, module `planner/cost`):
//! the reported best cost is the independent checker's sum of the flown
//! translations' arc lengths (helices for screw edges) plus the rotation
//! term, every node's cost is its parent's plus that edge cost after every
//! step (tree consistency), the best cost never rises, the path is free and
//! reaches the goal, and its motion cost is at least its chord cost.
//! `Cost::Chord` stays the default: a planner switched to the motion cost
//! and back plans the default's bits (same cost and path bits), on several
//! scenarios, seeds and both steerings; switching resets the tree.
//! Choose-parent's branch and bound is held to a slow oracle: no free node
//! within the radius would have given a new node a cheaper motion cost.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Spec, check_path, check_tree_motion, metric, motion_cost, p64};
use dqrrt::{Cost, Linear, Node, Planner, Pose, Problem, Real, Steering};
use scenario::Scenario;

fn load(name: &str) -> Scenario {
    let text = scenario::ALL
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

struct Run {
    cost_bits: Option<u64>,
    path: Vec<[u64; 7]>,
}

fn bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(Real::to_bits_u64)
}

fn path_of<R: Real>(p: &Planner<'_, R>) -> Vec<Pose<R>> {
    let Some(n) = p.path_len() else {
        return Vec::new();
    };
    let mut out = vec![Pose::<R>::IDENTITY; n];
    let w = p.path(&mut out).expect("room for the path");
    out.truncate(w);
    out
}

/// Plans `iterations` with the costs switched as `switch` says, on a fresh
/// planner.
fn run_with(sc: &Scenario, steering: Steering, seed: u64, iterations: u32, switch: &[Cost]) -> Run {
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, sc.config(steering, seed), &mut nodes, Linear).expect("valid");
    for &c in switch {
        p.set_cost(c);
    }
    let pr = p.run(iterations);
    Run {
        cost_bits: pr.solved.then(|| pr.best_cost.to_bits()),
        path: path_of(&p).iter().map(bits).collect(),
    }
}

#[test]
fn chord_stays_the_default_and_switching_back_plans_the_same_bits() {
    for (name, seeds) in [
        ("multi-obstacle-3d", [1u64, 4]),
        ("narrow-gap", [2, 5]),
        ("planar-2d", [3, 6]),
    ] {
        let sc = load(name);
        for steering in [Steering::Screw, Steering::Decoupled] {
            for seed in seeds {
                let label = format!("{name} {steering:?} seed {seed}");
                let default = run_with(&sc, steering, seed, 800, &[]);
                assert!(default.cost_bits.is_some(), "{label}: solved");
                for switch in [&[Cost::Chord][..], &[Cost::Motion, Cost::Chord]] {
                    let again = run_with(&sc, steering, seed, 800, switch);
                    assert_eq!(again.cost_bits, default.cost_bits, "{label} {switch:?}");
                    assert_eq!(again.path, default.path, "{label} {switch:?}");
                }
                if steering == Steering::Screw {
                    let motion = run_with(&sc, steering, seed, 800, &[Cost::Motion]);
                    assert_ne!(
                        motion.cost_bits, default.cost_bits,
                        "{label}: the motion cost plans the same as the chord"
                    );
                }
            }
        }
    }
}

#[test]
fn set_cost_resets_the_tree() {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, sc.config(Steering::Screw, 1), &mut nodes, Linear).expect("valid");
    assert_eq!(p.cost_kind(), Cost::Chord);
    p.run(200);
    assert!(p.nodes().len() > 1);
    p.set_cost(Cost::Motion);
    assert_eq!(p.cost_kind(), Cost::Motion);
    let pr = p.progress();
    assert_eq!((pr.iterations, pr.nodes), (0, 1), "the tree restarted");
    // the same cost again changes nothing
    p.run(50);
    p.set_cost(Cost::Motion);
    assert_eq!(p.progress().iterations, 50);
}

/// The motion cost planned and checked: after every step the tree is
/// consistent under the motion edge cost and the best cost does not rise;
/// at the end the reported cost is the checker's motion cost of the path.
fn motion_checked(name: &str, steering: Steering, seed: u64, steps: u32) {
    let sc = load(name);
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<f64>(steering, seed);
    let spec = Spec::new(&problem, &config);
    let (w_t, w_r) = (sc.planner.w_t, sc.planner.w_r);
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> = Planner::new(problem, config, &mut nodes, Linear).expect("valid");
    p.set_cost(Cost::Motion);
    let label = format!("{name} {steering:?} seed {seed}");
    let tol = 1e-9;
    let mut prev = p.progress();
    for i in 1..=steps {
        let now = p.step();
        if prev.solved {
            assert!(
                now.solved && now.best_cost <= prev.best_cost,
                "{label} step {i}"
            );
        }
        if i % 25 == 0 || i == steps {
            check_tree_motion(p.nodes(), steering, w_t, w_r, tol)
                .unwrap_or_else(|e| panic!("{label} step {i}: {e}"));
        }
        prev = now;
    }
    assert!(prev.solved, "{label}: solved");
    let path = path_of(&p);
    check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{label}: {e}"));
    let flown = motion_cost(steering, w_t, w_r, &path);
    let chord: f64 = path
        .windows(2)
        .map(|w| metric(w_t, w_r, &p64(&w[0]), &p64(&w[1])))
        .sum();
    let reported = prev.best_cost;
    assert!(
        (reported - flown).abs() <= tol * flown.max(1.0),
        "{label}: reported {reported} != checker's motion cost {flown}"
    );
    assert!(
        flown >= chord * (1.0 - 1e-12),
        "{label}: {flown} < chord {chord}"
    );
}

#[test]
fn motion_cost_screw_multi_obstacle() {
    for seed in [1, 2] {
        motion_checked("multi-obstacle-3d", Steering::Screw, seed, 1500);
    }
}

#[test]
fn motion_cost_screw_narrow_gap() {
    motion_checked("narrow-gap", Steering::Screw, 3, 1500);
}

#[test]
fn motion_cost_decoupled() {
    motion_checked("multi-obstacle-3d", Steering::Decoupled, 1, 1500);
    motion_checked("narrow-gap", Steering::Decoupled, 2, 1500);
}

/// The branch and bound of choose-parent against a slow oracle: after each
/// step that adds one node `v`, no node `u` within the rewire radius (when
/// the radius holds at most the neighbour cap) whose edge to `v` is free
/// gives `v` a cheaper motion cost: `cost(v) <= cost(u) + motion(u, v)`.
/// The steps that change costs elsewhere after choose-parent are off (the
/// best-path shortcut, pruning, reclaiming, the goal edge); rewiring
/// through `v` only lowers nodes to above `cost(v)`; the ancestor shortcut
/// is off too, so that choose-parent's answer is the one checked, and so is
/// the k-nearest cap, so that the cap is the configuration's
/// `max_neighbours` the oracle counts against.
#[test]
fn choose_parent_finds_the_cheapest_free_parent_under_the_motion_cost() {
    use dqrrt::{EdgeQuery, Limits, Rewire, Scope, World};
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let (w_t, w_r) = (sc.planner.w_t, sc.planner.w_r);
    let mut checked = 0u32;
    for (steering, seed) in [
        (Steering::Screw, 1),
        (Steering::Screw, 2),
        (Steering::Screw, 3),
        (Steering::Decoupled, 2),
    ] {
        let config = sc.config::<f64>(steering, seed);
        let Rewire::Fixed(radius) = config.rewire else {
            panic!("the scenario has a fixed radius");
        };
        let metric = config.metric();
        let limits = Limits::new(bounds, config.edge_resolution);
        let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
        let mut p: Planner<'_, f64> =
            Planner::new(problem, config, &mut nodes, Linear).expect("valid");
        p.set_cost(Cost::Motion);
        p.set_path_shortcut(false);
        p.set_pruning(false);
        p.set_reclaim(false);
        p.set_goal_edge(false);
        p.set_ancestor_shortcut(false);
        p.set_k_nearest(false);
        for i in 0..2000 {
            let before = p.nodes().len();
            p.step();
            let tree = p.nodes();
            if tree.len() != before + 1 {
                continue;
            }
            let vid = tree.len() - 1;
            let v = &tree[vid];
            let near: Vec<usize> = (0..vid)
                .filter(|&u| metric.distance(tree[u].pose(), v.pose()) <= radius * (1.0 - 1e-9))
                .collect();
            if near.len() > config.max_neighbours as usize {
                continue;
            }
            for u in near {
                let free = p.world().edge_free(
                    &limits,
                    &EdgeQuery {
                        steering,
                        from: tree[u].pose(),
                        to: v.pose(),
                        from_checked: u != 0,
                        scope: Scope::Anywhere,
                    },
                );
                if !free {
                    continue;
                }
                let via = tree[u].cost()
                    + checker::motion_edge_cost(steering, w_t, w_r, tree[u].pose(), v.pose());
                assert!(
                    v.cost() <= via * (1.0 + 1e-9),
                    "{steering:?} step {i}: node {vid} costs {} but {u} gives {via}",
                    v.cost()
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000, "only {checked} candidate edges checked");
}
