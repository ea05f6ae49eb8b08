//! Runs one scenario with one steering mode and seed, and times it. Shared by
//! the `plan`, `bench` and `compare` examples.
//!
//! A scenario without `body` and `keep_out_ellipsoids` is a point among
//! keep-out spheres and runs as it always has: `Planner::new`, the sphere
//! world, the zone order for many zones (the same bits as before both keys
//! existed). One with either runs in a `BodyWorld` of the body, the spheres
//! and the ellipsoids, through `Planner::with_world` with an empty
//! `keep_out` (the world holds every constraint).
//!
//! A scenario with an `approach` or `attitude` block plans in a
//! `ConstrainedWorld` of those constraints around the world it would have
//! had without them (the sphere world, or the body world), again through
//! `Planner::with_world` with an empty `keep_out`.

#![allow(dead_code)]

use super::scenario::Scenario;
use dqrrt::nn::Grid;
use dqrrt::{
    Arena, BodyWorld, Config, ConstrainedWorld, Constraints, Linear, NearestIndex, Node, Planner,
    Pose, Problem, Real, SphereWorld, Steering, World,
};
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
    /// `(iterations, nodes, wall ms since the start, CPU ms since the start
    /// where the OS reports it)` every `checkpoint_every` iterations (only
    /// with [`run_with`] and a non-zero period).
    pub checkpoints: Vec<(u32, u32, f64, Option<f64>)>,
    /// CPU time of the planning thread (ms), where the OS reports it
    /// (Linux: `/proc/thread-self/schedstat`); on a loaded machine it is
    /// steadier than `wall_ms`.
    pub cpu_ms: Option<f64>,
    /// `(wall ms since the planner was made, iterations, best cost)` at the
    /// first solution and at every improvement after it.
    pub improvements: Vec<(f64, u32, f64)>,
}

/// Nanoseconds this thread has run on a CPU (the thread CPU clock, read
/// when asked: fine enough for blocks of a few ms), `None` where the OS has
/// no such clock.
pub fn thread_cpu_ns() -> Option<u64> {
    let t = cpu_time::ThreadTime::try_now().ok()?;
    u64::try_from(t.as_duration().as_nanos()).ok()
}

/// The nearest-neighbour index of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexKind {
    Linear,
    Grid,
}

impl IndexKind {
    /// Parses `linear` or `grid`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "linear" => Ok(Self::Linear),
            "grid" => Ok(Self::Grid),
            _ => Err(format!("unknown index `{s}` (linear|grid)")),
        }
    }

    /// The name used in flags and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Grid => "grid",
        }
    }
}

/// Extra measurements of [`run_with`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Extras {
    /// Record a checkpoint every this many iterations (0: never).
    pub checkpoint_every: u32,
    /// Plain RRT*: the best-path shortcut off.
    pub no_shortcut: bool,
    /// Pruning off (`Planner::set_pruning(false)`).
    pub no_prune: bool,
    /// Reclaiming off (`Planner::set_reclaim(false)`).
    pub no_reclaim: bool,
    /// `Config::max_neighbours`: 0 keeps the scenario default (the
    /// library's, 64); up to [`NARROW_K`] runs a `Planner` of that
    /// capacity, up to [`WIDE_K`] one of capacity [`WIDE_K`].
    pub max_neighbours: u32,
    /// The planner's anytime steps off: informed sampling, the goal edge,
    /// the ancestor shortcut (each on by default in the library).
    pub no_informed: bool,
    pub no_goal_edge: bool,
    pub no_ancestors: bool,
    /// The k-nearest neighbour cap off (`Planner::set_k_nearest(false)`).
    pub no_k_nearest: bool,
    /// The edge cost (`Planner::set_cost`; the chord by default).
    pub cost: dqrrt::Cost,
    /// Anytime mode: run until both this wall-clock budget (ms) and
    /// `RunOptions::iterations` are spent, recording every improvement of
    /// the best cost in `RunResult::improvements` (0: a plain run of
    /// `RunOptions::iterations`).
    pub budget_ms: f64,
}

