//! A timed path: the per-edge timings in a caller buffer ([`EdgeTiming`]),
//! built and checked by [`Trajectory::new`], and its states at any time or
//! on a time grid ([`Sample`]): pose, linear and angular velocity (scenario
//! frame) and, with an orbit, the control acceleration.

use super::limits::RateLimits;
use super::motion::EdgeMotion;
use super::orbit::Orbit;
use super::profile::{Phase, Profile};
use crate::error::TrajectoryError;
use crate::math::dual_quat::Pose;
use crate::math::real::Real;
use crate::math::vec3::Vec3;
use crate::space::Steering;

/// The most samples [`Trajectory::sample`] writes in one call: `2^24`, so
/// that every grid index is an exact `f32`.
pub const MAX_SAMPLES: usize = 1 << 24;

/// The timing of one edge, flown rest to rest.
///
/// # Storage
/// `#[repr(C)]`: eleven scalars in the order of the fields.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct EdgeTiming<R> {
    /// When the edge starts (s from the path's start).
    pub start: R,
    /// How long it takes (s); 0 for an edge between equal poses.
    pub duration: R,
    /// Duration of each ramp (s).
    pub ramp: R,
    /// Duration of the cruise (s; 0 for a triangle profile).
    pub cruise: R,
    /// Peak `ds/dt` (1/s).
    pub peak_rate: R,
    /// `|d^2s/dt^2|` on the ramps (1/s^2).
    pub accel: R,
    /// Arc length of the translation (m).
    pub length: R,
    /// Rotation angle (rad).
    pub angle: R,
    /// `|d^2p/ds^2|` (m): the helix's centripetal term, 0 on a line.
    pub curvature: R,
    /// `1` or `-1`: the factor the samples give this edge's quaternions so
    /// that consecutive samples never jump from `q` to `-q` (the same
    /// rotation); the first edge has `1`.
    pub orientation_sign: R,
    /// Peak speed of the body origin, `length * peak_rate` (m/s).
    pub peak_speed: R,
}

impl<R: Real> EdgeTiming<R> {
    /// The profile these timings hold.
    #[inline]
    pub fn profile(&self) -> Profile<R> {
        Profile {
            peak_rate: self.peak_rate,
            accel: self.accel,
            ramp: self.ramp,
            cruise: self.cruise,
            duration: self.duration,
        }
    }

    /// When the edge ends (s from the path's start).
    #[inline]
    pub fn end(&self) -> R {
        self.start + self.duration
    }
}

/// The state of a timed path at one time: the columns of the `plan`
/// example's trajectory CSV (`t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz`).
///
/// # Storage
/// `#[repr(C)]`: `t`, the pose (translation, then rotation `w, x, y, z`),
/// `velocity`, `angular_velocity`, `control`: 17 scalars.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct Sample<R> {
    /// Time (s from the path's start).
    pub t: R,
    /// The body's pose (scenario frame).
    pub pose: Pose<R>,
    /// Velocity of the body origin (m/s, scenario frame).
    pub velocity: Vec3<R>,
    /// Angular velocity of the body (rad/s, scenario frame).
    pub angular_velocity: Vec3<R>,
    /// Control acceleration (m/s^2, scenario = Hill frame): what the
    /// thrusters must add to the Clohessy-Wiltshire natural acceleration;
    /// zero without an orbit.
    pub control: Vec3<R>,
}

/// Checks a sampling step: `Err(TimeStepInvalid)` unless `dt` (s) is a
/// positive finite number.
pub fn validate_time_step<R: Real>(dt: R) -> Result<(), TrajectoryError> {
    if dt > R::ZERO && dt.is_finite() {
        Ok(())
    } else {
        Err(TrajectoryError::TimeStepInvalid)
    }
}

