//! Keep-out ellipsoids and a proven lower bound of a point's distance to
//! one, computed with a fixed number of steps.
//!
//! # The distance
//! In the ellipsoid's frame (semi-axes `e_i`, the point `y` taken into the
//! first octant by symmetry) the closest point of a point outside is
//! `x_i = e_i^2 y_i / (t + e_i^2)` for the root `t* > 0` of
//! `F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1`, which decreases on `t > 0`
//! (Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
//! hyperellipsoid"). The distance along that curve is
//! `d(t) = t sqrt(sum (y_i / (t + e_i^2))^2)`, and each term
//! `t / (t + e_i^2)` increases with `t`, so `d` increases: any `t <= t*`
//! gives `d(t) <= dist` (a lower bound) and any `t >= t*` gives
//! `d(t) >= dist` (an upper bound). Bisection on `[0, e_max |y|]` (where
//! `F <= 0`) keeps one of each, so each step either proves the point clear
//! (the lower bound above the threshold), proves it not clear (the upper
//! bound at or below it: refusing is always safe), or halves the bracket;
//! after [`STEPS`] steps an undecided point is refused. Rounding: `F` is
//! trusted only when it is farther from 0 than [`slack::rel`] of its terms,
//! and the bounds are shrunk or grown by the same slack, so a point is
//! called clear only when the exact distance exceeds the threshold.
//!
//! Two cheaper bounds decide most points first. With `s^2 = sum (y_i /
//! e_i)^2` (`s <= 1`: inside), `sE` is `E` grown by `(s - 1) E`, which holds
//! the ball of radius `(s - 1) e_min`, so `dist >= (s - 1) e_min`; and
//! `y / s` lies on the surface, so `dist <= |y| (1 - 1/s)`.
//!
//! Inflating the semi-axes by `r` is not a conservative test (that
//! ellipsoid lies inside the Minkowski sum with a ball of radius `r`), which
//! is why the test is on the distance.

use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;

/// Bisection steps of the distance test: an undecided point after this
/// many is refused (in `f64` the bracket is then `2^-48` of its start, far
/// below any margin; in `f32` the rounding slack decides first).
pub const STEPS: u32 = 48;

/// A keep-out ellipsoid: a valid pose keeps every body sphere clear of it.
///
/// # Storage
/// `#[repr(C)]`: `center`, `semi_axes`, `orientation`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Ellipsoid<R> {
    /// Centre (m), scenario frame.
    pub center: Vec3<R>,
    /// Semi-axes (m) along the ellipsoid's own x, y, z axes; positive.
    pub semi_axes: Vec3<R>,
    /// The rotation of the ellipsoid's axes into the scenario frame (unit,
    /// `[w, x, y, z]`; a non-unit one is normalised).
    pub orientation: Quat<R>,
}

impl<R: Real> Ellipsoid<R> {
    /// `true` when the centre is finite, every semi-axis positive and finite,
    /// and the orientation can be normalised.
    pub fn is_valid(&self) -> bool {
        let a = self.semi_axes;
        self.center.is_finite()
            && a.is_finite()
            && a.x > R::ZERO
            && a.y > R::ZERO
            && a.z > R::ZERO
            && self.orientation.try_normalize().is_some()
    }

    /// The largest semi-axis: every point of the ellipsoid is within it of
    /// the centre.
    #[inline]
    pub fn reach(&self) -> R {
        self.semi_axes.x.max(self.semi_axes.y).max(self.semi_axes.z)
    }

    /// The point in the ellipsoid's frame, in the first octant.
    #[inline]
    fn local(&self, p: Vec3<R>) -> Vec3<R> {
        let q = self.orientation.try_normalize().unwrap_or(Quat::IDENTITY);
        let y = q.conjugate().rotate(p - self.center);
        Vec3::new(y.x.abs(), y.y.abs(), y.z.abs())
    }

    /// `true` only when the distance from `p` to the ellipsoid is certainly
    /// greater than `threshold` (m, `>= 0`); see the module docs.
    pub fn is_clear_of(&self, p: Vec3<R>, threshold: R) -> bool {
        let c = Closest::new(self, p);
        let rel = slack::rel::<R>();
        if !c.outside() {
            return false; // inside, on the surface, or not a number
        }
        if c.crude_lower() > threshold {
            return true;
        }
        if c.y.norm() * (R::ONE - R::ONE / c.s2.sqrt()) * (R::ONE + rel) <= threshold {
            return false;
        }
        let (mut lo, mut hi) = (R::ZERO, c.t_max());
        for _ in 0..STEPS {
            let mid = (lo + hi) * R::HALF;
            let sum = c.f(mid);
            if sum > R::ONE + rel * (R::ONE + sum) {
                // exactly above 1: `mid < t*`
                lo = mid;
                if c.d(lo) * (R::ONE - rel) > threshold {
                    return true;
                }
            } else if sum < R::ONE - rel * (R::ONE + sum) {
                // exactly below 1: `mid > t*`
                hi = mid;
                if c.d(hi) * (R::ONE + rel) <= threshold {
                    return false;
                }
            } else {
                // `mid` is the root to rounding: the distance is `d(mid)`
                // to a few eps
                return c.d(mid) * (R::ONE - R::from_f64(4.0) * rel) > threshold;
            }
        }
        false
    }

