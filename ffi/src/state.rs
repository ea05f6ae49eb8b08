//! What each exported call does to a planner, as a state machine: the
//! configuration calls before a block exists, init, then the states
//! `CONFIGURED` and `READY` and the calls allowed in each.
//!
//! # States
//! `CONFIGURED` (after init: zones may be added, start/goal may be set) and
//! `READY` (start and goal set: run, read, reset). Adding zones or setting
//! start/goal in `READY` rebuilds the planner (the tree restarts from the
//! seed). Every failing call changes nothing but the last-error field.

use crate::block::{self, Inner, block_align, layout};
use crate::handle::{check_ptr, header, header_ref, read_in};
use crate::index::FfiIndex;
use crate::precision::Precision;
use crate::settings::{Ends, RawConfig, settings};
use crate::types::{K, dqrrt_config_field as Field, dqrrt_status as Status};
use core::mem::{align_of, size_of};
use core::ptr;
use dqrrt::{PathError, Planner, Pose};

/// State: after init.
const CONFIGURED: u32 = 1;
/// State: start and goal set.
const READY: u32 = 2;

/// `Ok(())` as a status.
#[inline]
fn status(r: Result<(), Status>) -> Status {
    match r {
        Ok(()) => Status::Ok,
        Err(s) => s,
    }
}

/// `dqrrt_config_check`.
///
/// # Safety
/// `cfg` NULL or readable; `field_out` NULL or writable.
pub(crate) unsafe fn config_check<P: Precision>(
    cfg: *const P::Config,
    field_out: *mut Field,
) -> Status {
    if let Err(s) = check_ptr(field_out) {
        return s;
    }
    // SAFETY: forwarded contract.
    let c = match unsafe { read_in(cfg) } {
        Ok(c) => c,
        Err(s) => return s,
    };
    let raw = P::config_in(&c);
    let (st, f) = match settings(&raw) {
        Ok(s) => match layout::<P>(s.max_nodes, s.max_keep_out) {
            Ok(_) => {
                match <P::Index as FfiIndex<P::R>>::validate(&s.bounds, &s.config, s.max_nodes) {
                    Ok(()) => (Status::Ok, Field::None),
                    Err(_) => (Status::InvalidConfig, Field::Index),
                }
            }
            Err(f) => (Status::InvalidConfig, f),
        },
        Err(f) => (Status::InvalidConfig, f),
    };
    // SAFETY: checked non-NULL and aligned; writable by the contract.
    unsafe { field_out.write(f) };
    st
}

/// `dqrrt_config_default`.
///
/// # Safety
/// `out` NULL or writable.
pub(crate) unsafe fn config_default<P: Precision>(out: *mut P::Config) -> Status {
    if let Err(s) = check_ptr(out) {
        return s;
    }
    // SAFETY: checked non-NULL and aligned; writable by the contract.
    unsafe { out.write(P::config_out(&RawConfig::defaults())) };
    Status::Ok
}

/// `dqrrt_planner_init`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn init<P: Precision>(
    mem: *mut u8,
    len: usize,
    cfg: *const P::Config,
    out: *mut *mut u8,
) -> Status {
    if mem.is_null() || out.is_null() || cfg.is_null() {
        return Status::NullPointer;
    }
    if !out.is_aligned() || !(mem as usize).is_multiple_of(block_align::<P>()) {
        return Status::BadAlignment;
    }
    // SAFETY: forwarded contract.
    let c = match unsafe { read_in(cfg) } {
        Ok(c) => c,
        Err(s) => return s,
    };
    let s = match settings(&P::config_in(&c)) {
        Ok(s) => s,
        Err(_) => return Status::InvalidConfig,
    };
    let lay = match layout::<P>(s.max_nodes, s.max_keep_out) {
        Ok(l) => l,
        Err(_) => return Status::InvalidConfig,
    };
    if len < lay.total {
        return Status::BufferTooSmall;
    }
    if <P::Index as FfiIndex<P::R>>::validate(&s.bounds, &s.config, s.max_nodes).is_err() {
        return Status::InvalidConfig;
    }
    // From here on the call succeeds; nothing above wrote to the block (a
    // live planner in it is untouched by a failed init).
    // SAFETY: `mem` is valid for `len >= lay.total` writable bytes (the
    // contract) and aligned to `block_align` (checked), `lay` is the layout
    // of these settings; `out` was checked.
    unsafe {
        block::create::<P>(mem, lay, s, CONFIGURED);
        out.write(mem);
    }
    Status::Ok
}

