//! Informed sampling over the whole of SE(3): once a path of cost `c` exists,
//! poses are drawn uniformly from the set that could still be on a cheaper
//! path, `h(start, x) + h(x, goal region) < c` (Gammell et al. 2014, with the
//! rotation included).
//!
//! # The informed set
//! `h` is the metric itself, which is a lower bound of any path's cost
//! (the cost is a sum of metric edges, and the metric obeys the triangle
//! inequality in both terms). To the goal *region* the bound subtracts the
//! tolerances: a pose `y` of the region is within `tol_t` of the goal's
//! translation and within half the full-angle tolerance, `tau = tol_r / 2`,
//! of the goal's half angle, so
//! `h(x, region) = w_t (|t - t_g| - tol_t)+ + w_r (a(q, q_g) - tau)+`, with
//! `a` the metric's half angle `acos|q1 . q2|`. A pose outside the set can
//! never lower the best cost; every pose inside can.
//!
//! # How a pose is drawn (exact rejection)
//! With `r(q) = a(q, q_s) + (a(q, q_g) - tau)+` and
//! `ht(t) = |t - t_s| + (|t - t_g| - tol_t)+`, the set is
//! `w_r r(q) + w_t ht(t) < c`. One try:
//! 1. the rotation: uniform in a geodesic ball around the midpoint `m` of
//!    `q_s, q_g` that holds every feasible `q` (radius `L / 2` with
//!    `L = (c - w_t (|t_s - t_g| - tol_t)+) / w_r + tau` when
//!    `L < pi - a(q_s, q_g)`: the spherical median bound
//!    `cos(median) = (cos a + cos b) / (2 cos(d/2)) >= cos(L / 2)`; else the
//!    triangle inequality's `(L + a(q_s, q_g)) / 2`; the whole rotation group
//!    past `pi / 2`). In exponential coordinates around `m` Haar measure is
//!    `sin^2(theta) dtheta dOmega`: the axis is uniform on the sphere, `theta`
//!    is `rho` times the largest of three uniforms (density `theta^2`) kept with
//!    probability `(sin theta / theta)^2`;
//! 2. `q` is kept when `r(q)` fits the budget, and then with probability
//!    `V(q) / V_max`, the volume of its translation proposal over the largest
//!    one: the proposal's density in `q` is then the same for every `q`;
//! 3. the translation: uniform in the prolate spheroid with foci `t_s`, `t_g`
//!    and `|t - t_s| + |t - t_g| < (c - w_r r(q)) / w_t + tol_t` (which holds
//!    the translation slice, since `(x - tol)+ >= x - tol`), from a uniform
//!    point of the unit ball (rejection from the cube); when the largest
//!    spheroid is bigger than the bounds' box, uniform in the box instead (and
//!    step 2's volume ratio is 1);
//! 4. the pose is kept when it lies in the box and in the set (exact test).
//!
//! Every step either keeps or drops a proposal whose density is constant on
//! the set, so a kept pose is uniform on the set. Planar problems and boxes
//! with a fixed axis (where a spheroid has no volume) use the plain uniform
//! sampler in step 1-3 instead, with the same exact test.
//!
//! # Bounded tries and the fallback
//! [`Informed::sample`] makes at most `tries` tries and then returns `None`;
//! the planner then draws from the plain uniform sampler. The planner's
//! sampling is then a mixture of the uniform law on the informed set and the
//! uniform law on the whole space; restricted to the informed set both are
//! uniform, so the density argument (every part of the informed set is
//! sampled in proportion to its measure) still holds. Everything is drawn
//! from the crate's [`Rng`]: a seed gives the same poses.

use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::rng::Rng;
use crate::space::{Bounds, GoalTolerance};

/// The informed sampler of one problem (everything that does not depend on
/// the best cost, prepared once).
#[derive(Clone, Copy, Debug)]
pub struct Informed<R> {
    start: Pose<R>,
    goal: Pose<R>,
    tol: GoalTolerance<R>,
    metric: Metric<R>,
    bounds: Bounds<R>,
    /// Half the goal's full-angle tolerance (the metric's half angle).
    tau: R,
    /// `a(q_s, q_g)`.
    d0: R,
    /// The rotation midway between start and goal.
    mid: Quat<R>,
    /// `|t_s - t_g|`.
    focal: R,
    /// The spheroid's frame: `e1` along `t_g - t_s`.
    e1: Vec3<R>,
    e2: Vec3<R>,
    e3: Vec3<R>,
    centre: Vec3<R>,
    /// Volume of the bounds' box.
    box_volume: R,
    /// No spheroid sampling: a fixed axis (planar) or a planar rotation set.
    plain: bool,
    planar_normal: Option<Vec3<R>>,
}

fn pos<R: Real>(x: R) -> R {
    x.max(R::ZERO)
}

