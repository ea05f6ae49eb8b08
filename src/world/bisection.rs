//! The bisection order of an edge's interior sample indices: `1..n` as the
//! odd multiples of each power-of-two stride, coarsest first (`n/2`, then
//! `n/4, 3n/4`, ...). A collision is most likely found far from both ends,
//! which the planner already knows to be free, so an edge that fails usually
//! fails on its first few samples. Computed arithmetically: no queue, no
//! recursion, and each index exactly once.

/// The indices `1..n` in bisection order (nothing for `n <= 1`).
#[derive(Clone, Copy, Debug)]
pub struct Bisection {
    n: u32,
    stride: u32,
    next: u32,
}

impl Bisection {
    /// The interior indices of `n` pieces.
    #[inline]
    pub fn new(n: u32) -> Self {
        // the largest power of two below `n` (or 2^30 for n > 2^31)
        let stride = n.checked_next_power_of_two().unwrap_or(1 << 31) / 2;
        Self {
            n,
            stride,
            next: stride,
        }
    }
}

impl Iterator for Bisection {
    type Item = u32;

    #[inline]
    fn next(&mut self) -> Option<u32> {
        // each call either yields or halves the stride: at most 32 halvings
        while self.stride >= 1 {
            let i = self.next;
            if i < self.n {
                self.next = match i.checked_add(self.stride * 2) {
                    Some(j) => j,
                    None => self.n,
                };
                return Some(i);
            }
            self.stride /= 2;
            self.next = self.stride;
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::Bisection;

    #[test]
    fn visits_every_interior_index_once() {
        for n in 0u32..300 {
            let mut seen = vec![0u32; n.max(1) as usize];
            for i in Bisection::new(n) {
                assert!(i >= 1 && i < n, "n={n} i={i}");
                seen[i as usize] += 1;
            }
            for (i, &c) in seen.iter().enumerate().skip(1) {
                assert_eq!(c, 1, "n={n} i={i}");
            }
        }
    }

    #[test]
    fn coarsest_first() {
        let v: Vec<u32> = Bisection::new(8).collect();
        assert_eq!(v, [4, 2, 6, 1, 3, 5, 7]);
        let v: Vec<u32> = Bisection::new(5).collect();
        assert_eq!(v, [4, 2, 1, 3]);
    }

    #[test]
    fn huge_counts_do_not_overflow() {
        let mut b = Bisection::new(u32::MAX);
        assert_eq!(b.next(), Some(1 << 30));
        assert_eq!(b.next(), Some(3 << 30));
        assert_eq!(b.next(), Some(1 << 29));
    }
}
