//! The C API's status codes, called from Rust: NULL, short and misaligned
//! memory and buffers, every bad configuration field, calls before init,
//! in the wrong state, after reset and after deinit, a moved block, bad
//! body spheres and ellipsoids, and the rule that an error leaves the
//! planner as it was. Every test runs in both precisions.

mod common;

use common::*;
use dqrrt_ffi::*;
use std::ptr::{null, null_mut};

macro_rules! both {
    ($($name:ident),* $(,)?) => {
        mod f64_api { $( #[test] fn $name() { super::$name::<super::F64>(); } )* }
        mod f32_api { $( #[test] fn $name() { super::$name::<super::F32>(); } )* }
    };
}

both!(
    size_grows_by_one_node_per_node,
    init_checks_pointers_alignment_and_length,
    every_bad_config_field_is_named,
    failed_init_leaves_a_live_planner_usable,
    calls_before_init_are_refused,
    calls_before_start_and_goal_are_wrong_state,
    keep_out_errors_change_nothing,
    start_goal_errors_name_the_field_and_change_nothing,
    path_buffers_are_checked,
    reset_forgets_the_tree_and_repeats_the_run,
    deinit_and_moved_memory_are_detected,
    run_with_misaligned_progress_runs_nothing,
    handles_of_the_other_precision_are_refused,
    default_config_is_the_rust_default,
    size_for_counts_every_capacity,
    point_blocks_have_no_room_for_shapes,
    body_and_ellipsoid_errors_add_nothing,
    shapes_that_collide_at_the_ends_change_nothing,
    body_blocks_are_checked_like_point_blocks,
);

use dqrrt_status as S;

fn size_grows_by_one_node_per_node<A: Api>() {
    assert_eq!(A::size(0, 5), 0, "no planner without nodes");
    assert_eq!(
        A::size(u32::MAX, 0),
        0,
        "node ids must fit the packed links"
    );
    let max = dqrrt::tree::MAX_NODES as u32;
    assert_eq!(A::size(max + 1, 0), 0, "one past the largest capacity");
    assert!(A::size(max, 0) > 0, "the largest capacity is accepted");
    let a = A::align();
    assert!(a.is_power_of_two() && a >= 4, "{}: align {a}", A::NAME);
    let zone = A::size(100, 4) - A::size(100, 3);
    // 7 pose scalars + cost + one u64 of packed links, and the grid index's
    // link (u32); the grid's cell heads (u32) are one per two nodes
    let scalar = std::mem::size_of::<A::R>();
    let want_node = 8 * scalar + 8 + 4;
    let head = 4;
    assert_eq!(A::size(101, 3) - A::size(100, 3), want_node, "{}", A::NAME);
    assert_eq!(
        A::size(102, 3) - A::size(101, 3),
        want_node + head,
        "{}",
        A::NAME
    );
    // the sphere, and its index in the zone order
    assert_eq!(zone, 4 * scalar + 2, "{}", A::NAME);
    // capacity is chosen at run time: a million nodes is just more memory
    assert_eq!(
        A::size(1_000_000, 3) - A::size(100, 3),
        (1_000_000 - 100) * want_node + (500_000 - 50) * head
    );
    // one node still gets a cell: one head for one node and for two
    assert_eq!(A::size(2, 3) - A::size(1, 3), want_node);
    assert_eq!(A::size(3, 3) - A::size(2, 3), want_node);
    assert_eq!(A::size(4, 3) - A::size(3, 3), want_node + head);
}

/// Room for `n` values of `T` one byte past an 8-aligned start (u64 words).
fn words_for<T>(n: usize) -> Vec<u64> {
    vec![0u64; (n * std::mem::size_of::<T>()).div_ceil(8) + 2]
}

/// A pointer one byte past the start of `words`: misaligned for every `T`
/// with an alignment above 1, whatever address the allocator chose (a
/// `Vec<u8>` may start anywhere, so one byte past it can be aligned; Miri
/// found that).
fn misaligned<T>(words: &mut [u64]) -> *mut T {
    words.as_mut_ptr().cast::<u8>().wrapping_add(1).cast::<T>()
}

fn init_checks_pointers_alignment_and_length<A: Api>() {
    let c = A::config(&base_config());
    let need = A::size(300, 4);
    let mut b = Block::new(need + 64, 0);
    let mut p: *mut A::Planner = null_mut();
    unsafe {
        assert_eq!(A::init(null_mut(), need, &c, &mut p), S::NullPointer);
        assert_eq!(A::init(b.ptr(0), need, null(), &mut p), S::NullPointer);
        assert_eq!(A::init(b.ptr(0), need, &c, null_mut()), S::NullPointer);
        for off in 1..A::align() {
            assert_eq!(
                A::init(b.ptr(off), need, &c, &mut p),
                S::BadAlignment,
                "offset {off}"
            );
        }
        // a misaligned config pointer
        let mut raw = words_for::<A::Config>(1);
        let at = misaligned::<A::Config>(&mut raw);
        at.write_unaligned(c);
        assert_eq!(A::init(b.ptr(0), need, at, &mut p), S::BadAlignment);
        // a misaligned out pointer
        let mut slots = [0usize; 3];
        let out = slots
            .as_mut_ptr()
            .cast::<u8>()
            .add(1)
            .cast::<*mut A::Planner>();
        assert_eq!(A::init(b.ptr(0), need, &c, out), S::BadAlignment);
        // short, then exact
        assert_eq!(A::init(b.ptr(0), 0, &c, &mut p), S::BufferTooSmall);
        assert_eq!(A::init(b.ptr(0), need - 1, &c, &mut p), S::BufferTooSmall);
        assert!(p.is_null(), "no handle on failure");
        assert_eq!(A::init(b.ptr(0), need, &c, &mut p), S::Ok);
        assert_eq!(p.cast::<core::ffi::c_void>(), b.ptr(0));
    }
}

/// One invalid value per field, with the field it must be reported as.
/// What is changed, how, and the field that must be named.
type BadField = (&'static str, fn(&mut dqrrt_config), dqrrt_config_field);

fn bad_fields() -> Vec<BadField> {
    use dqrrt_config_field as F;
    vec![
        ("max_nodes 0", |c| c.max_nodes = 0, F::MaxNodes),
        (
            "max_nodes UINT32_MAX",
            |c| c.max_nodes = u32::MAX,
            F::MaxNodes,
        ),
        ("bounds NaN", |c| c.bounds.min[1] = f64::NAN, F::Bounds),
        (
            "bounds infinite",
            |c| c.bounds.max[2] = f64::INFINITY,
            F::Bounds,
        ),
        ("bounds inverted", |c| c.bounds.min[0] = 200.0, F::Bounds),
        ("max_step 0", |c| c.max_step = 0.0, F::MaxStep),
        ("max_step negative", |c| c.max_step = -1.0, F::MaxStep),
        ("max_step NaN", |c| c.max_step = f64::NAN, F::MaxStep),
        (
            "max_step infinite",
            |c| c.max_step = f64::INFINITY,
            F::MaxStep,
        ),
        ("goal_bias negative", |c| c.goal_bias = -0.01, F::GoalBias),
        ("goal_bias above 1", |c| c.goal_bias = 1.5, F::GoalBias),
        ("goal_bias NaN", |c| c.goal_bias = f64::NAN, F::GoalBias),
        ("w_t 0", |c| c.w_t = 0.0, F::W_T),
        ("w_t NaN", |c| c.w_t = f64::NAN, F::W_T),
        ("w_r negative", |c| c.w_r = -1.0, F::W_R),
        ("w_r infinite", |c| c.w_r = f64::INFINITY, F::W_R),
        (
            "edge_resolution 0",
            |c| c.edge_resolution = 0.0,
            F::EdgeResolution,
        ),
        (
            "edge_resolution NaN",
            |c| c.edge_resolution = f64::NAN,
            F::EdgeResolution,
        ),
        // 100 m box / 1e-12 m: far more than u32 checks per edge
        (
            "edge_resolution too fine",
            |c| c.edge_resolution = 1e-12,
            F::EdgeResolution,
        ),
        ("rewire rule 2", |c| c.rewire = 2, F::Rewire),
        (
            "rewire_radius negative",
            |c| c.rewire_radius = -1.0,
            F::RewireRadius,
        ),
        (
            "rewire_gamma NaN (shrinking)",
            |c| {
                c.rewire = dqrrt_rewire::Shrinking as u32;
                c.rewire_gamma = f64::NAN
            },
            F::RewireGamma,
        ),
        (
            "max_neighbours 0",
            |c| c.max_neighbours = 0,
            F::MaxNeighbours,
        ),
        (
            "max_neighbours above the cap",
            |c| c.max_neighbours = DQRRT_MAX_NEIGHBOURS + 1,
            F::MaxNeighbours,
        ),
        ("steering 2", |c| c.steering = 2, F::Steering),
        (
            "steering UINT32_MAX",
            |c| c.steering = u32::MAX,
            F::Steering,
        ),
    ]
}

fn every_bad_config_field_is_named<A: Api>() {
    let mut b = Block::new(A::size(300, 4) + 8, 0);
    for (what, change, field) in bad_fields() {
        let mut c = base_config();
        change(&mut c);
        let cfg = A::config(&c);
        let mut p: *mut A::Planner = null_mut();
        let mut f = dqrrt_config_field::Other;
        unsafe {
            assert_eq!(
                A::init(b.ptr(0), b.len(), &cfg, &mut p),
                S::InvalidConfig,
                "{}: {what}",
                A::NAME
            );
            assert_eq!(A::config_check(&cfg, &mut f), S::InvalidConfig, "{what}");
        }
        assert_eq!(f, field, "{}: {what}", A::NAME);
        assert!(p.is_null());
    }
    // the unused radius of the other rule is not checked
    let mut c = base_config();
    c.rewire_gamma = f64::NAN;
    let mut f = dqrrt_config_field::Other;
    assert_eq!(unsafe { A::config_check(&A::config(&c), &mut f) }, S::Ok);
    assert_eq!(f, dqrrt_config_field::None);
    // NULL arguments of the check
    let cfg = A::config(&c);
    unsafe {
        assert_eq!(A::config_check(null(), &mut f), S::NullPointer);
        assert_eq!(A::config_check(&cfg, null_mut()), S::NullPointer);
    }
}

fn failed_init_leaves_a_live_planner_usable<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    unsafe { assert_eq!(A::run(p, 50, null_mut()), S::Ok) };
    let before = progress::<A>(p);
    let mut bad = base_config();
    bad.max_step = -1.0;
    let mut q: *mut A::Planner = null_mut();
    unsafe {
        assert_eq!(
            A::init(b.ptr(0), b.len(), &A::config(&bad), &mut q),
            S::InvalidConfig
        );
        assert_eq!(
            A::init(b.ptr(0), 16, &A::config(&base_config()), &mut q),
            S::BufferTooSmall
        );
    }
    assert_eq!(progress::<A>(p), before, "a failed init wrote to the block");
    unsafe { assert_eq!(A::run(p, 1, null_mut()), S::Ok) };
}

fn calls_before_init_are_refused<A: Api>() {
    for fill in [0u8, 0xAB, 0xFF] {
        let mut b = Block::new(A::size(300, 4), fill);
        let p = b.ptr(0).cast::<A::Planner>();
        let mut pr = A::Progress::default();
        let mut n = 0usize;
        let mut f = dqrrt_config_field::Other;
        let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
        let z = A::sphere(&middle_zone());
        let ni = S::NotInitialized;
        unsafe {
            assert_eq!(A::add_keep_out(p, &z, 1), ni, "fill {fill:#x}");
            assert_eq!(A::set_start_goal(p, &s, &g, &t), ni);
            assert_eq!(A::run(p, 1, &mut pr), ni);
            assert_eq!(A::progress(p, &mut pr), ni);
            assert_eq!(A::path(p, null_mut(), 0, &mut n), ni);
            assert_eq!(A::dense_path(p, 1.0, null_mut(), 0, &mut n), ni);
            assert_eq!(A::reset(p), ni);
            assert_eq!(A::last_error_field(p, &mut f), ni);
            assert_eq!(A::deinit(p), ni);
        }
        assert_eq!(pr, A::Progress::default(), "nothing written");
    }
    // NULL and misaligned handles
    let mut b = Block::new(A::size(300, 4), 0);
    let mut pr = A::Progress::default();
    unsafe {
        assert_eq!(A::run(null_mut(), 1, &mut pr), S::NullPointer);
        assert_eq!(A::progress(null(), &mut pr), S::NullPointer);
        assert_eq!(A::reset(null_mut()), S::NullPointer);
        assert_eq!(A::deinit(null_mut()), S::NullPointer);
        let odd = b.ptr(4).cast::<A::Planner>();
        assert_eq!(A::run(odd, 1, &mut pr), S::BadAlignment);
        assert_eq!(A::progress(odd, &mut pr), S::BadAlignment);
    }
}

fn calls_before_start_and_goal_are_wrong_state<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let mut p: *mut A::Planner = null_mut();
    let mut pr = A::Progress::default();
    let mut n = 7usize;
    let mut buf = [A::Pose::default(); 4];
    let mut f = dqrrt_config_field::Other;
    unsafe {
        assert_eq!(
            A::init(b.ptr(0), b.len(), &A::config(&base_config()), &mut p),
            S::Ok
        );
        assert_eq!(A::run(p, 1, &mut pr), S::WrongState);
        assert_eq!(A::progress(p, &mut pr), S::WrongState);
        assert_eq!(A::path(p, buf.as_mut_ptr(), 4, &mut n), S::WrongState);
        assert_eq!(
            A::dense_path(p, 1.0, buf.as_mut_ptr(), 4, &mut n),
            S::WrongState
        );
        assert_eq!(A::reset(p), S::WrongState);
        // allowed: zones and the error query
        assert_eq!(A::last_error_field(p, &mut f), S::Ok);
        assert_eq!(A::add_keep_out(p, null(), 0), S::Ok);
    }
    assert_eq!(f, dqrrt_config_field::None);
    assert_eq!(n, 7, "len_out untouched on WRONG_STATE");
    assert_eq!(pr, A::Progress::default());
}

fn keep_out_errors_change_nothing<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let mut c = base_config();
    c.max_keep_out = 2;
    let cfg = A::config(&c);
    let mut p: *mut A::Planner = null_mut();
    let mut f = dqrrt_config_field::Other;
    let z = A::sphere(&middle_zone());
    let bad_radius = A::sphere(&dqrrt_sphere {
        center: [50.0, 50.0, 50.0],
        radius: 0.0,
    });
    let bad_center = A::sphere(&dqrrt_sphere {
        center: [f64::NAN, 50.0, 50.0],
        radius: 1.0,
    });
    unsafe {
        assert_eq!(A::init(b.ptr(0), b.len(), &cfg, &mut p), S::Ok);
        assert_eq!(A::add_keep_out(p, null(), 1), S::NullPointer);
        for bad in [bad_radius, bad_center] {
            // a valid zone followed by a bad one: neither is added
            let pair = [z, bad];
            assert_eq!(A::add_keep_out(p, pair.as_ptr(), 2), S::InvalidConfig);
            assert_eq!(A::last_error_field(p, &mut f), S::Ok);
            assert_eq!(f, dqrrt_config_field::KeepOut);
        }
        let three = [z, z, z];
        assert_eq!(A::add_keep_out(p, three.as_ptr(), 3), S::CapacityReached);
        // nothing was added by the failures: both slots are still free
        assert_eq!(A::add_keep_out(p, three.as_ptr(), 2), S::Ok);
        assert_eq!(A::last_error_field(p, &mut f), S::Ok);
        assert_eq!(f, dqrrt_config_field::None);
        assert_eq!(A::add_keep_out(p, three.as_ptr(), 1), S::CapacityReached);
    }

    // after start/goal: a zone over the start is refused and the tree kept
    let mut c = base_config();
    c.max_keep_out = 3;
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &c);
    unsafe { assert_eq!(A::run(p, 200, null_mut()), S::Ok) };
    let before = progress::<A>(p);
    let over_start = A::sphere(&dqrrt_sphere {
        center: [6.0, 5.0, 5.0],
        radius: 3.0,
    });
    let over_goal = A::sphere(&dqrrt_sphere {
        center: [60.0, 61.0, 60.0],
        radius: 3.0,
    });
    unsafe {
        assert_eq!(A::add_keep_out(p, &over_start, 1), S::StartInCollision);
        assert_eq!(A::last_error_field(p, &mut f), S::Ok);
        assert_eq!(f, dqrrt_config_field::Start);
        assert_eq!(A::add_keep_out(p, &over_goal, 1), S::GoalInCollision);
        assert_eq!(A::last_error_field(p, &mut f), S::Ok);
        assert_eq!(f, dqrrt_config_field::Goal);
    }
    assert_eq!(progress::<A>(p), before, "a failed add changed the planner");
    // a harmless zone rebuilds the tree from the start
    let far = A::sphere(&dqrrt_sphere {
        center: [90.0, 10.0, 90.0],
        radius: 2.0,
    });
    unsafe { assert_eq!(A::add_keep_out(p, &far, 1), S::Ok) };
    let (it, nodes, _, _, _, _) = A::parts(&progress::<A>(p));
    assert_eq!((it, nodes), (0, 1));
}

fn start_goal_errors_name_the_field_and_change_nothing<A: Api>() {
    use dqrrt_config_field as F;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let cases: Vec<(&str, dqrrt_pose, dqrrt_pose, dqrrt_goal_tolerance, S, F)> = vec![
        (
            "start NaN",
            pose([f64::NAN, 5.0, 5.0], IDENTITY),
            goal(),
            tolerance(),
            S::InvalidConfig,
            F::Start,
        ),
        (
            "start zero quaternion",
            pose([5.0; 3], [0.0; 4]),
            goal(),
            tolerance(),
            S::InvalidConfig,
            F::Start,
        ),
        (
            "start out of bounds",
            pose([-1.0, 5.0, 5.0], IDENTITY),
            goal(),
            tolerance(),
            S::InvalidConfig,
            F::Start,
        ),
        (
            "goal infinite",
            start(),
            pose([5.0, f64::INFINITY, 5.0], IDENTITY),
            tolerance(),
            S::InvalidConfig,
            F::Goal,
        ),
        (
            "goal zero quaternion",
            start(),
            pose([60.0; 3], [0.0; 4]),
            tolerance(),
            S::InvalidConfig,
            F::Goal,
        ),
        (
            "goal out of bounds",
            start(),
            pose([60.0, 60.0, 101.0], IDENTITY),
            tolerance(),
            S::InvalidConfig,
            F::Goal,
        ),
        (
            "tolerance negative",
            start(),
            goal(),
            dqrrt_goal_tolerance {
                translation: -1.0,
                rotation: 0.1,
            },
            S::InvalidConfig,
            F::GoalTolerance,
        ),
        (
            "tolerance NaN",
            start(),
            goal(),
            dqrrt_goal_tolerance {
                translation: 1.0,
                rotation: f64::NAN,
            },
            S::InvalidConfig,
            F::GoalTolerance,
        ),
        (
            "start in the zone",
            pose([30.0, 30.0, 35.0], IDENTITY),
            goal(),
            tolerance(),
            S::StartInCollision,
            F::Start,
        ),
        (
            "goal on the zone",
            start(),
            pose([38.0, 30.0, 30.0], [h, 0.0, 0.0, h]),
            tolerance(),
            S::GoalInCollision,
            F::Goal,
        ),
    ];
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    unsafe { assert_eq!(A::run(p, 300, null_mut()), S::Ok) };
    let before = progress::<A>(p);
    let path_before = if A::parts(&before).3 {
        path::<A>(p)
    } else {
        Vec::new()
    };
    let mut f = F::Other;
    for (what, s, g, t, status, field) in cases {
        let (s, g, t) = (A::pose(&s), A::pose(&g), A::tol(&t));
        unsafe {
            assert_eq!(
                A::set_start_goal(p, &s, &g, &t),
                status,
                "{}: {what}",
                A::NAME
            );
            assert_eq!(A::last_error_field(p, &mut f), S::Ok);
        }
        assert_eq!(f, field, "{}: {what}", A::NAME);
        assert_eq!(progress::<A>(p), before, "{what} changed the planner");
    }
    if !path_before.is_empty() {
        assert_eq!(path::<A>(p), path_before);
    }
    let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
    unsafe {
        assert_eq!(A::set_start_goal(null_mut(), &s, &g, &t), S::NullPointer);
        assert_eq!(A::set_start_goal(p, null(), &g, &t), S::NullPointer);
        assert_eq!(A::set_start_goal(p, &s, null(), &t), S::NullPointer);
        assert_eq!(A::set_start_goal(p, &s, &g, null()), S::NullPointer);
    }

    // planar bounds (z fixed): only rotations about z are allowed
    let mut c = base_config();
    c.bounds.min[2] = 5.0;
    c.bounds.max[2] = 5.0;
    let mut q: *mut A::Planner = null_mut();
    let about_x = [h, h, 0.0, 0.0];
    let about_z = [h, 0.0, 0.0, h];
    let planar = |t: [f64; 3], r| A::pose(&pose(t, r));
    unsafe {
        assert_eq!(A::init(b.ptr(0), b.len(), &A::config(&c), &mut q), S::Ok);
        let s_ok = planar([5.0, 5.0, 5.0], about_z);
        let g_ok = planar([60.0, 60.0, 5.0], about_z);
        let s_bad = planar([5.0, 5.0, 5.0], about_x);
        let g_bad = planar([60.0, 60.0, 5.0], about_x);
        assert_eq!(A::set_start_goal(q, &s_bad, &g_ok, &t), S::InvalidConfig);
        assert_eq!(A::last_error_field(q, &mut f), S::Ok);
        assert_eq!(f, F::Start);
        assert_eq!(A::set_start_goal(q, &s_ok, &g_bad, &t), S::InvalidConfig);
        assert_eq!(A::last_error_field(q, &mut f), S::Ok);
        assert_eq!(f, F::Goal);
        assert_eq!(A::set_start_goal(q, &s_ok, &g_ok, &t), S::Ok);
    }
}

fn path_buffers_are_checked<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    let mut n = 99usize;
    let mut buf = vec![A::Pose::default(); 64];
    unsafe {
        assert_eq!(A::path(p, buf.as_mut_ptr(), 64, &mut n), S::NoSolution);
        assert_eq!(
            A::dense_path(p, 1.0, buf.as_mut_ptr(), 64, &mut n),
            S::NoSolution
        );
    }
    assert_eq!(n, 99);
    let mut pr = A::Progress::default();
    let mut rounds = 0;
    while !A::parts(&pr).3 && rounds < 40 {
        unsafe { assert_eq!(A::run(p, 100, &mut pr), S::Ok) };
        rounds += 1;
    }
    assert!(
        A::parts(&pr).3,
        "{}: the test problem is solved within 4000 iterations",
        A::NAME
    );
    let full = path::<A>(p);
    let need = full.len();
    assert!(need >= 2);
    let marker = A::pose(&pose([-7.0; 3], [-7.0; 4]));
    unsafe {
        assert_eq!(A::path(p, null_mut(), 0, null_mut()), S::NullPointer);
        assert_eq!(A::path(p, null_mut(), need, &mut n), S::NullPointer);
        // short: the needed length comes back, the buffer is untouched
        let mut short = vec![marker; need - 1];
        assert_eq!(
            A::path(p, short.as_mut_ptr(), need - 1, &mut n),
            S::BufferTooSmall
        );
        assert_eq!(n, need);
        assert!(short.iter().all(|x| *x == marker));
        // misaligned buffer
        let mut raw = words_for::<A::Pose>(need);
        let odd = misaligned::<A::Pose>(&mut raw);
        assert_eq!(A::path(p, odd, need, &mut n), S::BadAlignment);
        // longer than needed: only `need` poses written
        let mut long = vec![marker; need + 3];
        assert_eq!(A::path(p, long.as_mut_ptr(), need + 3, &mut n), S::Ok);
        assert_eq!(n, need);
        assert_eq!(&long[..need], &full[..]);
        assert!(long[need..].iter().all(|x| *x == marker));
        // spacing must be positive and finite
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                A::dense_path(p, bad, long.as_mut_ptr(), need + 3, &mut n),
                S::InvalidArgument,
                "spacing {bad}"
            );
        }
        let mut dn = 0usize;
        assert_eq!(
            A::dense_path(p, 1.0, null_mut(), 0, &mut dn),
            S::BufferTooSmall
        );
        assert!(dn > need);
        let mut short = vec![marker; dn - 1];
        assert_eq!(
            A::dense_path(p, 1.0, short.as_mut_ptr(), dn - 1, &mut n),
            S::BufferTooSmall
        );
        assert_eq!(n, dn);
        assert!(short.iter().all(|x| *x == marker));
    }
}

