//! Size probe baseline: `size-plan`'s skeleton (runtime, panic handler,
//! semihosting exit, the result store) without the planning.

#![no_std]
#![no_main]

use cortex_m as _;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;

static mut SINK: u64 = 0;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        core::hint::spin_loop();
    }
}

#[entry]
fn main() -> ! {
    // SAFETY: a plain store to our own static.
    unsafe { core::ptr::write_volatile(&raw mut SINK, 1) };
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        core::hint::spin_loop();
    }
}
