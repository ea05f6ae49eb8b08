//! A cone on a body axis against a fixed world direction, decided exactly
//! along a SLERP: the quadratic form of the cone and its closed-form extreme
//! over an arc (the argument is in the [parent module](super)'s docs).

use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;

/// Below this half angle (rad) of an edge's rotation the great-circle
/// direction `q_perp` is ill-conditioned in the format (its rounding grows as
/// `eps / sin(Omega)`); the edge is then bounded by its chord instead.
pub(super) const SMALL_HALF_ANGLE: f64 = 1.0 / 32.0;

/// `f(q) = q^T M q = (d . R(q) b - cos(theta)) |q|^2` for unit `b`, `d`:
/// positive when the body axis `b` lies strictly inside the cone of
/// half-angle `theta` about the world direction `d`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Form<R> {
    m: [[R; 4]; 4],
}

impl<R: Real> Form<R> {
    /// The form of the cone about `d` (world) for the body axis `b` and
    /// `cos(theta)`; `sign = -1` negates it (a keep-out cone: then `f > 0`
    /// means the axis is strictly outside).
    pub(super) fn new(b: Vec3<R>, d: Vec3<R>, cos: R, sign: R) -> Self {
        let db = d.dot(b);
        let c = b.cross(d).to_array();
        let (ba, da) = (b.to_array(), d.to_array());
        let mut m = [[R::ZERO; 4]; 4];
        if let Some(row) = m.get_mut(0) {
            row[0] = (db - cos) * sign;
            row[1] = c[0] * sign;
            row[2] = c[1] * sign;
            row[3] = c[2] * sign;
        }
        for i in 0..3 {
            for j in 0..3 {
                let mut v = ba[i] * da[j] + da[i] * ba[j];
                if i == j {
                    v = v - db - cos;
                }
                if let Some(x) = m.get_mut(i + 1).and_then(|r| r.get_mut(j + 1)) {
                    *x = v * sign;
                }
            }
            if let Some(x) = m.get_mut(i + 1).and_then(|r| r.get_mut(0)) {
                *x = c[i] * sign;
            }
        }
        Self { m }
    }

    /// `p^T M q`.
    #[inline]
    pub(super) fn bilinear(&self, p: &Quat<R>, q: &Quat<R>) -> R {
        let (p, q) = (p.to_array(), q.to_array());
        let mut s = R::ZERO;
        for (row, pi) in self.m.iter().zip(p) {
            let mut t = R::ZERO;
            for (mij, qj) in row.iter().zip(q) {
                t += *mij * qj;
            }
            s += pi * t;
        }
        s
    }

    /// `q^T M q`.
    #[inline]
    pub(super) fn eval(&self, q: &Quat<R>) -> R {
        self.bilinear(q, q)
    }
}

/// The largest value of `m + a cos(psi) + b sin(psi)` over `psi` in
/// `[lo, hi]`, `0 <= hi - lo <= pi`: the larger end, or `m + rho` when the
/// maximum's angle `atan2(b, a)` lies in the interval. Deciding "inside"
/// with room (`tol` of `rho`) only ever adds `m + rho`, an upper bound of
/// the whole sinusoid, so the answer never falls below the true maximum by
/// more than the rounding of its inputs.
fn sinusoid_max<R: Real>(m: R, a: R, b: R, lo: R, hi: R) -> R {
    let (sl, cl) = (lo.sin(), lo.cos());
    let (sh, ch) = (hi.sin(), hi.cos());
    let end_lo = m + a * cl + b * sl;
    let end_hi = m + a * ch + b * sh;
    let rho = (a * a + b * b).sqrt();
    // (a, b) rotated back by `lo`: its angle must lie in [0, hi - lo]
    let ar = a * cl + b * sl;
    let br = b * cl - a * sl;
    let w = hi - lo;
    let tol = rho * R::from_f64(1e-3);
    let inside = br >= -tol && ar * w.sin() - br * w.cos() >= -tol;
    if inside { m + rho } else { end_lo.max(end_hi) }
}

/// An upper bound of `f` along the shortest SLERP from `q0` to `q1`
/// restricted to the edge parameters `[s_lo, s_hi]` (`0 <= s_lo <= s_hi <=
/// 1`), padded by the rounding slack of the computation: when the result is
/// negative, the exact `f` is negative on that part of the arc.
pub(super) fn max_on_slerp<R: Real>(
    form: &Form<R>,
    q0: &Quat<R>,
    q1: &Quat<R>,
    s_lo: R,
    s_hi: R,
) -> R {
    let c = q0.dot(*q1);
    if c.abs() < slack::rel::<R>() {
        // a half turn: which of the two arcs the steering takes is decided by
        // a rounded sign, so both must pass
        let neg = -*q1;
        return arc_max(form, q0, q1, s_lo, s_hi).max(arc_max(form, q0, &neg, s_lo, s_hi));
    }
    let q1 = if c < R::ZERO { -*q1 } else { *q1 };
    arc_max(form, q0, &q1, s_lo, s_hi)
}