fn reset_forgets_the_tree_and_repeats_the_run<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    let mut first = A::Progress::default();
    unsafe { assert_eq!(A::run(p, 2500, &mut first), S::Ok) };
    assert!(A::parts(&first).3, "solved");
    let path1 = path::<A>(p);
    let dense1 = dense_path::<A>(p, 0.5);
    unsafe { assert_eq!(A::reset(p), S::Ok) };
    let (it, nodes, cost, solved, full, first_it) = A::parts(&progress::<A>(p));
    assert_eq!(
        (it, nodes, solved, full, first_it),
        (0, 1, false, false, u32::MAX)
    );
    assert!(cost.is_infinite());
    let mut n = 0usize;
    unsafe { assert_eq!(A::path(p, null_mut(), 0, &mut n), S::NoSolution) };
    // the same seed: the same run, bit for bit
    let mut again = A::Progress::default();
    unsafe { assert_eq!(A::run(p, 2500, &mut again), S::Ok) };
    assert_eq!(again, first);
    let bits = |v: &[A::Pose]| v.iter().map(A::pose_bits).collect::<Vec<_>>();
    assert_eq!(bits(&path::<A>(p)), bits(&path1));
    assert_eq!(bits(&dense_path::<A>(p, 0.5)), bits(&dense1));
}

