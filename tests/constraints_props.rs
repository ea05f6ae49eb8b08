//! Rendezvous constraints (`ConstrainedWorld`): with no constraint the
//! wrapper plans the inner world's bits; a docking scene (corridor,
//! alignment, camera keep-in, star-tracker Sun keep-out) is solved with
//! both steerings, and every planned path satisfies every constraint and
//! the spheres under fine re-sampling with this file's own geometry (the
//! checker's rotation and helix, angles from dot and cross products); random
//! edges accepted by the world are clean under the same re-sampling; starts
//! and goals breaking a constraint are refused with the constraint named.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, P64, Path64, Spec, V3, check_path, p64, qdot, rotate, rotation_at};
use dqrrt::{
    Alignment, Approach, BodyWorld, Bounds, Config, ConfigError, ConstrainedWorld, Constraint,
    Constraints, EdgeQuery, GoalTolerance, KeepIn, KeepOutCone, Limits, Linear, Node, Planner,
    Pose, Problem, Quat, Scope, Sphere, SphereWorld, Steering, Vec3, World,
};
use proptest::prelude::*;
use scenario::Scenario;

const STEERINGS: [Steering; 2] = [Steering::Screw, Steering::Decoupled];

fn v(x: f64, y: f64, z: f64) -> Vec3<f64> {
    Vec3::new(x, y, z)
}

fn a3(x: Vec3<f64>) -> V3 {
    [x.x, x.y, x.z]
}

// ---- this file's own geometry ----

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// The angle between two vectors, from the normalised dot product.
fn angle_between(a: V3, b: V3) -> f64 {
    (dot(a, b) / (norm(a) * norm(b))).clamp(-1.0, 1.0).acos()
}

/// The smallest margin (rad; m for nothing) of every constraint at one pose
/// `(t, q)`: negative when one is broken.
fn worst_margin(c: &Constraints<'_, f64>, t: V3, q: [f64; 4]) -> f64 {
    let mut m = f64::INFINITY;
    if let Some(a) = &c.approach {
        let w = sub(add(t, rotate(q, a3(a.body_point))), a3(a.port));
        if norm(w) <= a.radius {
            m = m.min(a.half_angle - angle_between(w, a3(a.axis)));
            if let Some(al) = &a.alignment {
                let axis = a3(a.axis);
                let neg = [-axis[0], -axis[1], -axis[2]];
                m = m.min(al.half_angle - angle_between(rotate(q, a3(al.body_axis)), neg));
            }
        }
    }
    for k in c.keep_in {
        m = m.min(k.half_angle - angle_between(rotate(q, a3(k.body_axis)), sub(a3(k.target), t)));
    }
    for k in c.keep_out {
        m = m.min(angle_between(rotate(q, a3(k.body_axis)), a3(k.direction)) - k.half_angle);
    }
    m
}

/// The smallest margin along the edge `a -> b`, `n + 1` evenly spaced
/// poses, with the checker's helix / line and rotation.
fn edge_worst(c: &Constraints<'_, f64>, steering: Steering, a: &P64, b: &P64, n: u32) -> f64 {
    let flip = qdot(a.q, b.q) < 0.0;
    let path = Path64::new(steering, a, b, flip);
    (0..=n)
        .map(|i| {
            let s = f64::from(i) / f64::from(n);
            worst_margin(c, path.at(s), rotation_at(a.q, b.q, flip, s))
        })
        .fold(f64::INFINITY, f64::min)
}

// ---- the docking scene ----

