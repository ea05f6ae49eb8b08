use super::*;
use serde_json::Value;

const FILE: &str = include_str!("../../../scenarios/multi-obstacle-3d.json");
const BODY_FILE: &str = include_str!("../../../scenarios/body-multi-obstacle-3d.json");
const DOCKING_FILE: &str = include_str!("../../../scenarios/docking-approach.json");

fn fnv(b: &[u8]) -> u64 {
    let mut h = Fnv1a::new();
    h.bytes(b);
    h.finish()
}

#[test]
fn fnv1a_64_matches_the_published_test_vectors() {
    // from the FNV reference test suite (Landon Curt Noll's fnv_test.c)
    assert_eq!(fnv(b""), 0xcbf29ce484222325);
    assert_eq!(fnv(b"a"), 0xaf63dc4c8601ec8c);
    assert_eq!(fnv(b"foobar"), 0x85944171f73967e8);
}

#[test]
fn scalars_are_hashed_little_endian_whatever_the_host() {
    let mut h = Fnv1a::new();
    h.scalar(1.0f32);
    assert_eq!(h.finish(), fnv(&[0x00, 0x00, 0x80, 0x3f]));
    let mut h = Fnv1a::new();
    h.scalar(-2.0f64);
    assert_eq!(h.finish(), fnv(&[0, 0, 0, 0, 0, 0, 0x00, 0xc0]));
    let mut h = Fnv1a::new();
    h.u32(0x0102_0304);
    assert_eq!(h.finish(), fnv(&[4, 3, 2, 1]));
}

#[test]
fn every_nan_hashes_alike_and_unlike_numbers() {
    let one = |x: f32| {
        let mut h = Fnv1a::new();
        h.scalar(x);
        h.finish()
    };
    // the three NaNs seen on x86_64, ARM and LEON3, and a signalling one
    let nans = [0xffc0_0000u32, 0x7fc0_0000, 0x7fff_ffff, 0x7f80_0001].map(f32::from_bits);
    for n in nans {
        assert!(n.is_nan());
        assert_eq!(one(n), one(nans[1]));
    }
    assert_ne!(one(f32::INFINITY), one(nans[0]));
    assert_ne!(one(0.0), one(-0.0));
    let d = |x: f64| {
        let mut h = Fnv1a::new();
        h.scalar(x);
        h.finish()
    };
    assert_eq!(d(f64::from_bits(0xfff8_0000_0000_0001)), d(f64::NAN));
}

fn nums<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    assert_eq!(a.len(), N);
    core::array::from_fn(|i| a[i].as_f64().unwrap_or(f64::NAN))
}

#[test]
fn constants_equal_the_scenario_file() {
    let v: Value = serde_json::from_str(FILE).unwrap_or(Value::Null);
    assert_eq!(v["name"], "multi-obstacle-3d");
    assert_eq!(nums::<3>(&v["bounds"]["min"]), scenario::BOUNDS_MIN);
    assert_eq!(nums::<3>(&v["bounds"]["max"]), scenario::BOUNDS_MAX);
    assert_eq!(nums::<3>(&v["start"]["position"]), scenario::START_POSITION);
    assert_eq!(
        nums::<4>(&v["start"]["orientation"]),
        scenario::START_ORIENTATION
    );
    assert_eq!(nums::<3>(&v["goal"]["position"]), scenario::GOAL_POSITION);
    assert_eq!(
        nums::<4>(&v["goal"]["orientation"]),
        scenario::GOAL_ORIENTATION
    );
    assert_eq!(
        v["goal_tolerance"]["translation"].as_f64(),
        Some(scenario::GOAL_TOL_TRANSLATION)
    );
    assert_eq!(
        v["goal_tolerance"]["rotation"].as_f64(),
        Some(scenario::GOAL_TOL_ROTATION)
    );
    let zones = v["keep_out"].as_array().map(Vec::as_slice).unwrap_or(&[]);
    assert_eq!(zones.len(), scenario::KEEP_OUT.len());
    for (z, (c, r)) in zones.iter().zip(scenario::KEEP_OUT) {
        assert_eq!(nums::<3>(&z["center"]), c);
        assert_eq!(z["radius"].as_f64(), Some(r));
    }
    let p = &v["planner"];
    use scenario::planner::*;
    assert_eq!(p["max_nodes"].as_u64(), Some(MAX_NODES as u64));
    assert_eq!(
        p["max_iterations"].as_u64(),
        Some(u64::from(MAX_ITERATIONS))
    );
    assert_eq!(p["seed"].as_u64(), Some(SEED));
    for (k, want) in [
        ("max_step", MAX_STEP),
        ("goal_bias", GOAL_BIAS),
        ("w_t", W_T),
        ("w_r", W_R),
        ("edge_resolution", EDGE_RESOLUTION),
        ("rewire_radius", REWIRE_RADIUS),
    ] {
        assert_eq!(p[k].as_f64(), Some(want), "planner.{k}");
    }
}

