//! Prints the default scenario's path planned through the **Rust** API, in
//! the format of `examples/c/plan --bits` (one pose per line, the hex bit
//! patterns of its seven doubles), so CI can `diff` the C API's path
//! against it.
//!
//! ```text
//! cargo run -p dqrrt-ffi --release --example rust_path [-- --iterations N --seed N --steering screw|decoupled]
//! ```

#[path = "../../examples/common/scenario.rs"]
mod scenario;

use dqrrt::{Linear, Node, Planner, Pose, Problem, Steering};
use std::process::ExitCode;

fn main() -> ExitCode {
    let sc = scenario::Scenario::default_scenario();
    let mut iterations = sc.planner.max_iterations;
    let mut seed = sc.planner.seed;
    let mut steering = Steering::Screw;
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().unwrap_or_default();
        let ok = match flag.as_str() {
            "--iterations" => value.parse().map(|v| iterations = v).is_ok(),
            "--seed" => value.parse().map(|v| seed = v).is_ok(),
            "--steering" => scenario::parse_steering(&value)
                .map(|s| steering = s)
                .is_ok(),
            _ => false,
        };
        if !ok {
            eprintln!("usage: rust_path [--iterations N] [--seed N] [--steering screw|decoupled]");
            return ExitCode::from(2);
        }
    }
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<f64>::EMPTY; sc.planner.max_nodes];
    let config = sc.config::<f64>(steering, seed);
    let mut planner: Planner<'_, f64, Linear, 64> =
        match Planner::new(problem, config, &mut nodes, Linear) {
            Ok(p) => p,
            Err(e) => {
                eprintln!("rust_path: {e}");
                return ExitCode::from(2);
            }
        };
    planner.run(iterations);
    let Some(n) = planner.path_len() else {
        return ExitCode::from(1);
    };
    let mut path = vec![Pose::<f64>::IDENTITY; n];
    if planner.path(&mut path).is_err() {
        return ExitCode::from(2);
    }
    for p in &path {
        let (t, q) = (p.translation, p.rotation);
        let v = [t.x, t.y, t.z, q.w, q.x, q.y, q.z];
        let line: Vec<String> = v.iter().map(|x| format!("{:016x}", x.to_bits())).collect();
        println!("{}", line.join(" "));
    }
    ExitCode::SUCCESS
}