    /// A lower bound of the distance (m) from `p` to the ellipsoid (0
    /// inside): the cheap `(s - 1) e_min` bound refined by the bisection of
    /// the module docs, for clearances and reports.
    pub fn distance_lower_bound(&self, p: Vec3<R>) -> R {
        let c = Closest::new(self, p);
        let rel = slack::rel::<R>();
        if !c.outside() {
            return R::ZERO;
        }
        let (mut lo, mut hi) = (R::ZERO, c.t_max());
        for _ in 0..STEPS {
            let mid = (lo + hi) * R::HALF;
            let sum = c.f(mid);
            if sum > R::ONE + rel * (R::ONE + sum) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        c.crude_lower().max(c.d(lo) * (R::ONE - rel)).max(R::ZERO)
    }
}

/// The closest-point problem of one point and one ellipsoid, in the
/// ellipsoid's frame (module docs).
struct Closest<R> {
    /// The point, first octant.
    y: Vec3<R>,
    /// The semi-axes.
    e: Vec3<R>,
    /// `sum (y_i / e_i)^2`.
    s2: R,
}

impl<R: Real> Closest<R> {
    #[inline]
    fn new(ell: &Ellipsoid<R>, p: Vec3<R>) -> Self {
        let (y, e) = (ell.local(p), ell.semi_axes);
        let s2 = (y.x / e.x) * (y.x / e.x) + (y.y / e.y) * (y.y / e.y) + (y.z / e.z) * (y.z / e.z);
        Self { y, e, s2 }
    }

    /// Certainly outside (`s^2 > 1` beyond rounding, and a number).
    #[inline]
    fn outside(&self) -> bool {
        self.s2 > R::ONE + slack::rel::<R>() && self.s2.is_finite()
    }

    /// `(s - 1) e_min`, shrunk for rounding: a lower bound of the distance.
    #[inline]
    fn crude_lower(&self) -> R {
        let e_min = self.e.x.min(self.e.y).min(self.e.z);
        (self.s2.sqrt() - R::ONE) * e_min * (R::ONE - slack::rel::<R>())
    }

    /// A multiplier at which `F <= 0`: `e_max |y|`.
    #[inline]
    fn t_max(&self) -> R {
        self.e.x.max(self.e.y).max(self.e.z) * self.y.norm()
    }

    /// `F(t) + 1 = sum (e_i y_i / (t + e_i^2))^2`.
    #[inline]
    fn f(&self, t: R) -> R {
        let term = |ei: R, yi: R| {
            let v = ei * yi / (t + ei * ei);
            v * v
        };
        term(self.e.x, self.y.x) + term(self.e.y, self.y.y) + term(self.e.z, self.y.z)
    }