/// The body scenario's file: the default scene (every number the default
/// scenario's constants hold), the body spheres, no ellipsoids, and its own
/// planner block.
#[test]
fn body_constants_equal_the_body_scenario_file() {
    let v: Value = serde_json::from_str(BODY_FILE).unwrap_or(Value::Null);
    assert_eq!(v["name"], scenario::body::NAME);
    assert_eq!(nums::<3>(&v["bounds"]["min"]), scenario::BOUNDS_MIN);
    assert_eq!(nums::<3>(&v["bounds"]["max"]), scenario::BOUNDS_MAX);
    assert_eq!(nums::<3>(&v["start"]["position"]), scenario::START_POSITION);
    assert_eq!(
        nums::<4>(&v["start"]["orientation"]),
        scenario::START_ORIENTATION
    );
    assert_eq!(nums::<3>(&v["goal"]["position"]), scenario::GOAL_POSITION);
    assert_eq!(
        nums::<4>(&v["goal"]["orientation"]),
        scenario::GOAL_ORIENTATION
    );
    assert_eq!(
        v["goal_tolerance"]["translation"].as_f64(),
        Some(scenario::GOAL_TOL_TRANSLATION)
    );
    assert_eq!(
        v["goal_tolerance"]["rotation"].as_f64(),
        Some(scenario::GOAL_TOL_ROTATION)
    );
    let zones = v["keep_out"].as_array().map(Vec::as_slice).unwrap_or(&[]);
    assert_eq!(zones.len(), scenario::KEEP_OUT.len());
    for (z, (c, r)) in zones.iter().zip(scenario::KEEP_OUT) {
        assert_eq!(nums::<3>(&z["center"]), c);
        assert_eq!(z["radius"].as_f64(), Some(r));
    }
    let ells = v["keep_out_ellipsoids"].as_array().map_or(0, Vec::len);
    assert_eq!(
        ells, 0,
        "the kernel plans the body scenario without ellipsoids"
    );
    let body = v["body"]["spheres"]
        .as_array()
        .map(Vec::as_slice)
        .unwrap_or(&[]);
    assert_eq!(body.len(), scenario::body::SPHERES.len());
    for (s, (c, r)) in body.iter().zip(scenario::body::SPHERES) {
        assert_eq!(nums::<3>(&s["center"]), c);
        assert_eq!(s["radius"].as_f64(), Some(r));
    }
    // nothing else in the file that the constants would miss
    let keys: Vec<&str> = v
        .as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default();
    for k in &keys {
        assert!(
            [
                "name",
                "description",
                "bounds",
                "start",
                "goal",
                "goal_tolerance",
                "keep_out",
                "keep_out_ellipsoids",
                "planner",
                "body"
            ]
            .contains(k),
            "a key the kernel does not know: {k}"
        );
    }
    let p = &v["planner"];
    use scenario::body::planner::*;
    assert_eq!(p["max_nodes"].as_u64(), Some(MAX_NODES as u64));
    assert_eq!(
        p["max_iterations"].as_u64(),
        Some(u64::from(MAX_ITERATIONS))
    );
    assert_eq!(p["seed"].as_u64(), Some(SEED));
    for (k, want) in [
        ("max_step", MAX_STEP),
        ("goal_bias", GOAL_BIAS),
        ("w_t", W_T),
        ("w_r", W_R),
        ("edge_resolution", EDGE_RESOLUTION),
        ("rewire_radius", REWIRE_RADIUS),
    ] {
        assert_eq!(p[k].as_f64(), Some(want), "planner.{k}");
    }
    let known = [
        "max_nodes",
        "max_iterations",
        "seed",
        "max_step",
        "goal_bias",
        "w_t",
        "w_r",
        "edge_resolution",
        "rewire_radius",
    ];
    for k in p.as_object().map(|o| o.keys()).into_iter().flatten() {
        assert!(
            known.contains(&k.as_str()),
            "a planner key the kernel does not know: {k}"
        );
    }
}

/// The keys of a JSON object (none when it is not one).
fn keys(v: &Value) -> Vec<&str> {
    v.as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default()
}

