//! Flies the default scenario's path planned through the **Rust** API and
//! prints what `examples/c/trajectory --bits` prints (the hex bit patterns
//! of the edge timings, the samples, the state at mid-time, each edge's
//! effort and CW impulses, then duration, delta-v, peak control and the CW
//! reference), so CI can `diff` the C API's trajectory against it.
//!
//! ```text
//! cargo run -p dqrrt-ffi --release --example rust_trajectory [-- --seed N --steering screw|decoupled --dt S --altitude-km H]
//! ```

#[path = "../../examples/common/scenario.rs"]
mod scenario;

use dqrrt::{
    EdgeEffort, EdgeTiming, Linear, Node, Orbit, Planner, Pose, Problem, RateLimits, Sample,
    Steering, Trajectory, TwoImpulse,
};
use std::process::ExitCode;

fn line(v: &[f64]) {
    let words: Vec<String> = v.iter().map(|x| format!("{:016x}", x.to_bits())).collect();
    println!("{}", words.join(" "));
}

fn sample_line(s: &Sample<f64>) {
    let (t, q) = (s.pose.translation, s.pose.rotation);
    let mut v = vec![s.t, t.x, t.y, t.z, q.w, q.x, q.y, q.z];
    v.extend(s.velocity.to_array());
    v.extend(s.angular_velocity.to_array());
    v.extend(s.control.to_array());
    line(&v);
}

fn main() -> ExitCode {
    let sc = scenario::Scenario::default_scenario();
    let mut seed = sc.planner.seed;
    let mut steering = Steering::Screw;
    let mut dt = 1.0f64;
    let mut altitude_km = 400.0f64;
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().unwrap_or_default();
        let ok = match flag.as_str() {
            "--seed" => value.parse().map(|v| seed = v).is_ok(),
            "--steering" => scenario::parse_steering(&value)
                .map(|s| steering = s)
                .is_ok(),
            "--dt" => value.parse().map(|v| dt = v).is_ok(),
            "--altitude-km" => value.parse().map(|v| altitude_km = v).is_ok(),
            _ => false,
        };
        if !ok {
            eprintln!(
                "usage: rust_trajectory [--seed N] [--steering screw|decoupled] [--dt S] [--altitude-km H]"
            );
            return ExitCode::from(2);
        }
    }
    match run(&sc, seed, steering, dt, altitude_km) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("rust_trajectory: {e}");
            ExitCode::from(2)
        }
    }
}

/// Plans, flies and prints; `Ok(false)` when the plan is unsolved.
fn run(
    sc: &scenario::Scenario,
    seed: u64,
    steering: Steering,
    dt: f64,
    altitude_km: f64,
) -> Result<bool, String> {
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
        Planner::new(problem, config, &mut nodes, Linear).map_err(|e| e.to_string())?;
    planner.run(sc.planner.max_iterations);
    let Some(n) = planner.path_len() else {
        return Ok(false);
    };
    let mut path = vec![Pose::<f64>::IDENTITY; n];
    planner.path(&mut path).map_err(|e| e.to_string())?;

    let limits = RateLimits::scenario_defaults();
    let orbit = Orbit::circular_at_altitude(altitude_km * 1e3).map_err(|e| e.to_string())?;
    let mut edges = vec![EdgeTiming::default(); n - 1];
    let tr = Trajectory::new(&path, steering, limits, &mut edges).map_err(|e| e.to_string())?;
    let count = tr.sample_len(dt).map_err(|e| e.to_string())?;
    let mut samples = vec![Sample::default(); count];
    tr.sample(dt, Some(&orbit), &mut samples)
        .map_err(|e| e.to_string())?;
    let mid = tr
        .state_at(tr.duration() / 2.0, Some(&orbit))
        .map_err(|e| e.to_string())?;
    let mut efforts = vec![EdgeEffort::default(); n - 1];
    let effort = tr.effort(&orbit, &mut efforts).map_err(|e| e.to_string())?;
    let mut impulses = vec![TwoImpulse::default(); n - 1];
    let reference = tr
        .cw_reference(&orbit, &mut impulses)
        .map_err(|e| e.to_string())?;

    for e in tr.edges() {
        line(&[
            e.start,
            e.duration,
            e.ramp,
            e.cruise,
            e.peak_rate,
            e.accel,
            e.length,
            e.angle,
            e.curvature,
            e.orientation_sign,
            e.peak_speed,
        ]);
    }
    samples.iter().for_each(sample_line);
    sample_line(&mid);
    for (e, i) in efforts.iter().zip(&impulses) {
        let mut v = vec![e.delta_v, e.peak_control];
        v.extend(i.dv1.to_array());
        v.extend(i.dv2.to_array());
        line(&v);
    }
    line(&[
        tr.duration(),
        effort.delta_v,
        effort.peak_control,
        reference,
    ]);
    Ok(true)
}
