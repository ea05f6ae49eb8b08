//! Planning allocates nothing: a counting global allocator, armed on the
//! test's own thread only around the library calls (planner construction,
//! `run`, `step`, `path`, `dense_path`, `reset`, and timing, sampling and
//! costing the path), must count zero.
//!
//! The harness allocates on its own (threads, names, output capture), so the
//! counter and the switch are thread-locals with `const` initialisers (no
//! destructor, no lazy set-up: safe to touch inside the allocator), and every
//! buffer the test needs is allocated before arming.

// A global allocator cannot be written without `unsafe`: it forwards to the
// system allocator. This is test code only; the library stays
// `deny(unsafe_code)`.
#![allow(unsafe_code)]

#[path = "../examples/common/scenario.rs"]
mod scenario;

use dqrrt::{
    Arena, EdgeEffort, EdgeTiming, Linear, Node, Orbit, Planner, Pose, Problem, Real, Sample,
    Steering, Trajectory, TwoImpulse,
};
use scenario::Scenario;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct CountingAlloc;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    // `try_with`: during thread tear-down the slots may be gone; not counting
    // then is fine (nothing is armed there)
    let _ = ARMED.try_with(|a| {
        if a.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

// SAFETY: every method forwards to `System` with the caller's arguments
// unchanged, so `System`'s guarantees carry over; the bookkeeping only reads
// and writes two const-initialised thread-local `Cell`s, which neither
// allocates nor unwinds.
unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        note();
        // SAFETY: forwarded unchanged (see the impl's comment)
        unsafe { System.alloc(l) }
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        note();
        // SAFETY: forwarded unchanged
        unsafe { System.alloc_zeroed(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        note();
        // SAFETY: forwarded unchanged
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        note();
        // SAFETY: forwarded unchanged
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

/// Runs `f` with counting armed on this thread; returns its result and the
/// number of allocator calls (alloc, realloc and dealloc) it made.
fn count_allocs<T>(f: impl FnOnce() -> T) -> (T, usize) {
    COUNT.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    let r = f();
    ARMED.with(|a| a.set(false));
    (r, COUNT.with(|c| c.get()))
}

#[test]
fn the_counter_sees_allocations() {
    // the test must be able to fail: a Vec inside the armed region counts
    let (v, n) = count_allocs(|| std::hint::black_box(vec![1u8; 100]));
    drop(v);
    assert!(n >= 1, "counter saw {n} allocations");
    let ((), n) = count_allocs(|| {});
    assert_eq!(n, 0);
}

/// What the planner reports, copied out without allocating.
#[derive(Debug, Default)]
struct Seen {
    solved: bool,
    path_len: usize,
    dense_len: usize,
    nodes: u32,
}

fn plan_without_allocating<R: Real>(sc: &Scenario, steering: Steering, nodes: &mut [Node<R>]) {
    // everything the test needs is made before arming
    let zones = sc.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<R>(steering, 1);
    let mut path = vec![Pose::<R>::IDENTITY; 4096];
    let mut dense = vec![Pose::<R>::IDENTITY; 200_000];
    let spacing = R::from_f64(0.5);
    let iterations = sc.planner.max_iterations;

    let (seen, n) = count_allocs(|| {
        let mut s = Seen::default();
        let Ok(mut p) = Planner::<'_, R>::new(problem, config, nodes, Linear) else {
            return s;
        };
        p.step();
        let prog = p.run(iterations - 1);
        s.solved = prog.solved;
        s.nodes = prog.nodes;
        s.path_len = p.path(&mut path).unwrap_or(0);
        s.dense_len = p.dense_path(spacing, &mut dense).unwrap_or(0);
        let _ = p.dense_path_len(spacing);
        let _ = p.best_cost();
        p.reset();
        p.run(100);
        s
    });
    let tag = format!("{} {steering:?} {}", sc.name, core::any::type_name::<R>());
    assert_eq!(n, 0, "{tag}: the library made {n} allocator calls");
    // the armed region really planned and copied a path
    assert!(
        seen.solved && seen.path_len >= 2 && seen.dense_len > seen.path_len,
        "{tag}: {seen:?}"
    );
    eprintln!("{tag}: 0 allocations; {seen:?}");
}

fn load(name: &str) -> Scenario {
    let text = scenario::ALL
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn planning_allocates_nothing_f64() {
    for name in ["multi-obstacle-3d", "planar-2d"] {
        let sc = load(name);
        for steering in [Steering::Screw, Steering::Decoupled] {
            let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
            plan_without_allocating::<f64>(&sc, steering, &mut nodes);
        }
    }
}

#[test]
fn planning_allocates_nothing_f32() {
    let sc = load("rendezvous-hold-point");
    for steering in [Steering::Screw, Steering::Decoupled] {
        let mut nodes = vec![Node::<f32>::EMPTY; sc.planner.max_nodes];
        plan_without_allocating::<f32>(&sc, steering, &mut nodes);
    }
}

#[test]
fn planning_in_a_compile_time_arena_allocates_nothing() {
    // the const-generic storage, boxed before arming (4096 f64 nodes are
    // 320 KiB: too much for a test thread's stack to be sure)
    let sc = load("multi-obstacle-3d");
    let mut arena: Box<Arena<f64, 4096>> = Box::default();
    plan_without_allocating::<f64>(&sc, Steering::Screw, arena.as_mut_slice());
}

#[test]
fn a_rejected_configuration_allocates_nothing() {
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
    let mut config = sc.config::<f64>(Steering::Screw, 1);
    config.max_step = f64::NAN;
    let mut nodes = vec![Node::<f64>::EMPTY; 16];
    let (ok, n) =
        count_allocs(|| Planner::<'_, f64>::new(problem, config, &mut nodes, Linear).is_ok());
    assert!(!ok);
    assert_eq!(n, 0);
}

/// What flying a path reports, copied out without allocating.
#[derive(Debug, Default)]
struct Flown {
    duration: f64,
    samples: usize,
    delta_v: f64,
    cw: f64,
    refused: usize,
}

fn fly_without_allocating<R: Real>(sc: &Scenario, steering: Steering) {
    // plan outside the armed region: only the trajectory calls are counted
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
    let config = sc.config::<R>(steering, 1);
    let mut p = Planner::<'_, R>::new(problem, config, &mut nodes, Linear)
        .unwrap_or_else(|e| panic!("{e}"));
    p.run(1000);
    let mut path = vec![Pose::<R>::IDENTITY; p.path_len().unwrap_or(0)];
    let _ = p.path(&mut path);
    let mut edges = vec![EdgeTiming::<R>::default(); path.len()];
    let mut samples = vec![Sample::<R>::default(); 100_000];
    let mut effort = vec![EdgeEffort::<R>::default(); path.len()];
    let mut impulses = vec![TwoImpulse::<R>::default(); path.len()];
    let limits = sc.rate_limits::<R>();
    let (seen, n) = count_allocs(|| {
        let mut s = Flown::default();
        let Ok(orbit) = Orbit::<R>::circular_at_altitude(R::from_f64(400e3)) else {
            return s;
        };
        let Ok(tr) = Trajectory::new(&path, steering, limits, &mut edges) else {
            return s;
        };
        s.duration = tr.duration().to_f64();
        s.samples = tr.sample(R::ONE, Some(&orbit), &mut samples).unwrap_or(0);
        let _ = tr.state_at(R::from_f64(10.0), Some(&orbit));
        s.delta_v = tr
            .effort(&orbit, &mut effort)
            .map_or(0.0, |e| e.delta_v.to_f64());
        s.cw = tr
            .cw_reference(&orbit, &mut impulses)
            .map_or(0.0, |x| x.to_f64());
        let z = dqrrt::Vec3::ZERO;
        let r = dqrrt::Vec3::new(R::ONE, R::TWO, R::ONE);
        let _ = dqrrt::trajectory::cw_propagate(&orbit, r, z, R::from_f64(100.0));
        let _ = dqrrt::trajectory::cw_transfer(&orbit, r, z, z, z, R::from_f64(100.0));
        // refusals allocate nothing either
        s.refused += usize::from(tr.sample(R::ZERO, None, &mut samples).is_err());
        s.refused += usize::from(Orbit::<R>::new(-R::ONE).is_err());
        s.refused += usize::from(tr.effort(&orbit, &mut effort[..0]).is_err());
        s
    });
    let tag = format!("{} {steering:?} {}", sc.name, core::any::type_name::<R>());
    assert_eq!(n, 0, "{tag}: the library made {n} allocator calls");
    assert!(
        seen.duration > 0.0 && seen.samples > 2 && seen.delta_v > 0.0 && seen.cw > 0.0,
        "{tag}: {seen:?}"
    );
    assert_eq!(seen.refused, 3, "{tag}");
}

#[test]
fn flying_a_path_allocates_nothing() {
    let sc = load("rendezvous-hold-point");
    for steering in [Steering::Screw, Steering::Decoupled] {
        fly_without_allocating::<f64>(&sc, steering);
        fly_without_allocating::<f32>(&sc, steering);
    }
}
