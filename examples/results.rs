//! The numbers of `docs/planner-results.md`: every shipped scenario, both
//! steering modes, seeds 1..=N (default 10), the scenario's own iteration
//! budget, in f64 (or f32). For each (scenario, steering): how many seeds
//! solved it, how many of those paths pass the independent checker of
//! `tests/common/checker.rs`, the median cost, the median wall time and the
//! median microseconds per iteration; then `size_of` of a node and of the
//! planner.
//!
//! ```text
//! cargo run --release --example results -- [--seeds N] [--only NAME]... [--skip NAME]... [--f32]
//! ```
//! Prints a Markdown table. Run it alone (timings), in release. `--help` is
//! the manual.

#[path = "../tests/common/checker.rs"]
mod checker;
#[path = "common/cli.rs"]
mod cli;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use clap::Parser;
use dqrrt::{Linear, Node, Planner, Problem, Real, Steering};
use runner::RunOptions;
use scenario::{Scenario, steering_name};
use std::process::ExitCode;

/// The per-scenario figures of docs/planner-results.md, as a Markdown table.
///
/// Every built-in scenario, both steering modes, seeds 1 to --seeds, each scenario's own
/// iteration budget, the linear index. Per (scenario, steering): seeds solved, paths
/// the independent checker accepts, median cost, median first-solution iteration,
/// median wall time (ms) and median microseconds per iteration; then the sizes in bytes
/// of a node and of the planner. One line of progress per run goes to stderr. Run it
/// alone (timings), in release.
#[derive(Parser)]
#[command(
    name = "results",
    verbatim_doc_comment,
    args_override_self = true,
    allow_negative_numbers = true,
    disable_help_flag = true
)]
struct Args {
    /// Seeds per scenario and steering (a count, at least 1): seeds 1 to N.
    #[arg(
        long,
        value_name = "N",
        default_value = "10",
        value_parser = cli::positive_u64,
        verbatim_doc_comment
    )]
    seeds: u64,
    /// Run only this built-in scenario (by name); repeat for more.
    /// Default: all of them.
    #[arg(long, value_name = "NAME", verbatim_doc_comment)]
    only: Vec<String>,
    /// Leave out this built-in scenario (by name); repeat for more.
    #[arg(long, value_name = "NAME", verbatim_doc_comment)]
    skip: Vec<String>,
    /// Plan in f32 instead of f64.
    #[arg(long, verbatim_doc_comment)]
    f32: bool,
    /// Print this manual.
    #[arg(short, long, action = clap::ArgAction::HelpLong)]
    help: Option<bool>,
}

fn median(v: &mut [f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

fn fmt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "-".to_string(), |x| format!("{x:.digits$}"))
}

/// One row of the table.
fn row<R: Real>(sc: &Scenario, steering: Steering, seeds: u64) -> Result<String, String> {
    let zones = sc.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let (mut solved, mut checked) = (0u64, 0u64);
    let (mut costs, mut walls, mut per_iter, mut firsts) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for seed in 1..=seeds {
        let o = RunOptions {
            steering,
            seed,
            iterations: sc.planner.max_iterations,
            trace: false,
            keep_tree: false,
        };
        let r = runner::run::<R, Linear>(sc, o, Linear)?;
        walls.push(r.wall_ms);
        per_iter.push(1e3 * r.wall_ms / f64::from(r.iterations.max(1)));
        if r.solved {
            solved += 1;
            let cost = r.cost.map_or(f64::NAN, Real::to_f64);
            costs.push(cost);
            if let Some(i) = r.first_solution_iteration {
                firsts.push(f64::from(i));
            }
            let spec = checker::Spec::new(&problem, &sc.config::<R>(steering, seed));
            let e = checker::Expect {
                cost: Some(cost),
                reaches_goal: true,
            };
            match checker::check_path(&spec, &r.path, e) {
                Ok(_) => checked += 1,
                Err(e) => eprintln!(
                    "{} {} seed {seed}: CHECKER FAILED: {e}",
                    sc.name,
                    steering_name(steering)
                ),
            }
        }
        eprintln!(
            "{} {} seed {seed}: solved {} cost {} wall {:.1} ms",
            sc.name,
            steering_name(steering),
            r.solved,
            fmt(r.cost.map(Real::to_f64), 3),
            r.wall_ms
        );
    }
    Ok(format!(
        "| {} | {} | {solved}/{seeds} | {checked}/{solved} | {} | {} | {} | {} | {} |",
        sc.name,
        steering_name(steering),
        fmt(median(&mut costs), 2),
        fmt(median(&mut firsts), 0),
        fmt(median(&mut walls), 1),
        fmt(median(&mut per_iter), 2),
        sc.planner.max_iterations,
    ))
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("results: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<(), String> {
    let a: Args = cli::parse_with(|c| {
        let names: Vec<&str> = scenario::ALL.iter().map(|(n, _)| *n).collect();
        c.after_help(format!(
            "Built-in scenarios (the files of scenarios/, format in scenarios/README.md):\n    {}",
            names.join(", ")
        ))
    });
    let precision = if a.f32 { "f32" } else { "f64" };
    println!(
        "| scenario | steering | solved | checker ok | median cost | median first-solution iteration | median wall ms | median us/iteration | iterations |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, text) in scenario::ALL {
        if (!a.only.is_empty() && !a.only.iter().any(|o| o == name))
            || a.skip.iter().any(|s| s == name)
        {
            continue;
        }
        let sc = Scenario::parse(text)?;
        for steering in [Steering::Screw, Steering::Decoupled] {
            let line = if a.f32 {
                row::<f32>(&sc, steering, a.seeds)?
            } else {
                row::<f64>(&sc, steering, a.seeds)?
            };
            println!("{line}");
        }
    }
    println!();
    println!(
        "Precision {precision}, linear nearest-neighbour index, seeds 1..={}.",
        a.seeds
    );
    println!();
    println!("| type | bytes |");
    println!("|---|---|");
    println!("| `Node<f32>` | {} |", size_of::<Node<f32>>());
    println!("| `Node<f64>` | {} |", size_of::<Node<f64>>());
    println!(
        "| `Planner<'_, f32>` (K = 64, linear index) | {} |",
        size_of::<Planner<'_, f32>>()
    );
    println!(
        "| `Planner<'_, f64>` (K = 64, linear index) | {} |",
        size_of::<Planner<'_, f64>>()
    );
    Ok(())
}
