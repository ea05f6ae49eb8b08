//! The C API with arbitrary call sequences and arguments, in both
//! precisions: NULL pointers, short and misaligned buffers, zero lengths,
//! calls before init, after reset, after deinit, on a block that was never
//! initialised, with a handle of the other precision, on a byte copy of a
//! live block, arbitrary status and field numbers, arbitrary configurations,
//! zones and poses. Calls go through the exported `extern "C"` functions.
//!
//! Invariants, besides "no crash" (AddressSanitizer makes that "no
//! out-of-bounds or use of freed memory"):
//! - every call returns a documented status;
//! - a call that fails leaves a ready planner's progress as it was;
//! - a path copy that fails writes nothing; one that succeeds writes
//!   `*len_out <= len` finite poses and nothing past them; `BUFFER_TOO_SMALL`
//!   reports a needed length above `len`;
//! - calls on a never-initialised block, after `deinit`, or with the other
//!   precision's handle return `NOT_INITIALIZED` (or an earlier argument
//!   error); on a moved copy never `OK`.
#![no_main]

use core::ffi::c_void;
use dqrrt::{Bounds, Vec3};
use dqrrt_ffi::*;
use dqrrt_fuzz::bytes::Bytes;
use dqrrt_fuzz::problem::longest_edge;
use libfuzzer_sys::fuzz_target;

/// Node and zone capacities the blocks are sized for (a configuration may
/// ask for more: init must then say `BUFFER_TOO_SMALL`).
const NODES: u32 = 48;
const ZONES: u32 = 6;
/// Most calls per input.
const CALLS: usize = 64;
/// Most checked poses per edge for which `run` is called (keeps inputs fast).
const MAX_EDGE_SAMPLES: f64 = 2000.0;

/// `DQRRT_FUZZ_TRACE=1` prints every call (for reproducing a finding).
fn trace() -> bool {
    static T: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *T.get_or_init(|| std::env::var_os("DQRRT_FUZZ_TRACE").is_some())
}

fn known(s: dqrrt_status) -> bool {
    (0..=12).contains(&(s as i32))
}

fn refused(s: dqrrt_status) -> bool {
    matches!(
        s,
        dqrrt_status::NotInitialized | dqrrt_status::NullPointer | dqrrt_status::BadAlignment
    )
}

