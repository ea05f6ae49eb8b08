//! The grid's geometry: how the bounds are cut into cubic cells
//! ([`Layout`]: the edge, the cell counts, the rows' axis, a point's cell),
//! and one query's view of it ([`Probe`]): the lower bounds of the
//! translation term from the query to a cell, a row or a ring of cells,
//! padded for rounding (module docs of [`grid`](super), "Queries").

use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;
use crate::space::Bounds;

/// Largest cell count along one axis (keeps cell coordinates exact in `f32`).
pub(super) const MAX_AXIS: u32 = 1 << 20;

/// The cell layout for one set of bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Layout<R> {
    /// The bounds' minimum, along the grid's axes.
    pub(super) origin: [R; 3],
    pub(super) edge: R,
    pub(super) inv_edge: R,
    /// Cells along the grid's axes, the first one (the rows' axis) the
    /// longest.
    pub(super) dims: [u32; 3],
    /// The world axis (0 = x) of each grid axis: the rows run along the
    /// axis with the most cells, so a row's run covers as many cells as
    /// possible (module docs, "Storage"); ties keep the world order.
    pub(super) axes: [u8; 3],
    pub(super) cells: usize,
}

impl<R: Real> Layout<R> {
    /// The layout with the smallest edge `>= edge` (25 % steps) whose cell
    /// count is at most `max_cells`; `None` for bad bounds or no storage.
    pub(super) fn new(bounds: &Bounds<R>, edge: R, max_cells: usize) -> Option<Self> {
        let (lo, hi) = (bounds.min, bounds.max);
        if !(lo.is_finite() && hi.is_finite()) || max_cells == 0 {
            return None;
        }
        let ext = hi - lo;
        if !(ext.x >= R::ZERO && ext.y >= R::ZERO && ext.z >= R::ZERO) {
            return None;
        }
        let longest = ext.x.max(ext.y).max(ext.z);
        let mut e = if edge > R::ZERO && edge.is_finite() {
            edge
        } else {
            longest
        };
        if longest > R::ZERO {
            // no axis may need MAX_AXIS cells or more, whatever edge was asked
            e = e.max(longest / R::from_u32(MAX_AXIS - 1));
        }
        if !(e > R::ZERO) || !(R::ONE / e).is_finite() {
            // a single point, or an edge whose inverse overflows: one cell
            // per axis (extents below 1) or cells of the longest extent
            e = longest.max(R::ONE);
        }
        let step = R::from_f64(1.25);
        // every axis count starts below MAX_AXIS = 2^20, and each round
        // shrinks them by 1/1.25: at most 63 rounds reach one cell per axis
        for _ in 0..1000 {
            let axis = |x: R| -> Option<u32> {
                if x > R::ZERO {
                    let n = (x / e).ceil();
                    if n >= R::from_u32(MAX_AXIS) || !n.is_finite() {
                        None
                    } else {
                        Some(n.to_u32_saturating().max(1))
                    }
                } else {
                    Some(1)
                }
            };
            if let (Some(nx), Some(ny), Some(nz)) = (axis(ext.x), axis(ext.y), axis(ext.z)) {
                let cells = (nx as u64) * (ny as u64) * (nz as u64);
                if cells <= max_cells as u64 {
                    let inv = R::ONE / e;
                    if !(inv > R::ZERO && inv.is_finite()) {
                        return None;
                    }
                    let n = [nx, ny, nz];
                    // the longest first, then the others in world order
                    let first = if nx >= ny && nx >= nz {
                        0
                    } else if ny >= nz {
                        1
                    } else {
                        2
                    };
                    let axes: [u8; 3] = match first {
                        0 => [0, 1, 2],
                        1 => [1, 0, 2],
                        _ => [2, 0, 1],
                    };
                    return Some(Self {
                        origin: axes.map(|a| lo.axis(a.into())),
                        edge: e,
                        inv_edge: inv,
                        dims: axes.map(|a| n.get(usize::from(a)).copied().unwrap_or(1)),
                        axes,
                        cells: cells as usize,
                    });
                }
            }
            e *= step;
            if !e.is_finite() {
                return None;
            }
        }
        None
    }

