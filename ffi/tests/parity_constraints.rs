//! The C API plans what the Rust API plans under rendezvous constraints
//! (issue 23): `scenarios/docking-approach.json` (its zones, body, docking
//! corridor with alignment, keep-in and keep-out cone, read from the file)
//! through `dqrrt_planner_set_approach`, `dqrrt_planner_add_keep_in_cones`
//! and `dqrrt_planner_add_keep_out_cones` (the grid index) and through
//! `Planner::with_world` with a `ConstrainedWorld` around a `BodyWorld`
//! (the linear index): the same path bits, in both precisions and steering
//! modes. The constraints are set before and after the start and goal (a
//! rebuild), and an approach set then cleared plans the unconstrained
//! body's bits. Bad constraint inputs through C get `INVALID_CONFIG` with
//! the named field and change nothing: the planner's next plan is the bits
//! of a planner that never saw them.

mod common;
#[path = "../../examples/common/scenario.rs"]
mod scenario;

use common::*;
use dqrrt::{
    BodyWorld, ConstrainedWorld, Constraints, Linear, Node, Planner, Pose, Problem, Real, Steering,
};
use dqrrt_ffi::*;
use scenario::Scenario;
use std::ptr::null_mut;

fn docking() -> Scenario {
    let sc = Scenario::parse(include_str!("../../scenarios/docking-approach.json"))
        .expect("docking-approach parses");
    assert!(sc.approach.is_some() && !sc.keep_in.is_empty() && !sc.keep_out_cones.is_empty());
    assert!(!sc.body.is_empty(), "the docking chaser has a body");
    sc
}

/// The scenario's approach as a C struct (double; `ConsApi` rounds).
fn c_approach(sc: &Scenario) -> dqrrt_approach {
    let a = sc.approach.expect("an approach");
    let (body_axis, alignment_half_angle) = a.alignment.unwrap_or(([0.0; 3], 0.0));
    assert!(
        alignment_half_angle > 0.0,
        "the docking approach has an alignment cone"
    );
    dqrrt_approach {
        port: a.port,
        axis: a.axis,
        half_angle: a.half_angle,
        radius: a.radius,
        body_point: a.body_point,
        body_axis,
        alignment_half_angle,
    }
}

fn c_keep_in(sc: &Scenario) -> Vec<dqrrt_keep_in> {
    sc.keep_in
        .iter()
        .map(|k| dqrrt_keep_in {
            body_axis: k.body_axis,
            target: k.target,
            half_angle: k.half_angle,
        })
        .collect()
}

fn c_keep_out(sc: &Scenario) -> Vec<dqrrt_keep_out_cone> {
    sc.keep_out_cones
        .iter()
        .map(|k| dqrrt_keep_out_cone {
            body_axis: k.body_axis,
            direction: k.direction,
            half_angle: k.half_angle,
        })
        .collect()
}

fn c_config(sc: &Scenario, steering: Steering) -> dqrrt_config {
    let mut c = dqrrt_config::default();
    assert_eq!(unsafe { dqrrt_config_default(&mut c) }, dqrrt_status::Ok);
    let p = &sc.planner;
    c.bounds = dqrrt_bounds {
        min: sc.bounds_min,
        max: sc.bounds_max,
    };
    c.max_step = p.max_step;
    c.goal_bias = p.goal_bias;
    c.w_t = p.w_t;
    c.w_r = p.w_r;
    c.edge_resolution = p.edge_resolution;
    c.rewire = dqrrt_rewire::Fixed as u32;
    c.rewire_radius = p.rewire_radius;
    c.max_neighbours = 64;
    c.max_nodes = p.max_nodes as u32;
    c.max_keep_out = sc.keep_out.len() as u32;
    c.max_body_spheres = sc.body.len() as u32;
    c.max_ellipsoids = 0;
    c.seed = p.seed;
    c.steering = match steering {
        Steering::Screw => dqrrt_steering::Screw as u32,
        Steering::Decoupled => dqrrt_steering::Decoupled as u32,
    };
    c
}

