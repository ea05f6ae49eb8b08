//! The caller's memory block: where each region lies, how big and how
//! aligned the block must be, the header at offset 0, and the regions made
//! into slices; the only code that offsets into a block.
//!
//! # Two kinds of block
//! A configuration with no room for body spheres and keep-out ellipsoids
//! (`max_body_spheres` and `max_ellipsoids` both 0) makes a **point block**:
//! its header is `Inner<P, PointKind>` (the common fields only), and it
//! holds today's planner (under the block's constraints, `kind.rs`). Any
//! other makes a **body block**: header `Inner<P, BodyKind>` (the regions of the
//! body spheres and ellipsoids, and a slot for the planner of each world,
//! `kind.rs`), and those two regions at the end. The magic word at offset 0
//! tells them apart (`P::MAGIC`, `P::MAGIC_BODY`); every header field
//! before `kind` has the same offset in both (`#[repr(C)]`).
//!
//! # Layout
//! ```text
//! offset 0          Inner<P, _>    magic, state, settings, the Planner value
//! layout.keep_in    MAX_CONES        x KeepIn<R>     (keep-in cones)
//! layout.keep_out_cones MAX_CONES    x KeepOutCone<R> (keep-out cones)
//! layout.nodes      max_nodes        x Node<R>       (the tree arena)
//! layout.zones      max_keep_out     x Sphere<R>     (keep-out zones)
//! layout.index      index_words      x u32           (NN index storage: the grid's links and heads)
//! layout.order      max_keep_out     x u16           (the zone order)
//! body blocks only:
//! body.at           max_body_spheres x Sphere<R>     (body spheres, body frame)
//! ellipsoids.at     max_ellipsoids   x Ellipsoid<R>  (keep-out ellipsoids)
//! ```
//! The cone regions are fixed (`MAX_CONES` = 16 of each, the library's
//! bound) because the C config cannot grow a capacity field without
//! changing its layout; they cost `2 * 16 * 7 * sizeof(real)` bytes, 1792
//! in double and 896 in float, in every block. The approach (one value) is
//! kept in the header.
//! The `Planner` inside `Inner` borrows the arena, the zones, the body
//! spheres, the ellipsoids and the cones of the same block. Rust cannot name that
//! lifetime, so it is erased to `'static`; this is sound because (a) the
//! slices are made only from the block's own pointer, (b) the planner is
//! dropped (its slot emptied) before any slice is made again
//! ([`Inner::take_regions`]), and the shapes it borrows (zones, body
//! spheres, ellipsoids, cones) are only ever borrowed shared and written only in
//! slots past the stored count, which no slice covers, (c) every call first
//! checks that the handle is still the address init was given (a moved
//! block is refused with `MemoryMoved`, in `handle.rs`), and (d) the C
//! contract says the block must stay valid and unmoved, and must not be
//! touched by the caller, from init to deinit.

use crate::index::FfiIndex;
use crate::kind::{self, BodySlots, LiveMut, LiveRef, PointPlanner, Shapes, Storage};
use crate::precision::Precision;
use crate::settings::{Ends, RawConfig, Settings};
use crate::types::dqrrt_config_field as Field;
use core::mem::{align_of, size_of};
use core::ptr;
use dqrrt::world::MAX_CONES;
use dqrrt::{
    Approach, ConfigError, Constraints, Ellipsoid, KeepIn, KeepOutCone, Node, Sphere,
    validate_capacity,
};

/// The capacities that size a block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Caps {
    pub nodes: u32,
    pub keep_out: u32,
    pub body: u32,
    pub ellipsoids: u32,
}

impl Caps {
    /// The capacities of a C config.
    pub fn of<R>(c: &RawConfig<R>) -> Self {
        Self {
            nodes: c.max_nodes,
            keep_out: c.max_keep_out,
            body: c.max_body_spheres,
            ellipsoids: c.max_ellipsoids,
        }
    }

    /// `true` for a body block: room for a body sphere or an ellipsoid.
    pub fn body_block(&self) -> bool {
        self.body > 0 || self.ellipsoids > 0
    }
}

