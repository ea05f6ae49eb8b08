//! Every shipped scenario (except scale-50k, which runs behind the `_slow`
//! feature, in release), both steering modes, several seeds, both
//! precisions: the planner must solve it within the scenario's iteration
//! budget, and the path must pass the independent checker of
//! `common/checker.rs` (edges re-sampled ten times finer, clearance > 0,
//! inside the bounds, start to goal region, reported cost = sum of the metric).
//!
//! The first tests check the checker itself: each kind of violation must be
//! caught, and its screw edges must agree with the crate's ScLERP.

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Path64, Spec, check_path, check_tree, p64};
use dqrrt::{
    BodyWorld, Bounds, Config, ConstrainedWorld, Constraints, GoalTolerance, Grid, Node, Planner,
    Pose, Problem, Quat, Real, ScrewPath, Sphere, Steering, Vec3,
};
use scenario::Scenario;

// ---------------------------------------------------------------------------
// The checker catches what it claims to catch
// ---------------------------------------------------------------------------

fn pose(t: [f64; 3], q: Quat<f64>) -> Pose<f64> {
    Pose {
        translation: Vec3::from_array(t),
        rotation: q,
    }
}

fn at(x: f64, y: f64, z: f64) -> Pose<f64> {
    pose([x, y, z], Quat::IDENTITY)
}

fn about_z(angle: f64) -> Quat<f64> {
    Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), angle)
}

/// An open box [-50, 50]^3 with the given spheres, start at `start`, goal at
/// `goal` (tolerances 1 m, 0.05 rad).
fn spec_for(start: Pose<f64>, goal: Pose<f64>, zones: &[Sphere<f64>], steering: Steering) -> Spec {
    let problem = Problem {
        bounds: Bounds::new(Vec3::new(-50.0, -50.0, -50.0), Vec3::new(50.0, 50.0, 50.0)),
        start,
        goal,
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.05,
        },
        keep_out: zones,
    };
    let config = Config {
        steering,
        ..Config::<f64>::scenario_defaults()
    };
    Spec::new(&problem, &config)
}

fn cost_of(spec: &Spec, path: &[Pose<f64>]) -> f64 {
    path.windows(2)
        .map(|w| checker::metric(spec.w_t, spec.w_r, &p64(&w[0]), &p64(&w[1])))
        .sum()
}

fn expect_err(r: Result<checker::Report, String>, what: &str) {
    match r {
        Ok(rep) => panic!("the checker accepted a path with {what}: {rep:?}"),
        Err(e) => eprintln!("caught ({what}): {e}"),
    }
}

#[test]
fn checker_accepts_a_clear_path_and_recomputes_its_cost() {
    let zones = [Sphere {
        center: Vec3::new(0.0, 10.0, 0.0),
        radius: 3.0,
    }];
    let path = [
        at(0.0, 0.0, 0.0),
        at(10.0, 0.0, 0.0),
        pose([20.0, 0.0, 0.0], about_z(1.0)),
    ];
    for st in [Steering::Screw, Steering::Decoupled] {
        let spec = spec_for(path[0], path[2], &zones, st);
        // 10 m of translation + 10 m + w_r * half angle 0.5
        let want = 20.0 + 10.0 * 0.5;
        let rep = check_path(
            &spec,
            &path,
            Expect {
                cost: Some(want),
                reaches_goal: true,
            },
        )
        .unwrap_or_else(|e| panic!("{st:?}: {e}"));
        assert!((rep.cost - want).abs() < 1e-12, "{rep:?}");
        assert!(rep.max_spacing <= spec.edge_resolution / 10.0 + 1e-15);
        assert!(rep.samples >= 2 * 200, "{rep:?}");
        assert!((rep.min_clearance - 7.0).abs() < 1e-9, "{rep:?}");
    }
}

#[test]
fn checker_rejects_a_straight_edge_through_a_sphere() {
    let zones = [Sphere {
        center: Vec3::new(5.0, 0.3, 0.0),
        radius: 0.5,
    }];
    let path = [at(0.0, 0.0, 0.0), at(10.0, 0.0, 0.0)];
    let spec = spec_for(path[0], path[1], &zones, Steering::Decoupled);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "an edge through a sphere",
    );
}

