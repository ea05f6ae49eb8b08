//! The anytime switches through the C API, both precisions: a switch turned
//! off through C plans exactly what the same switch turned off through the
//! Rust API plans (same iterations, node count, cost bits and path bits on
//! the default scenario), a switch set before the start and goal holds for
//! the planner they build and survives `dqrrt_planner_reset` (the rerun
//! repeats the bits), each switch changes the run (it is not ignored), and
//! NULL is refused. The same for the edge cost (`dqrrt_planner_set_cost`
//! with `DQRRT_COST_MOTION` = `Planner::set_cost(Cost::Motion)`), whose
//! unknown values are refused with nothing changed.

mod common;
#[path = "../../examples/common/scenario.rs"]
mod scenario;

use common::*;
use dqrrt::{Cost, Linear, Node, Planner, Pose, Problem, Real, Steering};
use dqrrt_ffi::*;
use scenario::Scenario;
use std::ptr::null_mut;

type Setter<A> = unsafe extern "C" fn(*mut <A as Api>::Planner, bool) -> dqrrt_status;

const ITERATIONS: u32 = 1500;
const SEED: u64 = 3;

/// Which switch is off (`None`: all on, the default).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Off {
    Informed,
    GoalEdge,
    Ancestors,
    KNearest,
    /// Not a switch off: the motion cost on.
    Motion,
}

#[derive(Debug, PartialEq)]
struct Run {
    iterations: u32,
    nodes: u32,
    cost_bits: u64,
    path: Vec<[u64; 7]>,
}

fn bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(Real::to_bits_u64)
}

/// Through the Rust API, the switch off right after `Planner::new`.
fn rust_run<R: Real>(sc: &Scenario, off: Option<Off>) -> Run {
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
    let mut p: Planner<'_, R, Linear, 64> = Planner::new(
        problem,
        sc.config::<R>(Steering::Screw, SEED),
        &mut nodes,
        Linear,
    )
    .expect("the default scenario is valid");
    match off {
        Some(Off::Informed) => p.set_informed_sampling(false),
        Some(Off::GoalEdge) => p.set_goal_edge(false),
        Some(Off::Ancestors) => p.set_ancestor_shortcut(false),
        Some(Off::KNearest) => p.set_k_nearest(false),
        Some(Off::Motion) => p.set_cost(Cost::Motion),
        None => {}
    }
    let pr = p.run(ITERATIONS);
    let mut path = vec![Pose::<R>::IDENTITY; p.path_len().expect("solved")];
    p.path(&mut path).expect("room for the path");
    Run {
        iterations: pr.iterations,
        nodes: pr.nodes,
        cost_bits: pr.best_cost.to_bits_u64(),
        path: path.iter().map(bits).collect(),
    }
}

/// The C run's figures, the cost in the precision's bits.
fn c_figures<A: Api>(p: *mut A::Planner) -> Run {
    let (iterations, nodes, cost, solved, _, _) = A::parts(&progress::<A>(p));
    assert!(solved, "{}: the default scenario is solved", A::NAME);
    let cost_bits = if std::mem::size_of::<A::R>() == 4 {
        u64::from((cost as f32).to_bits())
    } else {
        cost.to_bits()
    };
    Run {
        iterations,
        nodes,
        cost_bits,
        path: path::<A>(p).iter().map(A::pose_bits).collect(),
    }
}

/// Through the C API: the switch off after init (before the start and goal
/// build the planner), a run, then a reset and the same run again.
fn c_run<A: Api>(sc: &Scenario, set: Option<&dyn Fn(*mut A::Planner)>) -> (Run, Run) {
    let mut c = base_config();
    let pl = &sc.planner;
    c.bounds = dqrrt_bounds {
        min: sc.bounds_min,
        max: sc.bounds_max,
    };
    c.max_step = pl.max_step;
    c.goal_bias = pl.goal_bias;
    c.w_t = pl.w_t;
    c.w_r = pl.w_r;
    c.edge_resolution = pl.edge_resolution;
    c.rewire = dqrrt_rewire::Fixed as u32;
    c.rewire_radius = pl.rewire_radius;
    c.max_neighbours = 64;
    c.max_nodes = pl.max_nodes as u32;
    c.max_keep_out = sc.keep_out.len() as u32;
    c.seed = SEED;
    c.steering = dqrrt_steering::Screw as u32;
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
    let cfg = A::config(&c);
    let mut block = Block::new(A::size(c.max_nodes, c.max_keep_out), 0);
    let mut p: *mut A::Planner = null_mut();
    unsafe {
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        if let Some(set) = set {
            set(p);
        }
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
        assert_eq!(A::set_start_goal(p, &s, &g, &t), dqrrt_status::Ok);
        assert_eq!(A::run(p, ITERATIONS, null_mut()), dqrrt_status::Ok);
    }
    let first = c_figures::<A>(p);
    unsafe {
        assert_eq!(A::reset(p), dqrrt_status::Ok);
        assert_eq!(A::run(p, ITERATIONS, null_mut()), dqrrt_status::Ok);
    }
    (first, c_figures::<A>(p))
}

