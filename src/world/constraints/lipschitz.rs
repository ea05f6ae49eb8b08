//! A bounded, non-recursive bisection that proves a function positive on
//! `[0, 1]` from a Lipschitz bound: the check of the constraints that depend
//! on the translation (the corridor and keep-in cones on a point).

use crate::math::real::Real;
use crate::math::slack;

/// Most evaluations of the function per check (then the check fails).
pub const MAX_EVALS: u32 = 512;

/// Deepest bisection (pieces of `2^-32` of the edge); deeper fails.
const DEPTH: usize = 32;

/// `true` when `g > 0` on all of `[0, 1]` is proven from `g(0) = g0`,
/// `g(1) = g1`, evaluations of `g` and `|g(s) - g(t)| <= k |s - t|`, where
/// `g` is a lower bound of the distance to the violating set in a measure
/// in which the edge moves at most `k` per unit of `s` (so `k` need only
/// bound the path length, not `g`'s slope).
///
/// A piece `[a, b]` is proven when `g(a) + g(b) > k (b - a)`: a violating
/// point `x` between them would be at most `|x - a|` from `a` and `|x - b|`
/// from `b` in that measure, and those add up to at most `k (b - a)`.
/// Otherwise the piece is halved (depth first, the pending right ends on a
/// fixed stack of [`DEPTH`]); any evaluation `<= 0`, more than [`MAX_EVALS`]
/// evaluations or a piece narrower than `2^-DEPTH` fails. No recursion, no
/// allocation, at most `MAX_EVALS` calls of `g`.
pub fn positive_on_unit<R: Real>(k: R, g0: R, g1: R, mut g: impl FnMut(R) -> R) -> bool {
    if !(g0 > R::ZERO && g1 > R::ZERO && k.is_finite() && k >= R::ZERO) {
        return false;
    }
    // the length bound rounds too: pad it so a sum that proves the rounded
    // inequality also proves the exact one
    let k = k * (R::ONE + slack::rel::<R>());
    let mut stack = [(R::ZERO, R::ZERO); DEPTH];
    let mut len = 0usize;
    let (mut a, mut ga, mut b, mut gb) = (R::ZERO, g0, R::ONE, g1);
    let mut evals = 0u32;
    loop {
        if ga + gb > k * (b - a) {
            // [a, b] is proven: the next piece starts at b
            if len == 0 {
                return true;
            }
            len -= 1;
            let Some(&(s, gs)) = stack.get(len) else {
                return false;
            };
            (a, ga, b, gb) = (b, gb, s, gs);
            continue;
        }
        if evals >= MAX_EVALS || len >= DEPTH {
            return false;
        }
        let mid = (a + b) * R::HALF;
        if !(mid > a && mid < b) {
            return false;
        }
        let gm = g(mid);
        evals += 1;
        if !(gm > R::ZERO) {
            return false;
        }
        let Some(slot) = stack.get_mut(len) else {
            return false;
        };
        *slot = (b, gb);
        len += 1;
        (b, gb) = (mid, gm);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On functions whose slope is at most k, the check agrees with fine
    /// sampling: never true when a sample is <= 0, and true for functions
    /// comfortably positive.
    #[test]
    fn agrees_with_fine_sampling() {
        let mut rng = crate::rng::Rng::new(3);
        let mut proven = 0;
        for _ in 0..3000 {
            let (c, amp, w, ph) = (
                rng.uniform(-0.2f64, 1.0),
                rng.uniform(0.0, 1.0),
                rng.uniform(0.0, 20.0),
                rng.uniform(0.0, 6.3),
            );
            let f = |s: f64| c + amp * (w * s + ph).sin();
            let k = amp * w + 1e-9;
            let ok = positive_on_unit(k, f(0.0), f(1.0), f);
            let min = (0..=20000)
                .map(|i| f(f64::from(i) / 20000.0))
                .fold(f64::INFINITY, f64::min);
            if ok {
                proven += 1;
                assert!(min > -1e-9, "accepted a function reaching {min}");
            }
            if min > 0.05 && k < 100.0 {
                assert!(ok, "refused a function with min {min}, k {k}");
            }
        }
        assert!(proven > 500, "{proven}");
    }

    #[test]
    fn non_positive_ends_and_bad_bounds_fail() {
        assert!(!positive_on_unit(1.0f64, 0.0, 1.0, |_| 1.0));
        assert!(!positive_on_unit(1.0f64, 1.0, -1.0, |_| 1.0));
        assert!(!positive_on_unit(f64::NAN, 1.0, 1.0, |_| 1.0));
        // a dip between the ends that the bound cannot rule out is found
        assert!(!positive_on_unit(4.0f64, 1.0, 1.0, |s| 1.0 - 4.0 * (0.5 - (s - 0.5).abs())));
        // and a function that is positive but needs more than MAX_EVALS fails
        assert!(!positive_on_unit(1e6f64, 1e-3, 1e-3, |_| 1e-3));
    }
}
