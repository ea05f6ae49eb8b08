//! The default scenario on an emulated LEON3 (SPARC V8, big-endian; QEMU
//! `leon3_generic`), in f32 and f64 (both in the FPU), with statically
//! allocated node storage.
//!
//! Prints on the APBUART: `dqrrt-target`, then for each precision the
//! kernel's `dqrrt-hash` line and `dqrrt-stack <p> painted=N`. Exits QEMU
//! with status 0, or 134 (error mode) on any error or panic.
//! `bench_start` / `bench_stop` bracket each `planner.run(n)` (after one
//! empty calibration window) for the instruction-counting plugin.

#![no_std]
#![no_main]
#![feature(asm_experimental_arch)] // SPARC inline asm is unstable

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

const UART_DATA: *mut u32 = 0x8000_0100 as *mut u32; // GRLIB APBUART on leon3_generic
const UART_STATUS: *const u32 = 0x8000_0104 as *const u32; // bit 2: TX holding register empty
const UART_CTRL: *mut u32 = 0x8000_0108 as *mut u32; // RE | TE

unsafe extern "C" {
    fn qemu_exit_ok() -> !;
    fn qemu_exit_fail() -> !;
    /// End of .bss (link.ld): the stack may grow down to here.
    static __bss_end: u32;
}

struct Uart;

impl Write for Uart {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        for b in s.bytes() {
            // SAFETY: the APBUART's registers on leon3_generic; polling the
            // status register before each write to the data register.
            unsafe {
                while core::ptr::read_volatile(UART_STATUS) & (1 << 2) == 0 {}
                core::ptr::write_volatile(UART_DATA, u32::from(b));
            }
        }
        Ok(())
    }
}

#[panic_handler]
fn panic(i: &core::panic::PanicInfo) -> ! {
    let _ = writeln!(Uart, "PANIC: {}", i);
    // SAFETY: start.S's exit, which never returns.
    unsafe { qemu_exit_fail() }
}

fn fail(what: &str) -> ! {
    let _ = writeln!(Uart, "dqrrt-error {}", what);
    // SAFETY: as above.
    unsafe { qemu_exit_fail() }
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
        core::arch::asm!("mov %sp, {}", out(reg) sp, options(nomem, nostack, preserves_flags))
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
    let _ = writeln!(Uart, "{}", o);
    match depth {
        Some(d) => {
            let _ = writeln!(Uart, "dqrrt-stack {} painted={}", R::NAME, d);
        }
        None => fail("stack use reached the end of the painted area"),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn rust_main() -> ! {
    // SAFETY: enables the UART's receiver and transmitter (real parts need it).
    unsafe { core::ptr::write_volatile(UART_CTRL, 0b11) };
    let _ = writeln!(Uart, "dqrrt-target leon3 sparc-unknown-none-elf big-endian");
    let (n, d) = dqrrt_kernel::sqrt_agreement_f32(SQRT_CHECKS);
    let _ = writeln!(Uart, "dqrrt-sqrt f32 checked={} differ={}", n, d);
    let (n, d) = dqrrt_kernel::sqrt_agreement_f64(SQRT_CHECKS);
    let _ = writeln!(Uart, "dqrrt-sqrt f64 checked={} differ={}", n, d);
    bench_start();
    bench_stop();
    report(stack_use(plan32));
    report(stack_use(plan64));
    // SAFETY: start.S's exit, which never returns.
    unsafe { qemu_exit_ok() }
}
