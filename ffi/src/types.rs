//! The C value types: status codes, field names, enumerations, and the
//! `#[repr(C)]` structs in both precisions.
//!
//! Every struct that C fills in (config, pose, sphere, ellipsoid, tolerance)
//! holds only numbers, so any bit pattern a C caller leaves in it is a valid
//! Rust value; enumerations inside those structs are therefore plain
//! `uint32_t` fields that the library checks. Enumerations that only the
//! library writes (status, field) are real C enums of `int32_t` size.
//!
//! Numbering: every status and field value is written out explicitly and
//! never reused. A retired value stays here as a comment.
//!
//! Each struct is written out once per precision, not made by a macro:
//! cbindgen reads the source as written (expanding macros needs a nightly
//! compiler), so a macro-made struct would be missing from the header. The
//! conversions, which C never sees, are shared (`precision.rs`), and a
//! header test (`float_structs_have_the_double_structs_fields`) checks that
//! both precisions keep the same fields in the same order.

#![allow(non_camel_case_types)]

/// What a call did. Every function that can fail returns one of these.
///
/// The values are stable: new codes get new numbers, numbers are never
/// reused.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum dqrrt_status {
    /// Success.
    Ok = 0,
    /// A pointer argument that must not be NULL was NULL.
    NullPointer = 1,
    /// A pointer argument (the memory block, a struct, a buffer) is not
    /// aligned for its type; see `dqrrt_planner_align`.
    BadAlignment = 2,
    /// The memory block or output buffer is too short. For paths,
    /// `*len_out` holds the length that would fit.
    BufferTooSmall = 3,
    /// A configuration or problem value is invalid; the field is reported
    /// by `dqrrt_config_check` (for init) or `dqrrt_planner_last_error_field`
    /// (for calls on a planner).
    InvalidConfig = 4,
    /// The chaser at the start pose (its origin, or with a body any body
    /// sphere) lies inside (or on) a keep-out zone or ellipsoid.
    StartInCollision = 5,
    /// The chaser at the goal pose, as for `START_IN_COLLISION`.
    GoalInCollision = 6,
    /// More keep-out zones, body spheres or ellipsoids than `max_keep_out`,
    /// `max_body_spheres` or `max_ellipsoids` would be stored.
    CapacityReached = 7,
    /// No node has reached the goal region yet, so there is no path.
    NoSolution = 8,
    /// The call is not allowed in the planner's state (e.g. run before the
    /// start and goal are set).
    WrongState = 9,
    /// The handle does not point at a planner of this precision: init never
    /// succeeded on this memory, or it was deinitialised.
    NotInitialized = 10,
    /// The memory block was moved or copied after init (the handle is not
    /// the address init was given). The planner holds interior pointers and
    /// must stay where it was made.
    MemoryMoved = 11,
    /// A plain argument is out of its domain (e.g. a dense-path spacing that
    /// is not positive and finite).
    InvalidArgument = 12,
    // The trajectory calls (`types_trajectory.rs`): one status per
    // `dqrrt::TrajectoryError` variant, named after it (`BufferTooSmall` is
    // `BUFFER_TOO_SMALL` above).
    /// `v_max` of the rate limits is not positive and finite.
    SpeedLimitInvalid = 13,
    /// `w_max` of the rate limits is not positive and finite.
    RateLimitInvalid = 14,
    /// `a_max` of the rate limits is not positive and finite.
    AccelerationLimitInvalid = 15,
    /// `alpha_max` of the rate limits is not positive and finite.
    AngularAccelerationLimitInvalid = 16,
    /// The orbit's mean motion is not positive and finite (or its square is
    /// subnormal), or it is so large for the path's scale that the control
    /// acceleration would overflow.
    MeanMotionInvalid = 17,
    /// The altitude is negative or not finite, or so high that the orbit
    /// has no valid mean motion in the format.
    AltitudeInvalid = 18,
    /// The path has fewer than two poses (no edge to time).
    PathTooShort = 19,
    /// A path pose has a non-finite number or a rotation whose squared norm
    /// is off 1 by more than `sqrt(epsilon)`; `*index_out` is its index.
    PoseInvalid = 20,
    /// The limits and an edge's length or angle are so far apart that a
    /// duration, rate or the path's extent overflows; `*index_out` is the
    /// edge.
    TimingOverflow = 21,
    /// The sampling step `dt` is not positive and finite.
    TimeStepInvalid = 22,
    /// `dt` is so small that there would be more than
    /// `DQRRT_TRAJECTORY_MAX_SAMPLES` samples.
    TooManySamples = 23,
    /// A state given to a Clohessy-Wiltshire call is not finite, or the
    /// propagated state overflows.
    StateInvalid = 24,
    /// The two-impulse Clohessy-Wiltshire transfer is singular for this
    /// duration (its `Phi_rv` block is singular to the format's precision,
    /// or the duration is not positive and finite, or the impulses
    /// overflow); `*index_out` is the edge.
    TransferSingular = 25,
}

