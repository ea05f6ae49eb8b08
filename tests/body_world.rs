//! The chaser with a body (`BodyWorld`): planned paths among spheres and
//! ellipsoids pass the independent checker, which re-samples every edge
//! with its own rotation, helix and ellipsoid-distance code; the body's
//! fast edge check never accepts an edge the checker refuses; the body
//! binds (the point chaser's tree has poses the body may not take); bad
//! bodies and ellipsoids are refused with their own errors.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Spec, check_path, p64};
use dqrrt::{
    BodyWorld, ConfigError, EdgeQuery, Ellipsoid, Limits, Linear, Node, Planner, Pose, Problem,
    Quat, Rng, Scope, Sphere, Steering, Vec3, World,
};
use scenario::Scenario;

/// A 1.2 m bus and two wings of three 0.8 m spheres along body y, tip to
/// tip 10 m (scenarios/body-multi-obstacle-3d.json's chaser).
fn chaser() -> Vec<Sphere<f64>> {
    let mut b = vec![Sphere {
        center: Vec3::new(0.0, 0.0, 0.0),
        radius: 1.2,
    }];
    for y in [2.0, 3.0, 4.2, -2.0, -3.0, -4.2] {
        b.push(Sphere {
            center: Vec3::new(0.0, y, 0.0),
            radius: 0.8,
        });
    }
    b
}

/// Two rotated ellipsoids in the default scene's open space.
fn ellipsoids() -> Vec<Ellipsoid<f64>> {
    vec![
        Ellipsoid {
            center: Vec3::new(50.0, 40.0, 60.0),
            semi_axes: Vec3::new(14.0, 5.0, 4.0),
            orientation: Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.6),
        },
        Ellipsoid {
            center: Vec3::new(30.0, 70.0, 40.0),
            semi_axes: Vec3::new(4.0, 12.0, 6.0),
            orientation: Quat::from_axis_angle(Vec3::new(1.0, 1.0, 0.0), -0.4),
        },
    ]
}

fn problem<'a>(s: &Scenario, keep_out: &'a [Sphere<f64>]) -> Problem<'a, f64> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<f64>();
    Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out,
    }
}

type BodyPlanner<'a> = Planner<'a, f64, Linear, 64, BodyWorld<'a, f64>>;

#[test]
fn body_paths_among_spheres_and_ellipsoids_pass_the_checker() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let (body, ells) = (chaser(), ellipsoids());
    for (label, ell) in [
        ("spheres", &ells[..0]),
        ("spheres and ellipsoids", &ells[..]),
    ] {
        for steering in [Steering::Screw, Steering::Decoupled] {
            for seed in 1..=3 {
                let config = s.config::<f64>(steering, seed);
                let mut nodes = vec![Node::EMPTY; s.planner.max_nodes];
                let mut p = BodyPlanner::with_world(
                    problem(&s, &[]),
                    config,
                    &mut nodes,
                    Linear,
                    BodyWorld::new(&body, &zones, ell),
                )
                .unwrap_or_else(|e| panic!("{label} {steering:?} {seed}: {e}"));
                let progress = p.run(s.planner.max_iterations);
                if !progress.solved {
                    // an unsolved run has no path; its tree must still be valid
                    continue;
                }
                let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
                let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
                let spec = Spec::new(&problem(&s, &zones), &config).with_body(&body, ell);
                let rep = check_path(
                    &spec,
                    &path[..n],
                    Expect {
                        cost: Some(progress.best_cost),
                        reaches_goal: true,
                    },
                )
                .unwrap_or_else(|e| panic!("{label} {steering:?} seed {seed}: {e}"));
                assert!(rep.min_clearance > 0.0);
            }
        }
    }
}

#[test]
fn both_steerings_solve_with_a_body() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let body = chaser();
    for steering in [Steering::Screw, Steering::Decoupled] {
        let solved = (1..=5)
            .filter(|&seed| {
                let mut nodes = vec![Node::EMPTY; s.planner.max_nodes];
                let mut p = BodyPlanner::with_world(
                    problem(&s, &[]),
                    s.config::<f64>(steering, seed),
                    &mut nodes,
                    Linear,
                    BodyWorld::new(&body, &zones, &[]),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                p.run(s.planner.max_iterations).solved
            })
            .count();
        assert!(solved >= 4, "{steering:?}: {solved} of 5 seeds solved");
    }
}

