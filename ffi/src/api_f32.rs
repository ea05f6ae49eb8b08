//! The exported functions in single precision (`dqrrt_*_f32`): the same
//! contract as their double twins in `api` (documented there and in the
//! header), on `float` values and a `dqrrt_planner_f32` handle. A handle of
//! one precision passed to the other's functions is refused with
//! `NOT_INITIALIZED`.

use crate::block;
use crate::precision::F32;
use crate::state::{self, Which};
use crate::types::*;
use core::ffi::c_void;

/// Float twin of `dqrrt_planner_size` (smaller nodes: 46 bytes with the
/// index instead of 78).
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_planner_size_f32(max_nodes: u32, max_keep_out: u32) -> usize {
    block::block_size::<F32>(block::Caps {
        nodes: max_nodes,
        keep_out: max_keep_out,
        body: 0,
        ellipsoids: 0,
    })
}

/// Float twin of `dqrrt_planner_size_for`.
///
/// # Safety
/// `cfg` is NULL or points to a readable `dqrrt_config_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_size_for_f32(cfg: *const dqrrt_config_f32) -> usize {
    // SAFETY: forwarded contract.
    unsafe { state::size_for::<F32>(cfg) }
}

/// Float twin of `dqrrt_planner_align`.
#[unsafe(no_mangle)]
pub extern "C" fn dqrrt_planner_align_f32() -> usize {
    block::block_align::<F32>()
}

/// Float twin of `dqrrt_config_default` (the same values, rounded to
/// float).
///
/// # Safety
/// `out` is NULL or points to a writable `dqrrt_config_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_config_default_f32(out: *mut dqrrt_config_f32) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::config_default::<F32>(out) }
}

/// Float twin of `dqrrt_config_check`.
///
/// # Safety
/// `cfg` is NULL or points to a readable `dqrrt_config_f32`; `field_out`
/// is NULL or points to a writable `dqrrt_config_field`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_config_check_f32(
    cfg: *const dqrrt_config_f32,
    field_out: *mut dqrrt_config_field,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::config_check::<F32>(cfg, field_out) }
}

/// Float twin of `dqrrt_planner_init`; `mem` must hold
/// `dqrrt_planner_size_f32(...)` bytes aligned to `dqrrt_planner_align_f32()`.
///
/// # Safety
/// As `dqrrt_planner_init`, with a `dqrrt_config_f32` and a
/// `dqrrt_planner_f32 *` out-parameter.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_init_f32(
    mem: *mut c_void,
    len: usize,
    cfg: *const dqrrt_config_f32,
    out: *mut *mut dqrrt_planner_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::init::<F32>(mem.cast(), len, cfg, out.cast()) }
}

/// Float twin of `dqrrt_planner_add_keep_out`.
///
/// # Safety
/// As `dqrrt_planner_add_keep_out`, with `dqrrt_sphere_f32` zones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out_f32(
    p: *mut dqrrt_planner_f32,
    zones: *const dqrrt_sphere_f32,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out::<F32>(p.cast(), zones, n) }
}

/// Float twin of `dqrrt_planner_add_body_spheres`.
///
/// # Safety
/// As `dqrrt_planner_add_body_spheres`, with `dqrrt_sphere_f32` spheres.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_body_spheres_f32(
    p: *mut dqrrt_planner_f32,
    spheres: *const dqrrt_sphere_f32,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_body_spheres::<F32>(p.cast(), spheres, n) }
}

/// Float twin of `dqrrt_planner_add_keep_out_ellipsoids`.
///
/// # Safety
/// As `dqrrt_planner_add_keep_out_ellipsoids`, with `dqrrt_ellipsoid_f32`
/// ellipsoids.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out_ellipsoids_f32(
    p: *mut dqrrt_planner_f32,
    ellipsoids: *const dqrrt_ellipsoid_f32,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out_ellipsoids::<F32>(p.cast(), ellipsoids, n) }
}

/// Float twin of `dqrrt_planner_set_approach`.
///
/// # Safety
/// As `dqrrt_planner_set_approach`, with a `dqrrt_approach_f32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_approach_f32(
    p: *mut dqrrt_planner_f32,
    approach: *const dqrrt_approach_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_approach::<F32>(p.cast(), Some(approach)) }
}

