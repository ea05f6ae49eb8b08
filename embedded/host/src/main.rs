//! Prints the `dqrrt-hash` lines of the default scenario, the
//! `dqrrt-hash-body` lines of the body scenario and the
//! `dqrrt-hash-docking` lines of the docking scenario on the host, for
//! `.ci/embedded.sh` to compare with each firmware's.
//!
//! ```text
//! dqrrt-host [--iterations N] [--seed S] [--precision f32|f64|both]
//! ```
//! Defaults: each scenario's own budget and seed, both precisions (a
//! `--iterations` or `--seed` given applies to every scenario).
//!
//! The targets plan with the grid index; the host also plans with the
//! linear scan and fails unless both give the same line (the same path and
//! tree bits), so equal hashes on a target mean "the same as either index".

use dqrrt::{Linear, Node};
use dqrrt_kernel::{
    DockingScene, GridWords, NoProbe, Precision, Scenario, body_spheres, build_body_with,
    build_docking_with, build_with, keep_out, outcome, outcome_of, plan, plan_body, plan_docking,
    scenario,
};
use std::process::ExitCode;

fn line<R: Precision>(seed: u64, iterations: u32) -> Result<String, String> {
    use scenario::planner;
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut grid = Box::new(GridWords::new());
    let o = plan::<R, _>(&mut nodes, &mut grid, seed, iterations, &mut NoProbe)
        .map_err(|e| format!("invalid problem: {e}"))?;
    let zones = keep_out::<R>();
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut linear = build_with(&mut nodes, Linear, &zones, seed)
        .map_err(|e| format!("invalid problem (linear): {e}"))?;
    let _ = linear.run(iterations);
    let l = outcome(&linear, seed);
    if l != o {
        return Err(format!(
            "the grid and the linear index disagree:\n  grid   {o}\n  linear {l}"
        ));
    }
    Ok(o.to_string())
}

/// The body scenario's line, with the grid, checked against the linear scan.
fn body_line<R: Precision>(seed: u64, iterations: u32) -> Result<String, String> {
    use scenario::body::planner;
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut grid = Box::new(GridWords::new());
    let o = plan_body::<R, _>(&mut nodes, &mut grid, seed, iterations, &mut NoProbe)
        .map_err(|e| format!("invalid body problem: {e}"))?;
    let (zones, body) = (keep_out::<R>(), body_spheres::<R>());
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut linear = build_body_with(&mut nodes, Linear, &body, &zones, seed)
        .map_err(|e| format!("invalid body problem (linear): {e}"))?;
    let _ = linear.run(iterations);
    let l = outcome_of(&linear, seed, Scenario::Body);
    if l != o {
        return Err(format!(
            "the grid and the linear index disagree on the body scenario:\n  grid   {o}\n  linear {l}"
        ));
    }
    Ok(o.to_string())
}

/// The docking scenario's line, with the grid, checked against the linear
/// scan.
fn docking_line<R: Precision>(seed: u64, iterations: u32) -> Result<String, String> {
    use scenario::docking::planner;
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut grid = Box::new(GridWords::new());
    let o = plan_docking::<R, _>(&mut nodes, &mut grid, seed, iterations, &mut NoProbe)
        .map_err(|e| format!("invalid docking problem: {e}"))?;
    let scene = DockingScene::<R>::new();
    let mut nodes = vec![Node::<R>::EMPTY; planner::MAX_NODES];
    let mut linear = build_docking_with(&mut nodes, Linear, &scene, seed)
        .map_err(|e| format!("invalid docking problem (linear): {e}"))?;
    let _ = linear.run(iterations);
    let l = outcome_of(&linear, seed, Scenario::Docking);
    if l != o {
        return Err(format!(
            "the grid and the linear index disagree on the docking scenario:\n  grid   {o}\n  linear {l}"
        ));
    }
    Ok(o.to_string())
}

fn main() -> ExitCode {
    let (mut iterations, mut seed): (Option<u32>, Option<u64>) = (None, None);
    let mut precision = String::from("both");
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next();
        let parsed = match (flag.as_str(), value) {
            ("--iterations", Some(v)) => v
                .parse()
                .map(|n| iterations = Some(n))
                .map_err(|e| e.to_string()),
            ("--seed", Some(v)) => v.parse().map(|n| seed = Some(n)).map_err(|e| e.to_string()),
            ("--precision", Some(v)) if ["f32", "f64", "both"].contains(&v.as_str()) => {
                precision = v;
                Ok(())
            }
            (f, _) => Err(format!("bad or incomplete flag `{f}`")),
        };
        if let Err(e) = parsed {
            eprintln!(
                "dqrrt-host: {e}\nusage: dqrrt-host [--iterations N] [--seed S] [--precision f32|f64|both]"
            );
            return ExitCode::from(2);
        }
    }
    let (dp, bp, kp) = (
        scenario::planner::MAX_ITERATIONS,
        scenario::body::planner::MAX_ITERATIONS,
        scenario::docking::planner::MAX_ITERATIONS,
    );
    let (d, b) = (
        (
            seed.unwrap_or(scenario::planner::SEED),
            iterations.unwrap_or(dp),
        ),
        (
            seed.unwrap_or(scenario::body::planner::SEED),
            iterations.unwrap_or(bp),
        ),
    );
    let k = (
        seed.unwrap_or(scenario::docking::planner::SEED),
        iterations.unwrap_or(kp),
    );
    let mut lines = Vec::new();
    if precision != "f64" {
        lines.push(line::<f32>(d.0, d.1));
    }
    if precision != "f32" {
        lines.push(line::<f64>(d.0, d.1));
    }
    if precision != "f64" {
        lines.push(body_line::<f32>(b.0, b.1));
    }
    if precision != "f32" {
        lines.push(body_line::<f64>(b.0, b.1));
    }
    if precision != "f64" {
        lines.push(docking_line::<f32>(k.0, k.1));
    }
    if precision != "f32" {
        lines.push(docking_line::<f64>(k.0, k.1));
    }
    for l in lines {
        match l {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("dqrrt-host: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
