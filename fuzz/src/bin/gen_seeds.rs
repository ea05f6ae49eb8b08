//! Writes the seed corpora from the crate's scenario files:
//! `corpus/scenario_json/` (the files), `corpus/planner/` (each scenario in
//! both precisions and steerings, clipped to the planner target's limits;
//! a scenario with a `body` or `keep_out_ellipsoids` plans in the body world,
//! the shapes read here from the file's JSON; and a small docking problem in
//! the constrained world) and
//! `corpus/pose_math/` (start/goal pairs). Run it before fuzzing:
//! `cargo run --manifest-path fuzz/Cargo.toml --bin gen_seeds [OUT_DIR]`
//! (default `fuzz/corpus`). Deterministic; the corpora are not committed.

#[path = "../../../examples/common/scenario.rs"]
mod scenario;

use dqrrt_fuzz::bytes::Writer;
use dqrrt_fuzz::problem::{FuzzConstraints, FuzzProblem, K, MAX_CAPACITY};
use std::fs;
use std::path::{Path, PathBuf};

/// A problem the C API seed solves within its few iterations, so that the
/// path calls succeed from the start.
const EASY: &str = r#"{"name": "easy",
  "bounds": {"min": [0, 0, 0], "max": [20, 20, 20]},
  "start": {"position": [5, 10, 10], "orientation": [1, 0, 0, 0]},
  "goal": {"position": [15, 10, 10], "orientation": [0.9238795, 0, 0, 0.3826834]},
  "goal_tolerance": {"translation": 1.0, "rotation": 0.2},
  "keep_out": [{"center": [10, 10, 10], "radius": 2}],
  "planner": {"max_nodes": 48, "max_iterations": 200, "seed": 3, "max_step": 4,
    "goal_bias": 0.2, "w_t": 1, "w_r": 1, "edge_resolution": 0.25, "rewire_radius": 6}}"#;

/// A docking problem for the planner target's constrained mode: port
/// (0, -5, 0) on axis -y, corridor 20 deg within 30 m, alignment, a camera
/// on the target's centre, a star tracker away from a Sun on +x.
fn docking_seed(f32: bool, decoupled: bool) -> FuzzProblem {
    FuzzProblem {
        f32,
        shrinking: false,
        decoupled,
        capacity: MAX_CAPACITY,
        iterations: 200,
        max_neighbours: K as u32,
        seed: 3,
        bounds: [-20.0, -40.0, -20.0, 20.0, 0.0, 20.0],
        start: [8.0, -38.0, 6.0, 1.0, 0.0, 0.0, 0.0],
        goal: [0.0, -8.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        tolerance: [1.0, 0.2],
        max_step: 6.0,
        goal_bias: 0.1,
        w_t: 1.0,
        w_r: 10.0,
        edge_resolution: 0.5,
        rewire: 15.0,
        zones: vec![[0.0, 0.0, 0.0, 4.0]],
        body_world: false,
        body: vec![],
        ellipsoids: vec![],
        constraints: Some(FuzzConstraints {
            approach: Some([0.0, -5.0, 0.0, 0.0, -1.0, 0.0, 0.35, 30.0, 0.0, 1.0, 0.0]),
            alignment: Some([0.0, 1.0, 0.0, 0.2]),
            keep_in: vec![[0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5]],
            keep_out: vec![[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.5]],
        }),
    }
}

/// The scenarios with a body or keep-out ellipsoids, for the planner seeds
/// when the examples' list does not have them (yet).
const SHAPED: [(&str, &str); 2] = [
    (
        "body-multi-obstacle-3d",
        include_str!("../../../scenarios/body-multi-obstacle-3d.json"),
    ),
    (
        "ellipsoid-keep-out",
        include_str!("../../../scenarios/ellipsoid-keep-out.json"),
    ),
];

fn write(dir: &Path, name: &str, bytes: &[u8]) -> std::io::Result<()> {
    fs::create_dir_all(dir)?;
    fs::write(dir.join(name), bytes)
}

/// The body spheres (`body.spheres`: centre, radius) and keep-out
/// ellipsoids (`keep_out_ellipsoids`: centre, semi-axes, orientation) of a
/// scenario file, read from its JSON here (none when absent).
#[allow(clippy::type_complexity)]
fn shapes(text: &str) -> (Vec<[f64; 4]>, Vec<[f64; 10]>) {
    let v: serde_json::Value = serde_json::from_str(text).unwrap_or_default();
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .map(|a| a.iter().filter_map(serde_json::Value::as_f64).collect())
            .unwrap_or_default()
    };
    let list = |x: &serde_json::Value| x.as_array().cloned().unwrap_or_default();
    let body = list(&v["body"]["spheres"])
        .iter()
        .filter_map(|s| {
            let c = nums(&s["center"]);
            let r = s["radius"].as_f64()?;
            Some([*c.first()?, *c.get(1)?, *c.get(2)?, r])
        })
        .collect();
    let ellipsoids = list(&v["keep_out_ellipsoids"])
        .iter()
        .filter_map(|e| {
            let all = [
                nums(&e["center"]),
                nums(&e["semi_axes"]),
                nums(&e["orientation"]),
            ]
            .concat();
            all.try_into().ok()
        })
        .collect();
    (body, ellipsoids)
}