#[test]
fn checker_rejects_a_sphere_between_the_planners_samples() {
    // a sphere of radius 0.01 between two samples 0.5 m apart: only a finer
    // re-sampling sees it
    let zones = [Sphere {
        center: Vec3::new(0.25, 0.0, 0.0),
        radius: 0.01,
    }];
    let path = [at(0.0, 0.0, 0.0), at(0.5, 0.0, 0.0)];
    let spec = spec_for(path[0], path[1], &zones, Steering::Decoupled);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a tiny sphere mid-edge",
    );
}

/// Checks `path` (no goal test) under a spec with no zones, decoupled
/// steering, and the constraints `set` adds; `Err` when the checker refuses.
fn check_constrained(
    path: &[Pose<f64>],
    set: impl FnOnce(&mut Spec),
) -> Result<checker::Report, String> {
    let mut spec = spec_for(path[0], path[path.len() - 1], &[], Steering::Decoupled);
    set(&mut spec);
    check_path(
        &spec,
        path,
        Expect {
            cost: None,
            reaches_goal: false,
        },
    )
}

/// The rotation by `angle` about the unit `axis`.
fn about(axis: [f64; 3], angle: f64) -> Quat<f64> {
    Quat::from_axis_angle(Vec3::from_array(axis), angle)
}

/// A corridor about +x with its apex (the port) at the origin, 15 deg
/// within 30 m, the docking point at the body origin.
fn corridor(alignment: Option<([f64; 3], f64)>) -> checker::Approach64 {
    checker::Approach64 {
        port: [0.0; 3],
        axis: [1.0, 0.0, 0.0],
        half_angle: 15f64.to_radians(),
        radius: 30.0,
        body_point: [0.0; 3],
        alignment,
    }
}

#[test]
fn checker_rejects_an_edge_that_cuts_the_corridor() {
    // from outside the radius, off axis, to a point on the axis: the line
    // enters the 30 m ball about 26 deg off the axis
    let cut = [at(35.0, 20.0, 0.0), at(10.0, 0.0, 0.0)];
    let set = |s: &mut Spec| s.approach = Some(corridor(None));
    expect_err(check_constrained(&cut, set), "an edge cutting the corridor");
    // the same ends along the axis stay inside: accepted, margin 15 deg
    let along = [at(40.0, 0.0, 0.0), at(10.0, 0.0, 0.0)];
    let rep = check_constrained(&along, set).unwrap_or_else(|e| panic!("{e}"));
    // acos of a dot product rounded near 1 is good to about 1e-8 rad
    assert!(
        (rep.margins.corridor - 15f64.to_radians()).abs() < 1e-7,
        "{rep:?}"
    );
    // beyond the radius the corridor does not hold
    let far = [at(40.0, 20.0, 0.0), at(50.0, -20.0, 0.0)];
    let rep = check_constrained(&far, set).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(rep.margins.corridor, f64::INFINITY, "{rep:?}");
}

#[test]
fn checker_rejects_a_misaligned_pose_inside_the_corridor() {
    // the body x axis must point within 5 deg of -x (into the port): the
    // start, outside the radius, may point anywhere; the edge still turns
    // while inside it
    let set =
        |s: &mut Spec| s.approach = Some(corridor(Some(([1.0, 0.0, 0.0], 5f64.to_radians()))));
    let into = about([0.0, 0.0, 1.0], core::f64::consts::PI);
    let turning = [
        pose([40.0, 0.0, 0.0], Quat::IDENTITY),
        pose([10.0, 0.0, 0.0], into),
    ];
    expect_err(
        check_constrained(&turning, set),
        "a turn inside the corridor",
    );
    let aligned = [pose([40.0, 0.0, 0.0], into), pose([10.0, 0.0, 0.0], into)];
    let rep = check_constrained(&aligned, set).unwrap_or_else(|e| panic!("{e}"));
    assert!(rep.margins.alignment > 5f64.to_radians() - 1e-7, "{rep:?}");
}