    /// Continuous cell coordinates of a point along the grid's axes (not
    /// clamped).
    #[inline]
    pub(super) fn coords(&self, p: Vec3<R>) -> [R; 3] {
        let w = p.to_array();
        let at = |i: usize| {
            let a = self.axes.get(i).map_or(i, |&a| usize::from(a));
            let (x, o) = (w.get(a).copied(), self.origin.get(i).copied());
            (x.unwrap_or(R::ZERO) - o.unwrap_or(R::ZERO)) * self.inv_edge
        };
        [at(0), at(1), at(2)]
    }

    /// The cell index along an axis for a coordinate (clamped; NaN gives 0).
    #[inline]
    pub(super) fn axis_cell(u: R, n: u32) -> u32 {
        // truncation toward zero is floor for u >= 0; negatives and NaN give 0
        u.to_u32_saturating().min(n - 1)
    }

    #[inline]
    pub(super) fn cell_of(&self, p: Vec3<R>) -> usize {
        let u = self.coords(p);
        let [nx, ny, nz] = self.dims;
        let (i, j, k) = (
            Self::axis_cell(u[0], nx),
            Self::axis_cell(u[1], ny),
            Self::axis_cell(u[2], nz),
        );
        self.flat(i, j, k)
    }

    #[inline]
    pub(super) fn flat(&self, i: u32, j: u32, k: u32) -> usize {
        let [nx, ny, _] = self.dims;
        i as usize + nx as usize * (j as usize + ny as usize * k as usize)
    }
}

/// How far (cell units) the computed translation term can fall below `w_t`
/// times the true distance beyond the relative slack, through underflow.
///
/// With `u` the smallest subnormal (an upper bound of the absolute error of
/// any operation whose result underflows), the metric's computed `|dt|^2`
/// is at least `d^2 (1 - 5 eps) - 2 sqrt(3) u d - 6 u` for a true distance
/// `d`, so (by `sqrt(a - b) >= sqrt(a) - sqrt(b)` and `sqrt(u d) <= eps d +
/// u / eps`, with `u / eps` far below `sqrt(u)`) its computed square root
/// is at least `d (1 - 6 eps) - 3 sqrt(u)`, and the computed term `w_t
/// sqrt(..)` at least `w_t d (1 - 7 eps) - 3 w_t sqrt(u) - u`. The relative
/// part is within the `16 eps` of `Probe::inv_ew`; so a cell farther than
/// `limit` by that bound plus `(3 sqrt(u) + u / w_t) / edge` cells (here
/// with room: 4 and 2) holds no node whose computed distance is within
/// `limit`. About `1e-22` cells in `f32` for a 1 m edge: it only matters
/// for cells of about `1e-19` m and less (`1e-150` m in `f64`), where
/// squares of coordinate differences underflow.
pub(super) fn underflow_reach<R: Real>(inv_edge: R, w_t: R) -> R {
    let u = R::MIN_POSITIVE * R::EPSILON;
    let up = R::ONE + slack::rel_square::<R>();
    let cells = (R::from_f64(4.0) * u.sqrt() * up + R::TWO * u / w_t) * inv_edge * up;
    // an infinite or NaN floor (a huge inverse edge) only widens the search
    if cells >= R::ZERO { cells } else { R::INFINITY }
}

/// One query's view of the grid: its cell coordinates, its cell, the rounding
/// slack per axis, and the scale from cell units to metric units.
pub(super) struct Probe<R> {
    pub(super) u: [R; 3],
    /// `u` clamped to the grid, `[0, dims]` (NaN stays NaN): the gap to an
    /// end cell, which reaches to infinity, is then 0 from outside too, and
    /// to the others no larger than from `u` (still a lower bound).
    pub(super) uc: [R; 3],
    pub(super) cell: [u32; 3],
    pub(super) slack: [R; 3],
    /// `1 / (edge * w_t)`, rounded up by `16 eps`: a metric distance times
    /// this is at least the gap, in cell units, that the translation term of
    /// a point that far can cross. ([`Grid::searchable`] makes sure that
    /// `edge * w_t` is a normal number, so relative bounds hold.)
    pub(super) inv_ew: R,
}

