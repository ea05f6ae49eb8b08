//! The exported functions: double precision (`dqrrt_*`) and the ones that
//! do not depend on the precision (version, names).
//!
//! Every function here only checks its pointers and forwards to the
//! precision-generic code in `state` (and `block` for the sizes).

use crate::block;
use crate::precision::F64;
use crate::state::{self, Which};
use crate::types::*;
use core::ffi::{c_char, c_void};

// ---------------------------------------------------------------------------
// Version and names (precision-independent)

/// Parses a decimal `u32` at compile time (the `CARGO_PKG_VERSION_*`
/// strings); an unparsable string gives 0.
const fn parse_u32(s: &str) -> u32 {
    let mut b = s.as_bytes();
    let mut v: u32 = 0;
    while let [d, rest @ ..] = b {
        if !d.is_ascii_digit() {
            return 0;
        }
        v = v.saturating_mul(10).saturating_add((*d - b'0') as u32);
        b = rest;
    }
    v
}

const VERSION: u32 = parse_u32(env!("CARGO_PKG_VERSION_MAJOR")) * 1_000_000
    + parse_u32(env!("CARGO_PKG_VERSION_MINOR")) * 1_000
    + parse_u32(env!("CARGO_PKG_VERSION_PATCH"));

const VERSION_STRING: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// The library version as `major * 1000000 + minor * 1000 + patch`
/// (0.1.0 is 1000), taken from the crate manifest at compile time. Compare
/// it with the header you compiled against; the C API follows semantic
/// versioning.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_version() -> u32 {
    VERSION
}

/// The library version as a static NUL-terminated string, e.g. `"0.1.0"`.
/// Never NULL; do not free it.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_version_string() -> *const c_char {
    VERSION_STRING.as_ptr().cast()
}

/// The name of a status value (e.g. `"BUFFER_TOO_SMALL"`) as a static
/// NUL-terminated string; `"UNKNOWN"` for a number that is not a status.
/// Takes `int32_t` so any number is safe to pass. Never NULL.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_status_name(status: i32) -> *const c_char {
    let s: &str = match status {
        0 => "OK\0",
        1 => "NULL_POINTER\0",
        2 => "BAD_ALIGNMENT\0",
        3 => "BUFFER_TOO_SMALL\0",
        4 => "INVALID_CONFIG\0",
        5 => "START_IN_COLLISION\0",
        6 => "GOAL_IN_COLLISION\0",
        7 => "CAPACITY_REACHED\0",
        8 => "NO_SOLUTION\0",
        9 => "WRONG_STATE\0",
        10 => "NOT_INITIALIZED\0",
        11 => "MEMORY_MOVED\0",
        12 => "INVALID_ARGUMENT\0",
        13 => "SPEED_LIMIT_INVALID\0",
        14 => "RATE_LIMIT_INVALID\0",
        15 => "ACCELERATION_LIMIT_INVALID\0",
        16 => "ANGULAR_ACCELERATION_LIMIT_INVALID\0",
        17 => "MEAN_MOTION_INVALID\0",
        18 => "ALTITUDE_INVALID\0",
        19 => "PATH_TOO_SHORT\0",
        20 => "POSE_INVALID\0",
        21 => "TIMING_OVERFLOW\0",
        22 => "TIME_STEP_INVALID\0",
        23 => "TOO_MANY_SAMPLES\0",
        24 => "STATE_INVALID\0",
        25 => "TRANSFER_SINGULAR\0",
        _ => "UNKNOWN\0",
    };
    s.as_ptr().cast()
}

