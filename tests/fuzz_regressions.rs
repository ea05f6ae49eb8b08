//! Every input the fuzzers found that broke an invariant, kept as a test.
//! The inputs are the artifacts in `fuzz/regressions/<target>/`, where
//! `cargo fuzz run <target> <file>` takes them too: one row each in the
//! [`PLANNER`] table, which states the invariant that broke; the table's
//! test fails, naming the row, until the library is fixed. Most bugs are
//! also written out as a test of their own, after the table.

#[path = "../fuzz/src/bytes.rs"]
mod bytes;
#[path = "../fuzz/src/check.rs"]
mod check;
#[path = "../fuzz/src/problem.rs"]
mod problem;

use dqrrt::nn::Grid;
use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Linear, NearestIndex, Node, Planner, Pose, Problem,
    Quat, Rewire, Steering, Vec3,
};

/// One input a fuzzer found, kept: its file in `fuzz/regressions/planner/`
/// (where `cargo fuzz run planner <file>` takes it too), its bytes, and the
/// invariant it broke.
struct Regression {
    file: &'static str,
    broke: &'static str,
    bytes: &'static [u8],
}

macro_rules! regression {
    ($file:literal, $broke:literal) => {
        Regression {
            file: $file,
            broke: $broke,
            bytes: include_bytes!(concat!("../fuzz/regressions/planner/", $file)),
        }
    };
}

