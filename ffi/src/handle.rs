//! The checks of every pointer a caller passes: NULL and alignment for
//! values and buffers, and for a planner handle also the magic word of its
//! precision and that the block has not moved since init.

use crate::block::Inner;
use crate::precision::Precision;
use crate::types::dqrrt_status as Status;
use core::mem::align_of;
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

/// Turns a handle into the header, checking NULL, alignment, magic and
/// that the block has not moved.
///
/// # Safety
/// `h` is NULL, or points to at least `size_of::<u64>()` readable bytes;
/// when those hold `P::MAGIC`, to a block initialised by `state::init` and
/// not accessed by anyone else for `'a`.
pub(crate) unsafe fn header<'a, P: Precision>(h: *mut u8) -> Result<&'a mut Inner<P>, Status> {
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
    // SAFETY: the magic says `block::create` wrote an `Inner<P>` here (the contract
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
pub(crate) unsafe fn header_ref<'a, P: Precision>(h: *const u8) -> Result<&'a Inner<P>, Status> {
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
