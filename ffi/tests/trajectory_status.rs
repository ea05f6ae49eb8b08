//! The trajectory calls' statuses, called from Rust: every NULL and
//! misaligned pointer, a bad steering, every bad limit, short paths and
//! bad poses, too small buffers, bad steps, bad orbits and altitudes,
//! singular transfers and bad states, each with its status and its index,
//! and nothing written (buffers and outputs filled with a sentinel and
//! compared byte for byte afterwards; the edge buffer, the path calls'
//! working memory, is written only once the timing succeeded). Every test
//! runs in both precisions. The first test holds the statuses to
//! `dqrrt::TrajectoryError`: one status per variant, of the same name.

mod traj;

use dqrrt::{Pose, Quat, RateLimits, Real, Steering, Vec3};
use dqrrt_ffi::*;
use std::ffi::CStr;
use std::ptr::{null, null_mut};
use traj::*;

macro_rules! both {
    ($($name:ident),* $(,)?) => {
        mod f64_api { $( #[test] fn $name() { super::$name::<super::T64>(); } )* }
        mod f32_api { $( #[test] fn $name() { super::$name::<super::T32>(); } )* }
    };
}

both!(
    pointers_are_checked_in_order_and_nothing_is_written,
    a_bad_steering_or_path_length_is_an_invalid_argument,
    every_bad_limit_has_its_status,
    short_paths_and_bad_poses_are_refused_with_their_index,
    too_small_buffers_are_refused,
    bad_time_steps_are_refused,
    bad_orbits_and_altitudes_are_refused,
    singular_transfers_and_bad_states_are_refused,
    the_edge_buffer_is_written_once_the_timing_succeeds,
);

use dqrrt_status as S;

fn status_name(v: i32) -> String {
    unsafe { CStr::from_ptr(dqrrt_status_name(v)) }
        .to_str()
        .expect("ASCII")
        .to_string()
}

/// `CamelCase` as `SCREAMING_SNAKE_CASE`.
fn screaming(camel: &str) -> String {
    let mut s = String::new();
    for (i, c) in camel.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            s.push('_');
        }
        s.push(c.to_ascii_uppercase());
    }
    s
}

/// The variants of `dqrrt::TrajectoryError`, read from its source.
fn trajectory_error_variants() -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(dir.join("../src/error.rs")).expect("src/error.rs");
    let body = src
        .split_once("pub enum TrajectoryError {")
        .and_then(|(_, rest)| rest.split_once("\n}"))
        .map(|(body, _)| body)
        .expect("the enum");
    body.lines()
        .filter(|l| l.starts_with("    ") && !l.starts_with("     "))
        .map(str::trim)
        .filter(|l| l.starts_with(|c: char| c.is_ascii_uppercase()))
        .map(|l| l.split([',', ' ', '{']).next().expect("a name").to_string())
        .collect()
}

/// Each `TrajectoryError` variant has a status of its name, numbered, named
/// by `dqrrt_status_name`, in the header, and named in the C API's match
/// (`ffi/src/trajectory.rs`): the enum is `#[non_exhaustive]`, so this
/// test, not the compiler, catches a variant the C API does not know.
#[test]
fn every_trajectory_error_has_a_status_of_its_name() {
    let variants = trajectory_error_variants();
    assert_eq!(variants.len(), 14, "{variants:?}");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let header = std::fs::read_to_string(dir.join("../include/dqrrt.h")).expect("header");
    let mapping = std::fs::read_to_string(dir.join("src/trajectory.rs")).expect("source");
    let mut numbers = std::collections::HashSet::new();
    for v in &variants {
        let name = screaming(v);
        let line = header
            .lines()
            .map(str::trim)
            .find(|l| l.starts_with(&format!("DQRRT_STATUS_{name} = ")))
            .unwrap_or_else(|| panic!("no DQRRT_STATUS_{name} in the header"));
        let value: i32 = line
            .split(" = ")
            .nth(1)
            .and_then(|x| x.trim_end_matches(',').parse().ok())
            .expect("a number");
        assert!(numbers.insert(value), "{name}: {value} used twice");
        assert_eq!(status_name(value), name);
        assert!(
            mapping.contains(&format!("E::{v} =>")) || mapping.contains(&format!("E::{v} {{")),
            "ffi/src/trajectory.rs does not map {v}"
        );
    }
    // the new statuses follow the planner's, in the enum's order
    let new: Vec<String> = (13..=25).map(status_name).collect();
    let want: Vec<String> = variants
        .iter()
        .map(|v| screaming(v))
        .filter(|n| n != "BUFFER_TOO_SMALL")
        .collect();
    assert_eq!(new, want);
    assert_eq!(status_name(26), "UNKNOWN");
}

/// A small path: 8 m along y, then a quarter turn about z.
fn path<R: Real>() -> Vec<Pose<R>> {
    let r = |x: f64| R::from_f64(x);
    let turn = Quat::new(r(0.5f64.sqrt()), R::ZERO, R::ZERO, r(0.5f64.sqrt()));
    vec![
        Pose {
            translation: Vec3::new(R::ZERO, R::ZERO, R::ZERO),
            rotation: Quat::IDENTITY,
        },
        Pose {
            translation: Vec3::new(R::ZERO, r(8.0), R::ZERO),
            rotation: Quat::IDENTITY,
        },
        Pose {
            translation: Vec3::new(R::ZERO, r(8.0), R::ZERO),
            rotation: turn,
        },
    ]
}

/// The test inputs as C values, with sentinel-filled edges.
struct Fix<A: TApi> {
    path: Vec<A::Pose>,
    limits: A::Limits,
    orbit: A::Orbit,
    edges: Vec<A::Edge>,
}

impl<A: TApi> Fix<A> {
    fn new() -> Self {
        let orbit = dqrrt::Orbit::circular_at_altitude(A::R::from_f64(400e3)).expect("orbit");
        Self {
            path: path::<A::R>().iter().map(A::pose).collect(),
            limits: A::limits(&RateLimits::scenario_defaults()),
            orbit: A::orbit(&orbit),
            edges: filled(2),
        }
    }

    fn untouched(&self) -> bool {
        bytes(&self.edges) == bytes(&filled::<A::Edge>(2))
    }

    /// The timing of the path, as `time` writes it.
    fn timing(&self) -> Vec<u8> {
        let mut edges = filled::<A::Edge>(2);
        let mut d = A::R::ZERO;
        let st = unsafe {
            A::time(
                self.path.as_ptr(),
                3,
                0,
                &self.limits,
                edges.as_mut_ptr(),
                2,
                &mut d,
                null_mut(),
            )
        };
        assert_eq!(st, S::Ok);
        bytes(&edges)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Bad {
    Null,
    Misaligned,
}

/// `good`, or (when `at == which`) NULL or one byte past it.
fn pick<T>(which: usize, at: usize, bad: Bad, good: *mut T) -> *mut T {
    if which != at {
        good
    } else if bad == Bad::Null {
        null_mut()
    } else {
        good.cast::<u8>().wrapping_add(1).cast()
    }
}

fn want(bad: Bad) -> dqrrt_status {
    match bad {
        Bad::Null => S::NullPointer,
        Bad::Misaligned => S::BadAlignment,
    }
}

/// Each pointer of each call NULL or misaligned, one at a time: its status
/// (an optional one: NULL accepted), and nothing written. Then two bad
/// pointers: the first one's status.
fn pointers_are_checked_in_order_and_nothing_is_written<A: TApi>() {
    for bad in [Bad::Null, Bad::Misaligned] {
        // time: path, limits, edges, duration_out, index_out
        for k in 0..5 {
            let mut f = Fix::<A>::new();
            let mut d = filled_one::<A::R>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::time(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    pick(k, 3, bad, &mut d),
                    pick(k, 4, bad, &mut i),
                )
            };
            if k == 4 && bad == Bad::Null {
                assert_eq!(st, S::Ok, "index_out may be NULL");
                continue;
            }
            assert_eq!(st, want(bad), "time, pointer {k} {bad:?}");
            assert!(f.untouched(), "time, pointer {k}");
            assert_eq!(bytes_of(&d), bytes_of(&filled_one::<A::R>()));
            assert_eq!(i, usize::MAX);
        }
        // sample_len: path, limits, edges, len_out, index_out
        for k in 0..5 {
            let mut f = Fix::<A>::new();
            let mut n = usize::MAX;
            let mut i = usize::MAX;
            let st = unsafe {
                A::sample_len(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    A::R::ONE,
                    pick(k, 3, bad, &mut n),
                    pick(k, 4, bad, &mut i),
                )
            };
            if k == 4 && bad == Bad::Null {
                assert_eq!(st, S::Ok);
                continue;
            }
            assert_eq!(st, want(bad), "sample_len, pointer {k} {bad:?}");
            assert!(f.untouched() && n == usize::MAX && i == usize::MAX);
        }
        // sample: path, limits, edges, orbit (optional), buf, len_out, index_out
        for k in 0..7 {
            let mut f = Fix::<A>::new();
            let mut buf = filled::<A::Sample>(200);
            let mut n = usize::MAX;
            let mut i = usize::MAX;
            let st = unsafe {
                A::sample(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    A::R::ONE,
                    pick(k, 3, bad, &mut f.orbit),
                    pick(k, 4, bad, buf.as_mut_ptr()),
                    buf.len(),
                    pick(k, 5, bad, &mut n),
                    pick(k, 6, bad, &mut i),
                )
            };
            if (k == 3 || k == 6) && bad == Bad::Null {
                assert_eq!(st, S::Ok, "sample: pointer {k} may be NULL");
                continue;
            }
            assert_eq!(st, want(bad), "sample, pointer {k} {bad:?}");
            assert!(f.untouched() && n == usize::MAX && i == usize::MAX);
            assert_eq!(bytes(&buf), bytes(&filled::<A::Sample>(200)));
        }
        // state_at: path, limits, edges, orbit (optional), out, index_out
        for k in 0..6 {
            let mut f = Fix::<A>::new();
            let mut out = filled_one::<A::Sample>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::state_at(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    A::R::ONE,
                    pick(k, 3, bad, &mut f.orbit),
                    pick(k, 4, bad, &mut out),
                    pick(k, 5, bad, &mut i),
                )
            };
            if (k == 3 || k == 5) && bad == Bad::Null {
                assert_eq!(st, S::Ok, "state_at: pointer {k} may be NULL");
                continue;
            }
            assert_eq!(st, want(bad), "state_at, pointer {k} {bad:?}");
            assert!(f.untouched() && i == usize::MAX);
            assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::Sample>()));
        }
        // effort: path, limits, edges, orbit, per_edge, total_out, index_out
        for k in 0..7 {
            let mut f = Fix::<A>::new();
            let mut per = filled::<A::EdgeEffort>(2);
            let mut total = filled_one::<A::Effort>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::effort(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    pick(k, 3, bad, &mut f.orbit),
                    pick(k, 4, bad, per.as_mut_ptr()),
                    2,
                    pick(k, 5, bad, &mut total),
                    pick(k, 6, bad, &mut i),
                )
            };
            if k == 6 && bad == Bad::Null {
                assert_eq!(st, S::Ok);
                continue;
            }
            assert_eq!(st, want(bad), "effort, pointer {k} {bad:?}");
            assert!(f.untouched() && i == usize::MAX);
            assert_eq!(bytes(&per), bytes(&filled::<A::EdgeEffort>(2)));
            assert_eq!(bytes_of(&total), bytes_of(&filled_one::<A::Effort>()));
        }
        // cw_reference: path, limits, edges, orbit, impulses, delta_v_out, index_out
        for k in 0..7 {
            let mut f = Fix::<A>::new();
            let mut imp = filled::<A::Impulse>(2);
            let mut dv = filled_one::<A::R>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::cw_reference(
                    pick(k, 0, bad, f.path.as_mut_ptr()),
                    3,
                    0,
                    pick(k, 1, bad, &mut f.limits),
                    pick(k, 2, bad, f.edges.as_mut_ptr()),
                    2,
                    pick(k, 3, bad, &mut f.orbit),
                    pick(k, 4, bad, imp.as_mut_ptr()),
                    2,
                    pick(k, 5, bad, &mut dv),
                    pick(k, 6, bad, &mut i),
                )
            };
            if k == 6 && bad == Bad::Null {
                assert_eq!(st, S::Ok);
                continue;
            }
            assert_eq!(st, want(bad), "cw_reference, pointer {k} {bad:?}");
            assert!(f.untouched() && i == usize::MAX);
            assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
            assert_eq!(bytes_of(&dv), bytes_of(&filled_one::<A::R>()));
        }
        // the value calls
        let mut f = Fix::<A>::new();
        for k in 0..1 {
            let mut l = filled_one::<A::Limits>();
            let st = unsafe { A::limits_default(pick(k, 0, bad, &mut l)) };
            assert_eq!(st, want(bad), "limits_default {bad:?}");
            assert_eq!(bytes_of(&l), bytes_of(&filled_one::<A::Limits>()));
            let st = unsafe { A::limits_validate(pick(k, 0, bad, &mut f.limits)) };
            assert_eq!(st, want(bad), "limits_validate {bad:?}");
            let mut o = filled_one::<A::Orbit>();
            let st = unsafe { A::orbit_init(A::R::from_f64(1e-3), pick(k, 0, bad, &mut o)) };
            assert_eq!(st, want(bad), "orbit_init {bad:?}");
            let st = unsafe { A::orbit_at_altitude(A::R::from_f64(4e5), pick(k, 0, bad, &mut o)) };
            assert_eq!(st, want(bad), "orbit_at_altitude {bad:?}");
            assert_eq!(bytes_of(&o), bytes_of(&filled_one::<A::Orbit>()));
        }
        let r = |x: f64| A::R::from_f64(x);
        for k in 0..3 {
            let mut s = A::state(Vec3::new(r(1.0), r(2.0), r(3.0)), Vec3::ZERO);
            let mut out = filled_one::<A::State>();
            let st = unsafe {
                A::cw_propagate(
                    pick(k, 0, bad, &mut f.orbit),
                    pick(k, 1, bad, &mut s),
                    r(10.0),
                    pick(k, 2, bad, &mut out),
                )
            };
            assert_eq!(st, want(bad), "cw_propagate, pointer {k} {bad:?}");
            assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::State>()));
        }
        for k in 0..4 {
            let mut a = A::state(Vec3::new(r(1.0), r(2.0), r(3.0)), Vec3::ZERO);
            let mut b = A::state(Vec3::new(r(-1.0), r(5.0), r(0.0)), Vec3::ZERO);
            let mut out = filled_one::<A::Impulse>();
            let st = unsafe {
                A::cw_transfer(
                    pick(k, 0, bad, &mut f.orbit),
                    pick(k, 1, bad, &mut a),
                    pick(k, 2, bad, &mut b),
                    r(600.0),
                    pick(k, 3, bad, &mut out),
                )
            };
            assert_eq!(st, want(bad), "cw_transfer, pointer {k} {bad:?}");
            assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::Impulse>()));
        }
    }
    // two bad pointers: the first in parameter order decides
    let mut f = Fix::<A>::new();
    let mut d = A::R::ZERO;
    let mis: *mut A::Edge = f.edges.as_mut_ptr().cast::<u8>().wrapping_add(1).cast();
    let st = unsafe { A::time(f.path.as_ptr(), 3, 0, null(), mis, 2, &mut d, null_mut()) };
    assert_eq!(st, S::NullPointer, "limits before edges");
    let st = unsafe {
        A::time(
            f.path.as_ptr(),
            3,
            7,
            &f.limits,
            mis,
            2,
            null_mut(),
            null_mut(),
        )
    };
    assert_eq!(st, S::BadAlignment, "pointers before the steering");
    // NULL buffers with a zero length are no pointer error
    let mut i = usize::MAX;
    let st = unsafe { A::time(null(), 0, 0, &f.limits, null_mut(), 0, &mut d, &mut i) };
    assert_eq!(st, S::PathTooShort);
    let st = unsafe {
        A::time(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            null_mut(),
            0,
            &mut d,
            &mut i,
        )
    };
    assert_eq!(st, S::BufferTooSmall);
    assert_eq!(i, usize::MAX, "no index for a short buffer");
}