impl<R: Real> Informed<R> {
    /// The sampler of a problem with normalised `start` and `goal`.
    pub fn new(
        bounds: Bounds<R>,
        start: Pose<R>,
        goal: Pose<R>,
        tol: GoalTolerance<R>,
        metric: Metric<R>,
    ) -> Self {
        let (ts, tg) = (start.translation, goal.translation);
        let focal = ts.distance(tg);
        let e1 = (tg - ts)
            .try_normalize()
            .unwrap_or(Vec3::new(R::ONE, R::ZERO, R::ZERO));
        // the axis least aligned with e1 makes a well-conditioned cross product
        let (ax, ay, az) = (e1.x.abs(), e1.y.abs(), e1.z.abs());
        let other = if ax <= ay && ax <= az {
            Vec3::new(R::ONE, R::ZERO, R::ZERO)
        } else if ay <= az {
            Vec3::new(R::ZERO, R::ONE, R::ZERO)
        } else {
            Vec3::new(R::ZERO, R::ZERO, R::ONE)
        };
        let e2 = e1
            .cross(other)
            .try_normalize()
            .unwrap_or(Vec3::new(R::ZERO, R::ONE, R::ZERO));
        let e3 = e1.cross(e2);
        let ext = bounds.max - bounds.min;
        let planar_normal = bounds.planar_normal();
        let fixed = (0..3).any(|i| bounds.is_fixed(i));
        Self {
            start,
            goal,
            tol,
            metric,
            bounds,
            tau: tol.rotation * R::HALF,
            d0: start.rotation.half_angle_to(goal.rotation),
            mid: start.rotation.slerp(goal.rotation, R::HALF),
            focal,
            e1,
            e2,
            e3,
            centre: ts.lerp(tg, R::HALF),
            box_volume: ext.x * ext.y * ext.z,
            plain: fixed || planar_normal.is_some(),
            planar_normal,
        }
    }

    /// The rotation part of the bound, `r(q)` (half-angle radians).
    #[inline]
    fn rotation_bound(&self, q: &Quat<R>) -> R {
        q.half_angle_to(self.start.rotation) + pos(q.half_angle_to(self.goal.rotation) - self.tau)
    }

    /// The translation part of the bound, `ht(t)` (metres).
    #[inline]
    fn translation_bound(&self, t: Vec3<R>) -> R {
        t.distance(self.start.translation)
            + pos(t.distance(self.goal.translation) - self.tol.translation)
    }

    /// `h(start, x) + h(x, goal region)`: the least cost of a path from the
    /// start through `x` into the goal region.
    #[inline]
    pub fn heuristic(&self, x: &Pose<R>) -> R {
        self.metric.w_t * self.translation_bound(x.translation)
            + self.metric.w_r * self.rotation_bound(&x.rotation)
    }

    /// `true` when `x` lies in the bounds and in the informed set of `c`.
    #[inline]
    pub fn contains(&self, x: &Pose<R>, c: R) -> bool {
        self.bounds
            .contains(x.translation, self.bounds.planar_tolerance())
            && self.heuristic(x) < c
    }

    /// The least cost of any path: `h(start, goal region)`.
    pub fn lower_bound(&self) -> R {
        self.metric.w_t * pos(self.focal - self.tol.translation)
            + self.metric.w_r * pos(self.d0 - self.tau)
    }

    /// A pose uniform on the informed set of `c`, or `None` after `tries`
    /// failed tries (see the module docs for the fallback).
    pub fn sample(&self, rng: &mut Rng, c: R, tries: u32) -> Option<Pose<R>> {
        if !(c > self.lower_bound()) {
            return None;
        }
        for _ in 0..tries {
            let x = if self.plain {
                self.plain_try(rng)
            } else {
                self.spheroid_try(rng, c)
            };
            if let Some(x) = x
                && self.contains(&x, c)
            {
                return Some(x);
            }
        }
        None
    }

    /// A proposal of the plain uniform sampler (box and rotation group).
    fn plain_try(&self, rng: &mut Rng) -> Option<Pose<R>> {
        let translation = rng.point_in_box(self.bounds.min, self.bounds.max);
        let rotation = match self.planar_normal {
            Some(n) => rng.rotation_about(n),
            None => rng.rotation(),
        };
        Some(Pose {
            translation,
            rotation,
        })
    }

