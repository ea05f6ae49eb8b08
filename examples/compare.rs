//! Compares the screw (ScLERP) planner with the decoupled baseline on one
//! scenario: the same seeds and budgets for both, a table of medians and
//! spreads, the raw rows as CSV, and SVG pictures.
//!
//! ```text
//! cargo run --release --example compare -- [--scenario FILE] [--seeds N] [--first-seed S]
//!     [--iterations N] [--csv FILE] [--table FILE] [--svg FILE] [--cost-svg FILE]
//!     [--picture-seed S] [--chaser file|point|enclosing-sphere] [--cost chord|motion]
//! ```
//! Without `--scenario` it runs the built-in default (the seed paper's
//! multi-obstacle scene) with 30 seeds (1..=30) and the scenario's iteration
//! budget. The table (Markdown) goes to stdout and to `--table`; `--csv`
//! writes one row per run; `--svg` draws the tree and best path of
//! `--picture-seed` (default: the first seed) for both modes side by side;
//! `--cost-svg` plots the best cost against iterations for every seed.
//! A scenario with a body or keep-out ellipsoids plans in a `BodyWorld`
//! (see `common/runner.rs`) and its clearance is the body's: the smallest
//! distance from a body sphere's surface to a zone's. `--chaser point` or
//! `enclosing-sphere` plans the same scene for another chaser. A scenario
//! with rendezvous constraints (`approach`, `attitude`) plans in its
//! `ConstrainedWorld`, and the table adds the smallest margin of each
//! constraint kind along the path, re-sampled (every 5 cm of translation
//! and every mrad of rotation).
//! `--help` is the manual.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/plot.rs"]
mod plot;
#[path = "common/runner.rs"]
mod runner;
#[path = "common/scenario.rs"]
mod scenario;

use clap::Parser;
use dqrrt::metrics::{PathMetrics, path_metrics};
use dqrrt::{
    BodyWorld, Clearance, ConfigError, ConstrainedWorld, Constraints, Edge, EdgeQuery, Limits,
    Margins, Pose, Rng, Scope, Sphere, SphereWorld, Steering, Vec3, World,
};
use plot::{CostTraces, Scene};
use runner::{Extras, RunOptions, RunResult, run_linear_with};
use scenario::{Chaser, Scenario, steering_name};
use std::fmt::Write as _;
use std::process::ExitCode;

const MODES: [Steering; 2] = [Steering::Screw, Steering::Decoupled];

/// Clearance sampling for the metrics (m of arc length).
const CLEARANCE_SPACING: f64 = 0.05;

/// Rotation between two re-sampled poses for the constraint margins (rad).
const MARGIN_ROTATION_SPACING: f64 = 1e-3;

/// The smallest margin (rad) of each constraint kind along a path: every
/// edge re-sampled at [`CLEARANCE_SPACING`] of translation and
/// [`MARGIN_ROTATION_SPACING`] of rotation, ends included, each pose's
/// margins from `ConstrainedWorld::margins` (a report, not the planner's
/// proof). `[corridor, alignment, keep-in, keep-out]`, infinite where a
/// kind is absent or never applies.
fn path_margins<W: World<f64>>(
    world: &ConstrainedWorld<'_, f64, W>,
    steering: Steering,
    path: &[Pose<f64>],
) -> [f64; 4] {
    let mut m: Option<Margins<f64>> = None;
    for w in path.windows(2) {
        let e = Edge::new(steering, &w[0], &w[1]);
        let theta = w[0].rotation.angle_to(w[1].rotation);
        let n = (e.translation_length() / CLEARANCE_SPACING)
            .max(theta / MARGIN_ROTATION_SPACING)
            .ceil()
            .clamp(1.0, 1e7) as u32;
        let here = world.edge_margins(steering, &w[0], &w[1], n);
        m = Some(match m {
            Some(a) => a.min(&here),
            None => here,
        });
    }
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    m.map_or([f64::INFINITY; 4], |m| {
        [m.corridor, m.alignment, min(m.keep_in()), min(m.keep_out())]
    })
}

