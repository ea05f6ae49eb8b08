//! The exported trajectory functions, double precision (`dqrrt_*`) and
//! their float twins (`dqrrt_*_f32`, the same contract on `float` values,
//! documented on the double function): rate limits, the orbit, timing a
//! path and sampling, evaluating and costing it, and the stand-alone
//! Clohessy-Wiltshire calls.
//!
//! Every function here only forwards to the precision-generic code in
//! `trajectory`. None of them takes a planner: a path is whatever poses the
//! caller passes, e.g. the best path `dqrrt_planner_path` copied out.
//! Taking a `const` path and its own buffers, every call is pure: calls
//! may run concurrently when they share no output or edge buffer.

// The path calls take the path, the steering, the limits and the edge
// buffer, then their own values and buffers: more than seven arguments.
#![allow(clippy::too_many_arguments)]

use crate::precision::{F32, F64};
use crate::trajectory::{self, PathArgs};
use crate::types::*;
use crate::types_trajectory::*;

// ---------------------------------------------------------------------------
// Double precision

/// Writes the rate limits a scenario without a `limits` block gets:
/// `v_max` 0.1 m/s, `w_max` 0.02 rad/s (1.15 deg/s), `a_max` 0.01 m/s^2,
/// `alpha_max` 0.002 rad/s^2 — the order of a proximity approach flown on
/// thrusters by a vehicle of a few tonnes. Set your vehicle's own.
///
/// Returns `OK`, or `NULL_POINTER` / `BAD_ALIGNMENT` for `out`.
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_rate_limits`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_rate_limits_default(out: *mut dqrrt_rate_limits) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::limits_default::<F64>(out) }
}

/// Checks that every limit is positive and finite, in the order `v_max`,
/// `w_max`, `a_max`, `alpha_max`: returns `OK`, or for the first bad one
/// `SPEED_LIMIT_INVALID`, `RATE_LIMIT_INVALID`,
/// `ACCELERATION_LIMIT_INVALID` or `ANGULAR_ACCELERATION_LIMIT_INVALID`
/// (what the path calls return for it); `NULL_POINTER` / `BAD_ALIGNMENT`
/// for `limits`. Writes nothing.
///
/// # Safety
/// `limits` is NULL or points to a readable `dqrrt_rate_limits`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_rate_limits_validate(
    limits: *const dqrrt_rate_limits,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::limits_validate::<F64>(limits) }
}

/// Writes the circular orbit of mean motion `mean_motion` (rad/s).
///
/// Errors (nothing written): `MEAN_MOTION_INVALID` unless `mean_motion` is
/// positive and finite with a normal, finite square; `NULL_POINTER` /
/// `BAD_ALIGNMENT` for `out`.
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_orbit`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_orbit_init(mean_motion: f64, out: *mut dqrrt_orbit) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::orbit::<F64>(mean_motion, false, out) }
}