fn bits<R: Real>(p: &Pose<R>) -> [u64; 7] {
    let (t, q) = (p.translation, p.rotation);
    [t.x, t.y, t.z, q.w, q.x, q.y, q.z].map(Real::to_bits_u64)
}

#[derive(Debug, PartialEq)]
struct Run {
    solved: bool,
    path: Vec<[u64; 7]>,
    cost_bits: u64,
    nodes: u32,
}

/// Through the Rust API: the body world under the scenario's constraints
/// (`constrained` false: none).
fn rust_run<R: Real>(sc: &Scenario, steering: Steering, constrained: bool) -> Run {
    let zones = sc.spheres::<R>();
    let body = sc.body_spheres::<R>();
    let (keep_in, keep_out) = (sc.keep_in_of::<R>(), sc.keep_out_cones_of::<R>());
    let cons = if constrained {
        Constraints {
            approach: sc.approach_of::<R>(),
            keep_in: &keep_in,
            keep_out: &keep_out,
        }
    } else {
        Constraints::default()
    };
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    let world = ConstrainedWorld::new(BodyWorld::new(&body, &zones, &[]), cons);
    let mut p: Planner<'_, R, Linear, 64, _> = Planner::with_world(
        problem,
        sc.config::<R>(steering, sc.planner.seed),
        &mut nodes,
        Linear,
        world,
    )
    .expect("the Rust API accepts the docking scene");
    let pr = p.run(sc.planner.max_iterations);
    let mut path = vec![Pose::<R>::IDENTITY; p.path_len().unwrap_or(0)];
    if pr.solved {
        p.path(&mut path).expect("path");
    }
    Run {
        solved: pr.solved,
        path: path.iter().map(bits).collect(),
        cost_bits: pr.best_cost.to_bits_u64(),
        nodes: pr.nodes,
    }
}

/// When the C planner gets its constraints.
#[derive(Clone, Copy, Debug)]
enum When {
    /// Before the start and goal (CONFIGURED).
    Before,
    /// After them (READY: each call rebuilds).
    After,
    /// None at all.
    Never,
    /// An approach set in READY, then cleared: no constraint.
    SetThenCleared,
}

/// A C planner of the scene in `block`, its constraints given `when`,
/// not yet run.
fn c_planner<A: ConsApi>(
    sc: &Scenario,
    steering: Steering,
    when: When,
    block: &mut Block,
) -> *mut A::Planner {
    let cfg = A::config(&c_config(sc, steering));
    let mut p: *mut A::Planner = null_mut();
    let sphere = |(center, radius): &([f64; 3], f64)| {
        A::sphere(&dqrrt_sphere {
            center: *center,
            radius: *radius,
        })
    };
    let zones: Vec<A::Sphere> = sc.keep_out.iter().map(sphere).collect();
    let body: Vec<A::Sphere> = sc.body.iter().map(sphere).collect();
    let approach = A::approach(&c_approach(sc));
    let keep_in: Vec<A::KeepIn> = c_keep_in(sc).iter().map(A::keep_in).collect();
    let keep_out: Vec<A::KeepOutCone> = c_keep_out(sc).iter().map(A::keep_out_cone).collect();
    let tol = A::tol(&dqrrt_goal_tolerance {
        translation: sc.tol_translation,
        rotation: sc.tol_rotation,
    });
    let (s, g) = (
        A::pose(&pose(sc.start.0, sc.start.1)),
        A::pose(&pose(sc.goal.0, sc.goal.1)),
    );
    let constrain = |p: *mut A::Planner| unsafe {
        assert_eq!(A::set_approach(p, &approach), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_in_cones(p, keep_in.as_ptr(), keep_in.len()),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_keep_out_cones(p, keep_out.as_ptr(), keep_out.len()),
            dqrrt_status::Ok
        );
    };
    unsafe {
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_body_spheres(p, body.as_ptr(), body.len()),
            dqrrt_status::Ok
        );
        if let When::Before = when {
            constrain(p);
        }
        assert_eq!(A::set_start_goal(p, &s, &g, &tol), dqrrt_status::Ok);
        match when {
            When::After => constrain(p),
            When::SetThenCleared => {
                assert_eq!(A::set_approach(p, &approach), dqrrt_status::Ok);
                assert_eq!(A::clear_approach(p), dqrrt_status::Ok);
            }
            When::Before | When::Never => {}
        }
    }
    p
}