fn deinit_and_moved_memory_are_detected<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    unsafe { assert_eq!(A::run(p, 10, null_mut()), S::Ok) };
    // a byte copy of a live block is refused: its pointers lead to the original
    let mut copy = Block::new(A::size(300, 4), 0);
    unsafe {
        std::ptr::copy_nonoverlapping(b.ptr(0).cast::<u8>(), copy.ptr(0).cast::<u8>(), b.len());
    }
    let moved = copy.ptr(0).cast::<A::Planner>();
    let mut pr = A::Progress::default();
    let mut n = 0usize;
    unsafe {
        assert_eq!(A::run(moved, 1, &mut pr), S::MemoryMoved);
        assert_eq!(A::progress(moved, &mut pr), S::MemoryMoved);
        assert_eq!(A::path(moved, null_mut(), 0, &mut n), S::MemoryMoved);
        assert_eq!(A::reset(moved), S::MemoryMoved);
        assert_eq!(A::deinit(moved), S::MemoryMoved);
    }
    // (The copy read the block, which the contract forbids: under Rust's
    // aliasing rules the planner's own view of its nodes is then stale, so
    // the original is only deinitialised from here on, never run again.)
    // After deinit nothing works:
    unsafe {
        assert_eq!(A::deinit(p), S::Ok);
        assert_eq!(A::run(p, 1, &mut pr), S::NotInitialized);
        assert_eq!(A::progress(p, &mut pr), S::NotInitialized);
        assert_eq!(A::path(p, null_mut(), 0, &mut n), S::NotInitialized);
        assert_eq!(A::reset(p), S::NotInitialized);
        assert_eq!(A::deinit(p), S::NotInitialized);
    }
    // and the memory can be initialised again
    let q = ready::<A>(&mut b, &base_config());
    assert_eq!(A::parts(&progress::<A>(q)).1, 1);
}

