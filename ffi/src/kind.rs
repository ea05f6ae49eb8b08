//! Which planner a block holds: today's planner of a point chaser among
//! keep-out spheres, or, once a body sphere or a keep-out ellipsoid is
//! given, a planner whose world is a [`BodyWorld`]; the calls the exports
//! make on either ([`LiveRef`], [`LiveMut`]), and how each is validated and
//! built.
//!
//! # No body, no ellipsoid: today's planner
//! A block whose configuration has no room for body spheres and ellipsoids
//! (both capacities 0, the default) holds a [`PointPlanner`], built by
//! [`Planner::new`] exactly as before the body existed. A block with room
//! for them holds [`BodySlots`]: still the [`PointPlanner`] while none has
//! been given, a [`BodyPlanner`] (through [`Planner::with_world`], the zones
//! in the world and none in the problem) once one has. The body world with
//! an empty body is also a point chaser, but its checks are not the sphere
//! world's, so its plans are not today's bits; the point planner keeps them.
//!
//! # Constraints
//! Both planners' worlds are wrapped in a [`ConstrainedWorld`] holding the
//! block's approach and cones (`dqrrt_planner_set_approach`,
//! `..._add_keep_in_cones`, `..._add_keep_out_cones`). With none of them
//! the wrapper answers every question with its inner world's answer (the
//! library's `ConstrainedWorld` docs), so the plans are the bits of the
//! unwrapped world's; `ffi/tests/parity.rs` and `parity_body.rs` compare
//! them with the Rust API's `Planner::new` and
//! `Planner::with_world(BodyWorld)`, `parity_constraints.rs` the
//! constrained plans with `Planner::with_world(ConstrainedWorld)`.

use crate::precision::Precision;
use crate::settings::{Ends, Settings};
use crate::types::{K, dqrrt_config_field as Field, dqrrt_status as Status};
use dqrrt::{
    BodyWorld, ConfigError, ConstrainedWorld, Constraints, Ellipsoid, Node, PathError, Planner,
    Pose, Progress, Real, Sphere, SphereWorld,
};

/// Today's planner: a point chaser among keep-out spheres (under the
/// block's constraints, none by default).
pub(crate) type PointPlanner<P> = Planner<
    'static,
    <P as Precision>::R,
    <P as Precision>::Index,
    K,
    ConstrainedWorld<'static, <P as Precision>::R, SphereWorld<'static, <P as Precision>::R>>,
>;

/// A planner whose world is a chaser body among keep-out spheres and
/// ellipsoids (under the block's constraints).
pub(crate) type BodyPlanner<P> = Planner<
    'static,
    <P as Precision>::R,
    <P as Precision>::Index,
    K,
    ConstrainedWorld<'static, <P as Precision>::R, BodyWorld<'static, <P as Precision>::R>>,
>;

/// A block's live planner, shared: either world.
pub(crate) enum LiveRef<'a, P: Precision> {
    Point(&'a PointPlanner<P>),
    Body(&'a BodyPlanner<P>),
}

/// A block's live planner, exclusive: either world.
pub(crate) enum LiveMut<'a, P: Precision> {
    Point(&'a mut PointPlanner<P>),
    Body(&'a mut BodyPlanner<P>),
}

macro_rules! on_live {
    ($self:expr, $ty:ident, $p:ident => $e:expr) => {
        match $self {
            $ty::Point($p) => $e,
            $ty::Body($p) => $e,
        }
    };
}

/// What the exports ask of a planner: [`Planner`]'s own calls, on the
/// planner of either world (static dispatch).
impl<P: Precision> LiveRef<'_, P> {
    pub fn progress(&self) -> Progress<P::R> {
        on_live!(self, LiveRef, p => p.progress())
    }
    pub fn first_solution_iteration(&self) -> Option<u32> {
        on_live!(self, LiveRef, p => p.first_solution_iteration())
    }
    pub fn path_len(&self) -> Option<usize> {
        on_live!(self, LiveRef, p => p.path_len())
    }
    pub fn path(&self, out: &mut [Pose<P::R>]) -> Result<usize, PathError> {
        on_live!(self, LiveRef, p => p.path(out))
    }
    pub fn dense_path_len(&self, spacing: P::R) -> Result<usize, PathError> {
        on_live!(self, LiveRef, p => p.dense_path_len(spacing))
    }
    pub fn dense_path(&self, spacing: P::R, out: &mut [Pose<P::R>]) -> Result<usize, PathError> {
        on_live!(self, LiveRef, p => p.dense_path(spacing, out))
    }
}

impl<P: Precision> LiveMut<'_, P> {
    pub fn run(&mut self, iterations: u32) {
        on_live!(self, LiveMut, p => { p.run(iterations); })
    }
    pub fn reset(&mut self) {
        on_live!(self, LiveMut, p => p.reset())
    }
    pub fn set_memory(&mut self, prune: bool, reclaim: bool) {
        on_live!(self, LiveMut, p => {
            p.set_pruning(prune);
            p.set_reclaim(reclaim);
        })
    }
    pub fn set_anytime(&mut self, s: crate::api_anytime::Switches) {
        on_live!(self, LiveMut, p => {
            p.set_informed_sampling(s.informed);
            p.set_goal_edge(s.goal_edge);
            p.set_ancestor_shortcut(s.ancestors);
            p.set_k_nearest(s.k_nearest);
            p.set_cost(s.cost);
        })
    }
    pub fn as_ref(&self) -> LiveRef<'_, P> {
        match self {
            LiveMut::Point(p) => LiveRef::Point(p),
            LiveMut::Body(p) => LiveRef::Body(p),
        }
    }
}

