//! The committed header agrees with the library: every status and field
//! constant in `include/dqrrt.h` has the number whose name the library
//! reports, the numbering has no duplicates, every exported function is
//! declared, the hand-kept binding lists of the test harness and the C-API
//! fuzz target name every per-precision function, each float struct has
//! its double twin's fields, and the version functions report the crate
//! manifest's version. (CI also regenerates the
//! header and diffs it.)

use dqrrt_ffi::*;
use std::ffi::CStr;

fn header() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../include/dqrrt.h");
    std::fs::read_to_string(path).expect("include/dqrrt.h exists")
}

/// `(NAME, value)` for every `PREFIX_NAME = value,` line.
fn constants(h: &str, prefix: &str) -> Vec<(String, i64)> {
    h.lines()
        .filter_map(|l| {
            let l = l.trim();
            let rest = l.strip_prefix(prefix)?;
            let (name, value) = rest.split_once(" = ")?;
            Some((name.to_string(), value.trim_end_matches(',').parse().ok()?))
        })
        .collect()
}

fn name(p: *const core::ffi::c_char) -> String {
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .expect("ASCII")
        .to_string()
}

#[test]
fn status_constants_match_the_library() {
    let c = constants(&header(), "DQRRT_STATUS_");
    assert_eq!(c.len(), 26, "{c:?}");
    let mut seen = std::collections::HashSet::new();
    for (n, v) in &c {
        assert!(seen.insert(*v), "status number {v} used twice");
        assert_eq!(&name(dqrrt_status_name(*v as i32)), n);
    }
    assert_eq!(name(dqrrt_status_name(-1)), "UNKNOWN");
    assert_eq!(name(dqrrt_status_name(26)), "UNKNOWN");
    assert_eq!(
        c.iter().find(|(n, _)| n == "OK").map(|x| x.1),
        Some(0),
        "OK is 0"
    );
}

#[test]
fn field_constants_match_the_library() {
    let c = constants(&header(), "DQRRT_CONFIG_FIELD_");
    assert_eq!(c.len(), 28, "{c:?}");
    let mut seen = std::collections::HashSet::new();
    for (n, v) in &c {
        assert!(seen.insert(*v), "field number {v} used twice");
        assert_eq!(&name(dqrrt_config_field_name(*v as i32)), n);
    }
    assert_eq!(name(dqrrt_config_field_name(1000)), "UNKNOWN");
}

#[test]
fn enum_values_in_the_header_are_the_rust_values() {
    let h = header();
    let st = constants(&h, "DQRRT_STATUS_");
    let get = |v: &[(String, i64)], n: &str| v.iter().find(|x| x.0 == n).map(|x| x.1);
    assert_eq!(
        get(&st, "BUFFER_TOO_SMALL"),
        Some(dqrrt_status::BufferTooSmall as i64)
    );
    assert_eq!(
        get(&st, "MEMORY_MOVED"),
        Some(dqrrt_status::MemoryMoved as i64)
    );
    let sv = constants(&h, "DQRRT_STEERING_");
    assert_eq!(get(&sv, "SCREW"), Some(dqrrt_steering::Screw as i64));
    assert_eq!(
        get(&sv, "DECOUPLED"),
        Some(dqrrt_steering::Decoupled as i64)
    );
    let rw = constants(&h, "DQRRT_REWIRE_");
    assert_eq!(get(&rw, "FIXED"), Some(dqrrt_rewire::Fixed as i64));
    assert_eq!(get(&rw, "SHRINKING"), Some(dqrrt_rewire::Shrinking as i64));
    assert!(h.contains(&format!(
        "#define DQRRT_MAX_NEIGHBOURS {DQRRT_MAX_NEIGHBOURS}"
    )));
}