/// Float twin of `dqrrt_planner_clear_approach`.
///
/// # Safety
/// As `dqrrt_planner_clear_approach`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_clear_approach_f32(
    p: *mut dqrrt_planner_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_approach::<F32>(p.cast(), None) }
}

/// Float twin of `dqrrt_planner_add_keep_in_cones`.
///
/// # Safety
/// As `dqrrt_planner_add_keep_in_cones`, with `dqrrt_keep_in_f32` cones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_in_cones_f32(
    p: *mut dqrrt_planner_f32,
    cones: *const dqrrt_keep_in_f32,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_in_cones::<F32>(p.cast(), cones, n) }
}

/// Float twin of `dqrrt_planner_add_keep_out_cones`.
///
/// # Safety
/// As `dqrrt_planner_add_keep_out_cones`, with `dqrrt_keep_out_cone_f32`
/// cones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_add_keep_out_cones_f32(
    p: *mut dqrrt_planner_f32,
    cones: *const dqrrt_keep_out_cone_f32,
    n: usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::add_keep_out_cones::<F32>(p.cast(), cones, n) }
}

/// Float twin of `dqrrt_planner_set_start_goal`.
///
/// # Safety
/// As `dqrrt_planner_set_start_goal`, with float values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_set_start_goal_f32(
    p: *mut dqrrt_planner_f32,
    start: *const dqrrt_pose_f32,
    goal: *const dqrrt_pose_f32,
    tol: *const dqrrt_goal_tolerance_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::set_start_goal::<F32>(p.cast(), start, goal, tol) }
}

/// Float twin of `dqrrt_planner_run`.
///
/// # Safety
/// As `dqrrt_planner_run`, with a `dqrrt_progress_f32` out-parameter.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_run_f32(
    p: *mut dqrrt_planner_f32,
    iterations: u32,
    progress_out: *mut dqrrt_progress_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::run::<F32>(p.cast(), iterations, progress_out) }
}

/// Float twin of `dqrrt_planner_progress`.
///
/// # Safety
/// As `dqrrt_planner_progress`, with a `dqrrt_progress_f32` out-parameter.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_progress_f32(
    p: *const dqrrt_planner_f32,
    out: *mut dqrrt_progress_f32,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::progress::<F32>(p.cast(), out) }
}

/// Float twin of `dqrrt_planner_path`.
///
/// # Safety
/// As `dqrrt_planner_path`, with a `dqrrt_pose_f32` buffer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_path_f32(
    p: *const dqrrt_planner_f32,
    buf: *mut dqrrt_pose_f32,
    len: usize,
    len_out: *mut usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::path::<F32>(p.cast(), Which::Nodes, buf, len, len_out) }
}

/// Float twin of `dqrrt_planner_dense_path`.
///
/// # Safety
/// As `dqrrt_planner_dense_path`, with a `dqrrt_pose_f32` buffer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_dense_path_f32(
    p: *const dqrrt_planner_f32,
    spacing: f32,
    buf: *mut dqrrt_pose_f32,
    len: usize,
    len_out: *mut usize,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::path::<F32>(p.cast(), Which::Dense(spacing), buf, len, len_out) }
}

/// Float twin of `dqrrt_planner_reset`.
///
/// # Safety
/// As `dqrrt_planner_reset`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_reset_f32(p: *mut dqrrt_planner_f32) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::reset::<F32>(p.cast()) }
}

/// Float twin of `dqrrt_planner_last_error_field`.
///
/// # Safety
/// As `dqrrt_planner_last_error_field`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_last_error_field_f32(
    p: *const dqrrt_planner_f32,
    out: *mut dqrrt_config_field,
) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::last_error_field::<F32>(p.cast(), out) }
}

/// Float twin of `dqrrt_planner_deinit`.
///
/// # Safety
/// As `dqrrt_planner_deinit`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dqrrt_planner_deinit_f32(p: *mut dqrrt_planner_f32) -> dqrrt_status {
    // SAFETY: forwarded contract.
    unsafe { state::deinit::<F32>(p.cast()) }
}
