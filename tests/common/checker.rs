//! An independent path checker for the planner's output, in `f64`.
//!
//! It does **not** use the planner's edge check (the `world` module) nor the crate's interpolation, log/exp or metric.
//! Every edge is re-built here from the definitions, on `[f64; 3]` /
//! `[f64; 4]` arrays:
//! - `Screw`: `a (a^-1 b)^s` with `b` negated first when `q_a . q_b < 0`.
//!   The relative motion `a^-1 b` is written in Chasles' screw form (a
//!   rotation by `theta` about the line with direction `l` through the
//!   point `p`, `p` perpendicular to `l`, and a slide `d` along it); its
//!   power `s` is the rotation by `s theta` about the same line and the slide
//!   `s d`, so the body origin moves on the helix
//!   `t_s = p - R(s theta, l) p + s d l` (Rodrigues), of arc length
//!   `sqrt((|p| theta)^2 + d^2)`. `p - R p` is evaluated as
//!   `(1 - cos) p - sin (l x p)`, which stays accurate when the axis is far
//!   away (small `theta`); only below `theta = 1e-12` is the helix replaced by
//!   its chord (the sagitta is at most `chord * theta / 8`).
//! - `Decoupled`: the straight line `(1 - s) t_a + s t_b` (collisions and
//!   bounds depend on the translation only, so SLERP is not needed here).
//!
//! The only thing taken in the planner's precision `R` is the sign rule's
//! dot product `q_a . q_b` (its sign decides which of the two screws is the
//! edge, and must be decided as the planner decided it).
//!
//! Checks (see [`check_path`]): every edge re-sampled at arc-length spacing
//! at most `edge_resolution / 10`, both ends included; clearance `> 0` from
//! every sphere, half-space and ellipsoid at every sample, for every body
//! sphere (at the rotation the edge has there, when the chaser has a body;
//! the spacing then covers the body's farthest point); inside the bounds (a planar axis within a
//! rounding tolerance of its value; other axes exact at the nodes, and
//! between them within `edge_resolution / 2` for screw edges (a helix may
//! bulge out between the planner's samples, which are at most
//! `edge_resolution` apart) and within `f64` rounding for decoupled ones);
//! first pose = start; last pose in the goal region (translation distance and
//! full rotation angle `2 acos(|q . q_g|)`); the reported cost equal to the
//! sum over the edges of `w_t |t_a - t_b| + w_r acos(|q_a . q_b|)`.
//!
//! Rendezvous constraints (see [`Spec::with_constraints`]), checked at the
//! same samples (the spacing then also keeps the rotation between two
//! samples below [`ROTATION_SPACING`] and covers the docking point's sweep)
//! straight from their definitions, each angle an `acos` of a dot product
//! of unit vectors, with no closed form shared with the library: the
//! docking point `t + R(q) body_point`, whenever within `radius` of the
//! port, at most `half_angle` from the port axis seen from the port; within
//! that radius `R(q) body_axis` at most the alignment angle from `-axis`;
//! each keep-in boresight at most its angle from `target - t`; each
//! keep-out axis at least its angle from its direction.
//!
//! Include with `#[path = "common/checker.rs"] mod checker;`.

#![allow(dead_code)]

use dqrrt::{Config, ConfigError, Node, Planner, Pose, Problem, Progress, Real, Steering};

/// A 3-vector in `f64`.
pub type V3 = [f64; 3];
/// A quaternion `[w, x, y, z]` in `f64`.
pub type Q4 = [f64; 4];

// ---------------------------------------------------------------------------
// Small f64 vector and quaternion helpers (written here, not the crate's)
// ---------------------------------------------------------------------------

pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn scale(a: V3, k: f64) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
pub fn dist(a: V3, b: V3) -> f64 {
    norm(sub(a, b))
}

/// Hamilton product.
pub fn qmul(a: Q4, b: Q4) -> Q4 {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}
pub fn qconj(a: Q4) -> Q4 {
    [a[0], -a[1], -a[2], -a[3]]
}
pub fn qdot(a: Q4, b: Q4) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}
pub fn qnorm(a: Q4) -> f64 {
    qdot(a, a).sqrt()
}
pub fn qnormalize(a: Q4) -> Q4 {
    let n = qnorm(a);
    [a[0] / n, a[1] / n, a[2] / n, a[3] / n]
}
pub fn qneg(a: Q4) -> Q4 {
    [-a[0], -a[1], -a[2], -a[3]]
}
/// `q [0, v] q*` for a unit `q`.
pub fn rotate(q: Q4, v: V3) -> V3 {
    let r = qmul(qmul(q, [0.0, v[0], v[1], v[2]]), qconj(q));
    [r[1], r[2], r[3]]
}