/// The name of a configuration field value (e.g. `"MAX_STEP"`) as a static
/// NUL-terminated string; `"UNKNOWN"` for a number that is not a field.
/// Never NULL.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_config_field_name(field: i32) -> *const c_char {
    let s: &str = match field {
        0 => "NONE\0",
        1 => "MAX_NODES\0",
        2 => "MAX_KEEP_OUT\0",
        3 => "BOUNDS\0",
        4 => "MAX_STEP\0",
        5 => "GOAL_BIAS\0",
        6 => "W_T\0",
        7 => "W_R\0",
        8 => "EDGE_RESOLUTION\0",
        9 => "REWIRE\0",
        10 => "REWIRE_RADIUS\0",
        11 => "REWIRE_GAMMA\0",
        12 => "MAX_NEIGHBOURS\0",
        13 => "STEERING\0",
        14 => "START\0",
        15 => "GOAL\0",
        16 => "GOAL_TOLERANCE\0",
        17 => "KEEP_OUT\0",
        18 => "INDEX\0",
        19 => "BODY\0",
        20 => "ELLIPSOID\0",
        21 => "MAX_BODY_SPHERES\0",
        22 => "MAX_ELLIPSOIDS\0",
        23 => "APPROACH_INVALID\0",
        24 => "ALIGNMENT_INVALID\0",
        25 => "KEEP_IN_INVALID\0",
        26 => "KEEP_OUT_CONE_INVALID\0",
        99 => "OTHER\0",
        _ => "UNKNOWN\0",
    };
    s.as_ptr().cast()
}

// ---------------------------------------------------------------------------
// Double precision

/// Bytes of memory a double-precision planner with these capacities and no
/// room for body spheres or keep-out ellipsoids needs (header, `max_nodes`
/// tree nodes, the grid index's 6 bytes per node, `max_keep_out` zones):
/// `dqrrt_planner_size_for` of a configuration whose `max_body_spheres` and
/// `max_ellipsoids` are 0. Returns 0 when no planner can have them
/// (`max_nodes` 0 or above 2097151, or the size overflows `size_t`). Pure;
/// the same on every call.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_planner_size(max_nodes: u32, max_keep_out: u32) -> usize {
    block::block_size::<F64>(block::Caps {
        nodes: max_nodes,
        keep_out: max_keep_out,
        body: 0,
        ellipsoids: 0,
    })
}

/// Bytes of memory `dqrrt_planner_init` needs for this configuration: from
/// its capacities `max_nodes`, `max_keep_out`, `max_body_spheres` and
/// `max_ellipsoids` only (the other fields are not read or checked). With
/// `max_body_spheres` and `max_ellipsoids` both 0 it is
/// `dqrrt_planner_size(max_nodes, max_keep_out)`; with either above 0 the
/// block also holds the body spheres and ellipsoids and a larger header
/// (see the C API's README for the figures). Returns 0 for a NULL or
/// misaligned `cfg` and when no planner can have these capacities. Pure.
///
/// # Safety
/// `cfg` is NULL or points to a readable `dqrrt_config`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_size_for(cfg: *const dqrrt_config) -> usize {
    // SAFETY: forwarded contract.
    unsafe { state::size_for::<F64>(cfg) }
}

/// The alignment (bytes, a power of two) the memory block of a
/// double-precision planner needs. `malloc` and `static uint64_t` arrays
/// satisfy it on common targets; init checks it.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_planner_align() -> usize {
    block::block_align::<F64>()
}

/// Writes the default configuration: the scenario files' planner settings
/// (`max_step` 8, `goal_bias` 0.05, `w_t` 1, `w_r` 10, `edge_resolution`
/// 0.5, fixed `rewire_radius` 20, `rewire_gamma` 20 (untuned),
/// `max_neighbours` 64, seed 1, screw steering), `max_nodes` 4096,
/// `max_keep_out` 64, `max_body_spheres` and `max_ellipsoids` 0 (a point
/// chaser among spheres), and their bounds `[0, 100]^3` m. Set the bounds
/// of your own problem.
///
/// Returns `OK`, or `NULL_POINTER` / `BAD_ALIGNMENT` for `out`.
///
/// # Safety
/// `out` is NULL or points to writable memory for one `dqrrt_config`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_config_default(out: *mut dqrrt_config) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::config_default::<F64>(out) }
}

