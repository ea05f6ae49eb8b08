//! Rendezvous constraints on attitude and approach (a docking corridor with
//! an alignment cone, keep-in cones on points, keep-out cones on fixed
//! directions), as a world that wraps any other world
//! ([`ConstrainedWorld`]): a pose or edge is allowed when the inner world
//! allows it and every constraint holds along the whole continuous motion.
//!
//! # The constraints
//! With `t` the translation, `R(q)` the rotation (body to world, Hamilton,
//! `[w, x, y, z]`), the chaser's docking point is `p = t + R(q) body_point`
//! and `w = p - port`.
//! - **Corridor** ([`Approach`]): while `|w| <= radius`, the angle between
//!   `w` and the port's outward `axis` is at most `half_angle` (a cone with
//!   its apex at the port). Outside the radius it does not apply.
//! - **Alignment** ([`Alignment`]): while `|w| <= radius`, the angle between
//!   `R(q) body_axis` and `-axis` is at most its `half_angle`.
//! - **Keep-in** ([`KeepIn`]): the angle between `R(q) body_axis` and
//!   `target - t` is at most `half_angle` (a camera on the target).
//! - **Keep-out cone** ([`KeepOutCone`]): the angle between `R(q)
//!   body_axis` and the fixed `direction` is at least `half_angle` (a star
//!   tracker and the Sun).
//!
//! Every axis and direction is **normalised** where it is used; a zero,
//! non-finite or un-normalisable one is refused by [`World::validate`], as
//! is a half-angle outside the open interval `(0, pi)`, a non-positive or
//! non-finite radius, and more than [`MAX_CONES`] keep-in or keep-out
//! cones (the bound on the work of one edge). A pose is valid
//! ([`World::is_valid`], the test of the start and goal) when the inner
//! world says so and every constraint holds, boundaries included; a start
//! or goal that breaks one is refused with the constraint named
//! ([`ConfigError::StartViolatesConstraint`]). That the port lies in a
//! keep-out zone of the inner world is *not* refused: the port is on the
//! target's surface, usually inside its keep-out sphere, and whether the
//! goal (a stand-off in front of it) is reachable is decided by the goal's
//! own validity, which is checked. Nothing else about an impossible goal
//! region is cheap and sound to decide, so nothing else is refused.
//!
//! # Cones on fixed directions: exact along the edge
//! Both steerings turn the attitude along the shortest SLERP at a constant
//! rate (the rotation part of ScLERP is SLERP), so at edge parameter `s`
//! the rotation is `q(phi) = q0 cos(phi) + q_perp sin(phi)`, `phi = s
//! Omega`, `Omega` the half angle. For a body axis `b` and a fixed world
//! direction `d` (both unit), with `v` the vector part of `q`,
//! `R(q) b = (w^2 - |v|^2) b + 2 (v . b) v + 2 w (v x b)`, so
//! `d . R(q) b - cos(theta) |q|^2 = q^T M q` with
//! `M = [[d.b - cos, (b x d)^T], [b x d, b d^T + d b^T - (d.b + cos) I]]`
//! (tested against the rotation on random poses). The form is homogeneous
//! (the sign of `q` and its rounding off unit do not change its sign).
//! Along the SLERP, `f(phi) = a cos^2 + 2 b cos sin + g sin^2 =
//! (a + g)/2 + ((a - g)/2) cos 2phi + b sin 2phi` with `a = q0^T M q0`,
//! `b = q0^T M q_perp`, `g = q_perp^T M q_perp`: a sinusoid in `2 phi` whose
//! maximum over an interval is at an end or at its single stationary
//! maximum, `m + rho` with `rho = sqrt(((a - g)/2)^2 + b^2)`, when that lies
//! inside. A keep-out cone holds on the edge when the maximum of `f` is
//! negative; the alignment cone (a keep-in on the fixed `-axis`) when the
//! maximum of `-f` is. No sampling.
//!
//! Rounding: the decision is made on the computed maximum plus a slack, so
//! it never accepts an edge the exact maximum rejects. The ends are
//! evaluated directly (a short sum: slack `64 eps`); the stationary value
//! goes through `q_perp = (q1 - (q0.q1) q0) / sin(Omega)`, whose rounding
//! grows as `eps / sin(Omega)`, so it carries `64 eps (2 + 1 / sin Omega)`.
//! "Is the stationary point inside" is decided with room (an extra `m +
//! rho`, the sinusoid's global maximum, is never too small). Below
//! `Omega = 1/32` the chord bound is used instead: on a great circle `f` is
//! a sinusoid of amplitude at most 1 in `2 phi` (it spans at most
//! `[-1 - cos, 1 - cos]`), so `|f''| <= 4` and `f` exceeds the larger end
//! by at most `Omega^2 / 2` (at most `5e-4`). At a relative rotation within
//! `64 eps` of a half turn both arcs must pass (the steering's sign choice
//! is a rounded comparison there). The tests compare the check with fine
//! sampling of the edges' actual poses in `f64` and `f32`, near-tangent
//! edges included.
//!
//! # Translation-dependent constraints: a Lipschitz bisection
//! Along an edge the translation moves at constant speed along a path of
//! length `L_t` and the attitude turns at a constant rate by `theta` (full
//! angle), so between parameters `s1 < s2`:
//! - the docking point moves at most `(L_t + theta |body_point|) (s2 - s1)`
//!   (velocity `v + omega x r`, as for a body sphere);
//! - a body axis turns by at most `theta (s2 - s1)`, and the direction of
//!   `target - t` by at most `L_t (s2 - s1) / D`, where `D = (|target -
//!   t0| + |target - t1| - L_t) / 2` bounds `|target - t|` below on the
//!   whole edge (each point is within `s L_t` of the start and `(1 - s)
//!   L_t` of the end). The angle between two directions is a metric, so the
//!   keep-in angle changes by at most `(theta + L_t / D) (s2 - s1)`. An edge
//!   with `D <= 0` is refused.
//!
//! The keep-in margin `half_angle - angle` and, for the corridor, a lower
//! bound of the docking point's distance to the forbidden set `F = {|w| <=
//! radius, angle(w, axis) > half_angle}`, `max(|w| - radius, |w|
//! sin(min(half_angle - alpha, pi/2)))`, are then proven positive on the
//! whole edge by bisection ([`lipschitz::positive_on_unit`]): a piece whose
//! end margins add up to more than what the edge can move along it holds,
//! others are halved, at most [`lipschitz::MAX_EVALS`] evaluations per
//! constraint and edge (then the edge is refused). Each evaluated margin is
//! reduced by the rounding slack of its inputs (`64 eps` relative to the
//! coordinates, and to the ratio of the coordinates to `|target - t|` for
//! an angle).
//!
//! The alignment cone applies only within the radius. The docking point
//! is at least `d0 - k s` and `d1 - k (1 - s)` from the port (`k` its
//! path-length bound), so it can be within `radius` only for `s` in
//! `[(d0 - r)/k, 1 - (d1 - r)/k]` (with `r` padded by the slack); the
//! closed form is applied on exactly that part of the SLERP (the rotation
//! angle is linear in `s`). An edge whose whole range is outside skips the
//! corridor and the alignment.
//!
//! # Bounded work
//! One edge costs the inner world's check, one closed form per keep-out
//! cone and for the alignment (a 4x4 form, a few `sin`/`cos`, an `atan2`),
//! and at most `MAX_EVALS` poses for the corridor and for each keep-in
//! cone: with `MAX_CONES = 16`, at most `17 * 512` poses. No loop is
//! unbounded, nothing allocates or recurses.
//!
//! # Sampling
//! See [`guide`](self::guide) for why the planner's asymptotic argument
//! survives the guided samples.