/// The docking scenario's file: every number of the bounds, start, goal,
/// goal region, keep-out spheres, body, approach, keep-in and keep-out
/// cones and planner block equals the kernel's constant, and the file has
/// no key (at any level the kernel reads) that the constants would miss.
#[test]
fn docking_constants_equal_the_docking_scenario_file() {
    use scenario::docking as d;
    let v: Value = serde_json::from_str(DOCKING_FILE).unwrap_or(Value::Null);
    assert_eq!(v["name"], d::NAME);
    assert_eq!(nums::<3>(&v["bounds"]["min"]), d::BOUNDS_MIN);
    assert_eq!(nums::<3>(&v["bounds"]["max"]), d::BOUNDS_MAX);
    assert_eq!(nums::<3>(&v["start"]["position"]), d::START_POSITION);
    assert_eq!(nums::<4>(&v["start"]["orientation"]), d::START_ORIENTATION);
    assert_eq!(nums::<3>(&v["goal"]["position"]), d::GOAL_POSITION);
    assert_eq!(nums::<4>(&v["goal"]["orientation"]), d::GOAL_ORIENTATION);
    assert_eq!(
        v["goal_tolerance"]["translation"].as_f64(),
        Some(d::GOAL_TOL_TRANSLATION)
    );
    assert_eq!(
        v["goal_tolerance"]["rotation"].as_f64(),
        Some(d::GOAL_TOL_ROTATION)
    );
    let zones = v["keep_out"].as_array().map(Vec::as_slice).unwrap_or(&[]);
    assert_eq!(zones.len(), d::KEEP_OUT.len());
    for (z, (c, r)) in zones.iter().zip(d::KEEP_OUT) {
        assert_eq!(nums::<3>(&z["center"]), c);
        assert_eq!(z["radius"].as_f64(), Some(r));
    }
    let body = v["body"]["spheres"]
        .as_array()
        .map(Vec::as_slice)
        .unwrap_or(&[]);
    assert_eq!(body.len(), d::BODY_SPHERES.len());
    for (s, (c, r)) in body.iter().zip(d::BODY_SPHERES) {
        assert_eq!(nums::<3>(&s["center"]), c);
        assert_eq!(s["radius"].as_f64(), Some(r));
    }
    let a = &v["approach"];
    assert_eq!(nums::<3>(&a["port"]), d::approach::PORT);
    assert_eq!(nums::<3>(&a["axis"]), d::approach::AXIS);
    assert_eq!(a["half_angle"].as_f64(), Some(d::approach::HALF_ANGLE));
    assert_eq!(a["radius"].as_f64(), Some(d::approach::RADIUS));
    assert_eq!(nums::<3>(&a["body_point"]), d::approach::BODY_POINT);
    assert_eq!(nums::<3>(&a["body_axis"]), d::approach::BODY_AXIS);
    assert_eq!(
        a["alignment_half_angle"].as_f64(),
        Some(d::approach::ALIGNMENT_HALF_ANGLE)
    );
    let keep_in = v["attitude"]["keep_in"]
        .as_array()
        .map(Vec::as_slice)
        .unwrap_or(&[]);
    assert_eq!(keep_in.len(), d::KEEP_IN.len());
    for (k, (b, t, h)) in keep_in.iter().zip(d::KEEP_IN) {
        assert_eq!(nums::<3>(&k["body_axis"]), b);
        assert_eq!(nums::<3>(&k["target"]), t);
        assert_eq!(k["half_angle"].as_f64(), Some(h));
        assert_eq!(keys(k).len(), 3, "attitude.keep_in: {k}");
    }
    let cones = v["attitude"]["keep_out"]
        .as_array()
        .map(Vec::as_slice)
        .unwrap_or(&[]);
    assert_eq!(cones.len(), d::KEEP_OUT_CONES.len());
    for (k, (b, dir, h)) in cones.iter().zip(d::KEEP_OUT_CONES) {
        assert_eq!(nums::<3>(&k["body_axis"]), b);
        assert_eq!(nums::<3>(&k["direction"]), dir);
        assert_eq!(k["half_angle"].as_f64(), Some(h));
        assert_eq!(keys(k).len(), 3, "attitude.keep_out: {k}");
    }
    // nothing else in the file that the constants would miss
    let known: [(&Value, &[&str]); 4] = [
        (
            &v,
            &[
                "name",
                "description",
                "bounds",
                "start",
                "goal",
                "goal_tolerance",
                "keep_out",
                "planner",
                "body",
                "approach",
                "attitude",
            ],
        ),
        (
            a,
            &[
                "port",
                "axis",
                "half_angle",
                "radius",
                "body_point",
                "body_axis",
                "alignment_half_angle",
            ],
        ),
        (&v["attitude"], &["keep_in", "keep_out"]),
        (&v["body"], &["spheres"]),
    ];
    for (obj, names) in known {
        for k in keys(obj) {
            assert!(names.contains(&k), "a key the kernel does not know: {k}");
        }
    }
    let p = &v["planner"];
    use d::planner::*;
    assert_eq!(p["max_nodes"].as_u64(), Some(MAX_NODES as u64));
    assert_eq!(
        p["max_iterations"].as_u64(),
        Some(u64::from(MAX_ITERATIONS))
    );
    assert_eq!(p["seed"].as_u64(), Some(SEED));
    for (k, want) in [
        ("max_step", MAX_STEP),
        ("goal_bias", GOAL_BIAS),
        ("w_t", W_T),
        ("w_r", W_R),
        ("edge_resolution", EDGE_RESOLUTION),
        ("rewire_radius", REWIRE_RADIUS),
    ] {
        assert_eq!(p[k].as_f64(), Some(want), "planner.{k}");
    }
    assert_eq!(keys(p).len(), 9, "a planner key the kernel does not know");
}