/// Half the rotation angle between two rotations, `acos(|q1 . q2|)`, for
/// quaternions of any non-zero norm (normalised here). Evaluated as
/// `2 asin(|q1 - q2'| / 2)` with `q2' = +-q2` chosen so that `q1 . q2' >= 0`:
/// for unit quaternions `|q1 - q2'|^2 = 2 - 2 cos h`, so this is the same
/// angle, but it keeps full precision near 0, where `acos` of a dot product
/// rounded near 1 loses half the digits.
pub fn half_angle(q1: Q4, q2: Q4) -> f64 {
    let a = qnormalize(q1);
    let mut b = qnormalize(q2);
    if qdot(a, b) < 0.0 {
        b = qneg(b);
    }
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]];
    2.0 * (0.5 * qnorm(d)).min(1.0).asin()
}

/// The rotation at parameter `s` of an edge from `qa` to `qb` (the sign
/// rule's `flip` already decided): `qa (qa* qb)^s`, the power taken about the
/// relative rotation's axis. Screw and decoupled edges turn alike (ScLERP's
/// rotation part is SLERP).
pub fn rotation_at(qa: Q4, qb: Q4, flip: bool, s: f64) -> Q4 {
    let qb = if flip { qneg(qb) } else { qb };
    let r = qmul(qconj(qa), qb);
    let v = [r[1], r[2], r[3]];
    let vn = norm(v);
    if vn < 1e-300 {
        return qa;
    }
    let half = vn.atan2(r[0]);
    let k = (s * half).sin() / vn;
    qnormalize(qmul(qa, [(s * half).cos(), v[0] * k, v[1] * k, v[2] * k]))
}

/// The distance from `p` to the ellipsoid `(center, semi_axes, orientation)`
/// (0 inside), from the closest-point equation solved here by 200 steps of
/// bisection on its multiplier in `f64`, then measured to the point it gives.
pub fn ellipsoid_distance(p: V3, center: V3, semi: V3, orientation: Q4) -> f64 {
    let q = qnormalize(orientation);
    let l = rotate(qconj(q), sub(p, center));
    let y = [l[0].abs(), l[1].abs(), l[2].abs()];
    let inside: f64 = (0..3).map(|i| (y[i] / semi[i]).powi(2)).sum();
    if inside <= 1.0 {
        return 0.0;
    }
    let g = |t: f64| -> f64 {
        (0..3)
            .map(|i| (semi[i] * y[i] / (t + semi[i] * semi[i])).powi(2))
            .sum::<f64>()
            - 1.0
    };
    let (mut lo, mut hi) = (0.0, semi[0].max(semi[1]).max(semi[2]) * norm(y) + 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    let x: V3 = [
        semi[0] * semi[0] * y[0] / (t + semi[0] * semi[0]),
        semi[1] * semi[1] * y[1] / (t + semi[1] * semi[1]),
        semi[2] * semi[2] * y[2] / (t + semi[2] * semi[2]),
    ];
    dist(x, y)
}

/// A pose in `f64`: translation and (normalised) rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct P64 {
    pub t: V3,
    pub q: Q4,
}

/// A pose in precision `R` to `f64` (exact), the rotation normalised in `f64`.
pub fn p64<R: Real>(p: &Pose<R>) -> P64 {
    let t = p.translation;
    let q = p.rotation;
    P64 {
        t: [t.x.to_f64(), t.y.to_f64(), t.z.to_f64()],
        q: qnormalize([q.w.to_f64(), q.x.to_f64(), q.y.to_f64(), q.z.to_f64()]),
    }
}

/// The metric `w_t |t1 - t2| + w_r acos(|q1 . q2|)` from its definition.
pub fn metric(w_t: f64, w_r: f64, a: &P64, b: &P64) -> f64 {
    w_t * dist(a.t, b.t) + w_r * half_angle(a.q, b.q)
}

// ---------------------------------------------------------------------------
// Edges
// ---------------------------------------------------------------------------

/// The motion cost of the edge `a -> b` (poses in the planner's precision):
/// `w_t` times the arc length of the rebuilt edge's translation (helix or
/// line, [`Path64::length`]) plus `w_r acos(|q1 . q2|)`, from the
/// definitions here.
pub fn motion_edge_cost<R: Real>(
    steering: Steering,
    w_t: f64,
    w_r: f64,
    a: &Pose<R>,
    b: &Pose<R>,
) -> f64 {
    let flip = a.rotation.dot(b.rotation) < R::ZERO;
    let (pa, pb) = (p64(a), p64(b));
    w_t * Path64::new(steering, &pa, &pb, flip).length() + w_r * half_angle(pa.q, pb.q)
}

