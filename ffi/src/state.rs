//! What each exported call does to a planner, as a state machine: the
//! configuration calls before a block exists, init, then the states
//! `CONFIGURED` and `READY` and the calls allowed in each.
//!
//! # States
//! `CONFIGURED` (after init: zones, body spheres, ellipsoids and cones may
//! be added, the approach set or cleared, start/goal set) and `READY`
//! (start and goal set: run, read, reset). Adding shapes or cones, setting
//! or clearing the approach, or setting start/goal in `READY` rebuilds the
//! planner (the tree restarts from the seed). Every failing call changes
//! nothing but the last-error field.
//!
//! Each call on a planner looks up its block's kind (`handle.rs`) and runs
//! the same generic code on either header.

use crate::block::{self, Caps, Counts, Inner, Item, Kind, Shape, block_align, layout_of};
use crate::handle::{Block, BlockRef, check_ptr, header, header_ref, read_in};
use crate::index::FfiIndex;
use crate::kind::{self, LiveRef, Storage};
use crate::precision::Precision;
use crate::settings::{Ends, RawConfig, Settings, settings};
use crate::types::{dqrrt_config_field as Field, dqrrt_status as Status};
use core::mem::{align_of, size_of};
use core::ptr;
use dqrrt::{Approach, BodyWorld, ConstrainedWorld, Ellipsoid, PathError, Pose, Sphere, World};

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
        Ok(s) => match layout_of::<P>(Caps::of(&raw)) {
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

/// `dqrrt_planner_size_for`.
///
/// # Safety
/// `cfg` NULL or readable.
pub(crate) unsafe fn size_for<P: Precision>(cfg: *const P::Config) -> usize {
    // SAFETY: forwarded contract.
    match unsafe { read_in(cfg) } {
        Ok(c) => block::block_size::<P>(Caps::of(&P::config_in(&c))),
        Err(_) => 0,
    }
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
    let raw = P::config_in(&c);
    let s = match settings(&raw) {
        Ok(s) => s,
        Err(_) => return Status::InvalidConfig,
    };
    let caps = Caps::of(&raw);
    // SAFETY: forwarded, with `mem` and `out` checked.
    unsafe {
        if caps.body_block() {
            init_kind::<P, block::BodyKind>(mem, len, caps, s, out)
        } else {
            init_kind::<P, block::PointKind>(mem, len, caps, s, out)
        }
    }
}

/// The rest of init, for a block of kind `K`.
///
/// # Safety
/// As `init`; `mem` and `out` are non-NULL and aligned.
unsafe fn init_kind<P: Precision, K: Kind<P>>(
    mem: *mut u8,
    len: usize,
    caps: Caps,
    s: Settings<P::R>,
    out: *mut *mut u8,
) -> Status {
    let (lay, rooms) = match block::layout::<P, K>(caps) {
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
    // contract) and aligned to `block_align` (checked), `lay` and `rooms`
    // are the layout of these settings for kind `K`; `out` was checked.
    unsafe {
        block::create::<P, K>(mem, lay, rooms, s, CONFIGURED);
        out.write(mem);
    }
    Status::Ok
}

/// Validates then (re)builds the planner over the block, seeing `counts`
/// shapes of each region and `approach`; on success the counts and the
/// approach are the block's.
///
/// # Safety
/// `base` is the block pointer of `inner` (checked by `handle::header`),
/// and the first `counts` slots of each region (within their capacities)
/// have been written.
unsafe fn rebuild<P: Precision, K: Kind<P>>(
    inner: &mut Inner<P, K>,
    base: *mut u8,
    counts: Counts,
    approach: Option<Approach<P::R>>,
    ends: Ends<P::R>,
) -> Result<(), Status> {
    // SAFETY: forwarded.
    let (zones, shapes, cons) = unsafe {
        (
            inner.zones(base, counts.get(Shape::Zone)),
            inner.shapes(base, counts),
            inner.constraints(base, counts, approach),
        )
    };
    if let Err((st, f)) = kind::check(&inner.settings, zones, &shapes, cons, &ends) {
        inner.last_field = f;
        return Err(st);
    }
    // SAFETY: forwarded; the planner's slices are the only ones alive (the
    // zones and shapes are not among the regions).
    let regions = unsafe { inner.take_regions(base) };
    let s = &inner.settings;
    let slot = &mut inner.planner;
    let built = <P::Index as FfiIndex<P::R>>::over(regions.index, &s.config, s.max_nodes).and_then(
        |index| {
            let storage = Storage {
                nodes: regions.nodes,
                index,
                order: regions.order,
            };
            // into the block's slot (`None` since `take_regions`)
            K::build_into(slot, s, zones, &shapes, cons, &ends, storage)
        },
    );
    match built {
        Ok(()) => {
            if let Some(mut p) = K::live_mut(&mut inner.planner) {
                p.set_memory(inner.prune, inner.reclaim);
                p.set_anytime(inner.anytime);
            }
            inner.ends = Some(ends);
            inner.approach = approach;
            inner.set_counts(counts);
            inner.state = READY;
            inner.last_field = Field::None;
            Ok(())
        }
        Err(e) => {
            // Unreachable: `kind::check` made the same checks; only the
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

/// Whether the shapes of region `shape` from slot `from` up to `counts`
/// are valid, by the library's value checks: each zone and each ellipsoid,
/// the whole body (its spheres and its extent, `BodyWorld::validate`), and
/// all cones (`ConstrainedWorld::validate_constraints`, which also bounds
/// their number).
///
/// # Safety
/// As [`rebuild`].
unsafe fn new_shapes_valid<P: Precision, K: Kind<P>>(
    inner: &Inner<P, K>,
    base: *mut u8,
    shape: Shape,
    from: usize,
    counts: Counts,
) -> bool {
    // SAFETY: forwarded.
    let (zones, shapes) = unsafe {
        (
            inner.zones(base, counts.get(Shape::Zone)),
            inner.shapes(base, counts),
        )
    };
    match shape {
        Shape::Zone => zones
            .get(from..)
            .is_some_and(|z| z.iter().all(Sphere::is_valid)),
        Shape::Body => {
            let limits =
                dqrrt::Limits::new(inner.settings.bounds, inner.settings.config.edge_resolution);
            BodyWorld::new(shapes.body, &[], &[])
                .validate(&limits)
                .is_ok()
        }
        Shape::Ellipsoid => shapes
            .ellipsoids
            .get(from..)
            .is_some_and(|e| e.iter().all(Ellipsoid::is_valid)),
        Shape::KeepIn | Shape::KeepOutCone => {
            // SAFETY: forwarded; without the approach (checked when set),
            // so that only the cones are judged
            let cons = unsafe { inner.constraints(base, counts, None) };
            ConstrainedWorld::new(dqrrt::SphereWorld::new(&[]), cons)
                .validate_constraints()
                .is_ok()
        }
    }
}

/// The field that names a bad shape of region `shape`.
fn field_of_shape(shape: Shape) -> Field {
    match shape {
        Shape::Zone => Field::KeepOut,
        Shape::Body => Field::Body,
        Shape::Ellipsoid => Field::Ellipsoid,
        Shape::KeepIn => Field::KeepInInvalid,
        Shape::KeepOutCone => Field::KeepOutConeInvalid,
    }
}

/// Adds `n` shapes of region `shape` (C values at `items`, converted by
/// `convert`) to a block of kind `K`: the work of `add_keep_out`,
/// `add_body_spheres` and `add_keep_out_ellipsoids`.
///
/// # Safety
/// `h` is the block pointer of `inner` (checked by `handle::header`);
/// `items` is NULL or points to `n` readable C values.
unsafe fn add<P: Precision, K: Kind<P>, C: Copy>(
    inner: &mut Inner<P, K>,
    h: *mut u8,
    items: *const C,
    n: usize,
    shape: Shape,
    convert: impl Fn(&C) -> Item<P::R>,
) -> Status {
    if n == 0 {
        return Status::Ok;
    }
    if let Err(s) = check_ptr(items) {
        return s;
    }
    let old = inner.counts();
    let count = old.get(shape);
    if count.saturating_add(n) > inner.capacity(shape) {
        return match shape {
            // the library's own bound (`MAX_CONES`), not a capacity the
            // caller chose: its field names it
            Shape::KeepIn | Shape::KeepOutCone => {
                inner.last_field = field_of_shape(shape);
                Status::InvalidConfig
            }
            Shape::Zone | Shape::Body | Shape::Ellipsoid => Status::CapacityReached,
        };
    }
    // Copy the new shapes behind the stored ones: slots the planner does not
    // see (it borrows only the first `count`), so nothing changes until the
    // count is raised.
    for i in 0..n {
        // SAFETY: `items` points to `n` readable values (contract), `i < n`;
        // they are plain numbers.
        let c = unsafe { ptr::read(items.add(i)) };
        // SAFETY: `h` is the block pointer (checked by `header`).
        if !unsafe { inner.put(h, shape, count + i, convert(&c)) } {
            // not reached: `count + n <= capacity` was checked above
            return Status::CapacityReached;
        }
    }
    let counts = old.with(shape, count + n);
    // SAFETY: `h` is the block pointer; the first `counts` slots are written.
    if !unsafe { new_shapes_valid(inner, h, shape, count, counts) } {
        inner.last_field = field_of_shape(shape);
        return Status::InvalidConfig;
    }
    match inner.ends {
        Some(ends) => {
            let approach = inner.approach;
            // SAFETY: `h` is the block pointer; the first `counts` written.
            status(unsafe { rebuild(inner, h, counts, approach, ends) })
        }
        None => {
            inner.set_counts(counts);
            inner.last_field = Field::None;
            Status::Ok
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
    let convert = |c: &P::Sphere| Item::Sphere(P::sphere_in(c));
    // SAFETY: forwarded contract; `h` is the header's block pointer.
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => add(i, h, zones, n, Shape::Zone, convert),
            Ok(Block::Body(i)) => add(i, h, zones, n, Shape::Zone, convert),
            Err(s) => s,
        }
    }
}

/// `dqrrt_planner_add_body_spheres`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn add_body_spheres<P: Precision>(
    h: *mut u8,
    spheres: *const P::Sphere,
    n: usize,
) -> Status {
    let convert = |c: &P::Sphere| Item::Sphere(P::sphere_in(c));
    // SAFETY: forwarded contract; `h` is the header's block pointer.
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => add(i, h, spheres, n, Shape::Body, convert),
            Ok(Block::Body(i)) => add(i, h, spheres, n, Shape::Body, convert),
            Err(s) => s,
        }
    }
}

/// `dqrrt_planner_add_keep_out_ellipsoids`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn add_keep_out_ellipsoids<P: Precision>(
    h: *mut u8,
    ellipsoids: *const P::Ellipsoid,
    n: usize,
) -> Status {
    let convert = |c: &P::Ellipsoid| Item::Ellipsoid(P::ellipsoid_in(c));
    // SAFETY: forwarded contract; `h` is the header's block pointer.
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => add(i, h, ellipsoids, n, Shape::Ellipsoid, convert),
            Ok(Block::Body(i)) => add(i, h, ellipsoids, n, Shape::Ellipsoid, convert),
            Err(s) => s,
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
    let block = match unsafe { header::<P>(h) } {
        Ok(b) => b,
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
    // SAFETY: `h` is the block pointer; the stored counts are written.
    status(unsafe {
        match block {
            Block::Point(i) => rebuild(i, h, i.counts(), i.approach, ends),
            Block::Body(i) => rebuild(i, h, i.counts(), i.approach, ends),
        }
    })
}

/// `dqrrt_planner_add_keep_in_cones`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn add_keep_in_cones<P: Precision>(
    h: *mut u8,
    cones: *const P::KeepIn,
    n: usize,
) -> Status {
    let convert = |c: &P::KeepIn| Item::KeepIn(P::keep_in_in(c));
    // SAFETY: forwarded contract; `h` is the header's block pointer.
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => add(i, h, cones, n, Shape::KeepIn, convert),
            Ok(Block::Body(i)) => add(i, h, cones, n, Shape::KeepIn, convert),
            Err(s) => s,
        }
    }
}