macro_rules! session {
    ($name:ident, $real:ty, $cfg:ident, $pose:ident, $sphere:ident, $tol:ident, $prog:ident, $planner:ident,
     $other:ident, $other_init:ident, $other_default:ident, $other_size:ident, $other_reset:ident,
     $size:ident, $align:ident, $default:ident, $check:ident, $init:ident, $add:ident, $set:ident,
     $run:ident, $progress:ident, $path:ident, $dense:ident, $reset:ident, $last:ident, $deinit:ident) => {
        /// The most checked poses one edge of a planner with `cfg` can need.
        fn cost_bound(cfg: &$cfg) -> f64 {
            let v = |a: [$real; 3]| Vec3::new(a[0], a[1], a[2]);
            let b = Bounds::new(v(cfg.bounds.min), v(cfg.bounds.max));
            let step = core::f64::consts::FRAC_PI_2 * f64::from(cfg.max_step);
            let r = if cfg.rewire == 0 {
                f64::from(cfg.rewire_radius)
            } else {
                f64::from(cfg.rewire_gamma).min(f64::from(cfg.max_step))
            };
            let reach = (step.max(r) / f64::from(cfg.w_t)).min(longest_edge(&b));
            core::f64::consts::FRAC_PI_2 * reach / f64::from(cfg.edge_resolution)
        }

        fn $name(b: &mut Bytes<'_>) {
            let need = $size(NODES, ZONES);
            assert!(need > 0, "size of a small planner is 0");
            let align = $align();
            assert!(align.is_power_of_two() && align <= 8, "alignment {align}");
            // u64 words: aligned for the block on x86_64
            let words = need.div_ceil(8) + 1;
            let mut mem = vec![0u64; words];
            let mut never = vec![
                if b.u8() & 1 == 0 {
                    0
                } else {
                    0xAAAA_AAAA_AAAA_AAAAu64
                };
                words
            ];
            let mut copy = vec![0u64; words];
            // a planner of the other precision, for the wrong-handle calls
            let other_need = $other_size(NODES, ZONES);
            let mut other_mem = vec![0u64; other_need.div_ceil(8) + 1];
            let mut other: *mut $other = core::ptr::null_mut();
            {
                // SAFETY: `oc` is a writable config.
                let mut oc = unsafe { core::mem::zeroed() };
                assert_eq!(unsafe { $other_default(&mut oc) }, dqrrt_status::Ok);
                oc.max_nodes = NODES;
                oc.max_keep_out = ZONES;
                // SAFETY: `other_mem` is valid for `other_need` bytes and used only through the handle.
                let s = unsafe {
                    $other_init(other_mem.as_mut_ptr().cast(), other_need, &oc, &mut other)
                };
                assert_eq!(s, dqrrt_status::Ok, "default init of the other precision");
            }

            // SAFETY: a zeroed config is a valid value (numbers only).
            let mut cfg: $cfg = unsafe { core::mem::zeroed() };
            // SAFETY: `cfg` is a valid, aligned, writable config.
            assert_eq!(unsafe { $default(&mut cfg) }, dqrrt_status::Ok);
            cfg.max_nodes = NODES;
            cfg.max_keep_out = ZONES;
            let mut handle: *mut $planner = core::ptr::null_mut();
            let mut live = false; // an init succeeded on `mem` and no deinit since
            let mut ready = false; // start and goal set since that init
            let mut deinited = false;
            let mut runnable = false; // the live planner's edges are cheap enough to run
            let real = |b: &mut Bytes<'_>| b.f64() as $real;
            for _ in 0..CALLS {
                if !b.has_more() {
                    break;
                }
                let op = b.u8() % 16;
                let mask = b.u8();
                // the handle a call gets: NULL, never initialised, the live one,
                // or (later ops) a moved copy
                let which = mask & 3;
                let target: *mut $planner = match which {
                    0 => core::ptr::null_mut(),
                    1 => never.as_mut_ptr().cast(),
                    _ => handle,
                };
                let on_live = which >= 2 && live;
                let was_deinited = deinited && !live;
                let was_null = handle.is_null();
                // SAFETY: a zeroed progress is a valid value.
                let mut before: $prog = unsafe { core::mem::zeroed() };
                // SAFETY: the handle is live; `before` is writable.
                let had =
                    live && ready && unsafe { $progress(handle, &mut before) } == dqrrt_status::Ok;
                let marker = $pose {
                    position: [7.0; 3],
                    orientation: [7.0; 4],
                };
                let status = match op {
                    0 => {
                        match b.u8() % 16 {
                            0 => cfg.bounds.min = [real(b), real(b), real(b)],
                            1 => cfg.bounds.max = [real(b), real(b), real(b)],
                            2 => cfg.max_step = real(b),
                            3 => cfg.goal_bias = real(b),
                            4 => cfg.w_t = real(b),
                            5 => cfg.w_r = real(b),
                            6 => cfg.edge_resolution = real(b),
                            7 => cfg.rewire_radius = real(b),
                            8 => cfg.rewire_gamma = real(b),
                            9 => cfg.seed = b.u64(),
                            10 => cfg.max_nodes = b.u32() % (2 * NODES + 2),
                            11 => cfg.max_keep_out = b.u32() % (2 * ZONES + 2),
                            12 => cfg.max_neighbours = b.u32() % 80,
                            13 => cfg.steering = b.u32() % 3,
                            14 => cfg.rewire = b.u32() % 3,
                            _ => {
                                cfg.max_nodes = b.u32();
                                cfg.max_keep_out = b.u32();
                            }
                        }
                        dqrrt_status::Ok
                    }
                    1 => {
                        let mut field = dqrrt_config_field::Other;
                        let f: *mut dqrrt_config_field = if mask & 4 == 0 {
                            &mut field
                        } else {
                            core::ptr::null_mut()
                        };
                        let c: *const $cfg = if mask & 8 == 0 {
                            &cfg
                        } else {
                            core::ptr::null()
                        };
                        // SAFETY: each pointer is NULL or valid for its type.
                        let s = unsafe { $check(c, f) };
                        if s == dqrrt_status::Ok {
                            assert_eq!(
                                field,
                                dqrrt_config_field::None,
                                "check OK but a field named"
                            );
                        }
                        s
                    }
                    2 => {
                        let len = match b.u8() % 4 {
                            0 => 0,
                            1 => need / 2,
                            2 => need - 1,
                            _ => need,
                        };
                        let m: *mut c_void = if mask & 4 == 0 {
                            mem.as_mut_ptr().cast()
                        } else {
                            core::ptr::null_mut()
                        };
                        let c: *const $cfg = if mask & 8 == 0 {
                            &cfg
                        } else {
                            core::ptr::null()
                        };
                        let mut out: *mut $planner = core::ptr::null_mut();
                        let o: *mut *mut $planner = if mask & 16 == 0 {
                            &mut out
                        } else {
                            core::ptr::null_mut()
                        };
                        // SAFETY: `m` is NULL or valid for `len <= need` bytes and used only through the handle.
                        let s = unsafe { $init(m, len, c, o) };
                        if s == dqrrt_status::Ok {
                            assert!(!out.is_null(), "init OK without a handle");
                            assert!(
                                len >= $size(cfg.max_nodes, cfg.max_keep_out),
                                "init OK in a short block"
                            );
                            handle = out;
                            live = true;
                            ready = false;
                            deinited = false;
                            runnable = cost_bound(&cfg) <= MAX_EDGE_SAMPLES;
                        }
                        s
                    }
                    3 => {
                        let n = usize::from(b.u8() % 5);
                        let zones: Vec<$sphere> = (0..n)
                            .map(|_| $sphere {
                                center: [real(b), real(b), real(b)],
                                radius: real(b),
                            })
                            .collect();
                        let z: *const $sphere = if mask & 4 == 0 {
                            zones.as_ptr()
                        } else {
                            core::ptr::null()
                        };
                        // SAFETY: `z` is NULL or points to `n` readable spheres.
                        unsafe { $add(target, z, n) }
                    }
                    4 => {
                        let pose = |b: &mut Bytes<'_>| $pose {
                            position: [real(b), real(b), real(b)],
                            orientation: [real(b), real(b), real(b), real(b)],
                        };
                        let (start, goal) = (pose(b), pose(b));
                        let tol = $tol {
                            translation: real(b),
                            rotation: real(b),
                        };
                        let sp: *const $pose = if mask & 4 == 0 {
                            &start
                        } else {
                            core::ptr::null()
                        };
                        let gp: *const $pose = if mask & 8 == 0 {
                            &goal
                        } else {
                            core::ptr::null()
                        };
                        let tp: *const $tol = if mask & 16 == 0 {
                            &tol
                        } else {
                            core::ptr::null()
                        };
                        // SAFETY: each pointer is NULL or points to a readable value.
                        let s = unsafe { $set(target, sp, gp, tp) };
                        if s == dqrrt_status::Ok && on_live {
                            ready = true;
                        }
                        s
                    }
                    5 => {
                        let n = u32::from(b.u8() % 64);
                        // SAFETY: a zeroed progress is a valid value.
                        let mut pr: $prog = unsafe { core::mem::zeroed() };
                        let o: *mut $prog = if mask & 4 == 0 {
                            &mut pr
                        } else {
                            core::ptr::null_mut()
                        };
                        if on_live && ready && !runnable {
                            dqrrt_status::Ok // valid but too slow for a fuzz input
                        } else {
                            // SAFETY: `o` is NULL or a writable progress.
                            let s = unsafe { $run(target, n, o) };
                            if s == dqrrt_status::Ok && !o.is_null() {
                                assert!(!pr.best_cost.is_nan(), "best cost NaN");
                                assert!(
                                    pr.nodes >= 1 && pr.nodes <= NODES * 2 + 2,
                                    "{} nodes",
                                    pr.nodes
                                );
                                assert_eq!(
                                    pr.solved,
                                    pr.best_cost.is_finite(),
                                    "solved flag and cost disagree"
                                );
                            }
                            s
                        }
                    }
                    6 => {
                        // SAFETY: a zeroed progress is a valid value.
                        let mut pr: $prog = unsafe { core::mem::zeroed() };
                        let o: *mut $prog = if mask & 4 == 0 {
                            &mut pr
                        } else {
                            core::ptr::null_mut()
                        };
                        // SAFETY: `o` is NULL or a writable progress.
                        unsafe { $progress(target, o) }
                    }
                    7 | 8 => {
                        let len = usize::from(b.u8() % 80);
                        let mut buf = vec![marker; len];
                        let bp: *mut $pose = if mask & 4 == 0 {
                            buf.as_mut_ptr()
                        } else {
                            core::ptr::null_mut()
                        };
                        let mut got = usize::MAX;
                        let lp: *mut usize = if mask & 8 == 0 {
                            &mut got
                        } else {
                            core::ptr::null_mut()
                        };
                        let s = if op == 7 {
                            // SAFETY: `bp` is NULL or writable for `len` poses; `lp` NULL or writable.
                            unsafe { $path(target, bp, len, lp) }
                        } else {
                            let spacing = real(b);
                            // SAFETY: as above.
                            unsafe { $dense(target, spacing, bp, len, lp) }
                        };
                        if s == dqrrt_status::Ok {
                            assert!(got <= len, "wrote {got} poses into {len}");
                            for p in &buf[..got] {
                                let finite = p
                                    .position
                                    .iter()
                                    .chain(&p.orientation)
                                    .all(|x| x.is_finite());
                                assert!(finite, "path pose not finite");
                            }
                            assert!(
                                buf[got..].iter().all(|p| *p == marker),
                                "wrote past *len_out"
                            );
                        } else {
                            assert!(buf.iter().all(|p| *p == marker), "a failed path call wrote");
                            if s == dqrrt_status::BufferTooSmall && !lp.is_null() {
                                assert!(got > len, "BUFFER_TOO_SMALL but {got} needed for {len}");
                            }
                        }
                        s
                    }
                    // SAFETY: `target` is NULL, the never-initialised block or the handle.
                    9 => unsafe { $reset(target) },
                    10 => {
                        let mut f = dqrrt_config_field::Other;
                        let o: *mut dqrrt_config_field = if mask & 4 == 0 {
                            &mut f
                        } else {
                            core::ptr::null_mut()
                        };
                        // SAFETY: `o` NULL or writable.
                        unsafe { $last(target, o) }
                    }
                    11 => {
                        // SAFETY: as reset.
                        let s = unsafe { $deinit(target) };
                        if s == dqrrt_status::Ok && on_live {
                            live = false;
                            ready = false;
                            deinited = true;
                        }
                        s
                    }
                    12 => {
                        let (x, y) = (b.u32(), b.u32());
                        let n = $size(x, y);
                        if x == 0 || x == u32::MAX {
                            assert_eq!(n, 0, "size for {x} nodes");
                        }
                        dqrrt_status::Ok
                    }
                    13 => {
                        let s = dqrrt_status_name(b.u32() as i32);
                        let f = dqrrt_config_field_name(b.u32() as i32);
                        assert!(!s.is_null() && !f.is_null(), "a name is NULL");
                        // SAFETY: the names are NUL-terminated static strings (the documented contract).
                        unsafe {
                            let _ = core::ffi::CStr::from_ptr(s);
                            let _ = core::ffi::CStr::from_ptr(f);
                            let _ = core::ffi::CStr::from_ptr(dqrrt_version_string());
                        }
                        let _ = dqrrt_version();
                        dqrrt_status::Ok
                    }
                    14 => {
                        // the other precision's live handle, and a misaligned one
                        // SAFETY: `other` is a live handle of the other precision;
                        // passing it here is the documented NOT_INITIALIZED case.
                        let s = unsafe { $reset(other.cast()) };
                        assert_eq!(
                            s,
                            dqrrt_status::NotInitialized,
                            "the other precision's handle was accepted"
                        );
                        // SAFETY: the other planner is live and untouched by the call above.
                        assert!(matches!(
                            unsafe { $other_reset(other) },
                            dqrrt_status::Ok | dqrrt_status::WrongState
                        ));
                        let odd = mem
                            .as_mut_ptr()
                            .cast::<u8>()
                            .wrapping_add(1 + usize::from(mask >> 5))
                            .cast::<$planner>();
                        // SAFETY: points into valid memory of `mem`; the library must refuse it.
                        let s = unsafe { $reset(odd) };
                        assert!(refused(s), "reset on a misaligned handle returned {s:?}");
                        s
                    }
                    _ => {
                        // a byte copy of the block: every call on it refused
                        copy.copy_from_slice(&mem);
                        let c: *mut $planner = copy.as_mut_ptr().cast();
                        // SAFETY: `copy` is valid memory; the library must detect the copy.
                        let s = unsafe { $reset(c) };
                        let mut pr: $prog = unsafe { core::mem::zeroed() };
                        // SAFETY: as above.
                        let s2 = unsafe { $progress(c, &mut pr) };
                        for x in [s, s2] {
                            assert!(x != dqrrt_status::Ok, "a moved copy was accepted ({x:?})");
                            assert!(
                                matches!(
                                    x,
                                    dqrrt_status::MemoryMoved | dqrrt_status::NotInitialized
                                ),
                                "a moved copy gave {x:?}"
                            );
                        }
                        s
                    }
                };
                if trace() {
                    eprintln!("call {op} handle {which} -> {status:?} (live {live}, ready {ready}, deinited {deinited})");
                }
                assert!(known(status), "unknown status {}", status as i32);
                let handle_call = (3..=11).contains(&op);
                if handle_call && which == 1 {
                    assert!(
                        refused(status),
                        "call {op} on a never-initialised block returned {status:?}"
                    );
                }
                if handle_call && which >= 2 && was_deinited {
                    assert!(
                        refused(status),
                        "call {op} after deinit returned {status:?}"
                    );
                }
                if handle_call && which >= 2 && was_null {
                    assert_eq!(
                        status,
                        dqrrt_status::NullPointer,
                        "call {op} before any init"
                    );
                }
                if had && status != dqrrt_status::Ok && live {
                    // SAFETY: a zeroed progress is a valid value; the handle is live.
                    let mut after: $prog = unsafe { core::mem::zeroed() };
                    let s = unsafe { $progress(handle, &mut after) };
                    assert_eq!(
                        s,
                        dqrrt_status::Ok,
                        "call {op} failed with {status:?} and broke the planner"
                    );
                    let same = before.iterations == after.iterations
                        && before.nodes == after.nodes
                        && before.best_cost.to_bits() == after.best_cost.to_bits()
                        && before.solved == after.solved;
                    assert!(
                        same,
                        "call {op} failed with {status:?} but changed the planner"
                    );
                }
            }
        }
    };
}