/// Checks a configuration without any memory: writes the first invalid
/// field to `*field_out` (`DQRRT_CONFIG_FIELD_NONE` when valid) and returns
/// `OK` or `INVALID_CONFIG`. Use it to learn which field made
/// `dqrrt_planner_init` return `INVALID_CONFIG`; it makes exactly init's
/// checks.
///
/// Returns `NULL_POINTER` / `BAD_ALIGNMENT` for `cfg` or `field_out`
/// (nothing written then).
///
/// # Safety
/// `cfg` is NULL or points to a readable `dqrrt_config`; `field_out` is NULL
/// or points to a writable `dqrrt_config_field`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_config_check(
    cfg: *const dqrrt_config,
    field_out: *mut dqrrt_config_field,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::config_check::<F64>(cfg, field_out) }
}

/// Makes a planner in caller memory. On `OK`, `*out` is the handle (the
/// same address as `mem`); the planner has the configuration and no
/// keep-out zones, and waits for `dqrrt_planner_set_start_goal`.
///
/// Checks, in this order: `mem`, `out`, `cfg` not NULL (`NULL_POINTER`);
/// `out`, `mem` (to `dqrrt_planner_align()`) and `cfg` aligned
/// (`BAD_ALIGNMENT`); the configuration (`INVALID_CONFIG`, field from
/// `dqrrt_config_check`); `len >= dqrrt_planner_size_for(cfg)`
/// (`BUFFER_TOO_SMALL`). On any error nothing is written: a live planner
/// already in `mem` stays usable.
///
/// Work: O(`max_nodes`) (every node slot is initialised), plus a
/// validation on a one-node planner built on the stack (the call used
/// 6.6 KB of stack on x86_64).
///
/// Init may be called again on the same memory at any time to start over
/// (no deinit needed: the planner owns no other resource).
///
/// # Safety
/// `mem` is NULL or valid for reads and writes of `len` bytes, and from a
/// successful init until `dqrrt_planner_deinit` (or the memory's reuse) it
/// is used only through the handle: not read, written, moved or freed by
/// the caller. `cfg` is NULL or points to a readable `dqrrt_config`; `out`
/// is NULL or points to a writable `dqrrt_planner *`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_init(
    mem: *mut c_void,
    len: usize,
    cfg: *const dqrrt_config,
    out: *mut *mut dqrrt_planner,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::init::<F64>(mem.cast(), len, cfg, out.cast()) }
}

/// Copies `n` keep-out zones into the planner (after those added before):
/// every body sphere (the body origin, for a point chaser) must stay
/// farther than its radius from each zone. `zones` may be NULL when `n` is
/// 0 (then nothing happens).
///
/// Errors: `CAPACITY_REACHED` when the total would exceed `max_keep_out`;
/// `INVALID_CONFIG` (field `KEEP_OUT`) for a zone with a non-finite center
/// or a radius that is not positive and finite. After the start and goal
/// are set, the planner is rebuilt with the new zones (the tree restarts
/// from the seed), so also `START_IN_COLLISION` / `GOAL_IN_COLLISION`. On
/// any error no zone is added and the planner is as it was.
///
/// Work: O(n), plus O(zones) to re-validate when rebuilding.
///
/// # Safety
/// `p` is NULL or a handle from `dqrrt_planner_init` (see its contract)
/// not used concurrently by another call; `zones` is NULL or points to `n`
/// readable `dqrrt_sphere`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out(
    p: *mut dqrrt_planner,
    zones: *const dqrrt_sphere,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out::<F64>(p.cast(), zones, n) }
}

