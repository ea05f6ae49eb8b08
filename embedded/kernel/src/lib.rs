//! The default scenario, the body scenario and the docking scenario,
//! planned the same way everywhere, with a portable hash of the result.
//!
//! The host program (`embedded/host`) and every firmware (`embedded/m4`,
//! `embedded/leon3`, `embedded/r5`) call [`plan`] (the default scenario,
//! `scenarios/multi-obstacle-3d.json`: a point chaser among keep-out
//! spheres), [`plan_body`] (`scenarios/body-multi-obstacle-3d.json`: the
//! same scene with a 7-sphere chaser, in a [`BodyWorld`]) and
//! [`plan_docking`] (`scenarios/docking-approach.json`: the 7-sphere chaser
//! on a final approach to a docking port, in a [`ConstrainedWorld`] around
//! a [`BodyWorld`]: corridor, alignment, keep-in and keep-out cones) with
//! the same seed, iteration budget and precision and print [`Outcome`]'s
//! one-line `Display` (`dqrrt-hash ...`, `dqrrt-hash-body ...` and
//! `dqrrt-hash-docking ...`). Equal lines mean
//! bit-identical planning: the hashes cover every bit of the path's poses
//! and of the whole tree (poses, costs and parent links).
//!
//! # The hash
//! 64-bit FNV-1a over each scalar's IEEE bits in **little-endian** byte order
//! (4 bytes for `f32`, 8 for `f64`), whatever the target's own order, with
//! every NaN first replaced by the canonical quiet NaN: targets disagree on
//! the bits of a NaN they make (x86 `0xffc00000`, ARM `0x7fc00000`, LEON3
//! `0x7fffffff`), and such a difference is not a planning difference.
//! Integers (parent ids) are hashed as 4 little-endian bytes; "no parent" is
//! `u32::MAX`. The path is hashed start first, seven scalars per pose:
//! translation `x, y, z`, then rotation `w, x, y, z` (the order of
//! [`Pose`]'s fields). The tree is hashed node by node in id order: seven
//! pose scalars, the cost, the parent.
//!
//! # Storage
//! Nothing here allocates: the caller passes the node slots (a `static`
//! [`Arena`](dqrrt::Arena) on the targets) and the keep-out zones live on
//! the stack of [`plan`] (the body spheres on that of [`plan_body`], the
//! docking scene's zones, body and cones on that of [`plan_docking`]).
//! The three scenarios can share one arena and one grid storage, one after
//! the other: a planner starts its tree and its index afresh over whatever
//! the storage held. The path is hashed by walking parent links, with no
//! buffer.

#![cfg_attr(not(test), no_std)]
#![cfg_attr(target_arch = "sparc", feature(asm_experimental_arch))] // the markers' `nop`
#![deny(missing_docs)]

pub mod budget;
pub mod firmware;
pub mod scenario;

use core::fmt;
use dqrrt::{
    Alignment, Approach, BodyWorld, Bounds, Config, ConfigError, ConstrainedWorld, Constraints,
    GoalTolerance, Grid, GridStorage, KeepIn, KeepOutCone, NearestIndex, Node, NodeId, Planner,
    Pose, Problem, Progress, Quat, Real, Rewire, Sphere, Steering, Vec3, World,
};

/// The grid index's storage for the default scenario: one cell head per two
/// node slots (what `Grid::required_cells` asks for at most) and one link
/// per node, 6 bytes per node in either precision.
pub type GridWords =
    GridStorage<{ scenario::planner::MAX_NODES / 2 }, { scenario::planner::MAX_NODES }>;

/// The planner every target runs: the exact grid index (the same plan, bit
/// for bit, as the linear scan; the host program checks it).
pub type GridPlanner<'a, R> = Planner<'a, R, Grid<'a, R>>;

/// The body scenario's planner: the grid index, the neighbour scratch of
/// the default planner, and the chaser's body among the keep-out spheres.
pub type BodyGridPlanner<'a, R> = Planner<'a, R, Grid<'a, R>, 64, BodyWorld<'a, R>>;

