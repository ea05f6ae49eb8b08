//! Writes the seed corpora from the crate's scenario files:
//! `corpus/scenario_json/` (the files), `corpus/planner/` (each scenario in
//! both precisions and steerings, clipped to the planner target's limits) and
//! `corpus/pose_math/` (start/goal pairs). Run it before fuzzing:
//! `cargo run --manifest-path fuzz/Cargo.toml --bin gen_seeds [OUT_DIR]`
//! (default `fuzz/corpus`). Deterministic; the corpora are not committed.

#[path = "../../../examples/common/scenario.rs"]
mod scenario;

use dqrrt_fuzz::bytes::Writer;
use dqrrt_fuzz::problem::{FuzzProblem, K, MAX_CAPACITY};
use std::fs;
use std::path::{Path, PathBuf};

fn write(dir: &Path, name: &str, bytes: &[u8]) -> std::io::Result<()> {
    fs::create_dir_all(dir)?;
    fs::write(dir.join(name), bytes)
}

fn main() -> std::io::Result<()> {
    let out: PathBuf = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus"));
    let mut count = 0;
    for (name, text) in scenario::ALL {
        write(
            &out.join("scenario_json"),
            &format!("{name}.json"),
            text.as_bytes(),
        )?;
        count += 1;
        let s = scenario::Scenario::parse(text).map_err(std::io::Error::other)?;
        for (f32, decoupled) in [(false, false), (true, false), (false, true), (true, true)] {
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
            };
            let tag = format!(
                "{name}-{}-{}",
                if f32 { "f32" } else { "f64" },
                if decoupled { "decoupled" } else { "screw" }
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
    println!("gen_seeds: wrote {count} seeds under {}", out.display());
    Ok(())
}