/// Port on the target's -y face (axis -y), corridor 15 deg within 60 m,
/// alignment 5 deg of the chaser's +y docking axis, a camera on +y kept
/// within 20 deg of the target's centre, a star tracker on +z kept 30 deg
/// from a Sun on +x.
fn docking() -> (Approach<f64>, [KeepIn<f64>; 1], [KeepOutCone<f64>; 1]) {
    (
        Approach {
            port: v(0.0, -5.0, 0.0),
            axis: v(0.0, -1.0, 0.0),
            half_angle: 15f64.to_radians(),
            radius: 60.0,
            body_point: v(0.0, 1.0, 0.0),
            alignment: Some(Alignment {
                body_axis: v(0.0, 1.0, 0.0),
                half_angle: 5f64.to_radians(),
            }),
        },
        [KeepIn {
            body_axis: v(0.0, 1.0, 0.0),
            target: v(0.0, 0.0, 0.0),
            half_angle: 20f64.to_radians(),
        }],
        [KeepOutCone {
            body_axis: v(0.0, 0.0, 1.0),
            direction: v(1.0, 0.0, 0.0),
            half_angle: 30f64.to_radians(),
        }],
    )
}

/// The target: a 4 m body and two panels.
fn target() -> [Sphere<f64>; 3] {
    [
        Sphere {
            center: v(0.0, 0.0, 0.0),
            radius: 4.0,
        },
        Sphere {
            center: v(9.0, 0.0, 0.0),
            radius: 3.5,
        },
        Sphere {
            center: v(-9.0, 0.0, 0.0),
            radius: 3.5,
        },
    ]
}

/// The rotation taking +y onto unit `d`.
fn onto_y(d: Vec3<f64>) -> Quat<f64> {
    let y = v(0.0, 1.0, 0.0);
    let c = y.cross(d);
    Quat::new(1.0 + y.dot(d), c.x, c.y, c.z)
        .try_normalize()
        .unwrap_or(Quat::IDENTITY)
}

