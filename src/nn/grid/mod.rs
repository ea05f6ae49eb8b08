//! Exact uniform-grid index over the translation.
//!
//! # Storage
//! Two caller-provided `u32` arrays and nothing else: one head per cell and
//! one "next" link per node. Each row of cells is one linked list, its
//! cells in order along the row and each cell's nodes in decreasing id
//! order (until a removal relinks a node: "Removal" below); a cell's head is the row's first node at or after that cell. So
//! the cells `a..=b` of a row are one walk, from the head of `a` to the
//! head of `b + 1`: the list's length, which no branch predictor can guess,
//! ends one loop per row instead of one per cell (a list per cell made that
//! exit most of a run's mispredicted branches: docs/performance-journal.md,
//! item 15). The
//! rows run along the axis with the most cells (a plane `x = const` gets
//! rows along `y`, not rows of one cell), and a row longer than 64 cells is
//! cut into lists of 64, so that an insert, which walks back over the empty
//! cells before its own, does at most 64 steps of it. With the planner's
//! node arena that is `4 + 4 * cells / capacity` bytes per node.
//!
//! # Removal
//! When the planner removes a node, the tree's last node takes its id
//! ([`swap_remove`](NearestIndex::swap_remove)): the grid unlinks the
//! removed node and the moved one, and links the moved one again under its
//! new id, in the cell its pose gives (the same cell: the layout did not
//! change). Unlinking mirrors linking: the cell's head, the empty cells
//! before it in its segment that started at the node (at most 64), and the
//! predecessor, found along the cell's nodes or the previous non-empty
//! cell's. A relinked id goes to the front of its cell's part, so after
//! removals a cell's nodes are no longer in id order; no answer depends on
//! the order in which a query is offered the nodes (module docs of
//! [`nn`](super), "Why both indexes give the same bits"), and a re-layout
//! relinks in id order again.
//! [`Grid::required_cells`] sizes the heads for a problem, [`Grid::new`] takes
//! two slices, [`Grid::from_block`] splits one block (the C API's shape), and
//! [`GridStorage`] holds both arrays with the sizes in the type.
//!
//! # Cell size
//! The cube edge is `L / 3` with `L = max(rewire radius, max_step) / w_t`
//! (for the shrinking radius, `max_step`): the translation reach of the
//! radius query, so one query looks at about `7^3` small cells instead of
//! `3^3` cells eight times the volume of the ball. The edge grows (by 25 %
//! steps) until the cells fit the heads given; [`Grid::required_cells`] asks
//! for at most `capacity / 2` of them (at most 2 bytes per node). An axis of
//! zero extent (a planar problem) gets one layer of cells.
//!
//! # Growth
//! That edge suits a full tree; a young one would be spread over mostly
//! empty cells, and a nearest query walks every empty cell within its reach.
//! So the grid starts with at most 64 cells and, each time the tree doubles
//! from 128 nodes on, lays the cells out again with at most one cell per
//! node (the same rule for the edge, with that smaller cell budget), until
//! the layout of the full storage is reached. The planner calls
//! [`grow`](NearestIndex::grow) after every insert; a re-layout relinks every
//! node in id order (`O(nodes + cells)`, about `2 capacity` node relinks over
//! a whole run), so each cell's nodes stay in decreasing id order and the
//! answers do not change: any layout gives the exact answer.
//!
//! # Queries
//! Both queries read poses from the node slice and evaluate candidates with
//! [`distance_within`](super::distance_within), so they return exactly what
//! [`Linear`](super::Linear) returns (same nearest, same tie rule, same
//! radius set): a cell is skipped only when a lower bound of the translation
//! term of every point in it, `w_t * distance-to-cell`, is above the limit.
//! - both visit rings of cells at Chebyshev distance `k = 0, 1, ...` around
//!   the query's cell, near cells first, stopping when the ring's lower bound
//!   exceeds the limit: for `nearest` the best distance found, for `within`
//!   the radius or, once `cap` neighbours are kept, the largest kept
//!   distance (in a dense tree that prunes most of the radius ball).
//!
//! While every node inserted since the reset has a unit rotation (computed
//! `|q|^2` within 64 eps of 1, as the planner's always are), candidates are
//! scored with bounds whose norm terms are per-query constants
//! (`Scorer::for_unit_nodes`, same answers); one other node puts the grid
//! on the general bound until the next reset.
//!
//! The bounds are computed in cell units, where a node's cell is
//! `floor((x - min) / edge)`: a per-axis slack of `4 eps (|u| + dims + 1)`
//! covers the rounding of that formula for the node and the query, a
//! relative `16 eps` covers the rest, and an absolute term covers underflow
//! in the metric's squares (`underflow_reach`; it only matters for cells
//! below about `1e-19` m in `f32`). The outermost cells also hold anything
//! beyond the bounds (they are treated as reaching to infinity), so any pose,
//! even outside the bounds, is found.
//!
//! Cost: a query visits the cells whose box is within its reach, at most
//! every cell once; a tree of fewer than `sqrt(cells / 2)` nodes is scanned
//! linearly instead (same answer, fewer empty cells).

mod layout;
mod search;

use super::linear::{scan_nearest, scan_within};
use super::{NearestIndex, Neighbour, Neighbours, Scorer, is_unit};
use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::space::Bounds;
use crate::tree::{Node, NodeId};
use core::cell::Cell;
use layout::{Layout, Probe};