impl<R: Real> Probe<R> {
    pub(super) fn new(layout: &Layout<R>, metric: &Metric<R>, p: Vec3<R>) -> Self {
        let u = layout.coords(p);
        let d = layout.dims;
        let four_eps = R::EPSILON * R::from_f64(4.0);
        // each gap is shrunk by `f` too: with `g_a` the gaps, `g_a - f` the
        // shrunk ones (where positive), `|g - f| > reach` gives `|g| > reach
        // + f` (`sum (s_a + f)^2 >= (|s| + f)^2` for `s_a >= 0`), the room
        // `underflow_reach` asks for
        let f = underflow_reach(layout.inv_edge, metric.w_t);
        let slack = |a: usize| four_eps * (u[a].abs() + R::from_u32(d[a]) + R::ONE) + f;
        let ew = layout.edge * metric.w_t;
        let uc = |a: usize| u[a].max(R::ZERO).min(R::from_u32(d[a]));
        Self {
            u,
            uc: [uc(0), uc(1), uc(2)],
            cell: [
                Layout::axis_cell(u[0], d[0]),
                Layout::axis_cell(u[1], d[1]),
                Layout::axis_cell(u[2], d[2]),
            ],
            slack: [slack(0), slack(1), slack(2)],
            inv_ew: R::ONE / ew * (R::ONE + slack::rel_square::<R>()),
        }
    }

    /// Gap (cell units, shrunk by the slack, `>= 0`) from the query to cell
    /// `i` of axis `a`; the end cells reach to infinity.
    #[inline]
    pub(super) fn gap(&self, a: usize, i: u32) -> R {
        // from the clamped coordinate: no branch on the end cells (which
        // side the query is on is a coin flip per row), and a NaN gives 0
        let u = self.uc[a];
        let lo = R::from_u32(i);
        let g = R::ZERO.max(lo - u).max(u - (lo + R::ONE));
        // (`max` keeps its receiver on a NaN, here 0)
        R::ZERO.max(g - self.slack[a])
    }

    /// `true` when every point across a gap of `g2` (squared, cell units) is
    /// farther than `limit` in the translation term alone.
    #[inline]
    pub(super) fn beyond(&self, g2: R, limit: R) -> bool {
        g2 > self.budget(limit)
    }

    /// The cells `[lo, hi]` along axis `a` (clamped to `[0, n)`) that can
    /// hold a point whose gap on this axis is at most `sqrt(g2_left)` (cell
    /// units): a superset of those that `gap` keeps.
    #[inline]
    pub(super) fn span(&self, a: usize, n: u32, g2_left: R) -> (u32, u32) {
        let w = g2_left.max(R::ZERO).sqrt() * (R::ONE + slack::rel_square::<R>()) + self.slack[a];
        let u = self.u[a];
        // truncation is floor here: negatives clamp to cell 0 anyway
        (Layout::axis_cell(u - w, n), Layout::axis_cell(u + w, n))
    }

    /// `limit` as a squared gap in cell units (infinite for an infinite limit).
    #[inline]
    pub(super) fn budget(&self, limit: R) -> R {
        // the reach first, then its square: `limit^2` alone would underflow
        // for small limits long before the reach does
        let reach = limit * self.inv_ew;
        reach * reach * (R::ONE + R::EPSILON * R::from_f64(4.0))
    }

    /// Lower bound (cell units) of the gap to every cell of ring `k >= 1`
    /// (Chebyshev distance `k` from the query's cell), or `None` when the ring
    /// has no cell inside the grid.
    pub(super) fn ring_gap(&self, k: u32, dims: [u32; 3]) -> Option<R> {
        let mut best: Option<R> = None;
        for ((&c, &n), &u) in self.cell.iter().zip(dims.iter()).zip(self.u.iter()) {
            // the cell at +k: its lower face is at c + k
            if let Some(ci) = c.checked_add(k)
                && ci < n
            {
                let g = R::from_u32(ci) - u;
                best = Some(best.map_or(g, |b| b.min(g)));
            }
            // the cell at -k: its upper face is at c - k + 1
            if k <= c {
                let g = u - R::from_u32(c - k + 1);
                best = Some(best.map_or(g, |b| b.min(g)));
            }
        }
        let smax = self.slack[0].max(self.slack[1]).max(self.slack[2]);
        best.map(|g| (g - smax).max(R::ZERO))
    }
}