/// The kernel's docking world holds the constants it was built from, and
/// the constraints bite: a pose the file's cones forbid is refused by the
/// world the planner uses, the start and goal are accepted.
#[test]
fn the_docking_world_holds_the_scene_and_its_constraints_bite() {
    fn check<R: Precision>() {
        let scene = DockingScene::<R>::new();
        let world = scene.world();
        let c = world.constraints();
        assert_eq!(c.approach, Some(docking_approach()));
        assert_eq!(c.keep_in.len(), 1);
        assert_eq!(c.keep_out.len(), 1);
        assert!(world.validate_constraints().is_ok());
        let p = docking_problem::<R>();
        assert!(world.is_valid(&p.start), "{} start", R::NAME);
        assert!(world.is_valid(&p.goal), "{} goal", R::NAME);
        // the goal pose with its attitude turned half a turn about z: the docking axis
        // (and the camera) point away from the port and the target
        let mut away = p.goal;
        let h = std::f64::consts::FRAC_1_SQRT_2;
        away.rotation = quat([h, 0.0, 0.0, -h]);
        assert!(!world.is_valid(&away), "{} a pose facing away", R::NAME);
        // inside a target sphere: refused by the inner body world
        let mut inside = p.goal;
        inside.translation = v3([0.0, 0.0, 0.0]);
        assert!(!world.is_valid(&inside), "{} a pose in the core", R::NAME);
    }
    check::<f32>();
    check::<f64>();
}

