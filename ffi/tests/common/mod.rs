//! Shared helpers of the C API tests: one trait over the two precisions'
//! extern functions (so every test runs on `dqrrt_*` and `dqrrt_*_f32`),
//! aligned memory blocks, and a small test problem.
//!
//! Tests build configurations, poses and zones in double precision (the
//! `dqrrt_config` etc. types) and [`Api`] converts them to the precision
//! under test with `as f32` rounding, exactly as `dqrrt::Real::from_f64`
//! does on the Rust side.

#![allow(dead_code)]

use core::ffi::c_void;
use dqrrt_ffi::*;

/// One precision of the C API.
pub trait Api {
    /// `"f64"` or `"f32"`.
    const NAME: &'static str;
    /// The scalar.
    type R: Copy + PartialEq + core::fmt::Debug;
    /// C pose.
    type Pose: Copy + Default + PartialEq + core::fmt::Debug;
    /// C sphere.
    type Sphere: Copy;
    /// C ellipsoid.
    type Ellipsoid: Copy;
    /// C goal tolerance.
    type Tol: Copy;
    /// C config.
    type Config: Copy + Default + PartialEq + core::fmt::Debug;
    /// C progress.
    type Progress: Copy + Default + PartialEq + core::fmt::Debug;
    /// Opaque handle.
    type Planner;

    fn config(c: &dqrrt_config) -> Self::Config;
    fn pose(p: &dqrrt_pose) -> Self::Pose;
    fn sphere(s: &dqrrt_sphere) -> Self::Sphere;
    fn ellipsoid(e: &dqrrt_ellipsoid) -> Self::Ellipsoid;
    fn tol(t: &dqrrt_goal_tolerance) -> Self::Tol;
    /// The seven numbers of a pose as `f64` (exact).
    fn pose_f64(p: &Self::Pose) -> [f64; 7];
    /// The seven bit patterns of a pose.
    fn pose_bits(p: &Self::Pose) -> [u64; 7];
    /// (iterations, nodes, best_cost, solved, full, first_solution_iteration)
    fn parts(p: &Self::Progress) -> (u32, u32, f64, bool, bool, u32);