fn run_with_misaligned_progress_runs_nothing<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    let mut raw = words_for::<A::Progress>(1);
    let odd = misaligned::<A::Progress>(&mut raw);
    unsafe { assert_eq!(A::run(p, 10, odd), S::BadAlignment) };
    assert_eq!(A::parts(&progress::<A>(p)).0, 0, "no iteration ran");
    unsafe { assert_eq!(A::run(p, 10, null_mut()), S::Ok) };
    assert_eq!(A::parts(&progress::<A>(p)).0, 10);
    unsafe { assert_eq!(A::progress(p, null_mut()), S::NullPointer) };
}

fn handles_of_the_other_precision_are_refused<A: Api>() {
    let mut b = Block::new(A::size(300, 4).max(dqrrt_planner_size(300, 4)), 0);
    let _p = ready::<A>(&mut b, &base_config());
    // reinterpret the block as a planner of the other precision
    let mut pr64 = dqrrt_progress::default();
    let mut pr32 = dqrrt_progress_f32::default();
    let s64 = unsafe { dqrrt_planner_progress(b.ptr(0).cast(), &mut pr64) };
    let s32 = unsafe { dqrrt_planner_progress_f32(b.ptr(0).cast(), &mut pr32) };
    match A::NAME {
        "f64" => assert_eq!((s64, s32), (S::Ok, S::NotInitialized)),
        _ => assert_eq!((s64, s32), (S::NotInitialized, S::Ok)),
    }
}

