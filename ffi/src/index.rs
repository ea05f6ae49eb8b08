//! The nearest-neighbour index in the caller's block: how many `u32` words
//! an index needs for `max_nodes` (reserved at the end of the block and
//! zeroed by init), whether it can serve a configuration, and how it is made
//! over those words.
//!
//! # The index of both precisions
//! Each precision names its index as `Precision::Index` (in `precision.rs`):
//! the exact uniform grid, [`Grid`], which plans the same path bits as the
//! linear scan (the indexes share one tie rule) several times faster on
//! trees of thousands of nodes. The grid takes `max_nodes + max(1,
//! max_nodes / 2)` words (one link per node and at most `max_nodes / 2`
//! cell heads, which `Grid::from_block` splits): 6 bytes per node. Going
//! back to [`Linear`] (0 words) is the two `type Index` lines; the C API
//! and its layout functions do not change.

use dqrrt::{Bounds, Config, ConfigError, Grid, Linear, NearestIndex, Real};

/// An index the C API can place in the caller's block.
pub(crate) trait FfiIndex<R: Real>: NearestIndex<R> + Sized + 'static {
    /// `u32` words of storage for a tree of `max_nodes` nodes; `None` on
    /// overflow.
    fn storage_words(max_nodes: u32) -> Option<usize>;
    /// Whether the index can serve these settings with that storage;
    /// checked by init before it writes anything.
    fn validate(bounds: &Bounds<R>, config: &Config<R>, max_nodes: u32) -> Result<(), ConfigError>;
    /// The index over its storage (zeroed by init, then owned by the index).
    fn over(
        storage: &'static mut [u32],
        config: &Config<R>,
        max_nodes: u32,
    ) -> Result<Self, ConfigError>;
}

impl<R: Real> FfiIndex<R> for Linear {
    fn storage_words(_: u32) -> Option<usize> {
        Some(0)
    }
    fn validate(_: &Bounds<R>, _: &Config<R>, _: u32) -> Result<(), ConfigError> {
        Ok(())
    }
    fn over(_: &'static mut [u32], _: &Config<R>, _: u32) -> Result<Self, ConfigError> {
        Ok(Linear)
    }
}

/// The grid gets [`Grid::max_cells`] heads, the most any problem of that
/// capacity asks for, so the block size depends on the capacities alone (a
/// problem that needs fewer cells leaves the rest unused), plus one link per
/// node.
impl<R: Real> FfiIndex<R> for Grid<'static, R> {
    fn storage_words(max_nodes: u32) -> Option<usize> {
        let n = max_nodes as usize;
        n.checked_add(Grid::<R>::max_cells(n))
    }
    fn validate(bounds: &Bounds<R>, config: &Config<R>, max_nodes: u32) -> Result<(), ConfigError> {
        Grid::check(
            bounds,
            &config.metric(),
            config.neighbour_reach(),
            max_nodes as usize,
        )
    }
    fn over(
        storage: &'static mut [u32],
        config: &Config<R>,
        max_nodes: u32,
    ) -> Result<Self, ConfigError> {
        Grid::from_block(config.neighbour_reach(), max_nodes as usize, storage)
    }
}
