//! Samples that find the corridor and the attitudes the cones allow
//! ([`World::guide`](crate::world::World::guide) for
//! [`ConstrainedWorld`](super::ConstrainedWorld)).
//!
//! A uniform sample lands in a 15 degree corridor of 60 m with a 5 degree
//! alignment, or points a camera within 20 degrees of a target, with
//! probability of a few in a thousand or a few in a hundred: the tree would
//! hardly ever grow there. So each sample (not a goal sample) is, on one
//! uniform draw `u`:
//! - with probability [`GUIDE_CORRIDOR`] (when there is an approach),
//!   replaced by a pose whose docking point is uniform in distance along the
//!   corridor (up to its radius) at a direction within 0.8 of its
//!   half-angle, with the alignment axis within 0.8 of its half-angle of
//!   `-axis` and a uniform roll about it (a uniform rotation without an
//!   alignment); kept as drawn when that pose leaves the bounds;
//! - else with probability [`GUIDE_ATTITUDE`] (when there is a keep-in
//!   cone), given the attitude that points the first keep-in axis within
//!   0.8 of its half-angle of the target seen from the sample's translation,
//!   with a uniform roll;
//! - otherwise left as drawn.
//!
//! Then, up to [`KEEP_OUT_TRIES`] times while the attitude is inside a
//! keep-out cone, the roll is drawn again (guided attitudes) or the whole
//! rotation (uniform ones). Planar problems are not guided (the guided
//! attitudes leave the plane); a world with no constraint draws nothing, so
//! plans are those of the inner world, bit for bit.
//!
//! # Why RRT*'s asymptotic argument survives
//! Karaman and Frazzoli's proofs of probabilistic completeness and
//! asymptotic optimality use the sampler only through a lower bound on the
//! probability that a sample lands in any given ball of the free space
//! (a density bounded below). With probability at least 0.4 (one less
//! both guide probabilities) the sample is the uniform one unchanged; the
//! redraws replace only attitudes inside a keep-out cone, which no valid
//! pose has, by fresh draws, so on the valid poses the density of the
//! final sample is at least that of the first draw. The sample density on
//! the free space is therefore at least 0.4 times the uniform one: the
//! bound the argument needs holds with a constant four tenths as large.

use super::{ConstrainedWorld, perpendicular, rotation_onto, unit};
use crate::math::dual_quat::Pose;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::rng::Rng;
use crate::world::{Limits, World};

/// Probability that a sample is replaced by one in the corridor.
pub const GUIDE_CORRIDOR: f64 = 0.25;

/// Probability that a sample's attitude is pointed at the first keep-in
/// target.
pub const GUIDE_ATTITUDE: f64 = 0.35;

/// Most redraws of an attitude inside a keep-out cone.
pub const KEEP_OUT_TRIES: u32 = 4;

/// Guided directions stay within this fraction of a cone's half-angle.
const INSIDE: f64 = 0.8;

/// A direction within `half_angle` of unit `d`, uniform on that cap (two
/// draws).
pub(super) fn in_cone<R: Real>(rng: &mut Rng, d: Vec3<R>, half_angle: R) -> Vec3<R> {
    let c = R::ONE - rng.unit::<R>() * (R::ONE - half_angle.cos());
    let s = (R::ONE - c * c).max(R::ZERO).sqrt();
    let beta = R::TAU * rng.unit::<R>();
    let e1 = perpendicular(d);
    let e2 = d.cross(e1);
    d.scale(c) + (e1.scale(beta.cos()) + e2.scale(beta.sin())).scale(s)
}

/// An attitude taking unit body axis `b` within `half_angle` of unit `d`,
/// with a uniform roll about the pointed direction (three draws); also the
/// pointed direction, for later roll redraws.
fn pointing<R: Real>(rng: &mut Rng, b: Vec3<R>, d: Vec3<R>, half_angle: R) -> (Quat<R>, Vec3<R>) {
    let p = in_cone(rng, d, half_angle * R::from_f64(INSIDE));
    let base = rotation_onto(b, p);
    let roll = Quat::from_axis_angle(p, R::TAU * rng.unit::<R>());
    ((roll * base).try_normalize().unwrap_or(base), p)
}

impl<R: Real, W: World<R>> ConstrainedWorld<'_, R, W> {
    /// The guided sample of the module docs.
    pub(super) fn guide_sample(&self, limits: &Limits<R>, rng: &mut Rng, sample: &mut Pose<R>) {
        if limits.bounds.planar_normal().is_some() {
            return;
        }
        let c = &self.constraints;
        let u = rng.unit::<R>();
        let corridor = R::from_f64(GUIDE_CORRIDOR);
        let attitude = R::from_f64(GUIDE_CORRIDOR + GUIDE_ATTITUDE);
        // the pointed direction of a guided attitude (rolls are redrawn about it)
        let mut pointed: Option<Vec3<R>> = None;
        if u < corridor {
            if let Some(a) = &c.approach
                && let Some(axis) = unit(a.axis)
            {
                let dist = a.radius * rng.unit::<R>();
                let dir = in_cone(rng, axis, a.half_angle * R::from_f64(INSIDE));
                let (q, p) = match &a.alignment {
                    Some(al) => match unit(al.body_axis) {
                        Some(b) => {
                            let (q, p) = pointing(rng, b, -axis, al.half_angle);
                            (q, Some(p))
                        }
                        None => (rng.rotation(), None),
                    },
                    None => (rng.rotation(), None),
                };
                let t = a.port + dir.scale(dist) - q.rotate(a.body_point);
                if limits.bounds.contains(t, limits.planar_tol) {
                    *sample = Pose {
                        translation: t,
                        rotation: q,
                    };
                    pointed = p;
                }
            }
        } else if u < attitude
            && let Some(k) = c.keep_in.first()
            && let (Some(b), Some(d)) = (unit(k.body_axis), unit(k.target - sample.translation))
        {
            let (q, p) = pointing(rng, b, d, k.half_angle);
            sample.rotation = q;
            pointed = Some(p);
        }
        for _ in 0..KEEP_OUT_TRIES {
            let blocked = c.keep_out.iter().any(|k| {
                super::keep_out_form(k).is_none_or(|f| !(f.eval(&sample.rotation) < R::ZERO))
            });
            if !blocked {
                break;
            }
            sample.rotation = match pointed {
                Some(p) => {
                    let roll = Quat::from_axis_angle(p, R::TAU * rng.unit::<R>());
                    (roll * sample.rotation)
                        .try_normalize()
                        .unwrap_or(sample.rotation)
                }
                None => rng.rotation(),
            };
        }
    }
}
