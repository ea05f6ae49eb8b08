//! Quaternions `[w, x, y, z]` (Hamilton product, scalar first).
//!
//! A unit quaternion rotates actively: `p' = q p q*`. Both `q` and `-q` are the
//! same rotation (the double cover); functions that compare rotations use
//! `|q1 . q2|`, and interpolation first flips the second quaternion when the dot
//! product is negative (the shortest path).

use super::real::Real;
use super::vec3::Vec3;
use core::ops::{Add, Mul, Neg};

/// A quaternion `w + x i + y j + z k`.
///
/// # Storage
/// `#[repr(C)]`: `w, x, y, z`, scalar first, as in the scenario files.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Quat<R> {
    /// Scalar part.
    pub w: R,
    /// i component.
    pub x: R,
    /// j component.
    pub y: R,
    /// k component.
    pub z: R,
}

impl<R: Real> Quat<R> {
    /// The identity rotation `1`.
    pub const IDENTITY: Self = Self {
        w: R::ONE,
        x: R::ZERO,
        y: R::ZERO,
        z: R::ZERO,
    };
    /// The zero quaternion.
    pub const ZERO: Self = Self {
        w: R::ZERO,
        x: R::ZERO,
        y: R::ZERO,
        z: R::ZERO,
    };

    /// A quaternion from components, scalar first.
    #[inline]
    pub const fn new(w: R, x: R, y: R, z: R) -> Self {
        Self { w, x, y, z }
    }

    /// A quaternion from `[w, x, y, z]`.
    #[inline]
    pub const fn from_array(a: [R; 4]) -> Self {
        Self {
            w: a[0],
            x: a[1],
            y: a[2],
            z: a[3],
        }
    }