fn default_config_is_the_rust_default<A: Api>() {
    let mut c = A::Config::default();
    unsafe {
        assert_eq!(A::config_default(&mut c), S::Ok);
        assert_eq!(A::config_default(null_mut()), S::NullPointer);
    }
    let r = dqrrt::Config::<f64>::scenario_defaults();
    let mut want = base_config();
    want.max_nodes = 4096;
    want.max_keep_out = 64;
    assert_eq!(c, A::config(&want));
    let d = base_config();
    assert_eq!(
        (
            d.max_step,
            d.goal_bias,
            d.w_t,
            d.w_r,
            d.edge_resolution,
            d.max_neighbours,
            d.seed
        ),
        (
            r.max_step,
            r.goal_bias,
            r.w_t,
            r.w_r,
            r.edge_resolution,
            r.max_neighbours,
            r.seed
        )
    );
    assert_eq!(dqrrt::Rewire::Fixed(d.rewire_radius), r.rewire);
    assert_eq!(d.rewire, dqrrt_rewire::Fixed as u32);
    assert_eq!(d.steering, dqrrt_steering::Screw as u32);
    let mut f = dqrrt_config_field::Other;
    unsafe { assert_eq!(A::config_check(&c, &mut f), S::Ok) };
}

// ---------------------------------------------------------------------------
// Body spheres and keep-out ellipsoids

/// The test problem's config with room for `body` body spheres and
/// `ellipsoids` ellipsoids.
fn shape_config(body: u32, ellipsoids: u32) -> dqrrt_config {
    let mut c = base_config();
    c.max_body_spheres = body;
    c.max_ellipsoids = ellipsoids;
    c
}

fn sphere(center: [f64; 3], radius: f64) -> dqrrt_sphere {
    dqrrt_sphere { center, radius }
}

/// A 2 m bus at the origin and one wing sphere: clear of the middle zone at
/// the test problem's start and goal.
fn small_body() -> [dqrrt_sphere; 2] {
    [sphere([0.0; 3], 2.0), sphere([0.0, 3.0, 0.0], 0.5)]
}

fn ellipsoid(center: [f64; 3], semi_axes: [f64; 3], orientation: [f64; 4]) -> dqrrt_ellipsoid {
    dqrrt_ellipsoid {
        center,
        semi_axes,
        orientation,
    }
}

/// A turned ellipsoid far from the test problem's start, goal and zone.
fn far_ellipsoid() -> dqrrt_ellipsoid {
    ellipsoid([80.0, 20.0, 80.0], [6.0, 3.0, 2.0], [0.9, 0.1, 0.3, 0.2])
}

/// Inits a planner with config `c` in `b`.
fn init_in<A: Api>(b: &mut Block, c: &dqrrt_config) -> *mut A::Planner {
    let cfg = A::config(c);
    let mut p: *mut A::Planner = null_mut();
    unsafe { assert_eq!(A::init(b.ptr(0), b.len(), &cfg, &mut p), S::Ok) };
    p
}

fn field_of<A: Api>(p: *const A::Planner) -> dqrrt_config_field {
    let mut f = dqrrt_config_field::Other;
    unsafe { assert_eq!(A::last_error_field(p, &mut f), S::Ok) };
    f
}

