//! The two precisions: which C structs belong to each, and the (identical)
//! conversions between them and the Rust types.

use crate::index::FfiIndex;
use crate::settings::RawConfig;
use crate::types::*;
use dqrrt::{
    Alignment, Approach, Bounds, Ellipsoid, GoalTolerance, Grid, KeepIn, KeepOutCone, Pose,
    Progress, Quat, Real, Sphere, Vec3,
};

/// The C types of one precision and their conversions.
pub(crate) trait Precision: 'static {
    /// The scalar.
    type R: Real;
    /// `dqrrt_pose[_f32]`.
    type Pose: Copy;
    /// `dqrrt_sphere[_f32]`.
    type Sphere: Copy;
    /// `dqrrt_ellipsoid[_f32]`.
    type Ellipsoid: Copy;
    /// `dqrrt_goal_tolerance[_f32]`.
    type Tol: Copy;
    /// `dqrrt_approach[_f32]`.
    type Approach: Copy;
    /// `dqrrt_keep_in[_f32]`.
    type KeepIn: Copy;
    /// `dqrrt_keep_out_cone[_f32]`.
    type KeepOutCone: Copy;
    /// `dqrrt_config[_f32]`.
    type Config: Copy;
    /// `dqrrt_progress[_f32]`.
    type Progress: Copy;
    /// The nearest-neighbour index (see `index.rs`).
    type Index: FfiIndex<Self::R>;
    /// The magic word at offset 0 of a live point block of this precision.
    const MAGIC: u64;
    /// The magic word at offset 0 of a live body block of this precision
    /// (`block.rs`).
    const MAGIC_BODY: u64;
    /// C pose to Rust pose.
    fn pose_in(c: &Self::Pose) -> Pose<Self::R>;
    /// C sphere to Rust sphere.
    fn sphere_in(c: &Self::Sphere) -> Sphere<Self::R>;
    /// C ellipsoid to Rust ellipsoid.
    fn ellipsoid_in(c: &Self::Ellipsoid) -> Ellipsoid<Self::R>;
    /// C tolerance to Rust tolerance.
    fn tol_in(c: &Self::Tol) -> GoalTolerance<Self::R>;
    /// C approach to Rust approach (an alignment half-angle of exactly 0:
    /// no alignment cone).
    fn approach_in(c: &Self::Approach) -> Approach<Self::R>;
    /// C keep-in cone to Rust keep-in cone.
    fn keep_in_in(c: &Self::KeepIn) -> KeepIn<Self::R>;
    /// C keep-out cone to Rust keep-out cone.
    fn keep_out_cone_in(c: &Self::KeepOutCone) -> KeepOutCone<Self::R>;
    /// C config to its raw parts.
    fn config_in(c: &Self::Config) -> RawConfig<Self::R>;
    /// The defaults as a C config.
    fn config_out(r: &RawConfig<Self::R>) -> Self::Config;
    /// Rust progress to C progress.
    fn progress_out(p: &Progress<Self::R>, first: Option<u32>) -> Self::Progress;
}

/// Double precision (`dqrrt_*`).
pub(crate) struct F64;
/// Single precision (`dqrrt_*_f32`).
pub(crate) struct F32;

