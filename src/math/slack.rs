//! The named rounding slacks: each bound that the crate proves in exact
//! arithmetic and then evaluates in floating point carries one of these, so
//! that a decision made on a computed bound is the one the exact bound makes
//! (a test is skipped, or an input refused, only when that is certain).
//!
//! # Why these sizes
//! - [`rel`] (`64 eps`): every bound it pads is a short expression (a sum of
//!   a few products, a square root, one division) over inputs of the size it
//!   scales with. Each operation rounds by at most `eps/2` relative
//!   (IEEE 754, round to nearest), so such an expression is off by a few
//!   `eps` of its operands' size; 64 is an order of magnitude of room over
//!   the worst count, and still far below anything a planner distinguishes
//!   (at 1 km and `f32`, 64 eps is 8 mm, the resolution is 0.1 m or more).
//! - [`rel_square`] (`16 eps`): the relative error of a squared norm against
//!   a squared limit (a handful of products and sums, no division): a
//!   comparison of squares padded by it never rules out what the unpadded
//!   comparison of distances keeps.
//! - [`NOT_PLANAR`] (`1e-6` rad): how far a planar problem's start or goal
//!   may rotate off the plane's normal. Rotations typed in decimal and
//!   normalised in `f32` are a few `1e-7` off; a genuine out-of-plane
//!   rotation is degrees.
//! - [`HELIX_LENGTH`] (`1e-6` relative): a computed screw track longer than
//!   `pi/2` times its chord by more than this is rounding noise of
//!   coordinates far from the origin, not a helix (an edge with such a track
//!   is refused, never accepted).
//! - [`MAX_EDGE_CHECKS`] (`4e9`): the most checked poses one edge may need,
//!   so that the count fits a `u32` with room to spare.
//!
//! The planar tolerance of a box
//! ([`Bounds::planar_tolerance`](crate::space::Bounds::planar_tolerance))
//! is `rel` of its size: the wobble of an in-plane screw motion, which is
//! planar analytically, is a few roundings of its coordinates.

use crate::math::real::Real;

/// `64 eps`: the relative slack of a short expression (see the module docs).
#[inline(always)]
pub fn rel<R: Real>() -> R {
    R::EPSILON * R::from_f64(64.0)
}

/// `16 eps`: the relative slack of a squared distance against a squared limit.
#[inline(always)]
pub fn rel_square<R: Real>() -> R {
    R::EPSILON * R::from_f64(16.0)
}

/// Largest off-normal component (rad, of the rotation's vector part) that a
/// planar problem's start or goal may have.
pub const NOT_PLANAR: f64 = 1e-6;

/// Relative room over `pi/2` times the chord for a computed screw track.
pub const HELIX_LENGTH: f64 = 1e-6;

/// The most checked poses one edge may need (fits a `u32` with room).
pub const MAX_EDGE_CHECKS: f64 = 4.0e9;
