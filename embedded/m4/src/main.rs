//! The default scenario on an emulated Cortex-M4F (QEMU `mps2-an386`) or
//! Cortex-M7 (`mps2-an500`), with statically allocated node storage.
//!
//! Prints over semihosting, then exits QEMU (status 0; 1 on any error or
//! panic):
//! - `dqrrt-target ...`: what ran;
//! - `dqrrt-size ...`: `size_of` the planner and node storage on this target;
//! - `dqrrt-hash f32 ...` (and `f64` with the `f64` feature): the kernel's
//!   line, to compare with the host's;
//! - `dqrrt-stack f32 painted=N`: the deepest stack reached while planning
//!   (stack painting), to compare with the static bound;
//! - with the `defmt` feature, `dqrrt-defmt bytes=N`: the library's types
//!   were formatted through defmt (a logger that counts the encoded bytes).
//!
//! `bench_start` / `bench_stop` bracket `planner.run(n)` (and, first, an
//! empty window for calibration) for the instruction-counting QEMU plugin.

#![no_std]
#![no_main]

use core::mem::size_of;
use cortex_m as _; // its critical-section implementation
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use dqrrt::{Arena, Node, Planner};
use dqrrt_kernel::{Outcome, Probe, plan, scenario::planner};

const N: usize = planner::MAX_NODES;
/// Random inputs of the square-root check (vsqrt against libm).
const SQRT_CHECKS: u32 = 1_000_000;

/// Node storage. Only `main` touches these, once each, before any
/// interrupt is enabled (none is).
static mut ARENA_F32: Arena<f32, N> = Arena::new();
#[cfg(feature = "f64")]
static mut ARENA_F64: Arena<f64, N> = Arena::new();

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("PANIC: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        core::hint::spin_loop();
    }
}

/// Start of the instruction-count window (the plugin watches its address).
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn bench_start() {
    // SAFETY: a `nop` touches nothing. The asm keeps the function (and its
    // address) alive; an empty body would be removed.
    unsafe { core::arch::asm!("nop", options(nomem, nostack)) }
}

/// End of the window. Its body differs from `bench_start`'s so that the two
/// are never folded into one.
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn bench_stop() {
    // SAFETY: as above.
    unsafe { core::arch::asm!("nop", "nop", options(nomem, nostack)) }
}

struct Markers;

impl Probe for Markers {
    fn before_run(&mut self) {
        bench_start();
    }
    fn after_run(&mut self) {
        bench_stop();
    }
}

unsafe extern "C" {
    /// cortex-m-rt: the first free word after `.bss` and `.uninit`.
    static __sheap: u32;
}

const PAINT: u32 = 0xDEAD_BEEF;
/// How far below the current stack pointer to paint (bytes).
const PAINT_DEPTH: usize = 64 * 1024;

/// Runs `f` and returns the deepest stack use it reached below this
/// function's own frame, in bytes (`None` when it reached the end of the
/// painted area, so the figure would be a lower bound only).
#[inline(never)]
fn stack_use<T>(f: impl FnOnce() -> T) -> (T, Option<usize>) {
    let sp: usize;
    // SAFETY: reads the stack pointer into a register; no memory access.
    unsafe {
        core::arch::asm!("mov {}, sp", out(reg) sp, options(nomem, nostack, preserves_flags))
    };
    let heap = &raw const __sheap as usize;
    let lo = sp.saturating_sub(PAINT_DEPTH).max(heap);
    let mut p = lo;
    // No calls in this loop: it writes below our own stack pointer, where a
    // callee's frame would be.
    while p < sp {
        // SAFETY: [lo, sp) is RAM between the end of .bss/.uninit and the
        // current stack pointer: unused stack, nobody else's memory.
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
    let r = f();
    let mut p = lo;
    // SAFETY: the same words as above, read back.
    while p < sp && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    (r, if p > lo { Some(sp - p) } else { None })
}

/// The f32 run. Never inlined: the stack analysis reports its bound next to
/// the painted figure.
#[inline(never)]
fn plan32() -> Option<Outcome<f32>> {
    let arena = &raw mut ARENA_F32;
    // SAFETY: the only reference ever made to ARENA_F32 (main calls this
    // once; no interrupt handler touches it).
    let nodes = unsafe { (*arena).as_mut_slice() };
    plan::<f32, _>(nodes, planner::SEED, planner::MAX_ITERATIONS, &mut Markers).ok()
}

#[cfg(feature = "f64")]
#[inline(never)]
fn plan64() -> Option<Outcome<f64>> {
    let arena = &raw mut ARENA_F64;
    // SAFETY: as in plan32, for ARENA_F64.
    let nodes = unsafe { (*arena).as_mut_slice() };
    plan::<f64, _>(nodes, planner::SEED, planner::MAX_ITERATIONS, &mut Markers).ok()
}

fn fail(what: &str) -> ! {
    hprintln!("dqrrt-error {}", what);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        core::hint::spin_loop();
    }
}