fn size_for_counts_every_capacity<A: Api>() {
    let size_for = |c: &dqrrt_config| unsafe { A::size_for(&A::config(c)) };
    unsafe { assert_eq!(A::size_for(null()), 0, "NULL") };
    let mut raw = words_for::<A::Config>(1);
    let odd = misaligned::<A::Config>(&mut raw);
    unsafe {
        odd.write_unaligned(A::config(&shape_config(2, 1)));
        assert_eq!(A::size_for(odd), 0, "misaligned");
    }
    // no room for shapes: exactly dqrrt_planner_size
    for (n, k) in [(1, 0), (2, 1), (300, 4), (4096, 30), (100_000, 300)] {
        let mut c = shape_config(0, 0);
        c.max_nodes = n;
        c.max_keep_out = k;
        assert_eq!(size_for(&c), A::size(n, k), "{} {n} {k}", A::NAME);
    }
    let mut none = shape_config(0, 0);
    none.max_nodes = 0;
    assert_eq!(size_for(&none), 0, "no planner without nodes");
    none.max_body_spheres = 3;
    assert_eq!(size_for(&none), 0, "no planner without nodes, body or not");
    // a body block: a larger header, then the spheres and the ellipsoids
    let scalar = std::mem::size_of::<A::R>();
    let point = A::size(300, 4);
    let one = size_for(&shape_config(1, 0));
    // (the body world's planner slot beside the point planner's, and where
    // the shapes are: a few KB)
    let header = one - point - 4 * scalar;
    assert!(
        header > 0 && header < 4096,
        "{}: a body block's header costs {header} bytes more",
        A::NAME
    );
    assert_eq!(
        size_for(&shape_config(2, 0)) - one,
        4 * scalar,
        "a body sphere"
    );
    assert_eq!(
        size_for(&shape_config(2, 2)) - size_for(&shape_config(2, 1)),
        10 * scalar,
        "an ellipsoid: center, semi-axes, orientation"
    );
    assert_eq!(
        size_for(&shape_config(0, 1)),
        point + header + 10 * scalar,
        "ellipsoids alone make a body block"
    );
    // init needs exactly that much
    let c = shape_config(3, 2);
    let need = size_for(&c);
    let mut b = Block::new(need, 0);
    let cfg = A::config(&c);
    let mut p: *mut A::Planner = null_mut();
    let mut f = dqrrt_config_field::Other;
    unsafe {
        assert_eq!(A::config_check(&cfg, &mut f), S::Ok);
        assert_eq!(f, dqrrt_config_field::None);
        assert_eq!(
            A::init(b.ptr(0), A::size(300, 4), &cfg, &mut p),
            S::BufferTooSmall
        );
        assert_eq!(A::init(b.ptr(0), need - 1, &cfg, &mut p), S::BufferTooSmall);
        assert!(p.is_null());
        assert_eq!(A::init(b.ptr(0), need, &cfg, &mut p), S::Ok);
    }
}

fn point_blocks_have_no_room_for_shapes<A: Api>() {
    let mut b = Block::new(A::size(300, 4), 0);
    let p = ready::<A>(&mut b, &base_config());
    unsafe { assert_eq!(A::run(p, 50, null_mut()), S::Ok) };
    let before = progress::<A>(p);
    let body = A::sphere(&small_body()[0]);
    let e = A::ellipsoid(&far_ellipsoid());
    unsafe {
        assert_eq!(A::add_body_spheres(p, &body, 1), S::CapacityReached);
        assert_eq!(A::add_keep_out_ellipsoids(p, &e, 1), S::CapacityReached);
        assert_eq!(A::add_body_spheres(p, null(), 1), S::NullPointer);
        assert_eq!(A::add_keep_out_ellipsoids(p, null(), 1), S::NullPointer);
        assert_eq!(A::add_body_spheres(p, null(), 0), S::Ok);
        assert_eq!(A::add_keep_out_ellipsoids(p, null(), 0), S::Ok);
    }
    assert_eq!(progress::<A>(p), before, "nothing was rebuilt");
    assert_eq!(field_of::<A>(p), dqrrt_config_field::None);
}

/// One bad body sphere per way to be bad.
fn bad_body_spheres() -> Vec<(&'static str, dqrrt_sphere)> {
    vec![
        ("radius 0", sphere([0.0; 3], 0.0)),
        ("radius -0", sphere([0.0; 3], -0.0)),
        ("radius negative", sphere([0.0; 3], -1.0)),
        ("radius NaN", sphere([0.0; 3], f64::NAN)),
        ("radius infinite", sphere([0.0; 3], f64::INFINITY)),
        ("offset NaN", sphere([0.0, f64::NAN, 0.0], 1.0)),
        (
            "offset infinite",
            sphere([f64::NEG_INFINITY, 0.0, 0.0], 1.0),
        ),
        // finite in double, but |offset| overflows (infinite in float)
        ("extent overflows", sphere([1e300, 1e300, 0.0], 1.0)),
    ]
}

/// One bad ellipsoid per way to be bad.
fn bad_ellipsoids() -> Vec<(&'static str, dqrrt_ellipsoid)> {
    let ok = far_ellipsoid();
    let with_axes = |a: [f64; 3]| dqrrt_ellipsoid { semi_axes: a, ..ok };
    let with_q = |q: [f64; 4]| dqrrt_ellipsoid {
        orientation: q,
        ..ok
    };
    vec![
        ("semi-axis 0", with_axes([6.0, 0.0, 2.0])),
        ("semi-axis negative", with_axes([6.0, 3.0, -2.0])),
        ("semi-axis NaN", with_axes([f64::NAN, 3.0, 2.0])),
        ("semi-axis infinite", with_axes([6.0, f64::INFINITY, 2.0])),
        (
            "center NaN",
            dqrrt_ellipsoid {
                center: [80.0, f64::NAN, 80.0],
                ..ok
            },
        ),
        ("orientation zero", with_q([0.0; 4])),
        ("orientation NaN", with_q([f64::NAN, 0.0, 0.0, 0.0])),
        (
            "orientation infinite",
            with_q([1.0, f64::INFINITY, 0.0, 0.0]),
        ),
        ("orientation too small", with_q([1e-200, 0.0, 0.0, 0.0])),
    ]
}

