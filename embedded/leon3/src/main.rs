//! The default, body and docking scenarios on an emulated LEON3 (SPARC
//! V8, big-endian; QEMU `leon3_generic`), in f32 and f64 (both in the FPU),
//! with statically allocated node storage that the three scenarios share.
//!
//! Prints on the APBUART: `dqrrt-target`, then for each precision the
//! kernel's `dqrrt-hash` line and `dqrrt-stack <p> painted=N`, then the
//! body scenario's `dqrrt-hash-body` and `dqrrt-stack-body` lines and the
//! docking scenario's `dqrrt-hash-docking` and `dqrrt-stack-docking` lines. Exits
//! QEMU with status 0, or 134 (error mode) on any error or panic.
//! The kernel's `bench_start` / `bench_stop` bracket each `planner.run(n)`
//! (after one empty calibration window) for the instruction-counting plugin;
//! everything but the UART, the exit and the stack pointer is shared with
//! the other firmwares (`dqrrt_kernel::firmware`).

#![no_std]
#![no_main]
#![feature(asm_experimental_arch)] // SPARC inline asm is unstable

use core::fmt::Write;
use dqrrt_kernel::{Scenario, firmware};

core::arch::global_asm!(include_str!("start.S"));

/// Random inputs of the square-root check (the library's sqrt against libm).
const SQRT_CHECKS: u32 = 1_000_000;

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

dqrrt_kernel::stack_use_fn!("mov %sp, {}", &raw const __bss_end as usize);

dqrrt_kernel::plan_fn!(
    plan32,
    plan32_body,
    plan32_docking,
    ARENA_F32,
    GRID_F32,
    f32
);
dqrrt_kernel::plan_fn!(
    plan64,
    plan64_body,
    plan64_docking,
    ARENA_F64,
    GRID_F64,
    f64
);

#[unsafe(no_mangle)]
pub extern "C" fn rust_main() -> ! {
    // SAFETY: enables the UART's receiver and transmitter (real parts need it).
    unsafe { core::ptr::write_volatile(UART_CTRL, 0b11) };
    let _ = writeln!(Uart, "dqrrt-target leon3 sparc-unknown-none-elf big-endian");
    firmware::report_sqrt(&mut Uart, SQRT_CHECKS, true);
    firmware::calibration_window();
    // windows 1 and 2: the default scenario; 3 and 4: the body scenario in
    // the same storage; 5 and 6: the docking scenario there
    let ok = firmware::report(&mut Uart, Scenario::Default, stack_use(plan32));
    let ok = firmware::report(&mut Uart, Scenario::Default, stack_use(plan64)) && ok;
    let ok = firmware::report(&mut Uart, Scenario::Body, stack_use(plan32_body)) && ok;
    let ok = firmware::report(&mut Uart, Scenario::Body, stack_use(plan64_body)) && ok;
    let ok = firmware::report(&mut Uart, Scenario::Docking, stack_use(plan32_docking)) && ok;
    let ok = firmware::report(&mut Uart, Scenario::Docking, stack_use(plan64_docking)) && ok;
    if !ok {
        // SAFETY: start.S's exit, which never returns.
        unsafe { qemu_exit_fail() }
    }
    // SAFETY: as above.
    unsafe { qemu_exit_ok() }
}