#[test]
fn checker_rejects_a_boresight_that_leaves_its_target_mid_edge() {
    // boresight body x on the target (origin) at both ends; in between the
    // rotation turns at a constant rate while the line of sight turns as
    // atan: 0.07 rad apart at a quarter of the edge
    let path = [
        pose(
            [-20.0, -20.0, 0.0],
            about([0.0, 0.0, 1.0], core::f64::consts::FRAC_PI_4),
        ),
        pose(
            [-20.0, 20.0, 0.0],
            about([0.0, 0.0, 1.0], -core::f64::consts::FRAC_PI_4),
        ),
    ];
    let cone = |h: f64| move |s: &mut Spec| s.keep_in = vec![([1.0, 0.0, 0.0], [0.0; 3], h)];
    expect_err(
        check_constrained(&path, cone(0.05)),
        "a keep-in violated mid-edge",
    );
    let rep = check_constrained(&path, cone(0.1)).unwrap_or_else(|e| panic!("{e}"));
    let worst = 0.1 - rep.margins.keep_in;
    assert!(
        worst > 0.05 && worst < 0.1,
        "largest boresight error {worst}"
    );
}

#[test]
fn checker_rejects_a_slew_through_the_sun() {
    // body z turns from +z to +x about y; the Sun halfway, 45 deg from both
    let path = [
        pose([0.0; 3], Quat::IDENTITY),
        pose(
            [0.0; 3],
            about([0.0, 1.0, 0.0], core::f64::consts::FRAC_PI_2),
        ),
    ];
    let sun = |d: [f64; 3]| move |s: &mut Spec| s.keep_out_cones = vec![([0.0, 0.0, 1.0], d, 0.3)];
    let h = core::f64::consts::FRAC_1_SQRT_2;
    expect_err(
        check_constrained(&path, sun([h, 0.0, h])),
        "a slew through the Sun",
    );
    let rep = check_constrained(&path, sun([0.0, 1.0, 0.0])).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        (rep.margins.keep_out - (core::f64::consts::FRAC_PI_2 - 0.3)).abs() < 1e-9,
        "{rep:?}"
    );
}

/// The screw edge from the identity to a rotation by `theta` about the z
/// line through (0, 5, 0): the origin moves on an arc of radius 5.
fn arc_edge(theta: f64) -> [Pose<f64>; 2] {
    let q = about_z(theta);
    let p = Vec3::new(0.0, 5.0, 0.0);
    let t = p - q.rotate(p);
    [at(0.0, 0.0, 0.0), pose(t.to_array(), q)]
}

#[test]
fn checker_follows_the_helix_not_the_chord() {
    let theta = 0.9 * std::f64::consts::PI;
    let path = arc_edge(theta);
    // a sphere on the arc's midpoint, far from the chord
    let p = Vec3::new(0.0, 5.0, 0.0);
    let mid = p - about_z(theta / 2.0).rotate(p);
    let zones = [Sphere {
        center: mid,
        radius: 1.0,
    }];
    let screw = spec_for(path[0], path[1], &zones, Steering::Screw);
    expect_err(
        check_path(&screw, &path, Expect::default()),
        "a helix through a sphere",
    );
    let decoupled = spec_for(path[0], path[1], &zones, Steering::Decoupled);
    let rep = check_path(&decoupled, &path, Expect::default())
        .unwrap_or_else(|e| panic!("the chord is clear: {e}"));
    assert!(rep.min_clearance > 2.0, "{rep:?}");
}

#[test]
fn checker_rejects_paths_outside_the_bounds() {
    // a node outside the box
    let path = [at(0.0, 0.0, 0.0), at(0.0, 0.0, 50.5)];
    let spec = spec_for(path[0], path[1], &[], Steering::Decoupled);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a node outside the bounds",
    );
    // a helix bulging 2.5 m out of the box between in-bounds nodes (the
    // allowance between nodes is edge_resolution / 2 = 0.25 m)
    // the arc runs from x = 0 out to x = 5 and back to x ~ 0.02 (relative)
    let [a, b] = arc_edge(std::f64::consts::PI * 0.999);
    let shift = Vec3::new(47.5, 0.0, 0.0);
    let lift = |p: Pose<f64>| Pose {
        translation: p.translation + shift,
        ..p
    };
    let path = [lift(a), lift(b)];
    let spec = spec_for(path[0], path[1], &[], Steering::Screw);
    let right = path
        .iter()
        .map(|p| p.translation.x)
        .fold(f64::MIN, f64::max);
    assert!(right <= 50.0, "the nodes themselves are inside ({right})");
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a helix bulging out of the bounds",
    );
}

