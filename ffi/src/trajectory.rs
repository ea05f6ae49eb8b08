//! The work of the trajectory calls, generic over the precision: a path in
//! caller memory timed under rate limits into a caller edge buffer
//! (`dqrrt::Trajectory::new`, rebuilt on every call: it is deterministic
//! and costs a few edge set-ups per edge), then sampled, evaluated or
//! costed, and the stand-alone orbit and Clohessy-Wiltshire calls; every
//! library error named as a C status.
//!
//! Uses `types`, `types_trajectory`, `precision` and `handle` (the pointer
//! checks); `api_trajectory` forwards to it. Nothing else uses it, and it
//! touches no planner block.
//!
//! # Nothing written on error
//! The library writes nothing when a call fails, but its buffers are Rust
//! slices, which may only be made over initialised memory, and C output
//! buffers need not be initialised. So every call first asks the library
//! for its errors with empty (or one-slot stack) buffers, which write
//! nothing, and only when that passes zeroes exactly the slots the library
//! will fill and hands them over; the library then cannot fail (if it did,
//! its error is still returned). In particular [`preflight`] times the path
//! one edge at a time, so that an overflowing timing is found before the
//! edge buffer is touched.

use crate::handle::check_ptr;
use crate::precision::{F32, F64, Precision};
use crate::types::dqrrt_status as Status;
use crate::types_trajectory::*;
use core::mem::{align_of, offset_of, size_of};
use core::{ptr, slice};
use dqrrt::trajectory::{EdgeMotion, Profile, cw_propagate, cw_transfer};
use dqrrt::{
    EdgeEffort, EdgeTiming, Effort, Orbit, Pose, RateLimits, Real, Sample, Steering, Trajectory,
    TrajectoryError, TwoImpulse, Vec3,
};

/// The trajectory types of one precision. Each has the layout of the
/// `dqrrt` type named in its doc (asserted below for both precisions), so
/// pointers to them are cast, not converted.
pub(crate) trait Flight: Precision {
    /// `dqrrt_rate_limits[_f32]`: `RateLimits<R>`.
    type Limits: Copy;
    /// `dqrrt_orbit[_f32]`: `Orbit<R>`.
    type Orbit: Copy;
    /// `dqrrt_edge_timing[_f32]`: `EdgeTiming<R>`.
    type Edge: Copy;
    /// `dqrrt_sample[_f32]`: `Sample<R>`.
    type Sample: Copy;
    /// `dqrrt_edge_effort[_f32]`: `EdgeEffort<R>`.
    type EdgeEffort: Copy;
    /// `dqrrt_effort[_f32]`: `Effort<R>`.
    type Effort: Copy;
    /// `dqrrt_two_impulse[_f32]`: `TwoImpulse<R>`.
    type Impulse: Copy;
    /// `dqrrt_cw_state[_f32]`: [`CwState<R>`].
    type CwState: Copy;
}

const _: () = assert!(DQRRT_TRAJECTORY_MAX_SAMPLES as usize == dqrrt::trajectory::MAX_SAMPLES);

/// A relative state as the C API passes it: position then velocity.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub(crate) struct CwState<R> {
    position: Vec3<R>,
    velocity: Vec3<R>,
}

/// `assert!`s that C type `$c` and Rust type `$r` have one size, one
/// alignment, and each named field at one offset.
macro_rules! same_layout {
    ($c:ty, $r:ty, [$($cf:ident = $rf:ident),* $(,)?]) => {
        assert!(size_of::<$c>() == size_of::<$r>());
        assert!(align_of::<$c>() == align_of::<$r>());
        $(assert!(offset_of!($c, $cf) == offset_of!($r, $rf));)*
    };
}

