//! Path quality metrics: how smooth and how coherent a 6-DOF path is, for
//! comparing the screw (ScLERP) planner with the decoupled baseline.
//!
//! A path is a slice of poses; its edges are the **actual** interpolated
//! motions of the [`Steering`] mode ([`Edge`]: a screw helix, or a straight
//! line with SLERP), not the chords between the poses. Everything is computed
//! in one pass over the path, without allocation or recursion.
//!
//! Notation: poses `p_0 .. p_n`; edge `i` goes from `p_i` to `p_{i+1}`;
//! `v_i(s)` is the velocity of the body origin along edge `i` at `s` in
//! `[0, 1]`, `w_i` its angular velocity (both in the world frame; for both
//! modes `w_i` is constant along the edge, because both rotate by the same
//! SLERP); `ang(a, b) = atan2(|a x b|, a . b)` is the angle between vectors.
//!
//! # Work
//! `O(n)` edge set-ups, plus `ceil(L_i / spacing)` clearance evaluations per
//! edge of translation length `L_i` (each one [`World::clearance`] call).

use crate::math::dual_quat::Pose;
use crate::math::metric::Metric;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::space::{Edge, Steering};
use crate::world::World;
use core::fmt;

/// Why [`path_metrics`] refused a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum MetricsError {
    /// The path has no pose.
    EmptyPath,
    /// The clearance spacing is not a positive finite number.
    SpacingInvalid,
    /// A pose has a non-finite number.
    PoseInvalid,
}

impl fmt::Display for MetricsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::EmptyPath => "path has no pose",
            Self::SpacingInvalid => "clearance spacing is not a positive finite number",
            Self::PoseInvalid => "path has a non-finite pose",
        })
    }
}

impl core::error::Error for MetricsError {}

/// The quality of one path. Angles are in radians, lengths in metres.
/// A direction that does not exist (an edge with no translation, or no
/// rotation) is left out of the sums, maxima and means that need it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PathMetrics<R> {
    /// Number of edges, `n`.
    pub edges: u32,
    /// Path cost in the planner's metric: `sum_i w_t |t_{i+1} - t_i| + w_r acos|q_i . q_{i+1}|`.
    pub cost: R,
    /// Length of the translation along the actual motion (helix or line): `sum_i L_i`.
    pub translation_length: R,
    /// Length of the chords between the poses: `sum_i |t_{i+1} - t_i|` (at most `translation_length`).
    pub chord_length: R,
    /// Total rotation angle swept: `sum_i 2 acos|q_i . q_{i+1}|`.
    pub rotation_angle: R,
    /// The direct start-to-goal rotation angle: `2 acos|q_0 . q_n|`.
    pub direct_rotation: R,
    /// Rotation beyond the direct one: `rotation_angle - direct_rotation` (`>= 0` up to rounding).
    pub excess_rotation: R,
    /// Sum of the translation direction's turning angles at the waypoints: `sum_i ang(v_i(1), v_{i+1}(0))`.
    pub linear_turn_sum: R,
    /// Largest translation turning angle at a waypoint: `max_i ang(v_i(1), v_{i+1}(0))`.
    pub linear_turn_max: R,
    /// Total turning of the translation direction, waypoints plus inside the edges (a helix turns continuously): `linear_turn_sum + sum_i ang_i` with `ang_i = theta_i sin ang(v_b, w_b)` for a screw edge, 0 for a line.
    pub linear_turn_total: R,
    /// The same total turning seen from the body frame (the velocity `R(s)^T v(s)`): `linear_turn_sum + sum_i theta_i sin ang(v, w)` for a decoupled edge, `linear_turn_sum` for a screw edge, whose body-frame velocity is constant (the body frame is continuous at the waypoints, so those turns are the same).
    pub body_turn_total: R,
    /// Sum of the angular velocity direction's turning angles at the waypoints: `sum_i ang(w_i, w_{i+1})`.
    pub angular_turn_sum: R,
    /// Largest angular velocity turning angle at a waypoint: `max_i ang(w_i, w_{i+1})`.
    pub angular_turn_max: R,
    /// Mean angle between consecutive screw-axis directions, sense ignored: `mean_i atan2(|l_i x l_{i+1}|, |l_i . l_{i+1}|)` with `l_i = w_i / |w_i|` (Chasles: the axis of any rigid motion is parallel to its rotation axis), in `[0, pi/2]`.
    pub screw_axis_angle_mean: R,
    /// Mean distance between the instantaneous screw axes on either side of each waypoint: `mean_i dist(A_i(1), A_{i+1}(0))`, the axis `A(s)` being the line through `t(s) + w x v(s) / |w|^2` along `w` (constant along a screw edge, moving with the body along a decoupled one).
    pub screw_axis_distance_mean: R,
    /// Number of waypoints where both neighbouring edges rotate (the count behind the two means).
    pub screw_axis_pairs: u32,
    /// Smallest clearance (m) to the zones at the sampled poses: `min_k clearance(p(s_k))` over the start and `ceil(L_i / spacing)` evenly spaced poses per edge. With a 1-Lipschitz clearance (as for spheres), the continuous path's minimum is at least this minus `spacing / 2`.
    pub min_clearance: R,
    /// Number of poses whose clearance was evaluated.
    pub clearance_samples: u32,
}