/// One region of shapes a block stores.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// Keep-out spheres (`add_keep_out`).
    Zone,
    /// Body spheres (`add_body_spheres`).
    Body,
    /// Keep-out ellipsoids (`add_keep_out_ellipsoids`).
    Ellipsoid,
    /// Keep-in cones (`add_keep_in_cones`).
    KeepIn,
    /// Keep-out cones (`add_keep_out_cones`).
    KeepOutCone,
}

/// How many shapes of each region a planner sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Counts {
    pub zones: u32,
    pub body: u32,
    pub ellipsoids: u32,
    pub keep_in: u32,
    pub keep_out_cones: u32,
}

impl Counts {
    /// The count of one region.
    pub fn get(&self, s: Shape) -> usize {
        (match s {
            Shape::Zone => self.zones,
            Shape::Body => self.body,
            Shape::Ellipsoid => self.ellipsoids,
            Shape::KeepIn => self.keep_in,
            Shape::KeepOutCone => self.keep_out_cones,
        }) as usize
    }

    /// These counts with region `s` at `n` (saturating at `u32::MAX`; the
    /// callers stay within the capacities, which are `u32`).
    pub fn with(self, s: Shape, n: usize) -> Self {
        let n = u32::try_from(n).unwrap_or(u32::MAX);
        match s {
            Shape::Zone => Self { zones: n, ..self },
            Shape::Body => Self { body: n, ..self },
            Shape::Ellipsoid => Self {
                ellipsoids: n,
                ..self
            },
            Shape::KeepIn => Self { keep_in: n, ..self },
            Shape::KeepOutCone => Self {
                keep_out_cones: n,
                ..self
            },
        }
    }
}

/// A shape to store in its region.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Item<R> {
    /// A keep-out zone or a body sphere.
    Sphere(Sphere<R>),
    /// A keep-out ellipsoid.
    Ellipsoid(Ellipsoid<R>),
    /// A keep-in cone.
    KeepIn(KeepIn<R>),
    /// A keep-out cone.
    KeepOutCone(KeepOutCone<R>),
}

/// One region of a body block: where it starts, its capacity, and how many
/// shapes the planner sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Room {
    pub at: usize,
    pub max: u32,
    pub count: u32,
}

impl Room {
    const NONE: Self = Self {
        at: 0,
        max: 0,
        count: 0,
    };
}

/// A point block's header has nothing more than the common fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PointKind;

/// A body block's header also holds its two shape regions (and its planner
/// slots are [`BodySlots`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct BodyKind {
    pub body: Room,
    pub ellipsoids: Room,
}

impl BodyKind {
    const NONE: Self = Self {
        body: Room::NONE,
        ellipsoids: Room::NONE,
    };
}

/// What differs between the two kinds of block.
pub(crate) trait Kind<P: Precision>: Copy + 'static {
    /// Where the block keeps its planner.
    type Slot;
    /// The slot without a planner.
    const EMPTY: Self::Slot;
    /// The magic word of a live block of this kind.
    const MAGIC: u64;
    /// The shape regions ([`BodyKind::NONE`] in a point block).
    fn rooms(&self) -> BodyKind;
    /// This kind's header data, from the layout's shape regions.
    fn from_rooms(r: BodyKind) -> Self;
    /// Records the counts of body spheres and ellipsoids the planner sees.
    fn set_counts(&mut self, body: u32, ellipsoids: u32);
    /// The planner in the slot, if any.
    fn live(slot: &Self::Slot) -> Option<LiveRef<'_, P>>;
    /// The planner in the slot, if any, exclusive.
    fn live_mut(slot: &mut Self::Slot) -> Option<LiveMut<'_, P>>;
    /// Builds the planner over validated inputs into the slot, emptied by
    /// [`Inner::take_regions`] (`kind.rs`); on error it stays empty.
    fn build_into(
        slot: &mut Self::Slot,
        s: &Settings<P::R>,
        zones: &'static [Sphere<P::R>],
        shapes: &Shapes<P::R>,
        cons: Constraints<'static, P::R>,
        ends: &Ends<P::R>,
        storage: Storage<P>,
    ) -> Result<(), ConfigError>;
}