/// The motion cost of a path: the sum of [`motion_edge_cost`] over its
/// edges.
pub fn motion_cost<R: Real>(steering: Steering, w_t: f64, w_r: f64, path: &[Pose<R>]) -> f64 {
    path.windows(2)
        .map(|w| motion_edge_cost(steering, w_t, w_r, &w[0], &w[1]))
        .sum()
}

/// Below this relative rotation angle the screw axis is not used (see the
/// module docs).
pub const SMALL_THETA: f64 = 1e-12;

/// An edge rebuilt from its definition: the translation of the body origin
/// as a function of `s` in `[0, 1]`.
#[derive(Clone, Copy, Debug)]
pub enum Path64 {
    /// Straight segment (decoupled, or a screw with a negligible rotation).
    Line { a: V3, b: V3 },
    /// A helix: world = `ta + R_a (p - R(s theta, l) p + s d l)`.
    Helix {
        ta: V3,
        qa: Q4,
        l: V3,
        p: V3,
        theta: f64,
        d: f64,
    },
}

impl Path64 {
    /// The edge `a -> b` under `steering`; `flip` is the sign rule's answer
    /// (`q_a . q_b < 0` evaluated in the planner's precision).
    pub fn new(steering: Steering, a: &P64, b: &P64, flip: bool) -> Self {
        match steering {
            Steering::Decoupled => Path64::Line { a: a.t, b: b.t },
            Steering::Screw => {
                let qb = if flip { qneg(b.q) } else { b.q };
                // relative motion a^-1 b: rotation qa* qb, translation R_a^T (tb - ta)
                let qr = qmul(qconj(a.q), qb);
                let tr = rotate(qconj(a.q), sub(b.t, a.t));
                let v = [qr[1], qr[2], qr[3]];
                let s = norm(v);
                // qr[0] = qa . qb >= 0 after the sign rule (up to rounding)
                let h = s.atan2(qr[0]);
                let theta = 2.0 * h;
                if !(theta.abs() >= SMALL_THETA) {
                    return Path64::Line { a: a.t, b: b.t };
                }
                let l = scale(v, 1.0 / s);
                let d = dot(tr, l);
                let tp = sub(tr, scale(l, d));
                // foot of the axis: p = (t_perp + cot(h) l x t_perp) / 2
                let p = scale(add(tp, scale(cross(l, tp), h.cos() / h.sin())), 0.5);
                Path64::Helix {
                    ta: a.t,
                    qa: a.q,
                    l,
                    p,
                    theta,
                    d,
                }
            }
        }
    }

    /// The translation at `s`.
    pub fn at(&self, s: f64) -> V3 {
        match *self {
            Path64::Line { a, b } => add(scale(a, 1.0 - s), scale(b, s)),
            Path64::Helix {
                ta,
                qa,
                l,
                p,
                theta,
                d,
            } => {
                let phi = s * theta;
                // p - R(phi) p by Rodrigues for p perpendicular to l, grouped as
                // (1 - cos phi) p - sin phi (l x p) with 1 - cos phi = 2 sin^2(phi/2):
                // no cancellation when |p| is large (small theta)
                let omc = 2.0 * (0.5 * phi).sin().powi(2);
                let local = add(
                    sub(scale(p, omc), scale(cross(l, p), phi.sin())),
                    scale(l, s * d),
                );
                add(ta, rotate(qa, local))
            }
        }
    }

    /// The arc length of the translation's path.
    pub fn length(&self) -> f64 {
        match *self {
            Path64::Line { a, b } => dist(a, b),
            Path64::Helix { p, theta, d, .. } => (norm(p) * theta).hypot(d),
        }
    }

    /// `true` for a helix (the bounds tolerance between nodes differs).
    pub fn is_helix(&self) -> bool {
        matches!(self, Path64::Helix { .. })
    }
}

// ---------------------------------------------------------------------------
// The problem, in f64
// ---------------------------------------------------------------------------

