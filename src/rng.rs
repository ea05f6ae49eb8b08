//! The seeded random source and the samplers the planner draws from.
//!
//! One xorshift stream (rand_xorshift behind rand_core), seeded from the
//! configuration. Every draw takes 64 bits (`next_u64`) and turns them into a
//! scalar with integer arithmetic and one exact scaling
//! ([`Real::unit_from_bits`]), so a seed gives the same samples on every target
//! and in both precisions' stream positions.

use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use rand_core::{Rng as _, SeedableRng};
use rand_xorshift::XorShiftRng;

/// The planner's random source.
#[derive(Clone, Debug)]
pub struct Rng {
    inner: XorShiftRng,
}

impl Rng {
    /// A generator seeded from `seed` (rand_core's `seed_from_u64`).
    pub fn new(seed: u64) -> Self {
        Self {
            inner: XorShiftRng::seed_from_u64(seed),
        }
    }

    /// A uniform number in `[0, 1)`.
    #[inline]
    pub fn unit<R: Real>(&mut self) -> R {
        R::unit_from_bits(self.inner.next_u64())
    }

    /// A uniform number in `[lo, hi]`; exactly `lo` when `lo == hi` (a fixed
    /// axis), so planar problems stay exactly planar.
    #[inline]
    pub fn uniform<R: Real>(&mut self, lo: R, hi: R) -> R {
        let u = self.unit::<R>();
        if lo == hi { lo } else { lo + (hi - lo) * u }
    }

    /// A uniform point in the box `[lo, hi]` (per axis, as [`uniform`](Self::uniform)).
    #[inline]
    pub fn point_in_box<R: Real>(&mut self, lo: Vec3<R>, hi: Vec3<R>) -> Vec3<R> {
        let x = self.uniform(lo.x, hi.x);
        let y = self.uniform(lo.y, hi.y);
        let z = self.uniform(lo.z, hi.z);
        Vec3::new(x, y, z)
    }

    /// A uniformly distributed unit quaternion (Shoemake, "Uniform random
    /// rotations", Graphics Gems III, 1992).
    #[inline]
    pub fn rotation<R: Real>(&mut self) -> Quat<R> {
        let u1: R = self.unit();
        let a = R::TAU * self.unit::<R>();
        let b = R::TAU * self.unit::<R>();
        let r1 = (R::ONE - u1).sqrt();
        let r2 = u1.sqrt();
        #[cfg(not(feature = "micromath"))]
        let q = Quat::new(r2 * b.cos(), r1 * a.sin(), r1 * a.cos(), r2 * b.sin());
        #[cfg(feature = "micromath")]
        let q = {
            // approximate sin/cos (see Real::sampling_sin_cos), then back
            // onto the unit sphere
            let (sa, ca) = a.sampling_sin_cos();
            let (sb, cb) = b.sampling_sin_cos();
            Quat::new(r2 * cb, r1 * sa, r1 * ca, r2 * sb)
                .try_normalize()
                .unwrap_or(Quat::IDENTITY)
        };
        q
    }

    /// A rotation by a uniform angle in `[-pi, pi)` about the unit vector
    /// `axis`: the uniform distribution on that one-parameter subgroup (planar
    /// problems).
    #[inline]
    pub fn rotation_about<R: Real>(&mut self, axis: Vec3<R>) -> Quat<R> {
        let ang = R::TAU * self.unit::<R>() - R::PI;
        Quat::from_axis_angle(axis, ang)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream() {
        let mut a = Rng::new(7);
        let mut b = Rng::new(7);
        for _ in 0..100 {
            assert_eq!(a.unit::<f64>().to_bits(), b.unit::<f64>().to_bits());
        }
    }

    #[test]
    fn fixed_axis_is_exact() {
        let mut r = Rng::new(1);
        for _ in 0..100 {
            let p = r.point_in_box(Vec3::new(0.0f32, 0.0, 2.5), Vec3::new(1.0, 1.0, 2.5));
            assert_eq!(p.z, 2.5);
            assert!(p.x >= 0.0 && p.x <= 1.0);
        }
    }

    #[test]
    fn shoemake_rotations_are_unit_and_cover_both_hemispheres() {
        let mut r = Rng::new(3);
        let (mut pos, mut neg) = (0, 0);
        for _ in 0..2000 {
            let q = r.rotation::<f64>();
            assert!((q.norm() - 1.0).abs() < 1e-12);
            if q.x > 0.0 { pos += 1 } else { neg += 1 }
        }
        assert!(pos > 800 && neg > 800, "{pos} {neg}");
    }
}
