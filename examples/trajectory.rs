//! The trajectory study: plan scenarios over seeds with both steering
//! modes, fly every path (rest to rest under the scenario's limits), cost it
//! in the Hill frame, and print a markdown table: duration, peak control,
//! delta-v, the CW reference, and what timing costs next to planning.
//!
//! ```text
//! cargo run --release --example trajectory -- [--scenario NAME|FILE]... [--seeds 1-30]
//!     [--altitude-km KM] [--iterations N] [--svg-dir DIR] [--figure-seed N] [--runs FILE]
//! ```
//! `--help` is the manual. docs/trajectory.md has the command behind its
//! table and figures.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/flight.rs"]
mod flight;
#[path = "common/plot.rs"]
mod plot;
#[path = "common/plot_trajectory.rs"]
mod plot_trajectory;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use clap::Parser;
use dqrrt::{EdgeEffort, EdgeTiming, Steering, Trajectory};
use runner::{Extras, IndexKind, RunOptions, run_with};
use scenario::{ALL, Scenario, steering_name};
use serde_json::json;
use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

/// Trajectory study: plan, fly and cost each scenario over seeds, screw against decoupled.
///
/// For every scenario, seed and steering mode: plan with the scenario's planner block
/// (grid index), time the best path (each edge rest to rest, the fastest trapezoid
/// profile within the scenario's `limits`, or the defaults 0.1 m/s, 0.02 rad/s,
/// 0.01 m/s^2, 0.002 rad/s^2), and, with an orbit, compute the control acceleration
/// in the target's Hill frame, its peak and its delta-v, and the two-impulse
/// Clohessy-Wiltshire transfers between the same nodes in the same times. Prints a
/// markdown table of medians per scenario and mode, then the paired screw/decoupled
/// ratios per scenario. The table also gives what the stops at interior nodes cost
/// (half of each ramp's time, against an instant change of speed, and the two
/// edges' peak speeds of delta-v: an upper bound on what blending through the nodes
/// could save) and the cost of timing next to planning (the timing and effort of
/// one path, repeated to be measurable, against the planning run's CPU time).
#[derive(Parser)]
#[command(
    name = "trajectory",
    verbatim_doc_comment,
    args_override_self = true,
    allow_negative_numbers = true,
    disable_help_flag = true,
    after_help = cli::SCENARIO_FORMAT
)]
struct Args {
    /// Scenarios: names of built-in scenarios or scenario files, comma-separated;
    /// the flag may be repeated. Default: multi-obstacle-3d,rendezvous-hold-point.
    #[arg(
        long,
        value_name = "NAME|FILE",
        value_delimiter = ',',
        verbatim_doc_comment
    )]
    scenario: Vec<String>,
    /// Seeds: a range `1-30` (inclusive), a list `1,2,5`, or both.
    #[arg(long, value_name = "LIST", default_value = "1-30", value_parser = cli::seeds, verbatim_doc_comment)]
    seeds: cli::Seeds,
    /// Put every scenario on a circular orbit this many km above a spherical Earth
    /// (km, >= 0), overriding the file's `orbit`. Default: each file's own orbit;
    /// without one the control columns are `-`.
    #[arg(long, value_name = "KM", verbatim_doc_comment)]
    altitude_km: Option<f64>,
    /// Iterations per plan (a count). Default: each scenario's `planner.max_iterations`.
    #[arg(long, value_name = "N", value_parser = cli::positive_u32, verbatim_doc_comment)]
    iterations: Option<u32>,
    /// Draw speed, angular rate and control acceleration against time for
    /// --figure-seed, both modes, to DIR/trajectory-<scenario>.svg. Default: no
    /// pictures.
    #[arg(long, value_name = "DIR", verbatim_doc_comment)]
    svg_dir: Option<String>,
    /// The seed the pictures show.
    #[arg(long, value_name = "N", default_value_t = 1, verbatim_doc_comment)]
    figure_seed: u64,
    /// Write one JSON line per run to FILE: scenario, seed, steering, solved,
    /// edges, duration_s, delta_v_mps, peak_control_mps2, cw_delta_v_mps,
    /// plan_cpu_ms (the planning thread's CPU time, else wall), timing_us (timing
    /// plus effort of the path). Default: none.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    runs: Option<String>,
    /// Print this manual.
    #[arg(short, long, action = clap::ArgAction::HelpLong)]
    help: Option<bool>,
}

fn load_scenario(s: &str) -> Result<Scenario, String> {
    match ALL.iter().find(|(name, _)| *name == s) {
        Some((_, text)) => Scenario::parse(text),
        None => Scenario::load(s),
    }
}

