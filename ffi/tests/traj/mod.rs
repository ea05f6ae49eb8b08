//! Shared helpers of the C API's trajectory tests: one trait over the two
//! precisions' `dqrrt_trajectory_*`, `dqrrt_rate_limits_*`, `dqrrt_orbit_*`
//! and `dqrrt_cw_*` functions (so every test runs on both), conversions
//! from the `dqrrt` values to the C structs field by field, the bit
//! patterns of both sides field by field (so a layout mistake shows as a
//! difference, not as agreement), and byte-filled buffers for the
//! "nothing written" checks.

// the harness binds the C signatures as they are
#![allow(dead_code, clippy::too_many_arguments)]

use dqrrt::{
    EdgeEffort, EdgeTiming, Effort, Orbit, Pose, RateLimits, Real, Sample, Steering, TwoImpulse,
    Vec3,
};
use dqrrt_ffi::*;

/// One precision of the trajectory calls.
pub trait TApi {
    /// `"f64"` or `"f32"`.
    const NAME: &'static str;
    /// The scalar.
    type R: Real;
    type Pose: Copy + Default + PartialEq + core::fmt::Debug;
    type Limits: Copy + Default + PartialEq + core::fmt::Debug;
    type Orbit: Copy + Default + PartialEq + core::fmt::Debug;
    type Edge: Copy + Default + PartialEq + core::fmt::Debug;
    type Sample: Copy + Default + PartialEq + core::fmt::Debug;
    type EdgeEffort: Copy + Default + PartialEq + core::fmt::Debug;
    type Effort: Copy + Default + PartialEq + core::fmt::Debug;
    type Impulse: Copy + Default + PartialEq + core::fmt::Debug;
    type State: Copy + Default + PartialEq + core::fmt::Debug;

    fn pose(p: &Pose<Self::R>) -> Self::Pose;
    fn limits(l: &RateLimits<Self::R>) -> Self::Limits;
    fn orbit(o: &Orbit<Self::R>) -> Self::Orbit;
    fn state(r: Vec3<Self::R>, v: Vec3<Self::R>) -> Self::State;
    fn limits_bits(l: &Self::Limits) -> Vec<u64>;
    fn orbit_bits(o: &Self::Orbit) -> Vec<u64>;
    fn edge_bits(e: &Self::Edge) -> Vec<u64>;
    fn sample_bits(s: &Self::Sample) -> Vec<u64>;
    fn edge_effort_bits(e: &Self::EdgeEffort) -> Vec<u64>;
    fn effort_bits(e: &Self::Effort) -> Vec<u64>;
    fn impulse_bits(i: &Self::Impulse) -> Vec<u64>;
    fn state_bits(s: &Self::State) -> Vec<u64>;
    /// The duration of a C edge timing.
    fn edge_duration(e: &Self::Edge) -> Self::R;

