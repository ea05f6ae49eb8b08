//! The C value types of the trajectory calls (`dqrrt_trajectory_*`,
//! `dqrrt_rate_limits_*`, `dqrrt_orbit_*`, `dqrrt_cw_*`), in both
//! precisions: rate limits, orbit, edge timing, sample, effort, impulses and
//! the relative state of the Clohessy-Wiltshire calls.
//!
//! Each struct but `dqrrt_cw_state` has the layout of the `dqrrt` type it
//! is named after (`RateLimits`, `Orbit`, `EdgeTiming`, `Sample`,
//! `EdgeEffort`, `Effort`, `TwoImpulse`, all `#[repr(C)]`), field for field
//! (asserted at compile time in `trajectory.rs`), so caller buffers are
//! written in place. Like the planner's types they hold only numbers, so
//! any bit pattern C leaves in one is a valid value that the library
//! checks. Each is written out once per precision (cbindgen reads the
//! source as written; see `types.rs`).
//!
//! Units are SI, angles in radians; "scenario frame" is the frame of the
//! path's poses, which with an orbit is the target's Hill frame (x radial,
//! y along-track, z cross-track).

#![allow(non_camel_case_types)]

use crate::types::{dqrrt_pose, dqrrt_pose_f32};

/// The most samples `dqrrt_trajectory_sample` writes in one call (`2^24`,
/// so that every time-grid index is exact in `float`); a finer `dt` gives
/// `DQRRT_STATUS_TOO_MANY_SAMPLES`.
pub const DQRRT_TRAJECTORY_MAX_SAMPLES: u32 = 16_777_216;

/// Limits on the motion of a timed path (double). Fill it with
/// `dqrrt_rate_limits_default`, then set your vehicle's values; every limit
/// must be positive and finite.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_rate_limits {
    /// Largest speed of the body origin (m/s).
    pub v_max: f64,
    /// Largest angular rate of the body (rad/s).
    pub w_max: f64,
    /// Largest linear acceleration of the body origin (m/s^2), the helix's
    /// centripetal part included.
    pub a_max: f64,
    /// Largest angular acceleration of the body (rad/s^2).
    pub alpha_max: f64,
}

/// Limits on the motion of a timed path (float): as `dqrrt_rate_limits`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_rate_limits_f32 {
    /// Largest speed of the body origin (m/s).
    pub v_max: f32,
    /// Largest angular rate of the body (rad/s).
    pub w_max: f32,
    /// Largest linear acceleration of the body origin (m/s^2).
    pub a_max: f32,
    /// Largest angular acceleration of the body (rad/s^2).
    pub alpha_max: f32,
}

/// The target's circular orbit (double): the path's frame is then its Hill
/// frame. Make it with `dqrrt_orbit_init` or `dqrrt_orbit_at_altitude`; a
/// hand-filled one is checked by every call that takes it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_orbit {
    /// Mean motion `n` (rad/s), positive.
    pub mean_motion: f64,
}

/// The target's circular orbit (float): as `dqrrt_orbit`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_orbit_f32 {
    /// Mean motion `n` (rad/s), positive.
    pub mean_motion: f32,
}

/// The timing of one edge of a path, flown rest to rest with a trapezoid
/// (or triangle) profile in the edge parameter `s` (double).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_edge_timing {
    /// When the edge starts (s from the path's start).
    pub start: f64,
    /// How long it takes (s); 0 for an edge between equal poses.
    pub duration: f64,
    /// Duration of each ramp (s).
    pub ramp: f64,
    /// Duration of the cruise (s; 0 for a triangle profile).
    pub cruise: f64,
    /// Peak `ds/dt` (1/s).
    pub peak_rate: f64,
    /// `|d^2s/dt^2|` on the ramps (1/s^2).
    pub accel: f64,
    /// Arc length of the translation (m).
    pub length: f64,
    /// Rotation angle (rad).
    pub angle: f64,
    /// `|d^2p/ds^2|` (m): the helix's centripetal term, 0 on a line.
    pub curvature: f64,
    /// `1` or `-1`: the factor the samples give this edge's quaternions so
    /// that consecutive samples never jump from `q` to `-q`; the first edge
    /// has `1`.
    pub orientation_sign: f64,
    /// Peak speed of the body origin, `length * peak_rate` (m/s).
    pub peak_speed: f64,
}

