//! The no_std proof: this binary links `dqrrt` with no `std`, no libc and no
//! global allocator (if anything in the dependency graph used `std` or
//! `alloc`, the link would fail), then plans a small problem, times and
//! costs its path (the trajectory module, at 400 km), and reports through
//! its exit status: 0 = solved, with a valid path and trajectory; 3 = not
//! solved; 4 = bad configuration; 5 = path copy failed; 6 = the trajectory
//! failed.
//!
//! Built by `.ci/run` with
//! `cargo rustc --release -- -C link-arg=-nostartfiles -C link-arg=-nostdlib -C link-arg=-static`.
#![no_std]
#![no_main]
#![no_builtins]

use dqrrt::{
    Arena, Bounds, Config, EdgeEffort, EdgeTiming, GoalTolerance, Linear, Orbit, Planner, Pose, Problem, Quat,
    RateLimits, Sample, Sphere, Steering, Trajectory, Vec3,
};

core::arch::global_asm!(".globl _start", "_start:", "xor ebp, ebp", "and rsp, -16", "call rust_main", "ud2");

fn exit(code: i32) -> ! {
    // SAFETY: exit_group(code) never returns and touches no memory.
    unsafe { core::arch::asm!("syscall", in("rax") 231, in("rdi") code, options(noreturn)) }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(101)
}

/// Unwind tables of the precompiled `core` name it; never called (panic = abort).
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}

// Byte-loop memory functions (no libc). `no_builtins` keeps LLVM from
// turning these loops back into calls to themselves.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn memcpy(d: *mut u8, s: *const u8, n: usize) -> *mut u8 {
    let mut i = 0;
    while i < n {
        // SAFETY: the caller (compiler-generated code) passes valid, non-overlapping ranges of n bytes.
        unsafe { *d.add(i) = *s.add(i) };
        i += 1;
    }
    d
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn memmove(d: *mut u8, s: *const u8, n: usize) -> *mut u8 {
    if (d as usize) < (s as usize) {
        let mut i = 0;
        while i < n {
            // SAFETY: valid ranges of n bytes; copying forward is safe when d < s.
            unsafe { *d.add(i) = *s.add(i) };
            i += 1;
        }
    } else {
        let mut i = n;
        while i > 0 {
            i -= 1;
            // SAFETY: valid ranges of n bytes; copying backward is safe when d >= s.
            unsafe { *d.add(i) = *s.add(i) };
        }
    }
    d
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn memset(d: *mut u8, c: i32, n: usize) -> *mut u8 {
    let mut i = 0;
    while i < n {
        // SAFETY: the caller passes a valid range of n bytes.
        unsafe { *d.add(i) = c as u8 };
        i += 1;
    }
    d
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn memcmp(a: *const u8, b: *const u8, n: usize) -> i32 {
    let mut i = 0;
    while i < n {
        // SAFETY: the caller passes valid ranges of n bytes.
        let (x, y) = unsafe { (*a.add(i), *b.add(i)) };
        if x != y {
            return x as i32 - y as i32;
        }
        i += 1;
    }
    0
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn bcmp(a: *const u8, b: *const u8, n: usize) -> i32 {
    // SAFETY: same contract as memcmp.
    unsafe { memcmp(a, b, n) }
}

static mut ARENA: Arena<f32, 512> = Arena::new();

#[unsafe(no_mangle)]
pub extern "C" fn rust_main() -> ! {
    let zones = [Sphere { center: Vec3::new(50.0f32, 50.0, 50.0), radius: 20.0 }];
    let problem = Problem {
        bounds: Bounds::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(100.0, 100.0, 100.0)),
        start: Pose { translation: Vec3::new(10.0, 10.0, 10.0), rotation: Quat::IDENTITY },
        goal: Pose { translation: Vec3::new(90.0, 90.0, 90.0), rotation: Quat::new(0.0, 0.0, 0.0, 1.0) },
        goal_tolerance: GoalTolerance { translation: 2.0, rotation: 0.1 },
        keep_out: &zones,
    };
    let mut config = Config::<f32>::scenario_defaults();
    config.steering = Steering::Screw;
    config.max_step = 20.0;
    config.goal_bias = 0.1;
    // SAFETY: single-threaded program; ARENA is borrowed once, here, for the program's lifetime.
    let nodes = unsafe { (*core::ptr::addr_of_mut!(ARENA)).as_mut_slice() };
    let Ok(mut planner) = Planner::<f32, Linear>::new(problem, config, nodes, Linear) else { exit(4) };
    let progress = planner.run(500);
    if !progress.solved {
        exit(3);
    }
    let mut path = [Pose::IDENTITY; 64];
    let n = match planner.path(&mut path) {
        Ok(n) if n >= 2 && path[0] == planner.problem().start => n,
        _ => exit(5),
    };
    let mut edges = [EdgeTiming::default(); 64];
    let mut rows = [Sample::default(); 64];
    let mut effort = [EdgeEffort::default(); 64];
    let flown = Trajectory::new(&path[..n], Steering::Screw, RateLimits::scenario_defaults(), &mut edges)
        .and_then(|tr| {
            let orbit = Orbit::circular_at_altitude(400e3)?;
            let rows = tr.sample(tr.duration() / 32.0, Some(&orbit), &mut rows)?;
            let e = tr.effort(&orbit, &mut effort)?;
            Ok(rows > 2 && tr.duration() > 0.0 && e.delta_v > 0.0)
        });
    match flown {
        Ok(true) => exit(0),
        _ => exit(6),
    }
}
