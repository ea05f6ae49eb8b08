//! The precision-generic machinery behind the exported functions: the memory
//! layout of the caller's block, the handle checks, and the state machine.
//!
//! # The caller's block
//! ```text
//! offset 0          Inner<P>   magic, state, settings, the Planner value
//! layout.nodes      max_nodes      x Node<R>     (the tree arena)
//! layout.zones      max_keep_out   x Sphere<R>   (keep-out zones)
//! layout.index      index_words    x u32         (NN index storage: the grid's links and heads)
//! ```
//! The `Planner` inside `Inner` borrows the arena and the zones of the same
//! block. Rust cannot name that lifetime, so it is erased to `'static`; this
//! is sound because (a) the slices are made only from the block's own
//! pointer, (b) the planner is dropped (set to `None`) before any slice is
//! made again, (c) every call first checks that the handle is still the
//! address init was given (a moved block is refused with `MemoryMoved`),
//! and (d) the C contract says the block must stay valid and unmoved, and
//! must not be touched by the caller, from init to deinit.
//!
//! # States
//! `CONFIGURED` (after init: zones may be added, start/goal may be set) and
//! `READY` (start and goal set: run, read, reset). Adding zones or setting
//! start/goal in `READY` rebuilds the planner (the tree restarts from the
//! seed). Every failing call changes nothing but the last-error field.
//!
//! # The nearest-neighbour index
//! Each precision names its index as `Precision::Index` (in `precision.rs`):
//! the exact uniform grid, [`Grid`], which plans the same path bits as the
//! linear scan (the indexes share one tie rule) several times faster on
//! trees of thousands of nodes. An index implements [`FfiIndex`]: how many
//! `u32` words it needs for `max_nodes` (reserved at the end of the block
//! and zeroed by init), whether it can serve a configuration, and how to
//! make itself over those words. The grid takes `max_nodes + max(1,
//! max_nodes / 2)` words (one link per node and at most `max_nodes / 2`
//! cell heads, which `Grid::from_block` splits): 6 bytes per node. Going
//! back to [`Linear`] (0 words) is the two `type Index` lines; the C API
//! and its layout functions do not change.

use crate::types::{K, dqrrt_config_field as Field, dqrrt_status as Status};
use core::mem::{align_of, size_of};
use core::ptr;
use dqrrt::error::ConfigInput;
use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Grid, Linear, NearestIndex, Node, PathError,
    Planner, Pose, Problem, Progress, Real, Rewire, Sphere, Steering, validate_capacity,
};

/// An index the C API can place in the caller's block.
pub(crate) trait FfiIndex<R: Real>: NearestIndex<R> + Sized + 'static {
    /// `u32` words of storage for a tree of `max_nodes` nodes; `None` on
    /// overflow.
    fn storage_words(max_nodes: u32) -> Option<usize>;
    /// Whether the index can serve these settings with that storage;
    /// checked by init before it writes anything.
    fn validate(bounds: &Bounds<R>, config: &Config<R>, max_nodes: u32) -> Result<(), ConfigError>;
    /// The index over its storage (zeroed by init, then owned by the index).
    fn over(
        storage: &'static mut [u32],
        config: &Config<R>,
        max_nodes: u32,
    ) -> Result<Self, ConfigError>;
}

impl<R: Real> FfiIndex<R> for Linear {
    fn storage_words(_: u32) -> Option<usize> {
        Some(0)
    }
    fn validate(_: &Bounds<R>, _: &Config<R>, _: u32) -> Result<(), ConfigError> {
        Ok(())
    }
    fn over(_: &'static mut [u32], _: &Config<R>, _: u32) -> Result<Self, ConfigError> {
        Ok(Linear)
    }
}