macro_rules! flight {
    ($p:ident, $r:ty, $pose:ty, $limits:ty, $orbit:ty, $edge:ty, $sample:ty, $edge_effort:ty,
     $effort:ty, $impulse:ty, $state:ty) => {
        impl Flight for $p {
            type Limits = $limits;
            type Orbit = $orbit;
            type Edge = $edge;
            type Sample = $sample;
            type EdgeEffort = $edge_effort;
            type Effort = $effort;
            type Impulse = $impulse;
            type CwState = $state;
        }

        const _: () = {
            same_layout!(
                $pose,
                Pose<$r>,
                [position = translation, orientation = rotation]
            );
            // Vec3 is x, y, z and Quat w, x, y, z, both #[repr(C)]
            assert!(size_of::<Vec3<$r>>() == 3 * size_of::<$r>());
            assert!(size_of::<dqrrt::Quat<$r>>() == 4 * size_of::<$r>());
            same_layout!(
                $limits,
                RateLimits<$r>,
                [
                    v_max = v_max,
                    w_max = w_max,
                    a_max = a_max,
                    alpha_max = alpha_max
                ]
            );
            same_layout!($orbit, Orbit<$r>, [mean_motion = mean_motion]);
            same_layout!(
                $edge,
                EdgeTiming<$r>,
                [
                    start = start,
                    duration = duration,
                    ramp = ramp,
                    cruise = cruise,
                    peak_rate = peak_rate,
                    accel = accel,
                    length = length,
                    angle = angle,
                    curvature = curvature,
                    orientation_sign = orientation_sign,
                    peak_speed = peak_speed,
                ]
            );
            same_layout!(
                $sample,
                Sample<$r>,
                [
                    t = t,
                    pose = pose,
                    velocity = velocity,
                    angular_velocity = angular_velocity,
                    control = control,
                ]
            );
            same_layout!(
                $edge_effort,
                EdgeEffort<$r>,
                [delta_v = delta_v, peak_control = peak_control]
            );
            same_layout!(
                $effort,
                Effort<$r>,
                [delta_v = delta_v, peak_control = peak_control]
            );
            same_layout!($impulse, TwoImpulse<$r>, [dv1 = dv1, dv2 = dv2]);
            same_layout!(
                $state,
                CwState<$r>,
                [position = position, velocity = velocity]
            );
        };
    };
}

flight!(
    F64,
    f64,
    crate::types::dqrrt_pose,
    dqrrt_rate_limits,
    dqrrt_orbit,
    dqrrt_edge_timing,
    dqrrt_sample,
    dqrrt_edge_effort,
    dqrrt_effort,
    dqrrt_two_impulse,
    dqrrt_cw_state
);
flight!(
    F32,
    f32,
    crate::types::dqrrt_pose_f32,
    dqrrt_rate_limits_f32,
    dqrrt_orbit_f32,
    dqrrt_edge_timing_f32,
    dqrrt_sample_f32,
    dqrrt_edge_effort_f32,
    dqrrt_effort_f32,
    dqrrt_two_impulse_f32,
    dqrrt_cw_state_f32
);

/// A refused call: its status, and the pose or edge it is about.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fault {
    status: Status,
    index: Option<usize>,
}

impl From<Status> for Fault {
    fn from(status: Status) -> Self {
        Self {
            status,
            index: None,
        }
    }
}

/// The C status of a library error, and the index it carries. Every
/// variant has its status of the same name; the match is exhaustive
/// (`dqrrt::TrajectoryError` is not `#[non_exhaustive]`), so a variant the
/// library adds does not compile here until it has a status.
pub(crate) fn fault(e: TrajectoryError) -> Fault {
    use TrajectoryError as E;
    let (status, index) = match e {
        E::SpeedLimitInvalid => (Status::SpeedLimitInvalid, None),
        E::RateLimitInvalid => (Status::RateLimitInvalid, None),
        E::AccelerationLimitInvalid => (Status::AccelerationLimitInvalid, None),
        E::AngularAccelerationLimitInvalid => (Status::AngularAccelerationLimitInvalid, None),
        E::MeanMotionInvalid => (Status::MeanMotionInvalid, None),
        E::AltitudeInvalid => (Status::AltitudeInvalid, None),
        E::PathTooShort => (Status::PathTooShort, None),
        E::PoseInvalid { index } => (Status::PoseInvalid, Some(index)),
        E::TimingOverflow { edge } => (Status::TimingOverflow, Some(edge)),
        E::TimeStepInvalid => (Status::TimeStepInvalid, None),
        E::TooManySamples => (Status::TooManySamples, None),
        // the needed length is the path's edge count, or `*len_out`
        E::BufferTooSmall { needed: _ } => (Status::BufferTooSmall, None),
        E::StateInvalid => (Status::StateInvalid, None),
        E::TransferSingular { edge } => (Status::TransferSingular, Some(edge)),
    };
    Fault { status, index }
}