/// Runs a C planner for the scenario's iterations.
fn c_finish<A: ConsApi>(sc: &Scenario, p: *mut A::Planner) -> Run {
    assert_eq!(
        unsafe { A::run(p, sc.planner.max_iterations, null_mut()) },
        dqrrt_status::Ok
    );
    let (_, nodes, cost, solved, _, _) = A::parts(&progress::<A>(p));
    let path = if solved { path::<A>(p) } else { Vec::new() };
    let cost_bits = if std::mem::size_of::<A::R>() == 4 {
        u64::from((cost as f32).to_bits())
    } else {
        cost.to_bits()
    };
    Run {
        solved,
        path: path.iter().map(A::pose_bits).collect(),
        cost_bits,
        nodes,
    }
}

fn block_for<A: ConsApi>(sc: &Scenario) -> Block {
    let need = unsafe { A::size_for(&A::config(&c_config(sc, Steering::Screw))) };
    assert!(need > 0);
    Block::new(need, 0xA5)
}

fn c_run<A: ConsApi>(sc: &Scenario, steering: Steering, when: When) -> Run {
    let mut block = block_for::<A>(sc);
    let p = c_planner::<A>(sc, steering, when, &mut block);
    c_finish::<A>(sc, p)
}

fn docking_parity<A: ConsApi>()
where
    A::R: Real,
{
    let sc = docking();
    for steering in [Steering::Screw, Steering::Decoupled] {
        let rust = rust_run::<A::R>(&sc, steering, true);
        assert!(
            rust.solved,
            "{} {steering:?}: the Rust API solves the docking scene",
            A::NAME
        );
        for when in [When::Before, When::After] {
            assert_eq!(
                c_run::<A>(&sc, steering, when),
                rust,
                "{} {steering:?} {when:?}",
                A::NAME
            );
        }
        // without constraints: the body world's own bits, and not the
        // constrained plan (the constraints did reach the planner)
        let free = rust_run::<A::R>(&sc, steering, false);
        assert_ne!(free, rust, "{} {steering:?}", A::NAME);
        for when in [When::Never, When::SetThenCleared] {
            assert_eq!(
                c_run::<A>(&sc, steering, when),
                free,
                "{} {steering:?} {when:?}",
                A::NAME
            );
        }
    }
}

#[test]
fn docking_through_c_is_the_rust_plan_f64() {
    docking_parity::<F64>();
}

#[test]
fn docking_through_c_is_the_rust_plan_f32() {
    docking_parity::<F32>();
}

/// The last-error field of a planner.
fn field<A: Api>(p: *const A::Planner) -> dqrrt_config_field {
    let mut f = dqrrt_config_field::Other;
    assert_eq!(unsafe { A::last_error_field(p, &mut f) }, dqrrt_status::Ok);
    f
}

