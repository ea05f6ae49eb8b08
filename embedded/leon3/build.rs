//! Linker script and flags here (not in `.cargo/config.toml`) so that a
//! `RUSTFLAGS` override (the stack-size build) keeps them.
fn main() {
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default();
    println!("cargo:rustc-link-arg=-melf32_sparc");
    println!("cargo:rustc-link-arg=-T{dir}/link.ld");
    println!("cargo:rerun-if-changed=link.ld");
    println!("cargo:rerun-if-changed=src/start.S");
    println!("cargo:rerun-if-changed=build.rs");
}