/// What the checker needs of a problem and configuration, in `f64` (the
/// values the planner was given, converted exactly).
#[derive(Clone, Debug)]
pub struct Spec {
    pub bounds_min: V3,
    pub bounds_max: V3,
    /// Start as given (normalised here).
    pub start: P64,
    /// Goal as given (normalised here).
    pub goal: P64,
    pub tol_translation: f64,
    pub tol_rotation: f64,
    pub spheres: Vec<(V3, f64)>,
    /// Half-spaces `(n, d)` that every pose must keep strictly inside,
    /// `n . t < d` (none from [`Spec::new`]: a test with another world adds
    /// its own).
    pub half_spaces: Vec<(V3, f64)>,
    /// The chaser's body spheres `(offset in the body frame, radius)`; none:
    /// a point (none from [`Spec::new`]: see [`Spec::with_body`]).
    pub body: Vec<(V3, f64)>,
    /// Keep-out ellipsoids `(centre, semi-axes, orientation)` that every body
    /// sphere must clear.
    pub ellipsoids: Vec<(V3, V3, Q4)>,
    pub w_t: f64,
    pub w_r: f64,
    pub edge_resolution: f64,
    pub steering: Steering,
    /// Machine epsilon of the precision the planner ran in.
    pub eps: f64,
    /// The docking corridor (none from [`Spec::new`]: see
    /// [`Spec::with_constraints`]).
    pub approach: Option<Approach64>,
    /// Keep-in cones `(body_axis, target, half_angle)`.
    pub keep_in: Vec<(V3, V3, f64)>,
    /// Keep-out cones `(body_axis, direction, half_angle)`.
    pub keep_out_cones: Vec<(V3, V3, f64)>,
}

/// A docking corridor in `f64` (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Approach64 {
    pub port: V3,
    pub axis: V3,
    pub half_angle: f64,
    pub radius: f64,
    pub body_point: V3,
    /// `(body_axis, half_angle)`.
    pub alignment: Option<(V3, f64)>,
}

/// Longest rotation (rad) between two samples of an edge when the spec has
/// attitude constraints.
pub const ROTATION_SPACING: f64 = 1e-3;

/// `a` scaled to unit length.
pub fn unit(a: V3) -> V3 {
    scale(a, 1.0 / norm(a))
}

/// The angle (rad) between two non-zero vectors: `acos` of the dot product
/// of their unit vectors, clamped to `[-1, 1]` against rounding.
pub fn angle_between(a: V3, b: V3) -> f64 {
    dot(unit(a), unit(b)).clamp(-1.0, 1.0).acos()
}

/// How far (rad) each constraint kind is from being violated at one pose;
/// `INFINITY` where the kind is absent or (corridor, alignment) the docking
/// point is beyond the corridor's radius. Negative: violated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margins64 {
    pub corridor: f64,
    pub alignment: f64,
    pub keep_in: f64,
    pub keep_out: f64,
}

impl Default for Margins64 {
    fn default() -> Self {
        Self::NONE
    }
}

impl Margins64 {
    pub const NONE: Self = Self {
        corridor: f64::INFINITY,
        alignment: f64::INFINITY,
        keep_in: f64::INFINITY,
        keep_out: f64::INFINITY,
    };

    fn min(self, o: Self) -> Self {
        Self {
            corridor: self.corridor.min(o.corridor),
            alignment: self.alignment.min(o.alignment),
            keep_in: self.keep_in.min(o.keep_in),
            keep_out: self.keep_out.min(o.keep_out),
        }
    }
}

/// The constraint margins of the pose `(t, q)` (`q` unit), from the
/// definitions of the module docs. A keep-in target at the chaser's origin
/// has no direction: margin `-INFINITY`.
pub fn margins_at(spec: &Spec, t: V3, q: Q4) -> Margins64 {
    let mut m = Margins64::NONE;
    if let Some(a) = &spec.approach {
        let dp = add(t, rotate(q, a.body_point));
        let off = sub(dp, a.port);
        let d = norm(off);
        if d <= a.radius {
            // the apex itself is in the cone
            m.corridor = if d > 0.0 {
                a.half_angle - angle_between(off, a.axis)
            } else {
                a.half_angle
            };
            if let Some((b, h)) = a.alignment {
                m.alignment = h - angle_between(rotate(q, b), scale(a.axis, -1.0));
            }
        }
    }
    for (b, target, h) in &spec.keep_in {
        let los = sub(*target, t);
        let k = if norm(los) > 0.0 {
            h - angle_between(rotate(q, *b), los)
        } else {
            f64::NEG_INFINITY
        };
        m.keep_in = m.keep_in.min(k);
    }
    for (b, dir, h) in &spec.keep_out_cones {
        m.keep_out = m.keep_out.min(angle_between(rotate(q, *b), *dir) - h);
    }
    m
}

fn v<R: Real>(x: dqrrt::Vec3<R>) -> V3 {
    [x.x.to_f64(), x.y.to_f64(), x.z.to_f64()]
}