fn a_bad_steering_or_path_length_is_an_invalid_argument<A: TApi>() {
    let mut f = Fix::<A>::new();
    let mut d = filled_one::<A::R>();
    for s in [2, 3, u32::MAX] {
        let st = unsafe {
            A::time(
                f.path.as_ptr(),
                3,
                s,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &mut d,
                null_mut(),
            )
        };
        assert_eq!(st, S::InvalidArgument, "steering {s}");
        assert!(f.untouched());
    }
    // a length no buffer can have (the pointer is never read)
    let st = unsafe {
        A::time(
            f.path.as_ptr(),
            usize::MAX / 2,
            0,
            &f.limits,
            f.edges.as_mut_ptr(),
            2,
            &mut d,
            null_mut(),
        )
    };
    assert_eq!(st, S::InvalidArgument, "path_len");
    assert!(f.untouched());
    assert_eq!(bytes_of(&d), bytes_of(&filled_one::<A::R>()));
    // both steering values time
    for s in [Steering::Screw, Steering::Decoupled] {
        let st = unsafe {
            A::time(
                f.path.as_ptr(),
                3,
                steering_c(s),
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &mut d,
                null_mut(),
            )
        };
        assert_eq!(st, S::Ok, "{s:?}");
    }
}

fn every_bad_limit_has_its_status<A: TApi>() {
    let good = RateLimits::<A::R>::scenario_defaults();
    let statuses = [
        S::SpeedLimitInvalid,
        S::RateLimitInvalid,
        S::AccelerationLimitInvalid,
        S::AngularAccelerationLimitInvalid,
    ];
    for bad in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let bad = A::R::from_f64(bad);
        for (k, want) in statuses.into_iter().enumerate() {
            let mut lim = good;
            match k {
                0 => lim.v_max = bad,
                1 => lim.w_max = bad,
                2 => lim.a_max = bad,
                _ => lim.alpha_max = bad,
            }
            // a later limit bad too: the first one is named
            if k < 3 {
                lim.alpha_max = -A::R::ONE;
            }
            let mut f = Fix::<A>::new();
            f.limits = A::limits(&lim);
            assert_eq!(unsafe { A::limits_validate(&f.limits) }, want, "{bad:?}");
            let mut d = filled_one::<A::R>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::time(
                    f.path.as_ptr(),
                    3,
                    0,
                    &f.limits,
                    f.edges.as_mut_ptr(),
                    2,
                    &mut d,
                    &mut i,
                )
            };
            assert_eq!(st, want, "time, limit {k} = {bad:?}");
            assert!(f.untouched() && i == usize::MAX);
            assert_eq!(bytes_of(&d), bytes_of(&filled_one::<A::R>()));
            // the same status from every path call, edges untouched
            let mut buf = filled::<A::Sample>(4);
            let mut n = usize::MAX;
            let st = unsafe {
                A::sample(
                    f.path.as_ptr(),
                    3,
                    0,
                    &f.limits,
                    f.edges.as_mut_ptr(),
                    2,
                    A::R::ONE,
                    null(),
                    buf.as_mut_ptr(),
                    4,
                    &mut n,
                    null_mut(),
                )
            };
            assert_eq!((st, n), (want, usize::MAX), "sample");
            let mut per = filled::<A::EdgeEffort>(2);
            let mut total = filled_one::<A::Effort>();
            let st = unsafe {
                A::effort(
                    f.path.as_ptr(),
                    3,
                    0,
                    &f.limits,
                    f.edges.as_mut_ptr(),
                    2,
                    &f.orbit,
                    per.as_mut_ptr(),
                    2,
                    &mut total,
                    null_mut(),
                )
            };
            assert_eq!(st, want, "effort");
            assert!(f.untouched());
            assert_eq!(bytes(&per), bytes(&filled::<A::EdgeEffort>(2)));
        }
    }
}