#[test]
fn checker_rejects_leaving_the_plane() {
    let problem = Problem {
        bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 0.0)),
        start: at(5.0, 5.0, 0.0),
        goal: at(20.0, 5.0, 0.0),
        goal_tolerance: GoalTolerance {
            translation: 1.0,
            rotation: 0.05,
        },
        keep_out: &[],
    };
    let spec = Spec::new(&problem, &Config::<f64>::scenario_defaults());
    let ok = [at(5.0, 5.0, 0.0), at(20.0, 5.0, 0.0)];
    check_path(&spec, &ok, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
    let off = [at(5.0, 5.0, 0.0), at(12.0, 5.0, 1e-6), at(20.0, 5.0, 0.0)];
    expect_err(
        check_path(&spec, &off, Expect::default()),
        "a node off the plane",
    );
    // an in-plane start with an out-of-plane rotation: the helix leaves the plane
    let tilted = Pose {
        rotation: Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.5),
        ..at(20.0, 15.0, 0.0)
    };
    let bad = [at(5.0, 5.0, 0.0), tilted];
    let spec = Spec {
        tol_rotation: 1.0,
        goal: p64(&tilted),
        ..spec
    };
    let straight = Spec {
        steering: Steering::Decoupled,
        ..spec.clone()
    };
    check_path(&straight, &bad, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
    expect_err(
        check_path(&spec, &bad, Expect::default()),
        "a screw edge leaving the plane",
    );
}

#[test]
fn checker_rejects_wrong_ends_and_a_wrong_cost() {
    let path = [at(0.0, 0.0, 0.0), at(10.0, 0.0, 0.0)];
    let st = Steering::Decoupled;
    // does not start at the start
    let spec = spec_for(at(0.0, 0.0, 1.0), path[1], &[], st);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a wrong first pose",
    );
    let spec = spec_for(pose([0.0, 0.0, 0.0], about_z(0.01)), path[1], &[], st);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a wrong first rotation",
    );
    // ends 1.01 m from the goal (tolerance 1 m)
    let spec = spec_for(path[0], at(11.01, 0.0, 0.0), &[], st);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "an end outside the goal distance",
    );
    let spec = spec_for(path[0], at(10.99, 0.0, 0.0), &[], st);
    check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
    // ends 0.06 rad (full angle) from the goal rotation (tolerance 0.05 rad)
    let spec = spec_for(path[0], pose([10.0, 0.0, 0.0], about_z(0.06)), &[], st);
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "an end outside the goal angle",
    );
    let spec = spec_for(path[0], pose([10.0, 0.0, 0.0], about_z(-0.049)), &[], st);
    check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
    // the cost
    let spec = spec_for(path[0], path[1], &[], st);
    let c = cost_of(&spec, &path);
    assert_eq!(c, 10.0);
    let e = Expect {
        cost: Some(c * (1.0 + 1e-8)),
        reaches_goal: true,
    };
    expect_err(check_path(&spec, &path, e), "a cost 1e-8 too high");
}

/// A small deterministic generator for the cross-check below.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

