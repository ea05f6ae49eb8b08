//! The rest-to-rest speed profile of one edge: `s` runs from 0 to 1 with
//! `ds/dt` rising at a constant rate `A` to a peak `V`, holding, and falling
//! at `A` to 0 (a trapezoid, or a triangle when the edge is too short to
//! reach `V`); [`Profile::plan`] picks the fastest such profile whose motion
//! stays within the four limits, the helix's centripetal acceleration
//! included.

use super::limits::RateLimits;
use crate::math::real::Real;
use crate::math::slack;

/// The three phases of a profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(u8)]
pub enum Phase {
    /// `d^2s/dt^2 = +A` on `[0, ramp]`.
    Accelerate = 0,
    /// `ds/dt = V` on `[ramp, ramp + cruise]`.
    Cruise = 1,
    /// `d^2s/dt^2 = -A` on `[ramp + cruise, duration]`.
    Decelerate = 2,
}

/// A trapezoid (or triangle) profile in `s`.
///
/// # Storage
/// `#[repr(C)]`: `peak_rate`, `accel`, `ramp`, `cruise`, `duration`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Profile<R> {
    /// Peak `ds/dt`, `V` (1/s).
    pub peak_rate: R,
    /// `|d^2s/dt^2|` on the ramps, `A` (1/s^2).
    pub accel: R,
    /// Duration of each ramp, `V / A` (s).
    pub ramp: R,
    /// Duration of the cruise at `V`, `1/V - V/A` (s; 0 for a triangle).
    pub cruise: R,
    /// `2 ramp + cruise` (s).
    pub duration: R,
}

/// Golden-section iterations: the bracket shrinks to `0.618^64 = 4e-14` of
/// its width, below `f64` resolution.
const GOLDEN_STEPS: u32 = 64;

impl<R: Real> Profile<R> {
    /// The profile of an edge that does not move (zero length and angle):
    /// zero duration.
    pub const REST: Self = Self {
        peak_rate: R::ZERO,
        accel: R::ZERO,
        ramp: R::ZERO,
        cruise: R::ZERO,
        duration: R::ZERO,
    };

    /// The fastest trapezoid profile for an edge of arc length `length`
    /// (m), angle `angle` (rad) and curvature term `curvature`
    /// (`|d^2p/ds^2|`, m) under `limits` (validated by the caller); `None`
    /// when the result is not a finite positive profile in the format.
    ///
    /// With `ds/dt <= V` and `|d^2s/dt^2| <= A`, the motion has speed
    /// `L ds/dt <= L V`, angular rate `theta ds/dt <= theta V`, angular
    /// acceleration `theta |d^2s/dt^2| <= theta A` (the axis is fixed), and
    /// linear acceleration `|p'' (ds/dt)^2 + p' d^2s/dt^2|`, which is
    /// `sqrt(kappa^2 (ds/dt)^4 + L^2 (d^2s/dt^2)^2)` because `p'' ⟂ p'` on a
    /// helix (and `p'' = 0` on a line): at most
    /// `sqrt(kappa^2 V^4 + L^2 A^2)` on the ramps and `kappa V^2` at
    /// cruise. So the limits hold everywhere when `L V <= v_max`,
    /// `theta V <= w_max`, `theta A <= alpha_max` and
    /// `kappa^2 V^4 + L^2 A^2 <= a_max^2`. The duration `1/V + V/A`
    /// (`2/sqrt(A)` for a triangle, `V^2 >= A`) falls as `V` and `A` grow;
    /// for a line (`kappa = 0`) the best pair is closed-form; for a helix
    /// the largest `A` at a given `V` is
    /// `A(V) = min(alpha_max/theta, (a_max/L) sqrt(1 - (kappa V^2/a_max)^2))`,
    /// concave in `V`, so the duration is quasi-convex in `V` and a
    /// golden-section search over `(0, min(vcap, sqrt(a_max/kappa))]` finds
    /// its minimum. The chosen `V` and `A` are then lowered by
    /// [`slack::rel`] (64 eps), which covers the rounding of these
    /// expressions and of the samples computed from them: the computed
    /// motion stays within the limits, not only the exact one.
    ///
    /// Work: at most 64 evaluations of a few operations and one square
    /// root; no loop depends on the input.
    pub fn plan(length: R, angle: R, curvature: R, limits: &RateLimits<R>) -> Option<Self> {
        let (l, th, k) = (length, angle, curvature);
        if !(l >= R::ZERO && th >= R::ZERO && k >= R::ZERO) {
            return None;
        }
        if l == R::ZERO && th == R::ZERO {
            return Some(Self::REST);
        }
        let lim = limits;
        let mut vcap = R::INFINITY;
        let mut acap = R::INFINITY;
        if l > R::ZERO {
            vcap = lim.v_max / l;
            acap = lim.a_max / l;
        }
        if th > R::ZERO {
            vcap = vcap.min(lim.w_max / th);
            acap = acap.min(lim.alpha_max / th);
        }
        let (v, a) = if k > R::ZERO && l > R::ZERO {
            let a_of = |v: R| {
                let y = k * v * v / lim.a_max;
                let root = (R::ONE - y * y).max(R::ZERO).sqrt();
                acap.min(lim.a_max / l * root)
            };
            let t_of = |v: R| {
                let a = a_of(v);
                if !(a > R::ZERO) || !(v > R::ZERO) {
                    R::INFINITY
                } else if v * v <= a {
                    R::ONE / v + v / a
                } else {
                    R::TWO / a.sqrt()
                }
            };
            let hi = vcap.min((lim.a_max / k).sqrt());
            let v = golden_min(t_of, R::ZERO, hi);
            (v, a_of(v))
        } else {
            (vcap, acap)
        };
        let m = R::ONE - slack::rel::<R>();
        let accel = a * m;
        let peak = (v * m).min(accel.sqrt());
        Self::from_rates(peak, accel)
    }