fn short_paths_and_bad_poses_are_refused_with_their_index<A: TApi>() {
    let f = Fix::<A>::new();
    let mut edges = filled::<A::Edge>(4);
    let mut d = filled_one::<A::R>();
    let mut i = usize::MAX;
    for len in [0, 1] {
        let p = if len == 0 { null() } else { f.path.as_ptr() };
        let st = unsafe { A::time(p, len, 0, &f.limits, edges.as_mut_ptr(), 4, &mut d, &mut i) };
        assert_eq!(st, S::PathTooShort, "{len} poses");
        assert_eq!(i, usize::MAX, "no index");
    }
    let r = |x: f64| A::R::from_f64(x);
    let nan = r(f64::NAN);
    let bad_poses: [(&str, Pose<A::R>); 5] = [
        (
            "NaN position",
            Pose {
                translation: Vec3::new(nan, r(1.0), r(0.0)),
                rotation: Quat::IDENTITY,
            },
        ),
        (
            "infinite position",
            Pose {
                translation: Vec3::new(r(0.0), r(f64::INFINITY), r(0.0)),
                rotation: Quat::IDENTITY,
            },
        ),
        (
            "NaN quaternion",
            Pose {
                translation: Vec3::ZERO,
                rotation: Quat::new(nan, r(0.0), r(0.0), r(0.0)),
            },
        ),
        (
            "non-unit quaternion",
            Pose {
                translation: Vec3::ZERO,
                rotation: Quat::new(r(2.0), r(0.0), r(0.0), r(0.0)),
            },
        ),
        (
            "zero quaternion",
            Pose {
                translation: Vec3::ZERO,
                rotation: Quat::new(r(0.0), r(0.0), r(0.0), r(0.0)),
            },
        ),
    ];
    for (what, bad) in bad_poses {
        for at in 0..3 {
            let mut p = path::<A::R>();
            p[at] = bad;
            // a later pose bad too: the first one is named
            if at < 2 {
                p[2] = bad;
            }
            let c: Vec<A::Pose> = p.iter().map(A::pose).collect();
            let mut edges = filled::<A::Edge>(2);
            let mut d = filled_one::<A::R>();
            let mut i = usize::MAX;
            let st = unsafe {
                A::time(
                    c.as_ptr(),
                    3,
                    1,
                    &f.limits,
                    edges.as_mut_ptr(),
                    2,
                    &mut d,
                    &mut i,
                )
            };
            assert_eq!((st, i), (S::PoseInvalid, at), "{what} at {at}");
            assert_eq!(bytes(&edges), bytes(&filled::<A::Edge>(2)));
            assert_eq!(bytes_of(&d), bytes_of(&filled_one::<A::R>()));
            // the same from a call that costs, and a NULL index_out is fine
            let mut imp = filled::<A::Impulse>(2);
            let mut dv = filled_one::<A::R>();
            let st = unsafe {
                A::cw_reference(
                    c.as_ptr(),
                    3,
                    1,
                    &f.limits,
                    edges.as_mut_ptr(),
                    2,
                    &f.orbit,
                    imp.as_mut_ptr(),
                    2,
                    &mut dv,
                    null_mut(),
                )
            };
            assert_eq!(st, S::PoseInvalid, "{what} at {at}");
            assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
            assert_eq!(bytes(&edges), bytes(&filled::<A::Edge>(2)));
        }
    }
}

