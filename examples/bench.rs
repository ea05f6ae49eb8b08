//! The benchmark harness: scenarios x seeds x steering x index, one JSON line
//! per run (build with `--release`; timings of a debug build mean nothing).
//!
//! ```text
//! cargo run --release --example bench -- [--scenario NAME|FILE]... [--seeds 1-10|1,2,5]
//!     [--steering screw,decoupled] [--index linear,grid] [--iterations N]
//!     [--precision f64|f32] [--scaling] [--no-shortcut] [--max-neighbours N]
//! ```
//! `--no-shortcut` runs plain RRT* (the planner's best-path shortcut off).
//! `--max-neighbours N` (1 to 256, default 64, the library's default) caps
//! the neighbours choose-parent and rewiring see; above 64 the planner is
//! built with room for 256, more than any scenario's rewire radius holds, so
//! the neighbour set is the whole radius set, as in OMPL's fixed-radius RRT*
//! (which has no cap). `bytes` counts the planner as built.
//! Defaults: every built-in scenario, seeds 1-10, both steerings, both
//! indexes, each scenario's own `max_iterations`, f64.
//!
//! Each line has: `scenario`, `seed`, `steering`, `index`, `precision`,
//! `shortcut`, `max_neighbours`, `iterations`, `wall_ms`, `us_per_iter`, `first_solution_iteration`,
//! `first_solution_ms`, `solved`, `cost`, `nodes`, `bytes` (planner, node
//! arena, index storage and, with 64 zones or more, the zone order) and
//! `bytes_per_node` (`bytes / max_nodes`), plus
//! `cpu_ms` / `cpu_us_per_iter` (the planning thread's CPU time, Linux only;
//! steadier than the wall clock on a shared machine).
//!
//! `--scaling` runs scale-50k (or the given scenario) and prints one line per
//! 1000 iterations (`iterations`, `nodes`, `ms_per_1000`), then one summary
//! line per tree size of about 1k, 10k and 49k nodes (the 1000-iteration
//! block during which the tree passes that size; 49k is the last block before
//! the arena is full, after which iterations only rewire).

#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use runner::{Extras, IndexKind, RunOptions, RunResult, run_with};
use scenario::{ALL, Scenario, parse_steering, steering_name};
use serde_json::json;
use std::process::ExitCode;

struct Args {
    scenarios: Vec<Scenario>,
    seeds: Vec<u64>,
    steering: Vec<dqrrt::Steering>,
    index: Vec<IndexKind>,
    iterations: Option<u32>,
    f32: bool,
    scaling: bool,
    no_shortcut: bool,
    max_neighbours: u32,
}

fn parse_seeds(s: &str) -> Result<Vec<u64>, String> {
    let mut out = Vec::new();
    for part in s.split(',') {
        if let Some((a, b)) = part.split_once('-') {
            let a: u64 = a.parse().map_err(|e| format!("--seeds {part}: {e}"))?;
            let b: u64 = b.parse().map_err(|e| format!("--seeds {part}: {e}"))?;
            if b < a || b - a > 100_000 {
                return Err(format!("--seeds {part}: bad range"));
            }
            out.extend(a..=b);
        } else {
            out.push(part.parse().map_err(|e| format!("--seeds {part}: {e}"))?);
        }
    }
    Ok(out)
}

fn load_scenario(s: &str) -> Result<Scenario, String> {
    match ALL.iter().find(|(name, _)| *name == s) {
        Some((_, text)) => Scenario::parse(text),
        None => Scenario::load(s),
    }
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        scenarios: Vec::new(),
        seeds: (1..=10).collect(),
        steering: vec![dqrrt::Steering::Screw, dqrrt::Steering::Decoupled],
        index: vec![IndexKind::Linear, IndexKind::Grid],
        iterations: None,
        f32: false,
        scaling: false,
        no_shortcut: false,
        max_neighbours: 0,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--scenario" => {
                for s in value()?.split(',') {
                    a.scenarios.push(load_scenario(s)?);
                }
            }
            "--seeds" => a.seeds = parse_seeds(&value()?)?,
            "--steering" => {
                a.steering = value()?
                    .split(',')
                    .map(parse_steering)
                    .collect::<Result<_, _>>()?
            }
            "--index" => {
                a.index = value()?
                    .split(',')
                    .map(IndexKind::parse)
                    .collect::<Result<_, _>>()?
            }
            "--iterations" => {
                a.iterations = Some(value()?.parse().map_err(|e| format!("--iterations: {e}"))?)
            }
            "--precision" => {
                a.f32 = match value()?.as_str() {
                    "f32" => true,
                    "f64" => false,
                    p => return Err(format!("unknown precision `{p}` (f64|f32)")),
                }
            }
            "--scaling" => a.scaling = true,
            "--no-shortcut" => a.no_shortcut = true,
            "--max-neighbours" => {
                let n: u32 = value()?
                    .parse()
                    .map_err(|e| format!("--max-neighbours: {e}"))?;
                if n == 0 || n as usize > runner::WIDE_K {
                    return Err(format!("--max-neighbours must be 1 to {}", runner::WIDE_K));
                }
                a.max_neighbours = n;
            }
            "-h" | "--help" => {
                println!(
                    "usage: bench [--scenario NAME|FILE[,..]]... [--seeds 1-10|1,2,5] [--steering screw,decoupled]\n\
                     \x20            [--index linear,grid] [--iterations N] [--precision f64|f32] [--scaling]\n\
                     \x20            [--no-shortcut] [--max-neighbours N]\n\
                     built-in scenarios: {}",
                    ALL.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown flag `{other}` (try --help)")),
        }
    }
    if a.scenarios.is_empty() {
        let names: &[&str] = if a.scaling {
            &["scale-50k"]
        } else {
            &ALL.iter().map(|(n, _)| *n).collect::<Vec<_>>()
        };
        for n in names {
            a.scenarios.push(load_scenario(n)?);
        }
    }
    Ok(a)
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
    let a = parse_args()?;
    let precision = if a.f32 { "f32" } else { "f64" };
    for s in &a.scenarios {
        let iterations = a.iterations.unwrap_or(s.planner.max_iterations);
        for &seed in &a.seeds {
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
                        max_neighbours: a.max_neighbours,
                    };
                    let r = if a.f32 {
                        one::<f32>(s, o, index, x)?
                    } else {
                        one::<f64>(s, o, index, x)?
                    };
                    let base = json!({
                        "scenario": s.name,
                        "seed": seed,
                        "steering": steering_name(steering),
                        "index": index.name(),
                        "precision": precision,
                        "shortcut": !a.no_shortcut,
                        "max_neighbours": if a.max_neighbours > 0 {
                            a.max_neighbours
                        } else {
                            s.config::<f64>(steering, seed).max_neighbours
                        },
                    });
                    if a.scaling {
                        scaling_lines(&base, &r, s.planner.max_nodes);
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
