//! The target's circular orbit and the Hill frame (x radial, y along-track,
//! z cross-track) the scenario is written in: the mean motion, given or from
//! an altitude above a spherical Earth, and the Clohessy-Wiltshire natural
//! acceleration that the control acceleration of a timed path is measured
//! against.

use crate::error::TrajectoryError;
use crate::math::real::Real;
use crate::math::vec3::Vec3;

/// Earth's gravitational parameter (m^3/s^2).
pub const EARTH_MU: f64 = 3.986_004_418e14;

/// Radius of the spherical Earth (m).
pub const EARTH_RADIUS: f64 = 6_378_137.0;

/// A circular reference orbit.
///
/// # Storage
/// `#[repr(C)]`: `mean_motion`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Orbit<R> {
    /// Mean motion `n` (rad/s).
    pub mean_motion: R,
}

impl<R: Real> Orbit<R> {
    /// The orbit of mean motion `n` (rad/s); `Err(MeanMotionInvalid)`
    /// unless `n` is positive and finite with a normal, finite square.
    pub fn new(mean_motion: R) -> Result<Self, TrajectoryError> {
        let n = mean_motion;
        let n2 = n * n;
        if n > R::ZERO && n.is_finite() && n2.is_finite() && n2 >= R::MIN_POSITIVE {
            Ok(Self { mean_motion: n })
        } else {
            Err(TrajectoryError::MeanMotionInvalid)
        }
    }

    /// The circular orbit `altitude` metres above the spherical Earth:
    /// `n = sqrt(mu / (R + altitude)^3)`, computed in `f64` whatever `R` is
    /// (the same bits on every target). `Err(AltitudeInvalid)` for a
    /// negative or non-finite altitude, or one so high that `n` is no
    /// longer a valid mean motion in the format.
    ///
    /// ```
    /// use dqrrt::trajectory::Orbit;
    /// let o = Orbit::<f64>::circular_at_altitude(400e3).unwrap();
    /// assert!((o.mean_motion - 1.1314e-3).abs() < 1e-7);
    /// ```
    pub fn circular_at_altitude(altitude: R) -> Result<Self, TrajectoryError> {
        if !(altitude >= R::ZERO && altitude.is_finite()) {
            return Err(TrajectoryError::AltitudeInvalid);
        }
        let a = EARTH_RADIUS + altitude.to_f64();
        let n = <f64 as Real>::sqrt(EARTH_MU / (a * a * a));
        Self::new(R::from_f64(n)).map_err(|_| TrajectoryError::AltitudeInvalid)
    }

    /// The orbital period `2 pi / n` (s).
    #[inline]
    pub fn period(&self) -> R {
        R::TAU / self.mean_motion
    }

    /// The acceleration the Clohessy-Wiltshire equations give a body at
    /// `r` moving at `v` (Hill frame) with no control:
    /// `(3 n^2 x + 2 n y', -2 n x', -n^2 z)`.
    #[inline]
    pub fn natural_acceleration(&self, r: Vec3<R>, v: Vec3<R>) -> Vec3<R> {
        let n = self.mean_motion;
        let n2 = n * n;
        Vec3::new(
            R::from_f64(3.0) * n2 * r.x + R::TWO * n * v.y,
            -R::TWO * n * v.x,
            -n2 * r.z,
        )
    }

    /// The control acceleration that makes a body at `r` moving at `v`
    /// accelerate at `a`: `u = a - natural_acceleration(r, v)`.
    #[inline]
    pub fn control(&self, r: Vec3<R>, v: Vec3<R>, a: Vec3<R>) -> Vec3<R> {
        a - self.natural_acceleration(r, v)
    }

    /// `true` when the control of a motion within `reach` (m) of the
    /// origin, at speeds up to `v_max` and accelerations up to `a_max`, for
    /// `duration` seconds, stays finite with room: 16 times the bound
    /// `b = 3 n^2 reach + 2 n v_max + a_max` on `|u|`, its square (norms
    /// square their components) and `b` times the duration (the delta-v)
    /// must all be finite.
    pub(crate) fn bounds_control(&self, reach: R, v_max: R, a_max: R, duration: R) -> bool {
        let n = self.mean_motion;
        let b = (R::from_f64(3.0) * n * n * reach + R::TWO * n * v_max + a_max) * R::from_f64(16.0);
        b.is_finite() && (b * b).is_finite() && (b * duration).is_finite()
    }
}