/// The grid gets [`Grid::max_cells`] heads, the most any problem of that
/// capacity asks for, so the block size depends on the capacities alone (a
/// problem that needs fewer cells leaves the rest unused), plus one link per
/// node.
impl<R: Real> FfiIndex<R> for Grid<'static, R> {
    fn storage_words(max_nodes: u32) -> Option<usize> {
        let n = max_nodes as usize;
        n.checked_add(Grid::<R>::max_cells(n))
    }
    fn validate(bounds: &Bounds<R>, config: &Config<R>, max_nodes: u32) -> Result<(), ConfigError> {
        Grid::check(bounds, config, max_nodes as usize)
    }
    fn over(
        storage: &'static mut [u32],
        config: &Config<R>,
        max_nodes: u32,
    ) -> Result<Self, ConfigError> {
        Grid::from_block(config, max_nodes as usize, storage)
    }
}

/// The C types of one precision and their conversions.
pub(crate) trait Precision: 'static {
    /// The scalar.
    type R: Real;
    /// `dqrrt_pose[_f32]`.
    type Pose: Copy;
    /// `dqrrt_sphere[_f32]`.
    type Sphere: Copy;
    /// `dqrrt_goal_tolerance[_f32]`.
    type Tol: Copy;
    /// `dqrrt_config[_f32]`.
    type Config: Copy;
    /// `dqrrt_progress[_f32]`.
    type Progress: Copy;
    /// The nearest-neighbour index (see the module docs).
    type Index: FfiIndex<Self::R>;
    /// The magic word at offset 0 of a live block of this precision.
    const MAGIC: u64;
    /// C pose to Rust pose.
    fn pose_in(c: &Self::Pose) -> Pose<Self::R>;
    /// C sphere to Rust sphere.
    fn sphere_in(c: &Self::Sphere) -> Sphere<Self::R>;
    /// C tolerance to Rust tolerance.
    fn tol_in(c: &Self::Tol) -> GoalTolerance<Self::R>;
    /// C config to its raw parts.
    fn config_in(c: &Self::Config) -> RawConfig<Self::R>;
    /// The defaults as a C config.
    fn config_out(r: &RawConfig<Self::R>) -> Self::Config;
    /// Rust progress to C progress.
    fn progress_out(p: &Progress<Self::R>, first: Option<u32>) -> Self::Progress;
}

/// A C config with its enumerations still raw.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RawConfig<R> {
    pub bounds: Bounds<R>,
    pub max_step: R,
    pub goal_bias: R,
    pub w_t: R,
    pub w_r: R,
    pub edge_resolution: R,
    pub rewire_radius: R,
    pub rewire_gamma: R,
    pub seed: u64,
    pub max_nodes: u32,
    pub max_keep_out: u32,
    pub max_neighbours: u32,
    pub steering: u32,
    pub rewire: u32,
}

impl<R: Real> RawConfig<R> {
    /// The defaults of `dqrrt_config_default`: the scenario files' planner
    /// block and their 100 m cube.
    pub fn defaults() -> Self {
        let c = Config::<R>::scenario_defaults();
        let r20 = match c.rewire {
            Rewire::Fixed(r) => r,
            Rewire::Shrinking { gamma } => gamma,
        };
        let hundred = R::from_f64(100.0);
        Self {
            bounds: Bounds::new(
                dqrrt::Vec3::new(R::ZERO, R::ZERO, R::ZERO),
                dqrrt::Vec3::new(hundred, hundred, hundred),
            ),
            max_step: c.max_step,
            goal_bias: c.goal_bias,
            w_t: c.w_t,
            w_r: c.w_r,
            edge_resolution: c.edge_resolution,
            rewire_radius: r20,
            rewire_gamma: r20,
            seed: c.seed,
            max_nodes: 4096,
            max_keep_out: 64,
            max_neighbours: c.max_neighbours,
            steering: crate::types::dqrrt_steering::Screw as u32,
            rewire: crate::types::dqrrt_rewire::Fixed as u32,
        }
    }
}

/// A validated configuration.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Settings<R> {
    pub config: Config<R>,
    pub bounds: Bounds<R>,
    pub max_nodes: u32,
    pub max_keep_out: u32,
}