/// The timing of one edge (float): as `dqrrt_edge_timing`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_edge_timing_f32 {
    /// When the edge starts (s).
    pub start: f32,
    /// How long it takes (s).
    pub duration: f32,
    /// Duration of each ramp (s).
    pub ramp: f32,
    /// Duration of the cruise (s).
    pub cruise: f32,
    /// Peak `ds/dt` (1/s).
    pub peak_rate: f32,
    /// `|d^2s/dt^2|` on the ramps (1/s^2).
    pub accel: f32,
    /// Arc length of the translation (m).
    pub length: f32,
    /// Rotation angle (rad).
    pub angle: f32,
    /// `|d^2p/ds^2|` (m).
    pub curvature: f32,
    /// `1` or `-1` (see `dqrrt_edge_timing`).
    pub orientation_sign: f32,
    /// Peak speed of the body origin (m/s).
    pub peak_speed: f32,
}

/// The state of a timed path at one time (double): the columns
/// `t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz` of the `plan`
/// example's trajectory CSV.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_sample {
    /// Time (s from the path's start).
    pub t: f64,
    /// The body's pose (scenario frame).
    pub pose: dqrrt_pose,
    /// Velocity of the body origin `x, y, z` (m/s, scenario frame).
    pub velocity: [f64; 3],
    /// Angular velocity of the body `x, y, z` (rad/s, scenario frame).
    pub angular_velocity: [f64; 3],
    /// Control acceleration `x, y, z` (m/s^2, Hill frame): what the
    /// thrusters add to the Clohessy-Wiltshire natural acceleration; zero
    /// without an orbit.
    pub control: [f64; 3],
}

/// The state of a timed path at one time (float): as `dqrrt_sample`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_sample_f32 {
    /// Time (s).
    pub t: f32,
    /// The body's pose (scenario frame).
    pub pose: dqrrt_pose_f32,
    /// Velocity of the body origin (m/s).
    pub velocity: [f32; 3],
    /// Angular velocity of the body (rad/s).
    pub angular_velocity: [f32; 3],
    /// Control acceleration (m/s^2); zero without an orbit.
    pub control: [f32; 3],
}

/// The control effort of one edge (double).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_edge_effort {
    /// `integral |u| dt` over the edge (m/s).
    pub delta_v: f64,
    /// The largest `|u|` met (m/s^2).
    pub peak_control: f64,
}

/// The control effort of one edge (float): as `dqrrt_edge_effort`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_edge_effort_f32 {
    /// `integral |u| dt` over the edge (m/s).
    pub delta_v: f32,
    /// The largest `|u|` met (m/s^2).
    pub peak_control: f32,
}

/// The control effort of a whole path (double).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_effort {
    /// The sum of the edges' delta-v (m/s).
    pub delta_v: f64,
    /// The largest edge peak `|u|` (m/s^2).
    pub peak_control: f64,
}

/// The control effort of a whole path (float): as `dqrrt_effort`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_effort_f32 {
    /// The sum of the edges' delta-v (m/s).
    pub delta_v: f32,
    /// The largest edge peak `|u|` (m/s^2).
    pub peak_control: f32,
}

/// The two impulses of a Clohessy-Wiltshire transfer (double, m/s, Hill
/// frame).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_two_impulse {
    /// The impulse at the start, `x, y, z`.
    pub dv1: [f64; 3],
    /// The impulse at the end, `x, y, z`.
    pub dv2: [f64; 3],
}

/// The two impulses of a transfer (float): as `dqrrt_two_impulse`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_two_impulse_f32 {
    /// The impulse at the start.
    pub dv1: [f32; 3],
    /// The impulse at the end.
    pub dv2: [f32; 3],
}

/// A state of relative motion in the Hill frame (double): the input and
/// output of `dqrrt_cw_propagate`, the ends of `dqrrt_cw_transfer`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_cw_state {
    /// Position `x` (radial), `y` (along-track), `z` (cross-track) (m).
    pub position: [f64; 3],
    /// Velocity `x, y, z` (m/s).
    pub velocity: [f64; 3],
}

/// A state of relative motion in the Hill frame (float): as
/// `dqrrt_cw_state`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_cw_state_f32 {
    /// Position (m).
    pub position: [f32; 3],
    /// Velocity (m/s).
    pub velocity: [f32; 3],
}
