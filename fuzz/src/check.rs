//! An independent re-check of a planned path: fine re-sampling of every edge
//! with the pose math (`ScrewPath` / `DecoupledPath`), never the planner's
//! own edge check, with every test done again in `f64`. For a chaser with a
//! body ([`check_body_path`]) the body spheres' centres, their distances to
//! keep-out spheres and to keep-out ellipsoids come from this file's own
//! `f64` geometry, not the library's.
//!
//! Included by the fuzz crate and (with `#[path]`) by the library's tests,
//! so it depends on nothing but `dqrrt`.

#![allow(dead_code)]

use core::f64::consts::FRAC_PI_2;
use dqrrt::{
    Bounds, Constraints, DecoupledPath, Ellipsoid, GoalTolerance, Metric, Node, Pose, Real,
    ScrewPath, Sphere, Steering,
};

/// What a path must satisfy.
#[derive(Clone, Copy, Debug)]
pub struct PathSpec<'a, R> {
    /// The sampling box (see [`check_path`] for the slack).
    pub bounds: Bounds<R>,
    /// The keep-out spheres: every sampled translation strictly outside.
    pub spheres: &'a [Sphere<R>],
    /// How edges interpolate.
    pub steering: Steering,
    /// The planner's edge resolution (sampling here is 4 times finer).
    pub resolution: R,
    /// The start pose (normalised): the first path pose, bit for bit.
    pub start: Pose<R>,
    /// The goal pose (normalised).
    pub goal: Pose<R>,
    /// The goal region.
    pub tolerance: GoalTolerance<R>,
}

/// Why a path was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Violation {
    /// No poses.
    Empty,
    /// Pose `index` has a non-finite number.
    NotFinite { index: usize },
    /// Pose `index` has a rotation of norm `norm`.
    NotUnit { index: usize, norm: f64 },
    /// The first pose is not the start.
    StartMoved,
    /// The last pose is `distance` m and `angle` rad from the goal.
    GoalMissed { distance: f64, angle: f64 },
    /// Edge `edge` leaves the box at parameter `s`, `by` metres.
    OutOfBounds { edge: usize, s: f64, by: f64 },
    /// Edge `edge` is `depth` m inside zone `zone` at parameter `s`.
    InZone {
        edge: usize,
        s: f64,
        zone: usize,
        depth: f64,
    },
    /// Two consecutive samples of edge `edge` are `gap` m apart (the sampling
    /// was not fine enough to be a check).
    Coarse { edge: usize, gap: f64 },
    /// Body sphere `body` (0 for the point of an empty body) is `depth` m
    /// inside keep-out sphere `zone` at parameter `s` of edge `edge`.
    BodyInZone {
        edge: usize,
        s: f64,
        body: usize,
        zone: usize,
        depth: f64,
    },
    /// Constraint `which` ("corridor", "alignment", "keep-in", "keep-out";
    /// `index` among the cones of its kind) is broken by `margin` rad at
    /// parameter `s` of edge `edge`.
    Constraint {
        edge: usize,
        s: f64,
        which: &'static str,
        index: usize,
        margin: f64,
    },
    /// Body sphere `body` comes within `distance` m (not more than its
    /// radius) of keep-out ellipsoid `ellipsoid` at parameter `s` of edge
    /// `edge`.
    BodyInEllipsoid {
        edge: usize,
        s: f64,
        body: usize,
        ellipsoid: usize,
        distance: f64,
    },
}

/// A chaser with a body among keep-out spheres and ellipsoids, for
/// [`check_body_path`].
#[derive(Clone, Copy, Debug)]
pub struct BodySpec<'a, R> {
    /// Body spheres: centre in the body frame, radius. None: a point at the
    /// origin.
    pub body: &'a [Sphere<R>],
    /// Keep-out spheres: every body sphere strictly outside each, grown by
    /// its radius.
    pub spheres: &'a [Sphere<R>],
    /// Keep-out ellipsoids: every body sphere's centre strictly farther than
    /// its radius from each.
    pub ellipsoids: &'a [Ellipsoid<R>],
}

fn eps<R: Real>() -> f64 {
    R::EPSILON.to_f64()
}

fn t64<R: Real>(p: &Pose<R>) -> [f64; 3] {
    [
        p.translation.x.to_f64(),
        p.translation.y.to_f64(),
        p.translation.z.to_f64(),
    ]
}