#[test]
fn rebuilt_screw_edges_agree_with_the_crates_sclerp() {
    // The checker's helix (Chasles + Rodrigues) and the crate's exp/log
    // ScLERP are two derivations of the same motion.
    let mut g = Lcg(7);
    let mut worst = 0.0f64;
    for i in 0..2000 {
        let mut q = || {
            Quat::new(
                g.range(-1.0, 1.0),
                g.range(-1.0, 1.0),
                g.range(-1.0, 1.0),
                g.range(-1.0, 1.0),
            )
            .try_normalize()
            .unwrap_or(Quat::IDENTITY)
        };
        let (qa, mut qb) = (q(), q());
        if i % 4 == 0 {
            // small relative rotations too, down to below the checker's cut-off
            let ax = Vec3::new(0.3, -0.5, 0.8)
                .try_normalize()
                .unwrap_or(Vec3::ZERO);
            qb = qa * Quat::from_axis_angle(ax, 10f64.powf(-(i % 40) as f64 / 4.0));
        }
        let mut t = || {
            Vec3::new(
                g.range(-50.0, 50.0),
                g.range(-50.0, 50.0),
                g.range(-50.0, 50.0),
            )
        };
        let a = pose(t().to_array(), qa);
        let b = Pose {
            translation: a.translation
                + Vec3::new(g.range(-8.0, 8.0), g.range(-8.0, 8.0), g.range(-8.0, 8.0)),
            rotation: qb,
        };
        let flip = a.rotation.dot(b.rotation) < 0.0;
        let mine = Path64::new(Steering::Screw, &p64(&a), &p64(&b), flip);
        let theirs = ScrewPath::new(a.to_dual_quat(), b.to_dual_quat());
        assert!(
            (mine.length() - theirs.translation_length()).abs() < 1e-9 * (1.0 + mine.length()),
            "arc length {} vs {}",
            mine.length(),
            theirs.translation_length()
        );
        for k in 0..=8 {
            let s = k as f64 / 8.0;
            let x = mine.at(s);
            let y = theirs.at(s).translation();
            let e = checker::dist(x, y.to_array());
            worst = worst.max(e);
            assert!(e < 1e-9, "pair {i} s = {s}: {x:?} vs {y:?}");
        }
    }
    eprintln!("largest difference checker vs crate ScLERP: {worst:e} m");
}

// ---------------------------------------------------------------------------
// The scenarios
// ---------------------------------------------------------------------------