/// Copies `n` body spheres of the chaser into the planner (after those
/// added before): `center` is the sphere's offset in the **body** frame
/// (m), `radius` its radius (m). A pose is then valid when every body
/// sphere, placed by the pose's attitude and position, is farther than its
/// radius from every keep-out zone and ellipsoid; the bounds still
/// constrain the body origin (the pose's position) only. No body sphere
/// (the default) is a point chaser. `spheres` may be NULL when `n` is 0
/// (then nothing happens).
///
/// Errors: `CAPACITY_REACHED` when the total would exceed
/// `max_body_spheres` (always, for `n > 0`, when it is 0);
/// `INVALID_CONFIG` (field `BODY`) for a sphere with a non-finite offset or
/// a radius that is not positive and finite, or a body whose extent (the
/// largest `|offset| + radius`) overflows. After the start and goal are
/// set, the planner is rebuilt with the new body (the tree restarts from
/// the seed), so also `START_IN_COLLISION` / `GOAL_IN_COLLISION` (field
/// `START` / `GOAL`) when the body at the start or goal pose meets a zone
/// or an ellipsoid. On any error no sphere is added and the planner is as
/// it was.
///
/// Work: O(body spheres), plus O(body spheres x (zones + ellipsoids)) to
/// re-validate when rebuilding.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `spheres` is NULL or points to
/// `n` readable `dqrrt_sphere`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_body_spheres(
    p: *mut dqrrt_planner,
    spheres: *const dqrrt_sphere,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_body_spheres::<F64>(p.cast(), spheres, n) }
}

/// Copies `n` keep-out ellipsoids into the planner (after those added
/// before). Every body sphere (the body origin, for a point chaser) must
/// stay farther than its radius from each; the test is on a proven lower
/// bound of the distance, so it is conservative. `ellipsoids` may be NULL
/// when `n` is 0 (then nothing happens).
///
/// Errors: `CAPACITY_REACHED` when the total would exceed `max_ellipsoids`
/// (always, for `n > 0`, when it is 0); `INVALID_CONFIG` (field
/// `ELLIPSOID`) for an ellipsoid with a non-finite center, a semi-axis that
/// is not positive and finite, or an orientation that cannot be normalised
/// (zero, not finite, too small or too large). After the start and goal
/// are set, the planner is rebuilt (the tree restarts from the seed), so
/// also `START_IN_COLLISION` / `GOAL_IN_COLLISION`. On any error no
/// ellipsoid is added and the planner is as it was.
///
/// Work: O(n), plus O(body spheres x (zones + ellipsoids)) to re-validate
/// when rebuilding.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `ellipsoids` is NULL or points
/// to `n` readable `dqrrt_ellipsoid`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out_ellipsoids(
    p: *mut dqrrt_planner,
    ellipsoids: *const dqrrt_ellipsoid,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out_ellipsoids::<F64>(p.cast(), ellipsoids, n) }
}

/// Sets the docking corridor (and its alignment cone unless
/// `approach->alignment_half_angle` is 0), replacing any set before. Within
/// `radius` of `port` the chaser's docking point `t + R(q) body_point`
/// stays within `half_angle` of `axis` (apex at the port), and `R(q)
/// body_axis` within `alignment_half_angle` of `-axis`; checked along the
/// continuous motion of every edge (the library's `ConstrainedWorld`).
///
/// Errors: `NULL_POINTER` / `BAD_ALIGNMENT` for `approach`;
/// `INVALID_CONFIG`, field `APPROACH_INVALID` for a non-finite port or
/// docking point, an axis that cannot be normalised, a half-angle outside
/// `(0, pi)` or a radius that is not positive and finite, field
/// `ALIGNMENT_INVALID` for a body axis that cannot be normalised or an
/// alignment half-angle outside `(0, pi)` (other than 0). In READY the
/// planner is rebuilt (the tree restarts from the seed), so also
/// `INVALID_CONFIG` with field `START` / `GOAL` when the start or goal
/// breaks the corridor or the alignment. On any error the approach and the
/// planner are as they were.
///
/// Work: O(1), plus a re-validation (O(zones + body x shapes + cones))
/// when rebuilding.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `approach` is NULL or points to
/// a readable `dqrrt_approach`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_approach(
    p: *mut dqrrt_planner,
    approach: *const dqrrt_approach,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_approach::<F64>(p.cast(), Some(approach)) }
}

