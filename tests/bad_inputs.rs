//! The bad-input table (docs/robustness.md): one test per row. Each test
//! feeds one class of bad input, asserts the documented answer, and then
//! shows that the planner (or a fresh one on the same, untouched storage)
//! still solves a valid problem, with the path verified by the independent
//! re-check of `fuzz/src/check.rs`.
//!
//! Most rows run in both precisions through a generic function.

#[path = "../fuzz/src/check.rs"]
mod check;

use check::{PathSpec, check_path};
use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Linear, Node, PathError, Planner, Pose, Problem,
    Quat, Real, Rewire, Sphere, Steering, Vec3,
};

/// Nodes in the valid problem's arena.
const CAP: usize = 256;
/// Iterations that solve the valid problem (checked by `valid_problem_solves`).
const ITERS: u32 = 600;

fn v<R: Real>(x: f64, y: f64, z: f64) -> Vec3<R> {
    Vec3::new(R::from_f64(x), R::from_f64(y), R::from_f64(z))
}

fn pose<R: Real>(x: f64, y: f64, z: f64, q: [f64; 4]) -> Pose<R> {
    let f = R::from_f64;
    Pose {
        translation: v(x, y, z),
        rotation: Quat::new(f(q[0]), f(q[1]), f(q[2]), f(q[3])),
    }
}

const ID: [f64; 4] = [1.0, 0.0, 0.0, 0.0];
/// 90 degrees about z.
const RZ90: [f64; 4] = [
    core::f64::consts::FRAC_1_SQRT_2,
    0.0,
    0.0,
    core::f64::consts::FRAC_1_SQRT_2,
];

/// One sphere between start and goal.
fn zones<R: Real>() -> [Sphere<R>; 1] {
    [Sphere {
        center: v(0.0, 0.0, 0.0),
        radius: R::from_f64(2.0),
    }]
}

/// A small valid problem: from (-6, 0, 0) to (6, 0, 0) turning 90 degrees,
/// around one sphere.
fn problem<R: Real>(keep_out: &[Sphere<R>]) -> Problem<'_, R> {
    Problem {
        bounds: Bounds::new(v(-10.0, -10.0, -10.0), v(10.0, 10.0, 10.0)),
        start: pose(-6.0, 0.0, 0.0, ID),
        goal: pose(6.0, 0.0, 0.0, RZ90),
        goal_tolerance: GoalTolerance {
            translation: R::from_f64(0.5),
            rotation: R::from_f64(0.1),
        },
        keep_out,
    }
}

fn config<R: Real>() -> Config<R> {
    let f = R::from_f64;
    Config {
        max_step: f(4.0),
        goal_bias: f(0.1),
        w_t: R::ONE,
        w_r: R::ONE,
        edge_resolution: f(0.25),
        rewire: Rewire::Fixed(f(6.0)),
        max_neighbours: 16,
        seed: 1,
        steering: Steering::Screw,
    }
}

type P<'a, R> = Planner<'a, R, Linear, 16>;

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

/// Runs the planner until solved (at most `ITERS` iterations) and verifies
/// the path independently; returns the path.
fn solve_and_verify<R: Real>(p: &mut P<'_, R>, zones: &[Sphere<R>]) -> Vec<Pose<R>> {
    for _ in 0..ITERS {
        if p.step().solved {
            break;
        }
    }
    let n = p.path_len().expect("the valid problem is solved");
    let mut out = vec![Pose::IDENTITY; n];
    assert_eq!(p.path(&mut out), Ok(n));
    if let Err(e) = check_path(&spec(p, zones), &out) {
        panic!("path fails the independent re-check: {e:?}");
    }
    out
}

/// After an error from `Planner::new`: the storage is as it was, and a fresh
/// planner on it solves the valid problem.
fn fresh_planner_works<R: Real>(nodes: &mut [Node<R>], before: &[Node<R>]) {
    assert!(
        nodes == before,
        "a failed Planner::new wrote to the storage"
    );
    let z = zones::<R>();
    let mut p = P::new(problem(&z), config(), nodes, Linear).expect("valid problem accepted");
    solve_and_verify(&mut p, &z);
}