/// The "no node" link of the row lists.
const NIL: u32 = u32::MAX;

/// Cells per node slot asked for by [`Grid::required_cells`]: `1/2`.
const CELLS_PER_NODE_DIV: usize = 2;

/// Most cells of one row list (a power of two): a longer row is cut into
/// lists of this many cells, so that an insert walks back over at most
/// this many empty cells however long the row (module docs, "Storage").
const SEGMENT: u32 = 64;

/// Cells of a new grid (see the module docs, "Growth"); the first re-layout
/// comes at twice this many nodes.
const FIRST_CELLS: u32 = 64;

/// The exact grid index (see the module docs). Borrowed storage; made by
/// [`Grid::new`], [`Grid::from_block`] or [`GridStorage::grid`], then handed
/// to [`Planner::new`](crate::Planner::new), which calls
/// [`reset`](NearestIndex::reset).
#[derive(Debug)]
pub struct Grid<'a, R> {
    heads: &'a mut [u32],
    next: &'a mut [u32],
    /// The edge asked for (from the configuration).
    edge: R,
    layout: Option<Layout<R>>,
    /// The bounds of the last reset (for re-laying the cells out as the tree grows).
    bounds: Option<Bounds<R>>,
    /// The node count at which [`grow`](NearestIndex::grow) lays the cells out again.
    grow_at: u32,
    /// One past the highest id inserted.
    len: u32,
    /// An insert broke the contract (id out of order or storage too small):
    /// queries scan linearly until the next reset.
    broken: bool,
    /// Every node inserted since the reset had a unit rotation (within a
    /// few `eps`; the planner's always do): the queries' bounds then skip
    /// the per-node norm ([`Scorer::for_unit_nodes`]).
    unit: bool,
    /// The last radius query filled its cap (a hint for the visiting order
    /// only; it never changes an answer). A `Cell`, so a `Grid` is `Send`
    /// but not `Sync`: an atomic would do, but LEON3 (SPARC V8) has no byte
    /// atomics and would need `__atomic_load_1` from the firmware.
    full_hint: Cell<bool>,
}

impl<'a, R: Real> Grid<'a, R> {
    /// The cube edge for queries of translation reach `reach` (m): a third
    /// of it (see the module docs).
    pub fn preferred_edge(reach: R) -> R {
        reach / R::from_f64(3.0)
    }

    /// Cell heads to give [`new`](Self::new) for these bounds, this query
    /// reach and node capacity: the count at the preferred edge, but at most
    /// `capacity / 2` (at least 1). Fewer heads also work (the cells get
    /// larger); more are not used.
    pub fn required_cells(bounds: &Bounds<R>, reach: R, capacity: usize) -> usize {
        Layout::new(
            bounds,
            Self::preferred_edge(reach),
            Self::max_cells(capacity),
        )
        .map_or(1, |l| l.cells)
    }

    /// The most cell heads [`required_cells`](Self::required_cells) asks
    /// for, whatever the bounds: `max(1, capacity / 2)`. Storage of this many
    /// heads plus `capacity` links fits every problem of that capacity.
    pub fn max_cells(capacity: usize) -> usize {
        (capacity / CELLS_PER_NODE_DIV).max(1)
    }

    /// `Ok` when a grid over [`max_cells`](Self::max_cells) heads and
    /// `capacity` links can serve these bounds, this metric and this query
    /// reach: what [`reset`](NearestIndex::reset) checks besides the
    /// storage's length, so that a caller can refuse before it writes
    /// anything (the C API's init does).
    pub fn check(
        bounds: &Bounds<R>,
        metric: &Metric<R>,
        reach: R,
        capacity: usize,
    ) -> Result<(), ConfigError> {
        let edge = Self::preferred_edge(reach);
        check_setup(
            bounds,
            metric.w_t,
            edge,
            Self::max_cells(capacity),
            capacity,
        )
    }

    /// `u32` words for [`from_block`](Self::from_block): the cells of
    /// [`required_cells`](Self::required_cells) plus one link per node.
    pub fn required_words(bounds: &Bounds<R>, reach: R, capacity: usize) -> usize {
        Self::required_cells(bounds, reach, capacity).saturating_add(capacity)
    }

    /// A grid over `heads` (one per cell; any length `>= 1`) and `next` (one
    /// per node slot: at least the planner's capacity), for queries of
    /// translation reach `reach` (m; the planner's is
    /// [`Config::neighbour_reach`](crate::Config::neighbour_reach)). The
    /// layout is made in [`reset`](NearestIndex::reset), which reports
    /// storage that is too small.
    pub fn new(reach: R, heads: &'a mut [u32], next: &'a mut [u32]) -> Self {
        Self {
            heads,
            next,
            edge: Self::preferred_edge(reach),
            layout: None,
            bounds: None,
            grow_at: 0,
            len: 0,
            broken: false,
            unit: true,
            full_hint: Cell::new(false),
        }
    }