impl Spec {
    /// From the planner's inputs.
    pub fn new<R: Real>(p: &Problem<'_, R>, c: &Config<R>) -> Self {
        Self {
            bounds_min: v(p.bounds.min),
            bounds_max: v(p.bounds.max),
            start: p64(&p.start),
            goal: p64(&p.goal),
            tol_translation: p.goal_tolerance.translation.to_f64(),
            tol_rotation: p.goal_tolerance.rotation.to_f64(),
            spheres: p
                .keep_out
                .iter()
                .map(|s| (v(s.center), s.radius.to_f64()))
                .collect(),
            half_spaces: Vec::new(),
            body: Vec::new(),
            ellipsoids: Vec::new(),
            w_t: c.w_t.to_f64(),
            w_r: c.w_r.to_f64(),
            edge_resolution: c.edge_resolution.to_f64(),
            steering: c.steering,
            eps: R::EPSILON.to_f64(),
            approach: None,
            keep_in: Vec::new(),
            keep_out_cones: Vec::new(),
        }
    }

    /// This spec with the rendezvous constraints, converted exactly.
    pub fn with_constraints<R: Real>(mut self, c: &dqrrt::Constraints<'_, R>) -> Self {
        self.approach = c.approach.map(|a| Approach64 {
            port: v(a.port),
            axis: v(a.axis),
            half_angle: a.half_angle.to_f64(),
            radius: a.radius.to_f64(),
            body_point: v(a.body_point),
            alignment: a.alignment.map(|l| (v(l.body_axis), l.half_angle.to_f64())),
        });
        self.keep_in = c
            .keep_in
            .iter()
            .map(|k| (v(k.body_axis), v(k.target), k.half_angle.to_f64()))
            .collect();
        self.keep_out_cones = c
            .keep_out
            .iter()
            .map(|k| (v(k.body_axis), v(k.direction), k.half_angle.to_f64()))
            .collect();
        self
    }

    /// `true` when the spec has any rendezvous constraint.
    pub fn has_constraints(&self) -> bool {
        self.approach.is_some() || !self.keep_in.is_empty() || !self.keep_out_cones.is_empty()
    }

    /// This spec with a body (body-frame spheres) and keep-out ellipsoids,
    /// converted exactly.
    pub fn with_body<R: Real>(
        mut self,
        body: &[dqrrt::Sphere<R>],
        ellipsoids: &[dqrrt::Ellipsoid<R>],
    ) -> Self {
        self.body = body
            .iter()
            .map(|s| (v(s.center), s.radius.to_f64()))
            .collect();
        self.ellipsoids = ellipsoids
            .iter()
            .map(|e| {
                let q = e.orientation;
                (
                    v(e.center),
                    v(e.semi_axes),
                    [q.w.to_f64(), q.x.to_f64(), q.y.to_f64(), q.z.to_f64()],
                )
            })
            .collect();
        self
    }

    /// Length of the box's diagonal.
    pub fn diagonal(&self) -> f64 {
        dist(self.bounds_min, self.bounds_max)
    }

    /// How far a fixed (planar) axis may wobble: rounding of the precision
    /// the planner ran in, at the scale of the box (256 ulps of the
    /// diagonal; 4e-3 m for f32, 8e-12 m for f64 in a 100 m box).
    pub fn planar_tol(&self) -> f64 {
        256.0 * self.eps * (1.0 + self.diagonal())
    }

    /// The relative tolerance on the reported cost: 1e-9 in f64; in f32
    /// 64 ulps (7.6e-6), for the rounding of a cost summed in f32 over a few
    /// dozen edges.
    pub fn cost_rel_tol(&self) -> f64 {
        (64.0 * self.eps).max(1e-9)
    }
}

/// What the checker measured on a path that passed.
#[derive(Clone, Copy, Debug, Default)]
pub struct Report {
    /// Number of edges.
    pub edges: usize,
    /// Number of translations tested against the spheres.
    pub samples: usize,
    /// Smallest clearance (m) from any sphere over all samples.
    pub min_clearance: f64,
    /// Largest distance (m) outside the bounds of any sample on a non-fixed
    /// axis (0 when all inside).
    pub max_bounds_excess: f64,
    /// Largest distance (m) of any sample from the plane (planar problems).
    pub max_planar_offset: f64,
    /// The cost recomputed from the definition.
    pub cost: f64,
    /// Relative difference of the reported cost (when one was given).
    pub cost_rel_err: f64,
    /// Largest arc-length spacing between consecutive samples on an edge.
    pub max_spacing: f64,
    /// Smallest margin (rad) of each constraint kind over all samples
    /// (`INFINITY`: absent, or never within the corridor's radius).
    pub margins: Margins64,
}

/// What to check besides the edges.
#[derive(Clone, Copy, Debug)]
pub struct Expect {
    /// The reported cost to compare with the recomputed one.
    pub cost: Option<f64>,
    /// Check that the last pose is in the goal region.
    pub reaches_goal: bool,
}