/// The neighbour capacity of a default run: `Planner`'s default `K`.
pub const NARROW_K: usize = 64;

/// The wider neighbour capacity a run may ask for: more than any scenario's
/// radius holds, so the neighbour set is the whole radius set, as in OMPL's
/// fixed-radius RRT* (which has no cap).
pub const WIDE_K: usize = 256;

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
    run_impl::<R, I, NARROW_K>(s, o, index, 0, Extras::default())
}

/// Runs the scenario with the index `kind` (the grid's storage sized by
/// `Grid::required_cells`), counting the index storage in `bytes`.
pub fn run_with<R: Real>(
    s: &Scenario,
    o: RunOptions,
    kind: IndexKind,
    x: Extras,
) -> Result<RunResult<R>, String> {
    // above WIDE_K, `Planner::new` refuses the cap (NeighbourCapInvalid)
    let wide = x.max_neighbours as usize > NARROW_K;
    match kind {
        IndexKind::Linear if wide => run_impl::<R, _, WIDE_K>(s, o, Linear, 0, x),
        IndexKind::Linear => run_impl::<R, _, NARROW_K>(s, o, Linear, 0, x),
        IndexKind::Grid => {
            let config = s.config::<R>(o.steering, o.seed);
            let (mut heads, mut next) = (Vec::new(), Vec::new());
            let (grid, extra) = grid_index(s, &config, &mut heads, &mut next);
            if wide {
                run_impl::<R, _, WIDE_K>(s, o, grid, extra, x)
            } else {
                run_impl::<R, _, NARROW_K>(s, o, grid, extra, x)
            }
        }
    }
}

/// The grid index of a run of `s` with `config`, on storage the caller
/// keeps: sizes `heads` (`Grid::required_cells`) and `next` (one link per
/// node of the arena) and returns the grid and the bytes of that storage.
/// The one place the examples build a `Grid`.
pub fn grid_index<'a, R: Real>(
    s: &Scenario,
    config: &Config<R>,
    heads: &'a mut Vec<u32>,
    next: &'a mut Vec<u32>,
) -> (Grid<'a, R>, usize) {
    let (bounds, ..) = s.parts::<R>();
    let cap = s.planner.max_nodes;
    heads.clear();
    heads.resize(
        Grid::required_cells(&bounds, config.neighbour_reach(), cap),
        0,
    );
    next.clear();
    next.resize(cap, 0);
    let bytes = (heads.len() + next.len()) * core::mem::size_of::<u32>();
    (Grid::new(config.neighbour_reach(), heads, next), bytes)
}

fn run_impl<R: Real, I: NearestIndex<R>, const K: usize>(
    s: &Scenario,
    o: RunOptions,
    index: I,
    index_bytes: usize,
    x: Extras,
) -> Result<RunResult<R>, String> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let mut nodes = vec![Node::<R>::EMPTY; s.planner.max_nodes];
    let mut config = s.config::<R>(o.steering, o.seed);
    if x.max_neighbours > 0 {
        config.max_neighbours = x.max_neighbours;
    }
    if s.has_constraints() {
        return run_constrained::<R, I, K>(s, o, index, index_bytes, x, config, &mut nodes);
    }
    if s.has_body_world() {
        return run_body::<R, I, K>(s, o, index, index_bytes, x, config, &mut nodes);
    }
    let zones = s.spheres::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut zone_order = vec![0u16; zones.len()];
    let t_build = Instant::now();
    let mut planner: Planner<'_, R, I, K> = Planner::new(problem, config, &mut nodes, index)
        .map_err(|e| format!("invalid problem: {e}"))?;
    // many zones: each iteration reads only a slab of them (same plan)
    let order_bytes = if planner.order_zones(&mut zone_order) {
        zones.len() * core::mem::size_of::<u16>()
    } else {
        0
    };
    drive(s, o, x, planner, index_bytes + order_bytes, t_build)
}

