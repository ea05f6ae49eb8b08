//! What every firmware (`embedded/m4`, `embedded/leon3`, `embedded/r5`)
//! shares: the instruction-count window markers, the planning runs between
//! them (the default scenario, then the body scenario and the docking
//! scenario in the same storage),
//! the stack painting around each, and the lines printed afterwards.
//!
//! A firmware keeps only what is its target's own: the console, the exit,
//! how to read the stack pointer and where free RAM starts (the two
//! arguments of [`stack_use_fn!`](crate::stack_use_fn)).

use crate::{
    GridWords, Outcome, Precision, Probe, Scenario, plan, plan_body, plan_docking, scenario,
};
use core::fmt::Write;
pub use dqrrt::Arena;
use dqrrt::Node;

/// Start of the instruction-count window (the QEMU plugin finds this
/// function by name in the ELF and watches its address).
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn bench_start() {
    // SAFETY: a `nop` touches nothing. The asm keeps the function (and its
    // address) alive; an empty body would be removed.
    unsafe { core::arch::asm!("nop", options(nomem, nostack)) }
}

/// End of the window. Its body differs from [`bench_start`]'s so that the
/// two are never folded into one.
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn bench_stop() {
    // SAFETY: as above.
    unsafe { core::arch::asm!("nop", "nop", options(nomem, nostack)) }
}

/// The firmware's probe: the window markers right around `planner.run(n)`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Markers;

impl Probe for Markers {
    fn before_run(&mut self) {
        bench_start();
    }
    fn after_run(&mut self) {
        bench_stop();
    }
}

/// The empty window the counts are calibrated with (what the two markers
/// cost by themselves).
pub fn calibration_window() {
    bench_start();
    bench_stop();
}

/// Plans the default scenario (its seed and iteration budget) over `nodes`
/// and `grid` inside the window; `None` when the problem is rejected.
pub fn plan_default<R: Precision>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
) -> Option<Outcome<R>> {
    plan::<R, _>(
        nodes,
        grid,
        scenario::planner::SEED,
        scenario::planner::MAX_ITERATIONS,
        &mut Markers,
    )
    .ok()
}

/// Plans the body scenario (its seed and iteration budget) over `nodes` and
/// `grid` inside the window; `None` when the problem is rejected.
pub fn plan_body_default<R: Precision>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
) -> Option<Outcome<R>> {
    plan_body::<R, _>(
        nodes,
        grid,
        scenario::body::planner::SEED,
        scenario::body::planner::MAX_ITERATIONS,
        &mut Markers,
    )
    .ok()
}

/// Plans the docking scenario (its seed and iteration budget) over `nodes`
/// and `grid` inside the window; `None` when the problem is rejected.
pub fn plan_docking_default<R: Precision>(
    nodes: &mut [Node<R>],
    grid: &mut GridWords,
) -> Option<Outcome<R>> {
    plan_docking::<R, _>(
        nodes,
        grid,
        scenario::docking::planner::SEED,
        scenario::docking::planner::MAX_ITERATIONS,
        &mut Markers,
    )
    .ok()
}

/// Defines a `static mut` node arena `$arena` and grid storage `$grid` for
/// the default scenario in precision `$r`, `fn $name() ->
/// Option<Outcome<$r>>`, which plans the default scenario over them
/// ([`plan_default`]), `fn $body() -> Option<Outcome<$r>>`, which plans
/// the body scenario over the same two ([`plan_body_default`]), and `fn
/// $docking() -> Option<Outcome<$r>>`, which plans the docking scenario
/// over them ([`plan_docking_default`]): the arena and the grid are reused,
/// not tripled. All never inlined: the stack analysis reports each
/// function's bound next to its painted figure. Call each once, one after
/// the other (they are the statics' only users).
#[macro_export]
macro_rules! plan_fn {
    ($name:ident, $body:ident, $docking:ident, $arena:ident, $grid:ident, $r:ty) => {
        /// Node storage: only the planning functions next to it touch it,
        /// one after the other, with no interrupt enabled.
        static mut $arena: $crate::firmware::Arena<$r, { $crate::scenario::planner::MAX_NODES }> =
            $crate::firmware::Arena::new();
        /// The grid index's storage: the same rule as the arena.
        static mut $grid: $crate::GridWords = $crate::GridWords::new();

        /// The default scenario over the static arena and grid.
        #[inline(never)]
        fn $name() -> Option<$crate::Outcome<$r>> {
            let arena = &raw mut $arena;
            let grid = &raw mut $grid;
            // SAFETY: the only references made to the two statics while this
            // function runs (it and the body function are called once each,
            // one after the other; no interrupt handler touches them).
            $crate::firmware::plan_default(unsafe { (*arena).as_mut_slice() }, unsafe {
                &mut *grid
            })
        }

        /// The body scenario over the same static arena and grid.
        #[inline(never)]
        fn $body() -> Option<$crate::Outcome<$r>> {
            let arena = &raw mut $arena;
            let grid = &raw mut $grid;
            // SAFETY: as above: the default run's references ended when it
            // returned.
            $crate::firmware::plan_body_default(unsafe { (*arena).as_mut_slice() }, unsafe {
                &mut *grid
            })
        }

        /// The docking scenario over the same static arena and grid.
        #[inline(never)]
        fn $docking() -> Option<$crate::Outcome<$r>> {
            let arena = &raw mut $arena;
            let grid = &raw mut $grid;
            // SAFETY: as above: the earlier runs' references ended when
            // they returned.
            $crate::firmware::plan_docking_default(unsafe { (*arena).as_mut_slice() }, unsafe {
                &mut *grid
            })
        }
    };
}

