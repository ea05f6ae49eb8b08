//! A chaser with a body on random small problems (proptest), in both
//! precisions and both steerings: every path the planner returns in a
//! `BodyWorld` passes the independent checker (`tests/common/checker.rs`,
//! `Spec::with_body`: every edge re-sampled finely with its own rotation,
//! helix and ellipsoid-distance code, every body sphere against every
//! keep-out sphere and ellipsoid).
//!
//! Bodies have 1 to 8 spheres with centres up to 6 m from the origin and
//! radii 0.2 to 2 m; the keep-out zones are up to 8 spheres and up to 4
//! rotated ellipsoids. Problems are built from uniform fractions, so nothing
//! is filtered away: a zone that the body at the start or the goal would
//! come within 1 mm of is dropped (the rest decide whether the body has to
//! turn).

#[path = "common/checker.rs"]
mod checker;
// the planner fuzz target's input format and run, for its body findings
#[path = "../fuzz/src/bytes.rs"]
mod bytes;
#[path = "../fuzz/src/check.rs"]
mod check;
#[path = "../fuzz/src/problem.rs"]
mod problem;

use checker::{Expect, Spec, check_path, ellipsoid_distance, p64, rotate};
use dqrrt::{
    BodyWorld, Bounds, Config, Ellipsoid, GoalTolerance, Linear, Node, Planner, Pose, Problem,
    Quat, Real, Rewire, Sphere, Steering, Vec3,
};
use proptest::prelude::*;

/// The planner's neighbour scratch in these tests.
const K: usize = 16;
type P<'a, R> = Planner<'a, R, Linear, K, BodyWorld<'a, R>>;

/// A random problem, body and configuration, as drawn (f64, fractions).
#[derive(Clone, Debug)]
struct Case {
    planar: bool,
    origin: [f64; 3],
    extent: [f64; 3],
    start: ([f64; 3], [f64; 3]),
    goal: ([f64; 3], [f64; 3]),
    /// `(direction, distance fraction, radius fraction)`.
    body: Vec<([f64; 3], f64, f64)>,
    zones: Vec<([f64; 3], f64)>,
    /// `(centre, semi-axis fractions, rotation)`.
    ellipsoids: Vec<([f64; 3], [f64; 3], [f64; 3])>,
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
        planar in prop::bool::weighted(0.2),
        origin in (-50.0f64..50.0, -50.0f64..50.0, -50.0f64..50.0),
        extent in (12.0f64..40.0, 12.0f64..40.0, 12.0f64..40.0),
        start in (unit3(), unit3()),
        goal in (unit3(), unit3()),
        body in prop::collection::vec((unit3(), 0.0f64..1.0, 0.0f64..1.0), 1..=8),
        zones in prop::collection::vec((unit3(), 0.0f64..1.0), 0..=8),
        ellipsoids in prop::collection::vec((unit3(), unit3(), unit3()), 0..=4),
        tol in (0.5f64..3.0, 0.1f64..3.2),
        max_step in 1.0f64..10.0,
        goal_bias in 0.0f64..0.3,
        w_t in 0.5f64..2.0,
        w_r in 0.0f64..5.0,
        resolution in 0.2f64..1.0,
        rewire in (any::<bool>(), 0.0f64..15.0),
        max_neighbours in 1u32..=K as u32,
        seed in any::<u64>(),
        decoupled in any::<bool>(),
        capacity in 4usize..=64,
        iterations in 0u32..=150,
        plain in any::<bool>(),
    ) -> Case {
        Case {
            planar,
            origin: [origin.0, origin.1, origin.2],
            extent: [extent.0, extent.1, extent.2],
            start, goal, body, zones, ellipsoids, tol, max_step, goal_bias, w_t, w_r,
            resolution, rewire, max_neighbours, seed, decoupled, capacity, iterations, plain,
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
    body: Vec<Sphere<R>>,
    zones: Vec<Sphere<R>>,
    ellipsoids: Vec<Ellipsoid<R>>,
    config: Config<R>,
}

fn v3<R: Real>(a: [f64; 3]) -> Vec3<R> {
    Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]))
}