impl<P: Precision> Kind<P> for PointKind {
    /// Today's: the point planner.
    type Slot = Option<PointPlanner<P>>;
    const EMPTY: Self::Slot = None;
    const MAGIC: u64 = P::MAGIC;
    fn rooms(&self) -> BodyKind {
        BodyKind::NONE
    }
    fn from_rooms(_: BodyKind) -> Self {
        Self
    }
    /// No room: the counts are 0.
    fn set_counts(&mut self, _: u32, _: u32) {}
    fn live(slot: &Self::Slot) -> Option<LiveRef<'_, P>> {
        slot.as_ref().map(LiveRef::Point)
    }
    fn live_mut(slot: &mut Self::Slot) -> Option<LiveMut<'_, P>> {
        slot.as_mut().map(LiveMut::Point)
    }
    /// The shapes are empty: a point block has no room for them.
    fn build_into(
        slot: &mut Self::Slot,
        s: &Settings<P::R>,
        zones: &'static [Sphere<P::R>],
        _: &Shapes<P::R>,
        cons: Constraints<'static, P::R>,
        ends: &Ends<P::R>,
        storage: Storage<P>,
    ) -> Result<(), ConfigError> {
        kind::point_into(slot, s, zones, cons, ends, storage)
    }
}

impl<P: Precision> Kind<P> for BodyKind {
    type Slot = BodySlots<P>;
    const EMPTY: Self::Slot = BodySlots {
        point: None,
        body: None,
    };
    const MAGIC: u64 = P::MAGIC_BODY;
    fn rooms(&self) -> BodyKind {
        *self
    }
    fn from_rooms(r: BodyKind) -> Self {
        r
    }
    fn set_counts(&mut self, body: u32, ellipsoids: u32) {
        self.body.count = body;
        self.ellipsoids.count = ellipsoids;
    }
    fn live(slot: &Self::Slot) -> Option<LiveRef<'_, P>> {
        match (&slot.point, &slot.body) {
            (Some(p), _) => Some(LiveRef::Point(p)),
            (None, Some(p)) => Some(LiveRef::Body(p)),
            (None, None) => None,
        }
    }
    fn live_mut(slot: &mut Self::Slot) -> Option<LiveMut<'_, P>> {
        match (&mut slot.point, &mut slot.body) {
            (Some(p), _) => Some(LiveMut::Point(p)),
            (None, Some(p)) => Some(LiveMut::Body(p)),
            (None, None) => None,
        }
    }
    /// No shape given: the point planner, bit for bit today's.
    fn build_into(
        slot: &mut Self::Slot,
        s: &Settings<P::R>,
        zones: &'static [Sphere<P::R>],
        shapes: &Shapes<P::R>,
        cons: Constraints<'static, P::R>,
        ends: &Ends<P::R>,
        storage: Storage<P>,
    ) -> Result<(), ConfigError> {
        if shapes.is_empty() {
            kind::point_into(&mut slot.point, s, zones, cons, ends, storage)
        } else {
            kind::body_into(&mut slot.body, s, zones, shapes, cons, ends, storage)
        }
    }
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
    /// `MAX_CONES` keep-in cones.
    pub keep_in: usize,
    /// `MAX_CONES` keep-out cones.
    pub keep_out_cones: usize,
    pub total: usize,
}

const fn align_up(x: usize, a: usize) -> Option<usize> {
    // `a` is a power of two (an alignment)
    match x.checked_add(a - 1) {
        Some(y) => Some(y & !(a - 1)),
        None => None,
    }
}

