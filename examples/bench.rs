//! The benchmark harness: scenarios x seeds x steering x index, one JSON line
//! per run (build with `--release`; timings of a debug build mean nothing).
//!
//! ```text
//! cargo run --release --example bench -- [--scenario NAME|FILE]... [--seeds 1-10|1,2,5]
//!     [--steering screw,decoupled] [--index linear,grid] [--iterations N]
//!     [--precision f64|f32] [--scaling] [--no-shortcut] [--max-neighbours N]
//!     [--chaser file|point|enclosing-sphere]
//!     [--anytime [--checkpoints 10,20,...] [--iteration-checkpoints 1000,...] [--max-nodes N]]
//!     [--no-informed] [--no-goal-edge] [--no-ancestors] [--no-k-nearest]
//!     [--no-prune] [--no-reclaim] [--cost chord|motion]
//! ```
//! `--help` is the manual: every flag with its default, and the keys of the
//! JSON lines (of a run, and of `--scaling`'s per-block and summary lines).
//! It is the doc comment of `Args` and of its fields, below.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use clap::{Parser, ValueEnum};
use runner::{Extras, IndexKind, RunOptions, RunResult, run_with};
use scenario::{Chaser, Scenario, builtin, steering_name};
use serde_json::json;
use std::process::ExitCode;

