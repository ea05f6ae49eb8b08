//! The grid's queries: which cells a query visits and in what order (rings
//! of cells near first, or the box around the radius in memory order), the
//! walk along a run of a row's list, and the visitors that turn the offered
//! nodes into a nearest node or a radius set. A cell is skipped only when
//! the lower bound of its translation term ([`Probe`]) is above the limit,
//! so every query returns what the linear scan returns.

use super::layout::{Layout, Probe};
use super::{Grid, NIL, SEGMENT};
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::nn::{Collector, Neighbour, Neighbours, Scorer};
use crate::tree::{Node, NodeId};

impl<R: Real> Grid<'_, R> {
    /// The layout to search with, or `None` to scan linearly.
    #[inline]
    pub(super) fn searchable(&self, metric: &Metric<R>, live: usize) -> Option<&Layout<R>> {
        let l = self.layout.as_ref()?;
        // a tiny tree in many cells: a ring search would visit about
        // `cells / live` empty cells per node it finds, a scan `live` nodes
        let live = live as u64;
        // the cell bounds are relative ones: `edge * w_t` and its inverse
        // must both be normal numbers (a subnormal weight is scanned, and so
        // is a huge one whose product overflows: an infinite `edge * w_t`
        // has the inverse 0, which would make every cell's budget 0 or NaN)
        let ew = l.edge * metric.w_t;
        if self.broken
            || !(metric.w_t > R::ZERO && metric.w_t.is_finite())
            || !(ew >= R::MIN_POSITIVE && R::ONE / ew >= R::MIN_POSITIVE)
            || live * live * 2 < l.cells as u64
        {
            return None;
        }
        Some(l)
    }

    /// Offers every live node of the cells `a..=b` of the row starting at
    /// cell `row` to `v`: one walk per segment, from the head of its first
    /// cell to the head after its last (the end of the list after a
    /// segment's last cell).
    #[inline(always)]
    pub(super) fn scan_run<V: Visitor<R>>(
        &self,
        layout: &Layout<R>,
        live: &[Node<R>],
        row: usize,
        a: u32,
        b: u32,
        v: &mut V,
    ) {
        let d0 = layout.dims[0];
        let mut a = a;
        // `a` moves past a segment each round: at most `d0 / SEGMENT + 1`
        while a <= b && a < d0 {
            let end = (a - a % SEGMENT + SEGMENT).min(d0);
            let last = b.min(end - 1);
            let mut id = self.heads.get(row + a as usize).copied().unwrap_or(NIL);
            let stop = if last + 1 < end {
                self.heads
                    .get(row + last as usize + 1)
                    .copied()
                    .unwrap_or(NIL)
            } else {
                NIL
            };
            // a list visits each live node at most once: the count only
            // guards against a broken one
            for _ in 0..live.len() {
                if id == stop {
                    break;
                }
                let Some(n) = live.get(id as usize) else {
                    break;
                };
                v.node(id, n.pose());
                id = self.next.get(id as usize).copied().unwrap_or(NIL);
            }
            a = last + 1;
        }
    }

    /// Visits the cells in rings of Chebyshev distance `k = 0, 1, ...`
    /// around the query's cell, each cell only when its gap is within
    /// `v.limit()` (re-read as it shrinks), stopping when a whole ring is
    /// beyond it. Near cells come first, so a shrinking limit (the best
    /// distance, or the `cap`-th one) prunes the far ones. Returns `false`
    /// when `sparse_ok` is set and the rings would visit more cells than
    /// there are nodes (the caller then scans the nodes instead).
    #[inline(always)]
    fn rings<V: Visitor<R>>(
        &self,
        layout: &Layout<R>,
        probe: &Probe<R>,
        live: &[Node<R>],
        v: &mut V,
        sparse_ok: bool,
    ) -> bool {
        let dims = layout.dims;
        let [cx, cy, cz] = probe.cell;
        self.scan_run(layout, live, layout.flat(0, cy, cz), cx, cx, v);
        let max_k = dims[0].max(dims[1]).max(dims[2]);
        for k in 1..=max_k {
            let Some(rg) = probe.ring_gap(k, dims) else {
                break;
            };
            if probe.beyond(rg * rg, v.limit()) {
                break;
            }
            let around = |c: u32, n: u32| (c.saturating_sub(k), (c + k).min(n - 1));
            let (z0, z1) = around(cz, dims[2]);
            let (y0, y1) = around(cy, dims[1]);
            let (x0, x1) = around(cx, dims[0]);
            if sparse_ok {
                // a sparse tree: when the cells left to look at outnumber the
                // nodes (an empty cell costs about a third of a scanned node),
                // a scan of every node is cheaper, and gives the same answer
                let span = |a: u32, b: u32| u64::from(b - a + 1);
                if span(x0, x1) * span(y0, y1) * span(z0, z1) > 3 * live.len() as u64 {
                    return false;
                }
            }
            for z in z0..=z1 {
                let gz = probe.gap(2, z);
                let ez = z.abs_diff(cz) == k;
                let left_z = probe.budget(v.limit()) - gz * gz;
                if left_z < R::ZERO {
                    continue;
                }
                let (ya, yb) = probe.span(1, dims[1], left_z);
                for y in y0.max(ya)..=y1.min(yb) {
                    let gy = probe.gap(1, y);
                    let left = probe.budget(v.limit()) - (gz * gz + gy * gy);
                    if left < R::ZERO {
                        continue;
                    }
                    let row = layout.flat(0, y, z);
                    let (a, b) = probe.span(0, dims[0], left);
                    // a face of the ring: the part of the row within reach;
                    // inside the ring's faces: only the row's two ends, each
                    // when in the grid and within reach (selects, not
                    // branches: which kind of row comes next is a coin flip)
                    let face = ez | (y.abs_diff(cy) == k);
                    let left_ok = (k <= cx) & (cx.wrapping_sub(k) >= a);
                    let right_ok = (cx + k < dims[0]) & (cx + k <= b);
                    let (l1, r1) = if face {
                        (a.max(x0), b.min(x1))
                    } else if left_ok {
                        (cx - k, cx - k)
                    } else {
                        (1, 0)
                    };
                    let (l2, r2) = if !face & right_ok {
                        (cx + k, cx + k)
                    } else {
                        (1, 0)
                    };
                    self.scan_run(layout, live, row, l1, r1, v);
                    self.scan_run(layout, live, row, l2, r2, v);
                }
            }
        }
        true
    }
}

