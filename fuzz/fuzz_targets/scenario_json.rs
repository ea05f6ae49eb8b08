//! The examples' scenario JSON reader on arbitrary text: it returns a
//! scenario or an error message, never panics; a parsed scenario converts to
//! planner inputs in both precisions and `Planner::new` accepts or rejects
//! them without panicking.
#![no_main]

#[path = "../../examples/common/scenario.rs"]
mod scenario;

use dqrrt::{Linear, Node, Planner, Problem, Real, Steering};
use dqrrt_fuzz::problem::edge_samples_bound;
use libfuzzer_sys::fuzz_target;
use scenario::Scenario;

fn construct<R: Real>(s: &Scenario) {
    let zones = s.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    // the file's capacity is not allocated: a few nodes are enough to validate
    let mut nodes = vec![Node::<R>::EMPTY; s.planner.max_nodes.min(4)];
    for steering in [Steering::Screw, Steering::Decoupled] {
        let config = s.config::<R>(steering, s.planner.seed);
        if let Ok(mut p) = Planner::<R, Linear>::new(problem, config, &mut nodes, Linear) {
            assert!(p.progress().nodes == 1);
            // one step only if cheap (the planner target covers running)
            if zones.len() <= 64 && edge_samples_bound(&config, &bounds) <= 1000.0 {
                p.step();
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(s) = Scenario::parse(text) {
        // a parsed scenario prints and round-trips its numbers
        let _ = format!("{s:?}");
        construct::<f64>(&s);
        construct::<f32>(&s);
    }
});
