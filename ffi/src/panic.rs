//! The panic boundary of the `no_std` static library.
//!
//! With the `panic-handler` feature this crate is `no_std` and brings its
//! own `#[panic_handler]`. No panic path is meant to be reachable from an
//! export; the `no-panic-proof` feature checks that at link time: its
//! handler calls a symbol that exists nowhere, so a program linked with
//! `--gc-sections` against a release build only links when the optimizer
//! removed every call of the handler from the code the program uses.
//! Without `no-panic-proof` the handler spins (a reachable panic would be a
//! bug; a flight watchdog then resets the processor).

#[cfg(all(feature = "panic-handler", panic = "abort", not(test)))]
#[panic_handler]
fn on_panic(_: &core::panic::PanicInfo<'_>) -> ! {
    #[cfg(feature = "no-panic-proof")]
    {
        unsafe extern "C" {
            /// Defined nowhere: referenced only if a panic path survives.
            fn dqrrt_no_panic_proof__a_panic_path_is_reachable() -> !;
        }
        // SAFETY: never runs: the program only links if this call was
        // removed as unreachable; if it is linked, that is the proof failing.
        unsafe { dqrrt_no_panic_proof__a_panic_path_is_reachable() }
    }
    #[cfg(not(feature = "no-panic-proof"))]
    loop {
        core::hint::spin_loop();
    }
}

/// x86_64 and other hosted targets ship a precompiled `core` whose unwind
/// tables name `rust_eh_personality`; with `panic = "abort"` it is never
/// called, but the linker wants the symbol. Not part of the C API (the
/// header excludes it).
#[cfg(all(
    feature = "panic-handler",
    panic = "abort",
    not(test),
    not(target_os = "none")
))]
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}
