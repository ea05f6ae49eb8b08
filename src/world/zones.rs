//! Which keep-out spheres one planner iteration can meet: gathered once per
//! iteration around its new pose ([`NearZones`]), optionally from the zones
//! kept in order along one axis ([`ZoneOrder`]), so that each of the
//! iteration's edges looks at a handful of zones instead of all of them.
//!
//! Every edge of one iteration has an end at the new pose `x` and the other
//! within translation `D` of it, so it lies within `D (1/2 + pi/4)` of `x`
//! (a helix is at most `pi/2` times its chord, and every point of a path of
//! length `L` is within `L/2` of one of its ends); the zones meeting that
//! ball, inflated by the margin, are the only ones those edges can meet.
//! With the zones in order, the gathering reads only the slab of centres
//! within that reach plus the largest radius and the margin of `x` along the
//! axis (a binary search, then a scan). Both gatherings keep the same zones:
//! every bound carries a rounding slack ([`slack::rel`]), so a zone is left
//! out only when it certainly cannot meet the ball.

use super::sphere::Sphere;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;

/// Indices of the zones near a point, gathered once per planner iteration so
/// that each edge looks at a handful of zones, not all of them. Holds up to
/// `N`; with more, [`as_slice`](Self::as_slice) is `None` (use every zone).
#[derive(Clone, Copy, Debug)]
pub struct NearZones<const N: usize> {
    idx: [u32; N],
    len: usize,
    overflow: bool,
}

impl<const N: usize> Default for NearZones<N> {
    fn default() -> Self {
        Self::new()
    }
}

/// `reach` grown by a rounding slack for points of size `scale`.
#[inline]
pub(super) fn slacked<R: Real>(reach: R, scale: R) -> R {
    reach + slack::rel::<R>() * (R::ONE + scale + reach)
}

/// `true` when the sphere `s`, inflated by `margin`, may meet the ball
/// `(center, reach)` (`reach` already slacked).
#[inline]
pub(super) fn meets<R: Real>(s: &Sphere<R>, center: Vec3<R>, reach: R, margin: R) -> bool {
    let r = reach + s.radius + margin;
    let r = r + slack::rel::<R>() * (r + s.center.x.abs() + s.center.y.abs() + s.center.z.abs());
    (s.center - center).norm_squared() <= r * r
}

/// The keep-out zones in order along one axis (by centre), so that
/// gathering the zones near a point reads only the slab of them that can
/// reach it instead of every zone. The indices live in caller storage (one
/// `u16` per zone); the zones themselves stay where and as they are.
#[derive(Clone, Copy, Debug)]
pub struct ZoneOrder<'a, R> {
    /// Zone indices by `(centre[axis], index)`; empty: none in order.
    order: &'a [u16],
    axis: usize,
    /// The largest zone radius.
    r_max: R,
    /// The largest `|c.x| + |c.y| + |c.z|` of a centre.
    c_max: R,
}

impl<'a, R: Real> ZoneOrder<'a, R> {
    /// Below this many zones a pass over all of them is as cheap
    /// (docs/performance-journal.md, item 9).
    pub const MIN_ZONES: usize = 64;

    /// No zones in order (gathering reads every zone).
    pub const NONE: Self = Self {
        order: &[],
        axis: 0,
        r_max: R::ZERO,
        c_max: R::ZERO,
    };