    /// The profile with peak rate `peak` and ramp rate `accel` (a triangle
    /// when `peak^2 >= accel`); `None` unless both are positive and the
    /// durations finite.
    pub fn from_rates(peak: R, accel: R) -> Option<Self> {
        if !(peak > R::ZERO && accel > R::ZERO && peak.is_finite() && accel.is_finite()) {
            return None;
        }
        let peak = peak.min(accel.sqrt());
        let ramp = peak / accel;
        let cruise = (R::ONE / peak - ramp).max(R::ZERO);
        let duration = ramp * R::TWO + cruise;
        let p = Self {
            peak_rate: peak,
            accel,
            ramp,
            cruise,
            duration,
        };
        if ramp > R::ZERO && duration.is_finite() && ramp.is_finite() {
            Some(p)
        } else {
            None
        }
    }

    /// The phase that time `tau` (s from the edge's start) falls in, the
    /// earlier one at a boundary (left limits), [`Phase::Accelerate`] at
    /// `tau <= 0`.
    #[inline]
    pub fn phase(&self, tau: R) -> Phase {
        if tau <= self.ramp {
            Phase::Accelerate
        } else if tau <= self.ramp + self.cruise {
            Phase::Cruise
        } else {
            Phase::Decelerate
        }
    }

    /// `(s, ds/dt, d^2s/dt^2)` at `tau` (clamped into `[0, duration]`) in
    /// the phase [`phase`](Self::phase) gives.
    #[inline]
    pub fn state(&self, tau: R) -> (R, R, R) {
        let tau = tau.clamp_to(R::ZERO, self.duration);
        self.state_in(self.phase(tau), tau)
    }

    /// `(s, ds/dt, d^2s/dt^2)` at `tau` evaluated with `phase`'s formula
    /// (for one-sided values at a boundary); `s` is clamped into `[0, 1]`.
    #[inline]
    pub fn state_in(&self, phase: Phase, tau: R) -> (R, R, R) {
        let (v, a) = (self.peak_rate, self.accel);
        let (s, sd, sdd) = match phase {
            Phase::Accelerate => {
                let t = tau.max(R::ZERO);
                (a * t * t * R::HALF, a * t, a)
            }
            Phase::Cruise => {
                let s0 = a * self.ramp * self.ramp * R::HALF;
                (s0 + v * (tau - self.ramp), v, R::ZERO)
            }
            Phase::Decelerate => {
                let r = (self.duration - tau).max(R::ZERO);
                (R::ONE - a * r * r * R::HALF, a * r, -a)
            }
        };
        (s.clamp_to(R::ZERO, R::ONE), sd, sdd)
    }

    /// Start and end time (from the edge's start) of `phase`.
    #[inline]
    pub fn phase_span(&self, phase: Phase) -> (R, R) {
        match phase {
            Phase::Accelerate => (R::ZERO, self.ramp),
            Phase::Cruise => (self.ramp, self.ramp + self.cruise),
            Phase::Decelerate => (self.ramp + self.cruise, self.duration),
        }
    }
}

/// The minimiser of the quasi-convex `f` on `[lo, hi]` by golden-section
/// search (a fixed number of steps; ties keep the left part, so a flat
/// stretch on the right, where `f` is constant, is never preferred to a
/// lower point on the left).
fn golden_min<R: Real, F: Fn(R) -> R>(f: F, lo: R, hi: R) -> R {
    let g = R::from_f64(0.618_033_988_749_894_8);
    let (mut lo, mut hi) = (lo, hi);
    let mut x1 = hi - (hi - lo) * g;
    let mut x2 = lo + (hi - lo) * g;
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..GOLDEN_STEPS {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - (hi - lo) * g;
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + (hi - lo) * g;
            f2 = f(x2);
        }
    }
    if f1 <= f2 { x1 } else { x2 }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits() -> RateLimits<f64> {
        RateLimits {
            v_max: 0.1,
            w_max: 0.02,
            a_max: 0.01,
            alpha_max: 0.002,
        }
    }

    #[test]
    fn the_states_are_continuous_at_the_phase_boundaries() {
        for (l, th, k) in [
            (8.0, 0.0, 0.0),
            (0.05, 0.0, 0.0),
            (8.0, 1.0, 5.0),
            (0.0, 2.0, 0.0),
        ] {
            let p = Profile::plan(l, th, k, &limits()).unwrap_or(Profile::REST);
            assert!(p.duration > 0.0);
            let (a, b) = (p.ramp, p.ramp + p.cruise);
            for (t, ph0, ph1) in [
                (a, Phase::Accelerate, Phase::Cruise),
                (b, Phase::Cruise, Phase::Decelerate),
            ] {
                let (s0, v0, _) = p.state_in(ph0, t);
                let (s1, v1, _) = p.state_in(ph1, t);
                assert!(
                    (s0 - s1).abs() < 1e-12 && (v0 - v1).abs() < 1e-12,
                    "{l} {th} {k}"
                );
            }
            assert_eq!(p.state(0.0).0, 0.0);
            assert_eq!(p.state(p.duration).0, 1.0);
            assert_eq!(p.state(p.duration).1, 0.0);
        }
    }

    #[test]
    fn degenerate_edges() {
        assert_eq!(Profile::plan(0.0, 0.0, 0.0, &limits()), Some(Profile::REST));
        assert_eq!(Profile::plan(f64::NAN, 0.0, 0.0, &limits()), None);
        // a length so small that the rates overflow
        assert_eq!(Profile::plan(1e-320, 0.0, 0.0, &limits()), None);
    }
}