/// One flown run.
#[derive(Clone, Debug)]
struct Run {
    seed: u64,
    steering: Steering,
    solved: bool,
    edges: usize,
    duration: f64,
    delta_v: Option<f64>,
    peak: Option<f64>,
    cw: Option<f64>,
    plan_ms: f64,
    timing_us: f64,
    /// What stopping at the interior nodes costs, an upper bound on what
    /// blending through them could save: time (s) and delta-v (m/s).
    stops: Option<(f64, f64)>,
}

/// The cost of the stops at interior nodes: each ramp takes `ramp / 2`
/// longer than an instant change of speed would, and stopping and starting
/// again needs at least the two edges' peak speeds of delta-v.
fn stops(edges: &[EdgeTiming<f64>]) -> (f64, f64) {
    edges.windows(2).fold((0.0, 0.0), |(t, v), w| {
        (
            t + 0.5 * (w[0].ramp + w[1].ramp),
            v + w[0].peak_speed + w[1].peak_speed,
        )
    })
}

fn median(v: impl Iterator<Item = f64>) -> Option<f64> {
    let mut v: Vec<f64> = v.filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    Some(plot::median_sorted(&v))
}

fn cell(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".into(), |x| format!("{x:.digits$}"))
}

fn sci(x: Option<f64>) -> String {
    x.map_or("-".into(), |x| format!("{x:.3e}"))
}