/// Where each region of the block starts, and its total size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Layout {
    pub nodes: usize,
    pub zones: usize,
    pub index: usize,
    pub index_words: usize,
    /// The zone order: `max_keep_out` `u16`s.
    pub order: usize,
    pub total: usize,
}

const fn align_up(x: usize, a: usize) -> Option<usize> {
    // `a` is a power of two (an alignment)
    match x.checked_add(a - 1) {
        Some(y) => Some(y & !(a - 1)),
        None => None,
    }
}

/// The block layout for these capacities, or the field whose size
/// overflows `usize`.
pub(crate) fn layout<P: Precision>(max_nodes: u32, max_keep_out: u32) -> Result<Layout, Field> {
    let nodes = align_up(size_of::<Inner<P>>(), align_of::<Node<P::R>>()).ok_or(Field::MaxNodes)?;
    let nodes_end = (max_nodes as usize)
        .checked_mul(size_of::<Node<P::R>>())
        .and_then(|b| b.checked_add(nodes))
        .ok_or(Field::MaxNodes)?;
    let zones = align_up(nodes_end, align_of::<Sphere<P::R>>()).ok_or(Field::MaxNodes)?;
    let zones_end = (max_keep_out as usize)
        .checked_mul(size_of::<Sphere<P::R>>())
        .and_then(|b| b.checked_add(zones))
        .ok_or(Field::MaxKeepOut)?;
    let index = align_up(zones_end, align_of::<u32>()).ok_or(Field::MaxKeepOut)?;
    let index_words =
        <P::Index as FfiIndex<P::R>>::storage_words(max_nodes).ok_or(Field::MaxNodes)?;
    let order = index_words
        .checked_mul(size_of::<u32>())
        .and_then(|b| b.checked_add(index))
        .ok_or(Field::MaxNodes)?;
    let total = (max_keep_out as usize)
        .checked_mul(size_of::<u16>())
        .and_then(|b| b.checked_add(order))
        .ok_or(Field::MaxKeepOut)?;
    Ok(Layout {
        nodes,
        zones,
        index,
        index_words,
        order,
        total,
    })
}

/// The alignment the block needs.
pub(crate) const fn block_align<P: Precision>() -> usize {
    let mut a = align_of::<Inner<P>>();
    if align_of::<Node<P::R>>() > a {
        a = align_of::<Node<P::R>>();
    }
    if align_of::<Sphere<P::R>>() > a {
        a = align_of::<Sphere<P::R>>();
    }
    if align_of::<u32>() > a {
        a = align_of::<u32>();
    }
    a
}

/// Bytes for these capacities, 0 when no planner can have them.
pub(crate) fn block_size<P: Precision>(max_nodes: u32, max_keep_out: u32) -> usize {
    if validate_capacity(max_nodes as usize).is_err() {
        return 0;
    }
    layout::<P>(max_nodes, max_keep_out).map_or(0, |l| l.total)
}

/// State: after init.
const CONFIGURED: u32 = 1;
/// State: start and goal set.
const READY: u32 = 2;

/// The start, goal and tolerance exactly as the caller gave them (the
/// planner normalises them; a rebuild starts again from these bits).
#[derive(Clone, Copy, Debug)]
struct Ends<R> {
    start: Pose<R>,
    goal: Pose<R>,
    tol: GoalTolerance<R>,
}

/// The header at offset 0 of the caller's block.
#[repr(C)]
pub(crate) struct Inner<P: Precision> {
    /// `P::MAGIC` while live; first, so it can be read before anything else.
    magic: u64,
    /// The block's address at init.
    base: usize,
    state: u32,
    last_field: Field,
    zone_count: u32,
    layout: Layout,
    settings: Settings<P::R>,
    ends: Option<Ends<P::R>>,
    planner: Option<Planner<'static, P::R, P::Index, K>>,
}