/// `Planner::new` must fail with `want`; then a fresh planner works.
fn rejects<R: Real>(problem: Problem<'_, R>, config: Config<R>, want: ConfigError) {
    let mut nodes = vec![Node::<R>::EMPTY; CAP];
    let before = nodes.clone();
    let got = P::new(problem, config, &mut nodes, Linear).err();
    assert_eq!(got, Some(want));
    fresh_planner_works(&mut nodes, &before);
}

fn both(f32_case: fn(), f64_case: fn()) {
    f32_case();
    f64_case();
}

/// Sets one configuration field to a value.
type SetTo<R> = fn(&mut Config<R>, R);
/// Changes a configuration.
type Set<R> = fn(&mut Config<R>);

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

#[test]
fn valid_problem_solves() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut p = P::new(problem(&z), config(), &mut nodes, Linear).expect("accepted");
        let path = solve_and_verify(&mut p, &z);
        // the straight start-goal segment crosses the sphere: a path of one
        // edge must be a screw edge that bends round it (this one's helix is
        // a quarter turn about z, whose arc passes 2.49 m off the axis)
        if let [a, b] = path[..] {
            let mid = dqrrt::Edge::new(Steering::Screw, &a, &b).at(R::HALF);
            assert!(
                mid.translation.norm() > R::from_f64(2.0),
                "a one-edge path through the sphere"
            );
        } else {
            assert!(path.len() >= 3, "a path of {} poses", path.len());
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn non_finite_bounds_are_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for bad in BAD {
            for axis in 0..6 {
                let mut p = problem(&z);
                let c = if axis < 3 {
                    &mut p.bounds.min
                } else {
                    &mut p.bounds.max
                };
                match axis % 3 {
                    0 => c.x = R::from_f64(bad),
                    1 => c.y = R::from_f64(bad),
                    _ => c.z = R::from_f64(bad),
                }
                rejects(p, config(), ConfigError::BoundsNotFinite);
            }
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn non_finite_start_or_goal_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for bad in BAD {
            for k in 0..7 {
                let set = |p: &mut Pose<R>| {
                    let b = R::from_f64(bad);
                    match k {
                        0 => p.translation.x = b,
                        1 => p.translation.y = b,
                        2 => p.translation.z = b,
                        3 => p.rotation.w = b,
                        4 => p.rotation.x = b,
                        5 => p.rotation.y = b,
                        _ => p.rotation.z = b,
                    }
                };
                let mut p = problem(&z);
                set(&mut p.start);
                rejects(p, config(), ConfigError::StartInvalid);
                let mut p = problem(&z);
                set(&mut p.goal);
                rejects(p, config(), ConfigError::GoalInvalid);
            }
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn non_finite_tolerance_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for bad in BAD.into_iter().chain([-1.0, -1e-30]) {
            let mut p = problem(&z);
            p.goal_tolerance.translation = R::from_f64(bad);
            rejects(p, config(), ConfigError::GoalToleranceInvalid);
            let mut p = problem(&z);
            p.goal_tolerance.rotation = R::from_f64(bad);
            rejects(p, config(), ConfigError::GoalToleranceInvalid);
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn non_finite_keep_out_is_rejected() {
    fn case<R: Real>() {
        for bad in BAD {
            for k in 0..4 {
                let mut z = zones::<R>();
                let b = R::from_f64(bad);
                match k {
                    0 => z[0].center.x = b,
                    1 => z[0].center.y = b,
                    2 => z[0].center.z = b,
                    _ => z[0].radius = b,
                }
                rejects(problem(&z), config(), ConfigError::KeepOutInvalid);
            }
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn non_finite_config_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for bad in BAD {
            let b = R::from_f64(bad);
            let cases: [(SetTo<R>, ConfigError); 7] = [
                (|c, b| c.max_step = b, ConfigError::MaxStepInvalid),
                (|c, b| c.goal_bias = b, ConfigError::GoalBiasInvalid),
                (|c, b| c.w_t = b, ConfigError::TranslationWeightInvalid),
                (|c, b| c.w_r = b, ConfigError::RotationWeightInvalid),
                (
                    |c, b| c.edge_resolution = b,
                    ConfigError::EdgeResolutionInvalid,
                ),
                (
                    |c, b| c.rewire = Rewire::Fixed(b),
                    ConfigError::RewireRadiusInvalid,
                ),
                (
                    |c, b| c.rewire = Rewire::Shrinking { gamma: b },
                    ConfigError::RewireRadiusInvalid,
                ),
            ];
            for (set, want) in cases {
                let mut c = config::<R>();
                set(&mut c, b);
                rejects(problem(&z), c, want);
            }
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn inverted_bounds_are_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for axis in 0..3 {
            let mut p = problem(&z);
            let (lo, hi) = (R::from_f64(10.0), R::from_f64(-10.0));
            match axis {
                0 => (p.bounds.min.x, p.bounds.max.x) = (lo, hi),
                1 => (p.bounds.min.y, p.bounds.max.y) = (lo, hi),
                _ => (p.bounds.min.z, p.bounds.max.z) = (lo, hi),
            }
            rejects(p, config(), ConfigError::BoundsInverted);
        }
    }
    both(case::<f32>, case::<f64>);
}

/// A box of zero volume (`min == max` on every axis) is a rotation-only
/// problem: accepted when start and goal sit at that point, and every path
/// stays there; a start elsewhere is out of bounds.
#[test]
fn zero_size_bounds_are_a_rotation_only_problem() {
    fn case<R: Real>() {
        let z: [Sphere<R>; 0] = [];
        let at = v::<R>(1.0, 2.0, 3.0);
        let mut p = problem(&z);
        p.bounds = Bounds::new(at, at);
        p.start.translation = at;
        p.goal.translation = at;
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut pl = P::new(p, config(), &mut nodes, Linear)
            .expect("a point box is a valid rotation-only problem");
        let path = solve_and_verify(&mut pl, &z);
        assert!(
            path.iter().all(|q| q.translation == at),
            "a rotation-only path moved"
        );
        let mut p = problem(&z);
        p.bounds = Bounds::new(at, at);
        p.goal.translation = at;
        rejects(p, config(), ConfigError::StartOutOfBounds);
    }
    both(case::<f32>, case::<f64>);
}

/// A non-unit quaternion is normalised (the planner's problem holds the unit
/// one); a zero one is rejected; so is one whose norm under- or overflows.
#[test]
fn non_unit_quaternions_are_normalised_and_zero_ones_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut p = problem(&z);
        p.start.rotation = Quat::new(R::from_f64(3.0), R::ZERO, R::ZERO, R::ZERO);
        p.goal.rotation = p.goal.rotation.scale(R::from_f64(0.01));
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut pl =
            P::new(p, config(), &mut nodes, Linear).expect("non-unit quaternions are accepted");
        assert_eq!(pl.problem().start.rotation, Quat::IDENTITY);
        let g = pl.problem().goal.rotation;
        assert!(
            (g.norm().to_f64() - 1.0).abs() < 1e-6
                && g.angle_to(pose::<R>(0.0, 0.0, 0.0, RZ90).rotation).to_f64() < 1e-3
        );
        solve_and_verify(&mut pl, &z);
        for q in [Quat::ZERO, Quat::new(R::MAX, R::MAX, R::ZERO, R::ZERO)] {
            let mut p = problem(&z);
            p.start.rotation = q;
            rejects(p, config(), ConfigError::StartInvalid);
            let mut p = problem(&z);
            p.goal.rotation = q;
            rejects(p, config(), ConfigError::GoalInvalid);
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn start_or_goal_outside_bounds_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for x in [-10.5, 10.5] {
            let mut p = problem(&z);
            p.start.translation.x = R::from_f64(x);
            rejects(p, config(), ConfigError::StartOutOfBounds);
            let mut p = problem(&z);
            p.goal.translation.y = R::from_f64(x);
            rejects(p, config(), ConfigError::GoalOutOfBounds);
        }
    }
    both(case::<f32>, case::<f64>);
}

/// Inside a zone, or exactly on its surface, is a collision.
#[test]
fn start_or_goal_in_a_keep_out_zone_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        for x in [0.0, 1.0, -2.0, 2.0] {
            let mut p = problem(&z);
            p.start.translation = v(x, 0.0, 0.0);
            rejects(p, config(), ConfigError::StartInCollision);
            let mut p = problem(&z);
            p.goal.translation = v(0.0, x, 0.0);
            rejects(p, config(), ConfigError::GoalInCollision);
        }
    }
    both(case::<f32>, case::<f64>);
}

#[test]
fn zero_or_negative_radius_is_rejected() {
    fn case<R: Real>() {
        for r in [0.0, -0.0, -1.0, -1e-30] {
            let mut z = zones::<R>();
            z[0].radius = R::from_f64(r);
            rejects(problem(&z), config(), ConfigError::KeepOutInvalid);
        }
    }
    both(case::<f32>, case::<f64>);
}

/// The goal inside the union of overlapping zones (inside the second only).
#[test]
fn overlapping_zones_covering_the_goal_are_rejected() {
    fn case<R: Real>() {
        let z = [
            Sphere {
                center: v(4.0, 0.0, 0.0),
                radius: R::from_f64(1.5),
            },
            Sphere {
                center: v(5.5, 0.0, 0.0),
                radius: R::from_f64(1.0),
            },
            Sphere {
                center: v(6.5, 0.0, 0.0),
                radius: R::from_f64(1.0),
            },
        ];
        rejects(problem(&z), config(), ConfigError::GoalInCollision);
    }
    both(case::<f32>, case::<f64>);
}

/// A goal sealed in a shell of overlapping spheres (outside every one, so
/// accepted) cannot be reached: the planner runs, stays consistent, never
/// reports a solution, and the path calls say so.
#[test]
fn unreachable_goal_is_never_solved() {
    fn case<R: Real>() {
        // a shell of radius 2.5 around the goal: 26 spheres of radius 1.6
        // at the cube's face, edge and corner directions (gaps < 0 everywhere)
        let g = [6.0, 0.0, 0.0];
        let mut z = Vec::new();
        for i in -1i32..=1 {
            for j in -1i32..=1 {
                for k in -1i32..=1 {
                    if (i, j, k) == (0, 0, 0) {
                        continue;
                    }
                    let n = f64::from(i * i + j * j + k * k).sqrt();
                    let s = 2.5 / n;
                    let c = v::<R>(
                        g[0] + s * f64::from(i),
                        g[1] + s * f64::from(j),
                        g[2] + s * f64::from(k),
                    );
                    z.push(Sphere {
                        center: c,
                        radius: R::from_f64(1.6),
                    });
                }
            }
        }
        let mut p = problem(&z);
        p.bounds = Bounds::new(v(-10.0, -10.0, -10.0), v(10.0, 10.0, 10.0));
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut pl =
            P::new(p, config(), &mut nodes, Linear).expect("the goal is outside every zone");
        for _ in 0..ITERS {
            let pr = pl.step();
            assert!(!pr.solved && pr.best_cost == R::INFINITY);
        }
        assert_eq!(pl.path_len(), None);
        let mut out = vec![Pose::IDENTITY; CAP];
        assert_eq!(pl.path(&mut out), Err(PathError::NoSolution));
        assert_eq!(pl.dense_path_len(R::ONE), Err(PathError::NoSolution));
        assert_eq!(pl.dense_path(R::ONE, &mut out), Err(PathError::NoSolution));
        // no node got inside the shell
        for n in pl.nodes() {
            let t = n.pose().translation;
            let d = ((t.x.to_f64() - g[0]).powi(2) + t.y.to_f64().powi(2) + t.z.to_f64().powi(2))
                .sqrt();
            assert!(d > 2.5, "a node at {d} m from the sealed goal");
        }
        drop(pl);
        let before = nodes.clone();
        fresh_planner_works(&mut nodes, &before);
    }
    both(case::<f32>, case::<f64>);
}

/// No storage at all; and a one-node arena, which is full at once: every
/// iteration only rewires, the root stays alone.
#[test]
fn zero_capacity_is_rejected_and_one_works() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut none: [Node<R>; 0] = [];
        assert_eq!(
            P::new(problem(&z), config(), &mut none, Linear).err(),
            Some(ConfigError::ZeroCapacity)
        );
        let mut one = [Node::<R>::EMPTY; 1];
        let mut p =
            P::new(problem(&z), config(), &mut one, Linear).expect("one node is enough to start");
        let pr = p.run(50);
        assert!(pr.full && pr.nodes == 1 && pr.iterations == 50 && !pr.solved);
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let before = nodes.clone();
        fresh_planner_works(&mut nodes, &before);
    }
    both(case::<f32>, case::<f64>);
}

/// Too-small buffers: `BufferTooSmall { needed }` with the exact length,
/// nothing written past it; the same planner then copies into the right
/// buffer and keeps planning. Also the neighbour cap: 0 or above `K`.
#[test]
fn too_small_buffers_report_the_needed_length() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut p = P::new(problem(&z), config(), &mut nodes, Linear).expect("accepted");
        let path = solve_and_verify(&mut p, &z);
        let n = path.len();
        let marker = pose::<R>(9.0, 9.0, 9.0, ID);
        for len in [0, 1, n - 1] {
            let mut out = vec![marker; len];
            assert_eq!(
                p.path(&mut out),
                Err(PathError::BufferTooSmall { needed: n })
            );
            assert!(out.iter().all(|q| *q == marker), "a failed path() wrote");
        }
        let sp = R::from_f64(0.5);
        let m = p.dense_path_len(sp).expect("solved");
        assert!(m >= n);
        let mut out = vec![marker; m - 1];
        assert_eq!(
            p.dense_path(sp, &mut out),
            Err(PathError::BufferTooSmall { needed: m })
        );
        assert!(
            out.iter().all(|q| *q == marker),
            "a failed dense_path() wrote"
        );
        // still works: the right buffers, and more planning
        let mut out = vec![marker; m];
        assert_eq!(p.dense_path(sp, &mut out), Ok(m));
        assert!(out.iter().all(|q| q.is_finite()) && out[0] == path[0]);
        let before = p.best_cost();
        p.run(50);
        assert!(p.best_cost() <= before);
        solve_and_verify(&mut p, &z);
        // the neighbour scratch: 0 and above the planner's K = 16
        for cap in [0, 17, u32::MAX] {
            let mut c = config::<R>();
            c.max_neighbours = cap;
            rejects(problem(&z), c, ConfigError::NeighbourCapInvalid);
        }
    }
    both(case::<f32>, case::<f64>);
}

