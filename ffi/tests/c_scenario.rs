//! The C example embeds the default scenario as a generated C header
//! (`examples/c/default_scenario.h`), so it needs no JSON reader and no
//! files at run time. This test regenerates that header from
//! `scenarios/multi-obstacle-3d.json` and fails when the committed copy
//! differs; run it with `DQRRT_BLESS=1` to rewrite the file.
//!
//! Numbers are written with Rust's shortest round-trip formatting, which a
//! C compiler reads back to the same `double` bits as serde_json parsed.

#[path = "../../examples/common/scenario.rs"]
mod scenario;

use std::fmt::Write as _;

const HEADER: &str = "../examples/c/default_scenario.h";

/// `{:?}` always writes a `.` or an exponent, so C reads a double.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn v3(a: [f64; 3]) -> String {
    format!("{{{}, {}, {}}}", num(a[0]), num(a[1]), num(a[2]))
}

fn v4(a: [f64; 4]) -> String {
    format!(
        "{{{}, {}, {}, {}}}",
        num(a[0]),
        num(a[1]),
        num(a[2]),
        num(a[3])
    )
}

fn generate() -> String {
    let s = scenario::Scenario::default_scenario();
    let p = &s.planner;
    let mut o = String::new();
    let w = &mut o;
    let _ = writeln!(
        w,
        "/* Generated from scenarios/{}.json by ffi/tests/c_scenario.rs; do not edit.",
        s.name
    );
    let _ = writeln!(
        w,
        " * Regenerate: DQRRT_BLESS=1 cargo test -p dqrrt-ffi --test c_scenario */"
    );
    let _ = writeln!(w, "#ifndef DQRRT_DEFAULT_SCENARIO_H");
    let _ = writeln!(w, "#define DQRRT_DEFAULT_SCENARIO_H");
    let _ = writeln!(w);
    let _ = writeln!(w, "#include \"dqrrt.h\"");
    let _ = writeln!(w);
    let _ = writeln!(w, "#define SCENARIO_NAME \"{}\"", s.name);
    let _ = writeln!(w, "#define SCENARIO_MAX_NODES {}u", p.max_nodes);
    let _ = writeln!(w, "#define SCENARIO_MAX_ITERATIONS {}u", p.max_iterations);
    let _ = writeln!(w, "#define SCENARIO_SEED {}u", p.seed);
    let _ = writeln!(w, "#define SCENARIO_MAX_STEP {}", num(p.max_step));
    let _ = writeln!(w, "#define SCENARIO_GOAL_BIAS {}", num(p.goal_bias));
    let _ = writeln!(w, "#define SCENARIO_W_T {}", num(p.w_t));
    let _ = writeln!(w, "#define SCENARIO_W_R {}", num(p.w_r));
    let _ = writeln!(
        w,
        "#define SCENARIO_EDGE_RESOLUTION {}",
        num(p.edge_resolution)
    );
    let _ = writeln!(w, "#define SCENARIO_REWIRE_RADIUS {}", num(p.rewire_radius));
    let _ = writeln!(w, "#define SCENARIO_KEEP_OUT_COUNT {}u", s.keep_out.len());
    let _ = writeln!(w);
    let _ = writeln!(
        w,
        "static const dqrrt_bounds SCENARIO_BOUNDS = {{{}, {}}};",
        v3(s.bounds_min),
        v3(s.bounds_max)
    );
    let _ = writeln!(
        w,
        "static const dqrrt_pose SCENARIO_START = {{{}, {}}};",
        v3(s.start.0),
        v4(s.start.1)
    );
    let _ = writeln!(
        w,
        "static const dqrrt_pose SCENARIO_GOAL = {{{}, {}}};",
        v3(s.goal.0),
        v4(s.goal.1)
    );
    let _ = writeln!(
        w,
        "static const dqrrt_goal_tolerance SCENARIO_TOLERANCE = {{{}, {}}};",
        num(s.tol_translation),
        num(s.tol_rotation)
    );
    let _ = writeln!(
        w,
        "static const dqrrt_sphere SCENARIO_KEEP_OUT[SCENARIO_KEEP_OUT_COUNT] = {{"
    );
    for (c, r) in &s.keep_out {
        let _ = writeln!(w, "    {{{}, {}}},", v3(*c), num(*r));
    }
    let _ = writeln!(w, "}};");
    let _ = writeln!(w);
    let _ = writeln!(w, "#endif /* DQRRT_DEFAULT_SCENARIO_H */");
    o
}

#[test]
fn committed_c_scenario_header_matches_the_json() {
    let want = generate();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(HEADER);
    if std::env::var_os("DQRRT_BLESS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is stale; regenerate with DQRRT_BLESS=1 cargo test -p dqrrt-ffi --test c_scenario",
        path.display()
    );
}

#[test]
fn shortest_formatting_round_trips() {
    // the property the generator relies on: the printed text parses back
    // to the same bits (Rust's parser and C's strtod both round correctly)
    for x in [
        13.4364_f64,
        0.123_456_7,
        6.7855,
        0.05,
        1e-300,
        123456789.125,
    ] {
        let t = num(x);
        assert!(
            t.contains('.') || t.contains('e'),
            "{t} would be an integer literal in C"
        );
        assert_eq!(t.parse::<f64>().map(f64::to_bits), Ok(x.to_bits()));
    }
}
