//! The default, body and docking scenarios on an emulated big-endian
//! Cortex-R5F (QEMU `-M none -cpu cortex-r5f`, raw binary at 0), in f32 and
//! f64 (both in the VFPv3-D16 FPU), with statically allocated node storage
//! that the three scenarios share.
//!
//! Prints over semihosting: `dqrrt-target` (with the byte order seen in
//! memory), then for each precision the kernel's `dqrrt-hash` line and
//! `dqrrt-stack <p> painted=N`, then the body scenario's `dqrrt-hash-body`
//! and `dqrrt-stack-body` lines, then the docking scenario's
//! `dqrrt-hash-docking` and `dqrrt-stack-docking` lines. Exits QEMU with
//! status 0, or 1 on any error or panic.
//! The kernel's `bench_start` / `bench_stop` bracket each `planner.run(n)`
//! (after one empty calibration window) for the instruction-counting plugin;
//! everything but the console, the exit and the stack pointer is shared with
//! the other firmwares (`dqrrt_kernel::firmware`).

#![no_std]
#![no_main]

use core::fmt::Write;
use dqrrt_kernel::{Scenario, firmware};

core::arch::global_asm!(include_str!("start.S"));

/// Random inputs of the square-root check (the library's sqrt against libm).
const SQRT_CHECKS: u32 = 1_000_000;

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

dqrrt_kernel::stack_use_fn!("mov {}, sp", &raw const __bss_end as usize);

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
    let probe: u32 = 0x0102_0304;
    // SAFETY: reads the first byte of a live local.
    let first = unsafe { core::ptr::read_volatile((&raw const probe).cast::<u8>()) };
    let order = if first == 1 {
        "big-endian"
    } else {
        "little-endian"
    };
    let _ = writeln!(Console, "dqrrt-target r5 armebv7r-none-eabihf {}", order);
    firmware::report_sqrt(&mut Console, SQRT_CHECKS, true);
    firmware::calibration_window();
    // windows 1 and 2: the default scenario; 3 and 4: the body scenario in
    // the same storage; 5 and 6: the docking scenario there
    let ok = firmware::report(&mut Console, Scenario::Default, stack_use(plan32));
    let ok = firmware::report(&mut Console, Scenario::Default, stack_use(plan64)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Body, stack_use(plan32_body)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Body, stack_use(plan64_body)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Docking, stack_use(plan32_docking)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Docking, stack_use(plan64_docking)) && ok;
    exit(ok)
}
