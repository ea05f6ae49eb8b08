//! The anytime steps (informed sampling, the goal edge, the ancestor
//! shortcut, the k-nearest neighbour cap): the goal edge finds the free start-goal motion when the planner
//! is made, each step can be switched off from Rust, and (release, `_slow`)
//! the best cost keeps falling between 4,000 and 100,000 iterations.
//! Every path found passes the independent checker of `common/checker.rs`.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Spec, check_path};
use dqrrt::{Node, Planner, Pose, Problem, Steering};
use scenario::Scenario;

fn load(name: &str) -> Scenario {
    let text = scenario::builtin()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The least cost from the start into the goal region pulled
/// `GOAL_INSET` inside its tolerances, `w_t (|t_s - t_g| - tol_t') +
/// w_r (a(q_s, q_g) - tol_r' / 2)`, from the scenario file's numbers with
/// the checker's own quaternion arithmetic (not the crate's).
fn start_region_distance(sc: &Scenario) -> f64 {
    let (_, start, goal, tol) = sc.parts::<f64>();
    let (a, b) = (checker::p64(&start), checker::p64(&goal));
    let keep = 1.0 - dqrrt::planner::GOAL_INSET;
    sc.planner.w_t * (checker::dist(a.t, b.t) - keep * tol.translation)
        + sc.planner.w_r * (checker::half_angle(a.q, b.q) - keep * tol.rotation / 2.0)
}

fn path_of(p: &Planner<'_, f64>) -> Vec<Pose<f64>> {
    let mut out = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let n = p.path(&mut out).unwrap_or(0);
    out.truncate(n);
    out
}

/// clutter-300's straight start-goal line is free. With screw steering the
/// start-goal screw is a helix, but the goal edge's corner path (the straight
/// line, then a turn in place) has the same chord cost: the planner is solved
/// in its first iteration (a new planner holds only the start), at exactly
/// the metric's lower bound into the (inset) goal region: nothing can be
/// cheaper.
#[test]
fn clutter_300_is_solved_at_the_lower_bound_when_made() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    for steering in [Steering::Screw, Steering::Decoupled] {
        let config = sc.config::<f64>(steering, 1);
        let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
        let mut p: Planner<'_, f64> = Planner::new(problem, config, &mut nodes, dqrrt::Linear)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p.nodes().len(), 1);
        p.step();
        assert_eq!(p.first_solution_iteration(), Some(1), "{steering:?}");
        let cost = p.best_cost().unwrap_or(f64::INFINITY);
        let want = start_region_distance(&sc);
        assert!(
            (cost - want).abs() <= 1e-9 * want,
            "{steering:?}: cost {cost}, start-goal distance {want}"
        );
        let spec = Spec::new(&problem, &config);
        let path = path_of(&p);
        check_path(
            &spec,
            &path,
            Expect {
                cost: Some(cost),
                reaches_goal: true,
            },
        )
        .unwrap_or_else(|e| panic!("{steering:?}: {e}"));
    }
}

/// Each step has a switch: with the goal edge off, clutter-300 is not
/// solved in the first iteration; informed sampling and the ancestor shortcut
/// off change the plan of multi-obstacle-3d.
#[test]
fn the_anytime_steps_can_be_switched_off() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<f64>(Steering::Screw, 1);
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, config, &mut nodes, dqrrt::Linear).unwrap_or_else(|e| panic!("{e}"));
    p.set_goal_edge(false);
    p.step();
    assert!(p.best_cost().is_none());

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
    let config = sc.config::<f64>(Steering::Screw, 1);
    let run = |informed: bool, ancestors: bool| {
        let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
        let mut p: Planner<'_, f64> = Planner::new(problem, config, &mut nodes, dqrrt::Linear)
            .unwrap_or_else(|e| panic!("{e}"));
        p.set_informed_sampling(informed);
        p.set_ancestor_shortcut(ancestors);
        p.run(1500);
        let spec = Spec::new(&problem, &config);
        let path = path_of(&p);
        check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
        p.nodes()
            .iter()
            .map(|n| n.pose().translation.x.to_bits())
            .collect::<Vec<_>>()
    };
    let on = run(true, true);
    assert!(
        on != run(false, true),
        "informed sampling off changed nothing"
    );
    assert!(
        on != run(true, false),
        "the ancestor shortcut off changed nothing"
    );
}