fn load(name: &str) -> Scenario {
    let text = scenario::builtin()
        .collect::<Vec<_>>()
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Plans the scenario and checks the path and the final tree; returns the
/// checker's report.
fn solve_and_check<R: Real>(sc: &Scenario, steering: Steering, seed: u64) -> checker::Report {
    let zones = sc.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<R>(steering, seed);
    let budget = sc.planner.max_iterations;
    let tag = format!(
        "{} {steering:?} seed {seed} {}",
        sc.name,
        core::any::type_name::<R>()
    );
    let out = checker::plan(problem, config, sc.planner.max_nodes, budget)
        .unwrap_or_else(|e| panic!("{tag}: rejected: {e}"));
    assert!(
        out.progress.solved,
        "{tag}: not solved in {budget} iterations"
    );
    let first = out.first_solution_iteration.unwrap_or(u32::MAX);
    assert!(first <= budget, "{tag}: first solution at {first}");
    assert_eq!(out.progress.iterations, budget, "{tag}");
    let cost = out.cost.unwrap_or(R::INFINITY).to_f64();
    assert_eq!(
        cost,
        out.progress.best_cost.to_f64(),
        "{tag}: progress vs best_cost"
    );
    let spec = Spec::new(&problem, &config);
    let rep = check_path(
        &spec,
        &out.path,
        Expect {
            cost: Some(cost),
            reaches_goal: true,
        },
    )
    .unwrap_or_else(|e| panic!("{tag}: path fails the checker: {e}"));
    check_tree(&out.tree, spec.w_t, spec.w_r, spec.cost_rel_tol())
        .unwrap_or_else(|e| panic!("{tag}: tree: {e}"));
    eprintln!(
        "{tag}: first solution {first}, cost {cost:.4}, {} edges, {} samples, min clearance {:.4} m, \
         bounds excess {:.2e} m, plane offset {:.2e} m, cost rel err {:.1e}",
        rep.edges,
        rep.samples,
        rep.min_clearance,
        rep.max_bounds_excess,
        rep.max_planar_offset,
        rep.cost_rel_err
    );
    rep
}

/// Seeds per precision: enough to exercise several trees; the full 10-seed
/// statistics are in docs/planner-results.md.
const SEEDS_F64: [u64; 3] = [1, 2, 3];
const SEEDS_F32: [u64; 2] = [1, 2];

fn scenario_case(name: &str, steering: Steering) {
    let sc = load(name);
    for seed in SEEDS_F64 {
        solve_and_check::<f64>(&sc, steering, seed);
    }
    for seed in SEEDS_F32 {
        solve_and_check::<f32>(&sc, steering, seed);
    }
}

macro_rules! scenario_tests {
    ($($test:ident: $name:expr, $steering:ident;)*) => {
        $(
            #[test]
            fn $test() {
                scenario_case($name, Steering::$steering);
            }
        )*
    };
}

scenario_tests! {
    multi_obstacle_3d_screw: "multi-obstacle-3d", Screw;
    multi_obstacle_3d_decoupled: "multi-obstacle-3d", Decoupled;
    planar_2d_screw: "planar-2d", Screw;
    planar_2d_decoupled: "planar-2d", Decoupled;
    rendezvous_hold_point_screw: "rendezvous-hold-point", Screw;
    rendezvous_hold_point_decoupled: "rendezvous-hold-point", Decoupled;
    narrow_gap_screw: "narrow-gap", Screw;
    narrow_gap_decoupled: "narrow-gap", Decoupled;
    clutter_300_screw: "clutter-300", Screw;
    clutter_300_decoupled: "clutter-300", Decoupled;
}

/// A scenario with a body or ellipsoids, planned in its `BodyWorld` with the
/// grid index, every seed 1-10: each must solve within the file's budget
/// and its path pass the independent checker with the body and ellipsoids.
fn body_scenario_case<R: Real>(name: &str, steering: Steering) {
    let sc = load(name);
    assert!(
        sc.has_body_world(),
        "{name} has neither a body nor ellipsoids"
    );
    let (zones, body, ells) = (
        sc.spheres::<R>(),
        sc.body_spheres::<R>(),
        sc.ellipsoids::<R>(),
    );
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = |keep_out| Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out,
    };
    let cap = sc.planner.max_nodes;
    for seed in 1..=10 {
        let tag = format!(
            "{name} {steering:?} seed {seed} {}",
            core::any::type_name::<R>()
        );
        let config = sc.config::<R>(steering, seed);
        let mut nodes = vec![Node::<R>::EMPTY; cap];
        let mut words =
            vec![0u32; Grid::<R>::required_words(&bounds, config.neighbour_reach(), cap)];
        let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
            .unwrap_or_else(|e| panic!("{tag}: grid: {e}"));
        let mut p = Planner::<R, Grid<'_, R>, 64, BodyWorld<'_, R>>::with_world(
            problem(&[]),
            config,
            &mut nodes,
            grid,
            BodyWorld::new(&body, &zones, &ells),
        )
        .unwrap_or_else(|e| panic!("{tag}: rejected: {e}"));
        let progress = p.run(sc.planner.max_iterations);
        assert!(progress.solved, "{tag}: not solved");
        let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
        let n = p.path(&mut path).unwrap_or_else(|e| panic!("{tag}: {e}"));
        let spec = Spec::new(&problem(&zones), &config).with_body(&body, &ells);
        check_path(
            &spec,
            &path[..n],
            Expect {
                cost: Some(progress.best_cost.to_f64()),
                reaches_goal: true,
            },
        )
        .unwrap_or_else(|e| panic!("{tag}: path fails the checker: {e}"));
        check_tree(p.nodes(), spec.w_t, spec.w_r, spec.cost_rel_tol())
            .unwrap_or_else(|e| panic!("{tag}: tree: {e}"));
    }
}

#[test]
fn body_multi_obstacle_3d_both_steerings_ten_seeds() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        body_scenario_case::<f64>("body-multi-obstacle-3d", steering);
    }
}

#[test]
fn ellipsoid_keep_out_both_steerings_ten_seeds() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        body_scenario_case::<f64>("ellipsoid-keep-out", steering);
    }
}