/// [`run_impl`] for a scenario with a body or ellipsoids: a `BodyWorld` of
/// the body, the keep-out spheres and the ellipsoids, the problem's
/// `keep_out` empty.
fn run_body<R: Real, I: NearestIndex<R>, const K: usize>(
    s: &Scenario,
    o: RunOptions,
    index: I,
    index_bytes: usize,
    x: Extras,
    config: Config<R>,
    nodes: &mut [Node<R>],
) -> Result<RunResult<R>, String> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let (body, zones, ellipsoids) = (s.body_spheres::<R>(), s.spheres::<R>(), s.ellipsoids::<R>());
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let world = BodyWorld::new(&body, &zones, &ellipsoids);
    let t_build = Instant::now();
    let planner: Planner<'_, R, I, K, BodyWorld<'_, R>> =
        Planner::with_world(problem, config, nodes, index, world)
            .map_err(|e| format!("invalid problem: {e}"))?;
    drive(s, o, x, planner, index_bytes, t_build)
}

/// [`run_impl`] for a scenario with rendezvous constraints: a
/// `ConstrainedWorld` around the body world (a body or ellipsoids) or the
/// sphere world, the problem's `keep_out` empty.
fn run_constrained<R: Real, I: NearestIndex<R>, const K: usize>(
    s: &Scenario,
    o: RunOptions,
    index: I,
    index_bytes: usize,
    x: Extras,
    config: Config<R>,
    nodes: &mut [Node<R>],
) -> Result<RunResult<R>, String> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let (body, zones, ellipsoids) = (s.body_spheres::<R>(), s.spheres::<R>(), s.ellipsoids::<R>());
    let (keep_in, keep_out) = (s.keep_in_of::<R>(), s.keep_out_cones_of::<R>());
    let constraints = Constraints {
        approach: s.approach_of::<R>(),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let t_build = Instant::now();
    if s.has_body_world() {
        let world = ConstrainedWorld::new(BodyWorld::new(&body, &zones, &ellipsoids), constraints);
        let planner: Planner<'_, R, I, K, ConstrainedWorld<'_, R, BodyWorld<'_, R>>> =
            Planner::with_world(problem, config, nodes, index, world)
                .map_err(|e| format!("invalid problem: {e}"))?;
        drive(s, o, x, planner, index_bytes, t_build)
    } else {
        let world = ConstrainedWorld::new(SphereWorld::new(&zones), constraints);
        let planner: Planner<'_, R, I, K, ConstrainedWorld<'_, R, SphereWorld<'_, R>>> =
            Planner::with_world(problem, config, nodes, index, world)
                .map_err(|e| format!("invalid problem: {e}"))?;
        drive(s, o, x, planner, index_bytes, t_build)
    }
}

/// Runs `o.iterations` iterations of a built planner and collects what
/// they produced; `extra_bytes` is the index and zone-order storage.
fn drive<R: Real, I: NearestIndex<R>, const K: usize, W: World<R>>(
    s: &Scenario,
    o: RunOptions,
    x: Extras,
    mut planner: Planner<'_, R, I, K, W>,
    extra_bytes: usize,
    t_build: Instant,
) -> Result<RunResult<R>, String> {
    let cpu0 = thread_cpu_ns();
    if x.no_shortcut {
        planner.set_path_shortcut(false);
    }
    planner.set_pruning(!x.no_prune);
    planner.set_reclaim(!x.no_reclaim);
    planner.set_informed_sampling(!x.no_informed);
    planner.set_ancestor_shortcut(!x.no_ancestors);
    planner.set_goal_edge(!x.no_goal_edge);
    planner.set_k_nearest(!x.no_k_nearest);
    // before the first step: a change resets the (fresh) tree
    planner.set_cost(x.cost);
    if x.budget_ms > 0.0 {
        return drive_anytime(s, o, x, planner, extra_bytes, t_build);
    }
    let t0 = Instant::now();
    let mut first_ms = None;
    let mut trace = Vec::new();
    if o.trace {
        trace.reserve(o.iterations as usize);
    }
    let mut checkpoints = Vec::new();
    for i in 0..o.iterations {
        let p = planner.step();
        if first_ms.is_none() && p.solved {
            first_ms = Some(t0.elapsed().as_secs_f64() * 1e3);
        }
        if o.trace {
            trace.push(p.best_cost);
        }
        if x.checkpoint_every > 0 && (i + 1) % x.checkpoint_every == 0 {
            let cpu = cpu0
                .zip(thread_cpu_ns())
                .map(|(a, b)| b.saturating_sub(a) as f64 * 1e-6);
            checkpoints.push((p.iterations, p.nodes, t0.elapsed().as_secs_f64() * 1e3, cpu));
        }
    }
    let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    let cpu_ms = match (cpu0, thread_cpu_ns()) {
        (Some(a), Some(b)) => Some(b.saturating_sub(a) as f64 * 1e-6),
        _ => None,
    };
    let p = planner.progress();
    let mut path = Vec::new();
    if let Some(n) = planner.path_len() {
        path = vec![Pose::IDENTITY; n];
        planner.path(&mut path).map_err(|e| e.to_string())?;
    }
    let bytes = core::mem::size_of::<Planner<'_, R, I, K, W>>()
        + s.planner.max_nodes * core::mem::size_of::<Node<R>>()
        + extra_bytes;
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
        checkpoints,
        cpu_ms,
        improvements: Vec::new(),
    })
}