/// The time (us) of timing `path` and computing its effort, the best of
/// three rounds of enough repetitions to take about 2 ms each.
fn timing_cost(
    path: &[dqrrt::Pose<f64>],
    steering: Steering,
    limits: dqrrt::RateLimits<f64>,
    orbit: Option<&dqrrt::Orbit<f64>>,
) -> f64 {
    let n = path.len().saturating_sub(1);
    let mut edges = vec![EdgeTiming::default(); n];
    let mut eff = vec![EdgeEffort::default(); n];
    let mut once = || {
        if let Ok(tr) = Trajectory::new(path, steering, limits, &mut edges)
            && let Some(o) = orbit
        {
            let _ = std::hint::black_box(tr.effort(o, &mut eff));
        }
    };
    let t = Instant::now();
    once();
    let one = t.elapsed().as_secs_f64().max(1e-7);
    let reps = ((2e-3 / one) as usize).clamp(1, 100_000);
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t = Instant::now();
        for _ in 0..reps {
            once();
        }
        best = best.min(t.elapsed().as_secs_f64() / reps as f64);
    }
    best * 1e6
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("trajectory: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<(), String> {
    let args: Args = cli::parse();
    let names = if args.scenario.is_empty() {
        vec!["multi-obstacle-3d".into(), "rendezvous-hold-point".into()]
    } else {
        args.scenario.clone()
    };
    let mut runs_out = match &args.runs {
        Some(f) => Some(std::fs::File::create(f).map_err(|e| format!("{f}: {e}"))?),
        None => None,
    };
    let modes = [Steering::Screw, Steering::Decoupled];
    let mut all: Vec<(Scenario, Vec<Run>)> = Vec::new();
    for name in &names {
        let sc = load_scenario(name)?;
        let limits = flight::limits_of(&sc)?;
        let orbit = flight::orbit_of(&sc, args.altitude_km)?;
        eprintln!(
            "{}: limits {}; orbit {}",
            sc.name,
            flight::describe_limits(&sc, &limits),
            flight::describe_orbit(&sc, orbit.as_ref(), args.altitude_km)
        );
        let mut runs = Vec::new();
        let mut figure = Vec::new();
        for &seed in &args.seeds.0 {
            for steering in modes {
                let opts = RunOptions {
                    steering,
                    seed,
                    iterations: args.iterations.unwrap_or(sc.planner.max_iterations),
                    trace: false,
                    keep_tree: false,
                };
                let r = run_with::<f64>(&sc, opts, IndexKind::Grid, Extras::default())?;
                let plan_ms = r.cpu_ms.unwrap_or(r.wall_ms);
                let mut run = Run {
                    seed,
                    steering,
                    solved: r.solved,
                    edges: r.path.len().saturating_sub(1),
                    duration: f64::NAN,
                    delta_v: None,
                    peak: None,
                    cw: None,
                    plan_ms,
                    timing_us: f64::NAN,
                    stops: None,
                };
                if r.solved {
                    let f = flight::fly(&r.path, steering, limits, orbit.as_ref())?;
                    run.duration = f.duration;
                    run.delta_v = f.effort.map(|e| e.delta_v);
                    run.peak = f.effort.map(|e| e.peak_control);
                    run.cw = f.cw.and_then(Result::ok);
                    run.stops = Some(stops(&f.edges));
                    run.timing_us = timing_cost(&r.path, steering, limits, orbit.as_ref());
                    if seed == args.figure_seed && args.svg_dir.is_some() {
                        let rows = flight::samples(&r.path, steering, limits, orbit.as_ref(), 1.0)?;
                        figure.push((steering, rows));
                    }
                }
                if let Some(out) = runs_out.as_mut() {
                    let line = json!({
                        "scenario": sc.name,
                        "seed": seed,
                        "steering": steering_name(steering),
                        "solved": run.solved,
                        "edges": run.edges,
                        "duration_s": run.duration.is_finite().then_some(run.duration),
                        "delta_v_mps": run.delta_v,
                        "peak_control_mps2": run.peak,
                        "cw_delta_v_mps": run.cw,
                        "plan_cpu_ms": run.plan_ms,
                        "timing_us": run.timing_us.is_finite().then_some(run.timing_us),
                        "stops_s": run.stops.map(|s| s.0),
                        "stops_dv_mps": run.stops.map(|s| s.1),
                    });
                    writeln!(out, "{line}").map_err(|e| e.to_string())?;
                }
                runs.push(run);
            }
        }
        if let Some(dir) = &args.svg_dir {
            let file = format!("{dir}/trajectory-{}.svg", sc.name);
            let flown: Vec<_> = figure
                .iter()
                .map(|(s, rows)| plot_trajectory::Flown {
                    steering: *s,
                    samples: rows,
                })
                .collect();
            let title = format!(
                "{}, seed {}: each edge rest to rest within the limits",
                sc.name, args.figure_seed
            );
            let note = match &orbit {
                Some(_) => format!(
                    "Hill frame, {}",
                    flight::describe_orbit(&sc, orbit.as_ref(), args.altitude_km)
                ),
                None => "no orbit: control not computed".into(),
            };
            plot_trajectory::write_trajectory_svg(&file, &title, &limits, &flown, &note)?;
            eprintln!("wrote {file}");
        }
        all.push((sc, runs));
    }
    println!(
        "| scenario | steering | solved | edges | duration (s) | peak control (m/s^2) | delta-v (m/s) | CW reference (m/s) | interior stops: s, m/s | plan CPU (ms) | timing + effort (us) | timing / plan |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (sc, runs) in &all {
        for steering in modes {
            let rs: Vec<&Run> = runs.iter().filter(|r| r.steering == steering).collect();
            let ok: Vec<&&Run> = rs.iter().filter(|r| r.solved).collect();
            let plan = median(ok.iter().map(|r| r.plan_ms));
            let tim = median(ok.iter().map(|r| r.timing_us));
            println!(
                "| {} | {} | {}/{} | {} | {} | {} | {} | {} | {}, {} | {} | {} | {} |",
                sc.name,
                steering_name(steering),
                ok.len(),
                rs.len(),
                cell(median(ok.iter().map(|r| r.edges as f64)), 0),
                cell(median(ok.iter().map(|r| r.duration)), 0),
                sci(median(ok.iter().filter_map(|r| r.peak))),
                cell(median(ok.iter().filter_map(|r| r.delta_v)), 3),
                cell(median(ok.iter().filter_map(|r| r.cw)), 3),
                cell(median(ok.iter().filter_map(|r| r.stops.map(|s| s.0))), 1),
                cell(median(ok.iter().filter_map(|r| r.stops.map(|s| s.1))), 3),
                cell(plan, 1),
                cell(tim, 1),
                sci(plan.zip(tim).map(|(p, t)| t / (p * 1e3))),
            );
        }
    }
    println!();
    println!(
        "| scenario | pairs | screw / decoupled: duration | peak control | delta-v | CW reference | seeds where screw needs less delta-v |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (sc, runs) in &all {
        let mut pairs = Vec::new();
        for &seed in &args.seeds.0 {
            let find = |st| {
                runs.iter()
                    .find(|r| r.seed == seed && r.steering == st && r.solved)
            };
            if let (Some(a), Some(b)) = (find(Steering::Screw), find(Steering::Decoupled)) {
                pairs.push((a, b));
            }
        }
        let ratio = |f: &dyn Fn(&Run) -> Option<f64>| {
            median(pairs.iter().filter_map(|(a, b)| Some(f(a)? / f(b)?)))
        };
        let cheaper = pairs
            .iter()
            .filter(|(a, b)| matches!((a.delta_v, b.delta_v), (Some(x), Some(y)) if x < y))
            .count();
        println!(
            "| {} | {} | {} | {} | {} | {} | {} of {} |",
            sc.name,
            pairs.len(),
            cell(ratio(&|r| Some(r.duration)), 3),
            cell(ratio(&|r| r.peak), 3),
            cell(ratio(&|r| r.delta_v), 3),
            cell(ratio(&|r| r.cw), 3),
            cheaper,
            pairs.len()
        );
    }
    Ok(())
}