/// Start 250 m out on -y (offset off the axis), camera on the target,
/// rolled 170 deg about +y from the goal: the direct roll swings the star
/// tracker through the Sun. Goal: docking point 2 m out of the port,
/// aligned.
fn docking_problem<'a>() -> Problem<'a, f64> {
    let st = v(20.0, -250.0, 15.0);
    let look = (v(0.0, 0.0, 0.0) - st)
        .try_normalize()
        .unwrap_or(v(0.0, 1.0, 0.0));
    let roll = Quat::from_axis_angle(v(0.0, 1.0, 0.0), 170f64.to_radians());
    Problem {
        bounds: Bounds {
            min: v(-40.0, -260.0, -40.0),
            max: v(40.0, 20.0, 40.0),
        },
        start: Pose {
            translation: st,
            rotation: onto_y(look) * roll,
        },
        goal: Pose {
            translation: v(0.0, -8.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.1,
        },
        keep_out: &[],
    }
}

fn docking_config(steering: Steering, seed: u64) -> Config<f64> {
    Config {
        steering,
        seed,
        ..Config::scenario_defaults()
    }
}

type Docking<'a> = Planner<'a, f64, Linear, 64, ConstrainedWorld<'a, f64, SphereWorld<'a, f64>>>;

const DOCKING_ITERATIONS: u32 = 6000;
const DOCKING_NODES: usize = 6000;

/// Plans the docking scene; the path if solved.
fn plan_docking(c: Constraints<'_, f64>, steering: Steering, seed: u64) -> Option<Vec<Pose<f64>>> {
    let zones = target();
    let mut nodes = vec![Node::EMPTY; DOCKING_NODES];
    let mut p = Docking::with_world(
        docking_problem(),
        docking_config(steering, seed),
        &mut nodes,
        Linear,
        ConstrainedWorld::new(SphereWorld::new(&zones), c),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let progress = p.run(DOCKING_ITERATIONS);
    if !progress.solved {
        return None;
    }
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
    path.truncate(n);
    // the spheres, bounds, goal and cost by the independent checker
    let mut problem = docking_problem();
    problem.keep_out = &zones;
    let spec = Spec::new(&problem, &docking_config(steering, seed));
    check_path(
        &spec,
        &path,
        Expect {
            cost: Some(progress.best_cost),
            reaches_goal: true,
        },
    )
    .unwrap_or_else(|e| panic!("{steering:?} seed {seed}: {e}"));
    Some(path)
}

#[test]
fn docking_is_solved_and_every_path_satisfies_every_constraint() {
    let (approach, keep_in, keep_out) = docking();
    let c = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    for steering in STEERINGS {
        let mut solved = 0;
        for seed in 1..=10 {
            let Some(path) = plan_docking(c, steering, seed) else {
                continue;
            };
            solved += 1;
            for (i, e) in path.windows(2).enumerate() {
                let (a, b) = (p64(&e[0]), p64(&e[1]));
                let m = edge_worst(&c, steering, &a, &b, 2000);
                assert!(m > -1e-9, "{steering:?} seed {seed} edge {i}: margin {m}");
            }
        }
        assert!(solved >= 9, "{steering:?}: {solved} of 10 seeds solved");
    }
}

/// The Sun keep-out binds: without it the same seeds' paths take the direct
/// roll, which swings the star tracker through the Sun on some edge.
#[test]
fn the_sun_keep_out_binds() {
    let (approach, keep_in, keep_out) = docking();
    let without = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &[],
    };
    let with = Constraints {
        keep_out: &keep_out,
        ..without
    };
    let mut broken = 0;
    for seed in 1..=4 {
        if let Some(path) = plan_docking(without, Steering::Decoupled, seed) {
            let worst = path
                .windows(2)
                .map(|e| edge_worst(&with, Steering::Decoupled, &p64(&e[0]), &p64(&e[1]), 500))
                .fold(f64::INFINITY, f64::min);
            broken += usize::from(worst < 0.0);
        }
    }
    assert!(broken >= 1, "no path without the keep-out broke it");
}

/// Nodes, cost bits and the first solution's iteration of a run.
type Summary = (u32, u64, Option<u32>);

/// With no constraint the wrapper is the inner world: same cost bits, same
/// node count, same iteration of the first solution (sphere and body worlds,
/// both steerings).
#[test]
fn default_constraints_plan_the_inner_worlds_bits() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let body = [Sphere {
        center: v(0.0, 2.0, 0.0),
        radius: 1.0,
    }];
    let (bounds, start, goal, goal_tolerance) = s.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let iters = s.planner.max_iterations.min(2000);
    for steering in STEERINGS {
        for seed in [1, 7] {
            let config = s.config::<f64>(steering, seed);
            let run = |w: &dyn Fn(&mut [Node<f64>]) -> Summary| {
                let mut nodes = vec![Node::EMPTY; s.planner.max_nodes];
                w(&mut nodes)
            };
            let summary = |p: dqrrt::Progress<f64>, first: Option<u32>| {
                (p.nodes, p.best_cost.to_bits(), first)
            };
            let spheres = run(&|nodes| {
                let mut p = Planner::<f64, Linear, 64, _>::with_world(
                    problem,
                    config,
                    nodes,
                    Linear,
                    SphereWorld::new(&zones),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                let pr = p.run(iters);
                summary(pr, p.first_solution_iteration())
            });
            let wrapped = run(&|nodes| {
                let mut p = Planner::<f64, Linear, 64, _>::with_world(
                    problem,
                    config,
                    nodes,
                    Linear,
                    ConstrainedWorld::new(SphereWorld::new(&zones), Constraints::default()),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                let pr = p.run(iters);
                summary(pr, p.first_solution_iteration())
            });
            assert_eq!(spheres, wrapped, "spheres {steering:?} seed {seed}");
            let bodied = run(&|nodes| {
                let mut p = Planner::<f64, Linear, 64, _>::with_world(
                    problem,
                    config,
                    nodes,
                    Linear,
                    BodyWorld::new(&body, &zones, &[]),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                let pr = p.run(iters);
                summary(pr, p.first_solution_iteration())
            });
            let wrapped = run(&|nodes| {
                let mut p = Planner::<f64, Linear, 64, _>::with_world(
                    problem,
                    config,
                    nodes,
                    Linear,
                    ConstrainedWorld::new(
                        BodyWorld::new(&body, &zones, &[]),
                        Constraints::default(),
                    ),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                let pr = p.run(iters);
                summary(pr, p.first_solution_iteration())
            });
            assert_eq!(bodied, wrapped, "body {steering:?} seed {seed}");
        }
    }
}

/// A start or goal that breaks a constraint is refused naming it.
#[test]
fn start_and_goal_violations_name_the_constraint() {
    let (approach, keep_in, keep_out) = docking();
    let c = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let zones = target();
    let attempt = |problem: Problem<'_, f64>| {
        let mut nodes = vec![Node::EMPTY; 16];
        Docking::with_world(
            problem,
            docking_config(Steering::Screw, 1),
            &mut nodes,
            Linear,
            ConstrainedWorld::new(SphereWorld::new(&zones), c),
        )
        .err()
    };
    assert_eq!(attempt(docking_problem()), None);
    use ConfigError as E;
    // start: camera turned away from the target
    let mut p = docking_problem();
    p.start.rotation = Quat::from_axis_angle(v(1.0, 0.0, 0.0), 1.0) * p.start.rotation;
    assert_eq!(
        attempt(p),
        Some(E::StartViolatesConstraint(Constraint::KeepIn(0)))
    );
    // start: star tracker on the Sun (camera still on the target)
    let mut p = docking_problem();
    p.start.rotation =
        onto_y(v(0.0, 1.0, 0.0)) * Quat::from_axis_angle(v(0.0, 1.0, 0.0), 90f64.to_radians());
    p.start.translation = v(0.0, -250.0, 0.0);
    assert_eq!(
        attempt(p),
        Some(E::StartViolatesConstraint(Constraint::KeepOut(0)))
    );
    // goal: off the corridor's axis within the radius
    let mut p = docking_problem();
    p.goal.translation = v(8.0, -30.0, 0.0);
    assert_eq!(
        attempt(p),
        Some(E::GoalViolatesConstraint(Constraint::Corridor))
    );
    // goal: in the corridor, docking axis 10 deg off
    let mut p = docking_problem();
    p.goal.rotation = Quat::from_axis_angle(v(1.0, 0.0, 0.0), 10f64.to_radians());
    assert_eq!(
        attempt(p),
        Some(E::GoalViolatesConstraint(Constraint::Alignment))
    );
    // the inner world's own errors come first
    let mut p = docking_problem();
    p.goal.translation = v(0.0, -1.0, 0.0);
    assert_eq!(attempt(p), Some(E::GoalInCollision));
    // a bad constraint is refused by the planner too
    let mut bad = approach;
    bad.half_angle = 0.0;
    let mut nodes = vec![Node::EMPTY; 16];
    let r = Docking::with_world(
        docking_problem(),
        docking_config(Steering::Screw, 1),
        &mut nodes,
        Linear,
        ConstrainedWorld::new(
            SphereWorld::new(&zones),
            Constraints {
                approach: Some(bad),
                ..c
            },
        ),
    );
    assert_eq!(r.err(), Some(E::ApproachInvalid));
    assert!(nodes.iter().all(|n| *n == Node::EMPTY), "nodes untouched");
    // and the inputs are named for the C API
    assert_eq!(
        E::StartViolatesConstraint(Constraint::Corridor).input(),
        dqrrt::ConfigInput::Start
    );
}

// ---- random edges and random small scenes ----

fn pose_strategy() -> impl Strategy<Value = Pose<f64>> {
    (
        (-30.0..30.0f64, -80.0..10.0f64, -30.0..30.0f64),
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
    )
        .prop_filter_map("normalisable", |((x, y, z), (w, a, b, c))| {
            Pose::try_new(v(x, y, z), Quat::new(w, a, b, c))
        })
}

fn unit_strategy() -> impl Strategy<Value = Vec3<f64>> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter_map("unit", |(x, y, z)| v(x, y, z).try_normalize())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// An edge the constrained world accepts has no pose, under fine
    /// re-sampling with this file's geometry, that breaks a constraint.
    #[test]
    fn accepted_edges_are_clean_under_fine_sampling(
        a in pose_strategy(),
        hop in (-8.0..8.0f64, -8.0..8.0f64, -8.0..8.0f64),
        turn in unit_strategy(),
        angle in 0.0..1.5f64,
        b_axis in unit_strategy(),
        direction in unit_strategy(),
        half in 0.2..1.2f64,
        keep_in_axis in unit_strategy(),
        steer in 0..2usize,
    ) {
        let b = Pose {
            translation: a.translation + v(hop.0, hop.1, hop.2),
            rotation: a.rotation * Quat::from_axis_angle(turn, angle),
        };
        // a corridor around the start's docking point direction, and cones
        // placed near the start's attitude so that edges graze them
        let approach = Approach {
            port: v(0.0, 5.0, 0.0),
            axis: v(0.0, -1.0, 0.0),
            half_angle: 0.6,
            radius: 60.0,
            body_point: v(0.0, 1.0, 0.0),
            alignment: Some(Alignment { body_axis: b_axis, half_angle: 1.2 }),
        };
        let keep_in = [KeepIn {
            body_axis: keep_in_axis,
            target: a.translation + a.rotation.rotate(keep_in_axis).scale(40.0),
            half_angle: half + 0.3,
        }];
        let keep_out = [KeepOutCone { body_axis: b_axis, direction, half_angle: half }];
        let c = Constraints { approach: Some(approach), keep_in: &keep_in, keep_out: &keep_out };
        let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
        let limits = Limits::new(
            Bounds { min: v(-100.0, -100.0, -100.0), max: v(100.0, 100.0, 100.0) },
            0.5,
        );
        let steering = STEERINGS[steer];
        let q = EdgeQuery { steering, from: &a, to: &b, from_checked: true, scope: Scope::Anywhere };
        if w.is_valid(&a) && w.edge_free(&limits, &q) {
            let m = edge_worst(&c, steering, &p64(&a), &p64(&b), 3000);
            prop_assert!(m > -1e-9, "accepted an edge with margin {}", m);
        }
    }
}

/// Random small scenes (a sphere, the docking constraints with random
/// half-angles and Sun directions): every planned path satisfies every
/// constraint under fine re-sampling.
#[test]
fn random_small_scenes_give_clean_paths() {
    let mut rng = dqrrt::Rng::new(77);
    let mut solved = 0;
    for k in 0..12u64 {
        let (mut approach, mut keep_in, mut keep_out) = docking();
        approach.half_angle = rng.uniform(0.2, 0.5);
        if let Some(al) = approach.alignment.as_mut() {
            al.half_angle = rng.uniform(0.08, 0.3);
        }
        keep_in[0].half_angle = rng.uniform(0.3, 0.6);
        keep_out[0].direction = rng.rotation::<f64>().rotate(v(1.0, 0.0, 0.0));
        keep_out[0].half_angle = rng.uniform(0.2, 0.6);
        let c = Constraints {
            approach: Some(approach),
            keep_in: &keep_in,
            keep_out: &keep_out,
        };
        let zones = [Sphere {
            center: v(0.0, 0.0, 0.0),
            radius: 4.0,
        }];
        let mut problem = docking_problem();
        problem.bounds.min.y = -80.0;
        problem.start.translation = v(10.0, -70.0, 5.0);
        let look = (v(0.0, 0.0, 0.0) - problem.start.translation)
            .try_normalize()
            .unwrap_or(v(0.0, 1.0, 0.0));
        problem.start.rotation = onto_y(look);
        let steering = STEERINGS[(k % 2) as usize];
        let config = docking_config(steering, k + 1);
        let mut nodes = vec![Node::EMPTY; 3000];
        let Ok(mut p) = Docking::with_world(
            problem,
            config,
            &mut nodes,
            Linear,
            ConstrainedWorld::new(SphereWorld::new(&zones), c),
        ) else {
            continue; // the random Sun may cover the start or the goal
        };
        if !p.run(3000).solved {
            continue;
        }
        solved += 1;
        let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
        let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
        for e in path[..n].windows(2) {
            let m = edge_worst(&c, steering, &p64(&e[0]), &p64(&e[1]), 2000);
            assert!(m > -1e-9, "scene {k}: margin {m}");
        }
    }
    assert!(solved >= 4, "{solved} scenes solved");
}

/// The f32 image of an f64 vector.
fn v32(x: Vec3<f64>) -> Vec3<f32> {
    Vec3::new(x.x as f32, x.y as f32, x.z as f32)
}

/// The f32 image of an f64 pose.
fn pose32(p: &Pose<f64>) -> Pose<f32> {
    let q = p.rotation;
    Pose {
        translation: v32(p.translation),
        rotation: Quat::new(q.w as f32, q.x as f32, q.y as f32, q.z as f32),
    }
}

/// The docking scene planned in f32 (both steerings, three seeds): solved,
/// and every path clean under the f64 re-sampling of the f64 constraints
/// (the f32 constraints are their rounding, so a margin may be off by
/// rounding only).
#[test]
fn docking_in_f32_is_solved_and_clean() {
    let (a, ki, ko) = docking();
    let c64 = Constraints {
        approach: Some(a),
        keep_in: &ki,
        keep_out: &ko,
    };
    let approach = Approach {
        port: v32(a.port),
        axis: v32(a.axis),
        half_angle: a.half_angle as f32,
        radius: a.radius as f32,
        body_point: v32(a.body_point),
        alignment: a.alignment.map(|al| Alignment {
            body_axis: v32(al.body_axis),
            half_angle: al.half_angle as f32,
        }),
    };
    let keep_in = [KeepIn {
        body_axis: v32(ki[0].body_axis),
        target: v32(ki[0].target),
        half_angle: ki[0].half_angle as f32,
    }];
    let keep_out = [KeepOutCone {
        body_axis: v32(ko[0].body_axis),
        direction: v32(ko[0].direction),
        half_angle: ko[0].half_angle as f32,
    }];
    let c = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let zones: Vec<Sphere<f32>> = target()
        .iter()
        .map(|s| Sphere {
            center: v32(s.center),
            radius: s.radius as f32,
        })
        .collect();
    let base = docking_problem();
    let problem = Problem {
        bounds: Bounds {
            min: v32(base.bounds.min),
            max: v32(base.bounds.max),
        },
        start: pose32(&base.start),
        goal: pose32(&base.goal),
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.1,
        },
        keep_out: &[],
    };
    for steering in STEERINGS {
        let mut solved = 0;
        for seed in 1..=3 {
            let mut nodes = vec![Node::<f32>::EMPTY; DOCKING_NODES];
            let mut p = Planner::<f32, Linear, 64, _>::with_world(
                problem,
                Config {
                    steering,
                    seed,
                    ..Config::scenario_defaults()
                },
                &mut nodes,
                Linear,
                ConstrainedWorld::new(SphereWorld::new(&zones), c),
            )
            .unwrap_or_else(|e| panic!("{e}"));
            if !p.run(DOCKING_ITERATIONS).solved {
                continue;
            }
            solved += 1;
            let mut path = vec![Pose::<f32>::IDENTITY; p.path_len().unwrap_or(0)];
            let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
            for (i, e) in path[..n].windows(2).enumerate() {
                let m = edge_worst(&c64, steering, &p64(&e[0]), &p64(&e[1]), 2000);
                assert!(m > -1e-5, "{steering:?} seed {seed} edge {i}: margin {m}");
            }
        }
        assert!(solved >= 2, "{steering:?}: {solved} of 3 f32 seeds solved");
    }
}