/// [`drive`] in anytime mode: steps until both `x.budget_ms` and
/// `o.iterations` are spent, recording every improvement of the best cost.
fn drive_anytime<R: Real, I: NearestIndex<R>, const K: usize, W: World<R>>(
    s: &Scenario,
    o: RunOptions,
    x: Extras,
    mut planner: Planner<'_, R, I, K, W>,
    extra_bytes: usize,
    t_build: Instant,
) -> Result<RunResult<R>, String> {
    let cpu0 = thread_cpu_ns();
    let mut improvements = Vec::new();
    let mut best = planner.progress().best_cost.to_f64();
    let mut first_ms = None;
    if best.is_finite() {
        let ms = t_build.elapsed().as_secs_f64() * 1e3;
        first_ms = Some(ms);
        improvements.push((ms, 0, best));
    }
    loop {
        let p = planner.step();
        let c = p.best_cost.to_f64();
        let ms = t_build.elapsed().as_secs_f64() * 1e3;
        if c < best {
            best = c;
            first_ms.get_or_insert(ms);
            improvements.push((ms, p.iterations, c));
        }
        if p.iterations >= o.iterations && ms >= x.budget_ms {
            break;
        }
    }
    let wall_ms = t_build.elapsed().as_secs_f64() * 1e3;
    let cpu_ms = match (cpu0, thread_cpu_ns()) {
        (Some(a), Some(b)) => Some(b.saturating_sub(a) as f64 * 1e-6),
        _ => None,
    };
    let p = planner.progress();
    let mut path = Vec::new();
    if let Some(n) = planner.path_len() {
        path = vec![Pose::IDENTITY; n];
        planner.path(&mut path).map_err(|e| e.to_string())?;
    }
    let bytes = core::mem::size_of::<Planner<'_, R, I, K, W>>()
        + s.planner.max_nodes * core::mem::size_of::<Node<R>>()
        + extra_bytes;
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
        cost_trace: Vec::new(),
        tree: Vec::new(),
        checkpoints: Vec::new(),
        cpu_ms,
        improvements,
    })
}

/// Runs with the linear index.
pub fn run_linear<R: Real>(s: &Scenario, o: RunOptions) -> Result<RunResult<R>, String> {
    run::<R, Linear>(s, o, Linear)
}

/// [`run_linear`] with extras.
pub fn run_linear_with<R: Real>(
    s: &Scenario,
    o: RunOptions,
    x: Extras,
) -> Result<RunResult<R>, String> {
    run_impl::<R, Linear, NARROW_K>(s, o, Linear, 0, x)
}

/// Unused helper kept for the arena type (a compile-time-capacity example).
pub type DefaultArena = Arena<f64, 4096>;
