//! The four rate limits a timed path respects, in the scenario frame: linear
//! speed and acceleration of the body origin, angular rate and angular
//! acceleration of the body; validated before anything is timed.

use crate::error::TrajectoryError;
use crate::math::real::Real;

/// Limits on the motion of a timed path (SI units).
///
/// # Storage
/// `#[repr(C)]`: `v_max`, `w_max`, `a_max`, `alpha_max`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct RateLimits<R> {
    /// Largest speed of the body origin (m/s).
    pub v_max: R,
    /// Largest angular rate of the body (rad/s).
    pub w_max: R,
    /// Largest linear acceleration of the body origin (m/s^2), centripetal
    /// part included.
    pub a_max: R,
    /// Largest angular acceleration of the body (rad/s^2).
    pub alpha_max: R,
}

impl<R: Real> RateLimits<R> {
    /// The limits a scenario without a `limits` block gets: 0.1 m/s,
    /// 0.02 rad/s (1.15 deg/s), 0.01 m/s^2 and 0.002 rad/s^2 — the order of
    /// a proximity approach flown on thrusters by a vehicle of a few tonnes.
    pub fn scenario_defaults() -> Self {
        Self {
            v_max: R::from_f64(0.1),
            w_max: R::from_f64(0.02),
            a_max: R::from_f64(0.01),
            alpha_max: R::from_f64(0.002),
        }
    }

    /// Checks that every limit is a positive finite number, in the order
    /// `v_max`, `w_max`, `a_max`, `alpha_max`; the first bad one is the error.
    pub fn validate(&self) -> Result<(), TrajectoryError> {
        let ok = |x: R| x > R::ZERO && x.is_finite();
        if !ok(self.v_max) {
            return Err(TrajectoryError::SpeedLimitInvalid);
        }
        if !ok(self.w_max) {
            return Err(TrajectoryError::RateLimitInvalid);
        }
        if !ok(self.a_max) {
            return Err(TrajectoryError::AccelerationLimitInvalid);
        }
        if !ok(self.alpha_max) {
            return Err(TrajectoryError::AngularAccelerationLimitInvalid);
        }
        Ok(())
    }
}
