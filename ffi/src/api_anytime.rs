//! The anytime switches of a planner, both precisions:
//! `dqrrt_planner_set_informed_sampling`, `dqrrt_planner_set_goal_edge` and
//! `dqrrt_planner_set_ancestor_shortcut`, `dqrrt_planner_set_k_nearest`
//! (and their `_f32` twins), the C side of `Planner::set_informed_sampling`,
//! `Planner::set_goal_edge`, `Planner::set_ancestor_shortcut` and
//! `Planner::set_k_nearest`. All are on from `dqrrt_planner_init`,
//! as in the library; a switch is kept in the block's header and applies to
//! the planner at once (when there is one) and to every planner the block
//! builds later (`dqrrt_planner_set_start_goal`, and the calls that add
//! shapes to a ready planner); `dqrrt_planner_reset` keeps it, so it holds
//! until it is switched again or the block is released.
//!
//! The edge cost (`dqrrt_planner_set_cost`, the C side of
//! `Planner::set_cost`) is kept the same way; changing it on a ready
//! planner restarts the tree (the library's `set_cost` resets), since the
//! tree's costs are sums of the old edge costs.

use crate::block::{Inner, Kind};
use crate::handle::{Block, header};
use crate::precision::{F32, F64, Precision};
use crate::types::*;

/// What an edge costs, the values of `dqrrt_planner_set_cost`'s `cost`.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(non_camel_case_types)]
pub enum dqrrt_cost {
    /// The metric between the edge's end poses,
    /// `w_t |dt| + w_r acos|q1.q2|` (the default).
    Chord = 0,
    /// `w_t` times the translation's arc length along the flown motion
    /// (the helix of a screw edge, the line of a decoupled one) plus the
    /// same rotation term.
    Motion = 1,
}

/// The anytime switches and the edge cost a block keeps for its planners.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Switches {
    pub informed: bool,
    pub goal_edge: bool,
    pub ancestors: bool,
    pub k_nearest: bool,
    pub cost: dqrrt::Cost,
}

impl Switches {
    /// The library's defaults: every anytime step runs, chord cost.
    pub const ON: Self = Self {
        informed: true,
        goal_edge: true,
        ancestors: true,
        k_nearest: true,
        cost: dqrrt::Cost::Chord,
    };
}

/// Which switch.
#[derive(Clone, Copy)]
enum Switch {
    Informed,
    GoalEdge,
    Ancestors,
    KNearest,
    Cost(dqrrt::Cost),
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
        Switch::Informed => inner.anytime.informed = on,
        Switch::GoalEdge => inner.anytime.goal_edge = on,
        Switch::Ancestors => inner.anytime.ancestors = on,
        Switch::KNearest => inner.anytime.k_nearest = on,
        Switch::Cost(c) => inner.anytime.cost = c,
    }
    if let Some(mut p) = K::live_mut(&mut inner.planner) {
        p.set_anytime(inner.anytime);
    }
    dqrrt_status::Ok
}

/// Turns informed sampling on or off (on from init): once a path exists,
/// each iteration draws its target from the poses that could lie on a
/// cheaper path (the informed set of the best cost) instead of the whole
/// bounds. Off, the targets are drawn as before the first path. Any state
/// after init; it applies to the current planner and to every one the
/// block builds later, and `dqrrt_planner_reset` keeps it. Errors:
/// `NULL_POINTER`, `NOT_INITIALIZED`, `MEMORY_MOVED`. Work: O(1).
///
/// # Safety
/// `p` is NULL or a handle from `dqrrt_planner_init` that no other call
/// uses at the same time.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_informed_sampling(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::Informed, on) }
}

/// Turns the goal edge on or off (on from init): a new node (and the
/// start, in the first iteration) whose cost plus its distance to the goal
/// region beats the best cost also tries the edge to the nearest pose of
/// the goal region, and adds it when free. As `dqrrt_planner_set_informed_sampling` otherwise.
///
/// # Safety
/// As `dqrrt_planner_set_informed_sampling`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_goal_edge(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::GoalEdge, on) }
}