/// Which configuration or problem value an `InvalidConfig` (or collision)
/// status is about.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum dqrrt_config_field {
    /// No field (the last call succeeded, or failed for another reason).
    None = 0,
    /// `max_nodes` is 0 or above 2097151 (node ids are packed in 21 bits), or the memory it needs overflows
    /// `size_t`.
    MaxNodes = 1,
    /// The memory `max_keep_out` zones need overflows `size_t`.
    MaxKeepOut = 2,
    /// `bounds` is not finite, or `min > max` on some axis.
    Bounds = 3,
    /// `max_step` is not positive and finite.
    MaxStep = 4,
    /// `goal_bias` is not in `[0, 1]`.
    GoalBias = 5,
    /// `w_t` is not positive and finite.
    W_T = 6,
    /// `w_r` is negative or not finite.
    W_R = 7,
    /// `edge_resolution` is not positive and finite, or so fine that an
    /// edge across the bounds needs more than about 4e9 checks, or below
    /// 64 epsilon times the bounds' largest coordinate (their rounding).
    EdgeResolution = 8,
    /// `rewire` is not a `dqrrt_rewire` value.
    Rewire = 9,
    /// `rewire_radius` (rule `FIXED`) is negative or not finite.
    RewireRadius = 10,
    /// `rewire_gamma` (rule `SHRINKING`) is negative or not finite.
    RewireGamma = 11,
    /// `max_neighbours` is 0 or above `DQRRT_MAX_NEIGHBOURS`.
    MaxNeighbours = 12,
    /// `steering` is not a `dqrrt_steering` value.
    Steering = 13,
    /// The start pose is not finite, has a zero (or too small) quaternion,
    /// lies outside the bounds, puts the chaser in a keep-out zone or
    /// ellipsoid, or (planar bounds) rotates about another axis than the
    /// plane's normal.
    Start = 14,
    /// The goal pose, for the same reasons as `START`.
    Goal = 15,
    /// A goal tolerance is negative or not finite.
    GoalTolerance = 16,
    /// A keep-out zone has a non-finite center or a radius that is not
    /// positive and finite.
    KeepOut = 17,
    /// The nearest-neighbour index cannot be set up for these bounds and
    /// this capacity.
    Index = 18,
    /// A body sphere of the chaser has a non-finite offset or a radius that
    /// is not positive and finite (or the body's extent, the largest
    /// `|offset| + radius`, overflows).
    Body = 19,
    /// A keep-out ellipsoid has a non-finite centre, a semi-axis that is
    /// not positive and finite, or an orientation that cannot be normalised.
    Ellipsoid = 20,
    /// The memory `max_body_spheres` body spheres need overflows `size_t`.
    MaxBodySpheres = 21,
    /// The memory `max_ellipsoids` keep-out ellipsoids need overflows
    /// `size_t`.
    MaxEllipsoids = 22,
    /// The approach corridor: a non-finite port or docking point, an axis
    /// that cannot be normalised, a half-angle outside `(0, pi)` or a radius
    /// that is not positive and finite. (The start or goal breaking a
    /// constraint is reported as `START` or `GOAL`.)
    ApproachInvalid = 23,
    /// The approach's alignment cone: an axis that cannot be normalised or a
    /// half-angle outside `(0, pi)`.
    AlignmentInvalid = 24,
    /// A keep-in cone: an axis that cannot be normalised, a non-finite target,
    /// a half-angle outside `(0, pi)`, or more than 16 cones.
    KeepInInvalid = 25,
    /// A keep-out cone: an axis or direction that cannot be normalised, a
    /// half-angle outside `(0, pi)`, or more than 16 cones.
    KeepOutConeInvalid = 26,
    /// A reason this version of the library has no name for.
    Other = 99,
}