    unsafe fn limits_default(out: *mut Self::Limits) -> dqrrt_status;
    unsafe fn limits_validate(l: *const Self::Limits) -> dqrrt_status;
    unsafe fn orbit_init(n: Self::R, out: *mut Self::Orbit) -> dqrrt_status;
    unsafe fn orbit_at_altitude(h: Self::R, out: *mut Self::Orbit) -> dqrrt_status;
    unsafe fn time(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        duration_out: *mut Self::R,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn sample_len(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        dt: Self::R,
        len_out: *mut usize,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn sample(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        dt: Self::R,
        orbit: *const Self::Orbit,
        buf: *mut Self::Sample,
        len: usize,
        len_out: *mut usize,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn state_at(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        t: Self::R,
        orbit: *const Self::Orbit,
        out: *mut Self::Sample,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn effort(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        orbit: *const Self::Orbit,
        per_edge: *mut Self::EdgeEffort,
        len: usize,
        total_out: *mut Self::Effort,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn cw_reference(
        path: *const Self::Pose,
        path_len: usize,
        steering: u32,
        limits: *const Self::Limits,
        edges: *mut Self::Edge,
        edges_len: usize,
        orbit: *const Self::Orbit,
        impulses: *mut Self::Impulse,
        len: usize,
        delta_v_out: *mut Self::R,
        index_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn cw_propagate(
        orbit: *const Self::Orbit,
        state: *const Self::State,
        t: Self::R,
        out: *mut Self::State,
    ) -> dqrrt_status;
    unsafe fn cw_transfer(
        orbit: *const Self::Orbit,
        from: *const Self::State,
        to: *const Self::State,
        duration: Self::R,
        out: *mut Self::Impulse,
    ) -> dqrrt_status;
}

fn b<R: Real>(x: R) -> u64 {
    x.to_bits_u64()
}

fn v3<R: Real>(v: Vec3<R>) -> [u64; 3] {
    [b(v.x), b(v.y), b(v.z)]
}

/// The bits of a Rust pose: translation, then rotation `w, x, y, z`.
pub fn pose_bits<R: Real>(p: &Pose<R>) -> Vec<u64> {
    let (t, q) = (p.translation, p.rotation);
    vec![b(t.x), b(t.y), b(t.z), b(q.w), b(q.x), b(q.y), b(q.z)]
}

pub fn rust_limits_bits<R: Real>(l: &RateLimits<R>) -> Vec<u64> {
    vec![b(l.v_max), b(l.w_max), b(l.a_max), b(l.alpha_max)]
}

pub fn rust_edge_bits<R: Real>(e: &EdgeTiming<R>) -> Vec<u64> {
    [
        e.start,
        e.duration,
        e.ramp,
        e.cruise,
        e.peak_rate,
        e.accel,
        e.length,
        e.angle,
        e.curvature,
        e.orientation_sign,
        e.peak_speed,
    ]
    .map(b)
    .to_vec()
}

pub fn rust_sample_bits<R: Real>(s: &Sample<R>) -> Vec<u64> {
    let mut v = vec![b(s.t)];
    v.extend(pose_bits(&s.pose));
    v.extend(v3(s.velocity));
    v.extend(v3(s.angular_velocity));
    v.extend(v3(s.control));
    v
}

pub fn rust_edge_effort_bits<R: Real>(e: &EdgeEffort<R>) -> Vec<u64> {
    vec![b(e.delta_v), b(e.peak_control)]
}

pub fn rust_effort_bits<R: Real>(e: &Effort<R>) -> Vec<u64> {
    vec![b(e.delta_v), b(e.peak_control)]
}

pub fn rust_impulse_bits<R: Real>(i: &TwoImpulse<R>) -> Vec<u64> {
    let mut v = v3(i.dv1).to_vec();
    v.extend(v3(i.dv2));
    v
}

pub fn rust_state_bits<R: Real>(r: Vec3<R>, v: Vec3<R>) -> Vec<u64> {
    let mut x = v3(r).to_vec();
    x.extend(v3(v));
    x
}

macro_rules! tapi {
    ($name:ident, $label:literal, $r:ty, $pose:ident, $limits:ident, $orbit:ident, $edge:ident,
     $sample:ident, $edge_effort:ident, $effort:ident, $impulse:ident, $state:ident,
     $default:ident, $validate:ident, $init:ident, $altitude:ident, $time:ident, $len:ident,
     $sample_fn:ident, $at:ident, $effort_fn:ident, $cw_ref:ident, $propagate:ident,
     $transfer:ident) => {
        /// The trajectory calls in this precision.
        pub struct $name;

        impl TApi for $name {
            const NAME: &'static str = $label;
            type R = $r;
            type Pose = $pose;
            type Limits = $limits;
            type Orbit = $orbit;
            type Edge = $edge;
            type Sample = $sample;
            type EdgeEffort = $edge_effort;
            type Effort = $effort;
            type Impulse = $impulse;
            type State = $state;

            fn pose(p: &Pose<$r>) -> $pose {
                $pose {
                    position: p.translation.to_array(),
                    orientation: p.rotation.to_array(),
                }
            }
            fn limits(l: &RateLimits<$r>) -> $limits {
                $limits {
                    v_max: l.v_max,
                    w_max: l.w_max,
                    a_max: l.a_max,
                    alpha_max: l.alpha_max,
                }
            }
            fn orbit(o: &Orbit<$r>) -> $orbit {
                $orbit {
                    mean_motion: o.mean_motion,
                }
            }
            fn state(r: Vec3<$r>, v: Vec3<$r>) -> $state {
                $state {
                    position: r.to_array(),
                    velocity: v.to_array(),
                }
            }
            fn limits_bits(l: &$limits) -> Vec<u64> {
                [l.v_max, l.w_max, l.a_max, l.alpha_max].map(b).to_vec()
            }
            fn orbit_bits(o: &$orbit) -> Vec<u64> {
                vec![b(o.mean_motion)]
            }
            fn edge_bits(e: &$edge) -> Vec<u64> {
                [
                    e.start,
                    e.duration,
                    e.ramp,
                    e.cruise,
                    e.peak_rate,
                    e.accel,
                    e.length,
                    e.angle,
                    e.curvature,
                    e.orientation_sign,
                    e.peak_speed,
                ]
                .map(b)
                .to_vec()
            }
            fn sample_bits(s: &$sample) -> Vec<u64> {
                let mut v = vec![b(s.t)];
                v.extend(s.pose.position.map(b));
                v.extend(s.pose.orientation.map(b));
                v.extend(s.velocity.map(b));
                v.extend(s.angular_velocity.map(b));
                v.extend(s.control.map(b));
                v
            }
            fn edge_effort_bits(e: &$edge_effort) -> Vec<u64> {
                vec![b(e.delta_v), b(e.peak_control)]
            }
            fn effort_bits(e: &$effort) -> Vec<u64> {
                vec![b(e.delta_v), b(e.peak_control)]
            }
            fn impulse_bits(i: &$impulse) -> Vec<u64> {
                let mut v = i.dv1.map(b).to_vec();
                v.extend(i.dv2.map(b));
                v
            }
            fn state_bits(s: &$state) -> Vec<u64> {
                let mut v = s.position.map(b).to_vec();
                v.extend(s.velocity.map(b));
                v
            }
            fn edge_duration(e: &$edge) -> $r {
                e.duration
            }

            unsafe fn limits_default(out: *mut $limits) -> dqrrt_status {
                unsafe { $default(out) }
            }
            unsafe fn limits_validate(l: *const $limits) -> dqrrt_status {
                unsafe { $validate(l) }
            }
            unsafe fn orbit_init(n: $r, out: *mut $orbit) -> dqrrt_status {
                unsafe { $init(n, out) }
            }
            unsafe fn orbit_at_altitude(h: $r, out: *mut $orbit) -> dqrrt_status {
                unsafe { $altitude(h, out) }
            }
            unsafe fn time(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                duration_out: *mut $r,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $time(
                        path,
                        path_len,
                        steering,
                        limits,
                        edges,
                        edges_len,
                        duration_out,
                        index_out,
                    )
                }
            }
            unsafe fn sample_len(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                dt: $r,
                len_out: *mut usize,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $len(
                        path, path_len, steering, limits, edges, edges_len, dt, len_out, index_out,
                    )
                }
            }
            unsafe fn sample(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                dt: $r,
                orbit: *const $orbit,
                buf: *mut $sample,
                len: usize,
                len_out: *mut usize,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $sample_fn(
                        path, path_len, steering, limits, edges, edges_len, dt, orbit, buf, len,
                        len_out, index_out,
                    )
                }
            }
            unsafe fn state_at(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                t: $r,
                orbit: *const $orbit,
                out: *mut $sample,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $at(
                        path, path_len, steering, limits, edges, edges_len, t, orbit, out,
                        index_out,
                    )
                }
            }
            unsafe fn effort(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                orbit: *const $orbit,
                per_edge: *mut $edge_effort,
                len: usize,
                total_out: *mut $effort,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $effort_fn(
                        path, path_len, steering, limits, edges, edges_len, orbit, per_edge, len,
                        total_out, index_out,
                    )
                }
            }
            unsafe fn cw_reference(
                path: *const $pose,
                path_len: usize,
                steering: u32,
                limits: *const $limits,
                edges: *mut $edge,
                edges_len: usize,
                orbit: *const $orbit,
                impulses: *mut $impulse,
                len: usize,
                delta_v_out: *mut $r,
                index_out: *mut usize,
            ) -> dqrrt_status {
                unsafe {
                    $cw_ref(
                        path,
                        path_len,
                        steering,
                        limits,
                        edges,
                        edges_len,
                        orbit,
                        impulses,
                        len,
                        delta_v_out,
                        index_out,
                    )
                }
            }
            unsafe fn cw_propagate(
                orbit: *const $orbit,
                state: *const $state,
                t: $r,
                out: *mut $state,
            ) -> dqrrt_status {
                unsafe { $propagate(orbit, state, t, out) }
            }
            unsafe fn cw_transfer(
                orbit: *const $orbit,
                from: *const $state,
                to: *const $state,
                duration: $r,
                out: *mut $impulse,
            ) -> dqrrt_status {
                unsafe { $transfer(orbit, from, to, duration, out) }
            }
        }
    };
}

tapi!(
    T64,
    "f64",
    f64,
    dqrrt_pose,
    dqrrt_rate_limits,
    dqrrt_orbit,
    dqrrt_edge_timing,
    dqrrt_sample,
    dqrrt_edge_effort,
    dqrrt_effort,
    dqrrt_two_impulse,
    dqrrt_cw_state,
    dqrrt_rate_limits_default,
    dqrrt_rate_limits_validate,
    dqrrt_orbit_init,
    dqrrt_orbit_at_altitude,
    dqrrt_trajectory_time,
    dqrrt_trajectory_sample_len,
    dqrrt_trajectory_sample,
    dqrrt_trajectory_state_at,
    dqrrt_trajectory_effort,
    dqrrt_trajectory_cw_reference,
    dqrrt_cw_propagate,
    dqrrt_cw_transfer
);
tapi!(
    T32,
    "f32",
    f32,
    dqrrt_pose_f32,
    dqrrt_rate_limits_f32,
    dqrrt_orbit_f32,
    dqrrt_edge_timing_f32,
    dqrrt_sample_f32,
    dqrrt_edge_effort_f32,
    dqrrt_effort_f32,
    dqrrt_two_impulse_f32,
    dqrrt_cw_state_f32,
    dqrrt_rate_limits_default_f32,
    dqrrt_rate_limits_validate_f32,
    dqrrt_orbit_init_f32,
    dqrrt_orbit_at_altitude_f32,
    dqrrt_trajectory_time_f32,
    dqrrt_trajectory_sample_len_f32,
    dqrrt_trajectory_sample_f32,
    dqrrt_trajectory_state_at_f32,
    dqrrt_trajectory_effort_f32,
    dqrrt_trajectory_cw_reference_f32,
    dqrrt_cw_propagate_f32,
    dqrrt_cw_transfer_f32
);

/// The C value of a steering mode.
pub fn steering_c(s: Steering) -> u32 {
    match s {
        Steering::Screw => dqrrt_steering::Screw as u32,
        Steering::Decoupled => dqrrt_steering::Decoupled as u32,
    }
}

/// `n` values of `T` whose every byte is `0xA5` (any bytes are a value of
/// the C structs: they hold only numbers): the "nothing written" sentinel.
pub fn filled<T: Copy + Default>(n: usize) -> Vec<T> {
    let mut v = vec![T::default(); n];
    unsafe { core::ptr::write_bytes(v.as_mut_ptr(), 0xA5, n) };
    v
}

/// One value of `T` whose every byte is `0xA5`.
pub fn filled_one<T: Copy + Default>() -> T {
    filled::<T>(1)[0]
}

/// The bytes of a slice of plain C values.
pub fn bytes<T: Copy>(v: &[T]) -> Vec<u8> {
    let n = core::mem::size_of_val(v);
    unsafe { core::slice::from_raw_parts(v.as_ptr().cast::<u8>(), n) }.to_vec()
}

/// The bytes of one plain C value.
pub fn bytes_of<T: Copy>(v: &T) -> Vec<u8> {
    bytes(core::slice::from_ref(v))
}