macro_rules! precision {
    ($p:ident, $r:ty, $magic:expr, $magic_body:expr, $pose:ty, $sphere:ty, $ellipsoid:ty, $tol:ty,
     $cfg:ty, $bounds:ident, $progress:ty, $approach:ty, $keep_in:ty, $keep_out_cone:ty) => {
        impl Precision for $p {
            type R = $r;
            type Pose = $pose;
            type Sphere = $sphere;
            type Ellipsoid = $ellipsoid;
            type Tol = $tol;
            type Approach = $approach;
            type KeepIn = $keep_in;
            type KeepOutCone = $keep_out_cone;
            type Config = $cfg;
            type Progress = $progress;
            type Index = Grid<'static, $r>;
            const MAGIC: u64 = $magic;
            const MAGIC_BODY: u64 = $magic_body;

            fn pose_in(c: &$pose) -> Pose<$r> {
                let [x, y, z] = c.position;
                let [qw, qx, qy, qz] = c.orientation;
                Pose {
                    translation: Vec3::new(x, y, z),
                    rotation: Quat::new(qw, qx, qy, qz),
                }
            }

            fn sphere_in(c: &$sphere) -> Sphere<$r> {
                Sphere {
                    center: Vec3::from_array(c.center),
                    radius: c.radius,
                }
            }

            fn ellipsoid_in(c: &$ellipsoid) -> Ellipsoid<$r> {
                let [qw, qx, qy, qz] = c.orientation;
                Ellipsoid {
                    center: Vec3::from_array(c.center),
                    semi_axes: Vec3::from_array(c.semi_axes),
                    orientation: Quat::new(qw, qx, qy, qz),
                }
            }

            fn tol_in(c: &$tol) -> GoalTolerance<$r> {
                GoalTolerance {
                    translation: c.translation,
                    rotation: c.rotation,
                }
            }

            fn approach_in(c: &$approach) -> Approach<$r> {
                Approach {
                    port: Vec3::from_array(c.port),
                    axis: Vec3::from_array(c.axis),
                    half_angle: c.half_angle,
                    radius: c.radius,
                    body_point: Vec3::from_array(c.body_point),
                    // exactly zero (either sign) is the documented "none"
                    alignment: if c.alignment_half_angle == 0.0 {
                        None
                    } else {
                        Some(Alignment {
                            body_axis: Vec3::from_array(c.body_axis),
                            half_angle: c.alignment_half_angle,
                        })
                    },
                }
            }

            fn keep_in_in(c: &$keep_in) -> KeepIn<$r> {
                KeepIn {
                    body_axis: Vec3::from_array(c.body_axis),
                    target: Vec3::from_array(c.target),
                    half_angle: c.half_angle,
                }
            }

            fn keep_out_cone_in(c: &$keep_out_cone) -> KeepOutCone<$r> {
                KeepOutCone {
                    body_axis: Vec3::from_array(c.body_axis),
                    direction: Vec3::from_array(c.direction),
                    half_angle: c.half_angle,
                }
            }

            fn config_in(c: &$cfg) -> RawConfig<$r> {
                RawConfig {
                    bounds: Bounds::new(
                        Vec3::from_array(c.bounds.min),
                        Vec3::from_array(c.bounds.max),
                    ),
                    max_step: c.max_step,
                    goal_bias: c.goal_bias,
                    w_t: c.w_t,
                    w_r: c.w_r,
                    edge_resolution: c.edge_resolution,
                    rewire_radius: c.rewire_radius,
                    rewire_gamma: c.rewire_gamma,
                    seed: c.seed,
                    max_nodes: c.max_nodes,
                    max_keep_out: c.max_keep_out,
                    max_neighbours: c.max_neighbours,
                    steering: c.steering,
                    rewire: c.rewire,
                    max_body_spheres: c.max_body_spheres,
                    max_ellipsoids: c.max_ellipsoids,
                }
            }

            fn config_out(r: &RawConfig<$r>) -> $cfg {
                <$cfg>::from_raw(r)
            }

            fn progress_out(p: &Progress<$r>, first: Option<u32>) -> $progress {
                <$progress>::from_rust(p, first)
            }
        }

        impl $cfg {
            fn from_raw(r: &RawConfig<$r>) -> Self {
                Self {
                    bounds: $bounds {
                        min: r.bounds.min.to_array(),
                        max: r.bounds.max.to_array(),
                    },
                    max_step: r.max_step,
                    goal_bias: r.goal_bias,
                    w_t: r.w_t,
                    w_r: r.w_r,
                    edge_resolution: r.edge_resolution,
                    rewire_radius: r.rewire_radius,
                    rewire_gamma: r.rewire_gamma,
                    seed: r.seed,
                    max_nodes: r.max_nodes,
                    max_keep_out: r.max_keep_out,
                    max_neighbours: r.max_neighbours,
                    steering: r.steering,
                    rewire: r.rewire,
                    max_body_spheres: r.max_body_spheres,
                    max_ellipsoids: r.max_ellipsoids,
                }
            }
        }

        impl $progress {
            fn from_rust(p: &Progress<$r>, first: Option<u32>) -> Self {
                Self {
                    best_cost: p.best_cost,
                    iterations: p.iterations,
                    nodes: p.nodes,
                    first_solution_iteration: first.unwrap_or(u32::MAX),
                    solved: p.solved,
                    full: p.full,
                }
            }
        }
    };
}

precision!(
    F64,
    f64,
    0x6471_7272_7446_3634, // "dqrrtF64"
    0x6471_7272_7442_3634, // "dqrrtB64"
    dqrrt_pose,
    dqrrt_sphere,
    dqrrt_ellipsoid,
    dqrrt_goal_tolerance,
    dqrrt_config,
    dqrrt_bounds,
    dqrrt_progress,
    dqrrt_approach,
    dqrrt_keep_in,
    dqrrt_keep_out_cone
);
precision!(
    F32,
    f32,
    0x6471_7272_7446_3332, // "dqrrtF32"
    0x6471_7272_7442_3332, // "dqrrtB32"
    dqrrt_pose_f32,
    dqrrt_sphere_f32,
    dqrrt_ellipsoid_f32,
    dqrrt_goal_tolerance_f32,
    dqrrt_config_f32,
    dqrrt_bounds_f32,
    dqrrt_progress_f32,
    dqrrt_approach_f32,
    dqrrt_keep_in_f32,
    dqrrt_keep_out_cone_f32
);