    /// Puts the indices of `zones` (valid spheres: finite centres) in
    /// `storage`, in order along the axis their centres spread most on,
    /// ties by index (so the order is unique). `None`, with `storage`
    /// untouched, for fewer than [`MIN_ZONES`](Self::MIN_ZONES) zones, more
    /// than 65,536, or a `storage` shorter than `zones`.
    pub fn new(zones: &[Sphere<R>], storage: &'a mut [u16]) -> Option<Self> {
        let n = zones.len();
        if n < Self::MIN_ZONES || n > usize::from(u16::MAX) + 1 {
            return None;
        }
        let ids = storage.get_mut(..n)?;
        let inf = R::INFINITY;
        let (mut lo, mut hi) = (Vec3::new(inf, inf, inf), Vec3::new(-inf, -inf, -inf));
        let (mut r_max, mut c_max) = (R::ZERO, R::ZERO);
        for s in zones {
            let c = s.center;
            lo = Vec3::new(lo.x.min(c.x), lo.y.min(c.y), lo.z.min(c.z));
            hi = Vec3::new(hi.x.max(c.x), hi.y.max(c.y), hi.z.max(c.z));
            r_max = r_max.max(s.radius);
            c_max = c_max.max(c.x.abs() + c.y.abs() + c.z.abs());
        }
        let spread = hi - lo;
        let axis = if spread.x >= spread.y && spread.x >= spread.z {
            0
        } else if spread.y >= spread.z {
            1
        } else {
            2
        };
        for (i, slot) in ids.iter_mut().enumerate() {
            *slot = i as u16;
        }
        let key = |i: u16| {
            zones
                .get(i as usize)
                .map_or(R::ZERO, |s| s.center.axis(axis))
        };
        // (key, index) order: keys are finite, so this is total
        let before = |a: u16, b: u16| key(a) < key(b) || (key(a) == key(b) && a < b);
        heap_sort(ids, before);
        Some(Self {
            order: ids,
            axis,
            r_max,
            c_max,
        })
    }

    /// `true` when the zones are in order (gathering reads a slab).
    pub fn is_ordered(&self) -> bool {
        !self.order.is_empty()
    }
}

/// Sorts `v` by `before` (a strict total order) with no recursion and no
/// extra memory.
fn heap_sort(v: &mut [u16], before: impl Fn(u16, u16) -> bool) {
    let sift = |v: &mut [u16], mut i: usize, n: usize| {
        // one level down per round
        while 2 * i + 1 < n {
            let mut c = 2 * i + 1;
            if c + 1 < n
                && let (Some(&l), Some(&r)) = (v.get(c), v.get(c + 1))
                && before(l, r)
            {
                c += 1;
            }
            match (v.get(i), v.get(c)) {
                (Some(&p), Some(&ch)) if before(p, ch) => v.swap(i, c),
                _ => break,
            }
            i = c;
        }
    };
    let n = v.len();
    for i in (0..n / 2).rev() {
        sift(v, i, n);
    }
    for end in (1..n).rev() {
        v.swap(0, end);
        sift(v, 0, end);
    }
}

impl<const N: usize> NearZones<N> {
    /// No zones.
    pub const fn new() -> Self {
        Self {
            idx: [0; N],
            len: 0,
            overflow: false,
        }
    }

    /// Keeps the zones of `zones` whose sphere inflated by `margin` comes
    /// within `reach` of `center` (a superset: rounding slack is added).
    pub fn gather<R: Real>(&mut self, zones: &[Sphere<R>], center: Vec3<R>, reach: R, margin: R) {
        self.len = 0;
        self.overflow = false;
        let reach = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
        for (i, s) in zones.iter().enumerate() {
            if meets(s, center, reach, margin) && !self.push(i as u32) {
                return;
            }
        }
    }

    /// [`gather`](Self::gather) through `order` (made from these `zones`):
    /// the same zones (in the order's order), reading only those whose
    /// centre is within the largest reach any zone could need along the
    /// order's axis. With no order, the plain pass.
    pub fn gather_ordered<R: Real>(
        &mut self,
        zones: &[Sphere<R>],
        order: &ZoneOrder<'_, R>,
        center: Vec3<R>,
        reach: R,
        margin: R,
    ) {
        let ids = order.order;
        if ids.is_empty() {
            return self.gather(zones, center, reach, margin);
        }
        // `meets` keeps a zone only if `|c - center|` is at most its
        // slacked `reach + radius + margin`; `w` bounds that for every zone,
        // with room for the rounding of `w` itself and of `c_a - p`
        let sixty_four_eps = slack::rel::<R>();
        let p = center.axis(order.axis);
        let reach_s = slacked(reach, center.x.abs() + center.y.abs() + center.z.abs());
        let w = reach_s + order.r_max + margin;
        let w = (w + sixty_four_eps * (w + order.c_max)) * (R::ONE + sixty_four_eps)
            + sixty_four_eps * p.abs();
        // `meets` compares squares: when a zone's `r * r` overflows it keeps
        // the zone however far (inf <= inf), which no slab reproduces; `w`
        // bounds every zone's `r`, so a finite `w * w` rules that out
        if !(w.is_finite() && p.is_finite() && (w * w).is_finite()) {
            return self.gather(zones, center, reach, margin);
        }
        self.len = 0;
        self.overflow = false;
        let key = |i: u16| {
            zones
                .get(i as usize)
                .map_or(R::ZERO, |s| s.center.axis(order.axis))
        };
        let (lo, hi) = (p - w, p + w);
        let start = ids.partition_point(|&i| key(i) < lo);
        for &i in ids.get(start..).unwrap_or(&[]) {
            let Some(s) = zones.get(i as usize) else {
                continue;
            };
            if s.center.axis(order.axis) > hi {
                break;
            }
            if meets(s, center, reach_s, margin) && !self.push(u32::from(i)) {
                return;
            }
        }
    }