/// `dqrrt_planner_add_keep_out_cones`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn add_keep_out_cones<P: Precision>(
    h: *mut u8,
    cones: *const P::KeepOutCone,
    n: usize,
) -> Status {
    let convert = |c: &P::KeepOutCone| Item::KeepOutCone(P::keep_out_cone_in(c));
    // SAFETY: forwarded contract; `h` is the header's block pointer.
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => add(i, h, cones, n, Shape::KeepOutCone, convert),
            Ok(Block::Body(i)) => add(i, h, cones, n, Shape::KeepOutCone, convert),
            Err(s) => s,
        }
    }
}

/// `dqrrt_planner_set_approach` (`Some`, read from `approach`) and
/// `dqrrt_planner_clear_approach` (`None`).
///
/// # Safety
/// See the exported functions; `approach` is read only for `set`.
pub(crate) unsafe fn set_approach<P: Precision>(
    h: *mut u8,
    approach: Option<*const P::Approach>,
) -> Status {
    // SAFETY: forwarded contract.
    let block = match unsafe { header::<P>(h) } {
        Ok(b) => b,
        Err(s) => return s,
    };
    let new = match approach {
        None => None,
        // SAFETY: forwarded contract.
        Some(a) => match unsafe { read_in(a) } {
            Ok(a) => Some(P::approach_in(&a)),
            Err(s) => return s,
        },
    };
    // SAFETY: `h` is the block pointer.
    unsafe {
        match block {
            Block::Point(i) => approach_on(i, h, new),
            Block::Body(i) => approach_on(i, h, new),
        }
    }
}