fn switches<A: Api, R: Real>(setters: [(Off, Setter<A>); 4]) {
    let sc = Scenario::default_scenario();
    let default = rust_run::<R>(&sc, None);
    let (c_default, _) = c_run::<A>(&sc, None);
    assert_eq!(c_default, default, "{}: all on", A::NAME);
    for (off, set) in setters {
        let label = format!("{} {off:?} off", A::NAME);
        let rust = rust_run::<R>(&sc, Some(off));
        let off_c = |p| assert_eq!(unsafe { set(p, false) }, dqrrt_status::Ok);
        let (c, after_reset) = c_run::<A>(&sc, Some(&off_c));
        assert_eq!(c, rust, "{label}: C and Rust");
        assert_eq!(after_reset, rust, "{label}: after reset");
        assert_ne!(rust, default, "{label}: the switch changes nothing");
        assert_eq!(
            unsafe { set(null_mut(), false) },
            dqrrt_status::NullPointer,
            "{label}"
        );
    }
}

type CostSetter<A> = unsafe extern "C" fn(*mut <A as Api>::Planner, u32) -> dqrrt_status;

fn cost<A: Api, R: Real>(set: CostSetter<A>) {
    let sc = Scenario::default_scenario();
    let default = rust_run::<R>(&sc, None);
    let rust = rust_run::<R>(&sc, Some(Off::Motion));
    assert_ne!(
        rust,
        default,
        "{}: the motion cost changes nothing",
        A::NAME
    );
    // an unknown value first: refused, the cost stays the chord
    let motion = |p| unsafe {
        assert_eq!(set(p, 2), dqrrt_status::InvalidArgument);
        assert_eq!(set(p, dqrrt_cost::Motion as u32), dqrrt_status::Ok);
    };
    let (c, after_reset) = c_run::<A>(&sc, Some(&motion));
    assert_eq!(c, rust, "{}: C and Rust", A::NAME);
    assert_eq!(after_reset, rust, "{}: after reset", A::NAME);
    let refused = |p| unsafe {
        assert_eq!(set(p, u32::MAX), dqrrt_status::InvalidArgument);
    };
    let (c, _) = c_run::<A>(&sc, Some(&refused));
    assert_eq!(c, default, "{}: a refused cost changed the run", A::NAME);
    for v in [dqrrt_cost::Chord as u32, 5] {
        assert_eq!(
            unsafe { set(null_mut(), v) },
            dqrrt_status::NullPointer,
            "{}",
            A::NAME
        );
    }
}

#[test]
fn cost_f64() {
    cost::<F64, f64>(dqrrt_planner_set_cost);
}

#[test]
fn cost_f32() {
    cost::<F32, f32>(dqrrt_planner_set_cost_f32);
}

#[test]
fn switches_f64() {
    switches::<F64, f64>([
        (Off::Informed, dqrrt_planner_set_informed_sampling),
        (Off::GoalEdge, dqrrt_planner_set_goal_edge),
        (Off::Ancestors, dqrrt_planner_set_ancestor_shortcut),
        (Off::KNearest, dqrrt_planner_set_k_nearest),
    ]);
}

#[test]
fn switches_f32() {
    switches::<F32, f32>([
        (Off::Informed, dqrrt_planner_set_informed_sampling_f32),
        (Off::GoalEdge, dqrrt_planner_set_goal_edge_f32),
        (Off::Ancestors, dqrrt_planner_set_ancestor_shortcut_f32),
        (Off::KNearest, dqrrt_planner_set_k_nearest_f32),
    ]);
}
