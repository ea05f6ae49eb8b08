//! The seed paper's pose metric.

use super::dual_quat::Pose;
use super::real::Real;

/// The distance between poses used for nearest-neighbour search, steering and
/// path cost: `d = w_t |t1 - t2| + w_r acos(|q1 . q2|)`.
///
/// Note that `acos(|q1 . q2|)` is the **half** angle of the relative rotation
/// (in `[0, pi/2]`), not the full angle `2 acos(...)` that goal tolerances use.
/// It is computed through `atan2` (see [`Quat::half_angle_to`](crate::Quat::half_angle_to)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Metric<R> {
    /// Weight of the translation distance (per metre).
    pub w_t: R,
    /// Weight of the half rotation angle (per radian).
    pub w_r: R,
}

impl<R: Real> Metric<R> {
    /// A metric from its two weights.
    #[inline]
    pub const fn new(w_t: R, w_r: R) -> Self {
        Self { w_t, w_r }
    }

    /// The full metric distance.
    ///
    /// ```
    /// use dqrrt::{Metric, Pose, Quat, Vec3};
    /// let m = Metric::new(1.0, 10.0);
    /// let a = Pose::IDENTITY;
    /// let b = Pose { translation: Vec3::new(3.0, 4.0, 0.0), rotation: Quat::IDENTITY };
    /// assert!((m.distance(&a, &b) - 5.0f64).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn distance(&self, a: &Pose<R>, b: &Pose<R>) -> R {
        self.translation_term(a, b) + self.rotation_term(a, b)
    }

    /// `w_t |t1 - t2|`: a lower bound of the distance.
    #[inline]
    pub fn translation_term(&self, a: &Pose<R>, b: &Pose<R>) -> R {
        self.w_t * a.translation.distance(b.translation)
    }

    /// `w_r acos(|q1 . q2|)`.
    #[inline]
    pub fn rotation_term(&self, a: &Pose<R>, b: &Pose<R>) -> R {
        self.w_r * a.rotation.half_angle_to(b.rotation)
    }
}
