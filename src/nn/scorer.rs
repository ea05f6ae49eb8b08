//! Scoring a candidate node against a query: its exact metric distance, or
//! a proof, with bounds that are safe under rounding, that the distance
//! exceeds a limit the caller would reject anyway, or (in a radius query)
//! that the node is inside the radius, with a lower bound of its distance.
//! Every index scores through here, which is why they all give the same
//! bits.

use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::slack;

/// What [`Scorer::score_in`] found.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Scored<R> {
    /// Certainly farther than the limit.
    Far,
    /// Certainly within the radius; a lower bound of the distance.
    Deferred(R),
    /// The exact distance.
    Exact(R),
}

/// `metric.distance(node, query)`, or `None` when it is certain that this
/// distance exceeds `limit` (so a caller accepting only distances `<= limit`
/// loses nothing).
///
/// The expensive part of the metric is the `atan2` of the rotation term. It
/// is skipped when a cheaper bound already decides:
/// 1. the exact translation term `tt > limit`;
/// 2. a lower bound of the half angle `h` from the dot product alone
///    (`c = |q1.q2|`, 7 flops, no cross product): `cos h <= C`, with
///    `C = c (1 + 20 eps) / min(|q1|^2 |q2|^2 (1 - 12 eps), 1)` (the minimum
///    makes it an upper bound for any norms; `1/x <= 3 - 2x` on `[1/2, 1]`
///    replaces the division for near-unit ones), and `h >= 2 sin(h/2) =
///    sqrt(2 (1 - cos h)) >= sqrt(2 (1 - C))`; shrunk by `4 eps` for the
///    rounding of libm's `atan2` (which the metric uses) and of the square
///    root. Then `tt + w_r * bound > limit` implies that the computed distance
///    is above `limit` too (rounding is monotonic).
///
/// A negative or NaN weight disables every shortcut.
#[inline]
pub fn distance_within<R: Real>(
    metric: &Metric<R>,
    node: &Pose<R>,
    query: &Pose<R>,
    limit: R,
) -> Option<R> {
    Scorer::new(metric, query).score(node, limit)
}

/// [`distance_within`] with the per-query numbers computed once.
///
/// `UNIT`: every node's squared rotation norm is known to be within
/// [`slack::rel`](crate::math::slack::rel) of 1 (see [`Scorer::for_unit_nodes`]): the two per-node
/// norm terms are then per-query constants (a type parameter, so that the
/// per-node code has no branch on it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scorer<'m, R, const UNIT: bool = false> {
    metric: &'m Metric<R>,
    query: Pose<R>,
    /// `w_t^2 (1 - 16 eps)`.
    wt2: R,
    /// `|q2|^2 (1 - 12 eps)`: with the node's squared norm, a lower bound of
    /// the product of the squared norms.
    qn2: R,
    /// Both weights are non-negative: the shortcuts are sound.
    sound: bool,
    /// With `UNIT`: an upper bound of `1 / min(N, 1)` for every node
    /// (`N = |q1|^2 |q2|^2`), the factor of [`Scorer::lower`]'s `cos_up`.
    inv_unit: R,
    /// With `UNIT`: an upper bound of `N` for every node, for the deferral
    /// test of [`Scorer::score_in`].
    n_unit: R,
    /// With `UNIT`: `2 inv_unit (1 + 24 eps)`, so that `c * k2_unit` is at
    /// least twice the general `cos_up` bound.
    k2_unit: R,
    /// With `UNIT`: `w_r (1 - 6 eps)`, the general bound's `1 - 4 eps` with
    /// room for its own rounding and the product's.
    wr_lo: R,
}

/// `true` when the computed `|q|^2` of `rotation` is within
/// `slack::rel` of 1 (`false` for NaN).
#[inline]
pub(crate) fn is_unit<R: Real>(rotation: &Quat<R>) -> bool {
    let d = slack::rel::<R>();
    let n = rotation.norm_squared();
    n >= R::ONE - d && n <= R::ONE + d
}

/// An upper bound of `1 / min(x, 1)` for `x > 0`: `3 - 2x >= 1/x` on
/// `[1/2, 1]`, a division below.
#[inline(always)]
fn inv_min_one<R: Real>(x: R) -> R {
    if x >= R::HALF {
        (R::from_f64(3.0) - R::TWO * x).max(R::ONE)
    } else {
        R::ONE / x
    }
}

/// The bounds [`Scorer::lower`] computed on the way.
#[derive(Clone, Copy)]
pub(crate) struct Lower<R> {
    /// The exact translation term.
    tt: R,
    /// `|q1.q2|`.
    c: R,
    /// `|q1|^2` (1 for unit nodes: not needed then).
    n1: R,
    /// `tt + w_r lb`: a lower bound of the computed distance.
    lower: R,
}