/// The docking scenario's world: the rendezvous constraints around the
/// chaser's body among the target's keep-out spheres.
pub type DockingWorld<'a, R> = ConstrainedWorld<'a, R, BodyWorld<'a, R>>;

/// The docking scenario's planner: the grid index, the neighbour scratch of
/// the default planner, and the [`DockingWorld`].
pub type DockingGridPlanner<'a, R> = Planner<'a, R, Grid<'a, R>, 64, DockingWorld<'a, R>>;

/// Which scenario a run planned: it names the lines printed for it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scenario {
    /// `multi-obstacle-3d`: a point chaser among 30 keep-out spheres.
    Default,
    /// `body-multi-obstacle-3d`: the same scene with a 7-sphere chaser.
    Body,
    /// `docking-approach`: the 7-sphere chaser's final approach to a port,
    /// with a corridor, an alignment, a keep-in and a keep-out cone.
    Docking,
}

impl Scenario {
    /// The hash line's first word: `dqrrt-hash`, `dqrrt-hash-body` or
    /// `dqrrt-hash-docking`.
    pub const fn hash_tag(self) -> &'static str {
        match self {
            Scenario::Default => "dqrrt-hash",
            Scenario::Body => "dqrrt-hash-body",
            Scenario::Docking => "dqrrt-hash-docking",
        }
    }

    /// The stack line's first word: `dqrrt-stack`, `dqrrt-stack-body` or
    /// `dqrrt-stack-docking`.
    pub const fn stack_tag(self) -> &'static str {
        match self {
            Scenario::Default => "dqrrt-stack",
            Scenario::Body => "dqrrt-stack-body",
            Scenario::Docking => "dqrrt-stack-docking",
        }
    }
}

// ---------------------------------------------------------------------------
// FNV-1a
// ---------------------------------------------------------------------------

/// 64-bit FNV-1a (Fowler, Noll, Vo): tiny, no tables, the same on every
/// target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv1a(u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Self::new()
    }
}

impl Fnv1a {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The empty hash (the offset basis).
    pub const fn new() -> Self {
        Self(Self::OFFSET)
    }

    /// Hashes bytes in order.
    pub fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
    }

    /// Hashes a `u32` as 4 little-endian bytes.
    pub fn u32(&mut self, x: u32) {
        self.bytes(&x.to_le_bytes());
    }

    /// Hashes a scalar: NaN canonicalised, then its `R::BYTES` bytes in
    /// little-endian order.
    pub fn scalar<R: Real>(&mut self, x: R) {
        let bits = canonical_bits(x);
        let le = bits.to_le_bytes();
        // the low R::BYTES bytes of the widened bits are the scalar's bits
        self.bytes(le.get(..R::BYTES).unwrap_or(&le));
    }

    /// Hashes a pose's seven scalars in field order.
    pub fn pose<R: Real>(&mut self, p: &Pose<R>) {
        let t = p.translation;
        let q = p.rotation;
        for x in [t.x, t.y, t.z, q.w, q.x, q.y, q.z] {
            self.scalar(x);
        }
    }

    /// The hash value.
    pub const fn finish(self) -> u64 {
        self.0
    }
}

/// The scalar's bits, with any NaN replaced by the canonical quiet NaN
/// (sign clear, only the top mantissa bit set).
pub fn canonical_bits<R: Real>(x: R) -> u64 {
    if x.is_nan() {
        if R::BYTES == 4 {
            0x7fc0_0000
        } else {
            0x7ff8_0000_0000_0000
        }
    } else {
        x.to_bits_u64()
    }
}

/// The hash of a list of poses (e.g. what [`Planner::path`] writes).
pub fn hash_poses<R: Real>(poses: &[Pose<R>]) -> u64 {
    let mut h = Fnv1a::new();
    for p in poses {
        h.pose(p);
    }
    h.finish()
}

// ---------------------------------------------------------------------------
// The problem
// ---------------------------------------------------------------------------