fn body_and_ellipsoid_errors_add_nothing<A: Api>() {
    use dqrrt_config_field as F;
    let c = shape_config(2, 2);
    let mut b = Block::new(unsafe { A::size_for(&A::config(&c)) }, 0);
    let p = init_in::<A>(&mut b, &c);
    let good = A::sphere(&small_body()[1]);
    let e = A::ellipsoid(&far_ellipsoid());
    unsafe {
        assert_eq!(A::add_body_spheres(p, null(), 1), S::NullPointer);
        assert_eq!(A::add_keep_out_ellipsoids(p, null(), 1), S::NullPointer);
        for (what, bad) in bad_body_spheres() {
            // a valid sphere followed by a bad one: neither is added
            let pair = [good, A::sphere(&bad)];
            assert_eq!(
                A::add_body_spheres(p, pair.as_ptr(), 2),
                S::InvalidConfig,
                "{}: {what}",
                A::NAME
            );
            assert_eq!(field_of::<A>(p), F::Body, "{}: {what}", A::NAME);
        }
        for (what, bad) in bad_ellipsoids() {
            let pair = [e, A::ellipsoid(&bad)];
            assert_eq!(
                A::add_keep_out_ellipsoids(p, pair.as_ptr(), 2),
                S::InvalidConfig,
                "{}: {what}",
                A::NAME
            );
            assert_eq!(field_of::<A>(p), F::Ellipsoid, "{}: {what}", A::NAME);
        }
        let three = [good; 3];
        assert_eq!(
            A::add_body_spheres(p, three.as_ptr(), 3),
            S::CapacityReached
        );
        let three = [e; 3];
        assert_eq!(
            A::add_keep_out_ellipsoids(p, three.as_ptr(), 3),
            S::CapacityReached
        );
        // nothing was added by the failures: both slots of each are free
        let two = [good; 2];
        assert_eq!(A::add_body_spheres(p, two.as_ptr(), 2), S::Ok);
        assert_eq!(field_of::<A>(p), F::None);
        assert_eq!(A::add_body_spheres(p, two.as_ptr(), 1), S::CapacityReached);
        let two = [e; 2];
        assert_eq!(A::add_keep_out_ellipsoids(p, two.as_ptr(), 2), S::Ok);
        assert_eq!(
            A::add_keep_out_ellipsoids(p, two.as_ptr(), 1),
            S::CapacityReached
        );
        // and the planner built from them plans
        let z = A::sphere(&middle_zone());
        assert_eq!(A::add_keep_out(p, &z, 1), S::Ok);
        let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
        assert_eq!(A::set_start_goal(p, &s, &g, &t), S::Ok);
        assert_eq!(A::run(p, 10, null_mut()), S::Ok);
    }
    assert_eq!(A::parts(&progress::<A>(p)).0, 10);
}

/// A planner of the test problem with the small body, the middle zone and
/// a far ellipsoid, with room for one more body sphere and ellipsoid.
fn ready_body<A: Api>(b: &mut Block) -> *mut A::Planner {
    let p = init_in::<A>(b, &shape_config(3, 2));
    let body = small_body().map(|s| A::sphere(&s));
    let (z, e) = (A::sphere(&middle_zone()), A::ellipsoid(&far_ellipsoid()));
    let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
    unsafe {
        assert_eq!(A::add_keep_out(p, &z, 1), S::Ok);
        assert_eq!(A::add_body_spheres(p, body.as_ptr(), 2), S::Ok);
        assert_eq!(A::add_keep_out_ellipsoids(p, &e, 1), S::Ok);
        assert_eq!(A::set_start_goal(p, &s, &g, &t), S::Ok);
    }
    p
}

fn body_block<A: Api>() -> Block {
    Block::new(unsafe { A::size_for(&A::config(&shape_config(3, 2))) }, 0)
}

/// What a failing call is, what it must return and name, and the call.
type Case<'a> = (&'static str, S, dqrrt_config_field, Box<dyn Fn() -> S + 'a>);

fn shapes_that_collide_at_the_ends_change_nothing<A: Api>() {
    use dqrrt_config_field as F;
    let mut b = body_block::<A>();
    let p = ready_body::<A>(&mut b);
    let mut pr = A::Progress::default();
    let mut rounds = 0;
    while !A::parts(&pr).3 && rounds < 40 {
        unsafe { assert_eq!(A::run(p, 100, &mut pr), S::Ok) };
        rounds += 1;
    }
    assert!(A::parts(&pr).3, "{}: the body problem is solved", A::NAME);
    let before = progress::<A>(p);
    let path_before = path::<A>(p);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // at the start (identity) this body sphere lies in the middle zone; at
    // the goal (a quarter turn about z) the other one does
    let over_start = A::sphere(&sphere([25.0, 25.0, 22.0], 1.0));
    let over_goal = A::sphere(&sphere([-30.0, 30.0, -30.0], 1.0));
    let around_goal = A::ellipsoid(&ellipsoid(
        [60.0, 61.0, 60.0],
        [3.0, 2.0, 1.5],
        [h, 0.0, h, 0.0],
    ));
    let around_start = A::ellipsoid(&ellipsoid(
        [5.0, 5.0, 8.0],
        [2.0, 2.0, 2.0],
        [1.0, 0.0, 0.0, 0.0],
    ));
    let bad = A::sphere(&sphere([0.0; 3], -1.0));
    let bad_e = A::ellipsoid(&ellipsoid([0.0; 3], [1.0; 3], [0.0; 4]));
    let cases: Vec<Case<'_>> = vec![
        (
            "body sphere over the start",
            S::StartInCollision,
            F::Start,
            Box::new(move || unsafe { A::add_body_spheres(p, &over_start, 1) }),
        ),
        (
            "body sphere over the goal",
            S::GoalInCollision,
            F::Goal,
            Box::new(move || unsafe { A::add_body_spheres(p, &over_goal, 1) }),
        ),
        (
            "ellipsoid around the goal",
            S::GoalInCollision,
            F::Goal,
            Box::new(move || unsafe { A::add_keep_out_ellipsoids(p, &around_goal, 1) }),
        ),
        (
            "ellipsoid over the start's body",
            S::StartInCollision,
            F::Start,
            Box::new(move || unsafe { A::add_keep_out_ellipsoids(p, &around_start, 1) }),
        ),
        (
            "bad body sphere",
            S::InvalidConfig,
            F::Body,
            Box::new(move || unsafe { A::add_body_spheres(p, &bad, 1) }),
        ),
        (
            "bad ellipsoid",
            S::InvalidConfig,
            F::Ellipsoid,
            Box::new(move || unsafe { A::add_keep_out_ellipsoids(p, &bad_e, 1) }),
        ),
        (
            "two body spheres, room for one",
            S::CapacityReached,
            F::Ellipsoid,
            Box::new(move || unsafe { A::add_body_spheres(p, [over_start; 2].as_ptr(), 2) }),
        ),
        // the bus (2 m) meets the zone where the point would not
        (
            "start whose body meets the zone",
            S::StartInCollision,
            F::Start,
            Box::new(move || {
                let s = A::pose(&pose([30.0, 30.0, 39.5], IDENTITY));
                let (g, t) = (A::pose(&goal()), A::tol(&tolerance()));
                unsafe { A::set_start_goal(p, &s, &g, &t) }
            }),
        ),
        (
            "goal whose wing meets the zone",
            S::GoalInCollision,
            F::Goal,
            Box::new(move || {
                // a quarter turn about z puts the wing at -x: 8.25 m from the
                // zone's centre where the point is 8.5 m away
                let g = A::pose(&pose([41.0, 30.0, 30.0], [h, 0.0, 0.0, h]));
                let (s, t) = (A::pose(&start()), A::tol(&tolerance()));
                unsafe { A::set_start_goal(p, &s, &g, &t) }
            }),
        ),
    ];
    for (what, status, field, call) in cases {
        assert_eq!(call(), status, "{}: {what}", A::NAME);
        // CAPACITY_REACHED leaves the last error field as it was
        assert_eq!(field_of::<A>(p), field, "{}: {what}", A::NAME);
        assert_eq!(
            progress::<A>(p),
            before,
            "{}: {what} changed the planner",
            A::NAME
        );
        assert_eq!(
            path::<A>(p),
            path_before,
            "{}: {what} changed the path",
            A::NAME
        );
    }
    // the planner goes on where it was
    unsafe { assert_eq!(A::run(p, 1, null_mut()), S::Ok) };
    assert_eq!(A::parts(&progress::<A>(p)).0, A::parts(&before).0 + 1);
    // the point chaser may start where the body may not
    let mut pb = Block::new(A::size(300, 4), 0);
    let q = ready::<A>(&mut pb, &base_config());
    let s = A::pose(&pose([30.0, 30.0, 39.5], IDENTITY));
    let (g, t) = (A::pose(&goal()), A::tol(&tolerance()));
    unsafe { assert_eq!(A::set_start_goal(q, &s, &g, &t), S::Ok) };
    // a harmless shape rebuilds the body planner from the start
    let wing = A::sphere(&sphere([0.0, -3.0, 0.0], 0.5));
    unsafe { assert_eq!(A::add_body_spheres(p, &wing, 1), S::Ok) };
    assert_eq!(field_of::<A>(p), F::None);
    let (it, nodes, _, _, _, _) = A::parts(&progress::<A>(p));
    assert_eq!((it, nodes), (0, 1));
}