/// Compares the screw (ScLERP) planner with the decoupled baseline on one scenario.
///
/// Both steering modes run the same seeds with the same iteration budget. The table
/// (Markdown: median and quartiles of each path measure over the solved runs, and the
/// probability that a random screw run has the lower value) goes to stdout and to
/// --table; one line of progress per run goes to stderr. Then it times the steering
/// primitive alone (edge set-up plus 8 poses along it) for both modes.
#[derive(Parser)]
#[command(
    name = "compare",
    verbatim_doc_comment,
    args_override_self = true,
    allow_negative_numbers = true,
    disable_help_flag = true,
    after_help = cli::SCENARIO_FORMAT
)]
struct Args {
    /// Scenario file to run (JSON, the format of scenarios/README.md).
    /// Default: the built-in multi-obstacle scene (scenarios/multi-obstacle-3d.json).
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    scenario: Option<String>,
    /// How many seeds to run per mode (a count, at least 1): the seeds are
    /// --first-seed, --first-seed + 1, ...
    #[arg(
        long,
        value_name = "N",
        default_value = "30",
        value_parser = cli::positive_u32,
        verbatim_doc_comment
    )]
    seeds: u32,
    /// The first seed of the planner's random sampling (a whole number).
    #[arg(long, value_name = "S", default_value = "1", verbatim_doc_comment)]
    first_seed: u64,
    /// Iterations per run (a count). Default: the scenario's `planner.max_iterations`.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    iterations: Option<u32>,
    /// Write one CSV row per run to FILE (scenario, steering, seed, what the run
    /// measured and the path's metrics; lengths in m, angles in rad, times in ms).
    /// Default: no CSV.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    csv: Option<String>,
    /// Write the table (Markdown, as printed on stdout) to FILE too. Default: stdout only.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    table: Option<String>,
    /// Draw the tree and the best path of --picture-seed for both modes side by side
    /// to FILE (SVG: three orthogonal views and an oblique one). Default: no picture.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    svg: Option<String>,
    /// Plot the best cost against iterations for every seed and both modes to FILE
    /// (SVG). Default: no plot.
    #[arg(long, value_name = "FILE", verbatim_doc_comment)]
    cost_svg: Option<String>,
    /// The seed --svg draws (one of the seeds run). Default: --first-seed.
    #[arg(long, value_name = "S", verbatim_doc_comment)]
    picture_seed: Option<u64>,
    /// The chaser to plan for: `file` (the scenario's body; a point without one),
    /// `point` (the body left out), or `enclosing-sphere` (one sphere at the body
    /// origin holding the whole body, so that attitude decides nothing).
    #[arg(
        long,
        value_name = "file|point|enclosing-sphere",
        default_value = "file",
        value_parser = cli::chaser,
        verbatim_doc_comment
    )]
    chaser: Chaser,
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
    /// Print this manual.
    #[arg(short, long, action = clap::ArgAction::HelpLong)]
    help: Option<bool>,
}

/// The clearance `compare` reports for a chaser with a body: the smallest
/// distance (m) from a body sphere's surface to a keep-out zone's (a lower
/// bound for ellipsoids), a point's distance for an empty body. It is the
/// `World` that `path_metrics` asks for clearances; the planner's decisions
/// stay the `BodyWorld`'s (whose own translation clearance is half of this:
/// it leaves the other half to rotation).
struct BodyGap<'a> {
    world: BodyWorld<'a, f64>,
}

impl BodyGap<'_> {
    fn gap(&self, p: &Pose<f64>) -> f64 {
        let point = [Sphere {
            center: Vec3::new(0.0, 0.0, 0.0),
            radius: 0.0,
        }];
        let body = if self.world.body().is_empty() {
            &point[..]
        } else {
            self.world.body()
        };
        let mut m = f64::INFINITY;
        for b in body {
            let w = p.rotation.rotate(b.center) + p.translation;
            for z in self.world.spheres() {
                m = m.min(w.distance(z.center) - z.radius - b.radius);
            }
            for e in self.world.ellipsoids() {
                m = m.min(e.distance_lower_bound(w) - b.radius);
            }
        }
        m
    }
}