/// A planned path with its timing, borrowing the path and the timings.
///
/// Every edge starts and ends at rest; the pose at time `t` is the planner's
/// edge pose ([`Edge::at`](crate::Edge::at)) at `s(t)`, so the timed motion
/// is the motion the planner checked for collisions.
///
/// ```
/// use dqrrt::{EdgeEffort, EdgeTiming, Orbit, Pose, Quat, RateLimits, Sample};
/// use dqrrt::{Steering, Trajectory, TwoImpulse, Vec3};
/// // a path as `Planner::path` writes it: 8 m along y, then a quarter turn
/// let turn = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), core::f64::consts::FRAC_PI_2);
/// let path = [
///     Pose { translation: Vec3::new(0.0, 0.0, 0.0), rotation: Quat::IDENTITY },
///     Pose { translation: Vec3::new(0.0, 8.0, 0.0), rotation: Quat::IDENTITY },
///     Pose { translation: Vec3::new(0.0, 8.0, 0.0), rotation: turn },
/// ];
/// let limits = RateLimits::scenario_defaults(); // 0.1 m/s, 0.02 rad/s, 0.01 m/s^2, 0.002 rad/s^2
/// let mut edges = [EdgeTiming::default(); 2]; // caller memory: one per edge
/// let tr = Trajectory::new(&path, Steering::Screw, limits, &mut edges).unwrap();
/// // 8 m at 0.1 m/s with 10 s ramps: 90 s; pi/2 at 0.02 rad/s with 10 s ramps
/// assert!((tr.duration() - (90.0 + (core::f64::consts::FRAC_PI_2 / 0.02 + 10.0))).abs() < 1e-9);
///
/// let orbit = Orbit::circular_at_altitude(400e3).unwrap(); // the Hill frame of a 400 km orbit
/// let mut rows = [Sample::default(); 256];
/// let n = tr.sample(1.0, Some(&orbit), &mut rows).unwrap(); // one row a second, plus the nodes
/// assert_eq!(rows[n - 1].t, tr.duration());
/// let mut per_edge = [EdgeEffort::default(); 2];
/// let effort = tr.effort(&orbit, &mut per_edge).unwrap();
/// // start and stop at 0.1 m/s cost at least 0.2 m/s on the first edge
/// assert!(per_edge[0].delta_v > 0.2 && effort.delta_v >= per_edge[0].delta_v);
/// let mut impulses = [TwoImpulse::default(); 2];
/// let cw = tr.cw_reference(&orbit, &mut impulses).unwrap(); // natural-motion arcs
/// assert!(cw < effort.delta_v);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Trajectory<'a, R> {
    pub(super) path: &'a [Pose<R>],
    pub(super) steering: Steering,
    pub(super) limits: RateLimits<R>,
    pub(super) edges: &'a [EdgeTiming<R>],
    pub(super) duration: R,
    /// A bound on `|p(t)|` over the whole motion (m).
    pub(super) reach: R,
}

impl<'a, R: Real> Trajectory<'a, R> {
    /// Times `path` (its poses, start first, as [`Planner::path`](crate::Planner::path)
    /// writes them) under `limits`, flying each edge under `steering` rest
    /// to rest with the fastest profile of [`Profile::plan`], and writes
    /// one [`EdgeTiming`] per edge into `edges` (its first
    /// `path.len() - 1` slots).
    ///
    /// Errors, in this order (nothing is written): a bad limit
    /// ([`RateLimits::validate`]); fewer than two poses (`PathTooShort`); a
    /// pose with a non-finite number or a rotation whose squared norm is
    /// off 1 by more than `sqrt(eps)` (`PoseInvalid`); `edges` shorter than
    /// the edges (`BufferTooSmall`); an edge whose timing overflows the
    /// format (`TimingOverflow`).
    ///
    /// Work: two passes over the edges (one checks, one writes), each one
    /// edge set-up (a dual-quaternion log) and one [`Profile::plan`].
    pub fn new(
        path: &'a [Pose<R>],
        steering: Steering,
        limits: RateLimits<R>,
        edges: &'a mut [EdgeTiming<R>],
    ) -> Result<Self, TrajectoryError> {
        limits.validate()?;
        if path.len() < 2 {
            return Err(TrajectoryError::PathTooShort);
        }
        let tol = R::EPSILON.sqrt();
        for (index, p) in path.iter().enumerate() {
            if !p.is_finite() || !((p.rotation.norm_squared() - R::ONE).abs() <= tol) {
                return Err(TrajectoryError::PoseInvalid { index });
            }
        }
        let n = path.len() - 1;
        if edges.len() < n {
            return Err(TrajectoryError::BufferTooSmall { needed: n });
        }
        // first pass: every edge must time; nothing written
        let (duration, reach) = Self::walk(path, steering, &limits, |_, _| {})?;
        // second pass: the same numbers, written
        let _ = Self::walk(path, steering, &limits, |i, e| {
            if let Some(slot) = edges.get_mut(i) {
                *slot = e;
            }
        });
        let edges: &'a [EdgeTiming<R>] = edges;
        Ok(Self {
            path,
            steering,
            limits,
            edges: edges.get(..n).unwrap_or(&[]),
            duration,
            reach,
        })
    }