/// The status of a result, writing the fault's index to `index_out` when
/// it has one and `index_out` is not NULL.
///
/// # Safety
/// `index_out` is NULL or aligned and writable (checked by the caller
/// with [`check_opt`]).
pub(crate) unsafe fn finish(r: Result<(), Fault>, index_out: *mut usize) -> Status {
    match r {
        Ok(()) => Status::Ok,
        Err(f) => {
            if let Some(i) = f.index
                && !index_out.is_null()
            {
                // SAFETY: non-NULL, aligned (checked by the caller),
                // writable by the contract.
                unsafe { index_out.write(i) };
            }
            f.status
        }
    }
}

/// An optional pointer: NULL, or aligned.
#[inline]
pub(crate) fn check_opt<T>(p: *const T) -> Result<(), Status> {
    if p.is_null() || p.is_aligned() {
        Ok(())
    } else {
        Err(Status::BadAlignment)
    }
}

/// A buffer pointer that may be NULL when its length is 0.
#[inline]
fn check_buf<T>(p: *const T, len: usize) -> Result<(), Status> {
    if len == 0 { check_opt(p) } else { check_ptr(p) }
}

/// Reads a C value of type `C` as the Rust type `T` of the same layout.
///
/// # Safety
/// `p` was checked non-NULL and aligned and points to a readable `C`;
/// `C` and `T` have one layout and are plain numbers.
#[inline]
unsafe fn read_as<C, T: Copy>(p: *const C) -> T {
    // SAFETY: the contract; any bits are a valid `T`.
    unsafe { ptr::read(p.cast::<T>()) }
}

/// Writes a Rust value of type `T` into a C `C` of the same layout.
///
/// # Safety
/// `p` was checked non-NULL and aligned and is writable for one `C`; `C`
/// and `T` have one layout.
#[inline]
unsafe fn write_as<C, T>(p: *mut C, v: T) {
    // SAFETY: the contract.
    unsafe { ptr::write(p.cast::<T>(), v) }
}

/// The leading arguments of every path call: the path, how its edges are
/// flown, the limits, and the edge buffer the trajectory is built in.
#[derive(Clone, Copy)]
pub(crate) struct PathArgs<P: Flight> {
    pub path: *const P::Pose,
    pub path_len: usize,
    pub steering: u32,
    pub limits: *const P::Limits,
    pub edges: *mut P::Edge,
    pub edges_len: usize,
}

/// The path arguments read and checked (pointers, steering, length), not
/// yet timed.
struct PathIn<'a, R> {
    path: &'a [Pose<R>],
    steering: Steering,
    limits: RateLimits<R>,
    edges: *mut EdgeTiming<R>,
    edges_len: usize,
}

impl<P: Flight> PathArgs<P> {
    /// The NULL and alignment checks of the path arguments, in order: `path`
    /// (may be NULL when `path_len` is 0), `limits`, `edges` (may be NULL
    /// when `edges_len` is 0).
    fn check_ptrs(&self) -> Result<(), Status> {
        check_buf(self.path, self.path_len)?;
        check_ptr(self.limits)?;
        check_buf(self.edges, self.edges_len)
    }

    /// The arguments as library values: `INVALID_ARGUMENT` for a steering
    /// that is not a `dqrrt_steering` value or a `path_len` no buffer can
    /// have.
    ///
    /// # Safety
    /// [`check_ptrs`](Self::check_ptrs) passed; `path` points to `path_len`
    /// readable poses and `limits` to readable limits, neither written
    /// during `'a`.
    unsafe fn read<'a>(&self) -> Result<PathIn<'a, P::R>, Status> {
        let steering = match self.steering {
            0 => Steering::Screw,
            1 => Steering::Decoupled,
            _ => return Err(Status::InvalidArgument),
        };
        if self.path_len > isize::MAX as usize / size_of::<Pose<P::R>>() {
            return Err(Status::InvalidArgument);
        }
        let path: &'a [Pose<P::R>] = if self.path_len == 0 {
            &[]
        } else {
            // SAFETY: non-NULL and aligned (checked), `path_len` readable
            // poses of the pose layout (asserted) by the contract, plain
            // numbers, a size within `isize` (checked).
            unsafe { slice::from_raw_parts(self.path.cast::<Pose<P::R>>(), self.path_len) }
        };
        Ok(PathIn {
            path,
            steering,
            // SAFETY: checked and readable by the contract; same layout.
            limits: unsafe { read_as(self.limits) },
            edges: self.edges.cast(),
            edges_len: self.edges_len,
        })
    }
}