impl BodyGap<'_> {
    /// The share of the path's poses, sampled every `spacing` m of the
    /// origin's arc length (and at every node), at which one sphere at the
    /// origin enclosing the body (radius `extent`) would not clear the
    /// zones: there the body stays clear only by the room its shape leaves,
    /// so its attitude decides (for a body whose spheres cover a segment
    /// from the origin to `extent`, as the wings of body-multi-obstacle-3d
    /// do, some attitude at that position collides). `None` for an empty
    /// body or path.
    fn attitude_share(&self, steering: Steering, path: &[Pose<f64>], spacing: f64) -> Option<f64> {
        if self.world.body().is_empty() || path.is_empty() {
            return None;
        }
        let extent = self.world.extent();
        let tight = |p: &Pose<f64>| {
            let t = p.translation;
            self.world
                .spheres()
                .iter()
                .any(|z| t.distance(z.center) - z.radius <= extent)
                || self
                    .world
                    .ellipsoids()
                    .iter()
                    .any(|e| e.distance_lower_bound(t) <= extent)
        };
        let (mut all, mut hit) = (1u32, u32::from(tight(&path[0])));
        for w in path.windows(2) {
            let e = Edge::new(steering, &w[0], &w[1]);
            let n = ((e.translation_length() / spacing).ceil() as u32).max(1);
            for k in 1..=n {
                all += 1;
                hit += u32::from(tight(&e.at(f64::from(k) / f64::from(n))));
            }
        }
        Some(f64::from(hit) / f64::from(all))
    }
}

impl World<f64> for BodyGap<'_> {
    fn validate(&self, limits: &Limits<f64>) -> Result<(), ConfigError> {
        self.world.validate(limits)
    }
    fn is_valid(&self, pose: &Pose<f64>) -> bool {
        self.world.is_valid(pose)
    }
    fn clearance(&self, pose: &Pose<f64>) -> Clearance<f64> {
        Clearance {
            translation: self.gap(pose),
            rotation: f64::INFINITY,
        }
    }
    fn prepare(&mut self, limits: &Limits<f64>, center: &Pose<f64>, reach: f64) {
        self.world.prepare(limits, center, reach);
    }
    fn pose_free(&self, limits: &Limits<f64>, pose: &Pose<f64>, scope: Scope) -> bool {
        self.world.pose_free(limits, pose, scope)
    }
    fn edge_free(&self, limits: &Limits<f64>, edge: &EdgeQuery<'_, f64>) -> bool {
        self.world.edge_free(limits, edge)
    }
}

/// One run: what the runner measured and the path's metrics.
struct Row {
    steering: Steering,
    seed: u64,
    run: RunResult<f64>,
    metrics: Option<PathMetrics<f64>>,
    /// With a body: the share of the path's sampled poses where attitude
    /// decides (see [`BodyGap::attitude_share`]).
    attitude: Option<f64>,
    /// With constraints: [`path_margins`] of the solved path.
    margins: Option<[f64; 4]>,
    /// The motion-length cost of the path: `w_t` times the translation's
    /// arc length along the flown motion (helix or line) plus `w_r` times
    /// the half angles swept. The planner's cost charges each edge its chord
    /// instead; a screw edge's helix is longer than its chord.
    motion_cost: Option<f64>,
}

impl Row {
    fn us_per_iteration(&self) -> f64 {
        1e3 * self.run.wall_ms / f64::from(self.run.iterations.max(1))
    }
}

const CSV_HEADER: &str = "scenario,steering,seed,iterations,solved,nodes,first_solution_iteration,\
first_solution_ms,wall_ms,us_per_iteration,cost,path_poses,translation_length_m,chord_length_m,\
rotation_angle_rad,direct_rotation_rad,excess_rotation_rad,linear_turn_sum_rad,linear_turn_max_rad,\
linear_turn_total_rad,body_turn_total_rad,angular_turn_sum_rad,angular_turn_max_rad,screw_axis_angle_mean_rad,\
screw_axis_distance_mean_m,screw_axis_pairs,min_clearance_m,motion_cost";

fn opt<T: ToString>(x: Option<T>) -> String {
    x.map_or(String::new(), |v| v.to_string())
}