/// Every bad constraint input, in READY with the scenario's constraints
/// already given: `INVALID_CONFIG` and the named field, and afterwards the
/// planner plans exactly what one that never saw the bad input plans.
fn bad_inputs<A: ConsApi>()
where
    A::R: Real,
{
    use dqrrt_config_field as F;
    let sc = docking();
    let good = c_approach(&sc);
    let (gin, gout) = (c_keep_in(&sc)[0], c_keep_out(&sc)[0]);
    let pi = std::f64::consts::PI;
    let mut approaches: Vec<(&str, dqrrt_approach, F)> = Vec::new();
    let mut a = good;
    a.axis = [0.0; 3];
    approaches.push(("zero axis", a, F::ApproachInvalid));
    for h in [-0.1, pi, 4.0, f64::NAN] {
        let mut a = good;
        a.half_angle = h;
        approaches.push(("half-angle outside (0, pi)", a, F::ApproachInvalid));
    }
    let mut a = good;
    a.half_angle = 0.0;
    approaches.push(("zero half-angle", a, F::ApproachInvalid));
    let mut a = good;
    a.radius = 0.0;
    approaches.push(("zero radius", a, F::ApproachInvalid));
    let mut a = good;
    a.port[1] = f64::INFINITY;
    approaches.push(("infinite port", a, F::ApproachInvalid));
    let mut a = good;
    a.body_axis = [0.0; 3];
    approaches.push(("zero alignment axis", a, F::AlignmentInvalid));
    for h in [-0.1, pi, f64::NAN] {
        let mut a = good;
        a.alignment_half_angle = h;
        approaches.push((
            "alignment half-angle outside (0, pi)",
            a,
            F::AlignmentInvalid,
        ));
    }
    let mut ins: Vec<(&str, Vec<dqrrt_keep_in>, F)> = Vec::new();
    let mut k = gin;
    k.body_axis = [0.0; 3];
    ins.push(("zero axis", vec![gin, k], F::KeepInInvalid));
    for h in [0.0, -1.0, pi, f64::NAN] {
        let mut k = gin;
        k.half_angle = h;
        ins.push(("half-angle outside (0, pi)", vec![k], F::KeepInInvalid));
    }
    let mut k = gin;
    k.target[0] = f64::NAN;
    ins.push(("NaN target", vec![k], F::KeepInInvalid));
    // a cone the start breaks: body +z is about 83 degrees off the target
    // direction at the start
    let start_breaks = dqrrt_keep_in {
        body_axis: [0.0, 0.0, 1.0],
        target: [0.0, 0.0, 0.0],
        half_angle: 0.3,
    };
    ins.push(("start outside it", vec![start_breaks], F::Start));
    // the scenario's one cone is stored: 16 more is one too many
    ins.push(("too many", vec![gin; 16], F::KeepInInvalid));
    let mut outs: Vec<(&str, Vec<dqrrt_keep_out_cone>, F)> = Vec::new();
    let mut k = gout;
    k.body_axis = [0.0; 3];
    outs.push(("zero axis", vec![k], F::KeepOutConeInvalid));
    let mut k = gout;
    k.direction = [0.0, f64::INFINITY, 0.0];
    outs.push(("infinite direction", vec![gout, k], F::KeepOutConeInvalid));
    for h in [0.0, pi, 7.0] {
        let mut k = gout;
        k.half_angle = h;
        outs.push(("half-angle outside (0, pi)", vec![k], F::KeepOutConeInvalid));
    }
    outs.push(("too many", vec![gout; 16], F::KeepOutConeInvalid));
    // a constraint the goal breaks and the start keeps: body +y is world
    // -x at the goal attitude (90 degrees about z), about 150 degrees from
    // it at the start's
    let goal_breaks = dqrrt_keep_out_cone {
        body_axis: [0.0, 1.0, 0.0],
        direction: [-1.0, 0.0, 0.0],
        half_angle: 0.3,
    };
    outs.push(("goal inside it", vec![goal_breaks], F::Goal));

    for steering in [Steering::Screw] {
        let want = rust_run::<A::R>(&sc, steering, true);
        let mut block = block_for::<A>(&sc);
        let p = c_planner::<A>(&sc, steering, When::After, &mut block);
        // a few iterations, so that a rebuild would show (the tree restarts)
        assert_eq!(unsafe { A::run(p, 7, null_mut()) }, dqrrt_status::Ok);
        let before = progress::<A>(p);
        let mut n = 0;
        for (what, a, f) in &approaches {
            let c = A::approach(a);
            assert_eq!(
                unsafe { A::set_approach(p, &c) },
                dqrrt_status::InvalidConfig,
                "{} approach: {what}",
                A::NAME
            );
            assert_eq!(field::<A>(p), *f, "{} approach: {what}", A::NAME);
            n += 1;
        }
        for (what, ks, f) in &ins {
            let c: Vec<A::KeepIn> = ks.iter().map(A::keep_in).collect();
            assert_eq!(
                unsafe { A::add_keep_in_cones(p, c.as_ptr(), c.len()) },
                dqrrt_status::InvalidConfig,
                "{} keep-in: {what}",
                A::NAME
            );
            assert_eq!(field::<A>(p), *f, "{} keep-in: {what}", A::NAME);
            n += 1;
        }
        for (what, ks, f) in &outs {
            let c: Vec<A::KeepOutCone> = ks.iter().map(A::keep_out_cone).collect();
            assert_eq!(
                unsafe { A::add_keep_out_cones(p, c.as_ptr(), c.len()) },
                dqrrt_status::InvalidConfig,
                "{} keep-out cone: {what}",
                A::NAME
            );
            assert_eq!(field::<A>(p), *f, "{} keep-out cone: {what}", A::NAME);
            n += 1;
        }
        assert!(n >= 20);
        // nothing changed: the tree was not rebuilt, and the rest of the run
        // is the plan of a planner that never saw the bad inputs
        assert_eq!(progress::<A>(p), before, "{}", A::NAME);
        assert_eq!(
            unsafe { A::run(p, sc.planner.max_iterations - 7, null_mut()) },
            dqrrt_status::Ok
        );
        let (_, nodes, cost, solved, _, _) = A::parts(&progress::<A>(p));
        let cost_bits = if std::mem::size_of::<A::R>() == 4 {
            u64::from((cost as f32).to_bits())
        } else {
            cost.to_bits()
        };
        let got = Run {
            solved,
            path: if solved {
                path::<A>(p).iter().map(A::pose_bits).collect()
            } else {
                Vec::new()
            },
            cost_bits,
            nodes,
        };
        assert_eq!(got, want, "{}", A::NAME);
    }
}

