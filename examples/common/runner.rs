//! Runs one scenario with one steering mode and seed, and times it. Shared by
//! the `plan`, `bench` and `compare` examples.

#![allow(dead_code)]

use super::scenario::Scenario;
use dqrrt::{Arena, Linear, NearestIndex, Node, Planner, Pose, Problem, Real, Steering};
use std::time::Instant;

/// What one planning run produced.
#[derive(Clone, Debug)]
pub struct RunResult<R> {
    pub solved: bool,
    pub iterations: u32,
    pub nodes: u32,
    pub cost: Option<R>,
    pub wall_ms: f64,
    pub first_solution_iteration: Option<u32>,
    pub first_solution_ms: Option<f64>,
    /// Node poses, start to goal.
    pub path: Vec<Pose<R>>,
    /// Bytes of planner state plus node storage.
    pub bytes: usize,
    /// Best cost after each iteration (only when asked for).
    pub cost_trace: Vec<R>,
    /// A copy of the final tree (only when asked for).
    pub tree: Vec<Node<R>>,
}

/// Options of a run.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions {
    pub steering: Steering,
    pub seed: u64,
    pub iterations: u32,
    pub trace: bool,
    pub keep_tree: bool,
}

/// Runs the scenario with index `I` (made by `make_index`).
pub fn run<R: Real, I: NearestIndex<R>>(
    s: &Scenario,
    o: RunOptions,
    index: I,
) -> Result<RunResult<R>, String> {
    let zones = s.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<R>::EMPTY; s.planner.max_nodes];
    let config = s.config::<R>(o.steering, o.seed);
    let mut planner: Planner<'_, R, I> = Planner::new(problem, config, &mut nodes, index)
        .map_err(|e| format!("invalid problem: {e}"))?;
    let t0 = Instant::now();
    let mut first_ms = None;
    let mut trace = Vec::new();
    if o.trace {
        trace.reserve(o.iterations as usize);
    }
    for _ in 0..o.iterations {
        let p = planner.step();
        if first_ms.is_none() && p.solved {
            first_ms = Some(t0.elapsed().as_secs_f64() * 1e3);
        }
        if o.trace {
            trace.push(p.best_cost);
        }
    }
    let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    let p = planner.progress();
    let mut path = Vec::new();
    if let Some(n) = planner.path_len() {
        path = vec![Pose::IDENTITY; n];
        planner.path(&mut path).map_err(|e| e.to_string())?;
    }
    let bytes = core::mem::size_of::<Planner<'_, R, I>>()
        + s.planner.max_nodes * core::mem::size_of::<Node<R>>();
    Ok(RunResult {
        solved: p.solved,
        iterations: p.iterations,
        nodes: p.nodes,
        cost: planner.best_cost(),
        wall_ms,
        first_solution_iteration: planner.first_solution_iteration(),
        first_solution_ms: first_ms,
        path,
        bytes,
        cost_trace: trace,
        tree: if o.keep_tree {
            planner.nodes().to_vec()
        } else {
            Vec::new()
        },
    })
}

/// Runs with the linear index.
pub fn run_linear<R: Real>(s: &Scenario, o: RunOptions) -> Result<RunResult<R>, String> {
    run::<R, Linear>(s, o, Linear)
}

/// Unused helper kept for the arena type (a compile-time-capacity example).
pub type DefaultArena = Arena<f64, 4096>;