/// The block layout of a block of kind `K` with these capacities (the
/// shape regions with their counts at 0; none for a point block), or the
/// field whose size overflows `usize`.
pub(crate) fn layout<P: Precision, K: Kind<P>>(c: Caps) -> Result<(Layout, BodyKind), Field> {
    // the fixed cone regions first, so that the per-shape sizes of the
    // regions after them keep their exact increments (no tail padding)
    let (keep_in, keep_out_cones, cones_end) =
        cones_after::<P::R>(size_of::<Inner<P, K>>()).ok_or(Field::MaxNodes)?;
    let nodes = align_up(cones_end, align_of::<Node<P::R>>()).ok_or(Field::MaxNodes)?;
    let nodes_end = (c.nodes as usize)
        .checked_mul(size_of::<Node<P::R>>())
        .and_then(|b| b.checked_add(nodes))
        .ok_or(Field::MaxNodes)?;
    let zones = align_up(nodes_end, align_of::<Sphere<P::R>>()).ok_or(Field::MaxNodes)?;
    let zones_end = (c.keep_out as usize)
        .checked_mul(size_of::<Sphere<P::R>>())
        .and_then(|b| b.checked_add(zones))
        .ok_or(Field::MaxKeepOut)?;
    let index = align_up(zones_end, align_of::<u32>()).ok_or(Field::MaxKeepOut)?;
    let index_words =
        <P::Index as FfiIndex<P::R>>::storage_words(c.nodes).ok_or(Field::MaxNodes)?;
    let order = index_words
        .checked_mul(size_of::<u32>())
        .and_then(|b| b.checked_add(index))
        .ok_or(Field::MaxNodes)?;
    let order_end = (c.keep_out as usize)
        .checked_mul(size_of::<u16>())
        .and_then(|b| b.checked_add(order))
        .ok_or(Field::MaxKeepOut)?;
    if !c.body_block() {
        let lay = Layout {
            nodes,
            zones,
            index,
            index_words,
            order,
            keep_in,
            keep_out_cones,
            total: order_end,
        };
        return Ok((lay, BodyKind::NONE));
    }
    let body = align_up(order_end, align_of::<Sphere<P::R>>()).ok_or(Field::MaxBodySpheres)?;
    let body_end = (c.body as usize)
        .checked_mul(size_of::<Sphere<P::R>>())
        .and_then(|b| b.checked_add(body))
        .ok_or(Field::MaxBodySpheres)?;
    let ellipsoids =
        align_up(body_end, align_of::<Ellipsoid<P::R>>()).ok_or(Field::MaxEllipsoids)?;
    let total = (c.ellipsoids as usize)
        .checked_mul(size_of::<Ellipsoid<P::R>>())
        .and_then(|b| b.checked_add(ellipsoids))
        .ok_or(Field::MaxEllipsoids)?;
    let lay = Layout {
        nodes,
        zones,
        index,
        index_words,
        order,
        keep_in,
        keep_out_cones,
        total,
    };
    let rooms = BodyKind {
        body: Room {
            at: body,
            max: c.body,
            count: 0,
        },
        ellipsoids: Room {
            at: ellipsoids,
            max: c.ellipsoids,
            count: 0,
        },
    };
    Ok((lay, rooms))
}

/// The two fixed cone regions after offset `end` (the header): where the keep-in and
/// keep-out cones start, and where they end; `None` on overflow.
fn cones_after<R>(end: usize) -> Option<(usize, usize, usize)> {
    let keep_in = align_up(end, align_of::<KeepIn<R>>())?;
    let keep_in_end = keep_in.checked_add(MAX_CONES * size_of::<KeepIn<R>>())?;
    let keep_out = align_up(keep_in_end, align_of::<KeepOutCone<R>>())?;
    let total = keep_out.checked_add(MAX_CONES * size_of::<KeepOutCone<R>>())?;
    Some((keep_in, keep_out, total))
}

/// The layout of the block these capacities make (a point block or a body
/// block), or the field whose size overflows `usize`.
pub(crate) fn layout_of<P: Precision>(c: Caps) -> Result<Layout, Field> {
    if c.body_block() {
        layout::<P, BodyKind>(c).map(|l| l.0)
    } else {
        layout::<P, PointKind>(c).map(|l| l.0)
    }
}

/// The alignment the block needs (the same for both kinds).
pub(crate) const fn block_align<P: Precision>() -> usize {
    let mut a = align_of::<Inner<P, PointKind>>();
    if align_of::<Inner<P, BodyKind>>() > a {
        a = align_of::<Inner<P, BodyKind>>();
    }
    if align_of::<Node<P::R>>() > a {
        a = align_of::<Node<P::R>>();
    }
    if align_of::<Sphere<P::R>>() > a {
        a = align_of::<Sphere<P::R>>();
    }
    if align_of::<Ellipsoid<P::R>>() > a {
        a = align_of::<Ellipsoid<P::R>>();
    }
    if align_of::<KeepIn<P::R>>() > a {
        a = align_of::<KeepIn<P::R>>();
    }
    if align_of::<KeepOutCone<P::R>>() > a {
        a = align_of::<KeepOutCone<P::R>>();
    }
    if align_of::<u32>() > a {
        a = align_of::<u32>();
    }
    a
}

