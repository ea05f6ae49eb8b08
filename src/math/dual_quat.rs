//! Dual quaternions and rigid poses.
//!
//! Heads up: read [`Pose`] first (what users store and pass), then
//! [`UnitDualQuat`] (the same pose as `q_r + eps q_d` with `q_d = 0.5 [0, t] q_r`,
//! on which composition, log, exp and ScLERP are defined).
//!
//! Conventions (as in the scenario files): quaternions `[w, x, y, z]`, Hamilton
//! product; a pose maps a body point `p` to `R(q_r) p + t`; `a * b` applies `b`
//! first in `a`'s frame. `x` and `-x` are the same pose.
//!
//! The screw functions are robust at the hard places:
//! - zero relative rotation (pure translation): the closed forms divide by
//!   `sin(h)`; below [`Real::SERIES_ANGLE`] Taylor series take over, so a pure
//!   translation interpolates on the straight line with no NaN;
//! - relative rotation near or exactly pi: the log takes the half angle from
//!   `atan2(|vec|, w)` after the sign rule made `w >= 0`, so `h` lies in
//!   `[0, pi/2]` and every coefficient stays finite (at `h = pi/2`,
//!   `h cot h = 0`). At exactly pi (`q_a . q_b == 0`) both branches are equally
//!   short: the second pose is used **as given** (no flip).

use super::quat::{Quat, inv_sinc, sinc};
use super::real::Real;
use super::vec3::Vec3;
use core::ops::Mul;

/// A rigid pose as translation and rotation: the form stored in the tree and
/// exchanged with users.
///
/// # Storage
/// `#[repr(C)]`: `translation` (x, y, z) then `rotation` (w, x, y, z): seven
/// scalars, 28 bytes in `f32`. The rotation is a unit quaternion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Pose<R> {
    /// Position of the body origin in the world frame.
    pub translation: Vec3<R>,
    /// Attitude: rotates body vectors into the world frame (unit).
    pub rotation: Quat<R>,
}

impl<R: Real> Pose<R> {
    /// The identity pose.
    pub const IDENTITY: Self = Self {
        translation: Vec3::ZERO,
        rotation: Quat::IDENTITY,
    };

    /// A pose from a translation and a rotation that is normalised here;
    /// `None` for a zero or non-finite quaternion or a non-finite translation.
    ///
    /// ```
    /// use dqrrt::{Pose, Quat, Vec3};
    /// let p = Pose::try_new(Vec3::new(1.0, 2.0, 3.0), Quat::new(2.0, 0.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(p.rotation, Quat::IDENTITY);
    /// assert!(Pose::try_new(Vec3::new(0.0, 0.0, 0.0), Quat::<f64>::ZERO).is_none());
    /// ```
    #[inline]
    pub fn try_new(translation: Vec3<R>, rotation: Quat<R>) -> Option<Self> {
        if !translation.is_finite() {
            return None;
        }
        Some(Self {
            translation,
            rotation: rotation.try_normalize()?,
        })
    }

    /// The same pose as a unit dual quaternion.
    #[inline]
    pub fn to_dual_quat(self) -> UnitDualQuat<R> {
        UnitDualQuat::from_parts(self.translation, self.rotation)
    }

    /// Maps a body-frame point into the world frame: `R p + t`.
    #[inline]
    pub fn transform_point(self, p: Vec3<R>) -> Vec3<R> {
        self.rotation.rotate(p) + self.translation
    }

    /// `true` when all seven numbers are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.translation.is_finite() && self.rotation.is_finite()
    }
}

/// A general dual quaternion `real + eps dual` (8 numbers), e.g. the result
/// of [`UnitDualQuat::log`], a pure dual quaternion.
///
/// # Storage
/// `#[repr(C)]`: real part then dual part, each `[w, x, y, z]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct DualQuat<R> {
    /// Real part.
    pub real: Quat<R>,
    /// Dual part.
    pub dual: Quat<R>,
}

impl<R: Real> DualQuat<R> {
    /// From the 8 numbers, real part first.
    #[inline]
    pub const fn from_array(a: [R; 8]) -> Self {
        Self {
            real: Quat::new(a[0], a[1], a[2], a[3]),
            dual: Quat::new(a[4], a[5], a[6], a[7]),
        }
    }

    /// The 8 numbers, real part first.
    #[inline]
    pub const fn to_array(self) -> [R; 8] {
        let (r, d) = (self.real, self.dual);
        [r.w, r.x, r.y, r.z, d.w, d.x, d.y, d.z]
    }