fn too_small_buffers_are_refused<A: TApi>() {
    let mut f = Fix::<A>::new();
    let timing = f.timing();
    let mut d = filled_one::<A::R>();
    let mut i = usize::MAX;
    // edges: 0 (NULL) and 1 of 2
    for len in [0, 1] {
        let e = if len == 0 {
            null_mut()
        } else {
            f.edges.as_mut_ptr()
        };
        let st = unsafe { A::time(f.path.as_ptr(), 3, 0, &f.limits, e, len, &mut d, &mut i) };
        assert_eq!((st, i), (S::BufferTooSmall, usize::MAX), "{len} edges");
        assert!(f.untouched());
        assert_eq!(bytes_of(&d), bytes_of(&filled_one::<A::R>()));
    }
    // samples: the count, then 0 (NULL), 1 and count - 1
    let mut count = 0usize;
    let st = unsafe {
        A::sample_len(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            f.edges.as_mut_ptr(),
            2,
            A::R::ONE,
            &mut count,
            null_mut(),
        )
    };
    assert_eq!(st, S::Ok);
    assert!(count > 100, "{count}");
    for len in [0, 1, count - 1] {
        let mut f = Fix::<A>::new();
        let mut buf = filled::<A::Sample>(count);
        let p = if len == 0 {
            null_mut()
        } else {
            buf.as_mut_ptr()
        };
        let mut n = usize::MAX;
        let mut i = usize::MAX;
        let st = unsafe {
            A::sample(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                A::R::ONE,
                &f.orbit,
                p,
                len,
                &mut n,
                &mut i,
            )
        };
        assert_eq!((st, n, i), (S::BufferTooSmall, count, usize::MAX), "{len}");
        assert_eq!(bytes(&buf), bytes(&filled::<A::Sample>(count)), "{len}");
        assert_eq!(
            bytes(&f.edges),
            timing,
            "the working memory holds the timing"
        );
    }
    // with room for the edges' samples but not the path's: edges short first
    let mut buf = filled::<A::Sample>(count);
    let mut n = usize::MAX;
    let st = unsafe {
        A::sample(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            f.edges.as_mut_ptr(),
            1,
            A::R::ONE,
            null(),
            buf.as_mut_ptr(),
            count,
            &mut n,
            null_mut(),
        )
    };
    assert_eq!((st, n), (S::BufferTooSmall, usize::MAX), "edges: no count");
    // efforts and impulses: 0 (NULL) and 1 of 2
    for len in [0, 1] {
        let mut f = Fix::<A>::new();
        let mut per = filled::<A::EdgeEffort>(2);
        let mut total = filled_one::<A::Effort>();
        let p = if len == 0 {
            null_mut()
        } else {
            per.as_mut_ptr()
        };
        let st = unsafe {
            A::effort(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &f.orbit,
                p,
                len,
                &mut total,
                null_mut(),
            )
        };
        assert_eq!(st, S::BufferTooSmall, "{len} efforts");
        assert_eq!(bytes(&per), bytes(&filled::<A::EdgeEffort>(2)));
        assert_eq!(bytes_of(&total), bytes_of(&filled_one::<A::Effort>()));
        let mut imp = filled::<A::Impulse>(2);
        let mut dv = filled_one::<A::R>();
        let p = if len == 0 {
            null_mut()
        } else {
            imp.as_mut_ptr()
        };
        let st = unsafe {
            A::cw_reference(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &f.orbit,
                p,
                len,
                &mut dv,
                null_mut(),
            )
        };
        assert_eq!(st, S::BufferTooSmall, "{len} impulses");
        assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
        assert_eq!(bytes_of(&dv), bytes_of(&filled_one::<A::R>()));
    }
}

