//! Three-vectors: translations, points, rotation axes.

use super::real::Real;
use core::ops::{Add, Mul, Neg, Sub};

/// A 3-vector.
///
/// # Storage
/// `#[repr(C)]`: `x, y, z` in that order.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Vec3<R> {
    /// x component.
    pub x: R,
    /// y component.
    pub y: R,
    /// z component.
    pub z: R,
}

impl<R: Real> Vec3<R> {
    /// The zero vector.
    pub const ZERO: Self = Self {
        x: R::ZERO,
        y: R::ZERO,
        z: R::ZERO,
    };

    /// A vector from components.
    #[inline]
    pub const fn new(x: R, y: R, z: R) -> Self {
        Self { x, y, z }
    }

    /// A vector from an array `[x, y, z]`.
    #[inline]
    pub const fn from_array(a: [R; 3]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            z: a[2],
        }
    }

    /// The components as `[x, y, z]`.
    #[inline]
    pub const fn to_array(self) -> [R; 3] {
        [self.x, self.y, self.z]
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, o: Self) -> R {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self x o`.
    #[inline]
    pub fn cross(self, o: Self) -> Self {
        Self {
            x: self.y * o.z - self.z * o.y,
            y: self.z * o.x - self.x * o.z,
            z: self.x * o.y - self.y * o.x,
        }
    }

    /// Squared Euclidean norm.
    #[inline]
    pub fn norm_squared(self) -> R {
        self.dot(self)
    }

    /// Euclidean norm.
    #[inline]
    pub fn norm(self) -> R {
        self.norm_squared().sqrt()
    }

    /// Euclidean distance to `o`.
    #[inline]
    pub fn distance(self, o: Self) -> R {
        (self - o).norm()
    }

    /// Multiplies every component by `s`.
    #[inline]
    pub fn scale(self, s: R) -> Self {
        Self {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// `self + (o - self) * s`, computed as `(1 - s) self + s o` so that the
    /// end points are exact at `s = 0` and `s = 1`.
    #[inline]
    pub fn lerp(self, o: Self, s: R) -> Self {
        let r = R::ONE - s;
        Self {
            x: self.x * r + o.x * s,
            y: self.y * r + o.y * s,
            z: self.z * r + o.z * s,
        }
    }

    /// `true` when every component is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The unit vector along `self`, or `None` for a zero or non-finite
    /// vector, or one whose norm under- or overflows, partly included (as
    /// [`Quat::try_normalize`](crate::Quat::try_normalize)).
    #[inline]
    pub fn try_normalize(self) -> Option<Self> {
        let n2 = self.norm_squared();
        if n2 >= R::MIN_POSITIVE / R::EPSILON && n2.is_finite() {
            Some(self.scale(R::ONE / n2.sqrt()))
        } else {
            None
        }
    }

    /// Component `i` (0, 1, 2); any other index gives `z`, so it never panics.
    #[inline]
    pub fn axis(self, i: usize) -> R {
        match i {
            0 => self.x,
            1 => self.y,
            _ => self.z,
        }
    }
}

impl<R: Real> Add for Vec3<R> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<R: Real> Sub for Vec3<R> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<R: Real> Neg for Vec3<R> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

impl<R: Real> Mul<R> for Vec3<R> {
    type Output = Self;
    #[inline]
    fn mul(self, s: R) -> Self {
        self.scale(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_is_right_handed() {
        let x = Vec3::new(1.0f64, 0.0, 0.0);
        let y = Vec3::new(0.0, 1.0, 0.0);
        assert_eq!(x.cross(y), Vec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn lerp_end_points_are_exact() {
        let a = Vec3::new(0.1f32, -3.7, 1e6);
        let b = Vec3::new(5.0, 2.2, -7.0);
        assert_eq!(a.lerp(b, 0.0), a);
        assert_eq!(a.lerp(b, 1.0), b);
    }

    #[test]
    fn zero_vector_does_not_normalize() {
        assert!(Vec3::<f64>::ZERO.try_normalize().is_none());
        assert!(Vec3::new(f64::NAN, 0.0, 0.0).try_normalize().is_none());
    }
}