    /// Multiplies both parts by `s`.
    #[inline]
    pub fn scale(self, s: R) -> Self {
        Self {
            real: self.real.scale(s),
            dual: self.dual.scale(s),
        }
    }

    /// The quaternion conjugate of both parts.
    #[inline]
    pub fn conjugate(self) -> Self {
        Self {
            real: self.real.conjugate(),
            dual: self.dual.conjugate(),
        }
    }

    /// `true` when all 8 numbers are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.real.is_finite() && self.dual.is_finite()
    }
}

impl<R: Real> Mul for DualQuat<R> {
    type Output = Self;
    /// `(a + eps b)(c + eps d) = ac + eps (ad + bc)`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self {
            real: self.real * o.real,
            dual: (self.real * o.dual).add(self.dual * o.real),
        }
    }
}

/// The screw parameters of a rigid motion (Chasles): a rotation by `angle`
/// about the line with direction `axis` and moment `moment`, and a slide by
/// `displacement` along it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Screw<R> {
    /// Full rotation angle `theta` in `[0, pi]`.
    pub angle: R,
    /// Translation along the axis.
    pub displacement: R,
    /// Unit direction of the axis.
    pub axis: Vec3<R>,
    /// Moment of the axis, `p x axis` for any point `p` on it.
    pub moment: Vec3<R>,
}

/// A unit dual quaternion `q_r + eps q_d` with `|q_r| = 1` and `q_r . q_d = 0`.
///
/// # Storage
/// `#[repr(C)]`: real part then dual part, each `[w, x, y, z]`. The invariant
/// is kept by every constructor; [`renormalize`](Self::renormalize) restores
/// it after rounding.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct UnitDualQuat<R> {
    real: Quat<R>,
    dual: Quat<R>,
}

impl<R: Real> Default for UnitDualQuat<R> {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<R: Real> UnitDualQuat<R> {
    /// The identity motion.
    pub const IDENTITY: Self = Self {
        real: Quat::IDENTITY,
        dual: Quat::ZERO,
    };

    /// From a translation and a unit rotation (not checked: see
    /// [`Pose::try_new`]): `q_d = 0.5 [0, t] q_r`.
    #[inline]
    pub fn from_parts(t: Vec3<R>, q: Quat<R>) -> Self {
        Self {
            real: q,
            dual: (Quat::pure(t) * q).scale(R::HALF),
        }
    }

    /// Checks and renormalises a general dual quaternion; `None` when its real
    /// part is zero or anything is not finite.
    #[inline]
    pub fn try_from_dual_quat(d: DualQuat<R>) -> Option<Self> {
        if !d.is_finite() {
            return None;
        }
        Self {
            real: d.real,
            dual: d.dual,
        }
        .try_renormalize()
    }

    /// The 8 numbers as a general dual quaternion.
    #[inline]
    pub fn as_dual_quat(self) -> DualQuat<R> {
        DualQuat {
            real: self.real,
            dual: self.dual,
        }
    }

    /// The rotation part `q_r`.
    #[inline]
    pub fn rotation(self) -> Quat<R> {
        self.real
    }

    /// The dual part `q_d`.
    #[inline]
    pub fn dual(self) -> Quat<R> {
        self.dual
    }

    /// The translation `t = vec(2 q_d q_r*)`.
    #[inline]
    pub fn translation(self) -> Vec3<R> {
        (self.dual * self.real.conjugate()).vector().scale(R::TWO)
    }

    /// Back to translation and rotation.
    #[inline]
    pub fn to_pose(self) -> Pose<R> {
        Pose {
            translation: self.translation(),
            rotation: self.real,
        }
    }

    /// The conjugate of both parts; for a unit dual quaternion, the inverse.
    #[inline]
    pub fn conjugate(self) -> Self {
        Self {
            real: self.real.conjugate(),
            dual: self.dual.conjugate(),
        }
    }

    /// The inverse motion (equal to the conjugate).
    #[inline]
    pub fn inverse(self) -> Self {
        self.conjugate()
    }

    /// Composition `self * o`: first `o`, then `self`. Not renormalised; call
    /// [`renormalize`](Self::renormalize) before storing a long product chain.
    #[inline]
    pub fn compose(self, o: Self) -> Self {
        Self {
            real: self.real * o.real,
            dual: (self.real * o.dual).add(self.dual * o.real),
        }
    }

    /// Both parts negated: the same pose on the other sheet of the double cover.
    #[inline]
    pub fn negated(self) -> Self {
        Self {
            real: -self.real,
            dual: -self.dual,
        }
    }