/// `set_approach` on a block of kind `K`: the approach's own check (no
/// cone judged), then a rebuild in `READY`.
///
/// # Safety
/// `h` is the block pointer of `inner`.
unsafe fn approach_on<P: Precision, K: Kind<P>>(
    inner: &mut Inner<P, K>,
    h: *mut u8,
    new: Option<Approach<P::R>>,
) -> Status {
    let alone = dqrrt::Constraints {
        approach: new,
        keep_in: &[],
        keep_out: &[],
    };
    if let Err(e) =
        ConstrainedWorld::new(dqrrt::SphereWorld::new(&[]), alone).validate_constraints()
    {
        inner.last_field = inner.settings.value_field(e);
        return Status::InvalidConfig;
    }
    match inner.ends {
        Some(ends) => {
            let counts = inner.counts();
            // SAFETY: `h` is the block pointer; the stored counts are written.
            status(unsafe { rebuild(inner, h, counts, new, ends) })
        }
        None => {
            inner.approach = new;
            inner.last_field = Field::None;
            Status::Ok
        }
    }
}

/// The planner, or `WrongState` before start/goal.
fn ready<P: Precision, K: Kind<P>>(inner: &Inner<P, K>) -> Result<LiveRef<'_, P>, Status> {
    match (K::live(&inner.planner), inner.state) {
        (Some(p), READY) => Ok(p),
        _ => Err(Status::WrongState),
    }
}

