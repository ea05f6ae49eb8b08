//! The main job: plan a scenario and print a summary (and optionally JSON).
//!
//! ```text
//! cargo run --release --example plan -- [--scenario FILE] [--steering screw|decoupled]
//!     [--seed N] [--iterations N] [--out FILE] [--svg FILE] [--index linear|grid]
//!     [--trajectory FILE.csv] [--dt SECONDS] [--cost chord|motion]
//! ```
//! Without `--scenario` it plans the built-in default (the seed paper's
//! multi-obstacle scene). `--out` writes the JSON documented in the README.
//! `--svg` draws the tree and best path (three orthogonal views and one
//! oblique view, the same picture as `compare --svg` draws per mode).
//! `--index` picks the nearest-neighbour index (default `grid`); both give
//! the same path bits, only the time and `bytes used` differ. A solved path
//! is also timed (each edge rest to rest under the scenario's `limits`) and,
//! with an `orbit`, costed in the Hill frame; `--trajectory` writes the
//! timed samples as CSV. `--help` is the manual.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/flight.rs"]
mod flight;
#[path = "common/plot.rs"]
mod plot;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use clap::Parser;
use runner::{Extras, IndexKind, RunOptions, run_with};
use scenario::{Scenario, steering_name};
use serde_json::json;
use std::process::ExitCode;