/// Every planner regression. The expected outcome is the same for each:
/// `FuzzProblem::decode(bytes).exercise()`, the planner fuzz target's own
/// run and independent re-checks, passes (it panicked, or did not end,
/// before the fix).
const PLANNER: &[Regression] = &[
    // `fuzz/regressions/planner/near-cost-uses-sample-distance` (minimised by
    // `cargo fuzz tmin`): f32, decoupled, no zones, `max_step` 30, rewire
    // radius 0. Broke "each node's cost is its parent's cost plus the edge":
    // node 1 got cost 1191853 (its parent's distance to the random *sample*)
    // instead of 29.99995 (the distance to the steered pose).
    regression!(
        "near-cost-uses-sample-distance",
        "each node's cost is its parent's cost plus the edge"
    ),
    // `fuzz/regressions/planner/resolution-too-fine-off-axis-tolerance`
    // (minimised): f64, a zero-size box at (2.2e-16, 2.2e-16, 2.2e-16), a start
    // 2.2e-16 m off it on y (inside the bounds test's fixed-axis tolerance),
    // `edge_resolution` 2.4e-44. Broke "an accepted problem's edges need fewer
    // checks than `u32` counts": validation bounds the checks by the box
    // diagonal (0 here), but edges reach up to 4.9e-14 m, so an edge asks for
    // 3e30 checks, saturates at `u32::MAX` (4.3e9 pose checks, the spacing then
    // above the resolution), and one step runs for minutes to hours (the
    // unminimised input hung the fuzzer in `MotionCheck::check`).
    regression!(
        "resolution-too-fine-off-axis-tolerance",
        "an accepted problem's edges need fewer checks than u32 counts"
    ),
    // `fuzz/regressions/planner/resolution-too-fine-f32-line-box`
    // (minimised): the same bug in `f32` with a line box (two fixed axes,
    // extent 0 in f32): the fixed-axis tolerance (64 f32 eps) lets edges reach
    // 2.6e-5 m while the check sees a diagonal of 0; resolution 9e-44.
    regression!(
        "resolution-too-fine-f32-line-box",
        "an accepted problem's edges need fewer checks than u32 counts"
    ),
    // `fuzz/regressions/planner/grid-layout-refuses-tiny-edge` (minimised):
    // f64, a 100 x 100 x 2e-77 m box, `w_t` 8.4, `max_step` 1.4e-312, rewire
    // radius 0. Broke "the grid index gives the linear scan's result": the
    // linear planner is accepted, the grid one (storage from
    // `Grid::required_words`) is refused with `IndexSetup`. The grid's preferred
    // cell edge, `max(radius, max_step) / w_t / 3` = 5e-314 m, is grown by 25 %
    // per round for at most 1000 rounds (a factor 1.3e96) until the axis counts
    // fit, which is not enough for a 100 m box; `Layout::new` gives up.
    regression!(
        "grid-layout-refuses-tiny-edge",
        "the grid index gives the linear scan's result"
    ),
    // `fuzz/regressions/planner/grid-subnormal-weight` (42 bytes, found while
    // fuzzing the deferred radius query; the bug is older): f64, `w_t` = `w_r`
    // = `f64::MIN_POSITIVE`, `max_step` as small, a shrinking radius with
    // gamma 0, one neighbour. Broke "the grid index gives the linear scan's
    // tree": the cell edge times `w_t` is subnormal, its square underflows to
    // 0, the grid's budget became `0 * inf` = NaN and the row spans collapsed
    // to the query's own cells, so nodes within the limit were never offered.
    regression!(
        "grid-subnormal-weight",
        "the grid index gives the linear scan's tree"
    ),
    // `fuzz/regressions/planner/grid-underflowing-squares` (45 bytes, found
    // after the grid's row lists; the bug is older: the commit before them
    // fails the same input): f32, a box of 1e-30 m, `max_step` 1e-30, `w_t`
    // pi, `w_r` 1e-30. Broke "the grid index gives the linear scan's tree":
    // the squares of the coordinate differences (about 1e-62) underflow, so
    // the metric's computed translation term is far below the true distance
    // (0 for most pairs), and the grid skipped cells on a bound of the true
    // distance that no longer bounded the computed one. The grid's search
    // reach now has an absolute term for underflow
    // (`nn::grid::underflow_reach`); `nn::grid::tests::
    // agrees_with_linear_when_squares_underflow` writes the case out (f32 and
    // f64), and fails without it.
    regression!(
        "grid-underflowing-squares",
        "the grid index gives the linear scan's tree"
    ),
    // `fuzz/regressions/planner/scan-weight-squared-overflows` (57 bytes, found
    // 54 s into a run after finding 7's fix; older: a2530f8 fails it too):
    // f32, a box of 2.2e-16 m along x, `w_t` 4.8e30, `w_r` 1e-30. Broke "the
    // grid index gives the linear scan's tree", but here the grid was right:
    // `w_t^2` overflows to infinity in f32, and the scan's translation
    // pre-test (`w_t^2 |dt|^2 > limit^2`) then called every node after the
    // first far, so the linear index returned the first node instead of the
    // nearest. The pre-test is now off when `w_t^2` is not finite (as it was
    // when subnormal); `nn::tests::scan_is_the_metric_minimum_when_the_
    // weight_squared_overflows` writes it out and fails without the fix.
    regression!(
        "scan-weight-squared-overflows",
        "the grid index gives the linear scan's tree"
    ),
    // `fuzz/regressions/planner/huge-coordinates-rotation-edge` (a timeout, not
    // a crash): f64, a point box at 1.9e31 m (start and goal there, rotations
    // differ), `edge_resolution` 1, two zones. Broke "one step is bounded
    // work": the screw track of a rotation in place, computed at 1.9e31 m, has
    // a rounding-noise length of about 1e15 m, so an edge check asked for
    // `u32::MAX` poses (minutes per step). An edge whose computed track is
    // longer than `pi/2` times its chord (plus rounding room) is now not free.
    // (Before the fix this test did not end; now the exercise, with its
    // independent re-checks, takes under a millisecond.)
    regression!("huge-coordinates-rotation-edge", "one step is bounded work"),
    // `fuzz/regressions/planner/zone-order-overflowing-reach` (61 bytes,
    // minimised): f64, a point box at 1e-30 m, one zone of radius 1e-30 at
    // 2e243 m, `edge_resolution` 2e243. Broke "putting the zones in order
    // changes no bit of the plan" (the target repeats the zone 64 times and
    // orders them): the zone's slacked reach (about 3e230, from the rounding
    // room of its huge centre) squares to infinity, so the plain gathering
    // kept every copy (`inf <= inf`), overflowed its list and tested every
    // zone, while the ordered slab kept none. The ordered gathering now takes
    // the plain pass whenever the slab's half-width squared overflows.
    regression!(
        "zone-order-overflowing-reach",
        "putting the zones in order changes no bit of the plan"
    ),
    // `fuzz/regressions/planner/subnormal-start-quaternion` (found on the
    // planner target at bdb5540; the bug is as old as the planner): f64, a
    // start rotation of norm 6.3e-162 (components -4.4e-162, 8e-320, 0,
    // -4.6e-162). Broke "the returned path passes the independent re-check":
    // its first pose's rotation had norm 1.0188. The squares of such
    // components are subnormal (4.4e-162^2 = 2e-323, three significant bits),
    // so the computed norm was 2 % off and `Planner::new` "normalised" the start
    // to a non-unit quaternion. `Quat::try_normalize` now refuses squared norms
    // below `MIN_POSITIVE / EPSILON`, where a square can lose bits.
    regression!(
        "subnormal-start-quaternion",
        "the returned path passes the independent re-check"
    ),
    // `fuzz/regressions/planner/point-box-far-from-origin-f32` (minimised):
    // f32, decoupled, no zones, a point box at -6.97e9 m on every axis (start
    // and goal there, rotations differ), `edge_resolution` 0.5625. Broke "any
    // returned path passes the independent re-check": at that magnitude an f32
    // coordinate rounds to 512 m, so the computed motion of an edge wobbles by
    // hundreds of metres (the re-check saw samples 887 m apart on an edge of
    // length 0): a resolution of half a metre cannot be honoured there.
    // `Planner::new` now refuses an `edge_resolution` below `64 eps` times the
    // largest coordinate of the bounds (`ResolutionTooFine`).
    regression!(
        "point-box-far-from-origin-f32",
        "any returned path passes the independent re-check"
    ),
    // `fuzz/regressions/planner/grid-edge-times-weight-overflows` (minimised):
    // f64, decoupled, no zones, a 2 m line box along z, start and goal the
    // same pose, `w_t` = `f64::MAX`, rewire radius 0. Broke "the grid index
    // gives the linear scan's tree": the cell edge (1.24 m) times `w_t`
    // overflows to infinity, whose inverse, 0, passed the grid's "finite
    // inverse" test, so the ring search's budgets were 0 or NaN and a nearest
    // query whose only nodes were at the finite distance `f64::MAX` found
    // none (the linear scan found node 0); the iteration then added no node.
    // The grid now also scans when the inverse of `edge * w_t` is not a
    // normal number.
    regression!(
        "grid-edge-times-weight-overflows",
        "the grid index gives the linear scan's tree"
    ),
    // `fuzz/regressions/planner/body-sweep-needs-more-than-u32-checks`
    // (finding 12, the planner target with bodies, minimised): f64, a planar
    // 100 m box, no zones, a body of two spheres, one centred 4.3e14 m from
    // the origin, `edge_resolution` 20. Broke "an accepted problem's edges
    // need fewer checks than `u32` counts", extended to the body's sweep: a
    // half turn moves that centre 1.3e15 m, 6.7e13 checked poses, and the
    // count saturated. `BodyWorld::validate` now refuses such a body.
    regression!(
        "body-sweep-needs-more-than-u32-checks",
        "an accepted problem's edges need fewer checks than u32 counts"
    ),
];

