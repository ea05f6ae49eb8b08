//! The C API of `dqrrt`: a planner in caller-provided memory, plain
//! `#[repr(C)]` values, and numbered status codes. The header
//! `include/dqrrt.h` is generated from this crate by cbindgen; the contract
//! (memory, NULL, threads, errors, panics) is in the README's C API section.
//!
//! # Guarantees
//! - **No allocation**: the caller gives one memory block per planner
//!   (`dqrrt_planner_size_for` / `dqrrt_planner_align`); nothing else is used
//!   but the stack (a static bound of at most 10.4 KB per call on x86_64,
//!   for a planner with a body; the README's C API section has the
//!   figures).
//! - **No panics, no unwinding** across the boundary: this crate is free of
//!   `unwrap`, `expect`, `panic!` and indexing (denied below), the profiles
//!   use `panic = "abort"`, and the `no-panic-proof` feature turns the
//!   absence of reachable panic paths into a link-time check (see
//!   the README's C API section).
//! - **Errors change nothing**: a call that returns an error leaves the
//!   planner as it was (only the last-error field is updated).
//! - **Deterministic**: the same configuration, shapes, start, goal and
//!   seed give the same path bits as the Rust API (`dqrrt::Planner` with
//!   the linear index and `K = 64`: `Planner::new` for a point chaser among
//!   spheres, `Planner::with_world` with a `BodyWorld` once a body sphere or
//!   a keep-out ellipsoid is given).
//!
//! # Layout
//! Each module uses only those before it in this list:
//! `types` (the C value types), `settings` (C config and problem into the
//! library's values, validated; library errors as C status and field),
//! `index` (the nearest-neighbour index in the block), `precision` (double
//! and float bindings), `kind` (the planner a block holds: today's point
//! chaser among spheres, or a body world), `block` (the memory block's two
//! kinds, layout, header and regions), `handle` (pointer and handle checks), `state` (each export's
//! work as a state machine), `api` (double-precision and shared exports),
//! `api_f32` (float exports), `api_reclaim` (the slot-reuse switches, both
//! precisions), `api_anytime` (the anytime switches, both precisions); `panic` (the optional handler) stands apart.
//! The unsafe code is in `block`, `handle` and `state`, plus the thin
//! forwarding in the API files.

#![no_std]
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

// std supplies the panic handler (and the unwinding personality) unless
// the bare-metal handler is asked for. Cargo builds libraries for test
// binaries with `panic = "unwind"` whatever the profile says, and an
// unwinding static library needs std: so the handler also requires
// `panic = "abort"`, which keeps `--all-features --all-targets` building.
#[cfg(any(test, not(feature = "panic-handler"), not(panic = "abort")))]
extern crate std;

pub mod api;
pub mod api_anytime;
pub mod api_f32;
pub mod api_reclaim;
pub mod api_trajectory;
mod block;
mod handle;
mod index;
mod kind;
mod panic;
mod precision;
mod settings;
mod state;
mod trajectory;
pub mod types;
pub mod types_trajectory;

pub use api::*;
pub use api_anytime::*;
pub use api_f32::*;
pub use api_reclaim::*;
pub use api_trajectory::*;
pub use types::*;
pub use types_trajectory::*;