/// A scenario with rendezvous constraints and a body, planned in a
/// `ConstrainedWorld` around its `BodyWorld` with the grid index, every seed
/// 1-10: at least `min_solved` must solve within the file's budget, and
/// every path found must pass the independent checker with the body, the
/// zones and the four constraints. Returns the number solved.
fn constrained_scenario_case<R: Real>(name: &str, steering: Steering, min_solved: usize) -> usize {
    let sc = load(name);
    assert!(sc.has_constraints() && sc.has_body_world(), "{name}");
    let (zones, body, ells) = (
        sc.spheres::<R>(),
        sc.body_spheres::<R>(),
        sc.ellipsoids::<R>(),
    );
    let (keep_in, keep_out) = (sc.keep_in_of::<R>(), sc.keep_out_cones_of::<R>());
    let constraints = Constraints {
        approach: sc.approach_of::<R>(),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = |keep_out| Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out,
    };
    let cap = sc.planner.max_nodes;
    let mut solved = 0;
    for seed in 1..=10 {
        let tag = format!(
            "{name} {steering:?} seed {seed} {}",
            core::any::type_name::<R>()
        );
        let config = sc.config::<R>(steering, seed);
        let mut nodes = vec![Node::<R>::EMPTY; cap];
        let mut words =
            vec![0u32; Grid::<R>::required_words(&bounds, config.neighbour_reach(), cap)];
        let grid = Grid::from_block(config.neighbour_reach(), cap, &mut words)
            .unwrap_or_else(|e| panic!("{tag}: grid: {e}"));
        let world = ConstrainedWorld::new(BodyWorld::new(&body, &zones, &ells), constraints);
        let mut p =
            Planner::<R, Grid<'_, R>, 64, ConstrainedWorld<'_, R, BodyWorld<'_, R>>>::with_world(
                problem(&[]),
                config,
                &mut nodes,
                grid,
                world,
            )
            .unwrap_or_else(|e| panic!("{tag}: rejected: {e}"));
        let progress = p.run(sc.planner.max_iterations);
        if !progress.solved {
            eprintln!("{tag}: not solved");
            continue;
        }
        solved += 1;
        let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
        let n = p.path(&mut path).unwrap_or_else(|e| panic!("{tag}: {e}"));
        let spec = Spec::new(&problem(&zones), &config)
            .with_body(&body, &ells)
            .with_constraints(&constraints);
        let rep = check_path(
            &spec,
            &path[..n],
            Expect {
                cost: Some(progress.best_cost.to_f64()),
                reaches_goal: true,
            },
        )
        .unwrap_or_else(|e| panic!("{tag}: path fails the checker: {e}"));
        check_tree(p.nodes(), spec.w_t, spec.w_r, spec.cost_rel_tol())
            .unwrap_or_else(|e| panic!("{tag}: tree: {e}"));
        eprintln!(
            "{tag}: first solution {:?}, cost {:.2}, {} edges, margins {:?}",
            p.first_solution_iteration(),
            progress.best_cost.to_f64(),
            rep.edges,
            rep.margins
        );
    }
    assert!(
        solved >= min_solved,
        "{name} {steering:?}: {solved} of 10 seeds solved"
    );
    solved
}

#[test]
fn docking_approach_both_steerings_ten_seeds() {
    for steering in [Steering::Screw, Steering::Decoupled] {
        constrained_scenario_case::<f64>("docking-approach", steering, 9);
        constrained_scenario_case::<f32>("docking-approach", steering, 9);
    }
}