/// The fast body edge check against the checker on random short edges near
/// the zones: an edge it accepts is one the checker accepts.
#[test]
fn the_body_edge_check_accepts_only_edges_the_checker_accepts() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let (body, ells) = (chaser(), ellipsoids());
    let mut world = BodyWorld::new(&body, &zones, &ells);
    let (bounds, ..) = s.parts::<f64>();
    let limits = Limits::new(bounds, 0.5);
    let config = s.config::<f64>(Steering::Screw, 1);
    let mut rng = Rng::new(17);
    let (mut accepted, mut refused) = (0, 0);
    for i in 0..1500 {
        let steering = if i % 2 == 0 {
            Steering::Screw
        } else {
            Steering::Decoupled
        };
        // start a few metres off a zone's surface, where the wings matter
        let z = zones[i % zones.len()];
        let off = rng
            .point_in_box(Vec3::new(-1.0, -1.0, -1.0), Vec3::new(1.0, 1.0, 1.0))
            .try_normalize()
            .unwrap_or(Vec3::new(1.0, 0.0, 0.0));
        let a = Pose {
            translation: z.center + off.scale(z.radius + rng.uniform(0.5, 9.0)),
            rotation: rng.rotation(),
        };
        let dir = rng.point_in_box(Vec3::new(-1.0, -1.0, -1.0), Vec3::new(1.0, 1.0, 1.0));
        let b = Pose {
            translation: a.translation + dir.scale(rng.uniform(0.0, 12.0)),
            rotation: a.rotation.slerp(rng.rotation(), rng.uniform(0.0, 0.5)),
        };
        let Some(b) = Pose::try_new(b.translation, b.rotation) else {
            continue;
        };
        if !world.pose_free(&limits, &a, Scope::Anywhere) {
            continue;
        }
        // prepared around the end, as the planner does, then both scopes
        world.prepare(&limits, &b, a.translation.distance(b.translation));
        for scope in [Scope::Prepared, Scope::Anywhere] {
            let q = EdgeQuery {
                steering,
                from: &a,
                to: &b,
                from_checked: true,
                scope,
            };
            if !world.edge_free(&limits, &q) {
                refused += 1;
                continue;
            }
            accepted += 1;
            // the edge alone is under test: it starts where the path starts
            let spec = Spec {
                steering,
                start: p64(&a),
                ..Spec::new(&problem(&s, &zones), &config).with_body(&body, &ells)
            };
            check_path(
                &spec,
                &[a, b],
                Expect {
                    cost: None,
                    reaches_goal: false,
                },
            )
            .unwrap_or_else(|e| panic!("edge {i} ({scope:?}) accepted but {e}"));
        }
    }
    assert!(
        accepted > 300 && refused > 100,
        "{accepted} accepted, {refused} refused"
    );
}