fn csv_line(scenario: &str, r: &Row) -> String {
    let mut s = format!(
        "{scenario},{},{},{},{},{},{},{},{},{},{},{}",
        steering_name(r.steering),
        r.seed,
        r.run.iterations,
        r.run.solved,
        r.run.nodes,
        opt(r.run.first_solution_iteration),
        opt(r.run.first_solution_ms),
        r.run.wall_ms,
        r.us_per_iteration(),
        opt(r.run.cost),
        r.run.path.len(),
    );
    let m = r.metrics;
    let f = |g: fn(&PathMetrics<f64>) -> f64| opt(m.as_ref().map(g));
    for v in [
        f(|m| m.translation_length),
        f(|m| m.chord_length),
        f(|m| m.rotation_angle),
        f(|m| m.direct_rotation),
        f(|m| m.excess_rotation),
        f(|m| m.linear_turn_sum),
        f(|m| m.linear_turn_max),
        f(|m| m.linear_turn_total),
        f(|m| m.body_turn_total),
        f(|m| m.angular_turn_sum),
        f(|m| m.angular_turn_max),
        f(|m| m.screw_axis_angle_mean),
        f(|m| m.screw_axis_distance_mean),
        opt(m.map(|m| m.screw_axis_pairs)),
        f(|m| m.min_clearance),
        opt(r.motion_cost),
    ] {
        s.push(',');
        s.push_str(&v);
    }
    s
}

/// Median and quartiles (linear interpolation between order statistics).
fn quartiles(mut v: Vec<f64>) -> Option<(f64, f64, f64)> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let q = |p: f64| {
        let x = p * (v.len() - 1) as f64;
        let (i, frac) = (x.floor() as usize, x - x.floor());
        let j = (i + 1).min(v.len() - 1);
        v[i] + frac * (v[j] - v[i])
    };
    Some((q(0.5), q(0.25), q(0.75)))
}

