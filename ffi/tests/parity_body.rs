//! The C API plans what the Rust API plans for a chaser with a body: the
//! default scene (multi-obstacle-3d) with the seven-sphere body of
//! `scenarios/body-multi-obstacle-3d.json` (a bus and two solar-array
//! wings, about 10 m tip to tip) and one rotated keep-out ellipsoid across
//! the start-goal diagonal. Through `dqrrt_planner_add_body_spheres` and
//! `dqrrt_planner_add_keep_out_ellipsoids` (the grid index) and through
//! `Planner::with_world` with a `BodyWorld` (the linear index): the same
//! path bits, in both precisions and steering modes, in one `run` call and
//! in calls of 97 iterations. The dense path is then checked without the
//! planner: every body sphere at every sample clears every zone and the
//! ellipsoid (by a distance computed here), and it is not the point
//! chaser's plan. A block with room for a body that is given none plans
//! the point chaser's bits.

mod common;
#[path = "../../examples/common/scenario.rs"]
mod scenario;

use common::*;
use dqrrt::{
    BodyWorld, Ellipsoid, Linear, Node, Planner, Pose, Problem, Quat, Real, Sphere, Steering, Vec3,
};
use dqrrt_ffi::*;
use scenario::Scenario;
use std::ptr::null_mut;

/// The body spheres of `body-multi-obstacle-3d` (body frame): centre and
/// radius.
fn body() -> Vec<([f64; 3], f64)> {
    let text = include_str!("../../scenarios/body-multi-obstacle-3d.json");
    let v: serde_json::Value = serde_json::from_str(text).expect("the scenario is JSON");
    let spheres = v["body"]["spheres"].as_array().expect("body.spheres");
    let body: Vec<_> = spheres
        .iter()
        .map(|s| {
            let c = s["center"].as_array().expect("center");
            let x = |i: usize| c[i].as_f64().expect("a number");
            ([x(0), x(1), x(2)], s["radius"].as_f64().expect("radius"))
        })
        .collect();
    assert!(body.len() >= 5, "a body of several spheres");
    body
}

/// One keep-out ellipsoid on the start-goal diagonal, its long axis turned
/// 40 degrees about `(1, 1, 0)` (a non-unit quaternion: the library
/// normalises it).
fn ellipsoid() -> dqrrt_ellipsoid {
    dqrrt_ellipsoid {
        center: [30.0, 30.0, 30.0],
        semi_axes: [10.0, 4.0, 4.0],
        orientation: [0.9396926, 0.2418448, 0.2418448, 0.0],
    }
}

/// The Rust ellipsoid of a C one, rounded as `Api` rounds.
fn rust_ellipsoid<R: Real>(e: &dqrrt_ellipsoid) -> Ellipsoid<R> {
    let v = |a: [f64; 3]| Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]));
    let q = e.orientation.map(R::from_f64);
    Ellipsoid {
        center: v(e.center),
        semi_axes: v(e.semi_axes),
        orientation: Quat::new(q[0], q[1], q[2], q[3]),
    }
}

/// The C configuration of the scene (double; `Api` rounds to float).
fn c_config(sc: &Scenario, steering: Steering, seed: u64, nbody: usize) -> dqrrt_config {
    let mut c = dqrrt_config::default();
    assert_eq!(unsafe { dqrrt_config_default(&mut c) }, dqrrt_status::Ok);
    let p = &sc.planner;
    c.bounds = dqrrt_bounds {
        min: sc.bounds_min,
        max: sc.bounds_max,
    };
    c.max_step = p.max_step;
    c.goal_bias = p.goal_bias;
    c.w_t = p.w_t;
    c.w_r = p.w_r;
    c.edge_resolution = p.edge_resolution;
    c.rewire = dqrrt_rewire::Fixed as u32;
    c.rewire_radius = p.rewire_radius;
    c.max_neighbours = 64;
    c.max_nodes = p.max_nodes as u32;
    c.max_keep_out = sc.keep_out.len() as u32;
    c.max_body_spheres = nbody as u32;
    c.max_ellipsoids = 1;
    c.seed = seed;
    c.steering = match steering {
        Steering::Screw => dqrrt_steering::Screw as u32,
        Steering::Decoupled => dqrrt_steering::Decoupled as u32,
    };
    c
}

