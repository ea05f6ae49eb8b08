//! The body-check budget (`dqrrt_kernel::budget`) on the Cortex-M4F, f32:
//! every case between the instruction-count markers, after one empty
//! calibration window (window 0; case `k` of `Case::ALL` is window `k + 1`).
//! Prints `dqrrt-budget CASE f32 checks=N valid=N tests=T` per case; the
//! QEMU plugin prints the windows (docs/embedded.md, "Bodies"). Not run by
//! CI: a benchmark, run by hand.

#![no_std]
#![no_main]

use cortex_m as _;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use dqrrt::Pose;
use dqrrt_kernel::budget::{self, Case};
use dqrrt_kernel::firmware::{self, Markers};

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("PANIC: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        core::hint::spin_loop();
    }
}

#[entry]
fn main() -> ! {
    let mut far = [Pose::<f32>::IDENTITY; budget::POSES];
    let mut near = [Pose::<f32>::IDENTITY; budget::POSES];
    let mut ok = budget::poses(&mut far, false) == budget::POSES
        && budget::poses(&mut near, true) == budget::POSES;
    firmware::calibration_window();
    for case in Case::ALL {
        let poses = if case == (Case::Ellipsoids { near: true }) {
            &near
        } else {
            &far
        };
        let r = budget::run(case, poses, &mut Markers);
        hprintln!(
            "dqrrt-budget {} f32 checks={} valid={} tests={}",
            case.name(),
            r.checks,
            r.valid,
            r.tests
        );
        ok &= r.valid == r.checks;
    }
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        core::hint::spin_loop();
    }
}