/// `run(0)` does nothing. `run(n)` runs exactly `n` iterations, so its work
/// is `n` times the per-iteration bound: the call is bounded by its argument,
/// and `run(u32::MAX)` means about 4.3e9 iterations in one call (it is not
/// run here). A cyclic executive gives each frame a small budget; splitting
/// a budget over frames gives bit for bit the same tree as one long call,
/// shown here on a small arena that fills (so the rewire-only iterations of
/// a full arena are covered too), and with pruning freeing its slots.
#[test]
fn iteration_counts_zero_and_budget_splitting() {
    // pruning on (the default: a solved run then removes nodes) and off (the
    // arena fills and stays full)
    fn case<R: Real>(prune: bool) {
        let z = zones::<R>();
        let mut a = vec![Node::<R>::EMPTY; 32];
        let mut pa = P::new(problem(&z), config(), &mut a, Linear).expect("accepted");
        pa.set_pruning(prune);
        let before = pa.progress();
        assert_eq!(pa.run(0), before);
        assert_eq!(pa.nodes().len(), before.nodes as usize);
        let one = pa.run(400);
        assert_eq!(one.iterations, 400);
        if prune {
            assert!(pa.removed_nodes().0 > 0, "nothing pruned");
        } else {
            assert!(one.full);
        }
        let mut b = vec![Node::<R>::EMPTY; 32];
        let mut pb = P::new(problem(&z), config(), &mut b, Linear).expect("accepted");
        pb.set_pruning(prune);
        let mut last = pb.progress();
        for frame in 0..100 {
            // budgets 0..7 per frame, 400 in all
            let k = if frame == 99 {
                400 - last.iterations
            } else {
                (frame % 8).min(400 - last.iterations)
            };
            let pr = pb.run(k);
            assert_eq!(
                pr.iterations,
                last.iterations + k,
                "run({k}) ran another count"
            );
            last = pr;
        }
        assert_eq!(last, one);
        assert!(pa.nodes() == pb.nodes(), "split budgets gave another tree");
        assert_eq!(pa.step().iterations, 401);
    }
    both(|| case::<f32>(true), || case::<f64>(true));
    both(|| case::<f32>(false), || case::<f64>(false));
}