/// How far below the stack pointer [`stack_use_fn!`](crate::stack_use_fn)
/// paints (bytes).
pub const PAINT_DEPTH: usize = 64 * 1024;

/// The word painted on unused stack.
const PAINT: u32 = 0xDEAD_BEEF;

/// The lowest word to paint below `sp`: at most [`PAINT_DEPTH`] below it,
/// never below `floor` (the first free word after the statics), word
/// aligned.
pub fn paint_floor(sp: usize, floor: usize) -> usize {
    (sp.saturating_sub(PAINT_DEPTH).max(floor) + 3) & !3
}

/// Writes the paint word to every word of `[lo, sp)`.
///
/// # Safety
/// `[lo, sp)` must be unused RAM: stack below the caller's own stack
/// pointer `sp`, above every static. Always inlined, and calls nothing, so
/// that no frame of its own lies in the range it writes.
#[inline(always)]
pub unsafe fn paint(lo: usize, sp: usize) {
    let mut p = lo;
    while p < sp {
        // SAFETY: the caller vouches that [lo, sp) is unused RAM.
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
}

/// The deepest stack use below `sp` since [`paint`]`(lo, sp)`: `sp` minus
/// the lowest overwritten word, or `None` when the paint was used down to
/// `lo` (the figure would then only be a lower bound).
///
/// # Safety
/// As for [`paint`], with the same `lo` and `sp`.
#[inline(always)]
pub unsafe fn painted_depth(lo: usize, sp: usize) -> Option<usize> {
    let mut p = lo;
    // SAFETY: the words `paint` wrote, read back.
    while p < sp && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    if p > lo { Some(sp - p) } else { None }
}

/// Defines `fn stack_use<T>(f: impl FnOnce() -> T) -> (T, Option<usize>)`
/// in the firmware: runs `f` and returns the deepest stack use it reached
/// below `stack_use`'s own frame (`None` when it reached the end of the
/// painted area). `$read_sp` is the assembly that copies the stack pointer
/// into its one output register `{}`; `$floor` is the address of the first
/// free word after the statics.
#[macro_export]
macro_rules! stack_use_fn {
    ($read_sp:literal, $floor:expr) => {
        /// Runs `f` with the stack below this frame painted; returns what `f`
        /// returned and the deepest stack use it reached.
        #[inline(never)]
        fn stack_use<T>(f: impl FnOnce() -> T) -> (T, Option<usize>) {
            let sp: usize;
            // SAFETY: copies the stack pointer into a register; no memory access.
            unsafe {
                core::arch::asm!($read_sp, out(reg) sp, options(nomem, nostack, preserves_flags))
            };
            let lo = $crate::firmware::paint_floor(sp, $floor);
            // SAFETY: [lo, sp) lies between the end of the statics and this
            // frame's stack pointer: unused stack. `paint` is inlined and
            // calls nothing, so no frame lies in it yet.
            unsafe { $crate::firmware::paint(lo, sp) };
            let r = f();
            // SAFETY: the same words, read back.
            (r, unsafe { $crate::firmware::painted_depth(lo, sp) })
        }
    };
}

/// Prints the square-root agreement lines (`dqrrt-sqrt f32 checked=N
/// differ=M`, and the `f64` one when asked) for `checks` random inputs.
pub fn report_sqrt(out: &mut impl Write, checks: u32, f64_too: bool) {
    let (n, d) = crate::sqrt_agreement_f32(checks);
    let _ = writeln!(out, "dqrrt-sqrt f32 checked={} differ={}", n, d);
    if f64_too {
        let (n, d) = crate::sqrt_agreement_f64(checks);
        let _ = writeln!(out, "dqrrt-sqrt f64 checked={} differ={}", n, d);
    }
}

/// Prints one run's lines: the kernel's `dqrrt-hash` line and `dqrrt-stack
/// <precision> painted=N` (`dqrrt-hash-body` and `dqrrt-stack-body` for the
/// body scenario, `dqrrt-hash-docking` and `dqrrt-stack-docking` for the
/// docking one). On a rejected problem or a stack figure that is only a
/// lower bound it prints `dqrrt-error <precision> <scenario line> ...`
/// instead and returns `false` (the firmware then exits failing).
pub fn report<R: Precision>(
    out: &mut impl Write,
    scenario: Scenario,
    (outcome, depth): (Option<Outcome<R>>, Option<usize>),
) -> bool {
    let Some(o) = outcome else {
        let _ = writeln!(
            out,
            "dqrrt-error {} {} problem rejected",
            R::NAME,
            scenario.hash_tag()
        );
        return false;
    };
    let _ = writeln!(out, "{}", o);
    match depth {
        Some(d) => {
            let _ = writeln!(out, "{} {} painted={}", scenario.stack_tag(), R::NAME, d);
            true
        }
        None => {
            let _ = writeln!(
                out,
                "dqrrt-error {} {} stack use reached the end of the painted area",
                R::NAME,
                scenario.hash_tag()
            );
            false
        }
    }
}