    /// One try of steps 1-3 of the module docs (the caller makes step 4).
    fn spheroid_try(&self, rng: &mut Rng, c: R) -> Option<Pose<R>> {
        let (w_t, w_r) = (self.metric.w_t, self.metric.w_r);
        let lt_min = pos(self.focal - self.tol.translation);
        // step 1: the rotation
        let q = if w_r > R::ZERO {
            let l = (c - w_t * lt_min) / w_r + self.tau;
            let rho = if l < R::PI - self.d0 {
                l * R::HALF
            } else {
                (l + self.d0) * R::HALF
            };
            if rho >= R::FRAC_PI_2 {
                rng.rotation()
            } else {
                self.ball_rotation(rng, rho)?
            }
        } else {
            rng.rotation()
        };
        // step 2: the budget left for the translation, and the volume ratio
        let r_min = pos(self.d0 - self.tau);
        let bt = (c - w_r * self.rotation_bound(&q)) / w_t;
        if !(bt > lt_min) {
            return None;
        }
        let s = bt + self.tol.translation;
        let s_max = (c - w_r * r_min) / w_t + self.tol.translation;
        let half_f = self.focal * R::HALF;
        let semi = |s: R| {
            let a = s * R::HALF;
            (a, pos(a * a - half_f * half_f))
        };
        let (a, b2) = semi(s);
        let (a_max, b2_max) = semi(s_max);
        let v_max = R::from_f64(4.0 / 3.0) * R::PI * a_max * b2_max;
        let translation = if v_max >= self.box_volume {
            rng.point_in_box(self.bounds.min, self.bounds.max)
        } else {
            if !(rng.unit::<R>() * a_max * b2_max < a * b2) {
                return None;
            }
            // step 3: uniform in the spheroid
            let u = unit_ball::<R>(rng)?;
            let b = b2.sqrt();
            self.centre + self.e1.scale(u.x * a) + self.e2.scale(u.y * b) + self.e3.scale(u.z * b)
        };
        Some(Pose {
            translation,
            rotation: q,
        })
    }

    /// A rotation uniform (Haar) in the geodesic ball of half-angle radius
    /// `rho < pi/2` around the midpoint, `None` when the radial draw is
    /// rejected.
    fn ball_rotation(&self, rng: &mut Rng, rho: R) -> Option<Quat<R>> {
        let z = R::TWO * rng.unit::<R>() - R::ONE;
        let phi = R::TAU * rng.unit::<R>();
        let rxy = pos(R::ONE - z * z).sqrt();
        let axis = Vec3::new(rxy * phi.cos(), rxy * phi.sin(), z);
        let (u1, u2, u3) = (rng.unit::<R>(), rng.unit::<R>(), rng.unit::<R>());
        let theta = rho * u1.max(u2).max(u3);
        let (s, c) = (theta.sin(), theta.cos());
        // keep with probability (sin theta / theta)^2 <= 1
        if !(rng.unit::<R>() * theta * theta <= s * s) {
            return None;
        }
        let d = Quat::new(c, axis.x * s, axis.y * s, axis.z * s);
        (self.mid * d).try_normalize()
    }
}