/// Writes the circular orbit `altitude` metres above a spherical Earth
/// (`mu` = 3.986004418e14 m^3/s^2, radius 6378.137 km):
/// `n = sqrt(mu / (radius + altitude)^3)`, computed in double in both
/// precisions (400 km gives about 1.1314e-3 rad/s, a 92.6 min period).
///
/// Errors (nothing written): `ALTITUDE_INVALID` for a negative or
/// non-finite altitude, or one so high that `n` is no valid mean motion;
/// `NULL_POINTER` / `BAD_ALIGNMENT` for `out`.
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_orbit`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_orbit_at_altitude(
    altitude: f64,
    out: *mut dqrrt_orbit,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::orbit::<F64>(altitude, true, out) }
}

/// Times a path under rate limits: flies each edge (two consecutive poses,
/// joined by the planner's motion under `steering`) rest to rest, with the
/// fastest trapezoid (or triangle) profile whose speed, angular rate,
/// acceleration (the helix's centripetal part included) and angular
/// acceleration stay within `*limits`. Writes the `path_len - 1` edge
/// timings to `edges[0 .. path_len - 1)` and the total duration (s) to
/// `*duration_out`.
///
/// The path arguments, the same for every `dqrrt_trajectory_*` call (each
/// call times the path again: deterministic, a few edge set-ups per edge):
/// `path` holds `path_len` poses, start first, as `dqrrt_planner_path`
/// writes them (positions finite, quaternions unit to `sqrt(epsilon)`:
/// they are not normalised); `steering` is a `dqrrt_steering` value (the
/// planner's); `edges` has room for `edges_len >= path_len - 1` timings.
/// This call writes `edges` only when it succeeds; the other path calls
/// use it as their working memory: they write it (with these same timings)
/// once the timing succeeds, even if they then fail.
///
/// Checks, in this order: the pointers in parameter order (`NULL_POINTER`,
/// `BAD_ALIGNMENT`; `path` may be NULL when `path_len` is 0, `edges` when
/// `edges_len` is 0, and `index_out` is optional); `steering`
/// (`INVALID_ARGUMENT`, also for a `path_len` no memory can hold); the
/// limits (`SPEED_LIMIT_INVALID`, `RATE_LIMIT_INVALID`,
/// `ACCELERATION_LIMIT_INVALID`, `ANGULAR_ACCELERATION_LIMIT_INVALID`, the
/// first bad one); fewer than two poses (`PATH_TOO_SHORT`); a pose with a
/// non-finite number or a non-unit quaternion (`POSE_INVALID`);
/// `edges_len < path_len - 1` (`BUFFER_TOO_SMALL`); limits and lengths so
/// far apart that an edge's timing, the total or the path's extent
/// overflows (`TIMING_OVERFLOW`). On any error nothing is written, except
/// `*index_out` (when not NULL): the first bad pose's index with
/// `POSE_INVALID`, the edge's with `TIMING_OVERFLOW` (and with
/// `TRANSFER_SINGULAR` from `dqrrt_trajectory_cw_reference`).
///
/// Work: O(`path_len`): about four edge set-ups (a dual-quaternion log and
/// a profile search each) per edge.
///
/// # Safety
/// `path` is NULL or points to `path_len` readable poses; `limits` is NULL
/// or points to a readable `dqrrt_rate_limits`; `edges` is NULL or
/// writable for `edges_len` timings, not used by another call at the same
/// time; `duration_out` and `index_out` are NULL or writable. None of them
/// overlap.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_time(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    duration_out: *mut f64,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::time(a, duration_out, index_out) }
}

/// Writes to `*len_out` the number of samples `dqrrt_trajectory_sample`
/// writes for step `dt` (s): one at `t = 0`, one at every multiple of `dt`
/// inside an edge, and one at the end of every edge.
///
/// The path arguments and their errors as in `dqrrt_trajectory_time`
/// (`len_out` is checked after `edges`), then `TIME_STEP_INVALID` for a
/// `dt` that is not positive and finite and `TOO_MANY_SAMPLES` above
/// `DQRRT_TRAJECTORY_MAX_SAMPLES`. Work: the timing, then O(`path_len`).
///
/// # Safety
/// As `dqrrt_trajectory_time`; `len_out` and `index_out` are NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_sample_len(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    dt: f64,
    len_out: *mut usize,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::sample_len(a, dt, len_out, index_out) }
}

/// Samples the timed path on the grid of step `dt` (s) into `buf[0 ..
/// len)`, in time order (see `dqrrt_trajectory_sample_len`), and writes
/// the count to `*len_out`. A sample at an edge's end is that edge's end
/// state (at rest) at the node's pose exactly, up to the sign of the
/// quaternion (`dqrrt_edge_timing.orientation_sign`). With `orbit` (NULL
/// for none) the control acceleration is what the Clohessy-Wiltshire
/// equations leave to the thrusters; without, it is zero.
///
/// The path arguments and their errors as in `dqrrt_trajectory_time`
/// (then `orbit`, `buf`, which may be NULL when `len` is 0, and `len_out`
/// are checked), then `TIME_STEP_INVALID`, `TOO_MANY_SAMPLES`,
/// `MEAN_MOTION_INVALID` (an orbit `dqrrt_orbit_init` would refuse, or one
/// so fast for the path's scale that the control could overflow), and
/// `BUFFER_TOO_SMALL` when `len` is below the count: `*len_out` is then the
/// count. Pass `buf = NULL, len = 0` to ask for it. Nothing else is written
/// on an error (the edges: see `dqrrt_trajectory_time`).
///
/// Work: the timing, then one edge evaluation per sample.
///
/// # Safety
/// As `dqrrt_trajectory_time`; `orbit` is NULL or readable; `buf` is NULL
/// or writable for `len` samples; `len_out` and `index_out` are NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_sample(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    dt: f64,
    orbit: *const dqrrt_orbit,
    buf: *mut dqrrt_sample,
    len: usize,
    len_out: *mut usize,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::sample(a, dt, orbit, buf, len, len_out, index_out) }
}