/// Zero-valued knobs: goal tolerances of 0 are accepted (only the exact goal
/// pose counts, which goal-biased sampling reaches); a zero spacing, step,
/// resolution or translation weight is rejected; a zero rotation weight,
/// rewire radius and goal bias are legal.
#[test]
fn zero_tolerances_and_zero_knobs() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut p = problem(&z);
        p.goal_tolerance = GoalTolerance {
            translation: R::ZERO,
            rotation: R::ZERO,
        };
        let mut c = config::<R>();
        c.goal_bias = R::from_f64(0.3);
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut pl = P::new(p, c, &mut nodes, Linear).expect("zero tolerances are accepted");
        let path = solve_and_verify(&mut pl, &z);
        assert_eq!(
            path.last(),
            Some(&pl.problem().goal),
            "tolerance 0: the path ends exactly at the goal"
        );
        assert_eq!(pl.dense_path_len(R::ZERO), Err(PathError::SpacingInvalid));
        let mut out = vec![Pose::IDENTITY; 8];
        assert_eq!(
            pl.dense_path(R::ZERO, &mut out),
            Err(PathError::SpacingInvalid)
        );
        for bad in [-1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let marker = pose::<R>(9.0, 9.0, 9.0, ID);
            let mut out = vec![marker; 8];
            assert_eq!(
                pl.dense_path(R::from_f64(bad), &mut out),
                Err(PathError::SpacingInvalid)
            );
            assert_eq!(
                pl.dense_path_len(R::from_f64(bad)),
                Err(PathError::SpacingInvalid)
            );
            assert!(
                out.iter().all(|q| *q == marker),
                "a failed dense_path() wrote"
            );
        }
        assert!(
            pl.dense_path_len(R::ONE).is_ok(),
            "still works after SpacingInvalid"
        );
        drop(pl);
        let zero: [(Set<R>, ConfigError); 4] = [
            (|c| c.max_step = R::ZERO, ConfigError::MaxStepInvalid),
            (
                |c| c.edge_resolution = R::ZERO,
                ConfigError::EdgeResolutionInvalid,
            ),
            (|c| c.w_t = R::ZERO, ConfigError::TranslationWeightInvalid),
            (
                |c| c.goal_bias = -R::from_f64(0.1),
                ConfigError::GoalBiasInvalid,
            ),
        ];
        for (set, want) in zero {
            let mut c = config::<R>();
            set(&mut c);
            rejects(problem(&z), c, want);
        }
        let legal: [Set<R>; 3] = [
            |c| c.w_r = R::ZERO,
            |c| c.rewire = Rewire::Fixed(R::ZERO),
            |c| c.rewire = Rewire::Shrinking { gamma: R::ZERO },
        ];
        for set in legal {
            let mut c = config::<R>();
            set(&mut c);
            let mut nodes = vec![Node::<R>::EMPTY; CAP];
            let mut pl = P::new(problem(&z), c, &mut nodes, Linear).expect("legal zero accepted");
            pl.run(200);
            if pl.progress().solved {
                solve_and_verify(&mut pl, &z);
            }
        }
        let mut c = config::<R>();
        c.goal_bias = R::ZERO;
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut p = problem(&z);
        p.goal_tolerance = GoalTolerance {
            translation: R::ZERO,
            rotation: R::ZERO,
        };
        let mut pl = P::new(p, c, &mut nodes, Linear).expect("accepted");
        // the goal edge reaches the exact goal pose itself
        assert!(pl.run(300).solved, "the goal edge missed an exact goal");
        solve_and_verify(&mut pl, &z);
        pl.set_goal_edge(false);
        pl.reset();
        assert!(
            !pl.run(300).solved,
            "without goal bias and the goal edge an exact goal is never sampled"
        );
    }
    both(case::<f32>, case::<f64>);
}