fn v3<R: Real>(a: [f64; 3]) -> Vec3<R> {
    Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]))
}

fn quat<R: Real>(q: [f64; 4]) -> Quat<R> {
    Quat::new(
        R::from_f64(q[0]),
        R::from_f64(q[1]),
        R::from_f64(q[2]),
        R::from_f64(q[3]),
    )
}

/// The keep-out zones in precision `R`.
pub fn keep_out<R: Real>() -> [Sphere<R>; 30] {
    scenario::KEEP_OUT.map(|(c, r)| Sphere {
        center: v3(c),
        radius: R::from_f64(r),
    })
}

/// The problem over `keep_out` (from [`keep_out`]).
pub fn problem<R: Real>(keep_out: &[Sphere<R>]) -> Problem<'_, R> {
    use scenario::*;
    Problem {
        bounds: Bounds::new(v3(BOUNDS_MIN), v3(BOUNDS_MAX)),
        start: Pose {
            translation: v3(START_POSITION),
            rotation: quat(START_ORIENTATION),
        },
        goal: Pose {
            translation: v3(GOAL_POSITION),
            rotation: quat(GOAL_ORIENTATION),
        },
        goal_tolerance: GoalTolerance {
            translation: R::from_f64(GOAL_TOL_TRANSLATION),
            rotation: R::from_f64(GOAL_TOL_ROTATION),
        },
        keep_out,
    }
}

/// The body spheres of the body scenario (body frame) in precision `R`.
pub fn body_spheres<R: Real>() -> [Sphere<R>; 7] {
    scenario::body::SPHERES.map(|(c, r)| Sphere {
        center: v3(c),
        radius: R::from_f64(r),
    })
}

/// The body scenario's planner settings (its file's `planner` block), with
/// screw steering and `seed`.
pub fn body_config<R: Real>(seed: u64) -> Config<R> {
    use scenario::body::planner::*;
    Config {
        max_step: R::from_f64(MAX_STEP),
        goal_bias: R::from_f64(GOAL_BIAS),
        w_t: R::from_f64(W_T),
        w_r: R::from_f64(W_R),
        edge_resolution: R::from_f64(EDGE_RESOLUTION),
        rewire: Rewire::Fixed(R::from_f64(REWIRE_RADIUS)),
        max_neighbours: MAX_NEIGHBOURS,
        seed,
        steering: Steering::Screw,
    }
}

/// The docking scenario's keep-out spheres (the target) in precision `R`.
pub fn docking_keep_out<R: Real>() -> [Sphere<R>; 7] {
    scenario::docking::KEEP_OUT.map(|(c, r)| Sphere {
        center: v3(c),
        radius: R::from_f64(r),
    })
}

/// The docking scenario's body spheres (body frame) in precision `R`.
pub fn docking_body<R: Real>() -> [Sphere<R>; 7] {
    scenario::docking::BODY_SPHERES.map(|(c, r)| Sphere {
        center: v3(c),
        radius: R::from_f64(r),
    })
}

/// The docking scenario's keep-in cones (the camera on the target).
pub fn docking_keep_in<R: Real>() -> [KeepIn<R>; 1] {
    scenario::docking::KEEP_IN.map(|(b, t, h)| KeepIn {
        body_axis: v3(b),
        target: v3(t),
        half_angle: R::from_f64(h),
    })
}

/// The docking scenario's keep-out cones (the star tracker and the Sun).
pub fn docking_keep_out_cones<R: Real>() -> [KeepOutCone<R>; 1] {
    scenario::docking::KEEP_OUT_CONES.map(|(b, d, h)| KeepOutCone {
        body_axis: v3(b),
        direction: v3(d),
        half_angle: R::from_f64(h),
    })
}