fn bad_time_steps_are_refused<A: TApi>() {
    let r = |x: f64| A::R::from_f64(x);
    let tiny = if A::NAME == "f32" { 1e-6 } else { 1e-9 };
    for (dt, want) in [
        (0.0, S::TimeStepInvalid),
        (-0.0, S::TimeStepInvalid),
        (-1.0, S::TimeStepInvalid),
        (f64::NAN, S::TimeStepInvalid),
        (f64::INFINITY, S::TimeStepInvalid),
        (tiny, S::TooManySamples),
    ] {
        let mut f = Fix::<A>::new();
        let mut n = usize::MAX;
        let st = unsafe {
            A::sample_len(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                r(dt),
                &mut n,
                null_mut(),
            )
        };
        assert_eq!((st, n), (want, usize::MAX), "sample_len, dt {dt}");
        let mut buf = filled::<A::Sample>(8);
        let st = unsafe {
            A::sample(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                r(dt),
                null(),
                buf.as_mut_ptr(),
                8,
                &mut n,
                null_mut(),
            )
        };
        assert_eq!((st, n), (want, usize::MAX), "sample, dt {dt}");
        assert_eq!(bytes(&buf), bytes(&filled::<A::Sample>(8)));
    }
}

fn bad_orbits_and_altitudes_are_refused<A: TApi>() {
    let f32 = A::NAME == "f32";
    // square subnormal, square infinite
    let (small, large) = if f32 { (1e-25, 1e20) } else { (1e-170, 1e160) };
    let bad_n = [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, small, large];
    for n in bad_n {
        let mut o = filled_one::<A::Orbit>();
        let st = unsafe { A::orbit_init(A::R::from_f64(n), &mut o) };
        assert_eq!(st, S::MeanMotionInvalid, "n = {n}");
        assert_eq!(bytes_of(&o), bytes_of(&filled_one::<A::Orbit>()));
    }
    let too_high = if f32 { 1e38 } else { 1e300 };
    for h in [
        -1.0,
        -0.5,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        too_high,
    ] {
        let mut o = filled_one::<A::Orbit>();
        let st = unsafe { A::orbit_at_altitude(A::R::from_f64(h), &mut o) };
        assert_eq!(st, S::AltitudeInvalid, "altitude {h}");
        assert_eq!(bytes_of(&o), bytes_of(&filled_one::<A::Orbit>()));
    }
    let mut zero = filled_one::<A::Orbit>();
    assert_eq!(
        unsafe { A::orbit_at_altitude(A::R::ZERO, &mut zero) },
        S::Ok
    );
    // a hand-filled bad orbit, and one too fast for the path's scale: every
    // call that takes an orbit refuses it
    let fast = if f32 { 1e15 } else { 1e100 };
    for n in bad_n.into_iter().chain([fast]) {
        let mut f = Fix::<A>::new();
        let timing = f.timing();
        let o = A::orbit(&dqrrt::Orbit {
            mean_motion: A::R::from_f64(n),
        });
        let mut buf = filled::<A::Sample>(300);
        let mut len = usize::MAX;
        let st = unsafe {
            A::sample(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                A::R::ONE,
                &o,
                buf.as_mut_ptr(),
                300,
                &mut len,
                null_mut(),
            )
        };
        assert_eq!(
            (st, len),
            (S::MeanMotionInvalid, usize::MAX),
            "sample, n {n}"
        );
        assert_eq!(bytes(&buf), bytes(&filled::<A::Sample>(300)));
        assert_eq!(
            bytes(&f.edges),
            timing,
            "the working memory holds the timing"
        );
        let mut out = filled_one::<A::Sample>();
        let st = unsafe {
            A::state_at(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                A::R::ONE,
                &o,
                &mut out,
                null_mut(),
            )
        };
        assert_eq!(st, S::MeanMotionInvalid, "state_at, n {n}");
        assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::Sample>()));
        let mut per = filled::<A::EdgeEffort>(2);
        let mut total = filled_one::<A::Effort>();
        let st = unsafe {
            A::effort(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &o,
                per.as_mut_ptr(),
                2,
                &mut total,
                null_mut(),
            )
        };
        assert_eq!(st, S::MeanMotionInvalid, "effort, n {n}");
        assert_eq!(bytes(&per), bytes(&filled::<A::EdgeEffort>(2)));
        assert_eq!(bytes_of(&total), bytes_of(&filled_one::<A::Effort>()));
        let mut imp = filled::<A::Impulse>(2);
        let mut dv = filled_one::<A::R>();
        let st = unsafe {
            A::cw_reference(
                f.path.as_ptr(),
                3,
                0,
                &f.limits,
                f.edges.as_mut_ptr(),
                2,
                &o,
                imp.as_mut_ptr(),
                2,
                &mut dv,
                null_mut(),
            )
        };
        assert_eq!(st, S::MeanMotionInvalid, "cw_reference, n {n}");
        assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
        if n == fast {
            continue; // a valid orbit for the stand-alone calls
        }
        let s = A::state(Vec3::ZERO, Vec3::ZERO);
        let mut out = filled_one::<A::State>();
        let st = unsafe { A::cw_propagate(&o, &s, A::R::ONE, &mut out) };
        assert_eq!(st, S::MeanMotionInvalid, "cw_propagate, n {n}");
        assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::State>()));
        let mut imp = filled_one::<A::Impulse>();
        let st = unsafe { A::cw_transfer(&o, &s, &s, A::R::ONE, &mut imp) };
        assert_eq!(st, S::MeanMotionInvalid, "cw_transfer, n {n}");
        assert_eq!(bytes_of(&imp), bytes_of(&filled_one::<A::Impulse>()));
    }
}

