//! Binary max-heaps over slices, with no recursion and no extra memory:
//! the capped neighbour list keeps one, and the zone order sorts with one.

/// Restores the max-heap below `i` in `v`, where `before(a, b)` says that `a`
/// goes before `b` (a strict order; the heap's top is the last in it).
pub(crate) fn sift_down<T>(v: &mut [T], mut i: usize, before: impl Fn(&T, &T) -> bool) {
    let n = v.len();
    // one level down per round: at most log2(n) rounds
    while 2 * i + 1 < n {
        let mut c = 2 * i + 1;
        if let (Some(l), Some(r)) = (v.get(c), v.get(c + 1))
            && before(l, r)
        {
            c += 1;
        }
        match (v.get(i), v.get(c)) {
            (Some(p), Some(ch)) if before(p, ch) => swap_pair(v, i, c),
            _ => break,
        }
        i = c;
    }
}

/// Swaps `v[i]` and `v[j]` for `i < j` (nothing when out of range: no panic
/// path, and no bounds check left in the loop above).
#[inline(always)]
fn swap_pair<T>(v: &mut [T], i: usize, j: usize) {
    if let Some((a, b)) = v.split_at_mut_checked(j)
        && let (Some(x), Some(y)) = (a.get_mut(i), b.first_mut())
    {
        core::mem::swap(x, y);
    }
}

/// Makes `v` a max-heap by `before` (bottom-up, `O(n)`).
pub(crate) fn build<T>(v: &mut [T], before: impl Fn(&T, &T) -> bool) {
    for i in (0..v.len() / 2).rev() {
        sift_down(v, i, &before);
    }
}

/// Sorts `v` by `before`, first to last (heap sort: `O(n log n)`).
pub(crate) fn sort<T>(v: &mut [T], before: impl Fn(&T, &T) -> bool) {
    build(v, &before);
    for end in (1..v.len()).rev() {
        swap_pair(v, 0, end);
        if let Some(rest) = v.get_mut(..end) {
            sift_down(rest, 0, &before);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn sorts_and_keeps_a_heap() {
        let mut rng = Rng::new(3);
        for n in [0usize, 1, 2, 3, 7, 64, 301] {
            let v: Vec<u32> = (0..n).map(|_| rng.uniform(0.0f64, 50.0) as u32).collect();
            let mut s = v.clone();
            sort(&mut s, |a, b| a < b);
            let mut want = v.clone();
            want.sort_unstable();
            assert_eq!(s, want, "{n} items");
            let mut h = v.clone();
            build(&mut h, |a, b| a < b);
            assert!((1..n).all(|i| h[(i - 1) / 2] >= h[i]), "not a heap: {h:?}");
            if let Some(m) = v.iter().max() {
                // replace the top with a small value: the heap is restored
                h[0] = 0;
                sift_down(&mut h, 0, |a, b| a < b);
                assert!((1..n).all(|i| h[(i - 1) / 2] >= h[i]), "not a heap: {h:?}");
                assert!(h[0] <= *m);
            }
        }
    }
}