/// The docking scenario's corridor and alignment (its `approach` block;
/// axes as written, the library normalises them).
pub fn docking_approach<R: Real>() -> Approach<R> {
    use scenario::docking::approach::*;
    Approach {
        port: v3(PORT),
        axis: v3(AXIS),
        half_angle: R::from_f64(HALF_ANGLE),
        radius: R::from_f64(RADIUS),
        body_point: v3(BODY_POINT),
        alignment: Some(Alignment {
            body_axis: v3(BODY_AXIS),
            half_angle: R::from_f64(ALIGNMENT_HALF_ANGLE),
        }),
    }
}

/// The docking scenario's problem: its bounds, start, goal and goal
/// region; its own keep-out list empty (the world holds the zones).
pub fn docking_problem<R: Real>() -> Problem<'static, R> {
    use scenario::docking::*;
    Problem {
        bounds: Bounds::new(v3(BOUNDS_MIN), v3(BOUNDS_MAX)),
        start: Pose {
            translation: v3(START_POSITION),
            rotation: quat(START_ORIENTATION),
        },
        goal: Pose {
            translation: v3(GOAL_POSITION),
            rotation: quat(GOAL_ORIENTATION),
        },
        goal_tolerance: GoalTolerance {
            translation: R::from_f64(GOAL_TOL_TRANSLATION),
            rotation: R::from_f64(GOAL_TOL_ROTATION),
        },
        keep_out: &[],
    }
}

/// The docking scenario's planner settings (its file's `planner` block),
/// with screw steering and `seed`.
pub fn docking_config<R: Real>(seed: u64) -> Config<R> {
    use scenario::docking::planner::*;
    Config {
        max_step: R::from_f64(MAX_STEP),
        goal_bias: R::from_f64(GOAL_BIAS),
        w_t: R::from_f64(W_T),
        w_r: R::from_f64(W_R),
        edge_resolution: R::from_f64(EDGE_RESOLUTION),
        rewire: Rewire::Fixed(R::from_f64(REWIRE_RADIUS)),
        max_neighbours: MAX_NEIGHBOURS,
        seed,
        steering: Steering::Screw,
    }
}

/// The docking scenario's parts in precision `R`, in one place on the
/// caller's stack: the world borrows them.
#[derive(Clone, Copy, Debug)]
pub struct DockingScene<R> {
    /// The target's keep-out spheres ([`docking_keep_out`]).
    pub zones: [Sphere<R>; 7],
    /// The chaser's body spheres ([`docking_body`]).
    pub body: [Sphere<R>; 7],
    /// The keep-in cones ([`docking_keep_in`]).
    pub keep_in: [KeepIn<R>; 1],
    /// The keep-out cones ([`docking_keep_out_cones`]).
    pub keep_out: [KeepOutCone<R>; 1],
}

impl<R: Real> DockingScene<R> {
    /// The file's scene in precision `R`.
    pub fn new() -> Self {
        Self {
            zones: docking_keep_out(),
            body: docking_body(),
            keep_in: docking_keep_in(),
            keep_out: docking_keep_out_cones(),
        }
    }

    /// The world over this scene: the constraints around the body world
    /// (no ellipsoids).
    pub fn world(&self) -> DockingWorld<'_, R> {
        ConstrainedWorld::new(
            BodyWorld::new(&self.body, &self.zones, &[]),
            Constraints {
                approach: Some(docking_approach()),
                keep_in: &self.keep_in,
                keep_out: &self.keep_out,
            },
        )
    }
}

impl<R: Real> Default for DockingScene<R> {
    fn default() -> Self {
        Self::new()
    }
}

/// The planner settings of the file, with screw steering and `seed`.
pub fn config<R: Real>(seed: u64) -> Config<R> {
    use scenario::planner::*;
    Config {
        max_step: R::from_f64(MAX_STEP),
        goal_bias: R::from_f64(GOAL_BIAS),
        w_t: R::from_f64(W_T),
        w_r: R::from_f64(W_R),
        edge_resolution: R::from_f64(EDGE_RESOLUTION),
        rewire: Rewire::Fixed(R::from_f64(REWIRE_RADIUS)),
        max_neighbours: MAX_NEIGHBOURS,
        seed,
        steering: Steering::Screw,
    }
}