    /// A grid over one block of `u32` words: the last `capacity` words are
    /// the node links, the rest the cell heads. `Err(IndexSetup)` when the
    /// block has no room for one head plus the links.
    pub fn from_block(
        reach: R,
        capacity: usize,
        block: &'a mut [u32],
    ) -> Result<Self, ConfigError> {
        let cut = block
            .len()
            .checked_sub(capacity)
            .filter(|&c| c >= 1)
            .ok_or(ConfigError::IndexSetup)?;
        let (heads, next) = block
            .split_at_mut_checked(cut)
            .ok_or(ConfigError::IndexSetup)?;
        Ok(Self::new(reach, heads, next))
    }

    /// The cell edge in use (after a successful reset; it shrinks as the
    /// tree grows, see the module docs).
    pub fn edge(&self) -> Option<R> {
        self.layout.map(|l| l.edge)
    }

    /// Cells along x, y and z in use (after a successful reset; they grow
    /// with the tree).
    pub fn dims(&self) -> Option<[u32; 3]> {
        self.layout.map(|l| {
            // in world order (x, y, z); the layout keeps the rows' axis first
            let mut d = [1; 3];
            for (&a, &n) in l.axes.iter().zip(l.dims.iter()) {
                if let Some(slot) = d.get_mut(usize::from(a)) {
                    *slot = n;
                }
            }
            d
        })
    }

    /// `true` after a successful reset while every insert and removal kept
    /// to the contract; `false` once one did not (an id out of order, a
    /// removal of a node the grid does not hold): the queries then scan
    /// the nodes linearly, still exact, until the next reset.
    pub fn lists_intact(&self) -> bool {
        self.layout.is_some() && !self.broken
    }

    /// Bytes of index storage in use: the heads in use (more as the tree
    /// grows) plus the links.
    pub fn bytes_used(&self) -> usize {
        (self.layout.map_or(0, |l| l.cells) + self.next.len()) * core::mem::size_of::<u32>()
    }

    /// Links node `id` into `cell` of `layout`, at the front of the cell's
    /// part of its row's list (module docs, "Storage"); `false` when either
    /// is out of the storage or the list is not as it should be. Walks back
    /// over the empty cells before `cell` in its segment (they now start at
    /// `id`; at most [`SEGMENT`] of them) and along the previous non-empty
    /// cell's nodes to its tail, which now links to `id`.
    #[inline]
    fn link(&mut self, layout: &Layout<R>, cell: usize, id: NodeId) -> bool {
        // the first cell of this cell's segment of its row
        let d0 = layout.dims[0].max(1) as usize;
        let row = cell - cell % d0 % SEGMENT as usize;
        let (Some(&old), Some(n)) = (self.heads.get(cell), self.next.get_mut(id as usize)) else {
            return false;
        };
        *n = old;
        let mut c = cell;
        let mut tail_of = None;
        loop {
            // `c` is `cell` or an empty cell before it, whose head was `old`
            if let Some(h) = self.heads.get_mut(c) {
                *h = id;
            }
            if c == row {
                break;
            }
            c -= 1;
            match self.heads.get(c) {
                Some(&h) if h == old => {}
                Some(&h) => {
                    tail_of = Some(h);
                    break;
                }
                None => return false,
            }
        }
        // the last node of the non-empty cell before: it pointed at `old`
        let Some(mut t) = tail_of else { return true };
        for _ in 0..self.next.len() {
            let Some(nx) = self.next.get_mut(t as usize) else {
                return false;
            };
            if *nx == old {
                *nx = id;
                return true;
            }
            t = *nx;
        }
        false
    }

    /// Unlinks node `id` from `cell` of `layout` (the reverse of
    /// [`link`](Self::link)); `false` when it is not found there.
    #[inline]
    fn unlink(&mut self, layout: &Layout<R>, cell: usize, id: NodeId) -> bool {
        let d0 = layout.dims[0].max(1) as usize;
        let row = cell - cell % d0 % SEGMENT as usize;
        let (Some(&head), Some(&after)) = (self.heads.get(cell), self.next.get(id as usize)) else {
            return false;
        };
        // the node before `id` in the list: inside its cell, or the tail of
        // the previous non-empty cell of the segment
        let mut pred = None;
        if head == id {
            // `cell` and the empty cells before it that started at `id` now
            // start at what followed it
            let mut c = cell;
            loop {
                if let Some(h) = self.heads.get_mut(c) {
                    *h = after;
                }
                if c == row {
                    break;
                }
                c -= 1;
                match self.heads.get(c) {
                    Some(&h) if h == id => {}
                    Some(&h) => {
                        pred = Some(h);
                        break;
                    }
                    None => return false,
                }
            }
            if pred.is_none() {
                return true;
            }
        } else {
            pred = Some(head);
        }
        let Some(mut t) = pred else { return true };
        for _ in 0..self.next.len() {
            let Some(nx) = self.next.get_mut(t as usize) else {
                return false;
            };
            if *nx == id {
                *nx = after;
                return true;
            }
            if *nx == NIL {
                return false;
            }
            t = *nx;
        }
        false
    }
}

/// What a grid of `cells` heads needs of the bounds, the translation weight
/// and the node capacity (the shared part of [`Grid::check`] and `reset`).
fn check_setup<R: Real>(
    bounds: &Bounds<R>,
    w_t: R,
    edge: R,
    cells: usize,
    capacity: usize,
) -> Result<(), ConfigError> {
    if capacity >= NIL as usize || !(w_t > R::ZERO && w_t.is_finite()) {
        return Err(ConfigError::IndexSetup);
    }
    Layout::new(bounds, edge, cells)
        .map(|_| ())
        .ok_or(ConfigError::IndexSetup)
}