impl<'m, R: Real> Scorer<'m, R> {
    /// The scorer for any nodes.
    #[inline(always)]
    pub(crate) fn new(metric: &'m Metric<R>, query: &Pose<R>) -> Self {
        Self::base(metric, query)
    }
}

impl<'m, R: Real> Scorer<'m, R, true> {
    /// [`Scorer::new`] for nodes whose computed squared rotation norms
    /// all passed [`is_unit`] (the grid checks each node as it is inserted):
    /// the same answers, with the norm terms computed once per query;
    /// `None` for a query whose own norm is too far from 1 (or NaN).
    ///
    /// With `n1c` the computed `|q1|^2` of a node, `1 - d <= n1c <= 1 + d`
    /// (`d = slack::rel`, a power of two: `1 - d` and `1 + d` are
    /// exact). The general bounds use the computed `n1c * qn2` as a lower
    /// bound of `N` and the computed `n1c * qn2 (1 + 32 eps)` as an upper
    /// one; here the computed `(1 - d) qn2 (1 - 4 eps)` is below the first
    /// for every node and the computed `(1 + d) qn2 (1 + 32 eps) (1 + 8
    /// eps)` above the second (the extra factors cover the roundings of both
    /// products, at most `3 eps` each way). The bounds are monotonic in
    /// these numbers, so every bound still holds, only `d` looser.
    ///
    /// The per-node lower bound is folded into two constants. `c k2_unit`:
    /// `k2_unit / 2` is at least `inv (1 + 24 eps) (1 - eps)`, so `c k2_unit
    /// / 2` is at least `c inv (1 + 21 eps)`, above the least value the
    /// general `c (1 + 20 eps) inv` can round to, which its argument covers.
    /// `lb * wr_lo` with `wr_lo <= w_r (1 - 6 eps) (1 + eps)` is at most `w_r
    /// lb (1 - 5 eps)`, below `w_r` times the general rounded `lb (1 - 4
    /// eps)`: the same half-angle bound, so the same `lower <= distance`.
    #[inline(always)]
    pub(crate) fn for_unit_nodes(metric: &'m Metric<R>, query: &Pose<R>) -> Option<Self> {
        let mut s = Self::base(metric, query);
        let eps = R::EPSILON;
        let d = slack::rel::<R>();
        let lo = (R::ONE - d) * s.qn2 * (R::ONE - eps * R::from_f64(4.0));
        let hi = (R::ONE + d)
            * s.qn2
            * (R::ONE + eps * R::from_f64(32.0))
            * (R::ONE + eps * R::from_f64(8.0));
        s.inv_unit = inv_min_one(lo);
        s.n_unit = hi;
        s.k2_unit = R::TWO * (s.inv_unit * (R::ONE + eps * R::from_f64(24.0)));
        (lo > R::ZERO && s.inv_unit.is_finite() && hi.is_finite()).then_some(s)
    }
}

impl<'m, R: Real, const UNIT: bool> Scorer<'m, R, UNIT> {
    /// The per-query numbers both kinds share.
    #[inline(always)]
    fn base(metric: &'m Metric<R>, query: &Pose<R>) -> Self {
        let qn2 = query.rotation.norm_squared() * (R::ONE - R::EPSILON * R::from_f64(12.0));
        Self {
            metric,
            query: *query,
            wt2: {
                // a subnormal square has lost the relative precision the
                // factor below relies on, and an infinite one would call
                // every node far: then no translation shortcut
                let w2 = metric.w_t * metric.w_t * (R::ONE - slack::rel_square::<R>());
                if w2 >= R::MIN_POSITIVE && w2.is_finite() {
                    w2
                } else {
                    R::ZERO
                }
            },
            qn2,
            sound: metric.w_t >= R::ZERO && metric.w_r >= R::ZERO,
            inv_unit: R::INFINITY,
            n_unit: R::INFINITY,
            k2_unit: R::INFINITY,
            wr_lo: metric.w_r * (R::ONE - R::EPSILON * R::from_f64(6.0)),
        }
    }

    /// [`score`](Self::score) behind a cheap translation-only test with its
    /// own branch: for scans where most nodes are far (the branch is then
    /// predictable). `far2` is [`far_threshold`](Self::far_threshold)`(limit)`,
    /// which the scan keeps up to date as its limit shrinks.
    #[inline(always)]
    pub(crate) fn score_far_first(&self, node: &Pose<R>, limit: R, far2: R) -> Option<R> {
        if self.far(node, far2) {
            return None;
        }
        self.score(node, limit)
    }

