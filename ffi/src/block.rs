//! The caller's memory block: where each region lies, how big and how
//! aligned the block must be, the header at offset 0, and the regions made
//! into slices; the only code that offsets into a block.
//!
//! # Layout
//! ```text
//! offset 0          Inner<P>   magic, state, settings, the Planner value
//! layout.nodes      max_nodes      x Node<R>     (the tree arena)
//! layout.zones      max_keep_out   x Sphere<R>   (keep-out zones)
//! layout.index      index_words    x u32         (NN index storage: the grid's links and heads)
//! layout.order      max_keep_out   x u16         (the zone order)
//! ```
//! The `Planner` inside `Inner` borrows the arena and the zones of the same
//! block. Rust cannot name that lifetime, so it is erased to `'static`; this
//! is sound because (a) the slices are made only from the block's own
//! pointer, (b) the planner is dropped (set to `None`) before any slice is
//! made again ([`Inner::take_regions`]), (c) every call first checks that
//! the handle is still the address init was given (a moved block is refused
//! with `MemoryMoved`, in `handle.rs`), and (d) the C contract says the
//! block must stay valid and unmoved, and must not be touched by the
//! caller, from init to deinit.

use crate::index::FfiIndex;
use crate::precision::Precision;
use crate::settings::{Ends, Settings};
use crate::types::{K, dqrrt_config_field as Field};
use core::mem::{align_of, size_of};
use core::ptr;
use dqrrt::{Node, Planner, Sphere, validate_capacity};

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

/// The header at offset 0 of the caller's block.
#[repr(C)]
pub(crate) struct Inner<P: Precision> {
    /// `P::MAGIC` while live; first, so it can be read before anything else.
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
    pub planner: Option<Planner<'static, P::R, P::Index, K>>,
}

/// The arena, the index storage and the zone order of a block, as slices.
pub(crate) struct Regions<R: 'static> {
    pub nodes: &'static mut [Node<R>],
    pub index: &'static mut [u32],
    pub order: &'static mut [u16],
}

/// Makes a planner block at `mem`: empty nodes, zeroed index storage and
/// zone order, then the header (no zones, no ends, no planner) at offset 0.
///
/// # Safety
/// `mem` is valid for `lay.total` writable bytes and aligned to
/// [`block_align`]; `lay` is [`layout`] of the settings' capacities.
pub(crate) unsafe fn create<P: Precision>(
    mem: *mut u8,
    lay: Layout,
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
    let inner = Inner::<P> {
        magic: P::MAGIC,
        base: mem as usize,
        state,
        last_field: Field::None,
        zone_count: 0,
        layout: lay,
        settings,
        ends: None,
        planner: None,
    };
    // SAFETY: offset 0 is aligned for `Inner` and the block holds it
    // (`lay.nodes >= size_of::<Inner>()`).
    unsafe { ptr::write(mem as *mut Inner<P>, inner) };
}

impl<P: Precision> Inner<P> {
    /// The zones stored so far plus `extra` more, as a slice of the block.
    ///
    /// # Safety
    /// `base` is this header's block pointer (checked by `handle::header`),
    /// and `zone_count + extra <= max_keep_out` zones have been written.
    pub unsafe fn zones(&self, base: *mut u8, extra: usize) -> &'static [Sphere<P::R>] {
        let n = (self.zone_count as usize).saturating_add(extra);
        // SAFETY: the zone region holds `max_keep_out >= n` slots (checked
        // by the callers), the first `n` written; only shared slices of it
        // exist.
        unsafe {
            core::slice::from_raw_parts(base.add(self.layout.zones) as *const Sphere<P::R>, n)
        }
    }

    /// Writes zone slot `slot`, which no slice covers yet.
    ///
    /// # Safety
    /// `base` is this header's block pointer, and
    /// `zone_count <= slot < max_keep_out`.
    pub unsafe fn put_zone(&self, base: *mut u8, slot: usize, z: Sphere<P::R>) {
        // SAFETY: slot `slot < max_keep_out` lies in the zone region,
        // outside every live slice (those cover `..zone_count`).
        unsafe {
            (base.add(self.layout.zones) as *mut Sphere<P::R>)
                .add(slot)
                .write(z)
        };
    }

    /// Drops the planner, ending its borrows of the arena and the index
    /// storage, then makes those regions and the zone order into slices.
    ///
    /// # Safety
    /// `base` is this header's block pointer, and no slice of the three
    /// regions is alive but the planner's.
    pub unsafe fn take_regions(&mut self, base: *mut u8) -> Regions<P::R> {
        self.planner = None;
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