fn main() -> std::io::Result<()> {
    let out: PathBuf = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus"));
    let mut count = 0;
    let shaped = SHAPED
        .into_iter()
        .filter(|(n, _)| scenario::ALL.iter().all(|(m, _)| m != n));
    for (name, text) in scenario::ALL.into_iter().chain(shaped) {
        write(
            &out.join("scenario_json"),
            &format!("{name}.json"),
            text.as_bytes(),
        )?;
        count += 1;
        let s = scenario::Scenario::parse(text).map_err(std::io::Error::other)?;
        let (body, ellipsoids) = shapes(text);
        let shaped = !body.is_empty() || !ellipsoids.is_empty();
        // a shaped scenario in the body world; a point scenario as it is,
        // and once (f64, screw) in the body world with no body
        let runs = [
            (false, false, shaped),
            (true, false, shaped),
            (false, true, shaped),
            (true, true, shaped),
            (false, false, true),
        ];
        for (f32, decoupled, body_world) in runs.into_iter().take(if shaped { 4 } else { 5 }) {
            let p = FuzzProblem {
                f32,
                shrinking: false,
                decoupled,
                capacity: MAX_CAPACITY,
                iterations: 200,
                max_neighbours: K as u32,
                seed: s.planner.seed,
                bounds: [s.bounds_min, s.bounds_max]
                    .concat()
                    .try_into()
                    .unwrap_or([0.0; 6]),
                start: [&s.start.0[..], &s.start.1[..]]
                    .concat()
                    .try_into()
                    .unwrap_or([0.0; 7]),
                goal: [&s.goal.0[..], &s.goal.1[..]]
                    .concat()
                    .try_into()
                    .unwrap_or([0.0; 7]),
                tolerance: [s.tol_translation, s.tol_rotation],
                max_step: s.planner.max_step,
                goal_bias: s.planner.goal_bias,
                w_t: s.planner.w_t,
                w_r: s.planner.w_r,
                edge_resolution: s.planner.edge_resolution,
                rewire: s.planner.rewire_radius,
                zones: s
                    .keep_out
                    .iter()
                    .map(|(c, r)| [c[0], c[1], c[2], *r])
                    .collect(),
                body_world,
                body: body.clone(),
                ellipsoids: ellipsoids.clone(),
                constraints: None,
            };
            let tag = format!(
                "{name}-{}-{}{}",
                if f32 { "f32" } else { "f64" },
                if decoupled { "decoupled" } else { "screw" },
                if body_world && !shaped {
                    "-bodyworld"
                } else {
                    ""
                }
            );
            write(&out.join("planner"), &tag, &p.encode())?;
            count += 1;
        }
        for (k, s_param) in [0.5f64, 0.0, 1.0].into_iter().enumerate() {
            let mut w = Writer::default();
            w.u8(k as u8 & 1);
            w.floats(&s.start.0);
            w.floats(&s.start.1);
            w.floats(&s.goal.0);
            w.floats(&s.goal.1);
            w.f64(s_param);
            w.floats(
                &[
                    s.start.1,
                    [
                        0.5 * s.start.0[0],
                        0.5 * s.start.0[1],
                        0.5 * s.start.0[2],
                        0.0,
                    ],
                ]
                .concat(),
            );
            write(&out.join("pose_math"), &format!("{name}-{k}"), &w.out)?;
            count += 1;
        }
    }
    // the constrained world: a small docking problem (corridor, alignment,
    // camera keep-in, Sun keep-out) in both precisions and steerings
    for f32 in [false, true] {
        for decoupled in [false, true] {
            let p = docking_seed(f32, decoupled);
            let tag = format!(
                "docking-constraints-{}-{}",
                if f32 { "f32" } else { "f64" },
                if decoupled { "decoupled" } else { "screw" }
            );
            write(&out.join("planner"), &tag, &p.encode())?;
            count += 1;
        }
    }
    // C API: the whole lifecycle per scenario and precision (config from the
    // file, init, zones, start/goal, runs, paths, reset, deinit, a call after)
    for (name, text) in scenario::ALL.into_iter().chain([("easy", EASY)]) {
        let s = scenario::Scenario::parse(text).map_err(std::io::Error::other)?;
        for f32 in [false, true] {
            let mut w = Writer::default();
            w.u8(u8::from(f32));
            w.u8(0); // never-initialised block: zeroed
            let call = |w: &mut Writer, op: u8| {
                w.u8(op);
                w.u8(2); // the live handle, no NULL arguments
            };
            let p = &s.planner;
            let fields: [(u8, &[f64]); 9] = [
                (0, &s.bounds_min),
                (1, &s.bounds_max),
                (2, &[p.max_step]),
                (3, &[p.goal_bias]),
                (4, &[p.w_t]),
                (5, &[p.w_r]),
                (6, &[p.edge_resolution]),
                (7, &[p.rewire_radius]),
                (8, &[p.rewire_radius]),
            ];
            for (field, values) in fields {
                call(&mut w, 0);
                w.u8(field);
                w.floats(values);
            }
            call(&mut w, 2);
            w.u8(3); // the full block
            for z in s.keep_out.iter().take(4) {
                call(&mut w, 3);
                w.u8(1);
                w.floats(&[z.0[0], z.0[1], z.0[2], z.1]);
            }
            call(&mut w, 4);
            w.floats(&s.start.0);
            w.floats(&s.start.1);
            w.floats(&s.goal.0);
            w.floats(&s.goal.1);
            w.floats(&[s.tol_translation, s.tol_rotation]);
            for _ in 0..3 {
                call(&mut w, 5);
                w.u8(63);
            }
            call(&mut w, 7);
            w.u8(79);
            call(&mut w, 8);
            w.u8(79);
            w.f64(p.edge_resolution);
            call(&mut w, 9);
            call(&mut w, 5);
            w.u8(10);
            call(&mut w, 6);
            call(&mut w, 10);
            call(&mut w, 15);
            call(&mut w, 14);
            call(&mut w, 11);
            call(&mut w, 5);
            w.u8(1);
            let tag = format!("{name}-{}", if f32 { "f32" } else { "f64" });
            write(&out.join("capi"), &tag, &w.out)?;
            count += 1;
        }
    }
    println!("gen_seeds: wrote {count} seeds under {}", out.display());
    Ok(())
}