/// Edge interpolation, the values of `dqrrt_config.steering`.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum dqrrt_steering {
    /// Screw linear interpolation (ScLERP) of unit dual quaternions: the
    /// translation moves on a helix coupled to the rotation.
    Screw = 0,
    /// Straight-line translation with SLERP rotation (the decoupled
    /// baseline).
    Decoupled = 1,
}

/// Neighbourhood radius rule, the values of `dqrrt_config.rewire`.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum dqrrt_rewire {
    /// A fixed radius `rewire_radius` in metric units.
    Fixed = 0,
    /// The shrinking RRT* radius `min(rewire_gamma (ln n / n)^(1/6), max_step)`.
    Shrinking = 1,
}

/// The largest `max_neighbours` the library accepts (the size of the
/// planner's neighbour scratch list).
pub const DQRRT_MAX_NEIGHBOURS: u32 = 64;

/// The neighbour scratch capacity `K` of the planner behind the C API.
pub(crate) const K: usize = DQRRT_MAX_NEIGHBOURS as usize;

/// A planner in double precision, living in caller memory (opaque).
pub struct dqrrt_planner {
    _private: [u8; 0],
}

/// A planner in single precision, living in caller memory (opaque).
pub struct dqrrt_planner_f32 {
    _private: [u8; 0],
}

/// A rigid pose (double): position, then attitude as a unit quaternion.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_pose {
    /// Position of the body origin in the world frame, `x, y, z` (m).
    pub position: [f64; 3],
    /// Attitude `w, x, y, z` (scalar first), rotating body vectors into the
    /// world frame. Normalised by the library; must not be zero.
    pub orientation: [f64; 4],
}

/// A rigid pose (float): as `dqrrt_pose`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_pose_f32 {
    /// Position `x, y, z` (m).
    pub position: [f32; 3],
    /// Attitude `w, x, y, z` (scalar first).
    pub orientation: [f32; 4],
}

/// The translation sampling box (double). An axis with `min == max` is
/// fixed; exactly one fixed axis makes the problem planar.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_bounds {
    /// Lower corner `x, y, z` (m).
    pub min: [f64; 3],
    /// Upper corner `x, y, z` (m).
    pub max: [f64; 3],
}

/// The translation sampling box (float): as `dqrrt_bounds`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_bounds_f32 {
    /// Lower corner `x, y, z` (m).
    pub min: [f32; 3],
    /// Upper corner `x, y, z` (m).
    pub max: [f32; 3],
}

/// A sphere (double): a keep-out zone (`dqrrt_planner_add_keep_out`; the
/// chaser, each of its body spheres or its origin, must stay strictly
/// outside), or a body sphere of the chaser
/// (`dqrrt_planner_add_body_spheres`; `center` is then its offset in the
/// body frame).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_sphere {
    /// Center `x, y, z` (m): world frame for a zone, body frame for a body
    /// sphere.
    pub center: [f64; 3],
    /// Radius (m), positive.
    pub radius: f64,
}

/// A sphere (float): as `dqrrt_sphere`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_sphere_f32 {
    /// Center `x, y, z` (m).
    pub center: [f32; 3],
    /// Radius (m), positive.
    pub radius: f32,
}

/// A keep-out ellipsoid (double): every body sphere (the body origin, for a
/// point chaser) must stay farther than its own radius from it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_ellipsoid {
    /// Center `x, y, z` (m), world frame.
    pub center: [f64; 3],
    /// Semi-axes (m) along the ellipsoid's own `x, y, z` axes, positive.
    pub semi_axes: [f64; 3],
    /// `w, x, y, z` (scalar first), rotating the ellipsoid's axes into the
    /// world frame. Normalised by the library; must not be zero.
    pub orientation: [f64; 4],
}

/// A keep-out ellipsoid (float): as `dqrrt_ellipsoid`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_ellipsoid_f32 {
    /// Center `x, y, z` (m).
    pub center: [f32; 3],
    /// Semi-axes (m), positive.
    pub semi_axes: [f32; 3],
    /// `w, x, y, z` (scalar first).
    pub orientation: [f32; 4],
}

/// The goal region (double): both tolerances must hold.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_goal_tolerance {
    /// Largest distance (m) from the goal position.
    pub translation: f64,
    /// Largest **full** rotation angle (rad) from the goal attitude,
    /// `2 acos(|q . q_goal|)`.
    pub rotation: f64,
}