// ---------------------------------------------------------------------------
// Running and reporting
// ---------------------------------------------------------------------------

/// Hooks around the measured call (`planner.run(n)`): instruction-count
/// markers, stack painting. Both default to nothing.
pub trait Probe {
    /// Called right before `planner.run(n)`.
    fn before_run(&mut self) {}
    /// Called right after it.
    fn after_run(&mut self) {}
}

/// A probe that does nothing (the host).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProbe;

impl Probe for NoProbe {}

/// The two precisions, each with its own non-generic, never-inlined run
/// function so that the stack analysis can find one planning step per
/// precision by name.
pub trait Precision: Real {
    /// `"f32"` or `"f64"`.
    const NAME: &'static str;
    /// `planner.run(n)`, through [`run_f32`] or [`run_f64`].
    fn run(p: &mut GridPlanner<'_, Self>, n: u32) -> Progress<Self>;
    /// The body planner's `run(n)`, through [`run_body_f32`] or
    /// [`run_body_f64`].
    fn run_body(p: &mut BodyGridPlanner<'_, Self>, n: u32) -> Progress<Self>;
    /// The docking planner's `run(n)`, through [`run_docking_f32`] or
    /// [`run_docking_f64`].
    fn run_docking(p: &mut DockingGridPlanner<'_, Self>, n: u32) -> Progress<Self>;
}

impl Precision for f32 {
    const NAME: &'static str = "f32";
    fn run(p: &mut GridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_f32(p, n)
    }
    fn run_body(p: &mut BodyGridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_body_f32(p, n)
    }
    fn run_docking(p: &mut DockingGridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_docking_f32(p, n)
    }
}

impl Precision for f64 {
    const NAME: &'static str = "f64";
    fn run(p: &mut GridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_f64(p, n)
    }
    fn run_body(p: &mut BodyGridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_body_f64(p, n)
    }
    fn run_docking(p: &mut DockingGridPlanner<'_, Self>, n: u32) -> Progress<Self> {
        run_docking_f64(p, n)
    }
}

/// `p.run(n)` in `f32`. Never inlined: its stack bound is "one planning
/// step" (`run` only loops over the iteration).
#[inline(never)]
pub fn run_f32(p: &mut GridPlanner<'_, f32>, n: u32) -> Progress<f32> {
    p.run(n)
}

/// `p.run(n)` in `f64` (see [`run_f32`]).
#[inline(never)]
pub fn run_f64(p: &mut GridPlanner<'_, f64>, n: u32) -> Progress<f64> {
    p.run(n)
}

/// The body planner's `p.run(n)` in `f32`: one planning step of the body
/// scenario for the stack analysis (see [`run_f32`]).
#[inline(never)]
pub fn run_body_f32(p: &mut BodyGridPlanner<'_, f32>, n: u32) -> Progress<f32> {
    p.run(n)
}

/// The body planner's `p.run(n)` in `f64` (see [`run_body_f32`]).
#[inline(never)]
pub fn run_body_f64(p: &mut BodyGridPlanner<'_, f64>, n: u32) -> Progress<f64> {
    p.run(n)
}

/// The docking planner's `p.run(n)` in `f32`: one planning step of the
/// docking scenario for the stack analysis (see [`run_f32`]).
#[inline(never)]
pub fn run_docking_f32(p: &mut DockingGridPlanner<'_, f32>, n: u32) -> Progress<f32> {
    p.run(n)
}

/// The docking planner's `p.run(n)` in `f64` (see [`run_docking_f32`]).
#[inline(never)]
pub fn run_docking_f64(p: &mut DockingGridPlanner<'_, f64>, n: u32) -> Progress<f64> {
    p.run(n)
}

/// What one planning run produced: the line every target prints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome<R> {
    /// The scenario planned (it names the line).
    pub scenario: Scenario,
    /// `"f32"` or `"f64"`.
    pub precision: &'static str,
    /// PRNG seed.
    pub seed: u64,
    /// Iterations run.
    pub iterations: u32,
    /// A node reached the goal region.
    pub solved: bool,
    /// Nodes in the tree.
    pub nodes: u32,
    /// Poses in the best path (0 when unsolved).
    pub path_poses: u32,
    /// Best path cost (infinite when unsolved).
    pub cost: R,
    /// [`hash_poses`] of the best path, start first (the empty hash when
    /// unsolved).
    pub path_hash: u64,
    /// The hash of every node: pose, cost, parent.
    pub tree_hash: u64,
}

impl<R: Real> fmt::Display for Outcome<R> {
    /// `dqrrt-hash f32 seed=1 iterations=4000 solved=true nodes=.. poses=..
    /// cost=.. cost_bits=.. path=.. tree=..` (`dqrrt-hash-body ...` for the
    /// body scenario, `dqrrt-hash-docking ...` for the docking one): one line, identical on every target when planning
    /// was bit-identical.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let width = 2 * R::BYTES;
        write!(
            f,
            "{} {} seed={} iterations={} solved={} nodes={} poses={} cost={} cost_bits={:0w$x} path={:016x} tree={:016x}",
            self.scenario.hash_tag(),
            self.precision,
            self.seed,
            self.iterations,
            self.solved,
            self.nodes,
            self.path_poses,
            self.cost,
            canonical_bits(self.cost),
            self.path_hash,
            self.tree_hash,
            w = width
        )
    }
}

/// The planner for the default scenario over `nodes`, `grid` and
/// `keep_out` (from [`keep_out`]), with the grid index.
pub fn build<'a, R: Real>(
    nodes: &'a mut [Node<R>],
    grid: &'a mut GridWords,
    keep_out: &'a [Sphere<R>],
    seed: u64,
) -> Result<GridPlanner<'a, R>, ConfigError> {
    let index = grid.grid(config::<R>(seed).neighbour_reach());
    build_with(nodes, index, keep_out, seed)
}