mod cone;
mod guide;
pub(crate) mod lipschitz;

pub use crate::error::Constraint;
pub use guide::{GUIDE_ATTITUDE, GUIDE_CORRIDOR, KEEP_OUT_TRIES};

use super::{Clearance, EdgeQuery, Limits, Scope, World};
use crate::error::ConfigError;
use crate::math::dual_quat::Pose;
use crate::math::quat::Quat;
use crate::math::real::Real;
use crate::math::slack;
use crate::math::vec3::Vec3;
use crate::rng::Rng;
use crate::space::Edge;
use cone::Form;

/// The most keep-in cones, and the most keep-out cones, one world may hold.
pub const MAX_CONES: usize = 16;

/// A docking corridor, optionally with an alignment cone (see the module
/// docs).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Approach<R> {
    /// The docking port point (scenario frame, m).
    pub port: Vec3<R>,
    /// The port's outward axis (normalised where used).
    pub axis: Vec3<R>,
    /// The corridor cone's half-angle (rad), apex at the port, in `(0, pi)`.
    pub half_angle: R,
    /// The corridor (and alignment) apply while the docking point is within
    /// this distance (m) of the port.
    pub radius: R,
    /// The chaser's docking point (body frame, m).
    pub body_point: Vec3<R>,
    /// The attitude the chaser must hold within the radius.
    pub alignment: Option<Alignment<R>>,
}