/// Planar bounds with a start or goal that rotates off the plane's normal.
#[test]
fn out_of_plane_rotation_in_a_planar_problem_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let planar = |z| {
            let mut p = problem(z);
            p.bounds.min.z = R::ZERO;
            p.bounds.max.z = R::ZERO;
            p
        };
        let rx = [
            core::f64::consts::FRAC_1_SQRT_2,
            core::f64::consts::FRAC_1_SQRT_2,
            0.0,
            0.0,
        ];
        let mut p = planar(&z);
        p.start.rotation = pose::<R>(0.0, 0.0, 0.0, rx).rotation;
        rejects(p, config(), ConfigError::NotPlanar);
        let mut p = planar(&z);
        p.goal.rotation = pose::<R>(0.0, 0.0, 0.0, rx).rotation;
        rejects(p, config(), ConfigError::NotPlanar);
        // the goal's rotation about z is fine
        let mut nodes = vec![Node::<R>::EMPTY; CAP];
        let mut pl =
            P::new(planar(&z), config(), &mut nodes, Linear).expect("in-plane problem accepted");
        let path = solve_and_verify(&mut pl, &z);
        assert!(path.iter().all(|q| q.translation.z.abs().to_f64() < 1e-3));
    }
    both(case::<f32>, case::<f64>);
}