/// Path bits of a Rust pose.
fn bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(Real::to_bits_u64)
}

#[derive(Debug, PartialEq)]
struct Run {
    path: Vec<[u64; 7]>,
    dense: Vec<[u64; 7]>,
    cost_bits: u64,
    iterations: u32,
    nodes: u32,
}

/// Through the Rust API: `Planner::with_world`, the zones in the world.
fn rust_run<R: Real>(sc: &Scenario, steering: Steering, seed: u64, iterations: u32) -> Run {
    let zones = sc.spheres::<R>();
    let body: Vec<Sphere<R>> = body()
        .iter()
        .map(|(c, r)| Sphere {
            center: Vec3::new(R::from_f64(c[0]), R::from_f64(c[1]), R::from_f64(c[2])),
            radius: R::from_f64(*r),
        })
        .collect();
    let ellipsoids = [rust_ellipsoid::<R>(&ellipsoid())];
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    let world = BodyWorld::new(&body, &zones, &ellipsoids);
    let mut p: Planner<'_, R, Linear, 64, BodyWorld<'_, R>> = Planner::with_world(
        problem,
        sc.config::<R>(steering, seed),
        &mut nodes,
        Linear,
        world,
    )
    .expect("the Rust API accepts the body scene");
    let pr = p.run(iterations);
    let n = p.path_len().expect("the Rust API solves the body scene");
    let mut path = vec![Pose::<R>::IDENTITY; n];
    p.path(&mut path).expect("path");
    let spacing = R::from_f64(0.5);
    let mut dense = vec![Pose::<R>::IDENTITY; p.dense_path_len(spacing).expect("dense length")];
    p.dense_path(spacing, &mut dense).expect("dense path");
    Run {
        path: path.iter().map(bits).collect(),
        dense: dense.iter().map(bits).collect(),
        cost_bits: pr.best_cost.to_bits_u64(),
        iterations: pr.iterations,
        nodes: pr.nodes,
    }
}

/// Through the C API, in calls of `chunk` iterations.
fn c_run<A: Api>(
    sc: &Scenario,
    steering: Steering,
    seed: u64,
    iterations: u32,
    chunk: u32,
) -> (Run, Vec<A::Pose>) {
    let body = body();
    let cfg = A::config(&c_config(sc, steering, seed, body.len()));
    let need = unsafe { A::size_for(&cfg) };
    assert!(need > 0);
    let mut block = Block::new(need, 0);
    let mut p: *mut A::Planner = null_mut();
    let zones: Vec<A::Sphere> = sc
        .keep_out
        .iter()
        .map(|(center, radius)| {
            A::sphere(&dqrrt_sphere {
                center: *center,
                radius: *radius,
            })
        })
        .collect();
    let body: Vec<A::Sphere> = body
        .iter()
        .map(|(center, radius)| {
            A::sphere(&dqrrt_sphere {
                center: *center,
                radius: *radius,
            })
        })
        .collect();
    let e = A::ellipsoid(&ellipsoid());
    let tol = dqrrt_goal_tolerance {
        translation: sc.tol_translation,
        rotation: sc.tol_rotation,
    };
    let (s, g, t) = (
        A::pose(&pose(sc.start.0, sc.start.1)),
        A::pose(&pose(sc.goal.0, sc.goal.1)),
        A::tol(&tol),
    );
    unsafe {
        assert_eq!(A::init(block.ptr(0), need, &cfg, &mut p), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_body_spheres(p, body.as_ptr(), body.len()),
            dqrrt_status::Ok
        );
        assert_eq!(A::add_keep_out_ellipsoids(p, &e, 1), dqrrt_status::Ok);
        assert_eq!(A::set_start_goal(p, &s, &g, &t), dqrrt_status::Ok);
        let mut left = iterations;
        while left > 0 {
            let k = left.min(chunk);
            assert_eq!(A::run(p, k, null_mut()), dqrrt_status::Ok);
            left -= k;
        }
    }
    let pr = progress::<A>(p);
    let (it, nodes, cost, solved, _, _) = A::parts(&pr);
    assert!(solved, "{}: the body scene is solved", A::NAME);
    let path = path::<A>(p);
    let dense = dense_path::<A>(p, 0.5);
    let cost_bits = if std::mem::size_of::<A::R>() == 4 {
        u64::from((cost as f32).to_bits())
    } else {
        cost.to_bits()
    };
    (
        Run {
            path: path.iter().map(A::pose_bits).collect(),
            dense: dense.iter().map(A::pose_bits).collect(),
            cost_bits,
            iterations: it,
            nodes,
        },
        dense,
    )
}