/// The errors `Trajectory::new` would return for this path, found without
/// writing anything: `Ok(n)`, the edge count, when it would succeed.
///
/// The limits, the path and its poses are checked by `Trajectory::new` on
/// an empty edge buffer (it then stops at `BufferTooSmall`, naming the edge
/// count). What only the timing finds — an edge whose profile overflows,
/// a total duration that overflows, a path whose extent overflows
/// (`TimingOverflow`) — is found by timing each edge on its own in a
/// one-slot buffer on the stack: an edge's timing depends on its two poses
/// only, the total is the sum of the edge durations in order (the same
/// additions as the library's), and the extent is the largest over the
/// edges, so the whole path times if and only if every edge does and the
/// sum is finite. The library names the first edge whose profile or
/// running total overflows, else the last edge when only the extent does;
/// an edge refused on its own is told apart by its profile
/// (`Profile::plan`, as the library plans it).
///
/// Work: three edge set-ups per edge.
fn preflight<R: Real>(
    path: &[Pose<R>],
    steering: Steering,
    limits: RateLimits<R>,
    edges_len: usize,
) -> Result<usize, TrajectoryError> {
    let n = match Trajectory::new(path, steering, limits, &mut []) {
        Err(TrajectoryError::BufferTooSmall { needed }) => needed,
        Err(e) => return Err(e),
        // not reached: a path of two poses or more has an edge
        Ok(_) => path.len().saturating_sub(1),
    };
    if edges_len < n {
        return Err(TrajectoryError::BufferTooSmall { needed: n });
    }
    let mut total = R::ZERO;
    let mut extent_overflows = false;
    for (i, pair) in path.windows(2).enumerate() {
        let mut one = [EdgeTiming::default()];
        let duration = match Trajectory::new(pair, steering, limits, &mut one) {
            Ok(t) => t.duration(),
            Err(TrajectoryError::TimingOverflow { .. }) => {
                let [a, b] = pair else { break };
                let m = EdgeMotion::new(steering, a, b);
                match Profile::plan(m.length(), m.angle(), m.curvature(), &limits) {
                    // the edge times: only its extent overflows
                    Some(p) if p.duration.is_finite() => {
                        extent_overflows = true;
                        p.duration
                    }
                    _ => return Err(TrajectoryError::TimingOverflow { edge: i }),
                }
            }
            // not reached: the whole path passed these checks
            Err(e) => return Err(e),
        };
        total += duration;
        if !total.is_finite() {
            return Err(TrajectoryError::TimingOverflow { edge: i });
        }
    }
    if extent_overflows {
        return Err(TrajectoryError::TimingOverflow {
            edge: n.saturating_sub(1),
        });
    }
    Ok(n)
}

impl<'a, R: Real> PathIn<'a, R> {
    /// Times the path into the caller's edge buffer, which is written only
    /// when the timing succeeds.
    ///
    /// # Safety
    /// `edges` is NULL or aligned (checked) and writable for `edges_len`
    /// edge timings, used by nobody else during `'a`.
    unsafe fn time(&self) -> Result<Trajectory<'a, R>, TrajectoryError> {
        let n = preflight(self.path, self.steering, self.limits, self.edges_len)?;
        // SAFETY: `n <= edges_len` (checked by `preflight`); `edges` is
        // checked, writable for `edges_len` timings of the timing layout
        // (asserted) by the contract.
        let edges = unsafe { zeroed::<_, EdgeTiming<R>>(self.edges, n) };
        // cannot fail: `preflight` found none of its errors
        Trajectory::new(self.path, self.steering, self.limits, edges)
    }
}