/// The goal region (float): as `dqrrt_goal_tolerance`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_goal_tolerance_f32 {
    /// Largest distance (m) from the goal position.
    pub translation: f32,
    /// Largest full rotation angle (rad) from the goal attitude.
    pub rotation: f32,
}

/// Every planner setting (double). Fill it with `dqrrt_config_default`,
/// then change what your problem needs.
///
/// The metric is `d = w_t |t1 - t2| + w_r acos(|q1 . q2|)` (the second term
/// is the HALF rotation angle); path cost is the sum of `d` over the edges.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_config {
    /// Translation sampling box; every pose of a path stays inside.
    pub bounds: dqrrt_bounds,
    /// Longest extension per iteration, in metric units (positive).
    pub max_step: f64,
    /// Probability of sampling the goal, in `[0, 1]`.
    pub goal_bias: f64,
    /// Metric weight of the translation distance (positive, per m).
    pub w_t: f64,
    /// Metric weight of the half rotation angle (non-negative, per rad).
    pub w_r: f64,
    /// Longest arc length (m) between two collision checks along an edge;
    /// keep-out zones are inflated by half of it, so the continuous motion
    /// (not only the checked poses) stays outside.
    pub edge_resolution: f64,
    /// Neighbourhood radius for rule `DQRRT_REWIRE_FIXED` (metric units,
    /// non-negative).
    pub rewire_radius: f64,
    /// Scale of the shrinking radius for rule `DQRRT_REWIRE_SHRINKING`
    /// (non-negative).
    pub rewire_gamma: f64,
    /// PRNG seed: the same inputs and seed give a bit-identical path.
    pub seed: u64,
    /// Node capacity of the tree (1 to 2097151: node ids are packed in 21 bits); sizes the memory.
    pub max_nodes: u32,
    /// Keep-out zone capacity (may be 0); sizes the memory.
    pub max_keep_out: u32,
    /// Most neighbours used for choose-parent and rewiring, 1 to
    /// `DQRRT_MAX_NEIGHBOURS`.
    pub max_neighbours: u32,
    /// A `dqrrt_steering` value.
    pub steering: u32,
    /// A `dqrrt_rewire` value.
    pub rewire: u32,
    /// Body sphere capacity (0, the default: a point chaser); sizes the
    /// memory.
    pub max_body_spheres: u32,
    /// Keep-out ellipsoid capacity (0, the default); sizes the memory.
    pub max_ellipsoids: u32,
}

/// Every planner setting (float): as `dqrrt_config`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_config_f32 {
    /// Translation sampling box.
    pub bounds: dqrrt_bounds_f32,
    /// Longest extension per iteration (metric units).
    pub max_step: f32,
    /// Probability of sampling the goal, in `[0, 1]`.
    pub goal_bias: f32,
    /// Metric weight of the translation distance.
    pub w_t: f32,
    /// Metric weight of the half rotation angle.
    pub w_r: f32,
    /// Longest arc length (m) between two collision checks.
    pub edge_resolution: f32,
    /// Radius for rule `DQRRT_REWIRE_FIXED`.
    pub rewire_radius: f32,
    /// Scale for rule `DQRRT_REWIRE_SHRINKING`.
    pub rewire_gamma: f32,
    /// PRNG seed.
    pub seed: u64,
    /// Node capacity of the tree.
    pub max_nodes: u32,
    /// Keep-out zone capacity.
    pub max_keep_out: u32,
    /// Most neighbours, 1 to `DQRRT_MAX_NEIGHBOURS`.
    pub max_neighbours: u32,
    /// A `dqrrt_steering` value.
    pub steering: u32,
    /// A `dqrrt_rewire` value.
    pub rewire: u32,
    /// Body sphere capacity (0: a point chaser).
    pub max_body_spheres: u32,
    /// Keep-out ellipsoid capacity.
    pub max_ellipsoids: u32,
}

/// The planner's state after a call (double).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_progress {
    /// Cost of the best path; `INFINITY` while unsolved.
    pub best_cost: f64,
    /// Iterations run since the start and goal were set (or the last reset).
    pub iterations: u32,
    /// Nodes in the tree (the start included).
    pub nodes: u32,
    /// The iteration (1-based) that first reached the goal region, 0 when
    /// the start already lies in it, `UINT32_MAX` while unsolved.
    pub first_solution_iteration: u32,
    /// A node has reached the goal region.
    pub solved: bool,
    /// The tree is at `max_nodes` (iterations then only rewire).
    pub full: bool,
}