impl<R: Real> Grid<'_, R> {
    /// Visits the cells of the box around the radius in memory order, each
    /// row and cell only when its gap is within `v.limit()`: cheaper per cell
    /// than [`rings`](Self::rings) when the limit stays at the radius.
    #[inline(always)]
    fn raster<V: Visitor<R>>(
        &self,
        layout: &Layout<R>,
        probe: &Probe<R>,
        live: &[Node<R>],
        v: &mut V,
    ) {
        let dims = layout.dims;
        let (z0, z1) = probe.span(2, dims[2], probe.budget(v.limit()));
        for z in z0..=z1 {
            let gz = probe.gap(2, z);
            let left_z = probe.budget(v.limit()) - gz * gz;
            if left_z < R::ZERO {
                continue;
            }
            let (y0, y1) = probe.span(1, dims[1], left_z);
            for y in y0..=y1 {
                let gy = probe.gap(1, y);
                let left = probe.budget(v.limit()) - (gz * gz + gy * gy);
                if left < R::ZERO {
                    continue;
                }
                let (x0, x1) = probe.span(0, dims[0], left);
                let row = layout.flat(0, y, z);
                self.scan_run(layout, live, row, x0, x1, v);
            }
        }
    }
}

/// What a query does with the nodes the rings offer it.
pub(super) trait Visitor<R> {
    /// Nodes farther than this (in the metric) are of no use.
    fn limit(&self) -> R;
    /// One node.
    fn node(&mut self, id: NodeId, pose: &Pose<R>);
}

/// The nearest query: the `(distance, id)` minimum.
struct NearestVisitor<'s, 'm, R, const UNIT: bool> {
    scorer: &'s Scorer<'m, R, UNIT>,
    best: Option<Neighbour<R>>,
}

impl<R: Real, const UNIT: bool> Visitor<R> for NearestVisitor<'_, '_, R, UNIT> {
    #[inline(always)]
    fn limit(&self) -> R {
        self.best.map_or(R::INFINITY, |b| b.distance)
    }

    #[inline(always)]
    fn node(&mut self, id: NodeId, pose: &Pose<R>) {
        if let Some(d) = self.scorer.score(pose, self.limit()) {
            let better = match self.best {
                None => d < R::INFINITY,
                Some(b) => d < b.distance || (d == b.distance && id < b.id),
            };
            if better {
                self.best = Some(Neighbour { id, distance: d });
            }
        }
    }
}

impl<R: Real, const K: usize, const UNIT: bool> Visitor<R>
    for Collector<'_, '_, '_, '_, R, K, UNIT>
{
    #[inline(always)]
    fn limit(&self) -> R {
        self.limit
    }

    #[inline(always)]
    fn node(&mut self, id: NodeId, pose: &Pose<R>) {
        Collector::node(self, id, pose);
    }
}

impl<R: Real> Grid<'_, R> {
    /// The nearest query with one kind of scorer: `None` when the rings
    /// gave up on a sparse tree (the caller scans instead).
    #[inline(always)]
    pub(super) fn nearest_with<const UNIT: bool>(
        &self,
        layout: &Layout<R>,
        probe: &Probe<R>,
        live: &[Node<R>],
        scorer: &Scorer<'_, R, UNIT>,
    ) -> Option<Option<Neighbour<R>>> {
        let mut v = NearestVisitor { scorer, best: None };
        self.rings(layout, probe, live, &mut v, true)
            .then_some(v.best)
    }

    /// The radius query with one kind of scorer.
    #[inline(always)]
    pub(super) fn within_with<const K: usize, const UNIT: bool>(
        &self,
        layout: &Layout<R>,
        probe: &Probe<R>,
        live: &[Node<R>],
        scorer: &Scorer<'_, R, UNIT>,
        radius: R,
        out: &mut Neighbours<R, K>,
    ) {
        let limit = radius.min(out.worst());
        let cap = out.cap;
        let mut v = Collector {
            scorer,
            out,
            nodes: live,
            radius,
            limit,
            far2: R::INFINITY,
        };
        // when the last query filled its cap, this one likely will too: then
        // near cells first, so the shrinking `cap`-th distance prunes the rest;
        // otherwise memory order (the same answer either way)
        if self.full_hint.get() {
            self.rings(layout, probe, live, &mut v, false);
        } else {
            self.raster(layout, probe, live, &mut v);
        }
        self.full_hint.set(v.out.len() >= cap);
    }
}
