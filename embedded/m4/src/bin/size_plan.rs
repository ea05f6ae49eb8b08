//! Size probe: the smallest firmware that plans the default scenario in
//! f32 over 4096 static nodes and the grid index. Its sections minus `size-empty`'s are the
//! planner's share (library, libm, compiler-builtins, kernel glue).
//! Prints nothing (no `core::fmt`); exits with status 0 when solved.

#![no_std]
#![no_main]

use cortex_m as _;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use dqrrt::Arena;
use dqrrt_kernel::{GridWords, NoProbe, plan, scenario::planner};

static mut ARENA: Arena<f32, { planner::MAX_NODES }> = Arena::new();
static mut GRID: GridWords = GridWords::new();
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
    let arena = &raw mut ARENA;
    let grid = &raw mut GRID;
    // SAFETY: the only references ever made to ARENA and GRID; no interrupts.
    let (nodes, grid) = unsafe { ((*arena).as_mut_slice(), &mut *grid) };
    let solved = match plan::<f32, _>(
        nodes,
        grid,
        planner::SEED,
        planner::MAX_ITERATIONS,
        &mut NoProbe,
    ) {
        Ok(o) => {
            // SAFETY: a plain store to our own static (keeps the result alive).
            unsafe { core::ptr::write_volatile(&raw mut SINK, o.path_hash ^ o.tree_hash) };
            o.solved
        }
        Err(_) => false,
    };
    debug::exit(if solved {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        core::hint::spin_loop();
    }
}