impl Default for Expect {
    fn default() -> Self {
        Self {
            cost: None,
            reaches_goal: true,
        }
    }
}

/// Checks a path (poses in the planner's precision). `Err` names the first
/// violation.
pub fn check_path<R: Real>(
    spec: &Spec,
    path: &[Pose<R>],
    expect: Expect,
) -> Result<Report, String> {
    let first = path.first().ok_or("empty path")?;
    for (i, p) in path.iter().enumerate() {
        if !p.is_finite() {
            return Err(format!("pose {i} is not finite: {p:?}"));
        }
        let q = p.rotation;
        let n = qnorm([q.w.to_f64(), q.x.to_f64(), q.y.to_f64(), q.z.to_f64()]);
        if !((n - 1.0).abs() <= 16.0 * spec.eps) {
            return Err(format!("pose {i}: |q| = {n}, not unit"));
        }
    }
    let ps: Vec<P64> = path.iter().map(p64).collect();
    let angle_slack = 64.0 * spec.eps;

    // first pose = start: the same translation bits, the same rotation
    let f = p64(first);
    if f.t != spec.start.t {
        return Err(format!(
            "first pose {:?} is not the start {:?}",
            f.t, spec.start.t
        ));
    }
    let a0 = 2.0 * half_angle(f.q, spec.start.q);
    if !(a0 <= angle_slack) {
        return Err(format!("first pose rotation is {a0} rad from the start's"));
    }

    // last pose in the goal region
    if expect.reaches_goal {
        let l = ps[ps.len() - 1];
        let dt = dist(l.t, spec.goal.t);
        let t_slack = 16.0 * spec.eps * (1.0 + norm(spec.goal.t));
        if !(dt <= spec.tol_translation + t_slack) {
            return Err(format!(
                "last pose is {dt} m from the goal (tolerance {})",
                spec.tol_translation
            ));
        }
        // full angle from the definition 2 acos(|q . q_g|), via acos here
        let c = qdot(l.q, spec.goal.q).abs().min(1.0);
        let full = 2.0 * c.acos();
        // acos near 1 is inaccurate by up to sqrt(2 eps64) ~ 2e-8 rad: allow that too
        let acos_err = 2.0 * (2.0 * f64::EPSILON).sqrt();
        if !(full <= spec.tol_rotation + angle_slack + acos_err) {
            return Err(format!(
                "last pose is {full} rad from the goal rotation (tolerance {})",
                spec.tol_rotation
            ));
        }
    }

    let res = spec.edge_resolution;
    let spacing_limit = res / 10.0;
    let planar_tol = spec.planar_tol();
    let mut rep = Report {
        edges: path.len() - 1,
        min_clearance: f64::INFINITY,
        margins: Margins64::NONE,
        ..Report::default()
    };
    let constrained = spec.has_constraints();

    // every pose (node) inside the bounds: exact on free axes
    for (i, p) in ps.iter().enumerate() {
        for k in 0..3 {
            let (lo, hi, x) = (spec.bounds_min[k], spec.bounds_max[k], p.t[k]);
            if lo == hi {
                if !((x - lo).abs() <= planar_tol) {
                    return Err(format!(
                        "pose {i} is {} m off the plane (axis {k})",
                        (x - lo).abs()
                    ));
                }
            } else if !(x >= lo && x <= hi) {
                return Err(format!("pose {i} is outside the bounds on axis {k}: {x}"));
            }
        }
    }

    let mut cost = 0.0;
    for (e, w) in path.windows(2).enumerate() {
        let (a, b) = (&ps[e], &ps[e + 1]);
        cost += metric(spec.w_t, spec.w_r, a, b);
        let flip = w[0].rotation.dot(w[1].rotation) < R::ZERO;
        let edge = Path64::new(spec.steering, a, b, flip);
        let len = edge.length();
        if !len.is_finite() {
            return Err(format!("edge {e}: arc length {len}"));
        }
        // self-check of the rebuilt edge: it must end at b
        let end = edge.at(1.0);
        let scale_ab = 1.0 + norm(a.t) + norm(b.t);
        if !(dist(end, b.t) <= 1e-9 * scale_ab) {
            return Err(format!(
                "edge {e}: the rebuilt edge ends {} m from its end node (checker bug?)",
                dist(end, b.t)
            ));
        }
        // a body point at `rho` from the origin moves up to `theta rho` more
        let mut rho_max = spec.body.iter().fold(0.0f64, |m, (c, _)| m.max(norm(*c)));
        if let Some(ap) = &spec.approach {
            rho_max = rho_max.max(norm(ap.body_point));
        }
        let theta = 2.0 * half_angle(a.q, b.q);
        let mut n_f = ((len + theta * rho_max) / spacing_limit).ceil().max(1.0);
        if constrained {
            n_f = n_f.max((theta / ROTATION_SPACING).ceil());
        }
        if !(n_f <= 1e8) {
            return Err(format!(
                "edge {e}: arc length {len} would need {n_f} samples"
            ));
        }
        let n = n_f as usize;
        rep.max_spacing = rep.max_spacing.max(len / n_f);
        let free_tol = if edge.is_helix() {
            res / 2.0
        } else {
            4.0 * f64::EPSILON * scale_ab
        };
        for k in 0..=n {
            let s = k as f64 / n_f;
            let x = edge.at(s);
            rep.samples += 1;
            // the body spheres' centres at this sample (a point: the origin)
            let q = rotation_at(a.q, b.q, flip, s);
            let point = [([0.0; 3], 0.0)];
            let body: &[(V3, f64)] = if spec.body.is_empty() {
                &point
            } else {
                &spec.body
            };
            for (bi, (off, rho)) in body.iter().enumerate() {
                let w = add(x, rotate(q, *off));
                for (si, (c, r)) in spec.spheres.iter().enumerate() {
                    let cl = dist(w, *c) - r - rho;
                    if cl < rep.min_clearance {
                        rep.min_clearance = cl;
                    }
                    if !(cl > 0.0) {
                        return Err(format!(
                            "edge {e} at s = {s}: body sphere {bi} at {w:?} meets sphere {si} (clearance {cl})"
                        ));
                    }
                }
                for (ei, (c, semi, o)) in spec.ellipsoids.iter().enumerate() {
                    let cl = ellipsoid_distance(w, *c, *semi, *o) - rho;
                    rep.min_clearance = rep.min_clearance.min(cl);
                    if !(cl > 0.0) {
                        return Err(format!(
                            "edge {e} at s = {s}: body sphere {bi} at {w:?} meets ellipsoid {ei} (clearance {cl})"
                        ));
                    }
                }
            }
            if constrained {
                let m = margins_at(spec, x, q);
                rep.margins = rep.margins.min(m);
                for (kind, v) in [
                    ("the corridor", m.corridor),
                    ("the alignment", m.alignment),
                    ("a keep-in cone", m.keep_in),
                    ("a keep-out cone", m.keep_out),
                ] {
                    if !(v >= -angle_slack) {
                        return Err(format!(
                            "edge {e} at s = {s}: the pose at {x:?} violates {kind} (margin {v} rad)"
                        ));
                    }
                }
            }
            for (hi, (n, d)) in spec.half_spaces.iter().enumerate() {
                let cl = (d - dot(*n, x)) / norm(*n);
                rep.min_clearance = rep.min_clearance.min(cl);
                if !(cl > 0.0) {
                    return Err(format!(
                        "edge {e} at s = {s}: {x:?} is outside half-space {hi} (clearance {cl})"
                    ));
                }
            }
            for (ax, &xv) in x.iter().enumerate() {
                let (lo, hi) = (spec.bounds_min[ax], spec.bounds_max[ax]);
                if lo == hi {
                    let off = (xv - lo).abs();
                    rep.max_planar_offset = rep.max_planar_offset.max(off);
                    if !(off <= planar_tol) {
                        return Err(format!(
                            "edge {e} at s = {s}: {off} m off the plane (axis {ax}, tolerance {planar_tol})"
                        ));
                    }
                } else {
                    let out = (lo - xv).max(xv - hi).max(0.0);
                    rep.max_bounds_excess = rep.max_bounds_excess.max(out);
                    if !(out <= free_tol) {
                        return Err(format!(
                            "edge {e} at s = {s}: {out} m outside the bounds on axis {ax} (tolerance {free_tol})"
                        ));
                    }
                }
            }
        }
    }
    if spec.spheres.is_empty() && spec.half_spaces.is_empty() && spec.ellipsoids.is_empty() {
        rep.min_clearance = f64::INFINITY;
    }
    rep.cost = cost;
    if let Some(reported) = expect.cost {
        let err = (reported - cost).abs() / cost.abs().max(1.0);
        rep.cost_rel_err = err;
        if !(err <= spec.cost_rel_tol()) {
            return Err(format!(
                "reported cost {reported} != sum of the metric over the edges {cost} (relative {err:e})"
            ));
        }
    }
    Ok(rep)
}