/// The panic message of a caught panic.
fn message(e: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = e.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = e.downcast_ref::<String>() {
        s.clone()
    } else {
        "(a panic without a message)".to_string()
    }
}

/// Each row of [`PLANNER`] in turn; every row runs even when one fails, and
/// the assertion names each failing file, the invariant it broke and the
/// panic.
#[test]
fn planner_fuzz_inputs() {
    let mut failed = Vec::new();
    for r in PLANNER {
        let run = std::panic::catch_unwind(|| problem::FuzzProblem::decode(r.bytes).exercise());
        if let Err(e) = run {
            failed.push(format!("{} (broke: {}): {}", r.file, r.broke, message(&*e)));
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} planner regressions fail:\n{}",
        failed.len(),
        PLANNER.len(),
        failed.join("\n")
    );
}

/// The table and the directory agree: every file in
/// `fuzz/regressions/planner/` is a row (none is left unchecked), once.
#[test]
fn every_planner_regression_file_is_in_the_table() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/regressions/planner");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("fuzz/regressions/planner")
        .map(|e| {
            e.expect("a directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    files.sort();
    let mut rows: Vec<String> = PLANNER.iter().map(|r| r.file.to_string()).collect();
    rows.sort();
    assert_eq!(
        rows, files,
        "the rows of PLANNER and the files of fuzz/regressions/planner"
    );
}

/// The `near-cost-uses-sample-distance` bug, written out: when the rewire
/// radius is below `max_step`, the nearest node is not among the neighbours of
/// the steered pose and `choose_parent` adds it with `near.distance`, its
/// metric distance to the sample (here about 1700), as the edge cost, instead
/// of the distance to the steered pose (`max_step` = 30). The tree's cost
/// invariant breaks, and with it the reported `best_cost` (no longer the path's
/// cost).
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

/// The `resolution-too-fine-*` bug, written out: a point box, the start 1e-14 m
/// off it (the bounds test accepts up to 64 eps there), a resolution of
/// 1e-30 m. The root-to-goal edge alone would need 1e16 checks; `new` must
/// refuse with `ResolutionTooFine` (it accepts: the check uses the box
/// diagonal, 0).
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

/// The `grid-layout-refuses-tiny-edge` bug, written out: a huge translation
/// weight makes the preferred cell edge 7e-201 m in a 100 m box. The
/// configuration is valid (the linear planner takes it); the grid must take it
/// too, and agree.
#[test]
fn grid_accepts_what_linear_accepts_for_a_huge_translation_weight() {
    let problem = Problem {
        bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 100.0)),
        start: Pose {
            translation: Vec3::new(5.0, 5.0, 5.0),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: Vec3::new(95.0, 95.0, 95.0),
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.1,
        },
        keep_out: &[],
    };
    let config = Config {
        max_step: 8.0,
        goal_bias: 0.05,
        w_t: 1e200,
        w_r: 1.0,
        edge_resolution: 0.5,
        rewire: Rewire::Fixed(20.0),
        max_neighbours: 16,
        seed: 1,
        steering: Steering::Screw,
    };
    let mut linear_nodes = [Node::<f64>::EMPTY; 32];
    let Ok(mut lin) = Planner::<f64, Linear, 16>::new(problem, config, &mut linear_nodes, Linear)
    else {
        panic!("the linear planner rejected a valid configuration");
    };
    let mut nodes = [Node::<f64>::EMPTY; 32];
    let mut words = vec![0u32; Grid::required_words(&problem.bounds, config.neighbour_reach(), 32)];
    let grid = Grid::from_block(config.neighbour_reach(), 32, &mut words)
        .expect("required_words is enough");
    let got = Planner::<f64, Grid<'_, f64>, 16>::new(problem, config, &mut nodes, grid);
    let Ok(mut g) = got else {
        panic!(
            "the grid rejected what the linear index accepts: {:?}",
            got.err()
        );
    };
    lin.run(50);
    g.run(50);
    assert!(lin.nodes() == g.nodes(), "grid and linear trees differ");
}