    /// Keeps zone `i`; `false` (and the overflow flag) when the list is full.
    #[inline]
    fn push(&mut self, i: u32) -> bool {
        match self.idx.get_mut(self.len) {
            Some(slot) => {
                *slot = i;
                self.len += 1;
                true
            }
            None => {
                self.overflow = true;
                false
            }
        }
    }

    /// The gathered indices, or `None` after an overflow (then every zone
    /// counts).
    pub fn as_slice(&self) -> Option<&[u32]> {
        if self.overflow {
            None
        } else {
            self.idx.get(..self.len)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Random zones in a box (planar when `flat`), some of them far out.
    fn random_zones<R: Real>(n: usize, seed: u64, flat: bool) -> Vec<Sphere<R>> {
        let mut rng = crate::rng::Rng::new(seed);
        let (lo, hi) = (R::from_f64(-50.0), R::from_f64(50.0));
        let z_hi = if flat { lo } else { hi };
        (0..n)
            .map(|i| {
                let mut c = rng.point_in_box(Vec3::new(lo, lo, lo), Vec3::new(hi, hi, z_hi));
                if i % 23 == 7 {
                    c.y += R::from_f64(1e4); // far along another axis
                }
                Sphere {
                    center: c,
                    radius: rng.uniform(R::from_f64(0.01), R::from_f64(12.0)),
                }
            })
            .collect()
    }

    /// Sorted indices of what `z` gathered, or `None` after an overflow.
    fn gathered<const N: usize>(z: &NearZones<N>) -> Option<Vec<u32>> {
        let mut v = z.as_slice()?.to_vec();
        v.sort_unstable();
        Some(v)
    }

    fn ordered_gather_matches_full_gather<R: Real>() {
        let mut rng = crate::rng::Rng::new(5);
        for (case, &n) in [64usize, 65, 200, 300, 512].iter().enumerate() {
            let zones = random_zones::<R>(n, case as u64 + 1, case % 2 == 1);
            let mut store = vec![0u16; n];
            let Some(order) = ZoneOrder::new(&zones, &mut store) else {
                panic!("{n} zones not ordered");
            };
            assert!(order.is_ordered());
            for q in 0..400 {
                let l = R::from_f64(-70.0);
                let h = R::from_f64(70.0);
                let mut c = rng.point_in_box(Vec3::new(l, l, l), Vec3::new(h, h, h));
                let reach =
                    rng.uniform(R::ZERO, R::from_f64(if q % 7 == 0 { 200.0 } else { 20.0 }));
                let margin = rng.uniform(R::ZERO, R::ONE);
                if q % 5 == 0 {
                    // a zone just within reach along the order's axis (the
                    // largest one at every other such query): the slab's edge
                    let big = zones
                        .iter()
                        .fold(zones[0], |a, &b| if b.radius > a.radius { b } else { a });
                    let s = if q % 10 == 0 { big } else { zones[q % n] };
                    let d = (s.radius + reach + margin) * R::from_f64(1.0 - 1e-5);
                    c = s.center;
                    match order.axis {
                        0 => c.x -= d,
                        1 => c.y -= d,
                        _ => c.z -= d,
                    }
                }
                let (mut all, mut slab) = (NearZones::<64>::new(), NearZones::<64>::new());
                all.gather(&zones, c, reach, margin);
                slab.gather_ordered(&zones, &order, c, reach, margin);
                assert_eq!(gathered(&all), gathered(&slab), "{n} zones, query {q}");
            }
        }
    }

    #[test]
    fn ordered_gather_matches_full_gather_f64() {
        ordered_gather_matches_full_gather::<f64>();
    }

    #[test]
    fn ordered_gather_matches_full_gather_f32() {
        ordered_gather_matches_full_gather::<f32>();
    }

    /// Centres so far out that a zone's slacked reach squared overflows:
    /// the plain pass keeps such zones (`inf <= inf`), so the ordered one
    /// must too (the planner fuzz target found the two disagreeing).
    fn ordered_gather_matches_full_gather_when_squares_overflow<R: Real>() {
        let far = R::MAX / R::from_f64(1e10);
        let mut zones = random_zones::<R>(64, 4, false);
        zones[10].center.x = far;
        zones[20].center.y = -far;
        let mut store = vec![0u16; zones.len()];
        let Some(order) = ZoneOrder::new(&zones, &mut store) else {
            panic!("64 zones not ordered");
        };
        for reach in [R::ZERO, R::ONE, R::from_f64(1e3), far] {
            let c = Vec3::new(R::ZERO, R::ZERO, R::ZERO);
            let (mut all, mut slab) = (NearZones::<128>::new(), NearZones::<128>::new());
            all.gather(&zones, c, reach, R::ZERO);
            slab.gather_ordered(&zones, &order, c, reach, R::ZERO);
            assert_eq!(
                gathered(&all),
                gathered(&slab),
                "reach {:e}",
                reach.to_f64()
            );
        }
    }

    #[test]
    fn ordered_gather_matches_full_gather_when_squares_overflow_f64() {
        ordered_gather_matches_full_gather_when_squares_overflow::<f64>();
    }

    #[test]
    fn ordered_gather_matches_full_gather_when_squares_overflow_f32() {
        ordered_gather_matches_full_gather_when_squares_overflow::<f32>();
    }

    #[test]
    fn zone_order_sorts_by_the_widest_axis_and_index() {
        let mut zones = random_zones::<f64>(300, 9, false);
        for s in zones.iter_mut() {
            s.center.x *= 0.1; // y or z spreads most now
            s.center.y = (s.center.y * 0.1).round(); // ties on y, broken by index
        }
        zones[3].center.y = 1e4; // y spreads most
        let mut store = [0u16; 301];
        let Some(o) = ZoneOrder::new(&zones, &mut store) else {
            panic!("not ordered");
        };
        assert_eq!(o.axis, 1);
        let ids = o.order;
        assert_eq!(ids.len(), 300);
        let mut seen = ids.to_vec();
        seen.sort_unstable();
        assert!(seen.iter().copied().eq(0..300u16), "a permutation");
        for w in ids.windows(2) {
            let (a, b) = (zones[w[0] as usize].center.y, zones[w[1] as usize].center.y);
            assert!(a < b || (a == b && w[0] < w[1]), "{w:?}");
        }
    }

    #[test]
    fn too_few_zones_or_short_storage_order_nothing() {
        let few = random_zones::<f64>(ZoneOrder::<f64>::MIN_ZONES - 1, 2, false);
        let mut store = [7u16; 600];
        assert!(ZoneOrder::new(&few, &mut store).is_none());
        let many = random_zones::<f64>(300, 3, false);
        assert!(ZoneOrder::new(&many, &mut store[..299]).is_none());
        assert!(store.iter().all(|&v| v == 7), "storage untouched");
        // no order: the full pass
        let (mut all, mut none) = (NearZones::<64>::new(), NearZones::<64>::new());
        let c = Vec3::new(1.0, 2.0, 3.0);
        all.gather(&many, c, 15.0, 0.25);
        none.gather_ordered(&many, &ZoneOrder::NONE, c, 15.0, 0.25);
        assert_eq!(gathered(&all), gathered(&none));
        assert!(gathered(&all).is_some_and(|v| !v.is_empty()));
    }
}