fn singular_transfers_and_bad_states_are_refused<A: TApi>() {
    let r = |x: f64| A::R::from_f64(x);
    let f = Fix::<A>::new();
    let n = 1.1e-3;
    let o = A::orbit(&dqrrt::Orbit::new(r(n)).expect("orbit"));
    let a = A::state(Vec3::new(r(10.0), r(-20.0), r(5.0)), Vec3::ZERO);
    let b = A::state(Vec3::new(r(-30.0), r(40.0), r(2.0)), Vec3::ZERO);
    let pi = std::f64::consts::PI;
    for t in [
        pi / n,
        2.0 * pi / n,
        4.0 * pi / n,
        0.0,
        -1.0,
        f64::NAN,
        f64::INFINITY,
    ] {
        let mut out = filled_one::<A::Impulse>();
        let st = unsafe { A::cw_transfer(&o, &a, &b, r(t), &mut out) };
        assert_eq!(st, S::TransferSingular, "T = {t}");
        assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::Impulse>()));
    }
    let mut out = filled_one::<A::Impulse>();
    assert_eq!(
        unsafe { A::cw_transfer(&o, &a, &b, r(600.0), &mut out) },
        S::Ok
    );
    // non-finite states, and a propagation that overflows
    let big = if A::NAME == "f32" { 1e38 } else { 1e307 };
    for s in [
        A::state(Vec3::new(r(f64::NAN), r(0.0), r(0.0)), Vec3::ZERO),
        A::state(Vec3::ZERO, Vec3::new(r(0.0), r(f64::INFINITY), r(0.0))),
    ] {
        let mut imp = filled_one::<A::Impulse>();
        assert_eq!(
            unsafe { A::cw_transfer(&o, &s, &b, r(600.0), &mut imp) },
            S::StateInvalid
        );
        assert_eq!(
            unsafe { A::cw_transfer(&o, &a, &s, r(600.0), &mut imp) },
            S::StateInvalid
        );
        assert_eq!(bytes_of(&imp), bytes_of(&filled_one::<A::Impulse>()));
        let mut out = filled_one::<A::State>();
        assert_eq!(
            unsafe { A::cw_propagate(&o, &s, r(600.0), &mut out) },
            S::StateInvalid
        );
        assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::State>()));
    }
    let huge = A::state(Vec3::new(r(big), r(big), r(0.0)), Vec3::ZERO);
    let mut out = filled_one::<A::State>();
    for t in [f64::NAN, 1e6] {
        assert_eq!(
            unsafe { A::cw_propagate(&o, &huge, r(t), &mut out) },
            S::StateInvalid,
            "t = {t}"
        );
    }
    assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::State>()));
    // a path whose second edge takes exactly one orbit: that transfer is
    // singular, the first is not; edge 1 is named, nothing is written
    let mut e = filled::<A::Edge>(2);
    let mut d = A::R::ZERO;
    let st = unsafe {
        A::time(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            e.as_mut_ptr(),
            2,
            &mut d,
            null_mut(),
        )
    };
    assert_eq!(st, S::Ok);
    let t1 = A::edge_duration(&e[1]);
    let one_orbit = A::orbit(&dqrrt::Orbit {
        mean_motion: A::R::TAU / t1,
    });
    let mut edges = filled::<A::Edge>(2);
    let mut imp = filled::<A::Impulse>(2);
    let mut dv = filled_one::<A::R>();
    let mut i = usize::MAX;
    let st = unsafe {
        A::cw_reference(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            edges.as_mut_ptr(),
            2,
            &one_orbit,
            imp.as_mut_ptr(),
            2,
            &mut dv,
            &mut i,
        )
    };
    assert_eq!((st, i), (S::TransferSingular, 1));
    assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
    assert_eq!(bytes_of(&dv), bytes_of(&filled_one::<A::R>()));
    assert_eq!(
        bytes(&edges),
        bytes(&e),
        "the working memory holds the timing"
    );
    // the first edge's duration as one orbit: edge 0
    let t0 = A::edge_duration(&e[0]);
    let o0 = A::orbit(&dqrrt::Orbit {
        mean_motion: A::R::TAU / t0,
    });
    let st = unsafe {
        A::cw_reference(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            edges.as_mut_ptr(),
            2,
            &o0,
            imp.as_mut_ptr(),
            2,
            &mut dv,
            &mut i,
        )
    };
    assert_eq!((st, i), (S::TransferSingular, 0));
    assert_eq!(bytes(&imp), bytes(&filled::<A::Impulse>(2)));
}