/// Within the approach radius, `angle(R(q) body_axis, -axis) <= half_angle`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Alignment<R> {
    /// The chaser's docking axis (body frame; normalised where used).
    pub body_axis: Vec3<R>,
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: R,
}

/// `angle(R(q) body_axis, target - t) <= half_angle`: a body axis kept on a
/// point (a camera on the target's centre).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct KeepIn<R> {
    /// The body axis (body frame; normalised where used).
    pub body_axis: Vec3<R>,
    /// The point it must see (scenario frame, m).
    pub target: Vec3<R>,
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: R,
}

/// `angle(R(q) body_axis, direction) >= half_angle`: a body axis kept away
/// from a fixed direction (a star tracker from the Sun).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct KeepOutCone<R> {
    /// The body axis (body frame; normalised where used).
    pub body_axis: Vec3<R>,
    /// The direction to stay away from (scenario frame; normalised where
    /// used).
    pub direction: Vec3<R>,
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: R,
}

/// The constraints of one problem (borrowed cones; none by default).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Constraints<'a, R> {
    /// The docking corridor.
    pub approach: Option<Approach<R>>,
    /// Keep-in cones (at most [`MAX_CONES`]).
    pub keep_in: &'a [KeepIn<R>],
    /// Keep-out cones (at most [`MAX_CONES`]).
    pub keep_out: &'a [KeepOutCone<R>],
}

/// Per-constraint margins (rad) of a pose or a sampled path, for reporting:
/// positive means satisfied, [`Real::INFINITY`] means the constraint does
/// not apply there (the corridor and alignment outside the radius, or no
/// approach).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Margins<R> {
    /// `half_angle - angle(w, axis)` while the docking point is within the
    /// radius.
    pub corridor: R,
    /// `half_angle - angle(R(q) body_axis, -axis)` while within the radius.
    pub alignment: R,
    keep_in: [R; MAX_CONES],
    keep_out: [R; MAX_CONES],
    n_in: u8,
    n_out: u8,
}

impl<R: Real> Margins<R> {
    /// The margin of each keep-in cone, in order.
    pub fn keep_in(&self) -> &[R] {
        self.keep_in.get(..self.n_in as usize).unwrap_or(&[])
    }

    /// The margin of each keep-out cone, in order.
    pub fn keep_out(&self) -> &[R] {
        self.keep_out.get(..self.n_out as usize).unwrap_or(&[])
    }

    /// The smaller of the two in every entry (the margins of a path are the
    /// minimum over its poses).
    pub fn min(mut self, other: &Self) -> Self {
        self.corridor = self.corridor.min(other.corridor);
        self.alignment = self.alignment.min(other.alignment);
        for (a, b) in self.keep_in.iter_mut().zip(other.keep_in) {
            *a = a.min(b);
        }
        for (a, b) in self.keep_out.iter_mut().zip(other.keep_out) {
            *a = a.min(b);
        }
        self
    }

    /// The smallest margin of all (infinite with no constraint).
    pub fn worst(&self) -> R {
        let mut m = self.corridor.min(self.alignment);
        for &x in self.keep_in().iter().chain(self.keep_out()) {
            m = m.min(x);
        }
        m
    }
}

/// The angle between two non-zero vectors, accurate near 0 and pi.
#[inline]
fn angle<R: Real>(a: Vec3<R>, b: Vec3<R>) -> R {
    a.cross(b).norm().atan2(a.dot(b))
}

/// `v` normalised, or `None` (refused by validation).
#[inline]
fn unit<R: Real>(v: Vec3<R>) -> Option<Vec3<R>> {
    v.try_normalize()
}

/// `true` for a half-angle in `(0, pi)`.
#[inline]
fn half_angle_ok<R: Real>(a: R) -> bool {
    a > R::ZERO && a < R::PI
}

/// A world whose poses and edges must also satisfy [`Constraints`]; the
/// inner world ([`SphereWorld`](super::SphereWorld),
/// [`BodyWorld`](super::BodyWorld), ...) keeps its own zones.
#[derive(Clone, Copy, Debug)]
pub struct ConstrainedWorld<'a, R, W> {
    inner: W,
    constraints: Constraints<'a, R>,
}