/// `v` rotated by the unit quaternion `q = [w, x, y, z]`.
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let (w, u) = (q[0], [q[1], q[2], q[3]]);
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, v).map(|x| 2.0 * x);
    let ut = cross(u, t);
    [0, 1, 2].map(|i| v[i] + w * t[i] + ut[i])
}

fn unit(q: [f64; 4]) -> [f64; 4] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    q.map(|x| x / n)
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The distance from `p` to the ellipsoid (0 inside), by 200 bisection
/// steps on the closest point's multiplier `t`: the closest point of an
/// outside point `y` (ellipsoid frame, first octant) is
/// `x_i = a_i^2 y_i / (t + a_i^2)` where `sum (a_i y_i / (t + a_i^2))^2 = 1`.
fn ellipsoid_distance(e: &dqrrt_ellipsoid, p: [f64; 3]) -> f64 {
    let q = unit(e.orientation);
    let conj = [q[0], -q[1], -q[2], -q[3]];
    let d = [0, 1, 2].map(|i| p[i] - e.center[i]);
    let y = rotate(conj, d).map(f64::abs);
    let a = e.semi_axes;
    if (0..3).map(|i| (y[i] / a[i]).powi(2)).sum::<f64>() <= 1.0 {
        return 0.0;
    }
    let f = |t: f64| {
        (0..3)
            .map(|i| (a[i] * y[i] / (t + a[i] * a[i])).powi(2))
            .sum::<f64>()
    };
    let (mut lo, mut hi) = (0.0, a.iter().cloned().fold(0.0, f64::max) * norm(y));
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 1.0 { lo = mid } else { hi = mid }
    }
    let t = 0.5 * (lo + hi);
    let x = [0, 1, 2].map(|i| a[i] * a[i] * y[i] / (t + a[i] * a[i]));
    norm([0, 1, 2].map(|i| y[i] - x[i]))
}

/// Every body sphere at every dense sample is clear of every zone and of
/// the ellipsoid; the path starts at the start and ends near the goal.
fn check_body_path_independently<A: Api>(sc: &Scenario, dense: &[A::Pose], label: &str) {
    let slack = if A::NAME == "f32" { 1e-3 } else { 1e-9 };
    let first = A::pose_f64(dense.first().expect("non-empty"));
    let last = A::pose_f64(dense.last().expect("non-empty"));
    let r = |x: f64| if A::NAME == "f32" { x as f32 as f64 } else { x };
    for (have, want) in first.iter().zip(sc.start.0) {
        assert_eq!(*have, r(want), "{label}: starts at the start");
    }
    let to_goal = norm([0, 1, 2].map(|i| last[i] - sc.goal.0[i]));
    assert!(
        to_goal <= sc.tol_translation * (1.0 + 1e-6),
        "{label}: ends {to_goal} m from the goal"
    );
    let e = ellipsoid();
    let body = body();
    let mut closest = f64::INFINITY;
    for (k, p) in dense.iter().enumerate() {
        let x = A::pose_f64(p);
        let q = unit([x[3], x[4], x[5], x[6]]);
        for (j, (offset, rho)) in body.iter().enumerate() {
            let o = rotate(q, *offset);
            let w = [x[0] + o[0], x[1] + o[1], x[2] + o[2]];
            for (c, rad) in &sc.keep_out {
                let d = norm([0, 1, 2].map(|i| w[i] - c[i])) - rad - rho;
                closest = closest.min(d);
                assert!(
                    d > -slack,
                    "{label}: sample {k}, body sphere {j} meets a zone ({d})"
                );
            }
            let d = ellipsoid_distance(&e, w) - rho;
            closest = closest.min(d);
            assert!(
                d > -slack,
                "{label}: sample {k}, body sphere {j} meets the ellipsoid ({d})"
            );
        }
    }
    assert!(closest.is_finite(), "{label}: something was checked");
}