/// The firmware plans the docking scenario in the arena and grid storage
/// the default and body runs used (and an arena larger than the file's
/// `max_nodes`): the same line as in fresh storage of the file's size.
#[test]
fn the_docking_run_in_reused_storage_gives_the_line_of_fresh_storage() {
    let iterations = 300;
    let fresh = {
        let mut nodes = vec![Node::<f32>::EMPTY; scenario::docking::planner::MAX_NODES];
        let mut grid = Box::new(GridWords::new());
        plan_docking::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let mut nodes = vec![Node::<f32>::EMPTY; scenario::planner::MAX_NODES];
    let mut grid = Box::new(GridWords::new());
    let d = plan::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
        .unwrap_or_else(|e| panic!("{e}"));
    let b = plan_body::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(b.nodes > 100, "the body run left little behind: {b}");
    let reused = plan_docking::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(reused, fresh);
    assert_eq!(reused.to_string(), fresh.to_string());
    let s = fresh.to_string();
    assert!(
        s.starts_with("dqrrt-hash-docking f32 seed=1 iterations=300 "),
        "{s}"
    );
    assert_ne!(fresh.tree_hash, d.tree_hash);
    assert_ne!(fresh.tree_hash, b.tree_hash);
}

/// The firmware plans the body scenario in the arena and grid storage the
/// default run used: the same line as in fresh storage.
#[test]
fn the_body_run_in_reused_storage_gives_the_line_of_fresh_storage() {
    let iterations = 400;
    let fresh = {
        let mut nodes = vec![Node::<f32>::EMPTY; scenario::planner::MAX_NODES];
        let mut grid = Box::new(GridWords::new());
        plan_body::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let mut nodes = vec![Node::<f32>::EMPTY; scenario::planner::MAX_NODES];
    let mut grid = Box::new(GridWords::new());
    let d = plan::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(d.nodes > 100, "the default run left little behind: {d}");
    let reused = plan_body::<f32, _>(&mut nodes, &mut grid, 1, iterations, &mut NoProbe)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(reused, fresh);
    assert_eq!(reused.to_string(), fresh.to_string());
    let s = fresh.to_string();
    assert!(
        s.starts_with("dqrrt-hash-body f32 seed=1 iterations=400 "),
        "{s}"
    );
    // the body is not the point: another tree
    assert_ne!(fresh.tree_hash, d.tree_hash);
}

/// The buffer-free walk in `outcome` hashes what `Planner::path` writes.
#[test]
fn walked_path_hash_equals_the_hash_of_planner_path() {
    let mut nodes = vec![Node::<f64>::EMPTY; 2048];
    let zones = keep_out::<f64>();
    let mut grid = Box::new(GridWords::new());
    let mut p = build(&mut nodes, &mut grid, &zones, 1).unwrap_or_else(|e| panic!("{e}"));
    // run until solved (bounded), so the path is not trivial
    let mut n = 0;
    while !p.progress().solved && n < 2000 {
        p.run(50);
        n += 50;
    }
    assert!(p.progress().solved, "not solved in {n} iterations");
    let o = outcome(&p, 1);
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let k = p.path(&mut path).unwrap_or(0);
    assert!(k >= 2);
    assert_eq!(o.path_poses as usize, k);
    assert_eq!(o.path_hash, hash_poses(&path[..k]));
    assert_eq!(path[0], p.nodes()[0].pose().clone());
    // and a different list hashes differently
    path.swap(0, 1);
    assert_ne!(o.path_hash, hash_poses(&path[..k]));
}

#[test]
fn the_same_seed_gives_the_same_line_and_another_seed_another() {
    let run = |seed| {
        let mut nodes = vec![Node::<f32>::EMPTY; 512];
        let mut grid = Box::new(GridWords::new());
        plan::<f32, _>(&mut nodes, &mut grid, seed, 300, &mut NoProbe)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let (a, b, c) = (run(1), run(1), run(2));
    assert_eq!(a.to_string(), b.to_string());
    assert_ne!(a.tree_hash, c.tree_hash);
    assert!(
        a.to_string()
            .starts_with("dqrrt-hash f32 seed=1 iterations=300 ")
    );
}

#[test]
fn unsolved_cost_prints_as_inf_with_its_bits() {
    let mut nodes = vec![Node::<f32>::EMPTY; 4];
    let mut grid = Box::new(GridWords::new());
    let o =
        plan::<f32, _>(&mut nodes, &mut grid, 1, 1, &mut NoProbe).unwrap_or_else(|e| panic!("{e}"));
    assert!(!o.solved);
    assert_eq!(o.path_poses, 0);
    let s = o.to_string();
    assert!(s.contains(" cost=inf cost_bits=7f800000 "), "{s}");
}

#[test]
fn sqrt_check_counts_every_input_and_notices_a_difference() {
    let (n, d) = sqrt_agreement_f32(1000);
    assert_eq!((n, d), (1015, 0));
    let (n, d) = sqrt_agreement_f64(1000);
    assert_eq!((n, d), (1012, 0));
    // the comparison itself can fail
    assert!(!agree(1.0f32, f32::from_bits(0x3f80_0001)));
    assert!(agree(f32::NAN, -f32::NAN));
}

/// The budget cases: every pose is valid for every part of the body (no
/// check stops early, so the test counts are exact), in both precisions.
#[test]
fn budget_poses_are_valid_for_every_case_so_the_counts_are_exact() {
    fn all<R: Precision>() {
        let mut far = [Pose::<R>::IDENTITY; budget::POSES];
        let mut near = [Pose::<R>::IDENTITY; budget::POSES];
        assert_eq!(budget::poses(&mut far, false), budget::POSES);
        assert_eq!(budget::poses(&mut near, true), budget::POSES);
        for case in budget::Case::ALL {
            assert_eq!(budget::Case::by_name(case.name()), Some(case));
            let p = if case == (budget::Case::Ellipsoids { near: true }) {
                &near
            } else {
                &far
            };
            let r = budget::run(case, p, &mut NoProbe);
            assert_eq!(r.valid, r.checks, "{} {}", R::NAME, case.name());
            let per = match case {
                budget::Case::Point { zones } => zones,
                budget::Case::Body { spheres, zones } => spheres.max(1) * zones,
                budget::Case::Ellipsoids { near } => 7 * if near { 1 } else { 4 },
                budget::Case::Interpolate | budget::Case::EllipsoidTight => 1,
            };
            assert_eq!(r.tests, r.checks * per as u32, "{}", case.name());
            let want = budget::POSES as u32
                * budget::PASSES
                * if case == budget::Case::Interpolate {
                    budget::SAMPLES_PER_EDGE
                } else {
                    1
                };
            assert_eq!(r.checks, want, "{}", case.name());
        }
    }
    all::<f32>();
    all::<f64>();
}
