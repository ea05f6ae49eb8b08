//! The main job: plan a scenario and print a summary (and optionally JSON).
//!
//! ```text
//! cargo run --release --example plan -- [--scenario FILE] [--steering screw|decoupled]
//!     [--seed N] [--iterations N] [--out FILE] [--svg FILE] [--index linear|grid]
//! ```
//! Without `--scenario` it plans the built-in default (the seed paper's
//! multi-obstacle scene). `--out` writes the JSON documented in the README.
//! `--svg` draws the tree and best path (three orthogonal views and one
//! oblique view, the same picture as `compare --svg` draws per mode).
//! `--index` picks the nearest-neighbour index (default `linear`); both give
//! the same path bits, only the time and `bytes used` differ.

#[path = "common/plot.rs"]
mod plot;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use runner::{Extras, IndexKind, RunOptions, run_with};
use scenario::{Scenario, parse_steering, steering_name};
use serde_json::json;
use std::process::ExitCode;

struct Args {
    scenario: Option<String>,
    steering: dqrrt::Steering,
    seed: Option<u64>,
    iterations: Option<u32>,
    out: Option<String>,
    svg: Option<String>,
    index: IndexKind,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        scenario: None,
        steering: dqrrt::Steering::Screw,
        seed: None,
        iterations: None,
        out: None,
        svg: None,
        index: IndexKind::Linear,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--scenario" => a.scenario = Some(value()?),
            "--steering" => a.steering = parse_steering(&value()?)?,
            "--seed" => a.seed = Some(value()?.parse().map_err(|e| format!("--seed: {e}"))?),
            "--iterations" => {
                a.iterations = Some(value()?.parse().map_err(|e| format!("--iterations: {e}"))?)
            }
            "--out" => a.out = Some(value()?),
            "--svg" => a.svg = Some(value()?),
            "--index" => a.index = IndexKind::parse(&value()?)?,
            "-h" | "--help" => {
                println!(
                    "usage: plan [--scenario FILE] [--steering screw|decoupled] [--seed N] [--iterations N] [--out FILE] [--svg FILE] [--index linear|grid]"
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown flag `{other}` (try --help)")),
        }
    }
    Ok(a)
}

fn main() -> ExitCode {
    match real_main() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("plan: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<ExitCode, String> {
    let args = parse_args()?;
    let sc = match &args.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default_scenario(),
    };
    let seed = args.seed.unwrap_or(sc.planner.seed);
    let iterations = args.iterations.unwrap_or(sc.planner.max_iterations);
    let opts = RunOptions {
        steering: args.steering,
        seed,
        iterations,
        trace: false,
        keep_tree: args.svg.is_some(),
    };
    let r = run_with::<f64>(&sc, opts, args.index, Extras::default())?;
    println!("scenario   {}", sc.name);
    println!("steering   {}", steering_name(args.steering));
    println!("seed       {seed}");
    println!("solved     {}", r.solved);
    println!("iterations {}", r.iterations);
    println!("nodes      {} / {}", r.nodes, sc.planner.max_nodes);
    match r.cost {
        Some(c) => println!("cost       {c:.6}"),
        None => println!("cost       -"),
    }
    println!("path       {} poses", r.path.len());
    match r.first_solution_iteration {
        Some(i) => println!("first sol. iteration {i}"),
        None => println!("first sol. -"),
    }
    println!(
        "time       {:.1} ms ({:.2} us/iteration)",
        r.wall_ms,
        1e3 * r.wall_ms / f64::from(r.iterations.max(1))
    );
    println!("bytes used {}", r.bytes);
    if let Some(out) = &args.out {
        let path: Vec<_> = r
            .path
            .iter()
            .map(|p| {
                json!({
                    "position": p.translation.to_array(),
                    "orientation": p.rotation.to_array(),
                })
            })
            .collect();
        let doc = json!({
            "scenario": sc.name,
            "steering": steering_name(args.steering),
            "seed": seed,
            "solved": r.solved,
            "iterations": r.iterations,
            "nodes": r.nodes,
            "cost": r.cost,
            "wall_ms": r.wall_ms,
            "first_solution_iteration": r.first_solution_iteration,
            "path": path,
        });
        let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
        std::fs::write(out, text + "\n").map_err(|e| format!("{out}: {e}"))?;
    }
    if let Some(file) = &args.svg {
        let scene = plot::Scene {
            scenario: &sc,
            steering: args.steering,
            seed,
            tree: &r.tree,
            path: &r.path,
            cost: r.cost,
        };
        plot::write_scenes_svg(file, &[scene])?;
    }
    Ok(if r.solved {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
