//! The scenario reader (`examples/common/scenario.rs`) on the new keys and
//! on bad files: `body` and `keep_out_ellipsoids` are read as written, files
//! without them mean what they meant, every unknown key is an error naming
//! it (at every level), and every bad value of the new keys is an error
//! naming the field. Then the runner: a point-chaser file plans as it did
//! (`Planner::new`, the same bits), and a file with a body plans in a
//! `BodyWorld` whose poses along the path are valid.

#[path = "../examples/common/runner.rs"]
mod runner;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use dqrrt::{BodyWorld, Edge, Linear, Node, Planner, Problem, Steering, World};
use runner::{RunOptions, run_linear};
use scenario::{ALL, Chaser, Scenario, WITH_BODY, WITH_CONSTRAINTS, builtin};
use serde_json::{Value, json};

fn text_of(name: &str) -> &'static str {
    builtin()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| t)
        .unwrap_or_else(|| panic!("no built-in scenario {name}"))
}

fn load(name: &str) -> Scenario {
    Scenario::parse(text_of(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The ellipsoid scenario with every optional key: body, ellipsoids,
/// limits, orbit.
fn full() -> Value {
    let mut v: Value = serde_json::from_str(text_of("ellipsoid-keep-out")).expect("JSON");
    v["limits"] = json!({"v_max": 0.5, "w_max": 0.05, "a_max": 0.01, "alpha_max": 0.002});
    v["orbit"] = json!({"mean_motion": 0.0011});
    v
}

fn parse(v: &Value) -> Result<Scenario, String> {
    Scenario::parse(&serde_json::to_string(v).expect("serialises"))
}

/// `edit` applied to [`full`] must fail with a message containing `want`.
fn rejects(edit: impl FnOnce(&mut Value), want: &str) {
    let mut v = full();
    edit(&mut v);
    match parse(&v) {
        Ok(_) => panic!("accepted, expected an error containing {want:?}"),
        Err(e) => assert!(e.contains(want), "error {e:?} does not contain {want:?}"),
    }
}

#[test]
fn every_shipped_file_parses_and_only_the_new_ones_have_a_body_world() {
    for (name, text) in ALL {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            s.body.is_empty() && s.keep_out_ellipsoids.is_empty(),
            "{name}"
        );
        assert!(!s.has_body_world(), "{name}");
    }
    for (name, text) in WITH_BODY {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(s.has_body_world(), "{name}");
    }
    for (name, text) in WITH_CONSTRAINTS {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(s.has_constraints(), "{name}");
    }
    for (name, text) in ALL.into_iter().chain(WITH_BODY) {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            !s.has_constraints(),
            "{name}: absent keys are no constraint"
        );
    }
    assert_eq!(
        builtin().count(),
        ALL.len() + WITH_BODY.len() + WITH_CONSTRAINTS.len()
    );
}

#[test]
fn the_new_keys_are_read_as_written() {
    let b = load("body-multi-obstacle-3d");
    let p = load("multi-obstacle-3d");
    // the default scene, with a body: same zones, same settings
    assert_eq!(b.keep_out, p.keep_out);
    assert_eq!(b.planner, p.planner);
    assert_eq!((b.start, b.goal), (p.start, p.goal));
    assert_eq!(b.body.len(), 7);
    assert_eq!(b.body[0], ([0.0, 0.0, 0.0], 1.2));
    assert_eq!(b.body[3], ([0.0, 4.2, 0.0], 0.8));
    assert!(b.keep_out_ellipsoids.is_empty());
    // the enclosing sphere reaches the wing tips; the point drops the body
    let e = b.with_chaser(Chaser::EnclosingSphere);
    assert_eq!(e.body, vec![([0.0; 3], 5.0)]);
    assert_eq!(
        b.with_chaser(Chaser::Point),
        Scenario {
            name: b.name.clone(),
            description: b.description.clone(),
            ..p.clone()
        }
    );

    let s = load("ellipsoid-keep-out");
    assert_eq!(s.keep_out_ellipsoids.len(), 3);
    let e0 = s.keep_out_ellipsoids[0];
    assert_eq!(e0.center, [125.0, -250.0, 0.0]);
    assert_eq!(e0.semi_axes, [50.0, 150.0, 50.0]);
    assert_eq!(e0.orientation, [0.9847265, 0.0, 0.0, 0.1741081]);
    let lib = s.ellipsoids::<f64>();
    assert!(lib.iter().all(dqrrt::Ellipsoid::is_valid));
    assert_eq!(s.body_spheres::<f32>().len(), 1);
    // limits and orbit are known (their values are the trajectory code's)
    assert!(parse(&full()).is_ok());
    let mut v = full();
    v["orbit"] = json!({"altitude_km": 420.0});
    assert!(parse(&v).is_ok());
}

/// Every object of the format refuses a key it does not know, naming the
/// key and where it is.
#[test]
fn unknown_keys_are_errors_naming_the_key() {
    type Edit = fn(&mut Value);
    let cases: [(Edit, &str); 14] = [
        (
            |v| v["keep_out_ellipsoid"] = json!([]),
            "unknown key \"keep_out_ellipsoid\" in the scenario (did you mean \"keep_out_ellipsoids\"?)",
        ),
        (
            |v| v["planner"]["rewire_radiuss"] = json!(1.0),
            "unknown key \"rewire_radiuss\" in \"planner\" (did you mean \"rewire_radius\"?)",
        ),
        (
            |v| v["bounds"]["centre"] = json!(0),
            "unknown key \"centre\" in \"bounds\"",
        ),
        (
            |v| v["start"]["velocity"] = json!([0, 0, 0]),
            "unknown key \"velocity\" in \"start\"",
        ),
        (
            |v| v["goal"]["orientaton"] = json!([1, 0, 0, 0]),
            "unknown key \"orientaton\" in \"goal\"",
        ),
        (
            |v| v["goal_tolerance"]["angle"] = json!(0.1),
            "unknown key \"angle\" in \"goal_tolerance\"",
        ),
        (
            |v| v["keep_out"][0]["radious"] = json!(1.0),
            "unknown key \"radious\" in \"keep_out[0]\"",
        ),
        (
            |v| v["body"]["sphere"] = json!([]),
            "unknown key \"sphere\" in \"body\"",
        ),
        (
            |v| v["body"]["spheres"][0]["mass"] = json!(1.0),
            "unknown key \"mass\" in \"body.spheres[0]\"",
        ),
        (
            |v| v["keep_out_ellipsoids"][2]["semi_axis"] = json!([1, 1, 1]),
            "unknown key \"semi_axis\" in \"keep_out_ellipsoids[2]\"",
        ),
        (
            |v| v["limits"]["j_max"] = json!(1.0),
            "unknown key \"j_max\" in \"limits\"",
        ),
        (
            |v| v["orbit"]["period"] = json!(5400),
            "unknown key \"period\" in \"orbit\"",
        ),
        (
            |v| v["Name"] = json!("x"),
            "unknown key \"Name\" in the scenario",
        ),
        (|v| v["planner"] = json!(3), "planner: expected an object"),
    ];
    for (edit, want) in cases {
        rejects(edit, want);
    }
    // on a point-chaser file too: the key that would have held the
    // ellipsoids is not dropped
    let mut v: Value = serde_json::from_str(text_of("multi-obstacle-3d")).expect("JSON");
    v["keep_out_elipsoids"] = json!([]);
    let e = parse(&v).expect_err("misspelt key");
    assert!(
        e.starts_with("unknown key \"keep_out_elipsoids\" in the scenario"),
        "{e}"
    );
}

/// Bad values of the new keys: each an error naming the field.
#[test]
fn bad_bodies_and_ellipsoids_are_errors_naming_the_field() {
    type Edit = fn(&mut Value);
    let cases: [(Edit, &str); 17] = [
        (
            |v| v["body"]["spheres"][0]["radius"] = json!(0.0),
            "body.spheres[0].radius: must be positive",
        ),
        (
            |v| v["body"]["spheres"][0]["radius"] = json!(-2.5),
            "body.spheres[0].radius: must be positive",
        ),
        (
            |v| v["body"]["spheres"][0]["radius"] = json!(-0.0),
            "body.spheres[0].radius: must be positive",
        ),
        (
            |v| v["body"]["spheres"][0]["radius"] = json!("1"),
            "body.spheres[0].radius: expected a number",
        ),
        (
            |v| v["body"]["spheres"][0]["center"] = json!([0, 0]),
            "body.spheres[0].center: expected 3 numbers, got 2",
        ),
        (
            |v| v["body"]["spheres"] = json!([]),
            "body.spheres: expected at least one sphere",
        ),
        (|v| v["body"] = json!({}), "body: missing field `spheres`"),
        (
            |v| v["body"]["spheres"] = json!({}),
            "body.spheres: expected an array",
        ),
        (
            |v| v["keep_out_ellipsoids"][1]["semi_axes"] = json!([40.0, 0.0, 45.0]),
            "keep_out_ellipsoids[1].semi_axes: must be positive",
        ),
        (
            |v| v["keep_out_ellipsoids"][1]["semi_axes"] = json!([40.0, 120.0, -45.0]),
            "keep_out_ellipsoids[1].semi_axes: must be positive",
        ),
        (
            |v| v["keep_out_ellipsoids"][0]["semi_axes"] = json!([1.0, 2.0, 3.0, 4.0]),
            "keep_out_ellipsoids[0].semi_axes: expected 3 numbers, got 4",
        ),
        (
            |v| v["keep_out_ellipsoids"][0]["orientation"] = json!([0, 0, 0, 0]),
            "keep_out_ellipsoids[0].orientation: zero norm",
        ),
        (
            |v| v["keep_out_ellipsoids"][0]["orientation"] = json!([1e-200, 0, 0, 0]),
            "keep_out_ellipsoids[0].orientation: zero norm",
        ),
        (
            |v| v["keep_out_ellipsoids"][0]["orientation"] = json!([1, 0, 0]),
            "keep_out_ellipsoids[0].orientation: expected 4 numbers, got 3",
        ),
        (
            |v| v["keep_out_ellipsoids"][2]["center"] = json!([1, 2, "x"]),
            "keep_out_ellipsoids[2].center: expected a number",
        ),
        (
            |v| v["keep_out_ellipsoids"][0] = json!({"center": [0, 0, 0]}),
            "keep_out_ellipsoids[0]: missing field `semi_axes`",
        ),
        (
            |v| v["keep_out_ellipsoids"] = json!({}),
            "keep_out_ellipsoids: expected an array",
        ),
    ];
    for (edit, want) in cases {
        rejects(edit, want);
    }
    // a non-unit orientation is accepted (the library normalises it)
    let mut v = full();
    v["keep_out_ellipsoids"][0]["orientation"] = json!([2.0, 0.0, 0.0, 0.0]);
    assert!(parse(&v).is_ok());
    // an empty ellipsoid list is no ellipsoid
    let mut v = full();
    v["keep_out_ellipsoids"] = json!([]);
    assert!(parse(&v).is_ok_and(|s| s.keep_out_ellipsoids.is_empty()));
}

/// JSON has no NaN or infinity, and a number beyond the f64 range is not
/// JSON: a non-finite value never reaches the fields.
#[test]
fn non_finite_numbers_are_not_json() {
    let text = text_of("ellipsoid-keep-out");
    for bad in ["1e400", "-1e400", "NaN", "Infinity"] {
        let t = text.replacen("\"radius\": 2.5", &format!("\"radius\": {bad}"), 1);
        assert_ne!(t, text);
        let e = Scenario::parse(&t).expect_err(bad);
        assert!(e.starts_with("not JSON"), "{bad}: {e}");
    }
}

/// The runner plans a point-chaser file through `Planner::new` as before:
/// the body file with `--chaser point` is the default scene, bit for bit,
/// and both equal a planner built here directly.
#[test]
fn the_point_chaser_plans_the_same_bits_as_before() {
    let p = load("multi-obstacle-3d");
    let b = load("body-multi-obstacle-3d").with_chaser(Chaser::Point);
    for steering in [Steering::Screw, Steering::Decoupled] {
        let o = RunOptions {
            steering,
            seed: 2,
            iterations: 1500,
            trace: false,
            keep_tree: false,
        };
        let a = run_linear::<f64>(&p, o).expect("runs");
        let c = run_linear::<f64>(&b, o).expect("runs");
        // directly
        let zones = p.spheres::<f64>();
        let (bounds, start, goal, goal_tolerance) = p.parts::<f64>();
        let problem = Problem {
            bounds,
            start,
            goal,
            goal_tolerance,
            keep_out: &zones,
        };
        let mut nodes = vec![Node::<f64>::EMPTY; p.planner.max_nodes];
        let mut d: Planner<'_, f64, Linear> =
            Planner::new(problem, p.config(steering, 2), &mut nodes, Linear).expect("valid");
        d.run(1500);
        let bits = |x: Option<f64>| x.map(f64::to_bits);
        assert_eq!(bits(a.cost), bits(d.best_cost()), "{steering:?}");
        assert_eq!(bits(a.cost), bits(c.cost), "{steering:?}");
        assert_eq!(a.path, c.path, "{steering:?}");
        assert_eq!(a.nodes, c.nodes);
    }
}

/// A body file plans in a `BodyWorld`: solved, and every pose along the
/// path (finely sampled) valid for the body, while the point's path of the
/// same seed has poses where the body would collide (the body binds).
#[test]
fn a_body_scenario_plans_in_the_body_world() {
    let s = load("body-multi-obstacle-3d");
    let (body, zones, ells) = (
        s.body_spheres::<f64>(),
        s.spheres::<f64>(),
        s.ellipsoids::<f64>(),
    );
    let world = BodyWorld::new(&body, &zones, &ells);
    let sample = |steering: Steering, path: &[dqrrt::Pose<f64>]| {
        let mut out = Vec::new();
        for w in path.windows(2) {
            let e = Edge::new(steering, &w[0], &w[1]);
            for k in 0..=200 {
                out.push(e.at(f64::from(k) / 200.0));
            }
        }
        out
    };
    let mut point_collides = 0;
    for steering in [Steering::Screw, Steering::Decoupled] {
        for seed in 1..=3 {
            let o = RunOptions {
                steering,
                seed,
                iterations: s.planner.max_iterations,
                trace: false,
                keep_tree: false,
            };
            let r = run_linear::<f64>(&s, o).expect("runs");
            assert!(r.solved, "{steering:?} seed {seed}");
            for p in sample(steering, &r.path) {
                assert!(world.is_valid(&p), "{steering:?} seed {seed}: {p:?}");
            }
            let q = run_linear::<f64>(&s.with_chaser(Chaser::Point), o).expect("runs");
            if sample(steering, &q.path).iter().any(|p| !world.is_valid(p)) {
                point_collides += 1;
            }
        }
    }
    assert!(point_collides > 0, "no point path would hit the body");
}

// ---------------------------------------------------------------------------
// Rendezvous constraints: `approach` and `attitude`

fn docking() -> Value {
    serde_json::from_str(text_of("docking-approach")).expect("JSON")
}

/// `edit` applied to [`docking`] must fail with a message containing `want`.
fn docking_rejects(edit: impl FnOnce(&mut Value), want: &str) {
    let mut v = docking();
    edit(&mut v);
    match parse(&v) {
        Ok(_) => panic!("accepted, expected an error containing {want:?}"),
        Err(e) => assert!(e.contains(want), "error {e:?} does not contain {want:?}"),
    }
}

#[test]
fn the_constraint_keys_are_read_as_written() {
    let s = load("docking-approach");
    let a = s.approach.expect("approach");
    assert_eq!(a.port, [0.0, -5.0, 0.0]);
    assert_eq!(a.axis, [0.0, -1.0, 0.0]);
    assert_eq!((a.half_angle, a.radius), (0.2618, 60.0));
    assert_eq!(a.body_point, [1.2, 0.0, 0.0]);
    assert_eq!(a.alignment, Some(([1.0, 0.0, 0.0], 0.0873)));
    assert_eq!(s.keep_in.len(), 1);
    assert_eq!(s.keep_in[0].target, [0.0; 3]);
    assert_eq!(s.keep_in[0].half_angle, 0.3491);
    assert_eq!(s.keep_out_cones.len(), 1);
    assert_eq!(s.keep_out_cones[0].body_axis, [0.0, 0.0, 1.0]);
    // 30 deg written to four digits (the file's number, not pi/6)
    let sun = docking()["attitude"]["keep_out"][0]["half_angle"].as_f64();
    assert_eq!(Some(s.keep_out_cones[0].half_angle), sun);
    // the library types carry the same numbers
    let l = s.approach_of::<f64>().expect("approach");
    assert_eq!(l.alignment.map(|x| x.half_angle), Some(0.0873));
    assert_eq!(s.keep_in_of::<f32>().len(), 1);
    assert_eq!(Some(s.keep_out_cones_of::<f64>()[0].half_angle), sun);
    // alignment is optional; so are both attitude arrays and the blocks
    let mut v = docking();
    let o = v["approach"].as_object_mut().expect("object");
    o.remove("body_axis");
    o.remove("alignment_half_angle");
    v["attitude"] = json!({});
    let t = parse(&v).expect("parses");
    assert_eq!(t.approach.map(|a| a.alignment), Some(None));
    assert!(t.keep_in.is_empty() && t.keep_out_cones.is_empty());
    let mut v = docking();
    let o = v.as_object_mut().expect("object");
    o.remove("approach");
    o.remove("attitude");
    assert!(!parse(&v).expect("parses").has_constraints());
}

#[test]
fn unknown_constraint_keys_are_errors_naming_the_key() {
    docking_rejects(
        |v| v["approach"]["alignment_halfangle"] = json!(0.1),
        "unknown key \"alignment_halfangle\" in \"approach\" (did you mean \"alignment_half_angle\"?)",
    );
    docking_rejects(
        |v| v["attitude"]["keep_ot"] = json!([]),
        "unknown key \"keep_ot\" in \"attitude\" (did you mean \"keep_out\"?)",
    );
    docking_rejects(
        |v| v["attitude"]["keep_in"][0]["boresight"] = json!([1, 0, 0]),
        "unknown key \"boresight\" in \"attitude.keep_in[0]\"",
    );
    docking_rejects(
        |v| v["attitude"]["keep_out"][0]["sun"] = json!([1, 0, 0]),
        "unknown key \"sun\" in \"attitude.keep_out[0]\"",
    );
    // a port on a zone's surface is allowed (a port on the module)
    let mut v = docking();
    v["approach"]["port"] = json!([0.0, -4.5, 0.0]);
    assert!(parse(&v).is_ok());
    docking_rejects(
        |v| v["approch"] = json!({}),
        "unknown key \"approch\" in the scenario (did you mean \"approach\"?)",
    );
}

/// Bad values of the constraint keys: zero axes, angles outside (0, pi),
/// a radius that is not positive, a port inside a keep-out zone, missing or
/// mistyped fields; each an error naming the field.
#[test]
fn bad_constraints_are_errors_naming_the_field() {
    type Edit = Box<dyn FnOnce(&mut Value)>;
    let mut cases: Vec<(Edit, String)> = vec![
        (
            Box::new(|v| v["approach"]["axis"] = json!([0.0, 0.0, 0.0])),
            "approach.axis: zero vector".into(),
        ),
        (
            Box::new(|v| v["approach"]["body_axis"] = json!([0.0, -0.0, 0.0])),
            "approach.body_axis: zero vector".into(),
        ),
        (
            Box::new(|v| v["attitude"]["keep_in"][0]["body_axis"] = json!([0, 0, 0])),
            "attitude.keep_in[0].body_axis: zero vector".into(),
        ),
        (
            Box::new(|v| v["attitude"]["keep_out"][0]["body_axis"] = json!([0, 0, 0])),
            "attitude.keep_out[0].body_axis: zero vector".into(),
        ),
        (
            Box::new(|v| v["attitude"]["keep_out"][0]["direction"] = json!([0, 0, 0])),
            "attitude.keep_out[0].direction: zero vector".into(),
        ),
        (
            Box::new(|v| v["approach"]["radius"] = json!(0.0)),
            "approach.radius: must be positive (got 0)".into(),
        ),
        (
            Box::new(|v| v["approach"]["radius"] = json!(-60.0)),
            "approach.radius: must be positive (got -60)".into(),
        ),
        (
            Box::new(|v| v["approach"]["port"] = json!([0.0, -4.0, 0.0])),
            "approach.port: inside keep_out[0]".into(),
        ),
        (
            Box::new(|v| {
                v["attitude"]["keep_out"] = json!(vec![v["attitude"]["keep_out"][0].clone(); 17])
            }),
            "attitude: more than 16 keep_in or keep_out cones".into(),
        ),
        (
            Box::new(|v| {
                v["keep_out_ellipsoids"] = json!([{"center": [0.0, -5.0, 1.0],
                    "semi_axes": [1.0, 1.0, 2.0], "orientation": [1.0, 0.0, 0.0, 0.0]}])
            }),
            "approach.port: inside keep_out_ellipsoids[0]".into(),
        ),
        (
            Box::new(|v| {
                v["approach"]
                    .as_object_mut()
                    .map(|o| o.remove("alignment_half_angle"));
            }),
            "approach: `body_axis` and `alignment_half_angle` go together".into(),
        ),
        (
            Box::new(|v| {
                v["approach"].as_object_mut().map(|o| o.remove("port"));
            }),
            "approach: missing field `port`".into(),
        ),
        (
            Box::new(|v| v["approach"]["axis"] = json!([0.0, -1.0])),
            "approach.axis: expected 3 numbers, got 2".into(),
        ),
        (
            Box::new(|v| v["attitude"]["keep_in"] = json!({})),
            "attitude.keep_in: expected an array".into(),
        ),
        (
            Box::new(|v| v["attitude"]["keep_in"][0]["target"] = json!("centre")),
            "attitude.keep_in[0].target: expected an array".into(),
        ),
        (
            Box::new(|v| v["approach"] = json!(60.0)),
            "approach: expected an object".into(),
        ),
    ];
    // every angle field, at 0, negative, pi and beyond: outside (0, pi)
    let angles: [fn(&mut Value) -> &mut Value; 4] = [
        |v| &mut v["approach"]["half_angle"],
        |v| &mut v["approach"]["alignment_half_angle"],
        |v| &mut v["attitude"]["keep_in"][0]["half_angle"],
        |v| &mut v["attitude"]["keep_out"][0]["half_angle"],
    ];
    let names = [
        "approach.half_angle",
        "approach.alignment_half_angle",
        "attitude.keep_in[0].half_angle",
        "attitude.keep_out[0].half_angle",
    ];
    for (slot, name) in angles.into_iter().zip(names) {
        for bad in [0.0, -0.0, -0.1, core::f64::consts::PI, 4.0] {
            cases.push((
                Box::new(move |v| *slot(v) = json!(bad)),
                format!("{name}: must be an angle in (0, pi) radians"),
            ));
        }
        cases.push((
            Box::new(move |v| *slot(v) = json!("wide")),
            format!("{name}: expected a number"),
        ));
    }
    for (edit, want) in cases {
        docking_rejects(edit, &want);
    }
}

/// The runner plans a constrained file in its `ConstrainedWorld`: every
/// node of the tree satisfies the constraints (a plan without them would
/// leave the camera's cone at once: the first samples are random
/// attitudes).
#[test]
fn a_constrained_scenario_plans_in_the_constrained_world() {
    let s = load("docking-approach");
    let (body, zones, ells) = (
        s.body_spheres::<f64>(),
        s.spheres::<f64>(),
        s.ellipsoids::<f64>(),
    );
    let (keep_in, keep_out) = (s.keep_in_of::<f64>(), s.keep_out_cones_of::<f64>());
    let world = dqrrt::ConstrainedWorld::new(
        BodyWorld::new(&body, &zones, &ells),
        dqrrt::Constraints {
            approach: s.approach_of::<f64>(),
            keep_in: &keep_in,
            keep_out: &keep_out,
        },
    );
    let o = RunOptions {
        steering: Steering::Screw,
        seed: 3,
        iterations: 300,
        trace: false,
        keep_tree: true,
    };
    let r = run_linear::<f64>(&s, o).expect("runs");
    assert!(r.tree.len() > 10, "{} nodes", r.tree.len());
    for (i, n) in r.tree.iter().enumerate() {
        assert!(world.is_valid(n.pose()), "node {i} violates a constraint");
    }
    // the same tree is not what the body world alone plans
    let plain = run_linear::<f64>(
        &Scenario {
            approach: None,
            keep_in: Vec::new(),
            keep_out_cones: Vec::new(),
            ..s.clone()
        },
        o,
    )
    .expect("runs");
    assert!(
        plain.tree.iter().any(|n| !world.is_valid(n.pose())),
        "without the constraints some node would violate them"
    );
}