fn build<R: Real>(c: &Case) -> Built<R> {
    let f = R::from_f64;
    let mut ext = c.extent;
    if c.planar {
        ext[2] = 0.0;
    }
    let at = |u: [f64; 3]| [0, 1, 2].map(|i| c.origin[i] + u[i] * ext[i]);
    let pose = |(u, r): ([f64; 3], [f64; 3])| {
        let q = rotation(r, c.planar);
        Pose {
            translation: v3(at(u)),
            rotation: Quat::new(f(q[0]), f(q[1]), f(q[2]), f(q[3])),
        }
    };
    let (start, goal) = (pose(c.start), pose(c.goal));
    // body: a direction in the cube [-1, 1]^3, scaled to at most 6 m
    let body: Vec<Sphere<R>> = c
        .body
        .iter()
        .map(|(u, d, r)| {
            let dir = u.map(|x| 2.0 * x - 1.0);
            let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
            let k = if n > 1e-9 { 6.0 * d / n } else { 0.0 };
            Sphere {
                center: v3(dir.map(|x| x * k)),
                radius: f(0.2 + 1.8 * r),
            }
        })
        .collect();
    // the body's spheres at a pose, in f64 (the checker's rotation)
    let spheres_at = |p: &Pose<R>| -> Vec<([f64; 3], f64)> {
        let p = p64(p);
        body.iter()
            .map(|s| {
                let o = rotate(p.q, [s.center.x, s.center.y, s.center.z].map(Real::to_f64));
                (
                    [p.t[0] + o[0], p.t[1] + o[1], p.t[2] + o[2]],
                    s.radius.to_f64(),
                )
            })
            .collect()
    };
    let ends = [spheres_at(&start), spheres_at(&goal)].concat();
    let min_ext = ext
        .iter()
        .copied()
        .filter(|&e| e > 0.0)
        .fold(f64::INFINITY, f64::min);
    let mut zones = Vec::new();
    for (u, r) in &c.zones {
        let centre = at(*u);
        let radius = 0.2 + r * 0.2 * min_ext;
        let clear = ends.iter().all(|(w, rho)| {
            let d = (0..3)
                .map(|i| (w[i] - centre[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            d > radius + rho + 1e-3
        });
        if clear {
            zones.push(Sphere {
                center: v3(centre),
                radius: f(radius),
            });
        }
    }
    let mut ellipsoids = Vec::new();
    for (u, a, r) in &c.ellipsoids {
        let q = rotation(*r, false);
        let e = Ellipsoid {
            center: v3(at(*u)),
            semi_axes: v3(a.map(|x| 0.3 + x * 0.2 * min_ext)),
            orientation: Quat::new(f(q[0]), f(q[1]), f(q[2]), f(q[3])),
        };
        let (ec, ea) = (
            [e.center.x, e.center.y, e.center.z].map(Real::to_f64),
            [e.semi_axes.x, e.semi_axes.y, e.semi_axes.z].map(Real::to_f64),
        );
        let eq = e.orientation.to_array().map(Real::to_f64);
        if ends
            .iter()
            .all(|(w, rho)| ellipsoid_distance(*w, ec, ea, eq) > rho + 1e-3)
        {
            ellipsoids.push(e);
        }
    }
    let lo = c.origin;
    let hi = [0, 1, 2].map(|i| c.origin[i] + ext[i]);
    Built {
        plain: c.plain,
        bounds: Bounds::new(v3(lo), v3(hi)),
        start,
        goal,
        tol: GoalTolerance {
            translation: f(c.tol.0),
            rotation: f(c.tol.1),
        },
        body,
        zones,
        ellipsoids,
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
    /// The problem with the zones in it (for the checker); the planner gets
    /// it with `keep_out` empty, the world holding the zones.
    fn problem<'a>(&self, keep_out: &'a [Sphere<R>]) -> Problem<'a, R> {
        Problem {
            bounds: self.bounds,
            start: self.start,
            goal: self.goal,
            goal_tolerance: self.tol,
            keep_out,
        }
    }

    fn planner<'a>(&'a self, nodes: &'a mut [Node<R>]) -> P<'a, R> {
        let world = BodyWorld::new(&self.body, &self.zones, &self.ellipsoids);
        match P::with_world(self.problem(&[]), self.config, nodes, Linear, world) {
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

    fn spec(&self) -> Spec {
        Spec::new(&self.problem(&self.zones), &self.config).with_body(&self.body, &self.ellipsoids)
    }
}

fn path_of<R: Real>(p: &P<'_, R>) -> Option<Vec<Pose<R>>> {
    let n = p.path_len()?;
    let mut out = vec![Pose::IDENTITY; n];
    assert_eq!(p.path(&mut out), Ok(n));
    Some(out)
}

fn body_paths_check<R: Real>(c: &Case) -> Result<(), TestCaseError> {
    let b = build::<R>(c);
    let spec = b.spec();
    let mut nodes = vec![Node::<R>::EMPTY; c.capacity];
    let mut p = b.planner(&mut nodes);
    // check the path every time it changes, not only at the end
    let mut last = None;
    for _ in 0..c.iterations {
        let pr = p.step();
        if pr.solved && last != Some(pr.best_cost.to_bits_u64()) {
            last = Some(pr.best_cost.to_bits_u64());
            let path = path_of(&p).ok_or_else(|| TestCaseError::fail("solved without a path"))?;
            let expect = Expect {
                cost: Some(pr.best_cost.to_f64()),
                reaches_goal: true,
            };
            if let Err(v) = check_path(&spec, &path, expect) {
                return Err(TestCaseError::fail(format!(
                    "path of {} poses fails the checker: {v}",
                    path.len()
                )));
            }
        }
    }
    Ok(())
}

/// 64 cases unless `PROPTEST_CASES` says otherwise (as `planner_props`).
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
    fn paths_with_a_body_pass_the_independent_checker(c in case(), f32 in any::<bool>()) {
        if f32 { body_paths_check::<f32>(&c)? } else { body_paths_check::<f64>(&c)? }
    }
}

/// The property is only as good as the cases: this draws 100 cases from
/// the same strategy (deterministic runner) and checks that enough of them
/// solve with a path of at least 3 poses, keep zones of both kinds, and
/// have a body that binds: some tree pose where the body is refused but the
/// point (the same pose, no body) would be allowed.
#[test]
fn the_random_body_cases_exercise_the_property() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let (mut solved, mut long_path, mut spheres, mut ells, mut binds) = (0, 0, 0, 0, 0);
    for _ in 0..100 {
        let c = case()
            .new_tree(&mut runner)
            .map(|t| t.current())
            .unwrap_or_else(|e| panic!("{e}"));
        let b = build::<f64>(&c);
        let mut nodes = vec![Node::<f64>::EMPTY; c.capacity];
        let mut p = b.planner(&mut nodes);
        // poses the point could take but the body cannot: sampled around
        // the tree's nodes with fresh rotations, in the tree as it stands
        // when first solved (pruning then starts removing nodes) or at the end
        let point = BodyWorld::new(&[], &b.zones, &b.ellipsoids);
        let body = BodyWorld::new(&b.body, &b.zones, &b.ellipsoids);
        let mut rng = dqrrt::Rng::new(c.seed);
        let mut bound = None;
        for _ in 0..c.iterations {
            if p.step().solved {
                break;
            }
        }
        bound.get_or_insert_with(|| {
            p.nodes().iter().any(|n| {
                use dqrrt::World;
                let q = Pose {
                    translation: n.pose().translation,
                    rotation: rng.rotation(),
                };
                point.is_valid(&q) && !body.is_valid(&q)
            })
        });
        let left = c.iterations.saturating_sub(p.progress().iterations);
        let pr = p.run(left);
        solved += usize::from(pr.solved);
        long_path += usize::from(p.path_len().is_some_and(|n| n >= 3));
        spheres += usize::from(!b.zones.is_empty());
        ells += usize::from(!b.ellipsoids.is_empty());
        binds += usize::from(bound == Some(true));
    }
    eprintln!(
        "of 100: solved {solved}, path >= 3 poses {long_path}, with spheres {spheres}, with ellipsoids {ells}, body binds {binds}"
    );
    assert!(solved >= 25 && long_path >= 10 && spheres >= 50 && ells >= 50 && binds >= 30);
}