/// Bytes for these capacities, 0 when no planner can have them.
pub(crate) fn block_size<P: Precision>(c: Caps) -> usize {
    if validate_capacity(c.nodes as usize).is_err() {
        return 0;
    }
    layout_of::<P>(c).map_or(0, |l| l.total)
}

/// The header at offset 0 of the caller's block (the same fields in both
/// kinds up to `kind`; `K = PointKind` is zero-sized).
#[repr(C)]
pub(crate) struct Inner<P: Precision, K: Kind<P>> {
    /// `K::MAGIC` while live; first, so it can be read before anything else.
    pub magic: u64,
    /// The block's address at init.
    pub base: usize,
    /// The state (`state.rs`); 0 after deinit.
    pub state: u32,
    /// What `dqrrt_planner_last_error_field` reports.
    pub last_field: Field,
    /// Zones stored (the first `zone_count` slots of the zone region).
    pub zone_count: u32,
    pub layout: Layout,
    pub settings: Settings<P::R>,
    /// The start, goal and tolerance of the planner, once set.
    pub ends: Option<Ends<P::R>>,
    /// The docking corridor the planner sees, if any.
    pub approach: Option<Approach<P::R>>,
    /// Keep-in cones stored (the first slots of their region).
    pub keep_in_count: u32,
    /// Keep-out cones stored.
    pub keep_out_cone_count: u32,
    /// The shape regions of a body block (nothing in a point block).
    pub kind: K,
    /// Pruning and reclaiming of the planner (`api_reclaim.rs`; both on
    /// from init, as in the library), applied to every planner the block
    /// builds.
    pub prune: bool,
    pub reclaim: bool,
    /// The anytime switches of the planner (`api_anytime.rs`; all on from
    /// init, as in the library), applied to every planner the block builds.
    pub anytime: crate::api_anytime::Switches,
    /// The planner (`Option<Planner>` in a point block, as before bodies).
    pub planner: K::Slot,
}

/// The arena, the index storage and the zone order of a block, as slices.
pub(crate) struct Regions<R: 'static> {
    pub nodes: &'static mut [Node<R>],
    pub index: &'static mut [u32],
    pub order: &'static mut [u16],
}

/// Makes a planner block at `mem`: empty nodes, zeroed index storage and
/// zone order, then the header (no shapes, no ends, no planner) at offset 0.
///
/// # Safety
/// `mem` is valid for `lay.total` writable bytes and aligned to
/// [`block_align`]; `lay` and `rooms` are [`layout`] of the settings'
/// capacities for kind `K`.
pub(crate) unsafe fn create<P: Precision, K: Kind<P>>(
    mem: *mut u8,
    lay: Layout,
    rooms: BodyKind,
    settings: Settings<P::R>,
    state: u32,
) {
    // SAFETY: `mem` is valid for `lay.total` writable bytes (the contract),
    // aligned for every region (`block_align`), and the offsets come from
    // `layout`, so each region lies inside the block.
    unsafe {
        let nodes = mem.add(lay.nodes) as *mut Node<P::R>;
        for i in 0..settings.max_nodes as usize {
            nodes.add(i).write(Node::EMPTY);
        }
        let words = mem.add(lay.index) as *mut u32;
        ptr::write_bytes(words, 0, lay.index_words);
        let order = mem.add(lay.order) as *mut u16;
        ptr::write_bytes(order, 0, settings.max_keep_out as usize);
    }
    // Field by field, not as one value: a header holds planner slots of
    // kilobytes, which a value would first build on the stack.
    let inner = mem as *mut Inner<P, K>;
    // SAFETY: offset 0 is aligned for `Inner` and the block holds it
    // (`lay.nodes >= size_of::<Inner>()`); each field is written through a
    // raw pointer to it (no reference to the uninitialised header).
    unsafe {
        ptr::addr_of_mut!((*inner).magic).write(K::MAGIC);
        ptr::addr_of_mut!((*inner).base).write(mem as usize);
        ptr::addr_of_mut!((*inner).state).write(state);
        ptr::addr_of_mut!((*inner).last_field).write(Field::None);
        ptr::addr_of_mut!((*inner).zone_count).write(0);
        ptr::addr_of_mut!((*inner).layout).write(lay);
        ptr::addr_of_mut!((*inner).settings).write(settings);
        ptr::addr_of_mut!((*inner).ends).write(None);
        ptr::addr_of_mut!((*inner).approach).write(None);
        ptr::addr_of_mut!((*inner).keep_in_count).write(0);
        ptr::addr_of_mut!((*inner).keep_out_cone_count).write(0);
        ptr::addr_of_mut!((*inner).kind).write(K::from_rooms(rooms));
        ptr::addr_of_mut!((*inner).prune).write(true);
        ptr::addr_of_mut!((*inner).reclaim).write(true);
        ptr::addr_of_mut!((*inner).anytime).write(crate::api_anytime::Switches::ON);
        ptr::addr_of_mut!((*inner).planner).write(K::EMPTY);
    }
}

