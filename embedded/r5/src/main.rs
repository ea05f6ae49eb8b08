//! The default scenario on an emulated big-endian Cortex-R5F (QEMU
//! `-M none -cpu cortex-r5f`, raw binary at 0), in f32 and f64 (both in the
//! VFPv3-D16 FPU), with statically allocated node storage.
//!
//! Prints over semihosting: `dqrrt-target` (with the byte order seen in
//! memory), then for each precision the kernel's `dqrrt-hash` line and
//! `dqrrt-stack <p> painted=N`. Exits QEMU with status 0, or 1 on any error
//! or panic.
//! `bench_start` / `bench_stop` bracket each `planner.run(n)` (after one
//! empty calibration window) for the instruction-counting plugin.

#![no_std]
#![no_main]

use core::fmt::Write;
use dqrrt::Arena;
use dqrrt_kernel::{Outcome, Probe, plan, scenario::planner};

core::arch::global_asm!(include_str!("start.S"));

const N: usize = planner::MAX_NODES;
/// Random inputs of the square-root check (the library's sqrt against libm).
const SQRT_CHECKS: u32 = 1_000_000;

/// Node storage; only `main` touches these, once each (no interrupts).
static mut ARENA_F32: Arena<f32, N> = Arena::new();
static mut ARENA_F64: Arena<f64, N> = Arena::new();

unsafe extern "C" {
    /// End of .bss (link.ld): the stack may grow down to here.
    static __bss_end: u32;
}

const SYS_WRITE0: u32 = 0x04;
const SYS_EXIT: u32 = 0x18;
const ADP_STOPPED_APPLICATION_EXIT: usize = 0x20026;
const ADP_STOPPED_INTERNAL_ERROR: usize = 0x20024;

/// An ARM-state semihosting call.
fn semihost(op: u32, arg: usize) -> u32 {
    let r: u32;
    // SAFETY: QEMU's semihosting trap; `arg` points to what the call
    // documents (or is a plain value), which outlives the call.
    unsafe {
        core::arch::asm!("svc 0x123456", inout("r0") op => r, in("r1") arg, options(nostack))
    };
    r
}

fn exit(ok: bool) -> ! {
    semihost(
        SYS_EXIT,
        if ok {
            ADP_STOPPED_APPLICATION_EXIT
        } else {
            ADP_STOPPED_INTERNAL_ERROR
        },
    );
    loop {
        core::hint::spin_loop();
    }
}

/// Semihosting console output, in NUL-terminated chunks (SYS_WRITE0): run
/// QEMU with `-chardev stdio,id=con -semihosting-config ...,chardev=con` to
/// get it on stdout (stderr otherwise). SYS_OPEN(":tt") + SYS_WRITE, whose
/// arguments are a block in memory, printed nothing on this big-endian guest
/// under QEMU 7.2; SYS_WRITE0 takes its pointer in r1 directly.
struct Console;

impl Write for Console {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let mut buf = [0u8; 128];
        for chunk in s.as_bytes().chunks(buf.len() - 1) {
            let (head, tail) = buf.split_at_mut(chunk.len());
            head.copy_from_slice(chunk);
            if let Some(z) = tail.first_mut() {
                *z = 0;
            }
            semihost(SYS_WRITE0, buf.as_ptr() as usize);
        }
        Ok(())
    }
}

#[panic_handler]
fn panic(i: &core::panic::PanicInfo) -> ! {
    let _ = writeln!(Console, "PANIC: {}", i);
    exit(false)
}

fn fail(what: &str) -> ! {
    let _ = writeln!(Console, "dqrrt-error {}", what);
    exit(false)
}

/// Start of the instruction-count window (the plugin watches its address).
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn bench_start() {
    // SAFETY: a `nop` touches nothing; it keeps the function alive.
    unsafe { core::arch::asm!("nop", options(nomem, nostack)) }
}

/// End of the window (a different body, so never folded with the start).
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

const PAINT: u32 = 0xDEAD_BEEF;
const PAINT_DEPTH: usize = 64 * 1024;

/// Runs `f`; returns the deepest stack use it reached below this function's
/// stack pointer (`None` if it reached the end of the painted area).
#[inline(never)]
fn stack_use<T>(f: impl FnOnce() -> T) -> (T, Option<usize>) {
    let sp: usize;
    // SAFETY: copies the stack pointer into a register.
    unsafe {
        core::arch::asm!("mov {}, sp", out(reg) sp, options(nomem, nostack, preserves_flags))
    };
    let end = &raw const __bss_end as usize;
    let lo = (sp.saturating_sub(PAINT_DEPTH).max(end) + 3) & !3;
    let mut p = lo;
    // no calls here: this writes below our own stack pointer
    while p < sp {
        // SAFETY: unused stack between the end of .bss and our stack pointer.
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
    let r = f();
    let mut p = lo;
    // SAFETY: the same words, read back.
    while p < sp && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    (r, if p > lo { Some(sp - p) } else { None })
}

#[inline(never)]
fn plan32() -> Option<Outcome<f32>> {
    let arena = &raw mut ARENA_F32;
    // SAFETY: the only reference ever made to ARENA_F32.
    let nodes = unsafe { (*arena).as_mut_slice() };
    plan::<f32, _>(nodes, planner::SEED, planner::MAX_ITERATIONS, &mut Markers).ok()
}

#[inline(never)]
fn plan64() -> Option<Outcome<f64>> {
    let arena = &raw mut ARENA_F64;
    // SAFETY: the only reference ever made to ARENA_F64.
    let nodes = unsafe { (*arena).as_mut_slice() };
    plan::<f64, _>(nodes, planner::SEED, planner::MAX_ITERATIONS, &mut Markers).ok()
}

fn report<R: dqrrt_kernel::Precision>(r: (Option<Outcome<R>>, Option<usize>)) {
    let (Some(o), depth) = r else {
        fail("problem rejected")
    };
    let _ = writeln!(Console, "{}", o);
    match depth {
        Some(d) => {
            let _ = writeln!(Console, "dqrrt-stack {} painted={}", R::NAME, d);
        }
        None => fail("stack use reached the end of the painted area"),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn rust_main() -> ! {
    let probe: u32 = 0x0102_0304;
    // SAFETY: reads the first byte of a live local.
    let first = unsafe { core::ptr::read_volatile((&raw const probe).cast::<u8>()) };
    let order = if first == 1 {
        "big-endian"
    } else {
        "little-endian"
    };
    let _ = writeln!(Console, "dqrrt-target r5 armebv7r-none-eabihf {}", order);
    let (n, d) = dqrrt_kernel::sqrt_agreement_f32(SQRT_CHECKS);
    let _ = writeln!(Console, "dqrrt-sqrt f32 checked={} differ={}", n, d);
    let (n, d) = dqrrt_kernel::sqrt_agreement_f64(SQRT_CHECKS);
    let _ = writeln!(Console, "dqrrt-sqrt f64 checked={} differ={}", n, d);
    bench_start();
    bench_stop();
    report(stack_use(plan32));
    report(stack_use(plan64));
    exit(true)
}