/// What one edge contributes, in the world frame.
struct EdgeSummary<R> {
    /// Translation velocity (per unit `s`) at the start and at the end.
    v0: Vec3<R>,
    v1: Vec3<R>,
    /// Angular velocity (per unit `s`), the same at both ends.
    w: Vec3<R>,
    /// Turning of the translation direction inside the edge.
    inner_turn: R,
    /// The same in the body frame.
    inner_body_turn: R,
}

/// The angle between two vectors, `atan2(|a x b|, a . b)`: accurate at 0 and pi.
#[inline]
fn angle_between<R: Real>(a: Vec3<R>, b: Vec3<R>) -> R {
    a.cross(b).norm().atan2(a.dot(b))
}

/// Below this a speed (in m or rad per unit `s`) has no direction: the
/// rounding level of the path's own numbers.
#[inline]
fn speed_floor<R: Real>(scale: R) -> R {
    R::EPSILON.sqrt() * (R::ONE + scale)
}

fn summarize<R: Real>(
    edge: &Edge<R>,
    a: &Pose<R>,
    b: &Pose<R>,
    end_rotation: Quat<R>,
) -> EdgeSummary<R> {
    match edge {
        Edge::Screw(p) => {
            // X(s) = X_a exp(s xi): the body twist is 2 xi, constant, so in the
            // world frame v(s) = R(s) 2 vec(dual xi) and w = R(s) 2 vec(real xi)
            let xi = p.log();
            let wb = xi.real.vector().scale(R::TWO);
            let vb = xi.dual.vector().scale(R::TWO);
            let (wn, vn) = (wb.norm(), vb.norm());
            // the velocity rotates about w_b by the edge angle, on a cone
            let inner_turn = if wn > R::ZERO && vn > R::ZERO {
                wn * (vb.cross(wb).norm() / (vn * wn))
            } else {
                R::ZERO
            };
            EdgeSummary {
                v0: a.rotation.rotate(vb),
                v1: end_rotation.rotate(vb),
                w: a.rotation.rotate(wb),
                inner_turn,
                inner_body_turn: R::ZERO,
            }
        }
        Edge::Decoupled(_) => {
            // the same shortest-path SLERP as `DecoupledPath`: w = R_a 2 log(q_a* q_b)
            let qb = if a.rotation.dot(b.rotation) < R::ZERO {
                -b.rotation
            } else {
                b.rotation
            };
            let l = (a.rotation.conjugate() * qb).log_shortest();
            let v = b.translation - a.translation;
            let w = a.rotation.rotate(l.scale(R::TWO));
            // seen from the body, the constant world velocity rotates about w
            let (wn, vn) = (w.norm(), v.norm());
            let inner_body_turn = if wn > R::ZERO && vn > R::ZERO {
                wn * (v.cross(w).norm() / (vn * wn))
            } else {
                R::ZERO
            };
            EdgeSummary {
                v0: v,
                v1: v,
                w,
                inner_turn: R::ZERO,
                inner_body_turn,
            }
        }
    }
}

/// The distance between the lines `p1 + s d1` and `p2 + s d2` (unit `d`).
fn line_distance<R: Real>(p1: Vec3<R>, d1: Vec3<R>, p2: Vec3<R>, d2: Vec3<R>) -> R {
    let c = d1.cross(d2);
    let cn = c.norm();
    let dp = p2 - p1;
    if cn > R::EPSILON.sqrt() {
        (dp.dot(c) / cn).abs()
    } else {
        dp.cross(d1).norm()
    }
}