impl<P: Precision, K: Kind<P>> Inner<P, K> {
    /// How many shapes of each region the planner sees.
    pub fn counts(&self) -> Counts {
        let r = self.kind.rooms();
        Counts {
            zones: self.zone_count,
            body: r.body.count,
            ellipsoids: r.ellipsoids.count,
            keep_in: self.keep_in_count,
            keep_out_cones: self.keep_out_cone_count,
        }
    }

    /// The capacity of a region.
    pub fn capacity(&self, s: Shape) -> usize {
        let r = self.kind.rooms();
        (match s {
            Shape::Zone => self.settings.max_keep_out,
            Shape::Body => r.body.max,
            Shape::Ellipsoid => r.ellipsoids.max,
            Shape::KeepIn | Shape::KeepOutCone => MAX_CONES as u32,
        }) as usize
    }

    /// Records the counts of a planner just built.
    pub fn set_counts(&mut self, c: Counts) {
        self.zone_count = c.zones;
        self.keep_in_count = c.keep_in;
        self.keep_out_cone_count = c.keep_out_cones;
        self.kind.set_counts(c.body, c.ellipsoids);
    }

    /// The first `n` zones, as a slice of the block.
    ///
    /// # Safety
    /// `base` is this header's block pointer (checked by `handle::header`),
    /// and the first `n` zone slots have been written.
    pub unsafe fn zones(&self, base: *mut u8, n: usize) -> &'static [Sphere<P::R>] {
        let n = n.min(self.settings.max_keep_out as usize);
        // SAFETY: the zone region holds `max_keep_out >= n` slots, the
        // first `n` written; only shared slices of it exist.
        unsafe {
            core::slice::from_raw_parts(base.add(self.layout.zones) as *const Sphere<P::R>, n)
        }
    }

    /// The first `c.body` body spheres and `c.ellipsoids` ellipsoids, as
    /// slices of the block (empty in a point block).
    ///
    /// # Safety
    /// `base` is this header's block pointer, and those slots have been
    /// written.
    pub unsafe fn shapes(&self, base: *mut u8, c: Counts) -> Shapes<P::R> {
        let r = self.kind.rooms();
        let (nb, ne) = (c.body.min(r.body.max), c.ellipsoids.min(r.ellipsoids.max));
        // SAFETY: a region with room (`max > 0`) lies inside the block at
        // `at` (`layout`) and holds `max >= n` slots, the first `n` written;
        // only shared slices of the shape regions exist. A region without
        // room is the empty slice.
        unsafe {
            Shapes {
                body: if nb == 0 {
                    &[]
                } else {
                    core::slice::from_raw_parts(
                        base.add(r.body.at) as *const Sphere<P::R>,
                        nb as usize,
                    )
                },
                ellipsoids: if ne == 0 {
                    &[]
                } else {
                    core::slice::from_raw_parts(
                        base.add(r.ellipsoids.at) as *const Ellipsoid<P::R>,
                        ne as usize,
                    )
                },
            }
        }
    }

    /// The constraints of `approach` and the first `c.keep_in` and
    /// `c.keep_out_cones` cones, as slices of the block.
    ///
    /// # Safety
    /// `base` is this header's block pointer, and those slots have been
    /// written.
    pub unsafe fn constraints(
        &self,
        base: *mut u8,
        c: Counts,
        approach: Option<Approach<P::R>>,
    ) -> Constraints<'static, P::R> {
        let (ni, no) = (
            (c.keep_in as usize).min(MAX_CONES),
            (c.keep_out_cones as usize).min(MAX_CONES),
        );
        // SAFETY: both regions lie inside every block (`layout`) and hold
        // `MAX_CONES >= n` slots, the first `n` written; only shared slices
        // of them exist.
        unsafe {
            Constraints {
                approach,
                keep_in: core::slice::from_raw_parts(
                    base.add(self.layout.keep_in) as *const KeepIn<P::R>,
                    ni,
                ),
                keep_out: core::slice::from_raw_parts(
                    base.add(self.layout.keep_out_cones) as *const KeepOutCone<P::R>,
                    no,
                ),
            }
        }
    }

    /// Writes `item` to slot `slot` of region `s`, which no slice covers.
    /// `false`, writing nothing, when the slot is not past the region's
    /// count and below its capacity, or the item is not the region's type.
    ///
    /// # Safety
    /// `base` is this header's block pointer.
    pub unsafe fn put(&self, base: *mut u8, s: Shape, slot: usize, item: Item<P::R>) -> bool {
        if slot < self.counts().get(s) || slot >= self.capacity(s) {
            return false;
        }
        let r = self.kind.rooms();
        // SAFETY: `count <= slot < capacity` (checked): the slot lies in its
        // region (`layout`), outside every live slice (those cover
        // `..count`).
        unsafe {
            match (s, item) {
                (Shape::Zone, Item::Sphere(z)) => (base.add(self.layout.zones)
                    as *mut Sphere<P::R>)
                    .add(slot)
                    .write(z),
                (Shape::Body, Item::Sphere(b)) => (base.add(r.body.at) as *mut Sphere<P::R>)
                    .add(slot)
                    .write(b),
                (Shape::Ellipsoid, Item::Ellipsoid(e)) => (base.add(r.ellipsoids.at)
                    as *mut Ellipsoid<P::R>)
                    .add(slot)
                    .write(e),
                (Shape::KeepIn, Item::KeepIn(k)) => (base.add(self.layout.keep_in)
                    as *mut KeepIn<P::R>)
                    .add(slot)
                    .write(k),
                (Shape::KeepOutCone, Item::KeepOutCone(k)) => (base.add(self.layout.keep_out_cones)
                    as *mut KeepOutCone<P::R>)
                    .add(slot)
                    .write(k),
                _ => return false,
            }
        }
        true
    }

    /// Drops the planner, ending its borrows of the arena and the index
    /// storage, then makes those regions and the zone order into slices.
    ///
    /// # Safety
    /// `base` is this header's block pointer, and no slice of the three
    /// regions is alive but the planner's.
    pub unsafe fn take_regions(&mut self, base: *mut u8) -> Regions<P::R> {
        self.planner = K::EMPTY;
        let lay = self.layout;
        // SAFETY: the arena, the index storage and the zone order
        // (initialised by `create`) lie inside the block, apart (`layout`),
        // and the only references to them were held by the planner just
        // dropped.
        unsafe {
            Regions {
                nodes: core::slice::from_raw_parts_mut(
                    base.add(lay.nodes) as *mut Node<P::R>,
                    self.settings.max_nodes as usize,
                ),
                index: core::slice::from_raw_parts_mut(
                    base.add(lay.index) as *mut u32,
                    lay.index_words,
                ),
                order: core::slice::from_raw_parts_mut(
                    base.add(lay.order) as *mut u16,
                    self.settings.max_keep_out as usize,
                ),
            }
        }
    }
}

// The C constant is the library's bound.
const _: () = assert!(crate::types::DQRRT_MAX_CONES as usize == MAX_CONES);