/// The C field of a library input. `rewire` says which radius the
/// configuration checks; `attitude` names the end a
/// [`ConfigError::NotPlanar`] is about (asked only for that input). An
/// exhaustive match: an input the library adds does not compile here until
/// it has a field.
fn field_of<R>(input: ConfigInput, rewire: &Rewire<R>, attitude: impl FnOnce() -> Field) -> Field {
    use ConfigInput as I;
    match input {
        I::Capacity => Field::MaxNodes,
        I::Bounds => Field::Bounds,
        I::Start => Field::Start,
        I::Goal => Field::Goal,
        I::StartOrGoalAttitude => attitude(),
        I::GoalTolerance => Field::GoalTolerance,
        I::KeepOut => Field::KeepOut,
        I::MaxStep => Field::MaxStep,
        I::GoalBias => Field::GoalBias,
        I::TranslationWeight => Field::W_T,
        I::RotationWeight => Field::W_R,
        I::EdgeResolution => Field::EdgeResolution,
        I::RewireRadius => match rewire {
            Rewire::Fixed(_) => Field::RewireRadius,
            Rewire::Shrinking { .. } => Field::RewireGamma,
        },
        I::MaxNeighbours => Field::MaxNeighbours,
        I::Index => Field::Index,
    }
}

/// Classifies a library error as a status and a field: a start or goal in
/// a keep-out zone has its own status, every other error is
/// `INVALID_CONFIG`; the field is [`field_of`] the error's input.
fn classify<R>(
    e: ConfigError,
    rewire: &Rewire<R>,
    attitude: impl FnOnce() -> Field,
) -> (Status, Field) {
    let st = match e {
        ConfigError::StartInCollision => Status::StartInCollision,
        ConfigError::GoalInCollision => Status::GoalInCollision,
        _ => Status::InvalidConfig,
    };
    (st, field_of(e.input(), rewire, attitude))
}

/// The end a `NotPlanar` error is about: the start unless the bounds admit
/// its (normalised) rotation, then the goal.
fn not_planar_end<R: Real>(bounds: &Bounds<R>, start: &Pose<R>) -> Field {
    match Pose::try_new(start.translation, start.rotation) {
        Some(s) if bounds.admits_rotation(&s.rotation) => Field::Goal,
        _ => Field::Start,
    }
}

/// Validates a problem with the library's checks ([`Problem::validate`]),
/// building nothing.
fn check_problem<R: Real>(
    s: &Settings<R>,
    zones: &[Sphere<R>],
    e: &Ends<R>,
) -> Result<(), (Status, Field)> {
    let problem = Problem {
        bounds: s.bounds,
        start: e.start,
        goal: e.goal,
        goal_tolerance: e.tol,
        keep_out: zones,
    };
    problem
        .validate(&s.config, K)
        .map_err(|err| classify(err, &s.config.rewire, || not_planar_end(&s.bounds, &e.start)))
}

/// Checks a raw config; `Ok` holds the settings.
pub(crate) fn settings<R: Real>(c: &RawConfig<R>) -> Result<Settings<R>, Field> {
    let steering = match c.steering {
        0 => Steering::Screw,
        1 => Steering::Decoupled,
        _ => return Err(Field::Steering),
    };
    let rewire = match c.rewire {
        0 => Rewire::Fixed(c.rewire_radius),
        1 => Rewire::Shrinking {
            gamma: c.rewire_gamma,
        },
        _ => return Err(Field::Rewire),
    };
    let config = Config {
        max_step: c.max_step,
        goal_bias: c.goal_bias,
        w_t: c.w_t,
        w_r: c.w_r,
        edge_resolution: c.edge_resolution,
        rewire,
        max_neighbours: c.max_neighbours,
        seed: c.seed,
        steering,
    };
    // no problem yet, so no start or goal to name
    let named = |e: ConfigError| classify(e, &rewire, || Field::Start).1;
    validate_capacity(c.max_nodes as usize).map_err(named)?;
    config.validate(&c.bounds, K).map_err(named)?;
    Ok(Settings {
        config,
        bounds: c.bounds,
        max_nodes: c.max_nodes,
        max_keep_out: c.max_keep_out,
    })
}