#[test]
fn every_export_is_declared_and_documented() {
    let h = header();
    let mut exports = exports_of("api.rs");
    exports.extend(exports_of("api_f32.rs"));
    exports.extend(exports_of("api_trajectory.rs"));
    exports.extend(exports_of("api_reclaim.rs"));
    exports.extend(exports_of("api_anytime.rs"));
    assert!(exports.len() >= 72, "{exports:?}");
    let lines: Vec<&str> = h.lines().collect();
    for e in exports {
        let at = lines
            .iter()
            .position(|l| {
                l.starts_with(|c: char| c.is_ascii_alphabetic())
                    && (l.contains(&format!(" {e}(")) || l.contains(&format!("*{e}(")))
            })
            .unwrap_or_else(|| panic!("{e} is not declared in the header"));
        assert!(
            at > 0 && lines[at - 1].starts_with("///"),
            "{e} has no doc comment"
        );
    }
}

/// The exported function names of one source file of the library.
fn exports_of(file: &str) -> Vec<String> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join(file);
    std::fs::read_to_string(p)
        .expect("source")
        .lines()
        .filter_map(|l| l.split("extern \"C\" fn ").nth(1))
        .filter_map(|rest| rest.split('(').next())
        .map(str::to_string)
        .collect()
}

/// Per-precision exports the C-API fuzz target does not bind yet: the body
/// and ellipsoid calls of issue 22 and the constraint calls of issue 23, added in this crate while `fuzz/` is
/// extended to bodies and ellipsoids separately. Each entry must still be
/// missing from the target (the test fails once the target binds it), so
/// the list can only shrink; the harness must bind them all.
const NOT_YET_IN_THE_FUZZ_TARGET: &[&str] = &[
    "dqrrt_planner_size_for",
    "dqrrt_planner_size_for_f32",
    "dqrrt_planner_add_body_spheres",
    "dqrrt_planner_add_body_spheres_f32",
    "dqrrt_planner_add_keep_out_ellipsoids",
    "dqrrt_planner_add_keep_out_ellipsoids_f32",
    // the constraint calls of issue 23
    "dqrrt_planner_set_approach",
    "dqrrt_planner_set_approach_f32",
    "dqrrt_planner_clear_approach",
    "dqrrt_planner_clear_approach_f32",
    "dqrrt_planner_add_keep_in_cones",
    "dqrrt_planner_add_keep_in_cones_f32",
    "dqrrt_planner_add_keep_out_cones",
    "dqrrt_planner_add_keep_out_cones_f32",
];