/// Benchmark harness: scenarios x seeds x steering x index, one JSON line per run.
///
/// Build with --release: the timings of a debug build mean nothing. Each line has
/// scenario, seed, steering, index, precision, shortcut, max_neighbours, iterations,
/// wall_ms, us_per_iter (microseconds per iteration), cpu_ms and cpu_us_per_iter (the
/// planning thread's CPU time, Linux only, else null; steadier than the wall clock on
/// a shared machine), first_solution_iteration, first_solution_ms, solved, cost (the
/// scenario's metric, null when unsolved), nodes, bytes (planner, node arena, index
/// storage and, with 64 zones or more, the zone order, as built) and bytes_per_node
/// (bytes / the scenario's max_nodes).
///
/// With --scaling the lines are instead one per 1000 iterations (iterations, nodes,
/// ms_per_1000, cpu_ms_per_1000), then one summary line per tree size of about 1k,
/// 10k and 49k nodes (scaling_at_nodes, block_nodes, ms_per_1000, cpu_ms_per_1000:
/// the 1000-iteration block during which the tree passes that size; 49k is the last
/// block before the arena is full, after which iterations only rewire).
///
/// With --anytime each run instead steps until both the last wall-clock checkpoint
/// (--checkpoints, ms) and the last iteration checkpoint (--iteration-checkpoints) are
/// passed, in an arena of --max-nodes nodes (default 131072, so that the arena does not
/// fill), and prints one line in the shape of the OMPL anytime harness's: tool ("dqrrt"),
/// planner ("dqrrt-screw" or "dqrrt-decoupled"), scenario, seed, steering, index,
/// precision, options (shortcut, informed, goal_edge, ancestors), max_nodes, budget_ms,
/// checkpoints_ms, cost_at (the best cost at each wall-clock checkpoint, null while
/// unsolved; the clock starts before the planner is made), iteration_checkpoints,
/// cost_at_iterations (the best cost after that many iterations: deterministic, the
/// same on every machine), first_solution_ms,
/// first_solution_iteration, first_solution_cost, final_cost, solved, iterations, nodes,
/// wall_ms, cpu_ms, and trace ([wall ms, cost, iterations] at the first solution and at
/// every improvement).
#[derive(Parser)]
#[command(
    name = "bench",
    verbatim_doc_comment,
    args_override_self = true,
    allow_negative_numbers = true,
    disable_help_flag = true
)]
struct Args {
    /// Scenarios to run: names of built-in scenarios (listed below) or scenario
    /// files, comma-separated; the flag may be repeated and the lists add up.
    /// Default: every built-in scenario (with --scaling: scale-50k).
    #[arg(
        long,
        value_name = "NAME|FILE",
        value_delimiter = ',',
        verbatim_doc_comment
    )]
    scenario: Vec<String>,
    /// Seeds of the planner's random sampling: a range `1-10` (inclusive), a list
    /// `1,2,5`, or both (`1-3,7`); each scenario runs every seed.
    #[arg(
        long,
        value_name = "LIST",
        default_value = "1-10",
        value_parser = cli::seeds,
        verbatim_doc_comment
    )]
    seeds: cli::Seeds,
    /// Steering modes to run, comma-separated: `screw` (ScLERP) and/or `decoupled`
    /// (straight-line translation, SLERP rotation).
    #[arg(
        long,
        value_name = "screw,decoupled",
        value_delimiter = ',',
        action = clap::ArgAction::Set,
        default_value = "screw,decoupled",
        value_parser = cli::steering,
        verbatim_doc_comment
    )]
    steering: Vec<dqrrt::Steering>,
    /// Nearest-neighbour indexes to run, comma-separated: `linear` (a scan of every
    /// node) and/or `grid` (uniform grid). Both give the same paths, bit for bit.
    #[arg(
        long,
        value_name = "linear,grid",
        value_delimiter = ',',
        action = clap::ArgAction::Set,
        default_value = "linear,grid",
        value_parser = cli::index,
        verbatim_doc_comment
    )]
    index: Vec<IndexKind>,
    /// Iterations per run (a count). Default: each scenario's
    /// `planner.max_iterations`.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    iterations: Option<u32>,
    /// Floating-point precision of the planner: `f64` or `f32`.
    #[arg(
        long,
        value_name = "f64|f32",
        default_value = "f64",
        verbatim_doc_comment
    )]
    precision: Precision,
    /// Scaling mode: one line per 1000 iterations and the summary lines described
    /// above, on scale-50k unless --scenario is given.
    #[arg(long, verbatim_doc_comment)]
    scaling: bool,
    /// Edge cost: `chord` (the metric between an edge's end poses, the seed paper's)
    /// or `motion` (w_t times the flown translation's arc length, a screw edge's
    /// helix, plus the same rotation term). Default: chord. Lines of a motion-cost run carry `"cost_kind": "motion"`.
    #[arg(
        long,
        value_name = "chord|motion",
        default_value = "chord",
        value_parser = cli::cost,
        verbatim_doc_comment
    )]
    cost: dqrrt::Cost,
    /// Plain RRT*: the planner's best-path shortcut off. Default: on.
    #[arg(long, verbatim_doc_comment)]
    no_shortcut: bool,
    /// Pruning off: nodes that cannot lie on a cheaper path stay in the tree.
    /// Default: on. Lines of such a run carry `"prune": false`.
    #[arg(long, verbatim_doc_comment)]
    no_prune: bool,
    /// Reclaiming off: a full arena without a path only rewires. Default: on.
    /// Lines of such a run carry `"reclaim": false`.
    #[arg(long, verbatim_doc_comment)]
    no_reclaim: bool,
    /// Cap on the neighbours choose-parent and rewiring see (a count, 1 to 256).
    /// Default: 64, the library's. Above 64 the planner is built with room for 256,
    /// more than any scenario's rewire radius holds, so the neighbour set is the
    /// whole radius set, as in OMPL's fixed-radius RRT* (which has no cap); `bytes`
    /// counts the planner as built.
    #[arg(
        long,
        value_name = "N",
        value_parser = clap::value_parser!(u32).range(1..=runner::WIDE_K as i64),
        verbatim_doc_comment
    )]
    max_neighbours: Option<u32>,
    /// The chaser to plan for: `file` (each scenario's body; a point without one),
    /// `point` (the body left out), or `enclosing-sphere` (one sphere at the body
    /// origin holding the whole body, so that attitude decides nothing). Lines of a
    /// run with another chaser than `file` carry a `chaser` key.
    #[arg(
        long,
        value_name = "file|point|enclosing-sphere",
        default_value = "file",
        value_parser = cli::chaser,
        verbatim_doc_comment
    )]
    chaser: Chaser,
    /// Anytime mode: the best cost against wall-clock time and iterations (above).
    #[arg(long, verbatim_doc_comment)]
    anytime: bool,
    /// Wall-clock checkpoints of --anytime, in ms, comma-separated; the last is the
    /// budget.
    #[arg(
        long,
        value_name = "MS,...",
        value_delimiter = ',',
        default_value = "10,20,50,100,200,500,1000",
        verbatim_doc_comment
    )]
    checkpoints: Vec<f64>,
    /// Iteration checkpoints of --anytime, comma-separated; the last is the least
    /// number of iterations run (--iterations is ignored with --anytime).
    #[arg(
        long,
        value_name = "N,...",
        value_delimiter = ',',
        default_value = "1000,2000,4000,10000,20000,50000,100000",
        verbatim_doc_comment
    )]
    iteration_checkpoints: Vec<u32>,
    /// Node capacity of an --anytime run. Default: 131072.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    max_nodes: Option<usize>,
    /// Informed sampling off (on by default in the library).
    #[arg(long, verbatim_doc_comment)]
    no_informed: bool,
    /// The goal edge (from new nodes and the start to the goal pose) off.
    #[arg(long, verbatim_doc_comment)]
    no_goal_edge: bool,
    /// The ancestor shortcut of new nodes off.
    #[arg(long, verbatim_doc_comment)]
    no_ancestors: bool,
    /// The k-nearest neighbour cap (at most ceil(K_RRT ln n) neighbours)
    /// off: every iteration then considers up to --max-neighbours.
    #[arg(long, verbatim_doc_comment)]
    no_k_nearest: bool,
    /// Print this manual.
    #[arg(short, long, action = clap::ArgAction::HelpLong)]
    help: Option<bool>,
}