    /// Restores `|q_r| = 1` and `q_r . q_d = 0`; `None` when the real part is
    /// zero or not finite.
    #[inline]
    pub fn try_renormalize(self) -> Option<Self> {
        let n = self.real.norm();
        if !(n > R::ZERO && n.is_finite()) {
            return None;
        }
        let inv = R::ONE / n;
        let r = self.real.scale(inv);
        let d = self.dual.scale(inv);
        let d = d.add(r.scale(-r.dot(d)));
        let out = Self { real: r, dual: d };
        if out.dual.is_finite() {
            Some(out)
        } else {
            None
        }
    }

    /// [`try_renormalize`](Self::try_renormalize), keeping `self` when that fails.
    #[inline]
    pub fn renormalize(self) -> Self {
        self.try_renormalize().unwrap_or(self)
    }

    /// Maps a point: `R p + t`.
    #[inline]
    pub fn transform_point(self, p: Vec3<R>) -> Vec3<R> {
        self.real.rotate(p) + self.translation()
    }

    /// The logarithm on the shortest branch: the pure dual quaternion
    /// `[0, h l] + eps [0, (d/2) l + h m]` with `h = theta/2` in `[0, pi/2]`
    /// (`-self` is used when `w < 0`). Twice it is the se(3) twist.
    ///
    /// Written without the axis, so it stays accurate for tiny angles:
    /// with `u = vec(q_r)`, `t` the translation and `c = h cot h`,
    /// `vec(dual) = 0.5 [c t + (1 - c)/sin^2 h (t . u) u + (h / sin h) (t x u)]`.
    pub fn log(self) -> DualQuat<R> {
        let q = if self.real.w < R::ZERO {
            self.negated()
        } else {
            self
        };
        let u = q.real.vector();
        let s = u.norm();
        let h = s.atan2(q.real.w);
        let t = q.translation();
        let k_ang = inv_sinc(h, s); // h / sin h
        let (c, k) = if h < R::SERIES_ANGLE {
            // Taylor series in x = h^2, through x^4: the first term left out
            // is 2x^5/93555 for c and 2764x^5/19348875 for k, below 1e-21
            // (f64) and 1e-11 (f32) at the switch. (Stopping at x^2, as
            // before, left 2x^3/945 in c: 1.4e-13 relative, about 600 eps,
            // in f64 at h = 0.02.)
            let x = h * h;
            let c = R::ONE
                - x * (R::from_f64(1.0 / 3.0)
                    + x * (R::from_f64(1.0 / 45.0)
                        + x * (R::from_f64(2.0 / 945.0) + x * R::from_f64(1.0 / 4725.0))));
            let k = R::from_f64(1.0 / 3.0)
                + x * (R::from_f64(2.0 / 15.0)
                    + x * (R::from_f64(2.0 / 63.0)
                        + x * (R::from_f64(4.0 / 675.0) + x * R::from_f64(2.0 / 2079.0))));
            (c, k)
        } else {
            let c = h * q.real.w / s;
            (c, (R::ONE - c) / (s * s))
        };
        let dv = (t.scale(c) + u.scale(k * t.dot(u)) + t.cross(u).scale(k_ang)).scale(R::HALF);
        DualQuat {
            real: Quat::pure(u.scale(k_ang)),
            dual: Quat::pure(dv),
        }
    }

    /// The exponential of a pure dual quaternion `[0, a] + eps [0, b]` (the
    /// scalar slots are ignored): with `h = |a|`,
    /// `real = [cos h, sinc(h) a]`,
    /// `dual = [-(a . b) sinc h, sinc(h) b + (cos h - sinc h)/h^2 (a . b) a]`.
    pub fn exp(xi: DualQuat<R>) -> Self {
        let a = xi.real.vector();
        let b = xi.dual.vector();
        let h = a.norm();
        let (sn, cs) = (h.sin(), h.cos());
        let sc = sinc(h, sn);
        let c2 = if h < R::SERIES_ANGLE {
            let x = h * h;
            -R::ONE / R::from_f64(3.0) + x / R::from_f64(30.0) - x * x / R::from_f64(840.0)
                + x * x * x / R::from_f64(45360.0)
        } else {
            (cs - sc) / (h * h)
        };
        let ab = a.dot(b);
        let real = Quat {
            w: cs,
            x: a.x * sc,
            y: a.y * sc,
            z: a.z * sc,
        };
        let dv = b.scale(sc) + a.scale(c2 * ab);
        let dual = Quat {
            w: -ab * sc,
            x: dv.x,
            y: dv.y,
            z: dv.z,
        };
        Self { real, dual }
    }

