//! The control effort of a timed path in relative orbital motion: the
//! integral of `|u|` (delta-v) and the peak `|u|` per edge and in total,
//! where `u` is the control acceleration of [`Orbit::control`] along the
//! timed motion, the accelerations that start and stop each edge included.

use super::orbit::Orbit;
use super::profile::Phase;
use super::timed::Trajectory;
use crate::error::TrajectoryError;
use crate::math::real::Real;

/// The effort of one edge.
///
/// # Storage
/// `#[repr(C)]`: `delta_v`, `peak_control`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct EdgeEffort<R> {
    /// `integral |u| dt` over the edge (m/s).
    pub delta_v: R,
    /// The largest `|u|` met (m/s^2).
    pub peak_control: R,
}

/// The effort of a whole path.
///
/// # Storage
/// `#[repr(C)]`: `delta_v`, `peak_control`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Effort<R> {
    /// The sum of the edges' delta-v (m/s).
    pub delta_v: R,
    /// The largest edge peak (m/s^2).
    pub peak_control: R,
}

/// Gauss-Legendre panels per phase of an edge.
const PANELS: u32 = 16;

/// The three-point Gauss-Legendre rule on `[-1, 1]`: nodes and weights.
const GAUSS: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

impl<R: Real> Trajectory<'_, R> {
    /// Writes each edge's effort under `orbit` into `out` (its first
    /// `edges().len()` slots) and returns the totals.
    ///
    /// Each phase of an edge (ramp up, cruise, ramp down) is one smooth
    /// piece of `u(t)`, integrated by 16 panels of three-point
    /// Gauss-Legendre (exact for polynomials of degree 5; where `|u|` has a
    /// kink, `u` passing through 0, the error of that panel is second order
    /// in its width). The peak is the largest `|u|` over the quadrature
    /// nodes and both one-sided ends of every phase, where `|u|` jumps, so
    /// it can only under-read a maximum between nodes; docs/trajectory.md
    /// measures both against fine sampling. An edge of zero duration costs
    /// nothing.
    ///
    /// Errors (nothing written): `out` too short (`BufferTooSmall`), an
    /// orbit too fast for the path's scale (`MeanMotionInvalid`).
    ///
    /// Work: at most `3 * 16 * 3 + 6 = 150` edge evaluations per edge.
    pub fn effort(
        &self,
        orbit: &Orbit<R>,
        out: &mut [EdgeEffort<R>],
    ) -> Result<Effort<R>, TrajectoryError> {
        self.check_orbit(Some(orbit))?;
        let n = self.edges.len();
        if out.len() < n {
            return Err(TrajectoryError::BufferTooSmall { needed: n });
        }
        let mut total = Effort::<R>::default();
        for (i, (e, slot)) in self.edges.iter().zip(out.iter_mut()).enumerate() {
            let Some(m) = self.motion(i) else { break };
            let mut edge = EdgeEffort::<R>::default();
            if e.duration > R::ZERO {
                let p = e.profile();
                for phase in [Phase::Accelerate, Phase::Cruise, Phase::Decelerate] {
                    let (t0, t1) = p.phase_span(phase);
                    if !(t1 > t0) {
                        continue;
                    }
                    let u = |tau: R| {
                        Self::state_of(&m, e, phase, tau, e.start + tau, Some(orbit))
                            .control
                            .norm()
                    };
                    edge.peak_control = edge.peak_control.max(u(t0)).max(u(t1));
                    let h = (t1 - t0) / R::from_u32(PANELS);
                    for k in 0..PANELS {
                        let mid = t0 + h * (R::from_u32(k) + R::HALF);
                        for (x, w) in GAUSS {
                            let v = u(mid + h * R::HALF * R::from_f64(x));
                            edge.delta_v += v * h * R::HALF * R::from_f64(w);
                            edge.peak_control = edge.peak_control.max(v);
                        }
                    }
                }
            }
            *slot = edge;
            total.delta_v += edge.delta_v;
            total.peak_control = total.peak_control.max(edge.peak_control);
        }
        Ok(total)
    }
}
