//! Shared code of the fuzz targets: a byte decoder (and the matching encoder
//! used to write seed corpora), the planner-problem format, and an
//! independent path re-check that uses only the pose math.
//!
//! Every target follows "decode, validate, run, check invariant, never
//! panic": a panic in this crate's checks is an invariant violation found by
//! the fuzzer, a panic inside `dqrrt` is a library bug.

pub mod bytes;
pub mod check;
pub mod problem;
