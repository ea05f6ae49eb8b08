//! The checks of every pointer a caller passes: NULL and alignment for
//! values and buffers, and for a planner handle also the magic word of its
//! precision (which also says the block's kind) and that the block has not
//! moved since init.

use crate::block::{BodyKind, Inner, Kind, PointKind, block_align};
use crate::precision::Precision;
use crate::types::dqrrt_status as Status;
use core::ptr;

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

/// The header of a live block, of either kind.
pub(crate) enum Block<'a, P: Precision> {
    Point(&'a mut Inner<P, PointKind>),
    Body(&'a mut Inner<P, BodyKind>),
}

/// Shared-access twin of [`Block`].
pub(crate) enum BlockRef<'a, P: Precision> {
    Point(&'a Inner<P, PointKind>),
    Body(&'a Inner<P, BodyKind>),
}

/// The kind of the live block at `h` by its magic word, after the NULL and
/// alignment checks; `Ok(true)` for a body block.
///
/// # Safety
/// `h` is NULL or points to at least `size_of::<u64>()` readable bytes.
unsafe fn kind_of<P: Precision>(h: *const u8) -> Result<bool, Status> {
    if h.is_null() {
        return Err(Status::NullPointer);
    }
    if !(h as usize).is_multiple_of(block_align::<P>()) {
        return Err(Status::BadAlignment);
    }
    // SAFETY: non-NULL, aligned for both headers hence for `u64`, and
    // readable by the contract; a u64 has no invalid bit patterns.
    let magic = unsafe { ptr::read(h as *const u64) };
    if magic == <PointKind as Kind<P>>::MAGIC {
        Ok(false)
    } else if magic == <BodyKind as Kind<P>>::MAGIC {
        Ok(true)
    } else {
        Err(Status::NotInitialized)
    }
}

/// The header of kind `K` at `h`, checked not moved.
///
/// # Safety
/// `h` holds `K::MAGIC`, so `block::create::<P, K>` wrote an `Inner<P, K>`
/// there (the contract rules out forged magic words), and the caller has
/// exclusive access for `'a`.
unsafe fn live<'a, P: Precision, K: Kind<P>>(h: *mut u8) -> Result<&'a mut Inner<P, K>, Status> {
    // SAFETY: the contract above.
    let inner = unsafe { &mut *(h as *mut Inner<P, K>) };
    if inner.base != h as usize {
        return Err(Status::MemoryMoved);
    }
    Ok(inner)
}

/// Shared-access twin of [`live`].
///
/// # Safety
/// As [`live`], with shared access.
unsafe fn live_ref<'a, P: Precision, K: Kind<P>>(h: *const u8) -> Result<&'a Inner<P, K>, Status> {
    // SAFETY: the contract above.
    let inner = unsafe { &*(h as *const Inner<P, K>) };
    if inner.base != h as usize {
        return Err(Status::MemoryMoved);
    }
    Ok(inner)
}

/// Turns a handle into the header, checking NULL, alignment, magic (of
/// either kind) and that the block has not moved.
///
/// # Safety
/// `h` is NULL, or points to at least `size_of::<u64>()` readable bytes;
/// when those hold a magic word of `P`, to a block initialised by
/// `state::init` and not accessed by anyone else for `'a`.
pub(crate) unsafe fn header<'a, P: Precision>(h: *mut u8) -> Result<Block<'a, P>, Status> {
    // SAFETY: forwarded; the magic word says which header `create` wrote.
    unsafe {
        if kind_of::<P>(h)? {
            live::<P, BodyKind>(h).map(Block::Body)
        } else {
            live::<P, PointKind>(h).map(Block::Point)
        }
    }
}

/// Shared-access twin of [`header`].
///
/// # Safety
/// As [`header`], with shared access: no other call is mutating the block.
pub(crate) unsafe fn header_ref<'a, P: Precision>(h: *const u8) -> Result<BlockRef<'a, P>, Status> {
    // SAFETY: as in `header`, shared.
    unsafe {
        if kind_of::<P>(h)? {
            live_ref::<P, BodyKind>(h).map(BlockRef::Body)
        } else {
            live_ref::<P, PointKind>(h).map(BlockRef::Point)
        }
    }
}