/// Plans one scenario with the dual-quaternion RRT* and prints a summary.
///
/// Without --scenario it plans the built-in default, the seed paper's multi-obstacle
/// scene (scenarios/multi-obstacle-3d.json). The summary goes to stdout; --out writes
/// the run as JSON, --svg draws it. A solved path is then timed: every edge flown
/// rest to rest along its own motion, as fast as the scenario's `limits` allow
/// (speed, angular rate, acceleration with the helix's centripetal part, angular
/// acceleration; defaults 0.1 m/s, 0.02 rad/s, 0.01 m/s^2, 0.002 rad/s^2), and, when
/// the scenario has an `orbit`, costed in the target's Hill frame: the summary gives
/// the duration, the peak control acceleration and the delta-v (and the two-impulse
/// Clohessy-Wiltshire reference between the same nodes in the same times, which
/// coasts on other arcs than the planned path). Exit status: 0 when a path was found,
/// 1 when not, 2 on bad arguments or input.
#[derive(Parser)]
#[command(
    name = "plan",
    verbatim_doc_comment,
    args_override_self = true,
    allow_negative_numbers = true,
    disable_help_flag = true,
    after_help = cli::SCENARIO_FORMAT
)]
struct Args {
    /// Scenario file to plan (JSON, the format of scenarios/README.md).
    /// Default: the built-in multi-obstacle scene.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    scenario: Option<String>,
    /// Edge cost: `chord` (the metric between an edge's end poses, the seed paper's)
    /// or `motion` (w_t times the flown translation's arc length, a screw edge's
    /// helix, plus the same rotation term). Default: chord.
    #[arg(
        long,
        value_name = "chord|motion",
        default_value = "chord",
        value_parser = cli::cost,
        verbatim_doc_comment
    )]
    cost: dqrrt::Cost,
    /// Steering between poses: `screw` (ScLERP: translation and rotation along one
    /// screw motion) or `decoupled` (straight-line translation, SLERP rotation).
    #[arg(
        long,
        value_name = "screw|decoupled",
        default_value = "screw",
        value_parser = cli::steering,
        verbatim_doc_comment
    )]
    steering: dqrrt::Steering,
    /// Seed of the planner's random sampling (a whole number).
    /// Default: the scenario's `planner.seed`.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    seed: Option<u64>,
    /// Iterations to run (a count; the planner keeps improving the path until the
    /// last). Default: the scenario's `planner.max_iterations`.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    iterations: Option<u32>,
    /// Write the run as JSON to FILE: scenario, steering, index, seed, solved,
    /// iterations, nodes, cost (the scenario's metric), wall_ms (milliseconds),
    /// first_solution_iteration, path: the poses from start to goal, each a
    /// position (m) and an orientation (unit quaternion [w, x, y, z]), and the timed
    /// path's duration_s (s), delta_v_mps (m/s), peak_control_mps2 (m/s^2) and
    /// cw_delta_v_mps (m/s; the two-impulse reference), null when unsolved or, for
    /// the last three, without an orbit (or a singular CW duration).
    /// Default: no JSON.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    out: Option<String>,
    /// Draw the tree and the best path to FILE (SVG: three orthogonal views and an
    /// oblique one, keep-out zones to scale). Default: no picture.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    svg: Option<String>,
    /// Nearest-neighbour index: `grid` (uniform grid) or `linear` (a scan of every
    /// node). Both give the same path, bit for bit; only the time and the bytes
    /// used differ.
    #[arg(
        long,
        value_name = "linear|grid",
        default_value = "grid",
        value_parser = cli::index,
        verbatim_doc_comment
    )]
    index: IndexKind,
    /// Write the timed trajectory of the path to FILE as CSV, header
    /// t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz: time (s), the body origin's
    /// position (m) and orientation (unit quaternion w, x, y, z), its linear velocity
    /// (m/s) and angular velocity (rad/s) in the scenario frame, and the control
    /// acceleration (m/s^2, Hill frame; zeros without an orbit). One row every --dt
    /// seconds plus one at the end of every edge (the nodes, at rest). Not written
    /// when no path is found. Default: no CSV.
    #[arg(long, value_name = "FILE.csv", verbatim_doc_comment)]
    trajectory: Option<String>,
    /// Time step (s) between the rows of --trajectory: a positive number.
    #[arg(
        long,
        value_name = "SECONDS",
        default_value_t = 1.0,
        verbatim_doc_comment
    )]
    dt: f64,
    /// Print this manual.
    #[arg(short, long, action = clap::ArgAction::HelpLong)]
    help: Option<bool>,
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
    let args: Args = cli::parse();
    let sc = match &args.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default_scenario(),
    };
    // bad limits, orbit or step are bad input: refused before planning
    let limits = flight::limits_of(&sc)?;
    let orbit = flight::orbit_of(&sc, None)?;
    dqrrt::trajectory::validate_time_step(args.dt).map_err(|e| format!("--dt: {e}"))?;
    let seed = args.seed.unwrap_or(sc.planner.seed);
    let iterations = args.iterations.unwrap_or(sc.planner.max_iterations);
    let opts = RunOptions {
        steering: args.steering,
        seed,
        iterations,
        trace: false,
        keep_tree: args.svg.is_some(),
    };
    let x = Extras {
        cost: args.cost,
        ..Extras::default()
    };
    let r = run_with::<f64>(&sc, opts, args.index, x)?;
    println!("scenario   {}", sc.name);
    println!("steering   {}", steering_name(args.steering));
    println!("index      {}", args.index.name());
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
    println!("limits     {}", flight::describe_limits(&sc, &limits));
    println!(
        "orbit      {}",
        flight::describe_orbit(&sc, orbit.as_ref(), None)
    );
    let fl = if r.solved {
        Some(flight::fly(&r.path, args.steering, limits, orbit.as_ref())?)
    } else {
        None
    };
    let cw = fl.as_ref().and_then(|f| f.cw).and_then(Result::ok);
    match &fl {
        Some(f) => {
            println!(
                "duration   {:.1} s ({} edges, each rest to rest)",
                f.duration,
                f.edges.len()
            );
            match f.effort {
                Some(e) => {
                    println!("peak u     {:.4e} m/s^2", e.peak_control);
                    println!("delta-v    {:.4} m/s", e.delta_v);
                }
                None => {
                    println!("peak u     - (no orbit)");
                    println!("delta-v    - (no orbit)");
                }
            }
            match f.cw {
                Some(Ok(v)) => println!(
                    "CW ref.    {v:.4} m/s (two impulses per edge, same nodes and times, natural-motion arcs)"
                ),
                Some(Err(e)) => println!("CW ref.    - ({e})"),
                None => {}
            }
        }
        None => println!("duration   - (no path)"),
    }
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
            "index": args.index.name(),
            "seed": seed,
            "solved": r.solved,
            "iterations": r.iterations,
            "nodes": r.nodes,
            "cost": r.cost,
            "cost_kind": cli::cost_name(args.cost),
            "wall_ms": r.wall_ms,
            "first_solution_iteration": r.first_solution_iteration,
            "path": path,
            "duration_s": fl.as_ref().map(|f| f.duration),
            "delta_v_mps": fl.as_ref().and_then(|f| f.effort).map(|e| e.delta_v),
            "peak_control_mps2": fl.as_ref().and_then(|f| f.effort).map(|e| e.peak_control),
            "cw_delta_v_mps": cw,
        });
        let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
        std::fs::write(out, text + "\n").map_err(|e| format!("{out}: {e}"))?;
    }
    if let Some(file) = &args.trajectory {
        if r.solved {
            let rows = flight::samples(&r.path, args.steering, limits, orbit.as_ref(), args.dt)?;
            flight::write_csv(file, &rows)?;
        } else {
            eprintln!("plan: no path found, {file} not written");
        }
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