/// The `grid-subnormal-weight` bug, written out: with weights this small every
/// distance is near the bottom of the normal range, the grid's cell bounds are
/// no longer representable, and it must still give the linear scan's tree (it
/// now scans: `edge * w_t` has to be a normal number for a cell search).
#[test]
fn grid_agrees_with_linear_for_the_smallest_normal_weights() {
    let problem = Problem {
        bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 2.0, 2.0)),
        start: Pose {
            translation: Vec3::new(0.1, 0.1, 0.1),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: Vec3::new(1.9, 1.9, 1.9),
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: GoalTolerance {
            translation: 0.2,
            rotation: 0.5,
        },
        keep_out: &[],
    };
    for steering in [Steering::Screw, Steering::Decoupled] {
        let config = Config {
            max_step: f64::MIN_POSITIVE,
            goal_bias: 0.05,
            w_t: f64::MIN_POSITIVE,
            w_r: f64::MIN_POSITIVE,
            edge_resolution: 0.5,
            rewire: Rewire::Shrinking { gamma: 0.0 },
            max_neighbours: 4,
            seed: 3,
            steering,
        };
        let mut linear_nodes = [Node::<f64>::EMPTY; 64];
        let mut lin = Planner::<f64, Linear, 16>::new(problem, config, &mut linear_nodes, Linear)
            .expect("a valid configuration");
        let mut nodes = [Node::<f64>::EMPTY; 64];
        let mut words =
            vec![0u32; Grid::required_words(&problem.bounds, config.neighbour_reach(), 64)];
        let grid = Grid::from_block(config.neighbour_reach(), 64, &mut words)
            .expect("required_words is enough");
        let mut g = Planner::<f64, Grid<'_, f64>, 16>::new(problem, config, &mut nodes, grid)
            .expect("the grid takes what the linear index takes");
        lin.run(200);
        g.run(200);
        assert!(
            lin.nodes() == g.nodes(),
            "{steering:?}: grid and linear trees differ"
        );
    }
}