/// Writes the state of the timed path at time `t` (s; clamped into `[0,
/// duration]`, NaN taken as 0) to `*out`. At a phase boundary, an edge's
/// end included, the state is that phase's end (the acceleration's left
/// limit), except at `t = 0`. `orbit` as in `dqrrt_trajectory_sample`.
///
/// The path arguments and their errors as in `dqrrt_trajectory_time`
/// (then `orbit` and `out` are checked), then `MEAN_MOTION_INVALID`.
/// Work: the timing, then a binary search over the edges and one edge
/// evaluation.
///
/// # Safety
/// As `dqrrt_trajectory_time`; `orbit` is NULL or readable; `out` and
/// `index_out` are NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_state_at(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    t: f64,
    orbit: *const dqrrt_orbit,
    out: *mut dqrrt_sample,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::state_at(a, t, orbit, out, index_out) }
}

/// Costs the timed path in relative orbital motion: writes each edge's
/// effort under `*orbit` to `per_edge[0 .. path_len - 1)` and the totals
/// to `*total_out`. The delta-v is `integral |u| dt`, `u` the control
/// acceleration of the Clohessy-Wiltshire equations along the timed motion
/// (the accelerations that start and stop each edge included), by 16
/// panels of three-point Gauss-Legendre per phase of each edge; the peak is
/// the largest `|u|` over those nodes and the phases' ends.
///
/// The path arguments and their errors as in `dqrrt_trajectory_time`
/// (then `orbit`, required, `per_edge`, which may be NULL when `len` is 0,
/// and `total_out` are checked), then `MEAN_MOTION_INVALID` and
/// `BUFFER_TOO_SMALL` (`len < path_len - 1`). Work: the timing, then at
/// most 150 edge evaluations per edge.
///
/// # Safety
/// As `dqrrt_trajectory_time`; `orbit` is NULL or readable; `per_edge` is
/// NULL or writable for `len` efforts; `total_out` and `index_out` are
/// NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_effort(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    orbit: *const dqrrt_orbit,
    per_edge: *mut dqrrt_edge_effort,
    len: usize,
    total_out: *mut dqrrt_effort,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::effort(a, orbit, per_edge, len, total_out, index_out) }
}