/// The planner slots of a block with room for shapes: the point planner
/// while no shape is given, the body world's once one is; at most one
/// holds a planner. Two slots, not an enum of the two planners, so that
/// the point planner is built by one function for both kinds of block,
/// into a slot of today's type (see [`point_into`]).
pub(crate) struct BodySlots<P: Precision> {
    pub point: Option<PointPlanner<P>>,
    pub body: Option<BodyPlanner<P>>,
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
    cons: Constraints<'_, R>,
    ends: &Ends<R>,
) -> Result<(), (Status, Field)> {
    if shapes.is_empty() {
        s.check_in(ends, &ConstrainedWorld::new(SphereWorld::new(zones), cons))
    } else {
        let body = BodyWorld::new(shapes.body, zones, shapes.ellipsoids);
        s.check_in(ends, &ConstrainedWorld::new(body, cons))
    }
}

// The builders write the planner into the block's slot. A planner is
// kilobytes, and each `Result`, `map`, enum variant or `Some` it passes
// through can be one more copy of it on the stack; each builder is one
// function (never inlined into its callers) with one call of the library's
// constructor, which the compiler then inlines, so that its frame is the
// one `rebuild` had before bodies existed (measured: `.ci/no_recursion.sh`).

/// Today's planner into `slot`, with the zone order kept in
/// `storage.order` (the same plan; many zones then cost less per
/// iteration), its sphere world under `cons`: the world
/// [`Planner::new`] makes, ordered as its `order_zones` orders it, so with
/// no constraint the same bits. On error `slot` is left as it was.
#[inline(never)]
pub(crate) fn point_into<P: Precision>(
    slot: &mut Option<PointPlanner<P>>,
    s: &Settings<P::R>,
    zones: &'static [Sphere<P::R>],
    cons: Constraints<'static, P::R>,
    ends: &Ends<P::R>,
    storage: Storage<P>,
) -> Result<(), ConfigError> {
    let mut spheres = SphereWorld::new(zones);
    // `false` (too few or too many zones) leaves the world unordered, as
    // `Planner::order_zones` does
    spheres.order_zones(storage.order);
    match Planner::with_world(
        s.problem(&[], ends),
        s.config,
        storage.nodes,
        storage.index,
        ConstrainedWorld::new(spheres, cons),
    ) {
        Ok(p) => {
            *slot = Some(p);
            Ok(())
        }
        Err(e) => Err(e),
    }
}

/// The body world's planner into `slot` (the zones in the world, none in
/// the problem). On error `slot` is left as it was.
#[inline(never)]
pub(crate) fn body_into<P: Precision>(
    slot: &mut Option<BodyPlanner<P>>,
    s: &Settings<P::R>,
    zones: &'static [Sphere<P::R>],
    shapes: &Shapes<P::R>,
    cons: Constraints<'static, P::R>,
    ends: &Ends<P::R>,
    storage: Storage<P>,
) -> Result<(), ConfigError> {
    match Planner::with_world(
        s.problem(&[], ends),
        s.config,
        storage.nodes,
        storage.index,
        ConstrainedWorld::new(BodyWorld::new(shapes.body, zones, shapes.ellipsoids), cons),
    ) {
        Ok(p) => {
            *slot = Some(p);
            Ok(())
        }
        Err(e) => Err(e),
    }
}