session!(
    session_f64,
    f64,
    dqrrt_config,
    dqrrt_pose,
    dqrrt_sphere,
    dqrrt_goal_tolerance,
    dqrrt_progress,
    dqrrt_planner,
    dqrrt_planner_f32,
    dqrrt_planner_init_f32,
    dqrrt_config_default_f32,
    dqrrt_planner_size_f32,
    dqrrt_planner_reset_f32,
    dqrrt_planner_size,
    dqrrt_planner_align,
    dqrrt_config_default,
    dqrrt_config_check,
    dqrrt_planner_init,
    dqrrt_planner_add_keep_out,
    dqrrt_planner_set_start_goal,
    dqrrt_planner_run,
    dqrrt_planner_progress,
    dqrrt_planner_path,
    dqrrt_planner_dense_path,
    dqrrt_planner_reset,
    dqrrt_planner_last_error_field,
    dqrrt_planner_deinit
);

mod f32_api {
    use super::*;
    session!(
        session_f32,
        f32,
        dqrrt_config_f32,
        dqrrt_pose_f32,
        dqrrt_sphere_f32,
        dqrrt_goal_tolerance_f32,
        dqrrt_progress_f32,
        dqrrt_planner_f32,
        dqrrt_planner,
        dqrrt_planner_init,
        dqrrt_config_default,
        dqrrt_planner_size,
        dqrrt_planner_reset,
        dqrrt_planner_size_f32,
        dqrrt_planner_align_f32,
        dqrrt_config_default_f32,
        dqrrt_config_check_f32,
        dqrrt_planner_init_f32,
        dqrrt_planner_add_keep_out_f32,
        dqrrt_planner_set_start_goal_f32,
        dqrrt_planner_run_f32,
        dqrrt_planner_progress_f32,
        dqrrt_planner_path_f32,
        dqrrt_planner_dense_path_f32,
        dqrrt_planner_reset_f32,
        dqrrt_planner_last_error_field_f32,
        dqrrt_planner_deinit_f32
    );
    pub(super) fn run(b: &mut Bytes<'_>) {
        session_f32(b)
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    if b.u8() & 1 == 0 {
        session_f64(&mut b)
    } else {
        f32_api::run(&mut b)
    }
});