/// [`build`] with any index (the host checks the grid against `Linear`).
pub fn build_with<'a, R: Real, I: NearestIndex<R>>(
    nodes: &'a mut [Node<R>],
    index: I,
    keep_out: &'a [Sphere<R>],
    seed: u64,
) -> Result<Planner<'a, R, I>, ConfigError> {
    Planner::new(problem(keep_out), config(seed), nodes, index)
}

/// The body scenario's planner over `nodes` (at most its file's
/// `max_nodes` of them are used), `grid`, the body spheres `body` (from
/// [`body_spheres`]) and the keep-out zones `keep_out` (from [`keep_out`]),
/// with the grid index.
pub fn build_body<'a, R: Real>(
    nodes: &'a mut [Node<R>],
    grid: &'a mut GridWords,
    body: &'a [Sphere<R>],
    keep_out: &'a [Sphere<R>],
    seed: u64,
) -> Result<BodyGridPlanner<'a, R>, ConfigError> {
    let index = grid.grid(body_config::<R>(seed).neighbour_reach());
    build_body_with(nodes, index, body, keep_out, seed)
}

/// [`build_body`] with any index (the host checks the grid against
/// `Linear`). The problem's own keep-out list is empty: the world holds the
/// zones.
pub fn build_body_with<'a, R: Real, I: NearestIndex<R>>(
    nodes: &'a mut [Node<R>],
    index: I,
    body: &'a [Sphere<R>],
    keep_out: &'a [Sphere<R>],
    seed: u64,
) -> Result<Planner<'a, R, I, 64, BodyWorld<'a, R>>, ConfigError> {
    let n = nodes.len().min(scenario::body::planner::MAX_NODES);
    // never `None` (`n <= len`); an empty arena would be refused
    let nodes = nodes.get_mut(..n).unwrap_or_default();
    Planner::with_world(
        problem(&[]),
        body_config(seed),
        nodes,
        index,
        BodyWorld::new(body, keep_out, &[]),
    )
}