fn q64<R: Real>(p: &Pose<R>) -> [f64; 4] {
    p.rotation.to_array().map(Real::to_f64)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Full rotation angle between two unit quaternions, as rotations, in f64:
/// `2 atan2(|vec(a* b)|, |a . b|)`, written out here.
pub fn rot_angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    let w = aw * bw + ax * bx + ay * by + az * bz;
    let x = aw * bx - ax * bw - (ay * bz - az * by);
    let y = aw * by - ay * bw - (az * bx - ax * bz);
    let z = aw * bz - az * bw - (ax * by - ay * bx);
    2.0 * (x * x + y * y + z * z).sqrt().atan2(w.abs())
}

/// The amount by which `t` lies outside the box (0 inside).
fn outside_by<R: Real>(b: &Bounds<R>, t: [f64; 3]) -> f64 {
    let lo = [b.min.x.to_f64(), b.min.y.to_f64(), b.min.z.to_f64()];
    let hi = [b.max.x.to_f64(), b.max.y.to_f64(), b.max.z.to_f64()];
    (0..3)
        .map(|i| (lo[i] - t[i]).max(t[i] - hi[i]).max(0.0))
        .fold(0.0, f64::max)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn v64<R: Real>(v: dqrrt::Vec3<R>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

/// `q` (normalised here) applied to `v`: `v + w t + u x t` with `t = 2 u x v`,
/// `u` the vector part, in f64.
pub fn rotate64(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let (w, u) = (q[0] / n, [q[1] / n, q[2] / n, q[3] / n]);
    let c = cross(u, v);
    let t = [2.0 * c[0], 2.0 * c[1], 2.0 * c[2]];
    let ut = cross(u, t);
    [
        v[0] + w * t[0] + ut[0],
        v[1] + w * t[1] + ut[1],
        v[2] + w * t[2] + ut[2],
    ]
}

/// The distance (m) from `p` to the ellipsoid `e` (0 inside or on it), in
/// f64: in the ellipsoid's frame, first octant, the closest point is
/// `x_i = a_i^2 y_i / (t + a_i^2)` for the root `t >= 0` of
/// `sum (a_i y_i / (t + a_i^2))^2 = 1`, found by 120 bisection steps; the
/// distance is measured to that point. Points decided by the bounds
/// `(s - 1) a_min <= dist <= |y| (1 - 1/s)` (`s^2 = sum (y_i / a_i)^2`)
/// against `threshold` skip the search: the result is then only known to
/// be on the same side of `threshold` as the distance.
pub fn ellipsoid_distance64<R: Real>(e: &Ellipsoid<R>, p: [f64; 3], threshold: f64) -> f64 {
    let q = e.orientation.to_array().map(Real::to_f64);
    let conj = [q[0], -q[1], -q[2], -q[3]];
    let l = rotate64(conj, sub(p, v64(e.center)));
    let y = [l[0].abs(), l[1].abs(), l[2].abs()];
    let a = v64(e.semi_axes);
    let s2: f64 = (0..3).map(|i| (y[i] / a[i]).powi(2)).sum();
    if !(s2 > 1.0) {
        return 0.0;
    }
    let s = s2.sqrt();
    let lower = (s - 1.0) * a[0].min(a[1]).min(a[2]);
    if lower > threshold {
        return lower;
    }
    let upper = norm(y) * (1.0 - 1.0 / s);
    if upper <= threshold {
        return upper;
    }
    let g = |t: f64| -> f64 {
        (0..3)
            .map(|i| (a[i] * y[i] / (t + a[i] * a[i])).powi(2))
            .sum::<f64>()
            - 1.0
    };
    let (mut lo, mut hi) = (0.0, a[0].max(a[1]).max(a[2]) * norm(y) + 1.0);
    for _ in 0..120 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    let x = [0, 1, 2].map(|i| a[i] * a[i] * y[i] / (t + a[i] * a[i]));
    dist(x, y)
}

/// Checks a path pose by pose and edge by edge:
/// - every pose finite with a unit rotation (`16 eps` slack);
/// - the first pose is the start bit for bit; the last is in the goal region
///   (recomputed in f64, with a rounding slack of `64 eps (1 + tol)`);
/// - every edge, sampled at `ceil(4 L / resolution)` (at least 8) evenly
///   spaced parameters, has every translation strictly outside every sphere
///   (in f64) and within `resolution / 2` of the box (the planner checks the
///   box only at its own samples, every point of the motion is within half a
///   resolution of one); consecutive samples are at most `resolution / 2`
///   apart, so the sampling is finer than the planner's.
pub fn check_path<R: Real>(spec: &PathSpec<'_, R>, path: &[Pose<R>]) -> Result<(), Violation> {
    let first = path.first().ok_or(Violation::Empty)?;
    for (index, p) in path.iter().enumerate() {
        if !p.is_finite() {
            return Err(Violation::NotFinite { index });
        }
        let q = q64(p);
        let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        if (norm - 1.0).abs() > 16.0 * eps::<R>() {
            return Err(Violation::NotUnit { index, norm });
        }
    }
    if *first != spec.start {
        return Err(Violation::StartMoved);
    }
    if let Some(last) = path.last() {
        let slack = |tol: f64| tol + 64.0 * eps::<R>() * (1.0 + tol.abs());
        let d = dist(t64(last), t64(&spec.goal));
        let a = rot_angle(q64(last), q64(&spec.goal));
        let scale = dist(t64(&spec.goal), [0.0; 3]);
        let dist_ok = d <= slack(spec.tolerance.translation.to_f64()) + 64.0 * eps::<R>() * scale;
        if !(dist_ok && a <= slack(spec.tolerance.rotation.to_f64())) {
            return Err(Violation::GoalMissed {
                distance: d,
                angle: a,
            });
        }
    }
    let res = spec.resolution.to_f64();
    for (edge, w) in path.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (len, at) = motion(spec.steering, a, b);
        let n = ((4.0 * len / res).ceil().max(8.0)) as u32;
        let mut prev = t64(&a);
        for i in 0..=n {
            let s = f64::from(i) / f64::from(n);
            let t = if i == 0 {
                t64(&a)
            } else {
                t64(&at(R::from_f64(s)))
            };
            let gap = dist(prev, t);
            if gap > 0.5 * res + 64.0 * eps::<R>() * (1.0 + len) {
                return Err(Violation::Coarse { edge, gap });
            }
            prev = t;
            let by = outside_by(&spec.bounds, t);
            if by > 0.5 * res + 64.0 * eps::<R>() * (1.0 + dist(t, [0.0; 3])) {
                return Err(Violation::OutOfBounds { edge, s, by });
            }
            for (zone, z) in spec.spheres.iter().enumerate() {
                let c = [
                    z.center.x.to_f64(),
                    z.center.y.to_f64(),
                    z.center.z.to_f64(),
                ];
                let depth = z.radius.to_f64() - dist(t, c);
                if depth >= 0.0 {
                    return Err(Violation::InZone {
                        edge,
                        s,
                        zone,
                        depth,
                    });
                }
            }
        }
    }
    Ok(())
}

/// The edge's translation arc length and its pose at a parameter, from the
/// pose math.
#[allow(clippy::type_complexity)]
fn motion<R: Real>(steering: Steering, a: Pose<R>, b: Pose<R>) -> (f64, Box<dyn Fn(R) -> Pose<R>>) {
    match steering {
        Steering::Screw => {
            let p = ScrewPath::new(a.to_dual_quat(), b.to_dual_quat());
            (
                p.translation_length().to_f64(),
                Box::new(move |s| p.at(s).to_pose()),
            )
        }
        Steering::Decoupled => {
            let p = DecoupledPath::new(a, b);
            (p.translation_length().to_f64(), Box::new(move |s| p.at(s)))
        }
    }
}

/// [`check_path`] for a chaser with a body: everything it checks but the
/// point's sphere test (the body need not cover its origin), then every
/// edge re-sampled again at `ceil(4 (L + theta rho_max) / resolution)` (at
/// least 8) evenly spaced parameters, `theta` the edge's rotation angle and
/// `rho_max` the farthest body centre, so that consecutive samples move
/// every body centre at most a quarter of a resolution. At every sample,
/// every body sphere's world centre `R(q) c_j + t` (this file's rotation,
/// in f64) must be strictly farther than `r_k + rho_j` from every keep-out
/// sphere's centre and strictly farther than `rho_j` from every keep-out
/// ellipsoid ([`ellipsoid_distance64`]), and move at most half a resolution
/// from the previous sample (`Coarse` otherwise). An empty body is the
/// point at the origin, radius 0.
pub fn check_body_path<R: Real>(
    spec: &PathSpec<'_, R>,
    body: &BodySpec<'_, R>,
    path: &[Pose<R>],
) -> Result<(), Violation> {
    check_path(
        &PathSpec {
            spheres: &[],
            ..*spec
        },
        path,
    )?;
    let point = [Sphere {
        center: dqrrt::Vec3::new(R::ZERO, R::ZERO, R::ZERO),
        radius: R::ZERO,
    }];
    let parts: Vec<([f64; 3], f64)> = if body.body.is_empty() {
        &point[..]
    } else {
        body.body
    }
    .iter()
    .map(|s| (v64(s.center), s.radius.to_f64()))
    .collect();
    let zones: Vec<([f64; 3], f64)> = body
        .spheres
        .iter()
        .map(|s| (v64(s.center), s.radius.to_f64()))
        .collect();
    let rho_max = parts.iter().map(|(c, _)| norm(*c)).fold(0.0, f64::max);
    let res = spec.resolution.to_f64();
    // a one-pose path is checked as the edge from that pose to itself
    let mut edges: Vec<(Pose<R>, Pose<R>)> = path.windows(2).map(|w| (w[0], w[1])).collect();
    if let [only] = path {
        edges.push((*only, *only));
    }
    for (edge, &(a, b)) in edges.iter().enumerate() {
        let (len, at) = motion(spec.steering, a, b);
        let theta = rot_angle(q64(&a), q64(&b));
        let sweep = len + theta * rho_max;
        let n = ((4.0 * sweep / res).ceil().max(8.0)) as u32;
        let slack = 64.0 * eps::<R>() * (1.0 + sweep + norm(t64(&a)) + rho_max);
        let mut prev: Vec<[f64; 3]> = Vec::new();
        for i in 0..=n {
            let s = f64::from(i) / f64::from(n);
            let p = if i == 0 { a } else { at(R::from_f64(s)) };
            let (t, q) = (t64(&p), q64(&p));
            for (j, &(c, rho)) in parts.iter().enumerate() {
                let r = rotate64(q, c);
                let wc = [t[0] + r[0], t[1] + r[1], t[2] + r[2]];
                if let Some(&before) = prev.get(j) {
                    let gap = dist(before, wc);
                    if gap > 0.5 * res + slack {
                        return Err(Violation::Coarse { edge, gap });
                    }
                }
                if let Some(slot) = prev.get_mut(j) {
                    *slot = wc;
                } else {
                    prev.push(wc);
                }
                for (zone, &(zc, zr)) in zones.iter().enumerate() {
                    let depth = zr + rho - dist(wc, zc);
                    if depth >= 0.0 {
                        return Err(Violation::BodyInZone {
                            edge,
                            s,
                            body: j,
                            zone,
                            depth,
                        });
                    }
                }
                for (k, e) in body.ellipsoids.iter().enumerate() {
                    let distance = ellipsoid_distance64(e, wc, rho);
                    if !(distance > rho) {
                        return Err(Violation::BodyInEllipsoid {
                            edge,
                            s,
                            body: j,
                            ellipsoid: k,
                            distance,
                        });
                    }
                }
            }
        }
    }
    Ok(())
}

/// Why a tree was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TreeViolation {
    /// The arena has no root.
    NoRoot,
    /// The root has a parent or a non-zero cost.
    BadRoot,
    /// A node other than the root has no parent.
    Orphan { node: usize },
    /// A parent link points past the live nodes.
    ParentOutOfRange { node: usize, parent: u32 },
    /// Walking up from `node` does not reach the root within `len` steps.
    Cycle { node: usize },
    /// `cost` differs from `want` = parent's cost + metric(parent, node).
    Cost { node: usize, cost: f64, want: f64 },
}