impl<R: Real> NearestIndex<R> for Grid<'_, R> {
    fn reset(
        &mut self,
        bounds: &Bounds<R>,
        metric: &Metric<R>,
        capacity: usize,
    ) -> Result<(), ConfigError> {
        self.layout = None;
        self.len = 0;
        self.broken = false;
        self.unit = true;
        if capacity > self.next.len() {
            return Err(ConfigError::IndexSetup);
        }
        // validate against the full storage, then start coarse
        check_setup(bounds, metric.w_t, self.edge, self.heads.len(), capacity)?;
        let layout = Layout::new(
            bounds,
            self.edge,
            self.heads.len().min(FIRST_CELLS as usize),
        )
        .ok_or(ConfigError::IndexSetup)?;
        if let Some(h) = self.heads.get_mut(..layout.cells) {
            h.fill(NIL);
        }
        self.layout = Some(layout);
        self.bounds = Some(*bounds);
        self.grow_at = 2 * FIRST_CELLS;
        Ok(())
    }

    fn insert(&mut self, id: NodeId, pose: &Pose<R>) {
        let Some(layout) = self.layout else { return };
        if id < self.len || id == NIL {
            self.broken = true;
            return;
        }
        self.unit &= is_unit(&pose.rotation);
        if self.link(&layout, layout.cell_of(pose.translation), id) {
            self.len = id + 1;
        } else {
            self.broken = true;
        }
    }

    fn swap_remove(&mut self, id: NodeId, nodes: &[Node<R>]) -> bool {
        let Some(last) = self.len.checked_sub(1) else {
            return false;
        };
        if id > last || nodes.len() != self.len as usize {
            return false;
        }
        self.len = last;
        let Some(layout) = self.layout.filter(|_| !self.broken) else {
            // the queries scan `nodes[..len]`: nothing else to follow
            return true;
        };
        let cell = |n: Option<&Node<R>>| n.map(|n| layout.cell_of(n.pose().translation));
        let (Some(gone), Some(moved)) =
            (cell(nodes.get(id as usize)), cell(nodes.get(last as usize)))
        else {
            self.broken = true;
            return true;
        };
        let ok = self.unlink(&layout, gone, id)
            && (id == last || (self.unlink(&layout, moved, last) && self.link(&layout, moved, id)));
        // a list that is not as it should be: scan until the next reset
        self.broken |= !ok;
        true
    }

    fn grow(&mut self, nodes: &[Node<R>]) {
        if self.broken || self.len < self.grow_at {
            return;
        }
        let (Some(old), Some(bounds)) = (self.layout, self.bounds) else {
            return;
        };
        // one cell per node now, two nodes per cell at the next re-layout
        self.grow_at = self.grow_at.saturating_mul(2);
        let max = self.heads.len().min(self.len as usize);
        let Some(layout) = Layout::new(&bounds, self.edge, max) else {
            return;
        };
        if layout.cells <= old.cells {
            return;
        }
        let Some(live) = nodes.get(..self.len as usize) else {
            self.broken = true;
            return;
        };
        if let Some(h) = self.heads.get_mut(..layout.cells) {
            h.fill(NIL);
        }
        for (id, n) in live.iter().enumerate() {
            // in range (`cell < layout.cells <= heads.len()`, `id < len <=
            // next.len()`) and the chains are built here, so this holds; if
            // it did not, the queries would scan instead
            if !self.link(&layout, layout.cell_of(n.pose().translation), id as NodeId) {
                self.broken = true;
                return;
            }
        }
        self.layout = Some(layout);
    }

    fn nearest(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
    ) -> Option<Neighbour<R>> {
        let live = nodes.get(..self.len as usize).unwrap_or(nodes);
        let Some(layout) = self.searchable(metric, live.len()) else {
            return scan_nearest(live, metric, query);
        };
        let probe = Probe::new(layout, metric, query.translation);
        let found = match Scorer::for_unit_nodes(metric, query).filter(|_| self.unit) {
            Some(scorer) => self.nearest_with(layout, &probe, live, &scorer),
            None => self.nearest_with(layout, &probe, live, &Scorer::new(metric, query)),
        };
        found.unwrap_or_else(|| scan_nearest(live, metric, query))
    }

    fn within<const K: usize>(
        &self,
        nodes: &[Node<R>],
        metric: &Metric<R>,
        query: &Pose<R>,
        radius: R,
        out: &mut Neighbours<R, K>,
    ) {
        let live = nodes.get(..self.len as usize).unwrap_or(nodes);
        let Some(layout) = self.searchable(metric, live.len()) else {
            return scan_within(live, metric, query, radius, out);
        };
        if !(radius >= R::ZERO) {
            return;
        }
        let probe = Probe::new(layout, metric, query.translation);
        match Scorer::for_unit_nodes(metric, query).filter(|_| self.unit) {
            Some(scorer) => self.within_with(layout, &probe, live, &scorer, radius, out),
            None => self.within_with(
                layout,
                &probe,
                live,
                &Scorer::new(metric, query),
                radius,
                out,
            ),
        }
    }
}

/// Grid storage with its sizes in the type, for a `static` or a stack
/// planner: `CELLS` heads and `NODES` links (the planner's capacity).
#[derive(Clone, Debug)]
pub struct GridStorage<const CELLS: usize, const NODES: usize> {
    heads: [u32; CELLS],
    next: [u32; NODES],
}