/// The `subnormal-start-quaternion` bug, written out, in both precisions: a
/// start or goal rotation whose squares are subnormal is refused
/// (`StartInvalid` / `GoalInvalid`) instead of being made into a non-unit
/// quaternion, and one just above the threshold is accepted and comes out unit
/// to rounding.
#[test]
fn rotations_with_subnormal_squares_are_refused_not_mis_normalised() {
    fn case<R: dqrrt::Real>(tiny: f64, fine: f64) {
        let r = R::from_f64;
        let q = |s: f64| Quat::new(r(-s), r(s * 1e-6), R::ZERO, r(-s * 1.04));
        let problem = |start_q: Quat<R>, goal_q: Quat<R>| Problem {
            bounds: Bounds::new(
                Vec3::new(r(0.0), r(0.0), r(0.0)),
                Vec3::new(r(100.0), r(100.0), r(100.0)),
            ),
            start: Pose {
                translation: Vec3::new(r(5.0), r(5.0), r(5.0)),
                rotation: start_q,
            },
            goal: Pose {
                translation: Vec3::new(r(95.0), r(95.0), r(95.0)),
                rotation: goal_q,
            },
            goal_tolerance: GoalTolerance {
                translation: r(1.0),
                rotation: r(0.05),
            },
            keep_out: &[],
        };
        let config = Config {
            max_step: r(8.0),
            goal_bias: r(0.05),
            w_t: r(1.0),
            w_r: r(10.0),
            edge_resolution: r(0.5),
            rewire: Rewire::Fixed(r(20.0)),
            max_neighbours: 16,
            seed: 1,
            steering: Steering::Screw,
        };
        let mut nodes = [Node::<R>::EMPTY; 8];
        let new =
            |p| Planner::<R, Linear, 16>::new(p, config, &mut [Node::<R>::EMPTY; 8], Linear).err();
        assert_eq!(
            new(problem(q(tiny), Quat::IDENTITY)),
            Some(ConfigError::StartInvalid),
            "start {tiny:e}"
        );
        assert_eq!(
            new(problem(Quat::IDENTITY, q(tiny))),
            Some(ConfigError::GoalInvalid),
            "goal {tiny:e}"
        );
        // just above the threshold: accepted, and the root is unit
        let Ok(p) = Planner::<R, Linear, 16>::new(
            problem(q(fine), Quat::IDENTITY),
            config,
            &mut nodes,
            Linear,
        ) else {
            panic!("a start rotation of norm about {fine:e} was refused");
        };
        let n = p.nodes()[0].pose().rotation.norm().to_f64();
        let eps = R::EPSILON.to_f64();
        assert!(
            (n - 1.0).abs() <= 4.0 * eps,
            "root rotation norm {n} (start scale {fine:e})"
        );
    }
    // f64: squares subnormal below ~1.5e-154; the threshold is a norm of ~1e-146
    case::<f64>(4.4e-162, 1e-145);
    // f32: squares subnormal below ~1.1e-19; the threshold is a norm of ~3e-16
    case::<f32>(1e-21, 1e-15);
}