/// The propellant reference: the two-impulse Clohessy-Wiltshire transfers
/// between consecutive nodes, at rest at both ends, each taking its edge's
/// duration, written to `impulses[0 .. path_len - 1)`, and the sum of their
/// delta-v (m/s) to `*delta_v_out`. An edge of zero duration needs no
/// impulse. The transfers coast on natural motion, not on the planned
/// path, and may cross keep-out zones: a reference for what the timing
/// costs on free arcs, not a trajectory to fly.
///
/// The path arguments and their errors as in `dqrrt_trajectory_time`
/// (then `orbit`, required, `impulses`, which may be NULL when `len` is 0,
/// and `delta_v_out` are checked), then `MEAN_MOTION_INVALID`,
/// `BUFFER_TOO_SMALL` (`len < path_len - 1`) and `TRANSFER_SINGULAR`
/// (`*index_out` = the first edge whose duration `dqrrt_cw_transfer`
/// refuses, or the last edge when the sum overflows). Work: the timing,
/// then about two edge set-ups and two transfers per edge.
///
/// # Safety
/// As `dqrrt_trajectory_time`; `orbit` is NULL or readable; `impulses` is
/// NULL or writable for `len` transfers; `delta_v_out` and `index_out` are
/// NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_cw_reference(
    path: *const dqrrt_pose,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits,
    edges: *mut dqrrt_edge_timing,
    edges_len: usize,
    orbit: *const dqrrt_orbit,
    impulses: *mut dqrrt_two_impulse,
    len: usize,
    delta_v_out: *mut f64,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F64> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::cw_reference(a, orbit, impulses, len, delta_v_out, index_out) }
}

/// The natural motion: writes to `*out` the state `t` seconds after
/// `*state` (Hill frame) under the Clohessy-Wiltshire equations
/// `x'' = 3 n^2 x + 2 n y'`, `y'' = -2 n x'`, `z'' = -n^2 z`, in closed
/// form (the state-transition matrix; `t` may be negative).
///
/// Errors (nothing written): `NULL_POINTER` / `BAD_ALIGNMENT` for `orbit`,
/// `state`, `out`, in that order; `MEAN_MOTION_INVALID` for an orbit
/// `dqrrt_orbit_init` would refuse; `STATE_INVALID` for a non-finite state
/// or `t`, or a result that overflows.
///
/// # Safety
/// `orbit` and `state` are NULL or readable, `out` is NULL or writable
/// (it may be `state`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_cw_propagate(
    orbit: *const dqrrt_orbit,
    state: *const dqrrt_cw_state,
    t: f64,
    out: *mut dqrrt_cw_state,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::propagate::<F64>(orbit, state, t, out) }
}

/// The two-impulse Clohessy-Wiltshire transfer from `*from` to `*to`
/// (Hill frame) in `duration` seconds: `dv1 = Phi_rv^-1 (r_to - Phi_rr
/// r_from) - v_from`, then the natural motion, then `dv2 = v_to - v(duration)`;
/// written to `*out`.
///
/// Errors (nothing written): `NULL_POINTER` / `BAD_ALIGNMENT` for `orbit`,
/// `from`, `to`, `out`, in that order; `MEAN_MOTION_INVALID`;
/// `STATE_INVALID` for a non-finite state; `TRANSFER_SINGULAR` for a
/// duration that is not positive and finite, or at which `Phi_rv` is
/// singular to the format's precision (reciprocal condition below
/// `sqrt(epsilon)`: near `sin(n T) = 0` across track, near `n T = 2 pi k`,
/// about 8.839 and 15.364 rad, ... in plane), or impulses that overflow.
///
/// # Safety
/// `orbit`, `from` and `to` are NULL or readable, `out` is NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_cw_transfer(
    orbit: *const dqrrt_orbit,
    from: *const dqrrt_cw_state,
    to: *const dqrrt_cw_state,
    duration: f64,
    out: *mut dqrrt_two_impulse,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::transfer::<F64>(orbit, from, to, duration, out) }
}

// ---------------------------------------------------------------------------
// Single precision

/// Float twin of `dqrrt_rate_limits_default` (the same values, rounded to
/// float).
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_rate_limits_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_rate_limits_default_f32(
    out: *mut dqrrt_rate_limits_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::limits_default::<F32>(out) }
}

/// Float twin of `dqrrt_rate_limits_validate`.
///
/// # Safety
/// `limits` is NULL or points to a readable `dqrrt_rate_limits_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_rate_limits_validate_f32(
    limits: *const dqrrt_rate_limits_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::limits_validate::<F32>(limits) }
}