/// Removes the docking corridor (nothing happens without one but the
/// rebuild in READY). Errors: those of the handle; in READY a rebuild that
/// cannot fail for a problem that was valid with the corridor.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_clear_approach(p: *mut dqrrt_planner) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_approach::<F64>(p.cast(), None) }
}

/// Copies `n` keep-in cones into the planner (after those added before):
/// the angle between `R(q) body_axis` and `target - t` stays at most
/// `half_angle` along every edge. `cones` may be NULL when `n` is 0 (then
/// nothing happens). Room for `DQRRT_MAX_CONES` (16) is in every block.
///
/// Errors: `INVALID_CONFIG`, field `KEEP_IN_INVALID`, for a cone with an
/// axis that cannot be normalised, a non-finite target or a half-angle
/// outside `(0, pi)`, or when more than 16 would be stored; in READY the
/// planner is rebuilt, so also `INVALID_CONFIG` with field `START` /
/// `GOAL` when the start or goal breaks a cone. On any error no cone is
/// added and the planner is as it was.
///
/// Work: O(n), plus a re-validation when rebuilding.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `cones` is NULL or points to `n`
/// readable `dqrrt_keep_in`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_in_cones(
    p: *mut dqrrt_planner,
    cones: *const dqrrt_keep_in,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_in_cones::<F64>(p.cast(), cones, n) }
}

/// Copies `n` keep-out cones into the planner (after those added before):
/// the angle between `R(q) body_axis` and the fixed `direction` stays at
/// least `half_angle` along every edge (decided in closed form). `cones`
/// may be NULL when `n` is 0. Room for `DQRRT_MAX_CONES` (16) is in every
/// block.
///
/// Errors: `INVALID_CONFIG`, field `KEEP_OUT_CONE_INVALID`, for a cone with
/// an axis or direction that cannot be normalised or a half-angle outside
/// `(0, pi)`, or when more than 16 would be stored; in READY as for
/// `dqrrt_planner_add_keep_in_cones`. On any error no cone is added and the
/// planner is as it was.
///
/// Work: O(n), plus a re-validation when rebuilding.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `cones` is NULL or points to `n`
/// readable `dqrrt_keep_out_cone`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out_cones(
    p: *mut dqrrt_planner,
    cones: *const dqrrt_keep_out_cone,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out_cones::<F64>(p.cast(), cones, n) }
}

/// Sets the start, goal and goal region, and (re)starts the tree from the
/// start with the seed: the planner becomes ready to run. May be called
/// again to plan a new problem with the same zones.
///
/// The quaternions need not be unit (they are normalised) but must not be
/// zero. Errors: `INVALID_CONFIG` (field `START`, `GOAL` or
/// `GOAL_TOLERANCE` from `dqrrt_planner_last_error_field`) for a
/// non-finite or zero pose, a pose outside the bounds, or an out-of-plane
/// rotation in a planar problem; `START_IN_COLLISION`, `GOAL_IN_COLLISION`
/// (field `START` / `GOAL`) when the chaser at that pose (its body spheres,
/// or its origin without a body) meets a keep-out zone or ellipsoid. On any
/// error the planner is as it was.
///
/// Work: O(zones), times the body spheres with a body, plus the
/// ellipsoids'.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `start`, `goal`, `tol` are NULL
/// or point to readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_start_goal(
    p: *mut dqrrt_planner,
    start: *const dqrrt_pose,
    goal: *const dqrrt_pose,
    tol: *const dqrrt_goal_tolerance,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_start_goal::<F64>(p.cast(), start, goal, tol) }
}

/// Runs `iterations` RRT* iterations and, when `progress_out` is not NULL,
/// writes the progress after them.
///
/// Work is bounded: each iteration is one sample, two nearest-neighbour
/// scans (O(nodes)), at most `2 max_neighbours + 1` edge checks of
/// O(edge length / `edge_resolution` x zones) each, and an O(nodes) cost
/// update. No clock, no callback: call it with a small `iterations` to
/// spread planning over control cycles. A full tree is not an error
/// (`progress.full`; iterations then only rewire).
///
/// Errors: `WRONG_STATE` before `dqrrt_planner_set_start_goal`;
/// `BAD_ALIGNMENT` for `progress_out`.
///
/// # Safety
/// `p` as in `dqrrt_planner_add_keep_out`; `progress_out` is NULL or points
/// to a writable `dqrrt_progress`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_run(
    p: *mut dqrrt_planner,
    iterations: u32,
    progress_out: *mut dqrrt_progress,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::run::<F64>(p.cast(), iterations, progress_out) }
}