    /// `[w, x, y, z]`.
    #[inline]
    pub const fn to_array(self) -> [R; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// A pure quaternion `[0, v]`.
    #[inline]
    pub fn pure(v: Vec3<R>) -> Self {
        Self {
            w: R::ZERO,
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }

    /// The vector part `[x, y, z]`.
    #[inline]
    pub fn vector(self) -> Vec3<R> {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The rotation by `angle` radians about the unit vector `axis` (not checked).
    #[inline]
    pub fn from_axis_angle(axis: Vec3<R>, angle: R) -> Self {
        let h = angle * R::HALF;
        let s = h.sin();
        Self {
            w: h.cos(),
            x: axis.x * s,
            y: axis.y * s,
            z: axis.z * s,
        }
    }

    /// Conjugate `[w, -x, -y, -z]`: the inverse of a unit quaternion.
    #[inline]
    pub fn conjugate(self) -> Self {
        Self {
            w: self.w,
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }

    /// Four-dimensional dot product.
    #[inline]
    pub fn dot(self, o: Self) -> R {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Squared norm.
    #[inline]
    pub fn norm_squared(self) -> R {
        self.dot(self)
    }

    /// Norm.
    #[inline]
    pub fn norm(self) -> R {
        self.norm_squared().sqrt()
    }

    /// Multiplies every component by `s`.
    #[inline]
    pub fn scale(self, s: R) -> Self {
        Self {
            w: self.w * s,
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// Component-wise sum (also available as the `+` operator).
    #[inline]
    #[allow(clippy::should_implement_trait)] // `Add` is implemented too; this keeps `q.add(o)`
    pub fn add(self, o: Self) -> Self {
        Self {
            w: self.w + o.w,
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }

    /// `true` when every component is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The unit quaternion along `self`, or `None` when `self` is zero, not
    /// finite, or so small or large that its norm under- or overflows.
    ///
    /// "Underflows" includes partly: a squared norm below `MIN_POSITIVE /
    /// EPSILON` (a norm below about `1e-146` in `f64`, `3e-16` in `f32`) can
    /// hold squares that lost bits as subnormals, and the quotient would then
    /// be off unit by far more than rounding (fuzz finding 9: a norm of
    /// `6e-162` gave `|q| = 1.019`). Above it each square is exact to `eps^2`
    /// of the sum.
    #[inline]
    pub fn try_normalize(self) -> Option<Self> {
        let n2 = self.norm_squared();
        if n2 >= R::MIN_POSITIVE / R::EPSILON && n2.is_finite() {
            Some(self.scale(R::ONE / n2.sqrt()))
        } else {
            None
        }
    }

    /// Rotates the vector `v`: `q [0, v] q*` (assumes `self` is unit).
    ///
    /// Computed as `v + 2w (u x v) + 2 u x (u x v)` with `u` the vector part,
    /// which costs 15 multiplications instead of two quaternion products.
    #[inline]
    pub fn rotate(self, v: Vec3<R>) -> Vec3<R> {
        let u = self.vector();
        let c = u.cross(v).scale(R::TWO);
        v + c.scale(self.w) + u.cross(c)
    }

    /// Half the angle of the rotation from `self` to `o`, `acos(|self . o|)`,
    /// in `[0, pi/2]` (assumes both unit).
    ///
    /// Computed as `atan2(|vec(self* o)|, |self . o|)`: the same number as the
    /// `acos`, but accurate near 0, where `acos` of a dot product rounded to
    /// one loses half the digits (in `f32` up to 5e-4 rad).
    #[inline]
    pub fn half_angle_to(self, o: Self) -> R {
        // vec(conj(self) * o) = w1 v2 - w2 v1 - v1 x v2
        let v1 = self.vector();
        let v2 = o.vector();
        let v = v2.scale(self.w) - v1.scale(o.w) - v1.cross(v2);
        v.norm().atan2(self.dot(o).abs())
    }

    /// The full angle of the rotation from `self` to `o`,
    /// `2 acos(|self . o|)`, in `[0, pi]`.
    #[inline]
    pub fn angle_to(self, o: Self) -> R {
        self.half_angle_to(o) * R::TWO
    }

    /// The rotation angle of `self` in `[0, pi]` (the shorter of `q` and `-q`).
    #[inline]
    pub fn angle(self) -> R {
        self.vector().norm().atan2(self.w.abs()) * R::TWO
    }

    /// The quaternion logarithm of a unit quaternion, taken on the shortest
    /// branch: a pure quaternion `[0, h l]` with `h` the half angle in
    /// `[0, pi/2]` and `l` the unit axis (`-q` is used when `w < 0`).
    #[inline]
    pub fn log_shortest(self) -> Vec3<R> {
        let q = if self.w < R::ZERO { -self } else { self };
        let u = q.vector();
        let s = u.norm();
        let h = s.atan2(q.w);
        u.scale(inv_sinc(h, s))
    }

    /// The exponential of the pure quaternion `[0, a]`: `[cos|a|, sinc|a| a]`.
    #[inline]
    pub fn exp_pure(a: Vec3<R>) -> Self {
        let h = a.norm();
        let (s, c) = (h.sin(), h.cos());
        let k = sinc(h, s);
        Self {
            w: c,
            x: a.x * k,
            y: a.y * k,
            z: a.z * k,
        }
    }

    /// Spherical linear interpolation on the shortest path: `s = 0` gives
    /// `self`, `s = 1` gives `o` or `-o`, whichever is nearer `self`.
    ///
    /// When `self . o` is exactly 0 (relative rotation of exactly pi) both
    /// paths are equally short; `o` is used as given.
    #[inline]
    pub fn slerp(self, o: Self, s: R) -> Self {
        let o = if self.dot(o) < R::ZERO { -o } else { o };
        let rel = self.conjugate() * o;
        let l = rel.log_shortest_unflipped();
        let r = self * Self::exp_pure(l.scale(s));
        r.try_normalize().unwrap_or(self)
    }

    /// Like [`log_shortest`](Self::log_shortest) but without the sign flip;
    /// used where the caller already chose the branch (`w >= 0` expected).
    #[inline]
    pub(crate) fn log_shortest_unflipped(self) -> Vec3<R> {
        let u = self.vector();
        let s = u.norm();
        let h = s.atan2(self.w);
        u.scale(inv_sinc(h, s))
    }
}

/// `sin(h) / h`, with `s = sin(h)` already known; the series below
/// [`Real::SERIES_ANGLE`].
#[inline]
pub(crate) fn sinc<R: Real>(h: R, s: R) -> R {
    if h.abs() < R::SERIES_ANGLE {
        let x = h * h;
        R::ONE - x / R::from_f64(6.0) + x * x / R::from_f64(120.0) - x * x * x / R::from_f64(5040.0)
    } else {
        s / h
    }
}

/// `h / sin(h)`, with `s = sin(h)` already known; the series below
/// [`Real::SERIES_ANGLE`]. Finite for `h` in `[0, pi/2]`.
#[inline]
pub(crate) fn inv_sinc<R: Real>(h: R, s: R) -> R {
    if h.abs() < R::SERIES_ANGLE {
        let x = h * h;
        R::ONE
            + x / R::from_f64(6.0)
            + x * x * R::from_f64(7.0 / 360.0)
            + x * x * x * R::from_f64(31.0 / 15120.0)
    } else {
        h / s
    }
}

impl<R: Real> Mul for Quat<R> {
    type Output = Self;
    /// Hamilton product.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self {
            w: self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
            x: self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            y: self.w * o.y - self.x * o.z + self.y * o.w + self.z * o.x,
            z: self.w * o.z + self.x * o.y - self.y * o.x + self.z * o.w,
        }
    }
}

impl<R: Real> Add for Quat<R> {
    type Output = Self;
    /// Component-wise sum.
    #[inline]
    fn add(self, o: Self) -> Self {
        Quat::add(self, o)
    }
}

impl<R: Real> Neg for Quat<R> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            w: -self.w,
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_matches_sandwich_product() {
        let q = Quat::new(0.3f64, -0.5, 0.7, 0.1)
            .try_normalize()
            .unwrap_or(Quat::IDENTITY);
        let v = Vec3::new(1.5, -2.0, 0.25);
        let p = q * Quat::pure(v) * q.conjugate();
        let r = q.rotate(v);
        assert!((p.vector() - r).norm() < 1e-14);
    }

    #[test]
    fn half_angle_is_accurate_near_zero_in_f32() {
        let q = Quat::<f32>::IDENTITY;
        let tiny = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1e-5);
        let h = q.half_angle_to(tiny);
        assert!((h - 0.5e-5).abs() < 1e-10, "{h}");
    }

    #[test]
    fn half_angle_ignores_double_cover() {
        let a = Quat::from_axis_angle(Vec3::new(0.0f64, 1.0, 0.0), 0.4);
        let b = Quat::from_axis_angle(Vec3::new(0.0f64, 1.0, 0.0), 1.0);
        assert!((a.half_angle_to(b) - 0.3).abs() < 1e-15);
        assert!((a.half_angle_to(-b) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn slerp_midpoint_of_quarter_turn() {
        let z = Vec3::new(0.0f64, 0.0, 1.0);
        let a = Quat::IDENTITY;
        let b = Quat::from_axis_angle(z, core::f64::consts::FRAC_PI_2);
        let m = a.slerp(-b, 0.5);
        let e = Quat::from_axis_angle(z, core::f64::consts::FRAC_PI_4);
        assert!(m.half_angle_to(e) < 1e-15);
    }

    #[test]
    fn add_operator_matches_method() {
        let a = Quat::new(1.0f64, -2.0, 3.0, 0.5);
        let b = Quat::new(0.25, 4.0, -1.0, 2.0);
        assert_eq!(a + b, a.add(b));
        assert_eq!(a + b, Quat::new(1.25, 2.0, 2.0, 2.5));
    }

    #[test]
    fn log_exp_round_trip() {
        let q = Quat::new(0.2f64, 0.4, -0.8, 0.1)
            .try_normalize()
            .unwrap_or(Quat::IDENTITY);
        let back = Quat::exp_pure(q.log_shortest());
        assert!((back.dot(q).abs() - 1.0).abs() < 1e-15);
    }
}
