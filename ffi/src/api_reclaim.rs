//! The slot-reuse switches of a planner, both precisions:
//! `dqrrt_planner_set_pruning` and `dqrrt_planner_set_reclaim` (and their
//! `_f32` twins), the C side of `Planner::set_pruning` and
//! `Planner::set_reclaim`. Both are on from `dqrrt_planner_init`; a switch
//! is kept in the block's header and applies to the planner at once (when
//! there is one) and to every planner the block builds later
//! (`dqrrt_planner_set_start_goal`, and the calls that add shapes to a
//! ready planner), so it holds until it is switched again or the block is
//! released.

use crate::block::{Inner, Kind};
use crate::handle::{Block, header};
use crate::precision::{F32, F64, Precision};
use crate::types::*;

/// Which switch.
#[derive(Clone, Copy)]
enum Switch {
    Prune,
    Reclaim,
}

/// Sets one switch on the block at `h`.
///
/// # Safety
/// As `dqrrt_planner_add_keep_out`: `h` is NULL or a handle of this
/// precision that no other call uses at the same time.
unsafe fn set<P: Precision>(h: *mut u8, which: Switch, on: bool) -> dqrrt_status {
    // SAFETY: forwarded contract.
    match unsafe { header::<P>(h) } {
        Ok(Block::Point(i)) => set_on::<P, _>(i, which, on),
        Ok(Block::Body(i)) => set_on::<P, _>(i, which, on),
        Err(s) => s,
    }
}

fn set_on<P: Precision, K: Kind<P>>(
    inner: &mut Inner<P, K>,
    which: Switch,
    on: bool,
) -> dqrrt_status {
    match which {
        Switch::Prune => inner.prune = on,
        Switch::Reclaim => inner.reclaim = on,
    }
    if let Some(mut p) = K::live_mut(&mut inner.planner) {
        p.set_memory(inner.prune, inner.reclaim);
    }
    dqrrt_status::Ok
}

/// Turns pruning on or off (on from init): once a path exists, each
/// iteration removes a few nodes that cannot lie on a cheaper path
/// (cost-to-come plus the lower bound to the goal region at least the best
/// cost), freeing their slots for new nodes, so a full arena keeps
/// improving. Off, the tree only grows. Any state after init; it applies to
/// the current planner and to every one the block builds later. Errors:
/// `NULL_POINTER`, `NOT_INITIALIZED`, `MEMORY_MOVED`. Work: O(1).
///
/// # Safety
/// `p` is NULL or a handle from `dqrrt_planner_init` that no other call
/// uses at the same time.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_pruning(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::Prune, on) }
}

/// Turns reclaiming on or off (on from init): while no path exists and the
/// arena is full, each iteration removes one leaf (the least promising of a
/// few, never one of the path) before it extends, so that the tree keeps
/// exploring instead of only rewiring. As `dqrrt_planner_set_pruning`
/// otherwise.
///
/// # Safety
/// As `dqrrt_planner_set_pruning`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_reclaim(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::Reclaim, on) }
}

/// Float twin of `dqrrt_planner_set_pruning`.
///
/// # Safety
/// As `dqrrt_planner_set_pruning`, with a `dqrrt_planner_f32` handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_pruning_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::Prune, on) }
}

/// Float twin of `dqrrt_planner_set_reclaim`.
///
/// # Safety
/// As `dqrrt_planner_set_reclaim`, with a `dqrrt_planner_f32` handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_reclaim_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::Reclaim, on) }
}