/// A uniform point of the unit ball (rejection from the cube; `None` when the
/// point falls outside).
fn unit_ball<R: Real>(rng: &mut Rng) -> Option<Vec3<R>> {
    let lo = Vec3::new(-R::ONE, -R::ONE, -R::ONE);
    let hi = Vec3::new(R::ONE, R::ONE, R::ONE);
    let p = rng.point_in_box(lo, hi);
    if p.norm_squared() < R::ONE {
        Some(p)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(rot_g: Quat<f64>) -> Informed<f64> {
        let bounds = Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 100.0));
        let start = Pose {
            translation: Vec3::new(5.0, 5.0, 5.0),
            rotation: Quat::IDENTITY,
        };
        let goal = Pose {
            translation: Vec3::new(95.0, 95.0, 95.0),
            rotation: rot_g,
        };
        let tol = GoalTolerance {
            translation: 1.0,
            rotation: 0.05,
        };
        Informed::new(bounds, start, goal, tol, Metric::new(1.0, 10.0))
    }

    fn quarter_turn() -> Quat<f64> {
        Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), core::f64::consts::FRAC_PI_2)
    }

    /// Every sample lies in the set it was drawn for, at several budgets.
    #[test]
    fn every_sample_is_in_the_informed_set() {
        let s = problem(quarter_turn());
        let lb = s.lower_bound();
        let mut rng = Rng::new(11);
        for slack in [0.5, 3.0, 12.0, 40.0, 400.0] {
            let c = lb + slack;
            let mut got = 0;
            for _ in 0..2000 {
                if let Some(x) = s.sample(&mut rng, c, 64) {
                    assert!(s.heuristic(&x) < c, "slack {slack}");
                    assert!(s.bounds.contains(x.translation, 0.0));
                    got += 1;
                }
            }
            assert!(got > 1000, "slack {slack}: {got} of 2000");
        }
    }

    /// The rotation ball holds every feasible rotation: uniform rotations
    /// that fit the budget all lie within the ball's radius of the midpoint.
    #[test]
    fn the_rotation_ball_holds_the_rotation_set() {
        let mut rng = Rng::new(3);
        for g in [
            quarter_turn(),
            Quat::from_axis_angle(Vec3::new(0.0, 1.0, 0.0), 3.1),
            Quat::from_axis_angle(
                Vec3::new(1.0, 1.0, 0.0).scale(core::f64::consts::FRAC_1_SQRT_2),
                core::f64::consts::FRAC_PI_3,
            ),
        ] {
            let s = problem(g);
            for l_extra in [0.05, 0.3, 1.0, 2.0] {
                let l = s.d0 + l_extra;
                let rho = if l < core::f64::consts::PI - s.d0 {
                    l * 0.5
                } else {
                    (l + s.d0) * 0.5
                };
                for _ in 0..20000 {
                    let q: Quat<f64> = rng.rotation();
                    let r = q.half_angle_to(s.start.rotation) + q.half_angle_to(s.goal.rotation);
                    if r < l {
                        assert!(q.half_angle_to(s.mid) <= rho + 1e-12);
                    }
                }
            }
        }
    }

    /// Uniformity: the informed sampler's moments match those of exact
    /// rejection from the uniform box and rotation group (the slow oracle),
    /// on a budget where the oracle still accepts often.
    #[test]
    fn samples_match_rejection_from_the_uniform_space() {
        let s = problem(quarter_turn());
        let c = s.lower_bound() + 25.0;
        let n = 20000;
        let mut rng = Rng::new(21);
        let stats = |xs: &[Pose<f64>]| {
            let mut m = [0.0f64; 5];
            for x in xs {
                let t = x.translation - s.centre;
                m[0] += t.dot(s.e1);
                m[1] += t.dot(s.e1).powi(2);
                m[2] += t.dot(s.e2).powi(2) + t.dot(s.e3).powi(2);
                m[3] += x.rotation.half_angle_to(s.start.rotation);
                m[4] += x.rotation.half_angle_to(s.goal.rotation);
            }
            m.map(|v| v / xs.len() as f64)
        };
        let mut ours = Vec::new();
        while ours.len() < n {
            if let Some(x) = s.sample(&mut rng, c, 64) {
                ours.push(x);
            }
        }
        let mut oracle = Vec::new();
        while oracle.len() < n {
            let x = Pose {
                translation: rng.point_in_box(s.bounds.min, s.bounds.max),
                rotation: rng.rotation(),
            };
            if s.contains(&x, c) {
                oracle.push(x);
            }
        }
        let (a, b) = (stats(&ours), stats(&oracle));
        // tolerances: a few standard errors of each moment at n = 20000
        let tol = [1.0, 30.0, 8.0, 0.01, 0.01];
        for i in 0..5 {
            assert!(
                (a[i] - b[i]).abs() < tol[i],
                "moment {i}: {} vs {}",
                a[i],
                b[i]
            );
        }
    }

    /// A chi-square check of the rotation law: the angle to the start, binned,
    /// against the oracle's histogram.
    #[test]
    fn rotation_histogram_matches_the_oracle() {
        let s = problem(quarter_turn());
        let c = s.lower_bound() + 25.0;
        let n = 20000;
        let bins = 10;
        let mut rng = Rng::new(8);
        let bin = |x: &Pose<f64>| {
            let a = x.rotation.half_angle_to(s.start.rotation) / core::f64::consts::FRAC_PI_2;
            ((a * bins as f64) as usize).min(bins - 1)
        };
        let (mut h1, mut h2) = (vec![0.0f64; bins], vec![0.0f64; bins]);
        let mut k = 0;
        while k < n {
            if let Some(x) = s.sample(&mut rng, c, 64) {
                h1[bin(&x)] += 1.0;
                k += 1;
            }
        }
        k = 0;
        while k < n {
            let x = Pose {
                translation: rng.point_in_box(s.bounds.min, s.bounds.max),
                rotation: rng.rotation(),
            };
            if s.contains(&x, c) {
                h2[bin(&x)] += 1.0;
                k += 1;
            }
        }
        // two-sample chi-square, bins with counts only
        let mut chi = 0.0;
        let mut dof = 0;
        for i in 0..bins {
            if h1[i] + h2[i] > 0.0 {
                chi += (h1[i] - h2[i]).powi(2) / (h1[i] + h2[i]);
                dof += 1;
            }
        }
        // the 99.9 % point of chi-square with up to 9 degrees of freedom is 27.9
        assert!(
            dof >= 3 && chi < 27.9,
            "chi2 {chi} with {dof} bins: {h1:?} {h2:?}"
        );
    }

    #[test]
    fn no_sample_below_the_lower_bound() {
        let s = problem(quarter_turn());
        let mut rng = Rng::new(1);
        assert!(s.sample(&mut rng, s.lower_bound(), 64).is_none());
    }
}