/// Reads, checks and times the path: the steps every path call starts
/// with after its pointer checks.
///
/// # Safety
/// As [`PathArgs::read`] and [`PathIn::time`].
unsafe fn timed<'a, P: Flight>(a: &PathArgs<P>) -> Result<Trajectory<'a, P::R>, Fault> {
    // SAFETY: forwarded.
    let input = unsafe { a.read()? };
    // SAFETY: forwarded.
    unsafe { input.time() }.map_err(fault)
}

/// An optional orbit: `None` for NULL.
///
/// # Safety
/// `orbit` is NULL or checked aligned and readable.
unsafe fn orbit_opt<P: Flight>(orbit: *const P::Orbit) -> Option<Orbit<P::R>> {
    if orbit.is_null() {
        None
    } else {
        // SAFETY: forwarded; same layout.
        Some(unsafe { read_as(orbit) })
    }
}

/// `Ok(v)` of a step that cannot fail once its checks passed, else the
/// fault (not reached).
fn after_checks<T>(r: Result<T, TrajectoryError>) -> Result<T, Fault> {
    r.map_err(fault)
}

/// `dqrrt_rate_limits_default`.
///
/// # Safety
/// `out` is NULL or writable.
pub(crate) unsafe fn limits_default<P: Flight>(out: *mut P::Limits) -> Status {
    if let Err(s) = check_ptr(out) {
        return s;
    }
    // SAFETY: checked; writable by the contract; same layout.
    unsafe { write_as(out, RateLimits::<P::R>::scenario_defaults()) };
    Status::Ok
}

/// `dqrrt_rate_limits_validate`.
///
/// # Safety
/// `limits` is NULL or readable.
pub(crate) unsafe fn limits_validate<P: Flight>(limits: *const P::Limits) -> Status {
    if let Err(s) = check_ptr(limits) {
        return s;
    }
    // SAFETY: checked; readable by the contract; same layout.
    let l: RateLimits<P::R> = unsafe { read_as(limits) };
    match l.validate() {
        Ok(()) => Status::Ok,
        Err(e) => fault(e).status,
    }
}

/// `dqrrt_orbit_init` (`altitude == false`) and `dqrrt_orbit_at_altitude`.
///
/// # Safety
/// `out` is NULL or writable.
pub(crate) unsafe fn orbit<P: Flight>(value: P::R, altitude: bool, out: *mut P::Orbit) -> Status {
    if let Err(s) = check_ptr(out) {
        return s;
    }
    let o = if altitude {
        Orbit::circular_at_altitude(value)
    } else {
        Orbit::new(value)
    };
    match o {
        Ok(o) => {
            // SAFETY: checked; writable by the contract; same layout.
            unsafe { write_as(out, o) };
            Status::Ok
        }
        Err(e) => fault(e).status,
    }
}

