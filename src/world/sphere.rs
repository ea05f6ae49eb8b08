//! The default world: keep-out spheres and the bounds, for a point chaser
//! (its attitude never makes a pose invalid). Every edge of one iteration is
//! checked against the zones gathered around the iteration's new pose
//! ([`NearZones`], see [`zones`](super::zones)), with the broad phase of
//! [`sphere_edge`](super::sphere_edge).

use super::sphere_edge::check_edge;
use super::zones::{NearZones, ZoneOrder};
use super::{Clearance, EdgeQuery, Limits, Scope, World};
use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::vec3::Vec3;

/// A spherical keep-out zone: a valid path keeps every pose's translation
/// strictly outside.
///
/// # Storage
/// `#[repr(C)]`: `center` then `radius`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Sphere<R> {
    /// Center (m).
    pub center: Vec3<R>,
    /// Radius (m), positive.
    pub radius: R,
}

impl<R: Real> Sphere<R> {
    /// `true` when the center is finite and the radius positive and finite.
    pub fn is_valid(&self) -> bool {
        self.center.is_finite() && self.radius.is_finite() && self.radius > R::ZERO
    }
}

/// Zones remembered per iteration (more than this: all are tested).
const NEAR: usize = 64;

/// Keep-out spheres (borrowed) and the zones one iteration can meet.
#[derive(Clone, Copy, Debug)]
pub struct SphereWorld<'a, R> {
    spheres: &'a [Sphere<R>],
    /// The zones that can matter for the prepared iteration's edges.
    near: NearZones<NEAR>,
    /// The zones in order along one axis, for gathering them (none until
    /// [`order_zones`](Self::order_zones)).
    order: ZoneOrder<'a, R>,
}

impl<'a, R: Real> SphereWorld<'a, R> {
    /// A world of these zones ([`World::validate`] checks them).
    pub const fn new(spheres: &'a [Sphere<R>]) -> Self {
        Self {
            spheres,
            near: NearZones::new(),
            order: ZoneOrder::NONE,
        }
    }

    /// The zones.
    pub fn spheres(&self) -> &'a [Sphere<R>] {
        self.spheres
    }

    /// Keeps the zones' indices in `storage` (one `u16` per zone), in order
    /// along the axis their centres spread most on, so that each iteration
    /// reads only the zones in a slab around its new pose instead of all of
    /// them. Plans are the same bits either way. Returns `false` and leaves
    /// everything as it was for fewer than [`ZoneOrder::MIN_ZONES`] zones
    /// (reading them all is as cheap), more than 65,536, or a `storage`
    /// shorter than the zone count.
    pub fn order_zones(&mut self, storage: &'a mut [u16]) -> bool {
        match ZoneOrder::new(self.spheres, storage) {
            Some(o) => {
                self.order = o;
                true
            }
            None => false,
        }
    }

    /// `true` when the translation clears every zone by more than `margin`.
    #[inline]
    fn clear_of_all(&self, p: Vec3<R>, margin: R) -> bool {
        self.spheres.iter().all(|s| {
            let r = s.radius + margin;
            (p - s.center).norm_squared() > r * r
        })
    }
}

impl<R: Real> World<R> for SphereWorld<'_, R> {
    /// The edges' check counts are bounded by the configuration's own check
    /// ([`Config::validate`](crate::Config::validate)): a point chaser's
    /// sweep is its translation.
    fn validate(&self, _: &Limits<R>) -> Result<(), ConfigError> {
        if self.spheres.iter().all(Sphere::is_valid) {
            Ok(())
        } else {
            Err(ConfigError::KeepOutInvalid)
        }
    }

    #[inline]
    fn is_valid(&self, pose: &Pose<R>) -> bool {
        self.clear_of_all(pose.translation, R::ZERO)
    }

    #[inline]
    fn clearance(&self, pose: &Pose<R>) -> Clearance<R> {
        let p = pose.translation;
        Clearance {
            translation: self
                .spheres
                .iter()
                .fold(R::INFINITY, |m, s| m.min(p.distance(s.center) - s.radius)),
            rotation: R::INFINITY,
        }
    }

    /// Gathers the zones that an edge with one end at `center` and the
    /// other end within translation `reach` of it can meet: every point of
    /// such an edge is within `reach (1/2 + pi/4)` of `center`.
    #[inline]
    fn prepare(&mut self, limits: &Limits<R>, center: &Pose<R>, reach: R) {
        let r = reach * (R::HALF + R::FRAC_PI_2 * R::HALF);
        self.near.gather_ordered(
            self.spheres,
            &self.order,
            center.translation,
            r,
            limits.margin(),
        );
    }

    #[inline]
    fn pose_free(&self, limits: &Limits<R>, pose: &Pose<R>, scope: Scope) -> bool {
        let p = pose.translation;
        if !limits.bounds.contains(p, limits.planar_tol) {
            return false;
        }
        let margin = limits.margin();
        match (scope, self.near.as_slice()) {
            (Scope::Prepared, Some(idx)) => idx.iter().all(|&i| {
                self.spheres.get(i as usize).is_none_or(|s| {
                    let r = s.radius + margin;
                    (p - s.center).norm_squared() > r * r
                })
            }),
            _ => self.clear_of_all(p, margin),
        }
    }

    #[inline]
    fn edge_free(&self, limits: &Limits<R>, edge: &EdgeQuery<'_, R>) -> bool {
        let near = match edge.scope {
            Scope::Prepared => self.near.as_slice(),
            Scope::Anywhere => None,
        };
        check_edge(
            limits,
            self.spheres,
            near,
            edge.steering,
            edge.from,
            edge.to,
            !edge.from_checked,
        )
    }
}