/// Checks the tree's links and costs: the root (node 0) has no parent and
/// cost 0; every other node has a parent among the live nodes, walking up
/// reaches the root within `len` steps (so no cycle, and every node is
/// reachable from the root), and its cost is **bit for bit** its parent's
/// cost plus `metric.distance(parent pose, node pose)`, recomputed here.
pub fn check_tree<R: Real>(nodes: &[Node<R>], metric: &Metric<R>) -> Result<(), TreeViolation> {
    check_tree_with(nodes, metric, |cost, want| {
        cost.to_bits_u64() == want.to_bits_u64()
    })
}

/// [`check_tree`] with another cost comparison `cost_ok(cost, want)`.
pub fn check_tree_with<R: Real>(
    nodes: &[Node<R>],
    metric: &Metric<R>,
    cost_ok: impl Fn(R, R) -> bool,
) -> Result<(), TreeViolation> {
    let root = nodes.first().ok_or(TreeViolation::NoRoot)?;
    if root.parent().is_some() || root.cost() != R::ZERO {
        return Err(TreeViolation::BadRoot);
    }
    for (node, n) in nodes.iter().enumerate().skip(1) {
        let parent = n.parent().ok_or(TreeViolation::Orphan { node })?;
        let p = nodes
            .get(parent as usize)
            .ok_or(TreeViolation::ParentOutOfRange { node, parent })?;
        let want = p.cost() + metric.distance(p.pose(), n.pose());
        if !cost_ok(n.cost(), want) {
            return Err(TreeViolation::Cost {
                node,
                cost: n.cost().to_f64(),
                want: want.to_f64(),
            });
        }
        let mut c = node;
        let mut steps = 0usize;
        while let Some(up) = nodes.get(c).and_then(Node::parent) {
            c = up as usize;
            steps += 1;
            if steps > nodes.len() {
                return Err(TreeViolation::Cycle { node });
            }
        }
        if c != 0 {
            return Err(TreeViolation::Orphan { node: c });
        }
    }
    Ok(())
}