/// Writes the planner's progress. Does not change the planner.
///
/// Errors: `WRONG_STATE` before the start and goal are set.
///
/// # Safety
/// `p` is NULL or a handle from `dqrrt_planner_init` that no other call is
/// changing at the same time (concurrent `const` calls are fine); `out` is
/// NULL or points to a writable `dqrrt_progress`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_progress(
    p: *const dqrrt_planner,
    out: *mut dqrrt_progress,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::progress::<F64>(p.cast(), out) }
}

/// Copies the best path's tree nodes, start first, goal-region node last,
/// into `buf[0..len)`. Consecutive poses are joined by the planner's edges
/// (screw or decoupled motions): use `dqrrt_planner_dense_path` for the
/// motion itself.
///
/// `*len_out` is the number of poses written on `OK`, and the number needed
/// on `BUFFER_TOO_SMALL` (then nothing is written). Pass `buf = NULL,
/// len = 0` to ask for the length. Errors: `NO_SOLUTION` while unsolved,
/// `WRONG_STATE` before start/goal, `NULL_POINTER` for `len_out` (or `buf`
/// with `len > 0`). Does not change the planner. Work: O(path length).
///
/// # Safety
/// `p` as in `dqrrt_planner_progress`; `buf` is NULL or writable for `len`
/// poses; `len_out` is NULL or points to a writable `size_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_path(
    p: *const dqrrt_planner,
    buf: *mut dqrrt_pose,
    len: usize,
    len_out: *mut usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::path::<F64>(p.cast(), Which::Nodes, buf, len, len_out) }
}

/// Copies the best path sampled along its edges (the actual screw or
/// decoupled motion), start first, every tree node included, consecutive
/// positions at most `spacing` metres apart in arc length.
///
/// As `dqrrt_planner_path`, plus `INVALID_ARGUMENT` for a `spacing` that is
/// not positive and finite. Work: O(number of poses).
///
/// # Safety
/// As `dqrrt_planner_path`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_dense_path(
    p: *const dqrrt_planner,
    spacing: f64,
    buf: *mut dqrrt_pose,
    len: usize,
    len_out: *mut usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::path::<F64>(p.cast(), Which::Dense(spacing), buf, len, len_out) }
}

/// Forgets the tree (keeping the configuration, zones, start and goal) and
/// restarts the random stream from the seed: the next runs repeat the first
/// ones bit for bit. Errors: `WRONG_STATE` before start/goal. Work: O(1).
///
/// # Safety
/// As `dqrrt_planner_add_keep_out`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_reset(p: *mut dqrrt_planner) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::reset::<F64>(p.cast()) }
}

/// Writes the field named by the last failed `dqrrt_planner_add_keep_out`
/// or `dqrrt_planner_set_start_goal` on this planner, and
/// `DQRRT_CONFIG_FIELD_NONE` after a successful one (or right after init).
///
/// # Safety
/// As `dqrrt_planner_progress`; `out` is NULL or points to a writable
/// `dqrrt_config_field`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_last_error_field(
    p: *const dqrrt_planner,
    out: *mut dqrrt_config_field,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::last_error_field::<F64>(p.cast(), out) }
}

/// Ends the planner: later calls with this handle return `NOT_INITIALIZED`
/// and the memory may be reused or freed. Optional (the planner owns
/// nothing else); it turns use-after-release into an error code.
///
/// # Safety
/// As `dqrrt_planner_add_keep_out`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_deinit(p: *mut dqrrt_planner) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::deinit::<F64>(p.cast()) }
}