/// The point chaser's plan of the same scene without the ellipsoid, through
/// the Rust API (`Planner::new`).
fn rust_point_run<R: Real>(sc: &Scenario, steering: Steering, seed: u64, iterations: u32) -> Run {
    let zones = sc.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    let mut p: Planner<'_, R, Linear, 64> =
        Planner::new(problem, sc.config::<R>(steering, seed), &mut nodes, Linear)
            .expect("the point scene is accepted");
    let pr = p.run(iterations);
    let mut path = vec![Pose::<R>::IDENTITY; p.path_len().expect("solved")];
    p.path(&mut path).expect("path");
    let spacing = R::from_f64(0.5);
    let mut dense = vec![Pose::<R>::IDENTITY; p.dense_path_len(spacing).expect("dense length")];
    p.dense_path(spacing, &mut dense).expect("dense path");
    Run {
        path: path.iter().map(bits).collect(),
        dense: dense.iter().map(bits).collect(),
        cost_bits: pr.best_cost.to_bits_u64(),
        iterations: pr.iterations,
        nodes: pr.nodes,
    }
}

fn parity<A: Api, R: Real>(steering: Steering, seed: u64) {
    let sc = Scenario::default_scenario();
    let iterations = sc.planner.max_iterations;
    let label = format!("{} body scene {steering:?} seed {seed}", A::NAME);
    let rust = rust_run::<R>(&sc, steering, seed, iterations);
    // the body and the ellipsoid decide: not the point chaser's plan
    let point = rust_point_run::<R>(&sc, steering, seed, iterations);
    assert_ne!(rust.path, point.path, "{label}: the body changed nothing");
    for chunk in [iterations, 97] {
        let (c, dense) = c_run::<A>(&sc, steering, seed, iterations, chunk);
        assert_eq!(c.iterations, rust.iterations, "{label}");
        assert_eq!(c.nodes, rust.nodes, "{label}");
        assert_eq!(c.cost_bits, rust.cost_bits, "{label}: best cost");
        assert_eq!(c.path, rust.path, "{label}: node path (chunk {chunk})");
        assert_eq!(c.dense, rust.dense, "{label}: dense path (chunk {chunk})");
        check_body_path_independently::<A>(&sc, &dense, &label);
    }
}

#[test]
fn f64_screw_seed_1() {
    parity::<F64, f64>(Steering::Screw, 1);
}

#[test]
fn f64_decoupled_seed_7() {
    parity::<F64, f64>(Steering::Decoupled, 7);
}

#[test]
fn f32_screw_seed_1() {
    parity::<F32, f32>(Steering::Screw, 1);
}

#[test]
fn f32_decoupled_seed_3() {
    parity::<F32, f32>(Steering::Decoupled, 3);
}