    /// Times every edge in order, handing each timing to `put`; returns the
    /// total duration and a bound on the distance of the motion from the
    /// origin.
    fn walk(
        path: &[Pose<R>],
        steering: Steering,
        limits: &RateLimits<R>,
        mut put: impl FnMut(usize, EdgeTiming<R>),
    ) -> Result<(R, R), TrajectoryError> {
        let mut t = R::ZERO;
        let mut sign = R::ONE;
        let mut reach = R::ZERO;
        for (i, w) in path.windows(2).enumerate() {
            let (a, b) = match w {
                [a, b] => (a, b),
                _ => break,
            };
            let m = EdgeMotion::new(steering, a, b);
            let p = Profile::plan(m.length(), m.angle(), m.curvature(), limits)
                .ok_or(TrajectoryError::TimingOverflow { edge: i })?;
            let e = EdgeTiming {
                start: t,
                duration: p.duration,
                ramp: p.ramp,
                cruise: p.cruise,
                peak_rate: p.peak_rate,
                accel: p.accel,
                length: m.length(),
                angle: m.angle(),
                curvature: m.curvature(),
                orientation_sign: sign,
                peak_speed: m.length() * p.peak_rate,
            };
            t += p.duration;
            if !t.is_finite() {
                return Err(TrajectoryError::TimingOverflow { edge: i });
            }
            // every point of the edge is within its arc length of its start
            reach = reach.max(a.translation.norm() + m.length());
            // the edges take the shorter way between `q_a` and `q_b`: when
            // that is `-q_b`, the next edge's samples flip to follow on
            if a.rotation.dot(b.rotation) < R::ZERO {
                sign = -sign;
            }
            put(i, e);
        }
        if let Some(last) = path.last() {
            reach = reach.max(last.translation.norm());
        }
        if !reach.is_finite() {
            return Err(TrajectoryError::TimingOverflow {
                edge: path.len().saturating_sub(2),
            });
        }
        Ok((t, reach))
    }

    /// The total duration (s).
    #[inline]
    pub fn duration(&self) -> R {
        self.duration
    }

