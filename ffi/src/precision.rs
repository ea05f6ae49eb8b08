//! The two precisions: which C structs belong to each, and the (identical)
//! conversions between them and the Rust types.

use crate::engine::{Precision, RawConfig};
use crate::types::*;
use dqrrt::{Bounds, GoalTolerance, Grid, Pose, Progress, Quat, Sphere, Vec3};

/// Double precision (`dqrrt_*`).
pub(crate) struct F64;
/// Single precision (`dqrrt_*_f32`).
pub(crate) struct F32;

macro_rules! precision {
    ($p:ident, $r:ty, $magic:expr, $pose:ty, $sphere:ty, $tol:ty, $cfg:ty, $bounds:ident, $progress:ty) => {
        impl Precision for $p {
            type R = $r;
            type Pose = $pose;
            type Sphere = $sphere;
            type Tol = $tol;
            type Config = $cfg;
            type Progress = $progress;
            type Index = Grid<'static, $r>;
            const MAGIC: u64 = $magic;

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

            fn tol_in(c: &$tol) -> GoalTolerance<$r> {
                GoalTolerance {
                    translation: c.translation,
                    rotation: c.rotation,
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
    dqrrt_pose,
    dqrrt_sphere,
    dqrrt_goal_tolerance,
    dqrrt_config,
    dqrrt_bounds,
    dqrrt_progress
);
precision!(
    F32,
    f32,
    0x6471_7272_7446_3332, // "dqrrtF32"
    dqrrt_pose_f32,
    dqrrt_sphere_f32,
    dqrrt_goal_tolerance_f32,
    dqrrt_config_f32,
    dqrrt_bounds_f32,
    dqrrt_progress_f32
);
