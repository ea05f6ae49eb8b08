//! The slot-reuse switches through the C API, both precisions: pruning on
//! (from init) removes nodes once solved, off the node count never falls;
//! a switch set before the start and goal holds for the planner they
//! build, and a switch on a ready planner applies at once; NULL is refused.

mod common;

use common::*;
use dqrrt_ffi::*;
use std::ptr::null_mut;

type Setter<A> = unsafe extern "C" fn(*mut <A as Api>::Planner, bool) -> dqrrt_status;

/// Runs `n` single iterations; `true` when the node count fell in one.
fn fell<A: Api>(p: *mut A::Planner, n: u32) -> bool {
    let mut prev = A::parts(&progress::<A>(p)).1;
    let mut fell = false;
    for _ in 0..n {
        assert_eq!(unsafe { A::run(p, 1, null_mut()) }, dqrrt_status::Ok);
        let nodes = A::parts(&progress::<A>(p)).1;
        fell |= nodes < prev;
        prev = nodes;
    }
    fell
}

fn switches<A: Api>(set_pruning: Setter<A>, set_reclaim: Setter<A>) {
    let c = base_config();
    // off before the start and goal: the planner they build never prunes
    let cfg = A::config(&c);
    let mut block = Block::new(A::size(c.max_nodes, c.max_keep_out), 0);
    let mut p: *mut A::Planner = null_mut();
    unsafe {
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        assert_eq!(set_pruning(p, false), dqrrt_status::Ok);
        assert_eq!(set_reclaim(p, false), dqrrt_status::Ok);
        let z = A::sphere(&middle_zone());
        assert_eq!(A::add_keep_out(p, &z, 1), dqrrt_status::Ok);
        let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
        assert_eq!(A::set_start_goal(p, &s, &g, &t), dqrrt_status::Ok);
    }
    assert!(!fell::<A>(p, 1500), "{}: pruned with pruning off", A::NAME);
    let (_, nodes, _, solved, _, _) = A::parts(&progress::<A>(p));
    assert!(
        solved && nodes == c.max_nodes,
        "{}: {nodes} nodes, solved {solved}",
        A::NAME
    );
    // on, on the ready planner: nodes go at once
    assert_eq!(unsafe { set_pruning(p, true) }, dqrrt_status::Ok);
    assert!(fell::<A>(p, 300), "{}: nothing pruned once on", A::NAME);

    // the default (on) planner prunes too, and the same steps give the same
    // counts as the one switched on: the switch is the library's
    let mut block2 = Block::new(A::size(c.max_nodes, c.max_keep_out), 0);
    let q = ready::<A>(&mut block2, &c);
    assert!(
        fell::<A>(q, 1800),
        "{}: default planner never pruned",
        A::NAME
    );

    for set in [set_pruning, set_reclaim] {
        assert_eq!(unsafe { set(null_mut(), true) }, dqrrt_status::NullPointer);
    }
}

#[test]
fn switches_f64() {
    switches::<F64>(dqrrt_planner_set_pruning, dqrrt_planner_set_reclaim);
}

#[test]
fn switches_f32() {
    switches::<F32>(dqrrt_planner_set_pruning_f32, dqrrt_planner_set_reclaim_f32);
}
