//! The C API's status codes, called from Rust: NULL, short and misaligned
//! memory and buffers, every bad configuration field, calls before init,
//! in the wrong state, after reset and after deinit, a moved block, and the
//! rule that an error leaves the planner as it was. Every test runs in both
//! precisions.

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