impl<'a, R: Real, W: World<R>> ConstrainedWorld<'a, R, W> {
    /// `inner` with `constraints` ([`World::validate`] checks them).
    pub fn new(inner: W, constraints: Constraints<'a, R>) -> Self {
        Self { inner, constraints }
    }

    /// The wrapped world.
    pub fn inner(&self) -> &W {
        &self.inner
    }

    /// The constraints.
    pub fn constraints(&self) -> &Constraints<'a, R> {
        &self.constraints
    }

    /// `true` when there is no constraint at all (then every answer is the
    /// inner world's).
    fn is_empty(&self) -> bool {
        self.constraints.approach.is_none()
            && self.constraints.keep_in.is_empty()
            && self.constraints.keep_out.is_empty()
    }

    /// Checks the constraints' numbers (the module docs list them).
    pub fn validate_constraints(&self) -> Result<(), ConfigError> {
        let c = &self.constraints;
        if let Some(a) = &c.approach {
            if !(a.port.is_finite()
                && a.body_point.is_finite()
                && unit(a.axis).is_some()
                && half_angle_ok(a.half_angle)
                && a.radius > R::ZERO
                && a.radius.is_finite())
            {
                return Err(ConfigError::ApproachInvalid);
            }
            if let Some(al) = &a.alignment
                && !(unit(al.body_axis).is_some() && half_angle_ok(al.half_angle))
            {
                return Err(ConfigError::AlignmentInvalid);
            }
        }
        if c.keep_in.len() > MAX_CONES
            || !c.keep_in.iter().all(|k| {
                unit(k.body_axis).is_some() && k.target.is_finite() && half_angle_ok(k.half_angle)
            })
        {
            return Err(ConfigError::KeepInInvalid);
        }
        if c.keep_out.len() > MAX_CONES
            || !c.keep_out.iter().all(|k| {
                unit(k.body_axis).is_some()
                    && unit(k.direction).is_some()
                    && half_angle_ok(k.half_angle)
            })
        {
            return Err(ConfigError::KeepOutConeInvalid);
        }
        Ok(())
    }

    /// The margins of every constraint at `pose` (see [`Margins`]).
    pub fn margins(&self, pose: &Pose<R>) -> Margins<R> {
        let c = &self.constraints;
        let mut m = Margins {
            corridor: R::INFINITY,
            alignment: R::INFINITY,
            keep_in: [R::INFINITY; MAX_CONES],
            keep_out: [R::INFINITY; MAX_CONES],
            n_in: c.keep_in.len().min(MAX_CONES) as u8,
            n_out: c.keep_out.len().min(MAX_CONES) as u8,
        };
        let q = pose.rotation;
        if let Some(a) = &c.approach
            && let Some(axis) = unit(a.axis)
        {
            let w = pose.translation + q.rotate(a.body_point) - a.port;
            if w.norm() <= a.radius {
                m.corridor = a.half_angle - angle(w, axis);
                if let Some(al) = &a.alignment {
                    m.alignment = al.half_angle - angle(q.rotate(al.body_axis), -axis);
                }
            }
        }
        for (slot, k) in m.keep_in.iter_mut().zip(c.keep_in) {
            let v = k.target - pose.translation;
            // at the target itself there is no direction to see it in
            *slot = if v.norm_squared() > R::ZERO {
                k.half_angle - angle(q.rotate(k.body_axis), v)
            } else {
                -R::INFINITY
            };
        }
        for (slot, k) in m.keep_out.iter_mut().zip(c.keep_out) {
            *slot = angle(q.rotate(k.body_axis), k.direction) - k.half_angle;
        }
        m
    }

    /// The margins along the edge `from -> to` sampled at `samples + 1`
    /// evenly spaced poses (ends included): a report, not a proof.
    pub fn edge_margins(
        &self,
        steering: crate::space::Steering,
        from: &Pose<R>,
        to: &Pose<R>,
        samples: u32,
    ) -> Margins<R> {
        let e = Edge::new(steering, from, to);
        let n = samples.max(1);
        let mut m = self.margins(from);
        for i in 1..=n {
            m = m.min(&self.margins(&e.at(R::from_u32(i) / R::from_u32(n))));
        }
        m
    }

    /// The first constraint `pose` breaks (boundaries allowed), in the order
    /// corridor, alignment, keep-in, keep-out.
    pub fn violated(&self, pose: &Pose<R>) -> Option<Constraint> {
        let m = self.margins(pose);
        if m.corridor < R::ZERO || m.corridor.is_nan() {
            return Some(Constraint::Corridor);
        }
        if m.alignment < R::ZERO || m.alignment.is_nan() {
            return Some(Constraint::Alignment);
        }
        if let Some(i) = m.keep_in().iter().position(|x| !(*x >= R::ZERO)) {
            return Some(Constraint::KeepIn(i as u16));
        }
        if let Some(i) = m.keep_out().iter().position(|x| !(*x >= R::ZERO)) {
            return Some(Constraint::KeepOut(i as u16));
        }
        None
    }

    /// The docking point's offset from the port, its rounding slack (m) and
    /// the unit axis.
    #[inline]
    fn dock(&self, a: &Approach<R>, pose: &Pose<R>) -> (Vec3<R>, R) {
        let w = pose.translation + pose.rotation.rotate(a.body_point) - a.port;
        let scale = abs_sum(pose.translation) + abs_sum(a.port) + a.body_point.norm() + a.radius;
        (w, slack::rel::<R>() * scale)
    }

    /// The corridor's distance margin of the module docs (a lower bound of
    /// the distance to the forbidden set), less its slack.
    #[inline]
    fn corridor_margin(&self, a: &Approach<R>, axis: Vec3<R>, pose: &Pose<R>) -> R {
        let (w, sl) = self.dock(a, pose);
        let d = w.norm();
        let out = d - a.radius;
        let ang = (a.half_angle - angle(w, axis)).min(R::FRAC_PI_2);
        let inside = if d > R::ZERO { d * ang.sin() } else { R::ZERO };
        out.max(inside) - sl
    }

    /// A keep-in cone's angle margin less its slack, and `|target - t|`.
    #[inline]
    fn keep_in_margin(&self, k: &KeepIn<R>, pose: &Pose<R>) -> (R, R) {
        let v = k.target - pose.translation;
        let n = v.norm();
        let sl = slack::rel::<R>()
            * (R::from_f64(4.0) + (abs_sum(k.target) + abs_sum(pose.translation)) / n);
        let m = k.half_angle - angle(pose.rotation.rotate(k.body_axis), v) - sl;
        (if m.is_nan() { -R::ONE } else { m }, n)
    }

    /// `true` when `pose` clears every constraint strictly (by the rounding
    /// slacks): the test of a new node and an edge's end.
    fn pose_ok(&self, pose: &Pose<R>) -> bool {
        let c = &self.constraints;
        let q = pose.rotation;
        let end_slack = slack::rel::<R>();
        if let Some(a) = &c.approach {
            let Some(axis) = unit(a.axis) else {
                return false;
            };
            let (w, sl) = self.dock(a, pose);
            if w.norm() <= a.radius + sl {
                if !(self.corridor_margin(a, axis, pose) > R::ZERO) {
                    return false;
                }
                if let Some(al) = &a.alignment {
                    let Some(form) = alignment_form(al, axis) else {
                        return false;
                    };
                    if !(form.eval(&q) < -end_slack) {
                        return false;
                    }
                }
            }
        }
        c.keep_in
            .iter()
            .all(|k| self.keep_in_margin(k, pose).0 > R::ZERO)
            && c.keep_out
                .iter()
                .all(|k| keep_out_form(k).is_some_and(|f| f.eval(&q) < -end_slack))
    }

    /// `true` when every constraint holds along the whole edge (module
    /// docs), its end included.
    fn edge_ok(&self, e: &EdgeQuery<'_, R>) -> bool {
        let c = &self.constraints;
        let (q0, q1) = (e.from.rotation, e.to.rotation);
        // the closed forms first: cheap and the likeliest to fail
        if !c.keep_out.iter().all(|k| {
            keep_out_form(k)
                .is_some_and(|f| cone::max_on_slerp(&f, &q0, &q1, R::ZERO, R::ONE) < R::ZERO)
        }) {
            return false;
        }
        if !self.pose_ok(e.to) {
            return false;
        }
        if c.approach.is_none() && c.keep_in.is_empty() {
            return true;
        }
        let motion = Edge::new(e.steering, e.from, e.to);
        let lt = motion.translation_length();
        let theta = motion.angle();
        if let Some(a) = &c.approach
            && !self.approach_ok(a, e, &motion, lt, theta)
        {
            return false;
        }
        c.keep_in.iter().all(|k| {
            let (g0, n0) = self.keep_in_margin(k, e.from);
            let (g1, n1) = self.keep_in_margin(k, e.to);
            let d = (n0 + n1 - lt) * R::HALF * (R::ONE - slack::rel::<R>());
            if !(d > R::ZERO) {
                return false;
            }
            lipschitz::positive_on_unit(theta + lt / d, g0, g1, |s| {
                self.keep_in_margin(k, &motion.at(s)).0
            })
        })
    }

    /// The corridor and the alignment along an edge.
    fn approach_ok(
        &self,
        a: &Approach<R>,
        e: &EdgeQuery<'_, R>,
        motion: &Edge<R>,
        lt: R,
        theta: R,
    ) -> bool {
        let Some(axis) = unit(a.axis) else {
            return false;
        };
        let k = (lt + theta * a.body_point.norm()) * (R::ONE + slack::rel::<R>());
        let (w0, sl0) = self.dock(a, e.from);
        let (w1, sl1) = self.dock(a, e.to);
        let r = a.radius + sl0.max(sl1);
        let (d0, d1) = (w0.norm(), w1.norm());
        if (d0 + d1 - k) * R::HALF > r {
            return true; // never within the radius
        }
        let g0 = self.corridor_margin(a, axis, e.from);
        let g1 = self.corridor_margin(a, axis, e.to);
        if !lipschitz::positive_on_unit(k, g0, g1, |s| self.corridor_margin(a, axis, &motion.at(s)))
        {
            return false;
        }
        let Some(al) = &a.alignment else {
            return true;
        };
        let Some(form) = alignment_form(al, axis) else {
            return false;
        };
        // the part of the edge where the docking point may be within r
        let (lo, hi) = if k > R::ZERO {
            (
                ((d0 - r) / k).max(R::ZERO),
                (R::ONE - (d1 - r) / k).min(R::ONE),
            )
        } else if d0 <= r {
            (R::ZERO, R::ONE)
        } else {
            return true;
        };
        if !(lo <= hi) {
            return !(lo.is_nan() || hi.is_nan());
        }
        cone::max_on_slerp(&form, &e.from.rotation, &e.to.rotation, lo, hi) < R::ZERO
    }

    /// A lower bound of the constraints' clearance at `pose` (see
    /// [`Clearance`]).
    fn constraint_clearance(&self, pose: &Pose<R>) -> Clearance<R> {
        let c = &self.constraints;
        let mut out = Clearance::UNBOUNDED;
        let q = pose.rotation;
        let both = |m: R| Clearance {
            translation: m,
            rotation: m,
        };
        for k in c.keep_out {
            let m = angle(q.rotate(k.body_axis), k.direction) - k.half_angle;
            out = out.min(if m > R::ZERO {
                Clearance {
                    translation: R::INFINITY,
                    rotation: m,
                }
            } else {
                both(m)
            });
        }
        for k in c.keep_in {
            let (m, n) = self.keep_in_margin(k, pose);
            // a translation dt turns target - t by at most (pi/2) dt / n
            out = out.min(if m > R::ZERO {
                Clearance {
                    translation: m * n / R::PI,
                    rotation: m * R::HALF,
                }
            } else {
                both(m)
            });
        }
        if let Some(a) = &c.approach
            && let Some(axis) = unit(a.axis)
        {
            let rho = a.body_point.norm();
            // the docking point moves at most dt + phi rho: half to each
            let split = |m: R| Clearance {
                translation: m * R::HALF,
                rotation: if rho > R::ZERO {
                    m * R::HALF / rho
                } else {
                    R::INFINITY
                },
            };
            let m = self.corridor_margin(a, axis, pose);
            out = out.min(if m > R::ZERO { split(m) } else { both(m) });
            if let Some(al) = &a.alignment {
                let (w, _) = self.dock(a, pose);
                let aligned = al.half_angle - angle(q.rotate(al.body_axis), -axis);
                let outside = w.norm() - a.radius;
                out = out.min(if aligned > R::ZERO {
                    Clearance {
                        translation: R::INFINITY,
                        rotation: aligned,
                    }
                } else if outside > R::ZERO {
                    split(outside)
                } else {
                    both(aligned.min(outside))
                });
            }
        }
        out
    }
}