/// The planner's state after a call (float): as `dqrrt_progress`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_progress_f32 {
    /// Cost of the best path; `INFINITY` while unsolved.
    pub best_cost: f32,
    /// Iterations run since the start and goal were set (or the last reset).
    pub iterations: u32,
    /// Nodes in the tree.
    pub nodes: u32,
    /// First solving iteration, `UINT32_MAX` while unsolved.
    pub first_solution_iteration: u32,
    /// A node has reached the goal region.
    pub solved: bool,
    /// The tree is at `max_nodes`.
    pub full: bool,
}

/// A docking corridor with an optional alignment cone (double), for
/// `dqrrt_planner_set_approach`. While the chaser's docking point
/// `p = t + R(q) body_point` is within `radius` of `port`, the angle
/// between `p - port` and `axis` is at most `half_angle`, and (when
/// `alignment_half_angle` is not 0) the angle between `R(q) body_axis` and
/// `-axis` is at most `alignment_half_angle`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_approach {
    /// The docking port point `x, y, z` (m, world frame).
    pub port: [f64; 3],
    /// The port's outward axis (world frame; normalised by the library,
    /// must not be zero).
    pub axis: [f64; 3],
    /// The corridor cone's half-angle (rad), apex at the port, in `(0, pi)`.
    pub half_angle: f64,
    /// The corridor and alignment apply within this distance (m) of the
    /// port; positive and finite.
    pub radius: f64,
    /// The chaser's docking point `x, y, z` (m, body frame).
    pub body_point: [f64; 3],
    /// The chaser's docking axis (body frame; normalised by the library).
    /// Read only when `alignment_half_angle` is not 0.
    pub body_axis: [f64; 3],
    /// The alignment cone's half-angle (rad) in `(0, pi)`; exactly 0 (or
    /// -0) means no alignment cone.
    pub alignment_half_angle: f64,
}

/// A docking corridor (float): as `dqrrt_approach`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_approach_f32 {
    /// The docking port point (m, world frame).
    pub port: [f32; 3],
    /// The port's outward axis (world frame).
    pub axis: [f32; 3],
    /// The corridor cone's half-angle (rad), in `(0, pi)`.
    pub half_angle: f32,
    /// The radius (m) within which the corridor and alignment apply.
    pub radius: f32,
    /// The chaser's docking point (m, body frame).
    pub body_point: [f32; 3],
    /// The chaser's docking axis (body frame).
    pub body_axis: [f32; 3],
    /// The alignment cone's half-angle (rad); 0: no alignment cone.
    pub alignment_half_angle: f32,
}

/// A keep-in cone (double), for `dqrrt_planner_add_keep_in_cones`: the
/// angle between `R(q) body_axis` and `target - t` is at most `half_angle`
/// (a camera kept on a point).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_keep_in {
    /// The body axis (body frame; normalised by the library, not zero).
    pub body_axis: [f64; 3],
    /// The point it must see `x, y, z` (m, world frame).
    pub target: [f64; 3],
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: f64,
}

/// A keep-in cone (float): as `dqrrt_keep_in`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_keep_in_f32 {
    /// The body axis (body frame).
    pub body_axis: [f32; 3],
    /// The point it must see (m, world frame).
    pub target: [f32; 3],
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: f32,
}

/// A keep-out cone (double), for `dqrrt_planner_add_keep_out_cones`: the
/// angle between `R(q) body_axis` and the fixed `direction` is at least
/// `half_angle` (a star tracker kept away from the Sun).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_keep_out_cone {
    /// The body axis (body frame; normalised by the library, not zero).
    pub body_axis: [f64; 3],
    /// The direction to stay away from (world frame; normalised by the
    /// library, not zero).
    pub direction: [f64; 3],
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: f64,
}

/// A keep-out cone (float): as `dqrrt_keep_out_cone`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dqrrt_keep_out_cone_f32 {
    /// The body axis (body frame).
    pub body_axis: [f32; 3],
    /// The direction to stay away from (world frame).
    pub direction: [f32; 3],
    /// Half-angle (rad) in `(0, pi)`.
    pub half_angle: f32,
}

/// The most keep-in cones, and the most keep-out cones, one planner holds
/// (`dqrrt::MAX_CONES`; room for them is in every block).
pub const DQRRT_MAX_CONES: u32 = 16;