    /// The edge timings, one per edge.
    #[inline]
    pub fn edges(&self) -> &'a [EdgeTiming<R>] {
        self.edges
    }

    /// The path's poses.
    #[inline]
    pub fn path(&self) -> &'a [Pose<R>] {
        self.path
    }

    /// The steering the edges are flown with.
    #[inline]
    pub fn steering(&self) -> Steering {
        self.steering
    }

    /// The limits the timing respects.
    #[inline]
    pub fn limits(&self) -> &RateLimits<R> {
        &self.limits
    }

    /// The motion of edge `i` (none past the last edge).
    #[inline]
    pub fn motion(&self, i: usize) -> Option<EdgeMotion<R>> {
        let a = self.path.get(i)?;
        let b = self.path.get(i + 1)?;
        Some(EdgeMotion::new(self.steering, a, b))
    }

    /// `Err(MeanMotionInvalid)` when `orbit`'s mean motion is not one
    /// [`Orbit::new`] accepts, or when the control acceleration of this
    /// path could overflow under it: the bound
    /// `3 n^2 |p| + 2 n v_max + a_max` on `|u|`, with room, its square and
    /// its product with the duration must be finite.
    pub(super) fn check_orbit(&self, orbit: Option<&Orbit<R>>) -> Result<(), TrajectoryError> {
        match orbit {
            Some(o) => {
                // the fields are public: check what `Orbit::new` checks
                Orbit::new(o.mean_motion)?;
                let l = &self.limits;
                if o.bounds_control(self.reach, l.v_max, l.a_max, self.duration) {
                    Ok(())
                } else {
                    Err(TrajectoryError::MeanMotionInvalid)
                }
            }
            None => Ok(()),
        }
    }

    /// The state of edge `i` (motion `m`, timing `e`) at `tau` s after its
    /// start in `phase`, reported at time `t`.
    pub(super) fn state_of(
        m: &EdgeMotion<R>,
        e: &EdgeTiming<R>,
        phase: Phase,
        tau: R,
        t: R,
        orbit: Option<&Orbit<R>>,
    ) -> Sample<R> {
        let (s, sd, sdd) = e.profile().state_in(phase, tau);
        let pose = m.at(s);
        Self::finish(m, e, pose, sd, sdd, t, orbit)
    }

    /// A sample at `pose` of edge `m` with `ds/dt = sd` and
    /// `d^2s/dt^2 = sdd`.
    fn finish(
        m: &EdgeMotion<R>,
        e: &EdgeTiming<R>,
        pose: Pose<R>,
        sd: R,
        sdd: R,
        t: R,
        orbit: Option<&Orbit<R>>,
    ) -> Sample<R> {
        let (d1, d2) = m.derivatives_at(&pose);
        let velocity = d1.scale(sd);
        let acceleration = d2.scale(sd * sd) + d1.scale(sdd);
        let control = match orbit {
            Some(o) => o.control(pose.translation, velocity, acceleration),
            None => Vec3::ZERO,
        };
        Sample {
            t,
            pose: Pose {
                translation: pose.translation,
                rotation: pose.rotation.scale(e.orientation_sign),
            },
            velocity,
            angular_velocity: m.omega().scale(sd),
            control,
        }
    }

    /// The state at time `t` (s; clamped into `[0, duration]`, NaN taken
    /// as 0). At a phase boundary, including the end of an edge, the state
    /// is that phase's end (the acceleration's left limit), except at
    /// `t = 0`. The control is zero without an orbit; an orbit too fast for
    /// the path's scale is `Err(MeanMotionInvalid)`.
    ///
    /// Work: a binary search over the edges and one edge evaluation.
    pub fn state_at(&self, t: R, orbit: Option<&Orbit<R>>) -> Result<Sample<R>, TrajectoryError> {
        self.check_orbit(orbit)?;
        let t = t.clamp_to(R::ZERO, self.duration);
        // the first edge whose end is at or after `t` (left limits)
        let (mut lo, mut hi) = (0usize, self.edges.len().saturating_sub(1));
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            match self.edges.get(mid) {
                Some(e) if e.end() < t => lo = mid + 1,
                _ => hi = mid,
            }
        }
        let (Some(e), Some(m)) = (self.edges.get(lo), self.motion(lo)) else {
            return Err(TrajectoryError::PathTooShort);
        };
        let tau = t - e.start;
        let p = e.profile();
        let phase = if t == R::ZERO {
            Phase::Accelerate
        } else {
            p.phase(tau)
        };
        Ok(Self::state_of(&m, e, phase, tau, t, orbit))
    }

    /// The grid indices `k` with `start < k dt < end` for an edge
    /// `[start, end]`, as `(first, count)`.
    fn grid_span(start: R, end: R, dt: R) -> (R, R) {
        let first = (start / dt).floor() + R::ONE;
        let last = (end / dt).ceil() - R::ONE;
        let count = (last - first + R::ONE).max(R::ZERO);
        (first, count)
    }

    /// The number of samples [`sample`](Self::sample) writes for step
    /// `dt` (s): one at `t = 0`, one at every multiple of `dt` inside an
    /// edge, and one at the end of every edge. `Err(TimeStepInvalid)` for a
    /// bad `dt`, `Err(TooManySamples)` above [`MAX_SAMPLES`].
    ///
    /// Work: one pass over the edges.
    pub fn sample_len(&self, dt: R) -> Result<usize, TrajectoryError> {
        validate_time_step(dt)?;
        let max = R::from_u32(MAX_SAMPLES as u32);
        let mut total = R::ONE;
        for e in self.edges {
            let (_, count) = Self::grid_span(e.start, e.end(), dt);
            total = total + count + R::ONE;
            if !(total <= max) {
                return Err(TrajectoryError::TooManySamples);
            }
        }
        Ok(total.to_u32_saturating() as usize)
    }

    /// Writes the samples on the grid of step `dt` (s) into `out`, in time
    /// order (see [`sample_len`](Self::sample_len)), and returns how many.
    /// A sample at an edge's end is that edge's end state (rest, the
    /// deceleration's left limit) at the node's pose, exactly (up to the
    /// sign of [`EdgeTiming::orientation_sign`]). The control is zero
    /// without an orbit.
    ///
    /// Errors (nothing written): a bad `dt`, too many samples, an orbit too
    /// fast for the path's scale (`MeanMotionInvalid`), `out` too short
    /// (`BufferTooSmall`).
    ///
    /// Work: one edge set-up per edge and one edge evaluation per sample.
    pub fn sample(
        &self,
        dt: R,
        orbit: Option<&Orbit<R>>,
        out: &mut [Sample<R>],
    ) -> Result<usize, TrajectoryError> {
        let needed = self.sample_len(dt)?;
        self.check_orbit(orbit)?;
        if out.len() < needed {
            return Err(TrajectoryError::BufferTooSmall { needed });
        }
        let mut w = 0usize;
        let mut put = |s: Sample<R>| {
            if let Some(slot) = out.get_mut(w) {
                *slot = s;
                w += 1;
            }
        };
        for (i, e) in self.edges.iter().enumerate() {
            let Some(m) = self.motion(i) else { break };
            let (end, p) = (e.end(), e.profile());
            if i == 0 {
                let first = Self::state_of(&m, e, Phase::Accelerate, R::ZERO, R::ZERO, orbit);
                put(Self::at_node(first, self.path.first(), R::ONE));
            }
            let (first, count) = Self::grid_span(e.start, end, dt);
            let (first, count) = (first.to_u32_saturating(), count.to_u32_saturating());
            for j in 0..count {
                let t = (R::from_u32(first.saturating_add(j)) * dt).clamp_to(e.start, end);
                let tau = t - e.start;
                put(Self::state_of(&m, e, p.phase(tau), tau, t, orbit));
            }
            let last = Self::state_of(&m, e, Phase::Decelerate, e.duration, end, orbit);
            put(Self::at_node(
                last,
                self.path.get(i + 1),
                e.orientation_sign * Self::flip(self.path, i),
            ));
        }
        Ok(w)
    }

    /// `-1` when edge `i` ends at `-q_b` (its poses' dot product is
    /// negative), else `1`.
    fn flip(path: &[Pose<R>], i: usize) -> R {
        match (path.get(i), path.get(i + 1)) {
            (Some(a), Some(b)) if a.rotation.dot(b.rotation) < R::ZERO => -R::ONE,
            _ => R::ONE,
        }
    }

    /// `s` with its pose replaced by the node's (rotation times `sign`).
    fn at_node(mut s: Sample<R>, node: Option<&Pose<R>>, sign: R) -> Sample<R> {
        if let Some(n) = node {
            s.pose = Pose {
                translation: n.translation,
                rotation: n.rotation.scale(sign),
            };
        }
        s
    }
}