#[entry]
fn main() -> ! {
    hprintln!(
        "dqrrt-target m4 thumbv7em-none-eabihf defmt={} micromath={}",
        cfg!(feature = "defmt"),
        cfg!(feature = "micromath")
    );
    hprintln!(
        "dqrrt-size node_f32={} planner_f32={} arena_f32_1024={} arena_f32_4096={} total_f32_1024={} total_f32_4096={}",
        size_of::<Node<f32>>(),
        size_of::<Planner<'static, f32>>(),
        size_of::<Arena<f32, 1024>>(),
        size_of::<Arena<f32, 4096>>(),
        size_of::<Planner<'static, f32>>() + size_of::<Arena<f32, 1024>>(),
        size_of::<Planner<'static, f32>>() + size_of::<Arena<f32, 4096>>(),
    );
    #[cfg(feature = "defmt")]
    logger::exercise();
    let (n, d) = dqrrt_kernel::sqrt_agreement_f32(SQRT_CHECKS);
    hprintln!("dqrrt-sqrt f32 checked={} differ={}", n, d);
    // calibration: the empty window
    bench_start();
    bench_stop();
    let (o, depth) = stack_use(plan32);
    let Some(o) = o else {
        fail("f32 problem rejected")
    };
    hprintln!("{}", o);
    match depth {
        Some(d) => hprintln!("dqrrt-stack f32 painted={}", d),
        None => fail("f32 stack use reached the end of the painted area"),
    }
    #[cfg(feature = "f64")]
    {
        let (o, depth) = stack_use(plan64);
        let Some(o) = o else {
            fail("f64 problem rejected")
        };
        hprintln!("{}", o);
        match depth {
            Some(d) => hprintln!("dqrrt-stack f64 painted={}", d),
            None => fail("f64 stack use reached the end of the painted area"),
        }
    }
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        core::hint::spin_loop();
    }
}

/// A defmt global logger that only counts the encoded bytes: proof that the
/// library's `defmt::Format` derives link and run, without a host decoder.
#[cfg(feature = "defmt")]
mod logger {
    use core::sync::atomic::{AtomicU32, Ordering};
    use cortex_m_semihosting::hprintln;

    static BYTES: AtomicU32 = AtomicU32::new(0);

    #[defmt::global_logger]
    struct Counter;

    // SAFETY: single core, no interrupts; `write` only adds to an atomic.
    unsafe impl defmt::Logger for Counter {
        fn acquire() {}
        unsafe fn flush() {}
        unsafe fn release() {}
        unsafe fn write(bytes: &[u8]) {
            BYTES.fetch_add(bytes.len() as u32, Ordering::Relaxed);
        }
    }

    /// Formats the scenario's configuration and start pose (library types).
    pub fn exercise() {
        let zones = dqrrt_kernel::keep_out::<f32>();
        let problem = dqrrt_kernel::problem::<f32>(&zones);
        defmt::println!("config {}", dqrrt_kernel::config::<f32>(1));
        defmt::println!("start {} goal {}", problem.start, problem.goal);
        defmt::println!("zone {}", zones[0]);
        hprintln!("dqrrt-defmt bytes={}", BYTES.load(Ordering::Relaxed));
    }
}