/// One table line: a measure over the solved runs of each mode.
type Measure = (&'static str, fn(&Row) -> Option<f64>);

fn measures() -> Vec<Measure> {
    let v: Vec<Measure> = vec![
        ("first solution (iteration)", |r| {
            r.run.first_solution_iteration.map(f64::from)
        }),
        ("time to first solution (ms)", |r| r.run.first_solution_ms),
        ("final cost (metric)", |r| r.run.cost),
        ("motion-length cost (w_t arc + w_r half angle)", |r| {
            r.motion_cost
        }),
        ("path poses", |r| r.metrics.map(|_| r.run.path.len() as f64)),
        ("translation length, actual motion (m)", |r| {
            r.metrics.map(|m| m.translation_length)
        }),
        ("translation chord length (m)", |r| {
            r.metrics.map(|m| m.chord_length)
        }),
        ("total rotation (deg)", |r| {
            r.metrics.map(|m| m.rotation_angle.to_degrees())
        }),
        ("rotation beyond direct start-goal (deg)", |r| {
            r.metrics.map(|m| m.excess_rotation.to_degrees())
        }),
        ("translation turning at waypoints, sum (deg)", |r| {
            r.metrics.map(|m| m.linear_turn_sum.to_degrees())
        }),
        ("translation turning at waypoints, max (deg)", |r| {
            r.metrics.map(|m| m.linear_turn_max.to_degrees())
        }),
        (
            "translation turning incl. inside edges, world frame (deg)",
            |r| r.metrics.map(|m| m.linear_turn_total.to_degrees()),
        ),
        (
            "translation turning incl. inside edges, body frame (deg)",
            |r| r.metrics.map(|m| m.body_turn_total.to_degrees()),
        ),
        ("angular-velocity turning at waypoints, sum (deg)", |r| {
            r.metrics.map(|m| m.angular_turn_sum.to_degrees())
        }),
        ("angular-velocity turning at waypoints, max (deg)", |r| {
            r.metrics.map(|m| m.angular_turn_max.to_degrees())
        }),
        ("screw-axis angle, consecutive edges, mean (deg)", |r| {
            r.metrics.map(|m| m.screw_axis_angle_mean.to_degrees())
        }),
        ("screw-axis distance at waypoints, mean (m)", |r| {
            r.metrics.map(|m| m.screw_axis_distance_mean)
        }),
        ("min clearance to zones (m)", |r| {
            r.metrics.map(|m| m.min_clearance)
        }),
        ("nodes in tree", |r| Some(f64::from(r.run.nodes))),
        ("time per iteration (us)", |r| Some(r.us_per_iteration())),
    ];
    v
}

fn fmt_num(x: f64) -> String {
    let a = x.abs();
    if a >= 1000.0 {
        format!("{x:.0}")
    } else if a >= 100.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else {
        format!("{x:.3}")
    }
}

/// The probability that a random screw run has a lower value than a random
/// decoupled run (ties count half): the Mann-Whitney statistic `U / (n m)`.
fn p_lower(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.is_empty() || b.is_empty() {
        return None;
    }
    let mut u = 0.0;
    for x in a {
        for y in b {
            u += if x < y {
                1.0
            } else if x == y {
                0.5
            } else {
                0.0
            };
        }
    }
    Some(u / (a.len() * b.len()) as f64)
}

fn table(sc: &Scenario, args: &Args, iterations: u32, rows: &[Row]) -> String {
    let mut t = String::new();
    let last = args.first_seed + u64::from(args.seeds) - 1;
    let solved = |s: Steering| {
        rows.iter()
            .filter(|r| r.steering == s && r.run.solved)
            .count()
    };
    let total = |s: Steering| rows.iter().filter(|r| r.steering == s).count();
    let (n1, n2) = (
        solved(Steering::Screw) as f64,
        solved(Steering::Decoupled) as f64,
    );
    let se = ((n1 + n2 + 1.0) / (12.0 * n1.max(1.0) * n2.max(1.0))).sqrt();
    let _ = writeln!(
        t,
        "Scenario `{}`{}, seeds {}..={last}, {iterations} iterations per run, {} nodes capacity. \
         Each cell: median (first quartile - third quartile) over the solved runs (times and node \
         counts: over all runs). Last column: the probability that a random screw run has the lower \
         value (0.5: no difference; with these run counts, values outside {:.2} - {:.2}, two \
         standard errors, are unlikely when there is none).\n",
        sc.name,
        match args.chaser {
            Chaser::File => String::new(),
            c => format!(" (chaser: {})", c.name()),
        },
        args.first_seed,
        sc.planner.max_nodes,
        0.5 - 2.0 * se,
        0.5 + 2.0 * se
    );
    let _ = writeln!(
        t,
        "| measure | screw (ScLERP) | decoupled | screw / decoupled (medians) | P(screw < decoupled) |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|");
    let _ = writeln!(
        t,
        "| solved | {} / {} | {} / {} | | |",
        solved(Steering::Screw),
        total(Steering::Screw),
        solved(Steering::Decoupled),
        total(Steering::Decoupled)
    );
    let mut measures = measures();
    if rows.iter().any(|r| r.attitude.is_some()) {
        // with a body only (the CSV keeps its columns)
        let at = measures.len().saturating_sub(2);
        measures.insert(
            at,
            ("path where attitude decides (% of sampled poses)", |r| {
                r.attitude.map(|a| 100.0 * a)
            }),
        );
    }
    if rows.iter().any(|r| r.margins.is_some()) {
        // with constraints only (the CSV keeps its columns); a kind that
        // never applies along a path (infinite margin) is left out
        let at = measures.len().saturating_sub(2);
        let kinds: [Measure; 4] = [
            ("smallest corridor margin (deg)", |r| {
                r.margins
                    .map(|m| m[0])
                    .filter(|x| x.is_finite())
                    .map(f64::to_degrees)
            }),
            ("smallest alignment margin (deg)", |r| {
                r.margins
                    .map(|m| m[1])
                    .filter(|x| x.is_finite())
                    .map(f64::to_degrees)
            }),
            ("smallest keep-in margin (deg)", |r| {
                r.margins
                    .map(|m| m[2])
                    .filter(|x| x.is_finite())
                    .map(f64::to_degrees)
            }),
            ("smallest keep-out margin (deg)", |r| {
                r.margins
                    .map(|m| m[3])
                    .filter(|x| x.is_finite())
                    .map(f64::to_degrees)
            }),
        ];
        for (k, m) in kinds.into_iter().enumerate() {
            measures.insert(at + k, m);
        }
    }
    for (name, f) in measures {
        let values = |s: Steering| -> Vec<f64> {
            rows.iter()
                .filter(|r| r.steering == s)
                .filter_map(f)
                .collect()
        };
        let (va, vb) = (values(Steering::Screw), values(Steering::Decoupled));
        let p = p_lower(&va, &vb).map_or("-".to_string(), |p| format!("{p:.2}"));
        let (a, b) = (quartiles(va), quartiles(vb));
        let show = |c: Option<(f64, f64, f64)>| {
            c.map_or("-".to_string(), |(m, lo, hi)| {
                format!("{} ({} - {})", fmt_num(m), fmt_num(lo), fmt_num(hi))
            })
        };
        let ratio = match (a, b) {
            (Some((x, _, _)), Some((y, _, _))) if y != 0.0 => format!("{:.2}", x / y),
            _ => "-".to_string(),
        };
        let _ = writeln!(t, "| {name} | {} | {} | {ratio} | {p} |", show(a), show(b));
    }
    t
}

/// The steering primitive alone, as the edge check uses it: set up the edge
/// between two poses and evaluate 8 poses along it. Poses: short steps
/// (`max_step` apart at most in translation) from random poses in the
/// bounds. Returns nanoseconds per edge for screw and decoupled, each the
/// best of 15 timed repetitions, the two modes interleaved (so that other
/// load on the machine disturbs both alike).
fn steering_ns(sc: &Scenario) -> (f64, f64) {
    let (lo, hi) = (
        scenario::v3::<f64>(sc.bounds_min),
        scenario::v3::<f64>(sc.bounds_max),
    );
    let mut rng = Rng::new(7);
    let step = sc.planner.max_step;
    let pairs: Vec<(Pose<f64>, Pose<f64>)> = (0..20_000)
        .map(|_| {
            let a = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let d = Vec3::new(
                rng.uniform(-step, step),
                rng.uniform(-step, step),
                rng.uniform(-step, step),
            );
            let b = Pose {
                translation: a.translation + d.scale(0.5),
                rotation: a.rotation.slerp(rng.rotation(), 0.1),
            };
            (a, b)
        })
        .collect();
    let time = |steering: Steering| {
        let t0 = std::time::Instant::now();
        for (a, b) in &pairs {
            let e = Edge::new(steering, std::hint::black_box(a), std::hint::black_box(b));
            for k in 1..=8 {
                // the whole pose is kept, so no part of it is optimised away
                std::hint::black_box(e.at(f64::from(k) / 8.0));
            }
        }
        t0.elapsed().as_secs_f64() * 1e9 / pairs.len() as f64
    };
    let (mut screw, mut decoupled) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..15 {
        screw = screw.min(time(Steering::Screw));
        decoupled = decoupled.min(time(Steering::Decoupled));
    }
    (screw, decoupled)
}

fn main() -> ExitCode {
    match real_main() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("compare: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<ExitCode, String> {
    let args: Args = cli::parse();
    let sc = match &args.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default_scenario(),
    }
    .with_chaser(args.chaser);
    let iterations = args.iterations.unwrap_or(sc.planner.max_iterations);
    let picture_seed = args.picture_seed.unwrap_or(args.first_seed);
    let zones = sc.spheres::<f64>();
    let (body, ellipsoids) = (sc.body_spheres::<f64>(), sc.ellipsoids::<f64>());
    // clearances: to the spheres for a point among spheres (as before
    // bodies existed), else the body's surface distance
    let world = SphereWorld::new(&zones);
    let gap = sc.has_body_world().then(|| BodyGap {
        world: BodyWorld::new(&body, &zones, &ellipsoids),
    });
    let (keep_in, keep_out) = (sc.keep_in_of::<f64>(), sc.keep_out_cones_of::<f64>());
    // the constraints alone around an empty world: only their margins are read
    let constrained = sc.has_constraints().then(|| {
        ConstrainedWorld::new(
            SphereWorld::new(&[]),
            Constraints {
                approach: sc.approach_of::<f64>(),
                keep_in: &keep_in,
                keep_out: &keep_out,
            },
        )
    });
    let metric = sc.config::<f64>(Steering::Screw, 0).metric();
    let mut rows = Vec::new();
    for i in 0..u64::from(args.seeds) {
        let seed = args.first_seed + i;
        for steering in MODES {
            let keep_tree = args.svg.is_some() && seed == picture_seed;
            let opts = RunOptions {
                steering,
                seed,
                iterations,
                trace: args.cost_svg.is_some(),
                keep_tree,
            };
            let x = Extras {
                cost: args.cost,
                ..Extras::default()
            };
            let run = run_linear_with::<f64>(&sc, opts, x)?;
            let metrics = if run.solved {
                let m = match &gap {
                    Some(g) => path_metrics(&run.path, steering, &metric, g, CLEARANCE_SPACING),
                    None => path_metrics(&run.path, steering, &metric, &world, CLEARANCE_SPACING),
                };
                Some(m.map_err(|e| format!("metrics of seed {seed}: {e}"))?)
            } else {
                None
            };
            eprintln!(
                "seed {seed:>4} {:<9} solved {:<5} cost {:>10} {:>8.1} ms",
                steering_name(steering),
                run.solved,
                run.cost.map_or("-".into(), |c| format!("{c:.3}")),
                run.wall_ms
            );
            let attitude = gap
                .as_ref()
                .filter(|_| run.solved)
                .and_then(|g| g.attitude_share(steering, &run.path, CLEARANCE_SPACING));
            let margins = constrained
                .as_ref()
                .filter(|_| run.solved)
                .map(|c| path_margins(c, steering, &run.path));
            let motion_cost = metrics.map(|m| {
                sc.planner.w_t * m.translation_length + sc.planner.w_r * 0.5 * m.rotation_angle
            });
            rows.push(Row {
                steering,
                seed,
                run,
                metrics,
                attitude,
                margins,
                motion_cost,
            });
        }
    }

    let mut text = table(&sc, &args, iterations, &rows);
    let (ns_s, ns_d) = steering_ns(&sc);
    let _ = writeln!(
        text,
        "\nSteering primitive alone (edge set-up plus 8 poses along it, best of 15 x 20000 edges): \
         screw {ns_s:.0} ns, decoupled {ns_d:.0} ns per edge, ratio {:.2}.",
        ns_s / ns_d
    );
    print!("{text}");
    if let Some(p) = &args.table {
        std::fs::write(p, &text).map_err(|e| format!("{p}: {e}"))?;
    }
    if let Some(p) = &args.csv {
        let mut s = String::from(CSV_HEADER);
        s.push('\n');
        for r in &rows {
            s.push_str(&csv_line(&sc.name, r));
            s.push('\n');
        }
        std::fs::write(p, s).map_err(|e| format!("{p}: {e}"))?;
    }
    if let Some(p) = &args.svg {
        let scenes: Vec<Scene> = rows
            .iter()
            .filter(|r| r.seed == picture_seed)
            .map(|r| Scene {
                scenario: &sc,
                steering: r.steering,
                seed: r.seed,
                tree: &r.run.tree,
                path: &r.run.path,
                cost: r.run.cost,
            })
            .collect();
        if scenes.is_empty() {
            return Err(format!(
                "--picture-seed {picture_seed} is not among the seeds run"
            ));
        }
        plot::write_scenes_svg(p, &scenes)?;
    }
    if let Some(p) = &args.cost_svg {
        let modes: Vec<CostTraces> = MODES
            .iter()
            .map(|&s| CostTraces {
                steering: s,
                traces: rows
                    .iter()
                    .filter(|r| r.steering == s)
                    .map(|r| r.run.cost_trace.clone())
                    .collect(),
            })
            .collect();
        let title = format!(
            "{}: best cost against iterations, {} seeds",
            sc.name, args.seeds
        );
        plot::write_cost_svg(p, &title, &modes)?;
    }
    Ok(ExitCode::SUCCESS)
}
