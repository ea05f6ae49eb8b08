//! The cost-to-go heuristic: a lower bound of the metric distance from a pose
//! to the goal region, used to prune nodes that cannot lie on a cheaper path.
//!
//! The goal region is every pose within `translation` (m) of the goal's
//! translation and within the full angle `rotation` of its rotation
//! ([`GoalTolerance::contains`]). The metric is `w_t |dt| + w_r acos(|q1.q2|)`
//! with the half angle, so each term falls by at most its tolerance (the
//! rotation's halved) between the goal and any pose of the region:
//! `h(x) = w_t max(0, |t_x - t_g| - tol_t) + w_r max(0, acos(|q_x.q_g|) - tol_r / 2)`.
//! Both terms are distances to a ball (in translation, and in the half-angle
//! metric on rotations), so `h` is at most `d(x, y) + h(y)` for any poses `x`,
//! `y`: a node's descendants are no more promising than the node itself
//! (`cost(y) + h(y) >= cost(x) + d(x, y) + h(y) >= cost(x) + h(x)`).
//! `h` decides only which nodes are given up, never what is safe, so its
//! rounding (a few ulps) matters to nothing but the pruning itself.

use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::real::Real;
use crate::space::GoalTolerance;

/// The lower bound of `metric.distance(pose, y)` over every `y` in the goal
/// region around `goal` (see the module docs); 0 inside the region.
#[inline]
pub(crate) fn to_goal_region<R: Real>(
    metric: &Metric<R>,
    goal: &Pose<R>,
    tolerance: &GoalTolerance<R>,
    pose: &Pose<R>,
) -> R {
    let dt = pose.translation.distance(goal.translation) - tolerance.translation;
    let dr = pose.rotation.half_angle_to(goal.rotation) - tolerance.rotation * R::HALF;
    metric.w_t * dt.max(R::ZERO) + metric.w_r * dr.max(R::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::Quat;
    use crate::math::vec3::Vec3;
    use crate::rng::Rng;

    /// A pose of the goal region around `goal`: translation at `ft` times
    /// the tolerance along a random direction, rotation at `fr` times the
    /// (full) angle tolerance about a random axis.
    fn in_region(
        rng: &mut Rng,
        goal: &Pose<f64>,
        tol: &GoalTolerance<f64>,
        ft: f64,
        fr: f64,
    ) -> Pose<f64> {
        let dir = rng.rotation().rotate(Vec3::new(1.0, 0.0, 0.0));
        let axis = rng.rotation().rotate(Vec3::new(0.0, 0.0, 1.0));
        Pose {
            translation: goal.translation + dir.scale(tol.translation * ft),
            rotation: goal.rotation * Quat::from_axis_angle(axis, tol.rotation * fr),
        }
    }

    /// The definition: `h(x) <= d(x, y)` for every `y` in the region (brute
    /// force over sampled region poses, the boundary included), and `h` is
    /// attained: the region pose toward `x` on both terms (the projection)
    /// is at distance `h(x)`; 0 inside the region.
    #[test]
    fn is_the_distance_to_the_goal_region() {
        let metric = Metric::new(1.0, 10.0);
        let mut rng = Rng::new(9);
        let lo = Vec3::new(0.0, 0.0, 0.0);
        let hi = Vec3::new(20.0, 20.0, 20.0);
        for case in 0..200 {
            let goal = Pose {
                translation: rng.point_in_box(lo, hi),
                rotation: rng.rotation(),
            };
            let tol = GoalTolerance {
                translation: 0.5 + (case % 5) as f64,
                rotation: 0.05 + 0.3 * (case % 7) as f64,
            };
            let x = if case % 4 == 0 {
                in_region(&mut rng, &goal, &tol, 0.9, 0.9)
            } else {
                Pose {
                    translation: rng.point_in_box(lo, hi),
                    rotation: rng.rotation(),
                }
            };
            let h = to_goal_region(&metric, &goal, &tol, &x);
            assert!(h >= 0.0);
            if tol.contains(&goal, &x) {
                assert_eq!(h, 0.0, "case {case}: inside the region");
            }
            let mut lowest = f64::INFINITY;
            for k in 0..300 {
                let (ft, fr) = if k % 3 == 0 {
                    (1.0, 1.0)
                } else {
                    (rng.unit(), rng.unit())
                };
                let y = in_region(&mut rng, &goal, &tol, ft, fr);
                let d = metric.distance(&x, &y);
                lowest = lowest.min(d);
                assert!(h <= d * (1.0 + 1e-12) + 1e-12, "case {case}: h {h} > d {d}");
            }
            // the projection: translation moved toward x by the tolerance
            // (or x's own when inside), rotation slerped toward x's by half
            // the tolerance of the half angle (or x's own when inside)
            let dt = x.translation - goal.translation;
            let n = dt.norm();
            let t = if n > tol.translation {
                goal.translation + dt.scale(tol.translation / n)
            } else {
                x.translation
            };
            let half = x.rotation.half_angle_to(goal.rotation);
            let r = if half > tol.rotation / 2.0 {
                goal.rotation.slerp(x.rotation, tol.rotation / 2.0 / half)
            } else {
                x.rotation
            };
            let proj = Pose {
                translation: t,
                rotation: r,
            };
            let dp = metric.distance(&x, &proj);
            assert!(
                (dp - h).abs() <= 1e-9 * (1.0 + h),
                "case {case}: projection {dp} vs h {h}"
            );
            assert!(lowest >= h - 1e-9, "case {case}");
        }
    }
}