/// Checks a pointer for NULL and alignment.
#[inline]
pub(crate) fn check_ptr<T>(p: *const T) -> Result<(), Status> {
    if p.is_null() {
        Err(Status::NullPointer)
    } else if !p.is_aligned() {
        Err(Status::BadAlignment)
    } else {
        Ok(())
    }
}

/// Reads a C value through a checked pointer.
///
/// # Safety
/// `p` is NULL or points to a readable `T`.
#[inline]
pub(crate) unsafe fn read_in<T: Copy>(p: *const T) -> Result<T, Status> {
    check_ptr(p)?;
    // SAFETY: non-NULL and aligned (checked); readable by the caller's
    // contract. `T` is a C value type made only of numbers, so any bytes are
    // a valid value.
    Ok(unsafe { ptr::read(p) })
}

/// Turns a handle into the header, checking NULL, alignment, magic and
/// that the block has not moved.
///
/// # Safety
/// `h` is NULL, or points to at least `size_of::<u64>()` readable bytes;
/// when those hold `P::MAGIC`, to a block initialised by [`init`] and not
/// accessed by anyone else for `'a`.
unsafe fn header<'a, P: Precision>(h: *mut u8) -> Result<&'a mut Inner<P>, Status> {
    if h.is_null() {
        return Err(Status::NullPointer);
    }
    if !(h as usize).is_multiple_of(align_of::<Inner<P>>()) {
        return Err(Status::BadAlignment);
    }
    // SAFETY: non-NULL, aligned for `Inner` hence for `u64`, and readable by
    // the contract; a u64 has no invalid bit patterns.
    let magic = unsafe { ptr::read(h as *const u64) };
    if magic != P::MAGIC {
        return Err(Status::NotInitialized);
    }
    // SAFETY: the magic says `init` wrote an `Inner<P>` here (the contract
    // rules out forged magic words), and the caller has exclusive access.
    let inner = unsafe { &mut *(h as *mut Inner<P>) };
    if inner.base != h as usize {
        return Err(Status::MemoryMoved);
    }
    Ok(inner)
}

/// Shared-access twin of [`header`].
///
/// # Safety
/// As [`header`], with shared access: no other call is mutating the block.
unsafe fn header_ref<'a, P: Precision>(h: *const u8) -> Result<&'a Inner<P>, Status> {
    if h.is_null() {
        return Err(Status::NullPointer);
    }
    if !(h as usize).is_multiple_of(align_of::<Inner<P>>()) {
        return Err(Status::BadAlignment);
    }
    // SAFETY: as in `header`.
    let magic = unsafe { ptr::read(h as *const u64) };
    if magic != P::MAGIC {
        return Err(Status::NotInitialized);
    }
    // SAFETY: as in `header`, shared.
    let inner = unsafe { &*(h as *const Inner<P>) };
    if inner.base != h as usize {
        return Err(Status::MemoryMoved);
    }
    Ok(inner)
}

/// `Ok(())` as a status.
#[inline]
pub(crate) fn status(r: Result<(), Status>) -> Status {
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
    // contract), aligned for every region (`block_align`), and the offsets
    // come from `layout`, so each region lies inside the block.
    unsafe {
        let nodes = mem.add(lay.nodes) as *mut Node<P::R>;
        for i in 0..s.max_nodes as usize {
            nodes.add(i).write(Node::EMPTY);
        }
        let words = mem.add(lay.index) as *mut u32;
        ptr::write_bytes(words, 0, lay.index_words);
        let order = mem.add(lay.order) as *mut u16;
        ptr::write_bytes(order, 0, s.max_keep_out as usize);
    }
    let inner = Inner::<P> {
        magic: P::MAGIC,
        base: mem as usize,
        state: CONFIGURED,
        last_field: Field::None,
        zone_count: 0,
        layout: lay,
        settings: s,
        ends: None,
        planner: None,
    };
    // SAFETY: offset 0 is aligned for `Inner` and the block holds it
    // (`lay.nodes >= size_of::<Inner>()`); `out` was checked.
    unsafe {
        ptr::write(mem as *mut Inner<P>, inner);
        out.write(mem);
    }
    Status::Ok
}