/// Validates then (re)builds the planner over the block.
///
/// # Safety
/// `base` is the block pointer of `inner` (checked by `handle::header`),
/// and `zone_count + extra <= max_keep_out` zones have been written.
unsafe fn rebuild<P: Precision>(
    inner: &mut Inner<P>,
    base: *mut u8,
    extra: usize,
    ends: Ends<P::R>,
) -> Result<(), Status> {
    // SAFETY: forwarded.
    let zones = unsafe { inner.zones(base, extra) };
    if let Err((st, f)) = inner.settings.check(zones, &ends) {
        inner.last_field = f;
        return Err(st);
    }
    // SAFETY: forwarded; the planner's slices are the only ones alive (the
    // zones are not among the regions).
    let regions = unsafe { inner.take_regions(base) };
    let s = &inner.settings;
    let built = <P::Index as FfiIndex<P::R>>::over(regions.index, &s.config, s.max_nodes)
        .and_then(|index| Planner::new(s.problem(zones, &ends), s.config, regions.nodes, index));
    match built {
        Ok(mut p) => {
            // many zones: each iteration reads a slab of them (same plan)
            p.order_zones(regions.order);
            inner.planner = Some(p);
            inner.ends = Some(ends);
            inner.zone_count = inner.zone_count.saturating_add(extra as u32);
            inner.state = READY;
            inner.last_field = Field::None;
            Ok(())
        }
        Err(e) => {
            // Unreachable: `Settings::check` made the same checks; only the
            // capacity (checked by init) and the index setup (checked by
            // init through `FfiIndex::validate`) differ. Report it and fall
            // back to CONFIGURED (the old tree is gone).
            let (st, f) = s.name(e, &ends);
            inner.state = CONFIGURED;
            inner.ends = None;
            inner.last_field = f;
            Err(st)
        }
    }
}

/// `dqrrt_planner_add_keep_out`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn add_keep_out<P: Precision>(
    h: *mut u8,
    zones: *const P::Sphere,
    n: usize,
) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if n == 0 {
        return Status::Ok;
    }
    if let Err(s) = check_ptr(zones) {
        return s;
    }
    let count = inner.zone_count as usize;
    if count.saturating_add(n) > inner.settings.max_keep_out as usize {
        return Status::CapacityReached;
    }
    // Copy the new zones behind the stored ones: slots the planner does not
    // see (it borrows only the first `count`), so nothing changes until the
    // count is raised.
    let mut any_invalid = false;
    for i in 0..n {
        // SAFETY: `zones` points to `n` readable spheres (contract), `i < n`;
        // spheres are plain numbers.
        let c = unsafe { ptr::read(zones.add(i)) };
        let z = P::sphere_in(&c);
        any_invalid |= !z.is_valid();
        // SAFETY: `h` is the block pointer (checked by `header`), and
        // `zone_count = count <= count + i < max_keep_out` (checked above).
        unsafe { inner.put_zone(h, count + i, z) };
    }
    if any_invalid {
        inner.last_field = Field::KeepOut;
        return Status::InvalidConfig;
    }
    match inner.ends {
        Some(ends) => {
            // SAFETY: `h` is the block pointer; `count + n` zones written.
            status(unsafe { rebuild(inner, h, n, ends) })
        }
        None => {
            inner.zone_count = (count + n) as u32;
            inner.last_field = Field::None;
            Status::Ok
        }
    }
}

/// `dqrrt_planner_set_start_goal`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn set_start_goal<P: Precision>(
    h: *mut u8,
    start: *const P::Pose,
    goal: *const P::Pose,
    tol: *const P::Tol,
) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (s, g, t) = match unsafe { (read_in(start), read_in(goal), read_in(tol)) } {
        (Ok(s), Ok(g), Ok(t)) => (s, g, t),
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
    };
    let ends = Ends {
        start: P::pose_in(&s),
        goal: P::pose_in(&g),
        tol: P::tol_in(&t),
    };
    // SAFETY: `h` is the block pointer; `zone_count` zones written.
    status(unsafe { rebuild(inner, h, 0, ends) })
}

/// The planner, or `WrongState` before start/goal.
fn ready<P: Precision>(inner: &Inner<P>) -> Result<&Planner<'static, P::R, P::Index, K>, Status> {
    match (&inner.planner, inner.state) {
        (Some(p), READY) => Ok(p),
        _ => Err(Status::WrongState),
    }
}

fn progress_of<P: Precision>(p: &Planner<'static, P::R, P::Index, K>) -> P::Progress {
    P::progress_out(&p.progress(), p.first_solution_iteration())
}

/// `dqrrt_planner_run`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn run<P: Precision>(
    h: *mut u8,
    iterations: u32,
    progress_out: *mut P::Progress,
) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if !progress_out.is_null() && !progress_out.is_aligned() {
        return Status::BadAlignment;
    }
    let p = match (&mut inner.planner, inner.state) {
        (Some(p), READY) => p,
        _ => return Status::WrongState,
    };
    p.run(iterations);
    if !progress_out.is_null() {
        // SAFETY: non-NULL, aligned (checked), writable by the contract.
        unsafe { progress_out.write(progress_of::<P>(p)) };
    }
    Status::Ok
}