/// The claim of the docking scenario's description, in the checker's own
/// geometry: start and goal satisfy every constraint, and the direct slew
/// (the shortest rotation from the start's attitude to the goal's, at the
/// start's position, where only the attitude cones apply) turns the star
/// tracker through the Sun's keep-out cone, so the planned path cannot be
/// that slew.
#[test]
fn docking_approach_direct_slew_crosses_the_sun() {
    let sc = load("docking-approach");
    let (zones, body, ells) = (
        sc.spheres::<f64>(),
        sc.body_spheres::<f64>(),
        sc.ellipsoids::<f64>(),
    );
    let (keep_in, keep_out) = (sc.keep_in_of::<f64>(), sc.keep_out_cones_of::<f64>());
    let constraints = Constraints {
        approach: sc.approach_of::<f64>(),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<f64>(Steering::Screw, 1);
    let spec = Spec::new(&problem, &config)
        .with_body(&body, &ells)
        .with_constraints(&constraints);
    let (a, b) = (spec.start, spec.goal);
    for (what, p) in [("start", a), ("goal", b)] {
        let m = checker::margins_at(&spec, p.t, p.q);
        for v in [m.corridor, m.alignment, m.keep_in, m.keep_out] {
            assert!(v > 0.0, "{what} violates a constraint: {m:?}");
        }
    }
    let flip = checker::qdot(a.q, b.q) < 0.0;
    let worst = (0..=10_000)
        .map(|k| {
            let q = checker::rotation_at(a.q, b.q, flip, f64::from(k) / 1e4);
            checker::margins_at(&spec, a.t, q).keep_out
        })
        .fold(f64::INFINITY, f64::min);
    // the star tracker passes within a few mrad of the Sun itself
    let sun_half_angle = spec.keep_out_cones[0].2;
    assert!(
        worst < -0.9 * sun_half_angle,
        "the direct slew keeps {worst} rad from the Sun's cone"
    );
    // and the planner's own world agrees at the slew's worst pose
    let world = ConstrainedWorld::new(BodyWorld::new(&body, &zones, &ells), constraints);
    let k_worst = (0..=10_000)
        .min_by(|&i, &j| {
            let m = |k: i32| {
                let q = checker::rotation_at(a.q, b.q, flip, f64::from(k) / 1e4);
                checker::margins_at(&spec, a.t, q).keep_out
            };
            m(i).total_cmp(&m(j))
        })
        .unwrap_or(0);
    let q = checker::rotation_at(a.q, b.q, flip, f64::from(k_worst) / 1e4);
    let pose = Pose {
        translation: start.translation,
        rotation: Quat::new(q[0], q[1], q[2], q[3]),
    };
    assert!(
        !dqrrt::World::is_valid(&world, &pose),
        "the world accepts the slew's worst pose"
    );
}

#[test]
fn every_shipped_scenario_has_a_test() {
    // a new scenario file must get a test case above (or be scale-50k)
    let covered = [
        "multi-obstacle-3d",
        "planar-2d",
        "rendezvous-hold-point",
        "narrow-gap",
        "clutter-300",
        "scale-50k",
        "body-multi-obstacle-3d",
        "ellipsoid-keep-out",
        "docking-approach",
    ];
    for (name, _) in scenario::builtin() {
        assert!(covered.contains(&name), "scenario {name} has no test");
    }
    let files: Vec<String> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".json"))
                .collect()
        })
        .unwrap_or_default();
    for f in &files {
        let name = f.trim_end_matches(".json");
        assert!(covered.contains(&name), "scenarios/{f} has no test");
    }
    assert_eq!(files.len(), covered.len(), "{files:?}");
}

/// A start that does not match the root exactly must be flagged: guards
/// against a checker that compares the path with itself.
#[test]
fn checker_sees_the_planners_start_and_goal() {
    let sc = load("multi-obstacle-3d");
    let zones = sc.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = sc.config::<f64>(Steering::Screw, 1);
    let out = checker::plan(
        problem,
        config,
        sc.planner.max_nodes,
        sc.planner.max_iterations,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let spec = Spec::new(&problem, &config);
    let mut path = out.path.clone();
    check_path(&spec, &path, Expect::default()).unwrap_or_else(|e| panic!("{e}"));
    // drop the goal node: the end is no longer in the goal region
    path.pop();
    expect_err(
        check_path(&spec, &path, Expect::default()),
        "a path short of the goal",
    );
    // drop the start
    let tail = &out.path[1..];
    expect_err(
        check_path(&spec, tail, Expect::default()),
        "a path without the start",
    );
}

/// scale-50k (50 000 nodes, 60 000 iterations): release only.
/// `cargo test --release --features _slow --test planner_scenarios`
#[cfg(feature = "_slow")]
#[test]
fn scale_50k_both_steerings() {
    let sc = load("scale-50k");
    solve_and_check::<f64>(&sc, Steering::Screw, 1);
    solve_and_check::<f64>(&sc, Steering::Decoupled, 1);
    solve_and_check::<f32>(&sc, Steering::Screw, 1);
}