/// `|x| + |y| + |z|`: the size the rounding of a point scales with.
#[inline]
fn abs_sum<R: Real>(v: Vec3<R>) -> R {
    v.x.abs() + v.y.abs() + v.z.abs()
}

/// The violation form of a keep-out cone (positive: inside the cone).
#[inline]
fn keep_out_form<R: Real>(k: &KeepOutCone<R>) -> Option<Form<R>> {
    Some(Form::new(
        unit(k.body_axis)?,
        unit(k.direction)?,
        k.half_angle.cos(),
        R::ONE,
    ))
}

/// The violation form of the alignment cone (positive: outside it).
#[inline]
fn alignment_form<R: Real>(al: &Alignment<R>, axis: Vec3<R>) -> Option<Form<R>> {
    Some(Form::new(
        unit(al.body_axis)?,
        -axis,
        al.half_angle.cos(),
        -R::ONE,
    ))
}

impl<R: Real, W: World<R>> World<R> for ConstrainedWorld<'_, R, W> {
    fn validate(&self, limits: &Limits<R>) -> Result<(), ConfigError> {
        self.inner.validate(limits)?;
        self.validate_constraints()
    }

    fn is_valid(&self, pose: &Pose<R>) -> bool {
        self.inner.is_valid(pose) && (self.is_empty() || self.violated(pose).is_none())
    }

    fn clearance(&self, pose: &Pose<R>) -> Clearance<R> {
        let c = self.inner.clearance(pose);
        if self.is_empty() {
            c
        } else {
            c.min(self.constraint_clearance(pose))
        }
    }

    fn prepare(&mut self, limits: &Limits<R>, center: &Pose<R>, reach: R) {
        self.inner.prepare(limits, center, reach);
    }

    fn pose_free(&self, limits: &Limits<R>, pose: &Pose<R>, scope: Scope) -> bool {
        self.inner.pose_free(limits, pose, scope) && (self.is_empty() || self.pose_ok(pose))
    }

    fn edge_free(&self, limits: &Limits<R>, edge: &EdgeQuery<'_, R>) -> bool {
        if self.is_empty() {
            return self.inner.edge_free(limits, edge);
        }
        self.edge_ok(edge) && self.inner.edge_free(limits, edge)
    }

    /// Start and goal: the inner world's validity first (its own errors),
    /// then each constraint, named.
    fn check_ends(&self, start: &Pose<R>, goal: &Pose<R>) -> Result<(), ConfigError> {
        self.inner.check_ends(start, goal)?;
        if self.is_empty() {
            return Ok(());
        }
        if !self.inner.is_valid(start) {
            return Err(ConfigError::StartInCollision);
        }
        if let Some(c) = self.violated(start) {
            return Err(ConfigError::StartViolatesConstraint(c));
        }
        if !self.inner.is_valid(goal) {
            return Err(ConfigError::GoalInCollision);
        }
        if let Some(c) = self.violated(goal) {
            return Err(ConfigError::GoalViolatesConstraint(c));
        }
        Ok(())
    }

    fn guide(&self, limits: &Limits<R>, rng: &mut Rng, sample: &mut Pose<R>) {
        self.inner.guide(limits, rng, sample);
        if !self.is_empty() {
            self.guide_sample(limits, rng, sample);
        }
    }
}

/// The rotation taking unit `b` onto unit `d` by the shortest arc (about
/// any axis perpendicular to both when they are opposite).
fn rotation_onto<R: Real>(b: Vec3<R>, d: Vec3<R>) -> Quat<R> {
    let c = b.cross(d);
    let w = R::ONE + b.dot(d);
    if w > R::from_f64(1e-6) {
        Quat::new(w, c.x, c.y, c.z)
            .try_normalize()
            .unwrap_or(Quat::IDENTITY)
    } else {
        let p = perpendicular(b);
        Quat::new(R::ZERO, p.x, p.y, p.z)
    }
}

/// A unit vector perpendicular to unit `v`.
fn perpendicular<R: Real>(v: Vec3<R>) -> Vec3<R> {
    let e = if v.x.abs() < R::from_f64(0.6) {
        Vec3::new(R::ONE, R::ZERO, R::ZERO)
    } else {
        Vec3::new(R::ZERO, R::ONE, R::ZERO)
    };
    v.cross(e)
        .try_normalize()
        .unwrap_or(Vec3::new(R::ZERO, R::ZERO, R::ONE))
}

#[cfg(test)]
mod tests;
