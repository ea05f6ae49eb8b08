//! Which planner a block holds: today's planner of a point chaser among
//! keep-out spheres, or, once a body sphere or a keep-out ellipsoid is
//! given, a planner whose world is a [`BodyWorld`]; the calls the exports
//! make on either ([`Live`]), and how each is validated and built.
//!
//! # No body, no ellipsoid: today's planner
//! A block whose configuration has no room for body spheres and ellipsoids
//! (both capacities 0, the default) holds a [`PointPlanner`], built by
//! [`Planner::new`] exactly as before the body existed. A block with room
//! for them holds an [`Either`]: still the [`PointPlanner`] while none has
//! been given, a [`BodyPlanner`] (through [`Planner::with_world`], the zones
//! in the world and none in the problem) once one has. The body world with
//! an empty body is also a point chaser, but its checks are not the sphere
//! world's, so its plans are not today's bits; the point planner keeps them.

use crate::precision::Precision;
use crate::settings::{Ends, Settings};
use crate::types::{K, dqrrt_config_field as Field, dqrrt_status as Status};
use dqrrt::{
    BodyWorld, ConfigError, Ellipsoid, NearestIndex, Node, PathError, Planner, Pose, Progress,
    Real, Sphere, World,
};

/// Today's planner: a point chaser among keep-out spheres.
pub(crate) type PointPlanner<P> = Planner<'static, <P as Precision>::R, <P as Precision>::Index, K>;

/// A planner whose world is a chaser body among keep-out spheres and
/// ellipsoids.
pub(crate) type BodyPlanner<P> = Planner<
    'static,
    <P as Precision>::R,
    <P as Precision>::Index,
    K,
    BodyWorld<'static, <P as Precision>::R>,
>;

/// What the exports ask of a block's planner, whatever its world: the
/// inherent calls of [`Planner`], forwarded.
pub(crate) trait Live<R> {
    /// [`Planner::run`].
    fn run(&mut self, iterations: u32);
    /// [`Planner::progress`].
    fn progress(&self) -> Progress<R>;
    /// [`Planner::first_solution_iteration`].
    fn first_solution_iteration(&self) -> Option<u32>;
    /// [`Planner::path_len`].
    fn path_len(&self) -> Option<usize>;
    /// [`Planner::path`].
    fn path(&self, out: &mut [Pose<R>]) -> Result<usize, PathError>;
    /// [`Planner::dense_path_len`].
    fn dense_path_len(&self, spacing: R) -> Result<usize, PathError>;
    /// [`Planner::dense_path`].
    fn dense_path(&self, spacing: R, out: &mut [Pose<R>]) -> Result<usize, PathError>;
    /// [`Planner::reset`].
    fn reset(&mut self);
}

// The inherent methods are named by path: `self.run(..)` would also find
// them first, but a path cannot be mistaken for a call of the trait method
// itself.
impl<R: Real, I: NearestIndex<R>, const N: usize, W: World<R>> Live<R>
    for Planner<'static, R, I, N, W>
{
    #[inline]
    fn run(&mut self, iterations: u32) {
        Planner::run(self, iterations);
    }
    #[inline]
    fn progress(&self) -> Progress<R> {
        Planner::progress(self)
    }
    #[inline]
    fn first_solution_iteration(&self) -> Option<u32> {
        Planner::first_solution_iteration(self)
    }
    #[inline]
    fn path_len(&self) -> Option<usize> {
        Planner::path_len(self)
    }
    #[inline]
    fn path(&self, out: &mut [Pose<R>]) -> Result<usize, PathError> {
        Planner::path(self, out)
    }
    #[inline]
    fn dense_path_len(&self, spacing: R) -> Result<usize, PathError> {
        Planner::dense_path_len(self, spacing)
    }
    #[inline]
    fn dense_path(&self, spacing: R, out: &mut [Pose<R>]) -> Result<usize, PathError> {
        Planner::dense_path(self, spacing, out)
    }
    #[inline]
    fn reset(&mut self) {
        Planner::reset(self);
    }
}