/// The `point-box-far-from-origin-f32` bug, written out, in both precisions: a
/// resolution below the rounding of the bounds' coordinates (`64 eps max
/// |coordinate|`) is refused, one above it is accepted, wherever the box is and
/// whatever its size.
#[test]
fn resolution_below_the_coordinates_rounding_is_refused() {
    fn case<R: dqrrt::Real>() {
        let r = R::from_f64;
        let eps = R::EPSILON.to_f64();
        let problem = |at: f64, size: f64| Problem {
            bounds: Bounds::new(
                Vec3::new(r(at), r(-at), r(at)),
                Vec3::new(r(at + size), r(-at + size), r(at + size)),
            ),
            start: Pose {
                translation: Vec3::new(r(at), r(-at), r(at)),
                rotation: Quat::IDENTITY,
            },
            goal: Pose {
                translation: Vec3::new(r(at), r(-at), r(at)),
                rotation: Quat::IDENTITY,
            },
            goal_tolerance: GoalTolerance {
                translation: r(1.0),
                rotation: r(0.05),
            },
            keep_out: &[],
        };
        let config = |res: f64| Config {
            max_step: r(8.0),
            goal_bias: r(0.05),
            w_t: r(1.0),
            w_r: r(10.0),
            edge_resolution: r(res),
            rewire: Rewire::Fixed(r(20.0)),
            max_neighbours: 16,
            seed: 1,
            steering: Steering::Screw,
        };
        let new = |at: f64, size: f64, res: f64| {
            Planner::<R, Linear, 16>::new(
                problem(at, size),
                config(res),
                &mut [Node::<R>::EMPTY; 8],
                Linear,
            )
            .err()
        };
        for at in [-6.97e9f64, 1e5, 3e3] {
            // a point box, and one small enough that an edge's check count
            // stays far below the `u32` limit at either resolution
            for size in [0.0, 1e3 * 64.0 * eps * at.abs()] {
                // the bounds' largest coordinate
                let m = [at, at + size, -at, -at + size]
                    .iter()
                    .fold(0.0f64, |m, c: &f64| m.max(c.abs()));
                let limit = 64.0 * eps * m;
                assert_eq!(
                    new(at, size, limit * 0.5),
                    Some(ConfigError::ResolutionTooFine),
                    "box at {at:e}, size {size}, resolution {:e}",
                    limit * 0.5
                );
                assert_eq!(
                    new(at, size, limit * 2.0),
                    None,
                    "box at {at:e}, size {size}, resolution {:e}",
                    limit * 2.0
                );
            }
        }
    }
    case::<f32>();
    case::<f64>();
}

/// The `grid-edge-times-weight-overflows` bug, written out, in both precisions:
/// for translation weights up to the largest finite one (cell edge times weight
/// finite, overflowing, or with a subnormal inverse), the grid's nearest and
/// radius queries (the radius infinite too) give the linear scan's answers: the
/// same nearest, the same neighbours with the same exact distances.
#[test]
fn grid_agrees_with_linear_for_the_largest_translation_weights() {
    fn case<R: dqrrt::Real>() {
        let r = R::from_f64;
        let max = R::MAX.to_f64();
        // a line box of 8 m, 4 cells of 2 m: `2 m * MAX` overflows
        let bounds = Bounds::new(
            Vec3::new(r(1.0), r(1.0), r(-4.0)),
            Vec3::new(r(1.0), r(1.0), r(4.0)),
        );
        let at = |z: f64, q: Quat<R>| Pose {
            translation: Vec3::new(r(1.0), r(1.0), r(z)),
            rotation: q,
        };
        let h = r(0.5);
        let root = at(4.0, Quat::new(h, h, h, h));
        let turned = at(1.0, Quat::new(r(0.6), r(0.8), R::ZERO, R::ZERO));
        let nodes = [
            Node::new(root, R::ZERO),
            Node::new(root, R::ZERO),
            Node::new(turned, R::ONE),
        ];
        for w_t in [max, max / 1.5, max / 4.0, max / 1e3] {
            let config = Config {
                max_step: r(1.0),
                goal_bias: r(0.05),
                w_t: r(w_t),
                w_r: r(3.0),
                edge_resolution: r(1.0),
                rewire: Rewire::Fixed(R::ZERO),
                max_neighbours: 8,
                seed: 1,
                steering: Steering::Decoupled,
            };
            let metric = dqrrt::Metric {
                w_t: r(w_t),
                w_r: r(3.0),
            };
            let mut words = vec![0u32; Grid::required_words(&bounds, config.neighbour_reach(), 8)];
            let mut g =
                Grid::from_block(config.neighbour_reach(), 8, &mut words).expect("required_words");
            g.reset(&bounds, &metric, 8).expect("reset");
            for (i, n) in nodes.iter().enumerate() {
                g.insert(i as u32, n.pose());
            }
            if w_t == max {
                let edge = g.edge().expect("a layout");
                assert!(
                    !(edge * r(w_t)).is_finite(),
                    "edge {edge:?}: the case is not covered"
                );
            }
            for z in [4.0, 2.0, 0.0, -2.0, -4.0] {
                let q = at(z, Quat::new(r(0.6), R::ZERO, r(0.8), R::ZERO));
                assert_eq!(
                    g.nearest(&nodes, &metric, &q),
                    Linear.nearest(&nodes, &metric, &q),
                    "nearest to z = {z}, w_t {w_t:e}"
                );
                for radius in [R::ZERO, R::ONE, r(max), R::INFINITY] {
                    let mut a = dqrrt::Neighbours::<R, 8>::new(8);
                    let mut b = dqrrt::Neighbours::<R, 8>::new(8);
                    Linear.within(&nodes, &metric, &q, radius, &mut a);
                    g.within(&nodes, &metric, &q, radius, &mut b);
                    // exact distances (the two may defer with different
                    // lower bounds), then compared as sets
                    a.finish(&nodes, &metric, &q);
                    b.finish(&nodes, &metric, &q);
                    let key = |n: &dqrrt::Neighbour<R>| (n.id, n.distance.to_bits_u64());
                    let mut a: Vec<_> = a.as_slice().iter().map(key).collect();
                    let mut b: Vec<_> = b.as_slice().iter().map(key).collect();
                    a.sort_unstable();
                    b.sort_unstable();
                    assert_eq!(b, a, "within {radius:?} of z = {z}, w_t {w_t:e}");
                }
            }
        }
    }
    case::<f64>();
    case::<f32>();
}