/// Computes every [`PathMetrics`] field of `path` (start first) under
/// `steering`, with the cost in `metric` and the clearance to `world`
/// sampled at most `spacing` metres of arc length apart.
///
/// The poses' rotations are assumed unit (as the planner writes them).
/// A single pose is a path with no edge.
///
/// ```
/// use dqrrt::metrics::path_metrics;
/// use dqrrt::{Metric, Pose, Quat, Sphere, SphereWorld, Steering, Vec3};
/// let p = |x: f64, y: f64| Pose { translation: Vec3::new(x, y, 0.0), rotation: Quat::IDENTITY };
/// let zones = [Sphere { center: Vec3::new(5.0, 5.0, 0.0), radius: 1.0 }];
/// let path = [p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0)];
/// let m = path_metrics(&path, Steering::Decoupled, &Metric::new(1.0, 10.0), &SphereWorld::new(&zones), 0.1).unwrap();
/// assert!((m.translation_length - 20.0).abs() < 1e-12);
/// assert!((m.linear_turn_max - core::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!((m.min_clearance - 4.0).abs() < 1e-12);
/// ```
pub fn path_metrics<R: Real, V: World<R>>(
    path: &[Pose<R>],
    steering: Steering,
    metric: &Metric<R>,
    world: &V,
    spacing: R,
) -> Result<PathMetrics<R>, MetricsError> {
    if !(spacing > R::ZERO && spacing.is_finite()) {
        return Err(MetricsError::SpacingInvalid);
    }
    let first = path.first().ok_or(MetricsError::EmptyPath)?;
    let last = path.last().ok_or(MetricsError::EmptyPath)?;
    if !path.iter().all(|p| p.is_finite()) {
        return Err(MetricsError::PoseInvalid);
    }
    let scale = path
        .iter()
        .fold(R::ZERO, |m, p| m.max(p.translation.norm()));
    let v_floor = speed_floor(scale);
    let w_floor = speed_floor(R::ONE);

    let mut m = PathMetrics {
        edges: 0,
        cost: R::ZERO,
        translation_length: R::ZERO,
        chord_length: R::ZERO,
        rotation_angle: R::ZERO,
        direct_rotation: first.rotation.angle_to(last.rotation),
        excess_rotation: R::ZERO,
        linear_turn_sum: R::ZERO,
        linear_turn_max: R::ZERO,
        linear_turn_total: R::ZERO,
        body_turn_total: R::ZERO,
        angular_turn_sum: R::ZERO,
        angular_turn_max: R::ZERO,
        screw_axis_angle_mean: R::ZERO,
        screw_axis_distance_mean: R::ZERO,
        screw_axis_pairs: 0,
        min_clearance: world.clearance(first).translation,
        clearance_samples: 1,
    };
    let mut inner_sum = R::ZERO;
    let mut inner_body_sum = R::ZERO;
    let mut axis_angle_sum = R::ZERO;
    let mut axis_dist_sum = R::ZERO;
    // the previous edge's end: velocity, angular velocity, position
    let mut prev: Option<(Vec3<R>, Vec3<R>, Vec3<R>)> = None;

    for pair in path.windows(2) {
        let [a, b] = pair else { continue };
        let edge = Edge::new(steering, a, b);
        let len = edge.translation_length();
        m.edges = m.edges.saturating_add(1);
        m.cost += metric.distance(a, b);
        m.translation_length += len;
        m.chord_length += a.translation.distance(b.translation);
        m.rotation_angle += edge.angle();

        // dense clearance: s = k / n, k = 1..n
        let n = {
            let n = (len / spacing).ceil();
            if n >= R::ONE {
                n.to_u32_saturating()
            } else {
                1
            }
        };
        let nf = R::from_u32(n);
        let mut end = *b;
        for k in 1..=n {
            let p = if k == n {
                edge.at(R::ONE)
            } else {
                edge.at(R::from_u32(k) / nf)
            };
            if k == n {
                end = p;
            }
            m.min_clearance = m.min_clearance.min(world.clearance(&p).translation);
        }
        m.clearance_samples = m.clearance_samples.saturating_add(n);

        let e = summarize(&edge, a, b, end.rotation);
        inner_sum += e.inner_turn;
        inner_body_sum += e.inner_body_turn;
        if let Some((v_prev, w_prev, t)) = prev {
            if v_prev.norm() > v_floor && e.v0.norm() > v_floor {
                let turn = angle_between(v_prev, e.v0);
                m.linear_turn_sum += turn;
                m.linear_turn_max = m.linear_turn_max.max(turn);
            }
            let (wp, wn) = (w_prev.norm(), e.w.norm());
            if wp > w_floor && wn > w_floor {
                let turn = angle_between(w_prev, e.w);
                m.angular_turn_sum += turn;
                m.angular_turn_max = m.angular_turn_max.max(turn);
                let (l1, l2) = (w_prev.scale(R::ONE / wp), e.w.scale(R::ONE / wn));
                axis_angle_sum += l1.cross(l2).norm().atan2(l1.dot(l2).abs());
                // instantaneous screw axes at the waypoint t
                let p1 = t + w_prev.cross(v_prev).scale(R::ONE / (wp * wp));
                let p2 = t + e.w.cross(e.v0).scale(R::ONE / (wn * wn));
                axis_dist_sum += line_distance(p1, l1, p2, l2);
                m.screw_axis_pairs = m.screw_axis_pairs.saturating_add(1);
            }
        }
        prev = Some((e.v1, e.w, end.translation));
    }
    m.excess_rotation = m.rotation_angle - m.direct_rotation;
    m.linear_turn_total = m.linear_turn_sum + inner_sum;
    m.body_turn_total = m.linear_turn_sum + inner_body_sum;
    if m.screw_axis_pairs > 0 {
        let k = R::from_u32(m.screw_axis_pairs);
        m.screw_axis_angle_mean = axis_angle_sum / k;
        m.screw_axis_distance_mean = axis_dist_sum / k;
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Sphere, SphereWorld};
    use core::f64::consts::{FRAC_PI_2, PI};

    fn pose(t: [f64; 3], axis: [f64; 3], angle: f64) -> Pose<f64> {
        let ax = Vec3::from_array(axis)
            .try_normalize()
            .unwrap_or(Vec3::new(0.0, 0.0, 1.0));
        Pose {
            translation: Vec3::from_array(t),
            rotation: Quat::from_axis_angle(ax, angle),
        }
    }

    const Z: [f64; 3] = [0.0, 0.0, 1.0];
    const X: [f64; 3] = [1.0, 0.0, 0.0];

    fn metrics(path: &[Pose<f64>], s: Steering) -> PathMetrics<f64> {
        let zones = [Sphere {
            center: Vec3::new(500.0, 500.0, 500.0),
            radius: 1.0,
        }];
        match path_metrics(
            path,
            s,
            &Metric::new(1.0, 10.0),
            &SphereWorld::new(&zones),
            0.01,
        ) {
            Ok(m) => m,
            Err(e) => panic!("{e}"),
        }
    }

    /// Polyline length of the edge's translation at a fine sampling: an
    /// estimate independent of `Edge::translation_length`.
    fn sampled_length(s: Steering, a: &Pose<f64>, b: &Pose<f64>) -> f64 {
        let e = Edge::new(s, a, b);
        let n = 20_000;
        let mut prev = e.at(0.0).translation;
        let mut len = 0.0;
        for k in 1..=n {
            let p = e.at(k as f64 / n as f64).translation;
            len += (p - prev).norm();
            prev = p;
        }
        len
    }

    #[test]
    fn rejects_bad_input() {
        let zones: [Sphere<f64>; 0] = [];
        let w = SphereWorld::new(&zones);
        let mt = Metric::new(1.0, 1.0);
        assert_eq!(
            path_metrics(&[], Steering::Screw, &mt, &w, 0.1),
            Err(MetricsError::EmptyPath)
        );
        let p = [Pose::<f64>::IDENTITY];
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                path_metrics(&p, Steering::Screw, &mt, &w, bad),
                Err(MetricsError::SpacingInvalid)
            );
        }
        let q = [
            Pose::IDENTITY,
            Pose {
                translation: Vec3::new(f64::NAN, 0.0, 0.0),
                rotation: Quat::IDENTITY,
            },
        ];
        assert_eq!(
            path_metrics(&q, Steering::Screw, &mt, &w, 0.1),
            Err(MetricsError::PoseInvalid)
        );
    }

    #[test]
    fn single_pose_has_no_edge() {
        let m = metrics(&[pose([1.0, 2.0, 3.0], Z, 0.3)], Steering::Screw);
        assert_eq!(m.edges, 0);
        assert_eq!(m.translation_length, 0.0);
        assert_eq!(m.excess_rotation, 0.0);
        assert_eq!(m.clearance_samples, 1);
    }

    #[test]
    fn cost_is_the_sum_of_the_metric_formula() {
        let path = [
            pose([0.0, 0.0, 0.0], Z, 0.0),
            pose([3.0, 4.0, 0.0], X, 0.5),
            pose([3.0, 4.0, 12.0], Z, 1.0),
        ];
        // by hand: w_t |dt| + w_r acos|q.q'|
        let mut expect = 0.0;
        for w in path.windows(2) {
            let d = (w[1].translation - w[0].translation).norm();
            let dot = w[0].rotation.dot(w[1].rotation).abs().min(1.0);
            expect += d + 10.0 * dot.acos();
        }
        for s in [Steering::Screw, Steering::Decoupled] {
            let m = metrics(&path, s);
            assert!(
                (m.cost - expect).abs() < 1e-9,
                "{s:?}: {} vs {expect}",
                m.cost
            );
            assert!((m.chord_length - 17.0).abs() < 1e-12);
        }
    }

    #[test]
    fn screw_length_follows_the_helix_not_the_chord() {
        // rotate by 2 rad about the world z axis while at radius 5: the body
        // origin moves on a circle arc of length 5 * 2 (and chord 10 sin 1)
        let rho = 5.0;
        let th = 2.0;
        let a = pose([rho, 0.0, 0.0], Z, 0.0);
        let b = pose([rho * th.cos(), rho * th.sin(), 0.0], Z, th);
        let m = metrics(&[a, b], Steering::Screw);
        assert!(
            (m.translation_length - rho * th).abs() < 1e-9,
            "{}",
            m.translation_length
        );
        assert!((m.chord_length - 2.0 * rho * (th / 2.0).sin()).abs() < 1e-12);
        // the tangent of a circle arc turns by the arc's angle
        assert!(
            (m.linear_turn_total - th).abs() < 1e-9,
            "{}",
            m.linear_turn_total
        );
        assert_eq!(m.linear_turn_sum, 0.0);
        let d = metrics(&[a, b], Steering::Decoupled);
        assert!((d.translation_length - d.chord_length).abs() < 1e-12);
        assert_eq!(d.linear_turn_total, 0.0);
    }

    #[test]
    fn lengths_match_a_fine_polyline() {
        let path = [
            pose([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4),
            pose([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 2.5),
            pose([9.0, 1.0, -4.0], [0.0, 1.0, 0.2], 1.0),
        ];
        for s in [Steering::Screw, Steering::Decoupled] {
            let m = metrics(&path, s);
            let est: f64 = path
                .windows(2)
                .map(|w| sampled_length(s, &w[0], &w[1]))
                .sum();
            assert!(
                (m.translation_length - est).abs() < 1e-5,
                "{s:?}: {} vs {est}",
                m.translation_length
            );
        }
    }

    #[test]
    fn waypoint_turns_match_finite_differences() {
        let path = [
            pose([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4),
            pose([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 1.5),
            pose([9.0, 1.0, -4.0], [0.0, 1.0, 0.2], 0.2),
            pose([2.0, 1.0, -4.0], [1.0, 1.0, 0.2], -0.7),
        ];
        let h = 1e-6;
        for s in [Steering::Screw, Steering::Decoupled] {
            let m = metrics(&path, s);
            let (mut sum, mut max) = (0.0f64, 0.0f64);
            let (mut wsum, mut wmax) = (0.0f64, 0.0f64);
            for w in path.windows(3) {
                let e1 = Edge::new(s, &w[0], &w[1]);
                let e2 = Edge::new(s, &w[1], &w[2]);
                let v1 = e1.at(1.0).translation - e1.at(1.0 - h).translation;
                let v2 = e2.at(h).translation - e2.at(0.0).translation;
                let t = v1.dot(v2) / (v1.norm() * v2.norm());
                let turn = t.clamp(-1.0, 1.0).acos();
                sum += turn;
                max = max.max(turn);
                // angular velocity from the rotation difference over a small step
                let w1 = e1.at(1.0 - h).rotation.conjugate() * e1.at(1.0).rotation;
                let w1 = e1
                    .at(1.0)
                    .rotation
                    .rotate(if w1.w < 0.0 { -w1 } else { w1 }.vector());
                let w2 = e2.at(0.0).rotation.conjugate() * e2.at(h).rotation;
                let w2 = e2
                    .at(0.0)
                    .rotation
                    .rotate(if w2.w < 0.0 { -w2 } else { w2 }.vector());
                let t = w1.dot(w2) / (w1.norm() * w2.norm());
                let turn = t.clamp(-1.0, 1.0).acos();
                wsum += turn;
                wmax = wmax.max(turn);
            }
            assert!(
                (m.linear_turn_sum - sum).abs() < 1e-4,
                "{s:?}: {} vs {sum}",
                m.linear_turn_sum
            );
            assert!((m.linear_turn_max - max).abs() < 1e-4);
            assert!(
                (m.angular_turn_sum - wsum).abs() < 1e-4,
                "{s:?}: {} vs {wsum}",
                m.angular_turn_sum
            );
            assert!((m.angular_turn_max - wmax).abs() < 1e-4);
            assert_eq!(m.screw_axis_pairs, 2);
        }
    }

    #[test]
    fn helix_inner_turn_matches_a_fine_polyline() {
        // the sum of the angles between consecutive chords of a fine sampling
        let a = pose([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4);
        let b = pose([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 2.5);
        let e = Edge::new(Steering::Screw, &a, &b);
        let n = 20_000;
        let mut p0 = e.at(0.0).translation;
        let mut p1 = e.at(1.0 / n as f64).translation;
        let mut est = 0.0;
        for k in 2..=n {
            let p2 = e.at(k as f64 / n as f64).translation;
            est += angle_between(p1 - p0, p2 - p1);
            p0 = p1;
            p1 = p2;
        }
        let m = metrics(&[a, b], Steering::Screw);
        assert!(m.linear_turn_total > 0.1);
        assert!(
            (m.linear_turn_total - est).abs() < 1e-3,
            "{} vs {est}",
            m.linear_turn_total
        );
    }

    /// Sum of the angles between consecutive body-frame velocity samples.
    fn sampled_body_turn(s: Steering, a: &Pose<f64>, b: &Pose<f64>) -> f64 {
        let e = Edge::new(s, a, b);
        let n = 20_000;
        let h = 1e-7;
        let body_v = |u: f64| {
            let p = e.at(u);
            p.rotation
                .conjugate()
                .rotate(e.at(u + h).translation - p.translation)
        };
        let mut prev = body_v(0.0);
        let mut turn = 0.0;
        for k in 1..n {
            let v = body_v(k as f64 / n as f64);
            turn += angle_between(prev, v);
            prev = v;
        }
        turn
    }

    #[test]
    fn body_frame_turning_is_zero_for_a_screw_and_not_for_a_line() {
        let a = pose([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4);
        let b = pose([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 2.5);
        for s in [Steering::Screw, Steering::Decoupled] {
            let m = metrics(&[a, b], s);
            let est = sampled_body_turn(s, &a, &b);
            assert!(
                (m.body_turn_total - est).abs() < 1e-3,
                "{s:?}: {} vs {est}",
                m.body_turn_total
            );
        }
        assert!(metrics(&[a, b], Steering::Screw).body_turn_total.abs() < 1e-9);
        assert!(metrics(&[a, b], Steering::Decoupled).body_turn_total > 0.1);
    }

    #[test]
    fn excess_rotation_of_a_there_and_back_turn() {
        let path = [
            pose([0.0; 3], Z, 0.0),
            pose([1.0, 0.0, 0.0], Z, FRAC_PI_2),
            pose([2.0, 0.0, 0.0], Z, 0.0),
        ];
        for s in [Steering::Screw, Steering::Decoupled] {
            let m = metrics(&path, s);
            assert!((m.rotation_angle - PI).abs() < 1e-12);
            assert!(m.direct_rotation.abs() < 1e-12);
            assert!((m.excess_rotation - PI).abs() < 1e-12);
            // the angular velocity reverses: a half turn of its direction,
            // but the same screw-axis direction
            assert!((m.angular_turn_max - PI).abs() < 1e-9);
            assert!(m.screw_axis_angle_mean.abs() < 1e-9);
        }
    }

    #[test]
    fn perpendicular_rotation_axes() {
        // a turn about world z, then one about world x (applied after it)
        let a = pose([0.0; 3], Z, 0.0);
        let b = pose([0.0; 3], Z, 1.0);
        let q = Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.5) * b.rotation;
        let path = [
            a,
            b,
            Pose {
                translation: Vec3::ZERO,
                rotation: q,
            },
        ];
        let m = metrics(&path, Steering::Screw);
        assert!(
            (m.angular_turn_sum - FRAC_PI_2).abs() < 1e-9,
            "{}",
            m.angular_turn_sum
        );
        assert!((m.screw_axis_angle_mean - FRAC_PI_2).abs() < 1e-9);
        // both axes pass through the origin
        assert!(m.screw_axis_distance_mean < 1e-9);
        // pure rotations: no translation direction anywhere
        assert_eq!(m.linear_turn_sum, 0.0);
        assert_eq!(m.translation_length, 0.0);
    }

    #[test]
    fn screw_axis_distance_of_two_parallel_axes() {
        // first edge: rotation about z through (0,0,0) from radius 5; second:
        // rotation about z through (10,0,0), i.e. 5 m further along x
        let a = pose([5.0, 0.0, 0.0], Z, 0.0);
        let b = pose([5.0 * 1.0f64.cos(), 5.0 * 1.0f64.sin(), 0.0], Z, 1.0);
        // rotate b about the vertical line through c by 0.5 rad
        let c = Vec3::new(b.translation.x + 5.0, b.translation.y, 0.0);
        let r = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.5);
        let t = c + r.rotate(b.translation - c);
        let d = Pose {
            translation: t,
            rotation: r * b.rotation,
        };
        let m = metrics(&[a, b, d], Steering::Screw);
        assert_eq!(m.screw_axis_pairs, 1);
        // axes: the z line through the origin and the one through c
        assert!(
            (m.screw_axis_distance_mean - c.norm()).abs() < 1e-9,
            "{}",
            m.screw_axis_distance_mean
        );
        assert!(m.screw_axis_angle_mean.abs() < 1e-9);
    }

    #[test]
    fn clearance_of_a_line_past_a_sphere() {
        let zones = [Sphere {
            center: Vec3::new(5.0, 3.0, 0.0),
            radius: 1.0,
        }];
        let w = SphereWorld::new(&zones);
        let path = [pose([0.0; 3], Z, 0.0), pose([10.0, 0.0, 0.0], Z, 0.0)];
        for spacing in [0.1, 0.3, 3.0] {
            let r = path_metrics(
                &path,
                Steering::Decoupled,
                &Metric::new(1.0, 1.0),
                &w,
                spacing,
            );
            let Ok(m) = r else { panic!("{r:?}") };
            // closest approach 3 - 1 = 2 at x = 5; sampled value within spacing / 2 of it
            assert!(
                m.min_clearance >= 2.0 - 1e-12 && m.min_clearance <= 2.0 + spacing / 2.0,
                "{spacing}: {}",
                m.min_clearance
            );
            assert_eq!(m.clearance_samples, 1 + (10.0f64 / spacing).ceil() as u32);
        }
    }

    #[test]
    fn f32_agrees_with_f64() {
        let path = [
            pose([1.0, 2.0, 3.0], [0.3, -0.2, 1.0], 0.4),
            pose([6.0, -2.0, 5.0], [1.0, 0.5, 0.2], 1.5),
            pose([9.0, 1.0, -4.0], [0.0, 1.0, 0.2], 0.2),
        ];
        let p32: [Pose<f32>; 3] = path.map(|p| Pose {
            translation: Vec3::new(
                p.translation.x as f32,
                p.translation.y as f32,
                p.translation.z as f32,
            ),
            rotation: Quat::new(
                p.rotation.w as f32,
                p.rotation.x as f32,
                p.rotation.y as f32,
                p.rotation.z as f32,
            ),
        });
        let z32 = [Sphere {
            center: Vec3::new(500.0f32, 500.0, 500.0),
            radius: 1.0,
        }];
        let r = path_metrics(
            &p32,
            Steering::Screw,
            &Metric::new(1.0, 10.0),
            &SphereWorld::new(&z32),
            0.01,
        );
        let Ok(m32) = r else { panic!("{r:?}") };
        let m64 = metrics(&path, Steering::Screw);
        assert!((f64::from(m32.translation_length) - m64.translation_length).abs() < 1e-3);
        assert!((f64::from(m32.linear_turn_total) - m64.linear_turn_total).abs() < 1e-3);
        assert!((f64::from(m32.angular_turn_sum) - m64.angular_turn_sum).abs() < 1e-3);
    }
}