#[test]
fn bad_constraints_through_c_name_their_field_and_change_nothing_f64() {
    bad_inputs::<F64>();
}

#[test]
fn bad_constraints_through_c_name_their_field_and_change_nothing_f32() {
    bad_inputs::<F32>();
}

/// The handle and pointer errors of the new calls, and the states: NULL
/// and misaligned values, a NULL handle, `n = 0` with NULL, calls in
/// CONFIGURED that do not build a planner, and a deinitialised block.
fn pointers_and_states<A: ConsApi>() {
    let sc = docking();
    let mut block = block_for::<A>(&sc);
    let cfg = A::config(&c_config(&sc, Steering::Screw));
    let mut p: *mut A::Planner = null_mut();
    let a = A::approach(&c_approach(&sc));
    let k = A::keep_in(&c_keep_in(&sc)[0]);
    let o = A::keep_out_cone(&c_keep_out(&sc)[0]);
    unsafe {
        assert_eq!(A::set_approach(null_mut(), &a), dqrrt_status::NullPointer);
        assert_eq!(A::clear_approach(null_mut()), dqrrt_status::NullPointer);
        assert_eq!(
            A::add_keep_in_cones(null_mut(), &k, 1),
            dqrrt_status::NullPointer
        );
        assert_eq!(
            A::add_keep_out_cones(null_mut(), &o, 1),
            dqrrt_status::NullPointer
        );
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::set_approach(p, std::ptr::null()),
            dqrrt_status::NullPointer
        );
        let odd = (&a as *const A::Approach)
            .cast::<u8>()
            .wrapping_add(1)
            .cast();
        assert_eq!(A::set_approach(p, odd), dqrrt_status::BadAlignment);
        assert_eq!(
            A::add_keep_in_cones(p, std::ptr::null(), 1),
            dqrrt_status::NullPointer
        );
        assert_eq!(
            A::add_keep_in_cones(p, std::ptr::null(), 0),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_keep_out_cones(p, std::ptr::null(), 0),
            dqrrt_status::Ok
        );
        // CONFIGURED: stored, nothing to run yet
        assert_eq!(A::set_approach(p, &a), dqrrt_status::Ok);
        assert_eq!(A::clear_approach(p), dqrrt_status::Ok);
        assert_eq!(A::add_keep_in_cones(p, &k, 1), dqrrt_status::Ok);
        assert_eq!(A::add_keep_out_cones(p, &o, 1), dqrrt_status::Ok);
        assert_eq!(
            A::run(p, 1, null_mut()),
            dqrrt_status::WrongState,
            "still CONFIGURED"
        );
        // 16 of each fit in every block
        let ks = [k; 15];
        assert_eq!(A::add_keep_in_cones(p, ks.as_ptr(), 15), dqrrt_status::Ok);
        assert_eq!(A::add_keep_in_cones(p, &k, 1), dqrrt_status::InvalidConfig);
        assert_eq!(field::<A>(p), dqrrt_config_field::KeepInInvalid);
        assert_eq!(A::deinit(p), dqrrt_status::Ok);
        assert_eq!(A::set_approach(p, &a), dqrrt_status::NotInitialized);
        assert_eq!(A::clear_approach(p), dqrrt_status::NotInitialized);
        assert_eq!(A::add_keep_in_cones(p, &k, 1), dqrrt_status::NotInitialized);
        assert_eq!(
            A::add_keep_out_cones(p, &o, 1),
            dqrrt_status::NotInitialized
        );
    }
}