/// `--precision`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Precision {
    F64,
    F32,
}

fn load_scenario(s: &str) -> Result<Scenario, String> {
    match builtin().find(|(name, _)| *name == s) {
        Some((_, text)) => Scenario::parse(text),
        None => Scenario::load(s),
    }
}

/// The scenarios to run: those asked for, in order, or the defaults.
fn scenarios(a: &Args) -> Result<Vec<Scenario>, String> {
    if a.scenario.is_empty() {
        if a.scaling {
            return Ok(vec![load_scenario("scale-50k")?]);
        }
        return builtin().map(|(_, text)| Scenario::parse(text)).collect();
    }
    a.scenario.iter().map(|s| load_scenario(s)).collect()
}

fn one<R: dqrrt::Real>(
    s: &Scenario,
    o: RunOptions,
    k: IndexKind,
    x: Extras,
) -> Result<RunResult<f64>, String> {
    let r = run_with::<R>(s, o, k, x)?;
    Ok(RunResult {
        solved: r.solved,
        iterations: r.iterations,
        nodes: r.nodes,
        cost: r.cost.map(|c| c.to_f64()),
        wall_ms: r.wall_ms,
        first_solution_iteration: r.first_solution_iteration,
        first_solution_ms: r.first_solution_ms,
        path: Vec::new(),
        bytes: r.bytes,
        cost_trace: Vec::new(),
        tree: Vec::new(),
        checkpoints: r.checkpoints,
        cpu_ms: r.cpu_ms,
        improvements: r.improvements,
    })
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<(), String> {
    let a: Args = cli::parse_with(|c| {
        let names: Vec<&str> = builtin().map(|(n, _)| n).collect();
        c.after_help(format!(
            "Built-in scenarios (the files of scenarios/):\n    {}\n\n{}",
            names.join(", "),
            cli::SCENARIO_FORMAT
        ))
    });
    let mut scenarios: Vec<Scenario> = scenarios(&a)?
        .iter()
        .map(|s| s.with_chaser(a.chaser))
        .collect();
    if a.anytime {
        for s in &mut scenarios {
            s.planner.max_nodes = a.max_nodes.unwrap_or(131_072);
        }
    }
    let f32 = a.precision == Precision::F32;
    let precision = if f32 { "f32" } else { "f64" };
    let max_neighbours = a.max_neighbours.unwrap_or(0);
    for s in &scenarios {
        let iterations = if a.anytime {
            a.iteration_checkpoints.iter().copied().max().unwrap_or(0)
        } else {
            a.iterations.unwrap_or(s.planner.max_iterations)
        };
        for &seed in &a.seeds.0 {
            for &steering in &a.steering {
                for &index in &a.index {
                    let o = RunOptions {
                        steering,
                        seed,
                        iterations,
                        trace: false,
                        keep_tree: false,
                    };
                    let x = Extras {
                        checkpoint_every: if a.scaling { 1000 } else { 0 },
                        no_shortcut: a.no_shortcut,
                        no_prune: a.no_prune,
                        cost: a.cost,
                        no_reclaim: a.no_reclaim,
                        max_neighbours,
                        no_informed: a.no_informed,
                        no_goal_edge: a.no_goal_edge,
                        no_ancestors: a.no_ancestors,
                        no_k_nearest: a.no_k_nearest,
                        budget_ms: if a.anytime {
                            a.checkpoints
                                .iter()
                                .copied()
                                .fold(f64::MIN_POSITIVE, f64::max)
                        } else {
                            0.0
                        },
                    };
                    let r = if f32 {
                        one::<f32>(s, o, index, x)?
                    } else {
                        one::<f64>(s, o, index, x)?
                    };
                    let mut base = json!({
                        "scenario": s.name,
                        "seed": seed,
                        "steering": steering_name(steering),
                        "index": index.name(),
                        "precision": precision,
                        "shortcut": !a.no_shortcut,
                        "max_neighbours": if max_neighbours > 0 {
                            max_neighbours
                        } else {
                            s.config::<f64>(steering, seed).max_neighbours
                        },
                    });
                    if a.cost != dqrrt::Cost::Chord {
                        merge(&mut base, json!({ "cost_kind": cli::cost_name(a.cost) }));
                    }
                    if a.chaser != Chaser::File {
                        merge(&mut base, json!({ "chaser": a.chaser.name() }));
                    }
                    if a.no_prune {
                        merge(&mut base, json!({ "prune": false }));
                    }
                    if a.no_reclaim {
                        merge(&mut base, json!({ "reclaim": false }));
                    }
                    if a.scaling {
                        scaling_lines(&base, &r, s.planner.max_nodes);
                        continue;
                    }
                    if a.anytime {
                        anytime_line(&a, s, base, &r, steering);
                        continue;
                    }
                    let mut line = base;
                    let fields = json!({
                        "iterations": r.iterations,
                        "wall_ms": r.wall_ms,
                        "us_per_iter": 1e3 * r.wall_ms / f64::from(r.iterations.max(1)),
                        "cpu_ms": r.cpu_ms,
                        "cpu_us_per_iter": r.cpu_ms.map(|c| 1e3 * c / f64::from(r.iterations.max(1))),
                        "first_solution_iteration": r.first_solution_iteration,
                        "first_solution_ms": r.first_solution_ms,
                        "solved": r.solved,
                        "cost": r.cost,
                        "nodes": r.nodes,
                        "bytes": r.bytes,
                        "bytes_per_node": r.bytes as f64 / s.planner.max_nodes.max(1) as f64,
                    });
                    merge(&mut line, fields);
                    println!("{line}");
                }
            }
        }
    }
    Ok(())
}

/// The --anytime line of a run (keys in `Args`' manual).
fn anytime_line(
    a: &Args,
    s: &Scenario,
    mut line: serde_json::Value,
    r: &RunResult<f64>,
    steering: dqrrt::Steering,
) {
    let imp = &r.improvements;
    let at_ms: Vec<Option<f64>> = a
        .checkpoints
        .iter()
        .map(|&c| imp.iter().rev().find(|e| e.0 <= c).map(|e| e.2))
        .collect();
    let at_it: Vec<Option<f64>> = a
        .iteration_checkpoints
        .iter()
        .map(|&c| imp.iter().rev().find(|e| e.1 <= c).map(|e| e.2))
        .collect();
    merge(
        &mut line,
        json!({
            "tool": "dqrrt",
            "planner": format!("dqrrt-{}", steering_name(steering)),
            "options": {
                "shortcut": !a.no_shortcut,
                "informed": !a.no_informed,
                "goal_edge": !a.no_goal_edge,
                "ancestors": !a.no_ancestors,
                "k_nearest": !a.no_k_nearest,
            },
            "max_nodes": s.planner.max_nodes,
            "budget_ms": a.checkpoints.iter().copied().fold(0.0, f64::max),
            "checkpoints_ms": a.checkpoints,
            "cost_at": at_ms,
            "iteration_checkpoints": a.iteration_checkpoints,
            "cost_at_iterations": at_it,
            "first_solution_ms": r.first_solution_ms,
            "first_solution_iteration": r.first_solution_iteration,
            "first_solution_cost": imp.first().map(|e| e.2),
            "final_cost": r.cost,
            "solved": r.solved,
            "iterations": r.iterations,
            "nodes": r.nodes,
            "wall_ms": r.wall_ms,
            "cpu_ms": r.cpu_ms,
            "trace": imp.iter().map(|e| json!([e.0, e.2, e.1])).collect::<Vec<_>>(),
        }),
    );
    println!("{line}");
}

fn merge(a: &mut serde_json::Value, b: serde_json::Value) {
    if let (Some(a), serde_json::Value::Object(b)) = (a.as_object_mut(), b) {
        a.extend(b);
    }
}

fn scaling_lines(base: &serde_json::Value, r: &RunResult<f64>, capacity: usize) {
    // (iterations, nodes, wall ms, CPU ms) at the previous checkpoint
    let mut prev = (0u32, 1u32, 0.0f64, Some(0.0f64));
    let mut blocks = Vec::new();
    for &(it, nodes, ms, cpu) in &r.checkpoints {
        let mut line = base.clone();
        let span = f64::from((it - prev.0).max(1));
        let per = 1000.0 * (ms - prev.2) / span;
        let cpu_per = cpu.zip(prev.3).map(|(c, p)| 1000.0 * (c - p) / span);
        merge(
            &mut line,
            json!({
                "iterations": it,
                "nodes": nodes,
                "ms_per_1000": per,
                "cpu_ms_per_1000": cpu_per,
            }),
        );
        println!("{line}");
        blocks.push((prev.1, nodes, per, cpu_per));
        prev = (it, nodes, ms, cpu);
    }
    for target in [1000u32, 10_000, 49_000] {
        let hit = blocks
            .iter()
            .find(|(from, to, ..)| *from < target && *to >= target && (*from as usize) < capacity);
        let mut line = base.clone();
        merge(
            &mut line,
            json!({
                "scaling_at_nodes": target,
                "block_nodes": hit.map(|h| [h.0, h.1]),
                "ms_per_1000": hit.map(|h| h.2),
                "cpu_ms_per_1000": hit.and_then(|h| h.3),
            }),
        );
        println!("{line}");
    }
}