    /// `self^s = exp(s log self)` on the shortest branch.
    #[inline]
    pub fn powf(self, s: R) -> Self {
        Self::exp(self.log().scale(s))
    }

    /// The motion from `self` to `o` in `self`'s frame, `self* o`, with `o`
    /// negated first when `q_a . q_b < 0` (the shortest-path sign rule; at
    /// exactly 0, `o` is kept as given).
    #[inline]
    pub fn relative_shortest(self, o: Self) -> Self {
        let o = if self.real.dot(o.real) < R::ZERO {
            o.negated()
        } else {
            o
        };
        self.conjugate().compose(o)
    }

    /// Screw linear interpolation: `self (self* o)^s` on the shortest path.
    /// `s = 0` gives `self`, `s = 1` gives `o` (up to sign). The translation
    /// moves on a helix about the relative screw axis, at constant speed.
    ///
    /// ```
    /// use dqrrt::{Quat, UnitDualQuat, Vec3};
    /// let a = UnitDualQuat::from_parts(Vec3::new(0.0, 0.0, 0.0), Quat::IDENTITY);
    /// let b = UnitDualQuat::from_parts(Vec3::new(2.0, 0.0, 0.0), Quat::IDENTITY);
    /// let m = a.sclerp(b, 0.5).translation();
    /// assert!((m.x - 1.0f64).abs() < 1e-12 && m.y.abs() < 1e-12);
    /// ```
    #[inline]
    pub fn sclerp(self, o: Self, s: R) -> Self {
        ScrewPath::new(self, o).at(s)
    }

    /// The screw parameters of `self` on the shortest branch, or `None` when
    /// the rotation angle is below `min_angle` (then the axis is undefined or
    /// dominated by rounding; use [`log`](Self::log) instead).
    pub fn screw(self, min_angle: R) -> Option<Screw<R>> {
        let xi = self.log();
        let a = xi.real.vector();
        let b = xi.dual.vector();
        let h = a.norm();
        if !(h * R::TWO >= min_angle) || h <= R::ZERO {
            return None;
        }
        let l = a.scale(R::ONE / h);
        let half_d = b.dot(l);
        let m = (b - l.scale(half_d)).scale(R::ONE / h);
        Some(Screw {
            angle: h * R::TWO,
            displacement: half_d * R::TWO,
            axis: l,
            moment: m,
        })
    }
}

impl<R: Real> Mul for UnitDualQuat<R> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        self.compose(o)
    }
}

/// The screw path from `a` to `b`, prepared once so that many points along it
/// cost one `exp` and one product each.
#[derive(Clone, Copy, Debug)]
pub struct ScrewPath<R> {
    start: UnitDualQuat<R>,
    xi: DualQuat<R>,
}

impl<R: Real> ScrewPath<R> {
    /// The shortest screw path from `a` to `b`.
    #[inline]
    pub fn new(a: UnitDualQuat<R>, b: UnitDualQuat<R>) -> Self {
        Self {
            start: a,
            xi: a.relative_shortest(b).log(),
        }
    }

    /// The pose at `s` in `[0, 1]`, renormalised.
    #[inline]
    pub fn at(&self, s: R) -> UnitDualQuat<R> {
        self.start
            .compose(UnitDualQuat::exp(self.xi.scale(s)))
            .renormalize()
    }

    /// The length of the helix traced by the translation, `2 |vec(dual(xi))|`
    /// (the speed is constant along a screw motion).
    #[inline]
    pub fn translation_length(&self) -> R {
        self.xi.dual.vector().norm() * R::TWO
    }

    /// The rotation angle swept, in `[0, pi]`.
    #[inline]
    pub fn angle(&self) -> R {
        self.xi.real.vector().norm() * R::TWO
    }

    /// The logarithm of the relative motion.
    #[inline]
    pub fn log(&self) -> DualQuat<R> {
        self.xi
    }
}

/// The decoupled baseline path: translation on the straight line, rotation by
/// SLERP on the shortest path (the rotation equals ScLERP's).
#[derive(Clone, Copy, Debug)]
pub struct DecoupledPath<R> {
    ta: Vec3<R>,
    tb: Vec3<R>,
    qa: Quat<R>,
    log_rel: Vec3<R>,
}