#[test]
fn constraint_calls_check_pointers_and_states_f64() {
    pointers_and_states::<F64>();
}

#[test]
fn constraint_calls_check_pointers_and_states_f32() {
    pointers_and_states::<F32>();
}

/// A point block (no room for a body) takes constraints too: the docking
/// corridor and cones on a point chaser among the scenario's zones plan
/// the Rust API's `ConstrainedWorld<SphereWorld>` bits.
fn point_block<A: ConsApi>()
where
    A::R: Real,
{
    let sc = docking();
    let mut c = c_config(&sc, Steering::Screw);
    c.max_body_spheres = 0;
    let cfg = A::config(&c);
    let need = unsafe { A::size_for(&cfg) };
    assert_eq!(need, A::size(c.max_nodes, c.max_keep_out), "a point block");
    let mut block = Block::new(need, 0x5A);
    let mut p: *mut A::Planner = null_mut();
    let zones: Vec<A::Sphere> = sc
        .keep_out
        .iter()
        .map(|(center, radius)| {
            A::sphere(&dqrrt_sphere {
                center: *center,
                radius: *radius,
            })
        })
        .collect();
    let a = A::approach(&c_approach(&sc));
    let ki: Vec<A::KeepIn> = c_keep_in(&sc).iter().map(A::keep_in).collect();
    let ko: Vec<A::KeepOutCone> = c_keep_out(&sc).iter().map(A::keep_out_cone).collect();
    let tol = A::tol(&dqrrt_goal_tolerance {
        translation: sc.tol_translation,
        rotation: sc.tol_rotation,
    });
    let (s, g) = (
        A::pose(&pose(sc.start.0, sc.start.1)),
        A::pose(&pose(sc.goal.0, sc.goal.1)),
    );
    unsafe {
        assert_eq!(A::init(block.ptr(0), need, &cfg, &mut p), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_out(p, zones.as_ptr(), zones.len()),
            dqrrt_status::Ok
        );
        assert_eq!(A::set_approach(p, &a), dqrrt_status::Ok);
        assert_eq!(
            A::add_keep_in_cones(p, ki.as_ptr(), ki.len()),
            dqrrt_status::Ok
        );
        assert_eq!(
            A::add_keep_out_cones(p, ko.as_ptr(), ko.len()),
            dqrrt_status::Ok
        );
        assert_eq!(A::set_start_goal(p, &s, &g, &tol), dqrrt_status::Ok);
    }
    let got = c_finish::<A>(&sc, p);

    let zones = sc.spheres::<A::R>();
    let (keep_in, keep_out) = (sc.keep_in_of::<A::R>(), sc.keep_out_cones_of::<A::R>());
    let cons = Constraints {
        approach: sc.approach_of::<A::R>(),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let (bounds, start, goal, goal_tolerance) = sc.parts::<A::R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &[],
    };
    let mut nodes = vec![Node::<A::R>::EMPTY; sc.planner.max_nodes];
    let world = ConstrainedWorld::new(dqrrt::SphereWorld::new(&zones), cons);
    let mut rp: Planner<'_, A::R, Linear, 64, _> = Planner::with_world(
        problem,
        sc.config::<A::R>(Steering::Screw, sc.planner.seed),
        &mut nodes,
        Linear,
        world,
    )
    .expect("the Rust API accepts the point docking scene");
    let pr = rp.run(sc.planner.max_iterations);
    let mut path = vec![Pose::<A::R>::IDENTITY; rp.path_len().unwrap_or(0)];
    if pr.solved {
        rp.path(&mut path).expect("path");
    }
    let want = Run {
        solved: pr.solved,
        path: path.iter().map(bits).collect(),
        cost_bits: pr.best_cost.to_bits_u64(),
        nodes: pr.nodes,
    };
    assert!(want.nodes > 1, "{}: the tree grew", A::NAME);
    assert_eq!(got, want, "{}", A::NAME);
}