fn progress_of<P: Precision>(p: LiveRef<'_, P>) -> P::Progress {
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
    unsafe {
        match header::<P>(h) {
            Ok(Block::Point(i)) => run_on::<P, _>(i, iterations, progress_out),
            Ok(Block::Body(i)) => run_on::<P, _>(i, iterations, progress_out),
            Err(s) => s,
        }
    }
}

/// `run` on a block of kind `K`.
///
/// # Safety
/// `progress_out` is NULL or writable for one progress.
unsafe fn run_on<P: Precision, K: Kind<P>>(
    inner: &mut Inner<P, K>,
    iterations: u32,
    progress_out: *mut P::Progress,
) -> Status {
    if !progress_out.is_null() && !progress_out.is_aligned() {
        return Status::BadAlignment;
    }
    let mut p = match (K::live_mut(&mut inner.planner), inner.state) {
        (Some(p), READY) => p,
        _ => return Status::WrongState,
    };
    p.run(iterations);
    if !progress_out.is_null() {
        // SAFETY: non-NULL, aligned (checked), writable by the contract.
        unsafe { progress_out.write(progress_of::<P>(p.as_ref())) };
    }
    Status::Ok
}

/// `dqrrt_planner_progress`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn progress<P: Precision>(h: *const u8, out: *mut P::Progress) -> Status {
    // SAFETY: forwarded contract.
    let block = match unsafe { header_ref::<P>(h) } {
        Ok(b) => b,
        Err(s) => return s,
    };
    if let Err(s) = check_ptr(out) {
        return s;
    }
    let pr = match block {
        BlockRef::Point(i) => ready(i).map(progress_of::<P>),
        BlockRef::Body(i) => ready(i).map(progress_of::<P>),
    };
    match pr {
        Ok(pr) => {
            // SAFETY: checked; writable by the contract.
            unsafe { out.write(pr) };
            Status::Ok
        }
        Err(s) => s,
    }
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
    let block = match unsafe { header_ref::<P>(h) } {
        Ok(b) => b,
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
    // SAFETY: forwarded contract; the pointers were checked.
    unsafe {
        match block {
            BlockRef::Point(i) => path_on::<P, _>(i, which, buf, len, len_out),
            BlockRef::Body(i) => path_on::<P, _>(i, which, buf, len, len_out),
        }
    }
}

