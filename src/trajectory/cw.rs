//! The Clohessy-Wiltshire reference: the closed-form natural motion on a
//! circular orbit (the state-transition matrix), and the two-impulse
//! transfer between two states in a given time, which refuses durations
//! whose position-from-velocity block `Phi_rv` is singular to the format's
//! precision. The transfer coasts on a natural-motion arc, not on the
//! planned path (it ignores the keep-out zones): it is a reference for the
//! propellant, not a trajectory to fly.

use super::orbit::Orbit;
use super::timed::Trajectory;
use crate::error::TrajectoryError;
use crate::math::real::Real;
use crate::math::vec3::Vec3;

/// The two impulses of a transfer (m/s, Hill frame).
///
/// # Storage
/// `#[repr(C)]`: `dv1` then `dv2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct TwoImpulse<R> {
    /// The impulse at the start.
    pub dv1: Vec3<R>,
    /// The impulse at the end.
    pub dv2: Vec3<R>,
}

impl<R: Real> TwoImpulse<R> {
    /// `|dv1| + |dv2|` (m/s).
    #[inline]
    pub fn delta_v(&self) -> R {
        self.dv1.norm() + self.dv2.norm()
    }
}

/// `sin(nt)`, `1 - cos(nt)` (as `2 sin^2(nt/2)`, accurate for small `nt`),
/// `cos(nt)` and `nt`.
fn trig<R: Real>(orbit: &Orbit<R>, t: R) -> (R, R, R, R) {
    let x = orbit.mean_motion * t;
    let h = (x * R::HALF).sin();
    let omc = R::TWO * h * h;
    (x.sin(), omc, x.cos(), x)
}

/// The natural motion: the state `t` seconds after `(r0, v0)` (Hill frame,
/// m and m/s) under the Clohessy-Wiltshire equations
/// `x'' = 3 n^2 x + 2 n y'`, `y'' = -2 n x'`, `z'' = -n^2 z`, in closed
/// form (`s = sin nt`, `c = cos nt`):
/// `Phi_rr = [[4 - 3c, 0, 0], [6(s - nt), 1, 0], [0, 0, c]]`,
/// `Phi_rv = [[s, 2(1 - c), 0], [-2(1 - c), 4s - 3nt, 0], [0, 0, s]] / n`,
/// `Phi_vr = n [[3s, 0, 0], [-6(1 - c), 0, 0], [0, 0, -s]]`,
/// `Phi_vv = [[c, 2s, 0], [-2s, 4c - 3, 0], [0, 0, c]]`.
///
/// `Err(MeanMotionInvalid)` for an orbit [`Orbit::new`] would refuse,
/// `Err(StateInvalid)` for a non-finite state or time, or a result that
/// overflows.
pub fn cw_propagate<R: Real>(
    orbit: &Orbit<R>,
    r0: Vec3<R>,
    v0: Vec3<R>,
    t: R,
) -> Result<(Vec3<R>, Vec3<R>), TrajectoryError> {
    Orbit::new(orbit.mean_motion)?;
    if !(r0.is_finite() && v0.is_finite() && t.is_finite()) {
        return Err(TrajectoryError::StateInvalid);
    }
    let (r, v) = propagate(orbit, r0, v0, t);
    if r.is_finite() && v.is_finite() {
        Ok((r, v))
    } else {
        Err(TrajectoryError::StateInvalid)
    }
}

/// [`cw_propagate`] without the checks.
fn propagate<R: Real>(orbit: &Orbit<R>, r0: Vec3<R>, v0: Vec3<R>, t: R) -> (Vec3<R>, Vec3<R>) {
    let n = orbit.mean_motion;
    let (s, omc, c, x) = trig(orbit, t);
    let three = R::from_f64(3.0);
    let r = Vec3::new(
        (R::ONE + three * omc) * r0.x + (s * v0.x + R::TWO * omc * v0.y) / n,
        R::from_f64(6.0) * (s - x) * r0.x
            + r0.y
            + (-R::TWO * omc * v0.x + (R::from_f64(4.0) * s - three * x) * v0.y) / n,
        c * r0.z + s * v0.z / n,
    );
    let v = Vec3::new(
        three * n * s * r0.x + c * v0.x + R::TWO * s * v0.y,
        -R::from_f64(6.0) * n * omc * r0.x - R::TWO * s * v0.x
            + (R::ONE - R::from_f64(4.0) * omc) * v0.y,
        -n * s * r0.z + c * v0.z,
    );
    (r, v)
}