    fn size(max_nodes: u32, max_keep_out: u32) -> usize;
    unsafe fn size_for(c: *const Self::Config) -> usize;
    fn align() -> usize;
    unsafe fn config_default(out: *mut Self::Config) -> dqrrt_status;
    unsafe fn config_check(c: *const Self::Config, f: *mut dqrrt_config_field) -> dqrrt_status;
    unsafe fn init(
        mem: *mut c_void,
        len: usize,
        c: *const Self::Config,
        out: *mut *mut Self::Planner,
    ) -> dqrrt_status;
    unsafe fn add_keep_out(p: *mut Self::Planner, z: *const Self::Sphere, n: usize)
    -> dqrrt_status;
    unsafe fn add_body_spheres(
        p: *mut Self::Planner,
        b: *const Self::Sphere,
        n: usize,
    ) -> dqrrt_status;
    unsafe fn add_keep_out_ellipsoids(
        p: *mut Self::Planner,
        e: *const Self::Ellipsoid,
        n: usize,
    ) -> dqrrt_status;
    unsafe fn set_start_goal(
        p: *mut Self::Planner,
        s: *const Self::Pose,
        g: *const Self::Pose,
        t: *const Self::Tol,
    ) -> dqrrt_status;
    unsafe fn run(p: *mut Self::Planner, n: u32, out: *mut Self::Progress) -> dqrrt_status;
    unsafe fn progress(p: *const Self::Planner, out: *mut Self::Progress) -> dqrrt_status;
    unsafe fn path(
        p: *const Self::Planner,
        buf: *mut Self::Pose,
        len: usize,
        len_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn dense_path(
        p: *const Self::Planner,
        spacing: f64,
        buf: *mut Self::Pose,
        len: usize,
        len_out: *mut usize,
    ) -> dqrrt_status;
    unsafe fn reset(p: *mut Self::Planner) -> dqrrt_status;
    unsafe fn last_error_field(
        p: *const Self::Planner,
        out: *mut dqrrt_config_field,
    ) -> dqrrt_status;
    unsafe fn deinit(p: *mut Self::Planner) -> dqrrt_status;
}

macro_rules! api {
    ($name:ident, $label:literal, $r:ty, $pose:ident, $sphere:ident, $ellipsoid:ident, $tol:ident,
     $cfg:ident, $bounds:ident, $progress:ident, $planner:ident, $size:ident, $size_for:ident,
     $align:ident, $default:ident, $check:ident, $init:ident, $add:ident, $add_body:ident,
     $add_ellipsoids:ident, $set:ident, $run:ident, $prog:ident, $path:ident, $dense:ident,
     $reset:ident, $last:ident, $deinit:ident) => {
        /// The C API in this precision.
        pub struct $name;

        impl Api for $name {
            const NAME: &'static str = $label;
            type R = $r;
            type Pose = $pose;
            type Sphere = $sphere;
            type Ellipsoid = $ellipsoid;
            type Tol = $tol;
            type Config = $cfg;
            type Progress = $progress;
            type Planner = $planner;

            fn config(c: &dqrrt_config) -> $cfg {
                let a3 = |a: [f64; 3]| [a[0] as $r, a[1] as $r, a[2] as $r];
                $cfg::from(Cfg {
                    bounds: $bounds {
                        min: a3(c.bounds.min),
                        max: a3(c.bounds.max),
                    },
                    c: *c,
                })
            }
            fn pose(p: &dqrrt_pose) -> $pose {
                let q = p.orientation;
                let t = p.position;
                $pose {
                    position: [t[0] as $r, t[1] as $r, t[2] as $r],
                    orientation: [q[0] as $r, q[1] as $r, q[2] as $r, q[3] as $r],
                }
            }
            fn sphere(s: &dqrrt_sphere) -> $sphere {
                let c = s.center;
                $sphere {
                    center: [c[0] as $r, c[1] as $r, c[2] as $r],
                    radius: s.radius as $r,
                }
            }
            fn ellipsoid(e: &dqrrt_ellipsoid) -> $ellipsoid {
                let (c, a, q) = (e.center, e.semi_axes, e.orientation);
                $ellipsoid {
                    center: [c[0] as $r, c[1] as $r, c[2] as $r],
                    semi_axes: [a[0] as $r, a[1] as $r, a[2] as $r],
                    orientation: [q[0] as $r, q[1] as $r, q[2] as $r, q[3] as $r],
                }
            }
            fn tol(t: &dqrrt_goal_tolerance) -> $tol {
                $tol {
                    translation: t.translation as $r,
                    rotation: t.rotation as $r,
                }
            }
            fn pose_f64(p: &$pose) -> [f64; 7] {
                let (t, q) = (p.position, p.orientation);
                [t[0], t[1], t[2], q[0], q[1], q[2], q[3]].map(|x| x as f64)
            }
            fn pose_bits(p: &$pose) -> [u64; 7] {
                let (t, q) = (p.position, p.orientation);
                [t[0], t[1], t[2], q[0], q[1], q[2], q[3]].map(|x| x.to_bits() as u64)
            }
            fn parts(p: &$progress) -> (u32, u32, f64, bool, bool, u32) {
                (
                    p.iterations,
                    p.nodes,
                    p.best_cost as f64,
                    p.solved,
                    p.full,
                    p.first_solution_iteration,
                )
            }
            fn size(n: u32, k: u32) -> usize {
                $size(n, k)
            }
            unsafe fn size_for(c: *const $cfg) -> usize {
                unsafe { $size_for(c) }
            }
            fn align() -> usize {
                $align()
            }
            unsafe fn config_default(out: *mut $cfg) -> dqrrt_status {
                unsafe { $default(out) }
            }
            unsafe fn config_check(c: *const $cfg, f: *mut dqrrt_config_field) -> dqrrt_status {
                unsafe { $check(c, f) }
            }
            unsafe fn init(
                mem: *mut c_void,
                len: usize,
                c: *const $cfg,
                out: *mut *mut $planner,
            ) -> dqrrt_status {
                unsafe { $init(mem, len, c, out) }
            }
            unsafe fn add_keep_out(p: *mut $planner, z: *const $sphere, n: usize) -> dqrrt_status {
                unsafe { $add(p, z, n) }
            }
            unsafe fn add_body_spheres(
                p: *mut $planner,
                b: *const $sphere,
                n: usize,
            ) -> dqrrt_status {
                unsafe { $add_body(p, b, n) }
            }
            unsafe fn add_keep_out_ellipsoids(
                p: *mut $planner,
                e: *const $ellipsoid,
                n: usize,
            ) -> dqrrt_status {
                unsafe { $add_ellipsoids(p, e, n) }
            }
            unsafe fn set_start_goal(
                p: *mut $planner,
                s: *const $pose,
                g: *const $pose,
                t: *const $tol,
            ) -> dqrrt_status {
                unsafe { $set(p, s, g, t) }
            }
            unsafe fn run(p: *mut $planner, n: u32, out: *mut $progress) -> dqrrt_status {
                unsafe { $run(p, n, out) }
            }
            unsafe fn progress(p: *const $planner, out: *mut $progress) -> dqrrt_status {
                unsafe { $prog(p, out) }
            }
            unsafe fn path(
                p: *const $planner,
                buf: *mut $pose,
                len: usize,
                len_out: *mut usize,
            ) -> dqrrt_status {
                unsafe { $path(p, buf, len, len_out) }
            }
            unsafe fn dense_path(
                p: *const $planner,
                spacing: f64,
                buf: *mut $pose,
                len: usize,
                len_out: *mut usize,
            ) -> dqrrt_status {
                unsafe { $dense(p, spacing as $r, buf, len, len_out) }
            }
            unsafe fn reset(p: *mut $planner) -> dqrrt_status {
                unsafe { $reset(p) }
            }
            unsafe fn last_error_field(
                p: *const $planner,
                out: *mut dqrrt_config_field,
            ) -> dqrrt_status {
                unsafe { $last(p, out) }
            }
            unsafe fn deinit(p: *mut $planner) -> dqrrt_status {
                unsafe { $deinit(p) }
            }
        }
    };
}

/// A double config plus its bounds already in the target precision.
pub struct Cfg<B> {
    bounds: B,
    c: dqrrt_config,
}

impl From<Cfg<dqrrt_bounds>> for dqrrt_config {
    fn from(x: Cfg<dqrrt_bounds>) -> Self {
        dqrrt_config {
            bounds: x.bounds,
            ..x.c
        }
    }
}

impl From<Cfg<dqrrt_bounds_f32>> for dqrrt_config_f32 {
    fn from(x: Cfg<dqrrt_bounds_f32>) -> Self {
        let c = x.c;
        dqrrt_config_f32 {
            bounds: x.bounds,
            max_step: c.max_step as f32,
            goal_bias: c.goal_bias as f32,
            w_t: c.w_t as f32,
            w_r: c.w_r as f32,
            edge_resolution: c.edge_resolution as f32,
            rewire_radius: c.rewire_radius as f32,
            rewire_gamma: c.rewire_gamma as f32,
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
}

api!(
    F64,
    "f64",
    f64,
    dqrrt_pose,
    dqrrt_sphere,
    dqrrt_ellipsoid,
    dqrrt_goal_tolerance,
    dqrrt_config,
    dqrrt_bounds,
    dqrrt_progress,
    dqrrt_planner,
    dqrrt_planner_size,
    dqrrt_planner_size_for,
    dqrrt_planner_align,
    dqrrt_config_default,
    dqrrt_config_check,
    dqrrt_planner_init,
    dqrrt_planner_add_keep_out,
    dqrrt_planner_add_body_spheres,
    dqrrt_planner_add_keep_out_ellipsoids,
    dqrrt_planner_set_start_goal,
    dqrrt_planner_run,
    dqrrt_planner_progress,
    dqrrt_planner_path,
    dqrrt_planner_dense_path,
    dqrrt_planner_reset,
    dqrrt_planner_last_error_field,
    dqrrt_planner_deinit
);
api!(
    F32,
    "f32",
    f32,
    dqrrt_pose_f32,
    dqrrt_sphere_f32,
    dqrrt_ellipsoid_f32,
    dqrrt_goal_tolerance_f32,
    dqrrt_config_f32,
    dqrrt_bounds_f32,
    dqrrt_progress_f32,
    dqrrt_planner_f32,
    dqrrt_planner_size_f32,
    dqrrt_planner_size_for_f32,
    dqrrt_planner_align_f32,
    dqrrt_config_default_f32,
    dqrrt_config_check_f32,
    dqrrt_planner_init_f32,
    dqrrt_planner_add_keep_out_f32,
    dqrrt_planner_add_body_spheres_f32,
    dqrrt_planner_add_keep_out_ellipsoids_f32,
    dqrrt_planner_set_start_goal_f32,
    dqrrt_planner_run_f32,
    dqrrt_planner_progress_f32,
    dqrrt_planner_path_f32,
    dqrrt_planner_dense_path_f32,
    dqrrt_planner_reset_f32,
    dqrrt_planner_last_error_field_f32,
    dqrrt_planner_deinit_f32
);

/// Caller memory: `u64` words, so 8-byte aligned; `byte_offset` shifts the
/// start for misalignment tests.
pub struct Block {
    words: Vec<u64>,
}

impl Block {
    /// At least `bytes` bytes (plus 8 spare for offset starts), filled with
    /// `fill`.
    pub fn new(bytes: usize, fill: u8) -> Self {
        let n = bytes.div_ceil(8) + 1;
        Self {
            words: vec![u64::from_ne_bytes([fill; 8]); n],
        }
    }
    /// The start of the block, `offset` bytes in.
    pub fn ptr(&mut self, offset: usize) -> *mut c_void {
        unsafe { self.words.as_mut_ptr().cast::<u8>().add(offset).cast() }
    }
    /// Usable bytes from the start.
    pub fn len(&self) -> usize {
        (self.words.len() - 1) * 8
    }
}

/// The test problem: the 100 m cube, one zone in the middle.
pub fn base_config() -> dqrrt_config {
    let mut c = dqrrt_config::default();
    assert_eq!(unsafe { dqrrt_config_default(&mut c) }, dqrrt_status::Ok);
    c.max_nodes = 300;
    c.max_keep_out = 4;
    c
}

pub fn pose(t: [f64; 3], q: [f64; 4]) -> dqrrt_pose {
    dqrrt_pose {
        position: t,
        orientation: q,
    }
}

pub const IDENTITY: [f64; 4] = [1.0, 0.0, 0.0, 0.0];

pub fn start() -> dqrrt_pose {
    pose([5.0, 5.0, 5.0], IDENTITY)
}

pub fn goal() -> dqrrt_pose {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    pose([60.0, 60.0, 60.0], [h, 0.0, 0.0, h])
}

pub fn tolerance() -> dqrrt_goal_tolerance {
    dqrrt_goal_tolerance {
        translation: 2.0,
        rotation: 0.2,
    }
}

pub fn middle_zone() -> dqrrt_sphere {
    dqrrt_sphere {
        center: [30.0, 30.0, 30.0],
        radius: 8.0,
    }
}

/// A live planner of the test problem in `block` (zones added, start and
/// goal set).
pub fn ready<A: Api>(block: &mut Block, c: &dqrrt_config) -> *mut A::Planner {
    let cfg = A::config(c);
    let mut p: *mut A::Planner = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            A::init(block.ptr(0), block.len(), &cfg, &mut p),
            dqrrt_status::Ok
        );
        let z = A::sphere(&middle_zone());
        assert_eq!(A::add_keep_out(p, &z, 1), dqrrt_status::Ok);
        let (s, g, t) = (A::pose(&start()), A::pose(&goal()), A::tol(&tolerance()));
        assert_eq!(A::set_start_goal(p, &s, &g, &t), dqrrt_status::Ok);
    }
    p
}

/// The progress of a live planner.
pub fn progress<A: Api>(p: *const A::Planner) -> A::Progress {
    let mut out = A::Progress::default();
    assert_eq!(unsafe { A::progress(p, &mut out) }, dqrrt_status::Ok);
    out
}

/// The node path of a solved planner.
pub fn path<A: Api>(p: *const A::Planner) -> Vec<A::Pose> {
    let mut n = 0usize;
    let s = unsafe { A::path(p, std::ptr::null_mut(), 0, &mut n) };
    assert_eq!(s, dqrrt_status::BufferTooSmall);
    let mut buf = vec![A::Pose::default(); n];
    let mut m = 0usize;
    assert_eq!(
        unsafe { A::path(p, buf.as_mut_ptr(), n, &mut m) },
        dqrrt_status::Ok
    );
    assert_eq!(m, n);
    buf
}

/// The dense path of a solved planner.
pub fn dense_path<A: Api>(p: *const A::Planner, spacing: f64) -> Vec<A::Pose> {
    let mut n = 0usize;
    let s = unsafe { A::dense_path(p, spacing, std::ptr::null_mut(), 0, &mut n) };
    assert_eq!(s, dqrrt_status::BufferTooSmall);
    let mut buf = vec![A::Pose::default(); n];
    let mut m = 0usize;
    assert_eq!(
        unsafe { A::dense_path(p, spacing, buf.as_mut_ptr(), n, &mut m) },
        dqrrt_status::Ok
    );
    assert_eq!(m, n);
    buf
}

/// The constraint calls of one precision (issue 23): C values are built in
/// double and rounded with `as f32` as [`Api`] rounds.
pub trait ConsApi: Api {
    /// C approach.
    type Approach: Copy;
    /// C keep-in cone.
    type KeepIn: Copy;
    /// C keep-out cone.
    type KeepOutCone: Copy;
    fn approach(a: &dqrrt_approach) -> Self::Approach;
    fn keep_in(k: &dqrrt_keep_in) -> Self::KeepIn;
    fn keep_out_cone(k: &dqrrt_keep_out_cone) -> Self::KeepOutCone;
    unsafe fn set_approach(p: *mut Self::Planner, a: *const Self::Approach) -> dqrrt_status;
    unsafe fn clear_approach(p: *mut Self::Planner) -> dqrrt_status;
    unsafe fn add_keep_in_cones(
        p: *mut Self::Planner,
        c: *const Self::KeepIn,
        n: usize,
    ) -> dqrrt_status;
    unsafe fn add_keep_out_cones(
        p: *mut Self::Planner,
        c: *const Self::KeepOutCone,
        n: usize,
    ) -> dqrrt_status;
}

macro_rules! cons_api {
    ($name:ident, $r:ty, $planner:ident, $approach:ident, $keep_in:ident, $keep_out:ident,
     $set:ident, $clear:ident, $add_in:ident, $add_out:ident) => {
        impl ConsApi for $name {
            type Approach = $approach;
            type KeepIn = $keep_in;
            type KeepOutCone = $keep_out;
            fn approach(a: &dqrrt_approach) -> $approach {
                let v = |x: [f64; 3]| [x[0] as $r, x[1] as $r, x[2] as $r];
                $approach {
                    port: v(a.port),
                    axis: v(a.axis),
                    half_angle: a.half_angle as $r,
                    radius: a.radius as $r,
                    body_point: v(a.body_point),
                    body_axis: v(a.body_axis),
                    alignment_half_angle: a.alignment_half_angle as $r,
                }
            }
            fn keep_in(k: &dqrrt_keep_in) -> $keep_in {
                let v = |x: [f64; 3]| [x[0] as $r, x[1] as $r, x[2] as $r];
                $keep_in {
                    body_axis: v(k.body_axis),
                    target: v(k.target),
                    half_angle: k.half_angle as $r,
                }
            }
            fn keep_out_cone(k: &dqrrt_keep_out_cone) -> $keep_out {
                let v = |x: [f64; 3]| [x[0] as $r, x[1] as $r, x[2] as $r];
                $keep_out {
                    body_axis: v(k.body_axis),
                    direction: v(k.direction),
                    half_angle: k.half_angle as $r,
                }
            }
            unsafe fn set_approach(p: *mut $planner, a: *const $approach) -> dqrrt_status {
                unsafe { $set(p, a) }
            }
            unsafe fn clear_approach(p: *mut $planner) -> dqrrt_status {
                unsafe { $clear(p) }
            }
            unsafe fn add_keep_in_cones(
                p: *mut $planner,
                c: *const $keep_in,
                n: usize,
            ) -> dqrrt_status {
                unsafe { $add_in(p, c, n) }
            }
            unsafe fn add_keep_out_cones(
                p: *mut $planner,
                c: *const $keep_out,
                n: usize,
            ) -> dqrrt_status {
                unsafe { $add_out(p, c, n) }
            }
        }
    };
}

cons_api!(
    F64,
    f64,
    dqrrt_planner,
    dqrrt_approach,
    dqrrt_keep_in,
    dqrrt_keep_out_cone,
    dqrrt_planner_set_approach,
    dqrrt_planner_clear_approach,
    dqrrt_planner_add_keep_in_cones,
    dqrrt_planner_add_keep_out_cones
);
cons_api!(
    F32,
    f32,
    dqrrt_planner_f32,
    dqrrt_approach_f32,
    dqrrt_keep_in_f32,
    dqrrt_keep_out_cone_f32,
    dqrrt_planner_set_approach_f32,
    dqrrt_planner_clear_approach_f32,
    dqrrt_planner_add_keep_in_cones_f32,
    dqrrt_planner_add_keep_out_cones_f32
);