    /// `d(t) = t sqrt(sum (y_i / (t + e_i^2))^2)`, the distance to the
    /// curve's point at `t`.
    #[inline]
    fn d(&self, t: R) -> R {
        let term = |ei: R, yi: R| {
            let v = yi / (t + ei * ei);
            v * v
        };
        t * (term(self.e.x, self.y.x) + term(self.e.y, self.y.y) + term(self.e.z, self.y.z)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    /// The distance from `p` to the ellipsoid by brute force: the minimum
    /// over a fine grid of surface points in spherical coordinates, refined
    /// around the best (an upper bound that converges from above).
    fn brute_distance(e: &Ellipsoid<f64>, p: Vec3<f64>) -> f64 {
        let q = e.orientation.try_normalize().unwrap_or(Quat::IDENTITY);
        let a = e.semi_axes;
        let surf = |th: f64, ph: f64| {
            let local = Vec3::new(
                a.x * th.sin() * ph.cos(),
                a.y * th.sin() * ph.sin(),
                a.z * th.cos(),
            );
            q.rotate(local) + e.center
        };
        let (mut best, mut bt, mut bp) = (f64::INFINITY, 0.0, 0.0);
        let n = 200;
        for i in 0..=n {
            for j in 0..2 * n {
                let th = core::f64::consts::PI * i as f64 / n as f64;
                let ph = core::f64::consts::PI * j as f64 / n as f64;
                let d = surf(th, ph).distance(p);
                if d < best {
                    (best, bt, bp) = (d, th, ph);
                }
            }
        }
        let mut step = core::f64::consts::PI / n as f64;
        for _ in 0..60 {
            let mut moved = false;
            for (dt, dp) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                let (t, p2) = (bt + dt * step, bp + dp * step);
                let d = surf(t, p2).distance(p);
                if d < best {
                    (best, bt, bp, moved) = (d, t, p2, true);
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        best
    }

    fn random_ellipsoid(rng: &mut Rng) -> Ellipsoid<f64> {
        Ellipsoid {
            center: rng.point_in_box(Vec3::new(-50.0, -50.0, -50.0), Vec3::new(50.0, 50.0, 50.0)),
            semi_axes: Vec3::new(
                rng.uniform(0.5, 150.0),
                rng.uniform(0.5, 60.0),
                rng.uniform(0.5, 60.0),
            ),
            orientation: rng.rotation(),
        }
    }

    #[test]
    fn the_lower_bound_is_below_the_brute_force_distance_and_close_to_it() {
        let mut rng = Rng::new(3);
        for case in 0..300 {
            let e = random_ellipsoid(&mut rng);
            let p = rng.point_in_box(
                Vec3::new(-250.0, -250.0, -250.0),
                Vec3::new(250.0, 250.0, 250.0),
            );
            let brute = brute_distance(&e, p);
            let lb = e.distance_lower_bound(p);
            let inside = {
                let y = e.local(p);
                let a = e.semi_axes;
                (y.x / a.x).powi(2) + (y.y / a.y).powi(2) + (y.z / a.z).powi(2) <= 1.0
            };
            if inside {
                assert_eq!(lb, 0.0, "case {case}: inside but a positive bound");
                continue;
            }
            assert!(
                lb <= brute + 1e-9,
                "case {case}: bound {lb} above the distance {brute}"
            );
            assert!(
                lb >= brute * (1.0 - 1e-6) - 1e-6,
                "case {case}: bound {lb} far below {brute}"
            );
        }
    }

    #[test]
    fn clear_is_decided_as_the_distance_says() {
        let mut rng = Rng::new(8);
        for case in 0..300 {
            let e = random_ellipsoid(&mut rng);
            let p = rng.point_in_box(
                Vec3::new(-250.0, -250.0, -250.0),
                Vec3::new(250.0, 250.0, 250.0),
            );
            let brute = brute_distance(&e, p);
            let y = e.local(p);
            let a = e.semi_axes;
            if (y.x / a.x).powi(2) + (y.y / a.y).powi(2) + (y.z / a.z).powi(2) <= 1.0 {
                assert!(!e.is_clear_of(p, 0.0), "case {case}: inside but clear");
                continue;
            }
            for th in [0.0, 0.5, 5.0, brute * 0.999, brute * 1.001, brute + 3.0] {
                let clear = e.is_clear_of(p, th);
                if clear {
                    assert!(
                        brute > th,
                        "case {case}: clear at {th} but the distance is {brute}"
                    );
                } else if brute > th * 1.001 + 1e-6 {
                    panic!("case {case}: refused at {th} with the distance {brute}");
                }
            }
        }
    }

    #[test]
    fn inflating_the_axes_is_not_the_test() {
        // a flat ellipsoid and a point 0.95 m out along the surface normal
        // at a shoulder: outside the ellipsoid with each axis grown by 1 m,
        // yet closer than 1 m
        let e = Ellipsoid {
            center: Vec3::new(0.0, 0.0, 0.0),
            semi_axes: Vec3::new(10.0, 1.0, 1.0),
            orientation: Quat::IDENTITY,
        };
        let th: f64 = 0.3;
        let x = Vec3::new(10.0 * th.cos(), th.sin(), 0.0);
        let n = Vec3::new(th.cos() / 10.0, th.sin(), 0.0)
            .try_normalize()
            .unwrap_or(Vec3::new(0.0, 1.0, 0.0));
        let p = x + n.scale(0.95);
        let grown = (p.x / 11.0).powi(2) + (p.y / 2.0).powi(2) + (p.z / 2.0).powi(2);
        assert!(grown > 1.0, "outside the grown axes: {grown}");
        let d = brute_distance(&e, p);
        assert!((d - 0.95).abs() < 1e-6, "{d}");
        assert!(
            !e.is_clear_of(p, 1.0),
            "within 1 m, so not clear of a 1 m sphere"
        );
        assert!(e.is_clear_of(p, 0.94));
    }

    #[test]
    fn bad_ellipsoids_are_invalid() {
        let ok = Ellipsoid {
            center: Vec3::new(0.0, 0.0, 0.0),
            semi_axes: Vec3::new(1.0, 2.0, 3.0),
            orientation: Quat::IDENTITY,
        };
        assert!(ok.is_valid());
        let mut b = ok;
        b.semi_axes.y = 0.0;
        assert!(!b.is_valid());
        b = ok;
        b.semi_axes.z = f64::NAN;
        assert!(!b.is_valid());
        b = ok;
        b.orientation = Quat::new(0.0, 0.0, 0.0, 0.0);
        assert!(!b.is_valid());
        b = ok;
        b.center.x = f64::INFINITY;
        assert!(!b.is_valid());
    }
}