/// The angle (rad) between two non-zero vectors, from their normalised dot
/// product, in f64.
fn angle64(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    (d / (norm(a) * norm(b))).clamp(-1.0, 1.0).acos()
}

/// Every constraint of a constrained world along the path: each edge
/// re-sampled at `n` evenly spaced poses (the pose math's interpolation),
/// the margins from this file's own `f64` geometry (rotation, dot-product
/// angles). Rounding room, `room` relative (e.g. `1e4 eps`): the rotation
/// cones are allowed `room` rad; a keep-in cone `room (1 + (|t| +
/// |target|) / |target - t|)` rad (a pose's rounding, seen from the
/// target); the corridor is measured as a distance, the docking point's
/// `|w| sin(min(half - alpha, pi/2))`, allowed `room (1 + |t| + |port| +
/// |body point|)` m (an angle is ill-conditioned at the apex).
pub fn check_constraints_path<R: Real>(
    steering: Steering,
    c: &Constraints<'_, R>,
    path: &[Pose<R>],
    n: u32,
    room: f64,
) -> Result<(), Violation> {
    let mut edges: Vec<(Pose<R>, Pose<R>)> = path.windows(2).map(|w| (w[0], w[1])).collect();
    if let [only] = path {
        edges.push((*only, *only));
    }
    let n = n.max(1);
    for (edge, &(a, b)) in edges.iter().enumerate() {
        let (_, at) = motion(steering, a, b);
        for i in 0..=n {
            let s = f64::from(i) / f64::from(n);
            let p = if i == 0 { a } else { at(R::from_f64(s)) };
            let (t, q) = (t64(&p), q64(&p));
            let check = |which: &'static str, index: usize, margin: f64, slack: f64| {
                if margin < -slack || margin.is_nan() {
                    Err(Violation::Constraint {
                        edge,
                        s,
                        which,
                        index,
                        margin,
                    })
                } else {
                    Ok(())
                }
            };
            if let Some(ap) = &c.approach {
                let bp = v64(ap.body_point);
                let r = rotate64(q, bp);
                let port = v64(ap.port);
                let w = sub([t[0] + r[0], t[1] + r[1], t[2] + r[2]], port);
                if norm(w) <= ap.radius.to_f64() {
                    let axis = v64(ap.axis);
                    let ang = (ap.half_angle.to_f64() - angle64(w, axis)).min(FRAC_PI_2);
                    let dist = if norm(w) > 0.0 {
                        norm(w) * ang.sin()
                    } else {
                        0.0
                    };
                    let slack = room * (1.0 + norm(t) + norm(port) + norm(bp));
                    check("corridor", 0, dist, slack)?;
                    if let Some(al) = &ap.alignment {
                        let neg = [-axis[0], -axis[1], -axis[2]];
                        let m =
                            al.half_angle.to_f64() - angle64(rotate64(q, v64(al.body_axis)), neg);
                        check("alignment", 0, m, room)?;
                    }
                }
            }
            for (k, ki) in c.keep_in.iter().enumerate() {
                let target = v64(ki.target);
                let v = sub(target, t);
                let m = ki.half_angle.to_f64() - angle64(rotate64(q, v64(ki.body_axis)), v);
                let slack = room * (1.0 + (norm(t) + norm(target)) / norm(v));
                check("keep-in", k, m, slack)?;
            }
            for (k, ko) in c.keep_out.iter().enumerate() {
                let m = angle64(rotate64(q, v64(ko.body_axis)), v64(ko.direction))
                    - ko.half_angle.to_f64();
                check("keep-out", k, m, room)?;
            }
        }
    }
    Ok(())
}
