//! The default, body and docking scenarios on an emulated Cortex-M4F
//! (QEMU `mps2-an386`) or Cortex-M7 (`mps2-an500`), with statically
//! allocated node storage that the runs share.
//!
//! Prints over semihosting, then exits QEMU (status 0; 1 on any error or
//! panic):
//! - `dqrrt-target ...`: what ran;
//! - `dqrrt-size ...`: `size_of` the planner and node storage on this target;
//! - `dqrrt-hash f32 ...` (and `f64` with the `f64` feature): the kernel's
//!   line, to compare with the host's;
//! - `dqrrt-stack f32 painted=N`: the deepest stack reached while planning
//!   (stack painting), to compare with the static bound;
//! - then `dqrrt-hash-body f32 ...` and `dqrrt-stack-body f32 painted=N`
//!   (and `f64`): the same for the body scenario, planned after the default
//!   one in the same arena and grid storage, and `dqrrt-hash-docking` and
//!   `dqrrt-stack-docking` for the docking scenario, planned after it there;
//! - with the `defmt` feature, `dqrrt-defmt bytes=N`: the library's types
//!   were formatted through defmt (a logger that counts the encoded bytes).
//!
//! The kernel's `bench_start` / `bench_stop` bracket each `planner.run(n)`
//! (after an empty window for calibration: window 0, then the default
//! run(s), then the body run(s), then the docking run(s)) for the instruction-counting QEMU plugin; everything but the console, the exit and the stack pointer is
//! shared with the other firmwares (`dqrrt_kernel::firmware`).

#![no_std]
#![no_main]

use core::mem::size_of;
use cortex_m as _; // its critical-section implementation
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprint, hprintln};
use dqrrt::{Arena, Node};
use dqrrt_kernel::{
    BodyGridPlanner, DockingGridPlanner, GridPlanner, GridWords, Scenario, firmware,
};

/// Random inputs of the square-root check (vsqrt against libm).
const SQRT_CHECKS: u32 = 1_000_000;

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("PANIC: {}", info);
    exit(false)
}

dqrrt_kernel::stack_use_fn!("mov {}, sp", &raw const __sheap as usize);

unsafe extern "C" {
    /// cortex-m-rt: the first free word after `.bss` and `.uninit`.
    static __sheap: u32;
}

dqrrt_kernel::plan_fn!(
    plan32,
    plan32_body,
    plan32_docking,
    ARENA_F32,
    GRID_F32,
    f32
);
#[cfg(feature = "f64")]
dqrrt_kernel::plan_fn!(
    plan64,
    plan64_body,
    plan64_docking,
    ARENA_F64,
    GRID_F64,
    f64
);

/// The semihosting console as a `Write` (the kernel's report functions
/// print through it).
struct Console;

impl core::fmt::Write for Console {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        hprint!("{}", s);
        Ok(())
    }
}

fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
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
        "dqrrt-size node_f32={} planner_f32={} planner_body_f32={} planner_docking_f32={} arena_f32_4096={} grid_4096={} total_f32_4096={}",
        size_of::<Node<f32>>(),
        size_of::<GridPlanner<'static, f32>>(),
        size_of::<BodyGridPlanner<'static, f32>>(),
        size_of::<DockingGridPlanner<'static, f32>>(),
        size_of::<Arena<f32, 4096>>(),
        size_of::<GridWords>(),
        size_of::<GridPlanner<'static, f32>>()
            + size_of::<Arena<f32, 4096>>()
            + size_of::<GridWords>(),
    );
    #[cfg(feature = "defmt")]
    logger::exercise();
    firmware::report_sqrt(&mut Console, SQRT_CHECKS, false);
    firmware::calibration_window();
    let ok = firmware::report(&mut Console, Scenario::Default, stack_use(plan32));
    #[cfg(feature = "f64")]
    let ok = firmware::report(&mut Console, Scenario::Default, stack_use(plan64)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Body, stack_use(plan32_body)) && ok;
    #[cfg(feature = "f64")]
    let ok = firmware::report(&mut Console, Scenario::Body, stack_use(plan64_body)) && ok;
    let ok = firmware::report(&mut Console, Scenario::Docking, stack_use(plan32_docking)) && ok;
    #[cfg(feature = "f64")]
    let ok = firmware::report(&mut Console, Scenario::Docking, stack_use(plan64_docking)) && ok;
    exit(ok)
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