/// Bounds so large for the resolution that an edge would need more than
/// `u32` checks (and bounds whose diagonal overflows) are refused instead of
/// making an iteration's work unbounded.
#[test]
fn resolution_too_fine_for_the_bounds_is_rejected() {
    fn case<R: Real>() {
        let z = zones::<R>();
        let mut c = config::<R>();
        c.edge_resolution = R::from_f64(1e-9);
        rejects(problem(&z), c, ConfigError::ResolutionTooFine);
        let mut p = problem(&z);
        p.bounds = Bounds::new(
            v(-1.0, -1.0, -1.0).scale(R::MAX),
            v(1.0, 1.0, 1.0).scale(R::MAX),
        );
        rejects(p, config(), ConfigError::ResolutionTooFine);
    }
    both(case::<f32>, case::<f64>);
}

/// More node slots than the packed links can address (`MAX_NODES`,
/// 2^21 - 1): refused, storage untouched; exactly `MAX_NODES` is accepted
/// and plans; a fresh planner on the first slots of the same storage works.
/// (`f32` only: the arena is 84 MB.)
#[test]
fn capacity_above_max_nodes_is_rejected() {
    use dqrrt::tree::MAX_NODES;
    let z = zones::<f32>();
    let mut nodes = vec![Node::<f32>::EMPTY; MAX_NODES + 1];
    let got = P::new(problem(&z), config(), &mut nodes, Linear).err();
    assert_eq!(got, Some(ConfigError::CapacityTooLarge));
    assert!(
        nodes.iter().all(|n| *n == Node::EMPTY),
        "a failed Planner::new wrote"
    );
    {
        let exact = nodes.get_mut(..MAX_NODES).expect("MAX_NODES slots");
        let mut p = P::new(problem(&z), config(), exact, Linear).expect("MAX_NODES accepted");
        let pr = p.run(20);
        assert!(pr.iterations == 20 && pr.nodes > 1 && !pr.full);
    }
    let small = nodes.get_mut(..CAP).expect("CAP slots");
    // the slots were used by the run above: a fresh planner takes them over
    let mut p = P::new(problem(&z), config(), small, Linear).expect("accepted");
    solve_and_verify(&mut p, &z);
}