/// The two-impulse transfer from `(r0, v0)` to `(rf, vf)` in `duration`
/// seconds (Hill frame): `dv1 = Phi_rv^-1 (rf - Phi_rr r0) - v0`, then the
/// natural motion, then `dv2 = vf - v(duration)`.
///
/// `Phi_rv` is singular when `sin nT = 0` (the cross-track block) or when
/// `8 - 8 cos nT - 3 nT sin nT = 0` (the in-plane block: `nT = 2 pi k`,
/// about 8.839 and 15.364 rad, ...), and at `T = 0`. A duration is refused
/// (`Err(TransferSingular { edge: 0 })`) when either block's reciprocal
/// condition — `|sin nT| / nT` across track, `|det N| / |N|_F^2` in plane
/// with `N = n Phi_rv` — is below `sqrt(eps)`: the blocks' entries carry
/// an error of about `eps` of their size (the rounding of `nT`), which the
/// inverse amplifies by the reciprocal condition, so above the threshold
/// the impulses keep at least half the format's digits, and below it they
/// are dominated by noise (and physically huge). Also refused: a
/// non-positive duration, and impulses that overflow. A non-finite state
/// is `Err(StateInvalid)`, an orbit [`Orbit::new`] would refuse
/// `Err(MeanMotionInvalid)`.
pub fn cw_transfer<R: Real>(
    orbit: &Orbit<R>,
    r0: Vec3<R>,
    v0: Vec3<R>,
    rf: Vec3<R>,
    vf: Vec3<R>,
    duration: R,
) -> Result<TwoImpulse<R>, TrajectoryError> {
    const SINGULAR: TrajectoryError = TrajectoryError::TransferSingular { edge: 0 };
    Orbit::new(orbit.mean_motion)?;
    if !(r0.is_finite() && v0.is_finite() && rf.is_finite() && vf.is_finite()) {
        return Err(TrajectoryError::StateInvalid);
    }
    if !(duration > R::ZERO && duration.is_finite()) {
        return Err(SINGULAR);
    }
    let n = orbit.mean_motion;
    let (s, omc, _, x) = trig(orbit, duration);
    let tol = R::EPSILON.sqrt();
    let three = R::from_f64(3.0);
    // the in-plane block N = n Phi_rv = [[s, 2 omc], [-2 omc, q]]
    let q = R::from_f64(4.0) * s - three * x;
    let det = s * q + R::from_f64(4.0) * omc * omc;
    let frob = s * s + R::from_f64(8.0) * omc * omc + q * q;
    if !(x > R::ZERO) || !(s.abs() >= tol * x) || !(det.abs() >= tol * frob) {
        return Err(SINGULAR);
    }
    // the velocity that coasts from r0 to rf: Phi_rv^-1 (rf - Phi_rr r0)
    let (rr, _) = propagate(orbit, r0, Vec3::ZERO, duration);
    let d = rf - rr;
    let k = n / det;
    let v1 = Vec3::new(
        k * (q * d.x - R::TWO * omc * d.y),
        k * (R::TWO * omc * d.x + s * d.y),
        n * d.z / s,
    );
    let (_, v_end) = propagate(orbit, r0, v1, duration);
    let out = TwoImpulse {
        dv1: v1 - v0,
        dv2: vf - v_end,
    };
    if out.dv1.is_finite() && out.dv2.is_finite() && out.delta_v().is_finite() {
        Ok(out)
    } else {
        Err(SINGULAR)
    }
}

impl<R: Real> Trajectory<'_, R> {
    /// The two-impulse Clohessy-Wiltshire transfers between consecutive
    /// nodes, at rest at both ends, each taking its edge's duration: writes
    /// them into `out` (its first `edges().len()` slots) and returns the sum
    /// of their delta-v (m/s). An edge of zero duration (equal poses) needs
    /// no impulse. These arcs coast on natural motion, so they are not the
    /// planned path and may cross keep-out zones: the sum is a reference
    /// for what the timing costs on free arcs, not a flyable alternative.
    ///
    /// Errors (nothing written): an orbit too fast for the path's scale
    /// (`MeanMotionInvalid`), `out` too short (`BufferTooSmall`), an edge
    /// whose duration is refused by [`cw_transfer`]
    /// (`TransferSingular { edge }`).
    ///
    /// Work: two passes (check, write) of one transfer per edge.
    pub fn cw_reference(
        &self,
        orbit: &Orbit<R>,
        out: &mut [TwoImpulse<R>],
    ) -> Result<R, TrajectoryError> {
        self.check_orbit(Some(orbit))?;
        let n = self.edges.len();
        if out.len() < n {
            return Err(TrajectoryError::BufferTooSmall { needed: n });
        }
        let transfer = |i: usize| -> Result<TwoImpulse<R>, TrajectoryError> {
            let (Some(e), Some(a), Some(b)) =
                (self.edges.get(i), self.path.get(i), self.path.get(i + 1))
            else {
                return Ok(TwoImpulse::default());
            };
            if !(e.duration > R::ZERO) {
                return Ok(TwoImpulse::default());
            }
            cw_transfer(
                orbit,
                a.translation,
                Vec3::ZERO,
                b.translation,
                Vec3::ZERO,
                e.duration,
            )
            .map_err(|err| match err {
                TrajectoryError::TransferSingular { .. } => {
                    TrajectoryError::TransferSingular { edge: i }
                }
                other => other,
            })
        };
        let mut total = R::ZERO;
        for i in 0..n {
            total += transfer(i)?.delta_v();
        }
        if !total.is_finite() {
            return Err(TrajectoryError::TransferSingular {
                edge: n.saturating_sub(1),
            });
        }
        for (i, slot) in out.iter_mut().take(n).enumerate() {
            if let Ok(t) = transfer(i) {
                *slot = t;
            }
        }
        Ok(total)
    }
}