impl<P: Precision> Inner<P> {
    /// The zones stored so far plus `extra` more, as a slice of the block.
    ///
    /// # Safety
    /// `base` is this header's block pointer (checked by `header`), and
    /// `zone_count + extra` zones have been written.
    unsafe fn zones(&self, base: *mut u8, extra: usize) -> &'static [Sphere<P::R>] {
        let n = (self.zone_count as usize).saturating_add(extra);
        // SAFETY: the zone region holds `max_keep_out >= n` slots (checked
        // by the callers), the first `n` written; only shared slices of it
        // exist.
        unsafe {
            core::slice::from_raw_parts(base.add(self.layout.zones) as *const Sphere<P::R>, n)
        }
    }

    /// Validates then (re)builds the planner over the block.
    ///
    /// # Safety
    /// As `zones`.
    unsafe fn rebuild(
        &mut self,
        base: *mut u8,
        extra: usize,
        ends: Ends<P::R>,
    ) -> Result<(), Status> {
        // SAFETY: forwarded.
        let zones = unsafe { self.zones(base, extra) };
        if let Err((st, f)) = check_problem(&self.settings, zones, &ends) {
            self.last_field = f;
            return Err(st);
        }
        // End the old planner's borrows of the arena before new slices of it
        // are made.
        self.planner = None;
        let lay = self.layout;
        // SAFETY: the arena, the index storage and the zone order
        // (initialised by init) lie inside the block, apart (`layout`), and
        // the only references to them were held by the planner just dropped.
        let (nodes, storage, order) = unsafe {
            (
                core::slice::from_raw_parts_mut(
                    base.add(lay.nodes) as *mut Node<P::R>,
                    self.settings.max_nodes as usize,
                ),
                core::slice::from_raw_parts_mut(base.add(lay.index) as *mut u32, lay.index_words),
                core::slice::from_raw_parts_mut(
                    base.add(lay.order) as *mut u16,
                    self.settings.max_keep_out as usize,
                ),
            )
        };
        let problem = Problem {
            bounds: self.settings.bounds,
            start: ends.start,
            goal: ends.goal,
            goal_tolerance: ends.tol,
            keep_out: zones,
        };
        let built = <P::Index as FfiIndex<P::R>>::over(
            storage,
            &self.settings.config,
            self.settings.max_nodes,
        )
        .and_then(|index| Planner::new(problem, self.settings.config, nodes, index));
        match built {
            Ok(mut p) => {
                // many zones: each iteration reads a slab of them (same plan)
                p.order_zones(order);
                self.planner = Some(p);
                self.ends = Some(ends);
                self.zone_count = self.zone_count.saturating_add(extra as u32);
                self.state = READY;
                self.last_field = Field::None;
                Ok(())
            }
            Err(e) => {
                // Unreachable: `check_problem` made the same checks; only
                // the capacity (checked by init) and the index setup
                // (checked by init through `FfiIndex::validate`) differ.
                // Report it and fall back to CONFIGURED (the old tree is
                // gone).
                let (st, f) = classify(e, &self.settings.config.rewire, || {
                    not_planar_end(&self.settings.bounds, &ends.start)
                });
                self.state = CONFIGURED;
                self.ends = None;
                self.last_field = f;
                Err(st)
            }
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
        // SAFETY: slot `count + i < max_keep_out` lies in the zone region,
        // outside every live slice (those cover `..count`).
        unsafe {
            (h.add(inner.layout.zones) as *mut Sphere<P::R>)
                .add(count + i)
                .write(z)
        };
    }
    if any_invalid {
        inner.last_field = Field::KeepOut;
        return Status::InvalidConfig;
    }
    match inner.ends {
        Some(ends) => {
            // SAFETY: `h` is the block pointer; `count + n` zones written.
            status(unsafe { inner.rebuild(h, n, ends) })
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
    status(unsafe { inner.rebuild(h, 0, ends) })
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
