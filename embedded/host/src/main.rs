//! Prints the `dqrrt-hash` lines of the default scenario on the host, for
//! `.ci/embedded.sh` to compare with each firmware's.
//!
//! ```text
//! dqrrt-host [--iterations N] [--seed S] [--precision f32|f64|both]
//! ```
//! Defaults: the scenario's own budget and seed, both precisions.
//!
//! The targets plan with the grid index; the host also plans with the
//! linear scan and fails unless both give the same line (the same path and
//! tree bits), so equal hashes on a target mean "the same as either index".

use dqrrt::{Linear, Node};
use dqrrt_kernel::{
    GridWords, NoProbe, Precision, build_with, keep_out, outcome, plan, scenario::planner,
};
use std::process::ExitCode;

fn line<R: Precision>(seed: u64, iterations: u32) -> Result<String, String> {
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

fn main() -> ExitCode {
    let mut iterations = planner::MAX_ITERATIONS;
    let mut seed = planner::SEED;
    let mut precision = String::from("both");
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next();
        let parsed = match (flag.as_str(), value) {
            ("--iterations", Some(v)) => {
                v.parse().map(|n| iterations = n).map_err(|e| e.to_string())
            }
            ("--seed", Some(v)) => v.parse().map(|n| seed = n).map_err(|e| e.to_string()),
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
    let mut lines = Vec::new();
    if precision != "f64" {
        lines.push(line::<f32>(seed, iterations));
    }
    if precision != "f32" {
        lines.push(line::<f64>(seed, iterations));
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
