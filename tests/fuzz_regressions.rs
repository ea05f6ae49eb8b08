//! Every input the fuzzers found that broke an invariant, kept as a test.
//! The artifacts are also under `fuzz/regressions/<target>/` for
//! `cargo fuzz run <target> <file>`. Each test states the invariant that
//! broke; it fails until the library is fixed.

#[path = "../fuzz/src/bytes.rs"]
mod bytes;
#[path = "../fuzz/src/check.rs"]
mod check;
#[path = "../fuzz/src/problem.rs"]
mod problem;

use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Linear, Node, Planner, Pose, Problem, Quat, Rewire,
    Steering, Vec3,
};

/// `fuzz/regressions/planner/near-cost-uses-sample-distance` (minimised by
/// `cargo fuzz tmin`): f32, decoupled, no zones, `max_step` 30, rewire
/// radius 0. Broke "each node's cost is its parent's cost plus the edge":
/// node 1 got cost 1191853 (its parent's distance to the random *sample*)
/// instead of 29.99995 (the distance to the steered pose).
const NEAR_COST: &[u8] = &[
    0x05, 0x40, 0xc8, 0x10, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x8f, 0x40,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x8f, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40,
    0x8f, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x14, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x14, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x14, 0x40, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0xf0, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x18, 0x8f, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x18, 0x8f, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x18, 0x8f, 0x40, 0x00, 0x50, 0xef, 0x98,
    0x70, 0x9e, 0xa0, 0xe6, 0x3f, 0x00, 0x00, 0xae, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x50, 0xef, 0x98, 0x70, 0x9e, 0x00, 0x00, 0x00,
    0x00, 0xf0, 0x3f, 0x00, 0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xa9, 0x3f, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x3e, 0x40, 0x00, 0x9a, 0x99, 0x99, 0x99, 0x00, 0x71, 0x3d, 0x3d, 0xd9, 0x31,
    0x40, 0x00, 0xd4, 0x9a, 0xe6, 0x1d, 0xa7, 0xc6, 0x4b, 0x07, 0x35, 0x40,
];

#[test]
fn planner_fuzz_input_near_cost() {
    problem::FuzzProblem::decode(NEAR_COST).exercise();
}

/// The same bug, written out: when the rewire radius is below `max_step`,
/// the nearest node is not among the neighbours of the steered pose and
/// `choose_parent` adds it with `near.distance`, its metric distance to the
/// sample (here about 1700), as the edge cost, instead of the distance to
/// the steered pose (`max_step` = 30). The tree's cost invariant breaks, and
/// with it the reported `best_cost` (no longer the path's cost).
#[test]
fn nearest_node_edge_is_priced_to_the_steered_pose() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        let problem = Problem {
            bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1000.0, 1000.0, 1000.0)),
            start: Pose {
                translation: Vec3::new(5.0, 5.0, 5.0),
                rotation: Quat::IDENTITY,
            },
            goal: Pose {
                translation: Vec3::new(995.0, 995.0, 995.0),
                rotation: Quat::IDENTITY,
            },
            goal_tolerance: GoalTolerance {
                translation: 1.0,
                rotation: 0.1,
            },
            keep_out: &[],
        };
        let config = Config {
            max_step: 30.0,
            goal_bias: 0.0,
            w_t: 1.0,
            w_r: 1.0,
            edge_resolution: 4.0,
            rewire: Rewire::Fixed(2.0),
            max_neighbours: 16,
            seed: 1,
            steering,
        };
        let mut nodes = [Node::<f64>::EMPTY; 8];
        let Ok(mut p) = Planner::<f64, Linear, 16>::new(problem, config, &mut nodes, Linear) else {
            panic!("valid problem rejected");
        };
        // the steered pose may fail the check (a helix can leave the box):
        // step until the tree grows
        for _ in 0..50 {
            if p.step().nodes > 1 {
                break;
            }
        }
        let n = p.nodes();
        assert!(n.len() >= 2, "no node added in 50 steps (no zones)");
        let edge = config.metric().distance(n[0].pose(), n[1].pose());
        assert_eq!(
            n[1].cost(),
            edge,
            "{steering:?}: node 1's cost is not the metric of its edge"
        );
    }
}

/// `fuzz/regressions/planner/resolution-too-fine-off-axis-tolerance`
/// (minimised): f64, a zero-size box at (2.2e-16, 2.2e-16, 2.2e-16), a start
/// 2.2e-16 m off it on y (inside the bounds test's fixed-axis tolerance),
/// `edge_resolution` 2.4e-44. Broke "an accepted problem's edges need fewer
/// checks than `u32` counts": validation bounds the checks by the box
/// diagonal (0 here), but edges reach up to 4.9e-14 m, so an edge asks for
/// 3e30 checks, saturates at `u32::MAX` (4.3e9 pose checks, the spacing then
/// above the resolution), and one step runs for minutes to hours (the
/// unminimised input hung the fuzzer in `MotionCheck::check`).
const RESOLUTION_TOO_FINE: &[u8] = &[
    0x04, 0x40, 0xc8, 0x10, 0x01, 0x03, 0x00, 0x00, 0x00, 0x00, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66,
    0x66, 0x66, 0x66, 0x62, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66, 0x66,
    0x66, 0x66, 0x66, 0x66, 0xa3, 0x01, 0xda, 0x1b, 0x3c, 0x34, 0x40, 0x50, 0x00, 0x25, 0x75, 0x02,
    0x9a, 0x08, 0x1b, 0x11,
];

#[test]
fn planner_fuzz_input_resolution_too_fine() {
    problem::FuzzProblem::decode(RESOLUTION_TOO_FINE).exercise();
}

/// The same bug, written out: a point box, the start 1e-14 m off it (the
/// bounds test accepts up to 64 eps there), a resolution of 1e-30 m. The
/// root-to-goal edge alone would need 1e16 checks; `new` must refuse with
/// `ResolutionTooFine` (it accepts: the check uses the box diagonal, 0).
/// Not stepped: a step would run 4.3e9 checks per edge.
#[test]
fn fixed_axis_tolerance_counts_in_the_resolution_check() {
    let at = Vec3::new(0.0, 0.0, 0.0);
    let problem = Problem {
        bounds: Bounds::new(at, at),
        start: Pose {
            translation: Vec3::new(1e-14, 0.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: at,
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: GoalTolerance {
            translation: 0.0,
            rotation: 0.0,
        },
        keep_out: &[],
    };
    let config = Config {
        max_step: 1.0,
        goal_bias: 1.0,
        w_t: 1.0,
        w_r: 1.0,
        edge_resolution: 1e-30,
        rewire: Rewire::Fixed(1.0),
        max_neighbours: 16,
        seed: 1,
        steering: Steering::Screw,
    };
    let mut nodes = [Node::<f64>::EMPTY; 4];
    let got = Planner::<f64, Linear, 16>::new(problem, config, &mut nodes, Linear).err();
    assert_eq!(got, Some(ConfigError::ResolutionTooFine));
}