/// A block with room for body spheres and an ellipsoid, given none, holds
/// today's planner: the point chaser's bits (`Planner::new`), with every
/// capacity of the body scene's block.
fn body_block_without_shapes_is_the_point_planner<A: Api, R: Real>(steering: Steering, seed: u64) {
    let sc = Scenario::default_scenario();
    let iterations = sc.planner.max_iterations;
    let label = format!("{} empty body block {steering:?} seed {seed}", A::NAME);
    let rust = rust_point_run::<R>(&sc, steering, seed, iterations);
    let c = c_config(&sc, steering, seed, 7);
    let cfg = A::config(&c);
    let need = unsafe { A::size_for(&cfg) };
    assert!(
        need > A::size(c.max_nodes, c.max_keep_out),
        "{label}: a body block"
    );
    let mut block = Block::new(need, 0);
    let mut p: *mut A::Planner = null_mut();
    let zones: Vec<A::Sphere> = sc
        .keep_out
        .iter()
        .map(|(center, radius)| {
            A::sphere(&dqrrt_sphere {
                center: *center,
                radius: *radius,
            })
        })
        .collect();
    let tol = dqrrt_goal_tolerance {
        translation: sc.tol_translation,
        rotation: sc.tol_rotation,
    };
    let (s, g, t) = (
        A::pose(&pose(sc.start.0, sc.start.1)),
        A::pose(&pose(sc.goal.0, sc.goal.1)),
        A::tol(&tol),
    );
    unsafe {
        assert_eq!(A::init(block.ptr(0), need, &cfg, &mut p), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
        // empty additions are no additions
        assert_eq!(A::add_body_spheres(p, null_mut(), 0), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_out_ellipsoids(p, null_mut(), 0),
            dqrrt_status::Ok
        );
        assert_eq!(A::set_start_goal(p, &s, &g, &t), dqrrt_status::Ok);
        assert_eq!(A::run(p, iterations, null_mut()), dqrrt_status::Ok);
    }
    let (it, nodes, _, solved, _, _) = A::parts(&progress::<A>(p));
    assert!(solved, "{label}");
    assert_eq!((it, nodes), (rust.iterations, rust.nodes), "{label}");
    let bits_of = |v: Vec<A::Pose>| v.iter().map(A::pose_bits).collect::<Vec<_>>();
    assert_eq!(bits_of(path::<A>(p)), rust.path, "{label}: node path");
    assert_eq!(
        bits_of(dense_path::<A>(p, 0.5)),
        rust.dense,
        "{label}: dense path"
    );
}

#[test]
fn f64_empty_body_block_screw_seed_1() {
    body_block_without_shapes_is_the_point_planner::<F64, f64>(Steering::Screw, 1);
}

#[test]
fn f32_empty_body_block_decoupled_seed_3() {
    body_block_without_shapes_is_the_point_planner::<F32, f32>(Steering::Decoupled, 3);
}

/// The checker's own geometry: distances to an axis-aligned and a turned
/// ellipsoid that are known in closed form, and body offsets rotated.
#[test]
fn the_checkers_geometry_is_right() {
    let mut e = dqrrt_ellipsoid {
        center: [1.0, 2.0, 3.0],
        semi_axes: [10.0, 4.0, 2.0],
        orientation: [1.0, 0.0, 0.0, 0.0],
    };
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert!(near(ellipsoid_distance(&e, [16.0, 2.0, 3.0]), 5.0));
    assert!(near(ellipsoid_distance(&e, [1.0, -5.0, 3.0]), 3.0));
    assert!(near(ellipsoid_distance(&e, [1.0, 2.0, 4.0]), 0.0), "inside");
    // a quarter turn about z puts the long axis along y (a non-unit
    // quaternion, normalised)
    let h = std::f64::consts::FRAC_1_SQRT_2;
    e.orientation = [2.0 * h, 0.0, 0.0, 2.0 * h];
    assert!(near(ellipsoid_distance(&e, [1.0, 17.0, 3.0]), 5.0));
    assert!(near(ellipsoid_distance(&e, [8.0, 2.0, 3.0]), 3.0));
    let v = rotate([h, 0.0, 0.0, h], [0.0, 4.2, 0.0]);
    assert!(near(v[0], -4.2) && near(v[1], 0.0) && near(v[2], 0.0));
}