/// The planner of a block with room for body spheres or ellipsoids.
#[allow(clippy::large_enum_variant)] // it lives in the caller's block
pub(crate) enum Either<P: Precision> {
    /// None given: today's planner, bit for bit.
    Point(PointPlanner<P>),
    /// A body sphere or an ellipsoid given.
    Body(BodyPlanner<P>),
}

macro_rules! either {
    ($self:expr, $p:ident => $e:expr) => {
        match $self {
            Either::Point($p) => $e,
            Either::Body($p) => $e,
        }
    };
}

impl<P: Precision> Live<P::R> for Either<P> {
    fn run(&mut self, iterations: u32) {
        either!(self, p => Live::run(p, iterations))
    }
    fn progress(&self) -> Progress<P::R> {
        either!(self, p => Live::progress(p))
    }
    fn first_solution_iteration(&self) -> Option<u32> {
        either!(self, p => Live::first_solution_iteration(p))
    }
    fn path_len(&self) -> Option<usize> {
        either!(self, p => Live::path_len(p))
    }
    fn path(&self, out: &mut [Pose<P::R>]) -> Result<usize, PathError> {
        either!(self, p => Live::path(p, out))
    }
    fn dense_path_len(&self, spacing: P::R) -> Result<usize, PathError> {
        either!(self, p => Live::dense_path_len(p, spacing))
    }
    fn dense_path(&self, spacing: P::R, out: &mut [Pose<P::R>]) -> Result<usize, PathError> {
        either!(self, p => Live::dense_path(p, spacing, out))
    }
    fn reset(&mut self) {
        either!(self, p => Live::reset(p))
    }
}

/// The body spheres (body frame) and keep-out ellipsoids of a block, as
/// slices of it; both empty in a block without room for them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shapes<R: 'static> {
    pub body: &'static [Sphere<R>],
    pub ellipsoids: &'static [Ellipsoid<R>],
}

impl<R> Shapes<R> {
    /// `true` when neither is given: the point planner's case.
    pub fn is_empty(&self) -> bool {
        self.body.is_empty() && self.ellipsoids.is_empty()
    }
}

/// The block storage a planner is built over (made by `block.rs`).
pub(crate) struct Storage<P: Precision> {
    pub nodes: &'static mut [Node<P::R>],
    pub index: P::Index,
    pub order: &'static mut [u16],
}

/// Validates a problem with the library's checks for the planner it will
/// get, building nothing.
pub(crate) fn check<R: Real>(
    s: &Settings<R>,
    zones: &[Sphere<R>],
    shapes: &Shapes<R>,
    ends: &Ends<R>,
) -> Result<(), (Status, Field)> {
    if shapes.is_empty() {
        s.check(zones, ends)
    } else {
        s.check_body(zones, shapes.body, shapes.ellipsoids, ends)
    }
}

/// Today's planner, with the zone order kept in `storage.order` (the same
/// plan; many zones then cost less per iteration).
pub(crate) fn point<P: Precision>(
    s: &Settings<P::R>,
    zones: &'static [Sphere<P::R>],
    ends: &Ends<P::R>,
    storage: Storage<P>,
) -> Result<PointPlanner<P>, ConfigError> {
    let mut p = Planner::new(
        s.problem(zones, ends),
        s.config,
        storage.nodes,
        storage.index,
    )?;
    p.order_zones(storage.order);
    Ok(p)
}

/// The planner of a block with room for body spheres and ellipsoids: the
/// point planner while none is given, else the body world's.
pub(crate) fn either<P: Precision>(
    s: &Settings<P::R>,
    zones: &'static [Sphere<P::R>],
    shapes: &Shapes<P::R>,
    ends: &Ends<P::R>,
    storage: Storage<P>,
) -> Result<Either<P>, ConfigError> {
    if shapes.is_empty() {
        return point(s, zones, ends, storage).map(Either::Point);
    }
    Planner::with_world(
        s.problem(&[], ends),
        s.config,
        storage.nodes,
        storage.index,
        BodyWorld::new(shapes.body, zones, shapes.ellipsoids),
    )
    .map(Either::Body)
}