    /// The threshold for [`far`](Self::far): `limit^2`, but at least the
    /// smallest normal number (a subnormal square is too coarse for the
    /// relative factor of `w_t^2`; a larger threshold only prunes less).
    #[inline(always)]
    pub(crate) fn far_threshold(limit: R) -> R {
        (limit * limit).max(R::MIN_POSITIVE)
    }

    /// The translation term alone is certainly above the limit whose
    /// [`far_threshold`](Self::far_threshold) is `far2`: `w_t^2 |dt|^2 (1 -
    /// 16 eps) > limit^2` implies `tt > limit` (with `w_t^2` normal, see
    /// [`new`](Self::new); a product that underflows only says "not far").
    #[inline(always)]
    pub(crate) fn far(&self, node: &Pose<R>, far2: R) -> bool {
        let dt = node.translation - self.query.translation;
        self.sound && dt.norm_squared() * self.wt2 > far2
    }

    /// The exact distance, `metric.distance(node, query)` (the same bits
    /// as [`score`](Self::score)'s).
    #[inline(always)]
    pub(crate) fn exact(&self, node: &Pose<R>) -> R {
        self.metric.distance(node, &self.query)
    }

    /// [`score`](Self::score) for a radius query: `Far` when the distance
    /// is certainly above `limit`; with `defer`, `Deferred(lower bound)` when
    /// it is certainly at most `radius` (no `atan2`); else the exact distance.
    ///
    /// The upper bound of the computed half angle `h`: with `c = |q1.q2|`
    /// and `N = |q1|^2 |q2|^2` in `[1/2, 2]`, the angle `phi` between the
    /// quaternions has `cos phi = c / sqrt(N) >= c min(1, 2 - N)` (`1/x >=
    /// 2 - x`), so `cos phi >= C`, with `c` and `N` moved by `64 eps` and
    /// `32 eps` against the rounding of the dot product and the norms; then
    /// `phi <= (pi / (2 sqrt 2)) sqrt(2 (1 - C))` (`sin x / x >= (2 sqrt 2)
    /// / pi` on `[0, pi/4]`), and the computed `h = atan2(|v|, c)` is within
    /// `256 eps` of `phi` (the rounding of `v`, `c` and `atan2` is below
    /// `50 eps` for such norms). Rounding is monotonic, so `tt + w_r * ub <=
    /// radius` implies that the computed distance is too.
    #[inline(always)]
    pub(crate) fn score_in(&self, node: &Pose<R>, limit: R, radius: R, defer: bool) -> Scored<R> {
        let (metric, query) = (self.metric, &self.query);
        if !self.sound {
            return Scored::Exact(metric.distance(node, query));
        }
        let Some(Lower { tt, c, n1, lower }) = self.lower(node, limit) else {
            return Scored::Far;
        };
        if defer {
            let eps = R::EPSILON;
            // `n` is an upper bound of N: qn2 carries a (1 - 12 eps) factor
            let n = if UNIT {
                self.n_unit
            } else {
                n1 * self.qn2 * (R::ONE + eps * R::from_f64(32.0))
            };
            if n >= R::HALF && n <= R::TWO {
                let cos_lo = (c - slack::rel::<R>())
                    * (R::TWO - n).min(R::ONE)
                    * (R::ONE - eps * R::from_f64(4.0));
                let chord = (R::TWO * (R::ONE - cos_lo)).max(R::ZERO).sqrt()
                    * (R::ONE + eps * R::from_f64(4.0));
                let ub = chord * R::from_f64(1.110_720_8) * (R::ONE + eps * R::from_f64(4.0))
                    + eps * R::from_f64(256.0);
                if tt + metric.w_r * ub <= radius {
                    return Scored::Deferred(lower);
                }
            }
        }
        Scored::Exact(tt + metric.rotation_term(node, query))
    }

    #[inline(always)]
    pub(crate) fn score(&self, node: &Pose<R>, limit: R) -> Option<R> {
        let (metric, query) = (self.metric, &self.query);
        if !self.sound {
            return Some(metric.distance(node, query));
        }
        let l = self.lower(node, limit)?;
        Some(l.tt + metric.rotation_term(node, query))
    }