/// The shared test harness (`tests/common`) and the C-API fuzz target bind
/// the per-precision functions by name in lists kept by hand: a function
/// missing from one of them would go untested in that precision there
/// (for the fuzz target, but for [`NOT_YET_IN_THE_FUZZ_TARGET`]).
#[test]
fn every_per_precision_export_is_bound_by_the_harness_and_the_fuzz_target() {
    let f32_names = exports_of("api_f32.rs");
    let per_precision: Vec<String> = exports_of("api.rs")
        .into_iter()
        .filter(|e| f32_names.contains(&format!("{e}_f32")))
        .flat_map(|e| [format!("{e}_f32"), e])
        .collect();
    assert!(per_precision.len() >= 34, "{per_precision:?}");
    for e in NOT_YET_IN_THE_FUZZ_TARGET {
        assert!(per_precision.iter().any(|p| p == e), "{e} is not an export");
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (user, exempt) in [
        ("tests/common/mod.rs", &[][..]),
        ("../fuzz/fuzz_targets/capi.rs", NOT_YET_IN_THE_FUZZ_TARGET),
    ] {
        let text = std::fs::read_to_string(dir.join(user)).expect("binding list");
        let words: std::collections::HashSet<&str> = text
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .collect();
        for e in &per_precision {
            if exempt.contains(&e.as_str()) {
                assert!(
                    !words.contains(e.as_str()),
                    "{user} binds {e} now: drop it from NOT_YET_IN_THE_FUZZ_TARGET"
                );
            } else {
                assert!(words.contains(e.as_str()), "{user} does not bind {e}");
            }
        }
    }
}

/// The trajectory tests bind every trajectory export, in both precisions,
/// through one list kept by hand (`tests/traj/mod.rs`).
#[test]
fn every_trajectory_export_is_bound_by_its_harness() {
    let exports = exports_of("api_trajectory.rs");
    assert_eq!(exports.len(), 24, "{exports:?}");
    for e in exports.iter().filter(|e| !e.ends_with("_f32")) {
        assert!(
            exports.contains(&format!("{e}_f32")),
            "{e} has no float twin"
        );
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(dir.join("tests/traj/mod.rs")).expect("binding list");
    let words: std::collections::HashSet<&str> = text
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .collect();
    for e in &exports {
        assert!(
            words.contains(e.as_str()),
            "tests/traj/mod.rs does not bind {e}"
        );
    }
}

/// The field declarations (`type name[...];`, comments dropped) of
/// `typedef struct NAME { ... } NAME;` in the header.
fn struct_fields(h: &str, name: &str) -> Vec<String> {
    let open = format!("typedef struct {name} {{");
    let close = format!("}} {name};");
    let body = h
        .split_once(&open)
        .and_then(|(_, rest)| rest.split_once(&close))
        .map(|(body, _)| body)
        .unwrap_or_else(|| panic!("struct {name} is not in the header"));
    body.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("//"))
        .map(str::to_string)
        .collect()
}

/// The C structs are written out once per precision (cbindgen does not see
/// macro-made items, see `ffi/src/types.rs`): each float struct must have
/// its double twin's fields, in the same order, with `float` for `double`
/// and the `_f32` twin of every struct-typed field.
#[test]
fn float_structs_have_the_double_structs_fields() {
    let h = header();
    let twins = [
        "dqrrt_bounds",
        "dqrrt_config",
        "dqrrt_sphere",
        "dqrrt_ellipsoid",
        "dqrrt_approach",
        "dqrrt_keep_in",
        "dqrrt_keep_out_cone",
        "dqrrt_pose",
        "dqrrt_goal_tolerance",
        "dqrrt_progress",
        "dqrrt_rate_limits",
        "dqrrt_orbit",
        "dqrrt_edge_timing",
        "dqrrt_sample",
        "dqrrt_edge_effort",
        "dqrrt_effort",
        "dqrrt_two_impulse",
        "dqrrt_cw_state",
    ];
    for name in twins {
        let double = struct_fields(&h, name);
        assert!(!double.is_empty(), "{name} has no fields");
        let expected: Vec<String> = double
            .iter()
            .map(|f| {
                let (ty, field) = f.rsplit_once(' ').expect("`type name;`");
                let ty: Vec<String> = ty
                    .split(' ')
                    .map(|w| match w {
                        "double" => "float".to_string(),
                        w if w.starts_with("dqrrt_") => format!("{w}_f32"),
                        w => w.to_string(),
                    })
                    .collect();
                format!("{} {field}", ty.join(" "))
            })
            .collect();
        assert_eq!(
            struct_fields(&h, &format!("{name}_f32")),
            expected,
            "{name}_f32 differs from {name}"
        );
    }
}

#[test]
fn version_is_the_manifest_version() {
    let parts: Vec<u32> = env!("CARGO_PKG_VERSION")
        .split(['.', '-', '+'])
        .take(3)
        .map(|p| p.parse().expect("numeric"))
        .collect();
    assert_eq!(
        dqrrt_version(),
        parts[0] * 1_000_000 + parts[1] * 1_000 + parts[2]
    );
    assert_eq!(name(dqrrt_version_string()), env!("CARGO_PKG_VERSION"));
    // the C library's version is the planner's: the two manifests agree
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../Cargo.toml");
    let root = std::fs::read_to_string(root).expect("root manifest");
    let planner_version = root
        .lines()
        .find_map(|l| l.strip_prefix("version = \""))
        .and_then(|v| v.strip_suffix('"'))
        .expect("a version line");
    assert_eq!(
        planner_version,
        env!("CARGO_PKG_VERSION"),
        "bump ffi/Cargo.toml with Cargo.toml"
    );
}