/// The k-nearest cap `ceil(K_RRT ln n)` lowers the neighbour count only:
/// with `max_neighbours` 3, at or below `k(n)` for every `n >= 2`, switching
/// it off changes nothing; with the scenario's 64 it changes the plan of
/// multi-obstacle-3d (k(1500) = 26 < 64). Every path passes the checker.
#[test]
fn the_k_nearest_cap_never_raises_max_neighbours() {
    assert!((dqrrt::planner::K_RRT * 2f64.ln()).ceil() >= 3.0);
    assert!((dqrrt::planner::K_RRT * 1500f64.ln()).ceil() < 64.0);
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
    let run = |k_nearest: bool, max_neighbours: u32| {
        let mut config = sc.config::<f64>(Steering::Decoupled, 2);
        config.max_neighbours = max_neighbours;
        let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
        let mut p: Planner<'_, f64> = Planner::new(problem, config, &mut nodes, dqrrt::Linear)
            .unwrap_or_else(|e| panic!("{e}"));
        p.set_k_nearest(k_nearest);
        p.run(1500);
        let spec = Spec::new(&problem, &config);
        let path = path_of(&p);
        check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
        (
            p.best_cost().map(f64::to_bits),
            p.nodes()
                .iter()
                .map(|n| n.pose().translation.x.to_bits())
                .collect::<Vec<_>>(),
        )
    };
    assert!(
        run(true, 3) == run(false, 3),
        "the cap raised max_neighbours 3"
    );
    assert!(
        run(true, 64) != run(false, 64),
        "the cap changed nothing at 64"
    );
}

/// clutter-300 is solved at the region's lower bound in iteration 1, so
/// informed draws fail and back off; `reset` forgets the backoff: the run
/// after it builds the same tree, bit for bit.
#[test]
fn reset_repeats_a_run_whose_informed_draws_back_off() {
    let sc = load("clutter-300");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<f64>(Steering::Decoupled, 1);
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, f64> =
        Planner::new(problem, config, &mut nodes, dqrrt::Linear).unwrap_or_else(|e| panic!("{e}"));
    p.run(400);
    let first = p.nodes().to_vec();
    p.reset();
    p.run(400);
    assert!(p.nodes() == first.as_slice(), "the run after reset differs");
}

/// The median best cost over seeds 1-5 (screw steering, an arena that does
/// not fill) is strictly lower after 100,000 iterations than after 4,000, on
/// multi-obstacle-3d and narrow-gap; clutter-300 is at its lower bound from
/// the start (test above), so there it must stay there. Every final path
/// passes the checker. Release only:
/// `cargo test --release --features _slow --test anytime`
#[cfg(feature = "_slow")]
#[test]
fn median_cost_falls_between_4k_and_100k_iterations() {
    for name in ["multi-obstacle-3d", "narrow-gap", "clutter-300"] {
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
        let (mut at4k, mut at100k) = (Vec::new(), Vec::new());
        for seed in 1..=5 {
            let config = sc.config::<f64>(Steering::Screw, seed);
            let cap = 131_072;
            let mut heads =
                vec![
                    0u32;
                    dqrrt::Grid::<f64>::required_cells(&bounds, config.neighbour_reach(), cap)
                ];
            let mut next = vec![0u32; cap];
            let grid = dqrrt::Grid::new(config.neighbour_reach(), &mut heads, &mut next);
            let mut nodes = vec![Node::<f64>::EMPTY; cap];
            let mut p: Planner<'_, f64, dqrrt::Grid<'_, f64>> =
                Planner::new(problem, config, &mut nodes, grid).unwrap_or_else(|e| panic!("{e}"));
            at4k.push(p.run(4000).best_cost);
            at100k.push(p.run(96_000).best_cost);
            let mut out = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
            let n = p.path(&mut out).unwrap_or(0);
            out.truncate(n);
            check_path(&Spec::new(&problem, &config), &out, Expect::default())
                .unwrap_or_else(|e| panic!("{name} seed {seed}: {e}"));
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let (a, b) = (median(&mut at4k), median(&mut at100k));
        if name == "clutter-300" {
            let lb = start_region_distance(&sc);
            assert!((a - lb).abs() <= 1e-9 * lb && b == a, "{name}: {a}, {b}");
        } else {
            assert!(b < a, "{name}: median {a} at 4k, {b} at 100k");
        }
    }
}