/// The docking scenario's planner over `nodes` (at most its file's
/// `max_nodes` of them are used), `grid` and `scene` (from
/// [`DockingScene::new`]), with the grid index.
pub fn build_docking<'a, R: Real>(
    nodes: &'a mut [Node<R>],
    grid: &'a mut GridWords,
    scene: &'a DockingScene<R>,
    seed: u64,
) -> Result<DockingGridPlanner<'a, R>, ConfigError> {
    let index = grid.grid(docking_config::<R>(seed).neighbour_reach());
    build_docking_with(nodes, index, scene, seed)
}

/// [`build_docking`] with any index (the host checks the grid against
/// `Linear`).
pub fn build_docking_with<'a, R: Real, I: NearestIndex<R>>(
    nodes: &'a mut [Node<R>],
    index: I,
    scene: &'a DockingScene<R>,
    seed: u64,
) -> Result<Planner<'a, R, I, 64, DockingWorld<'a, R>>, ConfigError> {
    let n = nodes.len().min(scenario::docking::planner::MAX_NODES);
    // never `None` (`n <= len`); an empty arena would be refused
    let nodes = nodes.get_mut(..n).unwrap_or_default();
    Planner::with_world(
        docking_problem(),
        docking_config(seed),
        nodes,
        index,
        scene.world(),
    )
}

/// The outcome of a default-scenario planner after its run (any index).
pub fn outcome<R: Precision, I: NearestIndex<R>>(p: &Planner<'_, R, I>, seed: u64) -> Outcome<R> {
    outcome_of(p, seed, Scenario::Default)
}

/// The outcome of any planner after its run, reported as `scenario`'s.
pub fn outcome_of<R: Precision, I: NearestIndex<R>, const K: usize, W: World<R>>(
    p: &Planner<'_, R, I, K, W>,
    seed: u64,
    scenario: Scenario,
) -> Outcome<R> {
    let prog = p.progress();
    let nodes = p.nodes();
    let mut path = Fnv1a::new();
    let mut poses = 0u32;
    if let Some(best) = p.best_node() {
        // start first, without a buffer: the i-th pose from the start is
        // (depth - 1 - i) parent links above the best node
        let depth = p.path_len().unwrap_or(0);
        poses = depth as u32;
        for i in 0..depth {
            let mut id: NodeId = best;
            for _ in 0..(depth - 1 - i) {
                id = nodes.get(id as usize).and_then(Node::parent).unwrap_or(id);
            }
            if let Some(n) = nodes.get(id as usize) {
                path.pose(n.pose());
            }
        }
    }
    let mut tree = Fnv1a::new();
    for n in nodes {
        tree.pose(n.pose());
        tree.scalar(n.cost());
        tree.u32(n.parent().unwrap_or(u32::MAX));
    }
    Outcome {
        scenario,
        precision: R::NAME,
        seed,
        iterations: prog.iterations,
        solved: prog.solved,
        nodes: prog.nodes,
        path_poses: poses,
        cost: prog.best_cost,
        path_hash: path.finish(),
        tree_hash: tree.finish(),
    }
}

/// Plans the default scenario with `iterations` iterations over `nodes` and
/// `grid`, calling the probe around `planner.run(iterations)` (and nothing
/// else in between), and reports.
pub fn plan<R: Precision, P: Probe>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
    seed: u64,
    iterations: u32,
    probe: &mut P,
) -> Result<Outcome<R>, ConfigError> {
    let zones = keep_out::<R>();
    let mut planner = build(nodes, grid, &zones, seed)?;
    probe.before_run();
    let _ = R::run(&mut planner, iterations);
    probe.after_run();
    Ok(outcome(&planner, seed))
}

/// Plans the body scenario with `iterations` iterations over `nodes` and
/// `grid` (which may be the ones [`plan`] used before), calling the probe
/// around the planner's `run(iterations)` (and nothing else in between),
/// and reports.
pub fn plan_body<R: Precision, P: Probe>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
    seed: u64,
    iterations: u32,
    probe: &mut P,
) -> Result<Outcome<R>, ConfigError> {
    let zones = keep_out::<R>();
    let body = body_spheres::<R>();
    let mut planner = build_body(nodes, grid, &body, &zones, seed)?;
    probe.before_run();
    let _ = R::run_body(&mut planner, iterations);
    probe.after_run();
    Ok(outcome_of(&planner, seed, Scenario::Body))
}