#[test]
fn a_point_block_plans_the_rust_constrained_sphere_world_f64() {
    point_block::<F64>();
}

#[test]
fn a_point_block_plans_the_rust_constrained_sphere_world_f32() {
    point_block::<F32>();
}

/// Constraints given to a READY planner rebuild it over the block's cone
/// room (the tree restarts: 0 iterations, one node), and the rebuilt
/// planner runs; a small problem (`common::ready`), so that Miri can run it
/// (`DQRRT_CI_MIRI=1 bash .ci/capi.sh` runs the `_in_ready` tests).
fn rebuilds_in_ready<A: ConsApi>() {
    let mut block = Block::new(unsafe { A::size_for(&A::config(&base_config())) }, 0);
    let p = ready::<A>(&mut block, &base_config());
    let approach = A::approach(&dqrrt_approach {
        port: [0.0, 0.0, 100.0],
        axis: [0.0, 0.0, 1.0],
        half_angle: 0.5,
        radius: 1.0,
        body_point: [0.0; 3],
        body_axis: [0.0, 0.0, -1.0],
        alignment_half_angle: 0.5,
    });
    let keep_in = A::keep_in(&dqrrt_keep_in {
        body_axis: [1.0, 0.0, 0.0],
        target: [30.0, 30.0, 30.0],
        half_angle: 3.0,
    });
    let keep_out = A::keep_out_cone(&dqrrt_keep_out_cone {
        body_axis: [0.0, 0.0, 1.0],
        direction: [0.0, 0.0, -1.0],
        half_angle: 0.5,
    });
    let restarted = |p: *mut A::Planner, what: &str| {
        let (it, nodes, ..) = A::parts(&progress::<A>(p));
        assert_eq!(
            (it, nodes),
            (0, 1),
            "{} {what}: the tree restarted",
            A::NAME
        );
        assert_eq!(unsafe { A::run(p, 12, null_mut()) }, dqrrt_status::Ok);
        let (it, ..) = A::parts(&progress::<A>(p));
        assert_eq!(it, 12, "{} {what}", A::NAME);
        assert_eq!(
            field::<A>(p),
            dqrrt_config_field::None,
            "{} {what}",
            A::NAME
        );
    };
    unsafe {
        assert_eq!(A::run(p, 12, null_mut()), dqrrt_status::Ok);
        assert_eq!(A::add_keep_out_cones(p, &keep_out, 1), dqrrt_status::Ok);
        restarted(p, "keep-out cone");
        assert_eq!(A::add_keep_in_cones(p, &keep_in, 1), dqrrt_status::Ok);
        restarted(p, "keep-in cone");
        assert_eq!(A::set_approach(p, &approach), dqrrt_status::Ok);
        restarted(p, "approach");
        assert_eq!(A::clear_approach(p), dqrrt_status::Ok);
        restarted(p, "cleared approach");
        assert_eq!(A::deinit(p), dqrrt_status::Ok);
    }
}

#[test]
fn constraints_rebuild_in_ready_f64() {
    rebuilds_in_ready::<F64>();
}

#[test]
fn constraints_rebuild_in_ready_f32() {
    rebuilds_in_ready::<F32>();
}
