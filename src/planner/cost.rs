//! The cost of an edge: the seed paper's chord metric between the edge's
//! end poses (the default), or the length of the motion actually flown
//! ([`Cost`], chosen with [`Planner::set_cost`]).
//!
//! # Why the motion cost keeps every bound exact
//! The motion cost of an edge `a -> b` is `w_t` times the arc length of the
//! translation along the flown motion (the helix of a screw edge, the line
//! of a decoupled edge) plus the metric's rotation term `w_r acos|q1.q2|`
//! (both steerings turn along the shortest arc, so that term is the flown
//! rotation's). A curve is at least as long as its chord, so the motion
//! cost is at least the metric distance; it is computed as the larger of
//! the two, so that this holds to the bit despite rounding. Everything the
//! planner takes from the metric as a bound therefore stays one:
//! - the nearest-neighbour index's distances (exact or lower bounds) are
//!   lower bounds of edge costs, so choose-parent goes through candidates in
//!   order of `cost + metric` and stops once that lower bound is no better
//!   than the cheapest true cost of a free edge found (branch and bound: the
//!   result is the cheapest free candidate under the true cost), and
//!   rewiring's filter on `cost + metric` keeps every neighbour that the
//!   true cost could improve;
//! - pruning's and reclaiming's `h` and the informed set use the metric's
//!   distances to the goal region; a path of motion cost `c` has chord cost
//!   at most `c`, and by the metric's triangle inequality every pose on it
//!   is in the informed set of `c` and has `cost + h <= c`: both stay
//!   admissible;
//! - the shortcut, the ancestor shortcut and the goal edge compare true
//!   costs (they no longer rely on the triangle inequality, which helix
//!   lengths need not satisfy) and propagation recomputes subtrees with
//!   the same edge cost, so a node's cost is always the sum of its path's
//!   edge costs.
//!
//! With [`Cost::Chord`] every call is the metric's, in the same order as
//! before the option existed: the plans are bit-identical.

use super::{Metric, Pose, Real};
use crate::space::{Edge, Steering};

/// What an edge costs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Cost {
    /// The metric between the edge's end poses, `w_t |dt| + w_r acos|q1.q2|`
    /// (the seed paper's; the default).
    #[default]
    Chord,
    /// `w_t` times the translation's arc length along the flown motion (the
    /// helix of a screw edge; a decoupled edge's line, where it equals the
    /// chord) plus the same rotation term.
    Motion,
}

/// The cost of the edge `a -> b` flown with `steering`.
#[inline]
pub(super) fn edge_cost<R: Real>(
    cost: Cost,
    steering: Steering,
    metric: &Metric<R>,
    a: &Pose<R>,
    b: &Pose<R>,
) -> R {
    let chord = metric.distance(a, b);
    match cost {
        Cost::Chord => chord,
        Cost::Motion => {
            let flown = metric.w_t * Edge::new(steering, a, b).translation_length()
                + metric.rotation_term(a, b);
            // at least the chord to the bit: the metric stays a lower bound
            flown.max(chord)
        }
    }
}