/// `path` on a block of kind `K`.
///
/// # Safety
/// `len_out` is non-NULL, aligned and writable; `buf` is non-NULL, aligned
/// and writable for `len` poses when `len > 0`.
unsafe fn path_on<P: Precision, K: Kind<P>>(
    inner: &Inner<P, K>,
    which: Which<P::R>,
    buf: *mut P::Pose,
    len: usize,
    len_out: *mut usize,
) -> Status {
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
    match unsafe { header::<P>(h) } {
        Ok(Block::Point(i)) => reset_on::<P, _>(i),
        Ok(Block::Body(i)) => reset_on::<P, _>(i),
        Err(s) => s,
    }
}

/// `reset` on a block of kind `K`.
fn reset_on<P: Precision, K: Kind<P>>(inner: &mut Inner<P, K>) -> Status {
    match (K::live_mut(&mut inner.planner), inner.state) {
        (Some(mut p), READY) => {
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
    let field = match unsafe { header_ref::<P>(h) } {
        Ok(BlockRef::Point(i)) => i.last_field,
        Ok(BlockRef::Body(i)) => i.last_field,
        Err(s) => return s,
    };
    if let Err(s) = check_ptr(out) {
        return s;
    }
    // SAFETY: checked; writable by the contract.
    unsafe { out.write(field) };
    Status::Ok
}

/// `dqrrt_planner_deinit`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn deinit<P: Precision>(h: *mut u8) -> Status {
    // SAFETY: forwarded contract.
    match unsafe { header::<P>(h) } {
        Ok(Block::Point(i)) => deinit_on::<P, _>(i),
        Ok(Block::Body(i)) => deinit_on::<P, _>(i),
        Err(s) => s,
    }
}

/// `deinit` on a block of kind `K`.
fn deinit_on<P: Precision, K: Kind<P>>(inner: &mut Inner<P, K>) -> Status {
    inner.planner = K::EMPTY;
    inner.ends = None;
    inner.state = 0;
    inner.magic = 0;
    Status::Ok
}
