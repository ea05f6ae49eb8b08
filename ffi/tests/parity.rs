//! The C API plans exactly what the Rust API plans: for the default
//! scenario (multi-obstacle-3d), the same seed gives the same path bits
//! through `dqrrt_planner_*` (which searches with the grid index) as
//! through `dqrrt::Planner` with the linear index (`K = 64`), so the test
//! also holds the two indexes to one answer, in both precisions and both steering modes, node path and
//! dense path. The C API's path is then checked independently of the
//! planner: it starts at the start, ends in the goal region, and its dense
//! samples stay inside the bounds and outside every zone.

mod common;
#[path = "../../examples/common/scenario.rs"]
mod scenario;

use common::*;
use dqrrt::{Linear, Node, Planner, Pose, Problem, Real, Steering};
use dqrrt_ffi::*;
use scenario::Scenario;
use std::ptr::null_mut;

/// The scenario as C values (double; `Api` rounds to float).
fn c_inputs(
    sc: &Scenario,
    steering: Steering,
    seed: u64,
) -> (
    dqrrt_config,
    Vec<dqrrt_sphere>,
    dqrrt_pose,
    dqrrt_pose,
    dqrrt_goal_tolerance,
) {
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
    c.seed = seed;
    c.steering = match steering {
        Steering::Screw => dqrrt_steering::Screw as u32,
        Steering::Decoupled => dqrrt_steering::Decoupled as u32,
    };
    let zones = sc
        .keep_out
        .iter()
        .map(|(center, radius)| dqrrt_sphere {
            center: *center,
            radius: *radius,
        })
        .collect();
    let tol = dqrrt_goal_tolerance {
        translation: sc.tol_translation,
        rotation: sc.tol_rotation,
    };
    (
        c,
        zones,
        pose(sc.start.0, sc.start.1),
        pose(sc.goal.0, sc.goal.1),
        tol,
    )
}

/// Path bits of a Rust pose.
fn bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(Real::to_bits_u64)
}

struct Run {
    path: Vec<[u64; 7]>,
    dense: Vec<[u64; 7]>,
    cost_bits: u64,
    iterations: u32,
    nodes: u32,
}

/// Through the Rust API, with `iterations` in one call.
fn rust_run<R: Real>(sc: &Scenario, steering: Steering, seed: u64, iterations: u32) -> Option<Run> {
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
        Planner::new(problem, sc.config::<R>(steering, seed), &mut nodes, Linear).ok()?;
    let pr = p.run(iterations);
    let n = p.path_len()?;
    let mut path = vec![Pose::<R>::IDENTITY; n];
    p.path(&mut path).ok()?;
    let spacing = R::from_f64(0.5);
    let mut dense = vec![Pose::<R>::IDENTITY; p.dense_path_len(spacing).ok()?];
    p.dense_path(spacing, &mut dense).ok()?;
    Some(Run {
        path: path.iter().map(bits).collect(),
        dense: dense.iter().map(bits).collect(),
        cost_bits: pr.best_cost.to_bits_u64(),
        iterations: pr.iterations,
        nodes: pr.nodes,
    })
}

/// Through the C API, in calls of `chunk` iterations.
fn c_run<A: Api>(
    sc: &Scenario,
    steering: Steering,
    seed: u64,
    iterations: u32,
    chunk: u32,
) -> (Run, Vec<A::Pose>) {
    let (c, zones, s, g, t) = c_inputs(sc, steering, seed);
    let cfg = A::config(&c);
    let mut block = Block::new(A::size(c.max_nodes, c.max_keep_out), 0);
    let mut p: *mut A::Planner = null_mut();
    let zones: Vec<A::Sphere> = zones.iter().map(A::sphere).collect();
    let (s, g, t) = (A::pose(&s), A::pose(&g), A::tol(&t));
    unsafe {
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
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
    assert!(solved, "{}: the default scenario is solved", A::NAME);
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

/// Checks a path without the planner: ends, bounds, zones.
fn check_path_independently<A: Api>(sc: &Scenario, dense: &[A::Pose], label: &str) {
    let first = A::pose_f64(dense.first().expect("non-empty"));
    let last = A::pose_f64(dense.last().expect("non-empty"));
    let r = |x: f64| if A::NAME == "f32" { x as f32 as f64 } else { x };
    for (have, want) in first.iter().zip(sc.start.0) {
        assert_eq!(*have, r(want), "{label}: starts at the start");
    }
    let d = ((last[0] - sc.goal.0[0]).powi(2)
        + (last[1] - sc.goal.0[1]).powi(2)
        + (last[2] - sc.goal.0[2]).powi(2))
    .sqrt();
    assert!(
        d <= sc.tol_translation * (1.0 + 1e-6),
        "{label}: ends {d} m from the goal"
    );
    let q = sc.goal.1;
    let qn = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let dot = (last[3] * q[0] + last[4] * q[1] + last[5] * q[2] + last[6] * q[3]).abs() / qn;
    let angle = 2.0 * dot.min(1.0).acos();
    assert!(
        angle <= sc.tol_rotation + 1e-5,
        "{label}: ends {angle} rad from the goal attitude"
    );
    for (k, p) in dense.iter().enumerate() {
        let x = A::pose_f64(p);
        for ((v, lo), hi) in x.iter().zip(sc.bounds_min).zip(sc.bounds_max) {
            let slack = 1e-4 * (1.0 + hi.abs());
            assert!(
                *v >= lo - slack && *v <= hi + slack,
                "{label}: sample {k} leaves the bounds"
            );
        }
        for (c, rad) in &sc.keep_out {
            let dist =
                ((x[0] - c[0]).powi(2) + (x[1] - c[1]).powi(2) + (x[2] - c[2]).powi(2)).sqrt();
            assert!(
                dist > *rad,
                "{label}: sample {k} is inside a zone ({dist} <= {rad})"
            );
        }
    }
}

fn parity<A: Api, R: Real>(steering: Steering, seed: u64) {
    parity_on::<A, R>(&Scenario::default_scenario(), steering, seed);
}

/// [`parity`] on another scenario.
fn parity_on<A: Api, R: Real>(sc: &Scenario, steering: Steering, seed: u64) {
    let iterations = sc.planner.max_iterations;
    let label = format!("{} {} {steering:?} seed {seed}", A::NAME, sc.name);
    let rust = rust_run::<R>(sc, steering, seed, iterations).expect("the Rust API solves it");
    // one call, and bounded calls of 97 iterations: the same bits
    for chunk in [iterations, 97] {
        let (c, dense) = c_run::<A>(sc, steering, seed, iterations, chunk);
        assert_eq!(c.iterations, rust.iterations, "{label}");
        assert_eq!(c.nodes, rust.nodes, "{label}");
        assert_eq!(c.cost_bits, rust.cost_bits, "{label}: best cost");
        assert_eq!(c.path, rust.path, "{label}: node path (chunk {chunk})");
        assert_eq!(c.dense, rust.dense, "{label}: dense path (chunk {chunk})");
        check_path_independently::<A>(sc, &dense, &label);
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

/// 300 zones: the C API keeps them in order (its block holds the order),
/// the Rust run here does not; the plans are the same bits.
fn clutter() -> Scenario {
    let text = include_str!("../../scenarios/clutter-300.json");
    Scenario::parse(text).unwrap_or_else(|e| panic!("clutter-300: {e}"))
}

#[test]
fn f64_screw_clutter_seed_2() {
    parity_on::<F64, f64>(&clutter(), Steering::Screw, 2);
}

#[test]
fn f32_decoupled_clutter_seed_4() {
    parity_on::<F32, f32>(&clutter(), Steering::Decoupled, 4);
}