/// The planner target's constrained mode on a small docking problem (and on
/// broken constraints): the input survives encoding, and the run and its
/// re-checks (the path against every constraint, re-sampled with the
/// checker's own geometry) pass in both precisions and steerings.
#[test]
fn the_constrained_fuzz_mode_plans_and_rechecks_a_docking_problem() {
    let docking = problem::FuzzConstraints {
        // port (0, -5, 0), axis -y, 20 deg within 30 m, docking point +y 1 m
        approach: Some([0.0, -5.0, 0.0, 0.0, -1.0, 0.0, 0.35, 30.0, 0.0, 1.0, 0.0]),
        alignment: Some([0.0, 1.0, 0.0, 0.2]),
        keep_in: vec![[0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5]],
        keep_out: vec![[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.5]],
    };
    let base = problem::FuzzProblem {
        f32: false,
        shrinking: false,
        decoupled: false,
        capacity: 64,
        iterations: 120,
        max_neighbours: 16,
        seed: 3,
        bounds: [-20.0, -40.0, -20.0, 20.0, 0.0, 20.0],
        start: [3.0, -35.0, 2.0, 1.0, 0.0, 0.0, 0.0],
        goal: [0.0, -8.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        tolerance: [1.0, 0.2],
        max_step: 6.0,
        goal_bias: 0.1,
        w_t: 1.0,
        w_r: 10.0,
        edge_resolution: 0.5,
        rewire: 15.0,
        zones: vec![[0.0, 0.0, 0.0, 4.0]],
        body_world: false,
        body: vec![],
        ellipsoids: vec![],
        constraints: Some(docking.clone()),
    };
    for f32 in [false, true] {
        for decoupled in [false, true] {
            let p = problem::FuzzProblem {
                f32,
                decoupled,
                ..base.clone()
            };
            assert_eq!(problem::FuzzProblem::decode(&p.encode()), p);
            p.exercise();
        }
    }
    let mut bad = docking.clone();
    bad.keep_out[0][6] = 4.0; // half-angle beyond pi
    let p = problem::FuzzProblem {
        constraints: Some(bad),
        ..base.clone()
    };
    assert_eq!(problem::FuzzProblem::decode(&p.encode()), p);
    p.exercise();
}