/// `dqrrt_planner_progress`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn progress<P: Precision>(h: *const u8, out: *mut P::Progress) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header_ref::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if let Err(s) = check_ptr(out) {
        return s;
    }
    let p = match ready(inner) {
        Ok(p) => p,
        Err(s) => return s,
    };
    // SAFETY: checked; writable by the contract.
    unsafe { out.write(progress_of::<P>(p)) };
    Status::Ok
}

// The C pose and the Rust pose have one layout, so paths are written
// straight into the caller's buffer.
const _: () = {
    use crate::types::{dqrrt_pose, dqrrt_pose_f32};
    use core::mem::offset_of;
    assert!(size_of::<dqrrt_pose>() == size_of::<Pose<f64>>());
    assert!(align_of::<dqrrt_pose>() == align_of::<Pose<f64>>());
    assert!(offset_of!(dqrrt_pose, position) == offset_of!(Pose<f64>, translation));
    assert!(offset_of!(dqrrt_pose, orientation) == offset_of!(Pose<f64>, rotation));
    assert!(size_of::<dqrrt_pose_f32>() == size_of::<Pose<f32>>());
    assert!(align_of::<dqrrt_pose_f32>() == align_of::<Pose<f32>>());
    assert!(offset_of!(dqrrt_pose_f32, position) == offset_of!(Pose<f32>, translation));
    assert!(offset_of!(dqrrt_pose_f32, orientation) == offset_of!(Pose<f32>, rotation));
    // Vec3 is x, y, z and Quat is w, x, y, z, both #[repr(C)]: arrays of 3
    // and 4 scalars
    assert!(size_of::<dqrrt::Vec3<f64>>() == 3 * 8 && size_of::<dqrrt::Quat<f64>>() == 4 * 8);
    assert!(size_of::<dqrrt::Vec3<f32>>() == 3 * 4 && size_of::<dqrrt::Quat<f32>>() == 4 * 4);
};

/// Which path to copy.
#[derive(Clone, Copy)]
pub(crate) enum Which<R> {
    /// The tree nodes.
    Nodes,
    /// Sampled along the edges at this spacing.
    Dense(R),
}

/// `dqrrt_planner_path` and `dqrrt_planner_dense_path`.
///
/// # Safety
/// See the exported functions.
pub(crate) unsafe fn path<P: Precision>(
    h: *const u8,
    which: Which<P::R>,
    buf: *mut P::Pose,
    len: usize,
    len_out: *mut usize,
) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header_ref::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if let Err(s) = check_ptr(len_out) {
        return s;
    }
    if len > 0
        && let Err(s) = check_ptr(buf)
    {
        return s;
    }
    let p = match ready(inner) {
        Ok(p) => p,
        Err(s) => return s,
    };
    let needed = match which {
        Which::Nodes => p.path_len().ok_or(PathError::NoSolution),
        Which::Dense(spacing) => p.dense_path_len(spacing),
    };
    let needed = match needed {
        Ok(n) => n,
        Err(PathError::NoSolution) => return Status::NoSolution,
        Err(_) => return Status::InvalidArgument,
    };
    if len < needed {
        // SAFETY: checked; writable by the contract.
        unsafe { len_out.write(needed) };
        return Status::BufferTooSmall;
    }
    let out_ptr = buf as *mut Pose<P::R>;
    // SAFETY: `buf` is non-NULL and aligned (checked, `len >= needed > 0`
    // since a path holds the start) and writable for `len` poses (contract);
    // the first `needed` are set to plain numbers before the slice is made,
    // and the pose types share one layout (asserted above).
    let out = unsafe {
        ptr::write_bytes(out_ptr, 0, needed);
        core::slice::from_raw_parts_mut(out_ptr, needed)
    };
    let r = match which {
        Which::Nodes => p.path(out),
        Which::Dense(spacing) => p.dense_path(spacing, out),
    };
    match r {
        Ok(n) => {
            // SAFETY: checked; writable by the contract.
            unsafe { len_out.write(n) };
            Status::Ok
        }
        // not reached: the same planner state answered the length query
        Err(PathError::NoSolution) => Status::NoSolution,
        Err(_) => Status::InvalidArgument,
    }
}

/// `dqrrt_planner_reset`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn reset<P: Precision>(h: *mut u8) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    match (&mut inner.planner, inner.state) {
        (Some(p), READY) => {
            p.reset();
            Status::Ok
        }
        _ => Status::WrongState,
    }
}

/// `dqrrt_planner_last_error_field`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn last_error_field<P: Precision>(h: *const u8, out: *mut Field) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header_ref::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    if let Err(s) = check_ptr(out) {
        return s;
    }
    // SAFETY: checked; writable by the contract.
    unsafe { out.write(inner.last_field) };
    Status::Ok
}

/// `dqrrt_planner_deinit`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn deinit<P: Precision>(h: *mut u8) -> Status {
    // SAFETY: forwarded contract.
    let inner = match unsafe { header::<P>(h) } {
        Ok(i) => i,
        Err(s) => return s,
    };
    inner.planner = None;
    inner.ends = None;
    inner.state = 0;
    inner.magic = 0;
    Status::Ok
}