/// Plans the docking scenario with `iterations` iterations over `nodes`
/// and `grid` (which may be the ones [`plan`] and [`plan_body`] used
/// before), calling the probe around the planner's `run(iterations)` (and
/// nothing else in between), and reports.
pub fn plan_docking<R: Precision, P: Probe>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
    seed: u64,
    iterations: u32,
    probe: &mut P,
) -> Result<Outcome<R>, ConfigError> {
    let scene = DockingScene::<R>::new();
    let mut planner = build_docking(nodes, grid, &scene, seed)?;
    probe.before_run();
    let _ = R::run_docking(&mut planner, iterations);
    probe.after_run();
    Ok(outcome_of(&planner, seed, Scenario::Docking))
}

// ---------------------------------------------------------------------------
// Square-root agreement
// ---------------------------------------------------------------------------

/// xorshift32 (Marsaglia): the check's input bits.
fn next(state: &mut u32) -> u32 {
    let mut x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    x
}

fn agree<R: Real>(a: R, b: R) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits_u64() == b.to_bits_u64()
}

/// Compares the library's `f32` square root ([`Real::sqrt`]: `vsqrt.f32` on
/// ARM hard-float targets) with `libm::sqrtf`, bit for bit (any two NaNs
/// agree), on special values (zeros, subnormals, powers of two, the largest
/// finite, infinities, NaN, negatives) and `n` pseudo-random non-negative
/// bit patterns, which cover every exponent. Returns `(checked, differing)`.
pub fn sqrt_agreement_f32(n: u32) -> (u32, u32) {
    let special = [
        0u32,
        0x8000_0000,
        1,
        2,
        0x007f_ffff,
        0x0080_0000,
        0x3f80_0000,
        0x4000_0000,
        0x4080_0000,
        0x7f7f_ffff,
        0x7f80_0000,
        0xff80_0000,
        0x7fc0_0000,
        0xbf80_0000,
        0x8000_0001,
    ];
    let (mut checked, mut differ) = (0u32, 0u32);
    let mut state = 0x2545_f491;
    let randoms = (0..n).map(|_| next(&mut state) & 0x7fff_ffff);
    for bits in special.into_iter().chain(randoms) {
        let x = f32::from_bits(bits);
        checked += 1;
        if !agree(<f32 as Real>::sqrt(x), libm::sqrtf(x)) {
            differ += 1;
        }
    }
    (checked, differ)
}

/// The same for `f64` ([`Real::sqrt`]: `vsqrt.f64` where the FPU has double
/// precision) against `libm::sqrt`.
pub fn sqrt_agreement_f64(n: u32) -> (u32, u32) {
    let special = [
        0u64,
        0x8000_0000_0000_0000,
        1,
        0x000f_ffff_ffff_ffff,
        0x0010_0000_0000_0000,
        0x3ff0_0000_0000_0000,
        0x4000_0000_0000_0000,
        0x7fef_ffff_ffff_ffff,
        0x7ff0_0000_0000_0000,
        0xfff0_0000_0000_0000,
        0x7ff8_0000_0000_0000,
        0xbff0_0000_0000_0000,
    ];
    let (mut checked, mut differ) = (0u32, 0u32);
    let mut state = 0x9e37_79b9;
    let randoms = (0..n)
        .map(|_| ((u64::from(next(&mut state)) << 32) | u64::from(next(&mut state))) & !(1 << 63));
    for bits in special.into_iter().chain(randoms) {
        let x = f64::from_bits(bits);
        checked += 1;
        if !agree(<f64 as Real>::sqrt(x), libm::sqrt(x)) {
            differ += 1;
        }
    }
    (checked, differ)
}

#[cfg(test)]
mod tests;