/// [`max_on_slerp`] on the arc from `q0` to `q1` (`q0 . q1 >= 0` up to
/// rounding).
fn arc_max<R: Real>(form: &Form<R>, q0: &Quat<R>, q1: &Quat<R>, s_lo: R, s_hi: R) -> R {
    let end_slack = slack::rel::<R>();
    let f0 = form.eval(q0);
    let f1 = form.eval(q1);
    let c = q0.dot(*q1);
    let perp = q1.add(q0.scale(-c));
    let sin_omega = perp.norm();
    let omega = sin_omega.atan2(c.abs());
    if !(omega >= R::from_f64(SMALL_HALF_ANGLE)) {
        // the chord bound: along a great circle f is a sinusoid in 2 phi of
        // amplitude <= 1 (f spans at most [-1 - cos, 1 - cos]), so
        // |f''| <= 4 and f exceeds the chord by at most 4 Omega^2 / 8
        return f0.max(f1) + omega * omega * R::HALF + end_slack;
    }
    let qp = perp.scale(R::ONE / sin_omega);
    let a = f0;
    let b = form.bilinear(q0, &qp);
    let g = form.eval(&qp);
    let mid = (a + g) * R::HALF;
    let amp_c = (a - g) * R::HALF;
    let two = omega * R::TWO;
    let interior = sinusoid_max(mid, amp_c, b, two * s_lo, two * s_hi);
    let slack = slack::rel::<R>() * (R::TWO + R::ONE / sin_omega);
    // the ends that are the edge's own poses are exact; use them when the
    // interval reaches them (tighter than the sinusoid's rounding)
    let mut best = interior + slack;
    if s_lo <= R::ZERO && s_hi >= R::ONE {
        best = best.max(f0.max(f1) + end_slack);
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    fn unit(rng: &mut Rng) -> Vec3<f64> {
        rng.rotation::<f64>().rotate(Vec3::new(1.0, 0.0, 0.0))
    }

    /// The form is `d . R(q) b - cos` for this crate's convention
    /// ([w, x, y, z], Hamilton, body to world), on random rotations.
    #[test]
    fn form_is_the_cone_cosine() {
        let mut rng = Rng::new(11);
        for _ in 0..2000 {
            let (b, d) = (unit(&mut rng), unit(&mut rng));
            let cos = rng.uniform(-1.0, 1.0);
            let q = rng.rotation::<f64>();
            let f = Form::new(b, d, cos, 1.0);
            let direct = d.dot(q.rotate(b)) - cos;
            assert!((f.eval(&q) - direct).abs() < 1e-12);
            let s = q.scale(1.7);
            assert!(
                (f.eval(&s) - direct * 1.7 * 1.7).abs() < 1e-11,
                "homogeneous"
            );
            assert!((Form::new(b, d, cos, -1.0).eval(&q) + direct).abs() < 1e-12);
        }
    }

    /// The bound is at least the true maximum of `f` over finely sampled
    /// SLERPs (f64), and close to it (no needless rejection).
    #[test]
    fn max_bounds_fine_sampling_and_is_tight() {
        let mut rng = Rng::new(12);
        for k in 0..3000 {
            let (b, d) = (unit(&mut rng), unit(&mut rng));
            let cos = rng.uniform(-0.9, 0.9);
            let f = Form::new(b, d, cos, if k % 2 == 0 { 1.0 } else { -1.0 });
            let q0 = rng.rotation::<f64>();
            let q1 = match k % 4 {
                0 => q0 * Quat::exp_pure(unit(&mut rng).scale(0.01)), // small
                _ => rng.rotation::<f64>(),
            };
            let (lo, hi) = if k % 3 == 0 {
                let a = rng.unit::<f64>();
                let b2 = rng.unit::<f64>();
                (a.min(b2), a.max(b2))
            } else {
                (0.0, 1.0)
            };
            let bound = max_on_slerp(&f, &q0, &q1, lo, hi);
            let mut true_max = f64::NEG_INFINITY;
            for i in 0..=2000 {
                let s = lo + (hi - lo) * f64::from(i) / 2000.0;
                true_max = true_max.max(f.eval(&q0.slerp(q1, s)));
            }
            assert!(bound >= true_max - 1e-12, "k={k} {bound} < {true_max}");
            // tight: a small arc is bounded as a whole by its chord bound
            // (loss <= Omega^2 / 2 < 5e-4), any other within rounding
            let reference = if q0.angle_to(q1) < 2.0 * SMALL_HALF_ANGLE {
                (0..=2000)
                    .map(|i| f.eval(&q0.slerp(q1, f64::from(i) / 2000.0)))
                    .fold(f64::NEG_INFINITY, f64::max)
            } else {
                true_max
            };
            assert!(
                bound - reference < 5e-4 + 1e-9,
                "k={k} loose: {bound} vs {reference}"
            );
        }
    }
}