/// Turns the ancestor shortcut on or off (on from init): a new node is
/// hung on its parent's parent when that edge is free and cheaper. As
/// `dqrrt_planner_set_informed_sampling` otherwise.
///
/// # Safety
/// As `dqrrt_planner_set_informed_sampling`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_ancestor_shortcut(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::Ancestors, on) }
}

/// Turns the k-nearest neighbour cap on or off (on from init): each
/// iteration considers at most `ceil(K_RRT ln n)` neighbours (never more
/// than the configuration's `max_neighbours`), the k-nearest RRT* rule. Off,
/// up to `max_neighbours` within the rewire radius. As
/// `dqrrt_planner_set_informed_sampling` otherwise.
///
/// # Safety
/// As `dqrrt_planner_set_informed_sampling`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_k_nearest(
    p: *mut dqrrt_planner,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F64>(p.cast(), Switch::KNearest, on) }
}

/// Float twin of `dqrrt_planner_set_k_nearest`.
///
/// # Safety
/// As `dqrrt_planner_set_k_nearest`, with a `dqrrt_planner_f32` handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_k_nearest_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::KNearest, on) }
}

/// Float twin of `dqrrt_planner_set_informed_sampling`.
///
/// # Safety
/// As `dqrrt_planner_set_informed_sampling`, with a `dqrrt_planner_f32`
/// handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_informed_sampling_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::Informed, on) }
}

/// Float twin of `dqrrt_planner_set_goal_edge`.
///
/// # Safety
/// As `dqrrt_planner_set_goal_edge`, with a `dqrrt_planner_f32` handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_goal_edge_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::GoalEdge, on) }
}

/// Float twin of `dqrrt_planner_set_ancestor_shortcut`.
///
/// # Safety
/// As `dqrrt_planner_set_ancestor_shortcut`, with a `dqrrt_planner_f32`
/// handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_ancestor_shortcut_f32(
    p: *mut dqrrt_planner_f32,
    on: bool,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { set::<F32>(p.cast(), Switch::Ancestors, on) }
}

/// The library's cost for a C value; `None` for an unknown one.
fn cost_of(cost: u32) -> Option<dqrrt::Cost> {
    match cost {
        x if x == dqrrt_cost::Chord as u32 => Some(dqrrt::Cost::Chord),
        x if x == dqrrt_cost::Motion as u32 => Some(dqrrt::Cost::Motion),
        _ => None,
    }
}

/// Sets the edge cost (`cost` a `dqrrt_cost` value; `DQRRT_COST_CHORD`
/// from init). Any state after init; it applies to every planner the block
/// builds later and is kept across `dqrrt_planner_reset`. A different cost
/// on a ready planner restarts its tree from the seed (as
/// `dqrrt_planner_reset`): set it before the first run. Errors:
/// `NULL_POINTER`, `NOT_INITIALIZED`, `MEMORY_MOVED`, `INVALID_ARGUMENT`
/// (an unknown `cost`; nothing changes). Work: O(1), plus the reset when
/// the cost changes on a ready planner.
///
/// # Safety
/// As `dqrrt_planner_set_informed_sampling`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_cost(p: *mut dqrrt_planner, cost: u32) -> dqrrt_status {
    let Some(c) = cost_of(cost) else {
        // the handle's errors first, as every call reports them
        // SAFETY: forwarded contract.
        return match unsafe { header::<F64>(p.cast()) } {
            Ok(_) => dqrrt_status::InvalidArgument,
            Err(s) => s,
        };
    };
    // SAFETY: forwarded contract; the switch's bool is unused.
    unsafe { set::<F64>(p.cast(), Switch::Cost(c), true) }
}

/// Float twin of `dqrrt_planner_set_cost`.
///
/// # Safety
/// As `dqrrt_planner_set_cost`, with a `dqrrt_planner_f32` handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_cost_f32(
    p: *mut dqrrt_planner_f32,
    cost: u32,
) -> dqrrt_status {
    let Some(c) = cost_of(cost) else {
        // SAFETY: forwarded contract.
        return match unsafe { header::<F32>(p.cast()) } {
            Ok(_) => dqrrt_status::InvalidArgument,
            Err(s) => s,
        };
    };
    // SAFETY: forwarded contract; the switch's bool is unused.
    unsafe { set::<F32>(p.cast(), Switch::Cost(c), true) }
}