    /// The lower bound of the distance (the module docs' steps 1 and 2), or
    /// `None` when it is above `limit`. Only for sound weights.
    #[inline(always)]
    fn lower(&self, node: &Pose<R>, limit: R) -> Option<Lower<R>> {
        let metric = self.metric;
        // every bound is computed and one branch decides: the individual tests
        // are data-dependent coin flips, so branching on each costs more in
        // mispredictions than computing all of them
        let dt = node.translation - self.query.translation;
        let n2 = dt.norm_squared();
        let q1 = node.rotation;
        let c = q1.dot(self.query.rotation).abs();
        // `w_r` times the lower bound of the half angle
        let (n1, rot) = if UNIT {
            // the per-query constants of `for_unit_nodes`: `2 (1 - C)` is
            // `2 - c k2` (scaling by 2 is exact)
            let lb = (R::TWO - c * self.k2_unit).max(R::ZERO).sqrt();
            (R::ONE, lb * self.wr_lo)
        } else {
            let n1 = q1.norm_squared();
            // an upper bound of 1 / min(n1 qn2, 1)
            let inv = inv_min_one(n1 * self.qn2);
            let cos_up = c * (R::ONE + R::EPSILON * R::from_f64(20.0)) * inv;
            let lb = (R::TWO * (R::ONE - cos_up)).max(R::ZERO).sqrt()
                * (R::ONE - R::EPSILON * R::from_f64(4.0));
            (n1, metric.w_r * lb)
        };
        // the same operations as `Metric::translation_term`, so the same bits
        let tt = metric.w_t * n2.sqrt();
        let lower = tt + rot;
        // `tt + w_r lb >= tt`, so this also rejects `tt > limit`, a negative
        // limit and NaN
        if !(lower <= limit) {
            return None;
        }
        Some(Lower { tt, c, n1, lower })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3::Vec3;
    use crate::rng::Rng;

    /// The per-query bounds for unit nodes are exact or a proof, as the
    /// general ones: on random pairs, pairs a hair apart (cosine near 1)
    /// and at limits equal to the distance, in both precisions.
    fn unit_scorer_is_exact_or_a_proof<R: Real>() {
        let mut rng = Rng::new(11);
        let metric = Metric::new(R::ONE, R::from_f64(10.0));
        let (lo, hi) = (
            Vec3::new(R::ZERO, R::ZERO, R::ZERO),
            Vec3::new(R::from_f64(30.0), R::from_f64(30.0), R::from_f64(30.0)),
        );
        for i in 0..20_000 {
            let q: Pose<R> = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let rotation = if i % 3 == 0 {
                // a hair away from the query's rotation
                let e = R::from_f64(1e-4) * rng.unit::<R>();
                let r = q.rotation;
                Quat::new(r.w + e, r.x - e, r.y, r.z + e)
                    .try_normalize()
                    .unwrap_or(r)
            } else {
                rng.rotation()
            };
            let node = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation,
            };
            assert!(is_unit(&node.rotation) && is_unit(&q.rotation));
            let fast = Scorer::for_unit_nodes(&metric, &q).expect("a unit query");
            let d = metric.distance(&node, &q);
            for limit in [
                d,
                d * R::from_f64(0.9),
                d * R::from_f64(1.1),
                R::from_f64(15.0),
            ] {
                match fast.score(&node, limit) {
                    Some(x) => assert_eq!(x.to_bits_u64(), d.to_bits_u64()),
                    None => assert!(d > limit, "pruned {d:?} <= {limit:?}"),
                }
                match fast.score_in(&node, limit, limit, true) {
                    Scored::Far => assert!(d > limit),
                    Scored::Deferred(lower) => {
                        assert!(lower <= d && d <= limit, "{lower:?} {d:?} {limit:?}")
                    }
                    Scored::Exact(x) => assert_eq!(x.to_bits_u64(), d.to_bits_u64()),
                }
            }
            // at the exact distance nothing may be pruned
            assert!(fast.score(&node, d).is_some());
        }
    }

    #[test]
    fn unit_scorer_is_exact_or_a_proof_f64() {
        unit_scorer_is_exact_or_a_proof::<f64>();
    }

    #[test]
    fn unit_scorer_is_exact_or_a_proof_f32() {
        unit_scorer_is_exact_or_a_proof::<f32>();
    }

    #[test]
    fn unit_check_takes_normalised_rotations_only() {
        let Some(q) = Quat::new(0.3f64, -0.5, 0.7, 0.1).try_normalize() else {
            panic!("a non-zero quaternion normalises");
        };
        assert!(is_unit(&q));
        assert!(!is_unit(&q.scale(1.001)));
        assert!(!is_unit(&Quat::new(f64::NAN, 0.0, 0.0, 0.0)));
        // a query far from unit norm gets the general scorer
        let m = Metric::new(1.0, 10.0);
        let p = |r| Pose {
            translation: Vec3::new(0.0, 0.0, 0.0),
            rotation: r,
        };
        assert!(Scorer::for_unit_nodes(&m, &p(q)).is_some());
        assert!(Scorer::for_unit_nodes(&m, &p(Quat::new(0.0, 0.0, 0.0, 0.0))).is_none());
    }
}