impl<R: Real> DecoupledPath<R> {
    /// The decoupled path from pose `a` to pose `b`.
    #[inline]
    pub fn new(a: Pose<R>, b: Pose<R>) -> Self {
        let qb = if a.rotation.dot(b.rotation) < R::ZERO {
            -b.rotation
        } else {
            b.rotation
        };
        let rel = a.rotation.conjugate() * qb;
        Self {
            ta: a.translation,
            tb: b.translation,
            qa: a.rotation,
            log_rel: rel.log_shortest_unflipped(),
        }
    }

    /// The pose at `s` in `[0, 1]`.
    #[inline]
    pub fn at(&self, s: R) -> Pose<R> {
        let q = self.qa * Quat::exp_pure(self.log_rel.scale(s));
        Pose {
            translation: self.ta.lerp(self.tb, s),
            rotation: q.try_normalize().unwrap_or(self.qa),
        }
    }

    /// The straight-line length.
    #[inline]
    pub fn translation_length(&self) -> R {
        self.ta.distance(self.tb)
    }

    /// The rotation angle swept, in `[0, pi]`.
    #[inline]
    pub fn angle(&self) -> R {
        self.log_rel.norm() * R::TWO
    }

    /// The logarithm of the relative rotation, in the start's body frame:
    /// half the angle times the unit axis (the rotation at `s` is
    /// `q_a exp(s log)`, so twice it is the body angular velocity per unit
    /// `s`).
    #[inline]
    pub fn rotation_log(&self) -> Vec3<R> {
        self.log_rel
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dq(t: [f64; 3], axis: [f64; 3], ang: f64) -> UnitDualQuat<f64> {
        let ax = Vec3::from_array(axis)
            .try_normalize()
            .unwrap_or(Vec3::new(0.0, 0.0, 1.0));
        UnitDualQuat::from_parts(Vec3::from_array(t), Quat::from_axis_angle(ax, ang))
    }

    #[test]
    fn parts_round_trip() {
        let a = dq([1.0, -2.0, 3.0], [1.0, 1.0, 0.0], 0.7);
        let p = a.to_pose();
        assert!((p.translation - Vec3::new(1.0, -2.0, 3.0)).norm() < 1e-15);
    }

    #[test]
    fn log_exp_round_trip_tiny_and_near_pi() {
        for ang in [0.0, 1e-12, 1e-6, 0.3, 2.0, core::f64::consts::PI - 1e-4] {
            let a = dq([10.0, -4.0, 7.0], [0.2, 1.0, -0.3], ang);
            let b = UnitDualQuat::exp(a.log());
            let (pa, pb) = (a.to_pose(), b.to_pose());
            assert!((pa.translation - pb.translation).norm() < 1e-12, "{ang}");
            assert!(pa.rotation.half_angle_to(pb.rotation) < 1e-12);
        }
    }

    #[test]
    fn sclerp_of_pure_rotation_has_fixed_origin_path_on_circle() {
        // rotation about z through the origin: the body origin (at the origin) stays put
        let a = UnitDualQuat::<f64>::IDENTITY;
        let b = dq([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 1.0);
        let m = a.sclerp(b, 0.5);
        assert!(m.translation().norm() < 1e-15);
        assert!((m.rotation().angle() - 0.5).abs() < 1e-15);
    }

    #[test]
    fn screw_of_known_motion() {
        // rotate by 1 rad about z through (1, 0, 0), slide 2 along z
        let rot = Quat::from_axis_angle(Vec3::new(0.0f64, 0.0, 1.0), 1.0);
        let p = Vec3::new(1.0, 0.0, 0.0);
        let t = p - rot.rotate(p) + Vec3::new(0.0, 0.0, 2.0);
        let m = UnitDualQuat::from_parts(t, rot);
        let s = m.screw(1e-6).unwrap_or(Screw {
            angle: 0.0,
            displacement: 0.0,
            axis: Vec3::ZERO,
            moment: Vec3::ZERO,
        });
        assert!((s.angle - 1.0).abs() < 1e-14);
        assert!((s.displacement - 2.0).abs() < 1e-14);
        assert!((s.moment - p.cross(Vec3::new(0.0, 0.0, 1.0))).norm() < 1e-14);
    }

    #[test]
    fn helix_length_matches_sampled_length() {
        let a = dq([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4);
        let b = dq([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 2.5);
        let path = ScrewPath::new(a, b);
        let n = 20000;
        let mut len = 0.0;
        let mut prev = path.at(0.0).translation();
        for i in 1..=n {
            let p = path.at(i as f64 / n as f64).translation();
            len += (p - prev).norm();
            prev = p;
        }
        assert!((len - path.translation_length()).abs() < 1e-6, "{len}");
    }
}