impl<const CELLS: usize, const NODES: usize> GridStorage<CELLS, NODES> {
    /// Empty storage (`CELLS == 0` is refused at compile time).
    pub const fn new() -> Self {
        const { assert!(CELLS > 0, "a grid needs at least one cell") };
        Self {
            heads: [NIL; CELLS],
            next: [NIL; NODES],
        }
    }

    /// A grid over this storage for queries of translation reach `reach`
    /// ([`Grid::new`]).
    pub fn grid<R: Real>(&mut self, reach: R) -> Grid<'_, R> {
        Grid::new(reach, &mut self.heads, &mut self.next)
    }
}

impl<const CELLS: usize, const NODES: usize> Default for GridStorage<CELLS, NODES> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::search::Visitor;
    use super::*;
    use crate::math::quat::Quat;
    use crate::math::vec3::Vec3;
    use crate::nn::Linear;
    use crate::rng::Rng;
    use crate::tree::Tree;

    /// The scenario files' query reach (`max(rewire radius 20, max_step 8) / w_t`).
    const REACH: f64 = 20.0;

    /// The scenario files' metric.
    fn metric() -> Metric<f64> {
        Metric::new(1.0, 10.0)
    }

    /// Nodes at random poses in `b` (plus a few outside it and a few duplicates).
    fn cloud(n: usize, b: &Bounds<f64>, seed: u64, planar: bool) -> Vec<Node<f64>> {
        let mut rng = Rng::new(seed);
        let mut slots = vec![Node::EMPTY; n];
        let mut poses = Vec::with_capacity(n);
        for i in 0..n {
            let mut t = rng.point_in_box(b.min, b.max);
            if i % 17 == 3 {
                t.x += 30.0; // beyond the bounds
            }
            let q = if planar {
                rng.rotation_about(Vec3::new(0.0, 0.0, 1.0))
            } else {
                rng.rotation()
            };
            let p = if i % 11 == 5 && i > 0 {
                poses[i - 1]
            } else {
                Pose {
                    translation: t,
                    rotation: q,
                }
            };
            poses.push(p);
        }
        {
            let mut tree = Tree::with_root(&mut slots, poses[0]).unwrap_or_else(|| unreachable!());
            for p in &poses[1..] {
                let _ = tree.push(*p, 0.0, 0);
            }
        }
        slots
    }

    /// A grid over a 600-node cloud in `b`, grown as the planner grows it,
    /// answers as the scan does.
    fn check_agree(b: Bounds<f64>, planar: bool, heads_len: usize) {
        let nodes = cloud(600, &b, 9, planar);
        let mut heads = vec![0u32; heads_len];
        let mut next = vec![0u32; nodes.len()];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric(), nodes.len()), Ok(()));
        for (i, n) in nodes.iter().enumerate() {
            g.insert(i as NodeId, n.pose());
            g.grow(&nodes);
        }
        let radii = [(20.0, 64usize), (8.0, 5), (60.0, 64), (0.0, 3)];
        assert_agrees(&g, &nodes, &b, 77, 300, &radii);
    }

    #[test]
    fn agrees_with_linear_in_3d() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 100.0));
        check_agree(b, false, 4096);
        // few heads: larger cells, same answers
        check_agree(b, false, 7);
    }

    /// Rows run along the axis with the most cells, whichever it is.
    #[test]
    fn agrees_with_linear_when_longest_along_y_or_z() {
        let o = Vec3::new(0.0, 0.0, 0.0);
        for hi in [
            Vec3::new(20.0, 30.0, 100.0),
            Vec3::new(30.0, 100.0, 20.0),
            Vec3::new(0.0, 100.0, 60.0),
            Vec3::new(10.0, 1000.0, 10.0),
        ] {
            check_agree(Bounds::new(o, hi), false, 4096);
        }
        let mut heads = [0u32; 4096];
        let mut next = [0u32; 8];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        let b = Bounds::new(o, Vec3::new(20.0, 30.0, 100.0));
        assert_eq!(g.reset(&b, &metric(), 8), Ok(()));
        assert_eq!(g.layout.map(|l| l.axes), Some([2, 0, 1]));
        let d = g.dims().unwrap_or_default();
        assert!(d[2] > d[1] && d[1] > d[0], "{d:?} in x, y, z order");
    }

    #[test]
    fn agrees_with_linear_when_planar() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 0.0));
        check_agree(b, true, 4096);
    }

    /// `queries` queries of every kind (in the bounds, outside them, at a
    /// node's pose: distance 0 and ties) agree with the scan at
    /// `nodes.len()` nodes, for each `(radius, cap)` of `radii`.
    fn assert_agrees(
        g: &Grid<'_, f64>,
        nodes: &[Node<f64>],
        b: &Bounds<f64>,
        seed: u64,
        queries: usize,
        radii: &[(f64, usize)],
    ) {
        let metric = metric();
        let mut rng = Rng::new(seed);
        let n = nodes.len();
        for t in 0..queries {
            let mut q = Pose {
                translation: rng.point_in_box(b.min, b.max),
                rotation: rng.rotation(),
            };
            if t % 7 == 0 {
                q.translation = q.translation + Vec3::new(-50.0, 10.0, 0.0);
            }
            if t % 9 == 0 {
                q = *nodes[t % n].pose();
            }
            assert_eq!(
                g.nearest(nodes, &metric, &q),
                Linear.nearest(nodes, &metric, &q),
                "{n} nodes, query {t}"
            );
            for &(radius, cap) in radii {
                let mut a: Neighbours<f64, 64> = Neighbours::new(cap);
                let mut l: Neighbours<f64, 64> = Neighbours::new(cap);
                g.within(nodes, &metric, &q, radius, &mut a);
                Linear.within(nodes, &metric, &q, radius, &mut l);
                a.finish(nodes, &metric, &q);
                l.finish(nodes, &metric, &q);
                assert_eq!(
                    a.as_slice(),
                    l.as_slice(),
                    "{n} nodes, query {t} radius {radius}"
                );
            }
        }
    }

    #[test]
    fn growing_tree_gets_finer_cells_and_the_same_answers() {
        for planar in [false, true] {
            let hi = Vec3::new(100.0, 100.0, if planar { 0.0 } else { 100.0 });
            let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), hi);
            let nodes = cloud(1500, &b, 21, planar);
            let mut heads = vec![0u32; 2048];
            let mut next = vec![0u32; nodes.len()];
            let mut g = Grid::new(REACH, &mut heads, &mut next);
            assert_eq!(g.reset(&b, &metric(), nodes.len()), Ok(()));
            let cells = |g: &Grid<'_, f64>| g.dims().map_or(0, |d| d.iter().product::<u32>());
            let mut seen = vec![cells(&g)];
            for (i, n) in nodes.iter().enumerate() {
                g.insert(i as NodeId, n.pose());
                g.grow(&nodes);
                let live = i + 1;
                if [1, 20, 127, 128, 129, 300, 513, 1024, 1500].contains(&live) {
                    let radii = [(20.0, 64), (45.0, 6)];
                    assert_agrees(&g, &nodes[..live], &b, live as u64, 60, &radii);
                    seen.push(cells(&g));
                }
            }
            // coarse while young, then finer as the tree grows, never past
            // the storage or one cell per node at the last re-layout
            assert!(seen[0] <= FIRST_CELLS, "{seen:?}");
            assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
            assert!(seen[seen.len() - 1] > 2 * seen[0], "{seen:?}");
            assert!(seen.iter().all(|&c| c <= 1024), "{seen:?}");
        }
    }

    /// Records what a walk offers.
    struct Seen(Vec<NodeId>);

    impl Visitor<f64> for Seen {
        fn limit(&self) -> f64 {
            f64::INFINITY
        }
        fn node(&mut self, id: NodeId, _: &Pose<f64>) {
            self.0.push(id);
        }
    }

    /// Every run of cells of every row is walked as exactly its cells'
    /// nodes, in cell order and decreasing ids within a cell: after inserts
    /// into every position of a row (first, last, between, empty rows) and
    /// after each re-layout.
    #[test]
    fn each_run_of_a_row_walks_exactly_its_cells_nodes() {
        let z_long = Vec3::new(20.0, 30.0, 100.0);
        for (planar, heads_len, hi) in [
            (false, 4096, Vec3::new(100.0, 100.0, 100.0)),
            (true, 4096, Vec3::new(100.0, 100.0, 0.0)),
            (false, 7, Vec3::new(100.0, 100.0, 100.0)),
            (false, 4096, z_long),
            // rows of 150 cells: cut into lists of SEGMENT
            (false, 4096, Vec3::new(1000.0, 10.0, 10.0)),
        ] {
            let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), hi);
            let nodes = cloud(700, &b, 31, planar);
            let mut heads = vec![0u32; heads_len];
            let mut next = vec![0u32; nodes.len()];
            let mut g = Grid::new(REACH, &mut heads, &mut next);
            assert_eq!(g.reset(&b, &metric(), nodes.len()), Ok(()));
            let mut layouts = 0;
            for (i, n) in nodes.iter().enumerate() {
                g.insert(i as NodeId, n.pose());
                let before = g.layout;
                g.grow(&nodes);
                let live = i + 1;
                if before != g.layout || [1, 2, 3, 10, 50, 700].contains(&live) {
                    layouts += usize::from(before != g.layout);
                    let Some(l) = g.layout else {
                        panic!("no layout")
                    };
                    assert!(!g.broken);
                    let cell = |id: NodeId| l.cell_of(nodes[id as usize].pose().translation);
                    let d0 = l.dims[0];
                    for row in (0..l.cells).step_by(d0 as usize) {
                        for a in 0..d0 {
                            for z in a..d0 {
                                let mut seen = Seen(Vec::new());
                                g.scan_run(&l, &nodes[..live], row, a, z, &mut seen);
                                let mut want: Vec<NodeId> = (0..live as NodeId)
                                    .filter(|&id| {
                                        (row + a as usize..=row + z as usize).contains(&cell(id))
                                    })
                                    .collect();
                                want.sort_by_key(|&id| (cell(id), core::cmp::Reverse(id)));
                                assert_eq!(
                                    seen.0, want,
                                    "{live} nodes, row {row}, cells {a}..={z}"
                                );
                            }
                        }
                    }
                }
            }
            assert!(layouts >= 1 || heads_len < 64, "{layouts} re-layouts");
            if hi.x > 500.0 {
                let d = g.dims().unwrap_or_default();
                assert!(d[0] > SEGMENT, "{d:?}: rows of several segments");
            }
        }
    }

    /// Removal with relabelling ([`NearestIndex::swap_remove`]) mixed with
    /// inserts and re-layouts: every run of cells of every row walks
    /// exactly the live nodes of its cells, in cell order, each once, and
    /// the lists stay intact (no fallback to the scan); the removed and the
    /// old last id are gone from the lists.
    #[test]
    fn removal_keeps_each_run_exactly_its_cells_live_nodes() {
        for (planar, heads_len, hi) in [
            (false, 4096, Vec3::new(100.0, 100.0, 100.0)),
            (true, 4096, Vec3::new(100.0, 100.0, 0.0)),
            (false, 7, Vec3::new(100.0, 100.0, 100.0)),
            (false, 4096, Vec3::new(1000.0, 10.0, 10.0)),
        ] {
            let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), hi);
            let pool = cloud(900, &b, 37, planar);
            let mut nodes: Vec<Node<f64>> = Vec::new();
            let mut heads = vec![0u32; heads_len];
            let mut next = vec![0u32; 600];
            let mut g = Grid::new(REACH, &mut heads, &mut next);
            assert_eq!(g.reset(&b, &metric(), 600), Ok(()));
            let mut rng = Rng::new(5);
            let mut fresh = pool.iter();
            let mut removed = 0;
            for step in 0..1400 {
                let r: f64 = rng.unit();
                // more inserts than removals early, the other way round late
                let insert_p = if step < 700 { 0.75 } else { 0.35 };
                if (r < insert_p || nodes.len() < 2) && nodes.len() < 600 {
                    let Some(n) = fresh.next() else { break };
                    g.insert(nodes.len() as NodeId, n.pose());
                    nodes.push(*n);
                    g.grow(&nodes);
                } else if nodes.len() > 1 {
                    let id =
                        ((rng.unit::<f64>() * nodes.len() as f64) as usize).min(nodes.len() - 1);
                    assert!(g.swap_remove(id as NodeId, &nodes));
                    nodes.swap_remove(id);
                    removed += 1;
                }
                assert!(!g.broken, "step {step}");
                if step % 97 != 0 && step != 1399 {
                    continue;
                }
                let Some(l) = g.layout else {
                    panic!("no layout")
                };
                let cell = |id: NodeId| l.cell_of(nodes[id as usize].pose().translation);
                let d0 = l.dims[0];
                for row in (0..l.cells).step_by(d0 as usize) {
                    for a in 0..d0 {
                        for z in (a..d0).step_by(3) {
                            let mut seen = Seen(Vec::new());
                            g.scan_run(&l, &nodes, row, a, z, &mut seen);
                            let cells: Vec<usize> = seen.0.iter().map(|&id| cell(id)).collect();
                            assert!(cells.windows(2).all(|w| w[0] <= w[1]), "cell order");
                            let mut got = seen.0.clone();
                            got.sort_unstable();
                            let want: Vec<NodeId> = (0..nodes.len() as NodeId)
                                .filter(|&id| {
                                    (row + a as usize..=row + z as usize).contains(&cell(id))
                                })
                                .collect();
                            assert_eq!(got, want, "step {step}, row {row}, cells {a}..={z}");
                        }
                    }
                }
            }
            assert!(removed > 300, "{removed} removals");
            // and the queries, against the scan
            let radii = [(20.0, 64usize), (8.0, 5), (60.0, 64), (0.0, 3)];
            assert_agrees(&g, &nodes, &b, 78, 200, &radii);
        }
    }

    /// Translations so small that the metric's squares underflow: the
    /// computed translation term is then below the true distance by more
    /// than any relative slack (0 for `dz^2` under the smallest subnormal),
    /// and a cell may only be skipped on a bound of the computed term.
    fn agrees_when_squares_underflow<R: Real>(scale: f64) {
        let s = R::from_f64(scale);
        let b = Bounds::new(
            Vec3::new(R::ZERO, R::ZERO, R::ZERO),
            Vec3::new(R::ZERO, R::ZERO, s),
        );
        // cells of s / 60: a translation term of a few cells is far below
        // the rotation term (`w_r = s`, half angles of about 0.1-1.5)
        let reach = s / R::from_f64(20.0);
        let metric = Metric::new(R::ONE, s);
        let mut rng = Rng::new(11);
        let n = 300;
        let poses: Vec<Pose<R>> = (0..n)
            .map(|_| Pose {
                translation: Vec3::new(R::ZERO, R::ZERO, s * rng.uniform(R::ZERO, R::ONE)),
                rotation: rng.rotation(),
            })
            .collect();
        let mut slots = vec![Node::EMPTY; n];
        {
            let Some(mut tree) = Tree::with_root(&mut slots, poses[0]) else {
                panic!("no root")
            };
            for p in &poses[1..] {
                let _ = tree.push(*p, R::ZERO, 0);
            }
        }
        let mut heads = vec![0u32; 4096];
        let mut next = vec![0u32; n];
        let mut g = Grid::new(reach, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric, n), Ok(()));
        for (i, nd) in slots.iter().enumerate() {
            g.insert(i as NodeId, nd.pose());
            g.grow(&slots);
        }
        assert!(g.dims().is_some_and(|d| d[2] >= 30), "{:?}", g.dims());
        for t in 0..200 {
            let q = Pose {
                translation: Vec3::new(R::ZERO, R::ZERO, s * rng.uniform(R::ZERO, R::ONE)),
                rotation: rng.rotation(),
            };
            assert_eq!(
                g.nearest(&slots, &metric, &q),
                Linear.nearest(&slots, &metric, &q),
                "query {t}"
            );
            let mut a: Neighbours<R, 64> = Neighbours::new(8);
            let mut l: Neighbours<R, 64> = Neighbours::new(8);
            g.within(&slots, &metric, &q, s * R::from_f64(0.3), &mut a);
            Linear.within(&slots, &metric, &q, s * R::from_f64(0.3), &mut l);
            a.finish(&slots, &metric, &q);
            l.finish(&slots, &metric, &q);
            assert_eq!(a.as_slice(), l.as_slice(), "query {t}");
        }
    }

    #[test]
    fn agrees_with_linear_when_squares_underflow() {
        agrees_when_squares_underflow::<f32>(1e-30);
        agrees_when_squares_underflow::<f64>(1e-200);
    }

    #[test]
    fn planar_bounds_get_one_layer() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 0.0));
        let mut heads = [0u32; 4096];
        let mut next = [0u32; 8];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric(), 8), Ok(()));
        assert_eq!(g.dims().map(|d| d[2]), Some(1));
    }

    #[test]
    fn too_small_storage_is_an_error_not_a_panic() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0));
        let mut heads = [0u32; 0];
        let mut next = [0u32; 4];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric(), 4), Err(ConfigError::IndexSetup));
        let mut heads = [0u32; 4];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric(), 5), Err(ConfigError::IndexSetup));
        let mut block = [0u32; 4];
        assert!(Grid::from_block(REACH, 4, &mut block).is_err());
    }

    #[test]
    fn check_says_what_reset_over_max_cells_storage_does() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 100.0));
        let planar = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 0.0));
        let inverted = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, -1.0, 100.0));
        let nan = Bounds::new(
            Vec3::new(0.0, f64::NAN, 0.0),
            Vec3::new(100.0, 100.0, 100.0),
        );
        let infinite = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(f64::INFINITY, 1.0, 1.0));
        let m = metric();
        let cases = [
            (b, m, REACH, true),
            (planar, m, REACH, true),
            (inverted, m, REACH, false),
            (nan, m, REACH, false),
            (b, Metric::new(0.0, 10.0), REACH, false),
            (b, Metric::new(f64::INFINITY, 10.0), REACH, false),
            // cells of 1e-312 m in a 100 m box: the edge grows until they fit
            (b, m, 1.4e-312, true),
            (infinite, m, REACH, false),
        ];
        for (k, (bounds, metric, reach, ok)) in cases.iter().enumerate() {
            for capacity in [1usize, 2, 300, 4096] {
                let checked = Grid::check(bounds, metric, *reach, capacity);
                let mut heads = vec![0u32; Grid::<f64>::max_cells(capacity)];
                let mut next = vec![0u32; capacity];
                let mut g = Grid::new(*reach, &mut heads, &mut next);
                let reset = g.reset(bounds, metric, capacity);
                assert_eq!(checked, reset, "case {k}, capacity {capacity}");
                assert_eq!(checked.is_ok(), *ok, "case {k}, capacity {capacity}");
            }
        }
    }

    #[test]
    fn required_cells_respects_the_per_node_cap() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1000.0, 1000.0, 1000.0));
        let c = Grid::required_cells(&b, REACH, 50_000);
        assert!(c <= 25_000 && c > 1000, "{c}");
        let mut block = vec![0u32; Grid::required_words(&b, REACH, 50_000)];
        let mut g = Grid::from_block(REACH, 50_000, &mut block).unwrap_or_else(|_| unreachable!());
        assert_eq!(g.reset(&b, &metric(), 50_000), Ok(()));
        let cells = |g: &Grid<'_, f64>| {
            g.dims()
                .map(|d| d[0] as usize * d[1] as usize * d[2] as usize)
        };
        assert!(cells(&g).is_some_and(|n| n <= FIRST_CELLS as usize));
        // a full tree has every head in use
        let nodes = cloud(50_000, &b, 5, false);
        for (i, n) in nodes.iter().enumerate() {
            g.insert(i as NodeId, n.pose());
            g.grow(&nodes);
        }
        assert_eq!(cells(&g), Some(c));
    }

    #[test]
    fn out_of_order_insert_falls_back_to_exact_scan() {
        let b = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(10.0, 10.0, 10.0));
        let nodes = cloud(50, &b, 3, false);
        let mut heads = [0u32; 64];
        let mut next = [0u32; 50];
        let mut g = Grid::new(REACH, &mut heads, &mut next);
        assert_eq!(g.reset(&b, &metric(), 50), Ok(()));
        for i in (0..50u32).rev() {
            g.insert(i, nodes[i as usize].pose());
        }
        let q = Pose {
            translation: Vec3::new(5.0, 5.0, 5.0),
            rotation: Quat::IDENTITY,
        };
        assert_eq!(
            g.nearest(&nodes, &metric(), &q),
            Linear.nearest(&nodes, &metric(), &q)
        );
    }
}