// ---------------------------------------------------------------------------
// Tree consistency
// ---------------------------------------------------------------------------

/// Checks the tree a planner exposes: node 0 is the root (no parent, cost 0),
/// every other node has a parent among the live nodes, no cycles, every node
/// reaches the root, and each cost equals the parent's cost plus the metric
/// of the edge, recomputed here (relative tolerance `rel_tol` of the cost).
/// Returns the depth (nodes from the root, both included) of every node.
pub fn check_tree<R: Real>(
    nodes: &[Node<R>],
    w_t: f64,
    w_r: f64,
    rel_tol: f64,
) -> Result<Vec<u32>, String> {
    check_tree_by(nodes, rel_tol, |a, b| metric(w_t, w_r, &p64(a), &p64(b)))
}

/// [`check_tree`] with the motion cost ([`motion_edge_cost`]) as the edge
/// cost.
pub fn check_tree_motion<R: Real>(
    nodes: &[Node<R>],
    steering: Steering,
    w_t: f64,
    w_r: f64,
    rel_tol: f64,
) -> Result<Vec<u32>, String> {
    check_tree_by(nodes, rel_tol, |a, b| {
        motion_edge_cost(steering, w_t, w_r, a, b)
    })
}

/// [`check_tree`] with the edge cost `edge(parent pose, child pose)`.
pub fn check_tree_by<R: Real>(
    nodes: &[Node<R>],
    rel_tol: f64,
    edge: impl Fn(&Pose<R>, &Pose<R>) -> f64,
) -> Result<Vec<u32>, String> {
    let n = nodes.len();
    let root = nodes.first().ok_or("no root")?;
    if root.parent().is_some() {
        return Err("the root has a parent".into());
    }
    if root.cost() != R::ZERO {
        return Err(format!("the root's cost is {}", root.cost()));
    }
    for (i, x) in nodes.iter().enumerate().skip(1) {
        let p = x.parent().ok_or(format!("node {i} has no parent"))? as usize;
        if p >= n {
            return Err(format!("node {i}: parent {p} is not a live node (len {n})"));
        }
        if p == i {
            return Err(format!("node {i} is its own parent"));
        }
        let want = nodes[p].cost().to_f64() + edge(nodes[p].pose(), x.pose());
        let got = x.cost().to_f64();
        if !((got - want).abs() <= rel_tol * want.max(1.0)) {
            return Err(format!(
                "node {i}: cost {got} != parent {p}'s cost {} + edge {} = {want} (diff {:e})",
                nodes[p].cost(),
                want - nodes[p].cost().to_f64(),
                got - want
            ));
        }
    }
    // depths by walking up with memoisation; a walk longer than n is a cycle
    let mut depth = vec![0u32; n];
    depth[0] = 1;
    let mut stack = Vec::new();
    for i in 1..n {
        let mut c = i;
        while depth[c] == 0 {
            stack.push(c);
            if stack.len() > n {
                return Err(format!("cycle through node {i}"));
            }
            c = nodes[c].parent().map_or(0, |p| p as usize);
            if stack.contains(&c) {
                return Err(format!("cycle through node {c}"));
            }
        }
        let mut d = depth[c];
        while let Some(x) = stack.pop() {
            d += 1;
            depth[x] = d;
        }
    }
    Ok(depth)
}