/// Float twin of `dqrrt_orbit_init`.
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_orbit_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_orbit_init_f32(
    mean_motion: f32,
    out: *mut dqrrt_orbit_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::orbit::<F32>(mean_motion, false, out) }
}

/// Float twin of `dqrrt_orbit_at_altitude` (the mean motion is computed in
/// double, then rounded to float).
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_orbit_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_orbit_at_altitude_f32(
    altitude: f32,
    out: *mut dqrrt_orbit_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::orbit::<F32>(altitude, true, out) }
}

/// Float twin of `dqrrt_trajectory_time`.
///
/// # Safety
/// As `dqrrt_trajectory_time`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_time_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    duration_out: *mut f32,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::time(a, duration_out, index_out) }
}

/// Float twin of `dqrrt_trajectory_sample_len`.
///
/// # Safety
/// As `dqrrt_trajectory_sample_len`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_sample_len_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    dt: f32,
    len_out: *mut usize,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::sample_len(a, dt, len_out, index_out) }
}

/// Float twin of `dqrrt_trajectory_sample`.
///
/// # Safety
/// As `dqrrt_trajectory_sample`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_sample_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    dt: f32,
    orbit: *const dqrrt_orbit_f32,
    buf: *mut dqrrt_sample_f32,
    len: usize,
    len_out: *mut usize,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::sample(a, dt, orbit, buf, len, len_out, index_out) }
}

/// Float twin of `dqrrt_trajectory_state_at`.
///
/// # Safety
/// As `dqrrt_trajectory_state_at`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_state_at_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    t: f32,
    orbit: *const dqrrt_orbit_f32,
    out: *mut dqrrt_sample_f32,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::state_at(a, t, orbit, out, index_out) }
}

/// Float twin of `dqrrt_trajectory_effort`.
///
/// # Safety
/// As `dqrrt_trajectory_effort`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_effort_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    orbit: *const dqrrt_orbit_f32,
    per_edge: *mut dqrrt_edge_effort_f32,
    len: usize,
    total_out: *mut dqrrt_effort_f32,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::effort(a, orbit, per_edge, len, total_out, index_out) }
}

/// Float twin of `dqrrt_trajectory_cw_reference`.
///
/// # Safety
/// As `dqrrt_trajectory_cw_reference`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_trajectory_cw_reference_f32(
    path: *const dqrrt_pose_f32,
    path_len: usize,
    steering: u32,
    limits: *const dqrrt_rate_limits_f32,
    edges: *mut dqrrt_edge_timing_f32,
    edges_len: usize,
    orbit: *const dqrrt_orbit_f32,
    impulses: *mut dqrrt_two_impulse_f32,
    len: usize,
    delta_v_out: *mut f32,
    index_out: *mut usize,
) -> dqrrt_status {
    let a = PathArgs::<F32> {
        path,
        path_len,
        steering,
        limits,
        edges,
        edges_len,
    };
    // SAFETY: forwarded contract.
    unsafe { trajectory::cw_reference(a, orbit, impulses, len, delta_v_out, index_out) }
}

/// Float twin of `dqrrt_cw_propagate`.
///
/// # Safety
/// As `dqrrt_cw_propagate`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_cw_propagate_f32(
    orbit: *const dqrrt_orbit_f32,
    state: *const dqrrt_cw_state_f32,
    t: f32,
    out: *mut dqrrt_cw_state_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::propagate::<F32>(orbit, state, t, out) }
}

/// Float twin of `dqrrt_cw_transfer`.
///
/// # Safety
/// As `dqrrt_cw_transfer`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_cw_transfer_f32(
    orbit: *const dqrrt_orbit_f32,
    from: *const dqrrt_cw_state_f32,
    to: *const dqrrt_cw_state_f32,
    duration: f32,
    out: *mut dqrrt_two_impulse_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { trajectory::transfer::<F32>(orbit, from, to, duration, out) }
}