fn body_blocks_are_checked_like_point_blocks<A: Api>() {
    let mut b = body_block::<A>();
    let p = ready_body::<A>(&mut b);
    let mut first = A::Progress::default();
    unsafe { assert_eq!(A::run(p, 1500, &mut first), S::Ok) };
    // reset repeats the run bit for bit
    let bits = |v: &[A::Pose]| v.iter().map(A::pose_bits).collect::<Vec<_>>();
    let path1 = if A::parts(&first).3 {
        bits(&path::<A>(p))
    } else {
        Vec::new()
    };
    unsafe { assert_eq!(A::reset(p), S::Ok) };
    assert_eq!(A::parts(&progress::<A>(p)).1, 1);
    let mut again = A::Progress::default();
    unsafe { assert_eq!(A::run(p, 1500, &mut again), S::Ok) };
    assert_eq!(again, first);
    if !path1.is_empty() {
        assert_eq!(bits(&path::<A>(p)), path1);
    }
    // a failed init leaves it usable
    let mut bad = shape_config(3, 2);
    bad.max_step = -1.0;
    let mut q: *mut A::Planner = null_mut();
    unsafe {
        assert_eq!(
            A::init(b.ptr(0), b.len(), &A::config(&bad), &mut q),
            S::InvalidConfig
        );
        assert_eq!(
            A::init(
                b.ptr(0),
                b.len() - 8,
                &A::config(&shape_config(3, 3)),
                &mut q
            ),
            S::BufferTooSmall
        );
    }
    assert_eq!(progress::<A>(p), again, "a failed init wrote to the block");
    // the other precision's functions refuse the handle
    let mut pr64 = dqrrt_progress::default();
    let mut pr32 = dqrrt_progress_f32::default();
    let s64 = unsafe { dqrrt_planner_progress(b.ptr(0).cast(), &mut pr64) };
    let s32 = unsafe { dqrrt_planner_progress_f32(b.ptr(0).cast(), &mut pr32) };
    match A::NAME {
        "f64" => assert_eq!((s64, s32), (S::Ok, S::NotInitialized)),
        _ => assert_eq!((s64, s32), (S::NotInitialized, S::Ok)),
    }
    // a byte copy is refused
    let mut copy = body_block::<A>();
    unsafe {
        std::ptr::copy_nonoverlapping(b.ptr(0).cast::<u8>(), copy.ptr(0).cast::<u8>(), b.len());
    }
    let moved = copy.ptr(0).cast::<A::Planner>();
    let body = A::sphere(&small_body()[1]);
    let mut n = 0usize;
    unsafe {
        assert_eq!(A::run(moved, 1, null_mut()), S::MemoryMoved);
        assert_eq!(A::add_body_spheres(moved, &body, 1), S::MemoryMoved);
        assert_eq!(A::path(moved, null_mut(), 0, &mut n), S::MemoryMoved);
        assert_eq!(A::deinit(moved), S::MemoryMoved);
    }
    // after deinit nothing works, and the memory makes a point block again
    let e = A::ellipsoid(&far_ellipsoid());
    unsafe {
        assert_eq!(A::deinit(p), S::Ok);
        assert_eq!(A::run(p, 1, null_mut()), S::NotInitialized);
        assert_eq!(A::add_body_spheres(p, &body, 1), S::NotInitialized);
        assert_eq!(A::add_keep_out_ellipsoids(p, &e, 1), S::NotInitialized);
    }
    let q = ready::<A>(&mut b, &base_config());
    unsafe { assert_eq!(A::add_body_spheres(q, &body, 1), S::CapacityReached) };
    // calls on memory that was never a planner
    for fill in [0u8, 0xAB] {
        let mut never = Block::new(
            unsafe { A::size_for(&A::config(&shape_config(3, 2))) },
            fill,
        );
        let h = never.ptr(0).cast::<A::Planner>();
        unsafe {
            assert_eq!(A::add_body_spheres(h, &body, 1), S::NotInitialized);
            assert_eq!(A::add_keep_out_ellipsoids(h, &e, 1), S::NotInitialized);
        }
    }
}