#[test]
fn the_body_binds_where_the_point_passes() {
    // nodes of the point chaser's tree where the body does not fit
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let body = chaser();
    let mut nodes = vec![Node::EMPTY; s.planner.max_nodes];
    let mut p = Planner::<f64, Linear>::new(
        problem(&s, &zones),
        s.config::<f64>(Steering::Screw, 1),
        &mut nodes,
        Linear,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    // the whole explored tree: pruning would keep only the promising part
    p.set_pruning(false);
    p.run(s.planner.max_iterations);
    let world = BodyWorld::new(&body, &zones, &[]);
    let blocked = p
        .nodes()
        .iter()
        .filter(|n| !world.is_valid(n.pose()))
        .count();
    assert!(
        blocked > 50,
        "only {blocked} point poses are closed to the body"
    );
}

#[test]
fn bad_bodies_and_ellipsoids_are_refused_untouched() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let config = s.config::<f64>(Steering::Screw, 1);
    let good = ellipsoids();
    let mut nodes = vec![Node::EMPTY; 8];
    let mut try_world = |body: &[Sphere<f64>], ell: &[Ellipsoid<f64>], pr: Problem<'_, f64>| {
        let r = BodyPlanner::with_world(
            pr,
            config,
            &mut nodes,
            Linear,
            BodyWorld::new(body, &zones, ell),
        )
        .err();
        (r, nodes.iter().all(|n| *n == Node::EMPTY))
    };
    let mut bad_body = chaser();
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        bad_body[3].radius = r;
        assert_eq!(
            try_world(&bad_body, &good, problem(&s, &[])),
            (Some(ConfigError::BodyInvalid), true),
            "radius {r}"
        );
    }
    let mut bad_body = chaser();
    bad_body[2].center.y = f64::NAN;
    assert_eq!(
        try_world(&bad_body, &good, problem(&s, &[])),
        (Some(ConfigError::BodyInvalid), true)
    );
    let mut ell = good.clone();
    ell[1].semi_axes.z = 0.0;
    assert_eq!(
        try_world(&chaser(), &ell, problem(&s, &[])),
        (Some(ConfigError::EllipsoidInvalid), true)
    );
    let mut ell = good.clone();
    ell[0].orientation = Quat::new(0.0, 0.0, 0.0, 0.0);
    assert_eq!(
        try_world(&chaser(), &ell, problem(&s, &[])),
        (Some(ConfigError::EllipsoidInvalid), true)
    );
    // a start the point takes but the body does not: a wing in a zone
    let z = zones[0];
    let mut pr = problem(&s, &[]);
    pr.start.translation = z.center + Vec3::new(0.0, -(z.radius + 3.0), 0.0);
    pr.start.rotation = Quat::IDENTITY;
    assert!(
        BodyWorld::new(&[], &zones, &[]).is_valid(&pr.start),
        "the point is free"
    );
    assert_eq!(
        try_world(&chaser(), &good, pr),
        (Some(ConfigError::StartInCollision), true)
    );
    // and the goal likewise
    let mut pr = problem(&s, &[]);
    pr.goal.translation = z.center + Vec3::new(0.0, z.radius + 3.0, 0.0);
    pr.goal.rotation = Quat::IDENTITY;
    assert_eq!(
        try_world(&chaser(), &good, pr),
        (Some(ConfigError::GoalInCollision), true)
    );
}

/// Fuzz finding 12: a body centre far from the origin sweeps `pi rho` along
/// a turning edge, more checked poses than a `u32` counts at the
/// resolution; validation refuses such a body instead of letting the check
/// count saturate (and the poses drift farther apart than the resolution).
#[test]
fn a_body_whose_sweep_needs_more_than_u32_checks_is_refused() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let mut config = s.config::<f64>(Steering::Screw, 1);
    config.edge_resolution = 20.0;
    let far = [
        Sphere {
            center: Vec3::new(0.0, 0.0, 0.0),
            radius: 1.0,
        },
        Sphere {
            center: Vec3::new(4.3e14, 0.0, 0.0),
            radius: 1.0,
        },
    ];
    let mut nodes = vec![Node::EMPTY; 8];
    let r = BodyPlanner::with_world(
        problem(&s, &[]),
        config,
        &mut nodes,
        Linear,
        BodyWorld::new(&far, &zones, &[]),
    );
    assert_eq!(r.err(), Some(ConfigError::BodyInvalid));
    // the same shape with its far sphere at 4.3 m is accepted at that resolution
    let near = [
        far[0],
        Sphere {
            center: Vec3::new(4.3, 0.0, 0.0),
            radius: 1.0,
        },
    ];
    let mut pr = problem(&s, &[]);
    pr.start.translation = Vec3::new(50.0, 2.0, 2.0);
    let r = BodyPlanner::with_world(
        pr,
        config,
        &mut nodes,
        Linear,
        BodyWorld::new(&near, &[], &[]),
    );
    assert!(r.is_ok(), "{:?}", r.err());
}