// ---------------------------------------------------------------------------
// Running the planner (test scaffolding)
// ---------------------------------------------------------------------------

/// What a run produced.
#[derive(Clone, Debug)]
pub struct Outcome<R> {
    pub progress: Progress<R>,
    pub cost: Option<R>,
    pub first_solution_iteration: Option<u32>,
    pub path: Vec<Pose<R>>,
    pub tree: Vec<Node<R>>,
}

/// Plans `iterations` iterations with the linear index and copies out the
/// path and the tree.
pub fn plan<R: Real>(
    problem: Problem<'_, R>,
    config: Config<R>,
    capacity: usize,
    iterations: u32,
) -> Result<Outcome<R>, ConfigError> {
    let mut nodes = vec![Node::<R>::EMPTY; capacity];
    let mut planner: Planner<'_, R> = Planner::new(problem, config, &mut nodes, dqrrt::Linear)?;
    let progress = planner.run(iterations);
    let path = match planner.path_len() {
        Some(n) => {
            let mut out = vec![Pose::IDENTITY; n];
            match planner.path(&mut out) {
                Ok(w) => out.truncate(w),
                Err(_) => out.clear(),
            }
            out
        }
        None => Vec::new(),
    };
    Ok(Outcome {
        progress,
        cost: planner.best_cost(),
        first_solution_iteration: planner.first_solution_iteration(),
        path,
        tree: planner.nodes().to_vec(),
    })
}