/// `dqrrt_trajectory_time`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn time<P: Flight>(
    a: PathArgs<P>,
    duration_out: *mut P::R,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_ptr(duration_out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let t = unsafe { timed(&a)? };
        // SAFETY: checked; writable by the contract.
        unsafe { duration_out.write(t.duration()) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// `dqrrt_trajectory_sample_len`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn sample_len<P: Flight>(
    a: PathArgs<P>,
    dt: P::R,
    len_out: *mut usize,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_ptr(len_out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let t = unsafe { timed(&a)? };
        let n = t.sample_len(dt).map_err(fault)?;
        // SAFETY: checked; writable by the contract.
        unsafe { len_out.write(n) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// `dqrrt_trajectory_sample`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn sample<P: Flight>(
    a: PathArgs<P>,
    dt: P::R,
    orbit: *const P::Orbit,
    buf: *mut P::Sample,
    len: usize,
    len_out: *mut usize,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_opt(orbit))
        .and_then(|()| check_buf(buf, len))
        .and_then(|()| check_ptr(len_out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let t = unsafe { timed(&a)? };
        // SAFETY: checked; readable by the contract.
        let o = unsafe { orbit_opt::<P>(orbit) };
        // every error but the buffer's, nothing written
        let needed = match t.sample(dt, o.as_ref(), &mut []) {
            Err(TrajectoryError::BufferTooSmall { needed }) => needed,
            Err(e) => return Err(fault(e)),
            Ok(n) => n, // not reached: there is always a first sample
        };
        if len < needed {
            // SAFETY: checked; writable by the contract.
            unsafe { len_out.write(needed) };
            return Err(Status::BufferTooSmall.into());
        }
        // SAFETY: `needed <= len`; `buf` checked, writable by the contract.
        let out = unsafe { zeroed::<_, Sample<P::R>>(buf, needed) };
        let n = after_checks(t.sample(dt, o.as_ref(), out))?;
        // SAFETY: checked; writable by the contract.
        unsafe { len_out.write(n) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// `dqrrt_trajectory_state_at`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn state_at<P: Flight>(
    a: PathArgs<P>,
    t: P::R,
    orbit: *const P::Orbit,
    out: *mut P::Sample,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_opt(orbit))
        .and_then(|()| check_ptr(out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let tr = unsafe { timed(&a)? };
        // SAFETY: checked; readable by the contract.
        let o = unsafe { orbit_opt::<P>(orbit) };
        let s = tr.state_at(t, o.as_ref()).map_err(fault)?;
        // SAFETY: checked; writable by the contract; same layout.
        unsafe { write_as(out, s) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// Zeroes the first `n` elements of a checked C buffer of `len >= n`
/// elements and makes them a slice of the Rust type of the same layout.
///
/// # Safety
/// `n <= len`; when `n > 0`, `buf` is non-NULL, aligned and writable for
/// `len` elements of a plain-number type of `T`'s layout, used by nobody
/// else during `'a`.
unsafe fn zeroed<'a, C, T>(buf: *mut C, n: usize) -> &'a mut [T] {
    if n == 0 {
        return &mut [];
    }
    let p = buf.cast::<T>();
    // SAFETY: the contract; the elements are set to plain numbers before
    // the slice is made.
    unsafe {
        ptr::write_bytes(p, 0, n);
        slice::from_raw_parts_mut(p, n)
    }
}

/// `dqrrt_trajectory_effort`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn effort<P: Flight>(
    a: PathArgs<P>,
    orbit: *const P::Orbit,
    per_edge: *mut P::EdgeEffort,
    len: usize,
    total_out: *mut P::Effort,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_ptr(orbit))
        .and_then(|()| check_buf(per_edge, len))
        .and_then(|()| check_ptr(total_out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let t = unsafe { timed(&a)? };
        // SAFETY: checked; readable by the contract; same layout.
        let o: Orbit<P::R> = unsafe { read_as(orbit) };
        // every error, nothing written: the orbit, then the buffer
        let n = t.edges().len();
        match t.effort(&o, &mut []) {
            Err(TrajectoryError::BufferTooSmall { .. }) | Ok(_) => {}
            Err(e) => return Err(fault(e)),
        }
        if len < n {
            return Err(Status::BufferTooSmall.into());
        }
        // SAFETY: `n <= len`; `per_edge` checked, writable by the contract.
        let out = unsafe { zeroed::<_, EdgeEffort<P::R>>(per_edge, n) };
        let total = after_checks(t.effort(&o, out))?;
        // SAFETY: checked; writable by the contract; same layout.
        unsafe { write_as(total_out, total) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// The errors of `Trajectory::cw_reference` for `t` under `orbit`, found
/// without writing anything: `Ok(())` when it would succeed.
///
/// The orbit and the buffer are checked by the call itself on an empty
/// buffer. The transfers are then made one edge at a time, each by
/// `cw_reference` on that edge's own trajectory (timed in a one-slot
/// buffer on the stack: an edge's timing depends on its poses only, and an
/// orbit the whole path passes, each edge passes), into a one-slot buffer;
/// their delta-v are summed in order, as the library sums them.
///
/// Work: one edge set-up and one transfer per edge.
fn cw_preflight<R: Real>(
    t: &Trajectory<'_, R>,
    orbit: &Orbit<R>,
    len: usize,
) -> Result<(), TrajectoryError> {
    let n = t.edges().len();
    match t.cw_reference(orbit, &mut []) {
        Err(TrajectoryError::BufferTooSmall { .. }) | Ok(_) => {}
        Err(e) => return Err(e),
    }
    if len < n {
        return Err(TrajectoryError::BufferTooSmall { needed: n });
    }
    let mut total = R::ZERO;
    for (i, pair) in t.path().windows(2).enumerate() {
        let mut one = [EdgeTiming::default()];
        let single = Trajectory::new(pair, t.steering(), *t.limits(), &mut one)?;
        let mut impulse = [TwoImpulse::default()];
        total += single
            .cw_reference(orbit, &mut impulse)
            .map_err(|e| match e {
                TrajectoryError::TransferSingular { .. } => {
                    TrajectoryError::TransferSingular { edge: i }
                }
                other => other,
            })?;
    }
    if total.is_finite() {
        Ok(())
    } else {
        Err(TrajectoryError::TransferSingular {
            edge: n.saturating_sub(1),
        })
    }
}

/// `dqrrt_trajectory_cw_reference`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn cw_reference<P: Flight>(
    a: PathArgs<P>,
    orbit: *const P::Orbit,
    impulses: *mut P::Impulse,
    len: usize,
    delta_v_out: *mut P::R,
    index_out: *mut usize,
) -> Status {
    let checks = a
        .check_ptrs()
        .and_then(|()| check_ptr(orbit))
        .and_then(|()| check_buf(impulses, len))
        .and_then(|()| check_ptr(delta_v_out))
        .and_then(|()| check_opt(index_out));
    if let Err(s) = checks {
        return s;
    }
    let r = (|| {
        // SAFETY: forwarded contract; pointers checked.
        let t = unsafe { timed(&a)? };
        // SAFETY: checked; readable by the contract; same layout.
        let o: Orbit<P::R> = unsafe { read_as(orbit) };
        cw_preflight(&t, &o, len).map_err(fault)?;
        let n = t.edges().len();
        // SAFETY: `n <= len` (checked by `cw_preflight`); `impulses`
        // checked, writable by the contract.
        let out = unsafe { zeroed::<_, TwoImpulse<P::R>>(impulses, n) };
        let dv = after_checks(t.cw_reference(&o, out))?;
        // SAFETY: checked; writable by the contract.
        unsafe { delta_v_out.write(dv) };
        Ok(())
    })();
    // SAFETY: `index_out` checked.
    unsafe { finish(r, index_out) }
}

/// `dqrrt_cw_propagate`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn propagate<P: Flight>(
    orbit: *const P::Orbit,
    state: *const P::CwState,
    t: P::R,
    out: *mut P::CwState,
) -> Status {
    let checks = check_ptr(orbit)
        .and_then(|()| check_ptr(state))
        .and_then(|()| check_ptr(out));
    if let Err(s) = checks {
        return s;
    }
    // SAFETY: checked; readable by the contract; same layout.
    let (o, s): (Orbit<P::R>, CwState<P::R>) = unsafe { (read_as(orbit), read_as(state)) };
    match cw_propagate(&o, s.position, s.velocity, t) {
        Ok((position, velocity)) => {
            // SAFETY: checked; writable by the contract; same layout.
            unsafe { write_as(out, CwState { position, velocity }) };
            Status::Ok
        }
        Err(e) => fault(e).status,
    }
}

/// `dqrrt_cw_transfer`.
///
/// # Safety
/// See the exported function.
pub(crate) unsafe fn transfer<P: Flight>(
    orbit: *const P::Orbit,
    from: *const P::CwState,
    to: *const P::CwState,
    duration: P::R,
    out: *mut P::Impulse,
) -> Status {
    let checks = check_ptr(orbit)
        .and_then(|()| check_ptr(from))
        .and_then(|()| check_ptr(to))
        .and_then(|()| check_ptr(out));
    if let Err(s) = checks {
        return s;
    }
    // SAFETY: checked; readable by the contract; same layout.
    let o: Orbit<P::R> = unsafe { read_as(orbit) };
    // SAFETY: as above.
    let (a, b): (CwState<P::R>, CwState<P::R>) = unsafe { (read_as(from), read_as(to)) };
    match cw_transfer(&o, a.position, a.velocity, b.position, b.velocity, duration) {
        Ok(i) => {
            // SAFETY: checked; writable by the contract; same layout.
            unsafe { write_as(out, i) };
            Status::Ok
        }
        Err(e) => fault(e).status,
    }
}