/// The path calls build the trajectory in the caller's edge buffer: a
/// timing error leaves it as it was, a later error finds it holding the
/// timing `time` writes, and a successful call leaves the same.
fn the_edge_buffer_is_written_once_the_timing_succeeds<A: TApi>() {
    let mut f = Fix::<A>::new();
    let timing = f.timing();
    let mut n = usize::MAX;
    // a timing error: a short path
    let st = unsafe {
        A::sample_len(
            f.path.as_ptr(),
            1,
            0,
            &f.limits,
            f.edges.as_mut_ptr(),
            2,
            A::R::ONE,
            &mut n,
            null_mut(),
        )
    };
    assert_eq!(st, S::PathTooShort);
    assert!(f.untouched());
    // a later error: the step
    let st = unsafe {
        A::sample_len(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            f.edges.as_mut_ptr(),
            2,
            A::R::ZERO,
            &mut n,
            null_mut(),
        )
    };
    assert_eq!(st, S::TimeStepInvalid);
    assert_eq!(bytes(&f.edges), timing);
    // success, from a clean buffer, in every path call
    let mut e = filled::<A::Edge>(3);
    let mut out = filled_one::<A::Sample>();
    let st = unsafe {
        A::state_at(
            f.path.as_ptr(),
            3,
            0,
            &f.limits,
            e.as_mut_ptr(),
            3,
            A::R::ONE,
            null(),
            &mut out,
            null_mut(),
        )
    };
    assert_eq!(st, S::Ok);
    assert_eq!(bytes(&e[..2]), timing);
    assert_eq!(
        bytes(&e[2..]),
        bytes(&filled::<A::Edge>(1)),
        "nothing past the edges"
    );
}
